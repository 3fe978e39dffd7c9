//! The one error type a model hands to the layer.

use std::fmt;

/// Why a model refused a call. The layer logs the message (`"<function>:
/// <message>"`) and returns `fmi2Error` / `fmi3Error`; it never inspects the
/// text. Models turn their own error types into it (the layer knows none of
/// them).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelError(pub String);

impl ModelError {
    /// An error with `msg`.
    pub fn new(msg: impl Into<String>) -> Self {
        Self(msg.into())
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

impl From<String> for ModelError {
    fn from(msg: String) -> Self {
        Self(msg)
    }
}
