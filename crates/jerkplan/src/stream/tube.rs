//! Tolerance mode, streamed (design §15): way points arrive while the arm
//! moves, set-points leave at a fixed period, the motion never leaves the
//! tube of radius `tolerance` around the polyline of the way points
//! received, and it always ends at rest at the last one. The plan is a
//! queue of the pieces of design §14 ([`TubePiece`]): a line along every
//! segment, a corner at every interior way point.
//!
//! A push of `w` re-plans a bounded window: the line into the previous last
//! way point `q` (from its planned start if the arm has not begun it, else
//! from the arm's state at the next tick), the corner at `q` and the line
//! from there to `w`, at rest. The corner is one of design §14's
//! candidates at `q` (stopping, and the [`TUBE_CANDIDATES`]` − 1` corners of
//! its start grid, each inside the tube), the one that reaches `w` soonest;
//! stopping at `q`, the motion already planned, is the baseline. Bounded
//! work: at most [`TUBE_STREAM_MOTIONS`] motion plans and
//! [`TUBE_STREAM_MEASURES`] deviation measures per push.
//!
//! Offline, [`plan_tube_bounded`] applies the same rule to a whole list of
//! way points: a stream that receives every way point before its first
//! set-point plays exactly that plan. It is not [`crate::tube::plan_tube`],
//! whose search revisits every corner (unbounded per push).
//!
//! Storage is the caller's: two [`TubePiece`]s per way point that may be
//! ahead of the arm (its corner and the line into it); nothing allocates.

use super::config::check_point;
use super::Status;
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::motion::{plan_motion, Motion, MotionLimits, Target, MAX_AXES};
use crate::path::{AxisLimits, PathLimits};
use crate::shape::Shape;
use crate::stream::PushOutcome;
use crate::tube::{
    candidates, options, Corner, Planner, Tube, TubePiece, TubePieceKind, TUBE_CANDIDATES,
    TUBE_LINE_SAMPLES, TUBE_START_ANGLES, TUBE_START_REACHES, TUBE_START_SPEEDS,
};

/// The most motion plans one push makes (design §15): design §14's start
/// grid at the new corner (every speed, angle and reach: 432), then per
/// moving candidate its corner and its two lines, and the baseline's line.
pub const TUBE_STREAM_MOTIONS: usize =
    TUBE_START_SPEEDS.len() * TUBE_START_ANGLES.len() * TUBE_START_REACHES
        + 3 * (TUBE_CANDIDATES - 1)
        + 1;

/// The most corner deviation measures (design §14: at most
/// [`crate::tube::TUBE_MAX_SAMPLES`] samples and a golden section each) one
/// push makes: the start grid's, and the chosen corner's once more.
pub const TUBE_STREAM_MEASURES: usize =
    TUBE_START_SPEEDS.len() * TUBE_START_ANGLES.len() * TUBE_START_REACHES + 1;

/// The limits, owned (a stream outlives the caller's per-axis slices).
#[derive(Clone, Copy, Debug)]
struct Owned {
    norm: Option<Limits>,
    per_axis: [[f64; MAX_AXES]; 3],
}

impl Owned {
    fn new(limits: &PathLimits<'_>, dim: usize) -> Result<Owned, Error> {
        match limits {
            PathLimits::Norm(l) => Ok(Owned {
                norm: Some(*l),
                per_axis: [[0.0; MAX_AXES]; 3],
            }),
            PathLimits::PerAxis(a) => {
                if a.len() != dim {
                    return Err(Error::WrongLength {
                        field: Field::Limits,
                        expected: dim,
                        actual: a.len(),
                    });
                }
                let mut arrays = [[0.0; MAX_AXES]; 3];
                let from = [a.max_velocity(), a.max_acceleration(), a.max_jerk()];
                for (to, from) in arrays.iter_mut().zip(from) {
                    for (x, y) in to.iter_mut().zip(from) {
                        *x = *y;
                    }
                }
                Ok(Owned {
                    norm: None,
                    per_axis: arrays,
                })
            }
        }
    }

    fn with<R>(
        &self,
        dim: usize,
        f: impl FnOnce(&PathLimits<'_>) -> Result<R, Error>,
    ) -> Result<R, Error> {
        if let Some(l) = self.norm {
            return f(&PathLimits::Norm(l));
        }
        let d = ..dim;
        let [v, a, j] = &self.per_axis;
        let (v, a, j) = (
            v.get(d).unwrap_or(&[]),
            a.get(d).unwrap_or(&[]),
            j.get(d).unwrap_or(&[]),
        );
        // Validated when the stream was made: succeeds again.
        f(&PathLimits::PerAxis(AxisLimits::new(v, a, j)?))
    }
}

/// What every window is planned with.
#[derive(Clone, Copy, Debug)]
struct Rule {
    dim: usize,
    limits: Owned,
    shape: Shape,
    tolerance: f64,
}

/// Where the line into `q` starts: its planned start (the arm has not
/// begun it: the exit of the corner at the way point before), or the arm's
/// state along it at the next tick.
#[derive(Clone, Copy, Debug)]
enum Start {
    Planned,
    State { t: f64, s: f64, v: f64, a: f64 },
}

/// The window of a push, as [`Rule::choose`] sees it.
#[derive(Clone, Copy, Debug)]
struct Window<'a> {
    /// `[p, q, w]`, `dim` numbers each.
    points: &'a [f64],
    /// The corner at `p` (stopped at the path's first way point).
    at_p: Corner,
    /// The line into `q` as planned, ending at rest at `q`.
    line: &'a TubePiece,
    from: Start,
}

/// What a push chose: the line into `q` re-planned (`None`: kept, the arm
/// stops at `q`), the corner at `q` and the line to `w`, at rest.
#[derive(Clone, Copy, Debug)]
struct Choice {
    line: Option<TubePiece>,
    corner: TubePiece,
    out: TubePiece,
}

impl Rule {
    fn new(
        limits: &PathLimits<'_>,
        dim: usize,
        shape: Shape,
        tolerance: f64,
    ) -> Result<Rule, Error> {
        if dim == 0 || dim > MAX_AXES {
            return Err(Error::WrongLength {
                field: Field::Dimension,
                expected: if dim == 0 { 1 } else { MAX_AXES },
                actual: dim,
            });
        }
        if !tolerance.is_finite() {
            return Err(Error::NotFinite {
                field: Field::Tolerance,
                value: tolerance,
            });
        }
        if !(tolerance > 0.0) {
            return Err(Error::NotPositive {
                field: Field::Tolerance,
                value: tolerance,
            });
        }
        Ok(Rule {
            dim,
            limits: Owned::new(limits, dim)?,
            shape,
            tolerance,
        })
    }

    /// Runs `f` with design §14's planner over `points` (`dim` each).
    fn planner<R>(
        &self,
        points: &[f64],
        f: impl FnOnce(&Planner<'_, '_>) -> Result<R, Error>,
    ) -> Result<R, Error> {
        self.limits.with(self.dim, |limits| {
            f(&Planner {
                points,
                dim: self.dim,
                limits,
                shape: self.shape,
                tolerance: self.tolerance,
                n: points.len() / self.dim.max(1),
            })
        })
    }

    /// The line from rest at `q` to rest at `w` (`points` = `[q, w]`).
    fn rest_to_rest(&self, points: &[f64]) -> Result<TubePiece, Error> {
        self.planner(points, |plan| {
            let mut line = plan.line(0, Corner::STOP, Corner::STOP)?;
            line.stop_duration = line.duration();
            Ok(line)
        })
    }

    /// The bounded choice of a push (design §15): stopping at `q` (the
    /// line into it kept) is the baseline; each moving candidate of design
    /// §14's start grid at `q` is kept if, with the line into it and the
    /// line on to rest at `w`, it reaches `w` sooner.
    fn choose(&self, win: Window<'_>) -> Result<Choice, Error> {
        self.planner(win.points, |plan| {
            let mut out = plan.line(1, Corner::STOP, Corner::STOP)?;
            let rest_to_rest = out.duration();
            out.stop_duration = rest_to_rest;
            let stop = Choice {
                line: None,
                corner: plan.stop_corner(1),
                out,
            };
            let mut best = stop;
            let t0 = match win.from {
                Start::Planned => win.line.start,
                Start::State { t, .. } => t,
            };
            let mut end = win.line.start + win.line.duration() + rest_to_rest;
            for c in candidates(plan, 1).into_iter().flatten() {
                if c.is_stop() {
                    continue;
                }
                let Ok(corner) = plan.corner(1, c) else {
                    continue;
                };
                let line = match win.from {
                    Start::Planned => plan.line(0, win.at_p, c),
                    Start::State { s, v, a, .. } => self.line_from(plan, [s, v, a], c),
                };
                let (Ok(mut line), Ok(mut out)) = (line, plan.line(1, c, Corner::STOP)) else {
                    continue;
                };
                let t = t0 + line.duration() + corner.duration() + out.duration();
                if t < end {
                    end = t;
                    line.stop_duration = win.line.stop_duration;
                    out.stop_duration = rest_to_rest;
                    best = Choice {
                        line: Some(line),
                        corner,
                        out,
                    };
                }
            }
            plan.measure(1, &mut best.corner);
            if !(best.corner.deviation_bound <= self.tolerance) {
                // The start grid measured this corner inside the tube, and
                // the measure is deterministic: not reached. Stop at `q`.
                best = stop;
            }
            Ok(best)
        })
    }

    /// Line 0 of `plan` from the 1-D state `(s, v, a)` along it to the
    /// entry of corner `to` (at zero acceleration, as every candidate of
    /// design §14's start grid): a motion of design §4 from any state,
    /// checked to stay on the segment as [`Planner::line`] checks.
    fn line_from(
        &self,
        plan: &Planner<'_, '_>,
        [s, v, a]: [f64; 3],
        to: Corner,
    ) -> Result<TubePiece, Error> {
        let (u, len) = plan.segment(0);
        if to.accel != 0.0 {
            return Err(Error::OutOfRange);
        }
        let along = plan.along(&u)?;
        let target = Target::Position {
            p2: &[len - to.reach],
            v2: &[to.s_in],
        };
        let m = plan_motion(
            &[s],
            &[v],
            &[a],
            &target,
            &MotionLimits::Same(along),
            options(self.shape),
        )?;
        let out = overshoot(&m, len);
        if !(out <= self.tolerance) {
            return Err(Error::OutOfRange);
        }
        let mut piece = TubePiece {
            kind: TubePieceKind::Line,
            origin: plan.point(0),
            local: 1,
            dim: self.dim,
            motion: Some(m),
            deviation: out,
            deviation_bound: out,
            ..TubePiece::default()
        };
        piece.frame[0] = u;
        Ok(piece)
    }

    /// The quickest stop along line `piece` from its 1-D state at `t`
    /// (from its start): velocity control to zero under the limits along
    /// it (design §9), if it stays within the tube past the segment's ends.
    fn stop_on(&self, piece: &TubePiece, t: f64, len: f64) -> Option<TubePiece> {
        let [s, v, a] = line_state(piece, t)?;
        let u = piece.frame[0];
        let along = match self.limits.norm {
            Some(l) => l,
            None => self
                .limits
                .with(self.dim, |l| {
                    Planner {
                        points: &[],
                        dim: self.dim,
                        limits: l,
                        shape: self.shape,
                        tolerance: self.tolerance,
                        n: 0,
                    }
                    .along(&u)
                })
                .ok()?,
        };
        let m = plan_motion(
            &[s],
            &[v],
            &[a],
            &Target::Velocity { v2: &[0.0] },
            &MotionLimits::Same(along),
            options(self.shape),
        )
        .ok()?;
        let out = overshoot(&m, len);
        if !(out <= self.tolerance) {
            return None;
        }
        Some(TubePiece {
            motion: Some(m),
            reversed: false,
            deviation: out,
            deviation_bound: out,
            ..*piece
        })
    }
}

/// How far a 1-D line motion moves past `[0, len]`, sampled as design §14
/// checks its lines ([`TUBE_LINE_SAMPLES`]; 0 if it stays inside).
fn overshoot(m: &Motion, len: f64) -> f64 {
    let t = m.duration();
    let mut out = 0.0f64;
    for k in 0..=TUBE_LINE_SAMPLES {
        let x = m
            .axis_at(0, t * k as f64 / TUBE_LINE_SAMPLES as f64)
            .map_or(f64::NAN, |s| s.p);
        out = out.max(-x).max(x - len);
        if out.is_nan() {
            return f64::INFINITY;
        }
    }
    out
}

/// A line piece's 1-D state `(s, v, a)` at `t` from its start (a line
/// planned backwards in time read forwards, design §14).
fn line_state(piece: &TubePiece, t: f64) -> Option<[f64; 3]> {
    let m = piece.motion.as_ref()?;
    if piece.reversed {
        let s = m.axis_at(0, m.duration() - t)?;
        Some([s.p, -s.v, s.a])
    } else {
        let s = m.axis_at(0, t)?;
        Some([s.p, s.v, s.a])
    }
}

/// What [`TubeStream::next`] returns besides the state it writes.
///
/// ```
/// use jerkplan::path::PathLimits;
/// use jerkplan::stream::tube::TubeStream;
/// use jerkplan::stream::Status;
/// use jerkplan::tube::TubePiece;
/// use jerkplan::{Limits, Shape};
/// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let pieces = [TubePiece::default(); 2];
/// let mut s = TubeStream::new(pieces, &lim, 0.01, Shape::Sine, 0.05, &[0.0]).unwrap();
/// let (mut p, mut v, mut a, mut j) = ([0.0], [0.0], [0.0], [0.0]);
/// let sp = s.next(&mut p, &mut v, &mut a, &mut j);
/// assert_eq!((sp.t, sp.status, p), (0.0, Status::Done, [0.0]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TubeSetPoint {
    /// Time of this set-point, `k·period`.
    pub t: f64,
    /// The stream's status at `t`.
    pub status: Status,
}

/// A tolerance-mode streaming planner (design §15) over caller storage
/// `B`: [`TubePiece`]s, two per way point that may be ahead of the arm
/// (its length is the capacity in pieces).
///
/// ```
/// use jerkplan::path::PathLimits;
/// use jerkplan::stream::tube::TubeStream;
/// use jerkplan::stream::{PushOutcome, Status};
/// use jerkplan::tube::TubePiece;
/// use jerkplan::{Limits, Shape};
/// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let pieces = [TubePiece::default(); 8];
/// let mut s = TubeStream::new(pieces, &lim, 0.001, Shape::ConstantJerk, 0.05, &[0.0, 0.0]).unwrap();
/// s.push(&[1.0, 0.0]).unwrap();
/// assert_eq!(s.push(&[1.0, 1.0]).unwrap(), PushOutcome::Blended); // corner inside 0.05
/// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
/// while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {}
/// assert_eq!((p, v), ([1.0, 1.0], [0.0, 0.0]));
/// ```
#[derive(Clone, Debug)]
pub struct TubeStream<B> {
    pieces: B,
    /// The ring of pieces: `len` of them from `head`, in time order.
    head: usize,
    len: usize,
    rule: Rule,
    period: f64,
    tick: u64,
    /// The way point before `last` (`None`: at rest, or stopped).
    prev: Option<[f64; MAX_AXES]>,
    /// The corner chosen at `prev` (stopped at the first way point).
    at_prev: Corner,
    /// Where the known motion ends at rest: the last way point received
    /// (or where a stop ends).
    last: [f64; MAX_AXES],
    stopping: bool,
}

impl<B: AsRef<[TubePiece]> + AsMut<[TubePiece]>> TubeStream<B> {
    /// A stream at rest at `start` (`dim` = its length, 1 to [`MAX_AXES`]),
    /// one set-point every `period` seconds, under `limits` (norm or per
    /// axis) and `shape`, inside the tube of radius `tolerance`. `pieces`
    /// is the storage (at least two: one way point ahead).
    ///
    /// Errors: a bad dimension or `start` ([`Error::WrongLength`],
    /// [`Error::NotFiniteAt`] on [`Field::Start`]), a bad `period`, a
    /// `tolerance` not finite or not positive ([`Field::Tolerance`]),
    /// per-axis limits of another length, storage of fewer than two pieces
    /// ([`Field::Capacity`]).
    pub fn new(
        pieces: B,
        limits: &PathLimits<'_>,
        period: f64,
        shape: Shape,
        tolerance: f64,
        start: &[f64],
    ) -> Result<Self, Error> {
        let rule = Rule::new(limits, start.len(), shape, tolerance)?;
        check_point(start, start.len(), Field::Start, Field::Start)?;
        crate::sampling::SampleTimes::new(0.0, period)?;
        if pieces.as_ref().len() < 2 {
            return Err(Error::WrongLength {
                field: Field::Capacity,
                expected: 2,
                actual: pieces.as_ref().len(),
            });
        }
        let mut last = [0.0; MAX_AXES];
        for (x, y) in last.iter_mut().zip(start) {
            *x = *y;
        }
        Ok(TubeStream {
            pieces,
            head: 0,
            len: 0,
            rule,
            period,
            tick: 0,
            prev: None,
            at_prev: Corner::STOP,
            last,
            stopping: false,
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

    /// Number of axes.
    pub fn dim(&self) -> usize {
        self.rule.dim
    }

    /// The tube's radius.
    pub fn tolerance(&self) -> f64 {
        self.rule.tolerance
    }

    /// Pieces the storage holds (two per way point ahead of the arm).
    pub fn capacity(&self) -> usize {
        self.pieces.as_ref().len()
    }

    /// Way points ahead of the arm (each unfinished line ends at one; none
    /// while stopping).
    pub fn queued(&self) -> usize {
        if self.stopping {
            return 0;
        }
        let now = self.time();
        (0..self.len)
            .filter_map(|i| self.piece(i))
            .filter(|p| p.kind == TubePieceKind::Line && end(p) > now)
            .count()
    }

    /// Time left until the known motion ends (0 at rest).
    pub fn time_to_end(&self) -> f64 {
        self.last_piece()
            .map_or(0.0, |l| (end(l) - self.time()).max(0.0))
    }

    /// What the stream is doing at [`TubeStream::time`].
    pub fn status(&self) -> Status {
        self.status_at(self.time())
    }

    /// The pieces not yet finished, in time order (each corner with its
    /// deviation and the bound on it, design §14).
    pub fn pieces(&self) -> impl Iterator<Item = &TubePiece> + '_ {
        let now = self.time();
        (0..self.len)
            .filter_map(|i| self.piece(i))
            .filter(move |p| end(p) > now)
    }

    fn status_at(&self, t: f64) -> Status {
        match self.last_piece() {
            Some(l) if t < end(l) => {
                if self.stopping {
                    Status::Stopping
                } else {
                    Status::Moving
                }
            }
            _ => Status::Done,
        }
    }

    /// Piece `i` of the ring (0: the earliest).
    fn piece(&self, i: usize) -> Option<&TubePiece> {
        let pieces = self.pieces.as_ref();
        if i >= self.len || pieces.is_empty() {
            return None;
        }
        pieces.get((self.head + i) % pieces.len())
    }

    fn piece_mut(&mut self, i: usize) -> Option<&mut TubePiece> {
        let pieces = self.pieces.as_mut();
        if i >= self.len || pieces.is_empty() {
            return None;
        }
        let cap = pieces.len();
        pieces.get_mut((self.head + i) % cap)
    }

    fn last_piece(&self) -> Option<&TubePiece> {
        self.piece(self.len.checked_sub(1)?)
    }

    /// Drops the pieces over by `t`, keeping the one that holds it: at a
    /// piece's end, the one that starts there (as [`Tube::at`] does).
    fn retire(&mut self, t: f64) {
        while self.piece(0).is_some_and(|p| end(p) <= t) {
            self.head = (self.head + 1) % self.capacity().max(1);
            self.len -= 1;
        }
        if self.len == 0 {
            self.stopping = false;
        }
    }

    /// Appends a piece starting at `start` (the caller checked there is
    /// room).
    fn append(&mut self, mut piece: TubePiece, start: f64) {
        piece.start = start;
        self.len += 1;
        if let Some(slot) = self.piece_mut(self.len - 1) {
            *slot = piece;
        }
    }

    /// Adds a way point: the motion now ends at rest there, the previous
    /// last way point passed by the corner the bounded rule chose (design
    /// §15): [`PushOutcome::Blended`] when it is passed moving,
    /// [`PushOutcome::Stops`] when stopping there is as fast (or the only
    /// corner in the tube), [`PushOutcome::FromRest`] when the arm was at
    /// rest. At most [`TUBE_STREAM_MOTIONS`] motion plans.
    ///
    /// Errors: a point of the wrong length or not finite (on
    /// [`Field::Point`]), the last way point again
    /// ([`Error::RepeatsPrevious`]), a
    /// full storage ([`Error::WindowFull`]: push again once the arm has
    /// passed a way point), while stopping ([`Error::Stopping`]), or a line
    /// the planner refuses (its error). On an error nothing changes.
    pub fn push(&mut self, point: &[f64]) -> Result<PushOutcome, Error> {
        let dim = self.rule.dim;
        check_point(point, dim, Field::Point, Field::Point)?;
        let now = self.time();
        // Pieces over by the next tick are gone (a stop that has ended
        // between the last set-point and this one no longer refuses).
        self.retire(now);
        if self.stopping {
            return Err(Error::Stopping);
        }
        let d = ..dim;
        if self.last.get(d) == Some(point) {
            // A zero-length segment has no direction (as `Stream`).
            return Err(Error::RepeatsPrevious);
        }
        let room = self.capacity() - self.len;
        let Some(line) = self.last_piece().copied() else {
            // At rest at `last`: one line from there, starting now.
            let mut buf = [0.0; 2 * MAX_AXES];
            fill(&mut buf, &[&self.last[d], point]);
            let piece = self.rule.rest_to_rest(buf.get(..2 * dim).unwrap_or(&[]))?;
            self.append(piece, now);
            self.advance(point, Corner::STOP);
            return Ok(PushOutcome::FromRest);
        };
        if room < 2 {
            return Err(Error::WindowFull {
                capacity: self.capacity(),
            });
        }
        let Some(prev) = self.prev else {
            // Not reached: a piece is left only after a push (`prev` set)
            // or a stop (refused above until it is over).
            return Err(Error::Stopping);
        };
        let mut buf = [0.0; 3 * MAX_AXES];
        fill(&mut buf, &[&prev[d], &self.last[d], point]);
        let from = if line.start < now {
            match line_state(&line, now - line.start) {
                Some([s, v, a]) => Start::State { t: now, s, v, a },
                None => Start::Planned,
            }
        } else {
            Start::Planned
        };
        let choice = self.rule.choose(Window {
            points: buf.get(..3 * dim).unwrap_or(&[]),
            at_p: self.at_prev,
            line: &line,
            from,
        })?;
        let outcome = match choice.line {
            Some(mut l) => {
                l.start = match from {
                    Start::Planned => line.start,
                    Start::State { t, .. } => t,
                };
                let i = self.len - 1;
                if let Some(slot) = self.piece_mut(i) {
                    *slot = l;
                }
                PushOutcome::Blended
            }
            None => PushOutcome::Stops,
        };
        let t = self.last_piece().map_or(now, end);
        self.append(choice.corner, t);
        let t = t + choice.corner.duration();
        self.append(choice.out, t);
        self.advance(point, choice.corner.corner);
        Ok(outcome)
    }

    /// `point` is now the last way point, `corner` the one chosen at the
    /// way point before it.
    fn advance(&mut self, point: &[f64], corner: Corner) {
        self.prev = Some(self.last);
        self.at_prev = corner;
        self.last = [0.0; MAX_AXES];
        for (x, y) in self.last.iter_mut().zip(point) {
            *x = *y;
        }
    }

    /// Stops along the planned path (design §15): on a line, the 1-D
    /// quickest stop along it from the state at the next tick; in a corner,
    /// the corner is finished and the arm stops on the line after it (or,
    /// should that stop leave the tube past the segment's end, on the next
    /// line where it does not; the last line ends at rest anyway). The way
    /// points not reached are dropped. At rest it does nothing.
    pub fn stop(&mut self) -> Result<(), Error> {
        let now = self.time();
        self.retire(now);
        if self.len == 0 {
            return Ok(());
        }
        for i in 0..self.len {
            let Some(piece) = self.piece(i).copied() else {
                break;
            };
            if piece.kind != TubePieceKind::Line || piece.motion.is_none() {
                continue;
            }
            let t0 = piece.start.max(now);
            // The segment ends at the next corner's way point, or at the
            // last way point received.
            let to = self.piece(i + 1).map_or(self.last, |c| c.origin);
            let len = distance(&piece.origin, &to, self.rule.dim);
            let Some(stop) = self.rule.stop_on(&piece, t0 - piece.start, len) else {
                continue;
            };
            let Some(m) = stop.motion else {
                continue;
            };
            let s_end = m.axis_at(0, m.duration()).map_or(0.0, |s| s.p);
            self.len = i + 1;
            if let Some(slot) = self.piece_mut(i) {
                *slot = TubePiece { start: t0, ..stop };
            }
            let mut last = [0.0; MAX_AXES];
            for ((x, o), u) in last.iter_mut().zip(&stop.origin).zip(&stop.frame[0]) {
                *x = o + s_end * u;
            }
            self.last = last;
            break;
        }
        self.prev = None;
        self.at_prev = Corner::STOP;
        self.stopping = true;
        Ok(())
    }

    /// The set-point for the next tick, written into the first `dim`
    /// elements of each slice; returns its time and status. After the last
    /// piece: at rest exactly at the last way point (or where a stop
    /// ended).
    pub fn next(
        &mut self,
        p: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        j: &mut [f64],
    ) -> TubeSetPoint {
        let t = self.time();
        self.tick = self.tick.saturating_add(1);
        self.retire(t);
        match self.piece(0) {
            Some(piece) => {
                crate::chain::Link::eval(piece, t - piece.start, p, v, a, j);
            }
            None => {
                let dim = self.rule.dim;
                for (x, y) in p.iter_mut().zip(&self.last).take(dim) {
                    *x = *y;
                }
                for s in [v, a, j] {
                    s.iter_mut().take(dim).for_each(|x| *x = 0.0);
                }
            }
        }
        TubeSetPoint {
            t,
            status: self.status_at(t),
        }
    }
}

/// When a piece ends.
fn end(p: &TubePiece) -> f64 {
    p.start + p.duration()
}

/// The distance from `origin` to `to` over the first `dim` axes.
fn distance(origin: &[f64; MAX_AXES], to: &[f64; MAX_AXES], dim: usize) -> f64 {
    let mut r = 0.0;
    for (x, y) in origin.iter().zip(to).take(dim) {
        r += (y - x) * (y - x);
    }
    libm::sqrt(r)
}

/// Copies the way points into `buf`, one after the other.
fn fill(buf: &mut [f64], points: &[&[f64]]) {
    let mut k = 0;
    for p in points {
        for x in *p {
            if let Some(slot) = buf.get_mut(k) {
                *slot = *x;
            }
            k += 1;
        }
    }
}

/// The offline plan of the stream's bounded rule (design §15): exactly
/// what a [`TubeStream`] that receives every way point before its first
/// set-point plays. Arguments, storage (`2·n − 3` pieces) and errors as
/// [`crate::tube::plan_tube`]; per interior way point at most
/// [`TUBE_STREAM_MOTIONS`] motions. Never slower than stopping at every
/// way point; as fast as `plan_tube` or slower (design §15 gives by how
/// much).
///
/// ```
/// use jerkplan::path::PathLimits;
/// use jerkplan::stream::tube::plan_tube_bounded;
/// use jerkplan::tube::{plan_tube, TubePiece};
/// use jerkplan::{Limits, Shape};
/// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
/// let (mut a, mut b) = ([TubePiece::default(); 3], [TubePiece::default(); 3]);
/// let bounded = plan_tube_bounded(&pts, 2, &lim, Shape::ConstantJerk, 0.05, &mut a).unwrap();
/// let full = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, 0.05, &mut b).unwrap();
/// assert!(full.duration() <= bounded.duration() && bounded.duration() < bounded.stop_duration());
/// ```
pub fn plan_tube_bounded<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &PathLimits<'_>,
    shape: Shape,
    tolerance: f64,
    storage: &'a mut [TubePiece],
) -> Result<Tube<'a>, Error> {
    let n = crate::tube::check(points, dim, limits, tolerance, storage.len())?;
    let rule = Rule::new(limits, dim, shape, tolerance)?;
    let point = |i: usize| points.get(i * dim..(i + 1) * dim).unwrap_or(&[]);
    // The first line from rest, then each way point's push: the stream's
    // steps with the arm not yet moving.
    let mut buf = [0.0; 3 * MAX_AXES];
    fill(&mut buf, &[point(0), point(1)]);
    let mut line = rule.rest_to_rest(buf.get(..2 * dim).unwrap_or(&[]))?;
    line.start = 0.0;
    let mut at_p = Corner::STOP;
    for i in 1..n - 1 {
        fill(&mut buf, &[point(i - 1), point(i), point(i + 1)]);
        let choice = rule.choose(Window {
            points: buf.get(..3 * dim).unwrap_or(&[]),
            at_p,
            line: &line,
            from: Start::Planned,
        })?;
        if let Some(mut l) = choice.line {
            l.start = line.start;
            line = l;
        }
        let mut corner = choice.corner;
        corner.start = end(&line);
        let mut out = choice.out;
        out.start = end(&corner);
        if let Some(slot) = storage.get_mut(2 * i - 2) {
            *slot = line;
        }
        if let Some(slot) = storage.get_mut(2 * i - 1) {
            *slot = corner;
        }
        at_p = corner.corner;
        line = out;
    }
    if let Some(slot) = storage.get_mut(2 * n - 4) {
        *slot = line;
    }
    let storage: &'a [TubePiece] = storage;
    Tube::from_planned(points, dim, storage)
}
