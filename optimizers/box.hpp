// Uniform points of a search box [lb, ub]: the initial populations and the
// random restarts of the optimizers. Coordinate by coordinate, x_j = lb_j +
// u (ub_j - lb_j) with u = rng.uniform() (Rng::uniform(a, b)), the points one
// after the other: one draw order for every optimizer, which their replay
// tests pin.
#pragma once

#include <cassert>
#include <cstddef>
#include <span>

#include "optimizers/rng.hpp"

namespace mh {

// Fills `rows` (row-major, a whole number of points of lb.size() coordinates).
inline void sample_box(Rng& rng, std::span<const double> lb, std::span<const double> ub, std::span<double> rows) {
    const std::size_t d = lb.size();
    assert(ub.size() == d && d > 0 && rows.size() % d == 0);
    for (std::size_t i = 0; i < rows.size(); i += d)
        for (std::size_t j = 0; j < d; ++j) rows[i + j] = rng.uniform(lb[j], ub[j]);
}

}  // namespace mh
