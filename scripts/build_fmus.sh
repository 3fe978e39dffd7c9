#!/usr/bin/env bash
# Builds the eapf-fmu shared library in release and packs one .fmu per model
# and FMI version: FMI 2.0 under build/fmus/, FMI 3.0 under build/fmus/fmi3/
# (see scripts/package_fmu.py). Fails if a committed modelDescription.xml is
# out of date with the Rust variable tables.
#
#   scripts/build_fmus.sh            # uses $CARGO_TARGET_DIR or ./target
#   PYTHON=/path/to/python scripts/build_fmus.sh   # default: .venv/bin/python
#   EAPF_FMU_WIN64=0 scripts/build_fmus.sh   # skip the Windows x64 binary
#
# The shipped Linux binary is linked against glibc 2.17 symbol versions (the FMI
# community's baseline: RHEL/CentOS 7, Ubuntu 14.04 and newer), by
# `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17` (pip cargo-zigbuild and
# ziglang, both in tests/requirements.in: scripts/setup.sh installs them into .venv).
# A plain `cargo build` on this machine would need GLIBC 2.34 (pthread_key_*, see
# tests/test_fmu_platforms.py, which checks every shipped .so).
# When the x86_64-pc-windows-gnu target and MinGW are installed (scripts/setup.sh
# installs them), every .fmu also carries binaries/win64/<id>.dll.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
target="${CARGO_TARGET_DIR:-$root/target}"
default_python="$root/.venv/bin/python"  # scripts/setup.sh's environment
[ -x "$default_python" ] || default_python="$(command -v python3)"
python="${PYTHON:-$default_python}"
out="$root/build/fmus"

cargo build --release -p eapf-fmu --bin write-model-descriptions
# cargo-zigbuild and the zig it drives (`python -m ziglang`) come from the Python
# environment: its bin folder first on PATH so that cargo-zigbuild finds that python.
pybin="$(dirname "$python")"
if [ ! -x "$pybin/cargo-zigbuild" ]; then
  echo "build_fmus: no cargo-zigbuild beside $python (run scripts/setup.sh, or set PYTHON to .venv/bin/python)" >&2
  exit 1
fi
linux_triple=x86_64-unknown-linux-gnu
PATH="$pybin:$PATH" "$pybin/cargo-zigbuild" zigbuild --release -p eapf-fmu --lib --target "$linux_triple.2.17"
linux_lib="$target/$linux_triple/release/libeapf_fmu.so"
gen="$out/generated"
rm -rf "$gen" "$out/docs"
"$target/release/write-model-descriptions" "$gen" --docs "$out/docs" > /dev/null
win64=()
if [ "${EAPF_FMU_WIN64:-1}" != 0 ] && command -v x86_64-w64-mingw32-gcc > /dev/null \
    && rustup target list --installed 2> /dev/null | grep -qx x86_64-pc-windows-gnu; then
  cargo build --release -p eapf-fmu --lib --target x86_64-pc-windows-gnu
  win64=(--win64-lib "$target/x86_64-pc-windows-gnu/release/eapf_fmu.dll")
fi
"$python" "$root/scripts/package_fmu.py" --lib "$linux_lib" "${win64[@]}" \
    --docs "$out/docs" --md "$root/modelDescription" --out "$out" --generated "$gen"
"$python" "$root/scripts/package_fmu.py" --lib "$linux_lib" "${win64[@]}" \
    --docs "$out/docs/fmi3" --md "$root/modelDescription/fmi3" --out "$out/fmi3" --generated "$gen/fmi3"
