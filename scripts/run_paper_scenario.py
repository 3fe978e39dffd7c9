#!/usr/bin/env python3
"""The paper's scene (Section VI) for APF and E-APF through FMI co-simulation.

Builds the FMUs (scripts/build_fmus.sh), then for each method connects the
Gen3Plant FMU and the Gen3Controller FMU over fmpy's low-level FMU2Slave at
1 ms and writes under one output folder (default out/):

    apf.csv, eapf.csv        time series (the columns of the Rust-native
                             closed loop's CSV, plus status)
    metrics.md, metrics.json T_f, time to the goal tolerance, tracking error,
                             peaks, clearance, beside the paper's times
    fig1_paths_3d.png ... fig6_obstacle_speed.png   the paper's six figures
    first_order/             the same (CSVs, metrics, six figures) for the
                             first-order reading that reproduces the paper
                             best (docs/e-apf.md §0, §1.2)
    claims.md, claims.json   every claim of the paper against every planner
                             reading (the paper_claims program; docs/claims.md
                             is its committed output)
    Gen3Paper.ssp            the SSP of plant + controller (scripts/write_ssp.py),
                             run in Ecos (pip ecospy) too: its speed is printed
                             beside fmpy's

Order of operations at every communication point t_k = k h (the same as the
Rust-native loop eapf_pipeline::track, so both agree to rounding):

    1. read the plant's outputs q(t_k), qd(t_k)
    2. set them as the controller's inputs; read tau(t_k) and the other
       controller outputs (computed on that read: direct feedthrough)
    3. set tau on the plant
    4. controller.doStep(t_k, h), plant.doStep(t_k, h)

The run lasts T_f + 1 s (T_f read from the controller after initialisation),
like the native loop. Prints the output folder, the co-simulation speed
(simulated seconds per wall second) and the FMUs' own microseconds per step.

Usage: run_paper_scenario.py [--out DIR] [--skip-build] [--no-plots] [--claims-scenes N]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from fmi_harness import DOF, Slave, names  # scripts/fmi_harness.py

ROOT = Path(__file__).resolve().parent.parent
H = 1e-3  # communication step: the paper's 1 ms control loop
SETTLE = 1.0  # s simulated after T_f (eapf_pipeline::ClosedLoopConfig default)
GOAL_TOLERANCE = 0.01  # rad, ‖q − q_g‖∞ (ClosedLoopConfig default)

# The paper's reported times (Section VI): APF 2.0426 s, E-APF 2.1216 s.
PAPER_TIME = {"apf": 2.0426, "eapf": 2.1216}

# The two runs of the native `closed_loop` binary (sim/src/bin/closed_loop.rs):
# APF = classic field (γ = 0) + goal-distance factor, no escape, paper APF gains
# K_p 25, K_d 10; E-APF = the project default, paper E-APF gains 49 / 11.2.
RUNS = {
    "apf": {"label": "APF (classic + goal factor)",
            "params": {"gamma": 0.0, "goal_factor": True, "escape": False, "kp": 25.0, "kd": 10.0}},
    "eapf": {"label": "E-APF",
             "params": {"gamma": 0.8, "goal_factor": True, "escape": True, "kp": 49.0, "kd": 11.2}},
}

# The first-order reading that reproduces the paper best
# (eapf_core::planner::PlannerConfig::first_order_step_apf / _eapf): normalised
# 0.01 rad joint step, joint attraction, goal factor, k_r = 0.1
# (first_order::FIRST_ORDER_K_R), attractive velocity term per tick with the
# consistent sign, no escape; the paper's controller gains.
FIRST_ORDER = {"scheme": 1, "k_r": 0.1, "goal_factor": True, "escape": False}
RUNS_FIRST_ORDER = {
    "apf": {"label": "APF, first-order step",
            "params": {**FIRST_ORDER, "gamma": 0.0, "kp": 25.0, "kd": 10.0}},
    "eapf": {"label": "E-APF, first-order step (paper-best reading)",
             "params": {**FIRST_ORDER, "gamma": 0.8, "kp": 49.0, "kd": 11.2}},
}


# Controller outputs recorded each step, and the CSV column each becomes
# (the native CSV's names: pipeline/src/closed_loop.rs write_csv).
CTRL_REAL = (names("tau") + names("q_d") + names("qd_d") + names("qdd_d") + names("ee_position", 3)
             + names("ee_velocity", 3) + ["goal_distance", "goal_speed", "obstacle_distance", "obstacle_speed",
                                          "min_clearance", "goal_error", "T_f"])
CTRL_INT = ["saturated", "status", "closest_obstacle"]


def csv_columns():
    cols = ["t"]
    for name in ["q", "qd", "q_des", "qd_des", "qdd_des", "tau"]:
        cols += [f"{name}_{i}" for i in range(1, DOF + 1)]
    for name in ["ee", "ee_velocity"]:
        cols += [f"{name}_{c}" for c in "xyz"]
    cols += ["ee_goal_distance", "ee_goal_speed", "ee_obstacle_distance", "ee_obstacle_speed",
             "arm_clearance", "saturated", "status", "closest_obstacle", "goal_error"]
    return cols


def to_table(t, q, qd, real, ints):
    """Rows in the CSV column order from the recorded arrays."""
    c = {n: real[:, i] for i, n in enumerate(CTRL_REAL)}
    k = {n: ints[:, i] for i, n in enumerate(CTRL_INT)}
    cols = [t] + [q[:, i] for i in range(DOF)] + [qd[:, i] for i in range(DOF)]
    for p in ["q_d", "qd_d", "qdd_d", "tau"]:
        cols += [c[f"{p}[{i}]"] for i in range(1, DOF + 1)]
    cols += [c[f"ee_position[{i}]"] for i in range(1, 4)] + [c[f"ee_velocity[{i}]"] for i in range(1, 4)]
    cols += [c["goal_distance"], c["goal_speed"], c["obstacle_distance"], c["obstacle_speed"],
             c["min_clearance"], k["saturated"], k["status"], k["closest_obstacle"], c["goal_error"]]
    return np.column_stack(cols)


def cosimulate(plant_fmu, controller_fmu, workdir, controller_params=None, plant_params=None,
               h=H, settle=SETTLE, stop_time=None):
    """Plant + controller co-simulation (order in the module docstring).

    Returns a dict: `table` (rows in csv_columns() order), `T_f`, timing
    figures, and the controller's log messages. Runs T_f + settle (rounded
    up to whole steps, as the native loop) unless `stop_time` is given."""
    workdir = Path(workdir)
    plant = Slave(plant_fmu, workdir / "plant", "plant")
    ctrl = Slave(controller_fmu, workdir / "controller", "controller")
    try:
        q_ref, qd_ref = plant.refs(names("q")), plant.refs(names("qd"))
        tau_in = plant.refs(names("tau"))
        cq_in, cqd_in = ctrl.refs(names("q")), ctrl.refs(names("qd"))
        c_real, c_int = ctrl.refs(CTRL_REAL), ctrl.refs(CTRL_INT)
        if plant_params:
            plant.set(plant_params)
        if controller_params:
            ctrl.set(controller_params)
        for s in (plant, ctrl):
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()
        y = plant.fmu.getReal(q_ref + qd_ref)
        ctrl.fmu.setReal(cq_in + cqd_in, y)
        t_plan = time.perf_counter()
        for s in (plant, ctrl):
            s.fmu.exitInitializationMode()  # the controller plans and optimises here
        t_plan = time.perf_counter() - t_plan
        t_f = ctrl.fmu.getReal([ctrl.vr["T_f"]])[0]
        n = int(round(stop_time / h)) if stop_time is not None else math.ceil((t_f + settle) / h)
        ts = np.empty(n + 1)
        Y = np.empty((n + 1, 2 * DOF))
        R = np.empty((n + 1, len(c_real)))
        I = np.empty((n + 1, len(c_int)), dtype=np.int64)
        t_ctrl_out = t_ctrl_step = t_plant_step = 0.0
        clock = time.perf_counter
        wall0 = clock()
        for k in range(n + 1):
            t = k * h
            y = plant.fmu.getReal(q_ref + qd_ref)            # 1. plant outputs at t
            ctrl.fmu.setReal(cq_in + cqd_in, y)                # 2. controller inputs
            a = clock()
            u = ctrl.fmu.getReal(c_real)                       #    tau(t) computed here
            t_ctrl_out += clock() - a
            ts[k] = t
            Y[k] = y
            R[k] = u
            I[k] = ctrl.fmu.getInteger(c_int)
            if k == n:
                break
            plant.fmu.setReal(tau_in, u[:DOF])                 # 3. tau to the plant
            a = clock()
            ctrl.fmu.doStep(t, h)                              # 4. both step
            b = clock()
            plant.fmu.doStep(t, h)
            c = clock()
            t_ctrl_step += b - a
            t_plant_step += c - b
        wall = clock() - wall0
        table = to_table(ts, Y[:, :DOF], Y[:, DOF:], R, I)
        return {
            "table": table, "T_f": t_f, "steps": n, "wall": wall, "planning_wall": t_plan,
            "controller_us_per_step": 1e6 * (t_ctrl_out + t_ctrl_step) / max(n, 1),
            "controller_output_us": 1e6 * t_ctrl_out / max(n, 1),
            "controller_dostep_us": 1e6 * t_ctrl_step / max(n, 1),
            "plant_us_per_step": 1e6 * t_plant_step / max(n, 1),
            "messages": ctrl.messages + plant.messages,
        }
    finally:
        ctrl.free()
        plant.free()


def metrics(table, t_f, goal_tolerance=GOAL_TOLERANCE):
    """The native loop's LoopMetrics (pipeline/src/closed_loop.rs) from a table."""
    cols = {n: i for i, n in enumerate(csv_columns())}
    col = lambda p: table[:, [cols[f"{p}_{i}"] for i in range(1, DOF + 1)]]  # noqa: E731
    t = table[:, cols["t"]]
    q, qd, qdes, qdd_des, tau = col("q"), col("qd"), col("q_des"), col("qdd_des"), col("tau")
    err = table[:, cols["goal_error"]]
    inside = err < goal_tolerance
    # First time after which the error stays below the tolerance.
    if inside[-1]:
        outside = np.nonzero(~inside)[0]
        time_to_goal = float(t[outside[-1] + 1]) if len(outside) else float(t[0])
    else:
        time_to_goal = float("nan")
    e = qdes - q
    return {
        "duration": float(t_f),
        "time_to_goal": time_to_goal,
        "tracking_rms": float(np.sqrt(np.mean(np.sum(e * e, axis=1)))),
        "tracking_max": float(np.max(np.abs(e))),
        "peak_speed": float(np.max(np.abs(qd))),
        "peak_acceleration": float(np.max(np.abs(qdd_des))),
        "peak_torque": float(np.max(np.abs(tau))),
        "min_clearance": float(np.min(table[:, cols["arm_clearance"]])),
        "saturated_ticks": int(np.count_nonzero(table[:, cols["saturated"]])),
        "final_error": float(err[-1]),
        "final_ee_error": float(table[-1, cols["ee_goal_distance"]]),
        "final_status": int(table[-1, cols["status"]]),
    }


def write_csv(path, table):
    cols = csv_columns()
    ints = {"saturated", "status", "closest_obstacle"}
    fmt = ["%.6f"] + ["%d" if c in ints else "%.9e" for c in cols[1:]]
    np.savetxt(path, table, delimiter=",", header=",".join(cols), comments="", fmt=fmt)


def metrics_markdown(rows):
    out = ["# The paper's scene through FMI co-simulation (Gen3Plant + Gen3Controller, 1 ms)", "",
           "| run | T_f (s) | time to goal (s) | paper (s) | tracking RMS / max (rad) | peak q̇ (rad/s) "
           "| peak q̈_d (rad/s²) | peak τ (N·m) | min clearance (m) | saturated ticks | final err (rad / m) |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        m = r["metrics"]
        out.append(f"| {r['label']} | {m['duration']:.4f} | {m['time_to_goal']:.4f} | {r['paper_time']} | "
                   f"{m['tracking_rms']:.2e} / {m['tracking_max']:.2e} | {m['peak_speed']:.3f} | "
                   f"{m['peak_acceleration']:.3f} | {m['peak_torque']:.2f} | {m['min_clearance']:.4f} | "
                   f"{m['saturated_ticks']} | {m['final_error']:.1e} / {m['final_ee_error']:.1e} |")
    out += ["",
            "T_f is the optimised trajectory's duration (minimum jerk + λ T_f, λ = 100, limits ±10 rad/s, "
            "±50 rad/s²); \"time to goal\" is the first time after which the tracked arm stays within "
            f"‖q − q_g‖∞ < {GOAL_TOLERANCE} rad. The paper does not say which of the two its times are. "
            "The paper's k_r = 10 stalls every variant on this scene, so both runs use the project's "
            "rebalanced k_r = 0.02 (eapf_core::field::PROJECT_K_R), and the classic APF needs the "
            "goal-distance factor to reach the goal at all: the times are not expected to equal the paper's.",
            ""]
    return "\n".join(out)


def closed_loop_tick_cost(closed_loop_fmu, workdir, params=None, seconds=3):
    """The FMUs' own cost without a master: Gen3ClosedLoop takes 1000 control
    ticks (controller + plant at 1 ms) inside one 1 s doStep; returns µs per
    tick and the planning wall time at initialisation."""
    s = Slave(closed_loop_fmu, Path(workdir) / "closed_loop", "closed_loop")
    try:
        if params:
            s.set(params)
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        a = time.perf_counter()
        for k in range(seconds):
            s.fmu.doStep(float(k), 1.0)
        return 1e6 * (time.perf_counter() - a) / (seconds * 1000)
    finally:
        s.free()


def build_fmus():
    env = {**os.environ, "PYTHON": sys.executable}
    subprocess.run([str(ROOT / "scripts" / "build_fmus.sh")], cwd=ROOT, env=env, check=True,
                   stdout=subprocess.DEVNULL)
    return ROOT / "build" / "fmus"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=Path("out"))
    ap.add_argument("--fmus", type=Path, default=None, help="use the FMUs in this folder (implies --skip-build)")
    ap.add_argument("--skip-build", action="store_true")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--claims-scenes", type=int, default=100,
                    help="random scenes of the claims table's benchmark (paper_claims --scenes)")
    a = ap.parse_args()
    out = a.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    if a.fmus is not None:
        fmus = a.fmus.resolve()
    elif a.skip_build:
        fmus = ROOT / "build" / "fmus"
    else:
        print("building the FMUs (scripts/build_fmus.sh) ...", flush=True)
        fmus = build_fmus()
    rows, runs = [], {}
    tmp = tempfile.TemporaryDirectory(prefix="eapf_fmus_")  # extracted FMUs, removed at exit
    work = Path(tmp.name)
    for name, run in RUNS.items():
        r = cosimulate(fmus / "Gen3Plant.fmu", fmus / "Gen3Controller.fmu", work / name, run["params"])
        write_csv(out / f"{name}.csv", r["table"])
        m = metrics(r["table"], r["T_f"])
        runs[name] = r
        sim_s = r["steps"] * H
        rows.append({"run": name, "label": run["label"], "paper_time": PAPER_TIME[name], "metrics": m,
                     "parameters": run["params"],
                     "cosim": {"simulated_s": sim_s, "wall_s": r["wall"], "realtime_factor": sim_s / r["wall"],
                               "planning_wall_s": r["planning_wall"],
                               "controller_us_per_step": r["controller_us_per_step"],
                               "controller_output_us": r["controller_output_us"],
                               "controller_dostep_us": r["controller_dostep_us"],
                               "plant_us_per_step": r["plant_us_per_step"]}})
        for s, _, msg in r["messages"]:
            print(f"  [{name}] FMU log (status {s}): {msg}")
    (out / "metrics.json").write_text(json.dumps(rows, indent=2) + "\n")
    md = metrics_markdown(rows)
    (out / "metrics.md").write_text(md)
    print(md)
    if not a.no_plots:
        from plot_paper_figures import plot_all
        figs = plot_all({n: out / f"{n}.csv" for n in RUNS}, out)
    else:
        figs = []
    # The same scene through the SSP (scripts/write_ssp.py) in an external master,
    # Ecos: it steps every FMU, then exchanges (one step of measurement delay, see
    # fmu/README.md "Stepping order"), so its q differs from fmpy's by that delay.
    ssp = None
    try:
        import cosim_masters
        import write_ssp
        ssp = write_ssp.write_ssp(fmus, out / "Gen3Paper.ssp")
        for row in rows:
            name = row["run"]
            n = runs[name]["steps"]
            e = cosim_masters.ecos_ssp(ssp, name, n)
            q_fmpy = runs[name]["table"][:, 1:1 + DOF]
            row["ssp_ecos"] = {"simulated_s": n * H, "wall_s": e["wall"], "realtime_factor": n * H / e["wall"],
                               "max_q_difference_from_fmpy": float(np.max(np.abs(e["q"] - q_fmpy))),
                               "final_error": float(np.max(np.abs(e["q"][-1] - q_fmpy[-1])))}
    except ImportError as err:  # ecospy missing: the fmpy results stand alone
        print(f"SSP run in Ecos skipped: {err}")
    tick = {n: closed_loop_tick_cost(fmus / "Gen3ClosedLoop.fmu", work / f"tick_{n}", RUNS[n]["params"])
            for n in RUNS}
    for row in rows:
        row["cosim"]["closed_loop_fmu_us_per_tick"] = tick[row["run"]]
    (out / "metrics.json").write_text(json.dumps(rows, indent=2) + "\n")
    # The first-order reading that reproduces the paper best: same runs, same outputs.
    fo_out = out / "first_order"
    fo_out.mkdir(exist_ok=True)
    fo_rows = []
    for name, run in RUNS_FIRST_ORDER.items():
        r = cosimulate(fmus / "Gen3Plant.fmu", fmus / "Gen3Controller.fmu", work / f"fo_{name}", run["params"])
        write_csv(fo_out / f"{name}.csv", r["table"])
        fo_rows.append({"run": name, "label": run["label"], "paper_time": PAPER_TIME[name],
                        "metrics": metrics(r["table"], r["T_f"]), "parameters": run["params"]})
    (fo_out / "metrics.json").write_text(json.dumps(fo_rows, indent=2) + "\n")
    fo_md = metrics_markdown(fo_rows).replace("# The paper's scene", "# The paper's scene, first-order reading,", 1)
    (fo_out / "metrics.md").write_text(fo_md)
    print(fo_md)
    if not a.no_plots:
        from plot_paper_figures import plot_all
        figs += plot_all({n: fo_out / f"{n}.csv" for n in RUNS_FIRST_ORDER}, fo_out)
    # The claims table (one program: sim/src/bin/paper_claims.rs).
    subprocess.run(["cargo", "run", "--release", "-q", "-p", "eapf-sim", "--bin", "paper_claims", "--",
                    "--scenes", str(a.claims_scenes), "--markdown", str(out / "claims.md"),
                    "--json", str(out / "claims.json")], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    print(f"claims table: {out / 'claims.md'}")
    print("co-simulation speed (Python master over fmpy FMU2Slave, 1 ms steps):")
    for row in rows:
        c = row["cosim"]
        print(f"  {row['run']:5s}: {c['simulated_s']:.3f} s simulated in {c['wall_s']:.3f} s wall = "
              f"{c['realtime_factor']:.1f} simulated s per wall s; FMU work per step: controller "
              f"{c['controller_us_per_step']:.1f} µs (outputs {c['controller_output_us']:.1f} + doStep "
              f"{c['controller_dostep_us']:.1f}, incl. fmpy call overhead), plant doStep "
              f"{c['plant_us_per_step']:.1f} µs; planning + optimisation at initialisation "
              f"{1e3 * c['planning_wall_s']:.1f} ms")
        print(f"         the FMUs' own work without a master: Gen3ClosedLoop {c['closed_loop_fmu_us_per_tick']:.1f} µs "
              f"per 1 ms tick (controller + plant, 1000 ticks per doStep)")
    for row in rows:
        if "ssp_ecos" in row:
            e, c = row["ssp_ecos"], row["cosim"]
            print(f"  {row['run']:5s}: Ecos over the SSP {ssp.name} (step-then-exchange): {e['simulated_s']:.3f} s "
                  f"simulated in {e['wall_s']:.3f} s wall = {e['realtime_factor']:.1f} simulated s per wall s "
                  f"(fmpy master: {c['realtime_factor']:.1f}); q within {e['max_q_difference_from_fmpy']:.4f} rad "
                  f"of the fmpy run (one step of measurement delay)")
    print(f"outputs in {out}:")
    for p in [out / "apf.csv", out / "eapf.csv", out / "metrics.md", out / "metrics.json",
              fo_out / "apf.csv", fo_out / "eapf.csv", fo_out / "metrics.md", out / "claims.md", *figs,
              *([ssp] if ssp else [])]:
        print(f"  {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
