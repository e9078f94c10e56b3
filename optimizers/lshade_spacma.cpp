// LSHADE_SPACMA: L-SHADE with semi-parameter adaptation (uniform F in the
// first half of the budget, adaptive F in the second) hybridised with CMA-ES:
// each trial is, by a per-individual draw against the FCP memory, either a
// current-to-pbest/1 mutant (class 1) or a CMA-ES sample (class 2); both are
// repaired, crossed with their target and selected greedily, and CMA-ES
// learns from the mu best of the whole population.
// Spec: ../shared/specs/algorithms/LSHADE_SPACMA.md (section numbers below).
// Default behaviour: the authors' MATLAB code; section-7 alternatives are
// parameters.
#include "optimizers/lshade_spacma.hpp"
#include "optimizers/box.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

namespace mh {

using namespace shade;

AlgorithmInfo LshadeSpacma::info() {
    AlgorithmInfo i;
    i.name = "LSHADE_SPACMA";
    i.description =
        "L-SHADE with semi-parameter adaptation of F hybridised with CMA-ES (class of each trial drawn from an "
        "adaptive probability memory)";
    i.reference =
        "A. W. Mohamed, A. A. Hadi, A. M. Fattouh, K. M. Jambi, LSHADE with semi-parameter adaptation hybrid with "
        "CMA-ES for solving CEC 2017 benchmark problems, IEEE CEC 2017, pp. 145-152, doi:10.1109/CEC.2017.7969307; "
        "follows the authors' MATLAB code LSHADE_SPACMA.m";
    i.params = {
        population_rule_param(),
        ParamSpec::integer("n_min", 4, 4, 100000, "final population size N_min"),
        ParamSpec::integer("memory_size", 5, 1, 100000, "memory size H (F, CR and FCP)"),
        ParamSpec::real("arc_rate", 1.4, 0, 1000, "archive-size factor r_arc"),
        ParamSpec::real("p_best_rate", 0.11, 0, 1, "p-best fraction p: pool size max(2, round(p N_g))"),
        ParamSpec::real("f_lo", 0.45, 0, 1, "first half: F = f_lo + f_width U"),
        ParamSpec::real("f_width", 0.1, 0, 1, "first half: F = f_lo + f_width U"),
        ParamSpec::real("fcp_init", 0.5, 0, 1, "initial value of every M_FCP slot (probability of class 1)"),
        ParamSpec::real("fcp_rate", 0.8, 0, 1,
                        "the 0.8 of the FCP update: with fcp_rule = reference the weight of the old value (L_rate), "
                        "with fcp_rule = paper the learning rate c of the new information"),
        ParamSpec::real("fcp_min", 0.2, 0, 1, "lower clamp of M_FCP"),
        ParamSpec::real("fcp_max", 0.8, 0, 1, "upper clamp of M_FCP"),
        ParamSpec::choice("fcp_rule", "reference", {"reference", "paper"},
                          "B1: reference M = clamp(r M + (1-r) w1/(w1+w2)); paper (as summarised in the spec) "
                          "M = (1-c) M + c clamp(w1/(w1+w2))"),
        ParamSpec::real("sigma0", 0.5, 1e-300, 1e300,
                        "initial CMA-ES step size: absolute (cma_init = reference) or times the mean box width (box)"),
        ParamSpec::choice("cma_init", "reference", {"reference", "box"},
                          "B2: reference m0 ~ U[0,1)^D, sigma0 absolute; box: m0 uniform in the box, sigma0 scaled "
                          "by the mean box width"),
        ParamSpec::boolean("cma_recompute_rates", false,
                           "B3: false = c_c, c_sigma, c_1, c_mu, d_sigma frozen at their N_init values (reference); "
                           "true = recomputed from mu_eff after every reduction"),
        ParamSpec::boolean("sigma_guard", true,
                           "B8: switch the hybridisation off when sigma becomes non-finite or 0 (spec's recommended "
                           "guard, not in the reference)"),
        schedule_budget_param(),
        archive_start_rounding_param(),
    };
    i.min_population = 4;
    return i;
}

LshadeSpacma::LshadeSpacma(const Params& p)
    : init_population_(p.choice("init_population")),
      n_min_(static_cast<int>(p.integer("n_min"))),
      h_(static_cast<int>(p.integer("memory_size"))),
      schedule_max_fes_(p.integer("schedule_max_fes")),
      r_arc_(p.real("arc_rate")),
      p_(p.real("p_best_rate")),
      f_lo_(p.real("f_lo")),
      f_width_(p.real("f_width")),
      fcp_init_(p.real("fcp_init")),
      fcp_rate_(p.real("fcp_rate")),
      fcp_min_(p.real("fcp_min")),
      fcp_max_(p.real("fcp_max")),
      sigma0_(p.real("sigma0")),
      fcp_rule_(p.choice("fcp_rule")),
      cma_init_(p.choice("cma_init")),
      archive_start_rounding_(p.choice("archive_start_rounding")),
      recompute_rates_(p.boolean("cma_recompute_rates")),
      sigma_guard_(p.boolean("sigma_guard")) {
    if (fcp_min_ > fcp_max_)
        throw std::invalid_argument(fmt::format("LSHADE_SPACMA: parameter 'fcp_min' = {} exceeds 'fcp_max' = {}",
                                                fcp_min_, fcp_max_));
}

void LshadeSpacma::minimise(EvalContext& ctx) {
    using Eigen::Index;
    const int dim = ctx.dim();
    const auto d = static_cast<std::size_t>(dim);
    const auto lb = ctx.lower();
    const auto ub = ctx.upper();
    Rng& rng = ctx.rng();
    // The budget the LPSR plan and the half-budget switch are scheduled for:
    // the run's (spec) or schedule_max_fes (§8 variant); the run itself stops
    // at ctx.max_fes().
    const long long plan_fes = schedule_budget(schedule_max_fes_, ctx.max_fes());

    const int n_init = checked_initial_population("LSHADE_SPACMA", init_population_, ctx.population(), dim, n_min_);
    const auto un = static_cast<std::size_t>(n_init);

    std::vector<double> pop(un * d), fit(un), trial(un * d), ftrial(un), f_i(un), cr_i(un);
    std::vector<int> order(un);
    std::vector<char> class1(un), success(un);
    Successes succ;
    succ.reserve(un);

    // §4.1.
    sample_box(rng, lb, ub, pop);
    if (ctx.evaluate_batch(pop, fit) < un) return;

    // §4.2-3: memories and archive.
    SuccessMemory memory(h_, 0.5, 0.5, TerminalRule::Sticky);
    std::vector<double> m_fcp(static_cast<std::size_t>(h_), fcp_init_);
    const int a_max0 = archive_start_capacity(archive_start_rounding_, r_arc_, n_init);
    Archive archive(dim, a_max0 + n_init);
    archive.shrink_random(rng, a_max0);  // empty: sets the capacity, no draws

    // §4.4: CMA-ES state (B2: m0 ~ U[0,1)^D and sigma0 = 0.5, not scaled to the box).
    spacma::CmaConstants cma = spacma::CmaConstants::initial(dim, n_init);
    Eigen::VectorXd mean(dim), mean_old(dim), tmp(dim), z(dim);
    cmaes::Paths paths(dim, sigma0_);  // p_sigma = p_c = 0, C = I
    double& sigma = paths.sigma;
    if (cma_init_ == "box") {
        double width = 0;
        for (std::size_t j = 0; j < d; ++j) {
            mean(static_cast<Index>(j)) = rng.uniform(lb[j], ub[j]);
            width += ub[j] - lb[j];
        }
        sigma = sigma0_ * width / dim;
    } else {
        for (Index j = 0; j < dim; ++j) mean(j) = rng.uniform();
    }
    spacma::CmaDecomposition decomp(dim);  // B = I, d = 1, C^{-1/2} = I
    Eigen::MatrixXd ysel(dim, n_init / 2 + 1), ywsel(dim, n_init / 2 + 1);
    long long eigeneval = 0;
    int decompositions = 0;
    bool hybrid = true;  // §4.5

    int n = n_init;
    long long generation = 0;
    while (!ctx.exhausted()) {
        ++generation;
        const auto ung = static_cast<std::size_t>(n);
        const long long nfes_before = ctx.used();
        const int archive_size_start = archive.size(), archive_capacity_start = archive.capacity();
        sort_by_fitness(std::span(fit).first(ung), std::span(order).first(ung));  // step 1
        const int p_num = pbest_count(p_, n);
        const bool first_half = 2 * nfes_before <= plan_fes;  // B7: nfes <= max_fes / 2 at generation start
        int n_class2 = 0;

        for (std::size_t i = 0; i < ung; ++i) {
            // Step 2: slot r_i (F, CR and FCP), class draw q_i, CR_i, F_i.
            const int r = memory.draw_slot(rng);
            const double q = rng.uniform();
            cr_i[i] = sample_cr(rng, memory.mcr(r));
            f_i[i] = first_half ? std::min(1.0, f_lo_ + f_width_ * rng.uniform()) : sample_cauchy_unit(rng, memory.mf(r));
            // Step 3: class 1 (LSHADE-SPA) iff M_FCP[r_i] >= q_i.
            class1[i] = !hybrid || m_fcp[static_cast<std::size_t>(r)] >= q;
            // Step 4: indices, drawn for every individual.
            const auto dn = draw_donors(rng, static_cast<int>(i), n, archive.size(), order, p_num);
            const std::span<const double> x(pop.data() + i * d, d);
            const std::span<double> v(trial.data() + i * d, d);
            if (class1[i]) {
                // Step 5, class 1: current-to-pbest/1 with archive.
                const std::span<const double> xp(pop.data() + static_cast<std::size_t>(dn.pbest) * d, d);
                const std::span<const double> x1(pop.data() + static_cast<std::size_t>(dn.r1) * d, d);
                const std::span<const double> x2 = dn.r2 < n
                    ? std::span<const double>(pop.data() + static_cast<std::size_t>(dn.r2) * d, d)
                    : archive.row(dn.r2 - n);
                current_to_pbest(x, xp, x1, x2, f_i[i], v);
            } else {
                // Step 5, class 2: v = m + sigma B (d .* z), z ~ N(0, I).
                ++n_class2;
                for (Index j = 0; j < dim; ++j) z(j) = rng.normal();
                tmp.noalias() = decomp.bd * z;
                for (std::size_t j = 0; j < d; ++j) v[j] = mean(static_cast<Index>(j)) + sigma * tmp(static_cast<Index>(j));
            }
            repair_midpoint(v, x, lb, ub);           // step 6 (both classes)
            binomial_crossover(rng, cr_i[i], x, v);  // step 7 (both classes)
        }

        // Step 8: evaluate; a truncated generation ends the run at once (§2).
        if (ctx.evaluate_batch(std::span(trial).first(ung * d), std::span(ftrial).first(ung)) < ung) return;

        // Steps 9-11: strict successes, archive of the defeated parents (JADE
        // rule), then selection.
        for (std::size_t i = 0; i < ung; ++i) {
            success[i] = ftrial[i] < fit[i];
            if (success[i]) archive.append_unique(std::span(pop).subspan(i * d, d));
        }
        archive.shrink_random(rng, archive.capacity());
        succ.clear();
        double omega1 = 0, omega2 = 0;
        for (std::size_t i = 0; i < ung; ++i) {
            if (!success[i]) continue;
            const double delta = std::fabs(fit[i] - ftrial[i]);
            succ.delta.push_back(delta);
            succ.f.push_back(f_i[i]);
            succ.cr.push_back(cr_i[i]);
            (class1[i] ? omega1 : omega2) += delta;
            std::copy_n(trial.begin() + static_cast<std::ptrdiff_t>(i * d), d, pop.begin() + static_cast<std::ptrdiff_t>(i * d));
            fit[i] = ftrial[i];
        }

        // Step 12: memories; the FCP slot is the one M_F and M_CR wrote.
        const int slot = memory.update(succ.f, succ.cr, succ.delta);
        if (slot >= 0 && hybrid) {
            auto& m = m_fcp[static_cast<std::size_t>(slot)];
            m = spacma::fcp_update(m, omega1, omega2,
                                   fcp_rule_ == "paper" ? spacma::FcpRule::Paper : spacma::FcpRule::Reference,
                                   fcp_rate_, fcp_min_, fcp_max_);
        }

        // Step 13: LPSR; archive shrink; mu, weights and mu_eff follow N_g.
        const int n_new = lpsr_next_size(n, n_init, n_min_, plan_fes, ctx.used());
        if (n_new < n) {
            n = remove_worst(pop, fit, n, dim, n - n_new, WorstTie::HighestIndex);
            archive.shrink_random(rng, round_int(r_arc_ * n));
            cma.set_population(n);
            if (recompute_rates_) cma.set_rates(dim);
        }

        // Step 14: CMA-ES update from the mu best of the whole population.
        if (hybrid) {
            const long long nfes = ctx.used();
            sort_by_fitness(std::span(fit).first(static_cast<std::size_t>(n)), std::span(order).first(static_cast<std::size_t>(n)));
            const int mu = cma.mu;
            mean_old = mean;
            mean.setZero();
            for (int k = 0; k < mu; ++k) {
                const Eigen::Map<const Eigen::VectorXd> xk(pop.data() + static_cast<std::size_t>(order[static_cast<std::size_t>(k)]) * d, dim);
                mean += cma.weights[static_cast<std::size_t>(k)] * xk;                            // 14.2
                ysel.col(k) = (xk - mean_old) / sigma;                                             // 14.6
                ywsel.col(k) = cma.weights[static_cast<std::size_t>(k)] * ysel.col(k);
            }
            // 14.3-14.8: paths, h_sigma, C and sigma (the shared CMA-ES core).
            paths.update(cma, cma.mueff, mean_old, mean, ysel.leftCols(mu), ywsel.leftCols(mu), decomp.invsqrt, nfes, n);
            if (sigma_guard_ && !(std::isfinite(sigma) && sigma > 0)) hybrid = false;              // 6.5 item 3
            // 14.9: eigen-decomposition when nfes - eigeneval > N_g / (c1 + cmu) / D / 10.
            if (hybrid && static_cast<double>(nfes - eigeneval) > n / (cma.c1 + cma.cmu) / dim / 10) {
                eigeneval = nfes;
                if (decomp.update(paths.cov)) ++decompositions;
                else hybrid = false;  // 6.5 items 1-2: non-finite C or lambda_min <= 0
            }
        }

        if (trace_) {
            GenerationRecord g;
            g.generation = generation;
            g.nfes_before = nfes_before;
            g.size = static_cast<int>(ung);
            g.p_num = p_num;
            g.archive_size = archive_size_start;
            g.archive_capacity = archive_capacity_start;
            g.successes = static_cast<int>(succ.size());
            g.f.assign(f_i.begin(), f_i.begin() + static_cast<std::ptrdiff_t>(ung));
            g.cr.assign(cr_i.begin(), cr_i.begin() + static_cast<std::ptrdiff_t>(ung));
            g.mf = memory.mf();
            g.mcr = memory.mcr();
            g.mextra = m_fcp;
            g.archive_size_end = archive.size();
            g.archive_capacity_end = archive.capacity();
            g.size_end = n;
            g.class2 = n_class2;
            g.sigma = sigma;
            g.hybrid = hybrid;
            g.decompositions = decompositions;
            trace_->push_back(std::move(g));
        }
    }
}

MH_REGISTER_OPTIMIZER(LshadeSpacma)

}  // namespace mh
