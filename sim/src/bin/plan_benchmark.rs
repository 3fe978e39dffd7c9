//! Randomised planner benchmark. Two suites:
//! * `paper` (default): every variant on the paper's scene and on seeded
//!   random variations of it; a Markdown table per variant.
//! * `reach`: the scene families built around the arm's path
//!   ([`eapf_sim::families`]), a table per family and variant; `--export`
//!   writes the scenes and every run's path for the independent checker
//!   (`scripts/reach_check.py`) and the OMPL reference (`scripts/reach_ompl.py`).
//!
//! Usage: `plan_benchmark [--suite paper|reach] [--scenes 200] [--per-family 50]
//! [--seed 1] [--json out.json] [--export runs.json] [--only NAME]`
//! (`--help` describes them).

use eapf_core::gen3::gen3;
use eapf_sim::evaluate::{run, RunReport};
use eapf_sim::families::{reach_scenes, scene_json, Family, FamilyScene};
use eapf_sim::scenes::{paper_scene, random_scenes};
use eapf_sim::variants;

/// Randomised planner benchmark: every planner variant on the paper's scene
/// and on seeded random variations of it (obstacles moved, some of them moving).
/// Prints a Markdown table per variant.
#[derive(clap::Parser)]
struct Args {
    /// Random scenes besides the paper's.
    #[arg(
        long,
        value_name = "N",
        default_value_t = 200,
        allow_negative_numbers = true
    )]
    scenes: usize,
    /// Seed of the random scenes (the same seed gives the same scenes).
    #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
    seed: u64,
    /// Also write the figures as JSON to this file.
    #[arg(long, value_name = "PATH")]
    json: Option<std::path::PathBuf>,
    /// Run only the variants whose name contains NAME (suite reach: default
    /// the variants in `variants::REACH_DEFAULT`).
    #[arg(long, value_name = "NAME")]
    only: Option<String>,
    /// Which scenes: `paper` (the paper's scene and random variations of it)
    /// or `reach` (the scene families built around the arm's path).
    #[arg(long, default_value = "paper", value_parser = ["paper", "reach"])]
    suite: String,
    /// Suite reach: scenes per family.
    #[arg(long, value_name = "N", default_value_t = 50)]
    per_family: usize,
    /// Suite reach: write the scenes and every run (status, path, times) as
    /// JSON to this file, for scripts/reach_check.py and scripts/reach_ompl.py.
    #[arg(long, value_name = "PATH")]
    export: Option<std::path::PathBuf>,
    /// Suite reach: generate and export the scenes only (no planner runs).
    #[arg(long)]
    scenes_only: bool,
}

/// Prints `plan_benchmark: <message>` and exits with status 1.
fn fail(message: String) -> ! {
    eprintln!("plan_benchmark: {message}");
    std::process::exit(1)
}

fn percentile(v: &mut [f64], p: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    v[((v.len() - 1) as f64 * p).round() as usize]
}

fn main() {
    let Args {
        scenes: n,
        seed,
        json: json_path,
        only,
        suite,
        per_family,
        export,
        scenes_only,
    } = clap::Parser::parse();
    let model = gen3::<f64>();
    if suite == "reach" {
        return reach(&model, per_family, seed, only, export, scenes_only);
    }
    if let Some(o) = &only {
        if !variants::all(&model)
            .iter()
            .any(|v| v.name.contains(o.as_str()))
        {
            let names: Vec<_> = variants::all(&model).iter().map(|v| v.name).collect();
            fail(format!(
                "--only {o:?} matches no variant (variants: {})",
                names.join(", ")
            ));
        }
    }
    // Opened now so that a bad path fails before the run, not after it.
    let json_file = json_path.as_ref().map(|p| {
        std::fs::File::create(p)
            .unwrap_or_else(|e| fail(format!("cannot create {}: {e}", p.display())))
    });
    let mut scenes = vec![paper_scene()];
    scenes.extend(random_scenes(&model, n, seed, 0.10, 10));
    let moving = scenes.iter().filter(|s| s.has_moving_obstacle()).count();
    println!("# Planner benchmark: {} scenes (paper + {n} random, seed {seed}, {moving} with a moving obstacle)\n", scenes.len());
    println!("| variant | success | reached | collided | penetrated | stalled | refused | clearance p5 / p50 (m) | self-clearance p5 / p50 (m) | steps p50 | compute p50 / p95 (ms) |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut json = Vec::new();
    for v in variants::all(&model) {
        if let Some(o) = &only {
            if !v.name.contains(o.as_str()) {
                continue;
            }
        }
        let mut succ = 0;
        let mut reached = 0;
        let mut collided = 0;
        let mut stalled = 0;
        let mut penetrated = 0;
        let mut refused = 0;
        let mut self_clear = Vec::new();
        let mut clear = Vec::new();
        let mut steps = Vec::new();
        let mut times = Vec::new();
        let mut failures = Vec::new();
        for s in &scenes {
            let r = run(&model, s, v.config, true);
            succ += r.success() as usize;
            reached += r.reached as usize;
            collided += r.collided as usize;
            stalled += r.stalled as usize;
            penetrated += r.penetrated as usize;
            refused += r.refused as usize;
            self_clear.push(r.min_self_clearance);
            clear.push(r.min_clearance);
            steps.push(r.steps as f64);
            times.push(r.compute_time * 1e3);
            if !r.success() {
                failures.push(serde_json::json!({"scene": s.name, "reached": r.reached, "collided": r.collided,
                    "penetrated": r.penetrated, "refused": r.refused, "stalled": r.stalled,
                    "final_joint_error": r.final_joint_error, "min_clearance": r.min_clearance,
                    "min_self_clearance": r.min_self_clearance, "steps": r.steps}));
            }
        }
        let k = scenes.len() as f64;
        println!(
            "| {} | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.3} / {:.3} | {:.3} / {:.3} | {:.0} | {:.2} / {:.2} |",
            v.name,
            100.0 * succ as f64 / k,
            100.0 * reached as f64 / k,
            100.0 * collided as f64 / k,
            100.0 * penetrated as f64 / k,
            100.0 * stalled as f64 / k,
            100.0 * refused as f64 / k,
            percentile(&mut clear.clone(), 0.05),
            percentile(&mut clear.clone(), 0.5),
            percentile(&mut self_clear.clone(), 0.05),
            percentile(&mut self_clear.clone(), 0.5),
            percentile(&mut steps.clone(), 0.5),
            percentile(&mut times.clone(), 0.5),
            percentile(&mut times.clone(), 0.95)
        );
        json.push(serde_json::json!({"variant": v.name, "description": v.description, "scenes": scenes.len(),
            "success": succ, "reached": reached, "collided": collided, "stalled": stalled,
            "penetrated": penetrated, "refused": refused, "self_clearance": self_clear,
            "clearance": clear, "compute_ms": times, "failures": failures}));
    }
    if let (Some(file), Some(p)) = (json_file, &json_path) {
        serde_json::to_writer_pretty(file, &json)
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", p.display())));
        println!("\nwrote {}", p.display());
    }
}

/// Rounds to 1e-6 (rad, s) so that the export stays small.
fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// Largest joint motion between two exported configurations, rad.
pub const EXPORT_JOINT_STEP: f64 = 0.01;
/// Longest time between two exported configurations, s.
pub const EXPORT_TIME_STEP: f64 = 0.1;

/// The path thinned for the export: the first and last configurations and
/// every one that moved a joint by [`EXPORT_JOINT_STEP`] or came
/// [`EXPORT_TIME_STEP`] after the last kept one (a planner step moves a joint
/// by at most its speed limit × dt, 0.0139 rad for the Gen3 at 10 ms, so
/// moving parts of the path keep every step).
fn thinned(r: &RunReport) -> (Vec<f64>, Vec<Vec<f64>>) {
    let mut times = Vec::new();
    let mut path = Vec::new();
    let mut last: Option<(f64, &nalgebra::SVector<f64, 7>)> = None;
    for (i, (q, t)) in r.path.iter().zip(&r.times).enumerate() {
        let keep = match last {
            None => true,
            Some((tl, ql)) => {
                i + 1 == r.path.len()
                    || (q - ql).amax() >= EXPORT_JOINT_STEP
                    || t - tl >= EXPORT_TIME_STEP
            }
        };
        if keep {
            times.push(round6(*t));
            path.push(q.iter().map(|x| round6(*x)).collect());
            last = Some((*t, q));
        }
    }
    (times, path)
}

/// One run as JSON for the checker.
fn run_json(variant: &str, s: &FamilyScene, r: &RunReport) -> serde_json::Value {
    let (times, path) = thinned(r);
    let status = if r.refused {
        "refused"
    } else if r.reached {
        "reached"
    } else if r.collided {
        "collision"
    } else if r.stalled {
        "stalled"
    } else {
        "budget"
    };
    serde_json::json!({
        "variant": variant, "scene": s.scene.name, "family": s.family.name(), "status": status,
        "success": r.success(), "reached": r.reached, "collided": r.collided, "penetrated": r.penetrated,
        "stalled": r.stalled, "refused": r.refused, "within_limits": r.within_limits,
        "steps": r.steps, "escapes": r.escapes, "compute_ms": r.compute_time * 1e3,
        "min_clearance": r.min_clearance, "min_self_clearance": r.min_self_clearance,
        "final_joint_error": r.final_joint_error,
        "times": times, "path": path,
    })
}

/// The reach suite: every family × variant.
fn reach(
    model: &eapf_core::model::ArmModel<f64, 7>,
    per_family: usize,
    seed: u64,
    only: Option<String>,
    export: Option<std::path::PathBuf>,
    scenes_only: bool,
) {
    let all = variants::all(model);
    let chosen: Vec<_> = match &only {
        Some(o) => all.iter().filter(|v| v.name.contains(o.as_str())).collect(),
        None => all
            .iter()
            .filter(|v| variants::REACH_DEFAULT.contains(&v.name))
            .collect(),
    };
    if chosen.is_empty() {
        let names: Vec<_> = all.iter().map(|v| v.name).collect();
        fail(format!(
            "--only {only:?} matches no variant (variants: {})",
            names.join(", ")
        ));
    }
    let export_file = export.as_ref().map(|p| {
        std::fs::File::create(p)
            .unwrap_or_else(|e| fail(format!("cannot create {}: {e}", p.display())))
    });
    let t0 = std::time::Instant::now();
    let scenes = reach_scenes(model, per_family, seed);
    println!(
        "# Reach benchmark: {} scenes ({per_family} per family, seed {seed}; generated in {:.1} s)\n",
        scenes.len(),
        t0.elapsed().as_secs_f64()
    );
    for f in Family::ALL {
        let k = scenes.iter().filter(|s| s.family == f).count();
        if k < per_family {
            println!(
                "note: family {} has {k} scenes (generator gave up on the rest)",
                f.name()
            );
        }
    }
    println!("| family | variant | scenes | success | collided | stalled | refused | other | compute p50 / p95 (ms) |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|");
    let mut runs = Vec::new();
    for v in chosen.iter().filter(|_| !scenes_only) {
        for f in Family::ALL {
            let mut succ = 0;
            let mut collided = 0;
            let mut stalled = 0;
            let mut refused = 0;
            let mut other = 0;
            let mut times = Vec::new();
            let fam: Vec<_> = scenes.iter().filter(|s| s.family == f).collect();
            for s in &fam {
                let r = run(model, &s.scene, v.config, true);
                if r.success() {
                    succ += 1;
                } else if r.collided {
                    collided += 1;
                } else if r.stalled {
                    stalled += 1;
                } else if r.refused {
                    refused += 1;
                } else {
                    other += 1;
                }
                times.push(r.compute_time * 1e3);
                if export_file.is_some() {
                    runs.push(run_json(v.name, s, &r));
                }
            }
            let k = fam.len().max(1) as f64;
            println!(
                "| {} | {} | {} | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.1} / {:.1} |",
                f.name(),
                v.name,
                fam.len(),
                100.0 * succ as f64 / k,
                100.0 * collided as f64 / k,
                100.0 * stalled as f64 / k,
                100.0 * refused as f64 / k,
                100.0 * other as f64 / k,
                percentile(&mut times.clone(), 0.5),
                percentile(&mut times, 0.95)
            );
        }
    }
    if let (Some(file), Some(p)) = (export_file, &export) {
        let arm = eapf_core::collision::gen3_capsules::<f64>();
        let capsules: Vec<_> = arm
            .capsules()
            .iter()
            .map(|c| {
                serde_json::json!({"name": c.name(), "link": c.attachment().link(),
                    "a": c.a().as_slice(), "b": c.b().as_slice(), "radius": c.radius()})
            })
            .collect();
        let pairs: Vec<_> = arm
            .self_pairs()
            .pairs()
            .iter()
            .map(|p| [p.first, p.second])
            .collect();
        let limits: Vec<_> = model.limits().iter().map(|l| [l.lower, l.upper]).collect();
        let doc = serde_json::json!({
            "seed": seed, "per_family": per_family,
            "arm": {"capsules": capsules, "self_pairs": pairs, "limits": limits,
                "c_shift": eapf_core::collision::GEN3_C_SHIFT},
            "dt": chosen[0].config.dt,
            "variants": chosen.iter().map(|v| serde_json::json!({"name": v.name, "description": v.description})).collect::<Vec<_>>(),
            "scenes": scenes.iter().map(scene_json).collect::<Vec<_>>(),
            "runs": runs,
        });
        serde_json::to_writer(std::io::BufWriter::new(file), &doc)
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", p.display())));
        println!("\nwrote {}", p.display());
    }
}
