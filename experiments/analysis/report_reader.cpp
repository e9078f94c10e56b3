// report.json -> Report (see report_reader.hpp and docs/report-format.md).
#include "experiments/analysis/report_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/io/json_input.hpp"
#include "optimizers/context.hpp"

namespace mh::analysis {
namespace {

std::vector<double> optional_numbers(const JsonField& parent, const std::string& key) {
    if (!parent.has(key)) return {};
    return parent[key].numbers();
}

Convergence read_convergence(const JsonField& r) {
    Convergence c;
    if (!r.has("convergence")) return c;
    const JsonField j = r["convergence"];
    j.object();
    c.fes = optional_numbers(j, "fes");
    c.mean = optional_numbers(j, "mean");
    c.median = optional_numbers(j, "median");
    c.min = optional_numbers(j, "min");
    c.max = optional_numbers(j, "max");
    // "mean" etc. may be empty (not recorded); when present they match "fes".
    for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"mean", &c.mean},
                                  {"median", &c.median}, {"min", &c.min}, {"max", &c.max}})
        if (!v->empty() && v->size() != c.fes.size())
            j[name].fail(fmt::format("has {} values but fes has {}", v->size(), c.fes.size()));
    return c;
}

ResultSummary read_summary(const JsonField& s) {
    ResultSummary out;
    out.n = static_cast<std::size_t>(std::max(0, s["n"].integer()));
    out.mean = s["mean"].number();
    out.std = s["std"].number();
    out.median = s.has("median") ? s["median"].number() : 0;
    out.min = s.has("min") ? s["min"].number() : 0;
    out.max = s.has("max") ? s["max"].number() : 0;
    if (s.has("ci95")) {
        const JsonField ci = s["ci95"];
        if (ci.size() != 2) ci.fail(fmt::format("expected 2 numbers, found {}", ci.size()));
        out.ci_low = ci[0].number();
        out.ci_high = ci[1].number();
    }
    return out;
}

// What a reader can check of a result's runs (a report edited by hand, or cut):
// error = best value - optimum (the best value where the optimum is unknown),
// not negative where the optimum is known, run indices unique.
void check_runs(const JsonField& runs, const ResultRecord& out) {
    std::set<int> seen;
    for (std::size_t i = 0; i < out.runs.size(); ++i) {
        const RunRecord& rec = out.runs[i];
        if (out.optimum && rec.error < 0)
            runs[i]["error"].fail(fmt::format("{} is negative: the best value {} lies below the optimum {}", rec.error,
                                              rec.best_value, *out.optimum));
        if (!is_error_of(rec.error, rec.best_value, out.optimum))
            runs[i]["error"].fail(out.optimum ? fmt::format("{} is not best_value - optimum = {} - {} = {}", rec.error,
                                                            rec.best_value, *out.optimum, rec.best_value - *out.optimum)
                                              : fmt::format("{} is not best_value {} (the problem has no known optimum)",
                                                            rec.error, rec.best_value));
        if (!seen.insert(rec.run).second) runs[i]["run"].fail(fmt::format("run {} is given twice", rec.run));
    }
}

// The summary must describe the runs it sits next to.
void check_summary(const JsonField& s, const ResultRecord& out) {
    const auto errors = out.errors();
    if (out.summary.n != errors.size())
        s["n"].fail(fmt::format("{} runs, but the result has {} (a summary of other runs)", out.summary.n, errors.size()));
    double sum = 0;
    for (double e : errors) sum += e;
    const double mean = sum / static_cast<double>(errors.size());
    if (!(std::fabs(out.summary.mean - mean) <= 1e-9 * std::max(std::fabs(mean), 1e-300)))
        s["mean"].fail(fmt::format("{} is not the mean of the runs' errors ({})", out.summary.mean, mean));
    const auto [lo, hi] = std::minmax_element(errors.begin(), errors.end());
    if (s.has("min") && out.summary.min != *lo)
        s["min"].fail(fmt::format("{} is not the smallest of the runs' errors ({})", out.summary.min, *lo));
    if (s.has("max") && out.summary.max != *hi)
        s["max"].fail(fmt::format("{} is not the largest of the runs' errors ({})", out.summary.max, *hi));
}

ResultRecord read_result(const JsonField& r) {
    ResultRecord out;
    out.algorithm = r["algorithm"].string();
    out.optimizer = r.has("optimizer") ? r["optimizer"].string() : out.algorithm;
    out.problem = r["problem"].string();
    out.problem_id = r.has("problem_id") ? r["problem_id"].string() : out.problem;
    out.dim = r["dim"].integer();
    if (r.has("optimum")) out.optimum = r["optimum"].number();
    const JsonField runs = r["runs"];
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const JsonField run = runs[i];
        RunRecord rec;
        rec.run = run["run"].integer();
        if (run.has("seed")) rec.seed = run["seed"].value().is_string() ? run["seed"].string() : run["seed"].value().dump();
        rec.best_value = run["best_value"].number();
        rec.error = run["error"].number();
        rec.fes = run.has("fes") ? run["fes"].number() : 0;
        if (run.has("best_in_box")) {  // optional (docs/report-format.md); null in_box_error: none inside
            const JsonField b = run["best_in_box"];
            if (!b.value().is_boolean()) b.fail("expected true or false");
            rec.best_in_box = b.value().get<bool>();
            if (run.has("in_box_error")) rec.in_box_error = run["in_box_error"].number();
        }
        if (run.has("trace")) {
            const JsonField t = run["trace"];
            for (std::size_t k = 0; k < t.size(); ++k)
                rec.trace.push_back(t[k].value().is_null() ? std::numeric_limits<double>::quiet_NaN() : t[k].number());
        }
        out.runs.push_back(rec);
    }
    if (out.runs.empty()) runs.fail("no runs");
    check_runs(runs, out);
    out.summary = read_summary(r["summary"]);
    check_summary(r["summary"], out);
    out.convergence = read_convergence(r);
    if (r.has("box")) {
        const JsonField box = r["box"];
        out.runs_best_outside = box["runs_best_outside"].integer();
        if (box["in_box_error"].has("mean")) out.in_box_mean = box["in_box_error"]["mean"].number();
    }
    return out;
}

}  // namespace

std::vector<double> ResultRecord::errors() const {
    std::vector<double> v;
    v.reserve(runs.size());
    for (const auto& r : runs) v.push_back(r.error);
    return v;
}

std::vector<double> ResultRecord::best_values() const {
    std::vector<double> v;
    v.reserve(runs.size());
    for (const auto& r : runs) v.push_back(r.best_value);
    return v;
}

std::vector<int> Report::dims() const {
    std::set<int> d;
    for (const auto& r : results) d.insert(r.dim);
    return {d.begin(), d.end()};
}

const ResultRecord* Report::find(const std::string& algorithm, const std::string& problem, int dim) const {
    for (const auto& r : results)
        if (r.algorithm == algorithm && r.problem == problem && r.dim == dim) return &r;
    return nullptr;
}

std::vector<std::string> Report::problems_at(int dim) const {
    std::vector<std::string> out;
    for (const auto& p : study.problems)
        if (std::any_of(results.begin(), results.end(), [&](const ResultRecord& r) { return r.problem == p && r.dim == dim; }))
            out.push_back(p);
    return out;
}

Report parse_report(const nlohmann::json& j, const std::string& source) {
    const JsonField top(j, source, "");
    top.object();
    const std::string format = top["format"].string();
    if (format != "mhbench-report") top["format"].fail(fmt::format("expected \"mhbench-report\", found \"{}\"", format));
    const int version = top["version"].integer();
    if (version != 1) top["version"].fail(fmt::format("unsupported version {} (this mhbench reads version 1)", version));

    Report rep;
    rep.source = source;
    const JsonField study = top["study"];
    rep.study.name = study["name"].string();
    const JsonField algorithms = study["algorithms"];
    for (std::size_t i = 0; i < algorithms.size(); ++i) {
        rep.study.algorithms.push_back(algorithms[i]["label"].string());
        if (algorithms[i].has("max_fes"))
            rep.study.own_max_fes.emplace_back(rep.study.algorithms.back(), algorithms[i]["max_fes"].number());
        if (algorithms[i].has("population"))
            rep.study.own_population.emplace_back(rep.study.algorithms.back(), static_cast<int>(algorithms[i]["population"].integer()));
    }
    const JsonField problems = study["problems"];
    for (std::size_t i = 0; i < problems.size(); ++i) rep.study.problems.push_back(problems[i]["label"].string());
    rep.study.runs = study.has("runs") ? study["runs"].integer() : 0;
    rep.study.max_fes = study.has("max_fes") ? study["max_fes"].number() : 0;
    rep.study.population = study.has("population") ? static_cast<int>(study["population"].integer()) : 0;
    if (study.has("seed")) rep.study.seed = study["seed"].value().is_string() ? study["seed"].string() : study["seed"].value().dump();
    if (study.has("reference")) rep.study.reference = study["reference"].string();
    if (study.has("published")) {
        const JsonField pub = study["published"];
        for (std::size_t i = 0; i < pub.size(); ++i) {
            PublishedRequest q;
            q.table = pub[i]["table"].string();
            if (pub[i].has("map")) q.map = pub[i]["map"].string();
            if (pub[i].has("alpha")) q.alpha = pub[i]["alpha"].number();
            if (pub[i].has("name")) q.name = pub[i]["name"].string();
            rep.study.published.push_back(std::move(q));
        }
    }

    const JsonField results = top["results"];
    if (results.size() == 0) results.fail("no results (a report holds at least one)");
    for (std::size_t i = 0; i < results.size(); ++i) {
        ResultRecord r = read_result(results[i]);
        const auto in = [](const std::vector<std::string>& v, const std::string& s) {
            return std::find(v.begin(), v.end(), s) != v.end();
        };
        if (!in(rep.study.algorithms, r.algorithm))
            results[i]["algorithm"].fail(fmt::format("\"{}\" is not an algorithm label of the study", r.algorithm));
        if (!in(rep.study.problems, r.problem))
            results[i]["problem"].fail(fmt::format("\"{}\" is not a problem label of the study", r.problem));
        if (rep.find(r.algorithm, r.problem, r.dim) != nullptr)
            results[i].fail(fmt::format("duplicate result for {} on {} D={}", r.algorithm, r.problem, r.dim));
        rep.results.push_back(std::move(r));
    }
    if (rep.study.reference && !std::count(rep.study.algorithms.begin(), rep.study.algorithms.end(), *rep.study.reference))
        study["reference"].fail(fmt::format("\"{}\" is not an algorithm label of the study", *rep.study.reference));
    return rep;
}

Report read_report(const std::filesystem::path& path) {
    std::filesystem::path file = path;
    std::error_code ec;
    // DIR, or the report file itself; a path that does not exist is taken as DIR unless it names a .json file.
    if (std::filesystem::is_directory(path, ec) || (!std::filesystem::exists(path, ec) && path.extension() != ".json"))
        file = path / "report.json";
    if (!std::filesystem::exists(file, ec))
        throw std::runtime_error(fmt::format("{}: no such file (run `mhbench run` first, or give the study directory)",
                                             file.string()));
    return parse_report(load_json_file(file), file.string());
}

}  // namespace mh::analysis
