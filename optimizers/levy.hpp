// Mantegna's algorithm for Lévy-stable steps (R. N. Mantegna, "Fast, accurate
// algorithm for numerical simulation of Lévy stable stochastic processes",
// Phys. Rev. E 49 (1994) 4677), the helper `levy(n, m, beta)` shared by many
// metaheuristics' reference codes; here used by MSA (MSA.md §3, "Lévy matrix")
// and EEFO (EEFO.md §5(e) migrating, step 4, and §7 item 6).
//
//   sigma_u = [ Γ(1+β) sin(πβ/2) / ( Γ((1+β)/2) β 2^((β-1)/2) ) ]^(1/β)
//   step    = u / |v|^(1/β),   u ~ N(0, sigma_u²), v ~ N(0, 1)
//
// sigma_u ≈ 0.696574 for β = 1.5 and exactly 1 for β = 1 (where the step is
// the ratio of two independent normals: a standard Cauchy variate).
//
// Draw order per step: u first (one Rng::normal()), then v (one Rng::normal()).
// sigma is computed once, when a LevyStep is constructed for a given β.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "optimizers/rng.hpp"

namespace mh {

// Mantegna's sigma_u for the exponent beta, 0 < beta < 2.
inline double mantegna_sigma(double beta) {
    if (!(beta > 0.0 && beta < 2.0))
        throw std::invalid_argument("Lévy exponent beta must lie in (0, 2), got " + std::to_string(beta));
    const double num = std::tgamma(1.0 + beta) * std::sin(Rng::kPi * beta / 2.0);
    const double den = std::tgamma((1.0 + beta) / 2.0) * beta * std::pow(2.0, (beta - 1.0) / 2.0);
    return std::pow(num / den, 1.0 / beta);
}

// One Lévy step generator per exponent: construct once (computes sigma_u with
// std::tgamma), then call step(rng) for each variate.
class LevyStep {
public:
    explicit LevyStep(double beta) : beta_(beta), inv_beta_(1.0 / beta), sigma_(mantegna_sigma(beta)) {}

    double beta() const noexcept { return beta_; }
    double sigma() const noexcept { return sigma_; }

    // The values of Rng::next() one step consumes (two normals of two each).
    static constexpr std::uint64_t kDrawsPerStep = 4;

    // u / |v|^(1/beta), u ~ N(0, sigma²) drawn first, v ~ N(0, 1) second.
    double step(Rng& rng) const noexcept {
        const double u = sigma_ * rng.normal();
        const double v = rng.normal();
        return u / std::pow(std::abs(v), inv_beta_);
    }

private:
    double beta_;
    double inv_beta_;
    double sigma_;
};

}  // namespace mh
