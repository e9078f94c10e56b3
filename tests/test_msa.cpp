// MSA (optimizers/msa.hpp) against ../shared/specs/algorithms/MSA.md: the
// schedules (§3), the boundary re-sampling and archive (§6), the selection,
// the move probabilities (§5 probability summary), the shapes of single moves,
// the budget (§2) and the sanity numbers (§8.3).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <vector>

#include "optimizers/levy.hpp"
#include "optimizers/msa.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::test::Sphere;

using mh::Rng;
using namespace mh::msa;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A binomial count check: |k/n - p| within 5 standard deviations.
void expect_fraction(long long k, long long n, double p, const char* what) {
    const double sd = std::sqrt(p * (1 - p) / static_cast<double>(n));
    EXPECT_NEAR(static_cast<double>(k) / static_cast<double>(n), p, 5 * sd + 1e-12) << what;
}

// ------------------------------------------------------------------ §3 schedules

TEST(MsaSchedules, SwitchingFactorIsASawtoothWithPTeeth) {
    const double T = 10000;
    EXPECT_DOUBLE_EQ(switching_factor(0, T, 2), 1.0);
    EXPECT_DOUBLE_EQ(switching_factor(2500, T, 2), 0.5);
    EXPECT_DOUBLE_EQ(switching_factor(4999, T, 2), 1.0 - 4999.0 / 5000.0);
    EXPECT_DOUBLE_EQ(switching_factor(5000, T, 2), 1.0);  // §8.3: jumps back to 1 at T/2
    EXPECT_DOUBLE_EQ(switching_factor(7500, T, 2), 0.5);
    EXPECT_DOUBLE_EQ(switching_factor(9900, T, 2), 1.0 - 4900.0 / 5000.0);
    // One tooth: a plain ramp.
    EXPECT_DOUBLE_EQ(switching_factor(7500, T, 1), 0.25);
    // Fractional T/P (§9: a floating-point remainder): T = 1001, period 500.5.
    EXPECT_DOUBLE_EQ(switching_factor(500, 1001, 2), 1.0 - 500.0 / 500.5);
    EXPECT_DOUBLE_EQ(switching_factor(501, 1001, 2), 1.0 - 0.5 / 500.5);
}

TEST(MsaSchedules, StrikeFailureProbabilityFallsLinearly) {
    EXPECT_DOUBLE_EQ(strike_failure_probability(0, 1000, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(strike_failure_probability(500, 1000, 0.5), 0.25);
    EXPECT_DOUBLE_EQ(strike_failure_probability(1000, 1000, 0.5), 0.0);
}

TEST(MsaSchedules, LoopBudgetMapping) {
    Settings s;
    EXPECT_EQ(loop_budget(s, 10000, 100), 10000.0);  // T = max_fes (recommended)
    s.mapping = BudgetMapping::MaxFesMinusN;
    EXPECT_EQ(loop_budget(s, 10000, 100), 9900.0);
}

// ------------------------------------------------------------------ §6 boundary

TEST(MsaBoundary, OutOfRangeComponentsAreResampledInOrderOthersKept) {
    const std::vector<double> lb{-1, -1, 0, 2, -5, -5};
    const std::vector<double> ub{1, 1, 10, 3, 5, 5};
    std::vector<double> x{0.25, 1.5, 10.0, -7.0, std::nan(""), -5.0};  // in, out, on ub, out, NaN, on lb
    const auto orig = x;
    Rng rng(123);
    Rng copy = rng;
    resample_out_of_range(x, lb, ub, rng);
    EXPECT_EQ(x[0], orig[0]);
    EXPECT_EQ(x[2], orig[2]);  // exactly on a bound is in range
    EXPECT_EQ(x[5], orig[5]);
    // One fresh uniform per out-of-range component, in index order, over the whole interval.
    EXPECT_EQ(x[1], lb[1] + copy.uniform() * (ub[1] - lb[1]));
    EXPECT_EQ(x[3], lb[3] + copy.uniform() * (ub[3] - lb[3]));
    EXPECT_EQ(x[4], lb[4] + copy.uniform() * (ub[4] - lb[4]));
    EXPECT_EQ(rng.state(), copy.state());  // exactly three draws
}

TEST(MsaBoundary, ResamplingIsUniformOverTheInterval) {
    // Not clamping: a far-out component lands anywhere in [lb, ub], uniformly.
    const std::vector<double> lb{-2}, ub{6};
    Rng rng(5);
    int below_mid = 0, at_bound = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        std::vector<double> x{k % 2 ? 1e9 : -1e9};
        resample_out_of_range(x, lb, ub, rng);
        ASSERT_GE(x[0], -2.0);
        ASSERT_LE(x[0], 6.0);
        below_mid += x[0] < 2.0;
        at_bound += x[0] == -2.0 || x[0] == 6.0;
    }
    expect_fraction(below_mid, n, 0.5, "re-samples below the interval's middle");
    EXPECT_LT(at_bound, 3);
}

// ------------------------------------------------------------------ §6 archive

TEST(MsaArchive, CapacityOneHoldsTheLastInsertion) {
    Archive a(1, 2);
    Rng rng(1);
    Rng copy = rng;
    a.insert(std::vector<double>{1, 2}, rng);
    EXPECT_EQ(rng.state(), copy.state());  // appending draws nothing
    EXPECT_EQ(a.size(), 1);
    a.insert(std::vector<double>{3, 4}, rng);
    copy.next();  // full: randi(A), one draw even for A = 1
    EXPECT_EQ(rng.state(), copy.state());
    EXPECT_EQ(a.size(), 1);
    EXPECT_EQ(a.member(0)[0], 3);
    EXPECT_EQ(a.member(0)[1], 4);
    const auto p = a.pick(rng);  // randi(size): one draw
    copy.next();
    EXPECT_EQ(rng.state(), copy.state());
    EXPECT_EQ(p[0], 3);
}

TEST(MsaArchive, FullArchiveOverwritesAUniformlyChosenSlot) {
    const int trials = 30000;
    std::array<int, 3> replaced{};
    Rng rng(77);
    for (int k = 0; k < trials; ++k) {
        Archive a(3, 1);
        for (double v : {10.0, 20.0, 30.0}) a.insert(std::vector<double>{v}, rng);
        ASSERT_EQ(a.size(), 3);
        EXPECT_EQ(a.member(0)[0], 10);  // appended in order while not full
        EXPECT_EQ(a.member(2)[0], 30);
        Rng copy = rng;
        a.insert(std::vector<double>{99.0}, rng);
        const auto slot = copy.below(3);
        for (int s = 0; s < 3; ++s)
            ASSERT_EQ(a.member(s)[0], s == static_cast<int>(slot) ? 99.0 : 10.0 * (s + 1));
        ++replaced[slot];
    }
    for (int s = 0; s < 3; ++s) expect_fraction(replaced[static_cast<std::size_t>(s)], trials, 1.0 / 3, "slot");
}

// ------------------------------------------------------------------ §4, §6 state

struct Fixture {
    std::vector<double> lb, ub;
    Settings s;
    Search S;
    Rng rng;
    Fixture(int n, int d, double T, double half_width = 100, std::uint64_t seed = 2024, Settings st = {})
        : lb(static_cast<std::size_t>(d), -100), ub(static_cast<std::size_t>(d), 100), s(st),
          S(s, lb, ub, n, T), rng(seed) {
        // A population inside [-half_width, half_width] of the [-100, 100] box.
        for (int i = 0; i < n; ++i)
            for (auto& v : S.row(i)) v = rng.uniform(-half_width, half_width);
        std::vector<double> f(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) f[static_cast<std::size_t>(i)] = 1000.0 + i;
        S.set_initial_values(f, rng);
    }
};

TEST(MsaState, InitialisationStoresTheFirstStrictBestInTheArchive) {
    std::vector<double> lb(2, -1), ub(2, 1);
    Settings s;
    Search S(s, lb, ub, 5, 100);
    Rng rng(3);
    S.initialise_positions(rng);
    for (int i = 0; i < 5; ++i)
        for (double v : S.row(i)) {
            EXPECT_GE(v, -1);
            EXPECT_LT(v, 1);
        }
    const std::vector<double> f{5, 3, 7, 3, kInf};
    S.set_initial_values(f, rng);
    EXPECT_EQ(S.best_value(), 3);
    EXPECT_TRUE(std::equal(S.best().begin(), S.best().end(), S.row(1).begin()));  // earliest of the ties
    ASSERT_EQ(S.archive().size(), 1);
    const auto a = S.archive().member(0);
    EXPECT_TRUE(std::equal(a.begin(), a.end(), S.row(1).begin()));  // the initial best
    EXPECT_EQ(S.fitness(4), kInf);
}

TEST(MsaState, SelectionIsStrictAndFeedsTheArchive) {
    Fixture fx(6, 3, 1000);
    auto& S = fx.S;
    const std::vector<double> row3(S.row(3).begin(), S.row(3).end());
    // Equal value: rejected, no change, no draw.
    std::vector<double> cand{1, 2, 3};
    Rng before = fx.rng;
    EXPECT_FALSE(S.select(3, cand, S.fitness(3), fx.rng));
    EXPECT_FALSE(S.select(3, cand, kInf, fx.rng));
    EXPECT_FALSE(S.select(3, cand, std::nan(""), fx.rng));
    EXPECT_EQ(fx.rng.state(), before.state());
    EXPECT_TRUE(std::equal(row3.begin(), row3.end(), S.row(3).begin()));
    // A personal-best improvement that is not a new global best: archive takes it, best does not.
    EXPECT_TRUE(S.select(3, cand, 1002.5, fx.rng));
    EXPECT_EQ(S.fitness(3), 1002.5);
    EXPECT_TRUE(std::equal(cand.begin(), cand.end(), S.row(3).begin()));
    EXPECT_TRUE(std::equal(cand.begin(), cand.end(), S.archive().member(0).begin()));
    EXPECT_EQ(S.best_value(), 1000.0);
    // A new global best.
    std::vector<double> cand2{-4, 5, 6};
    EXPECT_TRUE(S.select(5, cand2, 10.0, fx.rng));
    EXPECT_EQ(S.best_value(), 10.0);
    EXPECT_TRUE(std::equal(cand2.begin(), cand2.end(), S.best().begin()));
    EXPECT_TRUE(std::equal(cand2.begin(), cand2.end(), S.archive().member(0).begin()));
}

// ------------------------------------------------------------------ §5 probabilities

TEST(MsaMoves, MainSweepBranchProbabilities) {
    // t = 0.3 T: F_sw = 1 - 300/500 = 0.4 and Pf = 0.5 * 0.7 = 0.35.
    // Exploration 0.5 = pursuers 0.5 F_sw (Lévy / differential 1:1) + spearers
    // 0.5 (1 - F_sw) (archive ambush / resampling 1:1); attack 0.5.
    // t = 0.7 T is on the second tooth: F_sw = 1 - 200/500 = 0.6, Pf = 0.15.
    for (auto [t, F, Pf] : {std::tuple{300.0, 0.4, 0.35}, std::tuple{700.0, 0.6, 0.15}}) {
        Fixture fx(10, 4, 1000);
        auto& S = fx.S;
        S.set_t(t);
        S.begin_generation(fx.rng);
        std::vector<double> cand(4);
        std::array<long long, kMoveCount> count{};
        long long perturbed = 0, retries = 0;
        const int n = 200000;
        for (int k = 0; k < n; ++k) {
            const auto info = S.main_candidate(k % 10, fx.rng, cand);
            ++count[static_cast<std::size_t>(info.move)];
            if (info.move == Move::Attack) {
                perturbed += info.strike_perturbed;
                retries += info.retry_components;
            } else {
                EXPECT_FALSE(info.strike_perturbed);
            }
        }
        auto c = [&](Move m) { return count[static_cast<std::size_t>(m)]; };
        expect_fraction(c(Move::LevyPursuit), n, 0.5 * F * 0.5, "Eq. 3a");
        expect_fraction(c(Move::DifferentialPursuit), n, 0.5 * F * 0.5, "Eq. 3b");
        expect_fraction(c(Move::AmbushArchive), n, 0.5 * (1 - F) * 0.5, "Eqs. 5-6");
        expect_fraction(c(Move::AmbushResample), n, 0.5 * (1 - F) * 0.5, "Eq. 8");
        expect_fraction(c(Move::Attack), n, 0.5, "attack");
        EXPECT_EQ(c(Move::Mating) + c(Move::MoveAway) + c(Move::RotateCopy), 0);
        // Eq. 15 applies when r2 < Pf; r2 ~ U, so with probability Pf.
        expect_fraction(perturbed, c(Move::Attack), Pf, "strike perturbation");
        // A component retries (Eq. 14) when q < r2: on average E[r2] = 1/2 of them.
        EXPECT_NEAR(static_cast<double>(retries) / (4.0 * static_cast<double>(c(Move::Attack))), 0.5, 0.01);
    }
}

TEST(MsaMoves, CannibalismBranchProbabilitiesUseTheStaleR2) {
    // Pt = r2_stale (1 - t/T) = 0.8 * 0.7 = 0.56: mating 0.5, move-away 0.5 Pt, rotate-copy 0.5 (1 - Pt).
    Fixture fx(10, 4, 1000);
    auto& S = fx.S;
    S.set_t(300);
    S.begin_generation(fx.rng);
    S.set_stale(0.8, 0.7);
    std::vector<double> cand(4);
    std::array<long long, kMoveCount> count{};
    const int n = 100000;
    for (int k = 0; k < n; ++k) ++count[static_cast<std::size_t>(S.cannibal_candidate(k % 10, fx.rng, cand).move)];
    expect_fraction(count[static_cast<std::size_t>(Move::Mating)], n, 0.5, "Eq. 19");
    expect_fraction(count[static_cast<std::size_t>(Move::MoveAway)], n, 0.5 * 0.56, "Eq. 17");
    expect_fraction(count[static_cast<std::size_t>(Move::RotateCopy)], n, 0.5 * 0.44, "Eq. 20");
    EXPECT_EQ(S.last_r2(), 0.8);  // never redrawn by the cannibalism sweep
}

TEST(MsaMoves, CannibalismWithFreshDraws) {
    // Fresh r2 ~ U: P(r1 < r2 (1 - t/T)) = (1 - t/T) / 2 = 0.35.
    Settings st;
    st.cannibal_draws = CannibalDraws::Fresh;
    Fixture fx(10, 4, 1000, 100, 2024, st);
    auto& S = fx.S;
    S.set_t(300);
    S.begin_generation(fx.rng);
    S.set_stale(0.8, 0.7);
    std::vector<double> cand(4);
    std::array<long long, kMoveCount> count{};
    const int n = 100000;
    for (int k = 0; k < n; ++k) ++count[static_cast<std::size_t>(S.cannibal_candidate(k % 10, fx.rng, cand).move)];
    expect_fraction(count[static_cast<std::size_t>(Move::MoveAway)], n, 0.5 * 0.35, "Eq. 17, fresh r2");
}

// ------------------------------------------------------------------ §5 move shapes

TEST(MsaMoves, RotateCopyIsAScaledCopyOfAnotherRow) {
    // Eq. 20: x_i = x_a1 cos(2 pi l) m for every j, with the stale m.
    Fixture fx(8, 5, 1000);
    auto& S = fx.S;
    S.set_t(200);
    S.begin_generation(fx.rng);
    S.set_stale(0.1, 0.6);  // Pt = 0.08: mostly rotate-copy
    std::vector<double> cand(5);
    int seen = 0;
    for (int k = 0; k < 400; ++k) {
        const int i = k % 8;
        if (S.cannibal_candidate(i, fx.rng, cand).move != Move::RotateCopy) continue;
        ++seen;
        bool found = false;
        for (int a = 0; a < 8 && !found; ++a) {
            if (a == i) continue;
            const double ratio = cand[0] / S.row(a)[0];
            bool all = std::abs(ratio) <= 0.6 + 1e-12;
            for (int j = 1; j < 5; ++j) all = all && std::abs(cand[j] - ratio * S.row(a)[j]) <= 1e-9 * std::abs(cand[j]) + 1e-12;
            found = all;
        }
        EXPECT_TRUE(found) << "candidate " << k << " is no scaled copy of another row";
    }
    EXPECT_GT(seen, 100);
}

TEST(MsaMoves, MatingMixesWithTheScalarFirstComponent) {
    // Eq. 19 (reference): kept component, or z - U (x_ij - z) with z = X[0][0]:
    // on the segment from z to 2z - x_ij. The population lies in [-10, 10] so
    // no component needs repair.
    Fixture fx(8, 6, 1000, 10);
    auto& S = fx.S;
    S.begin_generation(fx.rng);
    std::vector<double> cand(6);
    int mixed = 0, kept = 0;
    const double z = S.row(0)[0];
    for (int k = 0; k < 400; ++k) {
        const int i = 1 + k % 7;
        if (S.cannibal_candidate(i, fx.rng, cand).move != Move::Mating) continue;
        for (int j = 0; j < 6; ++j) {
            const double x = S.row(i)[j];
            if (cand[j] == x) {
                ++kept;
                continue;
            }
            ++mixed;
            const double u = (z - cand[j]) / (x - z);  // cand = z - u (x - z)
            EXPECT_GE(u, -1e-9);
            EXPECT_LE(u, 1 + 1e-9);
        }
    }
    EXPECT_GT(mixed, 300);
    EXPECT_GT(kept, 300);
}

TEST(MsaMoves, StrikeMovesEveryComponentByOneFractionTowardTheBest) {
    // Eqs. 12-13 without retry or perturbation: x' = x + (1/2 + vs)(best - x),
    // one vs = 1/(1 + exp(6 l)) per individual, l in [a2, 1] = [-1, 1] at t = 0.
    Settings st;
    st.a = 0;  // Pf = 0: never perturbed
    Fixture fx(8, 5, 1000, 10, 9, st);  // population in [-10, 10]: no repair needed
    auto& S = fx.S;
    std::vector<double> best(S.best().begin(), S.best().end());
    S.set_t(0);
    S.begin_generation(fx.rng);
    std::vector<double> cand(5);
    int checked = 0;
    const double vs_min = 1 / (1 + std::exp(6.0)), vs_max = 1 / (1 + std::exp(-6.0));
    for (int k = 0; k < 3000; ++k) {
        const int i = 1 + k % 7;  // row 0 holds the best (value 1000)
        const auto info = S.main_candidate(i, fx.rng, cand);
        if (info.move != Move::Attack || info.retry_components != 0) continue;
        EXPECT_FALSE(info.strike_perturbed);
        const double f0 = (cand[0] - S.row(i)[0]) / (best[0] - S.row(i)[0]);
        EXPECT_GE(f0, 0.5 + vs_min - 1e-9);
        EXPECT_LE(f0, 0.5 + vs_max + 1e-9);
        for (int j = 1; j < 5; ++j)
            EXPECT_NEAR((cand[j] - S.row(i)[j]) / (best[j] - S.row(i)[j]), f0, 1e-7);
        ++checked;
    }
    EXPECT_GT(checked, 30);
}

TEST(MsaMoves, ArchiveResamplingIsCentredOnTheArchiveWithinMTimesTheBox) {
    // Eq. 8: x_j = bA_j + (2 r2 - 1) m (lb_j + U (ub_j - lb_j)): the last factor
    // is a box point, so |x_j - bA_j| <= m max(|lb_j|, |ub_j|) = 0.1 * 100 at
    // t = 0.9 T (a width (ub - lb) would allow 20). Archive (row 0) in [-10, 10].
    Fixture fx(8, 6, 1000, 10, 21);
    auto& S = fx.S;
    S.set_t(900);
    S.begin_generation(fx.rng);
    const std::vector<double> bA(S.archive().member(0).begin(), S.archive().member(0).end());
    std::vector<double> cand(6);
    int seen = 0;
    double widest = 0;
    for (int k = 0; k < 4000; ++k) {
        if (S.main_candidate(k % 8, fx.rng, cand).move != Move::AmbushResample) continue;
        ++seen;
        for (int j = 0; j < 6; ++j) widest = std::max(widest, std::abs(cand[j] - bA[j]));
    }
    EXPECT_GT(seen, 200);
    EXPECT_LE(widest, 0.1 * 100 + 1e-9);
    EXPECT_GT(widest, 0.1 * 100 * 0.9);  // and the bound is reached
}

TEST(MsaMoves, StrikeUsesTheBestUpdatedWithinTheSweep) {
    // Steady state (§9): a new best-so-far from select() is the target of the
    // very next strike.
    Settings st;
    st.a = 0;
    Fixture fx(8, 4, 1000, 10, 3, st);
    auto& S = fx.S;
    S.begin_generation(fx.rng);
    const std::vector<double> nb{1.5, -2.5, 3.5, -4.5};
    ASSERT_TRUE(S.select(7, nb, 1.0, fx.rng));
    std::vector<double> cand(4);
    int checked = 0;
    for (int k = 0; k < 3000 && checked < 50; ++k) {
        const int i = k % 7;
        const auto info = S.main_candidate(i, fx.rng, cand);
        if (info.move != Move::Attack || info.retry_components != 0) continue;
        const double f0 = (cand[0] - S.row(i)[0]) / (nb[0] - S.row(i)[0]);
        for (int j = 1; j < 4; ++j) EXPECT_NEAR((cand[j] - S.row(i)[j]) / (nb[j] - S.row(i)[j]), f0, 1e-7);
        ++checked;
    }
    EXPECT_EQ(checked, 50);
}

TEST(MsaMoves, MainSweepRecordsTheStaleR2AndM) {
    // §5 C: m = 1 - t/T of the last main-sweep individual; the cannibalism
    // sweep leaves both unchanged.
    Fixture fx(6, 3, 1000);
    auto& S = fx.S;
    S.set_t(250);
    S.begin_generation(fx.rng);
    std::vector<double> cand(3);
    S.main_candidate(2, fx.rng, cand);
    EXPECT_DOUBLE_EQ(S.last_m(), 0.75);
    const double r2 = S.last_r2();
    EXPECT_GE(r2, 0.0);
    EXPECT_LT(r2, 1.0);
    S.set_t(260);
    for (int i = 0; i < 6; ++i) S.cannibal_candidate(i, fx.rng, cand);
    EXPECT_EQ(S.last_r2(), r2);
    EXPECT_DOUBLE_EQ(S.last_m(), 0.75);
    S.main_candidate(3, fx.rng, cand);
    EXPECT_DOUBLE_EQ(S.last_m(), 0.74);
}

TEST(MsaMoves, LevyMatrixOncePerGenerationScaledByOneTwentieth) {
    // §5 A: RL = 0.05 Lévy(N x D), drawn by begin_generation only.
    Fixture fx(10, 5, 1000);
    auto& S = fx.S;
    Rng copy = fx.rng;
    S.begin_generation(fx.rng);
    const mh::LevyStep levy(1.5);
    for (double r : S.levy_matrix()) EXPECT_EQ(r, 0.05 * levy.step(copy));
    EXPECT_EQ(copy.state(), fx.rng.state());
    EXPECT_EQ(S.levy_matrix().size(), 50u);
    const std::vector<double> rl(S.levy_matrix().begin(), S.levy_matrix().end());
    std::vector<double> cand(5);
    for (int i = 0; i < 10; ++i) S.main_candidate(i, fx.rng, cand);
    EXPECT_TRUE(std::equal(rl.begin(), rl.end(), S.levy_matrix().begin()));
    EXPECT_DOUBLE_EQ(S.a2(), -1.0);  // a2 = -1 - t/T at t = 0
}

TEST(MsaMoves, CandidatesStayInsideTheBox) {
    // Every move ends with the re-sampling of §6, at every stage of the run.
    Fixture fx(8, 5, 1000);
    auto& S = fx.S;
    std::vector<double> cand(5);
    for (double t : {0.0, 400.0, 999.0}) {
        S.set_t(t);
        S.begin_generation(fx.rng);
        S.set_stale(0.5, 1 - t / 1000);
        for (int k = 0; k < 2000; ++k) {
            if (k % 2)
                S.main_candidate(k % 8, fx.rng, cand);
            else
                S.cannibal_candidate(k % 8, fx.rng, cand);
            for (double v : cand) {
                ASSERT_GE(v, -100.0);
                ASSERT_LE(v, 100.0);
            }
        }
    }
}

TEST(MsaMoves, AttackReplaysInTheSpecsOrderOfDraws) {
    // §5 B.1 draws l, bA, (a1, b, c) until pairwise distinct with i, r1, r2,
    // r3, t2; B.2 u >= p; B.4 per component q, then Eq. 14 or Eqs. 12-13 and,
    // if r2 < Pf, Eq. 15 with a fresh U; B.5 repair. Replayed from a copy of
    // the generator at t = 0.3 T (Pf = 0.35, a2 = -1.3), population in [-10, 10].
    Fixture fx(7, 5, 1000, 10, 61);
    auto& S = fx.S;
    S.set_t(300);
    S.begin_generation(fx.rng);
    const std::vector<double> best(S.best().begin(), S.best().end());
    const std::vector<double> bA(S.archive().member(0).begin(), S.archive().member(0).end());
    std::vector<double> cand(5), v(5);
    int checked = 0, perturbed = 0;
    for (int k = 0; k < 4000; ++k) {
        const int i = k % 7;
        Rng copy = fx.rng;
        const auto info = S.main_candidate(i, fx.rng, cand);
        if (info.move != Move::Attack) continue;
        const double l = (-1.3 - 1) * copy.uniform() + 1;
        copy.next();  // bA: randi(1)
        std::size_t a1, b, c;
        const auto I = static_cast<std::size_t>(i);
        do {
            a1 = copy.below(7);
            b = copy.below(7);
            c = copy.below(7);
        } while (a1 == I || b == I || c == I || a1 == b || a1 == c || b == c);
        const double r1 = copy.uniform(), r2 = copy.uniform();
        copy.next();     // r3
        copy.normal();   // t2
        ASSERT_GE(copy.uniform(), 0.5);  // attack
        const double vs = 1 / (1 + std::exp(6 * l));
        for (int j = 0; j < 5; ++j) {
            const double x = S.row(i)[j];
            if (copy.uniform() < r2) {
                v[j] = x + r1 * (S.row(static_cast<int>(a1))[j] - S.row(static_cast<int>(b))[j]);
            } else {
                v[j] = (x + best[j]) / 2 + vs * (best[j] - x);
                if (r2 < 0.35)
                    v[j] += std::exp(2 * l) * std::cos(2 * Rng::kPi * l) * std::abs(v[j] - bA[j]) +
                            (copy.uniform() * 2 - 1) * 200;
            }
        }
        EXPECT_EQ(info.strike_perturbed, r2 < 0.35);
        bool inside = true;
        for (int j = 0; j < 5; ++j) {
            if (v[j] < -100 || v[j] > 100) {
                inside = false;
                copy.next();  // the repair's U
                EXPECT_GE(cand[j], -100);
                EXPECT_LE(cand[j], 100);
            } else {
                EXPECT_NEAR(cand[j], v[j], 1e-12 * (1 + std::abs(v[j])));
            }
        }
        EXPECT_EQ(copy.state(), fx.rng.state());
        perturbed += info.strike_perturbed && inside;
        ++checked;
    }
    EXPECT_GT(checked, 1500);
    EXPECT_GT(perturbed, 50);
}

TEST(MsaMoves, MatingReplaysExactly) {
    // §5 C.1-2: l, r1, r3, q1 < q2, then the binary vector (D uniforms, then D),
    // then per j a fresh U used only where U_j = 0: z - U (x_ij - z), z = X[0][0].
    Fixture fx(6, 5, 1000, 10, 71);
    auto& S = fx.S;
    S.begin_generation(fx.rng);
    std::vector<double> cand(5);
    int checked = 0;
    const double z = S.row(0)[0];
    for (int k = 0; k < 1000; ++k) {
        const int i = 1 + k % 5;
        Rng copy = fx.rng;
        if (S.cannibal_candidate(i, fx.rng, cand).move != Move::Mating) continue;
        for (int q = 0; q < 3; ++q) copy.next();  // l, r1, r3
        const double q1 = copy.uniform(), q2 = copy.uniform();
        ASSERT_LT(q1, q2);
        std::array<double, 5> ua{}, ub{};
        for (auto& u : ua) u = copy.uniform();
        for (auto& u : ub) u = copy.uniform();
        for (int j = 0; j < 5; ++j) {
            const double u = copy.uniform();
            const double x = S.row(i)[j];
            EXPECT_EQ(cand[j], ua[static_cast<std::size_t>(j)] > ub[static_cast<std::size_t>(j)] ? x : z - u * (x - z));
        }
        EXPECT_EQ(copy.state(), fx.rng.state());  // no repair in [-10, 10]
        ++checked;
    }
    EXPECT_GT(checked, 300);
}

// ------------------------------------------------------------------ runs: §2, §8.3

struct RunResult {
    double best;
    Stats stats;
    long long used;
};

RunResult run_msa(const mh::Problem& p, long long max_fes, int n, std::uint64_t seed, Settings s = {}) {
    mh::EvalContext ctx(p, seed, {.max_fes = max_fes, .population = n});
    RunResult r{};
    run(s, ctx, &r.stats);
    ctx.finish();
    r.best = ctx.best_value();
    r.used = ctx.used();
    return r;
}

TEST(MsaRun, SpendsExactlyMaxFesWithEitherMapping) {
    mh::test::ShiftedSphere p(4);
    for (auto mapping : {BudgetMapping::MaxFes, BudgetMapping::MaxFesMinusN})
        for (auto [max_fes, n] : {std::pair{1000LL, 10}, std::pair{1234LL, 17}, std::pair{30LL, 10}, std::pair{7LL, 10}}) {
            Settings s;
            s.mapping = mapping;
            const auto r = run_msa(p, max_fes, n, 4, s);
            EXPECT_EQ(r.used, max_fes);
            long long moves = 0;
            for (auto c : r.stats.moves) moves += c;
            EXPECT_EQ(moves, std::max(0LL, max_fes - n));  // one evaluation per move after the N initial ones
        }
}

TEST(MsaRun, RejectsFewerThanFourIndividuals) {
    mh::test::ShiftedSphere p(3);
    mh::EvalContext ctx(p, 1, {.max_fes = 100, .population = 3});
    EXPECT_THROW(run(Settings{}, ctx), std::invalid_argument);
}

TEST(MsaRun, CannibalismSweepFollowsAboutTwentyPercentOfGenerations) {
    // §8.3: about 20 % of generations have a cannibalism sweep, so about
    // (max_fes - N) / (1.2 N) generations.
    mh::test::ShiftedSphere p(3);
    const auto r = run_msa(p, 200000, 10, 8);
    const auto& st = r.stats;
    expect_fraction(st.cannibal_sweeps, st.generations, 0.2, "cannibalism sweeps per generation");
    EXPECT_NEAR(static_cast<double>(st.generations), (200000.0 - 10) / 12.0, 0.03 * 200000 / 12.0);
    const long long cannibal_moves = st.moves[5] + st.moves[6] + st.moves[7];
    EXPECT_NEAR(static_cast<double>(cannibal_moves), 10.0 * static_cast<double>(st.cannibal_sweeps), 10.0);
}

TEST(MsaRun, SeedSettingRunsAboutEightyTwoGenerations) {
    mh::test::ShiftedSphere p(10);
    double gens = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) gens += static_cast<double>(run_msa(p, 10000, 100, seed).stats.generations);
    EXPECT_NEAR(gens / 5, 82.5, 6);
}

TEST(MsaSanity, OriginSphereIsSolvedToAbout1e26) {
    // §8.3: mean 1.2e-26, worst 8.1e-26 over 10 runs; above 1e-15 means a broken attack or selection.
    Sphere p(10);
    double log_sum = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const double b = run_msa(p, 10000, 100, seed).best;
        EXPECT_LT(b, 1e-15) << "seed " << seed;
        log_sum += std::log10(b);
        std::printf("[ sanity   ] MSA sphere seed %llu: %.3e\n", static_cast<unsigned long long>(seed), b);
    }
    EXPECT_LT(log_sum / 5, -22);
}

TEST(MsaSanity, ShiftedSphereReachesAboutFiveHundredths) {
    // §8.3: 0.067 +- 0.051 (0.021 .. 0.18) over 10 runs; roughly 0.01 to 0.3;
    // far above 1 means a defect. Shift of tests/support (inside [-60, 4]).
    mh::test::ShiftedSphere p(10);
    std::vector<double> v;
    for (std::uint64_t seed = 1; seed <= 7; ++seed) {
        v.push_back(run_msa(p, 10000, 100, seed).best);
        std::printf("[ sanity   ] MSA shifted sphere seed %llu: %.3e\n", static_cast<unsigned long long>(seed), v.back());
        EXPECT_LT(v.back(), 1.0) << "seed " << seed;
    }
    std::sort(v.begin(), v.end());
    EXPECT_GT(v[3], 0.005);
    EXPECT_LT(v[3], 0.3);
}

}  // namespace
