//! The FMI layer knows no model: nothing under `src/fmi/`, `src/fmi2/` or
//! `src/fmi3/` names the models or the core, the two versions do not use
//! each other, and no two modules of the crate import each other (directly
//! or around a circle). Read from the source text.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Module path of a source file (`fmi/table.rs` → `fmi::table`, `lib.rs` → ``).
fn module(src: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|s| s.to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    parts.join("::")
}

/// The crate modules a file imports (`use crate::…` and `use super::…`).
fn imports(me: &str, text: &str, modules: &BTreeSet<String>) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for stmt in text.split("use ").skip(1) {
        let stmt = &stmt[..stmt.find(';').unwrap_or(stmt.len())];
        let head: String = stmt.chars().take_while(|c| *c != '{').collect();
        let mut parts: Vec<String> = head
            .split("::")
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect();
        let mut base: Vec<String> = match parts.first().map(String::as_str) {
            Some("crate") => Vec::new(),
            Some("super") => {
                let mut b: Vec<String> = me.split("::").map(str::to_string).collect();
                b.pop();
                b
            }
            _ => continue,
        };
        parts.remove(0);
        while parts.first().is_some_and(|p| p == "super") {
            base.pop();
            parts.remove(0);
        }
        let items: Vec<String> = match stmt.find('{') {
            Some(i) => stmt[i + 1..]
                .split(',')
                .map(|s| s.trim().split("::").next().unwrap_or("").to_string())
                .collect(),
            None => vec![String::new()],
        };
        for item in items {
            let mut path = base.clone();
            path.extend(parts.iter().cloned());
            if !item.is_empty() {
                path.push(item);
            }
            while !path.is_empty() {
                let m = path.join("::");
                if modules.contains(&m) {
                    if m != me {
                        out.insert(m);
                    }
                    break;
                }
                path.pop();
            }
        }
    }
    out
}

#[test]
fn the_fmi_layer_knows_no_model_and_no_module_circles() {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let texts: BTreeMap<String, String> = files
        .iter()
        .map(|f| (module(&src, f), std::fs::read_to_string(f).unwrap()))
        .collect();
    let modules: BTreeSet<String> = texts.keys().cloned().collect();
    let graph: BTreeMap<String, BTreeSet<String>> = texts
        .iter()
        .map(|(m, t)| (m.clone(), imports(m, t, &modules)))
        .collect();
    assert!(
        graph["fmi::instance"].contains("fmi::state"),
        "the parser finds imports"
    );
    for (m, deps) in &graph {
        let layer = ["fmi", "fmi2", "fmi3"]
            .iter()
            .find(|l| m == *l || m.starts_with(&format!("{l}::")));
        let Some(layer) = layer else { continue };
        let code: String = texts[m]
            .lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .collect();
        assert!(!code.contains("eapf_core"), "{m} uses the core");
        for d in deps {
            assert!(!d.starts_with("models"), "{m} imports {d}");
            if *layer == "fmi" {
                assert!(d.starts_with("fmi::"), "{m} (the shared layer) imports {d}");
            } else {
                let other = if *layer == "fmi2" { "fmi3" } else { "fmi2" };
                assert!(!d.starts_with(other), "{m} imports the other version's {d}");
            }
        }
    }
    // No circles: a depth-first search finds no back edge.
    fn visit(
        m: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) {
        state.insert(m.to_string(), 1);
        path.push(m.to_string());
        for d in &g[m] {
            match state.get(d).copied().unwrap_or(0) {
                1 => panic!("import circle: {:?} -> {d}", path),
                0 => visit(d, g, state, path),
                _ => {}
            }
        }
        path.pop();
        state.insert(m.to_string(), 2);
    }
    let mut state = BTreeMap::new();
    for m in graph.keys() {
        if state.get(m).copied().unwrap_or(0) == 0 {
            visit(m, &graph, &mut state, &mut Vec::new());
        }
    }
}

/// The shipped library builds on libraries only: no host-program crate
/// (`eapf-sim`: argument parsing, random scene generators) among the FMU
/// crate's normal dependencies, and none in what `eapf-pipeline` pulls in.
#[test]
fn the_fmu_library_depends_on_no_program_crate() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for manifest in [root.join("Cargo.toml"), root.join("../pipeline/Cargo.toml")] {
        let text = std::fs::read_to_string(&manifest).unwrap();
        let deps = text
            .split("[dependencies]")
            .nth(1)
            .expect("a [dependencies] table")
            .split("\n[")
            .next()
            .unwrap();
        for program in ["eapf-sim", "clap", "rand"] {
            assert!(
                !deps.lines().any(|l| l.trim_start().starts_with(program)),
                "{}: depends on {program}",
                manifest.display()
            );
        }
    }
}
