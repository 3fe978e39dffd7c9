//! The paper's scene end to end, E-APF and classic APF: plan, optimise (minimum
//! jerk + λ·T_f under the paper's ±10 rad/s, ±50 rad/s² limits), track with
//! computed torque on the simulated Gen3 (RK4, 1 ms), nominal and with model
//! mismatch, without (the paper's law) and with integral action. Prints the
//! metrics table beside the paper's times and writes the time series as CSV.
//!
//! Usage: `closed_loop [--out DIR] [--lambda 100] [--gen3-limits]
//! [--order read-then-step|step-then-exchange]` (`--help` describes them).

use eapf_core::control::{CtcGains, IntegralAction};
use eapf_core::gen3::gen3;
use eapf_core::planner::PlannerConfig;
use eapf_core::plant::PlantConfig;
use eapf_core::Payload;
use eapf_sim::pipeline::{
    plan_and_optimise, track_in_order, write_csv, ClosedLoopConfig, StepOrder,
};
use eapf_sim::scenes::paper_scene;
use eapf_trajopt::{Limits, Options};
use nalgebra::{SVector, Vector3};

/// The paper's scene end to end (E-APF and classic APF, nominal and with model
/// mismatch): plan, optimise, track with computed torque on the simulated Gen3.
/// Prints the metrics table; writes one CSV per run and metrics.json.
#[derive(clap::Parser)]
struct Args {
    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/closed_loop")]
    out: std::path::PathBuf,
    /// Weight λ of the final time in the optimiser's cost ∫‖q⃛‖² dt + λ·T_f
    /// (rad²/s⁶, > 0).
    #[arg(long, default_value_t = 100.0, value_parser = positive, allow_negative_numbers = true)]
    lambda: f64,
    /// Use the Gen3's own joint velocity and acceleration limits instead of the
    /// paper's ±10 rad/s, ±50 rad/s².
    #[arg(long)]
    gen3_limits: bool,
    /// When the controller sees the plant (eapf_sim::pipeline::StepOrder):
    /// `read-then-step` (τ from the state at t_k, the default) or
    /// `step-then-exchange` (τ from the state at t_{k-1}, as in co-simulation
    /// masters that step every FMU before exchanging: libcosim, Ecos).
    #[arg(long, value_enum, default_value_t = Order::ReadThenStep)]
    order: Order,
}

/// The command-line spelling of [`StepOrder`].
#[derive(Clone, Copy, clap::ValueEnum)]
enum Order {
    /// StepOrder::ReadThenStep.
    ReadThenStep,
    /// StepOrder::StepThenExchange.
    StepThenExchange,
}

/// One closed-loop run of the table.
struct Run {
    name: &'static str,
    planner_name: &'static str,
    cfg: PlannerConfig<f64, 7>,
    gains: CtcGains<f64, 7>,
    /// The paper's time for this planner, s.
    paper_time: f64,
    plant: PlantConfig<f64, 7>,
    integral: IntegralAction<f64, 7>,
    /// Payload the controller's model carries.
    known: Payload<f64>,
    /// Time simulated after T_f, s.
    settle: f64,
}

impl Run {
    /// A nominal run (exact plant, the paper's PD law, 1 s after T_f).
    fn new(
        name: &'static str,
        planner_name: &'static str,
        cfg: PlannerConfig<f64, 7>,
        gains: CtcGains<f64, 7>,
        paper_time: f64,
    ) -> Self {
        Self {
            name,
            planner_name,
            cfg,
            gains,
            paper_time,
            plant: PlantConfig::default(),
            integral: IntegralAction::off(),
            known: Payload::none(),
            settle: 1.0,
        }
    }
}

/// A finite number > 0.
fn positive(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        Ok(_) => Err("must be a finite number > 0".into()),
        Err(e) => Err(e.to_string()),
    }
}

/// Prints `closed_loop: <message>` and exits with status 1.
fn fail(message: String) -> ! {
    eprintln!("closed_loop: {message}");
    std::process::exit(1)
}

fn main() {
    let Args {
        out,
        lambda,
        gen3_limits,
        order,
    } = clap::Parser::parse();
    let order = match order {
        Order::ReadThenStep => StepOrder::ReadThenStep,
        Order::StepThenExchange => StepOrder::StepThenExchange,
    };
    std::fs::create_dir_all(&out)
        .unwrap_or_else(|e| fail(format!("cannot create {}: {e}", out.display())));
    let model = gen3::<f64>();
    let scene = paper_scene();
    let limits = if gen3_limits {
        Limits::gen3()
    } else {
        Limits::paper()
    };
    let options = Options {
        lambda,
        ..Options::default()
    };
    // The paper's APF cannot reach this goal without the goal-distance factor
    // (it stalls 0.10 rad short: see plan_paper_scene), so the APF run uses the
    // classic field plus that factor; the E-APF run is the project default.
    let mut apf = PlannerConfig::apf(&model);
    apf.goal_factor.enabled = true;
    // Model mismatch for the robustness rows: the controller keeps the nominal
    // Gen3 model while the plant carries a 0.1 kg payload at the end effector
    // and viscous friction 0.01 N·m·s/rad on every joint, simulated 10 s past
    // T_f so the steady state shows. The paper's computed torque has no
    // integral action: a constant disturbance d leaves e = M⁻¹d / K_p, large on
    // the light wrist joints. "+ integral" switches on the project's integral
    // action (IntegralAction::for_gains: K_i = K_p K_d / 20, |∫e| ≤ 2 rad·s);
    // "payload in the model" gives the controller's model the same payload
    // (ArmModel::with_payload) as well.
    let payload = Payload::point_mass(0.1, Vector3::zeros());
    let mismatch = PlantConfig {
        payload_mass: payload.mass,
        payload_com: payload.com,
        payload_inertia: payload.inertia,
        viscous_friction: SVector::repeat(0.01),
        ..PlantConfig::default()
    };
    let eapf = PlannerConfig::eapf(&model);
    let (g_apf, g_eapf) = (CtcGains::paper_apf(), CtcGains::paper_eapf());
    let (i_apf, i_eapf) = (
        IntegralAction::for_gains(&g_apf),
        IntegralAction::for_gains(&g_eapf),
    );
    let long = 10.0;
    let runs = [
        Run::new("apf", "classic APF + goal factor", apf, g_apf, 2.0426),
        Run::new("eapf", "E-APF (project default)", eapf, g_eapf, 2.1216),
        Run {
            plant: mismatch,
            settle: long,
            ..Run::new(
                "apf-mismatch",
                "as apf; plant +0.1 kg payload, viscous friction",
                apf,
                g_apf,
                2.0426,
            )
        },
        Run {
            plant: mismatch,
            settle: long,
            ..Run::new(
                "eapf-mismatch",
                "as eapf; plant +0.1 kg payload, viscous friction",
                eapf,
                g_eapf,
                2.1216,
            )
        },
        Run {
            plant: mismatch,
            settle: long,
            integral: i_apf,
            ..Run::new(
                "apf-mismatch-integral",
                "as apf-mismatch + integral action",
                apf,
                g_apf,
                2.0426,
            )
        },
        Run {
            plant: mismatch,
            settle: long,
            integral: i_eapf,
            ..Run::new(
                "eapf-mismatch-integral",
                "as eapf-mismatch + integral action",
                eapf,
                g_eapf,
                2.1216,
            )
        },
        Run {
            plant: mismatch,
            settle: long,
            known: payload,
            ..Run::new(
                "apf-mismatch-known",
                "as apf-mismatch, payload in the controller's model",
                apf,
                g_apf,
                2.0426,
            )
        },
        Run {
            plant: mismatch,
            settle: long,
            known: payload,
            ..Run::new(
                "eapf-mismatch-known",
                "as eapf-mismatch, payload in the controller's model",
                eapf,
                g_eapf,
                2.1216,
            )
        },
    ];
    let mut table = Vec::new();
    println!(
        "# Closed loop on the paper's scene (λ = {lambda}, limits: {})\n",
        if gen3_limits {
            "real Gen3"
        } else {
            "paper ±10 rad/s, ±50 rad/s²"
        }
    );
    println!("| run | planner | T_f (s) | time to goal (s) | paper (s) | tracking RMS / max (rad) | jerk ∫ (rad²/s⁵) | peak q̇ (rad/s) | peak q̈_d (rad/s²) | peak τ (N·m) | min clearance (m) | saturated ticks | final err (rad / m) | λ for the paper's time |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for Run {
        name,
        planner_name,
        cfg,
        gains,
        paper_time,
        plant,
        integral,
        known,
        settle,
    } in runs
    {
        let motion = match plan_and_optimise(&model, &scene, cfg, &limits, &options) {
            Ok(m) => m,
            Err(e) => {
                println!("| {name} | {planner_name} | failed: {e} |");
                continue;
            }
        };
        let lc = ClosedLoopConfig {
            plant,
            integral,
            controller_payload: known,
            settle_time: settle,
            ..ClosedLoopConfig::new(gains)
        };
        let (samples, m) =
            match track_in_order(&model, &scene, &motion, &lc, &limits.velocity, order) {
                Ok(x) => x,
                Err(e) => {
                    println!("| {name} | {planner_name} | tracking failed: {e} |");
                    continue;
                }
            };
        let csv = out.join(format!("{name}.csv"));
        write_csv(&csv, &samples)
            .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", csv.display())));
        // With no bound active the optimum is T* = (5C/λ)^(1/6), C = jerk·T⁵: the λ
        // that gives the paper's T is 5C/T⁶.
        let c = m.jerk_integral * m.duration.powi(5);
        let paper_time: f64 = paper_time;
        let lambda_paper = 5.0 * c / paper_time.powi(6);
        println!(
            "| {name} | {planner_name} | {:.4} | {:.4} | {paper_time} | {:.2e} / {:.2e} | {:.2} | {:.3} | {:.3} | {:.2} | {:.4} | {} | {:.1e} / {:.1e} | {:.1} |",
            m.duration, m.time_to_goal, m.tracking_rms, m.tracking_max, m.jerk_integral, m.peak_speed,
            m.peak_acceleration, m.peak_torque, m.min_clearance, m.saturated_ticks, m.final_error, m.final_ee_error, lambda_paper
        );
        table.push(serde_json::json!({"run": name, "planner": planner_name, "lambda": lambda, "duration": m.duration,
            "time_to_goal": m.time_to_goal, "paper_time": paper_time, "tracking_rms": m.tracking_rms,
            "tracking_max": m.tracking_max, "jerk_integral": m.jerk_integral, "peak_speed": m.peak_speed,
            "peak_acceleration": m.peak_acceleration, "peak_torque": m.peak_torque, "min_clearance": m.min_clearance,
            "saturated_ticks": m.saturated_ticks, "final_error": m.final_error, "final_ee_error": m.final_ee_error, "integral_action": integral.enabled, "controller_payload_mass": known.mass, "settle_time": settle,
            "within_limits": m.within_limits, "lambda_for_paper_time": lambda_paper,
            "planner_steps": motion.planner_steps, "planning_ms": motion.planning_time * 1e3,
            "optimisation_ms": motion.optimisation_time * 1e3, "waypoints": motion.path.len()}));
    }
    println!("\nλ = {lambda}: the optimiser's default; with the paper's limits no bound is active, so T_f = (5C/λ)^(1/6).");
    println!("\"time to goal\" is when ‖q − q_g‖∞ < 0.01 rad for good; the paper does not say which of the two its times are.");
    let metrics = out.join("metrics.json");
    let text = serde_json::to_string_pretty(&table).expect("JSON of numbers and strings");
    std::fs::write(&metrics, text)
        .unwrap_or_else(|e| fail(format!("cannot write {}: {e}", metrics.display())));
    println!("\nwrote {}", out.display());
}
