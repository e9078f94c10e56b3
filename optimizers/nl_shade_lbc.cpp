// NL-SHADE-LBC: NL-SHADE with linear bias change of the Lehmer-mean
// exponents. Spec: ../shared/specs/algorithms/NL-SHADE-LBC.md (section
// numbers below). The default behaviour is the submitted C++ code with the
// rank coefficient 4 of the ranked entry (§1, §7 D1); every difference from
// the paper listed in §7 (D1-D8) is a parameter.
#include "optimizers/nl_shade_lbc.hpp"

#include <algorithm>
#include <cmath>

#include "optimizers/box.hpp"

namespace mh {

using namespace nlshade;

AlgorithmInfo NlShadeLbc::info() {
    AlgorithmInfo i;
    i.name = "NL-SHADE-LBC";
    i.description =
        "NL-SHADE with linear bias change: non-linear population reduction, rank-based r2, biased generalised "
        "Lehmer means with exponents linear in the budget, resampling of infeasible trials";
    i.reference =
        "V. Stanovov, S. Akhmedova, E. Semenkin, NL-SHADE-LBC algorithm with linear parameter adaptation bias "
        "change for CEC 2022 Numerical Optimization, IEEE CEC 2022; follows the submitted C++ code "
        "nl_shade_lbc.cpp (P-N-Suganthan/2022-SO-BO) with the ranked entry's r2 rank coefficient 4";
    i.params = {
        ParamSpec::choice("init_population", "framework", {"framework", "23D"},
                          "N_init: framework = the population the caller passes (the competition entry: 23 D), "
                          "23D = 23 D whatever the caller passes"),
        ParamSpec::integer("n_min", 4, 4, 100000, "final population size N_min"),
        ParamSpec::integer("memory_per_dim", 20, 1, 100000, "memory size H = memory_per_dim * D"),
        ParamSpec::real("mf_init", 0.5, 1e-6, 1, "initial value of every M_F slot"),
        ParamSpec::real("mcr_init", 0.9, 0, 1, "initial value of every M_CR slot"),
        ParamSpec::real("memory_smoothing", 0.5, 0, 1, "c of the memory update M <- c M + (1 - c) mean"),
        ParamSpec::real("archive_ratio", 1.0, 0, 100, "archive capacity / population size"),
        ParamSpec::real("archive_prob", 0.5, 0, 1, "probability of r2 from the (non-empty) archive"),
        ParamSpec::real("p_best_start", 0.2, 0, 1, "p-best fraction at t = 0 (pool floor(max(2, N_g p)))"),
        ParamSpec::real("p_best_growth", 0.1, 0, 1, "p-best fraction grows linearly by this much up to t = 1"),
        ParamSpec::real("r2_rank_coeff", 4.0, 0, 100,
                        "D1: rank weight exp(-k rho / N_g) of r2 from the population; 4 = paper and submitted "
                        "results, 1 = published code"),
        ParamSpec::real("f_exp_start", 3.5, -100, 100, "Lehmer exponent p_F at t = 0"),
        ParamSpec::real("f_exp_end", 1.5, -100, 100, "Lehmer exponent p_F at t = 1"),
        ParamSpec::real("cr_exp_start", 1.0, -100, 100, "Lehmer exponent p_CR at t = 0"),
        ParamSpec::real("cr_exp_end", 1.5, -100, 100, "Lehmer exponent p_CR at t = 1"),
        ParamSpec::real("lehmer_bias", 1.5, -100, 100, "m: the mean is Sum w S^p / Sum w S^(p - m)"),
        ParamSpec::real("f_scale", 0.1, 0, 10, "Cauchy scale of F"),
        ParamSpec::real("cr_sd", 0.1, 0, 10, "standard deviation of the CR normal"),
        ParamSpec::integer("max_attempts", 100, 1, 100000,
                           "trial constructions per individual before the midpoint repair of an infeasible trial"),
        ParamSpec::integer("retry_cap", 25, 1, 100000, "re-draws allowed for a colliding index"),
        ParamSpec::real("reset_value", 0.5, 0, 1, "memory value written after a generation without success"),
        ParamSpec::real("eps_mean", 1e-6, 0, 1, "a mean whose |denominator| <= eps_mean is mean_fallback"),
        ParamSpec::real("mean_fallback", 0.5, 0, 1, "the mean used for a vanishing denominator"),
        ParamSpec::choice("resample_F_slot", "last", {"last", "own"},
                          "D2: F of the extra attempts from M_F of the slot drawn for the last individual (code) "
                          "or of the individual's own slot"),
        ParamSpec::choice("worst_removal", "code", {"code", "exact"},
                          "D3: the code's stale-scan removal or exact removal of the worst"),
        ParamSpec::choice("archive_shrink", "truncate", {"truncate", "random"},
                          "D4: on shrinking keep the first A_max archive slots (code) or a random subset (paper)"),
        ParamSpec::boolean("ties_replace", true, "D5: f(u) <= f(x) replaces and archives the parent (false: strict <)"),
        ParamSpec::boolean("no_success_reset", true,
                           "D6: after a generation without success set the current slot to reset_value (false: "
                           "leave the memories unchanged)"),
        ParamSpec::boolean("round_bias_exponent", false, "D7: round the exponent schedule as the paper's eq. 13"),
        ParamSpec::boolean("strict_distinct_indices", false,
                           "D8: i, pbest, r1, r2 all distinct by unbounded rejection (false: the code's bounded "
                           "re-draws, r1 = i allowed)"),
    };
    i.min_population = 4;
    return i;
}

NlShadeLbc::NlShadeLbc(const Params& p)
    : init_population_(p.choice("init_population")),
      n_min_(static_cast<int>(p.integer("n_min"))),
      memory_per_dim_(static_cast<int>(p.integer("memory_per_dim"))),
      max_attempts_(static_cast<int>(p.integer("max_attempts"))),
      retry_cap_(static_cast<int>(p.integer("retry_cap"))),
      mf0_(p.real("mf_init")),
      mcr0_(p.real("mcr_init")),
      smoothing_(p.real("memory_smoothing")),
      r_arc_(p.real("archive_ratio")),
      p_archive_(p.real("archive_prob")),
      p_b0_(p.real("p_best_start")),
      p_b1_(p.real("p_best_growth")),
      k_rank_(p.real("r2_rank_coeff")),
      pf_start_(p.real("f_exp_start")),
      pf_end_(p.real("f_exp_end")),
      pcr_start_(p.real("cr_exp_start")),
      pcr_end_(p.real("cr_exp_end")),
      bias_(p.real("lehmer_bias")),
      f_scale_(p.real("f_scale")),
      cr_sd_(p.real("cr_sd")),
      reset_value_(p.real("reset_value")),
      eps_mean_(p.real("eps_mean")),
      mean_fallback_(p.real("mean_fallback")),
      resample_own_(p.choice("resample_F_slot") == "own"),
      worst_exact_(p.choice("worst_removal") == "exact"),
      shrink_random_(p.choice("archive_shrink") == "random"),
      ties_replace_(p.boolean("ties_replace")),
      no_success_reset_(p.boolean("no_success_reset")),
      round_exponent_(p.boolean("round_bias_exponent")),
      strict_(p.boolean("strict_distinct_indices")) {}

double NlShadeLbc::exponent(double start, double end, long long nfes, long long max_fes, bool round) {
    const double left = static_cast<double>(max_fes - nfes) / static_cast<double>(max_fes);  // 1 - t
    if (round) return static_cast<double>(shade::round_int(left * (start - end))) + end;
    return end + (start - end) * left;
}

void NlShadeLbc::minimise(EvalContext& ctx) {
    const int dim = ctx.dim();
    const auto d = static_cast<std::size_t>(dim);
    const auto lb = ctx.lower();
    const auto ub = ctx.upper();
    Rng& rng = ctx.rng();
    const long long max_fes = ctx.max_fes();

    // §2: N_init is the framework's N (or 23 D); H = 20 D.
    const int n_start = shade::checked_initial_population("NL-SHADE-LBC", init_population_, ctx.population(), dim, n_min_);
    const auto un = static_cast<std::size_t>(n_start);

    std::vector<double> pop(un * d), fit(un), trial(un * d), ftrial(un), f_i(un), cr_raw(un), cr_sorted(un), cr_i(un);
    std::vector<int> order(un), slot(un);
    shade::Successes succ;
    succ.reserve(un);
    RankWeights weights(n_start);
    const DonorRule rule{retry_cap_, retry_cap_ - 1, strict_};

    // §4: uniform initialisation, evaluated in index order.
    sample_box(rng, lb, ub, pop);
    if (ctx.evaluate_batch(pop, fit) < un) return;

    const int a_max0 = static_cast<int>(std::floor(r_arc_ * n_start));
    shade::Archive archive(dim, std::max(a_max0, n_min_));
    archive.shrink_truncate(a_max0);
    Memory memory(memory_per_dim_ * dim, mf0_, mcr0_);
    int n = n_start;
    long long generation = 0;

    while (!ctx.exhausted()) {
        ++generation;
        const auto ung = static_cast<std::size_t>(n);
        const long long nfes_before = ctx.used();
        const int archive_size_start = archive.size(), archive_capacity_start = archive.capacity();
        long long extra_attempts = 0;
        int r2_archive = 0, r1_is_i = 0;

        // Steps 1-2: rank, p-best pool, rank weights.
        shade::sort_by_fitness(std::span(fit).first(ung), std::span(order).first(ung));
        const int p_num = pbest_pool(n, p_b0_, p_b1_, max_fes, nfes_before);
        weights.set(n, k_rank_);

        // Step 3: parameters of every individual, then step 4: CR dealt by rank.
        for (std::size_t i = 0; i < ung; ++i) {
            slot[i] = memory.draw_slot(rng);
            cr_raw[i] = shade::sample_cr(rng, memory.mcr(slot[i]), cr_sd_);
            f_i[i] = shade::sample_cauchy_unit(rng, memory.mf(slot[i]), f_scale_);
        }
        const int r_last = slot[ung - 1];
        deal_sorted_cr(std::span(cr_raw).first(ung), std::span(order).first(ung), cr_sorted,
                       std::span(cr_i).first(ung));

        // Step 5: trials from the generation-start population and archive;
        // infeasible trials are rebuilt (§6.1), unevaluated.
        for (std::size_t i = 0; i < ung; ++i) {
            const std::span<const double> x(pop.data() + i * d, d);
            const std::span<double> u(trial.data() + i * d, d);
            bool feasible = false;
            for (int a = 1; a <= max_attempts_ && !feasible; ++a) {
                if (a > 1) {
                    ++extra_attempts;
                    f_i[i] = shade::sample_cauchy_unit(rng, memory.mf(resample_own_ ? slot[i] : r_last), f_scale_);
                }
                const Donors dn = draw_donors(rng, static_cast<int>(i), n, std::span(order).first(ung), p_num,
                                              weights, archive.size(), p_archive_, rule);
                const std::span<const double> xp(pop.data() + static_cast<std::size_t>(dn.pbest) * d, d);
                const std::span<const double> x1(pop.data() + static_cast<std::size_t>(dn.r1) * d, d);
                const std::span<const double> x2 =
                    dn.from_archive ? archive.row(dn.r2)
                                    : std::span<const double>(pop.data() + static_cast<std::size_t>(dn.r2) * d, d);
                shade::current_to_pbest(x, xp, x1, x2, f_i[i], u);
                shade::binomial_crossover(rng, cr_i[i], x, u);
                feasible = true;
                for (std::size_t j = 0; j < d && feasible; ++j) feasible = u[j] >= lb[j] && u[j] <= ub[j];
                if (trace_ && feasible) {
                    r2_archive += dn.from_archive;
                    r1_is_i += dn.r1 == static_cast<int>(i);
                }
            }
            if (!feasible) shade::repair_midpoint(u, x, lb, ub);
        }

        // Evaluation in index order; a generation cut by the budget ends the run.
        if (ctx.evaluate_batch(std::span(trial).first(ung * d), std::span(ftrial).first(ung)) < ung) return;

        // Step 6: selection and archive (parents, with their fitness).
        succ.clear();
        for (std::size_t i = 0; i < ung; ++i) {
            const bool better = ftrial[i] < fit[i];
            if (better) {
                succ.f.push_back(f_i[i]);
                succ.cr.push_back(cr_i[i]);
                succ.delta.push_back(fit[i] - ftrial[i]);
            }
            if (better || (ties_replace_ && ftrial[i] == fit[i])) {
                const std::span<double> x(pop.data() + i * d, d);
                archive.insert_fitness_aware(rng, x, fit[i]);
                std::copy_n(trial.begin() + static_cast<std::ptrdiff_t>(i * d), d, x.begin());
                fit[i] = ftrial[i];
            }
        }

        // Step 7: non-linear size reduction, archive capacity.
        const long long used = ctx.used();
        const int n_next = std::min(n, nl_size(n_start, n_min_, max_fes, used));
        const int a_max = std::max(n_min_, static_cast<int>(std::floor(r_arc_ * n_next)));
        if (shrink_random_) archive.shrink_random(rng, a_max);
        else archive.shrink_truncate(a_max);
        if (n_next < n) {
            n = worst_exact_ ? shade::remove_worst(pop, fit, n, dim, n - n_next, shade::WorstTie::LowestIndex)
                             : shade::remove_worst_stale_scan(pop, fit, n, dim, n - n_next);
        }

        // Step 8: biased Lehmer means with exponents linear in t (after the generation).
        const MeanRule f_rule{exponent(pf_start_, pf_end_, used, max_fes, round_exponent_), bias_, eps_mean_,
                              mean_fallback_, smoothing_};
        const MeanRule cr_rule{exponent(pcr_start_, pcr_end_, used, max_fes, round_exponent_), bias_, eps_mean_,
                               mean_fallback_, smoothing_};
        memory.update(succ.f, succ.cr, succ.delta, f_rule, cr_rule, no_success_reset_, reset_value_);

        if (trace_) {
            GenerationRecord g;
            g.generation = generation;
            g.nfes_before = nfes_before;
            g.nfes_after = used;
            g.size = static_cast<int>(ung);
            g.p_num = p_num;
            g.size_end = n;
            g.archive_size = archive_size_start;
            g.archive_capacity = archive_capacity_start;
            g.archive_size_end = archive.size();
            g.archive_capacity_end = archive.capacity();
            g.successes = static_cast<int>(succ.size());
            g.extra_attempts = extra_attempts;
            g.r2_archive = r2_archive;
            g.r2_population = static_cast<int>(ung) - r2_archive;
            g.r1_is_i = r1_is_i;
            g.f.assign(f_i.begin(), f_i.begin() + static_cast<std::ptrdiff_t>(ung));
            g.cr.assign(cr_i.begin(), cr_i.begin() + static_cast<std::ptrdiff_t>(ung));
            g.mf = memory.mf();
            g.mcr = memory.mcr();
            g.memory_position = memory.position();
            trace_->push_back(std::move(g));
        }
    }
}

MH_REGISTER_OPTIMIZER(NlShadeLbc)

}  // namespace mh
