// Result tables (see tables.hpp).
#include "experiments/tables.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace mh::analysis {
namespace {

const char* statistic_name(TableStatistic s) { return s == TableStatistic::mean ? "mean" : "standard deviation"; }

std::string arrow_for_sign(stats::Sign s) {
    switch (s) {
        case stats::Sign::better: return "up";
        case stats::Sign::worse: return "down";
        case stats::Sign::equal: return "same";
    }
    return "";
}

std::string markdown_arrow(const std::string& a) {
    if (a == "up") return "↑";
    if (a == "down") return "↓";
    if (a == "same") return "≈";
    return "";
}

std::string latex_arrow(const std::string& a) {
    if (a == "up") return "$\\uparrow$";
    if (a == "down") return "$\\downarrow$";
    if (a == "same") return "$\\approx$";
    return "";
}

// Markdown text in a table cell: escape the characters that end or format a cell.
std::string markdown_text(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|' || c == '*' || c == '_' || c == '\\' || c == '<' || c == '`') out += '\\';
        out += c;
    }
    return out;
}

std::string latex_text(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '_': case '&': case '%': case '#': case '$': case '{': case '}': out += '\\'; out += c; break;
            case '~': out += "\\textasciitilde{}"; break;
            case '^': out += "\\textasciicircum{}"; break;
            case '\\': out += "\\textbackslash{}"; break;
            default: out += c;
        }
    }
    return out;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string csv_number(double v) { return fmt::format("{:.17g}", v); }

// Competition ranking ("1224") of the present values, lowest first.
void assign_places(std::vector<std::vector<TableCell>>& cells, std::size_t column) {
    for (auto& row : cells) {
        TableCell& c = row[column];
        if (!c.present) continue;
        int smaller = 0;
        for (const auto& other : cells)
            if (other[column].present && other[column].value < c.value) ++smaller;
        c.place = smaller + 1;
    }
}

std::string caption(const TableModel& t) {
    std::string s = fmt::format("The {} of the final error, D = {}", statistic_name(t.statistic), t.dim);
    if (t.runs > 0) s += fmt::format(", {} runs", t.runs);
    if (t.max_fes > 0) s += fmt::format(", {} evaluations", t.max_fes);
    return s;
}

std::string legend(const TableModel& t) {
    std::string s = "Best three per column: 1st bold, 2nd italic, 3rd underlined. ";
    if (t.statistic == TableStatistic::mean)
        s += fmt::format("Arrows against {}: up = significantly lower errors, down = significantly higher, "
                         "approx = no significant difference (two-sided Wilcoxon rank-sum test, alpha = {}); "
                         "+/=/- counts these per algorithm.",
                         t.baseline, t.alpha);
    else
        s += fmt::format("Arrows against {}: up = smaller standard deviation, down = larger, approx = equal.", t.baseline);
    return s;
}

std::string friedman_line(const TableModel& t, bool latex) {
    if (t.friedman == nullptr) return "";
    const FriedmanEntry& f = *t.friedman;
    if (!f.result) return fmt::format("Friedman test not computed: {}.", f.note);
    const auto& r = *f.result;
    const std::string chi = latex ? "$\\chi^2$" : "χ²";
    std::string s = fmt::format("Friedman test over {} problems and {} algorithms (mean errors): {} = {:.4f} (df {}), p = {:.3e}",
                                f.problems.size(), f.algorithms.size(), chi, r.chi2, r.df, r.p);
    if (std::isfinite(r.f))
        s += fmt::format("; Iman-Davenport F = {:.4f} (df {}, {}), p = {:.3e}", r.f, r.f_df1, r.f_df2, r.f_p);
    else
        s += "; Iman-Davenport F infinite (every problem ranks the algorithms alike), p = 0";
    if (!f.note.empty()) s += fmt::format(" ({})", f.note);
    return s + ".";
}

}  // namespace

std::string format_value(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{:.3e}", v);
}

std::string place_name(int place) {
    switch (place) {
        case 1: return "1st";
        case 2: return "2nd";
        case 3: return "3rd";
        default: return "";
    }
}

TableModel build_table(const Report& report, const StudyStatistics& st, int dim, TableStatistic which) {
    TableModel t;
    t.statistic = which;
    t.dim = dim;
    t.runs = report.study.runs;
    t.max_fes = report.study.max_fes;
    t.baseline = st.baseline;
    t.alpha = st.alpha;
    t.problems = report.problems_at(dim);
    if (t.problems.empty()) throw std::invalid_argument(fmt::format("{}: no results at D = {}", report.source, dim));
    for (const auto& alg : report.study.algorithms)
        for (const auto& p : t.problems)
            if (report.find(alg, p, dim) != nullptr) {
                t.algorithms.push_back(alg);
                break;
            }

    for (const auto& alg : t.algorithms) {
        std::vector<TableCell> row;
        for (const auto& p : t.problems) {
            TableCell c;
            if (const ResultRecord* r = report.find(alg, p, dim)) {
                c.present = true;
                c.value = which == TableStatistic::mean ? r->summary.mean : r->summary.std;
                if (alg != st.baseline) {
                    if (which == TableStatistic::mean) {
                        if (const WilcoxonCell* w = st.find(alg, p, dim)) c.arrow = arrow_for_sign(w->sign);
                    } else if (const ResultRecord* b = report.find(st.baseline, p, dim)) {
                        c.arrow = c.value < b->summary.std ? "up" : c.value > b->summary.std ? "down" : "same";
                    }
                }
            }
            row.push_back(c);
        }
        t.cells.push_back(std::move(row));
    }
    for (std::size_t j = 0; j < t.problems.size(); ++j) assign_places(t.cells, j);

    if (which == TableStatistic::mean) {
        for (const auto& alg : t.algorithms) {
            const SignCounts* c = st.counts_for(alg, dim);
            t.sign_counts.push_back(c ? fmt::format("{}/{}/{}", c->better, c->equal, c->worse) : "");
        }
        t.friedman = st.friedman_at(dim);
        if (t.friedman && t.friedman->result) {
            for (const auto& alg : t.algorithms) {
                double rank = std::nan("");
                for (std::size_t i = 0; i < t.friedman->algorithms.size(); ++i)
                    if (t.friedman->algorithms[i] == alg) rank = t.friedman->result->mean_ranks[i];
                t.mean_ranks.push_back(rank);
            }
        }
    }
    return t;
}

std::string to_markdown(const TableModel& t) {
    const bool extra = t.statistic == TableStatistic::mean;
    const bool ranks = !t.mean_ranks.empty();
    std::string s = fmt::format("**{}.**\n\n| Algorithm |", caption(t));
    for (const auto& p : t.problems) s += fmt::format(" {} |", markdown_text(p));
    if (extra) s += " +/=/- |";
    if (ranks) s += " Mean rank |";
    s += "\n|:---|";
    for (std::size_t j = 0; j < t.problems.size(); ++j) s += "---:|";
    if (extra) s += ":---:|";
    if (ranks) s += "---:|";
    s += "\n";
    for (std::size_t i = 0; i < t.algorithms.size(); ++i) {
        const bool is_baseline = t.algorithms[i] == t.baseline;
        s += fmt::format("| {}{} |", markdown_text(t.algorithms[i]), is_baseline ? " (baseline)" : "");
        for (const auto& c : t.cells[i]) {
            if (!c.present) {
                s += " — |";
                continue;
            }
            std::string v = format_value(c.value);
            if (c.place == 1) v = "**" + v + "**";
            else if (c.place == 2) v = "_" + v + "_";
            else if (c.place == 3) v = "<ins>" + v + "</ins>";
            s += fmt::format(" {}{} |", v, markdown_arrow(c.arrow));
        }
        if (extra) s += fmt::format(" {} |", t.sign_counts[i].empty() ? "—" : t.sign_counts[i]);
        if (ranks) s += std::isnan(t.mean_ranks[i]) ? " — |" : fmt::format(" {:.2f} |", t.mean_ranks[i]);
        s += "\n";
    }
    s += "\n" + legend(t) + "\n";
    if (const std::string f = friedman_line(t, false); !f.empty()) s += "\n" + f + "\n";
    return s;
}

std::string to_latex(const TableModel& t) {
    const bool extra = t.statistic == TableStatistic::mean;
    const bool ranks = !t.mean_ranks.empty();
    const std::size_t columns = 1 + t.problems.size() + (extra ? 1 : 0) + (ranks ? 1 : 0);
    std::string s = "% Generated by mhbench report. Needs no package beyond LaTeX itself.\n";
    s += "\\begin{table}[htbp]\n\\centering\n\\scriptsize\n";
    s += fmt::format("\\caption{{{}. {}}}\n", latex_text(caption(t)), latex_text(legend(t)));
    s += "\\begin{tabular}{l" + std::string(t.problems.size(), 'r') + (extra ? "c" : "") + (ranks ? "r" : "") + "}\n\\hline\n";
    s += "Algorithm";
    for (const auto& p : t.problems) s += " & " + latex_text(p);
    if (extra) s += " & $+/=/-$";
    if (ranks) s += " & Mean rank";
    s += " \\\\\n\\hline\n";
    for (std::size_t i = 0; i < t.algorithms.size(); ++i) {
        s += latex_text(t.algorithms[i]);
        if (t.algorithms[i] == t.baseline) s += " (baseline)";
        for (const auto& c : t.cells[i]) {
            if (!c.present) {
                s += " & --";
                continue;
            }
            std::string v = format_value(c.value);
            if (c.place == 1) v = "\\textbf{" + v + "}";
            else if (c.place == 2) v = "\\textit{" + v + "}";
            else if (c.place == 3) v = "\\underline{" + v + "}";
            s += " & " + v + latex_arrow(c.arrow);
        }
        if (extra) s += " & " + (t.sign_counts[i].empty() ? std::string("--") : t.sign_counts[i]);
        if (ranks) s += std::isnan(t.mean_ranks[i]) ? std::string(" & --") : fmt::format(" & {:.2f}", t.mean_ranks[i]);
        s += " \\\\\n";
    }
    s += "\\hline\n";
    if (const std::string f = friedman_line(t, true); !f.empty())
        s += fmt::format("\\multicolumn{{{}}}{{l}}{{{}}} \\\\\n\\hline\n", columns, f);
    s += "\\end{tabular}\n\\end{table}\n";
    return s;
}

std::string results_csv(const Report& report, const StudyStatistics& st, int dim) {
    const TableModel mean = build_table(report, st, dim, TableStatistic::mean);
    const TableModel sd = build_table(report, st, dim, TableStatistic::std);
    std::string s = "algorithm,problem,dim,n,mean,std,median,mean_place,std_place,baseline,wilcoxon_p,wilcoxon_sign\n";
    for (std::size_t i = 0; i < mean.algorithms.size(); ++i) {
        for (std::size_t j = 0; j < mean.problems.size(); ++j) {
            const ResultRecord* r = report.find(mean.algorithms[i], mean.problems[j], dim);
            if (r == nullptr) continue;
            const WilcoxonCell* w = st.find(mean.algorithms[i], mean.problems[j], dim);
            s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(r->algorithm), csv_field(r->problem), dim,
                             r->summary.n, csv_number(r->summary.mean), csv_number(r->summary.std),
                             csv_number(r->summary.median), place_name(mean.cells[i][j].place),
                             place_name(sd.cells[i][j].place), csv_field(st.baseline), w ? csv_number(w->test.p) : "",
                             w ? std::string(stats::sign_symbol(w->sign)) : "");
        }
    }
    return s;
}

std::string ranks_csv(const StudyStatistics& st, const Report& report, int dim) {
    const TableModel mean = build_table(report, st, dim, TableStatistic::mean);
    std::string s = "algorithm,dim,better,equal,worse,mean_rank,friedman_chi2,friedman_df,friedman_p,iman_davenport_f,iman_davenport_p\n";
    for (std::size_t i = 0; i < mean.algorithms.size(); ++i) {
        const SignCounts* c = st.counts_for(mean.algorithms[i], dim);
        const bool ranked = !mean.mean_ranks.empty() && !std::isnan(mean.mean_ranks[i]);
        const auto* f = mean.friedman && mean.friedman->result ? &*mean.friedman->result : nullptr;
        s += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(mean.algorithms[i]), dim,
                         c ? std::to_string(c->better) : "", c ? std::to_string(c->equal) : "",
                         c ? std::to_string(c->worse) : "", ranked ? csv_number(mean.mean_ranks[i]) : "",
                         f ? csv_number(f->chi2) : "", f ? csv_number(f->df) : "", f ? csv_number(f->p) : "",
                         f ? (std::isfinite(f->f) ? csv_number(f->f) : "inf") : "", f ? csv_number(f->f_p) : "");
    }
    return s;
}

}  // namespace mh::analysis
