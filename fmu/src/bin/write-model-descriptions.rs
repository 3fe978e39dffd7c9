//! Writes every model's FMI 2.0 and FMI 3.0 descriptions from its variable
//! table: `OUT/<Model>/modelDescription.xml` (FMI 2.0) and
//! `OUT/fmi3/<Model>/modelDescription.xml` (FMI 3.0), `OUT` defaulting to
//! the repository's `modelDescription/`. With `--docs DIR` also the HTML
//! documentation and SVG diagram: `DIR/<Model>/_main.html` (FMI 2.0's entry
//! page) and `DIR/fmi3/<Model>/index.html` (FMI 3.0's), each with
//! `diagram.svg`.
//!
//! `cargo run -p eapf-fmu --bin write-model-descriptions [-- OUT_DIR] [--docs DIR]`

use eapf_fmu::fmi::xml::{diagram_svg, documentation_html};
use eapf_fmu::{fmi2, fmi3};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

fn write(dir: &Path, files: &[(&str, String)]) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for (name, text) in files {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        println!("{}", p.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let mut out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    let mut docs: Option<PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--docs" => match args.next() {
                Some(d) => docs = Some(PathBuf::from(d)),
                None => {
                    eprintln!("--docs needs a directory");
                    return ExitCode::FAILURE;
                }
            },
            "-h" | "--help" => {
                println!("usage: write-model-descriptions [OUT_DIR] [--docs DIR]");
                return ExitCode::SUCCESS;
            }
            s if s.starts_with('-') => {
                eprintln!("unknown option {s} (see --help)");
                return ExitCode::FAILURE;
            }
            _ => out = PathBuf::from(a),
        }
    }
    for e in eapf_fmu::models::registry() {
        if let Err(msg) = e.table.validate() {
            eprintln!("{}: invalid variable table: {msg}", e.identifier);
            return ExitCode::FAILURE;
        }
        let guid = fmi2::xml::guid_of(e);
        let token = fmi3::xml::token_of(e);
        let mut jobs = vec![
            (
                out.join(e.identifier),
                vec![("modelDescription.xml", fmi2::xml::model_description(e))],
            ),
            (
                out.join("fmi3").join(e.identifier),
                vec![("modelDescription.xml", fmi3::xml::model_description(e))],
            ),
        ];
        if let Some(d) = &docs {
            let kinds = if e.model_exchange {
                "co-simulation and model exchange"
            } else {
                "co-simulation"
            };
            jobs.push((
                d.join(e.identifier),
                vec![
                    (
                        "_main.html",
                        documentation_html(e, &format!("FMI 2.0 {kinds}"), &format!("GUID {guid}")),
                    ),
                    ("diagram.svg", diagram_svg(e)),
                ],
            ));
            jobs.push((
                d.join("fmi3").join(e.identifier),
                vec![
                    (
                        "index.html",
                        documentation_html(
                            e,
                            &format!("FMI 3.0 {kinds}"),
                            &format!("instantiationToken {token}"),
                        ),
                    ),
                    ("diagram.svg", diagram_svg(e)),
                ],
            ));
        }
        for (dir, files) in jobs {
            if let Err(msg) = write(&dir, &files) {
                eprintln!("{msg}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}
