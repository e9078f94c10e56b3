// Result tables in the layout of the seed paper's Tables 2 (mean) and 3
// (standard deviation): one row per algorithm, one column per problem, the
// best three values of each column marked, arrows against the baseline, and
// (mean table) the Wilcoxon +/=/- counts and the Friedman mean rank.
// Rendered as Markdown, LaTeX and CSV. Conventions: docs/statistics.md.
#pragma once

#include <optional>
#include <span>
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
    int outside = 0;    // runs whose final best lies outside the box (marked with a dagger)
};

struct TableModel {
    TableStatistic statistic = TableStatistic::mean;
    int dim = 0;
    int runs = 0;
    double max_fes = 0;
    std::vector<std::pair<std::string, double>> own_max_fes;  // algorithms with their own budget (label, max_fes)
    int population = 0;
    std::vector<std::pair<std::string, int>> own_population;  // algorithms with their own population
    std::string seed;                                         // the study seed
    bool errors = true;      // false when no problem of the table has a known optimum: values are best values
    std::vector<int> digits;  // significant digits per problem (column)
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
// `digits`: significant digits of every value, or 0 (auto): per problem as
// many as it takes (4 to 10) to tell apart its values that differ
// (digits_to_distinguish), so that F9's 2.293e+02 everywhere shows where the
// algorithms really differ.
TableModel build_table(const Report& report, const StudyStatistics& stats, int dim, TableStatistic which, int digits = 0);

// transposed = false: the paper's layout (algorithms as rows, +/=/- and mean
// rank as the last columns); true: problems as rows, +/=/- and mean rank as
// the last rows.
std::string to_markdown(const TableModel& t, bool transposed = false);
// LaTeX: a booktabs table (\\usepackage{booktabs}) with \\label{label}
// (default "tab:mean-D10" / "tab:std-D10"), numbers as $1.23\\times10^{4}$.
std::string to_latex(const TableModel& t, bool transposed = false, const std::string& label = "");
// An HTML <table> (with <caption>, legend and the Friedman line after it),
// for report.html.
std::string to_html(const TableModel& t, bool transposed = false);
// Text for HTML: &, <, >, " escaped.
std::string html_text(const std::string& s);
// Text in a Markdown table cell, in LaTeX, in a CSV field (quoted when needed).
std::string markdown_text(const std::string& s);
std::string latex_text(const std::string& s);
std::string csv_field(const std::string& s);
// Long form, one line per (algorithm, problem) of `dim`: n, mean, std, median,
// mean_place and std_place (1st/2nd/3rd or empty), the Wilcoxon p and sign,
// the runs whose final best lies outside the box and the mean in-box best
// error (both empty when the runs did not record them).
std::string results_csv(const Report& report, const StudyStatistics& stats, int dim);
// One line per run of the report: algorithm, problem, dim, run, seed, best,
// error, evaluations (numbers with 17 significant digits: they read back exactly).
std::string runs_csv(const Report& report);
// One line per algorithm: +/=/- counts and the Friedman mean rank of `dim`, with the test's values.
std::string ranks_csv(const StudyStatistics& stats, const Report& report, int dim);

// Number formatting used by every table: 3 significant decimals in scientific notation.
std::string format_value(double v);
// `digits` significant digits in scientific notation ("1.2346e+04" for 5).
std::string format_value(double v, int digits);
// The same number for LaTeX math: "$1.2346\\times10^{4}$" ("$0$" for zero).
std::string latex_number(double v, int digits);
// The fewest significant digits, from `min_digits` to `max_digits`, at which
// the values of `values` that differ also differ in print (NaNs ignored).
int digits_to_distinguish(std::span<const double> values, int min_digits = 4, int max_digits = 10);
// "1st", "2nd", "3rd" or "" for other places.
std::string place_name(int place);

}  // namespace mh::analysis
