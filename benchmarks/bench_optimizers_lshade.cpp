// The optimizers' own cost per generation (LSHADE, LSHADE_cnEpSin,
// LSHADE_SPACMA, S-LSHADE-DP) on a trivially cheap problem (the sphere: D multiply-adds per
// point), at N = 100, D = 10 and N = 30, D = 3.
//
// PerGeneration: n_min = N keeps the population at N for the whole run, so
// every generation has exactly N trials; 200 generations after the
// initialisation. The "per_generation" counter is the wall time of one
// generation, evaluation of the N trials included (about N * D * 1 ns here).
// FullRun: the default schedule (N_init = N shrinking to 4) at max_fes = 10,000.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "benchmarks/shade_bench.hpp"
#include "optimizers/optimizer.hpp"

namespace {

using mh::bench::CheapSphere;
using mh::bench::per_generation;

void full_run(benchmark::State& state, const std::string& name) {
    const int n = static_cast<int>(state.range(0));
    const int d = static_cast<int>(state.range(1));
    CheapSphere p(d);
    auto opt = mh::Registry::instance().create(name);
    std::uint64_t seed = 1;
    for (auto _ : state) {
        mh::EvalContext ctx(p, seed++, {.max_fes = 10000, .population = n});
        mh::run_optimizer(*opt, ctx);
        benchmark::DoNotOptimize(ctx.best_value());
    }
}

#define MH_SHADE_BENCH(Id, Name)                                                                                      \
    void BM_##Id##_PerGeneration(benchmark::State& s) { per_generation(s, Name); }                                  \
    BENCHMARK(BM_##Id##_PerGeneration)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);              \
    void BM_##Id##_FullRun10k(benchmark::State& s) { full_run(s, Name); }                                           \
    BENCHMARK(BM_##Id##_FullRun10k)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMillisecond);

MH_SHADE_BENCH(LSHADE, "LSHADE")
MH_SHADE_BENCH(LSHADE_cnEpSin, "LSHADE_cnEpSin")
MH_SHADE_BENCH(LSHADE_SPACMA, "LSHADE_SPACMA")
MH_SHADE_BENCH(S_LSHADE_DP, "S-LSHADE-DP")

}  // namespace
