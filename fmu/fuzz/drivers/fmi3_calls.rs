//! Sequences of FMI 3.0 calls on one instance of any model (co-simulation,
//! and model exchange for the plant): initialisation with an experiment,
//! values of every type set and got (value references sometimes unknown,
//! counts sometimes wrong, pointers sometimes NULL; the types no model has
//! too), steps, model-exchange calls, FMU states got, set, freed, serialised
//! and deserialised (the bytes sometimes corrupted), logging, configuration
//! and step modes, terminate and reset.

use super::bytes::Bytes;
use super::common::{categories, check_status, saw_message, string, touch_strings, Refs};
use eapf_fmu::fmi::variable::BaseType;
use eapf_fmu::fmi::ModelEntry;
use eapf_fmu::fmi3::abi::*;
use eapf_fmu::fmi3::types::*;
use eapf_fmu::{fmi3, fmi3InstantiateCoSimulation, fmi3InstantiateModelExchange, models};
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

unsafe extern "C" fn logger(
    _env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    saw_message(message);
}

/// An FMI 3.0 instance of `e` (NULL if refused).
///
/// # Safety
/// Calls the C functions.
pub unsafe fn instantiate(e: &ModelEntry, model_exchange: bool, logging: bool) -> fmi3Instance {
    let name = CString::new("fuzz").unwrap();
    let token = CString::new(fmi3::xml::token_of(e)).unwrap();
    if model_exchange {
        fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            logging,
            null_mut(),
            Some(logger),
        )
    } else {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            logging,
            false,
            false,
            null(),
            0,
            null_mut(),
            Some(logger),
            None,
        )
    }
}

const SLOTS: usize = 4;

/// A value count: right 7 times in 8.
fn count(b: &mut Bytes, n: usize) -> usize {
    b.len(n)
}

/// Runs one input; returns how many FMI calls were made.
pub fn run(data: &[u8]) -> usize {
    let mut b = Bytes::new(data);
    let models = models::registry();
    let e = &models[b.below(models.len())];
    let me_bit = b.u8() & 1 == 1;
    let me = e.model_exchange && me_bit;
    let logging = b.u8() & 1 == 1;
    let reals = Refs::fmi3(e, BaseType::Float64);
    let ints = Refs::fmi3(e, BaseType::Int32);
    let flags = Refs::fmi3(e, BaseType::Boolean);
    let strings = Refs::fmi3(e, BaseType::String);
    let nx = e.table.state_count();
    let mut calls = 1;
    unsafe {
        let c = instantiate(e, me, logging);
        assert!(!c.is_null(), "{}: instantiation refused", e.identifier);
        let mut states: [fmi3FMUState; SLOTS] = [null_mut(); SLOTS];
        let mut saved: Vec<u8> = Vec::new();
        let mut t = 0.0f64;
        let mut ops = 0;
        while !b.done() && ops < 64 {
            ops += 1;
            calls += 1;
            let (name, st): (&str, fmi3Status) = match b.u8() % 26 {
                0 | 1 => {
                    let (td, tol, start, sd, stop) =
                        (b.u8() & 1 == 1, b.f64(), b.f64(), b.u8() & 1 == 1, b.f64());
                    let start = if b.u8() & 3 == 0 { start } else { 0.0 };
                    t = start;
                    (
                        "fmi3EnterInitializationMode",
                        fmi3EnterInitializationMode(c, td, tol, start, sd, stop),
                    )
                }
                2 => ("fmi3ExitInitializationMode", fmi3ExitInitializationMode(c)),
                3 | 4 => {
                    let (vrs, n) = reals.pick(&mut b);
                    let xs: Vec<f64> = (0..n).map(|_| b.f64()).collect();
                    let p = if b.null() { null() } else { xs.as_ptr() };
                    (
                        "fmi3SetFloat64",
                        fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), p, count(&mut b, n).min(n)),
                    )
                }
                5 | 6 => {
                    let (vrs, n) = reals.pick(&mut b);
                    let mut out = vec![0.0; n];
                    let st = fmi3GetFloat64(
                        c,
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                        count(&mut b, n).min(n),
                    );
                    if st == 0 {
                        assert!(out.iter().all(|x| !x.is_nan()), "fmi3GetFloat64: NaN on OK");
                    }
                    ("fmi3GetFloat64", st)
                }
                7 => {
                    let (vrs, n) = ints.pick(&mut b);
                    let xs: Vec<i32> = (0..n).map(|_| b.u32() as i32).collect();
                    (
                        "fmi3SetInt32",
                        fmi3SetInt32(c, vrs.as_ptr(), vrs.len(), xs.as_ptr(), n),
                    )
                }
                8 => {
                    let (vrs, n) = ints.pick(&mut b);
                    let mut out = vec![0; n];
                    (
                        "fmi3GetInt32",
                        fmi3GetInt32(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n),
                    )
                }
                9 => {
                    let (vrs, n) = flags.pick(&mut b);
                    let xs: Vec<bool> = (0..n).map(|_| b.u8() & 1 == 1).collect();
                    (
                        "fmi3SetBoolean",
                        fmi3SetBoolean(c, vrs.as_ptr(), vrs.len(), xs.as_ptr(), n),
                    )
                }
                10 => {
                    let (vrs, n) = flags.pick(&mut b);
                    let mut out = vec![false; n];
                    (
                        "fmi3GetBoolean",
                        fmi3GetBoolean(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n),
                    )
                }
                11 => {
                    let (vrs, n) = strings.pick(&mut b);
                    let owned: Vec<CString> = (0..n).map(|_| string(&mut b)).collect();
                    let ps: Vec<*const c_char> = owned
                        .iter()
                        .map(|s| if b.null() { null() } else { s.as_ptr() })
                        .collect();
                    (
                        "fmi3SetString",
                        fmi3SetString(c, vrs.as_ptr(), vrs.len(), ps.as_ptr(), n),
                    )
                }
                12 => {
                    let (vrs, n) = strings.pick(&mut b);
                    let mut out = vec![null(); n];
                    let st = fmi3GetString(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n);
                    if st == 0 {
                        touch_strings(&out);
                    }
                    ("fmi3GetString", st)
                }
                13 | 14 => {
                    let h = if b.u8() & 3 == 0 {
                        b.f64()
                    } else {
                        1e-3 * (1 + b.below(20)) as f64
                    };
                    let at = if b.u8() & 7 == 0 { b.f64() } else { t };
                    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                    let st = fmi3DoStep(
                        c,
                        at,
                        h,
                        b.u8() & 1 == 1,
                        &mut ev,
                        &mut term,
                        &mut early,
                        &mut last,
                    );
                    if st == 0 {
                        t = at + h;
                    }
                    ("fmi3DoStep", st)
                }
                15 => {
                    let k = b.below(SLOTS);
                    ("fmi3GetFMUState", fmi3GetFMUState(c, &mut states[k]))
                }
                16 => {
                    let k = b.below(SLOTS);
                    ("fmi3SetFMUState", fmi3SetFMUState(c, states[k]))
                }
                17 => {
                    let k = b.below(SLOTS);
                    let st = fmi3FreeFMUState(c, &mut states[k]);
                    assert!(
                        st != 0 || states[k].is_null(),
                        "fmi3FreeFMUState: pointer kept"
                    );
                    ("fmi3FreeFMUState", st)
                }
                18 => {
                    let k = b.below(SLOTS);
                    let mut size = 0usize;
                    let st = fmi3SerializedFMUStateSize(c, states[k], &mut size);
                    if st == 0 {
                        let mut buf = vec![0u8; size];
                        let n = if b.u8() & 7 == 0 {
                            b.below(size + 2)
                        } else {
                            size
                        };
                        let st = fmi3SerializeFMUState(c, states[k], buf.as_mut_ptr(), n.min(size));
                        check_status("fmi3SerializeFMUState", st);
                        if st == 0 {
                            saved = buf;
                            let j = b.below(SLOTS);
                            let mut slot = fresh(&mut states, j, c);
                            let st =
                                fmi3DeserializeFMUState(c, saved.as_ptr(), saved.len(), &mut slot);
                            states[j] = slot;
                            assert_eq!(
                                st, 0,
                                "fmi3DeserializeFMUState refused what fmi3SerializeFMUState wrote"
                            );
                        }
                    }
                    ("fmi3SerializedFMUStateSize", st)
                }
                19 => {
                    let mut bytes = saved.clone();
                    for _ in 0..b.below(4) {
                        if !bytes.is_empty() {
                            let at = (b.u32() as usize) % bytes.len();
                            bytes[at] = b.u8();
                        }
                    }
                    if b.u8() & 3 == 0 {
                        bytes.truncate(b.u32() as usize % (bytes.len() + 1));
                    }
                    let j = b.below(SLOTS);
                    let mut slot = fresh(&mut states, j, c);
                    let st = fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut slot);
                    states[j] = slot;
                    if st == 0 {
                        check_status("fmi3SetFMUState", fmi3SetFMUState(c, states[j]));
                    }
                    ("fmi3DeserializeFMUState", st)
                }
                20 => {
                    let cats = categories(&mut b);
                    let ps: Vec<*const c_char> = cats.iter().map(|s| s.as_ptr()).collect();
                    (
                        "fmi3SetDebugLogging",
                        fmi3SetDebugLogging(c, b.u8() & 1 == 1, ps.len(), ps.as_ptr()),
                    )
                }
                21 => other_types(c, &mut b),
                22 => match b.below(6) {
                    0 => ("fmi3Terminate", fmi3Terminate(c)),
                    1 => {
                        t = 0.0;
                        ("fmi3Reset", fmi3Reset(c))
                    }
                    2 => ("fmi3EnterStepMode", fmi3EnterStepMode(c)),
                    3 => ("fmi3EnterConfigurationMode", fmi3EnterConfigurationMode(c)),
                    4 => ("fmi3ExitConfigurationMode", fmi3ExitConfigurationMode(c)),
                    _ => ("fmi3EvaluateDiscreteStates", fmi3EvaluateDiscreteStates(c)),
                },
                _ => model_exchange(c, &mut b, nx),
            };
            check_status(name, st);
        }
        for s in states.iter_mut() {
            if !s.is_null() {
                check_status("fmi3FreeFMUState", fmi3FreeFMUState(c, s));
                assert!(s.is_null());
            }
        }
        fmi3FreeInstance(c);
    }
    calls
}

/// Frees the state in slot `j` (if any) and returns NULL for a new one.
unsafe fn fresh(states: &mut [fmi3FMUState; SLOTS], j: usize, c: fmi3Instance) -> fmi3FMUState {
    if !states[j].is_null() {
        check_status("fmi3FreeFMUState", fmi3FreeFMUState(c, &mut states[j]));
    }
    null_mut()
}

/// Types no model has (always refused), with arbitrary value references.
unsafe fn other_types(c: fmi3Instance, b: &mut Bytes) -> (&'static str, fmi3Status) {
    let vrs: Vec<u32> = (0..b.below(4)).map(|_| b.u32() % 64).collect();
    let n = vrs.len();
    match b.below(5) {
        0 => {
            let mut out = vec![0f32; n];
            (
                "fmi3GetFloat32",
                fmi3GetFloat32(c, vrs.as_ptr(), n, out.as_mut_ptr(), n),
            )
        }
        1 => {
            let xs = vec![b.u32() as i64; n];
            (
                "fmi3SetInt64",
                fmi3SetInt64(c, vrs.as_ptr(), n, xs.as_ptr(), n),
            )
        }
        2 => {
            let mut out = vec![0u8; n];
            (
                "fmi3GetUInt8",
                fmi3GetUInt8(c, vrs.as_ptr(), n, out.as_mut_ptr(), n),
            )
        }
        3 => {
            let mut sizes = vec![0usize; n];
            let mut out: Vec<fmi3Binary> = vec![null(); n];
            (
                "fmi3GetBinary",
                fmi3GetBinary(c, vrs.as_ptr(), n, sizes.as_mut_ptr(), out.as_mut_ptr(), n),
            )
        }
        _ => {
            let mut k = 0usize;
            let vr = vrs.first().copied().unwrap_or(0);
            (
                "fmi3GetNumberOfVariableDependencies",
                fmi3GetNumberOfVariableDependencies(c, vr, &mut k),
            )
        }
    }
}

/// One model-exchange call (refused by co-simulation instances).
unsafe fn model_exchange(c: fmi3Instance, b: &mut Bytes, nx: usize) -> (&'static str, fmi3Status) {
    let n = b.len(nx);
    let mut buf = vec![0.0; n.max(nx)];
    match b.below(9) {
        0 => ("fmi3SetTime", fmi3SetTime(c, b.f64())),
        1 => {
            for x in buf.iter_mut() {
                *x = b.f64();
            }
            (
                "fmi3SetContinuousStates",
                fmi3SetContinuousStates(c, buf.as_ptr(), n),
            )
        }
        2 => {
            let st = fmi3GetContinuousStateDerivatives(c, buf.as_mut_ptr(), n);
            if st == 0 {
                assert!(
                    buf.iter().all(|x| !x.is_nan()),
                    "fmi3GetContinuousStateDerivatives: NaN on OK"
                );
            }
            ("fmi3GetContinuousStateDerivatives", st)
        }
        3 => (
            "fmi3GetContinuousStates",
            fmi3GetContinuousStates(c, buf.as_mut_ptr(), n),
        ),
        4 => ("fmi3EnterEventMode", fmi3EnterEventMode(c)),
        5 => {
            let (mut a, mut bb, mut cc, mut d, mut e, mut t) =
                (false, false, false, false, false, 0.0);
            (
                "fmi3UpdateDiscreteStates",
                fmi3UpdateDiscreteStates(c, &mut a, &mut bb, &mut cc, &mut d, &mut e, &mut t),
            )
        }
        6 => (
            "fmi3EnterContinuousTimeMode",
            fmi3EnterContinuousTimeMode(c),
        ),
        7 => {
            let (mut k, mut m) = (0usize, 0usize);
            check_status(
                "fmi3GetNumberOfContinuousStates",
                fmi3GetNumberOfContinuousStates(c, &mut k),
            );
            (
                "fmi3GetNumberOfEventIndicators",
                fmi3GetNumberOfEventIndicators(c, &mut m),
            )
        }
        _ => {
            let (mut ev, mut term) = (false, false);
            let st = fmi3CompletedIntegratorStep(c, b.u8() & 1 == 1, &mut ev, &mut term);
            check_status("fmi3CompletedIntegratorStep", st);
            let mut ind = vec![0.0; 4];
            (
                "fmi3GetEventIndicators",
                fmi3GetEventIndicators(c, ind.as_mut_ptr(), b.below(2)),
            )
        }
    }
}
