// The UAV model of ../shared/specs/uav.md section 2: a ball of radius R, the
// motion model (l, theta, phi) -> displacement, the 21-ball security corridor,
// and the point-to-segment distance of Definition 1 (section 3.5).
#pragma once

#include <cmath>
#include <span>

namespace mh::uav {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};
constexpr Vec3 operator+(Vec3 a, Vec3 b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator*(double s, Vec3 a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
constexpr bool operator==(Vec3 a, Vec3 b) noexcept { return a.x == b.x && a.y == b.y && a.z == b.z; }
constexpr double dot(Vec3 a, Vec3 b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(Vec3 a) noexcept { return std::sqrt(dot(a, a)); }
// The horizontal norm sqrt(x^2 + y^2).
inline double norm_h(Vec3 a) noexcept { return std::sqrt(a.x * a.x + a.y * a.y); }

// The axis-aligned region box [LBx, UBx] x [LBy, UBy] x [LBh, UBh] (section 1.1).
struct Box {
    Vec3 lo, hi;
};

inline constexpr double kPi = 3.14159265358979323846;

// The decision vector of one step (section 2.2).
struct Decision {
    double l = 0;      // step length (speed per step)
    double theta = 0;  // polar angle from +z, [0, pi]
    double phi = 0;    // azimuth from +x toward +y, [-pi, pi]
};

// The step-length box [l_min, l_max] (spec: [2, 10]).
struct MotionLimits {
    double l_min = 2;
    double l_max = 10;
};

// phi wrapped into [-pi, pi]; values already inside are returned unchanged.
double wrap_angle(double phi) noexcept;

// Section 3.8: l clamped to [l_min, l_max], theta to [0, pi], phi wrapped.
Decision clamp_decision(Decision d, const MotionLimits& limits) noexcept;

// Eqs. 5-8: (l sin(theta) cos(phi), l sin(theta) sin(phi), l cos(theta)); no clamping.
Vec3 displacement(Decision d) noexcept;

// corridor(a, d): the n-th of `out.size()` (= N >= 2) ball centres is
// a + ((n-1)/(N-1)) d, n = 1..N, both end points included (section 2.3).
void corridor(Vec3 a, Vec3 d, std::span<Vec3> out) noexcept;

// Definition 1: distance from o to the segment [a, b]; a degenerate segment
// (a == b) gives |o - a|. The squared form is what the evaluator compares.
double point_segment_distance2(Vec3 o, Vec3 a, Vec3 b) noexcept;
inline double point_segment_distance(Vec3 o, Vec3 a, Vec3 b) noexcept {
    return std::sqrt(point_segment_distance2(o, a, b));
}

}  // namespace mh::uav
