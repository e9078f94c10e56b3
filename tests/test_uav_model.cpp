// UAV model (../shared/specs/uav.md section 2), Definition 1 distances, the
// per-plan stream derivation (1.4) and the interference kinematics (5.3, 9.1).
#include <gtest/gtest.h>

#include <cmath>

#include "planning/interference.hpp"
#include "planning/obstacles.hpp"
#include "planning/streams.hpp"
#include "planning/uav_model.hpp"

namespace {

using namespace mh::uav;

void expect_rel(double got, double want, double rel = 1e-9) {
    EXPECT_NEAR(got, want, rel * std::max(1.0, std::abs(want))) << "want " << want;
}

TEST(UavMotion, DisplacementExactValues) {
    Vec3 d = displacement({4, kPi / 3, kPi / 4});
    expect_rel(d.x, 2.449489742783178);
    expect_rel(d.y, 2.449489742783178);
    expect_rel(d.z, 2);
    d = displacement({10, kPi / 2, 0});
    expect_rel(d.x, 10);
    EXPECT_EQ(d.y, 0);
    EXPECT_NEAR(d.z, 6.1e-16, 1e-16);
    d = displacement({5, 0, 1.234});
    EXPECT_EQ(d.x, 0);
    EXPECT_EQ(d.y, 0);
    EXPECT_EQ(d.z, 5);
    d = displacement({5, kPi, 0});
    EXPECT_NEAR(d.x, 0, 1e-15);
    EXPECT_EQ(d.y, 0);
    EXPECT_EQ(d.z, -5);
}

TEST(UavMotion, ClampAndWrap) {
    const MotionLimits lim;
    auto c = clamp_decision({0.5, -1, 4}, lim);
    EXPECT_EQ(c.l, 2);
    EXPECT_EQ(c.theta, 0);
    expect_rel(c.phi, 4 - 2 * kPi);
    c = clamp_decision({11, 4, -4}, lim);
    EXPECT_EQ(c.l, 10);
    EXPECT_EQ(c.theta, kPi);
    expect_rel(c.phi, -4 + 2 * kPi);
    c = clamp_decision({5, 1, kPi}, lim);  // inside: unchanged
    EXPECT_EQ(c.phi, kPi);
    EXPECT_EQ(wrap_angle(-kPi), -kPi);
    expect_rel(wrap_angle(7 * kPi + 0.25), -kPi + 0.25);
    for (double phi : {-100.0, -7.5, 3.2, 50.0, 1e6}) {
        const double w = wrap_angle(phi);
        EXPECT_GE(w, -kPi);
        EXPECT_LE(w, kPi);
        EXPECT_NEAR(std::remainder(w - phi, 2 * kPi), 0, 1e-9);
    }
}

TEST(UavCorridor, TwentyOneBallsBothEndsIncluded) {
    Vec3 b[21];
    corridor({1, 2, 3}, {10, -4, 2}, b);
    EXPECT_EQ(b[0], (Vec3{1, 2, 3}));
    EXPECT_EQ(b[20], (Vec3{11, -2, 5}));
    expect_rel(b[10].x, 6);
    expect_rel(b[10].y, 0);
    expect_rel(b[10].z, 4);
    for (int n = 1; n < 21; ++n) expect_rel(norm(b[n] - b[n - 1]), norm(Vec3{10, -4, 2}) / 20);
}

TEST(UavDefinition1, PointToSegmentDistances) {
    const Vec3 a{0, 0, 0}, b{10, 0, 0};
    expect_rel(point_segment_distance({5, 3, 0}, a, b), 3);
    expect_rel(point_segment_distance({-4, 3, 0}, a, b), 5);
    expect_rel(point_segment_distance({13, 4, 0}, a, b), 5);
    expect_rel(point_segment_distance({1, 1, 4}, {1, 1, 1}, {1, 1, 1}), 3);
    expect_rel(point_segment_distance({3, 4, 5}, {0, 0, 0}, {0, 0, 10}), 5);  // the RC bug gives 7.0711
    EXPECT_EQ(point_segment_distance({2, 2, 2}, {0, 0, 0}, {4, 4, 4}), 0);
    for (Vec3 o : {Vec3{5, 3, 0}, Vec3{-4, 3, 1}, Vec3{13, 4, -2}, Vec3{3, 4, 5}})
        for (auto [p, q] : {std::pair{a, b}, std::pair{Vec3{0, 0, 0}, Vec3{0, 0, 10}}, std::pair{Vec3{1, 2, 3}, Vec3{-3, 7, 0}}})
            EXPECT_EQ(point_segment_distance(o, p, q), point_segment_distance(o, q, p));
}

TEST(UavStreams, SeedDerivationConformance) {
    // Values from an independent implementation of section 1.4 (Python, mod 2^64).
    EXPECT_EQ(plan_seed(0, 0, 0), 0x07FDD88AB03A824DULL);
    EXPECT_EQ(plan_seed(12345, 1, 0), 0xE85CA6BBA519F88FULL);
    EXPECT_EQ(plan_seed(12345, 1, 7), 0xAEDBCDA562E9A349ULL);
    EXPECT_EQ(plan_seed(0xCBF29CE484222325ULL, 120, 99), 0x489390DD662B7CD6ULL);
    static_assert(plan_seed(0, 0, 0) == 0x07FDD88AB03A824DULL);
    EXPECT_EQ(mh::fnv1a64("RandomSearch/scenario1/0"), 0xC1CB8B0E8D92A6C3ULL);
    // A stream depends on (base, u, t) only.
    EXPECT_NE(plan_seed(1, 2, 3), plan_seed(1, 3, 2));
    EXPECT_NE(plan_seed(1, 2, 3), plan_seed(2, 2, 3));
}

TEST(UavInterference, Scenario1Kinematics) {
    const auto s1 = scenario1_interference();
    ASSERT_EQ(s1.size(), 15u);
    EXPECT_EQ(s1[1].start, (Vec3{128, 102.4, 100}));
    EXPECT_EQ(s1[7].start, (Vec3{435.2, 256, 100}));
    EXPECT_EQ(s1[14].start, (Vec3{102.4, 435.2, 120}));
    const auto& i1 = s1[0];
    ScriptState s{i1.start, i1.velocity};
    int reversals_seen = 0, first = 0, second = 0;
    for (int t = 0; t < 150; ++t) {
        if (t == 71) { EXPECT_NEAR(s.position.x, 431.8, 1e-9); }
        if (t == 72) { EXPECT_NEAR(s.position.x, 426.8, 1e-9); }
        if (t == 73) { EXPECT_NEAR(s.position.x, 421.8, 1e-9); }
        const ScriptState n = script_step(i1, s);
        if (n.velocity.x != s.velocity.x) {
            ++reversals_seen;
            (first == 0 ? first : second) = t;
        }
        EXPECT_NEAR(norm(n.position - s.position), 5, 1e-9);
        EXPECT_GE(n.position.x, i1.lo.x - 1e-9);
        EXPECT_LE(n.position.x, i1.hi.x + 1e-9);
        s = n;
    }
    EXPECT_EQ(first, 71);
    EXPECT_EQ(second, 142);
    EXPECT_EQ(reversals_seen, 2);
}

TEST(UavInterference, Scenario2Kinematics) {
    const auto s2 = scenario2_interference();
    ASSERT_EQ(s2.size(), 15u);
    const auto& i13 = s2[12];
    EXPECT_EQ(i13.start, (Vec3{400, 750, 40}));
    EXPECT_EQ(script_state(i13, 30).position.x, 850);  // exactly on the limit: allowed
    EXPECT_EQ(script_state(i13, 31).position.x, 835);
    std::vector<int> rev;
    ScriptState s{i13.start, i13.velocity};
    for (int t = 0; t < 130; ++t) {
        const ScriptState n = script_step(i13, s);
        if (n.velocity.x != s.velocity.x) rev.push_back(t);
        EXPECT_NEAR(norm(n.position - s.position), 15, 1e-9);
        s = n;
    }
    EXPECT_EQ(rev, (std::vector<int>{30, 76, 122}));
    EXPECT_EQ(script_state(s2[0], 46).position.x, 840);
    EXPECT_EQ(script_state(s2[0], 47).position.x, 825);
}

TEST(UavObstacles, Table4Decoded) {
    const auto c = scenario1_cylinders();
    ASSERT_EQ(c.size(), 13u);
    EXPECT_EQ(c[6].cx, 333.45);
    EXPECT_EQ(c[6].cy, 184.68);  // obstacle 7 breaks the pattern; kept
    EXPECT_EQ(c[8].cx, 256.5);
    EXPECT_EQ(c[8].cy, 256.5);
    for (const auto& o : c) EXPECT_EQ(o.r, 15.39);
}

}  // namespace
