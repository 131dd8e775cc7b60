//! `plan_path(..., through=True)` and the `ThroughPath` it returns: the
//! core's through-the-way-points planner (design §12) behind a Python
//! object that samples like a `Path`.

use crate::errors;
use crate::limits::Limits;
use crate::number::number;
use crate::output::{unsigned_zero, unsigned_zeros};
use crate::path::{type_name, AxisLimits};
use crate::samples::Samples;
use jerkplan::motion::MotionLimits;
use jerkplan::through::{plan_through, Through, ThroughPiece};
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyRuntimeError, PyTypeError};
use pyo3::prelude::*;

/// Plans the through path of `points` (`dim` per way point) under `limits`
/// (a `Limits`: every axis under it; an `AxisLimits`: one per axis).
pub fn plan(
    py: Python<'_>,
    points: Vec<f64>,
    dim: usize,
    limits: &Bound<'_, PyAny>,
    shape: jerkplan::Shape,
) -> PyResult<ThroughPath> {
    let mut pieces = vec![ThroughPiece::default(); (points.len() / dim.max(1)).saturating_sub(1)];
    let result = with_motion_limits(limits, |l| {
        plan_through(&points, dim, l, shape, &mut pieces).map(|_| ())
    })?;
    result.map_err(errors::core(py))?;
    Ok(ThroughPath {
        points,
        dim,
        pieces,
        shape,
    })
}

/// Runs `f` under `limits` as the core's motion limits: a `Limits` puts
/// every axis under it, an `AxisLimits` gives one set per axis (through
/// paths and through streams take their limits alike). A `TypeError` for
/// anything else; the core's error, if any, is `f`'s.
pub fn with_motion_limits<R>(
    limits: &Bound<'_, PyAny>,
    f: impl FnOnce(&MotionLimits<'_>) -> Result<R, jerkplan::Error>,
) -> PyResult<Result<R, jerkplan::Error>> {
    if let Ok(l) = limits.cast::<Limits>() {
        Ok(f(&MotionLimits::Same(l.get().inner)))
    } else if let Ok(a) = limits.cast::<AxisLimits>() {
        let a = a.get();
        let (v, acc, j) = a.values();
        Ok(jerkplan::path::AxisLimits::new(v, acc, j)
            .and_then(|axes| f(&MotionLimits::PerAxis(axes))))
    } else {
        Err(PyTypeError::new_err(format!(
            "limits must be a Limits or an AxisLimits, got {}",
            type_name(limits)
        )))
    }
}

/// A path through every way point exactly (returned by
/// ``plan_path(points, limits, through=True)``, design §12): one
/// time-synchronised motion per pair of way points, at rest at both ends,
/// through each interior way point at a chosen velocity and acceleration.
/// It samples like a :class:`Path`.
///
/// >>> import jerkplan as jp
/// >>> lim = jp.AxisLimits(vmax=[1.0, 1.0], amax=[2.0, 2.0], jmax=[10.0, 10.0])
/// >>> path = jp.plan_path([[0, 0], [1, 0.5], [2, 0]], lim, shape="constant-jerk", through=True)
/// >>> bool(path.duration < path.stop_duration)
/// True
/// >>> p, v, a, j = path.at(path.waypoint_times[1])
/// >>> p.tolist()
/// [1.0, 0.5]
/// >>> s = path.sample(0.01)
/// >>> s.p.shape == (len(s), 2), s.p[-1].tolist()
/// (True, [2.0, 0.0])
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct ThroughPath {
    points: Vec<f64>,
    dim: usize,
    pieces: Vec<ThroughPiece>,
    shape: jerkplan::Shape,
}

impl ThroughPath {
    /// The core's view of the owned storage.
    fn view(&self) -> PyResult<Through<'_>> {
        Through::from_planned(&self.points, self.dim, &self.pieces)
            .map_err(|e| PyRuntimeError::new_err(format!("ThroughPath lost its plan: {e}")))
    }
}

#[pymethods]
impl ThroughPath {
    /// Total duration in seconds.
    #[getter]
    fn duration(&self) -> PyResult<f64> {
        Ok(self.view()?.duration())
    }

    /// The duration stopping at every way point takes (never exceeded).
    #[getter]
    fn stop_duration(&self) -> PyResult<f64> {
        Ok(self.view()?.stop_duration())
    }

    /// Number of axes.
    #[getter]
    fn dim(&self) -> usize {
        self.dim
    }

    /// The shape it was planned with, by name.
    #[getter]
    fn shape(&self) -> &'static str {
        self.shape.name()
    }

    /// When the path is at each way point, shape ``(n,)``.
    #[getter]
    fn waypoint_times<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let view = self.view()?;
        let t: Vec<f64> = (0..view.len())
            .map(|i| view.waypoint_time(i).unwrap_or(0.0))
            .collect();
        Ok(PyArray1::from_vec(py, t))
    }

    /// The velocity chosen at each way point, shape ``(n, dim)`` (zero at
    /// both ends).
    #[getter]
    fn waypoint_velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let view = self.view()?;
        let rows: Vec<Vec<f64>> = (0..view.len())
            .map(|i| {
                let mut v = vec![0.0; self.dim];
                view.waypoint_velocity(i, &mut v);
                unsigned_zeros(&mut v);
                v
            })
            .collect();
        PyArray2::from_vec2(py, &rows).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    /// The state ``(p, v, a, j)`` at time ``t``, four numpy arrays of shape
    /// ``(dim,)``; at a way point's time exactly that way point; outside
    /// ``[0, duration]`` the time is clamped. ``t`` must be finite.
    fn at<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'_, PyAny>,
    ) -> PyResult<[Bound<'py, PyArray1<f64>>; 4]> {
        crate::chain::at(py, self.view()?, self.dim, t)
    }

    /// Samples every ``period`` seconds by the core's one rule (as
    /// :meth:`Path.sample`): a :class:`Samples` with ``t`` shaped ``(n,)``
    /// and ``p, v, a, j`` shaped ``(n, dim)``.
    fn sample(&self, py: Python<'_>, period: &Bound<'_, PyAny>) -> PyResult<Samples> {
        crate::chain::sample(py, self.view()?, self.dim, period)
    }

    /// How many samples :meth:`sample` gives for ``period``.
    fn sample_count(&self, py: Python<'_>, period: &Bound<'_, PyAny>) -> PyResult<u64> {
        let period = number(py, period, "period")?;
        self.view()?.sample_count(period).map_err(errors::core(py))
    }

    fn __len__(&self) -> usize {
        self.pieces.len() + 1
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "ThroughPath(waypoints={}, dim={}, shape='{}', duration={})",
            self.pieces.len() + 1,
            self.dim,
            self.shape(),
            errors::repr(py, unsigned_zero(self.duration()?))
        ))
    }
}

/// Adds `ThroughPath` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<ThroughPath>()
}
