#include "tests/support/test_problems.hpp"

#include <cstdlib>
#include <string>

namespace mh::test {

namespace {
std::vector<double> make_shift(int dim, double lo, double hi) {
    std::vector<double> s(static_cast<std::size_t>(dim));
    for (int j = 0; j < dim; ++j) {
        double v = 0.37 * (j + 1) - ((j % 3) == 0 ? 0.6 * hi : 0.0);
        s[static_cast<std::size_t>(j)] = v < lo ? lo : (v > hi ? hi : v);
    }
    return s;
}
}  // namespace

ShiftedSphere::ShiftedSphere(int dim, double lo, double hi, double bias)
    : Problem("test:shifted-sphere", std::vector<double>(static_cast<std::size_t>(dim), lo),
              std::vector<double>(static_cast<std::size_t>(dim), hi), bias),
      shift_(make_shift(dim, lo, hi)), bias_(bias) {}

double ShiftedSphere::evaluate(std::span<const double> x) const {
    double s = 0;
    for (std::size_t j = 0; j < x.size(); ++j) s += (x[j] - shift_[j]) * (x[j] - shift_[j]);
    return s + bias_;
}

void ShiftedSphere::evaluate_batch(std::span<const double> xs, std::span<double> out) const {
    const auto d = static_cast<std::size_t>(dim());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * d, d));
}

std::string shared_dir() {
    if (const char* e = std::getenv("MHBENCH_SHARED"); e && *e) return e;
    return MHBENCH_SHARED_DIR;
}

std::string source_dir() { return MHBENCH_SOURCE_DIR; }
std::string binary_dir() { return MHBENCH_BINARY_DIR; }

}  // namespace mh::test
