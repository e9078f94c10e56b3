// UAV study files: parsing and validation (every field, with the line of the
// field in messages), the normalised document (the resume identity), the
// evaluator overrides, base seeds and test UAV ids, and reading a study back
// from its output directory.
#include "experiments/uav/uav_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/io/json_input.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/rng.hpp"

namespace mh::uav {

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

double get_number(const json& j, const Source& source, const std::string& field, const char* key, double def) {
    if (!j.contains(key)) return def;
    if (!j[key].is_number()) bad(source, field, "must be a number");
    return j[key].get<double>();
}

// "guidance": "none" | "grid" | {"method": "grid", "look_ahead": .., "climb": .., ...}.
void parse_guidance(const json& g, const Source& source, UavStudy& s) {
    static const std::set<std::string> keys = {"method", "look_ahead", "climb", "climb_cost", "climb_slope", "z_margin",
                                               "clearance"};
    RouteParams& p = s.guidance_params;
    if (g.is_string()) {
        s.guidance = g.get<std::string>();
    } else if (g.is_object()) {
        for (const auto& [k, v] : g.items())
            if (!keys.count(k)) bad(source, "guidance." + k, "unknown field (method, look_ahead, climb, climb_cost, climb_slope, z_margin, clearance)");
        s.guidance = "grid";
        if (g.contains("method")) {
            if (!g["method"].is_string()) bad(source, "guidance.method", "must be a string");
            s.guidance = g["method"].get<std::string>();
        }
        p.look_ahead = get_number(g, source, "guidance.look_ahead", "look_ahead", p.look_ahead);
        p.climb_cost = get_number(g, source, "guidance.climb_cost", "climb_cost", p.climb_cost);
        p.climb_slope = get_number(g, source, "guidance.climb_slope", "climb_slope", p.climb_slope);
        p.z_margin = get_number(g, source, "guidance.z_margin", "z_margin", p.z_margin);
        if (g.contains("climb")) {
            if (!g["climb"].is_boolean()) bad(source, "guidance.climb", "must be true or false");
            p.climb = g["climb"].get<bool>();
        }
        if (g.contains("clearance")) {
            if (!g["clearance"].is_number_integer() || g["clearance"].get<long long>() < 0 || g["clearance"].get<long long>() > 100)
                bad(source, "guidance.clearance", "must be a whole number of cells in [0, 100]");
            p.clearance = g["clearance"].get<int>();
        }
    } else {
        bad(source, "guidance", "must be \"none\", \"grid\" or an object {\"method\": \"grid\", ...}");
    }
    if (s.guidance != "none" && s.guidance != "grid")
        bad(source, "guidance", fmt::format("'{}' is not one of none, grid", s.guidance));
    RouteParams check = p;
    if (check.clearance < 0) check.clearance = 0;
    try {
        check.validate();
    } catch (const std::invalid_argument& e) {
        bad(source, "guidance", e.what());
    }
}

}  // namespace

RouteParams default_guidance_params() {
    RouteParams p;
    p.clearance = -1;  // the world's: max(0, ceil(R) - w_d)
    return p;
}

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
    static const std::set<std::string> scenario_only = {"scenario", "uavs_per_mission", "missions", "dilation_window",
                                                        "guidance"};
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
        if (j.contains("guidance")) parse_guidance(j["guidance"], source, s);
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
    if (s.guidance != "none") {  // unguided studies keep the document (the resume identity) they always had
        const RouteParams& g = s.guidance_params;
        d["guidance"] = {{"method", s.guidance},         {"look_ahead", g.look_ahead}, {"climb", g.climb},
                         {"climb_cost", g.climb_cost},   {"climb_slope", g.climb_slope}, {"z_margin", g.z_margin}};
        if (g.clearance >= 0) d["guidance"]["clearance"] = g.clearance;
    }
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

}  // namespace mh::uav
