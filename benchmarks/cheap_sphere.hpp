// The trivially cheap problem of the optimizers' per-generation benchmarks:
// f(x) = sum (x_j - 1.5)^2 on [-100, 100]^D, D multiply-adds per point.
#pragma once

#include <span>
#include <vector>

#include "optimizers/problem.hpp"

namespace mh::bench {

class CheapSphere final : public mh::Problem {
public:
    explicit CheapSphere(int d)
        : mh::Problem("bench:sphere", std::vector<double>(static_cast<std::size_t>(d), -100.0),
                      std::vector<double>(static_cast<std::size_t>(d), 100.0), 0.0) {}
    double evaluate(std::span<const double> x) const override {
        double s = 0;
        for (double v : x) s += (v - 1.5) * (v - 1.5);
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }
};

}  // namespace mh::bench
