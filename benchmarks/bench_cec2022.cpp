// ns per evaluation of every CEC2022 function at D = 10 and 20, one point at
// a time (evaluate) and in batches of 100 (evaluate_batch). The counter
// ns_per_eval is the time of one evaluation; items_per_second its inverse.
//   build/benchmarks/bench_cec2022 --benchmark_filter=batch
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "cec2022/cec2022.hpp"
#include "optimizers/rng.hpp"

namespace {

constexpr int kPoints = 100;

struct Setup {
    std::unique_ptr<mh::Problem> problem;
    std::vector<double> xs;
    std::string error;
};

Setup make(int function, int dim) {
    Setup s;
    try {
        s.problem = mh::cec2022::make_problem(function, dim, mh::cec2022::resolve_data_dir());
    } catch (const std::exception& e) {
        s.error = e.what();
        return s;
    }
    mh::Rng rng(20221 + static_cast<std::uint64_t>(function * 100 + dim));
    s.xs.resize(static_cast<std::size_t>(kPoints * dim));
    for (auto& v : s.xs) v = rng.uniform(-100.0, 100.0);
    return s;
}

void counters(benchmark::State& state, long long evals) {
    state.SetItemsProcessed(evals);
    state.counters["ns_per_eval"] =
        benchmark::Counter(static_cast<double>(evals) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void single(benchmark::State& state) {
    const int f = static_cast<int>(state.range(0)), d = static_cast<int>(state.range(1));
    const auto s = make(f, d);
    if (!s.problem) {
        state.SkipWithError(s.error.c_str());
        return;
    }
    const auto dim = static_cast<std::size_t>(d);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(s.problem->evaluate(std::span(s.xs).subspan(i * dim, dim)));
        i = (i + 1 == kPoints) ? 0 : i + 1;
    }
    counters(state, static_cast<long long>(state.iterations()));
}

void batch(benchmark::State& state) {
    const int f = static_cast<int>(state.range(0)), d = static_cast<int>(state.range(1));
    const auto s = make(f, d);
    if (!s.problem) {
        state.SkipWithError(s.error.c_str());
        return;
    }
    std::vector<double> out(kPoints);
    for (auto _ : state) {
        s.problem->evaluate_batch(s.xs, out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    counters(state, static_cast<long long>(state.iterations()) * kPoints);
}

void args(benchmark::internal::Benchmark* b) {
    b->ArgNames({"F", "D"});
    for (int d : {10, 20})
        for (int f = 1; f <= 12; ++f) b->Args({f, d});
}

BENCHMARK(single)->Apply(args);
BENCHMARK(batch)->Apply(args);

}  // namespace
