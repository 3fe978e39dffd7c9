//! The controller at run time, in both modes: plan-then-track (plan and
//! optimise at initialisation, then track with computed torque) and
//! reactive (a streaming planner steps with the communication steps).

use super::config::ControllerConfig;
use super::variables::{status, ControllerOutputs, ObstacleInputs, OBSTACLE_SLOTS};
use crate::fmi::{ModelError, Values};
use eapf_core::collision::{gen3_capsules, ArmCapsules, GEN3_CAPSULE_COUNT};
use eapf_core::control::{CtcState, JointReference};
use eapf_core::gen3::{self, DOF};
use eapf_core::geometry::Obstacle;
use eapf_core::kinematics::{forward_kinematics, ArmData};
use eapf_core::model::ArmModel;
use eapf_core::planner::{Goal, Planner, PlannerOutput, StepStatus};
use eapf_core::plant::MAX_SUBSTEPS_PER_STEP;
use eapf_core::tracking::TrajectoryTracker;
use eapf_pipeline::{ee_proximity, plan_and_optimise, PipelineError, Scene};
use eapf_trajopt::MAX_CONTROL_POINTS;
use nalgebra::{SVector, Vector3};

/// Distance and clearance reported when no obstacle is active, m (outputs
/// must stay finite for importers).
pub const NO_OBSTACLE_DISTANCE: f64 = 1e9;

/// The obstacle inputs of all slots at one instant: per slot position (3)
/// then velocity (3), m and m/s, base frame.
pub type ObstacleInputValues = [[f64; 6]; OBSTACLE_SLOTS];

/// Reads the obstacle inputs.
pub fn read_obstacle_inputs(
    inputs: &[ObstacleInputs; OBSTACLE_SLOTS],
    values: &Values,
) -> Result<ObstacleInputValues, ModelError> {
    let mut out = [[0.0; 6]; OBSTACLE_SLOTS];
    for (o, h) in out.iter_mut().zip(inputs) {
        let p = values.get(h.position)?;
        let v = values.get(h.velocity)?;
        *o = [p[0], p[1], p[2], v[0], v[1], v[2]];
    }
    Ok(out)
}

/// Everything the controller outputs at one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ControllerOutput {
    /// Torques, N·m.
    pub tau: [f64; DOF],
    /// Reference angles, rad.
    pub q_d: [f64; DOF],
    /// Reference velocities, rad/s.
    pub qd_d: [f64; DOF],
    /// Reference accelerations, rad/s².
    pub qdd_d: [f64; DOF],
    /// End-effector position, m, base frame.
    pub ee: [f64; 3],
    /// End-effector velocity, m/s, base frame.
    pub ee_velocity: [f64; 3],
    /// Distance to the goal's end effector, m.
    pub goal_distance: f64,
    /// Speed relative to the goal, m/s.
    pub goal_speed: f64,
    /// Distance to the closest obstacle's surface, m.
    pub obstacle_distance: f64,
    /// Speed relative to it, m/s.
    pub obstacle_speed: f64,
    /// Its slot (0 none).
    pub closest_obstacle: i32,
    /// Whole-arm clearance, m.
    pub min_clearance: f64,
    /// Status ([`status`]).
    pub status: i32,
    /// T_f, s.
    pub t_f: f64,
    /// Saturation mask.
    pub saturated: i32,
    /// ‖q − q_goal‖∞, rad.
    pub goal_error: f64,
}

impl ControllerOutput {
    /// Writes all outputs.
    pub fn write(&self, o: &ControllerOutputs, values: &mut Values) -> Result<(), ModelError> {
        values.set(o.tau, self.tau)?;
        values.set(o.q_d, self.q_d)?;
        values.set(o.qd_d, self.qd_d)?;
        values.set(o.qdd_d, self.qdd_d)?;
        values.set(o.ee_position, self.ee)?;
        values.set(o.ee_velocity, self.ee_velocity)?;
        values.set(o.goal_distance, self.goal_distance)?;
        values.set(o.goal_speed, self.goal_speed)?;
        values.set(o.obstacle_distance, self.obstacle_distance)?;
        values.set(o.obstacle_speed, self.obstacle_speed)?;
        values.set(o.closest_obstacle, self.closest_obstacle)?;
        values.set(o.min_clearance, self.min_clearance)?;
        values.set(o.status, self.status)?;
        values.set(o.t_f, self.t_f)?;
        values.set(o.saturated, self.saturated)?;
        values.set(o.goal_error, self.goal_error)?;
        Ok(())
    }
}

pub(super) type Tracker = TrajectoryTracker<f64, DOF, MAX_CONTROL_POINTS>;

/// Where the controller is.
#[derive(Debug, Clone)]
pub(super) enum Phase {
    /// Not planned yet.
    Unplanned,
    /// Tracking a trajectory planned from `from`.
    Tracking {
        tracker: Box<Tracker>,
        from: SVector<f64, DOF>,
    },
    /// Holding `q` with `status` (stalled / error) after a failure.
    Holding {
        q: SVector<f64, DOF>,
        status: i32,
        from: SVector<f64, DOF>,
    },
    /// Reactive planner.
    Reactive(Box<Reactive>),
}

/// The reactive planner. Its FMU state is constant-size: the planner's
/// snapshot plus the fields below; the configuration and goal come from the
/// parameters, which the FMU state carries as values.
#[derive(Debug, Clone)]
pub(super) struct Reactive {
    pub(super) planner: Planner<f64, DOF>,
    /// At least one communication step was committed (the first one always
    /// synchronises the planner to the measured state).
    pub(super) started: bool,
    /// Last status (for logging transitions) and when the goal was reached.
    pub(super) last_status: i32,
    pub(super) reached_at: f64,
}

/// The reactive step computed for the outputs at the current instant,
/// reused when the step is committed with the same measured state and
/// obstacles (so one planner step is evaluated per tick, not two).
#[derive(Debug, Clone)]
struct PendingStep {
    q: SVector<f64, DOF>,
    qd: SVector<f64, DOF>,
    motion: heapless::Vec<[f64; 6], OBSTACLE_SLOTS>,
    planner: Planner<f64, DOF>,
    output: PlannerOutput<f64, DOF>,
}

/// The controller: configuration, kinematic workspaces, phase and time.
#[derive(Debug, Clone)]
pub struct Controller {
    pub(super) cfg: ControllerConfig,
    pub(super) model: ArmModel<f64, DOF>,
    arm: ArmCapsules<f64, GEN3_CAPSULE_COUNT>,
    data: ArmData<f64, DOF>,
    cdata: ArmData<f64, DOF>,
    ee_goal: Vector3<f64>,
    /// Time since the start of the run, s (the master's t + h after a step).
    pub(super) time: f64,
    /// Communication point of the first step (the run's time origin).
    pub(super) t0: Option<f64>,
    pub(super) phase: Phase,
    /// Initialisation is over: the plan is frozen.
    pub(super) initialised: bool,
    pub(super) messages: Vec<String>,
    /// Why the last plan failed (reported at the end of initialisation).
    failure: Option<String>,
    pending: Option<PendingStep>,
    /// The integral of the joint error (integral action; zero while off).
    pub(super) ctc: CtcState<f64, DOF>,
    /// The reference of the last evaluation and what it was for (time,
    /// measured q, q̇, obstacle inputs): `advance` commits the integral with
    /// it instead of evaluating again.
    last_reference: Option<EvaluatedReference>,
}

/// The control period passed when only the outputs are computed: the
/// integral's update is discarded there (`advance` commits it with the real
/// step), and the torques do not depend on it.
const EVALUATION_DT: f64 = 1.0;

/// A reference and what it was computed for: time, measured q, q̇ and the
/// obstacle inputs.
type EvaluatedReference = (
    f64,
    SVector<f64, DOF>,
    SVector<f64, DOF>,
    ObstacleInputValues,
    JointReference<f64, DOF>,
);

pub(super) fn arr(v: &SVector<f64, DOF>) -> [f64; DOF] {
    (*v).into()
}

fn status_of(s: StepStatus) -> i32 {
    match s {
        StepStatus::Moving | StepStatus::Escaping => status::TRACKING,
        StepStatus::Reached => status::REACHED,
        StepStatus::Stalled => status::STALLED,
        StepStatus::Collision => status::ERROR,
    }
}

impl Controller {
    /// A controller from its configuration (nothing planned yet).
    pub fn new(cfg: ControllerConfig) -> Result<Self, ModelError> {
        // The controller's model carries the declared payload (the planner
        // and the proximity figures use only its kinematics, which a payload
        // does not change).
        let model = gen3::gen3::<f64>().with_payload(&cfg.model_payload)?;
        let mut data = ArmData::new();
        forward_kinematics(&model, &mut data, &cfg.goal)?;
        let ee_goal = data.ee_pose().pos;
        Ok(Self {
            cfg,
            model,
            arm: gen3_capsules::<f64>(),
            data,
            cdata: ArmData::new(),
            ee_goal,
            time: 0.0,
            t0: None,
            phase: Phase::Unplanned,
            initialised: false,
            messages: Vec::new(),
            failure: None,
            pending: None,
            ctc: CtcState::new(),
            last_reference: None,
        })
    }

    /// Pending log messages.
    pub fn take_messages(&mut self) -> Vec<String> {
        std::mem::take(&mut self.messages)
    }

    /// The motion of every active slot now (fixed capacity: nothing is
    /// allocated per step): translation from `position0` and velocity, from
    /// the inputs or `velocity0·t` (computed exactly as `Obstacle::advanced`,
    /// so the obstacles match the native loop's).
    fn obstacle_motion(
        &self,
        inputs: &ObstacleInputValues,
    ) -> heapless::Vec<[f64; 6], OBSTACLE_SLOTS> {
        self.cfg
            .slots
            .iter()
            .map(|s| {
                if self.cfg.obstacles_from_inputs {
                    let i = inputs.get(s.number - 1).copied().unwrap_or([0.0; 6]);
                    let d = Vector3::new(i[0], i[1], i[2]) - s.position0;
                    [d[0], d[1], d[2], i[3], i[4], i[5]]
                } else {
                    let v = *s.obstacle.velocity();
                    let d = v * self.time;
                    [d[0], d[1], d[2], v[0], v[1], v[2]]
                }
            })
            .collect()
    }

    /// The obstacles for a motion record of [`Controller::obstacle_motion`].
    fn build_obstacles(
        &self,
        rec: &[[f64; 6]],
    ) -> Result<heapless::Vec<Obstacle<f64>, OBSTACLE_SLOTS>, ModelError> {
        if rec.len() != self.cfg.slots.len() {
            return Err(ModelError::new("controller: obstacle count"));
        }
        self.cfg
            .slots
            .iter()
            .zip(rec)
            .map(|(s, r)| {
                let mut o = s.obstacle;
                o.translate(&Vector3::new(r[0], r[1], r[2]))?;
                o.set_velocity(Vector3::new(r[3], r[4], r[5]))?;
                Ok(o)
            })
            .collect()
    }

    /// Plans (plan-then-track) from `from` against `obstacles`.
    fn plan(&mut self, from: SVector<f64, DOF>, obstacles: Vec<Obstacle<f64>>) {
        let scene = Scene {
            name: "fmu".into(),
            start: from,
            goal: self.cfg.goal,
            obstacles,
        };
        let r = plan_and_optimise(
            &self.model,
            &scene,
            self.cfg.planner,
            &self.cfg.limits,
            &self.cfg.options,
        );
        self.failure = None;
        self.phase = match r {
            Ok(m) => Phase::Tracking {
                tracker: Box::new(TrajectoryTracker::new(
                    m.solution.trajectory,
                    self.cfg.controller,
                )),
                from,
            },
            Err(e) => {
                let status = match e {
                    PipelineError::Planner(_) => status::STALLED,
                    PipelineError::Core(_) => status::ERROR,
                };
                let msg = format!(
                    "planning from q = {:?} failed ({e}); holding that position (status {status})",
                    arr(&from)
                );
                self.failure = Some(msg.clone());
                self.messages.push(msg);
                Phase::Holding {
                    q: from,
                    status,
                    from,
                }
            }
        };
    }

    fn reactive_start(&mut self, from: SVector<f64, DOF>) {
        self.failure = None;
        match Planner::new(
            &self.model,
            self.cfg.planner,
            Goal::Joint(self.cfg.goal),
            from,
        ) {
            Ok(p) => {
                self.phase = Phase::Reactive(Box::new(Reactive {
                    planner: p,
                    started: false,
                    last_status: status::TRACKING,
                    reached_at: 0.0,
                }))
            }
            Err(e) => {
                let msg = format!(
                    "reactive planner cannot start at q = {:?} ({e}); holding (status 4)",
                    arr(&from)
                );
                self.failure = Some(msg.clone());
                self.messages.push(msg);
                self.phase = Phase::Holding {
                    q: from,
                    status: status::ERROR,
                    from,
                };
            }
        }
    }

    /// Ends initialisation: the plan (made from the measured state the
    /// importer set last during initialisation) is kept from now on.
    /// Returns why the controller holds instead of moving, if it does.
    pub fn end_initialisation(&mut self) -> Option<String> {
        self.initialised = true;
        match &self.phase {
            Phase::Holding { .. } => Some(format!(
                "initialisation ends without a usable plan: {}",
                self.failure
                    .as_deref()
                    .unwrap_or("planning failed; holding (see the status output)")
            )),
            _ => None,
        }
    }

    /// Plans if needed: once, and again during initialisation if the
    /// measured start changed (an importer may set the inputs several times).
    fn ensure_planned(&mut self, q: &SVector<f64, DOF>, obstacles: &[Obstacle<f64>]) {
        let from = self.cfg.start.unwrap_or(*q);
        let stale = match &self.phase {
            Phase::Unplanned => true,
            Phase::Tracking { from: p, .. } | Phase::Holding { from: p, .. } => {
                !self.initialised && *p != from
            }
            Phase::Reactive(r) => !self.initialised && !r.started && *r.planner.q() != from,
        };
        if stale {
            self.pending = None;
            if self.cfg.reactive {
                self.reactive_start(from);
            } else {
                self.plan(from, obstacles.to_vec());
            }
        }
    }

    /// One reactive evaluation from the committed planner: the planner after
    /// the step and the planner output.
    fn reactive_eval(
        &self,
        r: &Reactive,
        q: &SVector<f64, DOF>,
        qd: &SVector<f64, DOF>,
        obstacles: &[Obstacle<f64>],
    ) -> Result<(Planner<f64, DOF>, PlannerOutput<f64, DOF>), eapf_core::Error> {
        let mut p = r.planner.clone();
        let sync = !r.started || (p.q() - q).amax() > self.cfg.resync_threshold;
        if sync {
            p.sync(*q, *qd)?;
        }
        let out = p.step(&self.model, &self.arm, obstacles)?;
        Ok((p, out))
    }

    /// The outputs for the measured state `q`, `qd` at the current time.
    pub fn evaluate(
        &mut self,
        q: &SVector<f64, DOF>,
        qd: &SVector<f64, DOF>,
        inputs: &ObstacleInputValues,
    ) -> Result<ControllerOutput, ModelError> {
        let motion = self.obstacle_motion(inputs);
        let obstacles = self.build_obstacles(&motion)?;
        self.ensure_planned(q, &obstacles);
        let model = &self.model;
        let (reference, control, st, t_f) = match &self.phase {
            Phase::Unplanned => return Err(ModelError::new("internal: not planned")),
            Phase::Tracking { tracker, .. } => {
                // The integral as it stands (a copy: `advance` commits it).
                let mut z = self.ctc;
                let out = tracker.update_with_state(
                    model,
                    &mut self.data,
                    &mut z,
                    self.time,
                    EVALUATION_DT,
                    q,
                    qd,
                )?;
                let t_f = tracker.trajectory().duration();
                let st = if self.time >= t_f && (q - self.cfg.goal).amax() < self.cfg.goal_tolerance
                {
                    status::REACHED
                } else {
                    status::TRACKING
                };
                (out.reference, out.control, st, t_f)
            }
            Phase::Holding {
                q: hold, status, ..
            } => {
                let reference = JointReference::hold(*hold);
                let mut z = self.ctc;
                let c = self.cfg.controller.step_with_state(
                    model,
                    &mut self.data,
                    &mut z,
                    q,
                    qd,
                    &reference,
                    EVALUATION_DT,
                )?;
                (reference, c, *status, 0.0)
            }
            Phase::Reactive(r) => {
                let (planner, out) = self
                    .reactive_eval(r, q, qd, &obstacles)
                    .map_err(|e| ModelError::new(format!("reactive planner: {e}")))?;
                let reference = JointReference {
                    q: out.q,
                    qd: out.qd,
                    qdd: out.qdd,
                };
                let reached_at = r.reached_at;
                let mut z = self.ctc;
                let c = self.cfg.controller.step_with_state(
                    model,
                    &mut self.data,
                    &mut z,
                    q,
                    qd,
                    &reference,
                    EVALUATION_DT,
                )?;
                let st = status_of(out.status);
                self.pending = Some(PendingStep {
                    q: *q,
                    qd: *qd,
                    motion: motion.clone(),
                    planner,
                    output: out,
                });
                (reference, c, st, reached_at)
            }
        };
        // Metrics: the same function as the native closed loop.
        let prox = ee_proximity(&self.model, &self.arm, &mut self.cdata, q, qd, &obstacles)?;
        let (ee, eev, clr) = (prox.ee, prox.ee_velocity, prox.arm_clearance);
        let best = match prox.closest {
            Some((k, d, v)) => (d, v, self.cfg.slots.get(k).map_or(0, |s| s.number as i32)),
            None => (f64::INFINITY, Vector3::zeros(), 0i32),
        };
        let finite = |x: f64| {
            if x.is_finite() {
                x
            } else {
                NO_OBSTACLE_DISTANCE
            }
        };
        self.last_reference = Some((self.time, *q, *qd, *inputs, reference));
        Ok(ControllerOutput {
            tau: arr(&control.tau),
            q_d: arr(&reference.q),
            qd_d: arr(&reference.qd),
            qdd_d: arr(&reference.qdd),
            ee: ee.into(),
            ee_velocity: eev.into(),
            goal_distance: (ee - self.ee_goal).norm(),
            goal_speed: eev.norm(),
            obstacle_distance: finite(best.0),
            obstacle_speed: if best.2 == 0 {
                0.0
            } else {
                (eev - best.1).norm()
            },
            closest_obstacle: best.2,
            min_clearance: finite(clr),
            status: st,
            t_f,
            saturated: control.saturated as i32,
            goal_error: (q - self.cfg.goal).amax(),
        })
    }

    /// Planner steps one [`Controller::advance`] by `h` (s) takes:
    /// `ceil(h / planner_dt)` in reactive mode, 0 in plan-then-track mode
    /// (which only samples its trajectory).
    pub fn planner_steps(&self, h: f64) -> f64 {
        if self.cfg.reactive {
            ((h / self.cfg.planner.dt) - 1e-9).ceil().max(1.0)
        } else {
            0.0
        }
    }

    /// Advances from communication point `t` by `h` after the outputs at `t`
    /// were applied for the measured `q`, `qd` (reactive: commits the planner
    /// step the outputs used, plus `ceil(h/planner_dt) − 1` more).
    ///
    /// The cap on one step's work: more than `MAX_SUBSTEPS_PER_STEP` (10⁶,
    /// the plant's cap; a planner step is ~2 µs) planner steps are refused
    /// before any work.
    pub fn advance(
        &mut self,
        t: f64,
        h: f64,
        q: &SVector<f64, DOF>,
        qd: &SVector<f64, DOF>,
        inputs: &ObstacleInputValues,
    ) -> Result<(), ModelError> {
        let steps = self.planner_steps(h);
        if steps > f64::from(MAX_SUBSTEPS_PER_STEP) {
            return Err(ModelError::new(format!(
                "communication step {h} s needs {steps} planner steps, more than the cap of \
                 {MAX_SUBSTEPS_PER_STEP} per doStep; take shorter communication steps"
            )));
        }
        if self.cfg.controller.integral.enabled {
            // The integral advances by the error of the outputs at t over
            // the step h (explicit Euler, anti-windup: `step_with_state`).
            let reference = match self.last_reference {
                Some((t0, q0, qd0, i0, r))
                    if t0 == self.time && q0 == *q && qd0 == *qd && i0 == *inputs =>
                {
                    r
                }
                // The master stepped without reading the outputs.
                _ => {
                    let out = self.evaluate(q, qd, inputs)?;
                    JointReference {
                        q: SVector::from(out.q_d),
                        qd: SVector::from(out.qd_d),
                        qdd: SVector::from(out.qdd_d),
                    }
                }
            };
            let mut z = self.ctc;
            self.cfg.controller.step_with_state(
                &self.model,
                &mut self.data,
                &mut z,
                q,
                qd,
                &reference,
                h,
            )?;
            self.ctc = z;
        }
        let motion = self.obstacle_motion(inputs);
        let obstacles = self.build_obstacles(&motion)?;
        self.ensure_planned(q, &obstacles);
        let pending = self.pending.take();
        if let Phase::Reactive(r) = &self.phase {
            let dt = self.cfg.planner.dt;
            let n = ((h / dt) - 1e-9).ceil().max(1.0) as u32;
            // The step the outputs used, if it was for this state and these
            // obstacles; otherwise computed now (the same function, so the
            // result is the same bit for bit).
            let first = match pending {
                Some(p) if p.q == *q && p.qd == *qd && p.motion == motion => {
                    Ok((p.planner, p.output))
                }
                _ => self.reactive_eval(r, q, qd, &obstacles),
            };
            let r2 = first.and_then(|(mut p, out)| {
                let mut st = out.status;
                for _ in 1..n {
                    st = p.step(&self.model, &self.arm, &obstacles)?.status;
                }
                Ok((p, st))
            });
            match r2 {
                Ok((p, st)) => {
                    let code = status_of(st);
                    let t_end = self.time + h;
                    if let Phase::Reactive(r) = &mut self.phase {
                        if code != r.last_status && code != status::TRACKING {
                            self.messages.push(format!(
                                "reactive planner at t = {t_end}: status {code} ({st:?})"
                            ));
                        }
                        if code == status::REACHED && r.reached_at == 0.0 {
                            r.reached_at = t_end;
                        }
                        r.last_status = code;
                        r.planner = p;
                        r.started = true;
                    }
                }
                Err(e) => {
                    self.messages.push(format!(
                        "reactive planner failed at t = {t} ({e}); holding (status 4)"
                    ));
                    self.phase = Phase::Holding {
                        q: *q,
                        status: status::ERROR,
                        from: *q,
                    };
                }
            }
        }
        let t0 = *self.t0.get_or_insert(t);
        self.time = (t - t0) + h;
        Ok(())
    }

    /// Forgets the cached reactive step (after the phase was rebuilt from
    /// an FMU state).
    pub(super) fn clear_pending(&mut self) {
        self.pending = None;
        self.last_reference = None;
    }
}
