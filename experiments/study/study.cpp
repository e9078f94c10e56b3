// The study file format: reading (every error names file, line and field),
// normalisation, validation, identity and tasks. One file on purpose, about 650
// lines: each field is read and checked in one place, next to the rules that
// read the others (the competition protocol lives apart, in
// competition_protocol.cpp; study growth in growth.cpp).
#include "experiments/study/study.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cec2022/cec2022.hpp"
#include "experiments/io/json_input.hpp"
#include "experiments/study/competition_protocol.hpp"
#include "experiments/study/seeding.hpp"
#include "optimizers/context.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/printable.hpp"

namespace mh {
namespace {

using nlohmann::json;

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

class Reader {
public:
    Reader(const std::string& source, const analysis::JsonLineMap* lines) : source_(source), lines_(lines) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        if (lines_ != nullptr)
            throw std::invalid_argument(fmt::format("{}:{}: field '{}': {}", source_, lines_->line(path),
                                                    path.empty() ? "(top level)" : path, what));
        throw std::invalid_argument(
            fmt::format("{}: field '{}': {}", source_, path.empty() ? "(top level)" : path, what));
    }

    void only_fields(const json& obj, const std::string& path, const std::vector<std::string>& allowed) const {
        if (!obj.is_object()) fail(path, "expected an object");
        for (const auto& [key, v] : obj.items())
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
                fail(child(path, key), analysis::unknown_field_message(key, allowed));
    }
    static std::string child(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    static std::string index(const std::string& path, std::size_t i) { return fmt::format("{}[{}]", path, i); }

    const json& required(const json& obj, const std::string& path, const std::string& key) const {
        if (!obj.contains(key)) fail(child(path, key), "missing (required)");
        return obj.at(key);
    }
    std::string text(const json& v, const std::string& path) const {
        if (!v.is_string()) fail(path, fmt::format("expected a string, got {}", v.dump()));
        return v.get<std::string>();
    }
    long long integer(const json& v, const std::string& path, long long lo, long long hi) const {
        long long x = 0;
        if (v.is_number_integer()) {
            if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
                fail(path, fmt::format("{} is out of range [{}, {}]", v.dump(), lo, hi));
            x = v.get<long long>();
        } else if (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>() &&
                   std::fabs(v.get<double>()) < 9e15) {
            x = static_cast<long long>(v.get<double>());
        } else {
            fail(path, fmt::format("expected an integer, got {}", v.dump()));
        }
        if (x < lo || x > hi) fail(path, fmt::format("{} is out of range [{}, {}]", x, lo, hi));
        return x;
    }
    double real(const json& v, const std::string& path) const {
        if (!v.is_number() || !std::isfinite(v.get<double>()))
            fail(path, fmt::format("expected a finite number, got {}", v.dump()));
        return v.get<double>();
    }
    std::string param_text(const json& v, const std::string& path) const {
        if (v.is_string()) return v.get<std::string>();
        if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
        if (v.is_number_integer()) return v.dump();
        if (v.is_number_float()) return fmt::format("{}", v.get<double>());
        fail(path, fmt::format("expected a string, number or boolean, got {}", v.dump()));
    }

    const std::string& source() const { return source_; }

private:
    const std::string& source_;
    const analysis::JsonLineMap* lines_;
};

// A list given with a repeated entry is refused rather than collapsed: the
// study would not be what its file says.
template <class T>
void refuse_repeats(const Reader& r, const std::string& path, const std::vector<T>& v) {
    for (std::size_t k = 0; k < v.size(); ++k)
        for (std::size_t m = 0; m < k; ++m)
            if (v[m] == v[k])
                r.fail(Reader::index(path, k), fmt::format("{} is given twice (entries {} and {})", v[k], m, k));
}

std::string substitute(std::string label, const std::string& function) {
    const std::string key = "{function}";
    for (auto pos = label.find(key); pos != std::string::npos; pos = label.find(key, pos + function.size()))
        label.replace(pos, key.size(), function);
    return label;
}

void check_label(const Reader& r, const std::string& path, const std::string& label) {
    if (label.empty()) r.fail(path, "a label must not be empty");
    for (char c : label)
        if (c == '/' || c == ',' || static_cast<unsigned char>(c) < 0x20)
            r.fail(path, fmt::format("label '{}' contains '{}' (labels may not contain '/', ',' or control characters)",
                                     printable(label), printable(std::string(1, c))));
}

Study parse(const json& j, const Reader& r, const std::string& default_name) {
    if (!j.is_object()) r.fail("", "expected an object (docs/studies.md)");
    if (j.contains("kind"))
        r.fail("kind", fmt::format("{} is not a kind of study this reader knows (UAV studies: \"uav-scenario\", "
                                   "\"uav-pursuit\"; a CEC-style study has no \"kind\")", printable(j["kind"].dump())));
    for (const char* uav : {"scenario", "missions", "uavs_per_mission", "evaluations", "trajectories"})
        if (j.contains(uav))
            r.fail(uav, fmt::format("'{}' is a field of UAV studies: a UAV study file needs \"kind\": \"uav-scenario\" "
                                    "or \"uav-pursuit\" (docs/uav-planner.md)", uav));
    r.only_fields(j, "", {"name", "description", "algorithms", "problems", "runs", "max_fes", "population", "seed",
                          "checkpoints", "record_improvements", "reference", "published", "protocol",
                          "checkpoint_base"});
    Study s;
    namespace comp = mh::competition;
    if (j.contains("protocol")) {
        s.protocol = r.text(j["protocol"], "protocol");
        if (s.protocol != comp::kProtocolName)
            r.fail("protocol", fmt::format("unknown protocol '{}' (known: {})", s.protocol, comp::kProtocolName));
        for (const char* f : {"max_fes", "checkpoints", "seed"})
            if (j.contains(f))
                r.fail(f, fmt::format("the protocol {} fixes the budgets (200,000 at D = 10, 1,000,000 at D = 20), "
                                      "the 16 recording points and the seeds (docs/cec2022-competition.md); remove "
                                      "\"{}\"",
                                      s.protocol, f));
        if (j.contains("checkpoint_base")) {
            const json& b = j["checkpoint_base"];
            if (b.is_string() && b.get<std::string>() == "D") s.checkpoint_base = 0;
            else if (b.is_number_integer() && b.get<long long>() == 10) s.checkpoint_base = 10;
            else r.fail("checkpoint_base", fmt::format("expected \"D\" (the report's rule, the default) or 10, got {}", b.dump()));
        }
    } else if (j.contains("checkpoint_base")) {
        r.fail("checkpoint_base", "only a study with \"protocol\": \"cec2022_competition\" has a checkpoint base");
    }
    const bool competition = !s.protocol.empty();
    s.name = j.contains("name") ? r.text(j["name"], "name") : default_name;
    if (j.contains("description")) s.description = r.text(j["description"], "description");

    const json& algos = r.required(j, "", "algorithms");
    if (!algos.is_array() || algos.empty()) r.fail("algorithms", "expected a non-empty array");
    std::set<std::string> labels;
    for (std::size_t i = 0; i < algos.size(); ++i) {
        const std::string path = Reader::index("algorithms", i);
        const json& a = algos[i];
        StudyAlgorithm alg;
        if (a.is_string()) {
            alg.name = a.get<std::string>();
        } else {
            r.only_fields(a, path, {"name", "label", "params", "max_fes", "population", "checkpoints"});
            if (competition)
                for (const char* f : {"max_fes", "checkpoints"})
                    if (a.contains(f))
                        r.fail(Reader::child(path, f),
                               fmt::format("the protocol {} fixes the budget and the recording points of every "
                                           "algorithm; remove \"{}\"",
                                           s.protocol, f));
            if (a.contains("max_fes"))
                alg.max_fes = r.integer(a["max_fes"], Reader::child(path, "max_fes"), 1, 1000000000000000LL);
            if (a.contains("population"))
                alg.population =
                    static_cast<int>(r.integer(a["population"], Reader::child(path, "population"), 1, 100000000));
            if (a.contains("checkpoints")) {
                const std::string cpath = Reader::child(path, "checkpoints");
                if (!alg.max_fes) r.fail(cpath, "own checkpoints need the algorithm's own \"max_fes\"");
                const json& c = a["checkpoints"];
                if (!c.is_array() || c.empty()) r.fail(cpath, "expected a non-empty array of evaluation counts");
                std::vector<long long> v;
                for (std::size_t k = 0; k < c.size(); ++k) v.push_back(r.integer(c[k], Reader::index(cpath, k), 1, *alg.max_fes));
                refuse_repeats(r, cpath, v);
                std::sort(v.begin(), v.end());
                v.erase(std::unique(v.begin(), v.end()), v.end());
                alg.checkpoints = std::move(v);
            } else if (alg.max_fes) {
                alg.checkpoints = default_checkpoints(*alg.max_fes);
            }
            alg.name = r.text(r.required(a, path, "name"), Reader::child(path, "name"));
            if (a.contains("params")) {
                const json& p = a["params"];
                if (!p.is_object()) r.fail(Reader::child(path, "params"), "expected an object of name: value");
                for (const auto& [k, v] : p.items())
                    alg.params[k] = r.param_text(v, Reader::child(Reader::child(path, "params"), k));
            }
            if (a.contains("label")) alg.label = r.text(a["label"], Reader::child(path, "label"));
        }
        if (alg.label.empty()) alg.label = alg.name;
        if (Registry::instance().find(alg.name) == nullptr)
            r.fail(Reader::child(path, "name"), fmt::format("unknown algorithm '{}' (registered: {})", printable(alg.name),
                                                            fmt::join(Registry::instance().names(), ", ")));
        check_label(r, Reader::child(path, "label"), alg.label);
        if (!labels.insert(alg.label).second)
            r.fail(path, fmt::format("algorithm label '{}' is used twice (give each variant its own \"label\")",
                                     alg.label));
        s.algorithms.push_back(std::move(alg));
    }

    static const json competition_problems =
        json::array({{{"suite", "cec2022"}, {"functions", "all"}, {"dims", json::array({10, 20})}}});
    const json& probs = competition && !j.contains("problems") ? competition_problems : r.required(j, "", "problems");
    if (!probs.is_array() || probs.empty()) r.fail("problems", "expected a non-empty array");
    std::set<std::string> plabels;
    for (std::size_t i = 0; i < probs.size(); ++i) {
        const std::string path = Reader::index("problems", i);
        const json& p = probs[i];
        r.only_fields(p, path, {"suite", "functions", "id", "dims", "bounds", "label"});
        std::vector<std::string> ids;  // "suite:function"
        std::vector<std::string> functions;
        bool all = false;
        std::string suite;
        if (p.contains("id")) {
            if (p.contains("suite") || p.contains("functions"))
                r.fail(Reader::child(path, "id"), "give either \"id\" or \"suite\" and \"functions\", not both");
            const std::string id = r.text(p["id"], Reader::child(path, "id"));
            try {
                auto [su, fn] = split_problem_id(id);
                suite = su;
                functions.push_back(fn);
            } catch (const std::invalid_argument& e) {
                r.fail(Reader::child(path, "id"), e.what());
            }
        } else {
            suite = r.text(r.required(p, path, "suite"), Reader::child(path, "suite"));
            const json& f = r.required(p, path, "functions");
            const std::string fpath = Reader::child(path, "functions");
            if (f.is_string() && f.get<std::string>() == "all") {
                all = true;
            } else if (f.is_array() && !f.empty()) {
                for (std::size_t k = 0; k < f.size(); ++k) functions.push_back(r.text(f[k], Reader::index(fpath, k)));
                std::vector<std::string> shown;
                for (const auto& fn : functions) shown.push_back("'" + printable(fn) + "'");
                refuse_repeats(r, fpath, shown);
            } else {
                r.fail(fpath, fmt::format("expected \"all\" or a non-empty array of function names, got {}", f.dump()));
            }
        }
        const SuiteInfo* info = nullptr;
        try {
            info = &SuiteRegistry::instance().get(suite);
        } catch (const std::invalid_argument& e) {
            r.fail(Reader::child(path, p.contains("id") ? "id" : "suite"), e.what());
        }
        if (all) functions = info->functions;
        for (std::size_t k = 0; k < functions.size(); ++k)
            if (std::find(info->functions.begin(), info->functions.end(), functions[k]) == info->functions.end())
                r.fail(p.contains("id") ? Reader::child(path, "id") : Reader::index(Reader::child(path, "functions"), k),
                       fmt::format("suite {} has no function '{}' (functions: {})", suite, functions[k],
                                   fmt::join(info->functions, ", ")));

        std::vector<int> dims;
        const json& d = r.required(p, path, "dims");
        const std::string dpath = Reader::child(path, "dims");
        if (d.is_number()) {
            dims.push_back(static_cast<int>(r.integer(d, dpath, 1, 1000000)));
        } else if (d.is_array() && !d.empty()) {
            for (std::size_t k = 0; k < d.size(); ++k)
                dims.push_back(static_cast<int>(r.integer(d[k], Reader::index(dpath, k), 1, 1000000)));
        } else {
            r.fail(dpath, fmt::format("expected a dimension or a non-empty array of dimensions, got {}", d.dump()));
        }
        refuse_repeats(r, dpath, dims);
        std::sort(dims.begin(), dims.end());
        if (competition) {
            if (suite != "cec2022")
                r.fail(Reader::child(path, p.contains("id") ? "id" : "suite"),
                       fmt::format("the protocol {} runs the cec2022 suite only (got {})", s.protocol, suite));
            for (std::size_t k = 0; k < dims.size(); ++k)
                if (dims[k] != 10 && dims[k] != 20)
                    r.fail(dpath, fmt::format("the protocol {} has D = 10 and 20 only (got {})", s.protocol, dims[k]));
            if (p.contains("bounds") && !p["bounds"].is_null())
                r.fail(Reader::child(path, "bounds"),
                       fmt::format("the protocol {} uses the official box [-100, 100]^D", s.protocol));
        }

        std::optional<std::pair<double, double>> bounds;
        if (p.contains("bounds") && !p["bounds"].is_null()) {
            const json& b = p["bounds"];
            const std::string bpath = Reader::child(path, "bounds");
            if (!b.is_array() || b.size() != 2) r.fail(bpath, fmt::format("expected [lower, upper], got {}", b.dump()));
            bounds = std::pair{r.real(b[0], Reader::index(bpath, 0)), r.real(b[1], Reader::index(bpath, 1))};
            if (!(bounds->first < bounds->second))
                r.fail(bpath, fmt::format("lower bound {} is not below upper bound {}", bounds->first, bounds->second));
        }
        std::string label_pattern;
        if (p.contains("label")) {
            label_pattern = r.text(p["label"], Reader::child(path, "label"));
            if (functions.size() > 1 && label_pattern.find("{function}") == std::string::npos)
                r.fail(Reader::child(path, "label"),
                       fmt::format("label '{}' is given for {} functions: it must contain {{function}}", label_pattern,
                                   functions.size()));
        }
        for (const auto& fn : functions) {
            // "all" skips the dimensions at which a function is not defined
            std::vector<int> fdims;
            for (int dim : dims)
                if (!all || !info->defined || info->defined(fn, dim)) fdims.push_back(dim);
            if (fdims.empty()) continue;
            StudyProblem sp;
            sp.id = suite + ":" + fn;
            sp.label = label_pattern.empty() ? fn : substitute(label_pattern, fn);
            sp.dims = std::move(fdims);
            sp.bounds = bounds;
            check_label(r, Reader::child(path, "label"), sp.label);
            if (!plabels.insert(sp.label).second)
                r.fail(path, fmt::format("problem label '{}' is used twice (give one entry a \"label\", e.g. "
                                         "\"{{function}}-wide\")", sp.label));
            s.problems.push_back(std::move(sp));
        }
    }
    if (s.problems.empty()) r.fail("problems", "no function is defined at the given dimensions");

    if (competition) {
        s.runs = comp::kRuns;
        if (j.contains("runs") && r.integer(j["runs"], "runs", 1, 1000000) != comp::kRuns)
            r.fail("runs", fmt::format("the protocol {} has exactly {} runs per function and dimension (got {})",
                                       s.protocol, comp::kRuns, j["runs"].dump()));
    } else {
        s.runs = static_cast<int>(r.integer(r.required(j, "", "runs"), "runs", 1, 1000000));
        s.max_fes = r.integer(r.required(j, "", "max_fes"), "max_fes", 1, 1000000000000000LL);
    }
    s.population = static_cast<int>(r.integer(r.required(j, "", "population"), "population", 1, 100000000));
    if (!competition) {
        const json& seed = r.required(j, "", "seed");
        if (seed.is_number_unsigned()) s.seed = seed.get<std::uint64_t>();
        else if (seed.is_number_integer() && seed.get<long long>() >= 0) s.seed = static_cast<std::uint64_t>(seed.get<long long>());
        else if (seed.is_string()) {
            try {
                s.seed = seed_from_text(seed.get<std::string>());
            } catch (const std::invalid_argument& e) {
                r.fail("seed", e.what());
            }
        } else r.fail("seed", fmt::format("expected a non-negative integer, got {}", seed.dump()));
    }
    if (competition) {
        // per dimension: checkpoints_of(study, algorithm, dim)
    } else if (j.contains("checkpoints") && !j["checkpoints"].is_null()) {
        const json& c = j["checkpoints"];
        if (!c.is_array() || c.empty()) r.fail("checkpoints", "expected a non-empty array of evaluation counts");
        for (std::size_t k = 0; k < c.size(); ++k)
            s.checkpoints.push_back(r.integer(c[k], Reader::index("checkpoints", k), 1, s.max_fes));
        refuse_repeats(r, "checkpoints", s.checkpoints);
        std::sort(s.checkpoints.begin(), s.checkpoints.end());
        s.checkpoints.erase(std::unique(s.checkpoints.begin(), s.checkpoints.end()), s.checkpoints.end());
    } else {
        s.checkpoints = default_checkpoints(s.max_fes);
    }
    if (j.contains("record_improvements")) {
        if (!j["record_improvements"].is_boolean()) r.fail("record_improvements", "expected true or false");
        s.record_improvements = j["record_improvements"].get<bool>();
    }
    if (j.contains("reference") && !j["reference"].is_null()) {
        s.reference = r.text(j["reference"], "reference");
        if (!labels.contains(s.reference))
            r.fail("reference", fmt::format("'{}' is not an algorithm label of the study (labels: {})", s.reference,
                                            fmt::join(labels, ", ")));
    } else {
        s.reference = s.algorithms.front().label;
    }
    if (j.contains("published") && !j["published"].is_null()) {
        const json& pub = j["published"];
        const bool one = pub.is_object();
        if (!one && (!pub.is_array() || pub.empty()))
            r.fail("published", "expected an object {table, map, alpha, name} or a non-empty array of them");
        std::set<std::string> names;
        for (std::size_t k = 0; k < (one ? 1 : pub.size()); ++k) {
            const std::string path = one ? std::string("published") : Reader::index("published", k);
            const json& e = one ? pub : pub[k];
            r.only_fields(e, path, {"table", "map", "alpha", "name"});
            PublishedRequest q;
            q.table = r.text(r.required(e, path, "table"), Reader::child(path, "table"));
            if (q.table.empty()) r.fail(Reader::child(path, "table"), "must not be empty");
            if (e.contains("map")) {
                q.map = r.text(e["map"], Reader::child(path, "map"));
                std::map<std::string, std::string> map;
                try {
                    map = parse_label_map(q.map);
                } catch (const std::invalid_argument& err) {
                    r.fail(Reader::child(path, "map"), err.what());
                }
                for (const auto& [ours, theirs] : map)
                    if (!labels.contains(ours))
                        r.fail(Reader::child(path, "map"), fmt::format("'{}' is not an algorithm label of the study (labels: {})",
                                                                       ours, fmt::join(labels, ", ")));
            }
            if (e.contains("alpha")) {
                q.alpha = r.real(e["alpha"], Reader::child(path, "alpha"));
                if (!(q.alpha > 0 && q.alpha < 1)) r.fail(Reader::child(path, "alpha"), "must lie in (0, 1)");
            }
            if (e.contains("name")) {
                q.name = r.text(e["name"], Reader::child(path, "name"));
                if (q.name.empty() || !std::all_of(q.name.begin(), q.name.end(), [](char c) {
                        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
                    }))
                    r.fail(Reader::child(path, "name"), fmt::format("'{}' is not a file stem (letters, digits, '_', '-')", q.name));
                if (q.name == "report" || q.name == "study" || q.name == "statistics")
                    r.fail(Reader::child(path, "name"), fmt::format("'{}' would overwrite the study's own {}.json", q.name, q.name));
            }
            if (!names.insert(q.name).second)
                r.fail(Reader::child(path, "name"), fmt::format("two comparisons named '{}' (give each its own name)", q.name));
            s.published.push_back(std::move(q));
        }
    }
    return s;
}

// Every run of a problem whose values overflow on its box ends with no value
// (and a report nothing can read): refuse the box up front. The probes are
// the box's centre, its two extreme corners and an alternating corner, where
// polynomial-like functions are largest.
void check_finite_on_box(const Problem& p) {
    const auto n = static_cast<std::size_t>(p.dim());
    std::vector<std::pair<std::string, std::vector<double>>> probes(4, {"", std::vector<double>(n)});
    probes[0].first = "the centre";
    probes[1].first = "the lower corner";
    probes[2].first = "the upper corner";
    probes[3].first = "the alternating corner (lower, upper, ...)";
    for (std::size_t j = 0; j < n; ++j) {
        const double lo = p.lower()[j], hi = p.upper()[j];
        probes[0].second[j] = lo + 0.5 * (hi - lo);
        probes[1].second[j] = lo;
        probes[2].second[j] = hi;
        probes[3].second[j] = j % 2 == 0 ? lo : hi;
    }
    for (const auto& [where, x] : probes) {
        const double f = p.evaluate(x);
        if (!std::isfinite(f))
            throw std::invalid_argument(fmt::format(
                "the box [{}, {}]{} is too wide: the function's value at {} is {}, beyond a double, so no run "
                "could give a result (supported: a box on which the function's values are finite)",
                p.lower()[0], p.upper()[0], n > 1 ? " in every coordinate" : "", where, f));
    }
}

}  // namespace

std::map<std::string, std::string> parse_label_map(const std::string& text) {
    std::map<std::string, std::string> out;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string entry = trim(text.substr(start, comma - start));
        start = comma + 1;
        if (entry.empty()) continue;
        const std::size_t eq = entry.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == entry.size())
            throw std::invalid_argument(fmt::format("--map: \"{}\" is not of the form ours=theirs", entry));
        const std::string ours = trim(entry.substr(0, eq)), theirs = trim(entry.substr(eq + 1));
        if (out.count(ours)) throw std::invalid_argument(fmt::format("--map: \"{}\" is mapped twice", ours));
        out[ours] = theirs;
    }
    return out;
}


Study parse_study(const std::string& text, const std::string& source) {
    json j;
    analysis::JsonLineMap lines;
    try {
        j = analysis::parse_json(text, source, analysis::kInputFileLimits, &lines);
    } catch (const std::runtime_error& e) {
        throw std::invalid_argument(e.what());
    }
    const Reader r(source, &lines);
    std::string stem = std::filesystem::path(source).stem().string();
    return parse(j, r, stem.empty() ? std::string("study") : stem);
}

Study load_study(const std::filesystem::path& file) {
    std::string text;
    try {
        text = analysis::read_input_file(file, analysis::kInputFileLimits.max_bytes);
    } catch (const std::runtime_error& e) {
        throw std::invalid_argument(fmt::format("cannot read the study file: {}", e.what()));
    }
    return parse_study(text, file.string());
}

nlohmann::json study_to_json(const Study& s) {
    json j = json::object();
    j["name"] = s.name;
    if (!s.description.empty()) j["description"] = s.description;
    j["algorithms"] = json::array();
    for (const auto& a : s.algorithms) {
        json params = json::object();
        for (const auto& [k, v] : a.params) params[k] = v;
        json e = {{"label", a.label}, {"name", a.name}, {"params", params}};
        if (a.max_fes) e["max_fes"] = *a.max_fes;
        if (a.population) e["population"] = *a.population;
        if (a.checkpoints) e["checkpoints"] = *a.checkpoints;
        j["algorithms"].push_back(std::move(e));
    }
    j["problems"] = json::array();
    for (const auto& p : s.problems) {
        json b = p.bounds ? json::array({p.bounds->first, p.bounds->second}) : json(nullptr);
        j["problems"].push_back({{"label", p.label}, {"id", p.id}, {"dims", p.dims}, {"bounds", b}});
    }
    j["runs"] = s.runs;
    if (!s.protocol.empty()) {
        j["protocol"] = s.protocol;
        j["checkpoint_base"] = s.checkpoint_base == 0 ? json("D") : json(s.checkpoint_base);
    } else {
        j["max_fes"] = s.max_fes;
        j["seed"] = s.seed;
        j["checkpoints"] = s.checkpoints;
    }
    j["population"] = s.population;
    j["record_improvements"] = s.record_improvements;
    j["reference"] = s.reference;
    if (!s.published.empty()) {
        j["published"] = json::array();
        for (const auto& q : s.published)
            j["published"].push_back({{"table", q.table}, {"map", q.map}, {"alpha", q.alpha}, {"name", q.name}});
    }
    return j;
}

nlohmann::json study_identity(const Study& s) {
    json j = study_to_json(s);
    j.erase("published");
    return j;
}

Study study_from_json(const nlohmann::json& j, const std::string& source) {
    const Reader r(source, nullptr);
    return parse(j, r, "study");
}

ProblemOptions problem_options(const StudyProblem& problem, const ProblemOptions& base) {
    ProblemOptions o = base;
    if (problem.bounds) o.bounds = problem.bounds;
    return o;
}

void validate_study(const Study& s, const ProblemOptions& options) {
    for (const auto& a : s.algorithms) {
        const auto& info = Registry::instance().get(a.name);
        try {
            Params p(info.name, info.params, a.params);
            (void)info.make(p);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(fmt::format("study {}: algorithm '{}': {}", s.name, a.label, e.what()));
        }
        if (population_of(s, a) < info.min_population)
            throw std::invalid_argument(fmt::format("study {}: algorithm '{}' ({}) needs a population of at least {} "
                                                    "(the study gives it {})",
                                                    s.name, a.label, info.name, info.min_population, population_of(s, a)));
        if (!s.protocol.empty()) continue;
        const auto& c = checkpoints_of(s, a);
        if (c.empty() || c.front() < 1 || c.back() > budget_of(s, a))
            throw std::invalid_argument(fmt::format("study {}: algorithm '{}': checkpoints must lie in [1, max_fes = {}]",
                                                    s.name, a.label, budget_of(s, a)));
    }
    for (const auto& p : s.problems)
        for (int d : p.dims) {
            try {
                auto prob = make_problem(p.id, d, problem_options(p, options));
                if (prob->dim() != d)
                    throw std::invalid_argument(fmt::format("the suite made a problem of dimension {}", prob->dim()));
                check_finite_on_box(*prob);
            } catch (const std::exception& e) {
                throw std::invalid_argument(
                    fmt::format("study {}: problem '{}' ({}) at D = {}: {}", s.name, p.label, p.id, d, e.what()));
            }
        }
    if (s.protocol.empty() && (s.checkpoints.empty() || s.checkpoints.front() < 1 || s.checkpoints.back() > s.max_fes))
        throw std::invalid_argument(fmt::format("study {}: checkpoints must lie in [1, max_fes = {}]", s.name, s.max_fes));
}

long long budget_of(const Study& s, const StudyAlgorithm& a, int dim) {
    return s.protocol.empty() ? budget_of(s, a) : competition::max_fes(dim);
}

std::vector<long long> checkpoints_of(const Study& s, const StudyAlgorithm& a, int dim) {
    if (s.protocol.empty()) return checkpoints_of(s, a);
    const auto p = competition::recording_points(dim, s.checkpoint_base);
    return {p.begin(), p.end()};
}

double target_error_of(const Study& s) {
    return s.protocol.empty() ? std::numeric_limits<double>::quiet_NaN() : competition::kThreshold;
}

namespace {

// The competition's seed table (input_data/Rand_Seeds.txt of the CEC2022
// data), read once.
const std::vector<std::uint64_t>& competition_seed_table() {
    static const std::vector<std::uint64_t> t =
        competition::read_rand_seeds(cec2022::resolve_data_dir() / "Rand_Seeds.txt");
    return t;
}

int cec2022_function_of(const std::string& id) {
    constexpr std::string_view prefix = "cec2022:F";
    if (!id.starts_with(prefix)) throw std::invalid_argument(fmt::format("{} is not a cec2022 problem", id));
    return std::stoi(id.substr(prefix.size()));
}

}  // namespace

long long budget_of(const Study& s, const StudyAlgorithm& a) { return a.max_fes.value_or(s.max_fes); }
int population_of(const Study& s, const StudyAlgorithm& a) { return a.population.value_or(s.population); }
const std::vector<long long>& checkpoints_of(const Study& s, const StudyAlgorithm& a) {
    return a.checkpoints ? *a.checkpoints : s.checkpoints;
}

std::vector<Task> expand_tasks(const Study& s) {
    std::vector<Task> tasks;
    for (int a = 0; a < static_cast<int>(s.algorithms.size()); ++a)
        for (int p = 0; p < static_cast<int>(s.problems.size()); ++p)
            for (int d : s.problems[static_cast<std::size_t>(p)].dims)
                for (int r = 0; r < s.runs; ++r)
                    tasks.push_back({a, p, d, r,
                                     s.protocol.empty()
                                         ? task_seed(s.seed, s.algorithms[static_cast<std::size_t>(a)].label,
                                                     s.problems[static_cast<std::size_t>(p)].label, d, r)
                                         : competition::competition_seed(
                                               competition_seed_table(), d,
                                               cec2022_function_of(s.problems[static_cast<std::size_t>(p)].id), r + 1)});
    return tasks;
}

std::string task_group_key(const Study& s, const Task& t) {
    return fmt::format("{}/{}/{}", s.algorithms[static_cast<std::size_t>(t.algorithm)].label,
                       s.problems[static_cast<std::size_t>(t.problem)].label, t.dim);
}

}  // namespace mh
