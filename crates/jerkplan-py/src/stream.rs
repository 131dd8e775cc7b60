//! `Stream`: the core's streaming planner ([`jerkplan::stream::Stream`],
//! thesis ch. 2) behind a Python object. Way points are pushed while the arm
//! moves; set-points come out one period at a time (`next`) or many at once
//! into numpy arrays (`take`, for simulation).
//!
//! The core plans into storage its caller provides. Here the binding is the
//! caller: the core's [`HeapBuffers`] holds both windows on the heap, sized
//! once, in the constructor, from the runtime dimension and capacity (and,
//! for a stream with orientations, their quaternions and rotation slots).
//! A push re-plans inside them; `next` only evaluates.

use crate::errors;
use crate::limits::Limits;
use crate::path::{indexed_error, numbers, type_name, AxisLimits, PathPiece};
use crate::samples::MAX_SAMPLES;
use crate::segment::parse_shape;
use jerkplan::orientation::AngularState;
use jerkplan::storage::{HeapBuffers, StreamSizes};
use jerkplan::stream::{LateReason, PushOutcome, Status, StreamLimits, MAX_STREAM_AXES};
use jerkplan::{Error, Field, Shape};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;

/// Largest window a stream may have. A push re-plans the whole window, so
/// its work grows with the capacity; beyond this the constructor refuses.
pub const MAX_STREAM_CAPACITY: usize = 100_000;

pyo3::create_exception!(
    _jerkplan,
    WindowFullError,
    PyRuntimeError,
    "The stream's window is full: ``capacity - 1`` way points are already \
     ahead of the arm (:meth:`Stream.push`).\n\n\
     A subclass of RuntimeError, not ValueError: the point is fine, the \
     stream's state refuses it for now (back-pressure; nothing is dropped). \
     Push it again once the arm has passed a way point (:attr:`Stream.queued` \
     went down). Attribute: ``capacity``."
);

pyo3::create_exception!(
    _jerkplan,
    StoppingError,
    PyRuntimeError,
    "The stream is carrying out :meth:`Stream.stop`: way points are refused \
     until the arm is at rest (:attr:`Stream.status` is ``\"done\"``).\n\n\
     A subclass of RuntimeError, not ValueError: the same point pushed once \
     the stop is over is accepted, and the motion goes on from there."
);

type CoreStream = jerkplan::stream::Stream<HeapBuffers>;

/// The names of [`Status`], indexed by [`status_code`].
const STATUS_NAMES: [&str; 3] = ["done", "moving", "stopping"];

fn status_code(s: Status) -> u8 {
    match s {
        Status::Done => 0,
        Status::Moving => 1,
        Status::Stopping => 2,
    }
}

fn status_name(s: Status) -> &'static str {
    STATUS_NAMES
        .get(usize::from(status_code(s)))
        .copied()
        .unwrap_or("moving")
}

fn outcome_name(o: PushOutcome) -> &'static str {
    match o {
        PushOutcome::Blended => "blended",
        PushOutcome::FromRest => "from-rest",
        PushOutcome::StopsAtPrevious(LateReason::Decelerating) => "stops-at-previous:decelerating",
        PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend) => {
            "stops-at-previous:cannot-reach-blend"
        }
    }
}

/// The limits a stream was made with, to hand back.
enum OwnedLimits {
    Norm(Limits),
    PerAxis(AxisLimits),
}

/// A list of numbers as Python writes it, for messages.
fn list(py: Python<'_>, x: &[f64]) -> String {
    let items: Vec<String> = x.iter().map(|&y| errors::repr(py, y)).collect();
    format!("[{}]", items.join(", "))
}

/// A streaming planner (thesis ch. 2): way points are pushed while the arm
/// moves, and every call of :meth:`next` gives the set-point of the next
/// period. The motion known so far always ends at rest at the last way point
/// pushed; a push re-plans the part not yet executed from the next instant
/// of zero acceleration, so position, velocity and acceleration stay
/// continuous and the limits hold across re-plans (design §7).
///
/// Args:
///     limits: a :class:`Limits` (on the norms of v, a, j) or an
///         :class:`AxisLimits` (per axis, one value per coordinate of
///         ``start``).
///     period: the set-point period in seconds, > 0. The k-th set-point is
///         at ``t = k * period`` (a tick count times the period: no drift).
///     start: keyword-only, required: where the arm is at rest now, 1 to
///         ``MAX_STREAM_AXES`` (16) coordinates; its length is the stream's
///         :attr:`dim`.
///     shape: the ramp shape, ``"sine"`` (default), ``"smooth"`` or
///         ``"constant-jerk"``.
///     capacity: way points per window, the re-plan's start point included,
///         2 to ``MAX_STREAM_CAPACITY``: at most ``capacity - 1`` way points
///         ahead of the arm are known at once (a push beyond that raises
///         :class:`WindowFullError`). A push re-plans over the window, so its
///         work grows with ``capacity``.
///     tightness: the blend size ``ε`` (distance units, >= 0) of way points
///         pushed without one; 0 stops at each.
///     start_orientation: with ``angular_limits``, the stream also carries
///         orientations (design §5): the arm's orientation now, a quaternion
///         ``(w, x, y, z)`` (finite, not zero; normalised by the core). Every
///         :meth:`push` then takes an ``orientation``, and set-points carry
///         ``q``, ``w``, ``dw``, ``ddw``.
///     angular_limits: a :class:`Limits` in radians (on the norms of the
///         angular velocity, acceleration and jerk), required with (and only
///         with) ``start_orientation``.
///
/// The storage is allocated here, once: no later call allocates in the core.
///
/// Raises:
///     ValueError: a bad argument, named in the message (and in the
///         exception's ``field`` attribute).
///     TypeError: ``limits`` or ``angular_limits`` of the wrong type.
///
/// Example (thesis §5.2 limits, mm and s, a 1 kHz controller):
///
/// >>> import jerkplan as jp
/// >>> lim = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
/// >>> s = jp.Stream(lim, 0.001, start=[10.0, 10.0], tightness=10.0)
/// >>> s.push([2.0, 80.0]), s.push([100.0, 100.0])
/// ('from-rest', 'blended')
/// >>> sp = s.next()
/// >>> sp.t, sp.status, sp.p.tolist()
/// (0.0, 'moving', [10.0, 10.0])
/// >>> out = s.take(100_000, until_done=True)
/// >>> str(out.status[-1]), out.p[-1].tolist()
/// ('done', [100.0, 100.0])
///
/// With orientations (a quarter turn about z on the way; radians):
///
/// >>> s = jp.Stream(jp.Limits(1.0, 5.0, 50.0), 0.001, start=[0.0, 0.0, 0.0],
/// ...               start_orientation=[1, 0, 0, 0], angular_limits=jp.Limits(2.0, 10.0, 100.0))
/// >>> s.push([0.3, 0.0, 0.0], orientation=[0.5**0.5, 0, 0, 0.5**0.5])
/// 'from-rest'
/// >>> out = s.take(100_000, until_done=True)
/// >>> out.q.shape[1], out.w.shape[1], [round(x, 12) for x in out.q[-1].tolist()]
/// (4, 3, [0.707106781187, 0.0, 0.0, 0.707106781187])
#[pyclass(module = "jerkplan._jerkplan")]
pub struct Stream {
    inner: CoreStream,
    limits: OwnedLimits,
    /// Angular limits: the stream carries orientations.
    angular_limits: Option<Limits>,
    shape: Shape,
    tightness: f64,
    capacity: usize,
}

impl Stream {
    fn dims(&self) -> usize {
        self.inner.dim()
    }
}

/// Translates an error of the core's `Stream::new` (or `new_oriented`,
/// `start_q` the start orientation): the argument by its Python name, the
/// caller's value quoted.
fn new_error(
    py: Python<'_>,
    err: Error,
    period: f64,
    tightness: f64,
    start: &[f64],
    start_q: &[f64],
) -> PyErr {
    let r = |x: f64| errors::repr(py, x);
    match err {
        Error::NotFiniteAt {
            field: Field::Orientation,
            ..
        } => errors::value_error(
            py,
            "start_orientation",
            format!(
                "start_orientation must be finite, got {}",
                list(py, start_q)
            ),
        ),
        Error::OutOfDomainAt {
            field: Field::Orientation,
            ..
        } => errors::value_error(
            py,
            "start_orientation",
            format!(
                "start_orientation must not be the zero quaternion, got {}",
                list(py, start_q)
            ),
        ),
        Error::NotFinite {
            field: Field::Period,
        } => errors::value_error(
            py,
            "period",
            format!("period must be finite, got {}", r(period)),
        ),
        Error::NotPositive {
            field: Field::Period,
            value,
        } => errors::value_error(
            py,
            "period",
            format!("period must be positive, got {}", r(value)),
        ),
        Error::NotFinite {
            field: Field::Tightness,
        } => errors::value_error(
            py,
            "tightness",
            format!("tightness must be finite, got {}", r(tightness)),
        ),
        Error::NotPositive {
            field: Field::Tightness,
            value,
        } => errors::value_error(
            py,
            "tightness",
            format!("tightness must not be negative, got {}", r(value)),
        ),
        Error::NotFiniteAt {
            field: Field::Waypoint,
            index,
        } => indexed_error(
            py,
            "start",
            index,
            format!(
                "start[{index}] must be finite, got {}",
                r(start.get(index).copied().unwrap_or(f64::NAN))
            ),
        ),
        Error::WrongLength {
            field: Field::Storage,
            actual,
            ..
        } => errors::value_error(
            py,
            "capacity",
            format!(
                "capacity must be at least 2 (the re-plan's start point and one way point), \
                 got {actual}"
            ),
        ),
        // The allocator refused the windows (capacity is capped above).
        Error::StorageTooLarge { .. } => errors::value_error(py, "capacity", err.to_string()),
        Error::WrongLength {
            field: Field::Dimension | Field::Waypoint,
            actual,
            ..
        } => errors::value_error(
            py,
            "start",
            format!("start must have 1 to {MAX_STREAM_AXES} coordinates, got {actual}"),
        ),
        Error::WrongLength {
            field: Field::AxisMaxVelocity | Field::AxisMaxAcceleration | Field::AxisMaxJerk,
            expected,
            actual,
        } => errors::value_error(
            py,
            "limits",
            format!("limits has {actual} axes, but start has {expected} coordinates"),
        ),
        other => errors::to_py(py, other, |_| f64::NAN),
    }
}

/// A quaternion `(w, x, y, z)`: four numbers (finite and not zero is the
/// core's check).
fn quaternion(py: Python<'_>, obj: &Bound<'_, PyAny>, name: &'static str) -> PyResult<[f64; 4]> {
    let q = numbers(py, obj, name, false)?;
    <[f64; 4]>::try_from(q.as_slice()).map_err(|_| {
        errors::value_error(
            py,
            name,
            format!(
                "{name} must be a quaternion of 4 numbers (w, x, y, z), got {}",
                q.len()
            ),
        )
    })
}

/// Translates an error of the core's `push` (or `push_oriented`, with the
/// orientation `q`).
fn push_error(
    py: Python<'_>,
    err: Error,
    point: &[f64],
    q: Option<&[f64; 4]>,
    speed: Option<f64>,
    tightness: Option<f64>,
    dim: usize,
) -> PyErr {
    let r = |x: f64| errors::repr(py, x);
    let q = q.map_or(&[][..], |q| &q[..]);
    match err {
        // `push` routes by the stream's kind (checked first), so the core's
        // refusal of the wrong kind of push is only translated for safety.
        Error::WrongLength {
            field: Field::Orientation,
            expected,
            ..
        } => errors::value_error(
            py,
            "orientation",
            if expected == 0 {
                "orientation is given, but the stream has no orientations".into()
            } else {
                "the stream carries orientations: push needs an orientation".into()
            },
        ),
        Error::NotFiniteAt {
            field: Field::Orientation,
            ..
        } => errors::value_error(
            py,
            "orientation",
            format!("orientation must be finite, got {}", list(py, q)),
        ),
        Error::OutOfDomainAt {
            field: Field::Orientation,
            ..
        } => errors::value_error(
            py,
            "orientation",
            format!(
                "orientation must not be the zero quaternion, got {}",
                list(py, q)
            ),
        ),
        Error::WindowFull { capacity } => {
            let ahead = capacity.saturating_sub(1);
            let e = WindowFullError::new_err(format!(
                "the stream's window is full: capacity = {capacity} holds the re-plan's start \
                 point and {ahead} way point{} ahead of the arm; push again once the arm has \
                 passed one",
                if ahead == 1 { "" } else { "s" }
            ));
            match e.value(py).setattr("capacity", capacity) {
                Ok(()) => e,
                Err(x) => x,
            }
        }
        Error::Stopping => StoppingError::new_err(
            "the stream is stopping (stop() was called): push again once it is at rest \
             (status 'done')",
        ),
        Error::WrongLength { actual, .. } => errors::value_error(
            py,
            "point",
            format!("point has {actual} coordinates, the stream has {dim}"),
        ),
        Error::NotFiniteAt {
            field: Field::Waypoint,
            index,
        } => indexed_error(
            py,
            "point",
            index,
            format!(
                "point[{index}] must be finite, got {}",
                r(point.get(index).copied().unwrap_or(f64::NAN))
            ),
        ),
        Error::OutOfDomainAt {
            field: Field::Speed,
            value,
            ..
        } => errors::value_error(
            py,
            "speed",
            format!(
                "speed must be >= 0 (inf or None: as fast as allowed), got {}",
                r(value)
            ),
        ),
        Error::OutOfDomainAt {
            field: Field::Tightness,
            value,
            ..
        } => errors::value_error(
            py,
            "tightness",
            format!(
                "tightness must be finite and >= 0 (None: the stream's default), got {}",
                r(value)
            ),
        ),
        Error::RepeatedWaypoint { .. } => errors::value_error(
            py,
            "point",
            format!(
                "point {} repeats the previous way point: neighbours must differ",
                list(py, point)
            ),
        ),
        other => errors::to_py(py, other, |f| match f {
            Field::Speed => speed.unwrap_or(f64::INFINITY),
            Field::Tightness => tightness.unwrap_or(f64::NAN),
            _ => f64::NAN,
        }),
    }
}

#[pymethods]
impl Stream {
    #[new]
    #[pyo3(
        signature = (limits, period, *, start, shape = "sine", capacity = 16, tightness = 0.0, start_orientation = None, angular_limits = None),
        text_signature = "(limits, period, *, start, shape=\"sine\", capacity=16, tightness=0.0, start_orientation=None, angular_limits=None)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        limits: &Bound<'_, PyAny>,
        period: f64,
        start: &Bound<'_, PyAny>,
        shape: &str,
        capacity: i64,
        tightness: f64,
        start_orientation: Option<&Bound<'_, PyAny>>,
        angular_limits: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let start = numbers(py, start, "start", false)?;
        let dim = start.len();
        let capacity = match usize::try_from(capacity) {
            Ok(c) if (2..=MAX_STREAM_CAPACITY).contains(&c) => c,
            _ => {
                return Err(errors::value_error(
                    py,
                    "capacity",
                    format!("capacity must be 2 to {MAX_STREAM_CAPACITY}, got {capacity}"),
                ))
            }
        };
        // The core's sizing check (the storage is made below, with it):
        // the dimension is known good before the limits are read with it.
        StreamSizes::new(dim, capacity, false)
            .map_err(|e| new_error(py, e, period, tightness, &start, &[]))?;
        let (owned, core_limits) = if let Ok(l) = limits.cast::<Limits>() {
            let l = *l.get();
            (OwnedLimits::Norm(l), StreamLimits::Norm(l.inner))
        } else if let Ok(a) = limits.cast::<AxisLimits>() {
            let a = a.get().clone();
            let (v, acc, j) = a.values();
            if v.len() != dim {
                return Err(new_error(
                    py,
                    Error::WrongLength {
                        field: Field::AxisMaxVelocity,
                        expected: dim,
                        actual: v.len(),
                    },
                    period,
                    tightness,
                    &start,
                    &[],
                ));
            }
            let core = StreamLimits::per_axis(v, acc, j)
                .map_err(|e| new_error(py, e, period, tightness, &start, &[]))?;
            (OwnedLimits::PerAxis(a), core)
        } else {
            return Err(PyTypeError::new_err(format!(
                "limits must be a Limits or an AxisLimits, got {}",
                type_name(limits)
            )));
        };
        let shape = parse_shape(py, shape)?;
        let orientation = match (
            start_orientation.filter(|q| !q.is_none()),
            angular_limits.filter(|l| !l.is_none()),
        ) {
            (Some(q), Some(l)) => {
                let lim = *l
                    .cast::<Limits>()
                    .map_err(|_| {
                        PyTypeError::new_err(format!(
                            "angular_limits must be a Limits, got {}",
                            type_name(l)
                        ))
                    })?
                    .get();
                Some((quaternion(py, q, "start_orientation")?, lim))
            }
            (Some(_), None) => {
                return Err(errors::value_error(
                    py,
                    "angular_limits",
                    "angular_limits (a Limits, in radians) is required with start_orientation"
                        .into(),
                ))
            }
            (None, Some(_)) => {
                return Err(errors::value_error(
                    py,
                    "angular_limits",
                    "angular_limits is given without start_orientation".into(),
                ))
            }
            (None, None) => None,
        };
        let start_q = orientation.as_ref().map_or(&[][..], |(q, _)| &q[..]);
        let error = |e| new_error(py, e, period, tightness, &start, start_q);
        let buffers = HeapBuffers::new(dim, capacity, orientation.is_some()).map_err(error)?;
        let inner = match &orientation {
            Some((q, lim)) => CoreStream::new_oriented(
                buffers,
                core_limits,
                lim.inner,
                period,
                shape,
                tightness,
                &start,
                q,
            ),
            None => CoreStream::new(buffers, core_limits, period, shape, tightness, &start),
        };
        let inner = inner.map_err(error)?;
        Ok(Stream {
            inner,
            limits: owned,
            angular_limits: orientation.map(|(_, l)| l),
            shape,
            tightness,
            capacity,
        })
    }

    /// Adds a way point at the end of the motion and re-plans the part not
    /// yet executed. Returns what happened:
    ///
    /// - ``"from-rest"``: the arm was (or will be) at rest; a new motion
    ///   starts from there.
    /// - ``"blended"``: the previous last way point is now blended (or
    ///   passed) on the way to this one.
    /// - ``"stops-at-previous:decelerating"``: too late to blend, the arm is
    ///   already in its last deceleration into the previous way point; it
    ///   stops there, then goes on.
    /// - ``"stops-at-previous:cannot-reach-blend"``: too late to blend, from
    ///   the arm's speed the blend cannot be reached in the remaining
    ///   distance; it stops at the previous way point, then goes on.
    ///
    /// Args:
    ///     point: ``dim`` finite coordinates, not equal to the previous way
    ///         point.
    ///     speed: requested speed through it (absolute, distance units per
    ///         second, >= 0); ``None`` or ``inf``: as fast as allowed.
    ///     tightness: its blend size (>= 0); ``None``: the stream's default.
    ///     orientation: the orientation to reach at the way point, a
    ///         quaternion ``(w, x, y, z)`` (finite, not zero): required on a
    ///         stream made with ``start_orientation``, refused on others. The
    ///         rotation toward it starts when the arm passes the previous way
    ///         point and ends when it passes this one; a rotation in progress
    ///         is never changed by a re-plan (if the first corner after the
    ///         re-plan point is the previous last way point, the arm stops
    ///         there: ``"stops-at-previous:cannot-reach-blend"``).
    ///
    /// Raises:
    ///     WindowFullError: ``capacity - 1`` way points are already ahead of
    ///         the arm.
    ///     StoppingError: a :meth:`stop` is under way.
    ///     ValueError: a bad argument, named in the message.
    ///
    /// Nothing changes when it raises; nothing is ever dropped or reordered.
    ///
    /// >>> import jerkplan as jp
    /// >>> s = jp.Stream(jp.Limits(1.0, 5.0, 50.0), 0.001, start=[0.0], capacity=2)
    /// >>> s.push([1.0])
    /// 'from-rest'
    /// >>> s.push([2.0])
    /// Traceback (most recent call last):
    ///     ...
    /// jerkplan.WindowFullError: the stream's window is full: capacity = 2 holds the re-plan's start point and 1 way point ahead of the arm; push again once the arm has passed one
    /// >>> s.push([1.0, 2.0])
    /// Traceback (most recent call last):
    ///     ...
    /// ValueError: point has 2 coordinates, the stream has 1
    #[pyo3(signature = (point, speed = None, tightness = None, orientation = None))]
    fn push(
        &mut self,
        py: Python<'_>,
        point: &Bound<'_, PyAny>,
        speed: Option<f64>,
        tightness: Option<f64>,
        orientation: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<&'static str> {
        let point = numbers(py, point, "point", false)?;
        let dim = self.dims();
        let q = match (
            orientation.filter(|q| !q.is_none()),
            self.angular_limits.is_some(),
        ) {
            (Some(q), true) => Some(quaternion(py, q, "orientation")?),
            (None, false) => None,
            (None, true) => {
                return Err(errors::value_error(
                    py,
                    "orientation",
                    "the stream carries orientations (made with start_orientation): push \
                     needs orientation=(w, x, y, z)"
                        .into(),
                ))
            }
            (Some(_), false) => {
                return Err(errors::value_error(
                    py,
                    "orientation",
                    "orientation is given, but the stream has no orientations (make it with \
                     start_orientation and angular_limits)"
                        .into(),
                ))
            }
        };
        let pushed = match &q {
            Some(q) => self.inner.push_oriented(&point, q, speed, tightness),
            None => self.inner.push(&point, speed, tightness),
        };
        pushed
            .map(outcome_name)
            .map_err(|e| push_error(py, e, &point, q.as_ref(), speed, tightness, dim))
    }

    /// The set-point of the next period, a :class:`SetPoint` (``t``,
    /// ``status``, ``p``, ``v``, ``a``, ``j``, ``piece``; with orientations
    /// also ``q``, ``w``, ``dw``, ``ddw``). Every call advances the stream's
    /// clock by one period; at rest it repeats the last way point (and its
    /// orientation) with zero velocity, acceleration and jerk.
    fn next(&mut self, py: Python<'_>) -> SetPoint {
        let d = self.dims();
        let (mut p, mut v, mut a, mut j) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
        let sp = self.inner.next(&mut p, &mut v, &mut a, &mut j);
        let row = |x: &[f64]| PyArray1::from_slice(py, x).unbind();
        SetPoint {
            orientation: self
                .inner
                .orientation()
                .map(|s| [row(&s.q), row(&s.w), row(&s.dw), row(&s.ddw)]),
            t: sp.t,
            status: status_name(sp.status),
            p: PyArray1::from_vec(py, p).unbind(),
            v: PyArray1::from_vec(py, v).unbind(),
            a: PyArray1::from_vec(py, a).unbind(),
            j: PyArray1::from_vec(py, j).unbind(),
            piece: sp.piece.map(PathPiece::from),
        }
    }

    /// The next ``n`` set-points at once (as ``n`` calls of :meth:`next`),
    /// into numpy arrays allocated once and filled in Rust with the GIL
    /// released: a :class:`StreamSamples` (with orientations, also ``q``,
    /// ``w``, ``dw``, ``ddw``). With ``until_done=True`` it stops after the
    /// first set-point whose status is ``"done"`` (so at most ``n``).
    ///
    /// >>> import jerkplan as jp
    /// >>> s = jp.Stream(jp.Limits(1.0, 5.0, 50.0), 0.01, start=[0.0, 0.0])
    /// >>> s.push([1.0, 0.0])
    /// 'from-rest'
    /// >>> out = s.take(5)
    /// >>> out.t.tolist(), out.p.shape, out.status.tolist()
    /// ([0.0, 0.01, 0.02, 0.03, 0.04], (5, 2), ['moving', 'moving', 'moving', 'moving', 'moving'])
    #[pyo3(signature = (n, until_done = false))]
    fn take(&mut self, py: Python<'_>, n: i64, until_done: bool) -> PyResult<StreamSamples> {
        let d = self.dims();
        let oriented = self.angular_limits.is_some();
        // q (4) and w, dw, ddw (3 each) with orientations.
        let columns = 1 + 4 * d as u64 + if oriented { 13 } else { 0 };
        let cap = (5 * MAX_SAMPLES / columns).max(1);
        let n = match u64::try_from(n) {
            Ok(k) if k <= cap => {
                usize::try_from(k).map_err(|_| PyValueError::new_err("n does not fit in memory"))?
            }
            _ => {
                return Err(errors::value_error(
                    py,
                    "n",
                    format!(
                        "n must be 0 to {cap} (set-points of {columns} numbers each, as many \
                         as MAX_SAMPLES = {MAX_SAMPLES} segment samples take), got {n}"
                    ),
                ))
            }
        };
        let stream = &mut self.inner;
        let cols = py.detach(move || {
            let mut c = StreamColumns::new(n, d, oriented);
            let mut row = [[0.0; MAX_STREAM_AXES]; 4];
            for _ in 0..n {
                let [p, v, a, j] = &mut row;
                let (p, v, a, j) = (&mut p[..d], &mut v[..d], &mut a[..d], &mut j[..d]);
                let sp = stream.next(p, v, a, j);
                c.t.push(sp.t);
                c.p.extend_from_slice(p);
                c.v.extend_from_slice(v);
                c.a.extend_from_slice(a);
                c.j.extend_from_slice(j);
                c.status.push(status_code(sp.status));
                if let (Some(o), Some(s)) = (c.orientation.as_mut(), stream.orientation()) {
                    o.push(&s);
                }
                if until_done && sp.status == Status::Done {
                    break;
                }
            }
            c
        });
        cols.into_samples(py, self.inner.period(), d)
    }

    /// The quickest jerk-bounded stop along the current path. On a line,
    /// the arm brakes from the next tick (from its speed and acceleration
    /// there) when that stop fits on the line and is the quicker; else, from
    /// the next zero-acceleration instant (at most one ramp or blend away),
    /// it decelerates on the line it is on, or on the first later line long
    /// enough, following the path's blends until then; the limits hold
    /// throughout. Returns how many way points were discarded (those beyond
    /// the stop). Pushes raise :class:`StoppingError` until the arm is at
    /// rest; then a push continues from where it stopped. At rest or already
    /// stopping it does nothing and returns 0.
    fn stop(&mut self, py: Python<'_>) -> PyResult<usize> {
        self.inner
            .stop()
            .map_err(|e| errors::to_py(py, e, |_| f64::NAN))
    }

    /// What the stream is doing at :attr:`time`: ``"done"`` (at rest at the
    /// last way point), ``"moving"`` or ``"stopping"`` (carrying out
    /// :meth:`stop`).
    #[getter]
    fn status(&self) -> &'static str {
        status_name(self.inner.status())
    }

    /// Time of the next set-point, ``k * period`` after ``k`` set-points.
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Time left from :attr:`time` to the end of the motion known so far
    /// (0 at rest).
    #[getter]
    fn time_to_end(&self) -> f64 {
        self.inner.time_to_end()
    }

    /// Way points of the known motion not yet passed (a blended way point
    /// counts as passed at the middle of its blend).
    #[getter]
    fn queued(&self) -> usize {
        self.inner.queued()
    }

    /// The set-point period in seconds.
    #[getter]
    fn period(&self) -> f64 {
        self.inner.period()
    }

    /// Number of coordinates of a way point (the length of ``start``).
    #[getter]
    fn dim(&self) -> usize {
        self.dims()
    }

    /// Way points per window, the re-plan's start point included.
    #[getter]
    fn capacity(&self) -> usize {
        self.capacity
    }

    /// The piece of the active path the last set-point came from, a
    /// :class:`PathPiece`, or ``None`` at rest. Its way point and times count
    /// in the active plan: every re-plan numbers from 0, its start point, and
    /// its times start there.
    #[getter]
    fn current_piece(&self) -> Option<PathPiece> {
        self.inner.current_piece().map(PathPiece::from)
    }

    /// The shape, by name.
    #[getter]
    fn shape(&self) -> &'static str {
        self.shape.name()
    }

    /// The default tightness of way points pushed without one.
    #[getter]
    fn tightness(&self) -> f64 {
        self.tightness
    }

    /// The angular limits (radians), or ``None`` when the stream has no
    /// orientations.
    #[getter]
    fn angular_limits(&self) -> Option<Limits> {
        self.angular_limits
    }

    /// The limits: a :class:`Limits` or an :class:`AxisLimits`.
    #[getter]
    fn limits(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        Ok(match &self.limits {
            OwnedLimits::Norm(l) => Py::new(py, *l)?.into_any(),
            OwnedLimits::PerAxis(a) => Py::new(py, a.clone())?.into_any(),
        })
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Stream(dim={}, capacity={}, period={}, shape='{}'{}, status='{}', time={})",
            self.dims(),
            self.capacity(),
            errors::repr(py, self.inner.period()),
            self.shape.name(),
            if self.angular_limits.is_some() {
                ", oriented"
            } else {
                ""
            },
            self.status(),
            errors::repr(py, self.inner.time())
        )
    }
}

/// One set-point from :meth:`Stream.next`: its time ``t`` (``k * period``),
/// the stream's ``status`` then (``"done"``, ``"moving"``, ``"stopping"``),
/// the state ``p``, ``v``, ``a``, ``j`` (numpy arrays of shape ``(dim,)``)
/// and the ``piece`` of the active path it came from (a :class:`PathPiece`,
/// ``None`` at rest). With orientations also ``q`` (the unit quaternion
/// ``(w, x, y, z)``, shape ``(4,)``) and the angular velocity, acceleration
/// and jerk ``w``, ``dw``, ``ddw`` (world frame, shape ``(3,)``); otherwise
/// those are ``None``.
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct SetPoint {
    t: f64,
    status: &'static str,
    p: Py<PyArray1<f64>>,
    v: Py<PyArray1<f64>>,
    a: Py<PyArray1<f64>>,
    j: Py<PyArray1<f64>>,
    piece: Option<PathPiece>,
    /// q, w, dw, ddw.
    orientation: Option<[Py<PyArray1<f64>>; 4]>,
}

impl SetPoint {
    fn angular(&self, py: Python<'_>, k: usize) -> Option<Py<PyArray1<f64>>> {
        self.orientation
            .as_ref()
            .and_then(|o| o.get(k))
            .map(|x| x.clone_ref(py))
    }
}

#[pymethods]
impl SetPoint {
    /// Time, ``k * period``.
    #[getter]
    fn t(&self) -> f64 {
        self.t
    }
    /// ``"done"``, ``"moving"`` or ``"stopping"``.
    #[getter]
    fn status(&self) -> &'static str {
        self.status
    }
    /// Position, shape ``(dim,)``.
    #[getter]
    fn p(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.p.clone_ref(py)
    }
    /// Velocity, shape ``(dim,)``.
    #[getter]
    fn v(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.v.clone_ref(py)
    }
    /// Acceleration, shape ``(dim,)``.
    #[getter]
    fn a(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.a.clone_ref(py)
    }
    /// Jerk, shape ``(dim,)``.
    #[getter]
    fn j(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.j.clone_ref(py)
    }
    /// The piece of the active path, or ``None`` at rest.
    #[getter]
    fn piece(&self) -> Option<PathPiece> {
        self.piece.clone()
    }
    /// Orientation ``(w, x, y, z)``, a unit quaternion, shape ``(4,)``, or
    /// ``None``.
    #[getter]
    fn q(&self, py: Python<'_>) -> Option<Py<PyArray1<f64>>> {
        self.angular(py, 0)
    }
    /// Angular velocity (world frame), shape ``(3,)``, or ``None``.
    #[getter]
    fn w(&self, py: Python<'_>) -> Option<Py<PyArray1<f64>>> {
        self.angular(py, 1)
    }
    /// Angular acceleration, shape ``(3,)``, or ``None``.
    #[getter]
    fn dw(&self, py: Python<'_>) -> Option<Py<PyArray1<f64>>> {
        self.angular(py, 2)
    }
    /// Angular jerk, shape ``(3,)``, or ``None``.
    #[getter]
    fn ddw(&self, py: Python<'_>) -> Option<Py<PyArray1<f64>>> {
        self.angular(py, 3)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let row =
            |x: &Py<PyArray1<f64>>| -> PyResult<String> { Ok(x.bind(py).repr()?.to_string()) };
        let q = match self.orientation.as_ref().and_then(|o| o.first()) {
            Some(q) => format!(", q={}", row(q)?),
            None => String::new(),
        };
        Ok(format!(
            "SetPoint(t={}, status='{}', p={}, v={}{q})",
            errors::repr(py, self.t),
            self.status,
            row(&self.p)?,
            row(&self.v)?
        ))
    }
}

/// Orientation columns of [`StreamColumns`]: q (4 per set-point), w, dw,
/// ddw (3 each).
struct OrientationColumns([Vec<f64>; 4]);

impl OrientationColumns {
    fn new(n: usize) -> Self {
        OrientationColumns([
            Vec::with_capacity(4 * n),
            Vec::with_capacity(3 * n),
            Vec::with_capacity(3 * n),
            Vec::with_capacity(3 * n),
        ])
    }

    fn push(&mut self, s: &AngularState) {
        let [q, w, dw, ddw] = &mut self.0;
        q.extend_from_slice(&s.q);
        w.extend_from_slice(&s.w);
        dw.extend_from_slice(&s.dw);
        ddw.extend_from_slice(&s.ddw);
    }
}

struct StreamColumns {
    t: Vec<f64>,
    p: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
    status: Vec<u8>,
    orientation: Option<OrientationColumns>,
}

impl StreamColumns {
    fn new(n: usize, d: usize, oriented: bool) -> Self {
        let v = || Vec::with_capacity(n * d);
        StreamColumns {
            t: Vec::with_capacity(n),
            p: v(),
            v: v(),
            a: v(),
            j: v(),
            status: Vec::with_capacity(n),
            orientation: oriented.then(|| OrientationColumns::new(n)),
        }
    }

    fn into_samples(self, py: Python<'_>, dt: f64, d: usize) -> PyResult<StreamSamples> {
        let n = self.t.len();
        let shaped_as = |x: Vec<f64>, cols: usize| -> PyResult<Py<PyArray2<f64>>> {
            Array2::from_shape_vec((n, cols), x)
                .map(|a| a.into_pyarray(py).unbind())
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))
        };
        let shaped = |x: Vec<f64>| shaped_as(x, d);
        let orientation = match self.orientation {
            Some(OrientationColumns([q, w, dw, ddw])) => Some([
                shaped_as(q, 4)?,
                shaped_as(w, 3)?,
                shaped_as(dw, 3)?,
                shaped_as(ddw, 3)?,
            ]),
            None => None,
        };
        // Codes to names in numpy (one vectorised take): an array of str.
        let codes = PyArray1::from_vec(py, self.status);
        let names = py
            .import("numpy")?
            .call_method1("asarray", (STATUS_NAMES.to_vec(),))?;
        let status = names.call_method1("take", (codes,))?.unbind();
        Ok(StreamSamples {
            dt,
            dim: d,
            len: n,
            t: PyArray1::from_vec(py, self.t).unbind(),
            p: shaped(self.p)?,
            v: shaped(self.v)?,
            a: shaped(self.a)?,
            j: shaped(self.j)?,
            status,
            orientation,
        })
    }
}

/// Set-points from :meth:`Stream.take`: ``t`` shaped ``(n,)``; ``p, v, a,
/// j`` shaped ``(n, dim)``; ``status`` an array of ``n`` strings
/// (``"done"``, ``"moving"``, ``"stopping"``); with orientations also ``q``
/// ``(n, 4)`` (unit quaternions ``w, x, y, z``) and ``w, dw, ddw`` ``(n,
/// 3)`` (angular velocity, acceleration, jerk, world frame), otherwise those
/// are ``None``.
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct StreamSamples {
    dt: f64,
    dim: usize,
    len: usize,
    t: Py<PyArray1<f64>>,
    p: Py<PyArray2<f64>>,
    v: Py<PyArray2<f64>>,
    a: Py<PyArray2<f64>>,
    j: Py<PyArray2<f64>>,
    status: Py<PyAny>,
    /// q, w, dw, ddw.
    orientation: Option<[Py<PyArray2<f64>>; 4]>,
}

impl StreamSamples {
    fn angular(&self, py: Python<'_>, k: usize) -> Option<Py<PyArray2<f64>>> {
        self.orientation
            .as_ref()
            .and_then(|o| o.get(k))
            .map(|x| x.clone_ref(py))
    }
}

#[pymethods]
impl StreamSamples {
    /// The set-point period.
    #[getter]
    fn dt(&self) -> f64 {
        self.dt
    }
    /// Number of coordinates.
    #[getter]
    fn dim(&self) -> usize {
        self.dim
    }
    /// Times, ``k * period``, shape ``(n,)``.
    #[getter]
    fn t(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.t.clone_ref(py)
    }
    /// Positions, shape ``(n, dim)``.
    #[getter]
    fn p(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.p.clone_ref(py)
    }
    /// Velocities, shape ``(n, dim)``.
    #[getter]
    fn v(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.v.clone_ref(py)
    }
    /// Accelerations, shape ``(n, dim)``.
    #[getter]
    fn a(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.a.clone_ref(py)
    }
    /// Jerks, shape ``(n, dim)``.
    #[getter]
    fn j(&self, py: Python<'_>) -> Py<PyArray2<f64>> {
        self.j.clone_ref(py)
    }
    /// The stream's status at each set-point, a numpy array of ``n`` str.
    #[getter]
    fn status(&self, py: Python<'_>) -> Py<PyAny> {
        self.status.clone_ref(py)
    }
    /// Orientations ``(w, x, y, z)``, shape ``(n, 4)``, or ``None``.
    #[getter]
    fn q(&self, py: Python<'_>) -> Option<Py<PyArray2<f64>>> {
        self.angular(py, 0)
    }
    /// Angular velocities (world frame), shape ``(n, 3)``, or ``None``.
    #[getter]
    fn w(&self, py: Python<'_>) -> Option<Py<PyArray2<f64>>> {
        self.angular(py, 1)
    }
    /// Angular accelerations, shape ``(n, 3)``, or ``None``.
    #[getter]
    fn dw(&self, py: Python<'_>) -> Option<Py<PyArray2<f64>>> {
        self.angular(py, 2)
    }
    /// Angular jerks, shape ``(n, 3)``, or ``None``.
    #[getter]
    fn ddw(&self, py: Python<'_>) -> Option<Py<PyArray2<f64>>> {
        self.angular(py, 3)
    }

    fn __len__(&self) -> usize {
        self.len
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "StreamSamples(n={}, dim={}, dt={}{})",
            self.len,
            self.dim,
            errors::repr(py, self.dt),
            if self.orientation.is_some() {
                ", oriented"
            } else {
                ""
            }
        )
    }
}

/// For the module: the classes, exceptions and constants.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<Stream>()?;
    m.add_class::<SetPoint>()?;
    m.add_class::<StreamSamples>()?;
    // Shown as `jerkplan.WindowFullError`, where users import it from.
    let window_full = py.get_type::<WindowFullError>();
    window_full.setattr("__module__", "jerkplan")?;
    m.add("WindowFullError", window_full)?;
    let stopping = py.get_type::<StoppingError>();
    stopping.setattr("__module__", "jerkplan")?;
    m.add("StoppingError", stopping)?;
    m.add("MAX_STREAM_AXES", MAX_STREAM_AXES)?;
    m.add("MAX_STREAM_CAPACITY", MAX_STREAM_CAPACITY)?;
    Ok(())
}
