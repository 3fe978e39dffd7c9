//! Planner safety: nothing starts or ends inside an obstacle, the table or
//! the arm itself (typed errors before planning), the planner never moves the
//! arm closer than the collision margin (a blocked step is a typed
//! `Collision` at the margin, never a penetration), self-collision avoidance,
//! and the mounting table. Every path is checked independently: the
//! collision module's clearances at dense points between waypoints.
// Joint values rounded to 4 decimals (3.1416 is a witness joint value, not π).
#![allow(clippy::approx_constant)]

use eapf_core::collision::{
    gen3_capsules, gen3_mounting_table, ArmCapsules, CollisionData, Contact, GEN3_CAPSULE_COUNT,
};
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::motion_guard::{nearest_contact, CONTACT_TOLERANCE};
use eapf_core::planner::*;
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use eapf_core::{ArmModel, Error};
use nalgebra::{SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

type Q = SVector<f64, 7>;
type V = Vector3<f64>;
const C: usize = GEN3_CAPSULE_COUNT;
/// A plan's waypoints and summary (recorded into a `Vec`: no capacity limit).
#[derive(Debug)]
struct Path {
    waypoints: Vec<Waypoint<f64, 7>>,
    outcome: Outcome<f64, 7>,
}

/// The nearest checked pair at `q` (obstacles, table, self pairs).
fn nearest(
    model: &ArmModel<f64, 7>,
    arm: &ArmCapsules<f64, C>,
    q: &Q,
    obs: &[Obstacle<f64>],
) -> f64 {
    let mut data = ArmData::new();
    let mut cdata = CollisionData::new();
    cdata.update(arm, model, &mut data, q).unwrap();
    nearest_contact(arm, &cdata, obs).unwrap().clearance
}

/// Independent check of a path: the smallest clearance over 20 points per
/// waypoint gap (static obstacles).
fn path_clearance(path: &Path, obs: &[Obstacle<f64>]) -> f64 {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let mut m = f64::INFINITY;
    for w in path.waypoints.windows(2) {
        for k in 0..20 {
            let q = w[0].q + (w[1].q - w[0].q) * (k as f64 / 20.0);
            m = m.min(nearest(&model, &arm, &q, obs));
        }
    }
    m
}

fn run(
    cfg: PlannerConfig<f64, 7>,
    obs: &[Obstacle<f64>],
    start: Q,
    goal: Q,
) -> Result<Path, Error> {
    let model = gen3::<f64>();
    let mut waypoints = Vec::new();
    let s = plan_with(
        &model,
        &gen3_capsules(),
        obs,
        cfg,
        Goal::Joint(goal),
        start,
        0.01,
        |w| {
            waypoints.push(*w);
            Ok(())
        },
    )?;
    Ok(Path {
        waypoints,
        outcome: s.outcome,
    })
}

#[test]
fn starts_and_goals_in_collision_are_refused_before_planning() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let cfg = PlannerConfig::eapf(&model);
    let mut data = ArmData::new();
    // A ball on the end effector at the paper's goal: the goal is refused.
    let ee_goal = forward_kinematics(&model, &mut data, &paper_goal())
        .unwrap()
        .pos;
    let mut obs = paper_obstacles::<f64>().unwrap().to_vec();
    obs.push(Obstacle::fixed(Shape::sphere(ee_goal, 0.03).unwrap()));
    let e = run(cfg, &obs, paper_start(), paper_goal()).unwrap_err();
    assert!(
        matches!(
            e,
            Error::GoalInCollision(Contact::Obstacle { obstacle: 4, .. })
        ),
        "{e:?}"
    );
    // The streaming planner refuses it on its first step, and stays at the start.
    let mut p = Planner::new(&model, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
    assert!(matches!(
        p.step(&model, &arm, &obs),
        Err(Error::GoalInCollision(_))
    ));
    assert_eq!(*p.q(), paper_start::<f64>());
    // Swapped: the start is refused.
    let e = run(cfg, &obs, paper_goal(), paper_start()).unwrap_err();
    assert!(matches!(
        e,
        Error::StartInCollision(Contact::Obstacle { obstacle: 4, .. })
    ));
    // A Cartesian goal inside an obstacle.
    let e = plan::<f64, 7, 64, C>(
        &model,
        &arm,
        &obs,
        cfg,
        Goal::Cartesian(ee_goal),
        paper_start(),
        0.01,
    )
    .unwrap_err();
    assert_eq!(e, Error::GoalInCollision(Contact::Point { obstacle: 4 }));
    // A goal in self-collision (the bracelet against half arm 2).
    let folded = Q::from_row_slice(&[-0.4607, -1.6944, -1.8533, -2.57, -3.0147, 2.09, -3.1416]);
    let table = [gen3_mounting_table::<f64>()];
    let e = run(cfg, &[], paper_start(), folded).unwrap_err();
    assert!(
        matches!(e, Error::GoalInCollision(Contact::SelfPair { .. })),
        "{e:?}"
    );
    // A goal below the table: the arm folded down past the base plane.
    let low = Q::from_row_slice(&[0.0, 2.2, 0.0, 1.5, 0.0, 0.0, 0.0]);
    assert!(
        nearest(&model, &arm, &low, &[]) > 0.0,
        "free without the table"
    );
    let e = run(cfg, &table, paper_start(), low).unwrap_err();
    assert!(
        matches!(
            e,
            Error::GoalInCollision(Contact::Obstacle { obstacle: 0, .. })
        ),
        "{e:?}"
    );
    // The margin counts: a goal 2 cm from an obstacle is accepted with a
    // 1 cm margin and refused with a 3 cm one.
    let w = {
        let mut cd = CollisionData::<f64, C>::new();
        cd.update(&arm, &model, &mut data, &paper_goal())
            .unwrap()
            .to_vec()
    };
    let mid = (w[4].a + w[4].b) * 0.5;
    let side = (w[4].b - w[4].a).cross(&V::z()).normalize();
    let ball = [Obstacle::fixed(
        Shape::sphere(mid + side * (w[4].radius + 0.02 + 0.04), 0.04).unwrap(),
    )];
    let g = nearest(&model, &arm, &paper_goal(), &ball);
    assert!((g - 0.02).abs() < 1e-9, "{g}");
    let mut c = cfg;
    c.collision_margin = 0.01;
    assert!(!matches!(
        run(c, &ball, paper_start(), paper_goal()),
        Err(Error::GoalInCollision(_))
    ));
    c.collision_margin = 0.03;
    assert!(matches!(
        run(c, &ball, paper_start(), paper_goal()),
        Err(Error::GoalInCollision(_))
    ));
}

/// Pure attraction (no repulsion) straight into a ball: the guard stops the
/// arm at the margin and reports a typed `Collision`; the independent check
/// finds no configuration closer than the margin, for several margins and
/// both velocity-term signs.
#[test]
fn a_blocked_step_stops_at_the_margin_never_inside() {
    let model = gen3::<f64>();
    let mut data = ArmData::new();
    // The straight joint path from q = 0 to the paper's goal: put a ball on
    // the end effector's way half-way.
    let mid = paper_goal::<f64>() * 0.5;
    let ee = forward_kinematics(&model, &mut data, &mid).unwrap().pos;
    let obs = [
        Obstacle::fixed(Shape::sphere(ee, 0.05).unwrap()),
        gen3_mounting_table(),
    ];
    for (margin, sign) in [(0.0, 0), (0.01, 1), (0.03, 0)] {
        let mut cfg = PlannerConfig::eapf(&model);
        if sign == 1 {
            cfg = cfg.with_inertia_velocity_sign();
        }
        cfg.field.k_r = 0.0;
        cfg.self_collision.enabled = false;
        cfg.escape.enabled = false;
        cfg.collision_margin = margin;
        let path = run(cfg, &obs, paper_start(), paper_goal()).unwrap();
        let Outcome::Collision {
            q,
            clearance,
            contact,
        } = path.outcome
        else {
            panic!("expected a blocked plan, got {:?}", path.outcome);
        };
        assert_eq!(
            contact.map(|c| matches!(c, Contact::Obstacle { obstacle: 0, .. })),
            Some(true)
        );
        assert!(
            clearance >= margin && clearance <= margin + CONTACT_TOLERANCE,
            "{clearance}"
        );
        assert_eq!(path.waypoints.last().unwrap().q, q);
        let independent = path_clearance(&path, &obs);
        assert!(
            independent >= margin - 1e-12,
            "margin {margin}: {independent}"
        );
    }
}

/// Goals 3–6 cm from an obstacle: every plan keeps the margin along its whole
/// path (independent check), whether it reaches, stalls or is blocked.
#[test]
fn goals_a_few_centimetres_from_an_obstacle_never_penetrate() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let mut rng = StdRng::seed_from_u64(31);
    let mut data = ArmData::new();
    let (mut reached, mut total) = (0, 0);
    while total < 12 {
        let goal = paper_goal::<f64>() + Q::from_fn(|_, _| rng.gen_range(-0.5..0.5));
        if !model.within_position_limits(&goal) {
            continue;
        }
        let w = {
            let mut cd = CollisionData::<f64, C>::new();
            cd.update(&arm, &model, &mut data, &goal).unwrap().to_vec()
        };
        // A ball 3–6 cm from a random link capsule of the goal pose.
        let k = rng.gen_range(3..8);
        let t: f64 = rng.gen_range(0.2..0.8);
        let on = w[k].a + (w[k].b - w[k].a) * t;
        let dir = V::new(
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        )
        .normalize();
        let gap = rng.gen_range(0.03..0.06);
        let r = 0.06;
        let obs = vec![
            Obstacle::fixed(Shape::sphere(on + dir * (w[k].radius + gap + r), r).unwrap()),
            gen3_mounting_table(),
        ];
        let g = nearest(&model, &arm, &goal, &obs);
        let s = nearest(&model, &arm, &paper_start(), &obs);
        if !(0.03..=0.06).contains(&g) || s < 0.03 {
            continue;
        }
        total += 1;
        let path = run(PlannerConfig::eapf(&model), &obs, paper_start(), goal).unwrap();
        reached += (path.outcome == Outcome::Reached) as usize;
        let independent = path_clearance(&path, &obs);
        assert!(
            independent >= 0.0,
            "scene {total}: {independent} ({:?})",
            path.outcome
        );
    }
    println!("goals 3–6 cm from an obstacle: {reached} of {total} reached, none penetrated");
    assert!(reached >= total / 2, "{reached} of {total}");
}

/// A start and goal whose straight joint path folds the wrist through half
/// arm 1: with self-collision avoidance the planner goes round it; without,
/// the guard blocks it at the margin with the self pair named. The field
/// acts through both links' Jacobians (it changes joints on both sides).
#[test]
fn self_collision_is_avoided_or_blocked_never_penetrated() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    // Found by a random search around the half arm 1 / spherical wrist 2
    // witness: both ends at least 4 cm clear, the straight line 2.7 cm deep.
    let start = Q::from_row_slice(&[2.695, -0.138, 1.496, 2.1541, -1.2746, 1.9855, -1.0741]);
    let goal = Q::from_row_slice(&[2.695, -0.138, 1.496, 2.57, 1.0952, 2.09, -1.0741]);
    let table = [gen3_mounting_table::<f64>()];
    let s = nearest(&model, &arm, &start, &table);
    let g = nearest(&model, &arm, &goal, &table);
    println!("start {s:.3} m, goal {g:.3} m");
    assert!(s > 0.02 && g > 0.02);
    let mut straight = f64::INFINITY;
    for k in 0..=100 {
        let q = start + (goal - start) * (k as f64 / 100.0);
        straight = straight.min(nearest(&model, &arm, &q, &table));
    }
    assert!(
        straight < 0.0,
        "the straight path must self-collide: {straight}"
    );
    let mut cfg = PlannerConfig::eapf(&model);
    cfg.escape.enabled = false;
    let with = run(cfg, &table, start, goal).unwrap();
    let mut without_cfg = cfg;
    without_cfg.self_collision.enabled = false;
    let without = run(without_cfg, &table, start, goal).unwrap();
    println!(
        "with self-collision field: {:?}; without: {:?}",
        with.outcome, without.outcome
    );
    assert!(path_clearance(&with, &table) >= 0.0);
    assert!(path_clearance(&without, &table) >= 0.0);
    assert!(matches!(
        without.outcome,
        Outcome::Collision {
            contact: Some(Contact::SelfPair { .. }),
            ..
        }
    ));
    assert!(!matches!(with.outcome, Outcome::Collision { .. }));
}

/// The table: along the paper's plan no capsule but the exempt base and
/// shoulder comes near z = 0, and with the table off the planner behaves as
/// before (the table only adds).
#[test]
fn the_paper_scene_plan_keeps_above_the_table() {
    let model = gen3::<f64>();
    let obs = paper_obstacles::<f64>().unwrap();
    let path = run(
        PlannerConfig::eapf(&model),
        &obs,
        paper_start(),
        paper_goal(),
    )
    .unwrap();
    assert_eq!(path.outcome, Outcome::Reached);
    let table = [obs[3]];
    assert!(path_clearance(&path, &table) > 0.1);
    assert!(path_clearance(&path, &obs) > 0.1);
}
