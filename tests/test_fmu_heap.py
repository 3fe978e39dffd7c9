"""The FMUs' heap (issue 11, item 4) and their fuzz drivers, in the optimised build: a
freed instance or FMU state is refused while its memory is not reused (the tag is cleared by
a volatile store, which the optimiser cannot drop as it dropped a plain store before a free in
eapf-ffi; fmu/tests/freed_handles.rs, an allocator that never reuses memory), and the FMI
fuzz drivers (fmu/fuzz/drivers/: FMI 2.0 and 3.0 call sequences, the FMU-state deserialiser)
replay their corpus and run on random inputs for a bounded time per target. Coverage-guided
fuzzing with AddressSanitizer needs the nightly toolchain: scripts/fuzz.sh (CI runs it when
nightly is there)."""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_freed_handles_and_fuzz_drivers_release():
    env = {**os.environ, "EAPF_FUZZ_SECONDS": os.environ.get("EAPF_FUZZ_SECONDS", "5")}
    r = subprocess.run(["cargo", "test", "--release", "-p", "eapf-fmu", "--test", "freed_handles",
                        "--test", "fuzz_fmi", "--", "--nocapture"], cwd=ROOT, env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert re.search(r"test result: ok\. 4 passed", r.stdout), r.stdout[-2000:]
    runs = re.findall(r"fuzz (\w+): \d+ corpus and regression inputs \((\d+) of (\d+) corpus\), "
                      r"(\d+) random", r.stdout)
    assert {x[0] for x in runs} == {"fmi2_calls", "fmi3_calls", "fmu_state"}, r.stdout[-2000:]
    for name, replayed, corpus, random in runs:
        assert replayed == corpus, f"{name}: only {replayed} of {corpus} corpus inputs replayed"
        assert int(random) > 10, (name, random)
