// The mhbench command-line entry point. Subcommands live in tools/cmd_*.cpp.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <utility>
#include <vector>

#include "tools/command.hpp"

namespace mh::cli {
namespace {
std::vector<std::pair<int, CommandSetup>>& commands() {
    static std::vector<std::pair<int, CommandSetup>> c;
    return c;
}
}  // namespace

bool register_command(int order, CommandSetup setup) {
    commands().emplace_back(order, std::move(setup));
    return true;
}

void setup_all(CLI::App& app) {
    auto& c = commands();
    std::stable_sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [order, setup] : c) setup(app);
}
}  // namespace mh::cli

int main(int argc, char** argv) {
    CLI::App app{"mhbench: a research framework for metaheuristics (CEC2022, UAV path planning)"};
    app.require_subcommand(1);
    mh::cli::setup_all(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const mh::cli::ExitCode& e) {
        return e.code;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mhbench: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
