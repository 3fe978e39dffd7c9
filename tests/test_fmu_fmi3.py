"""The FMI 3.0 co-simulation FMUs (build/fmus/fmi3/) driven call by call
through fmpy's FMU3Slave, mirroring the FMI 2.0 tests (test_fmu_slave.py,
test_fmu_controller.py): validation and simulation by fmpy, FMU states
(rollback, serialisation into another instance, corruption), reset, two
instances, another thread, variable steps, and every rejected input: each
asserts the returned status, that an Error message came through the
logger, that afterwards stepping is refused while getters answer, and that a
reset makes the instance usable again.

Independent truth: the FMI 2.0 FMUs of the same library. At the same steps
the FMI 3.0 and FMI 2.0 results are bit-identical (plant, controller in both
modes, closed loop), so everything the FMI 2.0 tests check against
Pinocchio and the native closed loop holds for FMI 3.0 as well.
"""

import ctypes
import math
import threading

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi3 import fmi3LogMessageCallback  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

import fmi_harness  # noqa: E402  (scripts/fmi_harness.py)
from fmi_harness import ERROR, OK, WARNING, Slave, names  # noqa: E402

H = 1e-3
MODELS = ["Gen3Plant", "Gen3Controller", "Gen3ClosedLoop"]


@pytest.fixture(scope="module")
def fmi3_dir(fmu_dir):
    return fmu_dir / "fmi3"


@pytest.fixture(scope="module")
def unzipped(fmi3_dir, tmp_path_factory):
    out = {}
    for m in MODELS:
        fmu = fmi3_dir / f"{m}.fmu"
        out[m] = (read_model_description(str(fmu)), extract(str(fmu), str(tmp_path_factory.mktemp(m))))
    return out


def Slave3(unzipped, model="Gen3Plant", name="inst", token=None, logging_on=True, event_mode_used=False):
    """The harness's FMI 3.0 instance of one of the unpacked models."""
    return fmi_harness.Slave3(instance_name=name, extracted=unzipped[model], guid=token, logging_on=logging_on,
                              event_mode_used=event_mode_used)


PLANT_OUT = ["q", "qd", "ee_position", "ee_velocity"]
Q0 = [0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2]
QD0 = [0.2, -0.1, 0.3, 0.0, 0.4, -0.2, 0.5]
PARAMS = {**{f"q0[{i + 1}]": x for i, x in enumerate(Q0)}, "qd0": QD0}
TAU_1 = [1.0, -2.0, 0.5, 3.0, -0.2, 0.1, 0.05]


def run(s, t0, n, tau=None, h=H, out=PLANT_OUT):
    if tau is not None:
        s.set({"tau": tau})
    rows, t = [], t0
    for _ in range(n):
        s.fmu.doStep(t, h)
        t += h
        rows.append(s.get(out))
    return np.array(rows), t


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_and_fmutool_validate_and_fmpy_simulates(fmi3_dir, model):
    path = str(fmi3_dir / f"{model}.fmu")
    assert validate_fmu(path) == []
    assert fmi_harness.validation_problems(path) == []  # fmpy and fmutool -check (FMI-3.0)
    md = read_model_description(path)
    assert md.fmiVersion == "3.0" and md.coSimulation is not None
    assert (md.modelExchange is not None) == (model == "Gen3Plant")
    # Arrays where their bounds are uniform: q is one Float64 of 7.
    q = next(v for v in md.modelVariables if v.name in ("q", "tau"))
    assert [int(d.start) for d in q.dimensions] == [7]
    res = simulate_fmu(path, stop_time=0.05, output_interval=0.01)
    assert len(res) == 6 and np.isfinite(res["time"]).all()


def test_fmi3_and_fmi2_results_are_bit_identical_for_every_model(fmu_dir, fmi3_dir, tmp_path):
    """The same parameters and steps through FMI 2.0 and FMI 3.0 give the same
    bits: the plant under torques, the controller (plan-then-track and
    reactive) fed the plant's state, the closed loop."""
    for model in MODELS:
        for mode in ((0, 1) if model != "Gen3Plant" else (None,)):
            s2 = Slave(fmu_dir / f"{model}.fmu", tmp_path / f"{model}2{mode}", "two")
            d3 = extract(str(fmi3_dir / f"{model}.fmu"), str(tmp_path / f"{model}3{mode}"))
            s3 = Slave3({model: (read_model_description(str(fmi3_dir / f"{model}.fmu")), d3)}, model, "three")
            params = {} if mode is None else {"mode": mode}
            s2.set(params)
            s3.set(params)
            s2.fmu.setupExperiment(startTime=0.0)
            s2.fmu.enterInitializationMode()
            s3.fmu.enterInitializationMode(startTime=0.0)
            if model == "Gen3Controller":
                start = [1.0, -0.5, 0.3, -1.2, 0.4, 0.9, -0.2]
                s2.set(dict(zip(names("q"), start)))
                s3.set({"q": start})
            s2.fmu.exitInitializationMode()
            s3.fmu.exitInitializationMode()
            outs = {"Gen3Plant": ["q", "qd", "ee_position"],
                    "Gen3Controller": ["tau", "q_d", "qd_d", "min_clearance"],
                    "Gen3ClosedLoop": ["q", "qd", "tau", "obstacle_distance"]}[model]
            names2 = []
            for n in outs:
                names2 += names(n, s3.size(n)) if s3.size(n) > 1 else [n]
            t = 0.0
            for k in range(150):
                if model == "Gen3Plant":
                    s2.set(dict(zip(names("tau"), TAU_1)))
                    s3.set({"tau": TAU_1})
                if model == "Gen3Controller":
                    qk = [0.01 * k * (i + 1) for i in range(7)]
                    s2.set(dict(zip(names("q"), qk)))
                    s3.set({"q": qk})
                a = np.array(s2.fmu.getReal(s2.refs(names2)))
                b = s3.get(outs)
                assert np.array_equal(bits(a), bits(b)), (model, mode, k)
                h = H if k % 3 else 2.5 * H
                s2.fmu.doStep(t, h)
                s3.fmu.doStep(t, h)
                t += h
            if model != "Gen3Plant":
                assert s2.fmu.getInteger([s2.vr["status"]])[0] == s3.get_int("status")
            s2.free()
            s3.free()


def test_state_rollback_replays_bit_identically(unzipped):
    s = Slave3(unzipped).start(PARAMS)
    run(s, 0.0, 50, TAU_1)
    state = s.fmu.getFMUState()
    first, _ = run(s, 0.05, 100, [0.0] * 7)
    s.fmu.setFMUState(state)
    second, _ = run(s, 0.05, 100, [0.0] * 7)
    assert np.array_equal(bits(first), bits(second))
    # GetFMUState with an existing state overwrites it in place.
    s.fmu.fmi3GetFMUState(s.fmu.component, ctypes.byref(state))
    run(s, 0.15, 10)
    s.fmu.setFMUState(state)
    assert np.array_equal(bits(s.get(PLANT_OUT)), bits(second[-1]))
    # From the error state, SetFMUState brings back a working instance.
    assert s.status(s.fmu.doStep, 99.0, H) == ERROR
    assert s.status(s.fmu.doStep, 0.15, H) == ERROR
    s.fmu.setFMUState(state)
    again, _ = run(s, 0.15, 1)
    assert np.array_equal(bits(again[0]), bits(s.get(PLANT_OUT)))
    s.fmu.freeFMUState(state)
    assert not state
    s.free()


def test_serialised_state_restores_in_another_instance_and_corruption_is_refused(unzipped):
    a = Slave3(unzipped, name="a").start(PARAMS)
    run(a, 0.0, 30, TAU_1)
    state = a.fmu.getFMUState()
    blob = a.fmu.serializeFMUState(state)
    a.fmu.freeFMUState(state)
    expected, _ = run(a, 0.03, 40, [0.5] * 7)
    b = Slave3(unzipped, name="b")  # only instantiated, default parameters
    st = b.fmu.deserializeFMUState(blob)
    b.fmu.setFMUState(st)
    b.fmu.freeFMUState(st)
    got, _ = run(b, 0.03, 40, [0.5] * 7)
    assert np.array_equal(bits(expected), bits(got))
    assert b.get(["qd0"]).tolist() == QD0  # parameters came along
    raw = bytes(blob)
    version = int.from_bytes(raw[8:12], "little")
    other = [raw[:8] + v.to_bytes(4, "little") + raw[12:] for v in (version - 1, version + 1)]
    for bad in (raw[:-1], raw[:10], raw[:40] + bytes([raw[40] ^ 1]) + raw[41:], b"x" * len(raw), *other):
        c = Slave3(unzipped, name="c")
        assert c.status(c.fmu.deserializeFMUState, bad) == ERROR
        assert any("FMU state" in m for m in c.errors()), c.errors()
        assert c.fmu.reset() == OK
        c.start(PARAMS)
        run(c, 0.0, 2)
        c.free()
    a.free()
    b.free()


def test_fmi2_states_do_not_restore_in_fmi3(unzipped, fmu_dir, tmp_path):
    md2 = read_model_description(str(fmu_dir / "Gen3Plant.fmu"))
    d2 = extract(str(fmu_dir / "Gen3Plant.fmu"), str(tmp_path / "p2"))
    s2 = Slave(instance_name="plant", extracted=(md2, d2), log_events=True).start()
    st = s2.fmu.getFMUstate()
    blob2 = s2.fmu.serializeFMUstate(st)
    s3 = Slave3(unzipped)
    assert s3.status(s3.fmu.deserializeFMUState, bytes(blob2)) == ERROR
    assert any("belongs to model" in m for m in s3.errors()), s3.errors()
    s2.fmu.freeFMUstate(st)
    s2.free()
    s3.fmu.freeInstance()


def test_reset_gives_a_fresh_run(unzipped):
    fresh = Slave3(unzipped, name="fresh").start()
    reference, _ = run(fresh, 0.0, 100, TAU_1)
    fresh.free()
    s = Slave3(unzipped, name="reused").start({**PARAMS, "payload_mass": 2.0, "max_step": 5e-4})
    run(s, 0.0, 100, [3.0] * 7)
    assert s.fmu.reset() == OK
    # Start values again; FMI 3.0 answers them before initialisation.
    assert s.get(["q0[1]", "payload_mass", "max_step"]).tolist() == [0.0, 0.0, 1e-3]
    s.start()
    got, _ = run(s, 0.0, 100, TAU_1)
    assert np.array_equal(bits(reference), bits(got))
    s.free()


def test_two_instances_are_independent_and_threads_are_fine(unzipped):
    alone_a, _ = run(Slave3(unzipped, name="solo_a").start(PARAMS), 0.0, 60, TAU_1)
    alone_b, _ = run(Slave3(unzipped, name="solo_b").start({"payload_mass": 3.0}), 0.0, 60, [0.0] * 7)
    a = Slave3(unzipped, name="a").start(PARAMS)
    b = Slave3(unzipped, name="b").start({"payload_mass": 3.0})
    a.set({"tau": TAU_1})
    b.set({"tau": [0.0] * 7})
    ra, rb = [], []
    for k in range(60):
        a.fmu.doStep(k * H, H)
        b.fmu.doStep(k * H, H)
        ra.append(a.get(PLANT_OUT))
        rb.append(b.get(PLANT_OUT))
    assert np.array_equal(bits(alone_a), bits(np.array(ra)))
    assert np.array_equal(bits(alone_b), bits(np.array(rb)))
    a.free()
    b.free()
    s = Slave3(unzipped, name="threaded").start(PARAMS)
    box = {}
    th = threading.Thread(target=lambda: box.update(r=run(s, 0.0, 60, TAU_1)[0]))
    th.start()
    th.join()
    assert np.array_equal(bits(alone_a), bits(box["r"]))
    s.free()


def test_variable_communication_steps(unzipped):
    fixed, _ = run(Slave3(unzipped, name="fixed").start(PARAMS), 0.0, 200, TAU_1)
    s = Slave3(unzipped, name="variable").start(PARAMS)
    s.set({"tau": TAU_1})
    t, i = 0.0, 0
    sizes = [1e-3, 2.5e-3, 3e-4, 7e-4, 4e-3, 1.5e-3, 5e-4]
    while t < 0.2 - 1e-12:
        h = min(sizes[i % len(sizes)], 0.2 - t)
        _, _, _, last = s.fmu.doStep(t, h)
        t += h
        assert last == pytest.approx(t, abs=1e-12)
        i += 1
    assert np.abs(s.get(PLANT_OUT) - fixed[-1]).max() < 1e-7
    s.free()


def expect_error(s, f, *args, text, params=PARAMS):
    n = len(s.messages)
    assert s.status(f, *args) == ERROR, text
    new = [m for st, _, m in s.messages[n:] if st == ERROR]
    assert any(text in m for m in new), (text, new)
    assert len(s.get(["q"])) == 7  # getters answer in the error state
    assert s.status(s.fmu.doStep, 0.0, H) == ERROR
    assert s.status(s.fmu.setFloat64, [s.ref("tau")], [0.0] * 7) == ERROR
    assert "illegal call sequence" in s.errors()[-1]
    assert s.fmu.reset() == OK
    s.start(params)
    run(s, 0.0, 2, [0.0] * 7)


def test_every_bad_input_is_an_error_and_leaves_a_working_instance(unzipped):
    s = Slave3(unzipped).start(PARAMS)
    F = s.fmu
    c = F.component
    tau, q = s.ref("tau"), s.ref("q")
    nan, inf = math.nan, math.inf
    cases = [
        (F.setFloat64, [tau], [nan] + [0.0] * 6, "must be finite"),
        (F.setFloat64, [tau], [inf] + [0.0] * 6, "must be finite"),
        (F.setFloat64, [tau], [0.0] * 6, "nValues = 6"),
        (F.setFloat64, [9999], [1.0], "unknown value reference 9999"),
        (F.getFloat64, [9999], "unknown value reference 9999"),
        (F.getInt32, [tau], "is a Float64, not a Int32"),
        (F.getFloat32, [tau], "is not a Float32"),
        (F.setUInt64, [tau], [1], "is not a UInt64"),
        (F.setFloat64, [q], [0.0] * 7, "only inputs and tunable parameters"),
        (F.setFloat64, [s.ref("max_step")], [2e-3], "fixed parameter"),
        (F.setFloat64, [0], [1.0], "causality independent"),
        (F.doStep, 5 * H, H, "currentCommunicationPoint"),
        (F.doStep, 0.0, 0.0, "communicationStepSize"),
        (F.doStep, 0.0, -H, "communicationStepSize"),
        (F.doStep, 0.0, nan, "communicationStepSize"),
        (F.enterInitializationMode, None, 0.0, None, "illegal call sequence"),
        (F.enterEventMode, "only for model exchange"),
        (F.enterStepMode, "not in event mode"),
        (F.enterConfigurationMode, "no structural parameters"),
        (F.exitConfigurationMode, "not in configuration mode"),
        (F.getDirectionalDerivative, [q], [tau], [1.0] * 7, "not supported"),
        (F.getAdjointDerivative, [q], [tau], [1.0] * 7, "not supported"),
        (F.getOutputDerivatives, [q], [1], "not supported"),
        (F.fmi3EvaluateDiscreteStates, c, "not supported"),
        (F.fmi3GetNumberOfVariableDependencies, c, q, ctypes.byref(ctypes.c_size_t()), "not supported"),
        (F.fmi3GetNumberOfContinuousStates, c, ctypes.byref(ctypes.c_size_t()), "only for model exchange"),
        (F.fmi3ActivateModelPartition, c, 0, 0.0, "scheduled execution"),
        (F.setClock, [tau], [True], "is not a Clock"),
    ]
    for f, *args, text in cases:
        expect_error(s, f, *args, text=text)
    # Getters and setters of absent types with no value references succeed.
    assert F.getFloat32([], 0) == [] and F.getInt64([], 0) == []
    # A model failure inside the step is an error naming the step.
    s.set({"tau": [1e300] * 7})
    before = s.get(PLANT_OUT)
    assert s.status(F.doStep, 2 * H, H) == ERROR
    assert "model step from t = 0.002" in s.errors()[-1]
    assert np.array_equal(bits(s.get(PLANT_OUT)), bits(before))
    F.freeInstance()


def test_out_of_range_parameters_and_illegal_order_before_init(unzipped):
    s = Slave3(unzipped)
    F = s.fmu
    for name, x, text in [("q0[2]", 2.3, "outside [-2.24, 2.24]"), ("payload_mass", -1.0, "outside"),
                          ("max_step", 0.0, "outside"), ("q0[1]", math.nan, "must be finite")]:
        n = len(s.messages)
        assert s.status(F.setFloat64, [s.ref(name)], [x]) == ERROR
        assert any(text in m for st, _, m in s.messages[n:] if st == ERROR), text
        assert F.reset() == OK
    # One bad element of an array writes none of them.
    assert s.status(F.setFloat64, [s.ref("qd0")], [0.0] * 6 + [11.0]) == ERROR
    assert F.reset() == OK
    assert s.get(["qd0"]).tolist() == [0.0] * 7
    # Calculated outputs have no value before initialisation mode.
    assert s.status(F.getFloat64, [s.ref("q")], 7) == ERROR
    assert "no value before initialisation" in s.errors()[-1]
    assert F.reset() == OK
    assert s.status(F.doStep, 0.0, H) == ERROR
    assert F.reset() == OK
    s.start(stop_time=0.01)
    run(s, 0.0, 10)
    assert s.status(F.doStep, 0.01, H) == ERROR
    assert "stopTime" in s.errors()[-1]
    assert F.reset() == OK
    s.start()
    F.terminate()
    assert s.status(F.terminate) == ERROR
    F.freeInstance()


def test_instantiation_refuses_bad_arguments(unzipped):
    with pytest.raises(Exception, match="Failed to instantiate"):
        Slave3(unzipped, token="{00000000-0000-5000-8000-000000000000}")
    with pytest.raises(Exception, match="Failed to instantiate"):
        Slave3(unzipped, event_mode_used=True)  # hasEventMode="false"
    s = Slave3(unzipped)
    f = s.fmu.dll.fmi3InstantiateCoSimulation
    f.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_bool, ctypes.c_bool,
                  ctypes.c_bool, ctypes.c_bool, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p,
                  fmi3LogMessageCallback, ctypes.c_void_p]
    f.restype = ctypes.c_void_p
    token = s.md.guid.encode()
    log = s.fmu.logMessage
    assert f(b"", token, None, False, True, False, False, None, 0, None, log, None) is None
    assert f(b"x", token, None, False, True, False, False, (ctypes.c_uint32 * 1)(1), 1, None, log, None) is None
    ok = f(b"x", token, None, False, True, False, False, None, 0, None, log, None)  # NULL resourcePath
    assert ok is not None
    s.fmu.dll.fmi3FreeInstance.argtypes = [ctypes.c_void_p]
    s.fmu.dll.fmi3FreeInstance(ok)
    # Scheduled execution is not offered; the controller is no ME FMU.
    se = s.fmu.dll.fmi3InstantiateScheduledExecution
    se.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_bool, ctypes.c_bool,
                   ctypes.c_void_p, fmi3LogMessageCallback, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
    se.restype = ctypes.c_void_p
    assert se(b"x", token, None, False, True, None, log, None, None, None) is None
    assert any("scheduled execution is not offered" in m for m in s.errors())
    assert sum("fmi3InstantiateCoSimulation" in m for m in s.errors()) == 2
    s.start().free()


def test_format_characters_and_logging_categories(unzipped):
    s = Slave3(unzipped, name="%s%s%n%d")
    assert s.status(s.fmu.setDebugLogging, True, ["%s%s%n"]) == ERROR
    assert any('unknown log category "%s%s%n"' in m for m in s.errors())
    assert s.fmu.reset() == OK
    s.fmu.setDebugLogging(True, ["logEvents"])
    s.start()
    run(s, 0.0, 1)
    assert any(cat == "logEvents" and "fmi3DoStep" in m for _, cat, m in s.messages)
    s.free()


def test_controller_planning_failure_returns_warning_then_holds(unzipped, fmi3_dir):
    """Goal inside an obstacle: ExitInitializationMode returns fmi3Warning with
    the reason logged, the status output says stalled/error, and the
    controller holds the start pose (tau = gravity compensation there is
    checked against Pinocchio in test_fmu_controller.py)."""
    probe = Slave3(unzipped, "Gen3Controller", "probe").start(
        {"obstacle1_kind": 0, "obstacle2_kind": 0, "obstacle3_kind": 0},
        inputs={"q": [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4]})
    ee_goal = probe.get(["ee_position"])
    probe.free()
    s = Slave3(unzipped, "Gen3Controller", "fail")
    s.set({"q_goal": [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4], "obstacle3_position0": ee_goal,
           "obstacle3_radius": 0.08, "obstacle3_kind": 1})
    s.fmu.enterInitializationMode(startTime=0.0)
    status = s.fmu.fmi3ExitInitializationMode(s.fmu.component)
    assert status == WARNING
    warnings = [m for st, _, m in s.messages if st == WARNING]
    assert any("fmi3ExitInitializationMode" in m or "initialisation ends without a usable plan" in m
               for m in warnings), warnings
    assert s.get_int("status") in (3, 4)
    s.fmu.doStep(0.0, H)
    assert s.get_int("status") in (3, 4)
    s.free()


def test_model_structure_lists_array_variables(fmi3_dir):
    md = read_model_description(str(fmi3_dir / "Gen3Controller.fmu"))
    by_vr = {v.valueReference: v for v in md.modelVariables}
    tau = next(o for o in md.outputs if o.variable.name == "tau")
    deps = {d.name for d in tau.dependencies}
    assert {"q", "qd"} <= deps
    assert all(by_vr[d.valueReference].causality == "input" for d in tau.dependencies)


@pytest.mark.parametrize("mode", [0, 1])
def test_closed_loop_state_rollback_and_serialisation_in_fmi3(unzipped, mode):
    """The closed loop's FMI 3.0 state (plan-then-track and reactive): rollback
    and restore into a fresh instance replay bit for bit; a corrupted state is
    refused and the instance still works."""
    out = ["q", "qd", "tau", "q_d", "min_clearance"]

    def steps(s, t0, n):
        rows = []
        for k in range(n):
            s.fmu.doStep(t0 + k * H, H)
            rows.append(s.get(out))
        return np.array(rows)

    a = Slave3(unzipped, "Gen3ClosedLoop", "a").start({"mode": mode})
    steps(a, 0.0, 300)
    state = a.fmu.getFMUState()
    blob = a.fmu.serializeFMUState(state)
    first = steps(a, 0.3, 200)
    a.fmu.setFMUState(state)
    second = steps(a, 0.3, 200)
    assert np.array_equal(bits(first), bits(second))
    a.fmu.freeFMUState(state)
    b = Slave3(unzipped, "Gen3ClosedLoop", "b")
    st = b.fmu.deserializeFMUState(blob)
    b.fmu.setFMUState(st)
    b.fmu.freeFMUState(st)
    assert np.array_equal(bits(first), bits(steps(b, 0.3, 200)))
    assert b.get_int("mode") == mode
    raw = bytes(blob)
    c = Slave3(unzipped, "Gen3ClosedLoop", "c")
    assert c.status(c.fmu.deserializeFMUState, raw[:100] + bytes([raw[100] ^ 1]) + raw[101:]) == ERROR
    assert c.fmu.reset() == OK
    c.start({"mode": mode})
    steps(c, 0.0, 2)
    for s in (a, b, c):
        s.free()
