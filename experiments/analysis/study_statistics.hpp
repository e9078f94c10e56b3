// The statistics of a study report: the Wilcoxon rank-sum test of every
// algorithm against the baseline on every (problem, dimension), the +/=/-
// counts, and the Friedman test over the problems of each dimension. Written
// to DIR/statistics.json by `mhbench report`. Definitions: docs/statistics.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "experiments/analysis/report_reader.hpp"
#include "experiments/analysis/statistics.hpp"

namespace mh::analysis {

// One algorithm against the baseline on one problem and dimension (final errors).
struct WilcoxonCell {
    std::string algorithm, problem;
    int dim = 0;
    stats::RankSumResult test;  // algorithm's errors as the first sample
    stats::Sign sign = stats::Sign::equal;  // better: the algorithm has significantly lower errors than the baseline
    double median = 0, baseline_median = 0;
};

struct SignCounts {
    std::string algorithm;
    int dim = 0;
    int better = 0, equal = 0, worse = 0;  // over the problems of `dim`
};

// Friedman test over the problems (blocks) of one dimension, algorithms as
// treatments, on the mean errors. `note` explains a skipped test.
struct FriedmanEntry {
    int dim = 0;
    std::vector<std::string> algorithms, problems;
    std::optional<stats::FriedmanResult> result;
    std::string note;
};

struct StudyStatistics {
    std::string baseline;
    double alpha = 0.05;
    std::vector<WilcoxonCell> wilcoxon;
    std::vector<SignCounts> counts;
    std::vector<FriedmanEntry> friedman;

    const WilcoxonCell* find(const std::string& algorithm, const std::string& problem, int dim) const;
    const SignCounts* counts_for(const std::string& algorithm, int dim) const;
    const FriedmanEntry* friedman_at(int dim) const;
};

// The requested label if given (must be an algorithm of the study), else the
// study's reference, else the first algorithm.
std::string choose_baseline(const Report& report, const std::optional<std::string>& requested);

StudyStatistics compute_statistics(const Report& report, const std::string& baseline, double alpha = 0.05);

nlohmann::json to_json(const StudyStatistics& s, const Report& report);

}  // namespace mh::analysis
