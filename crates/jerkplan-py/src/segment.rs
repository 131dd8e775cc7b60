//! `plan_segment` and the `Segment` it returns: the core's segment behind a
//! Python object, its control points and pieces as numpy arrays and plain
//! objects.

use crate::errors;
use crate::limits::Limits;
use crate::number::{number, optional_number};
use crate::output::{unsigned_zero, unsigned_zeros};
use crate::samples::{self, Samples};
use jerkplan::{Case, Shape};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;

/// Plans the fastest jerk-bounded trajectory of a shape's family in one
/// dimension from any start state ``(p1, v1, a1)`` (and, for ``"smooth"``,
/// a start jerk ``j1``) to ``(p2, v2)`` at zero end acceleration (thesis
/// §3.3–3.5; beyond it, design §8: reversals, overshoot and return, a start
/// outside the limits, which is first braked into them).
///
/// Args:
///     p1, p2: start and end position.
///     v1, v2: start and end velocity, signed along the axis; ``|v2|`` at most
///         ``vmax``.
///     a1: start acceleration (signed; keyword-only, so that the thesis's
///         positional ``(p1, p2, v1, v2, limits, shape)`` still works).
///     j1: start jerk (keyword-only); only ``"smooth"`` uses it (it stays jerk-continuous),
///         the other shapes start their first ramp at once.
///     limits: a :class:`Limits` (required).
///     shape: the acceleration template, ``"sine"`` (the thesis's, default),
///         ``"smooth"`` (jerk-continuous) or ``"constant-jerk"``
///         (the seven-phase S-curve, time-optimal).
///     duration: a prescribed duration in seconds (keyword-only; design §9):
///         the segment then ends exactly at it, by a lower cruise speed
///         between its ramps (never by scaling time), or, where the shape
///         cannot end then (Ruckig's blocked intervals), at the next duration
///         it can end at: ``duration_moved`` says so. Below the minimum it
///         raises ``ValueError`` (``field == "duration"``).
///
/// Returns:
///     A :class:`Segment`: the thesis's at most 7 quintics (8 control
///     points) from rest acceleration, up to 13 from any state.
///
/// Raises:
///     ValueError: a NaN or infinite input, a target speed above ``vmax``, an
///         unknown shape; the message names the argument and its value.
///
/// Example (thesis §5.1 limits, mm and s):
///
/// >>> import jerkplan as jp
/// >>> lim = jp.Limits(vmax=444.5, amax=2540.0, jmax=79760.0)
/// >>> seg = jp.plan_segment(0.0, 300.0, limits=lim, shape="sine")
/// >>> seg.case
/// 'reaches-amax-and-vmax'
/// >>> round(seg.duration, 4)
/// 0.9
/// >>> p, v, a, j = seg.at(seg.duration)
/// >>> p, v
/// (300.0, 0.0)
/// >>> s = seg.sample(0.001)
/// >>> bool(abs(s.v).max() <= lim.vmax)
/// True
/// >>> back = jp.plan_segment(0.0, 10.0, v1=-400.0, a1=-1000.0, limits=lim)
/// >>> back.case, back.at(back.duration)[0]
/// ('reverses', 10.0)
/// >>> slow = jp.plan_segment(0.0, 300.0, limits=lim, duration=2.0)
/// >>> slow.duration, slow.duration_moved, slow.at(2.0)[:2]
/// (2.0, False, (300.0, 0.0))
#[pyfunction]
#[pyo3(
    signature = (p1, p2, v1 = None, v2 = None, limits = None, shape = "sine", *, a1 = None, j1 = None, duration = None),
    text_signature = "(p1, p2, v1=0.0, v2=0.0, limits=None, shape=\"sine\", *, a1=0.0, j1=0.0, duration=None)"
)]
#[allow(clippy::too_many_arguments)]
pub fn plan_segment(
    py: Python<'_>,
    p1: &Bound<'_, PyAny>,
    p2: &Bound<'_, PyAny>,
    v1: Option<&Bound<'_, PyAny>>,
    v2: Option<&Bound<'_, PyAny>>,
    limits: Option<PyRef<'_, Limits>>,
    shape: &str,
    a1: Option<&Bound<'_, PyAny>>,
    j1: Option<&Bound<'_, PyAny>>,
    duration: Option<&Bound<'_, PyAny>>,
) -> PyResult<Segment> {
    let p1 = number(py, p1, "p1")?;
    let p2 = number(py, p2, "p2")?;
    let v1 = optional_number(py, v1, "v1")?.unwrap_or(0.0);
    let v2 = optional_number(py, v2, "v2")?.unwrap_or(0.0);
    let a1 = optional_number(py, a1, "a1")?.unwrap_or(0.0);
    let j1 = optional_number(py, j1, "j1")?.unwrap_or(0.0);
    let duration = optional_number(py, duration, "duration")?;
    let limits = limits
        .map(|l| l.inner)
        .ok_or_else(|| errors::missing_argument("plan_segment", "limits"))?;
    let shape = parse_shape(py, shape)?;
    plan(py, [p1, p2, v1, v2, a1, j1], duration, limits, shape)
}

/// Plans the request `[p1, p2, v1, v2, a1, j1]` and prescribed duration
/// (kept for pickling): the one place `plan_segment` and `_restore_segment`
/// call the core.
fn plan(
    py: Python<'_>,
    request: [f64; 6],
    duration: Option<f64>,
    limits: jerkplan::Limits,
    shape: Shape,
) -> PyResult<Segment> {
    let [p1, p2, v1, v2, a1, j1] = request;
    let start = jerkplan::State {
        p: p1,
        v: v1,
        a: a1,
        j: j1,
    };
    match duration {
        None => jerkplan::plan_segment_from(&start, p2, v2, &limits, shape),
        Some(t) => jerkplan::plan_segment_timed(&start, p2, v2, &limits, shape, t),
    }
    .map(|inner| Segment {
        inner,
        limits,
        request,
    })
    .map_err(errors::core(py))
}

/// `Shape::from_name`, or a `ValueError` listing the names.
pub fn parse_shape(py: Python<'_>, name: &str) -> PyResult<Shape> {
    Shape::from_name(name).ok_or_else(|| {
        let names: Vec<String> = Shape::ALL
            .iter()
            .map(|s| format!("'{}'", s.name()))
            .collect();
        errors::value_error(
            py,
            "shape",
            format!("shape must be one of {}, got '{name}'", names.join(", ")),
        )
    })
}

/// A planned one-dimensional segment (returned by :func:`plan_segment`).
///
/// >>> import jerkplan as jp
/// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
/// >>> seg = jp.plan_segment(0.0, 3.0, limits=lim, shape="constant-jerk")
/// >>> seg.control_points.shape[1]
/// 4
/// >>> [p.kind for p in seg.pieces][:2]
/// ['acceleration-ramp-up', 'acceleration-cruise']
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct Segment {
    inner: jerkplan::Segment,
    limits: jerkplan::Limits,
    /// `p1, p2, v1, v2` as given: pickling re-plans from them (the planner
    /// is deterministic, so the copy is bit-identical).
    request: [f64; 6],
}

#[pymethods]
impl Segment {
    /// Total duration in seconds.
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.duration()
    }

    /// The ``duration`` it was asked for (``None``: time-optimal).
    #[getter]
    fn requested_duration(&self) -> Option<f64> {
        self.inner.requested_duration()
    }

    /// Whether it ends later than the ``duration`` asked for, which the
    /// shape cannot end at (a blocked interval, design §9): it then ends at
    /// the next duration it can.
    #[getter]
    fn duration_moved(&self) -> bool {
        self.inner.duration_moved()
    }

    /// The control points as a numpy array of shape ``(n, 4)``, columns
    /// ``t, p, v, a``; ``2 <= n <= 8``; the first and last rows are the way
    /// points exactly.
    #[getter]
    fn control_points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let cps = self.inner.control_points();
        let mut flat: Vec<f64> = cps.iter().flat_map(|c| [c.t, c.p, c.v, c.a]).collect();
        unsigned_zeros(&mut flat);
        PyArray1::from_vec(py, flat).reshape([cps.len(), 4])
    }

    /// The quintic pieces in time order, each a :class:`Piece`.
    #[getter]
    fn pieces(&self) -> Vec<Piece> {
        // An empty segment's one zero-length piece does nothing: "empty".
        let empty = self.inner.case() == Case::Empty;
        self.inner
            .pieces()
            .iter()
            .zip(self.inner.phases())
            .map(|(q, phase)| Piece {
                kind: if empty {
                    Case::Empty.name()
                } else {
                    phase.name()
                },
                start: q.t0,
                end: q.t0 + q.duration,
                coefficients: q.coefficients,
            })
            .collect()
    }

    /// Which limits the segment reaches: ``"reaches-amax-and-vmax"``,
    /// ``"reaches-vmax"``, ``"reaches-amax"``, ``"reaches-neither"``,
    /// ``"linear"`` (one constant-velocity piece) or ``"empty"``.
    #[getter]
    fn case(&self) -> &'static str {
        self.inner.case().name()
    }

    /// The peak velocity (signed): the exact root of S(v) = D (design §4).
    #[getter]
    fn peak_velocity(&self) -> f64 {
        self.inner.peak_velocity()
    }

    /// The shape it was planned with, by name.
    #[getter]
    fn shape(&self) -> &'static str {
        self.inner.shape().name()
    }

    /// The limits it was planned under.
    #[getter]
    fn limits(&self) -> Limits {
        Limits { inner: self.limits }
    }

    /// The state ``(p, v, a, j)`` at time ``t`` (seconds from the start).
    ///
    /// Outside ``[0, duration]`` the time is clamped: the way point with its
    /// velocity, zero acceleration and jerk. ``t`` must be finite.
    ///
    /// >>> import jerkplan as jp
    /// >>> seg = jp.plan_segment(0, 1, limits=jp.Limits(1, 1, 1), shape="smooth")
    /// >>> seg.at(-5.0)
    /// (0.0, 0.0, 0.0, 0.0)
    fn at(&self, py: Python<'_>, t: &Bound<'_, PyAny>) -> PyResult<(f64, f64, f64, f64)> {
        let t = number(py, t, "t")?;
        errors::require_finite(py, "t", t)?;
        let s = self.inner.at(t);
        Ok((
            unsigned_zero(s.p),
            unsigned_zero(s.v),
            unsigned_zero(s.a),
            unsigned_zero(s.j),
        ))
    }

    /// Samples every ``period`` seconds by the core's one rule: ``t =
    /// k*period`` for every ``k*period < duration - eps*period`` (``eps`` =
    /// 1e-9), then ``t = duration`` exactly; so ``duration / 10`` gives 11
    /// samples. The arrays are built in the core (one allocation each,
    /// filled in Rust with the GIL released). A call returns at most
    /// ``MAX_SAMPLE_VALUES`` numbers (5 per sample here); beyond that it
    /// raises ``ValueError`` saying the count and the cap.
    ///
    /// >>> import jerkplan as jp
    /// >>> seg = jp.plan_segment(0, 1, limits=jp.Limits(1, 1, 1))
    /// >>> s = seg.sample(0.01)
    /// >>> float(s.t[1]), bool(s.t[-1] == seg.duration), len(s) == seg.sample_count(0.01)
    /// (0.01, True, True)
    /// >>> len(seg.sample(seg.duration / 10))
    /// 11
    fn sample(&self, py: Python<'_>, period: &Bound<'_, PyAny>) -> PyResult<Samples> {
        samples::sample(py, &self.inner, number(py, period, "period")?)
    }

    /// How many samples :meth:`sample` gives for ``period`` (the core's
    /// count; :meth:`sample` refuses beyond its cap).
    fn sample_count(&self, py: Python<'_>, period: &Bound<'_, PyAny>) -> PyResult<u64> {
        let period = number(py, period, "period")?;
        self.inner.sample_count(period).map_err(errors::core(py))
    }

    /// Pickling (and ``copy``): re-planned from the request, which gives
    /// a bit-identical segment (the planner is deterministic).
    ///
    /// >>> import copy, pickle, jerkplan as jp
    /// >>> seg = jp.plan_segment(0.0, 3.0, limits=jp.Limits(1.0, 2.0, 10.0))
    /// >>> again = pickle.loads(pickle.dumps(seg))
    /// >>> again.duration == seg.duration, copy.deepcopy(seg).case == seg.case
    /// (True, True)
    fn __reduce__(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let [p1, p2, v1, v2, a1, j1] = self.request;
        let duration = self.inner.requested_duration();
        let f = py
            .import("jerkplan._jerkplan")?
            .getattr("_restore_segment")?
            .unbind();
        let limits = Py::new(py, Limits { inner: self.limits })?;
        let args = (p1, p2, v1, v2, a1, j1, limits, self.shape(), duration).into_pyobject(py)?;
        Ok((f, args.into_any().unbind()))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let cps = self.inner.control_points();
        let (first, last) = (cps.first().copied(), cps.last().copied());
        let (first, last) = (first.unwrap_or_default(), last.unwrap_or_default());
        format!(
            "Segment(shape='{}', case='{}', p1={}, p2={}, v1={}, v2={}, duration={})",
            self.shape(),
            self.case(),
            errors::repr(py, first.p),
            errors::repr(py, last.p),
            errors::repr(py, first.v),
            errors::repr(py, last.v),
            errors::repr(py, self.duration())
        )
    }
}

/// One quintic piece of a :class:`Segment`.
///
/// ``kind`` is ``"acceleration-ramp-up"`` (|a| rises from 0),
/// ``"acceleration-cruise"`` (constant acceleration),
/// ``"acceleration-ramp-down"`` (|a| falls to 0), ``"velocity-cruise"``
/// (constant velocity) or ``"empty"``. ``start`` and ``end`` are times from
/// the segment's start; ``coefficients`` are b0..b5 of
/// ``p(tau) = b0 + b1*tau + ... + b5*tau**5`` in local time ``tau = t - start``.
#[pyclass(frozen, get_all, module = "jerkplan._jerkplan")]
#[derive(Clone)]
pub struct Piece {
    kind: &'static str,
    start: f64,
    end: f64,
    coefficients: [f64; 6],
}

#[pymethods]
impl Piece {
    /// ``end - start``.
    #[getter]
    fn duration(&self) -> f64 {
        self.end - self.start
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Piece(kind='{}', start={}, end={})",
            self.kind,
            errors::repr(py, self.start),
            errors::repr(py, self.end)
        )
    }
}

/// Re-plans a pickled :class:`Segment` (its ``__reduce__``): every argument
/// of :func:`plan_segment` by position, the start acceleration and jerk and
/// the prescribed duration included.
#[pyfunction]
#[pyo3(signature = (p1, p2, v1, v2, a1, j1, limits, shape, duration = None))]
#[allow(clippy::too_many_arguments)]
pub fn _restore_segment(
    py: Python<'_>,
    p1: f64,
    p2: f64,
    v1: f64,
    v2: f64,
    a1: f64,
    j1: f64,
    limits: PyRef<'_, Limits>,
    shape: &str,
    duration: Option<f64>,
) -> PyResult<Segment> {
    let limits = limits.inner;
    let shape = parse_shape(py, shape)?;
    plan(py, [p1, p2, v1, v2, a1, j1], duration, limits, shape)
}
