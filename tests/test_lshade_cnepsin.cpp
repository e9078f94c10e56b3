// LSHADE_cnEpSin (../shared/specs/algorithms/LSHADE_cnEpSin.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "optimizers/lshade_cnepsin.hpp"
#include "tests/support/shade_testing.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using namespace mh::shade;
using namespace mh::cnepsin;

TEST(CnEpSinSchedule, SinusoidsByHand) {
    // Configuration 1 with freq0 = 0.5: sin(pi g + pi) = 0 for integer g, so
    // F = 0.5 (spec A3, §8 check 4).
    for (long long g = 1; g <= 400; ++g) EXPECT_NEAR(sinusoid_f_config1(g, 333, 0.5), 0.5, 1e-12) << g;
    // With another frequency the formula is not constant:
    // freq0 = 0.25, g = 1, G_max = 10: 0.5 (sin(pi/2 + pi) * 9/10 + 1) = 0.5 (1 - 0.9) = 0.05.
    EXPECT_NEAR(sinusoid_f_config1(1, 10, 0.25), 0.05, 1e-15);
    // Configuration 2: F = 0.5 (sin(2 pi freq g) g / G_max + 1).
    // freq = 0.25, g = 1, G_max = 4: 0.5 (1 * 0.25 + 1) = 0.625.
    EXPECT_NEAR(sinusoid_f_config2(1, 4, 0.25), 0.625, 1e-15);
    // freq = 0.75, g = 1, G_max = 2: 0.5 (-1 * 0.5 + 1) = 0.25.
    EXPECT_NEAR(sinusoid_f_config2(1, 2, 0.75), 0.25, 1e-15);
    // Amplitude bound: F in [0.5 - 0.5 g/G_max, 0.5 + 0.5 g/G_max].
    for (double fr : {0.1, 0.37, 0.5, 0.93, 1.0})
        for (long long g = 1; g <= 333; g += 7) {
            const double f = sinusoid_f_config2(g, 333, fr);
            EXPECT_LE(std::fabs(f - 0.5), 0.5 * g / 333.0 + 1e-15);
        }
}

TEST(CnEpSinSchedule, ConfigurationChoice) {
    // S1 = 30/(30+70) + 0.01 = 0.31, S2 = 20/(20+20) + 0.01 = 0.51,
    // p1 = 0.31 / 0.82.
    EXPECT_NEAR(config1_probability(30, 70, 20, 20), 0.31 / 0.82, 1e-15);
    EXPECT_EQ(choose_config_deterministic(0.31 / 0.82), 2);
    EXPECT_EQ(choose_config_deterministic(0.6), 1);
    EXPECT_EQ(choose_config_deterministic(0.5), 2);  // ties go to 2 (A2)
    // Placeholder counts 1/1 give a nominal 50 % + 0.01.
    EXPECT_NEAR(config1_probability(1, 1, 1, 1), 0.5, 1e-15);
}

TEST(CnEpSinSchedule, HorizonAndFirstHalfGenerations) {
    mh::LshadeCnEpSin opt(mh::Params("LSHADE_cnEpSin", mh::LshadeCnEpSin::info().params));
    // §8 check 2.
    EXPECT_EQ(opt.horizon(100, 10000), 333);
    EXPECT_EQ(opt.horizon(180, 100000), 2163);
    EXPECT_EQ(opt.horizon(180, 10000), 214);
    mh::LshadeCnEpSin fixed(mh::Params("LSHADE_cnEpSin", mh::LshadeCnEpSin::info().params, {{"gmax", "100"}}));
    EXPECT_EQ(fixed.horizon(100, 10000), 100);
}

TEST(CnEpSin, GenerationsOfTheSpecInARun) {
    // §8 check 3: N_init = 100, max_fes = 10,000: the first-half phase covers
    // generations 1..67; the configuration is random in 1..20, success-driven
    // in 21..67; from 68 on F comes from the Cauchy memory.
    mh::test::BatchRecordingSphere p(10);
    GenerationTrace trace;
    const auto r = mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", {}, p, 10000, 100, 21, &trace);
    EXPECT_EQ(r.used, 10000);
    const auto s = lpsr_generation_sizes(100, 4, 10000);
    ASSERT_EQ(p.batches.size(), s.size() + 1);
    for (std::size_t g = 0; g < s.size(); ++g) EXPECT_EQ(p.batches[g + 1], s[g]);
    ASSERT_GE(trace.size(), 330u);
    int config1 = 0, config2 = 0, rotated = 0;
    long long outside = 0, trials = 0;
    for (const auto& g : trace) {
        trials += g.size;
        outside += g.outside;
        rotated += g.rotated;
        EXPECT_EQ(g.size, s[static_cast<std::size_t>(g.generation - 1)]);
        EXPECT_EQ(g.config != 0, g.generation <= 67) << "generation " << g.generation;
        EXPECT_EQ(g.config != 0, 2 * g.nfes_before <= 10000);
        if (g.config == 1) {
            ++config1;
            for (double f : g.f) EXPECT_NEAR(f, 0.5, 1e-12);  // §8 check 4
        } else if (g.config == 2) {
            ++config2;
            for (double f : g.f) EXPECT_LE(std::fabs(f - 0.5), 0.5 * g.generation / 333.0 + 1e-12);
        } else {
            for (double f : g.f) EXPECT_TRUE(f > 0 && f <= 1);
        }
        // Archive: JADE rule, A_max = round(1.4 N_g) after a reduction, 140 at the start.
        EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
        EXPECT_EQ(g.archive_capacity_end, g.generation == 1 && g.size_end == 100 ? 140 : static_cast<int>(std::lround(1.4 * g.size_end)));
        EXPECT_EQ(g.p_num, std::max(2, static_cast<int>(std::lround(0.11 * g.size))));
        for (double c : g.mcr) EXPECT_TRUE((c >= 0 && c <= 1) || c == kTerminal);
        for (double q : g.mextra) EXPECT_TRUE(q > 0 && q <= 1);
        for (double f : g.mf) EXPECT_TRUE(f > 0 && f <= 1);
    }
    EXPECT_GT(config1, 0);
    EXPECT_GT(config2, 0);
    // Rotated crossover in about pb = 40 % of the generations.
    EXPECT_NEAR(rotated / double(trace.size()), 0.4, 0.1);
    // §8 check 5: with the reference setting a few trials leave the box.
    std::printf("cnEpSin: %lld of %lld trials outside the box (%.2f %%), %d rotated generations\n", outside, trials,
                100.0 * outside / trials, rotated);
    EXPECT_EQ(outside, r.outside);
    EXPECT_GT(outside, 0);
    EXPECT_LT(outside, trials / 10);
}

TEST(CnEpSinSchedule, HorizonOfTheScheduleBudget) {
    // G_max simulated for schedule_max_fes when it is set: the reference's
    // D = 10 constant 2163 (N_init = 180, 100,000 evaluations, §8 check 2) for a
    // run that stops at 10,000; the fixed gmax wins over the simulation.
    const auto params = mh::LshadeCnEpSin::info().params;
    mh::LshadeCnEpSin plan(mh::Params("LSHADE_cnEpSin", params, {{"schedule_max_fes", "100000"}}));
    EXPECT_EQ(plan.horizon(180, 10000), 2163);
    mh::LshadeCnEpSin variant(
        mh::Params("LSHADE_cnEpSin", params, {{"schedule_max_fes", "100000"}, {"gmax", "100"}}));
    EXPECT_EQ(variant.horizon(100, 10000), 100);
}

TEST(CnEpSin, Cec2017ScheduleVariant) {
    // The spec §8 variant of the seed study (LSHADE_cnEpSin-cec2017-schedule):
    // LPSR plan and half-budget switch for 100,000 evaluations, G_max = 100,
    // the run stopped at 10,000 (the sizes: tests/support/shade_testing.hpp).
    mh::test::BatchRecordingSphere p(10);
    GenerationTrace trace;
    const auto r = mh::test::run_shade<mh::LshadeCnEpSin>(
        "LSHADE_cnEpSin", {{"schedule_max_fes", "100000"}, {"gmax", "100"}}, p, 10000, 100, 21, &trace);
    EXPECT_EQ(r.used, 10000);
    mh::test::expect_cec2017_schedule(p, trace);
    int config2 = 0;
    for (const auto& g : trace) {
        // No switch: every generation is a first-half one with a sinusoidal F.
        EXPECT_NE(g.config, 0) << "generation " << g.generation;
        if (g.config == 2) {
            ++config2;
            // Amplitude g / G_max with G_max = 100: beyond generation 100 it
            // exceeds 0.5, so F may leave (0, 1] (the literal formula).
            for (double f : g.f) EXPECT_LE(std::fabs(f - 0.5), 0.5 * g.generation / 100.0 + 1e-12);
        }
    }
    EXPECT_GT(config2, 0);
    // The run's own plan (default) for comparison: switch at generation 68.
    GenerationTrace own;
    mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", {{"gmax", "100"}}, p, 10000, 100, 21, &own);
    for (const auto& g : own) EXPECT_EQ(g.config != 0, g.generation <= 67) << "generation " << g.generation;
}

TEST(CnEpSin, ConfigurationIsSuccessDrivenAfterTheLearningPeriod) {
    // After LP generations the configuration follows the success rates of the
    // last LP entries: recompute them from the trace and compare.
    mh::test::ShiftedSphere p(10);
    GenerationTrace trace;
    mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", {}, p, 10000, 100, 4, &trace);
    for (const auto& g : trace) {
        if (g.config == 0 || g.generation <= 20) continue;
        double ns1 = 0, nf1 = 0, ns2 = 0, nf2 = 0;
        for (long long k = g.generation - 20; k < g.generation; ++k) {
            const auto& h = trace[static_cast<std::size_t>(k - 1)];
            const double ns = h.successes, nf = h.size - h.successes;
            if (h.config == 1) { ns1 += ns; nf1 += nf; ns2 += 1; nf2 += 1; }
            else { ns2 += ns; nf2 += nf; ns1 += 1; nf1 += 1; }
        }
        EXPECT_EQ(g.config, choose_config_deterministic(config1_probability(ns1, nf1, ns2, nf2)))
            << "generation " << g.generation;
    }
}

TEST(CnEpSin, RepairedRotatedTrialsStayInside) {
    mh::test::ShiftedSphere p(10);
    const auto r = mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", {{"repair_rotated_trials", "true"}}, p,
                                                          10000, 100, 21);
    EXPECT_EQ(r.used, 10000);
    EXPECT_EQ(r.outside, 0);
}

// §8 check 1: 10-D sphere, max_fes = 10,000, N_init = 100 (G_max = 333), 30
// seeds: median 1.9e-15, worst 1.5e-13; required < 1e-11 in every seed, median
// within ~30x of 2e-15. N_init = 180: median ~8e-10 (worst ~2e-8).
TEST(CnEpSinSanity, ShiftedSphere10D) {
    mh::test::ShiftedSphere p(10);
    std::vector<double> best, best180;
    for (int s = 1; s <= 30; ++s)
        best.push_back(mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", {}, p, 10000, 100, 500 + s).best);
    for (int s = 1; s <= 15; ++s)
        best180.push_back(mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", {{"init_population", "18D"}}, p,
                                                                 10000, 100, 500 + s).best);
    const double med = mh::test::median(best), worst = *std::max_element(best.begin(), best.end());
    const double med180 = mh::test::median(best180), worst180 = *std::max_element(best180.begin(), best180.end());
    std::printf("cnEpSin sphere 10-D N=100: median %.3g worst %.3g (spec 1.9e-15 / 1.5e-13)\n", med, worst);
    std::printf("cnEpSin sphere 10-D N_init=180: median %.3g worst %.3g (spec 8e-10 / 2e-8)\n", med180, worst180);
    EXPECT_LT(worst, 1e-11);
    EXPECT_LT(med, 2e-15 * 30);
    EXPECT_GT(med, 2e-15 / 30);
    EXPECT_LT(med180, 8e-10 * 30);
    EXPECT_GT(med180, 8e-10 / 30);
}

}  // namespace

namespace {

TEST(CnEpSin, EveryAlternativeReadingRuns) {
    const std::vector<std::map<std::string, std::string>> variants{
        {{"config_choice", "roulette"}}, {{"gmax", "100"}}, {{"archive_start_rounding", "floor"}},
        {{"init_population", "18D"}}};
    for (const auto& v : variants) {
        mh::test::ShiftedSphere p(10);
        GenerationTrace trace;
        const auto r = mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", v, p, 5000, 60, 3, &trace);
        EXPECT_EQ(r.used, 5000) << v.begin()->first;
        EXPECT_LT(r.best, 1.0) << v.begin()->first;
        for (const auto& g : trace) {
            EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
            if (g.config == 2 && v.begin()->first == "gmax") {  // amplitude g / 100
                for (double f : g.f) EXPECT_LE(std::fabs(f - 0.5), 0.5 * g.generation / 100.0 + 1e-12);
            }
        }
    }
    // A8: r_arc N_init = 2.5 * 61 = 152.5 -> round 153, floor 152.
    mh::test::ShiftedSphere p(4);
    GenerationTrace a, b;
    mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", {{"arc_rate", "2.5"}}, p, 200, 61, 3, &a);
    mh::test::run_shade<mh::LshadeCnEpSin>("LSHADE_cnEpSin", {{"arc_rate", "2.5"}, {"archive_start_rounding", "floor"}},
                                           p, 200, 61, 3, &b);
    EXPECT_EQ(a.front().archive_capacity, 153);
    EXPECT_EQ(b.front().archive_capacity, 152);
}

}  // namespace
