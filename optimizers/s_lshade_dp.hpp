// S-LSHADE-DP (Le Van Cuong et al., GECCO 2022 Companion; 4th of the CEC 2022
// competition), following ../shared/specs/algorithms/S-LSHADE-DP.md: the
// submitted C++ code, with the spec's section-7 alternatives as parameters.
// The pieces with rules of their own (operator choice and credit, the two F
// memories, the dynamic perturbation) are here so the tests can pin them.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "optimizers/optimizer.hpp"
#include "optimizers/shade_common.hpp"

namespace mh {

namespace slshade {

// The two mutation operators (the reference's code indices).
inline constexpr int kTarget = 0;  // T: DE/target/1/bin, v = x + F (x_r1 - x_r2)
inline constexpr int kPbest = 1;   // P: DE/current-to-pbest/1/bin

// §5 step 2a: u in [0, gamma) -> T, [gamma, 2 gamma) -> P, else the favoured one.
inline int choose_operator(double u, double gamma, int favoured) {
    if (u < gamma) return kTarget;
    if (u < 2 * gamma) return kPbest;
    return favoured;
}

// §6.5: trials made and summed strict improvements per operator since the last
// decision; decide() (every G generations) favours P iff it made trials and
// its improvement per trial is positive and larger than T's (T also loses when
// it made no trial); equal rates or no improvement favour T. Then it resets.
class OperatorCredit {
public:
    int favoured() const { return favoured_; }
    long long trials(int op) const { return trials_[static_cast<std::size_t>(op)]; }
    double improvement(int op) const { return improvement_[static_cast<std::size_t>(op)]; }
    void count_trial(int op) { ++trials_[static_cast<std::size_t>(op)]; }
    void add_improvement(int op, double delta) { improvement_[static_cast<std::size_t>(op)] += delta; }
    void decide() {
        // The reference's scan: the best positive rate, T first, strict '>'.
        int best = kTarget;
        double best_rate = 0;
        for (int op : {kTarget, kPbest}) {
            const auto o = static_cast<std::size_t>(op);
            if (trials_[o] > 0) {
                const double rate = improvement_[o] / static_cast<double>(trials_[o]);
                if (rate > best_rate) {
                    best_rate = rate;
                    best = op;
                }
            }
            trials_[o] = 0;
            improvement_[o] = 0;
        }
        favoured_ = best;
    }

private:
    int favoured_ = kTarget;
    std::array<long long, 2> trials_{0, 0};
    std::array<double, 2> improvement_{0, 0};
};

// §6.4: one F memory per operator (H slots, own write position), or one for
// both with `shared`. update() writes the operator's slot from that
// operator's successes of the generation (weighted Lehmer mean) and advances
// its position; without successes nothing changes.
class FMemories {
public:
    FMemories(int h, double f0, bool shared)
        : shared_(shared), mf_{std::vector<double>(static_cast<std::size_t>(h), f0),
                               std::vector<double>(static_cast<std::size_t>(h), f0)} {}

    int size() const { return static_cast<int>(mf_[0].size()); }
    int memory_of(int op) const { return shared_ ? 0 : op; }
    double value(int op, int r) const { return mf_[static_cast<std::size_t>(memory_of(op))][static_cast<std::size_t>(r)]; }
    const std::vector<double>& values(int op) const { return mf_[static_cast<std::size_t>(memory_of(op))]; }
    int position(int op) const { return k_[static_cast<std::size_t>(memory_of(op))]; }
    int draw_slot(Rng& rng) const { return static_cast<int>(rng.below(mf_[0].size())); }

    // Returns the slot written, or -1.
    int update(int op, std::span<const double> s_f, std::span<const double> delta) {
        if (s_f.empty()) return -1;
        const auto m = static_cast<std::size_t>(memory_of(op));
        const int slot = k_[m];
        mf_[m][static_cast<std::size_t>(slot)] = shade::weighted_lehmer_mean(s_f, delta);
        k_[m] = (slot + 1) % size();
        return slot;
    }

private:
    bool shared_;
    std::array<std::vector<double>, 2> mf_;
    std::array<int, 2> k_{0, 0};
};

// §6.6 step 2: each coordinate, with probability `prob` (coin U <= prob), is
// mixed with a uniform point of the box: x_j <- alpha x_j + (1 - alpha) (lb_j +
// U'_j (ub_j - lb_j)). Draw order per coordinate: the coin, then U'_j if the
// coordinate is selected. `uniform()` gives the U[0, 1) draws. Returns the
// number of coordinates mixed.
template <class Uniform>
int perturb_point(std::span<double> x, std::span<const double> lb, std::span<const double> ub, double alpha,
                  double prob, Uniform&& uniform) {
    int mixed = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
        if (uniform() <= prob) {
            const double r = lb[j] + uniform() * (ub[j] - lb[j]);
            x[j] = alpha * x[j] + (1.0 - alpha) * r;
            ++mixed;
        }
    }
    return mixed;
}

// An optional per-generation record for tests (allocates; the harness never
// switches it on).
struct GenerationRecord {
    long long generation = 0;  // 1-based
    long long nfes_start = 0, nfes_trial = 0, nfes_end = 0;
    int size = 0, size_end = 0;
    int p_num = 0;                                  // used in this generation
    int archive_size = 0, archive_capacity = 0;     // at the start
    int archive_size_end = 0, archive_capacity_end = 0;
    int favoured = 0;                               // best_op used in this generation
    int favoured_end = 0;                           // after the credit step
    int successes = 0, perturbed = 0;
    std::vector<int> op, changed;                   // per trial: operator, coordinates differing from the parent
    std::vector<double> f, cr;                      // per trial
    std::vector<double> mf_target, mf_pbest;        // memories at the end
    std::vector<int> stagnation;                    // counters at the end
    std::vector<double> fitness;                    // population fitness at the end
};
using GenerationTrace = std::vector<GenerationRecord>;

}  // namespace slshade

class SLshadeDp final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit SLshadeDp(const Params& p);
    void minimise(EvalContext& ctx) override;

    // Tests only: a record per completed generation (allocates).
    void set_trace(slshade::GenerationTrace* trace) { trace_ = trace; }

private:
    int n_min_, h_, credit_period_;
    long long stagnation_limit_;
    double r_arc_, p_, f0_, f_scale_, gamma_, perturb_prob_, cr_switch_, stagnation_start_;
    bool target1_cr_zero_, equal_move_resets_, perturb_before_reduction_, shared_f_memory_;
    slshade::GenerationTrace* trace_ = nullptr;
};

}  // namespace mh
