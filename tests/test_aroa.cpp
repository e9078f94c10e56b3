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
#include "tests/support/test_problems.hpp"

namespace {

class Sphere final : public mh::Problem {
public:
    explicit Sphere(int d) : Problem("sphere", std::vector<double>(static_cast<std::size_t>(d), -100.0),
                                     std::vector<double>(static_cast<std::size_t>(d), 100.0), 0.0) {}
    double evaluate(std::span<const double> x) const override {
        double s = 0;
        for (double v : x) s += v * v;
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }
};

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

}  // namespace
