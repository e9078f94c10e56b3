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

TEST(ContextFastPath, LongBatchesWithTiesNaNAndSignedZerosMatchTheObservedPath) {
    // Values from a small set so that ties are frequent, with NaN and both zeros.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double pool[] = {nan, 0.0, -0.0, 1.0, 2.0, -1.0, -1.0, 3.0, nan, -2.0};
    const FirstCoordinate p;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        mh::Rng r(seed);
        const long long max_fes = 3000;
        std::vector<long long> cps;
        for (long long c = 1; c <= max_fes; c += 1 + static_cast<long long>(r.below(97))) cps.push_back(c);
        mh::EvalContext::Options o{.max_fes = max_fes, .population = 4, .checkpoints = cps};
        mh::EvalContext fast(p, 3, o), slow(p, 3, o);
        Nop nop;
        slow.add_observer(&nop);
        long long at = 0;
        while (!fast.exhausted()) {
            const std::size_t n = 1 + r.below(300);
            std::vector<double> xs;
            for (std::size_t i = 0; i < n; ++i) {
                // later values are more negative now and then, so the best keeps improving
                xs.push_back(pool[r.below(10)] - static_cast<double>(r.below(4) == 0 ? at / 500 : 0));
                xs.push_back(static_cast<double>(at + static_cast<long long>(i)));
            }
            std::vector<double> out_fast(n), out_slow(n);
            ASSERT_EQ(fast.evaluate_batch(xs, out_fast), slow.evaluate_batch(xs, out_slow));
            at += static_cast<long long>(n);
        }
        EXPECT_EQ(fast.best_index(), slow.best_index()) << seed;
        EXPECT_EQ(std::signbit(fast.best_value()), std::signbit(slow.best_value())) << seed;
        EXPECT_EQ(fast.best_value(), slow.best_value()) << seed;
        EXPECT_EQ(fast.best_point()[1], slow.best_point()[1]) << seed;
        ASSERT_EQ(fast.trace().size(), slow.trace().size());
        for (std::size_t k = 0; k < fast.trace().size(); ++k) {
            EXPECT_EQ(fast.trace()[k].fes, slow.trace()[k].fes);
            EXPECT_EQ(fast.trace()[k].best_error, slow.trace()[k].best_error) << seed << " at " << k;
        }
    }
}
