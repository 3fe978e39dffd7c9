"""The paper's scene through FMI co-simulation, against the Rust-native closed
loop as the reference.

- Both new FMUs pass `fmpy.validate_fmu` and `fmutool -check`.
- The Python master of scripts/run_paper_scenario.py (Gen3Plant + Gen3Controller
  over fmpy's FMU2Slave at 1 ms; order: the controller reads the plant's
  outputs at t, computes tau, both step) reproduces `closed_loop`
  (sim/src/bin/closed_loop.rs: same planner presets, optimiser, computed torque,
  RK4 plant, same order of operations) for APF and E-APF.
  Tolerance: the native CSV prints 10 significant digits (`%.9e`), so every
  column must agree to rtol 1e-9 (rounding is ≤ 5e-10 relative) + atol 1e-12;
  the FMU path computes the same floating-point operations, and the only
  difference is the time argument (the FMU's t_k is the master's t_{k-1} + h,
  the native loop's k·h: at most an ulp). Measured: every column within the
  CSV's own rounding (5e-10 rad in q, 5e-9 N.m in tau of up to 18 N.m).
- The closed-loop FMU (controller + plant in one) equals the two-FMU
  co-simulation to 1e-12 (same operations), at 1 ms communication steps and at
  5 ms steps (five internal 1 ms ticks, sampled every 5 ms).
- External masters, libcosim and Ecos: the SSP of scripts/write_ssp.py holds the
  system and every parameter; both masters run the two FMUs connected and the
  SSP equal to the Rust closed loop in their step-then-exchange order (and far
  from the read-then-step one), and Gen3ClosedLoop equal to the read-then-step
  loop.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")

import run_paper_scenario as rps  # noqa: E402  (scripts/run_paper_scenario.py)
from fmi_harness import Slave, names, validation_problems  # noqa: E402  (scripts/fmi_harness.py)

ROOT = Path(__file__).resolve().parent.parent

NEW_FMUS = ["Gen3Controller", "Gen3ClosedLoop"]


@pytest.fixture(scope="session")
def native(tmp_path_factory):
    """The Rust-native closed loop's CSVs and metrics (cargo run --release)."""
    out = tmp_path_factory.mktemp("native")
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "eapf-sim", "--bin", "closed_loop", "--",
                    "--out", str(out)], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    metrics = {m["run"]: m for m in json.loads((out / "metrics.json").read_text())}
    return out, metrics


@pytest.fixture(scope="module")
def cosim(fmu_dir, tmp_path_factory):
    """Co-simulation of both runs (cached for the module)."""
    work = tmp_path_factory.mktemp("cosim")
    return {name: rps.cosimulate(fmu_dir / "Gen3Plant.fmu", fmu_dir / "Gen3Controller.fmu", work / name,
                                 run["params"])
            for name, run in rps.RUNS.items()}


@pytest.mark.parametrize("model", NEW_FMUS)
def test_validators_accept_the_new_fmus(fmu_dir, model):
    assert validation_problems(fmu_dir / f"{model}.fmu") == []


def test_model_structure_declares_tau_feedthrough(fmu_dir):
    """tau depends directly on the measured state and on the obstacle inputs
    (the reactive planner steps against the current obstacles); the
    end-effector outputs on the measured state only."""
    md = fmpy.read_model_description(str(fmu_dir / "Gen3Controller.fmu"))
    by_name = {v.name: v for v in md.modelVariables}
    measured = {by_name[f"{p}[{i}]"] for p in ("q", "qd") for i in range(1, 8)}
    obstacles = {by_name[f"obstacle{k}_{w}[{i}]"] for k in range(1, 6) for w in ("position", "velocity")
                 for i in range(1, 4)}
    seen = 0
    for out in md.outputs:
        name = out.variable.name
        if name.startswith("tau["):
            assert set(out.dependencies) == measured | obstacles, name
            seen += 1
        if name.startswith("ee_position["):
            assert set(out.dependencies) == measured, name
            seen += 1
    assert seen == 10
    assert md.defaultExperiment.stepSize == "1e-3" or float(md.defaultExperiment.stepSize) == 1e-3


def native_table(native_dir, name):
    return np.genfromtxt(native_dir / f"{name}.csv", delimiter=",", names=True)


@pytest.mark.parametrize("name", list(rps.RUNS))
def test_cosimulation_matches_the_native_closed_loop(native, cosim, name):
    native_dir, native_metrics = native
    ref = native_table(native_dir, name)
    r = cosim[name]
    table = r["table"]
    cols = {c: i for i, c in enumerate(rps.csv_columns())}
    assert table.shape[0] == len(ref), "same number of 1 ms samples (T_f + 1 s, rounded up)"
    worst = {}
    for c in ref.dtype.names:
        got, want = table[:, cols[c]], ref[c]
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12, err_msg=c)
        worst[c] = float(np.max(np.abs(got - want)))
    # The run really went somewhere: reached the goal, no collision.
    m = rps.metrics(table, r["T_f"])
    nm = native_metrics[name]
    assert m["final_status"] == 2 and m["final_error"] < 1e-3 and m["min_clearance"] > 0.05
    assert m["duration"] == pytest.approx(nm["duration"], rel=1e-12)
    assert m["time_to_goal"] == pytest.approx(nm["time_to_goal"], abs=1e-9)
    for k in ("tracking_rms", "tracking_max", "peak_speed", "peak_acceleration", "peak_torque",
              "min_clearance", "final_error", "final_ee_error"):
        assert m[k] == pytest.approx(nm[k], rel=1e-7, abs=1e-12), k
    assert m["saturated_ticks"] == nm["saturated_ticks"]
    print(f"\n{name}: largest |co-sim - native| per column group: "
          f"q {max(worst[f'q_{i}'] for i in range(1, 8)):.1e} rad, "
          f"tau {max(worst[f'tau_{i}'] for i in range(1, 8)):.1e} N.m (CSV rounding 5e-10 relative)")


def run_closed_loop(fmu_dir, work, params, h, stop):
    """Gen3ClosedLoop stepped by h; rows of (t, q, qd, tau, arm_clearance) at
    every communication point, outputs read after setting nothing."""
    s = Slave(fmu_dir / "Gen3ClosedLoop.fmu", work, "closed_loop")
    try:
        s.set(params)
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        refs = s.refs(names("q") + names("qd") + names("tau") + ["min_clearance"])
        n = int(round(stop / h))
        rows = []
        for k in range(n + 1):
            rows.append([k * h] + s.fmu.getReal(refs))
            if k < n:
                s.fmu.doStep(k * h, h)
        return np.array(rows)
    finally:
        s.free()


@pytest.mark.parametrize("name", list(rps.RUNS))
def test_closed_loop_fmu_matches_the_cosimulation(fmu_dir, cosim, tmp_path, name):
    table = cosim[name]["table"]
    cols = {c: i for i, c in enumerate(rps.csv_columns())}
    pick = [cols[f"{p}_{i}"] for p in ("q", "qd", "tau") for i in range(1, 8)] + [cols["arm_clearance"]]
    want = table[:, pick]
    stop = (len(table) - 1) * rps.H
    got = run_closed_loop(fmu_dir, tmp_path / "h1", rps.RUNS[name]["params"], rps.H, stop)
    assert got.shape[0] == want.shape[0]
    diff = np.max(np.abs(got[:, 1:] - want))
    assert diff <= 1e-12, diff
    # 5 ms communication steps: five 1 ms ticks inside each; the same states
    # at every fifth millisecond.
    got5 = run_closed_loop(fmu_dir, tmp_path / "h5", rps.RUNS[name]["params"], 5 * rps.H, 6.0)
    idx = np.rint(got5[:, 0] / rps.H).astype(int)
    diff5 = np.max(np.abs(got5[:, 1:] - want[idx]))
    assert diff5 <= 1e-9, diff5
    print(f"\n{name}: closed-loop FMU vs co-simulation: {diff:.1e} (1 ms steps), {diff5:.1e} (5 ms steps)")


def test_main_job_writes_every_output(fmu_dir, tmp_path):
    """scripts/run_paper_scenario.py end to end (FMUs already built)."""
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_paper_scenario.py"), "--out", str(out),
                        "--fmus", str(fmu_dir), "--claims-scenes", "3"], capture_output=True, text=True,
                       env={**os.environ, "MPLBACKEND": "Agg"})
    assert r.returncode == 0, r.stdout + r.stderr
    for f in ["apf.csv", "eapf.csv", "metrics.md", "metrics.json"] + [
            "fig1_paths_3d.png", "fig2_joint_angles_eapf.png", "fig3_goal_distance.png", "fig4_goal_speed.png",
            "fig5_obstacle_distance.png", "fig6_obstacle_speed.png"]:
        p = out / f
        assert p.is_file() and p.stat().st_size > 1000, f
        if f.endswith(".png"):
            assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for f in ["apf.csv", "eapf.csv", "metrics.md", "fig1_paths_3d.png", "fig6_obstacle_speed.png"]:
        assert (out / "first_order" / f).stat().st_size > 1000, f
    claims = (out / "claims.md").read_text()
    assert "E-APF noticeably smoother" in claims and "1st order step (paper-best)" in claims
    rows = json.loads((out / "metrics.json").read_text())
    assert [r_["run"] for r_ in rows] == ["apf", "eapf"]
    assert [r_["paper_time"] for r_ in rows] == [2.0426, 2.1216]
    md = (out / "metrics.md").read_text()
    assert "2.0426" in md and "2.1216" in md
    assert "simulated s per wall s" in r.stdout and "µs per 1 ms tick" in r.stdout
    # The SSP, written and run in Ecos, its speed beside fmpy's.
    assert (out / "Gen3Paper.ssp").stat().st_size > 100_000
    assert r.stdout.count("Ecos over the SSP Gen3Paper.ssp") == 2, r.stdout
    for r_ in rows:
        e = r_["ssp_ecos"]
        assert e["realtime_factor"] > 0 and e["simulated_s"] == r_["cosim"]["simulated_s"]
        # One step of measurement delay moves q by about a hundredth of a radian, not more.
        assert 1e-4 < e["max_q_difference_from_fmpy"] < 0.05, e
    assert str(out) in r.stdout


# ------------------------------------------------------------ external masters
# libcosim (pip libcosimpy) and Ecos (pip ecospy) run the FMUs and the SSP of
# scripts/write_ssp.py. Both step every FMU, then exchange values (Jacobi), so
# the two-FMU runs are compared with the Rust closed loop in the same order
# (`closed_loop --order step-then-exchange`, eapf_pipeline::StepOrder):
# the controller's tau from the plant's state one step old. The closed-loop FMU
# has no connections and is compared with the default order. Tolerance: the
# native CSV's 10 significant digits (rtol 1e-9) plus an absolute floor per
# quantity (1e-12 rad, 1e-11 rad/s, 1e-10 N.m): the masters' times differ from
# k*h by ulps (Ecos adds h step by step, libcosim counts integer nanoseconds),
# which moves the reference q_d(t) and so tau by ~1e-12 N.m, and a torque of
# 1e-3 N.m is a difference of terms of ~10 N.m (measured: 5e-12 N.m at most).

import cosim_masters as cm  # noqa: E402  (scripts/cosim_masters.py)
import write_ssp  # noqa: E402  (scripts/write_ssp.py)


@pytest.fixture(scope="session")
def native_jacobi(tmp_path_factory):
    """The Rust closed loop in the step-then-exchange order."""
    out = tmp_path_factory.mktemp("native_jacobi")
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "eapf-sim", "--bin", "closed_loop", "--",
                    "--out", str(out), "--order", "step-then-exchange"], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL)
    return out


@pytest.fixture(scope="module")
def ssp(fmu_dir, tmp_path_factory):
    return write_ssp.write_ssp(fmu_dir, tmp_path_factory.mktemp("ssp") / "Gen3Paper.ssp")


def assert_state_matches(r, ref, label):
    """The master's plant state (and held torque) equals the native CSV's,
    row by row; a row the master cannot read (NaN: libcosim's q at t = 0, its
    held torque at the end) is skipped, at most one per quantity."""
    n = len(ref)
    assert len(r["t"]) == n, f"{label}: {len(r['t'])} samples, native {n}"
    worst = 0.0
    for key, atol in (("q", 1e-12), ("qd", 1e-11), ("tau", 1e-10)):
        want = np.column_stack([ref[f"{key}_{i}"] for i in range(1, 8)])
        read = ~np.isnan(r[key]).any(axis=1)
        assert np.count_nonzero(~read) <= 1, f"{label}: {key} unread at {np.count_nonzero(~read)} times"
        np.testing.assert_allclose(r[key][read], want[read], rtol=1e-9, atol=atol, err_msg=f"{label}: {key}")
        if key == "q":
            worst = float(np.max(np.abs(r[key][read] - want[read])))
    return worst


def q_distance(r, ref):
    want = np.column_stack([ref[f"q_{i}"] for i in range(1, 8)])
    return float(np.nanmax(np.abs(r["q"] - want)))


def test_ssp_archive_holds_the_system_and_the_papers_parameters(fmu_dir, ssp):
    import xml.etree.ElementTree as ET
    import zipfile

    ns = write_ssp.SSD_NS
    with zipfile.ZipFile(ssp) as z:
        assert sorted(z.namelist()) == ["SystemStructure.ssd", "resources/Gen3Controller.fmu",
                                        "resources/Gen3Plant.fmu"]
        for m in ("Gen3Plant", "Gen3Controller"):
            assert z.read(f"resources/{m}.fmu") == (fmu_dir / f"{m}.fmu").read_bytes(), m
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    assert root.tag == f"{{{ns['ssd']}}}SystemStructureDescription" and root.get("version") == "1.0"
    comps = {c.get("name"): c for c in root.iter(f"{{{ns['ssd']}}}Component")}
    assert set(comps) == {"plant", "controller"}
    conns = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in root.iter(f"{{{ns['ssd']}}}Connection")}
    want = {("plant", f"{p}[{i}]", "controller", f"{p}[{i}]") for p in ("q", "qd") for i in range(1, 8)}
    want |= {("controller", f"tau[{i}]", "plant", f"tau[{i}]") for i in range(1, 8)}
    assert conns == want
    step = root.find(f".//{{{ns['osp']}}}FixedStepAlgorithm")
    assert float(step.get("baseStepSize")) == 1e-3
    for comp, model in write_ssp.COMPONENTS.items():
        md = fmpy.read_model_description(str(fmu_dir / f"{model}.fmu"))
        declared = {v.name: v for v in md.modelVariables if v.causality == "parameter"}
        sets = {ps.get("name"): ps for ps in comps[comp].iter(f"{{{ns['ssv']}}}ParameterSet")}
        assert list(sets) == ["eapf", "apf"]  # eapf first: libcosim's default
        for set_name, ps in sets.items():
            values = {}
            for p in ps.iter(f"{{{ns['ssv']}}}Parameter"):
                (el,) = list(p)
                assert el.tag.split("}")[1] == declared[p.get("name")].type, p.get("name")
                values[p.get("name")] = el.get("value")
            assert set(values) == set(declared), f"{comp}/{set_name}: every parameter bound"
            expect = {n: v.start for n, v in declared.items()}
            if comp == "controller":
                for k, v in rps.RUNS[set_name]["params"].items():
                    expect[k] = ("true" if v else "false") if isinstance(v, bool) else v
            for n, v in expect.items():
                got = values[n]
                if declared[n].type == "Real":
                    assert float(got) == float(v), n
                else:
                    assert got == str(v), n
    # The paper's runs: E-APF gains 49 / 11.2 with gamma 0.8, APF 25 / 10 with gamma 0.
    ctrl = {ps.get("name"): {p.get("name"): list(p)[0].get("value") for p in ps.iter(f"{{{ns['ssv']}}}Parameter")}
            for ps in comps["controller"].iter(f"{{{ns['ssv']}}}ParameterSet")}
    assert (float(ctrl["eapf"]["kp"]), float(ctrl["eapf"]["kd"]), float(ctrl["eapf"]["gamma"])) == (49, 11.2, 0.8)
    assert (float(ctrl["apf"]["kp"]), float(ctrl["apf"]["kd"]), float(ctrl["apf"]["gamma"])) == (25, 10, 0)
    assert ctrl["apf"]["escape"] == "false" and ctrl["eapf"]["escape"] == "true"


MASTERS = {
    # name: (runner of the two FMUs, runner of the SSP, runner of Gen3ClosedLoop)
    "libcosim": (cm.libcosim_two_fmus, lambda ssp, run, n: cm.libcosim_ssp(ssp, n), cm.libcosim_closed_loop),
    "ecos": (cm.ecos_two_fmus, cm.ecos_ssp, cm.ecos_closed_loop),
}


@pytest.mark.parametrize("master", list(MASTERS))
@pytest.mark.parametrize("name", list(rps.RUNS))
def test_external_master_runs_the_two_fmus_one_step_behind(fmu_dir, native, native_jacobi, master, name):
    two, _, _ = MASTERS[master]
    ref = native_table(native_jacobi, name)
    r = two(fmu_dir / "Gen3Plant.fmu", fmu_dir / "Gen3Controller.fmu", rps.RUNS[name]["params"], len(ref) - 1)
    worst = assert_state_matches(r, ref, f"{master} two FMUs {name}")
    # The comparison tells the orders apart: the read-then-step loop is far off.
    off = q_distance(r, native_table(native[0], name))
    assert off > 1e-3, off
    print(f"\n{master} {name}: Gen3Plant + Gen3Controller = native step-then-exchange to {worst:.1e} rad; "
          f"{off:.4f} rad from the read-then-step loop")


SSP_RUNS = [("libcosim", "eapf"), ("ecos", "eapf"), ("ecos", "apf")]  # libcosim runs the default set


@pytest.mark.parametrize("master,name", SSP_RUNS)
def test_external_master_runs_the_ssp(fmu_dir, native_jacobi, ssp, master, name):
    _, run_ssp, _ = MASTERS[master]
    ref = native_table(native_jacobi, name)
    r = run_ssp(ssp, name, len(ref) - 1)
    worst = assert_state_matches(r, ref, f"{master} SSP {name}")
    md = fmpy.read_model_description(str(fmu_dir / "Gen3Controller.fmu"))
    goal = [float(v.start) for n in names("q_goal") for v in md.modelVariables if v.name == n]
    assert np.max(np.abs(r["q"][-1] - goal)) < 0.01, "the arm ends at the goal"
    print(f"\n{master} SSP ({name}): = native step-then-exchange to {worst:.1e} rad")


@pytest.mark.parametrize("master", list(MASTERS))
@pytest.mark.parametrize("name", list(rps.RUNS))
def test_external_master_runs_the_closed_loop_fmu_in_the_expected_order(fmu_dir, native, master, name):
    _, _, closed = MASTERS[master]
    ref = native_table(native[0], name)
    r = closed(fmu_dir / "Gen3ClosedLoop.fmu", rps.RUNS[name]["params"], len(ref) - 1)
    worst = assert_state_matches(r, ref, f"{master} Gen3ClosedLoop {name}")
    print(f"\n{master} Gen3ClosedLoop {name}: = native read-then-step to {worst:.1e} rad")
