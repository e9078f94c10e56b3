// UAV figures through gnuplot (see uav_figures.hpp).
#include "experiments/uav/uav_figures.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "experiments/io/output_files.hpp"
#include "planning/terrain_io.hpp"

namespace mh::uav {

using analysis::FigureFiles;
using analysis::gp_quote;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw FigureInputError(fmt::format("{}: cannot open the file (needed for the UAV figures)", file.string()));
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string_view> split_csv(std::string_view line) {
    std::vector<std::string_view> out;
    while (true) {
        const std::size_t comma = line.find(',');
        out.push_back(line.substr(0, comma));
        if (comma == std::string_view::npos) break;
        line.remove_prefix(comma + 1);
    }
    return out;
}

// A CSV file read line by line: the header gives the column of each name.
class CsvReader {
public:
    CsvReader(std::string_view content, std::string name) : rest_(content), name_(std::move(name)) {
        if (!next_line()) throw FigureInputError(fmt::format("{}: empty file (no header line)", name_));
        header_.assign(fields_.begin(), fields_.end());
    }
    std::size_t column(const std::string& col) const {
        for (std::size_t i = 0; i < header_.size(); ++i)
            if (header_[i] == col) return i;
        throw FigureInputError(fmt::format("{}:1: the header has no column '{}'", name_, col));
    }
    // The next data line (blank lines are not allowed except at the end).
    bool next() {
        if (!next_line()) return false;
        if (fields_.size() != header_.size())
            throw FigureInputError(fmt::format("{}:{}: {} fields, the header has {}", name_, line_, fields_.size(), header_.size()));
        return true;
    }
    std::string_view text(std::size_t col) const { return fields_[col]; }
    double number(std::size_t col, bool allow_empty = false) const {
        const std::string_view f = fields_[col];
        if (f.empty() && allow_empty) return std::numeric_limits<double>::quiet_NaN();
        double v = 0;
        const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
        if (f.empty() || ec != std::errc() || ptr != f.data() + f.size() || !std::isfinite(v))
            throw FigureInputError(fmt::format("{}:{}: field '{}': not a finite number: '{}'", name_, line_, header_[col], f));
        return v;
    }
    int integer(std::size_t col) const {
        const std::string_view f = fields_[col];
        int v = 0;
        const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
        if (f.empty() || ec != std::errc() || ptr != f.data() + f.size())
            throw FigureInputError(fmt::format("{}:{}: field '{}': not an integer: '{}'", name_, line_, header_[col], f));
        return v;
    }
    int line() const { return line_; }
    const std::string& name() const { return name_; }
    std::string where(std::size_t col) const { return fmt::format("{}:{}: field '{}'", name_, line_, header_[col]); }

private:
    bool next_line() {
        while (!rest_.empty()) {
            const std::size_t nl = rest_.find('\n');
            std::string_view l = rest_.substr(0, nl);
            rest_.remove_prefix(nl == std::string_view::npos ? rest_.size() : nl + 1);
            ++line_;
            if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
            if (l.empty()) {
                if (rest_.find_first_not_of("\r\n") == std::string_view::npos) return false;
                throw FigureInputError(fmt::format("{}:{}: blank line inside the table", name_, line_));
            }
            fields_ = split_csv(l);
            return true;
        }
        return false;
    }
    std::string_view rest_;
    std::string name_;
    std::vector<std::string> header_;
    std::vector<std::string_view> fields_;
    int line_ = 0;
};

std::string num(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

// The index blocks of a .dat file: blocks are separated by two blank lines,
// the curves inside a block by one.
class DatFile {
public:
    explicit DatFile(std::string head) : text_(std::move(head)) {}
    int add(const std::string& what, const std::vector<std::string>& curves) {
        if (blocks_ > 0) text_ += "\n\n";
        text_ += fmt::format("# index {}: {}\n", blocks_, what);
        for (std::size_t i = 0; i < curves.size(); ++i) {
            if (i > 0) text_ += "\n";
            text_ += curves[i];
        }
        return blocks_++;
    }
    const std::string& text() const { return text_; }

private:
    std::string text_;
    int blocks_ = 0;
};

std::string script_head(const std::string& name, const std::string& what, bool svg) {
    return fmt::format(
        "# mhbench UAV figure: {}\n"
        "# Regenerate from this directory: gnuplot {}.gp   (writes {}.png{})\n"
        "reset  # (several scripts may run in one gnuplot)\n"
        "if (!exists(\"outbase\")) outbase = {}\n"
        "set datafile missing '?'\n",
        what, name, name, svg ? fmt::format(" and {}.svg", name) : std::string(), gp_quote(name));
}

// Line types 1..4 are the mission colours (the .dat files give the mission in
// a column read with `lc variable`).
std::string mission_linetypes() {
    std::string s;
    for (int m = 1; m <= 4; ++m) s += fmt::format("set linetype {} lc rgb '{}' lw 1.2 pt 7\n", m, mission_colour(m));
    return s;
}
// NaN curves that only draw the legend entries of the missions.
std::string mission_keys(const std::vector<int>& missions_present) {
    std::string s;
    for (int m : missions_present) s += fmt::format(", \\\n     NaN with lines lt {} lw 2.5 title 'mission {}'", m, m);
    return s;
}

std::optional<Mission> find_mission(const std::vector<Mission>& ms, int index) {
    for (const auto& m : ms)
        if (m.index == index) return m;
    return std::nullopt;
}

long long numeric_id(const std::string& id) {
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(id.data(), id.data() + id.size(), v);
    return (ec == std::errc() && ptr == id.data() + id.size()) ? v : std::numeric_limits<long long>::max();
}

std::string path_curve_xy(const Track& t, int colour_column) {
    std::string s;
    for (const auto& p : t.points) s += fmt::format("{} {} {}\n", num(p.x, 1), num(p.y, 1), colour_column);
    return s;
}

struct Terrain {
    Dgm physical, planning;
};

std::string hex64(std::uint64_t v) { return fmt::format("{:016x}", v); }

// The dumped DGMs, or the regenerated ones; checked against the manifest.
Terrain load_terrain(const fs::path& dir, ScenarioId id) {
    Terrain t;
    const fs::path phys = dir / "terrain_physical.dgm", plan = dir / "terrain_planning.dgm";
    std::error_code ec;
    if (fs::exists(plan, ec)) {
        t.planning = read_dgm(plan);
        t.physical = fs::exists(phys, ec) ? read_dgm(phys) : t.planning;
    } else {
        const World w = build_world(id);
        t.physical = *w.physical;
        t.planning = *w.planning;
    }
    const fs::path manifest = dir / "manifest.json";
    if (fs::exists(manifest, ec)) {
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(read_text(manifest));
        } catch (const nlohmann::json::exception& e) {
            throw FigureInputError(fmt::format("{}: not valid JSON: {}", manifest.string(), e.what()));
        }
        if (j.contains("dgm_checksums")) {
            const auto& c = j["dgm_checksums"];
            for (const auto& [field, dgm] : {std::pair<const char*, const Dgm*>{"physical", &t.physical}, {"planning", &t.planning}}) {
                if (!c.contains(field) || !c[field].is_string())
                    throw FigureInputError(fmt::format("{}: field 'dgm_checksums.{}' missing or not a string", manifest.string(), field));
                const std::string want = c[field].get<std::string>(), have = hex64(dgm_checksum(*dgm));
                if (want != have)
                    throw FigureInputError(fmt::format("{}: field 'dgm_checksums.{}' is {}, the terrain the figures use ({}) has {}",
                                                       manifest.string(), field, want,
                                                       fs::exists(plan, ec) ? "the dumped DGM" : "regenerated by build_world", have));
            }
        }
    }
    return t;
}

double manifest_h_safe(const fs::path& dir, double fallback) {
    std::error_code ec;
    const fs::path manifest = dir / "manifest.json";
    if (!fs::exists(manifest, ec)) return fallback;
    const auto j = nlohmann::json::parse(read_text(manifest), nullptr, false);
    if (j.is_discarded() || !j.contains("evaluator") || !j["evaluator"].contains("h_safe") || !j["evaluator"]["h_safe"].is_number())
        return fallback;
    return j["evaluator"]["h_safe"].get<double>();
}

// The heat map: max-pooled blocks of step x step cells, in gnuplot's matrix
// format (line b holds the blocks of y in ((b-1) step, b step], column a those
// of x; the centre of block (a, b) (0-based) is ((a + 0.5) step, (b + 0.5) step)).
std::string terrain_dat(const Dgm& h, int step) {
    std::string s = fmt::format("# mhbench: terrain heat map: the maximum height (m) of blocks of {0} x {0} cells of the DGM ({1} x {2})\n"
                                "# gnuplot matrix: one line per y block, one column per x block; block (a, b) centred at "
                                "((a + 0.5) {0}, (b + 0.5) {0})\n",
                                step, h.nx(), h.ny());
    const int bx = (h.nx() + step - 1) / step, by = (h.ny() + step - 1) / step;
    for (int b = 0; b < by; ++b) {
        for (int a = 0; a < bx; ++a) {
            double m = -std::numeric_limits<double>::infinity();
            for (int i = a * step + 1; i <= std::min((a + 1) * step, h.nx()); ++i)
                for (int j = b * step + 1; j <= std::min((b + 1) * step, h.ny()); ++j) m = std::max(m, h.at(i, j));
            s += fmt::format("{}{:g}", a > 0 ? " " : "", std::round(m * 10) / 10);
        }
        s += "\n";
    }
    return s;
}

// gnuplot's columns of a terrain.dat point.
std::string terrain_using(int step) { return fmt::format("(($1 + 0.5) * {0}):(($2 + 0.5) * {0}):3", step); }

struct ScenarioContext {
    ScenarioParams params;
    int terrain_step = 4;
    std::vector<Mission> missions;
    std::vector<Cylinder> cylinders;
    const TrajectoryData* data = nullptr;
    std::string source;  // trajectories.csv path, for errors
};

std::vector<const Track*> planned_of(const TrajectoryData& d, const std::string& alg) {
    std::vector<const Track*> out;
    for (const auto& t : d.tracks)
        if (t.planned && t.algorithm == alg) out.push_back(&t);
    std::stable_sort(out.begin(), out.end(), [](const Track* a, const Track* b) { return numeric_id(a->uav_id) < numeric_id(b->uav_id); });
    return out;
}
std::vector<const Track*> interference_of(const TrajectoryData& d) {
    std::vector<const Track*> out;
    for (const auto& t : d.tracks)
        if (!t.planned && t.algorithm.empty()) out.push_back(&t);
    return out;
}

std::vector<int> missions_in(const std::vector<const Track*>& tracks) {
    std::set<int> s;
    for (const Track* t : tracks) s.insert(t->mission);
    return {s.begin(), s.end()};
}

// A top view (Figs. 23, 24, 26, 29): paths by mission over the terrain heat map.
// `svg`: also an SVG (the terrain is embedded as a PNG image; dense figures with
// 120 paths are PNG only to keep the committed files small).
FigureFiles top_view(const ScenarioContext& c, const std::string& name, const std::string& title,
                     const std::vector<const Track*>& paths, const std::vector<const Track*>& trails, bool svg) {
    FigureFiles f;
    f.name = name;
    f.svg = svg;
    DatFile dat(fmt::format("# mhbench: UAV top view, {}; positions in m\n", title));
    std::vector<std::string> curves;
    for (const Track* t : paths) curves.push_back(path_curve_xy(*t, t->mission));
    const int i_paths = dat.add("planned paths; columns: x, y, mission (1 red, 2 green, 3 yellow, 4 purple)", curves);
    int i_trails = -1, i_cyl = -1;
    if (!trails.empty()) {
        curves.clear();
        for (const Track* t : trails) curves.push_back(path_curve_xy(*t, 0));
        i_trails = dat.add("interference UAV trails; columns: x, y, 0", curves);
    }
    if (!c.cylinders.empty()) {
        std::string s;
        for (std::size_t k = 0; k < c.cylinders.size(); ++k)
            s += fmt::format("{} {} {} {}\n", num(c.cylinders[k].cx, 2), num(c.cylinders[k].cy, 2), num(c.cylinders[k].r, 2), k + 1);
        i_cyl = dat.add("static cylinders (Table 4); columns: cx, cy, r, id", {s});
    }
    std::string ends;
    for (const Mission& m : c.missions)
        ends += fmt::format("{} {} {} {} {}\n", num(m.start.x, 2), num(m.start.y, 2), num(m.end.x, 2), num(m.end.y, 2), m.index);
    const int i_ends = dat.add("mission start and end points (Table 6); columns: start x, start y, end x, end y, mission", {ends});
    f.data = dat.text();

    const std::string d = gp_quote(name + ".dat");
    std::string plot = fmt::format("plot 'terrain.dat' matrix using {} with image notitle, \\\n"
                                   "     {} index {} using 1:2:3 with lines lc variable lw 0.8 notitle",
                                   terrain_using(c.terrain_step), d, i_paths);
    if (i_trails >= 0) plot += fmt::format(", \\\n     {} index {} using 1:2 with lines lc rgb '#202020' dt 2 lw 1 title 'interference UAVs'", d, i_trails);
    if (i_cyl >= 0)
        plot += fmt::format(", \\\n     {} index {} using 1:2:3 with circles lc rgb '#1f3a93' fs transparent solid 0.35 border lc rgb '#1f3a93' title 'obstacles'", d, i_cyl);
    plot += fmt::format(", \\\n     {} index {} using 1:2:5 with points pt 5 ps 1.3 lc variable notitle"
                        ", \\\n     {} index {} using 3:4:(10) with circles lc rgb '#000000' lw 1.5 title 'start (square), target r = 10'",
                        d, i_ends, d, i_ends);
    plot += mission_keys(missions_in(paths)) + "\n";
    const Box& r = c.params.region;
    f.script = script_head(name, title, svg) + mission_linetypes() +
               fmt::format("set title {} noenhanced\n", gp_quote(title)) +
               fmt::format("set size ratio -1\nset xrange [{}:{}]\nset yrange [{}:{}]\n", r.lo.x, r.hi.x, r.lo.y, r.hi.y) +
               "set xlabel 'x (m)'\nset ylabel 'y (m)'\n"
               "set palette defined (0 '#f4f4f4', 1 '#c8c8c8', 2 '#8c8c8c')\n"
               "set cblabel 'terrain height (m)'\n"
               "set key outside center bottom horizontal maxrows 2 samplen 2\n"
               "set tics out\n" +
               analysis::script_outputs(plot, 900, 900, svg);
    return f;
}

// The 3-D view (Figs. 22, 28): terrain surface, paths and cylinders.
// The interference trails (zig-zags in x and z) are left out: they hide the paths.
FigureFiles view3d(const ScenarioContext& c, const std::string& alg, const std::vector<const Track*>& paths, double zmax) {
    FigureFiles f;
    f.name = "view3d";
    f.svg = true;  // a surface of thousands of quads: about 1 MB as SVG
    const std::string title = fmt::format("{} {}: 3-D view, first UAV of each mission", c.params.name, alg);
    DatFile dat(fmt::format("# mhbench: UAV 3-D view, {}; positions in m\n", title));
    std::vector<std::string> curves;
    for (const Track* t : paths) {
        std::string s;
        for (const auto& p : t->points) s += fmt::format("{} {} {} {}\n", num(p.x, 1), num(p.y, 1), num(p.z, 1), t->mission);
        curves.push_back(s);
    }
    const int i_paths = dat.add("planned paths; columns: x, y, z, mission", curves);
    int i_cyl = -1;
    if (!c.cylinders.empty()) {
        // Each cylinder as a wire frame: circles at z = 0 and z = top, and 4 vertical lines.
        curves.clear();
        const double top = zmax;
        for (const Cylinder& cy : c.cylinders) {
            for (double z : {0.0, top}) {
                std::string s;
                for (int k = 0; k <= 36; ++k) {
                    const double a = 2 * kPi * k / 36;
                    s += fmt::format("{} {} {}\n", num(cy.cx + cy.r * std::cos(a), 2), num(cy.cy + cy.r * std::sin(a), 2), num(z, 1));
                }
                curves.push_back(s);
            }
            for (int k = 0; k < 4; ++k) {
                const double a = 2 * kPi * k / 4 + kPi / 4;
                const double x = cy.cx + cy.r * std::cos(a), y = cy.cy + cy.r * std::sin(a);
                curves.push_back(fmt::format("{} {} 0\n{} {} {}\n", num(x, 2), num(y, 2), num(x, 2), num(y, 2), num(top, 1)));
            }
        }
        i_cyl = dat.add("static cylinders as wire frames (circles at the bottom and top, 4 vertical lines); columns: x, y, z", curves);
    }
    f.data = dat.text();
    const std::string d = gp_quote(f.name + ".dat");
    std::string plot = fmt::format("splot 'terrain.dat' matrix every 2:2 using {} with pm3d notitle, \\\n"
                                   "      {} index {} using 1:2:3:4 with lines lc variable lw 2.5 notitle",
                                   terrain_using(c.terrain_step), d, i_paths);
    if (i_cyl >= 0) plot += fmt::format(", \\\n      {} index {} using 1:2:3 with lines lc rgb '#1f3a93' lw 0.8 title 'obstacles'", d, i_cyl);
    std::string keys;
    for (int m : missions_in(paths)) keys += fmt::format(", \\\n      NaN with lines lt {} lw 2.5 title 'mission {}'", m, m);
    plot += keys + "\n";
    const Box& r = c.params.region;
    f.script = script_head(f.name, title, false) + mission_linetypes() +
               fmt::format("set title {} noenhanced\n", gp_quote(title)) +
               fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\nset zrange [0:{}]\n", r.lo.x, r.hi.x, r.lo.y, r.hi.y, zmax) +
               "set view 55, 35\nset view equal xy\nset xyplane at 0\n"
               "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset zlabel 'z (m)' rotate parallel\n"
               "set palette defined (0 '#4d7f3a', 1 '#b5a36a', 2 '#8a6a4a', 3 '#f0f0f0')\n"
               "set cblabel 'terrain height (m)'\n"
               "set pm3d corners2color max\n"
               "set key outside right top vertical\n" +
               analysis::script_outputs(plot, 1100, 850, true);
    return f;
}

// Altitude cut-aways (Figs. 25, 30): z against s_k, one panel per algorithm.
FigureFiles altitude_cutaway(const ScenarioContext& c, const std::vector<std::string>& algs) {
    FigureFiles f;
    f.name = "altitude_cutaway";
    f.svg = true;  // 960 curves: about 2.4 MB as SVG
    const std::string title = fmt::format("{}: altitude cut-away, z against s_k", c.params.name);
    DatFile dat(fmt::format("# mhbench: {}; s_k = ((p - S)_h . (E - S)_h) / |E - S|_h^2 with S, E of the mission (Table 6)\n", title));
    std::string panels;
    for (std::size_t a = 0; a < algs.size(); ++a) {
        std::vector<std::string> curves;
        const auto tracks = planned_of(*c.data, algs[a]);
        for (const Track* t : tracks) {
            const Mission m = *find_mission(c.missions, t->mission);
            std::string s;
            for (const auto& p : t->points) s += fmt::format("{} {} {}\n", num(mission_progress(m, p), 4), num(p.z, 1), t->mission);
            curves.push_back(s);
        }
        const int idx = dat.add(fmt::format("{}; columns: s_k, z, mission", algs[a]), curves);
        panels += fmt::format("set title {} noenhanced\n", gp_quote(algs[a]));
        panels += fmt::format("plot {} index {} using 1:2:3 with lines lc variable lw 0.6 notitle\n", gp_quote(f.name + ".dat"), idx);
    }
    f.data = dat.text();
    const int cols = static_cast<int>(std::min<std::size_t>(algs.size(), 4));
    const int rows = static_cast<int>((algs.size() + 3) / 4);
    double zlo = std::numeric_limits<double>::infinity(), zhi = -zlo;
    for (const auto& t : c.data->tracks)
        if (t.planned)
            for (const auto& p : t.points) zlo = std::min(zlo, p.z), zhi = std::max(zhi, p.z);
    zlo = std::floor(zlo / 10) * 10 - 5;
    zhi = std::ceil(zhi / 10) * 10 + 5;
    const std::string plot =
        fmt::format("set multiplot layout {},{} title {} noenhanced\n", rows, cols,
                    gp_quote(title + " (mission 1 red, 2 green, 3 yellow, 4 purple; every test UAV)")) +
        panels + "unset multiplot\n";
    f.script = script_head(f.name, title, false) + mission_linetypes() +
               fmt::format("set xlabel 's_k'\nset ylabel 'z (m)'\nset grid\nset yrange [{}:{}]\nunset key\n", zlo, zhi) +
               analysis::script_outputs(plot, 420 * cols, 380 * rows + 40, true, true);
    return f;
}

// Altitude versus terrain along one path per mission (Fig. 27).
FigureFiles terrain_profile(const ScenarioContext& c, const std::string& alg, const Dgm& planning, double h_safe) {
    FigureFiles f;
    f.name = "terrain_profile_" + analysis::file_stem(alg);
    f.svg = true;  // the terrain sampled every metre: about 0.3 MB as SVG
    const std::string title = fmt::format("{} {}: altitude and terrain along the first UAV of each mission", c.params.name, alg);
    DatFile dat(fmt::format("# mhbench: {}; h(x, y) from the planning DGM, H_safe = {}\n", title, h_safe));
    std::map<int, const Track*> first;
    for (const Track* t : planned_of(*c.data, alg)) first.emplace(t->mission, t);  // lowest id first
    std::string panels;
    for (const auto& [mi, t] : first) {
        const Mission m = *find_mission(c.missions, mi);
        std::string wp, ter;
        for (const auto& p : t->points) wp += fmt::format("{} {}\n", num(mission_progress(m, p), 4), num(p.z, 2));
        // The terrain under the flight, sampled every <= 1 m of horizontal travel.
        for (std::size_t k = 0; k < t->points.size(); ++k) {
            const Vec3 a = t->points[k], b = k + 1 < t->points.size() ? t->points[k + 1] : a;
            const int n = k + 1 < t->points.size() ? std::max(1, static_cast<int>(std::ceil(norm_h(b - a)))) : 1;
            for (int q = 0; q < n; ++q) {
                const Vec3 p = a + (static_cast<double>(q) / n) * (b - a);
                const double h = planning.height(p.x, p.y);
                ter += fmt::format("{} {} {}\n", num(mission_progress(m, p), 4), num(h, 2), num(h + h_safe, 2));
            }
        }
        const int iw = dat.add(fmt::format("mission {}, UAV {}: waypoints; columns: s_k, z", mi, t->uav_id), {wp});
        const int it = dat.add(fmt::format("mission {}, UAV {}: terrain under the path; columns: s_k, h, h + H_safe", mi, t->uav_id), {ter});
        const std::string d = gp_quote(f.name + ".dat");
        panels += fmt::format("set title 'mission {}, UAV {}' noenhanced\n", mi, t->uav_id);
        panels += fmt::format("plot {} index {} using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \\\n"
                              "     {} index {} using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{{safe}}', \\\n"
                              "     {} index {} using 1:2 with linespoints lt {} ps 0.35 lw 1.5 title 'UAV z'\n",
                              d, it, d, it, d, iw, mi);
    }
    f.data = dat.text();
    const int n = static_cast<int>(first.size());
    const int cols = std::min(n, 2), rows = (n + 1) / 2;
    const std::string plot = fmt::format("set multiplot layout {},{} title {} noenhanced\n", rows, std::max(cols, 1), gp_quote(title)) +
                             panels + "unset multiplot\n";
    f.script = script_head(f.name, title, false) + mission_linetypes() +
               "set xlabel 's_k'\nset ylabel 'height (m)'\nset grid\nset key below horizontal samplen 2\nset yrange [0:*]\n" +
               analysis::script_outputs(plot, 1100, 450 * std::max(rows, 1) + 40, true, true);
    return f;
}

ScenarioContext scenario_context(ScenarioId id, const UavFigureOptions& options) {
    ScenarioContext c;
    c.params = scenario_params(id);
    c.missions = missions(id);
    if (id == ScenarioId::Field) c.cylinders = scenario1_cylinders();
    c.terrain_step = options.terrain_step > 0 ? options.terrain_step : (id == ScenarioId::Field ? 4 : 5);
    return c;
}

// The checks of trajectories.csv before the terrain is loaded or built.
void check_trajectories(const ScenarioContext& c, const TrajectoryData& data, const std::string& source) {
    for (const Track& t : data.tracks)
        if (t.planned && !find_mission(c.missions, t.mission))
            throw FigureInputError(fmt::format("{}: UAV {} ({}): mission {} is not a mission of {} (1..4)", source, t.uav_id, t.algorithm,
                                               t.mission, data.scenario));
    if (data.algorithms().empty()) throw FigureInputError(fmt::format("{}: no planned UAV rows (run with --trajectories all)", source));
}

// The trajectory figures of a scenario directory (c without data; checked by check_trajectories).
void scenario_figures(const fs::path& dir, const TrajectoryData& data, ScenarioContext c, const Terrain& terrain,
                      std::vector<FigureFiles>& figures, const std::string& source) {
    c.data = &data;
    c.source = source;
    const std::vector<std::string> algs = data.algorithms();
    const double h_safe = manifest_h_safe(dir, c.params.cost.h_safe);
    const auto trails = interference_of(data);

    // Figs. 23/29: the first UAV of each mission of the first algorithm.
    std::map<int, const Track*> first;
    for (const Track* t : planned_of(data, algs.front())) first.emplace(t->mission, t);
    std::vector<const Track*> first4;
    for (const auto& [m, t] : first) first4.push_back(t);
    figures.push_back(top_view(c, "top_first4", fmt::format("{} {}: first UAV of each mission", c.params.name, algs.front()), first4, trails, true));
    for (const auto& a : algs) {
        const auto paths = planned_of(data, a);
        figures.push_back(top_view(c, "top_" + analysis::file_stem(a), fmt::format("{} {}: all {} test UAVs", c.params.name, a, paths.size()),
                                   paths, {}, true));
    }
    double zmax = 0;
    for (double v : terrain.physical.values()) zmax = std::max(zmax, v);
    for (const Track* t : first4)
        for (const auto& p : t->points) zmax = std::max(zmax, p.z);
    zmax = std::min(c.params.region.hi.z, std::ceil((zmax + 10) / 20) * 20);
    figures.push_back(view3d(c, algs.front(), first4, zmax));
    figures.push_back(altitude_cutaway(c, algs));
    for (const auto& a : algs) figures.push_back(terrain_profile(c, a, terrain.planning, h_safe));
}

// Distinct colours for the algorithms of the mean-path figure (dark and
// saturated enough on the grey heat map; no grey). Beyond them the colours
// repeat with another dash pattern.
constexpr const char* kAlgorithmColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                             "#8c564b", "#e377c2", "#17becf", "#000000", "#bcbd22"};
constexpr int kAlgorithmColourCount = static_cast<int>(std::size(kAlgorithmColours));

// The mean paths p̄_i(k) of every algorithm and mission over the terrain heat
// map, coloured by algorithm; starts (squares, labelled with the mission) and
// target circles (r = 10).
void check_mean_paths(const ScenarioContext& c, const MeanPathData& data, const std::string& source) {
    for (const MeanPath& m : data.paths)
        if (!find_mission(c.missions, m.mission))
            throw FigureInputError(fmt::format("{}:{}: field 'mission': {} ({}) is not a mission of {} (1..4)", source, m.line, m.mission,
                                               m.algorithm, data.scenario));
}

FigureFiles mean_paths_view(const ScenarioContext& c, const MeanPathData& data) {
    FigureFiles f;
    f.name = "mean_paths";
    f.svg = true;  // 8 x 4 curves: the SVG stays small
    const std::vector<std::string> algs = data.algorithms();
    const std::string title = fmt::format("{}: mean path of each mission, by algorithm", c.params.name);
    DatFile dat(fmt::format("# mhbench: UAV top view, {}; positions in m\n", title));
    std::vector<int> blocks;
    for (const auto& a : algs) {
        std::vector<std::string> curves;
        std::vector<int> ms;
        for (const MeanPath& m : data.paths)
            if (m.algorithm == a) {
                std::string s;
                for (const Vec3& p : m.points) s += fmt::format("{} {} {}\n", num(p.x, 1), num(p.y, 1), m.mission);
                curves.push_back(s);
                ms.push_back(m.mission);
            }
        blocks.push_back(dat.add(fmt::format("{}: mean paths of missions {}; columns: x, y, mission", a, fmt::join(ms, ", ")), curves));
    }
    int i_cyl = -1;
    if (!c.cylinders.empty()) {
        std::string s;
        for (std::size_t k = 0; k < c.cylinders.size(); ++k)
            s += fmt::format("{} {} {} {}\n", num(c.cylinders[k].cx, 2), num(c.cylinders[k].cy, 2), num(c.cylinders[k].r, 2), k + 1);
        i_cyl = dat.add("static cylinders (Table 4); columns: cx, cy, r, id", {s});
    }
    // The mission labels: beside the start, perpendicular to the mission line on
    // the side of the region's centre (inside the plot), 4 % of the region's width away.
    const Box& r = c.params.region;
    const double cx = (r.lo.x + r.hi.x) / 2, cy = (r.lo.y + r.hi.y) / 2, gap = 0.04 * (r.hi.x - r.lo.x);
    std::string ends;
    std::set<int> used;
    for (const MeanPath& m : data.paths) used.insert(m.mission);
    for (const Mission& m : c.missions) {
        if (!used.count(m.index)) continue;
        const double dx = m.end.x - m.start.x, dy = m.end.y - m.start.y, len = std::hypot(dx, dy);
        double nx = -dy / len, ny = dx / len;
        if (nx * (cx - m.start.x) + ny * (cy - m.start.y) < 0) nx = -nx, ny = -ny;
        ends += fmt::format("{} {} {} {} {} {} {}\n", num(m.start.x, 2), num(m.start.y, 2), num(m.end.x, 2), num(m.end.y, 2), m.index,
                            num(m.start.x + gap * nx, 2), num(m.start.y + gap * ny, 2));
    }
    const int i_ends = dat.add("mission start and end points (Table 6) and the mission label's position; "
                               "columns: start x, start y, end x, end y, mission, label x, label y",
                               {ends});
    f.data = dat.text();

    const std::string d = gp_quote(f.name + ".dat");
    std::string plot = fmt::format("plot 'terrain.dat' matrix using {} with image notitle", terrain_using(c.terrain_step));
    if (i_cyl >= 0)
        plot += fmt::format(", \\\n     {} index {} using 1:2:3 with circles lc rgb '#1f3a93' fs transparent solid 0.25 border lc rgb '#1f3a93' "
                            "title 'obstacles'",
                            d, i_cyl);
    for (std::size_t a = 0; a < algs.size(); ++a)
        plot += fmt::format(", \\\n     {} index {} using 1:2 with lines lt {} title {} noenhanced", d, blocks[a], 101 + a, gp_quote(algs[a]));
    plot += fmt::format(", \\\n     {0} index {1} using 1:2 with points pt 5 ps 1.4 lc rgb '#000000' notitle"
                        ", \\\n     {0} index {1} using 3:4:(10) with circles lc rgb '#000000' lw 1.5 notitle"
                        ", \\\n     {0} index {1} using 6:7:(sprintf('%d', $5)) with labels font ',13' tc rgb '#000000' notitle\n",
                        d, i_ends);
    // Line widths decrease along the algorithms (the first drawn widest), so
    // coinciding mean paths show as nested bands instead of hiding each other.
    std::string lts;
    const int n = static_cast<int>(algs.size());
    for (int k = 0; k < n; ++k)
        lts += fmt::format("set linetype {} lc rgb '{}' lw {:g} dt {}\n", 101 + k, kAlgorithmColours[k % kAlgorithmColourCount],
                           1.0 + 2.4 * (n - 1 - k) / std::max(n - 1, 1), k / kAlgorithmColourCount + 1);
    f.script = script_head(f.name, title, true) + lts +
               fmt::format("set title {}.\"\\n\".'(squares: starts, labelled with the mission; circles: targets, r = 10)' noenhanced\n",
                           gp_quote(title)) +
               fmt::format("set size ratio -1\nset xrange [{}:{}]\nset yrange [{}:{}]\n", r.lo.x, r.hi.x, r.lo.y, r.hi.y) +
               "set xlabel 'x (m)'\nset ylabel 'y (m)'\n"
               "set palette defined (0 '#f4f4f4', 1 '#c8c8c8', 2 '#8c8c8c')\n"
               "set cblabel 'terrain height (m)'\n"
               "set key outside center bottom horizontal maxrows 2 samplen 3 width 1\n"
               "set tics out\n" +
               analysis::script_outputs(plot, 900, 900, true);
    return f;
}

// Fig. 31: pursuers and evader, markers every 10 steps.
FigureFiles pursuit_top(const TrajectoryData& data, const std::string& alg) {
    FigureFiles f;
    f.name = "pursuit_top_" + analysis::file_stem(alg);
    const ScenarioParams p = scenario_params(ScenarioId::Pursuit);
    const std::string title = fmt::format("pursuit, {}: pursuers and evader (markers every 10 steps)", alg);
    DatFile dat(fmt::format("# mhbench: {}; positions in m\n", title));
    const auto pursuers = planned_of(data, alg);
    const Track* evader = nullptr;
    for (const auto& t : data.tracks)
        if (!t.planned && t.algorithm == alg) evader = &t;
    std::vector<std::string> curves, marks;
    std::string ends;
    for (std::size_t k = 0; k < pursuers.size(); ++k) {
        const int lt = static_cast<int>(k % 5) + 1;
        curves.push_back(path_curve_xy(*pursuers[k], lt));
        std::string m;
        for (std::size_t t = 0; t < pursuers[k]->points.size(); t += 10)
            m += fmt::format("{} {} {} {}\n", num(pursuers[k]->points[t].x, 2), num(pursuers[k]->points[t].y, 2), lt, t);
        marks.push_back(m);
        const Vec3 e = pursuers[k]->points.back();
        ends += fmt::format("{} {} {} {}\n", num(e.x, 2), num(e.y, 2), lt, pursuers[k]->points.size() - 1);
    }
    const int i_paths = dat.add("pursuer paths; columns: x, y, pursuer (line type)", curves);
    const int i_marks = dat.add("pursuers every 10 steps; columns: x, y, pursuer, t", marks);
    const int i_ends = dat.add("pursuers' last positions; columns: x, y, pursuer, t", {ends});
    int i_ev = -1, i_evm = -1;
    if (evader) {
        i_ev = dat.add("evader path; columns: x, y", {path_curve_xy(*evader, 0)});
        std::string m;
        for (std::size_t t = 0; t < evader->points.size(); t += 10)
            m += fmt::format("{} {} {}\n", num(evader->points[t].x, 2), num(evader->points[t].y, 2), t);
        i_evm = dat.add("evader every 10 steps; columns: x, y, t", {m});
    }
    f.data = dat.text();
    const std::string d = gp_quote(f.name + ".dat");
    std::string plot = fmt::format("plot {} index {} using 1:2:3 with lines lc variable lw 1.5 notitle, \\\n"
                                   "     {} index {} using 1:2:({}):3 with circles lc variable lw 1 notitle, \\\n"
                                   "     {} index {} using 1:2:3 with points pt 7 ps 1.4 lc variable notitle",
                                   d, i_paths, d, i_marks, p.radius, d, i_ends);
    if (evader)
        plot += fmt::format(", \\\n     {} index {} using 1:2 with lines lc rgb '#000000' lw 1.5 title 'evader', \\\n"
                            "     {} index {} using 1:2:({}) with circles lc rgb '#000000' lw 1 notitle, \\\n"
                            "     {} index {} using 1:2:(sprintf('%d', $3)) with labels offset char 1.2,0.6 font ',9' notitle",
                            d, i_ev, d, i_evm, p.radius, d, i_evm);
    for (std::size_t k = 0; k < pursuers.size(); ++k)
        plot += fmt::format(", \\\n     NaN with lines lt {} lw 2.5 title {} noenhanced", k % 5 + 1, gp_quote("pursuer " + pursuers[k]->uav_id));
    plot += "\n";
    std::string lts;
    const char* colours[5] = {"#d62728", "#2ca02c", "#d4a900", "#8e44ad", "#1f77b4"};
    for (int k = 0; k < 5; ++k) lts += fmt::format("set linetype {} lc rgb '{}' lw 1.2\n", k + 1, colours[k]);
    f.script = script_head(f.name, title, true) + lts + fmt::format("set title {} noenhanced\n", gp_quote(title)) +
               fmt::format("set size ratio -1\nset xrange [{}:{}]\nset yrange [{}:{}]\n", p.region.lo.x, p.region.hi.x, p.region.lo.y,
                           p.region.hi.y) +
               "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset grid\nset key outside right top vertical\n"
               "# circles: the 15 m collision volumes every 10 steps (pursuers in colour, evader black, labelled with t)\n" +
               analysis::script_outputs(plot, 1000, 800, true);
    return f;
}

FigureFiles pursuit_min_distance(const std::vector<MinDistanceRow>& rows, const std::vector<std::string>& algs) {
    FigureFiles f;
    f.name = "pursuit_min_distance";
    const ScenarioParams p = scenario_params(ScenarioId::Pursuit);
    const std::string title = "pursuit: minimum pairwise distance of the pursuers still flying";
    DatFile dat(fmt::format("# mhbench: {}; '?' = fewer than two pursuers flying\n", title));
    std::string plot = "plot ";
    int k = 0;
    for (const auto& a : algs) {
        std::string s;
        for (const auto& r : rows)
            if (r.algorithm == a) s += fmt::format("{} {}\n", r.t, std::isnan(r.distance) ? std::string("?") : num(r.distance, 4));
        if (s.empty()) continue;
        const int idx = dat.add(fmt::format("{}; columns: t, minimum distance (m)", a), {s});
        plot += fmt::format("{}{} index {} using 1:2 with linespoints lw 1.5 pt {} ps 0.5 title {} noenhanced", k > 0 ? ", \\\n     " : "",
                            gp_quote(f.name + ".dat"), idx, k % 13 + 1, gp_quote(a));
        ++k;
    }
    plot += fmt::format(", \\\n     {} with lines lc rgb '#000000' dt 2 lw 1.5 title 'R + R = {}'\n", 2 * p.radius, 2 * p.radius);
    f.data = dat.text();
    f.script = script_head(f.name, title, true) + fmt::format("set title {} noenhanced\n", gp_quote(title)) +
               "set xlabel 't (PSCM step)'\nset ylabel 'minimum pairwise distance (m)'\nset grid\nset yrange [0:*]\n"
               "set key outside right top vertical\n" +
               analysis::script_outputs(plot, 1000, 600, true);
    return f;
}

}  // namespace

std::vector<std::string> TrajectoryData::algorithms() const {
    std::vector<std::string> out;
    for (const auto& t : tracks)
        if (t.planned && std::find(out.begin(), out.end(), t.algorithm) == out.end()) out.push_back(t.algorithm);
    return out;
}

TrajectoryData parse_trajectories(std::string_view content, const std::string& name) {
    CsvReader in(content, name);
    const std::size_t c_sc = in.column("scenario"), c_alg = in.column("algorithm"), c_id = in.column("uav_id"), c_kind = in.column("kind"),
                      c_mis = in.column("mission"), c_t = in.column("t"), c_x = in.column("x"), c_y = in.column("y"), c_z = in.column("z");
    TrajectoryData d;
    while (in.next()) {
        const std::string sc(in.text(c_sc));
        if (d.tracks.empty() && d.scenario.empty()) d.scenario = sc;
        if (sc != d.scenario) throw FigureInputError(fmt::format("{}: '{}', the file began with '{}'", in.where(c_sc), sc, d.scenario));
        const std::string_view kind = in.text(c_kind);
        if (kind != "planned" && kind != "scripted")
            throw FigureInputError(fmt::format("{}: '{}' is neither 'planned' nor 'scripted'", in.where(c_kind), kind));
        const std::string alg(in.text(c_alg)), id(in.text(c_id));
        if (id.empty()) throw FigureInputError(fmt::format("{}: empty", in.where(c_id)));
        const int mission = in.integer(c_mis), t = in.integer(c_t);
        const Vec3 p{in.number(c_x), in.number(c_y), in.number(c_z)};
        const bool planned = kind == "planned";
        if (t == 0) {
            Track tr;
            tr.algorithm = alg;
            tr.uav_id = id;
            tr.planned = planned;
            tr.mission = mission;
            d.tracks.push_back(std::move(tr));
        } else {
            if (d.tracks.empty() || d.tracks.back().uav_id != id || d.tracks.back().algorithm != alg || d.tracks.back().planned != planned)
                throw FigureInputError(fmt::format("{}: t = {} of UAV {} does not follow its t = {} row", in.where(c_t), t, id, t - 1));
            if (static_cast<std::size_t>(t) != d.tracks.back().points.size())
                throw FigureInputError(fmt::format("{}: t = {} of UAV {}, expected t = {}", in.where(c_t), t, id, d.tracks.back().points.size()));
            if (mission != d.tracks.back().mission)
                throw FigureInputError(fmt::format("{}: mission {} of UAV {} changed from {}", in.where(c_mis), mission, id, d.tracks.back().mission));
        }
        if (t < 0) throw FigureInputError(fmt::format("{}: negative", in.where(c_t)));
        d.tracks.back().points.push_back(p);
    }
    if (d.tracks.empty()) throw FigureInputError(fmt::format("{}: no data rows", name));
    return d;
}

TrajectoryData read_trajectories(const fs::path& file) { return parse_trajectories(read_text(file), file.string()); }

std::vector<std::string> MeanPathData::algorithms() const {
    std::vector<std::string> out;
    for (const auto& m : paths)
        if (std::find(out.begin(), out.end(), m.algorithm) == out.end()) out.push_back(m.algorithm);
    return out;
}

MeanPathData parse_mean_paths(std::string_view content, const std::string& name) {
    CsvReader in(content, name);
    const std::size_t c_sc = in.column("scenario"), c_alg = in.column("algorithm"), c_mis = in.column("mission"), c_k = in.column("k"),
                      c_x = in.column("x"), c_y = in.column("y"), c_z = in.column("z");
    MeanPathData d;
    while (in.next()) {
        const std::string sc(in.text(c_sc));
        if (d.paths.empty()) d.scenario = sc;
        if (sc != d.scenario) throw FigureInputError(fmt::format("{}: '{}', the file began with '{}'", in.where(c_sc), sc, d.scenario));
        const std::string alg(in.text(c_alg));
        if (alg.empty()) throw FigureInputError(fmt::format("{}: empty", in.where(c_alg)));
        const int mission = in.integer(c_mis), k = in.integer(c_k);
        if (mission < 1) throw FigureInputError(fmt::format("{}: {} is not a mission number (>= 1)", in.where(c_mis), mission));
        const Vec3 p{in.number(c_x), in.number(c_y), in.number(c_z)};
        if (k == 0) {
            for (const MeanPath& m : d.paths)
                if (m.algorithm == alg && m.mission == mission)
                    throw FigureInputError(fmt::format("{}: {} mission {} begins again (k = 0), its first row is line {}", in.where(c_k),
                                                       alg, mission, m.line));
            d.paths.push_back({alg, mission, in.line(), {}});
        } else {
            if (d.paths.empty() || d.paths.back().algorithm != alg || d.paths.back().mission != mission)
                throw FigureInputError(fmt::format("{}: k = {} of {} mission {} does not follow its k = {} row", in.where(c_k), k, alg,
                                                   mission, k - 1));
            if (static_cast<std::size_t>(k) != d.paths.back().points.size())
                throw FigureInputError(fmt::format("{}: k = {} of {} mission {}, expected k = {}", in.where(c_k), k, alg, mission,
                                                   d.paths.back().points.size()));
        }
        d.paths.back().points.push_back(p);
    }
    if (d.paths.empty()) throw FigureInputError(fmt::format("{}: no data rows", name));
    return d;
}

MeanPathData read_mean_paths(const fs::path& file) { return parse_mean_paths(read_text(file), file.string()); }

std::vector<MinDistanceRow> parse_min_distance(std::string_view content, const std::string& name) {
    CsvReader in(content, name);
    const std::size_t c_alg = in.column("algorithm"), c_t = in.column("t"), c_d = in.column("min_distance");
    std::vector<MinDistanceRow> out;
    while (in.next()) out.push_back({std::string(in.text(c_alg)), in.integer(c_t), in.number(c_d, true)});
    return out;
}

double mission_progress(const Mission& m, const Vec3& p) {
    const double ex = m.end.x - m.start.x, ey = m.end.y - m.start.y;
    return ((p.x - m.start.x) * ex + (p.y - m.start.y) * ey) / (ex * ex + ey * ey);
}

std::string mission_colour(int mission) {
    switch (mission) {
        case 1: return "#d62728";  // red
        case 2: return "#2ca02c";  // green
        case 3: return "#d4a900";  // yellow (dark enough to read on the light terrain)
        case 4: return "#8e44ad";  // purple
        default: return "#7f7f7f";
    }
}

analysis::FigureResult write_uav_figures(const fs::path& results_dir, const fs::path& figure_dir, const UavFigureOptions& options) {
    const fs::path traj = results_dir / "trajectories.csv", mean_file = results_dir / "mean_paths.csv";
    std::error_code ec;
    std::optional<MeanPathData> mean;
    if (fs::exists(mean_file, ec)) mean = read_mean_paths(mean_file);
    // Without trajectories.csv the mean paths alone (else the error names trajectories.csv).
    std::optional<TrajectoryData> data;
    if (options.trajectories) data = parse_trajectories(*options.trajectories, traj.string() + " (every flight of the run log)");
    else if (!mean || fs::exists(traj, ec)) data = read_trajectories(traj);
    const std::string scenario = data ? data->scenario : mean->scenario;
    if (data && mean && mean->scenario != scenario)
        throw FigureInputError(fmt::format("{}:2: field 'scenario': '{}', {} has '{}'", mean_file.string(), mean->scenario, traj.string(),
                                           scenario));
    std::vector<FigureFiles> figures;
    if (scenario == "scenario1" || scenario == "scenario2") {
        const ScenarioId id = scenario == "scenario1" ? ScenarioId::Field : ScenarioId::Urban;
        const ScenarioContext c = scenario_context(id, options);
        if (data) check_trajectories(c, *data, traj.string());
        if (mean) check_mean_paths(c, *mean, mean_file.string());
        const Terrain terrain = load_terrain(results_dir, id);
        if (data) scenario_figures(results_dir, *data, c, terrain, figures, traj.string());
        if (mean) figures.push_back(mean_paths_view(c, *mean));
        analysis::write_file_atomic(figure_dir / "terrain.dat", terrain_dat(terrain.physical, c.terrain_step));
    } else if (scenario == "pursuit" && data) {
        const auto algs = data->algorithms();
        if (algs.empty()) throw FigureInputError(fmt::format("{}: no planned UAV rows", traj.string()));
        for (const auto& a : algs) figures.push_back(pursuit_top(*data, a));
        const fs::path md = results_dir / "pursuit_min_distance.csv";
        figures.push_back(pursuit_min_distance(parse_min_distance(read_text(md), md.string()), algs));
    } else {
        throw FigureInputError(fmt::format("{}:2: field 'scenario': '{}' is not scenario1, scenario2{}", (data ? traj : mean_file).string(),
                                           scenario, data ? " or pursuit" : " (mean paths are drawn for scenario directories)"));
    }
    auto result = analysis::render_figures(figures, figure_dir, options.plot);
    if (scenario != "pursuit") result.data.insert(result.data.begin(), figure_dir / "terrain.dat");
    return result;
}

}  // namespace mh::uav
