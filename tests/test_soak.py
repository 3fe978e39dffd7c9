"""The short soak (scripts/soak.py --ticks 60000): 60 s of 1 ms control ticks of the
closed loop, native through the C ABI (double and float) and through the closed-loop FMU
(fmpy), both modes, moving obstacles, goal switches, each run twice: no NaN, no failing
call, no growth of resident memory, the energy balance per tick and over the run, the
limits, and bit-identical final states. The full soak (1,000,000 ticks) is the same
script without --ticks (about ten minutes; ffi/README.md has its figures)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_short_soak(fmu_dir, tmp_path):
    out = tmp_path / "soak.json"
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "soak.py"), "--ticks", "60000",
                        "--json", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-4000:]
    report = json.loads(out.read_text())
    runs = report["runs"]
    # The reactive loop through the C ABI and through the FMU: one algorithm, two
    # implementations (C + ctypes-free library calls vs FMI + fmpy), the same motion.
    assert report["native_vs_fmu_reactive_rad"] < 1e-9
    assert set(runs) == {"native f64 plan", "native f64 reactive", "native f32 plan",
                         "native f32 reactive", "fmu plan", "fmu reactive"}
    for name, run in runs.items():
        f = run["figures"]
        assert run["problems"] == [], (name, run["problems"])
        assert f["deterministic"] is True, name
        # Plan-then-track reaches every goal well within the 60 s, so the goal switches; the
        # reactive planner may not reach the first within 60 s (it is given 120 s: see the
        # soak findings in ffi/README.md), so it may still be on its first goal.
        assert f["ticks"] == 60000 and f["goals"] >= (2 if f["mode"] == "plan" else 1), (name, f)
        # Work was done (the arm moved) and measured against the energy balance.
        assert f["work_abs_j"] > 1.0, (name, f)
