//! The certified-motion guard: the sweep bounds hold along sampled motions,
//! conservative advancement never passes the margin (obstacles, the table,
//! self-collision pairs) and stops at it, and a start inside the margin may
//! only move away.
// Joint values rounded to 4 decimals (3.1416 is a joint value, not π).
#![allow(clippy::approx_constant)]

use eapf_core::collision::{
    gen3_capsules, gen3_mounting_table, ArmCapsules, CollisionData, Contact, GEN3_CAPSULE_COUNT,
};
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::motion_guard::{advance, nearest_contact, SweepBounds, CONTACT_TOLERANCE};
use eapf_core::{ArmData, ArmModel, Error};
use nalgebra::{SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

type Q = SVector<f64, 7>;
type V = Vector3<f64>;
const C: usize = GEN3_CAPSULE_COUNT;

struct Arm {
    model: ArmModel<f64, 7>,
    data: ArmData<f64, 7>,
    caps: ArmCapsules<f64, C>,
    cdata: CollisionData<f64, C>,
    bounds: SweepBounds<f64, 7, C>,
}

fn arm() -> Arm {
    let model = gen3();
    let caps = gen3_capsules();
    let bounds = SweepBounds::new(&model, &caps).unwrap();
    Arm {
        model,
        data: ArmData::new(),
        caps,
        cdata: CollisionData::new(),
        bounds,
    }
}

fn nearest(arm: &mut Arm, q: &Q, obstacles: &[Obstacle<f64>]) -> f64 {
    arm.cdata
        .update(&arm.caps, &arm.model, &mut arm.data, q)
        .unwrap();
    nearest_contact(&arm.caps, &arm.cdata, obstacles)
        .unwrap()
        .clearance
}

#[test]
fn sweep_bounds_hold_along_sampled_motions() {
    let mut arm = arm();
    let mut rng = StdRng::seed_from_u64(21);
    for _ in 0..200 {
        let q = Q::from_fn(|_, _| rng.gen_range(-2.0..2.0));
        let scale = [0.01, 0.1, 1.0][rng.gen_range(0..3)];
        let dq = Q::from_fn(|_, _| rng.gen_range(-scale..scale));
        let w0 = arm
            .cdata
            .update(&arm.caps, &arm.model, &mut arm.data, &q)
            .unwrap()
            .to_vec();
        for k in 1..=10 {
            let s = k as f64 / 10.0;
            let w = arm
                .cdata
                .update(&arm.caps, &arm.model, &mut arm.data, &(q + dq * s))
                .unwrap()
                .to_vec();
            for c in 0..C {
                let bound = s * arm.bounds.motion(c, &dq);
                for t in [0.0, 0.3, 0.5, 1.0] {
                    let p0 = w0[c].a + (w0[c].b - w0[c].a) * t;
                    let p = w[c].a + (w[c].b - w[c].a) * t;
                    assert!((p - p0).norm() <= bound + 1e-12, "capsule {c}");
                }
            }
        }
        assert_eq!(arm.bounds.motion(0, &dq), 0.0, "the base does not move");
    }
}

/// Along the certified part of random steps towards obstacles (and the
/// table) no sampled configuration is closer than the margin; a blocked step
/// ends within the contact tolerance of it.
#[test]
fn advancement_never_passes_the_margin() {
    let mut arm = arm();
    let mut rng = StdRng::seed_from_u64(22);
    let mut blocked = 0;
    let mut whole = 0;
    let mut budget = 0;
    let mut evals = 0;
    for trial in 0..120 {
        let margin = [0.0, 0.01, 0.03][trial % 3];
        let q = Q::from_fn(|_, _| rng.gen_range(-1.5..1.5));
        let w = arm
            .cdata
            .update(&arm.caps, &arm.model, &mut arm.data, &q)
            .unwrap()
            .to_vec();
        // A ball near a random capsule, and the table.
        let k = rng.gen_range(2..8);
        let centre = w[k].a
            + V::new(
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            )
            .normalize()
                * rng.gen_range(0.12..0.25);
        let obstacles = [
            Obstacle::fixed(Shape::sphere(centre, 0.05).unwrap()),
            gen3_mounting_table(),
        ];
        let start = nearest(&mut arm, &q, &obstacles);
        if start < margin {
            continue;
        }
        let dq = Q::from_fn(|_, _| rng.gen_range(-1.0..1.0));
        let a = advance(
            &arm.bounds,
            &arm.caps,
            &arm.model,
            &mut arm.data,
            &mut arm.cdata,
            &obstacles,
            &q,
            &dq,
            margin,
        )
        .unwrap();
        assert!(a.fraction >= 0.0 && a.fraction <= 1.0);
        for i in 0..=200 {
            let s = a.fraction * i as f64 / 200.0;
            let c = nearest(&mut arm, &(q + dq * s), &obstacles);
            assert!(
                c >= margin - 1e-12,
                "trial {trial}: {c} < {margin} at s = {s}"
            );
        }
        let end = nearest(&mut arm, &(q + dq * a.fraction), &obstacles);
        assert!((end - a.nearest.clearance).abs() < 1e-12);
        if a.blocked {
            blocked += 1;
            assert!(
                end - margin <= CONTACT_TOLERANCE + 1e-12,
                "blocked at {end}"
            );
            assert!(a.fraction < 1.0);
        } else if a.fraction == 1.0 {
            whole += 1;
        } else {
            budget += 1;
        }
        evals += a.evaluations;
    }
    println!("{blocked} blocked, {whole} whole steps, {budget} cut by the iteration budget, {evals} evaluations");
    assert!(
        blocked >= 8 && whole >= 10,
        "{blocked} blocked, {whole} whole"
    );
}

/// Folding the arm onto itself towards a known self-collision (the bracelet
/// against half arm 2) stops at the margin, reporting that pair.
#[test]
fn a_self_collision_blocks_the_step() {
    let mut arm = arm();
    let witness =
        Q::from_row_slice(&[-0.4607, -1.6944, -1.8533, -2.5700, -3.0147, 2.0900, -3.1416]);
    let q0 = Q::from_row_slice(&[-0.4607, -1.6944, -1.8533, -1.2, -3.0147, 0.5, -3.1416]);
    assert!(nearest(&mut arm, &q0, &[]) > 0.01);
    let a = advance(
        &arm.bounds,
        &arm.caps,
        &arm.model,
        &mut arm.data,
        &mut arm.cdata,
        &[],
        &q0,
        &(witness - q0),
        0.005,
    )
    .unwrap();
    assert!(a.blocked && a.fraction > 0.1 && a.fraction < 1.0, "{a:?}");
    assert!(
        matches!(a.nearest.contact, Some(Contact::SelfPair { .. })),
        "{a:?}"
    );
    assert!((a.nearest.clearance - 0.005).abs() <= CONTACT_TOLERANCE + 1e-12);
}

#[test]
fn inside_the_margin_only_moving_away_is_allowed() {
    let mut arm = arm();
    let q = Q::zeros();
    let w = arm
        .cdata
        .update(&arm.caps, &arm.model, &mut arm.data, &q)
        .unwrap()
        .to_vec();
    // A ball touching the forearm capsule from +x at q = 0.
    let p = (w[4].a + w[4].b) * 0.5 + V::x() * (w[4].radius + 0.05 + 0.002);
    let obstacles = [Obstacle::fixed(Shape::sphere(p, 0.05).unwrap())];
    let margin = 0.01;
    assert!(nearest(&mut arm, &q, &obstacles) < margin);
    let toward = Q::from_row_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mut step = toward;
    // Joint 1 turns the forearm about the vertical: pick the sign that moves it away.
    step[0] = 0.05;
    let c_plus = nearest(&mut arm, &(q + step), &obstacles);
    step[0] = -0.05;
    let c_minus = nearest(&mut arm, &(q + step), &obstacles);
    let (away, closer) = if c_plus > c_minus {
        (0.05, -0.05)
    } else {
        (-0.05, 0.05)
    };
    for (dq0, allowed) in [(away, true), (closer, false)] {
        let mut dq = Q::zeros();
        dq[1] = 0.0;
        dq[0] = dq0;
        // Joint 2 tilts the arm towards +x or −x as well; keep to joint 1.
        let a = advance(
            &arm.bounds,
            &arm.caps,
            &arm.model,
            &mut arm.data,
            &mut arm.cdata,
            &obstacles,
            &q,
            &dq,
            margin,
        )
        .unwrap();
        if allowed {
            assert_eq!(a.fraction, 1.0);
        } else {
            assert!(a.fraction == 0.0 && a.blocked);
        }
    }
    assert!(matches!(
        advance(
            &arm.bounds,
            &arm.caps,
            &arm.model,
            &mut arm.data,
            &mut arm.cdata,
            &obstacles,
            &q,
            &Q::from_element(f64::NAN),
            margin,
        ),
        Err(Error::NonFinite(_))
    ));
}
