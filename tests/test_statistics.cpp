// Statistics against values worked out by hand (derivations in the comments)
// and, for the exact rank-sum distribution, against full enumeration.
// Where a normal, chi-square or t tail is needed, the closed form quoted was
// evaluated with a calculator (Python's math.erfc / math.exp; no statistics
// package); several tails were chosen to have closed forms (t with 2 df,
// chi-square with 2 df, F with 2 numerator df).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "experiments/analysis/statistics.hpp"

namespace mh::stats {
namespace {

// ---- summaries ------------------------------------------------------------

TEST(Summary, MeanStdMedianCi) {
    const std::vector<double> x{5, 1, 4, 2, 3};
    EXPECT_DOUBLE_EQ(mean(x), 3.0);
    // sum of squared deviations = 4 + 1 + 0 + 1 + 4 = 10; 10 / 4 = 2.5
    EXPECT_DOUBLE_EQ(sample_std(x), std::sqrt(2.5));
    EXPECT_DOUBLE_EQ(median(x), 3.0);
    // t_{0.975, 4} = 2.776445105 (Student t table); half width = 2.776445105 * sqrt(2.5) / sqrt(5) = 1.963243161
    const auto [lo, hi] = ci95(x);
    EXPECT_NEAR(lo, 3 - 1.963243161, 1e-8);
    EXPECT_NEAR(hi, 3 + 1.963243161, 1e-8);
    const Summary s = summarize(x);
    EXPECT_EQ(s.n, 5u);
    EXPECT_DOUBLE_EQ(s.min, 1.0);
    EXPECT_DOUBLE_EQ(s.max, 5.0);
    EXPECT_DOUBLE_EQ(s.ci95.first, lo);
}

TEST(Summary, EvenMedianAndSingleValue) {
    EXPECT_DOUBLE_EQ(median(std::vector<double>{4, 1, 3, 2}), 2.5);
    const std::vector<double> one{7};
    EXPECT_DOUBLE_EQ(sample_std(one), 0.0);
    EXPECT_EQ(ci95(one), (std::pair<double, double>{7, 7}));
}

TEST(Summary, RejectsEmptyAndNonFinite) {
    EXPECT_THROW(mean(std::vector<double>{}), std::invalid_argument);
    EXPECT_THROW(median(std::vector<double>{1, std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
}

TEST(Ranks, AverageRanksForTies) {
    EXPECT_EQ(average_ranks(std::vector<double>{5, 1, 5}), (std::vector<double>{2.5, 1, 2.5}));
    EXPECT_EQ(average_ranks(std::vector<double>{2, 2, 2, 0}), (std::vector<double>{3, 3, 3, 1}));
    EXPECT_EQ(average_ranks(std::vector<double>{3, 1, 2}), (std::vector<double>{3, 1, 2}));
}

// ---- exact rank-sum distribution ----------------------------------------------

// Counts of U1 over all C(n1 + n2, n1) choices of which pooled ranks belong to x.
std::vector<double> enumerate_u_counts(int n1, int n2) {
    const int n = n1 + n2;
    std::vector<double> counts(static_cast<std::size_t>(n1 * n2 + 1), 0.0);
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
        if (__builtin_popcount(mask) != n1) continue;
        int rank_sum = 0;
        for (int i = 0; i < n; ++i)
            if (mask & (1u << i)) rank_sum += i + 1;
        counts[static_cast<std::size_t>(rank_sum - n1 * (n1 + 1) / 2)] += 1;
    }
    return counts;
}

TEST(ExactRankSum, DistributionMatchesEnumeration) {
    for (int n1 = 1; n1 <= 7; ++n1)
        for (int n2 = 1; n2 <= 7; ++n2)
            EXPECT_EQ(exact_u_counts(static_cast<std::size_t>(n1), static_cast<std::size_t>(n2)), enumerate_u_counts(n1, n2))
                << "n1 = " << n1 << ", n2 = " << n2;
}

TEST(ExactRankSum, TotalIsBinomialForLargerSizes) {
    // C(40, 20) = 137846528820
    const std::vector<double> c = exact_u_counts(20, 20);
    double total = 0;
    for (double v : c) total += v;
    EXPECT_EQ(total, 137846528820.0);
    EXPECT_EQ(c.front(), 1.0);
    EXPECT_EQ(c.back(), 1.0);
    EXPECT_EQ(c[1], 1.0);
    EXPECT_EQ(c[2], 2.0);  // partitions of 2 into parts <= 20: {2}, {1, 1}
}

TEST(ExactRankSum, SeparatedSamples) {
    // x = {1,2,3} all below y = {4,5,6}: U1 = 0; P(U1 <= 0) = 1 / C(6,3) = 1/20; two-sided p = 2/20 = 0.1.
    const RankSumResult r = rank_sum_test(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
    EXPECT_TRUE(r.exact);
    EXPECT_FALSE(r.ties);
    EXPECT_DOUBLE_EQ(r.u1, 0.0);
    EXPECT_DOUBLE_EQ(r.u2, 9.0);
    EXPECT_NEAR(r.p, 0.1, 1e-15);
    EXPECT_EQ(sign_of(r, 0.05), Sign::equal);
    EXPECT_EQ(sign_of(r, 0.2), Sign::better);  // x has the lower values
}

// scipy's documentation example for mannwhitneyu: males = [19, 22, 16, 29, 24],
// females = [20, 11, 17, 12]. Pooled ranks of the males: 16->3, 19->5, 22->7,
// 24->8, 29->9, sum 32, U1 = 32 - 15 = 17. Exact: P(U1 >= 17) = P(U1 <= 3) =
// 7/126 (partitions of 0..3 into at most 5 parts no larger than 4: 1+1+2+3),
// p = 14/126 = 0.1111... (scipy: 0.1111111111111111).
// Asymptotic: mu = 10, sigma^2 = 5*4*10/12 = 16.667, z = (7 - 0.5)/4.08248 =
// 1.5921683, p = erfc(z / sqrt 2) = 0.1113468865 (scipy, method='asymptotic':
// 0.11134688653314041).
TEST(RankSum, ScipyDocumentationExample) {
    const std::vector<double> males{19, 22, 16, 29, 24}, females{20, 11, 17, 12};
    const RankSumResult e = rank_sum_test(males, females, RankSumMethod::exact);
    EXPECT_DOUBLE_EQ(e.rank_sum1, 32.0);
    EXPECT_DOUBLE_EQ(e.u1, 17.0);
    EXPECT_NEAR(e.p, 14.0 / 126.0, 1e-15);
    const RankSumResult a = rank_sum_test(males, females, RankSumMethod::asymptotic);
    EXPECT_FALSE(a.exact);
    EXPECT_NEAR(a.z, 1.5921683328090657, 1e-12);
    EXPECT_NEAR(a.p, 0.11134688653314041, 1e-12);
    // automatic picks the exact method here (no ties, both sizes <= 20)
    EXPECT_TRUE(rank_sum_test(males, females).exact);
    // swapping the samples mirrors z and keeps p
    const RankSumResult s = rank_sum_test(females, males, RankSumMethod::asymptotic);
    EXPECT_NEAR(s.z, -a.z, 1e-15);
    EXPECT_NEAR(s.p, a.p, 1e-15);
    EXPECT_DOUBLE_EQ(s.u1, 3.0);
}

// With ties: x = {1,2,2,3,5}, y = {2,4,4,6,7,8}. Pooled ranks: 1->1,
// {2,2,2}->3, 3->5, {4,4}->6.5, 5->8, 6->9, 7->10, 8->11. R1 = 1+3+3+5+8 = 20,
// U1 = 20 - 15 = 5, mu = 15. Tie term = (27-3) + (8-2) = 30.
// sigma^2 = 30/12 * (12 - 30/(11*10)) = 29.318181818; z = (10 - 0.5)/5.4146267
// = 1.7545069318; p = erfc(z/sqrt 2) = 0.0793436832.
TEST(RankSum, TieCorrectedAsymptotic) {
    const std::vector<double> x{1, 2, 2, 3, 5}, y{2, 4, 4, 6, 7, 8};
    const RankSumResult r = rank_sum_test(x, y);
    EXPECT_TRUE(r.ties);
    EXPECT_FALSE(r.exact);  // ties force the normal approximation
    EXPECT_DOUBLE_EQ(r.rank_sum1, 20.0);
    EXPECT_DOUBLE_EQ(r.u1, 5.0);
    EXPECT_NEAR(r.z, -1.7545069317741127, 1e-12);
    EXPECT_NEAR(r.p, 0.07934368319771508, 1e-12);
    EXPECT_DOUBLE_EQ(r.mean_rank1, 4.0);
    EXPECT_NEAR(r.mean_rank2, 46.0 / 6.0, 1e-15);
    EXPECT_EQ(sign_of(r, 0.05), Sign::equal);
    EXPECT_EQ(sign_of(r, 0.10), Sign::better);
    EXPECT_EQ(sign_of(rank_sum_test(y, x), 0.10), Sign::worse);
    EXPECT_THROW(rank_sum_test(x, y, RankSumMethod::exact), std::invalid_argument);
}

// n = 30 each (the study size): x = 0..29, y = 10.5..39.5, no ties. Pairs with
// x_i > y_j: for x_i = i >= 11 there are i - 10 such y (j <= i - 11), so U1 =
// sum_{i=11}^{29} (i - 10) = 190. mu = 450, sigma^2 = 900*61/12 = 4575,
// z = (260 - 0.5)/67.6387 = 3.8365583963, p = erfc(z/sqrt 2) = 1.2477053789e-4.
TEST(RankSum, ThirtyRunsUseTheNormalApproximation) {
    std::vector<double> x, y;
    for (int i = 0; i < 30; ++i) {
        x.push_back(i);
        y.push_back(i + 10.5);
    }
    const RankSumResult r = rank_sum_test(x, y);
    EXPECT_FALSE(r.exact);
    EXPECT_FALSE(r.ties);
    EXPECT_DOUBLE_EQ(r.u1, 190.0);
    EXPECT_NEAR(r.z, -3.836558396254233, 1e-12);
    EXPECT_NEAR(r.p, 1.2477053789099963e-4, 1e-15);
    EXPECT_EQ(sign_of(r, 0.05), Sign::better);
}

// Many exact zeros (errors that reached the optimum), n = 30 each:
// x = ten 0s and 0.001 * (1..20); y = four 0s and 0.002 * (1..26).
// The fourteen 0s share rank 7.5. Ranked by hand with a script that only sorts
// and averages ranks: R1 = 660, U1 = 195, tie term = 14^3 - 14 = 2730 plus
// 60 from the ten values x = 0.002k = y = 0.002k (k = 1..10) -> ten pairs,
// each 2^3 - 2 = 6, total 2790; sigma^2 = 900/12 * (61 - 2790/3540) =
// 4515.8898305; z = (255 - 0.5)/67.2004 = 3.7871814860; p = 1.5236581298e-4.
TEST(RankSum, ManyTiesAtZero) {
    std::vector<double> x(10, 0.0), y(4, 0.0);
    for (int i = 1; i <= 20; ++i) x.push_back(1e-3 * i);
    for (int i = 1; i <= 26; ++i) y.push_back(2e-3 * i);
    const RankSumResult r = rank_sum_test(x, y);
    EXPECT_TRUE(r.ties);
    EXPECT_DOUBLE_EQ(r.rank_sum1, 660.0);
    EXPECT_NEAR(r.z, -3.787181485985051, 1e-9);
    EXPECT_NEAR(r.p, 1.5236581297723394e-4, 1e-12);
}

TEST(RankSum, AllEqualGivesPOne) {
    const std::vector<double> x(30, 0.0), y(30, 0.0);
    const RankSumResult r = rank_sum_test(x, y);
    EXPECT_DOUBLE_EQ(r.p, 1.0);
    EXPECT_EQ(sign_of(r, 0.05), Sign::equal);
}

TEST(RankSum, IdenticalSamplesWithoutTiesAcrossSizes) {
    // Equal halves interleaved: U1 = mu exactly; p must be clipped to 1.
    const RankSumResult r = rank_sum_test(std::vector<double>{1, 4}, std::vector<double>{2, 3}, RankSumMethod::asymptotic);
    EXPECT_DOUBLE_EQ(r.u1, 2.0);
    EXPECT_DOUBLE_EQ(r.p, 1.0);
}

// ---- Friedman ----------------------------------------------------------------

// scipy's documentation example for friedmanchisquare (7 blocks x 3 treatments):
// block ranks give rank sums 10, 21, 11; chi2 = 12/(7*3*4) * (100+441+121) -
// 3*7*4 = 10.571428571; df = 2 so p = exp(-chi2/2) = 0.0050634142 (scipy:
// statistic=10.57142857142857, pvalue=0.005063414171757498).
// Iman-Davenport: F = 6 * chi2 / (14 - chi2) = 18.5 with (2, 12) df; for 2
// numerator df, P(F > f) = (1 + 2f/d2)^(-d2/2) = (1 + 37/12)^(-6) = 2.1573022e-4.
TEST(Friedman, ScipyDocumentationExample) {
    const std::vector<double> before{72, 96, 88, 92, 74, 76, 82}, after{120, 120, 132, 120, 101, 96, 112},
        five{76, 95, 104, 96, 84, 72, 76};
    std::vector<std::vector<double>> blocks;
    for (std::size_t i = 0; i < before.size(); ++i) blocks.push_back({before[i], after[i], five[i]});
    const FriedmanResult r = friedman_test(blocks);
    EXPECT_EQ(r.blocks, 7u);
    EXPECT_EQ(r.treatments, 3u);
    EXPECT_NEAR(r.mean_ranks[0], 10.0 / 7, 1e-15);
    EXPECT_NEAR(r.mean_ranks[1], 3.0, 1e-15);
    EXPECT_NEAR(r.mean_ranks[2], 11.0 / 7, 1e-15);
    EXPECT_NEAR(r.chi2, 10.571428571428571, 1e-12);
    EXPECT_DOUBLE_EQ(r.df, 2.0);
    EXPECT_NEAR(r.p, 0.005063414171757498, 1e-12);
    EXPECT_NEAR(r.f, 18.5, 1e-12);
    EXPECT_DOUBLE_EQ(r.f_df2, 12.0);
    EXPECT_NEAR(r.f_p, 2.1573022484384742e-4, 1e-12);
}

// With ties: blocks {1,2,3}, {1,1,2}, {3,1,2}, {2,2,2}. Ranks {1,2,3},
// {1.5,1.5,3}, {3,1,2}, {2,2,2}; rank sums 7.5, 6.5, 10 (sum of squares 198.5).
// Uncorrected: 12/(4*3*4) * 198.5 - 48 = 1.625. Tie term 6 + 24 = 30,
// C = 1 - 30/(4*3*8) = 0.6875, chi2 = 2.3636363636, p = exp(-chi2/2) = 0.3067205576.
// F = 3 chi2/(8 - chi2) = 1.2580645161 with (2, 6) df: p = (1 + 2F/6)^(-3) = 0.3497253005.
TEST(Friedman, TieCorrection) {
    const FriedmanResult r = friedman_test({{1, 2, 3}, {1, 1, 2}, {3, 1, 2}, {2, 2, 2}});
    EXPECT_NEAR(r.mean_ranks[0], 7.5 / 4, 1e-15);
    EXPECT_NEAR(r.mean_ranks[1], 6.5 / 4, 1e-15);
    EXPECT_NEAR(r.mean_ranks[2], 10.0 / 4, 1e-15);
    EXPECT_NEAR(r.chi2, 2.3636363636363638, 1e-12);
    EXPECT_NEAR(r.p, 0.30672055757655675, 1e-12);
    EXPECT_NEAR(r.f, 1.2580645161290323, 1e-12);
    EXPECT_NEAR(r.f_p, 0.3497253005259203, 1e-12);
}

TEST(Friedman, PerfectAgreementAndAllTied) {
    // Treatment order identical in every block: chi2 = b (k - 1) = 6 (3 blocks, 3 treatments), F infinite.
    const FriedmanResult r = friedman_test({{1, 2, 3}, {4, 5, 6}, {0, 7, 9}});
    EXPECT_NEAR(r.chi2, 6.0, 1e-12);
    EXPECT_NEAR(r.p, std::exp(-3.0), 1e-12);
    EXPECT_TRUE(std::isinf(r.f));
    EXPECT_DOUBLE_EQ(r.f_p, 0.0);
    const FriedmanResult t = friedman_test({{1, 1}, {2, 2}});
    EXPECT_DOUBLE_EQ(t.chi2, 0.0);
    EXPECT_DOUBLE_EQ(t.p, 1.0);
}

TEST(Friedman, RejectsBadShapes) {
    EXPECT_THROW(friedman_test({{1, 2}}), std::invalid_argument);
    EXPECT_THROW(friedman_test({{1}, {2}}), std::invalid_argument);
    EXPECT_THROW(friedman_test({{1, 2}, {1, 2, 3}}), std::invalid_argument);
}

// ---- Welch -------------------------------------------------------------------

// n1 = n2 = 2, s1 = s2 = 1, means 0 and 2: se = sqrt(1/2 + 1/2) = 1, t = -2,
// df = 1 / (2 * (1/4) / 1) = 2. For 2 df, P(|T| > t) = 1 - t / sqrt(t^2 + 2) = 1 - 2/sqrt(6) = 0.1835034191.
TEST(Welch, ClosedFormTwoDegreesOfFreedom) {
    const WelchResult r = welch_t_test(0, 1, 2, 2, 1, 2);
    EXPECT_DOUBLE_EQ(r.t, -2.0);
    EXPECT_NEAR(r.df, 2.0, 1e-12);
    EXPECT_NEAR(r.p, 1 - 2 / std::sqrt(6.0), 1e-12);
}

// m1 = 10, s1 = 2, n1 = 5; m2 = 12, s2 = 4, n2 = 10: a = 0.8, b = 1.6,
// t = -2/sqrt(2.4) = -1.2909944487, df = 2.4^2/(0.64/4 + 2.56/9) = 12.96.
// p = 1 - 2 * integral_0^|t| of the t(12.96) density, by Simpson's rule with
// 200000 intervals: 0.2192595043.
TEST(Welch, UnequalVariances) {
    const WelchResult r = welch_t_test(10, 2, 5, 12, 4, 10);
    EXPECT_NEAR(r.t, -1.2909944487358056, 1e-12);
    EXPECT_NEAR(r.df, 12.96, 1e-12);
    EXPECT_NEAR(r.p, 0.2192595042805453, 1e-9);
}

TEST(Welch, ZeroVariance) {
    EXPECT_DOUBLE_EQ(welch_t_test(1, 0, 30, 1, 0, 30).p, 1.0);
    EXPECT_DOUBLE_EQ(welch_t_test(1, 0, 30, 2, 0, 30).p, 0.0);
    EXPECT_THROW(welch_t_test(1, 1, 1, 2, 1, 30), std::invalid_argument);
    EXPECT_THROW(welch_t_test(1, -1, 3, 2, 1, 30), std::invalid_argument);
}

// ---- distribution helpers -------------------------------------------------------

TEST(Distributions, KnownTails) {
    EXPECT_NEAR(normal_upper_tail(1.959963984540054), 0.025, 1e-15);
    EXPECT_NEAR(chi_squared_upper_tail(5.991464547107979, 2), 0.05, 1e-14);  // exp(-x/2) for 2 df
    EXPECT_NEAR(students_t_two_sided(1.0, 1.0), 0.5, 1e-15);                 // Cauchy: 1 - 2 atan(1)/pi
}

}  // namespace
}  // namespace mh::stats
