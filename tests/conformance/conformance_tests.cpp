// Conformance tests run on every registered optimizer, with no per-optimizer
// code. A new optimizer is covered as soon as it registers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "optimizers/optimizer.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::EvalContext;
using mh::Registry;

struct Watch final : mh::EvalObserver {
    std::span<const double> lo, hi;
    long long count = 0;
    long long outside = 0;
    void on_evaluation(long long, std::span<const double> x, double) override {
        ++count;
        for (std::size_t j = 0; j < x.size(); ++j)
            if (!(x[j] >= lo[j] && x[j] <= hi[j])) {
                ++outside;
                break;
            }
    }
};

struct Outcome {
    long long used = 0;
    long long outside = 0;
    double best = 0;
    std::vector<double> point;
    std::vector<mh::TracePoint> trace;
};

Outcome run(const std::string& name, const mh::Problem& p, long long max_fes, int pop, std::uint64_t seed) {
    auto opt = Registry::instance().create(name);
    EvalContext ctx(p, seed, {.max_fes = max_fes, .population = pop});
    Watch w;
    w.lo = p.lower();
    w.hi = p.upper();
    ctx.add_observer(&w);
    mh::run_optimizer(*opt, ctx);
    EXPECT_EQ(w.count, ctx.used());
    return {ctx.used(), w.outside, ctx.best_value(), {ctx.best_point().begin(), ctx.best_point().end()}, ctx.trace()};
}

class Conformance : public ::testing::TestWithParam<std::string> {
protected:
    const mh::AlgorithmInfo& info() const { return Registry::instance().get(GetParam()); }
};

TEST_P(Conformance, SpendsExactlyTheBudgetInsideTheBounds) {
    for (auto [max_fes, pop] : {std::pair{3000LL, 30}, std::pair{10000LL, 100}, std::pair{1001LL, 37}}) {
        mh::test::ShiftedSphere p(10);
        const auto o = run(GetParam(), p, max_fes, pop, 11);
        if (info().budget_note.empty()) {
            EXPECT_EQ(o.used, max_fes) << "max_fes " << max_fes << " N " << pop;
        } else {
            EXPECT_LE(o.used, max_fes);
        }
        if (!info().may_evaluate_outside_bounds) {
            EXPECT_EQ(o.outside, 0) << "points evaluated outside the bounds";
        }
        EXPECT_EQ(std::ssize(o.point), p.dim());
    }
}

TEST_P(Conformance, BestSoFarTraceNeverIncreases) {
    mh::test::ShiftedSphere p(10);
    const auto o = run(GetParam(), p, 5000, 50, 3);
    ASSERT_FALSE(o.trace.empty());
    EXPECT_EQ(o.trace.back().fes, 5000);
    for (std::size_t i = 1; i < o.trace.size(); ++i) {
        EXPECT_LE(o.trace[i].best_error, o.trace[i - 1].best_error) << "at " << o.trace[i].fes;
        EXPECT_GT(o.trace[i].fes, o.trace[i - 1].fes);
    }
    EXPECT_EQ(o.trace.back().best_error, o.best);  // bias 0, so error == value
}

TEST_P(Conformance, SameSeedSameResultOtherSeedOtherResult) {
    mh::test::ShiftedSphere p(10);
    const auto a = run(GetParam(), p, 2000, 20, 42);
    const auto b = run(GetParam(), p, 2000, 20, 42);
    const auto c = run(GetParam(), p, 2000, 20, 43);
    EXPECT_EQ(a.best, b.best);
    EXPECT_EQ(a.point, b.point);
    ASSERT_EQ(a.trace.size(), b.trace.size());
    for (std::size_t i = 0; i < a.trace.size(); ++i) EXPECT_EQ(a.trace[i].best_error, b.trace[i].best_error);
    EXPECT_NE(a.point, c.point);
}

TEST_P(Conformance, WorksFromOneToFiftyDimensions) {
    for (int d : {1, 2, 3, 7, 20, 50}) {
        mh::test::ShiftedSphere p(d, -5, 5);
        const auto o = run(GetParam(), p, 1500, 30, 5);
        EXPECT_TRUE(std::isfinite(o.best)) << "D = " << d;
        EXPECT_EQ(std::ssize(o.point), d);
        if (!info().may_evaluate_outside_bounds) {
            EXPECT_EQ(o.outside, 0) << "D = " << d;
        }
    }
}

TEST_P(Conformance, BudgetSmallerThanThePopulation) {
    mh::test::ShiftedSphere p(5);
    try {
        const auto o = run(GetParam(), p, 40, 100, 9);
        EXPECT_LE(o.used, 40);
        EXPECT_GE(o.used, 1);
        if (!info().may_evaluate_outside_bounds) {
            EXPECT_EQ(o.outside, 0);
        }
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("max_fes"), std::string::npos) << e.what();
    }
}

TEST_P(Conformance, InvalidParametersAreRejectedByName) {
    const auto& a = info();
    EXPECT_THROW(Registry::instance().create(a.name, {{"no-such-parameter", "1"}}), std::invalid_argument);
    for (const auto& s : a.params) {
        std::vector<std::string> bad{"not-a-value"};
        if (s.type == mh::ParamType::Real || s.type == mh::ParamType::Integer) {
            if (s.max < 1e300) bad.push_back(std::to_string(s.max + 1));
            if (s.min > -1e300) bad.push_back(std::to_string(s.min - 1));
        }
        for (const auto& v : bad) {
            try {
                Registry::instance().create(a.name, {{s.name, v}});
                ADD_FAILURE() << s.name << " = " << v << " was accepted";
            } catch (const std::invalid_argument& e) {
                EXPECT_NE(std::string(e.what()).find(s.name), std::string::npos) << e.what();
            }
        }
    }
}

TEST_P(Conformance, BeatsRandomSearchOnAShiftedSphere) {
    if (GetParam() == "RandomSearch") GTEST_SKIP() << "the baseline itself";
    mh::test::ShiftedSphere p(10);
    double mine = 0, random = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        mine += std::log10(run(GetParam(), p, 10000, 100, seed).best + 1e-300);
        random += std::log10(run("RandomSearch", p, 10000, 100, seed).best + 1e-300);
    }
    EXPECT_LT(mine, random) << "mean log10 error " << mine / 5 << " vs random search " << random / 5;
}

TEST(Registry, DescribesEveryOptimizer) {
    const auto all = Registry::instance().all();
    ASSERT_FALSE(all.empty());
    for (const auto* a : all) {
        EXPECT_FALSE(a->description.empty()) << a->name;
        EXPECT_FALSE(a->reference.empty()) << a->name;
        for (const auto& s : a->params) {
            EXPECT_FALSE(s.help.empty()) << a->name << "." << s.name;
            EXPECT_NO_THROW(mh::Params(a->name, {s})) << a->name << "." << s.name << " default is invalid";
        }
    }
}

TEST(Registry, UnknownNameListsTheRegisteredOnes) {
    try {
        Registry::instance().get("NoSuchAlgorithm");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("RandomSearch"), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(All, Conformance, ::testing::ValuesIn(Registry::instance().names()),
                         [](const auto& info) { return info.param; });

}  // namespace
