// The pieces shared by the NL-SHADE family (NL-SHADE-LBC, NL-SHADE-RSP-MID):
// specs ../shared/specs/algorithms/NL-SHADE-LBC.md (cited "B") and
// NL-SHADE-RSP-MID.md ("M"). What the L-SHADE family already has (CR and F
// sampling, current-to-pbest/1, the binomial crossover, the midpoint repair,
// the archive, the worst removal rules, the generalised Lehmer mean) comes
// from optimizers/shade_common.hpp; this file adds what only the NL-SHADE
// descendants do:
//
//  * the non-linear population size N(t) = round((N_min - N_init) t^(1-t) + N_init)
//    (B §3, M §3) and its schedule simulation;
//  * the p-best pool floor(max(2, N_g (p_b0 + p_b1 t))) (truncation);
//  * the rank weights exp(-k rho / N_g) of r2 from the population, drawn by
//    the inverse CDF with one uniform;
//  * the CR values sorted and dealt out by fitness rank (B §5 step 4, M §5.3);
//  * the donor draw with bounded re-draws (pbest != i, r1 != pbest, population
//    r2 not in {i, pbest, r1}; r1 = i allowed), or all distinct (B D8);
//  * the memories with the NL-SHADE rules: a smoothed generalised Lehmer mean
//    and the reset of the current slot after a generation without success.
//
// Nothing here allocates after construction, so the generation loops stay
// allocation-free. All randomness comes from the caller's mh::Rng.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "optimizers/params.hpp"
#include "optimizers/rng.hpp"
#include "optimizers/shade_common.hpp"

namespace mh::nlshade {

// ---------------------------------------------------------------------------
// Population size (B §3, M §3)

// round((n_min - n_init) t^(1-t) + n_init) clipped to [n_min, n_init], t = nfes / max_fes.
int nl_size(int n_init, int n_min, long long max_fes, long long nfes);

// The sizes of every generation of a run whose generations cost size + extra
// evaluations (extra = 0 for LBC; M's midpoints: 2 while size >= split_min, else 1;
// split_min <= 0 means always `extra`). One entry per generation (the last one
// possibly cut by the budget).
std::vector<int> nl_generation_sizes(int n_init, int n_min, long long max_fes, int extra = 0, int split_min = 0);

// p-best pool: floor(max(2, n (p0 + p1 nfes / max_fes))), never more than n.
int pbest_pool(int n, double p0, double p1, long long max_fes, long long nfes);

// ---------------------------------------------------------------------------
// Rank weights of r2 (B §3, M §3): P(rho) ∝ exp(-k rho / n), rho = 0 (best) .. n-1.
class RankWeights {
public:
    explicit RankWeights(int capacity) : cum_(static_cast<std::size_t>(capacity)) {}
    void set(int n, double k);
    int size() const { return n_; }
    double probability(int rho) const;
    // One uniform, inverse CDF: the first rho with U * total < cum[rho].
    int draw(Rng& rng) const;

private:
    std::vector<double> cum_;
    int n_ = 0;
};

// cr_of[order[rho]] = rho-th smallest of raw[0..n) (the best gets the smallest).
// `sorted` is scratch of size >= n and holds the sorted values afterwards.
void deal_sorted_cr(std::span<const double> raw, std::span<const int> order, std::span<double> sorted,
                    std::span<double> cr_of);

// ---------------------------------------------------------------------------
// Donor indices (B §5 step 5.2-5.4, M §5.4a-c)

struct DonorRule {
    int retry_cap = 25;       // re-draws of pbest (while == i) and of a population r2
    int r1_redraws = 24;      // re-draws of r1 while == pbest (B: 25 draws in all; M: 25 re-draws)
    bool strict = false;      // B D8: all of i, pbest, r1, r2 distinct, unbounded rejection
};

struct Donors {
    int pbest = 0, r1 = 0;
    int r2 = 0;               // a population slot, or an archive row if from_archive
    bool from_archive = false;
};

// pbest = order[below(p_num)], r1 = below(n), the archive coin U (drawn even
// with an empty archive): r2 from the archive (uniform) if U <= p_archive and
// the archive is not empty, else order[rho] with rho from `weights`.
Donors draw_donors(Rng& rng, int i, int n, std::span<const int> order, int p_num, const RankWeights& weights,
                   int archive_size, double p_archive, const DonorRule& rule);

// ---------------------------------------------------------------------------
// Memories (B §6.4, M §6.4)

struct MeanRule {
    double p = 2, m = 1;           // exponents: Sum w S^p / Sum w S^(p-m)
    double eps = 1e-6, fallback = 0.5;
    double smoothing = 0;          // M <- c M + (1 - c) mean
};

class Memory {
public:
    Memory(int h, double mf0, double mcr0)
        : mf_(static_cast<std::size_t>(h), mf0), mcr_(static_cast<std::size_t>(h), mcr0) {}
    int size() const { return static_cast<int>(mf_.size()); }
    double mf(int r) const { return mf_[static_cast<std::size_t>(r)]; }
    double mcr(int r) const { return mcr_[static_cast<std::size_t>(r)]; }
    const std::vector<double>& mf() const { return mf_; }
    const std::vector<double>& mcr() const { return mcr_; }
    int position() const { return k_; }
    int draw_slot(Rng& rng) const { return static_cast<int>(rng.below(mf_.size())); }
    void fill(double mf0, double mcr0);  // every slot, k = 0 (M: a restart)

    // With successes: slot k from the means, k advances. Without: if reset,
    // slot k = reset_value (F and CR) and k stays; else nothing changes.
    // Returns the slot written or -1.
    int update(std::span<const double> s_f, std::span<const double> s_cr, std::span<const double> delta,
               const MeanRule& f_rule, const MeanRule& cr_rule, bool reset, double reset_value);

private:
    std::vector<double> mf_, mcr_;
    int k_ = 0;
};

// ---------------------------------------------------------------------------
// A per-generation record for tests (allocates; the study harness never sets it).
struct GenerationRecord {
    long long generation = 0;   // 1-based over the run
    int cycle = 0;              // M: 0 = first cycle, then one per restart
    long long nfes_before = 0, nfes_after = 0;
    int size = 0, p_num = 0, size_end = 0;
    int archive_size = 0, archive_capacity = 0, archive_size_end = 0, archive_capacity_end = 0;
    int successes = 0;
    long long extra_attempts = 0;  // re-built infeasible trials
    int r2_archive = 0, r2_population = 0, r1_is_i = 0;
    std::vector<double> f, cr;      // the parameters of the trials (after resampling)
    std::vector<double> mf, mcr;    // memories at the end
    int memory_position = 0;
    // M
    bool exponential = false;       // crossover type at the start of the generation
    int midpoint_evals = 0;         // 0, 1 or 2
    double p_archive = 0;           // at the start of the generation
    double p_archive_end = 0;
    int stagnation = 0;             // the counter s after 5.6
    char restart = 0;               // 'b' bound, 's' stagnation, 0 none
};
using GenerationTrace = std::vector<GenerationRecord>;

}  // namespace mh::nlshade
