// mhbench._core: the C++ side of the Python package mhbench (python/mhbench/).
// The module's parts: problems.cpp (problems and function problems),
// optimizers.cpp (Python optimizers, their context and generator),
// studies.cpp (minimize, studies, run logs, export). docs/python.md.
#include <cmath>
#include <cstring>
#include <mutex>

#include <fmt/format.h>

#include "python/src/common.hpp"

#include "optimizers/context.hpp"

namespace mh::python {
namespace {

// The first Python error since the last take_python_error(); never destroyed
// (a Python object must not outlive the interpreter in a static).
struct ErrorSlot {
    std::mutex mutex;
    std::shared_ptr<py::object> first;
};
ErrorSlot& slot() {
    static auto* s = new ErrorSlot;
    return *s;
}

// A Python object owned from C++ code that may run without the GIL: released under it.
std::shared_ptr<py::object> keep(py::object o) {
    return {new py::object(std::move(o)), [](py::object* p) {
                py::gil_scoped_acquire gil;
                delete p;
            }};
}

}  // namespace

void check_finite(std::span<const double> xs, int dim, const char* what) {
    constexpr std::uint64_t exponent = 0x7FF0000000000000ULL;
    bool bad = false;
    for (double v : xs) {  // exponent all ones: NaN or Inf (vectorises, unlike std::isfinite)
        std::uint64_t u;
        std::memcpy(&u, &v, sizeof u);
        bad |= (u & exponent) == exponent;
    }
    if (!bad) return;
    for (std::size_t i = 0; i < xs.size(); ++i)
        if (!std::isfinite(xs[i])) {
            const auto d = static_cast<std::size_t>(dim);
            throw std::invalid_argument(fmt::format("{}: point {}, coordinate {} is {} (NaN and Inf are not points)",
                                                    what, i / d, i % d, xs[i]));
        }
}

DoubleArray as_points(py::handle x, int dim, const char* what) {
    auto a = DoubleArray::ensure(x);
    if (!a) {
        PyErr_Clear();
        throw py::type_error(fmt::format("{}: expected an array of numbers, got {}", what,
                                         py::str(py::type::handle_of(x).attr("__name__")).cast<std::string>()));
    }
    if (a.ndim() == 1) {
        if (a.shape(0) != dim)
            throw std::invalid_argument(fmt::format("{}: a point of {} coordinates, expected {} (the dimension)", what,
                                                    a.shape(0), dim));
    } else if (a.ndim() == 2) {
        if (a.shape(1) != dim)
            throw std::invalid_argument(fmt::format("{}: points of shape ({}, {}), expected (n, {}) (the dimension)",
                                                    what, a.shape(0), a.shape(1), dim));
    } else {
        throw std::invalid_argument(fmt::format("{}: an array with {} dimensions, expected one point (D,) or a batch "
                                                "(n, D) with D = {}", what, a.ndim(), dim));
    }
    return a;
}

py::array_t<double> to_numpy(std::span<const double> v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

void throw_python_error(py::error_already_set& e, const std::string& where) {
    py::object value = e.value() ? py::reinterpret_borrow<py::object>(e.value()) : py::none();
    const std::string type = e.type() ? py::str(e.type().attr("__name__")).cast<std::string>() : "Exception";
    const std::string text = py::str(value).cast<std::string>();
    auto kept = keep(value);
    {
        std::lock_guard g(slot().mutex);
        if (!slot().first) slot().first = kept;
    }
    throw PythonError(fmt::format("{} raised {}{}{}", where, type, text.empty() ? "" : ": ", text), kept);
}

py::object take_python_error() {
    std::shared_ptr<py::object> e;
    {
        std::lock_guard g(slot().mutex);
        e.swap(slot().first);
    }
    return e ? *e : py::none();
}

}  // namespace mh::python

PYBIND11_MODULE(_core, m) {
    namespace py = pybind11;
    using namespace mh::python;
    m.doc() = "The C++ core of mhbench (use the package mhbench, not this module)";
    py::register_exception<mh::BudgetExhausted>(m, "BudgetExhausted", PyExc_Exception);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const PythonError& e) {
            const py::object& o = *e.exception();
            if (o.is_none()) PyErr_SetString(PyExc_RuntimeError, e.what());
            else PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(o.ptr())), o.ptr());
        }
    });
    m.def("_take_python_error", &take_python_error,
          "The first Python exception raised inside C++ since the last call, or None");
    bind_problems(m);
    bind_optimizers(m);
    bind_studies(m);
}
