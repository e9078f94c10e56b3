// UAV figures (experiments/uav/uav_figures.hpp): on tiny synthetic output
// directories, the expected files, the values in the .dat files (s_k, mission
// colours, the terrain under a path, pursuit markers, the mean paths of
// mean_paths.csv), errors naming file, line and field, and gnuplot rendering
// when it is installed.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "experiments/analysis/figures.hpp"
#include "experiments/io/subprocess.hpp"
#include "experiments/uav/uav_figures.hpp"
#include "planning/terrain_io.hpp"
#include "tests/support/report_fixture.hpp"

namespace mh::uav {
namespace {

namespace fs = std::filesystem;

const char* kHeader = "scenario,algorithm,uav_id,kind,mission,t,x,y,z,l,theta,phi,C1,C2,C3,C4,C5,C6,cost,fes_used\n";

std::string row(const std::string& sc, const std::string& alg, const std::string& id, const std::string& kind, int mission, int t, double x,
                double y, double z) {
    return fmt::format("{},{},{},{},{},{},{:.4f},{:.4f},{:.4f},,,,,,,,,,,\n", sc, alg, id, kind, mission, t, x, y, z);
}

// Scenario 1, algorithms A and B; UAV 1 flies mission 1 through its midpoint,
// UAV 2 mission 2; interference UAV I.1; a 513 x 513 planning DGM of zeros
// with 30 m in the cell (103, 52) under mission 1's start.
fs::path scenario_dir(const std::string& name) {
    const fs::path dir = mh::test::fresh_test_dir(name);
    std::string csv = kHeader;
    for (const std::string alg : {"A", "B"}) {
        csv += row("scenario1", alg, "1", "planned", 1, 0, 102.6, 51.3, 100);
        csv += row("scenario1", alg, "1", "planned", 1, 1, 205.2, 256.5, 110);  // S + (E - S) / 2
        csv += row("scenario1", alg, "1", "planned", 1, 2, 307.8, 461.7, 100);  // E
        csv += row("scenario1", alg, "2", "planned", 2, 0, 205.2, 51.3, 100);
        csv += row("scenario1", alg, "2", "planned", 2, 1, 205.2 - 410.4 / 4, 51.3 + 205.2 / 4, 105);  // perpendicular: s = 0
    }
    csv += row("scenario1", "", "I.1", "scripted", 0, 0, 76.8, 100, 100);
    csv += row("scenario1", "", "I.1", "scripted", 0, 1, 81.8, 100, 100);
    mh::test::write_text(dir / "trajectories.csv", csv);
    Dgm h(513, 513, 0.0);
    h.at(103, 52) = 30;
    write_dgm(h, dir / "terrain_planning.dgm");
    return dir;
}

fs::path pursuit_dir(const std::string& name) {
    const fs::path dir = mh::test::fresh_test_dir(name);
    std::string csv = kHeader;
    for (int t = 0; t <= 11; ++t) csv += row("pursuit", "X", "1", "planned", 0, t, 100 + 10 * t, 200, 100);
    for (int t = 0; t <= 3; ++t) csv += row("pursuit", "X", "2", "planned", 0, t, 300, 100 + 5 * t, 100);
    for (int t = 0; t <= 11; ++t) csv += row("pursuit", "X", "evader", "scripted", 0, t, 376.5, 256.5 + t, 100);
    mh::test::write_text(dir / "trajectories.csv", csv);
    mh::test::write_text(dir / "pursuit_min_distance.csv",
                         "scenario,algorithm,t,min_distance\npursuit,X,0,223.606798\npursuit,X,1,200.5\npursuit,X,4,\n");
    return dir;
}

// mean_paths.csv of Scenario 1: algorithms A (missions 1, 2) and B (missions
// 1, 2), a few points each; the columns in another order than the run writes
// them, with an extra one.
const char* kMeanPaths =
    "algorithm,scenario,k,mission,extra,x,y,z\n"
    "A,scenario1,0,1,q,102.6,51.3,100\n"
    "A,scenario1,1,1,q,150.04,140.96,101.5\n"
    "A,scenario1,2,1,q,307.8,461.7,100\n"
    "A,scenario1,0,2,q,205.2,51.3,100\n"
    "A,scenario1,1,2,q,410.4,461.7,100\n"
    "B,scenario1,0,1,q,102.6,51.3,100\n"
    "B,scenario1,1,1,q,99.96,60.04,100\n"
    "B,scenario1,0,2,q,205.2,51.3,100\n"
    "B,scenario1,1,2,q,300,250,110\n"
    "B,scenario1,2,2,q,410.4,461.7,100\n";

// A scenario directory without trajectories.csv (a run with trajectories
// "none"): mean_paths.csv and the 513 x 513 zero planning DGM.
fs::path mean_only_dir(const std::string& name) {
    const fs::path dir = mh::test::fresh_test_dir(name);
    mh::test::write_text(dir / "mean_paths.csv", kMeanPaths);
    write_dgm(Dgm(513, 513, 0.0), dir / "terrain_planning.dgm");
    return dir;
}

// The index blocks of a .dat file (separated by two blank lines).
std::vector<std::string> dat_blocks(const std::string& text) {
    std::vector<std::string> out;
    std::size_t pos = 0;
    while (true) {
        const std::size_t sep = text.find("\n\n\n", pos);
        out.push_back(text.substr(pos, sep == std::string::npos ? std::string::npos : sep + 1 - pos));
        if (sep == std::string::npos) break;
        pos = sep + 3;
    }
    return out;
}

std::string mean_error(const std::string& content) {
    try {
        parse_mean_paths(content, "m.csv");
    } catch (const FigureInputError& e) {
        return e.what();
    }
    return "(no error)";
}

UavFigureOptions no_gnuplot() {
    UavFigureOptions o;
    o.plot.run_gnuplot = false;
    return o;
}

std::string error_of(const fs::path& dir) {
    try {
        write_uav_figures(dir, dir / "figures", no_gnuplot());
    } catch (const FigureInputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(UavFigures, MissionProgressAndColours) {
    const Mission m{1, {102.6, 51.3, 100}, {307.8, 461.7, 100}};
    EXPECT_DOUBLE_EQ(mission_progress(m, m.start), 0.0);
    EXPECT_DOUBLE_EQ(mission_progress(m, m.end), 1.0);
    EXPECT_NEAR(mission_progress(m, {205.2, 256.5, 0}), 0.5, 1e-15);
    // a horizontal offset perpendicular to the mission line does not change s_k; z never does
    EXPECT_NEAR(mission_progress(m, {205.2 - 410.4, 256.5 + 205.2, 999}), 0.5, 1e-15);
    EXPECT_NEAR(mission_progress(m, {102.6 + 2 * 205.2, 51.3 + 2 * 410.4, 100}), 2.0, 1e-14);
    EXPECT_EQ(mission_colour(1), "#d62728");  // red
    EXPECT_EQ(mission_colour(2), "#2ca02c");  // green
    EXPECT_EQ(mission_colour(3), "#d4a900");  // yellow
    EXPECT_EQ(mission_colour(4), "#8e44ad");  // purple
}

TEST(UavFigures, ScenarioFilesAndData) {
    const fs::path dir = scenario_dir("scenario");
    const fs::path out = dir / "figures";
    const auto r = write_uav_figures(dir, out, no_gnuplot());
    for (const std::string n : {"top_first4", "top_A", "top_B", "view3d", "altitude_cutaway", "terrain_profile_A", "terrain_profile_B"}) {
        EXPECT_TRUE(fs::exists(out / (n + ".dat"))) << n;
        EXPECT_TRUE(fs::exists(out / (n + ".gp"))) << n;
    }
    EXPECT_EQ(r.scripts.size(), 7u);
    EXPECT_TRUE(r.images.empty());
    EXPECT_TRUE(fs::exists(out / "terrain.dat"));

    // s_k and the mission column: UAV 1 at S, the midpoint and E; UAV 2 perpendicular to its line
    const std::string cut = mh::test::read_text(out / "altitude_cutaway.dat");
    EXPECT_NE(cut.find("# index 0: A; columns: s_k, z, mission\n0.0000 100.0 1\n0.5000 110.0 1\n1.0000 100.0 1\n\n"
                       "0.0000 100.0 2\n0.0000 105.0 2\n\n\n# index 1: B;"),
              std::string::npos)
        << cut;
    // mission colours: the mission column is read with `lc variable`, line types 1..4 are the colours
    const std::string top = mh::test::read_text(out / "top_A.dat");
    EXPECT_NE(top.find("102.6 51.3 1\n205.2 256.5 1\n307.8 461.7 1\n\n205.2 51.3 2\n"), std::string::npos) << top;
    EXPECT_NE(top.find("102.60 410.40 15.39 1\n102.60 102.60 15.39 2\n"), std::string::npos);  // Table 4 cylinders 1, 2
    EXPECT_EQ(top.find("76.8"), std::string::npos);  // interference trails only in top_first4
    EXPECT_NE(mh::test::read_text(out / "top_first4.dat").find("76.8 100.0 0\n81.8 100.0 0\n"), std::string::npos);
    const std::string gp = mh::test::read_text(out / "top_A.gp");
    EXPECT_NE(gp.find("set linetype 1 lc rgb '#d62728'"), std::string::npos);
    EXPECT_NE(gp.find("set linetype 4 lc rgb '#8e44ad'"), std::string::npos);
    EXPECT_NE(gp.find("'top_A.dat' index 0 using 1:2:3 with lines lc variable"), std::string::npos) << gp;
    EXPECT_NE(gp.find("set size ratio -1"), std::string::npos);
    EXPECT_NE(gp.find("'terrain.dat' matrix using (($1 + 0.5) * 4):(($2 + 0.5) * 4):3 with image"), std::string::npos) << gp;
    // the terrain under UAV 1 (planning DGM, H_safe = 20): 30 m at the start cell, 0 beyond it; the first
    // segment (229.4 m horizontally) is sampled 230 times, the second sample at s = 0.5 / 230
    const std::string prof = mh::test::read_text(out / "terrain_profile_A.dat");
    EXPECT_NE(prof.find("columns: s_k, h, h + H_safe\n0.0000 30.00 50.00\n0.0022 0.00 20.00\n"), std::string::npos) << prof.substr(0, 600);
    // the heat map (matrix: line = y block, column = x block, 129 x 129 blocks of 4 x 4 cells): the
    // block of cells 101..104 x 49..52 is column 25 of data line 12 (0-based), its maximum 30
    std::vector<std::vector<std::string>> grid;
    {
        std::istringstream in(mh::test::read_text(out / "terrain.dat"));
        std::string line;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            std::istringstream ls(line);
            std::vector<std::string> v;
            for (std::string x; ls >> x;) v.push_back(x);
            grid.push_back(v);
        }
    }
    ASSERT_EQ(grid.size(), 129u);
    ASSERT_EQ(grid[12].size(), 129u);
    EXPECT_EQ(grid[12][25], "30");
    EXPECT_EQ(grid[12][24], "0");
    EXPECT_EQ(grid[11][25], "0");
    EXPECT_EQ(grid[13][25], "0");
    // PNG only but for top_first4 (the 3-D surface, 120-path and densely sampled figures)
    EXPECT_NE(mh::test::read_text(out / "view3d.gp").find("set output outbase.'.svg'"), std::string::npos);
    EXPECT_NE(mh::test::read_text(out / "top_A.gp").find("set output outbase.'.svg'"), std::string::npos);
    EXPECT_NE(mh::test::read_text(out / "top_first4.gp").find("set output outbase.'.svg'"), std::string::npos);
}

TEST(UavFigures, PursuitMarkersAndMinimumDistance) {
    const fs::path dir = pursuit_dir("pursuit");
    const fs::path out = dir / "figures";
    const auto r = write_uav_figures(dir, out, no_gnuplot());
    EXPECT_EQ(r.scripts.size(), 2u);
    const std::string top = mh::test::read_text(out / "pursuit_top_X.dat");
    // markers every 10 steps (pursuer 1: t = 0, 10; pursuer 2: t = 0), last positions, the evader's markers
    EXPECT_NE(top.find("columns: x, y, pursuer, t\n100.00 200.00 1 0\n200.00 200.00 1 10\n\n300.00 100.00 2 0\n\n\n"), std::string::npos)
        << top;
    EXPECT_NE(top.find("last positions; columns: x, y, pursuer, t\n210.00 200.00 1 11\n300.00 115.00 2 3\n"), std::string::npos);
    EXPECT_NE(top.find("evader every 10 steps; columns: x, y, t\n376.50 256.50 0\n376.50 266.50 10\n"), std::string::npos);
    const std::string md = mh::test::read_text(out / "pursuit_min_distance.dat");
    EXPECT_NE(md.find("# index 0: X; columns: t, minimum distance (m)\n0 223.6068\n1 200.5000\n4 ?\n"), std::string::npos) << md;
    EXPECT_NE(mh::test::read_text(out / "pursuit_min_distance.gp").find("30 with lines"), std::string::npos);
}

TEST(UavFigures, ErrorsNameFileLineAndField) {
    const fs::path dir = mh::test::fresh_test_dir("errors");
    EXPECT_NE(error_of(dir).find((dir / "trajectories.csv").string() + ": cannot open the file"), std::string::npos) << error_of(dir);

    const std::string t = (dir / "trajectories.csv").string();
    mh::test::write_text(dir / "trajectories.csv", std::string(kHeader) + row("scenario1", "A", "1", "planned", 1, 0, 1, 2, 3) +
                                                       "scenario1,A,1,planned,1,1,abc,2,3,,,,,,,,,,,\n");
    EXPECT_NE(error_of(dir).find(t + ":3: field 'x': not a finite number: 'abc'"), std::string::npos) << error_of(dir);
    mh::test::write_text(dir / "trajectories.csv", std::string(kHeader) + row("scenario1", "A", "1", "planned", 1, 0, 1, 2, 3) +
                                                       "scenario1,A,1,planned,1,1,4,5\n");
    EXPECT_NE(error_of(dir).find(t + ":3: 8 fields, the header has 20"), std::string::npos) << error_of(dir);
    mh::test::write_text(dir / "trajectories.csv", "scenario,algorithm,uav_id,kind,mission,t,x,y\n");
    EXPECT_NE(error_of(dir).find(t + ":1: the header has no column 'z'"), std::string::npos) << error_of(dir);
    mh::test::write_text(dir / "trajectories.csv", std::string(kHeader) + row("scenario1", "A", "1", "planned", 1, 0, 1, 2, 3) +
                                                       row("scenario1", "A", "1", "planned", 1, 2, 1, 2, 3));
    EXPECT_NE(error_of(dir).find(t + ":3: field 't': t = 2 of UAV 1, expected t = 1"), std::string::npos) << error_of(dir);
    mh::test::write_text(dir / "trajectories.csv", std::string(kHeader) + row("scenario1", "A", "1", "flying", 1, 0, 1, 2, 3));
    EXPECT_NE(error_of(dir).find(t + ":2: field 'kind': 'flying' is neither"), std::string::npos) << error_of(dir);
    mh::test::write_text(dir / "trajectories.csv", std::string(kHeader) + row("scenario1", "A", "1", "planned", 7, 0, 1, 2, 3));
    EXPECT_NE(error_of(dir).find("UAV 1 (A): mission 7 is not a mission of scenario1"), std::string::npos) << error_of(dir);
    mh::test::write_text(dir / "trajectories.csv", std::string(kHeader) + row("scenario9", "A", "1", "planned", 1, 0, 1, 2, 3));
    EXPECT_NE(error_of(dir).find(t + ":2: field 'scenario': 'scenario9' is not"), std::string::npos) << error_of(dir);

    // pursuit: the minimum-distance file
    const fs::path p = pursuit_dir("errors_pursuit");
    mh::test::write_text(p / "pursuit_min_distance.csv", "scenario,algorithm,t,min_distance\npursuit,X,zero,1\n");
    EXPECT_NE(error_of(p).find((p / "pursuit_min_distance.csv").string() + ":2: field 't': not an integer: 'zero'"), std::string::npos)
        << error_of(p);

    // a terrain that does not match the manifest's checksum
    const fs::path s = scenario_dir("errors_manifest");
    mh::test::write_text(s / "manifest.json", R"({"dgm_checksums": {"physical": "0000000000000000", "planning": "0000000000000000"}})");
    EXPECT_NE(error_of(s).find((s / "manifest.json").string() + ": field 'dgm_checksums.physical' is 0000000000000000"),
              std::string::npos)
        << error_of(s);
}

TEST(UavFigures, MeanPathsParse) {
    const MeanPathData d = parse_mean_paths(kMeanPaths, "m.csv");
    EXPECT_EQ(d.scenario, "scenario1");
    EXPECT_EQ(d.algorithms(), (std::vector<std::string>{"A", "B"}));
    ASSERT_EQ(d.paths.size(), 4u);
    EXPECT_EQ(d.paths[0].algorithm, "A");
    EXPECT_EQ(d.paths[0].mission, 1);
    EXPECT_EQ(d.paths[0].line, 2);
    ASSERT_EQ(d.paths[0].points.size(), 3u);
    EXPECT_DOUBLE_EQ(d.paths[0].points[1].x, 150.04);
    EXPECT_DOUBLE_EQ(d.paths[0].points[1].y, 140.96);
    EXPECT_DOUBLE_EQ(d.paths[0].points[1].z, 101.5);
    EXPECT_EQ(d.paths[1].mission, 2);
    EXPECT_EQ(d.paths[1].points.size(), 2u);
    EXPECT_EQ(d.paths[3].algorithm, "B");
    EXPECT_EQ(d.paths[3].mission, 2);
    EXPECT_EQ(d.paths[3].line, 9);
    ASSERT_EQ(d.paths[3].points.size(), 3u);
    EXPECT_DOUBLE_EQ(d.paths[3].points[1].z, 110.0);
    // the run's own layout, with CRLF line ends
    const MeanPathData r = parse_mean_paths("scenario,algorithm,mission,k,x,y,z\r\nscenario2,X,3,0,750,100,40\r\n", "m.csv");
    ASSERT_EQ(r.paths.size(), 1u);
    EXPECT_EQ(r.scenario, "scenario2");
    EXPECT_EQ(r.paths[0].mission, 3);
    EXPECT_DOUBLE_EQ(r.paths[0].points[0].x, 750.0);

    const std::string h = "scenario,algorithm,mission,k,x,y,z\n", a0 = "scenario1,A,1,0,1,2,3\n";
    EXPECT_EQ(mean_error(h + a0 + "scenario1,A,1,1,abc,2,3\n"), "m.csv:3: field 'x': not a finite number: 'abc'");
    EXPECT_EQ(mean_error(h + a0 + "scenario1,A,1,1,1,2\n"), "m.csv:3: 6 fields, the header has 7");
    EXPECT_EQ(mean_error("scenario,algorithm,mission,x,y,z\n" + a0), "m.csv:1: the header has no column 'k'");
    EXPECT_EQ(mean_error(h + a0 + "scenario1,A,1,2,1,2,3\n"), "m.csv:3: field 'k': k = 2 of A mission 1, expected k = 1");
    EXPECT_EQ(mean_error(h + a0 + "scenario1,B,1,1,1,2,3\n"), "m.csv:3: field 'k': k = 1 of B mission 1 does not follow its k = 0 row");
    EXPECT_EQ(mean_error(h + a0 + "scenario1,A,2,0,1,2,3\n" + a0),
              "m.csv:4: field 'k': A mission 1 begins again (k = 0), its first row is line 2");
    EXPECT_EQ(mean_error(h + a0 + "scenario1,A,0,0,1,2,3\n"), "m.csv:3: field 'mission': 0 is not a mission number (>= 1)");
    EXPECT_EQ(mean_error(h + "scenario1,A,one,0,1,2,3\n"), "m.csv:2: field 'mission': not an integer: 'one'");
    EXPECT_EQ(mean_error(h + a0 + "scenario2,B,1,0,1,2,3\n"), "m.csv:3: field 'scenario': 'scenario2', the file began with 'scenario1'");
    EXPECT_EQ(mean_error(h + "scenario1,,1,0,1,2,3\n"), "m.csv:2: field 'algorithm': empty");
    EXPECT_EQ(mean_error(h + a0 + "\n" + a0), "m.csv:3: blank line inside the table");
    EXPECT_EQ(mean_error(h), "m.csv: no data rows");
    EXPECT_EQ(mean_error(""), "m.csv: empty file (no header line)");
}

TEST(UavFigures, MeanPathsFigureWithoutTrajectories) {
    const fs::path dir = mean_only_dir("mean_only");
    const fs::path out = dir / "figures";
    const auto r = write_uav_figures(dir, out, no_gnuplot());
    // only the mean paths can be drawn (and the heat map they share)
    ASSERT_EQ(r.scripts.size(), 1u);
    EXPECT_EQ(r.scripts[0].filename(), "mean_paths.gp");
    EXPECT_EQ(r.data, (std::vector<fs::path>{out / "terrain.dat", out / "mean_paths.dat"}));
    EXPECT_TRUE(fs::exists(out / "terrain.dat"));

    const std::vector<std::string> b = dat_blocks(mh::test::read_text(out / "mean_paths.dat"));
    ASSERT_EQ(b.size(), 4u);  // A, B, the cylinders, the missions
    EXPECT_EQ(b[0].substr(b[0].find("# index 0")),
              "# index 0: A: mean paths of missions 1, 2; columns: x, y, mission\n"
              "102.6 51.3 1\n150.0 141.0 1\n307.8 461.7 1\n\n"
              "205.2 51.3 2\n410.4 461.7 2\n");
    EXPECT_EQ(b[1],
              "# index 1: B: mean paths of missions 1, 2; columns: x, y, mission\n"
              "102.6 51.3 1\n100.0 60.0 1\n\n"
              "205.2 51.3 2\n300.0 250.0 2\n410.4 461.7 2\n");
    EXPECT_EQ(b[2].rfind("# index 2: static cylinders (Table 4); columns: cx, cy, r, id\n102.60 410.40 15.39 1\n", 0), 0u) << b[2];
    // the missions of the file only; the labels 20.48 m (4 % of 512) from the start, perpendicular to
    // the mission line, towards the centre (257, 257): mission 1 to the lower right, mission 2 to the upper left
    EXPECT_EQ(b[3],
              "# index 3: mission start and end points (Table 6) and the mission label's position; columns: start x, start y, "
              "end x, end y, mission, label x, label y\n"
              "102.60 51.30 307.80 461.70 1 120.92 42.14\n"
              "205.20 51.30 410.40 461.70 2 186.88 60.46\n");

    const std::string gp = mh::test::read_text(out / "mean_paths.gp");
    EXPECT_NE(gp.find("'terrain.dat' matrix using (($1 + 0.5) * 4):(($2 + 0.5) * 4):3 with image"), std::string::npos) << gp;
    EXPECT_NE(gp.find("'mean_paths.dat' index 0 using 1:2 with lines lt 101 title 'A' noenhanced"), std::string::npos) << gp;
    EXPECT_NE(gp.find("'mean_paths.dat' index 1 using 1:2 with lines lt 102 title 'B' noenhanced"), std::string::npos) << gp;
    // distinct colours, the first algorithm drawn wider (nested bands where the paths coincide)
    EXPECT_NE(gp.find("set linetype 101 lc rgb '#1f77b4' lw 3.4 dt 1\n"), std::string::npos) << gp;
    EXPECT_NE(gp.find("set linetype 102 lc rgb '#d62728' lw 1 dt 1\n"), std::string::npos) << gp;
    EXPECT_NE(gp.find("'mean_paths.dat' index 3 using 1:2 with points pt 5"), std::string::npos);
    EXPECT_NE(gp.find("'mean_paths.dat' index 3 using 3:4:(10) with circles"), std::string::npos);
    EXPECT_NE(gp.find("'mean_paths.dat' index 3 using 6:7:(sprintf('%d', $5)) with labels"), std::string::npos);
    EXPECT_NE(gp.find("'mean_paths.dat' index 2 using 1:2:3 with circles"), std::string::npos);
    EXPECT_NE(gp.find("set size ratio -1\nset xrange [1:513]\nset yrange [1:513]\n"), std::string::npos);
    EXPECT_NE(gp.find("set output outbase.'.svg'"), std::string::npos);
}

TEST(UavFigures, MeanPathsBesideTrajectories) {
    const fs::path dir = scenario_dir("mean_beside");
    const auto plain = write_uav_figures(dir, dir / "plain", no_gnuplot());
    mh::test::write_text(dir / "mean_paths.csv", kMeanPaths);
    const auto r = write_uav_figures(dir, dir / "figures", no_gnuplot());
    EXPECT_EQ(plain.scripts.size(), 7u);
    ASSERT_EQ(r.scripts.size(), 8u);
    EXPECT_EQ(r.scripts.back().filename(), "mean_paths.gp");
    // the other figures do not change
    for (const auto& f : plain.scripts) {
        const std::string n = f.stem().string();
        EXPECT_EQ(mh::test::read_text(dir / "figures" / (n + ".dat")), mh::test::read_text(f.parent_path() / (n + ".dat"))) << n;
        EXPECT_EQ(mh::test::read_text(dir / "figures" / (n + ".gp")), mh::test::read_text(f)) << n;
    }
    EXPECT_EQ(mh::test::read_text(dir / "figures" / "terrain.dat"), mh::test::read_text(dir / "plain" / "terrain.dat"));
    EXPECT_NE(mh::test::read_text(dir / "figures" / "mean_paths.dat").find("# index 1: B: mean paths of missions 1, 2"), std::string::npos);
}

TEST(UavFigures, MeanPathsErrors) {
    // neither file: the error names trajectories.csv (as without mean paths)
    const fs::path e = mh::test::fresh_test_dir("mean_none");
    EXPECT_NE(error_of(e).find((e / "trajectories.csv").string() + ": cannot open the file"), std::string::npos) << error_of(e);
    // a mission the scenario does not have
    const fs::path m = mean_only_dir("mean_mission");
    const std::string mf = (m / "mean_paths.csv").string();
    mh::test::write_text(m / "mean_paths.csv", "scenario,algorithm,mission,k,x,y,z\nscenario1,A,1,0,1,2,3\nscenario1,A,5,0,1,2,3\n");
    EXPECT_EQ(error_of(m), mf + ":3: field 'mission': 5 (A) is not a mission of scenario1 (1..4)");
    // a bad row, found before anything is drawn
    mh::test::write_text(m / "mean_paths.csv", "scenario,algorithm,mission,k,x,y,z\nscenario1,A,1,0,1,2,inf\n");
    EXPECT_EQ(error_of(m), mf + ":2: field 'z': not a finite number: 'inf'");
    // not a scenario
    mh::test::write_text(m / "mean_paths.csv", "scenario,algorithm,mission,k,x,y,z\npursuit,A,1,0,1,2,3\n");
    EXPECT_NE(error_of(m).find(mf + ":2: field 'scenario': 'pursuit' is not scenario1, scenario2"), std::string::npos) << error_of(m);
    // another scenario than trajectories.csv
    const fs::path t = scenario_dir("mean_other_scenario");
    mh::test::write_text(t / "mean_paths.csv", "scenario,algorithm,mission,k,x,y,z\nscenario2,A,1,0,1,2,3\n");
    EXPECT_EQ(error_of(t), (t / "mean_paths.csv").string() + ":2: field 'scenario': 'scenario2', " + (t / "trajectories.csv").string() +
                               " has 'scenario1'");
}

TEST(UavFigures, GnuplotDrawsAndScriptsRegenerate) {
    const auto gnuplot = analysis::find_program("gnuplot");
    if (!gnuplot) GTEST_SKIP() << "gnuplot is not installed";
    const fs::path dir = scenario_dir("gnuplot");
    const fs::path out = dir / "figures";
    const auto r = write_uav_figures(dir, out);
    EXPECT_EQ(r.message, "");
    EXPECT_EQ(r.images.size(), 14u);  // 7 figures, each PNG and SVG
    for (const auto& img : r.images) {
        if (img.extension() == ".png") {
            EXPECT_TRUE(fs::exists(fs::path(img).replace_extension(".svg"))) << img;
        }
    }
    const std::string png = mh::test::read_text(out / "altitude_cutaway.png");
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_NE(mh::test::read_text(out / "top_first4.svg").find("<svg"), std::string::npos);
    for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    fs::remove(out / "terrain_profile_B.png");
    const analysis::ProcessResult run = analysis::run_program(*gnuplot, {"terrain_profile_B.gp"}, out);
    EXPECT_EQ(run.exit_code, 0) << run.error_output;
    EXPECT_GT(fs::file_size(out / "terrain_profile_B.png"), 1000u);

    const fs::path p = pursuit_dir("gnuplot_pursuit");
    const auto rp = write_uav_figures(p, p / "figures");
    EXPECT_EQ(rp.message, "");
    EXPECT_EQ(rp.images.size(), 4u);

    const fs::path m = mean_only_dir("gnuplot_mean");
    const auto rm = write_uav_figures(m, m / "figures");
    EXPECT_EQ(rm.message, "");
    EXPECT_EQ(rm.images.size(), 2u);  // PNG and SVG
    EXPECT_EQ(mh::test::read_text(m / "figures" / "mean_paths.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string svg = mh::test::read_text(m / "figures" / "mean_paths.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find(">A<"), std::string::npos);  // the key names the algorithms
    EXPECT_NE(svg.find(">B<"), std::string::npos);
}

}  // namespace
}  // namespace mh::uav
