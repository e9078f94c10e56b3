"""Optimizers from Python: minimize against the command line, a Python twin of
the C++ RandomSearch, the run's generator, the budget, failures."""

import json
import pathlib

import numpy as np
import pytest

import mhbench

M64 = 2**64 - 1


def splitmix64(state):
    """The SplitMix64 stream of optimizers/rng.hpp in plain Python integers."""
    while True:
        state = (state + 0x9E3779B97F4A7C15) & M64
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
        yield z ^ (z >> 31)


def uniform(u):
    return (u >> 11) * 2.0**-53


def test_minimize_gives_the_numbers_of_mhbench_run(cli, tmp_path):
    out = tmp_path / "cli"
    cli("run", "--algorithms", "SiMIDCS,LSHADE,EO:slots=top4", "--problems", "cec2022:F4,cec2022:F11", "--dims", "10",
        "--runs", "2", "--max-fes", "1500", "--population", "30", "--seed", "77", "--out", out, "--no-report",
        "--no-progress")
    log = [json.loads(line) for line in open(out / "runs.jsonl")]
    assert len(log) == 12
    problems = {p: mhbench.problem(f"cec2022:{p}", dim=10) for p in ("F4", "F11")}
    for r in log:
        name, _, variant = r["algorithm"].partition(":")
        params = dict(kv.split("=") for kv in variant.split(":")) if variant else {}
        m = mhbench.minimize(name, problems[r["problem"]], max_fes=1500, population=30, seed=77, run=r["run"], **params)
        assert f"0x{m.seed:016x}" == r["seed"]
        assert m.f == r["best_value"] and m.error == r["error"] and m.evaluations == r["fes"], r["algorithm"]
        assert m.x.tolist() == r["best_point"]
        assert m.trace_fes.tolist() == r["trace"]["fes"] and m.trace_error.tolist() == r["trace"]["error"]
    assert "SiMIDCS on cec2022:F4 D=10" in repr(mhbench.minimize("SiMIDCS", problems["F4"], 200, 30))


class PyRandomSearch:
    """The C++ RandomSearch in numpy: the box sampled row by row in batches of the population."""

    @staticmethod
    def info():
        return mhbench.AlgorithmInfo(name="PyRandomSearch", description="RandomSearch in numpy (tests)")

    def __init__(self, params):
        self.params = params

    def minimise(self, ctx):
        while not ctx.exhausted:
            n = min(ctx.population, ctx.remaining)
            ctx.evaluate_batch(ctx.rng.uniform(ctx.lower, ctx.upper, size=(n, ctx.dim)))


mhbench.register(PyRandomSearch)


def test_a_python_optimizer_draws_and_spends_as_its_cpp_twin():
    p = mhbench.problem("cec2022:F2", dim=10)
    for run in range(3):
        py = mhbench.minimize("PyRandomSearch", p, max_fes=1030, population=100, seed=5, run=run, label="RandomSearch")
        cpp = mhbench.minimize("RandomSearch", p, max_fes=1030, population=100, seed=5, run=run)
        assert py.seed == cpp.seed and py.f == cpp.f and py.evaluations == cpp.evaluations == 1030
        assert np.array_equal(py.x, cpp.x) and np.array_equal(py.trace_error, cpp.trace_error)
    assert "PyRandomSearch" in mhbench.algorithms()
    d = mhbench.describe("PyRandomSearch")
    assert d["description"] == "RandomSearch in numpy (tests)" and d["params"] == []


class Recorder:
    """Records what its context shows (tests)."""
    seen = {}

    @staticmethod
    def info():
        return {"name": "Recorder", "description": "records its context", "params": [
            mhbench.Param.real("step", 0.5, 0.0, 1.0, "a step"),
            mhbench.Param.integer("k", 3, 1, 10, "a count"),
            mhbench.Param.boolean("flag", False, "a switch"),
            mhbench.Param.choice("mode", "a", ["a", "b"], "a choice")],
            "min_population": 2}

    def __init__(self, params):
        Recorder.seen["params"] = dict(params)

    def minimise(self, ctx):
        s = Recorder.seen
        s.update(dim=ctx.dim, population=ctx.population, max_fes=ctx.max_fes, seed=ctx.seed, repr=repr(ctx))
        stream = splitmix64(ctx.seed)
        s["u"] = ctx.rng.uniform(size=(2, 3))
        s["u_want"] = np.array([uniform(next(stream)) for _ in range(6)]).reshape(2, 3)
        s["scalar"] = ctx.rng.uniform(-2.0, 3.0)
        s["scalar_want"] = -2.0 + uniform(next(stream)) * 5.0
        s["ints"] = ctx.rng.integers(10, size=50)
        s["normal"] = ctx.rng.normal(1.0, 2.0, size=4)
        s["perm"] = ctx.rng.permutation(8)
        g = ctx.numpy_generator()
        assert g is ctx.numpy_generator()
        s["numpy"] = g.random(3)
        x = ctx.rng.uniform(ctx.lower, ctx.upper)
        s["f"] = ctx.evaluate(x)
        s["batch"] = ctx.evaluate_batch(np.stack([x] * (ctx.max_fes + 1)))  # crosses the budget
        s["used"] = ctx.used
        try:
            ctx.evaluate(x)
        except mhbench.BudgetExhausted as e:
            s["exhausted"] = str(e)
        s["ctx"] = ctx
        ctx.evaluate(x)  # leaves minimise: the run ends normally


mhbench.register(Recorder)


def test_the_context_and_the_generator():
    p = mhbench.problem("cec2022:F1", dim=10)
    r = mhbench.minimize("Recorder", p, max_fes=5, population=7, seed=3, step=0.25, flag=True)
    s = Recorder.seen
    assert s["params"] == {"step": 0.25, "k": 3, "flag": True, "mode": "a"}
    assert s["seed"] == mhbench._core._task_seed(3, "Recorder:step=0.25:flag=true", "F1", 10, 0) == r.seed
    assert (s["dim"], s["population"], s["max_fes"]) == (10, 7, 5)
    assert s["repr"] == "<mhbench.Context of Recorder: D=10 population=7 used 0 of 5 evaluations>"
    assert np.array_equal(s["u"], s["u_want"]) and s["scalar"] == s["scalar_want"]
    assert s["ints"].min() >= 0 and s["ints"].max() <= 9 and s["ints"].dtype == np.int64
    assert sorted(s["perm"].tolist()) == list(range(8))
    assert np.array_equal(s["numpy"], np.random.Generator(np.random.PCG64(r.seed)).random(3))
    # the batch crossing the budget: 4 evaluated (5 - 1 used), the rest +inf
    assert s["used"] == 5 and np.all(np.isfinite(s["batch"][:4])) and np.all(np.isinf(s["batch"][4:]))
    assert s["exhausted"] == "evaluation budget exhausted"
    assert r.evaluations == 5 and r.f == min(s["f"], s["batch"][:4].min())
    # the context after its run
    with pytest.raises(RuntimeError, match="used after the run ended"):
        s["ctx"].evaluate(np.zeros(10))
    with pytest.raises(RuntimeError, match="used after the run ended"):
        s["ctx"].rng.uniform()
    # parameters are validated by the C++ ParamSpecs
    with pytest.raises(ValueError, match="step"):
        mhbench.minimize("Recorder", p, max_fes=5, population=7, step=2.0)
    with pytest.raises(ValueError, match="population 1 is below Recorder's minimum 2"):
        mhbench.minimize("Recorder", p, max_fes=5, population=1)
    d = mhbench.describe("Recorder")
    assert [q["name"] for q in d["params"]] == ["step", "k", "flag", "mode"]
    assert d["params"][0] == {"name": "step", "type": "real", "default": 0.5, "range": "[0, 1]", "help": "a step",
                              "min": 0.0, "max": 1.0}
    assert d["params"][3]["choices"] == ["a", "b"] and d["min_population"] == 2


def test_the_seeded_generator_matches_the_cpp_vectors():
    # test_rng pins Rng(42).uniform() = 0.7415648787718233, 0.1599103928769201, 0.27860113025513866
    stream = splitmix64(42)
    assert [uniform(next(stream)) for _ in range(3)] == [0.7415648787718233, 0.1599103928769201, 0.27860113025513866]


class Raiser:
    @staticmethod
    def info():
        return mhbench.AlgorithmInfo("Raiser", "raises after some evaluations")

    def __init__(self, params):
        pass

    def minimise(self, ctx):
        ctx.evaluate_batch(ctx.rng.uniform(ctx.lower, ctx.upper, size=(3, ctx.dim)))
        raise ZeroDivisionError("the optimizer's own bug")


class BadShapes:
    @staticmethod
    def info():
        return mhbench.AlgorithmInfo("BadShapes", "evaluates a wrong shape")

    def __init__(self, params):
        pass

    def minimise(self, ctx):
        ctx.evaluate_batch(np.zeros((2, ctx.dim + 1)))


class NaNPoints:
    @staticmethod
    def info():
        return mhbench.AlgorithmInfo("NaNPoints", "evaluates NaN")

    def __init__(self, params):
        pass

    def minimise(self, ctx):
        ctx.evaluate(np.full(ctx.dim, np.nan))


for cls in (Raiser, BadShapes, NaNPoints):
    mhbench.register(cls)


def test_failing_python_optimizers():
    p = mhbench.problem("cec2022:F1", dim=10)
    with pytest.raises(ZeroDivisionError, match="the optimizer's own bug"):
        mhbench.minimize("Raiser", p, max_fes=100)
    with pytest.raises(ValueError, match=r"ctx.evaluate_batch: points of shape \(2, 11\), expected \(n, 10\)"):
        mhbench.minimize("BadShapes", p, max_fes=100)
    with pytest.raises(ValueError, match=r"coordinate 0 is nan"):
        mhbench.minimize("NaNPoints", p, max_fes=100)
    with pytest.raises(KeyError, match="unknown algorithm|NoSuch"):
        mhbench.minimize("NoSuch", p, max_fes=100)
    with pytest.raises(KeyError):
        mhbench.describe("NoSuch")


def test_register_refuses_bad_classes():
    with pytest.raises(ValueError, match="registered already"):
        mhbench.register(Raiser)
    with pytest.raises(ValueError, match="registered already"):
        mhbench.register(type("X", (), {"info": staticmethod(lambda: mhbench.AlgorithmInfo("LSHADE", "")),
                                        "minimise": lambda self, ctx: None}))
    with pytest.raises(TypeError, match="needs an info"):
        mhbench.register(type("Y", (), {}))
    bad_default = type("Z", (), {"info": staticmethod(lambda: mhbench.AlgorithmInfo(
        "Zbad", "", params=(mhbench.Param.real("a", 5.0, 0.0, 1.0, "out of range"),))),
        "minimise": lambda self, ctx: None})
    with pytest.raises(ValueError, match="a"):
        mhbench.register(bad_default)
    assert "Zbad" not in mhbench.algorithms()
