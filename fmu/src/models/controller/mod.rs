//! The E-APF controller shared by the `Gen3Controller` and `Gen3ClosedLoop`
//! FMUs, one job per module:
//!
//! - [`variables`]: its variables (the one table of both FMUs);
//! - [`config`]: the configuration read and checked from the parameters;
//! - [`obstacles`]: obstacle slots ↔ core shapes (one mapping each way);
//! - [`runtime`]: the controller in both modes;
//! - [`state`]: its part of the FMU state.
//!
//! Two modes (parameter `mode`):
//!
//! - **0, plan-then-track** (the paper's pipeline): at the first evaluation
//!   (initialisation) the controller plans from the measured `q` (or
//!   `plan_q0`) against the obstacles at t = 0 with
//!   `eapf_core::planner::plan`, appends the exact goal and optimises with
//!   `eapf_trajopt::optimise` (minimum jerk + λ·T_f, whole-arm clearance
//!   re-checked), then tracks the trajectory with computed torque. It calls
//!   the same planning-and-optimisation function as the Rust-native closed
//!   loop, so both compute the same numbers.
//! - **1, reactive**: a streaming planner (`eapf_core::planner::Planner`)
//!   takes `ceil(h/planner_dt)` steps per communication step against the
//!   current obstacles; its next state is the reference of computed torque.
//!   The planner's virtual state is synchronised to the measured state at
//!   the first step and whenever they differ by more than
//!   `resync_threshold` (rad, ∞-norm); syncing at every step would clear the
//!   planner's stall detection each step (`Planner::sync`), so escapes would
//!   never start.
//!
//! Planning failures do not stop the FMU: the status becomes stalled (3) or
//! error (4), a warning is logged, ExitInitializationMode returns Warning
//! (when the plan failed at initialisation), and the controller holds the
//! position it planned from with computed torque (PD about that pose plus
//! gravity and Coriolis compensation).

pub mod config;
pub mod obstacles;
pub mod runtime;
pub mod state;
pub mod variables;

pub use config::{inertia_matrix, ControllerConfig, Slot};
pub use runtime::{
    read_obstacle_inputs, Controller, ControllerOutput, ObstacleInputValues, NO_OBSTACLE_DISTANCE,
};
pub use variables::{kind, status, ControllerVars, OBSTACLE_SLOTS};
