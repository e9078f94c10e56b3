// NL-SHADE-LBC (Stanovov, Akhmedova, Semenkin, CEC 2022), following
// ../shared/specs/algorithms/NL-SHADE-LBC.md: the submitted C++ code, with the
// rank coefficient of the ranked entry (4) and the spec's section-7
// alternatives as parameters.
#pragma once

#include "optimizers/nl_shade_common.hpp"
#include "optimizers/optimizer.hpp"

namespace mh {

class NlShadeLbc final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit NlShadeLbc(const Params& p);
    void minimise(EvalContext& ctx) override;

    // Tests only: a record per completed generation (allocates).
    void set_trace(nlshade::GenerationTrace* trace) { trace_ = trace; }

    // Lehmer exponent at t = nfes / max_fes (B §3; `round` is D7's paper form).
    static double exponent(double start, double end, long long nfes, long long max_fes, bool round);

private:
    std::string init_population_;
    int n_min_, memory_per_dim_, max_attempts_, retry_cap_;
    double mf0_, mcr0_, smoothing_, r_arc_, p_archive_, p_b0_, p_b1_, k_rank_;
    double pf_start_, pf_end_, pcr_start_, pcr_end_, bias_, f_scale_, cr_sd_, reset_value_, eps_mean_, mean_fallback_;
    bool resample_own_, worst_exact_, shrink_random_, ties_replace_, no_success_reset_, round_exponent_, strict_;
    nlshade::GenerationTrace* trace_ = nullptr;
};

}  // namespace mh
