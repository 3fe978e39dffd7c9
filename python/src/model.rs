//! `eapf.Model`: the constant arm model (modified DH, inertias, limits, base
//! and tool poses, gravity) with kinematics and dynamics. Every joint-space
//! argument is `(N,)` or a batch `(k, N)`; outputs stack accordingly.

use crate::arrays::{self, pose, pose_values, row_major, rows, same_batch, stack, values, Array};
use crate::dispatch::{AnyModel, MAX_DOF};
use crate::errors;
use crate::{dispatch, with_dof};
use eapf_core::kinematics::{ee_jacobian, forward_kinematics, point_jacobian};
use eapf_core::{
    coriolis_torque, forward_dynamics, gravity_torque, kinetic_energy, mass_matrix,
    nonlinear_effects, potential_energy, rnea, ArmData, ArmModel, Error, JointDh, JointLimits,
    LinkInertia, Pose,
};
use nalgebra::{Matrix3, SVector, Vector3};
use numpy::PyArrayDyn;
use pyo3::prelude::*;

/// Batches at least this long run with the interpreter released.
const DETACH_ROWS: usize = 16;

/// The constant model of a serial arm of revolute joints (modified DH).
///
/// Build it with `Model.gen3()` or `Model.from_dh(...)`; it never changes
/// (`with_payload`, `with_gravity`, … return new models). Units: m, rad, kg,
/// s, N·m; poses are 4×4 homogeneous matrices in the base frame.
#[pyclass(module = "eapf._eapf", name = "Model", frozen)]
pub struct Model {
    /// The core model.
    pub inner: AnyModel,
}

/// Runs `f` for every row (row index, workspace, output buffer), with the
/// interpreter released for long batches, and stacks the outputs.
fn per_row<'py, const N: usize, F>(
    py: Python<'py>,
    n_rows: usize,
    batch: Option<usize>,
    item: &[usize],
    f: F,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>>
where
    F: Fn(usize, &mut ArmData<f64, N>, &mut Vec<f64>) -> Result<(), Error> + Send + Sync,
{
    let size: usize = item.iter().product();
    let run = || -> Result<Vec<f64>, (usize, Error)> {
        let mut data = ArmData::<f64, N>::new();
        let mut out = Vec::with_capacity(n_rows * size);
        for i in 0..n_rows {
            f(i, &mut data, &mut out).map_err(|e| (i, e))?;
        }
        Ok(out)
    };
    let out = if n_rows >= DETACH_ROWS {
        py.detach(run)
    } else {
        run()
    }
    .map_err(|(i, e)| match batch {
        Some(_) => errors::core_in(e, Some(&format!("row {i}"))),
        None => errors::core(e),
    })?;
    stack(py, batch, item, out)
}

fn model_err(e: Error) -> PyErr {
    errors::core(e)
}

impl Model {
    fn wrap(inner: AnyModel) -> Self {
        Self { inner }
    }
}

#[pymethods]
impl Model {
    /// The Kinova Gen3 7-DOF (Kinova's URDF data, limits and gravity −9.81 m/s²
    /// along base z; base frame `base_link`, end effector `end_effector_link`).
    #[staticmethod]
    fn gen3() -> Self {
        Self::wrap(eapf_core::gen3::gen3::<f64>().into())
    }

    /// The Gen3 with the paper's ±10 rad/s velocity limit on every joint (the
    /// limit of the paper's trajectory optimiser).
    #[staticmethod]
    fn gen3_paper_limits() -> Self {
        Self::wrap(eapf_core::gen3::gen3_paper_limits::<f64>().into())
    }

    /// A custom arm of `N = len(dh)` revolute joints (1 to 9).
    ///
    /// `dh`: `(N, 4)` rows `[alpha_{i-1}, a_{i-1}, theta_offset_i, d_i]` (rad,
    /// m; Craig's modified DH). `masses` `(N,)` kg; `coms` `(N, 3)` centres of
    /// mass in each link's DH frame, m; `inertias` `(N, 3, 3)` about the centre
    /// of mass, DH-frame axes, kg·m². Limits per joint: `lower`/`upper` rad
    /// (default ∓inf, continuous), `velocity` rad/s, `effort` N·m. `base`: pose
    /// of DH frame 0 in the base frame; `tool`: end effector in DH frame N
    /// (4×4, default identity); `gravity` m/s² in the base frame.
    #[staticmethod]
    #[pyo3(signature = (dh, masses, coms, inertias, *, velocity, effort, lower=None, upper=None, base=None, tool=None, gravity=None))]
    #[allow(clippy::too_many_arguments)]
    fn from_dh(
        dh: &Bound<'_, PyAny>,
        masses: &Bound<'_, PyAny>,
        coms: &Bound<'_, PyAny>,
        inertias: &Bound<'_, PyAny>,
        velocity: &Bound<'_, PyAny>,
        effort: &Bound<'_, PyAny>,
        lower: Option<&Bound<'_, PyAny>>,
        upper: Option<&Bound<'_, PyAny>>,
        base: Option<&Bound<'_, PyAny>>,
        tool: Option<&Bound<'_, PyAny>>,
        gravity: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let dh_v = values(dh, "dh")?;
        arrays::expect_shape(&dh_v, "dh", &[None, Some(4)])?;
        let n = dh_v.shape[0];
        let base = base
            .map(|b| pose(b, "base"))
            .transpose()?
            .unwrap_or_else(Pose::identity);
        let tool = tool
            .map(|t| pose(t, "tool"))
            .transpose()?
            .unwrap_or_else(Pose::identity);
        let gravity = match gravity {
            Some(g) => arrays::vector3(g, "gravity")?,
            None => Vector3::new(0.0, 0.0, -9.81),
        };
        with_dof!(n, N => {
            let masses = arrays::vector::<N>(masses, "masses")?;
            let coms_v = values(coms, "coms")?;
            arrays::expect_shape(&coms_v, "coms", &[Some(N), Some(3)])?;
            let in_v = values(inertias, "inertias")?;
            arrays::expect_shape(&in_v, "inertias", &[Some(N), Some(3), Some(3)])?;
            let velocity = arrays::vector::<N>(velocity, "velocity")?;
            let effort = arrays::vector::<N>(effort, "effort")?;
            let lower = match lower {
                Some(l) => arrays::vector::<N>(l, "lower")?,
                None => SVector::repeat(f64::NEG_INFINITY),
            };
            let upper = match upper {
                Some(u) => arrays::vector::<N>(u, "upper")?,
                None => SVector::repeat(f64::INFINITY),
            };
            let dh_rows: [JointDh<f64>; N] = core::array::from_fn(|i| JointDh {
                alpha: dh_v.data[4 * i],
                a: dh_v.data[4 * i + 1],
                theta_offset: dh_v.data[4 * i + 2],
                d: dh_v.data[4 * i + 3],
            });
            let links: [LinkInertia<f64>; N] = core::array::from_fn(|i| LinkInertia {
                mass: masses[i],
                com: Vector3::from_column_slice(&coms_v.data[3 * i..3 * i + 3]),
                inertia_com: Matrix3::from_row_slice(&in_v.data[9 * i..9 * i + 9]),
            });
            let limits: [JointLimits<f64>; N] = core::array::from_fn(|i| JointLimits {
                lower: lower[i],
                upper: upper[i],
                velocity: velocity[i],
                effort: effort[i],
            });
            let m = ArmModel::new(dh_rows, links, limits, base, tool, gravity).map_err(model_err)?;
            Ok(Self::wrap(m.into()))
        }, Err(errors::out_of_range(format!(
            "dh: {n} joints; eapf supports 1 to {MAX_DOF}"
        ))))
    }

    /// A copy carrying a payload of `mass` kg with centre of mass `com` (m,
    /// end-effector frame; default the origin) and `inertia` about it (3×3,
    /// kg·m², end-effector axes; default zero, a point mass), rigidly attached
    /// to the last link (added to its inertial parameters).
    #[pyo3(signature = (mass, com=None, inertia=None))]
    fn with_payload(
        &self,
        mass: f64,
        com: Option<&Bound<'_, PyAny>>,
        inertia: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let com = match com {
            Some(c) => arrays::vector3(c, "com")?,
            None => Vector3::zeros(),
        };
        let inertia = match inertia {
            Some(i) => arrays::matrix::<3, 3>(i, "inertia")?,
            None => nalgebra::Matrix3::zeros(),
        };
        let payload = eapf_core::Payload { mass, com, inertia };
        dispatch!(&self.inner, m, N => {
            Ok(Self::wrap(m.with_payload(&payload).map_err(model_err)?.into()))
        })
    }

    /// A copy with another gravity vector (m/s², base frame).
    fn with_gravity(&self, gravity: &Bound<'_, PyAny>) -> PyResult<Self> {
        let g = arrays::vector3(gravity, "gravity")?;
        dispatch!(&self.inner, m, N => Ok(Self::wrap(m.with_gravity(g).map_err(model_err)?.into())))
    }

    /// A copy with another tool pose (end effector in DH frame N, 4×4).
    fn with_tool(&self, tool: &Bound<'_, PyAny>) -> PyResult<Self> {
        let t = pose(tool, "tool")?;
        dispatch!(&self.inner, m, N => Ok(Self::wrap(m.with_tool(t).map_err(model_err)?.into())))
    }

    /// A copy with other joint limits (each `(N,)`; omitted ones are kept).
    #[pyo3(signature = (*, lower=None, upper=None, velocity=None, effort=None))]
    fn with_limits(
        &self,
        lower: Option<&Bound<'_, PyAny>>,
        upper: Option<&Bound<'_, PyAny>>,
        velocity: Option<&Bound<'_, PyAny>>,
        effort: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        dispatch!(&self.inner, m, N => {
            let mut l = *m.limits();
            let mut set = |arg: Option<&Bound<'_, PyAny>>, name: &str, f: fn(&mut JointLimits<f64>, f64)| -> PyResult<()> {
                if let Some(a) = arg {
                    let v = arrays::vector::<N>(a, name)?;
                    for (li, x) in l.iter_mut().zip(v.iter()) {
                        f(li, *x);
                    }
                }
                Ok(())
            };
            set(lower, "lower", |l, x| l.lower = x)?;
            set(upper, "upper", |l, x| l.upper = x)?;
            set(velocity, "velocity", |l, x| l.velocity = x)?;
            set(effort, "effort", |l, x| l.effort = x)?;
            Ok(Self::wrap(m.with_limits(l).map_err(model_err)?.into()))
        })
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }

    /// DH table `(N, 4)`: `[alpha_{i-1}, a_{i-1}, theta_offset_i, d_i]`.
    #[getter]
    fn dh<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let d: Vec<f64> = m.dh().iter().flat_map(|j| [j.alpha, j.a, j.theta_offset, j.d]).collect();
            arrays::array(py, &[N, 4], d)
        })
    }

    /// Link masses `(N,)`, kg.
    #[getter]
    fn masses<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[N], m.links().iter().map(|l| l.mass).collect()))
    }

    /// Centres of mass `(N, 3)` in the link DH frames, m.
    #[getter]
    fn coms<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[N, 3], m.links().iter().flat_map(|l| l.com.iter().copied().collect::<Vec<_>>()).collect()))
    }

    /// Inertias about the centres of mass `(N, 3, 3)`, DH-frame axes, kg·m².
    #[getter]
    fn inertias<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[N, 3, 3], m.links().iter().flat_map(|l| row_major(&l.inertia_com)).collect()))
    }

    /// Lower position limits `(N,)`, rad (`-inf`: continuous joint).
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[N], m.limits().iter().map(|l| l.lower).collect()))
    }

    /// Upper position limits `(N,)`, rad (`+inf`: continuous joint).
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[N], m.limits().iter().map(|l| l.upper).collect()))
    }

    /// Velocity limits `(N,)`, rad/s.
    #[getter]
    fn velocity_limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[N], m.limits().iter().map(|l| l.velocity).collect()))
    }

    /// Torque limits `(N,)`, N·m.
    #[getter]
    fn effort_limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[N], m.limits().iter().map(|l| l.effort).collect()))
    }

    /// Pose of DH frame 0 in the base frame (4×4).
    #[getter]
    fn base<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[4, 4], pose_values(m.base())))
    }

    /// Pose of the end effector in DH frame N (4×4).
    #[getter]
    fn tool<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[4, 4], pose_values(m.tool())))
    }

    /// Gravitational acceleration in the base frame `(3,)`, m/s².
    #[getter]
    fn gravity<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => arrays::array(py, &[3], m.gravity().iter().copied().collect()))
    }

    /// `True` when every joint of `q` is within its position limits.
    fn within_limits(&self, q: &Bound<'_, PyAny>) -> PyResult<bool> {
        dispatch!(&self.inner, m, N => Ok(m.within_position_limits(&arrays::vector::<N>(q, "q")?)))
    }

    /// The model as URDF text (links `dh_frame_i`, joints `joint_i`, the end
    /// effector `end_effector`), e.g. for Pinocchio.
    #[pyo3(signature = (name="eapf_arm"))]
    fn to_urdf(&self, name: &str) -> PyResult<String> {
        dispatch!(&self.inner, m, N => {
            let mut s = String::new();
            eapf_core::urdf::write_urdf(m, name, &mut s)
                .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(format!("URDF: {e:?}")))?;
            Ok(s)
        })
    }

    /// Forward kinematics: `(links, ee)` with `links` `(N, 4, 4)` the pose of
    /// every link's DH frame and `ee` `(4, 4)` the end effector, base frame
    /// (batch: `(k, N, 4, 4)`, `(k, 4, 4)`).
    fn forward_kinematics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<(Array<'py>, Array<'py>)> {
        dispatch!(&self.inner, m, N => {
            let q = rows::<N>(q, "q")?;
            let links = per_row::<N, _>(py, q.rows.len(), q.batch, &[N, 4, 4], |i, d, out| {
                forward_kinematics(m, d, &q.rows[i])?;
                for p in d.link_poses() {
                    out.extend(pose_values(p));
                }
                Ok(())
            })?;
            let ee = per_row::<N, _>(py, q.rows.len(), q.batch, &[4, 4], |i, d, out| {
                out.extend(pose_values(forward_kinematics(m, d, &q.rows[i])?));
                Ok(())
            })?;
            Ok((links, ee))
        })
    }

    /// End-effector pose `(4, 4)` in the base frame (batch `(k, 4, 4)`).
    fn ee_pose<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let q = rows::<N>(q, "q")?;
            per_row::<N, _>(py, q.rows.len(), q.batch, &[4, 4], |i, d, out| {
                out.extend(pose_values(forward_kinematics(m, d, &q.rows[i])?));
                Ok(())
            })
        })
    }

    /// Geometric Jacobian of the end-effector origin `(6, N)`, rows `[v; ω]`,
    /// base-frame axes: `[v; ω] = J q̇` (batch `(k, 6, N)`).
    fn ee_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let q = rows::<N>(q, "q")?;
            per_row::<N, _>(py, q.rows.len(), q.batch, &[6, N], |i, d, out| {
                out.extend(row_major(&ee_jacobian(m, d, &q.rows[i])?));
                Ok(())
            })
        })
    }

    /// Position Jacobian `(3, N)` (base-frame axes) of a point fixed on link
    /// `link` (0-based), given in that link's DH frame (m). Returns
    /// `(position (3,), jacobian (3, N))` (batch over `q`: `(k, 3)`, `(k, 3, N)`).
    fn point_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        link: usize,
        point: &Bound<'py, PyAny>,
    ) -> PyResult<(Array<'py>, Array<'py>)> {
        let p = arrays::vector3(point, "point")?;
        dispatch!(&self.inner, m, N => {
            let q = rows::<N>(q, "q")?;
            let pos = per_row::<N, _>(py, q.rows.len(), q.batch, &[3], |i, d, out| {
                out.extend(point_jacobian(m, d, &q.rows[i], link, &p)?.0.iter());
                Ok(())
            })?;
            let jac = per_row::<N, _>(py, q.rows.len(), q.batch, &[3, N], |i, d, out| {
                out.extend(row_major(&point_jacobian(m, d, &q.rows[i], link, &p)?.1));
                Ok(())
            })?;
            Ok((pos, jac))
        })
    }

    /// Inverse dynamics `τ = M(q) q̈ + C(q, q̇) q̇ + G(q)` (N·m) by recursive
    /// Newton–Euler.
    fn rnea<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let (q, qd, qdd) = (rows::<N>(q, "q")?, rows::<N>(qd, "qd")?, rows::<N>(qdd, "qdd")?);
            let batch = same_batch(&[("q", q.batch), ("qd", qd.batch), ("qdd", qdd.batch)])?;
            per_row::<N, _>(py, q.rows.len(), batch, &[N], |i, d, out| {
                out.extend(rnea(m, d, &q.rows[i], &qd.rows[i], &qdd.rows[i])?.iter());
                Ok(())
            })
        })
    }

    /// Joint-space mass matrix `M(q)` `(N, N)`, kg·m² (composite rigid body).
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let q = rows::<N>(q, "q")?;
            per_row::<N, _>(py, q.rows.len(), q.batch, &[N, N], |i, d, out| {
                out.extend(row_major(&mass_matrix(m, d, &q.rows[i])?));
                Ok(())
            })
        })
    }

    /// Coriolis and centrifugal torque `C(q, q̇) q̇` (N·m), gravity excluded.
    fn coriolis<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let (q, qd) = (rows::<N>(q, "q")?, rows::<N>(qd, "qd")?);
            let batch = same_batch(&[("q", q.batch), ("qd", qd.batch)])?;
            per_row::<N, _>(py, q.rows.len(), batch, &[N], |i, d, out| {
                out.extend(coriolis_torque(m, d, &q.rows[i], &qd.rows[i])?.iter());
                Ok(())
            })
        })
    }

    /// Gravity torque `G(q)` (N·m).
    fn gravity_torque<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let q = rows::<N>(q, "q")?;
            per_row::<N, _>(py, q.rows.len(), q.batch, &[N], |i, d, out| {
                out.extend(gravity_torque(m, d, &q.rows[i])?.iter());
                Ok(())
            })
        })
    }

    /// Nonlinear effects `C(q, q̇) q̇ + G(q)` (N·m).
    fn nonlinear_effects<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let (q, qd) = (rows::<N>(q, "q")?, rows::<N>(qd, "qd")?);
            let batch = same_batch(&[("q", q.batch), ("qd", qd.batch)])?;
            per_row::<N, _>(py, q.rows.len(), batch, &[N], |i, d, out| {
                out.extend(nonlinear_effects(m, d, &q.rows[i], &qd.rows[i])?.iter());
                Ok(())
            })
        })
    }

    /// Forward dynamics `q̈ = M⁻¹ (τ − C q̇ − G)` (rad/s²) for torques `tau` (N·m).
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        dispatch!(&self.inner, m, N => {
            let (q, qd, tau) = (rows::<N>(q, "q")?, rows::<N>(qd, "qd")?, rows::<N>(tau, "tau")?);
            let batch = same_batch(&[("q", q.batch), ("qd", qd.batch), ("tau", tau.batch)])?;
            per_row::<N, _>(py, q.rows.len(), batch, &[N], |i, d, out| {
                out.extend(forward_dynamics(m, d, &q.rows[i], &qd.rows[i], &tau.rows[i])?.iter());
                Ok(())
            })
        })
    }

    /// Kinetic energy `½ q̇ᵀ M(q) q̇` (J): a float, or `(k,)` for a batch.
    fn kinetic_energy<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Py<PyAny>> {
        dispatch!(&self.inner, m, N => {
            let (q, qd) = (rows::<N>(q, "q")?, rows::<N>(qd, "qd")?);
            let batch = same_batch(&[("q", q.batch), ("qd", qd.batch)])?;
            let a = per_row::<N, _>(py, q.rows.len(), batch, &[], |i, d, out| {
                out.push(kinetic_energy(m, d, &q.rows[i], &qd.rows[i])?);
                Ok(())
            })?;
            scalar_or_array(py, batch, a)
        })
    }

    /// Gravitational potential energy `−Σ m_i g·p_ci` (J), zero at the base
    /// origin: a float, or `(k,)` for a batch.
    fn potential_energy<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Py<PyAny>> {
        dispatch!(&self.inner, m, N => {
            let q = rows::<N>(q, "q")?;
            let a = per_row::<N, _>(py, q.rows.len(), q.batch, &[], |i, d, out| {
                out.push(potential_energy(m, d, &q.rows[i])?);
                Ok(())
            })?;
            scalar_or_array(py, q.batch, a)
        })
    }

    fn __repr__(&self) -> String {
        format!("Model(dof={})", self.inner.dof())
    }

    /// Pickling (Dask, multiprocessing): rebuilt through `from_dh` from its own values.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyAny>,))> {
        let d = pyo3::types::PyDict::new(py);
        d.set_item("dh", self.dh(py)?)?;
        d.set_item("masses", self.masses(py)?)?;
        d.set_item("coms", self.coms(py)?)?;
        d.set_item("inertias", self.inertias(py)?)?;
        d.set_item("velocity", self.velocity_limits(py)?)?;
        d.set_item("effort", self.effort_limits(py)?)?;
        d.set_item("lower", self.lower(py)?)?;
        d.set_item("upper", self.upper(py)?)?;
        d.set_item("base", self.base(py)?)?;
        d.set_item("tool", self.tool(py)?)?;
        d.set_item("gravity", self.gravity(py)?)?;
        let f = py
            .import("eapf._eapf")?
            .getattr("Model")?
            .getattr("_from_parts")?;
        Ok((f, (d.into_any(),)))
    }

    /// Inverse of `__reduce__`.
    #[staticmethod]
    fn _from_parts(d: &Bound<'_, pyo3::types::PyDict>) -> PyResult<Self> {
        let get = |k: &str| -> PyResult<Bound<'_, PyAny>> {
            d.get_item(k)?
                .ok_or_else(|| errors::out_of_range(format!("model parts: missing '{k}'")))
        };
        Self::from_dh(
            &get("dh")?,
            &get("masses")?,
            &get("coms")?,
            &get("inertias")?,
            &get("velocity")?,
            &get("effort")?,
            Some(&get("lower")?),
            Some(&get("upper")?),
            Some(&get("base")?),
            Some(&get("tool")?),
            Some(&get("gravity")?),
        )
    }
}

fn scalar_or_array(
    py: Python<'_>,
    batch: Option<usize>,
    a: Bound<'_, PyArrayDyn<f64>>,
) -> PyResult<Py<PyAny>> {
    use numpy::PyArrayMethods;
    match batch {
        Some(_) => Ok(a.into_any().unbind()),
        None => {
            let v: f64 = a
                .readonly()
                .as_array()
                .iter()
                .copied()
                .next()
                .unwrap_or(f64::NAN);
            Ok(v.into_pyobject(py)?.into_any().unbind())
        }
    }
}
