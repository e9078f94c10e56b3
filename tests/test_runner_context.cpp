// The EvalContext's batch fast path (no observer attached) keeps exactly the
// bookkeeping of the observed path: best value, index and point (earliest on
// ties, never NaN), checkpoints, improvements and the budget cut.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "optimizers/context.hpp"

namespace {

// f(x) = x[0]: the test chooses every value.
class FirstCoordinate final : public mh::Problem {
public:
    FirstCoordinate() : Problem("test:first", {-1e9, -1e9}, {1e9, 1e9}, 1.5) {}
    double evaluate(std::span<const double> x) const override { return x[0]; }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = xs[2 * i];
    }
};

struct Nop final : mh::EvalObserver {
    long long seen = 0;
    void on_evaluation(long long, std::span<const double>, double) override { ++seen; }
};

TEST(ContextFastPath, SameBookkeepingAsTheObservedPath) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> values = {9, nan, 7, 7, 8, 3, 3, nan, 5, 2, 2, 6, 1, 4, 1, 0.5, 9, 0.5};
    const FirstCoordinate p;
    for (bool improvements : {false, true}) {
        mh::EvalContext::Options o{.max_fes = 16, .population = 4, .checkpoints = {1, 2, 5, 6, 11, 16},
                                   .record_improvements = improvements};
        mh::EvalContext fast(p, 3, o), slow(p, 3, o);
        Nop nop;
        slow.add_observer(&nop);
        // batches of 4, 5, 3 and 6 points: the last one is cut at the budget
        std::size_t at = 0;
        for (std::size_t n : {4u, 5u, 3u, 6u}) {
            std::vector<double> xs;
            for (std::size_t i = 0; i < n; ++i) {
                xs.push_back(values[at + i]);
                xs.push_back(static_cast<double>(at + i));  // tells the points apart
            }
            std::vector<double> out_fast(n), out_slow(n);
            EXPECT_EQ(fast.evaluate_batch(xs, out_fast), slow.evaluate_batch(xs, out_slow));
            for (std::size_t i = 0; i < n; ++i)
                EXPECT_TRUE(out_fast[i] == out_slow[i] || (std::isnan(out_fast[i]) && std::isnan(out_slow[i])));
            at += n;
        }
        EXPECT_EQ(nop.seen, 16);
        EXPECT_EQ(fast.used(), 16);
        EXPECT_EQ(fast.best_value(), 0.5);
        EXPECT_EQ(fast.best_index(), 16);  // the first 0.5 (the second is beyond the budget)
        EXPECT_EQ(fast.best_point()[1], 15.0);
        EXPECT_EQ(fast.best_value(), slow.best_value());
        EXPECT_EQ(fast.best_index(), slow.best_index());
        EXPECT_EQ(std::vector<double>(fast.best_point().begin(), fast.best_point().end()),
                  std::vector<double>(slow.best_point().begin(), slow.best_point().end()));
        ASSERT_EQ(fast.trace().size(), 6u);
        ASSERT_EQ(slow.trace().size(), 6u);
        const std::vector<double> want = {9 - 1.5, 9 - 1.5, 7 - 1.5, 3 - 1.5, 2 - 1.5, 0.5 - 1.5};
        for (std::size_t k = 0; k < 6; ++k) {
            EXPECT_EQ(fast.trace()[k].fes, slow.trace()[k].fes);
            EXPECT_EQ(fast.trace()[k].best_error, slow.trace()[k].best_error);
            EXPECT_EQ(fast.trace()[k].best_error, want[k]) << k;
        }
        ASSERT_EQ(fast.improvements().size(), slow.improvements().size());
        EXPECT_EQ(fast.improvements().size(), improvements ? 6u : 0u);  // 9, 7, 3, 2, 1, 0.5
        for (std::size_t k = 0; k < fast.improvements().size(); ++k) {
            EXPECT_EQ(fast.improvements()[k].fes, slow.improvements()[k].fes);
            EXPECT_EQ(fast.improvements()[k].best_error, slow.improvements()[k].best_error);
        }
        std::vector<double> xs(2, 0.0), out(1);
        EXPECT_THROW(fast.evaluate_batch(xs, out), mh::BudgetExhausted);
    }
}

}  // namespace
