// The inputs of the UAV figures: trajectories.csv, mean_paths.csv,
// pursuit_min_distance.csv and routes.csv, read by header name with errors
// naming the file, the line and the field.
#include <map>

#include <fmt/format.h>

#include "experiments/uav/uav_figure_detail.hpp"

namespace mh::uav {

using namespace figure_detail;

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

// routes.csv of a guided run (columns scenario, mission, k, x, y, z; the rows
// of a mission consecutive with k = 0, 1, ...).
std::map<int, std::vector<Vec3>> parse_routes(std::string_view content, const std::string& name) {
    CsvReader in(content, name);
    const std::size_t c_m = in.column("mission"), c_k = in.column("k"), c_x = in.column("x"), c_y = in.column("y"),
                      c_z = in.column("z");
    std::map<int, std::vector<Vec3>> out;
    while (in.next()) {
        const int m = in.integer(c_m), k = in.integer(c_k);
        auto& r = out[m];
        if (static_cast<std::size_t>(k) != r.size())
            throw FigureInputError(fmt::format("{}: k = {} of mission {}, expected k = {}", in.where(c_k), k, m, r.size()));
        r.push_back({in.number(c_x), in.number(c_y), in.number(c_z)});
    }
    return out;
}

}  // namespace mh::uav
