// The Mantegna Lévy step (optimizers/levy.hpp) shared by MSA and EEFO:
// sigma_u, the exact draw order, and the distribution of the steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "optimizers/levy.hpp"

namespace {

using mh::LevyStep;
using mh::Rng;

// P(|L| <= m) for L = sigma Z1 / |Z2|^(1/beta): with c = m / sigma,
// P(|Z1| <= c |Z2|^(1/beta)) = ∫_0^∞ 2 φ(z) erf(c z^(1/beta) / √2) dz
// (Simpson's rule on [0, 12]; the tail beyond is below 1e-30).
double abs_step_cdf(double m, double sigma, double beta) {
    const int n = 100000;
    const double zmax = 12.0, h = zmax / n, c = m / sigma;
    double s = 0;
    for (int k = 0; k <= n; ++k) {
        const double z = k * h;
        const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        s += w * 2 * std::exp(-z * z / 2) / std::sqrt(2 * Rng::kPi) * std::erf(c * std::pow(z, 1 / beta) / std::sqrt(2.0));
    }
    return s * h / 3;
}

std::vector<double> draw(double beta, int n, std::uint64_t seed) {
    LevyStep levy(beta);
    Rng rng(seed);
    std::vector<double> v(static_cast<std::size_t>(n));
    for (auto& x : v) x = levy.step(rng);
    return v;
}

double median_abs(std::vector<double> v) {
    for (auto& x : v) x = std::abs(x);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

TEST(Levy, MantegnaSigma) {
    // [Γ(2.5) sin(0.75 π) / (Γ(1.25) 1.5 2^0.25)]^(1/1.5) (MSA.md §3, EEFO.md §5(e)).
    EXPECT_NEAR(mh::mantegna_sigma(1.5), 0.6966, 5e-5);
    EXPECT_NEAR(mh::mantegna_sigma(1.5), 0.69657450255769, 1e-12);
    EXPECT_NEAR(mh::mantegna_sigma(1.0), 1.0, 1e-14);  // Γ(2) sin(π/2) / (Γ(1) 1 2^0) = 1
    EXPECT_EQ(LevyStep(1.5).sigma(), mh::mantegna_sigma(1.5));
    EXPECT_THROW(mh::mantegna_sigma(2.0), std::invalid_argument);
    EXPECT_THROW(mh::mantegna_sigma(0.0), std::invalid_argument);
}

TEST(Levy, StepIsUOverAbsVToTheOneOverBetaDrawnInThatOrder) {
    const LevyStep levy(1.5);
    Rng rng(99), copy(99);
    for (int k = 0; k < 100; ++k) {
        const double u = levy.sigma() * copy.normal();
        const double v = copy.normal();
        EXPECT_EQ(levy.step(rng), u / std::pow(std::abs(v), 1 / 1.5));
    }
    EXPECT_EQ(rng.state(), copy.state());
    // One step consumes kDrawsPerStep values (MSA skips its Lévy matrix by that count).
    Rng skipped(99);
    skipped.discard(100 * LevyStep::kDrawsPerStep);
    EXPECT_EQ(skipped.state(), rng.state());
}

TEST(Levy, BetaOneIsAStandardCauchy) {
    // Z1 / |Z2| is standard Cauchy: P(|L| < x) = (2/π) atan x, median |L| = 1,
    // first quartile tan(π/8).
    const auto v = draw(1.0, 200000, 7);
    long long below_q1 = 0, below_1 = 0, positive = 0;
    for (double x : v) {
        below_q1 += std::abs(x) < std::tan(Rng::kPi / 8);
        below_1 += std::abs(x) < 1.0;
        positive += x > 0;
    }
    const double n = static_cast<double>(v.size()), sd = std::sqrt(0.25 / n);
    EXPECT_NEAR(below_1 / n, 0.5, 5 * sd);
    EXPECT_NEAR(below_q1 / n, 0.25, 5 * std::sqrt(0.25 * 0.75 / n));
    EXPECT_NEAR(positive / n, 0.5, 5 * sd);
}

TEST(Levy, MedianOfTheAbsoluteStepForBetaOnePointFive) {
    // Derived: median |L| = sigma c with c solving P(|Z1| <= c |Z2|^(2/3)) = 1/2;
    // c = 0.9058686, so median = 0.6965745 * 0.9058686 = 0.631005.
    const double sigma = mh::mantegna_sigma(1.5);
    const double median = 0.631005;
    EXPECT_NEAR(abs_step_cdf(median, sigma, 1.5), 0.5, 1e-5);  // the derivation, checked by quadrature
    // The density of |L| at the median is about 0.587, so the sample median of
    // 200 000 steps has sd 1 / (2 * 0.587 * sqrt(2e5)) = 0.0019.
    const auto v = draw(1.5, 200000, 11);
    EXPECT_NEAR(median_abs(v), median, 5 * 0.0019);
    // Symmetric sign, and the quartiles of L are ± the median of |L|.
    long long positive = 0, above = 0, below = 0;
    for (double x : v) {
        positive += x > 0;
        above += x > median;
        below += x < -median;
    }
    const double n = static_cast<double>(v.size());
    EXPECT_NEAR(positive / n, 0.5, 5 * std::sqrt(0.25 / n));
    EXPECT_NEAR(above / n, 0.25, 5 * std::sqrt(0.1875 / n));
    EXPECT_NEAR(below / n, 0.25, 5 * std::sqrt(0.1875 / n));
}

TEST(Levy, HeavierTailThanTheNormal) {
    // P(|L| > 10) for beta = 1.5, by the same quadrature, against the sample
    // (a Gaussian of that median would give about 1e-50).
    const double sigma = mh::mantegna_sigma(1.5);
    const double tail = 1 - abs_step_cdf(10.0, sigma, 1.5);
    const auto v = draw(1.5, 200000, 13);
    long long k = 0;
    for (double x : v) k += std::abs(x) > 10.0;
    const double n = static_cast<double>(v.size());
    EXPECT_GT(tail, 1e-3);
    EXPECT_NEAR(k / n, tail, 5 * std::sqrt(tail * (1 - tail) / n));
}

}  // namespace
