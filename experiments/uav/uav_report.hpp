// The set-ups and outputs of the UAV experiments (section 8 of
// ../shared/specs/uav.md); see docs/uav-planner.md for every file and column.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/uav/uav_experiment.hpp"

namespace mh::uav {

// The 15 interference UAVs of the world, scripted for T_lim steps.
std::vector<ScriptedAgent> interference_agents(const World& w);

// One test UAV (experiment mode) simulated alone with the interference UAVs.
FlightResult run_test_uav(const World& w, const std::vector<ScriptedAgent>& interference, const PscmOptions& o, int id);

// The pursuit of section 7: the evader (scripted, index 0) and pursuers 1..5.
struct PursuitSetup {
    ScriptedAgent evader;
    std::vector<PlannedAgent> pursuers;
};
PursuitSetup pursuit_setup(const World& w);

// The run-log line of one pursuit simulation.
nlohmann::json pursuit_to_json(const std::string& algorithm, std::uint64_t seed, double wall_seconds,
                               const SimulationResult& r);

// A CSV field (RFC 4180): quoted, with doubled quotes, when it holds a comma,
// a quote or a line break (offenders such as "cell:12,40" do); as is otherwise.
std::string csv_field(std::string_view text);

// trajectories.csv of a scenario study from its run-log records (any order):
// the flights of the algorithms the study's `trajectories` names, and the
// interference UAVs; empty when it names none.
std::string scenario_trajectories_csv(const UavStudy& study, const World& w, const std::vector<nlohmann::json>& records);

// Writes every output of section 8 from the run-log records (any order).
void write_uav_outputs(const UavStudy& study, const World& w, const std::vector<nlohmann::json>& records,
                       const std::filesystem::path& out);

}  // namespace mh::uav
