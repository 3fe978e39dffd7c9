#!/usr/bin/env bash
# Checks that the project builds with its MSRV (`rust-version` in the root Cargo.toml):
# the workspace (every target) and the firmware, with the committed lock files.
# Installs that toolchain with rustup when missing (a download from the Rust project,
# so this is not part of scripts/test.sh: CI reaches only crates.io, PyPI, Debian and
# npm). Clippy's `incompatible_msrv` lint, which test.sh runs, catches newer std APIs;
# this also catches newer language features and dependencies that need a newer rustc.
# Cost on 2 cores: about 3 CPU-minutes (7 wall-minutes on a loaded machine).
set -euo pipefail
cd "$(dirname "$0")/.."
msrv=$(sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml)
[ -n "$msrv" ] || { echo "check_msrv: no rust-version in Cargo.toml" >&2; exit 1; }
rustup toolchain list | grep -q "^$msrv" || rustup toolchain install "$msrv" --profile minimal
rustup target list --toolchain "$msrv" --installed | grep -qx thumbv7em-none-eabihf \
  || rustup target add --toolchain "$msrv" thumbv7em-none-eabihf
echo "check_msrv: Rust $msrv"
cargo "+$msrv" check --locked --workspace --all-targets
(cd firmware && cargo "+$msrv" check --locked --bins --lib)
cargo "+$msrv" check --locked -p eapf-core --target thumbv7em-none-eabihf
echo "check_msrv: the workspace and the firmware build with Rust $msrv"
