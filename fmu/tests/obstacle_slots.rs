//! Obstacle slots ↔ core shapes: every core shape in any orientation goes
//! into a slot and comes back as the same solid (same distances from random
//! points, to 1e-12 m), and slot values come back as the same values (the
//! rotation, not its angles, for boxes). The declared bounds of the planner
//! parameters sit inside what the core accepts.

use eapf_core::collision::{gen3_mounting_table, GEN3_TABLE_EXEMPT_CAPSULES};
use eapf_core::field::FieldParams;
use eapf_core::geometry::Shape;
use eapf_core::scene::paper_obstacles;
use eapf_fmu::models::controller::obstacles::{slot_of, slot_shape, SlotValues};
use eapf_fmu::models::controller::variables::{
    default_slot, kind, MAX_K_A, MIN_DIMENSION, MIN_RHO_O, OBSTACLE_SLOTS,
};
use nalgebra::{Rotation3, UnitQuaternion, Vector3};

/// A small deterministic generator (splitmix64), so the test needs no crate.
struct Gen(u64);
impl Gen {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn vec(&mut self, lo: f64, hi: f64) -> Vector3<f64> {
        Vector3::new(self.range(lo, hi), self.range(lo, hi), self.range(lo, hi))
    }
    fn rotation(&mut self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_euler_angles(
            self.range(-3.1, 3.1),
            self.range(-1.5, 1.5),
            self.range(-3.1, 3.1),
        )
    }
}

fn distances(s: &Shape<f64>, points: &[Vector3<f64>]) -> Vec<f64> {
    points
        .iter()
        .map(|p| s.point_query(p).unwrap().distance)
        .collect()
}

#[test]
fn every_core_shape_round_trips_through_a_slot() {
    let mut g = Gen(7);
    let points: Vec<Vector3<f64>> = (0..64).map(|_| g.vec(-1.5, 1.5)).collect();
    for k in 0..400 {
        let c = g.vec(-1.0, 1.0);
        let shape = match k % 6 {
            0 => Shape::sphere(c, g.range(0.01, 0.5)).unwrap(),
            1 => Shape::cylinder(c, g.vec(-1.0, 1.0), g.range(0.01, 0.4), g.range(0.01, 0.4))
                .unwrap(),
            2 => Shape::cuboid(
                c,
                *g.rotation().to_rotation_matrix().matrix(),
                g.vec(0.01, 0.4),
            )
            .unwrap(),
            3 => Shape::capsule(c, c + g.vec(-0.5, 0.5), g.range(0.01, 0.3)).unwrap(),
            4 => Shape::half_space_through(c, g.vec(-1.0, 1.0)).unwrap(),
            // Axis-aligned and antiparallel axes (the special cases of rpy).
            _ => Shape::cylinder(c, Vector3::new(0.0, 0.0, -1.0), 0.1, 0.2).unwrap(),
        };
        let slot = slot_of(&shape, 0.05, MIN_DIMENSION);
        let back = slot_shape(&slot).unwrap();
        let (a, b) = (distances(&shape, &points), distances(&back, &points));
        for (x, y) in a.iter().zip(&b) {
            assert!(
                (x - y).abs() < 1e-12,
                "shape {k} ({shape:?} -> {slot:?}): {x} vs {y}"
            );
        }
        // And the slot values survive the way back.
        let again = slot_of(&back, 0.05, MIN_DIMENSION);
        assert_eq!(again.kind, slot.kind);
        assert!((again.radius - slot.radius).abs() < 1e-12);
        assert!((again.half_length - slot.half_length).abs() < 1e-12);
        for i in 0..3 {
            assert!((again.centre[i] - slot.centre[i]).abs() < 1e-12);
            assert!((again.half_extents[i] - slot.half_extents[i]).abs() < 1e-12);
        }
        let r = |s: &SlotValues| Rotation3::from_euler_angles(s.rpy[0], s.rpy[1], s.rpy[2]);
        assert!((r(&again).matrix() - r(&slot).matrix()).amax() < 1e-12);
    }
}

#[test]
fn the_axis_aligned_slots_are_the_paper_shapes_bit_for_bit() {
    // Identity orientation: exactly the shapes the native scene builds
    // (`Shape::cylinder_z`, `Shape::aabb`), so FMU and native runs agree.
    let c = [0.0, 0.7, 0.9];
    let slot = |kind, radius, half_length| SlotValues {
        kind,
        radius,
        half_length,
        half_extents: [0.1, 0.2, 0.3],
        centre: c,
        rpy: [0.0; 3],
    };
    let v = Vector3::from(c);
    assert_eq!(
        slot_shape(&slot(kind::CYLINDER, 0.075, 0.5 * 0.15)).unwrap(),
        Shape::cylinder_z(v, 0.075, 0.15).unwrap()
    );
    assert_eq!(
        slot_shape(&slot(kind::BOX, 0.1, 0.1)).unwrap(),
        Shape::aabb(v, Vector3::new(0.1, 0.2, 0.3)).unwrap()
    );
    let h = Vector3::new(0.0, 0.0, 0.2);
    assert_eq!(
        slot_shape(&slot(kind::CAPSULE, 0.05, 0.2)).unwrap(),
        Shape::capsule(v - h, v + h, 0.05).unwrap()
    );
    // A ball-like capsule (segment shorter than the smallest half length) is a sphere.
    let ball = Shape::capsule(v, v, 0.1).unwrap();
    assert_eq!(slot_of(&ball, 0.05, MIN_DIMENSION).kind, kind::SPHERE);
    assert!(slot_shape(&slot(0, 0.1, 0.1)).is_err());
    assert!(slot_shape(&slot(kind::SPHERE, 0.0, 0.1)).is_err());
}

#[test]
fn the_default_slots_are_the_native_paper_scene_with_its_table() {
    // Slots 1-3 the paper's obstacles, 4 empty, 5 the mounting table: the
    // obstacles of `paper_obstacles` bit for bit (shape and exempt capsules),
    // so the FMUs and the native loops plan in the same scene.
    let native = paper_obstacles::<f64>().unwrap();
    let mut from_slots = Vec::new();
    for k in 0..OBSTACLE_SLOTS {
        let d = default_slot(k);
        if d.kind == kind::NONE {
            assert_eq!(k, 3, "only slot 4 starts empty");
            continue;
        }
        let values = SlotValues {
            kind: d.kind,
            radius: d.radius,
            half_length: d.half_length,
            half_extents: [0.05; 3],
            centre: d.centre,
            rpy: [0.0; 3],
        };
        from_slots.push((slot_shape(&values).unwrap(), d.exempt_capsules as u32));
    }
    assert_eq!(from_slots.len(), native.len());
    for ((shape, exempt), o) in from_slots.iter().zip(&native) {
        assert_eq!(shape, o.shape());
        assert_eq!(*exempt, o.exempt_capsules());
    }
    assert_eq!(native[3], gen3_mounting_table());
    assert_eq!(native[3].exempt_capsules(), GEN3_TABLE_EXEMPT_CAPSULES);
    // A tilted half-space slot: the plane through the centre normal to R ẑ.
    let c = [0.1, -0.2, 0.3];
    let rpy = [0.4, -0.3, 1.2];
    let h = slot_shape(&SlotValues {
        kind: kind::HALF_SPACE,
        radius: 0.05,
        half_length: 0.05,
        half_extents: [0.05; 3],
        centre: c,
        rpy,
    })
    .unwrap();
    let n = Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2]) * Vector3::z();
    let p = Vector3::new(0.7, 0.5, -0.4);
    let expected = (p - Vector3::from(c)).dot(&n);
    assert!((h.point_query(&p).unwrap().distance - expected).abs() < 1e-15);
}

#[test]
fn declared_planner_bounds_are_inside_what_the_core_accepts() {
    let f = FieldParams::<f64>::eapf();
    assert!(MIN_RHO_O > f.min_distance, "rho_o must exceed min_distance");
    // gamma <= 0.999 (declared) and k_a <= MAX_K_A keep gamma k_a < 10.
    const { assert!(0.999 * MAX_K_A < 10.0) };
}
