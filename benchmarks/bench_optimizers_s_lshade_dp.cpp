// S-LSHADE-DP's whole runs against the authors' code. (Its cost per
// generation is measured with the rest of the family in
// bench_optimizers_lshade.cpp: BM_S_LSHADE_DP_PerGeneration.)
//
// FullRun200k: whole runs at D = 10, N_init = 100, max_fes = 200,000 (no
// target stop, the full budget) on the functions whose CPU seconds per run
// the spec's §8.2 gives for the authors' code built with -O3 on this machine
// kind: F4 0.11-0.15 s, F12 0.35-0.37 s, F8 0.43-0.49 s, and the plain sphere
// (the algorithm alone) 0.07 s. Compare the "CPU" column. The CEC 2022 data
// are found as by the suite (MHBENCH_CEC2022_DATA or the installed copy).
//   build/benchmarks/bench_optimizers_s_lshade_dp --benchmark_filter=FullRun
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "cec2022/cec2022.hpp"
#include "optimizers/optimizer.hpp"

namespace {

// f = sum x_j^2 on [-100, 100]^D: the spec's "algorithm alone" problem.
class PlainSphere final : public mh::Problem {
public:
    explicit PlainSphere(int d)
        : mh::Problem("bench:sphere", std::vector<double>(static_cast<std::size_t>(d), -100.0),
                      std::vector<double>(static_cast<std::size_t>(d), 100.0), 0.0) {}
    double evaluate(std::span<const double> x) const override {
        double s = 0;
        for (double v : x) s += v * v;
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }
};

// range(0): CEC 2022 function number, 0 = the plain sphere.
void BM_S_LSHADE_DP_FullRun200k(benchmark::State& state) {
    const int fn = static_cast<int>(state.range(0));
    std::unique_ptr<mh::Problem> problem;
    try {
        problem = fn == 0 ? std::make_unique<PlainSphere>(10)
                          : mh::cec2022::make_problem(fn, 10, mh::cec2022::resolve_data_dir());
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    auto opt = mh::Registry::instance().create("S-LSHADE-DP");
    std::uint64_t seed = 1;
    double error = 0;
    for (auto _ : state) {
        mh::EvalContext ctx(*problem, seed++, {.max_fes = 200000, .population = 100});
        mh::run_optimizer(*opt, ctx);
        error += ctx.best_error();
    }
    state.counters["mean_error"] = benchmark::Counter(error / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_S_LSHADE_DP_FullRun200k)->Arg(0)->Arg(4)->Arg(8)->Arg(12)->Unit(benchmark::kMillisecond);

}  // namespace
