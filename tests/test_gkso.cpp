// GKSO (optimizers/gkso.cpp) against ../shared/specs/algorithms/GKSO.md: the
// schedules of section 8.4, the smell strength, the iteration horizon, the
// evaluations per stage and per iteration (3N to 4N), the order of the
// stages (an independent replay of stages 1-3 on the evaluation stream), the
// reuse alternative, stage 1 divided by it, the exact zero of stage 2 when
// row 1 is the best, and the sanity numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "optimizers/gkso.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"
#include "tests/support/test_problems.hpp"

namespace {

TEST(GksoSchedule, MatchesTheSpecTable) {
    // §8.4, T_max = 33; h is iterated from h0 = 0.1, updated before use.
    const mh::gkso::Settings s;
    struct Row {
        long long it;
        double h, p, beta, alpha;
    };
    const Row rows[] = {{1, 0.999800, 1.582663, 1.199944, 0.998418},
                        {2, -0.998400, 1.502816, 1.199555, 0.997105},
                        {16, -0.999227, 1.051013, 0.985036, 0.534276},
                        {33, 0.471744, 0.000000, 0.200000, 0.138042}};
    double h = s.h0;
    std::size_t next = 0;
    for (long long it = 1; it <= 33; ++it) {
        const auto sc = mh::gkso::schedule(it, 33, h, s);
        h = sc.h;
        if (next < 4 && rows[next].it == it) {
            EXPECT_NEAR(sc.h, rows[next].h, 1e-5) << it;
            EXPECT_NEAR(sc.p, rows[next].p, 1e-5) << it;
            EXPECT_NEAR(sc.beta, rows[next].beta, 1e-5) << it;
            EXPECT_NEAR(sc.alpha, rows[next].alpha, 1e-5) << it;
            ++next;
        }
    }
    EXPECT_EQ(next, 4u);
    EXPECT_EQ(mh::gkso::schedule(1, 33, 0.1, s).h, 1 - 2 * std::pow(0.1, 4));
    // The development-stage p: the 2 multiplies the whole sum.
    mh::gkso::Settings dev;
    dev.p_development = true;
    const double tau = 16.0 / 33.0, q = std::pow(tau, 0.25), c = std::pow(tau, 3);
    EXPECT_NEAR(mh::gkso::schedule(16, 33, 0.1, dev).p,
                2 * ((1 - q) + std::abs(1 - 2 * std::pow(0.1, 4)) * (q - c)), 1e-15);
}

TEST(GksoSchedule, SmellStrength) {
    EXPECT_DOUBLE_EQ(mh::gkso::smell(4, 0.5, 1.5), 3.0);                // 1.5 * 4^0.5
    EXPECT_DOUBLE_EQ(mh::gkso::smell(-8, 1.0 / 3.0, 1.5), 1.5);          // 1.5 * 2 * cos(pi/3)
    EXPECT_NEAR(mh::gkso::smell(-4, 0.5, 1.5), 0.0, 1e-15);             // cos(pi/2)
    EXPECT_EQ(mh::gkso::smell(0, 0.3, 1.5), 0.0);
    EXPECT_DOUBLE_EQ(mh::gkso::smell(1e6, 0.0, 1.5), 1.5);
}

TEST(GksoSchedule, IterationHorizon) {
    const mh::gkso::Settings s;
    EXPECT_EQ(mh::gkso::iterations(10000, 100, s), 33);
    EXPECT_EQ(mh::gkso::iterations(1001, 37, s), 8);
    EXPECT_EQ(mh::gkso::iterations(150, 100, s), 1);  // at least 1
    mh::gkso::Settings fixed;
    fixed.iterations = 100;
    EXPECT_EQ(mh::gkso::iterations(10000, 100, fixed), 100);
}

struct Record final : mh::EvalObserver {
    std::vector<std::vector<double>> xs;
    void on_evaluation(long long, std::span<const double> x, double) override { xs.emplace_back(x.begin(), x.end()); }
};

TEST(GksoEngine, StagesInOrderWithTheirEvaluationCounts) {
    for (bool origin : {true, false}) {
        mh::test::SpecSphere sphere(5, false);
        mh::test::ShiftedSphere shifted(5);
        const mh::Problem& p = origin ? static_cast<const mh::Problem&>(sphere) : shifted;
        const int n = 20;
        mh::EvalContext ctx(p, 31, {.max_fes = 1000000, .population = n});
        mh::gkso::Settings s;
        s.iterations = 25;
        mh::gkso::Engine e(ctx, s);
        std::vector<int> log;
        e.stage_log = &log;
        ASSERT_TRUE(e.initialise());
        EXPECT_EQ(ctx.used(), n);
        long long stage2_total = 0;
        for (long long it = 1; it <= e.t_max(); ++it) {
            const long long start = ctx.used();
            e.begin_iteration(it);
            long long u = ctx.used();
            ASSERT_TRUE(e.stage1());
            EXPECT_EQ(ctx.used() - u, n);
            u = ctx.used();
            ASSERT_TRUE(e.stage2());
            EXPECT_GE(ctx.used() - u, 0);
            EXPECT_LE(ctx.used() - u, n);
            stage2_total += ctx.used() - u;
            u = ctx.used();
            ASSERT_TRUE(e.stage3());
            EXPECT_EQ(ctx.used() - u, n);
            u = ctx.used();
            ASSERT_TRUE(e.stage4());
            EXPECT_EQ(ctx.used() - u, n);  // unchanged candidates are re-evaluated too
            e.end_iteration();
            EXPECT_GE(ctx.used() - start, 3 * n);
            EXPECT_LE(ctx.used() - start, 4 * n);
            EXPECT_EQ(e.best_fit(), ctx.best_value()) << "after a whole iteration the internal best is the best";
        }
        EXPECT_GT(stage2_total, 0) << "stage 2 evaluates its in-box candidates";
        // iterate() runs the same stages in the same order.
        std::vector<int> log2;
        mh::EvalContext c2(p, 31, {.max_fes = 1000000, .population = n});
        mh::gkso::Engine e2(c2, s);
        e2.stage_log = &log2;
        ASSERT_TRUE(e2.initialise());
        for (long long it = 1; it <= e2.t_max(); ++it) ASSERT_TRUE(e2.iterate(it));
        EXPECT_EQ(log2, log);
        for (std::size_t k = 0; k < log2.size(); ++k) ASSERT_EQ(log2[k], static_cast<int>(k % 5) + 1);
        EXPECT_EQ(c2.used(), ctx.used());
        EXPECT_EQ(c2.best_value(), ctx.best_value());
    }
}

// An independent transcription of §4 and stages 1-3 of iteration 1,
// compared with the evaluation stream of the registered optimizer. Returns
// how many stage-2 candidates were inside the box (hence evaluated).
int replay_first_iteration(std::uint64_t seed) {
    mh::test::ShiftedSphere p(3, -1, 1);
    int evaluated2 = 0;
    const int n = 6;
    const std::size_t d = 3;
    const long long max_fes = 1000;
    auto opt = mh::Registry::instance().create("GKSO");
    mh::EvalContext ctx(p, seed, {.max_fes = max_fes, .population = n});
    Record rec;
    ctx.add_observer(&rec);
    mh::run_optimizer(*opt, ctx);

    mh::Rng rep(seed);
    const double lb = -1, ub = 1;
    std::vector<std::vector<double>> x(n, std::vector<double>(d));
    std::vector<double> f(n);
    std::size_t k = 0;
    for (auto& xi : x)
        for (auto& v : xi) v = rep.uniform(lb, ub);
    for (int i = 0; i < n; ++i) {
        EXPECT_EQ(rec.xs[k++], x[static_cast<std::size_t>(i)]) << "initial " << i;
        f[static_cast<std::size_t>(i)] = p.evaluate(x[static_cast<std::size_t>(i)]);
    }
    std::vector<double> best;
    double fb = INFINITY;
    for (int i = 0; i < n; ++i)
        if (f[static_cast<std::size_t>(i)] <= fb) {
            fb = f[static_cast<std::size_t>(i)];
            best = x[static_cast<std::size_t>(i)];
        }
    auto accept = [&](std::size_t i, const std::vector<double>& y) {
        const double fy = p.evaluate(y);
        if (fy < f[i]) {
            f[i] = fy;
            x[i] = y;
        }
    };
    // Stage 1, it = 1: Y = clamp(x + lb + r (ub - lb)), one r per individual.
    for (std::size_t i = 0; i < n; ++i) {
        const double r = rep.uniform();
        std::vector<double> y(d);
        for (std::size_t j = 0; j < d; ++j) y[j] = std::clamp(x[i][j] + (lb + r * (ub - lb)), lb, ub);
        EXPECT_EQ(rec.xs[k++], y) << "stage 1, " << i;
        accept(i, y);
    }
    // Stage 2: the chain of candidates, evaluated only when inside the box.
    std::vector<double> prev(d);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = rep.uniform();
        const double s = 1.5 * std::pow(f[i], r);
        std::vector<double> y(d);
        bool inside = true;
        for (std::size_t j = 0; j < d; ++j) {
            const double g = s * (best[j] - x[i][j]);
            y[j] = i == 0 ? g : (g + prev[j]) / 2;
            inside = inside && y[j] >= lb && y[j] <= ub;
        }
        prev = y;
        if (inside) {
            EXPECT_EQ(rec.xs[k++], y) << "stage 2, " << i;
            accept(i, y);
            ++evaluated2;
        }
    }
    // Stage 3 with p of iteration 1 (T_max = floor(994 / 18) = 55).
    const double tau = 1.0 / 55.0;
    const double h = 1 - 2 * std::pow(0.1, 4);
    const double pp = 2 * (1 - std::pow(tau, 0.25)) + std::abs(h) * (std::pow(tau, 0.25) - std::pow(tau, 3));
    for (std::size_t i = 0; i < n; ++i) {
        const double lambda = rep.uniform() > 0.5 ? 1 : -1;
        std::vector<double> y(d);
        for (std::size_t j = 0; j < d; ++j) {
            const double rho = rep.uniform();
            const double dj = best[j] - x[i][j];
            y[j] = std::clamp(best[j] + rho * dj + lambda * pp * pp * dj, lb, ub);
        }
        EXPECT_EQ(rec.xs[k++], y) << "stage 3, " << i;
        accept(i, y);
    }
    // Stage 4 then evaluates all N, and iteration 2 begins with N stage-1 points.
    EXPECT_GE(rec.xs.size(), k + n);
    EXPECT_LE(ctx.used(), max_fes);
    EXPECT_GE(ctx.used(), n + 55 * 3 * n);  // 55 iterations of at least 3N, or the whole budget
    return evaluated2;
}

TEST(GksoRun, ReplayOfInitialisationAndStagesOneToThree) {
    // The small box keeps f = O(1), so stage 2 evaluates some of its candidates.
    int evaluated2 = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) evaluated2 += replay_first_iteration(seed);
    EXPECT_GT(evaluated2, 0);
}

TEST(GksoEngine, StageOneDividesByTheIteration) {
    // §5 stage 1: Y_i = x_i + (lb + r (ub - lb)) / it, divided as written. A
    // multiplication by a precomputed 1/it is not the same number: for
    // example 5 / 3 = 1.6666666666666667 but 5 * (1 / 3.) = 1.6666666666666665.
    EXPECT_NE(5.0 / 3.0, 5.0 * (1.0 / 3.0));
    // Replay the stage-1 draws (one r per individual, after the N D initial
    // draws) at it = 3, 6 and 7 and compare the candidates bit for bit.
    mh::test::Sphere p(10, -1, 1);
    const double lb = -1, ub = 1;
    const std::size_t n = 5, d = 10;
    int checked = 0, reciprocal_differs = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        mh::EvalContext ctx(p, seed, {.max_fes = 1000000, .population = static_cast<int>(n)});
        mh::gkso::Settings s;
        s.iterations = 10;
        mh::gkso::Engine e(ctx, s);
        ASSERT_TRUE(e.initialise());
        mh::Rng rep(seed);
        for (std::size_t k = 0; k < n * d; ++k) rep.uniform();
        for (long long it : {3, 6, 7}) {
            std::vector<std::vector<double>> x;
            for (std::size_t i = 0; i < n; ++i) x.emplace_back(e.x(i).begin(), e.x(i).end());
            e.begin_iteration(it);
            ASSERT_TRUE(e.stage1());
            for (std::size_t i = 0; i < n; ++i) {
                const double r = rep.uniform();
                for (std::size_t j = 0; j < d; ++j) {
                    const double step = lb + r * (ub - lb);
                    const double want = std::clamp(x[i][j] + step / static_cast<double>(it), lb, ub);
                    const double recip = std::clamp(x[i][j] + step * (1.0 / static_cast<double>(it)), lb, ub);
                    ASSERT_EQ(e.candidate(i)[j], want) << "seed " << seed << " it " << it << " i " << i << " j " << j;
                    ++checked;
                    reciprocal_differs += recip != want;
                }
            }
        }
    }
    EXPECT_EQ(checked, 10 * 3 * 5 * 10);
    EXPECT_GT(reciprocal_differs, 0) << "the cases must tell division from multiplication by 1/it";
}

TEST(GksoEngine, FirstRowBestGivesAnExactZeroInStageTwo) {
    // §7 item 3 and docs/algorithms/eo-aha-gkso.md: when row 1 is the best at
    // the end of an iteration, x_best = x_1, so the next stage-2 candidate is
    // Y_1 = s (x_best - x_1) = 0 exactly (no x_1 added), inside the box and
    // evaluated; on the origin sphere that is f = 0, the origin sphere's
    // exact zeros. Stage 1 cannot move a row that close to 0 (its step is a
    // whole box point / it).
    mh::test::SpecSphere p(4, false);
    int cases = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        mh::EvalContext ctx(p, seed, {.max_fes = 1000000, .population = 10});
        mh::gkso::Settings s;
        s.iterations = 40;
        mh::gkso::Engine e(ctx, s);
        ASSERT_TRUE(e.initialise());
        for (long long it = 1; it <= e.t_max(); ++it) {
            const bool row1_best = e.fit(0) == e.best_fit() && e.fit(0) > 0 && e.fit(0) < 1 &&
                                   std::equal(e.best().begin(), e.best().end(), e.x(0).begin());
            e.begin_iteration(it);
            ASSERT_TRUE(e.stage1());
            const long long before = ctx.used();
            ASSERT_TRUE(e.stage2());
            if (row1_best) {
                for (double v : e.candidate(0)) EXPECT_EQ(v, 0.0) << "seed " << seed << " it " << it;
                EXPECT_GE(ctx.used() - before, 1) << "the zero candidate is inside the box, so it is evaluated";
                EXPECT_EQ(e.fit(0), 0.0);
                ++cases;
                break;
            }
            ASSERT_TRUE(e.stage3());
            ASSERT_TRUE(e.stage4());
            e.end_iteration();
        }
    }
    EXPECT_GE(cases, 5) << "the seeds must reach the situation the test is about";
}

TEST(GksoRun, BudgetHorizonAndOverride) {
    mh::test::ShiftedSphere p(10);
    auto used = [&](long long max_fes, int n, const std::map<std::string, std::string>& ov) {
        auto opt = mh::Registry::instance().create("GKSO", ov);
        mh::EvalContext ctx(p, 3, {.max_fes = max_fes, .population = n});
        mh::run_optimizer(*opt, ctx);
        return ctx.used();
    };
    EXPECT_EQ(used(10000, 100, {}), 10000);  // 100 + 33 * (>= 300): always the whole budget here
    EXPECT_EQ(used(10000, 100, {{"iterations", "100"}}), 10000);  // cut after about 30 iterations
    const long long one = used(10000, 100, {{"iterations", "1"}});
    EXPECT_GE(one, 100 + 300);
    EXPECT_LE(one, 100 + 400);
    EXPECT_EQ(used(40, 100, {}), 40);    // only part of the initial population
    EXPECT_LE(used(1001, 37, {}), 1001);
}

TEST(GksoEngine, ReuseAlternativeSavesEvaluationsOnly) {
    // §7 item 6: reusing the stage-3 value of an unchanged stage-4 candidate
    // gives the same population as re-evaluating it, with fewer evaluations.
    mh::test::ShiftedSphere p(4);
    mh::gkso::Settings a, b;
    a.iterations = b.iterations = 6;
    b.reuse_unchanged = true;
    mh::EvalContext ca(p, 12, {.max_fes = 1000000, .population = 15});
    mh::EvalContext cb(p, 12, {.max_fes = 1000000, .population = 15});
    mh::gkso::Engine ea(ca, a), eb(cb, b);
    ASSERT_TRUE(ea.initialise());
    ASSERT_TRUE(eb.initialise());
    for (long long it = 1; it <= 6; ++it) {
        ASSERT_TRUE(ea.iterate(it));
        ASSERT_TRUE(eb.iterate(it));
    }
    for (std::size_t i = 0; i < 15; ++i) {
        EXPECT_EQ(ea.fit(i), eb.fit(i));
        EXPECT_EQ(std::vector<double>(ea.x(i).begin(), ea.x(i).end()),
                  std::vector<double>(eb.x(i).begin(), eb.x(i).end()));
    }
    EXPECT_LT(cb.used(), ca.used());
    EXPECT_GT(cb.used(), 15 + 6 * 30);  // stages 1 and 3 still cost 2N per iteration, stage 4 part of N
}

std::vector<double> finals(const mh::Problem& p, int seeds, const std::map<std::string, std::string>& ov = {},
                           long long max_fes = 10000) {
    std::vector<double> v;
    for (int s = 1; s <= seeds; ++s) {
        auto opt = mh::Registry::instance().create("GKSO", ov);
        mh::EvalContext ctx(p, static_cast<std::uint64_t>(s), {.max_fes = max_fes, .population = 100});
        mh::run_optimizer(*opt, ctx);
        v.push_back(ctx.best_value());
    }
    std::sort(v.begin(), v.end());
    return v;
}

TEST(GksoSanity, SphereAndShiftedSphere) {
    // §8.4, D = 10, N = 100, 10,000 evaluations, T_max = 33. Shifted sphere:
    // 0.37 +- 0.40 (0.063 .. 1.18) in the spec (with an unstated shift);
    // measured with the spec-style shift: median 0.29 (0.04 .. 2.9) over 30 seeds.
    const auto sh = finals(mh::test::SpecSphere(10, true), 5);
    for (double v : sh) {
        EXPECT_LT(v, 5);
        EXPECT_GT(v, 1e-3);  // no hidden origin pull on a shifted problem
    }
    EXPECT_GT(sh[2], 0.03);
    EXPECT_LT(sh[2], 1.5);
    // Origin sphere: the origin-directed stage 2 hits 0 exactly in several runs.
    const auto sph = finals(mh::test::SpecSphere(10, false), 5);
    for (double v : sph) EXPECT_LT(v, 1e-20);
    EXPECT_GE(std::count(sph.begin(), sph.end(), 0.0), 2);
}

TEST(GksoSanity, HundredIterationsSetting) {
    // The seed-like setting: T_max = 100 without an effective cap (about
    // 37,500 evaluations): 3.6e-6 in the spec; measured median 1.8e-7.
    const auto v = finals(mh::test::SpecSphere(10, true), 3, {{"iterations", "100"}}, 40000);
    EXPECT_LT(v[1], 1e-4);
    const auto w = finals(mh::test::ShiftedSphere(10), 3);
    for (double x : w) EXPECT_LT(x, 5);
}

}  // namespace
