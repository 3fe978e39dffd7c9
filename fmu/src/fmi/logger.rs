//! Logging to the importer, the same for both FMI versions: the version's
//! glue hands over a [`Sink`] that calls its callback (FMI 2.0's variadic
//! `fmi2CallbackLogger` with `"%s"`, FMI 3.0's `fmi3LogMessageCallback`);
//! this module decides what is sent.

use super::error::ModelError;
use std::ffi::CStr;

/// Log categories the FMUs declare in `<LogCategories>` (the names
/// recommended by FMI 2.0 §2.2.4 and FMI 3.0 §2.4.5).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Calls and mode changes (verbose)"),
    (
        "logStatusWarning",
        "Model warnings: planning failures after which the model keeps answering",
    ),
    ("logStatusDiscard", "Calls that return Discard"),
    ("logStatusError", "Calls that return Error (always logged)"),
];

/// Severity of a message and of a call's outcome (the numeric values of
/// `fmi2Status` and `fmi3Status`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    /// `OK`.
    Ok = 0,
    /// `Warning`.
    Warning = 1,
    /// `Discard`.
    Discard = 2,
    /// `Error`.
    Error = 3,
    /// `Fatal`.
    Fatal = 4,
}

/// Delivers one message: status, category and text (NUL-terminated). The
/// instance name (FMI 2.0) and environment pointer live in the closure.
pub type Sink = Box<dyn Fn(Status, &CStr, &CStr)>;

/// What the layer logs and where.
pub struct Logger {
    sink: Option<Sink>,
    instance_name: String,
    /// `loggingOn` of the instantiation / `SetDebugLogging`.
    pub(crate) logging_on: bool,
    /// Per entry of [`LOG_CATEGORIES`]: enabled.
    pub(crate) enabled: [bool; 4],
}

impl Logger {
    /// A logger sending to `sink` (`None`: nothing is sent).
    pub fn new(sink: Option<Sink>, instance_name: &str, logging_on: bool) -> Self {
        Self {
            sink,
            instance_name: instance_name.to_string(),
            logging_on,
            enabled: [logging_on; 4],
        }
    }

    /// A logger that drops everything (tests of the safe layer).
    pub fn silent(instance_name: &str) -> Self {
        Self::new(None, instance_name, false)
    }

    /// The instance name.
    pub fn instance_name(&self) -> &str {
        &self.instance_name
    }

    /// Sends `message` with `status` in the category of that status. Errors
    /// are always sent (both standards expect it); warnings, discards and
    /// events only when logging is on and their category enabled.
    pub fn log(&self, status: Status, message: &str) {
        let (idx, category) = match status {
            Status::Error | Status::Fatal => (3, "logStatusError"),
            Status::Discard => (2, "logStatusDiscard"),
            Status::Warning => (1, "logStatusWarning"),
            Status::Ok => (0, "logEvents"),
        };
        let always = matches!(status, Status::Error | Status::Fatal);
        if !(always || self.logging_on && self.enabled[idx]) {
            return;
        }
        if let Some(sink) = &self.sink {
            sink(status, &to_cstring(category), &to_cstring(message));
        }
    }

    /// `SetDebugLogging`: `categories` empty switches all; an unknown
    /// category is an error and changes nothing.
    pub fn set(&mut self, on: bool, categories: &[&str]) -> Result<(), ModelError> {
        let mut enabled = self.enabled;
        if categories.is_empty() {
            enabled = [on; LOG_CATEGORIES.len()];
        } else {
            for c in categories {
                let i = LOG_CATEGORIES
                    .iter()
                    .position(|(n, _)| n == c)
                    .ok_or_else(|| ModelError::new(format!("unknown log category {c:?}")))?;
                enabled[i] = on;
            }
        }
        self.enabled = enabled;
        self.logging_on = on || enabled.iter().any(|e| *e);
        Ok(())
    }

    /// Back to the settings of instantiation (`Reset`).
    pub fn reset(&mut self, logging_on: bool) {
        self.logging_on = logging_on;
        self.enabled = [logging_on; LOG_CATEGORIES.len()];
    }
}

/// A C string of `s` with interior NULs replaced by spaces.
pub fn to_cstring(s: &str) -> std::ffi::CString {
    std::ffi::CString::new(s.replace('\0', " ")).unwrap_or_default()
}
