//! `TubeStream`: the core's tolerance-mode stream (design §15) behind a
//! Python object that streams like a `Stream`: way points pushed while
//! moving, the motion inside the tube of radius `tolerance` around them,
//! one set-point per period out.

use crate::errors;
use crate::limits::Limits;
use crate::number::{integer, number};
use crate::path::numbers;
use crate::path::{type_name, AxisLimits};
use crate::samples::{self, Columns, Samples, MAX_SAMPLE_VALUES};
use crate::segment::parse_shape;
use crate::stream::{SetPoint, MAX_STREAM_CAPACITY};
use jerkplan::motion::MAX_AXES;
use jerkplan::path::PathLimits;
use jerkplan::stream::tube::TubeStream as CoreStream;
use jerkplan::stream::{PushOutcome, Status};
use jerkplan::tube::TubePiece;
use jerkplan::Shape;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

/// A streaming planner inside a tolerance tube (design §15): ``Stream``'s
/// sibling for ``plan_path(..., tolerance=δ)``. Each push re-plans the
/// line into the previous last way point (from the arm's state at the
/// next tick if it is on it), picks that way point's corner from the
/// start grid of design §14 (the fastest inside the tube), and ends at rest at
/// the new way point. The motion never leaves the tube of radius
/// ``tolerance`` around the polyline of the way points pushed. Pushed every
/// way point before the first :meth:`next`, it plays the bounded rule's
/// offline plan exactly (design §15 says how far that is from
/// ``plan_path(..., tolerance=δ)``).
///
/// ``limits``: a :class:`Limits` (on the norms of v, a, j) or an
/// :class:`AxisLimits` (one per axis); ``capacity``: way points that may
/// be ahead of the arm (1 to ``MAX_STREAM_CAPACITY``, default 16).
///
/// >>> import jerkplan as jp
/// >>> s = jp.TubeStream(jp.Limits(1.0, 2.0, 10.0), 0.001, start=[0.0, 0.0],
/// ...                   tolerance=0.05, shape="constant-jerk")
/// >>> s.push([1.0, 0.0]), s.push([1.0, 1.0])
/// ('from-rest', 'blended')
/// >>> out = s.take(100_000, until_done=True)
/// >>> out.p[-1].tolist(), str(out.status[-1])
/// ([1.0, 1.0], 'done')
#[pyclass(module = "jerkplan._jerkplan")]
pub struct TubeStream {
    inner: CoreStream<Vec<TubePiece>>,
    shape: Shape,
}

#[pymethods]
impl TubeStream {
    #[new]
    #[pyo3(
        signature = (limits, period, *, start, tolerance, shape = "sine", capacity = None),
        text_signature = "(limits, period, *, start, tolerance, shape=\"sine\", capacity=16)"
    )]
    fn new(
        py: Python<'_>,
        limits: &Bound<'_, PyAny>,
        period: &Bound<'_, PyAny>,
        start: &Bound<'_, PyAny>,
        tolerance: &Bound<'_, PyAny>,
        shape: &str,
        capacity: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let period = number(py, period, "period")?;
        let tolerance = number(py, tolerance, "tolerance")?;
        let capacity = match capacity.filter(|c| !c.is_none()) {
            Some(c) => integer(py, c, "capacity")?,
            None => 16,
        };
        let capacity = match usize::try_from(capacity) {
            Ok(c) if (1..=MAX_STREAM_CAPACITY).contains(&c) => c,
            _ => {
                return Err(errors::value_error(
                    py,
                    "capacity",
                    format!("capacity must be 1 to {MAX_STREAM_CAPACITY}, got {capacity}"),
                ))
            }
        };
        let start = numbers(py, start, "start", false)?;
        let shape = parse_shape(py, shape)?;
        // Two pieces per way point ahead: its corner and the line into it.
        let pieces = vec![TubePiece::default(); 2 * capacity];
        let inner = if let Ok(l) = limits.cast::<Limits>() {
            let lim = PathLimits::Norm(l.get().inner);
            CoreStream::new(pieces, &lim, period, shape, tolerance, &start)
        } else if let Ok(a) = limits.cast::<AxisLimits>() {
            let (v, acc, j) = a.get().values();
            jerkplan::path::AxisLimits::new(v, acc, j).and_then(|l| {
                CoreStream::new(
                    pieces,
                    &PathLimits::PerAxis(l),
                    period,
                    shape,
                    tolerance,
                    &start,
                )
            })
        } else {
            return Err(PyTypeError::new_err(format!(
                "limits must be a Limits or an AxisLimits, got {}",
                type_name(limits)
            )));
        }
        .map_err(errors::core(py))?;
        Ok(TubeStream { inner, shape })
    }

    /// Adds a way point; returns what the push did: ``"from-rest"`` (the
    /// arm was at rest), ``"blended"`` (the previous way point is now
    /// passed by a corner inside the tube) or ``"stops-at-previous"`` (stopping there
    /// is as fast, or no corner fits). Raises :class:`WindowFullError`
    /// when ``capacity`` way points are ahead of the arm,
    /// :class:`StoppingError` during :meth:`stop`, ``ValueError`` for the
    /// last way point again (nothing changed).
    fn push(&mut self, py: Python<'_>, point: &Bound<'_, PyAny>) -> PyResult<&'static str> {
        let point = numbers(py, point, "point", false)?;
        let outcome = self.inner.push(&point).map_err(errors::core(py))?;
        Ok(PushOutcome::name(outcome))
    }

    /// The set-point of the next period, a :class:`SetPoint` (``t``,
    /// ``status``, ``p``, ``v``, ``a``, ``j``; ``piece`` is ``None``). At
    /// rest it repeats the last way point exactly, with zero velocity,
    /// acceleration and jerk.
    fn next(&mut self, py: Python<'_>) -> SetPoint {
        let d = self.inner.dim();
        let [mut p, mut v, mut a, mut j] = [0; 4].map(|_| vec![0.0; d]);
        let sp = self.inner.next(&mut p, &mut v, &mut a, &mut j);
        SetPoint::plain(py, sp.t, sp.status, [p, v, a, j])
    }

    /// The next ``n`` set-points at once (as ``n`` calls of :meth:`next`),
    /// filled in Rust with the GIL released: a :class:`Samples` with a
    /// ``status`` column. With ``until_done=True`` it stops after the first
    /// set-point whose status is ``"done"``.
    #[pyo3(signature = (n, until_done = false))]
    fn take(
        &mut self,
        py: Python<'_>,
        n: &Bound<'_, PyAny>,
        until_done: bool,
    ) -> PyResult<Samples> {
        let n = integer(py, n, "n")?;
        let d = self.inner.dim();
        let cap = samples::max_samples(d, false);
        let n = match u64::try_from(n) {
            Ok(k) if k <= cap => usize::try_from(k).unwrap_or(0),
            _ => {
                return Err(errors::value_error(
                    py,
                    "n",
                    format!(
                        "n must be 0 to {cap} (the set-points of {d} axes one call may return: \
                         MAX_SAMPLE_VALUES = {MAX_SAMPLE_VALUES} numbers), got {n}"
                    ),
                ))
            }
        };
        let stream = &mut self.inner;
        let cols = py.detach(move || {
            let mut c = Columns::new(n, d, false, true);
            let mut row = [[0.0; MAX_AXES]; 4];
            for _ in 0..n {
                let [p, v, a, j] = &mut row;
                let (p, v, a, j) = (&mut p[..d], &mut v[..d], &mut a[..d], &mut j[..d]);
                let sp = stream.next(p, v, a, j);
                c.push(sp.t, p, v, a, j);
                c.push_status(sp.status);
                if until_done && sp.status == Status::Done {
                    break;
                }
            }
            c.unsigned_zeros();
            c
        });
        cols.into_samples(py, self.inner.period(), false)
    }

    /// Stops along the planned path (design §15): on a line, the quickest
    /// stop along it from the state at the next tick; in a corner, the
    /// corner is finished and the arm stops on the line after it; inside
    /// the tube and the limits. The way points not reached are dropped.
    /// Pushes raise :class:`StoppingError` until it is at rest; then a push
    /// goes on from there. At rest it does nothing.
    fn stop(&mut self, py: Python<'_>) -> PyResult<()> {
        self.inner.stop().map_err(errors::core(py))
    }

    /// ``"done"``, ``"moving"`` or ``"stopping"``, at :attr:`time`.
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status().name()
    }

    /// Time of the next set-point, ``k * period``.
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Seconds left until the known motion ends at rest (0 at rest).
    #[getter]
    fn time_to_end(&self) -> f64 {
        self.inner.time_to_end()
    }

    /// Way points ahead of the arm.
    #[getter]
    fn queued(&self) -> usize {
        self.inner.queued()
    }

    /// The sampling period in seconds.
    #[getter]
    fn period(&self) -> f64 {
        self.inner.period()
    }

    /// Number of axes.
    #[getter]
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// Way points that may be ahead of the arm.
    #[getter]
    fn capacity(&self) -> usize {
        self.inner.capacity() / 2
    }

    /// The tube's radius.
    #[getter]
    fn tolerance(&self) -> f64 {
        self.inner.tolerance()
    }

    /// The largest deviation bound (design §14) of the pieces not yet
    /// finished: the most the motion ahead leaves the polyline (0 when it
    /// stops at every way point).
    #[getter]
    fn deviation_bound(&self) -> f64 {
        self.inner
            .pieces()
            .map(TubePiece::deviation_bound)
            .fold(0.0, f64::max)
    }

    /// The shape, by name.
    #[getter]
    fn shape(&self) -> &'static str {
        self.shape.name()
    }

    fn __repr__(&self) -> String {
        format!(
            "TubeStream(dim={}, tolerance={}, shape='{}', time={}, status='{}', queued={})",
            self.inner.dim(),
            self.inner.tolerance(),
            self.shape.name(),
            self.inner.time(),
            self.inner.status().name(),
            self.inner.queued()
        )
    }
}

/// Adds `TubeStream` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<TubeStream>()
}
