//! The output boundary: numbers handed to Python have no negative zero.
//!
//! A planned rest or a symmetric piece can come out as `-0.0` (a product of
//! a zero with a negative coefficient); it equals `0.0` but prints as `-0.`
//! in numpy and as `-0.0` in CSV and JSON, which reads as a sign error.
//! `x + 0.0` is `+0.0` for both zeros in round-to-nearest (IEEE 754 §6.3)
//! and `x` for every other value, NaN and infinities included: nothing else
//! changes, bit for bit.

/// `x` with `-0.0` as `+0.0`.
///
/// ```ignore
/// assert!(unsigned_zero(-0.0).is_sign_positive());
/// ```
#[inline]
pub fn unsigned_zero(x: f64) -> f64 {
    x + 0.0
}

/// [`unsigned_zero`] of every element, in place.
pub fn unsigned_zeros(x: &mut [f64]) {
    for v in x {
        *v = unsigned_zero(*v);
    }
}

pyo3::create_exception!(
    _jerkplan,
    JerkplanWarning,
    pyo3::exceptions::PyUserWarning,
    "A value the caller gave was changed or ignored by the planner (a \
     ``UserWarning``): consecutive repeated way points merged, a speed \
     requested at a path's first or last way point ignored (a path starts \
     and ends at rest), a tightness clamped to half of an adjacent line. \
     The returned object's fields give the values used \
     (``Path.effective_tightness``, ``Path.speeds``, ``Path.merged_waypoints``). \
     Silence it with ``warnings.simplefilter(\"ignore\", jerkplan.JerkplanWarning)``."
);

/// Emits a [`JerkplanWarning`] (raises instead when warnings are errors).
pub fn warn(py: pyo3::Python<'_>, message: &str) -> pyo3::PyResult<()> {
    let category = py.get_type::<JerkplanWarning>();
    let text = std::ffi::CString::new(message).unwrap_or_default();
    pyo3::PyErr::warn(py, &category, &text, 1)
}
