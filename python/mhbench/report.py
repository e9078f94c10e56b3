"""A study directory's runs for analysis (read_report) and for IOHanalyzer (export_ioh)."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, NamedTuple, Union

from . import _core

_RUN_COLUMNS = ("algorithm", "optimizer", "problem", "problem_id", "dim", "run", "seed", "best", "error",
                "evaluations", "wall_seconds")
_TRACE_COLUMNS = ("algorithm", "problem", "dim", "run", "fes", "error")


class Report(NamedTuple):
    """The runs of a study directory: ``runs`` (one row per run), ``traces``
    (one row per checkpoint of every run: the best-so-far error after ``fes``
    evaluations), ``improvements`` (one row per recorded improvement; empty
    unless the study records them), and ``study`` (DIR/study.json as a dict).
    The frames are pandas DataFrames, or lists of dicts without pandas."""
    runs: Any
    traces: Any
    improvements: Any
    study: Dict[str, Any]


def _frames(rows: List[Dict[str, Any]], columns, pandas: bool):
    if not pandas:
        return rows
    import pandas as pd  # only where it is needed
    return pd.DataFrame(rows, columns=list(columns))


def read_report(dir: Union[str, os.PathLike], pandas: Union[bool, None] = None) -> Report:
    """Reads DIR/study.json and DIR/runs.jsonl (a complete study or not; runs
    in canonical order: algorithm, problem, dimension, run) in long format.

    ``pandas``: True gives DataFrames, False lists of dicts, None (default)
    DataFrames when pandas is installed. Columns of ``runs``: algorithm (the
    label), optimizer, problem (label), problem_id, dim, run, seed, best,
    error, evaluations, wall_seconds; of ``traces`` and ``improvements``:
    algorithm, problem, dim, run, fes, error."""
    if pandas is None:
        try:
            import pandas  # noqa: F401
            pandas = True
        except ImportError:
            pandas = False
    records = _core._read_runs(os.fspath(dir))
    runs, traces, improvements = [], [], []
    for r in records:
        runs.append({k: r[k] for k in _RUN_COLUMNS})
        key = {"algorithm": r["algorithm"], "problem": r["problem"], "dim": r["dim"], "run": r["run"]}
        for fes, err in zip(r["trace_fes"].tolist(), r["trace_error"].tolist()):
            traces.append({**key, "fes": fes, "error": err})
        for fes, err in zip(r["improvement_fes"].tolist(), r["improvement_error"].tolist()):
            improvements.append({**key, "fes": fes, "error": err})
    return Report(_frames(runs, _RUN_COLUMNS, pandas), _frames(traces, _TRACE_COLUMNS, pandas),
                  _frames(improvements, _TRACE_COLUMNS, pandas), json.loads(_core._study_json(os.fspath(dir))))


def export_ioh(dir: Union[str, os.PathLike], out: Union[str, os.PathLike]) -> Dict[str, Any]:
    """Writes DIR's run log in the IOHprofiler format IOHanalyzer reads, as
    ``mhbench export ioh DIR --out OUT`` does: OUT/LABEL/IOHprofiler_fK.info and
    OUT/LABEL/data_fK/IOHprofiler_fK_DIMd.dat per algorithm label, with the
    best-so-far error at every checkpoint (and every recorded improvement).
    Returns the number of runs, the files written and the runs still missing."""
    return _core._export_ioh(os.fspath(dir), os.fspath(out))
