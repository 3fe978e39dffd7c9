//! Physics identities the kinematics and dynamics must satisfy, on seeded
//! random states of the Gen3 and of a random modified-DH arm, plus the error
//! behaviour on bad input. Independent truths used: finite differences of
//! forward kinematics and of the energies, the structure of the equations of
//! motion, conservation of energy of the unactuated arm under an RK4
//! integrator written here, and the f64 results for f32.

use eapf_core::gen3::gen3;
use eapf_core::kinematics::{
    ee_jacobian, forward_kinematics, point_jacobian, point_jacobian_world, Pose,
};
use eapf_core::*;
use nalgebra::{Matrix3, SMatrix, SVector, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

const STATES: usize = 100;
type V7 = SVector<f64, 7>;

struct State<const N: usize> {
    q: SVector<f64, N>,
    qd: SVector<f64, N>,
    qdd: SVector<f64, N>,
    tau: SVector<f64, N>,
}

fn states<const N: usize>(seed: u64) -> Vec<State<N>> {
    let mut rng = StdRng::seed_from_u64(seed);
    let pi = core::f64::consts::PI;
    (0..STATES)
        .map(|_| State {
            q: SVector::from_fn(|_, _| rng.gen_range(-pi..pi)),
            qd: SVector::from_fn(|_, _| rng.gen_range(-2.0..2.0)),
            qdd: SVector::from_fn(|_, _| rng.gen_range(-5.0..5.0)),
            tau: SVector::from_fn(|_, _| rng.gen_range(-10.0..10.0)),
        })
        .collect()
}

fn random_rotation(rng: &mut StdRng) -> Matrix3<f64> {
    let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        rng.gen_range(-1.0..1.0),
        rng.gen_range(-1.0..1.0),
        rng.gen_range(-1.0..1.0),
        rng.gen_range(-1.0..1.0),
    ));
    *q.to_rotation_matrix().matrix()
}

/// A random 5-joint modified-DH arm (box-shaped links, random base/tool, tilted gravity).
fn random_arm(seed: u64) -> ArmModel<f64, 5> {
    let mut rng = StdRng::seed_from_u64(seed);
    let pi = core::f64::consts::PI;
    let dh = core::array::from_fn(|_| JointDh {
        alpha: rng.gen_range(-pi..pi),
        a: rng.gen_range(-0.3..0.3),
        theta_offset: rng.gen_range(-pi..pi),
        d: rng.gen_range(-0.3..0.3),
    });
    let links = core::array::from_fn(|_| {
        let m: f64 = rng.gen_range(0.2..3.0);
        let (x, y, z): (f64, f64, f64) = (
            rng.gen_range(0.02..0.3),
            rng.gen_range(0.02..0.3),
            rng.gen_range(0.02..0.3),
        );
        let d = Vector3::new(y * y + z * z, x * x + z * z, x * x + y * y) * (m / 12.0);
        let r = random_rotation(&mut rng);
        let i = r * Matrix3::from_diagonal(&d) * r.transpose();
        LinkInertia {
            mass: m,
            com: Vector3::from_fn(|_, _| rng.gen_range(-0.1..0.1)),
            inertia_com: (i + i.transpose()) * 0.5,
        }
    });
    let limits = [JointLimits {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
        velocity: 2.0,
        effort: 50.0,
    }; 5];
    let base = Pose {
        rot: random_rotation(&mut rng),
        pos: Vector3::new(0.1, -0.2, 0.3),
    };
    let tool = Pose {
        rot: random_rotation(&mut rng),
        pos: Vector3::new(0.05, 0.02, 0.1),
    };
    let g = random_rotation(&mut rng) * Vector3::new(0.0, 0.0, -9.81);
    ArmModel::new(dh, links, limits, base, tool, g).expect("random arm is valid")
}

fn scale_of<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> f64 {
    m.abs().max().max(1.0)
}

/// `|a − b| ≤ tol · max(1, |b|_max)`.
fn assert_close<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
    tol: f64,
    what: &str,
) {
    let err = (a - b).abs().max();
    assert!(
        err <= tol * scale_of(b),
        "{what}: error {err:e} > {tol:e}·scale\n{a}\n{b}"
    );
}

// ---------------------------------------------------------------- dynamics structure

fn check_dynamics_structure<const N: usize>(model: &ArmModel<f64, N>, seed: u64) {
    let mut data = ArmData::new();
    for s in states::<N>(seed) {
        let m = mass_matrix(model, &mut data, &s.q).unwrap();
        // Symmetric positive definite.
        assert_close(&m, &m.transpose(), 1e-14, "M symmetric");
        // Cholesky exists iff the symmetric M is positive definite; its smallest
        // pivot bounds how far from singular M is.
        let chol = nalgebra::Cholesky::new(m).expect("M positive definite");
        let min_pivot = chol.l().diagonal().min();
        assert!(min_pivot > 1e-4, "M nearly singular: pivot {min_pivot}");

        // RNEA(q, q̇, q̈) = M q̈ + C q̇ + G, with C q̇ and G computed separately.
        let tau = rnea(model, &mut data, &s.q, &s.qd, &s.qdd).unwrap();
        let c = coriolis_torque(model, &mut data, &s.q, &s.qd).unwrap();
        let g = gravity_torque(model, &mut data, &s.q).unwrap();
        let nle = nonlinear_effects(model, &mut data, &s.q, &s.qd).unwrap();
        assert_close(&tau, &(m * s.qdd + c + g), 1e-12, "RNEA = M q̈ + C q̇ + G");
        assert_close(&nle, &(c + g), 1e-12, "nonlinear effects = C q̇ + G");

        // Forward ∘ inverse = identity, both ways.
        let qdd = forward_dynamics(model, &mut data, &s.q, &s.qd, &tau).unwrap();
        assert_close(&qdd, &s.qdd, 1e-9, "FD(ID(q̈)) = q̈");
        let qdd2 = forward_dynamics(model, &mut data, &s.q, &s.qd, &s.tau).unwrap();
        let tau2 = rnea(model, &mut data, &s.q, &s.qd, &qdd2).unwrap();
        assert_close(&tau2, &s.tau, 1e-9, "ID(FD(τ)) = τ");

        // Kinetic energy from the independent link-velocity recursion = ½ q̇ᵀ M q̇.
        let ke = kinetic_energy(model, &mut data, &s.q, &s.qd).unwrap();
        let ke_m = 0.5 * s.qd.dot(&(m * s.qd));
        assert!(
            (ke - ke_m).abs() <= 1e-12 * ke_m.max(1.0),
            "KE {ke} vs ½q̇ᵀMq̇ {ke_m}"
        );
        assert!(ke > 0.0);

        // G = ∂V/∂q (central differences, h = 1e-6).
        let h = 1e-6;
        let g_fd = SVector::<f64, N>::from_fn(|i, _| {
            let mut qp = s.q;
            let mut qm = s.q;
            qp[i] += h;
            qm[i] -= h;
            let vp = potential_energy(model, &mut data, &qp).unwrap();
            let vm = potential_energy(model, &mut data, &qm).unwrap();
            (vp - vm) / (2.0 * h)
        });
        assert_close(&g_fd, &g, 1e-7, "G = ∂V/∂q");

        // Skew symmetry of Ṁ − 2C along q̇: q̇ᵀ Ṁ q̇ = 2 q̇ᵀ (C q̇), Ṁ by central
        // differences of M along q̇.
        let mp = mass_matrix(model, &mut data, &(s.q + s.qd * h)).unwrap();
        let mm = mass_matrix(model, &mut data, &(s.q - s.qd * h)).unwrap();
        let mdot = (mp - mm) / (2.0 * h);
        let lhs = s.qd.dot(&(mdot * s.qd));
        let rhs = 2.0 * s.qd.dot(&c);
        assert!(
            (lhs - rhs).abs() <= 1e-6 * rhs.abs().max(1.0),
            "q̇ᵀṀq̇ {lhs} vs 2q̇ᵀCq̇ {rhs}"
        );

        // Power: d/dt (E + V) = q̇ᵀ τ along the motion q̈ = FD(τ), by central
        // differences of a second-order Taylor step (error O(h²)); the step keeps
        // h·|q̈| ≤ 1e-4, as random torques on the light wrist give large q̈.
        let h = 1e-4 / qdd2.amax().max(1.0);
        let energy = |data: &mut ArmData<f64, N>, q: SVector<f64, N>, qd: SVector<f64, N>| {
            kinetic_energy(model, data, &q, &qd).unwrap()
                + potential_energy(model, data, &q).unwrap()
        };
        let e_p = energy(
            &mut data,
            s.q + s.qd * h + qdd2 * (0.5 * h * h),
            s.qd + qdd2 * h,
        );
        let e_m = energy(
            &mut data,
            s.q - s.qd * h + qdd2 * (0.5 * h * h),
            s.qd - qdd2 * h,
        );
        let power = s.qd.dot(&s.tau);
        let de = (e_p - e_m) / (2.0 * h);
        assert!(
            (de - power).abs() <= 1e-5 * power.abs().max(1.0),
            "dE/dt {de} vs q̇ᵀτ {power}"
        );
    }
}

#[test]
fn gen3_dynamics_identities() {
    check_dynamics_structure(&gen3::<f64>(), 1);
}

#[test]
fn random_arm_dynamics_identities() {
    for seed in [7, 8, 9] {
        check_dynamics_structure(&random_arm(seed), 100 + seed);
    }
}

// ---------------------------------------------------------------- Jacobians

/// Angular velocity from a rotation derivative: ω̂ = Ṙ Rᵀ.
fn vee(w: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        w[(2, 1)] - w[(1, 2)],
        w[(0, 2)] - w[(2, 0)],
        w[(1, 0)] - w[(0, 1)],
    ) * 0.5
}

fn check_jacobians<const N: usize>(model: &ArmModel<f64, N>, seed: u64) {
    let mut data = ArmData::new();
    let h = 1e-6;
    let mut rng = StdRng::seed_from_u64(seed ^ 0xabc);
    for s in states::<N>(seed) {
        let j = ee_jacobian(model, &mut data, &s.q).unwrap();
        let ee = *forward_kinematics(model, &mut data, &s.q).unwrap();
        let link = rng.gen_range(0..N);
        let point = Vector3::from_fn(|_, _| rng.gen_range(-0.2..0.2));
        let (p0, jp) = point_jacobian(model, &mut data, &s.q, link, &point).unwrap();
        let jw = point_jacobian_world(model, &mut data, &s.q, link, &p0).unwrap();
        assert_close(&jw, &jp, 1e-14, "point_jacobian_world = point_jacobian");
        let p_check = data.link_pose(link).unwrap().transform_point(&point);
        assert_close(&p0, &p_check, 1e-14, "point position");
        // All-joint Jacobians: joint axis k in the world = z of link frame k.
        for k in 0..N {
            let z = data.joint_axis(k).unwrap();
            assert_close(&z, &j.fixed_view::<3, 1>(3, k).into_owned(), 1e-15, "axis");
        }
        for i in 0..N {
            let mut qp = s.q;
            let mut qm = s.q;
            qp[i] += h;
            qm[i] -= h;
            let ep = *forward_kinematics(model, &mut data, &qp).unwrap();
            let pp = data.link_pose(link).unwrap().transform_point(&point);
            let em = *forward_kinematics(model, &mut data, &qm).unwrap();
            let pm = data.link_pose(link).unwrap().transform_point(&point);
            let dv = (ep.pos - em.pos) / (2.0 * h);
            let dr = (ep.rot - em.rot) / (2.0 * h);
            let dw = vee(&(dr * ee.rot.transpose()));
            let col = j.column(i);
            assert_close(
                &dv,
                &col.fixed_rows::<3>(0).into_owned(),
                1e-8,
                "J_v column vs FD",
            );
            assert_close(
                &dw,
                &col.fixed_rows::<3>(3).into_owned(),
                1e-8,
                "J_ω column vs FD",
            );
            assert_close(
                &((pp - pm) / (2.0 * h)),
                &jp.column(i).into_owned(),
                1e-8,
                "point Jacobian column vs FD",
            );
        }
    }
}

#[test]
fn gen3_jacobians_match_finite_differences() {
    check_jacobians(&gen3::<f64>(), 2);
}

#[test]
fn random_arm_jacobians_match_finite_differences() {
    check_jacobians(&random_arm(21), 3);
}

// ---------------------------------------------------------------- energy conservation

fn rk4_step<const N: usize>(
    model: &ArmModel<f64, N>,
    data: &mut ArmData<f64, N>,
    q: &mut SVector<f64, N>,
    qd: &mut SVector<f64, N>,
    h: f64,
) {
    let zero = SVector::<f64, N>::zeros();
    let mut f = |q: &SVector<f64, N>, qd: &SVector<f64, N>| {
        forward_dynamics(model, data, q, qd, &zero).unwrap()
    };
    let (k1q, k1v) = (*qd, f(q, qd));
    let (q2, v2) = (*q + k1q * (h / 2.0), *qd + k1v * (h / 2.0));
    let (k2q, k2v) = (v2, f(&q2, &v2));
    let (q3, v3) = (*q + k2q * (h / 2.0), *qd + k2v * (h / 2.0));
    let (k3q, k3v) = (v3, f(&q3, &v3));
    let (q4, v4) = (*q + k3q * h, *qd + k3v * h);
    let (k4q, k4v) = (v4, f(&q4, &v4));
    *q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
    *qd += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
}

/// Integrates the unactuated arm (τ = 0) for 1 s with classical RK4 at a fixed
/// 1 ms step and returns (max |H(t) − H(0)|, max kinetic energy reached), with
/// H = E + V. The scale is the kinetic energy: it is the energy that is actually
/// exchanged, and unlike H it does not depend on where V is zero.
fn energy_drift<const N: usize>(
    model: &ArmModel<f64, N>,
    q0: SVector<f64, N>,
    qd0: SVector<f64, N>,
    step: f64,
) -> (f64, f64) {
    let mut data = ArmData::new();
    let (mut q, mut qd) = (q0, qd0);
    let total = |data: &mut ArmData<f64, N>, q: &SVector<f64, N>, qd: &SVector<f64, N>| {
        let e = kinetic_energy(model, data, q, qd).unwrap();
        (e + potential_energy(model, data, q).unwrap(), e)
    };
    let (h0, _) = total(&mut data, &q, &qd);
    let (mut drift, mut ke_max) = (0.0f64, 0.0f64);
    let steps = (1.0 / step).round() as usize;
    for _ in 0..steps {
        rk4_step(model, &mut data, &mut q, &mut qd, step);
        let (h, e) = total(&mut data, &q, &qd);
        drift = drift.max((h - h0).abs());
        ke_max = ke_max.max(e);
    }
    (drift, ke_max)
}

#[test]
fn unactuated_gen3_conserves_energy_over_one_second() {
    // Classical RK4 at a fixed 0.5 ms step over 1 s: |H(t) − H(0)| ≤ 1e-6 of the
    // peak kinetic energy. The same run at 1 ms must show RK4's fourth order
    // (drift ratio ≈ 2⁴ = 16), which proves the drift is the integrator's
    // truncation error and not an inconsistency between M, C q̇, G and the energies.
    let model = gen3::<f64>();
    for (k, s) in states::<7>(5).iter().take(4).enumerate() {
        let qd0 = s.qd * 0.5;
        let (drift, ke_max) = energy_drift(&model, s.q, qd0, 5e-4);
        assert!(
            ke_max > 0.5,
            "state {k}: the arm must actually move ({ke_max} J)"
        );
        assert!(
            drift <= 1e-6 * ke_max,
            "state {k}: energy drift {drift:e} J of peak kinetic energy {ke_max} J"
        );
        let (drift_1ms, _) = energy_drift(&model, s.q, qd0, 1e-3);
        let order = (drift_1ms / drift).log2();
        assert!(
            (3.3..=4.7).contains(&order),
            "state {k}: drift {drift_1ms:e} at 1 ms vs {drift:e} at 0.5 ms: order {order}"
        );
    }
}

#[test]
fn unactuated_random_arm_conserves_energy_over_one_second() {
    let model = random_arm(31);
    let s = &states::<5>(6)[0];
    let (drift, ke_max) = energy_drift(&model, s.q, s.qd * 0.5, 5e-4);
    assert!(ke_max > 0.1);
    assert!(drift <= 1e-6 * ke_max, "drift {drift:e} of {ke_max} J");
}

// ---------------------------------------------------------------- f32 against f64

fn to32<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> SMatrix<f32, R, C> {
    m.map(|x| x as f32)
}
fn to64<const R: usize, const C: usize>(m: &SMatrix<f32, R, C>) -> SMatrix<f64, R, C> {
    m.map(|x| x as f64)
}

#[test]
fn f32_matches_f64_within_single_precision() {
    // Tolerances (relative to max(1, |value|)): FK and Jacobians 2e-6 (a few ulp of
    // f32 over 7 frames), M, RNEA, G 2e-5, forward dynamics 2e-3 (M⁻¹ amplifies by
    // its condition number, ~1e3 for the Gen3's light wrist).
    let m64 = gen3::<f64>();
    let m32 = gen3::<f32>();
    let (mut d64, mut d32) = (ArmData::new(), ArmData::new());
    let mut worst = [0.0f64; 6];
    for s in states::<7>(9) {
        // The f32 inputs, converted back, are the exact f64 inputs.
        let (q, qd, qdd, tau) = (to32(&s.q), to32(&s.qd), to32(&s.qdd), to32(&s.tau));
        let (q6, qd6, qdd6, tau6) = (to64(&q), to64(&qd), to64(&qdd), to64(&tau));
        let e64 = *forward_kinematics(&m64, &mut d64, &q6).unwrap();
        let e32 = *forward_kinematics(&m32, &mut d32, &q).unwrap();
        let err = |a: f64, b: &mut f64| *b = b.max(a);
        let rel = |a: f64, s: f64| a / s.max(1.0);
        err(
            (to64(&e32.pos) - e64.pos)
                .abs()
                .max()
                .max((to64(&e32.rot) - e64.rot).abs().max()),
            &mut worst[0],
        );
        let j64 = ee_jacobian(&m64, &mut d64, &q6).unwrap();
        let j32 = ee_jacobian(&m32, &mut d32, &q).unwrap();
        err((to64(&j32) - j64).abs().max(), &mut worst[1]);
        let mm64 = mass_matrix(&m64, &mut d64, &q6).unwrap();
        let mm32 = mass_matrix(&m32, &mut d32, &q).unwrap();
        err(
            rel((to64(&mm32) - mm64).abs().max(), mm64.abs().max()),
            &mut worst[2],
        );
        let t64: V7 = rnea(&m64, &mut d64, &q6, &qd6, &qdd6).unwrap();
        let t32 = rnea(&m32, &mut d32, &q, &qd, &qdd).unwrap();
        err(
            rel((to64(&t32) - t64).abs().max(), t64.abs().max()),
            &mut worst[3],
        );
        let g64 = gravity_torque(&m64, &mut d64, &q6).unwrap();
        let g32 = gravity_torque(&m32, &mut d32, &q).unwrap();
        err(
            rel((to64(&g32) - g64).abs().max(), g64.abs().max()),
            &mut worst[4],
        );
        let a64 = forward_dynamics(&m64, &mut d64, &q6, &qd6, &tau6).unwrap();
        let a32 = forward_dynamics(&m32, &mut d32, &q, &qd, &tau).unwrap();
        err(
            rel((to64(&a32) - a64).abs().max(), a64.abs().max()),
            &mut worst[5],
        );
    }
    let tol = [2e-6, 2e-6, 2e-5, 2e-5, 2e-5, 2e-3];
    let names = ["FK", "Jacobian", "M", "RNEA", "G", "forward dynamics"];
    for (n, w) in names.iter().zip(worst.iter()) {
        eprintln!("f32 vs f64 worst error, {n}: {w:.1e}");
    }
    for k in 0..6 {
        assert!(
            worst[k] <= tol[k],
            "f32 {}: error {:e} > {:e}",
            names[k],
            worst[k],
            tol[k]
        );
    }
}

// ---------------------------------------------------------------- bad input

#[test]
fn non_finite_states_give_errors_and_keep_the_workspace_usable() {
    let model = gen3::<f64>();
    let mut data = ArmData::new();
    let good = V7::from_fn(|i, _| 0.1 * i as f64 - 0.3);
    let ee_good = *forward_kinematics(&model, &mut data, &good).unwrap();
    let g_good = gravity_torque(&model, &mut data, &good).unwrap();
    for bad_value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in [0, 3, 6] {
            let mut bad = good;
            bad[k] = bad_value;
            let z = V7::zeros();
            let nf = |r: Result<(), Error>| matches!(r, Err(Error::NonFinite(_)));
            assert!(nf(forward_kinematics(&model, &mut data, &bad).map(|_| ())));
            assert!(data.cached_q().is_none(), "failed FK must drop the cache");
            assert!(nf(ee_jacobian(&model, &mut data, &bad).map(|_| ())));
            assert!(nf(point_jacobian(
                &model,
                &mut data,
                &bad,
                2,
                &Vector3::zeros()
            )
            .map(|_| ())));
            assert!(nf(mass_matrix(&model, &mut data, &bad).map(|_| ())));
            assert!(nf(gravity_torque(&model, &mut data, &bad).map(|_| ())));
            assert!(nf(potential_energy(&model, &mut data, &bad).map(|_| ())));
            // NaN/inf in q, in q̇, in q̈, in τ.
            assert!(nf(rnea(&model, &mut data, &bad, &z, &z).map(|_| ())));
            assert!(nf(rnea(&model, &mut data, &good, &bad, &z).map(|_| ())));
            assert!(nf(rnea(&model, &mut data, &good, &z, &bad).map(|_| ())));
            assert!(nf(
                nonlinear_effects(&model, &mut data, &good, &bad).map(|_| ())
            ));
            assert!(nf(
                coriolis_torque(&model, &mut data, &good, &bad).map(|_| ())
            ));
            assert!(nf(
                kinetic_energy(&model, &mut data, &good, &bad).map(|_| ())
            ));
            assert!(nf(
                forward_dynamics(&model, &mut data, &good, &z, &bad).map(|_| ())
            ));
            assert!(nf(
                forward_dynamics(&model, &mut data, &bad, &z, &z).map(|_| ())
            ));
            let p_bad = Vector3::new(0.0, bad_value, 0.0);
            assert!(nf(
                point_jacobian(&model, &mut data, &good, 2, &p_bad).map(|_| ())
            ));
            assert!(nf(point_jacobian_world(
                &model, &mut data, &good, 2, &p_bad
            )
            .map(|_| ())));
        }
    }
    assert!(matches!(
        point_jacobian(&model, &mut data, &good, 7, &Vector3::zeros()),
        Err(Error::OutOfRange(_))
    ));
    // No state was lost: the good configuration still gives the same results.
    assert_eq!(
        *forward_kinematics(&model, &mut data, &good).unwrap(),
        ee_good
    );
    assert_eq!(gravity_torque(&model, &mut data, &good).unwrap(), g_good);
}

fn rebuild(
    f: impl FnOnce(&mut [LinkInertia<f64>; 7], &mut [JointLimits<f64>; 7]),
) -> Result<ArmModel<f64, 7>, Error> {
    let g = gen3::<f64>();
    let mut links = *g.links();
    let mut limits = *g.limits();
    f(&mut links, &mut limits);
    ArmModel::new(*g.dh(), links, limits, *g.base(), *g.tool(), *g.gravity())
}

#[test]
fn invalid_models_are_rejected_with_typed_errors() {
    // The unmodified Gen3 constants pass validation.
    assert!(rebuild(|_, _| {}).is_ok());
    assert!(matches!(
        rebuild(|l, _| l[2].mass = f64::NAN),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        rebuild(|l, _| l[4].com[1] = f64::INFINITY),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        rebuild(|l, _| l[3].mass = -0.5),
        Err(Error::NegativeMass(3))
    ));
    // Not positive definite (a negative principal moment).
    assert!(matches!(
        rebuild(|l, _| l[1].inertia_com = Matrix3::from_diagonal(&Vector3::new(0.01, 0.01, -0.001))),
        Err(Error::InertiaNotPositiveDefinite(1))
    ));
    // Positive definite but violating the triangle inequality (ixx > iyy + izz):
    // no rigid body has it.
    assert!(matches!(
        rebuild(|l, _| l[5].inertia_com = Matrix3::from_diagonal(&Vector3::new(0.03, 0.01, 0.01))),
        Err(Error::InertiaNotPositiveDefinite(5))
    ));
    // Asymmetric tensor.
    assert!(matches!(
        rebuild(|l, _| l[0].inertia_com[(0, 1)] += 1e-3),
        Err(Error::InertiaNotPositiveDefinite(0))
    ));
    // lower ≥ upper.
    assert!(matches!(
        rebuild(|_, lim| {
            lim[1].lower = 1.0;
            lim[1].upper = 1.0;
        }),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        rebuild(|_, lim| {
            lim[3].lower = 2.0;
            lim[3].upper = -2.0;
        }),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        rebuild(|_, lim| lim[0].lower = f64::NAN),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        rebuild(|_, lim| lim[6].velocity = 0.0),
        Err(Error::OutOfRange(_))
    ));
    // NaN DH parameter and a non-orthonormal base rotation.
    let g = gen3::<f64>();
    let mut dh = *g.dh();
    dh[2].d = f64::NAN;
    assert!(matches!(
        ArmModel::new(
            dh,
            *g.links(),
            *g.limits(),
            *g.base(),
            *g.tool(),
            *g.gravity()
        ),
        Err(Error::NonFinite(_))
    ));
    let skewed = Pose {
        rot: Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        pos: Vector3::zeros(),
    };
    assert!(matches!(
        ArmModel::new(
            *g.dh(),
            *g.links(),
            *g.limits(),
            skewed,
            *g.tool(),
            *g.gravity()
        ),
        Err(Error::OutOfRange(_))
    ));
    // Payloads: negative or NaN mass.
    assert!(matches!(
        g.with_payload(&Payload::point_mass(-1.0, Vector3::zeros())),
        Err(Error::NegativeMass(_))
    ));
    assert!(matches!(
        g.with_payload(&Payload::point_mass(f64::NAN, Vector3::zeros())),
        Err(Error::NonFinite(_))
    ));
}
