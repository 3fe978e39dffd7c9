//! The first-order (kinematic) integration scheme: γ = 0 is the classic
//! first-order APF exactly, the velocity terms follow their closed forms
//! (heavy-ball momentum with the consistent sign, the paper's sign with its
//! safeguard), the normalised step has its length, and on the paper's scene
//! the paper-best reading reaches the goal without collision (independent
//! clearance check) with fewer direction reversals than its APF.

use eapf_core::collision::{arm_clearance, gen3_capsules, CollisionData};
use eapf_core::gen3::gen3;
use eapf_core::geometry::Obstacle;
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::planner::*;
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use eapf_core::Error;
use nalgebra::SVector;

/// A plan recorded into a Vec through `plan_with` (no capacity limit).
struct Path {
    waypoints: Vec<Waypoint<f64, 7>>,
    outcome: Outcome<f64, 7>,
    steps: u32,
    min_clearance: f64,
}

fn plan_paper(config: PlannerConfig<f64, 7>) -> Path {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let mut waypoints = Vec::new();
    let s = plan_with(
        &model,
        &arm,
        &obstacles,
        config,
        Goal::Joint(paper_goal()),
        paper_start(),
        0.005,
        |w| {
            waypoints.push(*w);
            Ok(())
        },
    )
    .unwrap();
    Path {
        waypoints,
        outcome: s.outcome,
        steps: s.steps,
        min_clearance: s.min_clearance,
    }
}

fn first_order(c: &PlannerConfig<f64, 7>) -> FirstOrder<f64> {
    match c.scheme {
        IntegrationScheme::FirstOrder(fo) => fo,
        IntegrationScheme::SecondOrder => panic!("not a first-order preset"),
    }
}

fn with_first_order(mut c: PlannerConfig<f64, 7>, fo: FirstOrder<f64>) -> PlannerConfig<f64, 7> {
    c.scheme = IntegrationScheme::FirstOrder(fo);
    c
}

/// Every combination of command, attraction, difference and sign.
fn all_readings() -> Vec<(FirstOrder<f64>, VelocityTermSign)> {
    let mut v = Vec::new();
    for command in [
        FirstOrderCommand::Velocity,
        FirstOrderCommand::NormalisedStep {
            step: 0.01,
            braking: 0.05,
        },
    ] {
        for attraction in [AttractionPoint::Joint, AttractionPoint::EndEffector] {
            for difference in [VelocityDifference::PerTick, VelocityDifference::PerSecond] {
                for sign in [VelocityTermSign::Inertia, VelocityTermSign::PaperLiteral] {
                    v.push((
                        FirstOrder {
                            command,
                            attraction,
                            attractive_velocity_term: true,
                            repulsive_velocity_term: true,
                            difference,
                        },
                        sign,
                    ));
                }
            }
        }
    }
    v
}

fn joint_reversals(path: &Path) -> u32 {
    let mut sign = [0i8; 7];
    let mut n = 0;
    for w in path.waypoints.windows(2) {
        let d = w[1].q - w[0].q;
        for i in 0..7 {
            let s = if d[i] > 1e-5 {
                1
            } else if d[i] < -1e-5 {
                -1
            } else {
                0
            };
            if s != 0 {
                if sign[i] != 0 && s != sign[i] {
                    n += 1;
                }
                sign[i] = s;
            }
        }
    }
    n
}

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
fn gamma_zero_is_the_classic_first_order_apf_exactly() {
    let model = gen3::<f64>();
    for (fo, sign) in all_readings() {
        // γ = 0 with both velocity terms on …
        let mut e = with_first_order(PlannerConfig::eapf(&model), fo);
        e.field.gamma = 0.0;
        e.velocity_sign = sign;
        e.max_steps = 3000; // enough to reach, stall or wander
                            // … against the same field with both terms switched off.
        let mut a = e;
        a.scheme = IntegrationScheme::FirstOrder(FirstOrder {
            attractive_velocity_term: false,
            repulsive_velocity_term: false,
            ..fo
        });
        let pe = plan_paper(e);
        let pa = plan_paper(a);
        assert_eq!(pe.steps, pa.steps, "{fo:?} {sign:?}");
        assert_eq!(pe.outcome, pa.outcome);
        for (x, y) in pe.waypoints.iter().zip(pa.waypoints.iter()) {
            assert_eq!(x.q, y.q, "paths differ bitwise: {fo:?} {sign:?}");
        }
    }
    // The named presets: E-APF with γ = 0 is its APF, bitwise.
    let mut e = PlannerConfig::first_order_step_eapf(&model);
    e.field.gamma = 0.0;
    let (pe, pa) = (
        plan_paper(e),
        plan_paper(PlannerConfig::first_order_step_apf(&model)),
    );
    assert_eq!(pe.steps, pa.steps);
    assert!(pe
        .waypoints
        .iter()
        .zip(pa.waypoints.iter())
        .all(|(x, y)| x.q == y.q));
    // And γ > 0 changes the path.
    let pe = plan_paper(PlannerConfig::first_order_step_eapf(&model));
    assert!(
        pe.steps != pa.steps
            || pe
                .waypoints
                .iter()
                .zip(pa.waypoints.iter())
                .any(|(x, y)| x.q != y.q)
    );
}

/// Classic first-order APF stepped by hand from the shared field: the
/// planner's steps are `q + dt · limit(τ(q)/m)` (normalised to η), to
/// rounding.
#[test]
fn classic_first_order_steps_follow_the_field() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    for cfg in [
        PlannerConfig::first_order_step_apf(&model),
        PlannerConfig::first_order_velocity_apf(&model),
    ] {
        let fo = first_order(&cfg);
        let mut p = Planner::new(&model, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
        for _ in 0..150 {
            let q = *p.q();
            let qd = *p.qd();
            let mut cdata = CollisionData::<f64, 9>::new();
            let e = p
                .evaluate_field(&model, &arm, &mut cdata, &obstacles, &q, &qd)
                .unwrap();
            let mut v = e.tau / cfg.virtual_mass;
            if let FirstOrderCommand::NormalisedStep { step, braking } = fo.command {
                v *= step * (e.goal_distance / braking).min(1.0) / (v.norm() * cfg.dt);
            }
            let scale = (0..7)
                .map(|i| (cfg.velocity_limit[i] / v[i].abs()).min(1.0))
                .fold(1.0, f64::min);
            let expected = q + v * scale * cfg.dt;
            let out = p.step(&model, &arm, &obstacles).unwrap();
            assert_eq!(out.step_fraction, 1.0);
            assert!(
                (out.q - expected).amax() < 1e-14,
                "{:?}: {}",
                fo.command,
                (out.q - expected).amax()
            );
            if out.status != StepStatus::Moving {
                break;
            }
        }
    }
}

/// No obstacle, no self pair: one tick against the closed forms of the
/// velocity terms (joint attraction, c_a = γ k_a = 4).
#[test]
fn velocity_terms_follow_their_closed_forms_in_free_space() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let goal = SVector::<f64, 7>::from([0.1, -0.05, 0.08, -0.1, 0.06, 0.03, -0.04]);
    let ka = 5.0; // paper Table I
    let ca = 0.8 * 5.0; // γ k_a, paper Table I
    let dt = 0.01;
    let cases: [(VelocityDifference, VelocityTermSign, f64, f64); 6] = [
        // (difference, sign, m, Δ): the expected solve below.
        (
            VelocityDifference::PerTick,
            VelocityTermSign::Inertia,
            1.0,
            1.0,
        ),
        (
            VelocityDifference::PerSecond,
            VelocityTermSign::Inertia,
            1.0,
            dt,
        ),
        (
            VelocityDifference::PerTick,
            VelocityTermSign::PaperLiteral,
            5.0,
            1.0,
        ),
        // m = 5 with c_a/Δ = 400: the safeguard keeps 0.1 m.
        (
            VelocityDifference::PerSecond,
            VelocityTermSign::PaperLiteral,
            5.0,
            dt,
        ),
        (
            VelocityDifference::PerTick,
            VelocityTermSign::PaperLiteral,
            1.0,
            1.0,
        ),
        (
            VelocityDifference::PerTick,
            VelocityTermSign::Inertia,
            2.0,
            1.0,
        ),
    ];
    for (difference, sign, m, per) in cases {
        let mut cfg = PlannerConfig::first_order_velocity_eapf(&model);
        cfg.self_collision.enabled = false;
        cfg.escape.enabled = false;
        cfg.velocity_sign = sign;
        cfg.virtual_mass = m;
        cfg.scheme = IntegrationScheme::FirstOrder(FirstOrder {
            difference,
            ..FirstOrder::velocity_command()
        });
        if sign == VelocityTermSign::PaperLiteral && m <= 1.1 * ca {
            // The second-order validation applies to the shared virtual mass.
            assert!(matches!(cfg.validate(), Err(Error::OutOfRange(_))));
            continue;
        }
        let mut p = Planner::new(&model, cfg, Goal::Joint(goal), paper_start()).unwrap();
        let mut v_prev = SVector::<f64, 7>::zeros();
        let mut checked = 0;
        for _ in 0..5 {
            let q = *p.q();
            let f = -(q - goal) * ka;
            let s = ca / per;
            let v = match sign {
                VelocityTermSign::Inertia => (f + v_prev * s) / (m + s),
                VelocityTermSign::PaperLiteral => {
                    let s = s.min(0.9 * m);
                    (f - v_prev * s) / (m - s)
                }
            };
            let out = p.step(&model, &arm, &[]).unwrap();
            if (0..7).any(|i| v[i].abs() > cfg.velocity_limit[i]) {
                // The paper's sign grows the command (−S/(m−S) < −1): the
                // speed limit takes over, direction kept.
                let k = out.qd.dot(&v) / (out.qd.norm() * v.norm());
                assert!(k > 1.0 - 1e-12, "{k}");
                break;
            }
            checked += 1;
            assert!(
                (out.qd - v).amax() < 1e-12 * (1.0 + v.amax()),
                "{difference:?} {sign:?} m {m}: {} vs {}",
                out.qd,
                v
            );
            v_prev = out.qd;
        }
        assert!(checked >= 1);
    }
}

#[test]
fn normalised_step_has_its_length_until_the_goal() {
    let model = gen3::<f64>();
    let cfg = PlannerConfig::first_order_step_eapf(&model);
    let model_ = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let mut p = Planner::new(&model_, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
    let mut full = 0;
    let mut n = 0;
    loop {
        let q = *p.q();
        let out = p.step(&model_, &arm, &obstacles).unwrap();
        let len = (out.q - q).norm();
        assert!(len <= 0.01 + 1e-12, "step {len}");
        if (len - 0.01).abs() < 1e-12 {
            full += 1;
        }
        n += 1;
        if out.status != StepStatus::Moving || n > 5000 {
            break;
        }
    }
    assert!(full * 10 >= n * 8, "{full} of {n} steps at full length");
}

#[test]
fn paper_best_reading_reaches_the_goal_smoother_than_its_apf() {
    let model = gen3::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let eapf = plan_paper(PlannerConfig::first_order_step_eapf(&model));
    let apf = plan_paper(PlannerConfig::first_order_step_apf(&model));
    for (name, path) in [("eapf", &eapf), ("apf", &apf)] {
        assert_eq!(path.outcome, Outcome::Reached, "{name}: {:?}", path.outcome);
        let last = path.waypoints.last().unwrap().q;
        assert!((last - paper_goal::<f64>()).amax() <= 0.01);
        let c = min_path_clearance(path, &obstacles);
        assert!(c > 0.0, "{name}: clearance along the path {c}");
        assert!((path.min_clearance - c).abs() < 0.01);
    }
    // The paper's claim under this reading: APF oscillates (direction
    // reversals), the momentum of E-APF's velocity term removes most of them.
    let (re, ra) = (joint_reversals(&eapf), joint_reversals(&apf));
    assert!(re * 4 < ra, "reversals: eapf {re}, apf {ra}");
}

#[test]
fn end_effector_attraction_brings_the_end_effector_to_the_goal_pose() {
    let model = gen3::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let mut data = ArmData::new();
    forward_kinematics(&model, &mut data, &paper_goal()).unwrap();
    let x_goal = data.ee_pose().pos;
    for base in [
        PlannerConfig::first_order_step_apf(&model),
        PlannerConfig::first_order_step_eapf(&model),
    ] {
        let c = with_first_order(
            base,
            FirstOrder {
                attraction: AttractionPoint::EndEffector,
                ..first_order(&base)
            },
        );
        let p = Planner::new(&model, c, Goal::Joint(paper_goal()), paper_start()).unwrap();
        assert_eq!(*p.field_goal(), Goal::Cartesian(x_goal));
        let path = plan_paper(c);
        assert_eq!(path.outcome, Outcome::Reached, "{:?}", path.outcome);
        forward_kinematics(&model, &mut data, &path.waypoints.last().unwrap().q).unwrap();
        assert!((data.ee_pose().pos - x_goal).norm() <= c.ee_tolerance + 1e-12);
        assert!(min_path_clearance(&path, &obstacles) > 0.0);
    }
}

#[test]
fn every_reading_is_solvable_on_the_paper_scene() {
    // Both signs, both differences, both commands: no numerical failure
    // (the paper's sign is kept solvable by the safeguard); outcomes typed.
    let model = gen3::<f64>();
    for (fo, sign) in all_readings() {
        let mut c = with_first_order(PlannerConfig::eapf(&model), fo);
        c.velocity_sign = sign;
        c.virtual_mass = 5.0; // 1 + γ k_a, valid for both signs
        c.max_steps = 3000;
        let p = plan_paper(c);
        assert!(p
            .waypoints
            .iter()
            .all(|w| w.q.iter().all(|x| x.is_finite())));
        assert!(
            p.min_clearance > -1e-9,
            "{fo:?} {sign:?}: {}",
            p.min_clearance
        );
    }
}

#[test]
fn streaming_steps_reproduce_the_whole_path_and_snapshots_continue() {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    for cfg in [
        PlannerConfig::first_order_step_eapf(&model),
        PlannerConfig::first_order_velocity_eapf(&model),
    ] {
        let path = plan_paper(cfg);
        let mut p = Planner::new(&model, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
        let mut last = SVector::zeros();
        let mut snap = None;
        let mut at_snap = Vec::new();
        for k in 0..path.steps {
            let out = p.step(&model, &arm, &obstacles).unwrap();
            last = out.q;
            if k == 40 {
                snap = Some(p.snapshot());
            }
            if k > 40 && k <= 60 {
                at_snap.push(out.q);
            }
            if out.status == StepStatus::Reached {
                break;
            }
        }
        assert_eq!(last, path.waypoints.last().unwrap().q);
        let mut r = Planner::new(&model, cfg, Goal::Joint(paper_goal()), paper_start()).unwrap();
        r.restore(&snap.unwrap()).unwrap();
        for q in at_snap {
            assert_eq!(r.step(&model, &arm, &obstacles).unwrap().q, q);
        }
    }
}

#[test]
fn f32_first_order_reaches_the_paper_goal() {
    let model = gen3::<f32>();
    let arm = gen3_capsules::<f32>();
    let obstacles = paper_obstacles::<f32>().unwrap();
    let path: PlannedPath<f32, 7, 2048> = plan(
        &model,
        &arm,
        &obstacles,
        PlannerConfig::first_order_step_eapf(&model),
        Goal::Joint(paper_goal()),
        paper_start(),
        0.005,
    )
    .unwrap();
    assert_eq!(path.outcome, Outcome::Reached);
}

#[test]
fn bad_first_order_settings_give_typed_errors() {
    let model = gen3::<f64>();
    let start = paper_start::<f64>();
    for (step, nonfinite) in [
        (0.0, false),
        (-0.01, false),
        (f64::NAN, true),
        (f64::INFINITY, true),
    ] {
        let mut c = PlannerConfig::first_order_step_eapf(&model);
        c.scheme = IntegrationScheme::FirstOrder(FirstOrder {
            command: FirstOrderCommand::NormalisedStep {
                step,
                braking: 0.05,
            },
            ..FirstOrder::normalised_step()
        });
        let e = Planner::new(&model, c, Goal::Joint(paper_goal()), start).unwrap_err();
        if nonfinite {
            assert!(matches!(e, Error::NonFinite(_)), "{e:?}");
        } else {
            assert!(matches!(e, Error::OutOfRange(_)), "{e:?}");
        }
    }
    // The start/goal refusal and the guard are the shared ones: a goal
    // inside an obstacle is refused under the first-order scheme too.
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let mut data = ArmData::new();
    forward_kinematics(&model, &mut data, &paper_goal()).unwrap();
    let inside = [Obstacle::fixed(
        eapf_core::geometry::Shape::sphere(data.ee_pose().pos, 0.05).unwrap(),
    )];
    let mut p = Planner::new(
        &model,
        PlannerConfig::first_order_step_eapf(&model),
        Goal::Joint(paper_goal()),
        start,
    )
    .unwrap();
    assert!(matches!(
        p.step(&model, &arm, &inside),
        Err(Error::GoalInCollision(_))
    ));
    let _ = obstacles;
}
