// Issue 15 (a hostile trial) on inputs that came after it: the data
// fingerprint of a study that grows or shrinks, and the one JSON reader for
// the competition's side-cars, the leaderboard's inputs and the UAV run log.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/competition/leaderboard.hpp"
#include "experiments/competition/sidecar.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/study/study.hpp"
#include "experiments/uav/uav_runlog.hpp"
#include "tests/support/cec2022_test_data.hpp"
#include "tests/support/expect_message.hpp"
#include "tests/support/test_problems.hpp"

namespace {

namespace fs = std::filesystem;
using mh::test::message_of;
using mh::test::TempDir;
using nlohmann::json;

mh::RunOptions quiet(const fs::path& data) {
    mh::RunOptions o;
    o.threads = 1;
    o.progress = false;
    o.message = [](const std::string&) {};
    o.problem_options.data_dir = data;
    return o;
}

mh::Study cec_study(const std::string& functions) {
    return mh::parse_study(R"({"name": "c", "algorithms": ["RandomSearch"],
        "problems": [{"suite": "cec2022", "functions": [)" + functions + R"(], "dims": [2]}],
        "runs": 2, "max_fes": 50, "population": 10, "seed": 1})", "c.json");
}

using OtherData = mh::test::OtherCec2022Data;

json inputs_of(const fs::path& dir) {
    const json j = json::parse(std::ifstream(dir / "study.json"));
    return j.value("inputs", json::array());
}

// A study that shrinks hides runs but keeps them (study/growth.hpp): the
// record of the data they read stays too, so putting the problem back on
// other data is refused instead of mixing two data sets in one report.
TEST(GrowthInputs, AShrunkStudyKeepsTheDataRecordOfItsHiddenRuns) {
    TempDir out;
    OtherData other;
    const auto official = mh::test::cec2022_data_dir();
    mh::run_study(cec_study(R"("F1", "F2")"), out.path(), quiet(official));
    ASSERT_EQ(inputs_of(out.path()).size(), 2u);
    mh::run_study(cec_study(R"("F2")"), out.path(), quiet(official));  // F1 hidden, its runs kept
    ASSERT_EQ(inputs_of(out.path()).size(), 2u);
    EXPECT_EQ(inputs_of(out.path())[1]["problem"], "cec2022:F1");
    const auto msg = message_of([&] { mh::run_study(cec_study(R"("F1", "F2")"), out.path(), quiet(other.path())); });
    EXPECT_CONTAINS(msg, "refusing to resume study c");
    EXPECT_CONTAINS(msg, "cec2022:F1 at D = 2: " + (official / "shift_data_1.txt").string());
    EXPECT_CONTAINS(msg, (other.path() / "shift_data_1.txt").string());
    // a grown study on the same data runs on
    EXPECT_TRUE(mh::run_study(cec_study(R"("F1", "F2", "F3")"), out.path(), quiet(official)).report_written);
    EXPECT_EQ(inputs_of(out.path()).size(), 3u);
}

// Folders of different problems merge into their union (study/growth.hpp);
// the union's data record holds every folder's, and a folder that read other
// data for a problem another folder has is refused.
TEST(GrowthInputs, AMergeKeepsEveryFoldersDataAndRefusesOtherData) {
    TempDir a, b, c, m;
    OtherData other;
    const auto official = mh::test::cec2022_data_dir();
    mh::run_study(cec_study(R"("F1")"), a.path(), quiet(official));
    mh::run_study(cec_study(R"("F2")"), b.path(), quiet(official));
    mh::merge_studies({a.path(), b.path()}, m.path() / "ab");
    EXPECT_EQ(inputs_of(m.path() / "ab").size(), 2u);
    mh::run_study(cec_study(R"("F1", "F3")"), c.path(), quiet(other.path()));
    const auto msg = message_of([&] { mh::merge_studies({a.path(), c.path()}, m.path() / "ac"); });
    EXPECT_CONTAINS(msg, "ran the study on different data");
    EXPECT_CONTAINS(msg, (other.path() / "shift_data_1.txt").string());
    EXPECT_FALSE(fs::exists(m.path() / "ac"));
}

// The competition's side-cars and the leaderboard's inputs go through the one
// JSON reader: a key given twice names both lines instead of the last winning.
TEST(CompetitionInputs, ARepeatedKeyInASidecarIsRefusedWithBothLines) {
    TempDir t;
    const auto file = t.path() / "x.cec2022.json";
    t.write("x.cec2022.json", "{\n\"entry\": \"x\",\n\"entry\": \"y\"\n}\n");
    const auto msg = message_of([&] { (void)mh::competition::read_sidecar(file); });
    EXPECT_CONTAINS(msg, file.string() + ":3:");
    EXPECT_CONTAINS(msg, "key \"entry\" is given twice in one object (lines 2 and 3)");
}

TEST(CompetitionInputs, ARepeatedKeyInTheLeaderboardsInputsIsRefusedWithBothLines) {
    TempDir t;
    t.write("final_errors.json", "{\n\"entries\": {},\n\"entries\": {}\n}\n");
    t.write("ranking_official.json", "{}\n");
    const auto msg = message_of([&] { (void)mh::competition::load_submitted(t.path()); });
    EXPECT_CONTAINS(msg, (t.path() / "final_errors.json").string() + ":3:");
    EXPECT_CONTAINS(msg, "key \"entries\" is given twice");
}

// A whole line of the UAV run log with a repeated key is an error naming the
// line (not a record whose last key silently wins); a torn last line is cut.
TEST(UavRunLog, ARepeatedKeyIsRefusedNamingTheLine) {
    TempDir t;
    const auto file = t.path() / "flights.jsonl";
    t.write("flights.jsonl", "{\"key\": \"a\"}\n{\"key\": \"b\", \"key\": \"c\"}\n{\"key\": \"d\"}\n");
    const auto msg = message_of([&] { (void)mh::uav::read_log(file); });
    EXPECT_CONTAINS(msg, file.string() + ": line 2: not a JSON record");
    EXPECT_CONTAINS(msg, "key \"key\" is given twice");
    t.write("flights.jsonl", "{\"key\": \"a\"}\n{\"key\": \"b\", \"ke\n");
    EXPECT_EQ(mh::uav::read_log(file).size(), 1u);
}

}  // namespace
