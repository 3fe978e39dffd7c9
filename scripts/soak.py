#!/usr/bin/env python3
"""The soak: a million 1 ms control ticks of the closed loop, native and through the
closed-loop FMU, both modes, with moving obstacles, each run twice.

Runs (each in its own process, twice):

- native (C ABI): ffi/examples/soak.c against the release `libeapf.a`, `double` and
  `float`, modes `plan` (plan-then-track: the whole path planned at each goal, its
  waypoints a quintic B-spline tracked by computed torque) and `reactive` (a streaming
  planner each tick, restarted from the measured state beyond 0.05 rad);
- FMU: build/fmus/Gen3ClosedLoop.fmu through fmpy at 1 ms communication steps (one
  control tick each), `mode` 0 (plan-then-track: plan and optimise at initialisation)
  and 1 (reactive), obstacles from its inputs, the optimiser's velocity limits set to
  the Gen3's (its default is the paper's 10 rad/s).

The same scenario everywhere: the paper's three obstacles move back and forth (5 cm
sinusoids, periods 7, 11, 13 s, position and velocity given each tick), and the goal
alternates between the paper's goal and start, the next one once the arm has been
within 0.01 rad of the goal and slower than 0.01 rad/s for 1 s, or after 120 s (the
FMU, whose goal is a parameter, is reset and re-initialised from the measured state).

Checked per run (the figures are printed as a table):
- no NaN or infinity, no call failing (a run stops at the first);
- resident memory (sampled every 10,000 ticks) after the first tenth of the run grows by
  at most 256 KiB (native) or 2 MiB (the FMU in a Python process);
- the energy balance of the plant per tick, E(t+h) − E(t) = τ·(q(t+h) − q(t)) (exact
  for a torque held over a tick without friction; the residual is the RK4 error): per
  tick within 1e-5 J (double; 1e-3 J float) and accumulated within 1e-6 (1e-4) of the
  work done, Σ|τ·Δq|;
- joint position limits never exceeded; torques within the effort limits (saturation);
  joint speeds within 1.1 × the velocity limits in plan-then-track, and bounded (no
  runaway: 100 rad/s) in the reactive mode, whose peak is reported (see ffi/README.md);
- determinism: the final state of the second run equals the first's bit for bit.

    .venv/bin/python scripts/soak.py                 # 1,000,000 ticks per run (~10 min)
    .venv/bin/python scripts/soak.py --ticks 20000   # the short version (tests/test_soak.py)
    .venv/bin/python scripts/soak.py --only native --json out/soak.json
"""

from __future__ import annotations

import argparse
import ctypes as C
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
INCLUDE = ROOT / "ffi" / "include"
BUILD = ROOT / "build" / "soak"

RSS_EVERY = 10000
AMPLITUDE = 0.05
PERIOD = (7.0, 11.0, 13.0)
DIRECTION = ((1.0, 0.0, 0.0), (0.0, 0.6, 0.8), (0.8, 0.6, 0.0))
SEGMENT_MAX = 120000
SETTLED = 1000
ARRIVED = 0.01
TICK = 1e-3


def target_dir() -> Path:
    env = os.environ.get("CARGO_TARGET_DIR")
    return Path(env) if env else ROOT / "target"


# ------------------------------------------------------------------ native


def build_native() -> dict[str, Path]:
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "eapf-ffi", "--lib"], cwd=ROOT,
                   check=True)
    BUILD.mkdir(parents=True, exist_ok=True)
    out = {}
    for prec, defines in (("f64", []), ("f32", ["-DEAPF_SOAK_F32"])):
        exe = BUILD / f"soak_{prec}"
        subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2",
                        *defines, f"-I{INCLUDE}", str(ROOT / "ffi" / "examples" / "soak.c"),
                        str(target_dir() / "release" / "libeapf.a"), "-lm", "-lpthread", "-ldl",
                        "-o", str(exe)], check=True)
        out[prec] = exe
    return out


def parse(text: str) -> dict:
    """`soak <group> name value [name value ...]` records; `soak final_* hex...`."""
    rec: dict = {}
    for line in text.splitlines():
        w = line.split()
        if len(w) < 2 or w[0] != "soak":
            continue
        if w[1] == "error":
            rec["error"] = line
        elif w[1].startswith("final_"):
            rec[w[1]] = w[2:]
        else:
            for k, v in zip(w[2::2], w[3::2]):
                try:
                    rec[k] = float(v)
                except ValueError:
                    rec[k] = v
    return rec


# ------------------------------------------------------------------ FMU


def fmu_run(ticks: int, mode: int) -> str:
    """One FMU soak in this process; returns the same records as soak.c."""
    sys.path.insert(0, str(ROOT / "tests"))
    sys.path.insert(0, str(ROOT / "scripts"))
    from fmi_harness import Slave, names  # noqa: E402
    from ffi_abi import load  # noqa: E402

    lib = load(target_dir() / "release")
    model = C.c_void_p()
    assert lib.eapf_model_new_gen3(C.byref(model)) == 0
    params = (C.c_double * 512)()
    assert lib.eapf_model_params(model, params) == 0
    lower, upper = params[119:126], params[126:133]
    velocity, effort = params[133:140], params[140:147]
    d7 = C.c_double * 7
    energy = C.c_double()

    def total_energy(q, qd) -> float:
        qa, qda = d7(*q), d7(*qd)
        assert lib.eapf_model_kinetic_energy(model, qa, 7, qda, 7, C.byref(energy)) == 0
        ke = energy.value
        assert lib.eapf_model_potential_energy(model, qa, 7, C.byref(energy)) == 0
        return ke + energy.value

    goals = [d7(), d7()]
    assert lib.eapf_paper_goal(goals[0], 7) == 0 and lib.eapf_paper_start(goals[1], 7) == 0
    goals = [list(g) for g in goals]
    fmu_path = ROOT / "build" / "fmus" / "Gen3ClosedLoop.fmu"
    work = Path(tempfile.mkdtemp(prefix="soak-fmu-"))
    s = Slave(fmu_path, work, "soak")
    f = s.fmu
    in_refs = []
    for k in range(1, 4):
        in_refs += s.refs(names(f"obstacle{k}_position", 3)) + s.refs(names(f"obstacle{k}_velocity", 3))
    base = [[float(s.vars[f"obstacle{k}_position0[{i}]"].start) for i in range(1, 4)]
            for k in range(1, 4)]
    out_refs = s.refs(names("q")) + s.refs(names("qd")) + s.refs(names("tau"))

    def obstacles(t):
        vals = []
        for k in range(3):
            w = 2 * math.pi / PERIOD[k]
            sn, cs = math.sin(w * t), math.cos(w * t)
            vals += [base[k][i] + AMPLITUDE * sn * DIRECTION[k][i] for i in range(3)]
            # Plan-then-track plans against a snapshot (zero velocities): the plan
            # would move the obstacles along their velocities, a constant-velocity
            # prediction that these oscillations break (as in ffi/examples/soak.c).
            vals += [AMPLITUDE * w * cs * DIRECTION[k][i] if mode == 1 else 0.0
                     for i in range(3)]
        return vals

    def begin(t, q, qd, goal):
        p = {"mode": mode, "obstacles_from_inputs": True, "control_period": TICK,
             "planner_dt": TICK}
        for i in range(7):
            p[f"q0[{i + 1}]"] = q[i]
            p[f"qd0[{i + 1}]"] = qd[i]
            p[f"q_goal[{i + 1}]"] = goal[i]
            # The optimiser at the Gen3's own limits (the FMU's default is the paper's 10 rad/s).
            p[f"velocity_limit[{i + 1}]"] = velocity[i]
        s.start(p, inputs=dict(zip(in_refs, obstacles(t))), start_time=t)

    q, qd = list(goals[1]), [0.0] * 7
    goal = goals[0]
    goal_index, segments, reached, settled, segment_start = 0, 0, 0, 0, 0
    max_residual = drift = work_abs = max_energy = 0.0
    max_q_excess = max_speed_ratio = max_torque_ratio = 0.0
    rss_warm, rss_max, rss_last = -1, 0, 0
    resets = warnings = errors = 0
    c0 = time.process_time()
    begin(0.0, q, qd, goal)
    segments = 1
    prev = None  # (E, q, tau) at the start of the last tick
    for tick in range(ticks):
        t = tick * TICK
        f.setReal(in_refs, obstacles(t))
        v = f.getReal(out_refs)
        q, qd, tau = v[0:7], v[7:14], v[14:21]
        if not all(math.isfinite(x) for x in v):
            return f"soak error tick {tick}: non-finite output\n"
        e = total_energy(q, qd)
        if prev is not None:
            e0, q0_, tau0 = prev
            work = sum(tau0[i] * (q[i] - q0_[i]) for i in range(7))
            r = e - e0 - work
            drift += r
            work_abs += abs(work)
            max_residual = max(max_residual, abs(r))
        max_energy = max(max_energy, abs(e))
        for i in range(7):
            max_q_excess = max(max_q_excess, lower[i] - q[i], q[i] - upper[i])
            max_speed_ratio = max(max_speed_ratio, abs(qd[i]) / velocity[i])
            max_torque_ratio = max(max_torque_ratio, abs(tau[i]) / effort[i])
        if tick % RSS_EVERY == 0:
            # The harness keeps every message: count them and let them go.
            warnings += sum(1 for m in s.messages if m[0] == 1)
            errors += sum(1 for m in s.messages if m[0] >= 3)
            s.messages.clear()
            rss_last = rss_kib()
            if tick >= ticks // 10 and rss_warm < 0:
                rss_warm = rss_last
            if rss_warm >= 0:
                rss_max = max(rss_max, rss_last)
        # The next goal once settled (or after SEGMENT_MAX ticks): reset, re-initialise.
        at = max(abs(q[i] - goal[i]) for i in range(7)) < ARRIVED and max(map(abs, qd)) < ARRIVED
        settled = settled + 1 if at else 0
        if settled >= SETTLED or tick - segment_start >= SEGMENT_MAX:
            reached += settled >= SETTLED
            settled, segment_start = 0, tick
            goal_index = 1 - goal_index
            goal = goals[goal_index]
            f.reset()
            # A reset is a fresh instance (FMI 2.0): every log category is on again.
            f.setDebugLogging(False, ["logEvents"])
            begin(t, q, qd, goal)
            segments += 1
            resets += 1
            prev = None  # the reset restarts the plant at (q, qd): no torque over this tick
            f.setReal(in_refs, obstacles(t))
            v = f.getReal(out_refs)
            tau = v[14:21]
        else:
            prev = (e, q, tau)
        f.doStep(t, TICK)
    v = f.getReal(out_refs)
    q, qd = v[0:7], v[7:14]
    cpu = time.process_time() - c0
    s.free()
    lines = [
        f"soak run ticks {ticks} mode {'reactive' if mode else 'plan'} prec f64",
        f"soak energy max_residual_j {max_residual:.6e} drift_j {drift:.6e} "
        f"work_abs_j {work_abs:.6e} max_energy_j {max_energy:.6e}",
        f"soak limits q_excess_rad {max(max_q_excess, 0.0):.6e} speed_ratio {max_speed_ratio:.6e} "
        f"torque_ratio {max_torque_ratio:.6e}",
        f"soak motion goals {segments} reached {reached} resets {resets} warnings {warnings} "
        f"errors {errors}",
        f"soak memory rss_warm_kib {rss_warm} rss_max_kib {rss_max} rss_last_kib {rss_last}",
        f"soak time cpu_s {cpu:.3f}",
        "soak final_q " + " ".join(C.c_uint64.from_buffer(C.c_double(x)).value.to_bytes(8, "big").hex()
                                   for x in q),
        "soak final_qd " + " ".join(C.c_uint64.from_buffer(C.c_double(x)).value.to_bytes(8, "big").hex()
                                    for x in qd),
    ]
    return "\n".join(lines) + "\n"


def _hexfloat(bits: str) -> str:
    """A double's 16-hex-digit bit pattern as Python's float.fromhex text."""
    import struct

    return struct.unpack(">d" if len(bits) == 16 else ">f", bytes.fromhex(bits))[0].hex()


def rss_kib() -> int:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * (os.sysconf("SC_PAGE_SIZE") // 1024)


# ------------------------------------------------------------------ checks


def check(name: str, rec: dict, f32: bool, fmu: bool) -> list[str]:
    """The problems of one run (empty when it passed)."""
    if "error" in rec:
        return [rec["error"]]
    p = []
    tol_tick, tol_drift = (1e-3, 1e-4) if f32 else (1e-5, 1e-6)
    if rec["max_residual_j"] > tol_tick:
        p.append(f"energy residual {rec['max_residual_j']:.3e} J > {tol_tick:g} J per tick")
    if abs(rec["drift_j"]) > tol_drift * max(rec["work_abs_j"], 1.0):
        p.append(f"energy drift {rec['drift_j']:.3e} J > {tol_drift:g} of {rec['work_abs_j']:.3e} J")
    if rec["q_excess_rad"] > 1e-9:
        p.append(f"joint limit exceeded by {rec['q_excess_rad']:.3e} rad")
    if rec["torque_ratio"] > 1.0 + 1e-6:
        p.append(f"torque {rec['torque_ratio']:.4f} × the effort limit")
    reactive = rec["mode"] == "reactive"
    speed_bound = 100.0 / 1.39 if reactive else 1.1  # rad/s over the smallest limit ~ runaway
    if rec["speed_ratio"] > speed_bound:
        p.append(f"speed {rec['speed_ratio']:.2f} × the velocity limit")
    growth = rec["rss_max_kib"] - rec["rss_warm_kib"]
    allowed = 2048 if fmu else 256
    if rec["rss_warm_kib"] >= 0 and growth > allowed:
        p.append(f"resident memory grew by {growth:.0f} KiB > {allowed} KiB")
    return p


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ticks", type=int, default=1_000_000)
    ap.add_argument("--only", choices=["native", "fmu"])
    ap.add_argument("--json")
    ap.add_argument("--fmu-worker", nargs=2, metavar=("MODE", "TICKS"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.fmu_worker:
        sys.stdout.write(fmu_run(int(args.fmu_worker[1]), int(args.fmu_worker[0])))
        return 0

    runs = []  # (name, command, f32, fmu)
    if args.only in (None, "native"):
        exes = build_native()
        for prec in ("f64", "f32"):
            for mode in ("plan", "reactive"):
                runs.append((f"native {prec} {mode}", [str(exes[prec]), str(args.ticks), mode],
                             prec == "f32", False))
    if args.only in (None, "fmu"):
        if not (ROOT / "build" / "fmus" / "Gen3ClosedLoop.fmu").exists():
            subprocess.run([str(ROOT / "scripts" / "build_fmus.sh")], cwd=ROOT, check=True,
                           env={**os.environ, "PYTHON": sys.executable}, stdout=subprocess.DEVNULL)
        subprocess.run(["cargo", "build", "--release", "-q", "-p", "eapf-ffi", "--lib"], cwd=ROOT,
                       check=True)
        for mode, label in ((0, "plan"), (1, "reactive")):
            runs.append((f"fmu {label}", [sys.executable, __file__, "--fmu-worker", str(mode),
                                          str(args.ticks)], False, True))

    results, failed = {}, False
    for name, cmd, f32, fmu in runs:
        recs = []
        for _ in range(2):
            t0 = time.time()
            r = subprocess.run(cmd, capture_output=True, text=True)
            rec = parse(r.stdout)
            rec["wall_s"] = time.time() - t0
            if r.returncode != 0 and "error" not in rec:
                rec["error"] = f"exit {r.returncode}: {r.stdout[-500:]}{r.stderr[-1500:]}"
            recs.append(rec)
        problems = check(name, recs[0], f32, fmu)
        if "error" not in recs[0] and "error" not in recs[1]:
            same = (recs[0]["final_q"] == recs[1]["final_q"]
                    and recs[0]["final_qd"] == recs[1]["final_qd"])
            if not same:
                problems.append("the second run ended in another state")
            recs[0]["deterministic"] = same
        results[name] = {"figures": {k: v for k, v in recs[0].items() if not k.startswith("final_")},
                         "final_q": [float.fromhex(_hexfloat(h)) for h in recs[0].get("final_q", [])],
                         "problems": problems}
        failed |= bool(problems)
        print(f"{name}: {'ok' if not problems else 'FAILED: ' + '; '.join(problems)}", flush=True)

    print()
    print(f"{args.ticks:,} ticks per run, each run twice (final states compared bit for bit)")
    cols = ["max_residual_j", "drift_j", "work_abs_j", "speed_ratio", "torque_ratio",
            "rss_warm_kib", "rss_max_kib", "goals", "reached", "cpu_s", "wall_s"]
    print("| run | " + " | ".join(cols) + " | same end |")
    print("|---|" + "---:|" * (len(cols) + 1))
    for name, r in results.items():
        fig = r["figures"]
        cells = []
        for c in cols:
            v = fig.get(c, float("nan"))
            if c.endswith("_kib") or c in ("goals", "reached"):
                cells.append(f"{v:,.0f}")
            elif c.endswith("_s"):
                cells.append(f"{v:.1f}")
            else:
                cells.append(f"{v:.3g}" if isinstance(v, float) else str(v))
        print(f"| {name} | " + " | ".join(cells) + f" | {fig.get('deterministic', '-')} |")
    a, b = results.get("native f64 reactive"), results.get("fmu reactive")
    agreement = None
    if a and b and a["final_q"] and b["final_q"]:
        d = max(abs(x - y) for x, y in zip(a["final_q"], b["final_q"]))
        print(f"native f64 reactive (C ABI) vs fmu reactive: final |Δq|∞ = {d:.3e} rad "
              "(the same algorithm in two implementations)")
        agreement = d
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps({"ticks": args.ticks, "runs": results,
                                               "native_vs_fmu_reactive_rad": agreement}, indent=2))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
