//! `Limits`: the core's validated limits as an immutable Python object.

use crate::errors;
use crate::number::number;
use pyo3::prelude::*;

/// Velocity, acceleration and jerk limits, all finite and > 0.
///
/// Validated once, here, by the core: a ``ValueError`` names the offending
/// limit and its value; also when a limit is outside the range the planner
/// can plan with given the ones before it (``vmax``, then ``amax``, then
/// ``jmax``; every derived quantity such as ``amax**2/jmax`` and
/// ``jmax**3/amax**2`` within 1e-100 to 1e100), with that range.
///
/// >>> import jerkplan as jp
/// >>> lim = jp.Limits(vmax=444.5, amax=2540.0, jmax=79760.0)
/// >>> lim.vmax
/// 444.5
/// >>> jp.Limits(vmax=1.0, amax=-2.0, jmax=3.0)
/// Traceback (most recent call last):
///     ...
/// ValueError: amax must be positive, got -2.0
/// >>> jp.Limits(1, 2, jmax=1e150)
/// Traceback (most recent call last):
///     ...
/// ValueError: jmax = 1e150 is outside the range the planner can plan with, [7.368062997280773e-34, 3.419951893353394e33] with the limits before it
#[pyclass(frozen, eq, module = "jerkplan._jerkplan")]
#[derive(Clone, Copy, PartialEq)]
pub struct Limits {
    pub inner: jerkplan::Limits,
}

#[pymethods]
impl Limits {
    #[new]
    #[pyo3(signature = (vmax, amax, jmax))]
    fn new(
        py: Python<'_>,
        vmax: &Bound<'_, PyAny>,
        amax: &Bound<'_, PyAny>,
        jmax: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let vmax = number(py, vmax, "vmax")?;
        let amax = number(py, amax, "amax")?;
        let jmax = number(py, jmax, "jmax")?;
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
