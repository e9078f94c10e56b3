// EO (optimizers/eo.cpp) against ../shared/specs/algorithms/EO.md: the
// candidate cascade and its zero-initialised slots, memory saving, the time
// term, F and G, the order of draws, the evaluation accounting and the
// sanity numbers of section 8.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

#include "optimizers/eo.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/spheres.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::eo::SlotRule;
using mh::eo::Slots;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Offers f[k] with the 1-D position x = k, in order.
Slots offer_all(const std::vector<double>& f, SlotRule rule, std::vector<int>* taken = nullptr) {
    Slots s(1);
    for (std::size_t k = 0; k < f.size(); ++k) {
        const double x = static_cast<double>(k);
        const int t = s.offer(std::span<const double>(&x, 1), f[k], rule);
        if (taken) taken->push_back(t);
    }
    return s;
}

TEST(EoSlots, StartAsZeroVectorsWithInfiniteFitness) {
    Slots s(3);
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(s.pos[static_cast<std::size_t>(k)], std::vector<double>(3, 0.0));
        EXPECT_EQ(s.fit[static_cast<std::size_t>(k)], kInf);
    }
}

TEST(EoSlots, CascadeOnAHandMadeSequence) {
    // Spec §5 step 1.3 worked by hand: 5 -> slot1; 3 overwrites slot1 (5 is
    // not demoted); 4 -> slot2; 4 again is a tie with slot2: nothing; 2 ->
    // slot1; 6 -> slot3; 3.5 -> slot2; 1 -> slot1; 7 -> slot4.
    std::vector<int> taken;
    const Slots s = offer_all({5, 3, 4, 4, 2, 6, 3.5, 1, 7}, SlotRule::Cascade, &taken);
    EXPECT_EQ(taken, (std::vector<int>{0, 0, 1, -1, 0, 2, 1, 0, 3}));
    EXPECT_EQ(s.fit[0], 1);
    EXPECT_EQ(s.fit[1], 3.5);
    EXPECT_EQ(s.fit[2], 6);
    EXPECT_EQ(s.fit[3], 7);
    EXPECT_EQ(s.pos[0][0], 7);  // the positions are the offering indices
    EXPECT_EQ(s.pos[1][0], 6);
    EXPECT_EQ(s.pos[2][0], 5);
    EXPECT_EQ(s.pos[3][0], 8);
    const auto pool = s.pool();
    EXPECT_EQ(pool[4][0], (7 + 6 + 5 + 8) / 4.0);
}

TEST(EoSlots, TiesWithSlotOneUpdateNothing) {
    std::vector<int> taken;
    const Slots s = offer_all({2, 2, 2}, SlotRule::Cascade, &taken);
    EXPECT_EQ(taken, (std::vector<int>{0, -1, -1}));
    EXPECT_EQ(s.fit[1], kInf);
}

TEST(EoSlots, ZeroSlotsEnterThePoolAndItsMean) {
    // Only strict new bests: slot 1 keeps being overwritten, slots 2-4 stay
    // zero vectors and pull the mean towards the origin (§7.3, pitfall 11).
    Slots s(2);
    const std::vector<double> a{8, -4}, b{4, 12};
    s.offer(a, 10);
    s.offer(b, 9);
    const auto pool = s.pool();
    EXPECT_EQ(pool[0], b);
    for (int k = 1; k < 4; ++k) EXPECT_EQ(pool[static_cast<std::size_t>(k)], std::vector<double>(2, 0.0));
    EXPECT_EQ(pool[4], (std::vector<double>{1, 3}));
    EXPECT_EQ(s.fit[1], kInf);
}

TEST(EoSlots, SlotsHoldCopiesNotReferences) {
    Slots s(2);
    std::vector<double> x{1, 2};
    s.offer(x, 1);
    x[0] = 99;
    EXPECT_EQ(s.pos[0][0], 1);
}

TEST(EoSlots, Top4AlternativeKeepsTheFourBestDistinctSorted) {
    // Same sequence, paper-literal sorted list with demotion: 5; 3 5; 3 4 5;
    // 4 rejected (duplicate); 2 3 4 5; 6 rejected; 2 3 3.5 4; 1 2 3 3.5; 7 rejected.
    std::vector<int> taken;
    const Slots s = offer_all({5, 3, 4, 4, 2, 6, 3.5, 1, 7}, SlotRule::Top4, &taken);
    EXPECT_EQ(taken, (std::vector<int>{0, 0, 1, -1, 0, -1, 2, 0, -1}));
    EXPECT_EQ(s.fit[0], 1);
    EXPECT_EQ(s.fit[1], 2);
    EXPECT_EQ(s.fit[2], 3);
    EXPECT_EQ(s.fit[3], 3.5);
    EXPECT_EQ(s.pos[0][0], 7);
    EXPECT_EQ(s.pos[1][0], 4);
    EXPECT_EQ(s.pos[2][0], 1);
    EXPECT_EQ(s.pos[3][0], 6);
}

TEST(EoMemory, KeepsTheStrictlyBetterRememberedPosition) {
    // N = 3, D = 1. Iteration 0 copies into the memory and changes nothing.
    std::vector<double> c{1, 2, 3}, fit{10, 20, 30}, c_old, fit_old;
    mh::eo::memory_save(c, fit, c_old, fit_old, 1, true);
    EXPECT_EQ(c, (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(c_old, c);
    EXPECT_EQ(fit_old, fit);
    // Iteration 1: particle 0 improved (kept), 1 got worse (restored), 2 tied (new kept).
    c = {4, 5, 6};
    fit = {5, 25, 30};
    mh::eo::memory_save(c, fit, c_old, fit_old, 1, false);
    EXPECT_EQ(c, (std::vector<double>{4, 2, 6}));
    EXPECT_EQ(fit, (std::vector<double>{5, 20, 30}));
    EXPECT_EQ(c_old, c);
    EXPECT_EQ(fit_old, fit);
}

TEST(EoTime, ZeroBasedSchedule) {
    EXPECT_EQ(mh::eo::time_term(0, 100, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(mh::eo::time_term(50, 100, 1.0), 0.7071067811865476);     // 0.5^0.5
    EXPECT_NEAR(mh::eo::time_term(99, 100, 1.0), 0.010471285480508996, 1e-16);  // 0.01^0.99, 1 - 0.99 rounds
    EXPECT_EQ(mh::eo::iterations(10000, 100), 100);
    EXPECT_EQ(mh::eo::iterations(1001, 37), 27);
    EXPECT_EQ(mh::eo::iterations(40, 100), 0);
}

TEST(EoTerms, ExponentialTermAndGenerationRateByHand) {
    // lambda = (.25, .5, .75), r = (.9, .1, .5), r1 = .6, r2 = .7 >= GP, t = .8:
    // F_d = 2 sign(r_d - .5)(exp(-lambda_d t) - 1), GCP = .3,
    // G_d = GCP (ceq_d - lambda_d c_d) F_d (values from the formulas of §5 step 5).
    mh::eo::Draws d;
    d.lambda = {0.25, 0.5, 0.75};
    d.r = {0.9, 0.1, 0.5};
    d.r1 = 0.6;
    d.r2 = 0.7;
    const std::vector<double> ceq{1, 2, 3}, c{4, -2, 10};
    const auto tm = mh::eo::terms(d, ceq, c, 0.8, {});
    EXPECT_NEAR(tm.f[0], -0.36253849384403636, 1e-15);
    EXPECT_NEAR(tm.f[1], 0.6593599079287213, 1e-15);
    EXPECT_EQ(tm.f[2], 0.0);  // sign(0) = 0
    EXPECT_NEAR(tm.g[0], 0.0, 1e-15);  // ceq_0 = lambda_0 c_0
    EXPECT_NEAR(tm.g[1], 0.5934239171358492, 1e-15);
    EXPECT_EQ(tm.g[2], 0.0);
    // r2 < GP: GCP = 0, no generation.
    d.r2 = 0.4;
    const auto tm0 = mh::eo::terms(d, ceq, c, 0.8, {});
    for (double g : tm0.g) EXPECT_EQ(g, 0.0);
}

TEST(EoTerms, DrawOrderAndUpdateAtAFixedRandomState) {
    // The order of §5 step 5.1: lambda (D, open), r (D), pool index, r1, r2.
    mh::Rng rng(20240607), replay(20240607);
    const std::size_t dim = 4;
    std::array<std::vector<double>, 5> pool;
    for (std::size_t k = 0; k < 5; ++k)
        pool[k] = {1.0 + static_cast<double>(k), -2.0 * static_cast<double>(k), 0.5, 30.0};
    std::vector<double> c{10, -20, 30, -40};
    const std::vector<double> c0 = c;
    mh::eo::Draws sd;
    mh::eo::Terms st;
    const double t = 0.6;
    mh::eo::update_particle(rng, c, pool, t, {}, sd, st);

    std::vector<double> lambda(dim), r(dim);
    for (auto& v : lambda) v = replay.uniform_open();
    for (auto& v : r) v = replay.uniform();
    const std::size_t k = replay.below(5);
    const double r1 = replay.uniform(), r2 = replay.uniform();
    EXPECT_EQ(rng.state(), replay.state());
    const double gcp = r2 >= 0.5 ? 0.5 * r1 : 0.0;
    for (std::size_t j = 0; j < dim; ++j) {
        const double ceq = pool[k][j];
        const double s = r[j] > 0.5 ? 1.0 : -1.0;
        const double f = 2.0 * s * (std::exp(-lambda[j] * t) - 1.0);
        const double g = gcp * (ceq - lambda[j] * c0[j]) * f;
        EXPECT_DOUBLE_EQ(c[j], ceq + (c0[j] - ceq) * f + g / lambda[j] * (1.0 - f)) << j;
    }
}

TEST(EoTerms, PaperVolumeDivisionEqualsCodeForVOne) {
    mh::eo::Constants mul, div;
    div.divide_by_v = true;
    std::array<std::vector<double>, 5> pool;
    for (auto& p : pool) p = {1.0, 2.0};
    std::vector<double> a{5, 6}, b{5, 6};
    mh::Rng ra(3), rb(3);
    mh::eo::Draws sd;
    mh::eo::Terms st;
    mh::eo::update_particle(ra, a, pool, 0.5, mul, sd, st);
    mh::eo::update_particle(rb, b, pool, 0.5, div, sd, st);
    EXPECT_EQ(a, b);
}

// Records every evaluated point.
struct Record final : mh::EvalObserver {
    std::vector<std::vector<double>> xs;
    std::vector<double> fs;
    void on_evaluation(long long, std::span<const double> x, double f) override {
        xs.emplace_back(x.begin(), x.end());
        fs.push_back(f);
    }
};

TEST(EoRun, EvaluationAccountingAndFirstIterationIsTheInitialPopulation) {
    mh::test::ShiftedSphere p(4);
    for (auto [max_fes, n, expect] : {std::tuple{10000LL, 100, 10000LL}, std::tuple{1001LL, 37, 999LL},
                                      std::tuple{40LL, 100, 40LL}}) {
        auto opt = mh::Registry::instance().create("EO");
        mh::EvalContext ctx(p, 77, {.max_fes = max_fes, .population = n});
        Record rec;
        ctx.add_observer(&rec);
        mh::run_optimizer(*opt, ctx);
        EXPECT_EQ(ctx.used(), expect) << max_fes << " / " << n;
        // No evaluation before iteration 0: the first evaluations are the
        // uniform initial particles, in index order.
        mh::Rng replay(77);
        for (std::size_t i = 0; i < std::min<std::size_t>(static_cast<std::size_t>(n), rec.xs.size()); ++i)
            for (std::size_t j = 0; j < 4; ++j) ASSERT_EQ(rec.xs[i][j], replay.uniform(-100, 100)) << i;
    }
}

TEST(EoRun, CascadeSlotOneIsTheBestEverEvaluated) {
    // Replaying the cascade on the recorded evaluations gives fit_1 = the
    // context's best (§6: slot 1 is replaced on every strict improvement).
    mh::test::ShiftedSphere p(5);
    auto opt = mh::Registry::instance().create("EO");
    mh::EvalContext ctx(p, 5, {.max_fes = 3000, .population = 30});
    Record rec;
    ctx.add_observer(&rec);
    mh::run_optimizer(*opt, ctx);
    Slots s(5);
    for (std::size_t e = 0; e < rec.xs.size(); ++e) s.offer(rec.xs[e], rec.fs[e]);
    EXPECT_EQ(s.fit[0], ctx.best_value());
    EXPECT_EQ(s.pos[0], std::vector<double>(ctx.best_point().begin(), ctx.best_point().end()));
}

std::vector<double> finals(const mh::Problem& p, int seeds, const std::map<std::string, std::string>& ov = {}) {
    std::vector<double> v;
    for (int s = 1; s <= seeds; ++s) {
        auto opt = mh::Registry::instance().create("EO", ov);
        mh::EvalContext ctx(p, static_cast<std::uint64_t>(s), {.max_fes = 10000, .population = 100});
        mh::run_optimizer(*opt, ctx);
        EXPECT_EQ(ctx.used(), 10000);
        v.push_back(ctx.best_value());
    }
    std::sort(v.begin(), v.end());
    return v;
}

TEST(EoSanity, SphereAndShiftedSphereOfTheSpec) {
    // §8.2 (D = 10, N = 100, 10,000 evaluations): sphere < 1e-14 in every
    // run (median ~2e-18); spec-shifted sphere < 1e-3 in every run, median ~1e-6.
    const auto sph = finals(mh::test::SpecSphere(10, false), 5);
    for (double v : sph) EXPECT_LT(v, 1e-14);
    EXPECT_GT(sph[2], 1e-21);  // not suspiciously exact either
    const auto sh = finals(mh::test::SpecSphere(10, true), 5);
    for (double v : sh) EXPECT_LT(v, 1e-3);
    EXPECT_GT(sh[2], 1e-8);  // median within about an order of magnitude of 1e-6
    EXPECT_LT(sh[2], 1e-4);
}

TEST(EoSanity, ProjectShiftedSphere) {
    // tests/support ShiftedSphere (other shift, same scale): measured median
    // 5e-7 over 30 seeds, all runs < 1e-5.
    const auto v = finals(mh::test::ShiftedSphere(10), 5);
    for (double x : v) EXPECT_LT(x, 1e-3);
    EXPECT_GT(v[2], 1e-9);
    EXPECT_LT(v[2], 1e-4);
}

}  // namespace
