//! Through mode, streamed (design §13): way points arrive while the arm
//! moves and every one is hit exactly, the motion between them free, as in
//! [`crate::through`] (design §12). The plan is a queue of *legs*, motions
//! of design §10 (`Sync::Time`), each ending at a way point at zero
//! acceleration; the last one ends at rest at the last way point received,
//! so the arm can always stop there.
//!
//! A push of `w` re-plans only the last leg (into the previous last way
//! point `q`), from its start if the arm has not begun it, else from the
//! arm's state at the next tick (the any-state motion of design §10): it
//! tries passing `q` at two candidate directions (§12's monotone one, and
//! the chord from the way point before `q` to `w`) at a few fixed scales
//! ([`THROUGH_STREAM_SCALES`]) and keeps the fastest that ends at rest at
//! `w` sooner than stopping at `q` would, or else stops at `q` as planned.
//! Bounded work: at most `1 + 2·2·|scales|` = 13 motion plans per push.
//!
//! Offline, [`plan_through_bounded`] applies the same rule to a whole list
//! of way points: a stream that receives every way point before its first
//! set-point gives exactly that plan. It is not [`crate::through::plan_through`],
//! whose search revisits every way point with up to thousands of motions
//! (design §12): per push that would be unbounded work.
//!
//! Storage is the caller's: one [`ThroughLeg`] per leg not yet finished
//! (an array, or a boxed slice in the bindings); nothing allocates.

use super::config::check_point;
use super::ring::Ring;
use super::Status;
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target, MAX_AXES};
use crate::path::AxisLimits;
use crate::shape::Shape;
use crate::stream::PushOutcome;
use crate::through::{Through, ThroughPiece};

/// The scales a push tries of each candidate direction at the previous way
/// point (design §13): its vector at 1, 1/2 and 1/4 of the speed at which
/// its largest axis is at its usable limit. Three scales of two directions,
/// two motions each: with the stop, at most 13 motions per push.
pub const THROUGH_STREAM_SCALES: [f64; 3] = [1.0, 0.5, 0.25];
use libm::{fabs, sqrt};

/// One leg of a through stream: a motion, the stream time it starts at and
/// the state it starts from (re-planned from there if the arm has not begun
/// it when the next way point arrives). The caller provides the storage,
/// one per way point that may be ahead of the arm; the stream fills it.
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::stream::through::{ThroughLeg, ThroughStream};
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let s = ThroughStream::new([ThroughLeg::default(); 8], &lim, 0.001, Shape::Sine, &[0.0]).unwrap();
/// assert_eq!(s.capacity(), 8);
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct ThroughLeg {
    motion: Option<Motion>,
    start: f64,
    from: Origin,
}

/// Where a motion starts: `(p, v, a)` per axis.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Origin {
    p: [f64; MAX_AXES],
    v: [f64; MAX_AXES],
    a: [f64; MAX_AXES],
}

impl Origin {
    /// At rest at `p`.
    fn rest(p: &[f64]) -> Origin {
        let mut o = Origin::default();
        for (x, y) in o.p.iter_mut().zip(p) {
            *x = *y;
        }
        o
    }

    /// A motion's state at `t` (from its start).
    fn of(m: &Motion, t: f64) -> Origin {
        let mut o = Origin::default();
        m.at(t, &mut o.p, &mut o.v, &mut o.a, &mut [0.0; MAX_AXES]);
        o
    }
}

impl ThroughLeg {
    fn end(&self) -> f64 {
        self.start + self.duration()
    }

    fn duration(&self) -> f64 {
        self.motion.as_ref().map_or(0.0, Motion::duration)
    }
}

impl crate::chain::Link for ThroughLeg {
    fn start(&self) -> f64 {
        self.start
    }

    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        // As `ThroughStream::next` plays it.
        if let Some(m) = &self.motion {
            m.at(t, p, v, a, j);
        }
    }
}

/// The limits, owned (a stream outlives the caller's per-axis slices):
/// the same for every axis, or `v`, `a`, `j` per axis.
#[derive(Clone, Copy, Debug)]
struct Owned {
    same: Option<Limits>,
    per_axis: [[f64; MAX_AXES]; 3],
}

/// What every leg is planned with: the limits, the shape, each axis's
/// usable velocity (design §3) and the axis count.
#[derive(Clone, Copy, Debug)]
struct Planner {
    dim: usize,
    limits: Owned,
    shape: Shape,
    usable: [f64; MAX_AXES],
}

impl Planner {
    fn new(limits: &MotionLimits<'_>, dim: usize, shape: Shape) -> Result<Planner, Error> {
        if dim == 0 || dim > MAX_AXES {
            return Err(Error::WrongLength {
                field: Field::Dimension,
                expected: if dim == 0 { 1 } else { MAX_AXES },
                actual: dim,
            });
        }
        let mut usable = [0.0; MAX_AXES];
        let owned = match limits {
            MotionLimits::Same(l) => {
                usable = [shape.usable_max_velocity(l); MAX_AXES];
                Owned {
                    same: Some(*l),
                    per_axis: [[0.0; MAX_AXES]; 3],
                }
            }
            MotionLimits::PerAxis(a) => {
                let given = a.max_velocity().len();
                if given != dim {
                    return Err(Error::WrongLength {
                        field: Field::Limits,
                        expected: dim,
                        actual: given,
                    });
                }
                let mut arrays = [[0.0; MAX_AXES]; 3];
                let from = [a.max_velocity(), a.max_acceleration(), a.max_jerk()];
                for (to, from) in arrays.iter_mut().zip(from) {
                    for (x, y) in to.iter_mut().zip(from) {
                        *x = *y;
                    }
                }
                for (k, u) in usable.iter_mut().enumerate().take(dim) {
                    let at = |x: &[f64; MAX_AXES]| x.get(k).copied().unwrap_or(f64::NAN);
                    let [v, a, j] = &arrays;
                    *u = Limits::new(at(v), at(a), at(j)).map(|l| shape.usable_max_velocity(&l))?;
                }
                Owned {
                    same: None,
                    per_axis: arrays,
                }
            }
        };
        Ok(Planner {
            dim,
            limits: owned,
            shape,
            usable,
        })
    }

    /// A motion from `from` to `p2` at velocity `v2` (empty: rest), under
    /// `Sync::Time` (design §10, as every segment of §12).
    fn leg(&self, from: &Origin, p2: &[f64], v2: &[f64]) -> Result<Motion, Error> {
        let d = ..self.dim;
        let options = MotionOptions {
            shape: self.shape,
            sync: Sync::Time,
            duration: None,
        };
        let target = Target::Position { p2, v2 };
        let (p1, v1, a1) = (
            from.p.get(d).unwrap_or(&[]),
            from.v.get(d).unwrap_or(&[]),
            from.a.get(d).unwrap_or(&[]),
        );
        self.with_limits(|l| plan_motion(p1, v1, a1, &target, l, options))
    }

    /// `stop()`: the synchronised quickest stop from `from` (velocity
    /// control to zero, design §9–§10).
    fn stop(&self, from: &Origin) -> Result<Motion, Error> {
        let d = ..self.dim;
        let options = MotionOptions {
            shape: self.shape,
            sync: Sync::Time,
            duration: None,
        };
        let zeros = [0.0; MAX_AXES];
        let target = Target::Velocity {
            v2: zeros.get(d).unwrap_or(&[]),
        };
        let (p1, v1, a1) = (
            from.p.get(d).unwrap_or(&[]),
            from.v.get(d).unwrap_or(&[]),
            from.a.get(d).unwrap_or(&[]),
        );
        self.with_limits(|l| plan_motion(p1, v1, a1, &target, l, options))
    }

    fn with_limits<R>(
        &self,
        f: impl FnOnce(&MotionLimits<'_>) -> Result<R, Error>,
    ) -> Result<R, Error> {
        if let Some(l) = self.limits.same {
            return f(&MotionLimits::Same(l));
        }
        let d = ..self.dim;
        let [v, a, j] = &self.limits.per_axis;
        let (v, a, j) = (
            v.get(d).unwrap_or(&[]),
            a.get(d).unwrap_or(&[]),
            j.get(d).unwrap_or(&[]),
        );
        // Validated when the stream was made: succeeds again.
        f(&MotionLimits::PerAxis(AxisLimits::new(v, a, j)?))
    }

    /// The velocity through `q` between `p` and `w` at scale `s`: for
    /// [`Family::Monotone`] (design §12 step 2) per axis the smaller in
    /// magnitude of the rest-to-rest average velocities `(q − p)/before`
    /// and `(w − q)/after`, zero where the axis turns back or stands still
    /// on one side; for [`Family::Chord`] `(w − p)/(before + after)`. The
    /// vector scaled so that at `s = 1` its largest axis, relative to its
    /// usable limit, is at that limit.
    fn direction(
        &self,
        family: Family,
        [p, q, w]: [&[f64]; 3],
        [before, after]: [f64; 2],
        s: f64,
    ) -> [f64; MAX_AXES] {
        let mut v = [0.0; MAX_AXES];
        if !(before > 0.0 && after > 0.0) {
            return v;
        }
        let mut scale = f64::INFINITY;
        let axes = v.iter_mut().zip(p.iter().zip(q).zip(w)).zip(&self.usable);
        for ((vk, ((pk, qk), wk)), cap) in axes {
            let (d0, d1) = (qk - pk, wk - qk);
            *vk = match family {
                Family::Monotone if d0 * d1 > 0.0 => {
                    let (m0, m1) = (d0 / before, d1 / after);
                    if fabs(m0) < fabs(m1) {
                        m0
                    } else {
                        m1
                    }
                }
                Family::Monotone => 0.0,
                Family::Chord => (d0 + d1) / (before + after),
            };
            if *vk != 0.0 {
                scale = scale.min(cap / fabs(*vk));
            }
        }
        if !scale.is_finite() {
            return [0.0; MAX_AXES];
        }
        for (vk, cap) in v.iter_mut().zip(&self.usable) {
            // The product may round a hair above the limit: clamp (by
            // max/min, which never panic, unlike `f64::clamp` on NaN).
            *vk = (*vk * scale * s).max(-cap).min(*cap);
        }
        v
    }

    /// The bounded choice of a push (design §13). The last leg starts at
    /// `t0` from `from` and, as planned, ends at rest at `q` at `stop_end`;
    /// `p` is the way point before `q` (`None`: none, nothing to pass) and
    /// `before` the rest-to-rest duration from `p` to `q`. Stopping at `q`
    /// is the baseline; passing `q` at each [`Family`]'s direction at each
    /// of [`THROUGH_STREAM_SCALES`] (two motions each) is kept if it reaches
    /// `w` sooner.
    fn choose(&self, last: Last<'_>, w: &[f64]) -> Result<Choice, Error> {
        let stop = self.leg(&Origin::rest(last.q), w, &[])?;
        let mut best = Choice {
            pass: None,
            via: Origin::rest(last.q),
            next: stop,
            rest_to_rest: stop.duration(),
        };
        let Some(p) = last.p else {
            return Ok(best);
        };
        let mut end = last.stop_end + stop.duration();
        let d = ..self.dim;
        let families = [Family::Monotone, Family::Chord];
        for (family, s) in families
            .into_iter()
            .flat_map(|f| THROUGH_STREAM_SCALES.map(|s| (f, s)))
        {
            let v = self.direction(family, [p, last.q, w], [last.before, stop.duration()], s);
            if v.iter().all(|x| *x == 0.0) {
                continue;
            }
            let mut at_q = Origin::rest(last.q);
            at_q.v = v;
            let v = v.get(d).unwrap_or(&[]);
            let (Ok(into), Ok(out)) = (self.leg(last.from, last.q, v), self.leg(&at_q, w, &[]))
            else {
                continue;
            };
            let t = last.t0 + into.duration() + out.duration();
            if t < end {
                end = t;
                best.pass = Some(into);
                best.via = at_q;
                best.next = out;
            }
        }
        Ok(best)
    }
}

/// The two families of candidate velocities through a way point (design
/// §13).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Family {
    /// Design §12's: per axis the smaller adjacent average velocity, zero
    /// where the axis turns back.
    Monotone,
    /// The chord from the way point before to the one after over both
    /// rest-to-rest durations (Catmull–Rom's tangent): an axis that turns
    /// back passes its way point moving and comes back, as the optimum does.
    Chord,
}

/// The last leg, as [`Planner::choose`] sees it.
#[derive(Clone, Copy)]
struct Last<'a> {
    from: &'a Origin,
    t0: f64,
    stop_end: f64,
    p: Option<&'a [f64]>,
    q: &'a [f64],
    before: f64,
}

/// What a push chose: the last leg re-planned to pass its way point
/// (`None`: it stops there, as planned), the state it passes it in (`via`,
/// where the new leg starts) and the new leg to the new way point, at
/// rest; `rest_to_rest` the new segment's stop-everywhere duration (the
/// next push's `before`).
#[derive(Clone, Copy, Debug)]
struct Choice {
    pass: Option<Motion>,
    via: Origin,
    next: Motion,
    rest_to_rest: f64,
}

/// What [`ThroughStream::next`] returns besides the state it writes.
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::stream::through::{ThroughLeg, ThroughStream};
/// use jerkplan::stream::Status;
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let mut s = ThroughStream::new([ThroughLeg::default(); 2], &lim, 0.01, Shape::Sine, &[0.0]).unwrap();
/// let (mut p, mut v, mut a, mut j) = ([0.0], [0.0], [0.0], [0.0]);
/// let sp = s.next(&mut p, &mut v, &mut a, &mut j);
/// assert_eq!((sp.t, sp.status, p), (0.0, Status::Done, [0.0]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThroughSetPoint {
    /// Time of this set-point, `k·period`.
    pub t: f64,
    /// The stream's status at `t`.
    pub status: Status,
}

/// A through-mode streaming planner (design §13) over caller storage `B`:
/// one [`ThroughLeg`] per leg not yet finished (its length is the
/// capacity: way points ahead of the arm, the one it is heading to
/// included).
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::stream::through::{ThroughLeg, ThroughStream};
/// use jerkplan::stream::Status;
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let legs = [ThroughLeg::default(); 4];
/// let mut s = ThroughStream::new(legs, &lim, 0.001, Shape::ConstantJerk, &[0.0, 0.0]).unwrap();
/// s.push(&[1.0, 0.5]).unwrap();
/// s.push(&[2.0, 0.0]).unwrap(); // passes [1, 0.5] moving
/// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
/// while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {}
/// assert_eq!((p, v), ([2.0, 0.0], [0.0, 0.0]));
/// ```
#[derive(Clone, Debug)]
pub struct ThroughStream<B> {
    legs: B,
    /// The ring of legs, in time order.
    ring: Ring,
    plan: Planner,
    period: f64,
    tick: u64,
    /// The way point before `last` (`None`: the arm starts from rest at
    /// `last`'s predecessor, or stopped, so there is none to pass).
    prev: Option<[f64; MAX_AXES]>,
    /// Where the known motion ends at rest: the last way point received
    /// (or where a stop ends).
    last: [f64; MAX_AXES],
    /// Rest-to-rest duration from `prev` to `last` (design §12 step 2).
    before: f64,
    stopping: bool,
    /// The largest `|coordinate|` per axis of the way points so far, the
    /// start included: the time-resolution rule's magnitudes (design §1).
    scale: [f64; MAX_AXES],
}

impl<B: AsRef<[ThroughLeg]> + AsMut<[ThroughLeg]>> ThroughStream<B> {
    /// A stream at rest at `start` (`dim` = its length, 1 to [`MAX_AXES`]),
    /// one set-point every `period` seconds, legs under `limits` and
    /// `shape`. `legs` is the storage (at least one).
    ///
    /// Errors: a bad dimension or `start` ([`Error::WrongLength`],
    /// [`Error::NotFiniteAt`] on [`Field::Start`]), a bad `period`, per-axis
    /// limits of another length, empty storage ([`Field::Capacity`]).
    pub fn new(
        legs: B,
        limits: &MotionLimits<'_>,
        period: f64,
        shape: Shape,
        start: &[f64],
    ) -> Result<Self, Error> {
        let plan = Planner::new(limits, start.len(), shape)?;
        check_point(start, start.len(), Field::Start, Field::Start)?;
        crate::sampling::SampleTimes::new(0.0, period)?;
        if legs.as_ref().is_empty() {
            return Err(Error::WrongLength {
                field: Field::Capacity,
                expected: 1,
                actual: 0,
            });
        }
        let mut last = [0.0; MAX_AXES];
        for (x, y) in last.iter_mut().zip(start) {
            *x = *y;
        }
        Ok(ThroughStream {
            legs,
            ring: Ring::default(),
            plan,
            period,
            tick: 0,
            prev: None,
            last,
            before: 0.0,
            stopping: false,
            scale: last.map(fabs),
        })
    }

    /// Time of the next set-point, `k·period`.
    pub fn time(&self) -> f64 {
        self.tick as f64 * self.period
    }

    /// Moves the clock to `tick` (tests only: a stream that has run that
    /// long, design §1 "The streams' clock").
    #[cfg(test)]
    pub(crate) fn set_tick_for_tests(&mut self, tick: u64) {
        self.tick = tick;
    }

    /// The sampling period.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Number of axes.
    pub fn dim(&self) -> usize {
        self.plan.dim
    }

    /// Legs the storage holds: way points that may be ahead of the arm.
    pub fn capacity(&self) -> usize {
        self.legs.as_ref().len()
    }

    /// Way points ahead of the arm (each leg not finished ends at one; a
    /// stop's leg counts none).
    pub fn queued(&self) -> usize {
        let now = self.time();
        let ahead = (0..self.ring.len()).filter(|&i| self.leg(i).is_some_and(|l| l.end() > now));
        let n = ahead.count();
        if self.stopping {
            n.saturating_sub(1)
        } else {
            n
        }
    }

    /// Time left until the known motion ends (0 at rest).
    pub fn time_to_end(&self) -> f64 {
        self.last_leg()
            .map_or(0.0, |l| (l.end() - self.time()).max(0.0))
    }

    /// What the stream is doing at [`ThroughStream::time`].
    pub fn status(&self) -> Status {
        self.status_at(self.time())
    }

    fn status_at(&self, t: f64) -> Status {
        match self.last_leg() {
            Some(l) if t < l.end() => {
                if self.stopping {
                    Status::Stopping
                } else {
                    Status::Moving
                }
            }
            _ => Status::Done,
        }
    }

    /// Leg `i` of the ring (0: the earliest).
    fn leg(&self, i: usize) -> Option<&ThroughLeg> {
        self.ring.get(self.legs.as_ref(), i)
    }

    fn leg_mut(&mut self, i: usize) -> Option<&mut ThroughLeg> {
        self.ring.get_mut(self.legs.as_mut(), i)
    }

    fn last_leg(&self) -> Option<&ThroughLeg> {
        self.ring.last(self.legs.as_ref())
    }

    /// Drops the legs over by `t`, keeping the one that holds it: at a
    /// way point's time, the leg that starts there.
    fn retire(&mut self, t: f64) {
        while self.leg(0).is_some_and(|l| l.end() <= t) {
            self.ring.pop_front(self.capacity());
        }
        if self.ring.len() == 0 {
            self.stopping = false;
        }
    }

    /// Appends a leg (the caller checked there is room).
    fn append(&mut self, leg: ThroughLeg) {
        self.ring.push(self.legs.as_mut(), leg);
    }

    /// Adds a way point: the motion now ends at rest there, through the
    /// previous last way point at the velocity the bounded rule chose
    /// (design §13): [`PushOutcome::Blended`] when it passes it moving,
    /// [`PushOutcome::Stops`] when stopping there is as fast,
    /// [`PushOutcome::FromRest`] when the arm was at rest. At most 13
    /// motion plans.
    ///
    /// Errors: a point of the wrong length or not finite (on
    /// [`Field::Point`]), a full storage ([`Error::WindowFull`]: push
    /// again once the arm has passed a way point), while stopping
    /// ([`Error::Stopping`]), or a rest-to-rest motion the planner refuses
    /// (its error), or a push once the stream's clock has run past its
    /// horizon of 2^42 periods or more ([`Error::ClockHorizon`]), or a leg
    /// f64 cannot tell from its start time that loses more than the
    /// resolution of the coordinates ([`Error::OutOfRange`], design §1). On
    /// an error nothing changes.
    pub fn push(&mut self, point: &[f64]) -> Result<PushOutcome, Error> {
        let dim = self.plan.dim;
        check_point(point, dim, Field::Point, Field::Point)?;
        let now = self.time();
        // Legs over by the next tick are gone (a stop that has ended
        // between the last set-point and this one no longer refuses).
        self.retire(now);
        if self.stopping {
            return Err(Error::Stopping);
        }
        if self.ring.len() >= self.capacity() {
            return Err(Error::WindowFull {
                capacity: self.capacity(),
            });
        }
        // The clock rule (design §1): what this push decides is played from
        // the next tick on, so only that tick must be inside the clock's
        // horizon; a far target is taken however far its motion ends.
        crate::resolution::check_clock(now, self.period)?;
        let d = ..dim;
        let last = self.last;
        let q = last.get(d).unwrap_or(&[]);
        let mut scale = self.scale;
        crate::resolution::grow_scale(&mut scale, point);
        let Some(tail) = self.last_leg().copied() else {
            // At rest at `last`: one leg from there, starting now.
            let from = Origin::rest(q);
            let m = self.plan.leg(&from, point, &[])?;
            let leg = ThroughLeg {
                motion: Some(m),
                start: now,
                from,
            };
            self.resolved(&scale, self.ring.len(), &[leg])?;
            self.append(leg);
            self.scale = scale;
            self.advance(point, m.duration());
            return Ok(PushOutcome::FromRest);
        };
        // Re-plan the last leg from its start if the arm has not begun it,
        // else from its state at the next tick.
        let (from, t0) = match &tail.motion {
            Some(m) if tail.start < now => (Origin::of(m, now - tail.start), now),
            _ => (tail.from, tail.start),
        };
        let prev = self.prev;
        let choice = self.plan.choose(
            Last {
                from: &from,
                t0,
                stop_end: tail.end(),
                p: prev.as_ref().and_then(|p| p.get(d)),
                q,
                before: self.before,
            },
            point,
        )?;
        let pass = choice.pass.map(|into| ThroughLeg {
            motion: Some(into),
            start: t0,
            from,
        });
        let next = ThroughLeg {
            motion: Some(choice.next),
            start: pass.map_or(tail.end(), |l| l.end()),
            from: choice.via,
        };
        // The time-resolution rule (design §1, §13) on the legs this push
        // writes, before anything changes: a leg f64 cannot tell from its
        // start time that loses more than the resolution is refused.
        let len = self.ring.len();
        match pass {
            Some(l) => self.resolved(&scale, len - 1, &[l, next])?,
            None => self.resolved(&scale, len, &[next])?,
        }
        let outcome = match pass {
            Some(l) => {
                if let Some(slot) = self.leg_mut(len - 1) {
                    *slot = l;
                }
                PushOutcome::Blended
            }
            None => PushOutcome::Stops,
        };
        self.append(next);
        self.scale = scale;
        self.advance(point, choice.rest_to_rest);
        Ok(outcome)
    }

    /// The time-resolution rule (design §1) on `new`, the legs a push
    /// writes after the first `kept` legs of the ring, under the
    /// magnitudes `scale`: `Err(OutOfRange)` where a leg f64 cannot tell
    /// from its start time loses more than the resolution. Where the motion
    /// ends is not the clock's concern (the push's clock rule is on its
    /// first tick: [`crate::resolution::check_clock`]).
    fn resolved(&self, scale: &[f64], kept: usize, new: &[ThroughLeg]) -> Result<(), Error> {
        let legs = self.legs.as_ref();
        let ring = &self.ring;
        crate::resolution::check_push(
            self.plan.dim,
            scale,
            |i| ring.get(legs, i),
            kept,
            new,
            ThroughLeg::duration,
        )?;
        Ok(())
    }

    /// `point` is now the last way point, `before` the rest-to-rest
    /// duration into it.
    fn advance(&mut self, point: &[f64], before: f64) {
        self.prev = Some(self.last);
        self.last = [0.0; MAX_AXES];
        for (x, y) in self.last.iter_mut().zip(point) {
            *x = *y;
        }
        self.before = before;
    }

    /// Stops as fast as the limits allow from the state at the next tick:
    /// [`crate::motion::plan_motion`]'s synchronised stop (velocity control
    /// to zero, every axis at rest at the same instant), wherever that
    /// leaves the arm; the way points not reached are dropped. At rest it
    /// does nothing.
    pub fn stop(&mut self) -> Result<(), Error> {
        let now = self.time();
        self.retire(now);
        let Some(l) = self.leg(0).copied() else {
            return Ok(());
        };
        let from = match &l.motion {
            Some(m) => Origin::of(m, now - l.start),
            None => l.from,
        };
        let stop = self.plan.stop(&from)?;
        let end = Origin::of(&stop, stop.duration());
        self.ring.truncate(0);
        self.append(ThroughLeg {
            motion: Some(stop),
            start: now,
            from,
        });
        self.last = end.p;
        self.prev = None;
        self.before = 0.0;
        self.stopping = true;
        Ok(())
    }

    /// The set-point for the next tick, written into the first `dim`
    /// elements of each slice; returns its time and status. After the last
    /// leg: at rest exactly at the last way point (or where a stop ended).
    pub fn next(
        &mut self,
        p: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        j: &mut [f64],
    ) -> ThroughSetPoint {
        let t = self.time();
        self.tick = self.tick.saturating_add(1);
        self.retire(t);
        match self.leg(0) {
            Some(l) => {
                if let Some(m) = &l.motion {
                    m.at(t - l.start, p, v, a, j);
                }
            }
            None => {
                let dim = self.plan.dim;
                for (x, y) in p.iter_mut().zip(&self.last).take(dim) {
                    *x = *y;
                }
                for s in [v, a, j] {
                    s.iter_mut().take(dim).for_each(|x| *x = 0.0);
                }
            }
        }
        ThroughSetPoint {
            t,
            status: self.status_at(t),
        }
    }
}

/// The per-axis limits whose box lies in the ball of the norm limits
/// `limits` in `dim` axes (design §13): each of `vmax`, `amax` and `jmax`
/// divided by `√dim`, so that `|x_k| ≤ L/√dim` on every axis gives
/// `|x| ≤ L`. A [`ThroughStream`] (and [`plan_through_bounded`], its
/// offline plan) under `MotionLimits::Same` of these limits keeps the norm
/// limits; the bindings give a stream made with norm limits this meaning.
/// The full search of [`crate::through::plan_through_norm`] shares the
/// norms out per segment instead, which a push's bounded work cannot.
///
/// Errors: a `dim` of 0 or above [`MAX_AXES`] ([`Error::WrongLength`] on
/// the dimension), or scaled limits that [`Limits::new`] refuses.
///
/// ```
/// use jerkplan::stream::through::inscribed_limits;
/// use jerkplan::Limits;
/// let lim = inscribed_limits(&Limits::new(2.0, 4.0, 8.0).unwrap(), 4).unwrap();
/// assert_eq!(lim, Limits::new(1.0, 2.0, 4.0).unwrap());
/// ```
pub fn inscribed_limits(limits: &Limits, dim: usize) -> Result<Limits, Error> {
    if dim == 0 || dim > MAX_AXES {
        return Err(Error::WrongLength {
            field: Field::Dimension,
            expected: if dim == 0 { 1 } else { MAX_AXES },
            actual: dim,
        });
    }
    // dim ≤ MAX_AXES: exact in a double.
    let root = sqrt(dim as f64);
    Limits::new(
        limits.max_velocity() / root,
        limits.max_acceleration() / root,
        limits.max_jerk() / root,
    )
}

/// The offline plan of the stream's bounded rule (design §13): exactly
/// what a [`ThroughStream`] that receives every way point before its first
/// set-point executes. Arguments, storage and errors as
/// [`crate::through::plan_through`]; at most `1 + 13·(n − 2)` motions for
/// `n` way points. Never slower than stopping at every way point; as fast
/// as `plan_through` or slower (design §13 gives by how much).
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::stream::through::plan_through_bounded;
/// use jerkplan::through::{plan_through, ThroughPiece};
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let pts = [0.0, 0.0, 1.0, 0.5, 2.0, 0.0];
/// let (mut a, mut b) = ([ThroughPiece::default(); 2], [ThroughPiece::default(); 2]);
/// let bounded = plan_through_bounded(&pts, 2, &lim, Shape::ConstantJerk, &mut a).unwrap();
/// let full = plan_through(&pts, 2, &lim, Shape::ConstantJerk, &mut b).unwrap();
/// assert!(full.duration() <= bounded.duration() && bounded.duration() < bounded.stop_duration());
/// ```
pub fn plan_through_bounded<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &MotionLimits<'_>,
    shape: Shape,
    storage: &'a mut [ThroughPiece],
) -> Result<Through<'a>, Error> {
    let plan = Planner::new(limits, dim, shape)?;
    let n = crate::path::check_points(points, dim)?;
    if storage.len() < n - 1 {
        return Err(Error::WrongLength {
            field: Field::Storage,
            expected: n - 1,
            actual: storage.len(),
        });
    }
    let point = |i: usize| points.get(i * dim..(i + 1) * dim).unwrap_or(&[]);
    // Leg 0 from rest, then each way point's push: the stream's steps with
    // the arm not yet moving (every leg re-planned from its start).
    let mut from = Origin::rest(point(0));
    let mut leg = plan.leg(&from, point(1), &[])?;
    let (mut start, mut before) = (0.0, leg.duration());
    for i in 1..n - 1 {
        let choice = plan.choose(
            Last {
                from: &from,
                t0: start,
                stop_end: start + leg.duration(),
                p: Some(point(i - 1)),
                q: point(i),
                before,
            },
            point(i + 1),
        )?;
        if let Some(m) = choice.pass {
            leg = m;
        }
        if let Some(slot) = storage.get_mut(i - 1) {
            *slot = ThroughPiece::new(leg, start, before);
        }
        start += leg.duration();
        from = choice.via;
        leg = choice.next;
        before = choice.rest_to_rest;
    }
    if let Some(slot) = storage.get_mut(n - 2) {
        *slot = ThroughPiece::new(leg, start, before);
    }
    let storage: &'a [ThroughPiece] = storage;
    Through::from_planned(points, dim, storage)
}
