// Issue 15 (a hostile trial), the reading side: every JSON input goes through
// one reader (duplicate keys, depth, size, number overflow), study files
// refuse repeated list entries and boxes the functions overflow on, reports
// are checked against their own invariants, published tables refuse unknown
// fields, `mhbench eval` reads points as a stream, and echoed text is escaped.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <sstream>
#include <streambuf>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/io/json_input.hpp"
#include "experiments/io/point_io.hpp"
#include "experiments/analysis/published_table.hpp"
#include "experiments/analysis/report_reader.hpp"
#include "experiments/study/study.hpp"
#include "experiments/uav/uav_experiment.hpp"
#include "optimizers/printable.hpp"
#include "tests/support/cec2022_test_data.hpp"
#include "tests/support/expect_message.hpp"
#include "tests/support/report_fixture.hpp"

namespace {

using mh::test::TempDir;
using nlohmann::json;

using mh::test::message_of;

const std::string kStudy = R"({"name": "h", "algorithms": ["RandomSearch"],
 "problems": [{"suite": "basic", "functions": ["sphere"], "dims": [2]}],
 "runs": 2, "max_fes": 200, "population": 10, "seed": 1})";

std::string with(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

// ---- the one JSON reader ----

TEST(JsonReader, DuplicateKeysAreRefusedNamingBothLines) {
    const auto msg = message_of([] { mh::analysis::parse_json("{\n \"runs\": 3,\n \"runs\": 4\n}", "s.json"); });
    EXPECT_CONTAINS(msg, "s.json:3:2: key \"runs\" is given twice in one object (lines 2 and 3)");
    // the same key spelled with an escape is the same key; in two objects it is no repeat
    EXPECT_CONTAINS(message_of([] { mh::analysis::parse_json(R"({"a": 1, "\u0061": 2})", "t"); }), "key \"a\" is given twice");
    EXPECT_NO_THROW(mh::analysis::parse_json(R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 1}, {"x": 2}]})", "t"));
    // through a study file: the study's runs would otherwise be 4 silently
    EXPECT_CONTAINS(message_of([] { mh::parse_study(with(kStudy, "\"runs\": 2,", "\"runs\": 3,\n \"runs\": 4,"), "d.json"); }),
                    "d.json:4:2: key \"runs\" is given twice in one object (lines 3 and 4)");
}

TEST(JsonReader, DepthSizeAndNumberRange) {
    // 5 MB of '[' ends at the 65th, not after gigabytes of nested arrays
    const std::string deep(5'000'000, '[');
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_json(deep, "deep.json"); }),
                    "deep.json:1:65: nested deeper than 64 levels");
    EXPECT_NO_THROW(mh::analysis::parse_json(std::string(64, '[') + std::string(64, ']'), "ok"));
    const std::string big = "{\"name\": \"" + std::string(17u << 20, 'x') + "\"}";
    EXPECT_CONTAINS(message_of([&] { mh::parse_study(big, "big.json"); }), "big.json: ");
    EXPECT_CONTAINS(message_of([&] { mh::parse_study(big, "big.json"); }), "more than the 16 MiB");
    // -1e400 names file, line and column instead of nlohmann's bare out_of_range
    EXPECT_CONTAINS(message_of([] { mh::parse_study(with(kStudy, "\"seed\": 1", "\"seed\":\n -1e400"), "o.json"); }),
                    "o.json:4:2: the number -1e400 is out of the range of a double");
    EXPECT_NO_THROW(mh::analysis::parse_json("[1e-400, 1.7e308]", "t"));  // underflow to 0 is a number
}

TEST(JsonReader, FilesThatAreNotFiles) {
    TempDir t;
    auto msg = message_of([&] { mh::load_study(t.path()); });
    EXPECT_CONTAINS(msg, t.path().string() + ": is a directory, not a file");
    msg = message_of([&] { mh::load_study(t.path() / "none.json"); });
    EXPECT_CONTAINS(msg, "none.json: cannot open the file");
    t.write("nul.json", std::string("{\"name\": \"a\0b\"}", 15));
    msg = message_of([&] { mh::load_study(t.path() / "nul.json"); });
    EXPECT_CONTAINS(msg, "nul.json:1:");
    for (char c : msg) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << "raw control byte in: " << msg;
}

// ---- study files ----

TEST(StudyHardening, RepeatedListEntriesAreRefused) {
    EXPECT_CONTAINS(message_of([] { mh::parse_study(with(kStudy, "\"dims\": [2]", "\"dims\": [10, 10]"), "s.json"); }),
                    "field 'problems[0].dims[1]': 10 is given twice (entries 0 and 1)");
    EXPECT_CONTAINS(message_of([] { mh::parse_study(with(kStudy, "\"seed\": 1", "\"seed\": 1, \"checkpoints\": [10, 20, 10]"), "s.json"); }),
                    "field 'checkpoints[2]': 10 is given twice");
    EXPECT_CONTAINS(message_of([] {
                        mh::parse_study(with(kStudy, "[\"sphere\"]", "[\"sphere\", \"rastrigin\", \"sphere\"]"), "s.json");
                    }),
                    "field 'problems[0].functions[2]': 'sphere' is given twice");
    const json uav = {{"kind", "uav-scenario"}, {"scenario", "scenario1"}, {"algorithms", {"EO"}}, {"missions", {1, 1}}};
    EXPECT_CONTAINS(message_of([&] { mh::uav::uav_study_from_json(uav, "u.json"); }), "mission 1 is given twice");
}

TEST(StudyHardening, AUavFileWithoutKindSaysSo) {
    const auto msg = message_of([] {
        mh::parse_study(R"({"name": "u", "scenario": "scenario1", "algorithms": ["EO"], "missions": [1]})", "u.json");
    });
    EXPECT_CONTAINS(msg, "u.json:1: field 'scenario': 'scenario' is a field of UAV studies");
    EXPECT_CONTAINS(msg, "\"kind\": \"uav-scenario\"");
}

TEST(StudyHardening, BoxesTheFunctionOverflowsOnAreRefusedUpFront) {
    // [-1e200, 1e200]: the points are finite, the sphere's values are not
    auto s = mh::parse_study(with(kStudy, "\"dims\": [2]", "\"dims\": [2], \"bounds\": [-1e200, 1e200]"), "w.json");
    auto msg = message_of([&] { mh::validate_study(s, {}); });
    EXPECT_CONTAINS(msg, "problem 'sphere' (basic:sphere) at D = 2");
    EXPECT_CONTAINS(msg, "too wide: the function's value at the lower corner is inf");
    // [-1e308, 1e308]: even a uniform sample of the box overflows
    s = mh::parse_study(with(kStudy, "\"dims\": [2]", "\"dims\": [2], \"bounds\": [-1e308, 1e308]"), "w.json");
    EXPECT_CONTAINS(message_of([&] { mh::validate_study(s, {}); }), "wider than a double holds");
    s = mh::parse_study(with(kStudy, "\"dims\": [2]", "\"dims\": [2], \"bounds\": [-1e100, 1e100]"), "w.json");
    EXPECT_NO_THROW(mh::validate_study(s, {}));
}

TEST(StudyHardening, LabelsWithControlCharactersAreShownEscaped) {
    const auto msg = message_of([] {
        mh::parse_study(with(kStudy, "[\"RandomSearch\"]", "[{\"name\": \"RandomSearch\", \"label\": \"a\\nb\\u001b[2J\"}]"),
                        "l.json");
    });
    EXPECT_CONTAINS(msg, "label 'a\\nb\\x1b[2J' contains '\\n'");
    EXPECT_EQ(msg.find('\n'), std::string::npos);
}

// ---- report invariants ----

json fixture_report() {
    return mh::test::make_report_json({"A"}, {"P"}, {{.algorithm = "A", .problem = "P", .errors = {1, 2, 4}, .optimum = 300}},
                                      std::nullopt, 3);
}

TEST(ReportInvariants, TheFixtureReads) { EXPECT_NO_THROW(mh::analysis::parse_report(fixture_report(), "r.json")); }

TEST(ReportInvariants, SummaryMustDescribeTheRuns) {
    json r = fixture_report();
    r["results"][0]["runs"].erase(2);  // runs cut, summary kept
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_report(r, "r.json"); }),
                    "r.json: results[0].summary.n: 3 runs, but the result has 2");
    r = fixture_report();
    r["results"][0]["summary"]["mean"] = 2.0;
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_report(r, "r.json"); }), "summary.mean: 2 is not the mean");
    r = fixture_report();
    r["results"][0]["summary"]["max"] = 5.0;
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_report(r, "r.json"); }), "summary.max: 5 is not the largest");
}

TEST(ReportInvariants, ErrorIsBestMinusOptimumAndNotNegative) {
    json r = fixture_report();
    r["results"][0]["runs"][1]["error"] = -1;
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_report(r, "r.json"); }),
                    "results[0].runs[1].error: -1 is negative: the best value 302 lies below the optimum 300");
    r = fixture_report();
    r["results"][0]["runs"][1]["error"] = 7;
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_report(r, "r.json"); }),
                    "results[0].runs[1].error: 7 is not best_value - optimum = 302 - 300 = 2");
    r = fixture_report();
    r["results"][0]["runs"][2]["run"] = 0;
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_report(r, "r.json"); }), "runs[2].run: run 0 is given twice");
    r = fixture_report();
    r["results"] = json::array();
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_report(r, "r.json"); }), "r.json: results: no results");
}

// ---- published tables ----

TEST(PublishedTableHardening, UnknownFieldsAreRefused) {
    json t = {{"functions", {"F1"}}, {"runs", 30}, {"mean", {{"A", {1.0}}}}, {"std", {{"A", {0.5}}}}};
    EXPECT_NO_THROW(mh::analysis::parse_published_table(t, "t.json"));
    t["means"] = t["mean"];
    EXPECT_CONTAINS(message_of([&] { mh::analysis::parse_published_table(t, "t.json"); }),
                    "t.json: means: unknown field 'means' (did you mean 'mean'?");
}

// ---- mhbench eval's points: a stream ----

// A stream buffer over a text that says nothing more is waiting after each
// line, as a pipe whose writer has not written the next line yet.
class Trickle : public std::streambuf {
public:
    explicit Trickle(std::string text) : text_(std::move(text)) { setg(text_.data(), text_.data(), text_.data()); }

protected:
    int_type underflow() override {
        if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
        char* next = egptr();
        if (next == text_.data() + text_.size()) return traits_type::eof();
        char* end = std::find(next, text_.data() + text_.size(), '\n');
        setg(next, next, end == text_.data() + text_.size() ? end : end + 1);
        return traits_type::to_int_type(*gptr());
    }
    std::streamsize showmanyc() override { return gptr() < egptr() ? egptr() - gptr() : 0; }

private:
    std::string text_;
};

TEST(PointStream, ValuesComeAsTheInputDoes) {
    Trickle buf("1 2\n3 4\n5 6\n");
    std::istream in(&buf);
    mh::PointReader reader(in, "<stdin>", 2);
    std::vector<double> xs;
    EXPECT_EQ(reader.read(xs, 1024), 1u);  // not 1024: the next line has not come yet
    EXPECT_EQ(xs, (std::vector<double>{1, 2}));
    EXPECT_EQ(reader.read(xs, 1024), 1u);
    EXPECT_EQ(reader.read(xs, 1024), 1u);
    EXPECT_EQ(reader.read(xs, 1024), 0u);
    EXPECT_EQ(xs, (std::vector<double>{1, 2, 3, 4, 5, 6}));
    std::istringstream all("1 2\n3 4\n5 6\n");  // a file: everything is waiting
    mh::PointReader file_reader(all, "p.txt", 2);
    xs.clear();
    EXPECT_EQ(file_reader.read(xs, 1024), 3u);
}

TEST(PointStream, DimensionCapLongLinesAndBinary) {
    std::istringstream in;
    EXPECT_CONTAINS(message_of([&] { mh::PointReader(in, "p", 1000000000); }), "--dim 1000000000: expected a dimension from 1 to 1000000");
    std::istringstream endless(std::string(1 << 20, '1'));  // one line, no end in sight
    mh::PointReader r(endless, "p.txt", 2);
    std::vector<double> xs;
    EXPECT_CONTAINS(message_of([&] { r.read(xs, 10); }), "p.txt:1: line longer than 4224 bytes");
    std::istringstream nul(std::string("0 0\n1\0" "2 3\n", 9));
    mh::PointReader rn(nul, "nul.txt", 2);
    const auto msg = message_of([&] { while (rn.read(xs, 10) > 0) {} });
    EXPECT_CONTAINS(msg, "nul.txt:2: coordinate 1 '1\\02' is not a number");
}

TEST(Printable, EscapesControlAndBinaryKeepsUtf8) {
    EXPECT_EQ(mh::printable("a\nb\tc\r\x1b[0m"), "a\\nb\\tc\\r\\x1b[0m");
    EXPECT_EQ(mh::printable(std::string("x\0y", 3)), "x\\0y");
    EXPECT_EQ(mh::printable("\xff\xfe"), "\\xff\\xfe");
    EXPECT_EQ(mh::printable("\xce\xb1-\xe2\x82\xac"), "\xce\xb1-\xe2\x82\xac");  // alpha, euro sign
    EXPECT_EQ(mh::printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");                // a UTF-16 surrogate is no UTF-8
    EXPECT_EQ(mh::printable("\xc2\x9b" "31m \xc2\xa0"), "\\xc2\\x9b31m \xc2\xa0");   // C1 CSI escaped, no-break space kept
    EXPECT_EQ(mh::printable(std::string(300, 'a'), 10), std::string(10, 'a') + "... (300 bytes)");
}

}  // namespace
