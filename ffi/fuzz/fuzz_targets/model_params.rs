//! Coverage-guided fuzzing of arm parameters through `eapf_model_new`
//! (`drivers/model_params.rs`).
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../drivers/mod.rs"]
mod drivers;

fuzz_target!(|data: &[u8]| {
    drivers::model_params::run(data);
});
