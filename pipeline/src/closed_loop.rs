//! The paper's pipeline on the host: plan (APF / E-APF) → optimise (minimum
//! jerk + λT) → track (computed torque) on the simulated Gen3.

use crate::scene::{clearance, Scene};
use eapf_core::collision::{gen3_capsules, ArmCapsules, GEN3_CAPSULE_COUNT};
use eapf_core::control::{ComputedTorque, CtcGains, CtcState, IntegralAction};
use eapf_core::geometry::Obstacle;
use eapf_core::kinematics::{ee_jacobian, ArmData};
use eapf_core::model::ArmModel;
use eapf_core::planner::{plan_with, Goal, Outcome, PlannerConfig};
use eapf_core::plant::{Plant, PlantConfig};
use eapf_core::tracking::TrajectoryTracker;
use eapf_core::{Error, Payload};
use eapf_trajopt::{optimise, Limits, Options, Solution, TimedChecker, MAX_CONTROL_POINTS};
use nalgebra::{SVector, Vector3};
use std::time::Instant;

/// Why the pipeline stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum PipelineError {
    /// The planner did not reach the goal.
    Planner(String),
    /// A core or optimiser error.
    Core(Error),
}

impl From<Error> for PipelineError {
    fn from(e: Error) -> Self {
        PipelineError::Core(e)
    }
}

impl std::error::Error for PipelineError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            PipelineError::Planner(_) => None,
            PipelineError::Core(e) => Some(e),
        }
    }
}

impl std::fmt::Display for PipelineError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PipelineError::Planner(s) => write!(f, "planner: {s}"),
            PipelineError::Core(e) => write!(f, "{e}"),
        }
    }
}

/// A planned and optimised motion.
#[derive(Debug, Clone)]
pub struct PlannedMotion {
    /// The planner's waypoints (start … exact goal), rad.
    pub path: Vec<[f64; 7]>,
    /// Planner steps.
    pub planner_steps: u32,
    /// Minimum whole-arm clearance along the planner's path, m.
    pub planner_min_clearance: f64,
    /// Wall time of planning, s.
    pub planning_time: f64,
    /// The optimised trajectory and its figures.
    pub solution: Solution<7>,
    /// Wall time of the optimisation, s.
    pub optimisation_time: f64,
}

/// Plans `scene` with `planner`, then optimises the path under `limits` with
/// `options`; the trajectory is re-checked against the obstacles with the
/// whole-arm capsules. Moving obstacles move on the planner's clock while it
/// plans, and the optimised trajectory, which keeps the path but not its
/// timing, is re-checked at its own times against the obstacles where they
/// are then; a trajectory that would collide is refused
/// ([`PipelineError::Core`] with `Infeasible`), never returned.
pub fn plan_and_optimise(
    model: &ArmModel<f64, 7>,
    scene: &Scene,
    planner: PlannerConfig<f64, 7>,
    limits: &Limits<7>,
    options: &Options,
) -> Result<PlannedMotion, PipelineError> {
    let arm = gen3_capsules::<f64>();
    let t0 = Instant::now();
    let mut waypoints: Vec<[f64; 7]> = Vec::new();
    let p = plan_with(
        model,
        &arm,
        &scene.obstacles,
        planner,
        Goal::Joint(scene.goal),
        scene.start,
        0.01,
        |w| {
            waypoints.push(w.q.into());
            Ok(())
        },
    )?;
    let planning_time = t0.elapsed().as_secs_f64();
    if p.outcome != Outcome::Reached {
        return Err(PipelineError::Planner(format!("{:?}", p.outcome)));
    }
    let mut path = waypoints;
    // End exactly at the goal (the planner stops within its tolerance).
    let goal: [f64; 7] = scene.goal.into();
    if path.last() != Some(&goal) {
        path.push(goal);
    }
    let mut data = ArmData::new();
    let obstacles = scene.obstacles.clone();
    let moving = obstacles.iter().any(|o| *o.velocity() != Vector3::zeros());
    let t1 = Instant::now();
    let solution = if moving {
        let mut now = obstacles.clone();
        let mut checker = TimedChecker(|t: f64, q: &[f64; 7]| -> Result<f64, Error> {
            for (n, o) in now.iter_mut().zip(&obstacles) {
                *n = o.advanced(t)?;
            }
            Ok(clearance(model, &arm, &mut data, &SVector::from(*q), &now))
        });
        optimise(&path, limits, options, &mut checker)?
    } else {
        let mut checker = |q: &[f64; 7]| -> Result<f64, Error> {
            Ok(clearance(
                model,
                &arm,
                &mut data,
                &SVector::from(*q),
                &obstacles,
            ))
        };
        optimise(&path, limits, options, &mut checker)?
    };
    Ok(PlannedMotion {
        path,
        planner_steps: p.steps,
        planner_min_clearance: p.min_clearance,
        planning_time,
        solution,
        optimisation_time: t1.elapsed().as_secs_f64(),
    })
}

/// Settings of a closed-loop run.
#[derive(Debug, Clone, Copy)]
pub struct ClosedLoopConfig {
    /// Computed-torque gains.
    pub gains: CtcGains<f64, 7>,
    /// Clamp torques at the Gen3's effort limits (39 / 9 N·m).
    pub saturate: bool,
    /// Control period, s (default 1 ms).
    pub control_period: f64,
    /// The plant (RK4 step, payload and friction mismatch).
    pub plant: PlantConfig<f64, 7>,
    /// Time simulated after the trajectory ends, s (default 1 s).
    pub settle_time: f64,
    /// The arm is at the goal when `‖q − q_g‖∞` is below this, rad (default 0.01).
    pub goal_tolerance: f64,
    /// Integral action of the computed-torque law (default off, the paper's law).
    pub integral: IntegralAction<f64, 7>,
    /// The payload the controller's model carries (default none; the plant's
    /// own payload is in `plant`).
    pub controller_payload: Payload<f64>,
}

impl ClosedLoopConfig {
    /// 1 ms control with the given gains, saturation on, exact plant.
    pub fn new(gains: CtcGains<f64, 7>) -> Self {
        Self {
            gains,
            saturate: true,
            control_period: 1e-3,
            plant: PlantConfig::default(),
            settle_time: 1.0,
            goal_tolerance: 0.01,
            integral: IntegralAction::off(),
            controller_payload: Payload::none(),
        }
    }
}

/// One sample of a closed-loop run (all in the base frame, SI units).
#[derive(Debug, Clone, Copy)]
pub struct LoopSample {
    /// Time, s.
    pub t: f64,
    /// Measured q, rad.
    pub q: [f64; 7],
    /// Measured q̇, rad/s.
    pub qd: [f64; 7],
    /// Reference q_d, rad.
    pub q_des: [f64; 7],
    /// Reference q̇_d, rad/s.
    pub qd_des: [f64; 7],
    /// Reference q̈_d, rad/s².
    pub qdd_des: [f64; 7],
    /// Applied torque, N·m.
    pub tau: [f64; 7],
    /// End-effector position, m.
    pub ee: [f64; 3],
    /// End-effector velocity, m/s.
    pub ee_velocity: [f64; 3],
    /// End-effector distance to the goal pose's end effector, m.
    pub ee_goal_distance: f64,
    /// End-effector speed relative to the (static) goal, m/s.
    pub ee_goal_speed: f64,
    /// End-effector distance to the closest obstacle's surface, m.
    pub ee_obstacle_distance: f64,
    /// End-effector speed relative to that obstacle, m/s.
    pub ee_obstacle_speed: f64,
    /// Minimum whole-arm clearance, m.
    pub arm_clearance: f64,
    /// Saturated joints (bit mask).
    pub saturated: u32,
}

/// Figures of a closed-loop run.
#[derive(Debug, Clone, Copy, Default)]
pub struct LoopMetrics {
    /// Trajectory duration T_f, s.
    pub duration: f64,
    /// First time after which `‖q − q_g‖∞` stays below the tolerance, s (NaN if never).
    pub time_to_goal: f64,
    /// RMS of `‖q_d − q‖` over the run, rad.
    pub tracking_rms: f64,
    /// Max of `‖q_d − q‖∞`, rad.
    pub tracking_max: f64,
    /// ∫‖q⃛_d‖² dt of the reference, rad²/s⁵.
    pub jerk_integral: f64,
    /// Peak |q̇| measured, rad/s.
    pub peak_speed: f64,
    /// Peak |q̈| of the reference, rad/s².
    pub peak_acceleration: f64,
    /// Peak |τ|, N·m.
    pub peak_torque: f64,
    /// Minimum whole-arm clearance along the tracked motion, m.
    pub min_clearance: f64,
    /// Control ticks with a saturated joint.
    pub saturated_ticks: usize,
    /// Final `‖q − q_g‖∞`, rad.
    pub final_error: f64,
    /// Final end-effector distance to the goal's end effector, m.
    pub final_ee_error: f64,
    /// Joint limits respected (position and the velocity limit given).
    pub within_limits: bool,
}

/// The end effector relative to the goal-free world at one instant: its
/// position and velocity, the obstacle closest to it and the whole-arm
/// clearance (base frame, SI units). Shared by the native closed loop and the
/// controller FMU so both report the same figures.
#[derive(Debug, Clone, Copy)]
pub struct EeProximity {
    /// End-effector position, m.
    pub ee: Vector3<f64>,
    /// End-effector linear velocity `J_v q̇`, m/s.
    pub ee_velocity: Vector3<f64>,
    /// Closest obstacle to the end effector: index in the slice, distance to
    /// its surface (m) and its velocity (m/s); `None` without obstacles.
    pub closest: Option<(usize, f64, Vector3<f64>)>,
    /// Minimum whole-arm clearance, m (`+inf` without obstacles).
    pub arm_clearance: f64,
}

/// Computes [`EeProximity`] at `q` (rad), `qd` (rad/s) against `obstacles`.
pub fn ee_proximity(
    model: &ArmModel<f64, 7>,
    arm: &ArmCapsules<f64, GEN3_CAPSULE_COUNT>,
    data: &mut ArmData<f64, 7>,
    q: &SVector<f64, 7>,
    qd: &SVector<f64, 7>,
    obstacles: &[Obstacle<f64>],
) -> Result<EeProximity, Error> {
    let j = ee_jacobian(model, data, q)?;
    let ee = data.ee_pose().pos;
    let ee_velocity: Vector3<f64> = Vector3::new(
        (0..7).map(|c| j[(0, c)] * qd[c]).sum(),
        (0..7).map(|c| j[(1, c)] * qd[c]).sum(),
        (0..7).map(|c| j[(2, c)] * qd[c]).sum(),
    );
    let mut closest: Option<(usize, f64, Vector3<f64>)> = None;
    for (k, o) in obstacles.iter().enumerate() {
        let pq = o.point_query(&ee)?;
        if closest.is_none_or(|(_, d, _)| pq.distance < d) {
            closest = Some((k, pq.distance, *o.velocity()));
        }
    }
    let arm_clearance = clearance(model, arm, data, q, obstacles);
    Ok(EeProximity {
        ee,
        ee_velocity,
        closest,
        arm_clearance,
    })
}

/// When the controller sees the plant's state, in the terms of a co-simulation
/// master that exchanges values between a plant FMU and a controller FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StepOrder {
    /// At every tick `t_k` the controller computes τ from the plant's state at
    /// `t_k`, then the plant steps with that τ: the order of a master that reads
    /// the plant, sets the controller, reads τ, sets it on the plant, then
    /// steps both (Gauss–Seidel, fmpy's master in scripts/run_paper_scenario.py).
    #[default]
    ReadThenStep,
    /// A master that steps every FMU and then exchanges values (Jacobi:
    /// libcosim's and Ecos's fixed-step algorithms): the controller's outputs
    /// are read right after its step to `t_k`, while its inputs still hold the
    /// plant's state at `t_{k-1}`, so the plant steps from `t_k` with
    /// τ(`t_k`, q(`t_{k-1}`), q̇(`t_{k-1}`)); at `t_0` the initialisation
    /// exchange gives τ(`t_0`, q(`t_0`), q̇(`t_0`)). The measurement is one step
    /// old; the reference (q_d, q̇_d, q̈_d at `t_k`) is not.
    StepThenExchange,
}

/// Tracks `motion` on the simulated Gen3 from the trajectory's start at rest.
/// `velocity_limit` is checked on the measured motion (rad/s).
pub fn track(
    model: &ArmModel<f64, 7>,
    scene: &Scene,
    motion: &PlannedMotion,
    config: &ClosedLoopConfig,
    velocity_limit: &[f64; 7],
) -> Result<(Vec<LoopSample>, LoopMetrics), Error> {
    track_in_order(
        model,
        scene,
        motion,
        config,
        velocity_limit,
        StepOrder::ReadThenStep,
    )
}

/// [`track`] with the controller seeing the plant as a co-simulation master
/// of the given [`StepOrder`] would let it. Every sample and metric is of the
/// plant's true state at `t_k`; only the state τ is computed from follows
/// `order`.
pub fn track_in_order(
    model: &ArmModel<f64, 7>,
    scene: &Scene,
    motion: &PlannedMotion,
    config: &ClosedLoopConfig,
    velocity_limit: &[f64; 7],
    order: StepOrder,
) -> Result<(Vec<LoopSample>, LoopMetrics), Error> {
    let arm = gen3_capsules::<f64>();
    let traj = motion.solution.trajectory.clone();
    let tracker: TrajectoryTracker<f64, 7, MAX_CONTROL_POINTS> = TrajectoryTracker::new(
        traj,
        ComputedTorque::new(config.gains, config.saturate)?.with_integral(config.integral)?,
    );
    let mut ctc_state = CtcState::new();
    let controller_model = model.with_payload(&config.controller_payload)?;
    let mut ctl_data = ArmData::new();
    let q0 = SVector::from(tracker.trajectory().start());
    let mut plant = Plant::new(model, q0, SVector::zeros(), config.plant)?;
    let mut data = ArmData::new();
    let mut cdata = ArmData::new();
    let goal = scene.goal;
    let ee_goal = {
        eapf_core::kinematics::forward_kinematics(model, &mut data, &goal)?;
        data.ee_pose().pos
    };
    let dt = config.control_period;
    let duration = tracker.trajectory().duration();
    let steps = ((duration + config.settle_time) / dt).ceil() as usize;
    let mut samples = Vec::with_capacity(steps + 1);
    let mut m = LoopMetrics {
        duration,
        time_to_goal: f64::NAN,
        min_clearance: f64::INFINITY,
        within_limits: true,
        jerk_integral: motion.solution.jerk_integral,
        ..Default::default()
    };
    let mut sq_sum = 0.0;
    let mut inside_since: Option<f64> = None;
    // The plant's state the controller last received (StepThenExchange).
    let mut seen = (*plant.q(), *plant.qd());
    for k in 0..=steps {
        let t = k as f64 * dt;
        let q = *plant.q();
        let qd = *plant.qd();
        let (q_in, qd_in) = match order {
            StepOrder::ReadThenStep => (q, qd),
            StepOrder::StepThenExchange => seen,
        };
        seen = (q, qd);
        let out = tracker.update_with_state(
            &controller_model,
            &mut ctl_data,
            &mut ctc_state,
            t,
            dt,
            &q_in,
            &qd_in,
        )?;
        let obstacles: Vec<_> = scene
            .obstacles
            .iter()
            .map(|o| o.advanced(t).expect("finite"))
            .collect();
        let prox = ee_proximity(model, &arm, &mut cdata, &q, &qd, &obstacles)?;
        let (ee, eev, clr) = (prox.ee, prox.ee_velocity, prox.arm_clearance);
        let best = prox
            .closest
            .map_or((f64::INFINITY, Vector3::zeros()), |(_, d, v)| (d, v));
        let e = out.reference.q - q;
        sq_sum += e.norm_squared();
        m.tracking_max = m.tracking_max.max(e.amax());
        m.peak_speed = m.peak_speed.max(qd.amax());
        m.peak_acceleration = m.peak_acceleration.max(out.reference.qdd.amax());
        m.peak_torque = m.peak_torque.max(out.control.tau.amax());
        m.min_clearance = m.min_clearance.min(clr);
        if out.control.saturated != 0 {
            m.saturated_ticks += 1;
        }
        if !model.within_position_limits(&q) || (0..7).any(|i| qd[i].abs() > velocity_limit[i]) {
            m.within_limits = false;
        }
        let err = (q - goal).amax();
        if err < config.goal_tolerance {
            inside_since.get_or_insert(t);
        } else {
            inside_since = None;
        }
        samples.push(LoopSample {
            t,
            q: q.into(),
            qd: qd.into(),
            q_des: out.reference.q.into(),
            qd_des: out.reference.qd.into(),
            qdd_des: out.reference.qdd.into(),
            tau: out.control.tau.into(),
            ee: ee.into(),
            ee_velocity: eev.into(),
            ee_goal_distance: (ee - ee_goal).norm(),
            ee_goal_speed: eev.norm(),
            ee_obstacle_distance: best.0,
            ee_obstacle_speed: (eev - best.1).norm(),
            arm_clearance: clr,
            saturated: out.control.saturated,
        });
        if k < steps {
            plant.step(&out.control.tau, dt)?;
        }
    }
    m.tracking_rms = (sq_sum / samples.len() as f64).sqrt();
    m.time_to_goal = inside_since.unwrap_or(f64::NAN);
    let last = samples.last().expect("at least one sample");
    m.final_error = (SVector::from(last.q) - goal).amax();
    m.final_ee_error = last.ee_goal_distance;
    Ok((samples, m))
}

/// Writes samples as CSV (header + one row per sample).
pub fn write_csv(path: &std::path::Path, samples: &[LoopSample]) -> std::io::Result<()> {
    use std::io::Write;
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut head = vec!["t".to_string()];
    for name in ["q", "qd", "q_des", "qd_des", "qdd_des", "tau"] {
        head.extend((1..=7).map(|i| format!("{name}_{i}")));
    }
    for name in ["ee", "ee_velocity"] {
        head.extend(["x", "y", "z"].iter().map(|c| format!("{name}_{c}")));
    }
    head.extend(
        [
            "ee_goal_distance",
            "ee_goal_speed",
            "ee_obstacle_distance",
            "ee_obstacle_speed",
            "arm_clearance",
            "saturated",
        ]
        .iter()
        .map(|s| s.to_string()),
    );
    writeln!(f, "{}", head.join(","))?;
    for s in samples {
        let mut row = vec![format!("{:.6}", s.t)];
        for v in [&s.q, &s.qd, &s.q_des, &s.qd_des, &s.qdd_des, &s.tau] {
            row.extend(v.iter().map(|x| format!("{x:.9e}")));
        }
        for v in [&s.ee, &s.ee_velocity] {
            row.extend(v.iter().map(|x| format!("{x:.9e}")));
        }
        for x in [
            s.ee_goal_distance,
            s.ee_goal_speed,
            s.ee_obstacle_distance,
            s.ee_obstacle_speed,
            s.arm_clearance,
        ] {
            row.push(format!("{x:.9e}"));
        }
        row.push(s.saturated.to_string());
        writeln!(f, "{}", row.join(","))?;
    }
    Ok(())
}
