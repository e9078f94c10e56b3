"""The whole loop of docs/python.md, run from the doc's own code blocks: a
numpy PSO registered and run in a study next to SiMIDCS and LSHADE; threads
1 and 2 and a resumed run give identical reports; the C++ optimizers' runs are
the command line's; the run log read back through read_report and the
IOHprofiler export; a failing run keeps the run log."""

import json
import re

import pytest

import mhbench
from conftest import SOURCE, read_log, report_without_timing


def doc_blocks():
    text = (SOURCE / "docs" / "python.md").read_text()
    section = text.split("## The whole loop", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", section, re.S)


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    """Runs the doc's blocks in a fresh directory; returns their namespace and the directory."""
    import os
    d = tmp_path_factory.mktemp("doc")
    old = os.getcwd()
    os.chdir(d)
    try:
        ns = {}
        blocks = doc_blocks()
        assert len(blocks) == 3
        for b in blocks:
            exec(compile(b, "docs/python.md", "exec"), ns)
    finally:
        os.chdir(old)
    return ns, d


def test_the_loop_writes_what_mhbench_run_writes(example):
    ns, d = example
    out = d / "out" / "pso"
    assert ns["summary"].ran == 108 and ns["summary"].report_written
    for f in ("study.json", "runs.jsonl", "report.json", "statistics.json", "tables/mean_D10.md",
              "tables/results_D10.csv"):
        assert (out / f).exists(), f
    runs = ns["runs"]
    assert len(runs) == 108 and list(runs.algorithm.unique()) == ["PSO", "SiMIDCS", "LSHADE"]
    assert (runs.evaluations == 2000).all()
    log = read_log(out)
    for row in runs.itertuples():
        r = log[f"{row.algorithm}/{row.problem}/{row.dim}/{row.run}"]
        assert row.error == r["error"] and row.best == r["best_value"] and f"0x{row.seed:016x}" == r["seed"]
    traces = ns["traces"]
    assert len(traces) == 108 * len(json.load(open(out / "study.json"))["checkpoints"])
    assert set(ns["final"].index) == {"PSO", "SiMIDCS", "LSHADE"}
    assert "| PSO" in (out / "tables" / "mean_D10.md").read_text()


def test_threads_and_resume_give_identical_reports(example, tmp_path):
    ns, d = example
    want = report_without_timing(d / "out" / "pso")
    one = tmp_path / "one"
    mhbench.run_study(ns["study"], one, threads=1, report=False)
    assert report_without_timing(one) == want
    part = tmp_path / "part"
    s = mhbench.run_study(ns["study"], part, threads=2, only="PSO/F1?/*,SiMIDCS/", report=False)
    assert s.ran == 45 and not s.report_written and s.missing == 63
    s = mhbench.run_study(ns["study"], part, threads=2, report=False)
    assert (s.skipped, s.ran, s.report_written) == (45, 63, True)
    assert report_without_timing(part) == want


def test_cpp_optimizers_give_the_command_lines_runs(example, cli, tmp_path):
    ns, d = example
    study = dict(ns["study"], algorithms=["SiMIDCS", "LSHADE"])
    file = tmp_path / "study.json"
    file.write_text(json.dumps(study))
    cli("run", file, "--out", tmp_path / "cli", "--threads", "2", "--no-report", "--no-progress")
    mine = read_log(d / "out" / "pso")
    theirs = read_log(tmp_path / "cli")
    assert len(theirs) == 72
    for key, r in theirs.items():
        assert mine[key] == r, key
    # the IOHprofiler export of the command line and of Python write the same files
    # (the command line knows no Python optimizer, so it reads only this directory)
    cli("export", "ioh", tmp_path / "cli", "--out", tmp_path / "ioh_cli")
    s = mhbench.export_ioh(tmp_path / "cli", tmp_path / "ioh")
    assert s["runs"] == 72 and len(s["files"]) == 2 * 12 * 2
    for f in s["files"]:
        rel = f.split("/ioh/", 1)[1]
        assert (tmp_path / "ioh_cli" / rel).read_text() == open(f).read()


def test_read_report_without_pandas_and_the_ioh_export(example, tmp_path):
    ns, d = example
    out = d / "out" / "pso"
    rep = mhbench.read_report(out, pandas=False)
    assert isinstance(rep.runs, list) and rep.runs[0]["algorithm"] == "PSO" and rep.improvements == []
    assert rep.study["name"] == "pso_vs_simidcs_lshade"
    s = mhbench.export_ioh(out, tmp_path / "ioh")
    assert s["runs"] == 108 and s["missing"] == 0
    check_ioh(tmp_path / "ioh", read_log(out), json.load(open(out / "study.json")))


def check_ioh(root, log, study):
    """Reads the IOHprofiler files back and compares them with the run log."""
    checkpoints = study["checkpoints"]
    n = 0
    for alg in ("PSO", "SiMIDCS", "LSHADE"):
        for k in range(1, 13):
            info = (root / alg / f"IOHprofiler_f{k}.info").read_text().splitlines()
            assert len(info) == 3
            head = dict(re.findall(r"(\w+) = ('[^']*'|[^,]+)", info[0]))
            assert head == {"suite": "'cec2022'", "funcId": str(k), "funcName": f"'F{k}'", "DIM": "10",
                            "maximization": "'F'", "algId": f"'{alg}'", "algInfo": head["algInfo"]}
            assert info[1].startswith("%")
            path, *finals = [s.strip() for s in info[2].split(",")]
            assert path == f"data_f{k}/IOHprofiler_f{k}_DIM10.dat"
            blocks = (root / alg / path).read_text().split('"function evaluation" "best-so-far f(x)"\n')[1:]
            assert len(blocks) == len(finals) == 3
            for run, (block, final) in enumerate(zip(blocks, finals)):
                r = log[f"{alg}/F{k}/10/{run}"]
                rows = [line.split(" ") for line in block.strip().split("\n")]
                assert [int(e) for e, _ in rows] == checkpoints  # every checkpoint; the last is the last evaluation
                assert [float(v) for _, v in rows] == r["trace"]["error"]
                assert final == f"1:{r['fes']}|{rows[-1][1]}" and float(rows[-1][1]) == r["error"]
                n += 1
    assert n == 108


class Fails:
    @staticmethod
    def info():
        return mhbench.AlgorithmInfo("FailsOnF3", "raises on F3 (tests)")

    def __init__(self, params):
        pass

    def minimise(self, ctx):
        x = ctx.rng.uniform(ctx.lower, ctx.upper, size=(ctx.population, ctx.dim))
        ctx.evaluate_batch(x)
        if Fails.problem_of(ctx) == "F3":
            raise LookupError("F3 is not for me")
        while not ctx.exhausted:
            ctx.evaluate_batch(ctx.rng.uniform(ctx.lower, ctx.upper, size=(min(ctx.remaining, 10), ctx.dim)))

    @staticmethod
    def problem_of(ctx):
        return Fails.current.get(ctx.seed)


def test_a_failing_run_raises_and_keeps_the_run_log(tmp_path):
    Fails.current = {}
    mhbench.register(Fails)
    study = {"name": "fails", "algorithms": ["FailsOnF3", "RandomSearch"],
             "problems": [{"suite": "cec2022", "functions": ["F1", "F2", "F3"], "dims": [10]}],
             "runs": 2, "max_fes": 100, "population": 10, "seed": 1}
    for p in ("F1", "F2", "F3"):
        for run in range(2):
            Fails.current[mhbench._core._task_seed(1, "FailsOnF3", p, 10, run)] = p
    out = tmp_path / "fails"
    with pytest.raises(mhbench.RunError, match=r"Python optimizer FailsOnF3 raised LookupError: F3 is not for me") as e:
        mhbench.run_study(study, out, threads=1)
    assert isinstance(e.value.__cause__, LookupError)
    assert "runs finished and kept in" in str(e.value)
    log = read_log(out)
    assert set(log) == {"FailsOnF3/F1/10/0", "FailsOnF3/F1/10/1", "FailsOnF3/F2/10/0", "FailsOnF3/F2/10/1"}
    assert not (out / "report.json").exists()
    # a resumed run skips what is there and fails at the same run again
    with pytest.raises(mhbench.RunError):
        mhbench.run_study(study, out, threads=2)
    assert set(read_log(out)) >= set(log)
    # bad studies: the study reader's messages
    with pytest.raises(ValueError, match=r"field 'runz'|unknown field"):
        mhbench.run_study(dict(study, runz=1), tmp_path / "x")
    with pytest.raises(ValueError, match="NoSuchAlgorithm"):
        mhbench.run_study(dict(study, algorithms=["NoSuchAlgorithm"]), tmp_path / "y")
