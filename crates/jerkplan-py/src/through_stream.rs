//! `ThroughStream`: the core's through-mode stream (design §13) behind a
//! Python object that streams like a `Stream`: way points pushed while
//! moving, every one hit exactly, one set-point per period out.

use crate::errors;
use crate::number::number;
use crate::path::numbers;
use crate::segment::parse_shape;
use crate::streaming::{sibling_capacity, sibling_pymethods};
use crate::through::{with_axis_limits, ThroughLimits};
use jerkplan::motion::MotionLimits;
use jerkplan::stream::through::{inscribed_limits, ThroughLeg, ThroughStream as CoreStream};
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

sibling_pymethods!(
    ThroughStream,
    push: {
        /// Adds a way point; returns what the push did: ``"from-rest"`` (the
        /// arm was at rest), ``"blended"`` (it now passes the previous way
        /// point moving) or ``"stops-at-previous"`` (stopping there is as
        /// fast). Raises :class:`WindowFullError` when ``capacity`` way points
        /// are ahead of the arm, :class:`StoppingError` during :meth:`stop`.
    },
    stop: {
        /// The quickest stop from the state at the next tick: every axis at
        /// rest at the same instant, wherever that leaves the arm (the way
        /// points not reached are dropped). Pushes raise
        /// :class:`StoppingError` until it is at rest; then a push goes on
        /// from there. At rest it does nothing.
    },
    {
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
            let capacity = sibling_capacity(py, capacity)?;
            let start = numbers(py, start, "start", false)?;
            let shape = parse_shape(py, shape)?;
            let legs = vec![ThroughLeg::default(); capacity];
            let inner = match ThroughLimits::extract(limits)? {
                ThroughLimits::Norm(l) => inscribed_limits(&l, start.len()).and_then(|b| {
                    CoreStream::new(legs, &MotionLimits::Same(b), period, shape, &start)
                }),
                ThroughLimits::PerAxis(a) => {
                    with_axis_limits(&a, |l| CoreStream::new(legs, l, period, shape, &start))
                }
            }
            .map_err(errors::core(py))?;
            Ok(ThroughStream { inner, shape })
        }

        /// Way points that may be ahead of the arm.
        #[getter]
        fn capacity(&self) -> usize {
            self.inner.capacity()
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
);

/// Adds `ThroughStream` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<ThroughStream>()
}
