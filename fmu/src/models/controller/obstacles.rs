//! The obstacle slots of the controller FMUs and the core shapes they stand
//! for: one mapping each way ([`slot_shape`], [`slot_of`]), so any core
//! shape in any orientation can be put in a slot and read back.
//!
//! A slot places every kind the same way: centre `c` and orientation `R`
//! (roll-pitch-yaw, URDF convention `R = Rz(yaw) Ry(pitch) Rx(roll)`); the
//! shape's own z axis `R ẑ` is a cylinder's or capsule's axis, its x, y, z
//! axes a box's edges:
//!
//! | kind | core shape |
//! |---|---|
//! | sphere | ball of `radius` about `c` |
//! | cylinder | `Shape::cylinder(c, R ẑ, radius, half_length)` |
//! | box | `Shape::cuboid(c, R, half_extents)` |
//! | capsule | `Shape::capsule(c − half_length R ẑ, c + half_length R ẑ, radius)` |
//! | half-space | `Shape::half_space_through(c, R ẑ)` (solid where `(x − c)·R ẑ ≤ 0`) |
//!
//! A half-space read back is placed at the foot of the perpendicular from
//! the base origin to its plane (any point of the plane describes it).

use super::variables::kind;
use crate::fmi::ModelError;
use eapf_core::geometry::Shape;
use nalgebra::{Rotation3, UnitQuaternion, Vector3};

/// The values of one obstacle slot (m, rad, base frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlotValues {
    /// `obstacle<k>_kind` ([`kind`]).
    pub kind: i32,
    /// Radius (sphere, cylinder, capsule), m.
    pub radius: f64,
    /// Half length along the shape's z (cylinder, capsule), m.
    pub half_length: f64,
    /// Half extents along the shape's x, y, z (box), m.
    pub half_extents: [f64; 3],
    /// Centre, m.
    pub centre: [f64; 3],
    /// Roll, pitch, yaw, rad.
    pub rpy: [f64; 3],
}

fn rotation(rpy: &[f64; 3]) -> Rotation3<f64> {
    Rotation3::from_euler_angles(rpy[0], rpy[1], rpy[2])
}

/// The core shape of slot values (kind ≠ none); the core checks the
/// dimensions (> 0) and values (finite).
pub fn slot_shape(s: &SlotValues) -> Result<Shape<f64>, ModelError> {
    let c = Vector3::from(s.centre);
    let r = rotation(&s.rpy);
    let axis = r * Vector3::z();
    Ok(match s.kind {
        kind::SPHERE => Shape::sphere(c, s.radius)?,
        kind::CYLINDER => Shape::cylinder(c, axis, s.radius, s.half_length)?,
        kind::BOX => Shape::cuboid(c, *r.matrix(), Vector3::from(s.half_extents))?,
        kind::CAPSULE => {
            let h = axis * s.half_length;
            Shape::capsule(c - h, c + h, s.radius)?
        }
        kind::HALF_SPACE => Shape::half_space_through(c, axis)?,
        k => return Err(ModelError::new(format!("obstacle kind {k} is not a shape"))),
    })
}

/// The roll-pitch-yaw of a rotation that takes ẑ to the unit vector `axis`
/// (the shortest one; a half turn about x for −ẑ).
fn rpy_of_axis(axis: &Vector3<f64>) -> [f64; 3] {
    let q = UnitQuaternion::rotation_between(&Vector3::z(), axis).unwrap_or_else(|| {
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), core::f64::consts::PI)
    });
    let (roll, pitch, yaw) = q.euler_angles();
    [roll, pitch, yaw]
}

/// The slot values of a core shape. Dimensions a kind does not use are
/// `unused` (a valid value, so the slot stays valid if its kind is changed).
/// A capsule whose segment is shorter than `2 · min_half_length` (a ball)
/// becomes a sphere.
pub fn slot_of(shape: &Shape<f64>, unused: f64, min_half_length: f64) -> SlotValues {
    let mut s = SlotValues {
        kind: kind::SPHERE,
        radius: unused,
        half_length: unused,
        half_extents: [unused; 3],
        centre: shape.centre().into(),
        rpy: [0.0; 3],
    };
    match shape {
        Shape::Sphere(b) => s.radius = b.radius(),
        Shape::Cylinder(c) => {
            s.kind = kind::CYLINDER;
            s.radius = c.radius();
            s.half_length = c.half_height();
            s.rpy = rpy_of_axis(c.axis());
        }
        Shape::Cuboid(b) => {
            s.kind = kind::BOX;
            s.half_extents = (*b.half_extents()).into();
            let (roll, pitch, yaw) = Rotation3::from_matrix_unchecked(*b.rotation()).euler_angles();
            s.rpy = [roll, pitch, yaw];
        }
        Shape::Capsule(c) => {
            let d = c.b() - c.a();
            s.radius = c.radius();
            if 0.5 * d.norm() >= min_half_length {
                s.kind = kind::CAPSULE;
                s.half_length = 0.5 * d.norm();
                s.rpy = rpy_of_axis(&d.normalize());
            }
        }
        Shape::HalfSpace(h) => {
            s.kind = kind::HALF_SPACE;
            s.rpy = rpy_of_axis(h.normal());
        }
    }
    s
}
