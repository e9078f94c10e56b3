// Helpers for the tests of the NL-SHADE family (test_nl_shade_*.cpp).
#pragma once

#include <cstdint>
#include <span>
#include <map>
#include <string>
#include <vector>

#include "optimizers/nl_shade_common.hpp"
#include "optimizers/optimizer.hpp"

namespace mh::test {

// A sphere with its optimum at x_j = +90 (even j) / -90 (odd j) (B §8.3 check 7),
// or the plain sphere Sum x_j^2, on any box.
class Sphere90 final : public Problem {
public:
    Sphere90(int dim, bool shifted, double lo = -100, double hi = 100)
        : Sphere90(std::vector<double>(static_cast<std::size_t>(dim), lo),
                   std::vector<double>(static_cast<std::size_t>(dim), hi), shifted) {}
    Sphere90(std::vector<double> lo, std::vector<double> hi, bool shifted)
        : Problem("test:sphere90", std::move(lo), std::move(hi), 0.0), shifted_(shifted) {}
    double evaluate(std::span<const double> x) const override {
        double s = 0;
        for (std::size_t j = 0; j < x.size(); ++j) {
            const double c = shifted_ ? (j % 2 == 0 ? 90.0 : -90.0) : 0.0;
            s += (x[j] - c) * (x[j] - c);
        }
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }

private:
    bool shifted_;
};

struct NlRun {
    double best = 0;
    long long used = 0, outside = 0;
    std::vector<std::vector<double>> points;
};

template <class T>
NlRun run_nl(const std::string& name, const std::map<std::string, std::string>& overrides, const Problem& p,
           long long max_fes, int population, std::uint64_t seed, nlshade::GenerationTrace* trace = nullptr,
           bool keep_points = false) {
    auto opt = Registry::instance().create(name, overrides);
    if (trace) dynamic_cast<T&>(*opt).set_trace(trace);
    EvalContext ctx(p, seed, {.max_fes = max_fes, .population = population});
    struct Watch final : EvalObserver {
        std::span<const double> lo, hi;
        bool keep = false;
        long long outside = 0;
        std::vector<std::vector<double>> points;
        void on_evaluation(long long, std::span<const double> x, double) override {
            for (std::size_t j = 0; j < x.size(); ++j)
                if (!(x[j] >= lo[j] && x[j] <= hi[j])) {
                    ++outside;
                    break;
                }
            if (keep) points.emplace_back(x.begin(), x.end());
        }
    } w;
    w.lo = p.lower();
    w.hi = p.upper();
    w.keep = keep_points;
    ctx.add_observer(&w);
    run_optimizer(*opt, ctx);
    return {ctx.best_value(), ctx.used(), w.outside, std::move(w.points)};
}

}  // namespace mh::test
