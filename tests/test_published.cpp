// compare-published: the published-table reader (and its error messages), the
// label map, Welch's test per cell against hand-worked values, the rounding
// allowance and the written comparison.md / comparison.json.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/analysis/published.hpp"
#include "experiments/analysis/placement.hpp"
#include "experiments/analysis/published_table.hpp"
#include "experiments/analysis/tables.hpp"
#include "experiments/analysis/report_outputs.hpp"
#include "experiments/analysis/report_reader.hpp"
#include "tests/support/report_fixture.hpp"
#include "tests/support/test_problems.hpp"

namespace mh::analysis {
namespace {

// Our study: Ours1 and B on F1 (optimum 300) and F2 (optimum 400), 4 runs each.
Report our_report() {
    using mh::test::FixtureResult;
    std::vector<FixtureResult> r{
        {"Ours1", "F1", 10, {0, 0, 0, 0}, 300, {}, {}},
        {"Ours1", "F2", 10, {5, 6, 7, 8}, 400, {}, {}},
        {"B", "F1", 10, {1, 2, 3, 4}, 300, {}, {}},
        {"B", "F2", 10, {10.0002, 10.0002, 10.0002, 10.0002}, 400, {}, {}},
    };
    return parse_report(mh::test::make_report_json({"Ours1", "B"}, {"F1", "F2"}, r, std::nullopt, 4), "ours/report.json");
}

// Published objective values (bias 300, 400), 10 runs; means printed with 3 decimals.
nlohmann::json published_json() {
    return {{"description", "test table"}, {"functions", {"F1", "F2"}}, {"bias", {300, 400}}, {"dimension", 10}, {"runs", 10},
            {"mean", {{"Theirs1", {300.125, 406.0}}, {"B", {300.5, 410.0}}, {"Other", {301.0, 401.0}}}},
            {"std", {{"Theirs1", {0.05, 1.5}}, {"B", {1.0, 1e-9}}, {"Other", {1.0, 1.0}}}}};
}

const CellComparison& cell(const Comparison& c, const std::string& fn, const std::string& theirs) {
    for (const auto& x : c.cells)
        if (x.function == fn && x.published_algorithm == theirs) return x;
    throw std::runtime_error("no cell " + fn + " " + theirs);
}

TEST(PublishedTable, ReadsAndInfersRounding) {
    const PublishedTable t = parse_published_table(published_json(), "paper.json");
    EXPECT_EQ(t.functions, (std::vector<std::string>{"F1", "F2"}));
    EXPECT_EQ(t.runs, 10);
    EXPECT_EQ(t.dimension, std::optional<int>(10));
    ASSERT_TRUE(t.bias.has_value());
    EXPECT_EQ(t.mean.at("B"), (std::vector<double>{300.5, 410.0}));
    EXPECT_DOUBLE_EQ(t.mean_rounding, 0.0005);  // 300.125 has 3 decimals
}

std::string table_error(const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = published_json();
    edit(j);
    try {
        parse_published_table(j, "paper.json");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

// The seed paper's Tables 2 and 3 as shipped in ../shared (read, never committed).
TEST(PublishedTable, ReadsTheSeedPaperTable) {
    const std::filesystem::path file = std::filesystem::path(mh::test::shared_dir()) / "paper" / "cec2022_10d_table2_table3.json";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " not found (set MHBENCH_SHARED)";
    const PublishedTable t = read_published_table(file);
    EXPECT_EQ(t.functions.size(), 12u);
    EXPECT_EQ(t.functions.front(), "F1");
    EXPECT_EQ(t.runs, 30);
    EXPECT_EQ(t.dimension, std::optional<int>(10));
    ASSERT_TRUE(t.bias.has_value());
    EXPECT_EQ(t.bias->at(10), 2600.0);
    EXPECT_EQ(t.mean.size(), 10u);
    EXPECT_DOUBLE_EQ(t.mean.at("SiMIDCS").at(0), 300.45);   // Table 2, SiMIDCS, F1
    EXPECT_DOUBLE_EQ(t.std.at("DCS").at(5), 1809.0);        // Table 3, DCS, F6: 1.809E+03
    EXPECT_DOUBLE_EQ(t.mean_rounding, 0.0005);              // Table 2 prints 3 decimals
}

TEST(PublishedTable, ErrorsNameTheField) {
    EXPECT_EQ(table_error([](nlohmann::json& j) { j.erase("runs"); }), "paper.json: runs: missing field");
    EXPECT_EQ(table_error([](nlohmann::json& j) { j["mean"]["B"] = {1.0}; }),
              "paper.json: mean.B: has 1 values but there are 2 functions");
    EXPECT_EQ(table_error([](nlohmann::json& j) { j["std"]["B"][1] = "x"; }),
              "paper.json: std.B[1]: expected a number, found a string");
    EXPECT_EQ(table_error([](nlohmann::json& j) { j["std"].erase("Other"); }),
              "paper.json: std: no values for \"Other\" (which has means)");
    EXPECT_EQ(table_error([](nlohmann::json& j) { j["std"]["B"][0] = -1.0; }), "paper.json: std.B[0]: negative standard deviation");
    EXPECT_EQ(table_error([](nlohmann::json& j) { j["functions"] = "F1"; }), "paper.json: functions: expected an array, found a string");
    EXPECT_EQ(table_error([](nlohmann::json& j) { j["bias"] = {1.0}; }), "paper.json: bias: has 1 values but there are 2 functions");
}

TEST(PublishedTable, MissingAndMalformedFiles) {
    const auto dir = mh::test::fresh_test_dir("files");
    try {
        read_published_table(dir / "none.json");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "none.json").string() + ": no such file");
    }
    mh::test::write_text(dir / "bad.json", "{\"functions\": [\"F1\"\n");
    try {
        read_published_table(dir / "bad.json");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "bad.json").string() + ":2:1: malformed JSON"), std::string::npos) << e.what();
    }
}

TEST(LabelMap, Parses) {
    EXPECT_EQ(parse_label_map("a=b, c = d"), (std::map<std::string, std::string>{{"a", "b"}, {"c", "d"}}));
    EXPECT_TRUE(parse_label_map("").empty());
    EXPECT_THROW(parse_label_map("a"), std::invalid_argument);
    EXPECT_THROW(parse_label_map("a=b,a=c"), std::invalid_argument);
    try {
        parse_label_map("x=y,=z");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "--map: \"=z\" is not of the form ours=theirs");
    }
}

TEST(Compare, WelchPerCell) {
    const Comparison c = compare_with_published(our_report(), parse_published_table(published_json(), "paper.json"),
                                                {{"Ours1", "Theirs1"}}, 0.01);
    EXPECT_EQ(c.values, "objective");
    EXPECT_EQ(c.dim, 10);
    // B on F1: ours 301..304: mean 302.5, s^2 = 5/3, n = 4; published 300.5, 1.0, n = 10.
    // a = 5/12, b = 0.1, t = 2/sqrt(31/60) = 2.7824333746, df = (31/60)^2/(a^2/3 + b^2/9) = 4.5259026688;
    // p = 1 - 2 * integral_0^t of the t(df) density (Simpson, 400000 intervals) = 0.0432879127.
    const CellComparison& b1 = cell(c, "F1", "B");
    EXPECT_TRUE(b1.have_ours);
    EXPECT_EQ(b1.our_algorithm, "B");
    EXPECT_DOUBLE_EQ(b1.our_mean, 302.5);
    EXPECT_EQ(b1.our_n, 4u);
    EXPECT_NEAR(b1.welch.t, 2.7824333745610095, 1e-9);
    EXPECT_NEAR(b1.welch.df, 4.525902668759811, 1e-9);
    EXPECT_NEAR(b1.welch.p, 0.043287912682495766, 1e-8);
    EXPECT_TRUE(b1.consistent);  // p >= 0.01
    // Ours1 (mapped to Theirs1) on F1: ours 300 exactly, std 0; published 300.125, 0.05, n = 10:
    // t = -0.125/sqrt(0.0025/10) = -7.9056941504, df = 9, p = 2.4331368e-5 (same integration): inconsistent.
    const CellComparison& o1 = cell(c, "F1", "Theirs1");
    EXPECT_EQ(o1.our_algorithm, "Ours1");
    EXPECT_NEAR(o1.welch.t, -7.905694150420949, 1e-9);
    EXPECT_NEAR(o1.welch.df, 9.0, 1e-12);
    EXPECT_NEAR(o1.welch.p, 2.433136763724253e-05, 1e-10);
    EXPECT_FALSE(o1.consistent);
    // B on F2: ours 410.0002 in every run, published 410.0 with std 1e-9: t is huge and p ~ 0,
    // but the difference 0.0002 is within half the printed last digit (0.0005): consistent.
    const CellComparison& b2 = cell(c, "F2", "B");
    EXPECT_LT(b2.welch.p, 1e-12);
    EXPECT_TRUE(b2.within_rounding);
    EXPECT_TRUE(b2.consistent);
    // "Other" has no counterpart of ours.
    const CellComparison& other = cell(c, "F1", "Other");
    EXPECT_FALSE(other.have_ours);
    EXPECT_EQ(other.note, "no algorithm of ours has this label (use --map)");
    EXPECT_EQ(c.consistent + c.inconsistent, 4);
    EXPECT_EQ(c.missing, 2);
    // rows: our study order (Ours1 -> Theirs1, B), then the rest
    EXPECT_EQ(c.cells[0].published_algorithm, "Theirs1");
    EXPECT_EQ(c.cells[1].published_algorithm, "B");
    EXPECT_EQ(c.cells[2].published_algorithm, "Other");
}

TEST(Compare, ErrorsComparesWhenNoBias) {
    nlohmann::json j = published_json();
    j.erase("bias");
    const Comparison c = compare_with_published(our_report(), parse_published_table(j, "paper.json"), {}, 0.01);
    EXPECT_EQ(c.values, "error");
    EXPECT_DOUBLE_EQ(cell(c, "F1", "B").our_mean, 2.5);  // mean error, not objective
    EXPECT_FALSE(cell(c, "F1", "Theirs1").have_ours);     // no --map: no match
}

TEST(Compare, BadMapAndDimension) {
    const PublishedTable t = parse_published_table(published_json(), "paper.json");
    try {
        compare_with_published(our_report(), t, {{"Nope", "B"}}, 0.01);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "--map Nope=B: \"Nope\" is not an algorithm of the study (labels: Ours1, B)");
    }
    try {
        compare_with_published(our_report(), t, {{"Ours1", "Zed"}}, 0.01);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "--map Ours1=Zed: \"Zed\" is not an algorithm of paper.json (names: B, Other, Theirs1)");
    }
    nlohmann::json j = published_json();
    j["dimension"] = 20;
    try {
        compare_with_published(our_report(), parse_published_table(j, "paper.json"), {}, 0.01);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "paper.json: dimension 20: the report ours/report.json has no results at D = 20 (it has D = 10)");
    }
}

TEST(Compare, WritesMarkdownAndJson) {
    const auto dir = mh::test::fresh_test_dir("write");
    mh::test::write_text(dir / "report.json", mh::test::make_report_json({"B"}, {"F1"}, {{"B", "F1", 10, {1, 2, 3, 4}, 300, {}, {}}},
                                                                          std::nullopt, 4).dump());
    mh::test::write_text(dir / "paper.json", published_json().dump());
    const ComparisonOutputs out = write_comparison(dir, dir / "paper.json", "", 0.05);
    EXPECT_EQ(mh::test::read_text(dir / "comparison.md"), out.markdown);
    EXPECT_NE(out.markdown.find("| F1 | B | 302.5 | 1.291 | 4 | 300.5 | 1 | 10 | 2.782 | 4.526 | 0.0433 | **inconsistent** |"),
              std::string::npos) << out.markdown;
    EXPECT_NE(out.markdown.find("| F2 | B | — | — | — | 410 | 1e-09 | 10 | — | — | — | missing: no result for B on F2 D=10 in the report |"),
              std::string::npos) << out.markdown;
    const nlohmann::json j = nlohmann::json::parse(mh::test::read_text(dir / "comparison.json"));
    EXPECT_EQ(j["counts"]["inconsistent"], 1);
    EXPECT_EQ(j["cells"][0]["verdict"], "inconsistent");
    EXPECT_NEAR(j["cells"][0]["p"].get<double>(), 0.043287912682495766, 1e-8);
}

// The comparisons a study asks for (its "published" field) are written by
// write_report_outputs, which `mhbench run`, `merge` and `report` call.
TEST(Compare, ReportOutputsWriteTheStudysPublishedComparisons) {
    const auto dir = mh::test::fresh_test_dir("study-published");
    nlohmann::json report = mh::test::make_report_json({"B", "Ours1"}, {"F1"},
                                                       {{"B", "F1", 10, {1, 2, 3, 4}, 300, {}, {}},
                                                        {"Ours1", "F1", 10, {0, 0, 0, 0}, 300, {}, {}}},
                                                       std::nullopt, 4);
    mh::test::write_text(dir / "paper.json", published_json().dump());
    report["study"]["published"] = {{{"table", (dir / "paper.json").string()}, {"map", ""}, {"alpha", 0.05}, {"name", "comparison"}},
                                    {{"table", (dir / "paper.json").string()}, {"map", "Ours1=Theirs1"}, {"alpha", 0.01}, {"name", "mapped"}},
                                    {{"table", (dir / "absent.json").string()}, {"map", ""}, {"alpha", 0.01}, {"name", "lost"}}};
    mh::test::write_text(dir / "report.json", report.dump());
    ReportOptions o;
    o.figures = false;
    const ReportOutputs out = write_report_outputs(dir, o);
    EXPECT_EQ(out.comparisons, 2);
    // the same as compare-published by hand
    const std::string by_hand = write_comparison(dir, dir / "paper.json", "", 0.05, "by_hand").markdown;
    EXPECT_EQ(mh::test::read_text(dir / "comparison.md"), by_hand);
    const nlohmann::json mapped = nlohmann::json::parse(mh::test::read_text(dir / "mapped.json"));
    bool seen = false;
    for (const auto& c : mapped["cells"])
        if (c["published_algorithm"] == "Theirs1" && c["function"] == "F1") {
            seen = true;
            EXPECT_EQ(c["our_algorithm"], "Ours1");
        }
    EXPECT_TRUE(seen) << mapped.dump(1);
    EXPECT_FALSE(std::filesystem::exists(dir / "lost.md"));
    ASSERT_EQ(out.notes.size(), 1u);
    EXPECT_NE(out.notes[0].find("comparison 'lost' skipped: published table"), std::string::npos) << out.notes[0];
    o.comparisons = false;
    EXPECT_EQ(write_report_outputs(dir, o).comparisons, 0);
}

}  // namespace
}  // namespace mh::analysis

namespace mh::analysis {
namespace {

// Ours1 has no row in the table: placed among Theirs1, B and Other. By hand:
// F1 means B 300.5, Other 301, Theirs1 300.125, Ours1 300 -> ranks 3, 4, 2, 1;
// F2 means 410, 401, 406, 406.5 -> ranks 4, 1, 2, 3; mean ranks 3.5, 2.5, 2, 2.
// Friedman (b = 2 blocks, k = 4): rank sums 7, 5, 4, 4, chi2 = 12/(2*4*5) * 106 - 3*2*5 = 1.8, df 3.
TEST(Placement, AmongThePublishedRowsByHand) {
    const Placement p = place_among_published(our_report(), parse_published_table(published_json(), "paper.json"), 10,
                                              {"Ours1"}, "population 10, 100 evaluations, 4 runs, study seed 1");
    EXPECT_EQ(p.rows, (std::vector<std::string>{"B", "Other", "Theirs1", "Ours1"}));
    EXPECT_EQ(p.ours, (std::vector<bool>{false, false, false, true}));
    EXPECT_EQ(p.mean[3], (std::vector<double>{300.0, 406.5}));
    EXPECT_EQ(p.rank[0], (std::vector<double>{3, 4}));
    EXPECT_EQ(p.rank[1], (std::vector<double>{4, 1}));
    EXPECT_EQ(p.rank[2], (std::vector<double>{2, 2}));
    EXPECT_EQ(p.rank[3], (std::vector<double>{1, 3}));
    EXPECT_EQ(p.mean_rank, (std::vector<double>{3.5, 2.5, 2.0, 2.0}));
    EXPECT_NEAR(p.friedman.chi2, 1.8, 1e-12);
    EXPECT_EQ(p.friedman.df, 3);
    EXPECT_NEAR(p.friedman.p, 0.614935, 1e-6);  // chi-square(3) upper tail at 1.8

    const std::string md = placement_markdown(p);
    EXPECT_NE(md.find("other people's runs (10 runs each)"), std::string::npos) << md;
    // Each column has as many digits as it needs to tell its means apart: 4 here
    // (F1: 3.005, 3.010, 3.001, 3.000 e+02; F2: 4.100, 4.010, 4.060, 4.065 e+02).
    EXPECT_NE(md.find("| **Ours1** (ours) | **3.000e+02** (1) | 4.065e+02 (3) | 2.00 | 1 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| Theirs1 | 3.001e+02 (2) | 4.060e+02 (2) | 2.00 | 1 |"), std::string::npos) << md;  // a shared place
    EXPECT_NE(md.find("| algorithm | F1 | F2 | mean rank | place |\n|---|---:|---:|---:|---:|\n"), std::string::npos) << md;
    const std::string tex = placement_latex(p, "tab:x");
    EXPECT_NE(tex.find("\\label{tab:x}"), std::string::npos);
    EXPECT_NE(tex.find("\\toprule"), std::string::npos);
    EXPECT_NE(tex.find("\\textbf{Ours1} (ours) & \\textbf{$3.000\\times10^{2}$} & $4.065\\times10^{2}$ & 2.00 \\\\"),
              std::string::npos) << tex;
    const std::string csv = placement_csv(p);
    EXPECT_NE(csv.find("Ours1,ours,F2,406.5,3\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find("Theirs1,published,mean rank,,2\n"), std::string::npos) << csv;

    // A label of ours that is also a row of the table must be mapped, not placed twice.
    EXPECT_THROW(place_among_published(our_report(), parse_published_table(published_json(), "paper.json"), 10, {"B"}, ""),
                 std::invalid_argument);
}

TEST(TableNumbers, DigitsToTellValuesApartAndLatex) {
    const std::vector<double> f9{229.3758, 229.3758, 229.2937, 229.3101};
    EXPECT_EQ(format_value(f9[2]), format_value(f9[3]));  // both 2.293e+02 at the default 4 digits
    EXPECT_EQ(digits_to_distinguish(f9), 5);               // 2.2938e+02, 2.2929e+02, 2.2931e+02
    const std::vector<double> close{1.0, 1.0 + 1e-12};
    EXPECT_EQ(digits_to_distinguish(close), 10);           // capped
    EXPECT_EQ(latex_number(12345.678, 3), "$1.23\\times10^{4}$");
    EXPECT_EQ(latex_number(-0.00123, 2), "$-1.2\\times10^{-3}$");
    EXPECT_EQ(latex_number(5.0, 3), "$5.00$");
    EXPECT_EQ(latex_number(0.0, 3), "$0$");
}

}  // namespace
}  // namespace mh::analysis
