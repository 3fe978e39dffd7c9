//! The core's error type: every fallible function returns `Result<_, Error>`.

/// Why a core computation refused its input. Nothing in the core panics on bad
/// input; it returns one of these instead.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Error {
    /// An input (state, parameter or obstacle) holds NaN or infinity. The
    /// string names the input.
    NonFinite(&'static str),
    /// A link mass is negative (the index is the 0-based link, or
    /// [`crate::payload::PAYLOAD`] for the end-effector payload).
    NegativeMass(usize),
    /// A link's inertia tensor about its centre of mass is not symmetric
    /// positive definite or violates the triangle inequality (the index as
    /// for [`Error::NegativeMass`]).
    InertiaNotPositiveDefinite(usize),
    /// A parameter is outside its documented range. The string names it.
    OutOfRange(&'static str),
    /// A fixed-capacity container is full.
    CapacityExceeded(&'static str),
    /// A matrix that must be positive definite (the mass matrix) is not.
    NotPositiveDefinite,
    /// A computation produced a non-finite value from finite inputs (for
    /// example a singular configuration); the output was not written.
    NumericalFailure(&'static str),
    /// The request cannot be satisfied (for example infeasible limits).
    Infeasible(&'static str),
    /// A function was called in a state that does not allow it.
    InvalidState(&'static str),
    /// The planner's start configuration is closer than the collision margin
    /// to an obstacle, the table or the arm itself (the pair is named).
    StartInCollision(crate::collision::Contact),
    /// The goal (configuration, or Cartesian point) is closer than the
    /// collision margin to an obstacle, the table or the arm itself.
    GoalInCollision(crate::collision::Contact),
}

/// The core's errors are errors of the language's own trait (`core::error`,
/// usable with `?` into `Box<dyn Error>` and error-reporting crates, also in
/// `no_std`).
impl core::error::Error for Error {}

impl core::fmt::Display for Error {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Error::NonFinite(what) => write!(f, "non-finite value in {what}"),
            Error::NegativeMass(crate::payload::PAYLOAD) => {
                write!(f, "the payload has a negative mass")
            }
            Error::NegativeMass(i) => write!(f, "link {i} has a negative mass"),
            Error::InertiaNotPositiveDefinite(crate::payload::PAYLOAD) => write!(
                f,
                "the payload inertia is neither zero nor symmetric positive definite"
            ),
            Error::InertiaNotPositiveDefinite(i) => {
                write!(f, "link {i} inertia is not symmetric positive definite")
            }
            Error::OutOfRange(what) => write!(f, "parameter out of range: {what}"),
            Error::CapacityExceeded(what) => write!(f, "capacity exceeded: {what}"),
            Error::NotPositiveDefinite => write!(f, "mass matrix is not positive definite"),
            Error::NumericalFailure(what) => write!(f, "numerical failure in {what}"),
            Error::Infeasible(what) => write!(f, "infeasible: {what}"),
            Error::InvalidState(what) => write!(f, "invalid state: {what}"),
            Error::StartInCollision(c) => write!(f, "start configuration in collision: {c:?}"),
            Error::GoalInCollision(c) => write!(f, "goal in collision: {c:?}"),
        }
    }
}
