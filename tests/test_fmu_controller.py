"""Gen3Controller and Gen3ClosedLoop call by call over fmpy's FMU2Slave.

Independent truth:
- tau is computed torque: tau = RNEA(q, qd, qdd_d + kp (q_d - q) + kd (qd_d - qd))
  with Pinocchio's RNEA on Kinova's URDF (core/tests/data/gen3_7dof.urdf),
  checked at measured states the controller has never seen (1e-9 N.m: our
  dynamics match Pinocchio's to ~1e-9, core/tests/pinocchio_reference.rs);
- a planning failure (goal inside an obstacle) holds the start pose: at rest
  there tau = G(q) from Pinocchio;
- a restored state replays bit for bit (trajectory, time, reactive planner),
  also in another instance after serialisation; reset equals a fresh instance;
  two instances with different methods interleaved equal each alone;
- every bad input is an fmi2Error with a logged message and the instance
  answers afterwards (get works, reset makes it usable again).
"""

import math
import struct
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
pin = pytest.importorskip("pinocchio")

import run_paper_scenario as rps  # noqa: E402  (scripts/run_paper_scenario.py)
from fmi_harness import ERROR, OK, WARNING, Slave, names  # noqa: E402  (scripts/fmi_harness.py)

ROOT = Path(__file__).resolve().parent.parent
H = 1e-3


@pytest.fixture(scope="module")
def pin_model():
    text = (ROOT / "core" / "tests" / "data" / "gen3_7dof.urdf").read_text()
    model = pin.buildModelFromXML(text.replace('type="continuous"', 'type="revolute"'))
    return model, model.createData()


def controller(fmu_dir, tmp_path, name="ctrl", **kw):
    return Slave(fmu_dir / "Gen3Controller.fmu", tmp_path / name, name)


def closed_loop(fmu_dir, tmp_path, name="cl"):
    return Slave(fmu_dir / "Gen3ClosedLoop.fmu", tmp_path / name, name)


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


CL_OUT = names("q") + names("qd") + names("tau") + names("q_d") + ["min_clearance", "T_f", "obstacle_distance"]


def steps(s, t0, n, h=H, out=CL_OUT, inputs=None):
    rows = []
    for k in range(n):
        if inputs is not None:
            s.set(inputs(t0 + k * h))
        s.fmu.doStep(t0 + k * h, h)
        rows.append(s.get(out))
    return np.array(rows)


def test_tau_is_computed_torque_against_pinocchio(fmu_dir, tmp_path, pin_model):
    model, data = pin_model
    s = controller(fmu_dir, tmp_path).start({"saturate": False, "kp": 49.0, "kd": 11.2})
    rng = np.random.default_rng(7)
    t = 0.0
    worst = 0.0
    for k in range(12):
        q = rng.uniform(-1.0, 1.0, 7)
        qd = rng.uniform(-1.0, 1.0, 7)
        s.set({**dict(zip(names("q"), q)), **dict(zip(names("qd"), qd))})
        tau = s.get(names("tau"))
        qdes, qddes, qdddes = s.get(names("q_d")), s.get(names("qd_d")), s.get(names("qdd_d"))
        a = qdddes + 49.0 * (qdes - q) + 11.2 * (qddes - qd)
        want = pin.rnea(model, data, q, qd, a)
        worst = max(worst, np.max(np.abs(tau - want)))
        # The reference is the trajectory at t: it does not depend on q after planning.
        if k > 0:
            assert abs(s.fmu.getInteger([s.vr["status"]])[0]) == 1
        s.fmu.doStep(t, 0.25)
        t += 0.25
    assert worst < 1e-9, worst
    s.free()


def test_saturation_clamps_at_the_gen3_effort_limits(fmu_dir, tmp_path, pin_model):
    model, data = pin_model
    s = controller(fmu_dir, tmp_path).start({"kp": 1e4})
    q = np.array([1.0, -1.5, 1.0, -1.5, 1.5, 1.5, 1.5])
    s.set(dict(zip(names("q"), q)))
    tau = s.get(names("tau"))
    raw = pin.rnea(model, data, q, np.zeros(7), s.get(names("qdd_d")) + 1e4 * (s.get(names("q_d")) - q))
    # Kinova Gen3 effort limits (eapf_core::gen3::EFFORT_LIMIT): 39 N.m joints 1-4, 9 N.m joints 5-7.
    limit = np.array([39, 39, 39, 39, 9, 9, 9.0])
    np.testing.assert_allclose(tau, np.clip(raw, -limit, limit), atol=1e-9)
    mask = sum(1 << i for i in range(7) if abs(raw[i]) > limit[i])
    assert mask != 0 and s.fmu.getInteger([s.vr["saturated"]])[0] == mask
    s.free()


def test_planning_failure_holds_with_gravity_compensation(fmu_dir, tmp_path, pin_model):
    model, data = pin_model
    # Sphere 3 placed on the goal pose's end effector: no collision-free plan.
    probe = controller(fmu_dir, tmp_path, "probe").start({"obstacle1_kind": 0, "obstacle2_kind": 0,
                                                           "obstacle3_kind": 0})
    goal = np.array([1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4])
    probe.set(dict(zip(names("q"), goal)))
    ee_goal = probe.get(names("ee_position", 3))
    probe.free()
    s = controller(fmu_dir, tmp_path, "fail")
    q0 = np.array([0.1, 0.2, -0.1, 0.3, 0.0, 0.2, 0.0])
    s.set({"obstacle3_kind": 1, **dict(zip(names("obstacle3_position0", 3), ee_goal)),
           "obstacle3_radius": 0.1})
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(dict(zip(names("q"), q0)))
    # The failure reaches the importer as a status, not only as an output:
    # fmi2ExitInitializationMode returns fmi2Warning with the reason logged.
    assert s.fmu.fmi2ExitInitializationMode(s.fmu.component) == WARNING
    st = s.fmu.getInteger([s.vr["status"]])[0]
    assert st in (3, 4)
    assert any("planning" in w and "holding" in w for w in s.warnings()), s.messages
    assert any("initialisation ends without a usable plan" in w for w in s.warnings()), s.messages
    assert np.array_equal(s.get(names("q_d")), q0)
    # At rest on the held pose: tau = G(q0).
    g = pin.computeGeneralizedGravity(model, data, q0)
    np.testing.assert_allclose(s.get(names("tau")), g, atol=1e-9)
    # It keeps answering: steps, and PD pulls back towards q0.
    q1 = q0 + 0.01
    s.set(dict(zip(names("q"), q1)))
    s.fmu.doStep(0.0, H)
    tau = s.get(names("tau"))
    want = pin.rnea(model, data, q1, np.zeros(7), 49.0 * (q0 - q1))
    np.testing.assert_allclose(tau, want, atol=1e-9)
    assert s.fmu.getReal([s.vr["T_f"]])[0] == 0.0
    s.free()


@pytest.mark.parametrize("mode", [0, 1])
def test_state_rollback_and_serialisation_replay_bit_identically(fmu_dir, tmp_path, mode):
    params = {"mode": mode}
    a = closed_loop(fmu_dir, tmp_path, "a").start(params)
    steps(a, 0.0, 400)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    first = steps(a, 0.4, 300)
    a.fmu.setFMUstate(state)
    assert a.fmu.getRealStatus(2) == pytest.approx(0.4, abs=1e-15)
    second = steps(a, 0.4, 300)
    assert np.array_equal(bits(first), bits(second))
    a.fmu.freeFMUstate(state)
    # Into a fresh, only-instantiated instance with default parameters.
    b = closed_loop(fmu_dir, tmp_path, "b")
    st = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(st)
    b.fmu.freeFMUstate(st)
    third = steps(b, 0.4, 300)
    assert np.array_equal(bits(first), bits(third))
    assert b.fmu.getInteger([b.vr["mode"]])[0] == mode
    # A corrupted blob is refused and the instance still answers.
    raw = bytes(blob)
    bad = raw[:100] + bytes([raw[100] ^ 1]) + raw[101:]
    c = closed_loop(fmu_dir, tmp_path, "c")
    assert c.status(c.fmu.deSerializeFMUstate, bad) == ERROR
    assert c.fmu.reset() == OK
    c.start(params)
    steps(c, 0.0, 2)
    for s in (a, b, c):
        s.free()


def fnv1a64(data):
    """FNV-1a 64 with the published offset basis and prime (independent of the FMU's)."""
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def reseal(body):
    """A state with its trailing checksum recomputed for `body` (all bytes before it)."""
    return bytes(body) + fnv1a64(body).to_bytes(8, "little")


# The reactive controller's state ends with its planner snapshot (fmu/README.md,
# "FMU state"): ... q (7 f64), qd (7 f64), time f64, steps u32, stall_count u32,
# best_goal_distance f64, escapes u32, walk_left u32, sub_goal (7 f64),
# rng_state u64, reached u8; then the integral of the computed-torque error (7 f64), the
# message count u32 and the checksum u64.
SNAPSHOT_FROM_END = {"rng_state": 21 + 56, "q": 12 + 56 + 209, "integral": 12 + 56}


def test_reactive_state_is_constant_size_and_validated(fmu_dir, tmp_path):
    """Reactive closed loop over the C ABI: the serialised state has the same
    size after 100 and after 2000 steps (no step log), rolls back and restores
    in another instance bit for bit, and a state with a zero generator state
    or a NaN planner q (checksum intact) is an fmi2Error with a logged reason."""
    a = closed_loop(fmu_dir, tmp_path, "a").start({"mode": 1})
    steps(a, 0.0, 100)
    at100 = bytes(a.fmu.serializeFMUstate(a.fmu.getFMUstate()))
    steps(a, 0.1, 1900)
    state = a.fmu.getFMUstate()
    blob = bytes(a.fmu.serializeFMUstate(state))
    print(f"\nreactive closed-loop state: {len(at100)} B after 100 steps, {len(blob)} B after 2000")
    assert len(at100) == len(blob)
    first = steps(a, 2.0, 500)
    a.fmu.setFMUstate(state)
    second = steps(a, 2.0, 500)
    assert np.array_equal(bits(first), bits(second))
    b = closed_loop(fmu_dir, tmp_path, "b")
    st = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(st)
    third = steps(b, 2.0, 500)
    assert np.array_equal(bits(first), bits(third))

    assert reseal(blob[:-8]) == blob  # the independent checksum agrees
    assert blob[-12:-8] == bytes(4)  # no pending messages: the integral ends 12 B before the end
    integral = len(blob) - SNAPSHOT_FROM_END["integral"]
    assert blob[integral:integral + 56] == bytes(56)  # integral action off: a zero integral
    rng = len(blob) - SNAPSHOT_FROM_END["rng_state"]
    assert int.from_bytes(blob[rng:rng + 8], "little") != 0
    q = len(blob) - SNAPSHOT_FROM_END["q"]
    c = closed_loop(fmu_dir, tmp_path, "c")
    for at, value, text in [(rng, bytes(8), "generator state is 0"),
                            (q + 16, struct.pack("<d", math.nan), "q is not finite"),
                            (integral + 8, struct.pack("<d", math.inf), "non-finite integral")]:
        bad = reseal(blob[:at] + value + blob[at + len(value):-8])
        c.messages.clear()
        assert c.status(c.fmu.deSerializeFMUstate, bad) == ERROR
        assert any(text in m for m in c.errors()), c.errors()
        assert c.fmu.reset() == OK
    c.start({"mode": 1})
    steps(c, 0.0, 2)
    for s in (a, b, c):
        s.free()


def test_controller_state_covers_the_trajectory(fmu_dir, tmp_path):
    """The standalone controller's state carries the planned trajectory: a
    second instance restored from it gives the same tau without planning."""
    a = controller(fmu_dir, tmp_path, "a").start()
    q = np.full(7, 0.05)
    for k in range(100):
        a.fmu.doStep(k * H, H)
    blob = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
    b = controller(fmu_dir, tmp_path, "b")
    b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(blob))
    for s in (a, b):
        s.set(dict(zip(names("q"), q)))
    out = names("tau") + names("q_d") + names("qd_d") + names("qdd_d") + ["T_f"]
    assert np.array_equal(bits(a.get(out)), bits(b.get(out)))
    assert len(blob) > 40 * 7 * 8  # the control points (60 here) are in the state
    a.free()
    b.free()


def test_reset_gives_a_fresh_run(fmu_dir, tmp_path):
    fresh = closed_loop(fmu_dir, tmp_path, "fresh").start()
    want = steps(fresh, 0.0, 200)
    fresh.free()
    s = closed_loop(fmu_dir, tmp_path, "reused").start({"gamma": 0.0, "kp": 25.0, "q0[1]": 0.3})
    steps(s, 0.0, 50)
    assert s.fmu.reset() == OK
    s.start()
    assert s.get(["gamma", "kp", "q0[1]"]).tolist() == [0.8, 49.0, 0.0]
    assert np.array_equal(bits(want), bits(steps(s, 0.0, 200)))
    s.free()


def test_two_instances_with_different_methods_are_independent(fmu_dir, tmp_path):
    apf, eapf = rps.RUNS["apf"]["params"], rps.RUNS["eapf"]["params"]
    alone_a = steps(closed_loop(fmu_dir, tmp_path, "sa").start(apf), 0.0, 300)
    alone_b = steps(closed_loop(fmu_dir, tmp_path, "sb").start(eapf), 0.0, 300)
    a = closed_loop(fmu_dir, tmp_path, "a").start(apf)
    b = closed_loop(fmu_dir, tmp_path, "b").start(eapf)
    ra, rb = [], []
    for k in range(300):
        a.fmu.doStep(k * H, H)
        b.fmu.doStep(k * H, H)
        ra.append(a.get(CL_OUT))
        rb.append(b.get(CL_OUT))
    assert np.array_equal(bits(alone_a), bits(np.array(ra)))
    assert np.array_equal(bits(alone_b), bits(np.array(rb)))
    assert not np.array_equal(alone_a, alone_b)
    a.free()
    b.free()


def test_variable_communication_steps(fmu_dir, tmp_path):
    """Steps of 1, 2.5 and 7 ms in a row end where 1 ms ticks end (the closed
    loop takes ceil(h / 1 ms) ticks), within 1e-9 (tick lengths h/n differ)."""
    ref = closed_loop(fmu_dir, tmp_path, "ref").start()
    want = steps(ref, 0.0, 100)[-1]
    s = closed_loop(fmu_dir, tmp_path, "var").start()
    t = 0.0
    for h in [1e-3, 2e-3, 7e-3, 5e-3, 10e-3, 25e-3, 50e-3]:
        s.fmu.doStep(t, h)
        t += h
    assert t == pytest.approx(0.1)
    got = s.get(CL_OUT)
    np.testing.assert_allclose(got, want, atol=1e-9)
    # A 2.5 ms step takes three ticks of 0.833 ms: close to, not equal to, 1 ms ticks.
    s.fmu.doStep(t, 2.5e-3)
    assert np.all(np.isfinite(s.get(CL_OUT)))
    ref.free()
    s.free()


def test_bad_inputs_are_errors_and_the_instance_still_answers(fmu_dir, tmp_path):
    s = controller(fmu_dir, tmp_path).start()
    F = s.fmu

    def expect(f, *args, text, params=None):
        n = len(s.messages)
        assert s.status(f, *args) == ERROR, text
        new = [m for st, _, m in s.messages[n:] if st == ERROR]
        assert any(text in m for m in new), (text, new)
        assert len(F.getReal(s.refs(names("tau")))) == 7  # still answers
        assert s.status(F.doStep, 0.0, H) == ERROR  # error state: no steps
        assert F.reset() == OK
        s.start()
        F.doStep(0.0, H)
        assert F.reset() == OK
        s.start()

    q1 = s.vr["q[1]"]
    expect(F.setReal, [q1], [math.nan], text="must be finite")
    expect(F.setReal, [s.vr["qd[2]"]], [math.inf], text="must be finite")
    expect(F.setReal, [s.vr["gamma"]], [0.5], text="fixed parameter")
    expect(F.setReal, [s.vr["tau[1]"]], [0.0], text="only inputs and tunable parameters")
    expect(F.setReal, [s.vr["obstacle1_position[1]"]], [1e3], text="outside")
    expect(F.doStep, 1.0, H, text="currentCommunicationPoint")
    expect(F.doStep, 0.0, -H, text="communicationStepSize")
    # Parameters checked before initialisation.
    for params, text in [({"gamma": 1.5}, "outside"), ({"mode": 2}, "outside"),
                         ({"obstacle4_kind": 7}, "outside"), ({"kp": -1.0}, "outside"),
                         ({"q_goal[2]": 3.0}, "outside")]:
        F.reset()
        assert s.status(s.set, params) == ERROR, params
        assert any(text in m for m in s.errors()), (params, s.errors()[-3:])
        F.reset()
    # Every declared value works (tests/test_fmu_bounds.py): a zero radius is
    # outside the declared range, refused when set.
    F.reset()
    assert s.status(s.set, {"obstacle4_radius": 0.0}) == ERROR
    assert "outside [0.001, 10]" in s.errors()[-1]
    assert F.reset() == OK
    s.start()
    F.doStep(0.0, H)
    s.free()


def test_reactive_mode_avoids_a_moving_obstacle(fmu_dir, tmp_path):
    """Reactive mode with the obstacles from the inputs: a sphere sweeps
    through the region the arm passes. Plan-then-track (planned against the
    sphere where it was at t = 0) runs into it (clearance < 0); the reactive
    mode keeps the whole arm clear of it and still reaches the goal; the FMU
    state replays the planner bit for bit with moving inputs."""
    params = {"obstacles_from_inputs": True, "obstacle4_kind": 1, "obstacle4_radius": 0.08}

    def moving(t):
        # Obstacle 4: from (0.5, 0.6, 0.75) m towards -x at 5 cm/s.
        return {"obstacle4_position[1]": 0.5 - 0.05 * t, "obstacle4_position[2]": 0.6,
                "obstacle4_position[3]": 0.75, "obstacle4_velocity[1]": -0.05}

    planned = closed_loop(fmu_dir, tmp_path, "planned").start({**params, "mode": 0})
    hit = steps(planned, 0.0, 6000, inputs=moving)[:, CL_OUT.index("min_clearance")].min()
    planned.free()
    assert hit < 0.0, hit
    s = closed_loop(fmu_dir, tmp_path, "react").start({**params, "mode": 1})

    rows = steps(s, 0.0, 4000, inputs=moving)
    state = s.fmu.getFMUstate()
    more = steps(s, 4.0, 200, inputs=moving)
    s.fmu.setFMUstate(state)
    again = steps(s, 4.0, 200, inputs=moving)
    assert np.array_equal(bits(more), bits(again))
    rest = steps(s, 4.2, 11000, inputs=moving)
    all_rows = np.vstack([rows, more, rest])
    clearance = all_rows[:, CL_OUT.index("min_clearance")]
    assert clearance.min() > 0.0, clearance.min()
    assert s.fmu.getInteger([s.vr["status"]])[0] == 2
    assert s.get(["goal_error"])[0] < 0.011
    print(f"\nmoving sphere: plan-then-track clearance {hit:.3f} m; reactive {clearance.min():.3f} m, "
          f"goal reached at {s.get(['T_f'])[0]:.2f} s")
    s.free()
