//! Online planning (thesis ch. 2, Fig. 1; SPEC §1): way points arrive while
//! the arm moves, set-points leave at a fixed period, and the planned motion
//! always ends at rest at the last way point received.
//!
//! The stream keeps the *active* path (being executed) and at most one
//! *pending* path that takes over at a re-plan instant. A push re-plans the
//! part not yet executed from the next instant where the acceleration is
//! zero — a control point of a straight piece's profile (the start of a
//! ramp, of a cruise, of a deceleration) or the end of a blend — so p, v, a
//! stay continuous and the limits hold across re-plans. The new path starts
//! there with the arm's speed (which the look-ahead may not lower). If the
//! previous last way point can no longer be blended from that speed, the
//! new path stops there and goes on (the thesis's "too late": see
//! [`PushOutcome::StopsAtPrevious`]); that is always feasible, because it is
//! the motion already planned.
//!
//! Time is a tick count times the period (`t = k·dt`, `k: u64`): nothing
//! drifts however long it runs. Storage is the caller's (a
//! [`StreamBuffers`]; [`ArrayBuffers`] is a fixed capacity chosen at compile
//! time), so the stream allocates nothing; every call does bounded work
//! (a re-plan is one path plan over at most the window's capacity).

use crate::error::{Error, Field};
use crate::limits::{check_positive, Limits};
use crate::path::{
    plan_path, plan_path_continuing, AxisLimits, Path, PathLimits, PathOptions, PathPiece,
    WaypointPlan,
};
use crate::segment::stop_distance;
use crate::shape::Shape;

/// Most axes a stream with per-axis limits can have.
pub const MAX_STREAM_AXES: usize = 16;

/// One window of way points: the path being executed, or the pending one.
/// Every slice holds `capacity` way points (`points`: `capacity·dim`).
#[derive(Debug)]
pub struct Window<'a> {
    /// Coordinates, way point after way point.
    pub points: &'a mut [f64],
    /// Requested tightness per way point.
    pub tightness: &'a mut [f64],
    /// Requested speed per way point (`f64::INFINITY`: none).
    pub speeds: &'a mut [f64],
    /// The planner's slots.
    pub plans: &'a mut [WaypointPlan],
}

/// The caller's storage for a stream: two windows of equal capacity.
pub trait StreamBuffers {
    /// Dimension of the way points.
    fn dim(&self) -> usize;
    /// Way points per window (the re-plan start point included).
    fn capacity(&self) -> usize;
    /// Both windows at once (disjoint).
    fn windows(&mut self) -> [Window<'_>; 2];
}

/// Fixed-capacity storage: `N` way points of dimension `D` per window.
///
/// ```
/// use jerkplan::stream::{ArrayBuffers, StreamBuffers};
/// let mut b = ArrayBuffers::<3, 16>::new();
/// assert_eq!((b.dim(), b.capacity()), (3, 16));
/// assert_eq!(b.windows()[1].points.len(), 48);
/// ```
#[derive(Clone, Debug)]
pub struct ArrayBuffers<const D: usize, const N: usize> {
    points: [[[f64; D]; N]; 2],
    tightness: [[f64; N]; 2],
    speeds: [[f64; N]; 2],
    plans: [[WaypointPlan; N]; 2],
}

impl<const D: usize, const N: usize> ArrayBuffers<D, N> {
    /// Zeroed storage.
    pub fn new() -> Self {
        ArrayBuffers {
            points: [[[0.0; D]; N]; 2],
            tightness: [[0.0; N]; 2],
            speeds: [[f64::INFINITY; N]; 2],
            plans: [[WaypointPlan::default(); N]; 2],
        }
    }
}

impl<const D: usize, const N: usize> Default for ArrayBuffers<D, N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const D: usize, const N: usize> StreamBuffers for ArrayBuffers<D, N> {
    fn dim(&self) -> usize {
        D
    }

    fn capacity(&self) -> usize {
        N
    }

    fn windows(&mut self) -> [Window<'_>; 2] {
        split_windows(
            self.points.as_flattened_mut().as_flattened_mut(),
            self.tightness.as_flattened_mut(),
            self.speeds.as_flattened_mut(),
            self.plans.as_flattened_mut(),
        )
    }
}

/// Two windows from flat storage: each slice's first half is window 0, its
/// second half window 1 (`points` holds `2·capacity·dim` numbers, the others
/// `2·capacity`). For [`StreamBuffers`] implementations over owned storage,
/// such as bindings' `Vec`s.
///
/// ```
/// use jerkplan::path::WaypointPlan;
/// use jerkplan::stream::split_windows;
/// let (mut p, mut t, mut s) = ([0.0; 12], [0.0; 4], [0.0; 4]);
/// let mut w = [WaypointPlan::default(); 4];
/// let [a, b] = split_windows(&mut p, &mut t, &mut s, &mut w);
/// assert_eq!((a.points.len(), b.plans.len()), (6, 2));
/// ```
pub fn split_windows<'a>(
    points: &'a mut [f64],
    tightness: &'a mut [f64],
    speeds: &'a mut [f64],
    plans: &'a mut [WaypointPlan],
) -> [Window<'a>; 2] {
    let (p0, p1) = points.split_at_mut(points.len() / 2);
    let (t0, t1) = tightness.split_at_mut(tightness.len() / 2);
    let (s0, s1) = speeds.split_at_mut(speeds.len() / 2);
    let (w0, w1) = plans.split_at_mut(plans.len() / 2);
    [
        Window {
            points: p0,
            tightness: t0,
            speeds: s0,
            plans: w0,
        },
        Window {
            points: p1,
            tightness: t1,
            speeds: s1,
            plans: w1,
        },
    ]
}

/// Limits of a stream: path norms, or per axis (held by value).
#[derive(Clone, Copy, Debug, PartialEq)]
// By value on purpose: the stream owns its limits, no heap, no lifetime.
#[allow(clippy::large_enum_variant)]
pub enum StreamLimits {
    /// Norms of v, a, j.
    Norm(Limits),
    /// Per axis: `v[..n]`, `a[..n]`, `j[..n]`.
    PerAxis {
        /// Velocity limits.
        v: [f64; MAX_STREAM_AXES],
        /// Acceleration limits.
        a: [f64; MAX_STREAM_AXES],
        /// Jerk limits.
        j: [f64; MAX_STREAM_AXES],
        /// Number of axes.
        n: usize,
    },
}

impl StreamLimits {
    /// Per-axis limits from slices (validated like [`AxisLimits::new`]).
    pub fn per_axis(v: &[f64], a: &[f64], j: &[f64]) -> Result<Self, Error> {
        AxisLimits::new(v, a, j)?;
        if v.len() > MAX_STREAM_AXES {
            return Err(Error::WrongLength {
                field: Field::AxisMaxVelocity,
                expected: MAX_STREAM_AXES,
                actual: v.len(),
            });
        }
        let mut out = (
            [0.0; MAX_STREAM_AXES],
            [0.0; MAX_STREAM_AXES],
            [0.0; MAX_STREAM_AXES],
        );
        for (dst, src) in [(&mut out.0, v), (&mut out.1, a), (&mut out.2, j)] {
            for (d, s) in dst.iter_mut().zip(src) {
                *d = *s;
            }
        }
        Ok(StreamLimits::PerAxis {
            v: out.0,
            a: out.1,
            j: out.2,
            n: v.len(),
        })
    }

    fn path_limits(&self) -> Result<PathLimits<'_>, Error> {
        Ok(match self {
            StreamLimits::Norm(l) => PathLimits::Norm(*l),
            StreamLimits::PerAxis { v, a, j, n } => {
                let n = (*n).min(MAX_STREAM_AXES);
                PathLimits::PerAxis(AxisLimits::new(
                    v.get(..n).unwrap_or(&[]),
                    a.get(..n).unwrap_or(&[]),
                    j.get(..n).unwrap_or(&[]),
                )?)
            }
        })
    }
}

/// What a push did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PushOutcome {
    /// The previous last way point is now blended (or passed) on the way to
    /// the new one.
    Blended,
    /// The arm was at rest: a new motion starts from where it is.
    FromRest,
    /// Too late to blend: the arm stops at the previous last way point,
    /// then goes on to the new one.
    StopsAtPrevious(LateReason),
}

/// Why a way point came too late to be blended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LateReason {
    /// The arm is already in its last deceleration into the previous way
    /// point: no zero-acceleration instant is left to re-plan from.
    Decelerating,
    /// From the arm's speed at the re-plan instant, the blend the new way
    /// point asks for cannot be reached within the remaining distance.
    CannotReachBlend,
}

/// What the stream is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// At rest at the last way point; nothing left to do.
    Done,
    /// Following the path.
    Moving,
    /// Following a [`Stream::stop`] to rest.
    Stopping,
}

/// What [`Stream::next`] returns besides the state it writes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetPoint {
    /// Time of this set-point, `k·period`.
    pub t: f64,
    /// The stream's status at `t`.
    pub status: Status,
    /// The piece of the active path that holds `t` (`None` at rest).
    pub piece: Option<PathPiece>,
}

/// One path of the stream: which window, how many way points, when it
/// starts (absolute time) and its speed there.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Plan {
    window: usize,
    n: usize,
    /// Start time as `k0·period + offset`, `0 ≤ offset < period`: path-local
    /// times are then small differences, exact to their own ulps however
    /// long the stream has run (an absolute f64 time would carry errors of
    /// 1e-12 s after a few hours).
    k0: u64,
    offset: f64,
    duration: f64,
    start_speed: f64,
}

impl Plan {
    /// Path-local time of tick `k`.
    fn local(&self, k: u64, dt: f64) -> f64 {
        let dk = if k >= self.k0 {
            (k - self.k0) as f64
        } else {
            -((self.k0 - k) as f64)
        };
        dk * dt - self.offset
    }

    /// Whether the path is over at tick `k`.
    fn over(&self, k: u64, dt: f64) -> bool {
        self.local(k, dt) >= self.duration
    }

    /// `(k0, offset)` of the instant `tau` after this path's start.
    fn later(&self, tau: f64, dt: f64) -> (u64, f64) {
        let total = self.offset + tau.max(0.0);
        let whole = libm::floor(total / dt);
        let offset = (total - whole * dt).clamp(0.0, dt);
        (self.k0.saturating_add(whole as u64), offset)
    }
}

/// Where a re-plan starts on a planned path.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Restart {
    /// Path-local time.
    tau: f64,
    /// Index of the first way point after the restart point.
    next: usize,
    /// The restart point is way point `next − 1` itself (at rest there).
    on_point: bool,
    /// Speed along the line there.
    speed: f64,
}

/// The earliest zero-acceleration instant at or after `tau_now` from which
/// the path can be continued: a control point with `a = 0` of a straight
/// piece's profile, except a line's last one when a blend follows (the
/// blend's geometry must stay as planned). `None`: only the final rest
/// is left.
fn find_restart(plans: &[WaypointPlan], tau_now: f64) -> Option<Restart> {
    let n = plans.len();
    // First line that can hold tau_now: the last way point starting at or
    // before it (linear in the window: bounded by the capacity).
    let mut first = 0;
    for (i, w) in plans.iter().enumerate().take(n.saturating_sub(1)) {
        if w.t0 <= tau_now {
            first = i;
        }
    }
    for i in first..n.saturating_sub(1) {
        let w = plans.get(i)?;
        let Some(line) = w.line else { continue };
        let blend_follows = plans.get(i + 1).is_some_and(|x| x.blend_duration > 0.0);
        let cps = line.control_points();
        for (k, cp) in cps.iter().enumerate() {
            let last = k + 1 == cps.len();
            // A line's end is a restart only where the arm stops: before a
            // blend its geometry must stay as planned, and at a collinear
            // pass-through the next line starts at the same instant.
            if cp.a != 0.0 || (last && (blend_follows || cp.v != 0.0)) {
                continue;
            }
            let tau = w.line_t0 + cp.t;
            if tau < tau_now {
                continue;
            }
            return Some(if last {
                // A stop at way point i + 1.
                Restart {
                    tau,
                    next: i + 2,
                    on_point: true,
                    speed: 0.0,
                }
            } else if k == 0 && cp.v == 0.0 {
                // At rest at way point i (a start or a stop).
                Restart {
                    tau,
                    next: i + 1,
                    on_point: true,
                    speed: 0.0,
                }
            } else {
                Restart {
                    tau,
                    next: i + 1,
                    on_point: false,
                    speed: cp.v,
                }
            });
        }
    }
    None
}

/// Plans `window[..n]` (requests in its tightness and speeds), starting at
/// `start_speed`; returns the duration.
fn plan_window(
    limits: &StreamLimits,
    shape: Shape,
    dim: usize,
    w: &mut Window<'_>,
    n: usize,
    start_speed: f64,
) -> Result<f64, Error> {
    let lim = limits.path_limits()?;
    let pts = w.points.get(..n * dim).ok_or(Error::OutOfRange)?;
    let opts = PathOptions {
        tightness: 0.0,
        tightness_per_waypoint: Some(w.tightness.get(..n).ok_or(Error::OutOfRange)?),
        speeds: Some(w.speeds.get(..n).ok_or(Error::OutOfRange)?),
        shape,
    };
    let plans = w.plans.get_mut(..n).ok_or(Error::OutOfRange)?;
    let path = if start_speed > 0.0 {
        plan_path_continuing(pts, dim, &lim, &opts, start_speed, plans)?
    } else {
        plan_path(pts, dim, &lim, &opts, plans)?
    };
    Ok(path.duration())
}

/// A streaming planner over caller-provided storage.
///
/// ```
/// use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
/// use jerkplan::{Limits, Shape};
/// let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
/// let mut s = Stream::new(ArrayBuffers::<2, 8>::new(), lim, 0.001, Shape::Sine, 0.05, &[0.0, 0.0]).unwrap();
/// s.push(&[1.0, 0.0], None, None).unwrap();
/// s.push(&[1.0, 1.0], None, None).unwrap();
/// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
/// while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {}
/// assert_eq!(p, [1.0, 1.0]);
/// ```
#[derive(Debug)]
pub struct Stream<B: StreamBuffers> {
    buf: B,
    limits: StreamLimits,
    shape: Shape,
    tightness: f64,
    period: f64,
    tick: u64,
    active: Plan,
    pending: Option<Plan>,
    stopping: bool,
    piece: Option<PathPiece>,
}

impl<B: StreamBuffers> Stream<B> {
    /// A stream at rest at `start`, emitting a set-point every `period`;
    /// `tightness` is the default for way points pushed without one.
    pub fn new(
        mut buffers: B,
        limits: StreamLimits,
        period: f64,
        shape: Shape,
        tightness: f64,
        start: &[f64],
    ) -> Result<Self, Error> {
        check_positive(period, Field::Period)?;
        if !tightness.is_finite() {
            return Err(Error::NotFinite {
                field: Field::Tightness,
            });
        }
        if tightness < 0.0 {
            return Err(Error::NotPositive {
                field: Field::Tightness,
                value: tightness,
            });
        }
        let dim = buffers.dim();
        if dim == 0 || dim > MAX_STREAM_AXES {
            return Err(Error::WrongLength {
                field: Field::Dimension,
                expected: MAX_STREAM_AXES,
                actual: dim,
            });
        }
        if buffers.capacity() < 2 {
            return Err(Error::WrongLength {
                field: Field::Storage,
                expected: 2,
                actual: buffers.capacity(),
            });
        }
        if let StreamLimits::PerAxis { n, .. } = limits {
            if n != dim {
                return Err(Error::WrongLength {
                    field: Field::AxisMaxVelocity,
                    expected: dim,
                    actual: n,
                });
            }
        }
        check_point(start, dim)?;
        let [w0, _] = buffers.windows();
        for (d, s) in w0.points.iter_mut().zip(start) {
            *d = *s;
        }
        Ok(Stream {
            buf: buffers,
            limits,
            shape,
            tightness,
            period,
            tick: 0,
            active: Plan {
                window: 0,
                n: 1,
                k0: 0,
                offset: 0.0,
                duration: 0.0,
                start_speed: 0.0,
            },
            pending: None,
            stopping: false,
            piece: None,
        })
    }

    /// Time of the next set-point, `k·period`.
    pub fn time(&self) -> f64 {
        self.tick as f64 * self.period
    }

    /// The sampling period.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Dimension of the way points.
    pub fn dim(&self) -> usize {
        self.buf.dim()
    }

    /// The path that will be executed last (pending, else active).
    fn last_plan(&self) -> Plan {
        self.pending.unwrap_or(self.active)
    }

    /// Time left until the end of the known motion (0 at rest).
    pub fn time_to_end(&self) -> f64 {
        let p = self.last_plan();
        (p.duration - p.local(self.tick, self.period)).max(0.0)
    }

    /// Way points of the known motion not yet passed (a blended way point
    /// counts as passed at the middle of its blend).
    pub fn queued(&mut self) -> usize {
        let p = self.last_plan();
        let tau = p.local(self.tick, self.period);
        let [w0, w1] = self.buf.windows();
        let w = if p.window == 0 { w0 } else { w1 };
        w.plans
            .get(1..p.n)
            .unwrap_or(&[])
            .iter()
            .filter(|x| x.t0 + 0.5 * x.blend_duration > tau)
            .count()
    }

    /// What the stream is doing at [`Stream::time`].
    pub fn status(&self) -> Status {
        if self.last_plan().over(self.tick, self.period) {
            Status::Done
        } else if self.stopping {
            Status::Stopping
        } else {
            Status::Moving
        }
    }

    /// The piece the last set-point came from.
    pub fn current_piece(&self) -> Option<PathPiece> {
        self.piece
    }

    /// Adds a way point at the end of the motion (`speed`: requested speed
    /// through it, absolute; `tightness`: its blend distance, default the
    /// stream's). Refused when the window is full ([`Error::WindowFull`]) or
    /// while stopping ([`Error::Stopping`]); nothing is ever dropped or
    /// reordered.
    pub fn push(
        &mut self,
        point: &[f64],
        speed: Option<f64>,
        tightness: Option<f64>,
    ) -> Result<PushOutcome, Error> {
        let dim = self.buf.dim();
        check_point(point, dim)?;
        let speed = speed.unwrap_or(f64::INFINITY);
        if speed.is_nan() || speed < 0.0 {
            return Err(Error::OutOfDomainAt {
                field: Field::Speed,
                index: 0,
                value: speed,
            });
        }
        let tight = tightness.unwrap_or(self.tightness);
        if !tight.is_finite() || tight < 0.0 {
            return Err(Error::OutOfDomainAt {
                field: Field::Tightness,
                index: 0,
                value: tight,
            });
        }
        if self.stopping && self.status() != Status::Done {
            return Err(Error::Stopping);
        }
        self.stopping = false;
        let capacity = self.buf.capacity();
        let (limits, shape) = (self.limits, self.shape);

        if let Some(pending) = self.pending {
            // Not started: extend it in place from its own start.
            let n = pending.n + 1;
            if n > capacity {
                return Err(Error::WindowFull { capacity });
            }
            let [w0, w1] = self.buf.windows();
            let mut w = if pending.window == 0 { w0 } else { w1 };
            write_waypoint(&mut w, dim, pending.n, point, tight, speed);
            let (duration, outcome) =
                match plan_with_fallback(&limits, shape, dim, &mut w, n, pending.start_speed) {
                    Ok(x) => x,
                    Err(e) => {
                        // Re-plan the previous list (it was feasible) so the
                        // slots match `pending` again, and refuse the point.
                        plan_window(&limits, shape, dim, &mut w, pending.n, pending.start_speed)?;
                        return Err(e);
                    }
                };
            self.pending = Some(Plan {
                n,
                duration,
                ..pending
            });
            return Ok(if pending.n == 1 {
                PushOutcome::FromRest
            } else {
                outcome
            });
        }

        let active = self.active;
        let tau_now = active.local(self.tick, self.period);
        let src_i = active.window;
        let dst_i = 1 - src_i;
        let [w0, w1] = self.buf.windows();
        let (src, mut dst) = if src_i == 0 { (w0, w1) } else { (w1, w0) };
        let at_rest = active.n < 2 || tau_now >= active.duration;
        let restart = if at_rest {
            None
        } else {
            find_restart(src.plans.get(..active.n).unwrap_or(&[]), tau_now)
        };
        // No restart instant left: the arm finishes its stop at the last way
        // point first, and the new motion starts from rest there.
        let r = restart.unwrap_or(Restart {
            tau: active.duration.max(tau_now),
            next: active.n,
            on_point: true,
            speed: 0.0,
        });
        // The restart is the final rest at the previous last way point: the
        // arm is already decelerating into it.
        let late = !at_rest && r.next >= active.n;
        let n = 1 + active.n.saturating_sub(r.next) + 1;
        if n > capacity {
            return Err(Error::WindowFull { capacity });
        }
        // Way point 0 of the new path: the restart point.
        if r.on_point {
            let k = r.next.saturating_sub(1);
            for d in 0..dim {
                let x = src.points.get(k * dim + d).copied().unwrap_or(0.0);
                if let Some(o) = dst.points.get_mut(d) {
                    *o = x;
                }
            }
        } else {
            let pts = src.points.get(..active.n * dim).unwrap_or(&[]);
            let plans = src.plans.get(..active.n).unwrap_or(&[]);
            let path = Path::from_parts(pts, dim, plans, None)?;
            let mut scratch = [[0.0; MAX_STREAM_AXES]; 3];
            let [v, a, j] = &mut scratch;
            let x = dst.points.get_mut(..dim).ok_or(Error::OutOfRange)?;
            path.at(r.tau, x, v, a, j);
        }
        write_meta(&mut dst, 0, 0.0, f64::INFINITY);
        for (m, k) in (r.next..active.n).enumerate() {
            let i = m + 1;
            for d in 0..dim {
                let x = src.points.get(k * dim + d).copied().unwrap_or(0.0);
                if let Some(o) = dst.points.get_mut(i * dim + d) {
                    *o = x;
                }
            }
            let mut t = src.tightness.get(k).copied().unwrap_or(0.0);
            // The next corner keeps the blend it was planned with, so the arm's
            // speed can still reach it; the old last way point asks anew.
            if i == 1 && r.speed > 0.0 && k + 1 < active.n {
                t = src.plans.get(k).map_or(t, |w| w.eps);
            }
            write_meta(
                &mut dst,
                i,
                t,
                src.speeds.get(k).copied().unwrap_or(f64::INFINITY),
            );
        }
        write_waypoint(&mut dst, dim, n - 1, point, tight, speed);
        let (duration, mut outcome) =
            plan_with_fallback(&limits, shape, dim, &mut dst, n, r.speed)?;
        if at_rest {
            outcome = PushOutcome::FromRest;
        } else if late {
            outcome = PushOutcome::StopsAtPrevious(LateReason::Decelerating);
        }
        let (k0, offset) = active.later(r.tau, self.period);
        self.pending = Some(Plan {
            window: dst_i,
            n,
            k0,
            offset,
            duration,
            start_speed: r.speed,
        });
        Ok(outcome)
    }

    /// The quickest jerk-bounded stop along the current path: from the next
    /// zero-acceleration instant (at most one ramp or blend away), the arm
    /// decelerates on the line it is on, or — if the line is too short — on
    /// the first later line long enough, following the path's blends until
    /// then. Way points beyond the stop are discarded (also those of a
    /// re-plan not yet started); returns how many.
    pub fn stop(&mut self) -> Result<usize, Error> {
        if self.status() == Status::Done || self.stopping {
            return Ok(0);
        }
        let dim = self.buf.dim();
        let (limits, shape) = (self.limits, self.shape);
        let queued = self.queued();
        // The stop is planned on the active path: a pending path (not yet
        // started) is dropped, and its window takes the stop. The active
        // path's next restart instant comes no later than the pending
        // path's start, which was one of them.
        self.pending = None;
        let base = self.active;
        let src_i = base.window;
        let dst_i = 1 - src_i;
        let [w0, w1] = self.buf.windows();
        let (src, mut dst) = if src_i == 0 { (w0, w1) } else { (w1, w0) };
        let plans = src.plans.get(..base.n).unwrap_or(&[]);
        let Some(r) =
            find_restart(plans, base.local(self.tick, self.period)).filter(|r| r.next < base.n)
        else {
            // Already in the final deceleration: that is the stop.
            self.stopping = true;
            return Ok(queued.saturating_sub(1));
        };
        let pts = src.points.get(..base.n * dim).unwrap_or(&[]);
        let path = Path::from_parts(pts, dim, plans, None)?;
        let mut x0 = [0.0; MAX_STREAM_AXES];
        let mut scratch = [[0.0; MAX_STREAM_AXES]; 3];
        let [sv, sa, sj] = &mut scratch;
        path.at(
            r.tau,
            x0.get_mut(..dim).ok_or(Error::OutOfRange)?,
            sv,
            sa,
            sj,
        );

        // Walk the lines from the restart point until the stop fits: on the
        // first line from the restart point, on later ones from the end of
        // their corner's blend, at the speed planned there.
        let first = r.next - 1;
        let (mut line, mut v) = (first, r.speed);
        let straight =
            |w: &WaypointPlan| w.line.and_then(|l| l.control_points().last().map(|c| c.p));
        let mut rem = plans.get(first).map_or(0.0, |w| {
            straight(w).unwrap_or(0.0) - w.line.map_or(0.0, |l| l.at(r.tau - w.line_t0).p)
        });
        let mut stop_len = 0.0;
        while v > 0.0 {
            let w = plans.get(line).ok_or(Error::OutOfRange)?;
            let need = w
                .limits
                .map_or(f64::INFINITY, |l| stop_distance(&l, shape, v));
            if need <= rem {
                stop_len = need;
                break;
            }
            if line + 2 >= base.n {
                // The active path already stops at its last way point.
                self.stopping = true;
                return Ok(queued.saturating_sub(1));
            }
            line += 1;
            let w = plans.get(line).ok_or(Error::OutOfRange)?;
            v = w.speed;
            rem = straight(w).unwrap_or(0.0);
        }
        // The new path: the restart point, the corners passed (their planned
        // blends and speeds as requests, so the motion up to the stop is the
        // one already planned), and the stop point.
        let mut n = 0;
        put(
            &mut dst,
            dim,
            &mut n,
            x0.get(..dim).unwrap_or(&[]),
            0.0,
            f64::INFINITY,
        );
        for k in first + 1..=line {
            let w = plans.get(k).ok_or(Error::OutOfRange)?;
            let pk = src
                .points
                .get(k * dim..(k + 1) * dim)
                .ok_or(Error::OutOfRange)?;
            if v == 0.0 && k == line {
                // Stops exactly at this corner: it is the last way point.
                put(&mut dst, dim, &mut n, pk, 0.0, f64::INFINITY);
            } else {
                put(&mut dst, dim, &mut n, pk, w.eps, w.speed);
            }
        }
        if v > 0.0 {
            let w = plans.get(line).ok_or(Error::OutOfRange)?;
            let a = src
                .points
                .get(line * dim..(line + 1) * dim)
                .ok_or(Error::OutOfRange)?;
            let b = src
                .points
                .get((line + 1) * dim..(line + 2) * dim)
                .ok_or(Error::OutOfRange)?;
            // Distance along the edge from way point `line`. Past a corner,
            // the last line is at least the corner's blend distance long, so
            // the planner keeps that blend (its clamp is half the line).
            // The stop point's coordinates round by an ulp of their
            // magnitude, so the new line may come out that much shorter
            // than `stop_len`: lengthen it by a margin above that.
            let scale = a.iter().chain(b).fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
            let stop_len = stop_len * (1.0 + 1e-9) + 64.0 * f64::EPSILON * scale;
            let along = if line == first {
                libm::sqrt(
                    a.iter()
                        .zip(&x0)
                        .map(|(p, x)| (x - p) * (x - p))
                        .sum::<f64>(),
                ) + stop_len
            } else {
                w.eps + stop_len.max(w.eps)
            };
            let frac = (along / w.length).min(1.0);
            let mut xs = [0.0; MAX_STREAM_AXES];
            for ((o, pa), pb) in xs.iter_mut().zip(a).zip(b) {
                *o = pa + (pb - pa) * frac;
            }
            put(
                &mut dst,
                dim,
                &mut n,
                xs.get(..dim).unwrap_or(&[]),
                0.0,
                f64::INFINITY,
            );
        }
        let duration = if n >= 2 {
            plan_window(&limits, shape, dim, &mut dst, n, r.speed)?
        } else {
            0.0
        };
        let (k0, offset) = base.later(r.tau, self.period);
        self.pending = Some(Plan {
            window: dst_i,
            n,
            k0,
            offset,
            duration,
            start_speed: r.speed,
        });
        self.stopping = true;
        // Kept: the corners passed on the way to the stop.
        Ok(queued.saturating_sub(line - first))
    }

    /// The set-point for the next tick, written into the first `dim`
    /// elements of each slice; returns its time, status and piece.
    pub fn next(&mut self, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) -> SetPoint {
        let t = self.time();
        let k = self.tick;
        self.tick = self.tick.saturating_add(1);
        if let Some(pend) = self.pending {
            if pend.local(k, self.period) >= 0.0 {
                self.active = pend;
                self.pending = None;
            }
        }
        let dim = self.buf.dim();
        let active = self.active;
        let [w0, w1] = self.buf.windows();
        let w = if active.window == 0 { w0 } else { w1 };
        let tau = active.local(k, self.period);
        let pts = w.points.get(..active.n * dim).unwrap_or(&[]);
        let plans = w.plans.get(..active.n).unwrap_or(&[]);
        self.piece = None;
        match Path::from_parts(pts, dim, plans, None) {
            Ok(path) if tau < active.duration => {
                self.piece = path.at(tau, p, v, a, j);
            }
            Ok(path) => {
                path.at(path.duration(), p, v, a, j);
            }
            Err(_) => {
                // One way point: at rest there.
                for (o, x) in p.iter_mut().zip(pts) {
                    *o = *x;
                }
                for s in [v, a, j] {
                    s.iter_mut().take(dim).for_each(|x| *x = 0.0);
                }
            }
        }
        if self.stopping && self.pending.is_none() && tau >= active.duration {
            self.stopping = false;
        }
        SetPoint {
            t,
            status: self.status_at(k),
            piece: self.piece,
        }
    }

    fn status_at(&self, k: u64) -> Status {
        if self.last_plan().over(k, self.period) {
            Status::Done
        } else if self.stopping {
            Status::Stopping
        } else {
            Status::Moving
        }
    }
}

/// Plans the window; if that fails, stops at the previous last way point
/// (index `n − 2`) and plans again — the motion already planned, so
/// feasible.
fn plan_with_fallback(
    limits: &StreamLimits,
    shape: Shape,
    dim: usize,
    w: &mut Window<'_>,
    n: usize,
    start_speed: f64,
) -> Result<(f64, PushOutcome), Error> {
    match plan_window(limits, shape, dim, w, n, start_speed) {
        Ok(d) => Ok((d, PushOutcome::Blended)),
        Err(first) if n >= 3 => {
            let k = n - 2;
            let old = w.tightness.get(k).copied().unwrap_or(0.0);
            if let Some(t) = w.tightness.get_mut(k) {
                *t = 0.0;
            }
            match plan_window(limits, shape, dim, w, n, start_speed) {
                Ok(d) => Ok((
                    d,
                    PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend),
                )),
                Err(_) => {
                    if let Some(t) = w.tightness.get_mut(k) {
                        *t = old;
                    }
                    Err(first)
                }
            }
        }
        Err(e) => Err(e),
    }
}

fn check_point(point: &[f64], dim: usize) -> Result<(), Error> {
    if point.len() != dim {
        return Err(Error::WrongLength {
            field: Field::Waypoint,
            expected: dim,
            actual: point.len(),
        });
    }
    if let Some(index) = point.iter().position(|x| !x.is_finite()) {
        return Err(Error::NotFiniteAt {
            field: Field::Waypoint,
            index,
        });
    }
    Ok(())
}

/// Appends a way point at index `*n`.
fn put(w: &mut Window<'_>, dim: usize, n: &mut usize, x: &[f64], tightness: f64, speed: f64) {
    write_waypoint(w, dim, *n, x, tightness, speed);
    *n += 1;
}

fn write_meta(w: &mut Window<'_>, i: usize, tightness: f64, speed: f64) {
    if let Some(t) = w.tightness.get_mut(i) {
        *t = tightness;
    }
    if let Some(s) = w.speeds.get_mut(i) {
        *s = speed;
    }
}

fn write_waypoint(
    w: &mut Window<'_>,
    dim: usize,
    i: usize,
    point: &[f64],
    tightness: f64,
    speed: f64,
) {
    for (d, x) in point.iter().enumerate().take(dim) {
        if let Some(o) = w.points.get_mut(i * dim + d) {
            *o = *x;
        }
    }
    write_meta(w, i, tightness, speed);
}
