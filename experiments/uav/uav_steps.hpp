// Why a step was shorter than l_max: the replay of docs/uav-planner.md
// ("Scenario 1: why our UAVs are slower"). Every executed step of a scenario
// run's log is re-evaluated with the context it was planned in (the world, the
// interference segments of that step, the local target of a guided flight);
// the replayed cost of the chosen decision must equal the logged one bit for
// bit. For a step shorter than `short_below`, the chosen direction is
// evaluated again at l = l_max and the step is classified by the penalty
// terms that full step would have had, or, when it has none, by whether it
// would have been cheaper (the optimizer missed it) or not (C1 itself
// prefers the shorter step).
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace mh::uav {

struct StepReplay {
    long long steps = 0;        // executed steps replayed
    long long mismatches = 0;   // replays whose cost differs from the log (0 unless the log is not this build's)
    long long short_steps = 0;  // l < short_below
    // Per algorithm ("all" for the total): class -> count of short steps.
    std::map<std::string, std::map<std::string, long long>> classes;
    std::map<std::string, long long> steps_of, short_of;  // per algorithm
};

// Reads DIR/uav_study.json and DIR/flights.jsonl (a scenario study). Throws
// std::invalid_argument for another kind of directory or a bad record.
StepReplay replay_steps(const std::filesystem::path& dir, double short_below = 9.9);

// The replay as a Markdown table (per algorithm: steps, short share, classes).
std::string step_replay_markdown(const StepReplay& r, double short_below = 9.9);

}  // namespace mh::uav
