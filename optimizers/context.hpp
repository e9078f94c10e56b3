// The evaluation context: everything an optimizer sees of a run.
//
// The context, not the optimizer, owns the bookkeeping. It counts evaluations
// and makes an evaluation beyond max_fes impossible, keeps the best value and
// point ever evaluated (the earliest on ties), and records the convergence
// trace: the best-so-far error (f - f*, or f where f* is unknown) after given
// evaluation counts, and optionally at every improvement. An optimizer cannot
// overspend or misreport.
//
// Budget rules:
//  * evaluate(x) with no budget left throws BudgetExhausted.
//  * evaluate_batch(xs, out) with n points and r < n evaluations left
//    evaluates the first r points, sets out[r..n) to +infinity and returns r;
//    with nothing left it throws BudgetExhausted. It returns n otherwise.
//  * BudgetExhausted is control flow, not an error: the harness catches it and
//    ends the run normally. Optimizers should still stop by themselves by
//    checking remaining(); the exception is the guarantee, not the mechanism.
//
// Target stop (Options::target_error, e.g. the CEC 2022 competition's 1e-8):
// the first evaluation whose error f - f* is <= the target ends the run. Its
// 1-based index is target_hit() ("FEterm"); the effective budget becomes that
// index, so remaining() is 0 and later requests are refused exactly as if the
// budget were exhausted (not performed, not counted). Inside a batch the
// points after the hit are not counted and get +infinity, as beyond max_fes.
// max_fes() stays the nominal budget (optimizers schedule on it).
//
// A NaN value never becomes the best. Observers see every evaluation in
// order; with none attached they cost one branch per batch.
//
// Points outside the box [lower, upper] are evaluated like any other (some
// optimizers' specs evaluate them); the best overall may then lie outside.
// Beside it the context keeps the best value found inside the box (the
// earliest on ties, bounds included): a comparison per evaluation, and a box
// test only for the points that beat the in-box best, so nothing is
// allocated and an all-inside run pays one extra comparison per batch
// segment.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "optimizers/problem.hpp"
#include "optimizers/rng.hpp"

namespace mh {

struct BudgetExhausted : std::exception {
    const char* what() const noexcept override { return "evaluation budget exhausted"; }
};

// A hook into the evaluations of a run (progress, extra logging, tests).
class EvalObserver {
public:
    virtual ~EvalObserver() = default;
    // Every evaluation, in order; index counts from 1.
    virtual void on_evaluation(long long index, std::span<const double> x, double f) = 0;
};

struct TracePoint {
    long long fes;      // evaluations used
    double best_error;  // best-so-far f - f* (f where f* is unknown) after fes evaluations
};

// Default checkpoints for a budget: every 1% of max_fes (rounded up) and
// log-spaced counts round(10^(k/5)), k = 0, 1, ..., all <= max_fes, sorted and
// unique; max_fes itself is always included.
std::vector<long long> default_checkpoints(long long max_fes);

// Whether `error` is the error of a run whose best value is `best`: best -
// optimum (the best itself where the optimum is unknown), as best_error()
// computes it, to the rounding of that subtraction (a report's error may have
// been computed from a best value stored with more digits); never negative
// where the optimum is known. What readers of run logs and reports check.
inline bool is_error_of(double error, double best, std::optional<double> optimum) {
    const double want = optimum ? best - *optimum : best;
    if (std::isnan(want) || std::isnan(error)) return std::isnan(want) && std::isnan(error);
    if (optimum && error < 0) return false;
    if (error == want) return true;
    const double scale = std::max(std::fabs(best), optimum ? std::fabs(*optimum) : 0.0);
    return std::fabs(error - want) <= 2 * std::numeric_limits<double>::epsilon() * scale;
}

class EvalContext {
public:
    struct Options {
        long long max_fes = 0;
        int population = 0;                  // the requested population size
        std::vector<long long> checkpoints;  // empty: default_checkpoints(max_fes)
        bool record_improvements = false;    // also trace every improvement
        // Stop at the first evaluation with f - f* <= target_error (NaN: no
        // target stop). Needs a problem with a known optimum.
        double target_error = std::numeric_limits<double>::quiet_NaN();
    };

    // Throws std::invalid_argument for max_fes < 1 or population < 1, or a
    // target_error on a problem without a known optimum.
    EvalContext(const Problem& problem, std::uint64_t seed, Options options);

    // What the optimizer may know of the problem.
    int dim() const noexcept { return problem_.dim(); }
    std::span<const double> lower() const noexcept { return problem_.lower(); }
    std::span<const double> upper() const noexcept { return problem_.upper(); }
    int population() const noexcept { return options_.population; }
    Rng& rng() noexcept { return rng_; }

    long long max_fes() const noexcept { return options_.max_fes; }
    long long used() const noexcept { return used_; }
    long long remaining() const noexcept { return limit_ - used_; }
    bool exhausted() const noexcept { return used_ >= limit_; }
    // The 1-based index of the first evaluation with error <= target_error,
    // 0 if none (or no target).
    long long target_hit() const noexcept { return target_hit_; }

    double evaluate(std::span<const double> x);
    std::size_t evaluate_batch(std::span<const double> xs, std::span<double> out);

    // The best ever evaluated (earliest on ties); +inf and empty before any.
    double best_value() const noexcept { return best_value_; }
    std::span<const double> best_point() const noexcept { return best_point_; }
    long long best_index() const noexcept { return best_index_; }  // 1-based, 0 before any
    double best_error() const noexcept;
    // Whether best_point() lies in the box (false before any evaluation).
    bool best_point_in_box() const noexcept;
    // The best value among the evaluated points inside the box, its 1-based
    // evaluation index and its error (+inf and 0 while there is none). Equal
    // to best_value() / best_index() whenever best_point_in_box().
    double best_in_box_value() const noexcept { return best_in_box_value_; }
    long long best_in_box_index() const noexcept { return best_in_box_index_; }
    double best_in_box_error() const noexcept { return best_in_box_value_ - optimum_; }

    // The convergence trace at the checkpoints reached so far. finish() adds
    // the checkpoints beyond used() with the final best (the best-so-far after
    // c evaluations of a run that stopped at used() < c is its final best).
    const std::vector<TracePoint>& trace() const noexcept { return trace_; }
    const std::vector<TracePoint>& improvements() const noexcept { return improvements_; }
    void finish();

    void add_observer(EvalObserver* observer) { observers_.push_back(observer); }

private:
    void record(std::span<const double> x, double f);
    bool in_box(const double* x) const noexcept;
    // The in-box best over points [i, end) of a batch whose minimum is below it.
    void track_in_box(std::span<const double> xs, std::span<const double> out, std::size_t i, std::size_t end);
    bool reaches_target(double f) const noexcept { return f - optimum_ <= options_.target_error; }

    const Problem& problem_;
    Rng rng_;
    Options options_;
    double optimum_;
    long long used_ = 0;
    long long limit_ = 0;       // max_fes, or target_hit_ once the target is reached
    long long target_hit_ = 0;
    bool has_target_ = false;
    double best_value_ = std::numeric_limits<double>::infinity();
    long long best_index_ = 0;
    std::vector<double> best_point_;
    double best_in_box_value_ = std::numeric_limits<double>::infinity();
    long long best_in_box_index_ = 0;
    std::size_t next_checkpoint_ = 0;
    std::vector<TracePoint> trace_;
    std::vector<TracePoint> improvements_;
    std::vector<EvalObserver*> observers_;
};

}  // namespace mh
