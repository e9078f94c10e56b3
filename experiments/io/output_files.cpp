// Atomic output files (see output_files.hpp).
#include "experiments/io/output_files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace mh::analysis {

std::filesystem::path temporary_path(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    return target.parent_path() /
           fmt::format(".{}.tmp-{}-{}", target.filename().string(), static_cast<long>(::getpid()), counter++);
}

void write_file_atomic(const std::filesystem::path& target, std::string_view content) {
    std::error_code ec;
    if (target.has_parent_path()) {
        std::filesystem::create_directories(target.parent_path(), ec);
        if (ec) throw std::runtime_error(fmt::format("{}: cannot create the directory: {}", target.parent_path().string(), ec.message()));
    }
    const std::filesystem::path tmp = temporary_path(target);
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) throw std::runtime_error(fmt::format("{}: cannot write the file: {}", tmp.string(), std::strerror(errno)));
    // fsync before the rename: after a crash the target is the old file or the whole new one
    const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0 &&
                    ::fsync(::fileno(f)) == 0;
    const int err = errno;
    std::fclose(f);
    if (!ok) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(fmt::format("{}: write failed: {}", tmp.string(), std::strerror(err)));
    }
    rename_into_place(tmp, target);
}

void rename_into_place(const std::filesystem::path& from, const std::filesystem::path& to) {
    std::error_code ec;
    std::filesystem::rename(from, to, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(from, ignored);
        throw std::runtime_error(fmt::format("{}: cannot rename {} into place: {}", to.string(), from.string(), ec.message()));
    }
}

DirectoryLock::DirectoryLock(const std::filesystem::path& dir) {
    const auto file = dir / ".lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", file.string(), std::strerror(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd_);
        throw std::runtime_error(fmt::format("{} is in use by another mhbench process (wait for it to finish; give each "
                                             "shard its own --out directory)", dir.string()));
    }
}

DirectoryLock::~DirectoryLock() { ::close(fd_); }

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
    std::size_t removed = 0;
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return 0;
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::end(it);
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const auto mark = name.find(".tmp-");
        if (name.empty() || name[0] != '.' || mark == std::string::npos || it->is_directory(ec)) continue;
        const char* digits = name.c_str() + mark + 5;
        char* end = nullptr;
        const long pid = std::strtol(digits, &end, 10);
        if (end == digits || *end != '-' || pid <= 0) continue;
        if (pid == static_cast<long>(::getpid())) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // that process still runs
        std::error_code rm;
        if (std::filesystem::remove(it->path(), rm)) ++removed;
    }
    return removed;
}

}  // namespace mh::analysis
