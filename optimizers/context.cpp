#include "optimizers/context.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <fmt/format.h>

namespace mh {

std::vector<long long> default_checkpoints(long long max_fes) {
    std::vector<long long> c;
    for (int k = 1; k <= 100; ++k) c.push_back((max_fes * k + 99) / 100);
    for (int k = 0;; ++k) {
        const auto v = static_cast<long long>(std::llround(std::pow(10.0, k / 5.0)));
        if (v > max_fes) break;
        c.push_back(v);
    }
    c.push_back(max_fes);
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    c.erase(std::remove_if(c.begin(), c.end(), [&](long long v) { return v < 1 || v > max_fes; }), c.end());
    return c;
}

namespace {

// min(start, v[0], ..., v[n-1]) under `a < b ? a : b`: a NaN never becomes the
// minimum. Two-lane SSE2 (MINPD has exactly these semantics) with a scalar tail.
double segment_min(const double* v, std::size_t n, double start) noexcept {
    std::size_t i = 0;
    double m = start;
#if defined(__SSE2__)
    if (n >= 4) {
        __m128d a = _mm_set1_pd(start), b = a;
        for (; i + 4 <= n; i += 4) {
            a = _mm_min_pd(_mm_loadu_pd(v + i), a);
            b = _mm_min_pd(_mm_loadu_pd(v + i + 2), b);
        }
        alignas(16) double lanes[4];
        _mm_store_pd(lanes, a);
        _mm_store_pd(lanes + 2, b);
        for (double l : lanes) m = l < m ? l : m;
    }
#endif
    for (; i < n; ++i) m = v[i] < m ? v[i] : m;
    return m;
}

}  // namespace

EvalContext::EvalContext(const Problem& problem, std::uint64_t seed, Options options)
    : problem_(problem), rng_(seed), options_(std::move(options)),
      optimum_(problem.optimum().value_or(0.0)) {
    if (options_.max_fes < 1)
        throw std::invalid_argument(fmt::format("max_fes must be at least 1 (got {})", options_.max_fes));
    if (options_.population < 1)
        throw std::invalid_argument(fmt::format("population must be at least 1 (got {})", options_.population));
    limit_ = options_.max_fes;
    has_target_ = !std::isnan(options_.target_error);
    if (has_target_ && !problem.optimum())
        throw std::invalid_argument("a target error needs a problem with a known optimum");
    if (options_.checkpoints.empty()) {
        options_.checkpoints = default_checkpoints(options_.max_fes);
    } else {
        auto& c = options_.checkpoints;
        std::sort(c.begin(), c.end());
        c.erase(std::unique(c.begin(), c.end()), c.end());
        if (c.front() < 1 || c.back() > options_.max_fes)
            throw std::invalid_argument(fmt::format("checkpoints must lie in [1, max_fes = {}]", options_.max_fes));
    }
    trace_.reserve(options_.checkpoints.size());
    best_point_.reserve(static_cast<std::size_t>(problem.dim()));
}

double EvalContext::best_error() const noexcept { return best_value_ - optimum_; }

bool EvalContext::in_box(const double* x) const noexcept {
    const auto lo = problem_.lower(), hi = problem_.upper();
    for (std::size_t j = 0; j < lo.size(); ++j)
        if (!(x[j] >= lo[j] && x[j] <= hi[j])) return false;
    return true;
}

bool EvalContext::best_point_in_box() const noexcept { return best_index_ > 0 && in_box(best_point_.data()); }

void EvalContext::track_in_box(std::span<const double> xs, std::span<const double> out, std::size_t i,
                               std::size_t end) {
    const auto d = static_cast<std::size_t>(dim());
    for (std::size_t j = i; j < end; ++j)
        if (out[j] < best_in_box_value_ && in_box(xs.data() + j * d)) {
            best_in_box_value_ = out[j];
            best_in_box_index_ = used_ + static_cast<long long>(j - i) + 1;
        }
}

inline void EvalContext::record(std::span<const double> x, double f) {
    ++used_;
    if (f < best_value_) {
        best_value_ = f;
        best_index_ = used_;
        best_point_.assign(x.begin(), x.end());
        if (options_.record_improvements) improvements_.push_back({used_, f - optimum_});
        if (has_target_ && target_hit_ == 0 && reaches_target(f)) limit_ = target_hit_ = used_;
    }
    if (f < best_in_box_value_ && in_box(x.data())) {
        best_in_box_value_ = f;
        best_in_box_index_ = used_;
    }
    const auto& cps = options_.checkpoints;
    if (next_checkpoint_ < cps.size() && cps[next_checkpoint_] == used_) {
        trace_.push_back({used_, best_value_ - optimum_});
        ++next_checkpoint_;
    }
    for (auto* o : observers_) o->on_evaluation(used_, x, f);
}

double EvalContext::evaluate(std::span<const double> x) {
    if (exhausted()) throw BudgetExhausted{};
    const double f = problem_.evaluate(x);
    record(x, f);
    return f;
}

std::size_t EvalContext::evaluate_batch(std::span<const double> xs, std::span<double> out) {
    const std::size_t n = out.size();
    const auto d = static_cast<std::size_t>(dim());
    if (xs.size() != n * d)
        throw std::invalid_argument(fmt::format("evaluate_batch: {} coordinates for {} points of dimension {}",
                                                xs.size(), n, d));
    if (n == 0) return 0;
    if (exhausted()) throw BudgetExhausted{};
    std::size_t k = std::min<std::size_t>(n, static_cast<std::size_t>(remaining()));
    problem_.evaluate_batch(xs.first(k * d), out.first(k));
    if (observers_.empty() && !options_.record_improvements) {
        // The bookkeeping of record() per segment between checkpoints: the
        // segment's minimum (NaN never wins), then the first point that
        // attains it. Same best value, index and trace as point by point.
        const auto& cps = options_.checkpoints;
        std::size_t i = 0;
        while (i < k) {
            std::size_t end = k;
            bool at_checkpoint = false;
            if (next_checkpoint_ < cps.size()) {
                const auto to_cp = static_cast<unsigned long long>(cps[next_checkpoint_] - used_);
                if (to_cp <= k - i) {
                    end = i + static_cast<std::size_t>(to_cp);
                    at_checkpoint = true;
                }
            }
            const double m = segment_min(out.data() + i, end - i, std::numeric_limits<double>::infinity());
            bool hit = false;
            if (m < best_value_) {
                std::size_t j = i;
                if (has_target_ && reaches_target(m)) {
                    // The first point at the target ends the run; it beats every
                    // earlier point (all above the target), so it is the best.
                    while (!reaches_target(out[j])) ++j;
                    hit = true;
                    if (j + 1 < end) at_checkpoint = false;
                    end = j + 1;
                } else {
                    while (!(out[j] == m)) ++j;  // the earliest point with the minimum value
                }
                best_value_ = out[j];
                best_index_ = used_ + static_cast<long long>(j - i) + 1;
                best_point_.assign(xs.begin() + static_cast<std::ptrdiff_t>(j * d),
                                   xs.begin() + static_cast<std::ptrdiff_t>(j * d + d));
            }
            if (m < best_in_box_value_) track_in_box(xs, out, i, end);  // the counted points, before used_ moves
            used_ += static_cast<long long>(end - i);
            if (hit) {
                limit_ = target_hit_ = used_;
                k = end;
            }
            if (at_checkpoint) {
                trace_.push_back({used_, best_value_ - optimum_});
                ++next_checkpoint_;
            }
            i = end;
        }
    } else {
        for (std::size_t i = 0; i < k; ++i) {
            record(xs.subspan(i * d, d), out[i]);
            if (exhausted()) k = i + 1;  // the target was reached: the rest is not counted
        }
    }
    std::fill(out.begin() + static_cast<std::ptrdiff_t>(k), out.end(), std::numeric_limits<double>::infinity());
    return k;
}

void EvalContext::finish() {
    const auto& cps = options_.checkpoints;
    for (; next_checkpoint_ < cps.size(); ++next_checkpoint_) trace_.push_back({cps[next_checkpoint_], best_error()});
}

}  // namespace mh
