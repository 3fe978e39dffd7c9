//! Freed instances and freed FMU states, deterministically (issue 11, item 4:
//! the heap audit of the FMUs). `fmi2FreeInstance`, `fmi2FreeFMUstate`,
//! `fmi3FreeInstance` and `fmi3FreeFMUState` clear the tag of the box before
//! freeing it; a plain store there is a dead store the optimiser may remove
//! (it did in `eapf-ffi`), after which a freed pointer would still pass the
//! tag check: a second free would free twice, and a call on it would run on
//! freed memory and return OK.
//!
//! The global allocator of this test never reuses freed memory (it leaks it,
//! contents untouched), so what a call with a freed pointer reads is exactly
//! what the free left there: the promise "a freed pointer is refused while its
//! memory is not reused" is checked without luck. Every refusal is paired with
//! the same call on a live pointer in the same instance state, which succeeds,
//! so the refusal is the freed pointer's. Meaningful in optimised builds (where
//! a plain store vanishes): `tests/test_fmu_heap.py` also runs it with
//! `--release`.
#![allow(unsafe_code)]

use eapf_fmu::fmi::{FmiVersion, ModelEntry};
use eapf_fmu::fmi2::abi::*;
use eapf_fmu::fmi2::types::*;
use eapf_fmu::fmi3::abi::*;
use eapf_fmu::fmi3::types::*;
use eapf_fmu::{fmi2, fmi2Instantiate, fmi3, fmi3InstantiateCoSimulation};
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::{c_char, c_void, CStr, CString};
use std::hint::black_box;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};

mod common;

/// Allocates from the system, never frees: freed memory keeps its last contents.
struct Quarantine;

unsafe impl GlobalAlloc for Quarantine {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, _ptr: *mut u8, _layout: Layout) {}
}

#[global_allocator]
static ALLOCATOR: Quarantine = Quarantine;

const OK2: fmi2Status = 0;
const ERROR2: fmi2Status = 3;
const OK3: fmi3Status = 0;
const ERROR3: fmi3Status = 3;
const SENTINEL: f64 = -12345.5;

/// Messages naming a free function, per instance environment (one counter
/// per test, addressed by the environment pointer).
unsafe extern "C" fn count_frees(env: *mut c_void, message: *const c_char) {
    if !env.is_null()
        && CStr::from_ptr(message)
            .to_string_lossy()
            .contains("FreeInstance")
    {
        (*(env as *const AtomicUsize)).fetch_add(1, Ordering::SeqCst);
    }
}

/// The FMI 2.0 logger (variadic in C; the library calls it with the format
/// `"%s"` and the message as the one variadic argument).
unsafe extern "C" fn logger2(
    env: *mut c_void,
    _name: *const c_char,
    _status: fmi2Status,
    _category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    if CStr::from_ptr(format).to_bytes() == b"%s" {
        count_frees(env, message);
    }
}

unsafe extern "C" fn logger3(
    env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    count_frees(env, message);
}

fn plant() -> &'static ModelEntry {
    common::entry("Gen3Plant")
}

/// The value references of the plant's joint angles (7 values).
fn q(version: FmiVersion) -> Vec<u32> {
    common::vrs(plant(), version, "q")
}

/// An initialised FMI 2.0 co-simulation instance of the plant, logging on.
unsafe fn instance2(frees: &AtomicUsize) -> *mut c_void {
    // On x86_64 and aarch64 Linux (System V / AAPCS64) the fixed arguments
    // of a variadic call are passed as in a non-variadic call and the one
    // variadic pointer argument as the next integer argument, so a
    // six-argument callee receives (env, name, status, category, "%s",
    // message); stable Rust cannot define a variadic function.
    let logger: fmi2CallbackLogger = Some(std::mem::transmute::<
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
    >(logger2));
    let functions = Box::leak(Box::new(fmi2CallbackFunctions {
        logger,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: frees as *const AtomicUsize as *mut c_void,
    }));
    let name = CString::new("freed").unwrap();
    let guid = CString::new(fmi2::xml::guid_of(plant())).unwrap();
    let c = fmi2Instantiate(
        name.as_ptr(),
        FMI2_COSIMULATION,
        guid.as_ptr(),
        null(),
        functions,
        0,
        1,
    );
    assert!(!c.is_null());
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK2);
    assert_eq!(fmi2EnterInitializationMode(c), OK2);
    assert_eq!(fmi2ExitInitializationMode(c), OK2);
    c
}

/// An initialised FMI 3.0 co-simulation instance of the plant, logging on.
unsafe fn instance3(frees: &AtomicUsize) -> fmi3Instance {
    let name = CString::new("freed").unwrap();
    let token = CString::new(fmi3::xml::token_of(plant())).unwrap();
    let i = fmi3InstantiateCoSimulation(
        name.as_ptr(),
        token.as_ptr(),
        null(),
        false,
        true,
        false,
        false,
        null(),
        0,
        frees as *const AtomicUsize as *mut c_void,
        Some(logger3),
        None,
    );
    assert!(!i.is_null());
    assert_eq!(
        fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
        OK3
    );
    assert_eq!(fmi3ExitInitializationMode(i), OK3);
    i
}

/// FMI 2.0 state calls with a live state succeed and with a freed one are
/// refused, outputs untouched, each in a fresh instance.
#[test]
fn fmi2_freed_state_refused() {
    let frees = AtomicUsize::new(0);
    // (call, expects a live state to succeed) for every function taking a state.
    type Call = unsafe fn(*mut c_void, *mut c_void) -> fmi2Status;
    let calls: [(&str, Call); 4] = [
        ("fmi2SetFMUstate", |c, s| unsafe { fmi2SetFMUstate(c, s) }),
        ("fmi2SerializedFMUstateSize", |c, s| unsafe {
            let mut size = 777usize;
            let st = fmi2SerializedFMUstateSize(c, s, &mut size);
            assert!(st == OK2 || size == 777, "size written on failure");
            st
        }),
        ("fmi2SerializeFMUstate", |c, s| unsafe {
            let mut size = 0usize;
            // The size of a live state of this instance (all states of one
            // model have one size).
            let mut live = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut live), OK2);
            assert_eq!(fmi2SerializedFMUstateSize(c, live, &mut size), OK2);
            assert_eq!(fmi2FreeFMUstate(c, &mut live), OK2);
            let mut buf = vec![0xA5u8; size];
            let st = fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut c_char, size);
            assert!(
                st == OK2 || buf.iter().all(|b| *b == 0xA5),
                "bytes written on failure"
            );
            st
        }),
        ("fmi2FreeFMUstate", |c, s| unsafe {
            let mut p = s;
            let st = fmi2FreeFMUstate(c, &mut p);
            assert!(st == OK2 || p == s, "pointer changed on failure");
            st
        }),
    ];
    for (name, call) in calls {
        unsafe {
            let c = instance2(&frees);
            let mut live = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut live), OK2);
            assert_eq!(call(c, live), OK2, "{name} on a live state");
            let mut s = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut s), OK2);
            let freed = s;
            assert_eq!(black_box(fmi2FreeFMUstate)(c, &mut s), OK2);
            assert!(s.is_null(), "fmi2FreeFMUstate sets the pointer to NULL");
            assert_eq!(call(c, freed), ERROR2, "{name} on a freed state");
            fmi2FreeInstance(c);
        }
    }
}

/// FMI 3.0: the same.
#[test]
fn fmi3_freed_state_refused() {
    let frees = AtomicUsize::new(0);
    type Call = unsafe fn(fmi3Instance, fmi3FMUState) -> fmi3Status;
    let calls: [(&str, Call); 4] = [
        ("fmi3SetFMUState", |c, s| unsafe { fmi3SetFMUState(c, s) }),
        ("fmi3SerializedFMUStateSize", |c, s| unsafe {
            let mut size = 777usize;
            let st = fmi3SerializedFMUStateSize(c, s, &mut size);
            assert!(st == OK3 || size == 777, "size written on failure");
            st
        }),
        ("fmi3SerializeFMUState", |c, s| unsafe {
            let mut size = 0usize;
            let mut live = null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut live), OK3);
            assert_eq!(fmi3SerializedFMUStateSize(c, live, &mut size), OK3);
            assert_eq!(fmi3FreeFMUState(c, &mut live), OK3);
            let mut buf = vec![0xA5u8; size];
            let st = fmi3SerializeFMUState(c, s, buf.as_mut_ptr(), size);
            assert!(
                st == OK3 || buf.iter().all(|b| *b == 0xA5),
                "bytes written on failure"
            );
            st
        }),
        ("fmi3FreeFMUState", |c, s| unsafe {
            let mut p = s;
            let st = fmi3FreeFMUState(c, &mut p);
            assert!(st == OK3 || p == s, "pointer changed on failure");
            st
        }),
    ];
    for (name, call) in calls {
        unsafe {
            let c = instance3(&frees);
            let mut live = null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut live), OK3);
            assert_eq!(call(c, live), OK3, "{name} on a live state");
            let mut s = null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut s), OK3);
            let freed = s;
            assert_eq!(black_box(fmi3FreeFMUState)(c, &mut s), OK3);
            assert!(s.is_null(), "fmi3FreeFMUState sets the pointer to NULL");
            assert_eq!(call(c, freed), ERROR3, "{name} on a freed state");
            fmi3FreeInstance(c);
        }
    }
}

/// A freed FMI 2.0 instance: every call is refused (outputs untouched) and a
/// second free does nothing (the instance is dropped once: one
/// "fmi2FreeInstance" message).
#[test]
fn fmi2_freed_instance_refused() {
    let frees = AtomicUsize::new(0);
    let vr = q(FmiVersion::V2);
    unsafe {
        let c = instance2(&frees);
        let mut q = [SENTINEL; 7];
        assert_eq!(fmi2GetReal(c, vr.as_ptr(), vr.len(), q.as_mut_ptr()), OK2);
        assert!(q.iter().all(|x| *x != SENTINEL));
        black_box(fmi2FreeInstance)(c);
        assert_eq!(frees.load(Ordering::SeqCst), 1);
        let mut q = [SENTINEL; 7];
        assert_eq!(
            fmi2GetReal(c, vr.as_ptr(), vr.len(), q.as_mut_ptr()),
            ERROR2
        );
        assert_eq!(q, [SENTINEL; 7], "output written by a freed instance");
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), ERROR2);
        let mut s = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), ERROR2);
        assert!(s.is_null());
        assert_eq!(fmi2Reset(c), ERROR2);
        for _ in 0..3 {
            black_box(fmi2FreeInstance)(c);
        }
        assert_eq!(
            frees.load(Ordering::SeqCst),
            1,
            "a freed instance freed again"
        );
    }
}

/// A freed FMI 3.0 instance: the same.
#[test]
fn fmi3_freed_instance_refused() {
    let frees = AtomicUsize::new(0);
    let vr = q(FmiVersion::V3);
    unsafe {
        let c = instance3(&frees);
        let mut q = [SENTINEL; 7];
        assert_eq!(
            fmi3GetFloat64(c, vr.as_ptr(), vr.len(), q.as_mut_ptr(), 7),
            OK3
        );
        assert!(q.iter().all(|x| *x != SENTINEL));
        black_box(fmi3FreeInstance)(c);
        assert_eq!(frees.load(Ordering::SeqCst), 1);
        let mut q = [SENTINEL; 7];
        assert_eq!(
            fmi3GetFloat64(c, vr.as_ptr(), vr.len(), q.as_mut_ptr(), 7),
            ERROR3
        );
        assert_eq!(q, [SENTINEL; 7], "output written by a freed instance");
        let mut s = null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut s), ERROR3);
        assert!(s.is_null());
        assert_eq!(fmi3Reset(c), ERROR3);
        for _ in 0..3 {
            black_box(fmi3FreeInstance)(c);
        }
        assert_eq!(
            frees.load(Ordering::SeqCst),
            1,
            "a freed instance freed again"
        );
    }
}
