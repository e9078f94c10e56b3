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
#include "optimizers/printable.hpp"
#include "optimizers/rng.hpp"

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

// The numbers of an official data file, row-major. The file must hold
// exactly `rows` lines of `cols` numbers each (the size of the official file
// for its function and dimension; blank lines at its end are allowed): a
// file of another size (e.g. a D = 20 matrix copied over a D = 10 one) is an
// error naming the file and the expected and found counts, a bad token one
// naming the line. The file and the hash of its bytes go to `inputs`.
std::vector<double> read_table(const fs::path& file, std::size_t rows, std::size_t cols, const std::string& what,
                               std::vector<InputFile>& inputs) {
    // The largest official file holds 4000 numbers (about 100 kB).
    constexpr std::size_t kMaxBytes = 4u << 20;
    std::error_code ec;
    std::ifstream in(file, std::ios::binary);
    if (!in || fs::is_directory(file, ec))
        throw std::runtime_error(fmt::format("cec2022: cannot open '{}' ({} needed)", file.string(), what));
    std::string text(kMaxBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxBytes)
        throw std::runtime_error(fmt::format("cec2022: {}: more than {} MiB, larger than any official data file ({})",
                                             file.string(), kMaxBytes >> 20, what));
    const auto expected = [&] {
        return fmt::format("expected exactly {} line{} of {} numbers ({}, as in the official data)", rows,
                           rows == 1 ? "" : "s", cols, what);
    };
    std::vector<double> out;
    out.reserve(rows * cols);
    std::vector<std::size_t> per_line;  // numbers on each line, up to the last non-blank one
    std::size_t lines = 0;
    for (std::size_t pos = 0; pos < text.size();) {
        const std::size_t nl = std::min(text.find('\n', pos), text.size());
        ++lines;
        std::size_t count = 0;
        auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
        for (std::size_t i = pos; i < nl;) {
            while (i < nl && blank(text[i])) ++i;
            if (i >= nl) break;
            std::size_t end = i;
            while (end < nl && !blank(text[end])) ++end;
            const char* b = text.data() + i;
            const char* e = text.data() + end;
            if (*b == '+') ++b;  // from_chars takes no leading '+'
            double v = 0;
            const auto r = std::from_chars(b, e, v);
            if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
                throw std::runtime_error(fmt::format("cec2022: {}: line {}: '{}' is not a finite number ({})",
                                                     file.string(), lines, printable(text.substr(i, end - i)), what));
            if (out.size() < rows * cols) out.push_back(v);
            ++count;
            i = end;
        }
        per_line.push_back(count);
        pos = nl + 1;
    }
    while (!per_line.empty() && per_line.back() == 0) per_line.pop_back();  // blank lines at the end
    std::size_t total = 0;
    for (auto c : per_line) total += c;
    if (total != rows * cols || per_line.size() != rows)
        throw std::runtime_error(fmt::format("cec2022: {}: {} numbers on {} line{}, {}", file.string(), total,
                                             per_line.size(), per_line.size() == 1 ? "" : "s", expected()));
    for (std::size_t l = 0; l < rows; ++l)
        if (per_line[l] != cols)
            throw std::runtime_error(fmt::format("cec2022: {}: line {}: {} numbers, {}", file.string(), l + 1,
                                                 per_line[l], expected()));
    inputs.push_back({fs::absolute(file).string(), fnv1a64(text)});
    return out;
}

// The first `count` numbers of each of the first `rows` rows of a table of `cols` columns.
std::vector<double> leading(const std::vector<double>& table, std::size_t cols, std::size_t rows, std::size_t count) {
    std::vector<double> out;
    for (std::size_t r = 0; r < rows; ++r)
        out.insert(out.end(), table.begin() + static_cast<std::ptrdiff_t>(r * cols),
                   table.begin() + static_cast<std::ptrdiff_t>(r * cols + count));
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
    // The official files: a shift file holds one (F1-F7) or ten (F8-F12)
    // lines of 100 numbers; a matrix file one D x D matrix (F1-F8) or ten
    // (F9-F12; eight at D = 2), D numbers a line; a shuffle file D numbers.
    constexpr std::size_t kShiftColumns = 100;
    const fs::path shift_file = dir / fmt::format("shift_data_{}.txt", function);
    const auto shifts = read_table(shift_file, function <= 7 ? 1 : 10, kShiftColumns,
                                   function <= 8 ? fmt::format("the shift vector of F{}", function)
                                                 : fmt::format("the {} shift vectors of F{}, one a line", k, function),
                                   d.inputs);
    d.shift = leading(shifts, kShiftColumns, function <= 8 ? 1 : k, n);
    if (function != 3) {  // F3 never uses its matrix (QUIRK 1)
        const fs::path mfile = dir / fmt::format("M_{}_D{}.txt", function, dim);
        const std::size_t matrices = function <= 8 ? 1 : dim == 2 ? 8 : 10;
        const auto m = read_table(mfile, matrices * n, n,
                                  fmt::format("{} {}x{} rotation matri{} of F{}, {} used", matrices, dim, dim,
                                              matrices == 1 ? "x" : "ces", function, k),
                                  d.inputs);
        d.matrix.assign(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(k * n * n));
    }
    if (function >= 6 && function <= 8) {
        const fs::path sfile = dir / fmt::format("shuffle_data_{}_D{}.txt", function, dim);
        const auto s = read_table(sfile, 1, n, fmt::format("the shuffle of F{} at D = {}", function, dim), d.inputs);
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
          d_(std::move(d)) {
        set_inputs(d_.inputs);
    }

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
