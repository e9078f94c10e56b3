// LSHADE_cnEpSin: L-SHADE with an ensemble of sinusoidal F schedules (chosen
// by success in the first half of the budget) and a covariance-matrix
// crossover in the eigenbasis of the neighbourhood of the best.
// Spec: ../shared/specs/algorithms/LSHADE_cnEpSin.md (section numbers below).
// Default behaviour: the authors' MATLAB code; section-7 alternatives are
// parameters.
//
// Evaluating outside the box: the rotated crossover (step 8) mixes parent and
// mutant in eigen-coordinates and rotates back; the result may leave the box
// and the reference evaluates it unrepaired (0.5-3 % of trials in 10-D). We
// follow it by default, so AlgorithmInfo::may_evaluate_outside_bounds is true;
// repair_rotated_trials = true applies the midpoint repair to those trials and
// then every evaluated point is inside.
#include "optimizers/lshade_cnepsin.hpp"
#include "optimizers/box.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

namespace mh {

using namespace shade;

AlgorithmInfo LshadeCnEpSin::info() {
    AlgorithmInfo i;
    i.name = "LSHADE_cnEpSin";
    i.description =
        "L-SHADE with success-chosen sinusoidal F schedules and covariance-matrix crossover in the Euclidean "
        "neighbourhood of the best (rotated trials may leave the box, as in the reference)";
    i.reference =
        "N. H. Awad, M. Z. Ali, P. N. Suganthan, Ensemble sinusoidal differential covariance matrix adaptation "
        "with Euclidean neighborhood for solving CEC2017 benchmark problems, IEEE CEC 2017, pp. 372-379, "
        "doi:10.1109/CEC.2017.7969336; follows the authors' MATLAB code LSHADE_cnEpSin.m";
    i.params = {
        population_rule_param(),
        ParamSpec::integer("n_min", 4, 4, 100000, "final population size N_min"),
        ParamSpec::integer("memory_size", 5, 1, 100000, "memory size H (F, CR and freq)"),
        ParamSpec::real("arc_rate", 1.4, 0, 1000, "archive-size factor r_arc"),
        ParamSpec::real("p_best_rate", 0.11, 0, 1, "p-best fraction p: pool size max(2, round(p N_g))"),
        ParamSpec::real("pb", 0.4, 0, 1, "probability per generation of the covariance-matrix crossover"),
        ParamSpec::real("ps", 0.5, 0, 1, "neighbourhood fraction: SEL = round(ps N_g) nearest to the best (at least 2)"),
        ParamSpec::real("freq0", 0.5, 0, 10, "frequency of configuration 1 and initial M_freq"),
        ParamSpec::integer("learning_period", 20, 1, 100000, "LP: generations of random configuration choice and "
                                                             "window of the success rates"),
        ParamSpec::real("cond_max", 1e20, 1, 1e300, "largest eigenvalue ratio of the neighbourhood covariance"),
        ParamSpec::boolean("repair_rotated_trials", false,
                           "A6: midpoint-repair the trials of the rotated crossover (false = reference: evaluate "
                           "them as they are, possibly outside the box)"),
        ParamSpec::integer("gmax", 0, 0, 1000000000,
                           "A1: generation horizon G_max of the sinusoids; 0 = simulate the LPSR schedule (spec; "
                           "planned for schedule_max_fes); > 0 = this fixed value (e.g. 2163 hard-coded for D = 10 "
                           "in the reference, 100 = the seed's 'iterations' in the section 8 variant)"),
        schedule_budget_param(),
        ParamSpec::choice("config_choice", "max", {"max", "roulette"},
                          "A2: after the learning period take the configuration with the larger success rate "
                          "(reference) or draw it with probability p1 (SaDE-style roulette)"),
        archive_start_rounding_param(),
    };
    i.min_population = 4;
    i.may_evaluate_outside_bounds = true;  // see the file comment
    return i;
}

LshadeCnEpSin::LshadeCnEpSin(const Params& p)
    : init_population_(p.choice("init_population")),
      n_min_(static_cast<int>(p.integer("n_min"))),
      h_(static_cast<int>(p.integer("memory_size"))),
      lp_(static_cast<int>(p.integer("learning_period"))),
      gmax_(p.integer("gmax")),
      schedule_max_fes_(p.integer("schedule_max_fes")),
      r_arc_(p.real("arc_rate")),
      p_(p.real("p_best_rate")),
      pb_(p.real("pb")),
      ps_(p.real("ps")),
      freq0_(p.real("freq0")),
      cond_max_(p.real("cond_max")),
      repair_rotated_(p.boolean("repair_rotated_trials")),
      config_choice_(p.choice("config_choice")),
      archive_start_rounding_(p.choice("archive_start_rounding")) {}

long long LshadeCnEpSin::horizon(int n_init, long long max_fes) const {
    if (gmax_ > 0) return gmax_;
    return std::max<long long>(1, lpsr_generation_count(n_init, n_min_, schedule_budget(schedule_max_fes_, max_fes)));
}

void LshadeCnEpSin::minimise(EvalContext& ctx) {
    const int dim = ctx.dim();
    const auto d = static_cast<std::size_t>(dim);
    const auto lb = ctx.lower();
    const auto ub = ctx.upper();
    Rng& rng = ctx.rng();
    // The budget the LPSR plan and the half-budget switch are scheduled for:
    // the run's (spec) or schedule_max_fes (§8 variant); the run itself stops
    // at ctx.max_fes().
    const long long plan_fes = schedule_budget(schedule_max_fes_, ctx.max_fes());

    const int n_init = checked_initial_population("LSHADE_cnEpSin", init_population_, ctx.population(), dim, n_min_);
    const auto un = static_cast<std::size_t>(n_init);
    const long long g_max = horizon(n_init, ctx.max_fes());  // §3: computed before the run

    std::vector<double> pop(un * d), fit(un), trial(un * d), ftrial(un), f_i(un), cr_i(un), freq_i(un), dist(un);
    std::vector<unsigned char> mask(un * d);
    std::vector<int> order(un), near(un);
    std::vector<char> success(un);
    Successes succ;
    succ.reserve(un);
    // Linear algebra of the rotated crossover, sized once.
    Eigen::MatrixXd cov(dim, dim), xr(dim, n_init), vr(dim, n_init);
    Eigen::VectorXd mean(dim), diff(dim);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dim);

    // §4.1-2.
    sample_box(rng, lb, ub, pop);
    if (ctx.evaluate_batch(pop, fit) < un) return;

    // §4.3-6.
    SuccessMemory memory(h_, 0.5, 0.5, TerminalRule::Sticky);
    std::vector<double> m_freq(static_cast<std::size_t>(h_), freq0_);
    const int a_max0 = archive_start_capacity(archive_start_rounding_, r_arc_, n_init);
    Archive archive(dim, a_max0 + n_init);
    archive.shrink_random(rng, a_max0);  // empty: sets the capacity, no draws
    // Success counts (ns1, nf1, ns2, nf2) of the last LP first-half generations.
    struct Counts { double ns1, nf1, ns2, nf2; };
    std::vector<Counts> history(static_cast<std::size_t>(lp_));
    long long history_entries = 0;
    int n = n_init;
    long long g = 0;

    while (!ctx.exhausted()) {
        ++g;  // step 1
        const auto ung = static_cast<std::size_t>(n);
        const long long nfes_before = ctx.used();
        const int archive_size_start = archive.size(), archive_capacity_start = archive.capacity();
        sort_by_fitness(std::span(fit).first(ung), std::span(order).first(ung));
        const int p_num = pbest_count(p_, n);

        // Step 2: per-individual parameters; one memory slot for F, CR, freq.
        for (std::size_t i = 0; i < ung; ++i) {
            const int r = memory.draw_slot(rng);
            cr_i[i] = sample_cr(rng, memory.mcr(r));
            f_i[i] = sample_cauchy_unit(rng, memory.mf(r));
            freq_i[i] = sample_cauchy_unit(rng, m_freq[static_cast<std::size_t>(r)]);
        }

        // Step 3: sinusoidal F in the first half (nfes <= max_fes / 2).
        int config = 0;
        if (2 * nfes_before <= plan_fes) {
            if (g <= lp_) {
                config = rng.uniform() < 0.5 ? 1 : 2;
            } else {
                Counts s{0, 0, 0, 0};
                for (const auto& c : history) {  // exactly the last LP generations
                    s.ns1 += c.ns1; s.nf1 += c.nf1; s.ns2 += c.ns2; s.nf2 += c.nf2;
                }
                const double p1 = cnepsin::config1_probability(s.ns1, s.nf1, s.ns2, s.nf2);
                config = config_choice_ == "roulette" ? (rng.uniform() < p1 ? 1 : 2)
                                                      : cnepsin::choose_config_deterministic(p1);
            }
            for (std::size_t i = 0; i < ung; ++i)
                f_i[i] = config == 1 ? cnepsin::sinusoid_f_config1(g, g_max, freq0_)
                                     : cnepsin::sinusoid_f_config2(g, g_max, freq_i[i]);
        }

        // Steps 4-7: donors, mutant (all coordinates), midpoint repair of the
        // mutant, crossover mask.
        for (std::size_t i = 0; i < ung; ++i) {
            const auto dn = draw_donors(rng, static_cast<int>(i), n, archive.size(), order, p_num);
            const std::span<const double> x(pop.data() + i * d, d);
            const std::span<const double> xp(pop.data() + static_cast<std::size_t>(dn.pbest) * d, d);
            const std::span<const double> x1(pop.data() + static_cast<std::size_t>(dn.r1) * d, d);
            const std::span<const double> x2 = dn.r2 < n
                ? std::span<const double>(pop.data() + static_cast<std::size_t>(dn.r2) * d, d)
                : archive.row(dn.r2 - n);
            const std::span<double> v(trial.data() + i * d, d);
            current_to_pbest(x, xp, x1, x2, f_i[i], v);
            repair_midpoint(v, x, lb, ub);
            draw_crossover_mask(rng, cr_i[i], std::span(mask).subspan(i * d, d));
        }

        // Step 8: one coin per generation for the covariance-matrix crossover.
        bool rotated = rng.uniform() < pb_;
        if (rotated) {
            // 8.1-8.2: the SEL individuals nearest (Euclidean) to the best.
            const double* b = pop.data() + static_cast<std::size_t>(order[0]) * d;
            for (std::size_t i = 0; i < ung; ++i) {
                double s = 0;
                for (std::size_t j = 0; j < d; ++j) s += (pop[i * d + j] - b[j]) * (pop[i * d + j] - b[j]);
                dist[i] = std::sqrt(s);
            }
            std::iota(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(ung), 0);
            std::sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(ung), [&](int a, int c) {
                const double da = dist[static_cast<std::size_t>(a)], dc = dist[static_cast<std::size_t>(c)];
                return fitness_less(da, dc) || (!fitness_less(dc, da) && a < c);  // stable
            });
            // SEL = round(ps N_g) (§3), kept in [2, N_g] so the covariance exists.
            const int sel = std::clamp(round_int(ps_ * n), 2, n);
            // 8.3: mean and covariance (divisor SEL - 1), exactly symmetric.
            mean.setZero();
            for (int s = 0; s < sel; ++s)
                mean += Eigen::Map<const Eigen::VectorXd>(pop.data() + static_cast<std::size_t>(near[static_cast<std::size_t>(s)]) * d, dim);
            mean /= sel;
            cov.setZero();
            for (int s = 0; s < sel; ++s) {
                const Eigen::Map<const Eigen::VectorXd> xs(pop.data() + static_cast<std::size_t>(near[static_cast<std::size_t>(s)]) * d, dim);
                diff = xs - mean;
                cov.noalias() += diff * diff.transpose();
            }
            cov /= (sel - 1);
            cov.triangularView<Eigen::StrictlyLower>() = cov.transpose();
            // 8.4: eigenbasis; lift the spectrum if the condition exceeds
            // cond_max (this also lifts negative round-off eigenvalues).
            // Guard (ours): a non-finite covariance or a failed decomposition
            // falls back to the ordinary crossover for this generation.
            rotated = cov.allFinite();
            if (rotated) {
                eig.compute(cov);
                const double lmin = eig.eigenvalues()(0), lmax = eig.eigenvalues()(dim - 1);
                if (eig.info() == Eigen::Success && lmax > cond_max_ * lmin) {
                    cov.diagonal().array() += lmax / cond_max_ - lmin;
                    eig.compute(cov);
                }
                rotated = eig.info() == Eigen::Success && eig.eigenvectors().allFinite();
            }
            if (rotated) {
                // 8.5: x' = R^T x, v' = R^T v, mix with the mask, u = R u'.
                const auto& rot = eig.eigenvectors();
                const Eigen::Map<const Eigen::MatrixXd> xm(pop.data(), dim, n);
                Eigen::Map<Eigen::MatrixXd> vm(trial.data(), dim, n);
                xr.leftCols(n).noalias() = rot.transpose() * xm;
                vr.leftCols(n).noalias() = rot.transpose() * vm;
                for (std::size_t i = 0; i < ung; ++i)
                    for (std::size_t j = 0; j < d; ++j)
                        if (!mask[i * d + j])
                            vr(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) =
                                xr(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i));
                vm.noalias() = rot * vr.leftCols(n);
                // 8.6: no repair in the reference; optional midpoint repair.
                if (repair_rotated_)
                    for (std::size_t i = 0; i < ung; ++i)
                        repair_midpoint(std::span(trial).subspan(i * d, d), std::span(pop).subspan(i * d, d), lb, ub);
            }
        }
        if (!rotated)  // ordinary binomial crossover with the same mask
            for (std::size_t i = 0; i < ung * d; ++i)
                if (!mask[i]) trial[i] = pop[i];

        // Step 9: evaluate; a truncated generation ends the run at once (§2).
        if (ctx.evaluate_batch(std::span(trial).first(ung * d), std::span(ftrial).first(ung)) < ung) return;

        // Step 10: strict successes; configuration history (first half only).
        int n_s = 0;
        for (std::size_t i = 0; i < ung; ++i) {
            success[i] = ftrial[i] < fit[i];
            n_s += success[i];
        }
        if (config != 0) {
            const double ns = n_s, nf = n - n_s;
            history[static_cast<std::size_t>(history_entries % lp_)] =
                config == 1 ? Counts{ns, nf, 1, 1} : Counts{1, 1, ns, nf};  // placeholder 1/1 for the other
            ++history_entries;
        }

        // Step 11: archive the defeated parents (JADE rule, §6.3), then replace.
        succ.clear();
        for (std::size_t i = 0; i < ung; ++i)
            if (success[i]) archive.append_unique(std::span(pop).subspan(i * d, d));
        archive.shrink_random(rng, archive.capacity());
        for (std::size_t i = 0; i < ung; ++i) {
            if (!success[i]) continue;
            succ.delta.push_back(std::fabs(fit[i] - ftrial[i]));
            succ.f.push_back(f_i[i]);  // the F used (sinusoidal in the first half, A5)
            succ.cr.push_back(cr_i[i]);
            succ.extra.push_back(freq_i[i]);  // the sampled freq, whatever the configuration (A4)
            std::copy_n(trial.begin() + static_cast<std::ptrdiff_t>(i * d), d, pop.begin() + static_cast<std::ptrdiff_t>(i * d));
            fit[i] = ftrial[i];
        }

        // Step 12: memories (§6.4), sticky terminal values for CR and freq.
        const int slot = memory.update(succ.f, succ.cr, succ.delta);
        if (slot >= 0) {
            auto& mq = m_freq[static_cast<std::size_t>(slot)];
            mq = updated_slot_with_terminal(mq, succ.extra, succ.delta, TerminalRule::Sticky);
        }

        // Step 13: LPSR (worst removed one by one, highest index among equal
        // worst), then A_max = round(r_arc N_g) and a random-subset shrink.
        const int n_new = lpsr_next_size(n, n_init, n_min_, plan_fes, ctx.used());
        if (n_new < n) {
            n = remove_worst(pop, fit, n, dim, n - n_new, WorstTie::HighestIndex);
            archive.shrink_random(rng, round_int(r_arc_ * n));
        }

        if (trace_) {
            GenerationRecord r;
            r.generation = g;
            r.nfes_before = nfes_before;
            r.size = static_cast<int>(ung);
            r.p_num = p_num;
            r.archive_size = archive_size_start;
            r.archive_capacity = archive_capacity_start;
            r.successes = n_s;
            r.f.assign(f_i.begin(), f_i.begin() + static_cast<std::ptrdiff_t>(ung));
            r.cr.assign(cr_i.begin(), cr_i.begin() + static_cast<std::ptrdiff_t>(ung));
            r.mf = memory.mf();
            r.mcr = memory.mcr();
            r.mextra = m_freq;
            r.archive_size_end = archive.size();
            r.archive_capacity_end = archive.capacity();
            r.size_end = n;
            r.config = config;
            r.rotated = rotated;
            for (std::size_t i = 0; i < ung; ++i)
                for (std::size_t j = 0; j < d; ++j)
                    if (!(trial[i * d + j] >= lb[j] && trial[i * d + j] <= ub[j])) {
                        ++r.outside;
                        break;
                    }
            trace_->push_back(std::move(r));
        }
    }
}

MH_REGISTER_OPTIMIZER(LshadeCnEpSin)

}  // namespace mh
