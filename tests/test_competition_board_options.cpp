// Options of the CEC 2022 leaderboard beyond the organizers' rule: the data
// fix of spec 4.5 (--fix-mtt-fe), an entry placed instead of a submitted one
// (--replace), the out-of-box flags and notes (issue 13, section 3), the
// fidelity at the submitted entry's printed digits (spec 7.10), and the
// summary statistics of spec 1.8.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "experiments/competition/entry_statistics.hpp"
#include "experiments/competition/fidelity.hpp"
#include "experiments/competition/leaderboard.hpp"
#include "experiments/competition/leaderboard_output.hpp"
#include "experiments/competition/sidecar.hpp"
#include "experiments/study/competition_protocol.hpp"
#include "tests/support/test_problems.hpp"

namespace {

namespace fs = std::filesystem;
namespace c = mh::competition;

fs::path data_dir() { return fs::path(mh::test::shared_dir()) / "cec2022_competition"; }

const std::vector<c::Entry>& submitted() {
    static const auto e = c::load_submitted(data_dir());
    return e;
}
std::size_t index_of(const c::Leaderboard& lb, const std::string& name) {
    for (std::size_t i = 0; i < lb.entries.size(); ++i)
        if (lb.entries[i].name == name) return i;
    throw std::out_of_range(name);
}
c::Entry copy_of(const std::string& submitted_name, const std::string& name) {
    for (auto e : submitted())
        if (e.name == submitted_name) {
            e.name = name;
            e.kind = c::EntryKind::added;
            e.paper_id.clear();
            e.official_rank.reset();
            e.number_format = "%16.7e";
            return e;
        }
    throw std::out_of_range(submitted_name);
}
bool has_footnote(const c::Leaderboard& lb, const std::string& start) {
    for (const auto& f : lb.footnotes)
        if (f.starts_with(start)) return true;
    return false;
}

TEST(CompetitionBoardOptions, FixMttFeReproducesSpec45) {
    const auto base = c::build_leaderboard(submitted(), c::ScoringMode::correct, {10, 20}, "data");
    EXPECT_TRUE(has_footnote(base, "MTT_SHADE, D = 10, F7, run 21 entered the organizers' data with 0 evaluations"));
    EXPECT_FALSE(has_footnote(base, "--fix-mtt-fe"));
    auto entries = submitted();
    c::fix_mtt_fe(entries);
    EXPECT_EQ(entries[5].cells[0][6].fes[20], 200000.0);
    const auto fixed = c::build_leaderboard(entries, c::ScoringMode::correct, {10, 20}, "data");
    EXPECT_TRUE(has_footnote(fixed, "--fix-mtt-fe: MTT_SHADE, D = 10, F7, run 21 is scored with 200,000 evaluations"));
    EXPECT_FALSE(has_footnote(fixed, "MTT_SHADE, D = 10, F7, run 21 entered"));
    // Spec 4.5: the change of every D = 10 total; D = 20 unchanged; no rank changes.
    const std::vector<std::pair<std::string, double>> delta{
        {"Co-PPSO", 0},    {"EA4eigN100_10", 15.5}, {"IMPML-SHADE", 0},      {"IUMOEAII", 30}, {"jSObinexpEig", 15},
        {"MTT_SHADE", -207.5}, {"NL-SHADE-LBC", 30}, {"NL-SHADE-RSP-MID", 30}, {"OMCSOMA", 28}, {"S_LSHADE_DP", 30},
        {"SPHH_Ensemble", 0}, {"ZOCMAES", 2},        {"NLSOMACLP", 27}};
    for (const auto& [name, d] : delta) {
        const auto i = index_of(fixed, name);
        EXPECT_EQ(fixed.total_d[0][i], base.total_d[0][i] + d) << name;
        EXPECT_EQ(fixed.total_d[1][i], base.total_d[1][i]) << name;
        EXPECT_EQ(fixed.rank[i], *fixed.entries[i].official_rank) << name;
    }
    EXPECT_EQ(fixed.total_d[0][index_of(fixed, "MTT_SHADE")], 71653.0);
    EXPECT_EQ(fixed.total[index_of(fixed, "MTT_SHADE")], 140911.5);
    EXPECT_EQ(fixed.rank[index_of(fixed, "MTT_SHADE")], 6);
    EXPECT_EQ(fixed.total[index_of(fixed, "jSObinexpEig")], 142784.0);
    EXPECT_EQ(fixed.total[index_of(fixed, "IUMOEAII")], 139559.5);
    // Twice is an error: the value is no longer the anomaly.
    EXPECT_THROW(c::fix_mtt_fe(entries), std::runtime_error);
}

TEST(CompetitionBoardOptions, ReplaceGivesThe13EntryBoard) {
    auto entries = submitted();
    entries.push_back(copy_of("NL-SHADE-LBC", "LBC-copy"));
    entries.push_back(copy_of("EA4eigN100_10", "EA-copy"));
    const auto board = c::replace_entry(entries, "LBC-copy", "NL-SHADE-LBC");
    ASSERT_EQ(board.size(), 13u);
    EXPECT_EQ(board[6].name, "LBC-copy");  // the original's place in the organizers' order
    const auto lb = c::build_leaderboard(board, c::ScoringMode::correct, {10, 20}, "data");
    const auto base = c::build_leaderboard(submitted(), c::ScoringMode::correct, {10, 20}, "data");
    const auto x = index_of(lb, "LBC-copy");
    EXPECT_EQ(lb.total_d[0][x], 95230.5);
    EXPECT_EQ(lb.total_d[1][x], 86685.0);
    EXPECT_EQ(lb.rank[x], 2);
    EXPECT_EQ(lb.solo_rank[x], 2);
    for (std::size_t i = 0; i < lb.entries.size(); ++i) {
        if (i == x) continue;
        EXPECT_EQ(lb.total[i], base.total[index_of(base, lb.entries[i].name)]) << lb.entries[i].name;
    }
    EXPECT_THROW(c::replace_entry(entries, "Nobody", "NL-SHADE-LBC"), std::invalid_argument);
    EXPECT_THROW(c::replace_entry(entries, "LBC-copy", "EA-copy"), std::invalid_argument);
}

TEST(CompetitionBoardOptions, OutOfBoxCellsAreFlaggedAndSubmittedCellsBelowTheInBoxBestNoted) {
    EXPECT_EQ(c::shortest_digits(229.284), 6);
    EXPECT_EQ(c::shortest_digits(185.5017), 7);
    EXPECT_EQ(c::shortest_digits(0.0), 1);
    // A synthetic entry: LBC's data, except F9 at D = 10, where all 30 runs
    // end outside the box at 185.5017 and their best in-box error is 229.28438,
    // and F1 at D = 10, where run 4's best lies outside but its in-box best is
    // as good (not relying on it).
    auto out = copy_of("NL-SHADE-LBC", "Out");
    out.best_outside_box = std::vector<std::vector<int>>(2, std::vector<int>(12, 0));
    out.in_box_error = std::vector<std::vector<std::vector<double>>>(2);
    for (std::size_t d = 0; d < 2; ++d)
        for (std::size_t f = 0; f < 12; ++f) (*out.in_box_error)[d].push_back(out.cells[d][f].error);
    for (auto& v : out.cells[0][8].error) v = 185.5017;
    (*out.in_box_error)[0][8].assign(30, 229.28438);
    (*out.best_outside_box)[0][8] = 30;
    (*out.best_outside_box)[0][0] = 1;
    auto entries = submitted();
    entries.push_back(out);
    entries.push_back(copy_of("S_LSHADE_DP", "NoInBox"));  // no in-box data
    const auto lb = c::build_leaderboard(entries, c::ScoringMode::correct, {10, 20}, "data");
    ASSERT_EQ(lb.out_of_box.size(), 2u);
    EXPECT_EQ(lb.out_of_box[0].function, 1);
    EXPECT_EQ(lb.out_of_box[0].runs_outside, 1);
    EXPECT_EQ(lb.out_of_box[0].runs_relying, 0);
    EXPECT_EQ(lb.out_of_box[1].function, 9);
    EXPECT_EQ(lb.out_of_box[1].dim, 10);
    EXPECT_EQ(lb.out_of_box[1].runs_relying, 30);
    EXPECT_EQ(lb.out_of_box[1].best_in_box_error, 229.28438);
    const auto& flags = lb.entries[index_of(lb, "Out")].flags;
    ASSERT_EQ(flags.size(), 1u);
    EXPECT_EQ(flags[0], "F9 D=10: relies on points outside the box in 30 of 30 runs (mean error 185.502; best in-box 229.284)");
    EXPECT_TRUE(lb.entries[index_of(lb, "NoInBox")].flags.empty());
    // F9 at D = 10: EA4eig's 185.5017 lies below the in-box 229.28438;
    // NL-SHADE-LBC's 229.284 (6 digits) does not: rounded to 6 digits the
    // in-box value is 229.284 too.
    const c::BelowInBoxCell* ea = nullptr;
    for (const auto& b : lb.below_in_box) {
        if (b.function == 9 && b.dim == 10 && b.entry == "EA4eigN100_10") ea = &b;
        EXPECT_FALSE(b.function == 9 && b.dim == 10 && b.entry == "NL-SHADE-LBC");
        EXPECT_EQ(b.found_by, "Out");
    }
    ASSERT_NE(ea, nullptr);
    EXPECT_EQ(ea->runs_below, 30);
    EXPECT_EQ(ea->best_in_box_error, 229.28438);
    const auto j = c::leaderboard_json(lb);
    bool flagged = false;
    for (const auto& e : j["entries"])
        if (e["name"] == "EA4eigN100_10")
            for (const auto& f : e["flags"])
                flagged |= f.get<std::string>().starts_with("F9 D=10: 30 of 30 final errors below 229.28438");
    EXPECT_TRUE(flagged);
    EXPECT_EQ(j["out_of_box"].size(), 2u);
    const auto md = c::leaderboard_markdown(lb);
    EXPECT_NE(md.find("## Submitted cells below the best in-box error we know"), std::string::npos);
    EXPECT_NE(md.find("In-box values known from: Out (not recorded for NoInBox)."), std::string::npos);
    EXPECT_NE(md.find("| F9 | 10 | 30 | 30 | 185.502 | 229.284 |"), std::string::npos);
    EXPECT_NE(md.find("| relies on points outside the box: F9/10 (see its section) |"), std::string::npos);
    const auto row = md.substr(md.find("| EA4eigN100_10 | submitted |"));
    const auto ea_row = row.substr(0, row.find('\n'));
    EXPECT_NE(ea_row.find("below our best in-box error: "), std::string::npos) << ea_row;
    EXPECT_NE(ea_row.find("F9/10"), std::string::npos) << ea_row;
    // The side-car keeps the in-box errors (NaN as null) through JSON.
    c::Sidecar s;
    s.entry = "Out";
    s.registry_name = "X";
    s.protocol = std::string(c::kProtocolName);
    s.max_fes = {{10, 200000}, {20, 1000000}};
    s.best_outside_box = *out.best_outside_box;
    s.in_box_error = *out.in_box_error;
    (*s.in_box_error)[1][3][7] = std::numeric_limits<double>::quiet_NaN();
    const auto back = c::sidecar_from_json(c::sidecar_to_json(s), "t");
    ASSERT_TRUE(back.in_box_error && back.best_outside_box);
    EXPECT_EQ(*back.best_outside_box, *s.best_outside_box);
    EXPECT_EQ((*back.in_box_error)[0][8], (*s.in_box_error)[0][8]);
    EXPECT_TRUE(std::isnan((*back.in_box_error)[1][3][7]));
    EXPECT_TRUE(c::sidecar_to_json(s)["in_box_error"]["20"]["F4"][7].is_null());
}

TEST(CompetitionBoardOptions, FidelityComparesAtTheOriginalsDigits) {
    // LBC's own data, but F9 at D = 10 at the in-box floor printed with 8
    // digits (229.28438) where LBC's files print 229.284: as written every
    // comparison is lost, at LBC's 6 digits every one ties.
    auto mine = copy_of("NL-SHADE-LBC", "Mine");
    mine.maps_to = "NL-SHADE-LBC";
    ASSERT_EQ(mine.cells[0][8].error, std::vector<double>(30, 229.284));
    mine.cells[0][8].error.assign(30, 229.28438);
    auto entries = submitted();
    entries.push_back(mine);
    const auto lb = c::build_leaderboard(entries, c::ScoringMode::correct, {10, 20}, "data");
    const auto f = c::fidelity(lb);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].digits, 6);
    const auto& f9 = f[0].cells[8];
    ASSERT_EQ(f9.function, 9);
    EXPECT_EQ(f9.score_written, 0);
    EXPECT_EQ(f9.score, 450);
    EXPECT_EQ(f9.mean_ours, f9.mean_theirs);
    for (const auto& cell : f[0].cells) EXPECT_EQ(cell.score, 450) << cell.function << " " << cell.dim;
    // Placed instead of the original: its rank (2) at LBC's digits.
    EXPECT_EQ(f[0].rank_original, 2);
    EXPECT_EQ(f[0].rank_replaced, 2);
    EXPECT_GE(f[0].rank_replaced_written, 2);
    const auto md = c::fidelity_markdown(f);
    EXPECT_NE(md.find("ours rounded to the 6 significant digits that NL-SHADE-LBC's files print"), std::string::npos);
    EXPECT_NE(md.find("| Mine | NL-SHADE-LBC | 6 | 2 |"), std::string::npos);
    EXPECT_EQ(c::fidelity_json(f)[0]["placed_instead"]["rank_original"], 2);
}

TEST(CompetitionStatistics, SpecSection66AndAHandCase) {
    const auto& lbc = submitted()[6];
    ASSERT_EQ(lbc.name, "NL-SHADE-LBC");
    const double means[2][12] = {
        {0, 0.132886, 0, 1.297834042586667, 0, 0.1240137106666667, 0, 0.04600046926666667, 229.284, 100.1357666666667, 0,
         164.8265},
        {0, 47.30898375166667, 0, 4.445185666666667, 0, 0.6360253633333334, 2.577960606333333, 16.4733321, 180.781,
         100.1825333333333, 303.3333333333333, 239.1311333333333}};
    for (int d = 0; d < 2; ++d)
        for (int f = 0; f < 12; ++f) {
            const auto s = c::cell_statistics(f + 1, c::kDims[static_cast<std::size_t>(d)],
                                              lbc.cells[static_cast<std::size_t>(d)][static_cast<std::size_t>(f)]);
            EXPECT_NEAR(s.mean, means[d][f], 1e-12 * std::abs(means[d][f])) << d << " F" << f + 1;
        }
    const auto f2 = c::cell_statistics(2, 10, lbc.cells[0][1]);
    EXPECT_EQ(f2.successes, 29);
    EXPECT_EQ(f2.best, 0);
    EXPECT_EQ(f2.worst, 3.98658);
    EXPECT_NEAR(f2.sd, 0.727847, 5e-7);  // sample sd (n - 1), 6 digits in the spec
    const auto f11 = c::cell_statistics(11, 20, lbc.cells[1][10]);
    EXPECT_EQ(f11.median, 300);
    EXPECT_EQ(f11.worst, 400);
    EXPECT_FALSE(f11.best_outside_box.has_value());
    EXPECT_TRUE(std::isnan(f11.best_in_box_error));
    // By hand: 3 successes at 100, 200, 600 evaluations, 27 runs at error 1
    // (maxFES); in-box errors as the finals except one run without any.
    c::CellData cell;
    for (int r = 0; r < 30; ++r) {
        cell.error.push_back(r < 3 ? 0.0 : 1.0);
        cell.fes.push_back(r == 0 ? 100 : r == 1 ? 200 : r == 2 ? 600 : 200000);
    }
    auto in_box = cell.error;
    in_box[3] = std::numeric_limits<double>::quiet_NaN();
    in_box[4] = 5e-9;
    const auto s = c::cell_statistics(5, 10, cell, 2, in_box);
    EXPECT_EQ(s.successes, 3);
    EXPECT_EQ(s.mean_feterm, 300);
    EXPECT_EQ(s.median, 1);
    EXPECT_EQ(s.mean, 0.9);
    EXPECT_EQ(s.best_outside_box, 2);
    EXPECT_EQ(s.best_in_box_error, 0);
    const auto csv = c::statistics_csv({s});
    EXPECT_EQ(csv.substr(csv.find('\n') + 1), fmt::format("F5,10,0,1,1,0.9,{},3,300,2,0\n", s.sd));
    EXPECT_NE(c::statistics_markdown("X", "t", {s}).find("| F5 | 10 | 0.000000e+00 | 1.000000e+00 | 1.000000e+00 | "
                                                         "9.000000e-01 |"),
              std::string::npos);
}

}  // namespace
