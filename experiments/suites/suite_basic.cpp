// Suite "basic": three classic functions with known optimum 0 at the origin,
// no data files, any dimension. For quick studies and smoke tests of the
// harness (`mhbench run --problems basic:sphere ...`), not for publication.
//   sphere(x)     = sum x_j^2                                    on [-100, 100]^D
//   rastrigin(x)  = 10 D + sum (x_j^2 - 10 cos(2 pi x_j))       on [-5.12, 5.12]^D
//   rosenbrock(x) = sum_{j<D-1} 100 (x_{j+1} - x_j^2)^2 + (1 - x_j)^2   on [-30, 30]^D, minimum at (1, ..., 1)
#include <cmath>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/suites/problems.hpp"

namespace mh {
namespace {

enum class Basic { Sphere, Rastrigin, Rosenbrock };

class BasicProblem final : public Problem {
public:
    BasicProblem(Basic kind, std::string name, int dim, double lo, double hi)
        : Problem(std::move(name), std::vector<double>(static_cast<std::size_t>(dim), lo),
                  std::vector<double>(static_cast<std::size_t>(dim), hi), 0.0),
          kind_(kind) {}

    double evaluate(std::span<const double> x) const override {
        double s = 0;
        switch (kind_) {
            case Basic::Sphere:
                for (double v : x) s += v * v;
                break;
            case Basic::Rastrigin:
                s = 10.0 * static_cast<double>(x.size());
                for (double v : x) s += v * v - 10.0 * std::cos(2.0 * 3.14159265358979323846 * v);
                break;
            case Basic::Rosenbrock:
                for (std::size_t j = 0; j + 1 < x.size(); ++j) {
                    const double a = x[j + 1] - x[j] * x[j];
                    const double b = 1.0 - x[j];
                    s += 100.0 * a * a + b * b;
                }
                break;
        }
        return s;
    }
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        const auto d = static_cast<std::size_t>(dim());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
    }

private:
    Basic kind_;
};

std::unique_ptr<Problem> make(const std::string& function, int dim, const ProblemOptions& o) {
    if (dim < 1 || (function == "rosenbrock" && dim < 2))
        throw std::invalid_argument(fmt::format("basic:{} is not defined at D = {}", function, dim));
    Basic kind;
    double lo, hi;
    if (function == "sphere") kind = Basic::Sphere, lo = -100, hi = 100;
    else if (function == "rastrigin") kind = Basic::Rastrigin, lo = -5.12, hi = 5.12;
    else if (function == "rosenbrock") kind = Basic::Rosenbrock, lo = -30, hi = 30;
    else throw std::invalid_argument(fmt::format("suite basic has no function '{}'", function));
    if (o.bounds) lo = o.bounds->first, hi = o.bounds->second;
    return std::make_unique<BasicProblem>(kind, "basic:" + function, dim, lo, hi);
}

}  // namespace

MH_REGISTER_SUITE(basic, SuiteInfo{
    .name = "basic",
    .description = "sphere, rastrigin, rosenbrock (optimum 0, any dimension; for quick checks)",
    .functions = {"sphere", "rastrigin", "rosenbrock"},
    .dimensions = {2, 5, 10, 20, 30, 50, 100},
    .make = make,
    .defined = [](const std::string& f, int d) { return d >= (f == "rosenbrock" ? 2 : 1); },
})

}  // namespace mh
