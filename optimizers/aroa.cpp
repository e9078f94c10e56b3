// AROA (Cymerys and Oszust 2024), implemented from
// ../shared/specs/algorithms/AROA.md following the reference AROA.m
// (avl-am/optimization-algorithm). Section numbers below are the spec's.
//
// Synchronous: each iteration moves the whole population from the
// start-of-iteration data (attraction-repulsion + attraction to the best +
// local search), evaluates it as one batch, applies the memory operator, then
// the escape operator, a second batch and the memory operator again. So each
// iteration is two population-wide evaluate_batch calls.
#include "optimizers/aroa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "optimizers/attraction_repulsion.hpp"
#include "optimizers/box.hpp"

namespace mh {

namespace aroa {

long long horizon(long long max_fes, int n) {
    const long long num = max_fes - n, den = 2LL * n;
    return std::max(1LL, num > 0 ? (num + den - 1) / den : 0LL);
}

int neighbour_count(long long t, long long t_max, int n) {
    const double q = 1.0 - static_cast<double>(t) / static_cast<double>(t_max);
    return static_cast<int>(std::clamp(std::floor(q * static_cast<double>(n)) + 1.0, 1.0, static_cast<double>(n)));
}

double attraction_weight(long long t, long long t_max) {
    return 0.5 * (std::tanh(9.0 * static_cast<double>(t) / static_cast<double>(t_max) - 2.0) + 1.0);
}

double escape_factor(long long t, long long t_max) {
    const double q = 1.0 - static_cast<double>(t) / static_cast<double>(t_max);
    return q * q * q;
}

std::size_t reference_guide(std::span<const double> f, std::size_t k) {
    // Weights max(F_1..F_k) - F_q; the loop defect of the reference returns k
    // whenever their sum is positive, and 1 otherwise (0/0 = NaN weights).
    const double mx = *std::max_element(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(k));
    double sum = 0.0;
    for (std::size_t q = 0; q < k; ++q) sum += mx - f[q];
    return sum > 0.0 ? k - 1 : 0;
}

}  // namespace aroa

AlgorithmInfo AROA::info() {
    AlgorithmInfo i;
    i.name = "AROA";
    i.description = "Attraction-repulsion optimization: fitness-signed neighbourhood forces, attraction to the best, "
                    "local search, escape operator and a memory";
    i.reference =
        "K. Cymerys, M. Oszust, Attraction-Repulsion Optimization Algorithm for global optimization problems, Swarm "
        "and Evolutionary Computation 84 (2024) 101459, doi 10.1016/j.swevo.2023.101459; reference code AROA.m of "
        "avl-am/optimization-algorithm (commit 09c6207)";
    using P = ParamSpec;
    i.params = {
        P::real("c", 0.95, 0.0, 10.0, "step scale of attraction-repulsion and of the attraction to the best"),
        P::real("fr1", 0.15, 0.0, 10.0, "scale of the Gaussian local search"),
        P::real("fr2", 0.6, 0.0, 10.0, "scale of the trigonometric local search"),
        P::real("p1", 0.2, 0.0, 1.0, "probability of the randomised attraction to the best"),
        P::real("p2", 0.8, 0.0, 1.0, "probability of a local-search operator instead of the uniform kick"),
        P::real("ef", 0.4, 0.0, 1.0, "probability of the first escape operator and its mask rate"),
        P::real("tr1", 0.9, 0.0, 1.0, "mask threshold of the Gaussian local search"),
        P::real("tr2", 0.85, 0.0, 1.0, "mask threshold of the trigonometric local search"),
        P::real("tr3", 0.9, 0.0, 1.0, "mask threshold of the uniform kick"),
        P::choice("guide", "reference", {"reference", "roulette-index", "roulette-neighbours"},
                  "spec 7.1: guide of the trigonometric search, the reference's (always row k), a working roulette "
                  "over rows 1..k, or over the k nearest neighbours"),
    };
    return i;
}

AROA::AROA(const Params& p)
    : c_(p.real("c")), fr1_(p.real("fr1")), fr2_(p.real("fr2")), p1_(p.real("p1")), p2_(p.real("p2")),
      ef_(p.real("ef")), tr1_(p.real("tr1")), tr2_(p.real("tr2")), tr3_(p.real("tr3")), guide_(p.choice("guide")) {}

void AROA::minimise(EvalContext& ctx) {
    const int n = ctx.population();
    const auto N = static_cast<std::size_t>(n);
    const auto D = static_cast<std::size_t>(ctx.dim());
    const auto lb = ctx.lower();
    const auto ub = ctx.upper();
    Rng& rng = ctx.rng();
    if (batches_) batches_->clear();
    const long long t_max = aroa::horizon(ctx.max_fes(), n);

    std::vector<double> X(N * D), F(N), Xmem(N * D), Fmem(N), Dist(N * N), Xpre(N * D), mask(N * D);
    std::vector<double> nvec(D), range(D), x_best(D);
    std::vector<std::size_t> nb(N), nb_scratch(N);
    std::vector<double> scratch(N);
    // The population of the last distance matrix and that matrix: each
    // iteration recomputes only the rows that changed since (bit for bit the
    // full matrix, see update_squared_distance_matrix).
    std::vector<double> Xdist(N * D), Dist_prev(N * N);
    std::vector<unsigned char> same_rows(N);
    std::vector<int> pi1(N), pi2(N);
    for (std::size_t d = 0; d < D; ++d) range[d] = ub[d] - lb[d];
    double f_best = std::numeric_limits<double>::infinity();

    auto clip_all = [&] {
        for (std::size_t i = 0; i < N; ++i)
            for (std::size_t d = 0; d < D; ++d) X[i * D + d] = std::clamp(X[i * D + d], lb[d], ub[d]);
    };
    // Steps 3 / 6: clip, evaluate rows in order (+inf where the budget ends), strict best update, first index on ties.
    auto evaluate = [&] {
        clip_all();
        const auto evaluated = ctx.evaluate_batch(X, F);
        if (batches_) batches_->push_back(static_cast<long long>(evaluated));
        std::size_t arg = 0;
        for (std::size_t i = 1; i < N; ++i)
            if (F[i] < F[arg]) arg = i;
        if (F[arg] < f_best) {
            f_best = F[arg];
            std::copy_n(X.begin() + static_cast<std::ptrdiff_t>(arg * D), D, x_best.begin());
        }
    };
    // Steps 4 / 7: restore where the memory is strictly better, then refresh the memory.
    auto memory = [&] {
        for (std::size_t i = 0; i < N; ++i)
            if (Fmem[i] < F[i]) {
                std::copy_n(Xmem.begin() + static_cast<std::ptrdiff_t>(i * D), D,
                            X.begin() + static_cast<std::ptrdiff_t>(i * D));
                F[i] = Fmem[i];
            }
        Xmem = X;
        Fmem = F;
    };

    // Section 4: uniform initial population, evaluated; memory = population.
    sample_box(rng, lb, ub, X);
    evaluate();
    Xmem = X;
    Fmem = F;

    for (long long t = 1; !ctx.exhausted(); ++t) {
        const long long tc = std::min(t, t_max);  // t never exceeds t_max under the budget; a guard
        const double progress = static_cast<double>(tc) / static_cast<double>(t_max);
        // Step 1: squared distances on X (== X_mem), m(t), k(t).
        if (t == 1) {
            squared_distance_matrix(Xmem, N, D, Dist);
        } else {
            Dist.swap(Dist_prev);
            update_squared_distance_matrix(Xmem, Xdist, Dist_prev, {}, N, D, Dist, same_rows);
        }
        Xdist = Xmem;
        const double m = aroa::attraction_weight(tc, t_max);
        const auto k = static_cast<std::size_t>(aroa::neighbour_count(tc, t_max, n));

        // Step 2: move every individual from the start-of-iteration data only.
        for (std::size_t i = 0; i < N; ++i) {
            const double* xi = Xmem.data() + i * D;
            double* out = X.data() + i * D;
            const auto dist_row = std::span<const double>(Dist).subspan(i * N, N);
            // 2a: attraction-repulsion (section 5.1), scale c/N.
            attraction_repulsion(Xmem, D, Fmem, i, k, dist_row, c_ / static_cast<double>(n), nvec, scratch);
            for (std::size_t d = 0; d < D; ++d) out[d] = xi[d] + nvec[d];
            // 2b: attraction to the best; rho multiplies x_best only (item 4).
            if (rng.uniform() < p1_) {
                for (std::size_t d = 0; d < D; ++d) out[d] += m * c_ * (rng.uniform() * x_best[d] - xi[d]);
            } else {
                for (std::size_t d = 0; d < D; ++d) out[d] += m * c_ * (x_best[d] - xi[d]);
            }
            // 2c: local search. Draw order: masks for all d, then the operator's variates for all d.
            if (rng.uniform() < p2_) {
                if (rng.uniform() > 0.5 * progress + 0.25) {
                    double* msk = mask.data();  // Gaussian operator
                    for (std::size_t d = 0; d < D; ++d) msk[d] = rng.uniform() > tr1_ ? 1.0 : 0.0;
                    for (std::size_t d = 0; d < D; ++d)
                        out[d] += msk[d] * rng.normal() * fr1_ * (1.0 - progress) * range[d];
                } else {
                    double* msk = mask.data();  // trigonometric operator
                    for (std::size_t d = 0; d < D; ++d) msk[d] = rng.uniform() > tr2_ ? 1.0 : 0.0;
                    std::size_t w = 0;
                    if (guide_ == "reference") {
                        w = aroa::reference_guide(Fmem, k);
                    } else {
                        // A working roulette with weights max - F over the candidates.
                        std::span<const std::size_t> cand;
                        if (guide_ == "roulette-neighbours") {
                            nearest_neighbours(dist_row, k, nb, nb_scratch);
                        } else {
                            std::iota(nb.begin(), nb.begin() + static_cast<std::ptrdiff_t>(k), std::size_t{0});
                        }
                        cand = std::span<const std::size_t>(nb).first(k);
                        double mx = -std::numeric_limits<double>::infinity(), sum = 0.0;
                        for (std::size_t q : cand) mx = std::max(mx, Fmem[q]);
                        for (std::size_t q : cand) sum += mx - Fmem[q];
                        w = cand[0];
                        if (sum > 0.0 && std::isfinite(sum)) {
                            const double u = rng.uniform();
                            double cum = 0.0;
                            w = cand[k - 1];
                            for (std::size_t q : cand) {
                                cum += (mx - Fmem[q]) / sum;
                                if (cum > u) {
                                    w = q;
                                    break;
                                }
                            }
                        }
                    }
                    const double* xw = Xmem.data() + w * D;
                    const bool use_sin = rng.uniform() < 0.5;
                    double* theta = Xpre.data();  // scratch rows, rewritten before the escape step
                    for (std::size_t d = 0; d < D; ++d) theta[d] = rng.uniform();
                    for (std::size_t d = 0; d < D; ++d) {
                        const double phi = rng.uniform();
                        const double a = 2.0 * Rng::kPi * theta[d];
                        const double trig = use_sin ? std::sin(a) : std::cos(a);
                        out[d] += fr2_ * msk[d] * (1.0 - progress) * trig * std::fabs(phi * xw[d] - xi[d]);
                    }
                }
            } else {
                double* msk = mask.data();  // uniform kick
                for (std::size_t d = 0; d < D; ++d) msk[d] = rng.uniform() > tr3_ ? 1.0 : 0.0;
                for (std::size_t d = 0; d < D; ++d) out[d] += msk[d] * (2.0 * rng.uniform() - 1.0) * range[d];
            }
        }
        evaluate();  // step 3: batch A
        memory();    // step 4
        if (ctx.exhausted()) break;  // nothing after this could change the result

        // Step 5: escape operator on the whole population.
        const double cf = aroa::escape_factor(tc, t_max);
        if (rng.uniform() < ef_) {
            for (std::size_t e = 0; e < N * D; ++e) mask[e] = rng.uniform() < ef_ ? 1.0 : 0.0;
            for (std::size_t i = 0; i < N; ++i)
                for (std::size_t d = 0; d < D; ++d)
                    X[i * D + d] += cf * mask[i * D + d] * (lb[d] + rng.uniform() * range[d]);
        } else {
            const double r7 = rng.uniform();
            // Two independent permutations, as Rng::permutation draws them (without allocating).
            std::iota(pi1.begin(), pi1.end(), 0);
            rng.shuffle(std::span<int>(pi1));
            std::iota(pi2.begin(), pi2.end(), 0);
            rng.shuffle(std::span<int>(pi2));
            Xpre = X;
            const double s = cf * (1.0 - r7) + r7;
            for (std::size_t i = 0; i < N; ++i) {
                const double* a = Xpre.data() + static_cast<std::size_t>(pi1[i]) * D;
                const double* b = Xpre.data() + static_cast<std::size_t>(pi2[i]) * D;
                for (std::size_t d = 0; d < D; ++d) X[i * D + d] += s * (a[d] - b[d]);
            }
        }
        evaluate();  // step 6: batch B
        memory();    // step 7
    }
}

MH_REGISTER_OPTIMIZER(AROA)

}  // namespace mh
