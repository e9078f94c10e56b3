// `mhbench run` and `mhbench merge`: thin wrappers over experiments/harness/runner.hpp.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "experiments/analysis/report_outputs.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/study/study.hpp"
#include "experiments/uav/uav_experiment.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

struct RunArgs {
    std::string study_file;
    std::string out;
    int threads = 0;
    std::string shard;
    std::string only;
    bool force = false;
    bool no_progress = false;
    bool dry_run = false;
    bool no_report = false;
    std::string data_dir;
    // a quick study from flags
    std::vector<std::string> algorithms, problems;
    std::vector<int> dims;
    int runs = 0;
    long long max_fes = 0;
    int population = 0;
    std::string seed;
    std::vector<double> bounds;
    std::vector<long long> checkpoints;
    bool record_improvements = false;
    std::string reference, name;
};

struct MergeArgs {
    std::vector<std::string> inputs;
    std::string out;
    bool no_report = false;
};

// Tables, statistics, figures and the study's published comparisons of a
// complete study directory (what `mhbench report DIR` writes).
void write_report(const std::string& dir) {
    const analysis::ReportOutputs out = analysis::write_report_outputs(dir, {});
    if (!out.figure_message.empty()) fmt::print(stderr, "mhbench: figures: {}\n", out.figure_message);
    for (const auto& n : out.notes) fmt::print(stderr, "mhbench: {}\n", n);
    fmt::print("report: {} files (tables, statistics, figures{}) under {}\n", out.files.size(),
               out.comparisons > 0 ? ", comparisons" : "", dir);
}

// The flags as a study document, so it goes through the same validation as a file.
Study study_from_flags(const RunArgs& a) {
    using nlohmann::json;
    json j;
    j["name"] = a.name.empty() ? std::string("cli") : a.name;
    // NAME, or NAME:key=value:key=value (a variant, labelled by the whole text)
    j["algorithms"] = json::array();
    for (const auto& spec : a.algorithms) {
        const auto colon = spec.find(':');
        if (colon == std::string::npos) {
            j["algorithms"].push_back(spec);
            continue;
        }
        json alg = {{"name", spec.substr(0, colon)}, {"label", spec}, {"params", json::object()}};
        for (std::size_t pos = colon + 1; pos <= spec.size();) {
            const auto next = std::min(spec.find(':', pos), spec.size());
            const std::string kv = spec.substr(pos, next - pos);
            const auto eq = kv.find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument(fmt::format("--algorithms '{}': expected NAME:key=value[:key=value...]", spec));
            alg["params"][kv.substr(0, eq)] = kv.substr(eq + 1);
            pos = next + 1;
        }
        j["algorithms"].push_back(alg);
    }
    j["problems"] = json::array();
    for (const auto& p : a.problems) {
        json e = {{"dims", a.dims}};
        if (auto colon = p.find(':'); colon != std::string::npos && p.substr(colon + 1) == "all") {
            e["suite"] = p.substr(0, colon);
            e["functions"] = "all";
        } else {
            e["id"] = p;
        }
        if (!a.bounds.empty()) e["bounds"] = a.bounds;
        j["problems"].push_back(e);
    }
    if (a.runs) j["runs"] = a.runs;
    if (a.max_fes) j["max_fes"] = a.max_fes;
    if (a.population) j["population"] = a.population;
    if (!a.seed.empty()) j["seed"] = a.seed;
    if (!a.checkpoints.empty()) j["checkpoints"] = a.checkpoints;
    if (a.record_improvements) j["record_improvements"] = true;
    if (!a.reference.empty()) j["reference"] = a.reference;
    if (a.dims.empty()) throw std::invalid_argument("a study from flags needs --dims");
    return study_from_json(j, "command line");
}

void setup(CLI::App& app) {
    static RunArgs r;
    auto* run = app.add_subcommand("run", "Run a study (a JSON file, or flags), resuming what is in --out already; once complete, "
                                          "also its report, tables, statistics, figures and published comparisons");
    run->add_option("study", r.study_file, "Study file (see docs/studies.md); omit to use flags, or --out's study.json");
    run->add_option("--out", r.out, "Output directory: study.json, runs.jsonl, report.json, tables/, figures/, ... (required unless --dry-run)");
    run->add_option("--threads", r.threads, "Parallel runs (default: OpenMP's, e.g. OMP_NUM_THREADS; at most the runs to do)")->check(in_range(0, 1000000));
    run->add_option("--shard", r.shard, "Run only shard K of N (K/N, 0 <= K < N): task k goes to shard k mod N");
    run->add_option("--only", r.only, "Only tasks whose \"algorithm/problem/dim\" matches: substrings or globs, comma-separated");
    run->add_flag("--force", r.force, "Run into a directory that holds another study (its run log is set aside)");
    run->add_flag("--no-progress", r.no_progress, "No progress line on stderr");
    run->add_flag("--dry-run", r.dry_run, "Validate the study and list the selected tasks; run nothing");
    run->add_flag("--no-report", r.no_report,
                  "Only the runs and report.json: no tables, statistics, figures or comparisons (UAV studies: no figures)");
    run->add_option("--data-dir", r.data_dir, "Problem suite data (e.g. the CEC2022 files)");
    auto* g = run->add_option_group("quick study", "A study from flags instead of a file");
    g->add_option("--algorithms", r.algorithms, "Registered names, comma-separated; NAME:key=value:... for a variant")->delimiter(',');
    g->add_option("--problems", r.problems, "SUITE:FUNCTION or SUITE:all, comma-separated")->delimiter(',');
    g->add_option("--dims", r.dims, "Dimensions, comma-separated")->delimiter(',');
    g->add_option("--runs", r.runs, "Runs per algorithm, problem and dimension");
    g->add_option("--max-fes", r.max_fes, "Evaluation budget per run");
    g->add_option("--population", r.population, "Population size");
    g->add_option("--seed", r.seed, "Study seed");
    g->add_option("--bounds", r.bounds, "LO,HI: override every problem's box")->delimiter(',')->expected(2);
    g->add_option("--checkpoints", r.checkpoints, "Convergence checkpoints (default: 1% steps and log-spaced)")->delimiter(',');
    g->add_flag("--record-improvements", r.record_improvements, "Also record every improvement");
    g->add_option("--reference", r.reference, "Reference algorithm label for statistics");
    g->add_option("--name", r.name, "Study name (default: cli)");
    run->callback([] {
        const bool flags = !r.algorithms.empty() || !r.problems.empty();
        if (flags && !r.study_file.empty())
            throw std::invalid_argument("give either a study file or --algorithms/--problems, not both");
        // UAV studies ("kind": "uav-scenario" / "uav-pursuit"): experiments/uav/uav_experiment.hpp
        if (!r.study_file.empty() && mh::uav::is_uav_study_file(r.study_file)) {
            if (!r.only.empty()) throw std::invalid_argument("--only is not available for UAV studies (use --shard K/N)");
            const Shard shard = r.shard.empty() ? Shard{} : parse_shard(r.shard);
            if (r.dry_run) {
                fmt::print("{}: UAV study valid\n", mh::uav::load_uav_study(r.study_file).name);
                return;
            }
            if (r.out.empty()) throw std::invalid_argument("run: --out DIR is required");
            mh::uav::run_uav_study_file(r.study_file, {.out = r.out, .threads = r.threads, .progress = !r.no_progress,
                                                       .force = r.force, .figures = !r.no_report,
                                                       .shard = shard.index, .shards = shard.count});
            return;
        }
        Study study;
        if (!r.study_file.empty()) study = load_study(r.study_file);
        else if (flags) study = study_from_flags(r);
        else if (!r.out.empty() && std::filesystem::exists(std::filesystem::path(r.out) / "study.json")) study = read_study_dir(r.out);
        else throw std::invalid_argument("no study: give a study file, or --algorithms, --problems, --dims, --runs, "
                                         "--max-fes, --population and --seed");
        if (r.dry_run) {
            validate_study(study, r.data_dir.empty() ? ProblemOptions{} : ProblemOptions{.data_dir = r.data_dir});
            const auto tasks = select_tasks(study, r.shard.empty() ? Shard{} : parse_shard(r.shard), r.only);
            std::vector<std::pair<std::string, int>> groups;  // "algorithm/problem/dim", runs selected
            for (const auto& t : tasks) {
                const auto key = task_group_key(study, t);
                if (groups.empty() || groups.back().first != key) groups.emplace_back(key, 0);
                ++groups.back().second;
            }
            for (const auto& [key, n] : groups) fmt::print("{}  {} runs\n", key, n);
            fmt::print("{}: study valid; {} of {} tasks selected\n", study.name, tasks.size(), expand_tasks(study).size());
            return;
        }
        if (r.out.empty()) throw std::invalid_argument("run: --out DIR is required");
        RunOptions o;
        o.threads = r.threads;
        if (!r.shard.empty()) o.shard = parse_shard(r.shard);
        o.only = r.only;
        o.force = r.force;
        o.progress = !r.no_progress;
        if (!r.data_dir.empty()) o.problem_options.data_dir = r.data_dir;
        const auto s = run_study(study, r.out, o);
        fmt::print("{}: {} runs selected, {} already done, {} run now; {}\n", study.name, s.selected, s.skipped, s.ran,
                   s.report_written ? fmt::format("report {}", (std::filesystem::path(r.out) / "report.json").string())
                                    : fmt::format("{} runs of the study still missing", s.missing));
        std::fflush(stdout);
        if (s.report_written && !r.no_report) write_report(r.out);
    });

    static MergeArgs m;
    auto* merge = app.add_subcommand("merge", "Combine the run logs of shard directories (CEC or UAV studies) into one report and its outputs");
    merge->add_option("dirs", m.inputs, "Shard output directories of one study")->required();
    merge->add_option("--out", m.out, "Output directory")->required();
    merge->add_flag("--no-report", m.no_report,
                    "Only report.json: no tables, statistics, figures or comparisons (UAV studies: no figures)");
    merge->callback([] {
        std::vector<std::filesystem::path> in(m.inputs.begin(), m.inputs.end());
        if (std::filesystem::exists(in.front() / "uav_study.json")) {  // shards of a UAV study
            const auto s = mh::uav::merge_uav_studies(in, {.out = m.out, .progress = false, .figures = !m.no_report});
            fmt::print("merged {} flights from {} directories into {}\n", s.flights_total, in.size(), m.out);
            return;
        }
        const auto s = merge_studies(in, m.out);
        if (!s.duplicates.empty())
            std::fprintf(stderr, "mhbench: merge: %zu runs were recorded twice with identical results (kept once): %s\n",
                         s.duplicates.size(), fmt::format("{}", fmt::join(s.duplicates, ", ")).c_str());
        fmt::print("merged {} runs from {} directories into {}\n", s.records, in.size(),
                   (std::filesystem::path(m.out) / "report.json").string());
        std::fflush(stdout);
        if (!m.no_report) write_report(m.out);
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(run, 20, mh::cli::setup)
