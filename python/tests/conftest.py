"""Shared fixtures of the Python tests (run through ctest: tools/test.sh)."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("MHBENCH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SHARED = pathlib.Path(os.environ.get("MHBENCH_SHARED", SOURCE / ".." / "shared"))


@pytest.fixture(scope="session")
def reference_cases():
    """The 462 official CEC2022 reference points (../shared/cec2022/reference_values.json)."""
    path = SHARED / "cec2022" / "reference_values.json"
    with open(path) as f:
        return json.load(f)["cases"]


@pytest.fixture(scope="session")
def cli():
    """Runs the mhbench command line (MHBENCH_CLI, set by ctest) and returns its stdout."""
    exe = os.environ.get("MHBENCH_CLI", str(SOURCE / "build" / "tools" / "mhbench"))
    if not os.path.exists(exe):
        pytest.fail(f"the mhbench program {exe} is not built")

    def run(*args):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        assert p.returncode == 0, f"mhbench {' '.join(map(str, args))} failed:\n{p.stderr}"
        return p.stdout

    return run


def read_log(dir):
    """DIR/runs.jsonl as a dict key -> record without its wall time."""
    out = {}
    with open(pathlib.Path(dir) / "runs.jsonl") as f:
        for line in f:
            r = json.loads(line)
            r.pop("wall_seconds")
            out[f"{r['algorithm']}/{r['problem']}/{r['dim']}/{r['run']}"] = r
    return out


def report_without_timing(dir):
    """DIR/report.json without what depends on timing and machine (environment, wall_seconds)."""
    with open(pathlib.Path(dir) / "report.json") as f:
        r = json.load(f)
    r.pop("environment")
    for res in r["results"]:
        for run in res["runs"]:
            run.pop("wall_seconds")
    return r
