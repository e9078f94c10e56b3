// Property tests of the evaluator (../shared/specs/uav.md section 9.2) over
// random worlds and decisions, and a comparison of the optimised kernel with a
// plain reference implementation written directly from the formulas of
// section 3 (corridor(), Dgm::height(), Definition 1, square roots everywhere).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "optimizers/optimizer.hpp"
#include "optimizers/rng.hpp"
#include "planning/cost.hpp"
#include "planning/streams.hpp"

namespace {

using namespace mh::uav;

struct World {
    Dgm dgm;
    std::vector<Cylinder> cyl;
    Box box;
    PlanContext ctx;
    CostParams params;
};

World random_world(mh::Rng& rng, Profile profile) {
    World w;
    const int n = static_cast<int>(rng.integer(20, 90));
    w.dgm = Dgm(n, static_cast<int>(rng.integer(20, 90)));
    for (auto& v : w.dgm.values()) v = 0;
    for (int b = 0; b < 12; ++b) {  // random boxes of height 0..120
        const int i0 = static_cast<int>(rng.integer(1, w.dgm.nx())), j0 = static_cast<int>(rng.integer(1, w.dgm.ny()));
        const int wi = static_cast<int>(rng.integer(1, 15)), wj = static_cast<int>(rng.integer(1, 15));
        const double h = rng.uniform(0, 120);
        for (int i = i0; i <= std::min(w.dgm.nx(), i0 + wi); ++i)
            for (int j = j0; j <= std::min(w.dgm.ny(), j0 + wj); ++j) w.dgm.at(i, j) = std::max(w.dgm.at(i, j), h);
    }
    w.box = {{1, 1, 0}, {static_cast<double>(w.dgm.nx()), static_cast<double>(w.dgm.ny()), 120}};
    if (rng.uniform() < 0.1)  // some terrain below 0
        for (auto& v : w.dgm.values()) v -= 30;
    // Mostly over the grid or near its edge, sometimes far outside it.
    const double out = rng.uniform() < 0.1 ? 200 : 5;
    Vec3 p{rng.uniform(-out, w.dgm.nx() + out), rng.uniform(-out, w.dgm.ny() + out), rng.uniform(-40, 130)};
    w.ctx.position = p;
    w.ctx.start = {rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 100)};
    w.ctx.target = {rng.uniform(0, 300), rng.uniform(0, 300), rng.uniform(0, 100)};
    w.ctx.radius = rng.uniform(1, 6);
    const int nc = static_cast<int>(rng.integer(0, 6));
    for (int k = 0; k < nc; ++k)
        w.cyl.push_back({p.x + rng.uniform(-40, 40), p.y + rng.uniform(-40, 40), rng.uniform(1, 16)});
    const int nt = static_cast<int>(rng.integer(0, 6));
    for (int k = 0; k < nt; ++k) {
        const Vec3 a{p.x + rng.uniform(-30, 30), p.y + rng.uniform(-30, 30), p.z + rng.uniform(-20, 20)};
        const Vec3 b = rng.uniform() < 0.15 ? a : a + Vec3{rng.uniform(-15, 15), rng.uniform(-15, 15), rng.uniform(-5, 5)};
        w.ctx.temporary.push_back({a, b, rng.uniform(1, 6), k});
    }
    w.params.profile = profile;
    return w;
}

struct Ref {
    double c1, c2, c3, c4, c5, c6;
};

// Straight from section 3 of the spec.
Ref reference(const World& w, Vec3 d) {
    const CostParams& p = w.params;
    const double Pi = p.punish, R = w.ctx.radius, rs = p.r_safe < 0 ? R : p.r_safe;
    const bool rc = p.profile == Profile::ReleasedCode;
    const Vec3 P = w.ctx.position, E = w.ctx.target, S = w.ctx.start, P1 = P + d;
    Ref r{};
    const double dref = std::max(norm(S - E), 1.0);
    const double k = rc ? 1 + 3 * norm_h(P - E) / std::max(norm_h(S - E), 1.0) : 1 + std::sqrt(norm(P1 - E) / dref);
    auto wk = [k](Vec3 v) { return std::sqrt(k * k * v.x * v.x + k * k * v.y * v.y + v.z * v.z); };
    r.c1 = (p.profile == Profile::PaperLiteral ? wk(d) : norm(d)) + wk(P1 - E);
    const double margin = rc ? 0 : R;
    auto pac = [&](Vec3 a, Vec3 v, double& c2, double& c3, double& c4) {
        Vec3 balls[21];
        corridor(a, v, balls);
        c2 = c3 = c4 = 0;
        for (const Vec3& o : balls) {
            const double dh = o.z - w.dgm.height(o.x, o.y);
            c2 += dh > p.h_safe ? 0 : dh > 0 ? (p.h_safe - dh) * Pi : 100 * (p.h_safe + std::abs(dh)) * Pi;
            for (const auto& c : w.cyl) {
                const double D = std::hypot(o.x - c.cx, o.y - c.cy);
                c3 += D > R + c.r + rs ? 0 : D > R + c.r ? Pi * D * D : Pi / std::max(D, 1e-6);
            }
            const double lo[3] = {w.box.lo.x, w.box.lo.y, w.box.lo.z}, hi[3] = {w.box.hi.x, w.box.hi.y, w.box.hi.z};
            const double a3[3] = {o.x, o.y, o.z};
            for (int ax = 0; ax < 3; ++ax) {
                if (a3[ax] < lo[ax] + margin) c4 += Pi * (lo[ax] + margin - a3[ax]);
                if (a3[ax] > hi[ax] - margin) c4 += Pi * (a3[ax] - hi[ax] + margin);
            }
        }
    };
    const Vec3 unit = (1.0 / norm(d)) * d;
    pac(P, rc ? p.motion.l_max * unit : d, r.c2, r.c3, r.c4);
    Vec3 balls[21];
    corridor(P, rc ? p.motion.l_max * unit : d, balls);
    for (const Vec3& o : balls)
        for (const auto& t : w.ctx.temporary)
            if (point_segment_distance(o, t.a, t.b) < p.l_safe + R + t.radius) r.c5 += Pi * Pi;
    for (int q = 1; q <= 10; ++q) {
        const double s = 0.5 * q / 10.0;
        double c2, c3, c4;
        pac(P1, rc ? (s * p.motion.l_max) * unit : s * d, c2, c3, c4);
        r.c6 += p.paw[static_cast<std::size_t>(q - 1)] * (c2 + c3 + c4);
    }
    return r;
}

void expect_close(double got, double want, const char* what, int trial) {
    EXPECT_NEAR(got, want, 1e-9 * std::max(1.0, std::abs(want))) << what << " trial " << trial;
}

constexpr Profile kProfiles[3] = {Profile::Paper, Profile::ReleasedCode, Profile::PaperLiteral};

TEST(UavCostProperties, KernelMatchesTheReferenceOnRandomWorlds) {
    mh::Rng rng(2024);
    int nonzero[6] = {};
    for (int trial = 0; trial < 600; ++trial) {
        const World w = random_world(rng, kProfiles[trial % 3]);
        const LocalPathCost f("t", w.dgm, w.cyl, w.box, w.ctx, w.params);
        for (int k = 0; k < 5; ++k) {
            const double x[3] = {rng.uniform(0, 12), rng.uniform(-0.5, 3.7), rng.uniform(-7, 7)};
            const Vec3 d = f.displacement_of(x);
            const CostTerms t = f.terms(x);
            const Ref r = reference(w, d);
            expect_close(t.c1, r.c1, "C1", trial);
            expect_close(t.c2, r.c2, "C2", trial);
            expect_close(t.c3, r.c3, "C3", trial);
            expect_close(t.c4, r.c4, "C4", trial);
            expect_close(t.c5, r.c5, "C5", trial);
            expect_close(t.c6, r.c6, "C6", trial);
            const double terms[6] = {t.c1, t.c2, t.c3, t.c4, t.c5, t.c6};
            for (int j = 0; j < 6; ++j) nonzero[j] += terms[j] > 0;
        }
    }
    // The random worlds exercise every term.
    for (int j = 0; j < 6; ++j) EXPECT_GT(nonzero[j], 100) << "C" << j + 1;
}

TEST(UavCostProperties, AvxAndGenericKernelsGiveTheSameBits) {
    mh::Rng rng(31);
    int compared = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const World w = random_world(rng, kProfiles[trial % 3]);
        const LocalPathCost f("t", w.dgm, w.cyl, w.box, w.ctx, w.params);
        for (int k = 0; k < 5; ++k) {
            const double x[3] = {rng.uniform(0, 12), rng.uniform(-0.5, 3.7), rng.uniform(-7, 7)};
            EXPECT_EQ(std::bit_cast<std::uint64_t>(f.evaluate(x)), std::bit_cast<std::uint64_t>(f.evaluate_generic(x)))
                << "trial " << trial << " (kernel " << LocalPathCost::kernel_isa() << ")";
            ++compared;
        }
    }
    EXPECT_EQ(compared, 2000);
    std::printf("evaluate() kernel: %s\n", std::string(LocalPathCost::kernel_isa()).c_str());
}

TEST(UavCostProperties, SignsLowerBoundAndStepLength) {
    mh::Rng rng(7);
    for (int trial = 0; trial < 300; ++trial) {
        const World w = random_world(rng, kProfiles[trial % 3]);
        const LocalPathCost f("t", w.dgm, w.cyl, w.box, w.ctx, w.params);
        for (int k = 0; k < 5; ++k) {
            const double x[3] = {rng.uniform(-20, 20), rng.uniform(-5, 5), rng.uniform(-20, 20)};
            const CostTerms t = f.terms(x);
            EXPECT_GE(t.c2, 0);
            EXPECT_GE(t.c3, 0);
            EXPECT_GE(t.c4, 0);
            EXPECT_GE(t.c5, 0);
            EXPECT_GE(t.c6, 0);
            EXPECT_GE(t.c1, norm(w.ctx.position - w.ctx.target) * (1 - 1e-12));
            const double l = norm(f.displacement_of(x));
            EXPECT_GE(l, 2 - 1e-12);
            EXPECT_LE(l, 10 + 1e-12);
        }
    }
}

TEST(UavCostProperties, BoundsAreNeverLeftUnpenalised) {
    mh::Rng rng(11);
    int outside_seen = 0, inside_seen = 0, probe_outside_seen = 0;
    for (int trial = 0; trial < 400; ++trial) {
        World w = random_world(rng, trial % 2 ? Profile::ReleasedCode : Profile::Paper);
        // No terrain or cylinders, so C6 is the probes' C4 part alone.
        for (auto& v : w.dgm.values()) v = -1000;
        w.cyl.clear();
        const LocalPathCost f("t", w.dgm, w.cyl, w.box, w.ctx, w.params);
        const bool rc = w.params.profile == Profile::ReleasedCode;
        const double m = rc ? 0 : w.ctx.radius;
        auto outside = [&](Vec3 o) {
            return o.x < w.box.lo.x + m || o.x > w.box.hi.x - m || o.y < w.box.lo.y + m || o.y > w.box.hi.y - m ||
                   o.z < w.box.lo.z + m || o.z > w.box.hi.z - m;
        };
        for (int k = 0; k < 5; ++k) {
            const double x[3] = {rng.uniform(2, 10), rng.uniform(0, kPi), rng.uniform(-kPi, kPi)};
            const Vec3 d = f.displacement_of(x);
            const Vec3 u = (1.0 / norm(d)) * d;
            const Vec3 main = rc ? 10.0 * u : d;
            Vec3 b[21];
            corridor(w.ctx.position, main, b);
            bool any = false;
            for (const auto& o : b) any = any || outside(o);
            bool probe_any = false;
            for (int q = 1; q <= 10; ++q) {
                corridor(w.ctx.position + d, rc ? (0.5 * q / 10 * 10.0) * u : (0.5 * q / 10) * d, b);
                for (const auto& o : b) probe_any = probe_any || outside(o);
            }
            const CostTerms t = f.terms(x);
            if (any) EXPECT_GT(t.c4, 0) << trial;
            else EXPECT_EQ(t.c4, 0) << trial;
            if (probe_any) EXPECT_GT(t.c6, 0) << trial;
            else EXPECT_EQ(t.c6, 0) << trial;
            outside_seen += any;
            inside_seen += !any;
            probe_outside_seen += probe_any;
        }
    }
    EXPECT_GT(outside_seen, 50);
    EXPECT_GT(inside_seen, 50);
    EXPECT_GT(probe_outside_seen, 50);
}

TEST(UavCostProperties, TemporaryObstaclesOnlyAddToC5) {
    mh::Rng rng(13);
    for (int trial = 0; trial < 200; ++trial) {
        World w = random_world(rng, kProfiles[trial % 3]);
        auto temps = w.ctx.temporary;
        w.ctx.temporary.clear();
        const double x[3] = {rng.uniform(2, 10), rng.uniform(0, kPi), rng.uniform(-kPi, kPi)};
        double prev = LocalPathCost("t", w.dgm, w.cyl, w.box, w.ctx, w.params).terms(x).c5;
        EXPECT_EQ(prev, 0);
        for (const auto& t : temps) {
            w.ctx.temporary.push_back(t);
            const double c5 = LocalPathCost("t", w.dgm, w.cyl, w.box, w.ctx, w.params).terms(x).c5;
            EXPECT_GE(c5, prev);
            prev = c5;
        }
    }
}

TEST(UavCostProperties, FarCylindersGiveNoC3) {
    mh::Rng rng(17);
    for (int trial = 0; trial < 200; ++trial) {
        World w = random_world(rng, kProfiles[trial % 3]);
        const double R = w.ctx.radius;
        w.cyl.clear();
        // Every ball is within 10 of P (main corridor) or 15 (probes): put the
        // axes farther than 15 + R + r + R_safe.
        for (int k = 0; k < 5; ++k) {
            const double r = rng.uniform(1, 15), a = rng.uniform(-kPi, kPi);
            const double dist = 15 + R + r + R + rng.uniform(1e-6, 30);
            w.cyl.push_back({w.ctx.position.x + dist * std::cos(a), w.ctx.position.y + dist * std::sin(a), r});
        }
        const LocalPathCost f("t", w.dgm, w.cyl, w.box, w.ctx, w.params);
        const double x[3] = {rng.uniform(2, 10), rng.uniform(0, kPi), rng.uniform(-kPi, kPi)};
        EXPECT_EQ(f.terms(x).c3, 0);
    }
}

TEST(UavCostProperties, RaisingEveryBallNeverIncreasesC2) {
    mh::Rng rng(19);
    for (int trial = 0; trial < 200; ++trial) {
        World w = random_world(rng, kProfiles[trial % 3]);
        const double x[3] = {rng.uniform(2, 10), rng.uniform(0, kPi), rng.uniform(-kPi, kPi)};
        double prev = LocalPathCost("t", w.dgm, w.cyl, w.box, w.ctx, w.params).terms(x).c2;
        for (int k = 0; k < 6; ++k) {
            w.ctx.position.z += rng.uniform(0, 15);
            const double c2 = LocalPathCost("t", w.dgm, w.cyl, w.box, w.ctx, w.params).terms(x).c2;
            EXPECT_LE(c2, prev) << trial;
            prev = c2;
        }
    }
}

TEST(UavCostProperties, DeterministicLocalPlanWithinTheBudget) {
    mh::Rng rng(23);
    const World w = random_world(rng, Profile::Paper);
    const LocalPathCost f("t", w.dgm, w.cyl, w.box, w.ctx, w.params);
    auto plan = [&](std::uint64_t seed) {
        auto opt = mh::Registry::instance().create("RandomSearch");
        mh::EvalContext ctx(f, seed, {.max_fes = 900, .population = 30});
        mh::run_optimizer(*opt, ctx);
        EXPECT_EQ(ctx.used(), 900);
        return std::pair{ctx.best_value(), std::vector<double>(ctx.best_point().begin(), ctx.best_point().end())};
    };
    const auto a = plan(plan_seed(12345, 1, 0)), b = plan(plan_seed(12345, 1, 0)), c = plan(plan_seed(12345, 1, 1));
    EXPECT_EQ(a, b);
    EXPECT_NE(a.second, c.second);
    // Two evaluators built from the same inputs give the same bits.
    const LocalPathCost g("t", w.dgm, w.cyl, w.box, w.ctx, w.params);
    EXPECT_EQ(f.evaluate(a.second), g.evaluate(a.second));
}

}  // namespace
