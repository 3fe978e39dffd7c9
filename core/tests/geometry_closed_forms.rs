//! The exact cylinder and box segment queries against a brute-force reference:
//! the minimum over the segment of the (exact, independently tested) point
//! signed distance, found by dense sampling (400 points) and then a 100-step golden-section
//! refinement around the best sample (the function is convex along the
//! segment, so the refinement bracket holds the minimiser; its width ends
//! below 1e-20 in t). Every query must report a segment point whose distance is
//! within the documented bound of that reference, in f64 and in f32, for random
//! and for degenerate configurations: segments parallel to the axis or a face,
//! through the solid, along the surface, through edges and corners, zero and
//! tiny lengths, grazing the rim.

use eapf_core::geometry::{Shape, SEGMENT_QUERY_RELATIVE_ERROR};
use nalgebra::{Matrix3, Rotation3, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

type V = Vector3<f64>;

fn v(x: f64, y: f64, z: f64) -> V {
    V::new(x, y, z)
}

fn rand_vec(rng: &mut StdRng, s: f64) -> V {
    v(
        rng.gen_range(-s..s),
        rng.gen_range(-s..s),
        rng.gen_range(-s..s),
    )
}

/// Minimum over t ∈ [0, 1] of the point signed distance at a + t (b − a).
fn reference(shape: &Shape<f64>, a: &V, b: &V) -> f64 {
    let f = |t: f64| shape.point_query(&(a + (b - a) * t)).unwrap().distance;
    let n = 400;
    let (mut best_t, mut best) = (0.0, f(0.0));
    for i in 1..=n {
        let t = i as f64 / n as f64;
        let d = f(t);
        if d < best {
            best = d;
            best_t = t;
        }
    }
    // Convex: the minimiser is within one step of the best sample.
    let (mut lo, mut hi) = (
        (best_t - 1.0 / n as f64).max(0.0),
        (best_t + 1.0 / n as f64).min(1.0),
    );
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..100 {
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    best.min(f1).min(f2).min(f(0.0)).min(f(1.0))
}

/// The scale of a query: farthest endpoint from the centre plus the size.
fn scale(shape: &Shape<f64>, a: &V, b: &V) -> f64 {
    let c = shape.centre();
    (a - c).norm().max((b - c).norm()) + shape.bounding_radius()
}

#[derive(Default)]
struct Stats {
    worst: f64,
    count: usize,
    at: String,
}

/// Checks one f64 query against the reference; returns the error in units of
/// the scale.
fn check(shape: &Shape<f64>, a: &V, b: &V, st: &mut Stats) {
    let q = shape.segment_query(a, b).unwrap();
    let r = reference(shape, a, b);
    let s = scale(shape, a, b);
    let bound = SEGMENT_QUERY_RELATIVE_ERROR * s;
    // The reported distance is that of a segment point: never below the true
    // minimum (beyond rounding), and within the bound above it.
    assert!(
        q.distance >= r - bound,
        "{shape:?} {a} {b}: {} below the minimum {r}",
        q.distance
    );
    assert!(
        q.distance <= r + bound,
        "{shape:?} {a} {b}: {} exceeds the minimum {r} by more than {bound}",
        q.distance
    );
    assert!((0.0..=1.0).contains(&q.t));
    assert!((q.on_segment - (a + (b - a) * q.t)).norm() <= 1e-15 * s);
    let pq = shape.point_query(&q.on_segment).unwrap();
    assert_eq!(pq.distance, q.distance);
    assert!((q.normal.norm() - 1.0).abs() < 1e-12);
    let e = (q.distance - r).abs() / s;
    if e > st.worst {
        st.worst = e;
        st.at = format!("{shape:?} a {a:?} b {b:?}: ours {} ref {r}", q.distance);
    }
    st.count += 1;
}

/// The f32 query on f32-rounded input against the f64 reference of that input.
fn check_f32(shape: &Shape<f64>, a: &V, b: &V, st: &mut Stats) {
    let c32 = |x: &V| x.map(|e| e as f32);
    let back = |x: &Vector3<f32>| x.map(|e| e as f64);
    let (s32, s64) = match shape {
        Shape::Cylinder(c) => {
            let s32 = Shape::cylinder(
                c32(c.centre()),
                c32(c.axis()),
                c.radius() as f32,
                c.half_height() as f32,
            )
            .unwrap();
            let Shape::Cylinder(k) = &s32 else {
                unreachable!()
            };
            let s64 = Shape::cylinder(
                back(k.centre()),
                back(k.axis()),
                k.radius() as f64,
                k.half_height() as f64,
            )
            .unwrap();
            (s32, s64)
        }
        Shape::Cuboid(x) => {
            // Rounded to f32 (orthonormal to ~1e-7): the f64 reference uses the
            // same rounded matrix.
            let rot = x.rotation().map(|e| e as f32);
            let s32 = Shape::cuboid(c32(x.centre()), rot, c32(x.half_extents())).unwrap();
            let Shape::Cuboid(k) = &s32 else {
                unreachable!()
            };
            let s64 = Shape::cuboid(
                back(k.centre()),
                k.rotation().map(|e| e as f64),
                back(k.half_extents()),
            )
            .unwrap();
            (s32, s64)
        }
        _ => unreachable!(),
    };
    let (a32, b32) = (c32(a), c32(b));
    let q = s32.segment_query(&a32, &b32).unwrap();
    let (a64, b64) = (back(&a32), back(&b32));
    let r = reference(&s64, &a64, &b64);
    let s = scale(&s64, &a64, &b64);
    let bound = SEGMENT_QUERY_RELATIVE_ERROR / f64::EPSILON * f32::EPSILON as f64 * s;
    let d = q.distance as f64;
    assert!(
        (d - r).abs() <= bound,
        "f32 {shape:?} {a} {b}: {d} vs {r} (bound {bound})"
    );
    st.worst = st.worst.max((d - r).abs() / s);
    st.count += 1;
}

fn random_rotation(rng: &mut StdRng) -> Matrix3<f64> {
    *Rotation3::new(rand_vec(rng, 1.0) * 2.0).matrix()
}

fn random_cylinder(rng: &mut StdRng) -> Shape<f64> {
    Shape::cylinder(
        rand_vec(rng, 0.5),
        rand_vec(rng, 1.0) + v(0.0, 0.0, 0.05),
        rng.gen_range(0.02..0.5),
        rng.gen_range(0.01..0.5),
    )
    .unwrap()
}

fn random_box(rng: &mut StdRng) -> Shape<f64> {
    Shape::cuboid(
        rand_vec(rng, 0.5),
        random_rotation(rng),
        v(
            rng.gen_range(0.01..0.5),
            rng.gen_range(0.01..0.5),
            rng.gen_range(0.01..0.5),
        ),
    )
    .unwrap()
}

/// Random segments around a shape: far, near, through, inside, tiny.
fn random_segments(rng: &mut StdRng, shape: &Shape<f64>, n: usize) -> Vec<(V, V)> {
    let c = shape.centre();
    let r = shape.bounding_radius();
    (0..n)
        .map(|k| {
            let a = c + rand_vec(rng, 2.0 * r);
            let b = match k % 5 {
                0 => a + rand_vec(rng, 1e-6 * r),          // tiny
                1 => c + rand_vec(rng, 0.5 * r),           // ends inside or near
                2 => c + (c - a) + rand_vec(rng, 0.2 * r), // through the centre
                _ => c + rand_vec(rng, 3.0 * r),
            };
            (a, b)
        })
        .collect()
}

#[test]
fn cylinder_random_segments() {
    let mut rng = StdRng::seed_from_u64(11);
    let (mut st, mut st32) = (Stats::default(), Stats::default());
    for _ in 0..40 {
        let cyl = random_cylinder(&mut rng);
        for (a, b) in random_segments(&mut rng, &cyl, 30) {
            check(&cyl, &a, &b, &mut st);
            check_f32(&cyl, &a, &b, &mut st32);
        }
    }
    println!(
        "cylinder: worst |error| / scale {:.2e} (f64), {:.2e} (f32) over {} queries; worst at {}",
        st.worst, st32.worst, st.count, st.at
    );
}

#[test]
fn box_random_segments() {
    let mut rng = StdRng::seed_from_u64(12);
    let (mut st, mut st32) = (Stats::default(), Stats::default());
    for _ in 0..40 {
        let bx = random_box(&mut rng);
        for (a, b) in random_segments(&mut rng, &bx, 30) {
            check(&bx, &a, &b, &mut st);
            check_f32(&bx, &a, &b, &mut st32);
        }
    }
    println!(
        "box: worst |error| / scale {:.2e} (f64), {:.2e} (f32) over {} queries",
        st.worst, st32.worst, st.count
    );
}

#[test]
fn cylinder_degenerate_segments() {
    // Axis z, radius 0.2, half height 0.3, centred at c.
    let c = v(0.1, -0.2, 0.3);
    let cyl = Shape::cylinder(c, V::z(), 0.2, 0.3).unwrap();
    let mut st = Stats::default();
    let mut st32 = Stats::default();
    let cases: Vec<(V, V)> = vec![
        // Parallel to the axis: outside, on the side surface, inside, on the axis.
        (c + v(0.5, 0.0, -1.0), c + v(0.5, 0.0, 1.0)),
        (c + v(0.2, 0.0, -1.0), c + v(0.2, 0.0, 1.0)),
        (c + v(0.1, 0.05, -0.2), c + v(0.1, 0.05, 0.25)),
        (c + v(0.0, 0.0, -1.0), c + v(0.0, 0.0, 1.0)),
        (c + v(0.0, 0.0, 0.5), c + v(0.0, 0.0, 0.9)),
        // Perpendicular to the axis: over the cap, in the cap plane, through the centre.
        (c + v(-1.0, 0.0, 0.5), c + v(1.0, 0.0, 0.5)),
        (c + v(-1.0, 0.1, 0.3), c + v(1.0, 0.1, 0.3)),
        (c + v(-1.0, 0.0, 0.0), c + v(1.0, 0.0, 0.0)),
        (c + v(-1.0, 0.3, 0.0), c + v(1.0, 0.3, 0.0)),
        // Grazing the rim, crossing the rim, past the rim diagonally.
        (c + v(-1.0, 0.2, 0.3), c + v(1.0, 0.2, 0.3)),
        (c + v(0.3, 0.0, 0.2), c + v(0.1, 0.0, 0.4)),
        (c + v(0.5, 0.3, 0.6), c + v(0.3, 0.5, 0.9)),
        (c + v(0.25, -0.4, 0.35), c + v(0.25, 0.4, 0.45)),
        // Diagonal through the solid from cap to side, ends inside, both ends out.
        (c + v(0.0, 0.0, 0.6), c + v(0.6, 0.0, -0.1)),
        (c + v(0.05, 0.0, 0.1), c + v(-0.1, 0.05, -0.1)),
        (c + v(-0.5, -0.5, -0.5), c + v(0.5, 0.5, 0.5)),
        // Zero length (a point) inside and outside, and a tiny segment at the rim.
        (c + v(0.05, 0.0, 0.0), c + v(0.05, 0.0, 0.0)),
        (c + v(0.5, 0.5, 0.5), c + v(0.5, 0.5, 0.5)),
        (c + v(0.2, 0.0, 0.3), c + v(0.2 + 1e-9, 0.0, 0.3 + 1e-9)),
    ];
    for (a, b) in &cases {
        check(&cyl, a, b, &mut st);
        check(&cyl, b, a, &mut st);
        check_f32(&cyl, a, b, &mut st32);
    }
    // A tilted cylinder, segments sweeping around it at every angle.
    let tilted = Shape::cylinder(c, v(0.3, -0.5, 0.8), 0.15, 0.1).unwrap();
    for k in 0..200 {
        let th = k as f64 * 0.0314159;
        let a = c + v(th.cos(), th.sin(), 0.3 * (3.0 * th).sin()) * 0.4;
        let b = c - v((2.0 * th).sin(), th.cos(), 0.2) * 0.35;
        check(&tilted, &a, &b, &mut st);
        check_f32(&tilted, &a, &b, &mut st32);
    }
    println!(
        "cylinder degenerate: worst {:.2e} (f64), {:.2e} (f32)",
        st.worst, st32.worst
    );
}

#[test]
fn box_degenerate_segments() {
    let c = v(-0.2, 0.1, 0.4);
    let h = v(0.3, 0.2, 0.1);
    let bx = Shape::aabb(c, h).unwrap();
    let rot = Shape::cuboid(c, *Rotation3::new(v(0.3, -0.7, 0.2)).matrix(), h).unwrap();
    let mut st = Stats::default();
    let mut st32 = Stats::default();
    let cases: Vec<(V, V)> = vec![
        // Parallel to a face: outside, in the face plane, inside.
        (c + v(-1.0, 0.5, 0.0), c + v(1.0, 0.5, 0.0)),
        (c + v(-1.0, 0.2, 0.05), c + v(1.0, 0.2, 0.05)),
        (c + v(-0.1, 0.0, 0.0), c + v(0.1, 0.0, 0.0)),
        // Through an edge, through a corner, along an edge, past a corner.
        (c + v(0.3, 0.2, -1.0), c + v(0.3, 0.2, 1.0)),
        (c + v(0.0, 0.0, 0.0) - h * 2.0, c + h * 2.0),
        (c + v(-1.0, 0.2, 0.1), c + v(1.0, 0.2, 0.1)),
        (c + v(0.5, 0.4, 0.3), c + v(0.6, 0.2, 0.5)),
        (c + v(0.4, 0.3, 0.0), c + v(0.3, 0.4, 0.2)),
        // Through the solid along each axis and diagonally, ends inside.
        (c + v(-1.0, 0.0, 0.0), c + v(1.0, 0.0, 0.0)),
        (c + v(0.0, -1.0, 0.0), c + v(0.0, 1.0, 0.0)),
        (c + v(0.0, 0.0, -1.0), c + v(0.0, 0.0, 1.0)),
        (c + v(0.1, 0.05, -0.02), c + v(-0.2, -0.1, 0.05)),
        (c + v(0.2, 0.1, 0.0), c + v(1.0, 1.0, 1.0)),
        // Points and a tiny segment at a corner.
        (c + v(0.1, 0.0, 0.0), c + v(0.1, 0.0, 0.0)),
        (c + h, c + h),
        (c + h, c + h * (1.0 + 1e-9)),
    ];
    for (a, b) in &cases {
        for shape in [&bx, &rot] {
            check(shape, a, b, &mut st);
            check(shape, b, a, &mut st);
            check_f32(shape, a, b, &mut st32);
        }
    }
    println!(
        "box degenerate: worst {:.2e} (f64), {:.2e} (f32)",
        st.worst, st32.worst
    );
}
