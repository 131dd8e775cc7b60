//! The core's typed [`jerkplan::Error`] as Python exceptions, one mapping by
//! the kind of error: the message is the core's own (it names the argument,
//! its index and value), passed through unchanged. Bad input is a
//! `ValueError`, an infeasible request an `InfeasibleError` (a
//! `ValueError` carrying the reachable bound), a stream that cannot take a
//! push now a `WindowFullError` or `StoppingError` (`RuntimeError`s).
//! Every exception from the core has the attributes `field` (the
//! argument's name, or `None`) and, for one element of it, `index`.

use jerkplan::Error;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyFloat;

pyo3::create_exception!(
    _jerkplan,
    InfeasibleError,
    PyValueError,
    "The request cannot be met within its distance (design §4).\n\n\
     A subclass of ValueError. Attributes: ``reachable_end_speed`` (the end \
     speed reachable within the distance, nearest to the request), \
     ``needed_distance`` (what the direct velocity ramp v1 → v2 needs) and \
     ``distance`` (``|p2 - p1|``)."
);

pyo3::create_exception!(
    _jerkplan,
    WindowFullError,
    PyRuntimeError,
    "The stream's window is full: ``capacity - 1`` way points are already \
     ahead of the arm (:meth:`Stream.push`).\n\n\
     A subclass of RuntimeError, not ValueError: the point is fine, the \
     stream's state refuses it for now (back-pressure; nothing is dropped). \
     Push it again once the arm has passed a way point (:attr:`Stream.queued` \
     went down). Attribute: ``capacity``."
);

pyo3::create_exception!(
    _jerkplan,
    StoppingError,
    PyRuntimeError,
    "The stream is carrying out :meth:`Stream.stop`: way points are refused \
     until the arm is at rest (:attr:`Stream.status` is ``\"done\"``).\n\n\
     A subclass of RuntimeError, not ValueError: the same point pushed once \
     the stop is over is accepted, and the motion goes on from there."
);

/// Python's `repr` of a float (`nan`, `inf`, `1e-300`), for messages.
pub fn repr(py: Python<'_>, x: f64) -> String {
    PyFloat::new(py, x)
        .repr()
        .map(|s| s.to_string())
        .unwrap_or_else(|_| format!("{x:?}"))
}

/// `ValueError("t must be finite, got nan")`, for the one value the binding
/// checks itself (an evaluation time: the core takes a NaN time as 0, the
/// Python API refuses it).
pub fn require_finite(py: Python<'_>, name: &'static str, x: f64) -> PyResult<()> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(value_error(
            py,
            name,
            format!("{name} must be finite, got {}", repr(py, x)),
        ))
    }
}

/// A `ValueError` about the argument `field` (its `field` attribute set, as
/// [`to_py`] sets it), for what only Python can get wrong: an object of the
/// wrong kind or shape.
pub fn value_error(py: Python<'_>, field: &'static str, message: String) -> PyErr {
    let err = PyValueError::new_err(message);
    match err.value(py).setattr("field", field) {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// `TypeError` for a missing required argument, worded as Python's own.
pub fn missing_argument(function: &str, name: &str) -> PyErr {
    PyTypeError::new_err(format!("{function}() missing required argument '{name}'"))
}

/// A core error as its Python exception, with the core's message.
pub fn to_py(py: Python<'_>, err: Error) -> PyErr {
    let message = err.to_string();
    let (exception, attrs): (PyErr, &[(&str, f64)]) = match err {
        Error::Infeasible {
            needed_distance,
            distance,
            reachable_end_speed,
        } => (
            InfeasibleError::new_err(message),
            &[
                ("needed_distance", needed_distance),
                ("distance", distance),
                ("reachable_end_speed", reachable_end_speed),
            ],
        ),
        Error::WindowFull { .. } => (WindowFullError::new_err(message), &[]),
        Error::Stopping => (StoppingError::new_err(message), &[]),
        _ => (PyValueError::new_err(message), &[]),
    };
    let value = exception.value(py);
    let set = || -> PyResult<()> {
        for (name, x) in attrs {
            value.setattr(*name, *x)?;
        }
        if let Error::WindowFull { capacity } = err {
            value.setattr("capacity", capacity)?;
        }
        value.setattr("field", err.field().map(jerkplan::Field::name))?;
        if let Some(index) = err.index() {
            value.setattr("index", index)?;
        }
        Ok(())
    };
    match set() {
        Ok(()) => exception,
        Err(e) => e,
    }
}

/// `map_err` of every core call: `.map_err(errors::core(py))`.
pub fn core(py: Python<'_>) -> impl Fn(Error) -> PyErr + '_ {
    move |e| to_py(py, e)
}
