"""Independent geometry of the reach benchmark (scripts/reach_check.py, scripts/reach_ompl.py).

Nothing here uses the planner's code: Pinocchio (pip ``pin``) places the links by Kinova's URDF
(``core/tests/data/gen3_7dof.urdf``), coal (pip ``coal``, the collision library of Pinocchio)
measures distances, on the Gen3 capsules (their local geometry as exported by
``plan_benchmark --suite reach --export``) and on Kinova's own link meshes
(``core/tests/data/meshes/``). The capsules are given in the core's modified-DH frames; a point
``p`` of DH frame ``i`` is ``p + (0, 0, c_i)`` in URDF link frame ``i``
(``eapf_core::collision::GEN3_C_SHIFT``, exported as ``arm.c_shift``). :func:`Arm.self_test`
checks that placement: every mesh vertex lies inside its capsule.
"""

import struct
from pathlib import Path

import coal
import numpy as np
import pinocchio as pin

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "core" / "tests" / "data"
# Capsule k of gen3_capsules() and the URDF link / mesh file it contains.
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
# Capsules and meshes the mounting table does not count against: the base (bolted to it) and the
# shoulder (turns about the vertical axis only; eapf_core::collision::GEN3_TABLE_EXEMPT_CAPSULES).
TABLE_EXEMPT = {0, 1}
# Pre-filter: a pair whose bounding balls are farther apart than this is not queried, m.
SKIP_BEYOND = 0.05


def read_stl(path):
    """Vertices (n × 3, with repeats) of a binary STL, m."""
    raw = path.read_bytes()
    (n,) = struct.unpack_from("<I", raw, 80)
    assert len(raw) == 84 + 50 * n, path
    tri = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    return np.frombuffer(raw, dtype=tri, count=n, offset=84)["v"].reshape(-1, 3).astype(np.float64)


def rotation_z_to(d):
    """A rotation whose z axis is the unit vector ``d``."""
    d = d / np.linalg.norm(d)
    e = np.array([1.0, 0.0, 0.0]) if abs(d[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(e, d)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(d, x), d])


def transform(rot, pos):
    return coal.Transform3s(np.asarray(rot, dtype=float), np.asarray(pos, dtype=float))


def capsule_geometry(a, b, radius):
    """coal capsule between the points a and b: (geometry, transform, bounding centre, bounding radius)."""
    d = b - a
    length = float(np.linalg.norm(d))
    mid = (a + b) / 2
    if length < 1e-9:
        return coal.Sphere(radius), transform(np.eye(3), mid), mid, radius
    return coal.Capsule(radius, length), transform(rotation_z_to(d), mid), mid, length / 2 + radius


class Obstacle:
    """One exported obstacle as a coal geometry that moves with its velocity."""

    def __init__(self, j):
        self.kind = j["kind"]
        self.velocity = np.array(j["velocity"], dtype=float)
        self.exempt = int(j["exempt_capsules"])
        self.unbounded = self.kind == "half_space"
        if self.kind == "sphere":
            self.geom, self.rot, self.c0 = coal.Sphere(j["radius"]), np.eye(3), np.array(j["centre"])
            self.bound = j["radius"]
        elif self.kind == "cylinder":
            h = j["half_height"]
            self.geom = coal.Cylinder(j["radius"], 2 * h)
            self.rot, self.c0 = rotation_z_to(np.array(j["axis"])), np.array(j["centre"])
            self.bound = float(np.hypot(j["radius"], h))
        elif self.kind == "box":
            he = np.array(j["half_extents"])
            self.geom = coal.Box(*(2 * he))
            self.rot, self.c0 = np.array(j["rotation"]), np.array(j["centre"])
            self.bound = float(np.linalg.norm(he))
        elif self.kind == "capsule":
            a, b = np.array(j["a"]), np.array(j["b"])
            self.geom, tf, self.c0, self.bound = capsule_geometry(a, b, j["radius"])
            self.rot = tf.getRotation()
        elif self.kind == "half_space":
            # coal's Halfspace(n, d) is the solid {x : n·x <= d}, as the core's half-space.
            self.n, self.d = np.array(j["normal"]), float(j["offset"])
            self.geom, self.rot, self.c0, self.bound = coal.Halfspace(self.n, self.d), np.eye(3), np.zeros(3), np.inf
        else:
            raise ValueError(f"unknown obstacle kind {self.kind!r}")

    def exempts(self, k):
        return (self.exempt >> k) & 1 == 1

    def centre(self, t):
        return self.c0 + self.velocity * t

    def transform(self, t):
        return transform(self.rot, self.centre(t))

    @property
    def moving(self):
        return bool(np.any(self.velocity != 0.0))


def distance(g1, t1, g2, t2):
    """coal's signed distance (negative: penetration depth), m."""
    req = coal.DistanceRequest()
    req.enable_signed_distance = True
    res = coal.DistanceResult()
    return coal.distance(g1, t1, g2, t2, req, res)


class Arm:
    """The Gen3 placed by Pinocchio: capsules (from the export) and Kinova's meshes."""

    def __init__(self, arm_json):
        self.model = pin.buildModelFromUrdf(str(DATA / "gen3_7dof.urdf"))
        self.data = self.model.createData()
        self.frames = [self.model.getFrameId(link) for link, _ in LINKS]
        c_shift = arm_json["c_shift"]
        self.capsules = []  # (a, b, radius) in the URDF link frame of LINKS[k]
        for k, c in enumerate(arm_json["capsules"][: len(LINKS)]):
            a, b = np.array(c["a"], dtype=float), np.array(c["b"], dtype=float)
            if c["link"] is not None:
                shift = np.array([0.0, 0.0, c_shift[c["link"]]])
                a, b = a + shift, b + shift
            self.capsules.append((a, b, float(c["radius"])))
        self.self_pairs = [tuple(p) for p in arm_json["self_pairs"]]
        self.meshes, self.hulls = [], []
        for _, mesh in LINKS:
            path = DATA / "meshes" / f"{mesh}.STL"
            self.meshes.append(coal.MeshLoader().load(str(path), np.ones(3)))
            self.hulls.append(np.unique(read_stl(path), axis=0))
        # Every non-adjacent pair of links, for the mesh self-collision check (adjacent links
        # share a joint housing and touch by construction).
        self.mesh_pairs = [(i, j) for i in range(len(LINKS)) for j in range(i + 2, len(LINKS))]

    def place(self, q):
        """Link poses (rotation, translation) of LINKS by Pinocchio at q (rad)."""
        qp = []
        for j, x in enumerate(q):
            # Pinocchio's continuous joints (1, 3, 5, 7) take (cos q, sin q).
            qp += [np.cos(x), np.sin(x)] if j % 2 == 0 else [x]
        pin.framesForwardKinematics(self.model, self.data, np.array(qp))
        return [(self.data.oMf[f].rotation.copy(), self.data.oMf[f].translation.copy()) for f in self.frames]

    def world_capsules(self, poses):
        out = []
        for (a, b, r), (rot, p) in zip(self.capsules, poses):
            out.append((rot @ a + p, rot @ b + p, r))
        return out

    def self_test(self, q):
        """Smallest margin (m) by which a mesh vertex lies inside its capsule at q, with this
        module's placement (positive: inside)."""
        poses = self.place(q)
        worst = np.inf
        for (a, b, r), (rot, p), v in zip(self.world_capsules(poses), poses, self.hulls):
            w = v @ rot.T + p
            d = b - a
            t = np.clip(((w - a) @ d) / max(d @ d, 1e-18), 0, 1)
            worst = min(worst, r - np.linalg.norm(w - (a + t[:, None] * d), axis=1).max())
        return worst


def capsule_pair_distance(c1, c2):
    g1, t1, _, _ = capsule_geometry(*c1)
    g2, t2, _, _ = capsule_geometry(*c2)
    return distance(g1, t1, g2, t2)


def static_clearance(arm, q, obstacles, self_pairs=True):
    """Smallest capsule clearance of q (obstacles at t = 0 as given, exemptions apply, and the
    listed self pairs), m; +inf beyond the pre-filter distance."""
    poses = arm.place(q)
    caps = arm.world_capsules(poses)
    best = np.inf
    for k, c in enumerate(caps):
        g, tf, centre, bound = capsule_geometry(*c)
        for o in obstacles:
            if o.exempts(k):
                continue
            if o.unbounded:
                if o.n @ centre - o.d - bound > SKIP_BEYOND:
                    continue
            elif np.linalg.norm(centre - o.c0) - bound - o.bound > SKIP_BEYOND:
                continue
            best = min(best, distance(g, tf, o.geom, o.transform(0.0)))
    if self_pairs:
        for i, j in arm.self_pairs:
            best = min(best, capsule_pair_distance(caps[i], caps[j]))
    return best
