//! Core errors as Python exceptions. The classes live in `eapf/errors.py` (they
//! use multiple inheritance, e.g. `NonFiniteError(InputError)` with
//! `InputError(EapfError, ValueError)`); this module looks them up and raises
//! them with `kind` and `what` set.

use eapf_core::Error;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyModule;

static ERRORS: PyOnceLock<Py<PyModule>> = PyOnceLock::new();

fn class<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
    let module = ERRORS.get_or_try_init(py, || {
        PyModule::import(py, "eapf.errors").map(|m| m.unbind())
    })?;
    module.bind(py).getattr(name)
}

/// Builds an exception of class `name` (from `eapf.errors`) with `message`
/// and the attributes `attrs`.
pub fn raise(name: &str, message: String, attrs: &[(&str, Option<String>)]) -> PyErr {
    Python::attach(|py| {
        let build = || -> PyResult<PyErr> {
            let exc = class(py, name)?.call1((message.clone(),))?;
            for (k, v) in attrs {
                exc.setattr(*k, v.clone())?;
            }
            Ok(PyErr::from_value(exc))
        };
        build().unwrap_or_else(|_| PyValueError::new_err(message.clone()))
    })
}

/// A wrong-shape argument.
pub fn shape(message: String) -> PyErr {
    raise("ShapeError", message, &[])
}

/// A wrong-type argument.
pub fn dtype(message: String) -> PyErr {
    raise("DTypeError", message, &[])
}

/// An out-of-range argument found by the bindings themselves.
pub fn out_of_range(message: String) -> PyErr {
    raise(
        "OutOfRangeError",
        message,
        &[("kind", Some("OutOfRange".into()))],
    )
}

/// A NaN/inf argument found by the bindings themselves.
pub fn non_finite(what: &str) -> PyErr {
    raise(
        "NonFiniteError",
        format!("non-finite value in {what}"),
        &[
            ("kind", Some("NonFinite".into())),
            ("what", Some(what.into())),
        ],
    )
}

/// The Python exception for a core error, the message prefixed by `context`
/// (e.g. the batch row) when given.
pub fn core_in(e: Error, context: Option<&str>) -> PyErr {
    let (class_name, kind, what, link): (&str, &str, Option<&str>, Option<usize>) = match e {
        Error::NonFinite(w) => ("NonFiniteError", "NonFinite", Some(w), None),
        Error::NegativeMass(i) => ("NegativeMassError", "NegativeMass", None, Some(i)),
        Error::InertiaNotPositiveDefinite(i) => {
            ("InertiaError", "InertiaNotPositiveDefinite", None, Some(i))
        }
        Error::OutOfRange(w) => ("OutOfRangeError", "OutOfRange", Some(w), None),
        Error::CapacityExceeded(w) => ("CapacityExceededError", "CapacityExceeded", Some(w), None),
        Error::NotPositiveDefinite => (
            "NotPositiveDefiniteError",
            "NotPositiveDefinite",
            None,
            None,
        ),
        Error::NumericalFailure(w) => ("NumericalFailureError", "NumericalFailure", Some(w), None),
        Error::Infeasible(w) => ("InfeasibleError", "Infeasible", Some(w), None),
        Error::InvalidState(w) => ("InvalidStateError", "InvalidState", Some(w), None),
        // The core's error is non_exhaustive: a future variant still gets the base class.
        _ => ("EapfError", "Other", None, None),
    };
    let message = match context {
        Some(c) => format!("{c}: {e}"),
        None => e.to_string(),
    };
    let mut attrs = vec![
        ("kind", Some(kind.to_string())),
        ("what", what.map(str::to_string)),
    ];
    // A payload at fault (not a link): `link` is None, the message says "payload".
    let link = link.map(|l| (l != eapf_core::payload::PAYLOAD).then_some(l));
    if let Some(l) = link {
        attrs.push(("link", l.map(|l| l.to_string())));
    }
    let err = raise(class_name, message, &attrs);
    if let Some(Some(l)) = link {
        // `link` as an int, not a string.
        Python::attach(|py| {
            let _ = err.value(py).setattr("link", l);
        });
    }
    err
}

/// The Python exception for a core error.
pub fn core(e: Error) -> PyErr {
    core_in(e, None)
}
