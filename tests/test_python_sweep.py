"""``python -m eapf.sweep``: determinism on a Dask LocalCluster with worker processes
(rows equal to the serial run exactly, wall times aside), resuming after an interruption
(a real SIGINT to the command) without redoing finished tasks, the FMU backend against
the native closed loop, and the summary, plots and errors."""

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import eapf
from eapf import sweep

ROOT = Path(__file__).resolve().parent.parent


def deterministic(df):
    return df.drop(columns=[c for c in sweep.TIMING_COLUMNS if c in df]).reset_index(drop=True)


PLAN = sweep.SweepSpec(kind="plan", scenes=5, seed=4, variants=["eapf (default)", "apf+goal"],
                       grid={"field.gamma": [0.0, 0.8], "escape.seed": [7]})


@pytest.fixture(scope="module")
def serial_plan(tmp_path_factory):
    return sweep.run_sweep(PLAN, tmp_path_factory.mktemp("serial"), serial=True, progress=False)


def test_local_cluster_equals_the_serial_run_exactly(serial_plan, tmp_path):
    assert len(serial_plan) == 2 * 2 * 6 and serial_plan.attrs["ran"] == 24
    df = sweep.run_sweep(PLAN, tmp_path, workers=2, chunk=5, progress=False)
    pd.testing.assert_frame_equal(deterministic(df), deterministic(serial_plan), check_exact=True)
    # The rows are the Rust benchmark's figures: one row checked against evaluate_plan.
    row = df.iloc[7]
    scene = sweep.scenes_of(PLAN)[row["scene_index"]]
    direct = eapf.evaluate_plan(scene, sweep.planner_config(row["variant"], {
        "field.gamma": row["p.field.gamma"], "escape.seed": row["p.escape.seed"]}))
    assert row["steps"] == direct["steps"] and row["min_clearance"] == direct["min_clearance"]
    for f in ("results.parquet", "summary.md", "summary.csv", "success.png", "clearance.png",
              "vs_field_gamma.png"):
        assert (tmp_path / f).stat().st_size > 0, f
    summary = pd.read_csv(tmp_path / "summary.csv")
    assert len(summary) == 4 and set(summary["tasks"]) == {6}
    assert (summary["success_rate"] == df.groupby(["variant", "p.field.gamma"], sort=False)[
        "success"].mean().to_numpy()).all()


def test_resume_does_not_redo_finished_tasks(serial_plan, tmp_path):
    first = sweep.run_sweep(PLAN, tmp_path, serial=True, progress=False, limit=9)
    assert first.attrs["ran"] == 9 and len(first) == 9
    assert not (tmp_path / "results.parquet").exists()  # incomplete: no summary yet
    kept = first.set_index("task")["wall_ms"]
    rest = sweep.run_sweep(PLAN, tmp_path, serial=True, progress=False)
    assert rest.attrs["ran"] == 24 - 9
    # Finished rows are read back, not recomputed (their wall times are the first run's).
    assert (rest.set_index("task").loc[kept.index, "wall_ms"] == kept).all()
    pd.testing.assert_frame_equal(deterministic(rest), deterministic(serial_plan), check_exact=True)
    again = sweep.run_sweep(PLAN, tmp_path, serial=True, progress=False)
    assert again.attrs["ran"] == 0
    with pytest.raises(eapf.InvalidStateError, match="another sweep"):
        sweep.run_sweep(sweep.SweepSpec(kind="plan", scenes=2), tmp_path, serial=True)


def test_interrupted_command_resumes(tmp_path):
    """SIGINT to `python -m eapf.sweep` on a LocalCluster mid-run, then the same command:
    the second run does only what the first did not finish, and the rows equal a serial
    run."""
    out = tmp_path / "sweep"
    cmd = [sys.executable, "-m", "eapf.sweep", "closed-loop", "--scenes", "7", "--seed", "2",
           "--grid", "lambda=100,400", "--out", str(out), "--workers", "2", "--no-progress",
           "--flush-seconds", "0"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if len(list((out / "parts").glob("part-*.parquet"))) >= 2:
            break
        time.sleep(0.05)
    assert proc.poll() is None, "the sweep finished before it could be interrupted"
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "resume" in err
    done = len(sweep.read_parts(out))
    assert 2 <= done < 16
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    df = pd.read_parquet(out / "results.parquet")
    assert len(df) == 16 and df["task"].is_unique
    assert len(sweep.read_parts(out)) == 16
    spec = sweep.SweepSpec(kind="closed-loop", scenes=7, seed=2, grid={"lambda": [100, 400]})
    serial = sweep.run_sweep(spec, tmp_path / "serial", serial=True, progress=False)
    pd.testing.assert_frame_equal(deterministic(df), deterministic(serial), check_exact=True)
    # A row is the closed loop's own figures (the paper scene, λ = 100).
    paper = df[(df["scene"] == "paper") & (df["p.lambda"] == 100)].iloc[0]
    direct = eapf.closed_loop(eapf.paper_scene(), options={"lambda": 100.0})["metrics"]
    assert paper["duration"] == direct["duration"] and paper["success"]
    assert paper["tracking_rms"] == direct["tracking_rms"]


def test_fmu_backend_equals_the_native_closed_loop(fmu_dir):
    # The classic APF stalls on the paper's scene (docs/e-apf.md): both backends report it.
    spec_args = dict(kind="closed-loop", scenes=1, seed=1, variants=["eapf (default)", "apf"],
                     grid={"payload_mass": [0.0, 0.1]})
    native = sweep.run_sweep(sweep.SweepSpec(**spec_args, backend="native"),
                             fmu_dir.parent / "sweep-native-test", serial=True, progress=False)
    fmu = sweep.run_sweep(sweep.SweepSpec(**spec_args, backend="fmu"),
                          fmu_dir.parent / "sweep-fmu-test", serial=True, progress=False,
                          fmu_path=fmu_dir / "Gen3ClosedLoop.fmu")
    assert len(native) == len(fmu) == 8
    for col in ("duration", "tracking_rms", "tracking_max", "peak_torque", "min_clearance",
                "final_error", "peak_speed", "saturated_ticks"):
        a, b = native[col].to_numpy(float), fmu[col].to_numpy(float)
        ok = np.isclose(a, b, rtol=1e-9, atol=1e-12) | (np.isnan(a) & np.isnan(b))
        assert ok.all(), (col, a, b)
    assert (native["status"] == fmu["status"]).all()
    assert native["status"].tolist().count("planning_failed") == 4


@pytest.fixture(autouse=True)
def _clean_fmu_sweeps(request):
    yield
    if "fmu_dir" in request.fixturenames:
        import shutil
        d = request.getfixturevalue("fmu_dir").parent
        for name in ("sweep-native-test", "sweep-fmu-test"):
            shutil.rmtree(d / name, ignore_errors=True)


def test_grid_parsing_and_bad_sweeps(tmp_path):
    assert sweep.parse_grid(["field.k_r=0.01,0.02", "goal_factor.enabled=true,false",
                             "escape.seed=3"]) == {
        "field.k_r": [0.01, 0.02], "goal_factor.enabled": [True, False], "escape.seed": [3]}
    with pytest.raises(eapf.OutOfRangeError):
        sweep.parse_grid(["k_r"])
    with pytest.raises(eapf.OutOfRangeError, match="unknown variant"):
        sweep.SweepSpec(variants=["rrt*"]).validate()
    with pytest.raises(eapf.OutOfRangeError, match="unknown planner option"):
        sweep.SweepSpec(grid={"field.kr": [1.0]}).validate()
    with pytest.raises(eapf.OutOfRangeError, match="closed-loop parameter"):
        sweep.SweepSpec(kind="plan", grid={"lambda": [1.0]}).validate()
    with pytest.raises(eapf.OutOfRangeError):
        sweep.SweepSpec(kind="plan", backend="fmu").validate()
    r = subprocess.run([sys.executable, "-m", "eapf.sweep", "plan", "--out", str(tmp_path / "x"),
                        "--grid", "field.gamma=2.0", "--serial"], cwd=ROOT, capture_output=True,
                       text=True)
    assert r.returncode == 2 and "gamma" in r.stderr
    # A grid point the planner refuses at run time is a row with status, not a crash.
    spec = sweep.SweepSpec(kind="closed-loop", scenes=0, grid={"kp": [-1.0]})
    df = sweep.run_sweep(spec, tmp_path / "bad", serial=True, progress=False)
    assert df["status"].tolist() == ["error"] and "OutOfRange" in df["error"][0]
    assert json.loads((tmp_path / "bad" / "sweep.json").read_text())["spec"]["grid"] == {"kp": [-1.0]}


def test_fmu_slots_carry_any_shape_and_orientation(fmu_dir):
    """A scene with a tilted cylinder, a rotated box and a tilted capsule: the FMU closed
    loop (obstacle slots set from the shapes) equals the native one."""
    from scipy.spatial.transform import Rotation

    from eapf import fmu as fmu_loop

    paper = eapf.paper_scene()
    rot = Rotation.from_euler("xyz", [0.3, -0.2, 0.7]).as_matrix()
    obstacles = [eapf.Obstacle.cylinder([0.0, 0.7, 0.9], [0.2, 0.1, 1.0], 0.075, 0.075),
                 eapf.Obstacle.box([0.0, 0.3, 1.0], [0.08, 0.06, 0.1], rotation=rot),
                 eapf.Obstacle.capsule([-0.35, 0.1, 1.05], [-0.25, 0.12, 1.15], 0.08),
                 eapf.Obstacle.sphere([0.6, -0.6, 0.3], 0.05, velocity=[0.0, 0.01, 0.0])]
    scene = eapf.Scene(paper.start, paper.goal, obstacles, name="tilted")
    native = eapf.closed_loop(scene)["metrics"]
    got = fmu_loop.closed_loop((fmu_dir / "Gen3ClosedLoop.fmu").read_bytes(), scene)
    for key in ("duration", "tracking_rms", "peak_torque", "min_clearance", "final_error"):
        assert got[key] == pytest.approx(native[key], rel=1e-9, abs=1e-12), key
