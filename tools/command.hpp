// Subcommands of the `mhbench` program. Each tools/cmd_*.cpp adds its own
// subcommands with one MH_REGISTER_COMMAND line; main.cpp knows none of them.
// A subcommand's callback throws on error (the message is printed as
// "mhbench: error: ...", exit code 1) or calls mh::cli::exit_with(code).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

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
