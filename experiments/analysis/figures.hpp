// Figures of a study through gnuplot: per (problem, dimension) the convergence
// curves of every algorithm (the median best-so-far error with its
// inter-quartile band, or the mean; log y, like the seed paper's Fig. 12) and
// box plots of the final errors; the y axis and the algorithms' styles come
// from figure_style.hpp. Each figure NAME comes as NAME.dat (the
// data), NAME.gp (the script) and, when gnuplot runs, NAME.png and NAME.svg.
// `cd DIR/figures && gnuplot NAME.gp` regenerates a figure.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/analysis/report_reader.hpp"

namespace mh::analysis {

// Errors below this are drawn at it on the log axis (the CEC convention treats
// errors below 1e-8 as zero).
inline constexpr double kPlotErrorFloor = 1e-8;

// The line of a convergence figure: the median over the runs with the band
// between the quartiles (the default), or the mean without a band
// (`mhbench report --convergence mean`).
enum class ConvergenceCentre { median, mean };

struct FigureOptions {
    std::string gnuplot = "gnuplot";  // program name (searched in PATH) or path
    bool run_gnuplot = true;          // false: write data and scripts only
    ConvergenceCentre convergence = ConvergenceCentre::median;
};

struct FigureResult {
    std::vector<std::filesystem::path> data, scripts, images;
    bool gnuplot_found = false;
    std::string message;  // what happened with gnuplot, for the user (empty when all went well)
};

// Writes the figures of `report` into `dir` (created if needed).
FigureResult write_figures(const Report& report, const std::filesystem::path& dir, const FigureOptions& options = {});

// The pieces, for tests. `name` is the file stem; scripts read NAME.dat and
// write OUTBASE.png and OUTBASE.svg, OUTBASE defaulting to NAME.
struct FigureFiles {
    std::string name, data, script;
    bool svg = true;  // the script writes NAME.svg too (false: PNG only, e.g. for big heat maps)
};
std::optional<FigureFiles> convergence_figure(const Report& report, const std::string& problem, int dim,
                                              ConvergenceCentre centre = ConvergenceCentre::median);
FigureFiles boxplot_figure(const Report& report, const std::string& problem, int dim);

// Writes NAME.dat and NAME.gp of every figure into `dir`, then (with
// options.run_gnuplot) runs one gnuplot process over all scripts, each writing
// its images under a temporary `outbase` that is renamed into place. Used by
// write_figures and by the UAV figures (experiments/uav/uav_figures.hpp).
FigureResult render_figures(const std::vector<FigureFiles>& figures, const std::filesystem::path& dir,
                            const FigureOptions& options = {});

// A gnuplot single-quoted string (a quote inside is doubled) and a number with 17 digits.
std::string gp_quote(const std::string& s);
std::string gp_number(double v);
// The end of a figure script: `plot` (the plot commands) drawn to outbase.png
// (pngcairo when available) and, with `svg`, replotted to outbase.svg
// (`repeat_plot`: the commands are repeated instead of `replot`, which a
// multiplot needs).
std::string script_outputs(const std::string& plot, int width = 1000, int height = 650, bool svg = true,
                           bool repeat_plot = false);

// A file-name-safe version of a label: letters, digits, '.', '-' kept; others become '_'.
std::string file_stem(const std::string& label);

// The program's path: `name` itself if it contains '/', else the first executable in PATH.
std::optional<std::filesystem::path> find_program(const std::string& name);

}  // namespace mh::analysis
