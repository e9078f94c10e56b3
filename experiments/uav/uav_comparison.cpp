// The comparison of a scenario study with the paper's Tables 8-9 (the
// "Comparison with the paper" section of tables.md): ratios to the
// straight-line bounds, ranks and their Spearman correlation, per mission.
#include "experiments/uav/uav_report_detail.hpp"

#include "experiments/io/json_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include <fmt/format.h>

namespace mh::uav {

using nlohmann::json;

namespace {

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

}  // namespace

std::string paper_comparison_md(const UavStudy& study, const World& w, const std::vector<FlightRecord>& flights,
                                const std::vector<std::vector<MissionRow>>& rows, const std::vector<double>& our_pn,
                                const std::vector<double>& our_l) {
    std::map<std::string, std::size_t> alg_index;
    for (std::size_t a = 0; a < study.algorithms.size(); ++a) alg_index[study.algorithms[a].label] = a;
    std::string md;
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
    return md;
}

}  // namespace mh::uav
