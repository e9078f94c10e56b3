// EA4eig's cost: per generation on a trivially cheap problem, and whole CEC
// 2022 runs at the competition budget of D = 10.
//
// PerGeneration: n_min = N keeps the population at N (every generation has N
// trials, whichever component runs) and cma_stop_action = reset keeps the
// run going; 200 generations after the initialisation, at N = 100, D = 10
// and N = 30, D = 3. "per_generation" is the wall time of one generation, the
// evaluation of the N trials on the sphere (N * D multiply-adds) included.
//
// Cec2022Run200k: one full run, 200,000 evaluations, D = 10, N = 100, the
// defaults (so a run may end early at the CMA-ES stop, as the reference's
// would), on the functions the winners' specs timed for their authors' codes
// (F1, F4, F6, F7, F8, F9, F12). EA4eig's reference is MATLAB; the specs give
// no time for it. Needs the CEC 2022 data (MHBENCH_CEC2022_DATA or the
// default data dir); skipped with an error otherwise.
//   build/benchmarks/bench_optimizers_ea4eig --benchmark_filter=Cec2022
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "cec2022/cec2022.hpp"
#include "benchmarks/shade_bench.hpp"
#include "optimizers/optimizer.hpp"

namespace {

using mh::bench::CheapSphere;

void BM_EA4eig_PerGeneration(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const int d = static_cast<int>(state.range(1));
    constexpr long long kGenerations = 200;
    CheapSphere p(d);
    auto opt = mh::Registry::instance().create("EA4eig", {{"n_min", std::to_string(n)}, {"cma_stop_action", "reset"}});
    std::uint64_t seed = 1;
    for (auto _ : state) {
        mh::EvalContext ctx(p, seed++, {.max_fes = n * (kGenerations + 1), .population = n});
        mh::run_optimizer(*opt, ctx);
        benchmark::DoNotOptimize(ctx.best_value());
    }
    state.counters["per_generation"] = benchmark::Counter(static_cast<double>(kGenerations),
                                                          benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}
BENCHMARK(BM_EA4eig_PerGeneration)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);

void BM_EA4eig_Cec2022Run200k(benchmark::State& state) {
    const int f = static_cast<int>(state.range(0));
    std::unique_ptr<mh::Problem> p;
    try {
        p = mh::cec2022::make_problem(f, 10, mh::cec2022::resolve_data_dir());
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    auto opt = mh::Registry::instance().create("EA4eig");
    std::uint64_t seed = 1;
    long long used = 0;
    for (auto _ : state) {
        mh::EvalContext ctx(*p, seed++, {.max_fes = 200000, .population = 100});
        mh::run_optimizer(*opt, ctx);
        used += ctx.used();
        benchmark::DoNotOptimize(ctx.best_value());
    }
    state.counters["evals_per_run"] = benchmark::Counter(static_cast<double>(used) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_EA4eig_Cec2022Run200k)
    ->Arg(1)->Arg(4)->Arg(6)->Arg(7)->Arg(8)->Arg(9)->Arg(12)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
