#include "planning/dgm.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace mh::uav {

Dgm::Dgm(int nx, int ny, double fill) : nx_(nx), ny_(ny) {
    if (nx < 1 || ny < 1) throw std::invalid_argument(fmt::format("DGM size {} x {}: both must be >= 1", nx, ny));
    h_.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), fill);
}

Dgm max_per_cell(int nx, int ny, std::span<const HeightSample> samples, double base) {
    Dgm d(nx, ny, base);
    std::vector<char> seen(d.values().size(), 0);
    for (const auto& s : samples) {
        const int i = d.cell_x(s.x), j = d.cell_y(s.y);
        const auto k = static_cast<std::size_t>(i - 1) * static_cast<std::size_t>(ny) + static_cast<std::size_t>(j - 1);
        double& c = d.at(i, j);
        c = seen[k] ? std::max(c, s.h) : s.h;
        seen[k] = 1;
    }
    return d;
}

namespace {

// out[k] = max in[k - w .. k + w] (clipped), for `n` values `stride` apart.
void running_max(const double* in, double* out, int n, std::size_t stride, int w) {
    for (int k = 0; k < n; ++k) {
        const int a = std::max(0, k - w), b = std::min(n - 1, k + w);
        double m = in[static_cast<std::size_t>(a) * stride];
        for (int t = a + 1; t <= b; ++t) m = std::max(m, in[static_cast<std::size_t>(t) * stride]);
        out[static_cast<std::size_t>(k) * stride] = m;
    }
}

}  // namespace

Dgm dilate_square(const Dgm& h, int wd) {
    if (wd < 0) throw std::invalid_argument(fmt::format("dilation half-width {} must be >= 0", wd));
    if (wd == 0) return h;
    const int nx = h.nx(), ny = h.ny();
    Dgm tmp(nx, ny), out(nx, ny);
    const auto sny = static_cast<std::size_t>(ny);
    // Pass 1 along x (the first index), pass 2 along y.
    for (int j = 0; j < ny; ++j)
        running_max(h.values().data() + j, tmp.values().data() + j, nx, sny, wd);
    for (int i = 0; i < nx; ++i)
        running_max(tmp.values().data() + static_cast<std::size_t>(i) * sny,
                    out.values().data() + static_cast<std::size_t>(i) * sny, ny, 1, wd);
    return out;
}

Dgm dilate_disc(const Dgm& h, int wd) {
    if (wd < 0) throw std::invalid_argument(fmt::format("dilation half-width {} must be >= 0", wd));
    const int nx = h.nx(), ny = h.ny();
    const double r2 = (wd + 0.5) * (wd + 0.5);
    Dgm out(nx, ny);
    for (int i = 1; i <= nx; ++i)
        for (int j = 1; j <= ny; ++j) {
            double m = h.at(i, j);
            for (int di = -wd; di <= wd; ++di)
                for (int dj = -wd; dj <= wd; ++dj) {
                    const int a = i + di, b = j + dj;
                    if (a < 1 || a > nx || b < 1 || b > ny) continue;
                    if (static_cast<double>(di * di + dj * dj) <= r2) m = std::max(m, h.at(a, b));
                }
            out.at(i, j) = m;
        }
    return out;
}

std::uint64_t dgm_checksum(const Dgm& h) noexcept {
    std::uint64_t f = 0xCBF29CE484222325ULL;
    for (double v : h.values()) {
        const auto u = std::bit_cast<std::uint64_t>(v);
        for (int b = 0; b < 8; ++b) {
            f ^= (u >> (8 * b)) & 0xFFu;
            f *= 0x100000001B3ULL;
        }
    }
    return f;
}

}  // namespace mh::uav
