// Figures: data files and gnuplot scripts from a fixture report; images when
// gnuplot is installed; a clear message and still the data + scripts when not.
#include <gtest/gtest.h>

#include <string>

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
    // blocks in study order, separated by two blank lines
    EXPECT_NE(f->data.find("# index 0: DCS\n100 1000\n200 100\n300 20\n400 5.25\n\n\n# index 1: Si_MIDCS\n100 800\n"),
              std::string::npos) << f->data;
    EXPECT_NE(f->data.find("# index 2: EO\n"), std::string::npos);
    EXPECT_NE(f->script.find("if (!exists(\"outbase\")) outbase = 'convergence_F1_D10'"), std::string::npos);
    EXPECT_NE(f->script.find("set logscale y"), std::string::npos);
    EXPECT_NE(f->script.find("'convergence_F1_D10.dat' index 1 using 1:(clip($2)) with linespoints lw 2 pt 2 dt 1 pi 1 "
                             "title 'Si_MIDCS' noenhanced"), std::string::npos) << f->script;
    EXPECT_NE(f->script.find("set output outbase.'.svg'"), std::string::npos);
    // no convergence recorded on F2 x
    EXPECT_FALSE(convergence_figure(fixture(), "F2 x", 10).has_value());
}

TEST(Figures, BoxplotPadsMissingRuns) {
    const FigureFiles f = boxplot_figure(fixture(), "F1", 10);
    EXPECT_EQ(f.name, "boxplot_F1_D10");
    EXPECT_NE(f.data.find("# DCS Si_MIDCS EO\n12.5 0.001 7\n0 0.002 8\n3.25 ? 9\n"), std::string::npos) << f.data;
    EXPECT_NE(f.script.find("set xtics ('DCS' 1, 'Si_MIDCS' 2, 'EO' 3) rotate by -30 noenhanced"), std::string::npos) << f.script;
    EXPECT_NE(f.script.find("plot for [i=1:3] 'boxplot_F1_D10.dat' using (i):(clip(column(i))) lc i"), std::string::npos);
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
