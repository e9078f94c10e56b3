// Reads DIR/report.json (docs/report-format.md, version 1) into plain structs
// for the analysis side (statistics, tables, figures, published comparisons).
// Errors throw std::runtime_error naming the file and the field, e.g.
//   "out/report.json: results[2].runs[4].error: expected a number, found a string"
// or, for malformed JSON, the file, line and column.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "experiments/study/study.hpp"

namespace mh::analysis {

struct RunRecord {
    int run = 0;
    std::string seed;  // as written ("0x..."); empty when the report has none
    double best_value = 0;
    double error = 0;
    double fes = 0;
    std::optional<bool> best_in_box;  // absent in reports of older run logs
    double in_box_error = std::numeric_limits<double>::quiet_NaN();
    // The best-so-far error at each of the result's convergence.fes (NaN where
    // the report has null); empty in reports without per-run traces.
    std::vector<double> trace;
};

struct Convergence {
    std::vector<double> fes, mean, median, min, max;  // same length (empty when not recorded)
};

struct ResultSummary {
    std::size_t n = 0;
    double mean = 0, std = 0, median = 0, min = 0, max = 0;
    double ci_low = 0, ci_high = 0;
};

// One (algorithm, problem, dimension) cell of the study.
struct ResultRecord {
    std::string algorithm;   // the label
    std::string optimizer;   // the registered name
    std::string problem;     // the problem label
    std::string problem_id;  // "cec2022:F11"
    int dim = 0;
    std::optional<double> optimum;
    std::vector<RunRecord> runs;
    ResultSummary summary;
    Convergence convergence;
    // The runs whose final best lies outside the box (report "box"; nullopt
    // when the runs did not record it) and the mean of their in-box best errors.
    std::optional<int> runs_best_outside;
    double in_box_mean = std::numeric_limits<double>::quiet_NaN();

    std::vector<double> errors() const;       // runs' errors, by run index
    std::vector<double> best_values() const;  // runs' best values, by run index
};

struct StudyInfo {
    std::string name;
    std::vector<std::string> algorithms;  // labels, study order
    std::vector<std::pair<std::string, double>> own_max_fes;  // (label, max_fes) of algorithms with their own budget
    std::vector<std::string> problems;    // labels, study order
    int runs = 0;
    double max_fes = 0;
    int population = 0;                                        // 0 when the report does not say
    std::vector<std::pair<std::string, int>> own_population;  // (label, population) of algorithms with their own
    std::string seed;                                          // the study seed as written
    std::optional<std::string> reference;
    std::vector<PublishedRequest> published;  // the study's "published" comparisons (docs/studies.md)
};

struct Report {
    std::string source;  // the file it was read from (for messages)
    StudyInfo study;
    std::vector<ResultRecord> results;

    // Dimensions present in the results, ascending.
    std::vector<int> dims() const;
    // The cell, or nullptr.
    const ResultRecord* find(const std::string& algorithm, const std::string& problem, int dim) const;
    // Problem labels in study order that have results at `dim`.
    std::vector<std::string> problems_at(int dim) const;
};

// `path` is DIR (then DIR/report.json is read) or the report file itself.
Report read_report(const std::filesystem::path& path);
// From parsed JSON; `source` names the origin in error messages.
Report parse_report(const nlohmann::json& j, const std::string& source);

}  // namespace mh::analysis
