#include "experiments/analysis/placement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/analysis/tables.hpp"

namespace mh::analysis {
namespace {

std::string caption(const Placement& p) {
    std::vector<std::string> ours;
    for (std::size_t r = 0; r < p.rows.size(); ++r)
        if (p.ours[r]) ours.push_back(p.rows[r]);
    return fmt::format(
        "Mean {} per function at D = {}: {} (ours: {} runs each; {}) placed among the published rows of {}. The "
        "published rows are other people's runs ({} runs each), copied from the table, not rerun here. Rank 1 = the "
        "lowest mean of the column; ties share the average rank. Friedman test over all {} rows and {} functions: "
        "chi2 = {:.3f}, df = {:g}, p = {:.3g}",
        p.values == "objective" ? "best objective value" : "error", p.dim, fmt::join(ours, ", "), p.our_runs,
        p.study_settings, p.table_description.empty() ? p.table_source : p.table_source + " (" + p.table_description + ")",
        p.published_runs, p.rows.size(), p.functions.size(), p.friedman.chi2, p.friedman.df, p.friedman.p);
}

// Per function, as many digits as the column needs to tell its values apart.
std::vector<int> column_digits(const Placement& p) {
    std::vector<int> d;
    for (std::size_t f = 0; f < p.functions.size(); ++f) {
        std::vector<double> col;
        for (const auto& row : p.mean) col.push_back(row[f]);
        d.push_back(digits_to_distinguish(col));
    }
    return d;
}

}  // namespace

Placement place_among_published(const Report& report, const PublishedTable& table, int dim,
                                const std::vector<std::string>& ours, const std::string& study_settings) {
    if (ours.empty()) throw std::invalid_argument("placement: no algorithm of ours to place");
    Placement p;
    p.report_source = report.source;
    p.table_source = table.source;
    p.table_description = table.description;
    p.values = table.bias ? "objective" : "error";
    p.dim = dim;
    p.published_runs = table.runs;
    p.study_settings = study_settings;
    p.functions = table.functions;
    for (const auto& [name, means] : table.mean) {
        if (std::find(ours.begin(), ours.end(), name) != ours.end())
            throw std::invalid_argument(fmt::format("placement: '{}' is both ours and a row of {}: map it (--map) or "
                                                    "give it another label", name, table.source));
        p.rows.push_back(name);
        p.ours.push_back(false);
        p.mean.push_back(means);
    }
    for (const auto& label : ours) {
        std::vector<double> row;
        for (const auto& fn : table.functions) {
            const ResultRecord* r = report.find(label, fn, dim);
            if (r == nullptr)
                throw std::invalid_argument(fmt::format("placement: {} has no result for {} on {} at D = {}",
                                                        report.source, label, fn, dim));
            const std::vector<double> v = table.bias ? r->best_values() : r->errors();
            row.push_back(stats::mean(v));
            p.our_runs = static_cast<int>(v.size());
        }
        p.rows.push_back(label);
        p.ours.push_back(true);
        p.mean.push_back(std::move(row));
    }
    const std::size_t n = p.rows.size(), m = p.functions.size();
    p.rank.assign(n, std::vector<double>(m, 0.0));
    std::vector<std::vector<double>> blocks(m, std::vector<double>(n));
    for (std::size_t f = 0; f < m; ++f) {
        for (std::size_t r = 0; r < n; ++r) blocks[f][r] = p.mean[r][f];
        const auto ranks = stats::average_ranks(blocks[f]);
        for (std::size_t r = 0; r < n; ++r) p.rank[r][f] = ranks[r];
    }
    p.mean_rank.assign(n, 0.0);
    for (std::size_t r = 0; r < n; ++r) {
        for (double x : p.rank[r]) p.mean_rank[r] += x;
        p.mean_rank[r] /= static_cast<double>(m);
    }
    p.friedman = stats::friedman_test(blocks);
    return p;
}

std::string placement_markdown(const Placement& p) {
    const auto digits = column_digits(p);
    std::string s = fmt::format("**Table.** {}.\n\n| algorithm |", markdown_text(caption(p)));
    for (const auto& f : p.functions) s += " " + markdown_text(f) + " |";
    s += " mean rank | place |\n|---|";
    for (std::size_t f = 0; f < p.functions.size(); ++f) s += "---:|";
    s += "---:|---:|\n";
    // The place by mean rank; rows with equal mean ranks share it ("1224").
    std::vector<std::size_t> place(p.rows.size(), 1);
    for (std::size_t r = 0; r < p.rows.size(); ++r)
        for (std::size_t q = 0; q < p.rows.size(); ++q)
            if (p.mean_rank[q] < p.mean_rank[r]) ++place[r];
    for (std::size_t r = 0; r < p.rows.size(); ++r) {
        s += "| " + (p.ours[r] ? "**" + markdown_text(p.rows[r]) + "** (ours)" : markdown_text(p.rows[r])) + " |";
        for (std::size_t f = 0; f < p.functions.size(); ++f) {
            const bool best = std::all_of(p.rank.begin(), p.rank.end(), [&](const auto& row) { return row[f] >= p.rank[r][f]; });
            std::string v = format_value(p.mean[r][f], digits[f]);
            if (best) v = "**" + v + "**";
            v += fmt::format(" ({:g})", p.rank[r][f]);
            s += " " + v + " |";
        }
        s += fmt::format(" {:.2f} | {} |\n", p.mean_rank[r], place[r]);
    }
    return s;
}

std::string placement_csv(const Placement& p) {
    std::string s = "algorithm,source,function,mean,rank\n";
    for (std::size_t r = 0; r < p.rows.size(); ++r)
        for (std::size_t f = 0; f < p.functions.size(); ++f)
            s += fmt::format("{},{},{},{:.17g},{:g}\n", csv_field(p.rows[r]), p.ours[r] ? "ours" : "published",
                             csv_field(p.functions[f]), p.mean[r][f], p.rank[r][f]);
    for (std::size_t r = 0; r < p.rows.size(); ++r)
        s += fmt::format("{},{},mean rank,,{:.17g}\n", csv_field(p.rows[r]), p.ours[r] ? "ours" : "published",
                         p.mean_rank[r]);
    return s;
}

std::string placement_latex(const Placement& p, const std::string& label) {
    const auto digits = column_digits(p);
    std::string s = "% Needs \\usepackage{booktabs}.\n\\begin{table}[htbp]\n\\centering\n\\scriptsize\n";
    s += fmt::format("\\caption{{{}.}}\n\\label{{{}}}\n", latex_text(caption(p)), label);
    s += "\\begin{tabular}{l" + std::string(p.functions.size() + 1, 'r') + "}\n\\toprule\n";
    s += "Algorithm";
    for (const auto& f : p.functions) s += " & " + latex_text(f);
    s += " & Mean rank \\\\\n\\midrule\n";
    for (std::size_t r = 0; r < p.rows.size(); ++r) {
        if (r > 0 && p.ours[r] && !p.ours[r - 1]) s += "\\midrule\n";
        s += p.ours[r] ? "\\textbf{" + latex_text(p.rows[r]) + "} (ours)" : latex_text(p.rows[r]);
        for (std::size_t f = 0; f < p.functions.size(); ++f) {
            const bool best = std::all_of(p.rank.begin(), p.rank.end(), [&](const auto& row) { return row[f] >= p.rank[r][f]; });
            const std::string v = latex_number(p.mean[r][f], digits[f]);
            s += " & " + (best ? "\\textbf{" + v + "}" : v);
        }
        s += fmt::format(" & {:.2f} \\\\\n", p.mean_rank[r]);
    }
    s += "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    return s;
}

}  // namespace mh::analysis
