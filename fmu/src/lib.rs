//! `eapf-fmu`: FMI 2.0 and FMI 3.0 FMUs of the E-APF project: `Gen3Plant`
//! (co-simulation and model exchange), `Gen3Controller` and
//! `Gen3ClosedLoop` (co-simulation).
//!
//! Layers, each knowing only the ones below it:
//!
//! - [`fmi`]: the FMI layer both versions share (variables, values, the
//!   state machines, FMU states, logging); it knows no model;
//! - [`fmi2`], [`fmi3`]: the C functions and `modelDescription.xml` of each
//!   version over that layer;
//! - [`models`]: the models, which implement [`fmi::Model`];
//! - this crate root: the four instantiation functions, which hand
//!   [`models::registry`] to the layer.
//!
//! One shared library (`libeapf_fmu.so`) serves every model; each `.fmu`
//! carries a copy renamed to its `modelIdentifier`, and instantiation
//! selects the model by GUID / instantiation token. One build for all
//! models keeps packaging simple and guarantees that every FMU runs the
//! same, tested FMI layer; the cost is a few hundred kB of code for models
//! a given FMU does not use. See `fmu/README.md`.
#![allow(clippy::missing_safety_doc, non_snake_case)]

pub mod fmi;
pub mod fmi2;
pub mod fmi3;
pub mod models;

use fmi2::types::{fmi2CallbackFunctions, fmi2Type};
use fmi3::types::*;
use std::ffi::{c_char, c_int, c_void};

/// `fmi2Instantiate`: finds the model of `fmuGUID` among
/// [`models::registry`] (see [`fmi2::abi::instantiate`]).
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: *const c_char,
    fmuType: fmi2Type,
    fmuGUID: *const c_char,
    fmuResourceLocation: *const c_char,
    functions: *const fmi2CallbackFunctions,
    visible: c_int,
    loggingOn: c_int,
) -> *mut c_void {
    fmi2::abi::instantiate(
        models::registry(),
        instanceName,
        fmuType,
        fmuGUID,
        fmuResourceLocation,
        functions,
        visible,
        loggingOn,
    )
}

/// `fmi3InstantiateModelExchange` over [`models::registry`] (see
/// [`fmi3::abi::instantiate_model_exchange`]).
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    fmi3::abi::instantiate_model_exchange(
        models::registry(),
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        instanceEnvironment,
        logMessage,
    )
}

/// `fmi3InstantiateCoSimulation` over [`models::registry`] (see
/// [`fmi3::abi::instantiate_co_simulation`]).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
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
    fmi3::abi::instantiate_co_simulation(
        models::registry(),
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        eventModeUsed,
        earlyReturnAllowed,
        requiredIntermediateVariables,
        nRequiredIntermediateVariables,
        instanceEnvironment,
        logMessage,
        intermediateUpdate,
    )
}

/// `fmi3InstantiateScheduledExecution`: not offered (NULL, reason logged).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = (
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    fmi3::abi::instantiate_scheduled_execution(
        models::registry(),
        instanceName,
        instanceEnvironment,
        logMessage,
    )
}
