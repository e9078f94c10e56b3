// Subcommands of the `mhbench` program. Each tools/cmd_*.cpp adds its own
// subcommands with one MH_REGISTER_COMMAND line; main.cpp knows none of them.
// A subcommand's callback throws on error (the message is printed as
// "mhbench: error: ...", exit code 1) or calls mh::cli::exit_with(code).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace mh::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

// `order` sorts the subcommands in --help.
bool register_command(int order, CommandSetup setup);
void setup_all(CLI::App& app);

// The subcommand `name` of `app`, added with `description` if it is not there yet
// (several files add children to `list`).
inline CLI::App* subcommand(CLI::App& app, const std::string& name, const std::string& description) {
    try {
        return app.get_subcommand(name);
    } catch (const CLI::OptionNotFound&) {
        return app.add_subcommand(name, description);
    }
}

// A check for a number option with a readable range in its message
// ("--threads: -1 is not in 0 to 1000000"), unlike CLI11's own checks, which
// print 1.8e308 with all its 309 digits. NaN fails every range.
inline CLI::Validator in_range(double lo, double hi) {
    const std::string range = fmt::format("{} to {}", lo, hi);
    return CLI::Validator(
        [lo, hi, range](std::string& text) -> std::string {
            double v = 0;
            if (!CLI::detail::lexical_cast(text, v)) return fmt::format("'{}' is not a number", text);
            if (!(v >= lo && v <= hi)) return fmt::format("{} is not in {}", text, range);
            return {};
        },
        range);
}

// Thrown to end the program with a given exit code after output was printed
// (e.g. `mhbench check` with mismatches).
struct ExitCode {
    int code;
};
[[noreturn]] inline void exit_with(int code) { throw ExitCode{code}; }

}  // namespace mh::cli

#define MH_REGISTER_COMMAND(tag, order, fn) \
    namespace {                             \
    [[maybe_unused]] const bool mh_command_##tag = ::mh::cli::register_command(order, fn); \
    }
