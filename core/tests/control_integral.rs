//! The optional integral action of computed torque: it removes the steady
//! error a model mismatch leaves under the paper's PD law, its anti-windup
//! bounds the integral, it is exactly the PD law when off, and bad settings or
//! inputs are refused with the state unchanged.

use eapf_core::control::{ComputedTorque, CtcGains, CtcState, IntegralAction, JointReference};
use eapf_core::gen3::gen3;
use eapf_core::plant::{Plant, PlantConfig};
use eapf_core::scene::paper_goal;
use eapf_core::*;
use nalgebra::SVector;

/// The Gen3 as the plant sees it: links 2–4 (the heavy shoulder and elbow
/// links) 10 % heavier than the controller's model says.
fn heavier_gen3() -> ArmModel<f64, 7> {
    let g = gen3::<f64>();
    let mut links = *g.links();
    for l in &mut links[1..4] {
        l.mass *= 1.1;
        l.inertia_com *= 1.1;
    }
    ArmModel::new(
        *g.dh(),
        links,
        *g.limits(),
        *g.base(),
        *g.tool(),
        *g.gravity(),
    )
    .unwrap()
}

/// Holds the paper's goal on a plant whose links are heavier than the
/// controller's model and which has viscous friction the model lacks, for
/// `seconds` at a 1 ms control period, starting 0.05 rad off on every joint;
/// returns the final `‖e‖∞` (rad) and the largest `|z|` seen (rad·s).
fn hold_with_mismatch(ctc: &ComputedTorque<f64, 7>, seconds: f64) -> (f64, f64) {
    let model = gen3::<f64>();
    let r = JointReference::hold(paper_goal::<f64>());
    let cfg = PlantConfig {
        viscous_friction: SVector::repeat(0.01),
        ..Default::default()
    };
    let q0 = r.q - SVector::repeat(0.05);
    let mut plant = Plant::new(&heavier_gen3(), q0, SVector::zeros(), cfg).unwrap();
    let mut data = ArmData::new();
    let mut state = CtcState::new();
    let mut z_max: f64 = 0.0;
    let dt = 1e-3;
    for _ in 0..(seconds / dt) as usize {
        let (q, qd) = (*plant.q(), *plant.qd());
        let out = ctc
            .step_with_state(&model, &mut data, &mut state, &q, &qd, &r, dt)
            .unwrap();
        z_max = z_max.max(state.integral().amax());
        plant.step(&out.tau, dt).unwrap();
    }
    ((r.q - plant.q()).amax(), z_max)
}

#[test]
fn integral_action_removes_the_steady_error_of_a_model_mismatch() {
    let gains = CtcGains::<f64, 7>::paper_eapf();
    let pd = ComputedTorque::new(gains, true).unwrap();
    let pid = pd.with_integral(IntegralAction::for_gains(&gains)).unwrap();
    // The PD law settles at e = M⁻¹ ΔG / K_p away from the reference (this
    // is what makes the test able to fail).
    let (e_pd, z_pd) = hold_with_mismatch(&pd, 4.0);
    assert!(e_pd > 5e-3, "PD steady error {e_pd}");
    assert_eq!(z_pd, 0.0, "no integral while off");
    let (e_pid, z_pid) = hold_with_mismatch(&pid, 8.0);
    eprintln!("final error: PD {e_pd:.2e} rad, with integral action {e_pid:.2e} rad");
    assert!(e_pid < e_pd / 50.0, "PID final error {e_pid} (PD {e_pd})");
    // The integral settles inside the bound.
    assert!(z_pid > 0.0 && z_pid < 2.0, "{z_pid}");
}

#[test]
fn integral_action_off_is_exactly_the_pd_law() {
    let model = gen3::<f64>();
    let mut data = ArmData::new();
    let ctc = ComputedTorque::new(CtcGains::paper_apf(), true).unwrap();
    let r = JointReference {
        q: paper_goal::<f64>(),
        qd: SVector::repeat(0.1),
        qdd: SVector::repeat(-0.2),
    };
    let q = r.q + SVector::repeat(0.03);
    let qd = SVector::repeat(0.05);
    let mut state = CtcState::new();
    state.set_integral(SVector::<f64, 7>::repeat(0.2)).unwrap();
    let a = ctc.step(&model, &mut data, &q, &qd, &r).unwrap();
    let b = ctc
        .step_with_state(&model, &mut data, &mut state, &q, &qd, &r, 1e-3)
        .unwrap();
    assert_eq!(a, b);
    assert_eq!(
        *state.integral(),
        SVector::<f64, 7>::repeat(0.2),
        "untouched"
    );
    // Enabled, the integral term is K_i z in the commanded acceleration: the
    // torque difference is M(q) K_i z.
    let ia = IntegralAction::uniform(40.0, 1.0);
    let pid = ctc.with_integral(ia).unwrap();
    let c = pid
        .step_with_state(&model, &mut data, &mut state, &q, &qd, &r, 1e-3)
        .unwrap();
    let m = mass_matrix(&model, &mut data, &q).unwrap();
    let expected = m * SVector::repeat(40.0 * 0.2);
    assert!((c.tau_unsaturated - a.tau_unsaturated - expected).amax() < 1e-10);
    // Then z advanced by e·dt.
    let e = r.q - q;
    assert!((state.integral() - (SVector::<f64, 7>::repeat(0.2) + e * 1e-3)).amax() < 1e-15);
}

#[test]
fn anti_windup_clamps_the_integral_and_holds_it_while_saturated() {
    let model = gen3::<f64>();
    let mut data = ArmData::new();
    let q = paper_goal::<f64>();
    let qd = SVector::zeros();
    // A constant error of 0.1 rad on every joint for 10 s would integrate to
    // 1 rad·s; the bound of 0.3 rad·s holds it (saturation off here).
    let r = JointReference::hold(q + SVector::repeat(0.1));
    let ctc = ComputedTorque::new(CtcGains::uniform(1.0, 1.0), false)
        .unwrap()
        .with_integral(IntegralAction::uniform(0.5, 0.3))
        .unwrap();
    let mut state = CtcState::new();
    for _ in 0..1000 {
        ctc.step_with_state(&model, &mut data, &mut state, &q, &qd, &r, 0.01)
            .unwrap();
        assert!(state.integral().amax() <= 0.3);
    }
    assert_eq!(*state.integral(), SVector::<f64, 7>::repeat(0.3));
    // A restored integral beyond the bound is clamped before use: the torque
    // equals that of the bound itself.
    let mut over = CtcState::new();
    over.set_integral(SVector::repeat(5.0)).unwrap();
    let mut at = CtcState::new();
    at.set_integral(SVector::repeat(0.3)).unwrap();
    let a = ctc
        .step_with_state(&model, &mut data, &mut over, &q, &qd, &r, 0.01)
        .unwrap();
    let b = ctc
        .step_with_state(&model, &mut data, &mut at, &q, &qd, &r, 0.01)
        .unwrap();
    assert_eq!(a, b);

    // Saturated in the direction of the error: the base joint asks for
    // M₀₀·K_p·e ≫ 39 N·m, so its integral is not advanced; the unsaturated
    // joints (zero error) keep z = 0 too. Without saturation it would grow.
    let r = JointReference::hold(q + SVector::from([0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    let sat = ComputedTorque::new(CtcGains::uniform(1000.0, 10.0), true)
        .unwrap()
        .with_integral(IntegralAction::uniform(10.0, 1.0))
        .unwrap();
    let mut state = CtcState::new();
    for _ in 0..100 {
        let out = sat
            .step_with_state(&model, &mut data, &mut state, &q, &qd, &r, 1e-3)
            .unwrap();
        assert!(out.saturated & 1 == 1, "base joint saturated");
        assert!(out.tau_unsaturated[0] > 39.0);
    }
    assert_eq!(state.integral()[0], 0.0, "held while saturated");
    let unsat = ComputedTorque {
        saturate: false,
        ..sat
    };
    let mut state = CtcState::new();
    for _ in 0..100 {
        unsat
            .step_with_state(&model, &mut data, &mut state, &q, &qd, &r, 1e-3)
            .unwrap();
    }
    assert!(
        (state.integral()[0] - 0.05).abs() < 1e-12,
        "{}",
        state.integral()[0]
    );
}

#[test]
fn bad_integral_settings_and_inputs_are_refused() {
    let model = gen3::<f64>();
    let mut data = ArmData::new();
    let ctc = ComputedTorque::new(CtcGains::paper_eapf(), true).unwrap();
    for (ki, limit) in [(-1.0, 1.0), (1.0, 0.0), (1.0, -1.0)] {
        assert!(matches!(
            ctc.with_integral(IntegralAction::uniform(ki, limit)),
            Err(Error::OutOfRange(_))
        ));
    }
    for (ki, limit) in [(f64::NAN, 1.0), (1.0, f64::INFINITY)] {
        assert!(matches!(
            ctc.with_integral(IntegralAction::uniform(ki, limit)),
            Err(Error::NonFinite(_))
        ));
    }
    let pid = ctc
        .with_integral(IntegralAction::for_gains(&ctc.gains))
        .unwrap();
    let q = paper_goal::<f64>();
    let r = JointReference::hold(q + SVector::repeat(0.01));
    // The stateless step refuses to run the integral law.
    assert!(matches!(
        pid.step(&model, &mut data, &q, &SVector::zeros(), &r),
        Err(Error::InvalidState(_))
    ));
    let mut state = CtcState::new();
    state.set_integral(SVector::repeat(0.1)).unwrap();
    let before = state;
    for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(pid
            .step_with_state(&model, &mut data, &mut state, &q, &SVector::zeros(), &r, dt)
            .is_err());
    }
    let nan_q = SVector::repeat(f64::NAN);
    assert!(matches!(
        pid.step_with_state(
            &model,
            &mut data,
            &mut state,
            &nan_q,
            &SVector::zeros(),
            &r,
            1e-3
        ),
        Err(Error::NonFinite(_))
    ));
    let nan_r = JointReference::hold(nan_q);
    assert!(pid
        .step_with_state(
            &model,
            &mut data,
            &mut state,
            &q,
            &SVector::zeros(),
            &nan_r,
            1e-3
        )
        .is_err());
    assert_eq!(state, before, "state unchanged on error");
    assert!(matches!(
        state.set_integral(SVector::repeat(f64::NAN)),
        Err(Error::NonFinite(_))
    ));
    assert_eq!(state, before);
}
