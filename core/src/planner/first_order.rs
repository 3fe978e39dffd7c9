//! The first-order (kinematic) integration scheme of the planner: the field
//! commands the joint velocity directly, instead of accelerating a virtual
//! mass (the second-order scheme of [`crate::planner`]).
//!
//! One tick (`dt`) of it, from the field evaluated at `(q_k, v_{k−1})`:
//!
//! ```text
//! F      = τ_att(q_k) + Σ J_pᵀ F_rep,p(q_k)            (position forces, N·m)
//! S      = (a C_a + r C_r) / Δ                         (velocity terms, kg·m²/s)
//! m v_k  = F − s S (v_k − v_{k−1})                     (solved for v_k)
//! q_k+1  = q_k + v_k dt                                (limits and guard as always)
//! ```
//!
//! * `C_a = γ k_a 1` for a joint attraction (`v_e = q̇`), `γ k_a J_vᵀ J_v` for
//!   an end-effector attraction (`v_e = J_v q̇`); `C_r = Σ c_o J_pᵀ û ûᵀ J_p`
//!   with `c_o` the paper's repulsive coefficient at the relative speed of
//!   `v_{k−1}` ([`crate::field::FieldParams::repulsive_inertia`]). `a`, `r`
//!   switch each term on (1) or off (0).
//! * `v̇ = (v_k − v_{k−1}) / Δ`: `Δ = 1` differences per tick
//!   ([`VelocityDifference::PerTick`]), `Δ = dt` per second
//!   ([`VelocityDifference::PerSecond`], 1/dt = 100× heavier at dt = 0.01 s).
//!   The difference is backward in `v_k`, so the step is implicit (a linear
//!   solve) and needs no history beyond the last command.
//! * `s = +1` with [`VelocityTermSign::Inertia`] (the consistent
//!   Euler–Lagrange sign: the terms resist a change of the command, a
//!   heavy-ball momentum `v_k = (F + S v_{k−1})/(m + S)`); `s = −1` with the
//!   paper's printed sign, which makes `m − S` indefinite as soon as `S > m`
//!   (`m − γk_a = 1 − 4 < 0` per tick with a unit `m`). The same safeguard as
//!   the second-order scheme keeps it solvable: the subtracted part is scaled
//!   so that `m 1 − S ⪰ 0.1 m 1` (the attractive part of a joint attraction
//!   exactly, being a multiple of 1; the rest by its trace, an upper bound of
//!   its largest eigenvalue).
//! * [`FirstOrderCommand::Velocity`]: `v_k` as solved, `m` the virtual mass
//!   acting as a damping (rad/s per N·m = 1/m). [`FirstOrderCommand::NormalisedStep`]:
//!   the solved `v_k` rescaled to the joint-space step length
//!   `η min(1, ρ_g/ρ_b)` per tick (`‖v_k‖ dt`), `ρ_g` the goal distance and
//!   `ρ_b` the braking distance (rad, or m for an end-effector goal): the
//!   steps shrink on the last stretch, so the arm neither chatters around
//!   the goal nor, with the momentum of the velocity term, orbits it (a
//!   constant-length step with momentum has a limit cycle about the goal).
//! * The goal counts as reached as soon as it is within tolerance: a
//!   first-order command has no momentum to settle (the second-order
//!   scheme also asks `‖q̇‖∞ ≤ settle_speed`).
//!   With a scalar `S` (joint attraction, no repulsive term) the rescaled
//!   direction is exactly the normalised total force `F + s F_vel`; otherwise
//!   it is the direction of the linear solve (the project's definition).
//! * With `γ = 0`, or both terms off, `S = 0` and the step is `v_k = F / m`
//!   (then normalised): the classic first-order APF, bitwise (no solve).
//!
//! Nothing here is in the paper, which states no integration scheme; each
//! reading is one of the project's interpretations (`docs/e-apf.md` §1.2).

use super::{FieldEvaluation, VelocityTermSign};
use crate::error::Error;
use crate::scalar::Real;
use nalgebra::{SMatrix, SVector};

/// The repulsive gain of the first-order presets, N·m² (the project's choice,
/// not the paper's 10: with k_r = 10 the goal, 0.25 m from the cylinder
/// inside ρ_o = 0.4 m, is never reached; measured in `docs/e-apf.md` §1.2).
pub const FIRST_ORDER_K_R: f64 = 0.1;

/// The joint-space step length of the normalised-step presets, rad per tick
/// (0.01 rad per 0.01 s tick, a joint speed of 1 rad/s; the project's choice).
pub const FIRST_ORDER_STEP: f64 = 0.01;

/// How the planner turns the field into motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum IntegrationScheme<T> {
    /// A damped virtual mass accelerated by the field (semi-implicit Euler,
    /// the velocity terms as implicit inertia): [`crate::planner`].
    SecondOrder,
    /// The field commands the joint velocity (this module).
    FirstOrder(FirstOrder<T>),
}

/// What the first-order scheme commands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FirstOrderCommand<T> {
    /// The joint velocity `v = F_total / m`, rad/s (speed-limited as always).
    Velocity,
    /// A joint-space step of `step` rad per tick along the total force
    /// (Euclidean norm), shortened to the goal distance on the last stretch.
    NormalisedStep {
        /// Step length η, rad per tick (> 0).
        step: T,
        /// Braking distance ρ_b, rad or m (> 0): within it the step is
        /// `η ρ_g / ρ_b`.
        braking: T,
    },
}

/// The braking distance of the normalised-step presets, rad or m (the
/// project's choice, 5 step lengths: with 0.02 the momentum of the velocity
/// term orbits the goal at 2.5 cm with an end-effector attraction; with
/// 0.1 the last stretch takes longer; measured in `docs/e-apf.md` §1.2).
pub const FIRST_ORDER_BRAKING: f64 = 0.05;

/// Which point the goal attracts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttractionPoint {
    /// The joints: `τ_att = −k_a (q − q_g)` (reaches the configuration).
    Joint,
    /// The end effector, to the end-effector position of a joint goal,
    /// `FK(q_g)`: `τ_att = −J_vᵀ k_a (x − FK(q_g))`. The goal is then reached
    /// when the end effector is within `ee_tolerance` of `FK(q_g)` (the
    /// redundant joints are free: the arm may arrive in another
    /// configuration). A Cartesian goal is attracted this way anyway.
    EndEffector,
}

/// How `v̇` is differenced from the commanded velocities.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelocityDifference {
    /// `v̇ = v_k − v_{k−1}` (change per tick).
    PerTick,
    /// `v̇ = (v_k − v_{k−1}) / dt` (change per second).
    PerSecond,
}

/// The first-order scheme's settings (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstOrder<T> {
    /// Velocity command or normalised step.
    pub command: FirstOrderCommand<T>,
    /// Joint or end-effector attraction.
    pub attraction: AttractionPoint,
    /// The attractive velocity term `γ k_a v̇_e` on (else dropped).
    pub attractive_velocity_term: bool,
    /// The repulsive velocity term `γ k_r (3/v_o − 2/μ_o) v̇_o / v_o³` on.
    pub repulsive_velocity_term: bool,
    /// Per tick or per second.
    pub difference: VelocityDifference,
}

impl<T: Real> FirstOrder<T> {
    /// The normalised step of [`FIRST_ORDER_STEP`] rad with the braking
    /// distance [`FIRST_ORDER_BRAKING`], joint attraction, the attractive
    /// velocity term per tick, the repulsive one off: the reading that
    /// reproduces the paper's claims best (`docs/e-apf.md` §4).
    pub fn normalised_step() -> Self {
        Self {
            command: FirstOrderCommand::NormalisedStep {
                step: T::lit(FIRST_ORDER_STEP),
                braking: T::lit(FIRST_ORDER_BRAKING),
            },
            attraction: AttractionPoint::Joint,
            attractive_velocity_term: true,
            repulsive_velocity_term: false,
            difference: VelocityDifference::PerTick,
        }
    }

    /// The velocity command with joint attraction, both velocity terms per
    /// tick.
    pub fn velocity_command() -> Self {
        Self {
            command: FirstOrderCommand::Velocity,
            attraction: AttractionPoint::Joint,
            attractive_velocity_term: true,
            repulsive_velocity_term: true,
            difference: VelocityDifference::PerTick,
        }
    }

    /// Checks the settings.
    pub fn validate(&self) -> Result<(), Error> {
        if let FirstOrderCommand::NormalisedStep { step, braking } = self.command {
            if !(step.finite() && braking.finite()) {
                return Err(Error::NonFinite(
                    "first-order step length or braking distance",
                ));
            }
            if step <= T::zero() || braking <= T::zero() {
                return Err(Error::OutOfRange(
                    "first-order step length and braking distance must be > 0",
                ));
            }
        }
        Ok(())
    }
}

/// The commanded joint velocity `v_k` of one first-order tick (module docs),
/// before the speed limit, from the field `e` evaluated at `(q_k, v_prev)`;
/// `goal_distance` is the distance to what attracts (the goal, or the escape
/// sub-goal while walking).
///
/// # Errors
/// [`Error::NumericalFailure`] if the solve fails or gives a non-finite
/// velocity.
pub(super) fn commanded_velocity<T: Real, const N: usize>(
    fo: &FirstOrder<T>,
    sign: VelocityTermSign,
    mass: T,
    dt: T,
    e: &FieldEvaluation<T, N>,
    v_prev: &SVector<T, N>,
    goal_distance: T,
) -> Result<SVector<T, N>, Error> {
    let per = match fo.difference {
        VelocityDifference::PerTick => T::one(),
        VelocityDifference::PerSecond => dt,
    };
    // The attractive term of a joint attraction is the scalar c_a 1 (kept
    // apart so the paper-sign safeguard can treat it exactly).
    let mut scalar = T::zero();
    let mut matrix = SMatrix::<T, N, N>::zeros();
    if fo.attractive_velocity_term {
        scalar = e.attractive_velocity_scalar / per;
        matrix += e.attractive_velocity_inertia / per;
    }
    if fo.repulsive_velocity_term {
        matrix += e.repulsive_velocity_inertia / per;
    }
    let tau = e.tau;
    let w = if scalar == T::zero() && matrix.iter().all(|x| *x == T::zero()) {
        // The classic first-order APF, no solve (bitwise for γ = 0).
        tau / mass
    } else {
        let (a, b) = match sign {
            VelocityTermSign::Inertia => {
                let s = matrix + SMatrix::<T, N, N>::identity() * scalar;
                (SMatrix::<T, N, N>::identity() * mass + s, tau + s * v_prev)
            }
            VelocityTermSign::PaperLiteral => {
                // Keep m 1 − S ⪰ 0.1 m 1: the scalar part exactly, the
                // matrix part by its trace (λ_max ≤ trace for S ⪰ 0).
                let budget = T::lit(0.9) * mass;
                let sc = scalar.min(budget);
                let left = budget - sc;
                let tr = matrix.trace();
                let k = if tr > left {
                    if tr > T::zero() {
                        left / tr
                    } else {
                        T::zero()
                    }
                } else {
                    T::one()
                };
                let s = matrix * k + SMatrix::<T, N, N>::identity() * sc;
                (SMatrix::<T, N, N>::identity() * mass - s, tau - s * v_prev)
            }
        };
        let chol = nalgebra::Cholesky::new(a)
            .ok_or(Error::NumericalFailure("first-order velocity-term matrix"))?;
        chol.solve(&b)
    };
    if !w.iter().all(|x| x.finite()) {
        return Err(Error::NumericalFailure("first-order velocity command"));
    }
    Ok(match fo.command {
        FirstOrderCommand::Velocity => w,
        FirstOrderCommand::NormalisedStep { step, braking } => {
            let len = w.norm() * dt;
            let want = step * (goal_distance / braking).min(T::one());
            if len > T::zero() {
                w * (want / len)
            } else {
                w
            }
        }
    })
}
