//! Coverage-guided fuzzing of sequences of FMI 2.0 calls (`drivers/fmi2_calls.rs`).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../drivers/mod.rs"]
mod drivers;

fuzz_target!(|data: &[u8]| {
    drivers::fmi2_calls::run(data);
});
