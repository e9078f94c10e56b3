// AROA: attraction-repulsion optimization algorithm (Cymerys and Oszust 2024),
// from ../shared/specs/algorithms/AROA.md. The class is declared here so that
// tests can read its batch sizes; the schedules are exposed for the same reason.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "optimizers/optimizer.hpp"

namespace mh {

namespace aroa {

// t_max = ceil((max_fes - N)/(2N)), at least 1 (section 2).
long long horizon(long long max_fes, int n);
// k(t) = floor((1 - t/t_max) N) + 1, clamped to [1, N] (section 3).
int neighbour_count(long long t, long long t_max, int n);
// m(t) = 0.5 (tanh(9 t/t_max - 2) + 1) (section 3).
double attraction_weight(long long t, long long t_max);
// CF(t) = (1 - t/t_max)^3 (section 3).
double escape_factor(long long t, long long t_max);
// The reference's guide index of the trigonometric local search (section 5.2),
// 0-based: k-1 if the first k fitness values (by index) are not all equal, else 0.
std::size_t reference_guide(std::span<const double> f, std::size_t k);

}  // namespace aroa

class AROA final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit AROA(const Params& p);
    void minimise(EvalContext& ctx) override;

    // For tests: while set, each run writes here the evaluations of the initial
    // batch, then of batches A and B of each iteration. Unset (the default), a
    // run touches no member, so one instance may run in several threads at once.
    void record_batch_sizes(std::vector<long long>* out) { batches_ = out; }

private:
    double c_, fr1_, fr2_, p1_, p2_, ef_, tr1_, tr2_, tr3_;
    std::string guide_;
    std::vector<long long>* batches_ = nullptr;
};

}  // namespace mh
