"""Throughput of ``eapf.sweep`` with 1 and 2 Dask workers on this machine, per task type.

For each task type (planner benchmark runs, native closed loops, closed loops through the
FMU), a fixed sweep is run on a LocalCluster of 1 and of 2 worker processes (started
before the clock, so cluster start-up is not counted; the rounds alternate 1, 2, 2, 1 to
spread the machine's drift), and serially in this process (no Dask) in the same rounds.
The CPU time per task (median, serial runs) tells what an idle machine would give. Prints tasks per second and the 2-worker / 1-worker ratio.

    .venv/bin/python python/bench/sweep_throughput.py [--rounds 2] [--fmu build/fmus/Gen3ClosedLoop.fmu]
"""

from __future__ import annotations

import argparse
import logging
import os
import statistics
import tempfile
import time
from pathlib import Path

from eapf import sweep

TYPES = {
    # 200 planner runs of the default E-APF on seeded random scenes, 20 per Dask task.
    "plan": (sweep.SweepSpec(kind="plan", scenes=199, seed=11), 20),
    # 12 closed loops (plan + optimise + 1 ms computed torque on the plant, ~6-7 s simulated).
    "closed-loop native": (sweep.SweepSpec(kind="closed-loop", scenes=5, seed=11,
                                           grid={"lambda": [100.0, 1000.0]}), 1),
    # The same through the Gen3ClosedLoop FMU (fmpy, one doStep per millisecond).
    "closed-loop fmu": (sweep.SweepSpec(kind="closed-loop", scenes=5, seed=11, backend="fmu",
                                        grid={"lambda": [100.0, 1000.0]}), 1),
}


def timed(spec, chunk, fmu, scheduler=None, serial=False):
    """(tasks, wall seconds, median CPU ms per task) of one run."""
    with tempfile.TemporaryDirectory() as d:
        t = time.perf_counter()
        df = sweep.run_sweep(spec, Path(d), scheduler=scheduler, serial=serial, chunk=chunk,
                             fmu_path=fmu, progress=False)
        return len(df), time.perf_counter() - t, float(df["cpu_ms"].median())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=2, help="rounds of (serial, 1, 2, 2, 1, serial)")
    ap.add_argument("--fmu", type=Path, default=Path("build/fmus/Gen3ClosedLoop.fmu"))
    ap.add_argument("--only", help="run only task types containing this text")
    args = ap.parse_args()
    from dask.distributed import LocalCluster

    logging.getLogger("distributed").setLevel(logging.ERROR)  # no start/stop chatter

    clusters = {n: LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                dashboard_address=":0", silence_logs=logging.CRITICAL)
                for n in (1, 2)}
    rows = []
    try:
        for name, (spec, chunk) in TYPES.items():
            if args.only and args.only not in name:
                continue
            if spec.backend == "fmu" and not args.fmu.exists():
                print(f"{name}: skipped ({args.fmu} not built: scripts/build_fmus.sh)")
                continue
            fmu = args.fmu if spec.backend == "fmu" else None
            load = os.getloadavg()[0]
            times = {0: [], 1: [], 2: []}
            cpus = []
            for _ in range(args.rounds):
                for n in (0, 1, 2, 2, 1, 0):  # 0: serial, in this process
                    if n == 0:
                        n_tasks, t, cpu = timed(spec, chunk, fmu, serial=True)
                        cpus.append(cpu)
                    else:
                        t = timed(spec, chunk, fmu, clusters[n].scheduler_address)[1]
                    times[n].append(t)
            serial, cpu = statistics.median(times[0]), statistics.median(cpus)
            t1, t2 = statistics.median(times[1]), statistics.median(times[2])
            load = max(load, os.getloadavg()[0])
            rows.append((name, n_tasks, cpu, n_tasks / serial, n_tasks / t1, n_tasks / t2,
                         t1 / t2, load))
            print(f"{name}: {n_tasks} tasks; serial {serial:.2f} s, 1 worker {t1:.2f} s, "
                  f"2 workers {t2:.2f} s (medians of {len(times[1])}); load average up to "
                  f"{load:.1f} on {os.cpu_count()} cores", flush=True)
    finally:
        for c in clusters.values():
            c.close()
    print("\n| task type | tasks | CPU per task (ms) | serial (tasks/s) | 1 worker (tasks/s) "
          "| 2 workers (tasks/s) | 2 / 1 workers | load average |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, n, cpu, s, a, b, r, load in rows:
        print(f"| {name} | {n} | {cpu:.1f} | {s:.1f} | {a:.1f} | {b:.1f} | {r:.2f}× | {load:.1f} |")


if __name__ == "__main__":
    main()
