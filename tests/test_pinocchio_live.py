"""Live comparison of the core's kinematics and dynamics with Pinocchio (pip ``pin``).

The project writes a URDF from its own model constants (``eapf_core::urdf::write_urdf``,
through the example ``core/examples/write_urdf.rs``) and prints its own results at the
states this test draws; Pinocchio loads that URDF and computes the same quantities.
Models: the Gen3, and random serial modified-DH arms (random DH tables, masses, centres of
mass, inertias, base/tool poses and gravity direction) with 7 and other numbers of joints.
Separately, the project's Gen3 URDF is compared with Kinova's own description
(``core/tests/data/gen3_7dof.urdf``) inside Pinocchio, which shows our constants are
Kinova's.

Tolerance: 1e-9, absolute for quantities of magnitude ≤ 1 and relative to the quantity's
largest magnitude above that.
"""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

ROOT = Path(__file__).resolve().parent.parent
KINOVA_URDF = ROOT / "core" / "tests" / "data" / "gen3_7dof.urdf"
TOL = 1e-9
N_STATES = 100
CARGO = ["cargo", "run", "--release", "-q", "-p", "eapf-core", "--example", "write_urdf", "--"]

# (model, seed, dof): the Gen3 and random DH arms, 7 joints and other counts.
MODELS = [("gen3", 0, 7)] + [("random", s, 7) for s in (1, 2, 3)] + [
    ("random", 11, 1),
    ("random", 12, 2),
    ("random", 13, 3),
    ("random", 16, 6),
    ("random", 19, 9),
]


@pytest.fixture(scope="session")
def built_example():
    """Builds the example once per test session."""
    subprocess.run(
        ["cargo", "build", "--release", "-q", "-p", "eapf-core", "--example", "write_urdf"],
        cwd=ROOT,
        check=True,
    )
    return True


def random_states(dof, n, seed):
    rng = np.random.default_rng(seed)
    return [
        {
            "q": rng.uniform(-np.pi, np.pi, dof).tolist(),
            "qd": rng.uniform(-2.0, 2.0, dof).tolist(),
            "qdd": rng.uniform(-5.0, 5.0, dof).tolist(),
            "tau": rng.uniform(-10.0, 10.0, dof).tolist(),
        }
        for _ in range(n)
    ]


def run_ours(tmp_path, model, seed, dof, states):
    urdf = tmp_path / f"{model}_{seed}_{dof}.urdf"
    states_file = tmp_path / f"states_{model}_{seed}_{dof}.json"
    states_file.write_text(json.dumps({"states": states}))
    args = ["--model", model, "--seed", str(seed), "--dof", str(dof), "--urdf", str(urdf)]
    out = subprocess.run(
        CARGO + args + ["--states", str(states_file)],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    )
    return urdf, json.loads(out.stdout)


def pin_q(model, q):
    """Pinocchio's configuration for joint angles q: continuous joints (RUBZ) take (cos, sin)."""
    out = []
    for j, qi in zip(model.joints[1:], q):
        if j.nq == 2:
            out += [np.cos(qi), np.sin(qi)]
        else:
            assert j.nq == 1
            out.append(qi)
    return np.array(out)


def pin_values(model, data, q, qd, qdd, tau, link_frames, ee_frame):
    qp = pin_q(model, q)
    v, a, t = np.array(qd), np.array(qdd), np.array(tau)
    pin.forwardKinematics(model, data, qp)
    pin.updateFramePlacements(model, data)
    ee = data.oMf[model.getFrameId(ee_frame)].homogeneous.copy()
    links = [data.oMf[model.getFrameId(f)].homogeneous.copy() for f in link_frames]
    jac = pin.computeFrameJacobian(
        model, data, qp, model.getFrameId(ee_frame), pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    ).reshape(6, model.nv)  # eigenpy returns a 6×1 matrix as a vector
    m = pin.crba(model, data, qp).reshape(model.nv, model.nv)
    m = np.triu(m) + np.triu(m, 1).T
    g = pin.computeGeneralizedGravity(model, data, qp).copy()
    nle = pin.nonLinearEffects(model, data, qp, v).copy()
    rnea = pin.rnea(model, data, qp, v, a).copy()
    aba = pin.aba(model, data, qp, v, t).copy()
    ke = pin.computeKineticEnergy(model, data, qp, v)
    pe = pin.computePotentialEnergy(model, data, qp)
    return {
        "T_ee": ee,
        "T_links": links,
        "J_ee": jac,
        "M": m,
        "G": g,
        "nle": nle,
        "coriolis": nle - g,
        "rnea": rnea,
        "aba": aba,
        "kinetic_energy": ke,
        "potential_energy": pe,
    }


def assert_close(ours, ref, what):
    ours, ref = np.asarray(ours, dtype=float), np.asarray(ref, dtype=float)
    assert ours.shape == ref.shape, f"{what}: shape {ours.shape} vs {ref.shape}"
    scale = max(1.0, float(np.max(np.abs(ref))))
    err = float(np.max(np.abs(ours - ref)))
    assert err <= TOL * scale, f"{what}: error {err:.3e} (scale {scale:.3e})\nours {ours}\nref {ref}"


def load_pin(urdf, gravity):
    model = pin.buildModelFromUrdf(str(urdf))
    model.gravity.linear = np.array(gravity)
    return model, model.createData()


@pytest.mark.parametrize("model_name,seed,dof", MODELS)
def test_matches_pinocchio_on_random_states(built_example, tmp_path, model_name, seed, dof):
    states = random_states(dof, N_STATES, seed=1000 + 17 * seed + dof)
    urdf, ours = run_ours(tmp_path, model_name, seed, dof, states)
    assert ours["dof"] == dof
    assert len(ours["results"]) == N_STATES
    model, data = load_pin(urdf, ours["gravity"])
    assert model.nv == dof
    link_frames = [f"link_{k}" for k in range(1, dof + 1)]
    worst = {}
    for s, r in zip(states, ours["results"]):
        p = pin_values(model, data, s["q"], s["qd"], s["qdd"], s["tau"], link_frames, "end_effector_link")
        for key in p:
            assert_close(r[key], p[key], f"{model_name} seed {seed} dof {dof} {key} at q={s['q']}")
            worst[key] = max(worst.get(key, 0.0), float(np.max(np.abs(np.subtract(r[key], p[key])))))
    # The states are not degenerate: gravity, velocity and acceleration all act.
    assert max(abs(x) for r in ours["results"] for x in r["G"]) > 1e-3
    assert max(r["kinetic_energy"] for r in ours["results"]) > 1e-3
    print(f"{model_name} seed {seed} dof {dof}: worst abs errors", {k: f"{v:.1e}" for k, v in worst.items()})


def box_payload(rng):
    """A random solid box (so physical): mass, centre (m, end-effector frame) and its
    inertia about the centre in a random orientation (end-effector axes)."""
    mass = rng.uniform(0.1, 3.0)
    x, y, z = rng.uniform(0.02, 0.2, 3)
    principal = np.diag([mass / 12 * (y * y + z * z), mass / 12 * (x * x + z * z), mass / 12 * (x * x + y * y)])
    rot = pin.Quaternion(*rng.normal(size=4)).normalized().toRotationMatrix()
    inertia = rot @ principal @ rot.T
    inertia = 0.5 * (inertia + inertia.T)
    return mass, rng.uniform(-0.1, 0.1, 3), inertia


@pytest.mark.parametrize("model_name,seed,dof", [("gen3", 0, 7), ("random", 2, 7), ("random", 13, 3)])
def test_payload_matches_pinocchio_appended_body(built_example, tmp_path, model_name, seed, dof):
    """``ArmModel::with_payload`` merges the payload into the last link; Pinocchio instead
    carries it as a body of its own appended to the last joint at the end-effector frame
    (``appendBodyToJoint``). Every dynamic quantity agrees."""
    rng = np.random.default_rng(500 + seed)
    mass, com, inertia = box_payload(rng)
    i = inertia
    spec = [mass, *com, i[0, 0], i[0, 1], i[0, 2], i[1, 1], i[1, 2], i[2, 2]]
    states = random_states(dof, 30, seed=77 + seed)
    urdf = tmp_path / f"payload_{model_name}_{seed}.urdf"
    states_file = tmp_path / "payload_states.json"
    states_file.write_text(json.dumps({"states": states}))
    args = ["--model", model_name, "--seed", str(seed), "--dof", str(dof), "--urdf", str(urdf),
            "--states", str(states_file), "--payload", ",".join(repr(float(x)) for x in spec)]
    out = subprocess.run(CARGO + args, cwd=ROOT, check=True, capture_output=True, text=True)
    ours = json.loads(out.stdout)
    model, _ = load_pin(urdf, ours["gravity"])
    ee = model.frames[model.getFrameId("end_effector_link")]
    model.appendBodyToJoint(ee.parentJoint, pin.Inertia(mass, np.array(com), np.array(inertia)), ee.placement)
    data = model.createData()
    bare, bare_data = load_pin(urdf, ours["gravity"])
    link_frames = [f"link_{k}" for k in range(1, dof + 1)]
    for s, r in zip(states, ours["results"]):
        p = pin_values(model, data, s["q"], s["qd"], s["qdd"], s["tau"], link_frames, "end_effector_link")
        for key in ("M", "G", "nle", "coriolis", "rnea", "aba", "kinetic_energy", "potential_energy", "T_ee"):
            assert_close(r[key], p[key], f"{model_name} seed {seed} with payload: {key} at q={s['q']}")
        # The payload matters at these states (the test can fail).
        b = pin_values(bare, bare_data, s["q"], s["qd"], s["qdd"], s["tau"], link_frames, "end_effector_link")
        assert np.max(np.abs(b["rnea"] - p["rnea"])) > 1e-3


def test_project_gen3_urdf_is_kinovas(built_example, tmp_path):
    """Our Gen3 constants, written as URDF, give Kinova's URDF's kinematics and dynamics."""
    urdf, ours = run_ours(tmp_path, "gen3", 0, 7, [])
    m_ours, d_ours = load_pin(urdf, [0.0, 0.0, -9.81])
    m_kin, d_kin = load_pin(KINOVA_URDF, [0.0, 0.0, -9.81])
    kinova_links = [
        "shoulder_link",
        "half_arm_1_link",
        "half_arm_2_link",
        "forearm_link",
        "spherical_wrist_1_link",
        "spherical_wrist_2_link",
        "bracelet_link",
    ]
    ours_links = [f"link_{k}" for k in range(1, 8)]
    for s in random_states(7, N_STATES, seed=4242):
        a = pin_values(m_ours, d_ours, s["q"], s["qd"], s["qdd"], s["tau"], ours_links, "end_effector_link")
        b = pin_values(m_kin, d_kin, s["q"], s["qd"], s["qdd"], s["tau"], kinova_links, "end_effector_link")
        for key in ("T_ee", "J_ee", "M", "G", "nle", "rnea", "aba", "kinetic_energy", "potential_energy"):
            assert_close(a[key], b[key], f"Gen3 vs Kinova URDF: {key} at q={s['q']}")
        # Our DH frame i has the axes of Kinova's link frame i and its origin on the same
        # joint axis (shifted along z only, gen3.rs): same rotation, offset parallel to z.
        for i, (ta, tb) in enumerate(zip(a["T_links"], b["T_links"])):
            assert_close(ta[:3, :3], tb[:3, :3], f"link {i + 1} rotation")
            offset = ta[:3, 3] - tb[:3, 3]
            assert_close(np.cross(tb[:3, 2], offset), np.zeros(3), f"link {i + 1} origin off the joint axis")


def test_writer_output_is_full_precision(built_example, tmp_path):
    """Reading the written URDF back gives our constants bit for bit (no rounding in the writer)."""
    urdf, _ = run_ours(tmp_path, "random", 5, 7, [])
    model = pin.buildModelFromUrdf(str(urdf))
    # Round trip of a randomly drawn mass (not a short decimal): exact equality.
    masses = [model.inertias[i].mass for i in range(1, model.njoints)]
    text = urdf.read_text()
    written = [float(x.split('"')[1]) for x in text.split("<mass value=")[1:]]
    assert written == masses
    assert all(len(repr(m)) > 10 for m in masses), "random masses should need full precision"


if __name__ == "__main__":
    raise SystemExit(pytest.main([__file__, "-v", "-s"]))
