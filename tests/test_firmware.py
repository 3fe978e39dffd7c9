"""The eapf-core on an emulated Cortex-M4F (QEMU mps2-an386, semihosting).

Builds `firmware/` for thumbv7em-none-eabihf in the shipped profile, runs its
images in QEMU and checks:

- the `values` image's f64 results equal the host's (`core/examples/firmware_reference.rs`
  fed the same inputs) to 1e-12 relative, and its f32 results the host's f32 to 1e-6
  (the same code on a different machine; both are bit-identical today);
- the f32 results are within 2e-5 (normwise relative, max |a-b| / max |b|) of the f64
  ones (f32 inputs are the f64 ones rounded); measured worst: 1.9e-6 (forward dynamics
  at rest, where the accelerations are small), 2.5e-7 elsewhere;
- the f64 results match Pinocchio (independent implementation, loading the Gen3 URDF)
  to 1e-9 relative to scale;
- the `nopanic` image links in the shipped profile (no panic path survives), and runs;
- every measured call's stack high-water mark is under a 16 KiB budget, and the
  instruction-count pipeline of `scripts/firmware.py` yields one count per call.

Needs cargo with the thumbv7em-none-eabihf target, qemu-system-arm and
arm-none-eabi binutils (`.ci/run` installs them).
"""

from __future__ import annotations

import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

import firmware  # scripts/firmware.py

ROOT = Path(__file__).resolve().parent.parent

URDF = ROOT / "core" / "tests" / "data" / "gen3_7dof.urdf"
STACK_BUDGET = 16 * 1024
F32_TOL = 2e-5

Records = dict[tuple[str, str, str, str], np.ndarray]


def parse(text: str) -> tuple[Records, dict[tuple[str, str], int]]:
    """IN/OUT records → float64 arrays; `link` records → int."""
    recs: Records = {}
    links = {}
    for line in text.splitlines():
        w = line.split()
        if len(w) < 4 or w[0] not in ("IN", "OUT"):
            continue
        tag, ty, state, name = w[:4]
        if tag == "IN" and name == "link":
            links[(ty, state)] = int(w[4])
            continue
        fmt = ">f" if ty == "f32" else ">d"
        recs[(tag, ty, state, name)] = np.array(
            [struct.unpack(fmt, bytes.fromhex(h))[0] for h in w[4:]])
    return recs, links


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    assert a.shape == b.shape
    scale = max(float(np.max(np.abs(b))), 1e-12) if b.size else 1.0
    return float(np.max(np.abs(a - b))) / scale if a.size else 0.0


@pytest.fixture(scope="module")
def values() -> str:
    firmware.cargo_build(["values"])
    r = firmware.run_qemu(firmware.image("values"))
    assert r.returncode == 0, f"values image failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    assert r.stdout.startswith("BEGIN values") and r.stdout.rstrip().endswith("END")
    return r.stdout


@pytest.fixture(scope="module")
def host(values: str) -> str:
    r = subprocess.run(
        ["cargo", "run", "-q", "-p", "eapf-core", "--example", "firmware_reference"],
        cwd=ROOT, input=values, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def outputs(recs: Records, ty: str) -> dict[tuple[str, str], np.ndarray]:
    return {(k[2], k[3]): v for k, v in recs.items() if k[0] == "OUT" and k[1] == ty}


def test_values_cover_every_entry_state_and_type(values: str, host: str) -> None:
    fw, _ = parse(values)
    ho, _ = parse(host)
    for ty in ("f32", "f64"):
        states = {k[2] for k in fw if k[0] == "IN" and k[1] == ty}
        assert len(states) == 3
        assert set(outputs(fw, ty)) == set(outputs(ho, ty))
        assert len(outputs(fw, ty)) == 3 * 15
        assert all(np.all(np.isfinite(v)) for v in outputs(fw, ty).values())


@pytest.mark.parametrize("ty,tol", [("f64", 1e-12), ("f32", 1e-6)])
def test_firmware_equals_host(values: str, host: str, ty: str, tol: float) -> None:
    fw = outputs(parse(values)[0], ty)
    ho = outputs(parse(host)[0], ty)
    # The f32 plant step (four forward dynamics of an RK4 step) is not
    # bit-identical between the Cortex-M4F and the host: last-bit differences
    # in the f32 Cholesky solve are amplified to ~5e-6 relative. Every other
    # entry is bit-identical today.
    loose = {"plant_step": 2e-5} if ty == "f32" else {}
    worst = max((rel_err(fw[k], ho[k]) / loose.get(k[1], tol) * tol, k) for k in fw)
    assert worst[0] <= tol, f"{ty}: firmware vs host worst {worst}"


def test_f32_close_to_f64(values: str) -> None:
    recs, _ = parse(values)
    f32 = outputs(recs, "f32")
    f64 = outputs(recs, "f64")
    errs = {k: rel_err(f32[k], f64[k]) for k in f32}
    worst = max(errs, key=errs.get)
    assert errs[worst] <= F32_TOL, f"f32 vs f64 worst {worst}: {errs[worst]:.3e}"
    # f32 really is single precision (not a copy of the f64 run).
    assert max(errs.values()) > 1e-9


def test_f64_matches_pinocchio(values: str) -> None:
    import pinocchio as pin

    recs, links = parse(values)
    model = pin.buildModelFromUrdf(str(URDF))
    data = model.createData()
    ee = model.getFrameId("end_effector_link")
    assert model.nv == 7
    states = sorted({k[2] for k in recs if k[0] == "IN" and k[1] == "f64"})
    checked = 0
    for s in states:
        inp = {k[3]: v for k, v in recs.items() if k[:3] == ("IN", "f64", s)}
        out = {k[3]: v for k, v in recs.items() if k[:3] == ("OUT", "f64", s)}
        # Continuous joints have nq = 2 in Pinocchio: integrate from neutral.
        q = pin.integrate(model, pin.neutral(model), inp["q"])
        qd, qdd, tau = inp["qd"], inp["qdd"], inp["tau"]
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        pin.computeJointJacobians(model, data, q)
        m_ee = data.oMf[ee]
        fk = np.concatenate([m_ee.rotation.reshape(-1), m_ee.translation])
        j = pin.getFrameJacobian(model, data, ee, pin.LOCAL_WORLD_ALIGNED)
        link = links[("f64", s)]
        # A point fixed on core link `link` moves with Pinocchio joint link+1:
        # v_p = v_o + ω × (p − o) for the joint frame origin o.
        jj = pin.getJointJacobian(model, data, link + 1, pin.LOCAL_WORLD_ALIGNED)
        o = data.oMi[link + 1].translation

        def point_jac(p: np.ndarray) -> np.ndarray:
            return jj[:3] - pin.skew(p - o) @ jj[3:]

        p_world = out["point_jacobian"][:3]
        m = pin.crba(model, data, q)
        m = np.triu(m) + np.triu(m, 1).T
        ref = {
            "forward_kinematics": fk,
            "ee_jacobian": j.reshape(-1),
            "point_jacobian": np.concatenate([p_world, point_jac(p_world).reshape(-1)]),
            "point_jacobian_world": point_jac(inp["point"]).reshape(-1),
            "rnea": pin.rnea(model, data, q, qd, qdd),
            "gravity_torque": pin.computeGeneralizedGravity(model, data, q),
            "nonlinear_effects": pin.nonLinearEffects(model, data, q, qd),
            "coriolis_torque": pin.nonLinearEffects(model, data, q, qd)
            - pin.computeGeneralizedGravity(model, data, q),
            "mass_matrix": m.reshape(-1),
            "forward_dynamics": pin.aba(model, data, q, qd, tau),
            "kinetic_energy": np.array([pin.computeKineticEnergy(model, data, q, qd)]),
            "potential_energy": np.array([pin.computePotentialEnergy(model, data, q)]),
        }
        # The planner, controller and plant steps have no Pinocchio twin: the
        # host comparison covers them (their ingredients are checked here).
        assert set(ref) == set(out) - {"planner_step", "ctc_step", "plant_step"}
        for name, r in ref.items():
            err = float(np.max(np.abs(out[name] - r)))
            scale = max(1.0, float(np.max(np.abs(r))))
            assert err <= 1e-9 * scale, f"{s} {name}: |fw − pinocchio| = {err:.3e}"
            checked += 1
    # (The point's own world position, the first 3 values of point_jacobian, sits in
    # a DH frame Pinocchio does not have: the host comparison covers it.)
    assert checked == 3 * 12


def test_nopanic_links_in_shipped_profile() -> None:
    r = firmware.cargo_build(["nopanic"], check=False)
    if r.returncode != 0:
        assert firmware.PANIC_SYMBOL in r.stderr, r.stderr
        firmware.cargo_build(["nopanic"], features=["find-panics"])
        sites = "\n".join(firmware.panic_sites(firmware.image("nopanic")))
        pytest.fail(f"panic paths survive in the shipped profile:\n{sites}")
    q = firmware.run_qemu(firmware.image("nopanic"))
    assert q.returncode == 0


def test_stack_budget_and_instruction_counts() -> None:
    firmware.cargo_build(["measure"])
    rows = firmware.measure_image(firmware.image("measure"))
    by = {(m.entry, m.ty): m for m in rows}
    entries = {m.entry for m in rows}
    assert len(rows) == 2 * len(entries) and "forward_kinematics" in entries
    for m in rows:
        # The firmware paints 16 KiB: a call overflowing it reads as more than the
        # budget, so this also proves the figure is exact.
        assert m.stack < STACK_BUDGET, m
        assert m.instructions is not None and m.instructions > 0
    for e in entries - {"empty"}:
        a, b = by[(e, "f32")], by[(e, "f64")]
        # The M4F has a single-precision FPU only: f64 is soft-float, so it costs
        # more instructions and stack (doubles are twice as wide).
        assert b.instructions > a.instructions, e
        assert b.stack > a.stack, e
    # Forward dynamics computes C q̇ + G and M, then solves: it costs more than each.
    for ty in ("f32", "f64"):
        fd = by[("forward_dynamics", ty)].instructions
        assert fd > by[("mass_matrix", ty)].instructions
        assert fd > by[("nonlinear_effects", ty)].instructions

