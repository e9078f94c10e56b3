// The sphere problems of the sanity checks in ../shared/specs/algorithms
// (EO.md, AHA.md, GKSO.md section 8): the plain sphere and the spec's shifted
// sphere with o_d = -60 + 130 d / 9 (d = 0..9), both on [-100, 100]^D.
// Header-only, for the optimizer tests.
#pragma once

#include <span>
#include <vector>

#include "optimizers/problem.hpp"

namespace mh::test {

class SpecSphere final : public Problem {
public:
    // shifted = false: sum x_d^2; shifted = true: sum (x_d - o_d)^2, o_d = -60 + 130 d / (D - 1).
    SpecSphere(int dim, bool shifted)
        : Problem(shifted ? "test:spec-shifted-sphere" : "test:sphere", std::vector<double>(static_cast<std::size_t>(dim), -100.0),
                  std::vector<double>(static_cast<std::size_t>(dim), 100.0), 0.0),
          o_(static_cast<std::size_t>(dim), 0.0) {
        if (shifted)
            for (int d = 0; d < dim; ++d)
                o_[static_cast<std::size_t>(d)] = dim > 1 ? -60.0 + 130.0 * d / (dim - 1) : -60.0;
    }
    double evaluate(std::span<const double> x) const override {
        double s = 0;
        for (std::size_t j = 0; j < x.size(); ++j) s += (x[j] - o_[j]) * (x[j] - o_[j]);
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }
    const std::vector<double>& shift() const { return o_; }

private:
    std::vector<double> o_;
};

}  // namespace mh::test
