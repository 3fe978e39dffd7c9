//! Local stability of computed torque with integral action when the plant
//! carries a payload the controller's model lacks: the closed loop
//! `(q, q̇, z)` of the nominal-model controller on the loaded Gen3 (0.1 kg at
//! the end-effector origin, 0.01 N·m·s/rad viscous friction, the robustness
//! runs of docs/e-apf.md) is linearised by central differences at its
//! equilibrium at the paper's goal (`q = q_g`, `q̇ = 0`, `K_i z = M⁻¹ ΔG`), and
//! the largest real part of its eigenvalues is printed per gain set and
//! integral gain `K_i = f · K_p K_d`. Negative: the loop settles at the goal,
//! with time constant about `−1 / Re`; positive: no integral gain of that form
//! can hold the goal.
//!
//! ```text
//! cargo run --release -p eapf-core --example integral_stability
//! ```

use eapf_core::gen3::gen3;
use eapf_core::scene::paper_goal;
use eapf_core::*;
use nalgebra::{SMatrix, SVector, Vector3};

type State = SVector<f64, 21>;

fn main() -> Result<(), Error> {
    let model = gen3::<f64>();
    // The robustness runs' mismatch (sim/src/bin/closed_loop.rs).
    let plant = model.with_payload(&Payload::point_mass(0.1, Vector3::zeros()))?;
    let friction = 0.01;
    let goal = paper_goal::<f64>();
    let mut data = ArmData::new();
    let m = mass_matrix(&model, &mut data, &goal)?;
    let dg = gravity_torque(&plant, &mut data, &goal)? - gravity_torque(&model, &mut data, &goal)?;
    let m_inv_dg = m.try_inverse().ok_or(Error::NotPositiveDefinite)? * dg;
    println!("| gains | K_i / (K_p K_d) | K_i (1/s³) | needed max |z| (rad·s) | max Re λ (1/s) |");
    println!("|---|---:|---:|---:|---:|");
    // The paper's gain sets (Section VI).
    for (name, kp, kd) in [
        ("APF K_p 25, K_d 10", 25.0, 10.0),
        ("E-APF K_p 49, K_d 11.2", 49.0, 11.2),
    ] {
        for f in [0.01, 0.025, 0.05, 0.1, 0.25] {
            let ki = kp * kd * f;
            let rhs = |x: &State, data: &mut ArmData<f64, 7>| -> Result<State, Error> {
                let q: SVector<f64, 7> = x.fixed_rows::<7>(0).into();
                let qd: SVector<f64, 7> = x.fixed_rows::<7>(7).into();
                let z: SVector<f64, 7> = x.fixed_rows::<7>(14).into();
                let e = goal - q;
                let a = e * kp - qd * kd + z * ki;
                let tau = rnea(&model, data, &q, &qd, &a)? - qd * friction;
                let qdd = forward_dynamics(&plant, data, &q, &qd, &tau)?;
                let mut out = State::zeros();
                out.fixed_rows_mut::<7>(0).copy_from(&qd);
                out.fixed_rows_mut::<7>(7).copy_from(&qdd);
                out.fixed_rows_mut::<7>(14).copy_from(&e);
                Ok(out)
            };
            let mut x = State::zeros();
            x.fixed_rows_mut::<7>(0).copy_from(&goal);
            x.fixed_rows_mut::<7>(14).copy_from(&(m_inv_dg / ki));
            let mut jac = SMatrix::<f64, 21, 21>::zeros();
            let h = 1e-6;
            for c in 0..21 {
                let (mut xp, mut xm) = (x, x);
                xp[c] += h;
                xm[c] -= h;
                jac.set_column(
                    c,
                    &((rhs(&xp, &mut data)? - rhs(&xm, &mut data)?) / (2.0 * h)),
                );
            }
            let worst = jac
                .complex_eigenvalues()
                .iter()
                .map(|c| c.re)
                .fold(f64::NEG_INFINITY, f64::max);
            println!(
                "| {name} | {f} | {ki:.1} | {:.2} | {worst:+.3} |",
                (m_inv_dg / ki).amax()
            );
        }
    }
    Ok(())
}
