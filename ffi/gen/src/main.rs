//! `cargo run -p eapf-ffi-gen [-- --check]`: writes (or checks) the `float`
//! twins `ffi/src/float/*.rs` and the headers `ffi/include/eapf.h`,
//! `ffi/include/eapf_f32.h` (see the crate docs).

use std::process::ExitCode;

fn main() -> ExitCode {
    let check = match std::env::args().nth(1).as_deref() {
        None => false,
        Some("--check") => true,
        Some("-h" | "--help") => {
            println!("usage: eapf-ffi-gen [--check]\n  writes the float twins and the C headers of eapf-ffi;\n  --check: exit 1 if a committed file differs");
            return ExitCode::SUCCESS;
        }
        Some(other) => {
            eprintln!("eapf-ffi-gen: unknown argument `{other}` (try --help)");
            return ExitCode::from(2);
        }
    };
    let root = eapf_ffi_gen::repo_root();
    let files = match eapf_ffi_gen::generate(&root) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("eapf-ffi-gen: {e}");
            return ExitCode::FAILURE;
        }
    };
    if check {
        let stale = eapf_ffi_gen::stale(&root, &files);
        if !stale.is_empty() {
            for p in stale {
                eprintln!("stale: {} (run `cargo run -p eapf-ffi-gen`)", p.display());
            }
            return ExitCode::FAILURE;
        }
        println!("eapf-ffi-gen: {} generated files up to date", files.len());
    } else if let Err(e) = eapf_ffi_gen::write(&root, &files) {
        eprintln!("eapf-ffi-gen: {e}");
        return ExitCode::FAILURE;
    }
    print!("{}", eapf_ffi_gen::report(&files));
    ExitCode::SUCCESS
}
