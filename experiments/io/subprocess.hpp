// Runs an external program (gnuplot) without a shell: an argument vector, a
// working directory, stdin and stdout from/to /dev/null and stderr captured.
// The program is killed when mhbench dies (PR_SET_PDEATHSIG), however it dies.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mh::analysis {

struct ProcessResult {
    int exit_code = -1;       // -1 when the program could not be started or was killed
    std::string error_output; // its standard error, or why it could not start
};

ProcessResult run_program(const std::filesystem::path& program, const std::vector<std::string>& args,
                          const std::filesystem::path& working_dir);

}  // namespace mh::analysis
