//! Coverage-guided fuzzing of sequences of FMI 3.0 calls (`drivers/fmi3_calls.rs`).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../drivers/mod.rs"]
mod drivers;

fuzz_target!(|data: &[u8]| {
    drivers::fmi3_calls::run(data);
});
