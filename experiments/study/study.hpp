// A study: which algorithms (with parameters) run on which problems, how
// often, with which budget and seed. Read from a JSON file under experiments/
// (see docs/studies.md) or built from command-line flags, then normalised
// (every function and dimension spelled out, checkpoints resolved) and
// validated before any run starts.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/suites/problems.hpp"

namespace mh {

struct StudyAlgorithm {
    std::string label;                          // unique in the study; defaults to the name
    std::string name;                           // the registered optimizer
    std::map<std::string, std::string> params;  // overrides of the defaults, as text
    // This algorithm's own budget, population and checkpoints (its entry's
    // "max_fes", "population", "checkpoints"); unset: the study's. An own
    // max_fes brings own checkpoints: those given, else the default for it.
    std::optional<long long> max_fes;
    std::optional<int> population;
    std::optional<std::vector<long long>> checkpoints;  // resolved
};

struct StudyProblem {
    std::string label;  // unique in the study; defaults to the function name
    std::string id;     // "suite:function"
    std::vector<int> dims;  // ascending, unique
    std::optional<std::pair<double, double>> bounds;
};

// A comparison with a published table that a study asks for (study field
// "published", docs/studies.md): written next to the report by `mhbench run`
// (once the study is complete), `mhbench merge` and `mhbench report`. An
// analysis setting, not part of the study's identity (study_identity).
// The "map" of a comparison, "A=B,C=D" -> {A: B, C: D} (our label -> the table's).
// Throws std::invalid_argument naming a bad entry.
std::map<std::string, std::string> parse_label_map(const std::string& text);

struct PublishedRequest {
    std::string table;                // the published table (JSON, docs/studies.md), path as given
    std::string map;                  // label mapping "ours=theirs,..." (empty: labels match as they are)
    double alpha = 0.01;              // Welch's test level
    std::string name = "comparison";  // output files DIR/NAME.md and DIR/NAME.json

    friend bool operator==(const PublishedRequest&, const PublishedRequest&) = default;
};

struct Study {
    std::string name;
    std::string description;
    std::vector<StudyAlgorithm> algorithms;
    std::vector<StudyProblem> problems;  // one per function, in study order
    int runs = 0;
    long long max_fes = 0;
    int population = 0;
    std::uint64_t seed = 0;
    std::vector<long long> checkpoints;  // resolved: default_checkpoints(max_fes) if not given
    bool record_improvements = false;
    std::string reference;  // an algorithm label; defaults to the first algorithm
    std::vector<PublishedRequest> published;
};

// What a run of algorithm `a` of study `s` gets: its own value where it has
// one, else the study's.
long long budget_of(const Study& s, const StudyAlgorithm& a);
int population_of(const Study& s, const StudyAlgorithm& a);
const std::vector<long long>& checkpoints_of(const Study& s, const StudyAlgorithm& a);

// One run of a study: indices into the study's lists, plus its seed.
struct Task {
    int algorithm = 0;  // index into Study::algorithms
    int problem = 0;    // index into Study::problems
    int dim = 0;
    int run = 0;
    std::uint64_t seed = 0;
};

// Parses a study file's text. `source` (the file name) prefixes every error
// message, which names the line and the field: "FILE:LINE: field
// 'problems[0].dims': ...". Throws std::invalid_argument. The result is
// normalised but not validated against the registries' contents beyond the
// names of suites and functions; call validate_study() for the rest.
Study parse_study(const std::string& text, const std::string& source);
Study load_study(const std::filesystem::path& file);

// The normalised study as JSON (the "study" block of report.json and DIR/study.json).
nlohmann::json study_to_json(const Study& study);
// What identifies the study's runs: study_to_json without the analysis
// settings ("published"). A directory holds "the same study" when these agree.
nlohmann::json study_identity(const Study& study);
// The inverse of study_to_json (for DIR/study.json); throws std::invalid_argument.
Study study_from_json(const nlohmann::json& j, const std::string& source);

// Checks everything a run needs before any run starts: every algorithm is
// registered, its parameter overrides are valid, population >= its
// min_population, every problem can be created at every dimension (each is
// created once), the reference names an algorithm label. Throws
// std::invalid_argument naming the algorithm or problem.
void validate_study(const Study& study, const ProblemOptions& options);

// The tasks in their canonical order: algorithm (study order), problem (study
// order), dimension (ascending), run index.
std::vector<Task> expand_tasks(const Study& study);

// "algorithm/problem/dim", the string --only filters match.
std::string task_group_key(const Study& study, const Task& task);

// The options of the context of the given problem (bounds override).
ProblemOptions problem_options(const StudyProblem& problem, const ProblemOptions& base);

}  // namespace mh
