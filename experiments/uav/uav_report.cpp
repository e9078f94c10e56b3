// The outputs of the UAV experiments: manifest, summaries, mission metrics,
// mean paths, trajectories, tables against the paper, pursuit results.
#include "experiments/uav/uav_report.hpp"

#include "experiments/io/json_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "experiments/io/build_info.hpp"
#include "experiments/io/output_files.hpp"
#include "optimizers/optimizer.hpp"
#include "planning/terrain_field.hpp"
#include "planning/terrain_io.hpp"
#include "planning/terrain_urban.hpp"


namespace mh::uav {

using analysis::write_file_atomic;

using nlohmann::json;

json pursuit_to_json(const std::string& algorithm, std::uint64_t seed, double wall_seconds, const SimulationResult& r) {
    json j;
    j["key"] = algorithm;
    j["algorithm"] = algorithm;
    j["seed"] = seed;
    j["wall_seconds"] = wall_seconds;
    j["steps"] = r.steps;
    j["flights"] = json::array();
    for (const auto& f : r.planned) {
        FlightRecord fr{algorithm, seed, 0.0, f};
        j["flights"].push_back(flight_to_json(fr));
    }
    json ev = json::array();
    for (const auto& p : r.scripted.at(0).path) ev.push_back({p.x, p.y, p.z});
    j["evader"] = std::move(ev);
    json md = json::array();
    for (double d : r.min_pair_distance) md.push_back(std::isfinite(d) ? json(d) : json(nullptr));
    j["min_pair_distance"] = std::move(md);
    return j;
}

namespace {

std::string fmt_clear(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : ""; }

const char* kStatusCols[] = {"REACHED", "COLLISION_TERRAIN", "COLLISION_OBSTACLE", "COLLISION_UAV", "TIMEOUT",
                             "OUT_OF_BOUNDS"};

std::string reason_text(const FlightResult& f) {
    switch (f.status) {
        case Status::Reached: return "target reached";
        case Status::CollisionTerrain: return "ball hit terrain " + f.offender;
        case Status::CollisionObstacle: return "ball hit " + f.offender;
        case Status::CollisionUav: return "closest approach below radii sum with " + f.offender;
        case Status::Timeout: return "T_lim steps without reaching the target";
        case Status::OutOfBounds: return "left the region";
        case Status::Active: return "active";
    }
    return "";
}

}  // namespace

std::string csv_field(std::string_view text) {
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
    std::string out = "\"";
    for (char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
    return out;
}

namespace {

void summary_header(std::string& s) {
    s += "scenario,algorithm,uav_id,mission,status,reason,steps,offender,N,L,final_distance,min_terrain_clearance,"
         "min_obstacle_clearance,min_uav_clearance,out_of_bounds_steps,steps_C2,steps_C3,steps_C4,steps_C5,steps_C6\n";
}

void summary_row(std::string& s, const std::string& scen, const FlightRecord& r) {
    const FlightResult& f = r.flight;
    s += fmt::format("{},{},{},{},{},{},{},{},{},{:.6f},{:.6f},{},{},{},{},{},{},{},{},{}\n", scen, r.algorithm,
                     f.id, f.mission, to_string(f.status), csv_field(reason_text(f)), f.steps, csv_field(f.offender), f.steps, f.length,
                     f.final_distance, fmt_clear(f.min_terrain_clearance), fmt_clear(f.min_obstacle_clearance),
                     fmt_clear(f.min_uav_clearance), f.out_of_bounds_steps, f.penalised_steps[0], f.penalised_steps[1],
                     f.penalised_steps[2], f.penalised_steps[3], f.penalised_steps[4]);
}

const std::string kTrajHeader =
    "scenario,algorithm,uav_id,kind,mission,t,x,y,z,l,theta,phi,C1,C2,C3,C4,C5,C6,cost,fes_used\n";

void trajectory_rows(std::string& s, const std::string& scen, const FlightRecord& r) {
    const FlightResult& f = r.flight;
    for (std::size_t k = 0; k < f.waypoints.size(); ++k) {
        const Vec3 p = f.waypoints[k];
        s += fmt::format("{},{},{},planned,{},{},{:.4f},{:.4f},{:.4f}", scen, r.algorithm, f.id, f.mission, k, p.x, p.y, p.z);
        if (k == 0) {
            s += ",,,,,,,,,,,\n";
        } else {
            const StepLog& l = f.log[k - 1];
            s += fmt::format(",{:.6f},{:.6f},{:.6f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", l.decision.l,
                             l.decision.theta, l.decision.phi, l.terms.c1, l.terms.c2, l.terms.c3, l.terms.c4, l.terms.c5,
                             l.terms.c6, l.terms.total, l.fes);
        }
    }
}

void scripted_rows(std::string& s, const std::string& scen, const ScriptedAgent& a, std::size_t points) {
    for (std::size_t k = 0; k < std::min(points, a.path.size()); ++k) {
        const Vec3 p = a.path[k];
        s += fmt::format("{},,{},scripted,0,{},{:.4f},{:.4f},{:.4f},,,,,,,,,,,\n", scen, a.label, k, p.x, p.y, p.z);
    }
}

bool wants_trajectories(const UavStudy& s, const std::string& alg) {
    return std::find(s.trajectories.begin(), s.trajectories.end(), "*") != s.trajectories.end() ||
           std::find(s.trajectories.begin(), s.trajectories.end(), alg) != s.trajectories.end();
}

json manifest(const UavStudy& study, const World& w) {
    const ScenarioParams& p = w.params;
    json m;
    m["study"] = study.document;
    m["software"] = {{"name", "mhbench"}, {"version", build_info().version}, {"git_commit", build_info().git_commit},
                     {"evaluator_kernel", std::string(LocalPathCost::kernel_isa())}};
    const CostParams& c = p.cost;
    m["table_p"] = {{"scenario", p.name},
                    {"grid", p.grid},
                    {"dilation", p.dilation},
                    {"dilation_window", std::string(to_string(p.dilation_window))},
                    {"region", {{"lo", {p.region.lo.x, p.region.lo.y, p.region.lo.z}},
                                {"hi", {p.region.hi.x, p.region.hi.y, p.region.hi.z}}}},
                    {"radius", p.radius},
                    {"target_radius", p.target_radius},
                    {"time_limit", p.time_limit},
                    {"altitude", p.altitude},
                    {"static_obstacles", w.cylinders.size()},
                    {"interference_uavs", w.interference.size()},
                    {"population", study.population},
                    {"evaluations", study.evaluations}};
    m["evaluator"] = {{"profile", std::string(to_string(study.profile))},
                      {"punish", c.punish},
                      {"h_safe", c.h_safe},
                      {"ground_factor", c.ground_factor},
                      {"alpha", c.alpha},
                      {"r_safe", c.r_safe < 0 ? p.radius : c.r_safe},
                      {"l_safe", c.l_safe},
                      {"balls", c.balls},
                      {"probes", c.probes},
                      {"pal", c.pal},
                      {"paw", std::vector<double>(c.paw.begin(), c.paw.begin() + c.probes)},
                      {"l_min", c.motion.l_min},
                      {"l_max", c.motion.l_max}};
    if (p.id == ScenarioId::Field) {
        const FieldParams f;
        m["terrain"] = {{"generator", "field (diamond-square, spec 1.5)"}, {"seed", f.seed}, {"levels", f.levels},
                        {"peak", f.peak}, {"plain", f.plain}, {"roughness", f.roughness}};
    } else if (p.id == ScenarioId::Urban) {
        const UrbanParams u;
        m["terrain"] = {{"generator", "urban (blocks and buildings, spec 1.6)"}, {"seed", u.seed}, {"n", u.n},
                        {"block", u.block}, {"margin", u.margin}, {"clear_radius", u.clear_radius}};
    } else {
        m["terrain"] = {{"generator", "flat 513 x 513 zeros (spec 7)"}};
    }
    m["dgm_checksums"] = {{"physical", fmt::format("{:016x}", dgm_checksum(*w.physical))},
                          {"planning", fmt::format("{:016x}", dgm_checksum(*w.planning))}};
    json algs = json::array();
    for (const auto& a : study.algorithms) {
        const AlgorithmInfo& info = Registry::instance().get(a.name);
        const Params prm(a.name, info.params, a.params);
        json pj = json::object();
        for (const auto& [k, v] : prm.as_text()) pj[k] = v;
        algs.push_back({{"label", a.label},
                        {"optimizer", a.name},
                        {"params", pj},
                        {"base_seed", uav_base_seed(a.label, p.name, study.run_index)},
                        {"base_seed_string", fmt::format("{}/{}/{}", a.label, p.name, study.run_index)}});
    }
    m["algorithms"] = algs;
    m["seeds"] = {{"plan_seed", "mix64(base ^ mix64(0x9E3779B97F4A7C15 (u+1)) ^ mix64(0xD1B54A32D192ED03 (t+1)))"},
                  {"run_index", study.run_index}};
    return m;
}

struct MissionRow {
    int uavs = 0;
    PathMetrics pm;
    std::map<std::string, int> counts;
    LowerBound bound;
};

// The paper's numbers for this scenario, if the file is there.
std::optional<json> paper_tables(const UavStudy& s, ScenarioId id) {
    if (s.paper_tables.empty()) return std::nullopt;
    std::vector<std::filesystem::path> tries = {s.paper_tables};
    if (!s.source.empty()) tries.push_back(std::filesystem::path(s.source).parent_path() / s.paper_tables);
    // MHBENCH_SHARED (the ../shared directory elsewhere) with the file's name under paper/
    if (const char* shared = std::getenv("MHBENCH_SHARED"))
        tries.push_back(std::filesystem::path(shared) / "paper" / std::filesystem::path(s.paper_tables).filename());
    for (const auto& f : tries) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(f, ec)) continue;
        const json j = analysis::load_json_file(f, analysis::kInputFileLimits);  // a broken file is an error, not "absent"
        const char* key = id == ScenarioId::Field ? "scenario1_field" : "scenario2_urban";
        if (j.is_object() && j.contains(key)) return j[key];
        throw std::runtime_error(fmt::format("{}: no \"{}\" table (the paper's Tables 8-9 file has scenario1_field and "
                                             "scenario2_urban)", f.string(), key));
    }
    return std::nullopt;
}

std::vector<int> ranks(const std::vector<double>& v) {
    std::vector<std::size_t> idx(v.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    std::vector<int> r(v.size());
    for (std::size_t k = 0; k < idx.size(); ++k) r[idx[k]] = static_cast<int>(k) + 1;
    return r;
}

double spearman(const std::vector<int>& a, const std::vector<int>& b) {
    const double n = static_cast<double>(a.size());
    if (n < 2) return std::nan("");
    double d2 = 0;
    for (std::size_t k = 0; k < a.size(); ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
    return 1 - 6 * d2 / (n * (n * n - 1));
}

// The flights of the run log in output order: algorithm in study order, then UAV id.
std::vector<FlightRecord> sorted_flights(const UavStudy& study, const std::vector<json>& records) {
    std::map<std::string, std::size_t> alg_index;
    for (std::size_t a = 0; a < study.algorithms.size(); ++a) alg_index[study.algorithms[a].label] = a;
    std::vector<FlightRecord> flights;
    for (const auto& j : records) flights.push_back(flight_from_json(j));
    std::sort(flights.begin(), flights.end(), [&](const FlightRecord& a, const FlightRecord& b) {
        const auto ia = alg_index.at(a.algorithm), ib = alg_index.at(b.algorithm);
        return ia != ib ? ia < ib : a.flight.id < b.flight.id;
    });
    return flights;
}

std::string trajectories_text(const UavStudy& study, const World& w, const std::vector<FlightRecord>& flights) {
    const std::string scen = w.params.name;
    std::string traj = kTrajHeader;
    std::size_t longest = 0;
    bool any = false;
    for (const auto& r : flights) {
        if (wants_trajectories(study, r.algorithm)) {
            trajectory_rows(traj, scen, r);
            any = true;
        }
        longest = std::max(longest, r.flight.waypoints.size());
    }
    if (!any) return {};
    for (const auto& a : interference_agents(w)) scripted_rows(traj, scen, a, longest);
    return traj;
}

void write_scenario(const UavStudy& study, const World& w, const std::vector<json>& records,
                    const std::filesystem::path& out) {
    const std::string scen = w.params.name;
    std::map<std::string, std::size_t> alg_index;
    for (std::size_t a = 0; a < study.algorithms.size(); ++a) alg_index[study.algorithms[a].label] = a;
    const std::vector<FlightRecord> flights = sorted_flights(study, records);
    const auto ms = missions(w.params.id);

    // uav_summary.csv, trajectories.csv
    std::string summary;
    summary_header(summary);
    for (const auto& r : flights) summary_row(summary, scen, r);
    write_file_atomic(out / "uav_summary.csv", summary);
    if (const std::string traj = trajectories_text(study, w, flights); !traj.empty())
        write_file_atomic(out / "trajectories.csv", traj);

    // metrics per algorithm and mission
    std::vector<std::vector<MissionRow>> rows(study.algorithms.size(), std::vector<MissionRow>(4));
    for (std::size_t a = 0; a < study.algorithms.size(); ++a)
        for (int m : study.missions) {
            MissionRow& mr = rows[a][static_cast<std::size_t>(m - 1)];
            std::vector<std::vector<Vec3>> paths;
            for (const auto& r : flights)
                if (alg_index.at(r.algorithm) == a && r.flight.mission == m) {
                    paths.push_back(r.flight.waypoints);
                    ++mr.counts[std::string(to_string(r.flight.status))];
                }
            mr.uavs = static_cast<int>(paths.size());
            mr.pm = path_metrics(paths);
            const Mission& mi = ms[static_cast<std::size_t>(m - 1)];
            mr.bound = straight_line_bound(mi.start, mi.end, w.params.target_radius, w.params.cost.motion.l_max);
        }
    std::string mm =
        "scenario,algorithm,mission,uavs,Pn,L,S,S_bar,reached,collision_terrain,collision_obstacle,collision_uav,"
        "timeout,out_of_bounds,Pn_min,L_min,Pn_min_r0,L_min_r0,Pn_over_Pn_min,L_over_L_min\n";
    std::string mean = "scenario,algorithm,mission,k,x,y,z\n";
    for (std::size_t a = 0; a < study.algorithms.size(); ++a) {
        const std::string& label = study.algorithms[a].label;
        long long pn_a = 0, pnmin_a = 0, pnr0_a = 0;
        double l_a = 0, lmin_a = 0, lr0_a = 0, s_a = 0;
        int uavs_a = 0;
        std::map<std::string, int> counts_a;
        for (int m : study.missions) {
            const MissionRow& mr = rows[a][static_cast<std::size_t>(m - 1)];
            const long long pnmin = mr.bound.n_min * mr.uavs, pnr0 = mr.bound.n_r0 * mr.uavs;
            const double lmin = mr.bound.l_min * mr.uavs, lr0 = mr.bound.l_r0 * mr.uavs;
            auto c = [&](const char* k) { return mr.counts.count(k) ? mr.counts.at(k) : 0; };
            mm += fmt::format("{},{},{},{},{},{:.6f},{:.6f},{:.6f},{},{},{},{},{},{},{},{:.6f},{},{:.6f},{:.6f},{:.6f}\n", scen,
                              label, m, mr.uavs, mr.pm.pn, mr.pm.length, mr.pm.deviation,
                              mr.pm.pn ? mr.pm.deviation / static_cast<double>(mr.pm.pn) : 0.0, c("REACHED"),
                              c("COLLISION_TERRAIN"), c("COLLISION_OBSTACLE"), c("COLLISION_UAV"), c("TIMEOUT"),
                              c("OUT_OF_BOUNDS"), pnmin, lmin, pnr0, lr0,
                              pnmin ? static_cast<double>(mr.pm.pn) / static_cast<double>(pnmin) : 0.0,
                              lmin > 0 ? mr.pm.length / lmin : 0.0);
            for (std::size_t k = 0; k < mr.pm.mean_path.size(); ++k) {
                const Vec3 p = mr.pm.mean_path[k];
                mean += fmt::format("{},{},{},{},{:.4f},{:.4f},{:.4f}\n", scen, label, m, k, p.x, p.y, p.z);
            }
            pn_a += mr.pm.pn;
            l_a += mr.pm.length;
            s_a += mr.pm.deviation;
            pnmin_a += pnmin;
            pnr0_a += pnr0;
            lmin_a += lmin;
            lr0_a += lr0;
            uavs_a += mr.uavs;
            for (const auto& [k, v] : mr.counts) counts_a[k] += v;
        }
        auto c = [&](const char* k) { return counts_a.count(k) ? counts_a.at(k) : 0; };
        mm += fmt::format("{},{},all,{},{},{:.6f},{:.6f},{:.6f},{},{},{},{},{},{},{},{:.6f},{},{:.6f},{:.6f},{:.6f}\n", scen,
                          label, uavs_a, pn_a, l_a, s_a, pn_a ? s_a / static_cast<double>(pn_a) : 0.0, c("REACHED"),
                          c("COLLISION_TERRAIN"), c("COLLISION_OBSTACLE"), c("COLLISION_UAV"), c("TIMEOUT"),
                          c("OUT_OF_BOUNDS"), pnmin_a, lmin_a, pnr0_a, lr0_a,
                          pnmin_a ? static_cast<double>(pn_a) / static_cast<double>(pnmin_a) : 0.0,
                          lmin_a > 0 ? l_a / lmin_a : 0.0);
    }
    write_file_atomic(out / "mission_metrics.csv", mm);
    write_file_atomic(out / "mean_paths.csv", mean);

    // tables.md
    const bool s1 = w.params.id == ScenarioId::Field;
    std::string md = fmt::format("# {}: {} (Table {} layout)\n\n", study.name, s1 ? "Scenario 1, field" : "Scenario 2, urban",
                                 s1 ? 8 : 9);
    md += fmt::format("{} test UAVs per mission (missions {}), profile `{}`, population {}, {} evaluations per local plan, "
                      "run index {}. L_a = sum of L_i (the paper prints about a tenth of it). Generated by mhbench from "
                      "flights.jsonl.\n\n",
                      study.uavs_per_mission, fmt::join(study.missions, ", "), to_string(study.profile), study.population,
                      study.evaluations, study.run_index);
    auto mcell = [&](std::size_t a, int m, auto get) -> std::string {
        if (std::find(study.missions.begin(), study.missions.end(), m) == study.missions.end()) return "-";
        return get(rows[a][static_cast<std::size_t>(m - 1)]);
    };
    md += "| algorithm | Pn_a | Pn_1 | Pn_2 | Pn_3 | Pn_4 | L_a | L_1 | L_2 | L_3 | L_4 | S_1 | S_2 | S_3 | S_4 |\n";
    md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<double> our_pn, our_l;
    for (std::size_t a = 0; a < study.algorithms.size(); ++a) {
        long long pn = 0;
        double l = 0;
        for (int m : study.missions) {
            pn += rows[a][static_cast<std::size_t>(m - 1)].pm.pn;
            l += rows[a][static_cast<std::size_t>(m - 1)].pm.length;
        }
        our_pn.push_back(static_cast<double>(pn));
        our_l.push_back(l);
        md += fmt::format("| {} | {} ", study.algorithms[a].label, pn);
        for (int m = 1; m <= 4; ++m) md += "| " + mcell(a, m, [](const MissionRow& r) { return fmt::format("{}", r.pm.pn); }) + " ";
        md += fmt::format("| {:.4E} ", l);
        for (int m = 1; m <= 4; ++m)
            md += "| " + mcell(a, m, [](const MissionRow& r) { return fmt::format("{:.4E}", r.pm.length); }) + " ";
        for (int m = 1; m <= 4; ++m)
            md += "| " + mcell(a, m, [](const MissionRow& r) { return fmt::format("{:.4E}", r.pm.deviation); }) + " ";
        md += "|\n";
    }
    for (int variant = 0; variant < 2; ++variant) {
        long long pn = 0;
        double l = 0;
        std::string cells_pn, cells_l;
        for (int m = 1; m <= 4; ++m) {
            if (std::find(study.missions.begin(), study.missions.end(), m) == study.missions.end()) {
                cells_pn += "| - ";
                cells_l += "| - ";
                continue;
            }
            const MissionRow& r = rows[0][static_cast<std::size_t>(m - 1)];
            const long long n = (variant == 0 ? r.bound.n_min : r.bound.n_r0) * r.uavs;
            const double ll = (variant == 0 ? r.bound.l_min : r.bound.l_r0) * r.uavs;
            pn += n;
            l += ll;
            cells_pn += fmt::format("| {} ", n);
            cells_l += fmt::format("| {:.4E} ", ll);
        }
        md += fmt::format("| *lower bound{}* | {} {}| {:.4E} {}| | | | |\n", variant == 0 ? " (r_target = 10)" : " (r = 0)", pn,
                          cells_pn, l, cells_l);
    }

    // failures
    md += "\n## Outcomes\n\n| algorithm | reached | COLLISION_TERRAIN | COLLISION_OBSTACLE | COLLISION_UAV | TIMEOUT | "
          "OUT_OF_BOUNDS | out-of-bounds steps |\n|---|---|---|---|---|---|---|---|\n";
    for (std::size_t a = 0; a < study.algorithms.size(); ++a) {
        std::map<std::string, int> c;
        int oob = 0;
        for (const auto& r : flights)
            if (alg_index.at(r.algorithm) == a) {
                ++c[std::string(to_string(r.flight.status))];
                oob += r.flight.out_of_bounds_steps;
            }
        md += "| " + study.algorithms[a].label + " ";
        for (const char* k : kStatusCols) md += fmt::format("| {} ", c.count(k) ? c[k] : 0);
        md += fmt::format("| {} |\n", oob);
    }
    std::string fl;
    for (const auto& r : flights)
        if (r.flight.status != Status::Reached)
            fl += fmt::format("| {} | T.{} | {} | {} | {} | {} | {:.2f} |\n", r.algorithm, r.flight.id, r.flight.mission,
                              to_string(r.flight.status), r.flight.steps, r.flight.offender.empty() ? "-" : r.flight.offender,
                              r.flight.final_distance);
    if (fl.empty()) md += "\nEvery test UAV reached its target.\n";
    else md += "\nFailed flights:\n\n| algorithm | UAV | mission | status | step | offender | distance to target |\n|---|---|---|---|---|---|---|\n" + fl;

    // comparison with the paper
    const auto paper = paper_tables(study, w.params.id);
    md += "\n## Comparison with the paper\n\n";
    if (!paper) {
        md += "The paper's Tables 8-9 file was not found (study field `paper_tables` or `--paper-tables`).\n";
    } else {
        md += "Our terrain is not the authors' (theirs is unpublished), so absolute values are not comparable. Compared are "
              "the ratios to the straight-line lower bounds of spec section 6.6 (per UAV, so they do not depend on the "
              "number of UAVs) and the ranking of the algorithms. Paper bounds: 30 UAVs per mission.\n\n";
        md += "| algorithm | Pn/Pn_min ours | Pn/Pn_min paper | L/L_min ours | L/L_min paper | S/Pn ours | S/Pn paper | "
              "rank Pn ours | rank Pn paper | rank L ours | rank L paper |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::vector<double> ppn, pl;
        std::vector<bool> has;
        for (const auto& a : study.algorithms) {
            const bool h = paper->contains(a.label);
            has.push_back(h);
            double pn = 0, l = 0;
            if (h)
                for (int m : study.missions) {
                    pn += (*paper)[a.label]["Pn"][static_cast<std::size_t>(m - 1)].get<double>();
                    l += (*paper)[a.label]["L"][static_cast<std::size_t>(m - 1)].get<double>();
                }
            ppn.push_back(pn);
            pl.push_back(l);
        }
        // ranks among the algorithms the paper has
        std::vector<std::size_t> common;
        for (std::size_t a = 0; a < has.size(); ++a)
            if (has[a]) common.push_back(a);
        std::vector<double> opn_c, ol_c, ppn_c, pl_c;
        for (auto a : common) {
            opn_c.push_back(our_pn[a]);
            ol_c.push_back(our_l[a]);
            ppn_c.push_back(ppn[a]);
            pl_c.push_back(pl[a]);
        }
        const auto r_opn = ranks(opn_c), r_ol = ranks(ol_c), r_ppn = ranks(ppn_c), r_pl = ranks(pl_c);
        for (std::size_t a = 0; a < study.algorithms.size(); ++a) {
            long long pnmin = 0, pnmin30 = 0;
            double lmin = 0, lmin30 = 0, s = 0, ps = 0;
            for (int m : study.missions) {
                const MissionRow& r = rows[a][static_cast<std::size_t>(m - 1)];
                pnmin += r.bound.n_min * r.uavs;
                lmin += r.bound.l_min * r.uavs;
                pnmin30 += r.bound.n_min * 30;
                lmin30 += r.bound.l_min * 30;
                s += r.pm.deviation;
                if (has[a]) ps += (*paper)[study.algorithms[a].label]["S"][static_cast<std::size_t>(m - 1)].get<double>();
            }
            const auto pos = std::find(common.begin(), common.end(), a);
            const std::size_t ci = static_cast<std::size_t>(pos - common.begin());
            md += fmt::format("| {} | {:.4f} | {} | {:.4f} | {} | {:.2f} | {} | {} | {} | {} | {} |\n", study.algorithms[a].label,
                              our_pn[a] / static_cast<double>(pnmin), has[a] ? fmt::format("{:.4f}", ppn[a] / static_cast<double>(pnmin30)) : "-",
                              our_l[a] / lmin, has[a] ? fmt::format("{:.4f}", pl[a] / lmin30) : "-",
                              s / our_pn[a], has[a] ? fmt::format("{:.2f}", ps / ppn[a]) : "-",
                              has[a] ? std::to_string(r_opn[ci]) : "-", has[a] ? std::to_string(r_ppn[ci]) : "-",
                              has[a] ? std::to_string(r_ol[ci]) : "-", has[a] ? std::to_string(r_pl[ci]) : "-");
        }
        // the same ratios over the REACHED UAVs only (failed flights stop early or hover)
        md += "\nOver the REACHED UAVs only (a failed flight stops early or hovers in place, which distorts Pn and L):\n\n"
              "| algorithm | reached | Pn/Pn_min | L/L_min |\n|---|---|---|---|\n";
        for (std::size_t a = 0; a < study.algorithms.size(); ++a) {
            long long n = 0, nmin = 0;
            double l = 0, lmin = 0;
            int count = 0;
            for (const auto& r : flights) {
                if (alg_index.at(r.algorithm) != a || r.flight.status != Status::Reached) continue;
                const MissionRow& mr = rows[a][static_cast<std::size_t>(r.flight.mission - 1)];
                n += r.flight.steps;
                nmin += mr.bound.n_min;
                l += r.flight.length;
                lmin += mr.bound.l_min;
                ++count;
            }
            md += fmt::format("| {} | {} | {:.4f} | {:.4f} |\n", study.algorithms[a].label, count,
                              nmin ? static_cast<double>(n) / static_cast<double>(nmin) : 0.0, lmin > 0 ? l / lmin : 0.0);
        }
        md += fmt::format("\nSpearman rank correlation ours vs paper over {} algorithms: Pn_a {:.3f}, L_a {:.3f} (rank 1 = "
                          "fewest waypoints / shortest).\n",
                          common.size(), spearman(r_opn, r_ppn), spearman(r_ol, r_pl));
        md += "\nPer mission, Pn_i/Pn_min,i and L_i/L_min,i (ours / paper):\n\n| algorithm |";
        for (int m : study.missions) md += fmt::format(" Pn_{0} | L_{0} |", m);
        md += "\n|---|";
        for (std::size_t k = 0; k < study.missions.size(); ++k) md += "---|---|";
        md += "\n";
        for (std::size_t a = 0; a < study.algorithms.size(); ++a) {
            md += "| " + study.algorithms[a].label + " |";
            for (int m : study.missions) {
                const MissionRow& r = rows[a][static_cast<std::size_t>(m - 1)];
                const double opn = static_cast<double>(r.pm.pn) / static_cast<double>(r.bound.n_min * r.uavs);
                const double ol = r.pm.length / (r.bound.l_min * r.uavs);
                if (has[a]) {
                    const json& pj = (*paper)[study.algorithms[a].label];
                    md += fmt::format(" {:.3f} / {:.3f} | {:.3f} / {:.3f} |", opn,
                                      pj["Pn"][static_cast<std::size_t>(m - 1)].get<double>() / (r.bound.n_min * 30.0), ol,
                                      pj["L"][static_cast<std::size_t>(m - 1)].get<double>() / (r.bound.l_min * 30.0));
                } else {
                    md += fmt::format(" {:.3f} / - | {:.3f} / - |", opn, ol);
                }
            }
            md += "\n";
        }
    }
    write_file_atomic(out / "tables.md", md);
}

void write_pursuit(const UavStudy& study, const World& w, const std::vector<json>& records, const std::filesystem::path& out) {
    std::map<std::string, const json*> by;
    for (const auto& r : records) by[r.at("algorithm").get<std::string>()] = &r;
    std::string summary, traj = kTrajHeader, md, mind = "scenario,algorithm,t,min_distance\n";
    summary_header(summary);
    md = fmt::format("# {}: dynamic pursuit (spec section 7)\n\n5 pursuers (R = 15, swarm mode, mutually visible) chase the "
                     "evader on a circle of radius 120 about (256.5, 256.5, 100); capture at distance <= 30; T_lim = {}.\n\n",
                     study.name, w.params.time_limit);
    md += "| algorithm | captured | capture steps P.1..P.5 | collisions | min pairwise distance | step of min | pass |\n"
          "|---|---|---|---|---|---|---|\n";
    json result = json::object();
    for (const auto& a : study.algorithms) {
        if (!by.count(a.label)) continue;
        const json& r = *by[a.label];
        std::vector<FlightRecord> fl;
        for (const auto& f : r.at("flights")) fl.push_back(flight_from_json(f));
        int caught = 0, coll = 0;
        std::vector<std::string> times;
        for (auto& f : fl) {
            f.wall_seconds = r.at("wall_seconds").get<double>();
            summary_row(summary, "pursuit", f);
            if (wants_trajectories(study, a.label)) trajectory_rows(traj, "pursuit", f);
            caught += f.flight.status == Status::Reached;
            coll += f.flight.status == Status::CollisionUav;
            times.push_back(f.flight.status == Status::Reached ? std::to_string(f.flight.steps)
                                                               : std::string(to_string(f.flight.status)));
        }
        ScriptedAgent ev;
        ev.label = "evader";
        for (const auto& p : r.at("evader")) ev.path.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
        if (wants_trajectories(study, a.label)) {
            std::string rows;
            scripted_rows(rows, "pursuit", ev, ev.path.size());
            // the evader rows carry the algorithm (its path is cut at that run's end)
            std::string tagged;
            std::size_t pos = 0;
            while (pos < rows.size()) {
                const std::size_t nl = rows.find('\n', pos);
                std::string line = rows.substr(pos, nl - pos);
                line.replace(line.find(",,"), 2, "," + a.label + ",");
                tagged += line + "\n";
                pos = nl + 1;
            }
            traj += tagged;
        }
        double dmin = std::numeric_limits<double>::infinity();
        int tmin = -1;
        const auto& md_arr = r.at("min_pair_distance");
        for (std::size_t t = 0; t < md_arr.size(); ++t) {
            const double d = md_arr[t].is_null() ? std::numeric_limits<double>::infinity() : md_arr[t].get<double>();
            mind += fmt::format("pursuit,{},{},{}\n", a.label, t, std::isfinite(d) ? fmt::format("{:.6f}", d) : "");
            if (d < dmin) {
                dmin = d;
                tmin = static_cast<int>(t);
            }
        }
        const bool pass = caught == 5 && coll == 0 && dmin >= 30;
        md += fmt::format("| {} | {}/5 | {} | {} | {:.3f} | {} | {} |\n", a.label, caught, fmt::join(times, ", "), coll, dmin,
                          tmin, pass ? "PASS" : "FAIL");
        result[a.label] = {{"captured", caught},   {"collisions", coll}, {"min_pair_distance", dmin},
                           {"min_pair_step", tmin}, {"steps", r.at("steps")}, {"pass", pass},
                           {"capture_steps", times}};
    }
    md += "\nPass criteria (spec section 7): all 5 captured before T_lim, zero collisions, minimum pairwise pursuer distance "
          "(closest approach within each step, over pursuers still flying) >= 30.\n";
    write_file_atomic(out / "uav_summary.csv", summary);
    write_file_atomic(out / "trajectories.csv", traj);
    write_file_atomic(out / "pursuit_min_distance.csv", mind);
    write_file_atomic(out / "pursuit.md", md);
    write_file_atomic(out / "pursuit_result.json", result.dump(2) + "\n");
}

}  // namespace

std::string scenario_trajectories_csv(const UavStudy& study, const World& w, const std::vector<json>& records) {
    return trajectories_text(study, w, sorted_flights(study, records));
}

void write_uav_outputs(const UavStudy& study, const World& w, const std::vector<json>& records,
                       const std::filesystem::path& out) {
    write_file_atomic(out / "manifest.json", manifest(study, w).dump(2) + "\n");
    if (study.dump_terrain) {
        for (const auto& [dgm, name] : {std::pair{w.physical.get(), "terrain_physical.dgm"},
                                        std::pair{w.planning.get(), "terrain_planning.dgm"}}) {
            write_dgm_binary(*dgm, out / (std::string(name) + ".tmp"));
            std::filesystem::rename(out / (std::string(name) + ".tmp"), out / name);
        }
    }
    if (study.kind == "uav-pursuit") write_pursuit(study, w, records, out);
    else write_scenario(study, w, records, out);
}

}  // namespace mh::uav
