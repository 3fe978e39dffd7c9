//! The half-space obstacle (a plane with its solid side): exact point and
//! segment queries against closed forms and dense sampling, f32 against f64,
//! motion, validation, and the Gen3 against its mounting plane z = 0.

use eapf_core::collision::{arm_clearance, gen3_capsules, CollisionData, GEN3_CAPSULE_COUNT};
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::{ArmData, Error};
use nalgebra::{SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

type V = Vector3<f64>;

fn random_unit(rng: &mut StdRng) -> V {
    loop {
        let v = V::new(
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        );
        let n = v.norm();
        if n > 0.1 && n < 1.0 {
            return v / n;
        }
    }
}

#[test]
fn point_query_is_the_signed_distance_to_the_plane() {
    let mut rng = StdRng::seed_from_u64(1);
    for _ in 0..200 {
        let n = random_unit(&mut rng);
        let off = rng.gen_range(-1.0..1.0);
        // Any non-zero length is normalised.
        let h = Shape::half_space(n * rng.gen_range(0.1..10.0), off).unwrap();
        let p = V::new(
            rng.gen_range(-2.0..2.0),
            rng.gen_range(-2.0..2.0),
            rng.gen_range(-2.0..2.0),
        );
        let q = h.point_query(&p).unwrap();
        assert!((q.distance - (n.dot(&p) - off)).abs() < 1e-12);
        assert!(
            (q.normal - n).norm() < 1e-12,
            "normal is the outward normal"
        );
        assert!(
            (n.dot(&q.surface) - off).abs() < 1e-12,
            "surface point on the plane"
        );
        assert!((q.surface + q.normal * q.distance - p).norm() < 1e-12);
        // The distance to the plane is the distance to the nearest surface point.
        assert!(((p - q.surface).norm() - q.distance.abs()).abs() < 1e-12);
    }
}

#[test]
fn segment_query_is_the_deepest_point_of_the_segment() {
    let mut rng = StdRng::seed_from_u64(2);
    for k in 0..200 {
        let n = random_unit(&mut rng);
        let off = rng.gen_range(-0.5..0.5);
        let h = Shape::half_space(n, off).unwrap();
        let a = V::new(
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        );
        let mut b = a + random_unit(&mut rng) * rng.gen_range(0.0..1.0);
        if k % 20 == 0 {
            // Parallel to the plane: every point equally deep, the middle is reported.
            let d = b - a;
            b = a + (d - n * n.dot(&d));
        }
        let q = h.segment_query(&a, &b).unwrap();
        let brute = (0..=1000)
            .map(|i| n.dot(&(a + (b - a) * (i as f64 / 1000.0))) - off)
            .fold(f64::INFINITY, f64::min);
        assert!(
            (q.distance - brute).abs() < 1e-12,
            "{} vs {brute}",
            q.distance
        );
        assert!((q.on_segment - (a + (b - a) * q.t)).norm() < 1e-12);
        assert!((q.on_segment - q.on_obstacle - n * q.distance).norm() < 1e-12);
        assert!(q.t == 0.0 || q.t == 1.0 || q.t == 0.5);
    }
    // Exactly parallel (equal heights above the floor z = 0): the middle.
    let floor = Shape::half_space(V::z(), 0.0).unwrap();
    let q = floor
        .segment_query(&V::new(-0.2, 0.1, 0.3), &V::new(0.4, -0.3, 0.3))
        .unwrap();
    assert_eq!(q.t, 0.5);
    assert!((q.distance - 0.3).abs() < 1e-15);
}

#[test]
fn half_space_through_a_point_and_f32() {
    let p = V::new(0.3, -0.2, 0.7);
    let n = V::new(1.0, 2.0, -2.0);
    let h = Shape::half_space_through(p, n).unwrap();
    assert!(h.point_query(&p).unwrap().distance.abs() < 1e-15);
    let Shape::HalfSpace(hs) = h else { panic!() };
    assert!((hs.normal() - n / 3.0).norm() < 1e-15);
    assert!((hs.offset() - (n / 3.0).dot(&p)).abs() < 1e-15);
    // f32 agrees with f64 to single precision.
    let h32 = Shape::half_space(Vector3::new(1.0f32, 2.0, -2.0), hs.offset() as f32).unwrap();
    let a = V::new(0.1, 0.9, -0.4);
    let b = V::new(-0.6, 0.2, 0.5);
    let q64 = h.segment_query(&a, &b).unwrap();
    let q32 = h32
        .segment_query(&a.map(|x| x as f32), &b.map(|x| x as f32))
        .unwrap();
    assert!((q64.distance - q32.distance as f64).abs() < 1e-6);
    assert_eq!(q64.t, q32.t as f64);
}

#[test]
fn a_moving_half_space_moves_its_plane() {
    let h = Shape::half_space(V::z(), 0.0).unwrap();
    assert!(h.is_unbounded() && h.bounding_radius() == f64::INFINITY);
    let o = Obstacle::new(h, V::new(0.3, -0.1, 0.2)).unwrap();
    let moved = o.advanced(0.5).unwrap();
    // Only the normal component of the motion moves the plane: up by 0.1 m.
    let q = moved.point_query(&V::new(5.0, 5.0, 0.25)).unwrap();
    assert!((q.distance - 0.15).abs() < 1e-15);
    assert!(Obstacle::fixed(h).bounding_radius().is_infinite());
}

#[test]
fn bad_half_spaces_are_refused() {
    assert_eq!(
        Shape::half_space(V::zeros(), 0.0),
        Err(Error::OutOfRange("half-space normal (zero)"))
    );
    assert!(matches!(
        Shape::half_space(V::new(f64::NAN, 0.0, 1.0), 0.0),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        Shape::half_space(V::z(), f64::INFINITY),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        Shape::half_space(V::new(1e200, 1e200, 0.0), 0.0),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        Shape::half_space_through(V::new(0.0, f64::NAN, 0.0), V::z()),
        Err(Error::NonFinite(_))
    ));
}

/// The Gen3 against the plane z = 0: the clearance of each capsule is the
/// height of its lowest axis end less its radius, the closed form.
#[test]
fn gen3_capsules_against_the_mounting_plane() {
    let model = gen3::<f64>();
    let caps = gen3_capsules::<f64>();
    let mut data = ArmData::<f64, 7>::new();
    let mut cdata = CollisionData::<f64, GEN3_CAPSULE_COUNT>::new();
    let table = [Obstacle::fixed(Shape::half_space(V::z(), 0.0).unwrap())];
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..50 {
        let q = SVector::<f64, 7>::from_fn(|_, _| rng.gen_range(-2.0..2.0));
        arm_clearance(&caps, &model, &mut data, &mut cdata, &q, &table).unwrap();
        let mut pairs = Vec::new();
        cdata.for_each_pair(&table, |p| pairs.push(*p)).unwrap();
        for (p, w) in pairs.iter().zip(cdata.world_capsules()) {
            let expected = w.a.z.min(w.b.z) - w.radius;
            assert!((p.clearance - expected).abs() < 1e-12);
            assert_eq!(p.normal, V::z());
        }
        // The base capsule reaches below the plane (it contains the base's
        // flat bottom edge with the 5 mm margin).
        assert!(pairs[0].clearance < -0.03 && pairs[0].clearance > -0.05);
    }
}
