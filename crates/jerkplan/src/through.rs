//! Through the way points (design §12): a joint-space path that hits every
//! way point exactly and is free between them. It is a sequence of
//! synchronised any-state motions ([`crate::motion`], `Sync::Time`, design
//! §10), one per pair of consecutive way points, at rest at both ends and
//! through each interior way point at a chosen velocity and acceleration.
//! A motion of §10 ends at `a = 0`; a segment that ends at a way point with
//! an acceleration is planned backwards from there (from `(p, −v, a)` to
//! its start at `−v`) and played reversed, so no two neighbouring way
//! points both carry one.
//!
//! Steps (each a function below): check the request → every segment
//! rest to rest (the stop-at-every-point plan, the baseline, kept in the
//! storage) → starts (each interior way point along its direction from its
//! neighbours at full speed; rest) → from each, bounded searches (speed,
//! each axis's velocity, each axis's acceleration, the way point fit over
//! all axes at once; under norm limits the shares) that never lengthen the
//! path → the fastest result. Under norm limits ([`plan_through_norm`])
//! each segment shares them out between the axes, in two axes in a frame
//! of its own.
//!
//! No allocation: the caller's storage holds one [`ThroughPiece`] per
//! segment, as [`crate::path::plan_path`] takes its slots.

use crate::chain::{ChainPath, ChainSample, ChainSamples};
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target, MAX_AXES};
use crate::path::AxisLimits;
use crate::sampling::sample_count;
use crate::shape::Shape;
use libm::{atan2, cos, fabs, sin, sqrt};

/// The uniform speed scales the searches start from, as fractions of each
/// way point's largest velocity along its direction (design §12): each
/// start is searched to its end, as is the start from rest, and the fastest
/// result is kept. (Starts at 1/2 and 1/4 as well changed the measured
/// ratios by under 0.5 % at twice the work.)
pub const THROUGH_START_SCALES: [f64; 1] = [1.0];

/// The local search's relative steps on each way point's speed, one round
/// each (design §12): in round `r` every interior way point tries its
/// velocity vector times `1 ± step[r]` (from rest: its direction at scale
/// `step[r]`). Four rounds, halving: bounded work.
pub const THROUGH_SEARCH_STEPS: [f64; 4] = [0.5, 0.25, 0.125, 0.0625];

/// The per-axis search's steps, as fractions of the axis's usable velocity
/// limit, one round each (design §12): in round `r` every interior way
/// point tries each axis's velocity `± step[r]·vmax_k` (clamped to the
/// limit; it may change sign: an axis may pass its way point moving on and
/// come back). Eight rounds, halving, down to 1/512 of the limit.
pub const THROUGH_AXIS_STEPS: [f64; 8] = [
    0.25,
    0.125,
    0.0625,
    0.031_25,
    0.015_625,
    0.007_812_5,
    0.003_906_25,
    0.001_953_125,
];

/// How many times the speed and per-axis searches run, one after the other
/// (design §12); a cycle that does not shorten the path ends them.
pub const THROUGH_CYCLES: usize = 4;

/// The velocities the way point fit tries per axis (design §12): evenly
/// spaced over `[−cap, cap]` (both ends and 0 among them), plus the current
/// one.
pub const THROUGH_FIT_GRID: usize = 17;

/// The acceleration search's steps, as fractions of the axis's usable
/// acceleration limit, one round each (design §12). Six rounds, halving.
pub const THROUGH_ACCELERATION_STEPS: [f64; 6] = [0.5, 0.25, 0.125, 0.0625, 0.031_25, 0.015_625];

/// Under norm limits ([`plan_through_norm`], design §12), the smallest
/// share of the norm limit an axis gets in a segment: an axis that does
/// not move along the segment still needs some room to carry the
/// neighbouring way points' velocities (and [`AxisLimits`] takes positive
/// limits only).
pub const THROUGH_SHARE_FLOOR: f64 = 1.0 / 64.0;

/// Under norm limits, the mixes of shares the uniform scales start from
/// (design §12): 0 is each segment's straight shares (in proportion to its
/// displacement), 1 equal shares `1/√d`, in between the renormalised blend.
pub const THROUGH_SHARE_MIXES: [f64; 4] = [0.0, 0.25, 0.5, 1.0];

/// Under norm limits in two axes, the angles of the frames every segment
/// starts in as well (design §12), besides the way points' own axes and
/// each segment's own direction.
pub const THROUGH_FRAME_TURNS: [f64; 3] = [
    core::f64::consts::FRAC_PI_8 / 2.0,
    core::f64::consts::FRAC_PI_8,
    3.0 * core::f64::consts::FRAC_PI_8 / 2.0,
];

/// How many times a start's velocity is halved to fit a box in a frame of
/// its own before it is zero (design §12).
pub const THROUGH_FIT_HALVINGS: usize = 4;

/// Under norm limits in two axes, the frame search's angles in radians
/// (design §12), one round each: every segment tries its frame (the box of
/// its per-axis limits) turned by `±step`. Six rounds, halving from π/8.
pub const THROUGH_FRAME_STEPS: [f64; 6] = [
    core::f64::consts::FRAC_PI_8,
    core::f64::consts::FRAC_PI_8 / 2.0,
    core::f64::consts::FRAC_PI_8 / 4.0,
    core::f64::consts::FRAC_PI_8 / 8.0,
    core::f64::consts::FRAC_PI_8 / 16.0,
    core::f64::consts::FRAC_PI_8 / 32.0,
];

/// The share search's relative steps (design §12), one round each: in round
/// `r` every segment tries each axis's share of the norm limit times
/// `1 + step[r]` and divided by it, the shares renormalised so that their
/// squares sum to 1. Five rounds, halving: bounded work.
pub const THROUGH_SHARE_STEPS: [f64; 5] = [0.5, 0.25, 0.125, 0.0625, 0.031_25];

/// Storage for one segment of a through path: its motion, when it starts,
/// its rest-to-rest duration and the velocity at its end way point.
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::through::{plan_through, ThroughPiece};
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let mut storage = [ThroughPiece::default(); 2];
/// let path = plan_through(&[0.0, 1.0, 2.0], 1, &lim, Shape::ConstantJerk, &mut storage).unwrap();
/// let [a, b] = path.pieces() else { unreachable!() };
/// assert_eq!(b.start(), a.duration());
/// assert!(a.duration() < a.stop_duration());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThroughPiece {
    motion: Option<Motion>,
    start: f64,
    stop_duration: f64,
    /// The velocity chosen at the segment's end way point (0 at the last).
    end_velocity: [f64; MAX_AXES],
    /// Under norm limits, each axis's share of them in this segment (their
    /// squares sum to 1, design §12); unused under per-axis limits.
    share: Share,
    /// The best start's end velocity and shares, while the starts are
    /// searched (design §12).
    best_velocity: [f64; MAX_AXES],
    best_share: Share,
    /// The acceleration chosen at the segment's end way point (design §12:
    /// zero at the last, and wherever a neighbouring way point has one).
    end_acceleration: [f64; MAX_AXES],
    best_acceleration: [f64; MAX_AXES],
    /// Whether the motion was planned backwards in time, from the end way
    /// point to the start (so that it can end at a non-zero acceleration).
    reversed: bool,
    /// The segment's way points (in a frame of its own, the motion runs
    /// from the origin: `origin` maps it back, `end` is its exact end).
    origin: [f64; MAX_AXES],
    end: [f64; MAX_AXES],
}

impl ThroughPiece {
    /// A piece from its parts, for a planner that chooses the velocities
    /// by another rule (the through stream's bounded one, design §13):
    /// the motion, when it starts (from the path's start) and the
    /// segment's rest-to-rest duration. The velocity at its end way point
    /// is the motion's end velocity; the piece is played forwards, in the way
    /// points' own axes.
    ///
    /// ```
    /// use jerkplan::motion::{plan_motion, MotionLimits, Target};
    /// use jerkplan::through::{Through, ThroughPiece};
    /// use jerkplan::Limits;
    /// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let to = Target::Position { p2: &[1.0], v2: &[] };
    /// let m = plan_motion(&[0.0], &[], &[], &to, &lim, Default::default()).unwrap();
    /// let pieces = [ThroughPiece::new(m, 0.0, m.duration())];
    /// let path = Through::from_planned(&[0.0, 1.0], 1, &pieces).unwrap();
    /// assert_eq!(path.duration(), m.duration());
    /// ```
    pub fn new(motion: Motion, start: f64, stop_duration: f64) -> ThroughPiece {
        let mut end_velocity = [0.0; MAX_AXES];
        for (k, v) in end_velocity.iter_mut().enumerate().take(motion.axes()) {
            *v = motion.axis_at(k, motion.duration()).map_or(0.0, |s| s.v);
        }
        ThroughPiece {
            motion: Some(motion),
            start,
            stop_duration,
            end_velocity,
            ..ThroughPiece::default()
        }
    }

    /// The segment's motion (`None` only in unused storage), as planned:
    /// from its start way point to its end, or, where
    /// [`ThroughPiece::is_reversed`], from its end way point back to its
    /// start (the segment is that motion played backwards). Under
    /// [`plan_through_norm`] in two axes a segment may be planned in a
    /// frame of its own (reflected axes, from the origin, design §12).
    /// [`ThroughPiece::at`] evaluates the segment in the way points' axes
    /// in every case.
    pub fn motion(&self) -> Option<&Motion> {
        self.motion.as_ref()
    }

    /// Whether the motion runs backwards in time (design §12: a motion of
    /// §10 ends at zero acceleration, so a segment that ends at a way point
    /// with a non-zero acceleration is planned from there back to its
    /// start, and played backwards).
    pub fn is_reversed(&self) -> bool {
        self.reversed
    }

    /// Every axis's state at `t` from the segment's start into the
    /// caller's arrays (each as long as it is, up to the axis count), the
    /// time clamped to `[0, duration]`: exactly the start way point at 0
    /// and the end way point at the duration.
    ///
    /// ```
    /// use jerkplan::motion::MotionLimits;
    /// use jerkplan::through::{plan_through, ThroughPiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let mut storage = [ThroughPiece::default(); 2];
    /// let path = plan_through(&[0.0, 1.0, 2.0], 1, &lim, Shape::ConstantJerk, &mut storage).unwrap();
    /// let a = &path.pieces()[0];
    /// let (mut p, mut v) = ([0.0], [0.0]);
    /// a.at(a.duration(), &mut p, &mut v, &mut [0.0], &mut [0.0]);
    /// assert_eq!(p, [1.0]);
    /// assert!(v[0] > 0.0);
    /// ```
    pub fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        let Some(m) = self.motion.as_ref() else {
            return;
        };
        if !self.reversed && self.share.normal().is_none() {
            m.at(t, p, v, a, j);
            return;
        }
        let big = m.duration();
        let t = if t > 0.0 { t.min(big) } else { 0.0 };
        let mut x = [[0.0; MAX_AXES]; 4];
        let [xp, xv, xa, xj] = &mut x;
        if self.reversed {
            // Played backwards: x(t) = y(T − t), so v and j change sign, a
            // does not.
            m.at(big - t, xp, xv, xa, xj);
            for y in xv.iter_mut().chain(xj.iter_mut()) {
                *y = -*y;
            }
        } else {
            m.at(t, xp, xv, xa, xj);
        }
        if self.share.normal().is_some() {
            // Back from the segment's frame (design §12), exactly the end
            // way point at the end.
            for y in x.iter_mut() {
                *y = self.share.reflect(y);
            }
            let [xp, ..] = &mut x;
            for (y, o) in xp.iter_mut().zip(&self.origin) {
                *y += o;
            }
            if t >= big {
                *xp = self.end;
            }
        }
        for (out, y) in [p, v, a, j].into_iter().zip(&x) {
            for (o, z) in out.iter_mut().zip(y) {
                *o = *z;
            }
        }
    }

    /// When the segment starts, from the path's start.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// How long the segment takes.
    pub fn duration(&self) -> f64 {
        self.motion.as_ref().map_or(0.0, Motion::duration)
    }

    /// How long it would take from rest to rest (stopping at both ends).
    pub fn stop_duration(&self) -> f64 {
        self.stop_duration
    }
}

impl crate::chain::Link for ThroughPiece {
    fn start(&self) -> f64 {
        self.start
    }

    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        // The segment as played: reversed or in a frame of its own where
        // it was planned so (design §12).
        ThroughPiece::at(self, t, p, v, a, j);
    }
}

/// A planned through path: a view of the caller's storage.
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::through::{plan_through, ThroughPiece};
/// use jerkplan::{Limits, Shape};
/// let pts = [0.0, 0.0, 1.0, 0.5, 2.0, 0.0];
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let mut storage = [ThroughPiece::default(); 2];
/// let path = plan_through(&pts, 2, &lim, Shape::ConstantJerk, &mut storage).unwrap();
/// assert!(path.duration() < path.stop_duration());
/// let mut p = [0.0; 2];
/// path.at(path.waypoint_time(1).unwrap(), &mut p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
/// assert_eq!(p, [1.0, 0.5]);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Through<'a> {
    points: &'a [f64],
    dim: usize,
    pieces: &'a [ThroughPiece],
    duration: f64,
}

/// Plans a path of `dim` axes (1 to [`MAX_AXES`]) through the way points
/// `points` (flat, `dim` numbers per way point, at least two) exactly, at
/// rest at both ends, under `limits` (design §12). `storage` needs one
/// [`ThroughPiece`] per segment (`points.len() / dim − 1`).
///
/// Never slower than stopping at every way point: that plan is computed
/// first and every later choice is kept only if it is faster. Bounded work,
/// for `s` segments and `m = s − 1` interior way points: at most
/// `5·s + 8·(18·m + 56·m·dim)` motions of `dim` axes and `288·m·dim`
/// motions of one axis (two starts, [`THROUGH_START_SCALES`] and rest;
/// [`THROUGH_CYCLES`] cycles of [`THROUGH_SEARCH_STEPS`],
/// [`THROUGH_AXIS_STEPS`], [`THROUGH_ACCELERATION_STEPS`] and the fit of
/// [`THROUGH_FIT_GRID`]); a 5-point 7-D path: 9,860 and 6,048.
///
/// Errors: a `dim` of 0 or above [`MAX_AXES`] ([`Error::OutOfDomainAt`] /
/// [`Error::WrongLength`] on the dimension), way points not a whole number
/// of `dim` or fewer than two, a non-finite coordinate (naming the way
/// point), a span whose length overflows `f64` ([`Error::OutOfDomainAt`]
/// naming `points` and the span's second way point), storage too short, per-axis limits of the wrong length, a
/// rest-to-rest segment the motion planner refuses (its error), or way
/// points whose times f64 cannot tell apart losing more than the
/// resolution of their coordinates ([`Error::OutOfRange`], design §1).
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::path::AxisLimits;
/// use jerkplan::through::{plan_through, ThroughPiece};
/// use jerkplan::Shape;
/// let (v, a, j) = ([1.0, 2.0], [2.0, 4.0], [10.0, 10.0]);
/// let lim = MotionLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
/// let pts = [0.0, 0.0, 1.0, 1.0, 2.0, 1.5, 3.0, 0.0];
/// let mut storage = [ThroughPiece::default(); 3];
/// let path = plan_through(&pts, 2, &lim, Shape::Sine, &mut storage).unwrap();
/// let mut vel = [0.0; 2];
/// path.waypoint_velocity(1, &mut vel);
/// assert!(vel[0] > 0.0 && vel[1] > 0.0);
/// ```
pub fn plan_through<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &MotionLimits<'_>,
    shape: Shape,
    storage: &'a mut [ThroughPiece],
) -> Result<Through<'a>, Error> {
    plan(points, dim, Bounds::Axes(limits), shape, storage)
}

/// Plans a path through the way points exactly, as [`plan_through`], under
/// bounds on the Euclidean norms of velocity, acceleration and jerk
/// (`limits`: `|v| ≤ vmax`, `|a| ≤ amax`, `|j| ≤ jmax`; design §12).
///
/// Each segment gives axis `k` shares of the norm limits (`w_k·vmax`,
/// `u_k·amax`, `z_k·jmax`, with `Σ w_k² = Σ u_k² = Σ z_k² = 1`, so each box
/// of per-axis limits lies in its norm ball): at first in proportion to the
/// segment's displacement (the stop-at-every-point baseline is then the
/// straight line at the full norm limits) or blended towards equal shares
/// ([`THROUGH_SHARE_MIXES`]), then moved by a bounded search
/// ([`THROUGH_SHARE_STEPS`]) alongside the velocity searches. In two axes
/// each segment's box may also lie in a frame of its own (a reflection of
/// the axes: the norms do not change), from starts along each segment and
/// turned by [`THROUGH_FRAME_TURNS`], searched by [`THROUGH_FRAME_STEPS`].
/// The state at a way point is within both adjacent segments' boxes.
/// Bounded work, for `s` segments, `m = s − 1` and `S` starts (2; 6 in two
/// axes): at most `2·s + S·(5·s + 4·(18·m + 56·m·dim + 120·s·dim + 36·s))`
/// motions and `144·S·m·dim` of one axis (a 5-point 2-D path: 35,984 and
/// 5,184). Errors as [`plan_through`]'s.
///
/// ```
/// use jerkplan::through::{plan_through_norm, ThroughPiece};
/// use jerkplan::{Limits, Shape};
/// let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
/// let pts = [0.0, 0.0, 1.0, 1.0, 2.0, 0.0];
/// let mut storage = [ThroughPiece::default(); 2];
/// let path = plan_through_norm(&pts, 2, &lim, Shape::ConstantJerk, &mut storage).unwrap();
/// assert!(path.duration() < path.stop_duration());
/// let (mut p, mut v) = ([0.0; 2], [0.0; 2]);
/// for s in path.samples(0.01).unwrap() {
///     s.state(&mut p, &mut v, &mut [0.0; 2], &mut [0.0; 2]);
///     assert!(v[0].hypot(v[1]) <= 1.0 + 1e-9);
/// }
/// ```
pub fn plan_through_norm<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &Limits,
    shape: Shape,
    storage: &'a mut [ThroughPiece],
) -> Result<Through<'a>, Error> {
    plan(points, dim, Bounds::Norm(*limits), shape, storage)
}

/// The steps of design §12, under either kind of limits.
fn plan<'a>(
    points: &'a [f64],
    dim: usize,
    bounds: Bounds<'_, '_>,
    shape: Shape,
    storage: &'a mut [ThroughPiece],
) -> Result<Through<'a>, Error> {
    let n = check(points, dim, storage.len())?;
    let segments = n - 1;
    let plan = Planner {
        points,
        dim,
        bounds,
        shape,
    };
    let pieces = storage.get_mut(..segments).unwrap_or(&mut []);
    // The baseline: rest at every way point.
    for (i, piece) in pieces.iter_mut().enumerate() {
        let share = plan.straight_share(i);
        let m = plan.segment(plan.point(i), plan.point(i + 1), &share, &[], &[], &[])?;
        *piece = ThroughPiece {
            motion: Some(m),
            start: 0.0,
            stop_duration: m.duration(),
            end_velocity: [0.0; MAX_AXES],
            share,
            best_velocity: [0.0; MAX_AXES],
            best_share: share,
            end_acceleration: [0.0; MAX_AXES],
            best_acceleration: [0.0; MAX_AXES],
            reversed: false,
            origin: [0.0; MAX_AXES],
            end: [0.0; MAX_AXES],
        };
        for (x, y) in piece.origin.iter_mut().zip(plan.point(i)) {
            *x = *y;
        }
        for (x, y) in piece.end.iter_mut().zip(plan.point(i + 1)) {
            *x = *y;
        }
    }
    if segments >= 2 {
        // Several starts, each searched to its end; the fastest is kept
        // (the landscape has many local minima: design §12). The stop plan
        // is the first "best".
        let mut best = total(pieces);
        save(pieces);
        let framed = plan.dim == 2 && matches!(plan.bounds, Bounds::Norm(_));
        let starts = THROUGH_START_SCALES.len() + 2 + THROUGH_FRAME_TURNS.len();
        for start in 0..starts {
            let n = THROUGH_START_SCALES.len();
            let begun = match THROUGH_START_SCALES.get(start) {
                Some(&s) => start_scaled(&plan, pieces, s, Frame::Own),
                None if start == n => {
                    reset(&plan, pieces);
                    true
                }
                // Under norm limits in two axes, also each segment in the
                // frame along its displacement, and every segment in one
                // frame turned by each of THROUGH_FRAME_TURNS (design §12).
                None if framed && start == n + 1 => start_scaled(&plan, pieces, 1.0, Frame::Along),
                None if framed => match THROUGH_FRAME_TURNS.get(start - n - 2) {
                    Some(&turn) => start_scaled(&plan, pieces, 1.0, Frame::Turned(turn)),
                    None => false,
                },
                None => false,
            };
            if !begun {
                continue;
            }
            search(&plan, pieces);
            let t = total(pieces);
            if t < best {
                best = t;
                save(pieces);
            }
        }
        restore(&plan, pieces);
    }
    let mut t = 0.0;
    for piece in pieces.iter_mut() {
        piece.start = t;
        t += piece.duration();
    }
    times_resolved(points, dim, pieces)?;
    Ok(Through {
        points,
        dim,
        pieces: storage.get(..segments).unwrap_or(&[]),
        duration: t,
    })
}

/// The time-resolution rule (design §1, §12): where f64 cannot tell a
/// segment's end time from its start (a span of 3 after one of 3.7e25 at
/// vmax 2, amax 0.001: 1.8e25 s, whose ulp is 4e9 s), its way points
/// share one instant, so `at` there can give only one of them. Allowed
/// while the positions lost there are within the resolution of the path's
/// coordinates ([`crate::resolution`]: a last segment of 1e-45 s moving y
/// by 7.5e-134 at magnitude 1; the fuzz case's 3.8 on x at magnitude
/// 3.7e25), else refused `OutOfRange`.
fn times_resolved(points: &[f64], dim: usize, pieces: &[ThroughPiece]) -> Result<(), Error> {
    crate::resolution::check_links(points, dim, pieces.iter(), ThroughPiece::duration)
}

/// The summed duration of the pieces.
fn total(pieces: &[ThroughPiece]) -> f64 {
    pieces.iter().map(ThroughPiece::duration).sum()
}

/// The way point count, after the checks of [`plan_through`].
fn check(points: &[f64], dim: usize, capacity: usize) -> Result<usize, Error> {
    let n = crate::path::check_free_points(points, dim)?;
    if capacity < n - 1 {
        return Err(Error::WrongLength {
            field: Field::Storage,
            expected: n - 1,
            actual: capacity,
        });
    }
    Ok(n)
}

/// The frames a start puts the segments in (design §12).
#[derive(Clone, Copy)]
enum Frame {
    /// The way points' own axes.
    Own,
    /// Each segment's first axis along its displacement.
    Along,
    /// Every segment's first axis at this angle from the first way point
    /// axis (two axes).
    Turned(f64),
}

/// A segment's box under norm limits (design §12): per axis, its shares of
/// the velocity, the acceleration and the jerk limit (each row's squares
/// sum to 1), in the segment's frame: the reflection that takes the first
/// axis to `frame` (all zero, or the first axis itself: the way points'
/// own axes).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Share {
    rows: [[f64; MAX_AXES]; 3],
    frame: [f64; MAX_AXES],
}

impl Share {
    /// The normal `n = e₁ − frame` of the reflection `x − 2n(n·x)/|n|²` and
    /// `|n|²`; `None` for the way points' own axes.
    fn normal(&self) -> Option<([f64; MAX_AXES], f64)> {
        if self.frame.iter().all(|x| *x == 0.0) {
            return None;
        }
        let mut n = [0.0; MAX_AXES];
        let mut nn = 0.0;
        for (k, (x, r)) in n.iter_mut().zip(&self.frame).enumerate() {
            *x = if k == 0 { 1.0 - r } else { -r };
            nn += *x * *x;
        }
        if nn > 0.0 {
            Some((n, nn))
        } else {
            None
        }
    }

    /// The bounds per axis of the way points' own axes that the box
    /// implies: itself in those axes; in a frame of its own, the whole norm
    /// limits (the searches' steps and clamps use these, and
    /// [`Planner::fits`] checks the state in the frame).
    fn world(&self) -> Share {
        if self.normal().is_none() {
            return *self;
        }
        Share {
            rows: [[1.0; MAX_AXES]; 3],
            frame: [0.0; MAX_AXES],
        }
    }

    /// `x` in the segment's frame (the reflection is its own inverse: also
    /// back from it).
    fn reflect(&self, x: &[f64; MAX_AXES]) -> [f64; MAX_AXES] {
        let Some((n, nn)) = self.normal() else {
            return *x;
        };
        let dot: f64 = n.iter().zip(x).map(|(a, b)| a * b).sum();
        let f = 2.0 * dot / nn;
        let mut y = *x;
        for (yk, nk) in y.iter_mut().zip(&n) {
            *yk -= f * nk;
        }
        y
    }
}

/// The limits a through path is planned under.
#[derive(Clone, Copy)]
enum Bounds<'p, 'l> {
    /// Per axis, the same in every segment.
    Axes(&'p MotionLimits<'l>),
    /// On the Euclidean norms, shared out between the axes per segment.
    Norm(Limits),
}

/// What every segment is planned from.
struct Planner<'p, 'l> {
    points: &'p [f64],
    dim: usize,
    bounds: Bounds<'p, 'l>,
    shape: Shape,
}

/// Scales `w`'s first `d` shares (each raised to [`THROUGH_SHARE_FLOOR`]
/// first) so that their squares sum to 1: the box of limits `w_k·L` then
/// lies in the ball of radius `L` (design §12).
fn normalise(w: &mut [f64; MAX_AXES], d: usize) {
    // `max` ignores NaN: an overflowed share becomes the floor.
    let mut sum = 0.0;
    for x in w.iter_mut().take(d) {
        *x = x.max(THROUGH_SHARE_FLOOR);
        sum += *x * *x;
    }
    let norm = sqrt(sum);
    for x in w.iter_mut().take(d) {
        *x /= norm;
    }
}

impl Planner<'_, '_> {
    fn point(&self, i: usize) -> &[f64] {
        self.points
            .get(i * self.dim..(i + 1) * self.dim)
            .unwrap_or(&[])
    }

    /// Segment `i`'s first shares of norm limits: in proportion to its
    /// displacement (each axis then at the line's own limits, as a path's
    /// line is planned, design §5), equal shares if it has none. All zero
    /// under per-axis limits (unused).
    fn straight_share(&self, i: usize) -> Share {
        let mut w = [0.0; MAX_AXES];
        if let Bounds::Norm(_) = self.bounds {
            let d = self.dim.min(MAX_AXES);
            let (p, q) = (self.point(i), self.point(i + 1));
            let mut len = 0.0;
            for (x, (a, b)) in w.iter_mut().zip(p.iter().zip(q)) {
                *x = fabs(b - a);
                len += *x * *x;
            }
            let len = sqrt(len);
            for x in w.iter_mut().take(d) {
                *x = if len > 0.0 { *x / len } else { 1.0 };
            }
            normalise(&mut w, d);
        }
        Share {
            rows: [w; 3],
            frame: [0.0; MAX_AXES],
        }
    }

    /// Axis `k`'s limits in a segment with the shares `share`.
    fn axis_limits(&self, share: &Share, k: usize) -> Result<Limits, Error> {
        match self.bounds {
            Bounds::Axes(MotionLimits::Same(l)) => Ok(*l),
            Bounds::Axes(MotionLimits::PerAxis(a)) => {
                let at = |x: &[f64]| x.get(k).copied().unwrap_or(f64::NAN);
                Limits::new(
                    at(a.max_velocity()),
                    at(a.max_acceleration()),
                    at(a.max_jerk()),
                )
            }
            Bounds::Norm(l) => {
                let w = |q: usize| {
                    share
                        .rows
                        .get(q)
                        .and_then(|r| r.get(k))
                        .copied()
                        .unwrap_or(f64::NAN)
                };
                Limits::new(
                    l.max_velocity() * w(0),
                    l.max_acceleration() * w(1),
                    l.max_jerk() * w(2),
                )
            }
        }
    }

    /// Axis `k`'s usable velocity limit under the shape in a segment with
    /// the shares `share` (below `vmax` for `sine`:
    /// [`Shape::usable_max_velocity`]).
    fn usable(&self, share: &Share, k: usize) -> f64 {
        self.axis_limits(share, k)
            .map_or(0.0, |l| self.shape.usable_max_velocity(&l))
    }

    /// Axis `k`'s largest velocity at way point `i`: within the usable
    /// limits of both segments it joins.
    fn cap(&self, pieces: &[ThroughPiece], i: usize, k: usize) -> f64 {
        let mut cap = f64::INFINITY;
        for p in [pieces.get(i.wrapping_sub(1)), pieces.get(i)]
            .into_iter()
            .flatten()
        {
            cap = cap.min(self.usable(&p.share.world(), k));
        }
        if cap.is_finite() {
            cap
        } else {
            0.0
        }
    }

    /// Axis `k`'s usable acceleration limit at way point `i`: within both
    /// segments it joins.
    fn acceleration_cap(&self, pieces: &[ThroughPiece], i: usize, k: usize) -> f64 {
        let mut cap = f64::INFINITY;
        for p in [pieces.get(i.wrapping_sub(1)), pieces.get(i)]
            .into_iter()
            .flatten()
        {
            let a = self.axis_limits(&p.share.world(), k).map_or(0.0, |l| {
                self.shape.usable_max_acceleration(l.max_acceleration())
            });
            cap = cap.min(a);
        }
        if cap.is_finite() {
            cap
        } else {
            0.0
        }
    }

    /// A motion from `from` at `(v1, a1)` to `to` at `v2` (zero
    /// acceleration; empty slices: zero) under the shares `share`,
    /// synchronised in time (design §10).
    fn segment(
        &self,
        from: &[f64],
        to: &[f64],
        share: &Share,
        v1: &[f64],
        a1: &[f64],
        v2: &[f64],
    ) -> Result<Motion, Error> {
        let options = MotionOptions {
            shape: self.shape,
            sync: Sync::Time,
            duration: None,
        };
        let target = Target::Position { p2: to, v2 };
        match self.bounds {
            Bounds::Axes(limits) => plan_motion(from, v1, a1, &target, limits, options),
            Bounds::Norm(l) => {
                let d = self.dim.min(MAX_AXES);
                let (mut v, mut a, mut j) = ([0.0; MAX_AXES], [0.0; MAX_AXES], [0.0; MAX_AXES]);
                let [wv, wa, wj] = &share.rows;
                for (((vk, ak), jk), ((x, y), z)) in v
                    .iter_mut()
                    .zip(&mut a)
                    .zip(&mut j)
                    .zip(wv.iter().zip(wa).zip(wj))
                {
                    *vk = l.max_velocity() * x;
                    *ak = l.max_acceleration() * y;
                    *jk = l.max_jerk() * z;
                }
                let axes = AxisLimits::new(
                    v.get(..d).unwrap_or(&[]),
                    a.get(..d).unwrap_or(&[]),
                    j.get(..d).unwrap_or(&[]),
                )?;
                plan_motion(from, v1, a1, &target, &MotionLimits::PerAxis(axes), options)
            }
        }
    }

    /// Interior way point `i`'s velocity at scale `s` ∈ [0, 1] (design
    /// §12): per axis the smaller of the two adjacent rest-to-rest average
    /// velocities, zero where the axis turns back (or does not move on one
    /// side), the vector scaled so that at `s = 1` its largest axis is at
    /// that axis's usable velocity limit.
    fn velocity(&self, pieces: &[ThroughPiece], i: usize, s: f64, v: &mut [f64; MAX_AXES]) {
        *v = [0.0; MAX_AXES];
        let (Some(before), Some(after)) = (
            pieces
                .get(i.wrapping_sub(1))
                .map(ThroughPiece::stop_duration),
            pieces.get(i).map(ThroughPiece::stop_duration),
        ) else {
            return;
        };
        if !(before > 0.0 && after > 0.0 && s > 0.0) {
            return;
        }
        let (p0, p1, p2) = (self.point(i - 1), self.point(i), self.point(i + 1));
        let mut largest = f64::INFINITY;
        for k in 0..self.dim.min(MAX_AXES) {
            let d0 = p1.get(k).copied().unwrap_or(0.0) - p0.get(k).copied().unwrap_or(0.0);
            let d1 = p2.get(k).copied().unwrap_or(0.0) - p1.get(k).copied().unwrap_or(0.0);
            let m = if d0 > 0.0 && d1 > 0.0 || d0 < 0.0 && d1 < 0.0 {
                let (m0, m1) = (d0 / before, d1 / after);
                if fabs(m0) < fabs(m1) {
                    m0
                } else {
                    m1
                }
            } else {
                0.0
            };
            if let Some(vk) = v.get_mut(k) {
                *vk = m;
            }
            if m != 0.0 {
                largest = largest.min(self.cap(pieces, i, k) / fabs(m));
            }
        }
        if !largest.is_finite() {
            *v = [0.0; MAX_AXES];
            return;
        }
        for (k, vk) in v.iter_mut().enumerate().take(self.dim) {
            // The product may round a hair above the limit: clamp (by
            // max/min, which never panic, unlike `f64::clamp` on NaN).
            let cap = self.cap(pieces, i, k);
            *vk = (*vk * largest * s).max(-cap).min(cap);
        }
    }

    /// [`Planner::velocity`], halved (at most [`THROUGH_FIT_HALVINGS`]
    /// times, then zero) until it fits both segments' boxes (it does at
    /// once unless one of them is in a frame of its own).
    fn fitted_velocity(&self, pieces: &[ThroughPiece], i: usize, s: f64, v: &mut [f64; MAX_AXES]) {
        self.velocity(pieces, i, s, v);
        let shares = [
            pieces.get(i.wrapping_sub(1)).map(|p| &p.share),
            pieces.get(i).map(|p| &p.share),
        ];
        for _ in 0..THROUGH_FIT_HALVINGS {
            if self.fits(shares, v, &[0.0; MAX_AXES]) {
                return;
            }
            for x in v.iter_mut() {
                *x *= 0.5;
            }
        }
        if !self.fits(shares, v, &[0.0; MAX_AXES]) {
            *v = [0.0; MAX_AXES];
        }
    }

    /// Segment `i` under the shares `share` from `(v1, a1)` at way point
    /// `i` to `(v2, a2)` at `i + 1`: planned forwards if `a2` is zero,
    /// else backwards from way point `i + 1` at `(−v2, a2)` to `i` at
    /// `−v1` if `a1` is zero (the reversed motion, whether it is), else
    /// `None`, as when the motion planner refuses.
    fn between(
        &self,
        i: usize,
        share: &Share,
        (v1, a1): (&[f64; MAX_AXES], &[f64; MAX_AXES]),
        (v2, a2): (&[f64; MAX_AXES], &[f64; MAX_AXES]),
    ) -> Option<(Motion, bool)> {
        let d = self.dim.min(MAX_AXES);
        let zero = |x: &[f64; MAX_AXES]| x.iter().all(|y| *y == 0.0);
        // In a frame of its own, the segment is planned from the origin to
        // its displacement reflected into the frame, every vector likewise
        // (design §12); `ThroughPiece::at` maps back.
        let q1 = [0.0; MAX_AXES];
        let mut delta = [0.0; MAX_AXES];
        let framed = share.normal().is_some();
        if framed {
            for (x, (a, b)) in delta
                .iter_mut()
                .zip(self.point(i).iter().zip(self.point(i + 1)))
            {
                *x = b - a;
            }
        }
        let q2 = share.reflect(&delta);
        let (p1, p2): (&[f64], &[f64]) = if framed {
            (q1.get(..d).unwrap_or(&[]), q2.get(..d).unwrap_or(&[]))
        } else {
            (self.point(i), self.point(i + 1))
        };
        let (v1, a1, v2, a2) = (
            share.reflect(v1),
            share.reflect(a1),
            share.reflect(v2),
            share.reflect(a2),
        );
        if zero(&a2) {
            self.segment(
                p1,
                p2,
                share,
                v1.get(..d).unwrap_or(&[]),
                a1.get(..d).unwrap_or(&[]),
                v2.get(..d).unwrap_or(&[]),
            )
            .ok()
            .map(|m| (m, false))
        } else if zero(&a1) {
            let (mut n1, mut n2) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
            for ((x, y), (a, b)) in n1.iter_mut().zip(&mut n2).zip(v2.iter().zip(&v1)) {
                *x = -a;
                *y = -b;
            }
            self.segment(
                p2,
                p1,
                share,
                n1.get(..d).unwrap_or(&[]),
                a2.get(..d).unwrap_or(&[]),
                n2.get(..d).unwrap_or(&[]),
            )
            .ok()
            .map(|m| (m, true))
        } else {
            None
        }
    }

    /// Whether `(v, a)` may be a way point's state in segments with the
    /// shares `shares` (design §12): each axis within its usable
    /// acceleration, and where it accelerates within its usable velocity
    /// even once the acceleration is brought to zero (`|v| + a²/2jmax` with
    /// the constant-jerk ramp, `|v| + a²/jmax` for the slower shapes, as
    /// design §11 bounds them), whichever way the segment is played.
    fn fits(&self, shares: [Option<&Share>; 2], v: &[f64; MAX_AXES], a: &[f64; MAX_AXES]) -> bool {
        // The velocity gained bringing `a` to zero at the jerk limit, per
        // `a²/jmax`.
        let gain = match self.shape {
            Shape::ConstantJerk => 0.5,
            _ => 1.0,
        };
        for share in shares.iter().flatten() {
            // In a frame of its own, the state in it; the velocity is then
            // checked too (elsewhere the searches clamp it per axis).
            let framed = share.normal().is_some();
            let (v, a) = (share.reflect(v), share.reflect(a));
            for (k, (vk, ak)) in v.iter().zip(&a).enumerate().take(self.dim) {
                if *ak == 0.0 && !framed {
                    continue;
                }
                let Ok(l) = self.axis_limits(share, k) else {
                    return false;
                };
                let (vcap, acap) = (
                    self.shape.usable_max_velocity(&l),
                    self.shape.usable_max_acceleration(l.max_acceleration()),
                );
                if !(fabs(*ak) <= acap && fabs(*vk) + gain * ak * ak / l.max_jerk() <= vcap) {
                    return false;
                }
            }
        }
        true
    }
}

/// The velocity chosen at way point `i` (rest at the ends).
fn velocity_at(pieces: &[ThroughPiece], i: usize) -> [f64; MAX_AXES] {
    match i.checked_sub(1) {
        Some(j) if i < pieces.len() => pieces.get(j).map_or([0.0; MAX_AXES], |p| p.end_velocity),
        _ => [0.0; MAX_AXES],
    }
}

/// The acceleration chosen at way point `i` (zero at the ends).
fn acceleration_at(pieces: &[ThroughPiece], i: usize) -> [f64; MAX_AXES] {
    match i.checked_sub(1) {
        Some(j) if i < pieces.len() => pieces
            .get(j)
            .map_or([0.0; MAX_AXES], |p| p.end_acceleration),
        _ => [0.0; MAX_AXES],
    }
}

/// Way point `i`'s state: velocity and acceleration.
fn state_at(pieces: &[ThroughPiece], i: usize) -> ([f64; MAX_AXES], [f64; MAX_AXES]) {
    (velocity_at(pieces, i), acceleration_at(pieces, i))
}

/// Segment `i`'s shares (all zero out of range).
fn share_of(pieces: &[ThroughPiece], i: usize) -> Share {
    pieces.get(i).map_or(Share::default(), |p| p.share)
}

/// The local searches of design §12 from the current velocities, again
/// while a cycle still shortens the path (a changed neighbour moves a way
/// point's best velocity), at most [`THROUGH_CYCLES`] times.
fn search(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    for _ in 0..THROUGH_CYCLES {
        let before = total(pieces);
        search_speeds(plan, pieces);
        search_axes(plan, pieces);
        search_accelerations(plan, pieces);
        for i in 1..pieces.len() {
            fit_waypoint(plan, pieces, i);
        }
        if matches!(plan.bounds, Bounds::Norm(_)) {
            search_shares(plan, pieces);
            search_frames(plan, pieces);
        }
        if !(total(pieces) < before) {
            break;
        }
    }
}

/// Keeps the current velocities and shares as the best so far.
fn save(pieces: &mut [ThroughPiece]) {
    for p in pieces.iter_mut() {
        p.best_velocity = p.end_velocity;
        p.best_acceleration = p.end_acceleration;
        p.best_share = p.share;
    }
}

/// Back to the best velocities and shares kept, every segment re-planned
/// (as it was planned when kept: deterministic; should a re-plan fail,
/// every way point goes back to rest).
fn restore(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    for p in pieces.iter_mut() {
        p.end_velocity = p.best_velocity;
        p.end_acceleration = p.best_acceleration;
        p.share = p.best_share;
    }
    replan(plan, pieces);
}

/// Every segment re-planned from the velocities and shares in the pieces
/// (back to rest everywhere should one fail).
fn replan(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    let mut planned = true;
    for i in 0..pieces.len() {
        let share = share_of(pieces, i);
        let (v1, a1) = state_at(pieces, i);
        let (v2, a2) = state_at(pieces, i + 1);
        match plan.between(i, &share, (&v1, &a1), (&v2, &a2)) {
            Some((m, reversed)) => {
                if let Some(p) = pieces.get_mut(i) {
                    p.motion = Some(m);
                    p.reversed = reversed;
                }
            }
            None => planned = false,
        }
    }
    if !planned {
        reset(plan, pieces);
    }
}

/// A start for the searches (design §12): every interior way point at
/// scale `s` of its direction (under norm limits with the best mix of
/// shares of [`THROUGH_SHARE_MIXES`] at that scale), every segment
/// re-planned; false (nothing changed) if a motion fails at every mix.
fn start_scaled(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece], s: f64, frame: Frame) -> bool {
    let mixes: &[f64] = match plan.bounds {
        Bounds::Norm(_) => &THROUGH_SHARE_MIXES,
        Bounds::Axes(_) => &[0.0],
    };
    let mut best = (f64::INFINITY, None);
    for &mix in mixes {
        set_shares(plan, pieces, mix, frame);
        let t = scaled_total(plan, pieces, s);
        if t < best.0 {
            best = (t, Some(mix));
        }
    }
    let Some(mix) = best.1 else {
        reset(plan, pieces);
        return false;
    };
    set_shares(plan, pieces, mix, frame);
    // The directions depend on the stop durations and shares only, which
    // stay: set every way point's velocity first, then re-plan.
    let mut v = [0.0; MAX_AXES];
    for i in 0..pieces.len() {
        plan.fitted_velocity(pieces, i + 1, s, &mut v);
        if let Some(p) = pieces.get_mut(i) {
            p.end_velocity = v;
            p.end_acceleration = [0.0; MAX_AXES];
        }
    }
    replan(plan, pieces);
    true
}

/// The whole path's duration with every interior way point at scale `s` of
/// its direction under the current shares (infinite if a motion fails).
fn scaled_total(plan: &Planner<'_, '_>, pieces: &[ThroughPiece], s: f64) -> f64 {
    let (mut v1, mut v2) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
    let mut total = 0.0;
    for i in 0..pieces.len() {
        plan.fitted_velocity(pieces, i, s, &mut v1);
        plan.fitted_velocity(pieces, i + 1, s, &mut v2);
        let zero = [0.0; MAX_AXES];
        match plan.between(i, &share_of(pieces, i), (&v1, &zero), (&v2, &zero)) {
            Some((m, _)) => total += m.duration(),
            None => return f64::INFINITY,
        }
    }
    total
}

/// Every segment's shares at `mix` between its straight shares (0) and
/// equal shares (1), renormalised; exactly the straight shares at 0.
fn set_shares(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece], mix: f64, frame: Frame) {
    let d = plan.dim.min(MAX_AXES);
    let equal = 1.0 / sqrt(d as f64);
    for (i, p) in pieces.iter_mut().enumerate() {
        let mut w = plan.straight_share(i);
        let mut delta = [0.0; MAX_AXES];
        let mut len = 0.0;
        for (x, (a, b)) in delta
            .iter_mut()
            .zip(plan.point(i).iter().zip(plan.point(i + 1)))
        {
            *x = b - a;
            len += *x * *x;
        }
        let len = sqrt(len);
        let r = match frame {
            Frame::Own => None,
            Frame::Along => {
                let mut r = delta;
                for x in r.iter_mut() {
                    *x /= len;
                }
                Some(r)
            }
            Frame::Turned(turn) => {
                let mut r = [0.0; MAX_AXES];
                let [x, y, ..] = &mut r;
                (*x, *y) = (cos(turn), sin(turn));
                Some(r)
            }
        };
        if let (Some(r), true) = (r, len > 0.0 && len.is_finite()) {
            // The straight shares of the displacement's image in the frame.
            w.frame = r;
            let mut e = w.reflect(&delta);
            for x in e.iter_mut().take(d) {
                *x = fabs(*x) / len;
            }
            normalise(&mut e, d);
            w.rows = [e; 3];
        }
        if mix > 0.0 && matches!(plan.bounds, Bounds::Norm(_)) {
            for row in w.rows.iter_mut() {
                for x in row.iter_mut().take(d) {
                    *x = (1.0 - mix) * *x + mix * equal;
                }
                normalise(row, d);
            }
        }
        p.share = w;
    }
}

/// Back to rest at every way point (only reached if a deterministic re-plan
/// failed, which it does not; kept so that no path is ever inconsistent).
fn reset(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    for (i, p) in pieces.iter_mut().enumerate() {
        p.end_velocity = [0.0; MAX_AXES];
        p.end_acceleration = [0.0; MAX_AXES];
        p.reversed = false;
        p.share = plan.straight_share(i);
        p.motion = plan
            .segment(plan.point(i), plan.point(i + 1), &p.share, &[], &[], &[])
            .ok();
    }
}

/// Way point `i` at velocity `v` instead (its acceleration kept): see
/// [`try_state`].
fn try_velocity(
    plan: &Planner<'_, '_>,
    pieces: &mut [ThroughPiece],
    i: usize,
    v: &[f64; MAX_AXES],
) -> bool {
    try_state(plan, pieces, i, v, &acceleration_at(pieces, i))
}

/// Way point `i` at `(v, a)` instead, if the state fits
/// ([`Planner::fits`]) and makes the two segments it joins shorter together
/// (so the total never grows); whether it did.
fn try_state(
    plan: &Planner<'_, '_>,
    pieces: &mut [ThroughPiece],
    i: usize,
    v: &[f64; MAX_AXES],
    a: &[f64; MAX_AXES],
) -> bool {
    let (Some(pa), Some(pb)) = (pieces.get(i.wrapping_sub(1)), pieces.get(i)) else {
        return false;
    };
    if *v == pa.end_velocity && *a == pa.end_acceleration {
        return false;
    }
    if !plan.fits([Some(&pa.share), Some(&pb.share)], v, a) {
        return false;
    }
    let before = pa.duration() + pb.duration();
    let (s0, s2) = (state_at(pieces, i - 1), state_at(pieces, i + 1));
    let (Some((ma, ra)), Some((mb, rb))) = (
        plan.between(i - 1, &pa.share, (&s0.0, &s0.1), (v, a)),
        plan.between(i, &pb.share, (v, a), (&s2.0, &s2.1)),
    ) else {
        return false;
    };
    if !(ma.duration() + mb.duration() < before) {
        return false;
    }
    if let Some(p) = pieces.get_mut(i - 1) {
        p.motion = Some(ma);
        p.reversed = ra;
        p.end_velocity = *v;
        p.end_acceleration = *a;
    }
    if let Some(p) = pieces.get_mut(i) {
        p.motion = Some(mb);
        p.reversed = rb;
    }
    true
}

/// Axis `k` alone from `(p_i, v1, a1)` to `(p_{i+1}, v2, a2)` in segment
/// `i` under the shares `share` (backwards where `a2` is not zero, as
/// [`Planner::between`]): its minimum duration (infinite if refused).
fn axis_time(
    plan: &Planner<'_, '_>,
    i: usize,
    share: &Share,
    k: usize,
    (v1, a1): (f64, f64),
    (v2, a2): (f64, f64),
) -> f64 {
    let (Some(&p1), Some(&p2), Ok(l)) = (
        plan.point(i).get(k),
        plan.point(i + 1).get(k),
        plan.axis_limits(share, k),
    ) else {
        return f64::INFINITY;
    };
    let options = MotionOptions {
        shape: plan.shape,
        sync: Sync::None,
        duration: None,
    };
    let lim = MotionLimits::Same(l);
    let planned = if a2 == 0.0 {
        let target = Target::Position {
            p2: &[p2],
            v2: &[v2],
        };
        plan_motion(&[p1], &[v1], &[a1], &target, &lim, options)
    } else if a1 == 0.0 {
        let target = Target::Position {
            p2: &[p1],
            v2: &[-v1],
        };
        plan_motion(&[p2], &[-v2], &[a2], &target, &lim, options)
    } else {
        return f64::INFINITY;
    };
    planned.map_or(f64::INFINITY, |m| m.duration())
}

/// The way point fit (design §12): way point `i`'s velocity chosen over a
/// grid of each axis's velocities at once, its neighbours fixed. A
/// synchronised segment lasts as long as its slowest axis, and axis `k`'s
/// own time in each of the two segments depends on its own velocity only:
/// for each bound `τ` on the first segment's duration (every axis time on
/// the grid), each axis takes the velocity that is fastest in the second
/// segment among those within `τ` in the first; the `τ` with the smallest
/// sum wins. Its two synchronised motions are then planned and kept if
/// they beat the current ones ([`try_velocity`]); whether they did. This
/// moves all axes together, which the one-axis-at-a-time searches cannot
/// where two axes tie as a segment's slowest. `2·(THROUGH_FIT_GRID + 1)`
/// one-axis motions per axis and two motions.
fn fit_waypoint(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece], i: usize) -> bool {
    const G: usize = THROUGH_FIT_GRID + 1;
    let d = plan.dim.min(MAX_AXES);
    let (sa, sb) = (share_of(pieces, i.wrapping_sub(1)), share_of(pieces, i));
    // Each axis's time depends on its own velocity only in one frame.
    if i == 0 || i >= pieces.len() || sa.normal().is_some() || sb.normal().is_some() {
        return false;
    }
    let ((v_in, a_in), (cur, acc), (v_out, a_out)) = (
        state_at(pieces, i - 1),
        state_at(pieces, i),
        state_at(pieces, i + 1),
    );
    let at = |x: &[f64; MAX_AXES], k: usize| x.get(k).copied().unwrap_or(0.0);
    let mut vel = [[0.0; G]; MAX_AXES];
    let mut ta = [[f64::INFINITY; G]; MAX_AXES];
    let mut tb = [[f64::INFINITY; G]; MAX_AXES];
    for k in 0..d {
        let cap = plan.cap(pieces, i, k);
        let (Some(vk), Some(tak), Some(tbk)) = (vel.get_mut(k), ta.get_mut(k), tb.get_mut(k))
        else {
            continue;
        };
        for (g, ((v, a), b)) in vk
            .iter_mut()
            .zip(tak.iter_mut())
            .zip(tbk.iter_mut())
            .enumerate()
        {
            *v = if g < THROUGH_FIT_GRID {
                cap * (2.0 * g as f64 / (THROUGH_FIT_GRID - 1) as f64 - 1.0)
            } else {
                cur.get(k).copied().unwrap_or(0.0)
            };
            let mine = (*v, at(&acc, k));
            let (mut vs, mut accs) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
            if let (Some(x), Some(y)) = (vs.get_mut(k), accs.get_mut(k)) {
                (*x, *y) = mine;
            }
            if !plan.fits([Some(&sa), Some(&sb)], &vs, &accs) {
                continue;
            }
            *a = axis_time(plan, i - 1, &sa, k, (at(&v_in, k), at(&a_in, k)), mine);
            *b = axis_time(plan, i, &sb, k, mine, (at(&v_out, k), at(&a_out, k)));
        }
    }
    // The smallest bound every axis can meet in the first segment.
    let mut floor = 0.0f64;
    for tak in ta.iter().take(d) {
        floor = floor.max(tak.iter().copied().fold(f64::INFINITY, f64::min));
    }
    let mut best = (f64::INFINITY, f64::INFINITY);
    for tau in ta.iter().take(d).flat_map(|r| r.iter().copied()) {
        if !(tau >= floor && tau.is_finite()) {
            continue;
        }
        let mut second = 0.0f64;
        for (tak, tbk) in ta.iter().zip(&tb).take(d) {
            let fastest = tak
                .iter()
                .zip(tbk)
                .filter(|(a, _)| **a <= tau)
                .map(|(_, b)| *b)
                .fold(f64::INFINITY, f64::min);
            second = second.max(fastest);
        }
        if tau + second < best.0 {
            best = (tau + second, tau);
        }
    }
    let tau = best.1;
    if !tau.is_finite() {
        return false;
    }
    let mut v = cur;
    for k in 0..d {
        let (Some(tak), Some(tbk), Some(vk)) = (ta.get(k), tb.get(k), vel.get(k)) else {
            continue;
        };
        // The fastest in the second segment within τ in the first; of equal
        // ones, the fastest in the first.
        let mut pick = (f64::INFINITY, f64::INFINITY, 0.0);
        for ((a, b), x) in tak.iter().zip(tbk).zip(vk) {
            if *a <= tau && (*b < pick.0 || *b == pick.0 && *a < pick.1) {
                pick = (*b, *a, *x);
            }
        }
        if let Some(x) = v.get_mut(k) {
            *x = pick.2;
        }
    }
    try_velocity(plan, pieces, i, &v)
}

/// The speed search (design §12): for each round's step, each interior way
/// point tries its velocity scaled up and down by that step (from rest: its
/// direction at that scale).
fn search_speeds(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    let n = pieces.len() + 1;
    for step in THROUGH_SEARCH_STEPS {
        for i in 1..n - 1 {
            let cur = velocity_at(pieces, i);
            let mut tries = [cur; 2];
            if cur.iter().all(|x| *x == 0.0) {
                if let Some(t) = tries.first_mut() {
                    plan.fitted_velocity(pieces, i, step, t);
                }
            } else {
                for (t, f) in tries.iter_mut().zip([1.0 + step, 1.0 - step]) {
                    for (k, (tk, ck)) in t.iter_mut().zip(&cur).enumerate().take(plan.dim) {
                        let cap = plan.cap(pieces, i, k);
                        *tk = (ck * f).max(-cap).min(cap);
                    }
                }
            }
            for t in &tries {
                try_velocity(plan, pieces, i, t);
            }
        }
    }
}

/// The per-axis search (design §12): for each round's step, each interior
/// way point tries each axis's velocity up and down by that fraction of the
/// axis's usable limit.
fn search_axes(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    let n = pieces.len() + 1;
    for step in THROUGH_AXIS_STEPS {
        for i in 1..n - 1 {
            for k in 0..plan.dim.min(MAX_AXES) {
                let cap = plan.cap(pieces, i, k);
                for sign in [1.0, -1.0] {
                    let mut t = velocity_at(pieces, i);
                    if let Some(tk) = t.get_mut(k) {
                        *tk = (*tk + sign * step * cap).max(-cap).min(cap);
                    }
                    if try_velocity(plan, pieces, i, &t) {
                        // Kept: the other direction would undo it.
                        break;
                    }
                }
            }
        }
    }
}

/// The acceleration search (design §12): for each round's step, each
/// interior way point tries each axis's acceleration up and down by that
/// fraction of the axis's usable acceleration limit. A way point keeps a
/// non-zero acceleration only where both neighbours have none (a segment
/// is planned forwards or backwards: [`Planner::between`]), and only in a
/// state that fits ([`Planner::fits`]).
fn search_accelerations(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    let n = pieces.len() + 1;
    for step in THROUGH_ACCELERATION_STEPS {
        for i in 1..n - 1 {
            for k in 0..plan.dim.min(MAX_AXES) {
                let cap = plan.acceleration_cap(pieces, i, k);
                for sign in [1.0, -1.0] {
                    let (v, mut a) = state_at(pieces, i);
                    if let Some(ak) = a.get_mut(k) {
                        *ak = (*ak + sign * step * cap).max(-cap).min(cap);
                    }
                    if try_state(plan, pieces, i, &v, &a) {
                        // Kept: the other direction would undo it.
                        break;
                    }
                }
            }
        }
    }
}

/// The frame search under norm limits in two axes (design §12): for each
/// round's step, each segment tries its frame turned by that angle either
/// way (the way points' states kept, if they fit).
fn search_frames(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    if plan.dim != 2 || !matches!(plan.bounds, Bounds::Norm(_)) {
        return;
    }
    for step in THROUGH_FRAME_STEPS {
        for i in 0..pieces.len() {
            for sign in [1.0, -1.0] {
                let mut w = share_of(pieces, i);
                let [x, y, ..] = w.frame;
                let angle = if w.normal().is_some() {
                    atan2(y, x)
                } else {
                    0.0
                };
                let turned = angle + sign * step;
                w.frame = [0.0; MAX_AXES];
                let [x, y, ..] = &mut w.frame;
                (*x, *y) = (cos(turned), sin(turned));
                if try_share(plan, pieces, i, &w) {
                    // Kept: the other direction would undo it.
                    break;
                }
            }
        }
    }
}

/// The share search under norm limits (design §12): for each round's step,
/// each segment tries each axis's share of the norm limits times `1 + step`
/// and divided by it (renormalised).
fn search_shares(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    let d = plan.dim.min(MAX_AXES);
    for step in THROUGH_SHARE_STEPS {
        for i in 0..pieces.len() {
            // All three shares at once, then each of velocity,
            // acceleration and jerk alone.
            for rows in [&[0, 1, 2][..], &[0], &[1], &[2]] {
                for k in 0..d {
                    for f in [1.0 + step, 1.0 / (1.0 + step)] {
                        let mut w = share_of(pieces, i);
                        for &q in rows {
                            if let Some(row) = w.rows.get_mut(q) {
                                if let Some(wk) = row.get_mut(k) {
                                    *wk *= f;
                                }
                                normalise(row, d);
                            }
                        }
                        if try_share(plan, pieces, i, &w) {
                            // Kept: the other direction would undo it.
                            break;
                        }
                    }
                }
            }
        }
    }
}

/// Segment `i` under the shares `w` instead, the velocities at its two way
/// points brought within its new box, if the states still fit
/// ([`Planner::fits`]) and that makes the segments it changes (it and those
/// on either side) shorter together; whether it did.
fn try_share(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece], i: usize, w: &Share) -> bool {
    let Some(this) = pieces.get(i) else {
        return false;
    };
    if *w == this.share {
        return false;
    }
    let d = plan.dim.min(MAX_AXES);
    // The velocities at way points i and i + 1 within the new box (and the
    // neighbours' boxes, which they already are in).
    let clamp = |v: &mut [f64; MAX_AXES]| {
        if w.normal().is_some() {
            // In a frame of its own: checked by `fits` below.
            return;
        }
        for (k, x) in v.iter_mut().enumerate().take(d) {
            let cap = plan.usable(w, k);
            *x = x.max(-cap).min(cap);
        }
    };
    let (mut v_in, a_in) = state_at(pieces, i);
    let (mut v_out, a_out) = state_at(pieces, i + 1);
    clamp(&mut v_in);
    clamp(&mut v_out);
    let (prev_share, next_share) = (
        pieces.get(i.wrapping_sub(1)).map(|p| &p.share),
        pieces.get(i + 1).map(|p| &p.share),
    );
    if !(plan.fits([prev_share, Some(w)], &v_in, &a_in)
        && plan.fits([Some(w), next_share], &v_out, &a_out))
    {
        return false;
    }
    let in_moved = v_in != velocity_at(pieces, i);
    let out_moved = v_out != velocity_at(pieces, i + 1);
    let mut before = this.duration();
    let Some((m, r)) = plan.between(i, w, (&v_in, &a_in), (&v_out, &a_out)) else {
        return false;
    };
    let mut after = m.duration();
    let mut prev = None;
    if in_moved {
        let Some(p) = pieces.get(i.wrapping_sub(1)) else {
            return false;
        };
        let s0 = state_at(pieces, i - 1);
        let Some(mp) = plan.between(i - 1, &p.share, (&s0.0, &s0.1), (&v_in, &a_in)) else {
            return false;
        };
        before += p.duration();
        after += mp.0.duration();
        prev = Some(mp);
    }
    let mut next = None;
    if out_moved {
        let Some(q) = pieces.get(i + 1) else {
            return false;
        };
        let s3 = state_at(pieces, i + 2);
        let Some(mq) = plan.between(i + 1, &q.share, (&v_out, &a_out), (&s3.0, &s3.1)) else {
            return false;
        };
        before += q.duration();
        after += mq.0.duration();
        next = Some(mq);
    }
    if !(after < before) {
        return false;
    }
    if let Some((mp, rp)) = prev {
        if let Some(p) = pieces.get_mut(i - 1) {
            p.motion = Some(mp);
            p.reversed = rp;
            p.end_velocity = v_in;
        }
    }
    if let Some((mq, rq)) = next {
        if let Some(q) = pieces.get_mut(i + 1) {
            q.motion = Some(mq);
            q.reversed = rq;
        }
    }
    if let Some(p) = pieces.get_mut(i) {
        p.motion = Some(m);
        p.reversed = r;
        p.share = *w;
        p.end_velocity = v_out;
    }
    true
}

impl<'a> Through<'a> {
    /// The view of a path [`plan_through`] planned into `pieces` from
    /// `points` and `dim` (a binding that owns the storage keeps those and
    /// looks at them again). Checks the lengths and the time-resolution
    /// rule (design §1; `OutOfRange`) only: pieces from another plan give
    /// that plan's motions.
    ///
    /// ```
    /// use jerkplan::motion::MotionLimits;
    /// use jerkplan::through::{plan_through, Through, ThroughPiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 1.0, 3.0];
    /// let mut storage = [ThroughPiece::default(); 2];
    /// let t = plan_through(&pts, 1, &lim, Shape::Sine, &mut storage).unwrap().duration();
    /// assert_eq!(Through::from_planned(&pts, 1, &storage).unwrap().duration(), t);
    /// ```
    pub fn from_planned(
        points: &'a [f64],
        dim: usize,
        pieces: &'a [ThroughPiece],
    ) -> Result<Through<'a>, Error> {
        let n = check(points, dim, pieces.len())?;
        let pieces = pieces.get(..n - 1).unwrap_or(&[]);
        if pieces.iter().any(|p| p.motion.is_none()) {
            return Err(Error::WrongLength {
                field: Field::Storage,
                expected: n - 1,
                actual: pieces.iter().filter(|p| p.motion.is_some()).count(),
            });
        }
        times_resolved(points, dim, pieces)?;
        let duration = pieces.last().map_or(0.0, |p| p.start + p.duration());
        Ok(Through {
            points,
            dim,
            pieces,
            duration,
        })
    }
}

impl Through<'_> {
    /// Total duration in seconds.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The duration stopping at every way point would take (the baseline:
    /// never exceeded).
    pub fn stop_duration(&self) -> f64 {
        self.pieces.iter().map(ThroughPiece::stop_duration).sum()
    }

    /// Number of axes.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Number of way points.
    pub fn len(&self) -> usize {
        self.pieces.len() + 1
    }

    /// Always false: a through path has at least two way points.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The segments, in order.
    pub fn pieces(&self) -> &[ThroughPiece] {
        self.pieces
    }

    /// When the path is at way point `i` (0 at the first, the duration at
    /// the last); `None` out of range.
    pub fn waypoint_time(&self, i: usize) -> Option<f64> {
        match self.pieces.get(i) {
            Some(p) => Some(p.start),
            None if i == self.pieces.len() => Some(self.duration),
            None => None,
        }
    }

    /// The velocity at way point `i` into `v` (as long as it is, up to the
    /// axis count): the end velocity of the segment into it, exactly the
    /// start velocity of the segment out of it. Zero at both ends.
    pub fn waypoint_velocity(&self, i: usize, v: &mut [f64]) {
        for x in v.iter_mut() {
            *x = 0.0;
        }
        let Some(piece) = i.checked_sub(1).and_then(|j| self.pieces.get(j)) else {
            return;
        };
        let d = self.dim.min(MAX_AXES);
        let (mut p, mut a, mut j) = ([0.0; MAX_AXES], [0.0; MAX_AXES], [0.0; MAX_AXES]);
        let mut w = [0.0; MAX_AXES];
        piece.at(
            piece.duration(),
            p.get_mut(..d).unwrap_or(&mut []),
            w.get_mut(..d).unwrap_or(&mut []),
            a.get_mut(..d).unwrap_or(&mut []),
            j.get_mut(..d).unwrap_or(&mut []),
        );
        for (x, y) in v.iter_mut().zip(w.iter().take(d)) {
            *x = *y;
        }
    }

    /// Every axis's state at `t` into the caller's arrays (each as long as it
    /// is, up to the axis count). At a way point's time, the segment that
    /// starts there; outside `[0, duration]` the time is clamped. At the
    /// last way point the exact end.
    pub fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        let last = self.points.len() / self.dim.max(1) - 1;
        let end = self
            .points
            .get(last * self.dim..(last + 1) * self.dim)
            .unwrap_or(&[]);
        crate::chain::at(self.pieces, self.duration, end, self.dim, t, p, v, a, j);
    }

    /// Samples every `period` (finite, > 0): `t = k·period` below
    /// `T − ε·period`, then `T` (the rule of [`crate::sampling`]).
    ///
    /// ```
    /// use jerkplan::motion::MotionLimits;
    /// use jerkplan::through::{plan_through, ThroughPiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 1.0, 0.5, 2.0];
    /// let mut storage = [ThroughPiece::default(); 3];
    /// let path = plan_through(&pts, 1, &lim, Shape::Smooth, &mut storage).unwrap();
    /// let (mut p, mut v, mut a, mut j) = ([0.0], [0.0], [0.0], [0.0]);
    /// let mut count = 0;
    /// for s in path.samples(0.01).unwrap() {
    ///     s.state(&mut p, &mut v, &mut a, &mut j);
    ///     count += 1;
    /// }
    /// assert_eq!(count, path.sample_count(0.01).unwrap());
    /// assert_eq!((p, v), ([2.0], [0.0]));
    /// ```
    pub fn samples(&self, period: f64) -> Result<ThroughSamples<'_>, Error> {
        ChainSamples::new(*self, period)
    }

    /// How many samples [`Through::samples`] yields for `period`.
    pub fn sample_count(&self, period: f64) -> Result<u64, Error> {
        sample_count(self.duration, period)
    }
}

/// One sample of a through path: its time, to evaluate into the caller's
/// arrays ([`ChainSample::state`]).
pub type ThroughSample<'a> = ChainSample<Through<'a>>;

/// Iterator over a through path's samples at a fixed period.
pub type ThroughSamples<'a> = ChainSamples<Through<'a>>;

impl ChainPath for Through<'_> {
    fn duration(&self) -> f64 {
        self.duration
    }

    fn state_at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        self.at(t, p, v, a, j);
    }
}
