// LSHADE (../shared/specs/algorithms/LSHADE.md) and the shared pieces of the
// L-SHADE family (optimizers/shade_common.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>

#include "optimizers/lshade.hpp"
#include "optimizers/shade_common.hpp"
#include "tests/support/shade_testing.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using namespace mh::shade;
using mh::Rng;

// ---------------------------------------------------------------------------
// Linear population size reduction (L §3, §5 step 6; E §3)

TEST(ShadeSchedule, PlannedSizeFormula) {
    // round(((4 - 100) / 10000) * nfes + 100)
    EXPECT_EQ(lpsr_planned_size(100, 4, 10000, 100), 99);   // 99.04
    EXPECT_EQ(lpsr_planned_size(100, 4, 10000, 200), 98);   // 98.08
    EXPECT_EQ(lpsr_planned_size(100, 4, 10000, 298), 97);   // 97.139
    EXPECT_EQ(lpsr_planned_size(100, 4, 10000, 5000), 52);  // 52
    EXPECT_EQ(lpsr_planned_size(100, 4, 10000, 10000), 4);
    EXPECT_EQ(lpsr_planned_size(100, 4, 10000, 5052), 52);  // 51.5008 -> 52 (half away from zero at .5)
    EXPECT_EQ(lpsr_planned_size(100, 4, 10000, 5053), 51);  // 51.4912
    // Next size: unchanged unless above the plan, never below N_min.
    EXPECT_EQ(lpsr_next_size(100, 100, 4, 10000, 200), 98);
    EXPECT_EQ(lpsr_next_size(98, 100, 4, 10000, 298), 97);
    EXPECT_EQ(lpsr_next_size(52, 100, 4, 10000, 5000), 52);
    EXPECT_EQ(lpsr_next_size(6, 100, 4, 10000, 10000 + 50), 4);  // plan < N_min
}

TEST(ShadeSchedule, SizeTraceAndGenerationCountOfTheSpec) {
    // L §8 check 3: 100, 98, 97, 96, 95, ..., 4 at the end; 333 generations.
    const auto s = lpsr_generation_sizes(100, 4, 10000);
    ASSERT_EQ(s.size(), 333u);
    EXPECT_EQ(s[0], 100);
    EXPECT_EQ(s[1], 98);
    EXPECT_EQ(s[2], 97);
    EXPECT_EQ(s[3], 96);
    EXPECT_EQ(s[4], 95);
    EXPECT_EQ(s.back(), 4);
    EXPECT_TRUE(std::is_sorted(s.rbegin(), s.rend()));
    EXPECT_EQ(100 + std::accumulate(s.begin(), s.end() - 1, 0LL) < 10000, true);
    EXPECT_GE(100 + std::accumulate(s.begin(), s.end(), 0LL), 10000);  // the last one is truncated
    EXPECT_EQ(lpsr_generation_count(100, 4, 10000), 333);
    EXPECT_EQ(lpsr_generation_count(180, 4, 10000), 214);  // L §3
    // E §3 / §8 check 2: the reference's hard-coded G_max are this schedule
    // for N_init = 18 D, max_fes = 10000 D.
    EXPECT_EQ(lpsr_generation_count(180, 4, 100000), 2163);
    EXPECT_EQ(lpsr_generation_count(540, 4, 300000), 2745);
    EXPECT_EQ(lpsr_generation_count(900, 4, 500000), 3022);
    EXPECT_EQ(lpsr_generation_count(1800, 4, 1000000), 3401);
    EXPECT_EQ(lpsr_generation_count(100, 4, 50), 0);
}

TEST(Lshade, RunFollowsTheScheduleGenerationByGeneration) {
    mh::test::BatchRecordingSphere p(10);
    GenerationTrace trace;
    const auto r = mh::test::run_shade<mh::Lshade>("LSHADE", {}, p, 10000, 100, 7, &trace);
    EXPECT_EQ(r.used, 10000);
    const auto s = lpsr_generation_sizes(100, 4, 10000);
    ASSERT_EQ(p.batches.size(), s.size() + 1);  // the initial batch, then one per generation
    EXPECT_EQ(p.batches[0], 100);
    for (std::size_t g = 0; g < s.size(); ++g) EXPECT_EQ(p.batches[g + 1], s[g]) << "generation " << g + 1;
    // The trace has every completed (non-truncated) generation.
    ASSERT_EQ(trace.size(), s.size() - 1 + (100 + std::accumulate(s.begin(), s.end(), 0LL) == 10000 ? 1 : 0));
    for (const auto& g : trace) {
        EXPECT_EQ(g.size, s[static_cast<std::size_t>(g.generation - 1)]);
        // L §3: p_num = max(2, round(0.11 N_g)); A_max = round(2.6 N_init) at
        // the start, floor(2.6 N_g) after a reduction; |A| <= A_max.
        EXPECT_EQ(g.p_num, std::max(2, static_cast<int>(std::lround(0.11 * g.size))));
        EXPECT_EQ(g.archive_capacity, g.generation == 1 ? 260 : static_cast<int>(2.6 * g.size));
        EXPECT_LE(g.archive_size, g.archive_capacity);
        EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
        EXPECT_EQ(g.archive_capacity_end, g.size_end == g.size ? g.archive_capacity : static_cast<int>(2.6 * g.size_end));
        // L §8 check 4: memories stay in range.
        for (double f : g.mf) EXPECT_TRUE(f > 0 && f <= 1) << f;
        for (double c : g.mcr) EXPECT_TRUE((c >= 0 && c <= 1) || c == kTerminal) << c;
        for (double f : g.f) EXPECT_TRUE(f > 0 && f <= 1);
        for (double c : g.cr) EXPECT_TRUE(c >= 0 && c <= 1);
    }
    EXPECT_EQ(trace.front().archive_size, 0);
    EXPECT_GT(trace[10].archive_size, 0);
}

TEST(Lshade, BudgetBelowThePopulationIsAShortRun) {
    mh::test::BatchRecordingSphere p(5);
    const auto r = mh::test::run_shade<mh::Lshade>("LSHADE", {}, p, 40, 100, 1);
    EXPECT_EQ(r.used, 40);
    ASSERT_EQ(p.batches.size(), 1u);  // only the (truncated) initial batch
    // The original default N_init = round(18 D), whatever the caller passes.
    mh::test::BatchRecordingSphere q(3);
    mh::test::run_shade<mh::Lshade>("LSHADE", {{"init_population", "18D"}}, q, 500, 100, 1);
    EXPECT_EQ(q.batches[0], 54);
}

// ---------------------------------------------------------------------------
// Removal of the worst (tie rules)

TEST(ShadeSchedule, RemoveWorstTieRules) {
    // Rows are (i, i) so the survivors can be identified.
    auto make = [] {
        std::vector<double> x;
        for (int i = 0; i < 6; ++i) x.insert(x.end(), {double(i), double(i)});
        return x;
    };
    const std::vector<double> f0{3, 9, 1, 9, 2, 9};
    {
        auto x = make();
        auto f = f0;
        EXPECT_EQ(remove_worst(x, f, 6, 2, 2, WorstTie::LowestIndex), 4);  // removes 1, then 3
        EXPECT_EQ(std::vector<double>(f.begin(), f.begin() + 4), (std::vector<double>{3, 1, 2, 9}));
        EXPECT_EQ(std::vector<double>(x.begin(), x.begin() + 8), (std::vector<double>{0, 0, 2, 2, 4, 4, 5, 5}));
    }
    {
        auto x = make();
        auto f = f0;
        EXPECT_EQ(remove_worst(x, f, 6, 2, 2, WorstTie::HighestIndex), 4);  // removes 5, then 3
        EXPECT_EQ(std::vector<double>(x.begin(), x.begin() + 8), (std::vector<double>{0, 0, 1, 1, 2, 2, 4, 4}));
    }
    {
        auto x = make();
        std::vector<double> f{3, NAN, 1, 9, 2, 0};
        EXPECT_EQ(remove_worst(x, f, 6, 2, 1, WorstTie::LowestIndex), 5);  // NaN is the worst
        EXPECT_EQ(x[2], 2);
    }
}

TEST(ShadeSchedule, SortByFitnessIsStableWithNaNLast) {
    const std::vector<double> f{2, NAN, 1, 2, -1, 1};
    std::vector<int> o(6);
    sort_by_fitness(f, o);
    EXPECT_EQ(o, (std::vector<int>{4, 2, 5, 0, 3, 1}));
    EXPECT_EQ(pbest_count(0.11, 100), 11);
    EXPECT_EQ(pbest_count(0.11, 180), 20);
    EXPECT_EQ(pbest_count(0.11, 13), 2);  // round(1.43) = 1 -> 2
    EXPECT_EQ(pbest_count(0.11, 4), 2);
}

// ---------------------------------------------------------------------------
// Memories (L §6.4; E/S §6.4)

TEST(ShadeMemory, WeightedLehmerMeanByHand) {
    // w = (1, 2, 1) / 4; sum w F^2 = 0.0625 + 0.32 + 0.01 = 0.3925,
    // sum w F = 0.125 + 0.4 + 0.05 = 0.575; 0.3925 / 0.575 = 0.68260869565...
    const std::vector<double> f{0.5, 0.8, 0.2}, delta{1, 2, 1};
    EXPECT_NEAR(weighted_lehmer_mean(f, delta), 0.3925 / 0.575, 1e-15);
    // Scaling the improvements does not change the weights.
    EXPECT_NEAR(weighted_lehmer_mean(f, std::vector<double>{1e-3, 2e-3, 1e-3}), 0.3925 / 0.575, 1e-15);
    // Not the arithmetic mean (0.575) nor the unweighted Lehmer mean (0.93/1.5 = 0.62).
    EXPECT_GT(std::fabs(weighted_lehmer_mean(f, delta) - 0.575), 0.1);
    // A single success: its own value.
    EXPECT_DOUBLE_EQ(weighted_lehmer_mean(std::vector<double>{0.3}, std::vector<double>{5}), 0.3);
    // Unusable weights (an improvement from +inf): equal weights.
    const double inf = INFINITY;
    EXPECT_NEAR(weighted_lehmer_mean(f, std::vector<double>{inf, 1, 1}), (0.25 + 0.64 + 0.04) / 1.5, 1e-15);
}

TEST(ShadeMemory, TerminalValueRules) {
    const std::vector<double> zero{0, 0}, some{0, 0.6}, delta{1, 3};
    // Reset (LSHADE C++): all CR zero -> ⊥; a ⊥ slot is overwritten normally.
    EXPECT_EQ(updated_slot_with_terminal(0.5, zero, delta, TerminalRule::Reset), kTerminal);
    EXPECT_NEAR(updated_slot_with_terminal(kTerminal, some, delta, TerminalRule::Reset), 0.6, 1e-15);
    // sum w CR^2 / sum w CR = (0.75 * 0.36) / (0.75 * 0.6) = 0.6
    EXPECT_NEAR(updated_slot_with_terminal(0.5, some, delta, TerminalRule::Reset), 0.6, 1e-15);
    // Sticky (cnEpSin, SPACMA, L-SHADE paper): ⊥ stays ⊥.
    EXPECT_EQ(updated_slot_with_terminal(0.5, zero, delta, TerminalRule::Sticky), kTerminal);
    EXPECT_EQ(updated_slot_with_terminal(kTerminal, some, delta, TerminalRule::Sticky), kTerminal);
    EXPECT_NEAR(updated_slot_with_terminal(0.5, some, delta, TerminalRule::Sticky), 0.6, 1e-15);
}

TEST(ShadeMemory, UpdateWritesSlotKAndAdvancesOnlyWithSuccesses) {
    SuccessMemory m(3, 0.5, 0.5, TerminalRule::Reset);
    // No success: nothing changes, k stays.
    EXPECT_EQ(m.update({}, {}, {}), -1);
    EXPECT_EQ(m.position(), 0);
    EXPECT_EQ(m.mf(), (std::vector<double>{0.5, 0.5, 0.5}));
    // Successes F = (0.9, 0.3), CR = (0.2, 0.4), Δ = (1, 1):
    // M_F = (0.81 + 0.09)/(0.9 + 0.3) = 0.75, M_CR = (0.04 + 0.16)/(0.2 + 0.4) = 1/3.
    const std::vector<double> f{0.9, 0.3}, cr{0.2, 0.4}, d{2, 2};
    EXPECT_EQ(m.update(f, cr, d), 0);
    EXPECT_NEAR(m.mf(0), 0.75, 1e-15);
    EXPECT_NEAR(m.mcr(0), 1.0 / 3.0, 1e-15);
    EXPECT_EQ(m.position(), 1);
    // All CR zero: M_CR[1] = ⊥; then slot 2, then back to slot 0.
    EXPECT_EQ(m.update(f, std::vector<double>{0, 0}, d), 1);
    EXPECT_EQ(m.mcr(1), kTerminal);
    EXPECT_EQ(m.update(f, cr, d), 2);
    EXPECT_EQ(m.update(std::vector<double>{0.4}, std::vector<double>{0.7}, std::vector<double>{1}), 0);
    EXPECT_NEAR(m.mf(0), 0.4, 1e-15);
    EXPECT_NEAR(m.mcr(0), 0.7, 1e-15);
    // Non-sticky: the ⊥ slot 1 is overwritten at its next turn.
    EXPECT_EQ(m.update(f, cr, d), 1);
    EXPECT_NEAR(m.mcr(1), 1.0 / 3.0, 1e-15);
    // A ⊥ slot gives CR = 0 without a draw.
    SuccessMemory s(1, 0.5, kTerminal, TerminalRule::Sticky);
    Rng rng(3), copy(3);
    EXPECT_EQ(sample_cr(rng, s.mcr(0)), 0.0);
    EXPECT_EQ(rng.state(), copy.state());
}

TEST(ShadeSampling, ScaleFactorAndCrossoverRate) {
    Rng rng(12);
    int ones = 0, crs0 = 0;
    for (int k = 0; k < 20000; ++k) {
        const double f = sample_cauchy_unit(rng, 0.9);
        ASSERT_TRUE(f > 0 && f <= 1);
        ones += f == 1.0;
        const double c = sample_cr(rng, 0.05);
        ASSERT_TRUE(c >= 0 && c <= 1);
        crs0 += c == 0.0;
    }
    // P(Cauchy(0.9, 0.1) > 1) = 1/2 - atan(1)/pi = 0.25, truncated to 1 (not re-drawn);
    // re-drawing <= 0 (P = 1/2 - atan(9)/pi = 0.0352) lifts it to 0.25 / 0.9648 = 0.2591.
    EXPECT_NEAR(ones / 20000.0, 0.2591, 0.01);
    // P(N(0.05, 0.1) < 0) = Phi(-0.5) = 0.3085, clipped to 0.
    EXPECT_NEAR(crs0 / 20000.0, 0.3085, 0.01);
}

TEST(ShadeDonors, IndicesRespectTheExclusions) {
    Rng rng(5);
    const std::vector<int> order{3, 1, 0, 2, 4};
    std::set<int> seen_r2, seen_p;
    for (int k = 0; k < 5000; ++k) {
        const int i = k % 5;
        const auto d = draw_donors(rng, i, 5, 2, order, 2);
        ASSERT_NE(d.r1, i);
        ASSERT_NE(d.r2, i);
        ASSERT_NE(d.r2, d.r1);
        ASSERT_TRUE(d.r1 >= 0 && d.r1 < 5);
        ASSERT_TRUE(d.r2 >= 0 && d.r2 < 7);
        ASSERT_TRUE(d.pbest == 3 || d.pbest == 1);
        seen_r2.insert(d.r2);
        seen_p.insert(d.pbest);
    }
    EXPECT_EQ(seen_r2.size(), 7u);  // archive members 5 and 6 are used
    EXPECT_EQ(seen_p.size(), 2u);
    // current-to-pbest/1 and the midpoint repair with the parent.
    std::vector<double> x{0, 0}, xp{1, 2}, x1{3, -4}, x2{1, 1}, v(2);
    mh::shade::current_to_pbest(x, xp, x1, x2, 0.5, v);
    EXPECT_DOUBLE_EQ(v[0], 0.5 * 1 + 0.5 * 2);
    EXPECT_DOUBLE_EQ(v[1], 0.5 * 2 + 0.5 * -5);
    std::vector<double> lb{-1, -1}, ub{1, 1}, u{3, -7}, parent{0.5, -0.2};
    EXPECT_TRUE(repair_midpoint(u, parent, lb, ub));
    EXPECT_DOUBLE_EQ(u[0], 0.75);
    EXPECT_DOUBLE_EQ(u[1], -0.6);
}

// ---------------------------------------------------------------------------
// Archive (L §6.3 and the JADE rule of E/S §6.3)

TEST(ShadeArchive, LshadeRuleAppendThenRandomOverwriteThenTruncate) {
    Rng rng(9);
    Archive a(2, 4);
    a.shrink_truncate(4);
    for (int i = 0; i < 4; ++i) a.insert_lshade(rng, std::vector<double>{double(i), 0});
    EXPECT_EQ(a.size(), 4);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(a.row(i)[0], i);  // appended in order, no draw
    a.insert_lshade(rng, std::vector<double>{10, 0});        // full: one random slot overwritten
    EXPECT_EQ(a.size(), 4);
    int tens = 0;
    for (int i = 0; i < 4; ++i) tens += a.row(i)[0] == 10;
    EXPECT_EQ(tens, 1);
    // Shrink after a reduction: the first A_max slots are kept.
    std::vector<double> before{a.row(0)[0], a.row(1)[0]};
    a.shrink_truncate(2);
    EXPECT_EQ(a.size(), 2);
    EXPECT_EQ(a.row(0)[0], before[0]);
    EXPECT_EQ(a.row(1)[0], before[1]);
    // A_max <= 1: no insertion at all (reference).
    Archive b(2, 1);
    b.shrink_truncate(1);
    b.insert_lshade(rng, std::vector<double>{1, 1});
    EXPECT_EQ(b.size(), 0);
}

TEST(ShadeArchive, JadeRuleDropsDuplicatesAndKeepsAUniformSubset) {
    Archive a(2, 10);
    a.append_unique(std::vector<double>{1, 2});
    a.append_unique(std::vector<double>{1, 3});
    a.append_unique(std::vector<double>{1, 2});  // duplicate
    EXPECT_EQ(a.size(), 2);
    // Random subset: every row equally likely to survive (3 of 6 -> 1/2).
    Rng rng(77);
    std::vector<int> kept(6, 0);
    for (int t = 0; t < 6000; ++t) {
        Archive b(1, 6);
        for (int i = 0; i < 6; ++i) b.append_unique(std::vector<double>{double(i)});
        b.shrink_random(rng, 3);
        ASSERT_EQ(b.size(), 3);
        std::set<double> rows;
        for (int i = 0; i < 3; ++i) rows.insert(b.row(i)[0]);
        ASSERT_EQ(rows.size(), 3u);  // a subset, no row twice
        for (double r : rows) ++kept[static_cast<std::size_t>(r)];
    }
    for (int k : kept) EXPECT_NEAR(k / 6000.0, 0.5, 0.03);
    // No shrink needed: no draw, order kept.
    Archive c(1, 4);
    c.append_unique(std::vector<double>{5});
    Rng r1(1), r2(1);
    c.shrink_random(r1, 3);
    EXPECT_EQ(r1.state(), r2.state());
    EXPECT_EQ(c.capacity(), 3);
}

// ---------------------------------------------------------------------------
// Sanity numbers (L §8 check 1): 10-D sphere on [-100, 100]^10, max_fes =
// 10,000, N_init = 100. The spec reports for the reference over 30 seeds a
// median best of 1.3e-13 (worst 2e-12); with archive_stores_parent = true a
// median of 3e-12 (worst 3e-10). Required: < 1e-9 in every seed, the median
// within a factor ~30 of the reference's.

double sphere_median(const std::map<std::string, std::string>& overrides, int n, int seeds, double& worst) {
    mh::test::ShiftedSphere p(10);
    std::vector<double> best;
    for (int s = 1; s <= seeds; ++s)
        best.push_back(mh::test::run_shade<mh::Lshade>("LSHADE", overrides, p, 10000, n, 1000 + s).best);
    worst = *std::max_element(best.begin(), best.end());
    return mh::test::median(best);
}

TEST(LshadeSanity, ShiftedSphere10D) {
    double worst = 0;
    const double med = sphere_median({}, 100, 30, worst);
    std::printf("LSHADE sphere 10-D N=100: median %.3g worst %.3g (spec 1.3e-13 / 2e-12)\n", med, worst);
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(med, 1.3e-13 * 30);
    EXPECT_GT(med, 1.3e-13 / 30);

    double worst_p = 0;
    const double med_p = sphere_median({{"archive_stores_parent", "true"}}, 100, 30, worst_p);
    std::printf("LSHADE sphere 10-D N=100 archive_stores_parent: median %.3g worst %.3g (spec 3e-12 / 3e-10)\n",
                med_p, worst_p);
    EXPECT_LT(worst_p, 1e-9);
    EXPECT_LT(med_p, 3e-12 * 30);
    EXPECT_GT(med_p, 3e-12 / 30);
    EXPECT_LT(med, med_p);  // L §7 D1: the reference variant converges faster

    double worst_180 = 0;
    const double med_180 = sphere_median({{"init_population", "18D"}}, 100, 15, worst_180);
    std::printf("LSHADE sphere 10-D N_init=180: median %.3g worst %.3g (spec 2e-8 / 2e-6)\n", med_180, worst_180);
    EXPECT_LT(med_180, 2e-8 * 30);
    EXPECT_GT(med_180, 2e-8 / 30);
}

}  // namespace

namespace {

// Every section-7 alternative runs, spends the budget exactly, stays in the box
// and keeps the memory and archive invariants.
TEST(Lshade, EveryAlternativeReadingRuns) {
    const std::vector<std::map<std::string, std::string>> variants{
        {{"archive_stores_parent", "true"}}, {{"archive_shrink", "random"}}, {{"terminal_rule", "sticky"}},
        {{"archive_rounding", "paper"}},     {{"pbest_min2_at_start", "false"}}};
    for (const auto& v : variants) {
        mh::test::ShiftedSphere p(10);
        GenerationTrace trace;
        const auto r = mh::test::run_shade<mh::Lshade>("LSHADE", v, p, 5000, 60, 3, &trace);
        EXPECT_EQ(r.used, 5000) << v.begin()->first;
        EXPECT_EQ(r.outside, 0);
        EXPECT_LT(r.best, 1.0) << v.begin()->first;
        for (const auto& g : trace) {
            EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
            for (double c : g.mcr) EXPECT_TRUE((c >= 0 && c <= 1) || c == kTerminal);
            if (v.begin()->first == "archive_rounding" && g.size_end != g.size) {
                EXPECT_EQ(g.archive_capacity_end, static_cast<int>(std::lround(2.6 * g.size_end)));
            }
        }
    }
    // D5: round(0.11 * 13) = 1 without the lower bound 2.
    mh::test::ShiftedSphere p(3);
    GenerationTrace t;
    mh::test::run_shade<mh::Lshade>("LSHADE", {{"pbest_min2_at_start", "false"}}, p, 500, 13, 3, &t);
    EXPECT_EQ(t.front().p_num, 1);
    GenerationTrace t2;
    mh::test::run_shade<mh::Lshade>("LSHADE", {}, p, 500, 13, 3, &t2);
    EXPECT_EQ(t2.front().p_num, 2);
}

}  // namespace
