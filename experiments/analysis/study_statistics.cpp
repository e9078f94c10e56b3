// Statistics of a study report (see study_statistics.hpp).
#include "experiments/analysis/study_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "experiments/io/json_numbers.hpp"

namespace mh::analysis {

const WilcoxonCell* StudyStatistics::find(const std::string& algorithm, const std::string& problem, int dim) const {
    for (const auto& w : wilcoxon)
        if (w.algorithm == algorithm && w.problem == problem && w.dim == dim) return &w;
    return nullptr;
}

const SignCounts* StudyStatistics::counts_for(const std::string& algorithm, int dim) const {
    for (const auto& c : counts)
        if (c.algorithm == algorithm && c.dim == dim) return &c;
    return nullptr;
}

const FriedmanEntry* StudyStatistics::friedman_at(int dim) const {
    for (const auto& f : friedman)
        if (f.dim == dim) return &f;
    return nullptr;
}

std::string choose_baseline(const Report& report, const std::optional<std::string>& requested) {
    const auto& algs = report.study.algorithms;
    if (algs.empty()) throw std::runtime_error(fmt::format("{}: study.algorithms: no algorithms", report.source));
    if (requested) {
        if (std::find(algs.begin(), algs.end(), *requested) == algs.end())
            throw std::runtime_error(fmt::format("--baseline {}: not an algorithm of the study (labels: {})", *requested,
                                                 fmt::join(algs, ", ")));
        return *requested;
    }
    if (report.study.reference) return *report.study.reference;
    return algs.front();
}

StudyStatistics compute_statistics(const Report& report, const std::string& baseline, double alpha) {
    if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument(fmt::format("alpha = {}: must be in (0, 1)", alpha));
    StudyStatistics s;
    s.baseline = baseline;
    s.alpha = alpha;
    for (int dim : report.dims()) {
        const std::vector<std::string> problems = report.problems_at(dim);
        for (const auto& alg : report.study.algorithms) {
            if (alg == baseline) continue;
            SignCounts counts{alg, dim};
            bool any = false;
            for (const auto& p : problems) {
                const ResultRecord* a = report.find(alg, p, dim);
                const ResultRecord* b = report.find(baseline, p, dim);
                if (a == nullptr || b == nullptr) continue;
                WilcoxonCell w{alg, p, dim};
                const std::vector<double> ea = a->errors(), eb = b->errors();
                w.test = stats::rank_sum_test(ea, eb);
                w.sign = stats::sign_of(w.test, alpha);
                w.median = stats::median(ea);
                w.baseline_median = stats::median(eb);
                (w.sign == stats::Sign::better ? counts.better : w.sign == stats::Sign::worse ? counts.worse : counts.equal)++;
                s.wilcoxon.push_back(std::move(w));
                any = true;
            }
            if (any) s.counts.push_back(counts);
        }

        FriedmanEntry f;
        f.dim = dim;
        for (const auto& alg : report.study.algorithms)
            if (std::any_of(problems.begin(), problems.end(), [&](const std::string& p) { return report.find(alg, p, dim); }))
                f.algorithms.push_back(alg);
        for (const auto& p : problems)
            if (std::all_of(f.algorithms.begin(), f.algorithms.end(),
                            [&](const std::string& alg) { return report.find(alg, p, dim) != nullptr; }))
                f.problems.push_back(p);
        if (f.algorithms.size() < 2) {
            f.note = "fewer than 2 algorithms";
        } else if (f.problems.size() < 2) {
            f.note = "fewer than 2 problems with results for every algorithm";
        } else {
            std::vector<std::vector<double>> blocks;
            for (const auto& p : f.problems) {
                std::vector<double> row;
                for (const auto& alg : f.algorithms) row.push_back(report.find(alg, p, dim)->summary.mean);
                blocks.push_back(std::move(row));
            }
            f.result = stats::friedman_test(blocks);
            if (f.problems.size() < problems.size())
                f.note = fmt::format("{} problem(s) without results for every algorithm left out", problems.size() - f.problems.size());
        }
        s.friedman.push_back(std::move(f));
    }
    return s;
}

nlohmann::json to_json(const StudyStatistics& s, const Report& report) {
    nlohmann::json j;
    j["format"] = "mhbench-statistics";
    j["version"] = 1;
    j["source"] = report.source;
    j["study"] = report.study.name;
    j["baseline"] = s.baseline;
    j["alpha"] = s.alpha;
    // A study with no known optimum (e.g. the UAV path cost) compares best values, not errors.
    const auto errors_at = [&](int dim) {
        return std::any_of(report.results.begin(), report.results.end(),
                           [&](const ResultRecord& r) { return r.dim == dim && r.optimum.has_value(); });
    };
    const bool errors = std::any_of(report.results.begin(), report.results.end(),
                                    [](const ResultRecord& r) { return r.optimum.has_value(); });
    j["sign_meaning"] = fmt::format("+: the algorithm's final {} are significantly lower than the baseline's (two-sided Wilcoxon "
                                    "rank-sum, p < alpha, lower mean rank); -: significantly higher; =: no significant difference",
                                    errors ? "errors" : "best values");
    nlohmann::json w = nlohmann::json::array();
    for (const auto& c : s.wilcoxon) {
        w.push_back({{"algorithm", c.algorithm}, {"problem", c.problem}, {"dim", c.dim},
                     {"n", c.test.n1}, {"n_baseline", c.test.n2},
                     {"rank_sum", c.test.rank_sum1}, {"u", c.test.u1},
                     {"z", c.test.exact ? nlohmann::json(nullptr) : nlohmann::json(c.test.z)},
                     {"p", c.test.p}, {"method", c.test.exact ? "exact" : "asymptotic"}, {"ties", c.test.ties},
                     {"median", c.median}, {"baseline_median", c.baseline_median},
                     {"sign", std::string(stats::sign_symbol(c.sign))}});
    }
    j["wilcoxon"] = std::move(w);
    nlohmann::json counts = nlohmann::json::array();
    for (const auto& c : s.counts)
        counts.push_back({{"algorithm", c.algorithm}, {"dim", c.dim}, {"better", c.better}, {"equal", c.equal}, {"worse", c.worse}});
    j["counts"] = std::move(counts);
    nlohmann::json fr = nlohmann::json::array();
    for (const auto& f : s.friedman) {
        nlohmann::json e{{"dim", f.dim}, {"algorithms", f.algorithms}, {"problems", f.problems}, {"values", errors_at(f.dim) ? "mean error" : "mean best value"}};
        if (f.result) {
            nlohmann::json ranks = nlohmann::json::object();
            for (std::size_t i = 0; i < f.algorithms.size(); ++i) ranks[f.algorithms[i]] = f.result->mean_ranks[i];
            e["mean_ranks"] = std::move(ranks);
            e["chi2"] = f.result->chi2;
            e["df"] = f.result->df;
            e["p"] = f.result->p;
            e["iman_davenport"] = {{"f", number_or_text(f.result->f)}, {"df1", f.result->f_df1}, {"df2", f.result->f_df2},
                                   {"p", f.result->f_p}};
        }
        if (!f.note.empty()) e["note"] = f.note;
        fr.push_back(std::move(e));
    }
    j["friedman"] = std::move(fr);
    return j;
}

}  // namespace mh::analysis
