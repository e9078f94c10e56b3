// Shared by the benchmarks of the SHADE descendants (bench_optimizers_lshade,
// bench_optimizers_nl_shade): a trivially cheap problem and the cost of one
// generation.
#pragma once

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "optimizers/optimizer.hpp"

namespace mh::bench {

// (x - 1.5)^2 summed over the coordinates, on [-100, 100]^D: D multiply-adds per point.
class CheapSphere final : public Problem {
public:
    explicit CheapSphere(int d)
        : Problem("bench:sphere", std::vector<double>(static_cast<std::size_t>(d), -100.0),
                  std::vector<double>(static_cast<std::size_t>(d), 100.0), 0.0) {}
    double evaluate(std::span<const double> x) const override {
        double s = 0;
        for (double v : x) s += (v - 1.5) * (v - 1.5);
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }
};

// Runs of 200 generations after the initialisation with n_min = N (the
// population stays at N = range(0), D = range(1)); `extra` evaluations per
// generation beyond the N trials at most. Counter per_generation: the time of
// one generation, evaluations included.
inline void per_generation(benchmark::State& state, const std::string& name, long long extra = 0) {
    const int n = static_cast<int>(state.range(0));
    const int d = static_cast<int>(state.range(1));
    constexpr long long kGenerations = 200;
    CheapSphere p(d);
    auto opt = Registry::instance().create(name, {{"n_min", std::to_string(n)}});
    std::uint64_t seed = 1;
    for (auto _ : state) {
        EvalContext ctx(p, seed++, {.max_fes = n + kGenerations * (n + extra), .population = n});
        run_optimizer(*opt, ctx);
        benchmark::DoNotOptimize(ctx.best_value());
    }
    state.counters["per_generation"] = benchmark::Counter(static_cast<double>(kGenerations),
                                                          benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}

}  // namespace mh::bench
