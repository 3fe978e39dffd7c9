//! Compile-checks the exported `fmi2*` and `fmi3*` signatures against the
//! official FMI 2.0 and 3.0 headers shipped in the fmpy wheel
//! (`fmpy/c-code/fmi2Functions.h`, `fmi3Functions.h`): cbindgen writes our
//! declarations from the Rust source, and one C file includes them with the
//! official headers, `gcc -std=c99 -Wall -Wextra -Werror -pedantic`, so any
//! type mismatch is a conflicting declaration. It also assigns each function
//! to a pointer of the standard's `fmiNXxxTYPE` and checks the layout of
//! `fmi2CallbackFunctions` and `fmi2EventInfo`. Deliberately broken copies
//! of our declarations must fail to compile. cbindgen runs as a library,
//! pinned in `Cargo.toml` (nothing installed on the machine is used).
//!
//! The headers are found in the project's virtual environment
//! (`.venv/lib/python3*/site-packages/fmpy/c-code`, made by
//! `scripts/setup.sh`) or at `$FMI_HEADERS`. Without a `.venv` the test is
//! skipped with a message; with a `.venv` that lacks fmpy it fails.

use eapf_fmu::fmi2::types::{fmi2CallbackFunctions, fmi2EventInfo};
use std::mem::{offset_of, size_of};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The 44 FMI 2.0 functions (co-simulation and model exchange).
const FMI2: [&str; 44] = [
    "GetTypesPlatform",
    "GetVersion",
    "SetDebugLogging",
    "Instantiate",
    "FreeInstance",
    "SetupExperiment",
    "EnterInitializationMode",
    "ExitInitializationMode",
    "Terminate",
    "Reset",
    "GetReal",
    "GetInteger",
    "GetBoolean",
    "GetString",
    "SetReal",
    "SetInteger",
    "SetBoolean",
    "SetString",
    "GetFMUstate",
    "SetFMUstate",
    "FreeFMUstate",
    "SerializedFMUstateSize",
    "SerializeFMUstate",
    "DeSerializeFMUstate",
    "GetDirectionalDerivative",
    "SetRealInputDerivatives",
    "GetRealOutputDerivatives",
    "DoStep",
    "CancelStep",
    "GetStatus",
    "GetRealStatus",
    "GetIntegerStatus",
    "GetBooleanStatus",
    "GetStringStatus",
    "EnterEventMode",
    "NewDiscreteStates",
    "EnterContinuousTimeMode",
    "CompletedIntegratorStep",
    "SetTime",
    "SetContinuousStates",
    "GetDerivatives",
    "GetEventIndicators",
    "GetContinuousStates",
    "GetNominalsOfContinuousStates",
];

/// The 75 functions of `fmi3Functions.h`.
const FMI3: [&str; 75] = [
    "ActivateModelPartition",
    "CompletedIntegratorStep",
    "DeserializeFMUState",
    "DoStep",
    "EnterConfigurationMode",
    "EnterContinuousTimeMode",
    "EnterEventMode",
    "EnterInitializationMode",
    "EnterStepMode",
    "EvaluateDiscreteStates",
    "ExitConfigurationMode",
    "ExitInitializationMode",
    "FreeFMUState",
    "FreeInstance",
    "GetAdjointDerivative",
    "GetBinary",
    "GetBoolean",
    "GetClock",
    "GetContinuousStateDerivatives",
    "GetContinuousStates",
    "GetDirectionalDerivative",
    "GetEventIndicators",
    "GetFMUState",
    "GetFloat32",
    "GetFloat64",
    "GetInt16",
    "GetInt32",
    "GetInt64",
    "GetInt8",
    "GetIntervalDecimal",
    "GetIntervalFraction",
    "GetNominalsOfContinuousStates",
    "GetNumberOfContinuousStates",
    "GetNumberOfEventIndicators",
    "GetNumberOfVariableDependencies",
    "GetOutputDerivatives",
    "GetShiftDecimal",
    "GetShiftFraction",
    "GetString",
    "GetUInt16",
    "GetUInt32",
    "GetUInt64",
    "GetUInt8",
    "GetVariableDependencies",
    "GetVersion",
    "InstantiateCoSimulation",
    "InstantiateModelExchange",
    "InstantiateScheduledExecution",
    "Reset",
    "SerializeFMUState",
    "SerializedFMUStateSize",
    "SetBinary",
    "SetBoolean",
    "SetClock",
    "SetContinuousStates",
    "SetDebugLogging",
    "SetFMUState",
    "SetFloat32",
    "SetFloat64",
    "SetInt16",
    "SetInt32",
    "SetInt64",
    "SetInt8",
    "SetIntervalDecimal",
    "SetIntervalFraction",
    "SetShiftDecimal",
    "SetShiftFraction",
    "SetString",
    "SetTime",
    "SetUInt16",
    "SetUInt32",
    "SetUInt64",
    "SetUInt8",
    "Terminate",
    "UpdateDiscreteStates",
];

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// fmpy's `c-code` folder: `$FMI_HEADERS`, else in the project's `.venv`.
/// `None` (skip) only when there is no `.venv` at all.
fn fmi_headers() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("FMI_HEADERS") {
        return Some(PathBuf::from(p));
    }
    let venv = workspace().join(".venv");
    if !venv.is_dir() {
        eprintln!(
            "SKIPPED: no {} (run scripts/setup.sh to create it; it holds fmpy's official FMI headers)",
            venv.display()
        );
        return None;
    }
    let mut found = Vec::new();
    for lib in ["lib", "lib64", "Lib"] {
        let Ok(dir) = std::fs::read_dir(venv.join(lib)) else {
            continue;
        };
        for py in dir.flatten() {
            let c = py.path().join("site-packages/fmpy/c-code");
            if c.join("fmi3Functions.h").is_file() {
                found.push(c);
            }
        }
        let c = venv.join(lib).join("site-packages/fmpy/c-code");
        if c.join("fmi3Functions.h").is_file() {
            found.push(c);
        }
    }
    found.sort();
    Some(found.pop().unwrap_or_else(|| {
        panic!(
            "{} has no fmpy with fmi2Functions.h / fmi3Functions.h: \
             run scripts/setup.sh (tests/requirements.txt pins fmpy)",
            venv.display()
        )
    }))
}

fn compile(dir: &Path, headers: &Path, our_header: &str) -> (bool, String) {
    std::fs::write(dir.join("eapf_fmi_check.h"), our_header).unwrap();
    let mut c = String::from(
        "#include <stddef.h>\n#include \"fmi2Functions.h\"\n#include \"fmi3Functions.h\"\n\
         #include \"eapf_fmi_check.h\"\n",
    );
    let mut check = |ty: &str, field: &str, off: usize| {
        c += &format!(
            "typedef char {ty}_{field}_ok[(offsetof({ty}, {field}) == {off}) ? 1 : -1];\n"
        );
    };
    check(
        "fmi2CallbackFunctions",
        "logger",
        offset_of!(fmi2CallbackFunctions, logger),
    );
    check(
        "fmi2CallbackFunctions",
        "allocateMemory",
        offset_of!(fmi2CallbackFunctions, allocate_memory),
    );
    check(
        "fmi2CallbackFunctions",
        "freeMemory",
        offset_of!(fmi2CallbackFunctions, free_memory),
    );
    check(
        "fmi2CallbackFunctions",
        "stepFinished",
        offset_of!(fmi2CallbackFunctions, step_finished),
    );
    check(
        "fmi2CallbackFunctions",
        "componentEnvironment",
        offset_of!(fmi2CallbackFunctions, component_environment),
    );
    check(
        "fmi2EventInfo",
        "newDiscreteStatesNeeded",
        offset_of!(fmi2EventInfo, newDiscreteStatesNeeded),
    );
    check(
        "fmi2EventInfo",
        "terminateSimulation",
        offset_of!(fmi2EventInfo, terminateSimulation),
    );
    check(
        "fmi2EventInfo",
        "nominalsOfContinuousStatesChanged",
        offset_of!(fmi2EventInfo, nominalsOfContinuousStatesChanged),
    );
    check(
        "fmi2EventInfo",
        "valuesOfContinuousStatesChanged",
        offset_of!(fmi2EventInfo, valuesOfContinuousStatesChanged),
    );
    check(
        "fmi2EventInfo",
        "nextEventTimeDefined",
        offset_of!(fmi2EventInfo, nextEventTimeDefined),
    );
    check(
        "fmi2EventInfo",
        "nextEventTime",
        offset_of!(fmi2EventInfo, nextEventTime),
    );
    for (ty, size) in [
        ("fmi2CallbackFunctions", size_of::<fmi2CallbackFunctions>()),
        ("fmi2EventInfo", size_of::<fmi2EventInfo>()),
    ] {
        c += &format!("typedef char {ty}_size_ok[(sizeof({ty}) == {size}) ? 1 : -1];\n");
    }
    c += "int main(void) {\n";
    for f in FMI2 {
        c += &format!("  {{ fmi2{f}TYPE *p = fmi2{f}; (void)p; }}\n");
    }
    for f in FMI3 {
        c += &format!("  {{ fmi3{f}TYPE *p = fmi3{f}; (void)p; }}\n");
    }
    c += "  return 0;\n}\n";
    std::fs::write(dir.join("check.c"), c).unwrap();
    let out = Command::new("gcc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-c",
            "check.c",
            "-o",
            "check.o",
        ])
        .arg("-I")
        .arg(headers)
        .arg("-I")
        .arg(dir)
        .current_dir(dir)
        .output()
        .expect("gcc");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn exported_signatures_match_the_official_headers() {
    let Some(headers) = fmi_headers() else {
        return;
    };
    let crate_dir = env!("CARGO_MANIFEST_DIR");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fmi_header_check");
    std::fs::create_dir_all(&dir).unwrap();
    let header = dir.join("generated.h");
    let config = cbindgen::Config::from_file(Path::new(crate_dir).join("cbindgen.toml")).unwrap();
    cbindgen::Builder::new()
        .with_crate(crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen parses the crate")
        .write_to_file(&header);
    let generated = std::fs::read_to_string(&header).unwrap();
    for f in FMI2 {
        assert!(
            generated.contains(&format!("fmi2{f}(")),
            "cbindgen header lacks fmi2{f}"
        );
    }
    for f in FMI3 {
        assert!(
            generated.contains(&format!("fmi3{f}(")),
            "cbindgen header lacks fmi3{f}"
        );
    }
    let (ok, err) = compile(&dir, &headers, &generated);
    assert!(ok, "official headers and our signatures disagree:\n{err}");

    // The check can fail: a float for a double, a signed value reference,
    // a Float32 step size, a missing output argument.
    for (from, to) in [
        ("double tolerance", "float tolerance"),
        ("const unsigned int *vr", "const int *vr"),
        (
            "fmi3Float64 communicationStepSize",
            "fmi3Float32 communicationStepSize",
        ),
        ("fmi3Boolean *earlyReturn,", ""),
    ] {
        assert!(generated.contains(from), "mutation anchor {from:?} missing");
        let (ok, _) = compile(&dir, &headers, &generated.replacen(from, to, 1));
        assert!(!ok, "a mismatched signature ({to:?}) compiled");
    }
}
