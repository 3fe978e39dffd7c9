//! The committed `modelDescription/` files are the generated ones (FMI 2.0
//! under `modelDescription/<Model>/`, FMI 3.0 under
//! `modelDescription/fmi3/<Model>/`), both come from one table (a drift test
//! between them), the identifiers are UUID v5 of the XML content, and the
//! table validator rejects what the standards forbid.

mod common;
use eapf_fmu::fmi::table::TableBuilder;
use eapf_fmu::fmi::token;
use eapf_fmu::fmi::{Causality, Spec, Variability};
use eapf_fmu::models::registry;
use eapf_fmu::{fmi2, fmi3};
use std::collections::BTreeMap;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription")
}

#[test]
fn committed_model_descriptions_are_up_to_date() {
    let models = registry();
    assert!(!models.is_empty());
    for e in models {
        for (path, text) in [
            (
                root().join(e.identifier).join("modelDescription.xml"),
                fmi2::xml::model_description(e),
            ),
            (
                root()
                    .join("fmi3")
                    .join(e.identifier)
                    .join("modelDescription.xml"),
                fmi3::xml::model_description(e),
            ),
        ] {
            let committed = std::fs::read_to_string(&path)
                .unwrap_or_else(|err| panic!("{}: {err}", path.display()));
            assert!(
                committed == text,
                "{} is out of date: run `cargo run -p eapf-fmu --bin write-model-descriptions`",
                path.display()
            );
        }
    }
    // Every committed folder belongs to a registered model.
    for dir in [root(), root().join("fmi3")] {
        for d in std::fs::read_dir(&dir).unwrap() {
            let name = d.unwrap().file_name().into_string().unwrap();
            assert!(
                name == "fmi3" && dir == root() || models.iter().any(|e| e.identifier == name),
                "{}/{name} has no model in the registry",
                dir.display()
            );
        }
    }
}

#[test]
fn registered_tables_are_valid_and_identifiers_distinct() {
    let models = registry();
    let mut seen = Vec::new();
    for e in models {
        e.table
            .validate()
            .unwrap_or_else(|m| panic!("{}: {m}", e.identifier));
        for id in [fmi2::xml::guid_of(e), fmi3::xml::token_of(e)] {
            assert!(id.starts_with('{') && id.len() == 38, "{id}");
            // UUID version 5 (RFC 9562: version nibble 5, variant 10xx).
            assert_eq!(&id[15..16], "5", "{id}");
            assert!("89ab".contains(&id[20..21]), "{id}");
            assert!(!seen.contains(&id.to_string()), "{id} used twice");
            seen.push(id.to_string());
        }
    }
}

/// The identifier is a UUID v5 of the XML written with an empty one: an
/// independent re-derivation from the committed file's text.
#[test]
fn identifiers_are_derived_from_the_xml_content() {
    for e in registry() {
        let xml = fmi2::xml::model_description(e);
        let guid = fmi2::xml::guid_of(e);
        let canonical = xml.replacen(&format!("guid=\"{guid}\""), "guid=\"\"", 1);
        assert_eq!(token::derive(&canonical), guid);
        let xml3 = fmi3::xml::model_description(e);
        let tok = fmi3::xml::token_of(e);
        let canonical3 = xml3.replacen(
            &format!("instantiationToken=\"{tok}\""),
            "instantiationToken=\"\"",
            1,
        );
        assert_eq!(token::derive(&canonical3), tok);
        // Any change of content changes it (one more space at the end).
        assert_ne!(token::derive(&format!("{canonical} ")), guid);
    }
}

/// FMI 2.0 and FMI 3.0 describe the same variables: every FMI 2.0 scalar
/// (name, value reference, causality, variability, unit, bounds, start) is an
/// element of one FMI 3.0 variable with the same attributes. Parsed from the
/// committed XML text, independently of the writer.
#[test]
fn fmi2_and_fmi3_descriptions_do_not_drift() {
    fn attrs(tag: &str) -> BTreeMap<String, String> {
        let mut m = BTreeMap::new();
        let mut rest = tag;
        while let Some(eq) = rest.find("=\"") {
            let key = rest[..eq].rsplit(' ').next().unwrap().to_string();
            let after = &rest[eq + 2..];
            let end = after.find('"').unwrap();
            m.insert(key, after[..end].to_string());
            rest = &after[end + 1..];
        }
        m
    }
    for e in registry() {
        let x2 = std::fs::read_to_string(root().join(e.identifier).join("modelDescription.xml"))
            .unwrap();
        let x3 = std::fs::read_to_string(
            root()
                .join("fmi3")
                .join(e.identifier)
                .join("modelDescription.xml"),
        )
        .unwrap();
        // FMI 2.0 scalars: name -> attributes of <ScalarVariable> and its type element.
        let mut s2 = BTreeMap::new();
        for block in x2.split("<ScalarVariable ").skip(1) {
            let end = block.find("</ScalarVariable>").unwrap();
            let mut a = attrs(&block[..end]);
            a.remove("derivative"); // an index in FMI 2.0, a value reference in 3.0
            s2.insert(a["name"].clone(), a);
        }
        // FMI 3.0 variables, expanded to FMI 2.0 scalars.
        let mut s3 = BTreeMap::new();
        let body = &x3[x3.find("<ModelVariables>").unwrap()..x3.find("</ModelVariables>").unwrap()];
        let lines: Vec<&str> = body.lines().map(str::trim).collect();
        let mut k = 0;
        while k < lines.len() {
            let line = lines[k];
            k += 1;
            if !["<Float64 ", "<Int32 ", "<Boolean ", "<String "]
                .iter()
                .any(|t| line.starts_with(t))
            {
                continue;
            }
            let mut dim = None;
            if !line.ends_with("/>") {
                while !lines[k].starts_with("</") {
                    if let Some(n) = lines[k].strip_prefix("<Dimension start=\"") {
                        dim = Some(n.split('"').next().unwrap().parse::<usize>().unwrap());
                    }
                    k += 1;
                }
            }
            let mut a = attrs(line);
            a.remove("derivative");
            let name = a["name"].clone();
            let vr: u32 = a["valueReference"].parse().unwrap();
            let starts: Vec<String> = a
                .get("start")
                .map(|s| s.split(' ').map(str::to_string).collect())
                .unwrap_or_default();
            match dim {
                None => {
                    s3.insert(name, a);
                }
                Some(n) => {
                    for i in 0..n {
                        let mut el = a.clone();
                        let el_name =
                            match name.strip_prefix("der(").and_then(|x| x.strip_suffix(')')) {
                                Some(inner) => format!("der({inner}[{}])", i + 1),
                                None => format!("{name}[{}]", i + 1),
                            };
                        el.insert("name".into(), el_name.clone());
                        el.insert("valueReference".into(), (vr + i as u32).to_string());
                        if !starts.is_empty() {
                            let s = &starts[if starts.len() == 1 { 0 } else { i }];
                            el.insert("start".into(), s.clone());
                        }
                        s3.insert(el_name, el);
                    }
                }
            }
        }
        assert_eq!(
            s2.keys().collect::<Vec<_>>(),
            s3.keys().collect::<Vec<_>>(),
            "{}: FMI 2.0 and 3.0 variable names differ",
            e.identifier
        );
        for (name, a2) in &s2 {
            let a3 = &s3[name];
            for key in [
                "valueReference",
                "causality",
                "variability",
                "initial",
                "unit",
                "min",
                "max",
                "start",
            ] {
                assert_eq!(a2.get(key), a3.get(key), "{}: {name}: {key}", e.identifier);
            }
        }
    }
}

fn base() -> TableBuilder {
    let mut t = TableBuilder::new();
    let u = t.real(Spec::input("u").start(0.0).unit("N.m"));
    t.real(Spec::output("y").unit("rad").depends_on([u.vr()]));
    t.real(Spec::parameter("p").start(1.0).range(0.0, 2.0));
    t
}

#[test]
fn validator_rejects_illegal_tables() {
    base().finish().validate().unwrap();
    type Mutation = Box<dyn Fn(&mut TableBuilder)>;
    let cases: Vec<(&str, Mutation)> = vec![
        (
            "duplicate name",
            Box::new(|t| {
                t.real(Spec::parameter("p").start(0.0));
            }),
        ),
        (
            "continuous parameter",
            Box::new(|t| {
                t.real(
                    Spec::parameter("c")
                        .start(0.0)
                        .variability(Variability::Continuous),
                );
            }),
        ),
        (
            "input without start",
            Box::new(|t| {
                t.real(Spec::input("v"));
            }),
        ),
        (
            "calculated output with start",
            Box::new(|t| {
                t.real(Spec::output("z").start(0.0));
            }),
        ),
        (
            "undeclared unit",
            Box::new(|t| {
                t.real(Spec::parameter("f").start(0.0).unit("furlong"));
            }),
        ),
        (
            "start outside range",
            Box::new(|t| {
                t.real(Spec::parameter("r").start(3.0).range(0.0, 2.0));
            }),
        ),
        (
            "dependency on a parameter",
            Box::new(|t| {
                t.real(Spec::output("w").depends_on([3]));
            }),
        ),
        (
            "continuous integer",
            Box::new(|t| {
                t.int(Spec::output("k").variability(Variability::Continuous));
            }),
        ),
        (
            "start of the wrong type",
            Box::new(|t| {
                t.int(Spec::parameter("n").start(1.5));
            }),
        ),
        (
            "bounds of the wrong length",
            Box::new(|t| {
                t.reals::<3>(
                    Spec::parameter("a")
                        .start(0.0)
                        .ranges(&[(0.0, 1.0), (0.0, 1.0)]),
                );
            }),
        ),
        (
            "derivative of a missing state",
            Box::new(|t| {
                t.real(Spec::local("der(x)").derivative_of(99));
            }),
        ),
        (
            "array name clashing with a scalar",
            Box::new(|t| {
                t.reals::<2>(Spec::parameter("p").start(0.0));
            }),
        ),
    ];
    for (what, mutate) in cases {
        let mut t = base();
        mutate(&mut t);
        assert!(t.finish().validate().is_err(), "not rejected: {what}");
    }
    let _ = Causality::Input;
}
