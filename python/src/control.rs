//! The trajectory optimiser, trajectories, the computed-torque controller and
//! the plant simulator from Python.

use crate::arrays::{self, Array};
use crate::dispatch::{AnyModel, Pick};
use crate::errors;
use crate::geometry::{self, ArmCapsules, MAX_CAPSULES};
use crate::model::Model;
use crate::{any_dof, dispatch};
use eapf_core::collision::{arm_clearance, CollisionData};
use eapf_core::control::{ComputedTorque as CoreCtc, CtcGains, JointReference};
use eapf_core::plant::{Plant as CorePlant, PlantConfig};
use eapf_core::trajectory::Trajectory as CoreTrajectory;
use eapf_core::{ArmData, ArmModel, Error};
use eapf_trajopt::{optimise as core_optimise, Limits, Options, PathFollowing, MAX_CONTROL_POINTS};
use nalgebra::{SVector, Vector3};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The trajectory type (f64, `N` joints, the optimiser's capacity).
pub type Traj<const N: usize> = CoreTrajectory<f64, N, MAX_CONTROL_POINTS>;

any_dof!(
    /// A trajectory of any supported joint count.
    #[derive(Clone)]
    AnyTrajectory, Traj
);

fn to_vec<const N: usize>(v: &SVector<f64, N>) -> Vec<f64> {
    v.iter().copied().collect()
}

fn get_item<'py>(d: &Bound<'py, PyDict>, k: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
    Ok(d.get_item(k)?.filter(|v| !v.is_none()))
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

fn check_keys(d: &Bound<'_, PyDict>, what: &str, known: &[&str]) -> PyResult<()> {
    for k in d.keys() {
        let k: String = k.extract()?;
        if !known.contains(&k.as_str()) {
            return Err(errors::out_of_range(format!(
                "unknown {what} option '{k}' (known: {})",
                known.join(", ")
            )));
        }
    }
    Ok(())
}

/// A joint trajectory: a clamped uniform quintic B-spline (control points in
/// rad) over `duration` s, rest-to-rest when the optimiser made it.
#[pyclass(module = "eapf._eapf", name = "Trajectory", frozen)]
pub struct Trajectory {
    /// The core trajectory.
    pub inner: AnyTrajectory,
}

#[pymethods]
impl Trajectory {
    /// A trajectory from control points `(n, N)` (rad; 6 ≤ n ≤ 256) and a
    /// duration (s).
    #[new]
    fn new(control_points: &Bound<'_, PyAny>, duration: f64) -> PyResult<Self> {
        let v = arrays::values(control_points, "control_points")?;
        arrays::expect_shape(&v, "control_points", &[None, None])?;
        let n = v.shape[1];
        crate::with_dof!(n, N => {
            let pts: Vec<[f64; N]> = v.data.chunks_exact(N).map(|c| core::array::from_fn(|i| c[i])).collect();
            let t = Traj::<N>::new(duration, &pts).map_err(errors::core)?;
            Ok(Self { inner: t.into() })
        }, Err(errors::out_of_range(format!("control_points: {n} joints; eapf supports 1 to {}", crate::dispatch::MAX_DOF))))
    }

    /// Duration T_f, s.
    #[getter]
    fn duration(&self) -> f64 {
        dispatch!(AnyTrajectory; &self.inner, t, N => t.duration())
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        dispatch!(AnyTrajectory; &self.inner, _t, N => N)
    }

    /// Control points `(n, N)`, rad.
    #[getter]
    fn control_points<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        dispatch!(AnyTrajectory; &self.inner, t, N => {
            let p = t.control_points();
            arrays::array(py, &[p.len(), N], p.iter().flatten().copied().collect())
        })
    }

    /// Samples at times `t` (s; a float or an array, clamped to [0, T_f]):
    /// a dict of `q`, `qd`, `qdd`, `qddd` (rad, rad/s, rad/s², rad/s³), each
    /// `(N,)` for a float, `(k, N)` for `k` times.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let v = arrays::values(t, "t")?;
        let batch = match v.shape.len() {
            0 => None,
            1 => Some(v.shape[0]),
            _ => return Err(errors::shape("t: expected a float or a 1-D array".into())),
        };
        dispatch!(AnyTrajectory; &self.inner, tr, N => {
            let mut out: [Vec<f64>; 4] = Default::default();
            for &ti in &v.data {
                let s = tr.evaluate(ti).map_err(errors::core)?;
                for (o, x) in out.iter_mut().zip([s.q, s.qd, s.qdd, s.qddd]) {
                    o.extend(x.iter());
                }
            }
            let d = PyDict::new(py);
            for (name, o) in ["q", "qd", "qdd", "qddd"].iter().zip(out) {
                d.set_item(*name, arrays::stack(py, batch, &[N], o)?)?;
            }
            Ok(d)
        })
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Array<'py>, f64))> {
        let cls = py.import("eapf._eapf")?.getattr("Trajectory")?;
        Ok((cls, (self.control_points(py)?, self.duration())))
    }

    fn __repr__(&self) -> String {
        format!(
            "Trajectory(dof={}, duration={:.4} s)",
            self.dof(),
            self.duration()
        )
    }
}

/// The optimised trajectory and its figures.
#[pyclass(module = "eapf._eapf", name = "Solution", frozen)]
pub struct Solution {
    /// The trajectory.
    #[pyo3(get)]
    trajectory: Py<Trajectory>,
    /// Duration T_f, s.
    #[pyo3(get)]
    duration: f64,
    /// ∫‖q⃛‖² dt, rad²/s⁵ (exact).
    #[pyo3(get)]
    jerk_integral: f64,
    /// Objective `jerk_integral + λ·T_f`.
    #[pyo3(get)]
    cost: f64,
    peak_velocity: Vec<f64>,
    peak_acceleration: Vec<f64>,
    velocity_bound: Vec<f64>,
    acceleration_bound: Vec<f64>,
    /// Smallest clearance over the check samples, m (`inf` in free space).
    #[pyo3(get)]
    min_clearance: f64,
    /// A velocity or acceleration bound shaped the result (QP search).
    #[pyo3(get)]
    limits_active: bool,
    /// Waypoints used by the final solve.
    #[pyo3(get)]
    waypoints_used: usize,
    /// clarabel solves in total.
    #[pyo3(get)]
    qp_solves: usize,
    /// Repair rounds needed.
    #[pyo3(get)]
    repairs: usize,
}

#[pymethods]
impl Solution {
    /// Per-joint max |q̇| over dense samples, rad/s.
    #[getter]
    fn peak_velocity<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[self.peak_velocity.len()], self.peak_velocity.clone())
    }
    /// Per-joint max |q̈| over dense samples, rad/s².
    #[getter]
    fn peak_acceleration<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(
            py,
            &[self.peak_acceleration.len()],
            self.peak_acceleration.clone(),
        )
    }
    /// Per-joint bound on |q̇| everywhere (velocity control points), rad/s.
    #[getter]
    fn velocity_bound<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(
            py,
            &[self.velocity_bound.len()],
            self.velocity_bound.clone(),
        )
    }
    /// Per-joint bound on |q̈| everywhere (acceleration control points), rad/s².
    #[getter]
    fn acceleration_bound<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(
            py,
            &[self.acceleration_bound.len()],
            self.acceleration_bound.clone(),
        )
    }
    fn __repr__(&self) -> String {
        format!(
            "Solution(duration={:.4} s, jerk_integral={:.4e}, repairs={})",
            self.duration, self.jerk_integral, self.repairs
        )
    }
}

/// Optimiser options from a dict (partial allowed; missing keys keep the
/// defaults of `eapf_trajopt::Options`).
pub fn options_from(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Options> {
    let mut o = Options::default();
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(o);
    };
    let d = as_dict(obj, "options")?;
    check_keys(
        &d,
        "optimiser",
        &[
            "lambda",
            "waypoints",
            "max_waypoints",
            "extra_control_points",
            "corridor_half_width",
            "clearance_margin",
            "check_resolution",
            "max_repairs",
            "time_tolerance",
        ],
    )?;
    if let Some(v) = get_item(&d, "lambda")? {
        o.lambda = v.extract()?;
    }
    if let Some(v) = get_item(&d, "waypoints")? {
        o.waypoints = v.extract()?;
    }
    if let Some(v) = get_item(&d, "max_waypoints")? {
        o.max_waypoints = v.extract()?;
    }
    if let Some(v) = d.get_item("extra_control_points")? {
        o.extra_control_points = v.extract()?;
    }
    if let Some(v) = get_item(&d, "corridor_half_width")? {
        o.path = PathFollowing::Corridor {
            half_width: v.extract()?,
        };
    }
    if let Some(v) = get_item(&d, "clearance_margin")? {
        o.clearance_margin = v.extract()?;
    }
    if let Some(v) = get_item(&d, "check_resolution")? {
        o.check_resolution = v.extract()?;
    }
    if let Some(v) = get_item(&d, "max_repairs")? {
        o.max_repairs = v.extract()?;
    }
    if let Some(v) = get_item(&d, "time_tolerance")? {
        o.time_tolerance = v.extract()?;
    }
    Ok(o)
}

/// The optimiser's defaults as a dict.
#[pyfunction]
pub fn optimiser_defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let o = Options::default();
    let d = PyDict::new(py);
    d.set_item("lambda", o.lambda)?;
    d.set_item("waypoints", o.waypoints)?;
    d.set_item("max_waypoints", o.max_waypoints)?;
    d.set_item("extra_control_points", o.extra_control_points)?;
    d.set_item(
        "corridor_half_width",
        match o.path {
            PathFollowing::Corridor { half_width } => Some(half_width),
            _ => None,
        },
    )?;
    d.set_item("clearance_margin", o.clearance_margin)?;
    d.set_item("check_resolution", o.check_resolution)?;
    d.set_item("max_repairs", o.max_repairs)?;
    d.set_item("time_tolerance", o.time_tolerance)?;
    Ok(d)
}

/// Trajectory limits from a dict `{velocity, acceleration, lower?, upper?}`
/// or a preset name (`"paper"`, `"gen3"`).
pub fn limits_from<const N: usize>(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Limits<N>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Err(errors::out_of_range(
            "limits: give a dict {velocity, acceleration[, lower, upper]} or 'paper' / 'gen3'"
                .into(),
        ));
    };
    if let Ok(name) = obj.extract::<String>() {
        let l = match name.as_str() {
            "paper" => Limits::<7>::paper(),
            "gen3" => Limits::<7>::gen3(),
            _ => {
                return Err(errors::out_of_range(format!(
                    "limits: unknown preset '{name}' ('paper' or 'gen3')"
                )))
            }
        };
        if N != 7 {
            return Err(errors::shape(format!(
                "limits preset '{name}' is for the 7-joint Gen3, the path has {N} joints"
            )));
        }
        let mut out = Limits::<N>::uniform(1.0, 1.0);
        out.velocity.copy_from_slice(&l.velocity);
        out.acceleration.copy_from_slice(&l.acceleration);
        out.position = l.position.map(|(lo, hi)| {
            (
                core::array::from_fn(|i| lo[i]),
                core::array::from_fn(|i| hi[i]),
            )
        });
        return Ok(out);
    }
    let d = as_dict(obj, "limits")?;
    check_keys(
        &d,
        "limits",
        &["velocity", "acceleration", "lower", "upper"],
    )?;
    let need = |k: &str| -> PyResult<Bound<'_, PyAny>> {
        get_item(&d, k)?.ok_or_else(|| errors::out_of_range(format!("limits: missing '{k}'")))
    };
    let vel: [f64; N] = arrays::vector::<N>(&need("velocity")?, "limits velocity")?.into();
    let acc: [f64; N] = arrays::vector::<N>(&need("acceleration")?, "limits acceleration")?.into();
    let position = match (get_item(&d, "lower")?, get_item(&d, "upper")?) {
        (None, None) => None,
        (Some(l), Some(u)) => Some((
            arrays::vector::<N>(&l, "limits lower")?.into(),
            arrays::vector::<N>(&u, "limits upper")?.into(),
        )),
        _ => {
            return Err(errors::out_of_range(
                "limits: give both lower and upper, or neither".into(),
            ))
        }
    };
    Ok(Limits {
        velocity: vel,
        acceleration: acc,
        position,
    })
}

/// A preset of trajectory limits as a dict (`"paper"`: ±10 rad/s, ±50 rad/s²;
/// `"gen3"`: Kinova's velocity and position limits, 50 rad/s²).
#[pyfunction]
pub fn trajectory_limits_preset<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyDict>> {
    let l = match name {
        "paper" => Limits::<7>::paper(),
        "gen3" => Limits::<7>::gen3(),
        _ => {
            return Err(errors::out_of_range(format!(
                "unknown limits preset '{name}' ('paper' or 'gen3')"
            )))
        }
    };
    let d = PyDict::new(py);
    d.set_item("velocity", l.velocity.to_vec())?;
    d.set_item("acceleration", l.acceleration.to_vec())?;
    if let Some((lo, hi)) = l.position {
        d.set_item("lower", lo.to_vec())?;
        d.set_item("upper", hi.to_vec())?;
    }
    Ok(d)
}

/// Optimises a trajectory through `path` (`(k, N)` joint waypoints, rad;
/// first = start, last = goal) under `limits` with `options`.
///
/// Collision re-check: with `model`, `capsules` and `obstacles` the whole
/// arm is checked along the result (obstacles as given, static); with
/// `clearance` (a callable `q -> metres`) that function is used instead
/// (then the interpreter is held); with neither, free space.
#[pyfunction]
#[pyo3(signature = (path, limits, options=None, *, model=None, capsules=None, obstacles=None, clearance=None))]
#[allow(clippy::too_many_arguments)]
pub fn optimise(
    py: Python<'_>,
    path: &Bound<'_, PyAny>,
    limits: &Bound<'_, PyAny>,
    options: Option<&Bound<'_, PyAny>>,
    model: Option<&Bound<'_, Model>>,
    capsules: Option<&Bound<'_, ArmCapsules>>,
    obstacles: Option<&Bound<'_, PyAny>>,
    clearance: Option<&Bound<'_, PyAny>>,
) -> PyResult<Solution> {
    let v = arrays::values(path, "path")?;
    arrays::expect_shape(&v, "path", &[None, None])?;
    let n = v.shape[1];
    let options = options_from(options)?;
    let arm = match (model, capsules, obstacles) {
        (Some(m), Some(c), Some(o)) => {
            if m.get().inner.dof() != n {
                return Err(errors::shape(format!(
                    "path has {n} joints, the model {}",
                    m.get().inner.dof()
                )));
            }
            c.get().check(&m.get().inner)?;
            Some((
                m.get().inner.clone(),
                c.get().inner.clone(),
                geometry::obstacles(o)?,
            ))
        }
        (None, None, None) => None,
        _ => {
            return Err(errors::out_of_range(
                "give model, capsules and obstacles together (or none)".into(),
            ))
        }
    };
    if arm.is_some() && clearance.is_some() {
        return Err(errors::out_of_range(
            "give either model/capsules/obstacles or clearance, not both".into(),
        ));
    }
    crate::with_dof!(n, N => {
        let pts: Vec<[f64; N]> = v.data.chunks_exact(N).map(|c| core::array::from_fn(|i| c[i])).collect();
        let lim = limits_from::<N>(Some(limits))?;
        let sol = if let Some(f) = clearance {
            // The callback's own exception is kept and raised instead of the core's error.
            let mut raised: Option<PyErr> = None;
            let mut checker = |q: &[f64; N]| -> Result<f64, Error> {
                f.call1((q.to_vec(),)).and_then(|r| r.extract::<f64>()).map_err(|e| {
                    raised.get_or_insert(e);
                    Error::NumericalFailure("clearance callback")
                })
            };
            let r = core_optimise(&pts, &lim, &options, &mut checker);
            if let (Err(_), Some(e)) = (&r, raised) {
                return Err(e);
            }
            r
        } else if let Some((m, caps, obs)) = &arm {
            let m: &ArmModel<f64, N> = Pick::<N>::pick(m).ok_or_else(|| errors::shape("model joint count".into()))?;
            py.detach(|| {
                let mut data = ArmData::<f64, N>::new();
                let mut cd = CollisionData::<f64, MAX_CAPSULES>::new();
                let mut checker = |q: &[f64; N]| -> Result<f64, Error> {
                    Ok(arm_clearance(caps, m, &mut data, &mut cd, &SVector::from(*q), obs)?
                        .map_or(f64::INFINITY, |r| r.min.clearance))
                };
                core_optimise(&pts, &lim, &options, &mut checker)
            })
        } else {
            py.detach(|| core_optimise(&pts, &lim, &options, &mut eapf_trajopt::FreeSpace))
        }
        .map_err(errors::core)?;
        Ok(Solution {
            trajectory: Py::new(py, Trajectory { inner: sol.trajectory.clone().into() })?,
            duration: sol.duration,
            jerk_integral: sol.jerk_integral,
            cost: sol.cost,
            peak_velocity: sol.peak_velocity.to_vec(),
            peak_acceleration: sol.peak_acceleration.to_vec(),
            velocity_bound: sol.velocity_bound.to_vec(),
            acceleration_bound: sol.acceleration_bound.to_vec(),
            min_clearance: sol.min_clearance,
            limits_active: sol.limits_active,
            waypoints_used: sol.waypoints_used,
            qp_solves: sol.qp_solves,
            repairs: sol.repairs,
        })
    }, Err(errors::out_of_range(format!("path: {n} joints; eapf supports 1 to {}", crate::dispatch::MAX_DOF))))
}

/// Computed-torque control: `τ = M(q)(q̈_d + K_p e + K_d ė) + C q̇ + G`,
/// `e = q_d − q`, as one RNEA; torques clamped at the model's effort limits
/// when `saturate`.
#[pyclass(module = "eapf._eapf", name = "ComputedTorque", frozen)]
pub struct ComputedTorque {
    kp: Vec<f64>,
    kd: Vec<f64>,
    /// Clamp torques at the model's effort limits.
    #[pyo3(get)]
    saturate: bool,
}

impl ComputedTorque {
    /// The core controller for `N` joints.
    pub fn core<const N: usize>(&self) -> PyResult<CoreCtc<f64, N>> {
        if self.kp.len() != N {
            return Err(errors::shape(format!(
                "the controller has {} gains, the model {N} joints",
                self.kp.len()
            )));
        }
        let gains = CtcGains {
            kp: SVector::from_column_slice(&self.kp),
            kd: SVector::from_column_slice(&self.kd),
        };
        CoreCtc::new(gains, self.saturate).map_err(errors::core)
    }
}

#[pymethods]
impl ComputedTorque {
    /// Gains `kp` (1/s²) and `kd` (1/s): floats (every joint) with `dof`, or
    /// `(N,)` arrays.
    #[new]
    #[pyo3(signature = (kp, kd, *, saturate=true, dof=None))]
    fn new(
        kp: &Bound<'_, PyAny>,
        kd: &Bound<'_, PyAny>,
        saturate: bool,
        dof: Option<usize>,
    ) -> PyResult<Self> {
        let gain = |g: &Bound<'_, PyAny>, name: &str| -> PyResult<Vec<f64>> {
            let v = arrays::values(g, name)?;
            match (v.shape.len(), dof) {
                (0, Some(n)) => Ok(vec![v.data[0]; n]),
                (0, None) => Err(errors::shape(format!("{name}: a float gain needs dof="))),
                (1, _) => Ok(v.data),
                _ => Err(errors::shape(format!(
                    "{name}: expected a float or a 1-D array"
                ))),
            }
        };
        let (kp, kd) = (gain(kp, "kp")?, gain(kd, "kd")?);
        if kp.len() != kd.len() || dof.is_some_and(|n| n != kp.len()) {
            return Err(errors::shape(format!(
                "kp has {} values, kd {}",
                kp.len(),
                kd.len()
            )));
        }
        let c = Self { kp, kd, saturate };
        crate::with_dof!(c.kp.len(), N => { c.core::<N>()?; }, return Err(errors::out_of_range("gains: 1 to 9 joints".into())));
        Ok(c)
    }

    /// The paper's APF gains K_p = 25, K_d = 10 (Section VI; ω_n = 5, ζ = 1).
    #[staticmethod]
    #[pyo3(signature = (dof=7, saturate=true))]
    fn paper_apf(dof: usize, saturate: bool) -> PyResult<Self> {
        let g = CtcGains::<f64, 1>::paper_apf();
        Ok(Self {
            kp: vec![g.kp[0]; dof],
            kd: vec![g.kd[0]; dof],
            saturate,
        })
    }

    /// The paper's E-APF gains K_p = 49, K_d = 11.2 (Section VI; ω_n = 7, ζ = 0.8).
    #[staticmethod]
    #[pyo3(signature = (dof=7, saturate=true))]
    fn paper_eapf(dof: usize, saturate: bool) -> PyResult<Self> {
        let g = CtcGains::<f64, 1>::paper_eapf();
        Ok(Self {
            kp: vec![g.kp[0]; dof],
            kd: vec![g.kd[0]; dof],
            saturate,
        })
    }

    /// K_p `(N,)`, 1/s².
    #[getter]
    fn kp<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[self.kp.len()], self.kp.clone())
    }
    /// K_d `(N,)`, 1/s.
    #[getter]
    fn kd<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[self.kd.len()], self.kd.clone())
    }

    /// Torques for the measured `q` (rad), `qd` (rad/s) and the reference
    /// `q_des`, `qd_des`, `qdd_des` (default at rest): `(tau, tau_unsaturated,
    /// saturated)` with `saturated` the bit mask of clamped joints.
    #[pyo3(signature = (model, q, qd, q_des, qd_des=None, qdd_des=None))]
    #[allow(clippy::too_many_arguments)]
    fn step<'py>(
        &self,
        py: Python<'py>,
        model: &Bound<'py, Model>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        q_des: &Bound<'py, PyAny>,
        qd_des: Option<&Bound<'py, PyAny>>,
        qdd_des: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<(Array<'py>, Array<'py>, u32)> {
        dispatch!(&model.get().inner, m, N => {
            let ctc = self.core::<N>()?;
            let zero = SVector::<f64, N>::zeros();
            let opt = |o: Option<&Bound<'py, PyAny>>, name: &str| -> PyResult<SVector<f64, N>> {
                o.map_or(Ok(zero), |x| arrays::vector::<N>(x, name))
            };
            let reference = JointReference { q: arrays::vector::<N>(q_des, "q_des")?, qd: opt(qd_des, "qd_des")?, qdd: opt(qdd_des, "qdd_des")? };
            let mut data = ArmData::<f64, N>::new();
            let out = ctc
                .step(m, &mut data, &arrays::vector::<N>(q, "q")?, &arrays::vector::<N>(qd, "qd")?, &reference)
                .map_err(errors::core)?;
            Ok((arrays::array(py, &[N], to_vec(&out.tau))?, arrays::array(py, &[N], to_vec(&out.tau_unsaturated))?, out.saturated))
        })
    }
}

/// Plant settings from a dict (partial allowed; defaults: 1 ms RK4 steps, no
/// payload, no friction, Coulomb smoothing 0.01 rad/s).
pub fn plant_config_from<const N: usize>(
    obj: Option<&Bound<'_, PyAny>>,
) -> PyResult<PlantConfig<f64, N>> {
    let mut c = PlantConfig::<f64, N>::default();
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(c);
    };
    let d = as_dict(obj, "plant config")?;
    check_keys(
        &d,
        "plant",
        &[
            "max_step",
            "payload_mass",
            "payload_com",
            "payload_inertia",
            "viscous_friction",
            "coulomb_friction",
            "coulomb_velocity",
        ],
    )?;
    let per_joint = |v: &Bound<'_, PyAny>, name: &str| -> PyResult<SVector<f64, N>> {
        match v.extract::<f64>() {
            Ok(x) => Ok(SVector::repeat(x)),
            Err(_) => arrays::vector::<N>(v, name),
        }
    };
    if let Some(v) = get_item(&d, "max_step")? {
        c.max_step = v.extract()?;
    }
    if let Some(v) = get_item(&d, "payload_mass")? {
        c.payload_mass = v.extract()?;
    }
    if let Some(v) = get_item(&d, "payload_com")? {
        c.payload_com = arrays::vector3(&v, "payload_com")?;
    }
    if let Some(v) = get_item(&d, "payload_inertia")? {
        c.payload_inertia = arrays::matrix::<3, 3>(&v, "payload_inertia")?;
    }
    if let Some(v) = get_item(&d, "viscous_friction")? {
        c.viscous_friction = per_joint(&v, "viscous_friction")?;
    }
    if let Some(v) = get_item(&d, "coulomb_friction")? {
        c.coulomb_friction = per_joint(&v, "coulomb_friction")?;
    }
    if let Some(v) = get_item(&d, "coulomb_velocity")? {
        c.coulomb_velocity = v.extract()?;
    }
    Ok(c)
}

any_dof!(
    /// A plant of any supported joint count.
    AnyPlant, PlantN
);

/// The core plant for `N` joints.
pub type PlantN<const N: usize> = CorePlant<f64, N>;

/// The simulated arm: forward dynamics integrated with fixed-step RK4 under
/// constant torques per step, with optional payload and friction.
#[pyclass(module = "eapf._eapf", name = "Plant")]
pub struct Plant {
    inner: AnyPlant,
}

#[pymethods]
impl Plant {
    /// A plant of `model` (the true arm; `config`'s payload is added) at `q0`
    /// (rad), `qd0` (rad/s, default rest), t = 0. `config`: a dict or
    /// `eapf.PlantConfig` (`max_step`, `payload_mass`, `payload_com`,
    /// `viscous_friction`, `coulomb_friction`, `coulomb_velocity`).
    #[new]
    #[pyo3(signature = (model, q0, qd0=None, config=None))]
    fn new(
        model: &Bound<'_, Model>,
        q0: &Bound<'_, PyAny>,
        qd0: Option<&Bound<'_, PyAny>>,
        config: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        dispatch!(&model.get().inner, m, N => {
            let q0 = arrays::vector::<N>(q0, "q0")?;
            let qd0 = qd0.map_or(Ok(SVector::zeros()), |x| arrays::vector::<N>(x, "qd0"))?;
            let p = CorePlant::new(m, q0, qd0, plant_config_from::<N>(config)?).map_err(errors::core)?;
            Ok(Self { inner: p.into() })
        })
    }

    /// Advances by `dt` s under constant torques `tau` (N·m).
    fn step(&mut self, tau: &Bound<'_, PyAny>, dt: f64) -> PyResult<()> {
        dispatch!(AnyPlant; &mut self.inner, p, N => p.step(&arrays::vector::<N>(tau, "tau")?, dt).map_err(errors::core))
    }

    /// Applies each row of `torques` `(k, N)` for `dt` s in turn: returns
    /// `(q, qd)`, each `(k + 1, N)` with the initial state first. Runs with
    /// the interpreter released.
    fn run<'py>(
        &mut self,
        py: Python<'py>,
        torques: &Bound<'py, PyAny>,
        dt: f64,
    ) -> PyResult<(Array<'py>, Array<'py>)> {
        dispatch!(AnyPlant; &mut self.inner, p, N => {
            let tau = arrays::rows::<N>(torques, "torques")?;
            let k = tau.rows.len();
            let (q, qd) = py.detach(|| -> Result<(Vec<f64>, Vec<f64>), Error> {
                let mut q = to_vec(p.q());
                let mut qd = to_vec(p.qd());
                for t in &tau.rows {
                    p.step(t, dt)?;
                    q.extend(p.q().iter());
                    qd.extend(p.qd().iter());
                }
                Ok((q, qd))
            }).map_err(errors::core)?;
            Ok((arrays::array(py, &[k + 1, N], q)?, arrays::array(py, &[k + 1, N], qd)?))
        })
    }

    /// Sets the state (rad, rad/s) and time (s).
    #[pyo3(signature = (q, qd, time=0.0))]
    fn set_state(
        &mut self,
        q: &Bound<'_, PyAny>,
        qd: &Bound<'_, PyAny>,
        time: f64,
    ) -> PyResult<()> {
        dispatch!(AnyPlant; &mut self.inner, p, N => p.set_state(arrays::vector::<N>(q, "q")?, arrays::vector::<N>(qd, "qd")?, time).map_err(errors::core))
    }

    /// Joint positions, rad.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        dispatch!(AnyPlant; &self.inner, p, N => arrays::array(py, &[N], to_vec(p.q())))
    }
    /// Joint velocities, rad/s.
    #[getter]
    fn qd<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        dispatch!(AnyPlant; &self.inner, p, N => arrays::array(py, &[N], to_vec(p.qd())))
    }
    /// Simulated time, s.
    #[getter]
    fn time(&self) -> f64 {
        dispatch!(AnyPlant; &self.inner, p, N => p.time())
    }
    /// The true model (with the payload).
    #[getter]
    fn model(&self) -> Model {
        dispatch!(AnyPlant; &self.inner, p, N => Model { inner: AnyModel::from(p.model().clone()) })
    }
    /// Friction torque at joint velocity `qd`, N·m.
    fn friction_torque<'py>(
        &self,
        py: Python<'py>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Array<'py>> {
        dispatch!(AnyPlant; &self.inner, p, N => arrays::array(py, &[N], to_vec(&p.friction_torque(&arrays::vector::<N>(qd, "qd")?))))
    }
    /// End-effector position (m) and linear velocity (m/s), base frame.
    fn ee_position_velocity<'py>(&mut self, py: Python<'py>) -> PyResult<(Array<'py>, Array<'py>)> {
        dispatch!(AnyPlant; &mut self.inner, p, N => {
            let (x, v): (Vector3<f64>, Vector3<f64>) = p.ee_position_velocity().map_err(errors::core)?;
            Ok((arrays::array(py, &[3], x.iter().copied().collect())?, arrays::array(py, &[3], v.iter().copied().collect())?))
        })
    }
}
