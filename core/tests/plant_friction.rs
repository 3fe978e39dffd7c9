//! The plant at its declared extremes (friction, payload, initial speed,
//! internal step): the default integrator against a fine-step reference and
//! physics identities, and the refusal of what the fixed-step RK4 cannot do.
//! The independent check with Pinocchio's ABA and scipy's Radau, for every
//! joint, is tests/test_plant_friction.py.
//!
//! Tolerances: the default local tolerance is 1e-6 per substep; measured
//! global errors after 0.2 s are below 2e-6 rad in every case here, so the
//! tests accept 1e-5 rad (and 1e-4 rad/s).

// Each case edits a few fields of the default plant in turn, which reads as the
// case's own list of changes.
#![allow(clippy::field_reassign_with_default)]

use eapf_core::dynamics::{forward_dynamics, gravity_torque, kinetic_energy, potential_energy};
use eapf_core::gen3::gen3;
use eapf_core::integrate::rk4_step;
use eapf_core::mass_matrix;
use eapf_core::plant::{
    friction_damping, friction_torque, rk4_friction_limit, Integrator, Plant, PlantConfig,
};
use eapf_core::{ArmData, Error};
use nalgebra::SVector;

type V = SVector<f64, 7>;

/// Simulated time of the comparisons, s.
const T_END: f64 = 0.05;

fn q0() -> V {
    V::from([0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2])
}
fn qd0() -> V {
    V::from([0.2, -0.1, 0.3, 0.0, 0.4, -0.2, 0.5])
}

/// Runs `t_end` s in communication steps of `dt` under the torque that holds
/// the arm at `q0` against gravity (the arm drifts from there with `qd0`).
fn run(
    cfg: PlantConfig<f64, 7>,
    q0: V,
    qd0: V,
    t_end: f64,
    dt: f64,
) -> Result<Plant<f64, 7>, Error> {
    let model = gen3::<f64>();
    let mut p = Plant::new(&model, q0, qd0, cfg)?;
    let tau = gravity_torque(p.model(), &mut ArmData::new(), &q0)?;
    for _ in 0..(t_end / dt).round() as usize {
        p.step(&tau, dt)?;
    }
    Ok(p)
}

/// The reference: a 4× finer initial substep and a 1000× tighter tolerance
/// (measured errors of the default are 10–1000× above this reference's).
fn fine(cfg: PlantConfig<f64, 7>) -> PlantConfig<f64, 7> {
    PlantConfig {
        max_step: 2.5e-4,
        tolerance: 1e-9,
        ..cfg
    }
}

/// Relative and absolute, like the tolerance: 1e-5 (1 + |q|) rad and
/// 1e-5 (1 + |q̇|) rad/s, with |x| the largest component of the reference.
fn assert_close(a: &Plant<f64, 7>, b: &Plant<f64, 7>, what: &str) {
    let eq = (a.q() - b.q()).amax() / (1.0 + b.q().amax());
    let ev = (a.qd() - b.qd()).amax() / (1.0 + b.qd().amax());
    assert!(
        eq < 1e-5 && ev < 1e-5,
        "{what}: relative |dq| = {eq:e}, |dqd| = {ev:e}; qd = {}",
        b.qd().amax()
    );
}

/// Smallest effective inertia `1 / (M⁻¹)ᵢᵢ` of joint `i` at `q` (kg·m²).
fn effective_inertia(q: &V, i: usize) -> f64 {
    let m = mass_matrix(&gen3::<f64>(), &mut ArmData::new(), q).unwrap();
    1.0 / m.try_inverse().unwrap()[(i, i)]
}

#[test]
fn default_integrator_matches_a_fine_reference_at_the_declared_friction_maxima() {
    // The light wrist joint 7 (effective inertia ~0.005 kg·m²) is the stiffest
    // case; every joint at every extreme is checked against Pinocchio in
    // tests/test_plant_friction.py (release build: these debug-build tests
    // stay short).
    let free = run(PlantConfig::default(), q0(), qd0(), T_END, 0.01).unwrap();
    for j in [4, 6] {
        for (b, c, vs) in [(100.0, 0.0, 0.01), (0.0, 50.0, 1e-6), (0.0, 50.0, 10.0)] {
            if j == 4 && c > 0.0 {
                continue;
            }
            let mut cfg = PlantConfig::<f64, 7>::default();
            cfg.viscous_friction[j] = b;
            cfg.coulomb_friction[j] = c;
            cfg.coulomb_velocity = vs;
            let got = run(cfg, q0(), qd0(), T_END, 0.01).unwrap();
            let want = run(fine(cfg), q0(), qd0(), T_END, 0.01).unwrap();
            assert_close(
                &got,
                &want,
                &format!("joint {} b {b} f_c {c} v_s {vs}", j + 1),
            );
            // The friction acted: the joint moved differently than without it.
            assert!((got.q()[j] - free.q()[j]).abs() > 1e-3);
        }
    }
}

#[test]
fn default_integrator_matches_a_fine_reference_at_the_other_declared_extremes() {
    let cases: [(&str, PlantConfig<f64, 7>, V, V); 5] = [
        (
            "payload 20 kg at (1, -1, 1) m",
            PlantConfig {
                payload_mass: 20.0,
                payload_com: [1.0, -1.0, 1.0].into(),
                ..PlantConfig::default()
            },
            q0(),
            qd0(),
        ),
        (
            "qd0 = +10 rad/s on every joint",
            PlantConfig::default(),
            q0(),
            V::repeat(10.0),
        ),
        (
            "qd0 = -10 rad/s with all friction maximal",
            PlantConfig {
                viscous_friction: V::repeat(100.0),
                coulomb_friction: V::repeat(50.0),
                ..PlantConfig::default()
            },
            q0(),
            V::repeat(-10.0),
        ),
        (
            "max_step 0.1 s",
            PlantConfig {
                max_step: 0.1,
                ..PlantConfig::default()
            },
            q0(),
            qd0(),
        ),
        (
            "tolerance 1e-12",
            PlantConfig {
                tolerance: 1e-12,
                ..PlantConfig::default()
            },
            q0(),
            qd0(),
        ),
    ];
    for (what, cfg, q, qd) in cases {
        let got = run(cfg, q, qd, T_END, 0.01).unwrap();
        let want = run(fine(cfg), q, qd, T_END, 0.01).unwrap();
        assert_close(&got, &want, what);
    }
    // The finest declared internal step (1 µs) runs too (2000 substeps here).
    let cfg = PlantConfig {
        max_step: 1e-6,
        ..PlantConfig::default()
    };
    let got = run(cfg, q0(), qd0(), 2e-3, 2e-3).unwrap();
    let want = run(PlantConfig::default(), q0(), qd0(), 2e-3, 2e-3).unwrap();
    assert_close(&got, &want, "max_step 1e-6 s");
}

#[test]
fn energy_lost_equals_the_work_of_friction() {
    // Zero torque: d/dt (T + V) = τ_f · q̇ (the friction's power, ≤ 0). Both
    // energies come from their own recursions (dynamics.rs), independent of
    // the forward dynamics the plant integrates; the work is Simpson's
    // integral over 0.25 ms samples (smooth friction: quadrature error ~1e-7
    // of the energy lost).
    let mut cfg = PlantConfig::<f64, 7>::default();
    cfg.viscous_friction = V::from([5.0, 5.0, 2.0, 2.0, 0.5, 0.5, 0.5]);
    cfg.coulomb_friction = V::repeat(0.3);
    cfg.coulomb_velocity = 0.5;
    let model = gen3::<f64>();
    let mut data = ArmData::new();
    let mut p = Plant::new(&model, q0(), qd0() * 4.0, cfg).unwrap();
    let energy = |p: &Plant<f64, 7>, d: &mut ArmData<f64, 7>| {
        kinetic_energy(p.model(), d, p.q(), p.qd()).unwrap()
            + potential_energy(p.model(), d, p.q()).unwrap()
    };
    let power = |p: &Plant<f64, 7>| friction_torque(p.config(), p.qd()).dot(p.qd());
    let e0 = energy(&p, &mut data);
    let (mut work, mut prev) = (0.0, power(&p));
    let dt = 2.5e-4;
    for _ in 0..200 {
        // Simpson's rule over two steps.
        p.step(&V::zeros(), dt).unwrap();
        let mid = power(&p);
        p.step(&V::zeros(), dt).unwrap();
        let now = power(&p);
        work += (prev + 4.0 * mid + now) * dt / 3.0;
        prev = now;
    }
    let lost = e0 - energy(&p, &mut data);
    assert!(
        lost > 0.5,
        "friction must dissipate a real amount: {lost} J"
    );
    assert!(
        (lost + work).abs() < 1e-5 * lost.max(1.0),
        "lost {lost} J, friction work {work} J"
    );
}

#[test]
fn rk4_refuses_friction_beyond_its_stability_bound() {
    // Joint 5 at q0: its effective inertia sets RK4's bound b < 2 I / h.
    let i5 = effective_inertia(&q0(), 4);
    let limit = rk4_friction_limit(i5, 1e-3);
    assert!(
        limit < 100.0,
        "the declared maximum b = 100 is beyond RK4 at 1 ms ({limit})"
    );
    let rk4 = |b: f64| {
        let mut cfg = PlantConfig::<f64, 7> {
            integrator: Integrator::FixedRk4,
            ..Default::default()
        };
        cfg.viscous_friction[4] = b;
        cfg
    };
    assert!(matches!(
        Plant::new(&gen3::<f64>(), q0(), qd0(), rk4(100.0)),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        Plant::new(&gen3::<f64>(), q0(), qd0(), rk4(1.2 * limit)),
        Err(Error::OutOfRange(_))
    ));
    // Below the bound RK4 is accepted and accurate.
    let got = run(rk4(0.5 * limit), q0(), qd0(), T_END, 0.01).unwrap();
    let want = run(
        fine(PlantConfig {
            integrator: Integrator::Adaptive,
            ..rk4(0.5 * limit)
        }),
        q0(),
        qd0(),
        T_END,
        0.01,
    )
    .unwrap();
    assert_close(&got, &want, "RK4 at half its bound");
    // Why the refusal: the raw RK4 step on the same dynamics at the declared
    // maximum diverges within milliseconds (issue 10: "fails within 2-4 ms").
    let model = gen3::<f64>();
    let mut d = ArmData::new();
    let cfg = rk4(100.0);
    let tau = gravity_torque(&model, &mut d, &q0()).unwrap();
    let (mut q, mut v) = (q0(), qd0());
    let mut diverged = false;
    for _ in 0..20 {
        match rk4_step(&q, &v, 1e-3, |q, v| {
            forward_dynamics(&model, &mut d, q, v, &(tau + friction_torque(&cfg, v)))
        }) {
            Ok((a, b)) if b.amax() < 1e3 => (q, v) = (a, b),
            _ => {
                diverged = true;
                break;
            }
        }
    }
    assert!(diverged, "explicit RK4 at b = 100, h = 1 ms should blow up");
}

#[test]
fn the_result_depends_on_max_step_only_within_the_tolerance() {
    let mut cfg = PlantConfig::<f64, 7>::default();
    cfg.coulomb_friction[6] = 50.0;
    cfg.viscous_friction[4] = 100.0;
    let a = run(cfg, q0(), qd0(), T_END, 0.01).unwrap();
    let b = run(
        PlantConfig {
            max_step: 2.5e-4,
            ..cfg
        },
        q0(),
        qd0(),
        T_END,
        0.01,
    )
    .unwrap();
    let c = run(
        PlantConfig {
            max_step: 1e-2,
            ..cfg
        },
        q0(),
        qd0(),
        T_END,
        0.01,
    )
    .unwrap();
    assert_close(&a, &b, "max_step 1 ms vs 0.25 ms");
    assert_close(&a, &c, "max_step 1 ms vs 10 ms");
}

#[test]
fn acceleration_is_the_right_hand_side_the_steps_integrate() {
    // Model exchange hands Plant::acceleration to the importer's solver; it
    // must be the derivative of the co-simulation's velocity. Richardson
    // difference of two tiny steps: O(h²) = 1e-10 relative.
    let mut cfg = PlantConfig::<f64, 7>::default();
    // Friction mild enough that q̇ is smooth on the 10 µs scale of the
    // difference (the stiff cases are the other tests' business).
    cfg.viscous_friction = V::repeat(0.05);
    cfg.coulomb_friction = V::repeat(0.05);
    cfg.coulomb_velocity = 1.0;
    cfg.payload_mass = 1.5;
    let tau = V::from([1.0, -2.0, 0.5, 3.0, -0.2, 0.1, 0.05]);
    let mut p = Plant::new(&gen3::<f64>(), q0(), qd0(), cfg).unwrap();
    let a = p.acceleration(&q0(), &qd0(), &tau).unwrap();
    let h = 1e-5;
    let v_after = |dt: f64| {
        let mut p = Plant::new(&gen3::<f64>(), q0(), qd0(), cfg).unwrap();
        p.step(&tau, dt).unwrap();
        *p.qd()
    };
    let fd = (v_after(h) - qd0()) * (2.0 / h) - (v_after(2.0 * h) - qd0()) / (2.0 * h);
    assert!(
        (fd - a).amax() < 1e-5 * a.amax(),
        "{:?} vs {:?}",
        fd.as_slice(),
        a.as_slice()
    );
    assert!(a.amax() > 1.0);
    // The state is untouched and bad input refused.
    assert_eq!(p.q(), &q0());
    assert!(p.acceleration(&q0(), &V::repeat(f64::NAN), &tau).is_err());
}

#[test]
fn friction_damping_is_the_derivative_of_the_friction_torque() {
    for vs in [1e-6, 0.01, 10.0] {
        let cfg = PlantConfig::<f64, 7> {
            viscous_friction: V::from([0.0, 1.0, 100.0, 0.0, 3.0, 0.0, 7.0]),
            coulomb_friction: V::from([50.0, 0.0, 2.0, 1.0, 0.0, 0.3, 9.0]),
            coulomb_velocity: vs,
            ..Default::default()
        };
        for scale in [0.0, 0.3, 1.0, 4.0, 1e3] {
            let v = V::from([0.5, -1.0, 0.2, -0.7, 1.3, 0.05, -0.01]) * (scale * vs);
            let d = friction_damping(&cfg, &v);
            for i in 0..7 {
                let e = vs * 1e-5;
                let mut up = v;
                let mut dn = v;
                up[i] += e;
                dn[i] -= e;
                let (tu, td) = (friction_torque(&cfg, &up)[i], friction_torque(&cfg, &dn)[i]);
                let fd = -(tu - td) / (2.0 * e);
                // Truncation (e/v_s)² = 1e-10 relative, plus the rounding of the difference.
                let rounding = 1e-15 * (tu.abs() + td.abs() + 1.0) / e;
                assert!(
                    (fd - d[i]).abs() <= 1e-6 * d[i].abs() + rounding,
                    "v_s {vs} joint {i}: {fd} vs {}",
                    d[i]
                );
            }
        }
    }
}

#[test]
fn single_precision_plant_with_friction_follows_double() {
    let mut c64 = PlantConfig::<f64, 7>::default();
    c64.viscous_friction[4] = 100.0;
    c64.coulomb_friction[6] = 50.0;
    let mut c32 = PlantConfig::<f32, 7>::default();
    c32.viscous_friction[4] = 100.0;
    c32.coulomb_friction[6] = 50.0;
    assert!(c32.tolerance > 1e-4 && c32.tolerance < 1e-3);
    let mut p32 = Plant::new(&gen3::<f32>(), q0().cast(), qd0().cast(), c32).unwrap();
    let mut p64 = Plant::new(&gen3::<f64>(), q0(), qd0(), c64).unwrap();
    for _ in 0..5 {
        p32.step(&SVector::zeros(), 1e-2).unwrap();
        p64.step(&V::zeros(), 1e-2).unwrap();
    }
    let d = (p32.q().cast::<f64>() - p64.q()).amax();
    assert!(d < 1e-3, "f32 vs f64 after 0.05 s: {d}");
}

#[test]
fn bad_settings_are_refused() {
    let new = |cfg: PlantConfig<f64, 7>| Plant::new(&gen3::<f64>(), q0(), qd0(), cfg);
    for tol in [0.0, -1.0, f64::NAN, 0.02, 1e-15] {
        assert!(
            matches!(
                new(PlantConfig {
                    tolerance: tol,
                    ..Default::default()
                }),
                Err(Error::OutOfRange(_))
            ),
            "{tol}"
        );
    }
    // f32 cannot meet 1e-9: 100 ε is the floor.
    let c32 = PlantConfig::<f32, 7> {
        tolerance: 1e-9,
        ..Default::default()
    };
    assert!(Plant::new(&gen3::<f32>(), q0().cast(), qd0().cast(), c32).is_err());
    let mut p = new(PlantConfig::default()).unwrap();
    for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(p.step(&V::zeros(), dt).is_err());
    }
    assert!(p.step(&V::repeat(f64::NAN), 1e-3).is_err());
    assert_eq!(p.time(), 0.0);
}

#[test]
fn one_step_is_capped_at_max_substeps_and_refused_before_any_work() {
    use eapf_core::plant::MAX_SUBSTEPS_PER_STEP;
    let cfg = PlantConfig::<f64, 7> {
        max_step: 1e-6,
        ..Default::default()
    };
    let mut p = Plant::new(&gen3::<f64>(), q0(), qd0(), cfg).unwrap();
    // The case: 1000 s at the finest declared internal step is 1e9
    // substeps (hours); refused at once, nothing changed.
    for dt in [1000.0, 1.0 + 1e-6] {
        assert!(p.substeps(dt).unwrap() > MAX_SUBSTEPS_PER_STEP);
        match p.step(&V::zeros(), dt) {
            Err(Error::OutOfRange(msg)) => assert!(msg.contains("1e6 substeps"), "{msg}"),
            other => panic!("dt {dt}: {other:?}"),
        }
        assert_eq!((p.q(), p.qd(), p.time()), (&q0(), &qd0(), 0.0));
    }
    // Exactly at the cap the step is accepted (counted, not run here: 1e6
    // substeps are seconds in release, minutes in a debug build).
    assert_eq!(p.substeps(1.0), Some(MAX_SUBSTEPS_PER_STEP));
    // The same cap holds at the default step: 1000 s is 1e6 substeps, 1001 s more.
    let p = Plant::new(&gen3::<f64>(), q0(), qd0(), PlantConfig::default()).unwrap();
    assert_eq!(p.substeps(1000.0), Some(MAX_SUBSTEPS_PER_STEP));
    let mut p = p;
    assert!(matches!(
        p.step(&V::zeros(), 1001.0),
        Err(Error::OutOfRange(_))
    ));
}

#[test]
fn unsplit_error_controlled_steps_are_fixed_rk4_bit_for_bit() {
    // Frictionless, 10 ms steps of 10 substeps: no substep is rejected, so
    // the error-controlled integrator is RK4 (with its FSAL estimate) on the
    // same substeps, bit for bit (the paper's runs and the firmware cases
    // keep their results).
    let a = run(PlantConfig::default(), q0(), qd0(), T_END, 0.01).unwrap();
    assert_eq!(a.last_step_stats().rejected, 0);
    assert_eq!(a.last_step_stats().accepted, 10);
    let b = run(
        PlantConfig {
            integrator: Integrator::FixedRk4,
            ..Default::default()
        },
        q0(),
        qd0(),
        T_END,
        0.01,
    )
    .unwrap();
    assert_eq!((a.q(), a.qd()), (b.q(), b.qd()));
}
