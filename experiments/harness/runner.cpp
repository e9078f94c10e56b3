#include "experiments/harness/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <fnmatch.h>
#include <omp.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/analysis/report_reader.hpp"
#include "experiments/harness/competition_export.hpp"
#include "experiments/io/json_input.hpp"
#include "experiments/io/output_files.hpp"
#include "experiments/study/growth.hpp"
#include "experiments/study/seeding.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/printable.hpp"

namespace mh {

using analysis::write_file_atomic;
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string clock_text(double seconds) {
    const auto s = static_cast<long long>(seconds + 0.5);
    return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

std::string list_some(const std::vector<std::string>& v, std::size_t max = 10) {
    std::vector<std::string> head(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(max, v.size())));
    return fmt::format("{}{}", fmt::join(head, ", "), v.size() > max ? fmt::format(", ... ({} in all)", v.size()) : "");
}

void default_message(const std::string& m) { std::fprintf(stderr, "mhbench: %s\n", m.c_str()); }

// The data files each (problem, dimension) of the study reads, with the
// hashes of their bytes (Problem::inputs()): kept in DIR/study.json as
// "inputs", so that a resume or merge with other data is refused.
json study_inputs(const Study& study, const ProblemOptions& options) {
    json out = json::array();
    for (const auto& p : study.problems)
        for (int d : p.dims) {
            const auto problem = make_problem(p.id, d, problem_options(p, options));
            if (problem->inputs().empty()) continue;
            json files = json::array();
            for (const auto& f : problem->inputs())
                files.push_back({{"path", f.path}, {"fnv1a64", seed_to_hex(f.fnv1a64)}});
            out.push_back({{"problem", p.id}, {"dim", d}, {"files", files}});
        }
    return out;
}

// How the inputs `then` (recorded in `where`) and `now` differ, one line per
// (problem, dimension); empty when they read the same bytes (paths may differ).
std::vector<std::string> input_differences(const json& then, const json& now) {
    std::map<std::string, const json*> old;
    for (const auto& e : then) old[fmt::format("{} at D = {}", e.value("problem", ""), e.value("dim", 0))] = &e;
    std::vector<std::string> out;
    for (const auto& e : now) {
        const std::string key = fmt::format("{} at D = {}", e.value("problem", ""), e.value("dim", 0));
        const auto it = old.find(key);
        if (it == old.end()) continue;  // not recorded (an older study.json)
        const json& a = (*it->second)["files"];
        const json& b = e["files"];
        for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
            const auto text = [](const json& files, std::size_t k) {
                return k < files.size() ? fmt::format("{} (fnv1a64 {})", files[k].value("path", "?"),
                                                      files[k].value("fnv1a64", "?"))
                                        : std::string("no file");
            };
            if (k >= a.size() || k >= b.size() || a[k].value("fnv1a64", "") != b[k].value("fnv1a64", "")) {
                out.push_back(fmt::format("{}: {} and {}", key, text(a, k), text(b, k)));
                break;
            }
        }
    }
    return out;
}

// The inputs `now` and those of `then` whose (problem, dimension) `now` has
// not: a study that shrinks keeps the record of what its hidden runs read.
json union_inputs(const json& now, const json& then) {
    const auto key = [](const json& e) { return fmt::format("{}/{}", e.value("problem", ""), e.value("dim", 0)); };
    std::map<std::string, bool> seen;
    json out = json::array();
    for (const auto& e : now) {
        seen[key(e)] = true;
        out.push_back(e);
    }
    for (const auto& e : then)
        if (!seen.contains(key(e))) out.push_back(e);
    return out;
}

// DIR/study.json: the normalised study and the inputs it read.
void write_study_file(const fs::path& file, const Study& study, const json& inputs) {
    json j = study_to_json(study);
    if (!inputs.empty()) j["inputs"] = inputs;
    write_file_atomic(file, j.dump(2) + "\n");
}

// The "inputs" of DIR/study.json (empty when it has none).
json recorded_inputs(const fs::path& dir) {
    const json j = analysis::load_json_file(dir / "study.json");
    return j.is_object() && j.contains("inputs") ? j["inputs"] : json::array();
}

// report.json, written only if it reads back: a report `mhbench report`
// refuses is never written.
void write_report_file(const fs::path& file, const json& report) {
    try {
        (void)analysis::parse_report(report, file.string());
    } catch (const std::exception& e) {
        throw std::runtime_error(fmt::format("not writing {}: it would not read back: {}", file.string(), e.what()));
    }
    write_file_atomic(file, report.dump(2) + "\n");
}

}  // namespace

Shard parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    Shard s;
    try {
        if (slash == std::string::npos) throw std::invalid_argument("");
        std::size_t u1 = 0, u2 = 0;
        const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
        s.index = std::stoi(a, &u1);
        s.count = std::stoi(b, &u2);
        if (u1 != a.size() || u2 != b.size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
        throw std::invalid_argument(fmt::format("--shard '{}': expected K/N, e.g. 0/3", text));
    }
    if (s.count < 1 || s.index < 0 || s.index >= s.count)
        throw std::invalid_argument(fmt::format("--shard '{}': need 0 <= K < N (shards are numbered from 0)", text));
    return s;
}

bool matches_filter(const std::string& filter, const std::string& key) {
    if (filter.empty()) return true;
    std::size_t pos = 0;
    while (pos <= filter.size()) {
        const auto comma = filter.find(',', pos);
        const std::string pat = filter.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
        if (!pat.empty()) {
            if (pat.find_first_of("*?[") != std::string::npos) {
                if (::fnmatch(pat.c_str(), key.c_str(), 0) == 0) return true;
            } else if (key.find(pat) != std::string::npos) {
                return true;
            }
        }
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    return false;
}

std::vector<Task> select_tasks(const Study& study, const Shard& shard, const std::string& only) {
    const auto all = expand_tasks(study);
    std::vector<Task> v;
    for (std::size_t k = 0; k < all.size(); ++k)
        if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) == shard.index &&
            matches_filter(only, task_group_key(study, all[k])))
            v.push_back(all[k]);
    return v;
}

RunRecord run_task(const Study& study, const Task& task, const Problem& problem) {
    const auto& alg = study.algorithms[static_cast<std::size_t>(task.algorithm)];
    const auto& prob = study.problems[static_cast<std::size_t>(task.problem)];
    const auto& info = Registry::instance().get(alg.name);
    const Params params(info.name, info.params, alg.params);
    auto opt = info.make(params);
    EvalContext ctx(problem, task.seed,
                    {.max_fes = budget_of(study, alg, task.dim),
                     .population = population_of(study, alg),
                     .checkpoints = checkpoints_of(study, alg, task.dim),
                     .record_improvements = study.record_improvements,
                     .target_error = target_error_of(study)});
    const auto t0 = std::chrono::steady_clock::now();  // timing metadata only
    run_optimizer(*opt, ctx);
    const auto t1 = std::chrono::steady_clock::now();
    RunRecord r;
    r.algorithm = alg.label;
    r.optimizer = alg.name;
    for (const auto& [k, v] : params.as_text()) r.params[k] = v;
    r.problem = prob.label;
    r.problem_id = prob.id;
    r.dim = task.dim;
    r.run = task.run;
    r.seed = task.seed;
    r.optimum = problem.optimum();
    r.best_value = ctx.best_value();
    r.error = ctx.best_error();
    r.fes = ctx.used();
    r.wall_seconds = std::chrono::duration<double>(t1 - t0).count();
    r.best_point.assign(ctx.best_point().begin(), ctx.best_point().end());
    r.best_in_box = ctx.best_point_in_box();
    if (ctx.best_in_box_index() > 0) {
        r.in_box_best_value = ctx.best_in_box_value();
        r.in_box_error = ctx.best_in_box_error();
    }
    r.trace = ctx.trace();
    r.improvements = ctx.improvements();
    if (!study.protocol.empty())
        r.protocol = RunProtocol{study.protocol, budget_of(study, alg, task.dim), target_error_of(study),
                                 study.checkpoint_base, ctx.target_hit()};
    return r;
}

Study read_study_dir(const fs::path& dir) {
    const auto file = dir / "study.json";
    if (!fs::exists(file)) throw std::runtime_error(fmt::format("{} holds no study.json", dir.string()));
    json j = analysis::load_json_file(file);
    if (j.is_object()) j.erase("inputs");  // written by run_study next to the study
    return study_from_json(j, file.string());
}

RunSummary run_study(const Study& study, const fs::path& dir, const RunOptions& options) {
    const auto say = options.message ? options.message : std::function<void(const std::string&)>(default_message);
    validate_study(study, options.problem_options);
    // Everything that can be refused is refused before DIR is touched.
    const auto selected = select_tasks(study, options.shard, options.only);
    if (selected.empty() && !options.only.empty())
        throw std::invalid_argument(fmt::format(
            "--only '{}' matches none of the {} tasks of study {} (a task is \"algorithm/problem/dim\", e.g. \"{}\"{}); "
            "nothing was run or written",
            printable(options.only), expand_tasks(study).size(), study.name,
            task_group_key(study, expand_tasks(study).front()),
            options.shard.count > 1 ? fmt::format(", in shard {}/{}", options.shard.index, options.shard.count) : ""));
    const json inputs = study_inputs(study, options.problem_options);

    fs::create_directories(dir);
    const analysis::DirectoryLock lock(dir);
    if (const auto n = analysis::remove_stale_temporaries(dir); n > 0)
        say(fmt::format("removed {} temporary files that a killed mhbench left in {}", n, dir.string()));
    const auto study_file = dir / "study.json";
    const auto log_file = dir / "runs.jsonl";
    const auto report_file = dir / "report.json";
    const auto settings_file = dir / "tasks.json";
    // The settings of every label the folder has runs of; the study may add
    // labels, dimensions and runs, never change those (study/growth.hpp).
    json settings = task_settings(study);
    bool write_settings = true;
    json recorded = json::array();  // the data files its runs read (DIR/study.json's "inputs")
    if (fs::exists(study_file) || fs::exists(log_file)) {
        std::string why;
        if (!fs::exists(study_file)) {
            why = "it has a run log but no study.json";
        } else {
            try {
                const json done = fs::exists(settings_file) ? analysis::load_json_file(settings_file)
                                                            : task_settings(read_study_dir(dir));
                const json grown = union_settings(done, settings, study_file.string(), "study " + study.name);
                write_settings = grown != done || !fs::exists(settings_file);
                settings = grown;
                recorded = recorded_inputs(dir);
            } catch (const std::exception& e) {
                why = e.what();
            }
        }
        if (!why.empty()) {
            if (!options.force)
                throw std::runtime_error(fmt::format("refusing to run study {} into {}: {}; use another --out "
                                                     "directory, or --force to set the old run log aside",
                                                     study.name, dir.string(), why));
            if (fs::exists(log_file)) {
                fs::path aside;
                for (int k = 1;; ++k) {
                    aside = dir / fmt::format("runs.jsonl.replaced-{}", k);
                    if (!fs::exists(aside)) break;
                }
                fs::rename(log_file, aside);
                say(fmt::format("--force: the previous run log is now {}", aside.string()));
            }
            fs::remove(report_file);
            settings = task_settings(study);
            write_settings = true;
            recorded = json::array();
        }
    }
    // The same study with other data (another --data-dir, edited files) would mix results.
    if (const auto diff = input_differences(recorded, inputs); !diff.empty())
        throw std::runtime_error(fmt::format(
            "refusing to resume study {} in {}: its runs read other data than this run would ({}: then and now): "
            "{}; give the data the study was run with (--data-dir), or another --out directory",
            study.name, dir.string(), study_file.string(), list_some(diff, 3)));
    const json all_inputs = union_inputs(inputs, recorded);
    if (write_settings) write_file_atomic(settings_file, settings.dump(2) + "\n");
    // The study as given now (a grown or shrunk one, or changed analysis settings).
    if (!fs::exists(study_file) || study_to_json(read_study_dir(dir)) != study_to_json(study) || recorded != all_inputs)
        write_study_file(study_file, study, all_inputs);

    // What is done already.
    const auto contents = read_run_log(log_file);
    if (contents.torn_tail) say(fmt::format("{}: ignoring an incomplete last line (an interrupted write)", log_file.string()));
    {
        const auto check = check_run_log(study, contents.records);
        if (!check.foreign.empty() || !check.conflicts.empty())
            throw std::runtime_error(fmt::format("{}: the run log does not match the study: {}{}", log_file.string(),
                                                 check.foreign.empty() ? "" : "foreign runs " + list_some(check.foreign),
                                                 check.conflicts.empty() ? "" : " conflicting runs " + list_some(check.conflicts)));
    }
    std::map<std::string, bool> done;
    for (const auto& r : contents.records) done[r.key()] = true;

    RunSummary summary;
    summary.selected = selected.size();
    std::vector<Task> pending;
    for (const auto& t : selected) {
        if (done.contains(fmt::format("{}/{}", task_group_key(study, t), t.run))) ++summary.skipped;
        else pending.push_back(t);
    }
    if (summary.skipped > 0)
        say(fmt::format("resuming: {} of {} selected runs are in the run log already", summary.skipped, summary.selected));

    // One shared const problem per (problem, dimension) needed.
    std::map<std::pair<int, int>, std::unique_ptr<Problem>> problems;
    for (const auto& t : pending) {
        auto& p = problems[{t.problem, t.dim}];
        if (!p) {
            const auto& sp = study.problems[static_cast<std::size_t>(t.problem)];
            p = make_problem(sp.id, t.dim, problem_options(sp, options.problem_options));
        }
    }
    std::vector<const Problem*> task_problem;
    for (const auto& t : pending) task_problem.push_back(problems.at({t.problem, t.dim}).get());

    RunLogWriter writer(log_file);
    // No more threads than runs to do (--threads 10000 for 12 runs starts 12).
    const int threads = static_cast<int>(std::clamp<long long>(options.threads > 0 ? options.threads : omp_get_max_threads(),
                                                               1, std::max<long long>(static_cast<long long>(pending.size()), 1)));
    summary.threads = threads;
    const bool show = options.progress && ::isatty(STDERR_FILENO) != 0;
    const auto start = std::chrono::steady_clock::now();
    std::atomic<std::size_t> finished{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex mutex;
    const auto n = static_cast<long long>(pending.size());

#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long long i = 0; i < n; ++i) {
        if (failed.load()) continue;
        try {
            const auto rec = run_task(study, pending[static_cast<std::size_t>(i)], *task_problem[static_cast<std::size_t>(i)]);
            writer.append(rec);
            const auto k = ++finished;
            if (show) {
                const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                const double eta = el / static_cast<double>(k) * static_cast<double>(pending.size() - k);
                std::lock_guard g(mutex);
                std::fprintf(stderr, "\rruns %zu/%zu  elapsed %s  ETA %s   ", k, pending.size(), clock_text(el).c_str(),
                             clock_text(eta).c_str());
                std::fflush(stderr);
            }
        } catch (...) {
            std::lock_guard g(mutex);
            if (!error) error = std::current_exception();
            failed = true;
        }
    }
    if (show && n > 0) std::fprintf(stderr, "\n");
    summary.ran = finished.load();
    if (error) {
        try {
            std::rethrow_exception(error);
        } catch (const std::exception& e) {
            throw std::runtime_error(fmt::format("a run failed ({} runs finished and kept in {}): {}", summary.ran,
                                                 log_file.string(), e.what()));
        }
    }

    // The report, from the run log alone, once it holds every task.
    const auto check = check_run_log(study, read_run_log(log_file).records);
    summary.missing = check.missing.size();
    if (check.complete()) {
        write_report_file(report_file, build_report(study, check, collect_environment(threads)));
        summary.report_written = true;
        if (!study.protocol.empty())
            competition::export_competition(check.records, competition::setting_of(study), dir / "cec2022_competition");
    } else {
        say(fmt::format("{} of {} runs of the study are not in {} yet: no report written (run the rest, or merge "
                        "the shards with `mhbench merge`)",
                        check.missing.size(), expand_tasks(study).size(), log_file.string()));
    }
    return summary;
}

MergeSummary merge_studies(const std::vector<fs::path>& inputs, const fs::path& out, int threads_for_environment) {
    if (inputs.empty()) throw std::invalid_argument("merge: no input directories");
    // Shards of one study, or folders of different studies whose common
    // labels agree: the union (study/growth.hpp).
    std::vector<Study> studies;
    std::vector<std::string> names;
    for (const auto& dir : inputs) {
        if (fs::exists(out) && fs::exists(dir) && fs::equivalent(dir, out))
            throw std::invalid_argument(fmt::format("merge: the output {} is one of the inputs", out.string()));
        studies.push_back(read_study_dir(dir));
        names.push_back((dir / "study.json").string());
    }
    Study study;
    try {
        study = union_study(studies, names);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(fmt::format("merge: the folders disagree on a task: {}", e.what()));
    }
    // Shards or folders run on other data would mix results.
    json all_inputs = json::array();
    for (const auto& dir : inputs) {
        const json these = recorded_inputs(dir);
        if (const auto diff = input_differences(all_inputs, these); !diff.empty())
            throw std::runtime_error(fmt::format("merge: {} and the folders before it ran the study on different data "
                                                 "(their files and its): {}",
                                                 dir.string(), list_some(diff, 3)));
        all_inputs = union_inputs(all_inputs, these);
    }
    std::vector<RunRecord> all;
    for (const auto& dir : inputs) {
        auto contents = read_run_log(dir / "runs.jsonl");
        if (contents.torn_tail)
            default_message(fmt::format("{}: ignoring an incomplete last line", (dir / "runs.jsonl").string()));
        for (auto& r : contents.records) all.push_back(std::move(r));
    }
    const auto check = check_run_log(study, all);
    MergeSummary summary;
    summary.duplicates = check.duplicates;
    summary.missing = check.missing;
    if (!check.conflicts.empty())
        throw std::runtime_error(fmt::format("merge: runs recorded twice with different results: {}",
                                             list_some(check.conflicts)));
    if (!check.foreign.empty())
        throw std::runtime_error(fmt::format("merge: runs that are not tasks of study {}: {}", study.name,
                                             list_some(check.foreign)));
    if (!check.missing.empty())
        throw std::runtime_error(fmt::format("merge: {} of {} runs are missing: {}", check.missing.size(),
                                             expand_tasks(study).size(), list_some(check.missing)));
    fs::create_directories(out);
    const analysis::DirectoryLock lock(out);
    analysis::remove_stale_temporaries(out);
    if (fs::exists(out / "study.json") && study_identity(read_study_dir(out)) != study_identity(study))
        throw std::runtime_error(fmt::format("merge: {} holds another study", out.string()));
    std::string log;
    for (const auto& r : check.records) log += record_to_json(r).dump() + "\n";
    write_study_file(out / "study.json", study, all_inputs);
    write_file_atomic(out / "tasks.json", task_settings(study).dump(2) + "\n");
    write_file_atomic(out / "runs.jsonl", log);
    write_report_file(out / "report.json", build_report(study, check, collect_environment(threads_for_environment)));
    if (!study.protocol.empty())
        competition::export_competition(check.records, competition::setting_of(study), out / "cec2022_competition");
    summary.records = check.records.size();
    return summary;
}

}  // namespace mh
