"""mhbench from Python: the exact CEC2022, UAV and basic problems at C++ speed,
every registered optimizer, optimizers written in Python, and the study
harness (budget, seeding, run log, reports, statistics, figures).

    >>> import mhbench
    >>> f = mhbench.problem("cec2022:F6", dim=10)
    >>> f(f.lower)                        # one point -> float
    >>> r = mhbench.minimize("SiMIDCS", f, max_fes=10_000, population=100, seed=1)

The guide, with a numpy PSO run against SiMIDCS and LSHADE in a study:
docs/python.md.
"""

from __future__ import annotations

import dataclasses
import json
import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

from . import _core
from ._core import BudgetExhausted, Context, Problem, Rng
from .report import Report, export_ioh, read_report

__all__ = [
    "AlgorithmInfo", "BudgetExhausted", "Context", "MinimizeResult", "Param", "Problem", "Report", "Rng",
    "RunError", "StudySummary", "algorithms", "describe", "export_ioh", "function_problem", "minimize",
    "problem", "problems", "read_report", "register", "run_study", "suites",
]

__version__ = "0.1.0"


class RunError(RuntimeError):
    """A run of a study failed (a Python optimizer or function raised). The
    runs finished before it are kept in the run log; the Python exception that
    caused it is ``__cause__``."""


# --- problems ---------------------------------------------------------------

def problem(id: str, dim: int, data_dir: Optional[Union[str, os.PathLike]] = None,
            bounds: Optional[Tuple[float, float]] = None) -> Problem:
    """The problem ``id`` ("suite:function", e.g. "cec2022:F6", "uav:s1-step40",
    "basic:sphere") at dimension ``dim``.

    ``data_dir``: the CEC2022 data files (default: $MHBENCH_CEC2022_DATA, then
    ~/.local/share/mhbench/cec2022). ``bounds``: (lo, hi) overriding the box of
    every coordinate. Unknown suites or functions raise KeyError; a dimension
    the function does not have raises ValueError, missing data files RuntimeError."""
    return _core._problem(id, int(dim), None if data_dir is None else os.fspath(data_dir),
                          None if bounds is None else (float(bounds[0]), float(bounds[1])))


def function_problem(f: Callable[[Any], Any], lower: Sequence[float], upper: Sequence[float], batch: bool = True,
                     optimum: Optional[float] = None, name: str = "function") -> Problem:
    """A Python function as a problem every registered optimizer can minimise.

    ``f(X)`` gets a read-only float64 view valid during the call only: with
    ``batch=True`` an (n, D) array of points, returning n values; with
    ``batch=False`` one point of shape (D,), returning a float (then a batch is
    one call per point). Single evaluations always call ``f`` with one point,
    so with ``batch=True`` ``f`` must accept both shapes and give the same
    value for a point either way. The GIL is taken for every call. ``lower``
    and ``upper`` give D; ``optimum`` is f* (errors are f - f*; without it they
    are f). Its id is "python:NAME"."""
    return _core._function_problem(f, lower, upper, bool(batch), None if optimum is None else float(optimum), name)


def problems(suite: Optional[str] = None) -> List[str]:
    """Every problem id ("cec2022:F1", ...), or those of one suite."""
    out = [f["id"] for s in _core._suites() if suite in (None, s["name"]) for f in s["functions"]]
    if suite is not None and not out:
        raise KeyError(f"unknown problem suite '{suite}' (suites: {', '.join(s['name'] for s in _core._suites())})")
    return out


def suites() -> List[Dict[str, Any]]:
    """The problem suites: name, description, and functions with the dimensions
    each is defined at (an empty list: the function fixes its dimension)."""
    return _core._suites()


# --- optimizers ---------------------------------------------------------------

def algorithms() -> List[str]:
    """The registered optimizers' names, sorted (C++ and those registered from Python)."""
    return _core._algorithms()


def describe(name: str) -> Dict[str, Any]:
    """One optimizer in full: description, reference, min_population,
    budget_note, may_evaluate_outside_bounds, and its parameters (name, type,
    default, min/max or choices, range text, help). KeyError for an unknown name."""
    return _core._describe(name)


@dataclasses.dataclass(frozen=True)
class Param:
    """A parameter of a Python optimizer (as mh::ParamSpec): build with
    Param.real / integer / boolean / choice."""
    name: str
    type: str
    default: Any
    min: float = -1e300
    max: float = 1e300
    choices: Tuple[str, ...] = ()
    help: str = ""

    @staticmethod
    def real(name: str, default: float, min: float, max: float, help: str) -> "Param":
        return Param(name, "real", float(default), float(min), float(max), (), help)

    @staticmethod
    def integer(name: str, default: int, min: int, max: int, help: str) -> "Param":
        return Param(name, "integer", int(default), min, max, (), help)

    @staticmethod
    def boolean(name: str, default: bool, help: str) -> "Param":
        return Param(name, "boolean", bool(default), 0, 1, (), help)

    @staticmethod
    def choice(name: str, default: str, choices: Sequence[str], help: str) -> "Param":
        return Param(name, "choice", str(default), 0, 0, tuple(choices), help)


@dataclasses.dataclass(frozen=True)
class AlgorithmInfo:
    """What a Python optimizer's ``info()`` returns (as mh::AlgorithmInfo; a
    dict with these keys works too)."""
    name: str
    description: str
    reference: str = ""
    params: Tuple[Param, ...] = ()
    min_population: int = 1
    budget_note: str = ""
    may_evaluate_outside_bounds: bool = False


def _as_info(cls: type) -> AlgorithmInfo:
    if not callable(getattr(cls, "info", None)) or not callable(getattr(cls, "minimise", None)):
        raise TypeError(f"register: {cls!r} needs an info() (static or class method) and a minimise(self, ctx)")
    info = cls.info()
    if isinstance(info, Mapping):
        d = dict(info)
        d["params"] = tuple(p if isinstance(p, Param) else Param(**p) for p in d.get("params", ()))
        info = AlgorithmInfo(**d)
    if not isinstance(info, AlgorithmInfo):
        raise TypeError(f"register: {cls.__name__}.info() must return mhbench.AlgorithmInfo or a dict, got {info!r}")
    return info


def register(cls: type) -> type:
    """Registers a Python optimizer class for this process (also usable as a
    class decorator); it then runs wherever a C++ optimizer does: minimize,
    run_study, studies mixing both.

    The class has ``info()`` (static or class method) returning an
    AlgorithmInfo, ``__init__(self, params)`` taking a dict of its validated
    parameter values (defaults included, typed), and ``minimise(self, ctx)``
    spending the budget of the mhbench.Context. A new instance runs each run.
    Draw every random number from ``ctx.rng`` or ``ctx.numpy_generator()`` and
    keep no state between runs, so results are reproducible for any thread
    count. A name that is registered already raises ValueError."""
    info = _as_info(cls)
    params = [(p.name, p.type, p.default, p.min, p.max, list(p.choices), p.help) for p in info.params]
    _core._register(cls, info.name, info.description, info.reference, params, int(info.min_population),
                    info.budget_note, bool(info.may_evaluate_outside_bounds))
    return cls


# --- one run ------------------------------------------------------------------

@dataclasses.dataclass(frozen=True, repr=False)
class MinimizeResult:
    """The outcome of minimize(): the best point ``x``, its value ``f`` and
    ``error`` (f - f*, f where f* is unknown), the ``evaluations`` used, the
    run's ``seed`` and the convergence trace (best-so-far error after
    ``trace_fes`` evaluations; ``improvement_*`` with record_improvements)."""
    algorithm: str
    problem: str
    dim: int
    seed: int
    x: Any
    f: float
    error: float
    evaluations: int
    trace_fes: Any
    trace_error: Any
    improvement_fes: Any
    improvement_error: Any
    params: Dict[str, str]
    wall_seconds: float

    def __repr__(self) -> str:
        return (f"MinimizeResult({self.algorithm} on {self.problem} D={self.dim}: f={self.f!r} "
                f"error={self.error!r} after {self.evaluations} evaluations, seed=0x{self.seed:016x})")


def _text(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, float) else str(v)


def minimize(algorithm: str, problem: Problem, max_fes: int, population: Optional[int] = None, seed: int = 0,
             *, run: int = 0, label: Optional[str] = None, checkpoints: Optional[Sequence[int]] = None,
             record_improvements: bool = False, **params: Any) -> MinimizeResult:
    """Minimises ``problem`` with the registered optimizer ``algorithm``.

    This is run ``run`` of a study with seed ``seed``: the run's seed is the
    harness's task seed of (seed, label, problem.label, D, run), so the numbers
    are those ``mhbench run`` gives for the same task. ``label`` defaults to
    the name, or with ``params`` to "NAME:k=v:..." in the order given, the
    label of ``mhbench run --algorithms NAME:k=v``. ``population`` defaults to
    100 (or the algorithm's minimum if larger); ``checkpoints`` to every 1 %
    and log-spaced counts. ``params`` override the algorithm's parameters."""
    info = _core._describe(algorithm)
    text = {k: _text(v) for k, v in params.items()}
    if label is None:
        label = algorithm + "".join(f":{k}={v}" for k, v in text.items())
    if population is None:
        population = max(100, info["min_population"])
    r = _core._minimize(algorithm, problem, int(max_fes), int(population), int(seed) & (2**64 - 1), int(run), label,
                        text, [int(c) for c in (checkpoints or [])], bool(record_improvements))
    return MinimizeResult(algorithm=r["algorithm"], problem=r["problem_id"], dim=r["dim"], seed=r["seed"], x=r["x"],
                          f=r["best"], error=r["error"], evaluations=r["evaluations"], trace_fes=r["trace_fes"],
                          trace_error=r["trace_error"], improvement_fes=r["improvement_fes"],
                          improvement_error=r["improvement_error"], params=r["params"],
                          wall_seconds=r["wall_seconds"])


# --- studies ------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class StudySummary:
    """What run_study() did: runs selected, already in the run log (skipped),
    run now, whether report.json was written, runs still missing, and the
    report's files (tables, statistics, figures)."""
    name: str
    out: str
    selected: int
    skipped: int
    ran: int
    report_written: bool
    missing: int
    files: Tuple[str, ...]


def run_study(study: Union[str, os.PathLike, Mapping[str, Any]], out: Union[str, os.PathLike], threads: int = 1,
              *, shard: Optional[str] = None, only: Optional[str] = None, force: bool = False,
              progress: bool = False, data_dir: Optional[Union[str, os.PathLike]] = None,
              report: bool = True) -> StudySummary:
    """Runs a study exactly as ``mhbench run STUDY --out OUT --threads N``: a
    study file (path) or a dict in the study-file format (docs/studies.md),
    with registered C++ and Python optimizers mixed. Finished runs in OUT's run
    log are skipped (resume); once the log is complete, OUT/report.json and
    (``report=True``) the tables, statistics.json and figures are written.

    ``threads`` runs that many runs at once. A Python optimizer's own code
    holds the GIL, so Python runs take turns while C++ runs (and the problem
    evaluations of ctx.evaluate_batch) proceed in parallel; every run has its
    own seed, context and optimizer instance, so the results are identical for
    any thread count. A failing run raises RunError (its Python exception is
    the cause); the runs finished before it stay in the run log."""
    if isinstance(study, Mapping):
        text, file, source = json.dumps(dict(study)), None, f"study {study.get('name', '(dict)')}"
    else:
        text, file, source = None, os.fspath(study), os.fspath(study)
    _core._take_python_error()
    try:
        s = _core._run_study(text, file, source, os.fspath(out), int(threads), shard or "", only or "", bool(force),
                             bool(progress), None if data_dir is None else os.fspath(data_dir), bool(report))
    except RuntimeError as e:
        cause = _core._take_python_error()
        if cause is not None:
            raise RunError(str(e)) from cause
        raise
    if s["kind"] == "uav":
        return StudySummary("uav", os.fspath(out), 0, 0, 0, True, 0, ())
    return StudySummary(s["name"], os.fspath(out), s["selected"], s["skipped"], s["ran"], s["report_written"],
                        s["missing"], tuple(s["files"]))
