// The Scenario 2 terrain generator ("urban", ../shared/specs/uav.md section
// 1.6 [D2]): flat ground at 0 with box buildings on a block grid, clear zones
// round the mission end points, and the planning DGM by maximal-mask dilation.
#pragma once

#include <cstdint>
#include <vector>

#include "planning/dgm.hpp"

namespace mh::uav {

struct Building {
    int ox = 0, oy = 0;  // 0-based first cell in x and y
    int w = 0, dd = 0;   // footprint side in x and y (cells)
    double height = 0;
};

struct ClearPoint {
    double x = 0, y = 0;
};

struct UrbanParams {
    std::uint64_t seed = 8;     // terrain seed
    int n = 1000;               // grid size, n_x = n_y
    int block = 100;            // B: block pitch
    int margin = 10;            // m: street margin per block side
    double p_empty = 0.1;       // probability of a block without buildings
    int k_min = 2;              // buildings per non-empty block: k_min .. k_min + k_span - 1
    int k_span = 5;
    int side_min = 15;          // footprint side: side_min .. side_min + side_span - 1 cells
    int side_span = 31;
    double p_low = 0.6;         // height classes: uc < p_low: low; uc < p_low + p_mid: mid; else high
    double p_mid = 0.3;
    double low_base = 10, low_span = 20;    // low U[10, 30)
    double mid_base = 30, mid_span = 30;    // mid U[30, 60)
    double high_base = 60, high_span = 40;  // high U[60, 100)
    // The 8 Table 6 Scenario 2 start and end points.
    std::vector<ClearPoint> clear_points = {{50, 950},  {560, 130}, {950, 850}, {350, 150},
                                            {750, 100}, {200, 950}, {950, 50},  {450, 950}};
    double clear_radius = 30;   // r_clear
};

struct UrbanTerrain {
    Dgm physical;
    std::vector<Building> buildings;  // in draw order
};

// Throws std::invalid_argument for an inconsistent layout (lots smaller than a footprint, ...).
UrbanTerrain generate_urban(const UrbanParams& p = {});

// The dilation half-width of a UAV radius: w_d = ceil(R).
int dilation_half_width(double radius);

}  // namespace mh::uav
