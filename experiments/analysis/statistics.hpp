// Statistics for comparing metaheuristics: summaries, the Wilcoxon rank-sum
// (Mann-Whitney U) test, the Friedman test and Welch's t-test from summary
// statistics. Pure functions; distributions from Boost.Math. The exact
// definitions (tie handling, corrections, when the exact distribution is used)
// are in docs/statistics.md. Every function throws std::invalid_argument on
// input it cannot handle (empty samples, non-finite values, ...).
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace mh::stats {

// ---- summaries ------------------------------------------------------------

double mean(std::span<const double> x);
// Sample standard deviation (divisor n - 1); 0 for a single value.
double sample_std(std::span<const double> x);
double median(std::span<const double> x);
// 95% confidence interval of the mean from Student's t with n - 1 degrees of
// freedom; both ends equal the mean when n = 1.
std::pair<double, double> ci95(std::span<const double> x);

struct Summary {
    std::size_t n = 0;
    double mean = 0, std = 0, median = 0, min = 0, max = 0;
    std::pair<double, double> ci95{0, 0};
};
Summary summarize(std::span<const double> x);

// Ranks 1..n of x in ascending order; tied values get the average of the ranks
// they span (e.g. {5, 1, 5} -> {2.5, 1, 2.5}).
std::vector<double> average_ranks(std::span<const double> x);

// ---- Wilcoxon rank-sum / Mann-Whitney U ------------------------------------

enum class RankSumMethod {
    automatic,   // exact when there are no ties and both samples have <= 20 values, else asymptotic
    exact,       // exact null distribution; refused (invalid_argument) when there are ties
    asymptotic,  // normal approximation with tie and continuity correction
};

struct RankSumResult {
    std::size_t n1 = 0, n2 = 0;
    double rank_sum1 = 0;    // sum of the ranks of x in the pooled sample
    double u1 = 0;           // rank_sum1 - n1 (n1 + 1) / 2: pairs (x_i, y_j) with x_i > y_j (+ 1/2 per tie)
    double u2 = 0;           // n1 n2 - u1
    double z = 0;            // the continuity-corrected z of the asymptotic method (0 for exact)
    double p = 1;            // two-sided p-value
    bool exact = false;      // which method gave p
    bool ties = false;       // whether the pooled sample has tied values
    double mean_rank1 = 0, mean_rank2 = 0;  // mean pooled rank of x and of y
};

// Two-sided test of H0: x and y come from the same distribution.
RankSumResult rank_sum_test(std::span<const double> x, std::span<const double> y,
                            RankSumMethod method = RankSumMethod::automatic);

// The exact null distribution of U1 for sample sizes n1, n2 without ties:
// element u is the number of the C(n1 + n2, n1) equally likely rank
// assignments with U1 = u (u = 0 .. n1 n2).
std::vector<double> exact_u_counts(std::size_t n1, std::size_t n2);

// Outcome of "x against y" where lower values are better (errors).
enum class Sign { better, equal, worse };
// better: p < alpha and x has the lower mean rank; worse: p < alpha and x has
// the higher mean rank; equal otherwise.
Sign sign_of(const RankSumResult& r, double alpha);
std::string_view sign_symbol(Sign s);  // "+", "=", "-"

// ---- Friedman ----------------------------------------------------------------

struct FriedmanResult {
    std::size_t blocks = 0, treatments = 0;
    std::vector<double> mean_ranks;  // per treatment; rank 1 = lowest value in a block
    double chi2 = 0;                 // tie-corrected Friedman statistic
    double df = 0;                   // treatments - 1
    double p = 1;                    // chi-square upper tail
    // Iman-Davenport F = (b - 1) chi2 / (b (k - 1) - chi2) with (k - 1, (k - 1)(b - 1)) df.
    double f = 0, f_df1 = 0, f_df2 = 0, f_p = 1;
};

// values[block][treatment]; every block must have the same number (>= 2) of
// treatments and there must be >= 2 blocks.
FriedmanResult friedman_test(const std::vector<std::vector<double>>& values);

// ---- Welch's t-test -----------------------------------------------------------

struct WelchResult {
    double t = 0;   // (mean1 - mean2) / sqrt(s1^2/n1 + s2^2/n2)
    double df = 0;  // Welch-Satterthwaite degrees of freedom
    double p = 1;   // two-sided
};

// From summary statistics; n1, n2 >= 2, std >= 0. When both standard
// deviations are 0: p = 1 if the means are equal, else p = 0 (t = +-inf, df = n1 + n2 - 2).
WelchResult welch_t_test(double mean1, double std1, std::size_t n1, double mean2, double std2, std::size_t n2);

// ---- distribution helpers (for tests and documentation) -------------------------

double normal_upper_tail(double z);                    // P(Z > z), Z ~ N(0, 1)
double chi_squared_upper_tail(double x, double df);    // P(X > x)
double students_t_two_sided(double t, double df);      // P(|T| > |t|)

}  // namespace mh::stats
