//! The 75 exported FMI 3.0 functions (`fmi3Functions.h`).
//!
//! Co-simulation and model exchange are served; what no model here uses is
//! refused with `fmi3Error` and a logged reason (scheduled execution, clocks,
//! structural parameters, directional and adjoint derivatives, per-element
//! dependencies, output derivatives, event mode in co-simulation). Getters
//! and setters of types the models do not have (Float32, the 8-, 16- and
//! 64-bit integers, UInt32, Binary) succeed for zero value references and
//! refuse any other. Each function checks its pointers, turns them into
//! slices and calls the safe [`Instance`] inside `catch_unwind`.
//! The `fmi3Instantiate*` functions are exported by the crate root, which
//! passes its models to [`instantiate_model_exchange`] and
//! [`instantiate_co_simulation`].
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::types::*;
use super::xml::token_of;
use crate::fmi::instance::{Instance, Outcome};
use crate::fmi::logger::{Logger, Sink, Status};
use crate::fmi::model::{FmiVersion, Interface, ModelEntry};
use crate::fmi::pointers::{clear_tag, null, slice, slice_mut};
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

const ERROR: fmi3Status = Status::Error as fmi3Status;

/// An FMU state handed to the importer (see `crate::fmi2::abi`).
struct StateBlob {
    tag: u64,
    bytes: Vec<u8>,
}
const STATE_TAG: u64 = 0x4541_5046_5354_4133; // "EAPFSTA3"

/// The box behind every `fmi3Instance`.
struct Component {
    tag: u64,
    inst: Instance,
}
const COMPONENT_TAG: u64 = 0x4541_5046_494e_5333; // "EAPFINS3"

unsafe fn with_instance(
    c: fmi3Instance,
    func: &str,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> fmi3Status {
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
        Ok(status) => status as fmi3Status,
        Err(_) => {
            (*inst).fail(
                func,
                "internal error (panic caught); instance must be reset or freed",
            );
            ERROR
        }
    }
}

fn sink(cb: fmi3LogMessageCallback, env: fmi3InstanceEnvironment) -> Option<Sink> {
    let cb = cb?;
    Some(Box::new(move |status, category, message| {
        // SAFETY: `cb` is the importer's logMessage; both strings are
        // NUL-terminated and live until the call returns.
        unsafe {
            cb(
                env,
                status as fmi3Status,
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }))
}

/// Checks the common arguments of the instantiation functions and finds the
/// model of `instantiationToken`; logs and returns `None` when refused.
unsafe fn start_instance(
    models: &'static [ModelEntry],
    func: &str,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    interface: Interface,
    loggingOn: bool,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    extra: impl FnOnce(&ModelEntry) -> Result<(), String>,
) -> fmi3Instance {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let name = if instanceName.is_null() {
            String::new()
        } else {
            CStr::from_ptr(instanceName).to_string_lossy().into_owned()
        };
        let logger = Logger::new(sink(logMessage, instanceEnvironment), &name, loggingOn);
        let refuse = |msg: String| {
            logger.log(Status::Error, &format!("{func}: {msg}"));
            std::ptr::null_mut()
        };
        if name.trim().is_empty() {
            return refuse("instanceName is NULL or empty".into());
        }
        if instantiationToken.is_null() {
            return refuse(null("instantiationToken"));
        }
        let token = CStr::from_ptr(instantiationToken).to_string_lossy();
        let Some(entry) = models.iter().find(|e| token_of(e) == token) else {
            return refuse(format!(
                "instantiationToken {token} matches no model of this library (built for {:?})",
                models
                    .iter()
                    .map(|e| (e.identifier, token_of(e)))
                    .collect::<Vec<_>>()
            ));
        };
        if interface == Interface::ModelExchange && !entry.model_exchange {
            return refuse(format!(
                "{} is a co-simulation FMU only (no <ModelExchange> in its modelDescription.xml)",
                entry.identifier
            ));
        }
        if let Err(msg) = extra(entry) {
            return refuse(msg);
        }
        let inst = Instance::new(entry, token_of(entry), FmiVersion::V3, interface, logger);
        inst.logger.log(Status::Ok, func);
        Box::into_raw(Box::new(Component {
            tag: COMPONENT_TAG,
            inst,
        })) as fmi3Instance
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` over `models`. `resourcePath` (an
/// absolute directory path, not a URI) may be NULL: no resources are used.
pub unsafe fn instantiate_model_exchange(
    models: &'static [ModelEntry],
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = (resourcePath, visible);
    start_instance(
        models,
        "fmi3InstantiateModelExchange",
        instanceName,
        instantiationToken,
        Interface::ModelExchange,
        loggingOn,
        instanceEnvironment,
        logMessage,
        |_| Ok(()),
    )
}

/// `fmi3InstantiateCoSimulation` over `models`: `eventModeUsed` must be
/// false (`hasEventMode="false"`) and no intermediate variables may be
/// requested (`providesIntermediateUpdate="false"`); early return is never
/// used, so `earlyReturnAllowed` does not matter.
pub unsafe fn instantiate_co_simulation(
    models: &'static [ModelEntry],
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let _ = (
        resourcePath,
        visible,
        earlyReturnAllowed,
        requiredIntermediateVariables,
        intermediateUpdate,
    );
    start_instance(
        models,
        "fmi3InstantiateCoSimulation",
        instanceName,
        instantiationToken,
        Interface::CoSimulation,
        loggingOn,
        instanceEnvironment,
        logMessage,
        |_| {
            if eventModeUsed {
                return Err("eventModeUsed = true, but hasEventMode=\"false\"".into());
            }
            if nRequiredIntermediateVariables != 0 {
                return Err(format!(
                    "{nRequiredIntermediateVariables} required intermediate variables, but providesIntermediateUpdate=\"false\""
                ));
            }
            Ok(())
        },
    )
}

/// `fmi3InstantiateScheduledExecution` over `models`: not offered (no
/// `<ScheduledExecution>`): NULL, with the reason logged.
pub unsafe fn instantiate_scheduled_execution(
    models: &'static [ModelEntry],
    instanceName: fmi3String,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = models;
    let r = catch_unwind(AssertUnwindSafe(|| {
        let name = if instanceName.is_null() {
            String::new()
        } else {
            CStr::from_ptr(instanceName).to_string_lossy().into_owned()
        };
        Logger::new(sink(logMessage, instanceEnvironment), &name, true).log(
            Status::Error,
            "fmi3InstantiateScheduledExecution: scheduled execution is not offered (no <ScheduledExecution> element)",
        );
    }));
    let _ = r;
    std::ptr::null_mut()
}

fn unsupported(what: &str) -> Outcome {
    Err(format!("not supported: {what}"))
}

/// A getter or setter of a type none of the models has: fine for zero
/// value references, otherwise the reference is unknown or of another type.
fn no_such_type(i: &mut Instance, vrs: &[u32], type_name: &str) -> Outcome {
    match vrs.first() {
        None => Ok(Status::Ok),
        Some(vr) => match i.entry().table.fmi3_item(*vr) {
            Some(_) => Err(format!(
                "value reference {vr} is not a {type_name} (this model has no {type_name} variables)"
            )),
            None => Err(format!("unknown value reference {vr}")),
        },
    }
}

// ---------------------------------------------------------------- common

/// `fmi3GetVersion`: `"3.0"`.
#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`: `nCategories = 0` switches all categories; an
/// unknown category is an error.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with_instance(instance, "fmi3SetDebugLogging", |inst| {
        let cats = slice(categories, nCategories).ok_or_else(|| null("categories"))?;
        let mut names = Vec::with_capacity(cats.len());
        for p in cats {
            if p.is_null() {
                return Err(null("a category"));
            }
            names.push(CStr::from_ptr(*p).to_string_lossy().into_owned());
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        inst.set_debug_logging(loggingOn, &refs)
    })
}

/// `fmi3FreeInstance` (NULL is ignored).
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    if instance.is_null() || (*(instance as *mut Component)).tag != COMPONENT_TAG {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let comp = instance as *mut Component;
        (*comp).inst.logger.log(Status::Ok, "fmi3FreeInstance");
        clear_tag(std::ptr::addr_of_mut!((*comp).tag));
        drop(Box::from_raw(comp));
    }));
}

/// `fmi3EnterInitializationMode` (with the experiment of FMI 2.0's
/// `fmi2SetupExperiment`).
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    with_instance(instance, "fmi3EnterInitializationMode", |i| {
        i.setup_experiment(
            toleranceDefined.then_some(tolerance),
            startTime,
            stopTimeDefined.then_some(stopTime),
        )?;
        i.enter_initialization_mode()
    })
}

/// `fmi3ExitInitializationMode`: `fmi3Warning` when the model runs on in a
/// documented degraded mode (the controller's failed plan: it holds).
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

/// `fmi3EnterEventMode`: model exchange only (co-simulation has no event
/// mode).
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3EnterEventMode", |i| i.enter_event_mode())
}

/// `fmi3Terminate`.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3Terminate", |i| i.terminate())
}

/// `fmi3Reset`: start values, instantiated state.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3Reset", |i| i.reset())
}

// ---------------------------------------------------------------- get/set

/// `fmi3GetFloat64`: arrays as `nValues` consecutive elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetFloat64", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        let out = slice_mut(values, nValues).ok_or_else(|| null("values"))?;
        i.get_float64(vr, out)
    })
}

/// `fmi3GetInt32`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetInt32", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        let out = slice_mut(values, nValues).ok_or_else(|| null("values"))?;
        i.get_int32(vr, out)
    })
}

/// `fmi3GetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetBoolean", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        let out = slice_mut(values, nValues).ok_or_else(|| null("values"))?;
        i.get_boolean(vr, out)
    })
}

/// `fmi3GetString`: pointers valid until the next call that changes
/// strings, a reset or free.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetString", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        let out = slice_mut(values, nValues).ok_or_else(|| null("values"))?;
        i.get_string_ptrs(vr, out)
    })
}

/// `fmi3SetFloat64`: every value checked (type, causality, finite,
/// `[min, max]`) before any is written.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SetFloat64", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        let x = slice(values, nValues).ok_or_else(|| null("values"))?;
        i.set_float64(vr, x)
    })
}

/// `fmi3SetInt32`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SetInt32", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        let x = slice(values, nValues).ok_or_else(|| null("values"))?;
        i.set_int32(vr, x)
    })
}

/// `fmi3SetBoolean` (each byte read as a byte: non-zero is true).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SetBoolean", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        let x = slice(values as *const u8, nValues).ok_or_else(|| null("values"))?;
        let b: Vec<bool> = x.iter().map(|v| *v != 0).collect();
        i.set_boolean(vr, &b)
    })
}

/// `fmi3SetString` (a NULL string is refused).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SetString", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        let x = slice(values, nValues).ok_or_else(|| null("values"))?;
        let s: Vec<Option<&CStr>> = x
            .iter()
            .map(|p| (!p.is_null()).then(|| CStr::from_ptr(*p)))
            .collect();
        i.set_string(vr, &s)
    })
}

/// `fmi3GetFloat32`: no Float32 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3GetFloat32", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Float32")
    })
}

/// `fmi3SetFloat32`: no Float32 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3SetFloat32", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Float32")
    })
}

/// `fmi3GetInt8`: no Int8 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3GetInt8", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Int8")
    })
}

/// `fmi3SetInt8`: no Int8 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3SetInt8", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Int8")
    })
}

/// `fmi3GetUInt8`: no UInt8 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3GetUInt8", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "UInt8")
    })
}

/// `fmi3SetUInt8`: no UInt8 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3SetUInt8", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "UInt8")
    })
}

/// `fmi3GetInt16`: no Int16 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3GetInt16", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Int16")
    })
}

/// `fmi3SetInt16`: no Int16 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3SetInt16", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Int16")
    })
}

/// `fmi3GetUInt16`: no UInt16 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3GetUInt16", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "UInt16")
    })
}

/// `fmi3SetUInt16`: no UInt16 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3SetUInt16", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "UInt16")
    })
}

/// `fmi3GetUInt32`: no UInt32 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3GetUInt32", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "UInt32")
    })
}

/// `fmi3SetUInt32`: no UInt32 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3SetUInt32", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "UInt32")
    })
}

/// `fmi3GetInt64`: no Int64 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3GetInt64", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Int64")
    })
}

/// `fmi3SetInt64`: no Int64 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3SetInt64", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Int64")
    })
}

/// `fmi3GetUInt64`: no UInt64 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3GetUInt64", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "UInt64")
    })
}

/// `fmi3SetUInt64`: no UInt64 variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    let _ = (values, nValues);
    with_instance(instance, "fmi3SetUInt64", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "UInt64")
    })
}

/// `fmi3GetBinary`: no Binary variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueSizes, values, nValues);
    with_instance(instance, "fmi3GetBinary", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Binary")
    })
}

/// `fmi3SetBinary`: no Binary variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueSizes, values, nValues);
    with_instance(instance, "fmi3SetBinary", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Binary")
    })
}

/// `fmi3GetClock`: no Clock variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    let _ = values;
    with_instance(instance, "fmi3GetClock", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3SetClock`: no Clock variables (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    let _ = values;
    with_instance(instance, "fmi3SetClock", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

// ---------------------------------------------------------------- dependencies

/// `fmi3GetNumberOfVariableDependencies`: not provided
/// (`providesPerElementDependencies="false"`; the model structure in the
/// XML lists the dependencies).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    let _ = (valueReference, nDependencies);
    with_instance(instance, "fmi3GetNumberOfVariableDependencies", |_| {
        unsupported("providesPerElementDependencies=\"false\" (see ModelStructure)")
    })
}

/// `fmi3GetVariableDependencies`: not provided (see above).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    let _ = (
        dependent,
        elementIndicesOfDependent,
        independents,
        elementIndicesOfIndependents,
        dependencyKinds,
        nDependencies,
    );
    with_instance(instance, "fmi3GetVariableDependencies", |_| {
        unsupported("providesPerElementDependencies=\"false\" (see ModelStructure)")
    })
}

// ---------------------------------------------------------------- FMU state

/// `fmi3GetFMUState`: a new state, or overwrites `*FMUState` if it is one.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, "fmi3GetFMUState", |i| {
        if FMUState.is_null() {
            return Err(null("FMUState"));
        }
        let bytes = i.snapshot()?;
        let existing = *FMUState as *mut StateBlob;
        if !existing.is_null() && (*existing).tag == STATE_TAG {
            (*existing).bytes = bytes;
        } else {
            *FMUState = Box::into_raw(Box::new(StateBlob {
                tag: STATE_TAG,
                bytes,
            })) as fmi3FMUState;
        }
        Ok(Status::Ok)
    })
}

unsafe fn blob<'a>(p: fmi3FMUState) -> Result<&'a mut StateBlob, String> {
    if p.is_null() {
        return Err(null("FMUState"));
    }
    let b = &mut *(p as *mut StateBlob);
    if b.tag != STATE_TAG {
        return Err("FMUState was not created by this library's FMI 3.0 functions".into());
    }
    Ok(b)
}

/// `fmi3SetFMUState`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, "fmi3SetFMUState", |i| {
        let b = blob(FMUState)?;
        i.restore(&b.bytes)
    })
}

/// `fmi3FreeFMUState`: frees `*FMUState` and sets it to NULL (NULL is ignored).
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, "fmi3FreeFMUState", |_| {
        if FMUState.is_null() || (*FMUState).is_null() {
            return Ok(Status::Ok);
        }
        blob(*FMUState)?;
        let b = *FMUState as *mut StateBlob;
        clear_tag(std::ptr::addr_of_mut!((*b).tag));
        drop(Box::from_raw(b));
        *FMUState = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// `fmi3SerializedFMUStateSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SerializedFMUStateSize", |_| {
        if size.is_null() {
            return Err(null("size"));
        }
        *size = blob(FMUState)?.bytes.len();
        Ok(Status::Ok)
    })
}

/// `fmi3SerializeFMUState`: `size` must equal `fmi3SerializedFMUStateSize`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SerializeFMUState", |_| {
        let b = blob(FMUState)?;
        if b.bytes.len() != size {
            return Err(format!(
                "size = {size}, expected {} (fmi3SerializedFMUStateSize)",
                b.bytes.len()
            ));
        }
        let out = slice_mut(serializedState, size).ok_or_else(|| null("serializedState"))?;
        out.copy_from_slice(&b.bytes);
        Ok(Status::Ok)
    })
}

/// `fmi3DeserializeFMUState`: validates the bytes completely (including
/// rebuilding the model from them) and creates a state.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, "fmi3DeserializeFMUState", |i| {
        if FMUState.is_null() {
            return Err(null("FMUState"));
        }
        let bytes = slice(serializedState, size).ok_or_else(|| null("serializedState"))?;
        i.validate_state(bytes)?;
        *FMUState = Box::into_raw(Box::new(StateBlob {
            tag: STATE_TAG,
            bytes: bytes.to_vec(),
        })) as fmi3FMUState;
        Ok(Status::Ok)
    })
}

// ---------------------------------------------------------------- not offered

/// `fmi3GetDirectionalDerivative`: not provided
/// (`providesDirectionalDerivatives="false"`).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let _ = (
        unknowns,
        nUnknowns,
        knowns,
        nKnowns,
        seed,
        nSeed,
        sensitivity,
        nSensitivity,
    );
    with_instance(instance, "fmi3GetDirectionalDerivative", |_| {
        unsupported("providesDirectionalDerivatives=\"false\" in modelDescription.xml")
    })
}

/// `fmi3GetAdjointDerivative`: not provided (`providesAdjointDerivatives="false"`).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let _ = (
        unknowns,
        nUnknowns,
        knowns,
        nKnowns,
        seed,
        nSeed,
        sensitivity,
        nSensitivity,
    );
    with_instance(instance, "fmi3GetAdjointDerivative", |_| {
        unsupported("providesAdjointDerivatives=\"false\" in modelDescription.xml")
    })
}

/// `fmi3EnterConfigurationMode`: there are no structural parameters, so
/// the standard forbids the call.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3EnterConfigurationMode", |_| {
        unsupported("the model has no structural parameters")
    })
}

/// `fmi3ExitConfigurationMode`: never in configuration mode.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3ExitConfigurationMode", |_| {
        Err("illegal call sequence: not in configuration mode".into())
    })
}

/// `fmi3GetIntervalDecimal`: no Clocks (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    let _ = (intervals, qualifiers);
    with_instance(instance, "fmi3GetIntervalDecimal", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3GetIntervalFraction`: no Clocks (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    let _ = (counters, resolutions, qualifiers);
    with_instance(instance, "fmi3GetIntervalFraction", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3GetShiftDecimal`: no Clocks (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *mut fmi3Float64,
) -> fmi3Status {
    let _ = shifts;
    with_instance(instance, "fmi3GetShiftDecimal", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3GetShiftFraction`: no Clocks (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    let _ = (counters, resolutions);
    with_instance(instance, "fmi3GetShiftFraction", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3SetIntervalDecimal`: no Clocks (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *const fmi3Float64,
) -> fmi3Status {
    let _ = intervals;
    with_instance(instance, "fmi3SetIntervalDecimal", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3SetIntervalFraction`: no Clocks (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    let _ = (counters, resolutions);
    with_instance(instance, "fmi3SetIntervalFraction", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3SetShiftDecimal`: no Clocks (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *const fmi3Float64,
) -> fmi3Status {
    let _ = shifts;
    with_instance(instance, "fmi3SetShiftDecimal", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3SetShiftFraction`: no Clocks (zero value references succeed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    let _ = (counters, resolutions);
    with_instance(instance, "fmi3SetShiftFraction", |i| {
        let vr = slice(valueReferences, nValueReferences).ok_or_else(|| null("valueReferences"))?;
        no_such_type(i, vr, "Clock")
    })
}

/// `fmi3EvaluateDiscreteStates`: not provided (`providesEvaluateDiscreteStates="false"`).
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3EvaluateDiscreteStates", |_| {
        unsupported("providesEvaluateDiscreteStates=\"false\"")
    })
}

/// `fmi3UpdateDiscreteStates` (model exchange, event mode): no discrete
/// states or events; every flag false.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    with_instance(instance, "fmi3UpdateDiscreteStates", |i| {
        let flags = [
            discreteStatesNeedUpdate,
            terminateSimulation,
            nominalsOfContinuousStatesChanged,
            valuesOfContinuousStatesChanged,
            nextEventTimeDefined,
        ];
        if flags.iter().any(|p| p.is_null()) || nextEventTime.is_null() {
            return Err(null("an output argument"));
        }
        let s = i.update_discrete_states()?;
        for p in flags {
            *p = false;
        }
        *nextEventTime = 0.0;
        Ok(s)
    })
}

// ---------------------------------------------------------------- model exchange

/// `fmi3EnterContinuousTimeMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3EnterContinuousTimeMode", |i| {
        i.enter_continuous_time_mode()
    })
}

/// `fmi3CompletedIntegratorStep`: never asks for event mode or termination.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with_instance(instance, "fmi3CompletedIntegratorStep", |i| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return Err(null("enterEventMode or terminateSimulation"));
        }
        let s = i.completed_integrator_step()?;
        *enterEventMode = false;
        *terminateSimulation = false;
        Ok(s)
    })
}

/// `fmi3SetTime`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    with_instance(instance, "fmi3SetTime", |i| i.set_time(time))
}

/// `fmi3SetContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3SetContinuousStates", |i| {
        let x =
            slice(continuousStates, nContinuousStates).ok_or_else(|| null("continuousStates"))?;
        i.set_continuous_states(x)
    })
}

/// `fmi3GetContinuousStateDerivatives`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetContinuousStateDerivatives", |i| {
        let out = slice_mut(derivatives, nContinuousStates).ok_or_else(|| null("derivatives"))?;
        i.get_derivatives(out)
    })
}

/// `fmi3GetEventIndicators` (none: `nEventIndicators` must be 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    let _ = eventIndicators;
    with_instance(instance, "fmi3GetEventIndicators", |i| {
        i.get_event_indicators(nEventIndicators)
    })
}

/// `fmi3GetContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetContinuousStates", |i| {
        let out = slice_mut(continuousStates, nContinuousStates)
            .ok_or_else(|| null("continuousStates"))?;
        i.get_continuous_states(out)
    })
}

/// `fmi3GetNominalsOfContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetNominalsOfContinuousStates", |i| {
        let out = slice_mut(nominals, nContinuousStates).ok_or_else(|| null("nominals"))?;
        i.get_nominals(out)
    })
}

/// `fmi3GetNumberOfEventIndicators`: 0 (model exchange only).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetNumberOfEventIndicators", |i| {
        if nEventIndicators.is_null() {
            return Err(null("nEventIndicators"));
        }
        if i.interface() != Interface::ModelExchange {
            return Err("only for model exchange (this is a co-simulation instance)".into());
        }
        *nEventIndicators = 0;
        Ok(Status::Ok)
    })
}

/// `fmi3GetNumberOfContinuousStates` (model exchange only).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    with_instance(instance, "fmi3GetNumberOfContinuousStates", |i| {
        if nContinuousStates.is_null() {
            return Err(null("nContinuousStates"));
        }
        if i.interface() != Interface::ModelExchange {
            return Err("only for model exchange (this is a co-simulation instance)".into());
        }
        *nContinuousStates = i.entry().table.state_count();
        Ok(Status::Ok)
    })
}

// ---------------------------------------------------------------- co-simulation

/// `fmi3EnterStepMode`: co-simulation never enters event mode
/// (`hasEventMode="false"`), so there is no event mode to leave.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3EnterStepMode", |_| {
        Err("illegal call sequence: not in event mode (hasEventMode=\"false\")".into())
    })
}

/// `fmi3GetOutputDerivatives`: not supported (`maxOutputDerivativeOrder="0"`).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, orders, values, nValues);
    with_instance(instance, "fmi3GetOutputDerivatives", |_| {
        unsupported("maxOutputDerivativeOrder=\"0\"")
    })
}

/// `fmi3DoStep`: synchronous, never early, never asks for event handling
/// or termination; `lastSuccessfulTime` is `t + h`.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with_instance(instance, "fmi3DoStep", |i| {
        if eventHandlingNeeded.is_null()
            || terminateSimulation.is_null()
            || earlyReturn.is_null()
            || lastSuccessfulTime.is_null()
        {
            return Err(null("an output argument"));
        }
        let r = i.do_step(currentCommunicationPoint, communicationStepSize);
        *eventHandlingNeeded = false;
        *terminateSimulation = false;
        *earlyReturn = false;
        *lastSuccessfulTime = i.last_successful_time();
        r
    })
}

// ---------------------------------------------------------------- scheduled execution

/// `fmi3ActivateModelPartition`: scheduled execution is not offered.
#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64,
) -> fmi3Status {
    let _ = (clockReference, activationTime);
    with_instance(instance, "fmi3ActivateModelPartition", |_| {
        unsupported("scheduled execution is not offered")
    })
}
