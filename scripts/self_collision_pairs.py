#!/usr/bin/env python3
"""Derives which pairs of Gen3 capsules the self-collision check must watch.

For every pair of capsules of ``gen3_capsules()`` on non-adjacent bodies (the end-effector point
is left out: it lies inside the bracelet capsule, on the same link), the smallest capsule–capsule
clearance over the joint ranges (URDF limits for joints 2, 4, 6; the other joints are continuous)
is searched: uniform samples, then bounded L-BFGS-B from the best ones. A pair whose minimum is
negative can collide and is listed, with the configuration that shows it (its *witness*); a pair
whose minimum stays positive cannot meet and is left out, with the smallest clearance found.
Adjacent bodies share a joint and overlap there by construction (the actuator housing belongs
to one link's mesh); they are always left out. No non-adjacent pair overlaps at the zero pose.

The capsules come from the core itself (example ``gen3_capsules``: their endpoints in the
attachment frames); they are placed with Pinocchio on Kinova's URDF, each DH frame being the URDF
link frame moved by ``c_shift`` along its z (the placement ``tests/test_capsule_fit.py`` checks).

Output: a table, and with ``--rust`` the constants for the robot module. Takes about a minute.
Run: ``.venv/bin/python scripts/self_collision_pairs.py [--rust] [--samples N]``.
"""

import argparse
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pinocchio as pin
from scipy.optimize import minimize

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "core" / "tests" / "data"
URDF_LINKS = ["shoulder_link", "half_arm_1_link", "half_arm_2_link", "forearm_link",
              "spherical_wrist_1_link", "spherical_wrist_2_link", "bracelet_link"]
# URDF position limits of joints 2, 4, 6 (rad); joints 1, 3, 5, 7 are continuous.
LIMITS = np.array([np.pi, 2.24, np.pi, 2.57, np.pi, 2.09, np.pi])


def core_capsules():
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / "q.json"
        f.write_text(json.dumps({"q": []}))
        out = subprocess.run(
            ["cargo", "run", "--release", "-q", "-p", "eapf-core", "--example", "gen3_capsules",
             "--", str(f)], cwd=ROOT, check=True, capture_output=True, text=True)
    return json.loads(out.stdout)["capsules"]


def segment_distance(p1, q1, p2, q2):
    """Closest distance between segments p1–q1 and p2–q2 (Ericson, Real-Time Collision
    Detection, 5.1.9)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e, f = d1 @ d1, d2 @ d2, d2 @ r
    if a <= 1e-18 and e <= 1e-18:
        return float(np.linalg.norm(r))
    if a <= 1e-18:
        s, t = 0.0, np.clip(f / e, 0, 1)
    else:
        c = d1 @ r
        if e <= 1e-18:
            s, t = np.clip(-c / a, 0, 1), 0.0
        else:
            b = d1 @ d2
            den = a * e - b * b
            s = np.clip((b * f - c * e) / den, 0, 1) if den > 1e-18 else 0.0
            t = (b * s + f) / e
            if t < 0:
                s, t = np.clip(-c / a, 0, 1), 0.0
            elif t > 1:
                s, t = np.clip((b - c) / a, 0, 1), 1.0
    return float(np.linalg.norm(p1 + d1 * s - (p2 + d2 * t)))


class Placer:
    def __init__(self, capsules):
        self.model = pin.buildModelFromUrdf(str(DATA / "gen3_7dof.urdf"))
        self.data = self.model.createData()
        ref = json.loads((DATA / "gen3_reference.json").read_text())
        c_shift = ref["model"]["modified_dh"]["c_shift"]
        self.caps = []
        for c in capsules[:8]:
            k = c["attachment"]
            shift = np.zeros(3) if k == "base" else np.array([0.0, 0.0, c_shift[k]])
            frame = "base_link" if k == "base" else URDF_LINKS[k]
            # DH-frame point p is p + (0, 0, c) in the URDF link frame.
            self.caps.append((self.model.getFrameId(frame), np.array(c["a_local"]) + shift,
                              np.array(c["b_local"]) + shift, c["radius"], c["name"]))

    def clearance(self, q, i, j):
        qp = []
        for k, x in enumerate(q):
            qp += [np.cos(x), np.sin(x)] if k % 2 == 0 else [x]
        pin.framesForwardKinematics(self.model, self.data, np.array(qp))
        (fi, ai, bi, ri, _), (fj, aj, bj, rj, _) = self.caps[i], self.caps[j]
        mi, mj = self.data.oMf[fi], self.data.oMf[fj]
        return segment_distance(mi.act(ai), mi.act(bi), mj.act(aj), mj.act(bj)) - ri - rj


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rust", action="store_true")
    ap.add_argument("--samples", type=int, default=4000)
    ap.add_argument("--seed", type=int, default=20241215)
    args = ap.parse_args()
    caps = core_capsules()
    placer = Placer(caps)
    rng = np.random.default_rng(args.seed)
    samples = rng.uniform(-LIMITS, LIMITS, (args.samples, 7))
    bounds = list(zip(-LIMITS, LIMITS))
    rows = []
    for i in range(8):
        for j in range(i + 2, 8):
            vals = np.array([placer.clearance(q, i, j) for q in samples])
            best, witness = np.inf, None
            for k in np.argsort(vals)[:8]:
                r = minimize(lambda q: placer.clearance(q, i, j), samples[k], method="L-BFGS-B",
                             bounds=bounds)
                if r.fun < best:
                    best, witness = float(r.fun), np.clip(r.x, -LIMITS, LIMITS)
            zero = placer.clearance(np.zeros(7), i, j)
            rows.append((i, j, best, witness, zero))
    names = [c[4] for c in placer.caps]
    print(f"{'pair':48} {'at q = 0':>9} {'minimum':>9}  verdict")
    for i, j, best, _, zero in rows:
        verdict = "can collide: checked" if best < 0 else "cannot meet: left out"
        print(f"{names[i] + ' / ' + names[j]:48} {zero:+9.4f} {best:+9.4f}  {verdict}")
    if args.rust:
        print("\n// Generated by scripts/self_collision_pairs.py: capsule pairs that can collide,")
        print("// each with a witness configuration (rad) where its clearance is negative.")
        listed = [r for r in rows if r[2] < 0]
        print(f"pub const SELF_COLLISION_PAIRS: [(usize, usize); {len(listed)}] = [")
        for i, j, best, _, _ in listed:
            print(f"    ({i}, {j}), // {names[i]} / {names[j]}: down to {best * 1e3:.1f} mm")
        print("];")
        print(f"const SELF_COLLISION_WITNESSES: [[f64; 7]; {len(listed)}] = [")
        for _, _, _, w, _ in listed:
            print("    [" + ", ".join(f"{x:.4f}" for x in w) + "],")
        print("];")
        left = [r for r in rows if r[2] >= 0]
        print(f"// Left out (cannot meet), smallest clearance found and where:")
        for i, j, best, w, _ in left:
            print(f"//   ({i}, {j}) {names[i]} / {names[j]}: {best * 1e3:.1f} mm at "
                  "[" + ", ".join(f"{x:.4f}" for x in w) + "]")


if __name__ == "__main__":
    main()
