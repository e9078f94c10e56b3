// AHA, the Artificial Hummingbird Algorithm, as specified in
// ../shared/specs/algorithms/AHA.md (sections cited as §). The default is the
// authors' MATLAB function AHA.m with its SpaceBound helper: a sequential,
// in-place foraging sweep, guided foraging towards the longest-unvisited food
// source (ties broken by fitness), territorial foraging x + b Dv x, and
// migration of the worst source every 2N iterations.
#include "optimizers/aha.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optimizers/box.hpp"
#include "optimizers/optimizer.hpp"

namespace mh::aha {

VisitTable::VisitTable(int n)
    : n_(n), v_(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0),
      rowmax_(static_cast<std::size_t>(n), 0) {
    if (n < 2) throw std::invalid_argument("AHA visit table: the population must be at least 2");
}

std::int64_t VisitTable::at(int i, int j) const { return v_[idx(i, j)]; }

void VisitTable::set(int i, int j, std::int64_t v) {
    v_[idx(i, j)] = v;
    recompute_row_max(i);
}

void VisitTable::recompute_row_max(int i) {
    std::int64_t m = -1;
    for (int j = 0; j < n_; ++j)
        if (j != i) m = std::max(m, v_[idx(i, j)]);
    rowmax_[static_cast<std::size_t>(i)] = m;
}

void VisitTable::increment_row(int i) {
    for (int j = 0; j < n_; ++j)
        if (j != i) ++v_[idx(i, j)];
    ++rowmax_[static_cast<std::size_t>(i)];
}

void VisitTable::make_most_attractive(int i) {
    // VT[k][i] <- (max over l != k of VT[k][l]) + 1; the max includes the old
    // VT[k][i], so the new row maximum is exactly the old one plus 1.
    for (int k = 0; k < n_; ++k) {
        if (k == i) continue;
        auto& m = rowmax_[static_cast<std::size_t>(k)];
        v_[idx(k, i)] = m + 1;
        m += 1;
    }
}

int VisitTable::target(int i, std::span<const double> fit) const {
    const std::int64_t vmax = row_max(i);
    int tar = -1;
    for (int j = 0; j < n_; ++j) {
        if (j == i || v_[idx(i, j)] != vmax) continue;
        if (tar < 0 || fit[static_cast<std::size_t>(j)] < fit[static_cast<std::size_t>(tar)]) tar = j;
    }
    return tar;
}

void VisitTable::after_guided(int i, int tar, bool improved) {
    increment_row(i);          // §5.1(c) 5.2 / 6.1: always
    v_[idx(i, tar)] = 0;       // §5.1(c) 5.3 / 6.2: always, success or not
    recompute_row_max(i);
    if (improved) make_most_attractive(i);  // §5.1(c) 5.4
}

void VisitTable::after_territorial(int i, bool improved) {
    increment_row(i);                       // §5.1(d) 3.2 / 4: no target, no zero-setting
    if (improved) make_most_attractive(i);  // §5.1(d) 3.3
}

void VisitTable::after_migration(int w) {
    increment_row(w);         // §5.2 step 4.1
    make_most_attractive(w);  // §5.2 step 4.2
}

long long evaluations(long long t, long long n) { return n + n * t + t / (2 * n); }

long long iterations(long long max_fes, long long n) {
    if (max_fes <= n) return 0;
    long long t = (max_fes - n) / n;
    while (t > 0 && evaluations(t, n) > max_fes) --t;
    return t;
}

bool is_migration_iteration(long long it, long long n) { return it % (2 * n) == 0; }

Flight direction(Rng& rng, std::span<double> dv) {
    const auto d = static_cast<long long>(dv.size());
    std::fill(dv.begin(), dv.end(), 0.0);
    const double r = rng.uniform();
    if (r < 1.0 / 3.0) {
        // Diagonal flight: k random distinct dimensions. MATLAB's rand is open,
        // hence uniform_open(): k in {2, .., D-1} for D >= 3, 2 for D = 2, 1 for D = 1.
        const auto p = rng.permutation(static_cast<int>(d));
        const double u = rng.uniform_open();
        long long k = d >= 3 ? static_cast<long long>(std::ceil(u * static_cast<double>(d - 2) + 1.0))
                             : static_cast<long long>(std::ceil(u * static_cast<double>(d - 1) + 1.0));
        k = std::clamp<long long>(k, 1, d);
        for (long long j = 0; j < k; ++j) dv[static_cast<std::size_t>(p[static_cast<std::size_t>(j)])] = 1.0;
        return Flight::Diagonal;
    }
    if (r > 2.0 / 3.0) {  // omnidirectional flight
        std::fill(dv.begin(), dv.end(), 1.0);
        return Flight::Omnidirectional;
    }
    // Axial flight: m = ceil(u D) in {1, .., D} (1-based).
    const double u = rng.uniform_open();
    const long long m = std::clamp<long long>(static_cast<long long>(std::ceil(u * static_cast<double>(d))), 1, d);
    dv[static_cast<std::size_t>(m - 1)] = 1.0;
    return Flight::Axial;
}

void space_bound(Rng& rng, std::span<double> v, std::span<const double> lb, std::span<const double> ub) {
    for (std::size_t j = 0; j < v.size(); ++j) {
        const double fresh = lb[j] + rng.uniform() * (ub[j] - lb[j]);  // drawn for every component
        // (The reference tests only v > ub and v < lb; NaN, which finite
        // inputs cannot produce, is re-sampled too so nothing leaves the box.)
        if (v[j] > ub[j] || v[j] < lb[j] || std::isnan(v[j])) v[j] = fresh;
    }
}


Engine::Engine(EvalContext& ctx, double p_guided)
    : ctx_(ctx), p_guided_(p_guided), n_(static_cast<std::size_t>(ctx.population())),
      d_(static_cast<std::size_t>(ctx.dim())), x_(n_ * d_), fit_(n_), dv_(d_), v_(d_), vt_(ctx.population()) {}

bool Engine::initialise() {
    // §4 step 1: uniform food sources, evaluated in index order. With
    // max_fes <= N only (the first max_fes of) these are evaluated (§3).
    const auto lb = ctx_.lower();
    const auto ub = ctx_.upper();
    sample_box(ctx_.rng(), lb, ub, x_);
    // §4 step 2 / §5.3: the reference's own best-so-far is read by no
    // operator; the context keeps the best over every evaluation (§6).
    return ctx_.evaluate_batch(x_, fit_) == n_;
}

bool Engine::sweep() {
    auto& rng = ctx_.rng();
    const auto lb = ctx_.lower();
    const auto ub = ctx_.upper();
    const int n = static_cast<int>(n_);
    for (int i = 0; i < n; ++i) {
        const auto xi = std::span<double>(x_).subspan(static_cast<std::size_t>(i) * d_, d_);
        const Flight flight = direction(rng, dv_);          // (a)
        const bool guided = rng.uniform() < p_guided_;      // (b)
        int tar = -1;
        if (guided) {  // (c) v = x[tar] + a Dv (x[i] - x[tar]), a one scalar N(0,1)
            tar = vt_.target(i, fit_);
            const double* xt = x_.data() + static_cast<std::size_t>(tar) * d_;
            const double a = rng.normal();
            for (std::size_t j = 0; j < d_; ++j) v_[j] = xt[j] + a * dv_[j] * (xi[j] - xt[j]);
        } else {  // (d) v = x[i] + b Dv x[i], b one scalar N(0,1)
            const double b = rng.normal();
            for (std::size_t j = 0; j < d_; ++j) v_[j] = xi[j] + b * dv_[j] * xi[j];
        }
        space_bound(rng, v_, lb, ub);  // §6
        if (ctx_.exhausted()) return false;  // §2: never happens with this T_max
        const double f = ctx_.evaluate(v_);
        const bool improved = f < fit_[static_cast<std::size_t>(i)];  // strict greedy
        if (steps) steps->push_back({i, guided, tar, flight, dv_, {xi.begin(), xi.end()}, v_, f, improved});
        if (improved) {
            std::copy(v_.begin(), v_.end(), xi.begin());
            fit_[static_cast<std::size_t>(i)] = f;
        }
        if (guided) vt_.after_guided(i, tar, improved);
        else vt_.after_territorial(i, improved);
    }
    return true;
}

int Engine::migrate() {
    // §5.2: the worst source (first index on ties) moves to a uniform point,
    // unconditionally.
    std::size_t w = 0;
    for (std::size_t j = 1; j < n_; ++j)
        if (fit_[j] > fit_[w]) w = j;
    const auto lb = ctx_.lower();
    const auto ub = ctx_.upper();
    sample_box(ctx_.rng(), lb, ub, std::span<double>(x_).subspan(w * d_, d_));
    if (ctx_.exhausted()) return -1;
    fit_[w] = ctx_.evaluate(std::span<const double>(x_).subspan(w * d_, d_));
    vt_.after_migration(static_cast<int>(w));
    return static_cast<int>(w);
}

bool Engine::iterate(long long it) {
    if (!sweep()) return false;
    if (is_migration_iteration(it, static_cast<long long>(n_))) {
        if (migrations) migrations->push_back(it);
        if (migrate() < 0) return false;
    }
    return true;
}

}  // namespace mh::aha

namespace mh {
namespace {

class AHA final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "AHA";
        i.description = "Artificial Hummingbird Algorithm: guided and territorial foraging driven by a visit table, "
                        "with periodic migration";
        i.reference =
            "W. Zhao, L. Wang, S. Mirjalili, Artificial hummingbird algorithm: A new bio-inspired optimizer with its "
            "engineering applications, Computer Methods in Applied Mechanics and Engineering 388 (2022) 114194. "
            "Reference code followed: the authors' MATLAB AHA.m with SpaceBound (copy read: GitHub "
            "YJUNcandy/MLpart_IAHA AHA.m, commit f876fbd); spec ../shared/specs/algorithms/AHA.md";
        i.params = {
            ParamSpec::real("p_guided", 0.5, 0.0, 1.0,
                            "probability of guided (versus territorial) foraging per hummingbird (AHA.md section 3)"),
        };
        i.min_population = 2;  // the visit table needs another food source
        i.budget_note =
            "spends N + N*T + floor(T/(2N)) evaluations with the largest such T <= max_fes (AHA.md section 3); "
            "the remainder (< N + 1) is left unused; exactly 10,000 at max_fes 10,000 and N = 100";
        return i;
    }

    explicit AHA(const Params& p) : p_guided_(p.real("p_guided")) {}

    void minimise(EvalContext& ctx) override {
        if (ctx.population() < 2) throw std::invalid_argument("AHA: the population must be at least 2 (the visit table)");
        aha::Engine e(ctx, p_guided_);
        if (!e.initialise()) return;  // max_fes <= N: only the initial population (§3)
        const long long t_max = aha::iterations(ctx.max_fes(), ctx.population());
        for (long long it = 1; it <= t_max; ++it)
            if (!e.iterate(it)) return;
    }

private:
    double p_guided_;
};

}  // namespace

MH_REGISTER_OPTIMIZER(AHA)

}  // namespace mh
