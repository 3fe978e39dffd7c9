//! FMI 2.0 over the shared layer ([`crate::fmi`]): the C types, the 44
//! exported `fmi2*` functions (co-simulation and model exchange) and the
//! `modelDescription.xml` with its GUID.
//!
//! - [`types`]: the C types of `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h`;
//! - [`abi`]: the `extern "C"` functions (pointer checks, `catch_unwind`,
//!   dispatch to [`crate::fmi::Instance`]); `fmi2Instantiate` itself is
//!   exported by the crate root, which hands the layer its models;
//! - [`xml`]: `modelDescription.xml`, the HTML documentation and the SVG
//!   diagram, from the variable table.

pub mod abi;
pub mod types;
pub mod xml;
