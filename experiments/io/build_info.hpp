// What a report records of the build that made it. The values are compiled
// into experiments/io/build_info.cpp alone, so a new commit recompiles one file.
#pragma once

#include <string>
#include <vector>

namespace mh {

struct BuildInfo {
    const char* version;     // mhbench version (CMake project version)
    const char* git_commit;  // at build time; "-dirty" with uncommitted changes or untracked source files
    const char* compiler;    // id and version
    const char* flags;       // CMAKE_CXX_FLAGS and the Release flags
};

const BuildInfo& build_info() noexcept;

// Untracked (not ignored) files under the source folders when the build was
// made, e.g. a new optimizer not yet committed: a report lists them.
std::vector<std::string> untracked_sources();

}  // namespace mh
