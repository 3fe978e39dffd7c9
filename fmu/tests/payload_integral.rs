//! The FMUs' payload and integral-action parameters: `Gen3ClosedLoop` with
//! a payload in the plant (`payload_mass`, `payload_inertia`) and friction,
//! and the controller's `integral_action` / `ki` / `integral_limit` and
//! `model_payload_*`, equals the native closed loop
//! (`eapf_pipeline::track`, the same configuration) tick for tick, and
//! shows the robustness result of docs/e-apf.md: without integral action the
//! unmodelled payload leaves a steady error, with it (or with the payload in
//! the controller's model) the arm arrives within 0.01 rad.

use eapf_core::control::{CtcGains, IntegralAction};
use eapf_core::gen3::gen3;
use eapf_core::planner::PlannerConfig;
use eapf_core::plant::PlantConfig;
use eapf_core::Payload;
use eapf_fmu::fmi::Instance;
use eapf_pipeline::{paper_scene, plan_and_optimise, track, ClosedLoopConfig};
use eapf_trajopt::{Limits, Options};
use nalgebra::{Matrix3, SVector, Vector3};

mod common;
use common::{instance, ByName};

/// The payload mass of the robustness rows (docs/e-apf.md, `closed_loop`):
/// 0.1 kg, there a point mass at the end effector.
const MASS: f64 = 0.1;
/// A rigid payload of that mass for the modelled-payload case: centre 5 cm
/// along the end effector's z, a small solid's inertia (kg·m², about its
/// centre; Ixx, Iyy, Izz, Ixy, Ixz, Iyz).
const COM: [f64; 3] = [0.0, 0.0, 0.05];
const INERTIA: [f64; 6] = [2e-4, 2e-4, 1e-4, 0.0, 0.0, 0.0];
/// Viscous friction of the robustness rows, N·m·s/rad.
const VISCOUS: f64 = 0.01;
/// Simulated time after the trajectory's end, s (the mismatch rows' 10 s).
const SETTLE: f64 = 10.0;

fn payload(rigid: bool) -> Payload<f64> {
    if !rigid {
        return Payload::point_mass(MASS, Vector3::zeros());
    }
    let i = INERTIA;
    Payload::new(
        MASS,
        Vector3::from(COM),
        Matrix3::new(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]),
    )
    .unwrap()
}

/// Runs the closed-loop FMU at 1 ms for `stop` s; returns the final q and
/// `goal_error`. The plant carries the point-mass payload, or with
/// `model_payload` the rigid one, which the controller's model then carries
/// too.
fn fmu_run(integral: bool, model_payload: bool, stop: f64) -> (Vec<f64>, f64) {
    let mut i: Instance = instance("Gen3ClosedLoop");
    i.set_reals("payload_mass", &[MASS]);
    if model_payload {
        i.set_reals("payload_com", &COM);
        i.set_reals("payload_inertia", &INERTIA);
    }
    i.set_reals("viscous_friction", &[VISCOUS; 7]);
    i.set_flag("integral_action", integral);
    // `IntegralAction::for_gains` of the default gains, bit for bit.
    let g = CtcGains::<f64, 7>::paper_eapf();
    i.set_reals("ki", &[g.kp[0] * g.kd[0] * 0.05]);
    i.set_reals("integral_limit", &[2.0]);
    if model_payload {
        i.set_reals("model_payload_mass", &[MASS]);
        i.set_reals("model_payload_com", &COM);
        i.set_reals("model_payload_inertia", &INERTIA);
    }
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let n = (stop / 1e-3).round() as usize;
    for k in 0..n {
        i.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    (i.reals("q"), i.reals("goal_error")[0])
}

/// The native closed loop with the same configuration: final q, final error,
/// and the run's length (T_f + settle), s.
fn native_run(integral: bool, model_payload: bool) -> (Vec<f64>, f64, f64) {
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
    .unwrap();
    let gains = CtcGains::paper_eapf();
    let mut cfg = ClosedLoopConfig::new(gains);
    cfg.settle_time = SETTLE;
    cfg.plant = PlantConfig {
        payload_mass: MASS,
        payload_com: payload(model_payload).com,
        payload_inertia: payload(model_payload).inertia,
        viscous_friction: SVector::repeat(VISCOUS),
        ..PlantConfig::default()
    };
    if integral {
        cfg.integral = IntegralAction::for_gains(&gains);
    }
    if model_payload {
        cfg.controller_payload = payload(true);
    }
    let (samples, m) = track(&model, &scene, &motion, &cfg, &limits.velocity).unwrap();
    let last = samples.last().unwrap();
    (last.q.to_vec(), m.final_error, last.t)
}

#[test]
fn payload_and_integral_parameters_match_the_native_loop_and_remove_the_steady_error() {
    let mut finals = Vec::new();
    for (integral, model_payload) in [(false, false), (true, false), (false, true)] {
        let (qn, en, stop) = native_run(integral, model_payload);
        let (qf, ef) = fmu_run(integral, model_payload, stop);
        let diff = qf
            .iter()
            .zip(&qn)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "integral {integral}, model payload {model_payload}: final error FMU {ef:.3e} rad, \
             native {en:.3e} rad, |q_FMU - q_native| {diff:.1e} rad after {stop:.3} s"
        );
        assert!(diff < 1e-9, "FMU vs native: {diff}");
        assert!((ef - en).abs() < 1e-9);
        finals.push(ef);
    }
    assert!(
        finals[0] > 0.05,
        "the unmodelled payload leaves a steady error: {}",
        finals[0]
    );
    assert!(
        finals[1] < 0.01,
        "integral action removes it: {}",
        finals[1]
    );
    assert!(
        finals[2] < 0.01,
        "a modelled payload removes it: {}",
        finals[2]
    );
}

#[test]
fn bad_payload_and_integral_parameters_are_refused_at_initialisation() {
    // Inertias inside the declared ranges that no rigid body has (principal
    // moments breaking the triangle inequality; not positive definite) are
    // refused with a reason, not run.
    let mut i = instance("Gen3Controller");
    i.set_reals("model_payload_mass", &[0.5]);
    i.set_reals("model_payload_inertia", &[5e-3, 1e-3, 1e-3, 0.0, 0.0, 0.0]);
    i.setup_experiment(None, 0.0, None).unwrap();
    let r = i
        .enter_initialization_mode()
        .and_then(|_| i.exit_initialization_mode());
    assert!(r.is_err(), "{r:?}");
    assert!(format!("{r:?}").contains("payload"), "{r:?}");

    let mut p = instance("Gen3Plant");
    p.set_reals("payload_mass", &[0.5]);
    p.set_reals("payload_inertia", &[1e-3, 1e-3, 1e-3, 5e-3, 0.0, 0.0]);
    p.setup_experiment(None, 0.0, None).unwrap();
    let r = p
        .enter_initialization_mode()
        .and_then(|_| p.exit_initialization_mode());
    assert!(r.is_err(), "{r:?}");
}
