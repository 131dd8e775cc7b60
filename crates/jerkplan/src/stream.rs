//! Online planning (thesis ch. 2, Fig. 1; design §1): way points arrive while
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
//! [`StreamBuffers`], in practice a [`crate::storage::StreamStorage`]:
//! [`ArrayBuffers`] is a fixed capacity chosen at compile time), so the
//! stream allocates nothing; every call does bounded work (a re-plan is one
//! path plan over at most the window's capacity).

use crate::error::{Error, Field};
use crate::limits::{check_positive, Limits};
use crate::orientation::{AngularState, Orientations, RotationPlan};
use crate::path::{
    plan_path, plan_path_continuing, plan_path_oriented, plan_path_oriented_continuing, AxisLimits,
    Path, PathLimits, PathOptions, PathPiece, WaypointPlan,
};
use crate::sampling::is_end;
use crate::segment::stop_distance_from;
use crate::shape::Shape;
use crate::storage::StreamSizes;
pub use crate::storage::{ArrayBuffers, OrientedArrayBuffers};
use crate::tolerance::{LINE_END_RELATIVE, PIN_RELATIVE, STOP_LENGTH_RELATIVE, STOP_POINT_ULPS};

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

/// Orientation storage of one window: a quaternion `(w, x, y, z)` per way
/// point (`4·capacity` numbers) and the rotation slots.
#[derive(Debug)]
pub struct OrientationWindow<'a> {
    /// Quaternions, way point after way point, as pushed.
    pub quaternions: &'a mut [f64],
    /// The planner's rotation slots.
    pub rotations: &'a mut [RotationPlan],
}

/// The caller's storage for a stream: two windows of equal capacity.
/// [`StreamStorage`] implements it over any [`Memory`] (fixed arrays, the
/// caller's slices, the heap); implement it yourself only for a layout of
/// your own. [`Stream::new`] checks `dim` and `capacity` with
/// [`StreamSizes::new`]; every access is bounds-checked regardless.
///
/// [`StreamStorage`]: crate::storage::StreamStorage
/// [`Memory`]: crate::storage::Memory
pub trait StreamBuffers {
    /// Dimension of the way points.
    fn dim(&self) -> usize;
    /// Way points per window (the re-plan start point included).
    fn capacity(&self) -> usize;
    /// Whether [`StreamBuffers::windows_oriented`] gives orientation
    /// storage. The default has none.
    fn oriented(&self) -> bool {
        false
    }
    /// The planner's slots of both windows, to read.
    fn plans(&self) -> [&[WaypointPlan]; 2];
    /// Both windows at once (disjoint).
    fn windows(&mut self) -> [Window<'_>; 2];
    /// Both windows with their orientation storage, for
    /// [`Stream::new_oriented`]. The default has none.
    fn windows_oriented(&mut self) -> ([Window<'_>; 2], Option<[OrientationWindow<'_>; 2]>) {
        (self.windows(), None)
    }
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

impl LateReason {
    /// The stable name: `decelerating`, `cannot-reach-blend`.
    pub const fn name(self) -> &'static str {
        match self {
            LateReason::Decelerating => "decelerating",
            LateReason::CannotReachBlend => "cannot-reach-blend",
        }
    }
}

impl PushOutcome {
    /// Every outcome, in the order of their C numbers.
    pub const ALL: [PushOutcome; 4] = [
        PushOutcome::Blended,
        PushOutcome::FromRest,
        PushOutcome::StopsAtPrevious(LateReason::Decelerating),
        PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend),
    ];

    /// The stable name every binding uses: `blended`, `from-rest`,
    /// `stops-at-previous-decelerating`,
    /// `stops-at-previous-cannot-reach-blend` (`stops-at-previous-` and the
    /// [`LateReason::name`]).
    ///
    /// ```
    /// use jerkplan::stream::{LateReason, PushOutcome};
    /// let late = PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend);
    /// assert_eq!(late.name(), "stops-at-previous-cannot-reach-blend");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            PushOutcome::Blended => "blended",
            PushOutcome::FromRest => "from-rest",
            PushOutcome::StopsAtPrevious(LateReason::Decelerating) => {
                "stops-at-previous-decelerating"
            }
            PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend) => {
                "stops-at-previous-cannot-reach-blend"
            }
        }
    }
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

impl Status {
    /// Every status, in the order of their C numbers.
    pub const ALL: [Status; 3] = [Status::Done, Status::Moving, Status::Stopping];

    /// The stable name every binding uses: `done`, `moving`, `stopping`.
    ///
    /// ```
    /// use jerkplan::stream::Status;
    /// assert_eq!(Status::Stopping.name(), "stopping");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            Status::Done => "done",
            Status::Moving => "moving",
            Status::Stopping => "stopping",
        }
    }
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
    /// Motion end (translation, or a rotation outlasting it).
    duration: f64,
    start_speed: f64,
    /// Acceleration along the first line at the start: zero but for a stop
    /// planned from the next tick on a line (issue 8).
    start_accel: f64,
    /// Section 0's rotation was carried over from the previous path.
    carried: bool,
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

    /// Whether the path is over at tick `k`: the sampling rule's end, a
    /// tick within `ε·dt` before the motion's end counting as the end
    /// ([`crate::sampling::is_end`]).
    fn over(&self, k: u64, dt: f64) -> bool {
        is_end(self.local(k, dt), self.duration, dt)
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
    /// Acceleration along the line there (zero at the control points
    /// [`find_restart`] gives).
    accel: f64,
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
        let length = cps.last().map_or(0.0, |c| c.p);
        for (k, cp) in cps.iter().enumerate() {
            let last = k + 1 == cps.len();
            // A line's end is a restart only where no blend follows (its
            // geometry must stay as planned): a stop, or a collinear
            // pass-through, where the arm is at way point i + 1 itself.
            if cp.a != 0.0 || (last && blend_follows) {
                continue;
            }
            // A control point a round-off cruise away from the line's end
            // (the line reaches its end speed just in time) is the end.
            if !last && length - cp.p <= LINE_END_RELATIVE * length {
                continue;
            }
            // A line stretched in time for a rotation is not re-planned
            // midway (a fresh plan from there would arrive early, and the
            // rotation in progress with it): only its final stop counts.
            if w.stretched && !last {
                continue;
            }
            let tau = w.line_t0 + cp.t;
            if tau < tau_now {
                continue;
            }
            return Some(if last {
                // At way point i + 1: a stop, or passing through.
                Restart {
                    tau,
                    next: i + 2,
                    on_point: true,
                    speed: cp.v.abs(),
                    accel: 0.0,
                }
            } else if k == 0 && cp.v == 0.0 {
                // At rest at way point i (a start or a stop).
                Restart {
                    tau,
                    next: i + 1,
                    on_point: true,
                    speed: 0.0,
                    accel: 0.0,
                }
            } else {
                Restart {
                    tau,
                    next: i + 1,
                    on_point: false,
                    speed: cp.v,
                    accel: 0.0,
                }
            });
        }
    }
    None
}

/// The restart at path-local time `tau` itself (the next tick) when the arm
/// is then on a line piece, moving: not in a blend (its curve must stay as
/// planned), not on a line stretched in time for a rotation (see
/// [`find_restart`]), and with a speed `> 0` along the line. Its speed and
/// acceleration are the line's own profile at `tau` (`Path::at` there is
/// this state times the line's direction).
fn tick_restart(plans: &[WaypointPlan], tau: f64) -> Option<Restart> {
    let n = plans.len();
    for (i, w) in plans.iter().enumerate().take(n.saturating_sub(1)) {
        let Some(line) = w.line else { continue };
        let local = tau - w.line_t0;
        if !(local >= 0.0 && local < line.duration()) {
            continue;
        }
        if w.stretched {
            return None;
        }
        let s = line.at(local);
        return (s.v > 0.0 && s.v.is_finite() && s.a.is_finite()).then_some(Restart {
            tau,
            next: i + 1,
            on_point: false,
            speed: s.v,
            accel: s.a,
        });
    }
    None
}

/// Whether, for a tick restart `r` on line `r.next − 1`, the stop from that
/// line's next zero-acceleration restart ([`find_restart`]) reaches rest
/// sooner than the quickest stop from `r` itself: the restart lies on the
/// same line and its stop fits there, or the line already comes to rest at
/// its end way point. Durations from `r.tau`.
fn later_stop_is_quicker(plans: &[WaypointPlan], shape: Shape, r: &Restart) -> bool {
    let i = r.next - 1;
    let Some(w) = plans.get(i) else { return false };
    let (Some(line), Some(lim)) = (w.line, w.limits) else {
        return false;
    };
    let (_, t_now) = stop_distance_from(&lim, shape, r.speed, r.accel);
    let Some(later) = find_restart(plans, r.tau) else {
        return false;
    };
    let length = line.control_points().last().map_or(0.0, |c| c.p);
    let t_later = if later.next == r.next && !later.on_point {
        let (need, t) = stop_distance_from(&lim, shape, later.speed, 0.0);
        let rem = length - line.at(later.tau - w.line_t0).p;
        if need > rem {
            return false;
        }
        later.tau - r.tau + t
    } else if later.next == r.next + 1 && later.on_point && later.speed == 0.0 {
        // The line stops at its end way point anyway.
        later.tau - r.tau
    } else {
        return false;
    };
    t_later < t_now
}

/// Why a window could not be planned.
enum PlanError {
    Core(Error),
    /// A carried rotation's section no longer ends when the arm passes way
    /// point 1 (the first corner changed): the caller falls back to a stop.
    PinBroken,
}

impl From<Error> for PlanError {
    fn from(e: Error) -> Self {
        PlanError::Core(e)
    }
}

/// Orientation context of a re-plan: the window's orientation storage,
/// the angular limits and the rotation carried into section 0.
struct Orient<'w, 'a> {
    window: &'w mut OrientationWindow<'a>,
    limits: Limits,
    carried: Option<RotationPlan>,
}

/// Plans `window[..n]` (requests in its tightness and speeds), starting at
/// `start = (speed, acceleration)` along the first line; returns when the motion ends (translation, or a rotation
/// outlasting it).
fn plan_window(
    limits: &StreamLimits,
    shape: Shape,
    dim: usize,
    w: &mut Window<'_>,
    orient: Option<&mut Orient<'_, '_>>,
    n: usize,
    start: (f64, f64),
) -> Result<f64, PlanError> {
    let (start_speed, start_accel) = start;
    let lim = limits.path_limits()?;
    let pts = w.points.get(..n * dim).ok_or(Error::OutOfRange)?;
    let opts = PathOptions {
        tightness: 0.0,
        tightness_per_waypoint: Some(w.tightness.get(..n).ok_or(Error::OutOfRange)?),
        speeds: Some(w.speeds.get(..n).ok_or(Error::OutOfRange)?),
        shape,
    };
    let plans = w.plans.get_mut(..n).ok_or(Error::OutOfRange)?;
    let Some(o) = orient else {
        let path = if start_speed > 0.0 {
            plan_path_continuing(pts, dim, &lim, &opts, start_speed, start_accel, plans)?
        } else {
            plan_path(pts, dim, &lim, &opts, plans)?
        };
        return Ok(path.duration());
    };
    let q = o.window.quaternions.get(..4 * n).ok_or(Error::OutOfRange)?;
    let rots = o.window.rotations.get_mut(..n).ok_or(Error::OutOfRange)?;
    let orientations = Orientations {
        quaternions: q,
        limits: o.limits,
    };
    let path = if start_speed > 0.0 || o.carried.is_some() {
        plan_path_oriented_continuing(
            pts,
            dim,
            &lim,
            &opts,
            &orientations,
            start_speed,
            start_accel,
            o.carried,
            plans,
            rots,
        )?
    } else {
        plan_path_oriented(pts, dim, &lim, &opts, &orientations, plans, rots)?
    };
    if let (Some(c), true) = (o.carried, n > 2) {
        // The carried rotation ends when the arm was to pass way point 1;
        // the pinned first corner must keep it so.
        let end = c.t0 + c.stretch * c.min_duration();
        let pass = path
            .waypoint(1)
            .map_or(f64::NAN, |w| w.t0 + 0.5 * w.blend_duration);
        if !(libm::fabs(pass - end) <= PIN_RELATIVE * path.duration().max(f64::MIN_POSITIVE)) {
            return Err(PlanError::PinBroken);
        }
    }
    Ok(path.motion_end())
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
// Clone (with clonable buffers): a copy resumes exactly where the original
// is, giving bit-identical set-points (the Python binding's `copy.copy`).
#[derive(Clone, Debug)]
pub struct Stream<B: StreamBuffers> {
    buf: B,
    limits: StreamLimits,
    /// Angular limits: the stream carries orientations.
    angular: Option<Limits>,
    shape: Shape,
    tightness: f64,
    period: f64,
    tick: u64,
    active: Plan,
    pending: Option<Plan>,
    stopping: bool,
    piece: Option<PathPiece>,
    orientation: Option<AngularState>,
}

/// The two windows of a re-plan: source (being executed or extended) and
/// destination, with their orientation storage when the stream has it.
struct Pair<'a> {
    src: Window<'a>,
    dst: Window<'a>,
    osrc: Option<OrientationWindow<'a>>,
    odst: Option<OrientationWindow<'a>>,
}

fn pair<B: StreamBuffers>(buf: &mut B, src: usize) -> Pair<'_> {
    let ([w0, w1], o) = buf.windows_oriented();
    let (src_w, dst_w) = if src == 0 { (w0, w1) } else { (w1, w0) };
    let (osrc, odst) = match o {
        Some([o0, o1]) if src == 0 => (Some(o0), Some(o1)),
        Some([o0, o1]) => (Some(o1), Some(o0)),
        None => (None, None),
    };
    Pair {
        src: src_w,
        dst: dst_w,
        osrc,
        odst,
    }
}

impl<B: StreamBuffers> Stream<B> {
    /// A stream at rest at `start`, emitting a set-point every `period`;
    /// `tightness` is the default for way points pushed without one.
    pub fn new(
        buffers: B,
        limits: StreamLimits,
        period: f64,
        shape: Shape,
        tightness: f64,
        start: &[f64],
    ) -> Result<Self, Error> {
        Self::build(buffers, limits, None, period, shape, tightness, start)
    }

    /// A stream that also carries orientations (design §5): at rest at
    /// `start` with orientation `start_q` (a quaternion `(w, x, y, z)`,
    /// normalised here), under `angular_limits`. Way points are then pushed
    /// with [`Stream::push_oriented`]; the buffers must provide orientation
    /// storage ([`OrientedArrayBuffers`]).
    #[allow(clippy::too_many_arguments)]
    pub fn new_oriented(
        buffers: B,
        limits: StreamLimits,
        angular_limits: Limits,
        period: f64,
        shape: Shape,
        tightness: f64,
        start: &[f64],
        start_q: &[f64; 4],
    ) -> Result<Self, Error> {
        let mut s = Self::build(
            buffers,
            limits,
            Some(angular_limits),
            period,
            shape,
            tightness,
            start,
        )?;
        check_quaternion(start_q, Field::StartOrientation)?;
        let (_, o) = s.buf.windows_oriented();
        let Some([o0, _]) = o else {
            return Err(Error::WrongLength {
                field: Field::Orientation,
                expected: 4,
                actual: 0,
            });
        };
        write_quaternion(o0.quaternions, 0, start_q);
        // A one-point plan: at rest in this orientation.
        s.orientation = Some(AngularState {
            q: normalised(start_q),
            ..AngularState::default()
        });
        Ok(s)
    }

    fn build(
        mut buffers: B,
        limits: StreamLimits,
        angular: Option<Limits>,
        period: f64,
        shape: Shape,
        tightness: f64,
        start: &[f64],
    ) -> Result<Self, Error> {
        check_positive(period, Field::Period)?;
        // t = k·period must stay finite for every tick count k: u64::MAX
        // ticks of at most 9e288 each.
        if !(period * u64::MAX as f64).is_finite() {
            return Err(Error::OutOfRange);
        }
        if !tightness.is_finite() {
            return Err(Error::NotFinite {
                field: Field::Tightness,
                value: tightness,
            });
        }
        if tightness < 0.0 {
            return Err(Error::NotPositive {
                field: Field::Tightness,
                value: tightness,
            });
        }
        let dim = StreamSizes::new(buffers.dim(), buffers.capacity(), buffers.oriented())?.dim;
        if let StreamLimits::PerAxis { n, .. } = limits {
            if n != dim {
                return Err(Error::WrongLength {
                    field: Field::Limits,
                    expected: dim,
                    actual: n,
                });
            }
        }
        check_point(start, dim, Field::Start, Field::Dimension)?;
        let [w0, _] = buffers.windows();
        for (d, s) in w0.points.iter_mut().zip(start) {
            *d = *s;
        }
        Ok(Stream {
            buf: buffers,
            limits,
            angular,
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
                start_accel: 0.0,
                carried: false,
            },
            pending: None,
            stopping: false,
            piece: None,
            orientation: None,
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

    /// Way points per window (the re-plan start point included).
    pub fn capacity(&self) -> usize {
        self.buf.capacity()
    }

    /// The path that will be executed last (pending, else active).
    fn last_plan(&self) -> Plan {
        self.pending.unwrap_or(self.active)
    }

    /// Time left until the end of the known motion (0 at rest).
    pub fn time_to_end(&self) -> f64 {
        let p = self.last_plan();
        if p.over(self.tick, self.period) {
            return 0.0;
        }
        (p.duration - p.local(self.tick, self.period)).max(0.0)
    }

    /// Way points of the known motion not yet passed (a blended way point
    /// counts as passed at the middle of its blend).
    pub fn queued(&self) -> usize {
        let p = self.last_plan();
        let tau = p.local(self.tick, self.period);
        let [w0, w1] = self.buf.plans();
        let plans = if p.window == 0 { w0 } else { w1 };
        plans
            .get(1..p.n)
            .unwrap_or(&[])
            .iter()
            .filter(|x| x.t0 + 0.5 * x.blend_duration > tau)
            .count()
    }

    /// What the stream is doing at [`Stream::time`].
    pub fn status(&self) -> Status {
        self.status_at(self.tick)
    }

    /// The piece the last set-point came from.
    pub fn current_piece(&self) -> Option<PathPiece> {
        self.piece
    }

    /// Orientation, angular velocity, acceleration and jerk of the last
    /// set-point (`None` for a stream without orientations).
    pub fn orientation(&self) -> Option<AngularState> {
        self.orientation
    }

    /// Adds a way point at the end of the motion (`speed`: requested speed
    /// through it, absolute; `tightness`: its blend distance, default the
    /// stream's). Refused when the window is full ([`Error::WindowFull`]) or
    /// while stopping ([`Error::Stopping`]); nothing is ever dropped or
    /// reordered. A stream with orientations takes [`Stream::push_oriented`].
    pub fn push(
        &mut self,
        point: &[f64],
        speed: Option<f64>,
        tightness: Option<f64>,
    ) -> Result<PushOutcome, Error> {
        if self.angular.is_some() {
            return Err(Error::WrongLength {
                field: Field::PointOrientation,
                expected: 4,
                actual: 0,
            });
        }
        self.push_inner(point, None, speed, tightness)
            .map_err(repeats_previous)
    }

    /// [`Stream::push`] with the orientation `q` (a quaternion `(w, x, y,
    /// z)`) to reach at the way point. The rotation toward it starts when
    /// the arm passes the previous way point and ends when it passes this
    /// one; a rotation in progress is never changed by a re-plan, so the
    /// first corner after the re-plan point keeps its planned timing (if
    /// that corner is the previous last way point, the arm stops there:
    /// [`LateReason::CannotReachBlend`]).
    pub fn push_oriented(
        &mut self,
        point: &[f64],
        q: &[f64; 4],
        speed: Option<f64>,
        tightness: Option<f64>,
    ) -> Result<PushOutcome, Error> {
        if self.angular.is_none() {
            return Err(Error::WrongLength {
                field: Field::PointOrientation,
                expected: 0,
                actual: 4,
            });
        }
        check_quaternion(q, Field::PointOrientation)?;
        self.push_inner(point, Some(q), speed, tightness)
            .map_err(repeats_previous)
    }

    fn push_inner(
        &mut self,
        point: &[f64],
        q: Option<&[f64; 4]>,
        speed: Option<f64>,
        tightness: Option<f64>,
    ) -> Result<PushOutcome, Error> {
        let dim = self.buf.dim();
        check_point(point, dim, Field::Point, Field::Point)?;
        let speed = speed.unwrap_or(f64::INFINITY);
        if speed.is_nan() || speed < 0.0 {
            return Err(Error::NotPositive {
                field: Field::PointSpeed,
                value: speed,
            });
        }
        let tight = tightness.unwrap_or(self.tightness);
        if !tight.is_finite() {
            return Err(Error::NotFinite {
                field: Field::Tightness,
                value: tight,
            });
        }
        if tight < 0.0 {
            return Err(Error::NotPositive {
                field: Field::Tightness,
                value: tight,
            });
        }
        if self.stopping && self.status() != Status::Done {
            return Err(Error::Stopping);
        }
        self.stopping = false;
        let capacity = self.buf.capacity();
        let (limits, shape, angular) = (self.limits, self.shape, self.angular);

        if let Some(pending) = self.pending {
            // Not started: extend it in place from its own start.
            let n = pending.n + 1;
            if n > capacity {
                return Err(Error::WindowFull { capacity });
            }
            // Same window on both sides: `dst` is the pending one.
            let Pair {
                src: _,
                dst: mut w,
                osrc: _,
                odst: mut ow,
            } = pair(&mut self.buf, 1 - pending.window);
            write_waypoint(&mut w, dim, pending.n, point, tight, speed);
            let carried = match (&mut ow, q) {
                (Some(o), Some(q)) => {
                    write_quaternion(o.quaternions, pending.n, q);
                    pending
                        .carried
                        .then(|| o.rotations.first().copied())
                        .flatten()
                }
                _ => None,
            };
            let mut orient = match (ow.as_mut(), angular) {
                (Some(window), Some(limits)) => Some(Orient {
                    window,
                    limits,
                    carried,
                }),
                _ => None,
            };
            let planned = plan_with_fallback(
                &limits,
                shape,
                dim,
                &mut w,
                orient.as_mut(),
                n,
                (pending.start_speed, pending.start_accel),
            );
            let (duration, outcome) = match planned {
                Ok(x) => x,
                Err(e) => {
                    // Re-plan the previous list (it was feasible) so the
                    // slots match `pending` again, and refuse the point.
                    plan_window(
                        &limits,
                        shape,
                        dim,
                        &mut w,
                        orient.as_mut(),
                        pending.n,
                        (pending.start_speed, pending.start_accel),
                    )
                    .map_err(|_| e)?;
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
        let Pair {
            src,
            mut dst,
            osrc,
            mut odst,
        } = pair(&mut self.buf, src_i);
        let at_rest = active.n < 2 || is_end(tau_now, active.duration, self.period);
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
            accel: 0.0,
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
        // With orientations, a restart on a line carries the rotation in
        // progress on it (section r.next − 1), re-timed to the new start.
        // (A section without rotation needs no carrying: it is at rest.)
        let carried = osrc.as_ref().and_then(|o| carried_rotation(o, &r));
        if let (Some(os), Some(od)) = (&osrc, &mut odst) {
            // Way point 0's orientation: the carried section's start, or
            // the way point the arm rests at.
            // Aligned as the running plan has it, so q does not flip sign.
            let k = r.next.saturating_sub(1);
            let q0 = match (carried, active.n >= 2) {
                (Some(c), _) => c.start(),
                (None, true) => planned_quaternion(os, k),
                (None, false) => quaternion_at(os.quaternions, k),
            };
            write_quaternion(od.quaternions, 0, &q0);
        }
        for (m, k) in (r.next..active.n).enumerate() {
            let i = m + 1;
            for d in 0..dim {
                let x = src.points.get(k * dim + d).copied().unwrap_or(0.0);
                if let Some(o) = dst.points.get_mut(i * dim + d) {
                    *o = x;
                }
            }
            let mut t = src.tightness.get(k).copied().unwrap_or(0.0);
            let mut sp = src.speeds.get(k).copied().unwrap_or(f64::INFINITY);
            if i == 1 && r.speed > 0.0 {
                let planned = src.plans.get(k);
                if k + 1 < active.n {
                    // The next corner keeps the blend it was planned with,
                    // so the arm's speed can still reach it.
                    t = planned.map_or(t, |w| w.eps);
                }
                if carried.is_some() {
                    // And its speed: the carried rotation ends when the arm
                    // was to pass it (at the previous last way point: a stop).
                    sp = planned.map_or(sp, |w| w.speed);
                    if k + 1 == active.n {
                        t = 0.0;
                    }
                }
            }
            write_meta(&mut dst, i, t, sp);
            if let (Some(os), Some(od)) = (&osrc, &mut odst) {
                write_quaternion(od.quaternions, i, &quaternion_at(os.quaternions, k));
            }
        }
        write_waypoint(&mut dst, dim, n - 1, point, tight, speed);
        if let (Some(od), Some(q)) = (&mut odst, q) {
            write_quaternion(od.quaternions, n - 1, q);
        }
        let mut orient = match (odst.as_mut(), angular) {
            (Some(window), Some(limits)) => Some(Orient {
                window,
                limits,
                carried,
            }),
            _ => None,
        };
        let (duration, mut outcome) = plan_with_fallback(
            &limits,
            shape,
            dim,
            &mut dst,
            orient.as_mut(),
            n,
            (r.speed, r.accel),
        )?;
        let pinned_stop = carried.is_some() && r.next + 1 == active.n && n >= 3;
        if at_rest {
            outcome = PushOutcome::FromRest;
        } else if late {
            outcome = PushOutcome::StopsAtPrevious(LateReason::Decelerating);
        } else if pinned_stop {
            outcome = PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend);
        }
        let (k0, offset) = active.later(r.tau, self.period);
        self.pending = Some(Plan {
            window: dst_i,
            n,
            k0,
            offset,
            duration,
            start_speed: r.speed,
            start_accel: r.accel,
            carried: carried.is_some(),
        });
        Ok(outcome)
    }

    /// The quickest jerk-bounded stop along the current path. When the next
    /// tick is on a line piece (not a blend, not a line stretched for a
    /// rotation) and the quickest stop from the arm's speed and
    /// acceleration there fits before the line's blend or end way point,
    /// the arm brakes from that tick (p, v, a continuous; issue 8), unless
    /// the stop below reaches rest sooner. Otherwise, from the next
    /// zero-acceleration instant (at most one ramp or blend away), the arm
    /// decelerates on the line it is on, or — if the line is too short — on
    /// the first later line long enough, following the path's blends until
    /// then. Way points beyond the stop are discarded (also those of a
    /// re-plan not yet started); returns how many. With orientations, a
    /// rotation in progress finishes (to the next way point's orientation)
    /// with the arm at rest if the translation stops first.
    pub fn stop(&mut self) -> Result<usize, Error> {
        if self.status() == Status::Done || self.stopping {
            return Ok(0);
        }
        let queued = self.queued();
        // The stop is planned on the active path: a pending path (not yet
        // started) is dropped, and its window takes the stop. The active
        // path's next restart instant comes no later than the pending
        // path's start, which was one of them.
        self.pending = None;
        let base = self.active;
        let tau_next = base.local(self.tick, self.period);
        // Issue 8: on a line at the next tick, brake from there, from the
        // arm's full state (speed and acceleration along the line). If the
        // quickest stop does not fit on the line (before its blend, or its
        // end way point), or its plan fails, today's stop follows.
        // Where the stop from the next zero-acceleration point (today's)
        // is the quicker one — the sine and smooth stops from a non-zero
        // acceleration keep whole templates (module `anystate`), so late in
        // a ramp finishing it can win — that one is kept.
        let src_plans = self.buf.plans()[base.window].get(..base.n).unwrap_or(&[]);
        if let Some(r) = tick_restart(src_plans, tau_next)
            .filter(|r| !later_stop_is_quicker(src_plans, self.shape, r))
        {
            if let Ok(kept) = self.stop_from(base, r, true, queued) {
                return Ok(kept);
            }
        }
        let src_plans = self.buf.plans()[base.window].get(..base.n).unwrap_or(&[]);
        let Some(r) = find_restart(src_plans, tau_next).filter(|r| r.next < base.n) else {
            // Already in the final deceleration: that is the stop.
            self.stopping = true;
            return Ok(queued.saturating_sub(1));
        };
        self.stop_from(base, r, false, queued)
    }

    /// The stop from restart `r` of the active path `base`: on the line
    /// `r` is on if the quickest stop fits there, else on the first later
    /// line long enough (following the path's blends). `at_tick`: `r` is
    /// the next tick itself ([`tick_restart`]); then only its line is tried
    /// (an `Err` and nothing changed otherwise), and the new path starts at
    /// that tick exactly.
    fn stop_from(
        &mut self,
        base: Plan,
        r: Restart,
        at_tick: bool,
        queued: usize,
    ) -> Result<usize, Error> {
        let dim = self.buf.dim();
        let (limits, shape, angular) = (self.limits, self.shape, self.angular);
        let src_i = base.window;
        let dst_i = 1 - src_i;
        let Pair {
            src,
            mut dst,
            osrc,
            mut odst,
        } = pair(&mut self.buf, src_i);
        let plans = src.plans.get(..base.n).unwrap_or(&[]);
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
            // On the restart's own line from its acceleration there (zero
            // but at a tick restart), on later lines from a corner's blend
            // end (zero acceleration).
            let a = if line == first { r.accel } else { 0.0 };
            let need = w
                .limits
                .map_or(f64::INFINITY, |l| stop_distance_from(&l, shape, v, a).0);
            if need <= rem {
                stop_len = need;
                break;
            }
            if at_tick {
                return Err(Error::OutOfRange);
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
        let carried = osrc.as_ref().and_then(|o| carried_rotation(o, &r));
        let aligned = |k: usize| {
            osrc.as_ref()
                .map_or([1.0, 0.0, 0.0, 0.0], |o| planned_quaternion(o, k))
        };
        let mut n = 0;
        let q0 = carried.map_or_else(|| aligned(first), |c| c.start());
        put(
            &mut dst,
            dim,
            &mut n,
            x0.get(..dim).unwrap_or(&[]),
            0.0,
            f64::INFINITY,
        );
        if let Some(od) = &mut odst {
            write_quaternion(od.quaternions, 0, &q0);
        }
        for k in first + 1..=line {
            let w = plans.get(k).ok_or(Error::OutOfRange)?;
            let pk = src
                .points
                .get(k * dim..(k + 1) * dim)
                .ok_or(Error::OutOfRange)?;
            if let Some(od) = &mut odst {
                write_quaternion(od.quaternions, n, &aligned(k));
            }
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
            let stop_len = stop_len * (1.0 + STOP_LENGTH_RELATIVE) + STOP_POINT_ULPS * scale;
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
            if let Some(od) = &mut odst {
                // On the first line the rotation in progress goes on to the
                // next way point's orientation; past a corner, none starts.
                let qs = if line == first && carried.is_some() {
                    aligned(first + 1)
                } else {
                    aligned(line)
                };
                write_quaternion(od.quaternions, n, &qs);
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
        let mut orient = match (odst.as_mut(), angular) {
            (Some(window), Some(limits)) => Some(Orient {
                window,
                limits,
                carried,
            }),
            _ => None,
        };
        let duration = if n >= 2 {
            plan_window(
                &limits,
                shape,
                dim,
                &mut dst,
                orient.as_mut(),
                n,
                (r.speed, r.accel),
            )
            .map_err(|e| match e {
                PlanError::Core(e) => e,
                PlanError::PinBroken => Error::OutOfRange,
            })?
        } else {
            0.0
        };
        // A tick restart starts at that tick exactly (its local time is
        // `tau_next`; recomputing it from `r.tau` could round to the tick
        // before, and the old path would run one tick too long).
        let (k0, offset) = if at_tick {
            (self.tick, 0.0)
        } else {
            base.later(r.tau, self.period)
        };
        self.pending = Some(Plan {
            window: dst_i,
            n,
            k0,
            offset,
            duration,
            start_speed: r.speed,
            start_accel: r.accel,
            carried: carried.is_some(),
        });
        self.stopping = true;
        // Kept: the corners passed on the way to the stop.
        Ok(queued.saturating_sub(line - first))
    }

    /// The set-point for the next tick, written into the first `dim`
    /// elements of each slice; returns its time, status and piece. With
    /// orientations, [`Stream::orientation`] then holds its orientation.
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
        let ([w0, w1], o) = self.buf.windows_oriented();
        let w = if active.window == 0 { w0 } else { w1 };
        let ow = o.map(|[o0, o1]| if active.window == 0 { o0 } else { o1 });
        let tau = active.local(k, self.period);
        let pts = w.points.get(..active.n * dim).unwrap_or(&[]);
        let plans = w.plans.get(..active.n).unwrap_or(&[]);
        let rots = match (&ow, self.angular) {
            (Some(o), Some(_)) => o.rotations.get(..active.n),
            _ => None,
        };
        self.piece = None;
        match Path::from_parts(pts, dim, plans, rots) {
            Ok(path) => {
                if !is_end(tau, path.duration(), self.period) {
                    self.piece = path.at(tau, p, v, a, j);
                } else {
                    path.at(path.duration(), p, v, a, j);
                }
                if rots.is_some() {
                    self.orientation = path.orientation_at(tau);
                }
            }
            Err(_) => {
                // One way point: at rest there, in its orientation.
                for (o, x) in p.iter_mut().zip(pts) {
                    *o = *x;
                }
                for s in [v, a, j] {
                    s.iter_mut().take(dim).for_each(|x| *x = 0.0);
                }
                if let (Some(o), Some(_)) = (&ow, self.angular) {
                    self.orientation = Some(AngularState {
                        q: normalised(&quaternion_at(o.quaternions, 0)),
                        ..AngularState::default()
                    });
                }
            }
        }
        if self.stopping && self.pending.is_none() && is_end(tau, active.duration, self.period) {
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
    mut orient: Option<&mut Orient<'_, '_>>,
    n: usize,
    start: (f64, f64),
) -> Result<(f64, PushOutcome), Error> {
    let first = match plan_window(limits, shape, dim, w, orient.as_deref_mut(), n, start) {
        Ok(d) => return Ok((d, PushOutcome::Blended)),
        Err(e) => e,
    };
    // Neither a core error nor a broken pin should survive the fallback; if
    // one does, it is reported (a broken pin as out of range: it means the
    // numbers cannot reproduce the plan already running).
    let first = match first {
        PlanError::Core(e) => e,
        PlanError::PinBroken => Error::OutOfRange,
    };
    if n < 3 {
        return Err(first);
    }
    let k = n - 2;
    let old = w.tightness.get(k).copied().unwrap_or(0.0);
    if let Some(t) = w.tightness.get_mut(k) {
        *t = 0.0;
    }
    match plan_window(limits, shape, dim, w, orient, n, start) {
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

/// The rotation in progress at a restart on a line (section `r.next − 1`),
/// re-timed to start relative to the new path; `None` at a way point (the
/// rotation is at rest there) and for a section without rotation (nothing
/// to carry, and no pin needed).
fn carried_rotation(o: &OrientationWindow<'_>, r: &Restart) -> Option<RotationPlan> {
    if r.on_point {
        return None;
    }
    let mut c = o.rotations.get(r.next.checked_sub(1)?).copied()?;
    if !(c.min_duration() > 0.0) {
        return None;
    }
    c.t0 -= r.tau;
    Some(c)
}

/// Way point `k`'s orientation as the planned path has it (normalised and
/// sign-aligned with its predecessors, so q never flips sign across a
/// re-plan); the pushed quaternion if the slot was never planned.
fn planned_quaternion(o: &OrientationWindow<'_>, k: usize) -> [f64; 4] {
    o.rotations
        .get(k)
        .map_or(quaternion_at(o.quaternions, k), |x| x.start())
}

/// A re-plan's repeated way point is the pushed point repeating the one
/// before it (the queued ones were checked when they were pushed): say so
/// in the caller's words, not by an index into the internal window.
fn repeats_previous(e: Error) -> Error {
    match e {
        Error::RepeatedWaypoint { .. } => Error::RepeatsPrevious,
        other => other,
    }
}

/// A usable quaternion: finite, not zero; errors name `field`.
fn check_quaternion(q: &[f64; 4], field: Field) -> Result<(), Error> {
    if let Some(&value) = q.iter().find(|x| !x.is_finite()) {
        return Err(Error::NotFinite { field, value });
    }
    if q.iter().all(|x| *x == 0.0) {
        return Err(Error::NotPositive { field, value: 0.0 });
    }
    Ok(())
}

/// `q / |q|` (scaled first, as the path planner does).
fn normalised(q: &[f64; 4]) -> [f64; 4] {
    let m = q.iter().fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
    if m == 0.0 {
        return [1.0, 0.0, 0.0, 0.0];
    }
    // m and the root (in [1, 2]) apart: m·root overflows near f64::MAX.
    let root = libm::sqrt(q.iter().map(|x| (x / m) * (x / m)).sum::<f64>());
    q.map(|x| (x / m) / root)
}

fn quaternion_at(qs: &[f64], i: usize) -> [f64; 4] {
    let mut q = [1.0, 0.0, 0.0, 0.0];
    if let Some(s) = qs.get(4 * i..4 * i + 4) {
        q.copy_from_slice(s);
    }
    q
}

fn write_quaternion(qs: &mut [f64], i: usize, q: &[f64; 4]) {
    if let Some(s) = qs.get_mut(4 * i..4 * i + 4) {
        s.copy_from_slice(q);
    }
}

/// `dim` finite coordinates; errors name `field` (`start` or `point`) and
/// the coordinate's index, or `length` (its length's name) for a wrong one.
fn check_point(point: &[f64], dim: usize, field: Field, length: Field) -> Result<(), Error> {
    if point.len() != dim {
        return Err(Error::WrongLength {
            field: length,
            expected: dim,
            actual: point.len(),
        });
    }
    if let Some((index, &value)) = point.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(Error::NotFiniteAt {
            field,
            index,
            value,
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

#[cfg(test)]
mod end_rule_tests {
    use super::*;
    use crate::tolerance::SAMPLE_END_RELATIVE;

    fn plan(duration: f64) -> Plan {
        Plan {
            window: 0,
            n: 2,
            k0: 0,
            offset: 0.0,
            duration,
            start_speed: 0.0,
            start_accel: 0.0,
            carried: false,
        }
    }

    /// The sampling rule of segments and paths, for ticks: a tick within
    /// `ε·period` before the motion's end is the end (status `done`), one
    /// further before it is still moving.
    #[test]
    fn a_tick_within_eps_period_of_the_end_is_the_end() {
        let period = 0.1;
        let tick10 = 10.0 * period;
        assert!(plan(tick10).over(10, period));
        assert!(plan(tick10 + 0.5 * SAMPLE_END_RELATIVE * period).over(10, period));
        assert!(!plan(tick10 + 2.0 * SAMPLE_END_RELATIVE * period).over(10, period));
        assert!(!plan(tick10).over(9, period));
    }
}
