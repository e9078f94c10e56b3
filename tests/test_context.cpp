// The evaluation context: budget, best-so-far, checkpoints, observers.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "optimizers/context.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::EvalContext;

EvalContext make(const mh::Problem& p, long long max_fes, std::vector<long long> cps = {}) {
    return EvalContext(p, 1, {.max_fes = max_fes, .population = 4, .checkpoints = std::move(cps)});
}

TEST(Context, DefaultCheckpoints) {
    const auto c = mh::default_checkpoints(1000);
    EXPECT_EQ(c.front(), 1);
    EXPECT_EQ(c.back(), 1000);
    for (int k = 1; k <= 100; ++k) EXPECT_NE(std::find(c.begin(), c.end(), 10 * k), c.end()) << k;
    for (long long v : {1, 2, 3, 4, 6, 10, 16, 25, 40, 63, 100, 158, 251, 398, 631})
        EXPECT_NE(std::find(c.begin(), c.end(), v), c.end()) << v;
    EXPECT_TRUE(std::is_sorted(c.begin(), c.end()));
    EXPECT_EQ(std::adjacent_find(c.begin(), c.end()), c.end());
    const auto small = mh::default_checkpoints(7);
    EXPECT_EQ(small, (std::vector<long long>{1, 2, 3, 4, 5, 6, 7}));
}

TEST(Context, SingleEvaluationsAreCountedAndCapped) {
    mh::test::ShiftedSphere p(2);
    auto ctx = make(p, 3);
    std::vector<double> x{1, 2};
    ctx.evaluate(x);
    ctx.evaluate(x);
    EXPECT_EQ(ctx.remaining(), 1);
    ctx.evaluate(x);
    EXPECT_TRUE(ctx.exhausted());
    EXPECT_THROW(ctx.evaluate(x), mh::BudgetExhausted);
    EXPECT_EQ(ctx.used(), 3);
}

TEST(Context, BatchCrossingTheBudgetEvaluatesOnlyWhatFits) {
    mh::test::ShiftedSphere p(2);
    auto ctx = make(p, 5);
    std::vector<double> xs(8 * 2, 0.0);
    for (std::size_t i = 0; i < 8; ++i) xs[2 * i] = static_cast<double>(i);
    std::vector<double> f(8);
    EXPECT_EQ(ctx.evaluate_batch(std::span(xs).first(6), std::span(f).first(3)), 3u);
    EXPECT_EQ(ctx.evaluate_batch(xs, f), 2u);
    EXPECT_EQ(f[0], p.evaluate(std::span(xs).first(2)));
    EXPECT_EQ(f[1], p.evaluate(std::span(xs).subspan(2, 2)));
    for (std::size_t i = 2; i < 8; ++i) EXPECT_EQ(f[i], std::numeric_limits<double>::infinity());
    EXPECT_EQ(ctx.used(), 5);
    EXPECT_THROW(ctx.evaluate_batch(xs, f), mh::BudgetExhausted);
}

TEST(Context, KeepsTheEarliestBestAndTracesCheckpoints) {
    mh::test::ShiftedSphere p(1, -10, 10, 5.0);
    const double s = p.shift()[0];
    auto ctx = make(p, 6, {1, 3, 6});
    // values: 5+9, 5+1, 5+1 (tie, later), 5+4, 5+0, 5+0
    for (double dx : {3.0, 1.0, -1.0, 2.0, 0.0, 0.0}) {
        std::vector<double> x{s + dx};
        ctx.evaluate(x);
    }
    EXPECT_EQ(ctx.best_value(), 5.0);
    EXPECT_EQ(ctx.best_index(), 5);
    EXPECT_EQ(ctx.best_error(), 0.0);
    ASSERT_EQ(ctx.trace().size(), 3u);
    EXPECT_EQ(ctx.trace()[0].fes, 1);
    EXPECT_EQ(ctx.trace()[0].best_error, 9.0);
    EXPECT_EQ(ctx.trace()[1].best_error, 1.0);
    EXPECT_EQ(ctx.trace()[2].best_error, 0.0);
}

TEST(Context, FinishFillsUnreachedCheckpointsWithTheFinalBest) {
    mh::test::ShiftedSphere p(1);
    auto ctx = make(p, 100, {1, 50, 100});
    std::vector<double> x{p.shift()[0] + 2.0};
    ctx.evaluate(x);
    ctx.finish();
    ASSERT_EQ(ctx.trace().size(), 3u);
    EXPECT_EQ(ctx.trace()[2].fes, 100);
    EXPECT_EQ(ctx.trace()[2].best_error, 4.0);
}

TEST(Context, NaNNeverBecomesTheBest) {
    struct NaNProblem final : mh::Problem {
        NaNProblem() : Problem("nan", {0}, {1}, std::nullopt) {}
        double evaluate(std::span<const double> x) const override {
            return x[0] < 0.5 ? std::numeric_limits<double>::quiet_NaN() : x[0];
        }
        void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
            for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i, 1));
        }
    } p;
    auto ctx = make(p, 3);
    std::vector<double> a{0.1}, b{0.9};
    ctx.evaluate(a);
    EXPECT_EQ(ctx.best_index(), 0);
    ctx.evaluate(b);
    EXPECT_EQ(ctx.best_value(), 0.9);
}

TEST(Context, RejectsBadOptions) {
    mh::test::ShiftedSphere p(2);
    EXPECT_THROW(EvalContext(p, 1, {.max_fes = 0, .population = 4}), std::invalid_argument);
    EXPECT_THROW(EvalContext(p, 1, {.max_fes = 10, .population = 0}), std::invalid_argument);
    EXPECT_THROW(EvalContext(p, 1, {.max_fes = 10, .population = 4, .checkpoints = {0, 5}}), std::invalid_argument);
    EXPECT_THROW(EvalContext(p, 1, {.max_fes = 10, .population = 4, .checkpoints = {11}}), std::invalid_argument);
}

TEST(Context, ObserversSeeEveryEvaluationInOrder) {
    struct Counter final : mh::EvalObserver {
        std::vector<long long> seen;
        void on_evaluation(long long i, std::span<const double>, double) override { seen.push_back(i); }
    } counter;
    mh::test::ShiftedSphere p(2);
    auto ctx = make(p, 10);
    ctx.add_observer(&counter);
    std::vector<double> xs(6, 0.0), f(3);
    ctx.evaluate_batch(xs, f);
    ctx.evaluate(std::span(xs).first(2));
    EXPECT_EQ(counter.seen, (std::vector<long long>{1, 2, 3, 4}));
}

}  // namespace
