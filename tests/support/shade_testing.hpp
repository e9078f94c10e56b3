// Helpers for the tests of the L-SHADE family (test_lshade*.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "optimizers/optimizer.hpp"
#include "optimizers/shade_common.hpp"
#include "tests/support/test_problems.hpp"

namespace mh::test {

// The plain sphere f(x) = sum x_j^2 on [lo, hi]^D (optimum 0 at the centre),
// the function of the specs' sanity checks. With shifted = true it is
// ShiftedSphere's function instead. It records the size of every batch it is
// asked to evaluate: the population size of every generation as the optimizer
// really ran it (single-threaded tests only).
class BatchRecordingSphere final : public Problem {
public:
    explicit BatchRecordingSphere(int dim, bool shifted = true, double lo = -100, double hi = 100)
        : Problem(shifted ? "test:shifted-sphere" : "test:sphere", std::vector<double>(static_cast<std::size_t>(dim), lo),
                  std::vector<double>(static_cast<std::size_t>(dim), hi), 0.0),
          inner_(dim, lo, hi), shifted_(shifted) {}
    double evaluate(std::span<const double> x) const override {
        if (shifted_) return inner_.evaluate(x);
        double s = 0;
        for (double v : x) s += v * v;
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        batches.push_back(static_cast<int>(out.size()));
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }
    mutable std::vector<int> batches;

private:
    ShiftedSphere inner_;
    bool shifted_;
};

struct ShadeRun {
    double best = 0;
    long long used = 0;
    long long outside = 0;
};

// Runs a registered optimizer of the family; T is its class (for set_trace),
// Trace the record type its set_trace() takes.
template <class T, class Trace = shade::GenerationTrace>
ShadeRun run_shade(const std::string& name, const std::map<std::string, std::string>& overrides, const Problem& p,
                   long long max_fes, int population, std::uint64_t seed, Trace* trace = nullptr) {
    auto opt = Registry::instance().create(name, overrides);
    if (trace) dynamic_cast<T&>(*opt).set_trace(trace);
    EvalContext ctx(p, seed, {.max_fes = max_fes, .population = population});
    struct Watch final : EvalObserver {
        std::span<const double> lo, hi;
        long long outside = 0;
        void on_evaluation(long long, std::span<const double> x, double) override {
            for (std::size_t j = 0; j < x.size(); ++j)
                if (!(x[j] >= lo[j] && x[j] <= hi[j])) {
                    ++outside;
                    break;
                }
        }
    } watch;
    watch.lo = p.lower();
    watch.hi = p.upper();
    ctx.add_observer(&watch);
    run_optimizer(*opt, ctx);
    return {ctx.best_value(), ctx.used(), watch.outside};
}

// The schedule of the spec section 8 variant (LSHADE_cnEpSin.md, LSHADE_SPACMA.md):
// N_init = 100, N_min = 4, the LPSR plan for schedule_max_fes = 100,000, the
// run stopped at 10,000 evaluations. Derived by hand from
// N_plan(nfes) = round(100 - 96 nfes / 100000) = round(100 - 0.00096 nfes):
// N_plan <= k iff nfes > (99.5 - k) / 0.00096, i.e. the size drops to 99 after
// the first generation ending beyond 520.8 evaluations, to 98 beyond 1562.5, to
// 97 beyond 2604.2, ... to 90 beyond 9895.8. With the initial 100 evaluations:
//   size 100 in generations   1-5   (ending at  200 ..  600: 600 > 520.8)
//        99              6-15  ( 699 .. 1590)      98 16-26 (1688 .. 2668)
//        97             27-37  (2765 .. 3735)      96 38-47 (3831 .. 4695)
//        95             48-58  (4790 .. 5740)      94 59-69 (5834 .. 6774)
//        93             70-81  (6867 .. 7890)      92 82-92 (7982 .. 8902)
//        91             93-103 (8993 .. 9903)      90 104   (9993)
// and generation 105 (size 90) is cut after its first 7 trials at 10,000.
// One reduction by a single individual every 10-12 generations: the run ends
// at 90 of its 100 individuals, instead of 4 under the run's own plan. The
// half-budget switch (nfes <= schedule_max_fes / 2 = 50,000 at generation
// start) is never passed: every generation of the run is a first-half one
// (under the run's own plan the switch is at generation 68, spec E §8 check 3).
inline std::vector<int> cec2017_schedule_sizes_at_10000() {
    const std::pair<int, int> runs[] = {{100, 5}, {99, 10}, {98, 11}, {97, 11}, {96, 10}, {95, 11},
                                        {94, 11}, {93, 12}, {92, 11}, {91, 11}, {90, 2}};
    std::vector<int> sizes;
    for (const auto& [size, count] : runs) sizes.insert(sizes.end(), static_cast<std::size_t>(count), size);
    return sizes;  // 105 generations; the last one is truncated
}

// A run of that variant against the schedule: the evaluated batches (the
// initial population, 104 complete generations, 7 trials of the 105th) and the
// size before and after every recorded (complete) generation.
inline void expect_cec2017_schedule(const BatchRecordingSphere& p, const shade::GenerationTrace& trace) {
    const auto s = cec2017_schedule_sizes_at_10000();
    ASSERT_EQ(s.size(), 105u);
    ASSERT_EQ(p.batches.size(), 106u);
    EXPECT_EQ(p.batches[0], 100);
    for (std::size_t g = 0; g + 1 < s.size(); ++g) EXPECT_EQ(p.batches[g + 1], s[g]) << "generation " << g + 1;
    EXPECT_EQ(p.batches[105], 7);  // 9993 + 7 = 10,000
    ASSERT_EQ(trace.size(), 104u);  // the truncated generation leaves no record
    for (const auto& g : trace) {
        const auto k = static_cast<std::size_t>(g.generation - 1);
        EXPECT_EQ(g.size, s[k]) << "generation " << g.generation;
        EXPECT_EQ(g.size_end, s[k + 1]) << "generation " << g.generation;
    }
    EXPECT_EQ(trace.back().nfes_before, 9903);
    EXPECT_EQ(trace.back().size_end, 90);
}

inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const auto n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace mh::test
