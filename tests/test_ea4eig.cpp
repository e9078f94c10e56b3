// EA4eig runs (../shared/specs/algorithms/EA4eig.md): the evaluation and
// size schedule, the cooperation bookkeeping generation by generation, the
// bounds rule of the jSO Eigen trials, the CMA-ES stop, IDE's stage switch,
// every section-7 alternative, and replays of a first CoBiDE and a first jSO
// generation draw by draw. "8.5.k" is the spec's sanity check k.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "optimizers/box.hpp"
#include "optimizers/cmaes_core.hpp"
#include "optimizers/cobide.hpp"
#include "optimizers/ea4eig.hpp"
#include "optimizers/jso_rules.hpp"
#include "optimizers/shade_common.hpp"
#include "tests/support/shade_testing.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::ea4eig::GenerationTrace;

// Every evaluated point, in order.
struct Record final : mh::EvalObserver {
    std::vector<std::vector<double>> xs;
    void on_evaluation(long long, std::span<const double> x, double) override { xs.emplace_back(x.begin(), x.end()); }
};

// f = sum (x_j - c)^2 on [-100, 100]^D: with c = 150 the optimum lies outside
// the box and the in-box minimum is D (c - 100)^2 at the corner; a constant
// function with `flat`.
class OffsetSphere final : public mh::Problem {
public:
    OffsetSphere(int dim, double c, bool flat = false)
        : mh::Problem("test:offset-sphere", std::vector<double>(static_cast<std::size_t>(dim), -100.0),
                      std::vector<double>(static_cast<std::size_t>(dim), 100.0), std::nullopt),
          c_(c), flat_(flat) {}
    double evaluate(std::span<const double> x) const override {
        if (flat_) return 1.0;
        double s = 0;
        for (double v : x) s += (v - c_) * (v - c_);
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }

private:
    double c_;
    bool flat_;
};

struct Outcome {
    GenerationTrace trace;
    Record record;
    long long used = 0;
    double best = 0;
};

Outcome run(const mh::Problem& p, long long max_fes, int n, std::uint64_t seed,
            const std::map<std::string, std::string>& overrides = {}) {
    Outcome o;
    auto opt = mh::Registry::instance().create("EA4eig", overrides);
    dynamic_cast<mh::Ea4eig&>(*opt).set_trace(&o.trace);
    mh::EvalContext ctx(p, seed, {.max_fes = max_fes, .population = n});
    ctx.add_observer(&o.record);
    mh::run_optimizer(*opt, ctx);
    o.used = ctx.used();
    o.best = ctx.best_value();
    return o;
}

bool inside(const std::vector<double>& x) {
    return std::all_of(x.begin(), x.end(), [](double v) { return v >= -100 && v <= 100; });
}

TEST(Ea4eigSchedule, GenerationsAndSizesOfTheSpec) {
    // 8.5.1 from the schedule: 200,000 -> 5,117 generations, 1,000,000 -> 25,592.
    struct Case { long long max_fes; long long gens; int last; int at100; std::vector<long long> first; long long at10; };
    for (const Case& c : {Case{200000, 5117, 4, 11, {221, 624, 1517, 3035, 5006}, 111},
                          Case{1000000, 25592, 2, 55, {1108, 3122, 7590, 15181, 25036}, 556}}) {
        const auto sizes = mh::shade::lpsr_generation_sizes(100, 10, c.max_fes);
        ASSERT_EQ(static_cast<long long>(sizes.size()), c.gens);
        long long fes = 100;
        for (std::size_t g = 0; g + 1 < sizes.size(); ++g) fes += sizes[g];
        EXPECT_EQ(c.max_fes - fes, c.last);
        EXPECT_EQ(std::count(sizes.begin(), sizes.end(), 100), c.at100);
        EXPECT_EQ(std::count(sizes.begin(), sizes.end(), 10), c.at10);
        const int targets[5] = {90, 75, 50, 25, 10};
        for (int k = 0; k < 5; ++k) {
            const auto it = std::find(sizes.begin(), sizes.end(), targets[k]);
            EXPECT_EQ(it - sizes.begin(), c.first[static_cast<std::size_t>(k)]) << targets[k];
        }
    }
}

TEST(Ea4eigSchedule, RealRunSpendsNgPerGenerationWhicheverComponent) {
    // 8.5.1 on a real run (D = 2, 200,000 evaluations; the CMA-ES stop resets
    // instead of ending the run): every batch is N_g, the sizes are the schedule's.
    mh::test::BatchRecordingSphere p(2);
    auto opt = mh::Registry::instance().create("EA4eig", {{"cma_stop_action", "reset"}});
    GenerationTrace trace;
    dynamic_cast<mh::Ea4eig&>(*opt).set_trace(&trace);
    mh::EvalContext ctx(p, 4, {.max_fes = 200000, .population = 100});
    mh::run_optimizer(*opt, ctx);
    EXPECT_EQ(ctx.used(), 200000);
    const auto sizes = mh::shade::lpsr_generation_sizes(100, 10, 200000);
    ASSERT_EQ(p.batches.size(), sizes.size() + 1);
    EXPECT_EQ(p.batches.front(), 100);
    for (std::size_t g = 0; g + 1 < sizes.size(); ++g) ASSERT_EQ(p.batches[g + 1], sizes[g]) << g;
    EXPECT_EQ(p.batches.back(), 4);  // the truncated last generation of 10
    ASSERT_EQ(trace.size(), sizes.size() - 1);  // the truncated one does not complete
    std::array<int, 4> share{};
    for (const auto& r : trace) ++share[static_cast<std::size_t>(r.component)];
    for (int c : share) EXPECT_GT(c, 100);
}

TEST(Ea4eigRun, CooperationBookkeepingGenerationByGeneration) {
    mh::test::ShiftedSphere p(5);
    const auto o = run(p, 30000, 50, 9, {{"cma_stop_action", "reset"}});
    ASSERT_GT(o.trace.size(), 100u);
    long long ide_generations = 0;
    int resets = 0;
    for (std::size_t g = 0; g < o.trace.size(); ++g) {
        const auto& r = o.trace[g];
        // Reset after the choice with the same counts; the chosen component still adds.
        long long total = 0, lowest = r.counts_before[0];
        for (long long c : r.counts_before) {
            total += c;
            lowest = std::min(lowest, c);
        }
        EXPECT_EQ(r.reset, static_cast<double>(lowest) / static_cast<double>(total) < 0.05) << g;
        resets += r.reset;
        if (g + 1 < o.trace.size()) {
            auto expect = r.reset ? std::array<long long, 4>{2, 2, 2, 2} : r.counts_before;
            expect[static_cast<std::size_t>(r.component)] += r.successes;
            EXPECT_EQ(o.trace[g + 1].counts_before, expect) << g;
            EXPECT_EQ(o.trace[g + 1].fes_before, r.fes_before + r.size) << g;
            EXPECT_EQ(o.trace[g + 1].size, r.size_end);
        }
        EXPECT_LE(r.successes, r.size);
        if (r.component == 2) {
            EXPECT_FALSE(r.eigen);
        }
        // Size reduction: archive capacity round(2.6 N), random members removed; mu, weights follow N.
        EXPECT_EQ(r.size_end, mh::shade::lpsr_next_size(r.size, 50, 10, 30000, r.fes_before + r.size));
        EXPECT_EQ(r.archive_capacity_end, static_cast<int>(std::lround(2.6 * r.size_end)));
        EXPECT_LE(r.archive_size_end, r.archive_capacity_end);
        mh::cmaes::Weights w;
        w.set(static_cast<double>(r.size_end / 2));
        EXPECT_EQ(r.cma_mu, w.mu);
        EXPECT_DOUBLE_EQ(r.cma_mueff, w.mueff);
        // jSO's fixed slot.
        EXPECT_EQ(r.mf.back(), 0.9);
        EXPECT_EQ(r.mcr.back(), 0.9);
        // IDE's g counts IDE generations only.
        ide_generations += r.component == 1;
        EXPECT_EQ(r.ide_g, ide_generations);
    }
    EXPECT_GT(resets, 10);  // 8.5.8: resets are frequent
    EXPECT_LT(o.best, 1e-6);
}

TEST(Ea4eigRun, IdeSwitchesStageAfterTSuccessFreeGenerations) {
    // Constant f with strict successes: no IDE generation succeeds. max_fes =
    // 5000, N = 50: g_max = 100, T = 10, GT = 50; after the 10th IDE generation
    // (g = 9) g_t becomes 9.
    OffsetSphere flat(3, 0, true);
    const auto o = run(flat, 5000, 50, 2, {{"success_ties", "false"}, {"n_min", "50"}});
    bool switched = false;
    for (const auto& r : o.trace) {
        EXPECT_EQ(r.successes, 0);
        if (r.ide_g < 10) EXPECT_EQ(r.ide_gt, 50) << r.ide_g;
        else {
            EXPECT_EQ(r.ide_gt, 9);
            switched = true;
        }
    }
    EXPECT_TRUE(switched);
    // Without successes no count ever grows: the roulette stays uniform, never resets.
    for (const auto& r : o.trace) EXPECT_EQ(r.counts_before, (std::array<long long, 4>{2, 2, 2, 2}));
}

TEST(Ea4eigBounds, OnlyJsoEigenTrialsLeaveTheBox) {
    // 8.5.12 with the optimum outside the box (all coordinates at 150; the
    // in-box minimum is D * 50^2 = 12,500 at D = 5).
    OffsetSphere p(5, 150);
    const auto code = run(p, 20000, 40, 3);
    long long outside = 0;
    std::size_t k = 40;  // skip the initial points
    for (const auto& r : code.trace) {
        if (!(r.component == 3 && r.eigen)) {
            EXPECT_EQ(r.outside, 0) << r.generation;
        }
        outside += r.outside;
        int counted = 0;
        for (int i = 0; i < r.size; ++i) counted += !inside(code.record.xs[k + static_cast<std::size_t>(i)]);
        EXPECT_EQ(counted, r.outside);
        k += static_cast<std::size_t>(r.size);
    }
    EXPECT_GT(outside, 0);
    EXPECT_LT(code.best, 12500 * 0.99);  // below the in-box floor: only outside
    const auto repaired = run(p, 20000, 40, 3, {{"jso_eig_repair", "true"}});
    EXPECT_TRUE(std::all_of(repaired.record.xs.begin(), repaired.record.xs.end(), inside));
    EXPECT_GE(repaired.best, 12500);
    EXPECT_LT(repaired.best, 12500 * 1.01);
}

TEST(Ea4eigRun, CmaStopEndsTheWholeRunOnTheSphere) {
    // 8.5.13: on the shifted sphere (f* = 0) a CMA-ES sample reaches f <= 1e-6 and the run ends.
    mh::test::ShiftedSphere p(10);
    const auto o = run(p, 200000, 100, 1);
    EXPECT_LT(o.used, 200000);
    ASSERT_FALSE(o.trace.empty());
    EXPECT_EQ(o.trace.back().component, 2);
    EXPECT_TRUE(o.trace.back().cma_stop);
    EXPECT_LE(o.best, 1e-6);
    EXPECT_EQ(o.used, o.trace.back().fes_before + o.trace.back().size);
    for (std::size_t g = 0; g + 1 < o.trace.size(); ++g) EXPECT_FALSE(o.trace[g].cma_stop);
    // reset: the whole budget is spent.
    const auto r = run(p, 30000, 100, 1, {{"cma_stop_action", "reset"}});
    EXPECT_EQ(r.used, 30000);
}

TEST(Ea4eigRun, BudgetBelowThePopulationAndTruncatedGeneration) {
    mh::test::ShiftedSphere p(4);
    const auto a = run(p, 37, 50, 1);
    EXPECT_EQ(a.used, 37);
    EXPECT_TRUE(a.trace.empty());
    const auto b = run(p, 50 + 17, 50, 1);
    EXPECT_EQ(b.used, 67);
    EXPECT_TRUE(b.trace.empty());  // the cut generation does not complete
}

// A seed whose first generation is component `c` without the Eigen
// crossover, found by replaying the initial draws.
std::uint64_t seed_for(int c, int n, int d) {
    for (std::uint64_t seed = 1;; ++seed) {
        mh::Rng r(seed);
        std::vector<double> pop(static_cast<std::size_t>(n * d));
        std::vector<double> lb(static_cast<std::size_t>(d), -100), ub(static_cast<std::size_t>(d), 100);
        mh::sample_box(r, lb, ub, pop);
        for (int i = 0; i < n; ++i) mh::cobide::draw(r);
        const double u = r.uniform();
        if (static_cast<int>(std::floor(u * 4)) == c && !(r.uniform() < 0.4)) return seed;
    }
}

double reflect_loop(double y) {
    while (y < -100 || y > 100) y = y > 100 ? 200 - y : -200 - y;
    return y;
}

// Replays the initial draws: population, fitness, CoBiDE parameters, then the roulette and eig draws.
struct Start {
    std::vector<std::vector<double>> x;
    std::vector<double> fit;
    std::vector<mh::cobide::Parameters> par;
};
Start replay_start(mh::Rng& r, const mh::Problem& p, int n, int d) {
    Start s;
    std::vector<double> lb(static_cast<std::size_t>(d), -100), ub(static_cast<std::size_t>(d), 100), row(static_cast<std::size_t>(d));
    for (int i = 0; i < n; ++i) {
        mh::sample_box(r, lb, ub, row);
        s.x.push_back(row);
        s.fit.push_back(p.evaluate(row));
    }
    for (int i = 0; i < n; ++i) s.par.push_back(mh::cobide::draw(r));
    (void)r.uniform();  // roulette
    (void)r.uniform();  // eig (false for the chosen seeds)
    return s;
}

int list_pick(mh::Rng& r, std::vector<int>& list) {
    const auto q = r.below(list.size());
    const int v = list[q];
    list.erase(list.begin() + static_cast<std::ptrdiff_t>(q));
    return v;
}

std::vector<unsigned char> replay_mask(mh::Rng& r, double cr, int d) {
    std::vector<unsigned char> m(static_cast<std::size_t>(d));
    bool any = false;
    for (auto& v : m) {
        v = r.uniform() < cr;
        any = any || v;
    }
    if (!any) m[r.below(m.size())] = 1;
    return m;
}

TEST(Ea4eigReplay, FirstCobideGenerationDrawByDraw) {
    const int n = 12, d = 4;
    mh::test::ShiftedSphere p(d);
    const auto seed = seed_for(0, n, d);
    const auto o = run(p, 2 * n, n, seed);
    ASSERT_EQ(o.record.xs.size(), static_cast<std::size_t>(2 * n));
    mh::Rng r(seed);
    const Start s = replay_start(r, p, n, d);
    for (int i = 0; i < n; ++i) ASSERT_EQ(o.record.xs[static_cast<std::size_t>(i)], s.x[static_cast<std::size_t>(i)]);
    for (int i = 0; i < n; ++i) {
        std::vector<int> list;
        for (int k = 0; k < n; ++k)
            if (k != i) list.push_back(k);
        const int r1 = list_pick(r, list), r2 = list_pick(r, list), r3 = list_pick(r, list);
        const auto& x = s.x[static_cast<std::size_t>(i)];
        std::vector<double> v(static_cast<std::size_t>(d)), u(static_cast<std::size_t>(d));
        const double f = s.par[static_cast<std::size_t>(i)].f;
        for (std::size_t j = 0; j < v.size(); ++j)
            v[j] = reflect_loop(s.x[static_cast<std::size_t>(r1)][j] + f * (s.x[static_cast<std::size_t>(r2)][j] - s.x[static_cast<std::size_t>(r3)][j]));
        const auto m = replay_mask(r, s.par[static_cast<std::size_t>(i)].cr, d);
        for (std::size_t j = 0; j < u.size(); ++j) u[j] = reflect_loop(m[j] ? v[j] : x[j]);
        EXPECT_EQ(o.record.xs[static_cast<std::size_t>(n + i)], u) << i;
    }
    ASSERT_EQ(o.trace.size(), 1u);
    EXPECT_EQ(o.trace[0].component, 0);
    EXPECT_FALSE(o.trace[0].eigen);
}

TEST(Ea4eigReplay, FirstJsoGenerationDrawByDraw) {
    const int n = 12, d = 4;
    const long long max_fes = 2 * n;  // FES = n = max_fes / 2 at the jSO generation
    mh::test::ShiftedSphere p(d);
    const auto seed = seed_for(3, n, d);
    const auto o = run(p, max_fes, n, seed);
    ASSERT_EQ(o.record.xs.size(), static_cast<std::size_t>(2 * n));
    mh::Rng r(seed);
    const Start s = replay_start(r, p, n, d);
    std::vector<int> order(static_cast<std::size_t>(n));
    mh::shade::sort_by_fitness(s.fit, order);
    const int pnum = mh::jso::pbest_count(0.25, 0.125, n, max_fes, n);
    EXPECT_EQ(pnum, 3);  // ceil(0.1875 * 12)
    const double mcr[5] = {0.8, 0.8, 0.8, 0.8, 0.9}, mf[5] = {0.3, 0.3, 0.3, 0.3, 0.9};
    for (int i = 0; i < n; ++i) {
        const auto slot = r.below(5);
        double cr = std::clamp(mcr[slot] + std::sqrt(0.1) * r.normal(), 0.0, 1.0);  // no floor at FES = max_fes / 2
        double f;
        do f = r.cauchy(mf[slot], 0.1);
        while (!(f > 0));
        f = std::min({f, 1.0, 0.7});  // F cap before 60 %
        const int pb = order[r.below(static_cast<std::size_t>(pnum))];
        std::vector<int> l1;
        for (int k = 0; k < n; ++k)
            if (k != i) l1.push_back(k);
        const int r1 = list_pick(r, l1);
        std::vector<int> l2;
        for (int k = 0; k < n; ++k)
            if (k != i && k != r1) l2.push_back(k);
        const int r2 = list_pick(r, l2);
        const double fw = 1.2 * f;  // F_w after 40 %
        const auto& x = s.x[static_cast<std::size_t>(i)];
        const auto m = replay_mask(r, cr, d);
        std::vector<double> u(static_cast<std::size_t>(d));
        for (std::size_t j = 0; j < u.size(); ++j) {
            const double v = x[j] + fw * (s.x[static_cast<std::size_t>(pb)][j] - x[j]) +
                             f * (s.x[static_cast<std::size_t>(r1)][j] - s.x[static_cast<std::size_t>(r2)][j]);
            u[j] = reflect_loop(m[j] ? v : x[j]);
        }
        EXPECT_EQ(o.record.xs[static_cast<std::size_t>(n + i)], u) << i;
    }
    ASSERT_EQ(o.trace.size(), 1u);
    EXPECT_EQ(o.trace[0].component, 3);
}

TEST(Ea4eigRun, EveryAlternativeReadingRuns) {
    const std::vector<std::map<std::string, std::string>> variants{
        {{"jso_eig_repair", "true"}},        {{"cma_stop_action", "reset"}},     {{"target_error", "1e-8"}},
        {{"ide_sd", "0.316227766016838"}},   {{"ide_current_base_prob", "0"}},   {{"ide_better_rule", "candidates"}},
        {{"ide_counter", "all"}},            {{"jso_cr_sd", "0.1"}},             {{"eig_cr_source", "own"}},
        {{"jso_terminal_rule", "sticky"}},   {{"crossover_rule", "jrand"}},      {{"jso_diff_sign", "-1"}},
        {{"success_ties", "false"}},         {{"cma_replace_ties", "true"}},     {{"cobide_regen_on_tie", "true"}},
        {{"cma_sigma0_factor", "0.3"}},      {{"p_eig", "1"}},                   {{"p_eig", "0"}}};
    mh::test::ShiftedSphere p(6);
    const auto base = run(p, 6000, 30, 5);
    for (const auto& v : variants) {
        const auto o = run(p, 6000, 30, 5, v);
        const std::string name = v.begin()->first + "=" + v.begin()->second;
        EXPECT_LE(o.used, 6000) << name;
        EXPECT_LT(o.best, 10.0) << name;
        // The readings that change draws or arithmetic from the first generations on
        // change the run; the tie rules, the sticky terminal value, the repair and the
        // CMA-ES stop action only
        // act on events a smooth sphere may not produce.
        const bool acts_on_rare_events = v.begin()->first.find("ties") != std::string::npos ||
                                         v.begin()->first == "cobide_regen_on_tie" ||
                                         v.begin()->first == "jso_terminal_rule" || v.begin()->first == "jso_eig_repair" ||
                                         v.begin()->first == "cma_stop_action";
        if (!acts_on_rare_events) {
            EXPECT_TRUE(o.record.xs != base.record.xs) << name;
        }
        for (const auto& r : o.trace) EXPECT_EQ(r.mcr.back(), 0.9) << name;
        if (v.begin()->first == "jso_eig_repair" || (v.begin()->first == "p_eig" && v.begin()->second == "0")) {
            EXPECT_TRUE(std::all_of(o.record.xs.begin(), o.record.xs.end(), inside)) << name;
        }
        if (v.begin()->first == "target_error") {
            EXPECT_LT(o.used, 6000);
        }
    }
    EXPECT_THROW(mh::Registry::instance().create("EA4eig", {{"jso_diff_sign", "0"}}), std::invalid_argument);
}

}  // namespace
