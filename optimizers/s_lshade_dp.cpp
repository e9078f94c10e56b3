// S-LSHADE-DP: Semi-LSHADE with Dynamic Perturbation. L-SHADE's F adaptation
// and linear population size reduction, a fixed two-phase CR (0 in the first
// half of the budget, U(0, 1) afterwards), two mutation operators (DE/target/1
// and DE/current-to-pbest/1, one F memory each) whose choice probabilities
// follow their improvement per trial every G generations, and a perturbation
// that pulls an individual stagnating for more than S_max counted generations
// towards a random point of the box.
// Spec: ../shared/specs/algorithms/S-LSHADE-DP.md (section numbers below).
// Default behaviour: the submitted C++ code (s_lshade_dp.cpp); every reading
// of section 7 (D1-D7) is a parameter.
//
// Speed: with CR = 0 (the whole first half, and every T trial) a trial is its
// parent with the single coordinate jrand taken from the donor, so only that
// coordinate of the donor is computed and no crossover uniforms are drawn
// (spec §5 random draws: "may be skipped when CR_i = 0").
#include "optimizers/s_lshade_dp.hpp"

#include <algorithm>
#include <cmath>

#include "optimizers/box.hpp"

namespace mh {

using namespace shade;
using namespace slshade;

AlgorithmInfo SLshadeDp::info() {
    AlgorithmInfo i;
    i.name = "S-LSHADE-DP";
    i.description =
        "Semi-LSHADE with dynamic perturbation: L-SHADE F adaptation and LPSR, CR = 0 then U(0,1), "
        "DE/target/1 and current-to-pbest/1 chosen by credit, stagnating individuals pulled to random points";
    i.reference =
        "Le Van Cuong, Nguyen Ngoc Bao, Nguyen Khanh Phuong, Huynh Thi Thanh Binh, Dynamic Perturbation for "
        "Population Diversity Management in Differential Evolution, GECCO '22 Companion, "
        "doi:10.1145/3520304.3529075 (CEC 2022 entry S_LSHADE_DP); follows the submitted C++ code s_lshade_dp.cpp "
        "of P-N-Suganthan/2022-SO-BO";
    i.params = {
        ParamSpec::integer("n_min", 4, 4, 100000, "final population size N_min (N_init is the caller's population, raised to max(4, N_min))"),
        ParamSpec::integer("memory_size", 6, 1, 100000, "slots H of each F memory"),
        ParamSpec::real("arc_rate", 2.6, 0, 1000, "archive factor r_arc: A_max = round(r_arc N_init), then floor(r_arc N_g)"),
        ParamSpec::real("p_best_rate", 0.11, 0, 1, "D5: p-best fraction p: pool max(2, round(p N_g)) (paper: 0.10)"),
        ParamSpec::real("f_init", 0.5, 1e-6, 1, "initial value of every F memory slot"),
        ParamSpec::real("f_scale", 0.1, 0, 10, "Cauchy scale of F"),
        ParamSpec::real("gamma", 0.3, 0, 0.5, "probability of the operator that is not favoured (D9)"),
        ParamSpec::integer("credit_period", 20, 1, 1000000000, "D10: generations G between operator decisions"),
        ParamSpec::integer("stagnation_limit", 100, 0, 1000000000,
                           "D3: perturb when the counter S_i > this (paper: S_i = 100, i.e. 99 here)"),
        ParamSpec::real("perturb_dim_prob", 0.5, 0, 1, "per-coordinate probability of mixing with the random point"),
        ParamSpec::real("cr_switch_fraction", 0.5, 0, 1,
                        "CR = 0 while the count at the start of the generation is <= this * max_fes"),
        ParamSpec::real("stagnation_start_fraction", 0.5, 0, 1,
                        "D1: counters grow only in generations whose post-trial count is >= this * max_fes (paper: 0)"),
        ParamSpec::boolean("target1_cr_zero", true, "D4: DE/target/1 keeps CR = 0 for the whole run (paper: false)"),
        ParamSpec::boolean("equal_move_resets_stagnation", false,
                           "D2: an equal-fitness trial at a different position resets S_i (paper: true; code: counted "
                           "as a failure)"),
        ParamSpec::boolean("perturb_before_reduction", false,
                           "D6: perturb right after selection, before memories, credit and LPSR (paper: true)"),
        ParamSpec::boolean("shared_f_memory", false, "D7: one F memory for both operators (code: one each)"),
        ParamSpec::boolean("paper_rules", false,
                           "preset: the paper's D1-D6 (stagnation_start_fraction 0, equal moves reset, "
                           "stagnation_limit 99, target1_cr_zero false, p_best_rate 0.10, perturb_before_reduction); "
                           "overrides those six parameters"),
    };
    i.min_population = 1;  // §2: below 4 the algorithm uses 4
    return i;
}

SLshadeDp::SLshadeDp(const Params& p)
    : n_min_(static_cast<int>(p.integer("n_min"))),
      h_(static_cast<int>(p.integer("memory_size"))),
      credit_period_(static_cast<int>(p.integer("credit_period"))),
      stagnation_limit_(p.integer("stagnation_limit")),
      r_arc_(p.real("arc_rate")),
      p_(p.real("p_best_rate")),
      f0_(p.real("f_init")),
      f_scale_(p.real("f_scale")),
      gamma_(p.real("gamma")),
      perturb_prob_(p.real("perturb_dim_prob")),
      cr_switch_(p.real("cr_switch_fraction")),
      stagnation_start_(p.real("stagnation_start_fraction")),
      target1_cr_zero_(p.boolean("target1_cr_zero")),
      equal_move_resets_(p.boolean("equal_move_resets_stagnation")),
      perturb_before_reduction_(p.boolean("perturb_before_reduction")),
      shared_f_memory_(p.boolean("shared_f_memory")) {
    if (p.boolean("paper_rules")) {
        stagnation_start_ = 0;
        equal_move_resets_ = true;
        stagnation_limit_ = 99;
        target1_cr_zero_ = false;
        p_ = 0.10;
        perturb_before_reduction_ = true;
    }
}

void SLshadeDp::minimise(EvalContext& ctx) {
    const int dim = ctx.dim();
    const auto d = static_cast<std::size_t>(dim);
    const auto lb = ctx.lower();
    const auto ub = ctx.upper();
    Rng& rng = ctx.rng();
    const long long max_fes = ctx.max_fes();
    const double fes = static_cast<double>(max_fes);

    // §2: the caller's N is N_init, at least 4 (and at least N_min).
    const int n_init = std::max({ctx.population(), 4, n_min_});
    const auto un = static_cast<std::size_t>(n_init);

    // All storage sized once for N_init; the loop uses prefixes.
    std::vector<double> pop(un * d), fit(un), trial(un * d), ftrial(un), f_i(un), cr_i(un);
    std::vector<int> order(un), stag(un, 0), op_i(un);
    std::array<std::vector<double>, 2> s_f, s_delta;  // successes per memory
    for (auto* v : {&s_f[0], &s_f[1], &s_delta[0], &s_delta[1]}) v->reserve(un);

    // §4.1-2: uniform initialisation, evaluated in index order; a budget below
    // N_init evaluates only the first max_fes points (§2).
    sample_box(rng, lb, ub, pop);
    if (ctx.evaluate_batch(pop, fit) < un) return;

    // §4.3-7.
    const int a_max0 = round_int(r_arc_ * n_init);
    Archive archive(dim, a_max0);
    archive.shrink_truncate(a_max0);
    FMemories memory(h_, f0_, shared_f_memory_);
    OperatorCredit credit;
    int p_num = pbest_count(p_, n_init);  // D12: max(2, .) also at the start
    int n = n_init;
    long long g = 0;

    // §5 step 8 / §6.6: perturb every individual with S_i > S_max, in index
    // order; each costs one evaluation and replaces the individual whatever
    // its fitness. Returns false when the budget ran out.
    int perturbed = 0;
    auto perturb = [&](int size) {
        for (int i = 0; i < size; ++i) {
            const auto ui = static_cast<std::size_t>(i);
            if (stag[ui] <= stagnation_limit_) continue;
            if (ctx.exhausted()) return false;
            const double alpha = static_cast<double>(ctx.used()) / fes;
            const std::span<double> x(pop.data() + ui * d, d);
            perturb_point(x, lb, ub, alpha, perturb_prob_, [&] { return rng.uniform(); });
            fit[ui] = ctx.evaluate(x);
            stag[ui] = 0;
            ++perturbed;
        }
        return true;
    };

    while (!ctx.exhausted()) {
        // Step 1.
        ++g;
        const long long nfes_start = ctx.used();
        const auto ung = static_cast<std::size_t>(n);
        const int archive_size_start = archive.size(), archive_capacity_start = archive.capacity();
        const int p_used = p_num, favoured_used = credit.favoured();
        sort_by_fitness(std::span(fit).first(ung), std::span(order).first(ung));
        const bool first_half = static_cast<double>(nfes_start) <= cr_switch_ * fes;

        // Step 2: every trial from the generation-start population and archive.
        for (std::size_t i = 0; i < ung; ++i) {
            const int op = choose_operator(rng.uniform(), gamma_, credit.favoured());  // 2a
            op_i[i] = op;
            credit.count_trial(op);
            const double mu = memory.value(op, memory.draw_slot(rng));  // 2b
            const double f = sample_cauchy_unit(rng, mu, f_scale_);    // 2c
            f_i[i] = f;
            const double cr = (first_half || (op == kTarget && target1_cr_zero_)) ? 0.0 : rng.uniform();  // 2d
            cr_i[i] = cr;
            // 2e-f: p-best (P only), r1, r2.
            const auto dn = draw_donors(rng, static_cast<int>(i), n, archive.size(), order, op == kPbest ? p_num : 0);
            const double* x = pop.data() + i * d;
            const double* x1 = pop.data() + static_cast<std::size_t>(dn.r1) * d;
            const double* x2 = dn.r2 < n ? pop.data() + static_cast<std::size_t>(dn.r2) * d
                                         : archive.row(dn.r2 - n).data();
            const double* xp = op == kPbest ? pop.data() + static_cast<std::size_t>(dn.pbest) * d : nullptr;
            double* u = trial.data() + i * d;
            // 2h: the donor coordinate j.
            auto donor = [&](std::size_t j) {
                return op == kPbest ? x[j] + f * (xp[j] - x[j]) + f * (x1[j] - x2[j]) : x[j] + f * (x1[j] - x2[j]);
            };
            if (cr > 0) {
                // 2g-2j: the whole donor, midpoint repair (equal to repairing
                // the trial, §6.1), then binomial crossover (jrand, D uniforms).
                for (std::size_t j = 0; j < d; ++j) u[j] = donor(j);
                repair_midpoint({u, d}, {x, d}, lb, ub);
                binomial_crossover(rng, cr, {x, d}, {u, d});
            } else {
                // CR = 0: the parent with coordinate jrand from the donor.
                const std::size_t jrand = rng.below(d);
                std::copy(x, x + d, u);
                double v = donor(jrand);
                if (v < lb[jrand]) v = (lb[jrand] + x[jrand]) / 2;
                else if (v > ub[jrand]) v = (ub[jrand] + x[jrand]) / 2;
                u[jrand] = v;
            }
        }

        // Step 3: evaluate in index order; a truncated generation ends the run.
        if (ctx.evaluate_batch(std::span(trial).first(ung * d), std::span(ftrial).first(ung)) < ung) return;
        const long long nfes_trial = ctx.used();
        const bool late = static_cast<double>(nfes_trial) >= stagnation_start_ * fes;

        // Trace only: coordinates of each trial that differ from its parent.
        std::vector<int> changed;
        if (trace_) {
            changed.resize(ung);
            for (std::size_t i = 0; i < ung; ++i)
                for (std::size_t j = 0; j < d; ++j) changed[i] += trial[i * d + j] != pop[i * d + j];
        }

        // Step 4 (§6.2, §6.3): greedy selection, stagnation counters, archive
        // of the defeated parents, successes and credit.
        int successes = 0;
        for (std::size_t i = 0; i < ung; ++i) {
            const std::span<double> x(pop.data() + i * d, d);
            const std::span<const double> u(trial.data() + i * d, d);
            if (ftrial[i] < fit[i]) {
                const double delta = fit[i] - ftrial[i];
                const auto m = static_cast<std::size_t>(memory.memory_of(op_i[i]));
                s_f[m].push_back(f_i[i]);
                s_delta[m].push_back(delta);
                credit.add_improvement(op_i[i], delta);
                archive.insert_lshade(rng, x);  // the parent, before it is overwritten
                std::copy(u.begin(), u.end(), x.begin());
                fit[i] = ftrial[i];
                stag[i] = 0;
                ++successes;
            } else if (ftrial[i] == fit[i]) {
                const bool moved = equal_move_resets_ && !std::equal(u.begin(), u.end(), x.begin());
                std::copy(u.begin(), u.end(), x.begin());
                if (moved) stag[i] = 0;
                else if (late) ++stag[i];
            } else if (late) {
                ++stag[i];
            }
        }

        perturbed = 0;
        if (perturb_before_reduction_ && !perturb(n)) return;  // D6

        // Step 5: F memories, each only with its own successes.
        for (int m = 0; m < (shared_f_memory_ ? 1 : 2); ++m) {
            const auto um = static_cast<std::size_t>(m);
            memory.update(m, s_f[um], s_delta[um]);
            s_f[um].clear();
            s_delta[um].clear();
        }

        // Step 6: operator credit every G generations.
        if (g % credit_period_ == 0) credit.decide();

        // Step 7: LPSR with the post-trial count (D6: after the perturbations);
        // the counters travel with their individuals.
        const int n_new = lpsr_next_size(n, n_init, n_min_, max_fes, ctx.used());
        if (n_new < n) {
            n = remove_worst(pop, fit, n, dim, n - n_new, WorstTie::LowestIndex, stag);
            archive.shrink_truncate(static_cast<int>(r_arc_ * n));  // floor
            p_num = pbest_count(p_, n);
        }

        // Step 8: dynamic perturbation over the reduced population.
        const bool budget_left = perturb_before_reduction_ || perturb(n);

        if (trace_) {
            slshade::GenerationRecord r;
            r.generation = g;
            r.nfes_start = nfes_start;
            r.nfes_trial = nfes_trial;
            r.nfes_end = ctx.used();
            r.size = static_cast<int>(ung);
            r.size_end = n;
            r.p_num = p_used;
            r.archive_size = archive_size_start;
            r.archive_capacity = archive_capacity_start;
            r.archive_size_end = archive.size();
            r.archive_capacity_end = archive.capacity();
            r.favoured = favoured_used;
            r.favoured_end = credit.favoured();
            r.successes = successes;
            r.perturbed = perturbed;
            r.op.assign(op_i.begin(), op_i.begin() + static_cast<std::ptrdiff_t>(ung));
            r.changed = std::move(changed);
            r.f.assign(f_i.begin(), f_i.begin() + static_cast<std::ptrdiff_t>(ung));
            r.cr.assign(cr_i.begin(), cr_i.begin() + static_cast<std::ptrdiff_t>(ung));
            r.mf_target = memory.values(kTarget);
            r.mf_pbest = memory.values(kPbest);
            r.stagnation.assign(stag.begin(), stag.begin() + n);
            r.fitness.assign(fit.begin(), fit.begin() + n);
            trace_->push_back(std::move(r));
        }
        if (!budget_left) return;
    }
}

MH_REGISTER_OPTIMIZER(SLshadeDp)

}  // namespace mh
