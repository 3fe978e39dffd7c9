//! Coverage-guided fuzzing of the FMU-state deserialiser on arbitrary bytes (`drivers/fmu_state.rs`).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../drivers/mod.rs"]
mod drivers;

fuzz_target!(|data: &[u8]| {
    drivers::fmu_state::run(data);
});
