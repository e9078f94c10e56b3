// AHA (optimizers/aha.cpp) against ../shared/specs/algorithms/AHA.md: the
// visit table (guided, territorial and migration foraging, by hand and
// against a brute-force table), target selection, flight directions,
// SpaceBound, the scalar Gaussians, migration timing, the iteration count and
// the sanity numbers of section 8.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "optimizers/aha.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::aha::VisitTable;

// Row i as a vector, -1 standing for the excluded diagonal.
std::vector<long long> row(const VisitTable& vt, int i) {
    std::vector<long long> r;
    for (int j = 0; j < vt.size(); ++j) r.push_back(j == i ? -1 : vt.at(i, j));
    return r;
}

void expect_table(const VisitTable& vt, const std::vector<std::vector<long long>>& want) {
    for (int i = 0; i < vt.size(); ++i) {
        EXPECT_EQ(row(vt, i), want[static_cast<std::size_t>(i)]) << "row " << i;
        long long m = -1;  // the cached row maximum equals the brute-force one
        for (int j = 0; j < vt.size(); ++j)
            if (j != i) m = std::max<long long>(m, vt.at(i, j));
        EXPECT_EQ(vt.row_max(i), m) << "row " << i;
    }
}

TEST(AhaVisitTable, GuidedTerritorialAndMigrationUpdatesByHand) {
    VisitTable vt(4);
    expect_table(vt, {{-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, -1}});
    const std::vector<double> fit{5, 3, 1, 2};

    // All entries equal: the target is the other source with the best fitness.
    EXPECT_EQ(vt.target(0, fit), 2);
    // Guided, no improvement: row +1, target reset to 0.
    vt.after_guided(0, 2, false);
    expect_table(vt, {{-1, 1, 0, 1}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, -1}});
    // Ties at the maximum 1 between sources 1 (f = 3) and 3 (f = 2): source 3.
    EXPECT_EQ(vt.target(0, fit), 3);

    // Guided success of 1 towards 0: row 1 +1, VT[1][0] = 0, then column 1 =
    // each row's max (including its old column-1 entry) + 1.
    vt.after_guided(1, 0, true);
    expect_table(vt, {{-1, 2, 0, 1}, {0, -1, 1, 1}, {0, 1, -1, 0}, {0, 1, 0, -1}});

    // Territorial failure of 2: row +1, no zero-setting.
    vt.after_territorial(2, false);
    expect_table(vt, {{-1, 2, 0, 1}, {0, -1, 1, 1}, {1, 2, -1, 1}, {0, 1, 0, -1}});

    // Territorial success of 3: row +1, then column 3.
    vt.after_territorial(3, true);
    expect_table(vt, {{-1, 2, 0, 3}, {0, -1, 1, 2}, {1, 2, -1, 3}, {1, 2, 1, -1}});

    // Migration of 1: row +1, then column 1.
    vt.after_migration(1);
    expect_table(vt, {{-1, 4, 0, 3}, {1, -1, 2, 3}, {1, 4, -1, 3}, {1, 3, 1, -1}});
}

TEST(AhaVisitTable, TargetTieBreakSmallestIndexAmongEqualFitness) {
    VisitTable vt(5);
    vt.set(2, 0, 7);
    vt.set(2, 3, 7);
    vt.set(2, 4, 7);
    EXPECT_EQ(vt.target(2, std::vector<double>{4, 0, 0, 4, 4}), 0);  // 1 (f = 0) is not at the max
    EXPECT_EQ(vt.target(2, std::vector<double>{4, 0, 0, 1, 4}), 3);
}

// The reference's table semantics written out directly (O(N^2)), for a
// randomised comparison with VisitTable.
struct BruteTable {
    int n;
    std::vector<std::vector<long long>> v;
    explicit BruteTable(int n_) : n(n_), v(static_cast<std::size_t>(n_), std::vector<long long>(static_cast<std::size_t>(n_), 0)) {}
    long long max_row(int k) const {
        long long m = -1;
        for (int l = 0; l < n; ++l)
            if (l != k) m = std::max(m, v[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)]);
        return m;
    }
    void plus_row(int i) {
        for (int j = 0; j < n; ++j)
            if (j != i) ++v[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    }
    void column(int i) {
        std::vector<long long> m(static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k) m[static_cast<std::size_t>(k)] = max_row(k);
        for (int k = 0; k < n; ++k)
            if (k != i) v[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = m[static_cast<std::size_t>(k)] + 1;
    }
};

TEST(AhaVisitTable, MatchesTheBruteForceTableOnRandomOperations) {
    const int n = 6;
    VisitTable vt(n);
    BruteTable bt(n);
    mh::Rng rng(99);
    for (int step = 0; step < 500; ++step) {
        const int i = static_cast<int>(rng.below(n));
        const bool ok = rng.uniform() < 0.4;
        switch (rng.below(3)) {
            case 0: {
                int tar = static_cast<int>(rng.below(n - 1));
                if (tar >= i) ++tar;
                vt.after_guided(i, tar, ok);
                bt.plus_row(i);
                bt.v[static_cast<std::size_t>(i)][static_cast<std::size_t>(tar)] = 0;
                if (ok) bt.column(i);
                break;
            }
            case 1:
                vt.after_territorial(i, ok);
                bt.plus_row(i);
                if (ok) bt.column(i);
                break;
            default:
                vt.after_migration(i);
                bt.plus_row(i);
                bt.column(i);
        }
        for (int k = 0; k < n; ++k) {
            ASSERT_EQ(vt.row_max(k), bt.max_row(k)) << "step " << step;
            for (int j = 0; j < n; ++j)
                if (j != k) {
                    ASSERT_EQ(vt.at(k, j), bt.v[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)]);
                }
        }
    }
}

TEST(AhaBudget, IterationCountAndMigrationSchedule) {
    EXPECT_EQ(mh::aha::iterations(10000, 100), 99);
    EXPECT_EQ(mh::aha::evaluations(99, 100), 10000);
    EXPECT_EQ(mh::aha::iterations(10100, 100), 100);
    EXPECT_EQ(mh::aha::iterations(100, 100), 0);
    EXPECT_EQ(mh::aha::iterations(40, 100), 0);
    // N = 2: migration every 4 iterations costs one evaluation each.
    EXPECT_EQ(mh::aha::evaluations(8, 2), 2 + 16 + 2);
    EXPECT_EQ(mh::aha::iterations(20, 2), 8);
    EXPECT_EQ(mh::aha::iterations(19, 2), 7);  // 8 iterations would need 20
    EXPECT_FALSE(mh::aha::is_migration_iteration(100, 100));
    EXPECT_FALSE(mh::aha::is_migration_iteration(199, 100));
    EXPECT_TRUE(mh::aha::is_migration_iteration(200, 100));
    EXPECT_TRUE(mh::aha::is_migration_iteration(400, 100));
}

TEST(AhaFlight, DirectionVectorsAtAFixedRandomState) {
    for (std::size_t d : {1u, 2u, 3u, 10u}) {
        int kinds[3] = {0, 0, 0};
        mh::Rng rng(1234 + d), replay(1234 + d);
        std::vector<double> dv(d);
        for (int rep = 0; rep < 3000; ++rep) {
            const auto kind = mh::aha::direction(rng, dv);
            // Replay §5.1(a): r; diagonal: permutation then u; axial: u.
            std::vector<double> want(d, 0.0);
            const double r = replay.uniform();
            if (r < 1.0 / 3.0) {
                ASSERT_EQ(kind, mh::aha::Flight::Diagonal);
                const auto p = replay.permutation(static_cast<int>(d));
                const double u = replay.uniform_open();
                const auto dd = static_cast<double>(d);
                const auto k = static_cast<std::size_t>(d >= 3 ? std::ceil(u * (dd - 2) + 1) : std::ceil(u * (dd - 1) + 1));
                if (d >= 3) {
                    EXPECT_GE(k, 2u);
                    EXPECT_LE(k, d - 1);
                } else {
                    EXPECT_EQ(k, d);  // D = 2: both; D = 1: the one
                }
                for (std::size_t j = 0; j < k; ++j) want[static_cast<std::size_t>(p[j])] = 1;
                ++kinds[0];
            } else if (r > 2.0 / 3.0) {
                ASSERT_EQ(kind, mh::aha::Flight::Omnidirectional);
                std::fill(want.begin(), want.end(), 1.0);
                ++kinds[2];
            } else {
                ASSERT_EQ(kind, mh::aha::Flight::Axial);
                const double u = replay.uniform_open();
                want[static_cast<std::size_t>(std::ceil(u * static_cast<double>(d))) - 1] = 1;
                ++kinds[1];
            }
            ASSERT_EQ(dv, want);
            ASSERT_EQ(rng.state(), replay.state());
        }
        for (int c : kinds) EXPECT_NEAR(c / 3000.0, 1.0 / 3.0, 0.04) << "D = " << d;
    }
}

TEST(AhaSpaceBound, ResamplesOnlyViolatingComponentsFromAFullDraw) {
    const std::vector<double> lb{-100, -100, -100, 0}, ub{100, 100, 100, 1};
    std::vector<double> v{150, 5, -101, 1};  // 1 is on the bound: kept
    mh::Rng rng(3), replay(3);
    mh::aha::space_bound(rng, v, lb, ub);
    std::vector<double> u(4);
    for (auto& x : u) x = replay.uniform();  // D uniforms always drawn
    EXPECT_EQ(v[0], -100 + u[0] * 200);
    EXPECT_EQ(v[1], 5);
    EXPECT_EQ(v[2], -100 + u[2] * 200);
    EXPECT_EQ(v[3], 1);
    EXPECT_EQ(rng.state(), replay.state());
}

// Whether cand = base + c Dv dir with one scalar c for all components with
// Dv = 1, allowing for components that SpaceBound re-sampled (those whose
// base + c dir left [lo, hi]); components with Dv = 0 must equal base. Also
// returns how many Dv = 1 components were inside, hence checked.
std::pair<bool, int> one_scalar(const std::vector<double>& base, const std::vector<double>& dir,
                                const std::vector<double>& dv, const std::vector<double>& cand, double lo, double hi) {
    for (std::size_t j = 0; j < base.size(); ++j)
        if (dv[j] == 0 && cand[j] != base[j]) return {false, 0};
    std::vector<double> c;
    for (std::size_t j = 0; j < base.size(); ++j) c.push_back(dv[j] == 0 ? NAN : (cand[j] - base[j]) / dir[j]);
    for (double b : c) {
        if (std::isnan(b)) continue;
        bool fits = true;
        int inside = 0;
        for (std::size_t k = 0; k < base.size() && fits; ++k) {
            if (dv[k] == 0) continue;
            const double unrepaired = base[k] + b * dir[k];
            if (unrepaired < lo || unrepaired > hi) continue;  // re-sampled by SpaceBound
            ++inside;
            fits = std::abs(c[k] - b) <= 1e-9 * (1 + std::abs(b));
        }
        if (fits && inside > 0) return {true, inside};
    }
    bool all_out = true;  // every Dv = 1 component re-sampled: nothing to check
    for (std::size_t j = 0; j < base.size(); ++j) all_out = all_out && (dv[j] == 0 || cand[j] != base[j]);
    return {all_out, 0};
}

TEST(AhaEngine, ScalarGaussianCandidatesAndTableInvariants) {
    // A box so wide that SpaceBound never triggers: the candidates show the
    // operators of §5.1 (c) and (d) with one Gaussian per hummingbird.
    mh::test::ShiftedSphere p(6, -1e9, 1e9);
    mh::EvalContext ctx(p, 8, {.max_fes = 100000, .population = 12});
    mh::aha::Engine e(ctx, 0.5);
    ASSERT_TRUE(e.initialise());
    std::vector<mh::aha::Step> steps;
    e.steps = &steps;
    int guided = 0, improved = 0, consistent_components = 0;
    for (long long it = 1; it <= 5; ++it) {
        const std::size_t before = steps.size();
        std::vector<std::vector<double>> xs;
        for (std::size_t k = 0; k < 12; ++k) xs.emplace_back(e.x(k).begin(), e.x(k).end());
        ASSERT_TRUE(e.iterate(it));
        ASSERT_EQ(steps.size() - before, 12u);
        for (std::size_t s = before; s < steps.size(); ++s) {
            const auto& st = steps[s];
            ASSERT_EQ(st.i, static_cast<int>(s - before));  // index order
            const auto& xi = st.x_before;
            // Base point and direction of the candidate: guided v = x[tar] + a Dv (x_i - x[tar]),
            // territorial v = x_i + b Dv x_i.
            std::vector<double> base = xi, dir = xi;
            if (st.guided) {
                ++guided;
                // The sweep is in place: x[tar] as it was when i moved, rebuilt
                // from the earlier steps of this sweep.
                base = xs[static_cast<std::size_t>(st.target)];
                for (std::size_t q = before; q < s; ++q)
                    if (steps[q].i == st.target && steps[q].improved) base = steps[q].candidate;
                for (std::size_t j = 0; j < 6; ++j) dir[j] = xi[j] - base[j];
                // VT[i][tar] = 0 unless tar itself succeeded later in the sweep.
                bool later = false;
                for (std::size_t q = s + 1; q < steps.size(); ++q) later = later || (steps[q].i == st.target && steps[q].improved);
                if (!later) {
                    EXPECT_EQ(e.table().at(st.i, st.target), 0);
                }
            }
            const auto [ok, inside] = one_scalar(base, dir, st.dv, st.candidate, -1e9, 1e9);
            EXPECT_TRUE(ok) << "step " << s;
            consistent_components += inside;
            improved += st.improved;
        }
    }
    EXPECT_GT(guided, 10);
    EXPECT_GT(improved, 5);
    EXPECT_GT(consistent_components, 60);  // the check had material
    for (int k = 0; k < 12; ++k)
        for (int j = 0; j < 12; ++j)
            if (j != k) {
                EXPECT_GE(e.table().at(k, j), 0);
            }
}

TEST(AhaEngine, SuccessMakesTheSourceStrictlyMostAttractive) {
    mh::test::ShiftedSphere p(3);
    mh::EvalContext ctx(p, 4, {.max_fes = 100000, .population = 7});
    mh::aha::Engine e(ctx, 0.5);
    ASSERT_TRUE(e.initialise());
    // Drive single sweeps and check after each success (the last step of the
    // sweep, so no later hummingbird changed the table since).
    std::vector<mh::aha::Step> steps;
    e.steps = &steps;
    int checked = 0;
    for (long long it = 1; it <= 40; ++it) {
        std::vector<double> before(e.fitness().begin(), e.fitness().end());
        ASSERT_TRUE(e.iterate(it));
        if (it % 14 != 0) {  // greedy sweeps; migration (It = 14, 28) replaces the worst unconditionally
            for (std::size_t k = 0; k < 7; ++k) EXPECT_LE(e.fit(k), before[k]);
        }
        const auto& last = steps.back();
        if (last.improved && it % 14 != 0) {
            ++checked;
            for (int k = 0; k < 7; ++k) {
                if (k == last.i) continue;
                for (int l = 0; l < 7; ++l)
                    if (l != k && l != last.i) {
                        EXPECT_GT(e.table().at(k, last.i), e.table().at(k, l));
                    }
            }
        }
        if (last.guided) {
            EXPECT_EQ(e.table().at(last.i, last.target), 0);
        }
    }
    EXPECT_GT(checked, 3);
}

TEST(AhaEngine, MigrationTimingAndUnconditionalReplacementOfTheWorst) {
    // N = 3: migration after the sweeps of It = 6 and 12, one evaluation each.
    mh::test::ShiftedSphere p(2);
    const long long max_fes = mh::aha::evaluations(12, 3);  // 3 + 36 + 2 = 41
    ASSERT_EQ(max_fes, 41);
    mh::EvalContext ctx(p, 21, {.max_fes = max_fes, .population = 3});
    mh::aha::Engine e(ctx, 0.5);
    ASSERT_TRUE(e.initialise());
    std::vector<long long> migr;
    e.migrations = &migr;
    for (long long it = 1; it <= 12; ++it) {
        const long long used = ctx.used();
        ASSERT_TRUE(e.iterate(it));
        EXPECT_EQ(ctx.used() - used, it % 6 == 0 ? 4 : 3) << "It " << it;
    }
    EXPECT_EQ(migr, (std::vector<long long>{6, 12}));
    EXPECT_EQ(ctx.used(), 41);

    // migrate() itself: the worst index (first on ties) gets a uniform point
    // whatever its fitness, and the visit table moves as in §5.2.
    mh::EvalContext c2(p, 5, {.max_fes = 100, .population = 4});
    mh::aha::Engine m(c2, 0.5);
    ASSERT_TRUE(m.initialise());
    std::size_t w = 0;
    for (std::size_t j = 1; j < 4; ++j)
        if (m.fit(j) > m.fit(w)) w = j;
    const auto vt_before = m.table();
    mh::Rng replay = c2.rng();
    ASSERT_EQ(m.migrate(), static_cast<int>(w));
    std::vector<double> want(2);
    for (auto& x : want) x = replay.uniform(-100, 100);
    EXPECT_EQ(std::vector<double>(m.x(w).begin(), m.x(w).end()), want);
    EXPECT_EQ(m.fit(w), p.evaluate(want));
    for (int j = 0; j < 4; ++j)
        if (j != static_cast<int>(w)) {
            EXPECT_EQ(m.table().at(static_cast<int>(w), j), vt_before.at(static_cast<int>(w), j) + 1);
            EXPECT_EQ(m.table().at(j, static_cast<int>(w)), vt_before.row_max(j) + 1);
        }
}

TEST(AhaRun, SpendsTheBudgetOfTheSpec) {
    mh::test::ShiftedSphere p(10);
    for (auto [max_fes, n, expect] : {std::tuple{10000LL, 100, 10000LL}, std::tuple{1001LL, 37, 999LL},
                                      std::tuple{41LL, 3, 41LL}, std::tuple{40LL, 3, 37LL}, std::tuple{40LL, 100, 40LL}}) {
        auto opt = mh::Registry::instance().create("AHA");
        mh::EvalContext ctx(p, 2, {.max_fes = max_fes, .population = n});
        mh::run_optimizer(*opt, ctx);
        EXPECT_EQ(ctx.used(), expect) << max_fes << " / " << n;
    }
    auto opt = mh::Registry::instance().create("AHA");
    mh::EvalContext one(p, 2, {.max_fes = 100, .population = 1});
    EXPECT_THROW(mh::run_optimizer(*opt, one), std::invalid_argument);
}

std::vector<double> finals(const mh::Problem& p, int seeds) {
    std::vector<double> v;
    for (int s = 1; s <= seeds; ++s) {
        auto opt = mh::Registry::instance().create("AHA");
        mh::EvalContext ctx(p, static_cast<std::uint64_t>(s), {.max_fes = 10000, .population = 100});
        mh::run_optimizer(*opt, ctx);
        EXPECT_EQ(ctx.used(), 10000);
        v.push_back(ctx.best_value());
    }
    std::sort(v.begin(), v.end());
    return v;
}

TEST(AhaSanity, SphereAndShiftedSphereOfTheSpec) {
    // §8.2: sphere < 1e-20 in every run (origin bias of territorial foraging);
    // spec-shifted sphere median ~1.5 (0.2 .. 6), < 20 in every run, and not
    // near 1e-30 (that would betray a hidden origin shift).
    for (double v : finals(mh::test::SpecSphere(10, false), 5)) EXPECT_LT(v, 1e-20);
    const auto sh = finals(mh::test::SpecSphere(10, true), 5);
    for (double v : sh) {
        EXPECT_LT(v, 20);
        EXPECT_GT(v, 1e-3);
    }
    EXPECT_GT(sh[2], 0.15);
    EXPECT_LT(sh[2], 15);
}

TEST(AhaSanity, ProjectShiftedSphere) {
    // tests/support ShiftedSphere: measured median 0.56 (0.1 .. 1.9) over 30 seeds.
    const auto v = finals(mh::test::ShiftedSphere(10), 5);
    for (double x : v) {
        EXPECT_LT(x, 20);
        EXPECT_GT(x, 1e-3);
    }
}

}  // namespace
