"""The IOHprofiler export of a study that records every improvement, read back."""

import json

import mhbench
from conftest import read_log


def test_every_improvement_is_exported(tmp_path):
    study = {"name": "improvements", "algorithms": ["RandomSearch", "LSHADE"],
             "problems": [{"id": "basic:sphere", "dims": [3, 5], "label": "sphere"},
                          {"suite": "cec2022", "functions": ["F6"], "dims": [10]}],
             "runs": 2, "max_fes": 300, "population": 20, "seed": 9, "record_improvements": True}
    out = tmp_path / "s"
    mhbench.run_study(study, out, threads=2, report=False)
    s = mhbench.export_ioh(out, tmp_path / "ioh")
    assert s["runs"] == 2 * 3 * 2 and s["missing"] == 0
    log = read_log(out)
    # labels are not all Fn: problems are numbered by their place in the study
    for alg in ("RandomSearch", "LSHADE"):
        for k, (label, dims) in enumerate([("sphere", (3, 5)), ("F6", (10,))], start=1):
            info = (tmp_path / "ioh" / alg / f"IOHprofiler_f{k}.info").read_text().splitlines()
            assert len(info) == 3 * len(dims)
            for b, dim in enumerate(dims):
                assert f"funcId = {k}, funcName = '{label}', DIM = {dim}," in info[3 * b]
                path = info[3 * b + 2].split(",")[0]
                assert path == f"data_f{k}/IOHprofiler_f{k}_DIM{dim}.dat"
                blocks = (tmp_path / "ioh" / alg / path).read_text().split('"function evaluation" "best-so-far f(x)"\n')[1:]
                for run, block in enumerate(blocks):
                    r = log[f"{alg}/{label}/{dim}/{run}"]
                    got = {int(e): float(v) for e, v in (line.split(" ") for line in block.strip().split("\n"))}
                    want = dict(zip(r["trace"]["fes"], r["trace"]["error"]))
                    want.update(zip(r["improvements"]["fes"], r["improvements"]["error"]))
                    assert got == want and max(got) == r["fes"] == 300
                    assert len(r["improvements"]["fes"]) > 3
                    values = [got[e] for e in sorted(got)]
                    assert values == sorted(values, reverse=True)  # best-so-far never rises
    # read_report gives the improvements too
    rep = mhbench.read_report(out)
    assert len(rep.improvements) == sum(len(r["improvements"]["fes"]) for r in log.values())
    assert json.loads((out / "study.json").read_text())["record_improvements"] is True
