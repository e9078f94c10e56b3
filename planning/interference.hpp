// Interference UAVs (../shared/specs/uav.md section 5.3, Table 5 decoded):
// scripted UAVs that fly back and forth between two limits at constant speed.
#pragma once

#include <vector>

#include "planning/uav_model.hpp"

namespace mh::uav {

struct InterferenceUav {
    int id = 0;      // 1..15 (I.1 .. I.15)
    Vec3 start;      // Q(0)
    Vec3 velocity;   // v at t = 0
    Vec3 lo, hi;     // per-axis limits min(A, B), max(A, B)
    double radius = 0;
};

// Table 5a (Scenario 1: R = 3, speed 5, x in [76.8, 435.2]) and Table 5b
// (Scenario 2: R = 5, speed 15, x in [150, 850]).
std::vector<InterferenceUav> scenario1_interference();
std::vector<InterferenceUav> scenario2_interference();

// The scripted motion: the state (position, velocity) before step t, advanced
// one step. c = Q + v; if c leaves [lo - 1e-9, hi + 1e-9] on some axis, v
// reverses and c = Q + v. Reaching a limit exactly is allowed.
struct ScriptState {
    Vec3 position;
    Vec3 velocity;
};
ScriptState script_step(const InterferenceUav& u, ScriptState s) noexcept;
// The state at the start of step t (t >= 0 steps after the start).
ScriptState script_state(const InterferenceUav& u, int t) noexcept;

inline constexpr double kScriptTolerance = 1e-9;

}  // namespace mh::uav
