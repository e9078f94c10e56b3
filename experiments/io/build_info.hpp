// What a report records of the build that made it. The values are compiled
// into experiments/io/build_info.cpp alone, so a new commit recompiles one file.
#pragma once

namespace mh {

struct BuildInfo {
    const char* version;     // mhbench version (CMake project version)
    const char* git_commit;  // at configure time
    const char* compiler;    // id and version
    const char* flags;       // CMAKE_CXX_FLAGS and the Release flags
};

const BuildInfo& build_info() noexcept;

}  // namespace mh
