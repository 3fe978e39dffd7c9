//! Runs one planner variant on one scene and measures the result.

use crate::scenes::{clearance, Scene};
use eapf_core::collision::{gen3_capsules, CollisionData};
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::model::ArmModel;
use eapf_core::planner::{Goal, Planner, PlannerConfig, StepStatus};
use nalgebra::SVector;
use std::time::Instant;

/// Figures of one planning run.
#[derive(Debug, Clone, Default)]
pub struct RunReport {
    /// Reached the goal (planner status `Reached`).
    pub reached: bool,
    /// The planner reported a collision (blocked at the margin), or the
    /// independent check found a penetration.
    pub collided: bool,
    /// The independent check along the path found a capsule inside an
    /// obstacle, the table or another capsule (clearance < 0).
    pub penetrated: bool,
    /// The planner refused the start or the goal (in collision).
    pub refused: bool,
    /// Joint positions always within limits and speeds within the planner's limits.
    pub within_limits: bool,
    /// Ended in a local minimum (`Stalled`).
    pub stalled: bool,
    /// Final `‖q − q_g‖∞`, rad.
    pub final_joint_error: f64,
    /// Final end-effector distance to the goal pose's end effector, m.
    pub final_ee_error: f64,
    /// Joint-space path length `Σ ‖Δq‖`, rad.
    pub path_length_joint: f64,
    /// End-effector path length, m.
    pub path_length_ee: f64,
    /// Minimum whole-arm clearance along the path (obstacles and table), m.
    pub min_clearance: f64,
    /// Minimum clearance of the self-collision pairs along the path, m.
    pub min_self_clearance: f64,
    /// Peak joint speed of the virtual motion, rad/s.
    pub peak_speed: f64,
    /// Direction reversals per joint (sign changes of q̇ beyond ±1e-3 rad/s).
    pub reversals: [u32; 7],
    /// End-effector turns sharper than [`SHARP_TURN_DEG`] along the path
    /// resampled every [`TURN_RESAMPLE`] m (so the count does not depend on the
    /// step size of the scheme).
    pub sharp_turns: u32,
    /// Path jerk `∫‖q⃛‖² dt` over the planner's virtual time, by third
    /// differences of the visited configurations at the planner's dt, rad²/s⁵.
    pub path_jerk: f64,
    /// Mean whole-arm clearance over the visited configurations, m.
    pub mean_clearance: f64,
    /// Virtual time at which the planner reported `Reached`, s (NaN otherwise).
    pub time_to_goal: f64,
    /// Planner steps.
    pub steps: u32,
    /// Escapes used.
    pub escapes: u32,
    /// Wall time of the planning loop, s.
    pub compute_time: f64,
    /// Every visited configuration (for plots), rad.
    pub path: Vec<SVector<f64, 7>>,
    /// Virtual time of each visited configuration, s.
    pub times: Vec<f64>,
}

impl RunReport {
    /// Success as the benchmark counts it: reached, no collision, within limits.
    pub fn success(&self) -> bool {
        self.reached && !self.collided && self.within_limits
    }
}

/// Turn angle above which an end-effector turn counts as sharp, degrees.
pub const SHARP_TURN_DEG: f64 = 45.0;

/// Resampling distance of the end-effector path for the turn count, m.
pub const TURN_RESAMPLE: f64 = 1e-3;

/// Sharp turns of a polyline: points are kept when at least `spacing` from
/// the last kept one, and a turn is the angle between consecutive kept
/// segments.
pub fn sharp_turns(points: &[nalgebra::Vector3<f64>], spacing: f64, degrees: f64) -> u32 {
    let mut kept: Vec<nalgebra::Vector3<f64>> = Vec::new();
    for p in points {
        if kept.last().is_none_or(|k| (p - k).norm() >= spacing) {
            kept.push(*p);
        }
    }
    let cos_limit = degrees.to_radians().cos();
    kept.windows(3)
        .filter(|w| {
            let (a, b) = (w[1] - w[0], w[2] - w[1]);
            a.dot(&b) < cos_limit * a.norm() * b.norm()
        })
        .count() as u32
}

/// `∫‖q⃛‖² dt` of configurations sampled every `dt`, by third differences.
pub fn path_jerk(path: &[SVector<f64, 7>], dt: f64) -> f64 {
    path.windows(4)
        .map(|w| (w[3] - w[2] * 3.0 + w[1] * 3.0 - w[0]).norm_squared())
        .sum::<f64>()
        / dt.powi(5)
}

/// Plans `scene` with `config` step by step (moving obstacles advance by the
/// planner's dt each step; virtual time is taken as real time for them).
pub fn run(
    model: &ArmModel<f64, 7>,
    scene: &Scene,
    config: PlannerConfig<f64, 7>,
    keep_path: bool,
) -> RunReport {
    let arm = gen3_capsules::<f64>();
    let mut data = ArmData::new();
    let mut rep = RunReport {
        within_limits: true,
        min_clearance: f64::INFINITY,
        min_self_clearance: f64::INFINITY,
        ..Default::default()
    };
    let mut planner = match Planner::new(model, config, Goal::Joint(scene.goal), scene.start) {
        Ok(p) => p,
        Err(_) => return rep,
    };
    forward_kinematics(model, &mut data, &scene.goal).expect("finite goal");
    let ee_goal = data.ee_pose().pos;
    forward_kinematics(model, &mut data, &scene.start).expect("finite start");
    let mut ee_prev = data.ee_pose().pos;
    let mut obstacles = scene.obstacles.clone();
    let mut q_prev = scene.start;
    let mut sign = [0i8; 7];
    if keep_path {
        rep.path.push(scene.start);
        rep.times.push(0.0);
    }
    let t0 = Instant::now();
    let mut last_status = StepStatus::Moving;
    for _ in 0..config.max_steps {
        let out = match planner.step(model, &arm, &obstacles) {
            Ok(o) => o,
            Err(e) => {
                rep.refused = matches!(
                    e,
                    eapf_core::Error::StartInCollision(_) | eapf_core::Error::GoalInCollision(_)
                );
                break;
            }
        };
        last_status = out.status;
        if matches!(
            out.status,
            StepStatus::Reached | StepStatus::Stalled | StepStatus::Collision
        ) {
            break;
        }
        for o in obstacles.iter_mut() {
            *o = o.advanced(config.dt).expect("finite");
        }
        rep.path_length_joint += (out.q - q_prev).norm();
        q_prev = out.q;
        rep.peak_speed = rep.peak_speed.max(out.qd.amax());
        #[allow(clippy::needless_range_loop)] // four arrays indexed by joint
        for i in 0..7 {
            let s = if out.qd[i] > 1e-3 {
                1
            } else if out.qd[i] < -1e-3 {
                -1
            } else {
                0
            };
            if s != 0 {
                if sign[i] != 0 && s != sign[i] {
                    rep.reversals[i] += 1;
                }
                sign[i] = s;
            }
            if out.qd[i].abs() > config.velocity_limit[i] * (1.0 + 1e-9) {
                rep.within_limits = false;
            }
        }
        if !model.within_position_limits(&out.q) {
            rep.within_limits = false;
        }
        if keep_path {
            rep.path.push(out.q);
            rep.times.push(planner.time());
        }
    }
    if matches!(last_status, StepStatus::Reached) {
        rep.time_to_goal = planner.time();
    } else {
        rep.time_to_goal = f64::NAN;
    }
    rep.compute_time = t0.elapsed().as_secs_f64();
    // Clearance along the visited path against the obstacles as they were then
    // (recomputed independently of the planner's own report).
    let mut obs = scene.obstacles.clone();
    if keep_path {
        let mut ee = Vec::with_capacity(rep.path.len());
        let mut sum = 0.0;
        for q in &rep.path {
            let c = clearance(model, &arm, &mut data, q, &obs);
            sum += c;
            rep.min_clearance = rep.min_clearance.min(c);
            let mut placed = CollisionData::new();
            placed.update(&arm, model, &mut data, q).expect("finite");
            if let Some(p) = placed.self_clearance(&arm).expect("finite") {
                rep.min_self_clearance = rep.min_self_clearance.min(p.clearance);
            }
            forward_kinematics(model, &mut data, q).expect("finite");
            rep.path_length_ee += (data.ee_pose().pos - ee_prev).norm();
            ee_prev = data.ee_pose().pos;
            ee.push(ee_prev);
            for o in obs.iter_mut() {
                *o = o.advanced(config.dt).expect("finite");
            }
        }
        rep.mean_clearance = sum / rep.path.len() as f64;
        rep.sharp_turns = sharp_turns(&ee, TURN_RESAMPLE, SHARP_TURN_DEG);
        rep.path_jerk = path_jerk(&rep.path, config.dt);
    } else {
        rep.min_clearance = f64::NAN; // measured along the kept path only
        rep.min_self_clearance = f64::NAN;
        rep.mean_clearance = f64::NAN;
        rep.path_jerk = f64::NAN;
    }
    let q_end = *planner.q();
    rep.penetrated = rep.min_clearance < 0.0 || rep.min_self_clearance < 0.0;
    rep.collided = matches!(last_status, StepStatus::Collision) || rep.penetrated;
    rep.reached = matches!(last_status, StepStatus::Reached);
    rep.stalled = matches!(last_status, StepStatus::Stalled);
    rep.steps = planner.steps();
    rep.escapes = planner.escapes();
    rep.final_joint_error = (q_end - scene.goal).amax();
    forward_kinematics(model, &mut data, &q_end).expect("finite");
    rep.final_ee_error = (data.ee_pose().pos - ee_goal).norm();
    rep
}
