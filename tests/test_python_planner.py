"""The Python package's obstacles, planner, optimiser, controller, plant and closed loop.

Truth: the Rust programs' own results (``plan_benchmark --json`` and ``closed_loop``'s
metrics and CSV, built with cargo), closed forms (point-to-solid distances, the
minimum-jerk quintic of a straight move, computed torque as one RNEA), Pinocchio (RNEA,
ABA integrated by SciPy), and the planner's own invariants re-checked independently
(clearance along the path, goal tolerance, joint limits). Bad input must raise the typed
exceptions of ``eapf.errors``.
"""

import csv
import json
import pickle
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from scipy.integrate import solve_ivp

import eapf

ROOT = Path(__file__).resolve().parent.parent
KINOVA_URDF = ROOT / "core" / "tests" / "data" / "gen3_7dof.urdf"


@pytest.fixture(scope="module")
def gen3():
    return eapf.Model.gen3(), eapf.ArmCapsules.gen3()


def cargo_sim(*args):
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "eapf-sim", "--bin", *args],
                   cwd=ROOT, check=True, stdout=subprocess.DEVNULL)


# ---------------------------------------------------------------- obstacles


def test_obstacle_distances_are_the_closed_forms():
    s = eapf.Obstacle.sphere([0.1, 0.2, 0.3], 0.1)
    d, surface, normal = s.point_query([0.1, 0.2, 0.6])
    assert d == pytest.approx(0.2, abs=1e-15)
    assert np.allclose(surface, [0.1, 0.2, 0.4]) and np.allclose(normal, [0, 0, 1])
    b = eapf.Obstacle.box([0, 0, 0], [0.1, 0.2, 0.3])
    assert b.point_query([0.4, 0.0, 0.0])[0] == pytest.approx(0.3)
    assert b.point_query([0.4, 0.6, 0.0])[0] == pytest.approx(np.hypot(0.3, 0.4))
    assert b.point_query([0.05, 0.0, 0.0])[0] == pytest.approx(-0.05)  # inside: negative
    c = eapf.Obstacle.cylinder_z([0, 0, 1], 0.1, 0.4)  # z from 0.8 to 1.2
    assert c.point_query([0.5, 0, 1.0])[0] == pytest.approx(0.4)
    assert c.point_query([0, 0, 1.5])[0] == pytest.approx(0.3)
    k = eapf.Obstacle.capsule([0, 0, 0], [1, 0, 0], 0.1)
    assert k.point_query([0.5, 0.3, 0])[0] == pytest.approx(0.2)
    seg = k.segment_query([0.5, 0.5, -1.0], [0.5, 0.5, 1.0])
    assert seg["distance"] == pytest.approx(0.4, abs=1e-7)
    rot = pin.utils.rotate("z", np.pi / 4)
    r = eapf.Obstacle.box([0, 0, 0], [0.1, 0.1, 0.1], rotation=rot)
    assert r.point_query([1.0, 0, 0])[0] == pytest.approx(1.0 - 0.1 * np.sqrt(2))


def test_obstacles_move_pickle_and_round_trip():
    o = eapf.Obstacle.sphere([0, 0.3, 1.0], 0.1, velocity=[0.02, 0, 0])
    assert o.moving and np.allclose(o.advanced(2.0).centre, [0.04, 0.3, 1.0])
    for ob in [o, eapf.Obstacle.box([1, 2, 3], [0.1, 0.2, 0.3], pin.utils.rotate("x", 0.3)),
               eapf.Obstacle.cylinder([0, 0, 0], [0, 0, 1], 0.1, 0.2),
               eapf.Obstacle.capsule([0, 0, 0], [0, 0, 1], 0.05)]:
        assert pickle.loads(pickle.dumps(ob)) == ob
        assert eapf.Obstacle.from_dict(ob.to_dict()) == ob
    # A cylinder's axis is normalised again on the way back: equal to the last bit or two.
    cyl = eapf.Obstacle.cylinder([0, 0, 0], [1, 1, 0], 0.1, 0.2)
    back = pickle.loads(pickle.dumps(cyl)).to_dict()
    assert np.allclose(back["axis"], cyl.to_dict()["axis"], rtol=0, atol=4e-16)
    s = eapf.paper_scene()
    s2 = pickle.loads(pickle.dumps(s))
    assert np.array_equal(s2.goal, s.goal) and s2.obstacles == s.obstacles


def test_half_space_and_the_mounting_table():
    """A half-space: distance n·(p − point)/|n| (closed form), solid below the plane; the
    mounting table is z <= 0 with the base and shoulder capsules exempt, and the paper
    scene stands on it; both survive pickling with their exemptions."""
    h = eapf.Obstacle.half_space([0.0, 0.0, 0.5], [0.0, 3.0, 4.0], exempt_capsules=5)
    p = np.array([0.2, 1.0, 0.1])
    d, surface, normal = h.point_query(p)
    assert d == pytest.approx((3.0 * 1.0 + 4.0 * (0.1 - 0.5)) / 5.0, abs=1e-15)
    assert np.allclose(normal, [0, 0.6, 0.8]) and np.allclose(surface, p - d * normal)
    assert h.kind == "half_space" and h.exempt_capsules == 5 and not h.moving
    back = eapf.Obstacle.from_dict(h.to_dict())
    assert back.exempt_capsules == 5
    assert back.point_query(p)[0] == pytest.approx(d, abs=1e-15)
    t = eapf.Obstacle.mounting_table()
    assert t.kind == "half_space" and t.exempt_capsules == 0b11
    assert t.point_query([0.3, -0.2, 0.25])[0] == 0.25
    assert pickle.loads(pickle.dumps(t)) == t and eapf.Obstacle.from_dict(t.to_dict()) == t
    assert eapf.paper_scene().obstacles[-1] == t
    with pytest.raises(eapf.OutOfRangeError):
        eapf.Obstacle.half_space([0, 0, 0], [0, 0, 0])


def test_obstacle_bad_input():
    with pytest.raises(eapf.OutOfRangeError):
        eapf.Obstacle.sphere([0, 0, 0], -0.1)
    with pytest.raises(eapf.NonFiniteError):
        eapf.Obstacle.sphere([0, np.nan, 0], 0.1)
    with pytest.raises(eapf.NonFiniteError):
        eapf.Obstacle.sphere([0, 0, 0], 0.1, velocity=[np.inf, 0, 0])
    with pytest.raises(eapf.OutOfRangeError):
        eapf.Obstacle.cylinder([0, 0, 0], [0, 0, 0], 0.1, 0.1)  # zero axis
    with pytest.raises(eapf.OutOfRangeError):
        eapf.Obstacle.box([0, 0, 0], [0.1, 0.1, 0.1], rotation=np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(eapf.ShapeError):
        eapf.Obstacle.sphere([0, 0], 0.1)
    with pytest.raises(eapf.OutOfRangeError):
        eapf.Obstacle.from_dict({"kind": "torus", "velocity": [0, 0, 0]})


# ---------------------------------------------------------------- clearance and capsules


def test_clearance_is_the_distance_of_the_placed_capsules(gen3):
    model, caps = gen3
    q = np.array([0.2, 0.5, -0.3, 1.0, 0.1, -0.4, 0.7])
    sphere = eapf.Obstacle.sphere([0.3, 0.2, 0.8], 0.05)
    a, b, r = caps.placed(model, q)
    # Independent: point–segment distance for a sphere, minus the radii.
    c = np.array([0.3, 0.2, 0.8])
    t = np.clip(np.einsum("ij,ij->i", c - a, b - a) / np.maximum(np.einsum("ij,ij->i", b - a, b - a),
                                                                 1e-300), 0, 1)
    d = np.linalg.norm(a + (b - a) * t[:, None] - c, axis=1) - r - 0.05
    rep = caps.clearance(model, q, [sphere])
    assert rep["clearance"] == pytest.approx(d.min(), abs=1e-12)
    assert rep["capsule"] == int(np.argmin(d)) and rep["capsule_name"] == caps.names[rep["capsule"]]
    assert caps.clearance(model, q, []) is None
    assert len(caps) == 9 and caps.names[0] == "base_link"
    # The placed end-effector point is the model's end effector.
    assert np.allclose(a[8], model.ee_pose(q)[:3, 3], atol=1e-12)


def test_custom_capsules_and_arms(gen3):
    model, _ = gen3
    two = eapf.ArmCapsules([(None, [0, 0, 0], [0, 0, 0.1], 0.05, "base"),
                            (3, [0, 0, 0], [0, 0, 0.1], 0.04)])
    assert two.names == ["base", "capsule_1"]
    assert pickle.loads(pickle.dumps(two)).to_list() == two.to_list()
    small = eapf.Model.from_dh([[0, 0, 0, 0.3], [np.pi / 2, 0, 0, 0]], [1, 1],
                               [[0, 0, 0.1], [0.1, 0, 0]], [np.eye(3) * 0.01] * 2,
                               velocity=[1, 1], effort=[10, 10])
    with pytest.raises(eapf.OutOfRangeError, match="link 3"):
        two.clearance(small, [0, 0], [eapf.Obstacle.sphere([1, 0, 0], 0.1)])
    with pytest.raises(eapf.CapacityExceededError):
        eapf.ArmCapsules([(0, [0, 0, 0], [0, 0, 1], 0.1)] * 17)
    with pytest.raises(eapf.OutOfRangeError):
        eapf.ArmCapsules([(0, [0, 0, 0], [0, 0, 1], -0.1)])
    # A 2-joint arm plans too (N-generic planner), around a sphere.
    arm = eapf.ArmCapsules([(1, [0, 0, 0], [0.5, 0, 0], 0.02)])
    small2 = eapf.Model.from_dh([[0, 0, 0, 0], [0, 0.5, 0, 0]], [1, 1],
                                [[0.25, 0, 0], [0.25, 0, 0]], [np.eye(3) * 0.01] * 2,
                                velocity=[2, 2], effort=[10, 10], gravity=[0, 0, 0])
    p = eapf.plan(small2, arm, [eapf.Obstacle.sphere([0.0, 0.9, 0.0], 0.1)], [0, 0],
                  goal=[1.2, 0.3])
    assert p.outcome.reached and p.q.shape[1] == 2 and p.min_clearance > 0


# ---------------------------------------------------------------- planner


def check_path(model, caps, obstacles, path, goal, tolerance):
    """Independent checks of a reached plan: clearance at every waypoint, limits, goal."""
    for q in path.q:
        assert caps.clearance(model, q, obstacles)["clearance"] > 0.0
        assert model.within_limits(q)
    assert np.max(np.abs(path.q[-1] - goal)) <= tolerance


def test_paper_scene_plans_for_every_preset_as_documented(gen3):
    """docs/e-apf.md §4: the default reaches the goal with a clearance above 0.1 m; the
    classic APF stalls about a tenth of a radian short (its goal is no equilibrium); the
    printed gains stall more than a radian short. (Exact figures: the benchmark test
    compares with the Rust programs.)"""
    model, caps = gen3
    s = eapf.paper_scene()
    p = eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal)
    assert p.outcome.kind == eapf.OutcomeKind.Reached and 500 < p.steps < 5000
    assert p.min_clearance > 0.1
    check_path(model, caps, s.obstacles, p, s.goal, 0.01)
    assert np.array_equal(p.q[0], s.start) and p.t[0] == 0.0
    apf = eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal, config={"preset": "apf"})
    assert apf.outcome.kind == eapf.OutcomeKind.Stalled
    assert 0.05 < np.max(np.abs(apf.outcome.q - s.goal)) < 0.2
    # goal_distance is measured at the state the last step started from.
    assert apf.outcome.goal_distance == pytest.approx(np.linalg.norm(apf.outcome.q - s.goal), rel=1e-4)
    paper = eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal,
                      config=eapf.PlannerConfig.paper_apf(model))
    assert not paper.outcome.reached and paper.outcome.q.shape == (7,)
    assert np.max(np.abs(paper.outcome.q - s.goal)) > 1.0


def test_streaming_steps_equal_the_whole_path_plan(gen3):
    model, caps = gen3
    s = eapf.paper_scene()
    planner = eapf.Planner(model, caps, s.start, goal=s.goal)
    run = planner.run(s.obstacles, 20000)
    # The steps and the final state do not depend on the waypoint spacing (the
    # path is kept at the default spacing; nothing is thinned).
    path = eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal)
    assert run["status"][-1] == eapf.StepStatus.Reached and len(run["t"]) == path.steps
    assert np.array_equal(run["q"][-1], path.q[-1])
    # Snapshot / restore continues bit-identically.
    a = eapf.Planner(model, caps, s.start, goal=s.goal)
    for _ in range(300):
        a.step(s.obstacles)
    snap = a.snapshot()
    b = eapf.Planner(model, caps, s.start, goal=s.goal)
    b.restore(snap)
    for _ in range(50):
        ra, rb = a.step(s.obstacles), b.step(s.obstacles)
        assert np.array_equal(ra.q, rb.q) and ra.status == rb.status
    assert a.steps == 350 and a.time == pytest.approx(3.5)


def test_cartesian_goal_is_reached_by_the_end_effector(gen3):
    model, caps = gen3
    s = eapf.paper_scene()
    x = model.ee_pose(s.goal)[:3, 3]
    p = eapf.plan(model, caps, s.obstacles, s.start, goal_position=x)
    assert p.outcome.reached
    assert np.linalg.norm(model.ee_pose(p.q[-1])[:3, 3] - x) <= 0.005  # ee_tolerance


def test_moving_obstacle_is_avoided_by_the_streaming_run(gen3):
    model, caps = gen3
    s = eapf.paper_scene()
    moving = [o if i != 1 else o.with_velocity([0.0, -0.05, 0.0]) for i, o in enumerate(s.obstacles)]
    run = eapf.Planner(model, caps, s.start, goal=s.goal).run(moving, 20000)
    assert run["status"][-1] == eapf.StepStatus.Reached
    # Re-check the clearance against the obstacles where they were at each step.
    for k in range(0, len(run["t"]), 25):
        obs = [o.advanced(0.01 * k) for o in moving]
        assert caps.clearance(model, run["q"][k], obs)["clearance"] > 0.0


def test_benchmark_runs_equal_the_rust_benchmark(gen3, tmp_path):
    """plan_benchmark --json (Rust) and evaluate_plan (Python) on the same seeded scenes:
    the same success counts and the same clearance per scene, for every variant."""
    out = tmp_path / "bench.json"
    cargo_sim("plan_benchmark", "--", "--scenes", "6", "--seed", "3", "--json", str(out))
    rust = {v["variant"]: v for v in json.loads(out.read_text())}
    scenes = [eapf.paper_scene()] + eapf.random_scenes(6, seed=3)
    variants = eapf.planner_variants()
    assert [v[0] for v in variants] == list(rust)
    for name, _, config in variants:
        runs = [eapf.evaluate_plan(sc, config) for sc in scenes]
        r = rust[name]
        assert sum(x["success"] for x in runs) == r["success"], name
        assert sum(x["stalled"] for x in runs) == r["stalled"], name
        assert np.allclose([x["min_clearance"] for x in runs], r["clearance"], rtol=0, atol=1e-12)


def test_config_dicts_carry_every_core_field(gen3):
    """The nested dict is lossless: every variant of the benchmark (which differ in the
    escape kind, the goal factor and the fields) comes back from the core unchanged, as a
    dict and through the dataclasses; the first-order scheme and the self-collision field
    are in it too. (Before, escape.sampling was missing: a dict of the random-walk
    variants silently planned with the sampled escape.)"""
    model, _ = gen3
    variants = eapf.planner_variants()
    by_name = {n: c for n, _, c in variants}
    assert by_name["apf+escape"]["escape"]["sampling"]["enabled"] is False
    assert by_name["eapf (default)"]["escape"]["sampling"]["enabled"] is True
    assert by_name["eapf+walk"]["escape"]["sampling"]["enabled"] is False
    for name, _, cfg in variants:
        assert eapf.planner_config(cfg, model) == cfg, name
        assert eapf.PlannerConfig.from_dict(cfg).validated(model).to_dict() == cfg, name
    first = eapf.planner_config({"first_order": {"command": "normalised_step"}}, model)
    assert first["first_order"]["command"] == "normalised_step"
    assert first["first_order"]["step"] > 0 and first["first_order"]["braking"] > 0
    back = eapf.planner_config(eapf.PlannerConfig.from_dict(first).to_dict(), model)
    assert back == first
    vel = eapf.planner_config({"first_order": {"command": "velocity",
                                               "attraction": "end_effector"}}, model)
    assert vel["first_order"]["step"] is None and vel["first_order"]["attraction"] == "end_effector"
    assert eapf.planner_config({"first_order": None}, model)["first_order"] is None
    sc = eapf.planner_config({"self_collision": {"enabled": False}}, model)["self_collision"]
    assert sc["enabled"] is False
    with pytest.raises(eapf.OutOfRangeError, match="first_order.command"):
        eapf.planner_config({"first_order": {"command": "teleport"}}, model)
    with pytest.raises(eapf.OutOfRangeError, match="escape.sampling.tries"):
        eapf.planner_config({"escape": {"sampling": {"tries": 3}}}, model)


def test_planner_config_objects_and_bad_configs(gen3):
    model, caps = gen3
    cfg = eapf.PlannerConfig.eapf(model)
    assert cfg.field.k_r == 0.02 and cfg.field.gamma == 0.8 and cfg.velocity_sign == "paper_literal"
    assert cfg.virtual_mass == pytest.approx(5.0)  # m_v = 1 + γ k_a (docs/e-apf.md §1)
    inertia = cfg.with_inertia_velocity_sign()
    assert inertia.validated(model).virtual_mass == 1.0
    assert eapf.PlannerConfig.from_dict(cfg.to_dict()) == cfg
    assert sorted(eapf.PLANNER_PRESETS) == ["apf", "eapf", "paper_apf", "paper_eapf"]
    s = eapf.paper_scene()
    with pytest.raises(eapf.OutOfRangeError, match="unknown planner option 'field.kr'"):
        eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal, config={"field": {"kr": 1}})
    with pytest.raises(eapf.OutOfRangeError, match="paper-literal"):
        eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal, config={"virtual_mass": 1.0})
    with pytest.raises(eapf.NonFiniteError):
        eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal, config={"dt": float("nan")})
    with pytest.raises(eapf.DTypeError):
        eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal, config={"max_steps": "many"})
    with pytest.raises(eapf.OutOfRangeError, match="unknown planner preset"):
        eapf.PlannerConfig.preset("rrt", model)
    with pytest.raises(eapf.OutOfRangeError, match="exactly one"):
        eapf.plan(model, caps, s.obstacles, s.start)
    with pytest.raises(eapf.OutOfRangeError, match="outside the position limits"):
        eapf.plan(model, caps, s.obstacles, s.start, goal=[0, 3.0, 0, 0, 0, 0, 0])
    with pytest.raises(eapf.NonFiniteError):
        eapf.Planner(model, caps, [np.nan] * 7, goal=s.goal)
    with pytest.raises(eapf.DTypeError):
        eapf.plan(model, caps, [1, 2], s.start, goal=s.goal)
    with pytest.raises(eapf.CapacityExceededError):
        eapf.Planner(model, caps, s.start, goal=s.goal).step(s.obstacles * 6)  # 18 > 16
    p = eapf.Planner(model, caps, s.start, goal=s.goal)
    snap = p.snapshot()
    snap["rng_state"] = 0
    with pytest.raises(eapf.OutOfRangeError):
        p.restore(snap)


# ---------------------------------------------------------------- optimiser


def test_straight_move_is_the_minimum_jerk_quintic():
    """Rest-to-rest straight move, no bound active: the optimum is the minimum-jerk
    quintic with T* = (5C/λ)^(1/6), C = 720‖Δ‖² (docs: 3283.2 on the paper's move)."""
    s = eapf.paper_scene()
    sol = eapf.optimise(np.array([s.start, s.goal]), "paper", {"lambda": 100.0})
    delta = s.goal - s.start
    c = 720.0 * delta @ delta
    assert c == pytest.approx(3283.2)
    t_star = (5 * c / 100.0) ** (1 / 6)
    assert sol.duration == pytest.approx(t_star, rel=1e-6) and not sol.limits_active
    assert sol.jerk_integral == pytest.approx(c / t_star ** 5, rel=1e-6)
    tt = np.linspace(0, sol.duration, 41)
    u = tt / sol.duration
    smooth = 10 * u ** 3 - 15 * u ** 4 + 6 * u ** 5
    ev = sol.trajectory.evaluate(tt)
    assert np.allclose(ev["q"], s.start + smooth[:, None] * delta, atol=1e-9)
    assert np.allclose(ev["qd"][[0, -1]], 0, atol=1e-9)
    one = sol.trajectory.evaluate(float(tt[7]))
    assert np.array_equal(one["q"], ev["q"][7])
    back = pickle.loads(pickle.dumps(sol.trajectory))
    assert np.array_equal(back.evaluate(tt)["qdd"], ev["qdd"]) and back.duration == sol.duration


def test_optimiser_limits_collision_check_and_errors(gen3):
    model, caps = gen3
    s = eapf.paper_scene()
    p = eapf.plan(model, caps, s.obstacles, s.start, goal=s.goal)
    path = np.vstack([p.q, s.goal])
    lim = eapf.TrajectoryLimits.preset("gen3")
    sol = eapf.optimise(path, lim, eapf.OptimiserOptions(), model=model, capsules=caps,
                        obstacles=s.obstacles)
    assert np.all(sol.velocity_bound <= np.array(lim.velocity) * (1 + 1e-9))
    assert sol.min_clearance > 0
    # A large λ asks for a fast move: the velocity bounds shape it.
    fast = eapf.optimise(path, lim, {"lambda": 1e6}, model=model, capsules=caps,
                         obstacles=s.obstacles)
    assert fast.limits_active and fast.duration < sol.duration
    assert np.max(fast.velocity_bound / np.array(lim.velocity)) == pytest.approx(1.0, abs=1e-3)
    # Independent re-check of the result: clearance and speed at dense samples.
    ev = sol.trajectory.evaluate(np.linspace(0, sol.duration, 200))
    assert all(caps.clearance(model, q, s.obstacles)["clearance"] > 0 for q in ev["q"])
    assert np.all(np.abs(ev["qd"]) <= np.array(lim.velocity) * (1 + 1e-9))
    # A Python clearance callback gives the same result as the built-in checker.
    sol2 = eapf.optimise(path, lim, clearance=lambda q: caps.clearance(model, q, s.obstacles)[
        "clearance"])
    assert sol2.duration == sol.duration
    with pytest.raises(eapf.OutOfRangeError):
        eapf.optimise(path, {"velocity": [0] * 7, "acceleration": [1] * 7})
    with pytest.raises(eapf.NonFiniteError):
        eapf.optimise(path, "paper", {"lambda": float("inf")})
    with pytest.raises(eapf.OutOfRangeError):
        eapf.optimise(np.array([s.start, s.start]), "paper")  # zero-length path
    with pytest.raises(ZeroDivisionError):  # the callback's own exception comes through
        eapf.optimise(path, "paper", clearance=lambda q: 1 / 0)
    with pytest.raises(TypeError):
        eapf.optimise(path, "paper", clearance=lambda q: "far")
    with pytest.raises(eapf.ShapeError):
        eapf.optimise(path[:, :6], "paper")  # preset for 7 joints
    with pytest.raises(eapf.OutOfRangeError, match="unknown optimiser option"):
        eapf.optimise(path, "paper", {"lamda": 3})


# ---------------------------------------------------------------- controller and plant


def test_computed_torque_is_one_rnea_and_saturates(gen3):
    model, _ = gen3
    pm = pin.buildModelFromUrdf(str(KINOVA_URDF))
    data = pm.createData()
    rng = np.random.default_rng(7)
    ctc = eapf.ComputedTorque.paper_eapf(saturate=False)
    for _ in range(10):
        q, qd, qdes, qddes, qdddes = (rng.uniform(-1, 1, 7) for _ in range(5))
        tau, raw, mask = ctc.step(model, q, qd, qdes, qddes, qdddes)
        a = qdddes + 49.0 * (qdes - q) + 11.2 * (qddes - qd)
        qpin = np.concatenate([[np.cos(x), np.sin(x)] if j.nq == 2 else [x]
                               for j, x in zip(pm.joints[1:], q)])
        assert np.allclose(tau, pin.rnea(pm, data, qpin, qd, a), atol=1e-9)
        assert mask == 0 and np.array_equal(tau, raw)
    sat = eapf.ComputedTorque(1e4, 0.0, dof=7)
    tau, raw, mask = sat.step(model, np.zeros(7), np.zeros(7), np.full(7, 0.5))
    over = np.abs(raw) > model.effort_limits
    assert over.sum() >= 4 and mask == sum(1 << i for i in range(7) if over[i])
    assert np.array_equal(tau, np.clip(raw, -model.effort_limits, model.effort_limits))
    with pytest.raises(eapf.OutOfRangeError):
        eapf.ComputedTorque(-1.0, 1.0, dof=7)
    with pytest.raises(eapf.ShapeError):
        eapf.ComputedTorque.paper_apf(dof=6).step(model, np.zeros(7), np.zeros(7), np.zeros(7))


def test_plant_matches_pinocchio_aba_integrated_by_scipy(gen3):
    model, _ = gen3
    pm = pin.buildModelFromUrdf(str(KINOVA_URDF))
    data = pm.createData()
    q0 = np.array([0.1, 0.4, -0.2, 1.0, 0.3, -0.5, 0.2])
    tau = np.array([1.0, 2.0, 0.5, -1.0, 0.2, 0.1, 0.05])
    b = 0.05

    def f(_, x):
        q, v = x[:7], x[7:]
        qp = np.concatenate([[np.cos(a), np.sin(a)] if j.nq == 2 else [a]
                             for j, a in zip(pm.joints[1:], q)])
        return np.concatenate([v, pin.aba(pm, data, qp, v, tau - b * v)])

    ref = solve_ivp(f, (0, 0.3), np.concatenate([q0, np.zeros(7)]), rtol=1e-11, atol=1e-12)
    plant = eapf.Plant(model, q0, config=eapf.PlantConfig(viscous_friction=b))
    q, qd = plant.run(np.tile(tau, (300, 1)), 1e-3)
    assert q.shape == (301, 7) and plant.time == pytest.approx(0.3)
    assert np.allclose(q[-1], ref.y[:7, -1], atol=1e-8)
    assert np.allclose(qd[-1], ref.y[7:, -1], atol=1e-7)
    assert np.allclose(plant.friction_torque(np.ones(7)), -b)
    heavy = eapf.Plant(model, q0, config={"payload_mass": 0.5})
    assert heavy.model.masses[-1] == pytest.approx(model.masses[-1] + 0.5)
    with pytest.raises(eapf.OutOfRangeError):
        eapf.Plant(model, q0, config={"viscous_friction": -1.0})
    with pytest.raises(eapf.OutOfRangeError, match="unknown plant option"):
        eapf.Plant(model, q0, config={"friction": 1.0})
    with pytest.raises(eapf.NonFiniteError):
        plant.step(np.full(7, np.nan), 1e-3)
    with pytest.raises(eapf.OutOfRangeError):
        plant.step(np.zeros(7), -1e-3)
    assert np.array_equal(plant.q, q[-1])  # state unchanged by the refused steps


# ---------------------------------------------------------------- closed loop


@pytest.fixture(scope="module")
def rust_closed_loop(tmp_path_factory):
    out = tmp_path_factory.mktemp("closed_loop")
    cargo_sim("closed_loop", "--", "--out", str(out))
    return out, {m["run"]: m for m in json.loads((out / "metrics.json").read_text())}


@pytest.mark.parametrize("run", ["apf", "eapf", "eapf-mismatch"])
def test_closed_loop_equals_the_rust_closed_loop(gen3, rust_closed_loop, run):
    model, _ = gen3
    out, metrics = rust_closed_loop
    m = metrics[run]
    if run == "apf":
        planner = eapf.PlannerConfig.apf(model)
        planner.goal_factor.enabled = True
        ctc = eapf.ComputedTorque.paper_apf()
    else:
        planner, ctc = eapf.PlannerConfig.eapf(model), eapf.ComputedTorque.paper_eapf()
    plant = eapf.PlantConfig(payload_mass=0.1, viscous_friction=0.01) if "mismatch" in run else None
    # sim's closed_loop simulates the mismatch runs 10 s past the trajectory
    # (docs/e-apf.md robustness table), the nominal runs 1 s.
    settle = 10.0 if "mismatch" in run else 1.0
    r = eapf.closed_loop(eapf.paper_scene(), planner=planner, controller=ctc, plant=plant,
                         limits="paper", options={"lambda": 100.0}, settle_time=settle)
    ours = r["metrics"]
    for key in ("duration", "tracking_rms", "tracking_max", "jerk_integral", "peak_torque",
                "min_clearance", "final_error", "peak_speed"):
        assert ours[key] == pytest.approx(m[key], rel=1e-9, abs=1e-12), key
    assert (np.isnan(ours["time_to_goal"]) and m["time_to_goal"] is None) or \
        ours["time_to_goal"] == pytest.approx(m["time_to_goal"])
    assert r["planner"]["steps"] == m["planner_steps"]
    with open(out / f"{run}.csv") as f:
        rows = list(csv.DictReader(f))
    s = r["samples"]
    assert len(rows) == len(s["t"])
    for k in (0, len(rows) // 2, len(rows) - 1):
        q = np.array([float(rows[k][f"q_{i}"]) for i in range(1, 8)])
        tau = np.array([float(rows[k][f"tau_{i}"]) for i in range(1, 8)])
        assert np.allclose(s["q"][k], q, rtol=1e-8, atol=1e-12)  # CSV: 10 significant digits
        assert np.allclose(s["tau"][k], tau, rtol=1e-8, atol=1e-12)


def test_closed_loop_reports_planning_failure(gen3):
    model, _ = gen3
    with pytest.raises(eapf.PlanningFailedError, match="Stalled"):
        eapf.closed_loop(eapf.paper_scene(), planner={"preset": "paper_apf"})
    with pytest.raises(eapf.OutOfRangeError):
        eapf.closed_loop(eapf.paper_scene(), control_period=0.0)


def test_long_calls_release_the_interpreter(gen3):
    """While a closed loop runs in a thread, the main thread keeps running Python code."""
    window = {}

    def work():
        window["start"] = time.perf_counter()
        eapf.closed_loop(eapf.paper_scene())
        window["end"] = time.perf_counter()

    ticks = []
    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    inside = [x for x in ticks if window["start"] < x < window["end"]]
    assert len(inside) > 100
