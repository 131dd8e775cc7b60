//! Configuration and buffers of a stream: its limits, the caller's storage
//! (two windows of way points), the checks of what is pushed, and the
//! constructors.

use super::restart::Plan;
use super::takeover::Spin;
use super::Stream;
use crate::error::{Error, Field};
use crate::limits::{check_positive, Limits};
use crate::orientation::{AngularState, RotationPlan};
use crate::path::{AxisLimits, PathLimits, WaypointPlan};
use crate::shape::Shape;
use crate::storage::StreamSizes;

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

    pub(super) fn path_limits(&self) -> Result<PathLimits<'_>, Error> {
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

/// destination, with their orientation storage when the stream has it.
pub(super) struct Pair<'a> {
    pub(super) src: Window<'a>,
    pub(super) dst: Window<'a>,
    pub(super) osrc: Option<OrientationWindow<'a>>,
    pub(super) odst: Option<OrientationWindow<'a>>,
}

pub(super) fn pair<B: StreamBuffers>(buf: &mut B, src: usize) -> Pair<'_> {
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

    /// A stream that takes over an arm already moving (issue 8): its first
    /// set-point (t = 0) is `start` with velocity `start_velocity` and
    /// acceleration `start_acceleration` (`dim` numbers each, within the
    /// limits), and p, v, a stay continuous from there.
    ///
    /// The rule: the arm goes on along the line of its velocity (of its
    /// acceleration if the velocity is zero), and the motion planned until
    /// a way point is pushed is the quickest jerk-bounded stop along that
    /// line, from the arm's speed and acceleration along it (the any-state
    /// segment, design §4). The end of that stop is the motion's first way
    /// point: a push blends it like any corner (re-planned from the next
    /// tick), passes it if the new way point lies straight ahead, or stops
    /// there and comes back if it lies behind. That rule applies when the
    /// acceleration lies along the line (to
    /// [`crate::tolerance::COLLINEAR_TOLERANCE`] of its size), as it always
    /// does in one dimension, and the stop does not turn back on it.
    ///
    /// Elsewhere — an acceleration across the velocity (a curve, which
    /// lines and blends cannot start with), or a braking start whose speed
    /// runs out before its acceleration does (about `a²/2jmax > |v|` for
    /// constant-jerk) — the stream first brings the arm to rest with the
    /// synchronised quickest stop from (v, a) ([`crate::motion::plan_motion`]
    /// with a zero target velocity; design §11), played by [`Stream::next`]
    /// before the path (no [`Stream::current_piece`] during it); the path
    /// starts at rest where it ends, so pushes meanwhile are planned from
    /// there, and [`Stream::stop`] during it keeps it. Under norm limits
    /// that stop is planned in the frame of v and a with per-axis shares of
    /// the norms (design §11). A start that no stop can keep within
    /// `vmax` (at or near it, with a large acceleration across it: `|v|`
    /// grows at once) is braked back inside: `|a|` and `|j|` keep their
    /// limits throughout, `|v|` from the brake's proven `t_in` on (design
    /// §11). The one start refused is `|a| = amax` exactly with an axis of
    /// that frame moving at zero acceleration ([`Error::OutOfDomainAt`],
    /// the start acceleration). Zero velocity and acceleration:
    /// [`Stream::new`].
    ///
    /// ```
    /// use jerkplan::stream::{ArrayBuffers, PushOutcome, Status, Stream, StreamLimits};
    /// use jerkplan::{Limits, Shape};
    /// let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    /// // Moving along x, accelerating along y: stops first.
    /// let mut s = Stream::new_moving(
    ///     ArrayBuffers::<2, 8>::new(), lim, 0.001, Shape::Sine, 0.05,
    ///     &[0.0, 0.0], &[0.5, 0.0], &[0.0, 1.0],
    /// ).unwrap();
    /// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    /// let first = s.next(&mut p, &mut v, &mut a, &mut j);
    /// assert!(first.piece.is_none() && (a[1] - 1.0).abs() < 1e-9);
    /// assert_eq!(s.push(&[1.0, 1.0], None, None), Ok(PushOutcome::FromRest));
    /// while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {}
    /// assert_eq!(p, [1.0, 1.0]);
    /// ```
    ///
    /// On the line:
    ///
    /// ```
    /// use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
    /// use jerkplan::{Limits, Shape};
    /// let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    /// // Moving at 0.5 along x, accelerating at 1 along x.
    /// let mut s = Stream::new_moving(
    ///     ArrayBuffers::<2, 8>::new(), lim, 0.001, Shape::Sine, 0.05,
    ///     &[0.0, 0.0], &[0.5, 0.0], &[1.0, 0.0],
    /// ).unwrap();
    /// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    /// s.next(&mut p, &mut v, &mut a, &mut j);
    /// assert!((v[0] - 0.5).abs() < 1e-12 && (a[0] - 1.0).abs() < 1e-9);
    /// s.push(&[1.0, 1.0], None, None).unwrap();
    /// while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {}
    /// assert_eq!(p, [1.0, 1.0]);
    /// ```
    #[allow(clippy::too_many_arguments)]
    pub fn new_moving(
        buffers: B,
        limits: StreamLimits,
        period: f64,
        shape: Shape,
        tightness: f64,
        start: &[f64],
        start_velocity: &[f64],
        start_acceleration: &[f64],
    ) -> Result<Self, Error> {
        let mut s = Self::build(buffers, limits, None, period, shape, tightness, start)?;
        s.take_over_checked(start_velocity, start_acceleration)?;
        Ok(s)
    }

    /// [`Stream::new_moving`] with orientations (issue 8): a take-over of
    /// an arm whose translation is moving (`start_velocity`,
    /// `start_acceleration`) and whose orientation `start_q` may be
    /// rotating (`start_angular_velocity`, `start_angular_acceleration`:
    /// world-frame 3-vectors, as [`Stream::orientation`] gives ω and dω,
    /// in the units of `angular_limits`). The first set-point is that
    /// state. Without rotation the translation follows the take-over's
    /// rule and the orientation stays `start_q` until a pushed way point's
    /// rotation starts (when the arm passes the take-over's first way
    /// point, the end of its stop, as at any way point: design §5, §11).
    /// A rotating arm is first brought to rest, rotation and translation
    /// together (design §11, "A rotating arm"): the angular velocity by
    /// the quickest jerk-bounded stop under the angular limits (a start
    /// outside them brought inside first), the translation by the stop
    /// first; the path starts at rest where both have ended, in the
    /// orientation the brake turned to, and pushes meanwhile are planned
    /// from there (`from-rest`).
    ///
    /// ```
    /// use jerkplan::stream::{OrientedArrayBuffers, Status, Stream, StreamLimits};
    /// use jerkplan::{Limits, Shape};
    /// let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    /// let alim = Limits::new(2.0, 10.0, 100.0).unwrap();
    /// let mut s = Stream::new_moving_oriented(
    ///     OrientedArrayBuffers::<2, 8>::new(), lim, alim, 0.001, Shape::Sine, 0.05,
    ///     &[0.0, 0.0], &[1.0, 0.0, 0.0, 0.0], &[0.5, 0.0], &[0.0, 0.0],
    ///     &[0.0, 0.0, 1.0], &[0.0, 0.0, 0.0],
    /// ).unwrap();
    /// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    /// s.next(&mut p, &mut v, &mut a, &mut j);
    /// assert!((v[0] - 0.5).abs() < 1e-12);
    /// assert!((s.orientation().unwrap().w[2] - 1.0).abs() < 1e-12);
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// s.push_oriented(&[1.0, 1.0], &[h, 0.0, 0.0, h], None, None).unwrap();
    /// while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {}
    /// let q = s.orientation().unwrap().q;
    /// assert_eq!(p, [1.0, 1.0]);
    /// assert!((q[0] - h).abs() < 1e-12 && (q[3] - h).abs() < 1e-12);
    /// ```
    #[allow(clippy::too_many_arguments)]
    pub fn new_moving_oriented(
        buffers: B,
        limits: StreamLimits,
        angular_limits: Limits,
        period: f64,
        shape: Shape,
        tightness: f64,
        start: &[f64],
        start_q: &[f64; 4],
        start_velocity: &[f64],
        start_acceleration: &[f64],
        start_angular_velocity: &[f64; 3],
        start_angular_acceleration: &[f64; 3],
    ) -> Result<Self, Error> {
        let mut s = Self::new_oriented(
            buffers,
            limits,
            angular_limits,
            period,
            shape,
            tightness,
            start,
            start_q,
        )?;
        let q0 = normalised(start_q);
        let spin = Spin::plan(
            &q0,
            start_angular_velocity,
            start_angular_acceleration,
            &angular_limits,
            shape,
        )?;
        match spin {
            None => s.take_over_checked(start_velocity, start_acceleration)?,
            Some(spin) => {
                s.check_take_over(start_velocity, start_acceleration)?;
                s.take_over_rotating(start_velocity, start_acceleration, spin)?;
                s.orientation = Some(spin.at(0.0));
            }
        }
        Ok(s)
    }

    /// A take-over's start velocity and acceleration checked (their
    /// lengths and numbers).
    fn check_take_over(
        &self,
        start_velocity: &[f64],
        start_acceleration: &[f64],
    ) -> Result<(), Error> {
        let dim = self.buf.dim();
        check_point(start_velocity, dim, Field::StartVelocity, Field::Dimension)?;
        check_point(
            start_acceleration,
            dim,
            Field::StartAcceleration,
            Field::Dimension,
        )
    }

    /// Checks a take-over's start velocity and acceleration (their
    /// lengths and numbers) and takes the arm over from them (design §11):
    /// the one path of [`Stream::new_moving`] and
    /// [`Stream::new_moving_oriented`].
    fn take_over_checked(
        &mut self,
        start_velocity: &[f64],
        start_acceleration: &[f64],
    ) -> Result<(), Error> {
        self.check_take_over(start_velocity, start_acceleration)?;
        self.take_over(start_velocity, start_acceleration)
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
                start_jerk: 0.0,
                carried: false,
            },
            pending: None,
            stopping: false,
            piece: None,
            orientation: None,
            lead: None,
            spin: None,
            brake: None,
        })
    }
}

/// A usable quaternion: finite, not zero; errors name `field`.
pub(super) fn check_quaternion(q: &[f64; 4], field: Field) -> Result<(), Error> {
    if let Some(&value) = q.iter().find(|x| !x.is_finite()) {
        return Err(Error::NotFinite { field, value });
    }
    if q.iter().all(|x| *x == 0.0) {
        return Err(Error::NotPositive { field, value: 0.0 });
    }
    Ok(())
}

/// `q / |q|` (scaled first, as the path planner does).
pub(super) fn normalised(q: &[f64; 4]) -> [f64; 4] {
    let m = q.iter().fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
    if m == 0.0 {
        return [1.0, 0.0, 0.0, 0.0];
    }
    // m and the root (in [1, 2]) apart: m·root overflows near f64::MAX.
    let root = libm::sqrt(q.iter().map(|x| (x / m) * (x / m)).sum::<f64>());
    q.map(|x| (x / m) / root)
}

pub(super) fn quaternion_at(qs: &[f64], i: usize) -> [f64; 4] {
    let mut q = [1.0, 0.0, 0.0, 0.0];
    if let Some(s) = qs.get(4 * i..4 * i + 4) {
        q.copy_from_slice(s);
    }
    q
}

pub(super) fn write_quaternion(qs: &mut [f64], i: usize, q: &[f64; 4]) {
    if let Some(s) = qs.get_mut(4 * i..4 * i + 4) {
        s.copy_from_slice(q);
    }
}

/// `dim` finite coordinates; errors name `field` (`start` or `point`) and
/// the coordinate's index, or `length` (its length's name) for a wrong one.
pub(super) fn check_point(
    point: &[f64],
    dim: usize,
    field: Field,
    length: Field,
) -> Result<(), Error> {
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
pub(super) fn put(
    w: &mut Window<'_>,
    dim: usize,
    n: &mut usize,
    x: &[f64],
    tightness: f64,
    speed: f64,
) {
    write_waypoint(w, dim, *n, x, tightness, speed);
    *n += 1;
}

pub(super) fn write_meta(w: &mut Window<'_>, i: usize, tightness: f64, speed: f64) {
    if let Some(t) = w.tightness.get_mut(i) {
        *t = tightness;
    }
    if let Some(s) = w.speeds.get_mut(i) {
        *s = speed;
    }
}

pub(super) fn write_waypoint(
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
