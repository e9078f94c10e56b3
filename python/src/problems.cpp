// Problems from Python: the registered suites (mhbench.problem) and a Python
// function as a problem (mhbench.function_problem).
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "experiments/suites/problems.hpp"
#include "python/src/common.hpp"

namespace mh::python {
namespace {

// A Python callable f as a Problem. f gets a read-only view of the point(s),
// valid during the call only; the GIL is taken for the call.
class FunctionProblem final : public Problem {
public:
    FunctionProblem(py::object f, std::string name, std::vector<double> lower, std::vector<double> upper,
                    std::optional<double> optimum, bool batch)
        : Problem(std::move(name), std::move(lower), std::move(upper), optimum), f_(std::move(f)), batch_(batch) {}
    ~FunctionProblem() override {
        py::gil_scoped_acquire gil;
        f_ = py::object();
    }

    double evaluate(std::span<const double> x) const override {
        py::gil_scoped_acquire gil;
        try {
            return value(f_(view(x, {static_cast<py::ssize_t>(dim())})), 0);
        } catch (py::error_already_set& e) {
            throw_python_error(e, fmt::format("function problem {}", name()));
        }
    }

    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
        if (!batch_) {
            for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * static_cast<std::size_t>(dim()), static_cast<std::size_t>(dim())));
            return;
        }
        py::gil_scoped_acquire gil;
        try {
            const auto n = static_cast<py::ssize_t>(out.size());
            py::object r = f_(view(xs, {n, static_cast<py::ssize_t>(dim())}));
            auto a = DoubleArray::ensure(r);
            if (!a || a.ndim() != 1 || a.shape(0) != n)
                throw std::invalid_argument(fmt::format("function problem {}: a batch of {} points must give {} values "
                                                        "(an array of shape ({},)), got {}", name(), n, n, n,
                                                        py::repr(r).cast<std::string>()));
            std::copy(a.data(), a.data() + n, out.begin());
        } catch (py::error_already_set& e) {
            throw_python_error(e, fmt::format("function problem {}", name()));
        }
    }

private:
    static py::array view(std::span<const double> x, std::vector<py::ssize_t> shape) {
        py::array a(py::dtype::of<double>(), shape, {}, x.data(), py::none());
        py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        return a;
    }
    double value(py::handle r, std::size_t) const {
        try {
            return r.cast<double>();
        } catch (const py::cast_error&) {
            throw py::type_error(fmt::format("function problem {}: f(x) must return a number, got {}", name(),
                                             py::repr(r).cast<std::string>()));
        }
    }

    py::object f_;
    bool batch_;
};

std::vector<double> bound_vector(py::handle b, int dim, const char* what) {
    auto a = DoubleArray::ensure(b);
    if (!a) {
        PyErr_Clear();
        throw py::type_error(fmt::format("function_problem: {} must be numbers", what));
    }
    if (a.ndim() != 1 || a.shape(0) != dim)
        throw std::invalid_argument(fmt::format("function_problem: {} has shape {}, expected ({},) like lower", what,
                                                py::str(a.attr("shape")).cast<std::string>(), dim));
    return {a.data(), a.data() + dim};
}

ProblemHandle make_function_problem(py::object f, py::handle lower, py::handle upper, bool batch,
                                    std::optional<double> optimum, const std::string& name) {
    if (!PyCallable_Check(f.ptr())) throw py::type_error("function_problem: f must be callable");
    auto lo = DoubleArray::ensure(lower);
    if (!lo || lo.ndim() != 1 || lo.shape(0) < 1) {
        PyErr_Clear();
        throw std::invalid_argument("function_problem: lower must be a 1-D array of at least one number (its length is D)");
    }
    const int dim = static_cast<int>(lo.shape(0));
    auto l = bound_vector(lower, dim, "lower");
    auto u = bound_vector(upper, dim, "upper");
    if (name.empty() || name.find_first_of(":/,") != std::string::npos)
        throw std::invalid_argument(fmt::format("function_problem: name '{}' must be non-empty, without ':', '/' or ','", name));
    auto p = std::make_shared<FunctionProblem>(std::move(f), "python:" + name, std::move(l), std::move(u), optimum, batch);
    return {p, "python:" + name, name};
}

// Unknown suites and functions are KeyError; other problems (dimension, data) ValueError.
ProblemHandle make_suite_problem(const std::string& id, int dim, std::optional<std::filesystem::path> data_dir,
                                 std::optional<std::pair<double, double>> bounds) {
    const auto [suite, function] = split_problem_id(id);
    const SuiteInfo* info = nullptr;
    for (const auto* s : SuiteRegistry::instance().all())
        if (s->name == suite) info = s;
    try {
        if (!info) SuiteRegistry::instance().get(suite);  // throws the registry's message
        bool known = false;
        for (const auto& f : info->functions) known = known || f == function;
        if (!known) make_problem(id, dim);  // throws the message naming the functions
    } catch (const std::invalid_argument& e) {
        throw py::key_error(e.what());
    }
    ProblemOptions o;
    o.data_dir = std::move(data_dir);
    o.bounds = bounds;
    std::shared_ptr<const Problem> p;
    {
        py::gil_scoped_release nogil;  // data files are read
        p = make_problem(id, dim, o);
    }
    return {p, id, function};
}

py::object call(const ProblemHandle& h, py::handle x) {
    const Problem& p = *h.problem;
    auto a = as_points(x, p.dim(), p.name().c_str());
    const std::span<const double> xs(a.data(), static_cast<std::size_t>(a.size()));
    if (a.ndim() == 1) {
        check_finite(xs, p.dim(), p.name().c_str());
        return py::float_(p.evaluate(xs));
    }
    py::array_t<double> out(a.shape(0));
    const std::span<double> o(out.mutable_data(), static_cast<std::size_t>(a.shape(0)));
    {
        py::gil_scoped_release nogil;
        check_finite(xs, p.dim(), p.name().c_str());
        p.evaluate_batch(xs, o);
    }
    return out;
}

std::string bounds_text(const Problem& p) {
    const auto lo = p.lower(), hi = p.upper();
    bool same = true;
    for (std::size_t i = 1; i < lo.size(); ++i) same = same && lo[i] == lo[0] && hi[i] == hi[0];
    return same ? fmt::format("[{}, {}]^{}", lo[0], hi[0], p.dim()) : "box bounds";
}

}  // namespace

void bind_problems(py::module_& m) {
    py::class_<ProblemHandle>(m, "Problem", R"(A box-bounded function to minimise (create with mhbench.problem or
mhbench.function_problem).

Calling it with one point (shape (D,)) gives a float; with a batch (shape
(n, D)) it gives an array of n values through the native batch path, the
same bits as one call per point. A C-contiguous float64 batch is used in
place, without a copy, and the GIL is released while it is evaluated, so
Python threads evaluate in parallel; other dtypes and orders are converted
once. NaN or Inf coordinates and wrong shapes raise ValueError.)")
        .def("__call__", &call, py::arg("x"), "f(x) for one point (D,) -> float, or a batch (n, D) -> (n,) array")
        .def_property_readonly("name", [](const ProblemHandle& h) { return h.problem->name(); },
                               "The problem's name, e.g. 'cec2022:F6'")
        .def_property_readonly("id", [](const ProblemHandle& h) { return h.id; }, "'suite:function' as studies name it")
        .def_property_readonly("label", [](const ProblemHandle& h) { return h.label; },
                               "The label a study gives it by default (the function name)")
        .def_property_readonly("dim", [](const ProblemHandle& h) { return h.problem->dim(); }, "The dimension D")
        .def_property_readonly("lower", [](const ProblemHandle& h) { return to_numpy(h.problem->lower()); },
                               "Lower bounds, a read-only (D,) array")
        .def_property_readonly("upper", [](const ProblemHandle& h) { return to_numpy(h.problem->upper()); },
                               "Upper bounds, a read-only (D,) array")
        .def_property_readonly("optimum", [](const ProblemHandle& h) { return h.problem->optimum(); },
                               "The known minimum value f*, or None")
        .def("__repr__", [](const ProblemHandle& h) {
            const auto& p = *h.problem;
            return fmt::format("<mhbench.Problem {} D={} {}{}>", p.name(), p.dim(), bounds_text(p),
                               p.optimum() ? fmt::format(" f*={}", *p.optimum()) : std::string());
        });

    m.def("_problem", &make_suite_problem, py::arg("id"), py::arg("dim"), py::arg("data_dir") = py::none(),
          py::arg("bounds") = py::none());
    m.def("_function_problem", &make_function_problem, py::arg("f"), py::arg("lower"), py::arg("upper"),
          py::arg("batch"), py::arg("optimum"), py::arg("name"));
    m.def("_suites", [] {
        py::list out;
        for (const auto* s : SuiteRegistry::instance().all()) {
            py::list functions;
            for (const auto& f : s->functions) {
                std::vector<int> dims;
                for (int d : s->dimensions)
                    if (s->defined(f, d)) dims.push_back(d);
                functions.append(py::dict(py::arg("id") = s->name + ":" + f, py::arg("dims") = dims));
            }
            out.append(py::dict(py::arg("name") = s->name, py::arg("description") = s->description,
                                py::arg("functions") = functions));
        }
        return out;
    });
}

}  // namespace mh::python
