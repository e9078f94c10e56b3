// UAV studies: the parallel execution with resume (one PSCM simulation per
// test UAV, or per algorithm for the pursuit), guidance routes, shards and
// merge. Study files: uav_study.cpp; the run log: uav_runlog.cpp; metrics:
// uav_metrics.cpp; the outputs: uav_report.cpp.
#include "experiments/uav/uav_experiment.hpp"
#include "experiments/uav/uav_html_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <omp.h>

#include "experiments/io/json_input.hpp"
#include "experiments/io/output_files.hpp"
#include "experiments/uav/uav_figures.hpp"
#include "experiments/uav/uav_report.hpp"
#include "experiments/uav/uav_runlog.hpp"
#include "optimizers/printable.hpp"

namespace mh::uav {

using analysis::write_file_atomic;

using nlohmann::json;

UavRunSummary run_uav_study_file(const std::filesystem::path& file, const UavRunOptions& options) {
    const UavStudy study = load_uav_study(file);
    const UavRunSummary s = run_uav_study(study, options);
    if (s.flights_missing > 0)
        std::printf("%s: %d flights (%d run, %d from the log, %d still missing) in %.1f s; no outputs yet\n",
                    study.name.c_str(), s.flights_total, s.flights_run, s.flights_skipped, s.flights_missing,
                    s.wall_seconds);
    else
        std::printf("%s: %d flights (%d run, %d from the log) in %.1f s; outputs in %s\n", study.name.c_str(),
                    s.flights_total, s.flights_run, s.flights_skipped, s.wall_seconds, options.out.string().c_str());
    return s;
}

namespace {

PlannedAgent test_agent(const World& w, int id) {
    const int mission = (id - 1) % 4 + 1;
    const Mission m = missions(w.params.id).at(static_cast<std::size_t>(mission - 1));
    PlannedAgent a;
    a.id = id;
    a.label = fmt::format("T.{}", id);
    a.mission = mission;
    a.group = "test";
    a.sees = {"interference"};
    a.radius = w.params.radius;
    a.start = m.start;
    a.target = m.end;
    a.target_radius = w.params.target_radius;
    a.time_limit = w.params.time_limit;
    return a;
}

PscmOptions pscm_options(const UavStudy& s, const World& w, const UavAlgorithm& a) {
    PscmOptions o;
    o.optimizer = a.name;
    o.optimizer_params = a.params;
    o.population = s.population;
    o.evaluations = s.evaluations;
    o.base_seed = uav_base_seed(a.label, w.params.name, s.run_index);
    o.fail_out_of_bounds = s.fail_out_of_bounds;
    o.cost = w.params.cost;  // the study's constants (run_uav_study applies them to the world's params)
    o.cost.profile = s.profile;
    return o;
}

}  // namespace

std::vector<ScriptedAgent> interference_agents(const World& w) {
    std::vector<ScriptedAgent> v;
    for (const auto& u : w.interference) v.push_back(interference_agent(u, w.params.time_limit));
    return v;
}

PursuitSetup pursuit_setup(const World& w) {
    PursuitSetup p;
    const Vec3 c{256.5, 256.5, 100};
    p.evader = circle_evader(0, c, 120, 5.0 / 120.0, w.params.radius, w.params.time_limit + 1);
    for (int i = 1; i <= 5; ++i) {
        const double beta = (90.0 + 72.0 * (i - 1)) * kPi / 180.0;
        PlannedAgent a;
        a.id = i;
        a.label = fmt::format("P.{}", i);
        a.group = "swarm";
        a.sees = {"swarm"};
        a.radius = w.params.radius;
        a.start = {c.x + 230 * std::cos(beta), c.y + 230 * std::sin(beta), c.z};
        a.target_agent = 0;
        a.target_radius = w.params.target_radius;
        a.target_inclusive = true;
        a.time_limit = w.params.time_limit;
        p.pursuers.push_back(a);
    }
    return p;
}

FlightResult run_test_uav(const World& w, const std::vector<ScriptedAgent>& interference, const PscmOptions& o, int id,
                          std::shared_ptr<const Route> route) {
    const Pscm pscm(w, o);
    PlannedAgent a = test_agent(w, id);
    a.route = std::move(route);
    SimulationResult r = pscm.run(interference, {a});
    return std::move(r.planned[0]);
}

StudyRoutes study_routes(const UavStudy& s, const World& w) {
    StudyRoutes out;
    if (s.guidance == "none" || s.kind != "uav-scenario") return out;
    const auto map = route_map(w, route_params(w, w.params.cost, s.guidance_params));
    const auto ms = missions(w.params.id);
    for (int m : s.missions) {
        const Mission& mi = ms.at(static_cast<std::size_t>(m - 1));
        const auto t0 = std::chrono::steady_clock::now();
        try {
            out.by_mission[m] = std::make_shared<const Route>(map, mi.start, mi.end);
        } catch (const RouteError& e) {
            throw RouteError(fmt::format("{}: mission {}: {}", s.source.empty() ? s.name : s.source, m, e.what()));
        }
        out.seconds[m] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return out;
}

namespace {

// The flights of a study in canonical order (algorithm in study order, then
// test UAV id), each with its run-log key: "LABEL/ID", or "LABEL" for the one
// pursuit simulation of an algorithm.
struct FlightTask {
    std::size_t alg;
    int uav;  // 0: the pursuit simulation
    std::string key;
};
std::vector<FlightTask> flight_tasks(const UavStudy& study) {
    std::vector<FlightTask> tasks;
    for (std::size_t a = 0; a < study.algorithms.size(); ++a) {
        if (study.kind == "uav-pursuit") tasks.push_back({a, 0, study.algorithms[a].label});
        else
            for (int id : test_uav_ids(study)) tasks.push_back({a, id, fmt::format("{}/{}", study.algorithms[a].label, id)});
    }
    return tasks;
}

// The figures of a finished study into out/figures, drawn from every
// algorithm's flights whatever the study writes to trajectories.csv (the file
// would be large): when it keeps only some, the figures get the text of one
// with every flight.
void draw_figures(const UavStudy& study, const World& w, const std::vector<json>& records, const std::filesystem::path& out) {
    UavFigureOptions o;
    if (study.kind == "uav-scenario" &&
        std::find(study.trajectories.begin(), study.trajectories.end(), "*") == study.trajectories.end()) {
        UavStudy every = study;
        every.trajectories = {"*"};
        o.trajectories = scenario_trajectories_csv(every, w, records);
    }
    const auto f = write_uav_figures(out, out / "figures", o);
    if (!f.message.empty()) std::fprintf(stderr, "mhbench: figures: %s\n", f.message.c_str());
    std::fprintf(stderr, "mhbench: %zu figures in %s\n", f.images.size(), (out / "figures").string().c_str());
}

// The study with the run's output options applied (--paper-tables,
// --trajectories), every option checked: called before anything is written
// or flown. Throws std::invalid_argument.
UavStudy with_options(const UavStudy& study, const UavRunOptions& options) {
    if (options.out.empty()) throw std::invalid_argument("a UAV study needs --out DIR");
    if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
        throw std::invalid_argument(fmt::format("shard {}/{}: need 0 <= K < N", options.shard, options.shards));
    if (options.shards > 1 && study.kind == "uav-pursuit")
        throw std::invalid_argument("--shard: a pursuit study is one simulation per algorithm: it has no shards");
    UavStudy s = study;
    if (!options.paper_tables.empty()) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(options.paper_tables, ec))
            throw std::invalid_argument(fmt::format("--paper-tables {}: no such file", printable(options.paper_tables)));
        (void)analysis::load_json_file(options.paper_tables, analysis::kInputFileLimits);
        s.paper_tables = options.paper_tables;
    }
    if (!options.trajectories.empty()) {
        s.trajectories.clear();
        if (options.trajectories == "all") {
            s.trajectories = {"*"};
        } else if (options.trajectories != "none") {
            std::stringstream ss(options.trajectories);
            std::string label;
            while (std::getline(ss, label, ',')) {
                const bool known = std::any_of(s.algorithms.begin(), s.algorithms.end(),
                                               [&](const UavAlgorithm& a) { return a.label == label; });
                if (!known)
                    throw std::invalid_argument(fmt::format("--trajectories: '{}' is not an algorithm of the study "
                                                            "(give all, none or labels of its algorithms)",
                                                            printable(label)));
                if (std::find(s.trajectories.begin(), s.trajectories.end(), label) != s.trajectories.end())
                    throw std::invalid_argument(fmt::format("--trajectories: '{}' is given twice", printable(label)));
                s.trajectories.push_back(label);
            }
        }
    }
    return s;
}

// The world's fingerprint (the FNV-1a 64 of its physical and planning DGMs,
// as the manifest gives them): DIR/world.json. Worlds are generated, not read
// from files, so this changes only with the generator; a resume or merge
// across such a change would mix flights over two worlds and is refused.
json world_fingerprint(const World& w) {
    return {{"physical", fmt::format("{:016x}", dgm_checksum(*w.physical))},
            {"planning", fmt::format("{:016x}", dgm_checksum(*w.planning))}};
}

void check_world(const std::filesystem::path& dir, const json& now, const std::string& what) {
    const auto file = dir / "world.json";
    if (!std::filesystem::exists(file)) return;
    const json then = analysis::load_json_file(file);
    if (then != now)
        throw std::invalid_argument(fmt::format("{}: the flights in {} were flown over another world ({} records "
                                                "DGM checksums {}, this build generates {})",
                                                what, dir.string(), file.string(), then.dump(), now.dump()));
}

}  // namespace

UavRunSummary run_uav_study(const UavStudy& study, const UavRunOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    namespace fs = std::filesystem;
    const UavStudy s = with_options(study, options);
    fs::create_directories(options.out);
    const analysis::DirectoryLock lock(options.out);
    analysis::remove_stale_temporaries(options.out);
    const fs::path study_file = options.out / "uav_study.json";
    const fs::path log_file = options.out / "flights.jsonl";
    if (fs::exists(study_file)) {
        json old;
        try {
            old = analysis::load_json_file(study_file);
        } catch (const std::runtime_error&) {
            old = nullptr;
        }
        if (old != study.document) {
            if (!options.force)
                throw std::invalid_argument(fmt::format(
                    "{} holds another study ({}); use a new --out or --force (sets its run log aside)",
                    options.out.string(), study_file.string()));
            if (fs::exists(log_file)) fs::rename(log_file, options.out / "flights.jsonl.old");
        }
    }
    write_file_atomic(study_file, study.document.dump(2) + "\n");

    World w = build_world(study.scenario, study.dilation_window);
    w.params.cost = study_cost(study, w.params.cost);  // what the planner and the manifest use
    const json world = world_fingerprint(w);
    check_world(options.out, world, "refusing to resume");
    write_file_atomic(options.out / "world.json", world.dump(2) + "\n");
    std::vector<json> records = read_log(log_file);
    std::set<std::string> done;
    for (const auto& r : records)
        if (r.contains("key")) done.insert(r["key"].get<std::string>());

    const std::vector<FlightTask> tasks = flight_tasks(study);
    const bool pursuit = study.kind == "uav-pursuit";
    std::vector<FlightTask> pending;
    for (std::size_t k = 0; k < tasks.size(); ++k)
        if (static_cast<int>(k % static_cast<std::size_t>(options.shards)) == options.shard && !done.count(tasks[k].key))
            pending.push_back(tasks[k]);

    UavRunSummary sum;
    sum.flights_total = static_cast<int>(tasks.size());
    sum.flights_skipped = static_cast<int>(
        std::count_if(tasks.begin(), tasks.end(), [&](const FlightTask& t) { return done.count(t.key) > 0; }));
    const std::vector<ScriptedAgent> interference = interference_agents(w);
    // Guidance: one route per mission, searched once and shared read-only by its test UAVs.
    const StudyRoutes routes = pending.empty() ? StudyRoutes{} : study_routes(study, w);
    {
        LogWriter log(log_file);
        std::mutex err_mutex;
        std::string error;
        int finished = 0;
        // No more threads than flights to fly.
        const int threads = static_cast<int>(std::clamp<std::size_t>(
            static_cast<std::size_t>(options.threads > 0 ? options.threads : omp_get_max_threads()), 1,
            std::max<std::size_t>(pending.size(), 1)));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
        for (std::size_t k = 0; k < pending.size(); ++k) {
            {
                std::lock_guard<std::mutex> lock(err_mutex);
                if (!error.empty()) continue;
            }
            try {
                const FlightTask& t = pending[k];
                const UavAlgorithm& alg = study.algorithms[t.alg];
                const PscmOptions o = pscm_options(study, w, alg);
                const auto f0 = std::chrono::steady_clock::now();
                json line;
                std::string what;
                if (pursuit) {
                    const PursuitSetup ps = pursuit_setup(w);
                    const Pscm pscm(w, o);
                    const SimulationResult r = pscm.run({ps.evader}, ps.pursuers);
                    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - f0).count();
                    line = pursuit_to_json(alg.label, o.base_seed, secs, r);
                    int caught = 0;
                    for (const auto& f : r.planned) caught += f.status == Status::Reached;
                    what = fmt::format("{}: {}/5 captured in {} steps", alg.label, caught, r.steps);
                } else {
                    FlightRecord rec;
                    rec.algorithm = alg.label;
                    rec.seed = o.base_seed;
                    const auto route = routes.by_mission.find((t.uav - 1) % 4 + 1);
                    rec.flight = run_test_uav(w, interference, o, t.uav,
                                              route == routes.by_mission.end() ? nullptr : route->second);
                    rec.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - f0).count();
                    line = flight_to_json(rec);
                    what = fmt::format("{} T.{}: {} after {} steps", alg.label, t.uav, to_string(rec.flight.status),
                                       rec.flight.steps);
                }
                log.append(line);
                std::lock_guard<std::mutex> lock(err_mutex);
                ++finished;
                if (options.progress)
                    std::fprintf(stderr, "[%d/%zu] %s\n", finished + sum.flights_skipped, tasks.size(), what.c_str());
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(err_mutex);
                if (error.empty()) error = e.what();
            }
        }
        if (!error.empty()) throw std::runtime_error(error);
        sum.flights_run = finished;
    }
    records = read_log(log_file);
    std::vector<json> keep;
    std::set<std::string> wanted;
    for (const auto& t : tasks) wanted.insert(t.key);
    std::set<std::string> seen;
    for (auto& r : records) {
        const std::string key = r.value("key", "");
        if (wanted.count(key) && seen.insert(key).second) keep.push_back(std::move(r));
    }
    sum.flights_missing = static_cast<int>(tasks.size() - keep.size());
    sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sum.flights_missing > 0) {
        std::fprintf(stderr,
                     "mhbench: %d of %zu flights of the study are not in %s yet: no outputs written (fly the other "
                     "shards, then `mhbench merge` their directories)\n",
                     sum.flights_missing, tasks.size(), log_file.string().c_str());
        return sum;
    }
    write_uav_outputs(s, w, keep, options.out);
    if (options.figures) {
        draw_figures(s, w, keep, options.out);
        write_uav_html_report(options.out);  // the tables and the maps, in one page
    }
    json timing = {{"flights_total", sum.flights_total},
                   {"flights_run", sum.flights_run},
                   {"flights_skipped", sum.flights_skipped},
                   {"threads", options.threads > 0 ? options.threads : omp_get_max_threads()},
                   {"wall_seconds", sum.wall_seconds}};
    if (!routes.seconds.empty()) {
        json rs = json::object();
        for (const auto& [m, secs] : routes.seconds) rs[std::to_string(m)] = secs;
        timing["route_search_seconds"] = rs;
    }
    // A rerun that flew nothing (outputs rebuilt from the log) keeps the timing of the run that flew.
    if (sum.flights_run > 0 || !fs::exists(options.out / "timing.json"))
        write_file_atomic(options.out / "timing.json", timing.dump(2) + "\n");
    return sum;
}

UavRunSummary merge_uav_studies(const std::vector<std::filesystem::path>& inputs, const UavRunOptions& options) {
    namespace fs = std::filesystem;
    if (inputs.empty()) throw std::invalid_argument("merge: no input directories");
    const UavStudy study = read_uav_study_dir(inputs.front());
    std::map<std::string, json> flights;  // key -> record
    for (const auto& dir : inputs) {
        if (fs::exists(options.out) && fs::exists(dir) && fs::equivalent(dir, options.out))
            throw std::invalid_argument(fmt::format("merge: the output {} is one of the inputs", options.out.string()));
        if (read_uav_study_dir(dir).document != study.document)
            throw std::invalid_argument(fmt::format("merge: {} holds a different study than {} (uav_study.json differs)",
                                                    dir.string(), inputs.front().string()));
        if (fs::exists(dir / "world.json") && fs::exists(inputs.front() / "world.json"))
            check_world(dir, analysis::load_json_file(inputs.front() / "world.json"),
                        fmt::format("merge: {} and {} differ", inputs.front().string(), dir.string()));
        for (auto& r : read_log(dir / "flights.jsonl")) {
            const std::string key = r.value("key", "");
            json result = r;
            result.erase("wall_seconds");
            auto [it, fresh] = flights.emplace(key, r);
            if (!fresh) {
                json known = it->second;
                known.erase("wall_seconds");
                if (known != result)
                    throw std::invalid_argument(fmt::format("merge: flight {} is recorded twice with different results", key));
            }
        }
    }
    std::vector<std::string> missing;
    const std::vector<FlightTask> tasks = flight_tasks(study);
    const std::size_t total = tasks.size();
    for (const auto& t : tasks)
        if (!flights.count(t.key)) missing.push_back(t.key);
    if (!missing.empty()) {
        std::string list;
        for (std::size_t k = 0; k < missing.size() && k < 10; ++k) list += (k ? ", " : "") + missing[k];
        throw std::invalid_argument(fmt::format("merge: {} of {} flights are missing: {}{}", missing.size(), total, list,
                                                missing.size() > 10 ? ", ..." : ""));
    }
    if (flights.size() != total)
        throw std::invalid_argument(fmt::format("merge: the logs hold {} flights that are no task of study {}",
                                                flights.size() - total, study.name));
    (void)with_options(study, options);  // the options are checked before anything is written
    fs::create_directories(options.out);
    {
        const analysis::DirectoryLock lock(options.out);
        if (fs::exists(options.out / "uav_study.json") && read_uav_study_dir(options.out).document != study.document)
            throw std::invalid_argument(fmt::format("merge: {} holds another study", options.out.string()));
        std::string log;
        for (const auto& [key, r] : flights) log += r.dump() + "\n";
        write_file_atomic(options.out / "uav_study.json", study.document.dump(2) + "\n");
        write_file_atomic(options.out / "flights.jsonl", log);
    }  // run_uav_study takes the lock again
    UavRunOptions o = options;
    o.shard = 0;
    o.shards = 1;
    return run_uav_study(study, o);  // every flight is in the log: outputs only
}

}  // namespace mh::uav
