// What the EvalContext adds per evaluation (counting, budget check,
// best-so-far, checkpoints) over calling the problem directly, on a trivially
// cheap problem (a sum of the coordinates, D = 10), for single evaluations and
// batches of 100. Compare the eval_time counters of each Direct/Context pair;
// docs/studies.md records the numbers.
#include <benchmark/benchmark.h>

#include <vector>

#include "optimizers/context.hpp"
#include "optimizers/rng.hpp"

namespace {

constexpr int kDim = 10;
constexpr std::size_t kPoints = 4096;  // cycled through, so the best improves rarely, as in a real run

class Cheap final : public mh::Problem {
public:
    Cheap() : Problem("bench:sum", std::vector<double>(kDim, -1.0), std::vector<double>(kDim, 1.0), 0.0) {}
    double evaluate(std::span<const double> x) const override {
        double s = 0;
        for (double v : x) s += v;
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        for (std::size_t i = 0; i < out.size(); ++i) {
            double s = 0;
            for (int j = 0; j < kDim; ++j) s += xs[i * kDim + static_cast<std::size_t>(j)];
            out[i] = s;
        }
    }
};

std::vector<double> points() {
    mh::Rng rng(1);
    std::vector<double> xs(kPoints * kDim);
    for (double& v : xs) v = rng.uniform(-1.0, 1.0);
    return xs;
}

void per_eval(benchmark::State& state, std::size_t per_iteration) {
    state.counters["eval_time"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * static_cast<double>(per_iteration),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

mh::EvalContext::Options options() {
    // a budget no benchmark exhausts; the default checkpoints of that budget
    return {.max_fes = 1'000'000'000'000LL, .population = 100};
}

void Direct_Single(benchmark::State& state) {
    const Cheap p;
    const auto xs = points();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(p.evaluate(std::span<const double>(xs).subspan(i * kDim, kDim)));
        i = (i + 1) % kPoints;
    }
    per_eval(state, 1);
}

void Context_Single(benchmark::State& state) {
    const Cheap p;
    const auto xs = points();
    mh::EvalContext ctx(p, 1, options());
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(ctx.evaluate(std::span<const double>(xs).subspan(i * kDim, kDim)));
        i = (i + 1) % kPoints;
    }
    per_eval(state, 1);
}

constexpr std::size_t kBatch = 100;

void Direct_Batch100(benchmark::State& state) {
    const Cheap p;
    const auto xs = points();
    std::vector<double> out(kBatch);
    std::size_t i = 0;
    for (auto _ : state) {
        p.evaluate_batch(std::span<const double>(xs).subspan(i * kDim, kBatch * kDim), out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
        i = (i + kBatch) % (kPoints - kBatch);
    }
    per_eval(state, kBatch);
}

void Context_Batch100(benchmark::State& state) {
    const Cheap p;
    const auto xs = points();
    std::vector<double> out(kBatch);
    mh::EvalContext ctx(p, 1, options());
    std::size_t i = 0;
    for (auto _ : state) {
        ctx.evaluate_batch(std::span<const double>(xs).subspan(i * kDim, kBatch * kDim), out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
        i = (i + kBatch) % (kPoints - kBatch);
    }
    per_eval(state, kBatch);
}

void Context_Batch100_Improvements(benchmark::State& state) {
    const Cheap p;
    const auto xs = points();
    std::vector<double> out(kBatch);
    auto o = options();
    o.record_improvements = true;
    mh::EvalContext ctx(p, 1, o);
    std::size_t i = 0;
    for (auto _ : state) {
        ctx.evaluate_batch(std::span<const double>(xs).subspan(i * kDim, kBatch * kDim), out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
        i = (i + kBatch) % (kPoints - kBatch);
    }
    per_eval(state, kBatch);
}

}  // namespace

BENCHMARK(Direct_Single);
BENCHMARK(Context_Single);
BENCHMARK(Direct_Batch100);
BENCHMARK(Context_Batch100);
BENCHMARK(Context_Batch100_Improvements);
