// The "uav" problem suite: snapshots built from the scenario data, D = 3,
// the decision box of section 4, thread-safe lazy worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "experiments/suites/problems.hpp"
#include "optimizers/optimizer.hpp"
#include "planning/cost.hpp"
#include "planning/snapshot.hpp"

namespace {

using namespace mh::uav;

TEST(UavSuite, EverySnapshotIsAThreeDimensionalProblem) {
    const auto& suite = mh::SuiteRegistry::instance().get("uav");
    ASSERT_EQ(suite.functions.size(), 2 * snapshots().size());
    for (const auto& f : suite.functions) {
        EXPECT_TRUE(suite.defined(f, 3));
        EXPECT_FALSE(suite.defined(f, 2));
        const auto p = mh::make_problem("uav:" + f, 3);
        EXPECT_EQ(p->name(), "uav:" + f);
        ASSERT_EQ(p->dim(), 3);
        EXPECT_EQ(p->lower()[0], 2);
        EXPECT_EQ(p->upper()[0], 10);
        EXPECT_EQ(p->lower()[1], 0);
        EXPECT_EQ(p->upper()[1], kPi);
        EXPECT_EQ(p->lower()[2], -kPi);
        EXPECT_EQ(p->upper()[2], kPi);
        const double x[3] = {6, 1.5, 0.3};
        EXPECT_TRUE(std::isfinite(p->evaluate(x))) << f;
    }
    EXPECT_THROW(mh::make_problem("uav:s1-m3-t21", 2), std::invalid_argument);
    EXPECT_THROW(mh::make_problem("uav:nope", 3), std::invalid_argument);
    mh::ProblemOptions o;
    o.bounds = std::pair{-1.0, 1.0};
    EXPECT_THROW(mh::make_problem("uav:s1-m3-t21", 3, o), std::invalid_argument);
}

TEST(UavSuite, SnapshotContextFollowsTheScenarioData) {
    const World w = build_world(ScenarioId::Field);
    const PlanContext c = snapshot_context(w, 3, 21);
    const Mission m = missions(ScenarioId::Field)[2];
    EXPECT_EQ(c.start, m.start);
    EXPECT_EQ(c.target, m.end);
    EXPECT_NEAR(norm(c.position - m.start), 9.0 * 21, 1e-9);
    EXPECT_NEAR(norm(c.position - m.start) + norm(m.end - c.position), norm(m.end - m.start), 1e-9);
    EXPECT_EQ(c.radius, 3);
    ASSERT_EQ(c.temporary.size(), 15u);
    for (const auto& t : c.temporary) {
        EXPECT_NEAR(norm(t.b - t.a), 5, 1e-9);
        EXPECT_EQ(t.radius, 3);
    }
    EXPECT_EQ(c.temporary[0].a, script_state(w.interference[0], 21).position);
    EXPECT_THROW(snapshot_context(w, 5, 0), std::invalid_argument);
}

TEST(UavSuite, ProfilesDifferAndSnapshotsAreInteresting) {
    // The snapshots meet what their description says: the straight step
    // toward the target is penalised by something other than C1.
    for (const auto& s : snapshots()) {
        const auto p = mh::make_problem(std::string("uav:") + s.name, 3);
        const auto rc = mh::make_problem(std::string("uav:") + s.name + "-rc", 3);
        const auto& f = dynamic_cast<const LocalPathCost&>(*p);
        const double x[3] = {10, kPi / 2, 0.7};
        EXPECT_NE(p->evaluate(x), rc->evaluate(x)) << s.name;
        // Some step of full length meets a hazard (a term other than C1 > 0).
        int hazards = 0;
        for (double th = 0; th <= kPi; th += kPi / 8)
            for (double ph = -kPi; ph < kPi; ph += kPi / 16) {
                const double y[3] = {10, th, ph};
                const CostTerms t = f.terms(y);
                hazards += t.c2 + t.c3 + t.c4 + t.c5 + t.c6 > 0;
            }
        EXPECT_GT(hazards, 0) << s.name;
    }
}

TEST(UavSuite, ConcurrentFirstUseIsSafeAndConsistent) {
    double a = 0, b = 0;
    const double x[3] = {7, 1.2, -2.0};
    std::thread t1([&] { a = mh::make_problem("uav:s2-m3-t44", 3)->evaluate(x); });
    std::thread t2([&] { b = mh::make_problem("uav:s2-m3-t44-rc", 3)->evaluate(x); });
    t1.join();
    t2.join();
    EXPECT_EQ(a, mh::make_problem("uav:s2-m3-t44", 3)->evaluate(x));
    EXPECT_EQ(b, mh::make_problem("uav:s2-m3-t44-rc", 3)->evaluate(x));
}

TEST(UavSuite, RandomSearchPlansOnASnapshot) {
    const auto p = mh::make_problem("uav:s1-m3-t40", 3);
    auto opt = mh::Registry::instance().create("RandomSearch");
    mh::EvalContext ctx(*p, 12345, {.max_fes = 900, .population = 30});
    mh::run_optimizer(*opt, ctx);
    EXPECT_EQ(ctx.used(), 900);
    const auto& f = dynamic_cast<const LocalPathCost&>(*p);
    const CostTerms t = f.terms(ctx.best_point());
    EXPECT_EQ(t.total, ctx.best_value());
    EXPECT_EQ(t.c5, 0);  // 900 samples find a step clear of I.14 (P is 14.9 m from it; threshold 9)
}

}  // namespace
