// The CEC 2022 report's algorithm complexity (spec cec2022_competition.md
// 1.8, optional; never a test): T0 the fixed scalar loop of 200,000
// iterations, T1 200,000 evaluations of F1 at dimension D (in batches of 100,
// the style of the optimizers' generations), T2 a complete run of the
// algorithm on F1 with 200,000 evaluations (no target stop; the benchmark's
// time per iteration, 5 iterations = the report's mean over 5 runs). Counters
// T0, T1 (seconds, measured once per benchmark) and ratio = (T2 - T1) / T0.
// Population 100 for every algorithm (the competition study's default).
// Read "bench_competition_complexity" as the report's table: T0, T1, T2 and
// (T2 - T1) / T0 per algorithm and D.
//   build/benchmarks/bench_competition_complexity --benchmark_filter='NL-SHADE-LBC/'
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cec2022/cec2022.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/rng.hpp"

namespace {

constexpr long long kEvaluations = 200000;
constexpr int kBatch = 100, kRuns = 5;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double t0_seconds() {
    const auto start = std::chrono::steady_clock::now();
    double x = 0.55;
    for (long long i = 0; i < kEvaluations; ++i) {
        x = x + x;
        x = x / 2;
        x = x * x;
        x = std::sqrt(x);
        x = std::log(x);
        x = std::exp(x);
        x = x / (x + 2);
        benchmark::DoNotOptimize(x);
    }
    return seconds_since(start);
}

double t1_seconds(const mh::Problem& p, int dim) {
    mh::Rng rng(20220 + static_cast<std::uint64_t>(dim));
    std::vector<double> xs(static_cast<std::size_t>(kBatch * dim)), out(kBatch);
    for (auto& v : xs) v = rng.uniform(-100.0, 100.0);
    const auto start = std::chrono::steady_clock::now();
    for (long long done = 0; done < kEvaluations; done += kBatch) {
        p.evaluate_batch(xs, out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    return seconds_since(start);
}

void complexity(benchmark::State& state, const std::string& name, int dim) {
    std::unique_ptr<mh::Problem> p;
    try {
        p = mh::cec2022::make_problem(1, dim, mh::cec2022::resolve_data_dir());
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    const double t0 = t0_seconds(), t1 = t1_seconds(*p, dim);
    auto opt = mh::Registry::instance().create(name, {});
    std::uint64_t seed = 1;
    double t2_sum = 0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        mh::EvalContext ctx(*p, seed++, {.max_fes = kEvaluations, .population = 100});
        mh::run_optimizer(*opt, ctx);
        benchmark::DoNotOptimize(ctx.best_value());
        t2_sum += seconds_since(start);
    }
    const double t2 = t2_sum / static_cast<double>(state.iterations());
    state.counters["T0"] = t0;
    state.counters["T1"] = t1;
    state.counters["T2"] = t2;
    state.counters["ratio"] = (t2 - t1) / t0;
}

// The registered optimizers of the competition study (named here: the
// registry fills itself during static initialisation, in no fixed order).
[[maybe_unused]] const bool registered = [] {
    for (const char* name : {"LSHADE", "LSHADE_cnEpSin", "LSHADE_SPACMA", "GKSO", "EO", "DCS", "EEFO", "AHA", "AROA",
                             "SiMIDCS", "MSA", "NL-SHADE-LBC", "NL-SHADE-RSP-MID", "S-LSHADE-DP", "EA4eig"}) {
        for (int dim : {10, 20})
            benchmark::RegisterBenchmark((std::string(name) + "/D" + std::to_string(dim)).c_str(),
                                         [name, dim](benchmark::State& s) { complexity(s, name, dim); })
                ->Iterations(kRuns)
                ->Unit(benchmark::kMillisecond);
    }
    return true;
}();

}  // namespace
