#include "experiments/study/growth.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/study/seeding.hpp"
#include "optimizers/optimizer.hpp"

namespace mh {
namespace {

using nlohmann::json;

// Where two settings objects differ, as "field: X in A, Y in B".
void compare(const json& a, const json& b, const std::string& path, const std::string& a_name,
             const std::string& b_name) {
    if (a == b) return;
    if (a.is_object() && b.is_object()) {
        for (const auto& [k, v] : a.items())
            compare(v, b.contains(k) ? b[k] : json(), path + "." + k, a_name, b_name);
        for (const auto& [k, v] : b.items())
            if (!a.contains(k)) compare(json(), v, path + "." + k, a_name, b_name);
        return;
    }
    auto text = [](const json& v) { return v.is_null() ? std::string("(none)") : v.dump(); };
    throw std::invalid_argument(fmt::format(
        "field '{}': {} in {}, {} in {}: the runs already made would no longer be runs of this study (use another "
        "label for a changed setting, or another --out directory)",
        path, text(a), a_name, text(b), b_name));
}

}  // namespace

json task_settings(const Study& s) {
    json j;
    j["seed"] = seed_to_hex(s.seed);
    j["record_improvements"] = s.record_improvements;
    j["algorithms"] = json::object();
    for (const auto& a : s.algorithms) {
        json params = json::object();
        if (const auto* info = Registry::instance().find(a.name)) {
            const Params full(info->name, info->params, a.params);
            for (const auto& [k, v] : full.as_text()) params[k] = v;
        } else {
            for (const auto& [k, v] : a.params) params[k] = v;
        }
        j["algorithms"][a.label] = {{"optimizer", a.name},
                                    {"params", params},
                                    {"max_fes", budget_of(s, a)},
                                    {"population", population_of(s, a)},
                                    {"checkpoints", checkpoints_of(s, a)}};
    }
    j["problems"] = json::object();
    for (const auto& p : s.problems) {
        json bounds;
        if (p.bounds) bounds = {p.bounds->first, p.bounds->second};
        j["problems"][p.label] = {{"id", p.id}, {"bounds", bounds}};
    }
    return j;
}

json union_settings(const json& a, const json& b, const std::string& a_name, const std::string& b_name) {
    for (const char* k : {"seed", "record_improvements"})
        compare(a.value(k, json()), b.value(k, json()), k, a_name, b_name);
    json out = a;
    for (const char* group : {"algorithms", "problems"}) {
        const json labels = b.value(group, json::object());  // a copy: items() must not outlive it
        for (const auto& [label, v] : labels.items()) {
            if (out[group].contains(label))
                compare(out[group][label], v, std::string(group) + "." + label, a_name, b_name);
            else
                out[group][label] = v;
        }
    }
    return out;
}

Study union_study(const std::vector<Study>& studies, const std::vector<std::string>& names) {
    if (studies.empty()) throw std::invalid_argument("union of no studies");
    json settings = task_settings(studies.front());
    for (std::size_t k = 1; k < studies.size(); ++k)
        settings = union_settings(settings, task_settings(studies[k]), names.front(), names[k]);
    Study u = studies.front();
    u.algorithms.clear();
    u.problems.clear();
    for (const auto& s : studies) {
        u.runs = std::max(u.runs, s.runs);
        for (const auto& a : s.algorithms) {
            if (std::any_of(u.algorithms.begin(), u.algorithms.end(), [&](const auto& b) { return b.label == a.label; }))
                continue;
            StudyAlgorithm own = a;
            own.max_fes = budget_of(s, a);
            own.population = population_of(s, a);
            own.checkpoints = checkpoints_of(s, a);
            if (*own.max_fes == u.max_fes && own.checkpoints == u.checkpoints) own.max_fes.reset(), own.checkpoints.reset();
            if (*own.population == u.population) own.population.reset();
            u.algorithms.push_back(std::move(own));
        }
        for (const auto& p : s.problems) {
            auto it = std::find_if(u.problems.begin(), u.problems.end(), [&](const auto& q) { return q.label == p.label; });
            if (it == u.problems.end()) {
                u.problems.push_back(p);
                continue;
            }
            for (int d : p.dims)
                if (std::find(it->dims.begin(), it->dims.end(), d) == it->dims.end()) it->dims.push_back(d);
            std::sort(it->dims.begin(), it->dims.end());
        }
    }
    return u;
}

}  // namespace mh
