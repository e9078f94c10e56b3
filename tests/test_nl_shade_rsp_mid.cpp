// NL-SHADE-RSP-MID (../shared/specs/algorithms/NL-SHADE-RSP-MID.md, cited
// "M"): the sanity checks of M §8.3 (schedules, restart test vectors, archive
// capacity and probability, binomial rate, silhouette and midpoint by hand,
// evaluations per generation, restart mechanics, sphere numbers), the k-means
// rules, the section-7 alternatives and replays of generation 1 (with and
// without the k-means split). The memory update by hand, the rank weights and
// the removal examples shared with NL-SHADE-LBC are in test_nl_shade_lbc.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <vector>

#include "optimizers/nl_shade_rsp_mid.hpp"
#include "tests/support/nl_shade_testing.hpp"
#include "tests/support/shade_testing.hpp"

namespace {

using namespace mh::nlshade;
using namespace mh::rspmid;
using mh::Rng;
using mh::test::run_nl;
using mh::test::Sphere90;

const char* kName = "NL-SHADE-RSP-MID";

// ---------------------------------------------------------------------------
// Formulas

// M §8.3 check 2 and §7 D5.
TEST(RspMidSchedule, RestartSizeTestVectors) {
    const double r = 141864;
    EXPECT_EQ(homographic_size(400, 20, 0.1, 802 / r), 330);
    EXPECT_EQ(homographic_size(330, 20, 0.1, 1134 / r), 265);
    EXPECT_EQ(homographic_size(265, 20, 0.1, 1401 / r), 214);
    EXPECT_EQ(homographic_size(214, 20, 0.1, 1617 / r), 176);
    EXPECT_EQ(homographic_size(20, 20, 0.1, 0.5), 20);
    EXPECT_EQ(homographic_size(7, 20, 0.1, 0.5), 20);
    EXPECT_EQ(homographic_size(400, 20, 0.1, 0.0), 400);
    EXPECT_EQ(homographic_size(400, 20, 0.1, 1.0), 20);
    // D5: remaining budget 1e5, N + 2 evaluations per generation.
    const int recursive[] = {400, 307, 233, 182, 146, 121, 103, 89, 79};
    const int closed[] = {400, 307, 282, 263, 247, 234, 223, 213, 204};
    for (bool closed_form : {false, true}) {
        long long used = 400;
        int n = 400;
        for (int g = 0; g < 9; ++g) {
            EXPECT_EQ(n, closed_form ? closed[g] : recursive[g]) << g << (closed_form ? " closed" : " recursive");
            used += n + 2;
            n = std::min(n, homographic_size(closed_form ? 400 : n, 20, 0.1, used / 1e5));
        }
    }
}

// M §8.3 checks 1 and 3: first-cycle sizes and archive capacities.
TEST(RspMidSchedule, FirstCycleSizesAndArchiveCapacity) {
    // The spec's values are read off a reference log ("N = 19 from ~92,900"):
    // the first nfes at which the formula gives each size must lie near them.
    auto first_at = [](int n_init, long long max_fes, int size) {
        long long nfes = 0;
        while (nl_size(n_init, 4, max_fes, nfes) > size) ++nfes;
        return nfes;
    };
    const long long m = 200000;
    EXPECT_EQ(nl_size(50, 4, m, 20000), 44);
    EXPECT_EQ(nl_size(50, 4, m, 50000), 34);
    EXPECT_EQ(nl_size(50, 4, m, 100000), 17);
    EXPECT_EQ(nl_size(50, 4, m, 150000), 7);
    EXPECT_NEAR(first_at(50, m, 19), 92900, 200);
    EXPECT_NEAR(first_at(50, m, 4), 179600, 300);
    const long long s = 10000;
    EXPECT_EQ(nl_size(100, 4, s, 202), 98);
    const std::pair<long long, int> f1[] = {{1900, 75}, {3200, 55}, {5000, 32}, {6100, 21}, {6500, 17}, {7650, 10}};
    // "n at ~nfes": the formula gives n somewhere within 100 evaluations of nfes.
    for (auto [nfes, n] : f1) {
        EXPECT_LE(first_at(100, s, n), nfes + 100) << n;
        EXPECT_GT(first_at(100, s, n - 1), nfes - 100) << n;
    }
    auto a_max = [](int n_max, long long max_fes, long long nfes) {
        return std::max(4, static_cast<int>(std::floor(2.1 * nl_size(n_max, 4, max_fes, nfes))));
    };
    EXPECT_EQ(static_cast<int>(std::floor(2.1 * 50)), 105);
    EXPECT_EQ(a_max(50, m, 100000), 35);
    EXPECT_EQ(a_max(50, m, 200000), 8);
    EXPECT_EQ(static_cast<int>(std::floor(2.1 * 400)), 840);
    EXPECT_EQ(a_max(400, 1000000, 294700), 489);
}

// M §8.3 check 5
TEST(RspMidCrossover, BinomialRate) {
    EXPECT_EQ(binomial_rate(0, 200000, 0.5), 0.0);
    EXPECT_EQ(binomial_rate(100000, 200000, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(binomial_rate(150000, 200000, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(binomial_rate(200000, 200000, 0.5), 1.0);
    EXPECT_GT(binomial_rate(100001, 200000, 0.5), 0.0);
}

// M §8.3 check 7
TEST(RspMidArchive, ProbabilityByHand) {
    // gains (f - g) / f with f = 10: slot 0 archive 0.1, slot 2 population 0.2.
    EXPECT_NEAR(archive_probability(0.1, 1, 0.2, 4, 0.1, 0.9), 0.6, 1e-12);
    // archive 0.5; population 0.01 and a tie (0): B = 0.01 / 3.
    EXPECT_NEAR(archive_probability(0.5, 1, 0.01, 4, 0.1, 0.9), 0.9, 1e-12);  // 0.9934 clamped
    EXPECT_EQ(archive_probability(0.0, 2, 0.3, 4, 0.1, 0.9), 0.5);            // only ties among archive users
    EXPECT_EQ(archive_probability(0.0, 0, 0.3, 4, 0.1, 0.9), 0.5);            // no archive user
    EXPECT_EQ(archive_probability(0.2, 4, 0.0, 4, 0.1, 0.9), 0.9);            // all slots archive users
    EXPECT_NEAR(archive_probability(0.01, 1, 3.0, 4, 0.1, 0.9), 0.1, 1e-12);  // lower clamp
}

// M §8.3 check 9
TEST(RspMidMidpoint, SilhouetteByHand) {
    const std::vector<double> x{0, 1, 10, 11};
    const std::vector<int> l{0, 0, 1, 1};
    EXPECT_NEAR(silhouette(x, 4, 1, l), 0.899749, 1e-6);
    // One empty cluster: 0; a singleton cluster contributes s = 0.
    EXPECT_EQ(silhouette(x, 4, 1, std::vector<int>{0, 0, 0, 0}), 0.0);
    // {0, 1, 2} and {10}: s = (b - a) / b for the three, 0 for the singleton.
    const std::vector<double> y{0, 1, 2, 10};
    const double s0 = (10 - 1.5) / 10.0, s1 = (9 - 1.0) / 9.0, s2 = (8 - 1.5) / 8.0;
    EXPECT_NEAR(silhouette(y, 4, 1, std::vector<int>{0, 0, 0, 1}), (s0 + s1 + s2) / 4, 1e-12);
}

// M §8.3 check 10
TEST(RspMidMidpoint, TinyCaseNearestTrialAndMeans) {
    const std::vector<double> t{0, 0, 2, 0, 0, 2, 2, 2};
    const std::vector<double> mu{1, 1};
    EXPECT_EQ(nearest_row(t, 4, mu), 0u);  // all at sqrt(2): the first
    // After u_0 = mu the stagnation mean is (1.25, 1.25).
    std::vector<double> u = t;
    u[0] = u[1] = 1;
    double m0 = 0, m1 = 0;
    for (int i = 0; i < 4; ++i) m0 += u[2 * i] / 4, m1 += u[2 * i + 1] / 4;
    EXPECT_EQ(m0, 1.25);
    EXPECT_EQ(m1, 1.25);
    EXPECT_EQ(nearest_row(t, 4, std::vector<double>{1.9, 0.2}), 1u);
}

TEST(RspMidMidpoint, TwoMeansFindsTwoClustersWithTwoDraws) {
    // 6 points in two groups along x; the initial centroids are two draws.
    const std::vector<double> x{0, 0, 1, 0, 0, 1, 10, 10, 11, 10, 10, 11};
    std::vector<double> c(4), scratch(4);
    std::vector<int> labels(6);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        Rng rng(seed), copy(seed);
        two_means(rng, x, 6, 2, 1e-5, 1000, c, labels, scratch);
        (void)copy.below(6);
        (void)copy.below(6);
        EXPECT_EQ(rng.state(), copy.state()) << "k-means uses exactly two draws";
        // Either the split into the two groups, or (both draws in one group
        // and the empty-cluster repair) still the two groups in the end.
        EXPECT_EQ(labels[0], labels[1]);
        EXPECT_EQ(labels[1], labels[2]);
        EXPECT_EQ(labels[3], labels[4]);
        EXPECT_EQ(labels[4], labels[5]);
        EXPECT_NE(labels[0], labels[3]) << seed;
        const int a = labels[0];
        EXPECT_NEAR(c[static_cast<std::size_t>(2 * a)], 1.0 / 3, 1e-12);
        EXPECT_NEAR(c[static_cast<std::size_t>(2 * (1 - a))], 31.0 / 3, 1e-12);
        EXPECT_GT(silhouette(x, 6, 2, labels), 0.8);
    }
    // All points equal: the second cluster stays empty, silhouette 0.
    const std::vector<double> same(8, 3.0);
    Rng rng(1);
    std::vector<int> l4(4);
    two_means(rng, same, 4, 2, 1e-5, 1000, c, l4, scratch);
    EXPECT_EQ(silhouette(same, 4, 2, l4), 0.0);
}

// ---------------------------------------------------------------------------
// Runs

// M §8.3 checks 1, 3, 4, 8: evaluations per generation, sizes, archive
// capacity, p-best pool, archive probability, crossover type share.
TEST(RspMidRun, EvaluationsPerGenerationAndSchedules) {
    Sphere90 p(10, true);
    GenerationTrace trace;
    const auto r = run_nl<mh::NlShadeRspMid>(kName, {}, p, 60000, 50, 3, &trace);
    EXPECT_EQ(r.used, 60000);
    EXPECT_EQ(r.outside, 0);
    int exponential = 0, restarts = 0, splits = 0;
    for (const auto& g : trace) {
        exponential += g.exponential;
        ASSERT_TRUE(g.p_archive == 0.5 || (g.p_archive >= 0.1 && g.p_archive <= 0.9)) << g.p_archive;
        EXPECT_EQ(g.p_num, pbest_pool(g.size, 0.2, 0.2, 60000, g.nfes_before));
        if (g.restart) {
            ++restarts;
            continue;
        }
        // N_g trials plus 2 midpoints (split, only for N_g >= 20) or 1.
        EXPECT_EQ(g.nfes_after - g.nfes_before, g.size + g.midpoint_evals);
        EXPECT_TRUE(g.midpoint_evals == 1 || (g.midpoint_evals == 2 && g.size >= 20)) << g.size;
        splits += g.midpoint_evals == 2;
        const int n_max = g.cycle == 0 ? 50 : 400;
        EXPECT_EQ(g.archive_capacity_end,
                  std::max(4, static_cast<int>(std::floor(2.1 * nl_size(n_max, 4, 60000, g.nfes_after)))));
        EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
        if (g.cycle == 0) {
            EXPECT_EQ(g.size_end, std::min(g.size, nl_size(50, 4, 60000, g.nfes_after)));
        } else {
            EXPECT_GE(g.size_end, 20);
            EXPECT_LE(g.size_end, g.size);
        }
        if (g.generation == 1) {
            EXPECT_EQ(g.archive_capacity, 105);
            EXPECT_EQ(g.archive_size, 0);
            EXPECT_EQ(g.p_archive, 0.5);
        }
    }
    EXPECT_GT(splits, 10);
    EXPECT_NEAR(static_cast<double>(exponential) / static_cast<double>(trace.size()), 0.5, 0.05);
    // M §8.3 check 13: the sphere stagnates into restarts (the first after ~28,000 evaluations).
    EXPECT_GE(restarts, 1);
}

// M §8.3 check 11: stagnation restart at the end of generation 10 of a cycle,
// bound restart in generation 10 with the trial unevaluated; what a restart resets.
TEST(RspMidRun, RestartMechanics) {
    {
        // A box of width 1e-10: the trial mean never moves by 1e-9.
        Sphere90 p(std::vector<double>(5, 1.0), std::vector<double>(5, 1.0 + 1e-10), false);
        GenerationTrace t;
        run_nl<mh::NlShadeRspMid>(kName, {}, p, 6000, 30, 2, &t);
        ASSERT_GT(t.size(), 12u);
        EXPECT_EQ(t[9].restart, 's');
        for (int g = 0; g < 9; ++g) EXPECT_EQ(t[static_cast<std::size_t>(g)].restart, 0) << g;
        EXPECT_EQ(t[9].stagnation, 9);
        const auto& c1 = t[10];  // the first generation of the restart cycle
        EXPECT_EQ(c1.cycle, 1);
        EXPECT_EQ(c1.size, 400);
        EXPECT_EQ(c1.p_archive, 0.5);
        EXPECT_EQ(c1.archive_size, 0);
        EXPECT_EQ(c1.archive_capacity, 840);
        EXPECT_EQ(c1.nfes_before, t[9].nfes_after + 400);
        int changed = 0;
        for (double v : c1.mf) changed += v != 0.2;
        EXPECT_LE(changed, 1);  // memories were reset to 0.2 (one slot written since)
        // The next stagnation restart again at the 10th generation of the cycle.
        ASSERT_GT(t.size(), 20u);
        EXPECT_EQ(t[19].restart, 's');
        EXPECT_EQ(t[19].cycle, 1);
    }
    {
        // Coordinate 0 has lb = ub = 0: every trial touches the bound; slot 0
        // fires in generation 10 before anything of that generation is evaluated.
        std::vector<double> lo(4, -10), hi(4, 10);
        lo[0] = hi[0] = 0;
        Sphere90 p(lo, hi, false);
        GenerationTrace t;
        const auto r = run_nl<mh::NlShadeRspMid>(kName, {}, p, 3000, 10, 4, &t);
        EXPECT_EQ(r.used, 3000);
        ASSERT_GT(t.size(), 10u);
        EXPECT_EQ(t[9].restart, 'b');
        EXPECT_EQ(t[9].nfes_after, t[9].nfes_before);  // no trial, no midpoint
        for (int g = 0; g < 9; ++g) EXPECT_EQ(t[static_cast<std::size_t>(g)].restart, 0);
        EXPECT_EQ(t[10].cycle, 1);
        EXPECT_EQ(t[10].size, 400);
        // D4 individual: the parents touch the bound too; the cycle ends after
        // generation 10's selection, with its trials and midpoint evaluated.
        GenerationTrace u;
        run_nl<mh::NlShadeRspMid>(kName, {{"bound_check_on", "individual"}}, p, 3000, 10, 4, &u);
        ASSERT_GT(u.size(), 10u);
        EXPECT_EQ(u[9].restart, 'b');
        EXPECT_EQ(u[9].nfes_after - u[9].nfes_before, u[9].size + 1);
    }
}

// M §8.3 check 13: sphere numbers of the authors' code (no target stop, 30
// runs each). The reference had exactly one stagnation restart in every run at
// N = 50 (at 8,400-9,900 evaluations) and none at N = 100; ours, over 60
// seeds: one in 57 runs at 8,518-9,980 (none in 3) and one in 2 runs at N =
// 100, so the counts are asserted in at least 27 of the 30 runs.
TEST(RspMidSanity, SphereNumbersOfTheReference) {
    struct Case {
        bool shifted;
        long long max_fes;
        int n, runs;
        double ref;
        int restarts;  // stagnation restarts expected (-1: not pinned)
    };
    const Case cases[] = {{false, 10000, 100, 30, 3.7e-12, 0},
                          {false, 10000, 50, 30, 2.6e-16, 1},
                          {true, 10000, 100, 30, 1.8e-11, -1},
                          {false, 200000, 50, 2, 1.4e-23, 10}};
    for (const auto& c : cases) {
        Sphere90 p(10, c.shifted);
        std::vector<double> best;
        int as_expected = 0;
        for (int s = 1; s <= c.runs; ++s) {
            GenerationTrace t;
            best.push_back(run_nl<mh::NlShadeRspMid>(kName, {}, p, c.max_fes, c.n, 700 + s, &t).best);
            int stag = 0, bound = 0;
            long long first = 0;
            for (const auto& g : t) {
                stag += g.restart == 's';
                bound += g.restart == 'b';
                if (g.restart && !first) first = g.nfes_after;
            }
            EXPECT_EQ(bound, 0);
            if (stag == c.restarts) ++as_expected;
            if (first && c.restarts == 1) {
                EXPECT_GE(first, 8000);
                EXPECT_LE(first, 10000);
            }
            if (first && c.restarts == 10) {
                EXPECT_GE(first, 27000);  // reference 27,600-30,100
                EXPECT_LE(first, 31000);
            }
        }
        const double med = mh::test::median(best), worst = *std::max_element(best.begin(), best.end());
        std::printf("NL-SHADE-RSP-MID sphere%s N=%d max_fes=%lld: median %.3g worst %.3g (reference %.3g), "
                    "%d of %d runs with the reference's restart count\n",
                    c.shifted ? "90" : "", c.n, c.max_fes, med, worst, c.ref, as_expected, c.runs);
        EXPECT_LT(worst, 1e-6);
        EXPECT_LT(med, c.ref * 30);
        EXPECT_GT(med, c.ref / 30);
        if (c.restarts >= 0) {
            EXPECT_GE(as_expected, c.runs == 30 ? 27 : c.runs);
        }
    }
}

// Every section-7 alternative (and the split switch) runs, stays inside the
// box and spends the budget.
TEST(RspMidRun, EveryAlternativeReadingRuns) {
    const std::vector<std::map<std::string, std::string>> variants{
        {{"midpoint_of", "population"}},       {{"midpoint_target", "parent"}},  {{"stagnation_rule", "lag"}},
        {{"bound_check_on", "individual"}},    {{"restart_size_rule", "closed_form"}},
        {{"worst_removal", "exact"}},          {{"resample_side_effects", "local"}},
        {{"arch_gain", "relative"}},           {{"kmeans_split", "false"}}};
    Sphere90 p(10, true);
    const auto base = run_nl<mh::NlShadeRspMid>(kName, {}, p, 40000, 50, 5);
    for (const auto& v : variants) {
        GenerationTrace trace;
        const auto r = run_nl<mh::NlShadeRspMid>(kName, v, p, 40000, 50, 5, &trace);
        EXPECT_EQ(r.used, 40000) << v.begin()->first;
        EXPECT_EQ(r.outside, 0) << v.begin()->first;
        EXPECT_LT(r.best, 1e-8) << v.begin()->first;
        std::printf("%s=%s: best %.4g (defaults %.4g)\n", v.begin()->first.c_str(), v.begin()->second.c_str(), r.best,
                    base.best);
        if (v.begin()->first == "kmeans_split") {
            for (const auto& g : trace) ASSERT_LE(g.midpoint_evals, 1);
        }
        if (v.begin()->first == "stagnation_rule") {
            for (const auto& g : trace) ASSERT_EQ(g.stagnation, 0);  // the lag rule keeps no counter
        }
    }
}

// ---------------------------------------------------------------------------
// Replay of the initialisation and generation 1 (M §4, §5.1-5.5), an
// independent transcription compared with the evaluated points. n < 20: the
// plain mean; n >= 20: the k-means split (rspmid::two_means, tested above).
void replay_first_generation(std::uint64_t seed, int n) {
    const int dim = 3;
    const auto d = static_cast<std::size_t>(dim);
    const double lo = -10, hi = 10;
    Sphere90 p(dim, false, lo, hi);
    const long long max_fes = 2 * n + 2;
    const auto r = run_nl<mh::NlShadeRspMid>(kName, {}, p, max_fes, n, seed, nullptr, true);
    ASSERT_EQ(static_cast<long long>(r.points.size()), max_fes);
    Rng rng(seed);
    const auto un = static_cast<std::size_t>(n);
    std::vector<double> x(un * d), f(un);
    for (auto& v : x) v = rng.uniform(lo, hi);
    for (std::size_t i = 0; i < un; ++i) {
        ASSERT_EQ(r.points[i], std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(i * d),
                                                   x.begin() + static_cast<std::ptrdiff_t>((i + 1) * d)));
        f[i] = p.evaluate(std::span<const double>(x).subspan(i * d, d));
    }
    std::vector<int> order(un), rank(un);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f[static_cast<std::size_t>(a)] < f[static_cast<std::size_t>(b)]; });
    for (std::size_t k = 0; k < un; ++k) rank[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
    const int p_num = static_cast<int>(std::floor(std::max(2.0, n * (0.2 + 0.2 * n / static_cast<double>(max_fes)))));
    std::vector<double> cum(un);
    double tot = 0;
    for (std::size_t k = 0; k < un; ++k) cum[k] = tot += std::exp(-1.0 * static_cast<double>(k) / n);
    auto rank_draw = [&] {
        const double u = rng.uniform() * tot;
        std::size_t k = 0;
        while (k + 1 < un && !(u < cum[k])) ++k;
        return order[k];
    };
    auto cauchy = [&](double m) {
        double v;
        do v = rng.cauchy(m, 0.1);
        while (v <= 0);
        return std::min(v, 1.0);
    };
    const int h = 20 * dim;
    const bool exponential = rng.uniform() < 0.5;
    std::vector<double> cr(un), fi(un);
    for (std::size_t i = 0; i < un; ++i) {
        (void)rng.below(static_cast<std::size_t>(h));  // memories all 0.2
        cr[i] = std::clamp(rng.normal(0.2, 0.1), 0.0, 1.0);
        fi[i] = cauchy(0.2);
    }
    std::sort(cr.begin(), cr.end());
    std::vector<double> trials(un * d);
    for (std::size_t i = 0; i < un; ++i) {
        const double* xi = x.data() + i * d;
        double* u = trials.data() + i * d;
        const double nfe_i = static_cast<double>(n + static_cast<int>(i));
        const double cr_b = nfe_i <= 0.5 * max_fes ? 0.0 : (nfe_i / max_fes - 0.5) / 0.5;
        bool ok = false;
        for (int a = 1; a <= 10 && !ok; ++a) {  // a > 10 (new F, CR, type) never happens here
            const double c = cr[static_cast<std::size_t>(rank[i])];
            int pb = order[rng.below(static_cast<std::size_t>(p_num))];
            for (int k = 0; k < 25 && pb == static_cast<int>(i); ++k) pb = order[rng.below(static_cast<std::size_t>(p_num))];
            int r1 = static_cast<int>(rng.below(un));
            for (int k = 0; k < 25 && r1 == pb; ++k) r1 = static_cast<int>(rng.below(un));
            (void)rng.uniform();  // the archive coin (empty archive)
            int r2 = rank_draw();
            for (int k = 0; k < 25 && (r2 == static_cast<int>(i) || r2 == pb || r2 == r1); ++k) r2 = rank_draw();
            std::vector<double> v(d);
            for (std::size_t j = 0; j < d; ++j)
                v[j] = xi[j] + fi[i] * (x[static_cast<std::size_t>(pb) * d + j] - xi[j]) +
                       fi[i] * (x[static_cast<std::size_t>(r1) * d + j] - x[static_cast<std::size_t>(r2) * d + j]);
            const std::size_t jrand = rng.below(d);
            if (exponential) {
                const std::size_t start = rng.below(d);
                std::size_t end = start + 1;
                while (rng.uniform() < c && end < d) ++end;
                for (std::size_t j = 0; j < d; ++j) u[j] = (j >= start && j < end) ? v[j] : xi[j];
            } else {  // the scheduled rate CR_b, not the adapted CR
                for (std::size_t j = 0; j < d; ++j) u[j] = (rng.uniform() < cr_b || j == jrand) ? v[j] : xi[j];
            }
            ok = true;
            for (std::size_t j = 0; j < d; ++j) ok = ok && u[j] >= lo && u[j] <= hi;
        }
        ASSERT_TRUE(ok) << "the replay does not cover more than 10 attempts";
        EXPECT_EQ(r.points[un + i], std::vector<double>(u, u + d)) << "seed " << seed << " trial " << i;
    }
    std::vector<double> mu(2 * d, 0.0);
    bool split = false;
    if (n >= 20) {
        std::vector<int> labels(un);
        std::vector<double> scratch(2 * d);
        two_means(rng, trials, n, dim, 1e-5, 1000, mu, labels, scratch);
        split = silhouette(trials, n, dim, labels) > 1 / (4 * std::sqrt(3.0));
    }
    if (!split) {
        std::fill(mu.begin(), mu.end(), 0.0);
        for (std::size_t i = 0; i < un; ++i)
            for (std::size_t j = 0; j < d; ++j) mu[j] += trials[i * d + j];
        for (std::size_t j = 0; j < d; ++j) mu[j] /= n;
    }
    EXPECT_EQ(r.points[2 * un], std::vector<double>(mu.begin(), mu.begin() + static_cast<std::ptrdiff_t>(d)))
        << "seed " << seed << " midpoint";
    if (split) {
        EXPECT_EQ(r.points[2 * un + 1], std::vector<double>(mu.begin() + static_cast<std::ptrdiff_t>(d), mu.end()));
    }
}

TEST(RspMidRun, ReplayOfTheFirstGeneration) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        replay_first_generation(seed, 6);
        replay_first_generation(seed, 24);
    }
}

}  // namespace
