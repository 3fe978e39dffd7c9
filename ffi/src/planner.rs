//! The whole-arm APF / E-APF planner: configuration, streaming steps and whole paths.
#![allow(unsafe_code)] // `#[no_mangle]` exports; pointer access is in `args` and `handle`

use crate::args::*;
use crate::code::{c_enum, Code};
use crate::handle::*;
use crate::model::{eapf_model_t, EapfModel};
use crate::scene::{eapf_scene_t, EapfScene};
use crate::status::{eapf_status_t, eapf_status_t::*, guard, Res};
use crate::{Prec, EAPF_DOF};
use core::ffi::c_void;
use eapf_core::collision::Contact;
use eapf_core::field::FieldParams;
use eapf_core::planner::{
    plan_with, AttractionPoint, Escape, FirstOrder, FirstOrderCommand, Goal, GoalFactor,
    IntegrationScheme, Outcome, Planner, PlannerConfig, SelfCollisionField, StepStatus,
    VelocityDifference, VelocityTermSign,
};
use eapf_core::Real;
use nalgebra::SVector;

/// Planner configuration presets (`eapf_planner_config_preset`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_planner_preset_t {
    /// The project's default E-APF (paper k_a 5, ρ_o 0.4 m, γ 0.8, rebalanced
    /// k_r, goal-distance factor and escape on; docs/e-apf.md).
    EAPF_PLANNER_PRESET_EAPF = 0,
    /// The project's classic APF (γ = 0, no goal factor, no escape).
    EAPF_PLANNER_PRESET_APF = 1,
    /// E-APF with the paper's printed Table I gains exactly.
    EAPF_PLANNER_PRESET_PAPER_EAPF = 2,
    /// Classic APF with the paper's printed Table I gains.
    EAPF_PLANNER_PRESET_PAPER_APF = 3,
    /// First-order E-APF, normalised joint step with momentum: the reading
    /// that reproduces the paper best (docs/e-apf.md).
    EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_EAPF = 4,
    /// First-order classic APF, normalised joint step (γ = 0).
    EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_APF = 5,
    /// First-order E-APF, velocity command.
    EAPF_PLANNER_PRESET_FIRST_ORDER_VELOCITY_EAPF = 6,
    /// First-order classic APF, velocity command (γ = 0).
    EAPF_PLANNER_PRESET_FIRST_ORDER_VELOCITY_APF = 7,
}
c_enum!(eapf_planner_preset_t {
    EAPF_PLANNER_PRESET_EAPF,
    EAPF_PLANNER_PRESET_APF,
    EAPF_PLANNER_PRESET_PAPER_EAPF,
    EAPF_PLANNER_PRESET_PAPER_APF,
    EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_EAPF,
    EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_APF,
    EAPF_PLANNER_PRESET_FIRST_ORDER_VELOCITY_EAPF,
    EAPF_PLANNER_PRESET_FIRST_ORDER_VELOCITY_APF,
});

/// How the planner turns the field into motion
/// (`eapf_planner_config_t.scheme`; docs/e-apf.md §1).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_integration_scheme_t {
    /// A damped virtual mass accelerated by the field (the default).
    EAPF_INTEGRATION_SCHEME_SECOND_ORDER = 0,
    /// The field commands the joint velocity or a normalised joint step
    /// (the `first_order_*` fields apply).
    EAPF_INTEGRATION_SCHEME_FIRST_ORDER = 1,
}
c_enum!(eapf_integration_scheme_t {
    EAPF_INTEGRATION_SCHEME_SECOND_ORDER,
    EAPF_INTEGRATION_SCHEME_FIRST_ORDER,
});

/// What the first-order scheme commands (`first_order_command`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_first_order_command_t {
    /// Joint velocity = total force / `virtual_mass`, rad/s.
    EAPF_FIRST_ORDER_COMMAND_VELOCITY = 0,
    /// A joint step of `first_order_step` rad per tick along the total force,
    /// shortened within `first_order_braking` of the goal.
    EAPF_FIRST_ORDER_COMMAND_NORMALISED_STEP = 1,
}
c_enum!(eapf_first_order_command_t {
    EAPF_FIRST_ORDER_COMMAND_VELOCITY,
    EAPF_FIRST_ORDER_COMMAND_NORMALISED_STEP,
});

/// Which point the goal attracts under the first-order scheme
/// (`first_order_attraction`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_attraction_point_t {
    /// The joints, `−k_a (q − q_g)`.
    EAPF_ATTRACTION_POINT_JOINT = 0,
    /// The end effector, to the end-effector position of the joint goal
    /// (reached within `ee_tolerance`).
    EAPF_ATTRACTION_POINT_END_EFFECTOR = 1,
}
c_enum!(eapf_attraction_point_t {
    EAPF_ATTRACTION_POINT_JOINT,
    EAPF_ATTRACTION_POINT_END_EFFECTOR,
});

/// How the first-order scheme differences v̇ (`first_order_difference`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_velocity_difference_t {
    /// v̇ = v_k − v_{k−1} (per tick).
    EAPF_VELOCITY_DIFFERENCE_PER_TICK = 0,
    /// v̇ = (v_k − v_{k−1}) / dt (per second).
    EAPF_VELOCITY_DIFFERENCE_PER_SECOND = 1,
}
c_enum!(eapf_velocity_difference_t {
    EAPF_VELOCITY_DIFFERENCE_PER_TICK,
    EAPF_VELOCITY_DIFFERENCE_PER_SECOND,
});

/// Sign of the E-APF velocity term (`eapf_planner_config_t.velocity_sign`;
/// docs/e-apf.md explains the two readings of the paper).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_velocity_sign_t {
    /// Consistent Euler–Lagrange sign (the terms add inertia).
    EAPF_VELOCITY_SIGN_INERTIA = 0,
    /// The paper's printed sign (needs `virtual_mass > 1.1 γ k_a`).
    EAPF_VELOCITY_SIGN_PAPER_LITERAL = 1,
}
c_enum!(eapf_velocity_sign_t {
    EAPF_VELOCITY_SIGN_INERTIA,
    EAPF_VELOCITY_SIGN_PAPER_LITERAL,
});

/// What a planner's goal is.
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_goal_kind_t {
    /// A joint configuration (7 values, rad; the paper's goal).
    EAPF_GOAL_KIND_JOINT = 0,
    /// An end-effector position in the base frame (3 values, m).
    EAPF_GOAL_KIND_CARTESIAN = 1,
}
c_enum!(eapf_goal_kind_t {
    EAPF_GOAL_KIND_JOINT,
    EAPF_GOAL_KIND_CARTESIAN,
});

/// Progress of one streaming planner step (`eapf_planner_output_t.status`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_step_status_t {
    /// Moving towards the goal.
    EAPF_STEP_STATUS_MOVING = 0,
    /// Following a random-walk sub-goal out of a local minimum.
    EAPF_STEP_STATUS_ESCAPING = 1,
    /// Within tolerance and settled; the planner holds the goal.
    EAPF_STEP_STATUS_REACHED = 2,
    /// Stalled in a local minimum, no escape left.
    EAPF_STEP_STATUS_STALLED = 3,
    /// Blocked at the collision margin: the step was cut where a pair
    /// (capsule–obstacle, table, or a self-collision pair) reached it, so the
    /// arm is never inside; or the step started inside the margin (an
    /// obstacle moved in) and could only move away. `contact` names the pair.
    EAPF_STEP_STATUS_COLLISION = 4,
}
c_enum!(eapf_step_status_t {
    EAPF_STEP_STATUS_MOVING,
    EAPF_STEP_STATUS_ESCAPING,
    EAPF_STEP_STATUS_REACHED,
    EAPF_STEP_STATUS_STALLED,
    EAPF_STEP_STATUS_COLLISION,
});

/// How a whole plan ended (`eapf_plan_result_t.outcome`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_plan_outcome_t {
    /// Goal reached without collision.
    EAPF_PLAN_OUTCOME_REACHED = 0,
    /// Stuck in a local minimum (`q`, `goal_distance` say where).
    EAPF_PLAN_OUTCOME_STALLED = 1,
    /// Blocked at the collision margin (`q`, `clearance`, `contact` say
    /// where; the arm is never inside the margin).
    EAPF_PLAN_OUTCOME_COLLISION = 2,
    /// Step budget exhausted before the goal.
    EAPF_PLAN_OUTCOME_BUDGET = 3,
}
c_enum!(eapf_plan_outcome_t {
    EAPF_PLAN_OUTCOME_REACHED,
    EAPF_PLAN_OUTCOME_STALLED,
    EAPF_PLAN_OUTCOME_COLLISION,
    EAPF_PLAN_OUTCOME_BUDGET,
});

/// What an `eapf_contact_t` names.
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_contact_kind_t {
    /// Nothing (no contact).
    EAPF_CONTACT_KIND_NONE = 0,
    /// An arm capsule (`capsule`) and an obstacle (`obstacle`).
    EAPF_CONTACT_KIND_OBSTACLE = 1,
    /// Two arm capsules of a self-collision pair (`capsule` < `other_capsule`).
    EAPF_CONTACT_KIND_SELF = 2,
    /// The Cartesian goal point and an obstacle (`obstacle`).
    EAPF_CONTACT_KIND_POINT = 3,
}
c_enum!(eapf_contact_kind_t {
    EAPF_CONTACT_KIND_NONE,
    EAPF_CONTACT_KIND_OBSTACLE,
    EAPF_CONTACT_KIND_SELF,
    EAPF_CONTACT_KIND_POINT,
});

/// A pair at (or inside) the collision margin: what blocked a planner step.
/// Indices are −1 where the kind has none.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct EapfContact<T> {
    /// What the pair is.
    pub kind: Code<eapf_contact_kind_t>,
    /// The arm capsule (obstacle pair), the lower capsule (self pair).
    pub capsule: i32,
    /// The higher capsule of a self pair.
    pub other_capsule: i32,
    /// The obstacle (obstacle pair, Cartesian goal point).
    pub obstacle: i32,
    /// The pair's clearance, m (`+INFINITY` for no contact).
    pub clearance: T,
}
/// Contact, `double`.
pub type eapf_contact_t = EapfContact<f64>;
/// Contact, `float`.
pub type eapf_contact_f32_t = EapfContact<f32>;

pub(crate) fn contact_of<T: Real>(c: Option<Contact>, clearance: T) -> EapfContact<T> {
    use eapf_contact_kind_t::*;
    let none = EapfContact {
        kind: Code::new(EAPF_CONTACT_KIND_NONE),
        capsule: -1,
        other_capsule: -1,
        obstacle: -1,
        clearance: T::lit(f64::INFINITY),
    };
    match c {
        None => none,
        Some(Contact::Obstacle { capsule, obstacle }) => EapfContact {
            kind: Code::new(EAPF_CONTACT_KIND_OBSTACLE),
            capsule: index32(capsule),
            obstacle: index32(obstacle),
            clearance,
            ..none
        },
        Some(Contact::SelfPair { first, second }) => EapfContact {
            kind: Code::new(EAPF_CONTACT_KIND_SELF),
            capsule: index32(first),
            other_capsule: index32(second),
            clearance,
            ..none
        },
        Some(Contact::Point { obstacle }) => EapfContact {
            kind: Code::new(EAPF_CONTACT_KIND_POINT),
            obstacle: index32(obstacle),
            clearance,
            ..none
        },
        Some(_) => none,
    }
}
/// Largest `max_steps` this ABI accepts (bounds the time of one
/// `eapf_planner_plan_path` call).
pub const EAPF_MAX_PLAN_STEPS: u32 = 1_000_000;

/// Every parameter of the planner, flat (mirrors `eapf_core::planner::
/// PlannerConfig`; get defaults from `eapf_planner_config_preset`, edit,
/// pass on). Flags are `uint8_t`: 0 false, else true.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct EapfPlannerConfig<T> {
    /// Attractive gain k_a (paper Table I: 5), N·m/rad (joint goal) or N/m.
    pub k_a: T,
    /// Repulsive gain k_r, N·m² (paper Table I: 10; project default 0.02).
    pub k_r: T,
    /// Obstacle influence distance ρ_o, m (> 0; paper: 0.4).
    pub rho_o: T,
    /// Velocity scaling factor γ: 0 (classic APF) or in (0, 1) (paper: 0.8).
    pub gamma: T,
    /// Largest velocity influence bound μ_max of μ_o(r) = μ_max (1 − r/ρ_o), m/s.
    pub mu_max: T,
    /// Floor on the relative speed v_o in the velocity term, m/s.
    pub speed_floor: T,
    /// Cap on the velocity-term inertia per pair, kg.
    pub inertia_cap: T,
    /// Fraction of μ_o over which the velocity term fades out at v_o = μ_o, (0, 1].
    pub switch_width: T,
    /// Floor on the obstacle distance in the repulsive force, m.
    pub min_distance: T,
    /// Cap on the repulsive force magnitude per pair, N.
    pub force_cap: T,
    /// Sign of the velocity term.
    pub velocity_sign: Code<eapf_velocity_sign_t>,
    /// Ge & Cui goal-distance factor on/off.
    pub goal_factor_enabled: u8,
    /// Goal factor: smoothed, saturating form (1) or Ge & Cui's plain (ρ_g/ρ_g0)^n (0).
    pub goal_factor_saturating: u8,
    /// Goal factor exponent n (> 0).
    pub goal_factor_exponent: T,
    /// Goal factor distance scale ρ_g0 (rad or m, > 0).
    pub goal_factor_scale: T,
    /// Local-minimum escape on/off.
    pub escape_enabled: u8,
    /// Escape: stalled when ‖q̇‖∞ stays below this (rad/s) without progress.
    pub escape_stall_speed: T,
    /// Escape: window of the stall test, steps (> 0).
    pub escape_stall_steps: u32,
    /// Escape: improvement of the goal distance that counts as progress (rad or m).
    pub escape_stall_progress: T,
    /// Escape: first random-walk offset, rad (joint-space norm).
    pub escape_walk_distance: T,
    /// Escape: growth of the offset per further escape (≥ 1).
    pub escape_walk_growth: T,
    /// Escape: steps spent on each sub-goal (> 0).
    pub escape_walk_steps: u32,
    /// Escape: escapes tried before reporting a local minimum.
    pub escape_max_escapes: u32,
    /// Escape: seed of the deterministic random directions.
    pub escape_seed: u64,
    /// Sampled escape on (the default presets; docs/reach.md): sub-goals from
    /// a bounded bidirectional tree over certified segments. Off: the random
    /// walk (a sub-goal in a random direction, approached through the field).
    pub escape_sampling_enabled: u8,
    /// Sampled escape: clearance every certified segment keeps, m (≥ the
    /// collision margin).
    pub escape_sampling_clearance: T,
    /// Sampled escape: longest tree extension, rad (joint-space norm).
    pub escape_sampling_extension: T,
    /// Sampled escape: samples per search.
    pub escape_sampling_iterations: u32,
    /// Sampled escape: acceleration along a followed segment, rad/s² (largest
    /// joint).
    pub escape_sampling_acceleration: T,
    /// Sampled escape: planner steps one escape may follow sampled sub-goals.
    pub escape_sampling_walk_budget: u32,
    /// Self-collision avoidance (repulsion between the arm's checked capsule
    /// pairs) on/off.
    pub self_collision_enabled: u8,
    /// Self-collision influence distance ρ_s, m (> `min_distance`).
    pub self_collision_influence: T,
    /// Virtual joint-space inertia m_v (> 0).
    pub virtual_mass: T,
    /// Damping ratio ζ of the free-space approach (≥ 0).
    pub damping_ratio: T,
    /// Planner time step, s of virtual time (> 0; default 0.01 s).
    pub dt: T,
    /// Joint speed limits of the planned motion, rad/s (> 0).
    pub velocity_limit: [T; EAPF_DOF],
    /// Joint goal reached when ‖q − q_g‖∞ is below this, rad.
    pub goal_tolerance: T,
    /// Cartesian goal reached when the end effector is this close, m.
    pub ee_tolerance: T,
    /// … and ‖q̇‖∞ below this, rad/s.
    pub settle_speed: T,
    /// A clearance below this (m) is a collision.
    pub collision_margin: T,
    /// Step budget of `eapf_planner_plan_path` (1 … `EAPF_MAX_PLAN_STEPS`).
    pub max_steps: u32,
    /// Second-order (default) or first-order scheme; the `first_order_*`
    /// fields below apply to the first-order one only.
    pub scheme: Code<eapf_integration_scheme_t>,
    /// First order: velocity command or normalised step.
    pub first_order_command: Code<eapf_first_order_command_t>,
    /// First order, normalised step: step length η, rad per tick (> 0).
    pub first_order_step: T,
    /// First order, normalised step: braking distance ρ_b, rad or m (> 0).
    pub first_order_braking: T,
    /// First order: joint or end-effector attraction.
    pub first_order_attraction: Code<eapf_attraction_point_t>,
    /// First order: the attractive velocity term γ k_a v̇_e on/off.
    pub first_order_attractive_term: u8,
    /// First order: the repulsive velocity term on/off.
    pub first_order_repulsive_term: u8,
    /// First order: v̇ per tick or per second.
    pub first_order_difference: Code<eapf_velocity_difference_t>,
}
/// Planner configuration, `double`.
pub type eapf_planner_config_t = EapfPlannerConfig<f64>;
/// Planner configuration, `float`.
pub type eapf_planner_config_f32_t = EapfPlannerConfig<f32>;

/// The result of one streaming planner step: the next reference state.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct EapfPlannerOutput<T> {
    /// Next joint positions, rad.
    pub q: [T; EAPF_DOF],
    /// Next joint velocities, rad/s.
    pub qd: [T; EAPF_DOF],
    /// Joint accelerations of this step, rad/s².
    pub qdd: [T; EAPF_DOF],
    /// Progress.
    pub status: Code<eapf_step_status_t>,
    /// Index of the closest obstacle, −1 without obstacles.
    pub closest_obstacle: i32,
    /// Minimum whole-arm clearance at the step's start state, m (+INFINITY
    /// without obstacles; pairs beyond ρ_o report a lower bound).
    pub min_clearance: T,
    /// Distance to the goal: ‖q − q_g‖ (rad) or end-effector distance (m).
    pub goal_distance: T,
    /// Minimum clearance of the self-collision pairs at the step's start
    /// state, m (+INFINITY without pairs).
    pub min_self_clearance: T,
    /// Fraction of the integrated step taken (1 unless the guard cut it at
    /// the collision margin).
    pub step_fraction: T,
    /// With `EAPF_STEP_STATUS_COLLISION`: the pair at the margin; else kind
    /// `EAPF_CONTACT_KIND_NONE`.
    pub contact: EapfContact<T>,
}
/// Planner step output, `double`.
pub type eapf_planner_output_t = EapfPlannerOutput<f64>;
/// Planner step output, `float`.
pub type eapf_planner_output_f32_t = EapfPlannerOutput<f32>;

/// Summary of a whole plan (`eapf_planner_plan_path`).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct EapfPlanResult<T> {
    /// How the plan ended.
    pub outcome: Code<eapf_plan_outcome_t>,
    /// Planner steps taken.
    pub steps: u32,
    /// Escapes used.
    pub escapes: u32,
    /// Waypoints written.
    pub waypoint_count: u32,
    /// Minimum whole-arm clearance along the plan, m.
    pub min_clearance: T,
    /// Largest joint speed of the virtual motion, rad/s.
    pub peak_speed: T,
    /// Stalled: where; collision: the state before the step; else the last waypoint. rad.
    pub q: [T; EAPF_DOF],
    /// Stalled: the goal distance there (rad or m); else 0.
    pub goal_distance: T,
    /// Collision: the clearance, m; else 0.
    pub clearance: T,
    /// Collision: the obstacle of the blocking pair; else −1 (also for a
    /// self pair: see `contact`).
    pub obstacle: i32,
    /// Collision: the blocking pair (the arm stopped at the collision margin,
    /// never inside); else kind `EAPF_CONTACT_KIND_NONE`.
    pub contact: EapfContact<T>,
}
/// Plan summary, `double`.
pub type eapf_plan_result_t = EapfPlanResult<f64>;
/// Plan summary, `float`.
pub type eapf_plan_result_f32_t = EapfPlanResult<f32>;

/// The streaming planner (opaque): configuration, goal and virtual state.
pub struct EapfPlanner<T> {
    _opaque: [u8; 0],
    _marker: core::marker::PhantomData<(*mut T, core::marker::PhantomPinned)>,
}
impl_handle!(EapfPlanner => PlannerState, 0xEA9F_0300);
/// Planner handle, `double`.
pub type eapf_planner_t = EapfPlanner<f64>;
/// Planner handle, `float`.
pub type eapf_planner_f32_t = EapfPlanner<f32>;

/// What a planner handle holds.
pub(crate) struct PlannerState<T: Real> {
    planner: Planner<T, EAPF_DOF>,
}

/// Core configuration → flat C struct.
pub(crate) fn flat<T: Real>(c: &PlannerConfig<T, EAPF_DOF>) -> EapfPlannerConfig<T> {
    let f = &c.field;
    let sf = flat_scheme(&c.scheme);
    EapfPlannerConfig {
        k_a: f.k_a,
        k_r: f.k_r,
        rho_o: f.rho_o,
        gamma: f.gamma,
        mu_max: f.mu_max,
        speed_floor: f.speed_floor,
        inertia_cap: f.inertia_cap,
        switch_width: f.switch_width,
        min_distance: f.min_distance,
        force_cap: f.force_cap,
        velocity_sign: Code::new(match c.velocity_sign {
            VelocityTermSign::Inertia => eapf_velocity_sign_t::EAPF_VELOCITY_SIGN_INERTIA,
            VelocityTermSign::PaperLiteral => {
                eapf_velocity_sign_t::EAPF_VELOCITY_SIGN_PAPER_LITERAL
            }
        }),
        goal_factor_enabled: c.goal_factor.enabled as u8,
        goal_factor_saturating: c.goal_factor.saturating as u8,
        goal_factor_exponent: c.goal_factor.exponent,
        goal_factor_scale: c.goal_factor.scale,
        escape_enabled: c.escape.enabled as u8,
        escape_stall_speed: c.escape.stall_speed,
        escape_stall_steps: c.escape.stall_steps,
        escape_stall_progress: c.escape.stall_progress,
        escape_walk_distance: c.escape.walk_distance,
        escape_walk_growth: c.escape.walk_growth,
        escape_walk_steps: c.escape.walk_steps,
        escape_max_escapes: c.escape.max_escapes,
        escape_seed: c.escape.seed,
        escape_sampling_enabled: c.escape.sampling.enabled as u8,
        escape_sampling_clearance: c.escape.sampling.clearance,
        escape_sampling_extension: c.escape.sampling.extension,
        escape_sampling_iterations: c.escape.sampling.iterations,
        escape_sampling_acceleration: c.escape.sampling.acceleration,
        escape_sampling_walk_budget: c.escape.sampling.walk_budget,
        self_collision_enabled: c.self_collision.enabled as u8,
        self_collision_influence: c.self_collision.influence,
        virtual_mass: c.virtual_mass,
        damping_ratio: c.damping_ratio,
        dt: c.dt,
        velocity_limit: c.velocity_limit.into(),
        goal_tolerance: c.goal_tolerance,
        ee_tolerance: c.ee_tolerance,
        settle_speed: c.settle_speed,
        collision_margin: c.collision_margin,
        max_steps: c.max_steps,
        scheme: sf.scheme,
        first_order_command: sf.first_order_command,
        first_order_step: sf.first_order_step,
        first_order_braking: sf.first_order_braking,
        first_order_attraction: sf.first_order_attraction,
        first_order_attractive_term: sf.first_order_attractive_term,
        first_order_repulsive_term: sf.first_order_repulsive_term,
        first_order_difference: sf.first_order_difference,
    }
}

/// The scheme fields of the flat struct.
struct SchemeFields<T> {
    scheme: Code<eapf_integration_scheme_t>,
    first_order_command: Code<eapf_first_order_command_t>,
    first_order_step: T,
    first_order_braking: T,
    first_order_attraction: Code<eapf_attraction_point_t>,
    first_order_attractive_term: u8,
    first_order_repulsive_term: u8,
    first_order_difference: Code<eapf_velocity_difference_t>,
}

/// The scheme fields of a core scheme. The second-order scheme carries the
/// paper-best first-order reading's values in its unused fields (and the
/// velocity command the normalised step's length), so switching `scheme`
/// alone gives a working first-order configuration.
fn flat_scheme<T: Real>(s: &IntegrationScheme<T>) -> SchemeFields<T> {
    let (scheme, fo) = match s {
        IntegrationScheme::SecondOrder => (
            eapf_integration_scheme_t::EAPF_INTEGRATION_SCHEME_SECOND_ORDER,
            FirstOrder::normalised_step(),
        ),
        IntegrationScheme::FirstOrder(f) => (
            eapf_integration_scheme_t::EAPF_INTEGRATION_SCHEME_FIRST_ORDER,
            *f,
        ),
    };
    let (command, step, braking) = match fo.command {
        FirstOrderCommand::Velocity => {
            let d = FirstOrder::<T>::normalised_step();
            let (s, b) = match d.command {
                FirstOrderCommand::NormalisedStep { step, braking } => (step, braking),
                FirstOrderCommand::Velocity => (T::zero(), T::zero()),
            };
            (
                eapf_first_order_command_t::EAPF_FIRST_ORDER_COMMAND_VELOCITY,
                s,
                b,
            )
        }
        FirstOrderCommand::NormalisedStep { step, braking } => (
            eapf_first_order_command_t::EAPF_FIRST_ORDER_COMMAND_NORMALISED_STEP,
            step,
            braking,
        ),
    };
    SchemeFields {
        scheme: Code::new(scheme),
        first_order_command: Code::new(command),
        first_order_step: step,
        first_order_braking: braking,
        first_order_attraction: Code::new(match fo.attraction {
            AttractionPoint::Joint => eapf_attraction_point_t::EAPF_ATTRACTION_POINT_JOINT,
            AttractionPoint::EndEffector => {
                eapf_attraction_point_t::EAPF_ATTRACTION_POINT_END_EFFECTOR
            }
        }),
        first_order_attractive_term: fo.attractive_velocity_term as u8,
        first_order_repulsive_term: fo.repulsive_velocity_term as u8,
        first_order_difference: Code::new(match fo.difference {
            VelocityDifference::PerTick => {
                eapf_velocity_difference_t::EAPF_VELOCITY_DIFFERENCE_PER_TICK
            }
            VelocityDifference::PerSecond => {
                eapf_velocity_difference_t::EAPF_VELOCITY_DIFFERENCE_PER_SECOND
            }
        }),
    }
}

/// The scheme of a flat struct.
fn scheme_of<T: Real>(c: &EapfPlannerConfig<T>) -> Res<IntegrationScheme<T>> {
    Ok(match c.scheme.get()? {
        eapf_integration_scheme_t::EAPF_INTEGRATION_SCHEME_SECOND_ORDER => {
            IntegrationScheme::SecondOrder
        }
        eapf_integration_scheme_t::EAPF_INTEGRATION_SCHEME_FIRST_ORDER => {
            IntegrationScheme::FirstOrder(FirstOrder {
                command: match c.first_order_command.get()? {
                    eapf_first_order_command_t::EAPF_FIRST_ORDER_COMMAND_VELOCITY => {
                        FirstOrderCommand::Velocity
                    }
                    eapf_first_order_command_t::EAPF_FIRST_ORDER_COMMAND_NORMALISED_STEP => {
                        FirstOrderCommand::NormalisedStep {
                            step: c.first_order_step,
                            braking: c.first_order_braking,
                        }
                    }
                },
                attraction: match c.first_order_attraction.get()? {
                    eapf_attraction_point_t::EAPF_ATTRACTION_POINT_JOINT => AttractionPoint::Joint,
                    eapf_attraction_point_t::EAPF_ATTRACTION_POINT_END_EFFECTOR => {
                        AttractionPoint::EndEffector
                    }
                },
                attractive_velocity_term: flag(c.first_order_attractive_term),
                repulsive_velocity_term: flag(c.first_order_repulsive_term),
                difference: match c.first_order_difference.get()? {
                    eapf_velocity_difference_t::EAPF_VELOCITY_DIFFERENCE_PER_TICK => {
                        VelocityDifference::PerTick
                    }
                    eapf_velocity_difference_t::EAPF_VELOCITY_DIFFERENCE_PER_SECOND => {
                        VelocityDifference::PerSecond
                    }
                },
            })
        }
    })
}

/// Flat C struct → validated core configuration.
pub(crate) fn config_of<T: Real>(c: &EapfPlannerConfig<T>) -> Res<PlannerConfig<T, EAPF_DOF>> {
    let cfg = PlannerConfig {
        field: FieldParams {
            k_a: c.k_a,
            k_r: c.k_r,
            rho_o: c.rho_o,
            gamma: c.gamma,
            mu_max: c.mu_max,
            speed_floor: c.speed_floor,
            inertia_cap: c.inertia_cap,
            switch_width: c.switch_width,
            min_distance: c.min_distance,
            force_cap: c.force_cap,
        },
        scheme: scheme_of(c)?,
        velocity_sign: match c.velocity_sign.get()? {
            eapf_velocity_sign_t::EAPF_VELOCITY_SIGN_INERTIA => VelocityTermSign::Inertia,
            eapf_velocity_sign_t::EAPF_VELOCITY_SIGN_PAPER_LITERAL => {
                VelocityTermSign::PaperLiteral
            }
        },
        goal_factor: GoalFactor {
            enabled: flag(c.goal_factor_enabled),
            exponent: c.goal_factor_exponent,
            scale: c.goal_factor_scale,
            saturating: flag(c.goal_factor_saturating),
        },
        escape: Escape {
            enabled: flag(c.escape_enabled),
            stall_speed: c.escape_stall_speed,
            stall_steps: c.escape_stall_steps,
            stall_progress: c.escape_stall_progress,
            walk_distance: c.escape_walk_distance,
            walk_growth: c.escape_walk_growth,
            walk_steps: c.escape_walk_steps,
            max_escapes: c.escape_max_escapes,
            seed: c.escape_seed,
            sampling: eapf_core::planner::SampledEscape {
                enabled: flag(c.escape_sampling_enabled),
                clearance: c.escape_sampling_clearance,
                extension: c.escape_sampling_extension,
                iterations: c.escape_sampling_iterations,
                acceleration: c.escape_sampling_acceleration,
                walk_budget: c.escape_sampling_walk_budget,
            },
        },
        self_collision: SelfCollisionField {
            enabled: flag(c.self_collision_enabled),
            influence: c.self_collision_influence,
        },
        virtual_mass: c.virtual_mass,
        damping_ratio: c.damping_ratio,
        dt: c.dt,
        velocity_limit: SVector::from(c.velocity_limit),
        goal_tolerance: c.goal_tolerance,
        ee_tolerance: c.ee_tolerance,
        settle_speed: c.settle_speed,
        collision_margin: c.collision_margin,
        max_steps: c.max_steps,
    };
    if c.max_steps == 0 || c.max_steps > EAPF_MAX_PLAN_STEPS {
        return Err(eapf_status_t::EAPF_ERR_OUT_OF_RANGE);
    }
    cfg.validate()?;
    Ok(cfg)
}

fn goal_of<T: Real>(
    kind: Code<eapf_goal_kind_t>,
    goal: *const T,
    goal_len: usize,
) -> Res<Goal<T, EAPF_DOF>> {
    match kind.get()? {
        eapf_goal_kind_t::EAPF_GOAL_KIND_JOINT => Ok(Goal::Joint(read_q(goal, goal_len)?)),
        eapf_goal_kind_t::EAPF_GOAL_KIND_CARTESIAN => Ok(Goal::Cartesian(read_v3(goal, goal_len)?)),
    }
}

pub(crate) fn config_preset<T: Prec>(
    m: *const EapfModel<T>,
    preset: Code<eapf_planner_preset_t>,
    out: *mut EapfPlannerConfig<T>,
) -> eapf_status_t {
    use eapf_planner_preset_t::*;
    guard(|| {
        let m = handle_ref(m)?;
        let preset = preset.get()?;
        let out = OutOne::new(out)?;
        let c = match preset {
            EAPF_PLANNER_PRESET_EAPF => PlannerConfig::eapf(&m.model),
            EAPF_PLANNER_PRESET_APF => PlannerConfig::apf(&m.model),
            EAPF_PLANNER_PRESET_PAPER_EAPF => PlannerConfig::paper_eapf(&m.model),
            EAPF_PLANNER_PRESET_PAPER_APF => PlannerConfig::paper_apf(&m.model),
            EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_EAPF => {
                PlannerConfig::first_order_step_eapf(&m.model)
            }
            EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_APF => {
                PlannerConfig::first_order_step_apf(&m.model)
            }
            EAPF_PLANNER_PRESET_FIRST_ORDER_VELOCITY_EAPF => {
                PlannerConfig::first_order_velocity_eapf(&m.model)
            }
            EAPF_PLANNER_PRESET_FIRST_ORDER_VELOCITY_APF => {
                PlannerConfig::first_order_velocity_apf(&m.model)
            }
        };
        out.put(flat(&c));
        Ok(())
    })
}

pub(crate) fn make_planner<T: Prec>(
    m: *const EapfModel<T>,
    config: *const EapfPlannerConfig<T>,
    goal_kind: Code<eapf_goal_kind_t>,
    goal: *const T,
    goal_len: usize,
    q0: *const T,
    q0_len: usize,
) -> Res<PlannerState<T>> {
    let m = handle_ref(m)?;
    let cfg = config_of(&read_struct(config)?)?;
    let goal = goal_of(goal_kind, goal, goal_len)?;
    let q0 = read_q(q0, q0_len)?;
    Ok(PlannerState {
        planner: Planner::new(&m.model, cfg, goal, q0)?,
    })
}

impl From<StepStatus> for eapf_step_status_t {
    fn from(s: StepStatus) -> Self {
        use eapf_step_status_t::*;
        match s {
            StepStatus::Moving => EAPF_STEP_STATUS_MOVING,
            StepStatus::Escaping => EAPF_STEP_STATUS_ESCAPING,
            StepStatus::Reached => EAPF_STEP_STATUS_REACHED,
            StepStatus::Stalled => EAPF_STEP_STATUS_STALLED,
            StepStatus::Collision => EAPF_STEP_STATUS_COLLISION,
        }
    }
}

pub(crate) fn step<T: Prec>(
    p: *mut EapfPlanner<T>,
    m: *const EapfModel<T>,
    s: *const EapfScene<T>,
    out: *mut EapfPlannerOutput<T>,
) -> eapf_status_t {
    guard(|| {
        let p = handle(p)?;
        let m = handle_ref(m)?;
        let s = handle_ref(s)?;
        let out = OutOne::new(out)?;
        let before = p.planner.snapshot();
        let o = p.planner.step(&m.model, &s.capsules, &s.obstacles)?;
        let finite = [&o.q, &o.qd, &o.qdd]
            .iter()
            .all(|v| finite_result(v.as_slice()).is_ok())
            && o.goal_distance.finite();
        if !finite {
            // All or nothing: the planner goes back to where it was.
            p.planner.restore(&before)?;
            return Err(EAPF_ERR_NUMERICAL);
        }
        out.put(EapfPlannerOutput {
            q: o.q.into(),
            qd: o.qd.into(),
            qdd: o.qdd.into(),
            status: Code::new(o.status.into()),
            closest_obstacle: index32(o.closest_obstacle),
            min_clearance: o.min_clearance,
            goal_distance: o.goal_distance,
            min_self_clearance: o.min_self_clearance,
            step_fraction: o.step_fraction,
            contact: match o.contact {
                Some(c) => contact_of(c.contact, c.clearance),
                None => contact_of(None, T::zero()),
            },
        });
        Ok(())
    })
}

pub(crate) fn sync<T: Prec>(
    p: *mut EapfPlanner<T>,
    q: *const T,
    q_len: usize,
    qd: *const T,
    qd_len: usize,
) -> eapf_status_t {
    guard(|| {
        let p = handle(p)?;
        let q = read_q(q, q_len)?;
        let qd = read_q(qd, qd_len)?;
        p.planner.sync(q, qd)?;
        Ok(())
    })
}

pub(crate) fn get_state<T: Prec>(
    p: *const EapfPlanner<T>,
    q: *mut T,
    q_len: usize,
    qd: *mut T,
    qd_len: usize,
    time: *mut T,
    steps: *mut u32,
) -> eapf_status_t {
    guard(|| {
        let p = handle_ref(p)?;
        let q_out = out_opt::<T, EAPF_DOF>(q, q_len)?;
        let qd_out = out_opt::<T, EAPF_DOF>(qd, qd_len)?;
        let t_out = OutOne::optional(time)?;
        let s_out = OutOne::optional(steps)?;
        let q = ready_opt(q_out, (*p.planner.q()).into())?;
        let qd = ready_opt(qd_out, (*p.planner.qd()).into())?;
        let t = p.planner.time();
        finite_result(&[t])?;
        write_opt(q);
        write_opt(qd);
        if let Some(o) = t_out {
            o.put(t);
        }
        if let Some(o) = s_out {
            o.put(p.planner.steps());
        }
        Ok(())
    })
}

pub(crate) fn plan_path<T: Prec>(
    m: *const EapfModel<T>,
    s: *const EapfScene<T>,
    config: *const EapfPlannerConfig<T>,
    goal_kind: Code<eapf_goal_kind_t>,
    goal: *const T,
    goal_len: usize,
    q0: *const T,
    q0_len: usize,
    spacing: T,
    waypoints: *mut T,
    waypoints_len: usize,
    result: *mut EapfPlanResult<T>,
) -> eapf_status_t {
    use eapf_plan_outcome_t::*;
    guard(|| {
        let m = handle_ref(m)?;
        let s = handle_ref(s)?;
        let cfg = config_of(&read_struct(config)?)?;
        let goal = goal_of(goal_kind, goal, goal_len)?;
        let q0 = read_q(q0, q0_len)?;
        if finite(spacing)? <= T::zero() {
            return Err(EAPF_ERR_OUT_OF_RANGE);
        }
        // Waypoints: optional (NULL with length 0); else rows of [t, q0..q6].
        let rows = RowsOut::<T, { EAPF_DOF + 1 }>::optional(waypoints, waypoints_len)?;
        let res = OutOne::new(result)?;
        // Pass 1 counts the waypoints and checks them finite (nothing is
        // written on error); pass 2, only with a buffer they fit, writes them.
        // The planner is deterministic: both passes are the same plan.
        let row = |wp: &eapf_core::planner::Waypoint<T, EAPF_DOF>| {
            let mut r = [wp.t; EAPF_DOF + 1];
            r[1..].copy_from_slice(wp.q.as_slice());
            r
        };
        let mut last = q0;
        let mut finite_rows = true;
        let path = plan_with(
            &m.model,
            &s.capsules,
            &s.obstacles,
            cfg,
            goal,
            q0,
            spacing,
            |w| {
                finite_rows &= finite_result(&row(w)).is_ok();
                last = w.q;
                Ok(())
            },
        )?;
        if !finite_rows {
            return Err(EAPF_ERR_NUMERICAL);
        }
        let n = path.waypoints;
        let mut r = EapfPlanResult {
            outcome: Code::new(EAPF_PLAN_OUTCOME_REACHED),
            steps: path.steps,
            escapes: path.escapes,
            waypoint_count: u32::try_from(n).map_err(|_| EAPF_ERR_CAPACITY)?,
            min_clearance: path.min_clearance,
            peak_speed: path.peak_speed,
            q: last.into(),
            goal_distance: T::zero(),
            clearance: T::zero(),
            obstacle: -1,
            contact: contact_of(None, T::zero()),
        };
        match path.outcome {
            Outcome::Reached => {}
            Outcome::Stalled { q, goal_distance } => {
                r.outcome = Code::new(EAPF_PLAN_OUTCOME_STALLED);
                r.q = q.into();
                r.goal_distance = goal_distance;
            }
            Outcome::Collision {
                q,
                clearance,
                contact,
            } => {
                r.outcome = Code::new(EAPF_PLAN_OUTCOME_COLLISION);
                r.q = q.into();
                r.clearance = clearance;
                r.obstacle = match contact {
                    Some(Contact::Obstacle { obstacle, .. } | Contact::Point { obstacle }) => {
                        index32(obstacle)
                    }
                    _ => -1,
                };
                r.contact = contact_of(contact, clearance);
            }
            Outcome::StepBudgetExhausted => r.outcome = Code::new(EAPF_PLAN_OUTCOME_BUDGET),
        }
        // Everything is checked before anything is written.
        finite_result(&r.q)?;
        finite_result(&[r.peak_speed, r.goal_distance, r.clearance])?;
        if let Some(w) = &rows {
            w.fits(n)?;
        }
        if let Some(w) = rows {
            let mut k = 0usize;
            plan_with(
                &m.model,
                &s.capsules,
                &s.obstacles,
                cfg,
                goal,
                q0,
                spacing,
                |wp| {
                    w.write_row(k, &row(wp));
                    k += 1;
                    Ok(())
                },
            )?;
        }
        res.put(r);
        Ok(())
    })
}

// ===================================================================== exports (double)
// Every `#[no_mangle]` function below has a `float` twin in `src/float/planner.rs`,
// generated by `ffi/gen`.

/// A preset configuration for `model` (joint speed limits
/// default to the model's). `EAPF_ERR_OUT_OF_RANGE` for an unknown preset.
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_config_preset(
    model: *const eapf_model_t,
    preset: Code<eapf_planner_preset_t>,
    config: *mut eapf_planner_config_t,
) -> eapf_status_t {
    config_preset(model, preset, config)
}

/// Storage a planner handle needs: `*size` bytes aligned to `*align`.
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_storage(
    size: *mut usize,
    align: *mut usize,
) -> eapf_status_t {
    guard(|| storage_of::<eapf_planner_t>(size, align))
}

/// A streaming planner in caller storage, at rest at `q0` (rad, 7), towards
/// `goal` of kind `goal_kind` (`EAPF_GOAL_KIND_JOINT`: 7 values, rad, inside the
/// position limits; `EAPF_GOAL_KIND_CARTESIAN`: 3 values, m, base frame).
/// `config` is validated (`EAPF_ERR_OUT_OF_RANGE` / `EAPF_ERR_NON_FINITE`).
/// The model is only read here; pass the same model to every step.
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_init(
    storage: *mut c_void,
    storage_size: usize,
    model: *const eapf_model_t,
    config: *const eapf_planner_config_t,
    goal_kind: Code<eapf_goal_kind_t>,
    goal: *const f64,
    goal_len: usize,
    q0: *const f64,
    q0_len: usize,
    planner: *mut *mut eapf_planner_t,
) -> eapf_status_t {
    guard(|| {
        init_in(storage, storage_size, planner, || {
            make_planner(model, config, goal_kind, goal, goal_len, q0, q0_len)
        })
    })
}

/// Ends a handle made by `eapf_planner_init`.
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_deinit(planner: *mut eapf_planner_t) -> eapf_status_t {
    guard(|| deinit(planner))
}

/// Heap version of `eapf_planner_init` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_new(
    model: *const eapf_model_t,
    config: *const eapf_planner_config_t,
    goal_kind: Code<eapf_goal_kind_t>,
    goal: *const f64,
    goal_len: usize,
    q0: *const f64,
    q0_len: usize,
    planner: *mut *mut eapf_planner_t,
) -> eapf_status_t {
    guard(|| {
        new_boxed(planner, || {
            make_planner(model, config, goal_kind, goal, goal_len, q0, q0_len)
        })
    })
}

/// Frees a handle made by `eapf_planner_new` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_free(planner: *mut eapf_planner_t) -> eapf_status_t {
    guard(|| free_boxed(planner))
}

/// Advances the planner's virtual dynamics by one step (`config.dt` s)
/// against the scene's obstacles and arm capsules, and writes the next
/// reference state. On error the planner state is unchanged.
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_step(
    planner: *mut eapf_planner_t,
    model: *const eapf_model_t,
    scene: *const eapf_scene_t,
    output: *mut eapf_planner_output_t,
) -> eapf_status_t {
    step(planner, model, scene, output)
}

/// Replaces the virtual state by a measured one (q rad, qd rad/s; 7 each):
/// reactive use, planning from where the arm really is.
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_sync(
    planner: *mut eapf_planner_t,
    q: *const f64,
    q_len: usize,
    qd: *const f64,
    qd_len: usize,
) -> eapf_status_t {
    sync(planner, q, q_len, qd, qd_len)
}

/// The virtual state: `q` (rad, 7), `qd` (rad/s, 7), virtual `time` (s) and
/// `steps` taken; each output is optional (NULL skips it).
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_get_state(
    planner: *const eapf_planner_t,
    q: *mut f64,
    q_len: usize,
    qd: *mut f64,
    qd_len: usize,
    time: *mut f64,
    steps: *mut u32,
) -> eapf_status_t {
    get_state(planner, q, q_len, qd, qd_len, time, steps)
}

/// Plans a whole path from `q0` (rad, 7) to the goal (as in `eapf_planner_init`)
/// with at most `config.max_steps` steps. Consecutive waypoints are at most
/// `spacing` rad apart (joint-space norm, > 0; a planner step longer than
/// that is subdivided on its straight segment), the first is `q0`, the last
/// the final state; nothing is thinned. They go to `waypoints` as rows
/// `{t (s), q[7] (rad)}`, row-major, `waypoints_len` a multiple of 8; NULL
/// with length 0 skips them (then `result.waypoint_count` says how many rows
/// a buffer needs); `EAPF_ERR_CAPACITY` if they do not fit. The start and
/// goal are checked first: `EAPF_ERR_START_IN_COLLISION` /
/// `EAPF_ERR_GOAL_IN_COLLISION` when closer than `config.collision_margin` to
/// an obstacle, the table or the arm itself.
/// Obstacles with a velocity move along it on the planner's clock while it
/// plans (step k sees them at t = k·dt, the rows' `t`): the path is clear of
/// them at its own timing. A caller that retimes the path must re-check the
/// new timing against the motion; the streaming planner
/// (`eapf_planner_step` + `eapf_scene_advance`) handles motion step by step.
/// `result` gets the outcome and figures.
#[no_mangle]
pub unsafe extern "C" fn eapf_planner_plan_path(
    model: *const eapf_model_t,
    scene: *const eapf_scene_t,
    config: *const eapf_planner_config_t,
    goal_kind: Code<eapf_goal_kind_t>,
    goal: *const f64,
    goal_len: usize,
    q0: *const f64,
    q0_len: usize,
    spacing: f64,
    waypoints: *mut f64,
    waypoints_len: usize,
    result: *mut eapf_plan_result_t,
) -> eapf_status_t {
    plan_path(
        model,
        scene,
        config,
        goal_kind,
        goal,
        goal_len,
        q0,
        q0_len,
        spacing,
        waypoints,
        waypoints_len,
        result,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use eapf_core::gen3::gen3;

    /// Every core preset, and each with the fields a C user edits most
    /// (escape kind and its parameters, self-collision, scheme), survives
    /// core → C struct → core unchanged, in both precisions: the C face
    /// carries every field of `PlannerConfig` (the sampled escape was once
    /// missing, so a C user always got the random walk).
    fn round_trips<T: Real>() {
        let model = gen3::<T>();
        let presets = [
            PlannerConfig::eapf(&model),
            PlannerConfig::apf(&model),
            PlannerConfig::paper_eapf(&model),
            PlannerConfig::paper_apf(&model),
            PlannerConfig::first_order_step_apf(&model),
            PlannerConfig::first_order_step_eapf(&model),
            PlannerConfig::first_order_velocity_apf(&model),
            PlannerConfig::first_order_velocity_eapf(&model),
        ];
        for (k, p) in presets.into_iter().enumerate() {
            let mut edited = p;
            edited.escape.enabled = true;
            edited.escape.sampling.enabled = !p.escape.sampling.enabled;
            edited.escape.sampling.iterations = 321;
            edited.escape.sampling.walk_budget = 77;
            edited.escape.sampling.extension = T::lit(0.25);
            edited.self_collision.enabled = !p.self_collision.enabled;
            edited.escape.seed = 0xDEAD_BEEF;
            for c in [p, edited] {
                let back = config_of(&flat(&c)).expect("a valid configuration converts");
                assert_eq!(back, c, "preset {k}");
            }
        }
        assert!(PlannerConfig::eapf(&model).escape.sampling.enabled);
        assert_eq!(
            flat(&PlannerConfig::eapf(&model)).escape_sampling_enabled,
            1
        );
    }

    #[test]
    fn the_c_configuration_carries_every_core_field_f64() {
        round_trips::<f64>();
    }

    #[test]
    fn the_c_configuration_carries_every_core_field_f32() {
        round_trips::<f32>();
    }
}
