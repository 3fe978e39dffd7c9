//! The paper's scene end to end (plan → optimise → track) for E-APF and APF:
//! the tracked arm ends at the goal, never collides, stays within the limits.

use eapf_core::control::CtcGains;
use eapf_core::gen3::gen3;
use eapf_core::planner::PlannerConfig;
use eapf_sim::pipeline::{plan_and_optimise, track, ClosedLoopConfig};
use eapf_sim::scenes::paper_scene;
use eapf_trajopt::{Limits, Options};

fn check(planner: PlannerConfig<f64, 7>, gains: CtcGains<f64, 7>) {
    let model = gen3::<f64>();
    let scene = paper_scene();
    let limits = Limits::paper();
    let motion =
        plan_and_optimise(&model, &scene, planner, &limits, &Options::default()).expect("plans");
    assert!(motion.solution.min_clearance > 0.0);
    let cfg = ClosedLoopConfig::new(gains);
    let (samples, m) = track(&model, &scene, &motion, &cfg, &limits.velocity).expect("tracks");
    assert!(
        m.final_error < cfg.goal_tolerance,
        "final error {}",
        m.final_error
    );
    assert!(m.time_to_goal.is_finite() && m.time_to_goal <= m.duration + cfg.settle_time);
    assert!(m.min_clearance > 0.0, "clearance {}", m.min_clearance);
    assert!(m.within_limits);
    assert_eq!(
        m.saturated_ticks, 0,
        "the paper's motion needs no saturation"
    );
    assert!(m.peak_torque <= 39.0);
    assert!(m.tracking_max < 0.05, "tracking error {}", m.tracking_max);
    // The reference respects the paper's bounds exactly.
    assert!(motion.solution.velocity_bound.iter().all(|v| *v <= 10.0));
    assert!(motion
        .solution
        .acceleration_bound
        .iter()
        .all(|a| *a <= 50.0));
    assert!(samples.iter().all(|s| s.tau.iter().all(|t| t.is_finite())));
}

#[test]
fn eapf_closed_loop_reaches_the_goal_safely() {
    let model = gen3::<f64>();
    check(PlannerConfig::eapf(&model), CtcGains::paper_eapf());
}

#[test]
fn apf_closed_loop_reaches_the_goal_safely() {
    let model = gen3::<f64>();
    let mut apf = PlannerConfig::apf(&model);
    apf.goal_factor.enabled = true;
    check(apf, CtcGains::paper_apf());
}

/// `StepOrder::StepThenExchange` (a co-simulation master that steps every FMU,
/// then exchanges): τ at tick k is the computed torque of the reference at t_k
/// and the plant's state of tick k − 1 (tick 0: its own). Checked against the
/// tracker evaluated directly on the recorded states; the arm still reaches
/// the goal, and the one-tick delay moves q measurably.
#[test]
fn step_then_exchange_feeds_the_controller_the_previous_tick() {
    use eapf_core::control::ComputedTorque;
    use eapf_core::kinematics::ArmData;
    use eapf_core::tracking::TrajectoryTracker;
    use eapf_sim::pipeline::{track_in_order, StepOrder};
    use eapf_trajopt::MAX_CONTROL_POINTS;
    use nalgebra::SVector;

    let model = gen3::<f64>();
    let scene = paper_scene();
    let limits = Limits::paper();
    let motion = plan_and_optimise(
        &model,
        &scene,
        PlannerConfig::eapf(&model),
        &limits,
        &Options::default(),
    )
    .expect("plans");
    let cfg = ClosedLoopConfig::new(CtcGains::paper_eapf());
    let run = |order| {
        track_in_order(&model, &scene, &motion, &cfg, &limits.velocity, order).expect("tracks")
    };
    let (seq, _) = run(StepOrder::ReadThenStep);
    let (jac, m) = run(StepOrder::StepThenExchange);
    assert_eq!(seq.len(), jac.len());
    let tracker: TrajectoryTracker<f64, 7, MAX_CONTROL_POINTS> = TrajectoryTracker::new(
        motion.solution.trajectory.clone(),
        ComputedTorque::new(cfg.gains, cfg.saturate).expect("gains"),
    );
    let mut data = ArmData::new();
    for k in 0..jac.len() {
        let seen = &jac[k.saturating_sub(1)];
        let out = tracker
            .update(
                &model,
                &mut data,
                jac[k].t,
                &SVector::from(seen.q),
                &SVector::from(seen.qd),
            )
            .expect("finite");
        let tau: [f64; 7] = out.control.tau.into();
        assert_eq!(jac[k].tau, tau, "tick {k}");
    }
    assert_eq!(seq[0].tau, jac[0].tau, "the same first torque");
    let moved = seq
        .iter()
        .zip(&jac)
        .flat_map(|(a, b)| (0..7).map(move |i| (a.q[i] - b.q[i]).abs()))
        .fold(0.0, f64::max);
    assert!(moved > 1e-3 && moved < 0.05, "q moved by {moved} rad");
    assert!(
        m.final_error < cfg.goal_tolerance,
        "final error {}",
        m.final_error
    );
    assert!(m.min_clearance > 0.0);
}
