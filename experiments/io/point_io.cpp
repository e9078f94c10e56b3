#include "experiments/io/point_io.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/printable.hpp"

namespace mh {

PointReader::PointReader(std::istream& in, std::string source, int dim)
    : in_(in), source_(std::move(source)), dim_(dim),
      // 17 significant digits, sign, point, exponent and a separator: 26 bytes;
      // generous room for padding on top
      max_line_(4096 + 64 * static_cast<std::size_t>(dim > 0 ? dim : 0)) {
    if (dim < 1 || dim > kMaxEvalDim)
        throw std::invalid_argument(fmt::format("--dim {}: expected a dimension from 1 to {}", dim, kMaxEvalDim));
}

bool PointReader::next_line(std::string& line) {
    line.clear();
    std::streambuf* buf = in_.rdbuf();
    for (;;) {
        const int c = buf->sbumpc();
        if (c == std::char_traits<char>::eof()) {
            if (line.empty()) return false;
            break;
        }
        if (c == '\n') break;
        if (line.size() >= max_line_)
            throw std::runtime_error(fmt::format("{}:{}: line longer than {} bytes, more than a point of {} coordinates "
                                                 "needs (is this the points file?)",
                                                 source_, lineno_ + 1, max_line_, dim_));
        line.push_back(static_cast<char>(c));
    }
    ++lineno_;
    return true;
}

std::size_t PointReader::read(std::vector<double>& xs, std::size_t max_points) {
    std::size_t got = 0;
    std::string line;
    std::vector<double> row;
    const auto sep = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; };
    while (got < max_points) {
        if (got > 0 && in_.rdbuf()->in_avail() <= 0) break;  // nothing waiting: hand over what we have
        if (!next_line(line)) break;
        row.clear();
        std::size_t pos = 0;
        bool any = false;
        while (pos < line.size()) {
            while (pos < line.size() && sep(line[pos])) ++pos;
            if (pos >= line.size()) break;
            std::size_t end = pos;
            while (end < line.size() && !sep(line[end])) ++end;
            any = true;
            const std::string shown = printable(std::string_view(line).substr(pos, end - pos), 60);
            const char* b = line.data() + pos;
            const char* e = line.data() + end;
            if (*b == '+') ++b;
            double v = 0;
            const auto r = std::from_chars(b, e, v);
            if (r.ec == std::errc::result_out_of_range)
                throw std::runtime_error(fmt::format("{}:{}: coordinate {} '{}' is out of the range of a double",
                                                     source_, lineno_, row.size() + 1, shown));
            if (r.ec != std::errc() || r.ptr != e)
                throw std::runtime_error(fmt::format("{}:{}: coordinate {} '{}' is not a number", source_, lineno_,
                                                     row.size() + 1, shown));
            if (!std::isfinite(v))
                throw std::runtime_error(fmt::format("{}:{}: coordinate {} is {} (NaN and Inf are not points)", source_,
                                                     lineno_, row.size() + 1, shown));
            row.push_back(v);
            pos = end;
        }
        if (!any) continue;
        if (static_cast<int>(row.size()) != dim_)
            throw std::runtime_error(
                fmt::format("{}:{}: {} coordinates, expected {} (--dim)", source_, lineno_, row.size(), dim_));
        xs.insert(xs.end(), row.begin(), row.end());
        ++got;
    }
    if (in_.bad()) throw std::runtime_error(fmt::format("{}: read error", source_));
    return got;
}

std::vector<double> read_points(std::istream& in, const std::string& source, int dim) {
    PointReader reader(in, source, dim);
    std::vector<double> xs;
    while (reader.read(xs, 4096) > 0) {
    }
    return xs;
}

}  // namespace mh
