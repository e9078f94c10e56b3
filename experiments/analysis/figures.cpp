// Figures through gnuplot (see figures.hpp).
#include "experiments/analysis/figures.hpp"
#include "experiments/analysis/figure_style.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <string_view>
#include <unistd.h>

#include <fmt/format.h>

#include "experiments/io/output_files.hpp"
#include "experiments/io/subprocess.hpp"

namespace mh::analysis {
namespace {

// What the figures of a (problem, dimension) plot: "error", or "best value"
// when no cell has a known optimum (e.g. the UAV path cost), never calling a
// cost an error.
std::string value_word(const std::vector<const ResultRecord*>& cells) {
    const bool errors = std::any_of(cells.begin(), cells.end(), [](const ResultRecord* r) { return r->optimum.has_value(); });
    return errors ? "error" : "best value";
}

// The lines shared by both kinds of figure: `yval`, the plotted value of a data
// value (shifted, and clipped at the floor of the log axis), the axis and the grid.
std::string script_head(const std::string& name, const std::string& what, const ValueAxis& axis) {
    return fmt::format(
        "# mhbench figure: {}\n"
        "# Regenerate from this directory: gnuplot {}.gp   (writes {}.png and {}.svg)\n"
        "reset  # (several scripts may run in one gnuplot)\n"
        "if (!exists(\"outbase\")) outbase = {}\n"
        "shift = {}  # plotted: value - shift (figure_style.hpp: choose_value_axis)\n"
        "floor = {}  # drawn at the floor when below it (log axis); missing values stay missing\n"
        "yval(y) = (y != y ? NaN : (y - shift > floor ? y - shift : floor))\n"
        "set logscale y\n"
        "set format y '10^{{%L}}'\n"
        "set datafile missing '?'\n"
        "set grid\n",
        what, name, name, name, gp_quote(name), gp_number(axis.shifted ? axis.shift : 0.0), gp_number(axis.floor));
}

// The y-axis label (what is plotted; short enough for the axis) and the
// title's second line, naming b when the distances to it are plotted.
std::string value_label(const std::string& what, const ValueAxis& axis) {
    return what + (axis.shifted ? " - b, log scale" : ", log scale");
}
std::string title_of(const std::string& first_line, const std::string& word, const ValueAxis& axis) {
    std::string t = gp_quote(first_line);
    if (axis.shifted) t += ".\"\\n\"." + gp_quote(fmt::format("b = {}, the lowest final {} of any run", axis.shift, word));
    return t;
}

std::vector<const ResultRecord*> cells_of(const Report& report, const std::string& problem, int dim) {
    std::vector<const ResultRecord*> out;
    for (const auto& alg : report.study.algorithms)
        if (const ResultRecord* r = report.find(alg, problem, dim)) out.push_back(r);
    return out;
}

// The algorithm's place in the study, so its style is the same in every figure.
int study_index(const Report& report, const std::string& label) {
    const auto& a = report.study.algorithms;
    return static_cast<int>(std::find(a.begin(), a.end(), label) - a.begin());
}

ValueAxis axis_of(const std::vector<const ResultRecord*>& cells) {
    std::vector<double> finals;
    for (const ResultRecord* r : cells)
        for (const auto& run : r->runs) finals.push_back(run.error);
    return choose_value_axis(finals);
}

std::string dat_number(double v) { return std::isfinite(v) ? gp_number(v) : "?"; }

// The curve of one cell: per checkpoint the centre and, for the median drawn
// from the runs' own traces, the quartiles (NaN when there is no band).
struct Curve {
    std::vector<double> centre, q1, q3;
};
std::optional<Curve> curve_of(const ResultRecord& r, ConvergenceCentre centre) {
    const Convergence& c = r.convergence;
    const std::size_t n = c.fes.size();
    if (n == 0) return std::nullopt;
    Curve out;
    out.q1.assign(n, std::numeric_limits<double>::quiet_NaN());
    out.q3 = out.q1;
    const bool traces = std::all_of(r.runs.begin(), r.runs.end(), [&](const RunRecord& run) { return run.trace.size() == n; });
    if (centre == ConvergenceCentre::median && traces) {
        for (std::size_t k = 0; k < n; ++k) {
            std::vector<double> at;
            for (const auto& run : r.runs) at.push_back(run.trace[k]);
            out.centre.push_back(quantile(at, 0.5));
            out.q1[k] = quantile(at, 0.25);
            out.q3[k] = quantile(at, 0.75);
        }
        return out;
    }
    // No traces (older reports): the report's median (or mean) line, without a band.
    out.centre = centre == ConvergenceCentre::median && c.median.size() == n ? c.median : c.mean;
    if (out.centre.size() != n) return std::nullopt;
    return out;
}

}  // namespace

std::string gp_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += '\'';
        out += c;
    }
    return out + "'";
}

std::string gp_number(double v) { return fmt::format("{:.17g}", v); }

std::string script_outputs(const std::string& plot, int width, int height, bool svg, bool repeat_plot) {
    std::string out = fmt::format("if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {{\n"
                                  "    set terminal pngcairo size {0},{1} font ',11'\n"
                                  "}} else {{\n"
                                  "    set terminal png size {0},{1}\n"
                                  "}}\n"
                                  "set output outbase.'.png'\n",
                                  width, height) +
                      plot;
    if (svg)
        out += fmt::format("set terminal svg size {},{} dynamic font ',11'\n"
                           "set output outbase.'.svg'\n"
                           "{}",
                           width, height, repeat_plot ? plot : std::string("replot\n"));
    return out + "set output\n";
}

std::string file_stem(const std::string& label) {
    std::string out;
    for (unsigned char c : label) out += (std::isalnum(c) || c == '.' || c == '-') ? static_cast<char>(c) : '_';
    return out.empty() ? "_" : out;
}

std::optional<FigureFiles> convergence_figure(const Report& report, const std::string& problem, int dim, ConvergenceCentre centre) {
    std::vector<const ResultRecord*> cells;
    std::vector<Curve> curves;
    for (const ResultRecord* r : cells_of(report, problem, dim))
        if (auto c = curve_of(*r, centre)) {
            cells.push_back(r);
            curves.push_back(std::move(*c));
        }
    if (cells.empty()) return std::nullopt;
    const std::string word = value_word(cells);
    const ValueAxis axis = axis_of(cells_of(report, problem, dim));
    const bool median = centre == ConvergenceCentre::median;
    const std::string stat = median ? "median" : "mean";
    FigureFiles f;
    f.name = fmt::format("convergence_{}_D{}", file_stem(problem), dim);
    f.data = fmt::format("# mhbench: {} best-so-far {} against function evaluations, {}, D = {}\n"
                         "# One block per algorithm (gnuplot index 0, 1, ...); columns: evaluations, {}, lower quartile, "
                         "upper quartile ('?': no band)\n",
                         stat, word, problem, dim, stat);
    std::string bands, lines;
    bool any_band = false;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const Convergence& c = cells[i]->convergence;
        const Curve& v = curves[i];
        const SeriesStyle st = series_style(study_index(report, cells[i]->algorithm));
        if (i > 0) f.data += "\n\n";
        f.data += fmt::format("# index {}: {}\n", i, cells[i]->algorithm);
        bool band = false;
        for (std::size_t k = 0; k < c.fes.size(); ++k) {
            f.data += fmt::format("{} {} {} {}\n", gp_number(c.fes[k]), dat_number(v.centre[k]), dat_number(v.q1[k]), dat_number(v.q3[k]));
            band = band || std::isfinite(v.q1[k]);
        }
        const std::string d = gp_quote(f.name + ".dat");
        if (band)
            bands += fmt::format("{} index {} using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '{}' fs transparent solid 0.12 "
                                 "noborder notitle, \\\n     ",
                                 d, i, st.colour);
        any_band = any_band || band;
        const std::size_t interval = std::max<std::size_t>(1, c.fes.size() / 8);
        lines += fmt::format("{}{} index {} using 1:(yval($2)) with linespoints lw 2 lc rgb '{}' dt {} pt {} ps 1.1 pi {} "
                             "title {} noenhanced",
                             i > 0 ? ", \\\n     " : "", d, i, st.colour, st.dash, st.point, interval,
                             gp_quote(cells[i]->algorithm));
    }
    const std::string plot = "plot " + bands + lines + "\n";
    const std::string what = fmt::format("{} {}{} over {} runs", stat, word, any_band ? " (band: inter-quartile range)" : "",
                                         report.study.runs > 0 ? std::to_string(report.study.runs) : std::string("the"));
    f.script = script_head(f.name, fmt::format("{} best-so-far {} against function evaluations, {}, D = {}", stat, word, problem, dim),
                           axis) +
               fmt::format("set title {} noenhanced\n", title_of(fmt::format("{} (D = {}): {}", problem, dim, what), word, axis)) +
               "set xlabel 'Function evaluations'\n" +
               fmt::format("set ylabel {} noenhanced\n",
                           gp_quote(value_label(fmt::format("{} best-so-far {}", median ? "Median" : "Mean", word), axis))) +
               "set key outside right top vertical samplen 4 spacing 1.1 noenhanced\n"
               "" +
               script_outputs(plot, 1100, 650);
    return f;
}

FigureFiles boxplot_figure(const Report& report, const std::string& problem, int dim) {
    const std::vector<const ResultRecord*> cells = cells_of(report, problem, dim);
    const std::string word = value_word(cells);
    const ValueAxis axis = axis_of(cells);
    FigureFiles f;
    f.name = fmt::format("boxplot_{}_D{}", file_stem(problem), dim);
    f.data = fmt::format("# mhbench: final {}s of every run, {}, D = {}; one column per algorithm, '?' = no run\n#", word, problem, dim);
    std::size_t rows = 0;
    for (const ResultRecord* r : cells) {
        f.data += ' ';
        f.data += file_stem(r->algorithm);
        rows = std::max(rows, r->runs.size());
    }
    f.data += "\n";
    for (std::size_t k = 0; k < rows; ++k) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (i > 0) f.data += ' ';
            f.data += k < cells[i]->runs.size() ? dat_number(cells[i]->runs[k].error) : "?";
        }
        f.data += "\n";
    }
    std::string tics = "set xtics (";
    for (std::size_t i = 0; i < cells.size(); ++i)
        tics += fmt::format("{}{} {}", i > 0 ? ", " : "", gp_quote(cells[i]->algorithm), i + 1);
    tics += ") rotate by -35 left noenhanced\n";
    std::size_t longest = 0;
    for (const ResultRecord* r : cells) longest = std::max(longest, r->algorithm.size());
    const std::size_t last = cells.empty() ? 0 : cells.back()->algorithm.size();
    std::string plot = "plot ";
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const SeriesStyle st = series_style(study_index(report, cells[i]->algorithm));
        plot += fmt::format("{}{} using ({}):(yval(column({}))) lc rgb '{}' dt {} lw 1.2", i > 0 ? ", \\\n     " : "",
                            gp_quote(f.name + ".dat"), i + 1, i + 1, st.colour, st.dash);
    }
    plot += "\n";
    f.script = script_head(f.name, fmt::format("box plots of the final {}s, {}, D = {}", word, problem, dim), axis) +
               fmt::format("set title {} noenhanced\n", title_of(fmt::format("{} (D = {}): final {}s of the runs", problem, dim, word), word, axis)) +
               fmt::format("set ylabel {} noenhanced\n", gp_quote(value_label("Final " + word, axis))) +
               "set style data boxplot\n"
               "set style boxplot outliers pointtype 7\n"
               "set pointsize 0.6\n"
               "set style fill solid 0.3 border -1\n"
               "set boxwidth 0.6\n" +
               fmt::format("set xrange [0.4:{}]\n", gp_number(static_cast<double>(cells.size()) + 0.6)) + tics +
               // room for the algorithm names, rotated by 35 degrees (in character widths and heights)
               fmt::format("set bmargin {}\nset rmargin {}\n", 3 + (longest + 3) / 4, 2 + (last * 7 + 9) / 10) +
               "unset key\n" + script_outputs(plot);
    return f;
}

std::optional<std::filesystem::path> find_program(const std::string& name) {
    if (name.find('/') != std::string::npos) {
        if (::access(name.c_str(), X_OK) == 0) return std::filesystem::path(name);
        return std::nullopt;
    }
    const char* path = std::getenv("PATH");
    if (path == nullptr) return std::nullopt;
    std::string_view rest(path);
    while (true) {
        const std::size_t colon = rest.find(':');
        const std::string dir(rest.substr(0, colon));
        const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
        if (colon == std::string_view::npos) break;
        rest.remove_prefix(colon + 1);
    }
    return std::nullopt;
}

FigureResult write_figures(const Report& report, const std::filesystem::path& dir, const FigureOptions& options) {
    std::vector<FigureFiles> figures;
    for (int dim : report.dims())
        for (const auto& p : report.problems_at(dim)) {
            if (auto c = convergence_figure(report, p, dim, options.convergence)) figures.push_back(std::move(*c));
            figures.push_back(boxplot_figure(report, p, dim));
        }
    return render_figures(figures, dir, options);
}

FigureResult render_figures(const std::vector<FigureFiles>& figures, const std::filesystem::path& dir,
                            const FigureOptions& options) {
    FigureResult result;
    for (const auto& f : figures) {
        write_file_atomic(dir / (f.name + ".dat"), f.data);
        write_file_atomic(dir / (f.name + ".gp"), f.script);
        result.data.push_back(dir / (f.name + ".dat"));
        result.scripts.push_back(dir / (f.name + ".gp"));
    }
    if (!options.run_gnuplot || figures.empty()) return result;

    const auto gnuplot = find_program(options.gnuplot);
    if (!gnuplot) {
        result.message = fmt::format("gnuplot not found (looked for \"{}\"{}): wrote the data and scripts to {} without images; "
                                     "install gnuplot (Debian: gnuplot-nox) and run `gnuplot NAME.gp` there",
                                     options.gnuplot, options.gnuplot.find('/') == std::string::npos ? " in PATH" : "",
                                     dir.string());
        return result;
    }
    result.gnuplot_found = true;
    // One gnuplot process for every figure; each writes under a temporary name first.
    std::vector<std::string> args;
    std::vector<std::string> temp_bases;
    for (const auto& f : figures) {
        temp_bases.push_back(temporary_path(dir / f.name).filename().string());
        args.push_back("-e");
        args.push_back(fmt::format("outbase={}", gp_quote(temp_bases.back())));
        args.push_back(f.name + ".gp");
    }
    const ProcessResult run = run_program(*gnuplot, args, dir);
    std::vector<std::string> missing;
    for (std::size_t i = 0; i < figures.size(); ++i) {
        for (const char* ext : {".png", ".svg"}) {
            if (!figures[i].svg && std::string_view(ext) == ".svg") continue;
            const std::filesystem::path tmp = dir / (temp_bases[i] + ext);
            const std::filesystem::path final_path = dir / (figures[i].name + ext);
            std::error_code ec;
            if (std::filesystem::exists(tmp, ec) && std::filesystem::file_size(tmp, ec) > 0) {
                rename_into_place(tmp, final_path);
                result.images.push_back(final_path);
            } else {
                std::filesystem::remove(tmp, ec);
                missing.push_back(figures[i].name + ext);
            }
        }
    }
    if (run.exit_code != 0 || !missing.empty()) {
        result.message = fmt::format("gnuplot ({}) exited with code {}; {} image(s) missing{}{}{}", gnuplot->string(), run.exit_code,
                                     missing.size(), missing.empty() ? "" : " (first: " + missing.front() + ")",
                                     run.error_output.empty() ? "" : "; gnuplot said: ", run.error_output);
        while (!result.message.empty() && result.message.back() == '\n') result.message.pop_back();
    }
    return result;
}

}  // namespace mh::analysis
