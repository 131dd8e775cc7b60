//! `ThroughStream`: the core's through-mode stream (design §13) behind a
//! Python object that streams like a `Stream`: way points pushed while
//! moving, every one hit exactly, one set-point per period out.

use crate::errors;
use crate::number::{integer, number};
use crate::path::numbers;
use crate::samples::{self, Columns, Samples, MAX_SAMPLE_VALUES};
use crate::segment::parse_shape;
use crate::stream::{SetPoint, MAX_STREAM_CAPACITY};
use crate::through::{with_axis_limits, ThroughLimits};
use jerkplan::motion::{MotionLimits, MAX_AXES};
use jerkplan::stream::through::{inscribed_limits, ThroughLeg, ThroughStream as CoreStream};
use jerkplan::stream::{PushOutcome, Status};
use jerkplan::Shape;
use pyo3::prelude::*;

/// A streaming planner exactly through every way point, free between them
/// (design §13): ``Stream``'s sibling for joint space. Each push re-plans
/// the leg into the previous last way point (from the arm's state at the
/// next tick if it is on it) to pass that way point at a velocity chosen
/// for time, at most 13 motion plans, and ends at rest at the new one.
/// Pushed every way point before the first :meth:`next`, it plays the
/// bounded rule's offline plan exactly (design §13 says how far that is
/// from ``plan_path(..., through=True)``).
///
/// ``limits``: a :class:`Limits` bounds the norms ``|v|``, ``|a|``,
/// ``|j|``, as for every other mode: the legs are planned with each axis
/// under ``vmax/√d``, ``amax/√d``, ``jmax/√d`` (the box inside the norm
/// ball, design §13; slower than ``plan_path(..., through=True)``, whose
/// search shares the norms out per segment); an :class:`AxisLimits` bounds
/// each axis on its own (the same limits on every axis: equal rows).
/// ``capacity``: way points that may be ahead of the arm (1 to
/// ``MAX_STREAM_CAPACITY``, default 16).
///
/// >>> import jerkplan as jp
/// >>> s = jp.ThroughStream(jp.Limits(1.0, 2.0, 10.0), 0.001, start=[0.0, 0.0],
/// ...                      shape="constant-jerk")
/// >>> s.push([1.0, 0.5]), s.push([2.0, 0.0])
/// ('from-rest', 'blended')
/// >>> out = s.take(100_000, until_done=True)
/// >>> out.p[-1].tolist(), str(out.status[-1])
/// ([2.0, 0.0], 'done')
/// >>> bool((out.v ** 2).sum(axis=1).max() <= 1.0 + 1e-9)
/// True
#[pyclass(module = "jerkplan._jerkplan")]
pub struct ThroughStream {
    inner: CoreStream<Vec<ThroughLeg>>,
    shape: Shape,
}

#[pymethods]
impl ThroughStream {
    #[new]
    #[pyo3(
        signature = (limits, period, *, start, shape = "sine", capacity = None),
        text_signature = "(limits, period, *, start, shape=\"sine\", capacity=16)"
    )]
    fn new(
        py: Python<'_>,
        limits: &Bound<'_, PyAny>,
        period: &Bound<'_, PyAny>,
        start: &Bound<'_, PyAny>,
        shape: &str,
        capacity: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let period = number(py, period, "period")?;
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
        let legs = vec![ThroughLeg::default(); capacity];
        let inner = match ThroughLimits::extract(limits)? {
            ThroughLimits::Norm(l) => inscribed_limits(&l, start.len())
                .and_then(|b| CoreStream::new(legs, &MotionLimits::Same(b), period, shape, &start)),
            ThroughLimits::PerAxis(a) => {
                with_axis_limits(&a, |l| CoreStream::new(legs, l, period, shape, &start))
            }
        }
        .map_err(errors::core(py))?;
        Ok(ThroughStream { inner, shape })
    }

    /// Adds a way point; returns what the push did: ``"from-rest"`` (the
    /// arm was at rest), ``"blended"`` (it now passes the previous way
    /// point moving) or ``"stops-at-previous"`` (stopping there is as
    /// fast). Raises :class:`WindowFullError` when ``capacity`` way points
    /// are ahead of the arm, :class:`StoppingError` during :meth:`stop`.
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

    /// The quickest stop from the state at the next tick: every axis at
    /// rest at the same instant, wherever that leaves the arm (the way
    /// points not reached are dropped). Pushes raise
    /// :class:`StoppingError` until it is at rest; then a push goes on
    /// from there. At rest it does nothing.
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
        self.inner.capacity()
    }

    /// The shape, by name.
    #[getter]
    fn shape(&self) -> &'static str {
        self.shape.name()
    }

    fn __repr__(&self) -> String {
        format!(
            "ThroughStream(dim={}, shape='{}', time={}, status='{}', queued={})",
            self.inner.dim(),
            self.shape.name(),
            self.inner.time(),
            self.inner.status().name(),
            self.inner.queued()
        )
    }
}

/// Adds `ThroughStream` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<ThroughStream>()
}
