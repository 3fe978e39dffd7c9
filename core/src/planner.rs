//! The whole-arm APF / E-APF path planner (the paper, Section III).
//!
//! The planner integrates a *virtual* joint-space dynamics whose forces are the
//! paper's potential-field forces, acting on the whole arm through the
//! Jacobians of control points (the closest point of every arm capsule to every
//! obstacle), not on the end effector alone:
//!
//! ```text
//! A(q, q̇) q̈ = τ_att(q) + Σ_pairs J_pᵀ F_rep,p(q) − D q̇
//! A = (m_v + c_a) 1 + Σ_pairs c_o,p J_pᵀ û_p û_pᵀ J_p
//! ```
//!
//! * `τ_att = −k_a (q − q_g)` for a joint-space goal (the paper's goal is a
//!   joint configuration), or `J_vᵀ (−k_a (x − x_g))` for a Cartesian goal.
//! * `F_rep = k_r (1/r_o − 1/ρ_o)/r_o² · n` (FIRAS) along the unit normal `n`
//!   from the obstacle to the arm, with `r_o` the capsule's clearance.
//! * `c_a = γ k_a` and `c_o = γ k_r (3/v_o − 2/μ_o)/v_o³` are the E-APF velocity
//!   terms (see [`crate::field`]). `v_o` is the speed of the control point
//!   relative to the obstacle, `û` the direction of that relative velocity (the
//!   normal `n` when it is zero): the paper's one-dimensional formula is applied
//!   along the relative velocity. `v̇` is not differenced from past steps: the
//!   terms are moved to the left-hand side as inertia and solved implicitly,
//!   which is exact for the Euler–Lagrange form and needs no history.
//! * Sign: the generalized force of a field is the negative of the
//!   Euler–Lagrange expression of `L = K − U`; the paper's position terms
//!   follow that sign and its velocity terms the opposite one, which makes the
//!   effective inertia `m_v − γk_a − c_o` negative for slow motion (it diverges:
//!   see `docs/e-apf.md`). [`VelocityTermSign::Inertia`] (the default) uses the
//!   consistent sign, so the velocity terms add inertia; the paper's literal
//!   sign is available as [`VelocityTermSign::PaperLiteral`], kept positive
//!   definite by requiring `m_v > γ k_a` and by scaling the subtracted inertia.
//! * `D = 2 ζ √(k_a m_b) 1` with `m_b` the base inertia (`m_v ± c_a`): ζ = 1
//!   gives a critically damped approach in free space for every γ.
//! * With `γ = 0` every velocity term is exactly zero and the planner is the
//!   classic APF.
//!
//! Optional ingredients, each switchable: the goal-distance factor of Ge & Cui
//! (IEEE T-RA 16(5), 2000), which multiplies the repulsive potential by a
//! smoothed `ρ_g^n` so the goal is an equilibrium again, and a random-walk
//! local-minimum escape (a temporary sub-goal in a random joint direction when
//! the arm stalls away from the goal).
//!
//! The scheme above is [`IntegrationScheme::SecondOrder`]; the first-order
//! (kinematic) reading, in which the field commands the joint velocity or a
//! normalised joint step, is [`IntegrationScheme::FirstOrder`]
//! ([`first_order`]). Both share the field, the limits, the guard, the stall
//! test and escape, and the outcomes.
//!
//! Two ways to use it, sharing one implementation: [`Planner::step`] advances
//! one tick (streaming, for a reactive loop), [`plan`] runs to an outcome and
//! returns the waypoints.

use crate::collision::{ArmCapsules, CollisionData, Contact};
use crate::error::Error;
use crate::field::FieldParams;
use crate::geometry::Obstacle;
use crate::kinematics::{ensure_kinematics, point_jacobian_world, ArmData};
use crate::model::ArmModel;
use crate::motion_guard::{advance, nearest_contact, NearestContact, SweepBounds};
use crate::scalar::Real;
use crate::self_collision::capsule_pair_clearance;
use nalgebra::{SMatrix, SVector, Vector3};

mod escape;
pub use escape::{SampledEscape, CERTIFY_CALLS, ESCAPE_TREE_CAPACITY};
pub mod first_order;
pub use first_order::{
    AttractionPoint, FirstOrder, FirstOrderCommand, IntegrationScheme, VelocityDifference,
};

/// Relative improvement of the goal distance that counts as progress (2 %).
pub const STALL_RELATIVE_PROGRESS: f64 = 0.02;

/// Largest number of obstacles a planner scene holds.
pub const MAX_OBSTACLES: usize = 16;

/// How the E-APF velocity terms enter the virtual dynamics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelocityTermSign {
    /// Consistent Euler–Lagrange sign: the terms add inertia (default).
    Inertia,
    /// The paper's printed sign: the terms remove inertia (needs `m_v > γ k_a`).
    PaperLiteral,
}

/// The goal of a plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Goal<T: Real, const N: usize> {
    /// A joint configuration, rad (the paper's goal).
    Joint(SVector<T, N>),
    /// An end-effector position in the base frame, m.
    Cartesian(Vector3<T>),
}

/// The goal-distance factor of Ge & Cui, smoothed: the repulsive potential is
/// multiplied by `f(ρ_g) = ρ_g^n / (ρ_g^n + ρ_g0^n)`, `ρ_g` the distance to the
/// goal (joint-space norm in rad for a joint goal, m for a Cartesian goal).
/// Near the goal `f ≈ (ρ_g/ρ_g0)^n` as in Ge & Cui; far from it `f → 1`, the
/// classic field (the paper's gains are kept where the arm starts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalFactor<T> {
    /// Switch.
    pub enabled: bool,
    /// Exponent `n` (Ge & Cui require n > 0; default 2).
    pub exponent: T,
    /// Distance scale `ρ_g0` (rad or m; default 0.5).
    pub scale: T,
    /// `true`: the smoothed, saturating `ρ_g^n / (ρ_g^n + ρ_g0^n)`; `false`: Ge &
    /// Cui's plain `(ρ_g/ρ_g0)^n`.
    pub saturating: bool,
}

/// Random-walk escape from local minima.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Escape<T> {
    /// Switch.
    pub enabled: bool,
    /// The arm counts as stalled when the goal distance has not improved by
    /// `stall_progress` for `stall_steps` steps while `‖q̇‖∞` is below this
    /// (rad/s), or for `10 × stall_steps` steps at any speed (a limit cycle).
    pub stall_speed: T,
    /// Window of the stall test, steps.
    pub stall_steps: u32,
    /// Improvement of the goal distance that counts as progress (rad, or m for
    /// a Cartesian goal); an improvement by [`STALL_RELATIVE_PROGRESS`] of the
    /// distance counts too (a slow exponential approach is progress).
    pub stall_progress: T,
    /// Length of the first random-walk sub-goal offset, rad (joint-space norm).
    pub walk_distance: T,
    /// Each further escape multiplies the offset by this (≥ 1), up to π rad.
    pub walk_growth: T,
    /// Steps spent attracted to the sub-goal.
    pub walk_steps: u32,
    /// Escapes tried before reporting a local minimum.
    pub max_escapes: u32,
    /// Seed of the deterministic random directions.
    pub seed: u64,
    /// The sampled escape (a sub-goal on a path found by a bounded
    /// RRT-Connect, followed along certified segments) instead of the
    /// random walk; see [`SampledEscape`].
    pub sampling: SampledEscape<T>,
}

/// Self-collision avoidance: the same FIRAS field as for obstacles
/// (`k_r (1/r − 1/ρ)/r²`, the field's `k_r`, floors and caps, the goal factor
/// and the E-APF velocity terms) between the two closest points of every
/// checked capsule pair ([`ArmCapsules::self_pairs`]), acting on both links
/// through both points' Jacobians, with its own influence distance `ρ_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfCollisionField<T> {
    /// Switch (the guard and the start/goal checks apply either way).
    pub enabled: bool,
    /// Influence distance `ρ_s`, m: pairs farther apart exert nothing
    /// (project default 0.1 m; docs/e-apf.md).
    pub influence: T,
}

/// Everything the planner needs besides the model, the arm geometry and the
/// obstacles. Every field has a documented default ([`PlannerConfig::paper_eapf`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannerConfig<T: Real, const N: usize> {
    /// Field gains, bounds and safeguards.
    pub field: FieldParams<T>,
    /// Sign convention of the velocity terms.
    pub velocity_sign: VelocityTermSign,
    /// Second-order virtual dynamics (default) or the first-order scheme.
    pub scheme: IntegrationScheme<T>,
    /// Ge & Cui goal-distance factor.
    pub goal_factor: GoalFactor<T>,
    /// Local-minimum escape.
    pub escape: Escape<T>,
    /// Self-collision avoidance.
    pub self_collision: SelfCollisionField<T>,
    /// Virtual joint-space inertia `m_v` (default 1).
    pub virtual_mass: T,
    /// Damping ratio ζ of the free-space approach (default 1).
    pub damping_ratio: T,
    /// Planner time step, s of virtual time (default 0.01 s).
    pub dt: T,
    /// Joint speed limit of the planned motion, rad/s (default: the model's).
    pub velocity_limit: SVector<T, N>,
    /// Goal reached when `‖q − q_g‖∞` is below this, rad (default 0.01 rad).
    pub goal_tolerance: T,
    /// Goal reached (Cartesian goal) when the end effector is this close, m (5 mm).
    pub ee_tolerance: T,
    /// … and `‖q̇‖∞` is below this, rad/s (default 0.05 rad/s).
    pub settle_speed: T,
    /// Margin the arm keeps from every obstacle, the table and itself, m
    /// (default 0: capsules may touch, the links are then still ≥ 5 mm apart).
    /// A start or goal closer than this is refused; a step that would come
    /// closer is cut short at the margin and reported as
    /// [`StepStatus::Collision`].
    pub collision_margin: T,
    /// Step budget of [`plan`] (default 20000).
    pub max_steps: u32,
}

impl<T: Real, const N: usize> PlannerConfig<T, N> {
    fn base(model: &ArmModel<T, N>, field: FieldParams<T>) -> Self {
        // Every number below is the project's choice (not the paper's), each
        // documented on its field and, with the reason, in docs/e-apf.md §1.
        Self {
            field,
            velocity_sign: VelocityTermSign::Inertia,
            scheme: IntegrationScheme::SecondOrder,
            goal_factor: GoalFactor {
                enabled: true,
                exponent: T::lit(2.0),
                scale: T::lit(0.5),
                saturating: true,
            },
            escape: Escape {
                enabled: true,
                stall_speed: T::lit(0.05),
                stall_steps: 100,
                stall_progress: T::lit(1e-3),
                walk_distance: T::lit(0.6),
                walk_growth: T::lit(1.5),
                walk_steps: 150,
                max_escapes: 12,
                seed: 0x5EED_0E4A_9F00_0001,
                // Off in the base; on in the project default (`eapf`).
                sampling: SampledEscape {
                    enabled: false,
                    ..SampledEscape::project_default()
                },
            },
            self_collision: SelfCollisionField {
                enabled: true,
                influence: T::lit(0.1),
            },
            virtual_mass: T::one(),
            damping_ratio: T::one(),
            dt: T::lit(0.01),
            velocity_limit: SVector::from_fn(|i, _| model.limits()[i].velocity),
            goal_tolerance: T::lit(0.01),
            ee_tolerance: T::lit(0.005),
            settle_speed: T::lit(0.05),
            collision_margin: T::zero(),
            max_steps: 20000,
        }
    }

    /// The project's default E-APF: the paper's k_a 5, ρ_o 0.4 m, γ 0.8 with
    /// the rebalanced k_r ([`crate::field::PROJECT_K_R`]), the goal-distance
    /// factor and the escape on, sampled ([`SampledEscape`]; the other presets
    /// keep the random walk when their escape is switched on).
    pub fn eapf(model: &ArmModel<T, N>) -> Self {
        let mut c = Self::base(model, FieldParams::eapf()).with_paper_velocity_sign();
        c.escape.sampling.enabled = true;
        c
    }

    /// The paper's printed sign for the velocity terms with the virtual mass
    /// `m_v = 1 + γ k_a` (5 for the paper's γ k_a = 4), so the free-space
    /// inertia `m_v − γ k_a` is 1, as the classic APF's: APF and E-APF then move
    /// at the same pace and differ only by the velocity terms.
    pub fn with_paper_velocity_sign(mut self) -> Self {
        self.velocity_sign = VelocityTermSign::PaperLiteral;
        self.virtual_mass = T::one() + self.field.attractive_inertia();
        self
    }

    /// The consistent (inertia-adding) sign for the velocity terms with `m_v = 1`.
    pub fn with_inertia_velocity_sign(mut self) -> Self {
        self.velocity_sign = VelocityTermSign::Inertia;
        self.virtual_mass = T::one();
        self
    }

    /// Classic APF (γ = 0) with the project's gains, no goal factor, no escape.
    pub fn apf(model: &ArmModel<T, N>) -> Self {
        let mut c = Self::base(model, FieldParams::apf());
        c.goal_factor.enabled = false;
        c.escape.enabled = false;
        c
    }

    /// [`PlannerConfig::eapf`] with the paper's printed Table I gains exactly
    /// (k_a 5, k_r 10, ρ_o 0.4 m, γ 0.8).
    pub fn paper_eapf(model: &ArmModel<T, N>) -> Self {
        Self::base(model, FieldParams::paper_eapf()).with_paper_velocity_sign()
    }

    /// Classic APF with the paper's printed Table I gains, no goal factor, no escape.
    pub fn paper_apf(model: &ArmModel<T, N>) -> Self {
        let mut c = Self::base(model, FieldParams::paper_apf());
        c.goal_factor.enabled = false;
        c.escape.enabled = false;
        c
    }

    /// First-order classic APF (γ = 0): a normalised joint step of
    /// [`first_order::FIRST_ORDER_STEP`] rad per tick along the force
    /// ([`FirstOrder::normalised_step`]), joint attraction, the goal factor
    /// on, no escape, k_r = [`first_order::FIRST_ORDER_K_R`].
    pub fn first_order_step_apf(model: &ArmModel<T, N>) -> Self {
        let mut c = Self::base(model, FieldParams::apf());
        c.field.k_r = T::lit(first_order::FIRST_ORDER_K_R);
        c.scheme = IntegrationScheme::FirstOrder(FirstOrder::normalised_step());
        c.escape.enabled = false;
        c
    }

    /// [`PlannerConfig::first_order_step_apf`] with γ = 0.8 (paper Table I)
    /// and the attractive velocity term differenced per tick with the
    /// consistent sign, the repulsive velocity term off: a heavy-ball
    /// momentum on the step direction. The reading that reproduces the
    /// paper's claims best (`docs/e-apf.md` §4).
    pub fn first_order_step_eapf(model: &ArmModel<T, N>) -> Self {
        let mut c = Self::first_order_step_apf(model);
        c.field.gamma = T::lit(0.8); // paper Table I, velocity scaling factor
        c.velocity_sign = VelocityTermSign::Inertia;
        c
    }

    /// First-order classic APF as a velocity command `q̇ = τ / m_v` (m_v = 1),
    /// joint attraction, the project's gains, goal factor and escape on.
    pub fn first_order_velocity_apf(model: &ArmModel<T, N>) -> Self {
        let mut c = Self::base(model, FieldParams::apf());
        c.scheme = IntegrationScheme::FirstOrder(FirstOrder::velocity_command());
        c
    }

    /// [`PlannerConfig::first_order_velocity_apf`] with γ = 0.8 and both
    /// velocity terms per tick, consistent sign.
    pub fn first_order_velocity_eapf(model: &ArmModel<T, N>) -> Self {
        let mut c = Self::base(model, FieldParams::eapf());
        c.scheme = IntegrationScheme::FirstOrder(FirstOrder::velocity_command());
        c
    }

    /// Checks every parameter.
    pub fn validate(&self) -> Result<(), Error> {
        self.field.validate()?;
        if let IntegrationScheme::FirstOrder(fo) = &self.scheme {
            fo.validate()?;
        }
        let s = [
            self.virtual_mass,
            self.damping_ratio,
            self.dt,
            self.goal_tolerance,
            self.ee_tolerance,
            self.settle_speed,
            self.collision_margin,
            self.goal_factor.exponent,
            self.goal_factor.scale,
            self.escape.stall_speed,
            self.escape.stall_progress,
            self.escape.walk_distance,
            self.escape.walk_growth,
            self.self_collision.influence,
        ];
        if !s.iter().all(|x| x.finite()) || !self.velocity_limit.iter().all(|x| x.finite()) {
            return Err(Error::NonFinite("planner configuration"));
        }
        if self.virtual_mass <= T::zero() || self.dt <= T::zero() || self.damping_ratio < T::zero()
        {
            return Err(Error::OutOfRange(
                "virtual_mass > 0, dt > 0, damping_ratio >= 0",
            ));
        }
        if self.collision_margin < T::zero() {
            return Err(Error::OutOfRange("collision_margin must be >= 0"));
        }
        if self.self_collision.enabled && self.self_collision.influence <= self.field.min_distance {
            return Err(Error::OutOfRange(
                "self-collision influence must exceed the field's min_distance",
            ));
        }
        if self.velocity_limit.iter().any(|v| *v <= T::zero()) {
            return Err(Error::OutOfRange("planner velocity limits must be > 0"));
        }
        if self.goal_tolerance <= T::zero()
            || self.ee_tolerance <= T::zero()
            || self.settle_speed <= T::zero()
        {
            return Err(Error::OutOfRange("goal tolerances must be > 0"));
        }
        if self.goal_factor.enabled
            && (self.goal_factor.exponent <= T::zero() || self.goal_factor.scale <= T::zero())
        {
            return Err(Error::OutOfRange(
                "goal factor exponent and scale must be > 0",
            ));
        }
        if self.escape.enabled
            && (self.escape.stall_speed <= T::zero()
                || self.escape.stall_progress <= T::zero()
                || self.escape.walk_distance <= T::zero()
                || self.escape.walk_growth < T::one()
                || self.escape.stall_steps == 0
                || self.escape.walk_steps == 0)
        {
            return Err(Error::OutOfRange("escape parameters must be > 0"));
        }
        if self.escape.enabled {
            self.escape.sampling.validate()?;
        }
        if self.velocity_sign == VelocityTermSign::PaperLiteral
            && self.virtual_mass <= self.field.attractive_inertia() * T::lit(1.1)
        {
            return Err(Error::OutOfRange(
                "paper-literal velocity sign needs virtual_mass > 1.1 gamma k_a",
            ));
        }
        Ok(())
    }

    fn base_inertia(&self) -> T {
        match self.velocity_sign {
            VelocityTermSign::Inertia => self.virtual_mass + self.field.attractive_inertia(),
            VelocityTermSign::PaperLiteral => self.virtual_mass - self.field.attractive_inertia(),
        }
    }
}

/// What one planner step found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepStatus {
    /// Moving towards the goal.
    Moving,
    /// Following a random-walk sub-goal to leave a local minimum.
    Escaping,
    /// Within the goal tolerance and settled: the planner holds the goal.
    Reached,
    /// Stalled in a local minimum and no escape left (or escape disabled).
    Stalled,
    /// Blocked at the collision margin: the step was cut short where a pair
    /// (capsule–obstacle or a self-collision pair) reached the margin, so the
    /// arm is never inside it; or the step started inside the margin (an
    /// obstacle moved in) and could only move away. [`PlannerOutput::contact`]
    /// names the pair.
    Collision,
}

/// The output of one planner step: the next virtual state, to be tracked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannerOutput<T: Real, const N: usize> {
    /// Next joint positions, rad.
    pub q: SVector<T, N>,
    /// Next joint velocities, rad/s.
    pub qd: SVector<T, N>,
    /// Joint accelerations of this step, rad/s².
    pub qdd: SVector<T, N>,
    /// Status.
    pub status: StepStatus,
    /// Minimum whole-arm clearance at the state the step started from, m
    /// (`+inf` without obstacles).
    pub min_clearance: T,
    /// Index of the closest obstacle (`usize::MAX` without obstacles).
    pub closest_obstacle: usize,
    /// Minimum clearance over the self-collision pairs at the state the step
    /// started from, m (`+inf` without pairs).
    pub min_self_clearance: T,
    /// Fraction of the integrated step actually taken (1 unless the guard
    /// cut it short).
    pub step_fraction: T,
    /// With [`StepStatus::Collision`]: the pair at the margin and its
    /// clearance at the returned `q`.
    pub contact: Option<NearestContact<T>>,
    /// Joint-space distance to the goal `‖q − q_g‖` (rad) or Cartesian distance (m).
    pub goal_distance: T,
}

/// The field at one configuration: what every integration scheme of the
/// virtual dynamics uses (see [`Planner::evaluate_field`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldEvaluation<T: Real, const N: usize> {
    /// Generalized force of the attraction and all repulsions (obstacles,
    /// self-collision pairs, the goal factor's gradient), N·m; no damping.
    pub tau: SVector<T, N>,
    /// Base inertia of the virtual dynamics (`m_b 1`, or `m_v 1` for a
    /// Cartesian goal), kg·m².
    pub base_inertia: SMatrix<T, N, N>,
    /// Σ c J ûûᵀ Jᵀ of the E-APF velocity terms (attractive for a Cartesian
    /// goal, repulsive for obstacles and self pairs), to be added or
    /// subtracted by the sign convention, kg·m².
    pub velocity_inertia: SMatrix<T, N, N>,
    /// The attractive velocity term's coefficient of a joint attraction,
    /// `γ k_a` (its matrix is this times 1), kg·m²; 0 for a Cartesian one.
    pub attractive_velocity_scalar: T,
    /// The attractive velocity term's matrix of a Cartesian attraction,
    /// `γ k_a J_vᵀ J_v` (zero for a joint attraction), kg·m².
    pub attractive_velocity_inertia: SMatrix<T, N, N>,
    /// The repulsive velocity terms alone, `Σ c_o J_pᵀ û ûᵀ J_p` over obstacle
    /// and self pairs, kg·m².
    pub repulsive_velocity_inertia: SMatrix<T, N, N>,
    /// Minimum capsule–obstacle clearance (exact below ρ_o, a lower bound
    /// beyond), m.
    pub min_clearance: T,
    /// Index of the obstacle of `min_clearance` (`usize::MAX` if none).
    pub closest_obstacle: usize,
    /// Minimum self-collision pair clearance (exact), m.
    pub min_self_clearance: T,
    /// The nearest pair (capsule–obstacle or self).
    pub nearest: NearestContact<T>,
    /// Goal distance ρ_g (rad, or m for a Cartesian goal).
    pub goal_distance: T,
}

/// A small deterministic generator (xorshift64*), for the escape directions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [−1, 1).
    fn symmetric<T: Real>(&mut self) -> T {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        T::lit(2.0 * u - 1.0)
    }
}

/// Everything that changes while a [`Planner`] runs, as plain values: save it
/// with [`Planner::snapshot`] and continue bit-identically from it with
/// [`Planner::restore`] (FMU state, rollback, checkpoints).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannerSnapshot<T: Real, const N: usize> {
    /// Virtual joint positions, rad.
    pub q: SVector<T, N>,
    /// Virtual joint velocities, rad/s.
    pub qd: SVector<T, N>,
    /// Virtual time, s.
    pub time: T,
    /// Steps taken.
    pub steps: u32,
    /// Steps without progress (stall test).
    pub stall_count: u32,
    /// Best goal distance since the last escape (`+inf` after one).
    pub best_goal_distance: T,
    /// Escapes started.
    pub escapes: u32,
    /// Steps left on the current random walk (0: not walking).
    pub walk_left: u32,
    /// The current random-walk sub-goal, rad.
    pub sub_goal: SVector<T, N>,
    /// State of the escape-direction generator (never 0).
    pub rng_state: u64,
    /// The goal was reached (the planner holds it).
    pub reached: bool,
}

/// The streaming planner: configuration, goal and virtual state. Create it with
/// [`Planner::new`], then call [`Planner::step`] once per tick.
#[derive(Debug, Clone)]
pub struct Planner<T: Real, const N: usize> {
    config: PlannerConfig<T, N>,
    goal: Goal<T, N>,
    /// What the field attracts: the goal, or the end-effector position of a
    /// joint goal under a first-order end-effector attraction.
    field_goal: Goal<T, N>,
    q: SVector<T, N>,
    qd: SVector<T, N>,
    time: T,
    steps: u32,
    stall_count: u32,
    best_goal_distance: T,
    escapes: u32,
    walk_left: u32,
    sub_goal: SVector<T, N>,
    rng: Rng,
    reached: bool,
    data: ArmData<T, N>,
}

impl<T: Real, const N: usize> Planner<T, N> {
    /// A planner starting at rest at `q0` (rad).
    ///
    /// # Errors
    /// Invalid configuration, non-finite goal or start, a joint goal outside
    /// the position limits.
    pub fn new(
        model: &ArmModel<T, N>,
        config: PlannerConfig<T, N>,
        goal: Goal<T, N>,
        q0: SVector<T, N>,
    ) -> Result<Self, Error> {
        config.validate()?;
        model.check_state(&q0, "planner start q0")?;
        match &goal {
            Goal::Joint(g) => {
                model.check_state(g, "joint goal")?;
                if !model.within_position_limits(g) {
                    return Err(Error::OutOfRange("joint goal outside the position limits"));
                }
            }
            Goal::Cartesian(x) => {
                if !x.iter().all(|v| v.finite()) {
                    return Err(Error::NonFinite("Cartesian goal"));
                }
            }
        }
        let mut data = ArmData::new();
        let field_goal = match (&config.scheme, &goal) {
            (IntegrationScheme::FirstOrder(fo), Goal::Joint(g))
                if fo.attraction == AttractionPoint::EndEffector =>
            {
                let (x, _) = ee_position_jacobian(model, &mut data, g)?;
                Goal::Cartesian(x)
            }
            _ => goal,
        };
        Ok(Self {
            config,
            goal,
            field_goal,
            q: q0,
            qd: SVector::zeros(),
            time: T::zero(),
            steps: 0,
            stall_count: 0,
            best_goal_distance: T::lit(f64::INFINITY),
            escapes: 0,
            walk_left: 0,
            sub_goal: q0,
            rng: Rng(config.escape.seed | 1),
            reached: false,
            data,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &PlannerConfig<T, N> {
        &self.config
    }
    /// The goal.
    pub fn goal(&self) -> &Goal<T, N> {
        &self.goal
    }
    /// What the field attracts and the goal test measures: the goal, or
    /// `Goal::Cartesian(FK(q_g))` for a joint goal under a first-order
    /// end-effector attraction ([`AttractionPoint::EndEffector`]).
    pub fn field_goal(&self) -> &Goal<T, N> {
        &self.field_goal
    }
    /// Current virtual joint positions, rad.
    pub fn q(&self) -> &SVector<T, N> {
        &self.q
    }
    /// Current virtual joint velocities, rad/s.
    pub fn qd(&self) -> &SVector<T, N> {
        &self.qd
    }
    /// Virtual time, s.
    pub fn time(&self) -> T {
        self.time
    }
    /// Steps taken.
    pub fn steps(&self) -> u32 {
        self.steps
    }
    /// Escapes started so far.
    pub fn escapes(&self) -> u32 {
        self.escapes
    }

    /// The planner's changing state as plain values.
    pub fn snapshot(&self) -> PlannerSnapshot<T, N> {
        PlannerSnapshot {
            q: self.q,
            qd: self.qd,
            time: self.time,
            steps: self.steps,
            stall_count: self.stall_count,
            best_goal_distance: self.best_goal_distance,
            escapes: self.escapes,
            walk_left: self.walk_left,
            sub_goal: self.sub_goal,
            rng_state: self.rng.0,
            reached: self.reached,
        }
    }

    /// Continues from `snapshot` (taken from a planner with the same
    /// configuration and goal): the following steps are bit-identical to the
    /// original's.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf state, [`Error::OutOfRange`] for a zero
    /// generator state; the planner is unchanged then.
    pub fn restore(&mut self, snapshot: &PlannerSnapshot<T, N>) -> Result<(), Error> {
        let finite = snapshot
            .q
            .iter()
            .chain(snapshot.qd.iter())
            .chain(snapshot.sub_goal.iter())
            .all(|x| x.finite())
            && snapshot.time.finite();
        // best_goal_distance may be +inf (right after an escape), never NaN.
        if !finite
            || snapshot
                .best_goal_distance
                .partial_cmp(&snapshot.best_goal_distance)
                .is_none()
        {
            return Err(Error::NonFinite("planner snapshot"));
        }
        if snapshot.rng_state == 0 {
            return Err(Error::OutOfRange("planner snapshot generator state"));
        }
        self.q = snapshot.q;
        self.qd = snapshot.qd;
        self.time = snapshot.time;
        self.steps = snapshot.steps;
        self.stall_count = snapshot.stall_count;
        self.best_goal_distance = snapshot.best_goal_distance;
        self.escapes = snapshot.escapes;
        self.walk_left = snapshot.walk_left;
        self.sub_goal = snapshot.sub_goal;
        self.rng = Rng(snapshot.rng_state);
        self.reached = snapshot.reached;
        self.data.invalidate();
        Ok(())
    }

    /// Replaces the virtual state by a measured one (reactive use: plan from
    /// where the arm really is). Clears the stall counter.
    pub fn sync(&mut self, q: SVector<T, N>, qd: SVector<T, N>) -> Result<(), Error> {
        if !(q.iter().all(|x| x.finite()) && qd.iter().all(|x| x.finite())) {
            return Err(Error::NonFinite("measured state"));
        }
        self.q = q;
        self.qd = qd;
        self.stall_count = 0;
        self.best_goal_distance = T::lit(f64::INFINITY);
        Ok(())
    }

    /// ρ_g and ∇_q ρ_g, with the end-effector position and position Jacobian
    /// for a Cartesian goal (from the kinematics cached in the workspace).
    #[allow(clippy::type_complexity)]
    fn goal_distance(
        &mut self,
        model: &ArmModel<T, N>,
        q: &SVector<T, N>,
    ) -> Result<(T, SVector<T, N>, Option<(Vector3<T>, SMatrix<T, 3, N>)>), Error> {
        let unit = |e: T, v: SVector<T, N>| {
            if e > T::lit(1e-12) {
                v / e
            } else {
                SVector::zeros()
            }
        };
        match self.field_goal {
            Goal::Joint(g) => {
                let e = q - g;
                let n = e.norm();
                Ok((n, unit(n, e), None))
            }
            Goal::Cartesian(x) => {
                let (p, jv) = ee_position_jacobian(model, &mut self.data, q)?;
                let e = p - x;
                let n = e.norm();
                Ok((n, unit(n, jv.transpose() * e), Some((p, jv))))
            }
        }
    }

    /// Refuses a start or goal closer than the collision margin to an
    /// obstacle, the table or the arm itself: the start `q` and a joint goal
    /// are checked with every capsule–obstacle pair (exemptions apply) and
    /// every self-collision pair; a Cartesian goal point against every
    /// obstacle. Obstacles are taken where they are now. [`Planner::step`]
    /// calls it before the first step.
    ///
    /// # Errors
    /// [`Error::StartInCollision`] / [`Error::GoalInCollision`] naming the
    /// pair; the geometry errors of the pair queries.
    pub fn check_endpoints<const C: usize>(
        &mut self,
        model: &ArmModel<T, N>,
        arm: &ArmCapsules<T, C>,
        obstacles: &[Obstacle<T>],
    ) -> Result<(), Error> {
        let margin = self.config.collision_margin;
        let mut cdata = CollisionData::<T, C>::new();
        let q = self.q;
        cdata.update(arm, model, &mut self.data, &q)?;
        let start = nearest_contact(arm, &cdata, obstacles)?;
        if let (true, Some(c)) = (start.clearance < margin, start.contact) {
            return Err(Error::StartInCollision(c));
        }
        match self.goal {
            Goal::Joint(g) => {
                cdata.update(arm, model, &mut self.data, &g)?;
                let goal = nearest_contact(arm, &cdata, obstacles)?;
                if let (true, Some(c)) = (goal.clearance < margin, goal.contact) {
                    return Err(Error::GoalInCollision(c));
                }
            }
            Goal::Cartesian(x) => {
                for (oi, o) in obstacles.iter().enumerate() {
                    if o.point_query(&x)?.distance < margin {
                        return Err(Error::GoalInCollision(Contact::Point { obstacle: oi }));
                    }
                }
            }
        }
        Ok(())
    }

    /// The field at `(q, q̇)`: attraction (to the goal, or to the escape
    /// sub-goal while walking), the repulsion of every capsule–obstacle pair
    /// inside ρ_o and of every self-collision pair inside ρ_s (FIRAS, the
    /// goal factor and its gradient), and the E-APF velocity-term inertia.
    /// The shared evaluation every integration scheme uses; the arm's capsules
    /// are placed in `cdata` for `q` on return.
    ///
    /// # Errors
    /// Geometry or kinematics failures.
    pub fn evaluate_field<const C: usize>(
        &mut self,
        model: &ArmModel<T, N>,
        arm: &ArmCapsules<T, C>,
        cdata: &mut CollisionData<T, C>,
        obstacles: &[Obstacle<T>],
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
    ) -> Result<FieldEvaluation<T, N>, Error> {
        let cfg = self.config;
        let f = &cfg.field;
        let q = *q;
        let qd = *qd;
        ensure_kinematics(model, &mut self.data, &q)?;

        // Goal distance and the Ge & Cui factor.
        let (rho_g, grad_rho_g, ee) = self.goal_distance(model, &q)?;
        let (factor, dfactor) = if cfg.goal_factor.enabled {
            let n = cfg.goal_factor.exponent;
            let rn = rho_g.powf(n);
            let sn = cfg.goal_factor.scale.powf(n);
            if !cfg.goal_factor.saturating {
                let fac = rn / sn;
                let dfac = if rho_g > T::lit(1e-12) {
                    n * rn / rho_g / sn
                } else {
                    T::zero()
                };
                (fac, dfac)
            } else {
                let fac = rn / (rn + sn);
                let dfac = if rho_g > T::lit(1e-12) {
                    n * rn / rho_g * sn / ((rn + sn) * (rn + sn))
                } else {
                    T::zero()
                };
                (fac, dfac)
            }
        } else {
            (T::one(), T::zero())
        };

        // Attraction (to the goal, or to the escape sub-goal while walking).
        let mut inertia = SMatrix::<T, N, N>::identity() * cfg.base_inertia();
        // Σ c J ûûᵀ Jᵀ of the velocity terms (added or subtracted by the sign).
        let mut velocity_inertia = SMatrix::<T, N, N>::zeros();
        let mut tau = SVector::<T, N>::zeros();
        let walking = self.walk_left > 0;
        let mut attractive_scalar = f.attractive_inertia();
        let mut attractive_matrix = SMatrix::<T, N, N>::zeros();
        match (&self.field_goal, walking) {
            (_, true) => tau -= (q - self.sub_goal) * f.k_a,
            (Goal::Joint(g), false) => tau -= (q - g) * f.k_a,
            (Goal::Cartesian(x), false) => {
                let (p, jv) = ee.ok_or(Error::InvalidState("Cartesian goal without kinematics"))?;
                tau -= jv.transpose() * ((p - x) * f.k_a);
                // Cartesian attraction: c_a acts on the end-effector motion,
                // J_vᵀ c_a J_v, instead of on the joints; it joins the
                // velocity-term inertia (added, or subtracted with the safeguard).
                inertia = SMatrix::<T, N, N>::identity() * cfg.virtual_mass;
                attractive_matrix = jv.transpose() * jv * f.attractive_inertia();
                velocity_inertia += attractive_matrix;
                attractive_scalar = T::zero();
            }
        }

        // One repulsive pair: FIRAS force `mag` along `normal` at the point(s)
        // mapped by `j` (the relative Jacobian for a self pair), the goal
        // factor's gradient and the E-APF inertia along the relative velocity.
        let mut repulsive_inertia = SMatrix::<T, N, N>::zeros();
        let repel = |tau: &mut SVector<T, N>,
                     vi: &mut SMatrix<T, N, N>,
                     vr: &mut SMatrix<T, N, N>,
                     fp: &FieldParams<T>,
                     j: &SMatrix<T, 3, N>,
                     normal: &Vector3<T>,
                     clearance: T,
                     v_other: &Vector3<T>| {
            let mag = fp.repulsive_force(clearance) * factor;
            *tau += j.transpose() * (normal * mag);
            if cfg.goal_factor.enabled {
                // −∇(U_r f(ρ_g)) also pulls towards the goal: −U_r f'(ρ_g) ∇ρ_g.
                *tau -= grad_rho_g * (fp.repulsive_potential(clearance) * dfactor);
            }
            if fp.gamma > T::zero() {
                let v_rel = j * qd - v_other;
                let v = v_rel.norm();
                let u = if v > T::lit(1e-9) { v_rel / v } else { *normal };
                let c = fp.repulsive_inertia(clearance, v);
                if c > T::zero() {
                    let ju = j.transpose() * u;
                    let m = ju * ju.transpose() * c;
                    *vi += m;
                    *vr += m;
                }
            }
        };

        // Repulsion and the velocity-term inertia at every capsule/obstacle pair.
        let mut min_clearance = T::lit(f64::INFINITY);
        let mut closest = usize::MAX;
        let mut nearest = NearestContact {
            clearance: T::lit(f64::INFINITY),
            contact: None,
        };
        let world = cdata.update(arm, model, &mut self.data, &q)?;
        for (k, w) in world.iter().enumerate() {
            for (oi, o) in obstacles.iter().enumerate() {
                if o.exempts(k) {
                    continue;
                }
                // Cheap lower bound first: distance from the segment to the
                // obstacle's bounding ball (−∞ for a half-space). Pairs
                // certainly beyond ρ_o exert nothing; their clearance is then
                // reported as that bound.
                let bound = point_segment_distance(&o.shape().centre(), &w.a, &w.b)
                    - o.bounding_radius()
                    - w.radius;
                let (clearance, sq) = if bound >= f.rho_o {
                    (bound, None)
                } else {
                    let sq = o.segment_query(&w.a, &w.b)?;
                    (sq.distance - w.radius, Some(sq))
                };
                if clearance < min_clearance {
                    min_clearance = clearance;
                    closest = oi;
                }
                if clearance < nearest.clearance {
                    nearest = NearestContact {
                        clearance,
                        contact: Some(Contact::Obstacle {
                            capsule: k,
                            obstacle: oi,
                        }),
                    };
                }
                let Some(sq) = sq else { continue };
                if !crate::field::below(clearance, f.rho_o) {
                    continue;
                }
                let Some(link) = w.attachment.link() else {
                    continue; // the fixed base cannot move: no joint torque
                };
                let j = point_jacobian_world(model, &mut self.data, &q, link, &sq.on_segment)?;
                repel(
                    &mut tau,
                    &mut velocity_inertia,
                    &mut repulsive_inertia,
                    f,
                    &j,
                    &sq.normal,
                    clearance,
                    o.velocity(),
                );
            }
        }

        // Self-collision pairs: the same field between the two closest axis
        // points, on both links (relative Jacobian J_first − J_second).
        let mut min_self = T::lit(f64::INFINITY);
        let fs = FieldParams {
            rho_o: cfg.self_collision.influence,
            ..*f
        };
        for p in arm.self_pairs().pairs() {
            let (Some(a), Some(b)) = (world.get(p.first), world.get(p.second)) else {
                return Err(Error::OutOfRange("self-collision pair capsule index"));
            };
            let c = capsule_pair_clearance((p.first, a), (p.second, b))?;
            min_self = min_self.min(c.clearance);
            if c.clearance < nearest.clearance {
                nearest = NearestContact {
                    clearance: c.clearance,
                    contact: Some(Contact::SelfPair {
                        first: p.first,
                        second: p.second,
                    }),
                };
            }
            if !cfg.self_collision.enabled || !crate::field::below(c.clearance, fs.rho_o) {
                continue;
            }
            let mut j = SMatrix::<T, 3, N>::zeros();
            if let Some(l) = c.first_attachment.link() {
                j += point_jacobian_world(model, &mut self.data, &q, l, &c.on_first_axis)?;
            }
            if let Some(l) = c.second_attachment.link() {
                j -= point_jacobian_world(model, &mut self.data, &q, l, &c.on_second_axis)?;
            }
            repel(
                &mut tau,
                &mut velocity_inertia,
                &mut repulsive_inertia,
                &fs,
                &j,
                &c.normal,
                c.clearance,
                &Vector3::zeros(),
            );
        }
        Ok(FieldEvaluation {
            tau,
            base_inertia: inertia,
            velocity_inertia,
            attractive_velocity_scalar: attractive_scalar,
            attractive_velocity_inertia: attractive_matrix,
            repulsive_velocity_inertia: repulsive_inertia,
            min_clearance,
            closest_obstacle: closest,
            min_self_clearance: min_self,
            nearest,
            goal_distance: rho_g,
        })
    }

    /// Advances the virtual dynamics by one step of `config.dt` against the
    /// obstacles `obstacles` (at their current positions, with their
    /// velocities) and returns the next reference state.
    ///
    /// Before the first step the start and the goal are checked
    /// ([`Planner::check_endpoints`]). Every step is guarded: the integrated
    /// motion is certified by conservative advancement
    /// ([`crate::motion_guard`]) against every obstacle, the table and the
    /// self-collision pairs, and cut short where a pair would come closer
    /// than `collision_margin` (then [`StepStatus::Collision`], velocity
    /// zero). The guard costs nothing while every pair is farther than the
    /// step could move it.
    ///
    /// # Errors
    /// [`Error::StartInCollision`] / [`Error::GoalInCollision`] on the first
    /// step; more obstacles than [`MAX_OBSTACLES`]; a numerical failure (the
    /// state is then unchanged).
    pub fn step<const C: usize>(
        &mut self,
        model: &ArmModel<T, N>,
        arm: &ArmCapsules<T, C>,
        obstacles: &[Obstacle<T>],
    ) -> Result<PlannerOutput<T, N>, Error> {
        if obstacles.len() > MAX_OBSTACLES {
            return Err(Error::CapacityExceeded("planner obstacles"));
        }
        if self.steps == 0 {
            self.check_endpoints(model, arm, obstacles)?;
        }
        let cfg = self.config;
        let f = &cfg.field;
        let q = self.q;
        let qd = self.qd;
        let mut cdata = CollisionData::<T, C>::new();
        let e = self.evaluate_field(model, arm, &mut cdata, obstacles, &q, &qd)?;
        let rho_g = e.goal_distance;
        let walking = self.walk_left > 0;
        let margin = cfg.collision_margin;
        let inside = e.nearest.clearance < margin;
        let output = |q, qd, qdd, status, fraction, contact| PlannerOutput {
            q,
            qd,
            qdd,
            status,
            min_clearance: e.min_clearance,
            closest_obstacle: e.closest_obstacle,
            min_self_clearance: e.min_self_clearance,
            step_fraction: fraction,
            contact,
            goal_distance: rho_g,
        };

        // Reached?
        let at_goal = match &self.field_goal {
            Goal::Joint(g) => (q - g).amax() <= cfg.goal_tolerance,
            Goal::Cartesian(_) => rho_g <= cfg.ee_tolerance,
        };
        // A first-order command stops at once: no settling asked.
        let settled =
            matches!(cfg.scheme, IntegrationScheme::FirstOrder(_)) || qd.amax() <= cfg.settle_speed;
        if self.reached || (at_goal && settled && !walking) {
            self.reached = true;
            self.qd = SVector::zeros();
            self.steps += 1;
            self.time += cfg.dt;
            let (status, contact) = if inside {
                (StepStatus::Collision, Some(e.nearest))
            } else {
                (StepStatus::Reached, None)
            };
            return Ok(output(
                q,
                SVector::zeros(),
                SVector::zeros(),
                status,
                T::zero(),
                contact,
            ));
        }

        // A sampled escape follows its certified segment instead of the field.
        let following = walking && cfg.escape.enabled && cfg.escape.sampling.enabled;
        let (mut q_new, mut qd_new, mut arrived) = if following {
            escape::follow(&cfg, &q, &qd, &self.sub_goal)
        } else {
            let mut qd_new = match &cfg.scheme {
                IntegrationScheme::SecondOrder => {
                    let mut tau = e.tau;
                    let mut inertia = e.base_inertia;
                    let velocity_inertia = e.velocity_inertia;
                    match cfg.velocity_sign {
                        VelocityTermSign::Inertia => inertia += velocity_inertia,
                        VelocityTermSign::PaperLiteral => {
                            // Keep A positive definite: λ_max(S) ≤ trace(S) for S ⪰ 0, so
                            // scaling S to trace ≤ 0.9 m_b leaves A ⪰ 0.1 m_b.
                            let tr = velocity_inertia.trace();
                            let limit = T::lit(0.9) * inertia[(0, 0)];
                            let s = if tr > limit { limit / tr } else { T::one() };
                            inertia -= velocity_inertia * s;
                        }
                    }
                    let damping =
                        T::lit(2.0) * cfg.damping_ratio * (f.k_a * cfg.base_inertia()).sqrt();
                    tau -= qd * damping;
                    let chol = nalgebra::Cholesky::new(inertia)
                        .ok_or(Error::NumericalFailure("planner inertia"))?;
                    let qdd = chol.solve(&tau);
                    if !qdd.iter().all(|x| x.finite()) {
                        return Err(Error::NumericalFailure("planner acceleration"));
                    }
                    // Semi-implicit Euler.
                    qd + qdd * cfg.dt
                }
                IntegrationScheme::FirstOrder(fo) => first_order::commanded_velocity(
                    fo,
                    cfg.velocity_sign,
                    cfg.virtual_mass,
                    cfg.dt,
                    &e,
                    &qd,
                    if walking {
                        (q - self.sub_goal).norm()
                    } else {
                        rho_g
                    },
                )?,
            };
            // The speed limit (uniform scaling keeps the direction).
            let mut scale = T::one();
            for i in 0..N {
                let a = qd_new[i].abs();
                if a > cfg.velocity_limit[i] {
                    scale = scale.min(cfg.velocity_limit[i] / a);
                }
            }
            qd_new *= scale;
            (q + qd_new * cfg.dt, qd_new, false)
        };
        for (i, l) in model.limits().iter().enumerate() {
            if q_new[i] < l.lower {
                q_new[i] = l.lower;
                qd_new[i] = qd_new[i].max(T::zero());
            } else if q_new[i] > l.upper {
                q_new[i] = l.upper;
                qd_new[i] = qd_new[i].min(T::zero());
            }
        }

        // The guard: certify the straight joint-space motion q → q_new
        // against every pair, cut it short at the margin.
        let dq = q_new - q;
        let bounds = SweepBounds::new(model, arm)?;
        let reach = bounds.max_motion(&dq);
        let mut fraction = T::one();
        let mut blocked = inside;
        let mut contact = if inside { Some(e.nearest) } else { None };
        if e.min_clearance - margin < reach || e.min_self_clearance - margin < reach + reach {
            let a = advance(
                &bounds,
                arm,
                model,
                &mut self.data,
                &mut cdata,
                obstacles,
                &q,
                &dq,
                margin,
            )?;
            fraction = a.fraction;
            if a.fraction < T::one() {
                arrived = false;
                q_new = q + dq * a.fraction;
                qd_new = if a.blocked {
                    SVector::zeros()
                } else {
                    qd_new * a.fraction
                };
            }
            if a.blocked {
                blocked = true;
                contact = Some(a.nearest);
            } else if inside {
                // Inside the margin but allowed to move away.
                contact = Some(a.nearest);
            }
        }
        let qdd_eff = (qd_new - qd) / cfg.dt;

        // Stall detection and escape.
        let mut status = if walking {
            StepStatus::Escaping
        } else {
            StepStatus::Moving
        };
        if walking {
            self.walk_left -= 1;
            self.best_goal_distance = T::lit(f64::INFINITY);
            self.stall_count = 0;
            if following && arrived && !blocked {
                // At the sub-goal: the goal, or the next sampled sub-goal.
                let at_goal = matches!(self.goal, Goal::Joint(g) if g == self.sub_goal);
                if at_goal || self.walk_left == 0 {
                    self.walk_left = 0;
                } else {
                    match self.sampled_sub_goal(model, arm, obstacles, &q_new, false)? {
                        Some(s) => self.sub_goal = s,
                        None => self.walk_left = 0,
                    }
                }
            }
        } else if rho_g
            < self.best_goal_distance
                - cfg
                    .escape
                    .stall_progress
                    .min(self.best_goal_distance * T::lit(STALL_RELATIVE_PROGRESS))
        {
            self.best_goal_distance = rho_g;
            self.stall_count = 0;
        } else if !at_goal {
            self.stall_count += 1;
            let window = cfg.escape.stall_steps.max(1);
            let stalled = (self.stall_count >= window && qd_new.amax() < cfg.escape.stall_speed)
                || self.stall_count >= window.saturating_mul(10);
            if stalled {
                if cfg.escape.enabled
                    && cfg.escape.sampling.enabled
                    && self.escapes < cfg.escape.max_escapes
                {
                    self.escapes += 1;
                    self.stall_count = 0;
                    status = StepStatus::Escaping;
                    qd_new = SVector::zeros();
                    match self.sampled_sub_goal(model, arm, obstacles, &q_new, true)? {
                        Some(s) => {
                            self.sub_goal = s;
                            self.walk_left = cfg.escape.sampling.walk_budget;
                        }
                        // Nothing certified from here: the field goes on and
                        // the next stall tries again (new samples).
                        None => status = StepStatus::Moving,
                    }
                } else if cfg.escape.enabled && self.escapes < cfg.escape.max_escapes {
                    let mut d = SVector::<T, N>::from_fn(|_, _| self.rng.symmetric::<T>());
                    let n = d.norm();
                    if n > T::lit(1e-9) {
                        d /= n;
                    }
                    let mut len = cfg.escape.walk_distance;
                    for _ in 0..self.escapes {
                        len = (len * cfg.escape.walk_growth).min(T::pi());
                    }
                    let mut sub = q + d * len;
                    for (i, l) in model.limits().iter().enumerate() {
                        sub[i] = sub[i].max(l.lower).min(l.upper);
                    }
                    self.sub_goal = sub;
                    self.walk_left = cfg.escape.walk_steps;
                    self.escapes += 1;
                    self.stall_count = 0;
                    status = StepStatus::Escaping;
                } else {
                    status = StepStatus::Stalled;
                }
            }
        }
        if blocked {
            status = StepStatus::Collision;
        }

        self.q = q_new;
        self.qd = qd_new;
        self.steps += 1;
        self.time += cfg.dt;
        Ok(output(q_new, qd_new, qdd_eff, status, fraction, contact))
    }
}

/// Distance from point `p` to the segment `a`–`b`, m.
fn point_segment_distance<T: Real>(p: &Vector3<T>, a: &Vector3<T>, b: &Vector3<T>) -> T {
    let ab = b - a;
    let len2 = ab.dot(&ab);
    let t = if len2 > T::zero() {
        ((p - a).dot(&ab) / len2).max(T::zero()).min(T::one())
    } else {
        T::zero()
    };
    (a + ab * t - p).norm()
}

fn ee_position_jacobian<T: Real, const N: usize>(
    model: &ArmModel<T, N>,
    data: &mut ArmData<T, N>,
    q: &SVector<T, N>,
) -> Result<(Vector3<T>, SMatrix<T, 3, N>), Error> {
    let j = crate::kinematics::ee_jacobian(model, data, q)?;
    Ok((data.ee_pose().pos, SMatrix::from_fn(|r, c| j[(r, c)])))
}

/// One waypoint of a planned path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint<T: Real, const N: usize> {
    /// Virtual time, s.
    pub t: T,
    /// Joint positions, rad.
    pub q: SVector<T, N>,
}

/// How a plan ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome<T: Real, const N: usize> {
    /// The goal was reached without collision.
    Reached,
    /// Stuck in a local minimum at `q` after the escapes allowed.
    Stalled {
        /// Where, rad.
        q: SVector<T, N>,
        /// Distance to the goal there (rad or m).
        goal_distance: T,
    },
    /// Blocked at the collision margin at `q` (the arm is not inside it: see
    /// [`StepStatus::Collision`]).
    Collision {
        /// Where, rad.
        q: SVector<T, N>,
        /// The clearance of the blocking pair there, m (≥ the margin, within
        /// [`crate::motion_guard::CONTACT_TOLERANCE`], unless an obstacle
        /// moved into the margin).
        clearance: T,
        /// The blocking pair.
        contact: Option<Contact>,
    },
    /// The step budget ran out before the goal.
    StepBudgetExhausted,
}

/// A whole planned path: waypoints (at most `CAP`; consecutive ones at most
/// the requested spacing apart, first = start, last = final state), outcome
/// and figures.
#[derive(Debug, Clone)]
pub struct PlannedPath<T: Real, const N: usize, const CAP: usize> {
    /// The waypoints.
    pub waypoints: heapless::Vec<Waypoint<T, N>, CAP>,
    /// How the plan ended.
    pub outcome: Outcome<T, N>,
    /// Planner steps taken.
    pub steps: u32,
    /// Escapes used.
    pub escapes: u32,
    /// Minimum whole-arm clearance seen along the plan, m.
    pub min_clearance: T,
    /// Largest joint speed of the virtual motion, rad/s.
    pub peak_speed: T,
}

/// The figures of a plan whose waypoints went to a caller's sink
/// ([`plan_with`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanSummary<T: Real, const N: usize> {
    /// How the plan ended.
    pub outcome: Outcome<T, N>,
    /// Waypoints handed to the sink.
    pub waypoints: usize,
    /// Planner steps taken.
    pub steps: u32,
    /// Escapes used.
    pub escapes: u32,
    /// Minimum whole-arm clearance seen along the plan, m.
    pub min_clearance: T,
    /// Largest joint speed of the virtual motion, rad/s.
    pub peak_speed: T,
}

/// Keeps planner states as waypoints so that consecutive waypoints are at
/// most `spacing` apart (joint-space norm): a state is kept when the next one
/// would be farther than `spacing` from the last kept waypoint; a single step
/// longer than `spacing` is subdivided along its straight joint-space segment
/// (the segment the step guard certified).
struct Recorder<T: Real, const N: usize> {
    spacing: T,
    kept: Waypoint<T, N>,
    seen: Waypoint<T, N>,
    count: usize,
}

impl<T: Real, const N: usize> Recorder<T, N> {
    fn new(
        start: Waypoint<T, N>,
        spacing: T,
        sink: &mut impl FnMut(&Waypoint<T, N>) -> Result<(), Error>,
    ) -> Result<Self, Error> {
        sink(&start)?;
        Ok(Self {
            spacing,
            kept: start,
            seen: start,
            count: 1,
        })
    }

    fn keep(
        &mut self,
        w: Waypoint<T, N>,
        sink: &mut impl FnMut(&Waypoint<T, N>) -> Result<(), Error>,
    ) -> Result<(), Error> {
        sink(&w)?;
        self.kept = w;
        self.count += 1;
        Ok(())
    }

    /// Most waypoints interpolated between two planner steps (a project
    /// bound on the cost of one step; 2²⁰).
    const MAX_PIECES_PER_STEP: u32 = 1 << 20;

    fn observe(
        &mut self,
        w: Waypoint<T, N>,
        sink: &mut impl FnMut(&Waypoint<T, N>) -> Result<(), Error>,
    ) -> Result<(), Error> {
        if (w.q - self.kept.q).norm() > self.spacing {
            if self.seen.q != self.kept.q {
                self.keep(self.seen, sink)?;
            }
            let from = self.kept;
            let d = (w.q - from.q).norm();
            if d > self.spacing {
                // ceil(d / spacing) pieces, each at most `spacing` long; a
                // spacing so fine that one planner step needs more than
                // Self::MAX_PIECES_PER_STEP of them is refused (bounded cost: found
                // by the abi_calls fuzz target, a 1e-40 spacing counted to
                // 2³² per step).
                let ratio = (d / self.spacing).as_f64();
                if ratio.is_nan() || ratio > f64::from(Self::MAX_PIECES_PER_STEP) {
                    return Err(Error::CapacityExceeded(
                        "waypoint spacing: more than 2^20 waypoints between two planner steps",
                    ));
                }
                let mut pieces = (libm::ceil(ratio) as u32).max(1);
                // Rounding in T: at most a few more.
                while T::lit(f64::from(pieces)) * self.spacing < d
                    && pieces < Self::MAX_PIECES_PER_STEP + 4
                {
                    pieces += 1;
                }
                for i in 1..pieces {
                    let s = T::lit(f64::from(i)) / T::lit(f64::from(pieces));
                    self.keep(
                        Waypoint {
                            t: from.t + (w.t - from.t) * s,
                            q: from.q + (w.q - from.q) * s,
                        },
                        sink,
                    )?;
                }
            }
        }
        self.seen = w;
        Ok(())
    }

    fn finish(
        &mut self,
        sink: &mut impl FnMut(&Waypoint<T, N>) -> Result<(), Error>,
    ) -> Result<(), Error> {
        if self.seen.q != self.kept.q || self.count == 1 {
            self.keep(self.seen, sink)?;
        }
        Ok(())
    }
}

/// Runs the planner from `q0` to an outcome (at most `config.max_steps`
/// steps) and records the path into a `CAP`-waypoint buffer: consecutive
/// waypoints are at most `spacing` rad apart (joint-space norm; see
/// [`plan_with`]), the first is `q0`, the last the final state.
///
/// # Errors
/// [`Error::CapacityExceeded`] when the path needs more than `CAP` waypoints
/// at this spacing (nothing is thinned: plan with a larger `CAP` or spacing);
/// as [`plan_with`] otherwise.
pub fn plan<T: Real, const N: usize, const CAP: usize, const C: usize>(
    model: &ArmModel<T, N>,
    arm: &ArmCapsules<T, C>,
    obstacles: &[Obstacle<T>],
    config: PlannerConfig<T, N>,
    goal: Goal<T, N>,
    q0: SVector<T, N>,
    spacing: T,
) -> Result<PlannedPath<T, N, CAP>, Error> {
    if CAP < 2 {
        return Err(Error::CapacityExceeded("path capacity must be >= 2"));
    }
    let mut waypoints = heapless::Vec::<Waypoint<T, N>, CAP>::new();
    let summary = plan_with(model, arm, obstacles, config, goal, q0, spacing, |w| {
        waypoints
            .push(*w)
            .map_err(|_| Error::CapacityExceeded("path waypoints at the requested spacing"))
    })?;
    Ok(PlannedPath {
        waypoints,
        outcome: summary.outcome,
        steps: summary.steps,
        escapes: summary.escapes,
        min_clearance: summary.min_clearance,
        peak_speed: summary.peak_speed,
    })
}

/// Runs the planner from `q0` to an outcome (at most `config.max_steps`
/// steps), handing each waypoint to `sink` as it is recorded: the first is
/// `q0` (t = 0), the last the final state, and consecutive waypoints are at
/// most `spacing` rad apart (joint-space norm). A planner state is kept when
/// the next one would be farther than `spacing` from the last waypoint; a
/// step longer than `spacing` is subdivided along its straight joint-space
/// segment (times interpolated). A sink that returns an error (for example
/// a full buffer) ends the plan with that error.
///
/// Obstacles with a velocity move along it on the planner's clock: step `k`
/// sees them where they are at `t = k·dt` (the waypoints' `t`), so the path
/// and its timing belong together. A tracker that retimes the path (the
/// trajectory optimiser) must re-check the executed timing against the
/// motion (`eapf-trajopt`'s time-aware `PathChecker`).
///
/// # Errors
/// [`Error::OutOfRange`] for a spacing that is not > 0;
/// [`Error::CapacityExceeded`] when one planner step would need more than 2²⁰
/// interpolated waypoints (a spacing far finer than the step; bounded cost);
/// the errors of [`Planner::new`] and [`Planner::step`]; the sink's.
#[allow(clippy::too_many_arguments)]
pub fn plan_with<T: Real, const N: usize, const C: usize>(
    model: &ArmModel<T, N>,
    arm: &ArmCapsules<T, C>,
    obstacles: &[Obstacle<T>],
    config: PlannerConfig<T, N>,
    goal: Goal<T, N>,
    q0: SVector<T, N>,
    spacing: T,
    mut sink: impl FnMut(&Waypoint<T, N>) -> Result<(), Error>,
) -> Result<PlanSummary<T, N>, Error> {
    if !(spacing.finite() && spacing > T::zero()) {
        return Err(Error::OutOfRange("waypoint spacing must be > 0"));
    }
    if obstacles.len() > MAX_OBSTACLES {
        return Err(Error::CapacityExceeded("planner obstacles"));
    }
    // Moving obstacles move on the planner's clock: step k sees each obstacle
    // where it is at t = k·dt (advanced from t = 0, so no drift accumulates).
    let moving = obstacles.iter().any(|o| *o.velocity() != Vector3::zeros());
    let mut now: heapless::Vec<Obstacle<T>, MAX_OBSTACLES> = heapless::Vec::new();
    let mut planner = Planner::new(model, config, goal, q0)?;
    let mut summary = PlanSummary {
        outcome: Outcome::StepBudgetExhausted,
        waypoints: 0,
        steps: 0,
        escapes: 0,
        min_clearance: T::lit(f64::INFINITY),
        peak_speed: T::zero(),
    };
    let mut rec = Recorder::new(
        Waypoint {
            t: T::zero(),
            q: q0,
        },
        spacing,
        &mut sink,
    )?;
    for _ in 0..config.max_steps {
        let seen = if moving {
            now.clear();
            for o in obstacles {
                // Capacity checked above.
                let _ = now.push(o.advanced(planner.time())?);
            }
            &now[..]
        } else {
            obstacles
        };
        let out = planner.step(model, arm, seen)?;
        summary.min_clearance = summary.min_clearance.min(out.min_clearance);
        summary.peak_speed = summary.peak_speed.max(out.qd.amax());
        let done = match out.status {
            StepStatus::Reached => Some(Outcome::Reached),
            StepStatus::Stalled => Some(Outcome::Stalled {
                q: out.q,
                goal_distance: out.goal_distance,
            }),
            StepStatus::Collision => {
                let c = out.contact.unwrap_or(NearestContact {
                    clearance: out.min_clearance,
                    contact: None,
                });
                Some(Outcome::Collision {
                    q: out.q,
                    clearance: c.clearance,
                    contact: c.contact,
                })
            }
            _ => None,
        };
        rec.observe(
            Waypoint {
                t: planner.time(),
                q: out.q,
            },
            &mut sink,
        )?;
        if let Some(o) = done {
            summary.outcome = o;
            break;
        }
    }
    rec.finish(&mut sink)?;
    summary.waypoints = rec.count;
    summary.steps = planner.steps();
    summary.escapes = planner.escapes();
    Ok(summary)
}
