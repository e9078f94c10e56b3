// Atomic output files (reports, run outputs, tables, figures, UAV outputs): write
// a temporary file next to the target, then rename it over the target, so a
// reader never sees half a file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace mh::analysis {

// A temporary name next to `target` (same directory, unique to this process).
std::filesystem::path temporary_path(const std::filesystem::path& target);

// Creates the parent directories, writes `content` to a temporary file, flushes
// it to disk (fsync), renames it to `target`. Throws std::runtime_error naming
// the file on failure; the temporary file is removed.
void write_file_atomic(const std::filesystem::path& target, std::string_view content);

// Renames `from` to `to` (used for files written by other programs, e.g.
// gnuplot, under a temporary name). Throws std::runtime_error on failure.
void rename_into_place(const std::filesystem::path& from, const std::filesystem::path& to);

// An exclusive lock on DIR/.lock for the lifetime of the object: every
// command that writes into a study directory (run, merge, report, uav run,
// uav figures) holds it, so two processes never write one directory. Throws
// std::runtime_error naming the directory when another process holds it.
class DirectoryLock {
public:
    explicit DirectoryLock(const std::filesystem::path& dir);
    ~DirectoryLock();
    DirectoryLock(const DirectoryLock&) = delete;
    DirectoryLock& operator=(const DirectoryLock&) = delete;

private:
    int fd_ = -1;
};

// Removes the temporary files (temporary_path() names: ".NAME.tmp-PID-N...")
// that processes which no longer run left under `dir` (recursively) when
// they were killed; returns how many. Files of running processes stay.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace mh::analysis
