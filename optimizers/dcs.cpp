// DCS, Differentiated Creative Search (Duankhan et al. 2024), implemented from
// ../shared/specs/algorithms/DCS.md with the reference code's rules
// (minikku/Differentiated-Creative-Search, DCS.m) as defaults. The seed
// authors' variant is bound_rule = clip, lambda_clock = iteration (section 7).
// Section numbers below are the spec's.
//
// Each iteration sorts the population (5.1) and updates the individuals one
// after the other in rank order (5.3): the worst may be regenerated on the
// box diagonal, the N_H best take the divergent move with a Linnik step, the
// others the convergent move towards the current best. Each trial is
// evaluated and greedily kept at once, so evaluations are one at a time.
#include <algorithm>
#include <cmath>
#include <vector>

#include "optimizers/box.hpp"
#include "optimizers/dcs_common.hpp"
#include "optimizers/linnik.hpp"
#include "optimizers/optimizer.hpp"

namespace mh {
namespace {

class DCS final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "DCS";
        i.description = "Differentiated Creative Search: rank-differentiated divergent (Linnik) and convergent moves";
        i.reference =
            "P. Duankhan, K. Sunat, S. Chiewchanwattana, P. Nasa-ngium, The Differentiated Creative Search (DCS), "
            "Expert Systems with Applications 252 (2024) 123734, doi 10.1016/j.eswa.2024.123734; reference code "
            "DCS.m of minikku/Differentiated-Creative-Search";
        using P = ParamSpec;
        i.params = {
            P::choice("bound_rule", "parent-midpoint", {"parent-midpoint", "clip"},
                      "spec 7.9: (x_i + bound)/2 for a violated coordinate (reference) or clip to the bound (seed authors)"),
            P::choice("lambda_clock", "fes", {"fes", "iteration"},
                      "spec 7.3: lambda_t progress (FE_start - N)/max_fes (reference) or t/T_max (seed authors)"),
            P::boolean("low_vector", false,
                       "spec 7.7: regenerate the worst with one random number per dimension instead of one scalar"),
            P::boolean("strict_greedy", false, "spec 7.10: keep a trial only if strictly better (paper) instead of <="),
            P::boolean("linnik_indicator", false, "spec 7.6: indicator [u3 >= 0.5] instead of sign(u3 - 0.5) in the Linnik step"),
            P::choice("pairing", "code", {"code", "paper"},
                      "spec 7.4: lambda with r2 in {N_H+1..N}, omega with r1 (code), or lambda with R' in {2..N}, omega with R'' in {N_H+1..N}"),
            P::real("pc", 0.5, 0.0, 1.0, "probability that the worst individual is regenerated"),
        };
        return i;
    }

    explicit DCS(const Params& p)
        : parent_midpoint_(p.choice("bound_rule") == "parent-midpoint"),
          iteration_clock_(p.choice("lambda_clock") == "iteration"),
          low_vector_(p.boolean("low_vector")),
          strict_(p.boolean("strict_greedy")),
          indicator_(p.boolean("linnik_indicator")),
          paper_pairing_(p.choice("pairing") == "paper"),
          pc_(p.real("pc")) {}

    void minimise(EvalContext& ctx) override {
        const int n = ctx.population();
        const auto N = static_cast<std::size_t>(n);
        const auto D = static_cast<std::size_t>(ctx.dim());
        const auto lb = ctx.lower();
        const auto ub = ctx.upper();
        Rng& rng = ctx.rng();
        const int n_high = dcs::high_count(n);  // section 3: N_H
        const long long t_max = std::max(1LL, ctx.max_fes() / n);  // only for lambda_clock = iteration

        std::vector<double> X(N * D), f(N), Xtmp(N * D), ftmp(N), v(D), phi(N);
        std::vector<std::size_t> order(N);
        for (int r = 1; r <= n; ++r) phi[static_cast<std::size_t>(r - 1)] = dcs::phi(r, n);

        // Section 4: uniform initial population (already inside the box).
        sample_box(rng, lb, ub, X);
        // A budget below N evaluates the first max_fes points (the rest +inf) and ends the run.
        ctx.evaluate_batch(X, f);

        for (long long t = 1; !ctx.exhausted(); ++t) {
            // 5.1: stable sort, g = best, lambda_t once per iteration.
            dcs::stable_rank_order(f, order);
            for (std::size_t r = 0; r < N; ++r) {
                std::copy_n(X.begin() + static_cast<std::ptrdiff_t>(order[r] * D), D,
                            Xtmp.begin() + static_cast<std::ptrdiff_t>(r * D));
                ftmp[r] = f[order[r]];
            }
            X.swap(Xtmp);
            f.swap(ftmp);
            std::size_t g = 0;
            double f_best = f[0];
            const double progress = iteration_clock_ ? dcs::progress_iteration(std::min(t, t_max), t_max)
                                                     : dcs::progress_fes(ctx.used(), n, ctx.max_fes());
            const double lambda = dcs::lambda(progress);

            for (std::size_t i = 0; i < N; ++i) {
                if (ctx.exhausted()) return;  // 5.3 step 1
                const int rank = static_cast<int>(i) + 1;
                const double* xi = X.data() + i * D;
                const double eta = dcs::draw_eta(rng, phi[i]);  // step 2
                const std::size_t j_rand = rng.below(D);       // step 3
                std::copy_n(xi, D, v.begin());                 // step 4
                if (rank == n && rng.uniform() < pc_) {
                    // Low Performer: a point on the box diagonal (one scalar), or per dimension (item 7).
                    if (low_vector_) {
                        sample_box(rng, lb, ub, v);
                    } else {
                        const double u = rng.uniform();
                        for (std::size_t d = 0; d < D; ++d) v[d] = lb[d] + u * (ub[d] - lb[d]);
                    }
                } else if (rank <= n_high) {
                    // High Performer: divergent thinking, base x_r1 plus a Linnik step.
                    const auto r1 =
                        static_cast<std::size_t>(dcs::pick_rank(rng, 1, n, n, {rank, static_cast<int>(g) + 1}) - 1);
                    const double* xr1 = X.data() + r1 * D;
                    for (std::size_t d = 0; d < D; ++d) {
                        const double u = rng.uniform();
                        if (u <= eta || d == j_rand) v[d] = xr1[d] + linnik::step(rng, indicator_);
                    }
                } else {
                    // Average Performer: convergent thinking, Eq. 38 as in the code.
                    const int gr = static_cast<int>(g) + 1;
                    std::size_t lam_idx = 0, om_idx = 0;
                    if (paper_pairing_) {
                        lam_idx = static_cast<std::size_t>(dcs::pick_rank(rng, 2, n, n, {rank}) - 1);
                        om_idx = static_cast<std::size_t>(dcs::pick_rank(rng, n_high + 1, n, n, {rank}) - 1);
                    } else {
                        const int r1 = dcs::pick_rank(rng, 1, n, n, {rank, gr});
                        const int r2 = dcs::pick_rank(rng, n_high + 1, n, n, {rank, gr, r1});
                        om_idx = static_cast<std::size_t>(r1 - 1);
                        lam_idx = static_cast<std::size_t>(r2 - 1);
                    }
                    const double omega = rng.uniform();
                    const double* xg = X.data() + g * D;
                    const double* xl = X.data() + lam_idx * D;
                    const double* xo = X.data() + om_idx * D;
                    for (std::size_t d = 0; d < D; ++d) {
                        const double u = rng.uniform();
                        if (u <= eta || d == j_rand) v[d] = xg[d] + lambda * (xl[d] - xi[d]) + omega * (xo[d] - xi[d]);
                    }
                }
                // Step 6: boundary repair; steps 7-8: evaluate, greedy with <= (ties accepted).
                if (parent_midpoint_) dcs::repair_parent_midpoint(v, {xi, D}, lb, ub);
                else dcs::repair_clip(v, lb, ub);
                const double fv = ctx.evaluate(v);
                if (strict_ ? fv < f[i] : fv <= f[i]) {
                    std::copy(v.begin(), v.end(), X.begin() + static_cast<std::ptrdiff_t>(i * D));
                    f[i] = fv;
                    if (fv < f_best) {
                        f_best = fv;
                        g = i;
                    }
                }
            }
        }
    }

private:
    bool parent_midpoint_;
    bool iteration_clock_;
    bool low_vector_;
    bool strict_;
    bool indicator_;
    bool paper_pairing_;
    double pc_;
};

}  // namespace

MH_REGISTER_OPTIMIZER(DCS)

}  // namespace mh
