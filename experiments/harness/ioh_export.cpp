#include "experiments/harness/ioh_export.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/io/output_files.hpp"
#include "experiments/harness/report_writer.hpp"
#include "experiments/harness/runner.hpp"

namespace mh::analysis {
namespace {

namespace fs = std::filesystem;

// The IOHprofiler function ids of the study's problems (see the header).
std::vector<int> function_ids(const Study& study) {
    std::vector<int> ids;
    std::set<int> seen;
    for (const auto& p : study.problems) {
        const auto& l = p.label;
        int n = 0;
        bool ok = l.size() >= 2 && l.size() <= 6 && l[0] == 'F' && l[1] != '0';
        for (std::size_t i = 1; ok && i < l.size(); ++i) {
            ok = l[i] >= '0' && l[i] <= '9';
            n = n * 10 + (l[i] - '0');
        }
        if (!ok || !seen.insert(n).second) {
            ids.clear();
            for (std::size_t k = 0; k < study.problems.size(); ++k) ids.push_back(static_cast<int>(k) + 1);
            return ids;
        }
        ids.push_back(n);
    }
    return ids;
}

// Quotes are the .info file's delimiters: a label's own become double quotes.
std::string quoted(std::string s) {
    std::replace(s.begin(), s.end(), '\'', '"');
    return "'" + s + "'";
}

// The best-so-far error at every recorded point of a run, up to its last
// evaluation, ending with it: (evaluations, error), ascending, one per count.
std::vector<TracePoint> points_of(const RunRecord& r) {
    std::map<long long, double> at;
    for (const auto* v : {&r.trace, &r.improvements})
        for (const auto& p : *v)
            if (p.fes <= r.fes && std::isfinite(p.best_error)) at[p.fes] = p.best_error;
    if (r.fes > 0 && std::isfinite(r.error)) at[r.fes] = r.error;
    // Best-so-far is monotone; a checkpoint and an improvement at one count agree.
    std::vector<TracePoint> v;
    for (const auto& [f, e] : at) v.push_back({f, e});
    return v;
}

}  // namespace

IohExportSummary export_ioh(const fs::path& dir, const fs::path& out) {
    const Study study = read_study_dir(dir);
    const auto log_file = dir / "runs.jsonl";
    const auto check = check_run_log(study, read_run_log(log_file).records);
    if (!check.foreign.empty() || !check.conflicts.empty())
        throw std::runtime_error(fmt::format("{}: the run log does not match {}: {} foreign, {} conflicting runs (first: {})",
                                             log_file.string(), (dir / "study.json").string(), check.foreign.size(),
                                             check.conflicts.size(),
                                             check.foreign.empty() ? check.conflicts.front() : check.foreign.front()));
    const auto ids = function_ids(study);
    std::map<std::string, int> algorithm_index, problem_index;
    for (std::size_t a = 0; a < study.algorithms.size(); ++a) algorithm_index[study.algorithms[a].label] = static_cast<int>(a);
    for (std::size_t p = 0; p < study.problems.size(); ++p) problem_index[study.problems[p].label] = static_cast<int>(p);

    // (algorithm, problem) -> dim -> runs, in canonical order.
    std::map<std::pair<int, int>, std::map<int, std::vector<const RunRecord*>>> cells;
    for (const auto& r : check.records)
        cells[{algorithm_index.at(r.algorithm), problem_index.at(r.problem)}][r.dim].push_back(&r);

    IohExportSummary summary;
    summary.missing = check.missing.size();
    for (const auto& [key, by_dim] : cells) {
        const auto& alg = study.algorithms[static_cast<std::size_t>(key.first)];
        const auto& prob = study.problems[static_cast<std::size_t>(key.second)];
        const int f = ids[static_cast<std::size_t>(key.second)];
        const fs::path folder = out / alg.label;
        const std::string data_dir = fmt::format("data_f{}", f);
        std::string info;
        for (const auto& [dim, runs] : by_dim) {
            const std::string dat_name = fmt::format("{}/IOHprofiler_f{}_DIM{}.dat", data_dir, f, dim);
            std::string dat;
            std::string finals;
            for (const auto* r : runs) {
                dat += "\"function evaluation\" \"best-so-far f(x)\"\n";
                for (const auto& p : points_of(*r)) dat += fmt::format("{} {}\n", p.fes, p.best_error);
                finals += fmt::format(", 1:{}|{}", r->fes, r->error);
                ++summary.runs;
            }
            const auto suite = prob.id.substr(0, prob.id.find(':'));
            info += fmt::format("suite = {}, funcId = {}, funcName = {}, DIM = {}, maximization = 'F', algId = {}, "
                                "algInfo = {}\n",
                                quoted(suite), f, quoted(prob.label), dim, quoted(alg.label),
                                quoted(fmt::format("{} ({}), study {}, {} evaluations", alg.name, prob.id, study.name,
                                                   budget_of(study, alg))));
            info += "% best-so-far f(x) is the error f - f* (f where f* is unknown); mhbench run log " +
                    log_file.string() + "\n";
            info += dat_name + finals + "\n";
            write_file_atomic(folder / dat_name, dat);
            summary.files.push_back(folder / dat_name);
        }
        const auto info_file = folder / fmt::format("IOHprofiler_f{}.info", f);
        write_file_atomic(info_file, info);
        summary.files.push_back(info_file);
    }
    return summary;
}

}  // namespace mh::analysis
