//! The Gen3 host programs' library from Python: scenes (the paper's, seeded
//! random ones), one benchmark run of a planner on a scene, and the closed
//! loop (plan → optimise → computed torque on the simulated arm).

use crate::arrays::{self, Array};
use crate::control::{self, ComputedTorque};
use crate::errors;
use crate::geometry::{self, Obstacle};
use crate::planner;
use eapf_core::control::CtcGains;
use eapf_core::gen3::gen3;
use eapf_sim::pipeline::{plan_and_optimise, track, ClosedLoopConfig, LoopSample, PipelineError};
use eapf_sim::scenes::{
    paper_scene as core_paper_scene, random_scenes as core_random_scenes, Scene as CoreScene,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// `Scene(start, goal, obstacles, name)` arguments, for pickling.
type SceneArgs<'py> = (Vec<f64>, Vec<f64>, Bound<'py, PyList>, String);

/// A planning problem for the Gen3: start and goal configurations (rad) and
/// obstacles at t = 0 (with their velocities).
#[pyclass(module = "eapf._eapf", name = "Scene", frozen)]
pub struct Scene {
    /// The sim scene.
    pub inner: CoreScene,
}

#[pymethods]
impl Scene {
    /// A scene from `start`, `goal` (`(7,)`, rad) and `obstacles`.
    #[new]
    #[pyo3(signature = (start, goal, obstacles, name="custom"))]
    fn new(
        start: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        obstacles: &Bound<'_, PyAny>,
        name: &str,
    ) -> PyResult<Self> {
        let start = arrays::vector::<7>(start, "start")?;
        let goal = arrays::vector::<7>(goal, "goal")?;
        for (v, n) in [(&start, "start"), (&goal, "goal")] {
            if !v.iter().all(|x| x.is_finite()) {
                return Err(errors::non_finite(n));
            }
        }
        Ok(Self {
            inner: CoreScene {
                name: name.into(),
                start,
                goal,
                obstacles: geometry::obstacles(obstacles)?,
            },
        })
    }

    /// Label.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }
    /// Start configuration `(7,)`, rad.
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[7], self.inner.start.iter().copied().collect())
    }
    /// Goal configuration `(7,)`, rad.
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[7], self.inner.goal.iter().copied().collect())
    }
    /// Obstacles at t = 0.
    #[getter]
    fn obstacles(&self) -> Vec<Obstacle> {
        self.inner
            .obstacles
            .iter()
            .map(|o| Obstacle { inner: *o })
            .collect()
    }
    /// `True` when an obstacle moves.
    #[getter]
    fn has_moving_obstacle(&self) -> bool {
        self.inner.has_moving_obstacle()
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, SceneArgs<'py>)> {
        let cls = py.import("eapf._eapf")?.getattr("Scene")?;
        let obs = PyList::empty(py);
        for o in self.obstacles() {
            obs.append(Py::new(py, o)?)?;
        }
        Ok((
            cls,
            (
                self.inner.start.iter().copied().collect(),
                self.inner.goal.iter().copied().collect(),
                obs,
                self.inner.name.clone(),
            ),
        ))
    }

    fn __repr__(&self) -> String {
        format!(
            "Scene('{}', {} obstacles)",
            self.inner.name,
            self.inner.obstacles.len()
        )
    }
}

/// The paper's scene: start q = 0, goal (1.5, −0.8, 0.5, −0.9, 0.6, 0.3, −0.4)
/// rad, a cylinder and two spheres (`eapf_core::scene`).
#[pyfunction]
pub fn paper_scene() -> Scene {
    Scene {
        inner: core_paper_scene(),
    }
}

/// `count` seeded random scenes as the planner benchmark draws them (the
/// paper's obstacles jittered by ±`jitter` m, collision-free goals, every
/// `moving_every`-th scene with a moving sphere). Deterministic in `seed`.
#[pyfunction]
#[pyo3(signature = (count, seed=1, jitter=0.1, moving_every=10))]
pub fn random_scenes(
    py: Python<'_>,
    count: usize,
    seed: u64,
    jitter: f64,
    moving_every: usize,
) -> PyResult<Vec<Scene>> {
    if !(jitter.is_finite() && jitter >= 0.0) {
        return Err(errors::out_of_range(
            "jitter must be finite and >= 0".into(),
        ));
    }
    let model = gen3::<f64>();
    let scenes = py.detach(|| core_random_scenes(&model, count, seed, jitter, moving_every));
    Ok(scenes.into_iter().map(|inner| Scene { inner }).collect())
}

/// One benchmark run of the planner on `scene` (as `plan_benchmark` does it:
/// streaming steps, moving obstacles advanced by dt, clearance re-checked
/// independently along the path): a dict of `success`, `reached`, `collided`,
/// `stalled`, `within_limits`, errors, path lengths, `min_clearance`,
/// `peak_speed`, `reversals`, `steps`, `escapes`, `compute_time` (s; wall
/// time, the only non-deterministic figure) and, with `keep_path`, `t` and
/// `q`. Runs with the interpreter released.
#[pyfunction]
#[pyo3(signature = (scene, config=None, keep_path=true))]
pub fn evaluate_plan<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    config: Option<&Bound<'py, PyAny>>,
    keep_path: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let model = gen3::<f64>();
    let cfg = planner::config_from::<7>(config, &model)?;
    let s = &scene.get().inner;
    let r = py.detach(|| eapf_sim::evaluate::run(&model, s, cfg, true));
    let d = PyDict::new(py);
    d.set_item("success", r.success())?;
    d.set_item("reached", r.reached)?;
    d.set_item("collided", r.collided)?;
    d.set_item("stalled", r.stalled)?;
    d.set_item("within_limits", r.within_limits)?;
    d.set_item("final_joint_error", r.final_joint_error)?;
    d.set_item("final_ee_error", r.final_ee_error)?;
    d.set_item("path_length_joint", r.path_length_joint)?;
    d.set_item("path_length_ee", r.path_length_ee)?;
    d.set_item("min_clearance", r.min_clearance)?;
    d.set_item("peak_speed", r.peak_speed)?;
    d.set_item("reversals", r.reversals.to_vec())?;
    d.set_item("steps", r.steps)?;
    d.set_item("escapes", r.escapes)?;
    d.set_item("compute_time", r.compute_time)?;
    if keep_path {
        let k = r.path.len();
        d.set_item("t", arrays::array(py, &[k], r.times.clone())?)?;
        d.set_item(
            "q",
            arrays::array(
                py,
                &[k, 7],
                r.path
                    .iter()
                    .flat_map(|q| q.iter().copied().collect::<Vec<_>>())
                    .collect(),
            )?,
        )?;
    }
    Ok(d)
}

fn samples_dict<'py>(py: Python<'py>, s: &[LoopSample]) -> PyResult<Bound<'py, PyDict>> {
    let k = s.len();
    let d = PyDict::new(py);
    let col = |f: &dyn Fn(&LoopSample) -> f64| -> Vec<f64> { s.iter().map(f).collect() };
    let mat = |f: &dyn Fn(&LoopSample) -> Vec<f64>| -> Vec<f64> { s.iter().flat_map(f).collect() };
    d.set_item("t", arrays::array(py, &[k], col(&|x| x.t))?)?;
    d.set_item("q", arrays::array(py, &[k, 7], mat(&|x| x.q.to_vec()))?)?;
    d.set_item("qd", arrays::array(py, &[k, 7], mat(&|x| x.qd.to_vec()))?)?;
    d.set_item(
        "q_des",
        arrays::array(py, &[k, 7], mat(&|x| x.q_des.to_vec()))?,
    )?;
    d.set_item(
        "qd_des",
        arrays::array(py, &[k, 7], mat(&|x| x.qd_des.to_vec()))?,
    )?;
    d.set_item(
        "qdd_des",
        arrays::array(py, &[k, 7], mat(&|x| x.qdd_des.to_vec()))?,
    )?;
    d.set_item("tau", arrays::array(py, &[k, 7], mat(&|x| x.tau.to_vec()))?)?;
    d.set_item("ee", arrays::array(py, &[k, 3], mat(&|x| x.ee.to_vec()))?)?;
    d.set_item(
        "ee_velocity",
        arrays::array(py, &[k, 3], mat(&|x| x.ee_velocity.to_vec()))?,
    )?;
    d.set_item(
        "ee_goal_distance",
        arrays::array(py, &[k], col(&|x| x.ee_goal_distance))?,
    )?;
    d.set_item(
        "ee_goal_speed",
        arrays::array(py, &[k], col(&|x| x.ee_goal_speed))?,
    )?;
    d.set_item(
        "ee_obstacle_distance",
        arrays::array(py, &[k], col(&|x| x.ee_obstacle_distance))?,
    )?;
    d.set_item(
        "ee_obstacle_speed",
        arrays::array(py, &[k], col(&|x| x.ee_obstacle_speed))?,
    )?;
    d.set_item(
        "arm_clearance",
        arrays::array(py, &[k], col(&|x| x.arm_clearance))?,
    )?;
    d.set_item(
        "saturated",
        numpy::PyArray1::from_vec(py, s.iter().map(|x| x.saturated).collect::<Vec<u32>>()),
    )?;
    Ok(d)
}

/// The paper's pipeline on `scene`: plan with `planner` (config; default the
/// project E-APF), optimise under `limits` (dict or `"paper"`/`"gen3"`) with
/// `options`, track with `controller` (default the paper's E-APF gains) at
/// `control_period` s on the simulated Gen3 (`plant`: payload and friction
/// mismatch) for the trajectory plus `settle_time` s. Returns a dict:
/// `samples` (dict of arrays, one row per control tick), `metrics` (the
/// closed-loop figures), `planner` and `optimiser` figures. Raises
/// `PlanningFailedError` when the planner does not reach the goal.
#[pyfunction]
#[pyo3(signature = (scene, *, planner=None, limits=None, options=None, controller=None, plant=None, control_period=1e-3, settle_time=1.0, goal_tolerance=0.01))]
#[allow(clippy::too_many_arguments)]
pub fn closed_loop<'py>(
    py: Python<'py>,
    scene: &Bound<'py, Scene>,
    planner: Option<&Bound<'py, PyAny>>,
    limits: Option<&Bound<'py, PyAny>>,
    options: Option<&Bound<'py, PyAny>>,
    controller: Option<&Bound<'py, ComputedTorque>>,
    plant: Option<&Bound<'py, PyAny>>,
    control_period: f64,
    settle_time: f64,
    goal_tolerance: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let model = gen3::<f64>();
    let cfg = planner::config_from::<7>(planner, &model)?;
    let paper = pyo3::types::PyString::new(py, "paper").into_any();
    let lim = control::limits_from::<7>(Some(limits.unwrap_or(&paper)))?;
    let opts = control::options_from(options)?;
    let ctc = match controller {
        Some(c) => c.get().core::<7>()?,
        None => eapf_core::control::ComputedTorque::new(CtcGains::paper_eapf(), true)
            .map_err(errors::core)?,
    };
    for (v, n) in [
        (control_period, "control_period"),
        (settle_time, "settle_time"),
        (goal_tolerance, "goal_tolerance"),
    ] {
        if !v.is_finite() {
            return Err(errors::non_finite(n));
        }
    }
    if control_period <= 0.0 || settle_time < 0.0 || goal_tolerance <= 0.0 {
        return Err(errors::out_of_range(
            "control_period > 0, settle_time >= 0, goal_tolerance > 0".into(),
        ));
    }
    let lc = ClosedLoopConfig {
        gains: ctc.gains,
        saturate: ctc.saturate,
        control_period,
        plant: control::plant_config_from::<7>(plant)?,
        settle_time,
        goal_tolerance,
        integral: ctc.integral,
        controller_payload: eapf_core::Payload::none(),
    };
    let s = &scene.get().inner;
    let result = py.detach(|| -> Result<_, PipelineError> {
        let motion = plan_and_optimise(&model, s, cfg, &lim, &opts)?;
        let (samples, metrics) = track(&model, s, &motion, &lc, &lim.velocity)?;
        Ok((motion, samples, metrics))
    });
    let (motion, samples, m) = match result {
        Ok(x) => x,
        Err(PipelineError::Planner(outcome)) => {
            return Err(errors::raise(
                "PlanningFailedError",
                format!("the planner did not reach the goal: {outcome}"),
                &[
                    ("kind", Some("PlanningFailed".into())),
                    ("what", Some(outcome)),
                ],
            ))
        }
        Err(PipelineError::Core(e)) => return Err(errors::core(e)),
    };
    let metrics = PyDict::new(py);
    metrics.set_item("duration", m.duration)?;
    metrics.set_item("time_to_goal", m.time_to_goal)?;
    metrics.set_item("tracking_rms", m.tracking_rms)?;
    metrics.set_item("tracking_max", m.tracking_max)?;
    metrics.set_item("jerk_integral", m.jerk_integral)?;
    metrics.set_item("peak_speed", m.peak_speed)?;
    metrics.set_item("peak_acceleration", m.peak_acceleration)?;
    metrics.set_item("peak_torque", m.peak_torque)?;
    metrics.set_item("min_clearance", m.min_clearance)?;
    metrics.set_item("saturated_ticks", m.saturated_ticks)?;
    metrics.set_item("final_error", m.final_error)?;
    metrics.set_item("final_ee_error", m.final_ee_error)?;
    metrics.set_item("within_limits", m.within_limits)?;
    let p = PyDict::new(py);
    p.set_item("steps", motion.planner_steps)?;
    p.set_item("min_clearance", motion.planner_min_clearance)?;
    p.set_item("planning_time", motion.planning_time)?;
    p.set_item(
        "waypoints",
        arrays::array(
            py,
            &[motion.path.len(), 7],
            motion.path.iter().flatten().copied().collect(),
        )?,
    )?;
    let o = PyDict::new(py);
    let sol = &motion.solution;
    o.set_item("duration", sol.duration)?;
    o.set_item("jerk_integral", sol.jerk_integral)?;
    o.set_item("cost", sol.cost)?;
    o.set_item("min_clearance", sol.min_clearance)?;
    o.set_item("limits_active", sol.limits_active)?;
    o.set_item("waypoints_used", sol.waypoints_used)?;
    o.set_item("qp_solves", sol.qp_solves)?;
    o.set_item("repairs", sol.repairs)?;
    o.set_item("optimisation_time", motion.optimisation_time)?;
    o.set_item(
        "trajectory",
        Py::new(
            py,
            control::Trajectory {
                inner: sol.trajectory.clone().into(),
            },
        )?,
    )?;
    let d = PyDict::new(py);
    d.set_item("samples", samples_dict(py, &samples)?)?;
    d.set_item("metrics", metrics)?;
    d.set_item("planner", p)?;
    d.set_item("optimiser", o)?;
    Ok(d)
}
