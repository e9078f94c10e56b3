// The pieces of report.html (experiments/analysis/html_report.hpp) and the
// UAV study's page (experiments/uav/uav_html_report.hpp) on small folders
// built here; tests/scripts/html_report_chromium.sh renders both in a browser.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "experiments/analysis/html_report.hpp"
#include "experiments/uav/uav_html_report.hpp"
#include "tests/support/report_fixture.hpp"

namespace mh {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
}

TEST(HtmlReport, MarkdownTablesHeadingsAndInlineMarks) {
    const std::string h = analysis::markdown_to_html(
        "# study: Scenario 1 (Table 8 layout)\n\n"
        "30 test UAVs, profile `paper`, a <b> & c.\n"
        "second line of the paragraph.\n\n"
        "## Outcomes\n\n"
        "| algorithm | reached | COLLISION_TERRAIN |\n"
        "|---|---|---|\n"
        "| SiMIDCS | 119 | 0 |\n"
        "| *lower bound (r = 0)* | **5610** | |\n\n"
        "Every test UAV reached its target.\n");
    EXPECT_NE(h.find("<h3>study: Scenario 1 (Table 8 layout)</h3>\n"), std::string::npos) << h;
    EXPECT_NE(h.find("<h4>Outcomes</h4>\n"), std::string::npos) << h;
    EXPECT_NE(h.find("<p>30 test UAVs, profile <code>paper</code>, a &lt;b&gt; &amp; c. second line of the paragraph.</p>"),
              std::string::npos) << h;
    EXPECT_NE(h.find("<thead><tr><th>algorithm</th><th>reached</th><th>COLLISION_TERRAIN</th></tr></thead>"), std::string::npos) << h;
    EXPECT_NE(h.find("<tr><td>SiMIDCS</td><td>119</td><td>0</td></tr>"), std::string::npos) << h;
    EXPECT_NE(h.find("<tr><td><i>lower bound (r = 0)</i></td><td><b>5610</b></td><td></td></tr>"), std::string::npos) << h;
    EXPECT_EQ(count(h, "<table>"), 1u);
    EXPECT_EQ(count(h, "<tr>"), 3u);  // the separator line is no row
    EXPECT_NE(h.find("<p>Every test UAV reached its target.</p>"), std::string::npos) << h;
}

TEST(HtmlReport, FiguresInlineSvgElsePngAsDataUri) {
    const fs::path dir = test::fresh_test_dir("figures");
    test::write_text(dir / "a.svg", "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg viewBox=\"0 0 10 10\"><rect/></svg>\n");
    test::write_text(dir / "b.png", std::string("\x89PNG", 4));
    const std::string a = analysis::html_figure(dir, "a");
    EXPECT_EQ(a, "<figure><svg viewBox=\"0 0 10 10\"><rect/></svg>\n<figcaption>a</figcaption></figure>\n");
    EXPECT_EQ(analysis::html_figure(dir, "b"),
              "<figure><img alt=\"b\" src=\"data:image/png;base64,iVBORw==\"><figcaption>b</figcaption></figure>\n");
    test::write_text(dir / "c.png", "ab");  // two bytes: one '=' of padding
    EXPECT_NE(analysis::html_figure(dir, "c").find("base64,YWI=\""), std::string::npos);
    EXPECT_EQ(analysis::html_figure(dir, "none"), "");
}

TEST(UavHtmlReport, SettingsOutcomeTablesAndMapsInOnePage) {
    const fs::path dir = test::fresh_test_dir("uav");
    test::write_text(dir / "uav_study.json",
                     R"({"kind": "uav-scenario", "name": "uav_tiny", "description": "two UAVs", "scenario": "scenario1",
                         "algorithms": ["SiMIDCS", "EO"], "uavs_per_mission": 2})");
    test::write_text(dir / "tables.md", "# uav_tiny: Scenario 1\n\n## Outcomes\n\n| algorithm | reached | TIMEOUT |\n|---|---|---|\n"
                                        "| SiMIDCS | 8 | 0 |\n| EO | 7 | 1 |\n");
    test::write_text(dir / "figures/altitude_cutaway.svg", "<svg id=\"cut\"></svg>\n");
    test::write_text(dir / "figures/top_EO.svg", "<svg id=\"topEO\"></svg>\n");
    test::write_text(dir / "figures/top_EO.png", "png");  // the SVG wins
    test::write_text(dir / "figures/mean_paths.png", "xyz");  // PNG only
    EXPECT_TRUE(uav::is_uav_output_dir(dir));
    const fs::path out = uav::write_uav_html_report(dir);
    EXPECT_EQ(out, dir / "report.html");
    const std::string h = test::read_text(out);
    EXPECT_NE(h.find("<title>mhbench: uav_tiny</title>"), std::string::npos);
    EXPECT_NE(h.find("<p>two UAVs</p>"), std::string::npos);
    EXPECT_NE(h.find("<tr><th>uavs_per_mission</th><td>2</td></tr>"), std::string::npos) << h;
    EXPECT_NE(h.find("<tr><td>EO</td><td>7</td><td>1</td></tr>"), std::string::npos) << h;
    // the maps first (mean paths, top views), then the other figures
    const auto mean = h.find("data:image/png;base64,eHl6"), top = h.find("<svg id=\"topEO\">"), cut = h.find("<svg id=\"cut\">");
    ASSERT_NE(mean, std::string::npos);
    ASSERT_NE(top, std::string::npos);
    ASSERT_NE(cut, std::string::npos);
    EXPECT_LT(mean, top);
    EXPECT_LT(top, cut);
    EXPECT_EQ(h.find("cG5n"), std::string::npos);  // top_EO.png not used
    EXPECT_EQ(h.find("src=\"http"), std::string::npos);
    EXPECT_EQ(h.find("<script"), std::string::npos);
    // a study folder of the harness is no UAV folder
    test::write_text(dir / "report.json", "{}");
    EXPECT_FALSE(uav::is_uav_output_dir(dir));
}

TEST(UavHtmlReport, MissingStudyFileIsNamed) {
    const fs::path dir = test::fresh_test_dir("missing");
    try {
        uav::write_uav_html_report(dir);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find((dir / "uav_study.json").string() + ": not found"), std::string::npos) << e.what();
    }
    test::write_text(dir / "uav_study.json", "{\"name\": ");
    try {
        uav::write_uav_html_report(dir);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        // The one JSON reader names the file, the line and the column.
        EXPECT_NE(std::string(e.what()).find((dir / "uav_study.json").string() + ":1:10: malformed JSON"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace mh
