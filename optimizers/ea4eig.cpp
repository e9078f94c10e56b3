// EA4eig: the cooperation model of CoBiDE, IDEbd, CMA-ES and jSO on one
// shared population, with the Eigen crossover. Spec:
// ../shared/specs/algorithms/EA4eig.md (section numbers below). The
// components' rules live in their own headers (cobide.hpp, idebd.hpp,
// cmaes_core.hpp, jso_rules.hpp, de_operators.hpp); this file holds the
// population, one generation of each component on it, the roulette and the
// size reduction.
#include "optimizers/ea4eig.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "optimizers/box.hpp"
#include "optimizers/cmaes_core.hpp"
#include "optimizers/cobide.hpp"
#include "optimizers/de_operators.hpp"
#include "optimizers/idebd.hpp"
#include "optimizers/jso_rules.hpp"
#include "optimizers/shade_common.hpp"

namespace mh {

namespace ea4eig {

int Roulette::choose(double u) const {
    long long total = 0;
    for (long long c : counts) total += c;
    long long cum = 0;
    int chosen = 0;
    for (long long c : counts) {
        cum += c;
        if (static_cast<double>(cum) / static_cast<double>(total) < u) ++chosen;
    }
    return std::min(chosen, kComponents - 1);
}

bool Roulette::reset_if_needed() {
    long long total = 0, lowest = counts[0];
    for (long long c : counts) {
        total += c;
        lowest = std::min(lowest, c);
    }
    if (!(static_cast<double>(lowest) / static_cast<double>(total) < delta)) return false;
    counts.fill(n0);
    return true;
}

double Roulette::probability(int component) const {
    long long total = 0;
    for (long long c : counts) total += c;
    return static_cast<double>(counts[static_cast<std::size_t>(component)]) / static_cast<double>(total);
}

}  // namespace ea4eig

namespace {

using Eigen::Index;

// One run: the shared population and every component's persistent state.
class Run {
public:
    Run(const Ea4eig::Settings& s, EvalContext& ctx, ea4eig::GenerationTrace* trace)
        : s_(s), ctx_(ctx), rng_(ctx.rng()), dim_(ctx.dim()), d_(static_cast<std::size_t>(dim_)), lb_(ctx.lower()),
          ub_(ctx.upper()), max_fes_(ctx.max_fes()), n_init_(ctx.population()), n_(n_init_),
          x_(rows(n_init_)), fit_(cols(n_init_)), f_(cols(n_init_)), cr_(cols(n_init_)), trial_(rows(n_init_)),
          ftrial_(cols(n_init_)), donor_(rows(n_init_)), sx_(rows(n_init_)), sfit_(cols(n_init_)),
          sf_(cols(n_init_)), scr_(cols(n_init_)), fj_(cols(n_init_)), crj_(cols(n_init_)), v_(d_), xt_(d_),
          mask_(d_), order_(cols(n_init_)), sorder_(cols(n_init_)), basis_(dim_, n_init_),
          ide_(idebd::Schedule::from(max_fes_, n_init_)), gt_(ide_.gt), roulette_(s.n0, s.delta),
          sigma0_(s.cma_sigma0_factor * (ub_[0] - lb_[0])), paths_(dim_, sigma0_), dec_(dim_), o_(rows(n_init_)),
          mean_old_(dim_), mean_(dim_), z_(dim_), tmp_(dim_), ysel_(dim_, n_init_ / 2 + 1), ywsel_(dim_, n_init_ / 2 + 1),
          memory_(jso::memory(s.jso_h, s.jso_sticky)),
          archive_(dim_, shade::round_int(s.jso_arc_rate * n_init_)), trace_(trace) {
        succ_.reserve(static_cast<std::size_t>(n_init_));
    }

    void run();

private:
    std::size_t rows(int n) const { return static_cast<std::size_t>(n) * d_; }
    static std::size_t cols(int n) { return static_cast<std::size_t>(n); }
    std::span<double> row(std::vector<double>& m, int i) { return {m.data() + static_cast<std::size_t>(i) * d_, d_}; }
    std::span<const double> crow(const std::vector<double>& m, int i) const {
        return {m.data() + static_cast<std::size_t>(i) * d_, d_};
    }
    std::size_t un() const { return static_cast<std::size_t>(n_); }

    // Stable sort of P by fitness (NaN last), with the CoBiDE F_i, CR_i.
    void sort_population();
    // The eigenbasis of the m = round(ps_eig N) best (5.0).
    void compute_basis();
    // Evaluates the n_ trials; false if the budget cut the batch (the run ends).
    bool evaluate_trials();

    int cobide();
    int ide();
    int cmaes(bool& stop);
    int jso();
    void reduce();

    const Ea4eig::Settings& s_;
    EvalContext& ctx_;
    Rng& rng_;
    int dim_;
    std::size_t d_;
    std::span<const double> lb_, ub_;
    long long max_fes_;
    int n_init_, n_;
    std::vector<double> x_, fit_, f_, cr_, trial_, ftrial_, donor_;
    std::vector<double> sx_, sfit_, sf_, scr_;  // sort scratch
    std::vector<double> fj_, crj_;              // jSO parameters of the generation
    std::vector<double> v_, xt_;
    std::vector<unsigned char> mask_;
    std::vector<int> order_, sorder_;
    de::EigenBasis basis_;
    bool eigen_ = false;
    // IDE
    idebd::Schedule ide_;
    long long g_ = 0, gt_ = 0, t_curr_ = 0, completed_ = 0;
    // Cooperation
    ea4eig::Roulette roulette_;
    // CMA-ES
    double sigma0_;
    cmaes::Weights w_;
    cmaes::Rates rates_;
    cmaes::Paths paths_;
    cmaes::Decomposition dec_;
    std::vector<double> o_;  // the previous CMA-ES samples, row kk
    Eigen::VectorXd mean_old_, mean_, z_, tmp_;
    Eigen::MatrixXd ysel_, ywsel_;
    long long eigeneval_ = 0;
    // jSO
    shade::SuccessMemory memory_;
    shade::Archive archive_;
    shade::Successes succ_;
    ea4eig::GenerationTrace* trace_;
    int outside_ = 0;
};

void Run::sort_population() {
    shade::sort_by_fitness(std::span(fit_).first(un()), std::span(order_).first(un()));
    for (std::size_t k = 0; k < un(); ++k) {
        const auto i = static_cast<std::size_t>(order_[k]);
        std::copy_n(x_.begin() + static_cast<std::ptrdiff_t>(i * d_), d_, sx_.begin() + static_cast<std::ptrdiff_t>(k * d_));
        sfit_[k] = fit_[i];
        sf_[k] = f_[i];
        scr_[k] = cr_[i];
    }
    std::copy_n(sx_.begin(), rows(n_), x_.begin());
    std::copy_n(sfit_.begin(), un(), fit_.begin());
    std::copy_n(sf_.begin(), un(), f_.begin());
    std::copy_n(scr_.begin(), un(), cr_.begin());
}

void Run::compute_basis() {
    shade::sort_by_fitness(std::span(fit_).first(un()), std::span(order_).first(un()));
    const int m = std::clamp(shade::round_int(s_.eig_fraction * n_), 2, n_);
    basis_.compute(std::span(x_).first(rows(n_)), std::span(order_).first(un()), m);
}

bool Run::evaluate_trials() {
    if (trace_) {
        outside_ = 0;
        for (int i = 0; i < n_; ++i) {
            const auto u = crow(trial_, i);
            for (std::size_t j = 0; j < d_; ++j)
                if (!(u[j] >= lb_[j] && u[j] <= ub_[j])) {
                    ++outside_;
                    break;
                }
        }
    }
    return ctx_.evaluate_batch(std::span(trial_).first(rows(n_)), std::span(ftrial_).first(un())) == un();
}

// 5.2: rand/1 with per-individual (F_i, CR_i), reflected mutant and trial.
int Run::cobide() {
    eigen_ = rng_.uniform() < s_.p_eig;
    if (eigen_) compute_basis();
    for (int i = 0; i < n_; ++i) {
        de::Picker pick(n_);
        pick.exclude(i);
        const int r1 = pick.pick(rng_), r2 = pick.pick(rng_), r3 = pick.pick(rng_);
        const auto x1 = crow(x_, r1), x2 = crow(x_, r2), x3 = crow(x_, r3);
        const double f = f_[static_cast<std::size_t>(i)];
        for (std::size_t j = 0; j < d_; ++j) v_[j] = x1[j] + f * (x2[j] - x3[j]);
        de::reflect(rng_, v_, lb_, ub_);
        de::draw_mask(rng_, cr_[static_cast<std::size_t>(i)], s_.force_jrand, mask_);
        const auto xi = crow(x_, i);
        const auto u = row(trial_, i);
        if (eigen_) {
            basis_.crossover(xi, v_, mask_, u);
        } else {
            for (std::size_t j = 0; j < d_; ++j) u[j] = mask_[j] ? v_[j] : xi[j];
        }
        de::reflect(rng_, u, lb_, ub_);
    }
    if (!evaluate_trials()) return -1;
    int successes = 0;
    for (std::size_t i = 0; i < un(); ++i) {
        const double fu = ftrial_[i], fx = fit_[i];
        successes += s_.success_ties ? (fu <= fx) : (fu < fx);
        if (fu <= fx) {
            std::copy_n(trial_.begin() + static_cast<std::ptrdiff_t>(i * d_), d_, x_.begin() + static_cast<std::ptrdiff_t>(i * d_));
            fit_[i] = fu;
        }
        if (!(fu <= fx) || (s_.cobide_regen_on_tie && fu == fx)) {
            const auto p = cobide::draw(rng_);
            f_[i] = p.f;
            cr_[i] = p.cr;
        }
    }
    return successes;
}

// 5.3: IDEbd on the ranked population.
int Run::ide() {
    sort_population();
    const long long g = s_.ide_counter_all ? completed_ : g_;
    const double ps = idebd::superior_fraction(g, ide_.g_max);
    const double pd = 0.1 * ps;
    const int n_s = idebd::superior_count(ps, n_);
    const bool stage2 = g > gt_;
    const auto rule = s_.ide_candidates ? idebd::BetterRule::Candidates : idebd::BetterRule::Code;
    for (int i = 0; i < n_; ++i) {
        de::Picker pick(n_);
        pick.exclude(i);
        int q[4];
        for (int& v : q) v = pick.pick(rng_);
        const int o = stage2 ? q[0] : i;
        const auto x3 = crow(x_, q[3]);
        for (std::size_t j = 0; j < d_; ++j) mask_[j] = rng_.uniform() < pd ? 1 : 0;
        for (std::size_t j = 0; j < d_; ++j) {
            const double w = rng_.uniform(lb_[j], ub_[j]);
            xt_[j] = mask_[j] ? w : x3[j];
        }
        const double fo = idebd::rank_f(rng_, o, n_, s_.ide_sd);
        const int b = idebd::better_slot(rng_, rule, i, o, q, n_s, n_);
        int base = o;
        if (stage2 && rng_.uniform() < s_.ide_current_base_prob) base = i;
        const auto xb = crow(x_, b), xo = crow(x_, o), xbase = crow(x_, base), x2 = crow(x_, q[2]);
        const auto v = row(donor_, i);
        for (std::size_t j = 0; j < d_; ++j) v[j] = xbase[j] + fo * (xb[j] - xo[j]) + fo * (x2[j] - xt_[j]);
    }
    eigen_ = rng_.uniform() < s_.p_eig;
    if (eigen_) {
        compute_basis();
        for (int i = 0; i < n_; ++i) {
            const double cr = s_.eig_cr_own ? idebd::rank_cr(rng_, i, n_, s_.ide_sd) : cr_[static_cast<std::size_t>(i)];
            de::draw_mask(rng_, cr, s_.force_jrand, mask_);
            const auto u = row(trial_, i);
            basis_.crossover(crow(x_, i), crow(donor_, i), mask_, u);
            de::reflect(rng_, u, lb_, ub_);
        }
    } else {
        for (int i = 0; i < n_; ++i) {
            const double cr = idebd::rank_cr(rng_, i, n_, s_.ide_sd);
            const std::size_t jrand = rng_.below(d_);
            const auto xi = crow(x_, i), v = crow(donor_, i);
            const auto u = row(trial_, i);
            for (std::size_t j = 0; j < d_; ++j) {
                u[j] = (rng_.uniform() <= cr || j == jrand) ? v[j] : xi[j];
                if (u[j] < lb_[j] || u[j] > ub_[j]) u[j] = rng_.uniform(lb_[j], ub_[j]);
            }
        }
    }
    if (!evaluate_trials()) return -1;
    int successes = 0;
    for (std::size_t i = 0; i < un(); ++i) successes += s_.success_ties ? (ftrial_[i] <= fit_[i]) : (ftrial_[i] < fit_[i]);
    if (g < gt_) {
        t_curr_ = successes <= 0 ? t_curr_ + 1 : 0;
        if (static_cast<double>(t_curr_) >= ide_.t) gt_ = g;
    }
    for (std::size_t i = 0; i < un(); ++i)
        if (ftrial_[i] <= fit_[i]) {
            std::copy_n(trial_.begin() + static_cast<std::ptrdiff_t>(i * d_), d_, x_.begin() + static_cast<std::ptrdiff_t>(i * d_));
            fit_[i] = ftrial_[i];
        }
    sort_population();
    ++g_;
    return successes;
}

// 5.4: one CMA-ES generation; its samples replace the current worst.
int Run::cmaes(bool& stop) {
    sort_population();
    const int mu = w_.mu;
    mean_old_.setZero();
    for (int k = 0; k < mu; ++k)
        mean_old_ += w_.w[static_cast<std::size_t>(k)] * Eigen::Map<const Eigen::VectorXd>(crow(x_, k).data(), dim_);
    for (int kk = 0; kk < n_; ++kk) {
        for (Index j = 0; j < dim_; ++j) z_(j) = rng_.normal();
        tmp_.noalias() = dec_.bd * z_;
        const auto sk = row(trial_, kk);
        const auto ok = crow(o_, kk);
        for (std::size_t j = 0; j < d_; ++j) {
            double v = mean_old_(static_cast<Index>(j)) + paths_.sigma * tmp_(static_cast<Index>(j));
            if (v < lb_[j]) v = (ok[j] + lb_[j]) / 2;
            else if (v > ub_[j]) v = (ok[j] + ub_[j]) / 2;
            sk[j] = v;
        }
    }
    if (!evaluate_trials()) return -1;
    int inserted = 0;
    for (std::size_t kk = 0; kk < un(); ++kk) {
        std::size_t worst = 0;
        for (std::size_t i = 1; i < un(); ++i)
            if (shade::fitness_less(fit_[worst], fit_[i])) worst = i;
        const double fs = ftrial_[kk];
        if (s_.cma_replace_ties ? !shade::fitness_less(fit_[worst], fs) && !std::isnan(fs) : shade::fitness_less(fs, fit_[worst])) {
            std::copy_n(trial_.begin() + static_cast<std::ptrdiff_t>(kk * d_), d_, x_.begin() + static_cast<std::ptrdiff_t>(worst * d_));
            fit_[worst] = fs;
            ++inserted;
        }
    }
    shade::sort_by_fitness(std::span(ftrial_).first(un()), std::span(sorder_).first(un()));
    mean_.setZero();
    for (int k = 0; k < mu; ++k) {
        const Eigen::Map<const Eigen::VectorXd> sk(crow(trial_, sorder_[static_cast<std::size_t>(k)]).data(), dim_);
        mean_ += w_.w[static_cast<std::size_t>(k)] * sk;
        ysel_.col(k) = (sk - mean_old_) / paths_.sigma;
        ywsel_.col(k) = w_.w[static_cast<std::size_t>(k)] * ysel_.col(k);
    }
    std::copy_n(trial_.begin(), rows(n_), o_.begin());
    const long long fes = ctx_.used();
    paths_.update(rates_, w_.mueff, mean_old_, mean_, ysel_.leftCols(mu), ywsel_.leftCols(mu), dec_.invsqrt, fes, n_);
    if (!(paths_.sigma <= 1e300 && paths_.sigma >= 1e-300)) paths_.sigma = sigma0_;  // also NaN
    bool decomposed = true;
    if (rates_.decomposition_due(fes, eigeneval_, n_, dim_)) {
        eigeneval_ = fes;
        decomposed = dec_.update(paths_.cov);
    }
    stop = ftrial_[static_cast<std::size_t>(sorder_[0])] <= s_.cma_stop_fitness || !decomposed ||
           dec_.d.maxCoeff() > s_.cma_max_axis_ratio * dec_.d.minCoeff();
    if (stop && s_.cma_stop_reset) {
        paths_.reset(sigma0_);
        dec_.reset();
        eigeneval_ = fes;
    }
    return inserted;
}

// 5.5: current-to-pbest-w/1 with archive and jSO's schedules.
int Run::jso() {
    const long long fes = ctx_.used();
    const int p = jso::pbest_count(s_.jso_p_max, s_.jso_p_min, fes, max_fes_, n_);
    shade::sort_by_fitness(std::span(fit_).first(un()), std::span(order_).first(un()));
    eigen_ = rng_.uniform() < s_.p_eig;
    if (eigen_) compute_basis();  // the same stable order
    for (int i = 0; i < n_; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        const int r = memory_.draw_slot(rng_);
        const double m_cr = memory_.mcr(r);
        double cr = 0;
        if (!(s_.jso_sticky && m_cr == shade::kTerminal)) {
            cr = m_cr + s_.jso_cr_sd * rng_.normal();
            cr = cr < 0 ? 0.0 : (cr > 1 ? 1.0 : cr);
        }
        cr = jso::cr_floor(cr, fes, max_fes_);
        const double f = jso::f_cap(shade::sample_cauchy_unit(rng_, memory_.mf(r), 0.1), fes, max_fes_);
        fj_[ui] = f;
        crj_[ui] = cr;
        const int pb = order_[rng_.below(static_cast<std::size_t>(p))];
        de::Picker pick1(n_);
        pick1.exclude(i);
        const int r1 = pick1.pick(rng_);
        de::Picker pick2(n_ + archive_.size());
        pick2.exclude(i);
        pick2.exclude(r1);
        const int r2 = pick2.pick(rng_);
        const double fw = jso::f_weighted(f, fes, max_fes_);
        const auto xi = crow(x_, i), xp = crow(x_, pb), x1 = crow(x_, r1);
        const auto x2 = r2 < n_ ? crow(x_, r2) : archive_.row(r2 - n_);
        for (std::size_t j = 0; j < d_; ++j) v_[j] = xi[j] + fw * (xp[j] - xi[j]) + s_.jso_diff_sign * f * (x1[j] - x2[j]);
        const auto u = row(trial_, i);
        if (eigen_) {
            de::draw_mask(rng_, s_.eig_cr_own ? cr : cr_[ui], s_.force_jrand, mask_);
            basis_.crossover(xi, v_, mask_, u);
            if (s_.jso_eig_repair) de::reflect(rng_, u, lb_, ub_);
        } else {
            de::draw_mask(rng_, cr, s_.force_jrand, mask_);
            for (std::size_t j = 0; j < d_; ++j) u[j] = mask_[j] ? v_[j] : xi[j];
            de::reflect(rng_, u, lb_, ub_);
        }
    }
    if (!evaluate_trials()) return -1;
    succ_.clear();
    for (std::size_t i = 0; i < un(); ++i) {
        const double fu = ftrial_[i], fx = fit_[i];
        if (fu < fx) {
            archive_.insert_lshade(rng_, crow(x_, static_cast<int>(i)));
            succ_.delta.push_back(fx - fu);
            succ_.f.push_back(fj_[i]);
            succ_.cr.push_back(crj_[i]);
        }
        if (fu <= fx) {
            std::copy_n(trial_.begin() + static_cast<std::ptrdiff_t>(i * d_), d_, x_.begin() + static_cast<std::ptrdiff_t>(i * d_));
            fit_[i] = fu;
        }
    }
    memory_.update(succ_.f, succ_.cr, succ_.delta);
    return static_cast<int>(succ_.size());
}

// 5.6: linear size reduction after a completed generation.
void Run::reduce() {
    const int plan = shade::lpsr_planned_size(n_init_, s_.n_min, max_fes_, ctx_.used());
    if (n_ <= plan) return;
    sort_population();
    n_ = std::min(n_, std::max(plan, s_.n_min));
    archive_.shrink_remove_random(rng_, shade::round_int(s_.jso_arc_rate * n_));
    w_.set(static_cast<double>(n_ / 2));
}

void Run::run() {
    // §4.
    sample_box(rng_, lb_, ub_, std::span(x_));
    if (ctx_.evaluate_batch(x_, fit_) < un()) return;
    for (std::size_t i = 0; i < un(); ++i) {
        const auto p = cobide::draw(rng_);
        f_[i] = p.f;
        cr_[i] = p.cr;
    }
    std::copy(x_.begin(), x_.end(), o_.begin());
    w_.set(n_init_ / 2.0);
    rates_ = cmaes::Rates::from(dim_, w_.mueff);
    archive_.shrink_truncate(shade::round_int(s_.jso_arc_rate * n_init_));  // empty: sets A_max

    long long generation = 0;
    while (!ctx_.exhausted()) {
        if (s_.target_error > 0 && !(ctx_.best_error() >= s_.target_error)) return;
        ++generation;
        const long long fes_before = ctx_.used();
        const int size = n_;
        const auto counts_before = roulette_.counts;
        const int c = roulette_.choose(rng_.uniform());
        const bool reset = roulette_.reset_if_needed();
        bool stop = false;
        int successes = 0;
        switch (c) {
            case 0: successes = cobide(); break;
            case 1: successes = ide(); break;
            case 2: successes = cmaes(stop); eigen_ = false; break;
            default: successes = jso(); break;
        }
        if (successes < 0) return;  // the budget ended inside the generation
        roulette_.add(c, successes);
        const bool end = stop && !s_.cma_stop_reset;
        if (!end) reduce();
        ++completed_;
        if (trace_) {
            ea4eig::GenerationRecord r;
            r.generation = generation;
            r.fes_before = fes_before;
            r.size = size;
            r.component = c;
            r.counts_before = counts_before;
            r.reset = reset;
            r.eigen = eigen_;
            r.successes = successes;
            r.outside = outside_;
            r.size_end = n_;
            r.archive_size_end = archive_.size();
            r.archive_capacity_end = archive_.capacity();
            r.mf = memory_.mf();
            r.mcr = memory_.mcr();
            r.ide_g = g_;
            r.ide_gt = gt_;
            r.sigma = paths_.sigma;
            r.cma_mu = w_.mu;
            r.cma_mueff = w_.mueff;
            r.cma_stop = stop;
            trace_->push_back(std::move(r));
        }
        if (end) return;  // 5.1 step 5: MATLAB's break ends the whole run
    }
}

}  // namespace

AlgorithmInfo Ea4eig::info() {
    AlgorithmInfo i;
    i.name = "EA4eig";
    i.description =
        "Cooperative model of CoBiDE, IDEbd, CMA-ES and jSO on one population (roulette over success counts) with "
        "the Eigen crossover, linear population size reduction";
    i.reference =
        "P. Bujok, P. Kolenovsky, Eigen Crossover in Cooperative Model of Evolutionary Algorithms Applied to CEC 2022 "
        "Single Objective Numerical Optimisation, IEEE CEC 2022, doi:10.1109/CEC55065.2022.9870433; follows the "
        "authors' submitted MATLAB code Run_EA4eig.m (CEC 2022 entry EA4eigN100_10)";
    i.params = {
        ParamSpec::integer("n_min", 10, 5, 100000, "final population size N_min of the linear size reduction"),
        ParamSpec::integer("n0", 2, 1, 1000000, "initial (and reset) success count of every component"),
        ParamSpec::real("delta", 0.05, 0, 1, "reset threshold on the smallest selection probability (1/(5h))"),
        ParamSpec::real("p_eig", 0.4, 0, 1,
                        "probability that a CoBiDE / IDE / jSO generation uses the Eigen crossover"),
        ParamSpec::real("eig_fraction", 0.5, 1e-9, 1,
                        "fraction of the best individuals whose covariance gives the eigenbasis (m = round(f N), "
                        "at least 2)"),
        ParamSpec::real("target_error", 0, 0, 1e300,
                        "E3: stop when the best error falls below this (0 = off; the code uses 1e-8)"),
        ParamSpec::boolean("jso_eig_repair", false,
                           "E1: false = the code: jSO Eigen trials are evaluated unrepaired, possibly outside the "
                           "box; true = reflect them like every other trial"),
        ParamSpec::choice("cma_stop_action", "end_run", {"end_run", "reset"},
                          "E2: when the CMA-ES stop test fires: end the whole run (code) or reinitialise the "
                          "CMA-ES state and continue"),
        ParamSpec::real("ide_sd", 0.1, 0, 10, "E4: standard deviation of the noise on IDE's rank F and CR"),
        ParamSpec::real("ide_current_base_prob", 0.5, 0, 1,
                        "E5: stage-2 probability of using the target as IDE's base vector (paper: 0)"),
        ParamSpec::choice("ide_better_rule", "code", {"code", "candidates"},
                          "E6: IDE 'better' vector: code = slot below(K) when o and r1 are inferior; candidates = "
                          "a member of the candidate list whenever o is inferior (paper)"),
        ParamSpec::choice("ide_counter", "ide_only", {"ide_only", "all"},
                          "E7: IDE's generation counter g counts IDE generations (code) or all generations"),
        ParamSpec::real("jso_cr_sd", 0.316227766016838, 0, 10,
                        "E8: standard deviation of jSO's CR draw (code sqrt(0.1); jSO 0.1)"),
        ParamSpec::choice("eig_cr_source", "cobide", {"cobide", "own"},
                          "E9: CR of the Eigen crossover in IDE and jSO: CoBiDE's CR_i (code) or the component's own"),
        ParamSpec::choice("jso_terminal_rule", "average", {"average", "sticky"},
                          "E10: jSO's terminal CR: averaged with the old value (code) or L-SHADE's sticky value"),
        ParamSpec::choice("crossover_rule", "fallback", {"fallback", "jrand"},
                          "E11: CoBiDE / IDE-Eigen / jSO mask: one random coordinate only if none (code) or the "
                          "classical forced jrand"),
        ParamSpec::integer("jso_diff_sign", 1, -1, 1, "E12: sign of jSO's difference term (+1 code, -1 paper)"),
        ParamSpec::boolean("success_ties", true,
                           "E13: CoBiDE and IDE count ties as successes for the roulette (code); false = strict"),
        ParamSpec::boolean("cma_replace_ties", false,
                           "E14: a CMA-ES sample also replaces an equally bad worst individual (paper)"),
        ParamSpec::boolean("cobide_regen_on_tie", false,
                           "E15: CoBiDE re-draws F_i, CR_i also after a tie (paper)"),
        ParamSpec::real("cma_stop_fitness", 1e-6, -1e300, 1e300, "CMA-ES stop test: best sample's raw f"),
        ParamSpec::real("cma_max_axis_ratio", 1e7, 1, 1e300, "CMA-ES stop test: max d / min d"),
        ParamSpec::real("cma_sigma0_factor", 0.5, 1e-12, 1e6,
                        "E21: sigma0 = factor x the width of coordinate 0 of the box"),
        ParamSpec::integer("jso_h", 5, 2, 100000, "jSO memory size H (slot H-1 fixed at 0.9 / 0.9)"),
        ParamSpec::real("jso_arc_rate", 2.6, 0, 1000, "jSO archive capacity factor: A_max = round(r N_g)"),
        ParamSpec::real("jso_p_max", 0.25, 0, 1, "jSO p-best fraction at the start"),
        ParamSpec::real("jso_p_min", 0.125, 0, 1, "jSO p-best fraction at the end"),
    };
    i.min_population = 5;
    i.may_evaluate_outside_bounds = true;
    i.budget_note =
        "ends early when the CMA-ES stop test fires (best sample f <= cma_stop_fitness, axis ratio > "
        "cma_max_axis_ratio or a non-positive eigenvalue; cma_stop_action = end_run, the code) or when "
        "target_error > 0 is reached";
    return i;
}

Ea4eig::Ea4eig(const Params& p)
    : s_{.n_min = static_cast<int>(p.integer("n_min")),
         .n0 = p.integer("n0"),
         .delta = p.real("delta"),
         .p_eig = p.real("p_eig"),
         .eig_fraction = p.real("eig_fraction"),
         .target_error = p.real("target_error"),
         .jso_eig_repair = p.boolean("jso_eig_repair"),
         .cma_stop_reset = p.choice("cma_stop_action") == "reset",
         .ide_candidates = p.choice("ide_better_rule") == "candidates",
         .ide_counter_all = p.choice("ide_counter") == "all",
         .eig_cr_own = p.choice("eig_cr_source") == "own",
         .jso_sticky = p.choice("jso_terminal_rule") == "sticky",
         .force_jrand = p.choice("crossover_rule") == "jrand",
         .success_ties = p.boolean("success_ties"),
         .cma_replace_ties = p.boolean("cma_replace_ties"),
         .cobide_regen_on_tie = p.boolean("cobide_regen_on_tie"),
         .ide_sd = p.real("ide_sd"),
         .ide_current_base_prob = p.real("ide_current_base_prob"),
         .jso_cr_sd = p.real("jso_cr_sd"),
         .jso_diff_sign = static_cast<double>(p.integer("jso_diff_sign")),
         .cma_stop_fitness = p.real("cma_stop_fitness"),
         .cma_max_axis_ratio = p.real("cma_max_axis_ratio"),
         .cma_sigma0_factor = p.real("cma_sigma0_factor"),
         .jso_h = static_cast<int>(p.integer("jso_h")),
         .jso_arc_rate = p.real("jso_arc_rate"),
         .jso_p_max = p.real("jso_p_max"),
         .jso_p_min = p.real("jso_p_min")} {
    if (s_.jso_diff_sign == 0)
        throw std::invalid_argument("EA4eig: parameter 'jso_diff_sign' must be +1 or -1 (got 0)");
    if (s_.jso_p_min > s_.jso_p_max)
        throw std::invalid_argument(fmt::format("EA4eig: parameter 'jso_p_min' = {} exceeds 'jso_p_max' = {}",
                                                s_.jso_p_min, s_.jso_p_max));
}

void Ea4eig::minimise(EvalContext& ctx) {
    if (ctx.population() < 5)
        throw std::invalid_argument(fmt::format("EA4eig: population {} is below 5", ctx.population()));
    Run(s_, ctx, trace_).run();
}

MH_REGISTER_OPTIMIZER(Ea4eig)

}  // namespace mh
