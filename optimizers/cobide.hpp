// CoBiDE's control parameters (Y. Wang, H.-X. Li, T. Huang, L. Li, Applied
// Soft Computing 18, 2014) as EA4eig uses them (../shared/specs/algorithms/
// EA4eig.md sections 3 and 5.0 "cobide_draw"): per individual, F from a
// two-Cauchy mixture re-drawn while negative and truncated at 1, CR from a
// two-Cauchy mixture clipped to [0, 1].
#pragma once

#include "optimizers/rng.hpp"

namespace mh::cobide {

struct Mixture {
    double f_lo = 0.65, f_hi = 1.0, cr_lo = 0.1, cr_hi = 0.95, scale = 0.1;
};

struct Parameters {
    double f = 0, cr = 0;
};

// Draw order: coin, Cauchy [, coin, Cauchy ...] for F (repeated while F < 0;
// F = 0 is accepted), then coin, Cauchy for CR.
inline Parameters draw(Rng& rng, const Mixture& m = {}) {
    Parameters p;
    do p.f = rng.uniform() < 0.5 ? rng.cauchy(m.f_lo, m.scale) : rng.cauchy(m.f_hi, m.scale);
    while (p.f < 0);
    if (p.f > 1) p.f = 1;
    p.cr = rng.uniform() < 0.5 ? rng.cauchy(m.cr_lo, m.scale) : rng.cauchy(m.cr_hi, m.scale);
    p.cr = p.cr < 0 ? 0.0 : (p.cr > 1 ? 1.0 : p.cr);
    return p;
}

}  // namespace mh::cobide
