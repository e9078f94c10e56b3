// Shared pieces of the Python extension mhbench._core: problem handles, the
// conversion of numpy arrays to points, and Python errors crossing C++.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "optimizers/problem.hpp"

namespace mh::python {

namespace py = pybind11;

// A C-contiguous float64 array: the same object when x is one already, else
// one converted copy (any dtype, order or sequence).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A problem as Python sees it: the shared C++ object plus the identity a study
// gives it (id "suite:function", label = the function name by default).
struct ProblemHandle {
    std::shared_ptr<const Problem> problem;
    std::string id;
    std::string label;
};

// x as points of dimension `dim`: 1-D (one point) or 2-D (n, dim). Throws
// ValueError (std::invalid_argument) naming `what` for another shape, and for
// NaN or Inf coordinates ("NaN and Inf are not points", as `mhbench eval`).
DoubleArray as_points(py::handle x, int dim, const char* what);
// Throws ValueError if any of the n*dim coordinates is NaN or Inf; needs no GIL.
void check_finite(std::span<const double> xs, int dim, const char* what);

// A read-only numpy copy of a span (bounds, best points).
py::array_t<double> to_numpy(std::span<const double> v);

// A Python exception raised in Python code that C++ called (a Python
// optimizer, a function problem) on its way back through C++. It holds the
// exception object (released under the GIL) and a message for C++ callers
// such as the study runner; translated back, Python sees the original
// exception. The first one of a run or study is also kept for
// take_python_error() (the study runner reports failures as text).
class PythonError : public std::runtime_error {
public:
    PythonError(const std::string& message, std::shared_ptr<py::object> exception)
        : std::runtime_error(message), exception_(std::move(exception)) {}
    const std::shared_ptr<py::object>& exception() const { return exception_; }

private:
    std::shared_ptr<py::object> exception_;
};

// Converts the Python exception `e` (GIL held) into PythonError, prefixing `where`.
[[noreturn]] void throw_python_error(py::error_already_set& e, const std::string& where);
// The first Python exception kept since the last call (None if there was none).
py::object take_python_error();

// Module parts.
void bind_problems(py::module_& m);
void bind_optimizers(py::module_& m);
void bind_studies(py::module_& m);

}  // namespace mh::python
