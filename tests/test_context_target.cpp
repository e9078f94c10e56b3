// The target stop of the evaluation context (the CEC 2022 competition's 1e-8,
// spec cec2022_competition.md 1.3): FEterm is the index of the evaluation,
// also inside a batch, and the run ends there.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "optimizers/context.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::EvalContext;

struct Counter final : mh::EvalObserver {
    long long last = 0;
    void on_evaluation(long long index, std::span<const double>, double) override { last = index; }
};

// 100 points of a 1-D shifted sphere (shift s, bias 5): error (x - s)^2. Point
// 37 (1-based) has error 1e-8 exactly as a double difference or below, point 50
// has error 0 and would be the best of the batch without the stop.
std::vector<double> batch_points(const mh::test::ShiftedSphere& p) {
    const double s = p.shift()[0];
    std::vector<double> xs(100);
    for (int i = 0; i < 100; ++i) xs[static_cast<std::size_t>(i)] = s + 1.0 + 0.01 * (100 - i);
    xs[36] = s + 5e-5;  // error 2.5e-9 <= 1e-8
    xs[49] = s;         // error 0
    return xs;
}

EvalContext::Options target_options(std::vector<long long> cps) {
    return {.max_fes = 1000, .population = 100, .checkpoints = std::move(cps), .target_error = 1e-8};
}

void expect_stopped_at_37(EvalContext& ctx, const mh::test::ShiftedSphere& p, const std::vector<double>& f,
                          std::size_t returned) {
    EXPECT_EQ(returned, 37u);
    EXPECT_EQ(ctx.target_hit(), 37);
    EXPECT_EQ(ctx.used(), 37);
    EXPECT_EQ(ctx.best_index(), 37);
    EXPECT_EQ(ctx.best_point()[0], batch_points(p)[36]);
    EXPECT_LE(ctx.best_error(), 1e-8);
    EXPECT_GT(ctx.best_error(), 0.0);
    EXPECT_EQ(ctx.remaining(), 0);
    EXPECT_TRUE(ctx.exhausted());
    EXPECT_EQ(ctx.max_fes(), 1000);  // the nominal budget stays
    for (std::size_t i = 37; i < 100; ++i) EXPECT_EQ(f[i], std::numeric_limits<double>::infinity()) << i;
    std::vector<double> x{0.0};
    EXPECT_THROW(ctx.evaluate(x), mh::BudgetExhausted);
    std::vector<double> g(1);
    EXPECT_THROW(ctx.evaluate_batch(x, g), mh::BudgetExhausted);
    EXPECT_EQ(ctx.used(), 37);
    ctx.finish();
    // Checkpoints 20 and 37 were reached inside the batch; 50 and 1000 come
    // after the stop and hold the final best.
    ASSERT_EQ(ctx.trace().size(), 4u);
    EXPECT_EQ(ctx.trace()[0].fes, 20);
    EXPECT_GT(ctx.trace()[0].best_error, 1e-8);
    EXPECT_EQ(ctx.trace()[1].fes, 37);
    EXPECT_EQ(ctx.trace()[1].best_error, ctx.best_error());
    EXPECT_EQ(ctx.trace()[3].fes, 1000);
    EXPECT_EQ(ctx.trace()[3].best_error, ctx.best_error());
}

TEST(ContextTarget, BatchStopsAtTheEvaluationThatReachesTheTarget) {
    mh::test::ShiftedSphere p(1, -10, 10, 5.0);
    const auto xs = batch_points(p);
    EvalContext ctx(p, 1, target_options({20, 37, 50, 1000}));
    std::vector<double> f(100);
    const auto n = ctx.evaluate_batch(xs, f);
    expect_stopped_at_37(ctx, p, f, n);
}

TEST(ContextTarget, PointByPointPathAgrees) {
    mh::test::ShiftedSphere p(1, -10, 10, 5.0);
    const auto xs = batch_points(p);
    Counter counter;  // an observer forces the point-by-point bookkeeping
    EvalContext ctx(p, 1, target_options({20, 37, 50, 1000}));
    ctx.add_observer(&counter);
    std::vector<double> f(100);
    const auto n = ctx.evaluate_batch(xs, f);
    expect_stopped_at_37(ctx, p, f, n);
    EXPECT_EQ(counter.last, 37);
}

TEST(ContextTarget, CheckpointAfterTheHitInsideOneSegmentIsNotRecordedEarly) {
    // The stop falls inside the segment that ends at checkpoint 50.
    mh::test::ShiftedSphere p(1, -10, 10, 5.0);
    const auto xs = batch_points(p);
    EvalContext ctx(p, 1, target_options({50, 1000}));
    std::vector<double> f(100);
    EXPECT_EQ(ctx.evaluate_batch(xs, f), 37u);
    EXPECT_TRUE(ctx.trace().empty());
    ctx.finish();
    ASSERT_EQ(ctx.trace().size(), 2u);
    EXPECT_EQ(ctx.trace()[0].fes, 50);
    EXPECT_EQ(ctx.trace()[0].best_error, ctx.best_error());
}

TEST(ContextTarget, SingleEvaluationsAndTheThresholdDirection) {
    mh::test::ShiftedSphere p(1, -10, 10, 5.0);
    const double s = p.shift()[0];
    EvalContext ctx(p, 1, target_options({}));
    std::vector<double> x{s + 1e-3};  // error 1e-6 > 1e-8: no stop
    ctx.evaluate(x);
    EXPECT_EQ(ctx.target_hit(), 0);
    EXPECT_FALSE(ctx.exhausted());
    x[0] = s;  // error 0 <= 1e-8
    ctx.evaluate(x);
    EXPECT_EQ(ctx.target_hit(), 2);
    EXPECT_THROW(ctx.evaluate(x), mh::BudgetExhausted);
}

TEST(ContextTarget, NoTargetMeansNoStop) {
    mh::test::ShiftedSphere p(1, -10, 10, 5.0);
    const auto xs = batch_points(p);
    EvalContext ctx(p, 1, {.max_fes = 1000, .population = 100});
    std::vector<double> f(100);
    EXPECT_EQ(ctx.evaluate_batch(xs, f), 100u);
    EXPECT_EQ(ctx.target_hit(), 0);
    EXPECT_EQ(ctx.best_index(), 50);
}

}  // namespace
