//! The pipeline (plan → optimise → track), from the library crate
//! `eapf-pipeline`, re-exported for the programs.

pub use eapf_pipeline::closed_loop::*;
