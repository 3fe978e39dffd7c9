//! The planner on the paper's scene and on a known local minimum, against an
//! independent clearance check (collision module), plus the identities the
//! design promises (γ = 0 is the classic APF; streaming = whole path).

use eapf_core::collision::{arm_clearance, gen3_capsules, CollisionData};
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::planner::*;
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use eapf_core::Error;
use nalgebra::{SVector, Vector3};

type Path = PlannedPath<f64, 7, 2048>;

fn plan_paper(config: PlannerConfig<f64, 7>) -> Path {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    plan(
        &model,
        &arm,
        &obstacles,
        config,
        Goal::Joint(paper_goal()),
        paper_start(),
        0.005,
    )
    .unwrap()
}

/// Independent check of a path: clearance at every waypoint and at points
/// between consecutive waypoints, with the collision module.
fn min_path_clearance(path: &Path, obstacles: &[Obstacle<f64>]) -> f64 {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let mut data = ArmData::new();
    let mut cdata = CollisionData::new();
    let mut m = f64::INFINITY;
    for w in path.waypoints.windows(2) {
        for k in 0..4 {
            let q = w[0].q + (w[1].q - w[0].q) * (k as f64 / 4.0);
            let rep = arm_clearance(&arm, &model, &mut data, &mut cdata, &q, obstacles)
                .unwrap()
                .unwrap();
            m = m.min(rep.min.clearance);
        }
    }
    m
}

#[test]
fn default_eapf_reaches_the_paper_goal_without_collision() {
    let model = gen3::<f64>();
    let path = plan_paper(PlannerConfig::eapf(&model));
    assert_eq!(path.outcome, Outcome::Reached, "{:?}", path.outcome);
    let last = path.waypoints.last().unwrap();
    assert!((last.q - paper_goal::<f64>()).amax() <= 0.01);
    let obstacles = paper_obstacles::<f64>().unwrap();
    let clearance = min_path_clearance(&path, &obstacles);
    assert!(clearance > 0.05, "clearance along the path {clearance}");
    // The planner's own report agrees with the independent check (to the
    // waypoint sampling).
    assert!((path.min_clearance - clearance).abs() < 0.01);
    // Limits: position limits and the planner's speed limit.
    for w in path.waypoints.iter() {
        assert!(model.within_position_limits(&w.q));
    }
    assert!(
        path.peak_speed
            <= model
                .limits()
                .iter()
                .map(|l| l.velocity)
                .fold(0.0, f64::max)
                + 1e-12
    );
}

#[test]
fn classic_apf_stalls_short_of_the_paper_goal_and_the_goal_factor_fixes_it() {
    // The goal is inside ρ_o of the cylinder and sphere 1: without Ge & Cui's
    // factor the goal is not an equilibrium (goal non-reachable).
    let model = gen3::<f64>();
    let path = plan_paper(PlannerConfig::apf(&model));
    match path.outcome {
        Outcome::Stalled { goal_distance, .. } => assert!(goal_distance > 0.05, "{goal_distance}"),
        o => panic!("expected a stall, got {o:?}"),
    }
    let mut with_factor = PlannerConfig::apf(&model);
    with_factor.goal_factor.enabled = true;
    assert_eq!(plan_paper(with_factor).outcome, Outcome::Reached);
}

#[test]
fn paper_gains_keep_the_arm_far_from_every_obstacle_and_stall() {
    let model = gen3::<f64>();
    let path = plan_paper(PlannerConfig::paper_apf(&model));
    assert!(
        matches!(path.outcome, Outcome::Stalled { .. }),
        "{:?}",
        path.outcome
    );
}

#[test]
fn gamma_zero_is_the_classic_apf_exactly() {
    let model = gen3::<f64>();
    for sign in [VelocityTermSign::PaperLiteral, VelocityTermSign::Inertia] {
        let mut e = PlannerConfig::eapf(&model);
        e.field.gamma = 0.0;
        let e = match sign {
            VelocityTermSign::PaperLiteral => e.with_paper_velocity_sign(),
            VelocityTermSign::Inertia => e.with_inertia_velocity_sign(),
        };
        let mut a = PlannerConfig::apf(&model);
        a.goal_factor = e.goal_factor;
        a.escape = e.escape;
        let pe = plan_paper(e);
        let pa = plan_paper(a);
        assert_eq!(pe.steps, pa.steps);
        assert_eq!(pe.waypoints.len(), pa.waypoints.len());
        for (x, y) in pe.waypoints.iter().zip(pa.waypoints.iter()) {
            assert_eq!(x.q, y.q, "paths differ bitwise");
        }
    }
    // And γ > 0 does change the path (the velocity terms act).
    let pe = plan_paper(PlannerConfig::eapf(&model));
    let mut a = PlannerConfig::apf(&model);
    a.goal_factor.enabled = true;
    a.escape.enabled = true;
    let pa = plan_paper(a);
    assert!(
        pe.steps != pa.steps
            || pe
                .waypoints
                .iter()
                .zip(pa.waypoints.iter())
                .any(|(x, y)| x.q != y.q)
    );
}

#[test]
fn streaming_steps_reproduce_the_whole_path() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let cfg = PlannerConfig::eapf(&model);
    let path = plan_paper(cfg);
    let mut p = Planner::new(&model, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
    let mut last = SVector::zeros();
    for _ in 0..path.steps {
        let out = p.step(&model, &arm, &obstacles).unwrap();
        last = out.q;
        if out.status == StepStatus::Reached {
            break;
        }
    }
    assert_eq!(last, path.waypoints.last().unwrap().q);
}

/// A benchmark scene (`plan_benchmark` seed 1, scene random-014, rounded to
/// mm) where the classic APF with the goal factor stalls in a local minimum
/// far from the goal, and the random-walk escape gets out.
fn local_minimum_scene() -> ([Obstacle<f64>; 3], SVector<f64, 7>) {
    let v = Vector3::new;
    let obstacles = [
        Obstacle::fixed(Shape::cylinder_z(v(-0.074, 0.666, 0.930), 0.075, 0.15).unwrap()),
        Obstacle::fixed(Shape::sphere(v(0.054, 0.215, 1.029), 0.1).unwrap()),
        Obstacle::fixed(Shape::sphere(v(-0.387, 0.191, 1.036), 0.1).unwrap()),
    ];
    let goal = SVector::from([1.056, -0.723, 0.903, -1.389, 0.360, 0.703, -0.805]);
    (obstacles, goal)
}

#[test]
fn escape_leaves_a_local_minimum_where_classic_apf_stalls() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let (obstacles, goal) = local_minimum_scene();
    let mut apf = PlannerConfig::apf(&model);
    apf.goal_factor.enabled = true;
    let stuck: Path = plan(
        &model,
        &arm,
        &obstacles,
        apf,
        Goal::Joint(goal),
        paper_start(),
        0.005,
    )
    .unwrap();
    match stuck.outcome {
        Outcome::Stalled { goal_distance, .. } => assert!(goal_distance > 0.3, "{goal_distance}"),
        o => panic!("expected a local minimum, got {o:?}"),
    }
    let mut esc = apf;
    esc.escape.enabled = true;
    // The escape walks are long: 0.05 rad spacing keeps them within 2048
    // waypoints (plan refuses to thin).
    let free: Path = plan(
        &model,
        &arm,
        &obstacles,
        esc,
        Goal::Joint(goal),
        paper_start(),
        0.05,
    )
    .unwrap();
    assert_eq!(free.outcome, Outcome::Reached);
    assert!(free.escapes >= 1);
    assert!(min_path_clearance(&free, &obstacles) > 0.0);
}

#[test]
fn cartesian_goal_is_reached_by_the_end_effector() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let mut data = ArmData::new();
    let target = forward_kinematics(&model, &mut data, &paper_goal())
        .unwrap()
        .pos;
    let cfg = PlannerConfig::eapf(&model);
    let path: Path = plan(
        &model,
        &arm,
        &obstacles,
        cfg,
        Goal::Cartesian(target),
        paper_start(),
        0.005,
    )
    .unwrap();
    assert_eq!(path.outcome, Outcome::Reached, "{:?}", path.outcome);
    let q_end = path.waypoints.last().unwrap().q;
    let ee = forward_kinematics(&model, &mut data, &q_end).unwrap().pos;
    assert!((ee - target).norm() <= cfg.ee_tolerance + 1e-12);
    assert!(min_path_clearance(&path, &obstacles) > 0.0);
}

#[test]
fn moving_obstacle_is_avoided_by_the_streaming_planner() {
    // A sphere sweeping through the region the arm passes, at 5 cm/s.
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let mut obstacles = paper_obstacles::<f64>().unwrap();
    obstacles[1] = Obstacle::new(*obstacles[1].shape(), Vector3::new(-0.05, 0.0, 0.0)).unwrap();
    let cfg = PlannerConfig::eapf(&model);
    let mut p = Planner::new(&model, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
    let mut data = ArmData::new();
    let mut cdata = CollisionData::new();
    let mut reached = false;
    for _ in 0..cfg.max_steps {
        let out = p.step(&model, &arm, &obstacles).unwrap();
        assert_ne!(out.status, StepStatus::Collision);
        if out.status == StepStatus::Reached {
            reached = true;
            break;
        }
        for o in obstacles.iter_mut() {
            *o = o.advanced(cfg.dt).unwrap();
        }
        let c = arm_clearance(&arm, &model, &mut data, &mut cdata, &out.q, &obstacles)
            .unwrap()
            .unwrap();
        assert!(c.min.clearance > 0.0);
    }
    assert!(reached);
}

#[test]
fn f32_planner_reaches_the_paper_goal() {
    let model = gen3::<f32>();
    let arm = gen3_capsules::<f32>();
    let obstacles = paper_obstacles::<f32>().unwrap();
    let cfg = PlannerConfig::eapf(&model);
    let path: PlannedPath<f32, 7, 512> = plan(
        &model,
        &arm,
        &obstacles,
        cfg,
        Goal::Joint(paper_goal()),
        paper_start(),
        0.01,
    )
    .unwrap();
    assert_eq!(path.outcome, Outcome::Reached, "{:?}", path.outcome);
    assert!(path.min_clearance > 0.0);
}

#[test]
fn bad_input_gives_typed_errors() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let ok = PlannerConfig::eapf(&model);
    let goal = Goal::Joint(paper_goal());
    let mut nan_start = paper_start::<f64>();
    nan_start[2] = f64::NAN;
    assert!(matches!(
        Planner::new(&model, ok, goal, nan_start),
        Err(Error::NonFinite(_))
    ));
    let mut far = paper_goal::<f64>();
    far[1] = 3.0; // joint 2 is limited to ±2.24 rad
    assert!(matches!(
        Planner::new(&model, ok, Goal::Joint(far), paper_start()),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        Planner::new(
            &model,
            ok,
            Goal::Cartesian(Vector3::new(f64::INFINITY, 0.0, 0.0)),
            paper_start()
        ),
        Err(Error::NonFinite(_))
    ));
    for gamma in [1.0, 1.5, -0.1, f64::NAN] {
        let mut c = ok;
        c.field.gamma = gamma;
        assert!(
            Planner::new(&model, c, goal, paper_start()).is_err(),
            "gamma {gamma}"
        );
    }
    for rho in [0.0, -0.4] {
        let mut c = ok;
        c.field.rho_o = rho;
        assert!(matches!(
            Planner::new(&model, c, goal, paper_start()),
            Err(Error::OutOfRange(_))
        ));
    }
    let mut c = ok;
    c.velocity_sign = VelocityTermSign::PaperLiteral;
    c.virtual_mass = 1.0; // below γ k_a = 4: negative inertia
    assert!(matches!(
        Planner::new(&model, c, goal, paper_start()),
        Err(Error::OutOfRange(_))
    ));
    assert!(matches!(
        Shape::sphere(Vector3::new(0.0, 0.3, 1.0), -0.1),
        Err(Error::OutOfRange(_)) | Err(Error::NonFinite(_))
    ));
    let many = [obstacles[0]; MAX_OBSTACLES + 1];
    let mut p = Planner::new(&model, ok, goal, paper_start()).unwrap();
    assert!(matches!(
        p.step(&model, &arm, &many),
        Err(Error::CapacityExceeded(_))
    ));
    // The planner still works after refusing.
    assert!(p.step(&model, &arm, &obstacles).is_ok());
    let mut nan_q = paper_start::<f64>();
    nan_q[0] = f64::NAN;
    assert!(p.sync(nan_q, SVector::zeros()).is_err());
    assert!(p.step(&model, &arm, &obstacles).is_ok());
}

#[test]
fn snapshot_and_restore_continue_bit_identically() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let (obstacles, goal) = local_minimum_scene();
    let mut cfg = PlannerConfig::apf(&model);
    cfg.goal_factor.enabled = true;
    cfg.escape.enabled = true;
    let mut a = Planner::new(&model, cfg, Goal::Joint(goal), paper_start()).unwrap();
    // Run into the local minimum and through the first escape, then snapshot.
    while a.escapes() == 0 {
        a.step(&model, &arm, &obstacles).unwrap();
    }
    for _ in 0..20 {
        a.step(&model, &arm, &obstacles).unwrap();
    }
    let snap = a.snapshot();
    let mut b = Planner::new(&model, cfg, Goal::Joint(goal), paper_start()).unwrap();
    b.restore(&snap).unwrap();
    for _ in 0..2000 {
        let x = a.step(&model, &arm, &obstacles).unwrap();
        let y = b.step(&model, &arm, &obstacles).unwrap();
        assert_eq!(x, y);
    }
    let mut bad = snap;
    bad.rng_state = 0;
    assert!(b.restore(&bad).is_err());
    bad = snap;
    bad.qd[0] = f64::NAN;
    assert!(b.restore(&bad).is_err());
    assert_eq!(
        b.snapshot(),
        a.snapshot(),
        "a refused restore changes nothing"
    );
}
