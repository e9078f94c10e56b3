// Sphere problems for the optimizer tests and benchmarks: f(x) = sum (x_j - c_j)^2
// on [lo, hi]^D. Header-only.
//  * Sphere(D)                    the plain sphere on [-100, 100]^D
//  * Sphere(D, lo, hi, c)         centred at (c, ..., c)
//  * SpecSphere(D, shifted)       the spheres of the sanity checks in
//    ../shared/specs/algorithms (EO.md, AHA.md, GKSO.md, EEFO.md section 8):
//    plain, or shifted to o_d = -60 + 130 d / (D - 1), d = 0 .. D-1.
#pragma once

#include <span>
#include <vector>

#include "optimizers/problem.hpp"

namespace mh::test {

class Sphere : public Problem {
public:
    Sphere(int dim, double lo, double hi, std::vector<double> centre)
        : Problem("test:sphere", std::vector<double>(static_cast<std::size_t>(dim), lo),
                  std::vector<double>(static_cast<std::size_t>(dim), hi), 0.0),
          c_(std::move(centre)) {}
    explicit Sphere(int dim, double lo = -100, double hi = 100, double centre = 0)
        : Sphere(dim, lo, hi, std::vector<double>(static_cast<std::size_t>(dim), centre)) {}

    double evaluate(std::span<const double> x) const override {
        double s = 0;
        for (std::size_t j = 0; j < x.size(); ++j) s += (x[j] - c_[j]) * (x[j] - c_[j]);
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }
    const std::vector<double>& centre() const { return c_; }

private:
    std::vector<double> c_;
};

class SpecSphere final : public Sphere {
public:
    SpecSphere(int dim, bool shifted) : Sphere(dim, -100, 100, shifted ? spec_shift(dim) : std::vector<double>(static_cast<std::size_t>(dim), 0.0)) {}
    const std::vector<double>& shift() const { return centre(); }

    static std::vector<double> spec_shift(int dim) {
        std::vector<double> o(static_cast<std::size_t>(dim));
        for (int d = 0; d < dim; ++d) o[static_cast<std::size_t>(d)] = dim > 1 ? -60.0 + 130.0 * d / (dim - 1) : -60.0;
        return o;
    }
};

}  // namespace mh::test
