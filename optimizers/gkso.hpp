// GKSO, the Genghis Khan Shark Optimizer (Hu, Guo, Wei and Abualigah 2023):
// the pieces of optimizers/gkso.cpp that the tests call directly. Section
// numbers (§) refer to ../shared/specs/algorithms/GKSO.md.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "optimizers/context.hpp"

namespace mh::gkso {

struct Settings {
    double m = 1.5;          // smell-intensity multiplier, s = m f^r (§3)
    double h0 = 0.1;         // seed of the chaotic sequence h <- 1 - 2 h^4
    double beta_min = 0.2;
    double beta_max = 1.2;
    double p_protect = 0.5;  // probability that stage 4 builds a new candidate
    long long iterations = 0;       // 0: derive T_max from the budget (§2)
    bool average_position = false;  // §7 item 2: stage 2 averages with x_{i-1} instead of Y_{i-1}
    bool reuse_unchanged = false;   // §7 item 6: stage 4 reuses the stage-3 value of an unchanged candidate
    bool p_development = false;     // §7 item 9: p = 2 (whole sum) of the development-stage variant
};

// The per-iteration schedule of §3.
struct Schedule {
    double h, p, beta, alpha;
};
// h_prev is the previous chaotic value (h0 before iteration 1); it is 1-based.
Schedule schedule(long long it, long long t_max, double h_prev, const Settings& s);

// T_max = max(1, floor((max_fes - N) / (3N))) (§2), or s.iterations if set.
long long iterations(long long max_fes, long long n, const Settings& s);

// The smell strength of stage 2: m f^r for f >= 0, m |f|^r cos(pi r) for f < 0
// (the real part of MATLAB's complex power, §5 stage 2 and §7 item 7).
double smell(double f, double r, double m);

// One run of GKSO on a context, stage by stage, so tests can drive it. The
// population is stored row-major; x_best / f_best are frozen during an
// iteration (§5). Every stage returns false once the budget is exhausted.
class Engine {
public:
    Engine(EvalContext& ctx, const Settings& s);

    bool initialise();                 // §4: N evaluations
    void begin_iteration(long long it);  // updates h, p, beta, alpha (§3)
    bool stage1();                     // hunting, N evaluations
    bool stage2();                     // movement towards the best, 0..N evaluations
    bool stage3();                     // parabolic foraging, N evaluations
    bool stage4();                     // self-protection, N evaluations (fewer with reuse_unchanged)
    void end_iteration();              // best-so-far update, strict <
    // One whole iteration: begin, stages 1 to 4 in order, end. Returns false
    // if the budget ran out inside it.
    bool iterate(long long it);

    long long t_max() const noexcept { return t_max_; }
    const Schedule& current() const noexcept { return sch_; }
    std::span<const double> x(std::size_t i) const { return std::span<const double>(x_).subspan(i * d_, d_); }
    double fit(std::size_t i) const { return fit_[i]; }
    std::span<const double> best() const { return best_; }
    double best_fit() const noexcept { return f_best_; }
    std::span<const double> candidate(std::size_t i) const {
        return std::span<const double>(y_).subspan(i * d_, d_);
    }
    // If set, receives which stage ran, in order (1..4; 5 = end of iteration), for tests.
    std::vector<int>* stage_log = nullptr;

private:
    bool evaluate_and_select(std::size_t i, std::span<const double> y);
    bool batch_and_select();
    void clamp_row(std::size_t i);

    EvalContext& ctx_;
    Settings s_;
    std::size_t n_, d_;
    long long t_max_;
    long long it_ = 0;
    double h_;
    Schedule sch_{};
    std::vector<double> x_, fit_, y_, fy_, best_;
    double f_best_ = std::numeric_limits<double>::infinity();
};

}  // namespace mh::gkso
