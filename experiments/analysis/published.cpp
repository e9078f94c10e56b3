// Comparison with a published table (see published.hpp).
#include "experiments/analysis/published.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "experiments/io/json_numbers.hpp"
#include "experiments/io/output_files.hpp"
#include "experiments/analysis/placement.hpp"

namespace mh::analysis {
namespace {

std::string md_text(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|' || c == '*' || c == '_' || c == '\\' || c == '<' || c == '`') out += '\\';
        out += c;
    }
    return out;
}

// `digits` significant digits (means get 8, enough for a table printed with 3 decimals).
std::string num(double v, int digits = 4) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{:.{}g}", v, digits);
}

}  // namespace

Comparison compare_with_published(const Report& report, const PublishedTable& table,
                                  const std::map<std::string, std::string>& ours_to_theirs, double alpha) {
    if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument(fmt::format("--alpha {}: must be in (0, 1)", alpha));
    Comparison c;
    c.report_source = report.source;
    c.table_source = table.source;
    c.alpha = alpha;
    c.values = table.bias ? "objective" : "error";
    c.mean_rounding = table.mean_rounding;

    const std::vector<int> dims = report.dims();
    if (table.dimension) {
        if (std::find(dims.begin(), dims.end(), *table.dimension) == dims.end())
            throw std::runtime_error(fmt::format("{}: dimension {}: the report {} has no results at D = {} (it has D = {})",
                                                 table.source, *table.dimension, report.source, *table.dimension, fmt::join(dims, ", ")));
        c.dim = *table.dimension;
    } else {
        if (dims.size() != 1)
            throw std::runtime_error(fmt::format("{}: no \"dimension\" field, and the report has several (D = {})", table.source,
                                                 fmt::join(dims, ", ")));
        c.dim = dims.front();
    }

    // theirs -> ours
    std::map<std::string, std::string> theirs_to_ours;
    for (const auto& [ours, theirs] : ours_to_theirs) {
        const auto& algs = report.study.algorithms;
        if (std::find(algs.begin(), algs.end(), ours) == algs.end())
            throw std::invalid_argument(fmt::format("--map {}={}: \"{}\" is not an algorithm of the study (labels: {})", ours, theirs,
                                                    ours, fmt::join(algs, ", ")));
        if (!table.mean.count(theirs)) {
            std::vector<std::string> names;
            for (const auto& [name, v] : table.mean) names.push_back(name);
            throw std::invalid_argument(fmt::format("--map {}={}: \"{}\" is not an algorithm of {} (names: {})", ours, theirs, theirs,
                                                    table.source, fmt::join(names, ", ")));
        }
        if (theirs_to_ours.count(theirs))
            throw std::invalid_argument(fmt::format("--map: two of our labels map to \"{}\"", theirs));
        theirs_to_ours[theirs] = ours;
    }
    for (const auto& [theirs, v] : table.mean) {
        if (theirs_to_ours.count(theirs)) continue;
        const bool mapped_elsewhere = ours_to_theirs.count(theirs) > 0;  // our label `theirs` is mapped to another name
        const auto& algs = report.study.algorithms;
        if (!mapped_elsewhere && std::find(algs.begin(), algs.end(), theirs) != algs.end()) theirs_to_ours[theirs] = theirs;
    }

    // Rows: published algorithms that we have, in our study order, then the others by name.
    std::vector<std::string> order;
    for (const auto& ours : report.study.algorithms)
        for (const auto& [theirs, o] : theirs_to_ours)
            if (o == ours) order.push_back(theirs);
    for (const auto& [theirs, v] : table.mean)
        if (!theirs_to_ours.count(theirs)) order.push_back(theirs);

    for (std::size_t fi = 0; fi < table.functions.size(); ++fi) {
        const std::string& fn = table.functions[fi];
        for (const auto& theirs : order) {
            CellComparison cell;
            cell.function = fn;
            cell.published_algorithm = theirs;
            cell.published_mean = table.mean.at(theirs)[fi];
            cell.published_std = table.std.at(theirs)[fi];
            cell.published_n = static_cast<std::size_t>(table.runs);
            const auto mapped = theirs_to_ours.find(theirs);
            const ResultRecord* r = mapped == theirs_to_ours.end() ? nullptr : report.find(mapped->second, fn, c.dim);
            if (mapped != theirs_to_ours.end()) cell.our_algorithm = mapped->second;
            if (r == nullptr) {
                cell.note = mapped == theirs_to_ours.end() ? "no algorithm of ours has this label (use --map)"
                                                           : fmt::format("no result for {} on {} D={} in the report", mapped->second, fn, c.dim);
                ++c.missing;
                c.cells.push_back(std::move(cell));
                continue;
            }
            const std::vector<double> values = table.bias ? r->best_values() : r->errors();
            cell.have_ours = true;
            cell.our_n = values.size();
            cell.our_mean = stats::mean(values);
            cell.our_std = stats::sample_std(values);
            if (table.bias && r->optimum && *r->optimum != (*table.bias)[fi])
                cell.note = fmt::format("our optimum {} differs from the table's bias {}", *r->optimum, (*table.bias)[fi]);
            if (cell.our_n < 2) {
                cell.note = "fewer than 2 runs of ours: no test";
                cell.have_ours = false;
                ++c.missing;
                c.cells.push_back(std::move(cell));
                continue;
            }
            cell.welch = stats::welch_t_test(cell.our_mean, cell.our_std, cell.our_n, cell.published_mean, cell.published_std,
                                             cell.published_n);
            cell.within_rounding = std::abs(cell.our_mean - cell.published_mean) <= c.mean_rounding;
            cell.consistent = cell.welch.p >= alpha || cell.within_rounding;
            ++(cell.consistent ? c.consistent : c.inconsistent);
            c.cells.push_back(std::move(cell));
        }
    }
    return c;
}

std::string comparison_markdown(const Comparison& c) {
    std::string s = fmt::format("## Our results against {}\n\n", c.table_source);
    s += fmt::format("Report: {} (D = {}). Values compared: {}. Welch's two-sided t-test from the means and standard "
                     "deviations, our n from the report, the table's n; consistent when p >= {}",
                     c.report_source, c.dim,
                     c.values == "objective" ? "best objective values (the table gives objective values; it has a bias)"
                                             : "final errors",
                     c.alpha);
    if (c.mean_rounding > 0)
        s += fmt::format(", or when the means differ by at most {} (half the last digit printed in the table)", c.mean_rounding);
    s += ".\n\n";
    s += "| Function | Algorithm | Ours: mean | std | n | Published: mean | std | n | t | df | p | Verdict |\n";
    s += "|:---|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---|\n";
    for (const auto& cell : c.cells) {
        const std::string alg = cell.our_algorithm.empty() || cell.our_algorithm == cell.published_algorithm
                                    ? md_text(cell.published_algorithm)
                                    : fmt::format("{} ({})", md_text(cell.our_algorithm), md_text(cell.published_algorithm));
        if (!cell.have_ours) {
            s += fmt::format("| {} | {} | — | — | — | {} | {} | {} | — | — | — | missing: {} |\n", md_text(cell.function), alg,
                             num(cell.published_mean, 8), num(cell.published_std), cell.published_n, md_text(cell.note));
            continue;
        }
        std::string verdict = cell.consistent ? (cell.welch.p >= c.alpha ? "consistent" : "consistent (within rounding)")
                                              : "**inconsistent**";
        if (!cell.note.empty()) verdict += "; " + md_text(cell.note);
        s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.3g} | {} |\n", md_text(cell.function), alg,
                         num(cell.our_mean, 8), num(cell.our_std), cell.our_n, num(cell.published_mean, 8), num(cell.published_std),
                         cell.published_n, num(cell.welch.t), num(cell.welch.df), cell.welch.p, verdict);
    }
    s += fmt::format("\n{} consistent, {} inconsistent, {} without our result (alpha = {}).\n", c.consistent, c.inconsistent,
                     c.missing, c.alpha);
    return s;
}

nlohmann::json comparison_json(const Comparison& c) {
    nlohmann::json j{{"format", "mhbench-comparison"}, {"version", 1}, {"report", c.report_source}, {"table", c.table_source},
                     {"dim", c.dim}, {"alpha", c.alpha}, {"values", c.values}, {"mean_rounding", c.mean_rounding},
                     {"test", "Welch two-sided t-test from summary statistics"},
                     {"counts", {{"consistent", c.consistent}, {"inconsistent", c.inconsistent}, {"missing", c.missing}}}};
    nlohmann::json cells = nlohmann::json::array();
    for (const auto& cell : c.cells) {
        nlohmann::json e{{"function", cell.function}, {"published_algorithm", cell.published_algorithm},
                         {"our_algorithm", cell.our_algorithm.empty() ? nlohmann::json(nullptr) : nlohmann::json(cell.our_algorithm)},
                         {"published", {{"mean", cell.published_mean}, {"std", cell.published_std}, {"n", cell.published_n}}}};
        if (cell.have_ours) {
            e["ours"] = {{"mean", cell.our_mean}, {"std", cell.our_std}, {"n", cell.our_n}};
            e["t"] = number_or_text(cell.welch.t);
            e["df"] = cell.welch.df;
            e["p"] = cell.welch.p;
            e["within_rounding"] = cell.within_rounding;
            e["verdict"] = cell.consistent ? "consistent" : "inconsistent";
        } else {
            e["ours"] = nullptr;
            e["verdict"] = "missing";
        }
        if (!cell.note.empty()) e["note"] = cell.note;
        cells.push_back(std::move(e));
    }
    j["cells"] = std::move(cells);
    return j;
}

std::string study_settings(const Report& report) {
    const auto& s = report.study;
    std::string text = fmt::format("population {}, {:g} evaluations, {} runs, study seed {}", s.population, s.max_fes,
                                   s.runs, s.seed.empty() ? "unknown" : s.seed);
    for (const auto& [label, n] : s.own_population) text += fmt::format("; {}: population {}", label, n);
    for (const auto& [label, fes] : s.own_max_fes) text += fmt::format("; {}: {:g} evaluations", label, fes);
    return text;
}

ComparisonOutputs write_comparison(const std::filesystem::path& dir, const std::filesystem::path& table_file,
                                   const std::string& map_text, double alpha, const std::string& name) {
    const Report report = read_report(dir);
    const PublishedTable table = read_published_table(table_file);
    const Comparison c = compare_with_published(report, table, parse_label_map(map_text), alpha);
    const std::filesystem::path root = std::filesystem::is_directory(dir) ? dir : dir.parent_path();
    ComparisonOutputs out;
    out.markdown = comparison_markdown(c);
    out.markdown_file = root / (name + ".md");
    out.json_file = root / (name + ".json");
    write_file_atomic(out.markdown_file, out.markdown);
    write_file_atomic(out.json_file, comparison_json(c).dump(1) + "\n");

    // Our algorithms with no row of their own, placed among the published rows.
    std::vector<std::string> unmatched;
    for (const auto& label : report.study.algorithms) {
        const bool matched = std::any_of(c.cells.begin(), c.cells.end(),
                                         [&](const CellComparison& cell) { return cell.our_algorithm == label; });
        const bool complete = std::all_of(table.functions.begin(), table.functions.end(),
                                          [&](const std::string& fn) { return report.find(label, fn, c.dim) != nullptr; });
        // A label that names a row of the table is that algorithm (mapped to another of ours here).
        if (!matched && complete && !table.mean.count(label)) unmatched.push_back(label);
    }
    if (!unmatched.empty()) {
        const Placement p = place_among_published(report, table, c.dim, unmatched, study_settings(report));
        out.placement_files = {root / (name + "_placement.md"), root / (name + "_placement.csv"),
                               root / (name + "_placement.tex")};
        write_file_atomic(out.placement_files[0], placement_markdown(p));
        write_file_atomic(out.placement_files[1], placement_csv(p));
        write_file_atomic(out.placement_files[2], placement_latex(p, "tab:" + name + "-placement"));
    }
    return out;
}

std::optional<std::filesystem::path> locate_published_table(const std::string& given) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(given, ec)) return std::filesystem::path(given);
    if (const char* shared = std::getenv("MHBENCH_SHARED")) {
        const auto f = std::filesystem::path(shared) / "paper" / std::filesystem::path(given).filename();
        if (std::filesystem::is_regular_file(f, ec)) return f;
    }
    return std::nullopt;
}

}  // namespace mh::analysis
