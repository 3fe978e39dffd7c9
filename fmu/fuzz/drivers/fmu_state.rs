//! The FMU-state deserialiser (`fmi2DeSerializeFMUstate`,
//! `fmi3DeserializeFMUState`) on arbitrary bytes, for every model, both FMI
//! versions and both interfaces: the bytes as given, or with a valid header
//! (magic, format version, total length, checksum) so that the field decoding
//! and the model's own bytes are reached, or a real state of the instance
//! with bytes replaced and the header repaired. Whatever is accepted must
//! restore (`SetFMUstate`) and compute: a step and every real got, no NaN on
//! OK.

use super::bytes::Bytes;
use super::common::{check_status, Refs};
use super::{fmi2_calls, fmi3_calls};
use eapf_fmu::fmi::state::{fnv1a64, FORMAT_VERSION, MAGIC};
use eapf_fmu::fmi::variable::BaseType;
use eapf_fmu::fmi2::abi::*;
use eapf_fmu::fmi3::abi::*;
use eapf_fmu::models;
use std::ffi::{c_char, c_void};
use std::ptr::null_mut;

/// The FNV-1a 64 offset basis, the state checksum's (`fmu/src/fmi/state.rs`).
const CHECKSUM_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// Gives `bytes` the magic, version, total length and checksum of a state.
fn repair(bytes: &mut Vec<u8>) {
    bytes.resize(bytes.len().max(20), 0);
    bytes[..8].copy_from_slice(MAGIC);
    bytes[8..12].copy_from_slice(&FORMAT_VERSION.to_le_bytes());
    let total = (bytes.len() + 8) as u64;
    bytes[12..20].copy_from_slice(&total.to_le_bytes());
    let sum = fnv1a64(bytes, CHECKSUM_OFFSET);
    bytes.extend_from_slice(&sum.to_le_bytes());
}

/// Replaces up to 8 runs of bytes of `bytes` from the input.
fn edit(bytes: &mut [u8], b: &mut Bytes) {
    for _ in 0..b.below(9) {
        if bytes.is_empty() {
            return;
        }
        let at = b.u32() as usize % bytes.len();
        for k in 0..b.below(9) {
            if let Some(x) = bytes.get_mut(at + k) {
                *x = b.u8();
            }
        }
    }
}

/// The rest of the input as bytes.
fn rest(b: &mut Bytes) -> Vec<u8> {
    let mut out = Vec::new();
    while !b.done() {
        out.push(b.u8());
    }
    out
}

/// Runs one input; returns how many FMI calls were made.
pub fn run(data: &[u8]) -> usize {
    let mut b = Bytes::new(data);
    let models = models::registry();
    let e = &models[b.below(models.len())];
    let me_bit = b.u8() & 1 == 1;
    let me = e.model_exchange && me_bit;
    let v3 = b.u8() & 1 == 1;
    let how = b.below(3);
    let steps = b.below(4);
    let mut calls = 0;
    unsafe {
        if v3 {
            let c = fmi3_calls::instantiate(e, me, false);
            assert!(!c.is_null());
            calls += 1;
            // A real state (when the instance can give one), edited; else the input.
            let mut real = None;
            if how == 2 {
                check_status(
                    "fmi3EnterInitializationMode",
                    fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                );
                check_status("fmi3ExitInitializationMode", fmi3ExitInitializationMode(c));
                for k in 0..steps {
                    if !me {
                        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                        let st = fmi3DoStep(
                            c,
                            k as f64 * 1e-3,
                            1e-3,
                            false,
                            &mut ev,
                            &mut term,
                            &mut early,
                            &mut last,
                        );
                        check_status("fmi3DoStep", st);
                    }
                }
                let mut s = null_mut();
                let mut size = 0;
                calls += 6 + steps;
                if check_status("fmi3GetFMUState", fmi3GetFMUState(c, &mut s)) {
                    assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut size), 0);
                    let mut buf = vec![0u8; size];
                    assert_eq!(fmi3SerializeFMUState(c, s, buf.as_mut_ptr(), size), 0);
                    assert_eq!(fmi3FreeFMUState(c, &mut s), 0);
                    buf.truncate(buf.len() - 8);
                    edit(&mut buf, &mut b);
                    real = Some(buf);
                }
            }
            let mut bytes = real.unwrap_or_else(|| rest(&mut b));
            if how != 0 {
                repair(&mut bytes);
            }
            let mut s = null_mut();
            let st = fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut s);
            calls += 1;
            if check_status("fmi3DeserializeFMUState", st) {
                assert!(!s.is_null());
                calls += 3 + restored3(c, s, e);
                check_status("fmi3FreeFMUState", fmi3FreeFMUState(c, &mut s));
            } else {
                assert!(s.is_null(), "a state made from refused bytes");
            }
            fmi3FreeInstance(c);
        } else {
            let c = fmi2_calls::instantiate(e, me, false);
            assert!(!c.is_null());
            calls += 1;
            let mut real = None;
            if how == 2 {
                check_status(
                    "fmi2SetupExperiment",
                    fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                );
                check_status(
                    "fmi2EnterInitializationMode",
                    fmi2EnterInitializationMode(c),
                );
                check_status("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c));
                for k in 0..steps {
                    if !me {
                        check_status("fmi2DoStep", fmi2DoStep(c, k as f64 * 1e-3, 1e-3, 0));
                    }
                }
                let mut s: *mut c_void = null_mut();
                let mut size = 0;
                calls += 7 + steps;
                if check_status("fmi2GetFMUstate", fmi2GetFMUstate(c, &mut s)) {
                    assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), 0);
                    let mut buf = vec![0u8; size];
                    assert_eq!(
                        fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut c_char, size),
                        0
                    );
                    assert_eq!(fmi2FreeFMUstate(c, &mut s), 0);
                    buf.truncate(buf.len() - 8);
                    edit(&mut buf, &mut b);
                    real = Some(buf);
                }
            }
            let mut bytes = real.unwrap_or_else(|| rest(&mut b));
            if how != 0 {
                repair(&mut bytes);
            }
            let mut s: *mut c_void = null_mut();
            let st =
                fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s);
            calls += 1;
            if check_status("fmi2DeSerializeFMUstate", st) {
                assert!(!s.is_null());
                calls += 3 + restored2(c, s, e, me);
                check_status("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut s));
            } else {
                assert!(s.is_null(), "a state made from refused bytes");
            }
            fmi2FreeInstance(c);
        }
    }
    calls
}

/// Restores `s` and computes from it (FMI 2.0); returns the calls made.
unsafe fn restored2(
    c: *mut c_void,
    s: *mut c_void,
    e: &eapf_fmu::fmi::ModelEntry,
    me: bool,
) -> usize {
    check_status("fmi2SetFMUstate", fmi2SetFMUstate(c, s));
    let reals = Refs::fmi2(e, BaseType::Float64);
    let vrs: Vec<u32> = reals.refs.iter().map(|r| r.0).collect();
    let mut out = vec![0.0; vrs.len()];
    if check_status(
        "fmi2GetReal",
        fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
    ) {
        assert!(
            out.iter().all(|x| !x.is_nan()),
            "fmi2GetReal: NaN on OK after a restore"
        );
    }
    if !me {
        // The restored time: the step starts there (its own check refuses others).
        let mut t = 0.0;
        let _ = fmi2GetRealStatus(c, eapf_fmu::fmi2::types::FMI2_LAST_SUCCESSFUL_TIME, &mut t);
        check_status("fmi2DoStep", fmi2DoStep(c, t, 1e-3, 0));
    }
    4
}

/// Restores `s` and computes from it (FMI 3.0); returns the calls made.
unsafe fn restored3(c: *mut c_void, s: *mut c_void, e: &eapf_fmu::fmi::ModelEntry) -> usize {
    check_status("fmi3SetFMUState", fmi3SetFMUState(c, s));
    let reals = Refs::fmi3(e, BaseType::Float64);
    let vrs: Vec<u32> = reals.refs.iter().map(|r| r.0).collect();
    let n: usize = reals.refs.iter().map(|r| r.1).sum();
    let mut out = vec![0.0; n];
    if check_status(
        "fmi3GetFloat64",
        fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n),
    ) {
        assert!(
            out.iter().all(|x| !x.is_nan()),
            "fmi3GetFloat64: NaN on OK after a restore"
        );
    }
    let (mut a, mut bb, mut cc, mut last) = (false, false, false, 0.0);
    let _ = check_status(
        "fmi3DoStep",
        fmi3DoStep(c, 0.0, 1e-3, false, &mut a, &mut bb, &mut cc, &mut last),
    );
    3
}
