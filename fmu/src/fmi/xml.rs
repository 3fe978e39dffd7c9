//! XML helpers shared by the FMI 2.0 and 3.0 descriptions, and the HTML
//! documentation and SVG diagram packed into every FMU.

use super::logger::LOG_CATEGORIES;
use super::model::ModelEntry;
use super::table::UNITS;
use super::variable::{Attributes, Causality, Variable};
use std::collections::BTreeSet;
use std::fmt::Write as _;

/// XML-escapes `s` for attribute values and text.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c => o.push(c),
        }
    }
    o
}

/// Shortest decimal that round-trips (Rust's `{:?}` for f64), as XML wants.
pub fn num(x: f64) -> String {
    let s = format!("{x:?}");
    s.strip_suffix(".0").map(str::to_owned).unwrap_or(s)
}

/// `<UnitDefinitions>` for the units `vars` use (empty if none).
pub fn unit_definitions(vars: &[Variable]) -> String {
    let used: BTreeSet<&str> = vars
        .iter()
        .filter_map(|v| match &v.attributes {
            Attributes::Float64 { unit, .. } => *unit,
            _ => None,
        })
        .collect();
    let mut x = String::new();
    if used.is_empty() {
        return x;
    }
    x.push_str("  <UnitDefinitions>\n");
    for (name, [kg, m, s, rad]) in UNITS.iter().filter(|u| used.contains(u.0)) {
        let mut b = String::new();
        for (k, val) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
            if *val != 0 {
                let _ = write!(b, " {k}=\"{val}\"");
            }
        }
        let _ = writeln!(
            x,
            "    <Unit name=\"{}\">\n      <BaseUnit{b}/>\n    </Unit>",
            escape(name)
        );
    }
    x.push_str("  </UnitDefinitions>\n");
    x
}

/// `<LogCategories>` of [`LOG_CATEGORIES`].
pub fn log_categories() -> String {
    let mut x = String::from("  <LogCategories>\n");
    for (name, d) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            escape(d)
        );
    }
    x.push_str("  </LogCategories>\n");
    x
}

/// A block diagram (SVG) of the model: inputs on the left, outputs on the
/// right, parameters on top, one arrow per array.
pub fn diagram_svg(e: &ModelEntry) -> String {
    let groups = |c: Causality| -> Vec<String> {
        let mut g: Vec<String> = Vec::new();
        for v in e.table.variables().iter().filter(|v| v.causality == c) {
            let base = v.name.split('[').next().unwrap_or(&v.name).to_string();
            if !g.contains(&base) {
                g.push(base);
            }
        }
        g
    };
    let (ins, outs, pars) = (
        groups(Causality::Input),
        groups(Causality::Output),
        groups(Causality::Parameter),
    );
    let rows = ins.len().max(outs.len()).max(1);
    let box_h = 40 + 30 * rows;
    let top = 40 + 16 * pars.len();
    let h = top + box_h + 30;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"13\">\n"
    );
    let _ = writeln!(
        s,
        "<rect x=\"220\" y=\"{top}\" width=\"200\" height=\"{box_h}\" fill=\"#eef3fb\" stroke=\"#234\" stroke-width=\"2\"/>"
    );
    let _ = writeln!(
        s,
        "<text x=\"320\" y=\"{}\" text-anchor=\"middle\" font-weight=\"bold\">{}</text>",
        top + 22,
        escape(e.identifier)
    );
    for (i, p) in pars.iter().enumerate() {
        let _ = writeln!(
            s,
            "<text x=\"320\" y=\"{}\" text-anchor=\"middle\" fill=\"#555\">{}</text>",
            20 + 16 * i,
            escape(p)
        );
    }
    let _ = writeln!(
        s,
        "<line x1=\"320\" y1=\"{}\" x2=\"320\" y2=\"{top}\" stroke=\"#555\" stroke-dasharray=\"4\"/>",
        20 + 16 * pars.len()
    );
    for (i, n) in ins.iter().enumerate() {
        let y = top + 50 + 30 * i;
        let _ = writeln!(s, "<line x1=\"80\" y1=\"{y}\" x2=\"215\" y2=\"{y}\" stroke=\"#234\" stroke-width=\"2\"/><polygon points=\"215,{} 220,{y} 215,{}\" fill=\"#234\"/><text x=\"75\" y=\"{}\" text-anchor=\"end\">{}</text>", y - 4, y + 4, y + 4, escape(n));
    }
    for (i, n) in outs.iter().enumerate() {
        let y = top + 50 + 30 * i;
        let _ = writeln!(s, "<line x1=\"420\" y1=\"{y}\" x2=\"555\" y2=\"{y}\" stroke=\"#234\" stroke-width=\"2\"/><polygon points=\"555,{} 560,{y} 555,{}\" fill=\"#234\"/><text x=\"565\" y=\"{}\">{}</text>", y - 4, y + 4, y + 4, escape(n));
    }
    s.push_str("</svg>\n");
    s
}

/// `documentation/_main.html` (the FMI 2.0 entry page; FMI 3.0 calls it
/// `index.html`): description, diagram and the variable table.
pub fn documentation_html(e: &ModelEntry, version: &str, ids: &str) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title>\
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}table{{border-collapse:collapse}}\
td,th{{border:1px solid #bbb;padding:2px 6px;font-size:90%}}</style></head><body>\n\
<h1>{id}</h1>\n<p>{d}</p>\n<p>{version}, {ids}. Default experiment: \
{t0} s to {t1} s, step {dt} s.</p>\n<p><img src=\"diagram.svg\" alt=\"block diagram\"/></p>\n\
<table>\n<tr><th>name</th><th>vr</th><th>type</th><th>elements</th><th>causality</th><th>variability</th><th>start</th>\
<th>min</th><th>max</th><th>unit</th><th>description</th></tr>\n",
        id = escape(e.identifier),
        d = escape(e.description),
        version = escape(version),
        ids = escape(ids),
        t0 = e.experiment.start_time,
        t1 = e.experiment.stop_time,
        dt = e.experiment.step_size,
    );
    fn list<T: ToString>(v: &Option<Vec<T>>) -> String {
        let Some(v) = v else { return String::new() };
        let mut items: Vec<String> = v.iter().map(|x| x.to_string()).collect();
        items.dedup();
        items.join(" ")
    }
    for v in e.table.variables() {
        let (start, min, max, unit) = match &v.attributes {
            Attributes::Float64 {
                start,
                min,
                max,
                unit,
                ..
            } => (
                list(start),
                list(min),
                list(max),
                unit.unwrap_or("").to_string(),
            ),
            Attributes::Int32 { start, min, max } => (
                list(start),
                min.map(|x| x.to_string()).unwrap_or_default(),
                max.map(|x| x.to_string()).unwrap_or_default(),
                String::new(),
            ),
            Attributes::Boolean { start } => {
                (list(start), String::new(), String::new(), String::new())
            }
            Attributes::String { start } => {
                (list(start), String::new(), String::new(), String::new())
            }
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
<td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            v.vr,
            v.base().fmi3(),
            v.len,
            v.causality.xml(),
            v.variability.xml(),
            escape(&start),
            escape(&min),
            escape(&max),
            escape(&unit),
            escape(&v.description)
        );
    }
    h.push_str("</table>\n</body></html>\n");
    h
}
