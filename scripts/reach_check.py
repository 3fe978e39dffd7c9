#!/usr/bin/env python3
"""Independent check of the reach benchmark's runs (issue 15 item 7).

Reads what ``plan_benchmark --suite reach --export RUNS.json`` wrote (the scenes and every
variant's path with its times) and checks each path on its own, without the planner's clearance:
Pinocchio places the links by Kinova's URDF, coal measures the distances (scripts/reach_geometry.py):

* **capsule collision**: a Gen3 capsule inside an obstacle (moving obstacles where they are at the
  path's time), the mounting table (base and shoulder exempt) or a listed self-collision pair;
* **mesh collision**: Kinova's link mesh (BVH of the STL) intersecting an obstacle; a link mesh
  intersecting a non-adjacent link mesh (self-collision). A mesh lies inside its capsule
  (core/tests/capsule_fit.rs, and the self test below), so a mesh query is made only where the
  capsules are within 2 mm: elsewhere the meshes are certainly apart;
* **time below the table**: path time with a vertex of a non-exempt link mesh below z = 0, and
  the deepest such vertex;
* **success**: the planner reports the goal reached and none of the above.

With ``--ompl OMPL.json`` (scripts/reach_ompl.py) a scene counts as solvable when OMPL's
RRT-Connect solved it; the table then gives each variant's success over the solvable scenes.

    plan_benchmark --suite reach --per-family 50 --export build/reach/runs.json
    scripts/reach_ompl.py build/reach/runs.json --out build/reach/ompl.json
    scripts/reach_check.py build/reach/runs.json --ompl build/reach/ompl.json --json build/reach/check.json
"""

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

import coal
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reach_geometry import (  # noqa: E402
    SKIP_BEYOND,
    TABLE_EXEMPT,
    Arm,
    Obstacle,
    capsule_geometry,
    distance,
    transform,
)

MESH_QUERY_BELOW = 0.002  # m: capsule clearance below which the meshes are queried


def collide(g1, t1, g2, t2):
    req = coal.CollisionRequest()
    res = coal.CollisionResult()
    return coal.collide(g1, t1, g2, t2, req, res) > 0


def check_path(arm, scene, run):
    """Figures of one run's path (see the module docs)."""
    obstacles = [Obstacle(o) for o in scene["obstacles"]]
    path, times = np.array(run["path"]), np.array(run["times"])
    out = dict(min_capsule_clearance=np.inf, min_self_clearance=np.inf, capsule_collision=False,
               mesh_collision=False, self_mesh_collision=False, below_table_time=0.0,
               below_table_depth=0.0, mesh_pairs=[])
    for i, q in enumerate(path):
        t = times[i]
        dt = times[i + 1] - t if i + 1 < len(times) else 0.0
        poses = arm.place(q)
        caps = arm.world_capsules(poses)
        geoms = [capsule_geometry(*c) for c in caps]
        mesh_tf = [transform(rot, p) for rot, p in poses]
        for k, (g, tf, centre, bound) in enumerate(geoms):
            for o in obstacles:
                if o.exempts(k):
                    continue
                if o.unbounded:
                    gap = o.n @ centre - o.d - bound
                else:
                    gap = np.linalg.norm(centre - o.centre(t)) - bound - o.bound
                if gap > SKIP_BEYOND:
                    continue
                d = distance(g, tf, o.geom, o.transform(t))
                out["min_capsule_clearance"] = min(out["min_capsule_clearance"], d)
                if d < MESH_QUERY_BELOW and not o.unbounded:
                    if collide(arm.meshes[k], mesh_tf[k], o.geom, o.transform(t)):
                        out["mesh_collision"] = True
        for a, b in arm.self_pairs:
            d = distance(geoms[a][0], geoms[a][1], geoms[b][0], geoms[b][1])
            out["min_self_clearance"] = min(out["min_self_clearance"], d)
        for a, b in arm.mesh_pairs:
            ga, gb = geoms[a], geoms[b]
            if np.linalg.norm(ga[2] - gb[2]) - ga[3] - gb[3] > SKIP_BEYOND:
                continue
            if distance(ga[0], ga[1], gb[0], gb[1]) < MESH_QUERY_BELOW:
                if collide(arm.meshes[a], mesh_tf[a], arm.meshes[b], mesh_tf[b]):
                    out["self_mesh_collision"] = True
                    if (a, b) not in out["mesh_pairs"]:
                        out["mesh_pairs"].append((a, b))
        low = 0.0
        for k, ((rot, p), v) in enumerate(zip(poses, arm.hulls)):
            if k in TABLE_EXEMPT:
                continue
            low = min(low, float((v @ rot[2] + p[2]).min()))
        if low < 0.0:
            out["below_table_time"] += dt
            out["below_table_depth"] = max(out["below_table_depth"], -low)
    out["capsule_collision"] = out["min_capsule_clearance"] < 0.0 or out["min_self_clearance"] < 0.0
    out["collision"] = out["capsule_collision"] or out["mesh_collision"] or out["self_mesh_collision"]
    out["success"] = run["reached"] and not out["collision"] and run["within_limits"]
    return out


def pct(k, n):
    return f"{100.0 * k / n:.1f} %" if n else "–"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", type=Path, help="plan_benchmark --suite reach --export file")
    ap.add_argument("--ompl", type=Path, help="scripts/reach_ompl.py output: which scenes are solvable")
    ap.add_argument("--variants", help="comma-separated variant names to check (default: all exported)")
    ap.add_argument("--json", type=Path, help="write the per-run figures here")
    ap.add_argument("--markdown", type=Path, help="also write the table here")
    args = ap.parse_args(argv)
    doc = json.loads(args.runs.read_text())
    arm = Arm(doc["arm"])
    scenes = {s["name"]: s for s in doc["scenes"]}
    # The placement used here must put every mesh inside its capsule (5 mm: GEN3_CAPSULE_MESH_MARGIN).
    worst = min(arm.self_test(np.array(s["start"])) for s in doc["scenes"][:20])
    if worst < 0.005 - 1e-6:
        sys.exit(f"reach_check: a mesh vertex is only {worst * 1e3:.2f} mm inside its capsule: placement wrong")
    solvable = None
    if args.ompl:
        o = json.loads(args.ompl.read_text())
        solvable = {name: r["solved"] for name, r in o["scenes"].items()}
    wanted = set(args.variants.split(",")) if args.variants else None
    results = []
    for run in doc["runs"]:
        if wanted and run["variant"] not in wanted:
            continue
        c = check_path(arm, scenes[run["scene"]], run)
        c.update(variant=run["variant"], scene=run["scene"], family=run["family"],
                 status=run["status"], planner_success=run["success"], compute_ms=run["compute_ms"],
                 meant_solvable=scenes[run["scene"]]["meant_solvable"],
                 solvable=None if solvable is None else solvable.get(run["scene"]))
        results.append(c)
    lines = [f"mesh placement self test: worst vertex {worst * 1e3:.2f} mm inside its capsule", "",
             "| family | variant | scenes | solvable (OMPL) | success | success of solvable | planner/check disagree "
             "| capsule coll. | mesh coll. | self-mesh coll. | below table (runs, s total, max cm) "
             "| compute p50 / p95 (ms) |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    groups = defaultdict(list)
    for r in results:
        groups[(r["variant"], r["family"])].append(r)
        groups[(r["variant"], "all")].append(r)
    for (variant, family), rs in groups.items():
        n = len(rs)
        succ = sum(r["success"] for r in rs)
        solv = [r for r in rs if r["solvable"]] if solvable is not None else []
        below = [r for r in rs if r["below_table_time"] > 0]
        ms = np.array([r["compute_ms"] for r in rs])
        lines.append(
            f"| {family} | {variant} | {n} | {len(solv) if solvable is not None else '–'} | {pct(succ, n)} "
            f"| {pct(sum(r['success'] for r in solv), len(solv)) if solvable is not None else '–'} "
            f"| {sum(r['success'] != r['planner_success'] for r in rs)} "
            f"| {sum(r['capsule_collision'] for r in rs)} | {sum(r['mesh_collision'] for r in rs)} "
            f"| {sum(r['self_mesh_collision'] for r in rs)} "
            f"| {len(below)}, {sum(r['below_table_time'] for r in rs):.2f}, "
            f"{100 * max([r['below_table_depth'] for r in rs] + [0]):.1f} "
            f"| {np.percentile(ms, 50):.1f} / {np.percentile(ms, 95):.1f} |")
    text = "\n".join(lines)
    print(text)
    if args.markdown:
        args.markdown.write_text(text + "\n")
    if args.json:
        def clean(x):
            return None if isinstance(x, float) and not np.isfinite(x) else x
        args.json.write_text(json.dumps([{k: clean(v) for k, v in r.items()} for r in results]))
    return results


if __name__ == "__main__":
    main()
