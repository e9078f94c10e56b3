// The problem contract: what every optimizer minimises.
//
// A Problem is a box-bounded real function f: R^D -> R with a name and, where
// one is known, its optimum value f*. It knows nothing about suites, logging
// or budgets (the EvalContext in context.hpp counts evaluations); a problem
// built from data files names them (inputs()) so that a study can record
// what its values depend on.
//
// Contract for implementations:
//  * evaluate() and evaluate_batch() are const, allocate nothing and are safe
//    to call concurrently from many threads on the same object. Any scratch
//    space lives on the stack of the call (or is owned per thread).
//  * evaluate_batch(xs, out) evaluates n = out.size() points stored row-major
//    in xs (xs.size() == n * dim()): point i is xs[i*dim() .. i*dim()+dim()).
//    It gives exactly the values evaluate() gives, bit for bit, for every
//    point. It is where speed comes from: implement it natively (blocked over
//    points, vectorised across points) rather than as a loop over evaluate().
//  * Points outside the bounds are evaluated like any other point; repairing
//    them is the optimizer's business.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace mh {

// A file a problem was built from (e.g. an official CEC2022 data file) and
// the FNV-1a 64 of its bytes: the fingerprint a study records, so that a
// resume or merge with other data is refused.
struct InputFile {
    std::string path;
    std::uint64_t fnv1a64 = 0;
    friend bool operator==(const InputFile&, const InputFile&) = default;
};

class Problem {
public:
    virtual ~Problem() = default;

    const std::string& name() const noexcept { return name_; }
    int dim() const noexcept { return static_cast<int>(lower_.size()); }
    std::span<const double> lower() const noexcept { return lower_; }
    std::span<const double> upper() const noexcept { return upper_; }
    // The known global minimum value f*, if there is one.
    std::optional<double> optimum() const noexcept { return optimum_; }

    // The files the values depend on, in the order they were read (none for
    // a closed-form function).
    const std::vector<InputFile>& inputs() const noexcept { return inputs_; }

    // f(x) for one point, x.size() == dim().
    virtual double evaluate(std::span<const double> x) const = 0;

    // f for n = out.size() points, row-major in xs (xs.size() == n * dim()).
    virtual void evaluate_batch(std::span<const double> xs, std::span<double> out) const = 0;

protected:
    // Throws std::invalid_argument if the bounds are empty, of different
    // sizes, not finite, lower > upper anywhere, or so wide that upper -
    // lower overflows (a uniform sample of the box would be infinite).
    Problem(std::string name, std::vector<double> lower, std::vector<double> upper,
            std::optional<double> optimum);

    Problem(const Problem&) = default;
    Problem& operator=(const Problem&) = default;

    void set_inputs(std::vector<InputFile> files) { inputs_ = std::move(files); }

private:
    std::string name_;
    std::vector<double> lower_;
    std::vector<double> upper_;
    std::optional<double> optimum_;
    std::vector<InputFile> inputs_;
};

}  // namespace mh
