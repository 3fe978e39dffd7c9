"""Kinova's collision meshes, placed by Pinocchio on Kinova's URDF, lie inside the core's Gen3
capsules (placed by the core's own kinematics) with the stated 5 mm margin, at random
configurations.

Independent truth: Pinocchio (pip ``pin``) places each link mesh by the frame of Kinova's
``core/tests/data/gen3_7dof.urdf`` (every ``<collision>`` origin of Kinova's xacro is zero, so a
mesh is in its link frame). The core places its capsules by its modified-DH kinematics (example
``gen3_capsules``). A wrong URDF→DH frame transform, a wrong kinematics or a capsule that does not
contain its link fails here. Only convex-hull vertices are checked: the distance to a segment is
convex, so its maximum over a mesh is attained at a hull vertex. Also reports each capsule's
volume against the mesh's convex hull (docs/e-apf.md §2 gives the figures).
"""

import json
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")
ConvexHull = pytest.importorskip("scipy.spatial").ConvexHull

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "core" / "tests" / "data"
MARGIN = 0.005  # eapf_core::collision::GEN3_CAPSULE_MESH_MARGIN
N_CONFIGS = 300
# Capsule k of gen3_capsules() and the URDF link / mesh it must contain.
LINKS = [
    ("base_link", "base_link"),
    ("shoulder_link", "shoulder_link"),
    ("half_arm_1_link", "half_arm_1_link"),
    ("half_arm_2_link", "half_arm_2_link"),
    ("forearm_link", "forearm_link"),
    ("spherical_wrist_1_link", "spherical_wrist_1_link"),
    ("spherical_wrist_2_link", "spherical_wrist_2_link"),
    ("bracelet_link", "bracelet_no_vision_link"),
]


def read_stl(path):
    raw = path.read_bytes()
    (n,) = struct.unpack_from("<I", raw, 80)
    assert len(raw) == 84 + 50 * n, path
    tri = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    return np.frombuffer(raw, dtype=tri, count=n, offset=84)["v"].reshape(-1, 3).astype(np.float64)


def segment_distance(p, a, b):
    d = b - a
    dd = d @ d
    t = np.clip(((p - a) @ d) / dd, 0.0, 1.0) if dd > 0 else np.zeros(len(p))
    return np.linalg.norm(p - (a + t[:, None] * d), axis=1)


def random_configs(n, seed):
    rng = np.random.default_rng(seed)
    lim = np.array([np.pi, 2.24, np.pi, 2.57, np.pi, 2.09, np.pi])  # URDF limits (joints 2, 4, 6)
    return rng.uniform(-lim, lim, (n, 7))


@pytest.fixture(scope="module")
def ours(tmp_path_factory):
    qs = random_configs(N_CONFIGS, 20240615)
    f = tmp_path_factory.mktemp("caps") / "q.json"
    f.write_text(json.dumps({"q": qs.tolist()}))
    out = subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "eapf-core", "--example", "gen3_capsules", "--",
         str(f)],
        cwd=ROOT, check=True, capture_output=True, text=True,
    )
    return qs, json.loads(out.stdout)


def test_meshes_placed_by_pinocchio_lie_inside_the_capsules(ours):
    qs, out = ours
    model = pin.buildModelFromUrdf(str(DATA / "gen3_7dof.urdf"))
    data = model.createData()
    hulls = []
    for link, mesh in LINKS:
        v = read_stl(DATA / "meshes" / f"{mesh}.STL")
        hulls.append((model.getFrameId(link), v[ConvexHull(v).vertices]))
    worst = np.full(len(LINKS), np.inf)
    for q, placed in zip(qs, out["placed"]):
        # Pinocchio's continuous joints take (cos q, sin q).
        qp = []
        for j, x in enumerate(q):
            qp += [np.cos(x), np.sin(x)] if j % 2 == 0 else [x]
        pin.framesForwardKinematics(model, data, np.array(qp))
        for k, (fid, hv) in enumerate(hulls):
            m = data.oMf[fid]
            world = hv @ m.rotation.T + m.translation
            a, b = np.array(placed[k]["a"]), np.array(placed[k]["b"])
            r = out["capsules"][k]["radius"]
            worst[k] = min(worst[k], r - segment_distance(world, a, b).max())
    for (link, _), w in zip(LINKS, worst):
        print(f"{link:24} worst margin {w * 1e3:.3f} mm over {N_CONFIGS} configurations")
        assert w >= MARGIN - 1e-9, f"{link}: a mesh vertex is only {w * 1e3:.3f} mm inside"
    # The end-effector point (capsule 8) is Pinocchio's end effector.
    fid = model.getFrameId("end_effector_link")
    for q, placed in zip(qs[:20], out["placed"][:20]):
        qp = []
        for j, x in enumerate(q):
            qp += [np.cos(x), np.sin(x)] if j % 2 == 0 else [x]
        pin.framesForwardKinematics(model, data, np.array(qp))
        assert np.allclose(placed[8]["a"], data.oMf[fid].translation, atol=1e-9)


def test_capsule_volume_against_the_mesh_hull(ours):
    """The capsule is at most 2.5× the convex hull of its mesh (a capsule around a cylinder of
    equal height and diameter is already 1.67×; the 5 mm margin adds the rest)."""
    _, out = ours
    for k, (link, mesh) in enumerate(LINKS):
        v = read_stl(DATA / "meshes" / f"{mesh}.STL")
        hull = ConvexHull(v).volume
        a, b = np.array(out["placed"][0][k]["a"]), np.array(out["placed"][0][k]["b"])
        r = out["capsules"][k]["radius"]
        vol = np.pi * r * r * (np.linalg.norm(b - a) + 4.0 / 3.0 * r)
        print(f"{link:24} capsule {vol * 1e3:.3f} L, hull {hull * 1e3:.3f} L, ratio {vol / hull:.2f}")
        assert vol / hull < 2.5, link
