// Tables, statistics over a report, and statistics.json, on a small fixture
// whose values are worked out by hand below.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/analysis/report_outputs.hpp"
#include "experiments/analysis/report_reader.hpp"
#include "experiments/analysis/study_statistics.hpp"
#include "experiments/analysis/tables.hpp"
#include "tests/support/report_fixture.hpp"

namespace mh::analysis {
namespace {

// Three algorithms, baseline B, two problems, 5 runs each.
// P1: A = 1..5 (mean 3), B = 6..10 (mean 8), C_x = {11,13,13,13,15} (mean 13, std sqrt 2).
//     A vs B: every A below every B, no ties: exact U1 = 0, p = 2 / C(10,5) = 2/252.
//     C_x vs B: every C_x above every B (ties inside C_x -> normal approximation),
//     U1 = 25, tie term 24, sigma^2 = 25/12 * (11 - 24/90) = 22.361111,
//     z = (12.5 - 0.5)/4.728753 = 2.537677, p = 0.011160 (erfc(z / sqrt 2)).
// P2: A = 10,20,..,50 (mean 30), B = 1..5 (mean 3), C_x = 1.5..5.5 (mean 3.5).
//     A vs B: worse, exact p = 2/252. C_x vs B: pairs C > B: 1+2+3+4+5 = U1 = 15
//     (mu = 12.5), no ties: exact p = 2 P(U <= 10) = 2 * 87/252 (coefficients of the
//     Gaussian binomial [10 choose 5]: 1,1,2,3,5,7,9,11,14,16,18 sum to 87) = 0.690476.
// Friedman on the means: P1 ranks A 1, B 2, C 3; P2 ranks A 3, B 1, C 2; mean ranks
// A 2, B 1.5, C 2.5; chi2 = 12/(2*3*4) * (4^2 + 3^2 + 5^2) - 3*2*4 = 1, p = exp(-1/2).
mh::test::FixtureResult fr(const std::string& a, const std::string& p, std::vector<double> e) {
    mh::test::FixtureResult r;
    r.algorithm = a;
    r.problem = p;
    r.errors = std::move(e);
    return r;
}

Report fixture() {
    const nlohmann::json j = mh::test::make_report_json(
        {"A", "B", "C_x"}, {"P1", "P2"},
        {fr("A", "P1", {1, 2, 3, 4, 5}), fr("A", "P2", {10, 20, 30, 40, 50}), fr("B", "P1", {6, 7, 8, 9, 10}),
         fr("B", "P2", {1, 2, 3, 4, 5}), fr("C_x", "P1", {11, 13, 13, 13, 15}), fr("C_x", "P2", {1.5, 2.5, 3.5, 4.5, 5.5})},
        std::string("B"), 5);
    return parse_report(j, "fixture/report.json");
}

TEST(StudyStatistics, WilcoxonSignsAndCounts) {
    const Report rep = fixture();
    const StudyStatistics s = compute_statistics(rep, choose_baseline(rep, std::nullopt));
    EXPECT_EQ(s.baseline, "B");
    ASSERT_EQ(s.wilcoxon.size(), 4u);
    const WilcoxonCell* a1 = s.find("A", "P1", 10);
    ASSERT_NE(a1, nullptr);
    EXPECT_TRUE(a1->test.exact);
    EXPECT_NEAR(a1->test.p, 2.0 / 252, 1e-15);
    EXPECT_EQ(a1->sign, stats::Sign::better);
    EXPECT_EQ(s.find("A", "P2", 10)->sign, stats::Sign::worse);
    const WilcoxonCell* c1 = s.find("C_x", "P1", 10);
    EXPECT_FALSE(c1->test.exact);
    EXPECT_NEAR(c1->test.p, 0.011160, 1e-6);
    EXPECT_EQ(c1->sign, stats::Sign::worse);
    EXPECT_NEAR(s.find("C_x", "P2", 10)->test.p, 174.0 / 252, 1e-15);
    EXPECT_EQ(s.find("B", "P1", 10), nullptr);  // no test of the baseline against itself
    const SignCounts* ca = s.counts_for("A", 10);
    EXPECT_EQ(std::make_tuple(ca->better, ca->equal, ca->worse), std::make_tuple(1, 0, 1));
    const SignCounts* cc = s.counts_for("C_x", 10);
    EXPECT_EQ(std::make_tuple(cc->better, cc->equal, cc->worse), std::make_tuple(0, 1, 1));
}

TEST(StudyStatistics, FriedmanOverProblems) {
    const Report rep = fixture();
    const StudyStatistics s = compute_statistics(rep, "B");
    const FriedmanEntry* f = s.friedman_at(10);
    ASSERT_NE(f, nullptr);
    ASSERT_TRUE(f->result.has_value());
    EXPECT_EQ(f->result->mean_ranks, (std::vector<double>{2, 1.5, 2.5}));
    EXPECT_NEAR(f->result->chi2, 1.0, 1e-12);
    EXPECT_NEAR(f->result->p, std::exp(-0.5), 1e-12);
}

TEST(StudyStatistics, BaselineChoice) {
    const Report rep = fixture();
    EXPECT_EQ(choose_baseline(rep, std::string("A")), "A");
    try {
        choose_baseline(rep, std::string("Z"));
        FAIL() << "no throw";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("--baseline Z: not an algorithm of the study (labels: A, B, C_x)"), std::string::npos)
            << e.what();
    }
}

TEST(StudyStatistics, Json) {
    const Report rep = fixture();
    const nlohmann::json j = to_json(compute_statistics(rep, "B"), rep);
    EXPECT_EQ(j["baseline"], "B");
    ASSERT_EQ(j["wilcoxon"].size(), 4u);
    EXPECT_EQ(j["wilcoxon"][0]["algorithm"], "A");
    EXPECT_EQ(j["wilcoxon"][0]["sign"], "+");
    EXPECT_EQ(j["wilcoxon"][0]["method"], "exact");
    EXPECT_TRUE(j["wilcoxon"][0]["z"].is_null());
    EXPECT_EQ(j["wilcoxon"][1]["sign"], "-");
    EXPECT_DOUBLE_EQ(j["friedman"][0]["mean_ranks"]["C_x"].get<double>(), 2.5);
    EXPECT_EQ(j["counts"][1]["equal"], 1);
}

TEST(Tables, MeanTableModel) {
    const Report rep = fixture();
    const StudyStatistics s = compute_statistics(rep, "B");
    const TableModel t = build_table(rep, s, 10, TableStatistic::mean);
    EXPECT_EQ(t.algorithms, (std::vector<std::string>{"A", "B", "C_x"}));
    EXPECT_EQ(t.problems, (std::vector<std::string>{"P1", "P2"}));
    // P1 means 3, 8, 13 -> places 1, 2, 3; P2 means 30, 3, 3.5 -> places 3, 1, 2.
    EXPECT_EQ(t.cells[0][0].place, 1);
    EXPECT_EQ(t.cells[1][0].place, 2);
    EXPECT_EQ(t.cells[2][0].place, 3);
    EXPECT_EQ(t.cells[0][1].place, 3);
    EXPECT_EQ(t.cells[1][1].place, 1);
    EXPECT_EQ(t.cells[2][1].place, 2);
    EXPECT_EQ(t.cells[0][0].arrow, "up");
    EXPECT_EQ(t.cells[0][1].arrow, "down");
    EXPECT_EQ(t.cells[1][0].arrow, "");
    EXPECT_EQ(t.cells[2][1].arrow, "same");
    EXPECT_EQ(t.sign_counts, (std::vector<std::string>{"1/0/1", "", "0/1/1"}));
    EXPECT_EQ(t.mean_ranks, (std::vector<double>{2, 1.5, 2.5}));
}

TEST(Tables, StdTableTiesShareAPlace) {
    const Report rep = fixture();
    const TableModel t = build_table(rep, compute_statistics(rep, "B"), 10, TableStatistic::std);
    // P1 std: A sqrt(2.5), B sqrt(2.5), C_x sqrt(2): C_x 1st, A and B share 2nd.
    EXPECT_EQ(t.cells[2][0].place, 1);
    EXPECT_EQ(t.cells[0][0].place, 2);
    EXPECT_EQ(t.cells[1][0].place, 2);
    EXPECT_EQ(t.cells[0][0].arrow, "same");
    EXPECT_EQ(t.cells[2][0].arrow, "up");
    // P2 std: A = sqrt(250) = 15.81 > B: down.
    EXPECT_EQ(t.cells[0][1].arrow, "down");
    EXPECT_TRUE(t.mean_ranks.empty());
}

TEST(Tables, Markdown) {
    const Report rep = fixture();
    const StudyStatistics s = compute_statistics(rep, "B");
    const std::string md = to_markdown(build_table(rep, s, 10, TableStatistic::mean));
    EXPECT_NE(md.find("| Algorithm | P1 | P2 | +/=/- | Mean rank |"), std::string::npos) << md;
    EXPECT_NE(md.find("| A | **3.000e+00**↑ | <ins>3.000e+01</ins>↓ | 1/0/1 | 2.00 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| B (baseline) | _8.000e+00_ | **3.000e+00** | — | 1.50 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| C\\_x | <ins>1.300e+01</ins>↓ | _3.500e+00_≈ | 0/1/1 | 2.50 |"), std::string::npos) << md;
    EXPECT_NE(md.find("χ² = 1.0000 (df 2), p = 6.065e-01"), std::string::npos) << md;
}

TEST(Tables, Latex) {
    const Report rep = fixture();
    const std::string tex = to_latex(build_table(rep, compute_statistics(rep, "B"), 10, TableStatistic::mean));
    EXPECT_NE(tex.find("A & \\textbf{3.000e+00}$\\uparrow$ & \\underline{3.000e+01}$\\downarrow$ & 1/0/1 & 2.00 \\\\"),
              std::string::npos) << tex;
    EXPECT_NE(tex.find("C\\_x & \\underline{1.300e+01}$\\downarrow$ & \\textit{3.500e+00}$\\approx$"), std::string::npos) << tex;
    EXPECT_NE(tex.find("\\begin{tabular}{lrrrr}"), std::string::npos) << tex;
    EXPECT_NE(tex.find("\\end{table}"), std::string::npos);
}

TEST(Tables, Transposed) {
    const Report rep = fixture();
    const TableModel t = build_table(rep, compute_statistics(rep, "B"), 10, TableStatistic::mean);
    const std::string md = to_markdown(t, true);
    EXPECT_NE(md.find("| Problem | A | B (baseline) | C\\_x |\n|:---|---:|---:|---:|\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| P1 | **3.000e+00**↑ | _8.000e+00_ | <ins>1.300e+01</ins>↓ |\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| +/=/- | 1/0/1 | — | 0/1/1 |\n| Mean rank | 2.00 | 1.50 | 2.50 |\n"), std::string::npos) << md;
    const std::string tex = to_latex(t, true);
    EXPECT_NE(tex.find("$+/=/-$ & 1/0/1 & -- & 0/1/1 \\\\\nMean rank & 2.00 & 1.50 & 2.50 \\\\\n\\hline\n"), std::string::npos)
        << tex;
    EXPECT_NE(tex.find("\\multicolumn{4}{l}{Friedman"), std::string::npos) << tex;
}

TEST(Tables, Csv) {
    const Report rep = fixture();
    const StudyStatistics s = compute_statistics(rep, "B");
    const std::string csv = results_csv(rep, s, 10);
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "algorithm,problem,dim,n,mean,std,median,mean_place,std_place,baseline,wilcoxon_p,wilcoxon_sign");
    EXPECT_NE(csv.find("\nA,P1,10,5,3,1.5811388300841898,3,1st,2nd,B,0.0079365079365079361,+\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\nB,P2,10,5,3,1.5811388300841898,3,1st,1st,B,,\n"), std::string::npos) << csv;
    const std::string ranks = ranks_csv(s, rep, 10);
    EXPECT_NE(ranks.find("\nC_x,10,0,1,1,2.5,1,2,0.60653065971263342,"), std::string::npos) << ranks;
}

TEST(Tables, FormatValue) {
    EXPECT_EQ(format_value(12.5), "1.250e+01");
    EXPECT_EQ(format_value(0), "0.000e+00");
    EXPECT_EQ(format_value(1.5e-9), "1.500e-09");
    EXPECT_EQ(place_name(2), "2nd");
    EXPECT_EQ(place_name(4), "");
}

TEST(ReportOutputs, WritesTablesAndStatistics) {
    const auto dir = mh::test::fresh_test_dir("outputs");
    const Report rep = fixture();
    // the fixture report as DIR/report.json
    mh::test::write_text(dir / "report.json",
                         mh::test::make_report_json({"A", "B", "C_x"}, {"P1", "P2"},
                                                    {fr("A", "P1", {1, 2, 3, 4, 5}), fr("A", "P2", {10, 20, 30, 40, 50}),
                                                     fr("B", "P1", {6, 7, 8, 9, 10}), fr("B", "P2", {1, 2, 3, 4, 5}),
                                                     fr("C_x", "P1", {11, 13, 13, 13, 15}), fr("C_x", "P2", {1.5, 2.5, 3.5, 4.5, 5.5})},
                                                    std::string("B"), 5)
                             .dump());
    ReportOptions o;
    o.figures = false;
    o.formats = parse_formats("md,csv");
    const ReportOutputs out = write_report_outputs(dir, o);
    EXPECT_TRUE(std::filesystem::exists(dir / "tables" / "mean_D10.md"));
    EXPECT_TRUE(std::filesystem::exists(dir / "tables" / "std_D10.md"));
    EXPECT_TRUE(std::filesystem::exists(dir / "tables" / "results_D10.csv"));
    EXPECT_FALSE(std::filesystem::exists(dir / "tables" / "mean_D10.tex"));
    EXPECT_FALSE(std::filesystem::exists(dir / "figures"));
    EXPECT_EQ(out.markdown, mh::test::read_text(dir / "tables" / "mean_D10.md") + "\n" +
                                mh::test::read_text(dir / "tables" / "std_D10.md") + "\n");
    EXPECT_EQ(mh::test::read_text(dir / "tables" / "mean_D10.md"),
              to_markdown(build_table(rep, compute_statistics(rep, "B"), 10, TableStatistic::mean)));
    const nlohmann::json st = nlohmann::json::parse(mh::test::read_text(dir / "statistics.json"));
    EXPECT_EQ(st["format"], "mhbench-statistics");
    EXPECT_EQ(st["baseline"], "B");
    EXPECT_EQ(st["wilcoxon"].size(), 4u);
    // --baseline A: tests B and C_x against A
    o.baseline = "A";
    write_report_outputs(dir, o);
    const nlohmann::json st2 = nlohmann::json::parse(mh::test::read_text(dir / "statistics.json"));
    EXPECT_EQ(st2["baseline"], "A");
    EXPECT_EQ(st2["wilcoxon"][0]["algorithm"], "B");
    EXPECT_EQ(st2["wilcoxon"][0]["sign"], "-");  // B's P1 errors are all above A's
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(ReportOutputs, Formats) {
    EXPECT_EQ(parse_formats("tex,md,tex"), (std::vector<std::string>{"tex", "md"}));
    try {
        parse_formats("md,pdf");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "--format: unknown format \"pdf\" (choose from md, csv, tex)");
    }
}

}  // namespace
}  // namespace mh::analysis
