"""The C ABI (ffi/, library `eapf`, headers ffi/include/eapf.h and eapf_f32.h).

- the headers compile as C99, C23, C++11 and C++17 with the project's strict flags, and
  every enumeration is 4 bytes (C's typedef and C++'s fixed underlying type);
- the C example (f64 and f32) and the C++ example plan and track the paper's scene and
  print the same figures as the Rust API's twin (`ffi/examples/paper_scene.rs`):
  f64 to 1e-9 relative, f32 to 1e-5;
- the firmware image (no_std staticlib, f32, arm-none-eabi-gcc, QEMU mps2-an386) runs the
  same loop; its figures match the host f32 run to 1e-4 relative and the same tick counts;
  the link-time no-panic check holds for every export the headers declare for no_std;
- values through the ABI match Pinocchio (independent implementation, the Gen3 URDF);
- model validation: every documented bound and its status (mass, inertia, centre of
  mass, DH lengths and angles, transforms, gravity), zero-mass links refused;
- freed handles: the Rust test with a quarantining allocator (ffi/tests/freed_handles.rs)
  passes in the release build too (where the optimiser removed the old plain store);
- specific semantic errors (capacity, γ out of range, a goal outside the limits, …).

The header-driven checks of every entry point (bad inputs, nothing written on error,
precedence) are tests/test_ffi_contract.py; the generated files' freshness is the Rust
test `cargo test -p eapf-ffi-gen`.
"""

from __future__ import annotations

import ctypes as C
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ffi_abi import INCLUDE, STATUS, Ctx, build_release, load

ROOT = Path(__file__).resolve().parent.parent
URDF = ROOT / "core" / "tests" / "data" / "gen3_7dof.urdf"
sys.path.insert(0, str(ROOT / "scripts"))


@pytest.fixture(scope="module")
def libdir() -> Path:
    return build_release()


@pytest.fixture(scope="module")
def lib(libdir):
    return load(libdir)


# ------------------------------------------------------------------ header


@pytest.mark.parametrize("lang", ["c99", "c2x", "c++11", "c++17", "c99-nostd"])
def test_headers_compile_strict(tmp_path, lang):
    """Both headers, strict flags; every enumeration is a 4-byte type."""
    src = tmp_path / "h.c"
    enums = [n for n in re.findall(r"^enum (eapf_\w+_t)", (INCLUDE / "eapf.h").read_text(), re.M)]
    assert len(enums) >= 8
    checks = "".join(f"typedef char size_{e}[sizeof({e}) == 4 ? 1 : -1];\n" for e in enums)
    src.write_text('#include "eapf_f32.h"\n' + checks +
                   "int main(void) { eapf_shape_t s = EAPF_SHAPE_BOX; "
                   "return EAPF_OK + (int)s - 2; }\n")
    if lang.startswith("c++"):
        cmd = ["g++", "-x", "c++", f"-std={lang}"]
    else:
        cmd = ["gcc", f"-std={lang.split('-')[0]}"]
        if lang == "c99-nostd":
            cmd.append("-DEAPF_NO_STD")
    cmd += ["-Wall", "-Wextra", "-Werror", "-pedantic", f"-I{INCLUDE}"]
    subprocess.run(cmd + [str(src), "-o", str(tmp_path / "h")], check=True)
    assert subprocess.run([str(tmp_path / "h")]).returncode == 0


# ------------------------------------------------------------------ examples

Figures = dict[str, list[float]]


def parse_figures(text: str, prec: str) -> Figures:
    """`<prec> <section> name value [name value ...]` / `... q v1 v2 ...` lines."""
    out: Figures = {}
    for line in text.splitlines():
        w = line.split()
        if len(w) < 3 or w[0] != prec or w[1] not in ("plan", "stream"):
            continue
        key = None
        for tok in w[2:]:
            try:
                v = float(tok)
            except ValueError:
                key = f"{w[1]}.{tok}"
                out[key] = []
                continue
            out[key].append(v)
    return out


def compare(a: Figures, b: Figures, rtol: float, atol: float = 1e-12) -> None:
    assert a.keys() == b.keys(), (sorted(a), sorted(b))
    for k in a:
        np.testing.assert_allclose(a[k], b[k], rtol=rtol, atol=atol, err_msg=k)


@pytest.fixture(scope="module")
def rust_figures(libdir) -> dict[str, Figures]:
    ex = libdir / "examples" / "paper_scene"
    return {p: parse_figures(subprocess.run([str(ex), p], capture_output=True, text=True,
                                            check=True).stdout, p) for p in ("f64", "f32")}


C_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2"]
LINK = ["-lm", "-lpthread", "-ldl"]


def build_c(libdir: Path, out: Path, defines: list[str]) -> Path:
    subprocess.run(["gcc"] + C_FLAGS + defines + [f"-I{INCLUDE}",
                    str(ROOT / "ffi" / "examples" / "paper_loop.c"),
                    str(libdir / "libeapf.a")] + LINK + ["-o", str(out)], check=True)
    return out


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_c_example_matches_rust(libdir, rust_figures, tmp_path, prec):
    exe = build_c(libdir, tmp_path / f"loop_{prec}", ["-DEAPF_LOOP_F32"] if prec == "f32" else [])
    r = subprocess.run([str(exe)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    got = parse_figures(r.stdout, prec)
    compare(got, rust_figures[prec], rtol=1e-9 if prec == "f64" else 1e-5)
    # The plan reaches the goal collision-free and the tracked arm arrives.
    assert got["plan.outcome"] == [0.0]
    assert got["plan.min_clearance"][0] > 0.0
    assert got["stream.arrived"][0] > 0
    assert got["stream.min_clearance"][0] > 0.0
    assert got["stream.final_error"][0] < 0.01


def test_cpp_example_matches_rust(libdir, rust_figures, tmp_path):
    exe = tmp_path / "paper_cpp"
    subprocess.run(["g++", "-std=c++17", "-Wall", "-Wextra", "-Werror", "-O2",
                    f"-I{INCLUDE}", str(ROOT / "ffi" / "examples" / "paper_scene.cpp"),
                    str(libdir / "libeapf.a")] + LINK + ["-o", str(exe)], check=True)
    r = subprocess.run([str(exe)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    compare(parse_figures(r.stdout, "f64"), rust_figures["f64"], rtol=1e-9)


# ------------------------------------------------------------------ firmware


@pytest.fixture(scope="module")
def ffi_firmware():
    import ffi_firmware  # scripts/ffi_firmware.py
    return ffi_firmware


def test_firmware_loop_matches_host(ffi_firmware, libdir, tmp_path):
    import firmware
    elf = ffi_firmware.build_loop()
    r = firmware.run_qemu(elf)
    assert r.returncode == 0, r.stdout + r.stderr
    fw = parse_figures(r.stdout, "f32")
    exe = build_c(libdir, tmp_path / "loop_host_f32",
                  ["-DEAPF_LOOP_F32", "-DEAPF_LOOP_NO_PLAN"])
    host = parse_figures(subprocess.run([str(exe)], capture_output=True, text=True,
                                        check=True).stdout, "f32")
    assert not any(k.startswith("plan.") for k in fw)
    compare(fw, host, rtol=1e-4, atol=1e-6)
    for k in ("stream.ticks", "stream.arrived", "stream.planner_reached",
              "stream.saturated_ticks"):
        assert fw[k] == host[k], k
    assert fw["stream.arrived"][0] > 0


def test_firmware_no_panic_link(ffi_firmware):
    ok, n, err = ffi_firmware.nopanic()
    assert ok, err
    # Every function the header declares for no_std builds, less the named core ones.
    assert n == len(ffi_firmware.exported_symbols(Path())) - len(
        [s for s in ffi_firmware.CORE_PANICS if s in ffi_firmware.exported_symbols(Path())])
    assert n > 100


# ------------------------------------------------------------------ values vs Pinocchio

D7 = C.c_double * 7


def arr(t, values):
    return (t * len(values))(*values)


def model_handle(lib, f32=False):
    h = C.c_void_p()
    fn = lib.eapf_model_new_gen3_f32 if f32 else lib.eapf_model_new_gen3
    assert fn(C.byref(h)) == 0
    return h


def call_vec(lib, name, h, *vecs, out_len=7, f32=False):
    t = C.c_float if f32 else C.c_double
    out = (t * out_len)()
    args = [h]
    for v in vecs:
        args += [arr(t, v), C.c_size_t(len(v))]
    args += [out, C.c_size_t(out_len)]
    st = getattr(lib, name + ("_f32" if f32 else ""))(*args)
    assert st == 0, (name, st)
    return np.array(out[:])


def pin_q(model, q):
    """Pinocchio's configuration: continuous joints take (cos, sin)."""
    out = []
    for j, qi in zip(model.joints[1:], q):
        out += [np.cos(qi), np.sin(qi)] if j.nq == 2 else [qi]
    return np.array(out)


def test_values_match_pinocchio(lib):
    pin = pytest.importorskip("pinocchio")
    pm = pin.buildModelFromUrdf(str(URDF))
    pd = pm.createData()
    h = model_handle(lib)
    h32 = model_handle(lib, f32=True)
    rng = np.random.default_rng(5)
    for _ in range(20):
        q, qd, qdd = rng.uniform(-2, 2, 7), rng.uniform(-1, 1, 7), rng.uniform(-3, 3, 7)
        pq = pin_q(pm, q)
        m = call_vec(lib, "eapf_model_mass_matrix", h, q, out_len=49).reshape(7, 7)
        np.testing.assert_allclose(m, pin.crba(pm, pd, pq), atol=1e-9)
        tau = call_vec(lib, "eapf_model_inverse_dynamics", h, q, qd, qdd)
        np.testing.assert_allclose(tau, pin.rnea(pm, pd, pq, qd, qdd), atol=1e-9)
        g = call_vec(lib, "eapf_model_gravity_torque", h, q)
        np.testing.assert_allclose(g, pin.computeGeneralizedGravity(pm, pd, pq), atol=1e-9)
        nle = call_vec(lib, "eapf_model_nonlinear_effects", h, q, qd)
        np.testing.assert_allclose(nle, pin.nonLinearEffects(pm, pd, pq, qd), atol=1e-9)
        cor = call_vec(lib, "eapf_model_coriolis_torque", h, q, qd)
        np.testing.assert_allclose(cor, nle - g, atol=1e-9)
        qdd2 = call_vec(lib, "eapf_model_forward_dynamics", h, q, qd, tau)
        np.testing.assert_allclose(qdd2, qdd, atol=1e-8)  # forward ∘ inverse = identity
        # f32 within single-precision error of f64 (normwise).
        m32 = call_vec(lib, "eapf_model_mass_matrix", h32, q, out_len=49, f32=True).reshape(7, 7)
        assert np.abs(m32 - m).max() <= 2e-5 * np.abs(m).max()
        # End-effector pose and Jacobian (rows v then ω, base axes) vs Pinocchio's
        # `end_effector_link` frame (LOCAL_WORLD_ALIGNED).
        pose = call_vec(lib, "eapf_model_ee_pose", h, q, out_len=16).reshape(4, 4)
        pin.framesForwardKinematics(pm, pd, pq)
        fid = pm.getFrameId("end_effector_link")
        np.testing.assert_allclose(pose, pd.oMf[fid].homogeneous, atol=1e-9)
        jac = call_vec(lib, "eapf_model_ee_jacobian", h, q, out_len=42).reshape(6, 7)
        pj = pin.computeFrameJacobian(pm, pd, pq, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(jac, pj, atol=1e-9)
        ke = C.c_double()
        assert lib.eapf_model_kinetic_energy(h, arr(C.c_double, q), 7, arr(C.c_double, qd), 7,
                                       C.byref(ke)) == 0
        np.testing.assert_allclose(ke.value, 0.5 * qd @ m @ qd, rtol=1e-10)
    assert lib.eapf_model_free(h) == 0 and lib.eapf_model_free_f32(h32) == 0


def test_model_from_params_equals_gen3(lib):
    """Building from eapf_arm_params_gen3 gives the same kinematics and dynamics; an
    edited parameter changes them (the params are really used)."""
    buf = (C.c_double * 1024)()
    assert lib.eapf_arm_params_gen3(buf) == 0
    h0, h1 = model_handle(lib), C.c_void_p()
    assert lib.eapf_model_new(buf, C.byref(h1)) == 0
    q, qd, qdd = [0.3] * 7, [0.2] * 7, [0.1] * 7
    for name, vecs, n in (("eapf_model_ee_pose", (q,), 16), ("eapf_model_inverse_dynamics", (q, qd, qdd), 7)):
        np.testing.assert_array_equal(call_vec(lib, name, h0, *vecs, out_len=n),
                                      call_vec(lib, name, h1, *vecs, out_len=n))
    buf[7 * 4 + 6] += 1.0  # mass of link 6 (after dh[7][4])
    h2 = C.c_void_p()
    assert lib.eapf_model_new(buf, C.byref(h2)) == 0
    assert not np.array_equal(call_vec(lib, "eapf_model_inverse_dynamics", h0, q, qd, qdd),
                              call_vec(lib, "eapf_model_inverse_dynamics", h2, q, qd, qdd))
    for h in (h0, h1, h2):
        assert lib.eapf_model_free(h) == 0


def test_handles_independent(lib):
    """Two planners on one model and scene: stepping one does not move the other."""
    h = model_handle(lib)
    scene = C.c_void_p()
    assert lib.eapf_scene_new_paper(C.byref(scene)) == 0
    cfg = (C.c_double * 256)()
    assert lib.eapf_planner_config_preset(h, 0, cfg) == 0
    goal, start = D7(), D7()
    lib.eapf_paper_goal(goal, 7)
    lib.eapf_paper_start(start, 7)
    p1, p2 = C.c_void_p(), C.c_void_p()
    for p in (p1, p2):
        assert lib.eapf_planner_new(h, cfg, 0, goal, 7, start, 7, C.byref(p)) == 0
    out = (C.c_double * 64)()
    for _ in range(50):
        assert lib.eapf_planner_step(p1, h, scene, out) == 0
    q1, q2, steps = D7(), D7(), C.c_uint32()
    assert lib.eapf_planner_get_state(p1, q1, 7, None, 0, None, C.byref(steps)) == 0
    assert steps.value == 50
    assert lib.eapf_planner_get_state(p2, q2, 7, None, 0, None, C.byref(steps)) == 0
    assert steps.value == 0 and list(q2) == [0.0] * 7 and max(map(abs, q1)) > 0
    for p in (p1, p2):
        assert lib.eapf_planner_free(p) == 0
    assert lib.eapf_scene_free(scene) == 0 and lib.eapf_model_free(h) == 0


# ------------------------------------------------------------------ semantic errors


def test_semantic_errors(lib):
    ctx = Ctx(lib, False)
    d = C.c_double
    # Model parameters: negative mass, asymmetric inertia, lower >= upper, bad base.
    layout = LAYOUT
    cases = [("mass", 2, -1.0, "MASS"), ("inertia", 9 * 3 + 1, 5.0, "INERTIA"),
             ("lower", 1, 10.0, "OUT_OF_RANGE"), ("velocity", 0, 0.0, "OUT_OF_RANGE"),
             ("base", 15, 2.0, "OUT_OF_RANGE"), ("dh", 5, math.nan, "NON_FINITE")]
    for field, k, value, status in cases:
        p = (d * 512)()
        assert lib.eapf_arm_params_gen3(p) == 0
        p[layout[field] + k] = value
        h = C.c_void_p()
        assert lib.eapf_model_new(p, C.byref(h)) == STATUS[status], field
        assert h.value is None  # nothing returned on error
    # Obstacles: negative radius, unknown kind, capacity.
    scene = ctx.new("scene")
    ob = ctx.struct_in("obstacle")
    raw = C.cast(ob, C.POINTER(d))
    lib.eapf_scene_clear_obstacles(scene)
    kind_ptr = C.cast(ob, C.POINTER(C.c_uint32))
    raw[7] = -0.1  # radius: kind (8 bytes with padding) + centre[3] + axis[3]
    assert lib.eapf_scene_add_obstacle(scene, ob, None) == STATUS["OUT_OF_RANGE"]
    raw[7] = 0.1
    kind_ptr[0] = 9
    assert lib.eapf_scene_add_obstacle(scene, ob, None) == STATUS["OUT_OF_RANGE"]
    kind_ptr[0] = 0
    for _ in range(16):
        assert lib.eapf_scene_add_obstacle(scene, ob, None) == 0
    assert lib.eapf_scene_add_obstacle(scene, ob, None) == STATUS["CAPACITY"]
    counts = (C.c_size_t(), C.c_size_t())
    assert lib.eapf_scene_counts(scene, C.byref(counts[0]), C.byref(counts[1])) == 0
    assert counts[0].value == 16 and counts[1].value == 9
    # Planner configuration: γ outside (0, 1), ρ_o ≤ 0, max_steps 0.
    goal = ctx.real_array([1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4])
    q0 = ctx.real_array([0.0] * 7)
    for off, value in ((3, 1.5), (2, 0.0), (1, -1.0)):  # gamma, rho_o, k_r
        cfg = ctx.struct_in("planner_config")
        C.cast(cfg, C.POINTER(d))[off] = value
        h = C.c_void_p()
        assert lib.eapf_planner_new(ctx.model, cfg, 0, goal, 7, q0, 7,
                                    C.byref(h)) == STATUS["OUT_OF_RANGE"], off
    # A joint goal outside the position limits (joint 2 of the Gen3: ±2.41 rad).
    cfg = ctx.struct_in("planner_config")
    far = ctx.real_array([0.0, 3.0, 0, 0, 0, 0, 0])
    h = C.c_void_p()
    assert lib.eapf_planner_new(ctx.model, cfg, 0, far, 7, q0, 7, C.byref(h)) == \
        STATUS["OUT_OF_RANGE"]
    # Whole plan into a too-short waypoint buffer: capacity, not a partial write.
    res = ctx.buf(4096)
    wp = (d * 16)(*([-7.0] * 16))
    scene_p = ctx.scene_paper()
    assert lib.eapf_planner_plan_path(ctx.model, scene_p, cfg, 0, goal, 7, q0, 7, d(0.05), wp, 16,
                         res) == STATUS["CAPACITY"]
    assert list(wp) == [-7.0] * 16
    # Plant: a step so long it would take forever is refused; state unchanged.
    plant = ctx.new("plant")
    tau = ctx.real_array([0.0] * 7)
    assert lib.eapf_plant_step(plant, tau, 7, d(1e6)) == STATUS["OUT_OF_RANGE"]
    assert lib.eapf_plant_step(plant, tau, 7, d(-0.01)) == STATUS["OUT_OF_RANGE"]
    t = d()
    assert lib.eapf_plant_get_state(plant, None, 0, None, 0, C.byref(t)) == 0 and t.value == 0.0
    # Trajectory: too few and too many control points.
    tr = C.c_void_p()
    assert lib.eapf_trajectory_new(d(1.0), (d * 35)(), 35, C.byref(tr)) == STATUS["OUT_OF_RANGE"]
    assert lib.eapf_trajectory_new(d(1.0), (d * (7 * 129))(), 7 * 129,
                                   C.byref(tr)) == STATUS["CAPACITY"]
    assert lib.eapf_trajectory_new(d(0.0), (d * 70)(), 70, C.byref(tr)) == STATUS["OUT_OF_RANGE"]
    # Controller: negative gain.
    g = ctx.real_array([-1.0] + [25.0] * 6)
    c = C.c_void_p()
    assert lib.eapf_controller_new(g, 7, g, 7, 0, C.byref(c)) == STATUS["OUT_OF_RANGE"]


def header_constant(name: str) -> float:
    m = re.search(rf"^#define {name} (\S+)$", (INCLUDE / "eapf.h").read_text(), re.M)
    assert m, name
    return float(m.group(1))


LAYOUT = {"dh": 0, "mass": 28, "com": 35, "inertia": 56, "lower": 119, "upper": 126,
          "velocity": 133, "effort": 140, "base": 147, "tool": 163, "gravity": 179}


def model_status(lib, f32=False, **edits) -> int:
    """eapf_model_new on the Gen3's parameters with `field=[(index, value), ...]` edits;
    checks that a handle comes back exactly on EAPF_OK."""
    real = C.c_float if f32 else C.c_double
    s = "_f32" if f32 else ""
    p = (real * 512)()
    assert getattr(lib, "eapf_arm_params_gen3" + s)(p) == 0
    for field, changes in edits.items():
        for k, v in changes:
            p[LAYOUT[field] + k] = v
    h = C.c_void_p()
    st = getattr(lib, "eapf_model_new" + s)(p, C.byref(h))
    assert (st == 0) == (h.value is not None), st
    if h.value:
        assert getattr(lib, "eapf_model_free" + s)(h) == 0
    return st


@pytest.mark.parametrize("f32", [False, True])
def test_model_validation_bounds(lib, f32):
    """Every bound the header states, at and beyond its value (the bounds are read from
    the header), and the physical conditions (positive mass, positive-definite inertia
    with the triangle inequality, rotations)."""
    st = lambda **e: model_status(lib, f32, **e)  # noqa: E731
    m_max = header_constant("EAPF_MAX_LINK_MASS")
    l_max = header_constant("EAPF_MAX_LENGTH")
    a_max = header_constant("EAPF_MAX_DH_ANGLE")
    g_max = header_constant("EAPF_MAX_GRAVITY")
    assert st() == 0
    # Mass: in (0, max]; a massless link (even with no inertia) is refused.
    assert st(mass=[(3, 0.0)]) == STATUS["MASS"]
    assert st(mass=[(3, 0.0)], inertia=[(3 * 9 + k, 0.0) for k in range(9)]) == STATUS["MASS"]
    assert st(mass=[(3, -1.0)]) == STATUS["MASS"]
    assert st(mass=[(3, m_max)]) == 0
    assert st(mass=[(3, m_max * 1.01)]) == STATUS["MASS"]
    # Inertia: zero, indefinite, asymmetric, triangle inequality, radius of gyration.
    assert st(inertia=[(3 * 9 + k, 0.0) for k in range(9)]) == STATUS["INERTIA"]
    assert st(inertia=[(9 * 2 + 0, -0.01)]) == STATUS["INERTIA"]
    assert st(inertia=[(9 * 2 + 1, 0.5)]) == STATUS["INERTIA"]
    assert st(inertia=[(9 * 2 + 8, 10.0)]) == STATUS["INERTIA"]  # Izz > Ixx + Iyy
    assert st(mass=[(2, 1e-9)]) == STATUS["INERTIA"]  # radius of gyration ≫ EAPF_MAX_LENGTH
    # Centre of mass, DH lengths and angles, translations, gravity: bounds.
    assert st(com=[(6, 0.99 * l_max)]) == 0
    assert st(com=[(6, 1.01 * l_max)]) == STATUS["OUT_OF_RANGE"]
    assert st(com=[(6, 1e300 if not f32 else 1e38)]) == STATUS["OUT_OF_RANGE"]
    assert st(dh=[(4 * 3 + 1, 1.01 * l_max)]) == STATUS["OUT_OF_RANGE"]  # a of joint 4
    assert st(dh=[(4 * 3 + 3, -1.01 * l_max)]) == STATUS["OUT_OF_RANGE"]  # d of joint 4
    assert st(dh=[(4 * 2 + 0, 0.99 * a_max)]) == 0
    assert st(dh=[(4 * 2 + 0, 1.01 * a_max)]) == STATUS["OUT_OF_RANGE"]  # alpha
    assert st(dh=[(4 * 2 + 2, -1.01 * a_max)]) == STATUS["OUT_OF_RANGE"]  # theta offset
    assert st(gravity=[(2, -0.99 * g_max)]) == 0
    assert st(gravity=[(2, -1.01 * g_max)]) == STATUS["OUT_OF_RANGE"]
    assert st(gravity=[(0, 1e300 if not f32 else 1e38)]) == STATUS["OUT_OF_RANGE"]
    assert st(gravity=[(2, 0.0)]) == 0  # no gravity (in orbit) is a valid model
    for t in ("base", "tool"):
        assert st(**{t: [(3, 0.99 * l_max)]}) == 0
        assert st(**{t: [(11, 1.01 * l_max)]}) == STATUS["OUT_OF_RANGE"]
        assert st(**{t: [(0, 2.0)]}) == STATUS["OUT_OF_RANGE"]  # not a rotation
        assert st(**{t: [(0, -1.0), (5, -1.0), (10, -1.0)]}) == STATUS["OUT_OF_RANGE"]  # det -1
        assert st(**{t: [(14, 0.5)]}) == STATUS["OUT_OF_RANGE"]  # last row
    # Limits: lower < upper; NaN refused, ±infinity allowed (continuous joints).
    assert st(lower=[(1, 3.0)]) == STATUS["OUT_OF_RANGE"]
    assert st(upper=[(0, math.nan)]) == STATUS["NON_FINITE"]
    assert st(lower=[(1, -math.inf)], upper=[(1, math.inf)]) == 0
    assert st(effort=[(6, 0.0)]) == STATUS["OUT_OF_RANGE"]
    assert st(velocity=[(6, math.inf)]) == STATUS["NON_FINITE"]


def test_freed_handles_release_build():
    """ffi/tests/freed_handles.rs in the optimised build, where a plain store of the
    cleared tag right before the deallocation is removed as dead (issue 11)."""
    r = subprocess.run(["cargo", "test", "--release", "-q", "-p", "eapf-ffi", "--test",
                        "freed_handles"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "3 passed" in r.stdout


def test_trajectory_playback_closed_form(lib):
    """A B-spline whose control points all equal c is the constant c with zero
    derivatives; with control points linear in the index, q(0) and q(T) are the end
    points and q is monotone (convex hull)."""
    d = C.c_double
    pts = (d * 70)(*[0.25] * 70)
    tr = C.c_void_p()
    assert lib.eapf_trajectory_new(d(2.0), pts, 70, C.byref(tr)) == 0
    s = (d * 28)()
    for t in (0.0, 0.7, 2.0, 3.0):
        assert lib.eapf_trajectory_evaluate(tr, d(t), s) == 0
        np.testing.assert_allclose(s[:7], 0.25, atol=1e-15)
        np.testing.assert_allclose(s[7:], 0.0, atol=1e-12)
    assert lib.eapf_trajectory_free(tr) == 0
    lin = (d * 70)(*[k // 7 / 9.0 for k in range(70)])
    assert lib.eapf_trajectory_new(d(2.0), lin, 70, C.byref(tr)) == 0
    prev = -1.0
    for t in np.linspace(0, 2, 41):
        assert lib.eapf_trajectory_evaluate(tr, d(t), s) == 0
        assert s[0] >= prev - 1e-15
        prev = s[0]
    assert lib.eapf_trajectory_evaluate(tr, d(2.0), s) == 0 and abs(s[0] - 1.0) < 1e-15
    assert lib.eapf_trajectory_free(tr) == 0


def test_fuzz_drivers_bounded():
    """The fuzz drivers (ffi/fuzz/drivers/) under the stable toolchain, optimised: the
    committed corpus and regression inputs of both targets, then random inputs for a
    bounded time per target. Coverage-guided fuzzing with AddressSanitizer needs the
    nightly toolchain: scripts/fuzz.sh (CI runs it when nightly is there)."""
    env = {**os.environ, "EAPF_FUZZ_SECONDS": os.environ.get("EAPF_FUZZ_SECONDS", "10")}
    r = subprocess.run(["cargo", "test", "--release", "-p", "eapf-ffi", "--test", "fuzz_abi",
                        "--", "--nocapture"], cwd=ROOT, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    runs = re.findall(r"fuzz (\w+): \d+ corpus and regression inputs \((\d+) of (\d+) corpus\), "
                      r"(\d+) random", r.stdout)
    assert {r[0] for r in runs} == {"abi_calls", "model_params"}, r.stdout[-2000:]
    for name, replayed, corpus, random in runs:
        assert replayed == corpus, f"{name}: only {replayed} of {corpus} corpus inputs replayed"
        assert int(random) > 100, (name, random)
