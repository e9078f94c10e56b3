// LSHADE_SPACMA (Mohamed, Hadi, Fattouh, Jambi, CEC 2017), following
// ../shared/specs/algorithms/LSHADE_SPACMA.md: the authors' MATLAB code, with
// the spec's section-7 alternatives as parameters. The CMA-ES constants and
// the class-probability (FCP) update are here for the tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "optimizers/cmaes_core.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/shade_common.hpp"

namespace mh {

namespace spacma {

// §3, CMA-ES part. The learning rates are computed once from N_init
// (mu_eff0) and frozen (B3); mu, the weights and mu_eff follow N_g. The
// formulas are the shared CMA-ES core's (cmaes_core.hpp).
struct CmaConstants : cmaes::Rates {
    int mu = 0;
    std::vector<double> weights;  // w_i, i = 1..mu, normalised (sum 1)
    double mueff = 0;

    // mu = floor(n/2), w'_i = ln(n/2 + 1/2) - ln(i) (unfloored n/2), w = w'/sum w',
    // mu_eff = (sum w)^2 / sum w^2.
    void set_population(int n) {
        cmaes::Weights w;
        w.set(n / 2.0);
        mu = w.mu;
        weights = std::move(w.w);
        mueff = w.mueff;
    }

    // c_c, c_sigma, c_1, c_mu, d_sigma from the current mu_eff, and chi_N.
    void set_rates(int dim) { static_cast<cmaes::Rates&>(*this) = cmaes::Rates::from(dim, mueff); }

    static CmaConstants initial(int dim, int n_init) {
        CmaConstants c;
        c.set_population(n_init);
        c.set_rates(dim);
        return c;
    }
};

// §6.4 / B1: the class-1 probability memory update from omega1 = sum of the
// improvements of successful class-1 trials and omega2 of class-2 trials.
//   reference: M <- clamp(rate * M + (1 - rate) * omega1/(omega1+omega2), lo, hi)
//              (rate = L_rate = 0.8, the weight of the old value)
//   paper:     M <- (1 - rate) * M + rate * clamp(omega1/(omega1+omega2), lo, hi)
//              (rate = c = 0.8, the learning rate of the new information)
// If omega1 + omega2 is not positive and finite (no usable improvement) the
// old value is returned unchanged.
enum class FcpRule { Reference, Paper };
inline double fcp_update(double old, double omega1, double omega2, FcpRule rule, double rate, double lo, double hi) {
    const double ratio = omega1 / (omega1 + omega2);
    if (!(omega1 + omega2 > 0) || !std::isfinite(ratio)) return old;
    if (rule == FcpRule::Reference) return std::clamp(rate * old + (1 - rate) * ratio, lo, hi);
    return (1 - rate) * old + rate * std::clamp(ratio, lo, hi);
}

// The eigen-decomposition of the CMA-ES covariance (§5 step 14.9, §6.5): the
// shared core's, whose update() refuses a non-finite C or lambda_min <= 0.
using CmaDecomposition = cmaes::Decomposition;

}  // namespace spacma

class LshadeSpacma final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit LshadeSpacma(const Params& p);
    void minimise(EvalContext& ctx) override;

    // Tests only: a record per completed generation (allocates).
    void set_trace(shade::GenerationTrace* trace) { trace_ = trace; }

private:
    std::string init_population_;
    int n_min_, h_;
    long long schedule_max_fes_;
    double r_arc_, p_, f_lo_, f_width_, fcp_init_, fcp_rate_, fcp_min_, fcp_max_, sigma0_;
    std::string fcp_rule_, cma_init_, archive_start_rounding_;
    bool recompute_rates_, sigma_guard_;
    shade::GenerationTrace* trace_ = nullptr;
};

}  // namespace mh
