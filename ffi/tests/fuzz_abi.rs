//! The fuzz drivers of the C ABI (`ffi/fuzz/drivers/`) under the stable
//! toolchain, per target: every regression input (inputs that once failed),
//! then the committed corpus in order and seeded random inputs, together for
//! `EAPF_FUZZ_SECONDS` seconds (default 2: a debug `cargo test` replays part
//! of the corpus; `tests/test_ffi.py` runs the optimised build for 10 s, which
//! replays all of it). Coverage-guided fuzzing with AddressSanitizer is
//! `scripts/fuzz.sh` (nightly, cargo-fuzz).
#![allow(unsafe_code)]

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

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz")
}

/// Every file of `ffi/fuzz/<dir>/<target>/`.
fn inputs(dir: &str, target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(fuzz_dir().join(dir).join(target)) {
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
    let mut rng = XorShift(0x5EED_F00D_0000_0001 ^ target.len() as u64);
    let mut random = 0;
    while start.elapsed().as_secs_f64() < seconds() {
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
    assert!(seconds() == 0.0 || random > 10);
}

#[test]
fn abi_calls_bounded() {
    bounded("abi_calls", drivers::abi_calls::run, 1200);
}

#[test]
fn model_params_bounded() {
    bounded("model_params", drivers::model_params::run, 1600);
}

/// The sequence driver calls every function of the API (a new export that
/// the fuzzer does not know fails here).
#[test]
fn drivers_cover_every_function() {
    let api = include_str!("../fuzz/drivers/double_api.rs");
    let ops = include_str!("../fuzz/drivers/ops.rs");
    let names: Vec<&str> = api
        .lines()
        .filter_map(|l| l.strip_prefix("pub use eapf::"))
        .filter_map(|l| l.rsplit("::").next()?.strip_suffix(';'))
        .filter(|n| !n.ends_with("_t"))
        .collect();
    assert!(names.len() > 70, "{names:?}");
    for n in names {
        assert!(ops.contains(n), "the fuzz driver never calls {n}");
    }
}
