#include "planning/terrain_io.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include <fmt/format.h>

namespace mh::uav {
namespace {

std::string read_all(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw DgmFileError(fmt::format("{}: cannot open for reading", file.string()));
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw DgmFileError(fmt::format("{}: read error", file.string()));
    return std::move(s).str();
}

void write_all(const std::filesystem::path& file, const std::string& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) throw DgmFileError(fmt::format("{}: cannot open for writing", file.string()));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw DgmFileError(fmt::format("{}: write error", file.string()));
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::uint32_t get_u32(std::string_view b, std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(k)]);
    return v;
}
std::uint64_t get_u64(std::string_view b, std::size_t at) {
    std::uint64_t v = 0;
    for (int k = 7; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(k)]);
    return v;
}
void put_u32(std::string& b, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<char>((v >> (8 * k)) & 0xFFu));
}
void put_u64(std::string& b, std::uint64_t v) {
    for (int k = 0; k < 8; ++k) b.push_back(static_cast<char>((v >> (8 * k)) & 0xFFu));
}

bool has_dgm_extension(const std::filesystem::path& file) {
    auto e = file.extension().string();
    for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e == ".dgm";
}

}  // namespace

Dgm parse_dgm_text(std::string_view content, std::string_view name) {
    std::vector<double> values;
    std::size_t ny = 0, nx = 0, first_line = 0;
    std::size_t line_no = 0, pos = 0;
    while (pos < content.size()) {
        std::size_t end = content.find('\n', pos);
        if (end == std::string_view::npos) end = content.size();
        const std::string_view line = content.substr(pos, end - pos);
        pos = end + 1;
        ++line_no;
        std::size_t k = 0;
        while (k < line.size() && is_blank(line[k])) ++k;
        if (k == line.size() || line[k] == '#') continue;  // blank or comment
        // Fields: values separated by blanks and at most one comma.
        std::size_t count = 0;
        bool need_value = true;  // at start, or right after a comma
        bool after_comma = false;
        while (k < line.size()) {
            if (is_blank(line[k])) {
                ++k;
                continue;
            }
            if (line[k] == ',') {
                if (need_value)
                    throw DgmFileError(fmt::format("{}:{}: field {}: empty field (two separators in a row)", name,
                                                   line_no, count + 1));
                need_value = true;
                after_comma = true;
                ++k;
                continue;
            }
            std::size_t e = k;
            while (e < line.size() && !is_blank(line[e]) && line[e] != ',') ++e;
            const std::string_view tok = line.substr(k, e - k);
            double v = 0;
            const char* b = tok.data();
            const char* t = tok.data() + tok.size();
            if (*b == '+') ++b;  // from_chars does not take a leading '+'
            auto [p, ec] = std::from_chars(b, t, v);
            ++count;
            if (ec == std::errc::result_out_of_range)
                throw DgmFileError(fmt::format("{}:{}: field {}: '{}' is out of the range of a double", name,
                                               line_no, count, tok));
            if (ec != std::errc() || p != t)
                throw DgmFileError(fmt::format("{}:{}: field {}: '{}' is not a number", name, line_no, count, tok));
            if (!std::isfinite(v))
                throw DgmFileError(fmt::format("{}:{}: field {}: '{}' is not finite", name, line_no, count, tok));
            values.push_back(v);
            need_value = false;
            after_comma = false;
            k = e;
        }
        if (need_value && after_comma)
            throw DgmFileError(fmt::format("{}:{}: field {}: empty field (line ends with a comma)", name, line_no,
                                           count + 1));
        if (nx == 0) {
            ny = count;
            first_line = line_no;
        } else if (count != ny) {
            throw DgmFileError(fmt::format("{}:{}: {} fields, expected {} as on line {} (ragged rows)", name, line_no,
                                           count, ny, first_line));
        }
        ++nx;
    }
    if (nx == 0) throw DgmFileError(fmt::format("{}: no data lines", name));
    if (nx > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        ny > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw DgmFileError(fmt::format("{}: grid of {} x {} is too large", name, nx, ny));
    Dgm d(static_cast<int>(nx), static_cast<int>(ny));
    std::copy(values.begin(), values.end(), d.values().begin());
    return d;
}

Dgm parse_dgm_binary(std::string_view b, std::string_view name) {
    constexpr std::size_t header = 24;
    if (b.size() < 4 || b.substr(0, 4) != "DGM1") {
        const auto shown = b.substr(0, std::min<std::size_t>(4, b.size()));
        std::string hex;
        for (unsigned char c : shown) hex += fmt::format("{:02X}", c);
        throw DgmFileError(fmt::format("{}: offset 0, field magic: bad magic (bytes {}), expected ASCII 'DGM1'", name,
                                       hex.empty() ? "none" : hex));
    }
    if (b.size() < header)
        throw DgmFileError(fmt::format("{}: truncated header: {} bytes, the header needs {}", name, b.size(), header));
    const std::uint32_t nx = get_u32(b, 4), ny = get_u32(b, 8), type = get_u32(b, 12);
    const double cell = std::bit_cast<double>(get_u64(b, 16));
    if (nx == 0 || nx > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))
        throw DgmFileError(fmt::format("{}: offset 4, field n_x: {} is not a valid grid size", name, nx));
    if (ny == 0 || ny > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))
        throw DgmFileError(fmt::format("{}: offset 8, field n_y: {} is not a valid grid size", name, ny));
    if (type != 1 && type != 2)
        throw DgmFileError(
            fmt::format("{}: offset 12, field value type: {} (expected 1 = float32 or 2 = float64)", name, type));
    if (!(cell == 1.0))
        throw DgmFileError(fmt::format("{}: offset 16, field cell size: {} (must be 1.0)", name, cell));
    const std::uint64_t count = static_cast<std::uint64_t>(nx) * ny;
    const std::uint64_t size = type == 1 ? 4 : 8;
    const std::uint64_t need = count * size;
    const std::uint64_t have = b.size() - header;
    if (have < need)
        throw DgmFileError(fmt::format("{}: truncated data: {} x {} values of {} bytes need {} bytes after the header, "
                                       "found {}",
                                       name, nx, ny, size, need, have));
    if (have > need)
        throw DgmFileError(fmt::format("{}: offset {}: {} unexpected trailing bytes after the {} x {} values", name,
                                       header + need, have - need, nx, ny));
    Dgm d(static_cast<int>(nx), static_cast<int>(ny));
    auto out = d.values();
    for (std::uint64_t k = 0; k < count; ++k) {
        const std::size_t at = header + static_cast<std::size_t>(k * size);
        const double v = type == 1 ? static_cast<double>(std::bit_cast<float>(get_u32(b, at)))
                                   : std::bit_cast<double>(get_u64(b, at));
        if (!std::isfinite(v))
            throw DgmFileError(fmt::format("{}: offset {}, field value of cell ({}, {}): {} is not finite", name, at,
                                           k / ny + 1, k % ny + 1, v));
        out[static_cast<std::size_t>(k)] = v;
    }
    return d;
}

Dgm read_dgm_text(const std::filesystem::path& file) { return parse_dgm_text(read_all(file), file.string()); }
Dgm read_dgm_binary(const std::filesystem::path& file) { return parse_dgm_binary(read_all(file), file.string()); }

Dgm read_dgm(const std::filesystem::path& file) {
    const std::string bytes = read_all(file);
    if (has_dgm_extension(file) || bytes.starts_with("DGM1")) return parse_dgm_binary(bytes, file.string());
    return parse_dgm_text(bytes, file.string());
}

std::string format_dgm_text(const Dgm& h) {
    fmt::memory_buffer buf;
    for (int i = 1; i <= h.nx(); ++i) {
        for (int j = 1; j <= h.ny(); ++j) {
            if (j > 1) buf.push_back(',');
            fmt::format_to(std::back_inserter(buf), "{:.17g}", h.at(i, j));
        }
        buf.push_back('\n');
    }
    return fmt::to_string(buf);
}

std::string format_dgm_binary(const Dgm& h, DgmValueType type) {
    std::string b = "DGM1";
    put_u32(b, static_cast<std::uint32_t>(h.nx()));
    put_u32(b, static_cast<std::uint32_t>(h.ny()));
    put_u32(b, static_cast<std::uint32_t>(type));
    put_u64(b, std::bit_cast<std::uint64_t>(1.0));
    const auto vals = h.values();
    b.reserve(b.size() + vals.size() * (type == DgmValueType::Float32 ? 4 : 8));
    for (std::size_t k = 0; k < vals.size(); ++k) {
        if (!std::isfinite(vals[k]))
            throw DgmFileError(fmt::format("DGM value of cell ({}, {}) is not finite", k / static_cast<std::size_t>(h.ny()) + 1,
                                           k % static_cast<std::size_t>(h.ny()) + 1));
        if (type == DgmValueType::Float32) {
            const auto f = static_cast<float>(vals[k]);
            if (!std::isfinite(f))
                throw DgmFileError(fmt::format("DGM value {} of cell ({}, {}) overflows float32", vals[k],
                                               k / static_cast<std::size_t>(h.ny()) + 1,
                                               k % static_cast<std::size_t>(h.ny()) + 1));
            put_u32(b, std::bit_cast<std::uint32_t>(f));
        } else {
            put_u64(b, std::bit_cast<std::uint64_t>(vals[k]));
        }
    }
    return b;
}

void write_dgm_text(const Dgm& h, const std::filesystem::path& file) { write_all(file, format_dgm_text(h)); }
void write_dgm_binary(const Dgm& h, const std::filesystem::path& file, DgmValueType type) {
    write_all(file, format_dgm_binary(h, type));
}
void write_dgm(const Dgm& h, const std::filesystem::path& file) {
    if (has_dgm_extension(file)) write_dgm_binary(h, file);
    else write_dgm_text(h, file);
}

}  // namespace mh::uav
