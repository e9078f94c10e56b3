// The optimizers' own cost per iteration (EO, AHA, GKSO) on a trivially cheap
// problem (the sphere), at N = 100, D = 10 and N = 30, D = 3. Each benchmark
// iteration is one whole run of 50 algorithm iterations (initialisation
// included); the counter "per_iter" is the wall time per algorithm iteration
// and "evals_per_iter" the evaluations it made. "EvalOnly" is the cost of the
// evaluations themselves (N points through the context), to subtract.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "optimizers/aha.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"

namespace {

using mh::test::Sphere;

constexpr long long kIters = 50;

void run(benchmark::State& state, const std::string& name, long long max_fes,
         const std::map<std::string, std::string>& overrides) {
    const int n = static_cast<int>(state.range(0));
    const Sphere p(static_cast<int>(state.range(1)));
    std::uint64_t seed = 1;
    long long evals = 0;
    for (auto _ : state) {
        auto opt = mh::Registry::instance().create(name, overrides);
        mh::EvalContext ctx(p, seed++, {.max_fes = max_fes, .population = n});
        mh::run_optimizer(*opt, ctx);
        benchmark::DoNotOptimize(ctx.best_value());
        evals += ctx.used();
    }
    state.counters["per_iter"] = benchmark::Counter(static_cast<double>(kIters),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
    state.counters["evals_per_iter"] =
        static_cast<double>(evals) / static_cast<double>(state.iterations()) / static_cast<double>(kIters);
}

void BM_EO(benchmark::State& s) { run(s, "EO", s.range(0) * kIters, {}); }
void BM_AHA(benchmark::State& s) { run(s, "AHA", mh::aha::evaluations(kIters, s.range(0)), {}); }
void BM_GKSO(benchmark::State& s) {
    run(s, "GKSO", s.range(0) * (1 + 4 * kIters), {{"iterations", std::to_string(kIters)}});
}

// N evaluations through the context, one batch and one at a time (the
// evaluation cost contained in one iteration of EO / of AHA and GKSO stage 4).
void BM_EvalOnly(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const Sphere p(static_cast<int>(state.range(1)));
    const auto d = static_cast<std::size_t>(state.range(1));
    std::vector<double> xs(static_cast<std::size_t>(n) * d, 1.0), f(static_cast<std::size_t>(n));
    mh::EvalContext ctx(p, 1, {.max_fes = 1LL << 62, .population = n});
    for (auto _ : state) {
        if (state.range(2) == 0) {
            ctx.evaluate_batch(xs, f);
        } else {
            for (int i = 0; i < n; ++i)
                f[static_cast<std::size_t>(i)] = ctx.evaluate(std::span<const double>(xs).subspan(static_cast<std::size_t>(i) * d, d));
        }
        benchmark::DoNotOptimize(f.data());
    }
}

}  // namespace

BENCHMARK(BM_EO)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AHA)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GKSO)->Args({100, 10})->Args({30, 3})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvalOnly)->Args({100, 10, 0})->Args({100, 10, 1})->Args({30, 3, 0})->Args({30, 3, 1})->Unit(benchmark::kMicrosecond);
