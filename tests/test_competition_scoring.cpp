// The CEC 2022 ranking (spec cec2022_competition.md sections 3-6): the
// official matrix, totals and ranks exactly in organizers2022 mode; the six
// corrected cells and totals in correct mode; the worked example of 5.4; the
// synthetic tests and the refusals of 6.7.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/competition/fidelity.hpp"
#include "experiments/competition/leaderboard.hpp"
#include "experiments/competition/leaderboard_figures.hpp"
#include "experiments/competition/leaderboard_output.hpp"
#include "experiments/study/competition_protocol.hpp"
#include "experiments/competition/result_files.hpp"
#include "experiments/competition/sidecar.hpp"
#include "tests/support/test_problems.hpp"

namespace {

namespace fs = std::filesystem;
namespace c = mh::competition;
using nlohmann::json;

fs::path data_dir() { return fs::path(mh::test::shared_dir()) / "cec2022_competition"; }

const std::vector<c::Entry>& submitted() {
    static const auto e = c::load_submitted(data_dir());
    return e;
}
const json& official() {
    static const json j = [] {
        std::ifstream in(data_dir() / "ranking_official.json");
        return json::parse(in);
    }();
    return j;
}
std::size_t index_of(const c::Leaderboard& lb, const std::string& name) {
    for (std::size_t i = 0; i < lb.entries.size(); ++i)
        if (lb.entries[i].name == name) return i;
    throw std::out_of_range(name);
}
double cell(const c::Leaderboard& lb, int dim, const std::string& a, const std::string& b) {
    return static_cast<double>(lb.scores[c::dim_index(dim)].matrix[index_of(lb, a)][index_of(lb, b)]) / 2.0;
}
std::vector<double> per_function(const c::Leaderboard& lb, int dim, const std::string& a, const std::string& b) {
    std::vector<double> v;
    for (int f = 0; f < 12; ++f) v.push_back(c::function_points(lb, c::dim_index(dim), index_of(lb, a), index_of(lb, b), f));
    return v;
}

TEST(CompetitionScoring, Organizers2022ReproducesTheOfficialTable) {
    const auto lb = c::build_leaderboard(submitted(), c::ScoringMode::organizers2022, {10, 20}, "data");
    int cells = 0;
    for (int dim : c::kDims)
        for (const auto& a : submitted())
            for (const auto& b : submitted()) {
                if (a.name == b.name) continue;
                EXPECT_EQ(cell(lb, dim, a.name, b.name),
                          official()["score_matrix"][std::to_string(dim)][a.name][b.name].get<double>())
                    << dim << " " << a.name << " " << b.name;
                ++cells;
            }
    EXPECT_EQ(cells, 312);
    int totals = 0;
    for (std::size_t i = 0; i < lb.entries.size(); ++i) {
        const auto& t = official()["totals"][lb.entries[i].name];
        EXPECT_EQ(lb.total_d[0][i], t["10D"].get<double>()) << lb.entries[i].name;
        EXPECT_EQ(lb.total_d[1][i], t["20D"].get<double>()) << lb.entries[i].name;
        EXPECT_EQ(lb.rank[i], static_cast<int>(t["rank"].get<double>())) << lb.entries[i].name;
        EXPECT_EQ(lb.rank[i], lb.entries[i].official_rank.value());
        totals += 2;
    }
    EXPECT_EQ(totals, 26);
    EXPECT_EQ(std::accumulate(lb.total_d[0].begin(), lb.total_d[0].end(), 0.0), 836285.0);
    EXPECT_EQ(std::accumulate(lb.total_d[1].begin(), lb.total_d[1].end(), 0.0), 827007.0);
    // The JSON the checker reads.
    const auto j = c::leaderboard_json(lb);
    for (const auto& e : j["entries"])
        EXPECT_EQ(e["total_10"].get<double>(), official()["totals"][e["name"].get<std::string>()]["10D"].get<double>());
}

TEST(CompetitionScoring, CorrectModeFixesTheSixCells) {
    const auto lb = c::build_leaderboard(submitted(), c::ScoringMode::correct, {10, 20}, "data");
    struct Six {
        int dim;
        const char* column;
        double correct;
        std::vector<double> f;
    };
    const std::vector<Six> six{
        {10, "SPHH_Ensemble", 6300, {900, 524, 900, 2, 900, 777, 120, 434, 360, 120, 873, 390}},
        {10, "ZOCMAES", 5128, {360, 237, 900, 16, 900, 3, 533, 658, 0, 836, 162, 523}},
        {10, "NLSOMACLP", 5033, {900, 499, 900, 659, 900, 0, 21, 48, 0, 0, 810, 296}},
        {20, "SPHH_Ensemble", 9136, {900, 570, 892, 597, 768, 898, 312, 745, 900, 814, 900, 840}},
        {20, "ZOCMAES", 5751, {180, 570, 369, 407, 24, 9, 879, 734, 750, 835, 94, 900}},
        {20, "NLSOMACLP", 3911, {120, 630, 0, 753, 412, 13, 7, 266, 750, 0, 60, 900}},
    };
    for (const auto& s : six) {
        EXPECT_EQ(cell(lb, s.dim, "Co-PPSO", s.column), s.correct) << s.column;
        EXPECT_EQ(per_function(lb, s.dim, "Co-PPSO", s.column), s.f) << s.column;
    }
    int same = 0;
    for (int dim : c::kDims)
        for (const auto& a : submitted())
            for (const auto& b : submitted()) {
                if (a.name == b.name) continue;
                EXPECT_EQ(cell(lb, dim, a.name, b.name) + cell(lb, dim, b.name, a.name), 10800.0);
                same += cell(lb, dim, a.name, b.name) ==
                        official()["score_matrix"][std::to_string(dim)][a.name][b.name].get<double>();
            }
    EXPECT_EQ(same, 306);
    EXPECT_EQ(lb.total_d[0][index_of(lb, "Co-PPSO")], 44207.5);
    EXPECT_EQ(lb.total_d[1][index_of(lb, "Co-PPSO")], 49588.5);
    EXPECT_EQ(lb.total[index_of(lb, "Co-PPSO")], 93796.0);
    EXPECT_EQ(lb.rank[index_of(lb, "Co-PPSO")], 12);
    EXPECT_EQ(lb.total[index_of(lb, "EA4eigN100_10")], 186378.5);
    EXPECT_EQ(lb.total[index_of(lb, "NL-SHADE-LBC")], 181915.5);
    EXPECT_EQ(lb.total[index_of(lb, "SPHH_Ensemble")], 55075.0);
    for (std::size_t i = 0; i < lb.entries.size(); ++i) EXPECT_EQ(lb.rank[i], lb.entries[i].official_rank.value());
    EXPECT_EQ(std::accumulate(lb.total_d[0].begin(), lb.total_d[0].end(), 0.0), 842400.0);
    EXPECT_EQ(std::accumulate(lb.total_d[1].begin(), lb.total_d[1].end(), 0.0), 842400.0);
}

TEST(CompetitionScoring, SingleCellsOfSpec64) {
    const auto lb = c::build_leaderboard(submitted(), c::ScoringMode::correct, {10, 20}, "data");
    EXPECT_EQ(cell(lb, 10, "EA4eigN100_10", "NL-SHADE-LBC"), 3980);
    EXPECT_EQ(cell(lb, 10, "NL-SHADE-LBC", "EA4eigN100_10"), 6820);
    EXPECT_EQ(per_function(lb, 10, "EA4eigN100_10", "NL-SHADE-LBC"),
              (std::vector<double>{30, 40, 0, 563, 0, 818, 30, 387, 900, 312, 0, 900}));
    EXPECT_EQ(cell(lb, 20, "EA4eigN100_10", "NL-SHADE-LBC"), 4846);
    EXPECT_EQ(per_function(lb, 20, "EA4eigN100_10", "NL-SHADE-LBC"),
              (std::vector<double>{0, 892, 0, 164, 0, 817, 234, 571, 900, 8, 360, 900}));
    // F11 at D = 20: 674 full ties.
    const auto& a = submitted()[1].cells[1][10];
    const auto& b = submitted()[6].cells[1][10];
    int ties = 0;
    for (std::size_t i = 0; i < 30; ++i)
        for (std::size_t j = 0; j < 30; ++j) ties += a.error[i] == b.error[j] && a.fes[i] == b.fes[j];
    EXPECT_EQ(ties, 674);
    std::vector<double> fs(12, 0.0);
    for (const auto& o : submitted())
        if (o.name != "EA4eigN100_10") {
            const auto v = per_function(lb, 10, "EA4eigN100_10", o.name);
            for (int f = 0; f < 12; ++f) fs[static_cast<std::size_t>(f)] += v[static_cast<std::size_t>(f)];
        }
    EXPECT_EQ(fs, (std::vector<double>{8140, 6399, 6282, 9072, 8080, 10328, 5085.5, 7729, 10140, 4152, 6463.5, 10368}));
    EXPECT_EQ(cell(lb, 10, "Co-PPSO", "jSObinexpEig"), 4357.5);
}

TEST(CompetitionScoring, ThreeAlgorithmExampleOfTheReport) {
    // Best to worst: p r q q r p q p r q p r (error = position).
    const std::string order = "prqqrpqprqpr";
    std::vector<c::ScoringInput> in(3);
    for (int k = 0; k < 3; ++k) {
        in[static_cast<std::size_t>(k)].name = std::string(1, "pqr"[k]);
        in[static_cast<std::size_t>(k)].cells.assign(2, std::vector<c::CellData>(12));
    }
    for (std::size_t pos = 0; pos < order.size(); ++pos) {
        const auto k = static_cast<std::size_t>(std::string("pqr").find(order[pos]));
        for (auto& cd : in[k].cells[0]) {
            cd.error.push_back(static_cast<double>(pos + 1));
            cd.fes.push_back(200000);
        }
    }
    const auto s = c::score_dimension(in, 0, c::ScoringMode::correct);
    const auto fscore = [&](std::size_t a) {
        std::int64_t v = 0;
        for (std::size_t b = 0; b < 3; ++b) v += s.half[a][b][0];
        return static_cast<double>(v) / 2.0;
    };
    EXPECT_EQ(fscore(0), 16);
    EXPECT_EQ(fscore(1), 18);
    EXPECT_EQ(fscore(2), 14);
    // Identical data: 450 per function.
    EXPECT_EQ(c::pair_half_points(in[0].cells[0][0], in[0].cells[0][0]), 16);  // 4 x 4 ties: 8 points
    const auto& lbc = submitted()[6].cells[0][3];
    EXPECT_EQ(c::pair_half_points(lbc, lbc), 900);
}

c::Entry lbc_copy() {
    auto e = submitted()[6];
    e.name = "LBC-copy";
    e.kind = c::EntryKind::added;
    e.paper_id.clear();
    e.official_rank.reset();
    return e;
}

TEST(CompetitionScoring, WorkedExampleOfSpec54) {
    auto entries = submitted();
    entries.push_back(lbc_copy());
    const auto lb = c::build_leaderboard(entries, c::ScoringMode::correct, {10, 20}, "data");
    struct Row {
        int rank;
        const char* name;
        double t10, t20, final;
    };
    const std::vector<Row> want{
        {1, "EA4eigN100_10", 96219.0, 98985.5, 195204.5},   {2, "NL-SHADE-LBC", 100630.5, 92085.0, 192715.5},
        {2, "LBC-copy", 100630.5, 92085.0, 192715.5},       {4, "NL-SHADE-RSP-MID", 84713.5, 79854.0, 164567.5},
        {5, "S_LSHADE_DP", 68756.5, 82365.0, 151121.5},     {6, "MTT_SHADE", 76417.5, 71907.5, 148325.0},
        {7, "jSObinexpEig", 67078.0, 81200.0, 148278.0},    {8, "IUMOEAII", 80443.5, 66127.0, 146570.5},
        {9, "IMPML-SHADE", 59269.0, 69407.0, 128676.0},     {10, "NLSOMACLP", 56635.0, 63275.5, 119910.5},
        {11, "ZOCMAES", 53293.0, 62024.0, 115317.0},        {12, "OMCSOMA", 50831.5, 55212.0, 106043.5},
        {13, "Co-PPSO", 44529.5, 52516.5, 97046.0},         {14, "SPHH_Ensemble", 43353.0, 15756.0, 59109.0},
    };
    const auto order = c::table_order(lb);
    ASSERT_EQ(order.size(), 14u);
    for (std::size_t k = 0; k < want.size(); ++k) {
        const auto i = index_of(lb, want[k].name);
        EXPECT_EQ(lb.rank[i], want[k].rank) << want[k].name;
        EXPECT_EQ(lb.total_d[0][i], want[k].t10) << want[k].name;
        EXPECT_EQ(lb.total_d[1][i], want[k].t20) << want[k].name;
        EXPECT_EQ(lb.total[i], want[k].final) << want[k].name;
    }
    const auto x = index_of(lb, "LBC-copy");
    EXPECT_EQ(cell(lb, 10, "LBC-copy", "NL-SHADE-LBC"), 5400);
    EXPECT_EQ(lb.vs_submitted[0][x], 100630.5);
    EXPECT_EQ(lb.vs_submitted[1][x], 92085.0);
    EXPECT_EQ(lb.solo_rank[x], 2);
    const auto ea = index_of(lb, "EA4eigN100_10");
    int w = 0, t = 0, l = 0;
    for (int d = 0; d < 2; ++d)
        for (int f = 0; f < 12; ++f) {
            const double s = c::function_points(lb, d, x, ea, f);
            (s > 450 ? w : s == 450 ? t : l) += 1;
        }
    EXPECT_EQ(w, 15);
    EXPECT_EQ(t, 0);
    EXPECT_EQ(l, 9);
    const auto md = c::leaderboard_markdown(lb);
    EXPECT_NE(md.find("| EA4eigN100_10 | 6820.0 | 3980.0 | 5954.0 | 4846.0 | 15/0/9 |"), std::string::npos);
    EXPECT_NE(md.find("| 2 | **LBC-copy** | new |"), std::string::npos);
}

// ---- new entries from folders: the refusals of spec 5.1 ----------------------

struct Folder {
    fs::path dir;
    Folder() : dir(fs::temp_directory_path() / fmt::format("mh_competition_{}_{}", ::testing::UnitTest::GetInstance()->current_test_info()->name(), ::getpid())) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Folder() { fs::remove_all(dir); }
};

c::Sidecar sidecar(const std::string& entry) {
    c::Sidecar s;
    s.entry = entry;
    s.registry_name = "Test";
    s.protocol = std::string(c::kProtocolName);
    s.max_fes = {{10, 200000}, {20, 1000000}};
    s.threshold = 1e-8;
    s.stop_at_threshold = s.feterm_recorded = s.competition_seeds = true;
    s.runs_per_cell = 30;
    s.number_format = "%16.7e";
    return s;
}

// Writes the LBC data as an entry's 24 files: row 16 = the final error (0
// written as 1e-8), row 17 = the count; rows 1-15 = row 16.
// raw_counts: row 17 as the data has it (ZOCMAES: counts below maxFES).
void put(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

void write_entry(const fs::path& dir, const c::Sidecar& s, const c::Entry& data, bool raw_counts = false) {
    put(dir / (s.entry + std::string(c::kSidecarSuffix)), c::sidecar_to_json(s).dump(1));
    for (int dim : c::kDims)
        for (int f = 1; f <= 12; ++f) {
            const auto& cd = data.cells[static_cast<std::size_t>(c::dim_index(dim))][static_cast<std::size_t>(f - 1)];
            c::ResultMatrix m;
            for (int r = 0; r < 30; ++r) {
                const double e = cd.error[static_cast<std::size_t>(r)];
                for (int row = 0; row < 16; ++row) m.at(row, r) = e == 0 ? 1e-8 : e;
                m.at(16, r) = e == 0 || raw_counts ? cd.fes[static_cast<std::size_t>(r)] : static_cast<double>(c::max_fes(dim));
            }
            put(dir / c::result_file_name(s.entry, f, dim), c::format_result_file(m, c::max_fes(dim), "t"));
        }
}

std::string load_error(const fs::path& dir, c::NewEntryOptions o = {}) {
    try {
        c::load_new_entries(dir, o);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "no error";
}

TEST(CompetitionLeaderboard, NewEntryFromFilesScoresLikeItsData) {
    Folder f;
    write_entry(f.dir, sidecar("LBC-copy"), submitted()[6]);
    auto entries = submitted();
    const auto added = c::load_new_entries(f.dir, {});
    ASSERT_EQ(added.size(), 1u);
    entries.insert(entries.end(), added.begin(), added.end());
    const auto lb = c::build_leaderboard(entries, c::ScoringMode::correct, {10, 20}, "data");
    const auto x = index_of(lb, "LBC-copy");
    // LBC's own errors print to 8 digits, so a few final errors tie where the
    // 6-digit originals did: the solo placement stays 2nd.
    EXPECT_EQ(lb.solo_rank[x], 2);
    EXPECT_EQ(lb.entries[x].cells[0][0].error, submitted()[6].cells[0][0].error);
    EXPECT_EQ(lb.entries[x].cells[0][0].fes, submitted()[6].cells[0][0].fes);
}

TEST(CompetitionLeaderboard, Refusals) {
    {
        Folder f;  // 29 runs in one cell
        write_entry(f.dir, sidecar("Mine"), submitted()[6]);
        const auto file = f.dir / "Mine_3_20.txt";
        std::ifstream in(file);
        std::string text, line;
        while (std::getline(in, line)) text += line.substr(16) + "\n";
        in.close();
        put(file, text);
        EXPECT_EQ(load_error(f.dir), fmt::format("entry 'Mine', F3, D = 20: {}:1: row 1 has 29 values, expected 30 (one "
                                                 "per run)",
                                                 file.string()));
    }
    {
        Folder f;  // side-car budget 10,000
        auto s = sidecar("Mine");
        s.max_fes[10] = 10000;
        write_entry(f.dir, s, submitted()[6]);
        EXPECT_EQ(load_error(f.dir), "entry 'Mine': side-car max_fes at D = 10 is 10000; the competition's budget is 200000");
    }
    {
        Folder f;  // no threshold stop
        auto s = sidecar("Mine");
        s.stop_at_threshold = false;
        write_entry(f.dir, s, submitted()[6]);
        EXPECT_NE(load_error(f.dir).find("did not stop at error <= 1e-8"), std::string::npos);
    }
    {
        Folder f;  // a submitted name
        write_entry(f.dir, sidecar("NL-SHADE-LBC"), submitted()[6]);
        EXPECT_NE(load_error(f.dir).find("entry 'NL-SHADE-LBC' in"), std::string::npos);
        EXPECT_NE(load_error(f.dir).find("is one of the 13 submitted entries"), std::string::npos);
    }
    {
        Folder f;  // a missing file
        write_entry(f.dir, sidecar("Mine"), submitted()[6]);
        fs::remove(f.dir / "Mine_12_10.txt");
        EXPECT_NE(load_error(f.dir).find("entry 'Mine', F12, D = 10: missing file"), std::string::npos);
    }
    {
        Folder f;  // an unsuccessful run with a count below maxFES (ZOCMAES-style)
        write_entry(f.dir, sidecar("Mine"), submitted()[11], true);
        const auto e = load_error(f.dir);
        EXPECT_NE(e.find("with final error"), std::string::npos) << e;
        EXPECT_NE(e.find("FEterm = maxFES"), std::string::npos) << e;
    }
    {
        Folder f;  // no side-car: refused unless allowed, then flagged
        write_entry(f.dir, sidecar("Mine"), submitted()[6]);
        fs::remove(f.dir / "Mine.cec2022.json");
        EXPECT_NE(load_error(f.dir).find("no side-car"), std::string::npos);
        c::NewEntryOptions o;
        o.allow_unverified = true;
        const auto e = c::load_new_entries(f.dir, o);
        ASSERT_EQ(e.size(), 1u);
        EXPECT_EQ(e[0].flags, std::vector<std::string>{"unverified protocol"});
    }
    {
        Folder f;  // other seeds: refused unless allowed
        auto s = sidecar("Mine");
        s.competition_seeds = false;
        write_entry(f.dir, s, submitted()[6]);
        EXPECT_NE(load_error(f.dir).find("other seeds"), std::string::npos);
        c::NewEntryOptions o;
        o.allow_other_seeds = true;
        EXPECT_EQ(load_error(f.dir, o), "no error");
    }
    {
        Folder f;  // out-of-box facts: both fields or neither, every function, counts in [0, 30]
        auto s = sidecar("Mine");
        s.best_outside_box = std::vector<std::vector<int>>(2, std::vector<int>(12, 0));
        write_entry(f.dir, s, submitted()[6]);
        const auto file = (f.dir / "Mine.cec2022.json").string();
        EXPECT_EQ(load_error(f.dir), fmt::format("entry 'Mine' ({}): the side-car has 'best_outside_box' without "
                                                 "'in_box_error' (both or neither)",
                                                 file));
        s.in_box_error = std::vector<std::vector<std::vector<double>>>(
            2, std::vector<std::vector<double>>(12, std::vector<double>(30, 1.0)));
        (*s.best_outside_box)[1][4] = 31;
        write_entry(f.dir, s, submitted()[6]);
        EXPECT_EQ(load_error(f.dir), fmt::format("entry 'Mine' ({}): side-car field 'best_outside_box', F5, D = 20: 31 "
                                                 "runs (0 to 30)",
                                                 file));
        (*s.best_outside_box)[1][4] = 30;
        write_entry(f.dir, s, submitted()[6]);
        const auto e = c::load_new_entries(f.dir, {});
        ASSERT_EQ(e.size(), 1u);
        ASSERT_TRUE(e[0].in_box_error.has_value());
        EXPECT_EQ((*e[0].best_outside_box)[1][4], 30);
    }
    // organizers2022 with a new entry; a name twice.
    auto entries = submitted();
    entries.push_back(lbc_copy());
    try {
        c::build_leaderboard(entries, c::ScoringMode::organizers2022, {10, 20}, "data");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("allowed only for the 13 submitted entries alone"), std::string::npos);
    }
    entries.push_back(lbc_copy());
    EXPECT_THROW(c::build_leaderboard(entries, c::ScoringMode::correct, {10, 20}, "data"), std::invalid_argument);
}

TEST(CompetitionLeaderboard, FiguresAndFidelity) {
    auto entries = submitted();
    auto copy = lbc_copy();
    copy.maps_to = "NL-SHADE-LBC";
    entries.push_back(copy);
    const auto lb = c::build_leaderboard(entries, c::ScoringMode::correct, {10, 20}, "data");
    const auto bars = c::totals_figure(lb);
    // First bar EA4eig (grey), third LBC-copy (coloured).
    EXPECT_EQ(bars.data.substr(bars.data.find('\n') + 1, 36), "0 195204.5 0xb0b0b0 \"EA4eigN100_10\"\n");
    EXPECT_NE(bars.data.find("2 192715.5 0x1f77b4 \"LBC-copy\""), std::string::npos);
    const auto heat = c::function_rank_figure(lb, 13);
    EXPECT_EQ(heat.name, "function_ranks_LBC-copy");
    // F1 at D = 10: LBC-copy's rank among 14 is its original's.
    const auto lbc = index_of(lb, "NL-SHADE-LBC");
    EXPECT_NE(heat.data.find(fmt::format("0 1 {}\n", lb.function_rank[0][lbc][0])), std::string::npos);
    const auto conv = c::convergence_figures(lb, data_dir() / "runs");
    ASSERT_EQ(conv.size(), 24u);
    EXPECT_NE(conv[0].data.find("# index 0: EA4eigN100_10"), std::string::npos);
    EXPECT_EQ(conv[0].data.find("LBC-copy"), std::string::npos);  // no files of the copy: left out
    // Fidelity of the copy against its original: every cell even, p = 1.
    const auto f = c::fidelity(lb);
    ASSERT_EQ(f.size(), 1u);
    ASSERT_EQ(f[0].cells.size(), 24u);
    for (const auto& cell : f[0].cells) {
        EXPECT_EQ(cell.score, 450);
        EXPECT_EQ(cell.p, 1.0);
        EXPECT_EQ(cell.sign, "=");
        EXPECT_EQ(cell.mean_ours, cell.mean_theirs);
    }
    EXPECT_NE(c::fidelity_markdown(f).find("sum of S_F over the 24 cells: 10800.0 of 21600 (even: 10800)"), std::string::npos);
}

TEST(CompetitionLeaderboard, OneDimension) {
    const auto lb = c::build_leaderboard(submitted(), c::ScoringMode::correct, {20}, "data");
    EXPECT_EQ(lb.total[index_of(lb, "EA4eigN100_10")], 94139.5);
    const auto j = c::leaderboard_json(lb);
    EXPECT_TRUE(j["entries"][0]["total_10"].is_null());
}

}  // namespace
