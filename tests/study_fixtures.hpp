// Test-only registrations for the study harness tests (included by one test
// file per executable): suite "testsuite" (shifted spheres from
// tests/support) and optimizer "TestHill" (a (1+1) hill climber with
// parameters, min_population 2, that may stop early) and "TestFail".
#pragma once

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "experiments/suites/problems.hpp"
#include "optimizers/optimizer.hpp"
#include "tests/support/test_problems.hpp"

namespace mh::test {
namespace {

// F1: shifted sphere on [-100, 100]^D, f* = 0. F2: the same with bias 100
// (f* = 100). F3: f* = 0, defined at D <= 5 only.
inline std::unique_ptr<Problem> make_test_problem(const std::string& f, int dim, const ProblemOptions& o) {
    double lo = -100, hi = 100;
    if (o.bounds) lo = o.bounds->first, hi = o.bounds->second;
    if (f == "F1") return std::make_unique<ShiftedSphere>(dim, lo, hi, 0.0);
    if (f == "F2") return std::make_unique<ShiftedSphere>(dim, lo, hi, 100.0);
    if (f == "F3") {
        if (dim > 5) throw std::invalid_argument("testsuite:F3 is defined at D <= 5 only");
        return std::make_unique<ShiftedSphere>(dim, lo, hi, 0.0);
    }
    throw std::invalid_argument("testsuite has no function " + f);
}

MH_REGISTER_SUITE(testsuite, SuiteInfo{
    .name = "testsuite",
    .description = "shifted spheres for the harness tests",
    .functions = {"F1", "F2", "F3"},
    .dimensions = {2, 5, 10},
    .make = make_test_problem,
    .defined = [](const std::string& f, int d) { return f != "F3" || d <= 5; },
})

class TestHill final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "TestHill";
        i.description = "(1+1) hill climber with Gaussian steps (tests only)";
        i.reference = "none";
        i.params = {ParamSpec::real("step", 0.1, 1e-9, 1.0, "step size as a fraction of the range"),
                    ParamSpec::integer("stop_at", 0, 0, 1000000000, "stop after this many evaluations (0: never)")};
        i.min_population = 2;
        i.budget_note = "stops at stop_at evaluations when stop_at > 0";
        return i;
    }
    explicit TestHill(const Params& p) : step_(p.real("step")), stop_at_(p.integer("stop_at")) {}

    void minimise(EvalContext& ctx) override {
        const auto d = static_cast<std::size_t>(ctx.dim());
        const auto lb = ctx.lower();
        const auto ub = ctx.upper();
        std::vector<double> x(d), y(d);
        for (std::size_t j = 0; j < d; ++j) x[j] = ctx.rng().uniform(lb[j], ub[j]);
        double fx = ctx.evaluate(x);
        while (!ctx.exhausted() && (stop_at_ == 0 || ctx.used() < stop_at_)) {
            for (std::size_t j = 0; j < d; ++j)
                y[j] = std::clamp(x[j] + step_ * (ub[j] - lb[j]) * ctx.rng().normal(), lb[j], ub[j]);
            const double fy = ctx.evaluate(y);
            if (fy <= fx) {
                x.swap(y);
                fx = fy;
            }
        }
    }

private:
    double step_;
    long long stop_at_;
};

MH_REGISTER_OPTIMIZER(TestHill)

// Fails after 5 evaluations, as a buggy optimizer might.
class TestFail final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "TestFail";
        i.description = "throws std::logic_error after 5 evaluations (tests only)";
        i.reference = "none";
        return i;
    }
    explicit TestFail(const Params&) {}
    void minimise(EvalContext& ctx) override {
        std::vector<double> x(ctx.lower().begin(), ctx.lower().end());
        for (int k = 0; k < 5; ++k) ctx.evaluate(x);
        throw std::logic_error("deliberate failure");
    }
};

MH_REGISTER_OPTIMIZER(TestFail)

}  // namespace
}  // namespace mh::test
