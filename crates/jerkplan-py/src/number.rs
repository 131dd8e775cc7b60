//! Numeric arguments, converted one way everywhere: a Python number (or a
//! numpy scalar) as `f64`, an `int` too large for a double (beyond
//! 1.8e308, e.g. `10**400`) a `ValueError` naming the argument, anything
//! else a `TypeError` naming it. Without this, PyO3's conversion raised
//! `OverflowError` in one function, numpy "an array of object" in another
//! and "must be a number" in a third (issue 11, item 4).

use crate::errors;
use pyo3::exceptions::{PyOverflowError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyInt, PyString};

/// At most this many characters of a huge number are quoted in a message.
const QUOTED_DIGITS: usize = 24;

/// `repr(obj)`, shortened to its first digits and its length for a huge
/// `int` (`10**400` is `1000000000000000000000…(401 digits)`).
pub fn quote(obj: &Bound<'_, PyAny>) -> String {
    let text = obj.repr().map_or_else(|_| "?".into(), |r| r.to_string());
    if text.chars().count() <= QUOTED_DIGITS + 8 {
        return text;
    }
    let head: String = text.chars().take(QUOTED_DIGITS).collect();
    format!("{head}…({} digits)", text.trim_start_matches('-').len())
}

/// The `ValueError` for a number too large for a double.
/// `what` is how the message names it (`point[2]`), `field` the argument.
pub fn too_large(py: Python<'_>, field: &'static str, what: &str, obj: &Bound<'_, PyAny>) -> PyErr {
    errors::value_error(
        py,
        field,
        format!(
            "{what} = {} is out of range: a double holds at most 1.8e308 in magnitude",
            quote(obj)
        ),
    )
}

/// A real number: Python `float`, `int` (within a double's range), `bool`,
/// numpy scalars, anything with `__float__` (not text).
pub fn number(py: Python<'_>, obj: &Bound<'_, PyAny>, name: &'static str) -> PyResult<f64> {
    if obj.is_instance_of::<PyString>() {
        return Err(not_a_number(name, obj));
    }
    match obj.extract::<f64>() {
        Ok(x) => Ok(x),
        Err(e) if e.is_instance_of::<PyOverflowError>(py) => Err(too_large(py, name, name, obj)),
        Err(_) => Err(not_a_number(name, obj)),
    }
}

/// `None` or a number.
pub fn optional_number(
    py: Python<'_>,
    obj: Option<&Bound<'_, PyAny>>,
    name: &'static str,
) -> PyResult<Option<f64>> {
    match obj {
        Some(o) if !o.is_none() => number(py, o, name).map(Some),
        _ => Ok(None),
    }
}

/// A whole number as `i64`; one beyond `i64` is a `ValueError` naming the
/// argument (callers then check their own range).
pub fn integer(py: Python<'_>, obj: &Bound<'_, PyAny>, name: &'static str) -> PyResult<i64> {
    if !obj.is_instance_of::<PyInt>() && obj.call_method0("__index__").is_err() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be an integer, got {}",
            crate::path::type_name(obj)
        )));
    }
    match obj.extract::<i64>() {
        Ok(x) => Ok(x),
        Err(e) if e.is_instance_of::<PyOverflowError>(py) => Err(errors::value_error(
            py,
            name,
            format!("{name} = {} is out of range", quote(obj)),
        )),
        Err(e) => Err(e),
    }
}

fn not_a_number(name: &str, obj: &Bound<'_, PyAny>) -> PyErr {
    PyTypeError::new_err(format!(
        "{name} must be a number, got {}",
        crate::path::type_name(obj)
    ))
}
