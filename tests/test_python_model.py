"""The Python package's model, kinematics and dynamics against Pinocchio (pip ``pin``).

Peers, independent of the project's code:
- the Gen3: Kinova's own URDF (``core/tests/data/gen3_7dof.urdf``) loaded by Pinocchio;
  our DH frames sit ``c_shift`` along z of Kinova's joint frames (the reference data's
  ``model.modified_dh.c_shift``);
- random modified-DH arms of 1 to 9 joints: built joint by joint in Pinocchio from the
  same DH table, inertias, base and tool poses and gravity (no URDF in between).
Tolerance 1e-9 (absolute for magnitudes ≤ 1, relative above).
"""

import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import eapf

ROOT = Path(__file__).resolve().parent.parent
KINOVA_URDF = ROOT / "core" / "tests" / "data" / "gen3_7dof.urdf"
REFERENCE = ROOT / "core" / "tests" / "data" / "gen3_reference.json"
TOL = 1e-9


def close(a, b, tol=TOL):
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(1.0, float(np.max(np.abs(b))) if b.size else 1.0)
    assert a.shape == b.shape, (a.shape, b.shape)
    err = float(np.max(np.abs(a - b))) if a.size else 0.0
    assert err <= tol * scale, f"max error {err:.3e} (scale {scale:.3g})"


def rx(a):
    return pin.SE3(pin.utils.rotate("x", a), np.zeros(3))


def tr(x, y, z):
    return pin.SE3(np.eye(3), np.array([x, y, z], float))


def rz(a):
    return pin.SE3(pin.utils.rotate("z", a), np.zeros(3))


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q @ np.diag(np.sign(np.diag(r)))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def random_arm(dof, seed):
    """A random physical arm: DH table, masses, centres of mass, SPD inertias that
    satisfy the triangle inequality, base/tool poses and a tilted gravity."""
    rng = np.random.default_rng(seed)
    dh = np.column_stack([
        rng.uniform(-np.pi, np.pi, dof),
        rng.uniform(-0.3, 0.3, dof),
        rng.uniform(-np.pi, np.pi, dof),
        rng.uniform(-0.4, 0.4, dof),
    ])
    masses = rng.uniform(0.2, 3.0, dof)
    coms = rng.uniform(-0.1, 0.1, (dof, 3))
    inertias = []
    for _ in range(dof):
        r = random_rotation(rng)
        principal = rng.uniform(0.002, 0.02, 3)
        principal[2] = min(principal[2], principal[0] + principal[1] - 1e-4)
        inertias.append(r @ np.diag(principal) @ r.T)
    inertias = np.array(inertias)
    base = np.eye(4)
    base[:3, :3] = random_rotation(rng)
    base[:3, 3] = rng.uniform(-0.2, 0.2, 3)
    tool = np.eye(4)
    tool[:3, :3] = random_rotation(rng)
    tool[:3, 3] = rng.uniform(-0.1, 0.1, 3)
    g = rng.normal(size=3)
    gravity = 9.81 * g / np.linalg.norm(g)
    return dict(dh=dh, masses=masses, coms=coms, inertias=inertias, base=base, tool=tool,
                gravity=gravity, velocity=np.full(dof, 2.0), effort=np.full(dof, 50.0))


def pinocchio_from_dh(arm):
    """Pinocchio model built joint by joint: joint i placed by
    base · Rx(α) Tx(a) Rz(θ) Tz(d) (modified DH; Rz(q) commutes with Tz(d))."""
    model = pin.Model()
    parent = 0
    for i, (alpha, a, theta, d) in enumerate(arm["dh"]):
        placement = rx(alpha) * tr(a, 0, 0) * rz(theta) * tr(0, 0, d)
        if i == 0:
            placement = pin.SE3(arm["base"][:3, :3], arm["base"][:3, 3]) * placement
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, f"j{i}")
        model.appendBodyToJoint(parent, pin.Inertia(arm["masses"][i], arm["coms"][i],
                                                    arm["inertias"][i]), pin.SE3.Identity())
    tool = pin.SE3(arm["tool"][:3, :3], arm["tool"][:3, 3])
    model.addFrame(pin.Frame("ee", parent, 0, tool, pin.FrameType.OP_FRAME))
    model.gravity.linear = np.asarray(arm["gravity"], float)
    return model


def ours_from_dh(arm):
    return eapf.Model.from_dh(arm["dh"], arm["masses"], arm["coms"], arm["inertias"],
                              velocity=arm["velocity"], effort=arm["effort"], base=arm["base"],
                              tool=arm["tool"], gravity=arm["gravity"])


def states(dof, n, seed):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-np.pi, np.pi, (n, dof)), rng.uniform(-2, 2, (n, dof)),
            rng.uniform(-5, 5, (n, dof)), rng.uniform(-10, 10, (n, dof)))


def pin_configuration(pmodel, q):
    """Pinocchio's configuration vector: continuous joints take (cos q, sin q)."""
    out = []
    for joint, x in zip(pmodel.joints[1:], q):
        out.extend([np.cos(x), np.sin(x)] if joint.nq == 2 else [x])
    return np.array(out)


def compare(ours, pmodel, frame_offsets, n_states, seed):
    """Every quantity at n_states random states. frame_offsets[i] maps Pinocchio's
    joint frame i+1 onto our DH frame i."""
    data = pmodel.createData()
    ee_id = pmodel.getFrameId(pmodel.frames[-1].name)
    dof = ours.dof
    Q, QD, QDD, TAU = states(dof, n_states, seed)
    links, ee = ours.forward_kinematics(Q)
    jac = ours.ee_jacobian(Q)
    tau = ours.rnea(Q, QD, QDD)
    mass = ours.mass_matrix(Q)
    cor = ours.coriolis(Q, QD)
    grav = ours.gravity_torque(Q)
    nle = ours.nonlinear_effects(Q, QD)
    fd = ours.forward_dynamics(Q, QD, TAU)
    ke = ours.kinetic_energy(Q, QD)
    pe = ours.potential_energy(Q)
    for k in range(n_states):
        q, qd, qdd, t = pin_configuration(pmodel, Q[k]), QD[k], QDD[k], TAU[k]
        pin.forwardKinematics(pmodel, data, q)
        pin.updateFramePlacements(pmodel, data)
        for i in range(dof):
            close(links[k, i], (data.oMi[i + 1] * frame_offsets[i]).homogeneous)
        close(ee[k], data.oMf[ee_id].homogeneous)
        pj = pin.computeFrameJacobian(pmodel, data, q, ee_id, pin.LOCAL_WORLD_ALIGNED)
        close(jac[k], np.reshape(pj, (6, dof)))  # eigenpy gives (6,) for one joint
        close(tau[k], pin.rnea(pmodel, data, q, qd, qdd))
        m = np.reshape(pin.crba(pmodel, data, q), (dof, dof))
        m = np.triu(m) + np.triu(m, 1).T
        close(mass[k], m)
        g = pin.computeGeneralizedGravity(pmodel, data, q)
        close(grav[k], g)
        close(nle[k], pin.nonLinearEffects(pmodel, data, q, qd))
        close(cor[k], pin.nonLinearEffects(pmodel, data, q, qd) - g)
        close(fd[k], pin.aba(pmodel, data, q, qd, t), 1e-8)
        close(ke[k], pin.computeKineticEnergy(pmodel, data, q, qd))
        close(pe[k], pin.computePotentialEnergy(pmodel, data, q))


def test_gen3_matches_kinovas_urdf_in_pinocchio():
    pmodel = pin.buildModelFromUrdf(str(KINOVA_URDF))
    c_shift = json.loads(REFERENCE.read_text())["model"]["modified_dh"]["c_shift"]
    offsets = [pin.SE3(np.eye(3), np.array([0.0, 0.0, c])) for c in c_shift]
    # The last Pinocchio frame must be Kinova's end effector for the ee checks.
    assert pmodel.frames[-1].name == "end_effector_link"
    compare(eapf.Model.gen3(), pmodel, offsets, 50, 0)


@pytest.mark.parametrize("dof,seed", [(1, 11), (2, 12), (3, 13), (6, 16), (7, 1), (7, 2),
                                      (9, 19)])
def test_random_dh_arms_match_pinocchio(dof, seed):
    arm = random_arm(dof, seed)
    compare(ours_from_dh(arm), pinocchio_from_dh(arm), [pin.SE3.Identity()] * dof, 20, seed)


def test_point_jacobian_is_the_velocity_of_a_link_point():
    m = eapf.Model.gen3()
    rng = np.random.default_rng(3)
    q, qd = rng.uniform(-2, 2, 7), rng.uniform(-1, 1, 7)
    point = np.array([0.05, -0.02, 0.1])
    p, j = m.point_jacobian(q, 4, point)
    links, _ = m.forward_kinematics(q)
    close(p, links[4, :3, :3] @ point + links[4, :3, 3])
    # Finite-difference velocity of the point (central, h = 1e-6).
    h = 1e-6
    lp, _ = m.forward_kinematics(q + h * qd)
    lm, _ = m.forward_kinematics(q - h * qd)
    v = ((lp[4, :3, :3] @ point + lp[4, :3, 3]) - (lm[4, :3, :3] @ point + lm[4, :3, 3])) / (2 * h)
    close(j @ qd, v, 1e-7)
    assert np.all(j[:, 5:] == 0.0)  # joints after the link do not move it


def test_payload_adds_the_point_masss_gravity_torque():
    m = eapf.Model.gen3()
    q = np.array([0.3, -0.7, 0.2, 1.1, -0.4, 0.6, 0.1])
    mass, com = 0.5, np.array([0.0, 0.0, 0.05])
    loaded = m.with_payload(mass, com)
    # Physics identity: the extra gravity torque is -J_pᵀ (m g) at the payload's point.
    _, ee = m.forward_kinematics(q)
    p_world = ee[:3, :3] @ com + ee[:3, 3]
    jac = m.ee_jacobian(q)
    r = p_world - ee[:3, 3]
    jv = jac[:3] - np.cross(r, jac[3:].T).T * -1.0  # v_p = v_ee + ω × r
    jv = jac[:3] + np.cross(jac[3:].T, r).T
    extra = -jv.T @ (mass * m.gravity)
    close(loaded.gravity_torque(q) - m.gravity_torque(q), extra)
    assert loaded.masses[-1] == pytest.approx(m.masses[-1] + mass)


def test_batches_equal_single_calls_and_lists_are_accepted():
    m = eapf.Model.gen3()
    Q, QD, QDD, _ = states(7, 40, 5)  # 40 rows: released-interpreter path
    batch = m.rnea(Q, QD, QDD)
    assert batch.shape == (40, 7) and batch.dtype == np.float64
    for k in (0, 17, 39):
        assert np.array_equal(batch[k], m.rnea(list(Q[k]), tuple(QD[k]), QDD[k]))
    assert np.array_equal(m.mass_matrix(np.zeros(7, dtype=np.int64)), m.mass_matrix(np.zeros(7)))
    assert m.forward_kinematics(Q)[0].shape == (40, 7, 4, 4)
    assert isinstance(m.kinetic_energy(Q[0], QD[0]), float)
    assert m.kinetic_energy(Q, QD).shape == (40,)


def test_models_pickle_exactly():
    import pickle

    for m in (eapf.Model.gen3().with_payload(0.3, [0, 0, 0.1]), ours_from_dh(random_arm(4, 8))):
        back = pickle.loads(pickle.dumps(m))
        q = np.linspace(-1, 1, m.dof)
        assert np.array_equal(back.mass_matrix(q), m.mass_matrix(q))
        assert np.array_equal(back.ee_pose(q), m.ee_pose(q))
        assert np.array_equal(back.lower, m.lower)


def test_model_properties_round_trip_into_from_dh():
    g = eapf.Model.gen3()
    copy = eapf.Model.from_dh(g.dh, g.masses, g.coms, g.inertias, velocity=g.velocity_limits,
                              effort=g.effort_limits, lower=g.lower, upper=g.upper,
                              base=g.base, tool=g.tool, gravity=g.gravity)
    q = np.linspace(-1, 1, 7)
    assert np.array_equal(copy.mass_matrix(q), g.mass_matrix(q))
    assert np.isinf(g.lower[0]) and g.upper[1] == 2.24  # Kinova URDF: joint 2 ±2.24 rad
    assert g.effort_limits.tolist() == [39.0] * 4 + [9.0] * 3  # Kinova URDF effort


def test_bad_input_raises_typed_errors():
    m = eapf.Model.gen3()
    z = np.zeros(7)
    with pytest.raises(eapf.ShapeError, match=r"q: expected shape \(7,\) or \(k, 7\), got \(6,\)"):
        m.rnea(np.zeros(6), z, z)
    with pytest.raises(eapf.ShapeError):
        m.rnea(np.zeros((2, 3, 7)), z, z)
    with pytest.raises(eapf.ShapeError, match="qd has one vector but q has 3 rows"):
        m.rnea(np.zeros((3, 7)), z, np.zeros((3, 7)))
    with pytest.raises(eapf.DTypeError):
        m.mass_matrix("seven")
    with pytest.raises(eapf.DTypeError):
        m.mass_matrix([object()] * 7)
    with pytest.raises(eapf.NonFiniteError):  # NumPy turns None into NaN: refused as such
        m.mass_matrix([None] * 7)
    for bad in (np.nan, np.inf, -np.inf):
        q = z.copy()
        q[3] = bad
        with pytest.raises(eapf.NonFiniteError) as e:
            m.gravity_torque(q)
        assert e.value.kind == "NonFinite" and isinstance(e.value, ValueError)
    with pytest.raises(eapf.NonFiniteError, match="row 2"):
        q = np.zeros((4, 7))
        q[2, 0] = np.nan
        m.forward_dynamics(q, np.zeros((4, 7)), np.zeros((4, 7)))
    with pytest.raises(eapf.NonFiniteError):
        m.forward_dynamics(z, z, np.full(7, np.nan))
    with pytest.raises(eapf.OutOfRangeError):
        m.point_jacobian(z, 7, [0, 0, 0])
    with pytest.raises(OverflowError):
        m.point_jacobian(z, -1, [0, 0, 0])
    with pytest.raises(eapf.NegativeMassError) as e:
        m.with_payload(-0.1)
    # The payload, not a link, is at fault: no link index, the message names it.
    assert e.value.link is None and "payload" in str(e.value)
    with pytest.raises(eapf.NonFiniteError):
        m.with_payload(float("nan"))
    with pytest.raises(eapf.OutOfRangeError):
        m.with_limits(velocity=np.zeros(7))
    with pytest.raises(eapf.OutOfRangeError):
        m.with_tool(np.diag([1.0, 1.0, 2.0, 1.0]))  # not a rotation


def test_bad_models_are_refused():
    arm = random_arm(3, 4)
    bad = dict(arm, masses=np.array([1.0, -1.0, 1.0]))
    with pytest.raises(eapf.NegativeMassError) as e:
        ours_from_dh(bad)
    assert e.value.link == 1 and isinstance(e.value, eapf.ModelError)
    inertias = arm["inertias"].copy()
    inertias[2] = np.diag([0.001, 0.001, 0.01])  # breaks the triangle inequality
    with pytest.raises(eapf.InertiaError) as e:
        ours_from_dh(dict(arm, inertias=inertias))
    assert e.value.link == 2
    with pytest.raises(eapf.ShapeError):
        ours_from_dh(dict(arm, coms=np.zeros((2, 3))))
    with pytest.raises(eapf.OutOfRangeError, match="1 to 9"):
        ours_from_dh(random_arm(10, 1))
    with pytest.raises(eapf.OutOfRangeError):
        ours_from_dh(dict(arm, effort=np.array([1.0, 0.0, 1.0])))
    with pytest.raises(eapf.NonFiniteError):
        ours_from_dh(dict(arm, dh=np.where(np.eye(3, 4) > 0, np.nan, arm["dh"])))
    with pytest.raises(eapf.OutOfRangeError):
        base = np.eye(4)
        base[3, 0] = 1.0
        ours_from_dh(dict(arm, base=base))
