// MSA, the Mantis Search Algorithm (../shared/specs/algorithms/MSA.md), split
// into pieces that tests can drive one at a time. The registered optimizer
// (msa.cpp) is msa::run() with the Settings read from its Params.
//
// Section numbers (§) refer to MSA.md. Indices are 0-based here (the spec
// text is 1-based). The spec's order of random draws is followed where it
// gives one (which is everywhere except inside the Lévy matrix, see
// begin_generation()).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "optimizers/context.hpp"
#include "optimizers/levy.hpp"
#include "optimizers/rng.hpp"

namespace mh::msa {

// §2 "Mapping from max_fes" and §7 item 1: the evaluation budget T of the
// main loop's schedules.
enum class BudgetMapping {
    MaxFes,          // T = max_fes (recommended; reproduces the seed)
    MaxFesMinusN,    // T = max_fes - N (schedules end exactly with the budget)
};
// §7 item 2: the z of the mating move (Eq. 19).
enum class MatingZ {
    FirstComponent,  // the scalar X[0][0], re-read for every j (reference)
    RandomOther,     // component j of a random other individual (one per individual)
};
// §7 item 3: r2 and m in the consumption move (Eqs. 17, 20).
enum class CannibalDraws {
    Stale,           // the r2 and m of the last individual of the main sweep (reference)
    Fresh,           // r2 redrawn, m = 1 - t/T recomputed per individual
};

// §3, defaults from the reference code.
struct Settings {
    double p = 0.5;            // exploration (pursuit/ambush) vs attack, per individual
    int archive_capacity = 1;  // A
    double a = 0.5;            // strike-failure factor: Pf = a (1 - t/T)
    int cycles = 2;            // P, the teeth of the sawtooth F_sw
    double alp = 6.0;          // slope of vs = 1 / (1 + exp(alp l))
    double pc = 0.2;           // probability of a sexual-cannibalism sweep
    double beta = 1.5;         // Lévy index
    double levy_scale = 0.05;  // RL = levy_scale * Lévy(N x D)
    BudgetMapping mapping = BudgetMapping::MaxFes;
    MatingZ mating_z = MatingZ::FirstComponent;
    CannibalDraws cannibal_draws = CannibalDraws::Stale;
};

// §3 derived schedules. t is the loop-evaluation counter, T the budget.
// F_sw = 1 - rem(t, T/P) / (T/P), with a floating-point remainder.
double switching_factor(double t, double T, int cycles);
// Pf = a (1 - t/T) (Eq. 16).
double strike_failure_probability(double t, double T, double a);

// §6 boundary: every component outside [lb_j, ub_j] becomes lb_j + U (ub_j - lb_j),
// one fresh U per such component, in index order; in-range components are kept
// bit for bit. (A NaN component counts as out of range.)
void resample_out_of_range(std::span<double> x, std::span<const double> lb, std::span<const double> ub, Rng& rng);

// §6 archive: append while not full, otherwise overwrite a uniformly chosen
// slot (one Rng::below(A) draw, even for A = 1, as the reference's randi(A)).
class Archive {
public:
    Archive(int capacity, int dim);
    void insert(std::span<const double> x, Rng& rng);
    // A uniformly chosen member: one Rng::below(size()) draw (randi(size)).
    std::span<const double> pick(Rng& rng) const;
    int size() const noexcept { return size_; }
    int capacity() const noexcept { return capacity_; }
    std::span<const double> member(int k) const;

private:
    int capacity_;
    int dim_;
    int size_ = 0;
    std::vector<double> rows_;
};

// Which update produced a candidate (§5 probability summary).
enum class Move : int {
    LevyPursuit,          // Eq. 3a
    DifferentialPursuit,  // Eq. 3b
    AmbushArchive,        // Eqs. 5-6
    AmbushResample,       // Eq. 8
    Attack,               // Eqs. 11-16
    Mating,               // Eq. 19
    MoveAway,             // Eq. 17
    RotateCopy,           // Eq. 20
};
inline constexpr int kMoveCount = 8;

struct MoveInfo {
    Move move = Move::Attack;
    bool strike_perturbed = false;  // Attack: r2 < Pf, Eq. 15 applied to the strike components
    int retry_components = 0;       // Attack: components that took Eq. 14
};

// The state of one run: population (= personal bests, §6), their values,
// best-so-far, archive, counter t and budget T. The bounds lb, ub are viewed,
// not copied: they must outlive the Search.
class Search {
public:
    Search(const Settings& s, std::span<const double> lb, std::span<const double> ub, int n, double T);

    int size() const noexcept { return n_; }
    int dim() const noexcept { return d_; }
    double t() const noexcept { return t_; }
    double T() const noexcept { return T_; }
    void set_t(double t) noexcept { t_ = t; }
    void advance() noexcept { t_ += 1.0; }  // after each loop evaluation (§5 B.6, C.4)

    std::span<double> row(int i) { return {x_.data() + static_cast<std::size_t>(i) * d_, static_cast<std::size_t>(d_)}; }
    std::span<const double> row(int i) const {
        return {x_.data() + static_cast<std::size_t>(i) * d_, static_cast<std::size_t>(d_)};
    }
    std::span<const double> positions() const noexcept { return x_; }
    double fitness(int i) const { return fit_[static_cast<std::size_t>(i)]; }
    std::span<const double> best() const noexcept { return best_; }
    double best_value() const noexcept { return best_f_; }
    const Archive& archive() const noexcept { return archive_; }
    double a2() const noexcept { return a2_; }
    // The whole Lévy matrix of this generation (every row computed now if not yet).
    std::span<const double> levy_matrix();

    // §4.1: x_ij = lb_j + U (ub_j - lb_j), row by row.
    void initialise_positions(Rng& rng);
    // §4.3-4: the values of the initial points, in index order; each strict new
    // best-so-far is stored and inserted into the archive.
    void set_initial_values(std::span<const double> f, Rng& rng);

    // §5 A: RL = levy_scale * Lévy(N x D) (row by row, u then v per entry) and
    // a2 = -1 - t/T. The stream advances past the N x D steps at once, but a
    // row is computed only when read (only Eq. 3a reads one): from the saved
    // position of its draws, so its values are those of drawing the whole
    // matrix here, and every later draw is unchanged.
    void begin_generation(Rng& rng);
    // §5 B.1-5: the main-sweep candidate of individual i, written to cand.
    MoveInfo main_candidate(int i, Rng& rng, std::span<double> cand);
    // §5 C.1-3: the cannibalism-sweep candidate of individual i.
    MoveInfo cannibal_candidate(int i, Rng& rng, std::span<double> cand);
    // §6 selection: strict improvement of the personal best; returns whether accepted.
    bool select(int i, std::span<const double> cand, double f, Rng& rng);

    // The r2 and m last drawn in a main sweep (used stale by §5 C).
    double last_r2() const noexcept { return last_r2_; }
    double last_m() const noexcept { return last_m_; }
    void set_stale(double r2, double m) noexcept {
        last_r2_ = r2;
        last_m_ = m;
    }

private:
    void draw_binary_mask(Rng& rng);  // U_j = [U' > U''], D then D uniforms
    const double* levy_row(int i);    // row i of RL, computed on first use

    Settings s_;
    std::span<const double> lb_, ub_;
    int n_, d_;
    double T_;
    double t_ = 0;
    std::vector<double> x_;    // N x D, row-major; equals the personal bests
    std::vector<double> fit_;  // LFit
    std::vector<double> best_;
    double best_f_;
    Archive archive_;
    LevyStep levy_;
    std::vector<double> rl_;   // N x D, the rows computed so far this generation
    std::vector<unsigned char> rl_ready_;  // per row: computed
    std::uint64_t rl_state_ = 0;           // Rng state at the first draw of RL
    double a2_ = -1;
    double last_r2_ = 0, last_m_ = 1;
    std::vector<double> ua_, ub2_;  // scratch for the binary mask
    std::vector<unsigned char> mask_;
};

// Counters of a run, for tests.
struct Stats {
    long long generations = 0;      // main sweeps started
    long long cannibal_sweeps = 0;  // cannibalism sweeps started
    std::array<long long, kMoveCount> moves{};
    long long accepted = 0;
};

// T for the given budget (§2).
double loop_budget(const Settings& s, long long max_fes, int n);

// A whole run on ctx (§4, §5). Throws std::invalid_argument for N < 4.
void run(const Settings& s, EvalContext& ctx, Stats* stats = nullptr);

}  // namespace mh::msa
