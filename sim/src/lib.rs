//! Host-side (std) programs of the project: the paper's scenario, planner
//! variants side by side, the randomised planner benchmark and the closed-loop
//! runs. The library part holds what those programs and the FMUs share.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod evaluate;
pub mod families;
pub mod pipeline;
pub mod scenes;
pub mod variants;
