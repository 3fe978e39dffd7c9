//! Coverage-guided fuzzing of sequences of C ABI calls on handles of every
//! kind in both precisions (`drivers/abi_calls.rs`).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../drivers/mod.rs"]
mod drivers;

fuzz_target!(|data: &[u8]| {
    drivers::abi_calls::run(data);
});
