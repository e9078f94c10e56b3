#include "experiments/io/build_info.hpp"

#include "git_commit.hpp"  // generated at build time (cmake/git_commit.cmake)

namespace mh {

const BuildInfo& build_info() noexcept {
    static const BuildInfo info{MHBENCH_VERSION, MHBENCH_GIT_COMMIT, MHBENCH_COMPILER, MHBENCH_CXX_FLAGS};
    return info;
}

std::vector<std::string> untracked_sources() {
    std::vector<std::string> files;
    std::string line;
    for (const char* c = MHBENCH_UNTRACKED_SOURCES; *c; ++c) {
        if (*c != '\n') {
            line += *c;
        } else if (!line.empty()) {
            files.push_back(line);
            line.clear();
        }
    }
    return files;
}

}  // namespace mh
