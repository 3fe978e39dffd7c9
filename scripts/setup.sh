#!/usr/bin/env bash
# Installs everything a fresh machine (Rust toolchain, gcc, Python 3.11, pip) lacks:
# the Arm cross toolchain and QEMU (apt), MinGW and the thumbv7em and
# x86_64-pc-windows-gnu targets (rustup, for the firmware and the FMUs' win64 binaries)
# and the locked Python packages (tests/requirements.txt) in a virtual environment at
# .venv (pip, hash-checked).
# Idempotent: steps already done are skipped quickly.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi qemu-system-arm libeigen3-dev gcc-mingw-w64-x86-64 libtbb12)
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: apt-get install ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

for t in thumbv7em-none-eabihf x86_64-pc-windows-gnu; do
  rustup target list --installed | grep -qx "$t" || rustup target add "$t"
done
for c in rustfmt clippy; do
  rustup component list --installed | grep -q "^$c" || rustup component add "$c"
done
# Coverage-guided fuzzing (scripts/fuzz.sh: cargo-fuzz, libFuzzer + AddressSanitizer) needs
# the nightly toolchain; where it is installed, cargo-fuzz (pinned, ~1 min to build) too.
CARGO_FUZZ_VERSION=0.13.2
if rustup toolchain list 2>/dev/null | grep -q '^nightly' \
    && ! cargo fuzz --version 2>/dev/null | grep -q "$CARGO_FUZZ_VERSION"; then
  echo "setup: cargo install --locked cargo-fuzz@$CARGO_FUZZ_VERSION"
  cargo install -q --locked "cargo-fuzz@$CARGO_FUZZ_VERSION"
fi

# Python: the lock tests/requirements.txt (every package pinned and hashed; edit
# tests/requirements.in and run scripts/lock_python.sh to change it), installed with
# --require-hashes, again whenever the lock changes (stamp: its sha256 in .venv).
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
lock_sum=$(sha256sum tests/requirements.txt | cut -d' ' -f1)
if [ "$(cat .venv/.requirements.sha256 2>/dev/null)" != "$lock_sum" ]; then
  echo "setup: pip install --require-hashes -r tests/requirements.txt"
  .venv/bin/python -m pip install -q --disable-pip-version-check --require-hashes -r tests/requirements.txt
  echo "$lock_sum" > .venv/.requirements.sha256
fi
# The Python package `eapf` (python/: PyO3 + maturin): its abi3 wheel (one for CPython
# >= 3.9) built into python/target/wheels and installed into .venv, so the tests exercise
# the wheel users get; cargo rebuilds only what changed.
rm -f python/target/wheels/eapf-*.whl
if ! log=$(PYO3_PYTHON="$PWD/.venv/bin/python" .venv/bin/maturin build --release -q \
    -m python/Cargo.toml -o python/target/wheels 2>&1); then
  echo "$log" >&2
  echo "setup: the eapf wheel did not build" >&2
  exit 1
fi
.venv/bin/python -m pip install -q --force-reinstall --no-deps python/target/wheels/eapf-*.whl
.venv/bin/python -c "import eapf" || { echo "setup: the eapf package did not build" >&2; exit 1; }
echo "setup: done (Python: .venv/bin/python)"
