//! Accuracy and cost of the plant's integrators (docs/e-apf.md, "Plant").
//!
//! `cargo run --release -p eapf-core --example plant_accuracy`
//!
//! Each case runs 0.5 s from q0 = (0.3, −0.6, 0.4, 1.2, −0.5, 0.8, 0.2) rad,
//! q̇0 = (0.2, −0.1, 0.3, 0, 0.4, −0.2, 0.5) rad/s under the torque that holds
//! q0 against gravity, in 10 ms communication steps (fmpy's default output
//! interval in the Python checks), and is compared with the same plant at
//! max_step 20 µs and tolerance 1e-10 (tests/test_plant_friction.py checks that
//! reference against Pinocchio + scipy Radau). Printed: the largest joint-angle
//! error (rad), the substeps per millisecond (accepted + rejected) and the
//! forward-dynamics evaluations per millisecond (the work: one is ~1 µs), for
//! the default integrator at three tolerances and for fixed-step RK4 at 1 ms
//! where it accepts the friction.
use eapf_core::dynamics::gravity_torque;
use eapf_core::gen3::gen3;
use eapf_core::plant::{Integrator, Plant, PlantConfig, MAX_SUBSTEPS_PER_STEP};
use eapf_core::ArmData;
use nalgebra::SVector;

type V = SVector<f64, 7>;

fn run(cfg: PlantConfig<f64, 7>) -> Result<(V, f64, f64), String> {
    // Returns the final q, substeps per ms and dynamics evaluations per ms.
    let q0 = V::from([0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2]);
    let qd0 = V::from([0.2, -0.1, 0.3, 0.0, 0.4, -0.2, 0.5]);
    let model = gen3::<f64>();
    let mut p = Plant::new(&model, q0, qd0, cfg).map_err(|e| e.to_string())?;
    let tau = gravity_torque(p.model(), &mut ArmData::new(), &q0).map_err(|e| e.to_string())?;
    let (mut substeps, mut evaluations) = (0u64, 0u64);
    for _ in 0..50 {
        p.step(&tau, 0.01).map_err(|e| e.to_string())?;
        let s = p.last_step_stats();
        substeps += u64::from(s.accepted + s.rejected);
        evaluations += u64::from(s.evaluations);
    }
    Ok((*p.q(), substeps as f64 / 500.0, evaluations as f64 / 500.0))
}

fn main() {
    let mut cases: Vec<(String, PlantConfig<f64, 7>)> = vec![
        ("frictionless".into(), PlantConfig::default()),
        (
            "b = 0.01 every joint (closed_loop mismatch row)".into(),
            PlantConfig {
                viscous_friction: V::repeat(0.01),
                ..PlantConfig::default()
            },
        ),
        (
            "b = 0.5, f_c = 1, v_s = 0.01 every joint".into(),
            PlantConfig {
                viscous_friction: V::repeat(0.5),
                coulomb_friction: V::repeat(1.0),
                ..PlantConfig::default()
            },
        ),
        (
            "f_c = 0.2 every joint (the issue's closed loop)".into(),
            PlantConfig {
                coulomb_friction: V::repeat(0.2),
                ..PlantConfig::default()
            },
        ),
    ];
    for j in 0..7 {
        let mut c = PlantConfig::default();
        c.viscous_friction[j] = 100.0;
        cases.push((format!("joint {}: b = 100", j + 1), c));
        for vs in [1e-6, 0.01, 10.0] {
            let mut c = PlantConfig {
                coulomb_velocity: vs,
                ..PlantConfig::default()
            };
            c.coulomb_friction[j] = 50.0;
            cases.push((format!("joint {}: f_c = 50, v_s = {vs:e}", j + 1), c));
        }
    }
    println!("| case | tolerance 1e-6 (default): error (rad), substeps / ms, evaluations / ms | tolerance 1e-7 | tolerance 1e-8 | fixed RK4, 1 ms |");
    println!("|---|---|---|---|---|");
    for (name, cfg) in cases {
        let reference = run(PlantConfig {
            max_step: 2e-5,
            tolerance: 1e-10,
            ..cfg
        })
        .expect("reference")
        .0;
        let mut row = format!("| {name} |");
        for tol in [1e-6, 1e-7, 1e-8] {
            match run(PlantConfig {
                tolerance: tol,
                ..cfg
            }) {
                Ok((q, n, ev)) => {
                    row += &format!(" {:.1e}, {n:.2}, {ev:.1} |", (q - reference).amax())
                }
                Err(e) => row += &format!(" failed: {e} |"),
            }
        }
        match run(PlantConfig {
            integrator: Integrator::FixedRk4,
            ..cfg
        }) {
            Ok((q, _, ev)) => row += &format!(" {:.1e}, 1, {ev:.0} |", (q - reference).amax()),
            Err(_) => row += " refused |",
        }
        println!("{row}");
    }
    // The cost of one step at the cap MAX_SUBSTEPS_PER_STEP (1 s at max_step
    // 1 µs), frictionless and with stiff friction, and the refusal beyond it.
    let q0 = V::from([0.3, -0.6, 0.4, 1.2, -0.5, 0.8, 0.2]);
    let model = gen3::<f64>();
    let mut stiff = PlantConfig::default();
    stiff.viscous_friction[4] = 100.0;
    stiff.coulomb_friction[6] = 50.0;
    for (name, cfg) in [
        ("frictionless", PlantConfig::default()),
        ("b5 = 100, f_c7 = 50", stiff),
    ] {
        let cfg = PlantConfig {
            max_step: 1e-6,
            ..cfg
        };
        let mut p = Plant::new(&model, q0, V::zeros(), cfg).expect("plant");
        let tau = gravity_torque(p.model(), &mut ArmData::new(), &q0).expect("gravity");
        let start = std::time::Instant::now();
        let r = p.step(&tau, 1.0);
        let s = p.last_step_stats();
        println!(
            "one step at the cap ({MAX_SUBSTEPS_PER_STEP} substeps, {name}): {:.2} s, {} evaluations, {:?}",
            start.elapsed().as_secs_f64(),
            s.evaluations,
            r.map(|_| "ok")
        );
        let start = std::time::Instant::now();
        let r = p.step(&tau, 1000.0);
        println!(
            "1000 s at max_step 1 µs: refused in {:.1e} s: {}",
            start.elapsed().as_secs_f64(),
            r.err()
                .map(|e| e.to_string())
                .unwrap_or_else(|| "accepted?!".into())
        );
    }
}
