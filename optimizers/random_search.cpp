// RandomSearch: uniform sampling of the box, the simplest optimizer and the
// baseline of the conformance tests. Points are drawn coordinate by coordinate
// as lb + uniform() * (ub - lb) (the stand-in of ../shared/specs/uav.md §4) and
// evaluated in batches of the requested population size.
#include <vector>

#include "optimizers/box.hpp"
#include "optimizers/optimizer.hpp"

namespace mh {
namespace {

class RandomSearch final : public Optimizer {
public:
    static AlgorithmInfo info() {
        AlgorithmInfo i;
        i.name = "RandomSearch";
        i.description = "Uniform random sampling of the search box (baseline)";
        i.reference = "Brooks, S. H. (1958). A discussion of random methods for seeking maxima. Operations Research 6(2).";
        return i;
    }

    explicit RandomSearch(const Params&) {}

    void minimise(EvalContext& ctx) override {
        const auto d = static_cast<std::size_t>(ctx.dim());
        const auto lb = ctx.lower();
        const auto ub = ctx.upper();
        std::vector<double> xs;
        std::vector<double> f;
        while (!ctx.exhausted()) {
            const auto n = static_cast<std::size_t>(std::min<long long>(ctx.population(), ctx.remaining()));
            xs.resize(n * d);
            f.resize(n);
            sample_box(ctx.rng(), lb, ub, xs);
            ctx.evaluate_batch(xs, f);
        }
    }
};

}  // namespace

MH_REGISTER_OPTIMIZER(RandomSearch)

}  // namespace mh
