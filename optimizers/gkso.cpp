// GKSO, the Genghis Khan Shark Optimizer, as specified in
// ../shared/specs/algorithms/GKSO.md (sections cited as §). The authors'
// MATLAB release was not available; the spec follows its Julia port
// (abcdvvvv/MetaheuristicsAlgorithms.jl, src/algo/GKSO.jl), which keeps the
// MATLAB structure: four stages per iteration, each an immediate strict greedy
// replacement in index order, with x_best frozen until the end of the
// iteration.
#include "optimizers/gkso.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optimizers/box.hpp"
#include "optimizers/optimizer.hpp"

namespace mh::gkso {

Schedule schedule(long long it, long long t_max, double h_prev, const Settings& s) {
    Schedule r{};
    const double tau = static_cast<double>(it) / static_cast<double>(t_max);
    r.h = 1.0 - 2.0 * std::pow(h_prev, 4);  // updated before use: h_1 = 0.9998
    const double q = std::pow(tau, 0.25);
    const double c = std::pow(tau, 3);
    r.p = s.p_development ? 2.0 * ((1.0 - q) + std::abs(r.h) * (q - c))  // §7 item 9
                          : 2.0 * (1.0 - q) + std::abs(r.h) * (q - c);   // released code
    r.beta = s.beta_min + (s.beta_max - s.beta_min) * (1.0 - c) * (1.0 - c);
    r.alpha = std::abs(r.beta * std::sin(3.0 * Rng::kPi / 2.0 + std::sin(3.0 * Rng::kPi * r.beta / 2.0)));
    return r;
}

long long iterations(long long max_fes, long long n, const Settings& s) {
    if (s.iterations > 0) return s.iterations;
    return std::max(1LL, (max_fes - n) / (3 * n));
}

double smell(double f, double r, double m) {
    if (f >= 0) return m * std::pow(f, r);
    return m * std::pow(-f, r) * std::cos(Rng::kPi * r);
}

Engine::Engine(EvalContext& ctx, const Settings& s)
    : ctx_(ctx), s_(s), n_(static_cast<std::size_t>(ctx.population())), d_(static_cast<std::size_t>(ctx.dim())),
      t_max_(iterations(ctx.max_fes(), ctx.population(), s)), h_(s.h0), x_(n_ * d_), fit_(n_),
      y_(n_ * d_, 0.0), fy_(n_, std::numeric_limits<double>::infinity()), best_(d_) {}

void Engine::clamp_row(std::size_t i) {
    const auto lb = ctx_.lower();
    const auto ub = ctx_.upper();
    for (std::size_t j = 0; j < d_; ++j) y_[i * d_ + j] = std::clamp(y_[i * d_ + j], lb[j], ub[j]);
}

bool Engine::initialise() {
    const auto lb = ctx_.lower();
    const auto ub = ctx_.upper();
    sample_box(ctx_.rng(), lb, ub, x_);  // §4 step 1
    if (ctx_.exhausted() || ctx_.evaluate_batch(x_, fit_) < n_) return false;  // §4 step 2
    // §4 step 3: <= so the last of equal minima wins. (x_best starts at x_0 so
    // that it is defined even if every value is NaN.)
    std::copy_n(x_.begin(), d_, best_.begin());
    for (std::size_t i = 0; i < n_; ++i)
        if (fit_[i] <= f_best_) {
            f_best_ = fit_[i];
            std::copy_n(x_.begin() + static_cast<std::ptrdiff_t>(i * d_), d_, best_.begin());
        }
    return true;
}

void Engine::begin_iteration(long long it) {
    it_ = it;
    sch_ = schedule(it, t_max_, h_, s_);
    h_ = sch_.h;
}

bool Engine::evaluate_and_select(std::size_t i, std::span<const double> y) {
    if (ctx_.exhausted()) return false;
    const double f = ctx_.evaluate(y);
    fy_[i] = f;
    if (f < fit_[i]) {  // strict greedy replacement (§6)
        fit_[i] = f;
        std::copy(y.begin(), y.end(), x_.begin() + static_cast<std::ptrdiff_t>(i * d_));
    }
    return true;
}

// Stages 1 and 3: every candidate depends on its own row only (and on the
// frozen x_best), so the N evaluations are one batch; the selections made
// after it equal the reference's one-by-one ones. Only the evaluated prefix
// (what the budget allowed) is selected on; the run stops there anyway.
bool Engine::batch_and_select() {
    if (ctx_.exhausted()) return false;
    const std::size_t done = ctx_.evaluate_batch(y_, fy_);
    for (std::size_t i = 0; i < done; ++i)
        if (fy_[i] < fit_[i]) {
            fit_[i] = fy_[i];
            std::copy_n(y_.begin() + static_cast<std::ptrdiff_t>(i * d_), d_,
                        x_.begin() + static_cast<std::ptrdiff_t>(i * d_));
        }
    return done == n_;
}

bool Engine::stage1() {
    if (stage_log) stage_log->push_back(1);
    const auto lb = ctx_.lower();
    const auto ub = ctx_.upper();
    // Divided by it, as §5 and the reference write it (a multiplication by a
    // precomputed 1/it differs in the last bit for most it > 1).
    const double it = static_cast<double>(it_);
    for (std::size_t i = 0; i < n_; ++i) {
        const double r = ctx_.rng().uniform();  // one scalar per individual
        for (std::size_t j = 0; j < d_; ++j)   // Y_i = x_i + (lb + r (ub - lb)) / it
            y_[i * d_ + j] = x_[i * d_ + j] + (lb[j] + r * (ub[j] - lb[j])) / it;
        clamp_row(i);
    }
    return batch_and_select();
}

bool Engine::stage2() {
    if (stage_log) stage_log->push_back(2);
    const auto lb = ctx_.lower();
    const auto ub = ctx_.upper();
    for (std::size_t i = 0; i < n_; ++i) {
        const double r = ctx_.rng().uniform();
        const double s = smell(fit_[i], r, s_.m);  // from the current f_i (after stage 1)
        double* yi = y_.data() + i * d_;
        const double* xi = x_.data() + i * d_;
        // Y_1 = s (x_best - x_1); Y_i = (s (x_best - x_i) + Y_{i-1}) / 2, with
        // Y_{i-1} the previous unclamped candidate (§7 item 2: or x_{i-1}).
        const double* prev = i == 0 ? nullptr : (s_.average_position ? xi - d_ : yi - d_);
        bool inside = true;
        for (std::size_t j = 0; j < d_; ++j) {
            const double g = s * (best_[j] - xi[j]);
            yi[j] = prev ? (g + prev[j]) / 2.0 : g;
            inside = inside && yi[j] >= lb[j] && yi[j] <= ub[j];  // false for NaN too
        }
        // Evaluated only if entirely inside the box: no repair (§6).
        if (inside && !evaluate_and_select(i, std::span<const double>(yi, d_))) return false;
    }
    return true;
}

bool Engine::stage3() {
    if (stage_log) stage_log->push_back(3);
    const double p2 = sch_.p * sch_.p;
    for (std::size_t i = 0; i < n_; ++i) {
        const double lambda = ctx_.rng().uniform() > 0.5 ? 1.0 : -1.0;  // per individual
        for (std::size_t j = 0; j < d_; ++j) {  // Y_i = x_best + rho (x_best - x_i) + lambda p^2 (x_best - x_i)
            const double rho = ctx_.rng().uniform();  // per component
            const double dj = best_[j] - x_[i * d_ + j];
            y_[i * d_ + j] = best_[j] + rho * dj + lambda * p2 * dj;
        }
        clamp_row(i);
    }
    return batch_and_select();
}

bool Engine::stage4() {
    if (stage_log) stage_log->push_back(4);
    auto& rng = ctx_.rng();
    const auto lb = ctx_.lower();
    const auto ub = ctx_.upper();
    std::vector<double> xk(d_), q1(d_), q2(d_);
    for (std::size_t i = 0; i < n_; ++i) {
        double* yi = y_.data() + i * d_;
        const bool moved = rng.uniform() < s_.p_protect;
        if (moved) {
            // The draws in the order of §5 stage 4.
            const std::size_t k = rng.below(n_);
            const double f1 = rng.uniform(-1.0, 1.0);
            const double f2 = rng.uniform(-1.0, 1.0);
            const double rho = sch_.alpha * (2.0 * rng.uniform() - 1.0);
            sample_box(rng, lb, ub, xk);  // X_k, a box point
            const bool l1 = rng.uniform() < 0.5;
            const double v1 = rng.uniform(), v2 = rng.uniform(), v3 = rng.uniform();  // always three draws
            const double u1 = l1 ? 2.0 * v1 : 1.0;
            const double u2 = l1 ? v2 : 1.0;
            const double u3 = l1 ? v3 : 1.0;
            const bool l2 = rng.uniform() < 0.5;
            sample_box(rng, lb, ub, q1);
            sample_box(rng, lb, ub, q2);
            const std::size_t r1 = rng.below(n_);
            const std::size_t r2 = rng.below(n_);
            const double* xpk = x_.data() + k * d_;  // current row k (sees this stage's replacements)
            const double* xr1 = x_.data() + r1 * d_;
            const double* xr2 = x_.data() + r2 * d_;
            for (std::size_t j = 0; j < d_; ++j) {
                const double xp = l2 ? xk[j] : xpk[j];
                const double step = f1 * (u1 * best_[j] - u2 * xp) +
                                    f2 * rho * (u3 * (q2[j] - q1[j]) + u2 * (xr1[j] - xr2[j])) / 2.0;
                // Base: the buffered stage-3 candidate if u1 < 0.5 (probability 1/8), else x_best.
                yi[j] = (u1 < 0.5 ? yi[j] : best_[j]) + step;
            }
            clamp_row(i);
        } else if (s_.reuse_unchanged) {
            continue;  // §7 item 6: the stage-3 value fy_[i] was already selected on
        }
        if (!evaluate_and_select(i, std::span<const double>(yi, d_))) return false;
    }
    return true;
}

void Engine::end_iteration() {
    if (stage_log) stage_log->push_back(5);
    for (std::size_t i = 0; i < n_; ++i)
        if (fit_[i] < f_best_) {  // strict, index order
            f_best_ = fit_[i];
            std::copy_n(x_.begin() + static_cast<std::ptrdiff_t>(i * d_), d_, best_.begin());
        }
}

bool Engine::iterate(long long it) {
    begin_iteration(it);
    if (!stage1() || !stage2() || !stage3() || !stage4()) return false;
    end_iteration();
    return true;
}

}  // namespace mh::gkso

namespace mh {
namespace {

class GKSO final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "GKSO";
        i.description = "Genghis Khan Shark Optimizer: hunting, movement towards the best, parabolic foraging and "
                        "self-protection stages";
        i.reference =
            "G. Hu, Y. Guo, G. Wei, L. Abualigah, Genghis Khan shark optimizer: a novel nature-inspired algorithm for "
            "engineering optimization, Advanced Engineering Informatics 58 (2023) 102210. Reference code followed: "
            "the Julia port of the authors' MATLAB code, abcdvvvv/MetaheuristicsAlgorithms.jl src/algo/GKSO.jl "
            "(commit 05259eb); spec ../shared/specs/algorithms/GKSO.md";
        i.params = {
            ParamSpec::real("m", 1.5, 0.0, 1e6, "smell-intensity multiplier of stage 2, s = m f^r"),
            ParamSpec::real("h0", 0.1, -1.0, 1.0, "seed of the chaotic sequence h <- 1 - 2 h^4 used in p"),
            ParamSpec::real("beta_min", 0.2, 0.0, 100.0, "lower end of the self-protection amplitude beta"),
            ParamSpec::real("beta_max", 1.2, 0.0, 100.0, "upper end of the self-protection amplitude beta"),
            ParamSpec::real("p_protect", 0.5, 0.0, 1.0, "probability that stage 4 builds a new candidate"),
            ParamSpec::integer("iterations", 0, 0, 1000000000,
                               "iteration count T_max; 0 = floor((max_fes - N) / (3N)) (at least 1) as the spec "
                               "recommends; the paper's GKSO row needs iterations = 100 with about 3x the stated "
                               "budget (100 iterations cost 3N-4N evaluations each, ~30,100-37,000 at N = 100), "
                               "the budget cap always applies"),
            ParamSpec::choice("stage2_average", "candidate", {"candidate", "position"},
                              "stage 2 averages s (x_best - x_i) with the previous candidate Y_{i-1} (released code) "
                              "or the previous position x_{i-1} (paper's Eq. 4)"),
            ParamSpec::choice("stage4_unchanged", "evaluate", {"evaluate", "reuse"},
                              "an unchanged stage-4 candidate is re-evaluated (code) or its stage-3 value is reused "
                              "(saves evaluations: 2.5N-3.5N per iteration)"),
            ParamSpec::choice("p_formula", "released", {"released", "development"},
                              "foraging factor p: released = 2(1 - tau^1/4) + |h|(tau^1/4 - tau^3); development = "
                              "the 2 multiplies the whole sum"),
        };
        i.budget_note =
            "iteration-driven (GKSO.md section 2): T_max iterations of 3N-4N evaluations each, T_max = "
            "floor((max_fes - N) / (3N)); stops at max_fes, or earlier when T_max iterations finish first "
            "(stage 2 evaluates only in-box candidates)";
        return i;
    }

    explicit GKSO(const Params& p) {
        s_.m = p.real("m");
        s_.h0 = p.real("h0");
        s_.beta_min = p.real("beta_min");
        s_.beta_max = p.real("beta_max");
        s_.p_protect = p.real("p_protect");
        s_.iterations = p.integer("iterations");
        s_.average_position = p.choice("stage2_average") == "position";
        s_.reuse_unchanged = p.choice("stage4_unchanged") == "reuse";
        s_.p_development = p.choice("p_formula") == "development";
    }

    void minimise(EvalContext& ctx) override {
        gkso::Engine e(ctx, s_);
        if (!e.initialise()) return;  // max_fes <= N: only (part of) the initial population
        // The last iteration ends at T_max or where the budget runs out, with
        // the unevaluated rest skipped (§2); the context reports the best.
        for (long long it = 1; it <= e.t_max(); ++it)
            if (!e.iterate(it)) return;
    }

private:
    gkso::Settings s_;
};

}  // namespace

MH_REGISTER_OPTIMIZER(GKSO)

}  // namespace mh
