// MSA, the Mantis Search Algorithm, after ../shared/specs/algorithms/MSA.md
// (§ numbers below), which follows the authors' MATLAB reference code
// including its quirks: the evaluation budget drives every schedule (§2), the
// update is steady-state (evaluate and select each individual at once), the
// archive holds one vector (§6), Eq. 19 mixes with the scalar X[0][0] and the
// consumption move reuses the stale r2 and m of the main sweep (§5 C).
#include "optimizers/msa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/box.hpp"
#include "optimizers/optimizer.hpp"

namespace mh::msa {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double switching_factor(double t, double T, int cycles) {
    const double period = T / static_cast<double>(cycles);  // T/P, a real number
    return 1.0 - std::fmod(t, period) / period;             // MATLAB rem == C fmod for t >= 0
}

double strike_failure_probability(double t, double T, double a) { return a * (1.0 - t / T); }

void resample_out_of_range(std::span<double> x, std::span<const double> lb, std::span<const double> ub, Rng& rng) {
    for (std::size_t j = 0; j < x.size(); ++j)
        if (!(x[j] >= lb[j] && x[j] <= ub[j])) x[j] = lb[j] + rng.uniform() * (ub[j] - lb[j]);
}

// ---------------------------------------------------------------- Archive (§6)

Archive::Archive(int capacity, int dim)
    : capacity_(capacity), dim_(dim), rows_(static_cast<std::size_t>(capacity) * static_cast<std::size_t>(dim)) {
    if (capacity < 1) throw std::invalid_argument("MSA: archive capacity must be at least 1");
}

void Archive::insert(std::span<const double> x, Rng& rng) {
    int slot = size_;
    if (size_ < capacity_) {
        ++size_;  // not full: append
    } else {
        slot = static_cast<int>(rng.below(static_cast<std::size_t>(capacity_)));  // full: randi(A)
    }
    std::copy(x.begin(), x.end(), rows_.begin() + static_cast<std::ptrdiff_t>(slot) * dim_);
}

std::span<const double> Archive::pick(Rng& rng) const {
    return member(static_cast<int>(rng.below(static_cast<std::size_t>(size_))));
}

std::span<const double> Archive::member(int k) const {
    return {rows_.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(dim_), static_cast<std::size_t>(dim_)};
}

// ----------------------------------------------------------------- Search

Search::Search(const Settings& s, std::span<const double> lb, std::span<const double> ub, int n, double T)
    : s_(s), lb_(lb), ub_(ub), n_(n), d_(static_cast<int>(lb.size())), T_(T),
      x_(static_cast<std::size_t>(n) * lb.size()), fit_(static_cast<std::size_t>(n), kInf),
      best_(lb.size(), 0.0),  // the reference's Best_P = zeros(1, dim)
      best_f_(kInf), archive_(s.archive_capacity, static_cast<int>(lb.size())), levy_(s.beta),
      // RL reads 0 until the first begin_generation (every row "computed").
      rl_(x_.size()), rl_ready_(static_cast<std::size_t>(n), 1), ua_(lb.size()), ub2_(lb.size()), mask_(lb.size()) {
    if (n < 4) throw std::invalid_argument(fmt::format("MSA: population must be at least 4 (got {}); "
                                                       "four pairwise distinct indices are drawn", n));
}

void Search::initialise_positions(Rng& rng) {
    for (int i = 0; i < n_; ++i) sample_box(rng, lb_, ub_, row(i));
}

void Search::set_initial_values(std::span<const double> f, Rng& rng) {
    for (int i = 0; i < n_; ++i) {
        fit_[static_cast<std::size_t>(i)] = f[static_cast<std::size_t>(i)];
        if (f[static_cast<std::size_t>(i)] < best_f_) {  // strict (§4.4)
            best_f_ = f[static_cast<std::size_t>(i)];
            std::copy(row(i).begin(), row(i).end(), best_.begin());
            archive_.insert(row(i), rng);
        }
    }
}

void Search::begin_generation(Rng& rng) {
    // RL = 0.05 levy(N, dim, 1.5): the draws are skipped here, each row is
    // computed from its own position in the stream on first use (levy_row).
    rl_state_ = rng.state();
    rng.discard(LevyStep::kDrawsPerStep * static_cast<std::uint64_t>(rl_.size()));
    std::fill(rl_ready_.begin(), rl_ready_.end(), 0);
    a2_ = -1.0 - t_ / T_;  // from -1 to -2
}

const double* Search::levy_row(int i) {
    const auto D = static_cast<std::size_t>(d_);
    const auto r = static_cast<std::size_t>(i);
    double* row = rl_.data() + r * D;
    if (!rl_ready_[r]) {
        Rng at(rl_state_);  // the generator as begin_generation found it, moved to row i
        at.discard(LevyStep::kDrawsPerStep * r * D);
        for (std::size_t j = 0; j < D; ++j) row[j] = s_.levy_scale * levy_.step(at);
        rl_ready_[r] = 1;
    }
    return row;
}

std::span<const double> Search::levy_matrix() {
    for (int i = 0; i < n_; ++i) levy_row(i);
    return rl_;
}

void Search::draw_binary_mask(Rng& rng) {
    // U = rand(1, dim) > rand(1, dim): the whole first vector, then the second.
    for (int j = 0; j < d_; ++j) ua_[j] = rng.uniform();
    for (int j = 0; j < d_; ++j) ub2_[j] = rng.uniform();
    for (int j = 0; j < d_; ++j) mask_[j] = ua_[j] > ub2_[j] ? 1 : 0;
}

MoveInfo Search::main_candidate(int i, Rng& rng, std::span<double> cand) {
    const auto D = static_cast<std::size_t>(d_);
    auto X = [&](int k, std::size_t j) { return x_[static_cast<std::size_t>(k) * D + j]; };
    MoveInfo info;

    // B.1 per-individual draws, in the reference's order.
    const double l = (a2_ - 1.0) * rng.uniform() + 1.0;  // uniform on [a2, 1]
    const std::span<const double> bA = archive_.size() > 0 ? archive_.pick(rng) : std::span<const double>(best_);
    int a1 = 0, b = 0, c = 0;
    do {  // all three redrawn together until a1, b, c, i are pairwise distinct
        a1 = static_cast<int>(rng.below(static_cast<std::size_t>(n_)));
        b = static_cast<int>(rng.below(static_cast<std::size_t>(n_)));
        c = static_cast<int>(rng.below(static_cast<std::size_t>(n_)));
    } while (a1 == i || a1 == b || c == b || c == a1 || c == i || b == i);
    const double r1 = rng.uniform();
    const double r2 = rng.uniform();
    const double r3 = rng.uniform();
    const double t2 = rng.normal();
    const double m = 1.0 - t_ / T_;  // Eq. 7
    last_r2_ = r2;
    last_m_ = m;

    std::copy(row(i).begin(), row(i).end(), cand.begin());

    // B.2 stage choice.
    if (rng.uniform() < s_.p) {
        // B.3 exploration.
        const double F = switching_factor(t_, T_, s_.cycles);  // Eq. 10
        draw_binary_mask(rng);                                 // Eq. 4
        if (r1 < F) {  // pursuers
            if (r2 < r3) {
                info.move = Move::LevyPursuit;  // Eq. 3a
                const double* rl = levy_row(i);
                for (std::size_t j = 0; j < D; ++j)
                    cand[j] += (cand[j] - X(a1, j)) * rl[j] + std::abs(t2) * mask_[j] * (X(a1, j) - X(b, j));
            } else {
                info.move = Move::DifferentialPursuit;  // Eq. 3b
                for (std::size_t j = 0; j < D; ++j) {
                    const double y = X(a1, j) + rng.uniform() * (X(b, j) - X(c, j));
                    const double q1 = rng.uniform();
                    const double q2 = rng.uniform();
                    if (q1 <= q2) cand[j] = y;
                }
            }
        } else {  // spearers (ambush)
            if (r2 < r3) {
                info.move = Move::AmbushArchive;  // Eqs. 5-6
                for (std::size_t j = 0; j < D; ++j) {
                    const double alpha = std::cos(Rng::kPi * rng.uniform()) * m;
                    cand[j] += alpha * (bA[j] - X(b, j));
                }
            } else {
                info.move = Move::AmbushResample;  // Eq. 8: a random box point, not a width
                for (std::size_t j = 0; j < D; ++j)
                    cand[j] = bA[j] + (2.0 * r2 - 1.0) * m * (lb_[j] + rng.uniform() * (ub_[j] - lb_[j]));
            }
        }
    } else {
        // B.4 attack (exploitation).
        info.move = Move::Attack;
        const double Pf = strike_failure_probability(t_, T_, s_.a);  // Eq. 16
        const double vs = 1.0 / (1.0 + std::exp(s_.alp * l));          // Eq. 11
        const double spiral = std::exp(2.0 * l) * std::cos(2.0 * Rng::kPi * l);
        info.strike_perturbed = r2 < Pf;
        for (std::size_t j = 0; j < D; ++j) {
            if (rng.uniform() < r2) {  // strike failure and retry, Eq. 14
                cand[j] += r1 * (X(a1, j) - X(b, j));
                ++info.retry_components;
            } else {  // strike, Eqs. 12-13, on the current best-so-far
                const double old = cand[j];
                cand[j] = (old + best_[j]) / 2.0 + vs * (best_[j] - old);
                if (r2 < Pf)  // Eq. 15, on the value just computed
                    cand[j] += spiral * std::abs(cand[j] - bA[j]) + (rng.uniform() * 2.0 - 1.0) * (ub_[j] - lb_[j]);
            }
        }
    }
    resample_out_of_range(cand, lb_, ub_, rng);  // B.5
    return info;
}

MoveInfo Search::cannibal_candidate(int i, Rng& rng, std::span<double> cand) {
    const auto D = static_cast<std::size_t>(d_);
    auto X = [&](int k, std::size_t j) { return x_[static_cast<std::size_t>(k) * D + j]; };
    MoveInfo info;

    // C.1
    const double l = (a2_ - 1.0) * rng.uniform() + 1.0;
    const double r1 = rng.uniform();
    const double r3 = rng.uniform();
    double r2 = last_r2_, m = last_m_;  // §7 item 3: stale by default
    if (s_.cannibal_draws == CannibalDraws::Fresh) {
        r2 = rng.uniform();
        m = 1.0 - t_ / T_;
    }
    std::copy(row(i).begin(), row(i).end(), cand.begin());

    // C.2
    const double q1 = rng.uniform();
    const double q2 = rng.uniform();
    if (q1 < q2) {
        info.move = Move::Mating;  // Eq. 19
        draw_binary_mask(rng);
        int k = 0;
        if (s_.mating_z == MatingZ::RandomOther)
            do k = static_cast<int>(rng.below(static_cast<std::size_t>(n_)));
            while (k == i);
        for (std::size_t j = 0; j < D; ++j) {
            // Reference: z = Positions(1,1), re-read for each j; for i = 0 it is
            // the candidate's own (possibly already updated) first component.
            const double z = s_.mating_z == MatingZ::RandomOther ? X(k, j) : (i == 0 ? cand[0] : X(0, 0));
            const double u = rng.uniform();  // drawn for every j, whatever U_j
            if (!mask_[j]) cand[j] = z - u * (cand[j] - z);
        }
    } else {
        int a1 = 0;
        do a1 = static_cast<int>(rng.below(static_cast<std::size_t>(n_)));
        while (a1 == i);
        const double Pt = r2 * (1.0 - t_ / T_);
        if (r1 < Pt) {
            info.move = Move::MoveAway;  // Eq. 17
            for (std::size_t j = 0; j < D; ++j) cand[j] += r3 * (cand[j] - X(a1, j));
        } else {
            info.move = Move::RotateCopy;  // Eq. 20
            const double rot = std::cos(2.0 * Rng::kPi * l) * m;
            for (std::size_t j = 0; j < D; ++j) cand[j] = X(a1, j) * rot;
        }
    }
    resample_out_of_range(cand, lb_, ub_, rng);  // C.3
    return info;
}

bool Search::select(int i, std::span<const double> cand, double f, Rng& rng) {
    auto& fi = fit_[static_cast<std::size_t>(i)];
    if (!(f < fi)) return false;  // not strictly better (NaN and +inf never are): keep Lbest_i
    fi = f;
    std::copy(cand.begin(), cand.end(), row(i).begin());
    archive_.insert(cand, rng);  // every personal-best improvement
    if (f < best_f_) {
        best_f_ = f;
        std::copy(cand.begin(), cand.end(), best_.begin());
    }
    return true;
}

// ----------------------------------------------------------------- run

double loop_budget(const Settings& s, long long max_fes, int n) {
    return s.mapping == BudgetMapping::MaxFes ? static_cast<double>(max_fes) : static_cast<double>(max_fes - n);
}

void run(const Settings& s, EvalContext& ctx, Stats* stats) {
    Stats local;
    Stats& st = stats ? *stats : local;
    const int n = ctx.population();
    auto& rng = ctx.rng();
    const double T = loop_budget(s, ctx.max_fes(), n);
    Search S(s, ctx.lower(), ctx.upper(), n, T);

    // §4 initialisation: N evaluations (a budget below N evaluates the first
    // max_fes points; the rest get +inf and can never be the best).
    S.initialise_positions(rng);
    std::vector<double> f(static_cast<std::size_t>(n));
    ctx.evaluate_batch(S.positions(), f);
    S.set_initial_values(f, rng);
    S.set_t(0);

    std::vector<double> cand(static_cast<std::size_t>(ctx.dim()));
    // One loop evaluation: false when the run must stop (§5 B.6, C.4; the
    // framework's budget ends the run at exactly max_fes).
    auto step = [&](int i, bool cannibal) {
        if (ctx.exhausted()) return false;
        const MoveInfo info = cannibal ? S.cannibal_candidate(i, rng, cand) : S.main_candidate(i, rng, cand);
        ++st.moves[static_cast<std::size_t>(info.move)];
        const double v = ctx.evaluate(cand);
        if (S.select(i, cand, v, rng)) ++st.accepted;
        S.advance();
        return S.t() <= T;
    };

    while (S.t() < T) {
        if (ctx.exhausted()) return;
        S.begin_generation(rng);  // §5 A
        ++st.generations;
        for (int i = 0; i < n; ++i)  // §5 B
            if (!step(i, false)) return;
        if (ctx.exhausted()) return;
        if (rng.uniform() < s.pc) {  // §5 C, one draw per generation
            ++st.cannibal_sweeps;
            for (int i = 0; i < n; ++i)
                if (!step(i, true)) return;
        }
    }
}

// ----------------------------------------------------------------- registration

namespace {

class MSA final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "MSA";
        i.description = "Mantis Search Algorithm: pursuit/ambush, strike and sexual-cannibalism moves, steady-state";
        i.reference =
            "M. Abdel-Basset, R. Mohamed, M. Zidan, M. Jameel, M. Abouhawwash, Mantis Search Algorithm: A novel "
            "bio-inspired algorithm for global optimization and engineering design problems, Computer Methods in "
            "Applied Mechanics and Engineering 415 (2023) 116200, doi:10.1016/j.cma.2023.116200. Reference code "
            "followed: the authors' MATLAB 'Mantis Search Algorithm (MSA) source codes demo 1.0' (M. Abdel-Basset, "
            "R. Mohamed), Levy helper from M. Jameel's MOMSA release; spec ../shared/specs/algorithms/MSA.md.";
        i.min_population = 4;
        i.params = {
            ParamSpec::real("p", 0.5, 0, 1, "probability of the exploration stage (pursuit/ambush) vs attack"),
            ParamSpec::integer("archive", 1, 1, 1000000, "archive capacity A (the reference fixes 1)"),
            ParamSpec::real("a", 0.5, 0, 1, "strike-failure factor: Pf = a (1 - t/T)"),
            ParamSpec::integer("cycles", 2, 1, 1000000, "P, number of teeth of the pursuer/spearer sawtooth F_sw"),
            ParamSpec::real("alp", 6, 0, 100, "gravitational-acceleration rate of the strike (slope of vs)"),
            ParamSpec::real("pc", 0.2, 0, 1, "probability of a sexual-cannibalism sweep after a main sweep"),
            ParamSpec::real("levy-beta", 1.5, 0.1, 1.99, "Levy index beta of the Mantegna steps"),
            ParamSpec::real("levy-scale", 0.05, 0, 10, "factor of the Levy matrix RL"),
            ParamSpec::choice("budget-T", "max_fes", {"max_fes", "max_fes-N"},
                              "schedule budget T: max_fes (reference mapping, seed) or max_fes - N (spec 7.1)"),
            ParamSpec::choice("mating-z", "first-component", {"first-component", "random-other"},
                              "Eq. 19 z: scalar X[0][0] re-read per j (reference) or component j of a random other"),
            ParamSpec::choice("cannibal-draws", "stale", {"stale", "fresh"},
                              "consumption r2 and m: stale from the main sweep (reference) or fresh per individual"),
        };
        return i;
    }

    explicit MSA(const Params& p) {
        s_.p = p.real("p");
        s_.archive_capacity = static_cast<int>(p.integer("archive"));
        s_.a = p.real("a");
        s_.cycles = static_cast<int>(p.integer("cycles"));
        s_.alp = p.real("alp");
        s_.pc = p.real("pc");
        s_.beta = p.real("levy-beta");
        s_.levy_scale = p.real("levy-scale");
        s_.mapping = p.choice("budget-T") == "max_fes" ? BudgetMapping::MaxFes : BudgetMapping::MaxFesMinusN;
        s_.mating_z = p.choice("mating-z") == "first-component" ? MatingZ::FirstComponent : MatingZ::RandomOther;
        s_.cannibal_draws = p.choice("cannibal-draws") == "stale" ? CannibalDraws::Stale : CannibalDraws::Fresh;
    }

    void minimise(EvalContext& ctx) override { run(s_, ctx); }

private:
    Settings s_;
};

}  // namespace

MH_REGISTER_OPTIMIZER(MSA)

}  // namespace mh::msa
