//! Through the way points (design §12): a joint-space path that hits every
//! way point exactly and is free between them. It is a sequence of
//! synchronised any-state motions ([`crate::motion`], `Sync::Time`, design
//! §10), one per pair of consecutive way points, at rest at both ends and
//! through each interior way point at a chosen velocity vector with zero
//! acceleration (the motions end at `a = 0`).
//!
//! Steps (each a function below): check the request → every segment
//! rest to rest (the stop-at-every-point plan, the baseline, kept in the
//! storage) → each interior way point's direction from its neighbours →
//! the best of a few uniform speed scales → a bounded local search on each
//! way point's scale that never lengthens the path.
//!
//! No allocation: the caller's storage holds one [`ThroughPiece`] per
//! segment, as [`crate::path::plan_path`] takes its slots.

use crate::chain::{ChainPath, ChainSample, ChainSamples};
use crate::error::{Error, Field};
use crate::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target, MAX_AXES};
use crate::sampling::sample_count;
use crate::shape::Shape;
use libm::fabs;

/// The uniform speed scales tried first, as fractions of each way point's
/// largest velocity along its direction (design §12): the best of them (or
/// stopping, if faster) is where the local search starts.
pub const THROUGH_START_SCALES: [f64; 3] = [1.0, 0.5, 0.25];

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
}

impl ThroughPiece {
    /// The segment's motion (`None` only in unused storage).
    pub fn motion(&self) -> Option<&Motion> {
        self.motion.as_ref()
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
        if let Some(m) = self.motion() {
            m.at(t, p, v, a, j);
        }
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
/// first and every later choice is kept only if it is faster. Bounded work:
/// at most `5·s + 4·(16·(s − 1) + 32·(s − 1)·dim)` motions for `s`
/// segments ([`THROUGH_START_SCALES`], [`THROUGH_SEARCH_STEPS`],
/// [`THROUGH_AXIS_STEPS`], [`THROUGH_CYCLES`]).
///
/// Errors: a `dim` of 0 or above [`MAX_AXES`] ([`Error::OutOfDomainAt`] /
/// [`Error::WrongLength`] on the dimension), way points not a whole number
/// of `dim` or fewer than two, a non-finite coordinate (naming the way
/// point), storage too short, per-axis limits of the wrong length, or a
/// rest-to-rest segment the motion planner refuses (its error).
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
    let n = check(points, dim, storage.len())?;
    let segments = n - 1;
    let plan = Planner {
        points,
        dim,
        limits,
        shape,
    };
    let pieces = storage.get_mut(..segments).unwrap_or(&mut []);
    // The baseline: rest at every way point.
    for (i, piece) in pieces.iter_mut().enumerate() {
        let m = plan.segment(i, &[], &[])?;
        *piece = ThroughPiece {
            motion: Some(m),
            start: 0.0,
            stop_duration: m.duration(),
            end_velocity: [0.0; MAX_AXES],
        };
    }
    if segments >= 2 {
        start_scales(&plan, pieces);
        // The searches again while a cycle still shortens the path: a
        // changed neighbour moves a way point's best velocity.
        for _ in 0..THROUGH_CYCLES {
            let before: f64 = pieces.iter().map(ThroughPiece::duration).sum();
            search_speeds(&plan, pieces);
            search_axes(&plan, pieces);
            let after: f64 = pieces.iter().map(ThroughPiece::duration).sum();
            if !(after < before) {
                break;
            }
        }
    }
    let mut t = 0.0;
    for piece in pieces.iter_mut() {
        piece.start = t;
        t += piece.duration();
    }
    Ok(Through {
        points,
        dim,
        pieces: storage.get(..segments).unwrap_or(&[]),
        duration: t,
    })
}

/// The way point count, after the checks of [`plan_through`].
fn check(points: &[f64], dim: usize, capacity: usize) -> Result<usize, Error> {
    if dim > MAX_AXES {
        return Err(Error::WrongLength {
            field: Field::Dimension,
            expected: MAX_AXES,
            actual: dim,
        });
    }
    let n = crate::path::check_points(points, dim)?;
    if capacity < n - 1 {
        return Err(Error::WrongLength {
            field: Field::Storage,
            expected: n - 1,
            actual: capacity,
        });
    }
    Ok(n)
}

/// What every segment is planned from.
struct Planner<'p, 'l> {
    points: &'p [f64],
    dim: usize,
    limits: &'p MotionLimits<'l>,
    shape: Shape,
}

impl Planner<'_, '_> {
    fn point(&self, i: usize) -> &[f64] {
        self.points
            .get(i * self.dim..(i + 1) * self.dim)
            .unwrap_or(&[])
    }

    /// Segment `i` (way point `i` to `i + 1`), synchronised in time (design
    /// §10), from velocity `v1` to `v2` (empty: rest).
    fn segment(&self, i: usize, v1: &[f64], v2: &[f64]) -> Result<Motion, Error> {
        let options = MotionOptions {
            shape: self.shape,
            sync: Sync::Time,
            duration: None,
        };
        let target = Target::Position {
            p2: self.point(i + 1),
            v2,
        };
        plan_motion(self.point(i), v1, &[], &target, self.limits, options)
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
                largest = largest.min(self.usable_velocity(k) / fabs(m));
            }
        }
        if !largest.is_finite() {
            *v = [0.0; MAX_AXES];
            return;
        }
        for (k, vk) in v.iter_mut().enumerate().take(self.dim) {
            // The product may round a hair above the limit: clamp (by
            // max/min, which never panic, unlike `f64::clamp` on NaN).
            let cap = self.usable_velocity(k);
            *vk = (*vk * largest * s).max(-cap).min(cap);
        }
    }

    /// Axis `k`'s usable velocity limit under the shape (below `vmax` for
    /// `sine`: [`Shape::usable_max_velocity`]).
    fn usable_velocity(&self, k: usize) -> f64 {
        match self.limits {
            MotionLimits::Same(l) => self.shape.usable_max_velocity(l),
            MotionLimits::PerAxis(a) => {
                let at = |x: &[f64]| x.get(k).copied().unwrap_or(f64::NAN);
                crate::Limits::new(
                    at(a.max_velocity()),
                    at(a.max_acceleration()),
                    at(a.max_jerk()),
                )
                .map_or(0.0, |l| self.shape.usable_max_velocity(&l))
            }
        }
    }

    /// Segment `i` from velocity `v1` at way point `i` to `v2` at `i + 1`.
    fn between(
        &self,
        i: usize,
        v1: &[f64; MAX_AXES],
        v2: &[f64; MAX_AXES],
    ) -> Result<Motion, Error> {
        let d = self.dim.min(MAX_AXES);
        self.segment(i, v1.get(..d).unwrap_or(&[]), v2.get(..d).unwrap_or(&[]))
    }
}

/// The velocity chosen at way point `i` (rest at the ends).
fn velocity_at(pieces: &[ThroughPiece], i: usize) -> [f64; MAX_AXES] {
    match i.checked_sub(1) {
        Some(j) if i < pieces.len() => pieces.get(j).map_or([0.0; MAX_AXES], |p| p.end_velocity),
        _ => [0.0; MAX_AXES],
    }
}

/// Every interior way point at the same scale of its direction, for each of
/// [`THROUGH_START_SCALES`]; the fastest whole path is kept if it beats
/// the current one (rest at every way point).
fn start_scales(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    let current: f64 = pieces.iter().map(ThroughPiece::duration).sum();
    let mut best = (current, None);
    let (mut v1, mut v2) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
    for s in THROUGH_START_SCALES {
        let mut total = 0.0;
        for i in 0..pieces.len() {
            plan.velocity(pieces, i, s, &mut v1);
            plan.velocity(pieces, i + 1, s, &mut v2);
            match plan.between(i, &v1, &v2) {
                Ok(m) => total += m.duration(),
                Err(_) => {
                    total = f64::INFINITY;
                    break;
                }
            }
        }
        if total < best.0 {
            best = (total, Some(s));
        }
    }
    let Some(s) = best.1 else { return };
    // The directions depend on the stop durations only, which stay: set
    // every way point's velocity first, then re-plan every segment.
    let mut planned = true;
    for i in 0..pieces.len() {
        plan.velocity(pieces, i + 1, s, &mut v2);
        if let Some(p) = pieces.get_mut(i) {
            p.end_velocity = v2;
        }
    }
    for i in 0..pieces.len() {
        // Planned a moment ago with the same inputs: it succeeds again
        // (deterministic); should it not, every way point goes back to rest.
        match plan.between(i, &velocity_at(pieces, i), &velocity_at(pieces, i + 1)) {
            Ok(m) => {
                if let Some(p) = pieces.get_mut(i) {
                    p.motion = Some(m);
                }
            }
            Err(_) => planned = false,
        }
    }
    if !planned {
        reset(plan, pieces);
    }
}

/// Back to rest at every way point (only reached if a deterministic re-plan
/// failed, which it does not; kept so that no path is ever inconsistent).
fn reset(plan: &Planner<'_, '_>, pieces: &mut [ThroughPiece]) {
    for (i, p) in pieces.iter_mut().enumerate() {
        p.end_velocity = [0.0; MAX_AXES];
        p.motion = plan.segment(i, &[], &[]).ok();
    }
}

/// Way point `i` at velocity `v` instead, if that makes the two segments
/// it joins shorter together (so the total never grows); whether it did.
fn try_velocity(
    plan: &Planner<'_, '_>,
    pieces: &mut [ThroughPiece],
    i: usize,
    v: &[f64; MAX_AXES],
) -> bool {
    let (Some(a), Some(b)) = (pieces.get(i.wrapping_sub(1)), pieces.get(i)) else {
        return false;
    };
    if *v == a.end_velocity {
        return false;
    }
    let before = a.duration() + b.duration();
    let (Ok(ma), Ok(mb)) = (
        plan.between(i - 1, &velocity_at(pieces, i - 1), v),
        plan.between(i, v, &velocity_at(pieces, i + 1)),
    ) else {
        return false;
    };
    if !(ma.duration() + mb.duration() < before) {
        return false;
    }
    if let Some(a) = pieces.get_mut(i - 1) {
        a.motion = Some(ma);
        a.end_velocity = *v;
    }
    if let Some(b) = pieces.get_mut(i) {
        b.motion = Some(mb);
    }
    true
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
                    plan.velocity(pieces, i, step, t);
                }
            } else {
                for (t, f) in tries.iter_mut().zip([1.0 + step, 1.0 - step]) {
                    for (k, (tk, ck)) in t.iter_mut().zip(&cur).enumerate().take(plan.dim) {
                        let cap = plan.usable_velocity(k);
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
                let cap = plan.usable_velocity(k);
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

impl<'a> Through<'a> {
    /// The view of a path [`plan_through`] planned into `pieces` from
    /// `points` and `dim` (a binding that owns the storage keeps those and
    /// looks at them again). Checks the lengths only: pieces from another
    /// plan give that plan's motions.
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
        let Some(m) = i
            .checked_sub(1)
            .and_then(|j| self.pieces.get(j))
            .and_then(ThroughPiece::motion)
        else {
            return;
        };
        for (k, x) in v.iter_mut().enumerate().take(self.dim) {
            *x = m.axis_at(k, m.duration()).map_or(0.0, |s| s.v);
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
