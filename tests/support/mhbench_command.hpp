// Running the built `mhbench` program from a test: its exit status and its
// output (stdout and stderr together), through /bin/sh. Header-only.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>

#include "tests/support/test_problems.hpp"

namespace mh::test {

struct CommandResult {
    int status = -1;  // -1: not run (no binary) or killed
    std::string output;
};

inline std::string mhbench_path() { return binary_dir() + "/tools/mhbench"; }

inline CommandResult run_mhbench(const std::string& args) {
    CommandResult r;
    if (!std::filesystem::exists(mhbench_path())) return r;
    FILE* p = ::popen((mhbench_path() + " " + args + " 2>&1").c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

}  // namespace mh::test
