//! `eapf-core`: the `no_std`, heap-free core of the E-APF project.
//!
//! Modified-DH (Craig) kinematics and Jacobians, rigid-body dynamics (RNEA, CRBA,
//! forward dynamics), obstacle geometry, classic APF and energy-based APF (E-APF)
//! fields, the path planner, trajectory playback, computed-torque control and
//! integrators, for serial arms of `N` revolute joints, generic over the scalar
//! (`f32` for single-precision FPUs, `f64` on desktops).
//!
//! The split follows Pinocchio: an [`ArmModel`] is constant data (built and
//! validated once), and every computation writes into a reusable [`ArmData`]
//! workspace, so a control loop allocates nothing.
//!
//! Units are SI throughout (m, rad, kg, s, N, N·m). Frames: the *base* frame is
//! the robot's fixed base (`base_link` for the Gen3); "world" quantities are
//! expressed in the base frame.
//!
//! # Example: the paper's scene
//!
//! ```
//! use eapf_core::{collision::gen3_capsules, gen3::gen3, planner::*, scene::*};
//! # fn main() -> Result<(), eapf_core::Error> {
//! let model = gen3::<f64>(); // or f32 on a single-precision FPU
//! let arm = gen3_capsules::<f64>();
//! let obstacles = paper_obstacles::<f64>()?;
//! let config = PlannerConfig::eapf(&model); // the project default (docs/e-apf.md)
//! let path: PlannedPath<f64, 7, 512> =
//!     plan(&model, &arm, &obstacles, config, Goal::Joint(paper_goal()), paper_start(), 0.01)?;
//! assert_eq!(path.outcome, Outcome::Reached);
//! assert!(path.min_clearance > 0.1); // metres, whole arm
//! # Ok(())
//! # }
//! ```
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod collision;
pub mod control;
pub mod dynamics;
pub mod error;
pub mod field;
pub mod gen3;
pub mod geometry;
pub mod integrate;
pub mod kinematics;
pub mod model;
pub mod motion_guard;
pub mod payload;
pub mod planner;
pub mod plant;
pub mod rk43;
pub mod rosenbrock;
pub mod scalar;
pub mod scene;
mod segment_distance;
pub mod self_collision;
pub mod tracking;
pub mod trajectory;
pub mod trig;
pub mod urdf;

pub use dynamics::*;
pub use error::Error;
pub use kinematics::{ArmData, Pose};
pub use model::{ArmModel, JointDh, JointLimits, LinkInertia};
pub use payload::Payload;
pub use scalar::Real;

/// The README's example, compiled and run as a doctest (`cargo test --doc`).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctest;
