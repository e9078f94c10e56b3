#include "experiments/suites/problems.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace mh {

SuiteRegistry& SuiteRegistry::instance() {
    static SuiteRegistry r;
    return r;
}

bool SuiteRegistry::add(SuiteInfo info) {
    for (const auto& s : suites_)
        if (s.name == info.name) {
            std::fprintf(stderr, "mhbench: suite '%s' registered twice\n", info.name.c_str());
            std::abort();
        }
    suites_.push_back(std::move(info));
    return true;
}

const SuiteInfo& SuiteRegistry::get(std::string_view name) const {
    for (const auto& s : suites_)
        if (s.name == name) return s;
    std::vector<std::string> names;
    for (const auto* s : all()) names.push_back(s->name);
    throw std::invalid_argument(fmt::format("unknown problem suite '{}' (suites: {})", name, fmt::join(names, ", ")));
}

std::vector<const SuiteInfo*> SuiteRegistry::all() const {
    std::vector<const SuiteInfo*> v;
    for (const auto& s : suites_) v.push_back(&s);
    return v;
}

std::pair<std::string, std::string> split_problem_id(std::string_view id) {
    const auto colon = id.find(':');
    if (colon == std::string_view::npos || colon == 0 || colon + 1 == id.size())
        throw std::invalid_argument(fmt::format("problem '{}': expected SUITE:FUNCTION, e.g. cec2022:F6", id));
    return {std::string(id.substr(0, colon)), std::string(id.substr(colon + 1))};
}

std::unique_ptr<Problem> make_problem(std::string_view id, int dim, const ProblemOptions& options) {
    auto [suite, function] = split_problem_id(id);
    const auto& info = SuiteRegistry::instance().get(suite);
    bool known = false;
    for (const auto& f : info.functions) known = known || f == function;
    if (!known)
        throw std::invalid_argument(fmt::format("problem '{}': suite {} has no function '{}' (functions: {})", id,
                                                suite, function, fmt::join(info.functions, ", ")));
    return info.make(function, dim, options);
}

}  // namespace mh
