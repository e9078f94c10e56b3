// Terrain files (../shared/specs/uav.md section 1.3).
//
// Text (.csv, .txt): n_x data lines, line i holding H(i,1) .. H(i,n_y), so rows
// are x and columns are y; separators are commas and/or whitespace (at most
// one comma between two values); lines whose first non-blank character is '#'
// are comments, blank lines are ignored; values are finite decimals; written
// with %.17g, comma-separated.
//
// Binary (.dgm), little-endian: "DGM1", uint32 n_x, uint32 n_y, uint32 value
// type (1 float32, 2 float64), float64 cell size (must be 1), then n_x n_y
// values x-major. Any other content is rejected with a DgmFileError naming the
// file and the line and field (text) or the byte offset and field (binary).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "planning/dgm.hpp"

namespace mh::uav {

struct DgmFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum class DgmValueType : std::uint32_t { Float32 = 1, Float64 = 2 };

// By content: a file starting with "DGM1", or any .dgm file, is binary; others are text.
Dgm read_dgm(const std::filesystem::path& file);
Dgm read_dgm_text(const std::filesystem::path& file);
Dgm read_dgm_binary(const std::filesystem::path& file);
// The parsers behind the readers; `name` is used in error messages.
Dgm parse_dgm_text(std::string_view content, std::string_view name);
Dgm parse_dgm_binary(std::string_view bytes, std::string_view name);

// By extension: .dgm is binary float64, anything else text.
void write_dgm(const Dgm& h, const std::filesystem::path& file);
void write_dgm_text(const Dgm& h, const std::filesystem::path& file);
// float32 rounds the values; one that overflows float32 is an error.
void write_dgm_binary(const Dgm& h, const std::filesystem::path& file, DgmValueType type = DgmValueType::Float64);
std::string format_dgm_text(const Dgm& h);
std::string format_dgm_binary(const Dgm& h, DgmValueType type = DgmValueType::Float64);

}  // namespace mh::uav
