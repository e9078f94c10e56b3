#include "experiments/competition/result_files.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/study/number_text.hpp"
#include "experiments/study/competition_protocol.hpp"

namespace mh::competition {

namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; }

std::optional<int> small_int(std::string_view s) {
    int v = 0;
    if (s.empty() || s.front() == '0') return std::nullopt;  // no leading zeros (spec 2.1)
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

}  // namespace

std::optional<ResultFileName> parse_result_file_name(std::string_view file_name) {
    const auto dot = file_name.rfind('.');
    const auto stem = dot == std::string_view::npos ? file_name : file_name.substr(0, dot);
    const auto u2 = stem.rfind('_');
    if (u2 == std::string_view::npos || u2 == 0) return std::nullopt;
    const auto u1 = stem.rfind('_', u2 - 1);
    if (u1 == std::string_view::npos || u1 == 0) return std::nullopt;
    const auto f = small_int(stem.substr(u1 + 1, u2 - u1 - 1));
    const auto d = small_int(stem.substr(u2 + 1));
    if (!f || !d) return std::nullopt;
    return ResultFileName{std::string(stem.substr(0, u1)), *f, *d};
}

std::string result_file_name(std::string_view entry, int function, int dim) {
    return fmt::format("{}_{}_{}.txt", entry, function, dim);
}

ResultMatrix parse_result_file(std::string_view text, const std::string& source) {
    ResultMatrix m;
    int rows = 0, line = 0, last_data_line = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        ++line;
        auto eol = text.find('\n', pos);
        if (eol == std::string_view::npos) eol = text.size();
        const std::string_view l = text.substr(pos, eol - pos);
        pos = eol + 1;
        std::size_t i = 0;
        while (i < l.size() && is_separator(l[i])) ++i;
        if (i == l.size() || l[i] == '%') continue;  // blank, separators only, or a comment
        if (rows == kRows)
            throw std::runtime_error(
                fmt::format("{}:{}: an 18th data row (a result file has exactly {} rows)", source, line, kRows));
        int column = 0;
        while (i < l.size()) {
            std::size_t j = i;
            while (j < l.size() && !is_separator(l[j])) ++j;
            const std::string_view tok = l.substr(i, j - i);
            ++column;
            const auto v = parse_number(tok);
            if (!v) throw std::runtime_error(fmt::format("{}:{}: column {}: '{}' is not a number", source, line, column, tok));
            if (column <= kRuns) m.at(rows, column - 1) = *v;
            i = j;
            while (i < l.size() && is_separator(l[i])) ++i;
        }
        if (column != kRuns)
            throw std::runtime_error(fmt::format("{}:{}: row {} has {} values, expected {} (one per run)", source, line,
                                                 rows + 1, column, kRuns));
        ++rows;
        last_data_line = line;
    }
    if (rows != kRows)
        throw std::runtime_error(fmt::format("{}:{}: {} data rows, expected {} (16 recording points and FEterm)", source,
                                             last_data_line, rows, kRows));
    return m;
}

ResultMatrix read_result_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("cannot read {}", file.string()));
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_result_file(ss.str(), file.string());
}

std::string number_format_of(int digits) { return fmt::format("%{}.{}e", digits + 8, digits - 1); }

std::optional<int> digits_of_format(std::string_view format) {
    for (int d = 1; d <= kLosslessDigits; ++d)
        if (format == number_format_of(d)) return d;
    return std::nullopt;
}

std::optional<int> submitted_digits(std::string_view e) {
    if (e == "NL-SHADE-LBC" || e == "NL-SHADE-RSP-MID") return 6;
    if (e == "S_LSHADE_DP") return 7;
    if (e == "Co-PPSO" || e == "EA4eigN100_10" || e == "IUMOEAII" || e == "jSObinexpEig" || e == "MTT_SHADE") return 8;
    if (e == "NLSOMACLP" || e == "OMCSOMA") return 9;
    return std::nullopt;
}

double round_to_digits(double v, int digits) {
    if (!std::isfinite(v) || digits >= kLosslessDigits) return v;
    const auto text = fmt::format("{:.{}e}", v, digits - 1);
    return parse_number(text).value_or(v);
}

std::string format_result_file(const ResultMatrix& m, long long max_fes, const std::string& source, int digits) {
    if (digits < kMinDigits || digits > kLosslessDigits)
        throw std::invalid_argument(fmt::format("{}: {} significant digits; a result file prints {} to {} (fewer would "
                                                "round the evaluation counts of row 17)",
                                                source, digits, kMinDigits, kLosslessDigits));
    const int width = digits + 8, precision = digits - 1;
    std::string out;
    out.reserve(static_cast<std::size_t>(kRows * (kRuns * width + 1)));
    for (int row = 0; row < kRows; ++row) {
        for (int run = 0; run < kRuns; ++run) {
            const double v = m.at(row, run);
            if (!std::isfinite(v))
                throw std::invalid_argument(
                    fmt::format("{}: row {}, run {}: {} is not finite (a result file holds finite values only)", source,
                                row + 1, run + 1, v));
            if (row == kRows - 1 && (v != std::floor(v) || v < 1 || v > static_cast<double>(max_fes)))
                throw std::invalid_argument(fmt::format(
                    "{}: row 17, run {}: {} is no evaluation count in [1, maxFES = {}]", source, run + 1, v, max_fes));
            fmt::format_to(std::back_inserter(out), "{:{}.{}e}", v, width, precision);
        }
        out.push_back('\n');
    }
    return out;
}

std::array<double, 17> run_column(std::span<const double> trace, std::span<const long long> points,
                                  long long fe_term, long long max_fes) {
    if (trace.size() != 16 || points.size() != 16)
        throw std::invalid_argument(fmt::format("a run needs 16 recording points (got {} values for {} points)",
                                                trace.size(), points.size()));
    std::array<double, 17> c{};
    for (std::size_t k = 0; k < 16; ++k) c[k] = fe_term > 0 && points[k] >= fe_term ? kThreshold : trace[k];
    c[16] = static_cast<double>(fe_term > 0 ? fe_term : max_fes);
    return c;
}

Conversion conversion_of(std::string_view submitted_entry) {
    if (submitted_entry == "Co-PPSO" || submitted_entry == "MTT_SHADE") return Conversion::index;
    if (submitted_entry == "EA4eigN100_10") return Conversion::ea4eig;
    return Conversion::standard;
}

CellData convert(const ResultMatrix& a, Conversion conversion, long long max_fes) {
    ResultMatrix m = a;
    if (conversion == Conversion::index)
        for (int r = 0; r < kRuns; ++r)
            m.at(16, r) = static_cast<double>(organizers_count(static_cast<int>(m.at(16, r)), max_fes));
    for (int row = 0; row < 16; ++row)
        for (int r = 0; r < kRuns; ++r) m.at(row, r) = thresholded(m.at(row, r));
    const auto mf = static_cast<double>(max_fes);
    if (conversion == Conversion::index) {
        for (int r = 0; r < kRuns; ++r) {
            const double v = m.at(16, r);
            m.at(16, r) = mf * (v > mf ? 1.0 : 0.0) + v * (v < mf ? 1.0 : 0.0);  // maps v == maxFES to 0 (spec 4.5)
        }
    } else if (conversion == Conversion::ea4eig) {
        for (int r = 0; r < kRuns; ++r)
            for (int row = 0; row < 16; ++row)
                if (m.at(row, r) == 0.0) {
                    m.at(16, r) = static_cast<double>(organizers_count(row + 1, max_fes));
                    break;
                }
    }
    CellData d;
    for (int r = 0; r < kRuns; ++r) {
        d.error.push_back(m.at(15, r));
        d.fes.push_back(m.at(16, r));
    }
    return d;
}

}  // namespace mh::competition
