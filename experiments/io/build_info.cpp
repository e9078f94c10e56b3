#include "experiments/io/build_info.hpp"

#include "git_commit.hpp"  // generated at build time (cmake/git_commit.cmake)

namespace mh {

const BuildInfo& build_info() noexcept {
    static const BuildInfo info{MHBENCH_VERSION, MHBENCH_GIT_COMMIT, MHBENCH_COMPILER, MHBENCH_CXX_FLAGS};
    return info;
}

}  // namespace mh
