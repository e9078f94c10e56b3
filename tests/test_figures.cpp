// Figures: data files and gnuplot scripts from a fixture report; images when
// gnuplot is installed; a clear message and still the data + scripts when not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/analysis/figure_style.hpp"
#include "experiments/analysis/figures.hpp"
#include "experiments/analysis/report_reader.hpp"
#include "experiments/io/subprocess.hpp"
#include "tests/support/report_fixture.hpp"

namespace mh::analysis {
namespace {

Report fixture() {
    using mh::test::FixtureResult;
    std::vector<FixtureResult> r{
        {"DCS", "F1", 10, {12.5, 0.0, 3.25}, 300, {100, 200, 300, 400}, {1000, 100, 20, 5.25}},
        {"Si_MIDCS", "F1", 10, {1e-3, 2e-3}, 300, {100, 200, 300, 400}, {800, 10, 0.5, 0.0}},
        {"EO", "F1", 10, {7, 8, 9}, 300, {100, 200, 300, 400}, {900, 300, 60, 8}},
        {"DCS", "F2 x", 10, {1, 2, 3}, 400, {}, {}},
        {"Si_MIDCS", "F2 x", 10, {4, 5, 6}, 400, {}, {}},
    };
    return parse_report(mh::test::make_report_json({"DCS", "Si_MIDCS", "EO"}, {"F1", "F2 x"}, r, std::nullopt, 3),
                        "fixture/report.json");
}

TEST(Figures, FileStem) {
    EXPECT_EQ(file_stem("F2 x"), "F2_x");
    EXPECT_EQ(file_stem("uav:s1/step40"), "uav_s1_step40");
    EXPECT_EQ(file_stem("a-b.c"), "a-b.c");
}

TEST(Figures, ConvergenceDataAndScript) {
    const auto f = convergence_figure(fixture(), "F1", 10);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->name, "convergence_F1_D10");
    // blocks in study order, separated by two blank lines; without per-run
    // traces the report's own line (here the mean: no median recorded) and no band
    EXPECT_NE(f->data.find("# index 0: DCS\n100 1000 ? ?\n200 100 ? ?\n300 20 ? ?\n400 5.25 ? ?\n\n\n# index 1: Si_MIDCS\n100 800 ? ?\n"),
              std::string::npos) << f->data;
    EXPECT_NE(f->data.find("# index 2: EO\n"), std::string::npos);
    EXPECT_NE(f->script.find("if (!exists(\"outbase\")) outbase = 'convergence_F1_D10'"), std::string::npos);
    EXPECT_NE(f->script.find("set logscale y"), std::string::npos);
    // finals 0 .. 12.5: the errors themselves (no shift), floor 1e-8
    EXPECT_NE(f->script.find("shift = 0 "), std::string::npos) << f->script;
    EXPECT_NE(f->script.find("floor = 1e-08 "), std::string::npos) << f->script;
    EXPECT_NE(f->script.find("set ylabel 'Median best-so-far error, log scale'"), std::string::npos) << f->script;
    // Si_MIDCS is the study's second algorithm: its colour, dash and marker
    const SeriesStyle s1 = series_style(1);
    EXPECT_NE(f->script.find(fmt::format("'convergence_F1_D10.dat' index 1 using 1:(yval($2)) with linespoints lw 2 lc rgb '{}' dt 1 pt 2 ",
                                         s1.colour)),
              std::string::npos) << f->script;
    EXPECT_EQ(f->script.find("filledcurves"), std::string::npos);  // no band without traces
    EXPECT_NE(f->script.find("set output outbase.'.svg'"), std::string::npos);
    // no convergence recorded on F2 x
    EXPECT_FALSE(convergence_figure(fixture(), "F2 x", 10).has_value());
}

// Three runs with their own traces at two checkpoints, by hand:
// checkpoint 100: 10 30 20 -> median 20, quartiles 15 and 25 (type 7);
// checkpoint 200: 4 2 6 -> median 4, quartiles 3 and 5.
Report traced(bool known_optimum) {
    nlohmann::json j = mh::test::make_report_json(
        {"A", "B"}, {"P"},
        {{"A", "P", 10, {4, 2, 6}, 0, {100, 200}, {20, 4}}, {"B", "P", 10, {7, 8, 9}, 0, {100, 200}, {50, 8}}}, std::nullopt, 3);
    const std::vector<std::vector<double>> a{{10, 4}, {30, 2}, {20, 6}}, b{{60, 7}, {50, 8}, {40, 9}};
    for (int k = 0; k < 3; ++k) {
        j["results"][0]["runs"][k]["trace"] = a[k];
        j["results"][1]["runs"][k]["trace"] = b[k];
    }
    if (!known_optimum)
        for (auto& r : j["results"]) r["optimum"] = nullptr;
    return parse_report(j, "traced/report.json");
}

TEST(Figures, MedianAndQuartilesFromTheRunsTraces) {
    const auto f = convergence_figure(traced(true), "P", 10);
    ASSERT_TRUE(f.has_value());
    EXPECT_NE(f->data.find("# index 0: A\n100 20 15 25\n200 4 3 5\n"), std::string::npos) << f->data;
    EXPECT_NE(f->data.find("# index 1: B\n100 50 45 55\n200 8 7.5 8.5\n"), std::string::npos) << f->data;
    EXPECT_NE(f->script.find("index 0 using 1:(yval($3)):(yval($4)) with filledcurves"), std::string::npos) << f->script;
    EXPECT_NE(f->script.find("median error (band: inter-quartile range) over 3 runs"), std::string::npos) << f->script;
    // the mean on request: the report's mean line, no band
    const auto m = convergence_figure(traced(true), "P", 10, ConvergenceCentre::mean);
    ASSERT_TRUE(m.has_value());
    EXPECT_NE(m->data.find("# index 0: A\n100 20 ? ?\n200 4 ? ?\n"), std::string::npos) << m->data;
    EXPECT_EQ(m->script.find("filledcurves"), std::string::npos);
    EXPECT_NE(m->script.find("set ylabel 'Mean best-so-far error, log scale'"), std::string::npos) << m->script;
}

TEST(Figures, NoKnownOptimumSaysBestValueNotError) {
    const Report r = traced(false);
    const auto c = convergence_figure(r, "P", 10);
    ASSERT_TRUE(c.has_value());
    const FigureFiles b = boxplot_figure(r, "P", 10);
    for (const std::string* s : {&c->script, &b.script, &c->data, &b.data})
        EXPECT_EQ(s->find("error"), std::string::npos) << *s;
    EXPECT_NE(c->script.find("set ylabel 'Median best-so-far best value"), std::string::npos) << c->script;
    EXPECT_NE(b.script.find("final best values of the runs"), std::string::npos) << b.script;
}

TEST(FigureStyle, FifteenAlgorithmsLookApart) {
    std::set<std::pair<std::string, int>> pairs;
    std::set<std::string> colours;
    std::set<int> points;
    for (int i = 0; i < 15; ++i) {
        const SeriesStyle s = series_style(i);
        pairs.insert({s.colour, s.dash});
        colours.insert(s.colour);
        points.insert(s.point);
        EXPECT_EQ(s.colour.size(), 7u);
        EXPECT_EQ(s.colour[0], '#');
    }
    EXPECT_EQ(pairs.size(), 15u);
    EXPECT_GE(colours.size(), 12u);
    EXPECT_GE(points.size(), 14u);
    // the thirteenth takes the first colour again, with another dash pattern
    EXPECT_EQ(series_style(12).colour, series_style(0).colour);
    EXPECT_NE(series_style(12).dash, series_style(0).dash);
}

TEST(FigureStyle, SameAlgorithmSameStyleInEveryFigure) {
    // Si_MIDCS is the second algorithm of the study; on "F2 x" EO has no
    // cell, and Si_MIDCS keeps its colour in the box plots of both problems
    const std::string colour = series_style(1).colour;
    for (const char* p : {"F1", "F2 x"}) {
        const FigureFiles b = boxplot_figure(fixture(), p, 10);
        EXPECT_NE(b.script.find(fmt::format("using (2):(yval(column(2))) lc rgb '{}' dt 1", colour)), std::string::npos) << b.script;
    }
    // the study's third algorithm, whichever cells a figure has
    Report r = fixture();
    r.study.algorithms = {"EO", "DCS", "Si_MIDCS"};
    const auto c = convergence_figure(r, "F1", 10);
    ASSERT_TRUE(c.has_value());
    EXPECT_NE(c->script.find(fmt::format("lc rgb '{}' dt 1 pt 3 ps 1.1 pi 1 title 'Si_MIDCS'", series_style(2).colour)),
              std::string::npos) << c->script;
}

TEST(FigureStyle, NarrowFinalsArePlottedAboveTheBest) {
    // F9-like: all within a factor of 3 -> distances to the lowest final value
    const ValueAxis narrow = choose_value_axis({229.3, 229.28, 240.0, 229.28});
    EXPECT_TRUE(narrow.shifted);
    EXPECT_EQ(narrow.shift, 229.28);
    // the smallest positive distance is 0.02 (229.3 - 229.28, rounded): a tenth of it
    EXPECT_NEAR(narrow.floor, 0.002, 1e-12);
    // all equal: the rounding floor, 1e-8 of the value
    const ValueAxis equal = choose_value_axis({500.0, 500.0});
    EXPECT_TRUE(equal.shifted);
    EXPECT_DOUBLE_EQ(equal.floor, 5e-6);
    // wide, or reaching zero: the errors themselves with the CEC floor
    for (const std::vector<double>& v : {std::vector<double>{0.5, 12.0, 300.0}, std::vector<double>{0.0, 1.0, 1.5},
                                          std::vector<double>{100.0, 350.0}}) {
        const ValueAxis a = choose_value_axis(v);
        EXPECT_FALSE(a.shifted) << v.front();
        EXPECT_EQ(a.floor, kPlotErrorFloor);
    }
    // finals 2 .. 9 (a factor of 4.5): the errors, no "- b" on the axis
    const FigureFiles b = boxplot_figure(traced(true), "P", 10);
    EXPECT_EQ(b.script.find(" - b"), std::string::npos) << b.script;
}

TEST(FigureStyle, NarrowFigureNamesTheShift) {
    const Report r = parse_report(mh::test::make_report_json({"A", "B"}, {"F9"},
                                                             {{"A", "F9", 10, {229.5, 229.25}, 0, {}, {}},
                                                              {"B", "F9", 10, {229.75, 230.0}, 0, {}, {}}},
                                                             std::nullopt, 2),
                                  "narrow/report.json");
    const FigureFiles b = boxplot_figure(r, "F9", 10);
    EXPECT_NE(b.script.find("shift = 229.25 "), std::string::npos) << b.script;
    EXPECT_NE(b.script.find("set ylabel 'Final error - b, log scale'"), std::string::npos) << b.script;
    EXPECT_NE(b.script.find("'b = 229.25, the lowest final error of any run'"), std::string::npos) << b.script;
}

TEST(FigureStyle, QuantilesByHand) {
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.25), 1.75);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.75), 3.25);
    EXPECT_DOUBLE_EQ(quantile({5, 1, 3}, 0.5), 3);
    EXPECT_DOUBLE_EQ(quantile({7}, 0.25), 7);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_DOUBLE_EQ(quantile({nan, 2, 8}, 0.5), 5);  // NaN left out
    EXPECT_TRUE(std::isnan(quantile({nan}, 0.5)));
    EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0), 1);
    EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 1), 5);
}

TEST(Figures, BoxplotPadsMissingRuns) {
    const FigureFiles f = boxplot_figure(fixture(), "F1", 10);
    EXPECT_EQ(f.name, "boxplot_F1_D10");
    EXPECT_NE(f.data.find("# DCS Si_MIDCS EO\n12.5 0.001 7\n0 0.002 8\n3.25 ? 9\n"), std::string::npos) << f.data;
    EXPECT_NE(f.script.find("set xtics ('DCS' 1, 'Si_MIDCS' 2, 'EO' 3) rotate by -35 left noenhanced"), std::string::npos) << f.script;
    EXPECT_NE(f.script.find(fmt::format("plot 'boxplot_F1_D10.dat' using (1):(yval(column(1))) lc rgb '{}' dt 1", series_style(0).colour)),
              std::string::npos) << f.script;
}

TEST(Figures, WithoutGnuplotStillWritesDataAndScripts) {
    const auto dir = mh::test::fresh_test_dir("nognuplot");
    FigureOptions o;
    o.gnuplot = "/nonexistent/gnuplot";
    const FigureResult r = write_figures(fixture(), dir, o);
    EXPECT_FALSE(r.gnuplot_found);
    EXPECT_NE(r.message.find("gnuplot not found (looked for \"/nonexistent/gnuplot\")"), std::string::npos) << r.message;
    EXPECT_EQ(r.scripts.size(), 3u);  // convergence F1, box plots F1 and F2 x
    EXPECT_TRUE(r.images.empty());
    EXPECT_TRUE(std::filesystem::exists(dir / "convergence_F1_D10.gp"));
    EXPECT_TRUE(std::filesystem::exists(dir / "boxplot_F2_x_D10.dat"));
    EXPECT_FALSE(std::filesystem::exists(dir / "boxplot_F2_x_D10.png"));
}

TEST(Figures, GnuplotDrawsPngAndSvg) {
    if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
    const auto dir = mh::test::fresh_test_dir("gnuplot");
    const FigureResult r = write_figures(fixture(), dir);
    EXPECT_TRUE(r.gnuplot_found);
    EXPECT_EQ(r.message, "");
    ASSERT_EQ(r.images.size(), 6u);
    const std::string png = mh::test::read_text(dir / "convergence_F1_D10.png");
    ASSERT_GT(png.size(), 1000u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string svg = mh::test::read_text(dir / "boxplot_F1_D10.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("Si_MIDCS"), std::string::npos);  // noenhanced: the underscore stays text
    // no temporary files left behind
    for (const auto& e : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Figures, ScriptRegeneratesItsFigure) {
    const auto gnuplot = find_program("gnuplot");
    if (!gnuplot) GTEST_SKIP() << "gnuplot is not installed";
    const auto dir = mh::test::fresh_test_dir("regenerate");
    FigureOptions o;
    o.run_gnuplot = false;
    write_figures(fixture(), dir, o);
    EXPECT_FALSE(std::filesystem::exists(dir / "boxplot_F1_D10.png"));
    // what a user does: cd DIR/figures && gnuplot boxplot_F1_D10.gp
    const ProcessResult r = run_program(*gnuplot, {"boxplot_F1_D10.gp"}, dir);
    EXPECT_EQ(r.exit_code, 0) << r.error_output;
    EXPECT_GT(std::filesystem::file_size(dir / "boxplot_F1_D10.png"), 1000u);
    EXPECT_GT(std::filesystem::file_size(dir / "boxplot_F1_D10.svg"), 1000u);
}

TEST(Subprocess, ReportsExitCodeAndStandardError) {
    const auto dir = mh::test::fresh_test_dir("subprocess");
    const ProcessResult ok = run_program("/bin/sh", {"-c", "echo oops >&2; exit 3"}, dir);
    EXPECT_EQ(ok.exit_code, 3);
    EXPECT_EQ(ok.error_output, "oops\n");
    const ProcessResult missing = run_program("/nonexistent/program", {}, dir);
    EXPECT_NE(missing.exit_code, 0);
}

}  // namespace
}  // namespace mh::analysis
