// The outputs a guided UAV study adds (docs/uav-planner.md, "Guidance"):
// routes.csv, the manifest's guidance block, and the tables.md sections on
// the routes and on the paired significance of the algorithms' differences.
// Unguided studies write none of them.
#include "experiments/uav/uav_guidance_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "experiments/analysis/statistics.hpp"

namespace mh::uav {

using nlohmann::json;

std::string routes_csv(const std::string& scenario, const StudyRoutes& routes) {
    std::string s = "scenario,mission,k,x,y,z,s\n";
    for (const auto& [m, r] : routes.by_mission) {
        double arc = 0;
        const auto& pts = r->points();
        for (std::size_t k = 0; k < pts.size(); ++k) {
            if (k > 0) arc += norm(pts[k] - pts[k - 1]);
            s += fmt::format("{},{},{},{:.4f},{:.4f},{:.4f},{:.4f}\n", scenario, m, k, pts[k].x, pts[k].y, pts[k].z, arc);
        }
    }
    return s;
}

json guidance_manifest(const UavStudy& study, const World& w, const StudyRoutes& routes) {
    const RouteParams p = route_params(w, w.params.cost, study.guidance_params);
    json g = {{"method", study.guidance},
              {"params", {{"altitude", p.altitude},
                          {"h_safe", p.h_safe},
                          {"radius", p.radius},
                          {"r_safe", p.r_safe < 0 ? p.radius : p.r_safe},
                          {"clearance", p.clearance},
                          {"z_margin", p.z_margin},
                          {"ceiling", p.ceiling},
                          {"climb", p.climb},
                          {"climb_cost", p.climb_cost},
                          {"climb_slope", p.climb_slope},
                          {"look_ahead", p.look_ahead}}}};
    json rs = json::object();
    const auto ms = missions(w.params.id);
    for (const auto& [m, r] : routes.by_mission) {
        const Mission& mi = ms.at(static_cast<std::size_t>(m - 1));
        rs[std::to_string(m)] = {{"length", r->length()},
                                 {"horizontal_length", r->horizontal_length()},
                                 {"straight_distance", norm(mi.end - mi.start)},
                                 {"cells", r->stats().cells},
                                 {"expanded", r->stats().expanded},
                                 {"points", r->points().size()}};
    }
    g["routes"] = rs;
    return g;
}

namespace {

// Critical values q_0.05 of the studentised range / sqrt(2) for the Nemenyi
// test, k = 2..10 treatments (Demsar 2006, Table 5a).
constexpr double kNemenyiQ05[] = {1.960, 2.343, 2.569, 2.728, 2.850, 2.949, 3.031, 3.102, 3.164};

std::string friedman_section(const UavStudy& study, const std::vector<FlightRecord>& flights, const char* what,
                             double (*value)(const FlightResult&)) {
    const std::size_t k = study.algorithms.size();
    std::map<std::string, std::size_t> alg_index;
    for (std::size_t a = 0; a < k; ++a) alg_index[study.algorithms[a].label] = a;
    std::map<int, std::vector<double>> blocks;  // test UAV id -> value per algorithm
    std::map<int, std::vector<bool>> seen;
    for (const auto& r : flights) {
        auto& b = blocks[r.flight.id];
        b.resize(k, 0.0);
        seen[r.flight.id].resize(k, false);
        b[alg_index.at(r.algorithm)] = value(r.flight);
        seen[r.flight.id][alg_index.at(r.algorithm)] = true;
    }
    std::vector<std::vector<double>> values;
    for (const auto& [id, b] : blocks)
        if (std::all_of(seen[id].begin(), seen[id].end(), [](bool x) { return x; })) values.push_back(b);
    if (k < 2 || values.size() < 2) return fmt::format("{}: fewer than 2 algorithms or test UAVs, no test.\n", what);
    const stats::FriedmanResult f = stats::friedman_test(values);
    std::string md = fmt::format("**{}** per test UAV ({} blocks of {} algorithms): Friedman chi2 = {:.3f} (df {}), "
                                 "p = {:.3g}; Iman-Davenport F = {:.3f} ({}, {} df), p = {:.3g}.",
                                 what, f.blocks, f.treatments, f.chi2, f.df, f.p, f.f, f.f_df1, f.f_df2, f.f_p);
    double cd = std::nan("");
    if (k >= 2 && k <= 10) {
        cd = kNemenyiQ05[k - 2] * std::sqrt(static_cast<double>(k * (k + 1)) / (6.0 * static_cast<double>(f.blocks)));
        md += fmt::format(" Nemenyi critical difference of mean ranks at alpha = 0.05: {:.3f}.", cd);
    }
    md += "\n\n| algorithm | mean rank (1 = fewest) | significantly better than (Nemenyi) |\n|---|---|---|\n";
    for (std::size_t a = 0; a < k; ++a) {
        std::vector<std::string> better;
        if (f.p < 0.05 && std::isfinite(cd))
            for (std::size_t b = 0; b < k; ++b)
                if (f.mean_ranks[b] - f.mean_ranks[a] > cd) better.push_back(study.algorithms[b].label);
        md += fmt::format("| {} | {:.3f} | {} |\n", study.algorithms[a].label, f.mean_ranks[a],
                          better.empty() ? "-" : fmt::format("{}", fmt::join(better, ", ")));
    }
    return md + "\n";
}

double steps_of(const FlightResult& f) { return static_cast<double>(f.steps); }
double length_of(const FlightResult& f) { return f.length; }

}  // namespace

std::string guidance_tables(const UavStudy& study, const World& w, const StudyRoutes& routes,
                            const std::vector<FlightRecord>& flights) {
    const RouteParams p = route_params(w, w.params.cost, study.guidance_params);
    std::string md = "\n## Guidance\n\n";
    md += fmt::format("Method `{}`: an A* route per mission on the planning DGM at altitude {} (8-connected, octile "
                      "heuristic, clearance {} cells, {}), and every local plan aims at the farthest route point within "
                      "{} m and in line of sight (C1 against it; the REACHED test against the mission's target). "
                      "docs/uav-planner.md, \"Guidance\"; the routes are in routes.csv.\n\n",
                      study.guidance, p.altitude, p.clearance,
                      p.climb ? fmt::format("climbing allowed, climb cost {}, slope {}", p.climb_cost, p.climb_slope)
                              : std::string("level: no climbing"),
                      p.look_ahead);
    md += "| mission | straight distance D | route length | route / D | route cells | nodes expanded |\n"
          "|---|---|---|---|---|---|\n";
    const auto ms = missions(w.params.id);
    for (const auto& [m, r] : routes.by_mission) {
        const double d = norm(ms.at(static_cast<std::size_t>(m - 1)).end - ms.at(static_cast<std::size_t>(m - 1)).start);
        md += fmt::format("| {} | {:.2f} | {:.2f} | {:.4f} | {} | {} |\n", m, d, r->length(), r->length() / d, r->stats().cells,
                          r->stats().expanded);
    }
    md += "\n## Significance (paired per test UAV)\n\n"
          "The same test UAV (mission and start) flown by every algorithm is a block; the Friedman test (the harness's, "
          "experiments/analysis/statistics.hpp) asks whether the algorithms differ, the Nemenyi critical difference which pairs "
          "do. Failed flights count with their own steps and length.\n\n";
    md += friedman_section(study, flights, "Steps N_m", steps_of);
    md += friedman_section(study, flights, "Flown length L_m", length_of);
    return md;
}

}  // namespace mh::uav
