// The Scenario 1 terrain generator ("field", ../shared/specs/uav.md section
// 1.5): a seeded diamond-square fractal on a (2^L + 1)^2 grid after the
// released CreateMap.m, shaped by an edge window, a separable 7-tap Gaussian
// and a height normalisation [D1].
#pragma once

#include <cstdint>
#include <vector>

#include "planning/dgm.hpp"

namespace mh::uav {

enum class HeightMode { Normalized, Linear };

struct FieldParams {
    int levels = 9;                 // L: the grid is 2^L + 1 cells a side (513)
    std::uint64_t seed = 2;         // terrain seed (all Table 6 end points on low ground)
    double corner = 2.0;            // c0: corner value and reference level of the fold |Z - c0|
    double amplitude = 2.0;         // d0: initial perturbation amplitude
    double roughness = 0.5;         // rho: amplitude factor per level
    double window_exponent = 0.2;   // w_exp of the edge window W(u) = (1 - cos 2 pi u)^w_exp
    bool smoothing = true;          // the Gaussian smoothing
    int smoothing_half_width = 3;   // 7 taps
    double smoothing_sigma = 5.0;   // sigma of the Gaussian
    HeightMode height_mode = HeightMode::Normalized;
    double peak = 140.0;            // H_peak: the highest hill in `normalized` mode
    double plain = 0.2;             // p_plain: fraction of the raw maximum flattened to 0
    double linear_scale = 120.0;    // A: the scale of `linear` mode (the released code's value)
    double cap = 256.0;             // H_cap: final clamp to [0, cap]
};

// The fractal Z after diamond-square, 0-based, first index x: z[i * n + j].
// Throws std::invalid_argument for levels outside [1, 14].
std::vector<double> diamond_square(int levels, std::uint64_t seed, double corner, double amplitude,
                                   double roughness);

struct FieldTerrain {
    Dgm dgm;
    double relief_max = 0;  // r_max: maximum of the (smoothed) raw relief
};

// The whole pipeline; throws std::invalid_argument for invalid parameters.
FieldTerrain generate_field(const FieldParams& p = {});

}  // namespace mh::uav
