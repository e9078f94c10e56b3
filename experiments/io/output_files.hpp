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

}  // namespace mh::analysis
