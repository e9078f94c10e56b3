// Optimizers from Python: a Python class registered in the C++ registry
// (mhbench.register), the evaluation context it sees (Context) and the run's
// generator (Rng); the registry's contents (algorithms, describe).
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "optimizers/optimizer.hpp"
#include "python/src/common.hpp"

namespace mh::python {
namespace {

// The EvalContext of a run, seen from Python. It dies with the run: afterwards
// every method raises RuntimeError instead of touching freed memory.
class Context {
public:
    Context(EvalContext& ctx, std::string algorithm) : ctx_(&ctx), seed_(ctx.rng().state()), algorithm_(std::move(algorithm)) {}

    EvalContext& get() const {
        if (!ctx_)
            throw std::runtime_error(fmt::format("the evaluation context of a run of {} was used after the run ended "
                                                 "(keep no reference to ctx beyond minimise)", algorithm_));
        return *ctx_;
    }
    void end() { ctx_ = nullptr; }
    std::uint64_t seed() const { return seed_; }
    const std::string& algorithm() const { return algorithm_; }

    py::object lower, upper, generator;  // cached

private:
    EvalContext* ctx_;
    std::uint64_t seed_;
    std::string algorithm_;
};

// ctx.rng: draws from the run's SplitMix64 stream (optimizers/rng.hpp), one
// draw per element in C order, as the C++ conversions give them.
struct RngView {
    std::shared_ptr<Context> owner;
    Rng& rng() const { return owner->get().rng(); }
};

py::module_& numpy() {
    static py::module_* np = new py::module_(py::module_::import("numpy"));
    return *np;
}

std::vector<py::ssize_t> shape_of(py::handle size) {
    if (size.is_none()) return {};
    if (PyLong_Check(size.ptr())) return {size.cast<py::ssize_t>()};
    return size.cast<std::vector<py::ssize_t>>();
}

// Two parameters broadcast against each other (and `size`), filled by draw(a, b).
template <class Draw>
py::object fill2(Rng& rng, py::handle a, py::handle b, py::handle size, Draw draw) {
    if (size.is_none() && (PyFloat_Check(a.ptr()) || PyLong_Check(a.ptr())) &&
        (PyFloat_Check(b.ptr()) || PyLong_Check(b.ptr())))
        return py::float_(draw(rng, a.cast<double>(), b.cast<double>()));
    auto& np = numpy();
    py::object shape = size.is_none() ? py::object(np.attr("broadcast")(a, b).attr("shape")) : py::object(py::cast(shape_of(size)));
    auto A = DoubleArray::ensure(np.attr("broadcast_to")(a, shape));
    auto B = DoubleArray::ensure(np.attr("broadcast_to")(b, shape));
    if (!A || !B) throw py::error_already_set();
    py::array_t<double> out(shape.cast<std::vector<py::ssize_t>>());
    double* o = out.mutable_data();
    for (py::ssize_t i = 0; i < out.size(); ++i) o[i] = draw(rng, A.data()[i], B.data()[i]);
    return out;
}


// A Python optimizer instance running one run.
class PythonOptimizer final : public Optimizer {
public:
    PythonOptimizer(py::object instance, std::string name) : instance_(std::move(instance)), name_(std::move(name)) {}
    ~PythonOptimizer() override {
        py::gil_scoped_acquire gil;
        instance_ = py::object();
    }
    void minimise(EvalContext& ctx) override {
        py::gil_scoped_acquire gil;
        auto c = std::make_shared<Context>(ctx, name_);
        struct End {
            Context& c;
            ~End() { c.end(); }
        } end{*c};
        try {
            instance_.attr("minimise")(c);
        } catch (py::error_already_set& e) {
            static auto* budget = new py::object(py::module_::import("mhbench._core").attr("BudgetExhausted"));
            if (e.matches(*budget)) throw BudgetExhausted{};
            throw_python_error(e, fmt::format("Python optimizer {}", name_));
        }
    }

private:
    py::object instance_;
    std::string name_;
};

py::object typed_value(const Params& p, const ParamSpec& s) {
    switch (s.type) {
        case ParamType::Real: return py::float_(p.real(s.name));
        case ParamType::Integer: return py::int_(p.integer(s.name));
        case ParamType::Boolean: return py::bool_(p.boolean(s.name));
        case ParamType::Choice: return py::str(p.choice(s.name));
    }
    return py::none();
}

// params: (name, type, default, min, max, choices, help) tuples from mhbench.register.
void register_class(py::object cls, const std::string& name, const std::string& description,
                    const std::string& reference, const std::vector<py::tuple>& params, int min_population,
                    const std::string& budget_note, bool outside) {
    if (Registry::instance().find(name))
        throw std::invalid_argument(fmt::format("register: an algorithm named '{}' is registered already (names are "
                                                "unique in the process; give the class another info().name)", name));
    AlgorithmInfo info;
    info.name = name;
    info.description = description;
    info.reference = reference;
    info.min_population = min_population;
    info.budget_note = budget_note;
    info.may_evaluate_outside_bounds = outside;
    for (const auto& t : params) {
        const auto pname = t[0].cast<std::string>();
        const auto type = t[1].cast<std::string>();
        const auto help = t[6].cast<std::string>();
        if (type == "real")
            info.params.push_back(ParamSpec::real(pname, t[2].cast<double>(), t[3].cast<double>(), t[4].cast<double>(), help));
        else if (type == "integer")
            info.params.push_back(ParamSpec::integer(pname, t[2].cast<long long>(), t[3].cast<long long>(),
                                                     t[4].cast<long long>(), help));
        else if (type == "boolean")
            info.params.push_back(ParamSpec::boolean(pname, t[2].cast<bool>(), help));
        else if (type == "choice")
            info.params.push_back(ParamSpec::choice(pname, t[2].cast<std::string>(), t[5].cast<std::vector<std::string>>(), help));
        else
            throw std::invalid_argument(fmt::format("register {}: parameter {} has type '{}' (real, integer, boolean, choice)",
                                                    name, pname, type));
    }
    [[maybe_unused]] const Params defaults(name, info.params);  // the defaults must be valid
    // The class lives as long as the registry: one reference kept for good.
    PyObject* c = cls.release().ptr();
    const auto specs = info.params;
    info.make = [c, name, specs](const Params& p) -> std::unique_ptr<Optimizer> {
        py::gil_scoped_acquire gil;
        try {
            py::dict d;
            for (const auto& s : specs) d[py::str(s.name)] = typed_value(p, s);
            return std::make_unique<PythonOptimizer>(py::handle(c)(d), name);
        } catch (py::error_already_set& e) {
            throw_python_error(e, fmt::format("Python optimizer {} (its constructor)", name));
        }
    };
    Registry::instance().add(std::move(info));
}

py::object default_value(const ParamSpec& s) {
    switch (s.type) {
        case ParamType::Real: return py::float_(std::stod(s.default_value));
        case ParamType::Integer: return py::int_(std::stoll(s.default_value));
        case ParamType::Boolean: return py::bool_(s.default_value == "true");
        case ParamType::Choice: return py::str(s.default_value);
    }
    return py::none();
}

py::dict describe(const std::string& name) {
    const auto* a = Registry::instance().find(name);
    if (!a) {
        try {
            Registry::instance().get(name);
        } catch (const std::invalid_argument& e) {
            throw py::key_error(e.what());
        }
    }
    py::list params;
    for (const auto& s : a->params) {
        py::dict p(py::arg("name") = s.name, py::arg("type") = s.type_name(), py::arg("default") = default_value(s),
                   py::arg("range") = s.range_text(), py::arg("help") = s.help);
        if (s.type == ParamType::Real || s.type == ParamType::Integer) {
            p["min"] = s.type == ParamType::Integer ? py::object(py::int_(static_cast<long long>(s.min))) : py::float_(s.min);
            p["max"] = s.type == ParamType::Integer ? py::object(py::int_(static_cast<long long>(s.max))) : py::float_(s.max);
        }
        if (s.type == ParamType::Choice) p["choices"] = s.choices;
        params.append(p);
    }
    return py::dict(py::arg("name") = a->name, py::arg("description") = a->description,
                    py::arg("reference") = a->reference, py::arg("params") = params,
                    py::arg("min_population") = a->min_population,
                    py::arg("may_evaluate_outside_bounds") = a->may_evaluate_outside_bounds,
                    py::arg("budget_note") = a->budget_note);
}

}  // namespace

void bind_optimizers(py::module_& m) {
    py::class_<RngView>(m, "Rng", R"(The run's seeded generator: SplitMix64 with mhbench's conversions
(optimizers/rng.hpp). Arrays are filled one draw per element in C order, the
values the C++ conversions give in that order, so a numpy optimizer and its
C++ twin draw the same numbers.)")
        .def("uniform", [](const RngView& r, py::object low, py::object high, py::object size) {
                 return fill2(r.rng(), low, high, size, [](Rng& g, double a, double b) { return g.uniform(a, b); });
             }, py::arg("low") = 0.0, py::arg("high") = 1.0, py::arg("size") = py::none(),
             "low + u * (high - low), u uniform in [0, 1); low and high broadcast (e.g. ctx.lower, ctx.upper)")
        .def("normal", [](const RngView& r, py::object loc, py::object scale, py::object size) {
                 return fill2(r.rng(), loc, scale, size, [](Rng& g, double a, double b) { return g.normal(a, b); });
             }, py::arg("loc") = 0.0, py::arg("scale") = 1.0, py::arg("size") = py::none(),
             "loc + scale * N(0, 1) (Box-Muller, one variate per draw)")
        .def("cauchy", [](const RngView& r, py::object loc, py::object scale, py::object size) {
                 return fill2(r.rng(), loc, scale, size, [](Rng& g, double a, double b) { return g.cauchy(a, b); });
             }, py::arg("loc") = 0.0, py::arg("scale") = 1.0, py::arg("size") = py::none(),
             "loc + scale * tan(pi * (u - 0.5))")
        .def("random", [](const RngView& r, py::object size) {
                 return fill2(r.rng(), py::float_(0.0), py::float_(1.0), size, [](Rng& g, double, double) { return g.uniform(); });
             }, py::arg("size") = py::none(), "Uniform in [0, 1)")
        .def("integers", [](const RngView& r, long long low, std::optional<long long> high, py::object size, bool endpoint) -> py::object {
                 long long a = high ? low : 0, b = high ? *high : low;
                 if (!endpoint) --b;
                 if (b < a) throw std::invalid_argument(fmt::format("integers: empty range (low {}, high {})", low, high ? *high : low));
                 auto& g = r.rng();
                 if (size.is_none()) return py::int_(g.integer(a, b));
                 py::array_t<long long> out(shape_of(size));
                 for (py::ssize_t i = 0; i < out.size(); ++i) out.mutable_data()[i] = g.integer(a, b);
                 return out;
             }, py::arg("low"), py::arg("high") = py::none(), py::arg("size") = py::none(), py::arg("endpoint") = false,
             "Integers in [low, high) ([low, high] with endpoint=True; [0, low) if high is None), as numpy's")
        .def("permutation", [](const RngView& r, int n) {
                 if (n < 0) throw std::invalid_argument("permutation: n must be >= 0");
                 const auto p = r.rng().permutation(n);
                 py::array_t<long long> out(n);
                 for (int i = 0; i < n; ++i) out.mutable_data()[i] = p[static_cast<std::size_t>(i)];
                 return out;
             }, py::arg("n"), "A permutation of 0 .. n-1 (Fisher-Yates from the back)")
        .def_property_readonly("state", [](const RngView& r) { return r.rng().state(); }, "The 64-bit state")
        .def("__repr__", [](const RngView& r) { return fmt::format("<mhbench.Rng SplitMix64 state=0x{:016x}>", r.rng().state()); });

    py::class_<Context, std::shared_ptr<Context>>(m, "Context", R"(What a Python optimizer sees of its run (the C++ EvalContext).

The context counts evaluations and makes spending beyond max_fes
impossible: an evaluation with no budget left raises BudgetExhausted, which
ends the run normally when it leaves minimise(). It keeps the best point and
the convergence trace. Valid during minimise() only.)")
        .def_property_readonly("dim", [](const Context& c) { return c.get().dim(); })
        .def_property_readonly("lower", [](Context& c) {
            if (!c.lower) c.lower = to_numpy(c.get().lower());
            return c.lower;
        }, "Lower bounds, a read-only (D,) array")
        .def_property_readonly("upper", [](Context& c) {
            if (!c.upper) c.upper = to_numpy(c.get().upper());
            return c.upper;
        }, "Upper bounds, a read-only (D,) array")
        .def_property_readonly("population", [](const Context& c) { return c.get().population(); })
        .def_property_readonly("max_fes", [](const Context& c) { return c.get().max_fes(); })
        .def_property_readonly("used", [](const Context& c) { return c.get().used(); })
        .def_property_readonly("remaining", [](const Context& c) { return c.get().remaining(); })
        .def_property_readonly("exhausted", [](const Context& c) { return c.get().exhausted(); })
        .def_property_readonly("best_value", [](const Context& c) { return c.get().best_value(); })
        .def_property_readonly("best_point", [](const Context& c) { return to_numpy(c.get().best_point()); })
        .def_property_readonly("seed", [](const Context& c) { return c.seed(); }, "The run's seed")
        .def_property_readonly("rng", [](const std::shared_ptr<Context>& c) { c->get(); return RngView{c}; },
                               "The run's seeded generator (mhbench.Rng)")
        .def("numpy_generator", [](Context& c) {
            c.get();
            if (!c.generator) {
                auto& np = numpy();
                c.generator = np.attr("random").attr("Generator")(np.attr("random").attr("PCG64")(c.seed()));
            }
            return c.generator;
        }, "A numpy.random.Generator (PCG64) seeded from the run's seed; the same object on every call")
        .def("evaluate", [](const Context& c, py::handle x) {
            auto& ctx = c.get();
            auto a = as_points(x, ctx.dim(), "ctx.evaluate");
            if (a.ndim() != 1) throw std::invalid_argument(fmt::format("ctx.evaluate: one point of shape ({},), got a batch (use evaluate_batch)", ctx.dim()));
            const std::span<const double> xs(a.data(), static_cast<std::size_t>(a.size()));
            check_finite(xs, ctx.dim(), "ctx.evaluate");
            return ctx.evaluate(xs);
        }, py::arg("x"), "f(x) for one point; raises BudgetExhausted with no budget left")
        .def("evaluate_batch", [](const Context& c, py::handle x) {
            auto& ctx = c.get();
            auto a = as_points(x, ctx.dim(), "ctx.evaluate_batch");
            if (a.ndim() != 2) throw std::invalid_argument(fmt::format("ctx.evaluate_batch: a batch of shape (n, {}), got one point (use evaluate)", ctx.dim()));
            const std::span<const double> xs(a.data(), static_cast<std::size_t>(a.size()));
            check_finite(xs, ctx.dim(), "ctx.evaluate_batch");
            py::array_t<double> out(a.shape(0));
            {
                py::gil_scoped_release nogil;
                ctx.evaluate_batch(xs, {out.mutable_data(), static_cast<std::size_t>(a.shape(0))});
            }
            return out;
        }, py::arg("X"), R"(f for the n points of an (n, D) array -> (n,) array. With r < n
evaluations left the first r are evaluated and the rest are +inf; with none
left it raises BudgetExhausted.)")
        .def("__repr__", [](const Context& c) {
            const auto& x = c.get();
            return fmt::format("<mhbench.Context of {}: D={} population={} used {} of {} evaluations>", c.algorithm(),
                               x.dim(), x.population(), x.used(), x.max_fes());
        });

    m.def("_register", &register_class);
    m.def("_algorithms", [] { return Registry::instance().names(); });
    m.def("_describe", &describe, py::arg("name"));
}

}  // namespace mh::python
