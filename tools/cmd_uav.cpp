// `mhbench uav run FILE --out DIR [--threads N]`: the UAV experiments
// (experiments/uav/uav_experiment.hpp; docs/uav-planner.md).
// `mhbench uav figures DIR [--out FIGDIR]`: their figures (experiments/uav/uav_figures.hpp).
// `mhbench uav steps DIR`: why steps were shorter than l_max (experiments/uav/uav_steps.hpp).
#include <cstdio>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "experiments/harness/runner.hpp"
#include "experiments/uav/uav_experiment.hpp"
#include "experiments/uav/uav_figures.hpp"
#include "experiments/uav/uav_steps.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

struct UavArgs {
    std::string file, out, paper_tables, trajectories, shard;
    int threads = 0;
    bool force = false, no_progress = false, no_figures = false;
};

struct FigureArgs {
    std::string dir, out, gnuplot = "gnuplot";
    int terrain_step = 0;
    bool no_gnuplot = false;
};

void setup(CLI::App& app) {
    static UavArgs a;
    auto* uav = app.add_subcommand("uav", "UAV swarm path-planning experiments (PSCM)");
    uav->require_subcommand(1);
    auto* run = uav->add_subcommand("run", "Run or resume a UAV study (kind uav-scenario or uav-pursuit): flights, outputs, figures");
    run->add_option("study", a.file, "Study file (JSON)")->required();
    run->add_option("--out", a.out, "Output directory (run log flights.jsonl and the outputs)")->required();
    run->add_option("--threads", a.threads, "Parallel flights (default: OpenMP's; at most the flights to fly)")->check(in_range(0, 1000000));
    run->add_option("--paper-tables", a.paper_tables, "The paper's Tables 8-9 (JSON) for the comparison");
    run->add_option("--trajectories", a.trajectories,
                    "Override the study's trajectories: all, none or comma-separated algorithm labels");
    run->add_flag("--force", a.force, "Run into a directory that holds another study (its log is set aside)");
    run->add_flag("--no-progress", a.no_progress, "No line per finished flight on stderr");
    run->add_option("--shard", a.shard, "Fly only shard K of N (K/N): flight k goes to shard k mod N; then `mhbench merge`");
    run->add_flag("--no-figures", a.no_figures, "Write the outputs only, not the figures (`mhbench uav figures DIR` draws them)");
    run->callback([] {
        const Shard shard = a.shard.empty() ? Shard{} : parse_shard(a.shard);
        mh::uav::run_uav_study_file(a.file, {.out = a.out, .threads = a.threads, .progress = !a.no_progress,
                                             .force = a.force, .paper_tables = a.paper_tables,
                                             .trajectories = a.trajectories, .figures = !a.no_figures,
                                             .shard = shard.index, .shards = shard.count});
    });

    static FigureArgs f;
    auto* fig = uav->add_subcommand("figures", "Figures of a UAV output directory (paper Figs. 22-31) through gnuplot");
    fig->add_option("dir", f.dir, "Output directory of `mhbench uav run` (trajectories.csv, ...)")->required();
    fig->add_option("--out", f.out, "Figure directory (default: DIR/figures)");
    fig->add_option("--gnuplot", f.gnuplot, "gnuplot program (name in PATH or path)");
    fig->add_option("--terrain-step", f.terrain_step, "Heat-map cell size in m (default 4 for Scenario 1, 5 for Scenario 2)")
        ->check(in_range(1, 1000));
    fig->add_flag("--no-gnuplot", f.no_gnuplot, "Write the .dat and .gp files only");
    fig->callback([] {
        const std::string out = f.out.empty() ? f.dir + "/figures" : f.out;
        const auto r = mh::uav::write_uav_figures(
            f.dir, out, {.plot = {.gnuplot = f.gnuplot, .run_gnuplot = !f.no_gnuplot}, .terrain_step = f.terrain_step});
        std::printf("%s", fmt::format("{} figure scripts and {} images in {}\n", r.scripts.size(), r.images.size(), out).c_str());
        if (!r.message.empty()) {
            std::fprintf(stderr, "%s\n", r.message.c_str());
            if (f.no_gnuplot == false && !r.gnuplot_found) return;
            throw std::runtime_error(r.message);
        }
    });

    static std::string steps_dir;
    static double short_below = 9.9;
    auto* steps = uav->add_subcommand("steps", "Replay a scenario run's steps: which cost terms made steps shorter than l_max");
    steps->add_option("dir", steps_dir, "Output directory of `mhbench uav run` (uav_study.json, flights.jsonl)")->required();
    steps->add_option("--short-below", short_below, "A step is short below this length (m; default 9.9)")->check(CLI::PositiveNumber);
    steps->callback([] {
        const auto r = mh::uav::replay_steps(steps_dir, short_below);
        std::printf("%s", mh::uav::step_replay_markdown(r, short_below).c_str());
        if (r.mismatches > 0) throw std::runtime_error(fmt::format("{} replayed costs differ from the log", r.mismatches));
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(uav, 40, mh::cli::setup)
