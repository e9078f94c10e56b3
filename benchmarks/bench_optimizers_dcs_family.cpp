// Per-iteration overhead of DCS, SiMIDCS and AROA on a trivially cheap
// problem (f = sum (x_d - 1)^2 on [-100, 100]^D: an interior optimum, so the
// population never collapses onto one clipped corner, which would make the
// attraction-repulsion term trivially zero), at the CEC2022 setting N = 100, D = 10 and the UAV
// setting N = 30, D = 3 (../shared/specs/uav.md section 4). One benchmark
// iteration is one whole run of max_fes = 100 N evaluations (the *_Protocol
// ones: 2000 N); the counter
// "per_iter" is the time of one optimizer iteration (N evaluations for DCS and
// SiMIDCS, 2N for AROA), i.e. essentially the optimizer's own bookkeeping.
// RandomSearch gives the framework's floor for N evaluations in batches.
#include <benchmark/benchmark.h>

#include <vector>

#include "optimizers/attraction_repulsion.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"

namespace {

using mh::test::Sphere;

void run(benchmark::State& state, const char* name, double evals_per_iteration_factor, long long budget_factor = 100) {
    const int n = static_cast<int>(state.range(0));
    const int d = static_cast<int>(state.range(1));
    const long long max_fes = budget_factor * n;
    Sphere p(d, -100, 100, 1.0);
    auto opt = mh::Registry::instance().create(name);
    std::uint64_t seed = 1;
    for (auto _ : state) {
        mh::EvalContext ctx(p, seed++, {.max_fes = max_fes, .population = n});
        mh::run_optimizer(*opt, ctx);
        benchmark::DoNotOptimize(ctx.best_value());
    }
    const double iterations = static_cast<double>(max_fes - n) / (evals_per_iteration_factor * n);
    state.counters["per_iter"] =
        benchmark::Counter(iterations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_SiMIDCS(benchmark::State& s) { run(s, "SiMIDCS", 1); }
void BM_DCS(benchmark::State& s) { run(s, "DCS", 1); }
void BM_AROA(benchmark::State& s) { run(s, "AROA", 2); }
void BM_RandomSearch(benchmark::State& s) { run(s, "RandomSearch", 1); }

BENCHMARK(BM_SiMIDCS)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);

// The CEC 2022 competition's budget at D = 10 (200,000 = 2000 N evaluations):
// late in such a run few individuals move per iteration, which the
// incremental distance matrices of SiMIDCS and AROA exploit.
void BM_SiMIDCS_Protocol(benchmark::State& s) { run(s, "SiMIDCS", 1, 2000); }
void BM_AROA_Protocol(benchmark::State& s) { run(s, "AROA", 2, 2000); }
BENCHMARK(BM_SiMIDCS_Protocol)->Args({100, 10})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AROA_Protocol)->Args({100, 10})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DCS)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AROA)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RandomSearch)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);

// The O(N^2 D) squared-distance matrix alone.
void BM_SquaredDistanceMatrix(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const auto d = static_cast<std::size_t>(state.range(1));
    std::vector<double> X(n * d), S(n * n);
    mh::Rng rng(1);
    for (double& x : X) x = rng.uniform(-100, 100);
    for (auto _ : state) {
        mh::squared_distance_matrix(X, n, d, S);
        benchmark::DoNotOptimize(S.data());
    }
}
BENCHMARK(BM_SquaredDistanceMatrix)->Args({100, 10})->Args({30, 3});

}  // namespace

namespace {

// The attraction-repulsion term of one individual (all N of them per call of
// the benchmark loop), for a neighbourhood of k = N (no selection) and k = N/2.
void BM_AttractionRepulsionPopulation(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const auto d = static_cast<std::size_t>(state.range(1));
    const auto k = static_cast<std::size_t>(state.range(2));
    std::vector<double> X(n * d), S(n * n), F(n), out(d), scratch(n);
    mh::Rng rng(1);
    for (double& x : X) x = rng.uniform(-100, 100);
    for (double& f : F) f = rng.uniform();
    mh::squared_distance_matrix(X, n, d, S);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            mh::attraction_repulsion(X, d, F, i, k, std::span<const double>(S).subspan(i * n, n), 0.01, out, scratch);
            benchmark::DoNotOptimize(out.data());
        }
    }
}
BENCHMARK(BM_AttractionRepulsionPopulation)->Args({100, 10, 100})->Args({100, 10, 99})->Args({100, 10, 50})->Args({100, 10, 5})->Args({30, 3, 30})->Args({30, 3, 15});

}  // namespace
