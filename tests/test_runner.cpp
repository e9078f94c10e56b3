// Executing studies: identical results for any thread count, shard split and
// merge; resuming interrupted studies; refusing foreign directories; and the
// mhbench binary (bad files, concurrent shard processes, merge).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

#include "experiments/harness/report_writer.hpp"
#include "experiments/analysis/report_outputs.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/study/seeding.hpp"
#include "tests/study_fixtures.hpp"
#include "tests/support/test_problems.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kStudy = R"({
  "name": "runner-test",
  "algorithms": [
    "RandomSearch",
    {"name": "TestHill", "label": "Hill-small", "params": {"step": 0.05}},
    {"name": "TestHill", "label": "Hill-stop", "params": {"step": 0.05, "stop_at": 37}}
  ],
  "problems": [{"suite": "testsuite", "functions": ["F1", "F2"], "dims": [2, 5]}],
  "runs": 4, "max_fes": 300, "population": 10, "seed": 42, "record_improvements": true
})";
constexpr std::size_t kTasks = 3 * 2 * 2 * 4;

fs::path scratch(const std::string& name) {
    const auto p = fs::temp_directory_path() / ("mh_test_runner_" + std::to_string(::getpid())) / name;
    fs::remove_all(p);
    return p;
}

std::string read(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

json load(const fs::path& f) { return json::parse(read(f)); }

// The report without what may differ between equivalent runs: environment and timing.
json results_only(json report) {
    report.erase("environment");
    for (auto& res : report["results"])
        for (auto& run : res["runs"]) run.erase("wall_seconds");
    return report;
}

mh::RunOptions quiet(int threads) {
    mh::RunOptions o;
    o.threads = threads;
    o.progress = false;
    o.message = [](const std::string&) {};
    return o;
}

std::size_t lines(const fs::path& f) {
    std::ifstream in(f);
    std::size_t n = 0;
    for (std::string l; std::getline(in, l);) n += !l.empty();
    return n;
}

class Runner : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        study_ = new mh::Study(mh::parse_study(kStudy, "runner-test.json"));
        reference_dir_ = new fs::path(scratch("reference"));
        const auto s = mh::run_study(*study_, *reference_dir_, quiet(1));
        ASSERT_EQ(s.ran, kTasks);
        ASSERT_TRUE(s.report_written);
    }
    static void TearDownTestSuite() {
        fs::remove_all(reference_dir_->parent_path());
        delete study_;
        delete reference_dir_;
    }
    static json reference() { return results_only(load(*reference_dir_ / "report.json")); }
    static mh::Study* study_;
    static fs::path* reference_dir_;
};
mh::Study* Runner::study_ = nullptr;
fs::path* Runner::reference_dir_ = nullptr;

TEST_F(Runner, ReportFollowsTheFormatAndTheRuns) {
    const json r = load(*reference_dir_ / "report.json");
    EXPECT_EQ(r["format"], "mhbench-report");
    EXPECT_EQ(r["version"], 1);
    EXPECT_EQ(r["study"], mh::study_to_json(*study_));
    for (const char* k : {"mhbench_version", "git_commit", "compiler", "flags", "cpu", "host", "date", "threads"})
        EXPECT_TRUE(r["environment"].contains(k)) << k;
    EXPECT_EQ(r["environment"]["threads"], 1);
    const auto& results = r["results"];
    ASSERT_EQ(results.size(), 3u * 2u * 2u);
    // order: algorithm, problem, dimension
    EXPECT_EQ(results[0]["algorithm"], "RandomSearch");
    EXPECT_EQ(results[0]["problem"], "F1");
    EXPECT_EQ(results[0]["dim"], 2);
    EXPECT_EQ(results[1]["dim"], 5);
    EXPECT_EQ(results[2]["problem"], "F2");
    EXPECT_EQ(results[4]["algorithm"], "Hill-small");
    EXPECT_EQ(results[4]["params"], (json{{"step", "0.05"}, {"stop_at", "0"}}));
    EXPECT_EQ(results[2]["optimum"], 100.0);
    EXPECT_TRUE(results[0]["bounds"].is_null());

    for (const auto& res : results) {
        const bool stops = res["algorithm"] == "Hill-stop";
        ASSERT_EQ(res["runs"].size(), 4u);
        std::vector<double> errors;
        for (int k = 0; k < 4; ++k) {
            const auto& run = res["runs"][static_cast<std::size_t>(k)];
            EXPECT_EQ(run["run"], k);
            EXPECT_EQ(run["seed"], mh::seed_to_hex(mh::task_seed(42, res["algorithm"].get<std::string>(),
                                                                 res["problem"].get<std::string>(), res["dim"], k)));
            EXPECT_EQ(run["fes"], stops ? 37 : 300);
            EXPECT_EQ(run["best_point"].size(), res["dim"].get<std::size_t>());
            const double err = run["error"];
            EXPECT_GE(err, 0.0);
            EXPECT_EQ(run["best_value"].get<double>() - res["optimum"].get<double>(), err);
            // the trace ends at the final best, also for a run that stopped early
            EXPECT_EQ(run["trace"].back().get<double>(), err);
            EXPECT_EQ(run["trace"].size(), study_->checkpoints.size());
            EXPECT_EQ(run["improvements"]["error"].back().get<double>(), err);
            errors.push_back(err);
        }
        const auto s = mh::summarise(errors);
        EXPECT_EQ(res["summary"]["n"], 4);
        EXPECT_EQ(res["summary"]["mean"].get<double>(), s.mean);
        EXPECT_EQ(res["summary"]["std"].get<double>(), s.std);
        EXPECT_EQ(res["summary"]["median"].get<double>(), s.median);
        EXPECT_EQ(res["summary"]["ci95"][0].get<double>(), s.ci_low);
        const auto& conv = res["convergence"];
        EXPECT_EQ(conv["fes"], json(study_->checkpoints));
        for (std::size_t k = 0; k < study_->checkpoints.size(); ++k) {
            EXPECT_LE(conv["min"][k].get<double>(), conv["median"][k].get<double>());
            EXPECT_LE(conv["median"][k].get<double>(), conv["max"][k].get<double>());
            if (k > 0) {  // best-so-far: never worse later
                EXPECT_LE(conv["max"][k].get<double>(), conv["max"][k - 1].get<double>());
            }
        }
        EXPECT_EQ(conv["max"].back().get<double>(), res["summary"]["max"].get<double>());
    }
    // Hill climbing beats random search on a sphere with the same budget.
    EXPECT_LT(results[4]["summary"]["mean"].get<double>(), results[0]["summary"]["mean"].get<double>());
}

TEST_F(Runner, ARunIsItsSeedAlone) {
    // Redo one run by hand: RandomSearch in a context seeded with the task seed.
    const json r = load(*reference_dir_ / "report.json");
    const auto& run = r["results"][3]["runs"][2];  // RandomSearch, F2, D = 5, run 2
    auto problem = mh::make_problem("testsuite:F2", 5);
    auto opt = mh::Registry::instance().create("RandomSearch");
    mh::EvalContext ctx(*problem, mh::task_seed(42, "RandomSearch", "F2", 5, 2), {.max_fes = 300, .population = 10});
    mh::run_optimizer(*opt, ctx);
    EXPECT_EQ(run["best_value"].get<double>(), ctx.best_value());
    EXPECT_EQ(run["best_point"][0].get<double>(), ctx.best_point()[0]);
}

TEST_F(Runner, ThreadsAndShardsGiveIdenticalReports) {
    const auto two = scratch("two");
    mh::run_study(*study_, two, quiet(2));
    EXPECT_EQ(results_only(load(two / "report.json")), reference());

    std::vector<fs::path> shards;
    for (int k = 0; k < 3; ++k) {
        shards.push_back(scratch("shard" + std::to_string(k)));
        auto o = quiet(2 - k % 2);
        o.shard = {k, 3};
        const auto s = mh::run_study(*study_, shards.back(), o);
        EXPECT_EQ(s.ran, kTasks / 3);
        EXPECT_FALSE(s.report_written);
        EXPECT_FALSE(fs::exists(shards.back() / "report.json"));
    }
    // merged in another order
    const auto merged = scratch("merged");
    const auto m = mh::merge_studies({shards[2], shards[0], shards[1]}, merged);
    EXPECT_EQ(m.records, kTasks);
    EXPECT_TRUE(m.duplicates.empty());
    EXPECT_EQ(results_only(load(merged / "report.json")), reference());
    EXPECT_EQ(lines(merged / "runs.jsonl"), kTasks);

    // a shard directory given twice: duplicates are found and kept once
    const auto again = scratch("again");
    const auto d = mh::merge_studies({shards[0], shards[1], shards[1], shards[2]}, again);
    EXPECT_EQ(d.duplicates.size(), kTasks / 3);
    EXPECT_EQ(results_only(load(again / "report.json")), reference());

    // a shard missing: refused, naming the missing runs
    try {
        mh::merge_studies({shards[0], shards[2]}, scratch("partial"));
        ADD_FAILURE() << "merged with a shard missing";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("16 of 48 runs are missing"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("RandomSearch/F1/2/1"), std::string::npos) << e.what();
    }
    // another seed's directory: refused
    auto other = *study_;
    other.seed = 43;
    const auto foreign = scratch("foreign");
    auto o = quiet(1);
    o.shard = {1, 3};
    mh::run_study(other, foreign, o);
    try {
        mh::merge_studies({shards[0], foreign, shards[2]}, scratch("mixed"));
        ADD_FAILURE() << "merged different studies";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("disagree on a task: field 'seed'"), std::string::npos) << e.what();
    }
}

TEST_F(Runner, ResumesAfterAPartialRunWithoutLosingOrRepeatingRuns) {
    const auto dir = scratch("partial-only");
    auto o = quiet(2);
    o.only = "Hill-small/";
    auto s = mh::run_study(*study_, dir, o);
    EXPECT_EQ(s.ran, kTasks / 3);
    EXPECT_FALSE(s.report_written);
    EXPECT_EQ(s.missing, kTasks - kTasks / 3);
    s = mh::run_study(*study_, dir, quiet(2));
    EXPECT_EQ(s.skipped, kTasks / 3);
    EXPECT_EQ(s.ran, kTasks - kTasks / 3);
    EXPECT_TRUE(s.report_written);
    EXPECT_EQ(lines(dir / "runs.jsonl"), kTasks);
    EXPECT_EQ(results_only(load(dir / "report.json")), reference());
    // once complete, another run does nothing
    s = mh::run_study(*study_, dir, quiet(2));
    EXPECT_EQ(s.ran, 0u);
    EXPECT_EQ(lines(dir / "runs.jsonl"), kTasks);
}

TEST_F(Runner, ResumesAfterAKillThatToreTheLastLine) {
    const auto dir = scratch("torn");
    fs::create_directories(dir);
    fs::copy_file(*reference_dir_ / "study.json", dir / "study.json");
    // the first 19 lines and half of the 20th, as a kill during a write leaves it
    const std::string log = read(*reference_dir_ / "runs.jsonl");
    std::size_t pos = 0;
    for (int k = 0; k < 19; ++k) pos = log.find('\n', pos) + 1;
    const std::size_t half = (log.find('\n', pos) - pos) / 2;
    { std::ofstream(dir / "runs.jsonl", std::ios::binary) << log.substr(0, pos + half); }

    const auto s = mh::run_study(*study_, dir, quiet(2));
    EXPECT_EQ(s.skipped, 19u);
    EXPECT_EQ(s.ran, kTasks - 19);
    EXPECT_EQ(lines(dir / "runs.jsonl"), kTasks);
    std::set<std::string> keys;
    for (const auto& r : mh::read_run_log(dir / "runs.jsonl").records) keys.insert(r.key());
    EXPECT_EQ(keys.size(), kTasks);
    EXPECT_EQ(results_only(load(dir / "report.json")), reference());
}

TEST_F(Runner, RefusesAChangeToTheSettingsOfExistingRunsUnlessForced) {
    const auto dir = scratch("refuse");
    fs::create_directories(dir);
    fs::copy(*reference_dir_, dir, fs::copy_options::recursive);
    // Each change would alter runs already in the log: refused, naming the field.
    const std::vector<std::pair<std::string, std::function<void(mh::Study&)>>> changes = {
        {"field 'seed'", [](mh::Study& s) { s.seed = 43; }},
        {"field 'algorithms.Hill-small.population'", [](mh::Study& s) { s.population = 12; }},
        {"field 'algorithms.Hill-small.max_fes'", [](mh::Study& s) { s.algorithms[1].max_fes = 400, s.algorithms[1].checkpoints = s.checkpoints; }},
        {"field 'algorithms.Hill-small.checkpoints'", [](mh::Study& s) { s.checkpoints = {1, 300}; }},
        {"field 'algorithms.Hill-small.params.step'", [](mh::Study& s) { s.algorithms[1].params["step"] = "0.06"; }},
        {"field 'algorithms.Hill-small.optimizer'", [](mh::Study& s) { s.algorithms[1].name = "RandomSearch", s.algorithms[1].params.clear(); }},
        {"field 'problems.F2.bounds'", [](mh::Study& s) { s.problems[1].bounds = std::pair{-50.0, 50.0}; }},
        {"field 'problems.F2.id'", [](mh::Study& s) { s.problems[1].id = "testsuite:F1"; }},
        {"field 'record_improvements'", [](mh::Study& s) { s.record_improvements = false; }},
    };
    for (const auto& [field, change] : changes) {
        auto other = *study_;
        change(other);
        try {
            mh::run_study(other, dir, quiet(1));
            ADD_FAILURE() << "ran a study with a changed " << field;
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
        EXPECT_EQ(read(dir / "runs.jsonl"), read(*reference_dir_ / "runs.jsonl"));  // untouched
        EXPECT_EQ(read(dir / "study.json"), read(*reference_dir_ / "study.json"));
    }
    auto other = *study_;
    other.population = 12;
    auto o = quiet(1);
    o.force = true;
    const auto s = mh::run_study(other, dir, o);
    EXPECT_EQ(s.ran, kTasks);
    EXPECT_EQ(lines(dir / "runs.jsonl.replaced-1"), kTasks);
    EXPECT_EQ(load(dir / "report.json")["study"]["population"], 12);
}

// A study grown by an algorithm, a function, a dimension and runs runs only
// the new tasks, and its report is that of the grown study run at once.
TEST_F(Runner, AGrownStudyRunsOnlyTheNewTasksAndReportsAsIfRunAtOnce) {
    auto grown = *study_;
    grown.algorithms.push_back(mh::parse_study(R"({"name": "x", "algorithms": [{"name": "TestHill", "label": "Hill-big",
        "params": {"step": 0.3}}], "problems": [{"suite": "testsuite", "functions": ["F1"], "dims": [2]}],
        "runs": 1, "max_fes": 10, "population": 2, "seed": 1})", "x.json").algorithms.front());
    grown.problems.push_back(grown.problems.front());
    grown.problems.back().label = "F3";
    grown.problems.back().id = "testsuite:F3";
    grown.problems.back().dims = {2};
    grown.problems[0].dims = {2, 5, 10};  // F1 gains D = 10
    grown.runs = 14;                       // ten more runs
    const std::size_t grown_tasks = 4 * (3 + 2 + 1) * 14;
    const auto at_once = scratch("grown-at-once");
    ASSERT_EQ(mh::run_study(grown, at_once, quiet(2)).ran, grown_tasks);

    const auto dir = scratch("grown");
    fs::create_directories(dir);
    fs::copy(*reference_dir_, dir, fs::copy_options::recursive);
    // one step at a time: an algorithm, then a function and a dimension, then ten runs
    auto step1 = *study_;
    step1.algorithms.push_back(grown.algorithms.back());
    auto s = mh::run_study(step1, dir, quiet(2));
    EXPECT_EQ(s.skipped, kTasks);
    EXPECT_EQ(s.ran, 2u * 2u * 4u);
    auto step2 = step1;
    step2.problems = grown.problems;
    s = mh::run_study(step2, dir, quiet(1));
    EXPECT_EQ(s.ran, 4u * (1 + 1) * 4u);
    s = mh::run_study(grown, dir, quiet(2));
    EXPECT_EQ(s.ran, 4u * 6u * 10u);
    EXPECT_EQ(s.skipped, 4u * 6u * 4u);
    EXPECT_EQ(lines(dir / "runs.jsonl"), grown_tasks);
    EXPECT_EQ(results_only(load(dir / "report.json")), results_only(load(at_once / "report.json")));
    EXPECT_EQ(read(dir / "study.json"), read(at_once / "study.json"));

    // Removing entries hides them from the report and keeps their runs.
    s = mh::run_study(*study_, dir, quiet(1));
    EXPECT_EQ(s.ran, 0u);
    EXPECT_EQ(lines(dir / "runs.jsonl"), grown_tasks);
    EXPECT_EQ(results_only(load(dir / "report.json")), reference());
    // ... and adding them back brings their runs back without running them again.
    s = mh::run_study(grown, dir, quiet(1));
    EXPECT_EQ(s.ran, 0u);
    EXPECT_EQ(results_only(load(dir / "report.json")), results_only(load(at_once / "report.json")));
    // A removed label may not come back with other settings: its runs are still there.
    auto changed = *study_;
    changed.algorithms.push_back(grown.algorithms.back());
    changed.algorithms.back().params["step"] = "0.2";
    s = mh::run_study(*study_, dir, quiet(1));
    try {
        mh::run_study(changed, dir, quiet(1));
        ADD_FAILURE() << "a removed label came back with other parameters";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("field 'algorithms.Hill-big.params.step'"), std::string::npos) << e.what();
    }
}

// Folders of different studies whose common tasks agree merge into their union.
TEST_F(Runner, MergesFoldersOfDifferentStudiesIntoTheirUnion) {
    auto hills = *study_;
    hills.algorithms.erase(hills.algorithms.begin());  // the two hill climbers
    hills.reference = "Hill-small";
    auto random = *study_;
    random.algorithms.resize(1);                      // RandomSearch alone
    const auto a = scratch("union-a"), b = scratch("union-b");
    mh::run_study(hills, a, quiet(1));
    mh::run_study(random, b, quiet(2));
    const auto merged = scratch("union");
    const auto m = mh::merge_studies({b, a}, merged);
    EXPECT_EQ(m.records, kTasks);
    EXPECT_EQ(results_only(load(merged / "report.json")), reference());

    // Folders that disagree on a task's settings: refused, naming the field and both folders.
    auto other = random;
    other.population = 11;
    const auto c = scratch("union-c");
    mh::run_study(other, c, quiet(1));
    try {
        mh::merge_studies({b, c}, scratch("union-bad"));
        ADD_FAILURE() << "merged folders that disagree on a task";
    } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("field 'algorithms.RandomSearch.population': 10 in"), std::string::npos) << msg;
        EXPECT_NE(msg.find((b / "study.json").string()), std::string::npos) << msg;
        EXPECT_NE(msg.find((c / "study.json").string()), std::string::npos) << msg;
    }
    EXPECT_FALSE(fs::exists(scratch("union-bad") / "report.json"));
}

// An algorithm with its own budget and population: its runs use them, its
// trace follows its own checkpoints, a resumed run accepts them, and the
// table caption names the exception.
TEST(RunnerBudgets, AnAlgorithmsOwnBudgetPopulationAndCheckpoints) {
    const mh::Study s = mh::parse_study(R"({
      "name": "budgets",
      "algorithms": ["RandomSearch",
                     {"name": "RandomSearch", "label": "RS-long", "max_fes": 750, "population": 3},
                     {"name": "RandomSearch", "label": "RS-own", "max_fes": 400, "checkpoints": [400, 7, 100]}],
      "problems": [{"suite": "testsuite", "functions": ["F1"], "dims": [2]}],
      "runs": 3, "max_fes": 300, "population": 10, "seed": 5
    })", "budgets.json");
    EXPECT_EQ(mh::budget_of(s, s.algorithms[0]), 300);
    EXPECT_EQ(mh::budget_of(s, s.algorithms[1]), 750);
    EXPECT_EQ(mh::population_of(s, s.algorithms[1]), 3);
    EXPECT_EQ(mh::population_of(s, s.algorithms[2]), 10);
    EXPECT_EQ(mh::checkpoints_of(s, s.algorithms[1]), mh::default_checkpoints(750));
    EXPECT_EQ(mh::checkpoints_of(s, s.algorithms[2]), (std::vector<long long>{7, 100, 400}));
    const auto dir = scratch("budgets");
    ASSERT_TRUE(mh::run_study(s, dir, quiet(2)).report_written);
    const json rep = load(dir / "report.json");
    std::map<std::string, long long> fes;
    std::map<std::string, json> conv;
    for (const auto& res : rep["results"]) {
        for (const auto& run : res["runs"]) fes[res["algorithm"]] = run["fes"].get<long long>();
        conv[res["algorithm"]] = res["convergence"]["fes"];
    }
    EXPECT_EQ(fes["RandomSearch"], 300);
    EXPECT_EQ(fes["RS-long"], 750);
    EXPECT_EQ(fes["RS-own"], 400);
    EXPECT_EQ(conv["RS-own"], json::parse("[7, 100, 400]"));
    EXPECT_EQ(conv["RS-long"], json(mh::default_checkpoints(750)));
    EXPECT_EQ(conv["RandomSearch"], json(mh::default_checkpoints(300)));
    // the normalised study keeps the overrides; a resumed run finds every run done
    EXPECT_EQ(mh::study_to_json(mh::read_study_dir(dir)), mh::study_to_json(s));
    const auto again = mh::run_study(s, dir, quiet(1));
    EXPECT_EQ(again.ran, 0u);
    EXPECT_EQ(again.skipped, 9u);
    mh::analysis::ReportOptions o;
    o.figures = false;
    const std::string md = mh::analysis::write_report_outputs(dir, o).markdown;
    EXPECT_NE(md.find("300 evaluations, population 10, study seed 5 (RS-long: 750 evaluations; RS-own: 400 evaluations; RS-long: population 3)"), std::string::npos) << md;
    fs::remove_all(dir.parent_path());
}

TEST(RunnerFailure, AFailingRunStopsTheStudyAndKeepsTheFinishedRuns) {
    const auto study = mh::parse_study(R"({"algorithms": ["RandomSearch", "TestFail"],
        "problems": [{"id": "testsuite:F1", "dims": [2, 5]}], "runs": 3, "max_fes": 100, "population": 10, "seed": 1})",
                                       "fail.json");
    const auto dir = scratch("fail");
    try {
        mh::run_study(study, dir, quiet(1));  // one thread: the tasks in order, RandomSearch's first
        ADD_FAILURE() << "no error from a failing optimizer";
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("a run failed (6 runs finished and kept in"), std::string::npos) << m;
        EXPECT_NE(m.find("deliberate failure"), std::string::npos) << m;
    }
    EXPECT_EQ(lines(dir / "runs.jsonl"), 6u);
    EXPECT_FALSE(fs::exists(dir / "report.json"));
    fs::remove_all(dir.parent_path());
}

// ---- the mhbench binary ----

const std::string kBinary = std::string(mh::test::binary_dir()) + "/tools/mhbench";

struct Output {
    int code;
    std::string text;  // stdout and stderr
};
Output shell(const std::string& cmd) {
    Output o{0, {}};
    std::FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) o.text.append(buf, n);
    const int status = ::pclose(p);
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return o;
}

const char* kBinaryStudy = R"({
  "name": "binary-test",
  "algorithms": [{"name": "RandomSearch", "label": "RS-a"}, {"name": "RandomSearch", "label": "RS-b"}],
  "problems": [{"suite": "basic", "functions": "all", "dims": [2, 5]}],
  "runs": 5, "max_fes": 500, "population": 20, "seed": 9
})";

TEST(Binary, ConcurrentShardProcessesMergeToTheUnshardedReport) {
    if (!fs::exists(kBinary)) GTEST_SKIP() << kBinary << " not built";
    const auto dir = scratch("binary");
    fs::create_directories(dir);
    { std::ofstream(dir / "study.json") << kBinaryStudy; }
    const std::string study = (dir / "study.json").string();
    const auto whole = shell(kBinary + " run " + study + " --threads 2 --out " + (dir / "whole").string());
    ASSERT_EQ(whole.code, 0) << whole.text;
    // three shard processes at once, then merge
    std::string cmd;
    for (int k = 0; k < 3; ++k)
        cmd += fmt::format("({} run {} --shard {}/3 --threads 1 --out {}; echo $? > {}) & ", kBinary, study, k,
                           (dir / fmt::format("s{}", k)).string(), (dir / fmt::format("rc{}", k)).string());
    const auto shards = shell(cmd + "wait");
    for (int k = 0; k < 3; ++k) EXPECT_EQ(read(dir / fmt::format("rc{}", k)), "0\n") << shards.text;
    const auto merged = shell(fmt::format("{} merge {}/s0 {}/s1 {}/s2 --out {}/merged", kBinary, dir.string(),
                                          dir.string(), dir.string(), dir.string()));
    ASSERT_EQ(merged.code, 0) << merged.text;
    EXPECT_NE(merged.text.find("merged 60 runs from 3 directories"), std::string::npos) << merged.text;
    const json a = results_only(load(dir / "whole" / "report.json"));
    EXPECT_EQ(a["results"].size(), 2u * 3u * 2u);  // 2 labels x 3 functions x 2 dimensions
    // one command: a complete run (or merge) also writes what `mhbench report` writes
    for (const char* d : {"whole", "merged"}) {
        EXPECT_TRUE(fs::exists(dir / d / "tables" / "mean_D2.md")) << d;
        EXPECT_TRUE(fs::exists(dir / d / "statistics.json")) << d;
        EXPECT_TRUE(fs::exists(dir / d / "figures")) << d;
    }
    EXPECT_FALSE(fs::exists(dir / "s0" / "tables"));  // an incomplete shard has no report
    const auto bare = shell(kBinary + " run " + study + " --no-report --threads 2 --out " + (dir / "bare").string());
    ASSERT_EQ(bare.code, 0) << bare.text;
    EXPECT_TRUE(fs::exists(dir / "bare" / "report.json"));
    EXPECT_FALSE(fs::exists(dir / "bare" / "tables"));
    EXPECT_FALSE(fs::exists(dir / "bare" / "statistics.json"));
    EXPECT_EQ(results_only(load(dir / "merged" / "report.json")), a);

    // the same study resumed (the stored one, no study given): nothing to do
    const auto again = shell(kBinary + " run --out " + (dir / "whole").string());
    EXPECT_EQ(again.code, 0) << again.text;
    EXPECT_NE(again.text.find("binary-test: 60 runs selected, 60 already done, 0 run now"), std::string::npos)
        << again.text;
    // a run log without its study.json is not adopted
    fs::create_directories(dir / "orphan");
    fs::copy_file(dir / "whole" / "runs.jsonl", dir / "orphan" / "runs.jsonl");
    const auto orphan = shell(kBinary + " run " + study + " --out " + (dir / "orphan").string());
    EXPECT_EQ(orphan.code, 1);
    EXPECT_NE(orphan.text.find("it has a run log but no study.json"), std::string::npos) << orphan.text;
    // a different study into that directory is refused
    const auto other = shell(kBinary + " run --algorithms RandomSearch --problems basic:sphere --dims 2 --runs 1 "
                                       "--max-fes 10 --population 2 --seed 1 --out " + (dir / "whole").string());
    EXPECT_EQ(other.code, 1);
    EXPECT_NE(other.text.find("refusing"), std::string::npos) << other.text;
    fs::remove_all(dir.parent_path());
}

TEST(Binary, AStudyKilledMidwayResumesWithoutLosingOrRepeatingRuns) {
    if (!fs::exists(kBinary)) GTEST_SKIP() << kBinary << " not built";
    const auto dir = scratch("binary-kill");
    fs::create_directories(dir);
    const std::string flags = " --algorithms RandomSearch --problems basic:rastrigin,basic:sphere --dims 30 --runs 40 "
                              "--max-fes 20000 --population 50 --seed 3 --no-progress";
    const auto whole = shell(kBinary + " run" + flags + " --threads 2 --out " + (dir / "whole").string());
    ASSERT_EQ(whole.code, 0) << whole.text;
    // SIGKILL after a short while: wherever it lands, the resumed study must be the whole one
    const auto killed = shell(fmt::format("{} run{} --threads 2 --out {} & pid=$!; sleep 0.1; kill -9 $pid; wait $pid",
                                          kBinary, flags, (dir / "killed").string()));
    const auto log = mh::read_run_log(dir / "killed" / "runs.jsonl");  // a missing log is empty
    const std::size_t before = log.records.size();
    std::printf("killed after %zu of 80 runs%s\n", before, log.torn_tail ? " (and a torn line)" : "");
    const auto resumed = shell(kBinary + " run" + flags + " --threads 1 --out " + (dir / "killed").string());
    ASSERT_EQ(resumed.code, 0) << resumed.text;
    EXPECT_NE(resumed.text.find(fmt::format("{} already done", before)), std::string::npos) << resumed.text;
    EXPECT_EQ(lines(dir / "killed" / "runs.jsonl"), 80u);
    std::set<std::string> keys;
    for (const auto& r : mh::read_run_log(dir / "killed" / "runs.jsonl").records) keys.insert(r.key());
    EXPECT_EQ(keys.size(), 80u);
    EXPECT_EQ(results_only(load(dir / "killed" / "report.json")), results_only(load(dir / "whole" / "report.json")));
    fs::remove_all(dir.parent_path());
}

TEST(Binary, BadInputFailsBeforeAnythingRuns) {
    if (!fs::exists(kBinary)) GTEST_SKIP() << kBinary << " not built";
    const auto dir = scratch("binary-bad");
    fs::create_directories(dir);
    const auto out = (dir / "out").string();
    { std::ofstream(dir / "bad.json") << "{\n  \"algorithms\": [\"RandomSearch\"],\n  \"max_fez\": 10\n}\n"; }
    auto o = shell(kBinary + " run " + (dir / "bad.json").string() + " --out " + out);
    EXPECT_EQ(o.code, 1);
    EXPECT_NE(o.text.find("bad.json:3: field 'max_fez': unknown field"), std::string::npos) << o.text;
    o = shell(kBinary + " run --algorithms RandomSerch --problems basic:sphere --dims 2 --runs 1 --max-fes 10 "
                        "--population 2 --seed 1 --out " + out);
    EXPECT_EQ(o.code, 1);
    EXPECT_NE(o.text.find("unknown algorithm 'RandomSerch' (registered: "), std::string::npos) << o.text;
    EXPECT_NE(o.text.find("RandomSearch"), std::string::npos) << o.text;
    o = shell(kBinary + " run --algorithms RandomSearch:x=1 --problems basic:sphere --dims 2 --runs 1 --max-fes 10 "
                        "--population 2 --seed 1 --out " + out);
    EXPECT_EQ(o.code, 1);
    EXPECT_NE(o.text.find("algorithm 'RandomSearch:x=1': RandomSearch: unknown parameter 'x'"), std::string::npos) << o.text;
    o = shell(kBinary + " run --algorithms RandomSearch --problems basic:sphere --dims 1 --runs 1 --max-fes 10 "
                        "--population 2 --seed 1 --shard 3/3 --out " + out);
    EXPECT_EQ(o.code, 1);
    EXPECT_NE(o.text.find("0 <= K < N"), std::string::npos) << o.text;
    o = shell(kBinary + " run --algorithms RandomSearch --problems basic:rosenbrock --dims 1 --runs 1 --max-fes 10 "
                        "--population 2 --seed 1 --out " + out);
    EXPECT_EQ(o.code, 1);
    EXPECT_NE(o.text.find("problem 'rosenbrock' (basic:rosenbrock) at D = 1"), std::string::npos) << o.text;
    EXPECT_FALSE(fs::exists(out));
    // --dry-run: task k goes to shard k mod 2; 7 groups of 5 runs, odd k of those matching "sphere"
    o = shell(kBinary + " run " + mh::test::source_dir() + "/experiments/studies/smoke_basic.json --dry-run --shard 1/2 --only sphere");
    EXPECT_EQ(o.code, 0) << o.text;
    EXPECT_NE(o.text.find("RS/sphere/2  2 runs\nRS/sphere/10  3 runs\nRS/sphere-narrow/10  2 runs\n"
                          "smoke_basic: study valid; 7 of 35 tasks selected"), std::string::npos) << o.text;
    fs::remove_all(dir.parent_path());
}

}  // namespace
