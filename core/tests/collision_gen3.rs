//! The Gen3 as capsules: placement against Pinocchio's joint origins,
//! clearances against brute force, the paper's scene, the Jacobian interface
//! the planner uses, and bad input.

use eapf_core::collision::{
    arm_clearance, gen3_capsules, ArmCapsules, Attachment, CollisionData, LinkCapsule,
    PairClearance, GEN3_CAPSULE_COUNT, GEN3_CAPSULE_FIT,
};
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::point_jacobian_world;
use eapf_core::{ArmData, Error};
use nalgebra::{Rotation3, SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde_json::Value;

type V = Vector3<f64>;
type Q = SVector<f64, 7>;
const C: usize = GEN3_CAPSULE_COUNT;

fn v(x: f64, y: f64, z: f64) -> V {
    V::new(x, y, z)
}

fn load() -> Value {
    serde_json::from_str(include_str!("data/gen3_reference.json")).expect("reference JSON")
}

fn vec3(x: &Value) -> V {
    v(
        x[0].as_f64().unwrap(),
        x[1].as_f64().unwrap(),
        x[2].as_f64().unwrap(),
    )
}

fn qvec(x: &Value) -> Q {
    Q::from_iterator(x.as_array().unwrap().iter().map(|e| e.as_f64().unwrap()))
}

/// The paper's obstacles (Section V): cylinder r 0.075 h 0.15 at (0, 0.7, 0.9)
/// (centred, axis z), spheres r 0.1 at (0, 0.3, 1.0) and (−0.3, 0.1, 1.1).
fn paper_scene() -> [Obstacle<f64>; 3] {
    [
        Obstacle::fixed(Shape::cylinder_z(v(0.0, 0.7, 0.9), 0.075, 0.15).unwrap()),
        Obstacle::fixed(Shape::sphere(v(0.0, 0.3, 1.0), 0.1).unwrap()),
        Obstacle::fixed(Shape::sphere(v(-0.3, 0.1, 1.1), 0.1).unwrap()),
    ]
}

const Q_GOAL: [f64; 7] = [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4];

struct Arm {
    model: eapf_core::ArmModel<f64, 7>,
    data: ArmData<f64, 7>,
    caps: ArmCapsules<f64, C>,
    cdata: CollisionData<f64, C>,
}

fn arm() -> Arm {
    Arm {
        model: gen3(),
        data: ArmData::new(),
        caps: gen3_capsules(),
        cdata: CollisionData::new(),
    }
}

fn all_pairs(arm: &mut Arm, q: &Q, obstacles: &[Obstacle<f64>]) -> Vec<PairClearance<f64>> {
    arm.cdata
        .update(&arm.caps, &arm.model, &mut arm.data, q)
        .unwrap();
    let mut out = Vec::new();
    arm.cdata
        .for_each_pair(obstacles, |p| out.push(*p))
        .unwrap();
    out
}

/// Capsules are the fitted ones (`GEN3_CAPSULE_FIT`) placed by their link's
/// DH frame, whose origin is Pinocchio's (`mdh_frame_origins_world`), and the
/// end-effector point is Pinocchio's end effector, at q = 0, the goal and the
/// ten random cases. (Containment of Kinova's meshes: `capsule_fit.rs`.)
#[test]
fn gen3_capsules_are_the_fit_on_the_dh_frames() {
    let refd = load();
    let mut arm = arm();
    assert_eq!(arm.caps.capsules().len(), 9);
    let mut cases: Vec<&Value> = refd["cases"].as_array().unwrap().iter().collect();
    cases.push(&refd["named_cases"]["zero"]);
    cases.push(&refd["named_cases"]["goal"]);
    for case in cases {
        let q = qvec(&case["q"]);
        let dh_origins: Vec<V> = case["mdh_frame_origins_world"]
            .as_array()
            .unwrap()
            .iter()
            .map(vec3)
            .collect();
        let t = &case["T_base_ee"];
        let ee = v(
            t[0][3].as_f64().unwrap(),
            t[1][3].as_f64().unwrap(),
            t[2][3].as_f64().unwrap(),
        );
        let w = arm
            .cdata
            .update(&arm.caps, &arm.model, &mut arm.data, &q)
            .unwrap()
            .to_vec();
        for (k, (a, b, r)) in GEN3_CAPSULE_FIT.iter().enumerate() {
            let pose = if k == 0 {
                *arm.model.base()
            } else {
                let p = *arm.data.link_pose(k - 1).unwrap();
                assert!((p.pos - dh_origins[k - 1]).norm() < 1e-12, "DH frame {k}");
                p
            };
            assert!((w[k].a - pose.transform_point(&vec3_of(a))).norm() < 1e-12);
            assert!((w[k].b - pose.transform_point(&vec3_of(b))).norm() < 1e-12);
            assert_eq!(w[k].radius, *r);
        }
        assert!((w[8].a - ee).norm() < 1e-12 && (w[8].b - ee).norm() < 1e-12);
        assert_eq!(w[8].radius, 0.0);
        assert_eq!(w[0].attachment, Attachment::Base);
        for (k, cap) in w.iter().enumerate().skip(1) {
            assert_eq!(cap.attachment, Attachment::Link((k - 1).min(6)));
        }
    }
}

fn vec3_of(p: &[f64; 3]) -> V {
    v(p[0], p[1], p[2])
}

/// Clearance against a brute force independent of the geometry module:
/// dense samples of each capsule axis against dense samples of the obstacle
/// surface (distance minus the capsule radius), for random configurations
/// and random spheres, cylinders and boxes near the arm.
#[test]
fn clearance_matches_brute_force_surface_sampling() {
    let mut rng = StdRng::seed_from_u64(11);
    let mut arm = arm();
    let mut checked = 0;
    for trial in 0..6 {
        let q = Q::from_fn(|_, _| rng.gen_range(-2.0..2.0));
        arm.cdata
            .update(&arm.caps, &arm.model, &mut arm.data, &q)
            .unwrap();
        let wc = arm.cdata.world_capsules().to_vec();
        // An obstacle near a random point of the arm.
        let k = rng.gen_range(1..8);
        let near = wc[k].a + (wc[k].b - wc[k].a) * rng.gen_range(0.0..1.0);
        let centre = near
            + v(
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            )
            .normalize()
                * rng.gen_range(0.15..0.3);
        let shape = match trial % 3 {
            0 => Shape::sphere(centre, 0.08),
            1 => Shape::cylinder(centre, v(0.3, -0.2, 1.0), 0.05, 0.06),
            _ => Shape::cuboid(
                centre,
                *Rotation3::from_euler_angles(0.4, -0.7, 0.2).matrix(),
                v(0.04, 0.06, 0.08),
            ),
        }
        .unwrap();
        let obstacle = [Obstacle::fixed(shape)];
        // Obstacle surface samples, spacing ≤ 4 mm.
        let spacing = 0.004;
        let surf = sample_surface(&shape, spacing);
        let mut pairs = Vec::new();
        arm.cdata
            .for_each_pair(&obstacle, |p| pairs.push(*p))
            .unwrap();
        for p in pairs
            .iter()
            .filter(|p| p.clearance > 0.0 && p.clearance < 0.3)
        {
            let w = &wc[p.capsule];
            let n = 150;
            let mut best = f64::MAX;
            for i in 0..=n {
                let x = w.a + (w.b - w.a) * (i as f64 / n as f64);
                for s in &surf {
                    best = best.min((x - s).norm_squared());
                }
            }
            let brute = best.sqrt() - w.radius;
            let len = (w.b - w.a).norm();
            assert!(
                brute >= p.clearance - 1e-9 && brute <= p.clearance + spacing + len / n as f64,
                "capsule {} vs {shape:?}: {} vs brute {brute}",
                p.capsule,
                p.clearance
            );
            // The reported points realise the reported distance.
            assert!(((p.on_axis - p.on_obstacle).norm() - w.radius - p.clearance).abs() < 1e-9);
            assert!(((p.on_arm - p.on_obstacle).norm() - p.clearance).abs() < 1e-9);
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} pairs checked");
}

fn sample_surface(s: &Shape<f64>, h: f64) -> Vec<V> {
    let mut out = Vec::new();
    let tau = 2.0 * std::f64::consts::PI;
    match s {
        Shape::Sphere(x) => {
            let n = (2.0 * tau * x.radius().powi(2) / (h * h)) as usize + 50;
            let ga = std::f64::consts::PI * (3.0 - 5f64.sqrt());
            for i in 0..n {
                let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
                let r = (1.0 - z * z).sqrt();
                let th = ga * i as f64;
                out.push(x.centre() + v(r * th.cos(), r * th.sin(), z) * x.radius());
            }
        }
        Shape::Cylinder(x) => {
            let u = *x.axis();
            let p1 = u.cross(&V::x()).normalize();
            let p2 = u.cross(&p1);
            let (r, hh) = (x.radius(), x.half_height());
            let na = (tau * r / h) as usize + 8;
            for i in 0..na {
                let th = tau * i as f64 / na as f64;
                let e = p1 * th.cos() + p2 * th.sin();
                let nz = (2.0 * hh / h) as usize + 2;
                for j in 0..=nz {
                    out.push(x.centre() + u * (-hh + 2.0 * hh * j as f64 / nz as f64) + e * r);
                }
                let nr = (r / h) as usize + 2;
                for j in 0..=nr {
                    let rr = r * j as f64 / nr as f64;
                    out.push(x.centre() + u * hh + e * rr);
                    out.push(x.centre() - u * hh + e * rr);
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
        Shape::Capsule(_) | Shape::HalfSpace(_) => unreachable!("not sampled here"),
    }
    out
}

/// The paper's scene: free at q = 0 and at the goal; the end-effector figures
/// of `shared/notes/e-apf-analysis.md` (arm axis ~0.22 m from both spheres at
/// the start, end effector ~0.25 m from the cylinder at the goal).
#[test]
fn paper_scene_start_and_goal_are_free() {
    let obstacles = paper_scene();
    let mut arm = arm();
    for q in [Q::zeros(), Q::from_row_slice(&Q_GOAL)] {
        let rep = arm_clearance(
            &arm.caps,
            &arm.model,
            &mut arm.data,
            &mut arm.cdata,
            &q,
            &obstacles,
        )
        .unwrap()
        .unwrap();
        assert!(!rep.colliding && rep.min.clearance > 0.0, "{rep:?}");
        assert!(!arm.cdata.in_collision(&obstacles).unwrap());
        // Closed form for the end-effector point against each sphere.
        let ee = arm.data.ee_pose().pos;
        let pairs = all_pairs(&mut arm, &q, &obstacles);
        for p in pairs.iter().filter(|p| p.capsule == 8 && p.obstacle > 0) {
            let Shape::Sphere(s) = obstacles[p.obstacle].shape() else {
                unreachable!()
            };
            let exact = (ee - s.centre()).norm() - s.radius();
            assert!((p.clearance - exact).abs() < 1e-14);
        }
    }
    // Start: the arm's axis to both spheres' surfaces is about 0.22 m (notes);
    // capsule clearance = axis distance − capsule radius.
    let pairs = all_pairs(&mut arm, &Q::zeros(), &obstacles);
    for o in [1, 2] {
        let axis = pairs
            .iter()
            .filter(|p| p.obstacle == o)
            .map(|p| p.clearance + arm.caps.capsules()[p.capsule].radius())
            .fold(f64::MAX, f64::min);
        assert!(
            (axis - 0.22).abs() < 0.01,
            "sphere {o}: axis distance {axis}"
        );
    }
    // Goal: end effector to the cylinder's surface about 0.25 m (notes). With
    // the centred-cylinder reading the EE is below the bottom cap, radially
    // just outside the radius: distance = hypot(z gap, radial gap).
    let pairs = all_pairs(&mut arm, &Q::from_row_slice(&Q_GOAL), &obstacles);
    let ee_cyl = pairs
        .iter()
        .find(|p| p.capsule == 8 && p.obstacle == 0)
        .unwrap();
    let ee = arm.data.ee_pose().pos;
    let radial = (ee.x * ee.x + (ee.y - 0.7) * (ee.y - 0.7)).sqrt() - 0.075;
    let below = 0.825 - ee.z;
    assert!(radial > 0.0 && below > 0.0);
    assert!((ee_cyl.clearance - radial.hypot(below)).abs() < 1e-12);
    assert!(
        (ee_cyl.clearance - 0.25).abs() < 0.01,
        "{}",
        ee_cyl.clearance
    );
}

/// Along q = s·q_goal the end effector enters the sphere at (−0.3, 0.1, 1.1)
/// by about 6 cm near s ≈ 0.3 (notes): the collision flag must be raised there
/// and the deepest end-effector penetration must be about 6 cm.
#[test]
fn paper_scene_straight_line_collides_near_s_0_3() {
    let obstacles = paper_scene();
    let mut arm = arm();
    let goal = Q::from_row_slice(&Q_GOAL);
    let mut first = None;
    let mut last = None;
    let mut deepest = (0.0, f64::MAX);
    for i in 0..=100 {
        let s = i as f64 / 100.0;
        let q = goal * s;
        let rep = arm_clearance(
            &arm.caps,
            &arm.model,
            &mut arm.data,
            &mut arm.cdata,
            &q,
            &obstacles,
        )
        .unwrap()
        .unwrap();
        assert_eq!(rep.colliding, arm.cdata.in_collision(&obstacles).unwrap());
        if rep.colliding {
            first.get_or_insert(s);
            last = Some(s);
        }
        let ee = arm.cdata.pair(8, 2, &obstacles[2]).unwrap();
        if ee.clearance < deepest.1 {
            deepest = (s, ee.clearance);
        }
    }
    let (first, last) = (first.unwrap(), last.unwrap());
    println!("collision for s in [{first}, {last}], deepest EE penetration {deepest:?}");
    assert!(first > 0.1 && first < 0.3, "first collision at s = {first}");
    assert!(last > 0.3 && last < 0.5, "last collision at s = {last}");
    assert!(
        (deepest.0 - 0.3).abs() <= 0.03,
        "deepest at s = {}",
        deepest.0
    );
    assert!((deepest.1 + 0.06).abs() < 0.01, "EE depth {}", deepest.1);
    // At s = 0.3 the colliding pair involves the sphere at (−0.3, 0.1, 1.1).
    let q = goal * 0.3;
    let rep = arm_clearance(
        &arm.caps,
        &arm.model,
        &mut arm.data,
        &mut arm.cdata,
        &q,
        &obstacles,
    )
    .unwrap()
    .unwrap();
    assert!(rep.colliding && rep.min.obstacle == 2);
    assert!(matches!(
        rep.min.attachment,
        Attachment::Link(6) | Attachment::Link(5)
    ));
}

/// A known colliding configuration: a small ball 5 cm from the middle of the
/// half-arm-2 capsule's axis, perpendicular to it.
#[test]
fn ball_at_the_half_arm_collides() {
    let mut arm = arm();
    let q = Q::from_row_slice(&[0.3, 0.5, -0.2, 1.2, 0.0, 0.4, 0.0]);
    arm.cdata
        .update(&arm.caps, &arm.model, &mut arm.data, &q)
        .unwrap();
    let cap = arm.cdata.world_capsules()[3];
    let mid = (cap.a + cap.b) * 0.5;
    let side = (cap.b - cap.a).cross(&V::x()).normalize();
    let obstacles = [Obstacle::fixed(
        Shape::sphere(mid + side * 0.05, 0.03).unwrap(),
    )];
    let rep = arm.cdata.clearance(&obstacles).unwrap().unwrap();
    assert!(rep.colliding);
    assert_eq!(rep.min.capsule, 3);
    // Centre 0.05 from the axis point: depth = capsule radius + 0.03 − 0.05.
    let expected = 0.05 - 0.03 - cap.radius;
    assert!(
        (rep.min.clearance - expected).abs() < 1e-9,
        "{} vs {expected}",
        rep.min.clearance
    );
    assert!(arm.cdata.in_collision(&obstacles).unwrap());
    // No obstacles: no report, no collision.
    assert!(arm.cdata.clearance(&[]).unwrap().is_none());
    assert!(!arm.cdata.in_collision(&[]).unwrap());
}

/// The planner's interface: the clearance gradient is nᵀ·J(on_arm) for the
/// capsule's link (envelope theorem), checked by central differences.
#[test]
fn clearance_gradient_is_normal_times_point_jacobian() {
    let mut rng = StdRng::seed_from_u64(12);
    let mut arm = arm();
    let obstacles = [
        Obstacle::fixed(Shape::sphere(v(0.25, 0.2, 0.8), 0.1).unwrap()),
        Obstacle::fixed(Shape::capsule(v(-0.3, 0.2, 0.3), v(-0.3, -0.2, 0.9), 0.05).unwrap()),
    ];
    let mut checked = 0;
    for _ in 0..10 {
        let q = Q::from_fn(|_, _| rng.gen_range(-1.5..1.5));
        let pairs = all_pairs(&mut arm, &q, &obstacles);
        for p in &pairs {
            let Some(link) = p.attachment.link() else {
                continue;
            };
            // Skip pairs whose nearest arm point is an axis end (kinks) or penetrating.
            if p.clearance <= 0.0 || p.t < 1e-3 || p.t > 1.0 - 1e-3 {
                continue;
            }
            let j = point_jacobian_world(&arm.model, &mut arm.data, &q, link, &p.on_arm).unwrap();
            let grad = j.transpose() * p.normal;
            let h = 1e-6;
            for i in 0..7 {
                let mut qp = q;
                qp[i] += h;
                let mut qm = q;
                qm[i] -= h;
                let cp = arm_pair(&mut arm, &qp, p.capsule, &obstacles, p.obstacle);
                let cm = arm_pair(&mut arm, &qm, p.capsule, &obstacles, p.obstacle);
                let fd = (cp - cm) / (2.0 * h);
                assert!(
                    (fd - grad[i]).abs() < 1e-6,
                    "joint {i}: fd {fd} vs {}",
                    grad[i]
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} pairs checked");
}

fn arm_pair(arm: &mut Arm, q: &Q, capsule: usize, obs: &[Obstacle<f64>], o: usize) -> f64 {
    arm.cdata
        .update(&arm.caps, &arm.model, &mut arm.data, q)
        .unwrap();
    arm.cdata.pair(capsule, o, &obs[o]).unwrap().clearance
}

/// The cut-off query reports every pair at or below the cut-off.
#[test]
fn cutoff_query_keeps_every_near_pair() {
    let mut rng = StdRng::seed_from_u64(13);
    let mut arm = arm();
    let obstacles = paper_scene();
    for _ in 0..30 {
        let q = Q::from_fn(|_, _| rng.gen_range(-2.0..2.0));
        let all = all_pairs(&mut arm, &q, &obstacles);
        for cutoff in [-0.02, 0.0, 0.1, 0.4] {
            let mut near = Vec::new();
            arm.cdata
                .for_each_pair_within(&obstacles, cutoff, |p| near.push(*p))
                .unwrap();
            for p in all.iter().filter(|p| p.clearance <= cutoff) {
                assert!(
                    near.iter().any(|n| n == p),
                    "pair {p:?} dropped at {cutoff}"
                );
            }
            assert!(near.len() <= all.len());
        }
    }
    assert!(matches!(
        arm.cdata.for_each_pair_within(&obstacles, f64::NAN, |_| {}),
        Err(Error::NonFinite(_))
    ));
}

/// f32 arm: the paper-scene figures agree with f64 to single precision.
#[test]
fn f32_arm_matches_f64() {
    let obstacles64 = paper_scene();
    let obstacles32 = [
        Obstacle::fixed(Shape::cylinder_z(Vector3::new(0.0f32, 0.7, 0.9), 0.075, 0.15).unwrap()),
        Obstacle::fixed(Shape::sphere(Vector3::new(0.0f32, 0.3, 1.0), 0.1).unwrap()),
        Obstacle::fixed(Shape::sphere(Vector3::new(-0.3f32, 0.1, 1.1), 0.1).unwrap()),
    ];
    let mut arm = arm();
    let model32 = gen3::<f32>();
    let mut data32 = ArmData::<f32, 7>::new();
    let caps32 = gen3_capsules::<f32>();
    let mut cdata32 = CollisionData::<f32, C>::new();
    for s in [0.0, 0.3, 0.65, 1.0] {
        let q = Q::from_row_slice(&Q_GOAL) * s;
        let q32 = q.map(|x| x as f32);
        let p64 = all_pairs(&mut arm, &q, &obstacles64);
        cdata32
            .update(&caps32, &model32, &mut data32, &q32)
            .unwrap();
        let mut p32 = Vec::new();
        cdata32
            .for_each_pair(&obstacles32, |p| p32.push(*p))
            .unwrap();
        assert_eq!(p32.len(), p64.len());
        for (a, b) in p64.iter().zip(p32.iter()) {
            assert!(
                (a.clearance - b.clearance as f64).abs() < 1e-5,
                "{a:?} {b:?}"
            );
        }
    }
}

#[test]
fn bad_input_gives_errors() {
    let mut arm = arm();
    let mut q = Q::zeros();
    q[3] = f64::NAN;
    assert!(matches!(
        arm.cdata.update(&arm.caps, &arm.model, &mut arm.data, &q),
        Err(Error::NonFinite(_))
    ));
    assert!(arm.cdata.world_capsules().is_empty());
    assert!(matches!(
        arm.cdata.pair(0, 0, &paper_scene()[0]),
        Err(Error::OutOfRange(_))
    ));
    // A capsule on a link the model does not have.
    let mut caps = ArmCapsules::<f64, 2>::new();
    caps.push(LinkCapsule::new(Attachment::Link(7), V::zeros(), V::z(), 0.05, "x").unwrap())
        .unwrap();
    assert!(matches!(
        caps.check_model(&arm.model),
        Err(Error::OutOfRange(_))
    ));
    let mut cd = CollisionData::<f64, 2>::new();
    assert!(matches!(
        cd.update(&caps, &arm.model, &mut arm.data, &Q::zeros()),
        Err(Error::OutOfRange(_))
    ));
    assert!(cd.world_capsules().is_empty());
    // Capacity, radius and endpoint validation.
    caps.push(LinkCapsule::new(Attachment::Base, V::zeros(), V::z(), 0.0, "y").unwrap())
        .unwrap();
    let extra = LinkCapsule::new(Attachment::Base, V::zeros(), V::z(), 0.1, "z").unwrap();
    assert_eq!(
        caps.push(extra),
        Err(Error::CapacityExceeded("arm capsules"))
    );
    assert!(matches!(
        LinkCapsule::new(Attachment::Base, V::zeros(), V::z(), -0.1, "n"),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        LinkCapsule::new(Attachment::Base, v(f64::NAN, 0.0, 0.0), V::z(), 0.1, "n"),
        Err(Error::NonFinite(_))
    ));
    assert!(gen3_capsules::<f64>().check_model(&arm.model).is_ok());
}
