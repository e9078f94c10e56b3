// The side-car `<entry>.cec2022.json` next to an entry's 24 per-run files
// (spec 1.9): who made the files and under which protocol. The leaderboard
// refuses files whose side-car does not show the competition's protocol (5.1).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace mh::competition {

inline constexpr std::string_view kSidecarSuffix = ".cec2022.json";
inline constexpr std::string_view kSidecarFormat = "mhbench-cec2022-competition-entry-1";

struct Sidecar {
    std::string entry;          // the files' entry name
    std::string label;          // the study's algorithm label
    std::string registry_name;  // the registered optimizer
    std::map<std::string, std::string> params;  // every parameter's value (defaults included)
    int population = 0;
    std::string protocol;             // "cec2022_competition"
    std::map<int, long long> max_fes;  // per D
    double threshold = 0;
    bool stop_at_threshold = false;   // the run ended at FEterm
    bool feterm_recorded = false;     // row 17 is FEterm or maxFES
    int checkpoint_base = 0;          // 0: D (the report's rule), or 10
    bool competition_seeds = false;   // seeds of spec 1.2
    int runs_per_cell = 0;
    std::string number_format;        // "%16.7e" or "%25.16e"
    std::string study;
    std::string mhbench_version, git_commit;
    std::string initialisation;       // the optimizer's declared initialisation, if any
    // Per dimension index and function: runs whose best point lies outside the
    // box (absent when the run log does not say).
    std::optional<std::vector<std::vector<int>>> best_outside_box;
    // Per dimension index, function and run: the best error among the run's
    // evaluated points inside the box (NaN: none was; field "in_box_error",
    // null). Present exactly when best_outside_box is.
    std::optional<std::vector<std::vector<std::vector<double>>>> in_box_error;

    std::string summary() const;  // one line for the leaderboard's header
};

bool valid_entry_name(std::string_view name);  // [A-Za-z0-9._-]+

nlohmann::json sidecar_to_json(const Sidecar& s);
// Throws std::runtime_error naming `source` and the field.
Sidecar sidecar_from_json(const nlohmann::json& j, const std::string& source);
Sidecar read_sidecar(const std::filesystem::path& file);

// The refusals of spec 5.1 that a side-car decides: another budget, no
// threshold stop or FEterm, another threshold, runs other than 30, other seeds
// (unless allowed). Throws std::runtime_error naming the entry and the value.
void check_sidecar(const Sidecar& s, bool allow_other_seeds);

}  // namespace mh::competition
