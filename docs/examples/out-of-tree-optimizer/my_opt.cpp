// MyOpt: a (1+1) evolution strategy with the 1/5th success rule (Rechenberg
// 1973), the worked example of docs/adding-an-optimizer.md. Steps are clipped
// to the box. Batches are single points: every step depends on the last.
#include <algorithm>
#include <cmath>
#include <vector>

#include "optimizers/optimizer.hpp"

namespace mh {
namespace {

class MyOpt final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "MyOpt";
        i.description = "(1+1) evolution strategy with the 1/5th success rule";
        i.reference = "Rechenberg, I. (1973). Evolutionsstrategie. Frommann-Holzboog.";
        i.params = {
            ParamSpec::real("sigma0", 0.3, 1e-12, 1.0, "initial step size, as a fraction of the box width"),
            ParamSpec::integer("window", 10, 1, 1000000, "evaluations between two step-size adaptations"),
        };
        return i;
    }

    explicit MyOpt(const Params& p) : sigma0_(p.real("sigma0")), window_(p.integer("window")) {}

    void minimise(EvalContext& ctx) override {
        const auto d = static_cast<std::size_t>(ctx.dim());
        const auto lb = ctx.lower(), ub = ctx.upper();
        std::vector<double> x(d), y(d);
        for (std::size_t j = 0; j < d; ++j) x[j] = ctx.rng().uniform(lb[j], ub[j]);
        double fx = ctx.evaluate(x);
        double sigma = sigma0_;
        long long successes = 0, trials = 0;
        while (!ctx.exhausted()) {
            for (std::size_t j = 0; j < d; ++j)
                y[j] = std::clamp(x[j] + sigma * (ub[j] - lb[j]) * ctx.rng().normal(), lb[j], ub[j]);
            const double fy = ctx.evaluate(y);
            if (fy <= fx) {
                x.swap(y);
                fx = fy;
                ++successes;
            }
            if (++trials == window_) {
                sigma *= successes * 5 > trials ? 1.5 : (successes * 5 < trials ? 1 / 1.5 : 1.0);
                successes = trials = 0;
            }
        }
    }

private:
    double sigma0_;
    long long window_;
};

}  // namespace

MH_REGISTER_OPTIMIZER(MyOpt)

}  // namespace mh
