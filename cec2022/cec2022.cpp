#include "cec2022/cec2022.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cec2022/functions.hpp"
#include "cec2022/kernels_x86.hpp"

namespace mh::cec2022 {

namespace fs = std::filesystem;

fs::path resolve_data_dir(const std::optional<fs::path>& option) {
    fs::path dir;
    std::string from;
    if (option && !option->empty()) {
        dir = *option;
        from = "--data-dir";
    } else if (const char* e = std::getenv("MHBENCH_CEC2022_DATA"); e && *e) {
        dir = e;
        from = "MHBENCH_CEC2022_DATA";
    } else {
        const char* xdg = std::getenv("XDG_DATA_HOME");
        const char* home = std::getenv("HOME");
        if (xdg && *xdg) dir = fs::path(xdg) / "mhbench" / "cec2022";
        else if (home && *home) dir = fs::path(home) / ".local" / "share" / "mhbench" / "cec2022";
        else
            throw std::runtime_error(
                "cec2022: no data directory: no --data-dir, MHBENCH_CEC2022_DATA, XDG_DATA_HOME or HOME");
        from = "the installed default";
    }
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw std::runtime_error(fmt::format(
            "cec2022: data directory '{}' (from {}) does not exist or is not a directory; looked at, in order: "
            "--data-dir, $MHBENCH_CEC2022_DATA, ${{XDG_DATA_HOME:-~/.local/share}}/mhbench/cec2022 "
            "(run tools/install-cec2022-data.sh to install the official files)",
            dir.string(), from));
    return dir;
}

namespace {

using detail::Instance;

// Reads whitespace-separated numbers from `file`. rows == 0: the first `count`
// numbers of the file, across lines. rows > 0: the first `count` numbers of
// each of the first `rows` lines. Every shortfall or bad token is an error
// naming the file, the line and what was expected.
std::vector<double> read_numbers(const fs::path& file, std::size_t count, int rows, const std::string& what) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw std::runtime_error(fmt::format("cec2022: cannot open '{}' ({} needed)", file.string(), what));
    std::vector<double> out;
    out.reserve(count * static_cast<std::size_t>(rows > 0 ? rows : 1));
    std::string line;
    int lineno = 0;
    std::size_t in_row = 0;
    const std::size_t total = count * static_cast<std::size_t>(rows > 0 ? rows : 1);
    while (out.size() < total && std::getline(in, line)) {
        ++lineno;
        in_row = 0;
        std::size_t pos = 0;
        while (pos < line.size()) {
            while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t' || line[pos] == '\r' ||
                                         line[pos] == '\v' || line[pos] == '\f'))
                ++pos;
            if (pos >= line.size()) break;
            std::size_t end = pos;
            while (end < line.size() && !(line[end] == ' ' || line[end] == '\t' || line[end] == '\r' ||
                                          line[end] == '\v' || line[end] == '\f'))
                ++end;
            if (rows > 0 && in_row >= count) break;  // rest of the row is not needed
            const char* b = line.data() + pos;
            const char* e = line.data() + end;
            if (*b == '+') ++b;  // from_chars takes no leading '+'
            double v = 0;
            const auto r = std::from_chars(b, e, v);
            if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
                throw std::runtime_error(fmt::format("cec2022: {}: line {}: '{}' is not a finite number ({})",
                                                     file.string(), lineno, line.substr(pos, end - pos), what));
            out.push_back(v);
            ++in_row;
            pos = end;
            if (rows == 0 && out.size() == total) break;
        }
        if (rows > 0) {
            if (in_row == 0 && line.find_first_not_of(" \t\r\v\f") == std::string::npos)
                throw std::runtime_error(fmt::format("cec2022: {}: line {}: empty line, expected {} numbers ({})",
                                                     file.string(), lineno, count, what));
            if (in_row < count)
                throw std::runtime_error(fmt::format("cec2022: {}: line {}: {} numbers, expected at least {} ({})",
                                                     file.string(), lineno, in_row, count, what));
        }
    }
    if (out.size() < total) {
        if (rows > 0)
            throw std::runtime_error(fmt::format("cec2022: {}: {} lines, expected at least {} lines of {} numbers ({})",
                                                 file.string(), lineno, rows, count, what));
        throw std::runtime_error(fmt::format("cec2022: {}: {} numbers, expected at least {} ({})", file.string(),
                                             out.size(), total, what));
    }
    return out;
}

bool defined_at(int function, int dim) {
    if (function < 1 || function > kFunctions) return false;
    if (dim != 2 && dim != 10 && dim != 20) return false;
    return !(dim == 2 && function >= 6 && function <= 8);
}

Instance load(int function, int dim, const fs::path& dir) {
    Instance d;
    d.function = function;
    d.dim = dim;
    const auto n = static_cast<std::size_t>(dim);
    static constexpr std::array<int, 13> components = {0, 1, 1, 1, 1, 1, 1, 1, 1, 5, 3, 5, 6};
    d.components = components[static_cast<std::size_t>(function)];
    const auto k = static_cast<std::size_t>(d.components);
    const fs::path shift_file = dir / fmt::format("shift_data_{}.txt", function);
    if (function <= 8)
        d.shift = read_numbers(shift_file, n, 0, fmt::format("the shift vector of F{} at D = {}", function, dim));
    else
        d.shift = read_numbers(shift_file, n, d.components,
                               fmt::format("{} shift vectors of F{} at D = {}, one a line", k, function, dim));
    if (function != 3) {  // F3 never uses its matrix (QUIRK 1)
        const fs::path mfile = dir / fmt::format("M_{}_D{}.txt", function, dim);
        d.matrix = read_numbers(mfile, k * n * n, 0,
                                fmt::format("{} {}x{} rotation matri{} of F{}", k, dim, dim, k == 1 ? "x" : "ces",
                                            function));
    }
    if (function >= 6 && function <= 8) {
        const fs::path sfile = dir / fmt::format("shuffle_data_{}_D{}.txt", function, dim);
        const auto s = read_numbers(sfile, n, 0, fmt::format("the shuffle of F{} at D = {}", function, dim));
        std::vector<bool> seen(n, false);
        for (std::size_t i = 0; i < n; ++i) {
            const double v = s[i];
            if (v != std::floor(v) || v < 1 || v > dim || seen[static_cast<std::size_t>(v) - 1])
                throw std::runtime_error(fmt::format(
                    "cec2022: {}: entry {} is {}; expected a permutation of 1..{} (the shuffle of F{})",
                    sfile.string(), i + 1, v, dim, function));
            seen[static_cast<std::size_t>(v) - 1] = true;
            d.shuffle.push_back(static_cast<int>(v));
        }
        // y = z[S - 1]: permute the rows of the matrix once.
        std::vector<double> p(n * n);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
                p[i * n + j] = d.matrix[static_cast<std::size_t>(d.shuffle[i] - 1) * n + j];
        d.matrix = std::move(p);
        // Segment sizes exactly as the official code computes them.
        std::vector<double> gp;
        if (function == 6) gp = {0.4, 0.4, 0.2};
        if (function == 7) gp = {0.1, 0.2, 0.2, 0.2, 0.1, 0.2};
        if (function == 8) gp = {0.3, 0.2, 0.2, 0.1, 0.2};
        d.segments = static_cast<int>(gp.size());
        int used = 0;
        for (int i = 0; i + 1 < d.segments; ++i) {
            d.seg_len[static_cast<std::size_t>(i)] = static_cast<int>(std::ceil(gp[static_cast<std::size_t>(i)] * dim));
            used += d.seg_len[static_cast<std::size_t>(i)];
        }
        d.seg_len[static_cast<std::size_t>(d.segments - 1)] = dim - used;
        for (int i = 1; i < d.segments; ++i)
            d.seg_start[static_cast<std::size_t>(i)] =
                d.seg_start[static_cast<std::size_t>(i - 1)] + d.seg_len[static_cast<std::size_t>(i - 1)];
        for (int i = 0; i < d.segments; ++i) {
            const int len = d.seg_len[static_cast<std::size_t>(i)];
            d.katsuura_exp[static_cast<std::size_t>(i)] = 10.0 / std::pow(1.0 * len, 1.2);
            d.katsuura_scale[static_cast<std::size_t>(i)] = 10.0 / len / len;
        }
    }
    d.ellips_coef.resize(n);
    for (int i = 0; i < dim; ++i) d.ellips_coef[static_cast<std::size_t>(i)] = std::pow(10.0, 6.0 * i / (dim - 1));
    for (int i = 0; i < dim; ++i) d.griewank_div[static_cast<std::size_t>(i)] = std::sqrt(1.0 + i);
    static constexpr std::array<std::array<double, 6>, 13> delta = {{{},
                                                                     {},
                                                                     {},
                                                                     {},
                                                                     {},
                                                                     {},
                                                                     {},
                                                                     {},
                                                                     {},
                                                                     {10, 20, 30, 40, 50},
                                                                     {20, 10, 10},
                                                                     {20, 20, 30, 30, 20},
                                                                     {10, 20, 30, 40, 50, 60}}};
    for (std::size_t c = 0; c < k && function >= 9; ++c) {
        const double dl = delta[static_cast<std::size_t>(function)][c];
        d.cf_expcoef[c] = -1.0 / (2.0 * dim * (dl * dl));
    }
    if (function == 1) {
        // Zakharov depends on z = M v only through |z|^2 and c.z. For an
        // orthogonal M (the official ones are, to rounding), |z|^2 = |v|^2 and
        // c.z = (M^T c).v: O(D) instead of O(D^2). Used only when M^T M = I
        // to 1e-13; otherwise the full rotation.
        double worst = 0;
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b) {
                double s = 0;
                for (std::size_t i = 0; i < n; ++i) s += d.matrix[i * n + a] * d.matrix[i * n + b];
                worst = std::max(worst, std::fabs(s - (a == b ? 1.0 : 0.0)));
            }
        d.zakharov_fast = worst < 1e-13;
        for (std::size_t j = 0; j < n; ++j) {
            double w = 0;
            for (std::size_t i = 0; i < n; ++i) w += 0.5 * static_cast<double>(i + 1) * d.matrix[i * n + j];
            d.zakharov_w[j] = w;
        }
    }
    return d;
}

class Function final : public Problem {
public:
    Function(Instance d, double lo, double hi)
        : Problem(fmt::format("cec2022:F{}", d.function), std::vector<double>(static_cast<std::size_t>(d.dim), lo),
                  std::vector<double>(static_cast<std::size_t>(d.dim), hi),
                  kBias[static_cast<std::size_t>(d.function - 1)]),
          d_(std::move(d)) {}

    double evaluate(std::span<const double> x) const override {
        if (x.size() != static_cast<std::size_t>(d_.dim))
            throw std::invalid_argument(fmt::format("{}: point of {} coordinates, expected {}", name(), x.size(), d_.dim));
        return kernel::evaluate<double>(d_, x.data());
    }

    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto n = static_cast<std::size_t>(d_.dim);
        if (xs.size() != out.size() * n)
            throw std::invalid_argument(fmt::format("{}: batch of {} values for {} coordinates (dimension {})", name(),
                                                    out.size(), xs.size(), d_.dim));
        const std::size_t count = out.size();
#ifdef MHBENCH_CEC2022_X86_DISPATCH
        std::size_t i = isa_ == x86::Isa::avx512 ? x86::evaluate_packs_avx512(d_, xs.data(), count, out.data())
                        : isa_ == x86::Isa::avx2 ? x86::evaluate_packs_avx2(d_, xs.data(), count, out.data())
                                                 : kernel::evaluate_packs(d_, xs.data(), count, out.data());
#else
        std::size_t i = kernel::evaluate_packs(d_, xs.data(), count, out.data());
#endif
        for (; i < count; ++i) out[i] = kernel::evaluate<double>(d_, xs.data() + i * n);
    }

private:
    Instance d_;
#ifdef MHBENCH_CEC2022_X86_DISPATCH
    x86::Isa isa_ = x86::best();
#endif
};

}  // namespace

#ifdef MHBENCH_CEC2022_X86_DISPATCH
namespace x86 {
Isa best() {
    static const Isa supported = [] {
        __builtin_cpu_init();
        if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
            __builtin_cpu_supports("avx512vl"))
            return Isa::avx512;
        return __builtin_cpu_supports("avx2") ? Isa::avx2 : Isa::base;
    }();
    // MHBENCH_CEC2022_ISA=base|avx2|avx512 caps the choice (for benchmarks and
    // tests); read whenever a problem is made.
    Isa cap = Isa::avx512;
    if (const char* e = std::getenv("MHBENCH_CEC2022_ISA"); e && *e) {
        const std::string v = e;
        cap = v == "base" ? Isa::base : v == "avx2" ? Isa::avx2 : Isa::avx512;
    }
    return std::min(cap, supported);
}
const char* name(Isa isa) { return isa == Isa::avx512 ? "avx512" : isa == Isa::avx2 ? "avx2" : "base"; }
}  // namespace x86
#endif

std::unique_ptr<Problem> make_problem(int function, int dim, const fs::path& data_dir,
                                      std::optional<std::pair<double, double>> bounds) {
    if (function < 1 || function > kFunctions)
        throw std::invalid_argument(fmt::format("cec2022: function F{} is not defined (F1..F12)", function));
    if (dim != 2 && dim != 10 && dim != 20)
        throw std::invalid_argument(
            fmt::format("cec2022: F{} is not defined at D = {} (dimensions: 2, 10, 20)", function, dim));
    if (!defined_at(function, dim))
        throw std::invalid_argument(
            fmt::format("cec2022: F{} is not defined at D = 2 (the hybrid functions F6-F8 need D = 10 or 20)", function));
    auto [lo, hi] = bounds.value_or(std::pair{-100.0, 100.0});
    return std::make_unique<Function>(load(function, dim, data_dir), lo, hi);
}

}  // namespace mh::cec2022
