// MyOpt's own test (docs/adding-an-optimizer.md, "Its own test file"),
// compiled into the conformance test program.
#include <gtest/gtest.h>

#include "optimizers/optimizer.hpp"
#include "tests/support/test_problems.hpp"

TEST(MyOpt, SolvesTheShiftedSphere) {
    mh::test::ShiftedSphere p(5);
    auto opt = mh::Registry::instance().create("MyOpt");
    mh::EvalContext ctx(p, 1, {.max_fes = 5000, .population = 1});
    mh::run_optimizer(*opt, ctx);
    EXPECT_EQ(ctx.used(), 5000);
    EXPECT_LT(ctx.best_value(), 1e-6);
}
