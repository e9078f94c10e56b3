// S-LSHADE-DP (../shared/specs/algorithms/S-LSHADE-DP.md): the schedule and
// phase boundaries of §3, the rules of §5-6 on tiny cases, the sanity checks of
// §8.3, a replay of the first generation and every §7 alternative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "cec2022/cec2022.hpp"
#include "optimizers/box.hpp"
#include "optimizers/s_lshade_dp.hpp"
#include "tests/support/cec2022_test_data.hpp"
#include "tests/support/shade_testing.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using namespace mh::shade;
using namespace mh::slshade;
using mh::Rng;
using mh::slshade::GenerationRecord;
using mh::slshade::GenerationTrace;

// f(x) given by a function of the 1-based evaluation index (and x): constant
// and staged landscapes on which the stagnation rules are exact.
class Scripted final : public mh::Problem {
public:
    Scripted(int dim, std::function<double(long long, std::span<const double>)> f, double lo = -100, double hi = 100)
        : Problem("test:scripted", std::vector<double>(static_cast<std::size_t>(dim), lo),
                  std::vector<double>(static_cast<std::size_t>(dim), hi), 0.0),
          f_(std::move(f)) {}
    double evaluate(std::span<const double> x) const override { return f_(++count_, x); }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }

private:
    std::function<double(long long, std::span<const double>)> f_;
    mutable long long count_ = 0;
};

mh::test::ShadeRun run(const std::map<std::string, std::string>& overrides, const mh::Problem& p, long long max_fes,
                       int population, std::uint64_t seed, GenerationTrace* trace) {
    return mh::test::run_shade<mh::SLshadeDp, GenerationTrace>("S-LSHADE-DP", overrides, p, max_fes, population, seed, trace);
}

// The evaluation count at the end of each generation's trial phase, without
// perturbations (§3: the schedule is fitness-independent until then).
std::vector<long long> trial_ends(long long max_fes) {
    std::vector<long long> ends;
    long long nfes = 100;
    for (int s : lpsr_generation_sizes(100, 4, max_fes)) ends.push_back(nfes += s);
    return ends;
}

// ---------------------------------------------------------------------------
// §3 and §8.3 check 1: the population-size schedule

TEST(SLshadeDpSchedule, PlannedSizesCapacitiesAndGenerationCounts) {
    const std::vector<std::pair<long long, int>> plan{{0, 100},     {1000, 100},   {2000, 99},    {10000, 95}, {50000, 76},
                                                      {100000, 52}, {150000, 28}, {199000, 4}, {200000, 4}};
    for (auto [nfes, n] : plan) EXPECT_EQ(lpsr_planned_size(100, 4, 200000, nfes), n) << nfes;
    // A_max / p_num at N = 100 (start: round), then floor(2.6 N) and max(2, round(0.11 N)).
    EXPECT_EQ(round_int(2.6 * 100), 260);
    EXPECT_EQ(pbest_count(0.11, 100), 11);
    const std::vector<std::array<int, 3>> caps{{99, 257, 11}, {79, 205, 9}, {52, 135, 6}, {28, 72, 3}, {13, 33, 2}, {4, 10, 2}};
    for (auto [n, a, p] : caps) {
        EXPECT_EQ(static_cast<int>(2.6 * n), a) << n;
        EXPECT_EQ(pbest_count(0.11, n), p) << n;
    }
    EXPECT_EQ(lpsr_generation_count(100, 4, 200000), 6714);
    EXPECT_EQ(lpsr_generation_count(100, 4, 1000000), 33581);
    EXPECT_EQ(lpsr_generation_count(100, 4, 10000), 333);
    // max_fes = 1,000,000: the first reduction in generation 52 (count 5,300,
    // N = 99); generation 1,000 ends at 95,445 with N = 91.
    const auto s = lpsr_generation_sizes(100, 4, 1000000);
    const auto e = trial_ends(1000000);
    for (int g = 1; g <= 51; ++g) EXPECT_EQ(s[static_cast<std::size_t>(g)], 100) << g;
    EXPECT_EQ(e[51], 5300);
    EXPECT_EQ(s[52], 99);
    EXPECT_EQ(e[999], 95445);
    EXPECT_EQ(s[1000], 91);
}

// §3 phase table: first generation with counted stagnation (its trials end at
// >= max_fes / 2), first with random CR (starts above max_fes / 2), and the
// earliest perturbation, 100 generations after the first counted one.
TEST(SLshadeDpSchedule, PhaseBoundariesOfTheSpec) {
    struct Row { long long max_fes; std::size_t counted; long long counted_end; long long perturb_end; int perturb_n; };
    for (const Row& r : {Row{10000, 67, 5011, -1, 20}, Row{200000, 1362, 100049, 105129, 50},
                         Row{1000000, 6811, 500020, 505220, 51}}) {
        const auto e = trial_ends(r.max_fes);
        const auto s = lpsr_generation_sizes(100, 4, r.max_fes);
        std::size_t g = 0;
        while (2 * e[g] < r.max_fes) ++g;  // 0-based index of the first counted generation
        EXPECT_EQ(g + 1, r.counted) << r.max_fes;
        EXPECT_EQ(e[g], r.counted_end);
        // Random CR from the next generation on: it starts at e[g] > max_fes/2,
        // and the counted generation itself started at or below it.
        EXPECT_LE(2 * e[g - 1], r.max_fes);
        EXPECT_GT(2 * e[g], r.max_fes);
        const std::size_t p = g + 100;  // generation counted+100: S reaches 101
        if (r.perturb_end > 0) {
            EXPECT_EQ(e[p], r.perturb_end) << r.max_fes;
        }
        EXPECT_EQ(s[p + 1], r.perturb_n) << r.max_fes;  // the reduced size that is perturbed
    }
}

// §8.3 checks 1-3 and 10 on a run: sizes generation by generation, the phases
// of CR, one changed coordinate per trial in the first half, the operator
// shares of generations 1-20 and the invariants. stagnation_limit is out of
// reach so that no perturbation changes the schedule.
TEST(SLshadeDp, RunFollowsTheScheduleAndThePhases) {
    mh::test::BatchRecordingSphere p(10, false);
    GenerationTrace trace;
    const auto r = run({{"stagnation_limit", "1000000000"}}, p, 200000, 100, 5, &trace);
    EXPECT_EQ(r.used, 200000);
    EXPECT_EQ(r.outside, 0);
    const auto s = lpsr_generation_sizes(100, 4, 200000);
    ASSERT_EQ(p.batches.size(), s.size() + 1);
    EXPECT_EQ(p.batches[0], 100);
    for (std::size_t g = 0; g < s.size(); ++g) ASSERT_EQ(p.batches[g + 1], s[g]) << "generation " << g + 1;
    ASSERT_GE(trace.size(), 6713u);
    auto at = [&](long long g) -> const GenerationRecord& { return trace[static_cast<std::size_t>(g - 1)]; };
    for (long long g = 1; g <= 9; ++g) {
        EXPECT_EQ(at(g).size_end, 100);
        EXPECT_EQ(at(g).nfes_trial, 100 * (g + 1));
    }
    const std::vector<std::array<long long, 3>> spec{{10, 1100, 99}, {100, 9862, 95}, {500, 44542, 79},
                                                      {1000, 79495, 62}, {1362, 100049, 52}};
    for (auto [g, end, n] : spec) {
        EXPECT_EQ(at(g).nfes_trial, end) << g;
        EXPECT_EQ(at(g).size_end, n) << g;
    }
    EXPECT_EQ(at(500).archive_capacity_end, 205);
    EXPECT_EQ(at(1).archive_capacity, 260);
    EXPECT_EQ(at(1).p_num, 11);
    EXPECT_EQ(at(501).p_num, 9);

    long long p_trials_first20 = 0, first_random_cr = 0, p_multi = 0;
    for (const auto& g : trace) {
        const bool first_half = 2 * g.nfes_start <= 200000;
        EXPECT_EQ(g.nfes_end - g.nfes_start, g.size);  // no perturbation here
        EXPECT_EQ(g.perturbed, 0);
        EXPECT_EQ(g.p_num, pbest_count(0.11, g.size));
        EXPECT_LE(g.archive_size_end, g.archive_capacity_end);
        EXPECT_EQ(g.archive_capacity_end, g.size_end == g.size ? g.archive_capacity : static_cast<int>(2.6 * g.size_end));
        if (g.generation % 20 != 0) {
            EXPECT_EQ(g.favoured_end, g.favoured) << g.generation;
        }
        for (double m : g.mf_target) ASSERT_TRUE(m > 0 && m <= 1) << m;
        for (double m : g.mf_pbest) ASSERT_TRUE(m > 0 && m <= 1) << m;
        for (std::size_t i = 0; i < g.op.size(); ++i) {
            ASSERT_TRUE(g.f[i] > 0 && g.f[i] <= 1);
            if (first_half || g.op[i] == kTarget) {
                ASSERT_EQ(g.cr[i], 0.0) << g.generation;
                ASSERT_LE(g.changed[i], 1) << g.generation;
            } else {
                ASSERT_GT(g.cr[i], 0.0);
                p_multi += g.changed[i] > 1;
            }
        }
        if (!first_half && first_random_cr == 0) first_random_cr = g.generation;
        if (g.generation <= 20)
            for (int op : g.op) p_trials_first20 += op == kPbest;
    }
    EXPECT_EQ(first_random_cr, 1363);
    EXPECT_EQ(at(1363).nfes_start, 100049);
    EXPECT_GT(p_multi, 1000);
    // §8.3 check 7: T is favoured until generation 20, so P makes 30 % of the
    // 2,000 trials of generations 1-20 (sd 20.5).
    EXPECT_EQ(at(20).favoured, kTarget);
    EXPECT_NEAR(static_cast<double>(p_trials_first20), 600, 70);
}

// ---------------------------------------------------------------------------
// §6.2 / §6.6 / §8.3 checks 3 and 5: counters and the trigger on a constant
// function, where every trial is an equal-fitness move (a failure by default).

TEST(SLshadeDp, ConstantFunctionPerturbsEveryoneAtGeneration1462) {
    Scripted p(3, [](long long, std::span<const double>) { return 1.0; });
    GenerationTrace trace;
    const auto r = run({}, p, 200000, 100, 3, &trace);
    EXPECT_EQ(r.used, 200000);
    EXPECT_EQ(r.outside, 0);
    auto at = [&](long long g) -> const GenerationRecord& { return trace[static_cast<std::size_t>(g - 1)]; };
    for (const auto& g : trace) {
        EXPECT_EQ(g.nfes_end - g.nfes_start, g.size + g.perturbed) << g.generation;  // check 3
        EXPECT_EQ(g.archive_size_end, 0);  // no strict improvement, nothing archived
        if (g.generation < 1462) {
            ASSERT_EQ(g.perturbed, 0) << g.generation;
        }
    }
    for (int s : at(1361).stagnation) EXPECT_EQ(s, 0);  // first half: not counted
    for (int s : at(1362).stagnation) EXPECT_EQ(s, 1);
    for (int s : at(1461).stagnation) EXPECT_EQ(s, 100);  // S = 100: not yet
    EXPECT_EQ(at(1462).nfes_trial, 105129);
    EXPECT_EQ(at(1462).size_end, 50);
    EXPECT_EQ(at(1462).perturbed, 50);  // S = 101 > 100: the whole reduced population
    for (int s : at(1462).stagnation) EXPECT_EQ(s, 0);
    EXPECT_EQ(at(1562).perturbed, 0);
    EXPECT_EQ(at(1563).perturbed, at(1563).size_end);  // another 101 counted generations
}

TEST(SLshadeDp, StrictImprovementRestartsTheCounter) {
    // Individual 0's trial in generation 1,400 (the first evaluation of that
    // generation) improves 1 -> 0.5; everything else is 1.
    const auto e = trial_ends(200000);
    const long long improving = e[1398] + 1;
    Scripted p(3, [&](long long k, std::span<const double>) { return k == improving ? 0.5 : 1.0; });
    GenerationTrace trace;
    run({}, p, 200000, 100, 4, &trace);
    auto at = [&](long long g) -> const GenerationRecord& { return trace[static_cast<std::size_t>(g - 1)]; };
    EXPECT_EQ(at(1400).nfes_start + 1, improving);
    EXPECT_EQ(at(1400).successes, 1);
    EXPECT_EQ(at(1400).stagnation[0], 0);
    EXPECT_EQ(at(1400).archive_size_end, 1);  // the defeated parent
    EXPECT_EQ(at(1462).perturbed, at(1462).size_end - 1);  // all but individual 0
    EXPECT_EQ(at(1462).stagnation[0], 62);
    EXPECT_EQ(at(1500).stagnation[0], 100);
    EXPECT_EQ(at(1500).fitness[0], 0.5);
    EXPECT_EQ(at(1501).perturbed, 1);
    EXPECT_EQ(at(1501).stagnation[0], 0);
    EXPECT_EQ(at(1501).fitness[0], 1.0);  // the perturbed point replaces it although worse
    EXPECT_EQ(at(1501).archive_size_end, 1);  // and nothing is archived
}

// ---------------------------------------------------------------------------
// §8.3 check 4: the perturbation of one point, draws scripted.

TEST(SLshadeDpPieces, PerturbationTinyCase) {
    std::vector<double> x{10, -20, 30}, lb(3, -100), ub(3, 100);
    // Per coordinate: the coin, then the uniform if selected (0.50 <= 0.5 counts).
    const std::vector<double> draws{0.30, 0.25, 0.70, 0.50, 0.90};
    std::size_t k = 0;
    const int mixed = perturb_point(x, lb, ub, 150000.0 / 200000.0, 0.5, [&] { return draws[k++]; });
    EXPECT_EQ(mixed, 2);
    EXPECT_EQ(k, draws.size());
    EXPECT_DOUBLE_EQ(x[0], -5);
    EXPECT_EQ(x[1], -20);
    EXPECT_DOUBLE_EQ(x[2], 42.5);
}

// §8.3 check 6: memory update by hand.
TEST(SLshadeDpPieces, FMemoryUpdateByHand) {
    FMemories m(6, 0.5, false);
    const std::vector<double> f{0.5, 0.8, 1.0}, delta{2, 1, 1};
    EXPECT_EQ(m.update(kPbest, f, delta), 0);
    // w = (0.5, 0.25, 0.25): sum w F^2 = 0.535, sum w F = 0.70.
    EXPECT_NEAR(m.value(kPbest, 0), 0.535 / 0.70, 1e-15);
    EXPECT_NEAR(m.value(kPbest, 0), 0.7642857142857143, 1e-15);
    EXPECT_EQ(m.position(kPbest), 1);
    EXPECT_EQ(m.position(kTarget), 0);
    EXPECT_EQ(m.values(kTarget), std::vector<double>(6, 0.5));
    EXPECT_EQ(m.update(kTarget, {}, {}), -1);  // no success: unchanged
    EXPECT_EQ(m.position(kTarget), 0);
    EXPECT_EQ(m.update(kTarget, std::vector<double>{0.3}, std::vector<double>{7}), 0);
    EXPECT_EQ(m.value(kTarget, 0), 0.3);
    EXPECT_EQ(m.value(kPbest, 0), 0.535 / 0.70);
    // Wrap-around of a position after H updates.
    for (int k = 1; k < 6; ++k) m.update(kPbest, f, delta);
    EXPECT_EQ(m.position(kPbest), 0);
    // D7: one memory and one position for both operators.
    FMemories s(6, 0.5, true);
    s.update(kTarget, std::vector<double>{0.3}, std::vector<double>{1});
    s.update(kPbest, std::vector<double>{0.9}, std::vector<double>{1});
    EXPECT_EQ(s.value(kPbest, 0), 0.3);
    EXPECT_EQ(s.value(kTarget, 1), 0.9);
    EXPECT_EQ(s.position(kTarget), 2);
}

// §8.3 check 7: operator credit by hand, and the probability bands (D9).
TEST(SLshadeDpPieces, OperatorCreditByHand) {
    auto decide = [](long long nt, double it, long long np, double ip) {
        OperatorCredit c;
        for (long long k = 0; k < nt; ++k) c.count_trial(kTarget);
        for (long long k = 0; k < np; ++k) c.count_trial(kPbest);
        c.add_improvement(kTarget, it);
        c.add_improvement(kPbest, ip);
        c.decide();
        EXPECT_EQ(c.trials(kTarget) + c.trials(kPbest), 0);  // reset
        EXPECT_EQ(c.improvement(kTarget) + c.improvement(kPbest), 0);
        return c.favoured();
    };
    EXPECT_EQ(decide(1300, 26, 700, 21), kPbest);  // 0.02 < 0.03
    EXPECT_EQ(decide(1300, 39, 700, 21), kTarget);  // 0.03 = 0.03: T
    EXPECT_EQ(decide(1300, 0, 700, 0), kTarget);    // no improvement: T
    EXPECT_EQ(decide(0, 0, 700, 1), kPbest);        // T made no trial
    EXPECT_EQ(decide(0, 0, 700, 0), kTarget);
    EXPECT_EQ(decide(10, 1, 0, 0), kTarget);
    EXPECT_EQ(choose_operator(0.2999, 0.3, kPbest), kTarget);
    EXPECT_EQ(choose_operator(0.3, 0.3, kTarget), kPbest);
    EXPECT_EQ(choose_operator(0.5999, 0.3, kTarget), kPbest);
    EXPECT_EQ(choose_operator(0.6, 0.3, kTarget), kTarget);
    EXPECT_EQ(choose_operator(0.6, 0.3, kPbest), kPbest);
}

TEST(SLshadeDpPieces, SharedPiecesExtendedForIt) {
    // remove_worst carries the stagnation counters with their individuals.
    std::vector<double> x{0, 1, 2, 3, 4}, f{3, 9, 1, 9, 2};
    std::vector<int> s{10, 11, 12, 13, 14};
    EXPECT_EQ(remove_worst(x, f, 5, 1, 2, WorstTie::LowestIndex, s), 3);
    EXPECT_EQ(std::vector<int>(s.begin(), s.begin() + 3), (std::vector<int>{10, 12, 14}));
    EXPECT_EQ(std::vector<double>(x.begin(), x.begin() + 3), (std::vector<double>{0, 2, 4}));
    // draw_donors with p_num = 0 draws no p-best: only r1 and r2.
    const std::vector<int> order{0, 1, 2, 3};
    Rng a(8), b(8);
    const auto dn = draw_donors(a, 1, 4, 2, order, 0);
    int r1, r2;
    do r1 = static_cast<int>(b.below(4));
    while (r1 == 1);
    do r2 = static_cast<int>(b.below(6));
    while (r2 == 1 || r2 == r1);
    EXPECT_EQ(dn.pbest, -1);
    EXPECT_EQ(dn.r1, r1);
    EXPECT_EQ(dn.r2, r2);
    EXPECT_EQ(a.state(), b.state());
}

// ---------------------------------------------------------------------------
// Replay of the first generation (§4, §5 step 2) from the spec's rules,
// against the trials the optimizer evaluates: pins the order of every draw
// (operator, slot, F with re-draws, CR, p-best, r1, r2, jrand, crossover
// uniforms) and the midpoint repair. Three CR settings: the default first
// half (CR = 0, no uniforms), random CR for P (cr_switch_fraction = 0), and
// for both operators (target1_cr_zero = false).
TEST(SLshadeDp, ReplayOfTheFirstGeneration) {
    constexpr int n = 8, d = 3;
    auto sphere = [](long long, std::span<const double> x) {
        double s = 0;
        for (double v : x) s += (v - 0.9) * (v - 0.9);  // optimum near the upper bound: repairs happen
        return s;
    };
    const std::vector<std::map<std::string, std::string>> variants{
        {}, {{"cr_switch_fraction", "0"}}, {{"cr_switch_fraction", "0"}, {"target1_cr_zero", "false"}}};
    int repairs = 0, ops[2] = {0, 0};
    for (std::size_t v = 0; v < variants.size(); ++v) {
        const bool random_cr = v > 0, target_cr = v == 2;
        for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
            Scripted p(d, sphere, -1, 1);
            // What the optimizer evaluates: initial population, then generation 1.
            struct Rec final : mh::EvalObserver {
                std::vector<double> xs;
                void on_evaluation(long long, std::span<const double> x, double) override { xs.insert(xs.end(), x.begin(), x.end()); }
            } rec;
            auto opt = mh::Registry::instance().create("S-LSHADE-DP", variants[v]);
            mh::EvalContext ctx(p, seed, {.max_fes = 2 * n, .population = n});
            ctx.add_observer(&rec);
            mh::run_optimizer(*opt, ctx);
            ASSERT_EQ(rec.xs.size(), static_cast<std::size_t>(2 * n * d));

            Rng rng(seed);
            std::vector<double> X(n * d), f(n);
            for (double& c : X) c = rng.uniform(-1.0, 1.0);
            for (int i = 0; i < n; ++i) f[i] = sphere(0, std::span(X).subspan(static_cast<std::size_t>(i * d), d));
            std::vector<int> order(n);
            std::iota(order.begin(), order.end(), 0);
            std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });
            for (int i = 0; i < n; ++i) {
                const double u = rng.uniform();
                const int op = u < 0.3 ? kTarget : (u < 0.6 ? kPbest : kTarget);  // T favoured at first
                ++ops[op];
                rng.below(6);  // the memory slot: every slot holds 0.5
                double F;
                do F = 0.5 + 0.1 * std::tan(Rng::kPi * (rng.uniform() - 0.5));
                while (!(F > 0));
                F = std::min(F, 1.0);
                const double cr = (random_cr && (op == kPbest || target_cr)) ? rng.uniform() : 0.0;
                const int pb = op == kPbest ? order[rng.below(2)] : -1;  // p_num = max(2, round(0.88)) = 2
                int r1, r2;
                do r1 = static_cast<int>(rng.below(n));
                while (r1 == i);
                do r2 = static_cast<int>(rng.below(n));  // the archive is empty
                while (r2 == i || r2 == r1);
                const auto jrand = rng.below(d);
                for (std::size_t j = 0; j < d; ++j) {
                    const double xi = X[i * d + j];
                    const bool take = cr > 0 ? (rng.uniform() < cr || j == jrand) : j == jrand;
                    double c = xi;
                    if (take) {
                        c = op == kPbest ? xi + F * (X[pb * d + j] - xi) + F * (X[r1 * d + j] - X[r2 * d + j])
                                         : xi + F * (X[r1 * d + j] - X[r2 * d + j]);
                        if (c < -1) c = (-1 + xi) / 2, ++repairs;
                        else if (c > 1) c = (1 + xi) / 2, ++repairs;
                    }
                    ASSERT_EQ(rec.xs[static_cast<std::size_t>((n + i) * d) + j], c)
                        << "variant " << v << " seed " << seed << " trial " << i << " coordinate " << j;
                }
            }
            for (std::size_t k = 0; k < static_cast<std::size_t>(n * d); ++k) ASSERT_EQ(rec.xs[k], X[k]);
        }
    }
    EXPECT_GT(repairs, 0);
    EXPECT_GT(ops[kPbest], 0);
    EXPECT_GT(ops[kTarget], 0);
}

// ---------------------------------------------------------------------------
// §8.3 check 8: 10-D sphere, N_init = 100, max_fes = 200,000, 30 runs: the
// reference first records f <= 1e-8 after 33,573-36,405 evaluations (median
// 35,326). Each run is stopped there, as the competition mode would.

struct StopAtTarget final : mh::EvalObserver {
    double target;
    long long hit = 0;
    explicit StopAtTarget(double t) : target(t) {}
    void on_evaluation(long long index, std::span<const double>, double f) override {
        if (f <= target) {
            hit = index;
            throw mh::BudgetExhausted();
        }
    }
};

long long evaluations_to_target(const mh::Problem& p, double target, std::uint64_t seed) {
    auto opt = mh::Registry::instance().create("S-LSHADE-DP");
    mh::EvalContext ctx(p, seed, {.max_fes = 200000, .population = 100});
    StopAtTarget stop(target);
    ctx.add_observer(&stop);
    mh::run_optimizer(*opt, ctx);
    return stop.hit;
}

TEST(SLshadeDpSanity, Sphere10DReachesTheTargetLikeTheReference) {
    mh::test::BatchRecordingSphere p(10, false);
    std::vector<double> hits;
    for (std::uint64_t s = 1; s <= 30; ++s) {
        const long long h = evaluations_to_target(p, 1e-8, 100 + s);
        ASSERT_GT(h, 0) << "seed " << s << " never reached 1e-8";
        hits.push_back(static_cast<double>(h));
    }
    const double med = mh::test::median(hits);
    std::printf("S-LSHADE-DP sphere 10-D: median %.0f evaluations to 1e-8 (reference 35,326), range %.0f-%.0f\n", med,
                *std::min_element(hits.begin(), hits.end()), *std::max_element(hits.begin(), hits.end()));
    EXPECT_NEAR(med, 35300, 3530);
}

// §8.3 check 9 (a small part: the whole check is the committed fidelity
// study): CEC 2022 F1 and F3 at D = 10 are solved, and the evaluations to
// 1e-8 lie within 5 % of the submitted runs' median (F1 126,409 in
// 123,978-127,774; F3 89,820 in 86,768-92,857).
TEST(SLshadeDpSanity, Cec2022F1AndF3ReachTheTargetWhenTheSubmissionDid) {
    const auto dir = mh::test::cec2022_data_dir();
    for (auto [fn, median] : {std::pair{1, 126409.0}, std::pair{3, 89820.0}}) {
        const auto p = mh::cec2022::make_problem(fn, 10, dir);
        for (std::uint64_t s = 1; s <= 3; ++s) {
            const long long h = evaluations_to_target(*p, *p->optimum() + 1e-8, s);
            EXPECT_GT(h, 0) << "F" << fn;
            EXPECT_NEAR(static_cast<double>(h), median, 0.05 * median) << "F" << fn << " seed " << s;
        }
    }
}

// ---------------------------------------------------------------------------
// §7: every alternative runs, spends exactly the budget inside the box, and
// does what it says. On the constant function at max_fes = 10,000 the default
// first perturbs in generation 167 (N = 20).

int first_perturbation(const GenerationTrace& t) {
    for (const auto& g : t)
        if (g.perturbed > 0) return static_cast<int>(g.generation);
    return 0;
}

TEST(SLshadeDp, EveryAlternativeReadingRuns) {
    Scripted flat(3, [](long long, std::span<const double>) { return 1.0; });
    auto on_flat = [&](const std::map<std::string, std::string>& v) {
        GenerationTrace t;
        const auto r = run(v, flat, 10000, 100, 2, &t);
        EXPECT_EQ(r.used, 10000);
        EXPECT_EQ(r.outside, 0);
        for (const auto& g : t) EXPECT_EQ(g.nfes_end - g.nfes_start, g.size + g.perturbed);
        return t;
    };
    const auto base = on_flat({});
    EXPECT_EQ(first_perturbation(base), 167);
    EXPECT_EQ(base[166].perturbed, 20);
    EXPECT_EQ(base[166].size_end, 20);
    EXPECT_EQ(first_perturbation(on_flat({{"stagnation_limit", "99"}})), 166);          // D3
    EXPECT_EQ(first_perturbation(on_flat({{"stagnation_start_fraction", "0"}})), 101);  // D1
    EXPECT_EQ(first_perturbation(on_flat({{"equal_move_resets_stagnation", "true"}})), 0);  // D2: every move resets
    EXPECT_EQ(first_perturbation(on_flat({{"paper_rules", "true"}})), 0);
    // D6: the perturbation runs before the reduction, over the unreduced
    // population, and LPSR then uses the count after it.
    const auto before = on_flat({{"perturb_before_reduction", "true"}});
    const auto& g = before[166];
    EXPECT_EQ(first_perturbation(before), 167);
    EXPECT_EQ(g.perturbed, g.size);
    EXPECT_EQ(g.size_end, lpsr_next_size(g.size, 100, 4, 10000, g.nfes_end));

    mh::test::ShiftedSphere p(5);
    auto on_sphere = [&](const std::map<std::string, std::string>& v, int n = 40) {
        GenerationTrace t;
        const auto r = run(v, p, 20000, n, 7, &t);
        EXPECT_EQ(r.used, 20000);
        EXPECT_EQ(r.outside, 0);
        EXPECT_LT(r.best, 1.0) << (v.empty() ? "" : v.begin()->first);
        return t;
    };
    on_sphere({});
    long long target_random_cr = 0;  // D4
    for (const auto& r : on_sphere({{"target1_cr_zero", "false"}}))
        for (std::size_t i = 0; i < r.op.size(); ++i) target_random_cr += r.op[i] == kTarget && r.cr[i] > 0;
    EXPECT_GT(target_random_cr, 100);
    for (const auto& r : on_sphere({{"shared_f_memory", "true"}})) ASSERT_EQ(r.mf_target, r.mf_pbest);  // D7
    EXPECT_EQ(on_sphere({{"p_best_rate", "0.10"}}, 100).front().p_num, 10);                             // D5
    EXPECT_EQ(on_sphere({{"paper_rules", "true"}}, 100).front().p_num, 10);
    EXPECT_EQ(on_sphere({}, 100).front().p_num, 11);
    // N below 4: the algorithm uses 4 (§2).
    mh::test::BatchRecordingSphere q(2);
    run({}, q, 100, 2, 1, nullptr);
    EXPECT_EQ(q.batches[0], 4);
}

}  // namespace
