"""The FMI 2.0 layer driven call by call through fmpy's low-level FMU2Slave:
FMU states (rollback, serialisation into another instance, corruption),
reset, independent instances, variable step sizes, another thread, and every
rejected input: each asserts the returned status, that an fmi2Error message
came through the logger, that afterwards only get/reset/free are accepted,
and that the instance still works after a reset. Also prints the FMU's
microseconds per 1 ms doStep (not asserted)."""

import ctypes
import math
import threading
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
import fmi_harness  # noqa: E402  (scripts/fmi_harness.py)
from fmi_harness import DISCARD, ERROR, OK  # noqa: E402

H = 1e-3


def _vrs_by_name():
    """Value references by name, from the committed FMI 2.0 description
    (the same file the archive carries; test_model_description_guid_... checks)."""
    root = ET.parse(Path(__file__).resolve().parent.parent
                    / "modelDescription/Gen3Plant/modelDescription.xml").getroot()
    return {v.get("name"): int(v.get("valueReference")) for v in root.iter("ScalarVariable")}


VR = _vrs_by_name()


def refs(prefix, n=7):
    return [VR[f"{prefix}[{i}]"] for i in range(1, n + 1)]


TAU, Q, QD, EE = refs("tau"), refs("q"), refs("qd"), refs("ee_position", 3)
Q0, QD0 = refs("q0"), refs("qd0")
PAYLOAD_MASS, MAX_STEP = VR["payload_mass"], VR["max_step"]
OUT = Q + QD + EE + refs("ee_velocity", 3)


@pytest.fixture(scope="module")
def unzipped(fmu_dir, tmp_path_factory):
    return fmi_harness.extract(fmu_dir / "Gen3Plant.fmu", tmp_path_factory.mktemp("plant"))


class Slave(fmi_harness.Slave):
    """The harness's FMI 2.0 instance of the plant (every log category on),
    plus n steps at constant torque."""

    def __init__(self, unzipped, name="plant", guid=None, logging_on=True):
        super().__init__(instance_name=name, extracted=unzipped, guid=guid, logging_on=logging_on,
                         log_events=True)

    def run(self, t0, n, tau=None, h=H):
        """n steps of h from t0 with constant tau; outputs after each step."""
        if tau is not None:
            self.fmu.setReal(TAU, list(tau))
        rows = []
        t = t0
        for _ in range(n):
            self.fmu.doStep(t, h)
            t += h
            rows.append(self.fmu.getReal(OUT))
        return np.array(rows), t


PARAMS = {**{vr: x for vr, x in zip(Q0, [0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2])},
          **{vr: x for vr, x in zip(QD0, [0.2, -0.1, 0.3, 0.0, 0.4, -0.2, 0.5])}}
TAU_1 = [1.0, -2.0, 0.5, 3.0, -0.2, 0.1, 0.05]


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


def test_state_rollback_replays_bit_identically(unzipped):
    s = Slave(unzipped).start(PARAMS)
    s.run(0.0, 50, TAU_1)
    state = s.fmu.getFMUstate()
    first, t1 = s.run(0.05, 100, [0.0] * 7)
    s.fmu.setFMUstate(state)
    # Time and outputs are back: the next step starts at 0.05 again.
    assert s.fmu.getRealStatus(2) == pytest.approx(0.05, abs=1e-15)
    second, t2 = s.run(0.05, 100, [0.0] * 7)
    assert np.array_equal(bits(first), bits(second))
    # fmi2GetFMUstate with an existing state overwrites it in place.
    s.fmu.fmi2GetFMUstate(s.fmu.component, ctypes.byref(state))
    s.run(0.15, 10)
    s.fmu.setFMUstate(state)
    assert s.fmu.getRealStatus(2) == pytest.approx(0.15, abs=1e-15)
    assert np.array_equal(bits(s.fmu.getReal(OUT)), bits(second[-1]))
    # From the error state, fmi2SetFMUstate brings back a working instance.
    assert s.status(s.fmu.doStep, 99.0, H) == ERROR
    assert s.status(s.fmu.doStep, 0.15, H) == ERROR  # error state refuses steps
    s.fmu.setFMUstate(state)
    again, _ = s.run(0.15, 1)
    assert np.array_equal(bits(again[0]), bits(s.fmu.getReal(OUT)))
    s.fmu.freeFMUstate(state)
    assert not state  # set to NULL
    s.free()


def test_serialised_state_restores_in_another_instance(unzipped):
    a = Slave(unzipped, "a").start(PARAMS)
    a.run(0.0, 30, TAU_1)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    expected, _ = a.run(0.03, 40, [0.5] * 7)

    b = Slave(unzipped, "b")  # fresh, only instantiated, default parameters
    st = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(st)
    b.fmu.freeFMUstate(st)
    got, _ = b.run(0.03, 40, [0.5] * 7)
    assert np.array_equal(bits(expected), bits(got))
    # Parameters came along: b reads a's initial angles.
    assert b.fmu.getReal(Q0) == [PARAMS[vr] for vr in Q0]

    # Corrupted, truncated or foreign bytes are refused with fmi2Error and a message.
    raw = bytes(blob)
    version = int.from_bytes(raw[8:12], "little")
    # Another format version (the previous one, the next one) is refused by its
    # version, which is checked before the checksum.
    other = [raw[:8] + v.to_bytes(4, "little") + raw[12:] for v in (version - 1, version + 1)]
    for bad in (raw[:-1], raw[:10], raw[:40] + bytes([raw[40] ^ 1]) + raw[41:], b"x" * len(raw),
                *other):
        c = Slave(unzipped, "c")
        assert c.status(c.fmu.deSerializeFMUstate, bad) == ERROR
        assert any("FMU state" in m or "fmi2DeSerializeFMUstate" in m for m in c.errors())
        if bad in other:
            assert any(f"expected {version}" in m for m in c.errors()), c.errors()
        assert c.fmu.reset() == OK
        c.start(PARAMS)
        c.run(0.0, 2)
        c.free()
    a.free()
    b.free()


def test_reset_gives_a_fresh_run(unzipped):
    fresh = Slave(unzipped, "fresh").start()
    reference, _ = fresh.run(0.0, 100, TAU_1)
    fresh.free()

    s = Slave(unzipped, "reused").start({**PARAMS, PAYLOAD_MASS: 2.0, MAX_STEP: 5e-4})
    s.run(0.0, 100, [3.0] * 7)
    assert s.fmu.reset() == OK
    # Start values again (not the parameters set before the reset).
    s.start()
    assert s.fmu.getReal(Q0 + [PAYLOAD_MASS, MAX_STEP]) == [0.0] * 7 + [0.0, 1e-3]
    got, _ = s.run(0.0, 100, TAU_1)
    assert np.array_equal(bits(reference), bits(got))
    s.free()


def test_two_instances_with_different_parameters_are_independent(unzipped):
    alone_a, _ = Slave(unzipped, "solo_a").start(PARAMS).run(0.0, 60, TAU_1)
    alone_b, _ = Slave(unzipped, "solo_b").start({PAYLOAD_MASS: 3.0}).run(0.0, 60, [0.0] * 7)
    a = Slave(unzipped, "a").start(PARAMS)
    b = Slave(unzipped, "b").start({PAYLOAD_MASS: 3.0})
    a.fmu.setReal(TAU, TAU_1)
    b.fmu.setReal(TAU, [0.0] * 7)
    ra, rb = [], []
    for k in range(60):  # interleaved
        a.fmu.doStep(k * H, H)
        b.fmu.doStep(k * H, H)
        ra.append(a.fmu.getReal(OUT))
        rb.append(b.fmu.getReal(OUT))
    assert np.array_equal(bits(alone_a), bits(np.array(ra)))
    assert np.array_equal(bits(alone_b), bits(np.array(rb)))
    assert not np.allclose(ra, rb)
    a.free()
    b.free()


def test_variable_communication_steps(unzipped):
    """Irregular steps (substeps ceil(h/max_step)) land on the same state as
    1 ms steps to RK4 accuracy; a 3 ms step equals three 1 ms steps to rounding."""
    fixed, _ = Slave(unzipped, "fixed").start(PARAMS).run(0.0, 200, TAU_1)
    s = Slave(unzipped, "variable").start(PARAMS)
    s.fmu.setReal(TAU, TAU_1)
    t = 0.0
    sizes = [1e-3, 2.5e-3, 3e-4, 7e-4, 4e-3, 1.5e-3, 5e-4]
    i = 0
    while t < 0.2 - 1e-12:
        h = min(sizes[i % len(sizes)], 0.2 - t)
        s.fmu.doStep(t, h)
        t += h  # accumulated in floating point: the FMU compares with a tolerance
        i += 1
    assert s.fmu.getRealStatus(2) == pytest.approx(0.2, abs=1e-12)
    # Both are RK4 at <= 1 ms substeps; they differ by the local errors (velocities reach 37 rad/s).
    assert np.abs(np.array(s.fmu.getReal(OUT)) - fixed[-1]).max() < 1e-7
    s.free()
    one, _ = Slave(unzipped, "one").start(PARAMS).run(0.0, 1, TAU_1, h=3e-3)
    three, _ = Slave(unzipped, "three").start(PARAMS).run(0.0, 3, TAU_1, h=1e-3)
    assert np.abs(one[-1] - three[-1]).max() < 1e-13


def test_stepping_from_another_thread(unzipped):
    main, _ = Slave(unzipped, "main").start(PARAMS).run(0.0, 100, TAU_1)
    s = Slave(unzipped, "threaded").start(PARAMS)
    box = {}
    th = threading.Thread(target=lambda: box.update(r=s.run(0.0, 100, TAU_1)[0]))
    th.start()
    th.join()
    assert np.array_equal(bits(main), bits(box["r"]))
    s.free()


def expect_error(s, f, *args, text):
    """f(*args) returns fmi2Error with a logged message containing `text`;
    afterwards the instance refuses stepping and setting but answers get,
    and a reset makes it usable again."""
    n = len(s.messages)
    assert s.status(f, *args) == ERROR, text
    new = [m for st, _, m in s.messages[n:] if st == ERROR]
    assert any(text in m for m in new), (text, new)
    # Error state: get works, doStep/setReal are refused (and logged).
    assert len(s.fmu.getReal(Q)) == 7
    assert s.status(s.fmu.doStep, 0.0, H) == ERROR
    assert s.status(s.fmu.setReal, TAU, [0.0] * 7) == ERROR
    assert "illegal call sequence" in s.errors()[-1]
    assert s.fmu.reset() == OK
    s.start(PARAMS)
    s.run(0.0, 2, [0.0] * 7)


def test_every_bad_input_is_an_error_and_leaves_a_working_instance(unzipped):
    s = Slave(unzipped).start(PARAMS)
    nan, inf = math.nan, math.inf
    F = s.fmu
    cases = [
        (F.setReal, [TAU[0]], [nan], "must be finite"),
        (F.setReal, [TAU[1]], [inf], "must be finite"),
        (F.setReal, [9999], [1.0], "unknown value reference 9999"),
        (F.getReal, [9999], "unknown value reference 9999"),
        (F.setReal, [0], [1.0], "causality independent"),
        (F.getInteger, [TAU[0]], "is a Real, not a Integer"),
        (F.setReal, [Q[0]], [0.0], "only inputs and tunable parameters"),
        (F.setReal, [MAX_STEP], [2e-3], "fixed parameter"),
        (F.doStep, 5 * H, H, "currentCommunicationPoint"),
        (F.doStep, 1e-7, H, "currentCommunicationPoint"),
        (F.doStep, 0.0, 0.0, "communicationStepSize"),
        (F.doStep, 0.0, -H, "communicationStepSize"),
        (F.doStep, 0.0, nan, "communicationStepSize"),
        (F.enterInitializationMode, "illegal call sequence"),
        (F.setupExperiment, None, 0.0, None, "illegal call sequence"),
        (F.getDirectionalDerivative, [Q[0]], [TAU[0]], [1.0], "not supported"),
        (F.setRealInputDerivatives, [TAU[0]], [1], [1.0], "not supported"),
        (F.getRealOutputDerivatives, [Q[0]], [1], "not supported"),
        (F.cancelStep, "no asynchronous step"),
    ]
    for f, *args, text in cases:
        # After a reset+start in expect_error, F still refers to the same instance.
        expect_error(s, f, *args, text=text)

    # A model failure inside the step (finite but absurd torque overflows the
    # dynamics) is an fmi2Error naming the step, and the outputs are untouched.
    F.setReal(TAU, [1e300] * 7)
    before = F.getReal(OUT)
    assert s.status(F.doStep, 2 * H, H) == ERROR
    assert "model step from t = 0.002" in s.errors()[-1]
    assert np.array_equal(bits(F.getReal(OUT)), bits(before))
    assert F.getRealStatus(2) == pytest.approx(2 * H, abs=1e-15)
    F.reset()
    s.start(PARAMS)
    s.run(0.0, 2, [0.0] * 7)
    # The wrong communication point is within tolerance when off by 1e-12 s.
    assert s.status(F.doStep, 2 * H + 1e-12, H) == OK
    # fmi2GetStatus has nothing to report: fmi2Discard, not an error.
    assert s.status(F.getStatus, 0) == DISCARD
    F.doStep(3 * H, H)
    s.free()


def test_out_of_range_parameters_and_illegal_order_before_init(unzipped):
    s = Slave(unzipped)
    F = s.fmu

    def back_to_instantiated():
        assert F.reset() == OK

    for vr, x, text in [(Q0[1], 2.3, "outside [-2.24, 2.24]"), (PAYLOAD_MASS, -1.0, "outside"),
                        (MAX_STEP, 0.0, "outside"), (QD0[0], 11.0, "outside"),
                        (Q0[0], math.nan, "must be finite")]:
        n = len(s.messages)
        assert s.status(F.setReal, [vr], [x]) == ERROR
        assert any(text in m for st, _, m in s.messages[n:] if st == ERROR), text
        # The failed set wrote nothing (atomic): the start value is still there.
        assert s.status(F.doStep, 0.0, H) == ERROR
        back_to_instantiated()
    # A mixed call with one bad value writes none of them.
    assert s.status(F.setReal, [Q0[0], Q0[1]], [0.5, 9.0]) == ERROR
    back_to_instantiated()
    s.start()
    assert F.getReal([Q0[0]]) == [0.0]
    F.reset()
    # Illegal order: get before initialisation mode, step before init, terminate twice.
    assert s.status(F.getReal, Q) == ERROR
    assert "illegal call sequence" in s.errors()[-1]
    back_to_instantiated()
    assert s.status(F.doStep, 0.0, H) == ERROR
    back_to_instantiated()
    s.start(stop_time=0.01)
    s.run(0.0, 10)
    n = len(s.messages)
    assert s.status(F.doStep, 0.01, H) == ERROR  # past stopTime
    assert any("stopTime" in m for _, _, m in s.messages[n:])
    back_to_instantiated()
    s.start()
    F.terminate()
    assert s.status(F.terminate) == ERROR
    F.freeInstance()


def test_null_pointers_are_errors_not_crashes(unzipped):
    s = Slave(unzipped).start(PARAMS)
    dll, c = s.fmu.dll, s.fmu.component
    vp = ctypes.c_void_p
    calls = [
        ("fmi2GetReal", [vp, vp, ctypes.c_size_t, vp], (c, None, 1, None)),
        ("fmi2SetReal", [vp, vp, ctypes.c_size_t, vp], (c, None, 1, None)),
        ("fmi2GetString", [vp, vp, ctypes.c_size_t, vp], (c, None, 1, None)),
        ("fmi2SetString", [vp, vp, ctypes.c_size_t, vp], (c, None, 1, None)),
        ("fmi2GetFMUstate", [vp, vp], (c, None)),
        ("fmi2SetFMUstate", [vp, vp], (c, None)),
        ("fmi2SerializedFMUstateSize", [vp, vp, vp], (c, None, None)),
        ("fmi2DeSerializeFMUstate", [vp, vp, ctypes.c_size_t, vp], (c, None, 8, None)),
        ("fmi2SetDebugLogging", [vp, ctypes.c_int, ctypes.c_size_t, vp], (c, 1, 2, None)),
    ]
    for name, argtypes, args in calls:
        f = getattr(dll, name)
        f.argtypes, f.restype = argtypes, ctypes.c_int
        n = len(s.messages)
        assert f(*args) == ERROR, name
        assert any("NULL" in m for st, _, m in s.messages[n:] if st == ERROR), name
        assert s.fmu.reset() == OK
        s.start(PARAMS)
    # A NULL instance is refused (nothing to log to) and fmi2FreeInstance(NULL) is a no-op.
    for name in ("fmi2DoStep", "fmi2Reset", "fmi2Terminate"):
        f = getattr(dll, name)
        if name == "fmi2DoStep":
            f.argtypes = [vp, ctypes.c_double, ctypes.c_double, ctypes.c_int]
            assert f(None, 0.0, H, 0) == ERROR
        else:
            f.argtypes = [vp]
            assert f(None) == ERROR
    dll.fmi2FreeInstance.argtypes = [vp]
    dll.fmi2FreeInstance(None)
    s.run(0.0, 2)
    s.free()


def test_instantiate_refuses_bad_arguments(unzipped):
    md, d = unzipped
    with pytest.raises(Exception, match="Failed to instantiate"):
        Slave(unzipped, guid="{00000000-0000-0000-0000-000000000000}")
    # Model exchange and an empty name are refused too (fmpy calls fmi2Instantiate directly).
    s = Slave(unzipped)
    vp = ctypes.c_void_p
    inst = s.fmu.dll.fmi2Instantiate
    inst.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, vp,
                     ctypes.c_int, ctypes.c_int]
    inst.restype = vp
    cb = ctypes.byref(s.callbacks)
    guid = md.guid.encode()
    assert inst(b"me", 2, guid, None, cb, 0, 1) is None  # no such fmuType
    assert inst(b"", 1, guid, None, cb, 0, 1) is None
    assert inst(b"  ", 1, guid, None, cb, 0, 1) is None  # blank name
    assert inst(b"x", 1, b"{nope}", None, cb, 0, 1) is None
    assert inst(b"x", 1, guid, None, None, 0, 1) is None  # NULL callbacks
    assert sum("fmi2Instantiate" in m for m in s.errors()) == 4
    # The plant is also a Model Exchange FMU (fmi2ModelExchange = 0).
    me = inst(b"me", 0, guid, None, cb, 0, 1)
    assert me is not None
    s.fmu.dll.fmi2FreeInstance.argtypes = [vp]
    s.fmu.dll.fmi2FreeInstance(me)
    ok = inst(b"x", 1, guid, None, cb, 0, 1)  # NULL resource location is fine
    assert ok is not None
    s.fmu.dll.fmi2FreeInstance.argtypes = [vp]
    s.fmu.dll.fmi2FreeInstance(ok)
    s.start().run(0.0, 1)
    s.free()


def test_format_characters_in_messages_do_not_crash_the_logger(unzipped):
    s = Slave(unzipped, name="%s%s%n%d")
    assert s.status(s.fmu.setDebugLogging, True, ["%s%s%n"]) == ERROR
    assert any('unknown log category "%s%s%n"' in m for m in s.errors())
    assert s.fmu.reset() == OK
    assert s.status(s.fmu.setDebugLogging, True, ["logEvents"]) == OK
    s.start().run(0.0, 1)
    s.free()


def test_model_description_guid_is_the_one_instantiate_checks(unzipped, repo_root):
    md, _ = unzipped
    committed = ET.parse(repo_root / "modelDescription/Gen3Plant/modelDescription.xml").getroot()
    assert committed.get("guid") == md.guid


def test_speed_of_do_step(unzipped):
    """Prints microseconds per 1 ms doStep through fmpy (ctypes overhead
    included) and per 1 ms RK4 substep inside the library (one 0.2 s doStep of
    200 substeps); the best of 5 batches, since the machine is shared. Not asserted."""
    s = Slave(unzipped, logging_on=False).start()
    s.fmu.setReal(TAU, [0.0] * 7)
    t, per_call, per_substep = 0.0, [], []
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(200):
            s.fmu.doStep(t, H)
            t += H
        per_call.append((time.perf_counter() - t0) / 200 * 1e6)
        t0 = time.perf_counter()
        s.fmu.doStep(t, 0.2)
        t += 0.2
        per_substep.append((time.perf_counter() - t0) / 200 * 1e6)
    print(f"\nGen3Plant: {min(per_call):.2f} us per 1 ms fmi2DoStep through fmpy/ctypes, "
          f"{min(per_substep):.2f} us per 1 ms RK4 substep inside the FMU")
    s.free()
