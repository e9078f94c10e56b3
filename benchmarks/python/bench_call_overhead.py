#!/usr/bin/env python3
"""The cost of one call from Python for a batch of 100 points (CEC2022 F1 and
F12, D = 10), against the C++ figure of bench_cec2022 for the same batch: the
difference is what the Python call adds (the target: under 2 microseconds).
A measurement, not a test (tests never assert on time). docs/python.md.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/bench_call_overhead.py \
        [--bench build/benchmarks/bench_cec2022] [--repeat 7]
"""

import argparse
import json
import os
import subprocess
import sys
import time
import timeit

import numpy as np

import mhbench


def python_ns(f, x, number, repeat):
    """The best of `repeat` means over `number` calls, CPU ns per call (process
    time, as bench_cec2022's cpu_time: on a shared machine wall time mostly
    measures the other processes)."""
    t = timeit.Timer(lambda: f(x), timer=time.process_time)
    return min(t.repeat(repeat=repeat, number=number)) / number * 1e9


def cpp_ns(bench, functions):
    """ns per batch of 100 at D = 10 from bench_cec2022 (its batch benchmark), by function."""
    if not os.path.exists(bench):
        return {}
    flt = "^batch/F:(" + "|".join(str(k) for k in functions) + ")/D:10$"
    out = subprocess.run([bench, f"--benchmark_filter={flt}", "--benchmark_format=json",
                          "--benchmark_min_time=0.3"], capture_output=True, text=True, check=True).stdout
    res = {}
    for b in json.loads(out)["benchmarks"]:
        f = int(b["name"].split("/")[1].split(":")[1])  # batch/F:1/D:10, one batch of 100 points per iteration
        res[f] = b["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", default="build/benchmarks/bench_cec2022")
    ap.add_argument("--repeat", type=int, default=7)
    a = ap.parse_args()
    functions = (1, 12)
    x = np.random.default_rng(1).uniform(-100, 100, (100, 10))
    cpp = cpp_ns(a.bench, functions)
    print("| function | Python call, batch of 100 (ns) | C++ batch of 100 (ns) | Python adds (ns) |")
    print("|---|---:|---:|---:|")
    for k in functions:
        f = mhbench.problem(f"cec2022:F{k}", dim=10)
        number = max(200, int(2e5 / max(1.0, python_ns(f, x, 50, 1) / 1e3)))
        py = python_ns(f, x, number, a.repeat)
        c = cpp.get(k)
        print(f"| F{k} | {py:.0f} | {c:.0f} | {py - c:.0f} |" if c else f"| F{k} | {py:.0f} | (no {a.bench}) | |")
    # what a call costs with no work: a batch of one point of F1
    f1 = mhbench.problem("cec2022:F1", dim=10)
    one = x[:1].copy()
    print(f"\none point as a batch (1, 10), F1: {python_ns(f1, one, 200000, a.repeat):.0f} ns per call; "
          f"one point (10,): {python_ns(f1, x[0].copy(), 200000, a.repeat):.0f} ns per call")


if __name__ == "__main__":
    sys.exit(main())
