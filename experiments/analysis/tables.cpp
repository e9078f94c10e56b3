// Result tables (see tables.hpp).
#include "experiments/analysis/tables.hpp"

#include <algorithm>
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

std::string html_arrow(const std::string& a) {
    if (a == "up") return "&uarr;";
    if (a == "down") return "&darr;";
    if (a == "same") return "&asymp;";
    return "";
}

std::string latex_arrow(const std::string& a) {
    if (a == "up") return "$\\uparrow$";
    if (a == "down") return "$\\downarrow$";
    if (a == "same") return "$\\approx$";
    return "";
}

}  // namespace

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

namespace {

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
    std::string s = fmt::format("The {} of the final {}, D = {}", statistic_name(t.statistic),
                                t.errors ? "error" : "best value (no known optimum)", t.dim);
    if (t.runs > 0) s += fmt::format(", {} runs", t.runs);
    if (t.max_fes > 0) s += fmt::format(", {:g} evaluations", t.max_fes);
    if (t.population > 0) s += fmt::format(", population {}", t.population);
    if (!t.seed.empty()) s += fmt::format(", study seed {}", t.seed);
    std::vector<std::string> own;
    for (const auto& [label, fes] : t.own_max_fes) own.push_back(fmt::format("{}: {:g} evaluations", label, fes));
    for (const auto& [label, n] : t.own_population) own.push_back(fmt::format("{}: population {}", label, n));
    for (std::size_t k = 0; k < own.size(); ++k) s += (k == 0 ? " (" : "; ") + own[k];
    if (!own.empty()) s += ")";
    return s;
}

std::string legend(const TableModel& t) {
    std::string s = "Best three per problem: 1st bold, 2nd italic, 3rd underlined. ";
    if (t.statistic == TableStatistic::mean)
        s += fmt::format("Arrows against {}: up = significantly lower {}, down = significantly higher, "
                         "approx = no significant difference (two-sided Wilcoxon rank-sum test, alpha = {}); "
                         "+/=/- counts these per algorithm.",
                         t.baseline, t.errors ? "errors" : "best values", t.alpha);
    else
        s += fmt::format("Arrows against {}: up = smaller standard deviation, down = larger, approx = equal.", t.baseline);
    bool outside = false;
    for (const auto& row : t.cells)
        for (const auto& c : row) outside = outside || c.outside > 0;
    if (outside)
        s += " Dagger: the final best of at least one run lies outside the search box (results CSV: "
             "runs_best_outside, in_box_mean).";
    return s;
}

std::string friedman_line(const TableModel& t, bool latex) {
    if (!t.friedman) return "";
    const FriedmanEntry& f = *t.friedman;
    if (!f.result) return fmt::format("Friedman test not computed: {}.", f.note);
    const auto& r = *f.result;
    const std::string chi = latex ? "$\\chi^2$" : "χ²";
    std::string s = fmt::format("Friedman test over {} problems and {} algorithms (mean {}): {} = {:.4f} (df {}), p = {:.3e}",
                                f.problems.size(), f.algorithms.size(), t.errors ? "errors" : "best values", chi, r.chi2, r.df, r.p);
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

std::string runs_csv(const Report& report) {
    std::string s = "algorithm,problem,dim,run,seed,best,error,evaluations\n";
    for (const auto& r : report.results)
        for (const auto& run : r.runs)
            s += fmt::format("{},{},{},{},{},{},{},{:.0f}\n", csv_field(r.algorithm), csv_field(r.problem), r.dim, run.run,
                             run.seed, csv_number(run.best_value), csv_number(run.error), run.fes);
    return s;
}

std::string format_value(double v, int digits) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{:.{}e}", v, std::max(digits, 1) - 1);
}

std::string latex_number(double v, int digits) {
    if (std::isnan(v)) return "--";
    if (std::isinf(v)) return v > 0 ? "$\\infty$" : "$-\\infty$";
    if (v == 0) return "$0$";
    const std::string e = format_value(v, digits);  // d.ddde+XX
    const auto pos = e.find('e');
    const int exponent = std::stoi(e.substr(pos + 1));
    const std::string mantissa = e.substr(0, pos);
    if (exponent == 0) return "$" + mantissa + "$";
    return fmt::format("${}\\times10^{{{}}}$", mantissa, exponent);
}

int digits_to_distinguish(std::span<const double> values, int min_digits, int max_digits) {
    for (int d = min_digits; d < max_digits; ++d) {
        bool ok = true;
        for (std::size_t i = 0; ok && i < values.size(); ++i)
            for (std::size_t j = i + 1; ok && j < values.size(); ++j)
                if (values[i] != values[j] && !std::isnan(values[i]) && !std::isnan(values[j]) &&
                    format_value(values[i], d) == format_value(values[j], d))
                    ok = false;
        if (ok) return d;
    }
    return max_digits;
}

std::string place_name(int place) {
    switch (place) {
        case 1: return "1st";
        case 2: return "2nd";
        case 3: return "3rd";
        default: return "";
    }
}

TableModel build_table(const Report& report, const StudyStatistics& st, int dim, TableStatistic which, int digits) {
    TableModel t;
    t.statistic = which;
    t.dim = dim;
    t.runs = report.study.runs;
    t.max_fes = report.study.max_fes;
    for (const auto& [label, fes] : report.study.own_max_fes) t.own_max_fes.emplace_back(label, fes);
    t.population = report.study.population;
    t.own_population = report.study.own_population;
    t.seed = report.study.seed;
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
                c.outside = r->runs_best_outside.value_or(0);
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
    t.errors = std::any_of(report.results.begin(), report.results.end(),
                           [&](const ResultRecord& r) { return r.dim == dim && r.optimum.has_value(); });
    for (std::size_t j = 0; j < t.problems.size(); ++j) {
        std::vector<double> column;
        for (const auto& row : t.cells)
            if (row[j].present) column.push_back(row[j].value);
        t.digits.push_back(digits > 0 ? digits : digits_to_distinguish(column));
    }

    if (which == TableStatistic::mean) {
        for (const auto& alg : t.algorithms) {
            const SignCounts* c = st.counts_for(alg, dim);
            t.sign_counts.push_back(c ? fmt::format("{}/{}/{}", c->better, c->equal, c->worse) : "");
        }
        if (const FriedmanEntry* f = st.friedman_at(dim)) t.friedman = *f;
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

namespace {

// A table as text cells in either orientation, before Markdown or LaTeX markup.
struct Grid {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> body, footer;  // footer: the +/=/- and mean-rank rows (transposed)
};

struct Markup {
    std::string (*text)(const std::string&);
    std::string (*number)(double, int);
    std::string (*arrow)(const std::string&);
    std::string first_open, first_close, second_open, second_close, third_open, third_close;
    std::string missing, counts_label;
    std::string dagger;  // a cell whose runs' final best lies outside the box
};

std::string marked(const TableCell& c, int digits, const Markup& m) {
    if (!c.present) return m.missing;
    std::string v = m.number(c.value, digits);
    if (c.place == 1) v = m.first_open + v + m.first_close;
    else if (c.place == 2) v = m.second_open + v + m.second_close;
    else if (c.place == 3) v = m.third_open + v + m.third_close;
    return v + m.arrow(c.arrow) + (c.outside > 0 ? m.dagger : "");
}

Grid make_grid(const TableModel& t, bool transposed, const Markup& m) {
    const bool extra = t.statistic == TableStatistic::mean;
    const bool ranks = !t.mean_ranks.empty();
    const auto alg_name = [&](std::size_t i) {
        return m.text(t.algorithms[i]) + (t.algorithms[i] == t.baseline ? " (baseline)" : "");
    };
    const auto counts = [&](std::size_t i) { return t.sign_counts[i].empty() ? m.missing : t.sign_counts[i]; };
    const auto rank = [&](std::size_t i) {
        return std::isnan(t.mean_ranks[i]) ? m.missing : fmt::format("{:.2f}", t.mean_ranks[i]);
    };
    Grid g;
    if (!transposed) {
        g.header.push_back("Algorithm");
        for (const auto& p : t.problems) g.header.push_back(m.text(p));
        if (extra) g.header.push_back(m.counts_label);
        if (ranks) g.header.push_back("Mean rank");
        for (std::size_t i = 0; i < t.algorithms.size(); ++i) {
            std::vector<std::string> row{alg_name(i)};
            for (std::size_t j = 0; j < t.problems.size(); ++j) row.push_back(marked(t.cells[i][j], t.digits[j], m));
            if (extra) row.push_back(counts(i));
            if (ranks) row.push_back(rank(i));
            g.body.push_back(std::move(row));
        }
        return g;
    }
    g.header.push_back("Problem");
    for (std::size_t i = 0; i < t.algorithms.size(); ++i) g.header.push_back(alg_name(i));
    for (std::size_t j = 0; j < t.problems.size(); ++j) {
        std::vector<std::string> row{m.text(t.problems[j])};
        for (std::size_t i = 0; i < t.algorithms.size(); ++i) row.push_back(marked(t.cells[i][j], t.digits[j], m));
        g.body.push_back(std::move(row));
    }
    if (extra) {
        std::vector<std::string> row{m.counts_label};
        for (std::size_t i = 0; i < t.algorithms.size(); ++i) row.push_back(counts(i));
        g.footer.push_back(std::move(row));
    }
    if (ranks) {
        std::vector<std::string> row{"Mean rank"};
        for (std::size_t i = 0; i < t.algorithms.size(); ++i) row.push_back(rank(i));
        g.footer.push_back(std::move(row));
    }
    return g;
}

}  // namespace

std::string to_markdown(const TableModel& t, bool transposed) {
    const Markup m{markdown_text, format_value, markdown_arrow, "**", "**", "_", "_", "<ins>", "</ins>", "—", "+/=/-", "†"};
    const Grid g = make_grid(t, transposed, m);
    const auto line = [](const std::vector<std::string>& cells) {
        std::string s = "|";
        for (const auto& c : cells) s += " " + c + " |";
        return s + "\n";
    };
    std::string s = fmt::format("**{}.**\n\n", caption(t)) + line(g.header) + "|:---|";
    for (std::size_t j = 1; j < g.header.size(); ++j) s += "---:|";
    s += "\n";
    for (const auto& row : g.body) s += line(row);
    for (const auto& row : g.footer) s += line(row);
    s += "\n" + legend(t) + "\n";
    if (const std::string f = friedman_line(t, false); !f.empty()) s += "\n" + f + "\n";
    return s;
}

std::string html_text(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string to_html(const TableModel& t, bool transposed) {
    const Markup m{html_text, format_value, html_arrow, "<b>", "</b>", "<i>", "</i>", "<u>", "</u>", "&mdash;", "+/=/&minus;",
                   "&dagger;"};
    const Grid g = make_grid(t, transposed, m);
    const auto line = [](const std::vector<std::string>& cells, const char* tag) {
        std::string s = "<tr>";
        for (const auto& c : cells) s += fmt::format("<{}>{}</{}>", tag, c, tag);
        return s + "</tr>\n";
    };
    std::string s = fmt::format("<table>\n<caption>{}.</caption>\n<thead>", html_text(caption(t)));
    s += line(g.header, "th") + "</thead>\n<tbody>\n";
    for (const auto& row : g.body) s += line(row, "td");
    for (const auto& row : g.footer) s += line(row, "td");
    s += "</tbody>\n</table>\n<p class=\"legend\">" + html_text(legend(t)) + "</p>\n";
    if (const std::string f = friedman_line(t, false); !f.empty()) s += "<p class=\"legend\">" + html_text(f) + "</p>\n";
    return s;
}

std::string to_latex(const TableModel& t, bool transposed, const std::string& label) {
    const Markup m{latex_text, latex_number, latex_arrow, "\\textbf{", "}", "\\textit{", "}", "\\underline{", "}", "--", "$+/=/-$",
                   "$^\\dagger$"};
    const Grid g = make_grid(t, transposed, m);
    const auto line = [](const std::vector<std::string>& cells) {
        std::string s;
        for (std::size_t j = 0; j < cells.size(); ++j) s += (j ? " & " : "") + cells[j];
        return s + " \\\\\n";
    };
    const std::string name =
        label.empty() ? fmt::format("tab:{}-D{}", t.statistic == TableStatistic::mean ? "mean" : "std", t.dim) : label;
    std::string s = "% Generated by mhbench report. Needs \\usepackage{booktabs}.\n";
    s += "\\begin{table}[htbp]\n\\centering\n\\scriptsize\n";
    s += fmt::format("\\caption{{{}. {}}}\n\\label{{{}}}\n", latex_text(caption(t)), latex_text(legend(t)), name);
    s += "\\begin{tabular}{l" + std::string(g.header.size() - 1, 'r') + "}\n\\toprule\n";
    s += line(g.header) + "\\midrule\n";
    for (const auto& row : g.body) s += line(row);
    if (!g.footer.empty()) {
        s += "\\midrule\n";
        for (const auto& row : g.footer) s += line(row);
    }
    if (const std::string f = friedman_line(t, true); !f.empty())
        s += fmt::format("\\midrule\n\\multicolumn{{{}}}{{l}}{{{}}} \\\\\n", g.header.size(), f);
    s += "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    return s;
}

std::string results_csv(const Report& report, const StudyStatistics& st, int dim) {
    const TableModel mean = build_table(report, st, dim, TableStatistic::mean);
    const TableModel sd = build_table(report, st, dim, TableStatistic::std);
    std::string s = "algorithm,problem,dim,n,mean,std,median,mean_place,std_place,baseline,wilcoxon_p,wilcoxon_sign,"
                    "runs_best_outside,in_box_mean\n";
    for (std::size_t i = 0; i < mean.algorithms.size(); ++i) {
        for (std::size_t j = 0; j < mean.problems.size(); ++j) {
            const ResultRecord* r = report.find(mean.algorithms[i], mean.problems[j], dim);
            if (r == nullptr) continue;
            const WilcoxonCell* w = st.find(mean.algorithms[i], mean.problems[j], dim);
            s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(r->algorithm), csv_field(r->problem), dim,
                             r->summary.n, csv_number(r->summary.mean), csv_number(r->summary.std),
                             csv_number(r->summary.median), place_name(mean.cells[i][j].place),
                             place_name(sd.cells[i][j].place), csv_field(st.baseline), w ? csv_number(w->test.p) : "",
                             w ? std::string(stats::sign_symbol(w->sign)) : "",
                             r->runs_best_outside ? std::to_string(*r->runs_best_outside) : "",
                             r->runs_best_outside && !std::isnan(r->in_box_mean) ? csv_number(r->in_box_mean) : "");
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
