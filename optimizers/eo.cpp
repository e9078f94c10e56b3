// EO, the Equilibrium Optimizer, as specified in
// ../shared/specs/algorithms/EO.md (sections cited as §). The default is the
// authors' MATLAB code (afshinfaramarzi/Equilibrium-Optimizer, EO.m), quirks
// included: the non-shifting candidate cascade with zero-initialised slots,
// memory saving before the update, clipping just before evaluation, and a
// final update that is never evaluated.
#include "optimizers/eo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "optimizers/box.hpp"
#include "optimizers/optimizer.hpp"

namespace mh::eo {

Slots::Slots(std::size_t dim) {
    for (auto& p : pos) p.assign(dim, 0.0);  // §4 step 2: the zero vector, even outside the box
    fit.fill(std::numeric_limits<double>::infinity());
}

int Slots::offer(std::span<const double> x, double f, SlotRule rule) {
    if (rule == SlotRule::Cascade) {
        // §5 step 1.3: one if / else-if cascade with strict comparisons; a
        // new best overwrites slot 1 without demoting it; ties change nothing.
        int k = -1;
        if (f < fit[0]) k = 0;
        else if (f > fit[0] && f < fit[1]) k = 1;
        else if (f > fit[0] && f > fit[1] && f < fit[2]) k = 2;
        else if (f > fit[0] && f > fit[1] && f > fit[2] && f < fit[3]) k = 3;
        if (k >= 0) {
            pos[static_cast<std::size_t>(k)].assign(x.begin(), x.end());
            fit[static_cast<std::size_t>(k)] = f;
        }
        return k;
    }
    // §7.1 item 1, paper-literal alternative: the 4 best distinct values, sorted.
    if (!(f < fit[3])) return -1;  // also rejects NaN
    for (double v : fit)
        if (v == f) return -1;  // distinct fitness values only
    std::size_t k = 0;
    while (fit[k] < f) ++k;
    for (std::size_t j = 3; j > k; --j) {
        pos[j] = pos[j - 1];
        fit[j] = fit[j - 1];
    }
    pos[k].assign(x.begin(), x.end());
    fit[k] = f;
    return static_cast<int>(k);
}

std::array<std::vector<double>, 5> Slots::pool() const {
    std::array<std::vector<double>, 5> p{pos[0], pos[1], pos[2], pos[3], {}};
    const std::size_t d = pos[0].size();
    p[4].resize(d);
    for (std::size_t j = 0; j < d; ++j) p[4][j] = (pos[0][j] + pos[1][j] + pos[2][j] + pos[3][j]) / 4.0;
    return p;
}

void memory_save(std::vector<double>& c, std::vector<double>& fit, std::vector<double>& c_old,
                 std::vector<double>& fit_old, std::size_t dim, bool first) {
    if (first) {  // §5 step 2.1
        c_old = c;
        fit_old = fit;
    }
    for (std::size_t i = 0; i < fit.size(); ++i)  // §5 step 2.2: strictly better memory wins
        if (fit_old[i] < fit[i]) {
            fit[i] = fit_old[i];
            std::copy_n(c_old.begin() + static_cast<std::ptrdiff_t>(i * dim), dim,
                        c.begin() + static_cast<std::ptrdiff_t>(i * dim));
        }
    c_old = c;  // §5 step 2.3
    fit_old = fit;
}

double time_term(long long it, long long t_max, double a2) {
    const double tau = static_cast<double>(it) / static_cast<double>(t_max);
    return std::pow(1.0 - tau, a2 * tau);
}

long long iterations(long long max_fes, long long n) { return max_fes / n; }

Draws draw(Rng& rng, std::size_t dim) {
    Draws d;
    draw(rng, dim, d);
    return d;
}

void draw(Rng& rng, std::size_t dim, Draws& d) {
    d.lambda.resize(dim);
    d.r.resize(dim);
    for (auto& v : d.lambda) v = rng.uniform_open();  // §9 pitfall 5: never 0
    for (auto& v : d.r) v = rng.uniform();
    d.k = rng.below(5);
    d.r1 = rng.uniform();
    d.r2 = rng.uniform();
}

Terms terms(const Draws& d, std::span<const double> ceq, std::span<const double> c, double t,
            const Constants& k) {
    Terms out;
    terms(d, ceq, c, t, k, out);
    return out;
}

void terms(const Draws& d, std::span<const double> ceq, std::span<const double> c, double t, const Constants& k,
           Terms& out) {
    const std::size_t dim = c.size();
    out.f.resize(dim);
    out.g.resize(dim);
    const double gcp = d.r2 >= k.gp ? 0.5 * d.r1 : 0.0;  // Eq. 15, one scalar per particle
    for (std::size_t j = 0; j < dim; ++j) {
        const double s = d.r[j] > 0.5 ? 1.0 : (d.r[j] < 0.5 ? -1.0 : 0.0);  // sign(0) = 0
        out.f[j] = k.a1 * s * (std::exp(-d.lambda[j] * t) - 1.0);         // Eq. 11
        const double g0 = gcp * (ceq[j] - d.lambda[j] * c[j]);             // Eq. 14
        out.g[j] = g0 * out.f[j];                                          // Eq. 13
    }
}

void update_particle(Rng& rng, std::span<double> c, const std::array<std::vector<double>, 5>& pool, double t,
                     const Constants& k, Draws& d, Terms& tm) {
    draw(rng, c.size(), d);
    const auto& ceq = pool[d.k];
    terms(d, ceq, c, t, k, tm);
    for (std::size_t j = 0; j < c.size(); ++j) {
        const double gen = k.divide_by_v ? tm.g[j] / (d.lambda[j] * k.v) : tm.g[j] / d.lambda[j] * k.v;
        c[j] = ceq[j] + (c[j] - ceq[j]) * tm.f[j] + gen * (1.0 - tm.f[j]);  // Eq. 16
    }
}

}  // namespace mh::eo

namespace mh {
namespace {

class EO final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "EO";
        i.description = "Equilibrium Optimizer: particles move around a pool of four equilibrium candidates and their mean";
        i.reference =
            "A. Faramarzi, M. Heidarinejad, B. Stephens, S. Mirjalili, Equilibrium optimizer: A novel optimization "
            "algorithm, Knowledge-Based Systems 191 (2020) 105190. Reference code followed: the authors' MATLAB EO.m "
            "(GitHub afshinfaramarzi/Equilibrium-Optimizer, commit 9e9990a); spec ../shared/specs/algorithms/EO.md";
        i.params = {
            ParamSpec::real("a1", 2.0, 0.0, 100.0, "exploration constant of the exponential term F (Eq. 11)"),
            ParamSpec::real("a2", 1.0, 0.0, 100.0, "exploitation constant of the time function t (Eq. 9)"),
            ParamSpec::real("GP", 0.5, 0.0, 1.0, "generation probability (Eq. 15)"),
            ParamSpec::real("V", 1.0, 1e-12, 1e12, "control volume (Eq. 16)"),
            ParamSpec::choice("slots", "cascade", {"cascade", "top4"},
                              "candidate slots: cascade = the authors' non-shifting if/else-if cascade with "
                              "zero-initialised slots; top4 = paper-literal sorted 4 best distinct values (EO-top4)"),
            ParamSpec::choice("volume_term", "multiply", {"multiply", "divide"},
                              "last term of Eq. 16: multiply = the code's (G/lambda)*V; divide = the paper's "
                              "G/(lambda*V); identical for V = 1"),
        };
        i.budget_note =
            "spends N * floor(max_fes / N) evaluations (EO.md section 3): the remainder max_fes mod N (< N) is "
            "left unused";
        return i;
    }

    explicit EO(const Params& p)
        : rule_(p.choice("slots") == "top4" ? eo::SlotRule::Top4 : eo::SlotRule::Cascade) {
        k_.a1 = p.real("a1");
        k_.a2 = p.real("a2");
        k_.gp = p.real("GP");
        k_.v = p.real("V");
        k_.divide_by_v = p.choice("volume_term") == "divide";
    }

    void minimise(EvalContext& ctx) override {
        const auto n = static_cast<std::size_t>(ctx.population());
        const auto d = static_cast<std::size_t>(ctx.dim());
        const auto lb = ctx.lower();
        const auto ub = ctx.upper();
        const long long t_max = eo::iterations(ctx.max_fes(), static_cast<long long>(n));

        // §4 step 1: uniform initial concentrations, not evaluated yet.
        std::vector<double> c(n * d);
        sample_box(ctx.rng(), lb, ub, c);
        std::vector<double> fit(n);

        if (t_max == 0) {  // §3: max_fes < N, evaluate the first max_fes particles and stop
            const auto m = static_cast<std::size_t>(ctx.remaining());
            ctx.evaluate_batch(std::span<const double>(c).first(m * d), std::span<double>(fit).first(m));
            return;
        }

        eo::Slots slots(d);
        std::vector<double> c_old, fit_old;
        eo::Draws draws;
        eo::Terms scratch_terms;
        for (long long it = 0; it < t_max; ++it) {
            // §5 step 1: clip, evaluate (N evaluations), then the cascade in index order.
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = 0; j < d; ++j) c[i * d + j] = std::clamp(c[i * d + j], lb[j], ub[j]);
            if (ctx.exhausted()) return;
            const std::size_t done = ctx.evaluate_batch(c, fit);
            for (std::size_t i = 0; i < done; ++i)
                slots.offer(std::span<const double>(c).subspan(i * d, d), fit[i], rule_);
            if (done < n) return;  // §2: a cut iteration skips memory saving and update

            eo::memory_save(c, fit, c_old, fit_old, d, it == 0);  // §5 step 2
            const auto pool = slots.pool();                       // §5 step 3
            const double t = eo::time_term(it, t_max, k_.a2);     // §5 step 4
            for (std::size_t i = 0; i < n; ++i)                   // §5 step 5
                eo::update_particle(ctx.rng(), std::span<double>(c).subspan(i * d, d), pool, t, k_, draws, scratch_terms);
        }
    }

private:
    eo::SlotRule rule_;
    eo::Constants k_;
};

}  // namespace

MH_REGISTER_OPTIMIZER(EO)

}  // namespace mh
