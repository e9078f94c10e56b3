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
    std::string number_format;  // new entries: the files' format (side-car), e.g. "%16.7e"
    std::vector<std::string> flags;
    std::optional<int> official_rank;             // submitted
    std::optional<double> official_total[2];      // submitted: ranking_official.json totals
    std::vector<std::vector<CellData>> cells;     // [2][12]
    // New entries: the raw files (rows 1-16 for the convergence figures).
    std::vector<std::vector<ResultMatrix>> files;  // [2][12] or empty
    // Per (d, f): runs whose best point lay outside the box (side-car field
    // "best_outside_box"; absent: unknown).
    std::optional<std::vector<std::vector<int>>> best_outside_box;
    // Per (d, f, run): the best in-box error (side-car "in_box_error"; NaN: no
    // point in the box). Present exactly when best_outside_box is.
    std::optional<std::vector<std::vector<std::vector<double>>>> in_box_error;
};

// A cell of a new entry whose result relies on points outside the box: some
// run's final best point lies outside [-100, 100]^D and the best of its
// in-box points is worse than that (at the precision of the entry's files;
// issue 13, section 3).
struct OutOfBoxCell {
    std::string entry;
    int function = 0, dim = 0;
    int runs_outside = 0;          // runs whose final best point lies outside
    int runs_relying = 0;          // of those, runs whose best in-box error is worse than their final error
    double mean_error = 0;         // the scored (thresholded) final errors
    double best_in_box_error = 0;  // the best thresholded in-box error over the 30 runs (NaN: none)
};
// A submitted cell with final errors below the best in-box error any new
// entry found there (a value below the in-box floor needs points outside it).
// "Below" is judged at the submitted value's printed precision: the in-box
// value is rounded to the fewest significant digits that reproduce the
// submitted value (229.284 is not below 229.28438).
struct BelowInBoxCell {
    std::string entry;  // the submitted entry
    int function = 0, dim = 0;
    int runs_below = 0;
    double best_in_box_error = 0;  // the best in-box error we know
    std::string found_by;          // the new entry that found it
    double best_submitted = 0;     // the submitted entry's best final error there
};

// The fewest significant digits (1..17) that print v back as v.
int shortest_digits(double v);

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
    std::vector<OutOfBoxCell> out_of_box;      // new entries' cells that rely on out-of-box points
    std::vector<BelowInBoxCell> below_in_box;  // submitted cells below the best in-box error we know
    std::size_t submitted_count() const;
};

// Scores the entries (refusals: organizers2022 with new entries or not the 13
// in order; duplicate names). Throws std::invalid_argument.
Leaderboard build_leaderboard(std::vector<Entry> entries, ScoringMode mode, std::vector<int> dims,
                              std::string source);

// --fix-mtt-fe (spec 4.5): MTT_SHADE's run with 0 evaluations (D = 10, F7,
// run 21; the organizers' clip of a count equal to maxFES) gets 200,000.
// Throws std::runtime_error if the entry or that value is not there.
void fix_mtt_fe(std::vector<Entry>& entries);

// --replace OURS=THEIRS: the 13-entry board with the new entry `ours` in place
// of the submitted `theirs` (the other new entries left out), in the
// organizers' order. Throws std::invalid_argument naming what is missing.
std::vector<Entry> replace_entry(const std::vector<Entry>& entries, const std::string& ours, const std::string& theirs);

// S_F(a, b) in points.
double function_points(const Leaderboard& lb, int d, std::size_t a, std::size_t b, int f);

}  // namespace mh::competition
