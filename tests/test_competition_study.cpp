// The CEC 2022 competition protocol as a study setting (spec
// cec2022_competition.md 1.9): what it fixes, what it refuses with the field
// named, its seeds, runs through the runner, and the exported files read back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "experiments/harness/competition_export.hpp"
#include "experiments/analysis/statistics.hpp"
#include "experiments/competition/leaderboard.hpp"
#include "experiments/competition/sidecar.hpp"
#include "experiments/study/competition_protocol.hpp"
#include "experiments/suites/problems.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/study/study.hpp"

namespace {

namespace fs = std::filesystem;
namespace c = mh::competition;

std::string error_of(const std::string& text) {
    try {
        mh::parse_study(text, "t.json");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "no error";
}

std::string study(const std::string& extra) {
    return R"({"protocol": "cec2022_competition", "algorithms": ["RandomSearch"], "population": 100)" + extra + "}";
}

TEST(CompetitionStudy, TheProtocolFixesBudgetsPointsRunsAndProblems) {
    const auto s = mh::parse_study(study(""), "t.json");
    EXPECT_EQ(s.protocol, "cec2022_competition");
    EXPECT_EQ(s.runs, 30);
    ASSERT_EQ(s.problems.size(), 12u);
    EXPECT_EQ(s.problems[11].id, "cec2022:F12");
    EXPECT_EQ(s.problems[0].dims, (std::vector<int>{10, 20}));
    const auto& a = s.algorithms[0];
    EXPECT_EQ(mh::budget_of(s, a, 10), 200000);
    EXPECT_EQ(mh::budget_of(s, a, 20), 1000000);
    const auto p20 = mh::checkpoints_of(s, a, 20);
    EXPECT_EQ(p20.front(), 125);
    EXPECT_EQ(p20.size(), 16u);
    EXPECT_EQ(mh::target_error_of(s), 1e-8);
    const auto b10 = mh::parse_study(study(R"(, "checkpoint_base": 10)"), "t.json");
    EXPECT_EQ(mh::checkpoints_of(b10, b10.algorithms[0], 20).front(), 1000);
    EXPECT_EQ(mh::checkpoints_of(b10, b10.algorithms[0], 10).front(), 200);
    // The normalised study reads back as the same study.
    EXPECT_EQ(mh::study_identity(mh::study_from_json(mh::study_to_json(s), "study.json")), mh::study_identity(s));
    EXPECT_EQ(mh::study_identity(mh::study_from_json(mh::study_to_json(b10), "study.json")), mh::study_identity(b10));
    // A subset of the functions and dimensions may be run.
    const auto sub = mh::parse_study(study(R"(, "problems": [{"suite": "cec2022", "functions": ["F3"], "dims": [20]}])"), "t.json");
    ASSERT_EQ(sub.problems.size(), 1u);
    EXPECT_TRUE(std::isnan(mh::target_error_of(mh::parse_study(
        R"({"algorithms": ["RandomSearch"], "problems": [{"id": "basic:sphere", "dims": 2}], "runs": 1, "max_fes": 10, "population": 2, "seed": 1})",
        "t.json"))));
}

TEST(CompetitionStudy, FieldsThatContradictTheProtocolAreRefusedByName) {
    for (const char* f : {R"(, "max_fes": 10000)", R"(, "checkpoints": [100])", R"(, "seed": 1)"}) {
        const auto e = error_of(study(f));
        const std::string field = std::string(f).substr(3, std::string(f).find('"', 3) - 3);
        EXPECT_NE(e.find(fmt::format("field '{}'", field)), std::string::npos) << e;
        EXPECT_NE(e.find("the protocol cec2022_competition fixes"), std::string::npos) << e;
    }
    EXPECT_NE(error_of(study(R"(, "runs": 29)")).find("field 'runs': the protocol cec2022_competition has exactly 30 runs"),
              std::string::npos);
    EXPECT_EQ(error_of(study(R"(, "runs": 30)")), "no error");
    auto e = error_of(study(R"(, "problems": [{"suite": "cec2022", "functions": "all", "dims": [2, 10]}])"));
    EXPECT_NE(e.find("field 'problems[0].dims': the protocol cec2022_competition has D = 10 and 20 only (got 2)"),
              std::string::npos) << e;
    e = error_of(study(R"(, "problems": [{"suite": "cec2022", "functions": "all", "dims": [10], "bounds": [-50, 50]}])"));
    EXPECT_NE(e.find("field 'problems[0].bounds'"), std::string::npos) << e;
    e = error_of(study(R"(, "problems": [{"id": "basic:sphere", "dims": [10]}])"));
    EXPECT_NE(e.find("field 'problems[0].id': the protocol cec2022_competition runs the cec2022 suite only"),
              std::string::npos) << e;
    e = error_of(R"({"protocol": "cec2022_competition", "algorithms": [{"name": "RandomSearch", "max_fes": 5}], "population": 100})");
    EXPECT_NE(e.find("field 'algorithms[0].max_fes'"), std::string::npos) << e;
    e = error_of(study(R"(, "checkpoint_base": 5)"));
    EXPECT_NE(e.find("field 'checkpoint_base'"), std::string::npos) << e;
    e = error_of(R"({"protocol": "cec2021", "algorithms": ["RandomSearch"], "population": 100})");
    EXPECT_NE(e.find("field 'protocol': unknown protocol 'cec2021'"), std::string::npos) << e;
    e = error_of(R"({"algorithms": ["RandomSearch"], "problems": [{"id": "basic:sphere", "dims": 2}], "runs": 1, "max_fes": 10, "population": 2, "seed": 1, "checkpoint_base": 10})");
    EXPECT_NE(e.find("field 'checkpoint_base'"), std::string::npos) << e;
}

TEST(CompetitionStudy, SeedsAreTheCompetitionsForEveryAlgorithm) {
    const auto s = mh::parse_study(
        R"({"protocol": "cec2022_competition", "algorithms": ["RandomSearch", {"name": "RandomSearch", "label": "B"}], "population": 100})",
        "t.json");
    const auto tasks = mh::expand_tasks(s);
    ASSERT_EQ(tasks.size(), 2u * 12 * 2 * 30);
    const auto seed = [&](int alg, int f, int dim, int run) {
        for (const auto& t : tasks)
            if (t.algorithm == alg && t.problem == f - 1 && t.dim == dim && t.run == run - 1) return t.seed;
        throw std::out_of_range("task");
    };
    EXPECT_EQ(seed(0, 1, 10, 1), 128u);
    EXPECT_EQ(seed(0, 1, 10, 30), 245u);
    EXPECT_EQ(seed(0, 6, 20, 15), 591u);
    EXPECT_EQ(seed(0, 12, 20, 30), 643u);
    EXPECT_EQ(seed(1, 12, 20, 30), 643u);
}

// One real run each way: RandomSearch never reaches 1e-8 on F1 (all 200,000
// evaluations), LSHADE does (it stops at FEterm).
TEST(CompetitionStudy, RunsStopAtFETermAndRecordTheProtocol) {
    const auto s = mh::parse_study(
        R"({"protocol": "cec2022_competition", "algorithms": ["RandomSearch", {"name": "LSHADE", "params": {"init_population": "18D"}}],
            "problems": [{"suite": "cec2022", "functions": ["F1"], "dims": [10]}], "population": 100})",
        "t.json");
    const auto problem = mh::make_problem("cec2022:F1", 10);
    const auto tasks = mh::expand_tasks(s);
    const auto rs = mh::run_task(s, tasks[0], *problem);
    EXPECT_EQ(rs.seed, 128u);
    EXPECT_EQ(rs.fes, 200000);
    ASSERT_TRUE(rs.protocol);
    EXPECT_EQ(rs.protocol->fe_term, 0);
    EXPECT_EQ(rs.protocol->max_fes, 200000);
    ASSERT_EQ(rs.trace.size(), 16u);
    for (std::size_t k = 0; k < 16; ++k) EXPECT_EQ(rs.trace[k].fes, c::recording_points(10)[k]);
    EXPECT_EQ(c::fe_term_of(rs), 0);
    const auto ls = mh::run_task(s, tasks[30], *problem);
    ASSERT_TRUE(ls.protocol);
    EXPECT_GT(ls.protocol->fe_term, 0);
    EXPECT_LT(ls.protocol->fe_term, 200000);
    EXPECT_EQ(ls.fes, ls.protocol->fe_term);
    EXPECT_LE(ls.error, 1e-8);
    EXPECT_EQ(c::fe_term_of(ls), ls.fes);
    const auto json = mh::record_to_json(ls);
    EXPECT_EQ(json["protocol"]["fe_term"].get<long long>(), ls.fes);
    EXPECT_EQ(mh::record_from_json(json).protocol, ls.protocol);
    EXPECT_EQ(mh::record_to_json(rs)["protocol"]["fe_term"], "not reached");
}

// Synthetic records of a whole study: exported, read back by the leaderboard.
// A complete protocol run log of one label: runs hit 1e-8 when (run + problem) % 4 == 0; the best
// lies outside the box in runs 3, 8, 13, ... of F9 (their best in-box error 229.28438).
std::vector<mh::RunRecord> protocol_records(const mh::Study& s) {
    std::vector<mh::RunRecord> records;
    for (const auto& t : mh::expand_tasks(s)) {
        mh::RunRecord r;
        r.algorithm = "NL-SHADE-LBC";
        r.optimizer = "RandomSearch";
        r.problem = s.problems[static_cast<std::size_t>(t.problem)].label;
        r.problem_id = s.problems[static_cast<std::size_t>(t.problem)].id;
        r.dim = t.dim;
        r.run = t.run;
        r.seed = t.seed;
        const auto points = c::recording_points(t.dim);
        const bool hit = (t.run + t.problem) % 4 == 0;
        const long long fe_term = hit ? points[10] - 7 : 0;
        for (std::size_t k = 0; k < 16; ++k)
            r.trace.push_back({points[k], hit && points[k] >= fe_term ? 3e-9 : 1000.0 / (static_cast<double>(k) + 1.5) / (t.run + 1)});
        r.fes = hit ? fe_term : c::max_fes(t.dim);
        r.error = r.trace.back().best_error;
        r.protocol = mh::RunProtocol{"cec2022_competition", c::max_fes(t.dim), 1e-8, 0, fe_term};
        r.best_in_box = !(t.problem == 8 && t.run % 5 == 2);
        r.in_box_error = *r.best_in_box ? r.error : 229.28438;
        records.push_back(r);
    }
    return records;
}

TEST(CompetitionStudy, ExportedFilesReadBackAsWritten) {
    const auto s = mh::parse_study(R"({"protocol": "cec2022_competition", "algorithms": [{"name": "RandomSearch", "label": "NL-SHADE-LBC"}], "population": 100})", "t.json");
    const auto records = protocol_records(s);
    const auto dir = fs::temp_directory_path() / fmt::format("mh_competition_export_{}", ::getpid());
    fs::remove_all(dir);
    auto missing = records;
    missing.pop_back();
    try {
        c::export_competition(missing, c::setting_of(s), dir);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "algorithm 'NL-SHADE-LBC', F12, D = 20: 29 of 30 runs in the run log (missing run 30); "
                               "the competition needs all 30");
    }
    EXPECT_FALSE(fs::exists(dir));  // nothing half-written
    const auto files = c::export_competition(records, c::setting_of(s), dir);
    EXPECT_EQ(files.size(), 27u);  // 24 files, the side-car, the statistics (md, csv)
    EXPECT_TRUE(fs::exists(dir / "NL-SHADE-LBC-mhbench_7_20.txt"));
    // The side-car carries the out-of-box facts per cell.
    const auto sc = c::read_sidecar(dir / "NL-SHADE-LBC-mhbench.cec2022.json");
    ASSERT_TRUE(sc.best_outside_box && sc.in_box_error);
    EXPECT_EQ((*sc.best_outside_box)[0], (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 6, 0, 0, 0}));
    EXPECT_EQ((*sc.best_outside_box)[1][8], 6);
    EXPECT_EQ((*sc.in_box_error)[1][8][2], 229.28438);
    for (const auto& r : records)
        if (r.problem_id == "cec2022:F9" && r.dim == 20 && r.run == 1) {
            EXPECT_EQ((*sc.in_box_error)[1][8][1], r.error);
        }
    // Statistics of spec 1.8, from the run log's full-precision errors: F1 at
    // D = 10 (task problem 0) hits in runs 1, 5, 9, ... (run index % 4 == 0).
    std::vector<double> e1;
    double fe_sum = 0;
    int hits = 0;
    for (const auto& r : records)
        if (r.problem_id == "cec2022:F1" && r.dim == 10) {
            e1.push_back(c::thresholded(r.error));
            if (r.protocol->fe_term > 0) fe_sum += static_cast<double>(r.protocol->fe_term), ++hits;
        }
    ASSERT_EQ(e1.size(), 30u);
    EXPECT_EQ(hits, 8);
    std::ifstream csv(dir / "NL-SHADE-LBC-mhbench.statistics.csv");
    std::string header, line1;
    std::getline(csv, header);
    std::getline(csv, line1);
    EXPECT_EQ(header, "function,dim,best,worst,median,mean,sd_n_minus_1,successes,mean_feterm_successes,"
                      "runs_best_outside_box,best_in_box_error");
    // Worst: run 2 (the largest 1000 / 16.5 / (run + 1) of the misses).
    EXPECT_EQ(line1, fmt::format("F1,10,0,{},{},{},{},8,{},0,0", 1000.0 / 16.5 / 2, mh::stats::median(e1),
                                 mh::stats::mean(e1), mh::stats::sample_std(e1), fe_sum / 8));
    std::ifstream md(dir / "NL-SHADE-LBC-mhbench.statistics.md");
    std::stringstream mds;
    mds << md.rdbuf();
    EXPECT_NE(mds.str().find("| F9 | 20 |"), std::string::npos);
    EXPECT_NE(mds.str().find("sd: sample standard deviation, divisor n - 1"), std::string::npos);
    // F9: 6 runs outside; the best in-box error is a hit's (0).
    const auto f9 = mds.str().find("| F9 | 20 |");
    ASSERT_NE(f9, std::string::npos);
    EXPECT_EQ(mds.str().substr(mds.str().find('\n', f9) - 20, 20), "| 6 | 0.000000e+00 |");
    const auto entries = c::load_new_entries(dir, {});
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].name, "NL-SHADE-LBC-mhbench");
    EXPECT_EQ(entries[0].registry_name, "RandomSearch");
    for (const auto& r : records) {
        const auto d = static_cast<std::size_t>(c::dim_index(r.dim));
        const auto& m = entries[0].files[d][static_cast<std::size_t>(std::stoi(r.problem_id.substr(9)) - 1)];
        for (int k = 0; k < 16; ++k) {
            const double want = r.protocol->fe_term > 0 && c::recording_points(r.dim)[static_cast<std::size_t>(k)] >= r.protocol->fe_term
                                    ? 1e-8
                                    : std::stod(fmt::format("{:.7e}", r.trace[static_cast<std::size_t>(k)].best_error));
            EXPECT_EQ(m.at(k, r.run), want) << r.key() << " row " << k + 1;
        }
        EXPECT_EQ(m.at(16, r.run), static_cast<double>(r.protocol->fe_term > 0 ? r.protocol->fe_term : c::max_fes(r.dim)));
    }
    fs::remove_all(dir);
}

TEST(CompetitionStudy, RunLogsOlderThanTheInBoxTrackingAreReadFromTheBestPoint) {
    const auto s = mh::parse_study(R"({"protocol": "cec2022_competition", "algorithms": [{"name": "RandomSearch", "label": "NL-SHADE-LBC"}], "population": 100})", "t.json");
    auto records = protocol_records(s);
    for (auto& r : records) {  // as written before the in-box fields existed
        r.best_in_box.reset();
        r.in_box_error = std::numeric_limits<double>::quiet_NaN();
        r.best_point.assign(static_cast<std::size_t>(r.dim), r.run == 4 ? 100.0 : -37.5);  // on the bound is inside
    }
    const auto dir = fs::temp_directory_path() / fmt::format("mh_competition_oldlog_{}", ::getpid());
    fs::remove_all(dir);
    c::export_competition(records, c::setting_of(s), dir);
    const auto sc = c::read_sidecar(dir / "NL-SHADE-LBC-mhbench.cec2022.json");
    ASSERT_TRUE(sc.best_outside_box && sc.in_box_error);
    EXPECT_EQ((*sc.best_outside_box)[1], std::vector<int>(12, 0));
    for (const auto& r : records)
        if (r.problem_id == "cec2022:F9" && r.dim == 20 && r.run == 2) {
            EXPECT_EQ((*sc.in_box_error)[1][8][2], r.error);  // the best value is the best in-box value
        }
    // One best point just outside: that label's in-box facts are unknown, so none are written.
    fs::remove_all(dir);
    records[5].best_point[0] = std::nextafter(100.0, 200.0);
    c::export_competition(records, c::setting_of(s), dir);
    const auto sc2 = c::read_sidecar(dir / "NL-SHADE-LBC-mhbench.cec2022.json");
    EXPECT_FALSE(sc2.best_outside_box || sc2.in_box_error);
    fs::remove_all(dir);
}

}  // namespace
