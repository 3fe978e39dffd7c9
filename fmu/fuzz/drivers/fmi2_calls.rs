//! Sequences of FMI 2.0 calls on one instance of any model (co-simulation,
//! and model exchange for the plant): experiment setup, mode changes, values
//! of every type set and got (value references sometimes unknown, pointers
//! sometimes NULL), steps, model-exchange calls, FMU states got, set, freed,
//! serialised and deserialised (the bytes sometimes corrupted), logging,
//! status queries, terminate and reset.

use super::bytes::Bytes;
use super::common::{categories, check_status, saw_message, string, touch_strings, Refs};
use eapf_fmu::fmi::variable::BaseType;
use eapf_fmu::fmi::ModelEntry;
use eapf_fmu::fmi2::abi::*;
use eapf_fmu::fmi2::types::*;
use eapf_fmu::{fmi2, fmi2Instantiate, models};
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr::{null, null_mut};

/// The logger (variadic in C, called by the library with the format `"%s"`
/// and the message as the one variadic argument; on x86_64 and aarch64 Linux
/// that argument arrives as the sixth integer argument of this non-variadic
/// callee; stable Rust cannot define a variadic function).
unsafe extern "C" fn logger(
    _env: *mut c_void,
    _name: *const c_char,
    _status: fmi2Status,
    _category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    if !format.is_null() && std::ffi::CStr::from_ptr(format).to_bytes() == b"%s" {
        saw_message(message);
    }
}

/// The callbacks of every instance (static: they outlive it).
pub fn callbacks() -> &'static fmi2CallbackFunctions {
    struct Shared(fmi2CallbackFunctions);
    // SAFETY: only function pointers and a NULL environment, never written.
    unsafe impl Sync for Shared {}
    unsafe impl Send for Shared {}
    static CALLBACKS: std::sync::OnceLock<Shared> = std::sync::OnceLock::new();
    &CALLBACKS
        .get_or_init(|| {
            // SAFETY: see `logger`.
            let logger: fmi2CallbackLogger = Some(unsafe {
                std::mem::transmute::<
                    unsafe extern "C" fn(
                        *mut c_void,
                        *const c_char,
                        fmi2Status,
                        *const c_char,
                        *const c_char,
                        *const c_char,
                    ),
                    unsafe extern "C" fn(
                        *mut c_void,
                        *const c_char,
                        fmi2Status,
                        *const c_char,
                        *const c_char,
                        ...
                    ),
                >(logger)
            });
            Shared(fmi2CallbackFunctions {
                logger,
                allocate_memory: None,
                free_memory: None,
                step_finished: None,
                component_environment: null_mut(),
            })
        })
        .0
}

/// An FMI 2.0 instance of `e` (NULL if refused).
///
/// # Safety
/// Calls the C functions.
pub unsafe fn instantiate(e: &ModelEntry, model_exchange: bool, logging: bool) -> *mut c_void {
    let name = CString::new("fuzz").unwrap();
    let guid = CString::new(fmi2::xml::guid_of(e)).unwrap();
    let kind = if model_exchange {
        FMI2_MODEL_EXCHANGE
    } else {
        FMI2_COSIMULATION
    };
    fmi2Instantiate(
        name.as_ptr(),
        kind,
        guid.as_ptr(),
        null(),
        callbacks(),
        0,
        logging as c_int,
    )
}

const SLOTS: usize = 4;

/// Runs one input; returns how many FMI calls were made.
pub fn run(data: &[u8]) -> usize {
    let mut b = Bytes::new(data);
    let models = models::registry();
    let e = &models[b.below(models.len())];
    let me_bit = b.u8() & 1 == 1;
    let me = e.model_exchange && me_bit;
    let logging = b.u8() & 1 == 1;
    let reals = Refs::fmi2(e, BaseType::Float64);
    let ints = Refs::fmi2(e, BaseType::Int32);
    let flags = Refs::fmi2(e, BaseType::Boolean);
    let strings = Refs::fmi2(e, BaseType::String);
    let nx = e.table.state_count();
    let mut calls = 1;
    unsafe {
        let c = instantiate(e, me, logging);
        assert!(!c.is_null(), "{}: instantiation refused", e.identifier);
        let mut states: [*mut c_void; SLOTS] = [null_mut(); SLOTS];
        let mut saved: Vec<u8> = Vec::new();
        let mut t = 0.0f64;
        let mut ops = 0;
        while !b.done() && ops < 64 {
            ops += 1;
            calls += 1;
            let (name, st): (&str, fmi2Status) = match b.u8() % 26 {
                0 => {
                    let (td, tol, start, sd, stop) =
                        (b.u8() & 1, b.f64(), b.f64(), b.u8() & 1, b.f64());
                    (
                        "fmi2SetupExperiment",
                        fmi2SetupExperiment(c, td as c_int, tol, start, sd as c_int, stop),
                    )
                }
                1 => (
                    "fmi2EnterInitializationMode",
                    fmi2EnterInitializationMode(c),
                ),
                2 => ("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c)),
                3 | 4 => {
                    let (vrs, n) = reals.pick(&mut b);
                    let xs: Vec<f64> = (0..n).map(|_| b.f64()).collect();
                    let p = if b.null() { null() } else { xs.as_ptr() };
                    (
                        "fmi2SetReal",
                        fmi2SetReal(c, vrs.as_ptr(), vrs.len().min(n), p),
                    )
                }
                5 | 6 => {
                    let (vrs, n) = reals.pick(&mut b);
                    let mut out = vec![0.0; n];
                    let st = fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if st == 0 {
                        assert!(out.iter().all(|x| !x.is_nan()), "fmi2GetReal: NaN on OK");
                    }
                    ("fmi2GetReal", st)
                }
                7 => {
                    let (vrs, n) = ints.pick(&mut b);
                    let xs: Vec<i32> = (0..n).map(|_| b.u32() as i32).collect();
                    (
                        "fmi2SetInteger",
                        fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), xs.as_ptr()),
                    )
                }
                8 => {
                    let (vrs, n) = ints.pick(&mut b);
                    let mut out = vec![0; n];
                    (
                        "fmi2GetInteger",
                        fmi2GetInteger(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                    )
                }
                9 => {
                    let (vrs, n) = flags.pick(&mut b);
                    // fmi2Boolean is int: anything non-zero, sometimes not 1.
                    let xs: Vec<c_int> = (0..n).map(|_| (b.u8() % 3) as c_int).collect();
                    (
                        "fmi2SetBoolean",
                        fmi2SetBoolean(c, vrs.as_ptr(), vrs.len(), xs.as_ptr()),
                    )
                }
                10 => {
                    let (vrs, n) = flags.pick(&mut b);
                    let mut out = vec![0; n];
                    (
                        "fmi2GetBoolean",
                        fmi2GetBoolean(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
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
                        "fmi2SetString",
                        fmi2SetString(c, vrs.as_ptr(), vrs.len(), ps.as_ptr()),
                    )
                }
                12 => {
                    let (vrs, n) = strings.pick(&mut b);
                    let mut out = vec![null(); n];
                    let st = fmi2GetString(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if st == 0 {
                        touch_strings(&out);
                    }
                    ("fmi2GetString", st)
                }
                13 | 14 => {
                    let h = if b.u8() & 3 == 0 {
                        b.f64()
                    } else {
                        1e-3 * (1 + b.below(20)) as f64
                    };
                    let at = if b.u8() & 7 == 0 { b.f64() } else { t };
                    let st = fmi2DoStep(c, at, h, (b.u8() & 1) as c_int);
                    if st == 0 {
                        t = at + h;
                    }
                    ("fmi2DoStep", st)
                }
                15 => {
                    let k = b.below(SLOTS);
                    ("fmi2GetFMUstate", fmi2GetFMUstate(c, &mut states[k]))
                }
                16 => {
                    let k = b.below(SLOTS);
                    ("fmi2SetFMUstate", fmi2SetFMUstate(c, states[k]))
                }
                17 => {
                    let k = b.below(SLOTS);
                    let st = fmi2FreeFMUstate(c, &mut states[k]);
                    assert!(
                        st != 0 || states[k].is_null(),
                        "fmi2FreeFMUstate: pointer kept"
                    );
                    ("fmi2FreeFMUstate", st)
                }
                18 => {
                    // Serialise a state, deserialise it into another slot:
                    // the round trip must succeed.
                    let k = b.below(SLOTS);
                    let mut size = 0usize;
                    let st = fmi2SerializedFMUstateSize(c, states[k], &mut size);
                    if st == 0 {
                        let mut buf = vec![0u8; size];
                        let wrong = b.u8() & 7 == 0;
                        let n = if wrong { b.below(size + 2) } else { size };
                        let st = fmi2SerializeFMUstate(
                            c,
                            states[k],
                            buf.as_mut_ptr() as *mut c_char,
                            n.min(size),
                        );
                        check_status("fmi2SerializeFMUstate", st);
                        if st == 0 {
                            saved = buf;
                            let j = b.below(SLOTS);
                            let mut slot = fresh(&mut states, j, c);
                            let st = fmi2DeSerializeFMUstate(
                                c,
                                saved.as_ptr() as *const c_char,
                                saved.len(),
                                &mut slot,
                            );
                            states[j] = slot;
                            assert_eq!(
                                st, 0,
                                "fmi2DeSerializeFMUstate refused what fmi2SerializeFMUstate wrote"
                            );
                        }
                    }
                    ("fmi2SerializedFMUstateSize", st)
                }
                19 => {
                    // Deserialise saved bytes, perhaps corrupted.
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
                    let st = fmi2DeSerializeFMUstate(
                        c,
                        bytes.as_ptr() as *const c_char,
                        bytes.len(),
                        &mut slot,
                    );
                    states[j] = slot;
                    if st == 0 {
                        check_status("fmi2SetFMUstate", fmi2SetFMUstate(c, states[j]));
                    }
                    ("fmi2DeSerializeFMUstate", st)
                }
                20 => {
                    let cats = categories(&mut b);
                    let ps: Vec<*const c_char> = cats.iter().map(|s| s.as_ptr()).collect();
                    (
                        "fmi2SetDebugLogging",
                        fmi2SetDebugLogging(c, (b.u8() & 1) as c_int, ps.len(), ps.as_ptr()),
                    )
                }
                21 => {
                    let kind = b.below(5) as fmi2StatusKind;
                    let (mut s, mut r, mut i, mut f, mut p) = (0, 0.0, 0, 0, null());
                    check_status("fmi2GetStatus", fmi2GetStatus(c, kind, &mut s));
                    check_status("fmi2GetRealStatus", fmi2GetRealStatus(c, kind, &mut r));
                    check_status(
                        "fmi2GetIntegerStatus",
                        fmi2GetIntegerStatus(c, kind, &mut i),
                    );
                    check_status(
                        "fmi2GetBooleanStatus",
                        fmi2GetBooleanStatus(c, kind, &mut f),
                    );
                    ("fmi2GetStringStatus", fmi2GetStringStatus(c, kind, &mut p))
                }
                22 => match b.below(3) {
                    0 => ("fmi2Terminate", fmi2Terminate(c)),
                    1 => {
                        t = 0.0;
                        ("fmi2Reset", fmi2Reset(c))
                    }
                    _ => ("fmi2CancelStep", fmi2CancelStep(c)),
                },
                _ => model_exchange(c, &mut b, nx),
            };
            check_status(name, st);
        }
        for s in states.iter_mut() {
            if !s.is_null() {
                check_status("fmi2FreeFMUstate", fmi2FreeFMUstate(c, s));
                assert!(s.is_null());
            }
        }
        fmi2FreeInstance(c);
    }
    calls
}

/// Frees the state in slot `j` (if any) and returns NULL for a new one.
unsafe fn fresh(states: &mut [*mut c_void; SLOTS], j: usize, c: *mut c_void) -> *mut c_void {
    if !states[j].is_null() {
        check_status("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut states[j]));
    }
    null_mut()
}

/// One model-exchange call (refused by co-simulation instances).
unsafe fn model_exchange(c: *mut c_void, b: &mut Bytes, nx: usize) -> (&'static str, fmi2Status) {
    let n = b.len(nx);
    let mut buf = vec![0.0; n.max(nx)];
    match b.below(8) {
        0 => ("fmi2SetTime", fmi2SetTime(c, b.f64())),
        1 => {
            for x in buf.iter_mut() {
                *x = b.f64();
            }
            (
                "fmi2SetContinuousStates",
                fmi2SetContinuousStates(c, buf.as_ptr(), n),
            )
        }
        2 => {
            let st = fmi2GetDerivatives(c, buf.as_mut_ptr(), n);
            if st == 0 {
                assert!(
                    buf.iter().all(|x| !x.is_nan()),
                    "fmi2GetDerivatives: NaN on OK"
                );
            }
            ("fmi2GetDerivatives", st)
        }
        3 => (
            "fmi2GetContinuousStates",
            fmi2GetContinuousStates(c, buf.as_mut_ptr(), n),
        ),
        4 => ("fmi2EnterEventMode", fmi2EnterEventMode(c)),
        5 => {
            let mut info: fmi2EventInfo = std::mem::zeroed();
            ("fmi2NewDiscreteStates", fmi2NewDiscreteStates(c, &mut info))
        }
        6 => (
            "fmi2EnterContinuousTimeMode",
            fmi2EnterContinuousTimeMode(c),
        ),
        _ => {
            let (mut ev, mut term) = (0, 0);
            let st = fmi2CompletedIntegratorStep(c, (b.u8() & 1) as c_int, &mut ev, &mut term);
            check_status("fmi2CompletedIntegratorStep", st);
            let mut ind = vec![0.0; 4];
            (
                "fmi2GetEventIndicators",
                fmi2GetEventIndicators(c, ind.as_mut_ptr(), b.below(2)),
            )
        }
    }
}
