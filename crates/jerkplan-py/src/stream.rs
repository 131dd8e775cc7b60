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
use crate::number::{integer, number, optional_number};
use crate::output::unsigned_zeros;
use crate::path::{numbers, type_name, AxisLimits, PathPiece};
use crate::samples::Samples;
use crate::segment::parse_shape;
use crate::streaming::{stream_pymethods, take_count, take_rows};
use jerkplan::storage::{HeapBuffers, StreamSizes};
use jerkplan::stream::{PushOutcome, Status, StreamLimits, MAX_STREAM_AXES};
use jerkplan::{Error, Field, Shape};
use numpy::PyArray1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// Largest window a stream may have. A push re-plans the whole window, so
/// its work grows with the capacity; beyond this the constructor refuses.
pub const MAX_STREAM_CAPACITY: usize = 100_000;

type CoreStream = jerkplan::stream::Stream<HeapBuffers>;

/// The limits a stream was made with, to hand back.
#[derive(Clone)]
enum OwnedLimits {
    Norm(Limits),
    PerAxis(AxisLimits),
}

/// A streaming planner (thesis ch. 2): way points are pushed while the arm
/// moves, and every call of :meth:`next` gives the set-point of the next
/// period. The motion known so far always ends at rest at the last way point
/// pushed; a push re-plans the part not yet executed from the arm's state at
/// the next tick when the arm is then on a line (else from the next instant
/// of zero acceleration, such as a blend's end), so position, velocity and
/// acceleration stay continuous and the limits hold across re-plans (design
/// §7).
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
///     start_velocity, start_acceleration: take over an arm that is already
///         moving (``dim`` numbers each, default zeros; with
///         ``start_orientation`` and without the two below the orientation
///         is at rest there and stays so until a pushed way point's
///         rotation starts).
///     start_angular_velocity, start_angular_acceleration: with
///         ``start_orientation``, take over a rotating arm (3 numbers each,
///         default zeros: world-frame vectors in the units of
///         ``angular_limits``, as set-points give ``w`` and ``dw``). The
///         rotation and the translation are first brought to rest together
///         (the quickest jerk-bounded stop of the angular velocity under
///         ``angular_limits``, a start outside them brought inside first;
///         the translation's stop first), and pushes meanwhile are planned
///         from that rest point (``"from-rest"``, design §11). The first
///         set-point is this state and the
///         motion until a push is the quickest stop along the line of the
///         velocity (of the acceleration if the velocity is zero); its end is
///         the first way point, which a push blends, passes or reverses at.
///         Where that line rule cannot apply (an acceleration across the
///         velocity, a braking start whose stop would turn back on the
///         line) the stream first brings the arm to rest with the
///         synchronised quickest stop from that state (``current_piece``
///         is ``None`` during it), and way points pushed meanwhile start
///         from that rest point (design §11).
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
    /// The constructor's `start` and `start_orientation`, and every call
    /// that changed the stream since, for pickling: replaying them on a new
    /// stream gives the same state, bit for bit (the core is deterministic
    /// and keeps time as a tick count).
    start: Vec<f64>,
    start_orientation: Option<[f64; 4]>,
    /// The constructor's `start_velocity` and `start_acceleration` (a
    /// take-over), for pickling.
    start_state: Option<(Vec<f64>, Vec<f64>)>,
    /// The constructor's `start_angular_velocity` and
    /// `start_angular_acceleration` (a rotating arm's take-over), for
    /// pickling.
    start_angular: Option<([f64; 3], [f64; 3])>,
    history: Vec<Event>,
}

/// One call that changed a [`Stream`] (failed calls change nothing and
/// are not kept). Runs of set-points are one event.
#[derive(Clone, Debug)]
enum Event {
    Push {
        point: Vec<f64>,
        speed: Option<f64>,
        tightness: Option<f64>,
        orientation: Option<[f64; 4]>,
    },
    Ticks(u64),
    Stop,
}

impl Event {
    /// As plain Python data: `("push", point, speed, tightness,
    /// orientation)`, `("ticks", n)`, `("stop",)`.
    fn to_py(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        Ok(match self {
            Event::Push {
                point,
                speed,
                tightness,
                orientation,
            } => ("push", point.clone(), *speed, *tightness, *orientation)
                .into_pyobject(py)?
                .into_any()
                .unbind(),
            Event::Ticks(n) => ("ticks", *n).into_pyobject(py)?.into_any().unbind(),
            Event::Stop => ("stop",).into_pyobject(py)?.into_any().unbind(),
        })
    }
}

impl Stream {
    fn dims(&self) -> usize {
        self.inner.dim()
    }

    /// Records `n` set-points taken (one event per run).
    fn ticked(&mut self, n: u64) {
        if n == 0 {
            return;
        }
        match self.history.last_mut() {
            Some(Event::Ticks(k)) => *k = k.saturating_add(n),
            _ => self.history.push(Event::Ticks(n)),
        }
    }

    /// Replays a pickled history (`_restore_stream`).
    fn replay(&mut self, py: Python<'_>, history: &Bound<'_, PyAny>) -> PyResult<()> {
        let corrupt = |what: &str| PyValueError::new_err(format!("not a Stream's history: {what}"));
        for event in history.try_iter()? {
            let event = event?;
            let kind: String = event.get_item(0)?.extract()?;
            match kind.as_str() {
                "push" => {
                    let point: Vec<f64> = event.get_item(1)?.extract()?;
                    let speed: Option<f64> = event.get_item(2)?.extract()?;
                    let tightness: Option<f64> = event.get_item(3)?.extract()?;
                    let q: Option<[f64; 4]> = event.get_item(4)?.extract()?;
                    let pushed = match &q {
                        Some(q) => self.inner.push_oriented(&point, q, speed, tightness),
                        None => self.inner.push(&point, speed, tightness),
                    };
                    pushed.map_err(|e| corrupt(&e.to_string()))?;
                    self.history.push(Event::Push {
                        point,
                        speed,
                        tightness,
                        orientation: q,
                    });
                }
                "ticks" => {
                    let n: u64 = event.get_item(1)?.extract()?;
                    let d = self.dims();
                    let stream = &mut self.inner;
                    py.detach(|| {
                        let mut row = [[0.0; MAX_STREAM_AXES]; 4];
                        let [p, v, a, j] = &mut row;
                        for _ in 0..n {
                            stream.next(&mut p[..d], &mut v[..d], &mut a[..d], &mut j[..d]);
                        }
                    });
                    self.ticked(n);
                }
                "stop" => {
                    self.inner.stop().map_err(|e| corrupt(&e.to_string()))?;
                    self.history.push(Event::Stop);
                }
                other => return Err(corrupt(&format!("unknown event {other:?}"))),
            }
        }
        Ok(())
    }
}

/// Unpickles a :class:`Stream` (its ``__reduce__``): a new stream from the
/// constructor's arguments, then every recorded push, stop and run of
/// set-points replayed, in order.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn _restore_stream(
    py: Python<'_>,
    limits: &Bound<'_, PyAny>,
    period: &Bound<'_, PyAny>,
    start: &Bound<'_, PyAny>,
    shape: &str,
    capacity: Option<&Bound<'_, PyAny>>,
    tightness: Option<&Bound<'_, PyAny>>,
    start_orientation: Option<&Bound<'_, PyAny>>,
    angular_limits: Option<&Bound<'_, PyAny>>,
    start_velocity: Option<&Bound<'_, PyAny>>,
    start_acceleration: Option<&Bound<'_, PyAny>>,
    start_angular: Option<&Bound<'_, PyAny>>,
    history: &Bound<'_, PyAny>,
) -> PyResult<Stream> {
    // `(start_angular_velocity, start_angular_acceleration)` or None.
    let angular = match start_angular.filter(|x| !x.is_none()) {
        Some(x) => Some((x.get_item(0)?, x.get_item(1)?)),
        None => None,
    };
    let mut s = Stream::new(
        py,
        limits,
        period,
        start,
        shape,
        capacity,
        tightness,
        start_orientation,
        angular_limits,
        start_velocity,
        start_acceleration,
        angular.as_ref().map(|(w, _)| w),
        angular.as_ref().map(|(_, dw)| dw),
    )?;
    s.replay(py, history)?;
    Ok(s)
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

stream_pymethods!(Stream {
    #[new]
    #[pyo3(
        signature = (limits, period, *, start, shape = "sine", capacity = None, tightness = None, start_orientation = None, angular_limits = None, start_velocity = None, start_acceleration = None, start_angular_velocity = None, start_angular_acceleration = None),
        text_signature = "(limits, period, *, start, shape=\"sine\", capacity=16, tightness=0.0, start_orientation=None, angular_limits=None, start_velocity=None, start_acceleration=None, start_angular_velocity=None, start_angular_acceleration=None)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        limits: &Bound<'_, PyAny>,
        period: &Bound<'_, PyAny>,
        start: &Bound<'_, PyAny>,
        shape: &str,
        capacity: Option<&Bound<'_, PyAny>>,
        tightness: Option<&Bound<'_, PyAny>>,
        start_orientation: Option<&Bound<'_, PyAny>>,
        angular_limits: Option<&Bound<'_, PyAny>>,
        start_velocity: Option<&Bound<'_, PyAny>>,
        start_acceleration: Option<&Bound<'_, PyAny>>,
        start_angular_velocity: Option<&Bound<'_, PyAny>>,
        start_angular_acceleration: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let period = number(py, period, "period")?;
        let capacity = match capacity.filter(|c| !c.is_none()) {
            Some(c) => integer(py, c, "capacity")?,
            None => 16,
        };
        let tightness = optional_number(py, tightness, "tightness")?.unwrap_or(0.0);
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
        StreamSizes::new(dim, capacity, false).map_err(errors::core(py))?;
        let (owned, core_limits) = if let Ok(l) = limits.cast::<Limits>() {
            let l = *l.get();
            (OwnedLimits::Norm(l), StreamLimits::Norm(l.inner))
        } else if let Ok(a) = limits.cast::<AxisLimits>() {
            let a = a.get().clone();
            let (v, acc, j) = a.values();
            if v.len() != dim {
                return Err(errors::to_py(
                    py,
                    Error::WrongLength {
                        field: Field::Limits,
                        expected: dim,
                        actual: v.len(),
                    },
                ));
            }
            let core = StreamLimits::per_axis(v, acc, j).map_err(errors::core(py))?;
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
        // A take-over (issue 8): either of the two given; the other is 0.
        let moving = [
            (start_velocity, "start_velocity"),
            (start_acceleration, "start_acceleration"),
        ]
        .map(|(x, name)| match x.filter(|x| !x.is_none()) {
            Some(x) => numbers(py, x, name, false).map(Some),
            None => Ok(None),
        });
        let [v0, a0] = moving;
        let (v0, a0) = (v0?, a0?);
        let moving = match (v0, a0) {
            (None, None) => None,
            (v, a) => Some((
                v.unwrap_or_else(|| vec![0.0; dim]),
                a.unwrap_or_else(|| vec![0.0; dim]),
            )),
        };
        // A rotating arm's take-over (issue 8, design §11): either of the
        // two given (3 numbers each, world frame); the other is 0.
        let spin = [
            (start_angular_velocity, "start_angular_velocity"),
            (start_angular_acceleration, "start_angular_acceleration"),
        ]
        .map(|(x, name)| match x.filter(|x| !x.is_none()) {
            Some(x) => {
                let v = numbers(py, x, name, false)?;
                <[f64; 3]>::try_from(v.as_slice()).map(Some).map_err(|_| {
                    errors::value_error(
                        py,
                        name,
                        format!("{name} must be 3 numbers (an angular vector), got {}", v.len()),
                    )
                })
            }
            None => Ok(None),
        });
        let [w0, dw0] = spin;
        let start_angular = match (w0?, dw0?) {
            (None, None) => None,
            (w, dw) => Some((w.unwrap_or([0.0; 3]), dw.unwrap_or([0.0; 3]))),
        };
        if start_angular.is_some() && orientation.is_none() {
            return Err(errors::value_error(
                py,
                "start_angular_velocity",
                "start_angular_velocity and start_angular_acceleration need start_orientation"
                    .into(),
            ));
        }
        let error = errors::core(py);
        let buffers = HeapBuffers::new(dim, capacity, orientation.is_some()).map_err(error)?;
        let zeros = vec![0.0; dim];
        let inner = match (&orientation, &moving, &start_angular) {
            // A take-over with orientations: the translation moving, the
            // orientation at rest or rotating (issue 8).
            (Some((q, lim)), m, w) if m.is_some() || w.is_some() => {
                let (v, a) = m.as_ref().map_or((&zeros, &zeros), |(v, a)| (v, a));
                let (w, dw) = w.unwrap_or(([0.0; 3], [0.0; 3]));
                CoreStream::new_moving_oriented(
                    buffers,
                    core_limits,
                    lim.inner,
                    period,
                    shape,
                    tightness,
                    &start,
                    q,
                    v,
                    a,
                    &w,
                    &dw,
                )
            }
            (Some((q, lim)), _, _) => CoreStream::new_oriented(
                buffers,
                core_limits,
                lim.inner,
                period,
                shape,
                tightness,
                &start,
                q,
            ),
            (None, Some((v, a)), _) => {
                CoreStream::new_moving(buffers, core_limits, period, shape, tightness, &start, v, a)
            }
            (None, None, _) => CoreStream::new(buffers, core_limits, period, shape, tightness, &start),
        };
        let inner = inner.map_err(errors::core(py))?;
        Ok(Stream {
            inner,
            limits: owned,
            start_orientation: orientation.as_ref().map(|(q, _)| *q),
            angular_limits: orientation.map(|(_, l)| l),
            shape,
            tightness,
            capacity,
            start,
            start_state: moving,
            start_angular,
            history: Vec::new(),
        })
    }

    /// Adds a way point at the end of the motion and re-plans the part not
    /// yet executed. Returns what happened:
    ///
    /// - ``"from-rest"``: the arm was (or will be) at rest; a new motion
    ///   starts from there.
    /// - ``"blended"``: the previous last way point is now blended (or
    ///   passed) on the way to this one.
    /// - ``"stops-at-previous-decelerating"``: too late to blend, the arm is
    ///   already in its last deceleration into the previous way point; it
    ///   stops there, then goes on.
    /// - ``"stops-at-previous-cannot-reach-blend"``: too late to blend, from
    ///   the arm's speed the blend cannot be reached in the remaining
    ///   distance; it stops at the previous way point, then goes on.
    /// - ``"stops-at-previous"``: not late, but the arm stops at the
    ///   previous way point as the path is planned (a reversal, a tightness
    ///   or speed of 0 there, or a rotation the translation stops for).
    ///
    /// A push re-plans from the arm's state at the next tick when the arm is
    /// then on a line (speed and acceleration along it), so a way point
    /// pushed at any tick is blended whenever that blend can still be
    /// reached; in a blend, the re-plan starts at the blend's end (its curve
    /// is kept).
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
    ///         there: ``"stops-at-previous-cannot-reach-blend"``).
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
        speed: Option<&Bound<'_, PyAny>>,
        tightness: Option<&Bound<'_, PyAny>>,
        orientation: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<&'static str> {
        let speed = optional_number(py, speed, "speed")?;
        let tightness = optional_number(py, tightness, "tightness")?;
        let point = numbers(py, point, "point", false)?;
        let q = match orientation.filter(|q| !q.is_none()) {
            Some(q) => Some(quaternion(py, q, "orientation")?),
            None => None,
        };
        // The core refuses the wrong kind of push for the kind of stream,
        // in its own words.
        let pushed = match &q {
            Some(q) => self.inner.push_oriented(&point, q, speed, tightness),
            None => self.inner.push(&point, speed, tightness),
        };
        let outcome = pushed.map(PushOutcome::name).map_err(errors::core(py))?;
        self.history.push(Event::Push {
            point,
            speed,
            tightness,
            orientation: q,
        });
        Ok(outcome)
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
        self.ticked(1);
        for x in [&mut p, &mut v, &mut a, &mut j] {
            unsigned_zeros(x);
        }
        let row = |x: &[f64]| {
            let mut x = x.to_vec();
            unsigned_zeros(&mut x);
            PyArray1::from_vec(py, x).unbind()
        };
        SetPoint {
            orientation: self
                .inner
                .orientation()
                .map(|s| [row(&s.q), row(&s.w), row(&s.dw), row(&s.ddw)]),
            t: sp.t,
            status: sp.status.name(),
            p: PyArray1::from_vec(py, p).unbind(),
            v: PyArray1::from_vec(py, v).unbind(),
            a: PyArray1::from_vec(py, a).unbind(),
            j: PyArray1::from_vec(py, j).unbind(),
            piece: sp.piece.map(PathPiece::from),
        }
    }

    /// The next ``n`` set-points at once (as ``n`` calls of :meth:`next`),
    /// into numpy arrays allocated once and filled in Rust with the GIL
    /// released: a :class:`Samples` with a ``status`` column (with orientations, also ``q``,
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
    fn take(
        &mut self,
        py: Python<'_>,
        n: &Bound<'_, PyAny>,
        until_done: bool,
    ) -> PyResult<Samples> {
        let d = self.dims();
        let oriented = self.angular_limits.is_some();
        // The one cap of every sampling call (MAX_SAMPLE_VALUES numbers).
        let n = take_count(py, n, d, oriented)?;
        let stream = &mut self.inner;
        let cols = take_rows(py, n, d, oriented, until_done, |p, v, a, j| {
            let sp = stream.next(p, v, a, j);
            (sp.t, sp.status, stream.orientation())
        });
        self.ticked(cols.rows() as u64);
        cols.into_samples(py, self.inner.period(), false)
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
        let dropped = self.inner.stop().map_err(errors::core(py))?;
        self.history.push(Event::Stop);
        Ok(dropped)
    }

    /// An independent copy that resumes exactly where this stream is: the
    /// same set-points, bit for bit, for the same later calls.
    ///
    /// >>> import copy, jerkplan as jp
    /// >>> s = jp.Stream(jp.Limits(1.0, 5.0, 50.0), 0.01, start=[0.0])
    /// >>> s.push([1.0]), len(s.take(10))
    /// ('from-rest', 10)
    /// >>> c = copy.copy(s)
    /// >>> bool((c.take(50).p == s.take(50).p).all()), c.time == s.time
    /// (True, True)
    fn __copy__(&self) -> Stream {
        Stream {
            inner: self.inner.clone(),
            limits: self.limits.clone(),
            angular_limits: self.angular_limits,
            shape: self.shape,
            tightness: self.tightness,
            capacity: self.capacity,
            start: self.start.clone(),
            start_orientation: self.start_orientation,
            start_state: self.start_state.clone(),
            start_angular: self.start_angular,
            history: self.history.clone(),
        }
    }

    /// As :meth:`__copy__` (a stream holds no Python objects to copy deeper).
    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Stream {
        self.__copy__()
    }

    /// Pickling: the constructor's arguments and the history of pushes,
    /// stops and runs of set-points (one entry per run, however long), which
    /// unpickling replays: the restored stream resumes exactly where this one
    /// was, bit for bit. Its size grows with the pushes and stops, not with
    /// the set-points; unpickling takes the time of the set-points replayed
    /// (about 0.3 µs each: 0.30 s for a million ticks, measured).
    ///
    /// >>> import pickle, jerkplan as jp
    /// >>> s = jp.Stream(jp.Limits(1.0, 5.0, 50.0), 0.01, start=[0.0])
    /// >>> s.push([1.0]), len(s.take(10))
    /// ('from-rest', 10)
    /// >>> r = pickle.loads(pickle.dumps(s))
    /// >>> r.time == s.time, bool((r.take(50).p == s.take(50).p).all())
    /// (True, True)
    fn __reduce__(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let f = py
            .import("jerkplan._jerkplan")?
            .getattr("_restore_stream")?
            .unbind();
        let limits = self.limits(py)?;
        let history: Vec<Py<PyAny>> = self
            .history
            .iter()
            .map(|e| e.to_py(py))
            .collect::<PyResult<_>>()?;
        let args = (
            limits,
            self.inner.period(),
            self.start.clone(),
            self.shape.name(),
            self.capacity,
            self.tightness,
            self.start_orientation,
            self.angular_limits,
            self.start_state.as_ref().map(|(v, _)| v.clone()),
            self.start_state.as_ref().map(|(_, a)| a.clone()),
            self.start_angular,
            history,
        )
            .into_pyobject(py)?;
        Ok((f, args.into_any().unbind()))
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

    /// What is proven of the velocity norm of a take-over's stop first
    /// (design §11), as ``(t_in, peak)``: ``|v| <= vmax`` from ``t_in`` (s,
    /// from the first set-point) on, and ``|v| <= peak`` over the whole stop.
    /// Only a take-over (``start_velocity``, ``start_acceleration``) under
    /// :class:`Limits` that stops first (an acceleration across the
    /// velocity, or a braking start that would turn back on the line) has
    /// one; ``t_in`` is 0 where the stop is within ``vmax`` throughout, and
    /// above 0 for a start outside the velocity limit's reach (at or near
    /// ``vmax`` with a large acceleration across), braked back inside.
    /// ``None`` otherwise: at rest, on the line of the velocity (the
    /// any-state segment keeps the limits itself), under
    /// :class:`AxisLimits` (each axis within its own).
    ///
    /// >>> import jerkplan as jp
    /// >>> s = jp.Stream(jp.Limits(0.1, 5.0, 50.0), 0.001, start=[0.0, 0.0],
    /// ...               shape="constant-jerk", start_velocity=[0.1, 0.0],
    /// ...               start_acceleration=[0.0, 4.0])
    /// >>> t_in, peak = s.take_over_proof
    /// >>> round(t_in, 3), round(peak, 3)
    /// (0.156, 0.176)
    /// >>> jp.Stream(jp.Limits(0.1, 5.0, 50.0), 0.001, start=[0.0]).take_over_proof is None
    /// True
    #[getter]
    fn take_over_proof(&self) -> Option<(f64, f64)> {
        self.inner.take_over_proof().map(|p| (p.t_in, p.peak))
    }

    /// What is proven of a rotating take-over's angular brake (design §11,
    /// "A rotating arm"): ``(t_in, peak)`` as :attr:`take_over_proof`, of
    /// ``|ω|`` under ``angular_limits``: within its ``vmax`` from ``t_in``
    /// on (0: throughout), at most ``peak`` over the brake; ``|dω|`` and
    /// ``|ddω|`` within ``amax`` and ``jmax`` throughout. ``None`` without
    /// a start angular velocity or acceleration. :attr:`take_over_proof`
    /// is the translation's.
    ///
    /// >>> import jerkplan as jp
    /// >>> s = jp.Stream(jp.Limits(1.0, 5.0, 50.0), 0.001, start=[0.0, 0.0],
    /// ...               shape="constant-jerk", start_orientation=[1, 0, 0, 0],
    /// ...               angular_limits=jp.Limits(0.1, 5.0, 50.0),
    /// ...               start_angular_velocity=[0.0, 0.0, 0.1],
    /// ...               start_angular_acceleration=[4.0, 0.0, 0.0])
    /// >>> t_in, peak = s.take_over_angular_proof
    /// >>> round(t_in, 3), round(peak, 3)
    /// (0.156, 0.176)
    /// >>> s.take_over_proof is None
    /// True
    #[getter]
    fn take_over_angular_proof(&self) -> Option<(f64, f64)> {
        self.inner.take_over_angular_proof().map(|p| (p.t_in, p.peak))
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
});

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
    /// A set-point without orientation or piece (the through stream's).
    pub(crate) fn plain(
        py: Python<'_>,
        t: f64,
        status: Status,
        [p, v, a, j]: [Vec<f64>; 4],
    ) -> SetPoint {
        let row = |mut x: Vec<f64>| {
            unsigned_zeros(&mut x);
            PyArray1::from_vec(py, x).unbind()
        };
        SetPoint {
            t,
            status: status.name(),
            p: row(p),
            v: row(v),
            a: row(a),
            j: row(j),
            piece: None,
            orientation: None,
        }
    }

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

/// For the module: the classes, exceptions and constants.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<Stream>()?;
    m.add_function(pyo3::wrap_pyfunction!(_restore_stream, m)?)?;
    m.add_class::<SetPoint>()?;
    // Shown as `jerkplan.WindowFullError`, where users import it from.
    let window_full = py.get_type::<errors::WindowFullError>();
    window_full.setattr("__module__", "jerkplan")?;
    m.add("WindowFullError", window_full)?;
    let stopping = py.get_type::<errors::StoppingError>();
    stopping.setattr("__module__", "jerkplan")?;
    m.add("StoppingError", stopping)?;
    m.add("MAX_STREAM_AXES", MAX_STREAM_AXES)?;
    m.add("MAX_STREAM_CAPACITY", MAX_STREAM_CAPACITY)?;
    Ok(())
}
