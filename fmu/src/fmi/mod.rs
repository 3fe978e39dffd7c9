//! The FMI layer, the same for FMI 2.0 ([`crate::fmi2`]) and FMI 3.0
//! ([`crate::fmi3`]): it knows no model. A model library hands it
//! [`ModelEntry`]s (one per [`Model`]) at instantiation; the layer keeps the
//! values, runs the state machines, checks every call, and serialises FMU
//! states. The split of modelica/Reference-FMUs: FMI glue here, physics in
//! the models.
//!
//! - [`variable`]: the declaration of one variable ([`Spec`]) and the typed
//!   handles models use;
//! - [`table`]: the table built from the declarations and its validation;
//! - [`values`]: an instance's values;
//! - [`model`]: the [`Model`] trait and [`ModelEntry`];
//! - [`instance`]: the state machines and every check on a call;
//! - [`state`]: the FMU-state format;
//! - [`logger`]: what is logged to the importer;
//! - [`pointers`]: C arrays as slices (both versions' glue);
//! - [`token`]: GUIDs / instantiation tokens from the XML's content;
//! - [`xml`]: XML helpers, the HTML documentation and the SVG diagram;
//! - [`error`]: the models' error type, `ModelError`.
//!
//! Dependencies between these modules run one way: `variable` ← `table` ←
//! `values` ← `model` ← `instance`, with `state`, `logger`, `error` and
//! `token` below them.

pub mod error;
pub mod instance;
pub mod logger;
pub mod model;
pub mod pointers;
pub mod state;
pub mod table;
pub mod token;
pub mod values;
pub mod variable;
pub mod xml;

pub use error::ModelError;
pub use instance::{Instance, Mode};
pub use logger::{Logger, Status};
pub use model::{DefaultExperiment, FmiVersion, Interface, Model, ModelEntry};
pub use state::{Reader, Writer};
pub use table::{TableBuilder, VarTable};
pub use values::Values;
pub use variable::{Causality, Flag, Initial, Int, Real, Reals, Spec, Variability, Variable};
