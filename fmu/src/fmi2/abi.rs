//! The exported FMI 2.0 functions (`fmi2Functions.h`): the 34 common and
//! co-simulation functions and the 10 of model exchange.
//!
//! Each one checks its pointers, turns them into slices and calls the safe
//! [`Instance`]; the body runs inside `catch_unwind`, so a panic becomes
//! `fmi2Error` (logged, instance in the error state) and never unwinds into
//! C. Instances are independent boxes; nothing here is global.
//! `fmi2Instantiate` is exported by the crate root, which passes its models
//! to [`instantiate`].
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::types::*;
use super::xml::guid_of;
use crate::fmi::instance::{Instance, Outcome};
use crate::fmi::logger::{Logger, Sink, Status};
use crate::fmi::model::{FmiVersion, Interface, ModelEntry};
use crate::fmi::pointers::{clear_tag, null, slice, slice_mut};
use std::ffi::{c_char, c_double, c_int, c_uint, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

const ERROR: fmi2Status = Status::Error as fmi2Status;

/// An FMU state handed to the importer: a tagged box around the bytes of
/// [`Instance::snapshot`], so a stray pointer is recognised (by the tag)
/// before its bytes are trusted.
struct StateBlob {
    tag: u64,
    bytes: Vec<u8>,
}
const STATE_TAG: u64 = 0x4541_5046_5354_4132; // "EAPFSTA2"

/// The box behind every `fmi2Component`: the tag tells an FMI 2.0 instance
/// from anything else before it is used.
pub(crate) struct Component {
    tag: u64,
    inst: Instance,
}
const COMPONENT_TAG: u64 = 0x4541_5046_494e_5332; // "EAPFINS2"

/// Runs `body` on the instance behind `c` as FMI function `func`, catching panics.
unsafe fn with_instance(
    c: *mut c_void,
    func: &str,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    let comp = c as *mut Component;
    if (*comp).tag != COMPONENT_TAG {
        return ERROR;
    }
    let inst = &mut (*comp).inst as *mut Instance;
    let result = catch_unwind(AssertUnwindSafe(|| (*inst).run(func, body)));
    match result {
        Ok(status) => status as fmi2Status,
        Err(_) => {
            let inst = &mut *inst;
            inst.fail(
                func,
                "internal error (panic caught); instance must be reset or freed",
            );
            ERROR
        }
    }
}

/// The logger sink for the importer's variadic `fmi2CallbackLogger`: always
/// called with the format `"%s"` so that a `%` in a message is never read as
/// a conversion.
fn sink(cb: fmi2CallbackLogger, env: *mut c_void, name: &str) -> Option<Sink> {
    let cb = cb?;
    let name = crate::fmi::logger::to_cstring(name);
    Some(Box::new(move |status, category, message| {
        // SAFETY: `cb` is the importer's logger (C variadic); the format is
        // the literal "%s" and its one argument a NUL-terminated string
        // that lives until the call returns.
        unsafe {
            cb(
                env,
                name.as_ptr(),
                status as fmi2Status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }))
}

/// `fmi2Instantiate` over `models`: returns NULL (after logging why, when a
/// logger is given) for a NULL/empty instance name, NULL callbacks or
/// logger, an interface the model does not offer, or a GUID of no model.
/// `fmuResourceLocation` may be NULL (no resources are used).
pub unsafe fn instantiate(
    models: &'static [ModelEntry],
    instanceName: *const c_char,
    fmuType: fmi2Type,
    fmuGUID: *const c_char,
    fmuResourceLocation: *const c_char,
    functions: *const fmi2CallbackFunctions,
    visible: c_int,
    loggingOn: c_int,
) -> *mut c_void {
    let _ = (fmuResourceLocation, visible);
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let f = &*functions;
        if f.logger.is_none() {
            return std::ptr::null_mut();
        }
        let name = if instanceName.is_null() {
            String::new()
        } else {
            CStr::from_ptr(instanceName).to_string_lossy().into_owned()
        };
        let logger = Logger::new(
            sink(f.logger, f.component_environment, &name),
            &name,
            loggingOn != 0,
        );
        let refuse = |msg: String| {
            logger.log(Status::Error, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        if name.trim().is_empty() {
            return refuse("instanceName is NULL or empty".into());
        }
        if fmuGUID.is_null() {
            return refuse(null("fmuGUID"));
        }
        let guid = CStr::from_ptr(fmuGUID).to_string_lossy();
        let Some(entry) = models.iter().find(|e| guid_of(e) == guid) else {
            return refuse(format!(
                "GUID {guid} matches no model of this library (built for {:?})",
                models
                    .iter()
                    .map(|e| (e.identifier, guid_of(e)))
                    .collect::<Vec<_>>()
            ));
        };
        let interface = match fmuType {
            FMI2_COSIMULATION => Interface::CoSimulation,
            FMI2_MODEL_EXCHANGE if entry.model_exchange => Interface::ModelExchange,
            FMI2_MODEL_EXCHANGE => {
                return refuse(format!(
                    "{} is a co-simulation FMU only (fmuType = fmi2ModelExchange refused)",
                    entry.identifier
                ))
            }
            t => return refuse(format!("fmuType = {t}: expected 0 or 1")),
        };
        let inst = Instance::new(entry, guid_of(entry), FmiVersion::V2, interface, logger);
        inst.logger.log(Status::Ok, "fmi2Instantiate");
        Box::into_raw(Box::new(Component {
            tag: COMPONENT_TAG,
            inst,
        })) as *mut c_void
    }));
    r.unwrap_or(std::ptr::null_mut())
}

// ---------------------------------------------------------------- common

/// `fmi2GetTypesPlatform`: `"default"`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2FreeInstance` (NULL is ignored).
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    if c.is_null() || (*(c as *mut Component)).tag != COMPONENT_TAG {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let comp = c as *mut Component;
        (*comp).inst.logger.log(Status::Ok, "fmi2FreeInstance");
        clear_tag(std::ptr::addr_of_mut!((*comp).tag));
        drop(Box::from_raw(comp));
    }));
}

/// `fmi2SetDebugLogging`: `nCategories = 0` switches all categories; an
/// unknown category is an error.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    loggingOn: c_int,
    nCategories: usize,
    categories: *const *const c_char,
) -> fmi2Status {
    with_instance(c, "fmi2SetDebugLogging", |inst| {
        let cats = slice(categories, nCategories).ok_or_else(|| null("categories"))?;
        let mut names = Vec::with_capacity(cats.len());
        for p in cats {
            if p.is_null() {
                return Err(null("a category"));
            }
            names.push(CStr::from_ptr(*p).to_string_lossy().into_owned());
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        inst.set_debug_logging(loggingOn != 0, &refs)
    })
}

/// `fmi2SetupExperiment`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    toleranceDefined: c_int,
    tolerance: c_double,
    startTime: c_double,
    stopTimeDefined: c_int,
    stopTime: c_double,
) -> fmi2Status {
    with_instance(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
}

/// `fmi2EnterInitializationMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode()
    })
}

/// `fmi2ExitInitializationMode`: `fmi2Warning` when the model runs on in a
/// documented degraded mode (the controller's failed plan: it holds).
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

/// `fmi2Terminate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2Terminate", |i| i.terminate())
}

/// `fmi2Reset`: start values, instantiated state.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2Reset", |i| i.reset())
}

// ---------------------------------------------------------------- get/set

/// `fmi2GetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *mut c_double,
) -> fmi2Status {
    with_instance(c, "fmi2GetReal", |i| {
        let vr = slice(vr, nvr).ok_or_else(|| null("vr"))?;
        let out = slice_mut(value, nvr).ok_or_else(|| null("value"))?;
        i.get_float64(vr, out)
    })
}

/// `fmi2GetInteger`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *mut c_int,
) -> fmi2Status {
    with_instance(c, "fmi2GetInteger", |i| {
        let vr = slice(vr, nvr).ok_or_else(|| null("vr"))?;
        let out = slice_mut(value, nvr).ok_or_else(|| null("value"))?;
        i.get_int32(vr, out)
    })
}

/// `fmi2GetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *mut c_int,
) -> fmi2Status {
    with_instance(c, "fmi2GetBoolean", |i| {
        let vr = slice(vr, nvr).ok_or_else(|| null("vr"))?;
        let out = slice_mut(value, nvr).ok_or_else(|| null("value"))?;
        let mut b = vec![false; nvr];
        let s = i.get_boolean(vr, &mut b)?;
        for (o, x) in out.iter_mut().zip(b) {
            *o = x as c_int;
        }
        Ok(s)
    })
}

/// `fmi2GetString`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *mut *const c_char,
) -> fmi2Status {
    with_instance(c, "fmi2GetString", |i| {
        let vr = slice(vr, nvr).ok_or_else(|| null("vr"))?;
        let out = slice_mut(value, nvr).ok_or_else(|| null("value"))?;
        i.get_string_ptrs(vr, out)
    })
}

/// `fmi2SetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const c_double,
) -> fmi2Status {
    with_instance(c, "fmi2SetReal", |i| {
        let vr = slice(vr, nvr).ok_or_else(|| null("vr"))?;
        let x = slice(value, nvr).ok_or_else(|| null("value"))?;
        i.set_float64(vr, x)
    })
}

/// `fmi2SetInteger`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const c_int,
) -> fmi2Status {
    with_instance(c, "fmi2SetInteger", |i| {
        let vr = slice(vr, nvr).ok_or_else(|| null("vr"))?;
        let x = slice(value, nvr).ok_or_else(|| null("value"))?;
        i.set_int32(vr, x)
    })
}

/// `fmi2SetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const c_int,
) -> fmi2Status {
    with_instance(c, "fmi2SetBoolean", |i| {
        let vr = slice(vr, nvr).ok_or_else(|| null("vr"))?;
        let x = slice(value, nvr).ok_or_else(|| null("value"))?;
        let b: Vec<bool> = x.iter().map(|v| *v != 0).collect();
        i.set_boolean(vr, &b)
    })
}

/// `fmi2SetString`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    value: *const *const c_char,
) -> fmi2Status {
    with_instance(c, "fmi2SetString", |i| {
        let vr = slice(vr, nvr).ok_or_else(|| null("vr"))?;
        let x = slice(value, nvr).ok_or_else(|| null("value"))?;
        let s: Vec<Option<&CStr>> = x
            .iter()
            .map(|p| (!p.is_null()).then(|| CStr::from_ptr(*p)))
            .collect();
        i.set_string(vr, &s)
    })
}

// ---------------------------------------------------------------- FMU state

/// `fmi2GetFMUstate`: a new state, or overwrites `*FMUstate` if it is one.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: *mut c_void, FMUstate: *mut *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2GetFMUstate", |i| {
        if FMUstate.is_null() {
            return Err(null("FMUstate"));
        }
        let bytes = i.snapshot()?;
        let existing = *FMUstate as *mut StateBlob;
        if !existing.is_null() && (*existing).tag == STATE_TAG {
            (*existing).bytes = bytes;
        } else {
            let blob = Box::new(StateBlob {
                tag: STATE_TAG,
                bytes,
            });
            *FMUstate = Box::into_raw(blob) as *mut c_void;
        }
        Ok(Status::Ok)
    })
}

unsafe fn blob<'a>(p: *mut c_void) -> Result<&'a mut StateBlob, String> {
    if p.is_null() {
        return Err(null("FMUstate"));
    }
    let b = &mut *(p as *mut StateBlob);
    if b.tag != STATE_TAG {
        return Err("FMUstate was not created by this library's FMI 2.0 functions".into());
    }
    Ok(b)
}

/// `fmi2SetFMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: *mut c_void, FMUstate: *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2SetFMUstate", |i| {
        let b = blob(FMUstate)?;
        i.restore(&b.bytes)
    })
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to NULL (NULL is ignored).
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: *mut c_void,
    FMUstate: *mut *mut c_void,
) -> fmi2Status {
    with_instance(c, "fmi2FreeFMUstate", |_| {
        if FMUstate.is_null() || (*FMUstate).is_null() {
            return Ok(Status::Ok);
        }
        blob(*FMUstate)?;
        let b = *FMUstate as *mut StateBlob;
        clear_tag(std::ptr::addr_of_mut!((*b).tag));
        drop(Box::from_raw(b));
        *FMUstate = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// `fmi2SerializedFMUstateSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: *mut c_void,
    FMUstate: *mut c_void,
    size: *mut usize,
) -> fmi2Status {
    with_instance(c, "fmi2SerializedFMUstateSize", |_| {
        if size.is_null() {
            return Err(null("size"));
        }
        *size = blob(FMUstate)?.bytes.len();
        Ok(Status::Ok)
    })
}

/// `fmi2SerializeFMUstate`: `size` must equal `fmi2SerializedFMUstateSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: *mut c_void,
    FMUstate: *mut c_void,
    serializedState: *mut c_char,
    size: usize,
) -> fmi2Status {
    with_instance(c, "fmi2SerializeFMUstate", |_| {
        let b = blob(FMUstate)?;
        if b.bytes.len() != size {
            return Err(format!(
                "size = {size}, expected {} (fmi2SerializedFMUstateSize)",
                b.bytes.len()
            ));
        }
        let out =
            slice_mut(serializedState as *mut u8, size).ok_or_else(|| null("serializedState"))?;
        out.copy_from_slice(&b.bytes);
        Ok(Status::Ok)
    })
}

/// `fmi2DeSerializeFMUstate`: validates the bytes (magic, version, length,
/// checksum, model and GUID, and by rebuilding the model from them) and
/// creates a state.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: *mut c_void,
    serializedState: *const c_char,
    size: usize,
    FMUstate: *mut *mut c_void,
) -> fmi2Status {
    with_instance(c, "fmi2DeSerializeFMUstate", |i| {
        if FMUstate.is_null() {
            return Err(null("FMUstate"));
        }
        let bytes =
            slice(serializedState as *const u8, size).ok_or_else(|| null("serializedState"))?;
        i.validate_state(bytes)?;
        let blob = Box::new(StateBlob {
            tag: STATE_TAG,
            bytes: bytes.to_vec(),
        });
        *FMUstate = Box::into_raw(blob) as *mut c_void;
        Ok(Status::Ok)
    })
}

// ---------------------------------------------------------------- unsupported

/// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative`
/// is false), so calling it is an error.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: *mut c_void,
    vUnknown_ref: *const c_uint,
    nUnknown: usize,
    vKnown_ref: *const c_uint,
    nKnown: usize,
    dvKnown: *const c_double,
    dvUnknown: *mut c_double,
) -> fmi2Status {
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    with_instance(c, "fmi2GetDirectionalDerivative", |_| {
        Err("not supported: providesDirectionalDerivative=\"false\" in modelDescription.xml".into())
    })
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs` false;
/// inputs are held constant over a step).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    order: *const c_int,
    value: *const c_double,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    with_instance(c, "fmi2SetRealInputDerivatives", |_| {
        Err(
            "not supported: canInterpolateInputs=\"false\" (inputs are held constant over a step)"
                .into(),
        )
    })
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder` 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: *mut c_void,
    vr: *const c_uint,
    nvr: usize,
    order: *const c_int,
    value: *mut c_double,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    with_instance(c, "fmi2GetRealOutputDerivatives", |_| {
        Err("not supported: maxOutputDerivativeOrder=\"0\"".into())
    })
}

// ---------------------------------------------------------------- co-simulation

/// `fmi2DoStep`: synchronous.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: *mut c_void,
    currentCommunicationPoint: c_double,
    communicationStepSize: c_double,
    noSetFMUStatePriorToCurrentPoint: c_int,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with_instance(c, "fmi2DoStep", |i| {
        i.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

/// `fmi2CancelStep`: steps are synchronous, so there is never a step to
/// cancel (only allowed after `fmi2Pending`): an error.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2CancelStep", |_| {
        Err("no asynchronous step to cancel: fmi2DoStep never returns fmi2Pending".into())
    })
}

fn discard(i: &mut Instance, what: &str) -> Outcome {
    i.discard(
        what,
        "status not available (fmi2DoStep is synchronous and never returns fmi2Pending)",
    )
}

/// `fmi2GetStatus`: no status kind applies (no asynchronous steps): `fmi2Discard`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: *mut c_void,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let _ = (s, value);
    with_instance(c, "fmi2GetStatus", |i| discard(i, "fmi2GetStatus"))
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` gives the time; others discard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: *mut c_void,
    s: fmi2StatusKind,
    value: *mut c_double,
) -> fmi2Status {
    with_instance(c, "fmi2GetRealStatus", |i| {
        if s != FMI2_LAST_SUCCESSFUL_TIME {
            return discard(i, "fmi2GetRealStatus");
        }
        if value.is_null() {
            return Err(null("value"));
        }
        *value = i.last_successful_time();
        Ok(Status::Ok)
    })
}

/// `fmi2GetIntegerStatus`: no integer status exists: `fmi2Discard`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: *mut c_void,
    s: fmi2StatusKind,
    value: *mut c_int,
) -> fmi2Status {
    let _ = (s, value);
    with_instance(c, "fmi2GetIntegerStatus", |i| {
        discard(i, "fmi2GetIntegerStatus")
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (the models never
/// ask to stop); other kinds discard.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: *mut c_void,
    s: fmi2StatusKind,
    value: *mut c_int,
) -> fmi2Status {
    with_instance(c, "fmi2GetBooleanStatus", |i| {
        if s != FMI2_TERMINATED {
            return discard(i, "fmi2GetBooleanStatus");
        }
        if value.is_null() {
            return Err(null("value"));
        }
        *value = 0;
        Ok(Status::Ok)
    })
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` only applies after
/// `fmi2Pending`, which never happens: `fmi2Discard`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: *mut c_void,
    s: fmi2StatusKind,
    value: *mut *const c_char,
) -> fmi2Status {
    let _ = (s, value);
    with_instance(c, "fmi2GetStringStatus", |i| {
        discard(i, "fmi2GetStringStatus")
    })
}

// ---------------------------------------------------------------- model exchange

/// `fmi2EnterEventMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2EnterEventMode", |i| i.enter_event_mode())
}

/// `fmi2NewDiscreteStates`: no discrete states, events or time events: every
/// flag of `eventInfo` false.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: *mut c_void,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    with_instance(c, "fmi2NewDiscreteStates", |i| {
        if eventInfo.is_null() {
            return Err(null("fmi2EventInfo"));
        }
        let s = i.update_discrete_states()?;
        *eventInfo = fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: 0,
            nextEventTime: 0.0,
        };
        Ok(s)
    })
}

/// `fmi2EnterContinuousTimeMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: *mut c_void) -> fmi2Status {
    with_instance(c, "fmi2EnterContinuousTimeMode", |i| {
        i.enter_continuous_time_mode()
    })
}

/// `fmi2CompletedIntegratorStep`: never asks for event mode or termination.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: *mut c_void,
    noSetFMUStatePriorToCurrentPoint: c_int,
    enterEventMode: *mut c_int,
    terminateSimulation: *mut c_int,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with_instance(c, "fmi2CompletedIntegratorStep", |i| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return Err(null("enterEventMode or terminateSimulation"));
        }
        let s = i.completed_integrator_step()?;
        *enterEventMode = 0;
        *terminateSimulation = 0;
        Ok(s)
    })
}

/// `fmi2SetTime`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: *mut c_void, time: c_double) -> fmi2Status {
    with_instance(c, "fmi2SetTime", |i| i.set_time(time))
}

/// `fmi2SetContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: *mut c_void,
    x: *const c_double,
    nx: usize,
) -> fmi2Status {
    with_instance(c, "fmi2SetContinuousStates", |i| {
        let x = slice(x, nx).ok_or_else(|| null("x"))?;
        i.set_continuous_states(x)
    })
}

/// `fmi2GetDerivatives`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: *mut c_void,
    derivatives: *mut c_double,
    nx: usize,
) -> fmi2Status {
    with_instance(c, "fmi2GetDerivatives", |i| {
        let out = slice_mut(derivatives, nx).ok_or_else(|| null("derivatives"))?;
        i.get_derivatives(out)
    })
}

/// `fmi2GetEventIndicators` (the plant has none: `ni` must be 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: *mut c_void,
    eventIndicators: *mut c_double,
    ni: usize,
) -> fmi2Status {
    let _ = eventIndicators;
    with_instance(c, "fmi2GetEventIndicators", |i| i.get_event_indicators(ni))
}

/// `fmi2GetContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: *mut c_void,
    x: *mut c_double,
    nx: usize,
) -> fmi2Status {
    with_instance(c, "fmi2GetContinuousStates", |i| {
        let out = slice_mut(x, nx).ok_or_else(|| null("x"))?;
        i.get_continuous_states(out)
    })
}

/// `fmi2GetNominalsOfContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: *mut c_void,
    x_nominal: *mut c_double,
    nx: usize,
) -> fmi2Status {
    with_instance(c, "fmi2GetNominalsOfContinuousStates", |i| {
        let out = slice_mut(x_nominal, nx).ok_or_else(|| null("x_nominal"))?;
        i.get_nominals(out)
    })
}
