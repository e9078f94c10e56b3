// The pieces shared by the L-SHADE family (LSHADE, LSHADE_cnEpSin,
// LSHADE_SPACMA): one implementation each, parameterised where the three
// reference codes differ. Specs: ../shared/specs/algorithms/LSHADE.md (cited
// "L"), LSHADE_cnEpSin.md ("E") and LSHADE_SPACMA.md ("S"); section numbers
// refer to them.
//
//  * linear population size reduction (LPSR): the planned size N_plan(nfes),
//    the new size after a generation, a simulation of the whole schedule (the
//    generation count, E §3 "G_max"), and the removal of the worst individuals
//    (L §5 step 6, E/S §5 step 13) with either tie rule;
//  * parameter sampling: CR ~ N(M_CR, 0.1) clipped, ⊥ -> 0; F (and freq) ~
//    Cauchy(M, 0.1) re-drawn while <= 0, truncated at 1 (L §5 step 2b/c);
//  * the success-history memories with the weighted Lehmer mean and the
//    terminal value ⊥ (stored as -1), sticky (E/S §6.4) or not (L §6.4);
//  * current-to-pbest/1 with archive: index draws (r1, r2 by rejection on
//    plain indices, p-best from the sorted order) and the mutant;
//  * the midpoint bound repair with the target parent (L §6.1, E/S §6.1);
//  * the two archive rules: L-SHADE's C++ archive (append, random overwrite
//    when full, truncation on shrink; L §6.3) and JADE's (append, drop exact
//    duplicates, random subset when too large; E/S §6.3).
//
// All randomness comes from the caller's mh::Rng. Nothing here allocates after
// construction / reserve, so the generation loops stay allocation-free.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "optimizers/params.hpp"
#include "optimizers/rng.hpp"

namespace mh::shade {

// The terminal value ⊥ of a CR (or freq) memory slot (L §6.4: stored as -1).
inline constexpr double kTerminal = -1.0;

// Round half away from zero (C round / MATLAB round), as an int.
inline int round_int(double v) { return static_cast<int>(std::round(v)); }

// ---------------------------------------------------------------------------
// Population size and the evaluation schedule

// How N_init is chosen (L/E/S §2): the framework's population (the paper's
// comparison, N = 100) or the reference programs' own default round(18 D).
// initial_population() reads any rule "<k>D" as round(k D) (NL-SHADE-LBC's
// 23D, NL-SHADE-RSP-MID's 5D).
ParamSpec population_rule_param();
int initial_population(const std::string& rule, int framework_population, int dim);
// initial_population(), refused with std::invalid_argument naming `algorithm`
// when it is below max(4, n_min).
int checked_initial_population(const char* algorithm, const std::string& rule, int framework_population, int dim,
                               int n_min);

// The budget the schedules are planned for: the LPSR plan, the half-budget
// switch and (cnEpSin) the G_max simulation. Parameter `schedule_max_fes`: 0 =
// the run's own budget (the specs' rule); > 0 = that many evaluations while the
// run still stops at its own budget: the variant of E §8 and S §8 (an
// unadapted CEC 2017 wrapper planning for 10,000 D = 100,000 at D = 10).
ParamSpec schedule_budget_param();
inline long long schedule_budget(long long schedule_max_fes, long long run_max_fes) {
    return schedule_max_fes > 0 ? schedule_max_fes : run_max_fes;
}

// N_plan(nfes) = round(((N_min - N_init) / max_fes) * nfes + N_init)  (L §3).
int lpsr_planned_size(int n_init, int n_min, long long max_fes, long long nfes);

// The size after a generation that ended with nfes evaluations used (L §5 step
// 6): N_g unchanged if N_g <= N_plan, else max(N_plan, N_min) (and never more
// than N_g).
int lpsr_next_size(int n_g, int n_init, int n_min, long long max_fes, long long nfes);

// The whole schedule, simulated before the run (E §3, the G_max loop): the
// population size of every generation (one entry per generation, the last one
// possibly truncated by the budget). Its size is the generation count G_max.
std::vector<int> lpsr_generation_sizes(int n_init, int n_min, long long max_fes);
long long lpsr_generation_count(int n_init, int n_min, long long max_fes);

// Which of several equally worst individuals goes first.
enum class WorstTie {
    LowestIndex,   // L §5 step 6: scan from 0 with strict '>'
    HighestIndex,  // E/S §5 step 13: stable ascending sort, remove the last
};

// Removes `count` individuals one at a time, each time the one with the largest
// fitness, compacting rows x (n x dim, row-major) and fit; survivors keep their
// relative order. NaN counts as the worst. Returns the new size n - count.
// `carry` (if not empty: n values) is a per-individual counter compacted with
// them (S-LSHADE-DP's stagnation counters travel with their individuals).
int remove_worst(std::span<double> x, std::span<double> fit, int n, int dim, int count, WorstTie tie,
                 std::span<int> carry = {});

// The NL-SHADE codes' removal (NL-SHADE-LBC.md §6.5, NL-SHADE-RSP-MID.md
// §6.7, option worst_removal = code): `count` times, the first slot with the
// largest fitness among all n pre-reduction slots (the vacated end slots keep
// stale copies) is removed by shifting the later slots down (slot n-1 keeps
// its content); finally the first n - count slots are kept. Equals
// remove_worst(LowestIndex) whenever count <= 1. Returns n - count.
int remove_worst_stale_scan(std::span<double> x, std::span<double> fit, int n, int dim, int count);

// Strict weak "better than" on fitness values with NaN last.
inline bool fitness_less(double a, double b) { return a < b || (!std::isnan(a) && std::isnan(b)); }

// order[0..n) = indices sorted by fitness ascending, ties by index (a stable
// sort, without the allocation of std::stable_sort).
void sort_by_fitness(std::span<const double> fit, std::span<int> order);

// p-best pool size max(2, round(p * N)), never more than N (L §3, E/S §3).
int pbest_count(double p, int n);

// ---------------------------------------------------------------------------
// Parameter sampling (L §5 step 2b, 2c)

// CR: 0 if the slot is ⊥, else N(m, sd) clipped to [0, 1].
inline double sample_cr(Rng& rng, double m, double sd = 0.1) {
    if (m == kTerminal) return 0.0;
    const double cr = rng.normal(m, sd);
    return cr < 0 ? 0.0 : (cr > 1 ? 1.0 : cr);
}

// Cauchy(m, scale) = m + scale * tan(pi (U - 0.5)), re-drawn while <= 0, then
// truncated to 1. Used for F (all three) and for cnEpSin's freq.
inline double sample_cauchy_unit(Rng& rng, double m, double scale = 0.1) {
    double v;
    do v = rng.cauchy(m, scale);
    while (!(v > 0));
    return v < 1 ? v : 1.0;
}

// ---------------------------------------------------------------------------
// Success-history memories (L §6.4, E §6.4, S §6.4)

// The generalised (biased) Lehmer mean of the NL-SHADE family,
// Sum w v^p / Sum w v^(p-m), w_k = delta_k / Sum delta (NL-SHADE-LBC.md §6.4;
// p = 2, m = 1 is the weighted Lehmer mean of NL-SHADE-RSP-MID.md §6.4).
// IEEE powers: a value 0 with p - m < 0 makes the denominator +inf and the
// mean 0. If |denominator| <= eps the result is `fallback`.
double generalized_lehmer_mean(std::span<const double> values, std::span<const double> delta, double p, double m,
                               double eps, double fallback);

// Sum w v^2 / Sum w v with w_k = delta_k / Sum delta: the weighted Lehmer
// mean. If the deltas do not give usable weights (their sum is 0 or not
// finite, e.g. an improvement from +inf) every success weighs the same.
// Returns NaN if Sum w v == 0 (the caller decides what that means).
double weighted_lehmer_mean(std::span<const double> values, std::span<const double> delta);

enum class TerminalRule {
    Reset,     // L §6.4 (C++ 1.0): ⊥ iff Sum w CR == 0; a ⊥ slot is overwritten at its next turn
    Sticky,    // E/S §6.4 (and the L-SHADE paper, L §7 D3): ⊥ if max(S) == 0 or the slot is ⊥
    Averaged,  // EA4eig's jSO (EA4eig.md §6.4): ⊥ as Sticky, then averaged with the old value like
               // any other value, so only a slot holding exactly ⊥ stays ⊥
};

// How a memory is written beyond the plain rule (defaults: L-SHADE's).
struct MemoryRules {
    int fixed_tail = 0;             // jSO: the last slots are never written (k wraps at H - fixed_tail)
    bool average_with_old = false;  // jSO: M <- (new + old) / 2 (a ⊥ of the Sticky rule is stored as is)
};

// The new value of a memory slot with a terminal value (CR, freq).
double updated_slot_with_terminal(double old, std::span<const double> values, std::span<const double> delta,
                                  TerminalRule rule);

// M_F and M_CR with their write position k (L §4 step 4, §6.4).
class SuccessMemory {
public:
    SuccessMemory(int h, double mf0, double mcr0, TerminalRule rule, MemoryRules rules = {})
        : mf_(static_cast<std::size_t>(h), mf0), mcr_(static_cast<std::size_t>(h), mcr0), rule_(rule),
          rules_(rules) {}

    // Sets one slot (jSO's fixed last slot 0.9 / 0.9).
    void set_slot(int r, double mf, double mcr) {
        mf_[static_cast<std::size_t>(r)] = mf;
        mcr_[static_cast<std::size_t>(r)] = mcr;
    }

    int size() const { return static_cast<int>(mf_.size()); }
    double mf(int r) const { return mf_[static_cast<std::size_t>(r)]; }
    double mcr(int r) const { return mcr_[static_cast<std::size_t>(r)]; }
    const std::vector<double>& mf() const { return mf_; }
    const std::vector<double>& mcr() const { return mcr_; }
    int position() const { return k_; }

    // The memory slot r_i of one individual: uniform in {0..H-1}.
    int draw_slot(Rng& rng) const { return static_cast<int>(rng.below(mf_.size())); }

    // Writes slot k from this generation's successes and advances k; returns the
    // slot written, or -1 (nothing changed, k not advanced) when there are none.
    int update(std::span<const double> s_f, std::span<const double> s_cr, std::span<const double> delta);

private:
    std::vector<double> mf_, mcr_;
    TerminalRule rule_;
    MemoryRules rules_;
    int k_ = 0;
};

// A generation's successes: the parameters used and the improvement.
struct Successes {
    std::vector<double> f, cr, extra, delta;  // extra: freq (cnEpSin)
    void reserve(std::size_t n) { f.reserve(n); cr.reserve(n); extra.reserve(n); delta.reserve(n); }
    void clear() { f.clear(); cr.clear(); extra.clear(); delta.clear(); }
    std::size_t size() const { return f.size(); }
};

// ---------------------------------------------------------------------------
// current-to-pbest/1 with archive (L §5 step 2d-2h, E §5 step 4-5, S §5 step 4-5)

struct DonorIndices {
    int pbest, r1, r2;  // r2 >= n means archive member r2 - n
};

// pbest = order[u], u in {0..p_num-1}; r1 in {0..n-1} \ {i}; r2 in
// {0..n+archive-1} \ {i, r1}, both by rejection on plain indices. p_num = 0:
// no p-best is drawn (pbest = -1), for mutations without one (S-LSHADE-DP's
// DE/target/1).
inline DonorIndices draw_donors(Rng& rng, int i, int n, int archive_size, std::span<const int> order, int p_num) {
    DonorIndices d{-1, 0, 0};
    if (p_num > 0) d.pbest = order[rng.below(static_cast<std::size_t>(p_num))];
    do d.r1 = static_cast<int>(rng.below(static_cast<std::size_t>(n)));
    while (d.r1 == i);
    do d.r2 = static_cast<int>(rng.below(static_cast<std::size_t>(n + archive_size)));
    while (d.r2 == i || d.r2 == d.r1);
    return d;
}

// v = x + F (x_pbest - x) + F (x_r1 - x_r2), all D coordinates.
inline void current_to_pbest(std::span<const double> x, std::span<const double> xp, std::span<const double> xr1,
                             std::span<const double> xr2, double f, std::span<double> v) {
    for (std::size_t j = 0; j < v.size(); ++j) v[j] = x[j] + f * (xp[j] - x[j]) + f * (xr1[j] - xr2[j]);
}

// Midpoint repair with the target parent: v_j < lb_j -> (lb_j + x_j)/2,
// v_j > ub_j -> (ub_j + x_j)/2 (L §6.1). Returns whether anything changed.
inline bool repair_midpoint(std::span<double> v, std::span<const double> parent, std::span<const double> lb,
                            std::span<const double> ub) {
    bool changed = false;
    for (std::size_t j = 0; j < v.size(); ++j) {
        if (v[j] < lb[j]) {
            v[j] = (lb[j] + parent[j]) / 2;
            changed = true;
        } else if (v[j] > ub[j]) {
            v[j] = (ub[j] + parent[j]) / 2;
            changed = true;
        }
    }
    return changed;
}

// The binomial crossover mask: m_j = (U_j < CR or j == jrand), jrand uniform
// in {0..D-1}, one uniform per coordinate (1 = take the mutant).
inline void draw_crossover_mask(Rng& rng, double cr, std::span<unsigned char> mask) {
    const std::size_t jrand = rng.below(mask.size());
    for (std::size_t j = 0; j < mask.size(); ++j) mask[j] = (rng.uniform() < cr || j == jrand) ? 1 : 0;
}

// Binomial crossover in place: v_j stays where U_j < CR or j == jrand, else it
// becomes x_j (the same draws as draw_crossover_mask).
inline void binomial_crossover(Rng& rng, double cr, std::span<const double> x, std::span<double> v) {
    const std::size_t jrand = rng.below(v.size());
    for (std::size_t j = 0; j < v.size(); ++j)
        if (!(rng.uniform() < cr || j == jrand)) v[j] = x[j];
}

// ---------------------------------------------------------------------------
// An optional per-generation record for tests and diagnostics (never used by
// the study harness; recording allocates, so only tests switch it on).
struct GenerationRecord {
    long long generation = 0;   // 1-based
    long long nfes_before = 0;  // evaluations used when the generation started
    int size = 0;               // N_g of this generation
    int p_num = 0;
    int archive_size = 0;       // at the start of the generation
    int archive_capacity = 0;
    int successes = 0;
    std::vector<double> f, cr;  // parameters used, per individual
    // End of the generation (after memory update and reduction).
    std::vector<double> mf, mcr, mextra;  // memories (mextra: M_freq or M_FCP)
    int archive_size_end = 0, archive_capacity_end = 0, size_end = 0;
    // cnEpSin
    int config = 0;          // 0: second half, 1 or 2: the sinusoidal configuration
    bool rotated = false;    // covariance-matrix crossover this generation
    int outside = 0;         // trials outside the box
    // SPACMA
    int class2 = 0;          // CMA-ES trials
    double sigma = 0;        // after the CMA-ES update
    bool hybrid = false;     // after this generation
    int decompositions = 0;  // eigen-decompositions so far
};
using GenerationTrace = std::vector<GenerationRecord>;

// ---------------------------------------------------------------------------
// The archive of the current-to-pbest/1 mutation: rows of length D, at most
// `capacity()` of them. Two insertion rules:
//  * L-SHADE's C++ rule (L §6.3), insert_lshade(): one row per strict
//    improvement, appended while there is room, else a uniformly random slot
//    in {0..A_max-1} is overwritten; only when A_max > 1.
//  * JADE's rule (E/S §6.3), append_unique() for each defeated parent, then
//    shrink_random() to A_max: exact duplicate rows are dropped (the copy
//    already present stays; rows are never duplicated, so a new row is only
//    compared with the rows present), and if more than A_max rows remain a
//    uniformly random subset of A_max is kept.
// Shrinking after a population reduction: shrink_truncate() keeps slots
// 0..A_max-1 (L §5 step 6); shrink_random() keeps a random subset (E/S §5
// step 13, and the L-SHADE paper, L §7 D2). The random subset is drawn by a
// partial Fisher-Yates shuffle of the rows in place (slot i swaps with a
// uniform slot in {i..n-1}, i = 0..A_max-1): the distribution of the
// reference's "random permutation, first A_max" without an index buffer.
class Archive {
public:
    // storage_rows: the most rows ever held (A_max for L-SHADE, A_max + N_init
    // for the JADE rule, which appends a whole generation before shrinking).
    Archive(int dim, int storage_rows)
        : dim_(dim), rows_(static_cast<std::size_t>(dim) * static_cast<std::size_t>(std::max(storage_rows, 0))),
          fit_(static_cast<std::size_t>(std::max(storage_rows, 0)), std::numeric_limits<double>::quiet_NaN()) {}

    int size() const { return size_; }
    int capacity() const { return capacity_; }
    std::span<const double> row(int a) const {
        return {rows_.data() + static_cast<std::size_t>(a) * static_cast<std::size_t>(dim_),
                static_cast<std::size_t>(dim_)};
    }

    void insert_lshade(Rng& rng, std::span<const double> x);
    void append_unique(std::span<const double> x);
    // NL-SHADE-LBC's rule (NL-SHADE-LBC.md §6.3): rows carry their fitness;
    // append while there is room, else probe q uniform in {0..A_max-1} and
    // re-probe (at most A_max times) while the stored fitness is below fx;
    // overwrite the last probed slot.
    void insert_fitness_aware(Rng& rng, std::span<const double> x, double fx);
    double fitness(int a) const { return fit_[static_cast<std::size_t>(a)]; }
    void shrink_truncate(int a_max);
    // EA4eig's jSO (EA4eig.md §5.6 step 3): while more than A_max rows, remove
    // row below(size); the others keep their order.
    void shrink_remove_random(Rng& rng, int a_max);
    void shrink_random(Rng& rng, int a_max);

private:
    int storage_rows() const { return static_cast<int>(rows_.size() / static_cast<std::size_t>(dim_)); }
    int dim_;
    std::vector<double> rows_;
    std::vector<double> fit_;  // per row; NaN unless inserted by insert_fitness_aware
    int size_ = 0;
    int capacity_ = 0;
};

// Archive capacity at the start: the specs recommend round(r_arc N_init); the
// MATLAB references use the unrounded product (effectively its floor).
ParamSpec archive_start_rounding_param();
int archive_start_capacity(const std::string& rounding, double r_arc, int n_init);

}  // namespace mh::shade
