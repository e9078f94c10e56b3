// Small problems for tests: cheap, exactly known, no data files.
#pragma once

#include <vector>

#include "optimizers/problem.hpp"

namespace mh::test {

// f(x) = sum (x_j - s_j)^2 + bias on [lo, hi]^D, with s_j = shift_j fixed
// (s_j = 0.37 * (j + 1) - 0.6 * hi * ((j % 3) == 0), inside the box).
class ShiftedSphere final : public Problem {
public:
    ShiftedSphere(int dim, double lo = -100, double hi = 100, double bias = 0);
    double evaluate(std::span<const double> x) const override;
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override;
    const std::vector<double>& shift() const { return shift_; }

private:
    std::vector<double> shift_;
    double bias_;
};

// Path to ../shared (MHBENCH_SHARED env var overrides the build-time default).
std::string shared_dir();
// The source tree and the build tree of this build.
std::string source_dir();
std::string binary_dir();

}  // namespace mh::test
