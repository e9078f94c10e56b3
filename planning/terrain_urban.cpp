#include "planning/terrain_urban.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/rng.hpp"

namespace mh::uav {

UrbanTerrain generate_urban(const UrbanParams& p) {
    const int lw = p.block - 2 * p.margin;
    if (p.n < 1 || p.block < 1 || lw < p.side_min + p.side_span - 1 || p.side_min < 1 || p.side_span < 1 ||
        p.k_min < 0 || p.k_span < 1)
        throw std::invalid_argument(fmt::format(
            "urban terrain: lots of {} cells (B = {}, m = {}) must hold footprints of up to {} cells", lw, p.block,
            p.margin, p.side_min + p.side_span - 1));
    UrbanTerrain out{Dgm(p.n, p.n), {}};
    Dgm& h = out.physical;
    Rng rng(p.seed);
    const int blocks = p.n / p.block;
    auto floor_draw = [&](int count) { return static_cast<int>(std::floor(rng.uniform() * count)); };
    for (int bi = 0; bi < blocks; ++bi)
        for (int bj = 0; bj < blocks; ++bj) {
            const int x0 = bi * p.block + p.margin, y0 = bj * p.block + p.margin;
            if (rng.uniform() < p.p_empty) continue;
            const int k = p.k_min + floor_draw(p.k_span);
            for (int b = 0; b < k; ++b) {
                Building g;
                g.w = p.side_min + floor_draw(p.side_span);
                g.dd = p.side_min + floor_draw(p.side_span);
                g.ox = x0 + floor_draw(lw - g.w + 1);
                g.oy = y0 + floor_draw(lw - g.dd + 1);
                const double uc = rng.uniform(), uh = rng.uniform();
                g.height = uc < p.p_low ? p.low_base + p.low_span * uh
                           : uc < p.p_low + p.p_mid ? p.mid_base + p.mid_span * uh
                                                    : p.high_base + p.high_span * uh;
                for (int i = g.ox; i < g.ox + g.w; ++i)
                    for (int j = g.oy; j < g.oy + g.dd; ++j) h.at0(i, j) = std::max(h.at0(i, j), g.height);
                out.buildings.push_back(g);
            }
        }
    for (const auto& c : p.clear_points) {
        const int i_lo = std::max(0, static_cast<int>(std::floor(c.x - p.clear_radius)) - 1);
        const int i_hi = std::min(p.n - 1, static_cast<int>(std::ceil(c.x + p.clear_radius)) + 1);
        const int j_lo = std::max(0, static_cast<int>(std::floor(c.y - p.clear_radius)) - 1);
        const int j_hi = std::min(p.n - 1, static_cast<int>(std::ceil(c.y + p.clear_radius)) + 1);
        for (int i = i_lo; i <= i_hi; ++i)
            for (int j = j_lo; j <= j_hi; ++j) {
                const double dx = i + 0.5 - c.x, dy = j + 0.5 - c.y;
                // Compare distances, not squares, as the spec states the rule.
                if (std::sqrt(dx * dx + dy * dy) <= p.clear_radius) h.at0(i, j) = 0.0;
            }
    }
    return out;
}

int dilation_half_width(double radius) { return static_cast<int>(std::ceil(radius)); }

}  // namespace mh::uav
