//! The sampled escape (core/src/planner/escape.rs) on a scene of the reach
//! benchmark where the field stalls: `plan_benchmark --suite reach --seed 1`,
//! scene `across-001` (four obstacles on the straight path, the table).

use eapf_core::collision::{arm_clearance, gen3_capsules, gen3_mounting_table, CollisionData};
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::ArmData;
use eapf_core::planner::{Goal, Planner, PlannerConfig, StepStatus};
use nalgebra::{Matrix3, SVector, Vector3};

fn scene() -> (SVector<f64, 7>, SVector<f64, 7>, Vec<Obstacle<f64>>) {
    let goal = SVector::<f64, 7>::from_column_slice(&[
        -2.039243084058673,
        1.5040678968517214,
        1.5231708721083663,
        1.2355921261677705,
        2.4202716446325567,
        -1.0714162372165323,
        -2.200794287394446,
    ]);
    let rot = Matrix3::new(
        -0.4693496661348711,
        -0.8618746221239311,
        0.19204954214425046,
        0.882793804777597,
        -0.46283997784892056,
        0.08033836661959777,
        0.019646606459620533,
        0.2072469315660474,
        0.9780913659833006,
    );
    let obstacles = vec![
        gen3_mounting_table(),
        Obstacle::fixed(
            Shape::cuboid(
                Vector3::new(0.35843030025278216, 0.67134151214656, 0.39478659498564156),
                rot,
                Vector3::new(
                    0.08423956830821926,
                    0.048932817525888114,
                    0.05391898021027006,
                ),
            )
            .unwrap(),
        ),
        Obstacle::fixed(
            Shape::sphere(
                Vector3::new(
                    0.08746156746766655,
                    0.11178079648204078,
                    0.43738272590231037,
                ),
                0.06659385105602604,
            )
            .unwrap(),
        ),
        Obstacle::fixed(
            Shape::sphere(
                Vector3::new(0.3726870901253622, 0.6761957060038757, 0.47069690100633704),
                0.09894588864115549,
            )
            .unwrap(),
        ),
        Obstacle::fixed(
            Shape::cylinder(
                Vector3::new(0.18273593202352145, 0.12952126543428882, 0.6476859422534154),
                Vector3::new(
                    -0.8950304107480268,
                    -0.44290905358881943,
                    -0.05246078616714496,
                ),
                0.0471124573990021,
                0.12658278645127,
            )
            .unwrap(),
        ),
    ];
    (SVector::zeros(), goal, obstacles)
}

/// Runs to an outcome; returns the last status, the escapes and the smallest
/// clearance (obstacles, table, self pairs) over every visited configuration.
fn run(cfg: PlannerConfig<f64, 7>) -> (StepStatus, u32, f64, Vec<SVector<f64, 7>>) {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let (start, goal, obstacles) = scene();
    let mut p = Planner::new(&model, cfg, Goal::Joint(goal), start).unwrap();
    let mut data = ArmData::new();
    let mut placed = CollisionData::new();
    let mut worst = f64::INFINITY;
    let mut path = vec![start];
    let mut status = StepStatus::Moving;
    for _ in 0..cfg.max_steps {
        let out = p.step(&model, &arm, &obstacles).unwrap();
        status = out.status;
        for i in 0..7 {
            assert!(out.qd[i].abs() <= cfg.velocity_limit[i] * (1.0 + 1e-9));
        }
        assert!(model.within_position_limits(&out.q));
        let c = arm_clearance(&arm, &model, &mut data, &mut placed, &out.q, &obstacles)
            .unwrap()
            .unwrap()
            .min
            .clearance;
        let s = placed
            .self_clearance(&arm)
            .unwrap()
            .map_or(f64::INFINITY, |p| p.clearance);
        worst = worst.min(c).min(s);
        path.push(out.q);
        if matches!(
            status,
            StepStatus::Reached | StepStatus::Stalled | StepStatus::Collision
        ) {
            break;
        }
    }
    (status, p.escapes(), worst, path)
}

#[test]
fn the_sampled_escape_reaches_where_the_field_stalls() {
    let model = gen3::<f64>();
    let mut pure = PlannerConfig::eapf(&model);
    pure.escape.enabled = false;
    let (s, _, worst, _) = run(pure);
    assert_eq!(s, StepStatus::Stalled, "the pure field must stall here");
    assert!(worst >= 0.0);

    let cfg = PlannerConfig::eapf(&model);
    assert!(
        cfg.escape.enabled && cfg.escape.sampling.enabled,
        "the default"
    );
    let (s, escapes, worst, path) = run(cfg);
    assert_eq!(s, StepStatus::Reached);
    assert!(escapes >= 1);
    // Every configuration on the way kept the escape's 5 mm, or the field's
    // own clearance where it was closer.
    assert!(worst >= 0.0, "worst clearance {worst}");
    let (_, goal, _) = scene();
    assert!((path.last().unwrap() - goal).amax() <= cfg.goal_tolerance);
    // Continuous motion: no step longer than the speed limit allows.
    for w in path.windows(2) {
        let step = w[1] - w[0];
        for (d, v) in step.iter().zip(cfg.velocity_limit.iter()) {
            assert!(d.abs() <= v * cfg.dt * (1.0 + 1e-9));
        }
    }
}

#[test]
fn a_snapshot_taken_while_escaping_continues_bit_identically() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let (start, goal, obstacles) = scene();
    let cfg = PlannerConfig::eapf(&model);
    let mut a = Planner::new(&model, cfg, Goal::Joint(goal), start).unwrap();
    let mut snap = None;
    for _ in 0..cfg.max_steps {
        let out = a.step(&model, &arm, &obstacles).unwrap();
        if out.status == StepStatus::Escaping && a.snapshot().walk_left > 0 {
            // A few steps into the walk.
            for _ in 0..5 {
                a.step(&model, &arm, &obstacles).unwrap();
            }
            snap = Some(a.snapshot());
            break;
        }
    }
    let snap = snap.expect("the default escapes on this scene");
    let mut b = Planner::new(&model, cfg, Goal::Joint(goal), start).unwrap();
    b.restore(&snap).unwrap();
    for _ in 0..3000 {
        let x = a.step(&model, &arm, &obstacles).unwrap();
        let y = b.step(&model, &arm, &obstacles).unwrap();
        assert_eq!(x, y);
        if x.status == StepStatus::Reached {
            break;
        }
    }
}

#[test]
fn bad_sampled_escape_parameters_are_refused() {
    let model = gen3::<f64>();
    let (start, goal, _) = scene();
    for bad in [
        |c: &mut PlannerConfig<f64, 7>| c.escape.sampling.extension = 0.0,
        |c: &mut PlannerConfig<f64, 7>| c.escape.sampling.clearance = f64::NAN,
        |c: &mut PlannerConfig<f64, 7>| c.escape.sampling.clearance = -0.01,
        |c: &mut PlannerConfig<f64, 7>| c.escape.sampling.acceleration = 0.0,
        |c: &mut PlannerConfig<f64, 7>| c.escape.sampling.iterations = 0,
        |c: &mut PlannerConfig<f64, 7>| c.escape.sampling.walk_budget = 0,
    ] {
        let mut cfg = PlannerConfig::eapf(&model);
        bad(&mut cfg);
        assert!(cfg.validate().is_err());
        assert!(Planner::new(&model, cfg, Goal::Joint(goal), start).is_err());
    }
}
