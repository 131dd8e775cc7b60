//! `Limits`: the core's validated limits as an immutable Python object.

use crate::errors;
use pyo3::prelude::*;

/// Velocity, acceleration and jerk limits, all finite and > 0.
///
/// Validated once, here; a ``ValueError`` names the offending limit and its
/// value.
///
/// >>> import jerkplan as jp
/// >>> lim = jp.Limits(vmax=444.5, amax=2540.0, jmax=79760.0)
/// >>> lim.vmax
/// 444.5
/// >>> jp.Limits(vmax=1.0, amax=-2.0, jmax=3.0)
/// Traceback (most recent call last):
///     ...
/// ValueError: amax must be positive, got -2.0
#[pyclass(frozen, eq, module = "jerkplan._jerkplan")]
#[derive(Clone, Copy, PartialEq)]
pub struct Limits {
    pub inner: jerkplan::Limits,
}

#[pymethods]
impl Limits {
    #[new]
    #[pyo3(signature = (vmax, amax, jmax))]
    fn new(py: Python<'_>, vmax: f64, amax: f64, jmax: f64) -> PyResult<Self> {
        jerkplan::Limits::new(vmax, amax, jmax)
            .map(|inner| Limits { inner })
            .map_err(errors::core(py))
    }

    /// The velocity limit.
    #[getter]
    fn vmax(&self) -> f64 {
        self.inner.max_velocity()
    }

    /// The acceleration limit.
    #[getter]
    fn amax(&self) -> f64 {
        self.inner.max_acceleration()
    }

    /// The jerk limit.
    #[getter]
    fn jmax(&self) -> f64 {
        self.inner.max_jerk()
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Limits(vmax={}, amax={}, jmax={})",
            errors::repr(py, self.vmax()),
            errors::repr(py, self.amax()),
            errors::repr(py, self.jmax())
        )
    }

    fn __getnewargs__(&self) -> (f64, f64, f64) {
        (self.vmax(), self.amax(), self.jmax())
    }
}
