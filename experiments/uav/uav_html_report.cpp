// report.html of a UAV study (see uav_html_report.hpp).
#include "experiments/uav/uav_html_report.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/analysis/html_report.hpp"
#include "experiments/analysis/tables.hpp"
#include "experiments/io/json_input.hpp"
#include "experiments/io/output_files.hpp"

namespace mh::uav {
namespace {

namespace fs = std::filesystem;
using analysis::html_text;
using analysis::write_file_atomic;

std::string read_text(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The figure stems of DIR/figures (an .svg or a .png), maps first: the top
// views and the mean paths, then the rest, each group by name.
std::vector<std::string> figure_stems(const fs::path& dir) {
    std::vector<std::string> stems;
    if (!fs::is_directory(dir)) return stems;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        const std::string ext = e.path().extension().string();
        if (!e.is_regular_file() || name[0] == '.' || (ext != ".svg" && ext != ".png")) continue;
        const std::string stem = e.path().stem().string();
        if (std::find(stems.begin(), stems.end(), stem) == stems.end()) stems.push_back(stem);
    }
    const auto is_map = [](const std::string& s) {
        return s.rfind("top_", 0) == 0 || s.rfind("pursuit_top_", 0) == 0 || s == "mean_paths";
    };
    std::sort(stems.begin(), stems.end(), [&](const std::string& a, const std::string& b) {
        return is_map(a) != is_map(b) ? is_map(a) : a < b;
    });
    return stems;
}

}  // namespace

bool is_uav_output_dir(const fs::path& dir) {
    return fs::is_directory(dir) && fs::exists(dir / "uav_study.json") && !fs::exists(dir / "report.json");
}

fs::path write_uav_html_report(const fs::path& dir) {
    const fs::path study_file = dir / "uav_study.json";
    if (!fs::exists(study_file)) throw std::runtime_error(fmt::format("{}: not found (no UAV study in {})", study_file.string(), dir.string()));
    const nlohmann::json study = analysis::load_json_file(study_file);  // the one JSON reader: errors name file and line
    const std::string name = study.value("name", dir.filename().string());
    std::string h = analysis::html_page_start("mhbench: " + name);
    h += fmt::format("<h1>mhbench UAV study <code>{}</code></h1>\n", html_text(name));
    if (study.contains("description") && study["description"].is_string())
        h += "<p>" + html_text(study["description"].get<std::string>()) + "</p>\n";
    h += "<nav><a href=\"#settings\">Settings</a><a href=\"#tables\">Tables</a><a href=\"#figures\">Maps and figures</a></nav>\n";

    h += "<h2 id=\"settings\">Settings</h2>\n<table class=\"settings\">\n";
    for (const auto& [k, v] : study.items()) {
        if (k == "name" || k == "description") continue;
        h += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", html_text(k), html_text(v.is_string() ? v.get<std::string>() : v.dump()));
    }
    h += "</table>\n";

    h += "<h2 id=\"tables\">Tables</h2>\n";
    bool any = false;
    for (const char* md : {"tables.md", "pursuit.md"})
        if (fs::exists(dir / md)) {
            h += analysis::markdown_to_html(read_text(dir / md));
            any = true;
        }
    if (!any) h += "<p>No tables (tables.md or pursuit.md) in the folder.</p>\n";

    h += "<h2 id=\"figures\">Maps and figures</h2>\n";
    const std::vector<std::string> stems = figure_stems(dir / "figures");
    if (stems.empty()) h += "<p>No figures (written with --no-figures, or gnuplot is missing).</p>\n";
    for (const auto& s : stems) h += analysis::html_figure(dir / "figures", s);
    h += "</body>\n</html>\n";
    const fs::path out = dir / "report.html";
    write_file_atomic(out, h);
    return out;
}

}  // namespace mh::uav
