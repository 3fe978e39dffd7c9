"""The reach benchmark in small (issue 15 item 7): a few scenes of every family, the default
planner on them, every path checked independently, OMPL RRT-Connect as the solvability
reference. The full benchmark is a script (docs/reach.md).

Independent truth: Pinocchio places Kinova's links by the URDF and coal measures distances on
the capsules and on Kinova's meshes (scripts/reach_check.py, scripts/reach_geometry.py); OMPL's
RRT-Connect plans on the same scenes (scripts/reach_ompl.py).
"""

import json
import subprocess

import numpy as np
import pytest

pytest.importorskip("pinocchio")
pytest.importorskip("coal")

import reach_check  # noqa: E402
import reach_geometry  # noqa: E402

PER_FAMILY = 2
SEED = 7
FAMILIES = ["across", "gap", "near-goal", "crossing", "random-start", "unsolvable"]


def bench(root, out, *extra):
    subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "eapf-sim", "--bin", "plan_benchmark", "--",
         "--suite", "reach", "--per-family", str(PER_FAMILY), "--seed", str(SEED),
         "--export", str(out), *extra],
        cwd=root, check=True, capture_output=True, text=True)
    return json.loads(out.read_text())


@pytest.fixture(scope="module")
def runs(repo_root, tmp_path_factory):
    out = tmp_path_factory.mktemp("reach") / "runs.json"
    doc = bench(repo_root, out, "--only", "eapf (default)")
    return out, doc


def test_scenes_are_generated_from_the_seed(repo_root, runs, tmp_path):
    _, doc = runs
    again = bench(repo_root, tmp_path / "scenes.json", "--scenes-only")
    assert again["scenes"] == doc["scenes"]
    assert again["runs"] == []
    assert [s["family"] for s in doc["scenes"]] == [f for f in FAMILIES for _ in range(PER_FAMILY)]


def test_scenes_are_what_their_family_says(runs):
    """Measured with coal, not with the generator's own clearance."""
    _, doc = runs
    arm = reach_geometry.Arm(doc["arm"])
    for s in doc["scenes"]:
        obstacles = [reach_geometry.Obstacle(o) for o in s["obstacles"]]
        assert obstacles[0].kind == "half_space", "every scene has the mounting table"
        start = reach_geometry.static_clearance(arm, np.array(s["start"]), obstacles)
        goal = reach_geometry.static_clearance(arm, np.array(s["goal"]), obstacles)
        assert start >= 0.03 - 1e-6, s["name"]
        if s["family"] == "near-goal":
            assert 0.03 - 1e-6 <= goal <= 0.06 + 1e-6, (s["name"], goal)
        elif s["family"] == "unsolvable":
            assert goal >= 0.005 - 1e-6, s["name"]
            assert not s["meant_solvable"]
        else:
            assert goal >= 0.03 - 1e-6, (s["name"], goal)
        speeds = [np.linalg.norm(o.velocity) for o in obstacles]
        if s["family"] == "crossing":
            assert 0.05 - 1e-9 <= max(speeds) <= 0.20 + 1e-9, s["name"]
        else:
            assert max(speeds) == 0.0, s["name"]


def test_the_default_never_collides_and_the_check_agrees(runs):
    path, doc = runs
    results = reach_check.main([str(path)])
    assert len(results) == len(doc["scenes"])
    for r in results:
        assert not r["collision"], (r["scene"], r)
        assert r["below_table_time"] == 0.0, r["scene"]
        # The planner's own success figure is the independent check's.
        assert r["success"] == r["planner_success"], r["scene"]
        if r["family"] == "unsolvable":
            assert r["status"] != "reached", r["scene"]


def test_ompl_reference_solves_scenes_but_never_an_unsolvable_one(runs, tmp_path):
    path, doc = runs
    out = tmp_path / "ompl.json"
    import reach_ompl
    reach_ompl.main([str(path), "--time", "1", "--out", str(out)])
    res = json.loads(out.read_text())["scenes"]
    assert len(res) == len(doc["scenes"])
    assert not any(r["solved"] for r in res.values() if r["family"] == "unsolvable")
    solved = [(n, r) for n, r in res.items() if r["solved"]]
    assert solved, "RRT-Connect found no path at all"
    # Its waypoints are collision-free by the same independent measure.
    arm = reach_geometry.Arm(doc["arm"])
    scenes = {s["name"]: s for s in doc["scenes"]}
    for name, r in solved:
        obstacles = [reach_geometry.Obstacle(o) for o in scenes[name]["obstacles"]]
        obstacles = [o for o in obstacles if not o.moving]
        for q in r["path"]:
            assert reach_geometry.static_clearance(arm, np.array(q), obstacles) >= 0.0, name
