#include "experiments/analysis/html_report.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/analysis/tables.hpp"
#include "experiments/io/json_input.hpp"
#include "experiments/io/output_files.hpp"

namespace mh::analysis {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// An SVG file as an element to inline: without its XML prolog and doctype.
std::string inline_svg(const fs::path& f) {
    std::string s = read_file(f);
    const auto start = s.find("<svg");
    return start == std::string::npos ? std::string() : s.substr(start);
}

std::vector<fs::path> files(const fs::path& dir, const std::string& ext) {
    std::vector<fs::path> out;
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() == ext && e.path().filename().string()[0] != '.')
            out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1200px; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; margin-top: 2em; } h3 { margin-top: 1.5em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.85em; }
caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 0.4em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: right; }
th:first-child, td:first-child { text-align: left; }
thead th { background: #f2f2f2; }
.legend { font-size: 0.85em; color: #555; max-width: 60em; }
.settings td, .settings th { text-align: left; vertical-align: top; }
figure { margin: 1em 0; max-width: 900px; }
figure svg, figure img { display: block; width: 100%; height: auto; }
figcaption { font-size: 0.8em; color: #555; }
pre { background: #f7f7f7; padding: 0.8em; overflow-x: auto; font-size: 0.8em; }
nav a { margin-right: 1em; }
)";

// Inline Markdown: `code`, **bold**, *italic* (the text already escaped).
std::string inline_markup(const std::string& text) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        const auto close = [&](const std::string& mark) { return text.find(mark, i + mark.size()); };
        if (text[i] == '`') {
            if (const auto e = close("`"); e != std::string::npos) {
                out += "<code>" + text.substr(i + 1, e - i - 1) + "</code>";
                i = e + 1;
                continue;
            }
        } else if (text.compare(i, 2, "**") == 0) {
            if (const auto e = close("**"); e != std::string::npos) {
                out += "<b>" + inline_markup(text.substr(i + 2, e - i - 2)) + "</b>";
                i = e + 2;
                continue;
            }
        } else if (text[i] == '*' && i + 1 < text.size() && text[i + 1] != ' ') {
            if (const auto e = close("*"); e != std::string::npos) {
                out += "<i>" + inline_markup(text.substr(i + 1, e - i - 1)) + "</i>";
                i = e + 1;
                continue;
            }
        }
        out += text[i++];
    }
    return out;
}

// The cells of a pipe-table line "| a | b |".
std::vector<std::string> pipe_cells(std::string line) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (!line.empty() && line.front() == '|') line.erase(0, 1);
    if (!line.empty() && line.back() == '|') line.pop_back();
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
        const std::size_t bar = line.find('|', start);
        std::string c = line.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
        const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
        cells.push_back(a == std::string::npos ? std::string() : c.substr(a, b - a + 1));
        if (bar == std::string::npos) break;
        start = bar + 1;
    }
    return cells;
}

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                           static_cast<unsigned char>(bytes[i + 2]);
        for (int k = 18; k >= 0; k -= 6) out += digits[(v >> k) & 63];
    }
    if (i < bytes.size()) {
        unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

}  // namespace

std::string html_page_start(const std::string& title) {
    return fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                       "<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n",
                       html_text(title), kStyle);
}

std::string html_figure(const fs::path& figure_dir, const std::string& stem) {
    std::string body;
    if (fs::exists(figure_dir / (stem + ".svg"))) body = inline_svg(figure_dir / (stem + ".svg"));
    else if (fs::exists(figure_dir / (stem + ".png")))
        body = fmt::format("<img alt=\"{}\" src=\"data:image/png;base64,{}\">", html_text(stem),
                           base64(read_file(figure_dir / (stem + ".png"))));
    if (body.empty()) return "";
    return "<figure>" + body + "<figcaption>" + html_text(stem) + "</figcaption></figure>\n";
}

std::string markdown_to_html(const std::string& markdown) {
    std::istringstream in(markdown);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::string h, para;
    const auto end_para = [&] {
        if (!para.empty()) h += "<p>" + inline_markup(html_text(para)) + "</p>\n";
        para.clear();
    };
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (l.empty()) {
            end_para();
        } else if (l[0] == '#') {
            end_para();
            const std::size_t level = std::min<std::size_t>(l.find_first_not_of('#'), 4);
            const std::string text = l.substr(std::min(l.size(), level + 1));
            // one level below the page's own <h2> sections
            h += fmt::format("<h{0}>{1}</h{0}>\n", std::min<std::size_t>(level + 2, 6), inline_markup(html_text(text)));
        } else if (l[0] == '|' && i + 1 < lines.size() && lines[i + 1].rfind("|-", 0) == 0) {
            end_para();
            h += "<table>\n<thead><tr>";
            for (const auto& c : pipe_cells(l)) h += "<th>" + inline_markup(html_text(c)) + "</th>";
            h += "</tr></thead>\n<tbody>\n";
            for (i += 2; i < lines.size() && !lines[i].empty() && lines[i][0] == '|'; ++i) {
                h += "<tr>";
                for (const auto& c : pipe_cells(lines[i])) h += "<td>" + inline_markup(html_text(c)) + "</td>";
                h += "</tr>\n";
            }
            h += "</tbody>\n</table>\n";
            --i;
        } else {
            para += (para.empty() ? "" : " ") + l;
        }
    }
    end_para();
    return h;
}

fs::path write_html_report(const fs::path& dir, const Report& report, const StudyStatistics& st, int digits) {
    const fs::path root = fs::is_directory(dir) ? dir : dir.parent_path();
    const nlohmann::json raw = load_json_file(root / "report.json");
    const auto& study = raw.at("study");
    std::string h = html_page_start("mhbench: " + report.study.name);
    h += fmt::format("<h1>mhbench study <code>{}</code></h1>\n", html_text(report.study.name));
    if (study.contains("description") && study["description"].is_string())
        h += "<p>" + html_text(study["description"].get<std::string>()) + "</p>\n";
    h += "<nav><a href=\"#settings\">Settings</a><a href=\"#tables\">Tables</a><a href=\"#figures\">Figures</a>"
         "<a href=\"#comparisons\">Comparisons</a></nav>\n";

    // Settings.
    h += "<h2 id=\"settings\">Settings</h2>\n<table class=\"settings\">\n";
    for (const char* k : {"runs", "max_fes", "population", "seed", "reference"})
        if (study.contains(k) && !study[k].is_null())
            h += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", k,
                             html_text(study[k].is_string() ? study[k].get<std::string>() : study[k].dump()));
    std::string algs;
    for (const auto& a : study.value("algorithms", nlohmann::json::array())) {
        std::string line = fmt::format("{} = {}", html_text(a.value("label", "")), html_text(a.value("name", "")));
        if (a.contains("params") && !a["params"].empty()) line += fmt::format(" {}", html_text(a["params"].dump()));
        for (const char* own : {"max_fes", "population"})
            if (a.contains(own)) line += fmt::format(", own {} {}", own, a[own].dump());
        algs += line + "<br>";
    }
    h += "<tr><th>algorithms</th><td>" + algs + "</td></tr>\n";
    std::string probs;
    for (const auto& p : study.value("problems", nlohmann::json::array()))
        probs += fmt::format("{} = {} D {}{}<br>", html_text(p.value("label", "")), html_text(p.value("id", "")),
                             html_text(p.value("dims", nlohmann::json::array()).dump()),
                             p.contains("bounds") && !p["bounds"].is_null() ? " box " + html_text(p["bounds"].dump()) : "");
    h += "<tr><th>problems</th><td>" + probs + "</td></tr>\n";
    if (raw.contains("environment"))
        h += "<tr><th>environment</th><td><code>" + html_text(raw["environment"].dump()) + "</code></td></tr>\n";
    h += "</table>\n";

    // Tables and statistics.
    h += "<h2 id=\"tables\">Tables and statistics</h2>\n";
    for (int dim : report.dims()) {
        h += fmt::format("<h3>D = {}</h3>\n", dim);
        for (const TableStatistic which : {TableStatistic::mean, TableStatistic::std})
            h += to_html(build_table(report, st, dim, which, digits));
    }

    // Figures.
    h += "<h2 id=\"figures\">Figures</h2>\n";
    const auto svgs = files(root / "figures", ".svg");
    if (svgs.empty()) h += "<p>No figures (written with --no-figures, or gnuplot is missing).</p>\n";
    for (const auto& f : svgs) h += html_figure(f.parent_path(), f.stem().string());

    // Comparisons with published tables (and placements) in the folder.
    h += "<h2 id=\"comparisons\">Comparisons with published tables</h2>\n";
    bool any = false;
    for (const auto& q : report.study.published) {
        for (const auto& f : {root / (q.name + ".md"), root / (q.name + "_placement.md")}) {
            if (!fs::exists(f)) continue;
            h += "<h3>" + html_text(f.filename().string()) + "</h3>\n<pre>" + html_text(read_file(f)) + "</pre>\n";
            any = true;
        }
    }
    if (!any) h += "<p>The study asks for none (its <code>published</code> field).</p>\n";
    h += "</body>\n</html>\n";
    const fs::path out = root / "report.html";
    write_file_atomic(out, h);
    return out;
}

}  // namespace mh::analysis
