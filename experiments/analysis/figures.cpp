// Figures through gnuplot (see figures.hpp).
#include "experiments/analysis/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string_view>
#include <unistd.h>

#include <fmt/format.h>

#include "experiments/io/output_files.hpp"
#include "experiments/io/subprocess.hpp"

namespace mh::analysis {
namespace {

// Lines shared by both kinds of figure: the clip function and the PNG terminal.
std::string script_head(const std::string& name, const std::string& what) {
    return fmt::format(
        "# mhbench figure: {}\n"
        "# Regenerate from this directory: gnuplot {}.gp   (writes {}.png and {}.svg)\n"
        "reset  # (several scripts may run in one gnuplot)\n"
        "if (!exists(\"outbase\")) outbase = {}\n"
        "floor = {}  # errors below this are drawn at it (log axis); missing values stay missing\n"
        "clip(y) = (y != y ? NaN : (y > floor ? y : floor))\n"
        "set datafile missing '?'\n"
        "set logscale y\n"
        "set format y '10^{{%L}}'\n"
        "set grid\n",
        what, name, name, name, gp_quote(name), gp_number(kPlotErrorFloor));
}

std::vector<const ResultRecord*> cells_of(const Report& report, const std::string& problem, int dim) {
    std::vector<const ResultRecord*> out;
    for (const auto& alg : report.study.algorithms)
        if (const ResultRecord* r = report.find(alg, problem, dim)) out.push_back(r);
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

std::optional<FigureFiles> convergence_figure(const Report& report, const std::string& problem, int dim) {
    std::vector<const ResultRecord*> cells;
    for (const ResultRecord* r : cells_of(report, problem, dim))
        if (!r->convergence.fes.empty() && r->convergence.mean.size() == r->convergence.fes.size()) cells.push_back(r);
    if (cells.empty()) return std::nullopt;
    FigureFiles f;
    f.name = fmt::format("convergence_{}_D{}", file_stem(problem), dim);
    f.data = fmt::format("# mhbench: mean best-so-far error against function evaluations, {}, D = {}\n"
                         "# One block per algorithm (gnuplot index 0, 1, ...); columns: evaluations, mean error\n",
                         problem, dim);
    std::string plot = "plot ";
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const Convergence& c = cells[i]->convergence;
        if (i > 0) f.data += "\n\n";
        f.data += fmt::format("# index {}: {}\n", i, cells[i]->algorithm);
        for (std::size_t k = 0; k < c.fes.size(); ++k) f.data += fmt::format("{} {}\n", gp_number(c.fes[k]), gp_number(c.mean[k]));
        const std::size_t interval = std::max<std::size_t>(1, c.fes.size() / 10);
        plot += fmt::format("{}{} index {} using 1:(clip($2)) with linespoints lw 2 pt {} dt {} pi {} title {} noenhanced",
                            i > 0 ? ", \\\n     " : "", gp_quote(f.name + ".dat"), i, i % 13 + 1, i / 8 + 1, interval,
                            gp_quote(cells[i]->algorithm));
    }
    plot += "\n";
    f.script = script_head(f.name, fmt::format("mean error against function evaluations, {}, D = {}", problem, dim)) +
               fmt::format("set title {} noenhanced\n", gp_quote(fmt::format("{} (D = {}): mean error over the runs", problem, dim))) +
               "set xlabel 'Function evaluations'\n"
               "set ylabel 'Mean error'\n"
               "set key outside right top vertical\n" +
               script_outputs(plot);
    return f;
}

FigureFiles boxplot_figure(const Report& report, const std::string& problem, int dim) {
    const std::vector<const ResultRecord*> cells = cells_of(report, problem, dim);
    FigureFiles f;
    f.name = fmt::format("boxplot_{}_D{}", file_stem(problem), dim);
    f.data = fmt::format("# mhbench: final errors of every run, {}, D = {}; one column per algorithm, '?' = no run\n#", problem, dim);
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
            f.data += k < cells[i]->runs.size() ? gp_number(cells[i]->runs[k].error) : "?";
        }
        f.data += "\n";
    }
    std::string tics = "set xtics (";
    for (std::size_t i = 0; i < cells.size(); ++i)
        tics += fmt::format("{}{} {}", i > 0 ? ", " : "", gp_quote(cells[i]->algorithm), i + 1);
    tics += ") rotate by -30 noenhanced\n";
    const std::string plot = fmt::format("plot for [i=1:{}] {} using (i):(clip(column(i))) lc i\n", cells.size(), gp_quote(f.name + ".dat"));
    f.script = script_head(f.name, fmt::format("box plots of the final errors, {}, D = {}", problem, dim)) +
               fmt::format("set title {} noenhanced\n", gp_quote(fmt::format("{} (D = {}): final errors of the runs", problem, dim))) +
               "set ylabel 'Final error'\n"
               "set style data boxplot\n"
               "set style boxplot outliers pointtype 7\n"
               "set pointsize 0.6\n"
               "set style fill solid 0.3 border -1\n"
               "set boxwidth 0.6\n" +
               fmt::format("set xrange [0.4:{}]\n", gp_number(static_cast<double>(cells.size()) + 0.6)) + tics +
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
            if (auto c = convergence_figure(report, p, dim)) figures.push_back(std::move(*c));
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
