// `mhbench compare-published`: every (algorithm, function) cell of a published
// table against our study: our mean and std next to the published ones,
// Welch's two-sided t-test (our n from the report, the table's n), and a
// verdict at alpha. Definitions: docs/statistics.md.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "experiments/analysis/published_table.hpp"
#include "experiments/analysis/report_reader.hpp"
#include "experiments/analysis/statistics.hpp"

namespace mh::analysis {

struct CellComparison {
    std::string function, published_algorithm, our_algorithm;
    bool have_ours = false;  // false: not in our report (no test)
    double our_mean = 0, our_std = 0;
    std::size_t our_n = 0;
    double published_mean = 0, published_std = 0;
    std::size_t published_n = 0;
    stats::WelchResult welch;
    bool within_rounding = false;  // |difference| <= half the published mean's last digit
    bool consistent = false;       // p >= alpha, or within_rounding
    std::string note;              // e.g. our optimum differs from the table's bias
};

struct Comparison {
    std::string report_source, table_source;
    int dim = 0;
    double alpha = 0.01;
    std::string values;  // "objective" (the table has a bias) or "error"
    double mean_rounding = 0;
    std::vector<CellComparison> cells;  // by function (table order), then algorithm (our study order, then the rest)
    int consistent = 0, inconsistent = 0, missing = 0;
};

Comparison compare_with_published(const Report& report, const PublishedTable& table,
                                  const std::map<std::string, std::string>& ours_to_theirs, double alpha);

std::string comparison_markdown(const Comparison& c);
nlohmann::json comparison_json(const Comparison& c);

struct ComparisonOutputs {
    std::string markdown;
    std::filesystem::path markdown_file, json_file;
};
// Reads DIR/report.json and the table, compares, writes DIR/NAME.md and DIR/NAME.json.
ComparisonOutputs write_comparison(const std::filesystem::path& dir, const std::filesystem::path& table_file,
                                   const std::string& map_text, double alpha, const std::string& name = "comparison");

// Where a study's published table is: the path as given (relative to the
// working directory), else, if MHBENCH_SHARED is set, the file of the same
// name under $MHBENCH_SHARED/paper/. Empty when neither exists.
std::optional<std::filesystem::path> locate_published_table(const std::string& given);

}  // namespace mh::analysis
