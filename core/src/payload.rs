//! A payload rigidly carried by the end effector (a tool, a gripped part): its
//! mass, centre of mass and inertia, all in the end-effector frame.
//!
//! [`ArmModel::with_payload`](crate::model::ArmModel::with_payload) adds it to
//! the last link's inertial parameters (the combined body's mass, centre of
//! mass and inertia about the combined centre of mass, by the parallel-axis
//! theorem), so every dynamics routine sees it with no extra cost per call.

use crate::error::Error;
use crate::scalar::Real;
use nalgebra::{Matrix3, Vector3};

/// The link index that [`Error::NegativeMass`] and
/// [`Error::InertiaNotPositiveDefinite`] carry when the payload, not a link, is
/// at fault.
pub const PAYLOAD: usize = usize::MAX;

/// Inertial parameters of a payload, expressed in the end-effector frame (the
/// model's tool frame, placed in the last DH frame by
/// [`ArmModel::tool`](crate::model::ArmModel::tool)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Payload<T: Real> {
    /// Mass, kg (≥ 0).
    pub mass: T,
    /// Centre of mass in the end-effector frame, m.
    pub com: Vector3<T>,
    /// Inertia tensor about the centre of mass, axes of the end-effector
    /// frame, kg·m². Either all zero (a point mass) or symmetric positive
    /// definite with principal moments obeying the triangle inequality.
    pub inertia: Matrix3<T>,
}

impl<T: Real> Default for Payload<T> {
    /// No payload.
    fn default() -> Self {
        Self::none()
    }
}

impl<T: Real> Payload<T> {
    /// No payload (zero mass, zero inertia).
    pub fn none() -> Self {
        Self {
            mass: T::zero(),
            com: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }

    /// A point mass of `mass` kg at `com` (m, end-effector frame), no inertia
    /// about its own centre.
    pub fn point_mass(mass: T, com: Vector3<T>) -> Self {
        Self {
            mass,
            com,
            inertia: Matrix3::zeros(),
        }
    }

    /// A validated payload (see [`Payload::validate`]).
    ///
    /// # Errors
    /// As [`Payload::validate`].
    pub fn new(mass: T, com: Vector3<T>, inertia: Matrix3<T>) -> Result<Self, Error> {
        let p = Self { mass, com, inertia };
        p.validate()?;
        Ok(p)
    }

    /// `true` when the payload changes nothing (zero mass and zero inertia).
    pub fn is_none(&self) -> bool {
        self.mass == T::zero() && self.inertia.iter().all(|x| *x == T::zero())
    }

    /// Checks the payload is physical.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN or infinite data;
    /// [`Error::NegativeMass`]`(`[`PAYLOAD`]`)` for a negative mass;
    /// [`Error::InertiaNotPositiveDefinite`]`(`[`PAYLOAD`]`)` for an inertia
    /// that is neither zero nor symmetric positive definite, one that breaks
    /// the triangle inequality (no rigid body has it), or inertia without mass.
    pub fn validate(&self) -> Result<(), Error> {
        if !self.mass.finite() {
            return Err(Error::NonFinite("payload mass"));
        }
        if !self.com.iter().all(|x| x.finite()) {
            return Err(Error::NonFinite("payload centre of mass"));
        }
        if !self.inertia.iter().all(|x| x.finite()) {
            return Err(Error::NonFinite("payload inertia"));
        }
        if self.mass < T::zero() {
            return Err(Error::NegativeMass(PAYLOAD));
        }
        let m = &self.inertia;
        if m.iter().all(|x| *x == T::zero()) {
            return Ok(()); // a point mass (or no payload)
        }
        if self.mass == T::zero() {
            return Err(Error::InertiaNotPositiveDefinite(PAYLOAD));
        }
        // The same tolerances as the link check of `ArmModel::new`.
        let scale = m.abs().max();
        let tol = scale * T::lit(1e-6);
        for r in 0..3 {
            for c in 0..r {
                if (m[(r, c)] - m[(c, r)]).abs() > tol {
                    return Err(Error::InertiaNotPositiveDefinite(PAYLOAD));
                }
            }
        }
        if nalgebra::Cholesky::new(*m).is_none() {
            return Err(Error::InertiaNotPositiveDefinite(PAYLOAD));
        }
        let (a, b, c) = (m[(0, 0)], m[(1, 1)], m[(2, 2)]);
        if a + b + tol < c || b + c + tol < a || a + c + tol < b {
            return Err(Error::InertiaNotPositiveDefinite(PAYLOAD));
        }
        Ok(())
    }

    /// The payload expressed in another frame: `rot` and `pos` place the
    /// end-effector frame in that frame (`p' = rot·p + pos`, `I' = rot·I·rotᵀ`).
    pub fn transformed(&self, rot: &Matrix3<T>, pos: &Vector3<T>) -> Self {
        Self {
            mass: self.mass,
            com: rot * self.com + pos,
            inertia: rot * self.inertia * rot.transpose(),
        }
    }
}

/// Inertia of a point mass `m` at offset `r` about the origin,
/// `m (|r|² I − r rᵀ)` (the parallel-axis term), kg·m².
pub(crate) fn parallel_axis<T: Real>(m: T, r: &Vector3<T>) -> Matrix3<T> {
    (Matrix3::identity() * r.dot(r) - r * r.transpose()) * m
}
