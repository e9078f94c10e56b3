#include "experiments/competition/sidecar.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/io/json_input.hpp"
#include "experiments/study/competition_protocol.hpp"

namespace mh::competition {

using nlohmann::json;

std::string Sidecar::summary() const {
    return fmt::format("{} ({}), maxFES 200,000 / 1,000,000, stop at error <= 1e-8 with FEterm, recording points base "
                       "{}, {} seeds, {} runs, {} files, mhbench {} {}",
                       protocol, registry_name, checkpoint_base == 10 ? "10" : "D",
                       competition_seeds ? "competition" : "other", runs_per_cell, number_format, mhbench_version,
                       git_commit.substr(0, 12));
}

bool valid_entry_name(std::string_view name) {
    if (name.empty()) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) return false;
    return true;
}

json sidecar_to_json(const Sidecar& s) {
    json j;
    j["format"] = kSidecarFormat;
    j["entry"] = s.entry;
    j["label"] = s.label;
    j["registry_name"] = s.registry_name;
    j["params"] = s.params;
    j["population"] = s.population;
    j["protocol"] = s.protocol;
    json mf = json::object();
    for (const auto& [d, v] : s.max_fes) mf[std::to_string(d)] = v;
    j["max_fes"] = mf;
    j["threshold"] = s.threshold;
    j["stop_at_threshold"] = s.stop_at_threshold;
    j["feterm_recorded"] = s.feterm_recorded;
    j["checkpoint_base"] = s.checkpoint_base == 10 ? json(10) : json("D");
    j["seed_rule"] = s.competition_seeds ? "cec2022: Rand_Seeds[((D/10) F 30 + r - 30) mod 1000], r = 1..30"
                                         : "study";
    j["runs_per_cell"] = s.runs_per_cell;
    j["number_format"] = s.number_format;
    j["study"] = s.study;
    j["mhbench_version"] = s.mhbench_version;
    j["git_commit"] = s.git_commit;
    if (!s.initialisation.empty()) j["initialisation"] = s.initialisation;
    if (s.best_outside_box) {
        json b = json::object();
        for (int d = 0; d < 2; ++d) b[std::to_string(kDims[static_cast<std::size_t>(d)])] = (*s.best_outside_box)[static_cast<std::size_t>(d)];
        j["best_outside_box"] = b;
    }
    if (s.in_box_error) {
        json b = json::object();
        for (std::size_t d = 0; d < s.in_box_error->size(); ++d) {
            json per_f = json::object();
            const auto& cells = (*s.in_box_error)[d];
            for (std::size_t f = 0; f < cells.size(); ++f) {
                json runs = json::array();
                for (double v : cells[f]) runs.push_back(std::isfinite(v) ? json(v) : json(nullptr));
                per_f[fmt::format("F{}", f + 1)] = runs;
            }
            b[std::to_string(kDims[d])] = per_f;
        }
        j["in_box_error"] = b;
    }
    return j;
}

Sidecar sidecar_from_json(const json& j, const std::string& source) {
    const auto need = [&](const char* key) -> const json& {
        if (!j.is_object() || !j.contains(key)) throw std::runtime_error(fmt::format("{}: field '{}' is missing", source, key));
        return j[key];
    };
    try {
        if (need("format").get<std::string>() != kSidecarFormat)
            throw std::runtime_error(fmt::format("{}: field 'format': '{}', expected '{}'", source,
                                                 j["format"].get<std::string>(), kSidecarFormat));
        Sidecar s;
        s.entry = need("entry").get<std::string>();
        s.label = j.value("label", std::string());
        s.registry_name = need("registry_name").get<std::string>();
        if (j.contains("params")) s.params = j["params"].get<std::map<std::string, std::string>>();
        s.population = j.value("population", 0);
        s.protocol = need("protocol").get<std::string>();
        for (const auto& [k, v] : need("max_fes").items()) s.max_fes[std::stoi(k)] = v.get<long long>();
        s.threshold = need("threshold").get<double>();
        s.stop_at_threshold = need("stop_at_threshold").get<bool>();
        s.feterm_recorded = need("feterm_recorded").get<bool>();
        const auto& cb = need("checkpoint_base");
        s.checkpoint_base = cb.is_string() && cb.get<std::string>() == "D" ? 0 : cb.get<int>();
        s.competition_seeds = need("seed_rule").get<std::string>().starts_with("cec2022");
        s.runs_per_cell = need("runs_per_cell").get<int>();
        s.number_format = j.value("number_format", std::string("%16.7e"));
        s.study = j.value("study", std::string());
        s.mhbench_version = j.value("mhbench_version", std::string());
        s.git_commit = j.value("git_commit", std::string());
        s.initialisation = j.value("initialisation", std::string());
        if (j.contains("best_outside_box")) {
            std::vector<std::vector<int>> b(2);
            for (int d = 0; d < 2; ++d) {
                const auto key = std::to_string(kDims[static_cast<std::size_t>(d)]);
                if (j["best_outside_box"].contains(key)) b[static_cast<std::size_t>(d)] = j["best_outside_box"][key].get<std::vector<int>>();
            }
            s.best_outside_box = b;
        }
        if (j.contains("in_box_error")) {
            std::vector<std::vector<std::vector<double>>> b(2);
            for (int d = 0; d < 2; ++d) {
                const auto key = std::to_string(kDims[static_cast<std::size_t>(d)]);
                if (!j["in_box_error"].contains(key)) continue;
                for (int f = 1; f <= kFunctions; ++f) {
                    const auto fk = fmt::format("F{}", f);
                    const auto& runs = j["in_box_error"][key].at(fk);
                    if (!runs.is_array() || runs.size() != static_cast<std::size_t>(kRuns))
                        throw std::runtime_error(fmt::format("{}: field 'in_box_error.{}.{}': expected {} values", source,
                                                             key, fk, kRuns));
                    std::vector<double> v;
                    for (const auto& x : runs) v.push_back(x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>());
                    b[static_cast<std::size_t>(d)].push_back(std::move(v));
                }
            }
            s.in_box_error = b;
        }
        return s;
    } catch (const json::exception& e) {
        throw std::runtime_error(fmt::format("{}: {}", source, e.what()));
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(fmt::format("{}: {}", source, e.what()));
    }
}

Sidecar read_sidecar(const std::filesystem::path& file) {
    auto s = sidecar_from_json(analysis::load_json_file(file, analysis::kInputFileLimits), file.string());
    const auto fn = file.filename().string();
    if (fn != s.entry + std::string(kSidecarSuffix))
        throw std::runtime_error(fmt::format("{}: field 'entry' is '{}', but the file is named for '{}'", file.string(),
                                             s.entry, fn.substr(0, fn.size() - kSidecarSuffix.size())));
    return s;
}

void check_sidecar(const Sidecar& s, bool allow_other_seeds) {
    const auto who = fmt::format("entry '{}'", s.entry);
    if (s.protocol != kProtocolName)
        throw std::runtime_error(fmt::format("{}: side-car protocol '{}', expected '{}'", who, s.protocol, kProtocolName));
    for (int dim : kDims) {
        const auto it = s.max_fes.find(dim);
        if (it != s.max_fes.end() && it->second != max_fes(dim))
            throw std::runtime_error(fmt::format("{}: side-car max_fes at D = {} is {}; the competition's budget is {}",
                                                 who, dim, it->second, max_fes(dim)));
        if (it == s.max_fes.end())
            throw std::runtime_error(fmt::format("{}: side-car max_fes has no value for D = {}", who, dim));
    }
    if (s.threshold != kThreshold)
        throw std::runtime_error(fmt::format("{}: side-car threshold {}; the competition's is 1e-8", who, s.threshold));
    if (!s.stop_at_threshold || !s.feterm_recorded)
        throw std::runtime_error(fmt::format(
            "{}: side-car stop_at_threshold = {}, feterm_recorded = {}: the runs did not stop at error <= 1e-8 "
            "and record FEterm (spec 1.3, 1.5)",
            who, s.stop_at_threshold, s.feterm_recorded));
    if (s.runs_per_cell != kRuns)
        throw std::runtime_error(fmt::format("{}: side-car runs_per_cell {}; the score needs exactly {}", who,
                                             s.runs_per_cell, kRuns));
    if (!s.competition_seeds && !allow_other_seeds)
        throw std::runtime_error(fmt::format("{}: the runs used other seeds than the competition's (spec 1.2); "
                                             "--allow-other-seeds scores them with a flag",
                                             who));
}

}  // namespace mh::competition
