// EEFO (optimizers/eefo.hpp) against ../shared/specs/algorithms/EEFO.md: the
// iteration count (§3), the energy-factor schedule and phase probabilities
// (§5(a), (d), schedule notes), the direction vector (§5(b)), the Z vector
// (§5(e), §7 item 3), move shapes, selection and prey (§5(g)), the budget and
// the sanity numbers (§8.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "optimizers/eefo.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::test::Sphere;

using mh::Rng;
using namespace mh::eefo;

constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_fraction(long long k, long long n, double p, const char* what) {
    const double sd = std::sqrt(p * (1 - p) / static_cast<double>(n));
    EXPECT_NEAR(static_cast<double>(k) / static_cast<double>(n), p, 5 * sd + 1e-12) << what;
}

// ------------------------------------------------------------------ §3 schedules

TEST(EefoSchedules, IterationCount) {
    EXPECT_EQ(iterations(10000, 100), 99);  // exactly 10 000 evaluations
    EXPECT_EQ(iterations(10100, 100), 100);
    EXPECT_EQ(iterations(10099, 100), 99);
    EXPECT_EQ(iterations(1001, 37), 26);
    EXPECT_EQ(iterations(199, 100), 0);
    EXPECT_EQ(iterations(40, 100), 0);
}

TEST(EefoSchedules, EnergyAmplitudeAndExplorationProbability) {
    const double T = 99;
    EXPECT_DOUBLE_EQ(energy_amplitude(1, T), 4 * std::sin(98.0 / 99.0));
    EXPECT_EQ(energy_amplitude(T, T), 0.0);
    // Schedule notes of §5: P(E > 1) = exp(-1/E0) = 0.74, 0.59, 0.35, 0.06 at It = 1, 50, 75, 90.
    const std::array<std::pair<double, double>, 4> notes{{{1, 0.74}, {50, 0.59}, {75, 0.35}, {90, 0.06}}};
    Rng rng(17);
    for (auto [it, p] : notes) {
        const double E0 = energy_amplitude(it, T);
        EXPECT_NEAR(std::exp(-1 / E0), p, 0.006) << "It " << it;
        long long above = 0;
        const int n = 100000;
        for (int k = 0; k < n; ++k) above += energy_factor(E0, rng) > 1.0;
        expect_fraction(above, n, std::exp(-1 / E0), "E > 1");
    }
    for (int k = 0; k < 1000; ++k) EXPECT_EQ(energy_factor(energy_amplitude(T, T), rng), 0.0);
}

TEST(EefoSchedules, EnergyFactorIsE0TimesAnExponentialVariate) {
    Rng rng(3), copy(3);
    double sum = 0;
    const int n = 100000;
    for (int k = 0; k < n; ++k) {
        const double e = energy_factor(2.5, rng);
        EXPECT_EQ(e, 2.5 * -std::log(1 - copy.uniform()));  // u in (0, 1]: one draw
        ASSERT_TRUE(std::isfinite(e));
        sum += e;
    }
    EXPECT_NEAR(sum / n, 2.5, 5 * 2.5 / std::sqrt(n));  // Exp(1) has mean 1 and sd 1
}

TEST(EefoSchedules, ScaleAndCurlingFactors) {
    const double T = 99;
    EXPECT_DOUBLE_EQ(scale_amplitude(1, T), 2 * (std::numbers::e - std::exp(1 / T)));
    EXPECT_NEAR(scale_amplitude(T, T), 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(curling_factor(0.0, 50, T), 1.0);
    EXPECT_DOUBLE_EQ(curling_factor(0.25, 1, T), std::cos(Rng::kPi / 2));  // exponent 0 at It = 1
    EXPECT_DOUBLE_EQ(curling_factor(0.5, 99, T), std::exp(0.5 * -98 / 99) * -1.0);
    for (double r : {0.1, 0.3, 0.7, 0.9}) EXPECT_LE(std::abs(curling_factor(r, 60, T)), 1.0);
}

TEST(EefoSchedules, DirectionCountRunsFromDToTwo) {
    const double T = 99;
    EXPECT_EQ(direction_count(1, T, 10, 0.0), 2);
    EXPECT_EQ(direction_count(1, T, 10, 0.999999), 10);  // ceil(98/99 * 0.999999 * 8 + 2)
    EXPECT_EQ(direction_count(T, T, 10, 0.9), 2);        // exactly 2 at It = T_max
    EXPECT_EQ(direction_count(50, T, 10, 0.5), static_cast<int>(std::ceil(49.0 / 99 * 0.5 * 8 + 2)));
    EXPECT_EQ(direction_count(1, T, 2, 0.7), 2);
    for (int it = 1; it <= 99; ++it)
        for (double u = 0; u < 1; u += 0.01) {
            const int k = direction_count(it, T, 7, u);
            ASSERT_GE(k, 2);
            ASSERT_LE(k, 7);
        }
}

// ------------------------------------------------------------------ §5(d) phase choice

TEST(EefoPhases, TwoDrawChoiceGivesOneThirdTwoNinthsFourNinths) {
    Rng rng(5);
    std::array<long long, kPhaseCount> c{};
    const int n = 300000;
    for (int k = 0; k < n; ++k) {
        Rng before = rng;
        const Phase p = choose_exploitation(PhaseChoice::TwoDraw, rng);
        ++c[static_cast<std::size_t>(p)];
        // Resting costs one draw; migrating and hunting two.
        before.next();
        if (p != Phase::Resting) before.next();
        ASSERT_EQ(before.state(), rng.state());
    }
    EXPECT_EQ(c[0], 0);
    expect_fraction(c[static_cast<std::size_t>(Phase::Resting)], n, 1.0 / 3, "resting");
    expect_fraction(c[static_cast<std::size_t>(Phase::Migrating)], n, 2.0 / 9, "migrating");
    expect_fraction(c[static_cast<std::size_t>(Phase::Hunting)], n, 4.0 / 9, "hunting");
}

TEST(EefoPhases, SingleDrawChoiceGivesOneThirdEach) {
    Rng rng(6);
    std::array<long long, kPhaseCount> c{};
    const int n = 300000;
    for (int k = 0; k < n; ++k) {
        Rng before = rng;
        ++c[static_cast<std::size_t>(choose_exploitation(PhaseChoice::SingleDraw, rng))];
        before.next();
        ASSERT_EQ(before.state(), rng.state());
    }
    for (auto p : {Phase::Resting, Phase::Migrating, Phase::Hunting})
        expect_fraction(c[static_cast<std::size_t>(p)], n, 1.0 / 3, "single draw");
}

// ------------------------------------------------------------------ Search pieces

struct Fixture {
    std::vector<double> lb, ub;
    Settings s;
    Search S;
    Rng rng;
    Fixture(int n, int d, long long t_max, double half_width = 100, std::uint64_t seed = 31, Settings st = {},
            std::vector<double> f = {})
        : lb(static_cast<std::size_t>(d), -100), ub(static_cast<std::size_t>(d), 100), s(st),
          S(s, lb, ub, n, t_max), rng(seed) {
        for (int i = 0; i < n; ++i)
            for (auto& v : S.row(i)) v = rng.uniform(-half_width, half_width);
        S.positions_changed();
        if (f.empty())
            for (int i = 0; i < n; ++i) f.push_back(1000.0 - i);  // the last eel is the prey
        S.set_initial_values(f);
    }
};

TEST(EefoSearch, InitialPreyIsTheLastOfTheMinimaAndACopy) {
    Fixture fx(5, 3, 10, 100, 1, {}, {5, 3, 7, 3, 9});
    EXPECT_EQ(fx.S.best_value(), 3);
    EXPECT_TRUE(std::equal(fx.S.prey().begin(), fx.S.prey().end(), fx.S.row(3).begin()));  // last index wins ties
    EXPECT_NE(fx.S.prey().data(), fx.S.row(3).data());
}

TEST(EefoSearch, GreedyStrictReplacementAndNonStrictPreyUpdate) {
    Fixture fx(5, 3, 10, 100, 1, {}, {5, 3, 7, 3, 9});
    auto& S = fx.S;
    const std::vector<double> a{1, 2, 3}, b{4, 5, 6}, c{7, 8, 9};
    EXPECT_FALSE(S.select(2, a, 7.0));  // equal: not replaced
    EXPECT_FALSE(S.select(2, a, kInf));
    EXPECT_FALSE(S.select(2, a, std::nan("")));
    EXPECT_EQ(S.fitness(2), 7.0);
    EXPECT_TRUE(S.select(2, a, 4.0));  // replaced, not the prey
    EXPECT_EQ(S.fitness(2), 4.0);
    EXPECT_TRUE(std::equal(a.begin(), a.end(), S.row(2).begin()));
    EXPECT_EQ(S.best_value(), 3.0);
    EXPECT_TRUE(S.select(0, b, 3.0));  // ties the prey: the prey moves (<=)
    EXPECT_TRUE(std::equal(b.begin(), b.end(), S.prey().begin()));
    EXPECT_TRUE(S.select(4, c, 1.0));
    EXPECT_EQ(S.best_value(), 1.0);
    EXPECT_TRUE(std::equal(c.begin(), c.end(), S.prey().begin()));
}

TEST(EefoSearch, MeanFollowsReplacements) {
    Fixture fx(4, 2, 10);
    auto& S = fx.S;
    auto mean_of = [&] {
        std::vector<double> m(2, 0.0);
        for (int k = 0; k < 4; ++k)
            for (int d = 0; d < 2; ++d) m[d] += S.row(k)[d];
        for (auto& v : m) v /= 4;
        return m;
    };
    auto m0 = mean_of();
    EXPECT_TRUE(std::equal(m0.begin(), m0.end(), S.mean().begin()));
    const std::vector<double> x{50, -50};
    ASSERT_TRUE(S.select(1, x, -1.0));
    auto m1 = mean_of();
    EXPECT_TRUE(std::equal(m1.begin(), m1.end(), S.mean().begin()));
    EXPECT_NE(m0, m1);
}

TEST(EefoSearch, ZVectorDirectAndNormalisingForms) {
    // Dimension 0 and 2 share [-100, 100]; dimension 1 is [0, 1].
    for (auto form : {ZForm::Direct, ZForm::Normalising}) {
        const std::vector<double> lb{-100, 0, -100}, ub{100, 1, 100};
        Settings st;
        st.z_form = form;
        Search S(st, lb, ub, 3, 10);
        const std::vector<double> rows{10, 0.25, -30, 1e-15, 0.5, 70, -5, 0.75, 1};
        std::copy(rows.begin(), rows.end(), S.row(0).begin());
        S.positions_changed();
        Rng rng(8);
        for (int k = 0; k < 200; ++k) {
            Rng copy = rng;
            const auto rn = copy.below(3);
            const auto rd = copy.below(3);
            const auto Z = S.make_z(rng);
            ASSERT_EQ(rng.state(), copy.state());  // two draws: rn, then rd
            const double v = rows[rn * 3 + rd];
            const double z = (v - lb[rd]) / (ub[rd] - lb[rd]);
            for (std::size_t d = 0; d < 3; ++d) {
                const bool same = lb[d] == lb[rd] && ub[d] == ub[rd];
                if (form == ZForm::Direct && same)
                    EXPECT_EQ(Z[d], v);  // no cancellation: 1e-15 stays 1e-15
                else
                    EXPECT_EQ(Z[d], lb[d] + z * (ub[d] - lb[d]));
            }
        }
    }
    // The cancellation of §7 item 3: the normalising form turns 1e-15 into the box centre.
    EXPECT_EQ(-100 + ((1e-15 + 100) / 200.0) * 200, 0.0);
}

TEST(EefoSearch, DirectionVectorHasKOnes) {
    Fixture fx(6, 9, 40);
    auto& S = fx.S;
    std::vector<double> cand(9);
    for (long long it : {1LL, 20LL, 40LL}) {
        S.begin_iteration(it);
        for (int k = 0; k < 200; ++k) {
            Rng copy = fx.rng;
            copy.next();  // E
            const int expected = direction_count(static_cast<double>(it), 40, 9, copy.uniform());
            S.candidate(k % 6, fx.rng, cand);
            int ones = 0;
            for (auto b : S.direction()) ones += b;
            EXPECT_EQ(ones, expected);
            if (it == 40) {
                EXPECT_EQ(ones, 2);
            }
        }
    }
    // D = 1: B = (1) and no draws for it.
    Fixture one(4, 1, 10);
    one.S.begin_iteration(1);
    std::vector<double> c1(1);
    one.S.candidate(0, one.rng, c1);
    EXPECT_EQ(one.S.direction()[0], 1);
}

TEST(EefoSearch, InteractingMovesOnlyTheDirectionComponents) {
    // With equal values no partner is strictly better: v = x_i + n1 B ⊙ (target - x_j),
    // so the components with B_d = 0 stay those of x_i.
    Fixture fx(6, 8, 100, 100, 4, {}, std::vector<double>(6, 1.0));
    auto& S = fx.S;
    S.begin_iteration(1);  // P(E > 1) = 0.74
    std::vector<double> cand(8);
    int interacting = 0;
    for (int k = 0; k < 500; ++k) {
        const int i = k % 6;
        if (S.candidate(i, fx.rng, cand) != Phase::Interacting) continue;
        ++interacting;
        EXPECT_GT(S.energy(), 1.0);
        for (int d = 0; d < 8; ++d)
            if (!S.direction()[static_cast<std::size_t>(d)]) {
                EXPECT_EQ(cand[d], S.row(i)[d]);
            }
    }
    EXPECT_GT(interacting, 300);
}

TEST(EefoSearch, LastIterationHuntingAndRestingShapes) {
    // At It = T_max: E0 = 0 (never interacting) and α = β = 0, so
    // hunting: v = prey + η (prey - c x_i), resting: v = Z + n2 (Z - c x_i)
    // with Z a constant vector. Population in [-10, 10]: no repair.
    Fixture fx(6, 5, 50, 10, 12);
    auto& S = fx.S;
    S.begin_iteration(50);
    const std::vector<double> prey(S.prey().begin(), S.prey().end());
    std::vector<double> cand(5);
    std::array<int, kPhaseCount> seen{};
    for (int k = 0; k < 600; ++k) {
        const int i = k % 5;  // not the prey (eel 5)
        const auto xi = S.row(i);
        const Phase p = S.candidate(i, fx.rng, cand);
        ++seen[static_cast<std::size_t>(p)];
        ASSERT_NE(p, Phase::Interacting);
        if (p == Phase::Hunting) {
            // c = 0: (v - prey) / prey constant; c = 1: (v - prey) / (prey - x_i) constant.
            auto constant = [&](auto den) {
                const double r0 = (cand[0] - prey[0]) / den(0);
                for (int d = 1; d < 5; ++d)
                    if (std::abs((cand[d] - prey[d]) / den(d) - r0) > 1e-9) return false;
                return std::abs(r0) <= 1.0;  // |η| <= 1
            };
            EXPECT_TRUE(constant([&](int d) { return prey[d]; }) ||
                        constant([&](int d) { return prey[d] - xi[d]; }));
        } else if (p == Phase::Resting) {
            // c = 0: all components equal; c = 1: v affine in x_i with slope -n2.
            bool equal = true;
            for (int d = 1; d < 5; ++d) equal = equal && cand[d] == cand[0];
            bool affine = true;
            const double slope = (cand[1] - cand[0]) / (xi[1] - xi[0]);
            for (int d = 2; d < 5; ++d)
                affine = affine && std::abs((cand[d] - cand[0]) / (xi[d] - xi[0]) - slope) < 1e-9;
            EXPECT_TRUE(equal || affine);
        }
    }
    EXPECT_GT(seen[static_cast<std::size_t>(Phase::Hunting)], 150);
    EXPECT_GT(seen[static_cast<std::size_t>(Phase::Resting)], 100);
    EXPECT_GT(seen[static_cast<std::size_t>(Phase::Migrating)], 60);
}

TEST(EefoSearch, MigratingUsesTheAbsoluteLevyStepScaledByOneHundredth) {
    // At It = T_max (α = β = 0): R = Z, H_r = prey, so
    // v = -r5 Z + r6 prey - L ⊙ (prey - x_i) with L_d = 0.01 |Lévy_d| >= 0.
    // The draws after the phase choice are rn, rd, r, r', D Lévy steps, r5, r6.
    Fixture fx(6, 4, 30, 10, 44);
    auto& S = fx.S;
    S.begin_iteration(30);
    const std::vector<double> prey(S.prey().begin(), S.prey().end());
    const mh::LevyStep levy(1.5);
    std::vector<double> cand(4);
    int checked = 0;
    for (int k = 0; k < 3000 && checked < 40; ++k) {
        const int i = k % 5;
        Rng copy = fx.rng;
        if (S.candidate(i, fx.rng, cand) != Phase::Migrating) continue;
        // Replay the draws: E, k and the permutation of B, the two-draw choice.
        copy.next();
        copy.next();
        for (int q = 4; q > 1; --q) copy.below(static_cast<std::size_t>(q));
        copy.next();
        copy.next();
        const auto rn = copy.below(6);
        const auto rd = copy.below(4);
        copy.next();  // r (α = 0)
        copy.next();  // r' (β = 0)
        std::array<double, 4> L{};
        for (auto& l : L) l = 0.01 * std::abs(levy.step(copy));
        const double r5 = copy.uniform(), r6 = copy.uniform();
        const double z = S.row(static_cast<int>(rn))[rd];
        bool repaired = false;
        for (int d = 0; d < 4; ++d) {
            const double v = -r5 * z + r6 * prey[d] - L[static_cast<std::size_t>(d)] * (prey[d] - S.row(i)[d]);
            if (v < -100 || v > 100) {
                repaired = true;
                continue;
            }
            EXPECT_NEAR(cand[d], v, 1e-12 * (1 + std::abs(v)));
        }
        if (!repaired) {
            EXPECT_EQ(copy.state(), fx.rng.state());
        }
        ++checked;
    }
    EXPECT_EQ(checked, 40);
}

TEST(EefoSearch, InteractingWithARandomPointPerDimensionOrScalar) {
    // Equal values (no partner strictly better): v = x_i + n1 B ⊙ (xr - x_j),
    // with xr_d = lb_d + u_d (ub_d - lb_d), one u per dimension (reference) or
    // one u for all (§7 item 5). Replays the draws: E, k, the permutation of B,
    // j, n1, p, then xr.
    for (auto mode : {RandomPoint::PerDimension, RandomPoint::Scalar}) {
        Settings st;
        st.random_point = mode;
        Fixture fx(5, 6, 100, 10, 3, st, std::vector<double>(5, 1.0));
        auto& S = fx.S;
        S.begin_iteration(1);
        std::vector<double> cand(6);
        int checked = 0;
        for (int k = 0; k < 600; ++k) {
            const int i = k % 5;
            Rng copy = fx.rng;
            if (S.candidate(i, fx.rng, cand) != Phase::Interacting) continue;
            copy.next();  // E
            copy.next();  // k
            for (int q = 6; q > 1; --q) copy.below(static_cast<std::size_t>(q));
            auto j = static_cast<int>(copy.below(4));
            if (j >= i) ++j;
            const double n1 = copy.normal();
            if (copy.uniform() > 0.5) continue;  // the mean, not xr
            std::vector<double> xr(6);
            const double r = mode == RandomPoint::Scalar ? copy.uniform() : 0.0;
            for (auto& v : xr) v = -100 + (mode == RandomPoint::Scalar ? r : copy.uniform()) * 200;
            std::vector<double> v(6);
            bool inside = true;
            for (int d = 0; d < 6; ++d) {
                v[d] = S.row(i)[d] + n1 * S.direction()[static_cast<std::size_t>(d)] * (xr[d] - S.row(j)[d]);
                inside = inside && v[d] >= -100 && v[d] <= 100;
            }
            if (!inside) continue;  // repaired components: not checked here
            for (int d = 0; d < 6; ++d) EXPECT_EQ(cand[d], v[d]);
            EXPECT_EQ(copy.state(), fx.rng.state());  // no draw left unaccounted
            ++checked;
        }
        EXPECT_GT(checked, 50);
    }
}

TEST(EefoSearch, RestingAndHuntingReplayExactly) {
    // §5(e) at It = 10 of 30, replaying the draws of §9 item 2 in the order of
    // §5: E, k, permutation, s1 (, s2), then
    //   resting: r2 (α), rn, rd, n2, c:  R = Z + α |Z - prey|, v = R + n2 (R - c x_i);
    //   hunting: r3 (β), r4 (η), c:      H = prey + β |x̄ - prey|, v = H + η (H - c x_i).
    // Population in [-10, 10], so the few repaired candidates are skipped.
    Fixture fx(6, 4, 30, 10, 52);
    auto& S = fx.S;
    S.begin_iteration(10);
    const double amp = 2 * (std::numbers::e - std::exp(10.0 / 30));
    const std::vector<double> prey(S.prey().begin(), S.prey().end());
    std::vector<double> mean(4, 0.0);
    for (int k = 0; k < 6; ++k)
        for (int d = 0; d < 4; ++d) mean[d] += S.row(k)[d] / 6;
    std::vector<double> cand(4), v(4);
    std::array<int, kPhaseCount> checked{};
    for (int k = 0; k < 3000; ++k) {
        const int i = k % 5;
        Rng copy = fx.rng;
        const Phase p = S.candidate(i, fx.rng, cand);
        if (p != Phase::Resting && p != Phase::Hunting) continue;
        const double E = energy_amplitude(10, 30) * -std::log(1 - copy.uniform());
        ASSERT_LE(E, 1.0);
        copy.next();  // k
        for (int q = 4; q > 1; --q) copy.below(static_cast<std::size_t>(q));
        const double s1 = copy.uniform();
        if (p == Phase::Resting) {
            ASSERT_LT(s1, 1.0 / 3);
            const double alpha = amp * std::sin(2 * Rng::kPi * copy.uniform());
            const auto rn = copy.below(6);
            const auto rd = copy.below(4);
            const double z = S.row(static_cast<int>(rn))[rd];
            const double n2 = copy.normal();
            const double c = copy.uniform() < 0.5 ? 0.0 : 1.0;
            for (int d = 0; d < 4; ++d) {
                const double R = z + alpha * std::abs(z - prey[d]);
                v[d] = R + n2 * (R - c * S.row(i)[d]);
            }
        } else {
            ASSERT_GE(s1, 1.0 / 3);
            ASSERT_LE(copy.uniform(), 2.0 / 3);  // s2
            const double beta = amp * std::sin(2 * Rng::kPi * copy.uniform());
            const double r4 = copy.uniform();
            const double eta = std::exp(r4 * (1.0 - 10) / 30) * std::cos(2 * Rng::kPi * r4);
            const double c = copy.uniform() < 0.5 ? 0.0 : 1.0;
            for (int d = 0; d < 4; ++d) {
                const double H = prey[d] + beta * std::abs(mean[d] - prey[d]);
                v[d] = H + eta * (H - c * S.row(i)[d]);
            }
        }
        if (!std::all_of(v.begin(), v.end(), [](double x) { return x >= -100 && x <= 100; })) continue;
        for (int d = 0; d < 4; ++d) EXPECT_NEAR(cand[d], v[d], 1e-12 * (1 + std::abs(v[d])));
        EXPECT_EQ(copy.state(), fx.rng.state());
        ++checked[static_cast<std::size_t>(p)];
    }
    EXPECT_GT(checked[static_cast<std::size_t>(Phase::Resting)], 100);
    EXPECT_GT(checked[static_cast<std::size_t>(Phase::Hunting)], 100);
}

TEST(EefoSearch, SequentialRunKeepsValuesMonotoneAndThePreyTheBestEver) {
    // §8.2 monotonicity, §6: the prey always equals the minimum over all evaluations.
    mh::test::ShiftedSphere p(5);
    mh::EvalContext ctx(p, 9, {.max_fes = 3000, .population = 20});
    Settings st;
    const long long t_max = iterations(3000, 20);
    Search S(st, ctx.lower(), ctx.upper(), 20, t_max);
    S.initialise_positions(ctx.rng());
    std::vector<double> f(20), cand(5);
    ctx.evaluate_batch(S.positions(), f);
    S.set_initial_values(f);
    EXPECT_EQ(S.best_value(), ctx.best_value());
    for (long long it = 1; it <= t_max; ++it) {
        S.begin_iteration(it);
        for (int i = 0; i < 20; ++i) {
            const double before = S.fitness(i), best_before = S.best_value();
            S.candidate(i, ctx.rng(), cand);
            for (double v : cand) {
                ASSERT_GE(v, -100);
                ASSERT_LE(v, 100);
            }
            S.select(i, cand, ctx.evaluate(cand));
            ASSERT_LE(S.fitness(i), before);
            ASSERT_LE(S.best_value(), best_before);
            ASSERT_EQ(S.best_value(), ctx.best_value());
        }
    }
    EXPECT_EQ(ctx.used(), 3000);
    EXPECT_EQ(p.evaluate(S.prey()), S.best_value());
}

// ------------------------------------------------------------------ runs


struct RunResult {
    double best;
    Stats stats;
    long long used;
};

RunResult run_eefo(const mh::Problem& p, long long max_fes, int n, std::uint64_t seed, Settings s = {}) {
    mh::EvalContext ctx(p, seed, {.max_fes = max_fes, .population = n});
    RunResult r{};
    run(s, ctx, &r.stats);
    ctx.finish();
    r.best = ctx.best_value();
    r.used = ctx.used();
    return r;
}

TEST(EefoRun, SpendsNPlusNTimesTMax) {
    mh::test::ShiftedSphere p(4);
    for (auto update : {Update::Sequential, Update::Synchronous})
        for (auto [max_fes, n] : {std::pair{10000LL, 100}, std::pair{1001LL, 37}, std::pair{150LL, 100}, std::pair{40LL, 100}}) {
            Settings s;
            s.update = update;
            const auto r = run_eefo(p, max_fes, n, 2, s);
            const long long t_max = iterations(max_fes, n);
            EXPECT_EQ(r.used, std::min<long long>(max_fes, n + n * t_max)) << max_fes << " " << n;
            EXPECT_EQ(r.stats.iterations, t_max);
            long long moves = 0;
            for (auto c : r.stats.phases) moves += c;
            EXPECT_EQ(moves, n * t_max);
        }
}

TEST(EefoRun, SynchronousUpdateIsADifferentAlgorithmWithTheSameBudget) {
    mh::test::ShiftedSphere p(10);
    Settings sync;
    sync.update = Update::Synchronous;
    const auto a = run_eefo(p, 10000, 100, 1);
    const auto b = run_eefo(p, 10000, 100, 1, sync);
    EXPECT_EQ(a.used, b.used);
    EXPECT_NE(a.best, b.best);
    EXPECT_LT(b.best, 5.0);
}

TEST(EefoRun, RejectsASingleEel) {
    mh::test::ShiftedSphere p(3);
    mh::EvalContext ctx(p, 1, {.max_fes = 100, .population = 1});
    EXPECT_THROW(run(Settings{}, ctx), std::invalid_argument);
}

TEST(EefoRun, PhaseStatisticsFollowTheSchedule) {
    // §8.2: interacting moves per iteration follow exp(-1/E0(It)); among
    // exploitation moves 1/3 resting, 2/9 migrating, 4/9 hunting (default).
    mh::test::ShiftedSphere p(10);
    std::vector<long long> inter(99, 0);
    std::array<long long, kPhaseCount> phases{};
    const int runs = 4;
    for (int seed = 1; seed <= runs; ++seed) {
        const auto r = run_eefo(p, 10000, 100, static_cast<std::uint64_t>(seed));
        ASSERT_EQ(r.stats.interacting_per_iteration.size(), 99u);
        for (std::size_t k = 0; k < 99; ++k) inter[k] += r.stats.interacting_per_iteration[k];
        for (int q = 0; q < kPhaseCount; ++q) phases[static_cast<std::size_t>(q)] += r.stats.phases[static_cast<std::size_t>(q)];
    }
    double expected = 0, var = 0;
    for (int it = 1; it <= 99; ++it) {
        const double E0 = energy_amplitude(it, 99);
        const double q = E0 > 0 ? std::exp(-1 / E0) : 0.0;
        expected += q * 100 * runs;
        var += q * (1 - q) * 100 * runs;
        if (it == 1 || it == 50 || it == 75 || it == 90)
            expect_fraction(inter[static_cast<std::size_t>(it - 1)], 100 * runs, q, "interacting at one iteration");
    }
    EXPECT_EQ(inter[98], 0);  // E0 = 0 at It = T_max
    EXPECT_NEAR(static_cast<double>(phases[0]), expected, 5 * std::sqrt(var));
    const long long exploit = phases[1] + phases[2] + phases[3];
    expect_fraction(phases[static_cast<std::size_t>(Phase::Resting)], exploit, 1.0 / 3, "resting");
    expect_fraction(phases[static_cast<std::size_t>(Phase::Migrating)], exploit, 2.0 / 9, "migrating");
    expect_fraction(phases[static_cast<std::size_t>(Phase::Hunting)], exploit, 4.0 / 9, "hunting");
}

TEST(EefoSanity, OriginSphere) {
    // §8.2: median about 3e-64, range 2e-72 .. 1e-57, < 1e-40 in every run.
    Sphere p(10);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const double b = run_eefo(p, 10000, 100, seed).best;
        std::printf("[ sanity   ] EEFO sphere seed %llu: %.3e\n", static_cast<unsigned long long>(seed), b);
        EXPECT_LT(b, 1e-40) << "seed " << seed;
        EXPECT_GT(b, 0.0) << "exactly 0 is the cancellation symptom of §7 item 3";
    }
}

TEST(EefoSanity, OriginSphereWithTheNormalisingZFormHitsExactlyZero) {
    // §8.2: with the normalising Z form every run reaches exactly 0.
    Sphere p(10);
    Settings s;
    s.z_form = ZForm::Normalising;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) EXPECT_EQ(run_eefo(p, 10000, 100, seed, s).best, 0.0);
}

TEST(EefoSanity, ShiftedSphere) {
    // §8.2: median about 2e-2, range 1e-3 .. 0.3, < 5 in every run (the
    // spec's shift differs from tests/support's; both lie well inside the box).
    mh::test::ShiftedSphere p(10);
    for (auto choice : {PhaseChoice::TwoDraw, PhaseChoice::SingleDraw}) {
        Settings s;
        s.phase_choice = choice;
        std::vector<double> v;
        for (std::uint64_t seed = 1; seed <= 7; ++seed) {
            v.push_back(run_eefo(p, 10000, 100, seed, s).best);
            std::printf("[ sanity   ] EEFO %s shifted sphere seed %llu: %.3e\n",
                        choice == PhaseChoice::TwoDraw ? "two-draw" : "single-draw",
                        static_cast<unsigned long long>(seed), v.back());
            EXPECT_LT(v.back(), 5.0);
        }
        std::sort(v.begin(), v.end());
        EXPECT_GT(v[3], 1e-4);
        EXPECT_LT(v[3], 0.5);
    }
}

TEST(EefoSanity, TheSpecsShiftedSphere) {
    // §8.2 with its own shift: two-draw median about 2e-2, range 1e-3 .. 0.3,
    // < 5 in every run. (Measured over 30 seeds: median 1.2e-2, range
    // 2.8e-4 .. 0.25; single-draw median 8.5e-2, spec 5e-2.)
    mh::test::SpecSphere p(10, true);
    std::vector<double> v;
    for (std::uint64_t seed = 1; seed <= 9; ++seed) {
        v.push_back(run_eefo(p, 10000, 100, seed).best);
        EXPECT_LT(v.back(), 5.0) << "seed " << seed;
    }
    std::sort(v.begin(), v.end());
    std::printf("[ sanity   ] EEFO spec shifted sphere, 9 seeds: min %.3e median %.3e max %.3e\n", v[0], v[4], v[8]);
    EXPECT_GT(v[4], 1e-3);
    EXPECT_LT(v[4], 0.3);
}

}  // namespace
