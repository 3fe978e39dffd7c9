//! The planner from Python: configuration as nested dicts mirroring the core's
//! `PlannerConfig` (the pure-Python dataclasses in `eapf/config.py` convert
//! to and from them), the streaming `Planner`, the whole-path `plan`, typed
//! step statuses and outcomes.

use crate::arrays::{self, Array};
use crate::errors;
use crate::geometry::{self, ArmCapsules, Capsules};
use crate::model::Model;
use crate::{any_dof, dispatch};
use eapf_core::collision::Contact;
use eapf_core::field::FieldParams;
use eapf_core::planner::{
    plan as core_plan, AttractionPoint, FirstOrder, FirstOrderCommand, Goal, IntegrationScheme,
    Outcome as CoreOutcome, Planner as CorePlanner, PlannerConfig, PlannerSnapshot,
    StepStatus as CoreStatus, VelocityDifference, VelocityTermSign,
};
use eapf_core::ArmModel;
use nalgebra::SVector;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Waypoint capacity of a plan (more are thinned: every other one dropped).
pub const PATH_CAPACITY: usize = 1024;

/// Names of the presets of [`preset`].
pub const PRESETS: [&str; 4] = ["eapf", "apf", "paper_eapf", "paper_apf"];

/// A named preset of the core.
pub fn preset<const N: usize>(
    name: &str,
    model: &ArmModel<f64, N>,
) -> PyResult<PlannerConfig<f64, N>> {
    Ok(match name {
        "eapf" => PlannerConfig::eapf(model),
        "apf" => PlannerConfig::apf(model),
        "paper_eapf" => PlannerConfig::paper_eapf(model),
        "paper_apf" => PlannerConfig::paper_apf(model),
        other => {
            return Err(errors::out_of_range(format!(
                "unknown planner preset '{other}' (one of {})",
                PRESETS.join(", ")
            )))
        }
    })
}

fn sign_name(s: VelocityTermSign) -> &'static str {
    match s {
        VelocityTermSign::Inertia => "inertia",
        VelocityTermSign::PaperLiteral => "paper_literal",
    }
}

/// The configuration as a nested dict (every field of the core's type).
pub fn config_dict<'py, const N: usize>(
    py: Python<'py>,
    c: &PlannerConfig<f64, N>,
) -> PyResult<Bound<'py, PyDict>> {
    let f = &c.field;
    let field = PyDict::new(py);
    field.set_item("k_a", f.k_a)?;
    field.set_item("k_r", f.k_r)?;
    field.set_item("rho_o", f.rho_o)?;
    field.set_item("gamma", f.gamma)?;
    field.set_item("mu_max", f.mu_max)?;
    field.set_item("speed_floor", f.speed_floor)?;
    field.set_item("inertia_cap", f.inertia_cap)?;
    field.set_item("switch_width", f.switch_width)?;
    field.set_item("min_distance", f.min_distance)?;
    field.set_item("force_cap", f.force_cap)?;
    let g = PyDict::new(py);
    g.set_item("enabled", c.goal_factor.enabled)?;
    g.set_item("exponent", c.goal_factor.exponent)?;
    g.set_item("scale", c.goal_factor.scale)?;
    g.set_item("saturating", c.goal_factor.saturating)?;
    let e = PyDict::new(py);
    let x = &c.escape;
    e.set_item("enabled", x.enabled)?;
    e.set_item("stall_speed", x.stall_speed)?;
    e.set_item("stall_steps", x.stall_steps)?;
    e.set_item("stall_progress", x.stall_progress)?;
    e.set_item("walk_distance", x.walk_distance)?;
    e.set_item("walk_growth", x.walk_growth)?;
    e.set_item("walk_steps", x.walk_steps)?;
    e.set_item("max_escapes", x.max_escapes)?;
    e.set_item("seed", x.seed)?;
    let sm = PyDict::new(py);
    let y = &x.sampling;
    sm.set_item("enabled", y.enabled)?;
    sm.set_item("clearance", y.clearance)?;
    sm.set_item("extension", y.extension)?;
    sm.set_item("iterations", y.iterations)?;
    sm.set_item("acceleration", y.acceleration)?;
    sm.set_item("walk_budget", y.walk_budget)?;
    e.set_item("sampling", sm)?;
    let sc = PyDict::new(py);
    sc.set_item("enabled", c.self_collision.enabled)?;
    sc.set_item("influence", c.self_collision.influence)?;
    let d = PyDict::new(py);
    d.set_item("self_collision", sc)?;
    match &c.scheme {
        IntegrationScheme::SecondOrder => d.set_item("first_order", py.None())?,
        IntegrationScheme::FirstOrder(f) => d.set_item("first_order", first_order_dict(py, f)?)?,
    }
    d.set_item("field", field)?;
    d.set_item("velocity_sign", sign_name(c.velocity_sign))?;
    d.set_item("goal_factor", g)?;
    d.set_item("escape", e)?;
    d.set_item("virtual_mass", c.virtual_mass)?;
    d.set_item("damping_ratio", c.damping_ratio)?;
    d.set_item("dt", c.dt)?;
    d.set_item(
        "velocity_limit",
        c.velocity_limit.iter().copied().collect::<Vec<f64>>(),
    )?;
    d.set_item("goal_tolerance", c.goal_tolerance)?;
    d.set_item("ee_tolerance", c.ee_tolerance)?;
    d.set_item("settle_speed", c.settle_speed)?;
    d.set_item("collision_margin", c.collision_margin)?;
    d.set_item("max_steps", c.max_steps)?;
    Ok(d)
}

/// The first-order scheme's settings (`first_order` of the configuration;
/// `None` there is the second-order scheme).
fn first_order_dict<'py>(py: Python<'py>, f: &FirstOrder<f64>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    match f.command {
        FirstOrderCommand::Velocity => {
            d.set_item("command", "velocity")?;
            d.set_item("step", py.None())?;
            d.set_item("braking", py.None())?;
        }
        FirstOrderCommand::NormalisedStep { step, braking } => {
            d.set_item("command", "normalised_step")?;
            d.set_item("step", step)?;
            d.set_item("braking", braking)?;
        }
    }
    d.set_item(
        "attraction",
        match f.attraction {
            AttractionPoint::Joint => "joint",
            AttractionPoint::EndEffector => "end_effector",
        },
    )?;
    d.set_item("attractive_velocity_term", f.attractive_velocity_term)?;
    d.set_item("repulsive_velocity_term", f.repulsive_velocity_term)?;
    d.set_item(
        "difference",
        match f.difference {
            VelocityDifference::PerTick => "per_tick",
            VelocityDifference::PerSecond => "per_second",
        },
    )?;
    Ok(d)
}

/// Applies a (partial) `first_order` dict to `f`.
fn apply_first_order(f: &mut FirstOrder<f64>, d: &Bound<'_, PyDict>) -> PyResult<()> {
    let (mut step, mut braking) = match f.command {
        FirstOrderCommand::NormalisedStep { step, braking } => (Some(step), Some(braking)),
        FirstOrderCommand::Velocity => (None, None),
    };
    let mut command: Option<String> = None;
    for (k, v) in d.iter() {
        let k: String = k.extract()?;
        match k.as_str() {
            "command" => command = Some(num(&v, &k)?),
            "step" => {
                step = if v.is_none() {
                    None
                } else {
                    Some(num(&v, &k)?)
                }
            }
            "braking" => {
                braking = if v.is_none() {
                    None
                } else {
                    Some(num(&v, &k)?)
                }
            }
            "attraction" => {
                let a: String = num(&v, &k)?;
                f.attraction = match a.as_str() {
                    "joint" => AttractionPoint::Joint,
                    "end_effector" => AttractionPoint::EndEffector,
                    _ => {
                        return Err(errors::out_of_range(format!(
                            "first_order.attraction: '{a}' is not 'joint' or 'end_effector'"
                        )))
                    }
                };
            }
            "attractive_velocity_term" => f.attractive_velocity_term = num(&v, &k)?,
            "repulsive_velocity_term" => f.repulsive_velocity_term = num(&v, &k)?,
            "difference" => {
                let x: String = num(&v, &k)?;
                f.difference = match x.as_str() {
                    "per_tick" => VelocityDifference::PerTick,
                    "per_second" => VelocityDifference::PerSecond,
                    _ => {
                        return Err(errors::out_of_range(format!(
                            "first_order.difference: '{x}' is not 'per_tick' or 'per_second'"
                        )))
                    }
                };
            }
            _ => return Err(unknown("first_order.", &k)),
        }
    }
    let command = command.unwrap_or_else(|| {
        match f.command {
            FirstOrderCommand::Velocity => "velocity",
            FirstOrderCommand::NormalisedStep { .. } => "normalised_step",
        }
        .to_string()
    });
    f.command = match command.as_str() {
        "velocity" => FirstOrderCommand::Velocity,
        "normalised_step" => {
            // Unset values: the core's normalised-step defaults.
            // (NaN, refused by validation, never taken.)
            let (step0, braking0) = match FirstOrder::<f64>::normalised_step().command {
                FirstOrderCommand::NormalisedStep { step, braking } => (step, braking),
                FirstOrderCommand::Velocity => (f64::NAN, f64::NAN),
            };
            FirstOrderCommand::NormalisedStep {
                step: step.unwrap_or(step0),
                braking: braking.unwrap_or(braking0),
            }
        }
        _ => {
            return Err(errors::out_of_range(format!(
                "first_order.command: '{command}' is not 'velocity' or 'normalised_step'"
            )))
        }
    };
    Ok(())
}

fn as_dict<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyDict>> {
    let obj = if obj.hasattr("to_dict")? {
        obj.call_method0("to_dict")?
    } else {
        obj.clone()
    };
    obj.cast_into::<PyDict>().map_err(|_| {
        errors::dtype(format!(
            "{what}: expected a dict or a config object with to_dict()"
        ))
    })
}

fn unknown(section: &str, key: &str) -> PyErr {
    errors::out_of_range(format!("unknown planner option '{section}{key}'"))
}

fn num<'py, T: FromPyObjectOwned<'py>>(v: &Bound<'py, PyAny>, key: &str) -> PyResult<T> {
    v.extract::<T>().map_err(|_| {
        errors::dtype(format!(
            "planner option '{key}': wrong type ({})",
            v.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })
}

fn apply_field(f: &mut FieldParams<f64>, d: &Bound<'_, PyDict>) -> PyResult<()> {
    for (k, v) in d.iter() {
        let k: String = k.extract()?;
        let slot = match k.as_str() {
            "k_a" => &mut f.k_a,
            "k_r" => &mut f.k_r,
            "rho_o" => &mut f.rho_o,
            "gamma" => &mut f.gamma,
            "mu_max" => &mut f.mu_max,
            "speed_floor" => &mut f.speed_floor,
            "inertia_cap" => &mut f.inertia_cap,
            "switch_width" => &mut f.switch_width,
            "min_distance" => &mut f.min_distance,
            "force_cap" => &mut f.force_cap,
            _ => return Err(unknown("field.", &k)),
        };
        *slot = num(&v, &k)?;
    }
    Ok(())
}

/// A core configuration from `obj` (a dict as [`config_dict`] gives, partial
/// allowed, or an object with `to_dict()`); missing keys keep the values of
/// the preset named by key `preset` (default `"eapf"`). `None` gives the
/// project default. Validated.
pub fn config_from<const N: usize>(
    obj: Option<&Bound<'_, PyAny>>,
    model: &ArmModel<f64, N>,
) -> PyResult<PlannerConfig<f64, N>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(PlannerConfig::eapf(model));
    };
    let d = as_dict(obj, "config")?;
    let base: String = match d.get_item("preset")? {
        Some(p) if !p.is_none() => p.extract()?,
        _ => "eapf".into(),
    };
    let mut c = preset(&base, model)?;
    for (k, v) in d.iter() {
        let k: String = k.extract()?;
        match k.as_str() {
            "preset" => {}
            "field" => apply_field(&mut c.field, &as_dict(&v, "field")?)?,
            "goal_factor" => {
                for (gk, gv) in as_dict(&v, "goal_factor")?.iter() {
                    let gk: String = gk.extract()?;
                    match gk.as_str() {
                        "enabled" => c.goal_factor.enabled = num(&gv, &gk)?,
                        "exponent" => c.goal_factor.exponent = num(&gv, &gk)?,
                        "scale" => c.goal_factor.scale = num(&gv, &gk)?,
                        "saturating" => c.goal_factor.saturating = num(&gv, &gk)?,
                        _ => return Err(unknown("goal_factor.", &gk)),
                    }
                }
            }
            "escape" => {
                let e = &mut c.escape;
                for (ek, ev) in as_dict(&v, "escape")?.iter() {
                    let ek: String = ek.extract()?;
                    match ek.as_str() {
                        "enabled" => e.enabled = num(&ev, &ek)?,
                        "stall_speed" => e.stall_speed = num(&ev, &ek)?,
                        "stall_steps" => e.stall_steps = num(&ev, &ek)?,
                        "stall_progress" => e.stall_progress = num(&ev, &ek)?,
                        "walk_distance" => e.walk_distance = num(&ev, &ek)?,
                        "walk_growth" => e.walk_growth = num(&ev, &ek)?,
                        "walk_steps" => e.walk_steps = num(&ev, &ek)?,
                        "max_escapes" => e.max_escapes = num(&ev, &ek)?,
                        "seed" => e.seed = num(&ev, &ek)?,
                        "sampling" => {
                            let sm = &mut e.sampling;
                            for (sk, sv) in as_dict(&ev, "escape.sampling")?.iter() {
                                let sk: String = sk.extract()?;
                                match sk.as_str() {
                                    "enabled" => sm.enabled = num(&sv, &sk)?,
                                    "clearance" => sm.clearance = num(&sv, &sk)?,
                                    "extension" => sm.extension = num(&sv, &sk)?,
                                    "iterations" => sm.iterations = num(&sv, &sk)?,
                                    "acceleration" => sm.acceleration = num(&sv, &sk)?,
                                    "walk_budget" => sm.walk_budget = num(&sv, &sk)?,
                                    _ => return Err(unknown("escape.sampling.", &sk)),
                                }
                            }
                        }
                        _ => return Err(unknown("escape.", &ek)),
                    }
                }
            }
            "self_collision" => {
                for (sk, sv) in as_dict(&v, "self_collision")?.iter() {
                    let sk: String = sk.extract()?;
                    match sk.as_str() {
                        "enabled" => c.self_collision.enabled = num(&sv, &sk)?,
                        "influence" => c.self_collision.influence = num(&sv, &sk)?,
                        _ => return Err(unknown("self_collision.", &sk)),
                    }
                }
            }
            "first_order" => {
                if v.is_none() {
                    c.scheme = IntegrationScheme::SecondOrder;
                } else {
                    let mut f = match c.scheme {
                        IntegrationScheme::FirstOrder(f) => f,
                        IntegrationScheme::SecondOrder => FirstOrder::normalised_step(),
                    };
                    apply_first_order(&mut f, &as_dict(&v, "first_order")?)?;
                    c.scheme = IntegrationScheme::FirstOrder(f);
                }
            }
            "velocity_sign" => {
                let s: String = num(&v, &k)?;
                c.velocity_sign = match s.as_str() {
                    "inertia" => VelocityTermSign::Inertia,
                    "paper_literal" => VelocityTermSign::PaperLiteral,
                    _ => {
                        return Err(errors::out_of_range(format!(
                            "velocity_sign: '{s}' is not 'inertia' or 'paper_literal'"
                        )))
                    }
                };
            }
            "virtual_mass" => c.virtual_mass = num(&v, &k)?,
            "damping_ratio" => c.damping_ratio = num(&v, &k)?,
            "dt" => c.dt = num(&v, &k)?,
            "velocity_limit" => c.velocity_limit = arrays::vector::<N>(&v, "velocity_limit")?,
            "goal_tolerance" => c.goal_tolerance = num(&v, &k)?,
            "ee_tolerance" => c.ee_tolerance = num(&v, &k)?,
            "settle_speed" => c.settle_speed = num(&v, &k)?,
            "collision_margin" => c.collision_margin = num(&v, &k)?,
            "max_steps" => c.max_steps = num(&v, &k)?,
            _ => return Err(unknown("", &k)),
        }
    }
    c.validate().map_err(errors::core)?;
    Ok(c)
}

/// A preset as a nested dict (`name`: one of `PRESETS`).
#[pyfunction]
pub fn planner_preset<'py>(
    py: Python<'py>,
    name: &str,
    model: &Bound<'py, Model>,
) -> PyResult<Bound<'py, PyDict>> {
    dispatch!(&model.get().inner, m, N => config_dict(py, &preset(name, m)?))
}

/// Validates a configuration (dict or config object) for `model` and returns
/// it complete, as a nested dict.
#[pyfunction]
pub fn planner_config<'py>(
    py: Python<'py>,
    config: &Bound<'py, PyAny>,
    model: &Bound<'py, Model>,
) -> PyResult<Bound<'py, PyDict>> {
    dispatch!(&model.get().inner, m, N => config_dict(py, &config_from(Some(config), m)?))
}

/// The benchmark's planner variants for the Gen3: `(name, description, config dict)`.
#[pyfunction]
pub fn planner_variants(py: Python<'_>) -> PyResult<Vec<(String, String, Bound<'_, PyDict>)>> {
    let model = eapf_core::gen3::gen3::<f64>();
    eapf_sim::variants::all(&model)
        .into_iter()
        .map(|v| {
            Ok((
                v.name.to_string(),
                v.description.to_string(),
                config_dict(py, &v.config)?,
            ))
        })
        .collect()
}

/// What one planner step found.
#[pyclass(module = "eapf._eapf", name = "StepStatus", eq, eq_int, frozen)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum StepStatus {
    /// Moving towards the goal.
    Moving,
    /// Following a random-walk sub-goal to leave a local minimum.
    Escaping,
    /// Within the goal tolerance and settled; the planner holds the goal.
    Reached,
    /// Stalled in a local minimum with no escape left.
    Stalled,
    /// The arm's clearance fell below the collision margin.
    Collision,
}

impl From<CoreStatus> for StepStatus {
    fn from(s: CoreStatus) -> Self {
        match s {
            CoreStatus::Moving => StepStatus::Moving,
            CoreStatus::Escaping => StepStatus::Escaping,
            CoreStatus::Reached => StepStatus::Reached,
            CoreStatus::Stalled => StepStatus::Stalled,
            CoreStatus::Collision => StepStatus::Collision,
        }
    }
}

/// The output of one planner step: the next virtual state, to be tracked.
#[pyclass(module = "eapf._eapf", name = "StepResult", frozen)]
pub struct StepResult {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    /// Status of the step.
    #[pyo3(get)]
    status: StepStatus,
    /// Minimum whole-arm clearance at the state the step started from, m (`inf` without obstacles).
    #[pyo3(get)]
    min_clearance: f64,
    /// Index of the closest obstacle (`None` without obstacles).
    #[pyo3(get)]
    closest_obstacle: Option<usize>,
    /// Distance to the goal (rad, joint goal; m, Cartesian goal).
    #[pyo3(get)]
    goal_distance: f64,
}

#[pymethods]
impl StepResult {
    /// Next joint positions, rad.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[self.q.len()], self.q.clone())
    }
    /// Next joint velocities, rad/s.
    #[getter]
    fn qd<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[self.qd.len()], self.qd.clone())
    }
    /// Joint accelerations of this step, rad/s².
    #[getter]
    fn qdd<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[self.qdd.len()], self.qdd.clone())
    }
    fn __repr__(&self) -> String {
        format!(
            "StepResult(status={:?}, goal_distance={:.4}, min_clearance={:.4})",
            self.status, self.goal_distance, self.min_clearance
        )
    }
}

/// How a plan ended.
#[pyclass(module = "eapf._eapf", name = "OutcomeKind", eq, eq_int, frozen)]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum OutcomeKind {
    /// The goal was reached without collision.
    Reached,
    /// Stuck in a local minimum after the escapes allowed.
    Stalled,
    /// Blocked at the collision margin (the arm stopped there, never inside).
    Collision,
    /// The step budget ran out before the goal.
    StepBudgetExhausted,
}

/// The outcome of a plan: `kind` and, by kind, where (`q`), the goal distance
/// (stalled), the clearance and obstacle (collision).
#[pyclass(module = "eapf._eapf", name = "Outcome", frozen)]
pub struct Outcome {
    /// The kind.
    #[pyo3(get)]
    kind: OutcomeKind,
    q: Option<Vec<f64>>,
    /// Distance to the goal where it stalled (rad or m).
    #[pyo3(get)]
    goal_distance: Option<f64>,
    /// Clearance at the collision, m.
    #[pyo3(get)]
    clearance: Option<f64>,
    /// The obstacle of the blocking pair (`None` for a self-collision pair).
    #[pyo3(get)]
    obstacle: Option<usize>,
    /// The two arm capsules of a blocking self-collision pair (lower first).
    #[pyo3(get)]
    self_pair: Option<(usize, usize)>,
}

impl<const N: usize> From<&CoreOutcome<f64, N>> for Outcome {
    fn from(o: &CoreOutcome<f64, N>) -> Self {
        let mut out = Outcome {
            kind: OutcomeKind::Reached,
            q: None,
            goal_distance: None,
            clearance: None,
            obstacle: None,
            self_pair: None,
        };
        match o {
            CoreOutcome::Reached => {}
            CoreOutcome::Stalled { q, goal_distance } => {
                out.kind = OutcomeKind::Stalled;
                out.q = Some(q.iter().copied().collect());
                out.goal_distance = Some(*goal_distance);
            }
            CoreOutcome::Collision {
                q,
                clearance,
                contact,
            } => {
                out.kind = OutcomeKind::Collision;
                out.q = Some(q.iter().copied().collect());
                out.clearance = Some(*clearance);
                match contact {
                    Some(Contact::Obstacle { obstacle, .. } | Contact::Point { obstacle }) => {
                        out.obstacle = Some(*obstacle)
                    }
                    Some(Contact::SelfPair { first, second }) => {
                        out.self_pair = Some((*first, *second))
                    }
                    _ => {}
                }
            }
            CoreOutcome::StepBudgetExhausted => out.kind = OutcomeKind::StepBudgetExhausted,
            #[allow(unreachable_patterns)]
            _ => out.kind = OutcomeKind::StepBudgetExhausted,
        }
        out
    }
}

#[pymethods]
impl Outcome {
    /// Where it stalled or collided, rad (`None` otherwise).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Option<Array<'py>>> {
        self.q
            .as_ref()
            .map(|q| arrays::array(py, &[q.len()], q.clone()))
            .transpose()
    }
    /// `True` for `OutcomeKind.Reached`.
    #[getter]
    fn reached(&self) -> bool {
        self.kind == OutcomeKind::Reached
    }
    fn __repr__(&self) -> String {
        match self.kind {
            OutcomeKind::Reached => "Outcome.Reached".into(),
            OutcomeKind::Stalled => format!(
                "Outcome.Stalled(goal_distance={:.4})",
                self.goal_distance.unwrap_or(f64::NAN)
            ),
            OutcomeKind::Collision => format!(
                "Outcome.Collision(clearance={:.4}, obstacle={})",
                self.clearance.unwrap_or(f64::NAN),
                self.obstacle.unwrap_or(0)
            ),
            OutcomeKind::StepBudgetExhausted => "Outcome.StepBudgetExhausted".into(),
        }
    }
}

/// A whole planned path: waypoints, outcome and figures.
#[pyclass(module = "eapf._eapf", name = "PlannedPath", frozen)]
pub struct PlannedPath {
    t: Vec<f64>,
    q: Vec<f64>,
    dof: usize,
    /// How the plan ended.
    #[pyo3(get)]
    outcome: Py<Outcome>,
    /// Planner steps taken.
    #[pyo3(get)]
    steps: u32,
    /// Escapes used.
    #[pyo3(get)]
    escapes: u32,
    /// Minimum whole-arm clearance along the plan, m.
    #[pyo3(get)]
    min_clearance: f64,
    /// Largest joint speed of the virtual motion, rad/s.
    #[pyo3(get)]
    peak_speed: f64,
}

#[pymethods]
impl PlannedPath {
    /// Virtual time of each waypoint `(k,)`, s.
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[self.t.len()], self.t.clone())
    }
    /// Waypoints `(k, N)`, rad (first = start, last = final state).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[self.t.len(), self.dof], self.q.clone())
    }
    fn __len__(&self) -> usize {
        self.t.len()
    }
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "PlannedPath({} waypoints, {}, steps={})",
            self.t.len(),
            self.outcome.bind(py).get().__repr__(),
            self.steps
        )
    }
}

fn goal_from<const N: usize>(
    goal: Option<&Bound<'_, PyAny>>,
    goal_position: Option<&Bound<'_, PyAny>>,
) -> PyResult<Goal<f64, N>> {
    match (goal, goal_position) {
        (Some(g), None) => Ok(Goal::Joint(arrays::vector::<N>(g, "goal")?)),
        (None, Some(x)) => Ok(Goal::Cartesian(arrays::vector3(x, "goal_position")?)),
        _ => Err(errors::out_of_range("give exactly one of goal (joint configuration, rad) and goal_position (end-effector position, m)".into())),
    }
}

/// Plans from `q0` to the joint `goal` (rad) or the end-effector
/// `goal_position` (m, base frame) among static `obstacles`, with `config` (dict
/// or `eapf.PlannerConfig`; default the project's E-APF). Waypoints are kept
/// every `spacing` rad (joint-space norm). Runs with the interpreter released.
#[pyfunction]
#[pyo3(signature = (model, capsules, obstacles, q0, *, goal=None, goal_position=None, config=None, spacing=0.01))]
#[allow(clippy::too_many_arguments)]
pub fn plan(
    py: Python<'_>,
    model: &Bound<'_, Model>,
    capsules: &Bound<'_, ArmCapsules>,
    obstacles: &Bound<'_, PyAny>,
    q0: &Bound<'_, PyAny>,
    goal: Option<&Bound<'_, PyAny>>,
    goal_position: Option<&Bound<'_, PyAny>>,
    config: Option<&Bound<'_, PyAny>>,
    spacing: f64,
) -> PyResult<PlannedPath> {
    let caps = capsules.get();
    let m = &model.get().inner;
    caps.check(m)?;
    let obs = geometry::obstacles(obstacles)?;
    dispatch!(m, m, N => {
        let q0 = arrays::vector::<N>(q0, "q0")?;
        let goal = goal_from::<N>(goal, goal_position)?;
        let cfg = config_from(config, m)?;
        let arm: &Capsules = &caps.inner;
        let p = py
            .detach(|| core_plan::<f64, N, PATH_CAPACITY, _>(m, arm, &obs, cfg, goal, q0, spacing))
            .map_err(errors::core)?;
        Ok(PlannedPath {
            t: p.waypoints.iter().map(|w| w.t).collect(),
            q: p.waypoints.iter().flat_map(|w| w.q.iter().copied().collect::<Vec<_>>()).collect(),
            dof: N,
            outcome: Py::new(py, Outcome::from(&p.outcome))?,
            steps: p.steps,
            escapes: p.escapes,
            min_clearance: p.min_clearance,
            peak_speed: p.peak_speed,
        })
    })
}

/// What `Planner.run` records per step.
#[derive(Default)]
struct Trace {
    t: Vec<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    status: Vec<i64>,
    clearance: Vec<f64>,
    goal_distance: Vec<f64>,
}

/// One streaming planner with its own model and capsules.
pub struct Streaming<const N: usize> {
    model: ArmModel<f64, N>,
    capsules: Capsules,
    planner: CorePlanner<f64, N>,
}

any_dof!(
    /// A streaming planner of any supported joint count.
    AnyPlanner, Streaming
);

/// The streaming planner: call `step(obstacles)` once per tick (the obstacles
/// at their current positions, with their velocities); each step advances the
/// virtual dynamics by `config.dt` and returns the next reference state.
#[pyclass(module = "eapf._eapf", name = "Planner")]
pub struct Planner {
    inner: AnyPlanner,
}

fn snapshot_dict<'py, const N: usize>(
    py: Python<'py>,
    s: &PlannerSnapshot<f64, N>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let v = |x: &SVector<f64, N>| x.iter().copied().collect::<Vec<f64>>();
    d.set_item("q", v(&s.q))?;
    d.set_item("qd", v(&s.qd))?;
    d.set_item("time", s.time)?;
    d.set_item("steps", s.steps)?;
    d.set_item("stall_count", s.stall_count)?;
    d.set_item("best_goal_distance", s.best_goal_distance)?;
    d.set_item("escapes", s.escapes)?;
    d.set_item("walk_left", s.walk_left)?;
    d.set_item("sub_goal", v(&s.sub_goal))?;
    d.set_item("rng_state", s.rng_state)?;
    d.set_item("reached", s.reached)?;
    Ok(d)
}

fn snapshot_from<const N: usize>(d: &Bound<'_, PyDict>) -> PyResult<PlannerSnapshot<f64, N>> {
    let get = |k: &str| -> PyResult<Bound<'_, PyAny>> {
        d.get_item(k)?
            .ok_or_else(|| errors::out_of_range(format!("planner snapshot: missing key '{k}'")))
    };
    Ok(PlannerSnapshot {
        q: arrays::vector::<N>(&get("q")?, "snapshot q")?,
        qd: arrays::vector::<N>(&get("qd")?, "snapshot qd")?,
        time: get("time")?.extract()?,
        steps: get("steps")?.extract()?,
        stall_count: get("stall_count")?.extract()?,
        best_goal_distance: get("best_goal_distance")?.extract()?,
        escapes: get("escapes")?.extract()?,
        walk_left: get("walk_left")?.extract()?,
        sub_goal: arrays::vector::<N>(&get("sub_goal")?, "snapshot sub_goal")?,
        rng_state: get("rng_state")?.extract()?,
        reached: get("reached")?.extract()?,
    })
}

fn to_vec<const N: usize>(v: &SVector<f64, N>) -> Vec<f64> {
    v.iter().copied().collect()
}

#[pymethods]
impl Planner {
    /// A planner of `model` with `capsules`, starting at rest at `q0` (rad),
    /// towards the joint `goal` (rad) or the end-effector `goal_position` (m).
    #[new]
    #[pyo3(signature = (model, capsules, q0, *, goal=None, goal_position=None, config=None))]
    fn new(
        model: &Bound<'_, Model>,
        capsules: &Bound<'_, ArmCapsules>,
        q0: &Bound<'_, PyAny>,
        goal: Option<&Bound<'_, PyAny>>,
        goal_position: Option<&Bound<'_, PyAny>>,
        config: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let caps = capsules.get();
        let m = &model.get().inner;
        caps.check(m)?;
        dispatch!(m, m, N => {
            let q0 = arrays::vector::<N>(q0, "q0")?;
            let goal = goal_from::<N>(goal, goal_position)?;
            let cfg = config_from(config, m)?;
            let planner = CorePlanner::new(m, cfg, goal, q0).map_err(errors::core)?;
            Ok(Self { inner: Streaming { model: m.clone(), capsules: caps.inner.clone(), planner }.into() })
        })
    }

    /// Advances one step against `obstacles` (a sequence of `eapf.Obstacle`).
    fn step(&mut self, obstacles: &Bound<'_, PyAny>) -> PyResult<StepResult> {
        let obs = geometry::obstacles(obstacles)?;
        dispatch!(AnyPlanner; &mut self.inner, s, N => {
            let out = s.planner.step(&s.model, &s.capsules, &obs).map_err(errors::core)?;
            Ok(StepResult {
                q: to_vec(&out.q),
                qd: to_vec(&out.qd),
                qdd: to_vec(&out.qdd),
                status: out.status.into(),
                min_clearance: out.min_clearance,
                closest_obstacle: (out.closest_obstacle != usize::MAX).then_some(out.closest_obstacle),
                goal_distance: out.goal_distance,
            })
        })
    }

    /// Runs up to `steps` steps against obstacles moving with their velocities
    /// (advanced by `config.dt` per step, virtual time taken as real time),
    /// stopping at `Reached`, `Stalled` or `Collision`. Returns a dict of
    /// arrays: `t (k,)`, `q (k, N)`, `qd (k, N)`, `status (k,)` (ints of
    /// `StepStatus`), `min_clearance (k,)`, `goal_distance (k,)`. Runs with
    /// the interpreter released.
    fn run<'py>(
        &mut self,
        py: Python<'py>,
        obstacles: &Bound<'py, PyAny>,
        steps: u32,
    ) -> PyResult<Bound<'py, PyDict>> {
        let mut obs = geometry::obstacles(obstacles)?;
        dispatch!(AnyPlanner; &mut self.inner, s, N => {
            let dt = s.planner.config().dt;
            let run = || -> Result<Trace, eapf_core::Error> {
                let mut tr = Trace::default();
                for _ in 0..steps {
                    let out = s.planner.step(&s.model, &s.capsules, &obs)?;
                    tr.t.push(s.planner.time());
                    tr.q.extend(out.q.iter());
                    tr.qd.extend(out.qd.iter());
                    tr.status.push(StepStatus::from(out.status) as i64);
                    tr.clearance.push(out.min_clearance);
                    tr.goal_distance.push(out.goal_distance);
                    if matches!(out.status, CoreStatus::Reached | CoreStatus::Stalled | CoreStatus::Collision) {
                        break;
                    }
                    for o in obs.iter_mut() {
                        *o = o.advanced(dt)?;
                    }
                }
                Ok(tr)
            };
            let Trace { t, q, qd, status: st, clearance: cl, goal_distance: gd } =
                py.detach(run).map_err(errors::core)?;
            let k = t.len();
            let d = PyDict::new(py);
            d.set_item("t", arrays::array(py, &[k], t)?)?;
            d.set_item("q", arrays::array(py, &[k, N], q)?)?;
            d.set_item("qd", arrays::array(py, &[k, N], qd)?)?;
            d.set_item("status", numpy::PyArray1::from_vec(py, st))?;
            d.set_item("min_clearance", arrays::array(py, &[k], cl)?)?;
            d.set_item("goal_distance", arrays::array(py, &[k], gd)?)?;
            Ok(d)
        })
    }

    /// Replaces the virtual state by a measured one (reactive use).
    fn sync(&mut self, q: &Bound<'_, PyAny>, qd: &Bound<'_, PyAny>) -> PyResult<()> {
        dispatch!(AnyPlanner; &mut self.inner, s, N => {
            s.planner.sync(arrays::vector::<N>(q, "q")?, arrays::vector::<N>(qd, "qd")?).map_err(errors::core)
        })
    }

    /// The changing state as a dict of plain values (checkpoints, rollback).
    fn snapshot<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        dispatch!(AnyPlanner; &self.inner, s, N => snapshot_dict(py, &s.planner.snapshot()))
    }

    /// Continues bit-identically from a `snapshot()` of a planner with the
    /// same configuration and goal.
    fn restore(&mut self, snapshot: &Bound<'_, PyDict>) -> PyResult<()> {
        dispatch!(AnyPlanner; &mut self.inner, s, N => {
            let snap = snapshot_from::<N>(snapshot)?;
            s.planner.restore(&snap).map_err(errors::core)
        })
    }

    /// The configuration as a nested dict.
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        dispatch!(AnyPlanner; &self.inner, s, N => config_dict(py, s.planner.config()))
    }

    /// Virtual joint positions, rad.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        dispatch!(AnyPlanner; &self.inner, s, N => arrays::array(py, &[N], to_vec(s.planner.q())))
    }

    /// Virtual joint velocities, rad/s.
    #[getter]
    fn qd<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        dispatch!(AnyPlanner; &self.inner, s, N => arrays::array(py, &[N], to_vec(s.planner.qd())))
    }

    /// Virtual time, s.
    #[getter]
    fn time(&self) -> f64 {
        dispatch!(AnyPlanner; &self.inner, s, N => s.planner.time())
    }

    /// Steps taken.
    #[getter]
    fn steps(&self) -> u32 {
        dispatch!(AnyPlanner; &self.inner, s, N => s.planner.steps())
    }

    /// Escapes started so far.
    #[getter]
    fn escapes(&self) -> u32 {
        dispatch!(AnyPlanner; &self.inner, s, N => s.planner.escapes())
    }
}
