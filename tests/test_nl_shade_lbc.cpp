// NL-SHADE-LBC (../shared/specs/algorithms/NL-SHADE-LBC.md, cited "B") and
// the NL-SHADE pieces it shares with NL-SHADE-RSP-MID
// (optimizers/nl_shade_common.hpp): the sanity checks of B §8.3 (schedule,
// p-best pool, exponents, memory by hand, rank weights, evaluations per
// generation, sphere numbers), the archive rule, the section-7 alternatives
// and a replay of the first generation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <vector>

#include "optimizers/box.hpp"
#include "optimizers/nl_shade_lbc.hpp"
#include "tests/support/nl_shade_testing.hpp"
#include "tests/support/shade_testing.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using namespace mh::nlshade;
using mh::Rng;
using mh::test::Sphere90;
using mh::test::run_nl;

// ---------------------------------------------------------------------------
// B §3 and §8.3 check 1: the non-linear size schedule

TEST(NlShadeSchedule, SizeFormula) {
    EXPECT_EQ(nl_size(230, 4, 200000, 100000), 70);  // the linear rule would give 117
    EXPECT_EQ(nl_size(230, 4, 200000, 460), 229);
    EXPECT_EQ(nl_size(230, 4, 200000, 0), 230);
    EXPECT_EQ(nl_size(230, 4, 200000, 200000), 4);
    EXPECT_EQ(nl_size(230, 4, 200000, 250000), 4);  // clipped
    // M §3: N_init = 50 and 100 at t = 0.1, 0.25, 0.5, 0.75, 0.9.
    const long long m = 1000000;
    const int at50[] = {44, 34, 17, 7, 4}, at100[] = {88, 66, 32, 11, 5};
    const long long ts[] = {100000, 250000, 500000, 750000, 900000};
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(nl_size(50, 4, m, ts[k]), at50[k]) << ts[k];
        EXPECT_EQ(nl_size(100, 4, m, ts[k]), at100[k]) << ts[k];
    }
}

TEST(NlShadeSchedule, CompetitionScheduleOfTheSpec) {
    const auto s = nl_generation_sizes(230, 4, 200000);
    EXPECT_EQ(s.size(), 9219u);
    // nfes at the start of every generation, and the size of the generation.
    long long nfes = 230;
    std::map<int, long long> first_at;  // size -> nfes before its first generation
    for (std::size_t g = 0; g < s.size(); ++g) {
        if (g > 0) {
            EXPECT_LE(s[g - 1] - s[g], 1) << "more than one removal in generation " << g + 1;
        }
        if (!first_at.count(s[g])) first_at[s[g]] = nfes;
        if (g + 1 < s.size()) nfes += s[g];
    }
    EXPECT_EQ(s[1], 229);                           // after generation 1 (nfes 460)
    EXPECT_NEAR(first_at.at(202), 19500, 300);      // 202 from nfes ~ 19,500
    EXPECT_NEAR(first_at.at(150), 49900, 300);
    EXPECT_NEAR(first_at.at(70), 99800, 300);
    EXPECT_NEAR(first_at.at(20), 148800, 300);
    EXPECT_NEAR(first_at.at(6), 179500, 300);
    EXPECT_NEAR(first_at.at(4), 190700, 300);
    EXPECT_EQ(nfes, 199997);  // the last generation starts at 199,997 with N = 4 (cut after 3 trials)
    EXPECT_EQ(s.back(), 4);

    const auto s20 = nl_generation_sizes(460, 4, 1000000);
    EXPECT_EQ(s20.size(), 33491u);
    EXPECT_EQ(nl_size(460, 4, 1000000, 500000), 138);
    for (std::size_t g = 1; g < s20.size(); ++g) ASSERT_LE(s20[g - 1] - s20[g], 1);

    const auto small = nl_generation_sizes(230, 4, 10000);
    EXPECT_EQ(small.size(), 458u);
    EXPECT_EQ(small[0] - small[1], 12);  // 12 removals after generation 1
}

TEST(NlShadeSchedule, PbestPool) {
    EXPECT_EQ(pbest_pool(230, 0.2, 0.1, 200000, 230), 46);
    EXPECT_EQ(pbest_pool(70, 0.2, 0.1, 200000, 100000), 17);  // 17.5 truncated
    EXPECT_EQ(pbest_pool(20, 0.2, 0.1, 200000, 150000), 5);   // 5.5 truncated
    EXPECT_EQ(pbest_pool(460, 0.2, 0.1, 1000000, 460), 92);
    // Along the schedule: 3 for N = 11..14, 2 for N <= 10.
    const auto s = nl_generation_sizes(230, 4, 200000);
    long long nfes = 230;
    for (int n : s) {
        const int p = pbest_pool(n, 0.2, 0.1, 200000, nfes);
        if (n >= 11 && n <= 14) {
            EXPECT_EQ(p, 3) << n;
        }
        if (n <= 10) {
            EXPECT_EQ(p, 2) << n;
        }
        nfes += n;
    }
    // M §3: 0.2 + 0.2 t.
    EXPECT_EQ(pbest_pool(50, 0.2, 0.2, 200000, 0), 10);
    EXPECT_EQ(pbest_pool(50, 0.2, 0.2, 200000, 100000), 15);
    EXPECT_EQ(pbest_pool(4, 0.2, 0.2, 200000, 199000), 2);
}

// B §8.3 check 3
TEST(NlShadeLbcMemory, ExponentSchedule) {
    using mh::NlShadeLbc;
    const long long m = 200000;
    const double t[] = {0, 0.25, 0.5, 1}, pf[] = {3.5, 3.0, 2.5, 1.5}, pcr[] = {1.0, 1.125, 1.25, 1.5};
    for (int k = 0; k < 4; ++k) {
        const auto nfes = static_cast<long long>(t[k] * m);
        EXPECT_DOUBLE_EQ(NlShadeLbc::exponent(3.5, 1.5, nfes, m, false), pf[k]);
        EXPECT_DOUBLE_EQ(NlShadeLbc::exponent(1.0, 1.5, nfes, m, false), pcr[k]);
    }
    // D7 (paper eq. 13): p_F only 3.5 / 2.5 / 1.5, p_CR almost always 1.5.
    EXPECT_DOUBLE_EQ(NlShadeLbc::exponent(3.5, 1.5, 0, m, true), 3.5);
    EXPECT_DOUBLE_EQ(NlShadeLbc::exponent(3.5, 1.5, 100000, m, true), 2.5);  // round(1.0)
    EXPECT_DOUBLE_EQ(NlShadeLbc::exponent(3.5, 1.5, 120000, m, true), 2.5);  // round(0.8)
    EXPECT_DOUBLE_EQ(NlShadeLbc::exponent(3.5, 1.5, 160000, m, true), 1.5);  // round(0.4)
    EXPECT_DOUBLE_EQ(NlShadeLbc::exponent(1.0, 1.5, 100000, m, true), 1.5);  // round(-0.25) = 0
}

// B §8.3 check 4: the memory update by hand.
TEST(NlShadeLbcMemory, UpdateByHand) {
    const long long m = 200000, nfes = 50000;  // t = 0.25 after the generation
    const MeanRule f_rule{mh::NlShadeLbc::exponent(3.5, 1.5, nfes, m, false), 1.5, 1e-6, 0.5, 0.5};
    const MeanRule cr_rule{mh::NlShadeLbc::exponent(1.0, 1.5, nfes, m, false), 1.5, 1e-6, 0.5, 0.5};
    const std::vector<double> sf{0.5, 0.8}, scr{0.9, 0.6}, delta{1, 3};
    EXPECT_NEAR(mh::shade::generalized_lehmer_mean(sf, delta, 3.0, 1.5, 1e-6, 0.5), 0.664353, 1e-6);
    EXPECT_NEAR(mh::shade::generalized_lehmer_mean(scr, delta, 1.125, 1.5, 1e-6, 0.5), 0.551356, 1e-6);
    Memory mem(4, 0.5, 0.9);
    EXPECT_EQ(mem.update(sf, scr, delta, f_rule, cr_rule, true, 0.5), 0);
    EXPECT_NEAR(mem.mf(0), 0.582176, 1e-6);
    EXPECT_NEAR(mem.mcr(0), 0.725678, 1e-6);
    EXPECT_EQ(mem.position(), 1);
    // A successful CR of 0: 0^(1.125 - 1.5) = +inf in the denominator, L = 0.
    Memory z(4, 0.5, 0.9);
    z.update(sf, std::vector<double>{0, 0.6}, delta, f_rule, cr_rule, true, 0.5);
    EXPECT_DOUBLE_EQ(z.mcr(0), 0.45);
    // All S equal to 0.5: 0.5^1.5 for any p.
    for (double p : {1.0, 1.7, 3.5})
        EXPECT_NEAR(mh::shade::generalized_lehmer_mean(std::vector<double>{0.5, 0.5}, delta, p, 1.5, 1e-6, 0.5),
                    0.353553, 1e-6);
    // No success: slot k set to 0.5, k stays (D6); with the option off, nothing changes.
    EXPECT_EQ(mem.update({}, {}, {}, f_rule, cr_rule, true, 0.5), 1);
    EXPECT_EQ(mem.mf(1), 0.5);
    EXPECT_EQ(mem.mcr(1), 0.5);
    EXPECT_EQ(mem.position(), 1);
    Memory keep(2, 0.3, 0.9);
    EXPECT_EQ(keep.update({}, {}, {}, f_rule, cr_rule, false, 0.5), -1);
    EXPECT_EQ(keep.mcr(0), 0.9);
    // M §8.3 check 6: the plain weighted Lehmer mean (p = 2, m = 1, no smoothing).
    const MeanRule plain{2, 1, 1e-6, 0.5, 0};
    Memory mid(3, 0.2, 0.2);
    mid.update(sf, std::vector<double>{0.1, 0.9}, delta, plain, plain, true, 0.5);
    EXPECT_NEAR(mid.mf(0), 0.748276, 1e-6);
    EXPECT_NEAR(mid.mcr(0), 0.871429, 1e-6);
    mid.update(sf, std::vector<double>{0, 0}, delta, plain, plain, true, 0.5);
    EXPECT_EQ(mid.mcr(1), 0.5);  // all successful CR = 0: the fallback
}

// B §8.3 check 5 (and M §3)
TEST(NlShadeRank, WeightsAndDraws) {
    RankWeights w(50);
    w.set(4, 1);
    const double k1[] = {0.3499, 0.2725, 0.2122, 0.1653};
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(w.probability(r), k1[r], 1e-4);
    w.set(4, 4);
    const double k4[] = {0.6439, 0.2369, 0.0871, 0.0321};
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(w.probability(r), k4[r], 1e-4);
    Rng rng(5);
    std::vector<int> hits(4, 0);
    for (int k = 0; k < 40000; ++k) ++hits[static_cast<std::size_t>(w.draw(rng))];
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(hits[static_cast<std::size_t>(r)] / 40000.0, k4[r], 0.01);
    w.set(50, 1);
    EXPECT_NEAR(w.probability(0), 0.031325, 1e-6);
    EXPECT_NEAR(w.probability(49), 0.011757, 1e-6);
}

TEST(NlShadeRank, CrDealtByRank) {
    const std::vector<double> raw{0.9, 0.1, 0.5, 0.3};
    const std::vector<int> order{2, 0, 3, 1};  // slot 2 is the best
    std::vector<double> sorted(4), cr(4);
    deal_sorted_cr(raw, order, sorted, cr);
    EXPECT_EQ(cr, (std::vector<double>{0.3, 0.9, 0.1, 0.5}));
}

TEST(NlShadeDonors, BoundedRedrawsAndArchiveShare) {
    RankWeights w(6);
    w.set(6, 4);
    const std::vector<int> order{5, 4, 3, 2, 1, 0};
    Rng rng(17);
    int arch = 0, r1_is_i = 0;
    const DonorRule code{25, 24, false}, strict{25, 24, true};
    for (int k = 0; k < 20000; ++k) {
        const int i = k % 6;
        const auto d = draw_donors(rng, i, 6, order, 2, w, 3, 0.5, code);
        ASSERT_TRUE(d.pbest == 5 || d.pbest == 4);
        arch += d.from_archive;
        r1_is_i += d.r1 == i;
        if (!d.from_archive) {
            ASSERT_LT(d.r2, 6);
        }
        else ASSERT_LT(d.r2, 3);
        const auto s = draw_donors(rng, i, 6, order, 2, w, 0, 0.5, strict);
        ASSERT_NE(s.pbest, i);
        ASSERT_NE(s.r1, i);
        ASSERT_NE(s.r1, s.pbest);
        ASSERT_FALSE(s.from_archive);  // an empty archive is never used
        ASSERT_TRUE(s.r2 != i && s.r2 != s.pbest && s.r2 != s.r1);
    }
    EXPECT_NEAR(arch / 20000.0, 0.5, 0.015);
    // r1 = i is allowed (D8): r1 is uniform over the 5 slots other than pbest (never i here).
    EXPECT_NEAR(r1_is_i / 20000.0, 1.0 / 5, 0.015);
}

// B §6.3: the fitness-aware archive.
TEST(NlShadeLbcArchive, PrefersToOverwriteAWorseMember) {
    mh::shade::Archive a(1, 4);
    a.shrink_truncate(4);
    Rng rng(3);
    for (int i = 0; i < 4; ++i) a.insert_fitness_aware(rng, std::vector<double>{double(i)}, 10.0 + i);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(a.fitness(i), 10.0 + i);  // appended in order
    // A parent with f = 12.5 into the full archive (10, 11, 12, 13): probes
    // stop at slot 3, the only member not better than the parent; after the
    // first draw and A_max = 4 re-draws without it, the last probe is
    // overwritten anyway.
    int third = 0;
    for (int t = 0; t < 2000; ++t) {
        mh::shade::Archive b(1, 4);
        b.shrink_truncate(4);
        for (int i = 0; i < 4; ++i) b.insert_fitness_aware(rng, std::vector<double>{double(i)}, 10.0 + i);
        b.insert_fitness_aware(rng, std::vector<double>{9}, 12.5);
        third += b.row(3)[0] == 9;
    }
    // P(slot 3 among 1 + 4 uniform draws) = 1 - (3/4)^5 = 0.763.
    EXPECT_NEAR(third / 2000.0, 1 - std::pow(0.75, 5), 0.03);
    // A parent better than everything: the first probe is overwritten.
    a.insert_fitness_aware(rng, std::vector<double>{-1}, 0.0);
    int found = 0;
    for (int i = 0; i < 4; ++i) found += a.row(i)[0] == -1;
    EXPECT_EQ(found, 1);
}

// B §6.5 / M §6.7 check 12: the code's stale-scan removal.
TEST(NlShadeRemoval, StaleScanExamples) {
    auto rows = [](const std::vector<double>& f) {
        std::vector<double> x(f);
        return x;
    };
    {
        std::vector<double> f{1, 8, 3, 4, 9}, x = rows(f);
        EXPECT_EQ(mh::shade::remove_worst_stale_scan(x, f, 5, 1, 2), 3);
        EXPECT_EQ(std::vector<double>(f.begin(), f.begin() + 3), (std::vector<double>{1, 8, 3}));
        std::vector<double> g{1, 8, 3, 4, 9}, y = rows(g);
        mh::shade::remove_worst(y, g, 5, 1, 2, mh::shade::WorstTie::LowestIndex);
        EXPECT_EQ(std::vector<double>(g.begin(), g.begin() + 3), (std::vector<double>{1, 3, 4}));
    }
    {
        std::vector<double> f{9, 1, 8, 3, 4}, x = rows(f);
        mh::shade::remove_worst_stale_scan(x, f, 5, 1, 2);
        EXPECT_EQ(std::vector<double>(x.begin(), x.begin() + 3), (std::vector<double>{1, 3, 4}));
    }
}

// ---------------------------------------------------------------------------
// Runs

// B §8.3 check 6: N_g evaluations per generation, resampling free, every
// point in the box, about half of the r2 from the archive, the trace follows
// the schedule, the p-best pool and the archive capacity.
TEST(NlShadeLbcRun, EvaluationsPerGenerationFollowTheSchedule) {
    mh::test::BatchRecordingSphere p(10, false);
    GenerationTrace trace;
    auto opt = mh::Registry::instance().create("NL-SHADE-LBC");
    dynamic_cast<mh::NlShadeLbc&>(*opt).set_trace(&trace);
    mh::EvalContext ctx(p, 4, {.max_fes = 10000, .population = 230});
    mh::run_optimizer(*opt, ctx);
    EXPECT_EQ(ctx.used(), 10000);
    const auto s = nl_generation_sizes(230, 4, 10000);
    ASSERT_EQ(p.batches.size(), s.size() + 1);
    EXPECT_EQ(p.batches[0], 230);
    for (std::size_t g = 0; g < s.size(); ++g) ASSERT_EQ(p.batches[g + 1], s[g]) << g;
    long long arch = 0, pop = 0, extra = 0;
    for (const auto& g : trace) {
        EXPECT_EQ(g.nfes_after - g.nfes_before, g.size);
        EXPECT_EQ(g.p_num, pbest_pool(g.size, 0.2, 0.1, 10000, g.nfes_before));
        EXPECT_EQ(g.archive_capacity, g.generation == 1 ? 230 : std::max(4, g.size));
        EXPECT_EQ(g.archive_capacity_end, std::max(4, g.size_end));
        EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
        for (double f : g.f) ASSERT_TRUE(f > 0 && f <= 1);
        for (double c : g.cr) ASSERT_TRUE(c >= 0 && c <= 1);
        if (g.archive_size > 0) arch += g.r2_archive, pop += g.r2_population;
        extra += g.extra_attempts;
        // D6: a generation without success resets slot k to 0.5 and keeps k.
        if (g.successes == 0 && g.generation > 1) {
            const auto& prev = trace[static_cast<std::size_t>(g.generation - 2)];
            EXPECT_EQ(g.memory_position, prev.memory_position);
            EXPECT_EQ(g.mf[static_cast<std::size_t>(g.memory_position)], 0.5);
        }
    }
    EXPECT_NEAR(static_cast<double>(arch) / static_cast<double>(arch + pop), 0.5, 0.03);
    EXPECT_GT(extra, 0);  // resampling happened, at no cost
    EXPECT_EQ(trace.front().archive_size, 0);
    EXPECT_EQ(trace.front().memory_position, 1);
}

// B §8.3 check 7: sphere numbers of the authors' code (k = 1, 30 runs).
double median_best(const std::map<std::string, std::string>& o, bool shifted, long long max_fes, int n, int runs,
                   double& worst) {
    Sphere90 p(10, shifted);
    std::vector<double> best;
    for (int s = 1; s <= runs; ++s) best.push_back(run_nl<mh::NlShadeLbc>("NL-SHADE-LBC", o, p, max_fes, n, 500 + s).best);
    worst = *std::max_element(best.begin(), best.end());
    return mh::test::median(best);
}

TEST(NlShadeLbcSanity, SphereNumbersOfTheReference) {
    struct Case {
        std::map<std::string, std::string> o;
        bool shifted;
        long long max_fes;
        int n;
        double ref;
    };
    const std::vector<Case> cases{
        {{{"r2_rank_coeff", "1"}}, false, 10000, 230, 1.3e-8},
        {{{"r2_rank_coeff", "1"}, {"worst_removal", "exact"}}, false, 10000, 230, 1.4e-8},
        {{{"r2_rank_coeff", "1"}}, false, 20000, 230, 2.8e-16},
        {{{"r2_rank_coeff", "1"}}, false, 10000, 100, 3.1e-11},
        {{{"r2_rank_coeff", "1"}}, true, 10000, 230, 1.8e-8},
    };
    for (const auto& c : cases) {
        double worst = 0;
        const double med = median_best(c.o, c.shifted, c.max_fes, c.n, 30, worst);
        std::printf("NL-SHADE-LBC sphere%s N=%d max_fes=%lld: median %.3g worst %.3g (reference median %.3g)\n",
                    c.shifted ? "90" : "", c.n, c.max_fes, med, worst, c.ref);
        EXPECT_LT(worst, 1e-5);
        EXPECT_LT(med, c.ref * 30);
        EXPECT_GT(med, c.ref / 30);
    }
}

// Every section-7 alternative runs inside the box and spends the budget; the
// options that must change something do.
TEST(NlShadeLbcRun, EveryAlternativeReadingRuns) {
    const std::vector<std::map<std::string, std::string>> variants{
        {{"r2_rank_coeff", "1"}},          {{"resample_F_slot", "own"}},         {{"worst_removal", "exact"}},
        {{"archive_shrink", "random"}},    {{"ties_replace", "false"}},          {{"no_success_reset", "false"}},
        {{"round_bias_exponent", "true"}}, {{"strict_distinct_indices", "true"}}};
    Sphere90 p(10, true);
    const auto base = run_nl<mh::NlShadeLbc>("NL-SHADE-LBC", {}, p, 6000, 100, 3);
    for (const auto& v : variants) {
        GenerationTrace trace;
        const auto r = run_nl<mh::NlShadeLbc>("NL-SHADE-LBC", v, p, 6000, 100, 3, &trace);
        EXPECT_EQ(r.used, 6000) << v.begin()->first;
        EXPECT_EQ(r.outside, 0) << v.begin()->first;
        EXPECT_LT(r.best, 1e-2) << v.begin()->first;
        std::printf("%s=%s: best %.6g (defaults %.6g)\n", v.begin()->first.c_str(), v.begin()->second.c_str(), r.best,
                    base.best);
        for (const auto& g : trace) {
            if (v.begin()->first == "strict_distinct_indices") {
                ASSERT_EQ(g.r1_is_i, 0);
            }
            if (v.begin()->first == "no_success_reset" && g.successes == 0 && g.generation > 1) {
                EXPECT_EQ(g.mf, trace[static_cast<std::size_t>(g.generation - 2)].mf);
            }
        }
    }
    // D3: at N_init = 230, max_fes = 10,000 generation 1 removes 12 with
    // either rule (the rules themselves: NlShadeRemoval.StaleScanExamples).
    Sphere90 q(10, false);
    for (const char* rule : {"code", "exact"}) {
        GenerationTrace t;
        const auto r = run_nl<mh::NlShadeLbc>("NL-SHADE-LBC", {{"worst_removal", rule}}, q, 10000, 230, 9, &t);
        EXPECT_EQ(r.used, 10000);
        EXPECT_EQ(t.front().size_end, 218) << rule;
    }
}

// ---------------------------------------------------------------------------
// Replay of the initialisation and generation 1 (B §4, §5 steps 1-5), an
// independent transcription compared with the evaluated points: reordering
// any draw of the optimizer changes them.
TEST(NlShadeLbcRun, ReplayOfTheFirstGeneration) {
    const int n = 6, dim = 3;
    const auto d = static_cast<std::size_t>(dim);
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        Sphere90 p(dim, false, -10, 10);
        const auto r = run_nl<mh::NlShadeLbc>("NL-SHADE-LBC", {}, p, 2 * n, n, seed, nullptr, true);
        ASSERT_EQ(r.points.size(), 2u * n);
        Rng rng(seed);
        std::vector<std::vector<double>> x(n, std::vector<double>(d));
        std::vector<double> f(n);
        for (auto& xi : x)
            for (auto& v : xi) v = rng.uniform(-10, 10);
        for (int i = 0; i < n; ++i) {
            ASSERT_EQ(r.points[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)]);
            f[static_cast<std::size_t>(i)] = p.evaluate(x[static_cast<std::size_t>(i)]);
        }
        std::vector<int> order(n);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });
        std::vector<int> rank(n);
        for (int k = 0; k < n; ++k) rank[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = k;
        // nfes / max_fes = 0.5 before generation 1: floor(max(2, 0.25 n)) = 2.
        const int p_num = static_cast<int>(std::floor(std::max(2.0, n * 0.25)));
        const int h = 20 * dim;
        std::vector<double> cum(n);
        double tot = 0;
        for (int k = 0; k < n; ++k) cum[static_cast<std::size_t>(k)] = tot += std::exp(-4.0 * k / n);
        std::vector<double> fi(n), cr(n);
        int last_slot = 0;
        for (int i = 0; i < n; ++i) {
            last_slot = static_cast<int>(rng.below(static_cast<std::size_t>(h)));  // all memories 0.5 / 0.9
            cr[static_cast<std::size_t>(i)] = std::clamp(rng.normal(0.9, 0.1), 0.0, 1.0);
            double v;
            do v = rng.cauchy(0.5, 0.1);
            while (v <= 0);
            fi[static_cast<std::size_t>(i)] = std::min(v, 1.0);
        }
        (void)last_slot;
        std::vector<double> sorted = cr;
        std::sort(sorted.begin(), sorted.end());
        auto rank_draw = [&] {
            const double u = rng.uniform() * tot;
            int k = 0;
            while (k < n - 1 && !(u < cum[static_cast<std::size_t>(k)])) ++k;
            return order[static_cast<std::size_t>(k)];
        };
        for (int i = 0; i < n; ++i) {
            const double cri = sorted[static_cast<std::size_t>(rank[static_cast<std::size_t>(i)])];
            double F = fi[static_cast<std::size_t>(i)];
            std::vector<double> u(d);
            for (int a = 1; a <= 100; ++a) {
                if (a > 1) {
                    double v;
                    do v = rng.cauchy(0.5, 0.1);
                    while (v <= 0);
                    F = std::min(v, 1.0);
                }
                int pb = order[rng.below(static_cast<std::size_t>(p_num))];
                for (int k = 0; k < 25 && pb == i; ++k) pb = order[rng.below(static_cast<std::size_t>(p_num))];
                int r1 = static_cast<int>(rng.below(n));
                for (int k = 0; k < 24 && r1 == pb; ++k) r1 = static_cast<int>(rng.below(n));
                (void)rng.uniform();  // the archive coin (archive empty in generation 1)
                int r2 = rank_draw();
                for (int k = 0; k < 25 && (r2 == i || r2 == pb || r2 == r1); ++k) r2 = rank_draw();
                const auto& xi = x[static_cast<std::size_t>(i)];
                const std::size_t jrand = rng.below(d);
                bool ok = true;
                for (std::size_t j = 0; j < d; ++j) {
                    const double v = xi[j] + F * (x[static_cast<std::size_t>(pb)][j] - xi[j]) +
                                     F * (x[static_cast<std::size_t>(r1)][j] - x[static_cast<std::size_t>(r2)][j]);
                    u[j] = (rng.uniform() < cri || j == jrand) ? v : xi[j];
                    ok = ok && u[j] >= -10 && u[j] <= 10;
                }
                if (ok) break;
            }
            EXPECT_EQ(r.points[static_cast<std::size_t>(n + i)], u) << "seed " << seed << " trial " << i;
        }
    }
}

}  // namespace
