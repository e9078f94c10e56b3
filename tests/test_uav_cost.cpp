// The local path evaluator against the exact values of
// ../shared/specs/uav.md section 9.1 (C1..C6, profiles, all terms at once).
// Defaults of section 9: Pi = 5000, H_safe = 20, N = 21, Q = 10, Pal = 0.5,
// L_safe = 3, R = 3, R_safe = R, Scenario 1 bounds [1, 513]^2 x [0, 256] and a
// flat 600 x 600 planning DGM at 0 unless stated.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "optimizers/rng.hpp"
#include "planning/cost.hpp"

namespace {

using namespace mh::uav;

void expect_rel(double got, double want, double rel = 1e-9) {
    EXPECT_NEAR(got, want, rel * std::max(1.0, std::abs(want))) << "want " << want;
}

const Box kS1{{1, 1, 0}, {513, 513, 256}};

struct Scene {
    Dgm dgm{600, 600, 0.0};
    std::vector<Cylinder> cylinders;
    PlanContext ctx;
    CostParams params;
    Scene(Vec3 p, Vec3 s, Vec3 e) {
        ctx.position = p;
        ctx.start = s;
        ctx.target = e;
        ctx.radius = 3;
    }
    explicit Scene(Vec3 p) : Scene(p, p, p + Vec3{100, 0, 0}) {}
    LocalPathCost make(Profile profile = Profile::Paper) const {
        CostParams q = params;
        q.profile = profile;
        return LocalPathCost("test", dgm, cylinders, kS1, ctx, q);
    }
    CostTerms terms(Vec3 d, Profile profile = Profile::Paper) const { return make(profile).terms_for_displacement(d); }
};

TEST(UavCostC1, ProfilesTable) {
    struct Row {
        Vec3 d;
        double paper, released, literal;
    };
    const Row rows[] = {{{10, 0, 0}, 185.3814968245, 370, 194.8683298051},
                        {{0, 0, 10}, 210.4986015099, 410.1249804749, 210.4986015099},
                        {{0, 10, 0}, 211.2478225956, 411.9950248448, 221.2727293888},
                        {{-5, 0, 0}, 217.5929830426, 425, 222.7164584256}};
    Scene s({0, 0, 0}, {0, 0, 0}, {100, 0, 0});
    for (const auto& r : rows) {
        expect_rel(s.terms(r.d).c1, r.paper);
        expect_rel(s.terms(r.d, Profile::ReleasedCode).c1, r.released);
        expect_rel(s.terms(r.d, Profile::PaperLiteral).c1, r.literal);
    }
}

TEST(UavCostC2, FlatGroundCases) {
    EXPECT_EQ(Scene({5.5, 5.5, 30}).terms({10, 0, 0}).c2, 0);
    expect_rel(Scene({5.5, 5.5, 15}).terms({10, 0, 0}).c2, 525000);
    expect_rel(Scene({5.5, 5.5, 0}).terms({10, 0, 0}).c2, 2.1e8);
    expect_rel(Scene({5.5, 5.5, 25}).terms({0, 0, -10}).c2, 137500);
    // |Delta| = 10: the released_code corridor is the same one.
    EXPECT_EQ(Scene({5.5, 5.5, 15}).terms({10, 0, 0}, Profile::ReleasedCode).c2,
              Scene({5.5, 5.5, 15}).terms({10, 0, 0}).c2);
    EXPECT_EQ(Scene({5.5, 5.5, 25}).terms({0, 0, -10}, Profile::ReleasedCode).c2,
              Scene({5.5, 5.5, 25}).terms({0, 0, -10}).c2);
}

TEST(UavCostC2, StepTerrainChecksTheCeilLookup) {
    Scene s({5.2, 5.5, 60});
    for (int i = 11; i <= 600; ++i)
        for (int j = 1; j <= 600; ++j) s.dgm.at(i, j) = 50;
    expect_rel(s.terms({10, 0, 0}).c2, 550000);
}

TEST(UavCostC3, SingleBallValuesOnAVerticalCorridor) {
    // A vertical corridor puts all 21 balls at the same horizontal distance D.
    const std::pair<double, double> cases[] = {{20, 0}, {16, 1280000}, {15, 1125000},
                                               {13, 384.6153846154}, {5, 1000}, {0, 5e9}};
    for (auto [D, v] : cases) {
        Scene s({200 + D, 200, 100});
        s.cylinders = {{200, 200, 10}};
        expect_rel(s.terms({0, 0, 10}).c3, 21 * v);
        expect_rel(s.terms({0, 0, 10}, Profile::ReleasedCode).c3, 21 * v);
    }
}

TEST(UavCostC3, CorridorInTheBand) {
    Scene s({14, -5, 50});
    s.cylinders = {{0, 0, 10}};
    expect_rel(s.terms({0, 10, 0}).c3, 21542500);
    EXPECT_EQ(s.terms({0, 10, 0}, Profile::ReleasedCode).c3, s.terms({0, 10, 0}).c3);
}

TEST(UavCostC4, BoundsWithMargin) {
    expect_rel(Scene({2, 100, 100}).terms({0, 10, 0}).c4, 210000);
    expect_rel(Scene({100, 100, 250}).terms({0, 0, 10}).c4, 262500);
    EXPECT_EQ(Scene({2, 100, 100}).terms({0, 10, 0}, Profile::ReleasedCode).c4, 0);  // no margin
    // Balls (0, 600, z), z = -11 .. -1: each the single-ball value at its z;
    // the last one is the spec's single ball (0, 600, -1): 5000 (4 + 90 + 4) = 490000.
    // paper: 21 (20000 + 450000) + 5000 sum(3 - z) = 9870000 + 945000
    expect_rel(Scene({0, 600, -11}).terms({0, 0, 10}).c4, 10815000);
    // released_code: 21 (5000 + 435000) + 5000 sum(-z) = 9240000 + 630000 (single ball: 445000)
    expect_rel(Scene({0, 600, -11}).terms({0, 0, 10}, Profile::ReleasedCode).c4, 9870000);
}

TEST(UavCostC5, SegmentThreshold) {
    Scene far({5, -20, 50});
    far.ctx.temporary = {{{0, 0, 50}, {10, 0, 50}, 3, 7}};
    EXPECT_EQ(far.terms({0, 10, 0}).c5, 0);
    Scene near({5, -15, 50});
    near.ctx.temporary = far.ctx.temporary;
    EXPECT_EQ(near.terms({0, 10, 0}).c5, 8 * 5000.0 * 5000.0);  // y = -9 is exactly 9: not penalised
    EXPECT_EQ(near.terms({0, 10, 0}, Profile::ReleasedCode).c5, 8 * 5000.0 * 5000.0);
}

TEST(UavCostC6, ProbesReachTheBand) {
    Scene s({100, 100, 100}, {100, 100, 100}, {300, 100, 100});
    s.cylinders = {{130, 100, 10}};
    const CostTerms p = s.terms({10, 0, 0});
    EXPECT_EQ(p.c3, 0);
    EXPECT_EQ(p.c2, 0);
    EXPECT_EQ(p.c4, 0);
    EXPECT_EQ(p.c5, 0);
    expect_rel(p.c6, 21998.03125);
    expect_rel(p.c1, 385.189092551);
    expect_rel(p.total, 22383.220342551);
    const CostTerms r = s.terms({10, 0, 0}, Profile::ReleasedCode);
    expect_rel(r.c1, 770);
    expect_rel(r.c6, 21998.03125);
    expect_rel(r.total, 22768.03125);
    const CostTerms l = s.terms({10, 0, 0}, Profile::PaperLiteral);
    expect_rel(l.c1, 394.935886896);
    expect_rel(l.total, 22392.967136896);
}

TEST(UavCostProfiles, ShortStepTellsThemApart) {
    Scene s({100, 100, 100}, {100, 100, 100}, {300, 100, 100});
    s.cylinders = {{120, 100, 10}};
    const CostTerms p = s.terms({5, 0, 0});
    expect_rel(p.c1, 392.547072167);
    expect_rel(p.c3, 6009375);
    expect_rel(p.c6, 2438295.016221474);
    expect_rel(p.total, 8448062.563293641);
    const CostTerms r = s.terms({5, 0, 0}, Profile::ReleasedCode);
    expect_rel(r.c1, 785);
    expect_rel(r.c3, 6551816.800590714);
    expect_rel(r.c6, 2143113.532042387);
    expect_rel(r.total, 8695715.3326331);
}

Scene all_terms_world() {
    Scene s({100, 100, 100}, {100, 100, 100}, {300, 100, 100});
    s.cylinders = {{130, 100, 10}};
    for (int i = 106; i <= 110; ++i)
        for (int j = 95; j <= 105; ++j) s.dgm.at(i, j) = 85;
    s.ctx.temporary = {{{105, 92, 100}, {105, 108, 100}, 3, 1}};
    return s;
}

TEST(UavCostAll, AllTermsAtOnce) {
    const Scene s = all_terms_world();
    const CostTerms t = s.terms({10, 0, 0});
    expect_rel(t.c1, 385.189092551);
    expect_rel(t.c2, 250000);
    EXPECT_EQ(t.c3, 0);
    EXPECT_EQ(t.c4, 0);
    expect_rel(t.c5, 525000000);
    expect_rel(t.c6, 24748.03125);
    expect_rel(t.total, 525275133.2203426);
    EXPECT_EQ(t.total, ((((t.c1 + t.c2) + t.c3) + t.c4) + t.c5) + t.c6);
    const CostTerms r = s.terms({10, 0, 0}, Profile::ReleasedCode);
    expect_rel(r.c1, 770);
    EXPECT_EQ(r.c2, t.c2);
    EXPECT_EQ(r.c5, t.c5);
    expect_rel(r.c6, t.c6);
    expect_rel(r.total, 525275518.03125);
}

TEST(UavCostProblem, DecisionPathMatchesTermsAndBatchIsBitIdentical) {
    const Scene s = all_terms_world();
    for (Profile prof : {Profile::Paper, Profile::ReleasedCode, Profile::PaperLiteral}) {
        const LocalPathCost f = s.make(prof);
        EXPECT_EQ(f.dim(), 3);
        EXPECT_EQ(f.lower()[0], 2);
        EXPECT_EQ(f.lower()[1], 0);
        EXPECT_EQ(f.lower()[2], -kPi);
        EXPECT_EQ(f.upper()[0], 10);
        EXPECT_EQ(f.upper()[1], kPi);
        EXPECT_EQ(f.upper()[2], kPi);
        EXPECT_FALSE(f.optimum().has_value());
        // (10, pi/2, 0) is (10, 0, 6e-16): the all-terms total to 1e-9.
        const double x[3] = {10, kPi / 2, 0};
        const CostTerms t = f.terms(x);
        EXPECT_EQ(f.evaluate(x), t.total);
        expect_rel(t.total, s.terms({10, 0, 0}, prof).total);
        // Many decisions, inside and outside the box: batch == single, bit for bit.
        mh::Rng rng(99);
        std::vector<double> xs;
        for (int i = 0; i < 157; ++i) {
            xs.push_back(rng.uniform(-1, 13));
            xs.push_back(rng.uniform(-1, 4.5));
            xs.push_back(rng.uniform(-8, 8));
        }
        std::vector<double> out(157);
        f.evaluate_batch(xs, out);
        for (int i = 0; i < 157; ++i) {
            const std::span<const double> xi(xs.data() + 3 * i, 3);
            EXPECT_EQ(out[static_cast<std::size_t>(i)], f.evaluate(xi)) << i;
            EXPECT_EQ(f.terms(xi).total, f.evaluate(xi)) << i;
        }
    }
}

TEST(UavCostProblem, ClampingAndNonFiniteDecisions) {
    const Scene s = all_terms_world();
    const LocalPathCost f = s.make();
    const double a[3] = {50, -3, 2 * kPi + 0.1}, b[3] = {10, 0, 0.1};
    EXPECT_EQ(f.evaluate(a), f.evaluate(b));  // l and theta clamped, phi wrapped (0.1 + 2 pi - 2 pi ~ 0.1)
    const double c[3] = {1, 1, 1}, d[3] = {2, 1, 1};
    EXPECT_EQ(f.evaluate(c), f.evaluate(d));
    const double nan3[3] = {std::nan(""), 1, 1};
    EXPECT_EQ(f.evaluate(nan3), std::numeric_limits<double>::infinity());
    EXPECT_THROW(f.terms(nan3), std::invalid_argument);
    EXPECT_THROW(f.terms_for_displacement({0, 0, 0}), std::invalid_argument);
    EXPECT_THROW(f.terms_for_displacement({11, 0, 0}), std::invalid_argument);
}

TEST(UavCostProblem, InvalidParametersAndContextAreRejected) {
    Scene s({100, 100, 100});
    s.params.balls = 1;
    EXPECT_THROW(s.make(), std::invalid_argument);
    s.params.balls = 21;
    s.params.probes = 12;
    EXPECT_THROW(s.make(), std::invalid_argument);
    s.params.probes = 10;
    s.params.punish = -1;
    try {
        s.make();
        ADD_FAILURE();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("punish"), std::string::npos) << e.what();
    }
    s.params.punish = 5000;
    s.ctx.radius = 0;
    EXPECT_THROW(s.make(), std::invalid_argument);
    s.ctx.radius = 3;
    s.ctx.position.x = std::numeric_limits<double>::infinity();
    EXPECT_THROW(s.make(), std::invalid_argument);
    EXPECT_EQ(parse_profile("released_code"), Profile::ReleasedCode);
    EXPECT_EQ(to_string(Profile::PaperLiteral), "paper_literal");
    EXPECT_THROW(parse_profile("mycost"), std::invalid_argument);
}

TEST(UavCostProblem, OnlyNearbyObjectsAreKept) {
    Scene s({100, 100, 100});
    s.cylinders = {{130, 100, 10}, {400, 400, 15}, {100, 141, 10}, {100, 143, 10}};
    s.ctx.temporary = {{{100, 118, 100}, {110, 118, 100}, 3, 1}, {{300, 300, 100}, {310, 300, 100}, 3, 2}};
    const LocalPathCost f = s.make();
    // Cylinders: reach 15, band edge R + r + R_safe = 16, 1 m slack: kept if <= 32 from P.
    // Segments (main corridor only): l_max + threshold 9 + 1 m slack: kept if < 20 from P.
    // reach 15; cylinder band edge R + r + R_safe = 16; 1 m slack: keep if <= 32.
    EXPECT_EQ(f.nearby_cylinders(), 1u);  // (130, 100) at 30; the others at 41, 43 and 424
    EXPECT_EQ(f.nearby_segments(), 1u);
}

}  // namespace
