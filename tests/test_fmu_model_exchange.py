"""Gen3Plant as a Model Exchange FMU (FMI 2.0 and FMI 3.0): the importer's
solver integrates q, qd.

Independent truth: Pinocchio's ABA on Kinova's URDF
(core/tests/data/gen3_7dof.urdf), with the plant's friction law
tau_f = -b qd - f_c tanh(qd / v_s) written here, integrated by scipy's DOP853
at rtol 1e-12; and the co-simulation plant at a fine internal step.

- Derivatives: at states the FMU never saw, fmi2GetDerivatives /
  fmi3GetContinuousStateDerivatives equal [qd, ABA(q, qd, tau + tau_f)] to
  1e-9 (our dynamics match Pinocchio's to ~1e-9, core/tests/pinocchio_reference.rs).
- fmpy's CVODE run (BDF, relative tolerance 1e-9, absolute tolerance
  1e-9 x nominal 1) over 0.5 s of a fast fall with friction matches the
  scipy reference and the co-simulation plant (RK4 at 0.1 ms) to 1e-6 rad;
  loosening CVODE's tolerance to 1e-5 makes the error grow (the comparison
  measures the solver, not a tautology).
"""

import ctypes
import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
pin = pytest.importorskip("pinocchio")
from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi3 import FMU3Model  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

import fmi_harness  # noqa: E402  (scripts/fmi_harness.py)
from fmi_harness import DOF, ERROR, OK, names  # noqa: E402

Q0 = np.array([0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2])
QD0 = np.array([0.2, -0.1, 0.3, 0.0, 0.4, -0.2, 0.5])
VISCOUS = np.array([0.5, 0.0, 0.3, 0.0, 0.1, 0.0, 0.05])
COULOMB = np.array([0.0, 0.4, 0.0, 0.2, 0.0, 0.1, 0.0])
V_S = 0.05


@pytest.fixture(scope="module")
def pin_model(repo_root):
    text = (repo_root / "core" / "tests" / "data" / "gen3_7dof.urdf").read_text()
    model = pin.buildModelFromXML(text.replace('type="continuous"', 'type="revolute"'))
    return model, model.createData()


def rhs(model, data, tau):
    def f(_t, x):
        q, v = x[:DOF], x[DOF:]
        friction = -VISCOUS * v - COULOMB * np.tanh(v / V_S)
        return np.concatenate([v, pin.aba(model, data, q, v, tau + friction)])
    return f


def start_values(version):
    sv = {f"q0[{i + 1}]": float(x) for i, x in enumerate(Q0)}
    sv["coulomb_velocity"] = V_S
    if version == 2:
        for p, a in (("qd0", QD0), ("viscous_friction", VISCOUS), ("coulomb_friction", COULOMB)):
            sv.update({f"{p}[{i + 1}]": float(x) for i, x in enumerate(a)})
    else:
        sv.update({"qd0": QD0, "viscous_friction": VISCOUS, "coulomb_friction": COULOMB})
    return sv


def columns(res, version, name):
    if version == 2:
        return np.column_stack([res[n] for n in names(name)])
    return np.array(res[name])


@pytest.mark.parametrize("version", [2, 3])
def test_cvode_matches_pinocchio_aba_and_the_co_simulation_plant(fmu_dir, pin_model, version):
    model, data = pin_model
    fmu = str(fmu_dir / ("Gen3Plant.fmu" if version == 2 else "fmi3/Gen3Plant.fmu"))
    t_end, dt = 0.5, 0.01
    out = names("q") + names("qd") if version == 2 else ["q", "qd"]
    errors, final = {}, {}
    for rtol in (1e-9, 1e-5):
        me = simulate_fmu(fmu, fmi_type="ModelExchange", stop_time=t_end, output_interval=dt,
                          relative_tolerance=rtol, start_values=start_values(version), output=out)
        ref = solve_ivp(rhs(model, data, np.zeros(DOF)), (0.0, t_end), np.concatenate([Q0, QD0]),
                        method="DOP853", rtol=1e-12, atol=1e-12, t_eval=me["time"])
        assert ref.success
        q, qd = columns(me, version, "q"), columns(me, version, "qd")
        errors[rtol] = np.abs(q - ref.y[:DOF].T).max(), np.abs(qd - ref.y[DOF:].T).max()
        final[rtol] = q[-1]
        assert np.abs(q[-1] - Q0).max() > 0.1  # it fell several radians
    sv = start_values(version)
    sv["max_step"] = 1e-4
    cs = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=t_end, output_interval=dt,
                      start_values=sv, output=out)
    cs_err = np.abs(columns(cs, version, "q") - ref.y[:DOF].T).max()
    (eq, ev), (eq_loose, _) = errors[1e-9], errors[1e-5]
    me_vs_cs = np.abs(columns(cs, version, "q")[-1] - final[1e-9]).max()
    print(f"\nFMI {version}.0 ME, 0.5 s fall with friction: CVODE rtol 1e-9: max |q - ABA ref| = {eq:.1e} rad, "
          f"|qd - ref| = {ev:.1e} rad/s; rtol 1e-5: {eq_loose:.1e} rad; CS (RK4 0.1 ms) {cs_err:.1e} rad")
    assert eq < 1e-6 and ev < 1e-5
    assert cs_err < 1e-8
    assert me_vs_cs < 1e-6
    assert eq_loose > 10 * eq


def Model2(fmu_dir, tmp_path, name="me"):
    """The harness's FMI 2.0 model exchange instance of the plant."""
    return fmi_harness.Model2(fmu_dir / "Gen3Plant.fmu", tmp_path / name, name)


def arr(x):
    return (ctypes.c_double * len(x))(*x)


def test_fmi2_derivatives_are_pinocchio_aba_with_friction(fmu_dir, tmp_path, pin_model):
    model, data = pin_model
    s = Model2(fmu_dir, tmp_path)
    F = s.fmu
    F.setReal([s.vr[n] for n in names("viscous_friction")], list(VISCOUS))
    F.setReal([s.vr[n] for n in names("coulomb_friction")], list(COULOMB))
    F.setReal([s.vr["coulomb_velocity"]], [V_S])
    F.setupExperiment(startTime=0.0)
    F.enterInitializationMode()
    F.exitInitializationMode()
    info = F.newDiscreteStates()
    assert not any(info[:5])  # no event iteration, no time events
    F.enterContinuousTimeMode()
    nominals = arr([0.0] * 14)
    F.getNominalsOfContinuousStates(nominals, 14)
    assert list(nominals) == [1.0] * 14
    rng = np.random.default_rng(3)
    worst = 0.0
    for k in range(10):
        q, v, tau = rng.uniform(-2, 2, DOF), rng.uniform(-3, 3, DOF), rng.uniform(-20, 20, DOF)
        F.setTime(0.01 * k)
        F.setReal([s.vr[n] for n in names("tau")], list(tau))
        F.setContinuousStates(arr(np.concatenate([q, v])), 14)
        dx = arr([0.0] * 14)
        F.getDerivatives(dx, 14)
        want = rhs(model, data, tau)(0.0, np.concatenate([q, v]))
        worst = max(worst, np.abs(np.array(dx) - want).max())
        # The outputs follow the state the solver set.
        assert F.getReal([s.vr["q[3]"]]) == [q[2]]
        assert F.getReal([s.vr["der(qd[2])"]]) == [dx[DOF + 1]]
        enter, terminate = F.completedIntegratorStep()
        assert not enter and not terminate
    assert worst < 1e-9, worst
    # FMU states in model exchange: set, change, roll back.
    state = F.getFMUstate()
    before = F.getReal([s.vr[n] for n in names("q")])
    F.setContinuousStates(arr([0.0] * 14), 14)
    F.setFMUstate(state)
    assert F.getReal([s.vr[n] for n in names("q")]) == before
    F.freeFMUstate(state)
    # Rejected inputs: each an error with a message, then reset works.
    do_step = F.dll.fmi2DoStep
    do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    do_step.restype = ctypes.c_int

    def step_in_me():
        if do_step(F.component, 0.0, 1e-3, 1) != OK:
            raise FMICallException("fmi2DoStep", ERROR)

    cases = [
        (F.setContinuousStates, arr([math.nan] * 14), 14, "must be finite"),
        (F.setContinuousStates, arr([0.0] * 13), 13, "nContinuousStates = 13"),
        (F.getDerivatives, arr([0.0] * 15), 15, "nContinuousStates = 15"),
        (F.getEventIndicators, arr([0.0]), 1, "nEventIndicators = 1"),
        (F.setTime, math.inf, "expected finite"),
        (F.setReal, [s.vr["max_step"]], [2e-3], "not a continuous-time input"),
        (step_in_me, "not a co-simulation instance"),
    ]
    for f, *args, text in cases:
        n = len(s.messages)
        assert s.status(f, *args) == ERROR, text
        assert any(text in m for st, _, m in s.messages[n:] if st == ERROR), (text, s.messages[n:])
        assert F.reset() == OK
        F.setupExperiment(startTime=0.0)
        F.enterInitializationMode()
        F.exitInitializationMode()
        F.enterContinuousTimeMode()
    # Setting states outside continuous-time mode is an illegal sequence.
    F.enterEventMode()
    assert s.status(F.setContinuousStates, arr([0.0] * 14), 14) == ERROR
    assert "illegal call sequence" in s.errors()[-1]
    F.reset()
    F.freeInstance()


def test_fmi3_model_exchange_call_by_call(fmu_dir, tmp_path, pin_model):
    model, data = pin_model
    path = str(fmu_dir / "fmi3" / "Gen3Plant.fmu")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU3Model(guid=md.guid, unzipDirectory=extract(path, str(tmp_path / "me3")),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me3")
    messages = []
    fmu.instantiate(loggingOn=True, logMessage=lambda _e, st, _c, m: messages.append((st, m.decode())))
    assert fmu.getNumberOfContinuousStates() == 14
    assert fmu.getNumberOfEventIndicators() == 0
    fmu.setFloat64([vr["viscous_friction"]], list(VISCOUS))
    fmu.setFloat64([vr["coulomb_friction"]], list(COULOMB))
    fmu.setFloat64([vr["coulomb_velocity"]], [V_S])
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    fmu.updateDiscreteStates()
    fmu.enterContinuousTimeMode()
    q, v, tau = Q0, QD0, np.linspace(-5, 5, DOF)
    fmu.setFloat64([vr["tau"]], list(tau))
    fmu.setTime(0.1)
    fmu.setContinuousStates(arr(np.concatenate([q, v])), 14)
    dx = arr([0.0] * 14)
    fmu.getContinuousStateDerivatives(dx, 14)
    want = rhs(model, data, tau)(0.0, np.concatenate([q, v]))
    assert np.abs(np.array(dx) - want).max() < 1e-9
    assert fmu.getFloat64([vr["der(qd)"]], 7) == list(dx)[7:]
    x = arr([0.0] * 14)
    fmu.getContinuousStates(x, 14)
    assert list(x) == list(np.concatenate([q, v]))
    enter, terminate = fmu.completedIntegratorStep()
    assert not enter and not terminate
    fmu.enterEventMode()
    fmu.terminate()
    fmu.freeInstance()
