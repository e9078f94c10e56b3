// One test-UAV flight of the scenario experiment (PSCM experiment mode: the 15
// interference UAVs plus one planned UAV), per scenario and optimizer.
//   build/benchmarks/bench_pscm --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include "experiments/uav/uav_experiment.hpp"
#include "experiments/uav/uav_report.hpp"

namespace {

using namespace mh::uav;

void BM_PscmFlight(benchmark::State& state, ScenarioId id, std::string optimizer, int uav) {
    const World w = build_world(id);
    const auto inter = interference_agents(w);
    PscmOptions o;
    o.optimizer = optimizer;
    o.base_seed = uav_base_seed(optimizer, w.params.name, 0);
    o.cost = w.params.cost;
    long long steps = 0;
    for (auto _ : state) {
        const FlightResult f = run_test_uav(w, inter, o, uav);
        steps += f.steps;
        benchmark::DoNotOptimize(f.length);
    }
    state.counters["steps"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
    state.counters["plans/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_PscmFlight, s1_m1_SiMIDCS, ScenarioId::Field, std::string("SiMIDCS"), 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PscmFlight, s1_m1_RandomSearch, ScenarioId::Field, std::string("RandomSearch"), 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PscmFlight, s2_m2_SiMIDCS, ScenarioId::Urban, std::string("SiMIDCS"), 2)->Unit(benchmark::kMillisecond);

}  // namespace
