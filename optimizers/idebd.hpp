// The rules of IDE (L. Tang, Y. Dong, J. Liu, IEEE TEVC 19(4), 2015) in
// Bujok and Tvrdik's "IDEbd" variant as EA4eig's code runs it
// (../shared/specs/algorithms/EA4eig.md sections 3 and 5.3): the two-stage
// schedule, the superior fraction ps(g), the rank-based F and CR, and the
// choice of the "better" vector, with the code's index slip as default.
#pragma once

#include <algorithm>
#include <cmath>

#include "optimizers/rng.hpp"
#include "optimizers/shade_common.hpp"

namespace mh::idebd {

// g_max = max(1, round(max_fes / N_init)), T = g_max / 10 (real), GT = floor(g_max / 2).
struct Schedule {
    long long g_max = 1;
    double t = 0.1;
    long long gt = 0;
    static Schedule from(long long max_fes, int n_init) {
        Schedule s;
        s.g_max = std::max(1LL, static_cast<long long>(std::llround(static_cast<double>(max_fes) / n_init)));
        s.t = static_cast<double>(s.g_max) / 10;
        s.gt = s.g_max / 2;
        return s;
    }
};

// ps(g) = 0.1 + 0.9 10^(5 (g / g_max - 1)), not clamped.
inline double superior_fraction(long long g, long long g_max) {
    return 0.1 + 0.9 * std::pow(10.0, 5.0 * (static_cast<double>(g) / static_cast<double>(g_max) - 1.0));
}
inline int superior_count(double ps, int n) { return static_cast<int>(std::floor(ps * n)); }

// F_o = (o + 1)/N + sd Z re-drawn while outside (0, 1].
inline double rank_f(Rng& rng, int slot, int n, double sd) {
    const double m = static_cast<double>(slot + 1) / n;
    double f;
    do f = m + sd * rng.normal();
    while (!(f > 0 && f <= 1));
    return f;
}
// CR = (i + 1)/N + sd Z re-drawn while outside [0, 1].
inline double rank_cr(Rng& rng, int slot, int n, double sd) {
    const double m = static_cast<double>(slot + 1) / n;
    double cr;
    do cr = m + sd * rng.normal();
    while (!(cr >= 0 && cr <= 1));
    return cr;
}

enum class BetterRule {
    Code,        // only when o and r1 are both inferior; slot below(K) itself (the code's index slip)
    Candidates,  // whenever o is inferior; the below(K)-th member of the candidate list (paper)
};

// The slot of the "better" vector x_b (spec 5.3 step 3e). q = (q0, q1, q2,
// q3), r1 = q[1], n_s = the superior count. K = the number of slots in
// {0..n_s-1} that are none of q0..q3, i; one uniform is drawn (also when
// K = 0, giving u = 0).
inline int better_slot(Rng& rng, BetterRule rule, int i, int o, const int (&q)[4], int n_s, int n) {
    const int r1 = q[1];
    const bool apply = o >= n_s && (rule == BetterRule::Candidates || r1 >= n_s);
    if (!apply) return r1;
    const int top = std::min(n_s, n);
    auto excluded = [&](int s) { return s == i || s == q[0] || s == q[1] || s == q[2] || s == q[3]; };
    int k = 0;
    for (int s = 0; s < top; ++s) k += excluded(s) ? 0 : 1;
    int u = 0;
    if (k > 0) u = static_cast<int>(rng.below(static_cast<std::size_t>(k)));
    else (void)rng.uniform();  // the code draws even then
    if (rule == BetterRule::Code) return u;
    for (int s = 0, seen = 0; s < top; ++s) {
        if (excluded(s)) continue;
        if (seen++ == u) return s;
    }
    return 0;  // K = 0
}

}  // namespace mh::idebd
