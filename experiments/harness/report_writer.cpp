#include "experiments/harness/report_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "experiments/study/seeding.hpp"
#include "experiments/analysis/statistics.hpp"
#include "experiments/io/build_info.hpp"
#include "experiments/io/json_numbers.hpp"
#include "optimizers/optimizer.hpp"


namespace mh {
namespace {

using nlohmann::json;


json record_identity(const RunRecord& r) {
    json j = record_to_json(r);
    j.erase("wall_seconds");
    return j;
}

std::string trim(std::string s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    const auto e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

SampleSummary summarise(std::span<const double> values) {
    std::vector<double> v;
    for (double x : values)
        if (!std::isnan(x)) v.push_back(x);
    SampleSummary s;
    s.n = v.size();
    if (v.empty()) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        s.mean = s.std = s.median = s.min = s.max = s.ci_low = s.ci_high = nan;
        return s;
    }
    const auto t = stats::summarize(v);  // the statistics of docs/statistics.md
    s.mean = t.mean;
    s.std = t.std;
    s.median = t.median;
    s.min = t.min;
    s.max = t.max;
    s.ci_low = t.ci95.first;
    s.ci_high = t.ci95.second;
    return s;
}

RunLogCheck check_run_log(const Study& study, const std::vector<RunRecord>& records) {
    const auto tasks = expand_tasks(study);
    std::map<std::string, std::size_t> index;  // task key -> task position
    std::vector<std::string> keys;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        const auto& t = tasks[i];
        keys.push_back(fmt::format("{}/{}", task_group_key(study, t), t.run));
        index.emplace(keys.back(), i);
    }
    // Every parameter's value in this build (defaults may change between versions).
    std::vector<std::optional<std::map<std::string, std::string>>> full_params;
    for (const auto& a : study.algorithms) {
        full_params.emplace_back();
        if (const auto* info = Registry::instance().find(a.name)) {
            const Params p(info->name, info->params, a.params);
            full_params.back().emplace();
            for (const auto& [k, v] : p.as_text()) (*full_params.back())[k] = v;
        }
    }
    std::vector<const RunRecord*> found(tasks.size(), nullptr);
    RunLogCheck c;
    std::map<std::string, bool> dup_seen, conflict_seen;
    for (const auto& r : records) {
        const std::string key = r.key();
        auto it = index.find(key);
        if (it == index.end()) {
            c.foreign.push_back(key);
            continue;
        }
        const auto& t = tasks[it->second];
        const auto& alg = study.algorithms[static_cast<std::size_t>(t.algorithm)];
        const auto& prob = study.problems[static_cast<std::size_t>(t.problem)];
        const auto& checkpoints = checkpoints_of(study, alg);
        bool trace_ok = r.trace.size() == checkpoints.size();
        for (std::size_t k = 0; trace_ok && k < r.trace.size(); ++k) trace_ok = r.trace[k].fes == checkpoints[k];
        if (r.seed != t.seed || r.optimizer != alg.name || r.problem_id != prob.id || !trace_ok) {
            c.foreign.push_back(fmt::format("{} (seed {}, optimizer {}, problem {}: not this study's run)", key,
                                            seed_to_hex(r.seed), r.optimizer, r.problem_id));
            continue;
        }
        if (const auto& want = full_params[static_cast<std::size_t>(t.algorithm)]; want && r.params != *want) {
            c.foreign.push_back(fmt::format("{} (run with other parameter values than {} has in this build: "
                                            "were its defaults changed?)",
                                            key, alg.name));
            continue;
        }
        auto& slot = found[it->second];
        if (slot == nullptr) {
            slot = &r;
        } else if (record_identity(*slot) == record_identity(r)) {
            if (!dup_seen[key]) c.duplicates.push_back(key);
            dup_seen[key] = true;
        } else {
            if (!conflict_seen[key]) c.conflicts.push_back(key);
            conflict_seen[key] = true;
        }
    }
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        if (found[i] == nullptr) c.missing.push_back(keys[i]);
        else c.records.push_back(*found[i]);
    }
    return c;
}

nlohmann::json build_report(const Study& study, const RunLogCheck& check, const nlohmann::json& environment) {
    if (!check.complete())
        throw std::runtime_error(fmt::format("study {}: the run log is not complete ({} missing, {} conflicting, "
                                             "{} foreign runs)",
                                             study.name, check.missing.size(), check.conflicts.size(),
                                             check.foreign.size()));
    json report;
    report["format"] = "mhbench-report";
    report["version"] = 1;
    report["study"] = study_to_json(study);
    report["environment"] = environment;
    json results = json::array();
    std::size_t next = 0;  // check.records is in canonical task order
    for (const auto& alg : study.algorithms) {
        json params = json::object();
        if (const auto* info = Registry::instance().find(alg.name)) {
            const Params all(info->name, info->params, alg.params);
            for (const auto& [k, v] : all.as_text()) params[k] = v;
        } else {
            for (const auto& [k, v] : alg.params) params[k] = v;
        }
        for (const auto& prob : study.problems)
            for (int dim : prob.dims) {
                json res;
                res["algorithm"] = alg.label;
                res["optimizer"] = alg.name;
                res["params"] = params;
                res["problem"] = prob.label;
                res["problem_id"] = prob.id;
                res["dim"] = dim;
                res["bounds"] = prob.bounds ? json::array({prob.bounds->first, prob.bounds->second}) : json(nullptr);
                const RunRecord& first = check.records.at(next);
                res["optimum"] = first.optimum ? finite_or_null(*first.optimum) : json(nullptr);
                json runs = json::array();
                std::vector<double> errors;
                std::vector<std::vector<double>> at(checkpoints_of(study, alg).size());
                for (int r = 0; r < study.runs; ++r) {
                    const RunRecord& rec = check.records.at(next++);
                    json run;
                    run["run"] = rec.run;
                    run["seed"] = seed_to_hex(rec.seed);
                    run["best_value"] = finite_or_null(rec.best_value);
                    run["error"] = finite_or_null(rec.error);
                    run["fes"] = rec.fes;
                    run["wall_seconds"] = rec.wall_seconds;
                    json bp = json::array();
                    for (double v : rec.best_point) bp.push_back(finite_or_null(v));
                    run["best_point"] = bp;
                    // additions to the format: the run's own convergence trace
                    json tr = json::array();
                    for (std::size_t k = 0; k < rec.trace.size(); ++k) {
                        tr.push_back(finite_or_null(rec.trace[k].best_error));
                        at[k].push_back(rec.trace[k].best_error);
                    }
                    run["trace"] = tr;
                    if (study.record_improvements) {
                        json fes = json::array(), err = json::array();
                        for (const auto& p : rec.improvements) {
                            fes.push_back(p.fes);
                            err.push_back(finite_or_null(p.best_error));
                        }
                        run["improvements"] = {{"fes", fes}, {"error", err}};
                    }
                    runs.push_back(run);
                    errors.push_back(rec.error);
                }
                res["runs"] = runs;
                const auto s = summarise(errors);
                res["summary"] = {{"n", s.n},
                                  {"mean", finite_or_null(s.mean)},
                                  {"std", finite_or_null(s.std)},
                                  {"median", finite_or_null(s.median)},
                                  {"min", finite_or_null(s.min)},
                                  {"max", finite_or_null(s.max)},
                                  {"ci95", json::array({finite_or_null(s.ci_low), finite_or_null(s.ci_high)})}};
                json conv;
                conv["fes"] = checkpoints_of(study, alg);
                json mean = json::array(), median = json::array(), mn = json::array(), mx = json::array();
                for (const auto& v : at) {
                    const auto cs = summarise(v);
                    mean.push_back(finite_or_null(cs.mean));
                    median.push_back(finite_or_null(cs.median));
                    mn.push_back(finite_or_null(cs.min));
                    mx.push_back(finite_or_null(cs.max));
                }
                conv["mean"] = mean;
                conv["median"] = median;
                conv["min"] = mn;
                conv["max"] = mx;
                res["convergence"] = conv;
                results.push_back(std::move(res));
            }
    }
    report["results"] = std::move(results);
    return report;
}

nlohmann::json collect_environment(int threads) {
    std::string cpu = "unknown";
    {
        std::ifstream in("/proc/cpuinfo");
        std::string line;
        while (std::getline(in, line))
            if (line.rfind("model name", 0) == 0 || line.rfind("Model", 0) == 0) {
                if (auto colon = line.find(':'); colon != std::string::npos) {
                    cpu = trim(line.substr(colon + 1));
                    break;
                }
            }
    }
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "unknown");
    char date[32] = {};
    const std::time_t now = std::time(nullptr);  // metadata only: never used for results
    std::tm tm{};
    ::gmtime_r(&now, &tm);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return {{"mhbench_version", build_info().version},
            {"git_commit", build_info().git_commit},
            {"compiler", build_info().compiler},
            {"flags", trim(build_info().flags)},
            {"cpu", cpu},
            {"host", std::string(host)},
            {"date", std::string(date)},
            {"threads", threads},
#ifdef MHBENCH_PORTABLE
            {"portable", true}
#else
            {"portable", false}
#endif
    };
}

}  // namespace mh
