//! `plan_path(..., tolerance=δ)` and the `TubePath` it returns: the core's
//! tube planner (design §14) behind a Python object that samples like a
//! `Path` and reports each corner's deviation.

use crate::errors;
use crate::limits::Limits;
use crate::number::number;
use crate::output::unsigned_zero;
use crate::path::{merge_points, merged_indices, type_name, unmerged, warn_merged, AxisLimits};
use crate::samples::Samples;
use jerkplan::path::PathLimits;
use jerkplan::tube::{plan_tube, Tube, TubePiece, TubePieceKind};
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyRuntimeError, PyTypeError};
use pyo3::prelude::*;

/// Plans the tube path of `points` (`dim` per way point) under `limits` (a
/// `Limits`: on the norms; an `AxisLimits`: one per axis) within
/// `tolerance` of the polyline. Consecutive repeated way points are merged
/// into the first of their run, as `plan_path` merges them for paths, with
/// the same `JerkplanWarning`; the core's errors name the caller's index.
/// When every way point is the same, the request gets the core's checks
/// (`jerkplan::tube::validate`) and the path is at rest there.
pub fn plan(
    py: Python<'_>,
    points: Vec<f64>,
    dim: usize,
    limits: &Bound<'_, PyAny>,
    shape: jerkplan::Shape,
    tolerance: f64,
) -> PyResult<TubePath> {
    let n = points.len() / dim.max(1);
    let (source, mut kept) = merge_points(&points, dim);
    let m = source.len();
    let lim = if let Ok(l) = limits.cast::<Limits>() {
        PathLimits::Norm(l.get().inner)
    } else if let Ok(a) = limits.cast::<AxisLimits>() {
        let (v, acc, j) = a.get().values();
        PathLimits::PerAxis(jerkplan::path::AxisLimits::new(v, acc, j).map_err(errors::core(py))?)
    } else {
        return Err(PyTypeError::new_err(format!(
            "limits must be a Limits or an AxisLimits, got {}",
            type_name(limits)
        )));
    };
    let mut pieces = vec![TubePiece::default(); (2 * m).saturating_sub(3).max(1)];
    let stop = if m == 1 && n >= 2 {
        // Every way point equals the first (the counterpart of `Path`'s path
        // at rest): the user's request checked as the planner checks any,
        // with the user's indices; then the view's two way points are that
        // point twice, joined by one line that does not move (no motion, so
        // `Tube::at` gives the end point at rest, duration 0).
        jerkplan::tube::validate(&points, dim, &lim, tolerance).map_err(errors::core(py))?;
        kept.extend_from_within(..);
        0.0
    } else {
        plan_tube(&kept, dim, &lim, shape, tolerance, &mut pieces)
            .map(|t| t.stop_duration())
            .map_err(|e| errors::to_py(py, unmerged(e, &source)))?
    };
    warn_merged(py, "TubePath", &source, n)?;
    Ok(TubePath {
        points: kept,
        given: n,
        source,
        dim,
        pieces,
        shape,
        tolerance,
        stop_duration: stop,
    })
}

/// A path that never leaves the tube of radius ``tolerance`` around the
/// polyline (returned by ``plan_path(points, limits, tolerance=δ)``, design
/// §14): a straight line along every segment and a time-synchronised
/// corner motion at every interior way point, at rest at both ends. It
/// samples like a :class:`Path`; ``corner_deviations`` says how far each
/// corner left the polyline.
///
/// Consecutive repeated way points are merged into the first of their run
/// (with a :class:`JerkplanWarning`, as for a :class:`Path`):
/// :attr:`waypoints` are the planned ones, :attr:`merged_waypoints` lists
/// the merged indices and :attr:`source_indices` maps every planned way
/// point to the caller's. The per-corner arrays are indexed by planned
/// corner: corner ``k`` is around planned way point ``k + 1``, the caller's
/// ``source_indices[k + 1]``. When all way points are equal the path stays
/// at rest at ``points[0]`` (duration 0, no corner).
///
/// >>> import jerkplan as jp
/// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
/// >>> path = jp.plan_path([[0, 0], [1, 0], [1, 1]], lim, shape="constant-jerk", tolerance=0.05)
/// >>> bool(path.duration < path.stop_duration)
/// True
/// >>> bool(path.corner_deviations[0] <= 0.05)
/// True
/// >>> s = path.sample(0.01)
/// >>> s.p.shape == (len(s), 2), s.p[-1].tolist()
/// (True, [1.0, 1.0])
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct TubePath {
    /// The planned (merged) way points; at rest, the one point twice.
    points: Vec<f64>,
    /// How many way points the caller gave.
    given: usize,
    /// The user's index of every planned way point.
    source: Vec<usize>,
    dim: usize,
    pieces: Vec<TubePiece>,
    shape: jerkplan::Shape,
    tolerance: f64,
    stop_duration: f64,
}

impl TubePath {
    /// The core's view of the owned storage.
    fn view(&self) -> PyResult<Tube<'_>> {
        Tube::from_planned(&self.points, self.dim, &self.pieces)
            .map_err(|e| PyRuntimeError::new_err(format!("TubePath lost its plan: {e}")))
    }

    /// One number per corner.
    fn per_corner<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&TubePiece) -> f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let v: Vec<f64> = self.view()?.corners().map(|c| f(c) + 0.0).collect();
        Ok(PyArray1::from_vec(py, v))
    }

    /// Two numbers per corner, shape ``(n - 2, 2)``.
    fn per_corner_pair<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&TubePiece) -> (f64, f64),
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let rows: Vec<Vec<f64>> = self
            .view()?
            .corners()
            .map(|c| {
                let (a, b) = f(c);
                vec![a + 0.0, b + 0.0]
            })
            .collect();
        if rows.is_empty() {
            return Ok(PyArray2::zeros(py, [0, 2], false));
        }
        PyArray2::from_vec2(py, &rows).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }
}

#[pymethods]
impl TubePath {
    /// Total duration in seconds.
    #[getter]
    fn duration(&self) -> PyResult<f64> {
        Ok(self.view()?.duration())
    }

    /// The duration stopping at every way point takes (never exceeded).
    #[getter]
    fn stop_duration(&self) -> f64 {
        self.stop_duration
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
    /// ...     path = jp.plan_path([[0, 0], [1, 0], [1, 0], [1, 1]], lim, tolerance=0.05)
    /// >>> path.merged_waypoints, path.source_indices.tolist(), len(path.waypoints)
    /// ([2], [0, 1, 3], 3)
    /// >>> int(path.source_indices[1:-1][0])  # the caller's way point of corner 0
    /// 1
    #[getter]
    fn merged_waypoints(&self) -> Vec<usize> {
        merged_indices(&self.source, self.given)
    }

    /// For every planned way point (:attr:`waypoints`), the index of the
    /// caller's way point it is, shape ``(n,)``: ``0, 1, ..., n-1`` unless
    /// repeats were merged. ``source_indices[1:-1]`` are the caller's way
    /// points of the corners (the rows of :attr:`corner_deviations` and the
    /// other per-corner arrays).
    #[getter]
    fn source_indices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u64>> {
        crate::path::source_index_array(py, &self.source)
    }

    /// The tube's radius it was planned with.
    #[getter]
    fn tolerance(&self) -> f64 {
        self.tolerance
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

    /// Whether some run of way points is a spline, played by one 1-D
    /// profile (design §14, dense polylines): its pieces between way points
    /// are spline spans (:attr:`spline_segments`), and each corner inside it
    /// is the way point the spline passes through (no time, reach 0, its
    /// speed twice, and the spline's distance from the polyline near it);
    /// where runs meet the path stops, or, at a sharp corner between
    /// straight chains, passes a corner motion at speed (design §14, runs
    /// joined at a sharp corner).
    ///
    /// >>> import numpy as np
    /// >>> import jerkplan as jp
    /// >>> t = np.linspace(0, np.pi / 2, 33)
    /// >>> arc = np.column_stack([np.cos(t), np.sin(t)])
    /// >>> path = jp.plan_path(arc, jp.Limits(1, 2, 10), tolerance=1e-3)
    /// >>> path.spline, bool(path.spline_segments.all()), bool(path.duration < path.stop_duration)
    /// (True, True, True)
    #[getter]
    fn spline(&self) -> PyResult<bool> {
        Ok(self
            .view()?
            .pieces()
            .iter()
            .any(|p| p.kind() == TubePieceKind::Spline))
    }

    /// For every segment, whether its piece is a spline span, shape
    /// ``(n - 1,)`` (else a line along it).
    #[getter]
    fn spline_segments<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let v: Vec<bool> = self
            .view()?
            .pieces()
            .iter()
            .step_by(2)
            .map(|p| p.kind() == TubePieceKind::Spline)
            .collect();
        Ok(PyArray1::from_vec(py, v))
    }

    /// For every segment, how far its piece leaves the polyline, shape
    /// ``(n - 1,)`` (design §14): a line's overshoot past its segment's
    /// ends (``sine`` moves back a little as it leaves rest), exact, plus
    /// how far it is moved sideways; a spline span's distance. 0 for a
    /// line that stays on its segment.
    ///
    /// >>> import jerkplan as jp
    /// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    /// >>> back = jp.plan_path([[0, 0], [1, 0], [0, 0]], lim, shape="sine", tolerance=0.1)
    /// >>> bool(back.corner_deviations[0] == 0 and 0 < back.segment_deviations.max() < 1e-7)
    /// True
    #[getter]
    fn segment_deviations<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let v: Vec<f64> = self
            .view()?
            .pieces()
            .iter()
            .step_by(2)
            .map(|p| p.deviation() + 0.0)
            .collect();
        Ok(PyArray1::from_vec(py, v))
    }

    /// Each interior planned way point's corner: its largest distance from
    /// its two segments (design §14: to round-off), shape ``(n - 2,)`` for ``n``
    /// planned way points (0 where the path stops at the way point; the
    /// caller's way point of row ``k`` is ``source_indices[k + 1]``).
    #[getter]
    fn corner_deviations<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.per_corner(py, TubePiece::deviation)
    }

    /// Each corner's proven bound on that distance between its samples
    /// (never above ``tolerance``), shape ``(n - 2,)``.
    #[getter]
    fn corner_deviation_bounds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.per_corner(py, TubePiece::deviation_bound)
    }

    /// How far before each interior way point, along its incoming segment,
    /// its corner leaves the polyline, shape ``(n - 2,)`` (0: it stops
    /// there); how far after it the corner rejoins it is
    /// ``corner_exit_reaches``, the same but where the planner skewed the
    /// two (design §14).
    #[getter]
    fn corner_reaches<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.per_corner(py, TubePiece::reach)
    }

    /// How far after each interior way point, along its outgoing segment,
    /// its corner rejoins the polyline, shape ``(n - 2,)``: ``corner_reaches``
    /// but at a corner whose exit reach the planner lengthened where a short
    /// segment before caps its entry (design §14, skewed reaches); 0 where
    /// it stops.
    ///
    /// >>> import jerkplan as jp
    /// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    /// >>> path = jp.plan_path([[0, 0], [1, 0], [1, 1]], lim, tolerance=0.05)
    /// >>> bool(0 < path.corner_exit_reaches[0] <= 1)
    /// True
    #[getter]
    fn corner_exit_reaches<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.per_corner(py, TubePiece::exit_reach)
    }

    /// Each corner of turning acceleration's acceleration at its middle
    /// instant, across the turn (along ``u2 - u1`` normalised, the unit
    /// directions of its segments in and out; design §14, constant-jerk
    /// only), shape ``(n - 2,)``; 0 at every other corner.
    ///
    /// >>> import jerkplan as jp
    /// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    /// >>> back = jp.plan_path([[0, 0], [1, 0], [0, 0]], lim, shape="constant-jerk", tolerance=0.1)
    /// >>> bool(0 < back.corner_turn_accelerations[0] <= 2)
    /// True
    #[getter]
    fn corner_turn_accelerations<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.per_corner(py, TubePiece::turn_acceleration)
    }

    /// Each corner's entry and exit speed along its segments, shape
    /// ``(n - 2, 2)``.
    #[getter]
    fn corner_speeds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.per_corner_pair(py, TubePiece::speeds)
    }

    /// How far each corner's incoming and outgoing lines are moved sideways
    /// off their segments, shape ``(n - 2, 2)`` (0: on the polyline; design
    /// §14: a line within the tube, the corners at its ends with it).
    #[getter]
    fn corner_offsets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.per_corner_pair(py, TubePiece::offsets)
    }

    /// When each corner starts and ends, from the path's start, shape
    /// ``(n - 2, 2)`` (start equals end where the path stops at the way
    /// point); the lines fill the time between.
    ///
    /// >>> import jerkplan as jp
    /// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    /// >>> path = jp.plan_path([[0, 0], [1, 0], [1, 1]], lim, tolerance=0.05)
    /// >>> (start, end), = path.corner_times
    /// >>> bool(0 < start < end < path.duration)
    /// True
    #[getter]
    fn corner_times<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.per_corner_pair(py, |c| (c.start(), c.start() + c.duration()))
    }

    /// The state ``(p, v, a, j)`` at time ``t``, four numpy arrays of shape
    /// ``(dim,)``; outside ``[0, duration]`` the time is clamped; at the end
    /// exactly the last way point, at rest. ``t`` must be finite.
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
            "TubePath(waypoints={}, dim={}, shape='{}', tolerance={}, duration={})",
            self.__len__(),
            self.dim,
            self.shape(),
            errors::repr(py, self.tolerance),
            errors::repr(py, unsigned_zero(self.duration()?))
        ))
    }
}

/// Adds `TubePath` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<TubePath>()
}
