// The pursuit figures (docs/uav-planner.md, "Figures"): pursuit_top_ALG (Fig.
// 31) and pursuit_min_distance.
#include <cmath>

#include <fmt/format.h>

#include "experiments/uav/uav_figure_detail.hpp"

namespace mh::uav::figure_detail {

// Fig. 31: pursuers and evader, markers every 10 steps.
FigureFiles pursuit_top(const TrajectoryData& data, const std::string& alg) {
    FigureFiles f;
    f.name = "pursuit_top_" + analysis::file_stem(alg);
    const ScenarioParams p = scenario_params(ScenarioId::Pursuit);
    const std::string title = fmt::format("pursuit, {}: pursuers and evader (markers every 10 steps)", alg);
    DatFile dat(fmt::format("# mhbench: {}; positions in m\n", title));
    const auto pursuers = planned_of(data, alg);
    const Track* evader = nullptr;
    for (const auto& t : data.tracks)
        if (!t.planned && t.algorithm == alg) evader = &t;
    std::vector<std::string> curves, marks;
    std::string ends;
    for (std::size_t k = 0; k < pursuers.size(); ++k) {
        const int lt = static_cast<int>(k % 5) + 1;
        curves.push_back(path_curve_xy(*pursuers[k], lt));
        std::string m;
        for (std::size_t t = 0; t < pursuers[k]->points.size(); t += 10)
            m += fmt::format("{} {} {} {}\n", num(pursuers[k]->points[t].x, 2), num(pursuers[k]->points[t].y, 2), lt, t);
        marks.push_back(m);
        const Vec3 e = pursuers[k]->points.back();
        ends += fmt::format("{} {} {} {}\n", num(e.x, 2), num(e.y, 2), lt, pursuers[k]->points.size() - 1);
    }
    const int i_paths = dat.add("pursuer paths; columns: x, y, pursuer (line type)", curves);
    const int i_marks = dat.add("pursuers every 10 steps; columns: x, y, pursuer, t", marks);
    const int i_ends = dat.add("pursuers' last positions; columns: x, y, pursuer, t", {ends});
    int i_ev = -1, i_evm = -1;
    if (evader) {
        i_ev = dat.add("evader path; columns: x, y", {path_curve_xy(*evader, 0)});
        std::string m;
        for (std::size_t t = 0; t < evader->points.size(); t += 10)
            m += fmt::format("{} {} {}\n", num(evader->points[t].x, 2), num(evader->points[t].y, 2), t);
        i_evm = dat.add("evader every 10 steps; columns: x, y, t", {m});
    }
    f.data = dat.text();
    const std::string d = gp_quote(f.name + ".dat");
    std::string plot = fmt::format("plot {} index {} using 1:2:3 with lines lc variable lw 1.5 notitle, \\\n"
                                   "     {} index {} using 1:2:({}):3 with circles lc variable lw 1 notitle, \\\n"
                                   "     {} index {} using 1:2:3 with points pt 7 ps 1.4 lc variable notitle",
                                   d, i_paths, d, i_marks, p.radius, d, i_ends);
    if (evader)
        plot += fmt::format(", \\\n     {} index {} using 1:2 with lines lc rgb '#000000' lw 1.5 title 'evader', \\\n"
                            "     {} index {} using 1:2:({}) with circles lc rgb '#000000' lw 1 notitle, \\\n"
                            "     {} index {} using 1:2:(sprintf('%d', $3)) with labels offset char 1.2,0.6 font ',9' notitle",
                            d, i_ev, d, i_evm, p.radius, d, i_evm);
    for (std::size_t k = 0; k < pursuers.size(); ++k)
        plot += fmt::format(", \\\n     NaN with lines lt {} lw 2.5 title {} noenhanced", k % 5 + 1, gp_quote("pursuer " + pursuers[k]->uav_id));
    plot += "\n";
    std::string lts;
    const char* colours[5] = {"#d62728", "#2ca02c", "#d4a900", "#8e44ad", "#1f77b4"};
    for (int k = 0; k < 5; ++k) lts += fmt::format("set linetype {} lc rgb '{}' lw 1.2\n", k + 1, colours[k]);
    f.script = script_head(f.name, title, true) + lts + fmt::format("set title {} noenhanced\n", gp_quote(title)) +
               fmt::format("set size ratio -1\nset xrange [{}:{}]\nset yrange [{}:{}]\n", p.region.lo.x, p.region.hi.x, p.region.lo.y,
                           p.region.hi.y) +
               "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset grid\nset key outside right top vertical\n"
               "# circles: the 15 m collision volumes every 10 steps (pursuers in colour, evader black, labelled with t)\n" +
               analysis::script_outputs(plot, 1000, 800, true);
    return f;
}

FigureFiles pursuit_min_distance(const std::vector<MinDistanceRow>& rows, const std::vector<std::string>& algs) {
    FigureFiles f;
    f.name = "pursuit_min_distance";
    const ScenarioParams p = scenario_params(ScenarioId::Pursuit);
    const std::string title = "pursuit: minimum pairwise distance of the pursuers still flying";
    DatFile dat(fmt::format("# mhbench: {}; '?' = fewer than two pursuers flying\n", title));
    std::string plot = "plot ";
    int k = 0;
    for (const auto& a : algs) {
        std::string s;
        for (const auto& r : rows)
            if (r.algorithm == a) s += fmt::format("{} {}\n", r.t, std::isnan(r.distance) ? std::string("?") : num(r.distance, 4));
        if (s.empty()) continue;
        const int idx = dat.add(fmt::format("{}; columns: t, minimum distance (m)", a), {s});
        plot += fmt::format("{}{} index {} using 1:2 with linespoints lw 1.5 pt {} ps 0.5 title {} noenhanced", k > 0 ? ", \\\n     " : "",
                            gp_quote(f.name + ".dat"), idx, k % 13 + 1, gp_quote(a));
        ++k;
    }
    plot += fmt::format(", \\\n     {} with lines lc rgb '#000000' dt 2 lw 1.5 title 'R + R = {}'\n", 2 * p.radius, 2 * p.radius);
    f.data = dat.text();
    f.script = script_head(f.name, title, true) + fmt::format("set title {} noenhanced\n", gp_quote(title)) +
               "set xlabel 't (PSCM step)'\nset ylabel 'minimum pairwise distance (m)'\nset grid\nset yrange [0:*]\n"
               "set key outside right top vertical\n" +
               analysis::script_outputs(plot, 1000, 600, true);
    return f;
}

}  // namespace mh::uav::figure_detail
