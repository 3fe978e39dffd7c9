"""Gen3Plant (FMI 2.0 co-simulation) at every declared parameter extreme, against an
independent integration: Pinocchio's ABA on Kinova's URDF (core/tests/data/gen3_7dof.urdf)
with the plant's friction law tau_f = -b qd - f_c tanh(qd / v_s) and payload (a point mass
added to link 7 at the end-effector frame's offset) written here, integrated by scipy's
Radau (implicit, order 5) at rtol = atol = 1e-12 with the exact Jacobian from Pinocchio's
ABA derivatives.

Scenario: 0.5 s from q0 = (0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2) rad with
qd0 = (0.2, -0.1, 0.3, 0, 0.4, -0.2, 0.5) rad/s under the torque that holds q0 against
gravity (tau = G(q0), so the arm drifts: nothing cancels), fmpy's default 10 ms
communication steps, the FMU's defaults otherwise (integrator 0, tolerance 1e-6,
max_step 1 ms).

Tolerance: |q - ref| <= 1e-5 (1 + |q|) rad and |qd - ref| <= 2e-4 (1 + |qd|) rad/s: the
default local tolerance 1e-6 per substep accumulated over 0.5 s. Measured (relative): at most
5.5e-6 rad and 1.0e-4 rad/s, in the fastest case (q̇0 = +10 rad/s, frictionless), 3.1e-6 rad
elsewhere (max_step 0.1 s), the friction cases below 1e-6 rad (core/examples/plant_accuracy.rs
prints the figures against a fine-step run; docs/e-apf.md, "Plant"). The 20 kg payload 1.7 m
out is compared over 0.1 s (1e-7 rad): afterwards the unbalanced arm whips round at thousands
of rad/s, a chaotic motion that no two integrations share (and Radau needs minutes). Before this
integrator (fixed RK4 at 1 ms) the same cases were 1e-1..40 rad off or failed (issue 10).
The closed loop with 0.2 N.m Coulomb friction on every joint gives the same result at the
default step and at a 4x finer one (Gen3ClosedLoop).
"""

import sys

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
pin = pytest.importorskip("pinocchio")
from fmpy import simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

DOF = 7
Q0 = np.array([0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2])
QD0 = np.array([0.2, -0.1, 0.3, 0.0, 0.4, -0.2, 0.5])
T_END = 0.5
Q_TOL, QD_TOL = 1e-5, 2e-4


def names(prefix, n=DOF):
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


def vector(sv, prefix, default, n=DOF):
    return np.array([sv.get(f"{prefix}[{i}]", default) for i in range(1, n + 1)], dtype=float)


@pytest.fixture(scope="module")
def urdf_model(repo_root):
    text = (repo_root / "core" / "tests" / "data" / "gen3_7dof.urdf").read_text()
    model = pin.buildModelFromXML(text.replace('type="continuous"', 'type="revolute"'))
    assert model.nq == DOF
    return model


def with_payload(model, mass, com):
    """A copy of `model` with a point mass at `com` (end-effector frame) on link 7."""
    m = model.copy()
    if mass > 0:
        frame = m.frames[m.getFrameId("end_effector_link")]
        point = frame.placement.act(np.asarray(com, dtype=float))
        m.inertias[frame.parentJoint] = m.inertias[frame.parentJoint] + pin.Inertia(
            mass, point, np.zeros((3, 3)))
    return m


def reference(model, sv, tau, t_eval):
    """q(t), qd(t) of Pinocchio's ABA + the friction law, scipy Radau at 1e-12."""
    b = vector(sv, "viscous_friction", 0.0)
    c = vector(sv, "coulomb_friction", 0.0)
    vs = sv.get("coulomb_velocity", 0.01)
    m = with_payload(model, sv.get("payload_mass", 0.0), vector(sv, "payload_com", 0.0, 3))
    d = m.createData()

    def friction(v):
        return -b * v - c * np.tanh(v / vs)

    def damping(v):
        x = np.abs(v / vs)
        e = np.exp(-2.0 * x)
        return b + c / vs * 4.0 * e / (1.0 + e) ** 2

    def f(_t, x):
        q, v = x[:DOF], x[DOF:]
        return np.concatenate([v, pin.aba(m, d, q, v, tau + friction(v))])

    def jac(_t, x):
        q, v = x[:DOF], x[DOF:]
        dq, dv, minv = pin.computeABADerivatives(m, d, q, v, tau + friction(v))
        J = np.zeros((2 * DOF, 2 * DOF))
        J[:DOF, DOF:] = np.eye(DOF)
        J[DOF:, :DOF] = dq
        J[DOF:, DOF:] = dv - minv @ np.diag(damping(v))
        return J

    x0 = np.concatenate([vector(sv, "q0", 0.0), vector(sv, "qd0", 0.0)])
    sol = solve_ivp(f, (0.0, t_eval[-1]), x0, method="Radau", jac=jac, rtol=1e-12, atol=1e-12,
                    t_eval=t_eval)
    assert sol.success, sol.message
    return sol.y[:DOF].T, sol.y[DOF:].T


def simulate(plant_fmu, model, sv, stop=T_END):
    q0 = vector(sv, "q0", 0.0)
    m = with_payload(model, sv.get("payload_mass", 0.0), vector(sv, "payload_com", 0.0, 3))
    tau = pin.computeGeneralizedGravity(m, m.createData(), q0)
    inputs = np.zeros(2, dtype=[("time", np.float64)] + [(n, np.float64) for n in names("tau")])
    inputs["time"] = [0.0, 10.0]
    for i, n in enumerate(names("tau")):
        inputs[n] = tau[i]
    res = simulate_fmu(str(plant_fmu), stop_time=stop, output_interval=0.01, input=inputs,
                       start_values=sv, output=names("q") + names("qd"))
    q = np.column_stack([res[n] for n in names("q")])
    qd = np.column_stack([res[n] for n in names("qd")])
    return res["time"], q, qd, tau


def base(**extra):
    sv = {f"q0[{i + 1}]": float(x) for i, x in enumerate(Q0)}
    sv.update({f"qd0[{i + 1}]": float(x) for i, x in enumerate(QD0)})
    sv.update(extra)
    return sv


def declared_bounds(repo_root, name):
    """(min, max) of a variable in the committed Gen3Plant modelDescription.xml."""
    md = fmpy.read_model_description(str(repo_root / "modelDescription" / "Gen3Plant" / "modelDescription.xml"))
    v = next(v for v in md.modelVariables if v.name == name)
    return float(v.min), float(v.max)


CASES = {"frictionless": base()}
for j in range(1, DOF + 1):
    CASES[f"joint {j} viscous 100"] = base(**{f"viscous_friction[{j}]": 100.0})
    for vs in (1e-6, 0.01, 10.0):
        CASES[f"joint {j} Coulomb 50, v_s {vs:g}"] = base(
            **{f"coulomb_friction[{j}]": 50.0, "coulomb_velocity": vs})
CASES["every joint at the friction maxima"] = base(
    **{**{f"viscous_friction[{j}]": 100.0 for j in range(1, 8)},
       **{f"coulomb_friction[{j}]": 50.0 for j in range(1, 8)}})
CASES["payload 20 kg at (1, -1, 1) m"] = base(
    payload_mass=20.0, **{"payload_com[1]": 1.0, "payload_com[2]": -1.0, "payload_com[3]": 1.0})
CASES["qd0 +10 rad/s"] = base(**{f"qd0[{j}]": 10.0 for j in range(1, 8)})
CASES["qd0 -10 rad/s, friction maxima"] = base(
    **{**{f"qd0[{j}]": -10.0 for j in range(1, 8)},
       **{f"viscous_friction[{j}]": 100.0 for j in range(1, 8)},
       **{f"coulomb_friction[{j}]": 50.0 for j in range(1, 8)}})
CASES["q0 at the upper bounds"] = base(q0_bound=1)
CASES["q0 at the lower bounds"] = base(q0_bound=0)
CASES["max_step 0.1 s"] = base(max_step=0.1)
CASES["max_step 1e-6 s"] = base(max_step=1e-6)
CASES["tolerance 1e-12"] = base(tolerance=1e-12)


@pytest.mark.parametrize("case", list(CASES))
def test_plant_matches_pinocchio_and_radau(fmu_dir, repo_root, urdf_model, case):
    sv = dict(CASES[case])
    bound = sv.pop("q0_bound", None)
    if bound is not None:  # every q0[i] at its declared min (0) or max (1)
        sv.update({f"q0[{i}]": declared_bounds(repo_root, f"q0[{i}]")[bound] for i in range(1, DOF + 1)})
    # 5e4 substeps at 1 us; the payload case turns chaotic after ~0.1 s (see the docstring).
    stop = {"max_step 1e-6 s": 0.05, "payload 20 kg at (1, -1, 1) m": 0.1}.get(case, T_END)
    t, q, qd, tau = simulate(fmu_dir / "Gen3Plant.fmu", urdf_model, sv, stop)
    rq, rqd = reference(urdf_model, sv, tau, t)
    eq = np.max(np.abs(q - rq) / (1.0 + np.abs(rq)))
    ev = np.max(np.abs(qd - rqd) / (1.0 + np.abs(rqd)))
    print(f"\n{case}: relative |q - ref| {eq:.1e}, |qd - ref| {ev:.1e}")
    assert np.all(np.isfinite(q)) and np.all(np.isfinite(qd))
    assert eq <= Q_TOL and ev <= QD_TOL, (eq, ev)
    # Not vacuous: the arm moved, or the case changed the motion (friction that holds the
    # arm still, a payload) compared with the frictionless arm from the same start.
    moved = np.max(np.abs(q[-1] - q[0]))
    if not any("friction" in k or "payload" in k for k in sv):
        assert moved > 1e-3
    else:
        _, qf, _, _ = simulate(fmu_dir / "Gen3Plant.fmu", urdf_model,
                               {k: v for k, v in sv.items() if "friction" not in k and "payload" not in k
                                and k != "coulomb_velocity"}, stop)
        assert np.max(np.abs(q[-1] - qf[-1])) > 1e-3


def test_the_loosest_tolerance_runs_and_is_as_loose_as_declared(fmu_dir, urdf_model):
    sv = base(tolerance=1e-2, **{"coulomb_friction[7]": 50.0})
    t, q, qd, tau = simulate(fmu_dir / "Gen3Plant.fmu", urdf_model, sv)
    rq, _ = reference(urdf_model, sv, tau, t)
    err = np.max(np.abs(q - rq))
    assert 1e-7 < err < 0.05, err


def test_fixed_step_rk4_refuses_stiff_friction_and_equals_the_default_without_it(fmu_dir, urdf_model):
    fmu = fmu_dir / "Gen3Plant.fmu"
    with pytest.raises(FMICallException):
        simulate(fmu, urdf_model, base(integrator=1, **{"viscous_friction[5]": 100.0}), stop=0.02)
    # Frictionless, no substep rejected: the error-controlled run is RK4 bit for bit.
    _, q1, qd1, _ = simulate(fmu, urdf_model, base(integrator=1))
    _, q0, qd0, _ = simulate(fmu, urdf_model, base())
    assert np.array_equal(q0, q1) and np.array_equal(qd0, qd1)


def test_closed_loop_with_coulomb_friction_is_step_independent(fmu_dir, tmp_path):
    """The paper's E-APF run through Gen3ClosedLoop with 0.2 N.m Coulomb friction on every
    joint (issue 10: 0.217 rad from the goal at the default step, 0.590 rad refined)."""
    sys.path.insert(0, str(fmu_dir.parent.parent / "scripts"))
    import run_paper_scenario as rps

    def final(max_step, work):
        s = rps.Slave(fmu_dir / "Gen3ClosedLoop.fmu", work, "closed_loop")
        try:
            s.set({**rps.RUNS["eapf"]["params"], "max_step": max_step,
                   **{f"coulomb_friction[{j}]": 0.2 for j in range(1, 8)}})
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()
            s.fmu.exitInitializationMode()
            h = 1e-3
            for k in range(4000):
                s.fmu.doStep(k * h, h)
            refs = s.refs(names("q") + ["goal_error"])
            return np.array(s.fmu.getReal(refs))
        finally:
            s.free()

    default = final(1e-3, tmp_path / "a")
    refined = final(2.5e-4, tmp_path / "b")
    print(f"\nclosed loop, Coulomb 0.2 N.m: goal error {default[-1]:.4f} rad (max_step 1 ms), "
          f"{refined[-1]:.4f} rad (0.25 ms); |dq| {np.max(np.abs(default - refined)):.1e}")
    assert np.max(np.abs(default - refined)) < 1e-5


@pytest.mark.parametrize("fmi3", [False, True], ids=["fmi2", "fmi3"])
@pytest.mark.parametrize("model", ["Gen3Plant", "Gen3ClosedLoop"])
def test_one_do_step_is_capped_and_refused_with_a_message(fmu_dir, tmp_path, model, fmi3):
    """Issue 10: a 1000 s doStep at the finest declared max_step (1 us) is 1e9 substeps
    (hours). The cap MAX_SUBSTEPS_PER_STEP = 1e6 (core/src/plant.rs) refuses it before any
    work: an error status with a message naming the cap, outputs untouched; a step just
    within the cap at the default max_step is counted, not run (it takes seconds)."""
    sys.path.insert(0, str(fmu_dir.parent.parent / "scripts"))
    import fmi_harness
    from fmi_harness import ERROR, OK

    path = (fmu_dir / "fmi3" if fmi3 else fmu_dir) / f"{model}.fmu"
    cls = fmi_harness.Slave3 if fmi3 else fmi_harness.Slave
    s = cls(path, tmp_path, "capped")
    try:
        s.start({"max_step": 1e-6})
        q = ["q"] if fmi3 else names("q")
        q_before = s.get(q)
        assert s.status(s.fmu.doStep, 0.0, 1000.0) == ERROR
        assert any("cap" in m and "substeps" in m for m in s.errors()), s.errors()
        assert np.array_equal(s.get(q), q_before)
    finally:
        s.fmu.freeInstance()  # in the error state terminate is refused
    # A short step at the same max_step runs (1e3 substeps).
    s = cls(path, tmp_path, "short")
    try:
        s.start({"max_step": 1e-6})
        assert s.status(s.fmu.doStep, 0.0, 1e-3) == OK
    finally:
        s.free()
