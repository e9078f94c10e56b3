#include "planning/snapshot.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace mh::uav {

namespace {
constexpr Snapshot kSnapshots[] = {
    {"s1-m1-t14", ScenarioId::Field, 1, 14, "cylinder 6 ahead (axis 25.8 m away) and 82 m hills"},
    {"s1-m2-t8", ScenarioId::Field, 2, 8, "a 127 m hill ahead at 100 m altitude, cylinder 11 and I.3 near"},
    {"s1-m2-t32", ScenarioId::Field, 2, 32, "cylinder 8 ahead (axis 24.6 m away), I.11 near"},
    {"s1-m3-t21", ScenarioId::Field, 3, 21, "cylinder 9 straight ahead (the line crosses its axis)"},
    {"s1-m3-t40", ScenarioId::Field, 3, 40, "interference UAV I.14 crossing ahead (14.9 m from P)"},
    {"s2-m1-t57", ScenarioId::Urban, 1, 57, "interference UAV I.8 and a dilated 59 m building"},
    {"s2-m2-t15", ScenarioId::Urban, 2, 15, "a 52 m building on the line at 40 m altitude"},
    {"s2-m3-t44", ScenarioId::Urban, 3, 44, "a 41 m building under the line and I.7"},
    {"s2-m3-t85", ScenarioId::Urban, 3, 85, "I.13 ahead (25.6 m) over a 28 m building (below H_safe)"},
};
}  // namespace

std::span<const Snapshot> snapshots() { return kSnapshots; }

PlanContext snapshot_context(const World& w, int mission, int step) {
    Mission m;
    bool found = false;
    for (const auto& x : missions(w.params.id))
        if (x.index == mission) m = x, found = true;
    if (!found) throw std::invalid_argument(fmt::format("{} has no mission {}", w.params.name, mission));
    if (step < 0) throw std::invalid_argument(fmt::format("snapshot step {} must be >= 0", step));
    const double D = norm(m.end - m.start);
    PlanContext c;
    c.position = m.start + (std::min(kSnapshotSpeed * step, D) / D) * (m.end - m.start);
    c.start = m.start;
    c.target = m.end;
    c.radius = w.params.radius;
    for (const auto& u : w.interference) {
        const ScriptState s0 = script_state(u, step);
        const ScriptState s1 = script_step(u, s0);
        c.temporary.push_back({s0.position, s1.position, u.radius, u.id});
    }
    return c;
}

std::unique_ptr<LocalPathCost> make_snapshot_cost(const World& w, const Snapshot& s, const std::string& name,
                                                  Profile profile) {
    CostParams p = w.params.cost;
    p.profile = profile;
    return std::make_unique<LocalPathCost>(name, *w.planning, w.cylinders, w.params.region,
                                           snapshot_context(w, s.mission, s.step), p);
}

}  // namespace mh::uav
