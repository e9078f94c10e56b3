// SiMIDCS: self-improving and multi-level differentiated creative search
// (../shared/specs/algorithms/SiMIDCS.md). The class is declared here so that
// tests can read its per-iteration evaluation counts; the helpers below are
// the deterministic schedules of the spec, exposed for the same reason.
#pragma once

#include <string>
#include <vector>

#include "optimizers/optimizer.hpp"

namespace mh {

namespace simidcs {

enum class Role { High, Average, LowCandidate };

// Role of the 1-based rank (section 3; section 7 item 9). Code split: Low
// candidates are the ranks > 0.95*N (double precision), High ranks 1-2, the
// rest Average. Literal split: the worst floor(0.95*N) ranks are Low. The Low
// test comes first, as in section 5.2 step 5.
Role role(int rank, int n, bool literal_split);

// T_max (section 3; item 24): floor(max_fes/N), or floor((max_fes-N)/N); at least 1.
long long horizon(long long max_fes, int n, bool minus_init);

// k_t (section 3, Eq. 59; item 8): q = 1.0 - double(t)/double(T_max), then
// floor(q*N) + 1 (or ceil(q*N)), clamped to [1, N].
int neighbour_count(long long t, long long t_max, int n, bool ceil_rule);

}  // namespace simidcs

class SiMIDCS final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit SiMIDCS(const Params& p);
    void minimise(EvalContext& ctx) override;

    // For tests: while set, each run writes here [0] = evaluations of the
    // initialisation, [t] = those of iteration t. Unset (the default), a run
    // touches no member, so one instance may run in several threads at once.
    void record_evaluations_per_iteration(std::vector<long long>* out) { evals_ = out; }

private:
    struct Settings {
        bool base_self = false;          // item 1
        bool paper_pairing = false;      // item 2
        bool r2_pool_high = false;       // item 2 (pool {3..N} instead of {ngS+1..N})
        double beta = 2.375;             // item 3
        bool ar_normalise = true;        // item 6
        bool ar_flipped = false;         // item 4
        bool ar_euclidean = false;       // item 5
        bool ar_snapshot_fitness = false;  // item 7
        bool ceil_neighbours = false;    // item 8
        bool literal_split = false;      // item 9
        bool a_per_iteration = false;    // item 10
        bool rp_old_branch = true;       // item 12
        bool correction_per_iteration = false;  // item 14
        bool rp_choice_reuse = false;    // item 15
        bool partner_c1c2 = false;       // item 16
        bool generational = false;       // item 18
        bool parent_midpoint = false;    // item 19
        bool linnik_indicator = false;   // item 21
        std::string init = "halton-rr2"; // item 23
        bool horizon_minus_init = false; // item 24
        double pc = 0.5;
        double prb = 0.2;
    } s_;
    std::vector<long long>* evals_ = nullptr;
};

}  // namespace mh
