//! Self-collision: which pairs of the arm's capsules are checked against each
//! other, and their clearance.
//!
//! As Pinocchio's `GeometryModel::collisionPairs` (and MoveIt's allowed
//! collision matrix, inverted), a robot lists the capsule pairs that *can*
//! collide ([`SelfCollisionPairs`], held by [`crate::collision::ArmCapsules`]).
//! Left out are the pairs on adjacent bodies (they share a joint and overlap
//! there by construction) and the pairs the kinematics and joint limits keep
//! apart. How a robot's list is derived and justified is the robot module's
//! business (the Gen3's: [`crate::collision::GEN3_SELF_COLLISION_PAIRS`]).
//!
//! The clearance of a pair is `distance(axis_1, axis_2) − r_1 − r_2` (m):
//! positive when apart (then the capsules' distance), negative when they
//! overlap. Exact (segment–segment closest points).

use crate::collision::{Attachment, WorldCapsule};
use crate::error::Error;
use crate::geometry::Capsule;
use crate::scalar::Real;
use nalgebra::Vector3;

/// Most pairs a [`SelfCollisionPairs`] holds.
pub const MAX_SELF_PAIRS: usize = 64;

/// Two capsules (indices into [`crate::collision::ArmCapsules::capsules`]),
/// `first < second`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct CapsulePair {
    /// Lower capsule index.
    pub first: usize,
    /// Higher capsule index.
    pub second: usize,
}

/// The capsule pairs checked for self-collision (at most [`MAX_SELF_PAIRS`]),
/// each stored once with `first < second`, in insertion order.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct SelfCollisionPairs {
    pairs: heapless::Vec<CapsulePair, MAX_SELF_PAIRS>,
}

impl SelfCollisionPairs {
    /// No pairs (self-collision not checked).
    pub fn new() -> Self {
        Self::default()
    }

    /// The pairs `(i, j)` in this order (either index order is accepted).
    ///
    /// # Errors
    /// As [`SelfCollisionPairs::push`].
    pub fn from_pairs(pairs: &[(usize, usize)]) -> Result<Self, Error> {
        let mut out = Self::new();
        for &(i, j) in pairs {
            out.push(i, j)?;
        }
        Ok(out)
    }

    /// Adds the pair of capsules `i` and `j`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `i == j` or a pair already listed;
    /// [`Error::CapacityExceeded`] beyond [`MAX_SELF_PAIRS`].
    pub fn push(&mut self, i: usize, j: usize) -> Result<(), Error> {
        if i == j {
            return Err(Error::OutOfRange("self-collision pair of one capsule"));
        }
        let p = CapsulePair {
            first: i.min(j),
            second: i.max(j),
        };
        if self.pairs.contains(&p) {
            return Err(Error::OutOfRange("self-collision pair listed twice"));
        }
        self.pairs
            .push(p)
            .map_err(|_| Error::CapacityExceeded("self-collision pairs"))
    }

    /// The pairs.
    pub fn pairs(&self) -> &[CapsulePair] {
        &self.pairs
    }

    /// `true` when capsules `i` and `j` are checked against each other.
    pub fn contains(&self, i: usize, j: usize) -> bool {
        self.pairs.contains(&CapsulePair {
            first: i.min(j),
            second: i.max(j),
        })
    }

    /// Checks every index against a set of `capsule_count` capsules.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] when a pair names a capsule `≥ capsule_count`.
    pub fn check_count(&self, capsule_count: usize) -> Result<(), Error> {
        if self.pairs.iter().any(|p| p.second >= capsule_count) {
            return Err(Error::OutOfRange("self-collision pair capsule index"));
        }
        Ok(())
    }
}

/// Closest points and clearance of one checked pair of placed capsules
/// (base frame, m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfPairClearance<T: Real> {
    /// Index of the pair in [`SelfCollisionPairs::pairs`].
    pub pair: usize,
    /// The pair's lower capsule index.
    pub first: usize,
    /// The pair's higher capsule index.
    pub second: usize,
    /// What the first capsule is fixed to.
    pub first_attachment: Attachment,
    /// What the second capsule is fixed to.
    pub second_attachment: Attachment,
    /// Axis distance minus both radii, m (negative when overlapping).
    pub clearance: T,
    /// Point of the first capsule's axis nearest the second's.
    pub on_first_axis: Vector3<T>,
    /// Point of the second capsule's axis nearest the first's.
    pub on_second_axis: Vector3<T>,
    /// Unit vector from the second capsule towards the first (the direction
    /// that separates them, for the first; the second moves along `−normal`).
    pub normal: Vector3<T>,
}

/// The clearance of two placed capsules (exact): see [`SelfPairClearance`]
/// (reported with pair index 0).
///
/// # Errors
/// [`Error::NumericalFailure`] if the geometry overflows.
pub fn capsule_pair_clearance<T: Real>(
    first: (usize, &WorldCapsule<T>),
    second: (usize, &WorldCapsule<T>),
) -> Result<SelfPairClearance<T>, Error> {
    let (i, a) = first;
    let (j, b) = second;
    // The second capsule's axis against the first capsule as a solid: the
    // distance from the first's surface to the second's axis, along the
    // first's outward normal (which points towards the second).
    let solid = Capsule::new_unchecked(a.a, a.b, a.radius);
    let q = solid.segment_query(&b.a, &b.b);
    let clearance = q.distance - b.radius;
    if !clearance.finite() || !q.normal.iter().all(|x| x.finite()) {
        return Err(Error::NumericalFailure("self-collision clearance"));
    }
    Ok(SelfPairClearance {
        pair: 0,
        first: i,
        second: j,
        first_attachment: a.attachment,
        second_attachment: b.attachment,
        clearance,
        on_first_axis: q.on_obstacle - q.normal * a.radius,
        on_second_axis: q.on_segment,
        normal: -q.normal,
    })
}
