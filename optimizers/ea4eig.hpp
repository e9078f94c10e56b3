// EA4eig (Bujok, Kolenovsky, CEC 2022): four evolutionary algorithms (CoBiDE,
// IDEbd, CMA-ES, jSO) share one population; each generation a roulette wheel
// over their success counts picks one, which reads and writes the whole
// population; CoBiDE, IDE and jSO use the Eigen crossover in 40 % of their
// generations. Spec: ../shared/specs/algorithms/EA4eig.md. The default is the
// authors' submitted MATLAB code; the section-7 alternatives are parameters.
// The roulette and the per-generation record are here for the tests.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "optimizers/optimizer.hpp"

namespace mh {

namespace ea4eig {

inline constexpr int kComponents = 4;  // 1 CoBiDE, 2 IDE, 3 CMA-ES, 4 jSO (0-based here: 0..3)

// The cooperation counts n_h and their roulette (spec 5.1 steps 1-2, 4).
struct Roulette {
    std::array<long long, kComponents> counts{};
    long long n0 = 2;
    double delta = 0.05;

    explicit Roulette(long long n0_ = 2, double delta_ = 0.05) : n0(n0_), delta(delta_) { counts.fill(n0_); }
    // Component (0-based) for one uniform u: 1 + #{h : cp_h < u}, cp_h the
    // cumulative shares (strict '<'), as a 0-based index.
    int choose(double u) const;
    // After the choice, with the same counts: if min n_h / sum n_h < delta,
    // every count returns to n0. Returns whether it reset.
    bool reset_if_needed();
    void add(int component, long long successes) { counts[static_cast<std::size_t>(component)] += successes; }
    double probability(int component) const;
};

// One completed generation (tests only; recording allocates).
struct GenerationRecord {
    long long generation = 0;       // 1-based
    long long fes_before = 0;
    int size = 0;                   // N_g of the generation
    int component = 0;              // 0..3
    std::array<long long, kComponents> counts_before{};
    bool reset = false;
    bool eigen = false;             // Eigen crossover this generation
    int successes = 0;              // s_c
    int outside = 0;                // trials evaluated outside the box
    int size_end = 0;               // after the size reduction
    int archive_size_end = 0, archive_capacity_end = 0;
    std::vector<double> mf, mcr;    // jSO memories at the end
    long long ide_g = 0, ide_gt = 0;
    double sigma = 0;               // CMA-ES step size at the end
    int cma_mu = 0;
    double cma_mueff = 0;
    bool cma_stop = false;          // the CMA-ES stop test fired
};
using GenerationTrace = std::vector<GenerationRecord>;

}  // namespace ea4eig

class Ea4eig final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit Ea4eig(const Params& p);
    void minimise(EvalContext& ctx) override;

    // Tests only: a record per completed generation.
    void set_trace(ea4eig::GenerationTrace* trace) { trace_ = trace; }

    struct Settings {
        int n_min;
        long long n0;
        double delta, p_eig, eig_fraction, target_error;
        bool jso_eig_repair, cma_stop_reset, ide_candidates, ide_counter_all, eig_cr_own, jso_sticky, force_jrand,
            success_ties, cma_replace_ties, cobide_regen_on_tie;
        double ide_sd, ide_current_base_prob, jso_cr_sd, jso_diff_sign, cma_stop_fitness, cma_max_axis_ratio,
            cma_sigma0_factor;
        int jso_h;
        double jso_arc_rate, jso_p_max, jso_p_min;
    };

private:
    Settings s_;
    ea4eig::GenerationTrace* trace_ = nullptr;
};

}  // namespace mh
