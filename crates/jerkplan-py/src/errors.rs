//! The core's typed [`jerkplan::Error`] as Python exceptions: `ValueError`
//! whose message names the argument and its value, and `InfeasibleError`
//! (a `ValueError`) carrying the reachable bound as attributes.

use jerkplan::{Error, Field};
use pyo3::exceptions::{PyTypeError, PyValueError};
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

/// Python's `repr` of a float (`nan`, `inf`, `1e-300`), for messages.
pub fn repr(py: Python<'_>, x: f64) -> String {
    PyFloat::new(py, x)
        .repr()
        .map(|s| s.to_string())
        .unwrap_or_else(|_| format!("{x:?}"))
}

/// `ValueError("{name} must be finite, got nan")` and friends, for values
/// checked in the binding itself (times, periods).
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

/// A `ValueError` about the argument `field`, with its `field` attribute set
/// (as [`to_py`] sets it).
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

/// Translates a core error. `value_of` returns the caller's value of a
/// field, so that every message names the argument *and* its value. The
/// exception's `field` attribute is the argument's name (`None` when the
/// error is about no single argument), for callers that map it back to
/// their own input, as the command line does to a file's fields.
pub fn to_py(py: Python<'_>, err: Error, value_of: impl Fn(Field) -> f64) -> PyErr {
    let r = |x: f64| repr(py, x);
    let (err, field) = match err {
        Error::NotFinite { field } => (
            PyValueError::new_err(format!(
                "{} must be finite, got {}",
                field.name(),
                r(value_of(field))
            )),
            Some(field),
        ),
        Error::NotPositive { field, value } => (
            PyValueError::new_err(format!(
                "{} must be positive, got {}",
                field.name(),
                r(value)
            )),
            Some(field),
        ),
        Error::SpeedAboveLimit {
            field,
            value,
            limit,
        } => (
            PyValueError::new_err(format!(
                "{} = {} exceeds the usable velocity limit {} (its magnitude must be at most that)",
                field.name(),
                r(value),
                r(limit)
            )),
            Some(field),
        ),
        Error::VelocityAwayFromTarget { field, value } => (
            PyValueError::new_err(format!(
                "{} = {} points away from the target (from p1 = {} to p2 = {}); \
                 a segment never reverses",
                field.name(),
                r(value),
                r(value_of(Field::StartPosition)),
                r(value_of(Field::EndPosition))
            )),
            Some(field),
        ),
        Error::Infeasible {
            needed_distance,
            distance,
            reachable_end_speed,
        } => {
            let err = InfeasibleError::new_err(format!(
                "infeasible: going from v1 = {} to v2 = {} needs a distance of {}, \
                 only {} is available; the reachable end speed is {}",
                r(value_of(Field::StartVelocity)),
                r(value_of(Field::EndVelocity)),
                r(needed_distance),
                r(distance),
                r(reachable_end_speed)
            ));
            let attrs = [
                ("needed_distance", needed_distance),
                ("distance", distance),
                ("reachable_end_speed", reachable_end_speed),
            ];
            for (name, x) in attrs {
                if let Err(e) = err.value(py).setattr(name, x) {
                    return e;
                }
            }
            (err, Some(Field::EndVelocity))
        }
        // OutOfRange and any variant added later: the core's own words.
        other => (PyValueError::new_err(other.to_string()), None),
    };
    if let Err(e) = err.value(py).setattr("field", field.map(Field::name)) {
        return e;
    }
    err
}
