//! Whole-path planning with moving obstacles: the obstacles move along their
//! velocities on the planner's clock, so every waypoint is clear of the
//! obstacles where they are at the waypoint's time. The check is independent
//! of the planner (the collision module's whole-arm query on each waypoint,
//! obstacles advanced to its `t`), and the same scene planned with the sphere
//! held where it starts shows the hazard the motion creates.

use eapf_core::collision::{arm_clearance, gen3_capsules, CollisionData};
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::planner::*;
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use nalgebra::Vector3;

fn path(obstacles: &[Obstacle<f64>]) -> (Vec<Waypoint<f64, 7>>, PlanSummary<f64, 7>) {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let mut out = Vec::new();
    let s = plan_with(
        &model,
        &arm,
        obstacles,
        PlannerConfig::eapf(&model),
        Goal::Joint(paper_goal()),
        paper_start(),
        0.01,
        |w| {
            out.push(*w);
            Ok(())
        },
    )
    .expect("plans");
    (out, s)
}

/// Smallest whole-arm clearance over the waypoints, the obstacles where they
/// are at each waypoint's time.
fn clearance_on_its_clock(waypoints: &[Waypoint<f64, 7>], obstacles: &[Obstacle<f64>]) -> f64 {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let mut data = ArmData::new();
    let mut cdata = CollisionData::new();
    let mut min = f64::INFINITY;
    for w in waypoints {
        let now: Vec<Obstacle<f64>> = obstacles.iter().map(|o| o.advanced(w.t).unwrap()).collect();
        let r = arm_clearance(&arm, &model, &mut data, &mut cdata, &w.q, &now)
            .unwrap()
            .unwrap();
        min = min.min(r.min.clearance);
    }
    min
}

#[test]
fn a_sphere_crossing_the_static_path_is_avoided_where_it_is() {
    let model = gen3::<f64>();
    let base = paper_obstacles::<f64>().unwrap();
    // The static scene's path, and the end effector half way along it.
    let (static_path, s) = path(&base);
    assert_eq!(s.outcome, Outcome::Reached);
    let mid = static_path[static_path.len() / 2];
    let mut data = ArmData::new();
    let p_mid = forward_kinematics(&model, &mut data, &mid.q).unwrap().pos;
    // A 5 cm sphere that reaches that point at that time, moving at 15 cm/s
    // along y (the speeds of the moving scenes go up to 20 cm/s).
    let v = Vector3::new(0.0, 0.15, 0.0);
    let start_centre = p_mid - v * mid.t;
    let sphere = |velocity: Vector3<f64>| {
        Obstacle::new(Shape::sphere(start_centre, 0.05).unwrap(), velocity).unwrap()
    };
    let moving: Vec<Obstacle<f64>> = base.iter().copied().chain([sphere(v)]).collect();
    let held: Vec<Obstacle<f64>> = base
        .iter()
        .copied()
        .chain([sphere(Vector3::zeros())])
        .collect();

    // Planned as if the sphere stayed where it starts, the path runs into it.
    let (blind, _) = path(&held);
    assert!(
        clearance_on_its_clock(&blind, &moving) < 0.0,
        "the scene must make the motion matter"
    );

    // Planned with the motion, every waypoint is clear where the sphere is then.
    let (aware, s) = path(&moving);
    assert!(
        !matches!(s.outcome, Outcome::Collision { .. }),
        "{:?}",
        s.outcome
    );
    let c = clearance_on_its_clock(&aware, &moving);
    eprintln!(
        "moving sphere: blind path clearance {:.4} m; aware path {:.4} m, {:?}, {} steps",
        clearance_on_its_clock(&blind, &moving),
        c,
        s.outcome,
        s.steps
    );
    assert!(c > 0.0, "clearance on the planner's clock {c}");
    // The summary's clearance is the one on the planner's clock too.
    assert!(s.min_clearance <= c + 1e-9);
    // The waypoints carry the planner's clock: t is k·dt at the planner states.
    assert!(aware.windows(2).all(|w| w[1].t >= w[0].t));
    let dt = PlannerConfig::eapf(&model).dt;
    let last = aware.last().unwrap();
    assert!((last.t - s.steps as f64 * dt).abs() < 1e-9);
}

#[test]
fn static_obstacles_plan_along_the_streaming_planners_states() {
    // Zero velocities take the path without advancing: the whole-path plan's
    // last waypoint and step count are the streaming planner's, run step by
    // step on the same obstacles (an independent loop over `Planner::step`).
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let base = paper_obstacles::<f64>().unwrap();
    let (a, sa) = path(&base);
    let cfg = PlannerConfig::eapf(&model);
    let mut p = Planner::new(&model, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
    let mut last = paper_start();
    let mut steps = 0;
    for _ in 0..cfg.max_steps {
        let o = p.step(&model, &arm, &base).unwrap();
        last = o.q;
        steps += 1;
        if o.status != StepStatus::Moving && o.status != StepStatus::Escaping {
            break;
        }
    }
    assert_eq!(sa.steps, steps);
    assert_eq!(a.last().unwrap().q, last);
    assert_eq!(a.last().unwrap().t, p.time());
}
