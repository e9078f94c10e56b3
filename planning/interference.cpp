#include "planning/interference.hpp"

namespace mh::uav {
namespace {

std::vector<InterferenceUav> build(const double (&x)[15], const double (&y)[15], const double (&z)[15], double speed,
                                   double xlo, double xhi, double radius) {
    std::vector<InterferenceUav> v;
    for (int k = 0; k < 15; ++k) {
        InterferenceUav u;
        u.id = k + 1;
        u.start = {x[k], y[k], z[k]};
        u.velocity = {(k % 2 == 0 ? speed : -speed), 0, 0};  // odd-numbered UAVs move +x
        u.lo = {xlo, y[k], z[k]};
        u.hi = {xhi, y[k], z[k]};
        u.radius = radius;
        v.push_back(u);
    }
    return v;
}

}  // namespace

std::vector<InterferenceUav> scenario1_interference() {
    // Table 5a as printed (decimal points restored): x = 25.6 (3, 5, 7, 15, 13, 11, 10, 17, 9, 12, 14, 16, 8, 6, 4),
    // y = 76.8 + 25.6 (k - 1), the wavy altitudes in [80, 120].
    constexpr double x[15] = {76.8, 128, 179.2, 384, 332.8, 281.6, 256, 435.2, 230.4, 307.2, 358.4, 409.6, 204.8, 153.6, 102.4};
    constexpr double y[15] = {76.8, 102.4, 128, 153.6, 179.2, 204.8, 230.4, 256, 281.6, 307.2, 332.8, 358.4, 384, 409.6, 435.2};
    constexpr double z[15] = {80, 100, 120, 120, 100, 80, 80, 100, 120, 120, 100, 80, 80, 100, 120};
    return build(x, y, z, 5, 76.8, 435.2, 3);
}

std::vector<InterferenceUav> scenario2_interference() {
    // Table 5b: the same permutation times 50, y = 150 + 50 (k - 1), x limits [150, 850].
    constexpr double x[15] = {150, 250, 350, 750, 650, 550, 500, 850, 450, 600, 700, 800, 400, 300, 200};
    constexpr double y[15] = {150, 200, 250, 300, 350, 400, 450, 500, 550, 600, 650, 700, 750, 800, 850};
    constexpr double z[15] = {40, 50, 60, 60, 50, 40, 40, 50, 60, 60, 50, 40, 40, 50, 60};
    return build(x, y, z, 15, 150, 850, 5);
}

ScriptState script_step(const InterferenceUav& u, ScriptState s) noexcept {
    auto outside = [&](Vec3 c) {
        return c.x > u.hi.x + kScriptTolerance || c.x < u.lo.x - kScriptTolerance ||
               c.y > u.hi.y + kScriptTolerance || c.y < u.lo.y - kScriptTolerance ||
               c.z > u.hi.z + kScriptTolerance || c.z < u.lo.z - kScriptTolerance;
    };
    Vec3 c = s.position + s.velocity;
    if (outside(c)) {
        s.velocity = -1.0 * s.velocity;
        c = s.position + s.velocity;
    }
    return {c, s.velocity};
}

ScriptState script_state(const InterferenceUav& u, int t) noexcept {
    ScriptState s{u.start, u.velocity};
    for (int k = 0; k < t; ++k) s = script_step(u, s);
    return s;
}

}  // namespace mh::uav
