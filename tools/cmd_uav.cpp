// `mhbench uav run FILE --out DIR [--threads N]`: the UAV experiments
// (experiments/uav_experiment.hpp; docs/uav-planner.md).
#include <cstdio>
#include <string>

#include "experiments/uav_experiment.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

struct UavArgs {
    std::string file, out, paper_tables, trajectories;
    int threads = 0;
    bool force = false, no_progress = false;
};

void setup(CLI::App& app) {
    static UavArgs a;
    auto* uav = app.add_subcommand("uav", "UAV swarm path-planning experiments (PSCM)");
    uav->require_subcommand(1);
    auto* run = uav->add_subcommand("run", "Run or resume a UAV study (kind uav-scenario or uav-pursuit)");
    run->add_option("study", a.file, "Study file (JSON)")->required();
    run->add_option("--out", a.out, "Output directory (run log flights.jsonl and the outputs)")->required();
    run->add_option("--threads", a.threads, "Parallel flights (default: OpenMP's)")->check(CLI::NonNegativeNumber);
    run->add_option("--paper-tables", a.paper_tables, "The paper's Tables 8-9 (JSON) for the comparison");
    run->add_option("--trajectories", a.trajectories,
                    "Override the study's trajectories: all, none or comma-separated algorithm labels");
    run->add_flag("--force", a.force, "Run into a directory that holds another study (its log is set aside)");
    run->add_flag("--no-progress", a.no_progress, "No line per finished flight on stderr");
    run->callback([] {
        mh::uav::run_uav_study_file(a.file, {.out = a.out, .threads = a.threads, .progress = !a.no_progress,
                                             .force = a.force, .paper_tables = a.paper_tables,
                                             .trajectories = a.trajectories});
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(uav, 40, mh::cli::setup)
