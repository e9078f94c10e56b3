// jSO's parameter rules (J. Brest, M. S. Maucec, B. Boskovic, CEC 2017) as
// functions of the evaluation count, in the form EA4eig's code uses them
// (../shared/specs/algorithms/EA4eig.md sections 3 and 5.5): the linearly
// shrinking p-best fraction, the CR floors, the F cap and the weighted F_w of
// current-to-pbest-w/1. All `fes` are the count at the start of the
// generation. The memories are shade::SuccessMemory with jSO's rules
// (memory()).
#pragma once

#include <algorithm>
#include <cmath>

#include "optimizers/shade_common.hpp"

namespace mh::jso {

// pp = p_max - (p_max - p_min) fes / max_fes; p = max(2, ceil(pp N)), at most N.
inline int pbest_count(double p_max, double p_min, long long fes, long long max_fes, int n) {
    const double pp = p_max - (p_max - p_min) * static_cast<double>(fes) / static_cast<double>(max_fes);
    return std::min(n, std::max(2, static_cast<int>(std::ceil(pp * n))));
}

// CR = max(CR, 0.7) in the first quarter of the budget, max(CR, 0.6) in the second.
inline double cr_floor(double cr, long long fes, long long max_fes) {
    const auto f = static_cast<double>(fes), m = static_cast<double>(max_fes);
    if (f < 0.25 * m) return std::max(cr, 0.7);
    if (f < 0.5 * m) return std::max(cr, 0.6);
    return cr;
}

// F = min(F, 0.7) before 60 % of the budget.
inline double f_cap(double f, long long fes, long long max_fes) {
    return static_cast<double>(fes) < 0.6 * static_cast<double>(max_fes) ? std::min(f, 0.7) : f;
}

// F_w = 0.7 F before 20 %, 0.8 F before 40 %, else 1.2 F.
inline double f_weighted(double f, long long fes, long long max_fes) {
    const auto e = static_cast<double>(fes), m = static_cast<double>(max_fes);
    if (e < 0.2 * m) return 0.7 * f;
    if (e < 0.4 * m) return 0.8 * f;
    return 1.2 * f;
}

// M_F = (0.3, .., 0.3, 0.9), M_CR = (0.8, .., 0.8, 0.9): slot H-1 is fixed;
// each update is averaged with the old value; the terminal rule is the code's
// "averaged" one or L-SHADE's sticky one.
inline shade::SuccessMemory memory(int h, bool sticky_terminal) {
    shade::SuccessMemory m(h, 0.3, 0.8, sticky_terminal ? shade::TerminalRule::Sticky : shade::TerminalRule::Averaged,
                           {.fixed_tail = 1, .average_with_old = true});
    m.set_slot(h - 1, 0.9, 0.9);
    return m;
}

}  // namespace mh::jso
