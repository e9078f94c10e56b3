#!/usr/bin/env python3
"""Step lengths of UAV flights by the cost terms of the chosen plans.

usage: step_lengths.py OUT_PREFIX LABEL=DIR [LABEL=DIR ...]

Reads DIR/flights.jsonl of scenario runs (`mhbench uav run`), classifies every
executed step by the terms of its chosen plan (precedence C5 > C3 > C2 > C6 >
none: "interference", "cylinder", "terrain", "probes", "free") and by flight
phase (climbing: z rises by > 0.5 m; descending; level), and writes
OUT_PREFIX.md (tables), OUT_PREFIX_hist.dat (histograms of l by class, 0.25 m
bins) and OUT_PREFIX_phase_hist.dat (by phase).
"""
import json, sys, collections, math

CLASSES = ["free", "probes", "terrain", "cylinder", "interference"]

def classify(p):
    l, th, ph, c1, c2, c3, c4, c5, c6 = p[:9]
    if c5 > 0: return "interference"
    if c3 > 0: return "cylinder"
    if c2 > 0: return "terrain"
    if c6 > 0: return "probes"
    return "free"

def load(d):
    with open(d + "/flights.jsonl") as f:
        return [json.loads(line) for line in f if line.strip()]

def main():
    out = sys.argv[1]
    runs = [a.split("=", 1) for a in sys.argv[2:]]
    md = []
    hist = {}
    phase_hist = {}
    for label, d in runs:
        recs = load(d)
        by = collections.defaultdict(list)       # (alg, class) -> l
        phase = collections.defaultdict(list)    # (alg, phase) -> l
        mission = collections.defaultdict(list)  # (alg, mission) -> l
        for r in recs:
            alg = r["algorithm"]
            w = r["waypoints"]
            for k, p in enumerate(r["plans"]):
                l = p[0]
                c = classify(p)
                by[(alg, c)].append(l); by[("all", c)].append(l)
                dz = w[k + 1][2] - w[k][2]
                ph = "climb" if dz > 0.5 else ("descent" if dz < -0.5 else "level")
                phase[(alg, ph)].append(l); phase[("all", ph)].append(l)
                phase_hist.setdefault((label, ph), [0] * 33)[min(32, int((l - 2.0) / 0.25))] += 1
                mission[(alg, r["mission"])].append(l); mission[("all", r["mission"])].append(l)
        algs = sorted({r["algorithm"] for r in recs}, key=lambda a: [x["algorithm"] for x in recs].index(a))
        md.append(f"## {label} ({d})\n")
        md.append("Steps by the cost terms of the chosen plan: share of all steps, mean l, share with l < 9.9.\n")
        md.append("| algorithm | " + " | ".join(f"{c}: share, mean l, l<9.9" for c in CLASSES) + " | all: mean l |")
        md.append("|---|" + "---|" * (len(CLASSES) + 1))
        for a in ["all"] + algs:
            n = sum(len(by[(a, c)]) for c in CLASSES)
            cells = []
            tot = []
            for c in CLASSES:
                v = by[(a, c)]; tot += v
                if v:
                    cells.append(f"{len(v)/n:.3f}, {sum(v)/len(v):.2f}, {sum(1 for x in v if x < 9.9)/len(v):.2f}")
                else:
                    cells.append("-")
            md.append(f"| {a} | " + " | ".join(cells) + f" | {sum(tot)/len(tot):.3f} |")
        md.append("\nSteps by phase (z change of the step): share, mean l.\n")
        md.append("| algorithm | climb | level | descent |")
        md.append("|---|---|---|---|")
        for a in ["all"] + algs:
            n = sum(len(phase[(a, p)]) for p in ("climb", "level", "descent"))
            md.append(f"| {a} | " + " | ".join(
                (f"{len(phase[(a,p)])/n:.3f}, {sum(phase[(a,p)])/len(phase[(a,p)]):.2f}" if phase[(a, p)] else "-")
                for p in ("climb", "level", "descent")) + " |")
        md.append("\nMean step length per mission.\n")
        md.append("| algorithm | " + " | ".join(f"mission {m}" for m in (1, 2, 3, 4)) + " |")
        md.append("|---|---|---|---|---|")
        for a in ["all"] + algs:
            md.append(f"| {a} | " + " | ".join(
                (f"{sum(mission[(a,m)])/len(mission[(a,m)]):.3f}" if mission[(a, m)] else "-") for m in (1, 2, 3, 4)) + " |")
        md.append("")
        # histogram of all algorithms' steps per class, 0.25 m bins over [2, 10]
        for c in CLASSES:
            v = by[("all", c)]
            bins = [0] * 33
            for x in v:
                bins[min(32, int((x - 2.0) / 0.25))] += 1
            hist[(label, c)] = bins
    with open(out + ".md", "w") as f:
        f.write("\n".join(md) + "\n")
    with open(out + "_hist.dat", "w") as f:
        f.write("# step-length histograms (all algorithms), one index block per (run, class);\n"
                "# columns: bin centre l (m), steps, share of all steps of the run\n")
        for label, _ in runs:
            n = sum(sum(hist[(label, c)]) for c in CLASSES)
            for c in CLASSES:
                f.write(f"# {label} {c}\n")
                for b, k in enumerate(hist[(label, c)]):
                    f.write(f"{2.0 + 0.25 * b + 0.125:.3f} {k} {k / n:.6f}\n")
                f.write("\n\n")

    with open(out + "_phase_hist.dat", "w") as f:
        f.write("# step-length histograms (all algorithms) by phase, one index block per (run, phase) in the order\n"
                "# " + ", ".join(f"{l} {p}" for l, _ in runs for p in ("climb", "level", "descent")) + "\n"
                "# columns: bin centre l (m), steps, share of all steps of the run\n")
        for label, _ in runs:
            n = sum(sum(phase_hist.get((label, p), [0])) for p in ("climb", "level", "descent"))
            for p in ("climb", "level", "descent"):
                f.write(f"# {label} {p}\n")
                for b, k in enumerate(phase_hist.get((label, p), [0] * 33)):
                    f.write(f"{2.0 + 0.25 * b + 0.125:.3f} {k} {k / n:.6f}\n")
                f.write("\n\n")
    with open(out + "_phase_hist.dat", "w") as f:
        f.write("# step-length histograms (all algorithms) by phase, one index block per (run, phase) in the order\n"
                "# " + ", ".join(f"{l} {p}" for l, _ in runs for p in ("climb", "level", "descent")) + "\n"
                "# columns: bin centre l (m), steps, share of all steps of the run\n")
        for label, _ in runs:
            n = sum(sum(phase_hist.get((label, p), [0])) for p in ("climb", "level", "descent"))
            for p in ("climb", "level", "descent"):
                f.write(f"# {label} {p}\n")
                for b, k in enumerate(phase_hist.get((label, p), [0] * 33)):
                    f.write(f"{2.0 + 0.25 * b + 0.125:.3f} {k} {k / n:.6f}\n")
                f.write("\n\n")


main()
