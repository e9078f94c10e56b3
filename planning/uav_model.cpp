#include "planning/uav_model.hpp"

#include <algorithm>
#include <cassert>

namespace mh::uav {

double wrap_angle(double phi) noexcept {
    if (phi >= -kPi && phi <= kPi) return phi;
    const double two_pi = 2 * kPi;
    double w = phi - two_pi * std::floor((phi + kPi) / two_pi);
    // Rounding can leave w a hair outside; fold it back.
    if (w > kPi) w -= two_pi;
    if (w < -kPi) w += two_pi;
    return std::clamp(w, -kPi, kPi);
}

Decision clamp_decision(Decision d, const MotionLimits& limits) noexcept {
    return {std::clamp(d.l, limits.l_min, limits.l_max), std::clamp(d.theta, 0.0, kPi), wrap_angle(d.phi)};
}

Vec3 displacement(Decision d) noexcept {
    const double st = std::sin(d.theta);
    return {d.l * st * std::cos(d.phi), d.l * st * std::sin(d.phi), d.l * std::cos(d.theta)};
}

void corridor(Vec3 a, Vec3 d, std::span<Vec3> out) noexcept {
    assert(out.size() >= 2);
    const double last = static_cast<double>(out.size() - 1);
    for (std::size_t n = 0; n < out.size(); ++n) {
        const double f = static_cast<double>(n) / last;
        out[n] = {a.x + f * d.x, a.y + f * d.y, a.z + f * d.z};
    }
}

double point_segment_distance2(Vec3 o, Vec3 a, Vec3 b) noexcept {
    const Vec3 v = b - a;
    const double vv = dot(v, v);
    const Vec3 oa = o - a;
    if (vv == 0) return dot(oa, oa);
    const double t = dot(oa, v) / vv;
    if (t >= 0 && t <= 1) {
        const Vec3 e = o - (a + t * v);
        return dot(e, e);
    }
    const Vec3 ob = o - b;
    return std::min(dot(oa, oa), dot(ob, ob));
}

}  // namespace mh::uav
