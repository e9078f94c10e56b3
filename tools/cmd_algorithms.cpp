// `mhbench list algorithms` and `mhbench describe NAME`.
#include <fmt/format.h>

#include "optimizers/optimizer.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

void print_params(const AlgorithmInfo& a, const char* indent) {
    for (const auto& p : a.params)
        fmt::print("{}{} ({}, default {}, allowed {}): {}\n", indent, p.name, p.type_name(), p.default_value,
                   p.range_text(), p.help);
}

void setup(CLI::App& app) {
    CLI::App* list = subcommand(app, "list", "List registered algorithms or problems");
    list->require_subcommand(1);
    auto* algos = list->add_subcommand("algorithms", "Name, description, reference and parameters of every optimizer");
    algos->callback([] {
        for (const auto* a : Registry::instance().all()) {
            fmt::print("{}\n  {}\n  reference: {}\n", a->name, a->description, a->reference);
            if (a->params.empty()) fmt::print("  parameters: none\n");
            else {
                fmt::print("  parameters:\n");
                print_params(*a, "    ");
            }
        }
    });

    auto* describe = app.add_subcommand("describe", "Show one optimizer in full");
    static std::string name;
    describe->add_option("name", name, "Algorithm name (see `mhbench list algorithms`)")->required();
    describe->callback([] {
        const auto& a = Registry::instance().get(name);
        fmt::print("{}\n\n{}\n\nReference: {}\n", a.name, a.description, a.reference);
        fmt::print("Minimum population: {}\n", a.min_population);
        fmt::print("Evaluates outside the bounds: {}\n", a.may_evaluate_outside_bounds ? "may" : "never");
        fmt::print("Budget: {}\n", a.budget_note.empty() ? "spends exactly max_fes" : a.budget_note);
        fmt::print("\nParameters:\n");
        if (a.params.empty()) fmt::print("  none\n");
        print_params(a, "  ");
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(algorithms, 10, mh::cli::setup)
