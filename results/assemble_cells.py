#!/usr/bin/env python3
"""The tables of results/cec2022_analysis.md, assembled from the comparison.json files that
`mhbench compare-published` wrote (no statistics are computed here; every number, p value and
verdict is copied from those files):

  * the cells whose default row is inconsistent with the published one, with every named variant
    of that row (seed study) and the summary counts (section "The 22 cells and the variants");
  * every cell (section "Every cell").

Usage (from the repository root): python3 results/assemble_cells.py > /tmp/cells.md; its output
is the end of cec2022_analysis.md from "## The 22 cells and the variants" on.
"""
import json

R = "results"
seed = json.load(open(f"{R}/cec2022_10d_seed/comparison.json"))
variants = json.load(open(f"{R}/cec2022_10d_seed/comparison_variants.json"))
official = json.load(open(f"{R}/cec2022_10d_official/comparison.json"))
gkso100 = json.load(open(f"{R}/cec2022_10d_seed/comparison_gkso100.json"))
cec2017 = json.load(open(f"{R}/cec2022_10d_seed/comparison_cec2017_schedule.json"))
cnepsin_code = json.load(open(f"{R}/cec2022_10d_seed/comparison_cnepsin_cec2017_code.json"))


def index(c):
    return {(x["function"], x["published_algorithm"]): x for x in c["cells"] if x.get("ours")}


S, V, O, G = index(seed), index(variants), index(official), index(gkso100)
C17, CC = index(cec2017), index(cnepsin_code)

# The named variants of a published row in the seed study: (our label, its comparison).
VARIANTS = {
    "DCS": [("DCS-reference", V)],
    "LSHADE_cnEpSin": [("LSHADE_cnEpSin-cec2017-schedule", C17), ("LSHADE_cnEpSin-cec2017-code", CC)],
    "LSHADE_SPACMA": [("LSHADE_SPACMA-cec2017-schedule", C17)],
    "GKSO": [("GKSO-100-iterations", G), ("GKSO-100-iterations-cut", V)],
}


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

def consistent(x):
    return x["verdict"] == "consistent"


def short(x):
    return f"{num(x['ours']['mean'])}, p = {x['p']:.2g}" + (" ✓" if consistent(x) else " ✗")


print("## The 22 cells and the variants")
print()
print("The cells of the seed study whose default row is inconsistent with the published row, with every")
print("named variant of that row in the seed study (reasons: \"The inconsistent cells\" above);")
print("✓ consistent, ✗ inconsistent (`compare-published`, alpha = 0.01).")
print()
print("| F | published row | published mean ± std | default | variants | consistent with |")
print("|---|---|---:|---|---|---|")
unexplained = []
for a in algs:
    for f in functions:
        s = S[(f, a)]
        if consistent(s):
            continue
        vs = [(lab, c[(f, a)]) for lab, c in VARIANTS.get(a, [])]
        ok = [lab for lab, x in vs if consistent(x)]
        if not ok:
            unexplained.append(f"{a} {f}")
        pub = f"{num(s['published']['mean'])} ± {sd(s['published']['std'])}"
        var = "; ".join(f"{lab}: {short(x)}" for lab, x in vs) or "—"
        print(f"| {f} | {a} | {pub} | {short(s)} | {var} | {', '.join(ok) or '**none**'} |")
print()
print("Per published row: consistent cells of the default and of each variant (seed study).")
print()
print("| published row | default | " + " | ".join(["variant", "consistent"] * 2) + " | default or a variant |")
print("|---|---:|---|---:|---|---:|---:|")
union = single = 0
for a in algs:
    row = [S[(f, a)] for f in functions]
    counts = [sum(consistent(x) for x in row)]
    cells = []
    for lab, c in VARIANTS.get(a, []):
        counts.append(sum(consistent(c[(f, a)]) for f in functions))
        cells += [lab, str(counts[-1])]
    cells += [""] * (4 - len(cells))
    u = sum(consistent(S[(f, a)]) or any(consistent(c[(f, a)]) for _, c in VARIANTS.get(a, [])) for f in functions)
    union += u
    single += max(counts)
    print(f"| {a} | {counts[0]} | " + " | ".join(cells) + f" | {u} |")
print()
print(f"**{union} of {len(algs) * len(functions)} cells reproduced by the default or by a named, documented "
      f"variant of the seed authors' likely setup** ({single} if every published row gets one setting only: "
      f"its best). Unexplained: {', '.join(unexplained) or 'none'}.")
print()
print("## Every cell")
print()
print("""Published mean and std (Tables 2 and 3), ours in the seed study (F11 on
[-600, 600], DCS seed rules) and in the official study, with Welch's p and the
verdict; the variants of cnEpSin, SPACMA, DCS and GKSO below their rows.
Assembled by `python3 results/assemble_cells.py` from the `comparison*.json`
files (as is the section above).
""")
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
        if a in ("LSHADE_cnEpSin", "LSHADE_SPACMA"):
            for lab, c in VARIANTS[a]:
                print(f"| {f} | {lab} | | | {ours(c[(f, a)])} | | | | |")
        if a == "GKSO":
            g = G[(f, a)]
            v = V[(f, a)]
            print(f"| {f} | GKSO-100-iterations (40,100 cap) | | | {ours(g)} | | | | |")
            print(f"| {f} | GKSO-100-iterations-cut (10,000) | | | {ours(v)} | | | | |")
