// EEFO, Electric Eel Foraging Optimization, after
// ../shared/specs/algorithms/EEFO.md (§ numbers below), which reconstructs the
// authors' MATLAB code (EEFO.m, levy.m, SpaceBound.m): interacting when the
// energy factor E > 1, otherwise resting, hunting or migrating; sequential
// in-place updates with greedy replacement and an immediate prey update;
// T_max = floor((max_fes - N) / N) iterations of N evaluations.
#include "optimizers/eefo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/box.hpp"
#include "optimizers/optimizer.hpp"

namespace mh::eefo {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * Rng::kPi;
}  // namespace

long long iterations(long long max_fes, int n) {
    if (max_fes < 2LL * n) return 0;
    return (max_fes - n) / n;  // non-negative here, so integer division is the floor
}

double energy_amplitude(double it, double T) { return 4.0 * std::sin(1.0 - it / T); }

double energy_factor(double E0, Rng& rng) {
    const double u = 1.0 - rng.uniform();  // (0, 1]: ln(1/u) is finite (§9 item 4)
    return E0 * -std::log(u);
}

double scale_amplitude(double it, double T) { return 2.0 * (std::numbers::e - std::exp(it / T)); }

double curling_factor(double r4, double it, double T) {
    return std::exp(r4 * (1.0 - it) / T) * std::cos(kTwoPi * r4);
}

int direction_count(double it, double T, int D, double u) {
    return static_cast<int>(std::ceil(((T - it) / T) * u * (D - 2) + 2.0));
}

Phase choose_exploitation(PhaseChoice c, Rng& rng) {
    const double s1 = rng.uniform();
    if (s1 < 1.0 / 3.0) return Phase::Resting;
    const double s2 = c == PhaseChoice::TwoDraw ? rng.uniform() : s1;
    return s2 > 2.0 / 3.0 ? Phase::Migrating : Phase::Hunting;
}

void resample_out_of_range(std::span<double> x, std::span<const double> lb, std::span<const double> ub, Rng& rng) {
    for (std::size_t d = 0; d < x.size(); ++d)
        if (!(x[d] >= lb[d] && x[d] <= ub[d])) x[d] = lb[d] + rng.uniform() * (ub[d] - lb[d]);
}

// ----------------------------------------------------------------- Search

Search::Search(const Settings& s, std::span<const double> lb, std::span<const double> ub, int n, long long t_max)
    : s_(s), lb_(lb), ub_(ub), n_(n), d_(static_cast<int>(lb.size())), t_max_(static_cast<double>(t_max)),
      x_(static_cast<std::size_t>(n) * lb.size()), fit_(static_cast<std::size_t>(n), kInf), prey_(lb.size()),
      best_f_(kInf), mean_(lb.size()), levy_(s.levy_beta), b_(lb.size(), 1), perm_(lb.size()), z_(lb.size()),
      r_(lb.size()), h_(lb.size()) {
    if (n < 2) throw std::invalid_argument(fmt::format("EEFO: population must be at least 2 (got {}); "
                                                        "the interacting phase needs a partner", n));
}

void Search::initialise_positions(Rng& rng) {
    for (int i = 0; i < n_; ++i) sample_box(rng, lb_, ub_, row(i));
    mean_dirty_ = true;
}

void Search::set_initial_values(std::span<const double> f) {
    std::copy(f.begin(), f.end(), fit_.begin());
    int best = 0;  // start from eel 0; later eels win ties
    for (int i = 1; i < n_; ++i)
        if (fit_[static_cast<std::size_t>(i)] <= fit_[static_cast<std::size_t>(best)]) best = i;
    best_f_ = fit_[static_cast<std::size_t>(best)];
    std::copy(row(best).begin(), row(best).end(), prey_.begin());  // a copy
}

void Search::begin_iteration(long long it) {
    it_ = static_cast<double>(it);
    e0_ = energy_amplitude(it_, t_max_);
}

std::span<const double> Search::mean() {
    if (mean_dirty_) {  // the same sums, in index order, as recomputing it for every eel
        std::fill(mean_.begin(), mean_.end(), 0.0);
        for (int k = 0; k < n_; ++k) {
            const auto x = row(k);
            for (int d = 0; d < d_; ++d) mean_[d] += x[d];
        }
        for (double& m : mean_) m /= n_;
        mean_dirty_ = false;
    }
    return mean_;
}

void Search::draw_direction(Rng& rng) {
    // §5(b): B has k ones at the first k entries of a random permutation.
    if (d_ == 1) {
        b_[0] = 1;
        return;
    }
    const int k = direction_count(it_, t_max_, d_, rng.uniform());
    std::iota(perm_.begin(), perm_.end(), 0);
    rng.shuffle(std::span<int>(perm_));  // the draws of Rng::permutation(D)
    std::fill(b_.begin(), b_.end(), 0);
    for (int q = 0; q < k; ++q) b_[static_cast<std::size_t>(perm_[static_cast<std::size_t>(q)])] = 1;
}

std::span<const double> Search::make_z(Rng& rng) {
    // §5(e) Z: x[rn][rd] mapped to every dimension by its place in the box.
    const int rn = static_cast<int>(rng.below(static_cast<std::size_t>(n_)));
    const auto rd = rng.below(static_cast<std::size_t>(d_));
    const double v = row(rn)[rd];
    const double w = ub_[rd] - lb_[rd];
    const double z = w > 0 ? (v - lb_[rd]) / w : 0.0;
    for (std::size_t d = 0; d < static_cast<std::size_t>(d_); ++d) {
        const bool same_box = lb_[d] == lb_[rd] && ub_[d] == ub_[rd];
        z_[d] = s_.z_form == ZForm::Direct && same_box ? v : lb_[d] + z * (ub_[d] - lb_[d]);
    }
    return z_;
}

void Search::area(std::span<const double> centre, double scale, std::span<const double> other,
                  std::span<double> out) const {
    for (std::size_t d = 0; d < out.size(); ++d) out[d] = centre[d] + scale * std::abs(other[d] - prey_[d]);
}

Phase Search::candidate(int i, Rng& rng, std::span<double> cand) {
    const auto D = static_cast<std::size_t>(d_);
    const auto xi = row(i);

    e_ = energy_factor(e0_, rng);  // (a)
    draw_direction(rng);           // (b), always drawn
    const double amp = scale_amplitude(it_, t_max_);

    if (e_ > 1.0) {  // (d) interacting (exploration)
        // Draws in the spec's order j, n1, p, xr. (The reference's expression
        // order would be j, p, xr, n1: the same distribution, another stream.)
        auto j = static_cast<int>(rng.below(static_cast<std::size_t>(n_ - 1)));
        if (j >= i) ++j;  // uniform over {0 .. N-1} \ {i}, as K(randi(N-1))
        const double n1 = rng.normal();
        const double p = rng.uniform();
        std::span<const double> target;  // x̄ or xr
        if (p > 0.5) {
            target = mean();  // (c)
        } else {
            const double r = s_.random_point == RandomPoint::Scalar ? rng.uniform() : 0.0;
            for (std::size_t d = 0; d < D; ++d)
                h_[d] = lb_[d] + (s_.random_point == RandomPoint::Scalar ? r : rng.uniform()) * (ub_[d] - lb_[d]);
            target = h_;
        }
        const auto xj = row(j);
        const bool partner_better = fit_[static_cast<std::size_t>(j)] < fit_[static_cast<std::size_t>(i)];
        const auto base = partner_better ? xj : xi;  // v = base + n1 B ⊙ (target - other)
        const auto other = partner_better ? xi : xj;
        for (std::size_t d = 0; d < D; ++d) cand[d] = base[d] + n1 * b_[d] * (target[d] - other[d]);
        resample_out_of_range(cand, lb_, ub_, rng);  // (f)
        return Phase::Interacting;
    }

    const Phase phase = choose_exploitation(s_.phase_choice, rng);
    switch (phase) {
        case Phase::Resting: {  // (e) resting
            const double alpha = amp * std::sin(kTwoPi * rng.uniform());
            make_z(rng);
            area(z_, alpha, z_, r_);  // R = Z + α |Z - prey|
            const double n2 = rng.normal();
            const double c = std::round(rng.uniform());
            for (std::size_t d = 0; d < D; ++d) cand[d] = r_[d] + n2 * (r_[d] - c * xi[d]);
            break;
        }
        case Phase::Migrating: {  // (e) migrating
            make_z(rng);
            const double alpha = amp * std::sin(kTwoPi * rng.uniform());
            area(z_, alpha, z_, r_);  // R
            const double beta = amp * std::sin(kTwoPi * rng.uniform());
            area(prey_, beta, mean(), h_);  // H_r = prey + β |x̄ - prey|
            for (std::size_t d = 0; d < D; ++d) cand[d] = s_.levy_scale * std::abs(levy_.step(rng));  // L
            const double r5 = rng.uniform();
            const double r6 = rng.uniform();
            for (std::size_t d = 0; d < D; ++d) cand[d] = -r5 * r_[d] + r6 * h_[d] - cand[d] * (h_[d] - xi[d]);
            break;
        }
        case Phase::Hunting:
        default: {  // (e) hunting
            const double beta = amp * std::sin(kTwoPi * rng.uniform());
            area(prey_, beta, mean(), h_);  // H
            const double eta = curling_factor(rng.uniform(), it_, t_max_);
            const double c = std::round(rng.uniform());
            for (std::size_t d = 0; d < D; ++d) cand[d] = h_[d] + eta * (h_[d] - c * xi[d]);
            break;
        }
    }
    resample_out_of_range(cand, lb_, ub_, rng);  // (f)
    return phase;
}

bool Search::select(int i, std::span<const double> cand, double f) {
    auto& fi = fit_[static_cast<std::size_t>(i)];
    if (!(f < fi)) return false;  // strict; +inf (not evaluated) and NaN never replace
    fi = f;
    std::copy(cand.begin(), cand.end(), row(i).begin());
    mean_dirty_ = true;
    if (fi <= best_f_) {  // prey update inside the replacement branch, non-strict
        best_f_ = fi;
        std::copy(cand.begin(), cand.end(), prey_.begin());
    }
    return true;
}

// ----------------------------------------------------------------- run

void run(const Settings& s, EvalContext& ctx, Stats* stats) {
    Stats local;
    Stats& st = stats ? *stats : local;
    const int n = ctx.population();
    auto& rng = ctx.rng();
    const long long t_max = iterations(ctx.max_fes(), n);
    Search S(s, ctx.lower(), ctx.upper(), n, t_max);
    const auto D = static_cast<std::size_t>(ctx.dim());

    // §4: N evaluations (a budget below N evaluates the first max_fes; the
    // rest get +inf, never the prey unless nothing was evaluated).
    S.initialise_positions(rng);
    std::vector<double> f(static_cast<std::size_t>(n));
    ctx.evaluate_batch(S.positions(), f);
    S.set_initial_values(f);

    std::vector<double> cand(s.update == Update::Synchronous ? static_cast<std::size_t>(n) * D : D);
    st.interacting_per_iteration.assign(static_cast<std::size_t>(t_max), 0);
    for (long long it = 1; it <= t_max; ++it) {  // §5, It 1-based
        S.begin_iteration(it);
        ++st.iterations;
        auto count = [&](Phase p) {
            ++st.phases[static_cast<std::size_t>(p)];
            if (p == Phase::Interacting) ++st.interacting_per_iteration[static_cast<std::size_t>(it - 1)];
        };
        if (s.update == Update::Sequential) {
            for (int i = 0; i < n; ++i) {
                if (ctx.exhausted()) return;  // never with T_max of §3
                count(S.candidate(i, rng, cand));
                S.select(i, cand, ctx.evaluate(cand));
            }
        } else {  // §7 item 2 alternative: all candidates from the iteration's start
            for (int i = 0; i < n; ++i)
                count(S.candidate(i, rng, std::span<double>(cand).subspan(static_cast<std::size_t>(i) * D, D)));
            if (ctx.exhausted()) return;
            const std::size_t done = ctx.evaluate_batch(cand, f);
            for (std::size_t i = 0; i < done; ++i)
                S.select(static_cast<int>(i), std::span<const double>(cand).subspan(i * D, D), f[i]);
        }
    }
}

// ----------------------------------------------------------------- registration

namespace {

class EEFO final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "EEFO";
        i.description = "Electric Eel Foraging Optimization: interacting, resting, hunting and migrating eels";
        i.reference =
            "W. Zhao, L. Wang, Z. Zhang, H. Fan, J. Zhang, S. Mirjalili, N. Khodadadi, Q. Cao, Electric eel foraging "
            "optimization: A new bio-inspired optimizer for engineering applications, Expert Systems with "
            "Applications 238 (2024) 122200, doi:10.1016/j.eswa.2023.122200. Reference code followed: the authors' "
            "MATLAB EEFO.m, levy.m, SpaceBound.m (MathWorks File Exchange 153461, BSD-3), as reconstructed in "
            "../shared/specs/algorithms/EEFO.md.";
        i.min_population = 2;
        i.budget_note =
            "T_max = floor((max_fes - N) / N) whole iterations of N evaluations: the remainder "
            "max_fes - N (T_max + 1) < N is left unused (EEFO.md section 2)";
        i.params = {
            ParamSpec::choice("phase-choice", "two-draw", {"two-draw", "single-draw"},
                              "resting/migrating/hunting: two uniforms 1/3, 2/9, 4/9 (reference) or one, 1/3 each"),
            ParamSpec::choice("update", "sequential", {"sequential", "synchronous"},
                              "in-place eel-by-eel updates (reference) or all candidates then greedy selection"),
            ParamSpec::choice("z-form", "direct", {"direct", "normalising"},
                              "Z vector: x[rn][rd] directly where the bounds agree (default) or always normalised"),
            ParamSpec::choice("random-point", "per-dimension", {"per-dimension", "scalar"},
                              "interacting xr: one uniform per dimension (reference) or one for all (paper)"),
        };
        return i;
    }

    explicit EEFO(const Params& p) {
        s_.phase_choice = p.choice("phase-choice") == "two-draw" ? PhaseChoice::TwoDraw : PhaseChoice::SingleDraw;
        s_.update = p.choice("update") == "sequential" ? Update::Sequential : Update::Synchronous;
        s_.z_form = p.choice("z-form") == "direct" ? ZForm::Direct : ZForm::Normalising;
        s_.random_point = p.choice("random-point") == "per-dimension" ? RandomPoint::PerDimension : RandomPoint::Scalar;
    }

    void minimise(EvalContext& ctx) override { run(s_, ctx); }

private:
    Settings s_;
};

}  // namespace

MH_REGISTER_OPTIMIZER(EEFO)

}  // namespace mh::eefo
