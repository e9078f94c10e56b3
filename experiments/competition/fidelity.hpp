// Fidelity of a reimplemented CEC 2022 entry (issue 13): per (F, D), our new
// entry against the submitted entry it reimplements: mean thresholded final
// errors, successes, the two-sided Wilcoxon rank-sum p of the harness's
// statistics (experiments/analysis/statistics.hpp) at alpha, and the pairwise score
// S_F(ours, theirs) (450 = indistinguishable by the competition's rule).
// Our errors are compared rounded to the submitted entry's printed digits
// (spec 7.10: the digits decide ties), and each of ours is placed in the
// 13-entry board instead of its original (issue 13: the same rank?).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/competition/leaderboard.hpp"

namespace mh::competition {

struct FidelityCell {
    int function = 0, dim = 0;
    double mean_ours = 0, mean_theirs = 0;
    int successes_ours = 0, successes_theirs = 0;
    double p = 1;
    std::string sign;  // "+" ours lower, "-" ours higher (p < alpha), "=" otherwise
    double score = 0;          // S_F(ours, theirs), ours rounded to their digits
    double score_written = 0;  // S_F(ours, theirs) as our files print it
};

struct Fidelity {
    std::string ours, theirs;
    double alpha = 0.01;
    std::optional<int> digits;        // their printed digits (nullopt: ours as written)
    std::string written_format;       // our files' number format
    std::vector<FidelityCell> cells;  // D = 10 F1..F12, then D = 20
    // The 13-entry board (scoring correct) with ours in place of theirs:
    // ours rounded to their digits, ours as written, and theirs (the 13
    // submitted alone). Only when both dimensions are scored.
    int rank_replaced = 0, rank_replaced_written = 0, rank_original = 0;
};

// One per new entry that maps to a submitted entry (Entry::maps_to).
std::vector<Fidelity> fidelity(const Leaderboard& lb, double alpha = 0.01);
std::string fidelity_markdown(const std::vector<Fidelity>& f);
nlohmann::json fidelity_json(const std::vector<Fidelity>& f);

}  // namespace mh::competition
