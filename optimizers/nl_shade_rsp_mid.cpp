// NL-SHADE-RSP-MID. Spec: ../shared/specs/algorithms/NL-SHADE-RSP-MID.md
// (section numbers below). The default behaviour is the submitted C++ code
// (K_MEANS_AS_NEAREST, RESAMPLING and COUNT_LIMITS enabled); every
// alternative of §7 (D1-D8) is a parameter. The k-means of mlpack is
// replaced by a two-means with mlpack's default rules (rspmid::two_means).
// About 560 lines: one generation has seven stages (trials with resampling
// and the bound trigger, midpoint and split, stagnation, selection with the
// archive probability, two size rules, memories), all of them spec-pinned.
#include "optimizers/nl_shade_rsp_mid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "optimizers/box.hpp"

namespace mh {

using namespace nlshade;

namespace rspmid {

int homographic_size(int p, int m, double c, double tau) {
    if (p <= m) return m;
    const double x = p - m;
    const double b = (std::sqrt(c * c * x * x + 4 * c * x) - c * x) / (2 * x);
    const double a = p - 1 / b;
    return shade::round_int(a + 1 / (c * tau + b));
}

double binomial_rate(double nfe, long long max_fes, double t_b) {
    const double m = static_cast<double>(max_fes);
    return nfe <= t_b * m ? 0.0 : (nfe / m - t_b) / (1 - t_b);
}

double archive_probability(double gain_a, int n_a, double gain_p, int n, double p_min, double p_max) {
    if (n_a == 0) return 0.5;
    const double a = gain_a / n_a;
    if (a == 0) return 0.5;
    if (n_a == n) return p_max;  // B = 0 / 0: the code's arithmetic ends at the upper clamp
    const double b = gain_p / (n - n_a);
    return std::clamp(a / (a + b), p_min, p_max);
}

std::size_t nearest_row(std::span<const double> rows, int n, std::span<const double> point) {
    const std::size_t d = point.size();
    std::size_t near = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        double s = 0;
        for (std::size_t j = 0; j < d; ++j) s += (rows[i * d + j] - point[j]) * (rows[i * d + j] - point[j]);
        if (s < best) best = s, near = i;
    }
    return near;
}

namespace {
double dist2(const double* a, const double* b, int d) {
    double s = 0;
    for (int j = 0; j < d; ++j) s += (a[j] - b[j]) * (a[j] - b[j]);
    return s;
}
}  // namespace

void two_means(Rng& rng, std::span<const double> data, int n, int d, double tol, int max_iter,
               std::span<double> centroids, std::span<int> labels, std::span<double> scratch) {
    const auto ud = static_cast<std::size_t>(d);
    const double* x = data.data();
    double* c = centroids.data();
    double* nc = scratch.data();
    const auto i0 = rng.below(static_cast<std::size_t>(n));
    const auto i1 = rng.below(static_cast<std::size_t>(n));
    std::copy_n(x + i0 * ud, ud, c);
    std::copy_n(x + i1 * ud, ud, c + ud);
    auto assign = [&](const double* cen) {
        for (int i = 0; i < n; ++i) {
            const double* p = x + static_cast<std::size_t>(i) * ud;
            labels[static_cast<std::size_t>(i)] = dist2(p, cen + ud, d) < dist2(p, cen, d) ? 1 : 0;
        }
    };
    int iter = 0;
    double norm = 0;
    do {
        assign(c);
        int count[2] = {0, 0};
        std::fill_n(nc, 2 * ud, 0.0);
        for (int i = 0; i < n; ++i) {
            const int l = labels[static_cast<std::size_t>(i)];
            ++count[l];
            const double* p = x + static_cast<std::size_t>(i) * ud;
            for (std::size_t j = 0; j < ud; ++j) nc[static_cast<std::size_t>(l) * ud + j] += p[j];
        }
        for (int l = 0; l < 2; ++l)
            if (count[l] > 0)
                for (std::size_t j = 0; j < ud; ++j) nc[static_cast<std::size_t>(l) * ud + j] /= count[l];
        norm = std::sqrt(dist2(nc, c, 2 * d));  // before the empty-cluster repair
        for (int e = 0; e < 2; ++e) {
            const int o = 1 - e;
            if (count[e] != 0 || count[o] < 2) continue;
            // Max-variance repair: the member of the other cluster farthest from its new centroid.
            double far = 0;
            int w = -1;
            for (int i = 0; i < n; ++i) {
                if (labels[static_cast<std::size_t>(i)] != o) continue;
                const double dd = dist2(x + static_cast<std::size_t>(i) * ud, nc + static_cast<std::size_t>(o) * ud, d);
                if (dd > far) far = dd, w = i;
            }
            if (w < 0) continue;  // all members coincide: the cluster stays empty
            const double* p = x + static_cast<std::size_t>(w) * ud;
            for (std::size_t j = 0; j < ud; ++j) {
                double& co = nc[static_cast<std::size_t>(o) * ud + j];
                co = (co * count[o] - p[j]) / (count[o] - 1);
                nc[static_cast<std::size_t>(e) * ud + j] = p[j];
            }
            labels[static_cast<std::size_t>(w)] = e;
        }
        std::copy_n(nc, 2 * ud, c);
        ++iter;
    } while (norm > tol && iter < max_iter);
    assign(c);
}

double silhouette(std::span<const double> data, int n, int d, std::span<const int> labels) {
    const auto ud = static_cast<std::size_t>(d);
    int count[2] = {0, 0};
    for (int i = 0; i < n; ++i) ++count[labels[static_cast<std::size_t>(i)]];
    if (count[0] == 0 || count[1] == 0) return 0;
    double total = 0;
    for (int i = 0; i < n; ++i) {
        const int li = labels[static_cast<std::size_t>(i)];
        if (count[li] == 1) continue;  // s = 0
        double own = 0, other = 0;
        const double* p = data.data() + static_cast<std::size_t>(i) * ud;
        for (int j = 0; j < n; ++j) {
            if (j == i) continue;
            const double dd = std::sqrt(dist2(p, data.data() + static_cast<std::size_t>(j) * ud, d));
            (labels[static_cast<std::size_t>(j)] == li ? own : other) += dd;
        }
        const double a = own / (count[li] - 1), b = other / count[1 - li];
        if (a == 0) continue;  // s = 0
        total += (b - a) / std::max(a, b);
    }
    return total / n;
}

}  // namespace rspmid

AlgorithmInfo NlShadeRspMid::info() {
    AlgorithmInfo i;
    i.name = "NL-SHADE-RSP-MID";
    i.description =
        "NL-SHADE-RSP with the midpoint of the trials (k-means split), restarts on midpoint stagnation or trials "
        "stuck at the bound, and resampling of infeasible trials";
    i.reference =
        "R. Biedrzycki, J. Arabas, E. Warchulski, A Version of NL-SHADE-RSP Algorithm with Midpoint for CEC 2022 "
        "Single Objective Bound Constrained Problems, IEEE CEC 2022; follows the submitted C++ code "
        "nl_shade_rsp_mid.cpp (P-N-Suganthan/2022-SO-BO)";
    using P = ParamSpec;
    i.params = {
        P::choice("init_population", "framework", {"framework", "5D"},
                  "N_init of the first cycle: framework = the population the caller passes (the competition "
                  "entry: 5 D), 5D = 5 D whatever the caller passes"),
        P::integer("n_min", 4, 4, 100000, "final population size of the first cycle, lower clamp of every size"),
        P::integer("restart_pop", 400, 4, 100000, "initial size N_R of every restart cycle"),
        P::integer("restart_min_pop", 20, 4, 100000, "end size m_R of the restart size curve"),
        P::real("restart_shape", 0.1, 1e-9, 1e6, "shape constant c_R of the restart size curve"),
        P::integer("memory_per_dim", 20, 1, 100000, "memory size H = memory_per_dim * D"),
        P::real("mf_init", 0.2, 1e-6, 1, "initial value of every M_F slot (every cycle)"),
        P::real("mcr_init", 0.2, 0, 1, "initial value of every M_CR slot (every cycle)"),
        P::real("f_scale", 0.1, 0, 10, "Cauchy scale of F"),
        P::real("cr_sd", 0.1, 0, 10, "standard deviation of the CR normal"),
        P::real("reset_value", 0.5, 0, 1, "memory value written after a generation without success"),
        P::real("eps_mean", 1e-6, 0, 1, "a Lehmer mean whose |denominator| <= eps_mean is mean_fallback"),
        P::real("mean_fallback", 0.5, 0, 1, "the mean used for a vanishing denominator"),
        P::real("archive_ratio", 2.1, 0, 100, "archive capacity / population size"),
        P::real("archive_prob_init", 0.5, 0, 1, "archive-use probability at the start of a cycle"),
        P::real("archive_prob_min", 0.1, 0, 1, "lower clamp of the adapted archive probability"),
        P::real("archive_prob_max", 0.9, 0, 1, "upper clamp of the adapted archive probability"),
        P::real("p_best_start", 0.2, 0, 1, "p-best fraction at t = 0 (pool floor(max(2, N_g p)))"),
        P::real("p_best_growth", 0.2, 0, 1, "p-best fraction grows linearly by this much up to t = 1"),
        P::real("r2_rank_coeff", 1.0, 0, 100, "rank weight exp(-k rho / N_g) of r2 from the population"),
        P::real("exp_cross_prob", 0.5, 0, 1, "probability that a generation uses exponential crossover"),
        P::real("binomial_start", 0.5, 0, 0.999999,
                "t_b: the binomial crossover rate is 0 up to t_b max_fes, then linear to 1"),
        P::integer("retry_cap", 25, 1, 100000, "re-draws allowed for a colliding index"),
        P::integer("resample_keep", 10, 0, 100000, "resampling attempts that keep F, CR and the crossover type"),
        P::integer("resample_max", 100, 1, 100000, "attempts before the violated coordinates are re-drawn uniformly"),
        P::integer("bound_gens", 10, 1, 100000, "consecutive generations at the bound that trigger a restart"),
        P::integer("stag_gens", 9, 1, 100000, "stagnant midpoint generations that trigger a restart"),
        P::real("stag_tol", 1e-9, 0, 1e300, "midpoint shift below which a generation is stagnant (x units)"),
        P::boolean("kmeans_split", true, "split the trials into two clusters (false: always the plain mean)"),
        P::integer("kmeans_min_pop", 20, 2, 100000, "smallest N_g for which the split is tried"),
        P::real("silhouette_factor", 4, 1e-9, 1e9, "split accepted when silhouette > 1 / (factor sqrt(D))"),
        P::real("kmeans_tol", 1e-5, 0, 1e300, "k-means stop: centroid shift norm <= tol"),
        P::integer("kmeans_max_iter", 1000, 1, 1000000, "k-means stop: iterations"),
        P::choice("midpoint_of", "trials", {"trials", "population"},
                  "D1: mean, split and stagnation mean of the trial vectors (code) or of the parents (paper)"),
        P::choice("midpoint_target", "trial", {"trial", "parent"},
                  "D2: a better midpoint replaces the nearest trial (code) or the nearest parent (paper)"),
        P::choice("stagnation_rule", "consecutive", {"consecutive", "lag"},
                  "D3: stag_gens consecutive small midpoint shifts (code), or a small shift against the midpoint "
                  "stag_gens generations older (paper)"),
        P::choice("bound_check_on", "trial", {"trial", "individual"},
                  "D4: the bound counter watches the final trial before its evaluation (code) or the individual "
                  "after selection (paper)"),
        P::choice("restart_size_rule", "recursive", {"recursive", "closed_form"},
                  "D5: restart size curve re-anchored at the current size every generation (code) or one fixed "
                  "curve from restart_pop (paper eq. 1)"),
        P::choice("worst_removal", "code", {"code", "exact"},
                  "D6: the code's stale-scan removal or exact removal of the worst"),
        P::choice("resample_side_effects", "code", {"code", "local"},
                  "D7: a late resampling's new crossover type and CR leak into the rest of the generation (code) "
                  "or stay with the trial"),
        P::choice("arch_gain", "relative_abs", {"relative_abs", "relative"},
                  "D8: archive-probability gain (f - g) / |f| (0 at f = 0) or the code's (f - g) / f"),
    };
    i.min_population = 4;
    return i;
}

NlShadeRspMid::NlShadeRspMid(const Params& p)
    : init_population_(p.choice("init_population")),
      n_min_(static_cast<int>(p.integer("n_min"))),
      restart_pop_(static_cast<int>(p.integer("restart_pop"))),
      restart_min_pop_(static_cast<int>(p.integer("restart_min_pop"))),
      memory_per_dim_(static_cast<int>(p.integer("memory_per_dim"))),
      retry_cap_(static_cast<int>(p.integer("retry_cap"))),
      resample_keep_(static_cast<int>(p.integer("resample_keep"))),
      resample_max_(static_cast<int>(p.integer("resample_max"))),
      bound_gens_(static_cast<int>(p.integer("bound_gens"))),
      stag_gens_(static_cast<int>(p.integer("stag_gens"))),
      kmeans_min_pop_(static_cast<int>(p.integer("kmeans_min_pop"))),
      kmeans_max_iter_(static_cast<int>(p.integer("kmeans_max_iter"))),
      restart_shape_(p.real("restart_shape")),
      mf0_(p.real("mf_init")),
      mcr0_(p.real("mcr_init")),
      f_scale_(p.real("f_scale")),
      cr_sd_(p.real("cr_sd")),
      reset_value_(p.real("reset_value")),
      eps_mean_(p.real("eps_mean")),
      mean_fallback_(p.real("mean_fallback")),
      r_arc_(p.real("archive_ratio")),
      pa0_(p.real("archive_prob_init")),
      pa_min_(p.real("archive_prob_min")),
      pa_max_(p.real("archive_prob_max")),
      p_b0_(p.real("p_best_start")),
      p_b1_(p.real("p_best_growth")),
      k_rank_(p.real("r2_rank_coeff")),
      p_exp_(p.real("exp_cross_prob")),
      t_b_(p.real("binomial_start")),
      stag_tol_(p.real("stag_tol")),
      silhouette_factor_(p.real("silhouette_factor")),
      kmeans_tol_(p.real("kmeans_tol")),
      kmeans_split_(p.boolean("kmeans_split")),
      mid_of_population_(p.choice("midpoint_of") == "population"),
      mid_target_parent_(p.choice("midpoint_target") == "parent"),
      stag_lag_(p.choice("stagnation_rule") == "lag"),
      bound_on_individual_(p.choice("bound_check_on") == "individual"),
      closed_form_(p.choice("restart_size_rule") == "closed_form"),
      worst_exact_(p.choice("worst_removal") == "exact"),
      side_effects_code_(p.choice("resample_side_effects") == "code"),
      gain_abs_(p.choice("arch_gain") == "relative_abs") {}

void NlShadeRspMid::minimise(EvalContext& ctx) {
    const int dim = ctx.dim();
    const auto d = static_cast<std::size_t>(dim);
    const auto lb = ctx.lower();
    const auto ub = ctx.upper();
    Rng& rng = ctx.rng();
    const long long max_fes = ctx.max_fes();

    const int n_init =
        shade::checked_initial_population("NL-SHADE-RSP-MID", init_population_, ctx.population(), dim, n_min_);
    const int cap = std::max(n_init, restart_pop_);
    const auto ucap = static_cast<std::size_t>(cap);

    // All storage sized once (the largest cycle); the loops use prefixes.
    std::vector<double> pop(ucap * d), fit(ucap), trial(ucap * d), g(ucap), f_i(ucap), cr_i(ucap), cr_raw(ucap),
        cr_sorted(ucap);
    std::vector<int> order(ucap), rank(ucap), labels(ucap), bound_count(ucap);
    std::vector<unsigned char> from_archive(ucap);
    std::vector<double> centroids(2 * d), scratch(2 * d), mean(d), prev(d), lag(static_cast<std::size_t>(stag_gens_) * d);
    shade::Successes succ;
    succ.reserve(ucap);
    RankWeights weights(cap);
    const DonorRule rule{retry_cap_, retry_cap_, false};
    const MeanRule mean_rule{2, 1, eps_mean_, mean_fallback_, 0};
    const int archive_rows = std::max(n_min_, static_cast<int>(std::floor(r_arc_ * cap)));
    shade::Archive archive(dim, archive_rows);
    Memory memory(memory_per_dim_ * dim, mf0_, mcr0_);
    const double theta = 1 / (silhouette_factor_ * std::sqrt(static_cast<double>(dim)));
    long long generation = 0;

    auto touches_bound = [&](const double* u) {
        for (std::size_t j = 0; j < d; ++j)
            if (u[j] <= lb[j] || u[j] >= ub[j]) return true;
        return false;
    };
    auto mean_of = [&](const std::vector<double>& rows, int n, std::span<double> out) {
        std::fill(out.begin(), out.end(), 0.0);
        for (int i = 0; i < n; ++i)
            for (std::size_t j = 0; j < d; ++j) out[j] += rows[static_cast<std::size_t>(i) * d + j];
        for (std::size_t j = 0; j < d; ++j) out[j] /= n;
    };

    for (int cycle = 0; !ctx.exhausted(); ++cycle) {
        // §4: a new cycle.
        const int n_max = cycle == 0 ? n_init : restart_pop_;
        const long long n_r = ctx.used();
        const double remaining = static_cast<double>(max_fes - n_r);
        const auto unmax = static_cast<std::size_t>(n_max);
        sample_box(rng, lb, ub, std::span(pop).first(unmax * d));
        if (ctx.evaluate_batch(std::span(pop).first(unmax * d), std::span(fit).first(unmax)) < unmax) return;
        memory.fill(mf0_, mcr0_);
        archive.shrink_truncate(0);
        archive.shrink_truncate(static_cast<int>(std::floor(r_arc_ * n_max)));
        double p_archive = pa0_;
        std::fill(bound_count.begin(), bound_count.end(), 0);
        int stagnation = 0;
        long long means_seen = 0;  // midpoints of this cycle so far
        int n = n_max;

        while (!ctx.exhausted()) {
            ++generation;
            const auto ung = static_cast<std::size_t>(n);
            const long long nfe0 = ctx.used();
            GenerationRecord rec;
            if (trace_) {
                rec.generation = generation;
                rec.cycle = cycle;
                rec.nfes_before = nfe0;
                rec.size = n;
                rec.archive_size = archive.size();
                rec.archive_capacity = archive.capacity();
                rec.p_archive = p_archive;
            }
            auto push = [&](char restart) {
                if (!trace_) return;
                rec.restart = restart;
                rec.nfes_after = ctx.used();
                rec.stagnation = stagnation;
                rec.f.assign(f_i.begin(), f_i.begin() + static_cast<std::ptrdiff_t>(ung));
                rec.cr.assign(cr_i.begin(), cr_i.begin() + static_cast<std::ptrdiff_t>(ung));
                rec.mf = memory.mf();
                rec.mcr = memory.mcr();
                rec.memory_position = memory.position();
                rec.size_end = n;
                rec.archive_size_end = archive.size();
                rec.archive_capacity_end = archive.capacity();
                rec.p_archive_end = p_archive;
                rec.successes = static_cast<int>(succ.size());
                trace_->push_back(std::move(rec));
            };

            // 5.1-5.2: ranking, p-best pool, rank weights, crossover type.
            shade::sort_by_fitness(std::span(fit).first(ung), std::span(order).first(ung));
            for (std::size_t r = 0; r < ung; ++r) rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
            const int p_num = pbest_pool(n, p_b0_, p_b1_, max_fes, nfe0);
            weights.set(n, k_rank_);
            bool exponential = rng.uniform() < p_exp_;
            if (trace_) {
                rec.p_num = p_num;
                rec.exponential = exponential;
            }

            // 5.3: parameters; the CR values sorted and dealt out by rank.
            for (std::size_t i = 0; i < ung; ++i) {
                const int h = memory.draw_slot(rng);
                cr_raw[i] = shade::sample_cr(rng, memory.mcr(h), cr_sd_);
                f_i[i] = shade::sample_cauchy_unit(rng, memory.mf(h), f_scale_);
            }
            std::copy_n(cr_raw.begin(), ung, cr_sorted.begin());
            std::sort(cr_sorted.begin(), cr_sorted.begin() + static_cast<std::ptrdiff_t>(ung));

            // 5.4: trials, with resampling (6.1) and the bound trigger (6.6).
            std::size_t built = ung;
            for (std::size_t i = 0; i < ung && built == ung; ++i) {
                const std::span<const double> x(pop.data() + i * d, d);
                const std::span<double> u(trial.data() + i * d, d);
                const double nfe_i = static_cast<double>(nfe0) + static_cast<double>(i);
                const double cr_b = rspmid::binomial_rate(nfe_i, max_fes, t_b_);
                bool exp_i = exponential;
                double cr = 0;
                bool feasible = false;
                for (int a = 1; a <= resample_max_ && !feasible; ++a) {
                    if (a > 1 && trace_) ++rec.extra_attempts;
                    if (a > resample_keep_) {
                        exp_i = rng.uniform() < p_exp_;
                        const int h = memory.draw_slot(rng);
                        cr = shade::sample_cr(rng, memory.mcr(h), cr_sd_);
                        f_i[i] = shade::sample_cauchy_unit(rng, memory.mf(h), f_scale_);
                        if (side_effects_code_) {
                            exponential = exp_i;
                            cr_sorted[i] = cr;  // indexed by slot, not by rank (the code's D7)
                        }
                    } else {
                        exp_i = exponential;  // the generation's type (code: possibly changed by an earlier trial)
                        cr = cr_sorted[static_cast<std::size_t>(rank[i])];
                    }
                    const Donors dn = draw_donors(rng, static_cast<int>(i), n, std::span(order).first(ung), p_num,
                                                  weights, archive.size(), p_archive, rule);
                    from_archive[i] = dn.from_archive;
                    const std::span<const double> xp(pop.data() + static_cast<std::size_t>(dn.pbest) * d, d);
                    const std::span<const double> x1(pop.data() + static_cast<std::size_t>(dn.r1) * d, d);
                    const std::span<const double> x2 =
                        dn.from_archive ? archive.row(dn.r2)
                                        : std::span<const double>(pop.data() + static_cast<std::size_t>(dn.r2) * d, d);
                    shade::current_to_pbest(x, xp, x1, x2, f_i[i], u);
                    if (exp_i) {
                        (void)rng.below(d);  // jrand: drawn, unused
                        const std::size_t start = rng.below(d);
                        std::size_t end = start + 1;
                        while (rng.uniform() < cr && end < d) ++end;
                        for (std::size_t j = 0; j < d; ++j)
                            if (j < start || j >= end) u[j] = x[j];
                    } else {
                        shade::binomial_crossover(rng, cr_b, x, u);
                    }
                    feasible = true;
                    for (std::size_t j = 0; j < d && feasible; ++j) feasible = u[j] >= lb[j] && u[j] <= ub[j];
                }
                if (!feasible)
                    for (std::size_t j = 0; j < d; ++j)
                        if (u[j] < lb[j] || u[j] > ub[j]) u[j] = rng.uniform(lb[j], ub[j]);
                cr_i[i] = cr;
                if (!bound_on_individual_) {
                    bound_count[i] = touches_bound(u.data()) ? bound_count[i] + 1 : 0;
                    if (bound_count[i] >= bound_gens_) built = i;  // restart: u_i is not evaluated
                }
            }
            if (trace_) {
                for (std::size_t i = 0; i < built; ++i) rec.r2_archive += from_archive[i];
                rec.r2_population = static_cast<int>(built) - rec.r2_archive;
            }
            if (built > 0 &&
                ctx.evaluate_batch(std::span(trial).first(built * d), std::span(g).first(built)) < built)
                return;
            succ.clear();
            if (built < ung) {
                push('b');
                break;
            }
            for (std::size_t i = 0; i < ung; ++i)
                if (g[i] < fit[i]) {
                    succ.f.push_back(f_i[i]);
                    succ.cr.push_back(cr_i[i]);
                    succ.delta.push_back(fit[i] - g[i]);
                }

            // 5.5: the midpoint of the trials (or parents), split in two by k-means.
            std::vector<double>& data = mid_of_population_ ? pop : trial;
            bool split = false;
            if (kmeans_split_ && n >= kmeans_min_pop_) {
                rspmid::two_means(rng, std::span(data).first(ung * d), n, dim, kmeans_tol_, kmeans_max_iter_,
                                  centroids, labels, scratch);
                split = rspmid::silhouette(std::span(data).first(ung * d), n, dim, labels) > theta;
            }
            const int n_mid = split ? 2 : 1;
            if (!split) mean_of(data, n, std::span(centroids).first(d));
            for (int c = 0; c < n_mid; ++c) {
                if (ctx.exhausted()) return;
                const std::span<const double> mu(centroids.data() + static_cast<std::size_t>(c) * d, d);
                const double fm = ctx.evaluate(mu);
                if (trace_) ++rec.midpoint_evals;
                std::vector<double>& target = mid_target_parent_ ? pop : trial;
                std::vector<double>& tval = mid_target_parent_ ? fit : g;
                const std::size_t near = rspmid::nearest_row(std::span(target).first(ung * d), n, mu);
                if (fm < tval[near]) {
                    std::copy(mu.begin(), mu.end(), target.begin() + static_cast<std::ptrdiff_t>(near * d));
                    tval[near] = fm;
                }
            }

            // 5.6: stagnation of the mean of the trials (6.6).
            mean_of(data, n, mean);
            bool stagnant = false;
            if (stag_lag_) {
                const auto slot = static_cast<std::size_t>(means_seen % stag_gens_) * d;
                if (means_seen >= stag_gens_) {
                    double s = 0;
                    for (std::size_t j = 0; j < d; ++j) s += (mean[j] - lag[slot + j]) * (mean[j] - lag[slot + j]);
                    stagnant = std::sqrt(s) < stag_tol_;
                }
                std::copy(mean.begin(), mean.end(), lag.begin() + static_cast<std::ptrdiff_t>(slot));
            } else if (means_seen > 0) {
                double s = 0;
                for (std::size_t j = 0; j < d; ++j) s += (mean[j] - prev[j]) * (mean[j] - prev[j]);
                if (std::sqrt(s) < stag_tol_) {
                    stagnant = ++stagnation >= stag_gens_;
                } else {
                    stagnation = 0;
                }
            }
            std::copy(mean.begin(), mean.end(), prev.begin());
            ++means_seen;
            if (stagnant) {
                push('s');
                break;
            }

            // 5.7: selection, archive, archive probability (6.2, 6.3).
            double gain_a = 0, gain_p = 0;
            int n_a = 0;
            for (std::size_t i = 0; i < ung; ++i) {
                if (!(g[i] <= fit[i])) continue;
                const double den = gain_abs_ ? std::fabs(fit[i]) : fit[i];
                const double gain = gain_abs_ && den == 0 ? 0.0 : (fit[i] - g[i]) / den;
                if (from_archive[i]) {
                    gain_a += gain;
                    ++n_a;
                } else {
                    gain_p += gain;
                }
                const std::span<double> x(pop.data() + i * d, d);
                archive.insert_lshade(rng, x);
                std::copy_n(trial.begin() + static_cast<std::ptrdiff_t>(i * d), d, x.begin());
                fit[i] = g[i];
            }
            p_archive = rspmid::archive_probability(gain_a, n_a, gain_p, n, pa_min_, pa_max_);
            if (bound_on_individual_) {
                bool fire = false;
                for (std::size_t i = 0; i < ung; ++i) {
                    bound_count[i] = touches_bound(pop.data() + i * d) ? bound_count[i] + 1 : 0;
                    fire = fire || bound_count[i] >= bound_gens_;
                }
                if (fire) {
                    push('b');
                    break;
                }
            }

            // 5.8: size reduction (NL in the first cycle, homographic after a
            // restart) and the archive capacity (NL with N_max, global t).
            const long long used = ctx.used();
            int n_next;
            if (cycle == 0) {
                n_next = nl_size(n_init, n_min_, max_fes, used);
            } else {
                const double tau = static_cast<double>(used - n_r) / remaining;
                const int anchor = closed_form_ ? restart_pop_ : n;
                n_next = std::clamp(rspmid::homographic_size(anchor, restart_min_pop_, restart_shape_, tau), n_min_,
                                    restart_pop_);
            }
            n_next = std::min(n_next, n);
            const int a_max = std::max(n_min_, static_cast<int>(std::floor(r_arc_ * nl_size(n_max, n_min_, max_fes, used))));
            archive.shrink_truncate(a_max);
            if (n_next < n) {
                n = worst_exact_ ? shade::remove_worst(pop, fit, n, dim, n - n_next, shade::WorstTie::LowestIndex)
                                 : shade::remove_worst_stale_scan(pop, fit, n, dim, n - n_next);
            }

            // 5.9: memories (weighted Lehmer mean; reset without success).
            memory.update(succ.f, succ.cr, succ.delta, mean_rule, mean_rule, true, reset_value_);
            push(0);
        }
    }
}

MH_REGISTER_OPTIMIZER(NlShadeRspMid)

}  // namespace mh
