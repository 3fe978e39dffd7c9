//! Fuzz drivers of the FMUs' C functions: byte strings decoded into FMI call
//! sequences, with the FMI promises checked on every call. Shared by the
//! cargo-fuzz targets (`fmu/fuzz/fuzz_targets/`, libFuzzer +
//! AddressSanitizer, nightly) and the bounded stable test
//! `fmu/tests/fuzz_fmi.rs`, which also replays the corpus and every
//! regression input.
//!
//! Checked on every call: no panic is caught at the FMI boundary (the
//! logger never reports "panic caught"); every status is a status of the
//! standard; on `OK` every real read is not NaN and every string is
//! NUL-terminated readable memory; an FMU state serialised and deserialised
//! restores; every instance and state ends cleanly (AddressSanitizer's leak
//! check). AddressSanitizer adds every out-of-bounds or freed-memory access.
#![allow(unsafe_code, dead_code, clippy::missing_safety_doc)]

#[path = "../../../ffi/fuzz/drivers/bytes.rs"]
pub mod bytes;
pub mod common;
pub mod fmi2_calls;
pub mod fmi3_calls;
pub mod fmu_state;
