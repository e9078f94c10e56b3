// The optimizer contract and the registry.
//
// An optimizer is a class with a constructor taking its validated Params and
// one entry point, minimise(EvalContext&), that spends the context's budget.
// It keeps no state between runs that affects results, does no logging and no
// file I/O, and draws every random number from ctx.rng().
//
// Registration is one line in the optimizer's own source file:
//
//     class MyOpt final : public mh::Optimizer {
//     public:
//         static mh::AlgorithmInfo info();          // name, description, params
//         explicit MyOpt(const mh::Params& p);
//         void minimise(mh::EvalContext& ctx) override;
//     };
//     MH_REGISTER_OPTIMIZER(MyOpt)        // inside namespace mh
//
// See docs/adding-an-optimizer.md.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "optimizers/context.hpp"
#include "optimizers/params.hpp"

namespace mh {

class Optimizer {
public:
    virtual ~Optimizer() = default;
    virtual void minimise(EvalContext& ctx) = 0;
};

// Runs `opt` on `ctx` to its end: calls minimise(), treats BudgetExhausted as
// the normal end of the run, then ctx.finish(). The one way the harness, the
// planner and the tests run an optimizer.
void run_optimizer(Optimizer& opt, EvalContext& ctx);

struct AlgorithmInfo {
    std::string name;         // registry key, e.g. "SiMIDCS"
    std::string description;  // one line
    std::string reference;    // the paper (and the reference code followed)
    std::vector<ParamSpec> params;
    int min_population = 1;   // smaller requested populations are rejected
    // True where the spec lets the algorithm evaluate points outside the bounds.
    bool may_evaluate_outside_bounds = false;
    // Empty if the algorithm spends exactly max_fes; otherwise why it may stop short.
    std::string budget_note;
    std::function<std::unique_ptr<Optimizer>(const Params&)> make;
};

class Registry {
public:
    static Registry& instance();

    // Adds an algorithm; a second one with the same name is a programming error (aborts).
    bool add(AlgorithmInfo info);

    const AlgorithmInfo* find(std::string_view name) const;
    // Throws std::invalid_argument naming the registered algorithms.
    const AlgorithmInfo& get(std::string_view name) const;
    std::vector<const AlgorithmInfo*> all() const;  // sorted by name
    std::vector<std::string> names() const;

    // get(name), validated Params from the overrides, then make().
    std::unique_ptr<Optimizer> create(std::string_view name,
                                      const std::map<std::string, std::string>& overrides = {}) const;

private:
    std::deque<AlgorithmInfo> algorithms_;  // stable addresses
};

}  // namespace mh

#define MH_REGISTER_OPTIMIZER(Class)                                                          \
    namespace {                                                                               \
    [[maybe_unused]] const bool mh_registered_##Class = ::mh::Registry::instance().add([] {  \
        ::mh::AlgorithmInfo info = Class::info();                                             \
        info.make = [](const ::mh::Params& p) -> std::unique_ptr<::mh::Optimizer> {           \
            return std::make_unique<Class>(p);                                                \
        };                                                                                    \
        return info;                                                                          \
    }());                                                                                     \
    }
