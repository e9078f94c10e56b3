// `mhbench list problems`.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/suites/problems.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

void setup(CLI::App& app) {
    CLI::App* list = subcommand(app, "list", "List registered algorithms or problems");
    list->require_subcommand(1);
    auto* problems = list->add_subcommand("problems", "Every problem suite, its functions and dimensions");
    problems->callback([] {
        for (const auto* s : SuiteRegistry::instance().all()) {
            fmt::print("{}: {}\n", s->name, s->description);
            for (const auto& f : s->functions) {
                std::vector<int> dims;
                for (int d : s->dimensions)
                    if (s->defined(f, d)) dims.push_back(d);
                if (s->dimensions.empty()) fmt::print("  {}:{}\n", s->name, f);
                else fmt::print("  {}:{}  D = {}\n", s->name, f, fmt::join(dims, ", "));
            }
        }
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(problems, 11, mh::cli::setup)
