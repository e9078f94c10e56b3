// Fixed local-plan snapshots for benchmarking optimizers on the UAV cost
// without the planner: a test UAV of a Table 6 mission at step t, placed on
// the straight line S -> E at kSnapshotSpeed metres per step (the near-maximum
// average step length of Tables 8-9), with the 15 interference segments
// [Q_k(t), Q_k(t+1)] of that step (section 5.3) as its temporary obstacles.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "planning/cost.hpp"
#include "planning/scenario.hpp"

namespace mh::uav {

inline constexpr double kSnapshotSpeed = 9.0;

struct Snapshot {
    const char* name;  // "s1-m2-t34"
    ScenarioId scenario;
    int mission;       // 1..4 (Table 6)
    int step;          // t
    const char* what;  // what the step meets
};

// The suite's snapshots, in order.
std::span<const Snapshot> snapshots();

// The plan context of mission `mission` of the world at step t.
PlanContext snapshot_context(const World& w, int mission, int step);

std::unique_ptr<LocalPathCost> make_snapshot_cost(const World& w, const Snapshot& s, const std::string& name,
                                                  Profile profile);

}  // namespace mh::uav
