//! f32 accuracy of the kinematics and dynamics against the f64 results, over
//! random states of the Gen3 (the host's IEEE f32 arithmetic is that of the
//! Cortex-M4F's FPU: the firmware test checks the two are bit-identical).
//!
//! ```text
//! cargo run --release -p eapf-core --example bench_f32_accuracy -- [STATES]
//! ```
//!
//! Per operation: the median and the maximum over the states of
//! `max|f32 − f64| / max|f64|` (the measure of `tests/test_firmware.py`). Uses
//! only long-standing public API, so the same file builds against an older
//! checkout for a side-by-side comparison.

use eapf_core::gen3::gen3;
use eapf_core::kinematics::{ee_jacobian, forward_kinematics};
use eapf_core::*;
use nalgebra::SVector;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// `max|a − b| / max|b|` of two equally long value lists.
fn rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1e-12f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

fn to_d<const R: usize, const C: usize, T: Real>(m: &nalgebra::SMatrix<T, R, C>) -> Vec<f64> {
    m.iter().map(|x| x.as_f64()).collect()
}

type Op = fn(
    &ArmModel<f64, 7>,
    &mut ArmData<f64, 7>,
    &ArmModel<f32, 7>,
    &mut ArmData<f32, 7>,
    [&SVector<f64, 7>; 4],
) -> f64;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(2000);
    let m64 = gen3::<f64>();
    let m32 = gen3::<f32>();
    let mut d64 = ArmData::<f64, 7>::new();
    let mut d32 = ArmData::<f32, 7>::new();
    let mut rng = StdRng::seed_from_u64(7);
    macro_rules! pair {
        ($f:expr) => {{
            let f: Op = $f;
            f
        }};
    }
    let ops: Vec<(&str, Op)> = vec![
        (
            "forward_kinematics",
            pair!(|m64, d64, m32, d32, [q, _, _, _]| {
                let a = forward_kinematics(m64, d64, q).unwrap().to_homogeneous();
                let b = forward_kinematics(m32, d32, &q.map(|x| x as f32))
                    .unwrap()
                    .to_homogeneous();
                let a: Vec<f64> = a.iter().flatten().copied().collect();
                let b: Vec<f64> = b.iter().flatten().map(|x| *x as f64).collect();
                rel(&b, &a)
            }),
        ),
        (
            "ee_jacobian",
            pair!(|m64, d64, m32, d32, [q, _, _, _]| {
                let a = ee_jacobian(m64, d64, q).unwrap();
                let b = ee_jacobian(m32, d32, &q.map(|x| x as f32)).unwrap();
                rel(&to_d(&b), &to_d(&a))
            }),
        ),
        (
            "rnea",
            pair!(|m64, d64, m32, d32, [q, qd, qdd, _]| {
                let a = rnea(m64, d64, q, qd, qdd).unwrap();
                let b = rnea(
                    m32,
                    d32,
                    &q.map(|x| x as f32),
                    &qd.map(|x| x as f32),
                    &qdd.map(|x| x as f32),
                )
                .unwrap();
                rel(&to_d(&b), &to_d(&a))
            }),
        ),
        (
            "gravity_torque",
            pair!(|m64, d64, m32, d32, [q, _, _, _]| {
                let a = gravity_torque(m64, d64, q).unwrap();
                let b = gravity_torque(m32, d32, &q.map(|x| x as f32)).unwrap();
                rel(&to_d(&b), &to_d(&a))
            }),
        ),
        (
            "coriolis_torque",
            pair!(|m64, d64, m32, d32, [q, qd, _, _]| {
                let a = coriolis_torque(m64, d64, q, qd).unwrap();
                let b =
                    coriolis_torque(m32, d32, &q.map(|x| x as f32), &qd.map(|x| x as f32)).unwrap();
                rel(&to_d(&b), &to_d(&a))
            }),
        ),
        (
            "nonlinear_effects",
            pair!(|m64, d64, m32, d32, [q, qd, _, _]| {
                let a = nonlinear_effects(m64, d64, q, qd).unwrap();
                let b = nonlinear_effects(m32, d32, &q.map(|x| x as f32), &qd.map(|x| x as f32))
                    .unwrap();
                rel(&to_d(&b), &to_d(&a))
            }),
        ),
        (
            "mass_matrix",
            pair!(|m64, d64, m32, d32, [q, _, _, _]| {
                let a = mass_matrix(m64, d64, q).unwrap();
                let b = mass_matrix(m32, d32, &q.map(|x| x as f32)).unwrap();
                rel(&to_d(&b), &to_d(&a))
            }),
        ),
        (
            "forward_dynamics",
            pair!(|m64, d64, m32, d32, [q, qd, _, tau]| {
                let a = forward_dynamics(m64, d64, q, qd, tau).unwrap();
                let b = forward_dynamics(
                    m32,
                    d32,
                    &q.map(|x| x as f32),
                    &qd.map(|x| x as f32),
                    &tau.map(|x| x as f32),
                )
                .unwrap();
                rel(&to_d(&b), &to_d(&a))
            }),
        ),
        (
            "kinetic_energy",
            pair!(|m64, d64, m32, d32, [q, qd, _, _]| {
                let a = kinetic_energy(m64, d64, q, qd).unwrap();
                let b =
                    kinetic_energy(m32, d32, &q.map(|x| x as f32), &qd.map(|x| x as f32)).unwrap();
                ((b as f64) - a).abs() / a.abs().max(1e-12)
            }),
        ),
    ];
    let states: Vec<[SVector<f64, 7>; 4]> = (0..n)
        .map(|_| {
            let mut v = |s: f64| SVector::<f64, 7>::from_fn(|_, _| s * rng.gen_range(-1.0..1.0));
            [v(std::f64::consts::PI), v(2.0), v(5.0), v(10.0)]
        })
        .collect();
    println!("f32 vs f64 over {n} random states: max|f32 − f64| / max|f64| per call");
    println!("| {:<20} | {:>10} | {:>10} |", "operation", "median", "max");
    println!("|{:-<22}|{:-<12}|{:-<12}|", "", "", "");
    for (name, op) in ops {
        let mut e: Vec<f64> = states
            .iter()
            .map(|s| {
                // Round the state to f32 first so both types see the same input.
                let r = |v: &SVector<f64, 7>| v.map(|x| x as f32 as f64);
                let (q, qd, qdd, tau) = (r(&s[0]), r(&s[1]), r(&s[2]), r(&s[3]));
                op(&m64, &mut d64, &m32, &mut d32, [&q, &qd, &qdd, &tau])
            })
            .collect();
        e.sort_by(f64::total_cmp);
        println!(
            "| {:<20} | {:>10.2e} | {:>10.2e} |",
            name,
            e[e.len() / 2],
            e[e.len() - 1]
        );
    }
}
