//! Many axes from any state to any state, synchronised (design §10): one
//! 1-D plan per axis (the any-state segment of design §8 in its
//! prescribed-duration form, [`crate::timed`], design §9), or one 1-D plan
//! along a straight line in joint space (eq. 14, `p(t) = p1 + u·s(t)`, as
//! a path's line).
//!
//! Steps (each a function below): check the request → each axis's
//! reachable durations → the common duration (the smallest `T` no axis
//! blocks) → each axis planned to end at `T`. With `sync = Phase` and a
//! collinear request, one profile `s(t)` along the line instead, under the
//! limits projected on the line (design §5).
//!
//! Bounded work, no allocation: at most [`MAX_AXES`] axes, held by value.

use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::path::AxisLimits;
use crate::quintic::State;
use crate::sampling::{sample_count, SampleTimes};
use crate::segment::Segment;
use crate::shape::Shape;
use crate::timed::{plan_segment_timed, reachable_durations, Reachable};
use crate::tolerance::PHASE_COLLINEAR_RELATIVE;
use crate::velocity::{plan_velocity_timed, reachable_velocity_durations};
use libm::{fabs, sqrt};

/// Most axes a [`Motion`] holds: a 6- or 7-joint arm on a gantry with
/// room to spare (the stream's [`crate::stream::MAX_STREAM_AXES`]).
pub const MAX_AXES: usize = crate::stream::MAX_STREAM_AXES;

/// How the axes of a motion are timed against each other.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Sync {
    /// Every axis ends at the same instant: the smallest duration at or
    /// above every axis's minimum (and the prescribed one) that every axis
    /// can reach exactly.
    #[default]
    Time,
    /// Where the request is collinear (the start velocity, start
    /// acceleration and target velocity along the displacement, e.g. rest to
    /// rest), one profile along the straight line in joint space, so every
    /// axis moves in proportion; otherwise [`Sync::Time`], which
    /// [`Motion::sync`] then reports.
    Phase,
    /// Every axis on its own minimum duration (or its next reachable
    /// duration at or above the prescribed one).
    None,
}

impl Sync {
    /// Every synchronisation.
    pub const ALL: [Sync; 3] = [Sync::Time, Sync::Phase, Sync::None];

    /// `time`, `phase`, `none`: the bindings' names.
    ///
    /// ```
    /// use jerkplan::motion::Sync;
    /// assert_eq!(Sync::from_name(Sync::Phase.name()), Some(Sync::Phase));
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            Sync::Time => "time",
            Sync::Phase => "phase",
            Sync::None => "none",
        }
    }

    /// The synchronisation named `name` ([`Sync::name`]), if any.
    pub fn from_name(name: &str) -> Option<Sync> {
        Sync::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// Limits of a motion: the same for every axis, or one set per axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionLimits<'a> {
    /// Every axis under the same `vmax`, `amax`, `jmax`.
    Same(Limits),
    /// Axis `k` under `vmax[k]`, `amax[k]`, `jmax[k]`.
    PerAxis(AxisLimits<'a>),
}

impl MotionLimits<'_> {
    /// Axis `k`'s limits (validated by their constructors).
    fn axis(&self, k: usize) -> Result<Limits, Error> {
        match self {
            MotionLimits::Same(l) => Ok(*l),
            MotionLimits::PerAxis(a) => {
                let get = |s: &[f64]| s.get(k).copied().unwrap_or(f64::NAN);
                Limits::positive(
                    get(a.max_velocity()),
                    get(a.max_acceleration()),
                    get(a.max_jerk()),
                )
            }
        }
    }

    /// The largest limits along unit direction `u` that keep every axis
    /// within its own: `min_k vmax_k/|u_k|` and so on (design §5, as a
    /// path's line under per-axis limits).
    fn along(&self, u: &[f64]) -> Result<Limits, Error> {
        let mut m = [f64::INFINITY; 3];
        for (k, &uk) in u.iter().enumerate() {
            if uk == 0.0 {
                continue;
            }
            let l = self.axis(k)?;
            for (mi, x) in m
                .iter_mut()
                .zip([l.max_velocity(), l.max_acceleration(), l.max_jerk()])
            {
                *mi = mi.min(x / fabs(uk));
            }
        }
        Limits::positive(m[0], m[1], m[2]).map_err(|_| Error::OutOfRange)
    }
}

/// Where each axis must go.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Target<'a> {
    /// Position control: reach `p2[k]` with velocity `v2[k]` (an empty `v2`:
    /// zeros) at zero acceleration.
    Position {
        /// Target positions, one per axis.
        p2: &'a [f64],
        /// Target velocities, one per axis, or empty for rest.
        v2: &'a [f64],
    },
    /// Velocity control: reach `v2[k]` at zero acceleration, wherever that
    /// leaves the position (also the primitive of an emergency stop, with
    /// `v2 = 0`).
    Velocity {
        /// Target velocities, one per axis.
        v2: &'a [f64],
    },
}

/// How to plan a motion: the ramp shape, the synchronisation and an optional
/// prescribed duration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotionOptions {
    /// The shape of every axis's acceleration ramps.
    pub shape: Shape,
    /// How the axes are timed against each other.
    pub sync: Sync,
    /// At least this long (finite, ≥ 0): the motion ends at the smallest
    /// reachable duration at or above it (design §9).
    pub duration: Option<f64>,
}

/// How the axes are represented.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Form<const N: usize = MAX_AXES> {
    /// Axis `k` follows `segments[k]`.
    PerAxis,
    /// Axis `k` is `p1[k] + u[k]·s(t)`, `s` = `segments[0]` (from 0).
    Line([f64; N]),
}

/// A planned motion of `n` axes: evaluate it at any time, sample it at a
/// fixed period.
///
/// ```
/// use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Target};
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let target = Target::Position { p2: &[1.0, -0.5], v2: &[] };
/// let m = plan_motion(&[0.0, 0.0], &[0.2, 0.0], &[], &target, &lim, MotionOptions::default())
///     .unwrap();
/// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
/// m.at(m.duration(), &mut p, &mut v, &mut a, &mut j);
/// assert_eq!((p, v), ([1.0, -0.5], [0.0, 0.0]));
/// ```
///
/// `N` is its storage in axes ([`MAX_AXES`] unless said): the crate holds
/// a motion of at most `N` axes in a `Motion<N>` where that saves memory,
/// as a rotating take-over's angular brake holds its two-axis frame
/// (design §11), evaluated exactly as the motion it was narrowed from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion<const N: usize = MAX_AXES> {
    n: usize,
    form: Form<N>,
    segments: [Option<Segment>; N],
    p1: [f64; N],
    /// The exact end state per axis (the line's end is set exactly).
    end: [(f64, f64); N],
    axis_durations: [f64; N],
    duration: f64,
    sync: Sync,
    velocity_control: bool,
    duration_moved: bool,
}

/// A request's per-axis inputs, checked.
struct Request<'a> {
    n: usize,
    p1: &'a [f64],
    v1: &'a [f64],
    a1: &'a [f64],
    p2: Option<&'a [f64]>,
    v2: &'a [f64],
}

impl Request<'_> {
    fn start(&self, k: usize) -> State {
        let at = |s: &[f64]| s.get(k).copied().unwrap_or(0.0);
        State {
            p: at(self.p1),
            v: at(self.v1),
            a: at(self.a1),
            j: 0.0,
        }
    }

    fn v2(&self, k: usize) -> f64 {
        self.v2.get(k).copied().unwrap_or(0.0)
    }

    fn p2(&self, k: usize) -> Option<f64> {
        self.p2.map(|p| p.get(k).copied().unwrap_or(f64::NAN))
    }
}

/// Plans a motion of `p1.len()` axes (1 to [`MAX_AXES`]) from `(p1, v1, a1)`
/// per axis to `target` under `limits` (design §10). Empty `v1`, `a1` (and a
/// position target's empty `v2`) are zeros.
///
/// - [`Sync::Time`]: every axis ends at the same instant `T`, the smallest
///   duration at or above every axis's minimum and the prescribed
///   `duration` that no axis blocks (design §9: a shape cannot reach every
///   duration from every start; an axis that cannot end at `T` exactly
///   moves `T` to the end of its blocked interval).
/// - [`Sync::Phase`]: a collinear request moves on the straight line from
///   `p1` (one profile along it under the per-axis limits projected on it,
///   design §5); any other falls back to `Time` ([`Motion::sync`] says
///   which was planned).
/// - [`Sync::None`]: each axis on its own; one that ends before the others
///   goes on at its target velocity (constant: no acceleration, no jerk).
///
/// Errors name the argument and, per axis, the axis: a wrong length is
/// [`Error::WrongLength`], a non-finite value [`Error::NotFiniteAt`].
///
/// ```
/// use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Sync, Target};
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let opts = MotionOptions { shape: Shape::ConstantJerk, sync: Sync::Time, duration: None };
/// // Axis 0 moving away from its target, axis 1 at rest: they arrive together.
/// let m = plan_motion(
///     &[0.0, 0.0], &[-0.5, 0.0], &[0.0, 0.0],
///     &Target::Position { p2: &[1.0, 0.1], v2: &[0.0, 0.0] }, &lim, opts,
/// ).unwrap();
/// assert!(m.axis_durations()[1] < m.axis_durations()[0]);
/// assert_eq!(m.duration(), m.axis_durations()[0]);
/// ```
pub fn plan_motion(
    p1: &[f64],
    v1: &[f64],
    a1: &[f64],
    target: &Target<'_>,
    limits: &MotionLimits<'_>,
    options: MotionOptions,
) -> Result<Motion, Error> {
    let mut out = None;
    plan_motion_if(p1, v1, a1, target, limits, options, |_| true, &mut out)?;
    out.ok_or(Error::OutOfRange)
}

/// [`plan_motion`], but first a lower bound on its duration, cheap beside
/// the plan (the axes' reachable durations, design §9, without their timed
/// plans): `keep(bound)` false, `Ok(None)` and no plan. Under
/// [`Sync::Time`] the bound is the first common duration the axes allow,
/// from which the plan's `T` only grows; under [`Sync::None`] the slowest
/// axis's minimum; under [`Sync::Phase`] 0 (its line plan is another
/// one). The plan's duration is at least the bound to round-off. The same
/// errors as [`plan_motion`] (those of the bound's part first). The plan is
/// made in `out` (a motion is large: no copy), `Ok(true)` where kept;
/// `out` is `None` where not kept, unspecified on an error.
#[allow(clippy::too_many_arguments)]
pub(crate) fn plan_motion_if(
    p1: &[f64],
    v1: &[f64],
    a1: &[f64],
    target: &Target<'_>,
    limits: &MotionLimits<'_>,
    options: MotionOptions,
    keep: impl FnOnce(f64) -> bool,
    out: &mut Option<Motion>,
) -> Result<bool, Error> {
    let (p2, v2) = match *target {
        Target::Position { p2, v2 } => (Some(p2), v2),
        Target::Velocity { v2 } => (None, v2),
    };
    let req = check(p1, v1, a1, p2, v2, limits)?;
    if let Some(t) = options.duration {
        if !t.is_finite() {
            return Err(Error::NotFinite {
                field: Field::Duration,
                value: t,
            });
        }
        if t < 0.0 {
            return Err(Error::NotPositive {
                field: Field::Duration,
                value: t,
            });
        }
    }
    let m = out.insert(Motion {
        n: req.n,
        form: Form::PerAxis,
        segments: [None; MAX_AXES],
        p1: [0.0; MAX_AXES],
        end: [(0.0, 0.0); MAX_AXES],
        axis_durations: [0.0; MAX_AXES],
        duration: 0.0,
        sync: options.sync,
        velocity_control: p2.is_none(),
        duration_moved: false,
    });
    // Each axis's reachable durations (its minimum first among them).
    let mut reach = [Reachable {
        minimum: 0.0,
        blocked: None,
    }; MAX_AXES];
    for k in 0..req.n {
        let lim = limits.axis(k)?;
        let r = reachable(&req, k, &lim, options.shape).map_err(|e| at_axis(e, k))?;
        set(&mut reach, k, r);
        set(&mut m.axis_durations, k, r.minimum);
        set(&mut m.p1, k, req.start(k).p);
    }
    if options.sync == Sync::Phase {
        match line_direction(&req) {
            Line::Along(u) => {
                if !keep(0.0) {
                    *out = None;
                    return Ok(false);
                }
                plan_line(m, &req, &u, limits, options)?;
                return Ok(true);
            }
            // Nothing moves: every axis on its own is trivially in phase.
            Line::Still => {}
            Line::NotCollinear => m.sync = Sync::Time,
        }
    }
    let floor = options.duration.unwrap_or(0.0);
    let mut common = match m.sync {
        Sync::None => None,
        _ => Some(common_duration(reach.get(..req.n).unwrap_or(&[]), floor)),
    };
    // Each axis ends at or after its minimum (at or after `common`, which
    // only grows below, when synchronised).
    let bound = common.unwrap_or_else(|| {
        reach
            .get(..req.n)
            .unwrap_or(&[])
            .iter()
            .fold(0.0, |t: f64, r| t.max(r.minimum))
    });
    if !keep(bound) {
        *out = None;
        return Ok(false);
    }
    // An axis that cannot end at `T` after all (its timed plan moved on to
    // a slower one, design §9) moves `T` for every axis. `T` only grows,
    // to the duration of a plan of some axis's family, so each axis moves
    // it a bounded number of times; `n + 1` rounds, then the error.
    for _ in 0..=req.n {
        match plan_axes(m, &req, &reach, limits, options, common)? {
            Some(later) => {
                common = Some(later);
                m.duration_moved = true;
            }
            None => return Ok(true),
        }
    }
    Err(Error::OutOfRange)
}

/// One axis of [`plan_motion`] to a position under [`Sync::Time`] with no
/// prescribed duration, from `(0, v1, a1)` to `(p2, v2)` under `lim`: its
/// profile and the motion's duration, bit for bit what [`plan_motion`]
/// gives (the same reachable durations, the same common duration, the same
/// timed plans, design §9), without a [`Motion`] (sixteen axes' segments,
/// 22 kB to write and to copy; design §14, planning time: the spline's and
/// the curve's searches plan hundreds of thousands of 1-D profiles).
/// `keep(bound)` as for [`plan_motion_if`]: the bound is the axis's first
/// reachable duration, from which the plan's only grows; `Ok(None)` where
/// not kept. Errors as [`plan_motion`]'s (none named by axis).
pub(crate) fn plan_one_axis(
    v1: f64,
    a1: f64,
    p2: f64,
    v2: f64,
    lim: &Limits,
    shape: Shape,
    keep: impl FnOnce(f64) -> bool,
) -> Result<Option<(Segment, f64)>, Error> {
    // A start acceleration of 0 (of either sign) is `plan_motion`'s empty
    // `a1`, read as +0: the same start state to the bit.
    let acc = [a1];
    let a1: &[f64] = if a1 == 0.0 { &[] } else { &acc };
    let (p1, v1, p2, v2) = ([0.0], [v1], [p2], [v2]);
    let req = check(&p1, &v1, a1, Some(&p2), &v2, &MotionLimits::Same(*lim))?;
    let r = reachable(&req, 0, lim, shape).map_err(|e| at_axis(e, 0))?;
    let mut t = common_duration(&[r], 0.0);
    if !keep(t) {
        return Ok(None);
    }
    // `plan_motion_if`'s rounds for one axis: an axis that cannot end at
    // `T` after all moves it, `n + 1 = 2` rounds, then the error.
    for _ in 0..2 {
        let seg = plan_axis(&req, 0, lim, shape, t).map_err(|e| at_axis(e, 0))?;
        if seg.duration() > t {
            t = seg.duration();
            continue;
        }
        let duration = 0.0_f64.max(seg.duration());
        return Ok(Some((seg, duration)));
    }
    Err(Error::OutOfRange)
}

/// Every axis planned to end at `common` (or, without, each at its own
/// next reachable duration); `Some(T')` when an axis could only end at a
/// later `T'` (then the plan is not kept).
fn plan_axes(
    m: &mut Motion,
    req: &Request<'_>,
    reach: &[Reachable],
    limits: &MotionLimits<'_>,
    options: MotionOptions,
    common: Option<f64>,
) -> Result<Option<f64>, Error> {
    let floor = options.duration.unwrap_or(0.0);
    m.duration = 0.0;
    for k in 0..req.n {
        let lim = limits.axis(k)?;
        let r = reach.get(k).copied().unwrap_or(Reachable {
            minimum: 0.0,
            blocked: None,
        });
        let t = common.unwrap_or_else(|| r.next_reachable(r.minimum.max(floor)));
        let seg = plan_axis(req, k, &lim, options.shape, t).map_err(|e| at_axis(e, k))?;
        if common.is_some() && seg.duration() > t {
            return Ok(Some(seg.duration()));
        }
        let end = seg
            .control_points()
            .last()
            .map_or((0.0, 0.0), |c| (c.p, c.v));
        set(&mut m.end, k, end);
        m.duration = m.duration.max(seg.duration());
        set(&mut m.segments, k, Some(seg));
    }
    Ok(None)
}

/// Lengths, finiteness (per axis, named), and the limits' axis count.
fn check<'a>(
    p1: &'a [f64],
    v1: &'a [f64],
    a1: &'a [f64],
    p2: Option<&'a [f64]>,
    v2: &'a [f64],
    limits: &MotionLimits<'_>,
) -> Result<Request<'a>, Error> {
    let n = p1.len();
    if n == 0 || n > MAX_AXES {
        return Err(Error::WrongLength {
            field: Field::StartPosition,
            expected: if n == 0 { 1 } else { MAX_AXES },
            actual: n,
        });
    }
    let velocity_control = p2.is_none();
    for (s, field, may_be_empty) in [
        (p1, Field::StartPosition, false),
        (p2.unwrap_or(&[]), Field::EndPosition, velocity_control),
        (v1, Field::StartVelocity, true),
        (a1, Field::StartAcceleration, true),
        (v2, Field::EndVelocity, !velocity_control),
    ] {
        if s.is_empty() && may_be_empty {
            continue;
        }
        if s.len() != n {
            return Err(Error::WrongLength {
                field,
                expected: n,
                actual: s.len(),
            });
        }
        if let Some((index, &value)) = s.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(Error::NotFiniteAt {
                field,
                index,
                value,
            });
        }
    }
    if let MotionLimits::PerAxis(a) = limits {
        if a.len() != n {
            return Err(Error::WrongLength {
                field: Field::Limits,
                expected: n,
                actual: a.len(),
            });
        }
    }
    Ok(Request {
        n,
        p1,
        v1,
        a1,
        p2,
        v2,
    })
}

/// A 1-D error about one axis: a value's error names the axis.
fn at_axis(e: Error, index: usize) -> Error {
    match e {
        Error::NotFinite { field, value } if field != Field::Duration => Error::NotFiniteAt {
            field,
            index,
            value,
        },
        other => other,
    }
}

/// `slot[k] = x` when `k` is in range (it always is: `k < n ≤ MAX_AXES`).
fn set<T>(slots: &mut [T], k: usize, x: T) {
    if let Some(s) = slots.get_mut(k) {
        *s = x;
    }
}

/// Axis `k`'s reachable durations (design §9).
fn reachable(req: &Request<'_>, k: usize, lim: &Limits, shape: Shape) -> Result<Reachable, Error> {
    let start = req.start(k);
    match req.p2(k) {
        Some(p2) => reachable_durations(&start, p2, req.v2(k), lim, shape),
        None => reachable_velocity_durations(&start, req.v2(k), lim, shape),
    }
}

/// Axis `k` planned to end at `t` (reachable: at or above its minimum).
/// Its minimum too is planned by [`plan_segment_timed`], not by
/// [`crate::plan_segment_from`]: the reachable durations are those of the
/// timed family (design §9), whose fastest plan can differ from the
/// thesis's monotone segment by round-off or more (a `sine` segment from
/// `a1 = 0`), and the axis must end exactly where [`reachable`] said.
fn plan_axis(
    req: &Request<'_>,
    k: usize,
    lim: &Limits,
    shape: Shape,
    t: f64,
) -> Result<Segment, Error> {
    let start = req.start(k);
    let v2 = req.v2(k);
    match req.p2(k) {
        Some(p2) => plan_segment_timed(&start, p2, v2, lim, shape, t),
        None => plan_velocity_timed(&start, v2, lim, shape, t),
    }
}

/// The smallest `T ≥ floor` and ≥ every axis's minimum that no axis blocks
/// (design §10; the blocked intervals: design §9). Each pass moves `T`
/// past one axis's blocked interval at
/// least, and `T` only grows, so an axis blocks it once at most: at most
/// `n + 1` passes (bounded work).
fn common_duration(reach: &[Reachable], floor: f64) -> f64 {
    let mut t = reach.iter().fold(floor, |t, r| t.max(r.minimum));
    for _ in 0..=reach.len() {
        let mut moved = false;
        for r in reach {
            if !r.contains(t) {
                t = r.next_reachable(t);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
    t
}

/// Whether a request moves along one straight line in joint space.
enum Line {
    /// Along this unit direction.
    Along([f64; MAX_AXES]),
    /// Nothing moves: no displacement, velocity or acceleration.
    Still,
    /// Not collinear.
    NotCollinear,
}

/// The unit direction of a collinear request: the displacement's (or,
/// without one, the first non-zero of `v1`, `v2`, `a1`), with every one of
/// those vectors along it to [`PHASE_COLLINEAR_RELATIVE`] of its length.
fn line_direction(req: &Request<'_>) -> Line {
    let n = req.n;
    let vector = |which: usize| {
        let mut w = [0.0; MAX_AXES];
        for (k, wk) in w.iter_mut().enumerate().take(n) {
            let s = req.start(k);
            *wk = match which {
                0 => req.p2(k).map_or(0.0, |p2| p2 - s.p),
                1 => s.v,
                2 => req.v2(k),
                _ => s.a,
            };
        }
        w
    };
    let norm = |w: &[f64; MAX_AXES]| sqrt(w.iter().map(|x| x * x).sum::<f64>());
    let vectors = [vector(0), vector(1), vector(2), vector(3)];
    let Some((first, len)) = vectors
        .iter()
        .map(|w| (w, norm(w)))
        .find(|(_, l)| *l > 0.0 && l.is_finite())
    else {
        return Line::Still;
    };
    let mut u = [0.0; MAX_AXES];
    for (uk, wk) in u.iter_mut().zip(first) {
        *uk = wk / len;
    }
    for w in &vectors {
        let along: f64 = w.iter().zip(&u).map(|(a, b)| a * b).sum();
        let mut off = [0.0; MAX_AXES];
        for ((o, wk), uk) in off.iter_mut().zip(w).zip(&u) {
            *o = wk - along * uk;
        }
        if !(norm(&off) <= PHASE_COLLINEAR_RELATIVE * norm(w)) {
            return Line::NotCollinear;
        }
    }
    Line::Along(u)
}

/// `sync = Phase` on a collinear request: `s(t)` from `(0, v1·u, a1·u)` to
/// `(|p2 − p1|, v2·u)` (or to `v2·u` under velocity control), under the
/// limits projected on `u` (design §5), at its minimum or the next reachable
/// duration at or above the prescribed one.
fn plan_line(
    m: &mut Motion,
    req: &Request<'_>,
    u: &[f64; MAX_AXES],
    limits: &MotionLimits<'_>,
    options: MotionOptions,
) -> Result<(), Error> {
    let n = req.n;
    let lim = limits.along(u.get(..n).unwrap_or(&[]))?;
    let dot = |f: &dyn Fn(usize) -> f64| (0..n).map(|k| f(k) * u.get(k).unwrap_or(&0.0)).sum();
    let start = State {
        p: 0.0,
        v: dot(&|k| req.start(k).v),
        a: dot(&|k| req.start(k).a),
        j: 0.0,
    };
    let s2 = req
        .p2
        .map(|_| dot(&|k| req.p2(k).unwrap_or(0.0) - req.start(k).p));
    let w2 = dot(&|k| req.v2(k));
    let r = match s2 {
        Some(s2) => reachable_durations(&start, s2, w2, &lim, options.shape)?,
        None => reachable_velocity_durations(&start, w2, &lim, options.shape)?,
    };
    let t = r.next_reachable(r.minimum.max(options.duration.unwrap_or(0.0)));
    let seg = match s2 {
        Some(s2) => plan_segment_timed(&start, s2, w2, &lim, options.shape, t)?,
        None => plan_velocity_timed(&start, w2, &lim, options.shape, t)?,
    };
    // The end exactly as asked (the line's own end is `p1 + u·s2` only to
    // round-off); under velocity control, where the line leaves it.
    let s_end = seg.control_points().last().map_or(0.0, |c| c.p);
    for k in 0..n {
        let uk = u.get(k).copied().unwrap_or(0.0);
        let p_end = req.p2(k).unwrap_or(req.start(k).p + uk * s_end);
        set(&mut m.end, k, (p_end, req.v2(k)));
    }
    m.form = Form::Line(*u);
    m.duration = seg.duration();
    set(&mut m.segments, 0, Some(seg));
    Ok(())
}

impl Motion {
    /// A motion of `segments.len()` axes (at most [`MAX_AXES`]), axis `k`
    /// following `segments[k]`, all of `duration`, time-synchronised: a
    /// tube corner of turning acceleration (design §14), built by its planner. Its
    /// end state per axis is the segments' own end.
    pub(crate) fn from_segments(segments: &[Segment], duration: f64) -> Motion {
        let mut m = Motion {
            n: segments.len().min(MAX_AXES),
            form: Form::PerAxis,
            segments: [None; MAX_AXES],
            p1: [0.0; MAX_AXES],
            end: [(0.0, 0.0); MAX_AXES],
            axis_durations: [duration; MAX_AXES],
            duration,
            sync: Sync::Time,
            velocity_control: false,
            duration_moved: false,
        };
        for (k, seg) in segments.iter().enumerate().take(MAX_AXES) {
            let end = seg
                .control_points()
                .last()
                .map_or((0.0, 0.0), |c| (c.p, c.v));
            let start = seg.control_points().first().map_or(0.0, |c| c.p);
            set(&mut m.end, k, end);
            set(&mut m.p1, k, start);
            set(&mut m.segments, k, Some(*seg));
        }
        m
    }

    /// The same motion held in `M` axes of storage: `None` where it has
    /// more than `M` axes. Every evaluation ([`Motion::axis_at`],
    /// [`Motion::at`], the durations) is the original's, bit for bit: they
    /// read only the first [`Motion::axes`] axes, all copied.
    pub(crate) fn narrowed<const M: usize>(&self) -> Option<Motion<M>> {
        if self.n > M {
            return None;
        }
        let first =
            |x: &[f64]| -> [f64; M] { core::array::from_fn(|k| x.get(k).copied().unwrap_or(0.0)) };
        Some(Motion {
            n: self.n,
            form: match &self.form {
                Form::PerAxis => Form::PerAxis,
                Form::Line(u) => Form::Line(first(u)),
            },
            segments: core::array::from_fn(|k| self.segments.get(k).copied().flatten()),
            p1: first(&self.p1),
            end: core::array::from_fn(|k| self.end.get(k).copied().unwrap_or((0.0, 0.0))),
            axis_durations: first(&self.axis_durations),
            duration: self.duration,
            sync: self.sync,
            velocity_control: self.velocity_control,
            duration_moved: self.duration_moved,
        })
    }
}

impl<const N: usize> Motion<N> {
    /// Number of axes.
    pub fn axes(&self) -> usize {
        self.n
    }

    /// The duration `T`: the common end under `Time` and `Phase`, the
    /// slowest axis's end under `None`.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Each axis's own minimum duration from its start to its target (what
    /// it would take alone), whatever the synchronisation.
    pub fn axis_durations(&self) -> &[f64] {
        self.axis_durations.get(..self.n).unwrap_or(&[])
    }

    /// The synchronisation planned: the one asked for, except `Phase` on a
    /// request that is not collinear, planned as `Time`.
    pub fn sync(&self) -> Sync {
        self.sync
    }

    /// Whether the duration was moved past the smallest one every axis's
    /// reachable set holds, because an axis's timed plan could not end
    /// there after all and took the next slower plan of its family (design
    /// §9's fallback, design §10): the motion is then slower than the
    /// synchronisation rule promises.
    pub fn duration_moved(&self) -> bool {
        self.duration_moved
    }

    /// Whether the target was a velocity (no target position).
    pub fn is_velocity_control(&self) -> bool {
        self.velocity_control
    }

    /// When axis `k` reaches its target (`T` for every axis except under
    /// `Sync::None`); `None` for `k` out of range.
    pub fn axis_end(&self, k: usize) -> Option<f64> {
        if k >= self.n {
            return None;
        }
        match self.form {
            Form::Line(_) => Some(self.duration),
            Form::PerAxis => self.segments.get(k)?.map(|s| s.duration()),
        }
    }

    /// The 1-D profiles: one per axis, or one (`s(t)`, along the line from
    /// `p1`) under `Phase`.
    pub fn profiles(&self) -> impl Iterator<Item = &Segment> {
        self.segments.iter().take(self.n).flatten()
    }

    /// The most peak-velocity solver iterations any profile took (bounded
    /// work: each is capped by [`crate::tolerance::ROOT_MAX_ITERATIONS`]).
    pub fn solver_iterations(&self) -> u32 {
        self.profiles()
            .map(Segment::solver_iterations)
            .max()
            .unwrap_or(0)
    }

    /// Axis `k`'s state at `t`. Inside `[0, T]` an axis that has ended goes
    /// on at its target velocity; outside, the time is clamped (the start
    /// state, or the end state at `T`). `None` for `k` out of range.
    pub fn axis_at(&self, k: usize, t: f64) -> Option<State> {
        if k >= self.n {
            return None;
        }
        let t = if t > self.duration {
            self.duration
        } else if t > 0.0 {
            t
        } else {
            0.0
        };
        let (p_end, v_end) = self.end.get(k).copied()?;
        match self.form {
            Form::Line(u) => {
                let s = self.segments.first()?.as_ref()?;
                if t >= self.duration && self.duration > 0.0 {
                    return Some(State {
                        p: p_end,
                        v: v_end,
                        a: 0.0,
                        j: 0.0,
                    });
                }
                let q = s.at(t);
                let uk = u.get(k).copied()?;
                let p1 = self.p1.get(k).copied()?;
                Some(State {
                    p: p1 + uk * q.p,
                    v: uk * q.v,
                    a: uk * q.a,
                    j: uk * q.j,
                })
            }
            Form::PerAxis => {
                let s = self.segments.get(k)?.as_ref()?;
                let t_k = s.duration();
                if t > t_k {
                    // Ended: on at the target velocity (Sync::None).
                    return Some(State {
                        p: p_end + v_end * (t - t_k),
                        v: v_end,
                        a: 0.0,
                        j: 0.0,
                    });
                }
                Some(s.at(t))
            }
        }
    }

    /// Every axis's position, velocity, acceleration and jerk at `t` into
    /// the caller's arrays (each as long as it is, up to the axis count),
    /// by the rule of [`Motion::axis_at`].
    pub fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        for k in 0..self.n {
            let Some(s) = self.axis_at(k, t) else { return };
            set(p, k, s.p);
            set(v, k, s.v);
            set(a, k, s.a);
            set(j, k, s.j);
        }
    }
}

impl Motion {
    /// Samples every `period` (finite, > 0): `t = k·period` below
    /// `T − ε·period`, then `T` (the rule of [`crate::sampling`]).
    ///
    /// ```
    /// use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Target};
    /// use jerkplan::Limits;
    /// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let target = Target::Velocity { v2: &[0.0, 0.0, 0.0] };
    /// // An emergency stop of three moving axes.
    /// let m = plan_motion(&[0.0; 3], &[0.9, -0.3, 0.0], &[1.0, 0.0, 0.0], &target, &lim,
    ///     Default::default()).unwrap();
    /// let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    /// let mut count = 0;
    /// for s in m.samples(0.01).unwrap() {
    ///     s.state(&mut p, &mut v, &mut a, &mut j);
    ///     count += 1;
    /// }
    /// assert_eq!(count, m.sample_count(0.01).unwrap());
    /// assert_eq!(v, [0.0; 3]);
    /// ```
    pub fn samples(&self, period: f64) -> Result<MotionSamples<'_>, Error> {
        Ok(MotionSamples {
            motion: self,
            times: SampleTimes::new(self.duration, period)?,
        })
    }

    /// How many samples [`Motion::samples`] yields for `period`.
    pub fn sample_count(&self, period: f64) -> Result<u64, Error> {
        sample_count(self.duration, period)
    }
}

/// One sample of a motion: its time, to evaluate into the caller's arrays.
#[derive(Clone, Copy, Debug)]
pub struct MotionSample<'a> {
    /// Time from the motion's start.
    pub t: f64,
    motion: &'a Motion,
}

impl MotionSample<'_> {
    /// Every axis's state at `t` ([`Motion::at`]).
    pub fn state(&self, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        self.motion.at(self.t, p, v, a, j);
    }
}

/// Iterator over a motion's samples at a fixed period (the rule of
/// [`crate::sampling`]).
#[derive(Clone, Debug)]
pub struct MotionSamples<'a> {
    motion: &'a Motion,
    times: SampleTimes,
}

impl<'a> Iterator for MotionSamples<'a> {
    type Item = MotionSample<'a>;

    fn next(&mut self) -> Option<MotionSample<'a>> {
        Some(MotionSample {
            t: self.times.next()?,
            motion: self.motion,
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.times.size_hint()
    }
}
