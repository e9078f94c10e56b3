#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "optimizers/optimizer.hpp"

namespace mh {

void run_optimizer(Optimizer& opt, EvalContext& ctx) {
    try {
        opt.minimise(ctx);
    } catch (const BudgetExhausted&) {
        // the normal end of a run that did not stop by itself
    }
    ctx.finish();
}

Registry& Registry::instance() {
    static Registry registry;
    return registry;
}

bool Registry::add(AlgorithmInfo info) {
    if (find(info.name) != nullptr) {
        std::fprintf(stderr, "mhbench: optimizer '%s' registered twice\n", info.name.c_str());
        std::abort();
    }
    algorithms_.push_back(std::move(info));
    return true;
}

const AlgorithmInfo* Registry::find(std::string_view name) const {
    for (const auto& a : algorithms_)
        if (a.name == name) return &a;
    return nullptr;
}

const AlgorithmInfo& Registry::get(std::string_view name) const {
    if (const auto* a = find(name)) return *a;
    throw std::invalid_argument(
        fmt::format("unknown algorithm '{}' (registered: {})", name, fmt::join(names(), ", ")));
}

std::vector<const AlgorithmInfo*> Registry::all() const {
    std::vector<const AlgorithmInfo*> v;
    for (const auto& a : algorithms_) v.push_back(&a);
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->name < b->name; });
    return v;
}

std::vector<std::string> Registry::names() const {
    std::vector<std::string> v;
    for (const auto* a : all()) v.push_back(a->name);
    return v;
}

std::unique_ptr<Optimizer> Registry::create(std::string_view name,
                                            const std::map<std::string, std::string>& overrides) const {
    const auto& info = get(name);
    return info.make(Params(info.name, info.params, overrides));
}

}  // namespace mh
