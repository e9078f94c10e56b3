// The CEC 2022 ranking score (spec sections 3-4): every run of A against every
// run of B on one function (error first, then evaluations, ties half a point
// each), summed over the 12 functions per dimension; totals are row sums. Two
// modes: `correct` (the rule) and `organizers2022` (the official table,
// reproducing the variable-name collision of ranking.m, spec 4.1-4.4).
// Scores are kept exactly as counts of half points.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/competition/result_files.hpp"

namespace mh::competition {

enum class ScoringMode { correct, organizers2022 };
ScoringMode parse_scoring_mode(std::string_view text);  // throws std::invalid_argument naming the choices
std::string_view to_string(ScoringMode mode);

// Half points of A in the n_A x n_B comparisons of spec 3.2 (S_F(A, B) = result / 2).
std::int64_t pair_half_points(const CellData& a, const CellData& b);

// One entry's scoring input: cells[d][f] for d = 0 (D = 10), 1 (D = 20), f = 0..11.
struct ScoringInput {
    std::string name;
    std::vector<std::vector<CellData>> cells;  // [2][12]; a dimension not scored may be empty
};

// Per dimension: half[a][b][f] = 2 S_F(a, b) (correct rule; diagonal 0), and
// the matrix of S_D(a, b) in half points, per the mode.
struct DimensionScores {
    std::vector<std::vector<std::vector<std::int64_t>>> half;  // [N][N][12]
    std::vector<std::vector<std::int64_t>> matrix;             // [N][N], half points
    std::vector<std::int64_t> total;                           // row sums, half points
};

// Scores of dimension index d (0 or 1) for the entries in their order. The
// organizers2022 mode fills the matrix through the name map of spec 4.4 and
// needs the 13 submitted entries in the organizers' order (the caller checks).
DimensionScores score_dimension(const std::vector<ScoringInput>& entries, int d, ScoringMode mode);

// Competition ranking of `values` (largest first): equal values share the
// better rank (1, 2, 2, 4).
std::vector<int> competition_ranks(const std::vector<double>& values);

}  // namespace mh::competition
