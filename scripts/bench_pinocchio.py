#!/usr/bin/env python3
"""Our core against Pinocchio (C++) on the Kinova Gen3, timed on the same machine in ONE run.

    .venv/bin/python scripts/bench_pinocchio.py [--rounds 5] [--budget-ms 150] [--callgrind]

- Ours: `core/examples/bench_core.rs` (release build), Pinocchio: `scripts/bench_pinocchio.cpp`
  compiled with g++ -O3 (baseline x86-64, header-only algorithms) against the headers of the pip
  `pin` wheel (site-packages/cmeel.prefix) and Eigen (Debian's libeigen3-dev, /usr/include/eigen3,
  or a cmeel-eigen install). The wheel ships no urdfdom headers, so Pinocchio's Python bindings
  parse Kinova's URDF (core/tests/data/gen3_7dof.urdf) and save it as a Boost text archive that
  the C++ program loads.
- Both print `op=<name> ns=<ns>` with the same protocol (256 random states, each call on the next
  state, batches calibrated to budget/15, median of 15 batches). The script alternates the two
  programs (A B A B ...) for `--rounds` rounds, because this machine's speed drifts by 2x within
  minutes, and reports per operation the median ns of each and the median and range of the
  per-round ratios ours / Pinocchio.
- `--callgrind` also counts instructions per call of each operation under valgrind (exact and
  repeatable whatever the load: (count(3000) − count(1000)) / 2000).
- If the C++ build is impossible (no g++ or no Eigen headers), Pinocchio's Python bindings are
  timed instead and the per-call binding overhead, measured on an empty model, is subtracted;
  the output says so.
"""

import argparse
import hashlib
import os
import re
import shutil
import statistics
import subprocess
import sys
import sysconfig
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CPP = ROOT / "scripts" / "bench_pinocchio.cpp"
KINOVA_URDF = ROOT / "core" / "tests" / "data" / "gen3_7dof.urdf"
OPS = [
    "fk",
    "ee_jacobian",
    "all_jacobians",
    "point_jacobians",
    "rnea",
    "gravity",
    "nle",
    "crba",
    "crba_cholesky_solve",
    "forward_dynamics",
]
# Measured for ours only (Pinocchio has no one call doing the same work).
OURS_ONLY = {"point_jacobians"}
LINE = re.compile(r"^op=(\S+) ns=([0-9.]+)$")


def target_dir():
    return Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


def cmeel_prefix():
    p = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix"
    return p if (p / "include" / "pinocchio").is_dir() else None


def eigen_include(prefix):
    for c in [prefix / "include" / "eigen3", Path("/usr/include/eigen3")]:
        if (c / "Eigen" / "Core").exists():
            return c
    return None


def build_cpp():
    """Compiles the C++ timer once (cached by source hash); returns its path or None."""
    prefix = cmeel_prefix()
    gxx = shutil.which("g++")
    if prefix is None or gxx is None:
        return None, "no pin headers (cmeel.prefix) or no g++"
    eigen = eigen_include(prefix)
    if eigen is None:
        return None, "no Eigen headers (apt-get install libeigen3-dev)"
    flags = [
        "-O3",
        "-std=c++17",
        "-DNDEBUG",
        # Pinocchio's exported compile definitions (its CMake config).
        "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
        "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
        "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
        "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
        f"-I{prefix / 'include'}",
        f"-I{eigen}",
    ]
    link = [f"-L{prefix / 'lib'}", f"-Wl,-rpath,{prefix / 'lib'}", "-lboost_serialization"]
    key = hashlib.sha256((CPP.read_text() + " ".join(flags + link)).encode()).hexdigest()[:16]
    out = target_dir() / "bench_pinocchio" / key / "bench_pinocchio"
    if not out.exists():
        out.parent.mkdir(parents=True, exist_ok=True)
        print(f"compiling {CPP.name} (takes a few minutes: Pinocchio is header-heavy) ...", flush=True)
        subprocess.run([gxx, *flags, str(CPP), "-o", str(out), *link], check=True)
    return out, None


def build_ours():
    subprocess.run(
        ["cargo", "build", "--release", "-q", "-p", "eapf-core", "--example", "bench_core"],
        cwd=ROOT,
        check=True,
    )
    return target_dir() / "release" / "examples" / "bench_core"


def parse(text):
    out = {}
    for line in text.splitlines():
        m = LINE.match(line.strip())
        if m:
            out[m.group(1)] = float(m.group(2))
    return out


def run(cmd):
    return parse(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def callgrind_per_call(cmd_prefix, op):
    """Instructions per call: (Ir(3000 calls) − Ir(1000 calls)) / 2000."""
    counts = []
    for n in (1000, 3000):
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run(
                ["valgrind", "--tool=callgrind", f"--callgrind-out-file={d}/cg.out", *cmd_prefix, "--count", op, str(n)],
                capture_output=True,
                text=True,
                check=True,
            )
            m = re.search(r"Collected : (\d+)", r.stderr)
            counts.append(int(m.group(1)))
    return (counts[1] - counts[0]) / 2000.0


def python_pinocchio_timings(budget_ms):
    """Fallback: Pinocchio through its Python bindings, binding overhead subtracted."""
    import numpy as np
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(KINOVA_URDF))
    data = model.createData()
    ee = model.getFrameId("end_effector_link")
    rng = np.random.default_rng(20240607)
    qs = [pin.randomConfiguration(model, -np.pi * np.ones(model.nq), np.pi * np.ones(model.nq)) for _ in range(64)]
    vs = [rng.uniform(-2, 2, model.nv) for _ in range(64)]
    taus = [rng.uniform(-10, 10, model.nv) for _ in range(64)]
    empty = pin.Model()
    empty_data = empty.createData()
    q0 = np.zeros(0)

    def t(f):
        n = 2000
        best = []
        for _ in range(7):
            t0 = time.perf_counter()
            for k in range(n):
                f(k % 64)
            best.append((time.perf_counter() - t0) / n * 1e9)
        return statistics.median(best)

    overhead = t(lambda k: pin.forwardKinematics(empty, empty_data, q0))
    ops = {
        "fk": lambda k: pin.forwardKinematics(model, data, qs[k]),
        "ee_jacobian": lambda k: pin.computeFrameJacobian(model, data, qs[k], ee, pin.LOCAL_WORLD_ALIGNED),
        "all_jacobians": lambda k: pin.computeJointJacobians(model, data, qs[k]),
        "rnea": lambda k: pin.rnea(model, data, qs[k], vs[k], vs[k]),
        "gravity": lambda k: pin.computeGeneralizedGravity(model, data, qs[k]),
        "nle": lambda k: pin.nonLinearEffects(model, data, qs[k], vs[k]),
        "crba": lambda k: pin.crba(model, data, qs[k]),
        "forward_dynamics": lambda k: pin.aba(model, data, qs[k], vs[k], taus[k]),
    }
    return {name: max(t(f) - overhead, 0.0) for name, f in ops.items()}, overhead


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--budget-ms", type=float, default=150.0)
    ap.add_argument("--callgrind", action="store_true", help="also count instructions per call (valgrind)")
    args = ap.parse_args()

    import pinocchio as pin

    ours_bin = build_ours()
    cpp_bin, why = build_cpp()
    with tempfile.TemporaryDirectory() as tmp:
        model_txt = Path(tmp) / "gen3_model.txt"
        pin.buildModelFromUrdf(str(KINOVA_URDF)).saveToText(str(model_txt))

        ours_runs, pin_runs = [], []
        overhead = None
        for r in range(args.rounds):
            ours_runs.append(run([str(ours_bin), str(args.budget_ms)]))
            if cpp_bin is not None:
                pin_runs.append(run([str(cpp_bin), str(model_txt), str(args.budget_ms)]))
            else:
                res, overhead = python_pinocchio_timings(args.budget_ms)
                pin_runs.append(res)
            print(f"round {r + 1}/{args.rounds} done", file=sys.stderr, flush=True)

        if cpp_bin is None:
            print(f"NOTE: C++ build unavailable ({why}); Pinocchio timed through its Python bindings,")
            print(f"      per-call binding overhead {overhead:.0f} ns (empty model) subtracted.")
        else:
            print("Pinocchio: C++ (g++ -O3, header-only algorithms, baseline x86-64); ours: Rust release")
        print(f"{args.rounds} alternating rounds (ours, Pinocchio, ours, ...); medians; ratio = ours / Pinocchio")
        print(f"{'operation':<22}{'ours ns':>10}{'pin ns':>10}{'ratio':>8}{'ratio range':>16}")
        for op in OPS:
            if op in OURS_ONLY and op in ours_runs[0]:
                a = [x[op] for x in ours_runs]
                print(f"{op:<22}{statistics.median(a):>10.1f}{'—':>10}{'—':>8}{'(ours only)':>16}")
                continue
            if op not in ours_runs[0] or op not in pin_runs[0]:
                continue
            a = [x[op] for x in ours_runs]
            b = [x[op] for x in pin_runs]
            ratios = [x / y for x, y in zip(a, b) if y > 0]
            print(
                f"{op:<22}{statistics.median(a):>10.1f}{statistics.median(b):>10.1f}"
                f"{statistics.median(ratios):>8.2f}{min(ratios):>8.2f}–{max(ratios):<7.2f}"
            )

        if args.callgrind and shutil.which("valgrind"):
            print("\ninstructions per call (callgrind, exact)")
            print(f"{'operation':<22}{'ours':>10}{'pin':>10}{'ratio':>8}")
            for op in OPS:
                a = callgrind_per_call([str(ours_bin)], op)
                if op in OURS_ONLY:
                    print(f"{op:<22}{a:>10.0f}{'—':>10}{'—':>8}")
                    continue
                b = callgrind_per_call([str(cpp_bin), str(model_txt)], op) if cpp_bin else float("nan")
                print(f"{op:<22}{a:>10.0f}{b:>10.0f}{a / b:>8.2f}")


if __name__ == "__main__":
    main()
