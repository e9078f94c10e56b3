// The Linnik step of DCS and SiMIDCS (../shared/specs/algorithms/DCS.md
// section 5.2, SiMIDCS.md section 5.4; the reference code's LnF3):
//
//   Z  = ln(u1 / u2)                                   Laplace(0, 1)
//   s  = sign(u3 - 0.5)                                +1 / -1 (0 iff u3 == 0.5)
//   R  = max(0, sin(pi a/2) tan(pi/2 (1 - a u4)) - cos(pi a/2))
//   Lk = sigma * s * Z * R^(1/a)                       a = 0.6180339887, sigma = 0.05
//
// Four fresh uniforms per call, drawn in the order u1, u2, u3, u4; u1 and u2
// from uniform_open() so that the logarithm is finite (spec pitfall 10/13).
// The `indicator` reading (DCS.md section 7 item 6, SiMIDCS.md item 21) uses
// s = [u3 >= 0.5] in {0, 1} instead of the sign, keeping the code's tangent.
#pragma once

#include <algorithm>
#include <cmath>

#include "optimizers/rng.hpp"

namespace mh::linnik {

inline constexpr double kAlpha = 0.6180339887;  // the value printed in the reference code
inline constexpr double kSigma = 0.05;

// The step as a pure function of its four uniforms.
inline double step_from_uniforms(double u1, double u2, double u3, double u4, bool indicator = false,
                                 double alpha = kAlpha, double sigma = kSigma) noexcept {
    constexpr double kHalfPi = Rng::kPi / 2;
    const double z = std::log(u1 / u2);
    const double s = indicator ? (u3 >= 0.5 ? 1.0 : 0.0) : (u3 > 0.5 ? 1.0 : (u3 < 0.5 ? -1.0 : 0.0));
    const double r = std::max(0.0, std::sin(kHalfPi * alpha) * std::tan(kHalfPi * (1.0 - alpha * u4)) -
                                       std::cos(kHalfPi * alpha));
    return sigma * s * z * std::pow(r, 1.0 / alpha);
}

// One Linnik step, drawing u1, u2 (open interval), u3, u4 from rng in this order.
inline double step(Rng& rng, bool indicator = false) noexcept {
    const double u1 = rng.uniform_open();
    const double u2 = rng.uniform_open();
    const double u3 = rng.uniform();
    const double u4 = rng.uniform();
    return step_from_uniforms(u1, u2, u3, u4, indicator);
}

}  // namespace mh::linnik
