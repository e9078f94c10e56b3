#include "experiments/competition/entry_statistics.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "experiments/analysis/statistics.hpp"
#include "experiments/study/competition_protocol.hpp"

namespace mh::competition {

CellStatistics cell_statistics(int function, int dim, const CellData& cell, std::optional<int> outside,
                               const std::vector<double>& in_box_error) {
    CellStatistics s;
    s.function = function;
    s.dim = dim;
    const auto& e = cell.error;
    s.best = *std::min_element(e.begin(), e.end());
    s.worst = *std::max_element(e.begin(), e.end());
    s.median = stats::median(e);
    s.mean = stats::mean(e);
    s.sd = stats::sample_std(e);
    double fe_sum = 0;
    for (std::size_t r = 0; r < e.size(); ++r)
        if (e[r] == 0.0) {
            ++s.successes;
            fe_sum += cell.fes[r];
        }
    if (s.successes > 0) s.mean_feterm = fe_sum / s.successes;
    s.best_outside_box = outside;
    for (double v : in_box_error)
        if (std::isfinite(v) && (std::isnan(s.best_in_box_error) || thresholded(v) < s.best_in_box_error))
            s.best_in_box_error = thresholded(v);
    return s;
}

namespace {

std::string num(double v) { return std::isnan(v) ? "" : fmt::format("{:.6e}", v); }
std::string fe(double v) { return std::isnan(v) ? "" : fmt::format("{:.1f}", v); }
std::string outside_text(const CellStatistics& c) { return c.best_outside_box ? std::to_string(*c.best_outside_box) : ""; }

}  // namespace

std::string statistics_markdown(const std::string& entry, const std::string& source,
                                const std::vector<CellStatistics>& cells) {
    std::string o;
    auto out = std::back_inserter(o);
    fmt::format_to(out,
                   "# {}: summary statistics (CEC 2022 competition, spec 1.8)\n\n"
                   "Source: {}. Per function and dimension, the 30 final errors after setting values <= 1e-8 to 0 "
                   "(full precision, as the run log holds them; the per-run files print fewer digits). sd: sample "
                   "standard deviation, divisor n - 1 (the official C sample divides by n). Successes: runs with final "
                   "error 0; mean FEterm: over those runs. Outside box: runs whose final best point lies outside "
                   "[-100, 100]^D; best in-box: the best error among evaluated points inside the box over the 30 runs "
                   "(empty: not recorded).\n\n"
                   "| F | D | best | worst | median | mean | sd (n - 1) | successes | mean FEterm (successes) | outside box | best in-box |\n"
                   "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
                   entry, source);
    for (const auto& c : cells)
        fmt::format_to(out, "| F{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", c.function, c.dim, num(c.best),
                       num(c.worst), num(c.median), num(c.mean), num(c.sd), c.successes, fe(c.mean_feterm),
                       outside_text(c), num(c.best_in_box_error));
    return o;
}

std::string statistics_csv(const std::vector<CellStatistics>& cells) {
    std::string o = "function,dim,best,worst,median,mean,sd_n_minus_1,successes,mean_feterm_successes,runs_best_outside_box,"
                    "best_in_box_error\n";
    const auto full = [](double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); };
    for (const auto& c : cells)
        fmt::format_to(std::back_inserter(o), "F{},{},{},{},{},{},{},{},{},{},{}\n", c.function, c.dim, full(c.best),
                       full(c.worst), full(c.median), full(c.mean), full(c.sd), c.successes, full(c.mean_feterm),
                       outside_text(c), full(c.best_in_box_error));
    return o;
}

}  // namespace mh::competition
