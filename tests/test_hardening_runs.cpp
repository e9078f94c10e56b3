// Issue 15 (a hostile trial), the running side: a resume or merge with other
// data is refused naming both, a run log with an impossible record is not
// resumed, --only that selects nothing creates nothing, threads are capped at
// the runs to do, killed processes leave no temporary file that a resume or
// report does not remove and no child (gnuplot) that outlives them, `report`
// takes the directory's lock, UAV options are checked before anything is
// written or flown, and the command line names bad words readably.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "experiments/io/output_files.hpp"
#include "experiments/analysis/report_outputs.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/study/study.hpp"
#include "experiments/io/subprocess.hpp"
#include "experiments/uav/uav_experiment.hpp"
#include "tests/support/cec2022_test_data.hpp"
#include "tests/support/expect_message.hpp"
#include "tests/support/mhbench_command.hpp"
#include "tests/support/test_problems.hpp"

namespace {

namespace fs = std::filesystem;
using mh::test::TempDir;
using nlohmann::json;

using mh::test::message_of;

mh::RunOptions quiet(int threads = 1) {
    mh::RunOptions o;
    o.threads = threads;
    o.progress = false;
    o.message = [](const std::string&) {};
    return o;
}

mh::Study small_cec_study() {
    return mh::parse_study(R"({"name": "c", "algorithms": ["RandomSearch"],
        "problems": [{"suite": "cec2022", "functions": ["F1", "F2"], "dims": [2]}],
        "runs": 2, "max_fes": 50, "population": 10, "seed": 1})", "c.json");
}

mh::Study small_basic_study() {
    return mh::parse_study(R"({"name": "b", "algorithms": ["RandomSearch"],
        "problems": [{"suite": "basic", "functions": ["sphere"], "dims": [2]}],
        "runs": 2, "max_fes": 50, "population": 10, "seed": 1})", "b.json");
}

using OtherData = mh::test::OtherCec2022Data;

TEST(DataFingerprint, ResumeWithOtherDataIsRefusedNamingBoth) {
    TempDir out;
    OtherData other;
    const auto study = small_cec_study();
    auto o = quiet();
    o.problem_options.data_dir = mh::test::cec2022_data_dir();
    o.only = "/F1/";
    mh::run_study(study, out.path(), o);  // half the study, on the official data
    const json recorded = json::parse(std::ifstream(out.path() / "study.json"));
    ASSERT_TRUE(recorded.contains("inputs"));
    EXPECT_EQ(recorded["inputs"].size(), 2u);  // F1 and F2 at D = 2
    o.only.clear();
    o.problem_options.data_dir = other.path();
    const auto msg = message_of([&] { mh::run_study(study, out.path(), o); });
    EXPECT_CONTAINS(msg, "refusing to resume study c");
    EXPECT_CONTAINS(msg, "cec2022:F1 at D = 2: " + (mh::test::cec2022_data_dir() / "shift_data_1.txt").string());
    EXPECT_CONTAINS(msg, (other.path() / "shift_data_1.txt").string());
    // the same bytes elsewhere resume
    o.problem_options.data_dir = mh::test::cec2022_data_dir();
    EXPECT_TRUE(mh::run_study(study, out.path(), o).report_written);
}

TEST(DataFingerprint, MergeOfShardsOnOtherDataIsRefused) {
    TempDir a, b, m;
    OtherData other;
    const auto study = small_cec_study();
    auto o = quiet();
    o.problem_options.data_dir = mh::test::cec2022_data_dir();
    o.shard = {0, 2};
    mh::run_study(study, a.path(), o);
    o.problem_options.data_dir = other.path();
    o.shard = {1, 2};
    mh::run_study(study, b.path(), o);
    const auto msg = message_of([&] { mh::merge_studies({a.path(), b.path()}, m.path() / "merged"); });
    EXPECT_CONTAINS(msg, "ran the study on different data");
    EXPECT_CONTAINS(msg, (other.path() / "shift_data_1.txt").string());
    EXPECT_FALSE(fs::exists(m.path() / "merged"));
}

TEST(RunLogHardening, AnImpossibleRecordIsNotResumed) {
    TempDir out;
    mh::run_study(small_cec_study(), out.path(), quiet());
    std::ifstream in(out.path() / "runs.jsonl");
    std::string first, rest, line;
    std::getline(in, first);
    while (std::getline(in, line)) rest += line + "\n";
    json r = json::parse(first);
    r["error"] = -1;  // the best value minus the optimum is positive
    std::ofstream(out.path() / "runs.jsonl") << r.dump() << "\n" << rest;
    const auto msg = message_of([&] { mh::run_study(small_cec_study(), out.path(), quiet()); });
    EXPECT_CONTAINS(msg, "runs.jsonl:1: bad run record RandomSearch/F1/2/0: error -1 is negative");
}

TEST(RunHardening, OnlyThatMatchesNothingCreatesNothing) {
    TempDir t;
    auto o = quiet();
    o.only = "NoSuchThing";
    const auto msg = message_of([&] { mh::run_study(small_basic_study(), t.path() / "out", o); });
    EXPECT_CONTAINS(msg, "--only 'NoSuchThing' matches none of the 2 tasks of study b");
    EXPECT_CONTAINS(msg, "RandomSearch/sphere/2");
    EXPECT_FALSE(fs::exists(t.path() / "out"));
}

TEST(RunHardening, ThreadsAreCappedAtTheRunsToDo) {
    TempDir t;
    EXPECT_EQ(mh::run_study(small_basic_study(), t.path(), quiet(10000)).threads, 2);
}

TEST(RunHardening, TooWideABoxWritesNothing) {
    TempDir t;
    const auto s = mh::parse_study(R"({"name": "w", "algorithms": ["RandomSearch"],
        "problems": [{"suite": "basic", "functions": ["sphere"], "dims": [2], "bounds": [-1e200, 1e200]}],
        "runs": 2, "max_fes": 50, "population": 10, "seed": 1})", "w.json");
    EXPECT_CONTAINS(message_of([&] { mh::run_study(s, t.path() / "out", quiet()); }), "too wide");
    EXPECT_FALSE(fs::exists(t.path() / "out"));
}

// ---- after kills ----

pid_t dead_pid() {
    const pid_t p = ::fork();
    if (p == 0) ::_exit(0);
    int st = 0;
    ::waitpid(p, &st, 0);
    return p;
}

TEST(KillLeftovers, StaleTemporariesOfDeadProcessesAreRemoved) {
    TempDir t;
    fs::create_directories(t.path() / "figures");
    const pid_t dead = dead_pid();
    const auto stale1 = t.path() / "figures" / (".conv_F1_D10.tmp-" + std::to_string(dead) + "-3.png");
    const auto stale2 = t.path() / (".report.json.tmp-" + std::to_string(dead) + "-0");
    const auto live = t.path() / (".report.json.tmp-" + std::to_string(::getppid()) + "-0");  // a running process
    const auto mine = t.path() / (".x.tmp-" + std::to_string(::getpid()) + "-0");
    const auto other = t.path() / "figures" / ".notes.tmp-text";
    for (const auto& f : {stale1, stale2, live, mine, other}) std::ofstream(f) << "x";
    EXPECT_EQ(mh::analysis::remove_stale_temporaries(t.path()), 2u);
    EXPECT_FALSE(fs::exists(stale1));
    EXPECT_FALSE(fs::exists(stale2));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(mine));
    EXPECT_TRUE(fs::exists(other));
    // resume removes them too
    mh::run_study(small_basic_study(), t.path() / "s", quiet());
    const auto stale3 = t.path() / "s" / (".statistics.json.tmp-" + std::to_string(dead) + "-1");
    std::ofstream(stale3) << "x";
    mh::run_study(small_basic_study(), t.path() / "s", quiet());
    EXPECT_FALSE(fs::exists(stale3));
}

// A child (gnuplot in real life) of a process killed with SIGKILL dies with it.
TEST(KillLeftovers, ChildProcessesDieWithTheirParent) {
    TempDir t;
    const auto pid_file = t.path() / "child.pid";
    const pid_t parent = ::fork();
    if (parent == 0) {
        mh::analysis::run_program("/bin/sh", {"-c", "echo $$ > child.pid.tmp && mv child.pid.tmp child.pid && exec sleep 60"},
                                  t.path());
        ::_exit(0);
    }
    long child = 0;
    for (int i = 0; i < 1000 && child == 0; ++i) {  // until the child has started
        std::ifstream in(pid_file);
        if (!(in >> child)) child = 0, std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GT(child, 0);
    ::kill(parent, SIGKILL);
    int st = 0;
    ::waitpid(parent, &st, 0);
    // The orphan is killed by the kernel at once; wait until it is gone (or a zombie).
    bool gone = false;
    for (int i = 0; i < 1000 && !gone; ++i) {
        std::ifstream stat("/proc/" + std::to_string(child) + "/stat");
        std::string pid, comm, state;
        gone = !(stat >> pid >> comm >> state) || state == "Z" || state == "X";
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(gone) << "the child " << child << " outlived its killed parent";
    if (!gone) ::kill(static_cast<pid_t>(child), SIGKILL);
}

TEST(KillLeftovers, ReportTakesTheDirectoryLock) {
    TempDir t;
    mh::run_study(small_basic_study(), t.path(), quiet());
    const mh::analysis::DirectoryLock held(t.path());  // as a `mhbench run` still writing
    mh::analysis::ReportOptions o;
    o.figures = false;
    EXPECT_CONTAINS(message_of([&] { mh::analysis::write_report_outputs(t.path(), o); }),
                    "is in use by another mhbench process");
}

// ---- UAV options before anything is written or flown ----

TEST(UavOptions, CheckedBeforeAnythingIsWrittenOrFlown) {
    TempDir t;
    const auto study = mh::uav::uav_study_from_json(
        {{"kind", "uav-scenario"}, {"scenario", "scenario1"}, {"algorithms", {"EO"}}, {"missions", {1}},
         {"uavs_per_mission", 1}, {"evaluations", 60}, {"population", 10}},
        "u.json");
    const auto out = t.path() / "out";
    EXPECT_CONTAINS(message_of([&] {
                        mh::uav::run_uav_study(study, {.out = out, .progress = false, .trajectories = "EO,Nope"});
                    }),
                    "--trajectories: 'Nope' is not an algorithm of the study");
    EXPECT_CONTAINS(message_of([&] {
                        mh::uav::run_uav_study(study, {.out = out, .progress = false, .paper_tables = "nope.json"});
                    }),
                    "--paper-tables nope.json: no such file");
    const auto pursuit = mh::uav::uav_study_from_json({{"kind", "uav-pursuit"}, {"algorithms", {"EO"}}}, "p.json");
    EXPECT_CONTAINS(message_of([&] { mh::uav::run_uav_study(pursuit, {.out = out, .progress = false, .shard = 0, .shards = 2}); }),
                    "it has no shards");
    EXPECT_FALSE(fs::exists(out));
}

// The world a UAV study flew over is recorded (DIR/world.json, the DGM
// checksums); a resume over another world is refused, naming both.
TEST(UavWorld, AResumeOverAnotherWorldIsRefused) {
    TempDir t;
    const auto study = mh::uav::uav_study_from_json(
        {{"kind", "uav-scenario"}, {"scenario", "scenario1"}, {"algorithms", {"EO"}}, {"missions", {1}},
         {"uavs_per_mission", 1}, {"evaluations", 60}, {"population", 10}},
        "u.json");
    const mh::uav::UavRunOptions o{.out = t.path() / "out", .progress = false, .figures = false};
    mh::uav::run_uav_study(study, o);
    const auto file = t.path() / "out" / "world.json";
    json world = json::parse(std::ifstream(file));
    ASSERT_TRUE(world.contains("physical") && world.contains("planning"));
    const std::string ours = world["physical"].get<std::string>();
    world["physical"] = "0000000000000000";
    std::ofstream(file) << world.dump(2) << "\n";
    const auto msg = message_of([&] { mh::uav::run_uav_study(study, o); });
    EXPECT_CONTAINS(msg, "refusing to resume: the flights in " + (t.path() / "out").string() + " were flown over another world");
    EXPECT_CONTAINS(msg, "0000000000000000");
    EXPECT_CONTAINS(msg, ours);
}

// ---- the command line ----

mh::test::CommandResult mhbench(const std::string& args) { return mh::test::run_mhbench(args); }

class CommandLine : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::exists(mh::test::mhbench_path())) GTEST_SKIP() << "build the mhbench target first";
    }
};

TEST_F(CommandLine, UnknownWordsAreNamed) {
    auto r = mhbench("frobnicate");
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "mhbench: unknown command 'frobnicate' (commands: list, describe, run");
    r = mhbench("list foo");
    EXPECT_CONTAINS(r.output, "mhbench list: unknown command 'foo' (commands: algorithms, problems");
}

TEST_F(CommandLine, RangesAreReadable) {
    for (const char* args : {"run --threads -1 --out /nonexistent/x", "uav figures /nonexistent --terrain-step 0",
                             "check cec2022 --tolerance -1", "check cec2022 --tolerance nan",
                             "eval --problem basic:sphere --dim 1000000000"}) {
        const auto r = mhbench(args);
        EXPECT_NE(r.status, 0) << args;
        EXPECT_CONTAINS(r.output, " is not in ");
        EXPECT_EQ(r.output.find("1797693"), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("points within"), std::string::npos) << "a bad option reported as a check result";
    }
}

TEST_F(CommandLine, ControlCharactersAreEscaped) {
    // (popen's /bin/sh: printf makes the newline and the escape byte)
    const auto r = mhbench("run --algorithms \"$(printf 'Random\\nSearch\\033[2J')\" --problems basic:sphere --dims 2 "
                           "--runs 2 --max-fes 100 --population 10 --seed 1 --dry-run");
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "unknown algorithm 'Random\\nSearch\\x1b[2J'");
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

}  // namespace
