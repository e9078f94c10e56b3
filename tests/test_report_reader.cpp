// report.json reader: a good fixture round-trips, and every error names the
// file and the field (or the file, line and column for malformed JSON).
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "experiments/analysis/report_reader.hpp"
#include "tests/support/report_fixture.hpp"

namespace mh::analysis {
namespace {

nlohmann::json good() {
    mh::test::FixtureResult a{"A", "F1", 10, {1, 2, 3}, 300, {10, 20}, {5, 2}};
    mh::test::FixtureResult b{"B", "F1", 10, {4, 5, 6}, 300, {}, {}};
    return mh::test::make_report_json({"A", "B"}, {"F1"}, {a, b}, std::string("B"), 3);
}

// The message of the exception thrown by reading `text` as DIR/report.json.
std::string error_of(const std::string& text, const std::string& name) {
    const auto dir = mh::test::fresh_test_dir(name);
    mh::test::write_text(dir / "report.json", text);
    try {
        read_report(dir);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

std::string field_error(const std::function<void(nlohmann::json&)>& edit, const std::string& name) {
    nlohmann::json j = good();
    edit(j);
    return error_of(j.dump(1), name);
}

TEST(ReportReader, ReadsTheFixture) {
    const auto dir = mh::test::fresh_test_dir("good");
    mh::test::write_text(dir / "report.json", good().dump(2));
    const Report r = read_report(dir);
    EXPECT_EQ(r.source, (dir / "report.json").string());
    EXPECT_EQ(r.study.name, "fixture");
    EXPECT_EQ(r.study.algorithms, (std::vector<std::string>{"A", "B"}));
    EXPECT_EQ(r.study.reference, std::optional<std::string>("B"));
    EXPECT_EQ(r.study.runs, 3);
    ASSERT_EQ(r.results.size(), 2u);
    const ResultRecord* a = r.find("A", "F1", 10);
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->errors(), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(a->best_values(), (std::vector<double>{301, 302, 303}));
    EXPECT_EQ(a->optimum, std::optional<double>(300));
    EXPECT_DOUBLE_EQ(a->summary.mean, 2.0);
    EXPECT_DOUBLE_EQ(a->summary.std, 1.0);
    EXPECT_EQ(a->summary.n, 3u);
    EXPECT_EQ(a->convergence.fes, (std::vector<double>{10, 20}));
    EXPECT_EQ(a->convergence.mean, (std::vector<double>{5, 2}));
    EXPECT_EQ(r.dims(), (std::vector<int>{10}));
    EXPECT_EQ(r.problems_at(10), (std::vector<std::string>{"F1"}));
    EXPECT_EQ(r.find("A", "F1", 20), nullptr);
    // the file itself may be given too
    EXPECT_EQ(read_report(dir / "report.json").results.size(), 2u);
}

TEST(ReportReader, MissingReport) {
    const auto dir = mh::test::fresh_test_dir("missing");
    try {
        read_report(dir);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir / "report.json").string() + ": no such file (run `mhbench run` first, or give the study directory)");
    }
}

TEST(ReportReader, MissingDirectory) {
    const auto dir = mh::test::fresh_test_dir("nodir") / "absent";
    try {
        read_report(dir);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir / "report.json").string() + ": no such file (run `mhbench run` first, or give the study directory)");
    }
}

TEST(ReportReader, MalformedJsonGivesLineAndColumn) {
    const std::string msg = error_of("{\n  \"format\": \"mhbench-report\",\n  \"version\": 1,,\n}", "malformed");
    // line 3 is `  "version": 1,,`: two spaces, 9 characters of key, colon, space, 1, comma (column 15); the second comma is column 16
    EXPECT_NE(msg.find("report.json:3:16: malformed JSON: syntax error while parsing object key"), std::string::npos) << msg;
}

TEST(ReportReader, MissingField) {
    const std::string msg = field_error([](nlohmann::json& j) { j["results"][1]["runs"][2].erase("error"); }, "nofield");
    EXPECT_NE(msg.find("report.json: results[1].runs[2].error: missing field"), std::string::npos) << msg;
}

TEST(ReportReader, WrongType) {
    const std::string msg = field_error([](nlohmann::json& j) { j["results"][0]["runs"][0]["error"] = "12"; }, "type");
    EXPECT_NE(msg.find("report.json: results[0].runs[0].error: expected a number, found a string"), std::string::npos) << msg;
    const std::string dim = field_error([](nlohmann::json& j) { j["results"][0]["dim"] = 10.5; }, "dim");
    EXPECT_NE(dim.find("results[0].dim: expected an integer, found a fraction"), std::string::npos) << dim;
}

TEST(ReportReader, WrongFormatOrVersion) {
    const std::string f = field_error([](nlohmann::json& j) { j["format"] = "other"; }, "format");
    EXPECT_NE(f.find("report.json: format: expected \"mhbench-report\", found \"other\""), std::string::npos) << f;
    const std::string v = field_error([](nlohmann::json& j) { j["version"] = 2; }, "version");
    EXPECT_NE(v.find("report.json: version: unsupported version 2"), std::string::npos) << v;
    const std::string top = error_of("[1, 2]", "array");
    EXPECT_NE(top.find("report.json: (top level): expected an object, found an array"), std::string::npos) << top;
}

TEST(ReportReader, InconsistentContent) {
    const std::string label = field_error([](nlohmann::json& j) { j["results"][1]["algorithm"] = "Z"; }, "label");
    EXPECT_NE(label.find("results[1].algorithm: \"Z\" is not an algorithm label of the study"), std::string::npos) << label;
    const std::string dup = field_error([](nlohmann::json& j) { j["results"][1]["algorithm"] = "A"; }, "dup");
    EXPECT_NE(dup.find("results[1]: duplicate result for A on F1 D=10"), std::string::npos) << dup;
    const std::string ref = field_error([](nlohmann::json& j) { j["study"]["reference"] = "Q"; }, "ref");
    EXPECT_NE(ref.find("study.reference: \"Q\" is not an algorithm label of the study"), std::string::npos) << ref;
    const std::string conv = field_error([](nlohmann::json& j) { j["results"][0]["convergence"]["mean"] = {1.0}; }, "conv");
    EXPECT_NE(conv.find("results[0].convergence.mean: has 1 values but fes has 2"), std::string::npos) << conv;
    const std::string runs = field_error([](nlohmann::json& j) { j["results"][0]["runs"] = nlohmann::json::array(); }, "runs");
    EXPECT_NE(runs.find("results[0].runs: no runs"), std::string::npos) << runs;
}

}  // namespace
}  // namespace mh::analysis
