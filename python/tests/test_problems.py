"""Problems from Python: the official reference values, batch = single bit for
bit, threads, bad input."""

import math
import threading

import numpy as np
import pytest

import mhbench


def rel(got, want):
    return abs(got - want) / abs(want)


def test_all_reference_points(reference_cases):
    assert len(reference_cases) == 462
    problems = {}
    for c in reference_cases:
        key = (c["function"], c["dimension"])
        if key not in problems:
            problems[key] = mhbench.problem(f"cec2022:F{key[0]}", dim=key[1])
        p = problems[key]
        x = np.array(c["x"])
        single = p(x)
        assert isinstance(single, float)
        # the tolerance of test_cec2022 (the official code's own rounding; docs/cec2022.md)
        assert rel(single, c["f"]) <= 1e-10, (c["function"], c["dimension"], c["kind"], single, c["f"])
    # the batch path gives the same bits as the single one, per problem
    for (fn, d), p in problems.items():
        xs = np.array([c["x"] for c in reference_cases if (c["function"], c["dimension"]) == (fn, d)])
        batch = p(xs)
        assert batch.dtype == np.float64 and batch.shape == (len(xs),)
        singles = np.array([p(x) for x in xs])
        assert np.array_equal(batch.view(np.uint64), singles.view(np.uint64)), (fn, d)


def test_properties_and_repr():
    p = mhbench.problem("cec2022:F6", dim=10)
    assert p.name == "cec2022:F6" and p.id == "cec2022:F6" and p.label == "F6" and p.dim == 10
    assert p.optimum == 1800.0
    assert np.array_equal(p.lower, np.full(10, -100.0)) and np.array_equal(p.upper, np.full(10, 100.0))
    assert not p.lower.flags.writeable
    assert repr(p) == "<mhbench.Problem cec2022:F6 D=10 [-100, 100]^10 f*=1800>"
    q = mhbench.problem("cec2022:F11", dim=10, bounds=(-600, 600))
    assert q.upper[0] == 600.0
    assert "cec2022:F1" in mhbench.problems() and "basic:sphere" in mhbench.problems("basic")
    assert any(s["name"] == "uav" for s in mhbench.suites())


def test_every_suite_evaluates():
    for pid in ["basic:sphere", "basic:rastrigin", mhbench.problems("uav")[0]]:
        dims = next(f["dims"] for s in mhbench.suites() for f in s["functions"] if f["id"] == pid)
        p = mhbench.problem(pid, dim=dims[0] if dims else 3)
        rng = np.random.default_rng(3)
        xs = p.lower + rng.random((7, p.dim)) * (p.upper - p.lower)
        assert np.array_equal(p(xs), np.array([p(x) for x in xs]))
    assert mhbench.problem("basic:sphere", dim=3)(np.zeros(3)) == 0.0


def test_conversions_give_the_same_values():
    p = mhbench.problem("cec2022:F12", dim=10)
    x = np.random.default_rng(1).uniform(-80, 80, (5, 10))
    want = p(x)
    assert np.array_equal(p(np.asfortranarray(x)), want)       # another order: converted once
    assert np.array_equal(p(x.astype(np.float32)), p(x.astype(np.float32).astype(np.float64)))
    assert np.array_equal(p(x.tolist()), want)                  # a list of lists
    assert np.array_equal(p(x[::2]), want[::2])                 # a strided view
    assert p(x[0].tolist()) == want[0]
    assert p(np.empty((0, 10))).shape == (0,)


def test_bad_input():
    p = mhbench.problem("cec2022:F1", dim=10)
    with pytest.raises(ValueError, match=r"a point of 3 coordinates, expected 10"):
        p(np.zeros(3))
    with pytest.raises(ValueError, match=r"points of shape \(4, 3\), expected \(n, 10\)"):
        p(np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"an array with 3 dimensions"):
        p(np.zeros((2, 2, 10)))
    x = np.zeros((3, 10))
    x[2, 4] = np.nan
    with pytest.raises(ValueError, match=r"point 2, coordinate 4 is nan \(NaN and Inf are not points\)"):
        p(x)
    with pytest.raises(ValueError, match=r"coordinate 0 is inf"):
        p(np.full(10, np.inf))
    with pytest.raises(TypeError, match=r"expected an array of numbers"):
        p(object())
    with pytest.raises(TypeError, match=r"expected an array of numbers, got list"):
        p(["a"] * 10)
    with pytest.raises(KeyError, match=r"unknown problem suite 'cec2021'"):
        mhbench.problem("cec2021:F1", dim=10)
    with pytest.raises(KeyError, match=r"suite cec2022 has no function 'F13'"):
        mhbench.problem("cec2022:F13", dim=10)
    with pytest.raises(ValueError, match=r"expected SUITE:FUNCTION"):
        mhbench.problem("F1", dim=10)
    with pytest.raises(ValueError, match=r"dimension|D ="):
        mhbench.problem("cec2022:F6", dim=2)
    with pytest.raises(RuntimeError, match=r"data directory '/nonexistent' \(from --data-dir\) does not exist"):
        mhbench.problem("cec2022:F1", dim=10, data_dir="/nonexistent")


def test_four_threads_give_the_values_of_one():
    ps = [mhbench.problem(f"cec2022:F{k}", dim=10) for k in (1, 4, 7, 12)]
    xs = np.random.default_rng(7).uniform(-100, 100, (200, 10))
    want = [p(xs) for p in ps]
    got = [[None] * 8 for _ in ps]

    def work(t):
        for k, p in enumerate(ps):
            for rep in range(8):
                if rep % 4 == t:
                    got[k][rep] = p(xs)

    threads = [threading.Thread(target=work, args=(t,)) for t in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(len(ps)):
        for rep in range(8):
            assert np.array_equal(got[k][rep].view(np.uint64), want[k].view(np.uint64))


def test_function_problem():
    calls = []

    def sphere(x):
        calls.append(x.shape)
        assert not x.flags.writeable
        return (x * x).sum(axis=-1)

    p = mhbench.function_problem(sphere, [-5.0] * 3, [5.0] * 3, optimum=0.0, name="sphere3")
    assert p.id == "python:sphere3" and p.dim == 3 and p.optimum == 0.0
    assert p(np.array([1.0, 2.0, 2.0])) == 9.0
    assert np.array_equal(p(np.array([[1.0, 0, 0], [0, 0, 3.0]])), [1.0, 9.0])
    assert calls == [(3,), (2, 3)]
    q = mhbench.function_problem(lambda x: float(np.abs(x).sum()), [-1, -1], [1, 1], batch=False)
    assert np.array_equal(q(np.array([[1.0, -1.0], [0.5, 0.0]])), [2.0, 0.5])
    with pytest.raises(ValueError, match="expected"):
        mhbench.function_problem(sphere, [-1, -1], [1, 1, 1])
    with pytest.raises(ValueError):
        mhbench.function_problem(sphere, [1.0], [-1.0])  # lower > upper: the C++ check
    bad = mhbench.function_problem(lambda x: "x", [-1], [1])
    with pytest.raises(TypeError, match="must return a number"):
        bad(np.zeros(1))

    def raising(x):
        raise ArithmeticError("no value here")

    r = mhbench.function_problem(raising, [-1], [1])
    with pytest.raises(ArithmeticError, match="no value here"):
        r(np.zeros((2, 1)))
    # every registered C++ optimizer minimises it
    res = mhbench.minimize("LSHADE", p, max_fes=2000, population=30, seed=4)
    assert res.evaluations == 2000 and res.error < 1e-3 and res.f == p(res.x)
