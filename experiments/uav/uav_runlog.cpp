// The run log of a UAV study (DIR/flights.jsonl): one JSON record per flight,
// doubles round-tripping exactly; reading it back (a torn last line is cut
// off) and appending to it (flushed and fsync'd per record).
#include "experiments/uav/uav_runlog.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <unistd.h>

#include "experiments/io/json_input.hpp"
#include "experiments/io/json_numbers.hpp"

namespace mh::uav {

using nlohmann::json;

// --- run log ---

namespace {

double num_of(const json& v) { return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>(); }

}  // namespace

json flight_to_json(const FlightRecord& r) {
    const FlightResult& f = r.flight;
    json j;
    j["key"] = fmt::format("{}/{}", r.algorithm, f.id);
    j["algorithm"] = r.algorithm;
    j["uav"] = f.id;
    j["label"] = f.label;
    j["mission"] = f.mission;
    j["seed"] = r.seed;
    j["status"] = std::string(to_string(f.status));
    j["steps"] = f.steps;
    j["offender"] = f.offender;
    j["length"] = f.length;
    j["final_distance"] = f.final_distance;
    j["min_terrain_clearance"] = finite_or_null(f.min_terrain_clearance);
    j["min_obstacle_clearance"] = finite_or_null(f.min_obstacle_clearance);
    j["min_uav_clearance"] = finite_or_null(f.min_uav_clearance);
    j["out_of_bounds_steps"] = f.out_of_bounds_steps;
    j["penalised_steps"] = f.penalised_steps;
    j["wall_seconds"] = r.wall_seconds;
    json w = json::array();
    for (const auto& p : f.waypoints) w.push_back({p.x, p.y, p.z});
    j["waypoints"] = std::move(w);
    json l = json::array();
    for (const auto& s : f.log)
        l.push_back({s.decision.l, s.decision.theta, s.decision.phi, s.terms.c1, s.terms.c2, s.terms.c3, s.terms.c4,
                     s.terms.c5, s.terms.c6, s.terms.total, s.fes, s.visible_obstacles});
    j["plans"] = std::move(l);
    if (!f.aims.empty()) {  // guided flights only: unguided records stay as they were
        json a = json::array();
        for (const auto& p : f.aims) a.push_back({p.x, p.y, p.z});
        j["aims"] = std::move(a);
    }
    return j;
}

FlightRecord flight_from_json(const json& j) {
    try {
        FlightRecord r;
        r.algorithm = j.at("algorithm").get<std::string>();
        r.seed = j.at("seed").get<std::uint64_t>();
        r.wall_seconds = j.at("wall_seconds").get<double>();
        FlightResult& f = r.flight;
        f.id = j.at("uav").get<int>();
        f.label = j.at("label").get<std::string>();
        f.mission = j.at("mission").get<int>();
        f.status = parse_status(j.at("status").get<std::string>());
        f.steps = j.at("steps").get<int>();
        f.offender = j.at("offender").get<std::string>();
        f.length = j.at("length").get<double>();
        f.final_distance = j.at("final_distance").get<double>();
        f.min_terrain_clearance = num_of(j.at("min_terrain_clearance"));
        f.min_obstacle_clearance = num_of(j.at("min_obstacle_clearance"));
        f.min_uav_clearance = num_of(j.at("min_uav_clearance"));
        f.out_of_bounds_steps = j.at("out_of_bounds_steps").get<int>();
        f.penalised_steps = j.at("penalised_steps").get<std::array<int, 5>>();
        for (const auto& p : j.at("waypoints")) f.waypoints.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
        for (const auto& p : j.at("plans")) {
            StepLog s;
            s.decision = {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
            s.terms = {p.at(3).get<double>(), p.at(4).get<double>(), p.at(5).get<double>(), p.at(6).get<double>(),
                       p.at(7).get<double>(), p.at(8).get<double>(), p.at(9).get<double>()};
            s.fes = p.at(10).get<long long>();
            s.visible_obstacles = p.at(11).get<int>();
            f.log.push_back(s);
        }
        if (j.contains("aims"))
            for (const auto& p : j.at("aims")) f.aims.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
        if (f.waypoints.size() != static_cast<std::size_t>(f.steps) + 1 || f.log.size() != static_cast<std::size_t>(f.steps) ||
            (!f.aims.empty() && f.aims.size() != static_cast<std::size_t>(f.steps)))
            throw std::invalid_argument("waypoint, plan or aim count does not match steps");
        return r;
    } catch (const json::exception& e) {
        throw std::invalid_argument(std::string("bad flight record: ") + e.what());
    }
}


// Reads DIR/flights.jsonl: complete lines only; a torn last line is cut off.
std::vector<json> read_log(const std::filesystem::path& file) {
    std::vector<json> out;
    std::ifstream in(file, std::ios::binary);
    if (!in) return out;
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string all = ss.str();
    std::size_t pos = 0, valid = 0;
    int line = 0;
    while (pos < all.size()) {
        const std::size_t nl = all.find('\n', pos);
        ++line;
        if (nl == std::string::npos) break;  // torn tail
        const std::string text = all.substr(pos, nl - pos);
        try {
            out.push_back(analysis::parse_json(text, fmt::format("{}:{}", file.string(), line)));
        } catch (const std::runtime_error& e) {
            if (nl + 1 >= all.size()) break;  // an unparsable last line: torn
            throw std::runtime_error(fmt::format("{}: line {}: not a JSON record: {}", file.string(), line, e.what()));
        }
        pos = nl + 1;
        valid = pos;
    }
    if (valid < all.size()) std::filesystem::resize_file(file, valid);
    return out;
}

LogWriter::LogWriter(const std::filesystem::path& file) : file_(file) {
    f_ = std::fopen(file.string().c_str(), "ab");
    if (!f_) throw std::runtime_error(fmt::format("{}: cannot open the run log", file.string()));
}

LogWriter::~LogWriter() {
    if (f_) std::fclose(f_);
}

void LogWriter::append(const json& j) {
    const std::string line = j.dump() + "\n";
    std::lock_guard<std::mutex> lock(mutex_);
    if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0)
        throw std::runtime_error(fmt::format("{}: write failed", file_.string()));
    ::fsync(fileno(f_));
}

}  // namespace mh::uav
