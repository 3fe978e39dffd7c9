//! The controller's variables, declared once: the table of the
//! `Gen3Controller` FMU (`standalone`, with the measured state as inputs)
//! and the controller part of the `Gen3ClosedLoop` FMU.

use crate::declare_variables;
use crate::fmi::{Flag, Int, Real, Reals, Spec, TableBuilder};
use crate::models::gen3_plant::{joint_ranges, INERTIA_RANGES};
use eapf_core::field::FieldParams;
use eapf_core::gen3::{self, DOF};
use eapf_core::planner::first_order::{FIRST_ORDER_BRAKING, FIRST_ORDER_STEP};
use eapf_core::scene::{PAPER_CYLINDER, PAPER_GOAL, PAPER_SPHERES};
use eapf_trajopt::Options;

/// Obstacle slots (fixed capacity).
pub const OBSTACLE_SLOTS: usize = 5;

/// Obstacle kinds (parameter `obstacle<k>_kind`). Every shape is placed by
/// its centre (`position0`, or the `position` input) and orientation
/// (`orientation0`, roll-pitch-yaw); its own frame's z axis is a cylinder's
/// or capsule's axis, its x, y, z axes a box's edges.
pub mod kind {
    /// Empty slot.
    pub const NONE: i32 = 0;
    /// Sphere of `radius`.
    pub const SPHERE: i32 = 1;
    /// Cylinder of `radius`, spanning `±half_length` along its axis.
    pub const CYLINDER: i32 = 2;
    /// Box of `half_extents` along its own x, y, z.
    pub const BOX: i32 = 3;
    /// Capsule of `radius` about a segment of `±half_length` along its axis.
    pub const CAPSULE: i32 = 4;
    /// Half-space: the solid side of the plane through the centre whose
    /// outward normal is the shape's z axis (solid below it); no dimension.
    /// With centre 0 and orientation 0: the Gen3's mounting table z ≤ 0.
    pub const HALF_SPACE: i32 = 5;
    /// Largest kind.
    pub const LAST: i32 = HALF_SPACE;
}

/// `status` output values.
pub mod status {
    /// No plan yet (before the first evaluation).
    pub const PLANNING: i32 = 0;
    /// Tracking the trajectory / following the reactive planner.
    pub const TRACKING: i32 = 1;
    /// Past `T_f` and `‖q − q_goal‖∞ < goal_tolerance` (plan-then-track), or
    /// the reactive planner holds the goal.
    pub const REACHED: i32 = 2;
    /// The planner stopped in a local minimum (or ran out of steps): holding.
    pub const STALLED: i32 = 3;
    /// Planning or optimisation failed, or a collision: holding / stopped.
    pub const ERROR: i32 = 4;
}

/// Largest attractive gain `k_a` (see `ControllerParams::k_a`).
pub const MAX_K_A: f64 = 10.0;

/// Smallest influence distance `rho_o`, m: above the repulsive force's
/// distance floor `FieldParams::min_distance` (5 mm; checked by a test).
pub const MIN_RHO_O: f64 = 0.01;

/// Smallest dimension of an obstacle (radius, half length, half extent),
/// m: the core's shapes are solids (every dimension > 0,
/// `eapf_core::geometry::Shape`); 1 mm is below any obstacle the planner can
/// resolve against the arm's capsules.
pub const MIN_DIMENSION: f64 = 1e-3;

/// Start values of a slot.
#[derive(Debug, Clone, Copy)]
pub struct SlotDefaults {
    /// Kind.
    pub kind: i32,
    /// Radius, m.
    pub radius: f64,
    /// Half length, m.
    pub half_length: f64,
    /// Centre, m.
    pub centre: [f64; 3],
    /// Exempt arm capsules (bit mask).
    pub exempt_capsules: i32,
}

/// Largest `obstacle<n>_exempt_capsules`: every capsule of the Gen3's
/// `eapf_core::collision::gen3_capsules` (bits 0 to 8).
pub const MAX_EXEMPT_CAPSULES: i32 = (1 << eapf_core::collision::GEN3_CAPSULE_COUNT) - 1;

/// Start values of the five slots: the paper's scene as
/// `eapf_core::scene::paper_obstacles` has it (Section VI of the paper):
/// cylinder (radius 0.075 m, height 0.15 m), sphere 1, sphere 2, slot 4
/// empty, and in slot 5 the Gen3's mounting table (`eapf_core::collision::gen3_mounting_table`:
/// half-space z ≤ 0, base and shoulder capsules exempt), which the paper
/// leaves out and a real arm stands on. Dimensions a kind does not use start
/// at 0.05 m, so any kind chosen with the other start values is a valid
/// shape.
pub fn default_slot(k: usize) -> SlotDefaults {
    let (c, r, h) = PAPER_CYLINDER;
    let unused = 0.05;
    match k {
        0 => SlotDefaults {
            kind: kind::CYLINDER,
            radius: r,
            half_length: 0.5 * h,
            centre: c,
            exempt_capsules: 0,
        },
        1 | 2 => SlotDefaults {
            kind: kind::SPHERE,
            radius: PAPER_SPHERES[k - 1].1,
            half_length: unused,
            centre: PAPER_SPHERES[k - 1].0,
            exempt_capsules: 0,
        },
        3 => SlotDefaults {
            kind: kind::NONE,
            radius: unused,
            half_length: unused,
            centre: [0.0, 0.0, -10.0],
            exempt_capsules: 0,
        },
        _ => SlotDefaults {
            kind: kind::HALF_SPACE,
            radius: unused,
            half_length: unused,
            centre: [0.0, 0.0, 0.0],
            exempt_capsules: eapf_core::collision::GEN3_TABLE_EXEMPT_CAPSULES as i32,
        },
    }
}

declare_variables! {
    /// The measured state (inputs of the standalone controller).
    pub struct MeasuredInputs(t) {
        /// `q`, measured joint angles, rad.
        q: Reals<DOF> = t.reals(
            Spec::input("q").start(0.0).unit("rad").joints().describe("Measured joint angles"),
        ),
        /// `qd`, measured joint velocities, rad/s.
        qd: Reals<DOF> = t.reals(
            Spec::input("qd").start(0.0).unit("rad/s").joints()
                .describe("Measured joint angular velocities"),
        ),
    }
}

declare_variables! {
    /// The pose inputs of obstacle slot `n` (1-based), used when
    /// `obstacles_from_inputs`.
    pub struct ObstacleInputs(t, n: usize) {
        /// `obstacle<n>_position`, centre, base frame, m.
        position: Reals<3> = t.reals(
            Spec::input(format!("obstacle{n}_position"))
                .start(default_slot(n - 1).centre).range(-100.0, 100.0).unit("m").xyz()
                .describe(format!("Obstacle {n} centre, base frame; used when obstacles_from_inputs")),
        ),
        /// `obstacle<n>_velocity`, base frame, m/s.
        velocity: Reals<3> = t.reals(
            Spec::input(format!("obstacle{n}_velocity"))
                .start(0.0).range(-10.0, 10.0).unit("m/s").xyz()
                .describe(format!("Obstacle {n} velocity, base frame; used when obstacles_from_inputs")),
        ),
    }
}

declare_variables! {
    /// The controller's outputs. `measured` are the value references of the
    /// measured-state inputs (empty in the closed loop), `obstacles` those
    /// of the obstacle inputs: the direct-feedthrough dependencies.
    pub struct ControllerOutputs(t, measured: &[u32], obstacles: &[u32]) {
        /// `tau`, commanded torques, N·m (computed torque).
        tau: Reals<DOF> = t.reals(
            Spec::output("tau").unit("N.m").joints().depends_on(measured.iter().chain(obstacles).copied())
                .describe("Commanded joint torques (computed torque)"),
        ),
        /// `q_d`, reference angles, rad. The reference (and so `tau`,
        /// `status`, `T_f`) depends on the measured state and the obstacles
        /// at initialisation (the plan starts there) and in the reactive
        /// mode (each planner step): declared as depending on both.
        q_d: Reals<DOF> = t.reals(
            Spec::output("q_d").unit("rad").joints().depends_on(measured.iter().chain(obstacles).copied())
                .describe("Reference joint angles"),
        ),
        /// `qd_d`, reference velocities, rad/s.
        qd_d: Reals<DOF> = t.reals(
            Spec::output("qd_d").unit("rad/s").joints().depends_on(measured.iter().chain(obstacles).copied())
                .describe("Reference joint angular velocities"),
        ),
        /// `qdd_d`, reference accelerations, rad/s².
        qdd_d: Reals<DOF> = t.reals(
            Spec::output("qdd_d").unit("rad/s2").joints().depends_on(measured.iter().chain(obstacles).copied())
                .describe("Reference joint angular accelerations"),
        ),
        /// `ee_position`, measured end-effector position, base frame, m.
        ee_position: Reals<3> = t.reals(
            Spec::output("ee_position").unit("m").xyz().depends_on(measured.to_vec())
                .describe("Measured end-effector position, base frame"),
        ),
        /// `ee_velocity`, measured end-effector velocity, base frame, m/s.
        ee_velocity: Reals<3> = t.reals(
            Spec::output("ee_velocity").unit("m/s").xyz().depends_on(measured.to_vec())
                .describe("Measured end-effector linear velocity, base frame"),
        ),
        /// `goal_distance`, m.
        goal_distance: Real = t.real(
            Spec::output("goal_distance").unit("m").depends_on(measured.to_vec())
                .describe("End-effector distance to the goal pose's end effector"),
        ),
        /// `goal_speed`, m/s.
        goal_speed: Real = t.real(
            Spec::output("goal_speed").unit("m/s").depends_on(measured.to_vec())
                .describe("End-effector speed relative to the (static) goal"),
        ),
        /// `obstacle_distance`, m.
        obstacle_distance: Real = t.real(
            Spec::output("obstacle_distance").unit("m")
                .depends_on(measured.iter().chain(obstacles).copied())
                .describe("End-effector distance to the closest obstacle's surface (1e9 without obstacles)"),
        ),
        /// `obstacle_speed`, m/s.
        obstacle_speed: Real = t.real(
            Spec::output("obstacle_speed").unit("m/s")
                .depends_on(measured.iter().chain(obstacles).copied())
                .describe("End-effector speed relative to the closest obstacle"),
        ),
        /// `min_clearance`, m.
        min_clearance: Real = t.real(
            Spec::output("min_clearance").unit("m")
                .depends_on(measured.iter().chain(obstacles).copied())
                .describe("Minimum whole-arm clearance (Gen3 capsules) to the obstacles (1e9 without obstacles)"),
        ),
        /// `goal_error`, rad.
        goal_error: Real = t.real(
            Spec::output("goal_error").unit("rad").depends_on(measured.to_vec())
                .describe("max_i |q_i - q_goal_i|"),
        ),
        /// `T_f`, s.
        t_f: Real = t.real(
            Spec::output("T_f").unit("s").depends_on(measured.iter().chain(obstacles).copied())
                .describe("Trajectory duration (plan-then-track; 0 if planning failed) or time the reactive planner reached the goal (0 until then)"),
        ),
        /// `closest_obstacle`, slot 1–4, 0 none.
        closest_obstacle: Int = t.int(
            Spec::output("closest_obstacle").depends_on(measured.iter().chain(obstacles).copied())
                .describe("Slot (1-4) of the obstacle closest to the end effector, 0 = none"),
        ),
        /// `status`: 0 planning, 1 tracking, 2 reached, 3 stalled, 4 error.
        status: Int = t.int(
            Spec::output("status").depends_on(measured.iter().chain(obstacles).copied())
                .describe("0 planning, 1 tracking, 2 reached, 3 stalled (holding), 4 error (holding)"),
        ),
        /// `saturated`, bit i−1 for joint i.
        saturated: Int = t.int(
            Spec::output("saturated").depends_on(measured.iter().chain(obstacles).copied())
                .describe("Bit i-1 set when joint i's torque was clamped at its effort limit"),
        ),
    }
}

declare_variables! {
    /// The controller's parameters (fixed). `standalone`: the
    /// `Gen3Controller` FMU, which can plan from `plan_q0`.
    pub struct ControllerParams(t, standalone: bool) {
        /// `q_goal`, rad: the paper's goal (Section VI), within the Gen3
        /// position limits (per joint: FMI 3.0 lists `q_goal[i]`).
        q_goal: Reals<DOF> = t.reals(
            Spec::parameter("q_goal").start(PAPER_GOAL).ranges(&joint_ranges()).unit("rad")
                .joints().describe("Goal joint angles"),
        ),
        /// `mode`: 0 plan-then-track, 1 reactive.
        mode: Int = t.int(
            Spec::parameter("mode").start(0).range(0, 1)
                .describe("0 plan-then-track (plan + optimise at initialisation, then track), 1 reactive (one planner step per planner_dt)"),
        ),
        /// `plan_from_q0` (standalone only).
        plan_from_q0: Option<Flag> = standalone.then(|| t.flag(
            Spec::parameter("plan_from_q0").start(false)
                .describe("Plan from plan_q0 instead of the measured q at initialisation"),
        )),
        /// `plan_q0`, rad (standalone only).
        plan_q0: Option<Reals<DOF>> = standalone.then(|| t.reals(
            Spec::parameter("plan_q0").start(0.0).ranges(&joint_ranges()).unit("rad").joints()
                .describe("Start joint angles when plan_from_q0"),
        )),
        /// `gamma`: E-APF velocity scaling (paper Table I: 0.8; 0 = APF).
        gamma: Real = t.real(
            Spec::parameter("gamma").start(FieldParams::<f64>::eapf().gamma).range(0.0, 0.999)
                .describe("E-APF velocity scaling factor (paper Table I: 0.8); 0 = classic APF"),
        ),
        /// `k_a`: attractive gain (paper Table I: 5), at most 10: with γ > 0
        /// the paper's velocity sign needs m_v = 1 + γ k_a > 1.1 γ k_a, i.e.
        /// γ k_a < 10 (`eapf_core::planner::PlannerConfig::validate`), which
        /// k_a ≤ 10 keeps for every γ < 1.
        k_a: Real = t.real(
            Spec::parameter("k_a").start(FieldParams::<f64>::eapf().k_a).range(0.0, MAX_K_A)
                .describe("Attractive gain (paper Table I: 5; at most 10 so that gamma*k_a < 10, as the paper's velocity sign requires)"),
        ),
        /// `k_r`: repulsive gain (paper Table I: 10; project default 0.02,
        /// `eapf_core::field::PROJECT_K_R`).
        k_r: Real = t.real(
            Spec::parameter("k_r").start(FieldParams::<f64>::eapf().k_r).range(0.0, 1e4)
                .describe("Repulsive gain, N.m^2 (paper Table I: 10; project default 0.02, see eapf_core::field::PROJECT_K_R)"),
        ),
        /// `rho_o`, m: obstacle influence distance (paper Table I: 0.4 m), at
        /// least 1 cm: it must exceed the distance floor of the repulsive
        /// force (`FieldParams::min_distance`, 5 mm).
        rho_o: Real = t.real(
            Spec::parameter("rho_o").start(FieldParams::<f64>::eapf().rho_o).range(MIN_RHO_O, 10.0).unit("m")
                .describe("Obstacle influence distance (paper Table I: 0.4 m; at least 0.01 m, above the 5 mm distance floor of the repulsive force)"),
        ),
        /// `goal_factor`: Ge & Cui goal-distance factor.
        goal_factor: Flag = t.flag(
            Spec::parameter("goal_factor").start(true)
                .describe("Ge & Cui goal-distance factor on the repulsive potential"),
        ),
        /// `escape`: random-walk local-minimum escape.
        escape: Flag = t.flag(
            Spec::parameter("escape").start(true).describe("Random-walk local-minimum escape"),
        ),
        /// `scheme`: 0 second-order virtual dynamics (the default), 1 the
        /// first-order scheme (`eapf_core::planner::first_order`, docs/e-apf.md §1.2).
        scheme: Int = t.int(
            Spec::parameter("scheme").start(0).range(0, 1)
                .describe("Planner integration scheme: 0 second-order virtual mass (default), 1 first-order (the field commands the joint velocity or step; first_order_* apply)"),
        ),
        /// `velocity_sign`: 0 the scheme's preset sign (second order: the
        /// paper's printed sign with m_v = 1 + γ k_a; first order: the
        /// consistent sign, m_v = 1), 1 the paper's printed sign
        /// (m_v = 1 + γ k_a), 2 the consistent sign (m_v = 1).
        velocity_sign: Int = t.int(
            Spec::parameter("velocity_sign").start(0).range(0, 2)
                .describe("Sign of the E-APF velocity terms: 0 the scheme's preset, 1 the paper's printed sign (m_v = 1 + gamma k_a), 2 the consistent sign (m_v = 1)"),
        ),
        /// `first_order_command`: 0 velocity command, 1 normalised step.
        first_order_command: Int = t.int(
            Spec::parameter("first_order_command").start(1).range(0, 1)
                .describe("First order: 0 joint velocity = force / m_v, 1 normalised joint step of first_order_step rad per tick"),
        ),
        /// `first_order_step`, rad per tick (`first_order::FIRST_ORDER_STEP`).
        first_order_step: Real = t.real(
            Spec::parameter("first_order_step").start(FIRST_ORDER_STEP).range(1e-6, 1.0).unit("rad")
                .describe("First order, normalised step: joint step length per planner tick"),
        ),
        /// `first_order_braking`, rad (`first_order::FIRST_ORDER_BRAKING`).
        first_order_braking: Real = t.real(
            Spec::parameter("first_order_braking").start(FIRST_ORDER_BRAKING).range(1e-6, 10.0)
                .describe("First order, normalised step: braking distance (rad, or m with end-effector attraction); the step shrinks within it"),
        ),
        /// `first_order_attraction`: 0 joints, 1 end effector to FK(q_goal).
        first_order_attraction: Int = t.int(
            Spec::parameter("first_order_attraction").start(0).range(0, 1)
                .describe("First order: 0 joint attraction, 1 end effector attracted to the goal's end-effector position"),
        ),
        /// `first_order_attractive_term`.
        first_order_attractive_term: Flag = t.flag(
            Spec::parameter("first_order_attractive_term").start(true)
                .describe("First order: the attractive velocity term gamma k_a dv_e on"),
        ),
        /// `first_order_repulsive_term`.
        first_order_repulsive_term: Flag = t.flag(
            Spec::parameter("first_order_repulsive_term").start(false)
                .describe("First order: the repulsive velocity term on"),
        ),
        /// `first_order_difference`: 0 per tick, 1 per second.
        first_order_difference: Int = t.int(
            Spec::parameter("first_order_difference").start(0).range(0, 1)
                .describe("First order: dv differenced 0 per tick, 1 per second"),
        ),
        /// `kp`, 1/s²: paper Section VI E-APF gain 49
        /// (`eapf_core::control::CtcGains::paper_eapf`).
        kp: Real = t.real(
            Spec::parameter("kp").start(49.0).range(0.0, 1e4).unit("1/s2")
                .describe("Computed-torque proportional gain (paper: 49 E-APF, 25 APF)"),
        ),
        /// `kd`, 1/s: paper Section VI E-APF gain 11.2.
        kd: Real = t.real(
            Spec::parameter("kd").start(11.2).range(0.0, 1e3).unit("1/s")
                .describe("Computed-torque derivative gain (paper: 11.2 E-APF, 10 APF)"),
        ),
        /// `saturate`: clamp at the Gen3 effort limits.
        saturate: Flag = t.flag(
            Spec::parameter("saturate").start(true)
                .describe("Clamp torques at the Gen3 effort limits (39 N.m joints 1-4, 9 N.m joints 5-7)"),
        ),
        /// `velocity_limit`, rad/s: paper Section IV |qd| <= 10 rad/s
        /// (`gen3::PAPER_VELOCITY_LIMIT`).
        velocity_limit: Reals<DOF> = t.reals(
            Spec::parameter("velocity_limit").start(gen3::PAPER_VELOCITY_LIMIT).range(1e-3, 100.0)
                .unit("rad/s").joints().describe("Trajectory velocity limit (paper: 10 rad/s)"),
        ),
        /// `acceleration_limit`, rad/s²: paper Section IV |qdd| <= 50 rad/s²
        /// (`gen3::PAPER_ACCELERATION_LIMIT`).
        acceleration_limit: Reals<DOF> = t.reals(
            Spec::parameter("acceleration_limit").start(gen3::PAPER_ACCELERATION_LIMIT)
                .range(1e-3, 1e4).unit("rad/s2").joints()
                .describe("Trajectory acceleration limit (paper: 50 rad/s^2)"),
        ),
        /// `lambda`: the optimiser's time weight (cost = jerk integral + λ T_f).
        lambda: Real = t.real(
            Spec::parameter("lambda").start(Options::default().lambda).range(1e-6, 1e9)
                .describe("Time weight of the optimiser: cost = jerk integral + lambda T_f"),
        ),
        /// `goal_tolerance`, rad.
        goal_tolerance: Real = t.real(
            Spec::parameter("goal_tolerance").start(0.01).range(1e-6, 1.0).unit("rad")
                .describe("status = reached when max_i |q_i - q_goal_i| is below this after T_f"),
        ),
        /// `obstacles_from_inputs`.
        obstacles_from_inputs: Flag = t.flag(
            Spec::parameter("obstacles_from_inputs").start(false)
                .describe("Obstacle positions and velocities from the obstacle inputs; otherwise position0 + velocity0 t"),
        ),
        /// `planner_dt`, s (reactive mode).
        planner_dt: Real = t.real(
            Spec::parameter("planner_dt").start(1e-3).range(1e-5, 0.1).unit("s")
                .describe("Reactive mode: planner step; a communication step h takes ceil(h/planner_dt) planner steps"),
        ),
        /// `resync_threshold`, rad (reactive mode).
        resync_threshold: Real = t.real(
            Spec::parameter("resync_threshold").start(0.05).range(0.0, 10.0).unit("rad")
                .describe("Reactive mode: the planner restarts from the measured state when they differ by more than this"),
        ),
        /// `model_payload_mass`, kg: the payload the controller's model
        /// carries (`eapf_core::Payload`; 0–20 kg as the plant's
        /// `payload_mass`, a bound for studies, not a Kinova rating).
        model_payload_mass: Real = t.real(
            Spec::parameter("model_payload_mass").start(0.0).range(0.0, 20.0).unit("kg")
                .describe("Payload mass the controller's model assumes (computed torque compensates it)"),
        ),
        /// `model_payload_com`, m, end-effector frame.
        model_payload_com: Reals<3> = t.reals(
            Spec::parameter("model_payload_com").start(0.0).range(-1.0, 1.0).unit("m").xyz()
                .describe("Centre of mass of the controller model's payload in the end-effector frame"),
        ),
        /// `model_payload_inertia`, kg·m²: `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`
        /// about the centre of mass, end-effector axes (all 0: a point mass;
        /// else positive definite, checked by `Payload::new`).
        model_payload_inertia: Reals<6> = t.reals(
            Spec::parameter("model_payload_inertia").start(0.0).ranges(&INERTIA_RANGES).unit("kg.m2")
                .describe("Inertia of the controller model's payload about its centre of mass, end-effector axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz"),
        ),
        /// `integral_action`: computed torque with integral action
        /// (`eapf_core::control::IntegralAction`; off: the paper's PD law).
        integral_action: Flag = t.flag(
            Spec::parameter("integral_action").start(false)
                .describe("Computed torque with integral action and anti-windup (off: the paper's PD law)"),
        ),
        /// `ki`, 1/s³ (stable with the exact model when `ki < kd kp`).
        /// Start 27.44 = K_p K_d / 20 at the default gains, the project's
        /// choice (`IntegralAction::for_gains`, the robustness table of
        /// docs/e-apf.md).
        ki: Real = t.real(
            Spec::parameter("ki").start(49.0 * 11.2 / 20.0).range(0.0, 1e5).unit("1/s3")
                .describe("Integral gain (stable with an exact model when ki < kd kp; start kp kd / 20)"),
        ),
        /// `integral_limit`, rad·s: anti-windup bound on |∫ e dt| per joint
        /// (start 2, `IntegralAction::for_gains`).
        integral_limit: Real = t.real(
            Spec::parameter("integral_limit").start(2.0).range(1e-9, 1e3).unit("rad.s")
                .describe("Anti-windup bound on the integral of the joint error per joint"),
        ),
    }
}

declare_variables! {
    /// The parameters of obstacle slot `n` (1-based): the shape (kind and
    /// dimensions), its pose at t = 0 and its constant velocity. Together the
    /// description of one obstacle, every shape with any orientation
    /// (mapped to the core's shapes in [`super::obstacles`]).
    pub struct ObstacleSlot(t, n: usize) {
        /// `obstacle<n>_kind` (see [`kind`]).
        kind: Int = t.int(
            Spec::parameter(format!("obstacle{n}_kind")).start(default_slot(n - 1).kind).range(0, kind::LAST)
                .describe("0 none, 1 sphere, 2 cylinder, 3 box, 4 capsule, 5 half-space (solid below the plane through the centre normal to the shape's z axis)"),
        ),
        /// `obstacle<n>_exempt_capsules`: arm capsules that ignore this
        /// obstacle, bit `k` for capsule `k` of the Gen3's capsules (0 base,
        /// 1 shoulder, …, 8 end effector); for fixtures the arm is built onto.
        exempt_capsules: Int = t.int(
            Spec::parameter(format!("obstacle{n}_exempt_capsules"))
                .start(default_slot(n - 1).exempt_capsules).range(0, MAX_EXEMPT_CAPSULES)
                .describe(format!("Obstacle {n}: arm capsules exempt from it, bit k for capsule k (0 base, 1 shoulder, ..., 8 end effector); the table exempts 0 and 1 (3)")),
        ),
        /// `obstacle<n>_radius`, m: sphere, cylinder, capsule.
        radius: Real = t.real(
            Spec::parameter(format!("obstacle{n}_radius")).start(default_slot(n - 1).radius)
                .range(MIN_DIMENSION, 10.0).unit("m")
                .describe(format!("Obstacle {n} radius (sphere, cylinder, capsule)")),
        ),
        /// `obstacle<n>_half_length`, m: half the height of a cylinder, half
        /// the axis segment of a capsule (along the shape's z axis).
        half_length: Real = t.real(
            Spec::parameter(format!("obstacle{n}_half_length")).start(default_slot(n - 1).half_length)
                .range(MIN_DIMENSION, 10.0).unit("m")
                .describe(format!("Obstacle {n} half length along its axis: half the cylinder height, half the capsule segment")),
        ),
        /// `obstacle<n>_half_extents`, m: a box's half edge lengths along its
        /// own x, y, z.
        half_extents: Reals<3> = t.reals(
            Spec::parameter(format!("obstacle{n}_half_extents")).start(0.05)
                .range(MIN_DIMENSION, 10.0).unit("m").xyz()
                .describe(format!("Obstacle {n} box half edge lengths along its own axes")),
        ),
        /// `obstacle<n>_position0`, centre at t = 0, base frame, m.
        position0: Reals<3> = t.reals(
            Spec::parameter(format!("obstacle{n}_position0")).start(default_slot(n - 1).centre)
                .range(-100.0, 100.0).unit("m").xyz()
                .describe(format!("Obstacle {n} centre at t = 0, base frame")),
        ),
        /// `obstacle<n>_orientation0`, rad: roll, pitch, yaw of the shape's
        /// frame about the fixed base x, y, z axes (URDF `rpy`: R = Rz(yaw)
        /// Ry(pitch) Rx(roll)); every value is a rotation.
        orientation0: Reals<3> = t.reals(
            Spec::parameter(format!("obstacle{n}_orientation0")).start(0.0)
                .range(-2.0 * core::f64::consts::PI, 2.0 * core::f64::consts::PI).unit("rad")
                .describe(format!("Obstacle {n} roll, pitch, yaw about the base x, y, z axes (URDF rpy); the shape's z axis is a cylinder's or capsule's axis")),
        ),
        /// `obstacle<n>_velocity0`, base frame, m/s.
        velocity0: Reals<3> = t.reals(
            Spec::parameter(format!("obstacle{n}_velocity0")).start(0.0)
                .range(-10.0, 10.0).unit("m/s").xyz()
                .describe(format!("Obstacle {n} constant velocity, base frame, when not from inputs")),
        ),
    }
}

/// All of the controller's variables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerVars {
    /// Measured state inputs (standalone controller only).
    pub measured: Option<MeasuredInputs>,
    /// Obstacle pose inputs per slot.
    pub obstacle_inputs: [ObstacleInputs; OBSTACLE_SLOTS],
    /// Outputs.
    pub outputs: ControllerOutputs,
    /// Parameters.
    pub params: ControllerParams,
    /// Obstacle slot parameters.
    pub slots: [ObstacleSlot; OBSTACLE_SLOTS],
}

impl ControllerVars {
    /// Declares the controller's variables; `standalone`: the
    /// `Gen3Controller` FMU (measured state as inputs, `plan_q0`).
    pub fn declare(t: &mut TableBuilder, standalone: bool) -> Self {
        let measured = standalone.then(|| MeasuredInputs::declare(t));
        let obstacle_inputs: [ObstacleInputs; OBSTACLE_SLOTS] =
            std::array::from_fn(|k| ObstacleInputs::declare(t, k + 1));
        let measured_vrs: Vec<u32> = measured
            .iter()
            .flat_map(|m| [m.q.vr(), m.qd.vr()])
            .collect();
        let obstacle_vrs: Vec<u32> = obstacle_inputs
            .iter()
            .flat_map(|o| [o.position.vr(), o.velocity.vr()])
            .collect();
        let outputs = ControllerOutputs::declare(t, &measured_vrs, &obstacle_vrs);
        let params = ControllerParams::declare(t, standalone);
        let slots = std::array::from_fn(|k| ObstacleSlot::declare(t, k + 1));
        Self {
            measured,
            obstacle_inputs,
            outputs,
            params,
            slots,
        }
    }
}
