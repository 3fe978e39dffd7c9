#!/usr/bin/env bash
# Runs every check and test of the project (what CI runs): formatting, clippy, docs,
# the Rust tests, the no_std build for Cortex-M4F, the firmware on QEMU and the Python
# tests (Pinocchio, fmpy, toppra/ruckig, C ABI). Sets the machine up first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
PY="$PWD/.venv/bin/python"
export EAPF_PYTHON="$PY"

step() { printf '\n==== %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all -- --check
(cd firmware && cargo fmt -- --check)
(cd python && cargo fmt -- --check)

step "cargo clippy (workspace, all targets, -D warnings)"
cargo clippy --workspace --all-targets -- -D warnings

step "python crate clippy (its own workspace, -D warnings)"
# Own target folder: maturin's build environment (PYO3_CONFIG_FILE, ...) differs from a
# plain cargo run, and sharing would rebuild the wheel after every clippy run.
(cd python && PYO3_PYTHON="$PY" cargo clippy --release --all-targets -q --target-dir target/clippy -- -D warnings)

step "cargo doc (no warnings)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps -q

step "no_std core for thumbv7em-none-eabihf (no std/alloc features)"
cargo build -p eapf-core --release --target thumbv7em-none-eabihf -q
if cargo tree -p eapf-core --target thumbv7em-none-eabihf -e features -e normal | grep -E 'feature "(std|alloc)"'; then
  echo "eapf-core pulls std or alloc features on the firmware target" >&2
  exit 1
fi

step "firmware clippy"
(cd firmware && cargo clippy --release --bins --lib -q -- -D warnings)

step "cargo test (workspace)"
cargo test --workspace

step "coverage-guided fuzzing (cargo-fuzz + ASan, nightly only; corpus, regressions and 3000 seeded inputs per target, scripts/fuzz.sh)"
# Fixed seed and input count: the same exploration on every machine. Longer
# exploratory runs: scripts/fuzz.sh --seconds 600 (see ffi/fuzz/README.md).
bash scripts/fuzz.sh --runs "${EAPF_FUZZ_RUNS:-3000}" --seed 1

step "pytest (Python tests: Pinocchio, fmpy, firmware on QEMU, trajectories, C ABI)"
# One process per test file, the FMUs built once before: a file's native libraries
# (the FMUs loaded by fmpy, libcosim and Ecos in process, Pinocchio, coal) cannot
# affect another's, and a crash in one file is reported with every other file's
# result instead of ending the run. `pytest tests` runs them all in one process.
PYTHON="$PY" bash scripts/build_fmus.sh >/dev/null
failed=()
for f in tests/test_*.py; do
  printf -- '---- %s\n' "$f"
  EAPF_SKIP_FMU_BUILD=1 "$PY" -m pytest -q "$f" || failed+=("$f (exit $?)")
done
if [ ${#failed[@]} -gt 0 ]; then
  printf 'pytest failed: %s\n' "${failed[@]}" >&2
  exit 1
fi
