// UAV studies: parsing, the run log, the parallel execution with resume.
// The outputs are written by uav_report.cpp.
#include "experiments/uav/uav_experiment.hpp"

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
#include <unistd.h>

#include "experiments/io/json_input.hpp"
#include "experiments/io/json_numbers.hpp"
#include "experiments/io/output_files.hpp"
#include "experiments/uav/uav_figures.hpp"
#include "experiments/uav/uav_report.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/printable.hpp"
#include "optimizers/rng.hpp"

namespace mh::uav {

using analysis::write_file_atomic;

using nlohmann::json;

bool is_uav_study(const json& j) {
    return j.is_object() && j.contains("kind") && j["kind"].is_string() &&
           j["kind"].get<std::string>().rfind("uav-", 0) == 0;
}

namespace {

// Where a study comes from, for messages: its name and, when read from a
// file, the line of every field ("FILE:LINE: field 'F': ...").
struct Source {
    const std::string& name;
    const analysis::JsonLineMap* lines = nullptr;
};

[[noreturn]] void bad(const Source& source, const std::string& field, const std::string& what) {
    if (source.lines != nullptr)
        throw std::invalid_argument(fmt::format("{}:{}: field '{}': {}", source.name, source.lines->line(field), field, what));
    throw std::invalid_argument(fmt::format("{}: field '{}': {}", source.name, field, what));
}

int get_int(const json& j, const Source& source, const char* field, long long lo, long long hi, long long def) {
    if (!j.contains(field)) return static_cast<int>(def);
    const json& v = j[field];
    if (!v.is_number_integer()) bad(source, field, "must be an integer");
    const long long x = v.get<long long>();
    if (x < lo || x > hi) bad(source, field, fmt::format("{} is outside [{}, {}]", x, lo, hi));
    return static_cast<int>(x);
}

bool get_bool(const json& j, const Source& source, const char* field, bool def) {
    if (!j.contains(field)) return def;
    if (!j[field].is_boolean()) bad(source, field, "must be true or false");
    return j[field].get<bool>();
}

std::string get_string(const json& j, const Source& source, const char* field, const std::string& def) {
    if (!j.contains(field)) return def;
    if (!j[field].is_string()) bad(source, field, "must be a string");
    return j[field].get<std::string>();
}

}  // namespace

UavStudy uav_study_from_json(const json& j, const std::string& source_name, const analysis::JsonLineMap* lines) {
    if (!j.is_object()) throw std::invalid_argument(source_name + ": a UAV study must be a JSON object");
    const Source source{source_name, lines};
    UavStudy s;
    s.source = source_name;
    s.kind = get_string(j, source, "kind", "");
    if (s.kind != "uav-scenario" && s.kind != "uav-pursuit")
        bad(source, "kind", fmt::format("'{}' is not one of uav-scenario, uav-pursuit", s.kind));
    static const std::set<std::string> common = {"kind", "name", "algorithms", "profile", "population", "evaluations",
                                                 "run_index", "trajectories", "dump_terrain", "fail_out_of_bounds",
                                                 "paper_tables", "description", "cost"};
    static const std::set<std::string> scenario_only = {"scenario", "uavs_per_mission", "missions", "dilation_window"};
    for (const auto& [k, v] : j.items()) {
        if (common.count(k)) continue;
        if (s.kind == "uav-scenario" && scenario_only.count(k)) continue;
        std::vector<std::string> allowed(common.begin(), common.end());
        if (s.kind == "uav-scenario") allowed.insert(allowed.end(), scenario_only.begin(), scenario_only.end());
        bad(source, k, fmt::format("{} of a {} study", analysis::unknown_field_message(k, allowed), s.kind));
    }
    s.name = get_string(j, source, "name", s.kind);
    if (s.kind == "uav-scenario") {
        const std::string sc = get_string(j, source, "scenario", "");
        if (sc == "scenario1") s.scenario = ScenarioId::Field;
        else if (sc == "scenario2") s.scenario = ScenarioId::Urban;
        else bad(source, "scenario", fmt::format("'{}' is not one of scenario1, scenario2", sc));
        s.uavs_per_mission = get_int(j, source, "uavs_per_mission", 1, 30, 30);
        if (j.contains("missions")) {
            if (!j["missions"].is_array() || j["missions"].empty()) bad(source, "missions", "must be a non-empty array of 1..4");
            s.missions.clear();
            for (const auto& m : j["missions"]) {
                if (!m.is_number_integer() || m.get<int>() < 1 || m.get<int>() > 4)
                    bad(source, "missions", "entries must be integers 1..4");
                if (std::find(s.missions.begin(), s.missions.end(), m.get<int>()) != s.missions.end())
                    bad(source, "missions", fmt::format("mission {} is given twice", m.get<int>()));
                s.missions.push_back(m.get<int>());
            }
            std::sort(s.missions.begin(), s.missions.end());
        }
        try {
            s.dilation_window = parse_dilation_window(get_string(j, source, "dilation_window", "square"));
        } catch (const std::exception& e) {
            bad(source, "dilation_window", e.what());
        }
    } else {
        s.scenario = ScenarioId::Pursuit;
        s.uavs_per_mission = 0;
        s.missions.clear();
    }
    if (!j.contains("algorithms") || !j["algorithms"].is_array() || j["algorithms"].empty())
        bad(source, "algorithms", "must be a non-empty array of names or {name, label, params}");
    std::set<std::string> labels;
    for (std::size_t i = 0; i < j["algorithms"].size(); ++i) {
        const json& a = j["algorithms"][i];
        const std::string at = fmt::format("algorithms[{}]", i);
        UavAlgorithm alg;
        if (a.is_string()) {
            alg.name = alg.label = a.get<std::string>();
        } else if (a.is_object()) {
            for (const auto& [k, v] : a.items())
                if (k != "name" && k != "label" && k != "params") bad(source, at + "." + k, "unknown field");
            alg.name = get_string(a, source, "name", "");
            alg.label = get_string(a, source, "label", alg.name);
            if (a.contains("params")) {
                if (!a["params"].is_object()) bad(source, at + ".params", "must be an object");
                for (const auto& [k, v] : a["params"].items())
                    alg.params[k] = v.is_string() ? v.get<std::string>() : v.dump();
            }
        } else {
            bad(source, at, "entries must be names or objects");
        }
        const AlgorithmInfo* info = Registry::instance().find(alg.name);
        if (!info) {
            std::string names;
            for (const auto& n : Registry::instance().names()) names += (names.empty() ? "" : ", ") + n;
            bad(source, at, fmt::format("'{}' is not a registered optimizer (registered: {})", alg.name, names));
        }
        try {
            Params p(alg.name, info->params, alg.params);
        } catch (const std::exception& e) {
            bad(source, at + ".params", e.what());
        }
        if (!labels.insert(alg.label).second) bad(source, at, fmt::format("label '{}' twice", alg.label));
        s.algorithms.push_back(alg);
    }
    try {
        s.profile = parse_profile(get_string(j, source, "profile", "paper"));
    } catch (const std::exception& e) {
        bad(source, "profile", e.what());
    }
    if (j.contains("cost")) {
        if (!j["cost"].is_object() || j["cost"].empty()) bad(source, "cost", "must be an object of evaluator constants");
        for (const auto& [k, v] : j["cost"].items()) {
            if (!v.is_number()) bad(source, "cost." + k, "must be a number");
            s.cost[k] = v.get<double>();
        }
        try {
            (void)study_cost(s, CostParams{});
        } catch (const std::invalid_argument& e) {
            bad(source, "cost", e.what());
        }
    }
    s.population = get_int(j, source, "population", 1, 100000, 30);
    s.evaluations = get_int(j, source, "evaluations", 1, 100000000, 900);
    s.run_index = get_int(j, source, "run_index", 0, 1000000, 0);
    if (j.contains("trajectories")) {
        const json& t = j["trajectories"];
        s.trajectories.clear();
        if (t.is_string()) {
            const auto v = t.get<std::string>();
            if (v == "all") s.trajectories = {"*"};
            else if (v != "none") bad(source, "trajectories", "must be \"all\", \"none\" or an array of algorithm labels");
        } else if (t.is_array()) {
            for (const auto& e : t) {
                if (!e.is_string() || !labels.count(e.get<std::string>()))
                    bad(source, "trajectories", "entries must be labels of the study's algorithms");
                s.trajectories.push_back(e.get<std::string>());
            }
        } else {
            bad(source, "trajectories", "must be \"all\", \"none\" or an array of algorithm labels");
        }
    }
    s.dump_terrain = get_bool(j, source, "dump_terrain", false);
    s.fail_out_of_bounds = get_bool(j, source, "fail_out_of_bounds", false);
    s.paper_tables = get_string(j, source, "paper_tables", "");

    // The normalised document: what the run depends on (resume identity).
    json d;
    d["kind"] = s.kind;
    d["name"] = s.name;
    d["scenario"] = scenario_params(s.scenario).name;
    d["algorithms"] = json::array();
    for (const auto& a : s.algorithms) d["algorithms"].push_back({{"label", a.label}, {"name", a.name}, {"params", a.params}});
    d["uavs_per_mission"] = s.uavs_per_mission;
    d["missions"] = s.missions;
    if (s.kind == "uav-scenario") d["dilation_window"] = std::string(to_string(s.dilation_window));
    d["profile"] = std::string(to_string(s.profile));
    if (!s.cost.empty()) d["cost"] = s.cost;
    d["population"] = s.population;
    d["evaluations"] = s.evaluations;
    d["run_index"] = s.run_index;
    d["fail_out_of_bounds"] = s.fail_out_of_bounds;
    s.document = d;
    return s;
}

UavStudy load_uav_study(const std::filesystem::path& file) {
    analysis::JsonLineMap lines;
    json j;
    try {
        j = analysis::load_json_file(file, analysis::kInputFileLimits, &lines);
    } catch (const std::runtime_error& e) {
        throw std::invalid_argument(e.what());
    }
    return uav_study_from_json(j, file.string(), &lines);
}

bool is_uav_study_file(const std::filesystem::path& file) {
    try {
        return is_uav_study(analysis::load_json_file(file, analysis::kInputFileLimits));
    } catch (const std::exception&) {
        return false;
    }
}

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

CostParams study_cost(const UavStudy& s, CostParams c) {
    c.profile = s.profile;
    for (const auto& [name, v] : s.cost) {
        const auto count = [&](const char* what) {
            if (!(v >= 1 && v <= 1e6 && v == std::floor(v)))
                throw std::invalid_argument(fmt::format("{} = {} must be a whole number", what, v));
            return static_cast<int>(v);
        };
        if (name == "punish") c.punish = v;
        else if (name == "h_safe") c.h_safe = v;
        else if (name == "ground_factor") c.ground_factor = v;
        else if (name == "alpha") c.alpha = v;
        else if (name == "r_safe") c.r_safe = v;
        else if (name == "l_safe") c.l_safe = v;
        else if (name == "balls") c.balls = count("balls");
        else if (name == "probes") c.probes = v == 0 ? 0 : count("probes");
        else if (name == "pal") c.pal = v;
        else if (name == "inside_guard") c.inside_guard = v;
        else if (name == "dref_min") c.dref_min = v;
        else if (name == "rc_gain") c.rc_gain = v;
        else
            throw std::invalid_argument(fmt::format(
                "'{}' is not an evaluator constant (punish, h_safe, ground_factor, alpha, r_safe, l_safe, balls, probes, "
                "pal, inside_guard, dref_min, rc_gain)",
                name));
    }
    c.validate();
    return c;
}

std::uint64_t uav_base_seed(const std::string& algorithm, const std::string& scenario, int run_index) {
    return fnv1a64(fmt::format("{}/{}/{}", algorithm, scenario, run_index));
}

std::vector<int> test_uav_ids(const UavStudy& s) {
    std::vector<int> ids;
    for (int m : s.missions)
        for (int j = 0; j < s.uavs_per_mission; ++j) ids.push_back(m + 4 * j);
    std::sort(ids.begin(), ids.end());
    return ids;
}

PathMetrics path_metrics(const std::vector<std::vector<Vec3>>& paths) {
    PathMetrics m;
    if (paths.empty()) return m;
    std::size_t kmax = 0;
    for (const auto& p : paths) {
        if (p.empty()) throw std::invalid_argument("path_metrics: a path without its start point");
        kmax = std::max(kmax, p.size() - 1);
        m.pn += static_cast<long long>(p.size() - 1);
        for (std::size_t k = 1; k < p.size(); ++k) m.length += norm(p[k] - p[k - 1]);
    }
    const double n = static_cast<double>(paths.size());
    for (std::size_t k = 0; k <= kmax; ++k) {
        Vec3 s{};
        for (const auto& p : paths) s = s + p[std::min(k, p.size() - 1)];
        m.mean_path.push_back((1.0 / n) * s);
    }
    for (const auto& p : paths)
        for (std::size_t k = 1; k < p.size(); ++k) m.deviation += norm(p[k] - m.mean_path[k]);
    return m;
}

LowerBound straight_line_bound(Vec3 start, Vec3 end, double target_radius, double l_max) {
    const double d = norm(end - start);
    LowerBound b;
    b.n_min = static_cast<long long>(std::floor((d - target_radius) / l_max)) + 1;
    b.l_min = d - target_radius;
    b.n_r0 = static_cast<long long>(std::ceil(d / l_max));
    b.l_r0 = d;
    return b;
}

// --- run log ---

namespace {

double num_of(const json& v) { return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>(); }

}  // namespace

json flight_to_json(const FlightRecord& r) {
    const FlightResult& f = r.flight;
    json j;
    j["key"] = fmt::format("{}/{}", r.algorithm, f.id);
    j["algorithm"] = r.algorithm;
    j["uav"] = f.id;
    j["label"] = f.label;
    j["mission"] = f.mission;
    j["seed"] = r.seed;
    j["status"] = std::string(to_string(f.status));
    j["steps"] = f.steps;
    j["offender"] = f.offender;
    j["length"] = f.length;
    j["final_distance"] = f.final_distance;
    j["min_terrain_clearance"] = finite_or_null(f.min_terrain_clearance);
    j["min_obstacle_clearance"] = finite_or_null(f.min_obstacle_clearance);
    j["min_uav_clearance"] = finite_or_null(f.min_uav_clearance);
    j["out_of_bounds_steps"] = f.out_of_bounds_steps;
    j["penalised_steps"] = f.penalised_steps;
    j["wall_seconds"] = r.wall_seconds;
    json w = json::array();
    for (const auto& p : f.waypoints) w.push_back({p.x, p.y, p.z});
    j["waypoints"] = std::move(w);
    json l = json::array();
    for (const auto& s : f.log)
        l.push_back({s.decision.l, s.decision.theta, s.decision.phi, s.terms.c1, s.terms.c2, s.terms.c3, s.terms.c4,
                     s.terms.c5, s.terms.c6, s.terms.total, s.fes, s.visible_obstacles});
    j["plans"] = std::move(l);
    return j;
}

FlightRecord flight_from_json(const json& j) {
    try {
        FlightRecord r;
        r.algorithm = j.at("algorithm").get<std::string>();
        r.seed = j.at("seed").get<std::uint64_t>();
        r.wall_seconds = j.at("wall_seconds").get<double>();
        FlightResult& f = r.flight;
        f.id = j.at("uav").get<int>();
        f.label = j.at("label").get<std::string>();
        f.mission = j.at("mission").get<int>();
        f.status = parse_status(j.at("status").get<std::string>());
        f.steps = j.at("steps").get<int>();
        f.offender = j.at("offender").get<std::string>();
        f.length = j.at("length").get<double>();
        f.final_distance = j.at("final_distance").get<double>();
        f.min_terrain_clearance = num_of(j.at("min_terrain_clearance"));
        f.min_obstacle_clearance = num_of(j.at("min_obstacle_clearance"));
        f.min_uav_clearance = num_of(j.at("min_uav_clearance"));
        f.out_of_bounds_steps = j.at("out_of_bounds_steps").get<int>();
        f.penalised_steps = j.at("penalised_steps").get<std::array<int, 5>>();
        for (const auto& p : j.at("waypoints")) f.waypoints.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
        for (const auto& p : j.at("plans")) {
            StepLog s;
            s.decision = {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
            s.terms = {p.at(3).get<double>(), p.at(4).get<double>(), p.at(5).get<double>(), p.at(6).get<double>(),
                       p.at(7).get<double>(), p.at(8).get<double>(), p.at(9).get<double>()};
            s.fes = p.at(10).get<long long>();
            s.visible_obstacles = p.at(11).get<int>();
            f.log.push_back(s);
        }
        if (f.waypoints.size() != static_cast<std::size_t>(f.steps) + 1 || f.log.size() != static_cast<std::size_t>(f.steps))
            throw std::invalid_argument("waypoint or plan count does not match steps");
        return r;
    } catch (const json::exception& e) {
        throw std::invalid_argument(std::string("bad flight record: ") + e.what());
    }
}

namespace {

// Reads DIR/flights.jsonl: complete lines only; a torn last line is cut off.
std::vector<json> read_log(const std::filesystem::path& file) {
    std::vector<json> out;
    std::ifstream in(file, std::ios::binary);
    if (!in) return out;
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string all = ss.str();
    std::size_t pos = 0, valid = 0;
    int line = 0;
    while (pos < all.size()) {
        const std::size_t nl = all.find('\n', pos);
        ++line;
        if (nl == std::string::npos) break;  // torn tail
        const std::string text = all.substr(pos, nl - pos);
        try {
            out.push_back(json::parse(text));
        } catch (const json::parse_error&) {
            if (nl + 1 >= all.size()) break;  // an unparsable last line: torn
            throw std::runtime_error(fmt::format("{}: line {}: not a JSON record", file.string(), line));
        }
        pos = nl + 1;
        valid = pos;
    }
    if (valid < all.size()) std::filesystem::resize_file(file, valid);
    return out;
}

class LogWriter {
public:
    explicit LogWriter(const std::filesystem::path& file) : file_(file) {
        f_ = std::fopen(file.string().c_str(), "ab");
        if (!f_) throw std::runtime_error(fmt::format("{}: cannot open the run log", file.string()));
    }
    ~LogWriter() {
        if (f_) std::fclose(f_);
    }
    LogWriter(const LogWriter&) = delete;
    LogWriter& operator=(const LogWriter&) = delete;
    void append(const json& j) {
        const std::string line = j.dump() + "\n";
        std::lock_guard<std::mutex> lock(mutex_);
        if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0)
            throw std::runtime_error(fmt::format("{}: write failed", file_.string()));
        ::fsync(fileno(f_));
    }

private:
    std::filesystem::path file_;
    std::FILE* f_ = nullptr;
    std::mutex mutex_;
};

// The planned agent of test UAV `id` (experiment mode).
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

FlightResult run_test_uav(const World& w, const std::vector<ScriptedAgent>& interference, const PscmOptions& o, int id) {
    const Pscm pscm(w, o);
    SimulationResult r = pscm.run(interference, {test_agent(w, id)});
    return std::move(r.planned[0]);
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

}  // namespace

namespace {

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
                    rec.flight = run_test_uav(w, interference, o, t.uav);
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
    if (options.figures) draw_figures(s, w, keep, options.out);
    json timing = {{"flights_total", sum.flights_total},
                   {"flights_run", sum.flights_run},
                   {"flights_skipped", sum.flights_skipped},
                   {"threads", options.threads > 0 ? options.threads : omp_get_max_threads()},
                   {"wall_seconds", sum.wall_seconds}};
    // A rerun that flew nothing (outputs rebuilt from the log) keeps the timing of the run that flew.
    if (sum.flights_run > 0 || !fs::exists(options.out / "timing.json"))
        write_file_atomic(options.out / "timing.json", timing.dump(2) + "\n");
    return sum;
}

UavStudy read_uav_study_dir(const std::filesystem::path& dir) {
    const auto file = dir / "uav_study.json";
    if (!std::filesystem::exists(file))
        throw std::invalid_argument(fmt::format("{}: no such file (not the output directory of a UAV study)", file.string()));
    json doc;
    try {
        doc = analysis::load_json_file(file);
    } catch (const std::runtime_error& e) {
        throw std::invalid_argument(e.what());
    }
    // The normalised document spells out fields a pursuit study file may not have.
    json j = doc;
    if (j.value("kind", "") == "uav-pursuit") j.erase("scenario"), j.erase("uavs_per_mission"), j.erase("missions");
    UavStudy s = uav_study_from_json(j, file.string());
    if (s.document != doc)
        throw std::invalid_argument(fmt::format("{}: not a normalised study document (written by another version?)", file.string()));
    return s;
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
