// The parts of EA4eig (../shared/specs/algorithms/EA4eig.md): the roulette,
// CoBiDE's parameter mixture, IDEbd's schedule and "better" rule, jSO's rules
// and memory, the CMA-ES core, the DE operators (pick, mask, reflection, Eigen
// crossover). Section numbers refer to the spec; "8.5.k" is sanity check k.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "optimizers/cmaes_core.hpp"
#include "optimizers/cobide.hpp"
#include "optimizers/de_operators.hpp"
#include "optimizers/ea4eig.hpp"
#include "optimizers/idebd.hpp"
#include "optimizers/jso_rules.hpp"
#include "optimizers/shade_common.hpp"

namespace {

using mh::Rng;

// The number of next() calls between two generator states (SplitMix64 adds
// a fixed odd gamma per call: multiply the difference by its inverse mod 2^64).
std::uint64_t calls_between(std::uint64_t before, std::uint64_t after) {
    std::uint64_t inv = Rng::kGamma;  // Newton iteration for the inverse of an odd number
    for (int k = 0; k < 6; ++k) inv *= 2 - Rng::kGamma * inv;
    return (after - before) * inv;
}

TEST(Ea4eigRoulette, ChoiceAndResetOfTheSpec) {
    // 8.5.8: counts (2, 2, 2, 2): U = 0.3 -> component 2 (IDE), U = 0.25 -> component 1 (strict <).
    mh::ea4eig::Roulette r(2, 0.05);
    EXPECT_DOUBLE_EQ(r.probability(0), 0.25);
    EXPECT_EQ(r.choose(0.3), 1);
    EXPECT_EQ(r.choose(0.25), 0);
    EXPECT_EQ(r.choose(0.0), 0);
    EXPECT_EQ(r.choose(0.9999999), 3);
    r.counts = {2, 3, 2, 3};  // cp = 0.2, 0.5, 0.7, 1
    EXPECT_EQ(r.choose(0.2), 0);
    EXPECT_EQ(r.choose(0.2000001), 1);
    EXPECT_EQ(r.choose(0.7000001), 3);
    // (33, 2, 2, 2): p_min = 0.051282; (34, 2, 2, 2): exactly 0.05, no reset; (35, ...): reset.
    r.counts = {33, 2, 2, 2};
    EXPECT_NEAR(2.0 / 39, 0.051282, 5e-7);
    EXPECT_FALSE(r.reset_if_needed());
    r.counts = {34, 2, 2, 2};
    EXPECT_FALSE(r.reset_if_needed());
    EXPECT_EQ(r.counts[0], 34);
    r.counts = {35, 2, 2, 2};
    EXPECT_TRUE(r.reset_if_needed());
    for (long long c : r.counts) EXPECT_EQ(c, 2);
    r.add(2, 7);
    EXPECT_EQ(r.counts[2], 9);
    EXPECT_DOUBLE_EQ(r.probability(2), 9.0 / 15);
}

TEST(Ea4eigCobide, ParameterDistributionOfTheSpec) {
    // 8.5.9: P(F rejected) = 0.040158, P(F = 1) = 0.30661, P(CR = 0) = 0.14169, P(CR = 1) = 0.19382.
    Rng rng(12345);
    const int n = 200000;
    int f1 = 0, cr0 = 0, cr1 = 0;
    const auto before = rng.state();
    for (int k = 0; k < n; ++k) {
        const auto p = mh::cobide::draw(rng);
        ASSERT_GE(p.f, 0);
        ASSERT_LE(p.f, 1);
        f1 += p.f == 1;
        cr0 += p.cr == 0;
        cr1 += p.cr == 1;
    }
    // Two calls per F attempt (coin, Cauchy), two for CR.
    const double attempts = (static_cast<double>(calls_between(before, rng.state())) - 2.0 * n) / 2;
    const auto close = [&](double p_hat, double p, double m) { return std::fabs(p_hat - p) < 4 * std::sqrt(p * (1 - p) / m); };
    EXPECT_TRUE(close((attempts - n) / attempts, 0.040158, attempts)) << (attempts - n) / attempts;
    EXPECT_TRUE(close(f1 / double(n), 0.30661, n)) << f1 / double(n);
    EXPECT_TRUE(close(cr0 / double(n), 0.14169, n)) << cr0 / double(n);
    EXPECT_TRUE(close(cr1 / double(n), 0.19382, n)) << cr1 / double(n);
}

TEST(Ea4eigCobide, DrawOrderIsCoinCauchyRepeatedThenCoinCauchy) {
    Rng rng(99), replay(99);
    for (int k = 0; k < 50; ++k) {
        const auto p = mh::cobide::draw(rng);
        double f;
        do f = replay.uniform() < 0.5 ? replay.cauchy(0.65, 0.1) : replay.cauchy(1.0, 0.1);
        while (f < 0);
        const double cr = replay.uniform() < 0.5 ? replay.cauchy(0.1, 0.1) : replay.cauchy(0.95, 0.1);
        EXPECT_EQ(p.f, std::min(f, 1.0));
        EXPECT_EQ(p.cr, std::clamp(cr, 0.0, 1.0));
    }
    EXPECT_EQ(rng.state(), replay.state());
}

TEST(Ea4eigIde, ConstantsOfTheSpec) {
    // 8.5.5.
    const auto s10 = mh::idebd::Schedule::from(200000, 100), s20 = mh::idebd::Schedule::from(1000000, 100);
    EXPECT_EQ(s10.g_max, 2000);
    EXPECT_EQ(s10.t, 200);
    EXPECT_EQ(s10.gt, 1000);
    EXPECT_EQ(s20.g_max, 10000);
    EXPECT_EQ(s20.t, 1000);
    EXPECT_EQ(s20.gt, 5000);
    EXPECT_EQ(mh::idebd::Schedule::from(30, 100).g_max, 1);
    using mh::idebd::superior_fraction, mh::idebd::superior_count;
    EXPECT_NEAR(superior_fraction(0, 2000), 0.100009, 5e-7);
    EXPECT_NEAR(0.1 * superior_fraction(0, 2000), 0.0100009, 5e-8);
    EXPECT_EQ(superior_count(superior_fraction(0, 2000), 100), 10);
    EXPECT_EQ(superior_count(superior_fraction(0, 2000), 10), 1);
    EXPECT_NEAR(superior_fraction(1000, 2000), 0.102846, 5e-7);
    EXPECT_NEAR(superior_fraction(1500, 2000), 0.150611, 5e-7);
    EXPECT_EQ(superior_count(superior_fraction(1500, 2000), 100), 15);
    EXPECT_DOUBLE_EQ(superior_fraction(2000, 2000), 1.0);
    EXPECT_GT(superior_fraction(2100, 2000), 1.0);  // no clamp
}

TEST(Ea4eigIde, RankParametersStayInTheirRanges) {
    Rng rng(5);
    int ones = 0;
    for (int k = 0; k < 2000; ++k) {
        const double f = mh::idebd::rank_f(rng, 99, 100, 0.1);  // mean 1: half re-drawn
        ASSERT_GT(f, 0);
        ASSERT_LE(f, 1);
        const double cr = mh::idebd::rank_cr(rng, 0, 100, 0.1);
        ASSERT_GE(cr, 0);
        ASSERT_LE(cr, 1);
        ones += f == 1;
    }
    EXPECT_EQ(ones, 0);
}

TEST(Ea4eigIde, BetterVectorExampleOfTheSpec) {
    // 8.5.6: N = 100, n_S = 10, i = 56 = o (stage 1), q = (2, 39, 71, 7): r1 = 39 is
    // inferior, K = 8 (slots 0..9 minus 2 and 7); the code takes slot below(8)
    // itself (2 and 7 possible, 8 and 9 never); the paper rule the below(8)-th
    // of {0, 1, 3, 4, 5, 6, 8, 9}.
    const int q[4] = {2, 39, 71, 7};
    const int list[8] = {0, 1, 3, 4, 5, 6, 8, 9};
    std::vector<int> seen(10, 0);
    for (std::uint64_t seed = 0; seed < 400; ++seed) {
        Rng a(seed), b(seed), replay(seed);
        const int code = mh::idebd::better_slot(a, mh::idebd::BetterRule::Code, 56, 56, q, 10, 100);
        const int cand = mh::idebd::better_slot(b, mh::idebd::BetterRule::Candidates, 56, 56, q, 10, 100);
        const auto u = static_cast<int>(replay.below(8));
        EXPECT_EQ(code, u);
        EXPECT_EQ(cand, list[u]);
        EXPECT_EQ(a.state(), replay.state());
        ++seen[static_cast<std::size_t>(code)];
    }
    EXPECT_GT(seen[2], 0);
    EXPECT_GT(seen[7], 0);
    EXPECT_EQ(seen[8] + seen[9], 0);
    // r1 superior: x_b = x_r1 without a draw (code); o superior: no replacement either.
    Rng c(1);
    const auto s0 = c.state();
    const int q2[4] = {2, 3, 71, 7};
    EXPECT_EQ(mh::idebd::better_slot(c, mh::idebd::BetterRule::Code, 56, 56, q2, 10, 100), 3);
    EXPECT_EQ(mh::idebd::better_slot(c, mh::idebd::BetterRule::Code, 5, 5, q, 10, 100), 39);
    EXPECT_EQ(c.state(), s0);
    // The paper rule replaces r1 whenever o is inferior.
    EXPECT_LT(mh::idebd::better_slot(c, mh::idebd::BetterRule::Candidates, 56, 56, q2, 10, 100), 10);
    // K = 0 (n_S = 1, slot 0 excluded): one draw, slot 0.
    const int q3[4] = {0, 39, 71, 7};
    const auto s1 = c.state();
    EXPECT_EQ(mh::idebd::better_slot(c, mh::idebd::BetterRule::Code, 56, 56, q3, 1, 100), 0);
    EXPECT_EQ(calls_between(s1, c.state()), 1u);
}

TEST(Ea4eigJso, ScheduleOfTheSpec) {
    // 8.5.7: p = 25 at the start (N = 100), 11 at max_fes / 2 with N = 55, 2 at the end (N = 10).
    EXPECT_EQ(mh::jso::pbest_count(0.25, 0.125, 0, 200000, 100), 25);
    EXPECT_EQ(mh::jso::pbest_count(0.25, 0.125, 100000, 200000, 55), 11);  // ceil(0.1875 * 55) = ceil(10.3)
    EXPECT_EQ(mh::jso::pbest_count(0.25, 0.125, 199996, 200000, 10), 2);
    EXPECT_EQ(mh::jso::cr_floor(0.1, 49999, 200000), 0.7);
    EXPECT_EQ(mh::jso::cr_floor(0.1, 50000, 200000), 0.6);
    EXPECT_EQ(mh::jso::cr_floor(0.65, 50000, 200000), 0.65);
    EXPECT_EQ(mh::jso::cr_floor(0.1, 100000, 200000), 0.1);
    EXPECT_EQ(mh::jso::f_cap(0.9, 119999, 200000), 0.7);
    EXPECT_EQ(mh::jso::f_cap(0.9, 120000, 200000), 0.9);
    EXPECT_DOUBLE_EQ(mh::jso::f_weighted(0.5, 39999, 200000), 0.35);
    EXPECT_DOUBLE_EQ(mh::jso::f_weighted(0.5, 40000, 200000), 0.4);
    EXPECT_DOUBLE_EQ(mh::jso::f_weighted(0.5, 80000, 200000), 0.6);
    // P(CR = 1 after clipping) from M_CR = 0.8 with sd sqrt(0.1): 0.2635 (0.0228 would mean sd 0.1).
    Rng rng(77);
    int ones = 0;
    const int n = 100000;
    for (int k = 0; k < n; ++k) ones += 0.8 + std::sqrt(0.1) * rng.normal() >= 1;
    EXPECT_NEAR(ones / double(n), 0.2635, 0.006);
}

TEST(Ea4eigJso, MemoryUpdateByHand) {
    auto m = mh::jso::memory(5, false);
    EXPECT_EQ(m.mf(), (std::vector<double>{0.3, 0.3, 0.3, 0.3, 0.9}));
    EXPECT_EQ(m.mcr(), (std::vector<double>{0.8, 0.8, 0.8, 0.8, 0.9}));
    // S_F = (0.5, 0.7), S_CR = (0.9, 0.6), delta = (1, 3): w = (0.25, 0.75).
    // Lehmer F = (0.25*0.25 + 0.75*0.49)/(0.25*0.5 + 0.75*0.7) = 0.43/0.65;
    // Lehmer CR = (0.25*0.81 + 0.75*0.36)/(0.25*0.9 + 0.75*0.6) = 0.4725/0.675 = 0.7.
    const std::vector<double> sf{0.5, 0.7}, scr{0.9, 0.6}, dl{1, 3};
    EXPECT_EQ(m.update(sf, scr, dl), 0);
    EXPECT_NEAR(m.mf(0), (0.43 / 0.65 + 0.3) / 2, 1e-15);
    EXPECT_NEAR(m.mcr(0), (0.7 + 0.8) / 2, 1e-15);
    // Terminal (max S_CR = 0): averaged with the old value, (-1 + 0.8)/2 = -0.1.
    const std::vector<double> zero{0.0}, one{1.0}, f1{0.5};
    EXPECT_EQ(m.update(f1, zero, one), 1);
    EXPECT_NEAR(m.mcr(1), -0.1, 1e-15);
    EXPECT_NEAR(m.mf(1), 0.4, 1e-15);
    EXPECT_EQ(m.update(f1, zero, one), 2);
    EXPECT_EQ(m.update(f1, zero, one), 3);
    // k wraps at H - 1: slot 4 is never written; slot 1 (at -0.1) gets a normal update.
    EXPECT_EQ(m.update(f1, one, one), 0);
    EXPECT_EQ(m.update(f1, one, one), 1);
    EXPECT_NEAR(m.mcr(1), (1 - 0.1) / 2, 1e-15);
    EXPECT_EQ(m.mf(4), 0.9);
    EXPECT_EQ(m.mcr(4), 0.9);
    // A slot holding exactly -1 stays -1: (-1 - 1)/2.
    m.set_slot(2, 0.5, -1);
    for (int k = 0; k < 3; ++k) m.update(f1, one, one);  // slots 2, 3, 0
    EXPECT_EQ(m.mcr(2), -1);
    // The sticky alternative stores -1 without averaging.
    auto s = mh::jso::memory(5, true);
    s.update(f1, zero, one);
    EXPECT_EQ(s.mcr(0), -1);
    EXPECT_NEAR(s.mf(0), 0.4, 1e-15);
    s.update(f1, one, one);
    EXPECT_NEAR(s.mcr(1), 0.9, 1e-15);  // (1 + 0.8)/2
}

TEST(Ea4eigJso, ArchiveShrinkRemovesRandomMembersKeepingTheOrder) {
    mh::shade::Archive a(1, 10);
    a.shrink_truncate(10);
    Rng fill(1);
    for (int k = 0; k < 10; ++k) {
        const double v = k;
        a.insert_lshade(fill, std::span(&v, 1));
    }
    Rng rng(3), replay(3);
    a.shrink_remove_random(rng, 6);
    std::vector<double> expect{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    while (expect.size() > 6) expect.erase(expect.begin() + static_cast<std::ptrdiff_t>(replay.below(expect.size())));
    ASSERT_EQ(a.size(), 6);
    EXPECT_EQ(a.capacity(), 6);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(a.row(k)[0], expect[static_cast<std::size_t>(k)]);
    EXPECT_EQ(rng.state(), replay.state());
}

TEST(Ea4eigCma, ConstantsOfTheSpec) {
    // Section 3 table and 8.5.2-8.5.4 (N_init = 100).
    mh::cmaes::Weights w;
    w.set(50.0);
    ASSERT_EQ(w.mu, 50);
    EXPECT_NEAR(w.w[0], 0.0823582, 5e-8);
    EXPECT_NEAR(w.w[49], 0.000208949, 5e-10);
    EXPECT_NEAR(w.mueff, 26.9667, 5e-5);
    struct Row { int d; double cc, cs, c1, cmu, damps, chin, hs, gap; };
    for (const Row& r : {Row{10, 0.345308, 0.690230, 0.0129319, 0.292498, 2.76308, 3.08473, 2.36364, 0.0327407},
                        Row{20, 0.200337, 0.557408, 0.00416097, 0.0978684, 1.78138, 4.41677, 2.19048, 0.0490055}}) {
        const auto c = mh::cmaes::Rates::from(r.d, w.mueff);
        EXPECT_NEAR(c.cc, r.cc, 5e-7) << r.d;
        EXPECT_NEAR(c.cs, r.cs, 5e-7) << r.d;
        EXPECT_NEAR(c.c1, r.c1, 5e-8 * r.c1 / 0.01) << r.d;
        EXPECT_NEAR(c.cmu, r.cmu, 5e-7) << r.d;
        EXPECT_NEAR(c.damps, r.damps, 5e-6) << r.d;
        EXPECT_NEAR(c.chin, r.chin, 5e-6) << r.d;
        EXPECT_NEAR(2 + 4.0 / (r.d + 1), r.hs, 5e-6);
        EXPECT_NEAR(1 / (c.c1 + c.cmu) / r.d / 10, r.gap, 5e-8) << r.d;
        // One decomposition per CMA-ES generation: the gap is below N_g.
        EXPECT_TRUE(c.decomposition_due(200, 100, 100, r.d));
        EXPECT_FALSE(c.decomposition_due(103, 100, 100, r.d));
    }
    // 8.5.3: weights after reductions use mu_real = floor(N/2).
    struct After { int n; int mu; double w1, mueff; };
    for (const After& a : {After{99, 49, 0.083678, 26.44998}, After{55, 27, 0.132964, 15.002893},
                          After{11, 5, 0.456273, 3.167299}, After{10, 5, 0.456273, 3.167299}}) {
        mh::cmaes::Weights v;
        v.set(static_cast<double>(a.n / 2));
        EXPECT_EQ(v.mu, a.mu) << a.n;
        EXPECT_NEAR(v.w[0], a.w1, 5e-7) << a.n;
        EXPECT_NEAR(v.mueff, a.mueff, 5e-6) << a.n;
    }
}

TEST(Ea4eigCma, PathCovarianceAndSigmaUpdateOnATinyCase) {
    // D = 2, mu = 2, w = (0.75, 0.25), C = I, C^{-1/2} = I, sigma = 2.
    const int dim = 2;
    mh::cmaes::Rates r;
    r.cc = 0.5;
    r.cs = 0.4;
    r.c1 = 0.1;
    r.cmu = 0.2;
    r.damps = 2;
    r.chin = 1.25;
    const double mueff = 1 / (0.75 * 0.75 + 0.25 * 0.25);  // 1.6
    mh::cmaes::Paths p(dim, 2.0);
    Eigen::VectorXd m_old(2), x1(2), x2(2);
    m_old << 1, 1;
    x1 << 3, 1;   // y1 = (1, 0)
    x2 << 1, -3;  // y2 = (0, -2)
    const Eigen::VectorXd m = 0.75 * x1 + 0.25 * x2;  // (2.5, 0); step = (0.75, -0.5)
    Eigen::MatrixXd y(2, 2), yw(2, 2);
    y.col(0) = (x1 - m_old) / 2;
    y.col(1) = (x2 - m_old) / 2;
    yw.col(0) = 0.75 * y.col(0);
    yw.col(1) = 0.25 * y.col(1);
    const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(2, 2);
    // nfes = 100, n = 10: 1 - 0.6^20 in the h_sigma test.
    const double hs = p.update(r, mueff, m_old, m, y, yw, id, 100, 10);
    const double a = std::sqrt(0.4 * 1.6 * 1.6);  // sqrt(c_s (2 - c_s) mu_eff) = 1.28 * ... = sqrt(1.024)
    const double ps0 = a * 0.75, ps1 = a * -0.5;
    EXPECT_NEAR(p.ps(0), ps0, 1e-15);
    EXPECT_NEAR(p.ps(1), ps1, 1e-15);
    // |p_s|^2 = 1.024 * 0.8125 = 0.832; / (1 - 0.6^20) / 2 < 2 + 4/3: h_sigma = 1.
    EXPECT_EQ(hs, 1.0);
    const double b = std::sqrt(0.5 * 1.5 * 1.6);
    EXPECT_NEAR(p.pc(0), b * 0.75, 1e-15);
    EXPECT_NEAR(p.pc(1), b * -0.5, 1e-15);
    // C = 0.7 I + 0.1 pc pc^T + 0.2 (0.75 y1 y1^T + 0.25 y2 y2^T).
    const double c00 = 0.7 + 0.1 * b * b * 0.5625 + 0.2 * 0.75;
    const double c01 = 0.1 * b * b * -0.375;
    const double c11 = 0.7 + 0.1 * b * b * 0.25 + 0.2 * 0.25 * 4;
    EXPECT_NEAR(p.cov(0, 0), c00, 1e-15);
    EXPECT_NEAR(p.cov(0, 1), c01, 1e-15);
    EXPECT_NEAR(p.cov(1, 0), c01, 1e-15);
    EXPECT_NEAR(p.cov(1, 1), c11, 1e-15);
    EXPECT_NEAR(p.sigma, 2 * std::exp(0.2 * (std::sqrt(ps0 * ps0 + ps1 * ps1) / 1.25 - 1)), 1e-14);
    // A long path switches h_sigma off: C loses the (1 - h) term's complement.
    mh::cmaes::Paths q(dim, 2.0);
    q.ps << 10, 0;
    EXPECT_EQ(q.update(r, mueff, m_old, m, y, yw, id, 100, 10), 0.0);
    EXPECT_NEAR(q.pc(0), 0, 1e-15);
    EXPECT_NEAR(q.cov(0, 0), 0.7 + 0.1 * 0.5 * 1.5 + 0.2 * 0.75, 1e-15);
}

TEST(Ea4eigCma, DecompositionGuardsAndAxisRatio) {
    mh::cmaes::Decomposition dc(2);
    Eigen::MatrixXd c(2, 2);
    c << 4, 0, 99, 1;  // lower triangle overwritten by the symmetrisation
    ASSERT_TRUE(dc.update(c));
    EXPECT_EQ(c(1, 0), 0);
    EXPECT_NEAR(dc.axis_ratio(), 2, 1e-15);
    Eigen::MatrixXd neg(2, 2);
    neg << 1, 2, 2, 1;
    EXPECT_FALSE(dc.update(neg));
    EXPECT_NEAR(dc.axis_ratio(), 2, 1e-15);  // kept
    dc.reset();
    EXPECT_EQ(dc.axis_ratio(), 1);
}

TEST(Ea4eigDe, PickDrawsFromTheShrinkingList) {
    // pick(n, k, E) = nahvyb_expt: k times L[below(|L|)] with L erased in order.
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
        Rng rng(seed), replay(seed);
        mh::de::Picker p(7);
        p.exclude(4);
        p.exclude(1);
        std::vector<int> list{0, 2, 3, 5, 6};
        for (int k = 0; k < 4; ++k) {
            const auto q = replay.below(list.size());
            const int want = list[q];
            list.erase(list.begin() + static_cast<std::ptrdiff_t>(q));
            ASSERT_EQ(p.pick(rng), want) << seed << " " << k;
        }
        EXPECT_EQ(rng.state(), replay.state());
    }
}

TEST(Ea4eigDe, MaskFallbackAndJrand) {
    Rng rng(8), replay(8);
    std::vector<unsigned char> m(5);
    // cr = 0: no U_j < 0, so exactly one coordinate, below(D), after the D uniforms.
    mh::de::draw_mask(rng, 0.0, false, m);
    for (int j = 0; j < 5; ++j) (void)replay.uniform();
    const auto j0 = replay.below(5);
    for (std::size_t j = 0; j < 5; ++j) EXPECT_EQ(m[j], j == j0 ? 1 : 0);
    // cr = 1: all coordinates, no extra draw.
    mh::de::draw_mask(rng, 1.0, false, m);
    for (int j = 0; j < 5; ++j) (void)replay.uniform();
    for (auto v : m) EXPECT_EQ(v, 1);
    // jrand first, then the uniforms.
    mh::de::draw_mask(rng, 0.5, true, m);
    const auto jr = replay.below(5);
    for (std::size_t j = 0; j < 5; ++j) EXPECT_EQ(m[j], (replay.uniform() < 0.5 || j == jr) ? 1 : 0);
    EXPECT_EQ(rng.state(), replay.state());
}

TEST(Ea4eigDe, ReflectionOfTheSpec) {
    // 8.5.11 on [-100, 100].
    Rng rng(1);
    const auto s0 = rng.state();
    for (auto [in, out] : {std::pair{150.0, 50.0}, {-130.0, -70.0}, {350.0, -50.0}, {-520.0, -80.0}, {700.5, -99.5},
                           {100.0, 100.0}, {-100.0, -100.0}, {12.5, 12.5}}) {
        EXPECT_DOUBLE_EQ(mh::de::reflect_coordinate(rng, in, -100, 100), out) << in;
    }
    EXPECT_EQ(rng.state(), s0);
    // The closed form beyond two widths equals the loop (exact values).
    for (double y : {-300.0 - 200 * 3 - 17, 1234.0, -1e6 + 0.25}) {
        double l = y;
        while (l < -100 || l > 100) l = l > 100 ? 200 - l : -200 - l;
        EXPECT_DOUBLE_EQ(mh::de::reflect_coordinate(rng, y, -100, 100), l) << y;
    }
    // Non-finite: uniform in the box (one draw).
    const double r = mh::de::reflect_coordinate(rng, INFINITY, -100, 100);
    EXPECT_GE(r, -100);
    EXPECT_LE(r, 100);
    EXPECT_EQ(calls_between(s0, rng.state()), 1u);
}

TEST(Ea4eigDe, EigenCrossoverOnATinyPopulation) {
    // 8.5.10: D = 2, N = 6, m = 3: the best three (1,1), (2,2), (3,3) give
    // S = [[1, 1], [1, 1]]; x = (1, 0), v = (3, 1).
    const std::vector<double> pop{9, 9, 2, 2, -5, 4, 1, 1, 3, 3, 7, -7};
    const std::vector<int> order{3, 1, 4, 0, 2, 5};  // best first: (1,1), (2,2), (3,3)
    mh::de::EigenBasis e(2, 6);
    e.compute(pop, order, 3);
    EXPECT_NEAR(e.covariance()(0, 0), 1, 1e-15);
    EXPECT_NEAR(e.covariance()(0, 1), 1, 1e-15);
    EXPECT_NEAR(e.covariance()(1, 1), 1, 1e-15);
    const Eigen::MatrixXd& b = e.basis();
    EXPECT_NEAR(std::fabs(b(0, 0)), std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(b(0, 0), -b(1, 0), 1e-12);  // e_1 = (1, -1)/sqrt 2 (ascending eigenvalues 0, 2)
    EXPECT_NEAR(b(0, 1), b(1, 1), 1e-12);
    const std::vector<double> x{1, 0}, v{3, 1};
    std::vector<double> y(2);
    const auto check = [&](std::vector<unsigned char> mask, double y0, double y1) {
        e.crossover(x, v, mask, y);
        EXPECT_NEAR(y[0], y0, 1e-12);
        EXPECT_NEAR(y[1], y1, 1e-12);
    };
    check({0, 1}, 2.5, 1.5);
    check({1, 0}, 1.5, -0.5);
    check({1, 1}, 3, 1);
    check({0, 0}, 1, 0);
    // Either sign of each eigenvector gives the same result.
    Eigen::MatrixXd flipped = b;
    flipped.col(0) *= -1;
    e.set_basis(flipped);
    check({0, 1}, 2.5, 1.5);
    check({1, 0}, 1.5, -0.5);
}

}  // namespace
