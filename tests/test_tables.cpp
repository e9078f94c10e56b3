// Tables, statistics over a report, and statistics.json, on a small fixture
// whose values are worked out by hand below.
#include <gtest/gtest.h>

#include <sstream>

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

// A study of costs with no known optimum (the UAV path cost: "optimum": null)
// compares best values: no table, caption, legend or statistics.json calls them errors.
TEST(Tables, NoKnownOptimumNeverSaysError) {
    nlohmann::json j = mh::test::make_report_json(
        {"A", "B", "C_x"}, {"P1", "P2"},
        {fr("A", "P1", {1, 2, 3, 4, 5}), fr("A", "P2", {10, 20, 30, 40, 50}), fr("B", "P1", {6, 7, 8, 9, 10}),
         fr("B", "P2", {1, 2, 3, 4, 5}), fr("C_x", "P1", {11, 13, 13, 13, 15}), fr("C_x", "P2", {1.5, 2.5, 3.5, 4.5, 5.5})},
        std::string("B"), 5);
    for (auto& r : j["results"]) r["optimum"] = nullptr;
    const Report rep = parse_report(j, "cost/report.json");
    const StudyStatistics s = compute_statistics(rep, "B");
    for (const TableStatistic which : {TableStatistic::mean, TableStatistic::std}) {
        const TableModel t = build_table(rep, s, 10, which);
        for (const std::string& text : {to_markdown(t), to_markdown(t, true), to_latex(t), to_html(t)})
            EXPECT_EQ(text.find("error"), std::string::npos) << text;
    }
    const std::string md = to_markdown(build_table(rep, s, 10, TableStatistic::mean));
    EXPECT_NE(md.find("final best value (no known optimum)"), std::string::npos) << md;
    EXPECT_NE(md.find("up = significantly lower best values"), std::string::npos) << md;
    EXPECT_NE(md.find("algorithms (mean best values)"), std::string::npos) << md;
    const std::string st = to_json(s, rep).dump();
    EXPECT_EQ(st.find("error"), std::string::npos) << st;
    // the same study with optima: errors
    EXPECT_NE(to_markdown(build_table(fixture(), compute_statistics(fixture(), "B"), 10, TableStatistic::mean)).find("(mean errors)"),
              std::string::npos);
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
    EXPECT_NE(tex.find("A & \\textbf{$3.000$}$\\uparrow$ & \\underline{$3.000\\times10^{1}$}$\\downarrow$ & 1/0/1 & 2.00 \\\\"),
              std::string::npos) << tex;
    EXPECT_NE(tex.find("C\\_x & \\underline{$1.300\\times10^{1}$}$\\downarrow$ & \\textit{$3.500$}$\\approx$"), std::string::npos) << tex;
    EXPECT_NE(tex.find("\\begin{tabular}{lrrrr}\n\\toprule\n"), std::string::npos) << tex;
    EXPECT_NE(tex.find("\\label{tab:mean-D10}"), std::string::npos) << tex;
    EXPECT_NE(tex.find("\\bottomrule\n\\end{tabular}\n\\end{table}"), std::string::npos) << tex;
    // The caption says the budget, runs, population and seed.
    EXPECT_NE(tex.find("D = 10, 5 runs, 1000 evaluations, population 10, study seed 1"), std::string::npos) << tex;
}

// Digits: as many as a problem's column needs to tell its values apart, or a fixed number.
TEST(Tables, DigitsPerProblem) {
    const Report rep = parse_report(
        mh::test::make_report_json({"A", "B", "C"}, {"F9", "P2"},
                                   {fr("A", "F9", {229.3758, 229.3758}), fr("B", "F9", {229.2937, 229.2937}),
                                    fr("C", "F9", {229.3101, 229.3101}), fr("A", "P2", {1, 1}), fr("B", "P2", {2, 2}),
                                    fr("C", "P2", {3, 3})},
                                   std::string("A"), 2),
        "digits/report.json");
    const StudyStatistics s = compute_statistics(rep, "A");
    const TableModel t = build_table(rep, s, 10, TableStatistic::mean);
    EXPECT_EQ(t.digits, (std::vector<int>{5, 4}));
    const std::string md = to_markdown(t);
    EXPECT_NE(md.find("2.2929e+02"), std::string::npos) << md;
    EXPECT_NE(md.find("2.2931e+02"), std::string::npos) << md;
    const TableModel fixed = build_table(rep, s, 10, TableStatistic::mean, 3);
    EXPECT_EQ(fixed.digits, (std::vector<int>{3, 3}));
    EXPECT_NE(to_markdown(fixed).find("2.29e+02"), std::string::npos);
}

TEST(Tables, Transposed) {
    const Report rep = fixture();
    const TableModel t = build_table(rep, compute_statistics(rep, "B"), 10, TableStatistic::mean);
    const std::string md = to_markdown(t, true);
    EXPECT_NE(md.find("| Problem | A | B (baseline) | C\\_x |\n|:---|---:|---:|---:|\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| P1 | **3.000e+00**↑ | _8.000e+00_ | <ins>1.300e+01</ins>↓ |\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| +/=/- | 1/0/1 | — | 0/1/1 |\n| Mean rank | 2.00 | 1.50 | 2.50 |\n"), std::string::npos) << md;
    const std::string tex = to_latex(t, true);
    EXPECT_NE(tex.find("$+/=/-$ & 1/0/1 & -- & 0/1/1 \\\\\nMean rank & 2.00 & 1.50 & 2.50 \\\\\n\\midrule\n"), std::string::npos)
        << tex;
    EXPECT_NE(tex.find("\\multicolumn{4}{l}{Friedman"), std::string::npos) << tex;
}

TEST(Tables, Csv) {
    const Report rep = fixture();
    const StudyStatistics s = compute_statistics(rep, "B");
    const std::string csv = results_csv(rep, s, 10);
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "algorithm,problem,dim,n,mean,std,median,mean_place,std_place,baseline,wilcoxon_p,wilcoxon_sign,"
              "runs_best_outside,in_box_mean");
    EXPECT_NE(csv.find("\nA,P1,10,5,3,1.5811388300841898,3,1st,2nd,B,0.0079365079365079361,+,,\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\nB,P2,10,5,3,1.5811388300841898,3,1st,1st,B,,,,\n"), std::string::npos) << csv;
    const std::string ranks = ranks_csv(s, rep, 10);
    EXPECT_NE(ranks.find("\nC_x,10,0,1,1,2.5,1,2,0.60653065971263342,"), std::string::npos) << ranks;
}

TEST(Tables, CellsRelyingOnPointsOutsideTheBoxAreMarked) {
    Report rep = fixture();
    const StudyStatistics s = compute_statistics(rep, "B");
    const std::string plain = to_markdown(build_table(rep, s, 10, TableStatistic::mean));
    EXPECT_EQ(plain.find("†"), std::string::npos);
    for (auto& r : rep.results)
        if (r.algorithm == "A" && r.problem == "P2") {
            r.runs_best_outside = 2;
            r.in_box_mean = 42.5;
        } else {
            r.runs_best_outside = 0;
            r.in_box_mean = r.summary.mean;
        }
    const std::string md = to_markdown(build_table(rep, s, 10, TableStatistic::mean));
    EXPECT_NE(md.find("↓†"), std::string::npos) << md;  // A on P2, worse than B
    EXPECT_EQ(md.find("†"), md.rfind("†")) << md;          // that cell only
    EXPECT_NE(md.find("Dagger: the final best of at least one run lies outside the search box"), std::string::npos);
    EXPECT_NE(to_latex(build_table(rep, s, 10, TableStatistic::mean)).find("$^\\dagger$"), std::string::npos);
    const std::string csv = results_csv(rep, s, 10);
    EXPECT_NE(csv.find("\nA,P2,10,5,30,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",2,42.5\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\nB,P2,10,5,3,1.5811388300841898,3,1st,1st,B,,,0,3\n"), std::string::npos) << csv;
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

namespace mh::analysis {
namespace {

TEST(Tables, RunsCsvHasOneLinePerRunThatReadsBackExactly) {
    const Report r = fixture();
    const std::string csv = runs_csv(r);
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "algorithm,problem,dim,run,seed,best,error,evaluations");
    std::size_t n = 0;
    std::vector<std::string> rows;
    while (std::getline(in, line)) rows.push_back(line), ++n;
    EXPECT_EQ(n, 3u * 2u * 5u);
    EXPECT_EQ(rows.front(), "A,P1,10,0,0x0000000000000001,1,1,1000");
    EXPECT_EQ(rows.back(), "C_x,P2,10,4,0x0000000000000001,5.5,5.5,1000");
    const double third = 1.0 / 3.0;
    const Report one = parse_report(
        mh::test::make_report_json({"A"}, {"P1"}, {fr("A", "P1", {third})}, std::nullopt, 1), "one/report.json");
    const std::string row = runs_csv(one).substr(runs_csv(one).find('\n') + 1);
    const auto last_comma = row.rfind(',');
    const auto error_text = row.substr(row.rfind(',', last_comma - 1) + 1, last_comma - row.rfind(',', last_comma - 1) - 1);
    EXPECT_EQ(std::stod(error_text), third);  // 17 significant digits round-trip
}

}  // namespace
}  // namespace mh::analysis
