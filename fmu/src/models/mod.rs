//! The models this library serves. Every FMU built from this crate carries
//! the same shared library under its own `modelIdentifier`; instantiation
//! picks the model by GUID (FMI 2.0) or instantiation token (FMI 3.0) from
//! [`registry`], which the crate root hands to the FMI layer.
//!
//! Adding a model: implement [`crate::fmi::Model`] in a new module here (its
//! variables in one `declare_variables!` struct, physics in
//! `instantiate`/`do_step`/`calculate_outputs`, state in `save`/`restore`)
//! and add `ModelEntry::of::<YourModel>()` to [`registry`]. Then run
//! `cargo run -p eapf-fmu --bin write-model-descriptions` and
//! `scripts/build_fmus.sh`.

pub mod controller;
pub mod gen3_closed_loop;
pub mod gen3_controller;
pub mod gen3_plant;

use crate::fmi::{ModelEntry, ModelError};
use std::sync::OnceLock;

/// All models of this library (built once per process).
pub fn registry() -> &'static [ModelEntry] {
    static MODELS: OnceLock<Vec<ModelEntry>> = OnceLock::new();
    MODELS.get_or_init(|| {
        vec![
            ModelEntry::of::<gen3_plant::Gen3Plant>(),
            ModelEntry::of::<gen3_controller::Gen3Controller>(),
            ModelEntry::of::<gen3_closed_loop::Gen3ClosedLoop>(),
        ]
    })
}

// The models' errors from the core, as the layer's `ModelError` (here, in
// the models: the layer itself knows no model error type).
impl From<eapf_core::Error> for ModelError {
    fn from(e: eapf_core::Error) -> Self {
        ModelError::new(e.to_string())
    }
}
