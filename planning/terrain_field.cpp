#include "planning/terrain_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/rng.hpp"
#include "planning/uav_model.hpp"

namespace mh::uav {

std::vector<double> diamond_square(int levels, std::uint64_t seed, double corner, double amplitude,
                                   double roughness) {
    if (levels < 1 || levels > 14)
        throw std::invalid_argument(fmt::format("field terrain: levels L = {} must be in [1, 14]", levels));
    const int n = (1 << levels) + 1;
    const auto sn = static_cast<std::size_t>(n);
    std::vector<double> z(sn * sn, 0.0);
    auto Z = [&](int i, int j) -> double& { return z[static_cast<std::size_t>(i) * sn + static_cast<std::size_t>(j)]; };
    Rng rng(seed);
    Z(0, 0) = Z(0, n - 1) = Z(n - 1, 0) = Z(n - 1, n - 1) = corner;
    double d = amplitude;
    for (int level = 1; level <= levels; ++level) {
        const int half = 1 << (levels - level);
        const int step = 2 * half;
        // Square step: the centres.
        for (int i = half; i < n; i += step)
            for (int j = half; j < n; j += step) {
                const double m =
                    (Z(i - half, j - half) + Z(i - half, j + half) + Z(i + half, j - half) + Z(i + half, j + half)) / 4.0;
                Z(i, j) = m + (rng.uniform() - 0.5) * d;
            }
        // Diamond step: the edge midpoints.
        for (int i = 0; i < n; i += half) {
            const int j0 = (i / half) % 2 == 0 ? half : 0;
            for (int j = j0; j < n; j += step) {
                double s = 0;
                int c = 0;
                if (i - half >= 0) s += Z(i - half, j), ++c;
                if (i + half < n) s += Z(i + half, j), ++c;
                if (j - half >= 0) s += Z(i, j - half), ++c;
                if (j + half < n) s += Z(i, j + half), ++c;
                Z(i, j) = s / c + (rng.uniform() - 0.5) * d;
            }
        }
        d *= roughness;
    }
    return z;
}

FieldTerrain generate_field(const FieldParams& p) {
    if (!(p.plain >= 0 && p.plain < 1))
        throw std::invalid_argument(fmt::format("field terrain: p_plain = {} must be in [0, 1)", p.plain));
    if (p.smoothing && (p.smoothing_half_width < 0 || !(p.smoothing_sigma > 0)))
        throw std::invalid_argument("field terrain: smoothing needs half-width >= 0 and sigma > 0");
    if (!(p.cap >= 0)) throw std::invalid_argument(fmt::format("field terrain: H_cap = {} must be >= 0", p.cap));
    const std::vector<double> z = diamond_square(p.levels, p.seed, p.corner, p.amplitude, p.roughness);
    const int n = (1 << p.levels) + 1;
    const auto sn = static_cast<std::size_t>(n);

    // Edge window, exactly 0 on the first and last row/column.
    std::vector<double> w(sn);
    for (int i = 0; i < n; ++i) {
        const double u = static_cast<double>(i) / static_cast<double>(n - 1);
        w[static_cast<std::size_t>(i)] =
            (i == 0 || i == n - 1) ? 0.0 : std::pow(1.0 - std::cos(2.0 * kPi * u), p.window_exponent);
    }
    std::vector<double> r(sn * sn);
    for (std::size_t i = 0; i < sn; ++i)
        for (std::size_t j = 0; j < sn; ++j)
            r[i * sn + j] = std::abs(z[i * sn + j] - p.corner) * std::sqrt(w[i] * w[j]);

    if (p.smoothing) {
        const int hw = p.smoothing_half_width;
        std::vector<double> g(static_cast<std::size_t>(2 * hw + 1));
        double gs = 0;
        for (int a = -hw; a <= hw; ++a) {
            g[static_cast<std::size_t>(a + hw)] = std::exp(-(a * a) / (2.0 * p.smoothing_sigma * p.smoothing_sigma));
            gs += g[static_cast<std::size_t>(a + hw)];
        }
        for (auto& v : g) v /= gs;
        std::vector<double> t(sn * sn);
        // Along i (first index), zero padding, no renormalisation at the edges.
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                double s = 0;
                for (int a = -hw; a <= hw; ++a) {
                    const int ii = i + a;
                    if (ii < 0 || ii >= n) continue;
                    s += g[static_cast<std::size_t>(a + hw)] * r[static_cast<std::size_t>(ii) * sn + static_cast<std::size_t>(j)];
                }
                t[static_cast<std::size_t>(i) * sn + static_cast<std::size_t>(j)] = s;
            }
        // Then along j.
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                double s = 0;
                for (int a = -hw; a <= hw; ++a) {
                    const int jj = j + a;
                    if (jj < 0 || jj >= n) continue;
                    s += g[static_cast<std::size_t>(a + hw)] * t[static_cast<std::size_t>(i) * sn + static_cast<std::size_t>(jj)];
                }
                r[static_cast<std::size_t>(i) * sn + static_cast<std::size_t>(j)] = s;
            }
    }
    const double rmax = *std::max_element(r.begin(), r.end());

    FieldTerrain out{Dgm(n, n), rmax};
    auto h = out.dgm.values();
    for (std::size_t k = 0; k < sn * sn; ++k) {
        double v;
        if (p.height_mode == HeightMode::Normalized) {
            v = rmax > 0 ? p.peak * std::max(0.0, r[k] / rmax - p.plain) / (1.0 - p.plain) : 0.0;
        } else {
            v = p.linear_scale * r[k];
        }
        h[k] = std::clamp(v, 0.0, p.cap);
    }
    return out;
}

}  // namespace mh::uav
