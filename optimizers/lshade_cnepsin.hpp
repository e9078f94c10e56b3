// LSHADE_cnEpSin (Awad, Ali, Suganthan, CEC 2017), following
// ../shared/specs/algorithms/LSHADE_cnEpSin.md: the authors' MATLAB code, with
// the spec's section-7 alternatives as parameters. The pieces specific to it
// (sinusoidal F schedules, the configuration choice) are here for the tests.
#pragma once

#include <cmath>

#include "optimizers/optimizer.hpp"
#include "optimizers/shade_common.hpp"

namespace mh {

namespace cnepsin {

inline constexpr double kPi = 3.14159265358979323846;

// §5 step 3, configuration 1 (non-adaptive, decreasing):
// F = 0.5 (sin(2 pi freq0 g + pi) (G_max - g)/G_max + 1). Literal formula: with
// freq0 = 0.5 and integer g it is 0.5 up to rounding (spec A3).
inline double sinusoid_f_config1(long long g, long long g_max, double freq0) {
    const double gd = static_cast<double>(g), gm = static_cast<double>(g_max);
    return 0.5 * (std::sin(2.0 * kPi * freq0 * gd + kPi) * (gm - gd) / gm + 1.0);
}

// §5 step 3, configuration 2 (adaptive, increasing):
// F = 0.5 (sin(2 pi freq g) (g / G_max) + 1).
inline double sinusoid_f_config2(long long g, long long g_max, double freq) {
    const double gd = static_cast<double>(g), gm = static_cast<double>(g_max);
    return 0.5 * (std::sin(2.0 * kPi * freq * gd) * (gd / gm) + 1.0);
}

// §5 step 3 after the learning period: the success rates of the last LP
// generations, S_c = sum ns_c / (sum ns_c + sum nf_c) + 0.01, and
// p1 = S1 / (S1 + S2).
inline double config1_probability(double ns1, double nf1, double ns2, double nf2) {
    const double s1 = ns1 / (ns1 + nf1) + 0.01;
    const double s2 = ns2 / (ns2 + nf2) + 0.01;
    return s1 / (s1 + s2);
}

// The reference's choice: configuration 1 iff p1 > p2 (ties go to 2; A2).
inline int choose_config_deterministic(double p1) { return p1 > 1.0 - p1 ? 1 : 2; }

}  // namespace cnepsin

class LshadeCnEpSin final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit LshadeCnEpSin(const Params& p);
    void minimise(EvalContext& ctx) override;

    // Tests only: a record per completed generation (allocates).
    void set_trace(shade::GenerationTrace* trace) { trace_ = trace; }

    // G_max for a run with budget max_fes (§3, A1): the `gmax` parameter if > 0,
    // else the number of generations of the LPSR schedule planned for
    // schedule_budget(schedule_max_fes, max_fes) (at least 1).
    long long horizon(int n_init, long long max_fes) const;

private:
    std::string init_population_;
    int n_min_, h_, lp_;
    long long gmax_, schedule_max_fes_;
    double r_arc_, p_, pb_, ps_, freq0_, cond_max_;
    bool repair_rotated_;
    std::string config_choice_, archive_start_rounding_;
    shade::GenerationTrace* trace_ = nullptr;
};

}  // namespace mh
