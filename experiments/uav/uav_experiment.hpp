// The UAV experiments of ../shared/specs/uav.md: the scenario simulation
// experiment of section 6 (kind "uav-scenario": 4 missions x n test UAVs
// against the 15 interference UAVs, per algorithm) and the dynamic pursuit of
// section 7 (kind "uav-pursuit"), with the outputs of section 8. See
// docs/uav-planner.md for the study file, the outputs and their columns.
//
// Execution: every test UAV is its own PSCM simulation (experiment mode: it
// sees only the interference UAVs, section 6.2), so the flights run in
// parallel (OpenMP, one flight per task). Each finished flight is appended to
// DIR/flights.jsonl as it finishes; a rerun skips the flights in the log. The
// outputs are built from the log sorted by (algorithm, UAV id) and written
// atomically (temp file + rename), so they do not depend on the thread count
// or on interruptions.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/io/json_input.hpp"
#include "planning/pscm.hpp"
#include "planning/scenario.hpp"

namespace mh::uav {

struct UavAlgorithm {
    std::string label;  // the name in outputs and in the seed string
    std::string name;   // registered optimizer
    std::map<std::string, std::string> params;
};

struct UavStudy {
    std::string kind;   // "uav-scenario" or "uav-pursuit"
    std::string name;
    ScenarioId scenario = ScenarioId::Field;
    std::vector<UavAlgorithm> algorithms;
    int uavs_per_mission = 30;
    std::vector<int> missions = {1, 2, 3, 4};
    Profile profile = Profile::Paper;
    DilationWindow dilation_window = DilationWindow::Square;  // Scenario 2's planning DGM (spec 1.6)
    // Evaluator constants that differ from Table P (study field "cost", e.g.
    // {"alpha": 0.0467} for spec 11.5's alternative C3 scale); name -> value.
    std::map<std::string, double> cost;
    int population = 30;
    long long evaluations = 900;
    int run_index = 0;
    // Algorithms whose planned-UAV rows go to trajectories.csv (empty: none; {"*"}: all).
    std::vector<std::string> trajectories = {"*"};
    bool dump_terrain = false;
    bool fail_out_of_bounds = false;
    std::string paper_tables;  // optional path to the paper's Tables 8-9 (JSON)
    std::string source;        // where it was read from (for messages)
    nlohmann::json document;   // the normalised study (study identity for resume)
};

// True if the document is a UAV study (a "kind" starting with "uav-").
bool is_uav_study(const nlohmann::json& j);
// Throws std::invalid_argument naming `source` and the offending field.
// With `lines` (the line map of the file's text) the messages name the line too.
UavStudy uav_study_from_json(const nlohmann::json& j, const std::string& source,
                             const analysis::JsonLineMap* lines = nullptr);
UavStudy load_uav_study(const std::filesystem::path& file);

// The optimizer base seed of section 6.3: FNV-1a 64 of "<algorithm>/<scenario>/<run index>".
std::uint64_t uav_base_seed(const std::string& algorithm, const std::string& scenario, int run_index);

// The scenario's evaluator constants (Table P) with the study's "cost"
// overrides and profile applied. Throws std::invalid_argument for an unknown
// name or an invalid value.
CostParams study_cost(const UavStudy& s, CostParams base);

// Test UAV ids of the study: mission i gets i, i + 4, ..., the first n of them.
std::vector<int> test_uav_ids(const UavStudy& s);

struct UavRunOptions {
    std::filesystem::path out;
    int threads = 0;        // 0: OpenMP's default
    bool progress = true;   // a line per finished flight on stderr
    bool force = false;     // run into a directory that holds another study (its log is set aside)
    std::string paper_tables;  // overrides the study's
    // Overrides the study's "trajectories": "all", "none" or comma-separated labels (empty: the study's).
    std::string trajectories;
    // Then draw the figures of experiments/uav/uav_figures.hpp into out/figures, from
    // every algorithm's flights (the command line's default; tests leave it off).
    bool figures = false;
    // Fly only shard `shard` of `shards`: flight k of the canonical order
    // (algorithm, then test UAV id) belongs to shard k mod shards. The outputs
    // are written once the log holds every flight (else see merge_uav_studies).
    int shard = 0;
    int shards = 1;
};

struct UavRunSummary {
    int flights_total = 0;
    int flights_run = 0;      // this time
    int flights_skipped = 0;  // found in the run log
    int flights_missing = 0;  // of the study, not in the log (other shards): then no outputs were written
    double wall_seconds = 0;
};

// Runs (or resumes) the study into options.out and writes every output.
UavRunSummary run_uav_study(const UavStudy& study, const UavRunOptions& options);

// The study a directory's uav_study.json holds (its output settings, which
// the document does not keep, at their defaults). Throws std::invalid_argument.
UavStudy read_uav_study_dir(const std::filesystem::path& dir);

// `mhbench merge` of UAV shard directories: checks that they hold one study,
// puts their run logs together in `options.out` (a flight recorded twice must
// have the same result; it is kept once) and writes the outputs from it, as
// a resumed run that flies nothing. Throws std::invalid_argument for other
// studies, conflicting records or missing flights (listed).
UavRunSummary merge_uav_studies(const std::vector<std::filesystem::path>& inputs, const UavRunOptions& options);

// For a generic `mhbench run FILE` to dispatch on the study kind: true if
// FILE is a JSON object whose "kind" starts with "uav-" (false for anything
// else, unreadable or invalid files included, so the caller's own loader
// reports those).
bool is_uav_study_file(const std::filesystem::path& file);
// load_uav_study(file), run_uav_study, and a one-line summary on stdout.
UavRunSummary run_uav_study_file(const std::filesystem::path& file, const UavRunOptions& options);

// --- metrics (section 6.4, 6.6), exposed for tests ---

struct PathMetrics {
    long long pn = 0;             // sum of N_m
    double length = 0;            // sum of flown lengths
    double deviation = 0;         // S: sum over waypoints k >= 1 of |p_m(k) - mean(k)|
    std::vector<Vec3> mean_path;  // mean(k), k = 0..max N_m (finished paths hold their last point)
};
// paths[m] = waypoints of UAV m, starting with the start point.
PathMetrics path_metrics(const std::vector<std::vector<Vec3>>& paths);

struct LowerBound {
    long long n_min = 0;  // per UAV: floor((D - r) / l_max) + 1
    double l_min = 0;     // D - r
    long long n_r0 = 0;   // r = 0: ceil(D / l_max)
    double l_r0 = 0;      // D
};
LowerBound straight_line_bound(Vec3 start, Vec3 end, double target_radius, double l_max);

// --- the run log ---

struct FlightRecord {
    std::string algorithm;
    std::uint64_t seed = 0;
    double wall_seconds = 0;
    FlightResult flight;
};
nlohmann::json flight_to_json(const FlightRecord& r);
FlightRecord flight_from_json(const nlohmann::json& j);  // throws std::invalid_argument


}  // namespace mh::uav
