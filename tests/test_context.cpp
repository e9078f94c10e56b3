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

// The in-box best beside the best overall. ShiftedSphere(1, -1, 1): f = (x - s)^2
// with s = 0.37 - 0.6 = -0.23 inside [-1, 1].
TEST(Context, TracksTheBestInsideTheBoxBesideTheBestOverall) {
    mh::test::ShiftedSphere p(1, -1, 1);
    const double s = p.shift()[0];
    struct Nop final : mh::EvalObserver {
        void on_evaluation(long long, std::span<const double>, double) override {}
    } nop;
    const std::vector<double> xs{0.9, 1.0, 1.5, -0.2, s, -1.3, -1.0};
    for (int mode = 0; mode < 3; ++mode) {  // batch, batch with observer (per-point path), singles
        auto ctx = make(p, 100);
        EXPECT_EQ(ctx.best_in_box_value(), std::numeric_limits<double>::infinity());
        EXPECT_EQ(ctx.best_in_box_index(), 0);
        EXPECT_FALSE(ctx.best_point_in_box());
        if (mode == 1) ctx.add_observer(&nop);
        std::vector<double> f(3);
        auto eval = [&](std::size_t from, std::size_t n) {
            if (mode == 2) {
                for (std::size_t k = from; k < from + n; ++k) ctx.evaluate(std::span(xs).subspan(k, 1));
            } else {
                ctx.evaluate_batch(std::span(xs).subspan(from, n), std::span(f).first(n));
            }
        };
        eval(0, 3);  // 0.9 (in, the best), 1.0 (on the bound), 1.5 (outside)
        EXPECT_EQ(ctx.best_index(), 1);
        EXPECT_EQ(ctx.best_in_box_index(), 1);
        EXPECT_TRUE(ctx.best_point_in_box());
        EXPECT_EQ(ctx.best_in_box_value(), ctx.best_value());
        eval(3, 2);  // -0.2 (in), s (in, the optimum)
        EXPECT_EQ(ctx.best_index(), 5);
        EXPECT_EQ(ctx.best_in_box_index(), 5);
        EXPECT_EQ(ctx.best_in_box_error(), 0.0);
        eval(5, 2);  // -1.3 (outside), -1 (on the bound): both worse
        EXPECT_EQ(ctx.best_in_box_index(), 5);
        EXPECT_TRUE(ctx.best_point_in_box());
    }
    // A best overall outside the box: f = x^2 on [0.5, 1].
    struct Narrow final : mh::Problem {
        Narrow() : mh::Problem("test:narrow", {0.5}, {1.0}, 0.0) {}
        double evaluate(std::span<const double> x) const override { return x[0] * x[0]; }
        void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
            for (std::size_t i = 0; i < out.size(); ++i) out[i] = xs[i] * xs[i];
        }
    } narrow;
    for (int mode = 0; mode < 3; ++mode) {
        auto ctx = make(narrow, 100);
        if (mode == 1) ctx.add_observer(&nop);
        const std::vector<double> ys{0.9, 0.2, 0.7, 0.1, 0.5, -0.5, 3.0};
        std::vector<double> f(ys.size());
        if (mode == 2) {
            for (std::size_t k = 0; k < ys.size(); ++k) ctx.evaluate(std::span(ys).subspan(k, 1));
        } else {
            ctx.evaluate_batch(ys, f);
        }
        EXPECT_EQ(ctx.best_value(), 0.1 * 0.1);
        EXPECT_EQ(ctx.best_index(), 4);
        EXPECT_FALSE(ctx.best_point_in_box());
        EXPECT_EQ(ctx.best_in_box_value(), 0.25);  // x = 0.5 on the bound; -0.5 ties it outside, later
        EXPECT_EQ(ctx.best_in_box_index(), 5);
        EXPECT_EQ(ctx.best_in_box_error(), 0.25);
    }
}

}  // namespace
