// Result tables in the layout of the seed paper's Tables 2 (mean) and 3
// (standard deviation): one row per algorithm, one column per problem, the
// best three values of each column marked, arrows against the baseline, and
// (mean table) the Wilcoxon +/=/- counts and the Friedman mean rank.
// Rendered as Markdown, LaTeX and CSV. Conventions: docs/statistics.md.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/analysis/report_reader.hpp"
#include "experiments/analysis/study_statistics.hpp"

namespace mh::analysis {

enum class TableStatistic { mean, std };

struct TableCell {
    bool present = false;
    double value = 0;
    int place = 0;      // competition rank in its column (1 = lowest; ties share a place); 0 when absent
    std::string arrow;  // "up", "down", "same", or "" (the baseline's own row, or no comparison)
};

struct TableModel {
    TableStatistic statistic = TableStatistic::mean;
    int dim = 0;
    int runs = 0;
    double max_fes = 0;
    std::vector<std::pair<std::string, double>> own_max_fes;  // algorithms with their own budget (label, max_fes)
    std::string baseline;
    double alpha = 0.05;
    std::vector<std::string> algorithms;        // rows
    std::vector<std::string> problems;          // columns
    std::vector<std::vector<TableCell>> cells;  // [algorithm][problem]
    // Mean table only: "+/=/-" per algorithm ("" for the baseline) and the Friedman mean ranks.
    std::vector<std::string> sign_counts;
    std::vector<double> mean_ranks;  // empty when the Friedman test was not possible
    std::optional<FriedmanEntry> friedman;  // a copy: the model outlives the statistics it came from
};

// Mean table arrows: the Wilcoxon sign of the algorithm against the baseline
// (up = significantly lower errors). Std table arrows: the standard deviation
// compared with the baseline's (up = smaller), as in the paper's Table 3.
TableModel build_table(const Report& report, const StudyStatistics& stats, int dim, TableStatistic which);

// transposed = false: the paper's layout (algorithms as rows, +/=/- and mean
// rank as the last columns); true: problems as rows, +/=/- and mean rank as
// the last rows.
std::string to_markdown(const TableModel& t, bool transposed = false);
std::string to_latex(const TableModel& t, bool transposed = false);
// Long form, one line per (algorithm, problem) of `dim`: n, mean, std, median,
// mean_place and std_place (1st/2nd/3rd or empty), the Wilcoxon p and sign.
std::string results_csv(const Report& report, const StudyStatistics& stats, int dim);
// One line per algorithm: +/=/- counts and the Friedman mean rank of `dim`, with the test's values.
std::string ranks_csv(const StudyStatistics& stats, const Report& report, int dim);

// Number formatting used by every table: 3 significant decimals in scientific notation.
std::string format_value(double v);
// "1st", "2nd", "3rd" or "" for other places.
std::string place_name(int place);

}  // namespace mh::analysis
