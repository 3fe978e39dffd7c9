//! The fuzz drivers of the FMI functions (`fmu/fuzz/drivers/`) under the
//! stable toolchain, per target: every regression input (inputs that once
//! failed), then the committed corpus in order and seeded random inputs,
//! together for `EAPF_FUZZ_SECONDS` seconds (default 2: a debug `cargo test`
//! replays part of the corpus; `tests/test_fmu_heap.py` runs the optimised
//! build for 10 s). Coverage-guided fuzzing with AddressSanitizer is
//! `scripts/fuzz.sh fmu/fuzz` (nightly, cargo-fuzz).
#![allow(unsafe_code)]
// The drivers' FMI 2.0 logger relies on the System V / AAPCS64 variadic
// convention (see `drivers/fmi2_calls.rs`).
#![cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]

#[path = "../fuzz/drivers/mod.rs"]
mod drivers;

use std::path::{Path, PathBuf};

struct XorShift(u64);
impl XorShift {
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.0 = x;
        x
    }
}

/// Every file of `fmu/fuzz/<dir>/<target>/`, sorted.
fn inputs(dir: &str, target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join(dir)
        .join(target);
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(root) {
        for e in entries.flatten() {
            let p = e.path();
            if p.is_file() {
                out.push((p.clone(), std::fs::read(&p).expect("readable input")));
            }
        }
    }
    out.sort();
    out
}

fn seconds() -> f64 {
    std::env::var("EAPF_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2.0)
}

fn bounded(target: &str, run: fn(&[u8]) -> usize, max_len: u64) {
    let mut calls = 0;
    let mut replayed = 0;
    for (path, data) in inputs("regressions", target) {
        eprintln!("replay {}", path.display());
        calls += run(&data);
        replayed += 1;
    }
    let start = std::time::Instant::now();
    let corpus = inputs("corpus", target);
    let mut corpus_replayed = 0;
    for (_, data) in &corpus {
        if start.elapsed().as_secs_f64() > 0.8 * seconds() {
            break;
        }
        calls += run(data);
        corpus_replayed += 1;
    }
    replayed += corpus_replayed;
    let mut rng = XorShift(0x5EED_F00D_0000_0002 ^ target.len() as u64);
    let mut random = 0;
    while start.elapsed().as_secs_f64() < seconds() || random < 10 {
        let n = (rng.next() % max_len) as usize;
        let data: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
        calls += run(&data);
        random += 1;
    }
    println!(
        "fuzz {target}: {replayed} corpus and regression inputs ({corpus_replayed} of {} corpus), \
         {random} random inputs, {calls} calls",
        corpus.len()
    );
}

#[test]
fn fmi2_calls_bounded() {
    bounded("fmi2_calls", drivers::fmi2_calls::run, 600);
}

#[test]
fn fmi3_calls_bounded() {
    bounded("fmi3_calls", drivers::fmi3_calls::run, 600);
}

#[test]
fn fmu_state_bounded() {
    bounded("fmu_state", drivers::fmu_state::run, 400);
}

/// The drivers catch what they promise to: a caught panic fails the check.
#[test]
#[should_panic(expected = "a panic reached the FMI boundary")]
fn panic_detector_fires() {
    unsafe {
        drivers::common::saw_message(
            c"fmi2DoStep: internal error (panic caught); instance must be reset or freed".as_ptr(),
        )
    };
    drivers::common::assert_no_panic("test");
}
