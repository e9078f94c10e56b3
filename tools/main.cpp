// The mhbench command-line entry point. Subcommands live in tools/cmd_*.cpp.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "optimizers/printable.hpp"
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

namespace {

// `mhbench frobnicate` or `mhbench list foo`: the word where a subcommand was
// expected and none matches (CLI11 would only say "A subcommand is required").
std::string unknown_subcommand(CLI::App& app, int argc, char** argv) {
    CLI::App* at = &app;
    std::string path = "mhbench";
    for (int i = 1; i < argc; ++i) {
        const std::string word = argv[i];
        if (word.empty() || word[0] == '-') return {};  // options: CLI11's business
        // (option groups are unnamed subcommands to CLI11: not commands)
        const auto subs = at->get_subcommands([](const CLI::App* sub) { return !sub->get_name().empty(); });
        if (subs.empty()) return {};  // positional arguments from here on
        CLI::App* next = nullptr;
        std::string names;
        for (CLI::App* sub : subs) {
            if (sub->check_name(word)) next = sub;
            names += (names.empty() ? "" : ", ") + sub->get_name();
        }
        if (next == nullptr)
            return fmt::format("{}: unknown command '{}' (commands: {}; see {} --help)", path, mh::printable(word), names, path);
        at = next;
        path += " " + next->get_name();
    }
    return {};
}

// Messages end on the terminal escaped (optimizers/printable.hpp), newlines kept.
std::string shown(const std::string& message) {
    std::string out;
    std::size_t start = 0;
    for (;;) {
        const auto nl = message.find('\n', start);
        out += mh::printable(std::string_view(message).substr(start, nl == std::string::npos ? std::string::npos : nl - start),
                             100000);
        if (nl == std::string::npos) return out;
        out += '\n';
        start = nl + 1;
    }
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"mhbench: a research framework for metaheuristics (CEC2022, UAV path planning)"};
    app.require_subcommand(1);
    mh::cli::setup_all(app);
    if (const std::string bad = unknown_subcommand(app, argc, argv); !bad.empty()) {
        std::fprintf(stderr, "mhbench: error: %s\n", bad.c_str());
        return 106;  // CLI11's code for a bad command line
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "mhbench: error: %s\nRun with --help for more information.\n", shown(e.what()).c_str());
        return e.get_exit_code();
    } catch (const mh::cli::ExitCode& e) {
        return e.code;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "mhbench: error: %s\n", shown(e.what()).c_str());
        return 1;
    }
    return 0;
}
