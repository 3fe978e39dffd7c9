//! The programs' command lines: `--help`, and a clear message with a non-zero
//! exit status for an unknown flag, a bad value or an unusable output path,
//! checked before any planning starts (these runs take milliseconds).

use std::process::{Command, Output};

fn run(bin: &str, args: &[&str]) -> Output {
    Command::new(bin)
        .args(args)
        .output()
        .expect("start the program")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const CLOSED_LOOP: &str = env!("CARGO_BIN_EXE_closed_loop");
const PLAN_BENCHMARK: &str = env!("CARGO_BIN_EXE_plan_benchmark");
const PLAN_PAPER_SCENE: &str = env!("CARGO_BIN_EXE_plan_paper_scene");

#[test]
fn help_lists_every_option_with_its_default() {
    for (bin, options) in [
        (
            CLOSED_LOOP,
            &["--out", "--lambda", "--gen3-limits", "[default: 100]"][..],
        ),
        (
            PLAN_BENCHMARK,
            &["--scenes", "--seed", "--json", "--only", "[default: 200]"][..],
        ),
        (PLAN_PAPER_SCENE, &["--json"][..]),
    ] {
        let o = run(bin, &["--help"]);
        assert!(o.status.success(), "{bin} --help: {}", stderr(&o));
        let text = String::from_utf8_lossy(&o.stdout);
        for opt in options {
            assert!(text.contains(opt), "{bin} --help lacks {opt}:\n{text}");
        }
    }
}

#[test]
fn bad_values_are_refused_with_the_reason() {
    for (bin, args, reason) in [
        (
            CLOSED_LOOP,
            &["--lambda", "abc"][..],
            "invalid float literal",
        ),
        (
            CLOSED_LOOP,
            &["--lambda", "-1"][..],
            "must be a finite number > 0",
        ),
        (
            CLOSED_LOOP,
            &["--lambda", "0"][..],
            "must be a finite number > 0",
        ),
        (
            CLOSED_LOOP,
            &["--lambda", "NaN"][..],
            "must be a finite number > 0",
        ),
        (CLOSED_LOOP, &["--lambda"][..], "a value is required"),
        (
            PLAN_BENCHMARK,
            &["--scenes", "-3"][..],
            "invalid value '-3' for '--scenes <N>'",
        ),
        (PLAN_BENCHMARK, &["--seed", "1.5"][..], "invalid digit"),
    ] {
        let o = run(bin, args);
        assert_eq!(o.status.code(), Some(2), "{bin} {args:?}");
        let e = stderr(&o);
        assert!(e.contains(reason), "{bin} {args:?}: {e}");
    }
}

#[test]
fn unknown_flags_and_arguments_are_refused() {
    let o = run(CLOSED_LOOP, &["--lamda", "3"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("unexpected argument '--lamda'") && e.contains("'--lambda'"),
        "{e}"
    );
    for bin in [PLAN_BENCHMARK, PLAN_PAPER_SCENE] {
        let o = run(bin, &["extra"]);
        assert_eq!(o.status.code(), Some(2), "{bin}");
        assert!(stderr(&o).contains("unexpected argument 'extra'"), "{bin}");
    }
}

#[test]
fn an_unknown_variant_lists_the_known_ones() {
    let o = run(
        PLAN_BENCHMARK,
        &["--only", "no-such-variant", "--scenes", "0"],
    );
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("matches no variant") && e.contains("eapf (default)"),
        "{e}"
    );
    assert!(o.stdout.is_empty(), "nothing is run");
}

#[test]
fn unusable_output_paths_fail_before_the_run() {
    let missing = std::env::temp_dir()
        .join("eapf-cli-test-no-such-dir")
        .join("x.json");
    let missing = missing.to_str().unwrap();
    for (bin, args) in [
        (PLAN_BENCHMARK, vec!["--json", missing, "--scenes", "0"]),
        (PLAN_PAPER_SCENE, vec!["--json", missing]),
    ] {
        let o = run(bin, &args);
        assert_eq!(o.status.code(), Some(1), "{bin}");
        let e = stderr(&o);
        assert!(
            e.contains("cannot create") && e.contains("x.json"),
            "{bin}: {e}"
        );
        assert!(o.stdout.is_empty(), "{bin}: nothing is run");
    }
    // A file where the output folder should be.
    let file = std::env::temp_dir().join(format!("eapf-cli-test-file-{}", std::process::id()));
    std::fs::write(&file, b"").unwrap();
    let o = run(CLOSED_LOOP, &["--out", file.to_str().unwrap()]);
    std::fs::remove_file(&file).ok();
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("cannot create"), "{}", stderr(&o));
    assert!(o.stdout.is_empty(), "nothing is run");
}
