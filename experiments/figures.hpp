// Figures of a study through gnuplot: per (problem, dimension) the mean-error
// convergence curves of every algorithm (log y, like the seed paper's Fig. 12)
// and box plots of the final errors. Each figure NAME comes as NAME.dat (the
// data), NAME.gp (the script) and, when gnuplot runs, NAME.png and NAME.svg.
// `cd DIR/figures && gnuplot NAME.gp` regenerates a figure.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/report_reader.hpp"

namespace mh::analysis {

// Errors below this are drawn at it on the log axis (the CEC convention treats
// errors below 1e-8 as zero).
inline constexpr double kPlotErrorFloor = 1e-8;

struct FigureOptions {
    std::string gnuplot = "gnuplot";  // program name (searched in PATH) or path
    bool run_gnuplot = true;          // false: write data and scripts only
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
};
std::optional<FigureFiles> convergence_figure(const Report& report, const std::string& problem, int dim);
FigureFiles boxplot_figure(const Report& report, const std::string& problem, int dim);

// A file-name-safe version of a label: letters, digits, '.', '-' kept; others become '_'.
std::string file_stem(const std::string& label);

// The program's path: `name` itself if it contains '/', else the first executable in PATH.
std::optional<std::filesystem::path> find_program(const std::string& name);

}  // namespace mh::analysis
