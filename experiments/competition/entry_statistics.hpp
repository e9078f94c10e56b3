// The summary statistics of spec 1.8 for one competition entry (report only,
// not scored): per (F, D) the best, worst, median, mean and standard deviation
// (divisor n - 1) of the 30 thresholded final errors (<= 1e-8 is 0), the
// successes (final error 0) and the mean FEterm of those runs, and, when the
// run log recorded it, where the best points lie (runs whose best point is
// outside the box, the best in-box error). `mhbench export
// cec2022-competition` writes them as <entry>.statistics.md / .csv.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "experiments/competition/result_files.hpp"

namespace mh::competition {

struct CellStatistics {
    int function = 0, dim = 0;
    double best = 0, worst = 0, median = 0, mean = 0, sd = 0;  // sd: divisor n - 1
    int successes = 0;
    double mean_feterm = std::numeric_limits<double>::quiet_NaN();  // NaN: no success
    // Out-of-box facts (nullopt / NaN when not recorded): runs whose best point
    // lies outside the box; the best thresholded in-box error over the runs.
    std::optional<int> best_outside_box;
    double best_in_box_error = std::numeric_limits<double>::quiet_NaN();
};

// One cell from its scoring input (errors thresholded, counts = FEterm or
// maxFES). `in_box_error`: the runs' best in-box errors (empty: not recorded;
// NaN entries: no in-box point), `outside`: runs whose best lies outside.
CellStatistics cell_statistics(int function, int dim, const CellData& cell, std::optional<int> outside = std::nullopt,
                               const std::vector<double>& in_box_error = {});

std::string statistics_markdown(const std::string& entry, const std::string& source,
                                const std::vector<CellStatistics>& cells);
std::string statistics_csv(const std::vector<CellStatistics>& cells);

}  // namespace mh::competition
