//! `eapf.Obstacle` (every shape of the core, optionally moving) and
//! `eapf.ArmCapsules` (the arm as capsules on its links), with the whole-arm
//! clearance query.

use crate::arrays::{self, Array};
use crate::dispatch::AnyModel;
use crate::errors;
use crate::{dispatch, model::Model};
use eapf_core::collision::{
    arm_clearance, gen3_mounting_table, ArmCapsules as CoreCapsules, Attachment, CollisionData,
    LinkCapsule,
};
use eapf_core::geometry::{Obstacle as CoreObstacle, Shape};
use eapf_core::ArmData;
use nalgebra::{Matrix3, Vector3};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// Most capsules an `ArmCapsules` holds.
pub const MAX_CAPSULES: usize = 16;

/// The capsule set type used from Python.
pub type Capsules = CoreCapsules<f64, MAX_CAPSULES>;

fn vec3(v: &Vector3<f64>) -> Vec<f64> {
    v.iter().copied().collect()
}

/// An obstacle: a solid (sphere, cylinder, box, capsule or half-space) in the
/// base frame, with a constant velocity (m/s; zero for a fixed obstacle) and
/// the arm capsules exempt from it (bit mask; for fixtures the arm stands on).
#[pyclass(module = "eapf._eapf", name = "Obstacle", frozen)]
#[derive(Clone)]
pub struct Obstacle {
    /// The core obstacle.
    pub inner: CoreObstacle<f64>,
}

fn make(
    shape: Result<Shape<f64>, eapf_core::Error>,
    velocity: Option<&Bound<'_, PyAny>>,
) -> PyResult<Obstacle> {
    let shape = shape.map_err(errors::core)?;
    let v = match velocity {
        Some(v) => arrays::vector3(v, "velocity")?,
        None => Vector3::zeros(),
    };
    Ok(Obstacle {
        inner: CoreObstacle::new(shape, v).map_err(errors::core)?,
    })
}

#[pymethods]
impl Obstacle {
    /// A ball of `radius` (m) about `centre` (m).
    #[staticmethod]
    #[pyo3(signature = (centre, radius, velocity=None))]
    fn sphere(
        centre: &Bound<'_, PyAny>,
        radius: f64,
        velocity: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        make(
            Shape::sphere(arrays::vector3(centre, "centre")?, radius),
            velocity,
        )
    }

    /// A finite cylinder about `centre` along `axis` (normalised), spanning
    /// `centre ± half_height·axis`, of `radius` (m).
    #[staticmethod]
    #[pyo3(signature = (centre, axis, radius, half_height, velocity=None))]
    fn cylinder(
        centre: &Bound<'_, PyAny>,
        axis: &Bound<'_, PyAny>,
        radius: f64,
        half_height: f64,
        velocity: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        make(
            Shape::cylinder(
                arrays::vector3(centre, "centre")?,
                arrays::vector3(axis, "axis")?,
                radius,
                half_height,
            ),
            velocity,
        )
    }

    /// The paper's cylinder: centred at `centre`, axis along base z, spanning
    /// `z ± height/2` (MATLAB `collisionCylinder`; docs/e-apf.md §2).
    #[staticmethod]
    #[pyo3(signature = (centre, radius, height, velocity=None))]
    fn cylinder_z(
        centre: &Bound<'_, PyAny>,
        radius: f64,
        height: f64,
        velocity: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        make(
            Shape::cylinder_z(arrays::vector3(centre, "centre")?, radius, height),
            velocity,
        )
    }

    /// A box about `centre` with `half_extents` (m) along the columns of
    /// `rotation` (3×3 rotation; default: axis-aligned).
    #[staticmethod]
    #[pyo3(name = "box", signature = (centre, half_extents, rotation=None, velocity=None))]
    fn cuboid(
        centre: &Bound<'_, PyAny>,
        half_extents: &Bound<'_, PyAny>,
        rotation: Option<&Bound<'_, PyAny>>,
        velocity: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let rot = match rotation {
            Some(r) => arrays::matrix::<3, 3>(r, "rotation")?,
            None => Matrix3::identity(),
        };
        make(
            Shape::cuboid(
                arrays::vector3(centre, "centre")?,
                rot,
                arrays::vector3(half_extents, "half_extents")?,
            ),
            velocity,
        )
    }

    /// A capsule of `radius` (m) about the segment `a`–`b` (m).
    #[staticmethod]
    #[pyo3(signature = (a, b, radius, velocity=None))]
    fn capsule(
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
        radius: f64,
        velocity: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        make(
            Shape::capsule(arrays::vector3(a, "a")?, arrays::vector3(b, "b")?, radius),
            velocity,
        )
    }

    /// The half-space on the far side of the plane through `point` (m) from
    /// its outward `normal` (any length > 0): solid where
    /// `(x − point)·normal ≤ 0`. `exempt_capsules`: bit `k` exempts arm
    /// capsule `k`.
    #[staticmethod]
    #[pyo3(signature = (point, normal, velocity=None, exempt_capsules=0))]
    fn half_space(
        point: &Bound<'_, PyAny>,
        normal: &Bound<'_, PyAny>,
        velocity: Option<&Bound<'_, PyAny>>,
        exempt_capsules: u32,
    ) -> PyResult<Self> {
        let o = make(
            Shape::half_space_through(
                arrays::vector3(point, "point")?,
                arrays::vector3(normal, "normal")?,
            ),
            velocity,
        )?;
        Ok(Self {
            inner: o.inner.with_exempt_capsules(exempt_capsules),
        })
    }

    /// The Gen3's mounting table (`eapf_core::collision::gen3_mounting_table`):
    /// the half-space z ≤ 0 of the base frame, base and shoulder capsules
    /// (0, 1) exempt. The paper scene and the random scenes include it.
    #[staticmethod]
    fn mounting_table() -> Self {
        Self {
            inner: gen3_mounting_table(),
        }
    }

    /// Arm capsules exempt from this obstacle (bit `k` for capsule `k`).
    #[getter]
    fn exempt_capsules(&self) -> u32 {
        self.inner.exempt_capsules()
    }

    /// Rebuilds an obstacle from [`Obstacle.to_dict`].
    #[staticmethod]
    fn from_dict(d: &Bound<'_, PyDict>) -> PyResult<Self> {
        let get = |k: &str| -> PyResult<Bound<'_, PyAny>> {
            d.get_item(k)?
                .ok_or_else(|| errors::out_of_range(format!("obstacle dict: missing key '{k}'")))
        };
        let kind: String = get("kind")?.extract()?;
        let vel = get("velocity")?;
        let velocity = Some(&vel);
        let exempt: u32 = match d.get_item("exempt_capsules")? {
            Some(e) => e.extract()?,
            None => 0,
        };
        let with_exempt = |o: PyResult<Self>| -> PyResult<Self> {
            let o = o?;
            Ok(Self {
                inner: o.inner.with_exempt_capsules(exempt),
            })
        };
        with_exempt(match kind.as_str() {
            "sphere" => Self::sphere(&get("centre")?, get("radius")?.extract()?, velocity),
            "cylinder" => Self::cylinder(
                &get("centre")?,
                &get("axis")?,
                get("radius")?.extract()?,
                get("half_height")?.extract()?,
                velocity,
            ),
            "box" => Self::cuboid(
                &get("centre")?,
                &get("half_extents")?,
                Some(&get("rotation")?),
                velocity,
            ),
            "capsule" => Self::capsule(&get("a")?, &get("b")?, get("radius")?.extract()?, velocity),
            "half_space" => Self::half_space(&get("point")?, &get("normal")?, velocity, 0),
            other => Err(errors::out_of_range(format!(
                "obstacle dict: unknown kind '{other}'"
            ))),
        })
    }

    /// The obstacle as plain values (`kind`, its parameters, `velocity`);
    /// [`Obstacle.from_dict`] rebuilds it exactly.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        match self.inner.shape() {
            Shape::Sphere(s) => {
                d.set_item("kind", "sphere")?;
                d.set_item("centre", vec3(s.centre()))?;
                d.set_item("radius", s.radius())?;
            }
            Shape::Cylinder(c) => {
                d.set_item("kind", "cylinder")?;
                d.set_item("centre", vec3(c.centre()))?;
                d.set_item("axis", vec3(c.axis()))?;
                d.set_item("radius", c.radius())?;
                d.set_item("half_height", c.half_height())?;
            }
            Shape::Cuboid(b) => {
                d.set_item("kind", "box")?;
                d.set_item("centre", vec3(b.centre()))?;
                d.set_item("half_extents", vec3(b.half_extents()))?;
                let r = b.rotation();
                let rows: Vec<Vec<f64>> = (0..3)
                    .map(|i| (0..3).map(|j| r[(i, j)]).collect())
                    .collect();
                d.set_item("rotation", rows)?;
            }
            Shape::Capsule(c) => {
                d.set_item("kind", "capsule")?;
                d.set_item("a", vec3(c.a()))?;
                d.set_item("b", vec3(c.b()))?;
                d.set_item("radius", c.radius())?;
            }
            Shape::HalfSpace(h) => {
                d.set_item("kind", "half_space")?;
                // The foot of the perpendicular from the origin: a point of the plane.
                d.set_item("point", vec3(&(h.normal() * h.offset())))?;
                d.set_item("normal", vec3(h.normal()))?;
            }
        }
        d.set_item("velocity", vec3(self.inner.velocity()))?;
        d.set_item("exempt_capsules", self.inner.exempt_capsules())?;
        Ok(d)
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        let f = py
            .import("eapf._eapf")?
            .getattr("Obstacle")?
            .getattr("from_dict")?;
        Ok((f, (self.to_dict(py)?,)))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Obstacle>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    /// `"sphere"`, `"cylinder"`, `"box"`, `"capsule"` or `"half_space"`.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner.shape() {
            Shape::Sphere(_) => "sphere",
            Shape::Cylinder(_) => "cylinder",
            Shape::Cuboid(_) => "box",
            Shape::Capsule(_) => "capsule",
            Shape::HalfSpace(_) => "half_space",
        }
    }

    /// Reference centre (m): sphere/cylinder/box centre, capsule midpoint,
    /// half-space: the foot of the perpendicular from the origin to its plane.
    #[getter]
    fn centre<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[3], vec3(&self.inner.shape().centre()))
    }

    /// Velocity (m/s, base frame).
    #[getter]
    fn velocity<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        arrays::array(py, &[3], vec3(self.inner.velocity()))
    }

    /// Radius of a ball about `centre` containing the solid (m).
    #[getter]
    fn bounding_radius(&self) -> f64 {
        self.inner.bounding_radius()
    }

    /// `True` when the velocity is non-zero.
    #[getter]
    fn moving(&self) -> bool {
        self.inner.velocity().norm() > 0.0
    }

    /// The obstacle `dt` seconds later (moved by its velocity).
    fn advanced(&self, dt: f64) -> PyResult<Self> {
        Ok(Self {
            inner: self.inner.advanced(dt).map_err(errors::core)?,
        })
    }

    /// The same solid with another velocity (m/s).
    fn with_velocity(&self, velocity: &Bound<'_, PyAny>) -> PyResult<Self> {
        let mut o = self.inner;
        o.set_velocity(arrays::vector3(velocity, "velocity")?)
            .map_err(errors::core)?;
        Ok(Self { inner: o })
    }

    /// Signed distance of point `p` from the surface (m, negative inside),
    /// the nearest surface point and the unit normal: `(distance, surface, normal)`.
    fn point_query<'py>(
        &self,
        py: Python<'py>,
        p: &Bound<'py, PyAny>,
    ) -> PyResult<(f64, Array<'py>, Array<'py>)> {
        let q = self
            .inner
            .point_query(&arrays::vector3(p, "p")?)
            .map_err(errors::core)?;
        Ok((
            q.distance,
            arrays::array(py, &[3], vec3(&q.surface))?,
            arrays::array(py, &[3], vec3(&q.normal))?,
        ))
    }

    /// Closest pair between the solid and the segment `a`–`b`: a dict with
    /// `distance` (m, signed), `on_obstacle`, `on_segment`, `t`, `normal`.
    fn segment_query<'py>(
        &self,
        py: Python<'py>,
        a: &Bound<'py, PyAny>,
        b: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let q = self
            .inner
            .segment_query(&arrays::vector3(a, "a")?, &arrays::vector3(b, "b")?)
            .map_err(errors::core)?;
        let d = PyDict::new(py);
        d.set_item("distance", q.distance)?;
        d.set_item(
            "on_obstacle",
            arrays::array(py, &[3], vec3(&q.on_obstacle))?,
        )?;
        d.set_item("on_segment", arrays::array(py, &[3], vec3(&q.on_segment))?)?;
        d.set_item("t", q.t)?;
        d.set_item("normal", arrays::array(py, &[3], vec3(&q.normal))?)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let c = self.inner.shape().centre();
        let v = self.inner.velocity();
        format!(
            "Obstacle.{}(centre=[{:.4}, {:.4}, {:.4}], velocity=[{:.4}, {:.4}, {:.4}])",
            self.kind(),
            c.x,
            c.y,
            c.z,
            v.x,
            v.y,
            v.z
        )
    }
}

/// Obstacles from a Python sequence of `Obstacle`.
pub fn obstacles(obj: &Bound<'_, PyAny>) -> PyResult<Vec<CoreObstacle<f64>>> {
    let mut out = Vec::new();
    for item in obj
        .try_iter()
        .map_err(|_| errors::dtype("obstacles: expected a sequence of eapf.Obstacle".into()))?
    {
        let item = item?;
        let o = item.cast::<Obstacle>().map_err(|_| {
            errors::dtype(format!(
                "obstacles: expected eapf.Obstacle, got {}",
                item.get_type()
                    .name()
                    .map(|n| n.to_string())
                    .unwrap_or_default()
            ))
        })?;
        out.push(o.get().inner);
    }
    Ok(out)
}

/// The arm as capsules rigidly attached to its links (or the fixed base):
/// the geometry the planner's repulsion and the clearance checks use.
#[pyclass(module = "eapf._eapf", name = "ArmCapsules", frozen)]
#[derive(Clone)]
pub struct ArmCapsules {
    /// The core capsule set.
    pub inner: Capsules,
    /// Names, one per capsule.
    pub names: Vec<String>,
}

impl ArmCapsules {
    /// The Gen3 preset in the Python capacity.
    pub fn gen3_capsules() -> Self {
        let g = eapf_core::collision::gen3_capsules::<f64>();
        let mut inner = Capsules::new();
        let mut names = Vec::new();
        for c in g.capsules() {
            // 9 ≤ MAX_CAPSULES: cannot fail.
            let _ = inner.push(*c);
            names.push(c.name().to_string());
        }
        Self { inner, names }
    }

    /// Checks the capsules fit a model of `dof` joints.
    pub fn check(&self, model: &AnyModel) -> PyResult<()> {
        let dof = model.dof();
        for (i, c) in self.inner.capsules().iter().enumerate() {
            if let Attachment::Link(l) = c.attachment() {
                if l >= dof {
                    return Err(errors::out_of_range(format!(
                        "capsule {i} ({}) is on link {l}, but the model has {dof} links",
                        self.names[i]
                    )));
                }
            }
        }
        Ok(())
    }
}

#[pymethods]
impl ArmCapsules {
    /// Capsules from `(link, a, b, radius[, name])` tuples: `link` the 0-based
    /// link (`None` for the fixed base), `a`, `b` the axis endpoints in that
    /// link's DH frame (m), `radius` ≥ 0 (m). At most 16.
    #[new]
    fn new(capsules: &Bound<'_, PyAny>) -> PyResult<Self> {
        let mut inner = Capsules::new();
        let mut names = Vec::new();
        for (i, item) in capsules.try_iter()?.enumerate() {
            let item = item?;
            let t: Vec<Bound<'_, PyAny>> = item.extract().map_err(|_| {
                errors::dtype(format!(
                    "capsule {i}: expected (link, a, b, radius[, name])"
                ))
            })?;
            if t.len() != 4 && t.len() != 5 {
                return Err(errors::shape(format!(
                    "capsule {i}: expected (link, a, b, radius[, name]), got {} items",
                    t.len()
                )));
            }
            let link: Option<usize> = t[0].extract()?;
            let attachment = link.map_or(Attachment::Base, Attachment::Link);
            let a = arrays::vector3(&t[1], "capsule a")?;
            let b = arrays::vector3(&t[2], "capsule b")?;
            let radius: f64 = t[3].extract()?;
            let name: String = if t.len() == 5 {
                t[4].extract()?
            } else {
                format!("capsule_{i}")
            };
            let c = LinkCapsule::new(attachment, a, b, radius, "").map_err(errors::core)?;
            inner.push(c).map_err(|e| {
                errors::core_in(e, Some(&format!("at most {MAX_CAPSULES} capsules")))
            })?;
            names.push(name);
        }
        Ok(Self { inner, names })
    }

    /// The Kinova Gen3 preset: 9 capsules (base, 7 links, end-effector point);
    /// radii are the project's assumption (docs/e-apf.md §2).
    #[staticmethod]
    fn gen3() -> Self {
        Self::gen3_capsules()
    }

    fn __len__(&self) -> usize {
        self.inner.capsules().len()
    }

    /// Capsule names.
    #[getter]
    fn names(&self) -> Vec<String> {
        self.names.clone()
    }

    /// The capsules as `(link, a, b, radius, name)` tuples (link `None`: base).
    fn to_list<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let l = PyList::empty(py);
        for (c, n) in self.inner.capsules().iter().zip(&self.names) {
            l.append((
                c.attachment().link(),
                vec3(c.a()),
                vec3(c.b()),
                c.radius(),
                n.clone(),
            ))?;
        }
        Ok(l)
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyList>,))> {
        let cls = py.import("eapf._eapf")?.getattr("ArmCapsules")?;
        Ok((cls, (self.to_list(py)?,)))
    }

    /// The capsules placed for `q` in the base frame: `(a (C, 3), b (C, 3), radius (C,))`.
    fn placed<'py>(
        &self,
        py: Python<'py>,
        model: &Bound<'py, Model>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<(Array<'py>, Array<'py>, Array<'py>)> {
        let m = &model.get().inner;
        self.check(m)?;
        dispatch!(m, m, N => {
            let q = arrays::vector::<N>(q, "q")?;
            let mut data = ArmData::<f64, N>::new();
            let mut cd = CollisionData::<f64, MAX_CAPSULES>::new();
            cd.update(&self.inner, m, &mut data, &q).map_err(errors::core)?;
            let w = cd.world_capsules();
            let a: Vec<f64> = w.iter().flat_map(|c| vec3(&c.a)).collect();
            let b: Vec<f64> = w.iter().flat_map(|c| vec3(&c.b)).collect();
            let r: Vec<f64> = w.iter().map(|c| c.radius).collect();
            Ok((arrays::array(py, &[w.len(), 3], a)?, arrays::array(py, &[w.len(), 3], b)?, arrays::array(py, &[w.len()], r)?))
        })
    }

    /// Minimum whole-arm clearance at `q` to `obstacles`: a dict with
    /// `clearance` (m, negative when penetrating), `capsule`, `obstacle`,
    /// `on_arm`, `on_obstacle`, `normal`, `colliding`; `None` without obstacles.
    fn clearance<'py>(
        &self,
        py: Python<'py>,
        model: &Bound<'py, Model>,
        q: &Bound<'py, PyAny>,
        obstacles: &Bound<'py, PyAny>,
    ) -> PyResult<Option<Bound<'py, PyDict>>> {
        let m = &model.get().inner;
        self.check(m)?;
        let obs = self::obstacles(obstacles)?;
        dispatch!(m, m, N => {
            let q = arrays::vector::<N>(q, "q")?;
            let mut data = ArmData::<f64, N>::new();
            let mut cd = CollisionData::<f64, MAX_CAPSULES>::new();
            let Some(r) = arm_clearance(&self.inner, m, &mut data, &mut cd, &q, &obs).map_err(errors::core)? else {
                return Ok(None);
            };
            let d = PyDict::new(py);
            d.set_item("clearance", r.min.clearance)?;
            d.set_item("capsule", r.min.capsule)?;
            d.set_item("capsule_name", self.names[r.min.capsule].clone())?;
            d.set_item("obstacle", r.min.obstacle)?;
            d.set_item("on_arm", arrays::array(py, &[3], vec3(&r.min.on_arm))?)?;
            d.set_item("on_obstacle", arrays::array(py, &[3], vec3(&r.min.on_obstacle))?)?;
            d.set_item("normal", arrays::array(py, &[3], vec3(&r.min.normal))?)?;
            d.set_item("colliding", r.colliding)?;
            Ok(Some(d))
        })
    }

    fn __repr__(&self) -> String {
        format!("ArmCapsules({} capsules)", self.inner.capsules().len())
    }
}
