"""The Gen3Plant FMU as an importer sees it: archive layout, both validators,
reproducible packing, and simulations with fmpy compared with Pinocchio
(Kinova's URDF, core/tests/data/gen3_7dof.urdf) as independent truth.

Tolerances:
- gravity compensation (tau = G(q0) from Pinocchio, qd0 = 0): |q - q0| < 1e-6 rad
  over 0.5 s. Our model matches Pinocchio's G to ~1e-9 N.m; the residual
  acceleration grows at most ~e^(5 t) on an unstable pose, far below 1e-6.
- zero torque vs scipy DOP853 on Pinocchio's ABA (rtol 1e-12), 0.5 s of a fast
  fall: 1e-6 rad / 1e-4 rad/s at max_step 1 ms (measured 3.8e-7, 3.2e-5), 1e-8 rad
  at 0.25 ms (measured 1.6e-9), and the ratio of the two is RK4's 4^4 = 256
  (accepted 100..500): the only difference from the reference is RK4's own error.
"""

import hashlib
import re
import subprocess
import sys
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
pin = pytest.importorskip("pinocchio")
from fmpy import simulate_fmu  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from fmi_harness import DOF, names, validation_problems  # noqa: E402  (scripts/fmi_harness.py)

Q0 = np.array([0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2])
QD0 = np.array([0.2, -0.1, 0.3, 0.0, 0.4, -0.2, 0.5])


@pytest.fixture(scope="module")
def plant_fmu(fmu_dir):
    return fmu_dir / "Gen3Plant.fmu"


@pytest.fixture(scope="module")
def pin_model(repo_root):
    """Pinocchio model of Kinova's URDF with continuous joints read as revolute
    (nq = 7, same angles; limits play no part in the dynamics)."""
    text = (repo_root / "core" / "tests" / "data" / "gen3_7dof.urdf").read_text()
    model = pin.buildModelFromXML(text.replace('type="continuous"', 'type="revolute"'))
    assert model.nq == DOF
    return model, model.createData()


def start_values(q0, qd0):
    sv = {f"q0[{i + 1}]": float(x) for i, x in enumerate(q0)}
    sv.update({f"qd0[{i + 1}]": float(x) for i, x in enumerate(qd0)})
    return sv


def test_validators_accept_the_fmu(plant_fmu):
    assert validation_problems(plant_fmu) == []


def test_archive_layout_and_documentation(plant_fmu):
    with zipfile.ZipFile(plant_fmu) as z:
        names_ = z.namelist()
        assert names_ == sorted(names_)
        assert "modelDescription.xml" in names_
        assert "binaries/linux64/Gen3Plant.so" in names_
        assert {i.date_time for i in z.infolist()} == {(1980, 1, 1, 0, 0, 0)}
        md = ET.fromstring(z.read("modelDescription.xml"))
        doc = z.read("documentation/_main.html").decode()
        assert "<svg" in z.read("documentation/diagram.svg").decode()
    assert md.find("CoSimulation").get("modelIdentifier") == "Gen3Plant"
    assert md.find("ModelExchange").get("modelIdentifier") == "Gen3Plant"
    variables = [v.get("name") for v in md.iter("ScalarVariable")]
    assert len(variables) > 40
    # The documentation lists every variable (arrays by their name).
    for v in variables:
        base = re.sub(r"\[\d+\]", "", v)
        assert f"<code>{base}</code>" in doc, v
    # ModelStructure: outputs depend on no input (no direct feedthrough).
    outputs = md.find("ModelStructure/Outputs")
    assert all(u.get("dependencies") == "" for u in outputs)


def fmi_header_functions(version):
    """The function names of fmpy's official fmi2/fmi3 headers."""
    c_code = Path(fmpy.__file__).parent / "c-code"
    text = (c_code / f"fmi{version}FunctionTypes.h").read_text()
    return sorted(set(re.findall(rf"\bfmi{version}(\w+)TYPE\s*\(", text)))


def test_fmi3_archive_layout(fmu_dir):
    """FMI 3.0 archives: platform-tuple binary folders, documentation/index.html,
    the same library as the FMI 2.0 archive."""
    for ident in ("Gen3Plant", "Gen3Controller", "Gen3ClosedLoop"):
        with zipfile.ZipFile(fmu_dir / "fmi3" / f"{ident}.fmu") as z3, \
                zipfile.ZipFile(fmu_dir / f"{ident}.fmu") as z2:
            n = z3.namelist()
            assert n == sorted(n)
            assert f"binaries/x86_64-linux/{ident}.so" in n
            assert "documentation/index.html" in n and "documentation/diagram.svg" in n
            md = ET.fromstring(z3.read("modelDescription.xml"))
            assert md.get("fmiVersion") == "3.0"
            assert md.find("CoSimulation").get("modelIdentifier") == ident
            assert (md.find("ModelExchange") is not None) == (ident == "Gen3Plant")
            assert z3.read(f"binaries/x86_64-linux/{ident}.so") == z2.read(f"binaries/linux64/{ident}.so")
            if f"binaries/win64/{ident}.dll" in z2.namelist():
                assert z3.read(f"binaries/x86_64-windows/{ident}.dll") == \
                    z2.read(f"binaries/win64/{ident}.dll")


def test_exports_every_fmi2_and_fmi3_function(plant_fmu, tmp_path):
    """The library defines every function of fmi2Functions.h (44: common,
    co-simulation, model exchange) and fmi3Functions.h (75) and no other
    fmi* symbol."""
    with zipfile.ZipFile(plant_fmu) as z:
        z.extract("binaries/linux64/Gen3Plant.so", tmp_path)
    so = tmp_path / "binaries/linux64/Gen3Plant.so"
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True,
                         check=True).stdout
    for v, n in (("2", 44), ("3", 75)):
        exported = sorted(set(re.findall(rf" T fmi{v}(\w+)", out)))
        assert exported == fmi_header_functions(v), v
        assert len(exported) == n


def test_packing_is_reproducible(repo_root, fmu_dir, tmp_path):
    """Packing the same library twice gives byte-identical archives."""
    lib = tmp_path / "lib.so"
    extra = []
    with zipfile.ZipFile(fmu_dir / "Gen3Plant.fmu") as z:
        lib.write_bytes(z.read("binaries/linux64/Gen3Plant.so"))
        if "binaries/win64/Gen3Plant.dll" in z.namelist():
            dll = tmp_path / "lib.dll"
            dll.write_bytes(z.read("binaries/win64/Gen3Plant.dll"))
            extra = ["--win64-lib", str(dll)]
    digests = []
    for run in ("a", "b"):
        out = tmp_path / run
        subprocess.run([sys.executable, str(repo_root / "scripts/package_fmu.py"), "--lib", str(lib),
                        *extra, "--docs", str(fmu_dir / "docs"), "--md", str(repo_root / "modelDescription"),
                        "--out", str(out)], check=True, capture_output=True)
        digests.append(hashlib.sha256((out / "Gen3Plant.fmu").read_bytes()).hexdigest())
    assert digests[0] == digests[1]
    assert digests[0] == hashlib.sha256((fmu_dir / "Gen3Plant.fmu").read_bytes()).hexdigest()


def test_every_fmu_ships_a_win64_binary_with_every_function(fmu_dir, tmp_path):
    """With MinGW installed (scripts/setup.sh), each .fmu also carries
    binaries/win64/<id>.dll: a PE DLL exporting the 44 FMI 2.0 and 75 FMI 3.0
    functions and importing only Windows system DLLs (nothing an importer
    would miss). It is not loaded here (no Windows); the Linux binary carries
    the behaviour tests."""
    import shutil
    objdump = shutil.which("x86_64-w64-mingw32-objdump")
    if objdump is None:
        pytest.skip("MinGW not installed (scripts/setup.sh installs it)")
    system = {"kernel32.dll", "msvcrt.dll", "ntdll.dll", "userenv.dll", "ws2_32.dll",
              "bcryptprimitives.dll", "api-ms-win-core-synch-l1-2-0.dll", "advapi32.dll"}
    fmus = sorted(fmu_dir.glob("*.fmu"))
    assert len(fmus) >= 3
    for fmu in fmus:
        with zipfile.ZipFile(fmu) as z:
            ident = fmu.stem
            name = f"binaries/win64/{ident}.dll"
            assert name in z.namelist(), f"{fmu.name} has no {name}"
            dll = tmp_path / f"{ident}.dll"
            dll.write_bytes(z.read(name))
        info = subprocess.run([objdump, "-p", str(dll)], capture_output=True, text=True, check=True).stdout
        assert "PE32+" in info or "pei-x86-64" in info
        for v in ("2", "3"):
            exported = sorted(set(re.findall(rf"\bfmi{v}([A-Za-z0-9]+)\b", info)))
            assert exported == fmi_header_functions(v), (v, exported)
        imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", info)}
        assert imports <= system, imports - system


def test_gravity_compensation_holds_the_arm(plant_fmu, pin_model):
    model, data = pin_model
    g = pin.computeGeneralizedGravity(model, data, Q0)
    inputs = np.zeros(2, dtype=[("time", np.float64)] + [(n, np.float64) for n in names("tau")])
    inputs["time"] = [0.0, 1.0]
    for i, n in enumerate(names("tau")):
        inputs[n] = g[i]
    res = simulate_fmu(str(plant_fmu), stop_time=0.5, output_interval=0.01, input=inputs,
                       start_values=start_values(Q0, np.zeros(DOF)),
                       output=names("q") + names("qd"))
    q = np.column_stack([res[n] for n in names("q")])
    qd = np.column_stack([res[n] for n in names("qd")])
    assert len(res) == 51
    assert np.abs(q - Q0).max() < 1e-6
    assert np.abs(qd).max() < 1e-5
    # Without compensation it falls: the check is not vacuous.
    res0 = simulate_fmu(str(plant_fmu), stop_time=0.5, output_interval=0.01,
                        start_values=start_values(Q0, np.zeros(DOF)), output=names("q"))
    assert np.abs(np.column_stack([res0[n] for n in names("q")]) - Q0).max() > 0.05


def test_zero_torque_matches_pinocchio_aba_with_scipy(plant_fmu, pin_model):
    """The falling arm (zero torque) against Pinocchio's ABA integrated by
    scipy's DOP853 (rtol 1e-12): with the fixed-step RK4 (integrator 1) the
    FMU's error is RK4's own, shown by its fourth-order convergence as
    max_step goes from 1 ms to 0.25 ms. (The default error-controlled
    integrator splits some of these substeps, so its error does not scale
    as h^4; its accuracy is tests/test_plant_friction.py's business.)"""
    model, data = pin_model
    t_end = 0.5

    def f(_t, x):
        q, v = x[:DOF], x[DOF:]
        return np.concatenate([v, pin.aba(model, data, q, v, np.zeros(DOF))])

    errors = {}
    for max_step in (1e-3, 2.5e-4):
        sv = start_values(Q0, QD0)
        sv["max_step"] = max_step
        sv["integrator"] = 1
        res = simulate_fmu(str(plant_fmu), stop_time=t_end, output_interval=0.01, start_values=sv,
                           output=names("q") + names("qd") + names("ee_position", 3)
                           + names("ee_velocity", 3))
        sol = solve_ivp(f, (0.0, t_end), np.concatenate([Q0, QD0]), method="DOP853", rtol=1e-12,
                        atol=1e-12, t_eval=res["time"])
        assert sol.success
        q = np.column_stack([res[n] for n in names("q")])
        qd = np.column_stack([res[n] for n in names("qd")])
        errors[max_step] = (np.abs(q - sol.y[:DOF].T).max(), np.abs(qd - sol.y[DOF:].T).max())
        assert np.abs(q[-1] - Q0).max() > 0.1  # it moved (fell several radians)
        # End-effector position and velocity against Pinocchio's FK and frame velocity.
        ee = model.getFrameId("end_effector_link")
        for k in (0, len(res) // 2, len(res) - 1):
            pin.forwardKinematics(model, data, q[k], qd[k])
            pin.updateFramePlacements(model, data)
            p = data.oMf[ee].translation
            v = pin.getFrameVelocity(model, data, ee, pin.LOCAL_WORLD_ALIGNED).linear
            got_p = np.array([res[n][k] for n in names("ee_position", 3)])
            got_v = np.array([res[n][k] for n in names("ee_velocity", 3)])
            assert np.abs(got_p - p).max() < 1e-9
            assert np.abs(got_v - v).max() < 1e-9
    (eq1, ev1), (eq4, ev4) = errors[1e-3], errors[2.5e-4]
    print(f"\nzero torque, 0.5 s: max |q - ref| = {eq1:.2e} rad at 1 ms, {eq4:.2e} rad at 0.25 ms "
          f"(ratio {eq1 / eq4:.0f}, RK4 predicts 256); max |qd - ref| = {ev1:.2e}, {ev4:.2e} rad/s")
    assert eq1 < 1e-6 and ev1 < 1e-4
    assert eq4 < 1e-8 and ev4 < 1e-6
    assert 100 < eq1 / eq4 < 500
