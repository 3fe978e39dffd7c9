//! The paper's pipeline as a library, below the FMUs and the host programs:
//! plan (APF / E-APF, `eapf_core::planner`) → optimise (minimum jerk + λT,
//! `eapf_trajopt`) → track (computed torque) on the simulated Gen3, and the
//! end-effector proximity figures the controller FMU and the native loop
//! both report. `eapf-fmu` and `eapf-sim` build on it; it depends on no
//! program crate (no argument parsing, no random scene generator).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod closed_loop;
pub mod scene;

pub use closed_loop::*;
pub use scene::{clearance, paper_scene, Scene};
