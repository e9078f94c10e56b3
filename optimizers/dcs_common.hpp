// Pieces shared by DCS and SiMIDCS (../shared/specs/algorithms/DCS.md and
// SiMIDCS.md): the rank-based constants, the knowledge-acquisition rate, the
// rejection sampling of partner indices, the social-impact factor, the
// boundary rules. Ranks here are 1-based, as in the specs.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <span>

#include "optimizers/rng.hpp"

namespace mh::dcs {

// Golden-ratio conjugate 2/(1+sqrt 5) (DCS.md section 3; section 7 item 1).
inline const double kGoldenRatio = 2.0 / (1.0 + std::sqrt(5.0));

// N_H of DCS = max(6, round(N*gr/3)), round half away from zero (std::round).
// 21 for N = 100, 6 for N = 30, 10 for N = 50. SiMIDCS calls it ngS.
inline int high_count(int n) {
    return std::max(6, static_cast<int>(std::round(static_cast<double>(n) * kGoldenRatio / 3.0)));
}

// phi_i = 0.25 + 0.55 sqrt(i/N), i = 1-based rank.
inline double phi(int rank, int n) {
    return 0.25 + 0.55 * std::sqrt(static_cast<double>(rank) / static_cast<double>(n));
}

// eta_i = (round(u_a phi) + [u_b <= phi]) / 2, u_a then u_b (DCS.md 5.3 step 2).
inline double draw_eta(Rng& rng, double phi_i) {
    const double ua = rng.uniform();
    const double ub = rng.uniform();
    return (std::round(ua * phi_i) + (ub <= phi_i ? 1.0 : 0.0)) / 2.0;
}

// lambda = 0.1 + 0.518 (1 - sqrt(p)) (Eq. 39 as in the code; 0.618 is a typo).
inline double lambda(double progress) { return 0.1 + 0.518 * (1.0 - std::sqrt(progress)); }

// The two progress clocks of lambda_t (DCS.md section 3 and section 7 item 3):
// reference p_t = (FE_start - N)/max_fes with FE_start the evaluations spent
// when iteration t begins; seed variant (and SiMIDCS) p_t = t/T_max.
inline double progress_fes(long long fe_start, int n, long long max_fes) {
    return static_cast<double>(fe_start - n) / static_cast<double>(max_fes);
}
inline double progress_iteration(long long t, long long t_max) {
    return static_cast<double>(t) / static_cast<double>(t_max);
}

// A uniform rank in {lo..hi} \ excluded (1-based), by rejection: draw
// lo + below(hi-lo+1) until it avoids every excluded value, as the reference's
// while-loops do. For small N where no candidate remains, the exclusions are
// dropped from the last one backwards (spec pitfall: never loop forever); an
// empty range {lo..hi} falls back to {1..n}.
inline int pick_rank(Rng& rng, int lo, int hi, int n, std::initializer_list<int> excluded) {
    if (lo > hi) {
        lo = 1;
        hi = n;
    }
    const int* ex = excluded.begin();
    std::size_t count = excluded.size();
    for (; count > 0; --count) {
        // Candidates left with the first `count` exclusions: width minus the
        // distinct excluded values inside {lo..hi}.
        int excluded_inside = 0;
        for (std::size_t e = 0; e < count; ++e) {
            bool repeat = false;
            for (std::size_t q = 0; q < e; ++q) repeat = repeat || ex[q] == ex[e];
            if (!repeat && ex[e] >= lo && ex[e] <= hi) ++excluded_inside;
        }
        if (hi - lo + 1 - excluded_inside > 0) break;
    }
    const auto width = static_cast<std::size_t>(hi - lo + 1);
    for (;;) {
        const int r = lo + static_cast<int>(rng.below(width));
        bool bad = false;
        for (std::size_t e = 0; e < count; ++e) bad = bad || ex[e] == r;
        if (!bad) return r;
    }
}

// DCS reference rule (DCS.md 5.3 step 6, the JADE rule): a violated coordinate
// becomes the midpoint of the parent and the bound; then clip.
inline void repair_parent_midpoint(std::span<double> v, std::span<const double> parent, std::span<const double> lb,
                                   std::span<const double> ub) {
    for (std::size_t d = 0; d < v.size(); ++d) {
        if (v[d] < lb[d]) v[d] = (parent[d] + lb[d]) / 2.0;
        else if (v[d] > ub[d]) v[d] = (parent[d] + ub[d]) / 2.0;
        v[d] = std::clamp(v[d], lb[d], ub[d]);
    }
}

// Plain clipping: the net effect of the seed authors' (v + bound)/2-then-clip
// (DCS.md section 7 item 9, SiMIDCS.md section 5.2 step 6).
inline void repair_clip(std::span<double> v, std::span<const double> lb, std::span<const double> ub) {
    for (std::size_t d = 0; d < v.size(); ++d) v[d] = std::clamp(v[d], lb[d], ub[d]);
}

// Stable ascending order of the fitness values (NaN sorts as +inf) into
// `order`, by insertion sort: stable, allocation-free, and nearly linear on
// the almost-sorted populations of these algorithms (the population is kept
// in the previous iteration's rank order).
inline void stable_rank_order(std::span<const double> f, std::span<std::size_t> order) {
    auto key = [&](std::size_t i) { return std::isnan(f[i]) ? std::numeric_limits<double>::infinity() : f[i]; };
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
        const double ki = key(i);
        std::size_t j = i;
        while (j > 0 && key(order[j - 1]) > ki) {
            order[j] = order[j - 1];
            --j;
        }
        order[j] = i;
    }
}

}  // namespace mh::dcs
