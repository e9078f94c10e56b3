// Obstacles of ../shared/specs/uav.md: the static vertical cylinders of
// section 1.7 (Table 4 decoded) and the temporary capsules other UAVs leave
// for the rest of a step (sections 2.3, 3.5, 5.2).
#pragma once

#include <vector>

#include "planning/uav_model.hpp"

namespace mh::uav {

// An infinite vertical cylinder (x - cx)^2 + (y - cy)^2 <= r^2 (Eq. 9).
struct Cylinder {
    double cx = 0, cy = 0, r = 0;
};

// The segment [a, b] of another UAV's current step and that UAV's radius.
struct TempObstacle {
    Vec3 a, b;
    double radius = 0;
    int owner = -1;  // the UAV id that placed it (-1: synthetic)
};

// The 13 cylinders of Scenario 1 (Table 4; ids 1..13 are indices 0..12).
// Scenario 2 has none.
std::vector<Cylinder> scenario1_cylinders();

}  // namespace mh::uav
