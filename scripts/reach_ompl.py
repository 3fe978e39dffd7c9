#!/usr/bin/env python3
"""OMPL RRT-Connect on the reach benchmark's scenes: the reference for which scenes are solvable
(issue 15 item 7).

Reads the scenes of ``plan_benchmark --suite reach --export RUNS.json`` and plans each one in
joint space with OMPL's RRT-Connect (pip ``ompl``). A state is valid when no Gen3 capsule is
inside an obstacle or the mounting table (base and shoulder exempt) and no listed
self-collision pair overlaps: the capsule model the planner plans with, measured independently
(Pinocchio places the links, coal measures: scripts/reach_geometry.py). Edges are checked at
``--resolution`` of the space's extent (default 0.0005: about 0.01 rad per check, a link point
1 m from the base moves about 1 cm between checks).

Moving obstacles: OMPL plans in the configuration space only, so it gets the static part of a
scene (moving obstacles dropped). Their scenes are generated with the goal clear of the
obstacles' whole motion and the start clear at t = 0, so "static part solvable" is the reference
used for them too (stated with the results).

Joint bounds: the model's limits; a continuous joint spans its start and goal values ± π.

    scripts/reach_ompl.py build/reach/runs.json --time 2 --out build/reach/ompl.json
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reach_geometry import Arm, Obstacle, static_clearance  # noqa: E402


def solve(arm, scene, limits, budget, resolution):
    """(solved, seconds, waypoints) for one scene."""
    obstacles = [Obstacle(o) for o in scene["obstacles"]]
    obstacles = [o for o in obstacles if not o.moving]
    start, goal = np.array(scene["start"]), np.array(scene["goal"])
    space = ob.RealVectorStateSpace(7)
    bounds = ob.RealVectorBounds(7)
    for j, (lo, hi) in enumerate(limits):
        if lo is None or hi is None:
            lo, hi = min(start[j], goal[j]) - np.pi, max(start[j], goal[j]) + np.pi
        bounds.setLow(j, float(lo))
        bounds.setHigh(j, float(hi))
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)

    def valid(s):
        q = np.array([s[i] for i in range(7)])
        return static_clearance(arm, q, obstacles) >= 0.0

    ss.setStateValidityChecker(valid)
    st, gl = space.allocState(), space.allocState()
    for j in range(7):
        st[j], gl[j] = float(start[j]), float(goal[j])
    ss.setStartAndGoalStates(st, gl)
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(resolution)
    ss.setPlanner(og.RRTConnect(si))
    t0 = time.perf_counter()
    status = ss.solve(budget)
    dt = time.perf_counter() - t0
    solved = bool(status) and ss.haveExactSolutionPath()
    path = []
    if solved:
        p = ss.getSolutionPath()
        path = [[p.getState(i)[j] for j in range(7)] for i in range(p.getStateCount())]
    return solved, dt, path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", type=Path, help="plan_benchmark --suite reach --export file")
    ap.add_argument("--time", type=float, default=2.0, help="planning time per scene, s")
    ap.add_argument("--resolution", type=float, default=0.0005,
                    help="edge check resolution, fraction of the space's extent")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", help="only scenes whose name contains this")
    ap.add_argument("--out", type=Path, required=True, help="JSON output")
    args = ap.parse_args(argv)
    ou.setLogLevel(ou.LogLevel.LOG_WARN)
    ou.RNG.setSeed(args.seed)  # before any sampling: the runs are then repeatable
    doc = json.loads(args.runs.read_text())
    arm = Arm(doc["arm"])
    out = {"planner": "RRTConnect", "time": args.time, "resolution": args.resolution, "scenes": {}}
    by_family = {}
    for s in doc["scenes"]:
        if args.only and args.only not in s["name"]:
            continue
        solved, dt, path = solve(arm, s, doc["arm"]["limits"], args.time, args.resolution)
        out["scenes"][s["name"]] = {"family": s["family"], "solved": solved, "seconds": dt,
                                    "moving": any(any(v != 0 for v in o["velocity"]) for o in s["obstacles"]),
                                    "path": path}
        f = by_family.setdefault(s["family"], [0, 0])
        f[0] += solved
        f[1] += 1
    args.out.write_text(json.dumps(out))
    print(f"| family | scenes | RRT-Connect solved ({args.time:g} s) |\n|---|---:|---:|")
    for f, (k, n) in by_family.items():
        print(f"| {f} | {n} | {k} ({100.0 * k / n:.1f} %) |")


if __name__ == "__main__":
    main()
