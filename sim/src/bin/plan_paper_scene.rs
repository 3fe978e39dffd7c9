//! Plans the paper's scene with every planner variant and prints a table beside
//! the paper's claims. `--json <path>` also writes the figures (`--help`).

use eapf_core::gen3::gen3;
use eapf_sim::evaluate::run;
use eapf_sim::scenes::paper_scene;
use eapf_sim::variants;

/// Plans the paper's scene with every planner variant and prints a table beside
/// the paper's claims.
#[derive(clap::Parser)]
struct Args {
    /// Also write the figures as JSON to this file.
    #[arg(long, value_name = "PATH")]
    json: Option<std::path::PathBuf>,
}

/// Prints `plan_paper_scene: <message>` and exits with status 1.
fn fail(message: String) -> ! {
    eprintln!("plan_paper_scene: {message}");
    std::process::exit(1)
}

fn main() {
    let Args { json: json_path } = clap::Parser::parse();
    // Opened now so that a bad path fails before the run, not after it.
    let json_file = json_path.as_ref().map(|p| {
        std::fs::File::create(p)
            .unwrap_or_else(|e| fail(format!("cannot create {}: {e}", p.display())))
    });
    let model = gen3::<f64>();
    let scene = paper_scene();
    println!("# The paper's scene (start q = 0, goal [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4], cylinder + 2 spheres)\n");
    println!("| variant | outcome | final joint err (rad) | final EE err (m) | path (rad) | EE path (m) | min clearance (m) | peak speed (rad/s) | reversals per joint | steps | escapes | compute (ms) |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|");
    let mut rows = Vec::new();
    for v in variants::all(&model) {
        // Best of 3 for the compute time (shared machine); the result is deterministic.
        let mut r = run(&model, &scene, v.config, true);
        for _ in 0..2 {
            let again = run(&model, &scene, v.config, true);
            r.compute_time = r.compute_time.min(again.compute_time);
        }
        let outcome = if r.success() {
            "reached"
        } else if r.collided {
            "collision"
        } else if r.stalled {
            "stalled"
        } else {
            "budget exhausted"
        };
        println!(
            "| {} | {} | {:.4} | {:.4} | {:.3} | {:.3} | {:.4} | {:.3} | {:?} | {} | {} | {:.2} |",
            v.name,
            outcome,
            r.final_joint_error,
            r.final_ee_error,
            r.path_length_joint,
            r.path_length_ee,
            r.min_clearance,
            r.peak_speed,
            r.reversals,
            r.steps,
            r.escapes,
            r.compute_time * 1e3
        );
        rows.push(
            serde_json::json!({"variant": v.name, "description": v.description, "outcome": outcome,
            "final_joint_error": r.final_joint_error, "final_ee_error": r.final_ee_error,
            "path_length_joint": r.path_length_joint, "path_length_ee": r.path_length_ee,
            "min_clearance": r.min_clearance, "peak_speed": r.peak_speed, "reversals": r.reversals,
            "steps": r.steps, "escapes": r.escapes, "compute_ms": r.compute_time * 1e3}),
        );
    }
    println!("\nThe paper's claims (Section VI): both APF and E-APF reach the goal (APF in 2.0426 s, E-APF in 2.1216 s after");
    println!("optimisation and tracking); APF shows sharp turns and oscillation near obstacles, E-APF a smoother path with a");
    println!("larger distance to the obstacles. Variants marked paper-gains use the paper's printed k_r = 10.");
    if let (Some(file), Some(p)) = (json_file, &json_path) {
        serde_json::to_writer_pretty(file, &rows)
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", p.display())));
        println!("\nwrote {}", p.display());
    }
}
