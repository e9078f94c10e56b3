#include "experiments/io/point_io.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace mh {

std::vector<double> read_points(std::istream& in, const std::string& source, int dim) {
    std::vector<double> xs;
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        std::vector<double> row;
        std::size_t pos = 0;
        bool any = false;
        auto sep = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; };
        while (pos < line.size()) {
            while (pos < line.size() && sep(line[pos])) ++pos;
            if (pos >= line.size()) break;
            std::size_t end = pos;
            while (end < line.size() && !sep(line[end])) ++end;
            any = true;
            const char* b = line.data() + pos;
            const char* e = line.data() + end;
            if (*b == '+') ++b;
            double v = 0;
            const auto r = std::from_chars(b, e, v);
            if (r.ec == std::errc::result_out_of_range)
                throw std::runtime_error(fmt::format("{}:{}: coordinate {} '{}' is out of the range of a double",
                                                     source, lineno, row.size() + 1, line.substr(pos, end - pos)));
            if (r.ec != std::errc() || r.ptr != e)
                throw std::runtime_error(fmt::format("{}:{}: coordinate {} '{}' is not a number", source, lineno,
                                                     row.size() + 1, line.substr(pos, end - pos)));
            if (!std::isfinite(v))
                throw std::runtime_error(fmt::format("{}:{}: coordinate {} is {} (NaN and Inf are not points)", source,
                                                     lineno, row.size() + 1, line.substr(pos, end - pos)));
            row.push_back(v);
            pos = end;
        }
        if (!any) continue;
        if (static_cast<int>(row.size()) != dim)
            throw std::runtime_error(
                fmt::format("{}:{}: {} coordinates, expected {} (--dim)", source, lineno, row.size(), dim));
        xs.insert(xs.end(), row.begin(), row.end());
    }
    if (in.bad()) throw std::runtime_error(fmt::format("{}: read error", source));
    return xs;
}

}  // namespace mh
