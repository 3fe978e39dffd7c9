"""Every controller parameter at its declared minimum and maximum initialises
and steps (Gen3Controller and Gen3ClosedLoop, FMI 2.0 and 3.0): the declared
bounds are bounds that work.

One case per parameter and extreme, the other parameters at their start
values: an array is set to its minimum (maximum) in every element at once
(per-joint bounds: each joint's own), a Boolean to false (true). Each case
must pass fmiXExitInitializationMode with OK, or with Warning when the plan
fails (a goal out of reach, no attraction): then the status output says
stalled (3) or error (4), the warning says why, and the controller holds
(the documented degraded mode). Then 20 steps of 1 ms must succeed with
finite outputs. The plant's own parameters (in the closed loop) are the
plant's tests' concern and keep their start values here.
"""

import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402

from fmi_harness import Slave, Slave3  # noqa: E402  (scripts/fmi_harness.py)

OK, WARNING = 0, 1
PLANT = {"q0", "qd0", "payload_mass", "payload_com", "payload_inertia", "viscous_friction",
         "coulomb_friction", "coulomb_velocity", "max_step"}
# Elements whose valid values are coupled: an inertia is a rigid body's only when positive
# definite with principal moments obeying the triangle inequality, so its elements at their
# separate extremes are no inertia at all (refused with the reason, fmu/tests/payload_integral.rs).
# Valid inertias at the extremes are cased in test_payload_inertia_at_valid_extremes.
COUPLED = {"model_payload_inertia"}


def cases(md):
    """(parameter, extreme, {name: value}) for every non-plant parameter."""
    groups = {}
    for v in md.modelVariables:
        if v.causality == "parameter":
            groups.setdefault(v.name.split("[")[0], []).append(v)
    out = []
    for base, vs in groups.items():
        if base in PLANT or base in COUPLED:
            continue
        for which in ("min", "max"):
            values = {}
            for v in vs:
                if v.type == "Boolean":
                    values[v.name] = which == "max"
                else:
                    x = getattr(v, which)
                    assert x is not None, f"{v.name} declares no {which}"
                    x = int(x) if v.type in ("Integer", "Int32") else float(x)
                    # An FMI 3.0 array: the extreme in every element.
                    n = math.prod(int(d.start) for d in v.dimensions) if v.dimensions else 0
                    values[v.name] = [x] * n if n else x
            out.append((base, which, values))
    return out


def check_case(s, status, exit_status, warnings, label):
    assert exit_status in (OK, WARNING), label
    st = status()
    if exit_status == WARNING:
        assert st in (3, 4), (label, st)
        assert any("holding" in w for w in warnings()), (label, warnings())
    else:
        assert st in (0, 1, 2, 3, 4), (label, st)


@pytest.mark.parametrize("model", ["Gen3Controller", "Gen3ClosedLoop"])
def test_fmi2_every_parameter_at_its_declared_extremes(fmu_dir, tmp_path, model):
    path = fmu_dir / f"{model}.fmu"
    md = read_model_description(str(path))
    outs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    n = 0
    for base, which, values in cases(md):
        label = f"{model} {base} at its {which}"
        s = Slave(path, tmp_path / f"{base}-{which}", "bounds")
        try:
            s.set(values)
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()
            exit_status = s.fmu.fmi2ExitInitializationMode(s.fmu.component)
            check_case(s, lambda: s.fmu.getInteger([s.vr["status"]])[0], exit_status,
                       lambda: [m for st, _, m in s.messages if st == WARNING], label)
            for k in range(20):
                s.fmu.doStep(k * 1e-3, 1e-3)
            assert np.isfinite(s.fmu.getReal(s.refs(outs))).all(), label
        except FMICallException as e:
            errors = [m for st, _, m in s.messages if st >= 3]
            pytest.fail(f"{label}: {e}: {errors}")
        finally:
            s.fmu.freeInstance()
        n += 1
    assert n >= 60


@pytest.mark.parametrize("model", ["Gen3Controller", "Gen3ClosedLoop"])
def test_fmi3_every_parameter_at_its_declared_extremes(fmu_dir, tmp_path, model):
    path = fmu_dir / "fmi3" / f"{model}.fmu"
    md = read_model_description(str(path))
    outs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Float64"]
    for base, which, values in cases(md):
        label = f"{model} (FMI 3.0) {base} at its {which}"
        s = Slave3(path, tmp_path / f"{base}-{which}", "bounds")
        try:
            s.set(values)
            s.fmu.enterInitializationMode(startTime=0.0)
            exit_status = s.fmu.fmi3ExitInitializationMode(s.fmu.component)
            check_case(s, lambda: s.get_int("status"), exit_status,
                       lambda: [m for st, _, m in s.messages if st == WARNING], label)
            for k in range(20):
                s.fmu.doStep(k * 1e-3, 1e-3)
            assert np.isfinite(s.get(outs)).all(), label
        except FMICallException as e:
            pytest.fail(f"{label}: {e}: {s.errors()}")
        finally:
            s.fmu.freeInstance()


@pytest.mark.parametrize("inertia", [
    [10.0, 10.0, 10.0, 0.0, 0.0, 0.0],       # largest moments, principal axes = end-effector axes
    [10.0, 10.0, 10.0, -2.0, -2.0, -2.0],    # negative products (a body rotated in the frame)
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],          # point mass
])
def test_payload_inertia_at_valid_extremes(fmu_dir, tmp_path, inertia):
    """The controller's payload at the largest declared mass with inertias at the declared
    extremes that are a rigid body's: initialises and steps with finite outputs."""
    path = fmu_dir / "Gen3Controller.fmu"
    md = read_model_description(str(path))
    outs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    values = {"model_payload_mass": 20.0}
    values.update({f"model_payload_inertia[{i + 1}]": x for i, x in enumerate(inertia)})
    s = Slave(path, tmp_path / "inertia", "bounds")
    try:
        s.set(values)
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        exit_status = s.fmu.fmi2ExitInitializationMode(s.fmu.component)
        check_case(s, lambda: s.fmu.getInteger([s.vr["status"]])[0], exit_status,
                   lambda: [m for st, _, m in s.messages if st == WARNING], str(inertia))
        for k in range(20):
            s.fmu.doStep(k * 1e-3, 1e-3)
        assert np.isfinite(s.fmu.getReal(s.refs(outs))).all()
    finally:
        s.fmu.freeInstance()
