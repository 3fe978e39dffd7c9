//! Plan → optimise with a moving obstacle: the optimised trajectory keeps the
//! planned path but not its timing, so the pipeline re-checks it at its own
//! times against the obstacles where they are then. Whatever it returns is
//! clear when executed (checked here independently on the trajectory's own
//! samples), and tracking it on the simulated arm stays clear too; a
//! trajectory that would collide is refused, not returned.

use eapf_core::collision::{arm_clearance, gen3_capsules, CollisionData};
use eapf_core::control::CtcGains;
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::planner::{plan_with, Goal, PlannerConfig, Waypoint};
use eapf_core::Error;
use eapf_sim::pipeline::{plan_and_optimise, track, ClosedLoopConfig, PipelineError};
use eapf_sim::scenes::{paper_scene, Scene};
use eapf_trajopt::{Limits, Options};
use nalgebra::Vector3;

/// The paper's scene plus a 5 cm sphere moving at `speed` m/s along y that
/// reaches the end effector of the static path half way along it.
fn scene_with_crossing_sphere(speed: f64) -> Scene {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let mut scene = paper_scene();
    let mut path: Vec<Waypoint<f64, 7>> = Vec::new();
    plan_with(
        &model,
        &arm,
        &scene.obstacles,
        PlannerConfig::eapf(&model),
        Goal::Joint(scene.goal),
        scene.start,
        0.01,
        |w| {
            path.push(*w);
            Ok(())
        },
    )
    .unwrap();
    let mid = path[path.len() / 2];
    let mut data = ArmData::new();
    let p = forward_kinematics(&model, &mut data, &mid.q).unwrap().pos;
    let v = Vector3::new(0.0, speed, 0.0);
    scene
        .obstacles
        .push(Obstacle::new(Shape::sphere(p - v * mid.t, 0.05).unwrap(), v).unwrap());
    scene.name = format!("paper + sphere crossing at {speed} m/s");
    scene
}

/// Smallest whole-arm clearance of `traj` executed from t = 0 (3001 samples),
/// the obstacles where they are at each sample's time.
fn executed_clearance(
    traj: &eapf_trajopt::OptimisedTrajectory<7>,
    tf: f64,
    obstacles: &[Obstacle<f64>],
) -> f64 {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let (mut data, mut cdata) = (ArmData::new(), CollisionData::new());
    let mut min = f64::INFINITY;
    for k in 0..=3000 {
        let t = tf * k as f64 / 3000.0;
        let q = traj.evaluate(t).unwrap().q;
        let now: Vec<Obstacle<f64>> = obstacles.iter().map(|o| o.advanced(t).unwrap()).collect();
        let r = arm_clearance(&arm, &model, &mut data, &mut cdata, &q, &now)
            .unwrap()
            .unwrap();
        min = min.min(r.min.clearance);
    }
    min
}

/// The planned path of `scene` (obstacles moving on the planner's clock),
/// ending at the goal, and its trajectory optimised with a checker that sees
/// the obstacles only where they start (what the pipeline did before it
/// checked the executed timing).
fn blind_trajectory(scene: &Scene) -> Option<eapf_trajopt::Solution<7>> {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let mut path: Vec<[f64; 7]> = Vec::new();
    plan_with(
        &model,
        &arm,
        &scene.obstacles,
        PlannerConfig::eapf(&model),
        Goal::Joint(scene.goal),
        scene.start,
        0.01,
        |w| {
            path.push(w.q.into());
            Ok(())
        },
    )
    .ok()?;
    path.push(scene.goal.into());
    let mut data = ArmData::new();
    let mut checker = |q: &[f64; 7]| -> Result<f64, Error> {
        Ok(eapf_sim::scenes::clearance(
            &model,
            &arm,
            &mut data,
            &nalgebra::SVector::from(*q),
            &scene.obstacles,
        ))
    };
    eapf_trajopt::optimise(&path, &Limits::paper(), &Options::default(), &mut checker).ok()
}

#[test]
fn an_optimised_trajectory_is_clear_at_its_own_times_or_refused() {
    let model = gen3::<f64>();
    let limits = Limits::paper();
    let mut returned = 0;
    let mut blind_collisions = 0;
    // Spheres crossing the path, and one far off drifting away (harmless).
    let mut scenes: Vec<Scene> = [0.1, 0.15, 0.2]
        .into_iter()
        .map(scene_with_crossing_sphere)
        .collect();
    let mut far = paper_scene();
    far.obstacles.push(
        Obstacle::new(
            Shape::sphere(Vector3::new(-0.6, -0.6, 0.3), 0.05).unwrap(),
            Vector3::new(-0.05, -0.05, 0.0),
        )
        .unwrap(),
    );
    far.name = "paper + sphere drifting away".into();
    scenes.push(far);
    for scene in &scenes {
        if let Some(sol) = blind_trajectory(scene) {
            let c = executed_clearance(&sol.trajectory, sol.duration, &scene.obstacles);
            eprintln!(
                "{}: blind trajectory executed clearance {c:.4} m",
                scene.name
            );
            blind_collisions += usize::from(c < 0.0);
        }
        match plan_and_optimise(
            &model,
            scene,
            PlannerConfig::eapf(&model),
            &limits,
            &Options::default(),
        ) {
            Ok(motion) => {
                returned += 1;
                let tf = motion.solution.duration;
                let min = executed_clearance(&motion.solution.trajectory, tf, &scene.obstacles);
                eprintln!(
                    "{}: T_f = {tf:.3} s, clearance when executed {min:.4} m",
                    scene.name
                );
                assert!(min > 0.0, "{}: executed clearance {min}", scene.name);
                let cfg = ClosedLoopConfig::new(CtcGains::paper_eapf());
                let (_, m) = track(&model, scene, &motion, &cfg, &limits.velocity).unwrap();
                assert!(
                    m.min_clearance > 0.0,
                    "{}: tracked clearance {}",
                    scene.name,
                    m.min_clearance
                );
            }
            Err(PipelineError::Core(Error::Infeasible(why))) => {
                eprintln!("{}: refused ({why})", scene.name);
            }
            Err(e) => panic!("{}: {e:?}", scene.name),
        }
    }
    assert!(returned > 0, "at least one moving scene gives a trajectory");
    assert!(
        blind_collisions > 0,
        "without the timed re-check some returned trajectory would collide"
    );
}
