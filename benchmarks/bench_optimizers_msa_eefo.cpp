// The optimizers' own cost, per iteration (N evaluations), for MSA and EEFO
// (RandomSearch as the floor: drawing points and the context's bookkeeping)
// on a trivially cheap problem, at N = 100, D = 10 and N = 30, D = 3, and
// the cost of one Lévy step.
//
// A run spends max_fes = 101 N evaluations (100 iterations after the initial
// population); the counter "per_iter" is the wall time per N evaluations.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "optimizers/levy.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"

namespace {

using mh::test::Sphere;

void run(benchmark::State& state, const std::string& name) {
    const int n = static_cast<int>(state.range(0));
    const int d = static_cast<int>(state.range(1));
    const Sphere problem(d);
    const long long iterations = 100;
    const long long max_fes = n * (iterations + 1);
    auto opt = mh::Registry::instance().create(name);
    std::uint64_t seed = 1;
    for (auto _ : state) {
        mh::EvalContext ctx(problem, seed++, {.max_fes = max_fes, .population = n});
        mh::run_optimizer(*opt, ctx);
        benchmark::DoNotOptimize(ctx.best_value());
    }
    state.counters["per_iter"] = benchmark::Counter(static_cast<double>(iterations * state.iterations()),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["per_eval"] = benchmark::Counter(static_cast<double>(max_fes * state.iterations()),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_MSA(benchmark::State& state) { run(state, "MSA"); }
void BM_EEFO(benchmark::State& state) { run(state, "EEFO"); }
void BM_RandomSearch(benchmark::State& state) { run(state, "RandomSearch"); }

// One Mantegna step (two Box-Muller normals and a pow): the unit cost of MSA's
// N x D Lévy matrix per generation and of EEFO's migrating move.
void BM_LevyStep(benchmark::State& state) {
    const mh::LevyStep levy(1.5);
    mh::Rng rng(1);
    for (auto _ : state) benchmark::DoNotOptimize(levy.step(rng));
}

}  // namespace

BENCHMARK(BM_LevyStep);
BENCHMARK(BM_MSA)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EEFO)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RandomSearch)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMillisecond);
