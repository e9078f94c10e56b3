// Statistics (see statistics.hpp and docs/statistics.md).
#include "experiments/analysis/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace mh::stats {
namespace {

void require_finite(std::span<const double> x, const char* what) {
    for (double v : x)
        if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + ": sample holds a non-finite value");
}

void require_nonempty(std::span<const double> x, const char* what) {
    if (x.empty()) throw std::invalid_argument(std::string(what) + ": empty sample");
    require_finite(x, what);
}

// Sum over groups of tied values of (t^3 - t), t = group size, for a sorted sample.
double tie_term_sorted(const std::vector<double>& sorted) {
    double term = 0;
    for (std::size_t i = 0; i < sorted.size();) {
        std::size_t j = i + 1;
        while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
        const double t = static_cast<double>(j - i);
        term += t * t * t - t;
        i = j;
    }
    return term;
}

}  // namespace

// ---- summaries ------------------------------------------------------------

double mean(std::span<const double> x) {
    require_nonempty(x, "mean");
    // Pairwise-free plain summation in index order: deterministic and exact enough for n <= 1e6.
    double s = 0;
    for (double v : x) s += v;
    return s / static_cast<double>(x.size());
}

double sample_std(std::span<const double> x) {
    require_nonempty(x, "sample_std");
    if (x.size() < 2) return 0;
    const double m = mean(x);
    double ss = 0;
    for (double v : x) ss += (v - m) * (v - m);
    return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double median(std::span<const double> x) {
    require_nonempty(x, "median");
    std::vector<double> s(x.begin(), x.end());
    std::sort(s.begin(), s.end());
    const std::size_t n = s.size();
    return n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

std::pair<double, double> ci95(std::span<const double> x) {
    require_nonempty(x, "ci95");
    const double m = mean(x);
    if (x.size() < 2) return {m, m};
    const boost::math::students_t dist(static_cast<double>(x.size() - 1));
    const double half = boost::math::quantile(dist, 0.975) * sample_std(x) / std::sqrt(static_cast<double>(x.size()));
    return {m - half, m + half};
}

Summary summarize(std::span<const double> x) {
    require_nonempty(x, "summarize");
    Summary s;
    s.n = x.size();
    s.mean = mean(x);
    s.std = sample_std(x);
    s.median = median(x);
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    s.min = *lo;
    s.max = *hi;
    s.ci95 = ci95(x);
    return s;
}

std::vector<double> average_ranks(std::span<const double> x) {
    require_finite(x, "average_ranks");
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    std::vector<double> ranks(x.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i + 1;
        while (j < order.size() && x[order[j]] == x[order[i]]) ++j;
        // Positions i..j-1 (0-based) hold ranks i+1..j; their average is (i + 1 + j) / 2.
        const double r = 0.5 * static_cast<double>(i + 1 + j);
        for (std::size_t k = i; k < j; ++k) ranks[order[k]] = r;
        i = j;
    }
    return ranks;
}

// ---- Wilcoxon rank-sum / Mann-Whitney U ------------------------------------

std::vector<double> exact_u_counts(std::size_t n1, std::size_t n2) {
    if (n1 + n2 > 1000) throw std::invalid_argument("exact_u_counts: n1 + n2 > 1000 is not supported");
    // The generating function of U1 is the Gaussian binomial coefficient
    // [n1 + n2 choose n1]_q = prod_{i=1..n1} (1 - q^(n2 + i)) / (1 - q^i).
    // After step i the polynomial is [n2 + i choose i]_q, with non-negative
    // integer coefficients (exact in double while below 2^53).
    const std::size_t max_u = n1 * n2;
    std::vector<double> c(max_u + 1, 0.0);
    c[0] = 1;
    for (std::size_t i = 1; i <= n1; ++i) {
        const std::size_t a = n2 + i;
        for (std::size_t u = max_u; u >= a; --u) {  // multiply by (1 - q^a)
            c[u] -= c[u - a];
            if (u == a) break;
        }
        for (std::size_t u = i; u <= max_u; ++u) c[u] += c[u - i];  // divide by (1 - q^i)
    }
    return c;
}

RankSumResult rank_sum_test(std::span<const double> x, std::span<const double> y, RankSumMethod method) {
    require_nonempty(x, "rank_sum_test (first sample)");
    require_nonempty(y, "rank_sum_test (second sample)");
    RankSumResult r;
    r.n1 = x.size();
    r.n2 = y.size();
    std::vector<double> pooled(x.begin(), x.end());
    pooled.insert(pooled.end(), y.begin(), y.end());
    const std::vector<double> ranks = average_ranks(pooled);
    for (std::size_t i = 0; i < r.n1; ++i) r.rank_sum1 += ranks[i];
    const double n1 = static_cast<double>(r.n1), n2 = static_cast<double>(r.n2), n = n1 + n2;
    const double rank_sum2 = n * (n + 1) / 2 - r.rank_sum1;
    r.mean_rank1 = r.rank_sum1 / n1;
    r.mean_rank2 = rank_sum2 / n2;
    r.u1 = r.rank_sum1 - n1 * (n1 + 1) / 2;
    r.u2 = n1 * n2 - r.u1;

    std::vector<double> sorted = pooled;
    std::sort(sorted.begin(), sorted.end());
    const double ties = tie_term_sorted(sorted);
    r.ties = ties > 0;

    bool use_exact = false;
    switch (method) {
        case RankSumMethod::automatic: use_exact = !r.ties && r.n1 <= 20 && r.n2 <= 20; break;
        case RankSumMethod::exact:
            if (r.ties) throw std::invalid_argument("rank_sum_test: the exact method needs samples without ties");
            use_exact = true;
            break;
        case RankSumMethod::asymptotic: use_exact = false; break;
    }

    if (use_exact) {
        r.exact = true;
        const std::vector<double> counts = exact_u_counts(r.n1, r.n2);
        const auto u = static_cast<std::size_t>(std::llround(r.u1));
        const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
        const double lower = std::accumulate(counts.begin(), counts.begin() + static_cast<std::ptrdiff_t>(u) + 1, 0.0);
        const double upper = std::accumulate(counts.begin() + static_cast<std::ptrdiff_t>(u), counts.end(), 0.0);
        r.p = std::min(1.0, 2 * std::min(lower, upper) / total);
        return r;
    }

    const double mu = n1 * n2 / 2;
    const double var = n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1)));
    if (!(var > 0)) {  // every value equal: no evidence of a difference
        r.z = 0;
        r.p = 1;
        return r;
    }
    const double d = std::abs(r.u1 - mu);
    const double zc = (d - 0.5) / std::sqrt(var);
    r.z = r.u1 >= mu ? zc : -zc;
    r.p = std::min(1.0, 2 * normal_upper_tail(zc));
    return r;
}

Sign sign_of(const RankSumResult& r, double alpha) {
    if (!(r.p < alpha) || r.mean_rank1 == r.mean_rank2) return Sign::equal;
    return r.mean_rank1 < r.mean_rank2 ? Sign::better : Sign::worse;
}

std::string_view sign_symbol(Sign s) {
    switch (s) {
        case Sign::better: return "+";
        case Sign::equal: return "=";
        case Sign::worse: return "-";
    }
    return "?";
}

// ---- Friedman ----------------------------------------------------------------

FriedmanResult friedman_test(const std::vector<std::vector<double>>& values) {
    if (values.size() < 2) throw std::invalid_argument("friedman_test: needs at least 2 blocks");
    const std::size_t k = values.front().size();
    if (k < 2) throw std::invalid_argument("friedman_test: needs at least 2 treatments");
    FriedmanResult r;
    r.blocks = values.size();
    r.treatments = k;
    std::vector<double> rank_sums(k, 0.0);
    double ties = 0;
    for (std::size_t b = 0; b < values.size(); ++b) {
        if (values[b].size() != k)
            throw std::invalid_argument("friedman_test: block " + std::to_string(b) + " has " +
                                        std::to_string(values[b].size()) + " values, expected " + std::to_string(k));
        const std::vector<double> ranks = average_ranks(values[b]);
        for (std::size_t j = 0; j < k; ++j) rank_sums[j] += ranks[j];
        std::vector<double> sorted = values[b];
        std::sort(sorted.begin(), sorted.end());
        ties += tie_term_sorted(sorted);
    }
    const double bn = static_cast<double>(r.blocks), kd = static_cast<double>(k);
    r.mean_ranks.resize(k);
    double ss = 0;
    for (std::size_t j = 0; j < k; ++j) {
        r.mean_ranks[j] = rank_sums[j] / bn;
        ss += rank_sums[j] * rank_sums[j];
    }
    r.df = kd - 1;
    const double correction = 1 - ties / (bn * kd * (kd * kd - 1));
    r.f_df1 = kd - 1;
    r.f_df2 = (kd - 1) * (bn - 1);
    if (!(correction > 0)) {  // every block entirely tied
        r.chi2 = 0;
        r.p = 1;
        r.f = 0;
        r.f_p = 1;
        return r;
    }
    r.chi2 = (12 / (bn * kd * (kd + 1)) * ss - 3 * bn * (kd + 1)) / correction;
    r.chi2 = std::max(0.0, r.chi2);  // rounding can give -1e-15 for identical rank sums
    r.p = chi_squared_upper_tail(r.chi2, r.df);
    const double denom = bn * (kd - 1) - r.chi2;
    if (denom <= 0) {  // perfect concordance: F is infinite
        r.f = std::numeric_limits<double>::infinity();
        r.f_p = 0;
    } else {
        r.f = (bn - 1) * r.chi2 / denom;
        const boost::math::fisher_f dist(r.f_df1, r.f_df2);
        r.f_p = boost::math::cdf(boost::math::complement(dist, r.f));
    }
    return r;
}

// ---- Welch's t-test -----------------------------------------------------------

WelchResult welch_t_test(double mean1, double std1, std::size_t n1, double mean2, double std2, std::size_t n2) {
    if (n1 < 2 || n2 < 2) throw std::invalid_argument("welch_t_test: each sample needs n >= 2");
    if (!std::isfinite(mean1) || !std::isfinite(mean2) || !std::isfinite(std1) || !std::isfinite(std2))
        throw std::invalid_argument("welch_t_test: non-finite mean or standard deviation");
    if (std1 < 0 || std2 < 0) throw std::invalid_argument("welch_t_test: negative standard deviation");
    WelchResult r;
    const double a = std1 * std1 / static_cast<double>(n1);
    const double b = std2 * std2 / static_cast<double>(n2);
    const double se2 = a + b;
    if (!(se2 > 0)) {
        r.df = static_cast<double>(n1 + n2 - 2);
        if (mean1 == mean2) {
            r.t = 0;
            r.p = 1;
        } else {
            r.t = mean1 > mean2 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
            r.p = 0;
        }
        return r;
    }
    r.t = (mean1 - mean2) / std::sqrt(se2);
    r.df = se2 * se2 / (a * a / static_cast<double>(n1 - 1) + b * b / static_cast<double>(n2 - 1));
    r.p = students_t_two_sided(r.t, r.df);
    return r;
}

// ---- distribution helpers -------------------------------------------------------

double normal_upper_tail(double z) {
    return boost::math::cdf(boost::math::complement(boost::math::normal(0.0, 1.0), z));
}

double chi_squared_upper_tail(double x, double df) {
    if (x <= 0) return 1;
    return boost::math::cdf(boost::math::complement(boost::math::chi_squared(df), x));
}

double students_t_two_sided(double t, double df) {
    if (std::isinf(t)) return 0;
    return std::min(1.0, 2 * boost::math::cdf(boost::math::complement(boost::math::students_t(df), std::abs(t))));
}

}  // namespace mh::stats
