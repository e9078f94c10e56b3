// The NL-SHADE family (NL-SHADE-LBC, NL-SHADE-RSP-MID): the optimizers' own
// cost per generation, and whole competition runs to compare with the
// authors' codes.
//
// PerGeneration: on a trivially cheap problem (the sphere: D multiply-adds per
// point) at N = 100, D = 10 and N = 30, D = 3; n_min = N keeps the first-cycle
// population at N, so every generation has N trials (plus NL-SHADE-RSP-MID's
// one or two midpoints); 200 generations after the initialisation. The
// "per_generation" counter is the wall time of one generation, evaluations
// included (about N * D * 1 ns here).
//
// CompetitionRun: one whole run at D = 10, max_fes = 200,000, the entry's
// population (23 D for LBC, 5 D for RSP-MID), on the CEC 2022 functions whose
// reference CPU seconds the specs' section 8.2 give (NL-SHADE-LBC: F1 0.12,
// F6 0.13, F7 0.39, F12 0.36 s; NL-SHADE-RSP-MID: F4 0.47, F8 0.83, F9 0.51,
// F12 0.74 s; one core of this machine kind, clock()). Compare the "CPU"
// column. Needs the CEC 2022 data (skipped with a message otherwise).
//   build/benchmarks/bench_optimizers_nl_shade --benchmark_filter=Competition
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "benchmarks/shade_bench.hpp"
#include "cec2022/cec2022.hpp"
#include "optimizers/optimizer.hpp"

namespace {

using mh::bench::per_generation;

void competition_run(benchmark::State& state, const std::string& name, int pop_per_dim) {
    const int function = static_cast<int>(state.range(0));
    constexpr int kDim = 10;
    std::unique_ptr<mh::Problem> p;
    try {
        p = mh::cec2022::make_problem(function, kDim, mh::cec2022::resolve_data_dir());
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    if (p->lower()[0] != -100.0 || p->upper()[0] != 100.0) {
        state.SkipWithError("the competition box is [-100, 100]");
        return;
    }
    auto opt = mh::Registry::instance().create(name);
    std::uint64_t seed = 1;
    double error = 0;
    for (auto _ : state) {
        mh::EvalContext ctx(*p, seed++, {.max_fes = 200000, .population = pop_per_dim * kDim});
        mh::run_optimizer(*opt, ctx);
        error += ctx.best_error();
    }
    state.counters["mean_error"] = error / static_cast<double>(state.iterations());
}

void BM_NL_SHADE_LBC_PerGeneration(benchmark::State& s) { per_generation(s, "NL-SHADE-LBC"); }
BENCHMARK(BM_NL_SHADE_LBC_PerGeneration)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);
// At most 2 midpoints per generation.
void BM_NL_SHADE_RSP_MID_PerGeneration(benchmark::State& s) { per_generation(s, "NL-SHADE-RSP-MID", 2); }
BENCHMARK(BM_NL_SHADE_RSP_MID_PerGeneration)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);

void BM_NL_SHADE_LBC_CompetitionRun(benchmark::State& s) { competition_run(s, "NL-SHADE-LBC", 23); }
BENCHMARK(BM_NL_SHADE_LBC_CompetitionRun)->Arg(1)->Arg(6)->Arg(7)->Arg(12)->Unit(benchmark::kMillisecond)->Iterations(5);
void BM_NL_SHADE_RSP_MID_CompetitionRun(benchmark::State& s) { competition_run(s, "NL-SHADE-RSP-MID", 5); }
BENCHMARK(BM_NL_SHADE_RSP_MID_CompetitionRun)->Arg(4)->Arg(8)->Arg(9)->Arg(12)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
