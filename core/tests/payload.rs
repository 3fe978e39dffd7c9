//! The end-effector payload: physics identities of the loaded model (gravity
//! torque and kinetic energy of the added body, computed independently from the
//! unloaded model's kinematics) and the refusal of unphysical payloads. The
//! comparison with Pinocchio (the payload appended as its own body) is in
//! `tests/test_pinocchio_live.py::test_payload_matches_pinocchio_appended_body`.

use eapf_core::gen3::gen3;
use eapf_core::kinematics::ee_jacobian;
use eapf_core::payload::PAYLOAD;
use eapf_core::plant::{Plant, PlantConfig};
use eapf_core::*;
use nalgebra::{Matrix3, SVector, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// A solid-box payload (so physical) of 1.3 kg, 6 × 4 × 10 cm, rotated and
/// offset from the end-effector origin.
fn box_payload() -> Payload<f64> {
    let (m, x, y, z) = (1.3, 0.06, 0.04, 0.10);
    let principal = Matrix3::from_diagonal(&Vector3::new(
        m / 12.0 * (y * y + z * z),
        m / 12.0 * (x * x + z * z),
        m / 12.0 * (x * x + y * y),
    ));
    let r = *UnitQuaternion::from_euler_angles(0.3, -0.5, 1.1)
        .to_rotation_matrix()
        .matrix();
    let inertia = r * principal * r.transpose();
    Payload::new(
        m,
        Vector3::new(0.02, -0.015, 0.07),
        (inertia + inertia.transpose()) * 0.5,
    )
    .expect("a solid box is a physical payload")
}

fn random_state(rng: &mut StdRng) -> (SVector<f64, 7>, SVector<f64, 7>) {
    (
        SVector::from_fn(|_, _| rng.gen_range(-2.5..2.5)),
        SVector::from_fn(|_, _| rng.gen_range(-1.5..1.5)),
    )
}

/// Velocity of the payload's centre (m/s) and angular velocity of the end
/// effector (rad/s), base frame, and the payload's rotation, all from the
/// unloaded model's Jacobian and end-effector pose.
fn payload_motion(
    model: &ArmModel<f64, 7>,
    payload: &Payload<f64>,
    q: &SVector<f64, 7>,
    qd: &SVector<f64, 7>,
) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>, Matrix3<f64>) {
    let mut data = ArmData::new();
    let j = ee_jacobian(model, &mut data, q).unwrap();
    let ee = data.ee_pose();
    let twist = j * qd;
    let v_ee = Vector3::new(twist[0], twist[1], twist[2]);
    let w = Vector3::new(twist[3], twist[4], twist[5]);
    let r = ee.rot * payload.com; // EE origin → payload centre, base frame
    (ee.pos + r, v_ee + w.cross(&r), w, ee.rot)
}

#[test]
fn payload_adds_its_gravity_torque_and_kinetic_energy() {
    let model = gen3::<f64>();
    let payload = box_payload();
    let loaded = model.with_payload(&payload).unwrap();
    let mut rng = StdRng::seed_from_u64(14);
    let mut d0 = ArmData::new();
    let mut d1 = ArmData::new();
    let g = *model.gravity();
    for _ in 0..50 {
        let (q, qd) = random_state(&mut rng);
        let (_, v_c, w, rot) = payload_motion(&model, &payload, &q, &qd);
        // Kinetic energy of the added body: ½ m |v_c|² + ½ ωᵀ (R I Rᵀ) ω.
        let i_world = rot * payload.inertia * rot.transpose();
        let ke_payload = 0.5 * payload.mass * v_c.norm_squared() + 0.5 * w.dot(&(i_world * w));
        let ke = kinetic_energy(&loaded, &mut d1, &q, &qd).unwrap()
            - kinetic_energy(&model, &mut d0, &q, &qd).unwrap();
        assert!(
            (ke - ke_payload).abs() < 1e-12 * (1.0 + ke_payload),
            "{ke} vs {ke_payload}"
        );
        // Gravity torque of the added body: −J_cᵀ (m g), J_c the Jacobian of its centre.
        let mut data = ArmData::new();
        let j = ee_jacobian(&model, &mut data, &q).unwrap();
        let r = data.ee_pose().rot * payload.com;
        let mut extra = SVector::<f64, 7>::zeros();
        for c in 0..7 {
            let jv = Vector3::new(j[(0, c)], j[(1, c)], j[(2, c)]);
            let jw = Vector3::new(j[(3, c)], j[(4, c)], j[(5, c)]);
            extra[c] = -(jv + jw.cross(&r)).dot(&(g * payload.mass));
        }
        let dg = gravity_torque(&loaded, &mut d1, &q).unwrap()
            - gravity_torque(&model, &mut d0, &q).unwrap();
        assert!((dg - extra).amax() < 1e-12, "{dg} vs {extra}");
    }
    // The last link's mass is the sum; the others are untouched.
    assert_eq!(loaded.links()[6].mass, model.links()[6].mass + payload.mass);
    assert_eq!(loaded.links()[..6], model.links()[..6]);
}

#[test]
fn payload_inertia_only_changes_the_rotational_energy() {
    // The same mass and centre, with and without inertia: the kinetic energies
    // differ by exactly ½ ωᵀ R I Rᵀ ω and gravity torques are equal.
    let model = gen3::<f64>();
    let full = box_payload();
    let point = Payload::point_mass(full.mass, full.com);
    let a = model.with_payload(&full).unwrap();
    let b = model.with_payload(&point).unwrap();
    let mut rng = StdRng::seed_from_u64(15);
    let mut data = ArmData::new();
    for _ in 0..20 {
        let (q, qd) = random_state(&mut rng);
        let (_, _, w, rot) = payload_motion(&model, &full, &q, &qd);
        let rot_energy = 0.5 * w.dot(&(rot * full.inertia * rot.transpose() * w));
        let dk = kinetic_energy(&a, &mut data, &q, &qd).unwrap()
            - kinetic_energy(&b, &mut data, &q, &qd).unwrap();
        assert!((dk - rot_energy).abs() < 1e-13, "{dk} vs {rot_energy}");
        assert!(rot_energy > 0.0 || w.norm() < 1e-9);
        let ga = gravity_torque(&a, &mut data, &q).unwrap();
        let gb = gravity_torque(&b, &mut data, &q).unwrap();
        assert!((ga - gb).amax() < 1e-12);
    }
}

#[test]
fn no_payload_leaves_the_model_unchanged() {
    let model = gen3::<f64>();
    assert_eq!(model.with_payload(&Payload::none()).unwrap(), model);
    assert_eq!(
        model
            .with_payload(&Payload::point_mass(0.0, Vector3::new(1.0, 2.0, 3.0)))
            .unwrap(),
        model
    );
    // Two payloads added one after the other equal their combination (a
    // consistency check of the combined centre and parallel-axis terms).
    let p = box_payload();
    let half = Payload {
        mass: p.mass * 0.5,
        inertia: p.inertia * 0.5,
        ..p
    };
    let twice = model
        .with_payload(&half)
        .unwrap()
        .with_payload(&half)
        .unwrap();
    let once = model.with_payload(&p).unwrap();
    let (a, b) = (twice.links()[6], once.links()[6]);
    assert!((a.mass - b.mass).abs() < 1e-15);
    assert!((a.com - b.com).amax() < 1e-15);
    assert!((a.inertia_com - b.inertia_com).amax() < 1e-15);
}

#[test]
fn unphysical_payloads_are_refused_with_typed_errors() {
    let model = gen3::<f64>();
    let good = box_payload();
    let refuse = |p: Payload<f64>| {
        let e = model.with_payload(&p).unwrap_err();
        assert_eq!(p.validate(), Err(e), "validate and with_payload agree");
        // The plant refuses the same payload through its configuration.
        let cfg = PlantConfig::<f64, 7> {
            payload_mass: p.mass,
            payload_com: p.com,
            payload_inertia: p.inertia,
            ..PlantConfig::default()
        };
        let plant = Plant::new(&model, SVector::zeros(), SVector::zeros(), cfg);
        assert_eq!(plant.err(), Some(e));
        e
    };
    assert_eq!(
        refuse(Payload { mass: -0.1, ..good }),
        Error::NegativeMass(PAYLOAD)
    );
    assert_eq!(
        refuse(Payload::point_mass(-1.0, Vector3::zeros())),
        Error::NegativeMass(PAYLOAD)
    );
    for p in [
        Payload {
            mass: f64::NAN,
            ..good
        },
        Payload {
            com: Vector3::new(0.0, f64::INFINITY, 0.0),
            ..good
        },
        Payload {
            inertia: Matrix3::from_diagonal(&Vector3::new(1e-3, f64::NAN, 1e-3)),
            ..good
        },
    ] {
        assert!(matches!(refuse(p), Error::NonFinite(_)));
    }
    let not_pd = [
        // A negative principal moment.
        Matrix3::from_diagonal(&Vector3::new(1e-3, 1e-3, -1e-4)),
        // Indefinite by its off-diagonal terms (eigenvalues 3e-3 and −1e-3).
        Matrix3::new(1e-3, 2e-3, 0.0, 2e-3, 1e-3, 0.0, 0.0, 0.0, 1e-3),
        // Positive definite but ixx > iyy + izz: no rigid body has it.
        Matrix3::from_diagonal(&Vector3::new(3e-3, 1e-3, 1e-3)),
        // Not symmetric.
        Matrix3::new(1e-3, 1e-4, 0.0, 0.0, 1e-3, 0.0, 0.0, 0.0, 1e-3),
    ];
    for inertia in not_pd {
        assert_eq!(
            refuse(Payload { inertia, ..good }),
            Error::InertiaNotPositiveDefinite(PAYLOAD),
            "{inertia}"
        );
    }
    // Inertia without mass.
    assert_eq!(
        refuse(Payload { mass: 0.0, ..good }),
        Error::InertiaNotPositiveDefinite(PAYLOAD)
    );
    // The messages name the payload, not a link.
    assert_eq!(
        Error::NegativeMass(PAYLOAD).to_string(),
        "the payload has a negative mass"
    );
}
