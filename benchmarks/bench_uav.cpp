// Speed of the UAV local-path cost (planning/cost.hpp) and of one local plan.
//
//   BM_UavEval/<snapshot>         one evaluation (ns per evaluation)
//   BM_UavEvalBatch/<snapshot>    evaluate_batch of 30 points (the population), per evaluation
//   BM_UavContext/<snapshot>      building the per-plan evaluator (DGM patch, nearby objects)
//   BM_UavLocalPlan/<optimizer>/<snapshot>   context + one optimizer run, N = 30, 900 evaluations
//
// Scenario 1: uav:s1-m2-t32 (13 cylinders and 15 interference segments given,
// cylinder 8 and I.11 near, pre-avoidance on; the ground is far below, so C2
// is skipped) and uav:s1-m1-t14 (the same with 82 m hills: C2 computed).
// Scenario 2: uav:s2-m3-t44 (the dilated 1000 x 1000 DGM, 15 segments). Local plans run for RandomSearch and
// SiMIDCS (skipped while not registered) and for every name listed in the
// environment variable MHBENCH_UAV_OPTIMIZERS (comma-separated).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "experiments/suites/problems.hpp"
#include "optimizers/optimizer.hpp"
#include "planning/snapshot.hpp"
#include "planning/streams.hpp"

namespace {

using namespace mh::uav;

const char* const kSnapshots[] = {"s1-m2-t32", "s1-m1-t14", "s2-m3-t44"};

std::vector<double> decisions(std::size_t n, std::uint64_t seed) {
    mh::Rng rng(seed);
    std::vector<double> xs;
    for (std::size_t i = 0; i < n; ++i) {
        xs.push_back(rng.uniform(2, 10));
        xs.push_back(rng.uniform(0, kPi));
        xs.push_back(rng.uniform(-kPi, kPi));
    }
    return xs;
}

void BM_UavEval(benchmark::State& state, std::string id) {
    const auto p = mh::make_problem("uav:" + id, 3);
    const auto xs = decisions(1024, 1);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(p->evaluate(std::span<const double>(xs.data() + 3 * i, 3)));
        i = (i + 1) & 1023;
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_UavEvalBatch(benchmark::State& state, std::string id) {
    const auto p = mh::make_problem("uav:" + id, 3);
    constexpr std::size_t n = 30;
    const auto xs = decisions(n * 32, 2);
    std::vector<double> out(n);
    std::size_t b = 0;
    for (auto _ : state) {
        p->evaluate_batch(std::span<const double>(xs.data() + 3 * n * b, 3 * n), out);
        benchmark::DoNotOptimize(out.data());
        b = (b + 1) & 31;
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}

const Snapshot& snapshot(const std::string& id) {
    for (const auto& s : snapshots())
        if (id == s.name) return s;
    std::abort();
}

void BM_UavContext(benchmark::State& state, std::string id) {
    const Snapshot& s = snapshot(id);
    const World w = build_world(s.scenario);
    const PlanContext c = snapshot_context(w, s.mission, s.step);
    for (auto _ : state) {
        LocalPathCost f("bench", *w.planning, w.cylinders, w.params.region, c, w.params.cost);
        benchmark::DoNotOptimize(&f);
    }
}

void BM_UavLocalPlan(benchmark::State& state, std::string optimizer, std::string id) {
    if (!mh::Registry::instance().find(optimizer)) {
        state.SkipWithError((optimizer + " is not registered").c_str());
        return;
    }
    const Snapshot& s = snapshot(id);
    const World w = build_world(s.scenario);
    const PlanContext c = snapshot_context(w, s.mission, s.step);
    std::uint64_t t = 0;
    double sink = 0;
    for (auto _ : state) {
        const LocalPathCost f("bench", *w.planning, w.cylinders, w.params.region, c, w.params.cost);
        auto opt = mh::Registry::instance().create(optimizer);
        mh::EvalContext ctx(f, plan_seed(12345, 1, t++), {.max_fes = 900, .population = 30});
        mh::run_optimizer(*opt, ctx);
        sink += ctx.best_value();
    }
    benchmark::DoNotOptimize(sink);
    state.SetItemsProcessed(state.iterations() * 900);
}

[[maybe_unused]] const bool registered = [] {
    for (const char* id : kSnapshots) {
        benchmark::RegisterBenchmark((std::string("BM_UavEval/") + id).c_str(), BM_UavEval, std::string(id));
        benchmark::RegisterBenchmark((std::string("BM_UavEvalBatch/") + id).c_str(), BM_UavEvalBatch, std::string(id));
        benchmark::RegisterBenchmark((std::string("BM_UavContext/") + id).c_str(), BM_UavContext, std::string(id))
            ->Unit(benchmark::kMicrosecond);
    }
    std::vector<std::string> names = {"RandomSearch", "SiMIDCS"};
    if (const char* e = std::getenv("MHBENCH_UAV_OPTIMIZERS")) {
        std::string list = e;
        for (std::size_t a = 0; a <= list.size();) {
            const std::size_t b = std::min(list.find(',', a), list.size());
            if (b > a && std::find(names.begin(), names.end(), list.substr(a, b - a)) == names.end())
                names.push_back(list.substr(a, b - a));
            a = b + 1;
        }
    }
    for (const auto& n : names)
        for (const char* id : kSnapshots)
            benchmark::RegisterBenchmark(("BM_UavLocalPlan/" + n + "/" + id).c_str(), BM_UavLocalPlan, n,
                                         std::string(id))
                ->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace
