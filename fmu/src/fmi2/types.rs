//! FMI 2.0 C types (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`). C enums are
//! kept as `c_int` aliases so that any integer an importer passes is defined
//! behaviour; the exported signatures use the primitive C types so that the
//! header check (tests/c_header.rs) compares them with the official header.
#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

/// `fmi2Status` (enum, int-sized).
pub type fmi2Status = c_int;
/// `fmi2Type` (enum, int-sized).
pub type fmi2Type = c_int;
/// `fmi2StatusKind` (enum, int-sized).
pub type fmi2StatusKind = c_int;

/// `fmi2CallbackLogger`: `void (*)(env, instanceName, status, category, message, ...)`.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        component_environment: *mut c_void,
        instance_name: *const c_char,
        status: fmi2Status,
        category: *const c_char,
        message: *const c_char,
        ...
    ),
>;

/// `fmi2CallbackFunctions` (field order and types of `fmi2FunctionTypes.h`).
#[repr(C)]
pub struct fmi2CallbackFunctions {
    /// Logger.
    pub logger: fmi2CallbackLogger,
    /// `calloc`-like allocator (not used: `canNotUseMemoryManagementFunctions="true"`).
    pub allocate_memory: Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>,
    /// `free`-like deallocator (not used).
    pub free_memory: Option<unsafe extern "C" fn(obj: *mut c_void)>,
    /// Asynchronous step callback (not used: steps are synchronous).
    pub step_finished: Option<unsafe extern "C" fn(env: *mut c_void, status: fmi2Status)>,
    /// Environment pointer passed back to the logger.
    pub component_environment: *mut c_void,
}

/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_COSIMULATION: fmi2Type = 1;

/// `fmi2EventInfo` (field order and types of `fmi2FunctionTypes.h`;
/// `fmi2Boolean` is `int`).
#[repr(C)]
pub struct fmi2EventInfo {
    /// The FMU needs another event iteration.
    pub newDiscreteStatesNeeded: c_int,
    /// The FMU asks to stop.
    pub terminateSimulation: c_int,
    /// The nominals of the continuous states changed.
    pub nominalsOfContinuousStatesChanged: c_int,
    /// The values of the continuous states changed.
    pub valuesOfContinuousStatesChanged: c_int,
    /// `nextEventTime` holds the next time event.
    pub nextEventTimeDefined: c_int,
    /// Next time event, s.
    pub nextEventTime: f64,
}
/// `fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;
