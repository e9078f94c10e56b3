// L-SHADE: success-history adaptive DE with linear population size reduction.
// Spec: ../shared/specs/algorithms/LSHADE.md (section numbers below). The
// default behaviour is the C++ reference of the CEC 2022 package (L-SHADE
// 1.0); every difference from the paper that the spec lists (section 7,
// D1-D5) is a parameter.
#include "optimizers/lshade.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/box.hpp"

namespace mh {

using namespace shade;

AlgorithmInfo Lshade::info() {
    AlgorithmInfo i;
    i.name = "LSHADE";
    i.description = "Success-history adaptive DE (current-to-pbest/1/bin, archive) with linear population size reduction";
    i.reference =
        "R. Tanabe, A. S. Fukunaga, Improving the Search Performance of SHADE Using Linear Population Size "
        "Reduction, IEEE CEC 2014, pp. 1658-1665, doi:10.1109/CEC.2014.6900380; follows the C++ code "
        "lshade.cpp (version 1.0) of the CEC 2022 package P-N-Suganthan/2022-SO-BO";
    i.params = {
        population_rule_param(),
        ParamSpec::integer("n_min", 4, 4, 100000, "final population size N_min (section 3)"),
        ParamSpec::integer("memory_size", 6, 1, 100000, "success-history memory size H"),
        ParamSpec::real("arc_rate", 2.6, 0, 1000, "archive-size factor r_arc: A_max from r_arc * N"),
        ParamSpec::real("p_best_rate", 0.11, 0, 1, "p-best fraction p: pool size max(2, round(p N_g))"),
        ParamSpec::real("mf_init", 0.5, 1e-6, 1, "initial value of every M_F slot"),
        ParamSpec::real("mcr_init", 0.5, 0, 1, "initial value of every M_CR slot"),
        ParamSpec::real("f_scale", 0.1, 0, 10, "Cauchy scale of F"),
        ParamSpec::real("cr_sd", 0.1, 0, 10, "standard deviation of the CR normal"),
        ParamSpec::boolean("archive_stores_parent", false,
                           "D1: false = the reference (1.0) stores the successful trial, true = the paper / "
                           "L-SHADE 1.0.1 stores the defeated parent"),
        ParamSpec::choice("archive_shrink", "truncate", {"truncate", "random"},
                          "D2: after a reduction keep the first A_max slots (reference) or a random subset (paper)"),
        ParamSpec::choice("terminal_rule", "reset", {"reset", "sticky"},
                          "D3: CR terminal value: reset = reference (a slot at -1 is overwritten at its next "
                          "turn), sticky = paper (a terminal slot stays terminal)"),
        ParamSpec::choice("archive_rounding", "reference", {"reference", "paper"},
                          "D4: A_max = round(r_arc N_init) then floor(r_arc N_g) (reference), or always round (paper)"),
        ParamSpec::boolean("pbest_min2_at_start", true,
                           "D5: apply max(2, .) to the p-best pool also at the start (spec recommendation); false = "
                           "the reference's round(p N_init) (at least 1 here)"),
    };
    i.min_population = 4;
    return i;
}

Lshade::Lshade(const Params& p)
    : init_population_(p.choice("init_population")),
      n_min_(static_cast<int>(p.integer("n_min"))),
      h_(static_cast<int>(p.integer("memory_size"))),
      r_arc_(p.real("arc_rate")),
      p_(p.real("p_best_rate")),
      mf0_(p.real("mf_init")),
      mcr0_(p.real("mcr_init")),
      f_scale_(p.real("f_scale")),
      cr_sd_(p.real("cr_sd")),
      archive_stores_parent_(p.boolean("archive_stores_parent")),
      pbest_min2_at_start_(p.boolean("pbest_min2_at_start")),
      archive_shrink_(p.choice("archive_shrink")),
      terminal_rule_(p.choice("terminal_rule")),
      archive_rounding_(p.choice("archive_rounding")) {}

void Lshade::minimise(EvalContext& ctx) {
    const int dim = ctx.dim();
    const auto d = static_cast<std::size_t>(dim);
    const auto lb = ctx.lower();
    const auto ub = ctx.upper();
    Rng& rng = ctx.rng();
    const long long max_fes = ctx.max_fes();

    // §2: the framework's N is N_init (or round(18 D), option init_population).
    const int n_init = checked_initial_population("LSHADE", init_population_, ctx.population(), dim, n_min_);
    const auto un = static_cast<std::size_t>(n_init);

    // All storage is sized once, for N_init; the loop only uses prefixes.
    std::vector<double> pop(un * d), fit(un), trial(un * d), ftrial(un), f_i(un), cr_i(un);
    std::vector<int> order(un);
    Successes succ;
    succ.reserve(un);

    // §4.1-2: uniform initialisation, evaluated in index order. A budget below
    // N_init evaluates only the first max_fes points and ends the run (§2).
    sample_box(rng, lb, ub, pop);
    if (ctx.evaluate_batch(pop, fit) < un) return;

    // §3, §4.3-5: archive, memories, p-best pool.
    const int a_max0 = round_int(r_arc_ * n_init);
    Archive archive(dim, a_max0);
    archive.shrink_truncate(a_max0);
    SuccessMemory memory(h_, mf0_, mcr0_, terminal_rule_ == "sticky" ? TerminalRule::Sticky : TerminalRule::Reset);
    int p_num = pbest_min2_at_start_ ? pbest_count(p_, n_init) : std::clamp(round_int(p_ * n_init), 1, n_init);
    int n = n_init;
    long long generation = 0;

    while (!ctx.exhausted()) {
        ++generation;
        const auto ung = static_cast<std::size_t>(n);
        const long long nfes_before = ctx.used();
        const int archive_size_start = archive.size(), archive_capacity_start = archive.capacity();
        const int p_used = p_num;

        // Step 1: rank (order[0] is the best).
        sort_by_fitness(std::span(fit).first(ung), std::span(order).first(ung));

        // Step 2: every trial from the generation-start population and archive.
        for (std::size_t i = 0; i < ung; ++i) {
            const int r = memory.draw_slot(rng);                       // 2a
            cr_i[i] = sample_cr(rng, memory.mcr(r), cr_sd_);           // 2b
            f_i[i] = sample_cauchy_unit(rng, memory.mf(r), f_scale_);  // 2c
            const auto dn = draw_donors(rng, static_cast<int>(i), n, archive.size(), order, p_num);  // 2d-f
            const std::span<const double> x(pop.data() + i * d, d);
            const std::span<const double> xp(pop.data() + static_cast<std::size_t>(dn.pbest) * d, d);
            const std::span<const double> x1(pop.data() + static_cast<std::size_t>(dn.r1) * d, d);
            const std::span<const double> x2 = dn.r2 < n
                ? std::span<const double>(pop.data() + static_cast<std::size_t>(dn.r2) * d, d)
                : archive.row(dn.r2 - n);
            const std::span<double> u(trial.data() + i * d, d);
            // 2h-2i: mutant, midpoint repair, binomial crossover. Repairing the
            // mutant before crossover equals repairing the trial after it
            // (§6.1: non-crossed coordinates are the feasible parent's).
            current_to_pbest(x, xp, x1, x2, f_i[i], u);
            repair_midpoint(u, x, lb, ub);
            binomial_crossover(rng, cr_i[i], x, u);  // 2g-h: jrand, D uniforms
        }

        // Step 3: evaluate in index order; a truncated generation ends the run
        // at once (§2): its +inf placeholders are never looked at.
        if (ctx.evaluate_batch(std::span(trial).first(ung * d), std::span(ftrial).first(ung)) < ung) return;

        // Step 4: selection ("not worse" replaces; strict improvements are
        // successes) and archive insertion (§6.3).
        succ.clear();
        for (std::size_t i = 0; i < ung; ++i) {
            const std::span<double> x(pop.data() + i * d, d);
            const std::span<const double> u(trial.data() + i * d, d);
            if (ftrial[i] == fit[i]) {
                std::copy(u.begin(), u.end(), x.begin());
            } else if (ftrial[i] < fit[i]) {
                succ.delta.push_back(std::fabs(fit[i] - ftrial[i]));
                succ.f.push_back(f_i[i]);
                succ.cr.push_back(cr_i[i]);
                if (archive_stores_parent_) archive.insert_lshade(rng, x);  // paper / 1.0.1
                std::copy(u.begin(), u.end(), x.begin());
                fit[i] = ftrial[i];
                if (!archive_stores_parent_) archive.insert_lshade(rng, x);  // reference 1.0: the new member
            }
        }

        // Step 5: memory update (§6.4), only with successes.
        memory.update(succ.f, succ.cr, succ.delta);

        // Step 6: LPSR with nfes after this generation.
        const int n_new = lpsr_next_size(n, n_init, n_min_, max_fes, ctx.used());
        if (n_new < n) {
            n = remove_worst(pop, fit, n, dim, n - n_new, WorstTie::LowestIndex);
            const double a = r_arc_ * n;
            const int a_max = archive_rounding_ == "paper" ? round_int(a) : static_cast<int>(a);  // floor (D4)
            if (archive_shrink_ == "random") archive.shrink_random(rng, a_max);
            else archive.shrink_truncate(a_max);
            p_num = pbest_count(p_, n);
        }

        if (trace_) {
            GenerationRecord g;
            g.generation = generation;
            g.nfes_before = nfes_before;
            g.size = static_cast<int>(ung);
            g.p_num = p_used;
            g.archive_size = archive_size_start;
            g.archive_capacity = archive_capacity_start;
            g.successes = static_cast<int>(succ.size());
            g.f.assign(f_i.begin(), f_i.begin() + static_cast<std::ptrdiff_t>(ung));
            g.cr.assign(cr_i.begin(), cr_i.begin() + static_cast<std::ptrdiff_t>(ung));
            g.mf = memory.mf();
            g.mcr = memory.mcr();
            g.archive_size_end = archive.size();
            g.archive_capacity_end = archive.capacity();
            g.size_end = n;
            trace_->push_back(std::move(g));
        }
    }
}

MH_REGISTER_OPTIMIZER(Lshade)

}  // namespace mh
