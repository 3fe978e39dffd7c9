//! Obstacle geometry against closed forms, independent membership tests and
//! brute force (dense sampling of surfaces and segments), f64 and f32.

use eapf_core::geometry::{segment_segment_params, Obstacle, Shape, SEGMENT_QUERY_RELATIVE_ERROR};
use eapf_core::{Error, Real};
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

fn rand_rot(rng: &mut StdRng) -> Matrix3<f64> {
    let axis = rand_vec(rng, 1.0);
    *Rotation3::new(axis * 2.0).matrix()
}

/// Random shapes of every kind, sizes 0.05–0.5 m, near the origin.
fn random_shapes(rng: &mut StdRng, n: usize) -> Vec<Shape<f64>> {
    let mut out = Vec::new();
    for i in 0..n {
        let c = rand_vec(rng, 0.3);
        let s = match i % 4 {
            0 => Shape::sphere(c, rng.gen_range(0.05..0.5)),
            1 => Shape::cylinder(
                c,
                rand_vec(rng, 1.0) + v(0.0, 0.0, 0.1),
                rng.gen_range(0.05..0.4),
                rng.gen_range(0.02..0.4),
            ),
            2 => Shape::cuboid(
                c,
                rand_rot(rng),
                v(
                    rng.gen_range(0.02..0.4),
                    rng.gen_range(0.02..0.4),
                    rng.gen_range(0.02..0.4),
                ),
            ),
            _ => Shape::capsule(c, c + rand_vec(rng, 0.4), rng.gen_range(0.03..0.3)),
        };
        out.push(s.expect("valid random shape"));
    }
    out
}

/// Independent membership test (closed-form definition of each solid).
fn inside(s: &Shape<f64>, p: &V) -> bool {
    match s {
        Shape::Sphere(x) => (p - x.centre()).norm() <= x.radius(),
        Shape::Cylinder(x) => {
            let w = p - x.centre();
            let z = w.dot(x.axis());
            z.abs() <= x.half_height() && (w - x.axis() * z).norm() <= x.radius()
        }
        Shape::Cuboid(x) => {
            let l = x.rotation().transpose() * (p - x.centre());
            (0..3).all(|i| l[i].abs() <= x.half_extents()[i])
        }
        Shape::Capsule(x) => {
            let d = x.b() - x.a();
            let t = if d.norm_squared() > 0.0 {
                ((p - x.a()).dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p - (x.a() + d * t)).norm() <= x.radius()
        }
        Shape::HalfSpace(x) => x.normal().dot(p) <= x.offset(),
    }
}

/// Dense samples of the surface, spacing about `h` (m).
fn surface_samples(s: &Shape<f64>, h: f64) -> Vec<V> {
    let mut out = Vec::new();
    // Points of a unit sphere (Fibonacci lattice), n of them.
    let sphere_dirs = |n: usize| -> Vec<V> {
        let ga = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        (0..n)
            .map(|i| {
                let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
                let r = (1.0 - z * z).sqrt();
                let th = ga * i as f64;
                v(r * th.cos(), r * th.sin(), z)
            })
            .collect()
    };
    let perp = |u: &V| -> (V, V) {
        let e = if u.x.abs() < 0.9 { V::x() } else { V::y() };
        let p1 = u.cross(&e).normalize();
        (p1, u.cross(&p1))
    };
    match s {
        Shape::Sphere(x) => {
            let n = (4.0 * std::f64::consts::PI * x.radius().powi(2) / (h * h)) as usize + 50;
            for d in sphere_dirs(n) {
                out.push(x.centre() + d * x.radius());
            }
        }
        Shape::Capsule(x) => {
            // Side rings plus the two outer hemispheres.
            let r = x.radius();
            let d = x.b() - x.a();
            let n = (4.0 * std::f64::consts::PI * r * r / (h * h)) as usize + 50;
            let len = d.norm();
            let u = if len > 0.0 { d / len } else { V::z() };
            for dd in sphere_dirs(n) {
                let k = dd.dot(&u);
                if len == 0.0 || k <= 0.0 {
                    out.push(x.a() + dd * r);
                }
                if len == 0.0 || k >= 0.0 {
                    out.push(x.b() + dd * r);
                }
            }
            let (p1, p2) = perp(&u);
            let na = (2.0 * std::f64::consts::PI * r / h) as usize + 8;
            let m = (len / h) as usize + 1;
            for k in 0..=m {
                let c = x.a() + d * (k as f64 / m as f64);
                for i in 0..na {
                    let th = 2.0 * std::f64::consts::PI * i as f64 / na as f64;
                    out.push(c + (p1 * th.cos() + p2 * th.sin()) * r);
                }
            }
        }
        Shape::Cylinder(x) => {
            let (p1, p2) = perp(x.axis());
            let (r, hh, c, u) = (x.radius(), x.half_height(), *x.centre(), *x.axis());
            let na = (2.0 * std::f64::consts::PI * r / h) as usize + 8;
            let nz = (2.0 * hh / h) as usize + 2;
            let nr = (r / h) as usize + 2;
            for i in 0..na {
                let th = 2.0 * std::f64::consts::PI * i as f64 / na as f64;
                let e = p1 * th.cos() + p2 * th.sin();
                for j in 0..=nz {
                    out.push(c + u * (-hh + 2.0 * hh * j as f64 / nz as f64) + e * r);
                }
                for j in 0..=nr {
                    let rr = r * j as f64 / nr as f64;
                    out.push(c + u * hh + e * rr);
                    out.push(c - u * hh + e * rr);
                }
            }
        }
        Shape::Cuboid(x) => {
            let he = x.half_extents();
            for k in 0..3 {
                let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                let ni = (2.0 * he[i] / h) as usize + 2;
                let nj = (2.0 * he[j] / h) as usize + 2;
                for a in 0..=ni {
                    for b in 0..=nj {
                        for sgn in [-1.0, 1.0] {
                            let mut l = V::zeros();
                            l[k] = sgn * he[k];
                            l[i] = -he[i] + 2.0 * he[i] * a as f64 / ni as f64;
                            l[j] = -he[j] + 2.0 * he[j] * b as f64 / nj as f64;
                            out.push(x.centre() + x.rotation() * l);
                        }
                    }
                }
            }
        }
        // Unbounded: not sampled (its queries are tested in half_space.rs).
        _ => {}
    }
    out
}

#[test]
fn sphere_point_query_closed_form() {
    let c = v(0.1, -0.2, 0.3);
    let s = Shape::sphere(c, 0.25).unwrap();
    let mut rng = StdRng::seed_from_u64(1);
    for _ in 0..500 {
        let p = c + rand_vec(&mut rng, 0.6);
        let q = s.point_query(&p).unwrap();
        let n = (p - c).norm();
        assert!((q.distance - (n - 0.25)).abs() < 1e-14);
        assert!((q.normal - (p - c) / n).norm() < 1e-14);
        assert!((q.surface - (c + (p - c) / n * 0.25)).norm() < 1e-14);
    }
    // At the centre: depth is the radius, normal unit.
    let q = s.point_query(&c).unwrap();
    assert_eq!(q.distance, -0.25);
    assert!((q.normal.norm() - 1.0).abs() < 1e-15);
    assert!(((q.surface - c).norm() - 0.25).abs() < 1e-15);
}

/// For every shape and random points: the sign agrees with the independent
/// membership test, |distance| equals the brute-force distance to the sampled
/// surface (within the sampling spacing), the surface point lies on the
/// surface, and p = surface + distance · normal with a unit normal.
#[test]
fn point_queries_match_brute_force_surface_sampling() {
    let mut rng = StdRng::seed_from_u64(2);
    let h = 0.005;
    for shape in random_shapes(&mut rng, 16) {
        let samples = surface_samples(&shape, h);
        for _ in 0..40 {
            let p = shape.centre() + rand_vec(&mut rng, 0.7);
            let q = shape.point_query(&p).unwrap();
            assert_eq!(q.distance < 0.0, inside(&shape, &p) && q.distance != 0.0);
            let brute = samples
                .iter()
                .map(|s| (s - p).norm())
                .fold(f64::MAX, f64::min);
            // The brute force over-estimates by at most about the spacing.
            assert!(
                brute >= q.distance.abs() - 1e-12 && brute <= q.distance.abs() + h,
                "{shape:?} p={p:?} q={} brute={brute}",
                q.distance
            );
            assert!((q.normal.norm() - 1.0).abs() < 1e-12);
            assert!((p - (q.surface + q.normal * q.distance)).norm() < 1e-12);
            let on = shape.point_query(&q.surface).unwrap();
            assert!(
                on.distance.abs() < 1e-12,
                "surface point off by {}",
                on.distance
            );
        }
    }
}

/// The hard places: centre, axis, surface, edges, corners.
#[test]
fn point_queries_finite_at_special_points() {
    let rot = *Rotation3::from_euler_angles(0.3, -0.2, 1.1).matrix();
    let c = v(0.5, 0.2, -0.1);
    let boxs = Shape::cuboid(c, rot, v(0.1, 0.2, 0.3)).unwrap();
    let cyl = Shape::cylinder(c, v(0.0, 1.0, 1.0), 0.1, 0.2).unwrap();
    let cap = Shape::capsule(c, c + v(0.3, 0.0, 0.0), 0.05).unwrap();
    let ball = Shape::capsule(c, c, 0.05).unwrap();
    let finite = |q: &eapf_core::geometry::PointQuery<f64>| {
        q.distance.is_finite()
            && q.surface.iter().all(|x| x.is_finite())
            && (q.normal.norm() - 1.0).abs() < 1e-12
    };
    // Box: centre (nearest face x: depth 0.1), corners and edge midpoints (distance 0).
    let q = boxs.point_query(&c).unwrap();
    assert!(finite(&q) && (q.distance + 0.1).abs() < 1e-15);
    assert!((q.normal - rot.column(0)).norm() < 1e-15 || (q.normal + rot.column(0)).norm() < 1e-15);
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 0.0, 1.0] {
            for sz in [-1.0, 1.0] {
                let p = c + rot * v(0.1 * sx, 0.2 * sy, 0.3 * sz);
                let q = boxs.point_query(&p).unwrap();
                assert!(finite(&q) && q.distance.abs() < 1e-15 && (q.surface - p).norm() < 1e-15);
                // Just outside a corner/edge: normal points out along the offset.
                let out = p + rot * v(sx, sy, sz).normalize() * 0.01;
                let q = boxs.point_query(&out).unwrap();
                assert!((q.distance - 0.01).abs() < 1e-14);
            }
        }
    }
    // Cylinder: centre (side nearer: depth r = 0.1), on the axis beyond a cap, on the rim.
    let u = v(0.0, 1.0, 1.0).normalize();
    let q = cyl.point_query(&c).unwrap();
    assert!(finite(&q) && (q.distance + 0.1).abs() < 1e-15 && q.normal.dot(&u).abs() < 1e-15);
    let q = cyl.point_query(&(c + u * 0.5)).unwrap();
    assert!(finite(&q) && (q.distance - 0.3).abs() < 1e-14 && (q.normal - u).norm() < 1e-14);
    let q = cyl.point_query(&(c - u * 0.2)).unwrap();
    assert!(finite(&q) && q.distance.abs() < 1e-15 && (q.normal + u).norm() < 1e-14);
    let e = u.cross(&V::x());
    let rim = c + u * 0.2 + e * 0.1;
    let q = cyl.point_query(&rim).unwrap();
    assert!(finite(&q) && q.distance.abs() < 1e-14);
    let q = cyl
        .point_query(&(rim + (u + e).normalize() * 0.02))
        .unwrap();
    assert!(finite(&q) && (q.distance - 0.02).abs() < 1e-14);
    // A flat cylinder (caps nearer than the side): the centre is nearest a cap.
    let disc = Shape::cylinder(c, V::z(), 0.3, 0.01).unwrap();
    let q = disc.point_query(&c).unwrap();
    assert!(finite(&q) && (q.distance + 0.01).abs() < 1e-15 && (q.normal - V::z()).norm() < 1e-15);
    // Capsule: on its axis, at an end, and a zero-length capsule's centre.
    for p in [c, c + v(0.15, 0.0, 0.0), c + v(0.3, 0.0, 0.0)] {
        let q = cap.point_query(&p).unwrap();
        assert!(finite(&q) && (q.distance + 0.05).abs() < 1e-15 && q.normal.x.abs() < 1e-15);
    }
    let q = ball.point_query(&c).unwrap();
    assert!(finite(&q) && (q.distance + 0.05).abs() < 1e-15);
}

/// Segment queries: the reported distance is the minimum over the segment of
/// the point signed distance, to within the documented bound (cylinder, box)
/// or exactly (sphere, capsule). The truth is a two-level dense sampling:
/// the convex minimiser lies within one step of the best coarse sample.
#[test]
fn segment_queries_match_dense_sampling() {
    let mut rng = StdRng::seed_from_u64(3);
    let shapes = random_shapes(&mut rng, 40);
    let mut worst_excess: f64 = 0.0;
    for shape in &shapes {
        for _ in 0..25 {
            let a = shape.centre() + rand_vec(&mut rng, 0.8);
            let b = if rng.gen_bool(0.1) {
                a
            } else {
                shape.centre() + rand_vec(&mut rng, 0.8)
            };
            let q = shape.segment_query(&a, &b).unwrap();
            let len = (b - a).norm();
            let f = |t: f64| shape.point_query(&(a + (b - a) * t)).unwrap().distance;
            let n = 2000;
            let (mut best_t, mut best) = (0.0, f(0.0));
            for i in 1..=n {
                let t = i as f64 / n as f64;
                let d = f(t);
                if d < best {
                    best = d;
                    best_t = t;
                }
            }
            let (lo, hi) = (
                (best_t - 1.0 / n as f64).max(0.0),
                (best_t + 1.0 / n as f64).min(1.0),
            );
            let m = 4000;
            for i in 0..=m {
                best = best.min(f(lo + (hi - lo) * i as f64 / m as f64));
            }
            // Remaining sampling uncertainty: len · (hi − lo) / (2m) ≤ 2.5e-7·len.
            let slack = len * (hi - lo) / (2.0 * m as f64);
            assert!(
                q.distance >= best - slack - 1e-12,
                "{shape:?} below the minimum"
            );
            let excess = q.distance - best;
            let scale = (a - shape.centre()).norm().max((b - shape.centre()).norm())
                + shape.bounding_radius();
            let bound = SEGMENT_QUERY_RELATIVE_ERROR * scale + 1e-12;
            assert!(excess <= bound, "{shape:?} excess {excess} > {bound}");
            worst_excess = worst_excess.max(excess / len.max(1e-9));
            // Self-consistency of the reported pair.
            assert!((0.0..=1.0).contains(&q.t));
            assert!((q.on_segment - (a + (b - a) * q.t)).norm() < 1e-12);
            let pq = shape.point_query(&q.on_segment).unwrap();
            assert!((pq.distance - q.distance).abs() < 1e-12);
            assert!((pq.surface - q.on_obstacle).norm() < 1e-12);
            assert!((q.normal.norm() - 1.0).abs() < 1e-12);
        }
    }
    println!("worst excess per metre of segment over the sampled minimum: {worst_excess:.3e}");
}

#[test]
fn segment_queries_closed_forms() {
    let c = v(0.2, 0.1, -0.3);
    // Sphere: segment through the centre → −r; parallel line at offset 0.5 → 0.5 − r.
    let s = Shape::sphere(c, 0.2).unwrap();
    let q = s.segment_query(&(c - V::x()), &(c + V::x())).unwrap();
    assert!((q.distance + 0.2).abs() < 1e-15 && (q.t - 0.5).abs() < 1e-15);
    let q = s
        .segment_query(&(c + v(-1.0, 0.5, 0.0)), &(c + v(1.0, 0.5, 0.0)))
        .unwrap();
    assert!((q.distance - 0.3).abs() < 1e-15 && (q.normal - V::y()).norm() < 1e-15);
    // Capsule vs a parallel segment overlapping half of it: distance 0.4 − r.
    let cap = Shape::capsule(c, c + v(1.0, 0.0, 0.0), 0.1).unwrap();
    let q = cap
        .segment_query(&(c + v(0.5, 0.0, 0.4)), &(c + v(1.5, 0.0, 0.4)))
        .unwrap();
    assert!((q.distance - 0.3).abs() < 1e-15 && (q.normal - V::z()).norm() < 1e-15);
    // Capsule vs a crossing segment through its axis: −r, normal ⟂ both.
    let q = cap
        .segment_query(&(c + v(0.3, -1.0, 0.0)), &(c + v(0.3, 1.0, 0.0)))
        .unwrap();
    assert!((q.distance + 0.1).abs() < 1e-15 && (q.normal.z.abs() - 1.0).abs() < 1e-15);
    // Collinear segment inside the capsule: −r.
    let q = cap
        .segment_query(&(c + v(0.2, 0.0, 0.0)), &(c + v(0.6, 0.0, 0.0)))
        .unwrap();
    assert!((q.distance + 0.1).abs() < 1e-15 && q.normal.iter().all(|x| x.is_finite()));
    // Zero-length segment = point query.
    let p = c + v(0.3, 0.3, 0.3);
    let q = cap.segment_query(&p, &p).unwrap();
    assert!((q.distance - cap.point_query(&p).unwrap().distance).abs() < 1e-15);
    // Box (1, 2, 3) half extents: segment along z through the centre → −1
    // (deepest point: the centre, nearest face x); parallel to the +y face at
    // height 0.5 → 0.5 (a flat minimum).
    let b = Shape::aabb(c, v(1.0, 2.0, 3.0)).unwrap();
    let q = b
        .segment_query(&(c - v(0.0, 0.0, 5.0)), &(c + v(0.0, 0.0, 5.0)))
        .unwrap();
    assert!((q.distance + 1.0).abs() < 1e-7 * 10.0, "{}", q.distance);
    let q = b
        .segment_query(&(c + v(-0.5, 2.5, -1.0)), &(c + v(0.5, 2.5, 1.0)))
        .unwrap();
    assert!((q.distance - 0.5).abs() < 1e-14 && (q.normal - V::y()).norm() < 1e-14);
    // The paper's cylinder (r 0.075, h 0.15): a vertical segment along its axis
    // is deepest at the centre, −0.075; a horizontal segment 0.1 above the top
    // cap is 0.1 away.
    let cyl = Shape::cylinder_z(v(0.0, 0.7, 0.9), 0.075, 0.15).unwrap();
    let q = cyl
        .segment_query(&v(0.0, 0.7, 0.5), &v(0.0, 0.7, 1.5))
        .unwrap();
    assert!((q.distance + 0.075).abs() < 1e-7, "{}", q.distance);
    let q = cyl
        .segment_query(&v(-1.0, 0.7, 1.075), &v(1.0, 0.7, 1.075))
        .unwrap();
    assert!((q.distance - 0.1).abs() < 1e-14 && (q.normal - V::z()).norm() < 1e-14);
}

/// Segment–segment closest points against brute force, including parallel
/// and degenerate segments.
#[test]
fn segment_segment_params_brute_force() {
    let mut rng = StdRng::seed_from_u64(4);
    for k in 0..400 {
        let p1 = rand_vec(&mut rng, 1.0);
        let mut d1 = rand_vec(&mut rng, 1.0);
        let p2 = rand_vec(&mut rng, 1.0);
        let mut d2 = rand_vec(&mut rng, 1.0);
        match k % 5 {
            1 => d2 = d1 * -0.7,  // parallel
            2 => d1 = V::zeros(), // point vs segment
            3 => d2 = V::zeros(), // segment vs point
            4 => d2 = d1 * 1.3,   // parallel, same direction
            _ => {}
        }
        let (s, t) = segment_segment_params(&p1, &d1, &p2, &d2);
        assert!((0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t));
        let got = ((p1 + d1 * s) - (p2 + d2 * t)).norm();
        // Brute force: for each sample of segment 1, the exact nearest point of segment 2.
        let mut best = f64::MAX;
        let n = 4000;
        for i in 0..=n {
            let x = p1 + d1 * (i as f64 / n as f64);
            let tt = if d2.norm_squared() > 0.0 {
                ((x - p2).dot(&d2) / d2.norm_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            best = best.min((x - (p2 + d2 * tt)).norm());
        }
        assert!(got <= best + 1e-12, "case {k}: {got} > {best}");
        assert!(got >= best - d1.norm() / n as f64 - 1e-12, "case {k}");
    }
}

fn generic_scene<T: Real>() -> Vec<(T, T)> {
    let f = T::lit;
    let v = |x: f64, y: f64, z: f64| Vector3::new(f(x), f(y), f(z));
    let shapes = [
        Shape::sphere(v(-0.3, 0.1, 1.1), f(0.1)).unwrap(),
        Shape::cylinder_z(v(0.0, 0.7, 0.9), f(0.075), f(0.15)).unwrap(),
        Shape::cuboid(
            v(0.2, 0.3, 0.4),
            Rotation3::from_euler_angles(f(0.3), f(0.2), f(-0.4)).into_inner(),
            v(0.1, 0.05, 0.2),
        )
        .unwrap(),
        Shape::capsule(v(0.0, 0.0, 0.5), v(0.2, 0.1, 0.9), f(0.05)).unwrap(),
    ];
    let segs = [
        (v(-0.5, -0.2, 1.0), v(0.4, 0.9, 0.6)),
        (v(0.0, 0.7, 0.5), v(0.0, 0.7, 1.4)),
        (v(0.1, 0.1, 0.1), v(0.1, 0.1, 0.1)),
        (v(-1.0, 0.3, 0.4), v(1.0, 0.3, 0.4)),
    ];
    let mut out = Vec::new();
    for s in &shapes {
        for (a, b) in &segs {
            let q = s.segment_query(a, b).unwrap();
            let p = s.point_query(&((a + b) * f(0.5))).unwrap();
            out.push((q.distance, p.distance));
        }
    }
    out
}

/// f32 gives the f64 answers to single precision.
#[test]
fn f32_matches_f64() {
    let d64 = generic_scene::<f64>();
    let d32 = generic_scene::<f32>();
    for ((a, b), (c, d)) in d64.iter().zip(d32.iter()) {
        assert!((a - *c as f64).abs() < 2e-6, "{a} vs {c}");
        assert!((b - *d as f64).abs() < 2e-6, "{b} vs {d}");
    }
}

#[test]
fn bad_input_gives_errors() {
    let c = v(0.0, 0.0, 0.0);
    let nan = f64::NAN;
    assert_eq!(
        Shape::sphere(v(nan, 0.0, 0.0), 1.0),
        Err(Error::NonFinite("sphere centre"))
    );
    assert!(matches!(Shape::sphere(c, 0.0), Err(Error::OutOfRange(_))));
    assert!(matches!(Shape::sphere(c, -1.0), Err(Error::OutOfRange(_))));
    assert!(matches!(
        Shape::sphere(c, f64::INFINITY),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        Shape::cylinder(c, V::zeros(), 1.0, 1.0),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        Shape::cylinder(c, V::z(), 1.0, 0.0),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        Shape::cylinder_z(c, 1.0, nan),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        Shape::cylinder_z(c, 1.0, -0.1),
        Err(Error::OutOfRange(_))
    ));
    let skew = Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    assert!(matches!(
        Shape::cuboid(c, skew, v(1.0, 1.0, 1.0)),
        Err(Error::OutOfRange(_))
    ));
    let mirror = Matrix3::from_diagonal(&v(1.0, 1.0, -1.0));
    assert!(matches!(
        Shape::cuboid(c, mirror, v(1.0, 1.0, 1.0)),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        Shape::aabb(c, v(1.0, 0.0, 1.0)),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        Shape::capsule(c, v(nan, 0.0, 0.0), 1.0),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        Shape::capsule(c, c, 0.0),
        Err(Error::OutOfRange(_))
    ));
    let s = Shape::sphere(c, 1.0).unwrap();
    assert!(matches!(
        s.point_query(&v(nan, 0.0, 0.0)),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        s.segment_query(&c, &v(0.0, f64::INFINITY, 0.0)),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        Obstacle::new(s, v(nan, 0.0, 0.0)),
        Err(Error::NonFinite(_))
    ));
    let mut o = Obstacle::new(s, v(1.0, 0.0, 0.0)).unwrap();
    assert!(matches!(o.advanced(nan), Err(Error::NonFinite(_))));
    assert!(matches!(
        o.translate(&v(f64::INFINITY, 0.0, 0.0)),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        o.set_velocity(v(0.0, nan, 0.0)),
        Err(Error::NonFinite(_))
    ));
    // Failed calls left the obstacle unchanged.
    assert_eq!(o.shape().centre(), c);
    assert_eq!(*o.velocity(), v(1.0, 0.0, 0.0));
}

#[test]
fn moving_obstacles() {
    let cap = Shape::capsule(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), 0.1).unwrap();
    let o = Obstacle::new(cap, v(0.5, -0.2, 0.1)).unwrap();
    let later = o.advanced(2.0).unwrap();
    match later.shape() {
        Shape::Capsule(c) => {
            assert!((c.a() - v(1.0, -0.4, 0.2)).norm() < 1e-15);
            assert!((c.b() - v(1.0, -0.4, 1.2)).norm() < 1e-15);
        }
        _ => panic!("shape kind changed"),
    }
    // Distances move with the obstacle: querying the shifted point agrees.
    let p = v(0.3, 0.2, 0.5);
    let d0 = o.point_query(&p).unwrap().distance;
    let d1 = later
        .point_query(&(p + v(1.0, -0.4, 0.2)))
        .unwrap()
        .distance;
    assert!((d0 - d1).abs() < 1e-15);
    assert_eq!(*later.velocity(), *o.velocity());
    assert_eq!(later.bounding_radius(), o.bounding_radius());
    assert!((o.bounding_radius() - 0.6).abs() < 1e-15);
    let mut f = Obstacle::fixed(Shape::sphere(p, 0.2).unwrap());
    f.translate(&v(0.0, 0.0, 1.0)).unwrap();
    assert_eq!(f.shape().centre(), p + v(0.0, 0.0, 1.0));
    assert_eq!(*f.velocity(), V::zeros());
}
