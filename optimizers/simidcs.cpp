// SiMIDCS (Hu, He, Abdel Salam, Wei 2026), implemented from
// ../shared/specs/algorithms/SiMIDCS.md with the recommended readings (the
// authors' SiMlDCS.m) as defaults; every alternative of the spec's section 7
// is a parameter. Section numbers below are the spec's.
//
// Outline: Halton-RR2 initial population (section 4); each iteration sorts the
// population (5.1), snapshots it with its squared-distance matrix, then
// updates the individuals one after the other in rank order (5.2): the worst
// 5% may take the nutcracker recovery move (5.3), ranks 1-2 the DCS divergent
// move with a Linnik step (5.4), the rest the DCS convergent move whose
// non-crossed coordinates follow AROA's attraction-repulsion term (5.5). Each
// trial is clipped, evaluated and greedily kept (ties accepted) at once, so
// evaluations are one at a time (a later trial depends on earlier results).
#include "optimizers/simidcs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/attraction_repulsion.hpp"
#include "optimizers/box.hpp"
#include "optimizers/dcs_common.hpp"
#include "optimizers/halton.hpp"
#include "optimizers/linnik.hpp"

namespace mh {

namespace simidcs {

Role role(int rank, int n, bool literal_split) {
    bool low = false;
    if (literal_split) {
        const int n_low = static_cast<int>(std::floor(0.95 * static_cast<double>(n)));
        low = rank > n - n_low;
    } else {
        low = static_cast<double>(rank) > 0.95 * static_cast<double>(n);
    }
    if (low) return Role::LowCandidate;
    return rank <= 2 ? Role::High : Role::Average;
}

long long horizon(long long max_fes, int n, bool minus_init) {
    const long long t = minus_init ? (max_fes - n) / n : max_fes / n;
    return std::max(1LL, t);
}

int neighbour_count(long long t, long long t_max, int n, bool ceil_rule) {
    const double q = 1.0 - static_cast<double>(t) / static_cast<double>(t_max);
    const double k = ceil_rule ? std::ceil(q * static_cast<double>(n)) : std::floor(q * static_cast<double>(n)) + 1.0;
    return static_cast<int>(std::clamp(k, 1.0, static_cast<double>(n)));
}

}  // namespace simidcs

AlgorithmInfo SiMIDCS::info() {
    AlgorithmInfo i;
    i.name = "SiMIDCS";
    i.description =
        "Self-improving and multi-level differentiated creative search: DCS with Halton-RR2 start, "
        "nutcracker recovery for the worst 5% and AROA attraction-repulsion for average performers";
    i.reference =
        "G. Hu, P. He, M. Abdel Salam, G. Wei, A novel framework for 4D UAV swarm path planning, Applied "
        "Mathematical Modelling 150 (2026) 116383, doi 10.1016/j.apm.2025.116383; reference code SiMlDCS.m "
        "(hepeidong1/MyBlog, articles/article2/SiMlDCS_CODE.zip)";
    using P = ParamSpec;
    i.params = {
        P::choice("eq57_base", "best", {"best", "self"},
                  "spec 7.1: base of the crossed coordinates in Eq. 57, current best (code) or x_i (text)"),
        P::choice("pairing", "code", {"code", "paper"},
                  "spec 7.2: lambda with r2 in {ngS+1..N}, omega with r1 (code), or the paper's R', R'' sets"),
        P::choice("r2_pool", "ngs", {"ngs", "high"},
                  "spec 7.2: pool of r2, {ngS+1..N} (code) or {N_H+1..N} = {3..N}"),
        P::real("beta", 2.375, 0.0, 1e6, "spec 7.3: community-influence factor of Eq. 57 (2.5*0.95; AROA scale 0.95)"),
        P::boolean("ar_normalise", true, "spec 7.6: divide the attraction-repulsion sum by N"),
        P::choice("ar_sign", "aroa", {"aroa", "flipped"},
                  "spec 7.4: sign(f_j - f_i) as AROA (default) or the literal sign(f_i - f_j)"),
        P::choice("ar_distance", "squared", {"squared", "euclidean"},
                  "spec 7.5: distances of the attraction-repulsion weight"),
        P::choice("ar_fitness", "live", {"live", "snapshot"},
                  "spec 7.7: fitness inside sign(), live (code) or from the iteration-start snapshot"),
        P::choice("neighbours", "floor-plus-one", {"floor-plus-one", "ceil"},
                  "spec 7.8: k_t = floor((1-t/T)N)+1 (code) or ceil((1-t/T)N)"),
        P::choice("split", "code", {"code", "literal"},
                  "spec 7.9: Low = ranks > 0.95N (code) or the worst floor(0.95N) ranks (Eq. 61 literal)"),
        P::choice("learning_rate", "per-individual", {"per-individual", "per-iteration"},
                  "spec 7.10: Eq. 49 coin drawn per Low individual (code) or once per iteration"),
        P::boolean("rp_old_branch", true,
                   "spec 7.12: the theta == pi/2 branch of Eqs. 50-51 using the previous reference points"),
        P::choice("rp_correction", "per-individual", {"per-individual", "per-iteration"},
                  "spec 7.14: coin pairs of the Eqs. 54-55 correction, per reference point and individual, or per iteration"),
        P::choice("rp_choice", "fresh", {"fresh", "reuse"},
                  "spec 7.15: Eq. 56 branch coin fresh (code) or reusing the RP1 correction coin"),
        P::choice("recovery_partner", "c3", {"c3", "c1-c2"},
                  "spec 7.16: subtracted individual of Eq. 56, fresh c3 (code) or c1 for RP1 / c2 for RP2"),
        P::choice("update", "sequential", {"sequential", "generational"},
                  "spec 7.18: evaluate and select each trial at once (code) or all trials after generation"),
        P::choice("bound_rule", "clip", {"clip", "parent-midpoint"},
                  "spec 7.19: trial repair, clip (code's net effect) or DCS's (x_i + bound)/2"),
        P::boolean("linnik_indicator", false, "spec 7.21: indicator [u3 >= 0.5] instead of sign(u3 - 0.5) in the Linnik step"),
        P::choice("init", "halton-rr2", {"halton-rr2", "halton-rr2-noskip", "uniform"},
                  "spec 7.23: Halton-RR2 with Skip 1000 / Leap 100 (code), MATLAB defaults Skip = Leap = 0, or uniform random"),
        P::choice("horizon", "max-fes", {"max-fes", "max-fes-minus-init"},
                  "spec 7.24: T_max = floor(max_fes/N) (code) or floor((max_fes-N)/N)"),
        P::real("pc", 0.5, 0.0, 1.0, "probability that a Low-rank individual takes the recovery move"),
        P::real("prb", 0.2, 0.0, 1.0, "per-dimension probability of the random term of the second reference point"),
    };
    return i;
}

SiMIDCS::SiMIDCS(const Params& p) {
    s_.base_self = p.choice("eq57_base") == "self";
    s_.paper_pairing = p.choice("pairing") == "paper";
    s_.r2_pool_high = p.choice("r2_pool") == "high";
    s_.beta = p.real("beta");
    s_.ar_normalise = p.boolean("ar_normalise");
    s_.ar_flipped = p.choice("ar_sign") == "flipped";
    s_.ar_euclidean = p.choice("ar_distance") == "euclidean";
    s_.ar_snapshot_fitness = p.choice("ar_fitness") == "snapshot";
    s_.ceil_neighbours = p.choice("neighbours") == "ceil";
    s_.literal_split = p.choice("split") == "literal";
    s_.a_per_iteration = p.choice("learning_rate") == "per-iteration";
    s_.rp_old_branch = p.boolean("rp_old_branch");
    s_.correction_per_iteration = p.choice("rp_correction") == "per-iteration";
    s_.rp_choice_reuse = p.choice("rp_choice") == "reuse";
    s_.partner_c1c2 = p.choice("recovery_partner") == "c1-c2";
    s_.generational = p.choice("update") == "generational";
    s_.parent_midpoint = p.choice("bound_rule") == "parent-midpoint";
    s_.linnik_indicator = p.boolean("linnik_indicator");
    s_.init = p.choice("init");
    s_.horizon_minus_init = p.choice("horizon") == "max-fes-minus-init";
    s_.pc = p.real("pc");
    s_.prb = p.real("prb");
}

void SiMIDCS::minimise(EvalContext& ctx) {
    const int n = ctx.population();
    const int dim = ctx.dim();
    const auto N = static_cast<std::size_t>(n);
    const auto D = static_cast<std::size_t>(dim);
    const auto lb = ctx.lower();
    const auto ub = ctx.upper();
    Rng& rng = ctx.rng();
    if (evals_) evals_->clear();

    const long long t_max = simidcs::horizon(ctx.max_fes(), n, s_.horizon_minus_init);  // section 3
    const int ngs = dcs::high_count(n);  // only the lower end of the r2 pool (section 3)
    const double ar_scale =
        (s_.ar_flipped ? -1.0 : 1.0) * s_.beta / (s_.ar_normalise ? static_cast<double>(n) : 1.0);

    // All buffers once per run; nothing is allocated inside the iterations.
    std::vector<double> X(N * D), f(N), Xm(N * D), S(N * N), fm(N), Xtmp(N * D), ftmp(N);
    // The previous snapshot and its squared distances: each iteration's matrix
    // is updated from them, recomputing only the rows that moved (bit for bit
    // the full matrix, see update_squared_distance_matrix).
    std::vector<double> Xm_prev(N * D), Ssq(N * N), Ssq_prev(N * N);
    std::vector<unsigned char> same_rows(N);
    bool have_prev = false;
    std::vector<double> V(s_.generational ? N * D : D), fv(N), rp1(D), rp2(D), rp_old(2 * D, 0.0), C(D);
    std::vector<std::size_t> order(N);
    std::vector<double> scratch(N);
    std::vector<double> phi(N);
    for (int r = 1; r <= n; ++r) phi[static_cast<std::size_t>(r - 1)] = dcs::phi(r, n);

    // Section 4: initial population (deterministic Halton-RR2 by default).
    if (s_.init == "uniform") {
        sample_box(rng, lb, ub, X);
    } else {
        const bool skip = s_.init == "halton-rr2";
        const auto u = halton::rr2_points(N, dim, skip ? 1000 : 0, skip ? 100 : 0);
        for (std::size_t i = 0; i < N; ++i)
            for (std::size_t d = 0; d < D; ++d) X[i * D + d] = lb[d] + u[i * D + d] * (ub[d] - lb[d]);
    }
    // A budget below N evaluates the first max_fes points (the rest read +inf)
    // and ends the run: a correct short run.
    const auto n_init = ctx.evaluate_batch(X, f);
    if (evals_) evals_->push_back(static_cast<long long>(n_init));

    for (long long t = 1; !ctx.exhausted(); ++t) {
        const long long used_at_start = ctx.used();
        // Only the max-fes-minus-init horizon can run past T_max (to spend the
        // rest of the budget); those iterations use the schedules of t = T_max.
        const long long tc = std::min(t, t_max);
        const double progress = static_cast<double>(tc) / static_cast<double>(t_max);

        // 5.1 step 1: stable ascending sort; index i = rank - 1 from here on.
        dcs::stable_rank_order(f, order);
        for (std::size_t r = 0; r < N; ++r) {
            std::copy_n(X.begin() + static_cast<std::ptrdiff_t>(order[r] * D), D,
                        Xtmp.begin() + static_cast<std::ptrdiff_t>(r * D));
            ftmp[r] = f[order[r]];
        }
        X.swap(Xtmp);
        f.swap(ftmp);
        std::size_t g = 0;           // 5.1 step 2: index of the current best
        double f_best = f[0];
        const double lambda = dcs::lambda(progress);  // step 3, Eq. 39
        Xm.swap(Xm_prev);                              // keep the previous snapshot
        Xm = X;                                        // step 4: snapshot and distances
        if (have_prev) {
            // Row r of Xm was row order[r] of the previous snapshot, unless it moved.
            Ssq.swap(Ssq_prev);
            update_squared_distance_matrix(Xm, Xm_prev, Ssq_prev, order, N, D, Ssq, same_rows);
        } else {
            squared_distance_matrix(Xm, N, D, Ssq);
            have_prev = true;
        }
        if (s_.ar_euclidean)
            for (std::size_t e = 0; e < N * N; ++e) S[e] = std::sqrt(Ssq[e]);
        const std::vector<double>& dist = s_.ar_euclidean ? S : Ssq;
        if (s_.ar_snapshot_fitness) fm = f;
        const auto k_t = static_cast<std::size_t>(simidcs::neighbour_count(tc, t_max, n, s_.ceil_neighbours));

        // Per-iteration draws of the non-default readings 10 and 14.
        bool a_coin_iter = false;
        bool corr2_iter = false, corr1_iter = false;
        if (s_.a_per_iteration) {
            const double u1 = rng.uniform();
            a_coin_iter = u1 < rng.uniform();
        }
        if (s_.correction_per_iteration) {
            const double u1 = rng.uniform();
            corr2_iter = u1 < rng.uniform();
            const double u2 = rng.uniform();
            corr1_iter = u2 < rng.uniform();
        }

        // Generational reading: only the trials the budget can pay for.
        const std::size_t n_trials =
            s_.generational ? static_cast<std::size_t>(std::min<long long>(n, ctx.remaining())) : N;

        for (std::size_t i = 0; i < n_trials; ++i) {
            if (ctx.exhausted()) break;  // 5.2 step 1 (section 2 budget cut)
            const int rank = static_cast<int>(i) + 1;
            const double* xi = X.data() + i * D;
            double* v = s_.generational ? V.data() + i * D : V.data();

            const double eta = dcs::draw_eta(rng, phi[i]);  // step 2
            const std::size_t j_rand = rng.below(D);       // step 3
            std::copy_n(xi, D, v);                         // step 4

            const auto role = simidcs::role(rank, n, s_.literal_split);
            if (role == simidcs::Role::LowCandidate && rng.uniform() < s_.pc) {
                // 5.3: nutcracker recovery move, Eqs. 49-56.
                const double theta = Rng::kPi * rng.uniform();  // step 1
                const std::size_t c1 = rng.below(N), c2 = rng.below(N);  // step 2
                bool a_coin = a_coin_iter;  // step 3, Eq. 49
                if (!s_.a_per_iteration) {
                    const double u1 = rng.uniform();
                    a_coin = u1 < rng.uniform();
                }
                const double tt = static_cast<double>(tc), T = static_cast<double>(t_max);
                const double a = a_coin ? std::pow(tt / T, 2.0 / tt) : std::pow(1.0 - tt / T, 2.0 * tt / T);
                const double ac = a * std::cos(theta);
                // Step 4, Eqs. 50-51; theta == pi/2 exactly adds a * (previous reference point).
                const bool special = s_.rp_old_branch && theta == Rng::kPi / 2;
                const double* old1 = special ? rp_old.data() + rng.below(2) * D : nullptr;
                const double* xc1 = X.data() + c1 * D;
                const double* xc2 = X.data() + c2 * D;
                for (std::size_t d = 0; d < D; ++d) {
                    rp1[d] = xi[d] + ac * (xc1[d] - xc2[d]);
                    if (special) rp1[d] += a * old1[d];
                }
                const double* old2 = special ? rp_old.data() + rng.below(2) * D : nullptr;
                for (std::size_t d = 0; d < D; ++d) {
                    const double u = rng.uniform();
                    const double take = rng.uniform() < s_.prb ? 1.0 : 0.0;
                    double term = ac * (lb[d] + u * (ub[d] - lb[d]));
                    if (special) term += a * old2[d];
                    rp2[d] = xi[d] + term * take;
                }
                // Step 5, Eqs. 54-55: RP2 then RP1, each with its own coin pair.
                auto correct = [&](std::vector<double>& rp, bool reinit) {
                    for (std::size_t d = 0; d < D; ++d) {
                        if (reinit) {
                            if (rp[d] < lb[d] || rp[d] > ub[d]) rp[d] = lb[d] + rng.uniform() * (ub[d] - lb[d]);
                        } else {
                            rp[d] = std::clamp(rp[d], lb[d], ub[d]);
                        }
                    }
                };
                bool reinit2 = corr2_iter, reinit1 = corr1_iter;
                if (!s_.correction_per_iteration) {
                    const double u = rng.uniform();
                    reinit2 = u < rng.uniform();
                }
                correct(rp2, reinit2);
                if (!s_.correction_per_iteration) {
                    const double u = rng.uniform();
                    reinit1 = u < rng.uniform();
                }
                correct(rp1, reinit1);
                std::copy(rp1.begin(), rp1.end(), rp_old.begin());
                std::copy(rp2.begin(), rp2.end(), rp_old.begin() + static_cast<std::ptrdiff_t>(D));
                // Step 6: c3; step 7, Eq. 56: which reference point, then the per-dimension move.
                const std::size_t c3 = s_.partner_c1c2 ? 0 : rng.below(N);
                bool use_rp1 = reinit1;
                if (!s_.rp_choice_reuse) {
                    const double u = rng.uniform();
                    use_rp1 = u < rng.uniform();
                }
                const double* P = use_rp1 ? rp1.data() : rp2.data();
                const double* xc = X.data() + (s_.partner_c1c2 ? (use_rp1 ? c1 : c2) : c3) * D;
                const double* xg = X.data() + g * D;
                for (std::size_t d = 0; d < D; ++d) {
                    const double u = rng.uniform();
                    if (u > rng.uniform()) {
                        const double ra = rng.uniform();
                        const double rb = rng.uniform();
                        v[d] = xi[d] + ra * (xg[d] - xi[d]) + rb * (P[d] - xc[d]);
                    }
                }
            } else if (rank <= 2) {
                // 5.4: High Performer, divergent thinking with a Linnik step.
                const auto r1 = static_cast<std::size_t>(dcs::pick_rank(rng, 1, n, n, {rank, static_cast<int>(g) + 1}) - 1);
                const double* xr1 = X.data() + r1 * D;
                for (std::size_t d = 0; d < D; ++d) {
                    const double u = rng.uniform();
                    if (u <= eta || d == j_rand) v[d] = xr1[d] + linnik::step(rng, s_.linnik_indicator);
                }
            } else {
                // 5.5: Average Performer, Eqs. 57-59.
                const int gr = static_cast<int>(g) + 1;
                std::size_t lam_idx = 0, om_idx = 0;  // partners of lambda and omega
                if (s_.paper_pairing) {
                    lam_idx = static_cast<std::size_t>(dcs::pick_rank(rng, 2, n, n, {rank}) - 1);
                    om_idx = static_cast<std::size_t>(dcs::pick_rank(rng, 3, n, n, {rank}) - 1);
                } else {
                    const int r1 = dcs::pick_rank(rng, 1, n, n, {rank, gr});
                    const int lo2 = s_.r2_pool_high ? 3 : ngs + 1;
                    const int r2 = dcs::pick_rank(rng, lo2, n, n, {rank, gr, r1});
                    om_idx = static_cast<std::size_t>(r1 - 1);
                    lam_idx = static_cast<std::size_t>(r2 - 1);
                }
                const double omega = rng.uniform();  // step 3
                const double* base = s_.base_self ? xi : X.data() + g * D;
                const double* xl = X.data() + lam_idx * D;
                const double* xo = X.data() + om_idx * D;
                bool have_c = false;  // C_i is deterministic: computed only if a coordinate needs it
                for (std::size_t d = 0; d < D; ++d) {
                    const double u = rng.uniform();
                    if (u <= eta || d == j_rand) {
                        v[d] = base[d] + lambda * (xl[d] - xi[d]) + omega * (xo[d] - xi[d]);
                    } else {
                        if (!have_c) {
                            // Step 2, Eq. 58: snapshot positions and distances, live fitness.
                            attraction_repulsion(Xm, D, s_.ar_snapshot_fitness ? fm : f, i, k_t,
                                                 std::span<const double>(dist).subspan(i * N, N), ar_scale, C, scratch);
                            have_c = true;
                        }
                        v[d] = xi[d] + C[d];
                    }
                }
            }

            // 5.2 step 6: repair; steps 7-8: evaluate and keep greedily (ties accepted).
            std::span<double> vs(v, D);
            if (s_.parent_midpoint) dcs::repair_parent_midpoint(vs, {xi, D}, lb, ub);
            else dcs::repair_clip(vs, lb, ub);
            if (!s_.generational) {
                const double fvi = ctx.evaluate(vs);
                if (fvi <= f[i]) {
                    std::copy_n(v, D, X.data() + i * D);
                    f[i] = fvi;
                    if (fvi < f_best) {
                        f_best = fvi;
                        g = i;
                    }
                }
            }
        }
        if (s_.generational && n_trials > 0) {
            // Item 18: all trials of the iteration, then the greedy selection in rank order.
            ctx.evaluate_batch(std::span<const double>(V).first(n_trials * D), std::span<double>(fv).first(n_trials));
            for (std::size_t i = 0; i < n_trials; ++i)
                if (fv[i] <= f[i]) {
                    std::copy_n(V.data() + i * D, D, X.data() + i * D);
                    f[i] = fv[i];
                }
        }
        if (evals_) evals_->push_back(ctx.used() - used_at_start);
    }
}

MH_REGISTER_OPTIMIZER(SiMIDCS)

}  // namespace mh
