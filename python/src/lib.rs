//! `eapf._eapf`: the Rust half of the Python package `eapf` (PyO3). The
//! pure-Python half (`python/eapf/`) re-exports it with stubs and docs.
#![forbid(unsafe_code)]

mod arrays;
mod control;
mod dispatch;
mod errors;
mod geometry;
mod model;
mod planner;
mod sim;

use pyo3::prelude::*;

/// The compiled part of `eapf`; import `eapf` instead.
#[pymodule]
fn _eapf(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("MAX_DOF", dispatch::MAX_DOF)?;
    m.add_class::<model::Model>()?;
    m.add_class::<geometry::Obstacle>()?;
    m.add_class::<geometry::ArmCapsules>()?;
    m.add_class::<planner::Planner>()?;
    m.add_class::<planner::StepStatus>()?;
    m.add_class::<planner::StepResult>()?;
    m.add_class::<planner::OutcomeKind>()?;
    m.add_class::<planner::Outcome>()?;
    m.add_class::<planner::PlannedPath>()?;
    m.add_function(wrap_pyfunction!(planner::plan, m)?)?;
    m.add_function(wrap_pyfunction!(planner::planner_preset, m)?)?;
    m.add_function(wrap_pyfunction!(planner::planner_config, m)?)?;
    m.add_function(wrap_pyfunction!(planner::planner_variants, m)?)?;
    m.add_class::<control::Trajectory>()?;
    m.add_class::<control::Solution>()?;
    m.add_class::<control::ComputedTorque>()?;
    m.add_class::<control::Plant>()?;
    m.add_function(wrap_pyfunction!(control::optimise, m)?)?;
    m.add_function(wrap_pyfunction!(control::optimiser_defaults, m)?)?;
    m.add_function(wrap_pyfunction!(control::trajectory_limits_preset, m)?)?;
    m.add_class::<sim::Scene>()?;
    m.add_function(wrap_pyfunction!(sim::paper_scene, m)?)?;
    m.add_function(wrap_pyfunction!(sim::random_scenes, m)?)?;
    m.add_function(wrap_pyfunction!(sim::evaluate_plan, m)?)?;
    m.add_function(wrap_pyfunction!(sim::closed_loop, m)?)?;
    m.add("PLANNER_PRESETS", planner::PRESETS.to_vec())?;
    Ok(())
}
