// AROA (../shared/specs/algorithms/AROA.md): schedules, the attraction-
// repulsion operator on a small population, the guide index, the batch
// accounting and the sanity numbers of section 8.3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "optimizers/aroa.hpp"
#include "optimizers/attraction_repulsion.hpp"
#include "tests/support/spheres.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::test::Sphere;

mh::Params params(const std::map<std::string, std::string>& o = {}) {
    return mh::Params("AROA", mh::AROA::info().params, o);
}

double median_best(const mh::Problem& p, long long max_fes, int n, int seeds,
                   const std::map<std::string, std::string>& o = {}) {
    std::vector<double> v;
    for (int s = 1; s <= seeds; ++s) {
        mh::AROA opt(params(o));
        mh::EvalContext ctx(p, static_cast<std::uint64_t>(s), {.max_fes = max_fes, .population = n});
        mh::run_optimizer(opt, ctx);
        EXPECT_EQ(ctx.used(), max_fes);
        v.push_back(ctx.best_value());
    }
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

TEST(AROA, Schedules) {
    EXPECT_EQ(mh::aroa::horizon(10000, 100), 50);
    EXPECT_EQ(mh::aroa::horizon(900, 30), 15);     // ceil(870/60) = 14.5 -> 15
    EXPECT_EQ(mh::aroa::horizon(1001, 37), 14);    // ceil(964/74)
    EXPECT_EQ(mh::aroa::horizon(50, 100), 1);      // guarded
    EXPECT_EQ(mh::aroa::neighbour_count(1, 50, 100), 99);
    EXPECT_EQ(mh::aroa::neighbour_count(25, 50, 100), 51);
    EXPECT_EQ(mh::aroa::neighbour_count(50, 50, 100), 1);
    EXPECT_NEAR(mh::aroa::attraction_weight(1, 50), 0.0255808, 5e-8);
    EXPECT_NEAR(mh::aroa::attraction_weight(50, 50), 0.9999992, 5e-8);
    // The logistic form of the spec is the same function.
    for (int t = 1; t <= 50; ++t)
        EXPECT_NEAR(mh::aroa::attraction_weight(t, 50), 1 / (1 + std::exp(-(18.0 * t / 50 - 4))), 1e-15);
    EXPECT_NEAR(mh::aroa::escape_factor(1, 50), 0.941192, 1e-12);
    EXPECT_EQ(mh::aroa::escape_factor(50, 50), 0.0);
}

TEST(AROA, OperatorDirectionsInOneDimension) {
    // p = 0 (F 1), 1 (F 2), 3 (F 3); N = 3, c = 0.95: scale c/N.
    const std::vector<double> P = {0, 1, 3}, F = {1, 2, 3};
    std::vector<double> S(9), out(1);
    std::vector<double> scratch;
    mh::squared_distance_matrix(P, 3, 1, S);
    const double scale = 0.95 / 3;
    // Point 1: the better point 0 (distance^2 1 of max 4) attracts: -(1 - 1/4) = -0.75; point 2 is farthest: 0.
    mh::attraction_repulsion(P, 1, F, 1, 3, std::span<const double>(S).subspan(3, 3), scale, out, scratch);
    EXPECT_NEAR(out[0], -0.75 * scale, 1e-15);
    // Point 0: the worse point 1 repels, (0 - 1)(1 - 1/9) = -8/9; point 2 farthest.
    mh::attraction_repulsion(P, 1, F, 0, 3, std::span<const double>(S).first(3), scale, out, scratch);
    EXPECT_NEAR(out[0], -8.0 / 9.0 * scale, 1e-15);
    // With k = 1 the operator vanishes (the end of the schedule).
    mh::attraction_repulsion(P, 1, F, 0, 1, std::span<const double>(S).first(3), scale, out, scratch);
    EXPECT_EQ(out[0], 0.0);
}

TEST(AROA, ReferenceGuideIndex) {
    const std::vector<double> F = {3, 1, 2, 2};
    EXPECT_EQ(mh::aroa::reference_guide(F, 3), 2u);  // 0-based row k-1
    EXPECT_EQ(mh::aroa::reference_guide(F, 2), 1u);
    EXPECT_EQ(mh::aroa::reference_guide(F, 1), 0u);  // single weight 0
    const std::vector<double> same = {5, 5, 5, 1};
    EXPECT_EQ(mh::aroa::reference_guide(same, 3), 0u);  // all equal
}

TEST(AROA, BatchAccounting) {
    Sphere p(10);
    {
        mh::AROA opt(params());
        std::vector<long long> sizes;
        opt.record_batch_sizes(&sizes);
        mh::EvalContext ctx(p, 1, {.max_fes = 10000, .population = 100});
        mh::run_optimizer(opt, ctx);
        std::vector<long long> expect(1 + 2 * 49 + 1, 100);  // batch B of iteration 50 skipped
        EXPECT_EQ(sizes, expect);
        EXPECT_EQ(ctx.used(), 10000);
    }
    {
        mh::AROA opt(params());
        std::vector<long long> sizes;
        opt.record_batch_sizes(&sizes);
        mh::EvalContext ctx(p, 1, {.max_fes = 1001, .population = 37});
        mh::run_optimizer(opt, ctx);
        std::vector<long long> expect(1 + 2 * 13, 37);
        expect.push_back(2);  // iteration 14, batch A cut after 2 rows
        EXPECT_EQ(sizes, expect);
    }
}

TEST(AROA, SanitySpheres) {
    Sphere plain(10);
    mh::test::ShiftedSphere shifted(10);
    const double med_plain = median_best(plain, 10000, 100, 5);
    const double med_shift = median_best(shifted, 10000, 100, 5);
    std::printf("AROA medians: sphere %.3g, shifted sphere %.3g\n", med_plain, med_shift);
    EXPECT_LT(med_plain, 1e-15);  // spec 8.3: 2.9e-25 mean; above 1e-15 is an error
    EXPECT_GT(med_shift, 1e-7);   // spec: of order 1e-4 .. 1e-2; above 1 is a defect
    EXPECT_LT(med_shift, 1.0);
    for (const char* g : {"roulette-index", "roulette-neighbours"}) {
        const double m = median_best(shifted, 10000, 100, 3, {{"guide", g}});
        EXPECT_LT(m, 1.0) << g;
        EXPECT_NE(m, med_shift) << g;
    }
}

// Iteration 1 written out from AROA.md sections 4-5 (with this
// implementation's draw order inside an individual: the b_i coin and rho, the
// local-search coins, the mask for all components, then the operator's
// variates), against batches A and B as the optimizer evaluates them.
TEST(AROA, ReplayOfTheFirstIteration) {
    const int n = 20, d = 3;
    const auto N = static_cast<std::size_t>(n), D = static_cast<std::size_t>(d);
    mh::test::ShiftedSphere p(d, -10, 10);
    const double lo = -10, hi = 10, range = 20;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        mh::Rng rng(seed);
        std::vector<double> X(N * D), F(N);
        for (double& x : X) x = lo + rng.uniform() * range;
        for (std::size_t i = 0; i < N; ++i) F[i] = p.evaluate(std::span<const double>(X).subspan(i * D, D));
        std::size_t b = 0;
        for (std::size_t i = 1; i < N; ++i)
            if (F[i] < F[b]) b = i;
        std::vector<double> xb(X.begin() + static_cast<std::ptrdiff_t>(b * D), X.begin() + static_cast<std::ptrdiff_t>(b * D + D));
        const std::vector<double> Xm = X, Fm = F;
        const long long t_max = 5;  // max_fes = N + 2N*5
        const double tp = 1.0 / t_max, m = 0.5 * (std::tanh(9 * tp - 2) + 1);
        const std::size_t k = static_cast<std::size_t>(std::floor((1 - tp) * n)) + 1;
        std::vector<double> S(N * N), nv(D), scratch;
        mh::squared_distance_matrix(Xm, N, D, S);
        std::vector<double> expect;
        for (std::size_t i = 0; i < N; ++i) {
            const double* xi = Xm.data() + i * D;
            mh::attraction_repulsion(Xm, D, Fm, i, k, std::span<const double>(S).subspan(i * N, N), 0.95 / n, nv, scratch);
            std::vector<double> v(D);
            for (std::size_t j = 0; j < D; ++j) v[j] = xi[j] + nv[j];
            if (rng.uniform() < 0.2) {
                for (std::size_t j = 0; j < D; ++j) v[j] += m * 0.95 * (rng.uniform() * xb[j] - xi[j]);
            } else {
                for (std::size_t j = 0; j < D; ++j) v[j] += m * 0.95 * (xb[j] - xi[j]);
            }
            std::vector<double> M(D);
            if (rng.uniform() < 0.8) {
                if (rng.uniform() > 0.5 * tp + 0.25) {
                    for (double& q : M) q = rng.uniform() > 0.9;
                    for (std::size_t j = 0; j < D; ++j) v[j] += M[j] * rng.normal() * 0.15 * (1 - tp) * range;
                } else {
                    for (double& q : M) q = rng.uniform() > 0.85;
                    const std::size_t w = mh::aroa::reference_guide(Fm, k);
                    const bool sn = rng.uniform() < 0.5;
                    std::vector<double> th(D);
                    for (double& q : th) q = rng.uniform();
                    for (std::size_t j = 0; j < D; ++j) {
                        const double ph = rng.uniform();
                        const double tr = sn ? std::sin(2 * mh::Rng::kPi * th[j]) : std::cos(2 * mh::Rng::kPi * th[j]);
                        v[j] += 0.6 * M[j] * (1 - tp) * tr * std::fabs(ph * Xm[w * D + j] - xi[j]);
                    }
                }
            } else {
                for (double& q : M) q = rng.uniform() > 0.9;
                for (std::size_t j = 0; j < D; ++j) v[j] += M[j] * (2 * rng.uniform() - 1) * range;
            }
            for (double& c : v) c = std::clamp(c, lo, hi);
            std::copy(v.begin(), v.end(), X.begin() + static_cast<std::ptrdiff_t>(i * D));
        }
        expect.insert(expect.end(), X.begin(), X.end());
        // Batch A: best update, then the memory operator.
        for (std::size_t i = 0; i < N; ++i) F[i] = p.evaluate(std::span<const double>(X).subspan(i * D, D));
        for (std::size_t i = 0; i < N; ++i)
            if (Fm[i] < F[i]) {
                std::copy_n(Xm.begin() + static_cast<std::ptrdiff_t>(i * D), D, X.begin() + static_cast<std::ptrdiff_t>(i * D));
                F[i] = Fm[i];
            }
        // Escape.
        const double cf = std::pow(1 - tp, 3);
        if (rng.uniform() < 0.4) {
            std::vector<double> M(N * D);
            for (double& q : M) q = rng.uniform() < 0.4;
            for (std::size_t e = 0; e < N * D; ++e) X[e] += cf * M[e] * (lo + rng.uniform() * range);
        } else {
            const double r7 = rng.uniform();
            const auto p1 = rng.permutation(n), p2 = rng.permutation(n);
            const auto Xp = X;
            for (std::size_t i = 0; i < N; ++i)
                for (std::size_t j = 0; j < D; ++j)
                    X[i * D + j] += (cf * (1 - r7) + r7) *
                                    (Xp[static_cast<std::size_t>(p1[i]) * D + j] - Xp[static_cast<std::size_t>(p2[i]) * D + j]);
        }
        for (double& c : X) c = std::clamp(c, lo, hi);
        expect.insert(expect.end(), X.begin(), X.end());

        struct Rec final : mh::EvalObserver {
            std::vector<double> pts;
            long long skip = 0, stop = 0;
            void on_evaluation(long long index, std::span<const double> x, double) override {
                if (index > skip) pts.insert(pts.end(), x.begin(), x.end());
                if (index == stop) throw mh::BudgetExhausted{};  // t_max = 5 needs max_fes = 11 N
            }
        } rec;
        rec.skip = n;
        rec.stop = 3LL * n;
        mh::AROA opt(params());
        mh::EvalContext ctx(p, seed, {.max_fes = 11LL * n, .population = n});
        ctx.add_observer(&rec);
        mh::run_optimizer(opt, ctx);
        ASSERT_EQ(rec.pts.size(), expect.size());
        for (std::size_t q = 0; q < expect.size(); ++q) EXPECT_NEAR(rec.pts[q], expect[q], 1e-12) << seed << " " << q;
    }
}

}  // namespace
