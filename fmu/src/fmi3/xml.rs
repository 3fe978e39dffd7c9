//! FMI 3.0 `modelDescription.xml`, generated from the same variable table as
//! the FMI 2.0 one ([`crate::fmi2::xml`]): the same names, value references
//! (an array takes its first element's), bounds, units, start values and
//! dependencies; an array with uniform bounds is one variable with a
//! `<Dimension>`, one with per-element bounds stays the scalars `name[i]`.
//! The instantiation token is a UUID v5 of this XML written with an empty
//! token ([`crate::fmi::token`]).

use crate::fmi::model::{FmiVersion, ModelEntry};
use crate::fmi::table::Fmi3Item;
use crate::fmi::token;
use crate::fmi::variable::{Attributes, Causality, Initial, Variable};
use crate::fmi::xml::{escape, log_categories, num, unit_definitions};
use std::collections::BTreeSet;
use std::fmt::Write as _;

/// The instantiation token of `e`: a UUID v5 of its description written
/// with `instantiationToken=""`.
pub fn token(e: &ModelEntry) -> String {
    token::derive(&render(e, ""))
}

/// The instantiation token of `e`, derived once per process and kept.
pub fn token_of(e: &ModelEntry) -> &str {
    e.id(FmiVersion::V3, token)
}

/// The FMI 3.0 `modelDescription.xml` of `e`.
pub fn model_description(e: &ModelEntry) -> String {
    render(e, token_of(e))
}

fn join<T>(xs: impl Iterator<Item = T>, f: impl Fn(T) -> String) -> String {
    xs.map(f).collect::<Vec<_>>().join(" ")
}

/// The value references (FMI 3.0 items) that stand for variable `i`.
fn item_vrs(e: &ModelEntry, i: usize) -> Vec<u32> {
    let v = e.table.get(i);
    match e.table.fmi3_item(v.vr) {
        Some(Fmi3Item::Whole(_)) => vec![v.vr],
        _ => v.vrs().collect(),
    }
}

/// One `<Float64 …>` (etc.) element: whole variable or element `el`.
fn variable_element(e: &ModelEntry, v: &Variable, el: Option<usize>) -> String {
    let (name, vr, desc) = match el {
        Some(k) => (v.element_name(k), v.vr + k as u32, v.element_description(k)),
        None => (v.name.clone(), v.vr, v.description.clone()),
    };
    let elems: Vec<usize> = match el {
        Some(k) => vec![k],
        None => (0..v.len).collect(),
    };
    let mut a = format!("name=\"{}\" valueReference=\"{vr}\"", escape(&name));
    if !desc.is_empty() {
        let _ = write!(a, " description=\"{}\"", escape(&desc));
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
    let first = elems[0];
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
                let _ = write!(a, " min=\"{}\"", num(m[first]));
            }
            if let Some(m) = max {
                let _ = write!(a, " max=\"{}\"", num(m[first]));
            }
            if let Some(n) = nominal {
                let _ = write!(a, " nominal=\"{}\"", num(*n));
            }
            if let Some(s) = start {
                let _ = write!(a, " start=\"{}\"", join(elems.iter(), |k| num(s[*k])));
            }
            if let Some(s) = v.derivative_of {
                let _ = write!(a, " derivative=\"{s}\"");
            }
        }
        Attributes::Int32 { start, min, max } => {
            if let Some(m) = min {
                let _ = write!(a, " min=\"{m}\"");
            }
            if let Some(m) = max {
                let _ = write!(a, " max=\"{m}\"");
            }
            if let Some(s) = start {
                let _ = write!(
                    a,
                    " start=\"{}\"",
                    join(elems.iter(), |k| s[*k].to_string())
                );
            }
        }
        Attributes::Boolean { start } => {
            if let Some(s) = start {
                let _ = write!(
                    a,
                    " start=\"{}\"",
                    join(elems.iter(), |k| s[*k].to_string())
                );
            }
        }
        Attributes::String { .. } => {}
    }
    let tag = v.base().fmi3();
    let dimension = el.is_none() && v.array;
    let strings: Vec<String> = match (&v.attributes, el) {
        (Attributes::String { start: Some(s) }, _) => elems
            .iter()
            .map(|k| format!("      <Start value=\"{}\"/>\n", escape(&s[*k])))
            .collect(),
        _ => Vec::new(),
    };
    let _ = e;
    if !dimension && strings.is_empty() {
        format!("    <{tag} {a}/>\n")
    } else {
        let mut s = format!("    <{tag} {a}>\n");
        s.extend(strings);
        if dimension {
            let _ = writeln!(s, "      <Dimension start=\"{}\"/>", v.len);
        }
        let _ = writeln!(s, "    </{tag}>");
        s
    }
}

fn render(e: &ModelEntry, token: &str) -> String {
    let vars = e.table.variables();
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{id}\" instantiationToken=\"{token}\" \
description=\"{d}\" generationTool=\"eapf-fmu {ver}\" variableNamingConvention=\"structured\">",
        id = escape(e.identifier),
        token = escape(token),
        d = escape(e.description),
        ver = env!("CARGO_PKG_VERSION"),
    );
    let common = "canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" \
providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" \
providesPerElementDependencies=\"false\"";
    if e.model_exchange {
        let _ = writeln!(
            x,
            "  <ModelExchange modelIdentifier=\"{}\" needsExecutionTool=\"false\" \
canBeInstantiatedOnlyOncePerProcess=\"false\" {common} needsCompletedIntegratorStep=\"false\" \
providesEvaluateDiscreteStates=\"false\"/>",
            escape(e.identifier)
        );
    }
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" \
canBeInstantiatedOnlyOncePerProcess=\"false\" {common} canHandleVariableCommunicationStepSize=\"true\" \
maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" \
canReturnEarlyAfterIntermediateUpdate=\"false\" hasEventMode=\"false\" providesEvaluateDiscreteStates=\"false\"/>",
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
    x.push_str("  <ModelVariables>\n");
    for item in e.table.fmi3_items() {
        match item {
            Fmi3Item::Whole(i) => x.push_str(&variable_element(e, e.table.get(i), None)),
            Fmi3Item::Element(i, k) => x.push_str(&variable_element(e, e.table.get(i), Some(k))),
        }
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let inputs: BTreeSet<u32> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.vr)
        .collect();
    let deps = |v: &Variable, states_too: bool| -> String {
        let mut d: Vec<u32> = Vec::new();
        for dep in &v.depends_on {
            if !states_too && !inputs.contains(dep) {
                continue;
            }
            if let Some(i) = e.table.index_of_vr(*dep) {
                d.extend(item_vrs(e, i));
            }
        }
        d.sort_unstable();
        d.dedup();
        join(d.iter(), |r| r.to_string())
    };
    // Model structure elements per FMI 3.0 item of a variable.
    let items = |v: &Variable| -> Vec<u32> {
        e.table
            .index_of_vr(v.vr)
            .map(|i| item_vrs(e, i))
            .unwrap_or_default()
    };
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        let d = deps(v, false);
        for vr in items(v) {
            let _ = writeln!(
                x,
                "    <Output valueReference=\"{vr}\" dependencies=\"{d}\"/>"
            );
        }
    }
    for (_, di) in e.table.states() {
        let v = e.table.get(*di);
        let d = deps(v, true);
        for vr in items(v) {
            let _ = writeln!(
                x,
                "    <ContinuousStateDerivative valueReference=\"{vr}\" dependencies=\"{d}\"/>"
            );
        }
    }
    // InitialUnknown (FMI 3.0 §2.4.8): outputs, continuous states and state
    // derivatives with initial approx or calculated, in value-reference order.
    let state_vrs: BTreeSet<u32> = e
        .table
        .states()
        .iter()
        .map(|(s, _)| e.table.get(*s).vr)
        .collect();
    let mut initial: Vec<u32> = vars
        .iter()
        .filter(|v| {
            (v.causality == Causality::Output
                || v.derivative_of.is_some()
                || state_vrs.contains(&v.vr))
                && matches!(v.initial, Some(Initial::Approx | Initial::Calculated))
        })
        .flat_map(items)
        .collect();
    initial.sort_unstable();
    for vr in initial {
        let _ = writeln!(x, "    <InitialUnknown valueReference=\"{vr}\"/>");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
