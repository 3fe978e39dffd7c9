//! FMI 2.0 `modelDescription.xml`, generated from a model's variable table. No date is written, so
//! the output depends on the table only (reproducible builds); the GUID is a
//! UUID v5 of the XML itself written with an empty GUID
//! ([`crate::fmi::token`]).

use crate::fmi::model::{FmiVersion, ModelEntry};
use crate::fmi::token;
use crate::fmi::variable::{Attributes, Causality, Initial, Variable};
use crate::fmi::xml::{escape, log_categories, num, unit_definitions};
use std::collections::{BTreeSet, HashMap};
use std::fmt::Write as _;

/// The `<Real …/>` etc. element of element `e` of `v`; `index` maps value
/// references to 1-based scalar indices (for `derivative`).
fn type_element(v: &Variable, e: usize, index: &HashMap<u32, usize>) -> String {
    let mut a = String::new();
    match &v.attributes {
        Attributes::Float64 {
            start,
            min,
            max,
            unit,
            nominal,
        } => {
            if let Some(u) = unit {
                let _ = write!(a, " unit=\"{}\"", escape(u));
            }
            if let Some(m) = min {
                let _ = write!(a, " min=\"{}\"", num(m[e]));
            }
            if let Some(m) = max {
                let _ = write!(a, " max=\"{}\"", num(m[e]));
            }
            if let Some(n) = nominal {
                let _ = write!(a, " nominal=\"{}\"", num(*n));
            }
            if let Some(s) = start {
                let _ = write!(a, " start=\"{}\"", num(s[e]));
            }
            if let Some(i) = v.derivative_of.and_then(|s| index.get(&(s + e as u32))) {
                let _ = write!(a, " derivative=\"{i}\"");
            }
            format!("<Real{a}/>")
        }
        Attributes::Int32 { start, min, max } => {
            if let Some(m) = min {
                let _ = write!(a, " min=\"{m}\"");
            }
            if let Some(m) = max {
                let _ = write!(a, " max=\"{m}\"");
            }
            if let Some(s) = start {
                let _ = write!(a, " start=\"{}\"", s[e]);
            }
            format!("<Integer{a}/>")
        }
        Attributes::Boolean { start } => match start {
            Some(s) => format!("<Boolean start=\"{}\"/>", s[e]),
            None => "<Boolean/>".into(),
        },
        Attributes::String { start } => match start {
            Some(s) => format!("<String start=\"{}\"/>", escape(&s[e])),
            None => "<String/>".into(),
        },
    }
}

/// The GUID of `e`: a UUID v5 of its description written with `guid=""`.
pub fn guid(e: &ModelEntry) -> String {
    token::derive(&render(e, ""))
}

/// The GUID of `e`, derived once per process and kept in the entry.
pub fn guid_of(e: &ModelEntry) -> &str {
    e.id(FmiVersion::V2, guid)
}

/// The `modelDescription.xml` of `e`.
pub fn model_description(e: &ModelEntry) -> String {
    render(e, guid_of(e))
}

/// `modelDescription.xml` with the given GUID (element order of the FMI
/// 2.0 XSD).
fn render(e: &ModelEntry, guid: &str) -> String {
    let vars = e.table.variables();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{id}\" guid=\"{guid}\" description=\"{d}\" \
generationTool=\"eapf-fmu {ver}\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        id = escape(e.identifier),
        guid = escape(guid),
        d = escape(e.description),
        ver = env!("CARGO_PKG_VERSION"),
    );
    let common = "canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" \
canNotUseMemoryManagementFunctions=\"true\" providesDirectionalDerivative=\"false\"";
    if e.model_exchange {
        let _ = writeln!(
            x,
            "  <ModelExchange modelIdentifier=\"{}\" needsExecutionTool=\"false\" \
completedIntegratorStepNotNeeded=\"true\" {common}/>",
            escape(e.identifier)
        );
    }
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" {common} \
canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\"/>",
        escape(e.identifier)
    );
    x.push_str(&unit_definitions(vars));
    x.push_str(&log_categories());
    let ex = &e.experiment;
    let tol = ex
        .tolerance
        .map(|t| format!(" tolerance=\"{}\"", num(t)))
        .unwrap_or_default();
    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\"{tol} stepSize=\"{}\"/>",
        num(ex.start_time),
        num(ex.stop_time),
        num(ex.step_size)
    );
    // 1-based index of every scalar, by value reference.
    let mut index: HashMap<u32, usize> = HashMap::new();
    let mut n = 0;
    for v in vars {
        for vr in v.vrs() {
            n += 1;
            index.insert(vr, n);
        }
    }
    x.push_str("  <ModelVariables>\n");
    for v in vars {
        for el in 0..v.len {
            let vr = v.vr + el as u32;
            let mut a = format!(
                "name=\"{}\" valueReference=\"{vr}\"",
                escape(&v.element_name(el))
            );
            let d = v.element_description(el);
            if !d.is_empty() {
                let _ = write!(a, " description=\"{}\"", escape(&d));
            }
            let _ = write!(
                a,
                " causality=\"{}\" variability=\"{}\"",
                v.causality.xml(),
                v.variability.xml()
            );
            if let Some(init) = v.initial {
                let _ = write!(a, " initial=\"{}\"", init.xml());
            }
            let _ = writeln!(x, "    <!-- index {} -->", index[&vr]);
            let _ = writeln!(
                x,
                "    <ScalarVariable {a}>\n      {}\n    </ScalarVariable>",
                type_element(v, el, &index)
            );
        }
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let inputs: BTreeSet<u32> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.vr)
        .collect();
    // Dependencies of a variable as sorted scalar indices: every element of
    // each variable it depends on (outputs: inputs only; derivatives:
    // inputs and states).
    let deps = |v: &Variable, states_too: bool| -> String {
        let mut d: Vec<usize> = Vec::new();
        for dep in &v.depends_on {
            if !states_too && !inputs.contains(dep) {
                continue;
            }
            if let Some(i) = e.table.index_of_vr(*dep) {
                d.extend(e.table.get(i).vrs().filter_map(|r| index.get(&r).copied()));
            }
        }
        d.sort_unstable();
        d.dedup();
        d.iter()
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    };
    let outputs: Vec<&Variable> = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for v in &outputs {
            let d = deps(v, false);
            for vr in v.vrs() {
                let _ = writeln!(
                    x,
                    "      <Unknown index=\"{}\" dependencies=\"{d}\"/>",
                    index[&vr]
                );
            }
        }
        x.push_str("    </Outputs>\n");
    }
    let derivatives: Vec<&Variable> = e
        .table
        .states()
        .iter()
        .map(|(_, d)| e.table.get(*d))
        .collect();
    if !derivatives.is_empty() {
        x.push_str("    <Derivatives>\n");
        for v in &derivatives {
            let d = deps(v, true);
            for vr in v.vrs() {
                let _ = writeln!(
                    x,
                    "      <Unknown index=\"{}\" dependencies=\"{d}\"/>",
                    index[&vr]
                );
            }
        }
        x.push_str("    </Derivatives>\n");
    }
    // InitialUnknowns (FMI 2.0 §2.2.8): outputs with initial approx or
    // calculated, and continuous states and state derivatives with initial
    // approx or calculated, in index order. Their initial values depend on
    // the parameters: no `dependencies` attribute (= may depend on all).
    let state_vrs: BTreeSet<u32> = e
        .table
        .states()
        .iter()
        .map(|(s, _)| e.table.get(*s).vr)
        .collect();
    let mut initial: Vec<usize> = vars
        .iter()
        .filter(|v| {
            (v.causality == Causality::Output
                || v.derivative_of.is_some()
                || state_vrs.contains(&v.vr))
                && matches!(v.initial, Some(Initial::Approx | Initial::Calculated))
        })
        .flat_map(|v| v.vrs().map(|vr| index[&vr]).collect::<Vec<_>>())
        .collect();
    initial.sort_unstable();
    if !initial.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for i in initial {
            let _ = writeln!(x, "      <Unknown index=\"{i}\"/>");
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
