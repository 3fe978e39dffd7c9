//! The constant model of a serial arm of `N` revolute joints in modified
//! (Craig) Denavit–Hartenberg convention.
//!
//! Link `i` (1-based in the paper, 0-based here) is placed relative to link
//! `i-1` by `T_i = Rx(alpha_{i-1}) Dx(a_{i-1}) Rz(q_i + theta_i) Dz(d_i)`
//! (the paper, Section II). The end effector is `T_base · T_1 ⋯ T_N · T_tool`.

use crate::error::Error;
use crate::kinematics::{twist_sin_cos, Pose, Twist};
use crate::payload::{parallel_axis, Payload};
use crate::scalar::Real;
use nalgebra::{Matrix3, Vector3};

/// Modified-DH parameters of one joint (lengths in m, angles in rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointDh<T> {
    /// Link twist `alpha_{i-1}` about the previous x axis, rad.
    pub alpha: T,
    /// Link length `a_{i-1}` along the previous x axis, m.
    pub a: T,
    /// Constant joint-angle offset `theta_i` added to `q_i`, rad.
    pub theta_offset: T,
    /// Link offset `d_i` along the new z axis, m.
    pub d: T,
}

/// Inertial parameters of one link, expressed in its modified-DH frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkInertia<T: Real> {
    /// Mass, kg (≥ 0).
    pub mass: T,
    /// Centre of mass in the link's modified-DH frame, m.
    pub com: Vector3<T>,
    /// Inertia tensor about the centre of mass, axes of the link's DH frame, kg·m².
    pub inertia_com: Matrix3<T>,
}

/// Limits of one joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits<T> {
    /// Lower position limit, rad (`-inf` for a continuous joint).
    pub lower: T,
    /// Upper position limit, rad (`+inf` for a continuous joint).
    pub upper: T,
    /// Velocity limit (symmetric), rad/s, > 0.
    pub velocity: T,
    /// Torque limit (symmetric), N·m, > 0.
    pub effort: T,
}

/// The constant model of an `N`-joint revolute serial arm. Build it once with
/// [`ArmModel::new`] (which validates it); it is never changed by computations.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmModel<T: Real, const N: usize> {
    dh: [JointDh<T>; N],
    links: [LinkInertia<T>; N],
    limits: [JointLimits<T>; N],
    base: Pose<T>,
    tool: Pose<T>,
    gravity: Vector3<T>,
    // Derived, precomputed once (never converted in hot loops).
    pub(crate) sin_alpha: [T; N],
    pub(crate) cos_alpha: [T; N],
    /// Kind of each twist α (right angles take exact shortcuts).
    pub(crate) twist: [Twist; N],
    /// Origin of DH frame i in frame i-1 (independent of q in modified DH), m.
    pub(crate) origin_in_parent: [Vector3<T>; N],
    /// First moment of mass m·c in frame i, kg·m.
    pub(crate) first_moment: [Vector3<T>; N],
    /// Rotational inertia about the origin of frame i, kg·m².
    pub(crate) inertia_origin: [Matrix3<T>; N],
    /// Gravity expressed in DH frame 0 (the base transform applied), m/s².
    pub(crate) gravity_frame0: Vector3<T>,
}

fn check_finite<T: Real>(x: T, what: &'static str) -> Result<(), Error> {
    if x.finite() {
        Ok(())
    } else {
        Err(Error::NonFinite(what))
    }
}

fn check_vec<T: Real>(v: &Vector3<T>, what: &'static str) -> Result<(), Error> {
    v.iter().try_for_each(|x| check_finite(*x, what))
}

fn check_pose<T: Real>(p: &Pose<T>, what: &'static str) -> Result<(), Error> {
    p.rot.iter().try_for_each(|x| check_finite(*x, what))?;
    check_vec(&p.pos, what)?;
    // The rotation must be orthonormal with det +1 (to a tolerance suited to T).
    let tol = T::lit(1e-4);
    let err = (p.rot.transpose() * p.rot - Matrix3::identity())
        .abs()
        .max();
    if err > tol || (p.rot.determinant() - T::one()).abs() > tol {
        return Err(Error::OutOfRange(what));
    }
    Ok(())
}

/// Checks that an inertia tensor about the centre of mass is symmetric, positive
/// definite (by Cholesky) and satisfies the triangle inequality on its diagonal
/// (a necessary condition for a physical rigid body in any frame).
fn check_inertia<T: Real>(i: usize, l: &LinkInertia<T>) -> Result<(), Error> {
    check_finite(l.mass, "link mass")?;
    check_vec(&l.com, "link centre of mass")?;
    l.inertia_com
        .iter()
        .try_for_each(|x| check_finite(*x, "link inertia"))?;
    if l.mass < T::zero() {
        return Err(Error::NegativeMass(i));
    }
    let m = &l.inertia_com;
    let scale = m.abs().max().max(T::lit(1e-12));
    let sym_tol = scale * T::lit(1e-6);
    for r in 0..3 {
        for c in 0..r {
            if (m[(r, c)] - m[(c, r)]).abs() > sym_tol {
                return Err(Error::InertiaNotPositiveDefinite(i));
            }
        }
    }
    if l.mass == T::zero() && m.iter().all(|x| *x == T::zero()) {
        return Ok(()); // a massless link with no inertia is allowed
    }
    if nalgebra::Cholesky::new(*m).is_none() {
        return Err(Error::InertiaNotPositiveDefinite(i));
    }
    let (a, b, c) = (m[(0, 0)], m[(1, 1)], m[(2, 2)]);
    let slack = sym_tol;
    if a + b + slack < c || b + c + slack < a || a + c + slack < b {
        return Err(Error::InertiaNotPositiveDefinite(i));
    }
    Ok(())
}

impl<T: Real, const N: usize> ArmModel<T, N> {
    /// Builds and validates a model. `base` places DH frame 0 in the base frame,
    /// `tool` places the end effector in DH frame N, `gravity` is the
    /// gravitational acceleration in the base frame (m/s², e.g. (0, 0, −9.81)).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN or infinite data (position limits may be
    /// ±inf), [`Error::NegativeMass`], [`Error::InertiaNotPositiveDefinite`],
    /// and [`Error::OutOfRange`] for non-orthonormal rotations, `lower ≥ upper`
    /// or non-positive velocity/effort limits.
    pub fn new(
        dh: [JointDh<T>; N],
        links: [LinkInertia<T>; N],
        limits: [JointLimits<T>; N],
        base: Pose<T>,
        tool: Pose<T>,
        gravity: Vector3<T>,
    ) -> Result<Self, Error> {
        for j in &dh {
            check_finite(j.alpha, "DH alpha")?;
            check_finite(j.a, "DH a")?;
            check_finite(j.theta_offset, "DH theta offset")?;
            check_finite(j.d, "DH d")?;
        }
        for (i, l) in links.iter().enumerate() {
            check_inertia(i, l)?;
        }
        for l in &limits {
            if l.lower.partial_cmp(&l.lower).is_none() || l.upper.partial_cmp(&l.upper).is_none() {
                return Err(Error::NonFinite("joint position limit"));
            }
            check_finite(l.velocity, "joint velocity limit")?;
            check_finite(l.effort, "joint effort limit")?;
            if l.lower >= l.upper {
                return Err(Error::OutOfRange("joint position limits: lower >= upper"));
            }
            if l.velocity <= T::zero() {
                return Err(Error::OutOfRange("joint velocity limit <= 0"));
            }
            if l.effort <= T::zero() {
                return Err(Error::OutOfRange("joint effort limit <= 0"));
            }
        }
        check_pose(&base, "base transform")?;
        check_pose(&tool, "tool transform")?;
        check_vec(&gravity, "gravity")?;
        Ok(Self::from_validated_parts(
            dh, links, limits, base, tool, gravity,
        ))
    }

    /// Computes the derived data of parameters already known to be valid
    /// (the built-in presets, whose validity a test checks through [`ArmModel::new`]).
    pub(crate) fn from_validated_parts(
        dh: [JointDh<T>; N],
        links: [LinkInertia<T>; N],
        limits: [JointLimits<T>; N],
        base: Pose<T>,
        tool: Pose<T>,
        gravity: Vector3<T>,
    ) -> Self {
        let mut sin_alpha = [T::zero(); N];
        let mut cos_alpha = [T::zero(); N];
        let mut twist = [Twist::General; N];
        let mut origin_in_parent = [Vector3::zeros(); N];
        let mut first_moment = [Vector3::zeros(); N];
        let mut inertia_origin = [Matrix3::zeros(); N];
        for i in 0..N {
            let (s, c) = twist_sin_cos(dh[i].alpha);
            sin_alpha[i] = s;
            cos_alpha[i] = c;
            twist[i] = Twist::of(s, c);
            // Rx(alpha) Dx(a) Rz(theta) Dz(d) moves the origin to Rx(alpha)·(a, 0, d).
            origin_in_parent[i] = Vector3::new(dh[i].a, -s * dh[i].d, c * dh[i].d);
            let m = links[i].mass;
            let com = links[i].com;
            first_moment[i] = com * m;
            // Parallel-axis theorem: I_o = I_c + m (|c|² I − c cᵀ).
            inertia_origin[i] = links[i].inertia_com + parallel_axis(m, &com);
        }
        let gravity_frame0 = base.rot.transpose() * gravity;
        Self {
            dh,
            links,
            limits,
            base,
            tool,
            gravity,
            sin_alpha,
            cos_alpha,
            twist,
            origin_in_parent,
            first_moment,
            inertia_origin,
            gravity_frame0,
        }
    }

    /// The DH table.
    pub fn dh(&self) -> &[JointDh<T>; N] {
        &self.dh
    }
    /// The link inertials (DH frames).
    pub fn links(&self) -> &[LinkInertia<T>; N] {
        &self.links
    }
    /// The joint limits.
    pub fn limits(&self) -> &[JointLimits<T>; N] {
        &self.limits
    }
    /// Pose of DH frame 0 in the base frame.
    pub fn base(&self) -> &Pose<T> {
        &self.base
    }
    /// Pose of the end effector in DH frame N.
    pub fn tool(&self) -> &Pose<T> {
        &self.tool
    }
    /// Gravitational acceleration in the base frame, m/s².
    pub fn gravity(&self) -> &Vector3<T> {
        &self.gravity
    }

    /// A copy of the model with another gravity vector (base frame, m/s²).
    pub fn with_gravity(&self, gravity: Vector3<T>) -> Result<Self, Error> {
        Self::new(
            self.dh,
            self.links,
            self.limits,
            self.base,
            self.tool,
            gravity,
        )
    }

    /// A copy of the model with another tool transform (pose of the end
    /// effector in DH frame N).
    pub fn with_tool(&self, tool: Pose<T>) -> Result<Self, Error> {
        Self::new(
            self.dh,
            self.links,
            self.limits,
            self.base,
            tool,
            self.gravity,
        )
    }

    /// A copy of the model with other joint limits.
    pub fn with_limits(&self, limits: [JointLimits<T>; N]) -> Result<Self, Error> {
        Self::new(
            self.dh,
            self.links,
            limits,
            self.base,
            self.tool,
            self.gravity,
        )
    }

    /// A copy of the model carrying `payload` (mass, centre of mass and
    /// inertia in the end-effector frame) rigidly attached to the last link:
    /// the last link's inertial parameters become those of the combined body
    /// (mass `m₀ + m`, centre of mass the mass-weighted mean, inertia about
    /// the new centre by the parallel-axis theorem), the payload's frame
    /// placed by the tool transform. A model of zero joints cannot carry one.
    ///
    /// # Errors
    /// As [`Payload::validate`]; [`Error::OutOfRange`] for a non-empty payload
    /// on a model of zero joints.
    pub fn with_payload(&self, payload: &Payload<T>) -> Result<Self, Error> {
        payload.validate()?;
        let mut links = self.links;
        if !payload.is_none() {
            let Some(last) = links.last_mut() else {
                return Err(Error::OutOfRange("payload on a model without links"));
            };
            // The payload in DH frame N (the tool pose places the end effector there).
            let p = payload.transformed(&self.tool.rot, &self.tool.pos);
            let m0 = last.mass;
            let mt = m0 + p.mass;
            // A massless payload with inertia is refused by validate(), so mt > 0
            // unless both are massless (then nothing moves the centre).
            let c = if mt > T::zero() {
                (last.com * m0 + p.com * p.mass) / mt
            } else {
                last.com
            };
            // Both bodies' inertia about the combined centre of mass.
            let inertia = last.inertia_com
                + p.inertia
                + parallel_axis(m0, &(last.com - c))
                + parallel_axis(p.mass, &(p.com - c));
            *last = LinkInertia {
                mass: mt,
                com: c,
                // Exactly symmetric (the sum of symmetric terms rounds unevenly).
                inertia_com: (inertia + inertia.transpose()) * T::lit(0.5),
            };
        }
        Self::new(
            self.dh,
            links,
            self.limits,
            self.base,
            self.tool,
            self.gravity,
        )
    }

    /// Converts the model to another scalar type (e.g. an `f64` model to `f32`).
    pub fn cast<U: Real>(&self) -> Result<ArmModel<U, N>, Error> {
        let c = |x: T| U::lit(x.as_f64());
        let cv = |v: &Vector3<T>| v.map(|x| U::lit(x.as_f64()));
        let cm = |m: &Matrix3<T>| m.map(|x| U::lit(x.as_f64()));
        let cp = |p: &Pose<T>| Pose {
            rot: cm(&p.rot),
            pos: cv(&p.pos),
        };
        ArmModel::new(
            self.dh.map(|j| JointDh {
                alpha: c(j.alpha),
                a: c(j.a),
                theta_offset: c(j.theta_offset),
                d: c(j.d),
            }),
            self.links.map(|l| LinkInertia {
                mass: c(l.mass),
                com: cv(&l.com),
                inertia_com: cm(&l.inertia_com),
            }),
            self.limits.map(|l| JointLimits {
                lower: c(l.lower),
                upper: c(l.upper),
                velocity: c(l.velocity),
                effort: c(l.effort),
            }),
            cp(&self.base),
            cp(&self.tool),
            cv(&self.gravity),
        )
    }

    /// Checks a joint vector for NaN/inf.
    pub(crate) fn check_state(
        &self,
        v: &nalgebra::SVector<T, N>,
        what: &'static str,
    ) -> Result<(), Error> {
        if v.iter().all(|x| x.finite()) {
            Ok(())
        } else {
            Err(Error::NonFinite(what))
        }
    }

    /// `true` when every joint of `q` is inside its position limits.
    pub fn within_position_limits(&self, q: &nalgebra::SVector<T, N>) -> bool {
        q.iter()
            .zip(self.limits.iter())
            .all(|(x, l)| *x >= l.lower && *x <= l.upper)
    }
}
