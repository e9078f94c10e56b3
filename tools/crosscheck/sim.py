"""Replay mhbench's Scenario 2 RandomSearch flights with the independent
implementation in uavlib.py and compare them step by step, bit for bit.

    python3 tools/crosscheck/sim.py FLIGHTS.jsonl [UAV ...] [--steps N] [--probe direct|diff]

FLIGHTS.jsonl is the run log of a `mhbench uav run` of a Scenario 2 study
with the algorithm RandomSearch (the spec's stand-in planner of section 4),
e.g. tools/crosscheck/s2_randomsearch.json. Without UAV ids every
RandomSearch flight of the log is replayed. Exit status 0 when every
replayed step is identical (decision, C1..C6, cost, new waypoint, status).
"""
import argparse
import json
import math
import sys
import time

from uavlib import (MISSIONS, PI, SplitMix64, cost, interference_segments, load_world, plan_seed,
                    terrain_collision, uav_collision, d2l)


def simulate(world, uav, mission, base, nsteps, probe_mode="direct"):
    """One test UAV (experiment mode) against the 15 interference UAVs; yields per step
    (decision, (C1..C6, cost), new position, status)."""
    plan, phys = world["plan"], world["phys"]
    S, E = MISSIONS[mission]
    dref = max(math.dist(S, E), 1.0)
    segs_all = interference_segments(200)
    P = S
    lb, ub = (2.0, 0.0, -PI), (10.0, PI, PI)
    for t in range(min(nsteps, 200)):
        segs = segs_all[t]
        # only segments that can reach a ball (l_max (1 + Pal) + threshold 13 + margin): others add 0
        temps = [(a, b, 5.0) for (a, b) in segs if d2l(P[0], P[1], P[2], a, b) <= 10 * 1.5 + 13 + 5]
        rng = SplitMix64(plan_seed(base, uav, t))
        best = None
        for _ in range(900):  # spec section 4: coordinates drawn in the order l, theta, phi
            x = tuple(lb[j] + rng.uniform() * (ub[j] - lb[j]) for j in range(3))
            c, d = cost(plan, P, S, E, dref, temps, x, probe_mode)
            if best is None or c[6] < best[1][6]:
                best = (x, c, d)
        x, c, d = best
        P2 = (P[0] + d[0], P[1] + d[1], P[2] + d[2])
        status = "ACTIVE"
        cell = terrain_collision(phys, P, P2)
        if cell is not None:
            status = "COLLISION_TERRAIN"
        else:
            for k, (a, b) in enumerate(segs):
                if uav_collision(P, P2, a, b, 5.0):
                    status = "COLLISION_UAV"
                    break
        if status == "ACTIVE" and math.dist(P2, E) < 10.0:
            status = "REACHED"
        if status == "ACTIVE" and t + 1 >= 200:
            status = "TIMEOUT"
        yield x, c, P2, status
        P = P2
        if status != "ACTIVE":
            return


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("flights")
    ap.add_argument("uavs", nargs="*", type=int)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--probe", choices=["direct", "diff"], default="direct",
                    help="C6 probe direction: Pal (q/Q) Delta (direct), or (P' + Pal (q/Q) Delta) - P' (diff)")
    a = ap.parse_args()
    records = [json.loads(line) for line in open(a.flights)]
    records = [r for r in records if r.get("algorithm") == "RandomSearch" and (not a.uavs or r["uav"] in a.uavs)]
    if not records:
        sys.exit(f"{a.flights}: no RandomSearch flight" + (f" for UAVs {a.uavs}" if a.uavs else ""))
    world = load_world()
    all_same = True
    for r in sorted(records, key=lambda r: r["uav"]):
        t0 = time.time()
        first_diff, n = None, 0
        for t, (x, c, P2, status) in enumerate(simulate(world, r["uav"], r["mission"], r["seed"], a.steps, a.probe)):
            n += 1
            plan = r["plans"][t] if t < len(r["plans"]) else None
            same = plan is not None and tuple(plan[0:3]) == x and tuple(plan[3:10]) == c and tuple(r["waypoints"][t + 1]) == P2
            if status != "ACTIVE":
                same = same and status == r["status"] and t + 1 == r["steps"]
            if not same and first_diff is None:
                first_diff = (t, x, c, P2, status, plan, r["waypoints"][t + 1] if plan is not None else None)
        all_same = all_same and first_diff is None
        verdict = "identical" if first_diff is None else f"first difference at step {first_diff[0]}: {first_diff[1:]}"
        print(f"T.{r['uav']} mission {r['mission']}: {n} steps replayed, mhbench {r['status']} after {r['steps']}; "
              f"{verdict} ({time.time() - t0:.1f} s)", flush=True)
    sys.exit(0 if all_same else 1)


if __name__ == "__main__":
    main()
