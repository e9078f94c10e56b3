// Helpers for the tests of the L-SHADE family (test_lshade*.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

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

inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const auto n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace mh::test
