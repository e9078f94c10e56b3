// LSHADE_SPACMA (../shared/specs/algorithms/LSHADE_SPACMA.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "optimizers/lshade_spacma.hpp"
#include "tests/support/shade_testing.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using namespace mh::shade;
using namespace mh::spacma;

TEST(SpacmaCma, ConstantsOfTheSpec) {
    // §3: D = 10, N_init = 100: mu = 50, mu_eff0 = 26.967, c_c = 0.3453,
    // c_sigma = 0.6902, c_1 = 0.01290, c_mu = 0.2925, d_sigma = 2.7631, chi_N = 3.0847.
    // The spec's c_1 is off in the fourth digit: its own formula gives
    // 2 / (11.3^2 + 26.967) = 2 / 154.657 = 0.012932.
    const auto c = CmaConstants::initial(10, 100);
    EXPECT_EQ(c.mu, 50);
    EXPECT_NEAR(c.mueff, 26.967, 5e-4);
    EXPECT_NEAR(c.cc, 0.3453, 5e-5);
    EXPECT_NEAR(c.cs, 0.6902, 5e-5);
    EXPECT_NEAR(c.c1, 2 / (11.3 * 11.3 + c.mueff), 1e-15);
    EXPECT_NEAR(c.c1, 0.012932, 5e-7);
    EXPECT_NEAR(c.cmu, 0.2925, 5e-5);
    EXPECT_NEAR(c.damps, 2.7631, 5e-5);
    EXPECT_NEAR(c.chin, 3.0847, 5e-5);
    double sum = 0;
    for (double w : c.weights) sum += w;
    EXPECT_NEAR(sum, 1, 1e-14);
    EXPECT_TRUE(std::is_sorted(c.weights.rbegin(), c.weights.rend()));
    // Weights use the unfloored N/2: N = 5 -> mu = 2, w' = ln 3 - ln i.
    CmaConstants odd;
    odd.set_population(5);
    ASSERT_EQ(odd.mu, 2);
    EXPECT_NEAR(odd.weights[0], std::log(3.0) / (2 * std::log(3.0) - std::log(2.0)), 1e-15);
    // After a reduction mu, weights and mu_eff follow N_g; the rates stay.
    auto r = c;
    r.set_population(4);
    EXPECT_EQ(r.mu, 2);
    EXPECT_EQ(r.cc, c.cc);
    EXPECT_LT(r.mueff, c.mueff);
}

TEST(SpacmaFcp, ClassProbabilityUpdateByHand) {
    // Reference: clamp(0.8 M + 0.2 w1/(w1+w2), 0.2, 0.8).
    // M = 0.5, w1 = 3, w2 = 1: 0.4 + 0.2 * 0.75 = 0.55.
    EXPECT_NEAR(fcp_update(0.5, 3, 1, FcpRule::Reference, 0.8, 0.2, 0.8), 0.55, 1e-15);
    // No class-2 success: ratio 1 -> 0.8 * 0.75 + 0.2 = 0.8 (at the clamp).
    EXPECT_NEAR(fcp_update(0.75, 2, 0, FcpRule::Reference, 0.8, 0.2, 0.8), 0.8, 1e-15);
    EXPECT_NEAR(fcp_update(0.8, 2, 0, FcpRule::Reference, 0.8, 0.2, 0.8), 0.8, 1e-15);
    // Only class-2 successes from 0.2: 0.16 -> clamped to 0.2.
    EXPECT_NEAR(fcp_update(0.2, 0, 5, FcpRule::Reference, 0.8, 0.2, 0.8), 0.2, 1e-15);
    // The clamp is on the result, not on the ratio: M = 0.3, ratio 0.1:
    // reference 0.24 + 0.02 = 0.26; paper (1 - 0.8) 0.3 + 0.8 clamp(0.1) = 0.06 + 0.16 = 0.22.
    EXPECT_NEAR(fcp_update(0.3, 1, 9, FcpRule::Reference, 0.8, 0.2, 0.8), 0.26, 1e-15);
    EXPECT_NEAR(fcp_update(0.3, 1, 9, FcpRule::Paper, 0.8, 0.2, 0.8), 0.22, 1e-15);
    // No usable improvement: unchanged.
    EXPECT_EQ(fcp_update(0.4, 0, 0, FcpRule::Reference, 0.8, 0.2, 0.8), 0.4);
}

TEST(SpacmaCma, DecompositionAndItsFailureGuards) {
    // C = [[4, 1], [1, 3]] given as its upper triangle only (the lower one is
    // overwritten by the symmetrisation).
    CmaDecomposition dc(2);
    Eigen::MatrixXd c(2, 2);
    c << 4, 1, 99, 3;
    ASSERT_TRUE(dc.update(c));
    EXPECT_EQ(c(1, 0), 1);
    const Eigen::MatrixXd sym = (Eigen::MatrixXd(2, 2) << 4, 1, 1, 3).finished();
    // B diag(d) (B diag(d))^T = C and C^{-1/2} C C^{-1/2} = I.
    EXPECT_LT((dc.bd * dc.bd.transpose() - sym).norm(), 1e-14);
    EXPECT_LT((dc.invsqrt * sym * dc.invsqrt - Eigen::MatrixXd::Identity(2, 2)).norm(), 1e-14);
    // lambda_min <= 0: refused, previous state kept.
    const Eigen::MatrixXd bd_before = dc.bd;
    Eigen::MatrixXd neg(2, 2);
    neg << 1, 2, 2, 1;  // eigenvalues -1, 3
    EXPECT_FALSE(dc.update(neg));
    Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(2, 2);
    EXPECT_FALSE(dc.update(zero));
    Eigen::MatrixXd bad = sym;
    bad(0, 1) = NAN;
    EXPECT_FALSE(dc.update(bad));
    bad(0, 1) = INFINITY;
    EXPECT_FALSE(dc.update(bad));
    EXPECT_EQ(dc.bd, bd_before);
}

TEST(LshadeSpacma, SphereRunFollowsTheSpec) {
    // §8 checks 2-6 on the 10-D sphere sum x_j^2, N_init = 100, max_fes =
    // 10,000, over 6 seeds (the sigma peak depends strongly on the first mean
    // shift from m0 ~ U[0,1)^D, so single seeds vary by orders of magnitude).
    const auto s = lpsr_generation_sizes(100, 4, 10000);
    std::vector<double> peaks, below, fcp_early, fcp_late;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        mh::test::BatchRecordingSphere p(10, false);
        GenerationTrace trace;
        const auto r = mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {}, p, 10000, 100, seed, &trace);
        EXPECT_EQ(r.used, 10000);
        EXPECT_EQ(r.outside, 0);
        ASSERT_EQ(p.batches.size(), s.size() + 1);
        for (std::size_t g = 0; g < s.size(); ++g) EXPECT_EQ(p.batches[g + 1], s[g]);
        ASSERT_GE(trace.size(), 330u);

        double peak = 0, early = 0, late = 0;
        long long peak_gen = 0, below_one = -1;
        int n_early = 0, n_late = 0, class2 = 0;
        for (const auto& g : trace) {
            EXPECT_TRUE(g.hybrid) << "generation " << g.generation;
            // Check 5: one eigen-decomposition per generation while hybrid.
            EXPECT_EQ(g.decompositions, g.generation);
            // Check 4: uniform F in [0.45, 0.55) in the first half, adaptive after.
            const bool first = 2 * g.nfes_before <= 10000;
            for (double f : g.f) {
                if (first) {
                    EXPECT_TRUE(f >= 0.45 && f < 0.55) << f;
                } else {
                    EXPECT_TRUE(f > 0 && f <= 1);
                }
            }
            // Check 3: M_FCP in [0.2, 0.8].
            double mean = 0;
            for (double m : g.mextra) {
                EXPECT_TRUE(m >= 0.2 && m <= 0.8) << m;
                mean += m / static_cast<double>(g.mextra.size());
            }
            if (g.nfes_before < 3000) { early += mean; ++n_early; }
            if (g.nfes_before > 8000) { late += mean; ++n_late; }
            class2 += g.class2;
            if (g.sigma > peak) { peak = g.sigma; peak_gen = g.generation; }
            if (below_one < 0 && g.generation > peak_gen && g.sigma < 1) below_one = g.nfes_before + g.size;
            for (double c : g.mcr) EXPECT_TRUE((c >= 0 && c <= 1) || c == kTerminal);
            EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
            EXPECT_EQ(g.archive_capacity_end, static_cast<int>(std::lround(1.4 * g.size_end)));
        }
        EXPECT_GT(class2, 0);
        EXPECT_GE(peak_gen, 3);
        EXPECT_LE(peak_gen, 6);
        peaks.push_back(peak);
        below.push_back(below_one / 10000.0);
        fcp_early.push_back(early / n_early);
        fcp_late.push_back(late / n_late);
        std::printf("SPACMA sphere seed %d: sigma peak %.3g in generation %lld, below 1 after %.0f %% of the budget; "
                    "mean M_FCP %.3f (first 30 %%), %.3f (after 80 %%)\n",
                    static_cast<int>(seed), peak, peak_gen, below_one / 100.0, early / n_early, late / n_late);
    }
    // Check 2: sigma peaks between ~1e4 and ~1e8, then drops below 1 after
    // 55-85 % of the budget.
    EXPECT_GT(mh::test::median(peaks), 1e4);
    EXPECT_LT(mh::test::median(peaks), 1e8);
    EXPECT_GT(mh::test::median(below), 0.55);
    EXPECT_LT(mh::test::median(below), 0.85);
    // Check 3: M_FCP ~0.7 early (class 1 favoured), ~0.23 late (CMA-ES favoured).
    EXPECT_NEAR(mh::test::median(fcp_early), 0.7, 0.1);
    EXPECT_NEAR(mh::test::median(fcp_late), 0.23, 0.05);
}

TEST(LshadeSpacma, Cec2017ScheduleVariant) {
    // The spec §8 variant of the seed study (LSHADE_SPACMA-cec2017-schedule):
    // LPSR plan and half-budget switch for 100,000 evaluations, the run
    // stopped at 10,000 (the sizes: tests/support/shade_testing.hpp).
    mh::test::BatchRecordingSphere p(10);
    GenerationTrace trace;
    const auto r =
        mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {{"schedule_max_fes", "100000"}}, p, 10000, 100, 21, &trace);
    EXPECT_EQ(r.used, 10000);
    mh::test::expect_cec2017_schedule(p, trace);
    for (const auto& g : trace) {
        // No switch: uniform F in [0.45, 0.55) in every generation.
        for (double f : g.f) EXPECT_TRUE(f >= 0.45 && f < 0.55) << "generation " << g.generation << ": " << f;
        EXPECT_EQ(g.archive_capacity_end, static_cast<int>(std::lround(1.4 * g.size_end)));
    }
    // The run's own plan (default) for comparison: the switch at generation 68
    // (first generation starting after 5,000 evaluations), adaptive F after it.
    GenerationTrace own;
    mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {}, p, 10000, 100, 21, &own);
    ASSERT_GT(own.size(), 68u);
    EXPECT_LE(2 * own[66].nfes_before, 10000);  // generation 67
    EXPECT_GT(2 * own[67].nfes_before, 10000);  // generation 68
    bool adaptive = false;
    for (double f : own[67].f) adaptive = adaptive || f < 0.45 || f >= 0.55;
    EXPECT_TRUE(adaptive);
}

TEST(LshadeSpacma, SwitchesToClassOneOnlyWhenTheHybridisationStops) {
    // sigma0 = 1e-300: the first mean shift divided by sigma overflows the
    // evolution path and sigma becomes infinite; the guard (6.5 item 3)
    // switches the hybridisation off. From then on no CMA-ES trial, M_FCP is
    // frozen and no decomposition happens.
    mh::test::ShiftedSphere p(10);
    GenerationTrace trace;
    const auto r = mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {{"sigma0", "1e-300"}}, p, 3000, 50, 2, &trace);
    EXPECT_EQ(r.used, 3000);
    EXPECT_EQ(r.outside, 0);
    ASSERT_GE(trace.size(), 3u);
    EXPECT_FALSE(trace[0].hybrid);
    for (std::size_t g = 1; g < trace.size(); ++g) {
        EXPECT_EQ(trace[g].class2, 0);
        EXPECT_EQ(trace[g].mextra, trace[0].mextra);
        EXPECT_EQ(trace[g].decompositions, 0);
    }
    // Without the guard the covariance overflows and the reference rule (6.5
    // item 1: non-finite C at the decomposition) stops the hybridisation.
    GenerationTrace t2;
    mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {{"sigma0", "1e-300"}, {"sigma_guard", "false"}}, p, 3000,
                                          50, 2, &t2);
    EXPECT_FALSE(t2[0].hybrid);
    EXPECT_FALSE(std::isfinite(t2[0].sigma));
    EXPECT_EQ(t2.back().class2, 0);
    EXPECT_EQ(t2.back().decompositions, 0);
}

// §8 check 1: 10-D sphere, max_fes = 10,000, N_init = 100, 30 seeds: median
// 4e-25, worst 2.5e-22; must reach < 1e-18 in every seed. N_init = 180:
// median ~3e-17, worst ~4e-14.
TEST(SpacmaSanity, Sphere10D) {
    mh::test::BatchRecordingSphere p(10, false);
    std::vector<double> best, best180;
    for (int s = 1; s <= 30; ++s)
        best.push_back(mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {}, p, 10000, 100, 700 + s).best);
    for (int s = 1; s <= 15; ++s)
        best180.push_back(mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {{"init_population", "18D"}}, p,
                                                                10000, 100, 700 + s).best);
    const double med = mh::test::median(best), worst = *std::max_element(best.begin(), best.end());
    const double med180 = mh::test::median(best180), worst180 = *std::max_element(best180.begin(), best180.end());
    std::printf("SPACMA sphere 10-D N=100: median %.3g worst %.3g (spec 4e-25 / 2.5e-22)\n", med, worst);
    std::printf("SPACMA sphere 10-D N_init=180: median %.3g worst %.3g (spec 3e-17 / 4e-14)\n", med180, worst180);
    EXPECT_LT(worst, 1e-18);
    EXPECT_LT(med, 4e-25 * 100);
    EXPECT_GT(med, 4e-25 / 100);
    EXPECT_LT(med180, 3e-17 * 100);
    EXPECT_GT(med180, 3e-17 / 100);
}

}  // namespace

namespace {

TEST(LshadeSpacma, EveryAlternativeReadingRuns) {
    const std::vector<std::map<std::string, std::string>> variants{
        {{"fcp_rule", "paper"}}, {{"cma_init", "box"}}, {{"cma_recompute_rates", "true"}},
        {{"sigma_guard", "false"}}, {{"archive_start_rounding", "floor"}}};
    for (const auto& v : variants) {
        mh::test::BatchRecordingSphere p(10, false);
        GenerationTrace trace;
        const auto r = mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", v, p, 5000, 60, 3, &trace);
        EXPECT_EQ(r.used, 5000) << v.begin()->first;
        EXPECT_EQ(r.outside, 0);
        EXPECT_LT(r.best, 1e-3) << v.begin()->first;
        for (const auto& g : trace) {
            EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
            for (double m : g.mextra) EXPECT_TRUE(m >= 0.2 - 1e-15 && m <= 0.8 + 1e-15) << m;
        }
    }
    // cma_init = box: sigma0 = 0.5 * 200 = 100 at the start, so the first
    // update starts from a much larger step size than the reference's 0.5.
    mh::test::BatchRecordingSphere p(10, false);
    GenerationTrace box, ref;
    mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {{"cma_init", "box"}}, p, 300, 100, 5, &box);
    mh::test::run_shade<mh::LshadeSpacma>("LSHADE_SPACMA", {}, p, 300, 100, 5, &ref);
    ASSERT_FALSE(box.empty());
    ASSERT_FALSE(ref.empty());
    EXPECT_NE(box.front().sigma, ref.front().sigma);
}

}  // namespace
