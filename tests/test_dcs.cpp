// DCS (../shared/specs/algorithms/DCS.md): role split, lambda_t schedule and
// its two clocks, the two boundary rules, the partner sampling, eta, and the
// sanity numbers of section 8.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "optimizers/dcs_common.hpp"
#include "optimizers/linnik.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"

namespace {

using mh::test::Sphere;

double median_best(const mh::Problem& p, long long max_fes, int n, int seeds,
                   const std::map<std::string, std::string>& o = {}) {
    std::vector<double> v;
    for (int s = 1; s <= seeds; ++s) {
        auto opt = mh::Registry::instance().create("DCS", o);
        mh::EvalContext ctx(p, static_cast<std::uint64_t>(s), {.max_fes = max_fes, .population = n});
        mh::run_optimizer(*opt, ctx);
        EXPECT_EQ(ctx.used(), max_fes);
        v.push_back(ctx.best_value());
    }
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

TEST(DCS, RoleSplit) {
    // N_H = max(6, round(N * 0.618 / 3)): 21 of 100 (20.60), 6 of 30 (6.18), 10 of 50 (10.30).
    EXPECT_EQ(mh::dcs::high_count(100), 21);
    EXPECT_EQ(mh::dcs::high_count(30), 6);
    EXPECT_EQ(mh::dcs::high_count(50), 10);
    EXPECT_EQ(mh::dcs::high_count(10), 6);
    EXPECT_EQ(mh::dcs::high_count(200), 41);  // 41.20
    EXPECT_NEAR(mh::dcs::kGoldenRatio, 0.6180339887498949, 1e-15);
    EXPECT_NEAR(mh::dcs::phi(1, 100), 0.25 + 0.55 * 0.1, 1e-15);
    EXPECT_NEAR(mh::dcs::phi(100, 100), 0.8, 1e-15);
}

TEST(DCS, LambdaScheduleAndClocks) {
    // Reference clock: p_t = (FE_start - N)/max_fes; N = 100, max_fes = 10000, full iterations.
    for (int t = 1; t <= 99; ++t) {
        const long long fe_start = 100 + (t - 1) * 100LL;
        const double p = mh::dcs::progress_fes(fe_start, 100, 10000);
        EXPECT_DOUBLE_EQ(p, (t - 1) / 100.0);
        EXPECT_NEAR(mh::dcs::lambda(p), 0.1 + 0.518 * (1 - std::sqrt((t - 1) / 100.0)), 1e-15);
    }
    EXPECT_DOUBLE_EQ(mh::dcs::lambda(mh::dcs::progress_fes(100, 100, 10000)), 0.618);  // first iteration
    EXPECT_NEAR(mh::dcs::lambda(0.01), 0.5662, 1e-15);
    // Seed clock: t / T_max with T_max = floor(max_fes / N).
    EXPECT_NEAR(mh::dcs::lambda(mh::dcs::progress_iteration(1, 100)), 0.5662, 1e-15);
    EXPECT_NEAR(mh::dcs::lambda(mh::dcs::progress_iteration(25, 100)), 0.1 + 0.518 * 0.5, 1e-15);
    EXPECT_DOUBLE_EQ(mh::dcs::lambda(mh::dcs::progress_iteration(100, 100)), 0.1);
}

TEST(DCS, BoundaryRules) {
    const std::vector<double> lb = {-100, -100, -100, -5}, ub = {100, 100, 100, 5};
    const std::vector<double> parent = {-90, 10, 95, 4};
    std::vector<double> v = {-150, 50, 130, 5};
    mh::dcs::repair_parent_midpoint(v, parent, lb, ub);
    EXPECT_EQ(v, (std::vector<double>{-95, 50, 97.5, 5}));  // a coordinate on the bound is kept
    v = {-150, 50, 130, 5};
    mh::dcs::repair_clip(v, lb, ub);
    EXPECT_EQ(v, (std::vector<double>{-100, 50, 100, 5}));
}

TEST(DCS, BoundaryRuleIsWiredIn) {
    // Optimum at the upper corner: many trials overshoot ub. Clipping puts them
    // exactly on ub; the parent midpoint never reaches it.
    Sphere p(5, -100, 100, 100);
    struct OnBound final : mh::EvalObserver {
        long long hits = 0;
        void on_evaluation(long long, std::span<const double> x, double) override {
            for (double v : x) hits += v == 100.0;
        }
    };
    for (const char* rule : {"parent-midpoint", "clip"}) {
        auto opt = mh::Registry::instance().create("DCS", {{"bound_rule", rule}});
        mh::EvalContext ctx(p, 2, {.max_fes = 3000, .population = 30});
        OnBound w;
        ctx.add_observer(&w);
        mh::run_optimizer(*opt, ctx);
        if (std::string(rule) == "clip") EXPECT_GT(w.hits, 100);
        else EXPECT_EQ(w.hits, 0);
    }
}

TEST(DCS, PartnerSamplingExcludesAndNeverLoopsForever) {
    mh::Rng rng(3);
    std::vector<int> count(8, 0);
    for (int k = 0; k < 7000; ++k) {
        const int r = mh::dcs::pick_rank(rng, 1, 7, 7, {2, 5, 5});
        ASSERT_TRUE(r >= 1 && r <= 7 && r != 2 && r != 5);
        ++count[static_cast<std::size_t>(r)];
    }
    for (int r : {1, 3, 4, 6, 7}) EXPECT_NEAR(count[static_cast<std::size_t>(r)], 1400, 150) << r;
    // No candidate left: the last exclusion is dropped; an empty pool is the whole range.
    for (int k = 0; k < 50; ++k) {
        EXPECT_EQ(mh::dcs::pick_rank(rng, 1, 3, 3, {1, 2}), 3);
        EXPECT_EQ(mh::dcs::pick_rank(rng, 1, 2, 2, {1, 2}), 2);
        const int r = mh::dcs::pick_rank(rng, 7, 5, 5, {1, 2, 3});
        EXPECT_TRUE(r == 4 || r == 5);
    }
    // Rejection: one below() per draw, like the reference's while-loop.
    mh::Rng a(11), b(11);
    const int r = mh::dcs::pick_rank(a, 1, 10, 10, {});
    EXPECT_EQ(r, 1 + static_cast<int>(b.below(10)));
}

TEST(DCS, EtaDistribution) {
    mh::Rng rng(17);
    const double phi1 = mh::dcs::phi(1, 100);    // 0.305 < 0.5: eta in {0, 0.5}
    const double phi100 = mh::dcs::phi(100, 100);  // 0.8
    int half = 0, n = 20000;
    std::map<double, int> hist;
    for (int k = 0; k < n; ++k) {
        const double e = mh::dcs::draw_eta(rng, phi1);
        ASSERT_TRUE(e == 0.0 || e == 0.5);
        half += e == 0.5;
        ++hist[mh::dcs::draw_eta(rng, phi100)];
    }
    EXPECT_NEAR(half / double(n), phi1, 0.015);
    // phi = 0.8: P(round = 1) = 1 - 0.5/0.8 = 0.375, P(coin) = 0.8, independent.
    EXPECT_NEAR(hist[1.0] / double(n), 0.375 * 0.8, 0.015);
    EXPECT_NEAR(hist[0.0] / double(n), 0.625 * 0.2, 0.015);
}

TEST(DCS, SanitySphere) {
    Sphere p10(10, -100, 100);
    const double med10 = median_best(p10, 10000, 100, 5);
    Sphere p3(3, -100, 100);
    const double med3 = median_best(p3, 900, 30, 9);
    const double seed10 = median_best(p10, 10000, 100, 5, {{"bound_rule", "clip"}, {"lambda_clock", "iteration"}});
    std::printf("DCS sphere medians: D=10 %.3g (seed variant %.3g), D=3 N=30 %.3g\n", med10, seed10, med3);
    // Spec 8.2: ~1e-4 (median 1.1e-4, 1e-5 .. 6e-4); worse than 1e-2 or better than 1e-7 is suspicious.
    EXPECT_GT(med10, 1e-7);
    EXPECT_LT(med10, 1e-2);
    EXPECT_GT(seed10, 1e-7);
    EXPECT_LT(seed10, 1e-2);
    // D = 3, N = 30, 900 evaluations: ~1e-2 (median 7e-3).
    EXPECT_GT(med3, 1e-5);
    EXPECT_LT(med3, 1.0);
}

TEST(DCS, PaperSwitchesRun) {
    Sphere p(5, -10, 10);
    const std::vector<std::map<std::string, std::string>> variants = {
        {{"low_vector", "true"}}, {{"linnik_indicator", "true"}}, {{"pairing", "paper"}}};
    const double base = median_best(p, 2000, 20, 1);
    for (const auto& v : variants) {
        const double b = median_best(p, 2000, 20, 1, v);
        EXPECT_TRUE(std::isfinite(b));
        EXPECT_NE(b, base) << v.begin()->first;
    }
}

TEST(DCS, StrictGreedyMattersOnPlateaus) {
    // Ties f(v) == f_i are rare on a continuous problem; on a staircase they are
    // common, and accepting them (reference) or not (paper) changes the run.
    class Staircase final : public mh::Problem {
    public:
        Staircase() : Problem("staircase", std::vector<double>(4, -10.0), std::vector<double>(4, 10.0), 0.0) {}
        double evaluate(std::span<const double> x) const override {
            double s = 0;
            for (double v : x) s += std::floor(std::fabs(v));
            return s;
        }
        void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
            for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * 4, 4));
        }
    } p;
    struct Sum final : mh::EvalObserver {
        double s = 0;
        void on_evaluation(long long, std::span<const double> x, double) override {
            for (double v : x) s += v;
        }
    };
    double sums[2];
    for (int strict = 0; strict < 2; ++strict) {
        auto opt = mh::Registry::instance().create("DCS", {{"strict_greedy", strict ? "true" : "false"}});
        mh::EvalContext ctx(p, 6, {.max_fes = 1000, .population = 20});
        Sum w;
        ctx.add_observer(&w);
        mh::run_optimizer(*opt, ctx);
        sums[strict] = w.s;
    }
    EXPECT_NE(sums[0], sums[1]);
}

// The first iteration written out step by step from DCS.md sections 4 and 5.3
// (reference rules, pc = 1 so rank N is regenerated), against the trials the
// optimizer evaluates: pins the draw order of all three roles and the repair.
TEST(DCS, ReplayOfTheFirstIteration) {
    const int n = 10, d = 3;  // N_H = 6: ranks 1-6 High, 7-9 Average, 10 Low
    Sphere p(d, -3, 3, 2.5);  // optimum near the upper bound: repairs happen
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        mh::Rng rng(seed);
        std::vector<std::vector<double>> X(n, std::vector<double>(d));
        std::vector<double> f(n);
        for (auto& x : X)
            for (double& v : x) v = -3 + rng.uniform() * 6;
        for (int i = 0; i < n; ++i) f[static_cast<std::size_t>(i)] = p.evaluate(X[static_cast<std::size_t>(i)]);
        std::vector<int> idx(n);
        for (int i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
        std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return f[static_cast<std::size_t>(a)] < f[static_cast<std::size_t>(b)]; });
        auto Xs = X;
        auto fs = f;
        for (int r = 0; r < n; ++r) {
            Xs[static_cast<std::size_t>(r)] = X[static_cast<std::size_t>(idx[static_cast<std::size_t>(r)])];
            fs[static_cast<std::size_t>(r)] = f[static_cast<std::size_t>(idx[static_cast<std::size_t>(r)])];
        }
        X = Xs;
        f = fs;
        int g = 1;  // 1-based
        const double lambda = 0.618;  // p_1 = (N - N)/max_fes = 0
        auto pick = [&](int lo, int hi, std::initializer_list<int> ex) {
            for (;;) {
                const int r = lo + static_cast<int>(rng.below(static_cast<std::size_t>(hi - lo + 1)));
                if (std::find(ex.begin(), ex.end(), r) == ex.end()) return r;
            }
        };
        std::vector<double> expect;
        for (int rank = 1; rank <= n; ++rank) {
            const auto& xi = X[static_cast<std::size_t>(rank - 1)];
            const double phi = 0.25 + 0.55 * std::sqrt(double(rank) / n);
            const double ua = rng.uniform(), ub = rng.uniform();
            const double eta = (std::round(ua * phi) + (ub <= phi)) / 2;
            const int jr = static_cast<int>(rng.below(d));
            std::vector<double> v = xi;
            if (rank == n && rng.uniform() < 1.0) {
                const double u = rng.uniform();
                for (double& c : v) c = -3 + u * 6;
            } else if (rank <= 6) {
                const int r1 = pick(1, n, {rank, g});
                for (int j = 0; j < d; ++j)
                    if (rng.uniform() <= eta || j == jr)
                        v[static_cast<std::size_t>(j)] = X[static_cast<std::size_t>(r1 - 1)][static_cast<std::size_t>(j)] + mh::linnik::step(rng);
            } else {
                const int r1 = pick(1, n, {rank, g});
                const int r2 = pick(7, n, {rank, g, r1});
                const double omega = rng.uniform();
                for (int j = 0; j < d; ++j)
                    if (rng.uniform() <= eta || j == jr) {
                        const auto J = static_cast<std::size_t>(j);
                        v[J] = X[static_cast<std::size_t>(g - 1)][J] + lambda * (X[static_cast<std::size_t>(r2 - 1)][J] - xi[J]) +
                               omega * (X[static_cast<std::size_t>(r1 - 1)][J] - xi[J]);
                    }
            }
            for (int j = 0; j < d; ++j) {
                auto& c = v[static_cast<std::size_t>(j)];
                if (c < -3) c = (xi[static_cast<std::size_t>(j)] - 3) / 2;
                else if (c > 3) c = (xi[static_cast<std::size_t>(j)] + 3) / 2;
            }
            expect.insert(expect.end(), v.begin(), v.end());
            const double fv = p.evaluate(v);
            if (fv <= f[static_cast<std::size_t>(rank - 1)]) {
                X[static_cast<std::size_t>(rank - 1)] = v;
                if (fv < f[static_cast<std::size_t>(g - 1)]) g = rank;
                f[static_cast<std::size_t>(rank - 1)] = fv;
            }
        }
        struct Rec final : mh::EvalObserver {
            std::vector<double> pts;
            void on_evaluation(long long index, std::span<const double> x, double) override {
                if (index > 10) pts.insert(pts.end(), x.begin(), x.end());
            }
        } rec;
        auto opt = mh::Registry::instance().create("DCS", {{"pc", "1"}});
        mh::EvalContext ctx(p, seed, {.max_fes = 2 * n, .population = n});
        ctx.add_observer(&rec);
        mh::run_optimizer(*opt, ctx);
        ASSERT_EQ(rec.pts.size(), expect.size());
        for (std::size_t q = 0; q < expect.size(); ++q) EXPECT_NEAR(rec.pts[q], expect[q], 1e-13) << seed << " " << q;
    }
}

}  // namespace
