#include "optimizers/problem.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace mh {

Problem::Problem(std::string name, std::vector<double> lower, std::vector<double> upper,
                 std::optional<double> optimum)
    : name_(std::move(name)), lower_(std::move(lower)), upper_(std::move(upper)), optimum_(optimum) {
    if (lower_.empty()) throw std::invalid_argument(fmt::format("problem {}: dimension must be at least 1", name_));
    if (lower_.size() != upper_.size())
        throw std::invalid_argument(fmt::format("problem {}: {} lower bounds but {} upper bounds", name_,
                                                lower_.size(), upper_.size()));
    for (std::size_t j = 0; j < lower_.size(); ++j) {
        if (!std::isfinite(lower_[j]) || !std::isfinite(upper_[j]) || lower_[j] > upper_[j])
            throw std::invalid_argument(fmt::format("problem {}: bad bounds [{}, {}] in coordinate {}", name_,
                                                    lower_[j], upper_[j], j + 1));
        if (!std::isfinite(upper_[j] - lower_[j]))
            throw std::invalid_argument(fmt::format(
                "problem {}: bounds [{}, {}] in coordinate {} are wider than a double holds (upper - lower "
                "overflows, so uniform samples of the box would be infinite)",
                name_, lower_[j], upper_[j], j + 1));
    }
}

}  // namespace mh
