//! FMI 3.0 over the shared layer ([`crate::fmi`]): the C types, the 75
//! exported `fmi3*` functions of `fmi3Functions.h` (co-simulation and model
//! exchange served, scheduled execution and the features no model uses
//! refused with a logged reason) and the `modelDescription.xml` with its
//! instantiation token.
//!
//! - [`types`]: the C types of `fmi3PlatformTypes.h` / `fmi3FunctionTypes.h`;
//! - [`abi`]: the `extern "C"` functions; the three `fmi3Instantiate*` are
//!   exported by the crate root, which hands the layer its models;
//! - [`xml`]: `modelDescription.xml` from the same variable table as FMI 2.0
//!   (arrays as one variable where their bounds are uniform).

pub mod abi;
pub mod types;
pub mod xml;
