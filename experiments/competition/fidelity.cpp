#include "experiments/competition/fidelity.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "experiments/study/competition_protocol.hpp"
#include "experiments/analysis/statistics.hpp"

namespace mh::competition {

std::vector<Fidelity> fidelity(const Leaderboard& lb, double alpha) {
    std::vector<Fidelity> out;
    for (std::size_t x = 0; x < lb.entries.size(); ++x) {
        const auto& e = lb.entries[x];
        if (e.kind != EntryKind::added || e.maps_to.empty()) continue;
        std::size_t t = lb.entries.size();
        for (std::size_t b = 0; b < lb.entries.size(); ++b)
            if (lb.entries[b].kind == EntryKind::submitted && lb.entries[b].name == e.maps_to) t = b;
        if (t == lb.entries.size()) continue;
        Fidelity fd{e.name, e.maps_to, alpha, {}};
        for (int dim : lb.dims) {
            const int d = dim_index(dim);
            for (int f = 0; f < kFunctions; ++f) {
                const auto& a = e.cells[static_cast<std::size_t>(d)][static_cast<std::size_t>(f)];
                const auto& b = lb.entries[t].cells[static_cast<std::size_t>(d)][static_cast<std::size_t>(f)];
                FidelityCell c;
                c.function = f + 1;
                c.dim = dim;
                c.mean_ours = stats::mean(a.error);
                c.mean_theirs = stats::mean(b.error);
                c.successes_ours = static_cast<int>(std::count(a.error.begin(), a.error.end(), 0.0));
                c.successes_theirs = static_cast<int>(std::count(b.error.begin(), b.error.end(), 0.0));
                const auto r = stats::rank_sum_test(a.error, b.error);
                c.p = r.p;
                c.sign = std::string(stats::sign_symbol(stats::sign_of(r, alpha)));
                c.score = function_points(lb, d, x, t, f);
                fd.cells.push_back(c);
            }
        }
        out.push_back(std::move(fd));
    }
    return out;
}

std::string fidelity_markdown(const std::vector<Fidelity>& all) {
    std::string o = "# Fidelity of the reimplemented CEC 2022 entries\n\n";
    if (all.empty()) o += "No new entry reimplements a submitted entry.\n";
    for (const auto& fd : all) {
        fmt::format_to(std::back_inserter(o),
                       "## {} against the submitted {}\n\n"
                       "Final errors thresholded (<= 1e-8 is 0) as the competition scores them. p: two-sided Wilcoxon "
                       "rank-sum (docs/statistics.md); sign at alpha = {}: + ours lower, - ours higher, = no "
                       "difference. S_F(ours, theirs): the competition's pairwise score of the cell (900 comparisons; "
                       "450 = even).\n\n"
                       "| F | D | mean ours | mean theirs | successes ours | successes theirs | p | sign | S_F(ours, theirs) |\n"
                       "|---|---:|---:|---:|---:|---:|---:|:---:|---:|\n",
                       fd.ours, fd.theirs, fd.alpha);
        int plus = 0, eq = 0, minus = 0;
        double total = 0;
        for (const auto& c : fd.cells) {
            fmt::format_to(std::back_inserter(o), "| F{} | {} | {:.6g} | {:.6g} | {} | {} | {:.3g} | {} | {:.1f} |\n",
                           c.function, c.dim, c.mean_ours, c.mean_theirs, c.successes_ours, c.successes_theirs, c.p,
                           c.sign, c.score);
            (c.sign == "+" ? plus : c.sign == "-" ? minus : eq) += 1;
            total += c.score;
        }
        fmt::format_to(std::back_inserter(o), "\n+/=/-: {}/{}/{}; sum of S_F over the {} cells: {:.1f} of {} (even: {}).\n\n",
                       plus, eq, minus, fd.cells.size(), total, 900 * fd.cells.size(), 450 * fd.cells.size());
    }
    return o;
}

nlohmann::json fidelity_json(const std::vector<Fidelity>& all) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& fd : all) {
        nlohmann::json cells = nlohmann::json::array();
        for (const auto& c : fd.cells)
            cells.push_back({{"function", c.function}, {"dim", c.dim}, {"mean_ours", c.mean_ours},
                             {"mean_theirs", c.mean_theirs}, {"successes_ours", c.successes_ours},
                             {"successes_theirs", c.successes_theirs}, {"p", c.p}, {"sign", c.sign}, {"score", c.score}});
        j.push_back({{"ours", fd.ours}, {"theirs", fd.theirs}, {"alpha", fd.alpha}, {"cells", cells}});
    }
    return j;
}

}  // namespace mh::competition
