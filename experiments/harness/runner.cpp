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

#include "experiments/io/output_files.hpp"
#include "optimizers/optimizer.hpp"

namespace mh {

using analysis::write_file_atomic;
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// An exclusive lock on DIR/.lock for the lifetime of the object, so two
// processes never append to one run log at once.
class DirLock {
public:
    explicit DirLock(const fs::path& dir) {
        const auto file = dir / ".lock";
        fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", file.string(), std::strerror(errno)));
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
            ::close(fd_);
            throw std::runtime_error(fmt::format("{} is in use by another mhbench process (give each shard its own "
                                                 "--out directory)", dir.string()));
        }
    }
    ~DirLock() { ::close(fd_); }
    DirLock(const DirLock&) = delete;
    DirLock& operator=(const DirLock&) = delete;

private:
    int fd_ = -1;
};

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("cannot read {}", file.string()));
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string clock_text(double seconds) {
    const auto s = static_cast<long long>(seconds + 0.5);
    return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

std::string list_some(const std::vector<std::string>& v, std::size_t max = 10) {
    std::vector<std::string> head(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(max, v.size())));
    return fmt::format("{}{}", fmt::join(head, ", "), v.size() > max ? fmt::format(", ... ({} in all)", v.size()) : "");
}

void default_message(const std::string& m) { std::fprintf(stderr, "mhbench: %s\n", m.c_str()); }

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
                    {.max_fes = budget_of(study, alg),
                     .population = population_of(study, alg),
                     .checkpoints = checkpoints_of(study, alg),
                     .record_improvements = study.record_improvements});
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
    r.trace = ctx.trace();
    r.improvements = ctx.improvements();
    return r;
}

Study read_study_dir(const fs::path& dir) {
    const auto file = dir / "study.json";
    if (!fs::exists(file)) throw std::runtime_error(fmt::format("{} holds no study.json", dir.string()));
    json j;
    try {
        j = json::parse(read_text(file));
    } catch (const json::parse_error& e) {
        throw std::runtime_error(fmt::format("{}: invalid JSON: {}", file.string(), e.what()));
    }
    return study_from_json(j, file.string());
}

RunSummary run_study(const Study& study, const fs::path& dir, const RunOptions& options) {
    const auto say = options.message ? options.message : std::function<void(const std::string&)>(default_message);
    validate_study(study, options.problem_options);

    fs::create_directories(dir);
    const DirLock lock(dir);
    const auto study_file = dir / "study.json";
    const auto log_file = dir / "runs.jsonl";
    const auto report_file = dir / "report.json";
    const json wanted = study_identity(study);
    bool write_study = true;
    if (fs::exists(study_file) || fs::exists(log_file)) {
        std::string why;
        if (!fs::exists(study_file)) {
            why = "it has a run log but no study.json";
        } else {
            try {
                if (study_identity(read_study_dir(dir)) == wanted) write_study = false;
                else why = fmt::format("it holds another study ({})", study_file.string());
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
        }
    }
    // The full study (its analysis settings may have changed; its identity has not).
    if (write_study || study_to_json(read_study_dir(dir)) != study_to_json(study))
        write_file_atomic(study_file, study_to_json(study).dump(2) + "\n");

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
    const auto selected = select_tasks(study, options.shard, options.only);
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
    const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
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
        write_file_atomic(report_file, build_report(study, check, collect_environment(threads)).dump(2) + "\n");
        summary.report_written = true;
    } else {
        say(fmt::format("{} of {} runs of the study are not in {} yet: no report written (run the rest, or merge "
                        "the shards with `mhbench merge`)",
                        check.missing.size(), expand_tasks(study).size(), log_file.string()));
    }
    return summary;
}

MergeSummary merge_studies(const std::vector<fs::path>& inputs, const fs::path& out, int threads_for_environment) {
    if (inputs.empty()) throw std::invalid_argument("merge: no input directories");
    const Study study = read_study_dir(inputs.front());
    const json wanted = study_identity(study);
    std::vector<RunRecord> all;
    for (const auto& dir : inputs) {
        if (fs::exists(out) && fs::exists(dir) && fs::equivalent(dir, out))
            throw std::invalid_argument(fmt::format("merge: the output {} is one of the inputs", out.string()));
        if (study_identity(read_study_dir(dir)) != wanted)
            throw std::runtime_error(fmt::format("merge: {} holds a different study than {} (study.json differs)",
                                                 dir.string(), inputs.front().string()));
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
    const DirLock lock(out);
    if (fs::exists(out / "study.json") && study_identity(read_study_dir(out)) != wanted)
        throw std::runtime_error(fmt::format("merge: {} holds another study", out.string()));
    std::string log;
    for (const auto& r : check.records) log += record_to_json(r).dump() + "\n";
    write_file_atomic(out / "study.json", study_to_json(study).dump(2) + "\n");
    write_file_atomic(out / "runs.jsonl", log);
    write_file_atomic(out / "report.json",
                      build_report(study, check, collect_environment(threads_for_environment)).dump(2) + "\n");
    summary.records = check.records.size();
    return summary;
}

}  // namespace mh
