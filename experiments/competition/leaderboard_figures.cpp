#include "experiments/competition/leaderboard_figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "experiments/competition/leaderboard_output.hpp"
#include "experiments/study/competition_protocol.hpp"

namespace mh::competition {

namespace fs = std::filesystem;
using analysis::FigureFiles;
using analysis::gp_number;
using analysis::gp_quote;

namespace {

// Colours of our entries (submitted ones are grey).
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                                    "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

std::string colour_of(std::size_t k) { return kColours[k % std::size(kColours)]; }

}  // namespace

FigureFiles totals_figure(const Leaderboard& lb) {
    FigureFiles f;
    f.name = "leaderboard_totals";
    const bool both = lb.dims.size() == 2;
    f.data = fmt::format("# mhbench: CEC 2022 leaderboard ({} scoring), {}; columns: position, score, colour (0xRRGGBB), entry\n",
                         to_string(lb.mode), both ? "final score T_10 + T_20" : fmt::format("T_{}", lb.dims[0]));
    std::size_t added = 0, pos = 0;
    for (auto i : table_order(lb)) {
        const auto& e = lb.entries[i];
        const std::string colour = e.kind == EntryKind::submitted ? "#b0b0b0" : colour_of(added++);
        f.data += fmt::format("{} {} 0x{} \"{}\"\n", pos++, gp_number(lb.total[i]), colour.substr(1), e.name);
    }
    const std::string plot = fmt::format("plot {} using 1:2:3:xtic(4) with boxes lc rgb variable notitle, \\\n"
                                         "     '' using 1:2:(sprintf('%.0f', $2)) with labels rotate by 90 left offset 0,0.5 font ',8' notitle\n",
                                         gp_quote(f.name + ".dat"));
    f.script = fmt::format("# mhbench figure: CEC 2022 leaderboard, final scores (submitted entries grey, ours coloured)\n"
                           "# Regenerate from this directory: gnuplot {0}.gp   (writes {0}.png and {0}.svg)\n"
                           "reset\n"
                           "if (!exists(\"outbase\")) outbase = {1}\n"
                           "set title {2} noenhanced\n"
                           "set style fill solid 0.9 border rgb '#404040'\n"
                           "set boxwidth 0.8\n"
                           "set xtics rotate by -45 left noenhanced font ',9'\n"
                           "set ylabel 'score'\n"
                           "set yrange [0:*]\n"
                           "set grid ytics\n"
                           "set bmargin 9\n",
                           f.name, gp_quote(f.name),
                           gp_quote(fmt::format("CEC 2022 leaderboard ({} scoring): {}; grey = submitted, colour = ours",
                                                to_string(lb.mode), both ? "T_10 + T_20" : fmt::format("T_{}", lb.dims[0])))) +
               analysis::script_outputs(plot, 1100, 600);
    return f;
}

FigureFiles function_rank_figure(const Leaderboard& lb, std::size_t x) {
    const auto& e = lb.entries[x];
    FigureFiles f;
    f.name = fmt::format("function_ranks_{}", analysis::file_stem(e.name));
    f.data = fmt::format("# mhbench: {}'s rank among the {} entries per function (1 = best); columns: D column (0, 1), F, rank\n",
                         e.name, lb.entries.size());
    for (std::size_t k = 0; k < lb.dims.size(); ++k) {
        const int d = dim_index(lb.dims[k]);
        for (int fn = 0; fn < kFunctions; ++fn)
            f.data += fmt::format("{} {} {}\n", k, fn + 1, lb.function_rank[d][x][static_cast<std::size_t>(fn)]);
        f.data += "\n";
    }
    std::string xt;
    for (std::size_t k = 0; k < lb.dims.size(); ++k) xt += fmt::format("{}'D = {}' {}", k ? ", " : "", lb.dims[k], k);
    const std::string plot = fmt::format("plot {0} using 1:2:3 with image notitle, \\\n"
                                         "     {0} using 1:2:(sprintf('%d', $3)) with labels font ',11' notitle\n",
                                         gp_quote(f.name + ".dat"));
    f.script = fmt::format("# mhbench figure: {0}'s function ranks among the {1} entries of the CEC 2022 leaderboard\n"
                           "# Regenerate from this directory: gnuplot {2}.gp   (writes {2}.png and {2}.svg)\n"
                           "reset\n"
                           "if (!exists(\"outbase\")) outbase = {3}\n"
                           "set title {4} noenhanced\n"
                           "set xrange [-0.5:{5}.5]\n"
                           "set yrange [12.5:0.5]\n"
                           "set xtics ({6})\n"
                           "set ytics 1\n"
                           "set format y 'F%g'\n"
                           "set cbrange [1:{1}]\n"
                           "set cblabel 'rank (1 = best)'\n"
                           "set palette defined (0 '#1a9850', 0.5 '#ffffbf', 1 '#d73027')\n",
                           e.name, lb.entries.size(), f.name, gp_quote(f.name),
                           gp_quote(fmt::format("{}: rank per function among {} entries", e.name, lb.entries.size())),
                           lb.dims.size() - 1, xt) +
               analysis::script_outputs(plot, 420, 700);
    return f;
}

std::vector<FigureFiles> convergence_figures(const Leaderboard& lb, const fs::path& runs_dir) {
    // Our entries, and the three best submitted entries of this board.
    std::vector<std::size_t> shown;
    std::size_t top = 0;
    for (auto i : table_order(lb))
        if (lb.entries[i].kind == EntryKind::submitted && top < 3) {
            shown.push_back(i);
            ++top;
        }
    for (std::size_t i = 0; i < lb.entries.size(); ++i)
        if (lb.entries[i].kind == EntryKind::added) shown.push_back(i);
    std::vector<FigureFiles> out;
    for (int dim : lb.dims) {
        const int d = dim_index(dim);
        for (int fn = 1; fn <= kFunctions; ++fn) {
            FigureFiles f;
            f.name = fmt::format("convergence_F{}_D{}", fn, dim);
            f.data = fmt::format("# mhbench: mean error at the 16 recording points (rows 1-16 of the per-run files), F{}, D = {}\n"
                                 "# One block per entry; columns: evaluations (base-D points), mean error over the 30 runs\n",
                                 fn, dim);
            std::string plot = "plot ";
            std::size_t blocks = 0, added = 0;
            for (auto i : shown) {
                const auto& e = lb.entries[i];
                std::optional<ResultMatrix> m;
                if (e.kind == EntryKind::added) {
                    if (e.files.size() == 2 && e.files[static_cast<std::size_t>(d)].size() == kFunctions)
                        m = e.files[static_cast<std::size_t>(d)][static_cast<std::size_t>(fn - 1)];
                } else {
                    for (const char* ext : {".txt", ".dat"}) {
                        const auto file = runs_dir / e.name / fmt::format("{}_{}_{}{}", e.name, fn, dim, ext);
                        if (fs::exists(file)) {
                            m = read_result_file(file);
                            break;
                        }
                    }
                }
                const std::string colour = e.kind == EntryKind::submitted ? "" : colour_of(added++);
                if (!m) continue;
                if (blocks > 0) f.data += "\n\n";
                f.data += fmt::format("# index {}: {}\n", blocks, e.name);
                const auto points = recording_points(dim);
                for (int row = 0; row < 16; ++row) {
                    double s = 0;
                    for (int r = 0; r < kRuns; ++r) s += m->at(row, r);
                    f.data += fmt::format("{} {}\n", points[static_cast<std::size_t>(row)],
                                          std::isfinite(s) ? gp_number(s / kRuns) : std::string("?"));
                }
                plot += fmt::format("{}{} index {} using 1:(clip($2)) with linespoints lw {} pt {} {} title {} noenhanced",
                                    blocks > 0 ? ", \\\n     " : "", gp_quote(f.name + ".dat"), blocks,
                                    e.kind == EntryKind::added ? 3 : 2, blocks % 13 + 1,
                                    e.kind == EntryKind::added ? fmt::format("lc rgb '{}'", colour) : fmt::format("dt 2 lc rgb '#{}'", blocks == 0 ? "404040" : blocks == 1 ? "808080" : "b0b0b0"),
                                    gp_quote(e.kind == EntryKind::added ? e.name : e.name + " (submitted)"));
                ++blocks;
            }
            if (blocks == 0) continue;
            plot += "\n";
            f.script = fmt::format("# mhbench figure: mean error at the recording points, F{0}, D = {1}\n"
                                   "# Regenerate from this directory: gnuplot {2}.gp   (writes {2}.png and {2}.svg)\n"
                                   "reset\n"
                                   "if (!exists(\"outbase\")) outbase = {3}\n"
                                   "floor = {4}  # errors below this are drawn at it (log axis)\n"
                                   "clip(y) = (y != y ? NaN : (y > floor ? y : floor))\n"
                                   "set datafile missing '?'\n"
                                   "set logscale xy\n"
                                   "set format y '10^{{%L}}'\n"
                                   "set grid\n"
                                   "set title {5} noenhanced\n"
                                   "set xlabel 'Function evaluations'\n"
                                   "set ylabel 'Mean error (30 runs)'\n"
                                   "set key outside right top vertical\n",
                                   fn, dim, f.name, gp_quote(f.name), gp_number(analysis::kPlotErrorFloor),
                                   gp_quote(fmt::format("F{} (D = {}): ours beside the submitted top three", fn, dim))) +
                       analysis::script_outputs(plot);
            out.push_back(std::move(f));
        }
    }
    return out;
}

analysis::FigureResult write_leaderboard_figures(const Leaderboard& lb, const fs::path& runs_dir, const fs::path& dir,
                                                 const analysis::FigureOptions& options) {
    std::vector<FigureFiles> figs{totals_figure(lb)};
    for (std::size_t i = 0; i < lb.entries.size(); ++i)
        if (lb.entries[i].kind == EntryKind::added) figs.push_back(function_rank_figure(lb, i));
    for (auto& f : convergence_figures(lb, runs_dir)) figs.push_back(std::move(f));
    return analysis::render_figures(figs, dir, options);
}

}  // namespace mh::competition
