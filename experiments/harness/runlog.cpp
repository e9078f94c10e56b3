#include "experiments/harness/runlog.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "experiments/io/json_input.hpp"
#include "experiments/io/json_numbers.hpp"
#include "experiments/study/seeding.hpp"

namespace mh {
namespace {

using nlohmann::json;

double number_from(const json& v) {
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    return v.get<double>();
}

json trace_json(const std::vector<TracePoint>& t) {
    json fes = json::array(), err = json::array();
    for (const auto& p : t) {
        fes.push_back(p.fes);
        err.push_back(finite_or_null(p.best_error));
    }
    return {{"fes", fes}, {"error", err}};
}

std::vector<TracePoint> trace_from(const json& j) {
    const auto& fes = j.at("fes");
    const auto& err = j.at("error");
    if (fes.size() != err.size()) throw std::invalid_argument("trace: fes and error differ in length");
    std::vector<TracePoint> t;
    for (std::size_t i = 0; i < fes.size(); ++i) t.push_back({fes[i].get<long long>(), number_from(err[i])});
    return t;
}

}  // namespace

std::string RunRecord::key() const { return fmt::format("{}/{}/{}/{}", algorithm, problem, dim, run); }

nlohmann::json record_to_json(const RunRecord& r) {
    json j;
    j["algorithm"] = r.algorithm;
    j["optimizer"] = r.optimizer;
    j["params"] = r.params;
    j["problem"] = r.problem;
    j["problem_id"] = r.problem_id;
    j["dim"] = r.dim;
    j["run"] = r.run;
    j["seed"] = seed_to_hex(r.seed);
    j["optimum"] = r.optimum ? finite_or_null(*r.optimum) : json(nullptr);
    j["best_value"] = finite_or_null(r.best_value);
    j["error"] = finite_or_null(r.error);
    j["fes"] = r.fes;
    j["wall_seconds"] = r.wall_seconds;
    json bp = json::array();
    for (double v : r.best_point) bp.push_back(finite_or_null(v));
    j["best_point"] = bp;
    if (r.best_in_box) {
        j["best_in_box"] = *r.best_in_box;
        j["in_box_best_value"] = finite_or_null(r.in_box_best_value);
        j["in_box_error"] = finite_or_null(r.in_box_error);
    }
    j["trace"] = trace_json(r.trace);
    if (!r.improvements.empty()) j["improvements"] = trace_json(r.improvements);
    if (r.protocol) {
        const auto& p = *r.protocol;
        j["protocol"] = {{"name", p.name},
                         {"max_fes", p.max_fes},
                         {"threshold", p.threshold},
                         {"checkpoint_base", p.checkpoint_base == 0 ? json("D") : json(p.checkpoint_base)},
                         {"fe_term", p.fe_term > 0 ? json(p.fe_term) : json("not reached")}};
    }
    return j;
}

RunRecord record_from_json(const nlohmann::json& j) {
    try {
        RunRecord r;
        r.algorithm = j.at("algorithm").get<std::string>();
        r.optimizer = j.at("optimizer").get<std::string>();
        r.params = j.at("params").get<std::map<std::string, std::string>>();
        r.problem = j.at("problem").get<std::string>();
        r.problem_id = j.at("problem_id").get<std::string>();
        r.dim = j.at("dim").get<int>();
        r.run = j.at("run").get<int>();
        r.seed = seed_from_text(j.at("seed").get<std::string>());
        if (!j.at("optimum").is_null()) r.optimum = j["optimum"].get<double>();
        r.best_value = number_from(j.at("best_value"));
        r.error = number_from(j.at("error"));
        r.fes = j.at("fes").get<long long>();
        r.wall_seconds = j.at("wall_seconds").get<double>();
        for (const auto& v : j.at("best_point")) r.best_point.push_back(number_from(v));
        if (j.contains("best_in_box")) {  // optional: older run logs lack the three fields
            r.best_in_box = j["best_in_box"].get<bool>();
            r.in_box_best_value = number_from(j.at("in_box_best_value"));
            r.in_box_error = number_from(j.at("in_box_error"));
        }
        r.trace = trace_from(j.at("trace"));
        if (j.contains("improvements")) r.improvements = trace_from(j["improvements"]);
        if (j.contains("protocol")) {
            const json& p = j["protocol"];
            RunProtocol q;
            q.name = p.at("name").get<std::string>();
            q.max_fes = p.at("max_fes").get<long long>();
            q.threshold = p.at("threshold").get<double>();
            const json& b = p.at("checkpoint_base");
            q.checkpoint_base = b.is_string() ? 0 : b.get<int>();
            const json& t = p.at("fe_term");
            q.fe_term = t.is_string() ? 0 : t.get<long long>();
            r.protocol = q;
        }
        // What a record must satisfy (a hand-edited log is refused, not resumed)
        if (r.optimum && r.error < 0)
            throw std::invalid_argument(fmt::format("bad run record {}: error {} is negative (the best value {} lies "
                                                    "below the optimum {})", r.key(), r.error, r.best_value, *r.optimum));
        if (!is_error_of(r.error, r.best_value, r.optimum))
            throw std::invalid_argument(fmt::format("bad run record {}: error {} is not best_value - optimum = {}",
                                                    r.key(), r.error, r.optimum ? r.best_value - *r.optimum : r.best_value));
        return r;
    } catch (const json::exception& e) {
        throw std::invalid_argument(fmt::format("bad run record: {}", e.what()));
    }
}

RunLogContents read_run_log(const std::filesystem::path& file) {
    RunLogContents c;
    std::ifstream in(file, std::ios::binary);
    if (!in) return c;
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    std::size_t pos = 0;
    int line = 0;
    while (pos < text.size()) {
        ++line;
        const auto nl = text.find('\n', pos);
        const bool last = nl == std::string::npos || nl + 1 == text.size();
        const std::string s = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
        if (nl == std::string::npos) {  // no newline: a write that did not finish
            c.torn_tail = true;
            break;
        }
        if (!s.empty()) {
            json j;
            try {
                j = analysis::parse_json(s, fmt::format("{}:{}", file.string(), line));
            } catch (const std::exception&) {
                if (last) {  // a torn write followed by a newline from nowhere is still the tail
                    c.torn_tail = true;
                    break;
                }
                throw;
            }
            try {
                c.records.push_back(record_from_json(j));  // a whole line with a bad record is no torn write
            } catch (const std::exception& e) {
                throw std::runtime_error(fmt::format("{}:{}: {}", file.string(), line, e.what()));
            }
        }
        pos = nl + 1;
        c.valid_bytes = pos;
    }
    return c;
}

RunLogWriter::RunLogWriter(const std::filesystem::path& file) : file_(file) {
    const auto contents = read_run_log(file);
    if (contents.torn_tail) std::filesystem::resize_file(file, contents.valid_bytes);
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw std::runtime_error(fmt::format("cannot open {} for appending: {}", file.string(), std::strerror(errno)));
}

RunLogWriter::~RunLogWriter() {
    if (fd_ >= 0) ::close(fd_);
}

void RunLogWriter::append(const RunRecord& r) {
    const std::string line = record_to_json(r).dump() + "\n";
    {
        std::lock_guard lock(mutex_);
        std::size_t done = 0;
        while (done < line.size()) {
            const auto n = ::write(fd_, line.data() + done, line.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0)
                throw std::runtime_error(fmt::format("cannot write to {}: {}", file_.string(), std::strerror(errno)));
            done += static_cast<std::size_t>(n);
        }
    }
    if (::fdatasync(fd_) != 0)
        throw std::runtime_error(fmt::format("cannot sync {}: {}", file_.string(), std::strerror(errno)));
}

}  // namespace mh
