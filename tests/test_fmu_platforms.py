"""The shipped binaries of every .fmu (FMI 2.0 and 3.0): they load where FMI
users run them.

- Linux x86_64: linked for glibc 2.17 (scripts/build_fmus.sh uses
  `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17`). The newest GLIBC_x.y
  symbol version any shipped .so needs, read from its dynamic symbol table
  (`objdump -T`), is at most 2.17 (RHEL/CentOS 7); its NEEDED libraries are only
  glibc's and libgcc_s; and fmpy loads and runs it from the archive (a short
  simulate_fmu with the shipped defaults).
- Windows x64: tests/test_fmu_plant.py checks the DLL's PE export table (every
  FMI 2.0 and FMI 3.0 function) and test_fmi3_archive_layout that the FMI 3.0
  archives carry the same DLL.
"""

import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")

GLIBC_BASELINE = (2, 17)  # the FMI community's Linux baseline (CentOS/RHEL 7)
# Libraries a glibc-2.17 FMU may need: glibc's own and the GCC runtime.
ALLOWED_NEEDED = {"libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0", "librt.so.1",
                  "libgcc_s.so.1", "ld-linux-x86-64.so.2"}
LINUX_DIR = {"2.0": "linux64", "3.0": "x86_64-linux"}


def all_fmus(fmu_dir):
    fmus = sorted(fmu_dir.glob("*.fmu")) + sorted((fmu_dir / "fmi3").glob("*.fmu"))
    assert len(fmus) == 6, fmus  # Gen3Plant, Gen3Controller, Gen3ClosedLoop in FMI 2.0 and 3.0
    return fmus


def linux_binary(fmu, tmp_path):
    """(path of the extracted Linux binary, fmiVersion) of `fmu`."""
    md = fmpy.read_model_description(str(fmu))
    ident = md.coSimulation.modelIdentifier
    name = f"binaries/{LINUX_DIR[md.fmiVersion]}/{ident}.so"
    out = tmp_path / f"{md.fmiVersion}_{Path(name).name}"
    with zipfile.ZipFile(fmu) as z:
        assert name in z.namelist(), f"{fmu.name} ships no {name}"
        out.write_bytes(z.read(name))
    return out, md.fmiVersion


def tool(name):
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} not found (binutils / gcc-mingw-w64-x86-64, scripts/setup.sh)")
    return path


def glibc_versions(so):
    out = subprocess.run([tool("objdump"), "-T", str(so)], capture_output=True, text=True, check=True).stdout
    return sorted({tuple(int(x) for x in m.split(".")) for m in re.findall(r"GLIBC_([0-9]+(?:\.[0-9]+)+)", out)})


@pytest.mark.parametrize("index", range(6))
def test_linux_binary_needs_at_most_glibc_2_17(fmu_dir, tmp_path, index):
    fmu = all_fmus(fmu_dir)[index]
    so, version = linux_binary(fmu, tmp_path)
    versions = glibc_versions(so)
    assert versions, "no GLIBC symbol versions read: not a dynamically linked glibc library?"
    newest = versions[-1]
    assert newest <= GLIBC_BASELINE, (
        f"{fmu.name} (FMI {version}) needs GLIBC_{'.'.join(map(str, newest))}: "
        "build with cargo zigbuild --target x86_64-unknown-linux-gnu.2.17 (scripts/build_fmus.sh)")
    dyn = subprocess.run([tool("readelf"), "-d", str(so)], capture_output=True, text=True, check=True).stdout
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", dyn))
    assert needed and needed <= ALLOWED_NEEDED, needed
    print(f"\n{fmu.parent.name}/{fmu.name}: newest GLIBC_{'.'.join(map(str, newest))}, NEEDED {sorted(needed)}")


@pytest.mark.parametrize("index", range(6))
def test_fmpy_loads_and_runs_the_shipped_linux_binary(fmu_dir, tmp_path, index):
    fmu = all_fmus(fmu_dir)[index]
    md = fmpy.read_model_description(str(fmu))
    res = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=0.01, output_interval=1e-3,
                            output=[v.variable.name for v in md.outputs[:3]])
    assert len(res) == 11
    for name in res.dtype.names[1:]:  # FMI 3.0 arrays come as one column of arrays
        x = np.asarray(res[name], dtype=float)
        assert np.all(np.isfinite(x)) and np.all(np.abs(x) < 1e6), name
