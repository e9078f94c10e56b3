#!/usr/bin/env python3
"""Per-cell table of results/cec2022_analysis.md, assembled from the comparison.json files
that `mhbench compare-published` wrote (no statistics are computed here; every number, p value
and verdict is copied from those files).

Usage (from the repository root): python3 results/assemble_cells.py > /tmp/cells.md
"""
import json

R = "results"
seed = json.load(open(f"{R}/cec2022_10d_seed/comparison.json"))
variants = json.load(open(f"{R}/cec2022_10d_seed/comparison_variants.json"))
official = json.load(open(f"{R}/cec2022_10d_official/comparison.json"))
gkso100 = json.load(open(f"{R}/cec2022_10d_seed/comparison_gkso100.json"))


def index(c):
    return {(x["function"], x["published_algorithm"]): x for x in c["cells"] if x.get("ours")}


S, V, O, G = index(seed), index(variants), index(official), index(gkso100)


def num(v):
    a = abs(v)
    if a != 0 and (a < 1e-2 or a >= 1e5):
        return f"{v:.3e}"
    return f"{v:.4g}" if a < 100 else f"{v:.3f}"


def sd(v):
    return f"{v:.3e}" if v != 0 and abs(v) < 1e-2 else f"{v:.4g}"


def verdict(x):
    v = x["verdict"]
    if v == "inconsistent":
        return "**inconsistent**"
    return "consistent (rounding)" if x.get("within_rounding") and v == "consistent" else v


def ours(x):
    return f"{num(x['ours']['mean'])} | {sd(x['ours']['std'])} | {x['p']:.2g} | {verdict(x)}"


algs = []
for x in seed["cells"]:
    if x["published_algorithm"] not in algs:
        algs.append(x["published_algorithm"])
functions = seed["table"]["functions"] if isinstance(seed.get("table"), dict) and "functions" in seed["table"] else \
    [f"F{i}" for i in range(1, 13)]

print("| F | Algorithm (ours) | published mean | published std | seed: mean | std | p | verdict "
      "| official: mean | std | p | verdict |")
print("|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---|")
for a in algs:
    for f in functions:
        s = S[(f, a)]
        o = O[(f, a)]
        print(f"| {f} | {a} | {num(s['published']['mean'])} | {sd(s['published']['std'])} | {ours(s)} | {ours(o)} |")
        if a == "DCS":
            v = V[(f, a)]
            print(f"| {f} | DCS-reference (seed bounds) | | | {ours(v)} | | | | |")
        if a == "GKSO":
            g = G[(f, a)]
            v = V[(f, a)]
            print(f"| {f} | GKSO-100-iterations (40,100 cap) | | | {ours(g)} | | | | |")
            print(f"| {f} | GKSO-100-iterations-cut (10,000) | | | {ours(v)} | | | | |")
