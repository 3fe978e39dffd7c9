#!/usr/bin/env python3
"""Fits one capsule per Kinova Gen3 link to Kinova's collision meshes.

Input: the binary STL collision meshes in ``core/tests/data/meshes/`` (Kinova's, metres, each in
its URDF link frame; source and license in that folder's README). Output (stdout): per link the
capsule in the frame the core attaches it to (the modified-DH frame of the link, or the base
frame for ``base_link``), its radius, the worst vertex margin, and its volume beside the mesh's
convex hull and bounding box; with ``--rust`` the Rust constants for ``core/src``; with
``--json PATH`` the same figures as JSON.

Method (documented in docs/e-apf.md, section "Geometry"):

1. Vertices into the attachment frame: the DH frame ``i`` has the axes of URDF link frame ``i``
   and its origin shifted along z by ``c_i`` (``gen3_reference.json`` ``model.modified_dh.c_shift``),
   so a point ``p`` of the URDF link frame is ``p + (0, 0, −c_i)`` in DH frame ``i``. The base
   mesh is in ``base_link``, which is the core's base frame (identity base pose). The Python test
   ``tests/test_capsule_fit.py`` checks this placement against Pinocchio on Kinova's URDF.
2. Only convex-hull vertices matter: the distance to a segment is a convex function of the
   point, so its maximum over the mesh is attained at a hull vertex.
3. Minimise the capsule volume ``π r² L + 4/3 π r³`` over the two axis endpoints, the radius
   being ``max over hull vertices of dist(vertex, axis) + MARGIN``: Nelder–Mead from the principal
   axis (several shortened starts), then SLSQP on the epigraph form (``r`` a variable, one
   constraint per hull vertex) to polish.
4. Pull each endpoint in along the axis while the margin holds (so neither end has slack),
   round the endpoints to 0.1 mm and the radius up to the next 0.1 mm that keeps the worst
   margin over *all* mesh vertices at least MARGIN.

Run: ``.venv/bin/python scripts/fit_capsules.py [--rust] [--json out.json]``. Takes ~20 s.
"""

import argparse
import json
import math
import struct
from pathlib import Path

import numpy as np
from scipy.optimize import minimize
from scipy.spatial import ConvexHull

ROOT = Path(__file__).resolve().parent.parent
MESHES = ROOT / "core" / "tests" / "data" / "meshes"

# Margin every mesh vertex keeps inside its capsule, m (issue 15: "at least 5 mm").
MARGIN = 0.005

# c_shift of the modified-DH frames 1..7, m. Source: gen3_reference.json
# model.modified_dh.c_shift (= eapf_core::collision::GEN3_C_SHIFT).
C_SHIFT = [-0.12838, -0.006375, -0.21038, -0.006375, -0.10593, -0.00017505, -0.061525]

# (mesh file stem, core capsule name, attachment: None = base frame, k = DH frame k+1 / link k)
LINKS = [
    ("base_link", "base_link", None),
    ("shoulder_link", "shoulder_link", 0),
    ("half_arm_1_link", "half_arm_1_link", 1),
    ("half_arm_2_link", "half_arm_2_link", 2),
    ("forearm_link", "forearm_link", 3),
    ("spherical_wrist_1_link", "spherical_wrist_1_link", 4),
    ("spherical_wrist_2_link", "spherical_wrist_2_link", 5),
    ("bracelet_no_vision_link", "bracelet_link", 6),
]


def read_stl(path):
    """Vertices (3 per triangle, float64) of a binary STL file."""
    raw = path.read_bytes()
    (n,) = struct.unpack_from("<I", raw, 80)
    if len(raw) != 84 + 50 * n:
        raise ValueError(f"{path}: not a binary STL of {n} triangles")
    tri = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    return np.frombuffer(raw, dtype=tri, count=n, offset=84)["v"].reshape(-1, 3).astype(np.float64)


def mesh_in_attachment_frame(stem, link):
    v = read_stl(MESHES / f"{stem}.STL")
    if link is not None:
        v = v + np.array([0.0, 0.0, -C_SHIFT[link]])
    return v


def segment_distance(p, a, b):
    d = b - a
    dd = d @ d
    t = np.clip(((p - a) @ d) / dd, 0.0, 1.0) if dd > 0 else np.zeros(len(p))
    return np.linalg.norm(p - (a + t[:, None] * d), axis=1)


def volume(a, b, r):
    return math.pi * r * r * float(np.linalg.norm(b - a)) + 4.0 / 3.0 * math.pi * r**3


def fit(points):
    hull = ConvexHull(points)
    h = points[hull.vertices]
    c = h.mean(0)
    axis = np.linalg.svd(h - c)[2][0]
    s = (h - c) @ axis

    def vol_of(x):
        a, b = x[:3], x[3:]
        return volume(a, b, segment_distance(h, a, b).max() + MARGIN)

    best = None
    for shrink in (0.0, 0.2, 0.4, 0.6, 0.8):
        x0 = np.r_[c + axis * s.min() * (1 - shrink), c + axis * s.max() * (1 - shrink)]
        res = minimize(vol_of, x0, method="Nelder-Mead",
                       options=dict(maxiter=40000, xatol=1e-7, fatol=1e-12))
        if best is None or res.fun < best.fun:
            best = res
    a, b = best.x[:3], best.x[3:]
    r = segment_distance(h, a, b).max() + MARGIN
    # Polish on the epigraph form.
    x0 = np.r_[a, b, r]
    cons = {"type": "ineq", "fun": lambda x: x[6] - MARGIN - segment_distance(h, x[:3], x[3:6])}
    res = minimize(lambda x: volume(x[:3], x[3:6], x[6]), x0, method="SLSQP", constraints=[cons],
                   options=dict(maxiter=500, ftol=1e-14))
    if res.success and np.all(cons["fun"](res.x) >= -1e-9) and res.fun < volume(a, b, r):
        a, b = res.x[:3], res.x[3:6]
    return a, b, hull


def rounded(points, a, b):
    """Pull each endpoint in along the axis (0.05 mm steps) while every vertex keeps MARGIN
    with the fitted radius (no slack left at either end), then round the endpoints to 0.1 mm
    and the radius up to the next 0.1 mm that keeps MARGIN."""
    r = segment_distance(points, a, b).max() + MARGIN
    u = (b - a) / np.linalg.norm(b - a)
    for _ in range(4000):
        moved = False
        for end in (0, 1):
            a2, b2 = (a + u * 5e-5, b) if end == 0 else (a, b - u * 5e-5)
            if (b2 - a2) @ u > 1e-4 and r + 1e-6 - segment_distance(points, a2, b2).max() >= MARGIN:
                a, b, moved = a2, b2, True
        if not moved:
            break
    a = np.round(a, 4) + 0.0
    b = np.round(b, 4) + 0.0
    r = round(math.ceil((segment_distance(points, a, b).max() + MARGIN) / 1e-4 - 1e-6) * 1e-4, 4)
    return a, b, r


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rust", action="store_true", help="print the Rust constants")
    ap.add_argument("--json", type=Path, help="write the figures as JSON")
    args = ap.parse_args()
    rows = []
    for stem, name, link in LINKS:
        pts = mesh_in_attachment_frame(stem, link)
        a, b, hull = fit(pts)
        a, b, r = rounded(pts, a, b)
        margin = r - segment_distance(pts, a, b).max()
        lo, hi = pts.min(0), pts.max(0)
        row = dict(
            link=name, mesh=f"{stem}.STL", attachment="base" if link is None else f"link {link}",
            a=a.tolist(), b=b.tolist(), radius=r, length=float(np.linalg.norm(b - a)),
            worst_margin=float(margin), vertices=len(np.unique(pts, axis=0)),
            capsule_volume=volume(a, b, r), hull_volume=float(hull.volume),
            aabb_volume=float(np.prod(hi - lo)),
        )
        rows.append(row)
    print(f"{'link':24} {'attach':7} {'a (m)':>26} {'b (m)':>26} {'r (m)':>7} {'margin':>7} "
          f"{'V/hull':>6} {'V/aabb':>6}")
    for w in rows:
        fa = " ".join(f"{x:+.4f}" for x in w["a"])
        fb = " ".join(f"{x:+.4f}" for x in w["b"])
        print(f"{w['link']:24} {w['attachment']:7} {fa:>26} {fb:>26} {w['radius']:7.4f} "
              f"{w['worst_margin'] * 1e3:5.2f}mm {w['capsule_volume'] / w['hull_volume']:6.2f} "
              f"{w['capsule_volume'] / w['aabb_volume']:6.2f}")
    if args.rust:
        print("\n// Generated by scripts/fit_capsules.py (axis endpoints a, b in the attachment frame, m; radius, m).")
        print("pub const GEN3_CAPSULE_FIT: [([f64; 3], [f64; 3], f64); 8] = [")
        for w in rows:
            fa = ", ".join(f"{x:.4f}" for x in w["a"])
            fb = ", ".join(f"{x:.4f}" for x in w["b"])
            print(f"    // {w['link']}: worst vertex margin {w['worst_margin'] * 1e3:.2f} mm, "
                  f"volume {w['capsule_volume'] / w['hull_volume']:.2f}× the mesh's convex hull")
            print(f"    ([{fa}], [{fb}], {w['radius']:.4f}),")
        print("];")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
