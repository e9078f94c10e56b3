// Atomic output files (see output_files.hpp).
#include "experiments/io/output_files.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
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

}  // namespace mh::analysis
