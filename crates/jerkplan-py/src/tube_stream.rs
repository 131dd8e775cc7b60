//! `TubeStream`: the core's tolerance-mode stream (design §15) behind a
//! Python object that streams like a `Stream`: way points pushed while
//! moving, the motion inside the tube of radius `tolerance` around them,
//! one set-point per period out.

use crate::errors;
use crate::limits::Limits;
use crate::number::number;
use crate::path::{numbers, type_name, AxisLimits};
use crate::segment::parse_shape;
use crate::streaming::{sibling_capacity, sibling_pymethods};
use jerkplan::path::PathLimits;
use jerkplan::stream::tube::TubeStream as CoreStream;
use jerkplan::tube::TubePiece;
use jerkplan::Shape;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

/// A streaming planner inside a tolerance tube (design §15): ``Stream``'s
/// sibling for ``plan_path(..., tolerance=δ)``. Each push re-plans the
/// line into the previous last way point (from the arm's state at the
/// next tick if it is on it), picks that way point's corner from the
/// start grid of design §14 and its curved corners, refines it by §14's
/// local moves (the fastest inside the tube), and ends at rest at the new
/// way point. The motion never leaves the tube of radius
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

sibling_pymethods!(
    TubeStream,
    push: {
        /// Adds a way point; returns what the push did: ``"from-rest"`` (the
        /// arm was at rest), ``"blended"`` (the previous way point is now
        /// passed by a corner inside the tube) or ``"stops-at-previous"`` (stopping there
        /// is as fast, or no corner fits). Raises :class:`WindowFullError`
        /// when ``capacity`` way points are ahead of the arm,
        /// :class:`StoppingError` during :meth:`stop`, ``ValueError`` for the
        /// last way point again (nothing changed).
    },
    stop: {
        /// Stops along the planned path (design §15): on a line, the quickest
        /// stop along it from the state at the next tick; in a corner, the
        /// corner is finished and the arm stops on the line after it; inside
        /// the tube and the limits. The way points not reached are dropped.
        /// Pushes raise :class:`StoppingError` until it is at rest; then a push
        /// goes on from there. At rest it does nothing.
    },
    {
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
            let capacity = sibling_capacity(py, capacity)?;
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
);

/// Adds `TubeStream` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<TubeStream>()
}
