//! The generated C face is current, and reads as the header promises: no
//! internal name leaks, object-first function names, typed enumerations
//! whose constants carry their type's prefix, and a `float` twin for every
//! `double` function.

use std::collections::BTreeSet;

fn generated() -> (std::path::PathBuf, Vec<eapf_ffi_gen::Generated>) {
    let root = eapf_ffi_gen::repo_root();
    let files = eapf_ffi_gen::generate(&root).expect("generation");
    (root, files)
}

fn text<'a>(files: &'a [eapf_ffi_gen::Generated], name: &str) -> &'a str {
    &files
        .iter()
        .find(|g| g.path.ends_with(name))
        .expect("generated header")
        .text
}

/// Declared function names (a line `<type> <name>(`, outside comments).
fn functions(h: &str) -> Vec<String> {
    h.lines()
        .filter(|l| !l.trim_start().starts_with("//") && !l.starts_with(' '))
        .filter_map(|l| {
            let open = l.find('(')?;
            let name = l[..open].rsplit([' ', '*']).next()?;
            name.starts_with("eapf_").then(|| name.to_string())
        })
        .collect()
}

fn identifiers(h: &str) -> BTreeSet<String> {
    h.lines()
        .filter(|l| !l.trim_start().starts_with("//") && !l.trim_start().starts_with('*'))
        .flat_map(|l| {
            l.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .map(str::to_string)
                .collect::<Vec<_>>()
        })
        .filter(|w| !w.is_empty())
        .collect()
}

#[test]
fn committed_files_are_current() {
    let (root, files) = generated();
    let stale = eapf_ffi_gen::stale(&root, &files);
    assert!(
        stale.is_empty(),
        "stale generated files (run `cargo run -p eapf-ffi-gen`): {stale:?}"
    );
}

#[test]
fn no_internal_names_in_the_headers() {
    let (_, files) = generated();
    for name in ["eapf.h", "eapf_f32.h"] {
        for id in identifiers(text(&files, name)) {
            let leak = id.starts_with("Eapf")
                || id.starts_with("Code")
                || id.contains("_f64")
                || id.contains("State");
            assert!(!leak, "{name}: internal name `{id}`");
        }
    }
}

#[test]
fn names_are_object_first() {
    const OBJECTS: [&str; 10] = [
        "abi",
        "status",
        "paper",
        "arm_params",
        "model",
        "scene",
        "planner",
        "controller",
        "plant",
        "trajectory",
    ];
    let (_, files) = generated();
    let h = text(&files, "eapf.h");
    let fns = functions(h);
    assert!(fns.len() > 60, "{fns:?}");
    for f in &fns {
        let object = OBJECTS
            .iter()
            .find(|o| f.starts_with(&format!("eapf_{o}_")))
            .unwrap_or_else(|| panic!("`{f}` names no object of {OBJECTS:?}"));
        // A function named after a handle type that takes such a handle takes it
        // first (`eapf_planner_config_preset(model, …)` takes no planner).
        let at = h
            .match_indices(&format!("{f}("))
            .find(|(i, _)| h[..*i].ends_with([' ', '*']))
            .expect("declaration")
            .0;
        let decl = &h[at..];
        let params: Vec<&str> = decl[decl.find('(').unwrap_or(0) + 1..decl.find(')').unwrap_or(0)]
            .split(',')
            .map(str::trim)
            .collect();
        let own = format!("eapf_{object}_t *");
        if let Some(i) = params
            .iter()
            .position(|p| p.contains(&own) && !p.contains("**"))
        {
            assert_eq!(i, 0, "`{f}` takes its {object} handle as parameter {i}");
        }
    }
}

#[test]
fn enumerations_are_typed_and_prefixed() {
    let (_, files) = generated();
    let h = text(&files, "eapf.h");
    let mut seen = 0;
    for block in h.split("\nenum ").skip(1) {
        let name = block.split_whitespace().next().unwrap_or("");
        let body = &block[block.find('{').expect("enum body")..block.find("};").expect("end")];
        // C: `typedef uint32_t <name>` (fixed size), C++ / C23: `: uint32_t`.
        assert!(
            block.contains(": uint32_t"),
            "{name}: no fixed underlying type"
        );
        assert!(
            h.contains(&format!("typedef uint32_t {name};")),
            "{name}: no uint32_t typedef for C"
        );
        let prefix = name
            .strip_suffix("_t")
            .expect("enumeration names end in _t")
            .to_uppercase()
            + "_";
        for line in body.lines().map(str::trim) {
            if let Some(constant) = line.strip_suffix(',').and_then(|l| l.split(' ').next()) {
                if constant.starts_with("EAPF_") {
                    let ok = if name == "eapf_status_t" {
                        constant == "EAPF_OK" || constant.starts_with("EAPF_ERR_")
                    } else {
                        constant.starts_with(&prefix)
                    };
                    assert!(
                        ok,
                        "{name}: constant `{constant}` lacks the prefix `{prefix}`"
                    );
                }
            }
        }
        seen += 1;
    }
    assert!(seen >= 8, "{seen} enumerations");
    // No status-like value is a bare macro any more.
    for line in h.lines().filter(|l| l.starts_with("#define EAPF_")) {
        let value = line.split_whitespace().nth(2).unwrap_or("");
        assert!(
            !["0", "1", "2", "3", "4"].contains(&value) || line.contains("EAPF_STD"),
            "an enumeration-like #define: {line}"
        );
    }
}

#[test]
fn every_double_function_has_a_float_twin() {
    let (_, files) = generated();
    let h = text(&files, "eapf.h");
    let h32 = text(&files, "eapf_f32.h");
    let twins: BTreeSet<String> = functions(h32).into_iter().collect();
    let untwinned = ["eapf_status_str", "eapf_abi_version"];
    let expected: BTreeSet<String> = functions(h)
        .into_iter()
        .filter(|f| !untwinned.contains(&f.as_str()))
        .map(|f| format!("{f}_f32"))
        .collect();
    assert_eq!(twins, expected);
    assert!(h32.contains("#include \"eapf.h\""));
    assert!(
        !identifiers(h32).contains("double"),
        "double in the float header"
    );
}
