// One test-UAV flight of the scenario experiment (PSCM experiment mode: the 15
// interference UAVs plus one planned UAV), per scenario and optimizer; the
// guidance route map of a world and one A* route search per mission
// (planning/route.hpp; once per (mission, start) in a study).
//   build/benchmarks/bench_pscm --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include "experiments/uav/uav_experiment.hpp"
#include "experiments/uav/uav_report.hpp"
#include "planning/route.hpp"

namespace {

using namespace mh::uav;

void BM_PscmFlight(benchmark::State& state, ScenarioId id, std::string optimizer, int uav, bool guided = false) {
    const World w = build_world(id);
    const auto inter = interference_agents(w);
    std::shared_ptr<const Route> route;
    if (guided) {  // the route is searched once per mission in a study, outside the flights
        const Mission m = missions(id).at(static_cast<std::size_t>((uav - 1) % 4));
        route = std::make_shared<const Route>(route_map(w, route_params(w, w.params.cost, default_guidance_params())),
                                              m.start, m.end);
    }
    PscmOptions o;
    o.optimizer = optimizer;
    o.base_seed = uav_base_seed(optimizer, w.params.name, 0);
    o.cost = w.params.cost;
    long long steps = 0;
    for (auto _ : state) {
        const FlightResult f = run_test_uav(w, inter, o, uav, route);
        steps += f.steps;
        benchmark::DoNotOptimize(f.length);
    }
    state.counters["steps"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
    state.counters["plans/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_PscmFlight, s1_m1_SiMIDCS, ScenarioId::Field, std::string("SiMIDCS"), 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PscmFlight, s1_m1_RandomSearch, ScenarioId::Field, std::string("RandomSearch"), 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PscmFlight, s2_m2_SiMIDCS, ScenarioId::Urban, std::string("SiMIDCS"), 2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PscmFlight, s2_m2_SiMIDCS_guided, ScenarioId::Urban, std::string("SiMIDCS"), 2, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PscmFlight, s2_m3_SiMIDCS, ScenarioId::Urban, std::string("SiMIDCS"), 3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PscmFlight, s2_m3_SiMIDCS_guided, ScenarioId::Urban, std::string("SiMIDCS"), 3, true)->Unit(benchmark::kMillisecond);

// The route map (required altitudes, blocked cells) of a world: once per study.
void BM_RouteMap(benchmark::State& state, ScenarioId id) {
    const World w = build_world(id);
    const RouteParams p = route_params(w, w.params.cost, default_guidance_params());
    for (auto _ : state) benchmark::DoNotOptimize(route_map(w, p)->free_cells());
}
BENCHMARK_CAPTURE(BM_RouteMap, s1, ScenarioId::Field)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RouteMap, s2, ScenarioId::Urban)->Unit(benchmark::kMillisecond);

// One A* route search start -> target of a mission (1000 x 1000 grid in Scenario 2).
void BM_RouteSearch(benchmark::State& state, ScenarioId id, int mission) {
    const World w = build_world(id);
    const auto map = route_map(w, route_params(w, w.params.cost, default_guidance_params()));
    const Mission m = missions(id).at(static_cast<std::size_t>(mission - 1));
    std::size_t expanded = 0;
    for (auto _ : state) {
        const Route r(map, m.start, m.end);
        expanded += r.stats().expanded;
        benchmark::DoNotOptimize(r.length());
    }
    state.counters["expanded"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kAvgIterations);
}
BENCHMARK_CAPTURE(BM_RouteSearch, s1_m1, ScenarioId::Field, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RouteSearch, s2_m1, ScenarioId::Urban, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RouteSearch, s2_m2, ScenarioId::Urban, 2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RouteSearch, s2_m3, ScenarioId::Urban, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RouteSearch, s2_m4, ScenarioId::Urban, 4)->Unit(benchmark::kMillisecond);

}  // namespace
