//! Self-collision: the capsule–capsule clearance against brute force, its
//! gradient (the planner's interface), the pair list's validation, and the
//! Gen3 list (every listed pair can collide, no left-out pair does).
// Joint values rounded to 4 decimals (3.1416 is a joint limit or a witness, not π).
#![allow(clippy::approx_constant)]

use eapf_core::collision::{
    gen3_capsules, Attachment, CollisionData, WorldCapsule, GEN3_CAPSULE_COUNT,
    GEN3_SELF_COLLISION_PAIRS,
};
use eapf_core::gen3::gen3;
use eapf_core::kinematics::point_jacobian_world;
use eapf_core::self_collision::{capsule_pair_clearance, SelfCollisionPairs, MAX_SELF_PAIRS};
use eapf_core::{ArmData, Error};
use nalgebra::{SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

type V = Vector3<f64>;
type Q = SVector<f64, 7>;
const C: usize = GEN3_CAPSULE_COUNT;

/// Witness configurations (rad) of the listed Gen3 pairs, one each, in list
/// order: the minimisers found by `scripts/self_collision_pairs.py`, where
/// the pair's capsules overlap.
const WITNESSES: [[f64; 7]; 8] = [
    [3.1060, 2.2400, -0.1824, 2.4483, -3.1416, 1.3423, -1.7618],
    [2.3524, -2.1048, 0.2760, -2.5349, 1.4336, 0.6207, 0.7307],
    [0.9337, -1.7689, 2.9195, 2.4453, -2.4209, -0.5589, 2.1481],
    [1.5898, 2.2400, -0.2300, 2.5700, -0.0572, 1.3431, 2.1551],
    [1.6384, 2.1024, -0.0393, 2.5699, -0.1623, 1.2589, -1.7619],
    [2.6950, -0.1380, 1.4960, 2.5700, -0.0897, 2.0820, -1.0741],
    [-2.3646, 0.6598, -1.4959, -2.5700, 0.0893, -2.0820, 1.5184],
    [-0.4607, -1.6944, -1.8533, -2.5700, -3.0147, 2.0900, -3.1416],
];

fn random_point(rng: &mut StdRng) -> V {
    V::new(
        rng.gen_range(-0.3..0.3),
        rng.gen_range(-0.3..0.3),
        rng.gen_range(-0.3..0.3),
    )
}

fn world(a: V, b: V, radius: f64) -> WorldCapsule<f64> {
    WorldCapsule {
        attachment: Attachment::Base,
        a,
        b,
        radius,
    }
}

#[test]
fn capsule_pair_clearance_matches_brute_force() {
    let mut rng = StdRng::seed_from_u64(5);
    for k in 0..100 {
        let a = world(
            random_point(&mut rng),
            random_point(&mut rng),
            rng.gen_range(0.0..0.06),
        );
        let mut b = world(
            random_point(&mut rng),
            random_point(&mut rng),
            rng.gen_range(0.0..0.06),
        );
        if k % 10 == 0 {
            b.b = b.a + (a.b - a.a) * 0.7; // parallel axes
        }
        if k % 25 == 3 {
            b.b = b.a; // a ball
        }
        let c = capsule_pair_clearance((1, &a), (4, &b)).unwrap();
        let n = 200;
        let mut best = f64::INFINITY;
        for i in 0..=n {
            let p = a.a + (a.b - a.a) * (i as f64 / n as f64);
            for j in 0..=n {
                let q = b.a + (b.b - b.a) * (j as f64 / n as f64);
                best = best.min((p - q).norm());
            }
        }
        let brute = best - a.radius - b.radius;
        let h = ((a.b - a.a).norm() + (b.b - b.a).norm()) / n as f64;
        assert!(
            c.clearance <= brute + 1e-12 && c.clearance >= brute - h,
            "{} vs brute {brute}",
            c.clearance
        );
        // The reported points realise the distance; the normal points from
        // the second towards the first.
        let gap = c.on_first_axis - c.on_second_axis;
        assert!((gap.norm() - a.radius - b.radius - c.clearance).abs() < 1e-12);
        assert!((c.normal.norm() - 1.0).abs() < 1e-12);
        if gap.norm() > 1e-9 {
            assert!((gap.normalize() - c.normal).norm() < 1e-9);
        }
        assert_eq!((c.first, c.second), (1, 4));
    }
}

#[test]
fn pair_lists_are_validated() {
    let mut p = SelfCollisionPairs::new();
    assert_eq!(
        p.push(3, 3),
        Err(Error::OutOfRange("self-collision pair of one capsule"))
    );
    p.push(5, 2).unwrap();
    assert_eq!(
        p.push(2, 5),
        Err(Error::OutOfRange("self-collision pair listed twice"))
    );
    assert_eq!((p.pairs()[0].first, p.pairs()[0].second), (2, 5));
    assert!(p.contains(5, 2) && !p.contains(2, 4));
    assert!(p.check_count(6).is_ok());
    assert!(matches!(p.check_count(5), Err(Error::OutOfRange(_))));
    let mut caps = eapf_core::collision::ArmCapsules::<f64, 3>::new();
    assert!(matches!(caps.set_self_pairs(p), Err(Error::OutOfRange(_))));
    let mut full = SelfCollisionPairs::new();
    let mut k = 0;
    'fill: for i in 0..20 {
        for j in i + 1..20 {
            if k == MAX_SELF_PAIRS {
                assert_eq!(
                    full.push(i, j),
                    Err(Error::CapacityExceeded("self-collision pairs"))
                );
                break 'fill;
            }
            full.push(i, j).unwrap();
            k += 1;
        }
    }
}

struct Arm {
    model: eapf_core::ArmModel<f64, 7>,
    data: ArmData<f64, 7>,
    caps: eapf_core::collision::ArmCapsules<f64, C>,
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

/// Clearance of every non-adjacent pair of capsules 0…7 (listed or not).
fn all_non_adjacent(arm: &mut Arm, q: &Q) -> Vec<((usize, usize), f64)> {
    let w = arm
        .cdata
        .update(&arm.caps, &arm.model, &mut arm.data, q)
        .unwrap()
        .to_vec();
    let mut out = Vec::new();
    for i in 0..8 {
        for j in i + 2..8 {
            let c = capsule_pair_clearance((i, &w[i]), (j, &w[j])).unwrap();
            out.push(((i, j), c.clearance));
        }
    }
    out
}

#[test]
fn gen3_list_holds_exactly_the_pairs_that_can_collide() {
    let mut arm = arm();
    let listed: Vec<(usize, usize)> = GEN3_SELF_COLLISION_PAIRS.to_vec();
    assert_eq!(arm.caps.self_pairs().pairs().len(), listed.len());
    for (p, l) in arm.caps.self_pairs().pairs().iter().zip(&listed) {
        assert_eq!((p.first, p.second), *l);
        assert!(
            l.1 >= l.0 + 2 && l.1 < 8,
            "adjacent or end-effector pair {l:?}"
        );
    }
    // Each listed pair overlaps at its witness, within the joint limits.
    for (k, w) in WITNESSES.iter().enumerate() {
        let q = Q::from_row_slice(w);
        assert!(arm.model.within_position_limits(&q));
        let (i, j) = listed[k];
        let c = all_non_adjacent(&mut arm, &q)
            .into_iter()
            .find(|(p, _)| *p == (i, j))
            .unwrap()
            .1;
        assert!(c < 0.0, "pair {i}-{j}: {c} at its witness");
        // The planner's view: the same pair is reported by the pair query.
        arm.cdata
            .update(&arm.caps, &arm.model, &mut arm.data, &q)
            .unwrap();
        let mut seen = None;
        arm.cdata
            .for_each_self_pair(&arm.caps, |p| {
                if p.pair == k {
                    seen = Some(p.clearance)
                }
            })
            .unwrap();
        assert_eq!(seen, Some(c));
    }
    // No left-out pair overlaps anywhere in 20 000 random configurations
    // within the limits, and none at the zero pose.
    let mut rng = StdRng::seed_from_u64(6);
    let lim = [3.1416, 2.24, 3.1416, 2.57, 3.1416, 2.09, 3.1416];
    let mut smallest = f64::INFINITY;
    for n in 0..20_000 {
        let q = if n == 0 {
            Q::zeros()
        } else {
            Q::from_fn(|i, _| rng.gen_range(-lim[i]..lim[i]))
        };
        for (p, c) in all_non_adjacent(&mut arm, &q) {
            if n == 0 {
                assert!(c > 0.0, "pair {p:?} overlaps at the zero pose");
            }
            if !listed.contains(&p) {
                smallest = smallest.min(c);
                assert!(c > 0.0, "left-out pair {p:?}: {c} at {q:?}");
            }
        }
    }
    println!("smallest left-out clearance on the samples: {smallest:.4} m");
}

/// The planner's interface: the self clearance's gradient is
/// `nᵀ (J_first(p_1) − J_second(p_2))` with the points on the two axes.
#[test]
fn self_clearance_gradient_is_the_normal_times_the_relative_jacobian() {
    let mut arm = arm();
    let mut rng = StdRng::seed_from_u64(7);
    let mut checked = 0;
    for _ in 0..40 {
        let q = Q::from_fn(|_, _| rng.gen_range(-2.0..2.0));
        arm.cdata
            .update(&arm.caps, &arm.model, &mut arm.data, &q)
            .unwrap();
        let mut pairs = Vec::new();
        arm.cdata
            .for_each_self_pair(&arm.caps, |p| pairs.push(*p))
            .unwrap();
        for p in pairs
            .iter()
            .filter(|p| p.clearance > 0.0 && p.clearance < 0.3)
        {
            let jac = |arm: &mut Arm, att: Attachment, x: &V| match att.link() {
                Some(l) => point_jacobian_world(&arm.model, &mut arm.data, &q, l, x).unwrap(),
                None => nalgebra::SMatrix::<f64, 3, 7>::zeros(),
            };
            let j1 = jac(&mut arm, p.first_attachment, &p.on_first_axis);
            let j2 = jac(&mut arm, p.second_attachment, &p.on_second_axis);
            let grad = (j1 - j2).transpose() * p.normal;
            for i in 0..7 {
                let h = 1e-6;
                let eval = |arm: &mut Arm, x: f64| {
                    let mut qq = q;
                    qq[i] += x;
                    arm.cdata
                        .update(&arm.caps, &arm.model, &mut arm.data, &qq)
                        .unwrap();
                    arm.cdata.self_clearance(&arm.caps).unwrap();
                    let mut c = 0.0;
                    arm.cdata
                        .for_each_self_pair(&arm.caps, |r| {
                            if r.pair == p.pair {
                                c = r.clearance
                            }
                        })
                        .unwrap();
                    c
                };
                let fd = (eval(&mut arm, h) - eval(&mut arm, -h)) / (2.0 * h);
                assert!(
                    (fd - grad[i]).abs() < 1e-6,
                    "joint {i}: {fd} vs {}",
                    grad[i]
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} pairs checked");
}
