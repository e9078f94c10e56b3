// Figures of the UAV experiments (paper Figs. 22-31; docs/uav-planner.md,
// "Figures") drawn from the output files of `mhbench uav run`
// (trajectories.csv, pursuit_min_distance.csv, manifest.json, the optional
// terrain dumps) through gnuplot, with the harness's figure mechanism
// (experiments/analysis/figures.hpp: NAME.dat + NAME.gp, then NAME.png and NAME.svg).
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/analysis/figures.hpp"
#include "planning/dgm.hpp"
#include "planning/scenario.hpp"

namespace mh::uav {

// Bad or missing input: the message names the file, the line and the field.
struct FigureInputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One UAV's positions t = 0, 1, ... from trajectories.csv.
struct Track {
    std::string algorithm;  // empty for interference UAVs
    std::string uav_id;     // "7", "I.3", "evader"
    bool planned = true;    // kind planned / scripted
    int mission = 0;
    std::vector<Vec3> points;
};
struct TrajectoryData {
    std::string scenario;  // scenario1, scenario2 or pursuit (the same on every row)
    std::vector<Track> tracks;
    // The algorithms of the planned tracks, in order of first appearance.
    std::vector<std::string> algorithms() const;
};
// Rows of one UAV must be consecutive with t = 0, 1, 2, ...; columns are found
// by the header names (scenario, algorithm, uav_id, kind, mission, t, x, y, z).
TrajectoryData parse_trajectories(std::string_view content, const std::string& name);
TrajectoryData read_trajectories(const std::filesystem::path& file);

// The mean paths p̄_i(k) of mean_paths.csv (spec 6.4): one per algorithm and
// mission, k = 0, 1, ... (every algorithm, also those without trajectories).
struct MeanPath {
    std::string algorithm;
    int mission = 0;
    int line = 0;  // the line of its k = 0 row, for errors
    std::vector<Vec3> points;
};
struct MeanPathData {
    std::string scenario;  // the same on every row
    std::vector<MeanPath> paths;
    // The algorithms in order of first appearance.
    std::vector<std::string> algorithms() const;
};
// Columns by header name (scenario, algorithm, mission, k, x, y, z); the rows
// of one (algorithm, mission) are consecutive with k = 0, 1, 2, ..., each pair
// once; missions >= 1.
MeanPathData parse_mean_paths(std::string_view content, const std::string& name);
MeanPathData read_mean_paths(const std::filesystem::path& file);

struct MinDistanceRow {
    std::string algorithm;
    int t = 0;
    double distance = 0;  // NaN when the field is empty (fewer than two pursuers flying)
};
std::vector<MinDistanceRow> parse_min_distance(std::string_view content, const std::string& name);

// s_k of the altitude cut-aways (spec 6.4): the horizontal projection of p - S
// on E - S divided by |E - S|_h^2 (0 at the start, 1 at the end point).
double mission_progress(const Mission& mission, const Vec3& p);
// The paper's mission colours: 1 red, 2 green, 3 yellow, 4 purple ("#rrggbb").
std::string mission_colour(int mission);

struct UavFigureOptions {
    analysis::FigureOptions plot;
    // The text of trajectories.csv to draw from instead of DIR/trajectories.csv
    // (a run draws every algorithm's flights even when the file keeps fewer).
    std::optional<std::string> trajectories;
    int terrain_step = 0;  // heat-map / surface cell size in m (0: 4 for Scenario 1, 5 for Scenario 2)
};

// The figures of one output directory (scenario or pursuit, from the
// `scenario` column) into `figure_dir`:
//   scenario: terrain.dat (the max-pooled heat map shared by the top views and
//   the 3-D view), top_ALG (all paths of an algorithm, Figs. 24/26),
//   top_first4 (the first UAV of each mission, Figs. 23/29), view3d (Figs.
//   22/28), altitude_cutaway (every algorithm, Figs. 25/30), terrain_profile_ALG
//   (z, h and h + H_safe along the first UAV of each mission, Fig. 27),
//   mean_paths (when DIR/mean_paths.csv exists: the mean path of every
//   algorithm and mission, coloured by algorithm, PNG and SVG);
//   pursuit: pursuit_top_ALG (Fig. 31) and pursuit_min_distance.
// Without DIR/trajectories.csv but with DIR/mean_paths.csv (a run with
// trajectories "none"), the scenario comes from mean_paths.csv and only
// terrain.dat and mean_paths are drawn; without either file the error names
// trajectories.csv.
// Terrain: DIR/terrain_planning.dgm and terrain_physical.dgm when dumped, else
// build_world; either must match the checksums of DIR/manifest.json if present.
// Every figure as PNG and SVG (the top views' heat map is embedded in the SVG
// as a PNG image; the 3-D surface and the 960-curve cut-away make SVGs of
// 1-2.5 MB).
analysis::FigureResult write_uav_figures(const std::filesystem::path& results_dir, const std::filesystem::path& figure_dir,
                                         const UavFigureOptions& options = {});

}  // namespace mh::uav
