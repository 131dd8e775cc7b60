//! `plan_path(..., through=True)` and the `ThroughPath` it returns: the
//! core's through-the-way-points planner (design §12) behind a Python
//! object that samples like a `Path`.

use crate::errors;
use crate::limits::Limits;
use crate::number::number;
use crate::output::{unsigned_zero, unsigned_zeros};
use crate::path::{merge_points, merged_indices, type_name, unmerged, warn_merged, AxisLimits};
use crate::samples::Samples;
use jerkplan::motion::MotionLimits;
use jerkplan::through::{plan_through, plan_through_norm, Through, ThroughPiece};
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyRuntimeError, PyTypeError};
use pyo3::prelude::*;

/// The limits of a through path or stream as the caller gave them: a
/// `Limits` bounds the norms `|v|`, `|a|`, `|j|` (as for every other
/// mode), an `AxisLimits` each axis on its own.
pub enum ThroughLimits {
    /// On the Euclidean norms.
    Norm(jerkplan::Limits),
    /// One set per axis (the arrays of an `AxisLimits`).
    PerAxis(AxisLimits),
}

impl ThroughLimits {
    /// `limits` read as a `Limits` or an `AxisLimits`; a `TypeError` for
    /// anything else.
    pub fn extract(limits: &Bound<'_, PyAny>) -> PyResult<ThroughLimits> {
        if let Ok(l) = limits.cast::<Limits>() {
            Ok(ThroughLimits::Norm(l.get().inner))
        } else if let Ok(a) = limits.cast::<AxisLimits>() {
            Ok(ThroughLimits::PerAxis(a.get().clone()))
        } else {
            Err(PyTypeError::new_err(format!(
                "limits must be a Limits or an AxisLimits, got {}",
                type_name(limits)
            )))
        }
    }
}

/// Runs `f` under per-axis `limits` as the core's motion limits.
pub fn with_axis_limits<R>(
    limits: &AxisLimits,
    f: impl FnOnce(&MotionLimits<'_>) -> Result<R, jerkplan::Error>,
) -> Result<R, jerkplan::Error> {
    let (v, acc, j) = limits.values();
    jerkplan::path::AxisLimits::new(v, acc, j).and_then(|axes| f(&MotionLimits::PerAxis(axes)))
}

/// Plans the through path of `points` (`dim` per way point) under `limits`
/// (a `Limits`: on the norms, `plan_through_norm`; an `AxisLimits`: one per
/// axis, `plan_through`), with the GIL released. Consecutive repeated way
/// points are merged into the first of their run, as `plan_path` merges
/// them for paths and tube paths, with the same `JerkplanWarning`; the
/// core's errors name the caller's index. When every way point is the
/// same, the planned path is that point twice: at rest, duration 0.
pub fn plan(
    py: Python<'_>,
    points: Vec<f64>,
    dim: usize,
    limits: &Bound<'_, PyAny>,
    shape: jerkplan::Shape,
) -> PyResult<ThroughPath> {
    let lim = ThroughLimits::extract(limits)?;
    let n = points.len() / dim.max(1);
    let (source, mut kept) = merge_points(&points, dim);
    if source.len() == 1 && n >= 2 {
        // All equal: one segment that does not move (the core checks the
        // request as any other).
        kept.extend_from_within(..);
    }
    let mut pieces = vec![ThroughPiece::default(); (kept.len() / dim.max(1)).saturating_sub(1)];
    let result = py.detach(|| match &lim {
        ThroughLimits::Norm(l) => plan_through_norm(&kept, dim, l, shape, &mut pieces).map(|_| ()),
        ThroughLimits::PerAxis(a) => with_axis_limits(a, |l| {
            plan_through(&kept, dim, l, shape, &mut pieces).map(|_| ())
        }),
    });
    result.map_err(|e| errors::to_py(py, unmerged(e, &source)))?;
    warn_merged(py, "ThroughPath", &source, n)?;
    Ok(ThroughPath {
        points: kept,
        given: n,
        source,
        dim,
        pieces,
        shape,
    })
}

/// A path through every way point exactly (returned by
/// ``plan_path(points, limits, through=True)``, design §12): one
/// time-synchronised motion per pair of way points, at rest at both ends,
/// through each interior way point at a chosen velocity and acceleration.
/// It samples like a :class:`Path`. Under a :class:`Limits` it keeps the
/// norms ``|v|``, ``|a|``, ``|j|`` within them; under an
/// :class:`AxisLimits` each axis within its own.
///
/// Consecutive repeated way points are merged into the first of their run
/// (with a :class:`JerkplanWarning`, as for a :class:`Path`):
/// :attr:`waypoints` are the planned ones, :attr:`merged_waypoints` lists
/// the merged indices and :attr:`source_indices` maps every planned way
/// point to the caller's; the per-way-point arrays are indexed by planned
/// way point. When all way points are equal the path stays at rest at
/// ``points[0]`` (duration 0).
///
/// >>> import jerkplan as jp
/// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
/// >>> path = jp.plan_path([[0, 0], [1, 0.5], [2, 0]], lim, shape="constant-jerk", through=True)
/// >>> bool(path.duration < path.stop_duration)
/// True
/// >>> p, v, a, j = path.at(path.waypoint_times[1])
/// >>> p.tolist()
/// [1.0, 0.5]
/// >>> s = path.sample(0.01)
/// >>> s.p.shape == (len(s), 2), s.p[-1].tolist()
/// (True, [2.0, 0.0])
/// >>> bool((s.v ** 2).sum(axis=1).max() <= 1.0 + 1e-9)
/// True
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct ThroughPath {
    /// The planned (merged) way points; at rest, the one point twice.
    points: Vec<f64>,
    /// How many way points the caller gave.
    given: usize,
    /// The user's index of every planned way point.
    source: Vec<usize>,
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

    /// The planned way points (consecutive repeats merged), a numpy array
    /// of shape ``(n, dim)``.
    #[getter]
    fn waypoints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        crate::path::planned_waypoints(py, &self.points, self.dim, self.source.len())
    }

    /// The user's indices of the way points merged into the one before
    /// them (consecutive repeats), a list, empty when none were.
    ///
    /// >>> import warnings, jerkplan as jp
    /// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    /// >>> with warnings.catch_warnings():
    /// ...     warnings.simplefilter("ignore", jp.JerkplanWarning)
    /// ...     path = jp.plan_path([[0, 0], [1, 0], [1, 0], [1, 1]], lim, through=True)
    /// >>> path.merged_waypoints, path.source_indices.tolist(), len(path.waypoints)
    /// ([2], [0, 1, 3], 3)
    #[getter]
    fn merged_waypoints(&self) -> Vec<usize> {
        merged_indices(&self.source, self.given)
    }

    /// For every planned way point (:attr:`waypoints`), the index of the
    /// caller's way point it is, shape ``(n,)``: ``0, 1, ..., n-1`` unless
    /// repeats were merged (row ``i`` of :attr:`waypoint_times` and
    /// :attr:`waypoint_velocities` is the caller's ``source_indices[i]``).
    #[getter]
    fn source_indices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u64>> {
        crate::path::source_index_array(py, &self.source)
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

    /// When the path is at each planned way point, shape ``(n,)``.
    #[getter]
    fn waypoint_times<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let view = self.view()?;
        let t: Vec<f64> = (0..self.source.len())
            .map(|i| view.waypoint_time(i).unwrap_or(0.0))
            .collect();
        Ok(PyArray1::from_vec(py, t))
    }

    /// The velocity chosen at each way point, shape ``(n, dim)`` (zero at
    /// both ends).
    #[getter]
    fn waypoint_velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let view = self.view()?;
        let rows: Vec<Vec<f64>> = (0..self.source.len())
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

    /// The number of planned way points (repeats merged).
    fn __len__(&self) -> usize {
        self.source.len()
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "ThroughPath(waypoints={}, dim={}, shape='{}', duration={})",
            self.__len__(),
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
