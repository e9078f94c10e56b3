#include "experiments/competition/leaderboard_output.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/study/competition_protocol.hpp"
#include "experiments/io/output_files.hpp"

namespace mh::competition {

using nlohmann::json;

namespace {

std::string pts(double v) { return std::isnan(v) ? "" : fmt::format("{:.1f}", v); }
std::string kind_text(EntryKind k) { return k == EntryKind::submitted ? "submitted" : "new"; }
std::string id_text(const Entry& e) {
    if (e.kind == EntryKind::submitted) return e.paper_id;
    return e.maps_to.empty() ? e.registry_name : fmt::format("{} (reimplements {})", e.registry_name, e.maps_to);
}
bool has_dim(const Leaderboard& lb, int dim) { return std::find(lb.dims.begin(), lb.dims.end(), dim) != lb.dims.end(); }
bool both(const Leaderboard& lb) { return lb.dims.size() == 2; }

struct Wtl {
    int w = 0, t = 0, l = 0;
};
Wtl wtl(const Leaderboard& lb, std::size_t x, std::size_t b) {
    Wtl r;
    for (int dim : lb.dims)
        for (int f = 0; f < kFunctions; ++f) {
            const double s = function_points(lb, dim_index(dim), x, b, f);
            (s > 450 ? r.w : s == 450 ? r.t : r.l) += 1;
        }
    return r;
}

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }
int successes(const std::vector<double>& v) {
    return static_cast<int>(std::count(v.begin(), v.end(), 0.0));
}
std::string g(double v) { return fmt::format("{:.6g}", v); }

// The main table's flags: the entry's protocol flags in full, its per-cell
// out-of-box flags and notes as the cells (F/D) with a pointer to their
// sections (leaderboard.json keeps every flag in full).
std::string flag_summary(const Leaderboard& lb, const Entry& e) {
    std::vector<std::string> parts, relying, below;
    for (const auto& f : e.flags)
        if (!f.starts_with("F")) parts.push_back(f);
    for (const auto& c : lb.out_of_box)
        if (c.entry == e.name && c.runs_relying > 0) relying.push_back(fmt::format("F{}/{}", c.function, c.dim));
    for (const auto& c : lb.below_in_box)
        if (c.entry == e.name) below.push_back(fmt::format("F{}/{}", c.function, c.dim));
    if (!relying.empty())
        parts.push_back(fmt::format("relies on points outside the box: {} (see its section)", fmt::join(relying, ", ")));
    if (!below.empty())
        parts.push_back(fmt::format("below our best in-box error: {} (see the section)", fmt::join(below, ", ")));
    return fmt::format("{}", fmt::join(parts, "; "));
}

// The new entries whose run logs recorded the in-box bests, and those that did not.
std::string known_from(const Leaderboard& lb) {
    std::vector<std::string> known, unknown;
    for (const auto& e : lb.entries)
        if (e.kind == EntryKind::added) (e.in_box_error ? known : unknown).push_back(e.name);
    return fmt::format("{}{}", fmt::join(known, ", "),
                       unknown.empty() ? "" : fmt::format(" (not recorded for {})", fmt::join(unknown, ", ")));
}

}  // namespace

std::vector<std::size_t> table_order(const Leaderboard& lb) {
    std::vector<std::size_t> o(lb.entries.size());
    std::iota(o.begin(), o.end(), 0);
    std::stable_sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return lb.total[a] > lb.total[b]; });
    return o;
}

json leaderboard_json(const Leaderboard& lb) {
    json j;
    j["scoring"] = to_string(lb.mode);
    j["source"] = lb.source;
    j["dims"] = lb.dims;
    j["footnotes"] = lb.footnotes;
    json entries = json::array();
    for (std::size_t i = 0; i < lb.entries.size(); ++i) {
        const auto& e = lb.entries[i];
        json x;
        x["name"] = e.name;
        x["kind"] = kind_text(e.kind);
        if (e.kind == EntryKind::submitted) x["paper_id"] = e.paper_id;
        else {
            x["registry_name"] = e.registry_name;
            if (!e.maps_to.empty()) x["reimplements"] = e.maps_to;
            x["protocol"] = e.protocol;
        }
        for (int dim : kDims) {
            const int d = dim_index(dim);
            x[fmt::format("total_{}", dim)] = has_dim(lb, dim) ? json(lb.total_d[d][i]) : json(nullptr);
            x[fmt::format("rank_{}", dim)] = has_dim(lb, dim) ? json(lb.rank_d[d][i]) : json(nullptr);
            if (e.kind == EntryKind::added)
                x[fmt::format("vs_submitted_{}", dim)] = has_dim(lb, dim) ? json(lb.vs_submitted[d][i]) : json(nullptr);
        }
        x["total"] = lb.total[i];
        x["rank"] = lb.rank[i];
        if (e.official_rank) x["official_rank"] = *e.official_rank;
        if (e.kind == EntryKind::added && both(lb)) x["solo_rank"] = lb.solo_rank[i];
        x["flags"] = e.flags;
        entries.push_back(x);
    }
    j["entries"] = entries;
    json matrix = json::object(), per_function = json::object();
    for (int dim : lb.dims) {
        const int d = dim_index(dim);
        json m = json::array();
        for (const auto& row : lb.scores[d].matrix) {
            json r = json::array();
            for (auto v : row) r.push_back(static_cast<double>(v) / 2.0);
            m.push_back(r);
        }
        matrix[std::to_string(dim)] = m;
    }
    for (std::size_t i = 0; i < lb.entries.size(); ++i) {
        json pe = json::object();
        for (int dim : lb.dims) {
            const int d = dim_index(dim);
            json pd = json::object();
            for (int f = 0; f < kFunctions; ++f)
                pd[fmt::format("F{}", f + 1)] = {{"score", lb.function_score[d][i][static_cast<std::size_t>(f)]},
                                                 {"rank", lb.function_rank[d][i][static_cast<std::size_t>(f)]}};
            pe[std::to_string(dim)] = pd;
        }
        per_function[lb.entries[i].name] = pe;
    }
    j["matrix"] = matrix;
    j["per_function"] = per_function;
    json oob = json::array(), below = json::array();
    const auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
    for (const auto& c : lb.out_of_box)
        oob.push_back({{"entry", c.entry}, {"function", c.function}, {"dim", c.dim}, {"runs_outside", c.runs_outside},
                       {"runs_relying", c.runs_relying},
                       {"mean_error", c.mean_error}, {"best_in_box_error", num(c.best_in_box_error)}});
    for (const auto& c : lb.below_in_box)
        below.push_back({{"entry", c.entry}, {"function", c.function}, {"dim", c.dim}, {"runs_below", c.runs_below},
                         {"best_final_error", c.best_submitted}, {"best_in_box_error_known", c.best_in_box_error},
                         {"found_by", c.found_by}});
    j["out_of_box"] = oob;
    j["below_in_box"] = below;
    return j;
}

std::string leaderboard_markdown(const Leaderboard& lb) {
    std::string o;
    auto out = std::back_inserter(o);
    fmt::format_to(out, "# CEC 2022 competition leaderboard\n\n");
    fmt::format_to(out, "Scoring mode: `{}`. Submitted data: `{}` (final_errors.json, the organizers' scoring input). "
                        "Dimensions: {}.\n\n",
                   to_string(lb.mode), lb.source, fmt::join(lb.dims, ", "));
    for (const auto& e : lb.entries)
        if (e.kind == EntryKind::added) fmt::format_to(out, "- `{}`: {}\n", e.name, e.protocol);
    if (lb.submitted_count() < lb.entries.size()) o += "\n";
    for (std::size_t i = 0; i < lb.footnotes.size(); ++i) fmt::format_to(out, "[{}] {}\n\n", i + 1, lb.footnotes[i]);
    // Main table.
    o += "| rank | entry | kind | paper id / registry name |";
    for (int dim : lb.dims) fmt::format_to(out, " T_{} |", dim);
    if (both(lb)) o += " final |";
    for (int dim : lb.dims) fmt::format_to(out, " rank D={} |", dim);
    o += " official rank | flags |\n|---:|---|---|---|";
    for (std::size_t k = 0; k < lb.dims.size() * 2 + (both(lb) ? 1 : 0); ++k) o += "---:|";
    o += "---:|---|\n";
    for (auto i : table_order(lb)) {
        const auto& e = lb.entries[i];
        fmt::format_to(out, "| {} | {} | {} | {} |", lb.rank[i], e.kind == EntryKind::added ? fmt::format("**{}**", e.name) : e.name,
                       kind_text(e.kind), id_text(e));
        for (int dim : lb.dims) fmt::format_to(out, " {} |", pts(lb.total_d[dim_index(dim)][i]));
        if (both(lb)) fmt::format_to(out, " {} |", pts(lb.total[i]));
        for (int dim : lb.dims) fmt::format_to(out, " {} |", lb.rank_d[dim_index(dim)][i]);
        fmt::format_to(out, " {} | {} |\n", e.official_rank ? std::to_string(*e.official_rank) : "", flag_summary(lb, e));
    }
    // Per new entry.
    for (std::size_t x = 0; x < lb.entries.size(); ++x) {
        const auto& e = lb.entries[x];
        if (e.kind != EntryKind::added) continue;
        fmt::format_to(out, "\n## {}\n\n", e.name);
        for (int dim : lb.dims)
            fmt::format_to(out, "V_{} (against the {} submitted entries, max {}) = {}. ", dim, lb.submitted_count(),
                           lb.submitted_count() * 10800, pts(lb.vs_submitted[dim_index(dim)][x]));
        if (both(lb))
            fmt::format_to(out, "V_10 + V_20 = {}. Solo placement (the {} submitted entries and {} alone): **{}**.",
                           pts(lb.vs_submitted[0][x] + lb.vs_submitted[1][x]), lb.submitted_count(), e.name,
                           lb.solo_rank[x]);
        o += "\n\n| submitted entry |";
        for (int dim : lb.dims) fmt::format_to(out, " S_{}(X, B) | S_{}(B, X) |", dim, dim);
        o += " W/T/L (cells) |\n|---|";
        for (std::size_t k = 0; k < lb.dims.size() * 2; ++k) o += "---:|";
        o += "---|\n";
        for (std::size_t b = 0; b < lb.entries.size(); ++b) {
            if (lb.entries[b].kind != EntryKind::submitted) continue;
            fmt::format_to(out, "| {} |", lb.entries[b].name);
            for (int dim : lb.dims) {
                const auto& m = lb.scores[dim_index(dim)].matrix;
                fmt::format_to(out, " {} | {} |", pts(static_cast<double>(m[x][b]) / 2.0), pts(static_cast<double>(m[b][x]) / 2.0));
            }
            const auto r = wtl(lb, x, b);
            fmt::format_to(out, " {}/{}/{} |\n", r.w, r.t, r.l);
        }
        fmt::format_to(out, "\nPer function (score = sum over the other {} entries of S_F, max {}; rank among all {}; "
                            "mean of the thresholded final errors and successes = runs with final error 0):\n\n",
                       lb.entries.size() - 1, (lb.entries.size() - 1) * 900, lb.entries.size());
        o += "| F | D | score | rank | mean error | successes | best submitted | its mean error | its successes |\n"
             "|---|---:|---:|---:|---:|---:|---|---:|---:|\n";
        for (int dim : lb.dims) {
            const int d = dim_index(dim);
            for (int f = 0; f < kFunctions; ++f) {
                const auto fu = static_cast<std::size_t>(f);
                std::size_t best = lb.entries.size();
                for (std::size_t b = 0; b < lb.entries.size(); ++b)
                    if (lb.entries[b].kind == EntryKind::submitted &&
                        (best == lb.entries.size() || lb.function_score[d][b][fu] > lb.function_score[d][best][fu]))
                        best = b;
                const auto& c = e.cells[static_cast<std::size_t>(d)][fu];
                fmt::format_to(out, "| F{} | {} | {} | {} | {} | {} |", f + 1, dim, pts(lb.function_score[d][x][fu]),
                               lb.function_rank[d][x][fu], g(mean_of(c.error)), successes(c.error));
                if (best < lb.entries.size()) {
                    const auto& cb = lb.entries[best].cells[static_cast<std::size_t>(d)][fu];
                    fmt::format_to(out, " {} | {} | {} |\n", lb.entries[best].name, g(mean_of(cb.error)), successes(cb.error));
                } else {
                    o += " | | |\n";
                }
            }
        }
        if (e.best_outside_box) {
            std::string rows;
            for (const auto& c : lb.out_of_box)
                if (c.entry == e.name)
                    rows += fmt::format("| F{} | {} | {} | {} | {} | {} |\n", c.function, c.dim, c.runs_outside,
                                        c.runs_relying, g(c.mean_error), g(c.best_in_box_error));
            if (rows.empty()) o += "\nEvery run's final best point lies inside [-100, 100]^D.\n";
            else
                o += "\nCells with final best points outside [-100, 100]^D (runs outside; of those, runs that rely on "
                     "them: their best in-box point is worse than their final error, at the files' digits; flagged "
                     "when any run relies). The scored mean error beside the best error of the in-box points over "
                     "the 30 runs:\n\n"
                     "| F | D | runs outside | runs relying | mean error (scored) | best in-box error |\n"
                     "|---|---:|---:|---:|---:|---:|\n" +
                     rows;
        } else {
            o += "\nWhether the best points lie inside the box: not recorded in this entry's run log.\n";
        }
    }
    if (!lb.below_in_box.empty()) {
        o += "\n## Submitted cells below the best in-box error we know\n\n"
             "Final errors of submitted entries below the best error any of our entries found among the evaluated "
             "points inside [-100, 100]^D (compared at the submitted value's printed digits): such a value needs points "
             "outside the box, or an in-box region none of our runs reached. In-box values known from: " +
             known_from(lb) + ".\n\n"
             "| entry | F | D | runs below | its best final error | best in-box error we know | found by |\n"
             "|---|---|---:|---:|---:|---:|---|\n";
        for (const auto& c : lb.below_in_box)
            fmt::format_to(out, "| {} | F{} | {} | {} | {} | {:.8g} | {} |\n", c.entry, c.function, c.dim, c.runs_below,
                           g(c.best_submitted), c.best_in_box_error, c.found_by);
    }
    o += "\nThe full score matrices (row beats column) are in";
    for (int dim : lb.dims) fmt::format_to(out, " `matrix_{}.csv`", dim);
    o += ".\n";
    return o;
}

std::string leaderboard_csv(const Leaderboard& lb) {
    std::string o = "rank,entry,kind,id";
    for (int dim : lb.dims) o += fmt::format(",total_{}", dim);
    o += ",total";
    for (int dim : lb.dims) o += fmt::format(",rank_{}", dim);
    o += ",official_rank";
    for (int dim : lb.dims) o += fmt::format(",vs_submitted_{}", dim);
    o += ",solo_rank\n";
    for (auto i : table_order(lb)) {
        const auto& e = lb.entries[i];
        o += fmt::format("{},{},{},{}", lb.rank[i], e.name, kind_text(e.kind),
                         e.kind == EntryKind::submitted ? e.paper_id : e.registry_name);
        for (int dim : lb.dims) o += fmt::format(",{}", pts(lb.total_d[dim_index(dim)][i]));
        o += fmt::format(",{}", pts(lb.total[i]));
        for (int dim : lb.dims) o += fmt::format(",{}", lb.rank_d[dim_index(dim)][i]);
        o += fmt::format(",{}", e.official_rank ? std::to_string(*e.official_rank) : "");
        for (int dim : lb.dims) o += fmt::format(",{}", pts(lb.vs_submitted[dim_index(dim)][i]));
        o += fmt::format(",{}\n", e.kind == EntryKind::added && both(lb) ? std::to_string(lb.solo_rank[i]) : "");
    }
    return o;
}

std::string leaderboard_tex(const Leaderboard& lb) {
    const auto esc = [](const std::string& s) {
        std::string r;
        for (char c : s) {
            if (c == '_' || c == '&' || c == '%' || c == '#') r += '\\';
            r += c;
        }
        return r;
    };
    std::string o = "% CEC 2022 competition leaderboard, scoring " + std::string(to_string(lb.mode)) + "\n";
    o += "\\begin{tabular}{rll" + std::string(lb.dims.size() + (both(lb) ? 1 : 0), 'r') + "}\n\\hline\n";
    o += "Rank & Entry & Kind";
    for (int dim : lb.dims) o += fmt::format(" & $T_{{{}}}$", dim);
    if (both(lb)) o += " & Final";
    o += " \\\\\n\\hline\n";
    for (auto i : table_order(lb)) {
        const auto& e = lb.entries[i];
        o += fmt::format("{} & {} & {}", lb.rank[i], e.kind == EntryKind::added ? fmt::format("\\textbf{{{}}}", esc(e.name)) : esc(e.name),
                         kind_text(e.kind));
        for (int dim : lb.dims) fmt::format_to(std::back_inserter(o), " & {}", pts(lb.total_d[dim_index(dim)][i]));
        if (both(lb)) fmt::format_to(std::back_inserter(o), " & {}", pts(lb.total[i]));
        o += " \\\\\n";
    }
    o += "\\hline\n\\end{tabular}\n";
    return o;
}

std::string matrix_csv(const Leaderboard& lb, int dim) {
    const int d = dim_index(dim);
    std::string o = "row beats column";
    for (const auto& e : lb.entries) fmt::format_to(std::back_inserter(o), ",{}", e.name);
    o += ",Total\n";
    for (std::size_t a = 0; a < lb.entries.size(); ++a) {
        o += lb.entries[a].name;
        for (auto v : lb.scores[d].matrix[a]) fmt::format_to(std::back_inserter(o), ",{}", pts(static_cast<double>(v) / 2.0));
        fmt::format_to(std::back_inserter(o), ",{}\n", pts(lb.total_d[d][a]));
    }
    return o;
}

std::vector<std::filesystem::path> write_leaderboard(const Leaderboard& lb, const std::filesystem::path& dir) {
    using analysis::write_file_atomic;
    std::vector<std::filesystem::path> files;
    const auto put = [&](const std::string& name, const std::string& text) {
        write_file_atomic(dir / name, text);
        files.push_back(dir / name);
    };
    put("leaderboard.json", leaderboard_json(lb).dump(1) + "\n");
    put("leaderboard.md", leaderboard_markdown(lb));
    put("leaderboard.csv", leaderboard_csv(lb));
    put("leaderboard.tex", leaderboard_tex(lb));
    for (int dim : lb.dims) put(fmt::format("matrix_{}.csv", dim), matrix_csv(lb, dim));
    return files;
}

}  // namespace mh::competition
