#!/usr/bin/env bash
# Coverage-guided fuzzing (cargo-fuzz: libFuzzer + AddressSanitizer) of every target of
# the cargo-fuzz directories given (default: every `*/fuzz` of the repository with a
# `[package.metadata] cargo-fuzz = true` Cargo.toml, e.g. ffi/fuzz, fmu/fuzz), each for
# a bounded time, starting from its committed corpus (`<dir>/corpus/<target>/`) and its
# regression inputs (`<dir>/regressions/<target>/`, inputs that once crashed).
#
#   scripts/fuzz.sh [--seconds N | --runs N [--seed S]] [--update-corpus] [DIR ...]
#
# --seconds N       fuzzing time per target (default: $EAPF_FUZZ_SECONDS, else 60)
# --runs N          instead: N inputs per target from a fixed seed (--seed, default 1), so
#                   that a run explores the same inputs on every machine (what CI runs;
#                   exploration by time finds different inputs on a faster or slower machine)
# --update-corpus   keep what the run finds: merge it into the committed corpus
#                   (`cargo fuzz cmin`); without it the committed corpus is read only
# EAPF_FUZZ_MAX_LEN longest input libFuzzer makes (default 4096 bytes)
#
# Needs the nightly toolchain (`-Zsanitizer`); without one it says so and exits 0 (the
# bounded stable tests of the same drivers still run in `cargo test`). Installs
# cargo-fuzz (pinned) when missing. Exits 1 on a crash, a leak, a timeout (10 s per
# input) or an out-of-memory (2 GiB); the input is then in
# `<dir>/artifacts/<target>/`: copy it to `<dir>/regressions/<target>/` (the stable test
# replays it), fix the bug, rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
CARGO_FUZZ_VERSION=0.13.2

seconds=${EAPF_FUZZ_SECONDS:-60}
runs=""
seed=1
update=0
dirs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --update-corpus) update=1; shift ;;
    -h|--help) sed -n '2,23p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1 (try --help)" >&2; exit 2 ;;
    *) dirs+=("$1"); shift ;;
  esac
done
if [ ${#dirs[@]} -eq 0 ]; then
  for toml in */fuzz/Cargo.toml; do
    [ -f "$toml" ] && grep -q 'cargo-fuzz = true' "$toml" && dirs+=("$(dirname "$toml")")
  done
fi

if ! rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
  echo "fuzz.sh: no nightly toolchain: coverage-guided fuzzing skipped"
  exit 0
fi
if ! cargo fuzz --version 2>/dev/null | grep -q "$CARGO_FUZZ_VERSION"; then
  echo "fuzz.sh: cargo install --locked cargo-fuzz@$CARGO_FUZZ_VERSION"
  cargo install -q --locked "cargo-fuzz@$CARGO_FUZZ_VERSION"
fi

status=0
for dir in "${dirs[@]}"; do
  crate=$(dirname "$dir")
  name=$(basename "$dir")
  targets=$(cd "$crate" && cargo +nightly fuzz list --fuzz-dir "$name")
  (cd "$crate" && cargo +nightly fuzz build --fuzz-dir "$name" >/dev/null)
  for t in $targets; do
    corpus="$ROOT/$dir/corpus/$t"
    regressions="$ROOT/$dir/regressions/$t"
    mkdir -p "$corpus"
    fresh=$(mktemp -d)
    inputs=("$fresh" "$corpus")
    [ -d "$regressions" ] && inputs+=("$regressions")
    if [ -n "$runs" ]; then
      budget=(-runs="$runs" -seed="$seed")
      echo "==== fuzz $dir $t: $runs inputs, seed $seed"
    else
      budget=(-max_total_time="$seconds")
      echo "==== fuzz $dir $t: ${seconds} s"
    fi
    log=$(mktemp)
    if (cd "$crate" && cargo +nightly fuzz run --fuzz-dir "$name" "$t" "${inputs[@]}" -- \
          "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -max_len="${EAPF_FUZZ_MAX_LEN:-4096}" -len_control=0 \
          -print_final_stats=1 \
          >"$log" 2>&1); then
      grep -E '^(stat::number_of_executed_units|stat::new_units_added|Done)|DONE' "$log" | tail -4
    else
      tail -60 "$log"
      echo "fuzz.sh: $dir $t FAILED: see $dir/artifacts/$t/ (copy the input to $dir/regressions/$t/)" >&2
      status=1
    fi
    rm -f "$log"
    if [ "$update" = 1 ]; then
      cp -n "$fresh"/* "$corpus"/ 2>/dev/null || true
      (cd "$crate" && cargo +nightly fuzz cmin --fuzz-dir "$name" "$t" "$corpus" >/dev/null 2>&1) || true
    fi
    rm -rf "$fresh"
  done
done
exit $status
