// The CEC 2022 leaderboard (spec section 5): the 13 submitted entries from
// final_errors.json plus new entries read back from their per-run files and
// side-cars, scored together (the full matrix is recomputed: scores are
// relative), with V_D against the submitted entries and the solo placement.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/competition/result_files.hpp"
#include "experiments/competition/scoring.hpp"

namespace mh::competition {

enum class EntryKind { submitted, added };

struct Entry {
    std::string name;
    EntryKind kind = EntryKind::submitted;
    std::string paper_id;       // submitted entries
    std::string registry_name;  // new entries: the registered optimizer (from the side-car)
    std::string maps_to;        // new entries: the submitted entry it reimplements, if any
    std::string protocol;       // new entries: what the side-car says, in one line
    std::vector<std::string> flags;
    std::optional<int> official_rank;             // submitted
    std::optional<double> official_total[2];      // submitted: ranking_official.json totals
    std::vector<std::vector<CellData>> cells;     // [2][12]
    // New entries: the raw files (rows 1-16 for the convergence figures).
    std::vector<std::vector<ResultMatrix>> files;  // [2][12] or empty
    // Per (d, f): runs whose best point lay outside the box (side-car field
    // "best_outside_box"; absent: unknown).
    std::optional<std::vector<std::vector<int>>> best_outside_box;
};

// The 13 submitted entries in the organizers' order (spec 4.1), from DIR's
// final_errors.json and ranking_official.json (official totals and ranks).
std::vector<Entry> load_submitted(const std::filesystem::path& dir);

struct NewEntryOptions {
    bool allow_other_seeds = false;    // --allow-other-seeds
    bool allow_unverified = false;     // folders without a side-car
    std::vector<int> dims{10, 20};
};

// The new entries of a folder: one per side-car `<entry>.cec2022.json` (or,
// with allow_unverified and no side-car, one per entry name of the files).
// Reads the 24 files back (spec 5.1) and applies every refusal of spec 5.1
// (std::runtime_error naming the entry, function, dimension and value).
std::vector<Entry> load_new_entries(const std::filesystem::path& dir, const NewEntryOptions& options);

struct Leaderboard {
    ScoringMode mode = ScoringMode::correct;
    std::vector<int> dims;              // {10, 20}, or one of them
    std::string source;                 // the submitted data's folder
    std::vector<Entry> entries;         // submitted first (organizers' order), then the new ones
    DimensionScores scores[2];          // per dimension index (empty if not in dims)
    std::vector<double> total_d[2];     // T_D per entry
    std::vector<double> total;          // final score (sum over dims)
    std::vector<int> rank, rank_d[2];
    // Per entry (new only; NaN / 0 for submitted): V_D and the solo placement.
    std::vector<double> vs_submitted[2];
    std::vector<int> solo_rank;
    // function_score[d][entry][f] = sum_B S_F(entry, B); function_rank likewise.
    std::vector<std::vector<double>> function_score[2];
    std::vector<std::vector<int>> function_rank[2];
    std::vector<std::string> footnotes;
    std::size_t submitted_count() const;
};

// Scores the entries (refusals: organizers2022 with new entries or not the 13
// in order; duplicate names). Throws std::invalid_argument.
Leaderboard build_leaderboard(std::vector<Entry> entries, ScoringMode mode, std::vector<int> dims,
                              std::string source);

// S_F(a, b) in points.
double function_points(const Leaderboard& lb, int d, std::size_t a, std::size_t b, int f);

}  // namespace mh::competition
