// `mhbench report DIR`: reads DIR/report.json and writes DIR/tables/*,
// DIR/statistics.json, DIR/figures/* and the comparisons the study asks for
// (its "published" field: DIR/NAME.md and DIR/NAME.json), every file
// atomically. `mhbench run` and `mhbench merge` call it once a study is complete.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/analysis/figures.hpp"

namespace mh::analysis {

struct ReportOptions {
    std::optional<std::string> baseline;              // default: the study's reference, else its first algorithm
    std::vector<std::string> formats{"md", "csv", "tex"};
    bool figures = true;
    bool comparisons = true;  // the study's "published" comparisons (DIR/NAME.md, .json)
    bool transposed = false;  // problems as rows (default: the paper's layout, algorithms as rows)
    double alpha = 0.05;
    FigureOptions figure_options;
};

struct ReportOutputs {
    std::string markdown;                      // the Markdown tables (mean, then std, per dimension)
    std::vector<std::filesystem::path> files;  // everything written
    std::string figure_message;                // from gnuplot, if anything went wrong
    int comparisons = 0;                       // published comparisons written
    std::vector<std::string> notes;            // comparisons skipped (table not found), for the user
};

// "md,csv,tex" -> {"md", "csv", "tex"}; throws std::invalid_argument naming an unknown format.
std::vector<std::string> parse_formats(const std::string& list);

ReportOutputs write_report_outputs(const std::filesystem::path& dir, const ReportOptions& options);

}  // namespace mh::analysis
