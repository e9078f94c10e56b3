// Running an external program (see subprocess.hpp).
#include "experiments/io/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include "experiments/io/output_files.hpp"

extern char** environ;

namespace mh::analysis {

ProcessResult run_program(const std::filesystem::path& program, const std::vector<std::string>& args,
                          const std::filesystem::path& working_dir) {
    ProcessResult result;
    const std::filesystem::path err_file = std::filesystem::absolute(temporary_path(working_dir / "stderr.txt"));
    std::vector<std::string> argv_text{program.string()};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);

    // fork + exec rather than posix_spawn, for PR_SET_PDEATHSIG: the child is
    // killed when mhbench dies (even by SIGKILL), so no gnuplot outlives it and
    // writes into a directory that a resume or `mhbench report` cleans up.
    // Between fork and exec only async-signal-safe calls; exec's failure
    // comes back through a close-on-exec pipe.
    int report[2];
    if (::pipe2(report, O_CLOEXEC) != 0) {
        result.error_output = std::string("cannot start ") + program.string() + ": " + std::strerror(errno);
        return result;
    }
    const pid_t parent = ::getpid();
    const std::string dir = working_dir.string();
    const pid_t pid = ::fork();
    if (pid == 0) {
        int err = 0;
        if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(127);  // parent already gone
        const int in = ::open("/dev/null", O_RDONLY);
        const int out = ::open("/dev/null", O_WRONLY);
        const int errfd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in < 0 || out < 0 || errfd < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(errfd, 2) < 0 ||
            ::chdir(dir.c_str()) != 0) {
            err = errno;
        } else {
            ::execve(argv[0], argv.data(), environ);
            err = errno;
        }
        [[maybe_unused]] const auto n = ::write(report[1], &err, sizeof err);
        ::_exit(127);
    }
    ::close(report[1]);
    if (pid < 0) {
        ::close(report[0]);
        result.error_output = std::string("cannot start ") + program.string() + ": " + std::strerror(errno);
        std::error_code ec;
        std::filesystem::remove(err_file, ec);
        return result;
    }
    int child_errno = 0;
    ssize_t got = 0;
    while ((got = ::read(report[0], &child_errno, sizeof child_errno)) < 0 && errno == EINTR) {
    }
    ::close(report[0]);
    if (got == static_cast<ssize_t>(sizeof child_errno)) {  // exec failed: the child exits at once
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        result.error_output = std::string("cannot start ") + program.string() + ": " + std::strerror(child_errno);
        std::error_code ec;
        std::filesystem::remove(err_file, ec);
        return result;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    {
        std::ifstream in(err_file, std::ios::binary);
        result.error_output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    std::error_code ec;
    std::filesystem::remove(err_file, ec);
    return result;
}

}  // namespace mh::analysis
