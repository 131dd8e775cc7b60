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
//! from there to `w`, at rest. The corner is the corner of design §14's
//! start grid at `q` (every speed, angle and reach) inside the tube that
//! reaches `w` soonest, or stopping at `q` (the motion already planned, the
//! baseline) if none is sooner: the grid is searched fewest-first by a
//! lower bound on the time through each corner, and only corners that can
//! still win are planned and measured. Then design §14's curved corners
//! (step 7, on the polyline) at `q`, fewest-first alike, then the best
//! corner refined by §14's local moves on it alone, and last (constant-jerk
//! only) §14's corners of turning acceleration (step 8, [`TUBE_STREAM_TURNING`]
//! of them), each kept only if sooner to rest at `w`. Bounded work: at most
//! [`TUBE_STREAM_MOTIONS`] motion plans (all but [`TUBE_STREAM_TRIES`] +
//! [`TUBE_STREAM_POLISH`] of them 1-D), [`TUBE_STREAM_MEASURES`] deviation
//! measures and [`TUBE_STREAM_CURVES`] quintics per push.
//!
//! Offline, [`plan_tube_bounded`] applies the same rule to a whole list of
//! way points: a stream that receives every way point before its first
//! set-point plays exactly that plan. It is not [`crate::tube::plan_tube`],
//! whose search revisits every corner (unbounded per push).
//!
//! Where the recent way points are dense (segments shorter than
//! [`TUBE_STREAM_DENSE_CHORD`] times `vmax²/amax`, gentle turns), a push
//! instead extends a dense run: a local cubic B-spline over the way points
//! played by one profile over a window of at most
//! [`TUBE_STREAM_DENSE_WINDOW`] spans (design §15, dense runs).
//!
//! Storage is the caller's: two [`TubePiece`]s per way point that may be
//! ahead of the arm (its corner and the line into it, or its span and
//! the way point passed); nothing allocates.

use super::config::check_point;
use super::ring::Ring;
use super::Status;
use crate::bend::Bend;
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::motion::{plan_motion, Motion, MotionLimits, Target, MAX_AXES};
use crate::path::{AxisLimits, PathLimits};
use crate::shape::Shape;
use crate::stream::PushOutcome;
use crate::tolerance::{TUBE_MIN_HALF_TURN, TUBE_STREAM_BOUND_RELATIVE};
use crate::tube::{
    jerk_grid, line_range, options, Corner, Planner, Tube, TubePiece, TubePieceKind,
    TUBE_BEND_HANDLES, TUBE_BEND_MAX_HANDLE, TUBE_BEND_SHARES, TUBE_JERK_LATERAL, TUBE_JERK_SHARES,
    TUBE_JOIN_BISECTIONS, TUBE_SEARCH_STEPS, TUBE_START_ANGLES, TUBE_START_REACHES,
    TUBE_START_REACH_RATIO, TUBE_START_SPEEDS,
};
use core::f64::consts::FRAC_PI_2;

mod dense;
pub use dense::{
    TUBE_STREAM_DENSE_CHORD, TUBE_STREAM_DENSE_HEADROOM, TUBE_STREAM_DENSE_RUN,
    TUBE_STREAM_DENSE_WINDOW,
};

/// The start grid of design §14 at one corner: every speed, angle (norm
/// limits; one per axis) and reach.
const GRID: usize = TUBE_START_SPEEDS.len() * TUBE_START_ANGLES.len() * TUBE_START_REACHES;

/// The grid's speeds times its reaches (its lines do not depend on the
/// angle).
const SPEEDS_BY_REACHES: usize = TUBE_START_SPEEDS.len() * TUBE_START_REACHES;

/// The most start-grid corners one push plans (design §15): the grid is
/// ordered by a lower bound on the time each corner gives (jerk ignored
/// but for the changes of speed), the search stops at the first corner
/// whose bound cannot beat the best so far, and a corner is planned only
/// if its lines, timed, and proven necessary conditions for the tube
/// ([`TUBE_STREAM_BOUND_RELATIVE`]) leave it a chance; after this many it
/// stops anyway (the best so far is kept).
pub const TUBE_STREAM_TRIES: usize = 96;

/// The most curved corners (design §14, step 7: a quintic on the polyline
/// played by one 1-D profile) one push examines at `q` (design §15), after
/// the start grid: of every handle of [`TUBE_BEND_HANDLES`], reach and
/// speed of the grid whose curve's [`TUBE_STREAM_BEND_POINTS`] check keeps inside
/// the tube, the ones with the smallest lower bounds on the time to rest
/// at `w` through them, fewest-first, while a bound can still beat the
/// best so far. Each one examined has its two lines timed and, if they
/// leave it a chance, its corner planned and measured.
pub const TUBE_STREAM_BENDS: usize = 24;

/// The moves of the local search on the corner at `q` (design §15), per
/// step of [`TUBE_SEARCH_STEPS`] and direction: its reach, entry speed,
/// exit speed, both speeds, all three, and its angle or handle.
const POLISH_MOVES: usize = 6;

/// The most moves the local search on the corner at `q` tries per push
/// (design §15): [`POLISH_MOVES`] per step of [`TUBE_SEARCH_STEPS`], each
/// step up and down. Each move skipped by the start grid's lower bounds,
/// or its two lines timed and, if they leave it a chance, its corner
/// planned, measured if faster, and its lines planned if inside the tube.
pub const TUBE_STREAM_POLISH: usize = 2 * POLISH_MOVES * TUBE_SEARCH_STEPS.len();

/// Intervals between the points of a curved corner's quintic (one more
/// point than intervals, both ends included), evenly spaced in its
/// parameter, checked inside the tube before its speeds are tried
/// (design §15): the
/// corner's profile moves forwards along the whole curve, so a point
/// outside drops it (a necessary condition; the measure is the proof).
pub const TUBE_STREAM_BEND_POINTS: usize = 32;

/// The corners of turning acceleration one push tries at `q` (design §15,
/// step 6; design §14's step 8, constant-jerk only): every pair of
/// [`TUBE_JERK_SHARES`] and [`TUBE_JERK_LATERAL`], as offline.
pub const TUBE_STREAM_TURNING: usize = TUBE_JERK_SHARES.len() * TUBE_JERK_LATERAL.len();

/// The steps of [`TUBE_SEARCH_STEPS`] (the first ones) by which the best
/// corner of turning acceleration of a push is refined (design §15, step 6).
const TURNING_STEPS: usize = 3;

/// The most moves refining the best corner of turning acceleration of a
/// push (design §15, step 6): its `α` and its `μ`, each times `1 + step`
/// and `1 − step`, for the first 3 steps of [`TUBE_SEARCH_STEPS`].
pub const TUBE_STREAM_TURNING_MOVES: usize = 4 * TURNING_STEPS;

/// The most 1-D plans of one line that carries acceleration into a corner
/// of turning acceleration from a state that has acceleration too (design
/// §14's joined line): each end's profile to the peak speed at the top
/// speed, at the lowest, at every bisection, and the forward part again.
const JOIN_MOTIONS: usize = 2 * (2 + TUBE_JOIN_BISECTIONS) + 1;

/// The most motion plans one push makes (design §15): the line from `q` to
/// rest at `w`; the two lines of every speed and reach of the start grid,
/// timed (1-D; at most once per angle whose corner caps differ); per corner
/// planned, the corner and, if it is the best so far, its two lines again;
/// per curved corner examined, its two lines timed, its profile (one 1-D
/// plan per share of [`TUBE_BEND_SHARES`]) and its two lines again.
pub const TUBE_STREAM_MOTIONS: usize = 1
    + 2 * GRID
    + 3 * TUBE_STREAM_TRIES
    + (4 + TUBE_BEND_SHARES.len()) * (TUBE_STREAM_BENDS + TUBE_STREAM_POLISH)
    + (2 + JOIN_MOTIONS) * (TUBE_STREAM_TURNING + TUBE_STREAM_TURNING_MOVES);

/// The most corner deviation measures (design §14: at most
/// [`crate::tube::TUBE_MAX_SAMPLES`] samples and a golden section each) one
/// push makes: one per corner planned that beats the best so far, one
/// per curved corner examined, and one per corner of turning acceleration
/// whose lines reach `w` sooner.
pub const TUBE_STREAM_MEASURES: usize = TUBE_STREAM_TRIES
    + TUBE_STREAM_BENDS
    + TUBE_STREAM_POLISH
    + TUBE_STREAM_TURNING
    + TUBE_STREAM_TURNING_MOVES;

/// The most quintics (design §14, curved corners: each with its
/// derivatives' bounds) one push builds: one per handle and reach of the
/// grid, one per curved corner examined (its profile's), and per local
/// move on a curved corner up to four (the caps before and after the
/// move, its bound, its profile).
pub const TUBE_STREAM_CURVES: usize =
    TUBE_BEND_HANDLES.len() * TUBE_START_REACHES + TUBE_STREAM_BENDS + 4 * TUBE_STREAM_POLISH;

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
                detour: None,
            })
        })
    }

    /// The line from rest at `a` to rest at `b`, `None` where the planner
    /// refuses it.
    fn rest_to_rest_between(&self, a: &[f64; MAX_AXES], b: &[f64; MAX_AXES]) -> Option<TubePiece> {
        let d = ..self.dim;
        let mut buf = [0.0; 2 * MAX_AXES];
        fill(
            &mut buf,
            &[a.get(d).unwrap_or(&[]), b.get(d).unwrap_or(&[])],
        );
        self.rest_to_rest(buf.get(..2 * self.dim).unwrap_or(&[]))
            .ok()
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
    /// line into it kept) is the baseline; the corners of design §14's
    /// start grid at `q` are tried in the order of a lower bound on the
    /// time to rest at `w` through them, and one is kept if, with the line
    /// into it and the line on to rest at `w`, it reaches `w` sooner and
    /// stays in the tube. The first bound that cannot beat the best ends
    /// the search (or [`TUBE_STREAM_TRIES`] corners planned).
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
            let from = match win.from {
                Start::Planned => [win.at_p.reach, win.at_p.s_out, win.at_p.accel_out],
                Start::State { s, v, a, .. } => [s, v, a],
            };
            let mut grid = [(f64::INFINITY, Corner::STOP, 0, 0.0, false); GRID];
            let n = start_grid(plan, from, &mut grid);
            let keep = 1.0 - TUBE_STREAM_BOUND_RELATIVE;
            // The two lines' durations per speed and reach of the grid (the
            // same at every angle whose corner caps agree), with the speed.
            let mut lines = [(f64::NAN, 0.0, 0.0); SPEEDS_BY_REACHES];
            // Fewest-first (design §15): the bounds are sorted, so once one
            // cannot beat the best none after it can.
            let mut tries = 0;
            // Two passes (design §15): first the corners whose path, taken
            // as the parabola from entry to exit tangent to both segments,
            // keeps within the tube (the early best that makes the bounds
            // bite), then the others.
            let first = grid.iter().take(n).filter(|g| g.4);
            let second = grid.iter().take(n).filter(|g| !g.4);
            for &(bound, c, key, out_min, likely) in first.chain(second) {
                if tries == TUBE_STREAM_TRIES {
                    break;
                }
                if !(t0 + bound * keep < end) {
                    // Sorted: none after it in this pass can win.
                    if likely {
                        continue;
                    }
                    break;
                }
                // Each line timed only when the bounds still leave the
                // corner a chance (the line in first: the one the arm's
                // state decides), once per speed and reach.
                let (_, l1) = plan.segment(0);
                let (_, l2) = plan.segment(1);
                let mut known = lines
                    .get(key)
                    .copied()
                    .filter(|k| k.0 == c.s_in)
                    .unwrap_or((c.s_in, f64::NAN, f64::NAN));
                if known.1.is_nan() {
                    known.1 = self.line_time(plan, 0, from, [l1 - c.reach, c.s_in]);
                }
                let corner_min = corner_bound(plan, c) * keep;
                if known.2.is_nan() && t0 + known.1 + out_min * keep + corner_min < end {
                    known.2 = self.line_time(plan, 1, [c.reach, c.s_out, 0.0], [l2, 0.0]);
                }
                if let Some(slot) = lines.get_mut(key) {
                    *slot = known;
                }
                let (_, t_in, t_out) = known;
                // The lines known, the corner's own bound still decides, and
                // a corner that would beat the best must stay in the tube
                // while lasting no longer than what is left.
                if !(t0 + t_in + t_out + corner_min < end)
                    || inward(plan, c, end - t0 - t_in - t_out) * keep > self.tolerance
                {
                    continue;
                }
                tries += 1;
                let Some((t, choice)) =
                    self.try_choice(plan, win, c, [t0, t_in, t_out, end], rest_to_rest)
                else {
                    continue;
                };
                (end, best) = (t, choice);
            }
            // Curved corners next (design §15): the grid's best prunes them.
            if let Some(bent) = self.bends(plan, win, [t0, end], from, rest_to_rest) {
                end = t0
                    + bent.line.map_or(0.0, |l| l.duration())
                    + bent.corner.duration()
                    + bent.out.duration();
                best = bent;
            }
            // Then the best refined off the grid (design §15).
            let best = self.polish(plan, win, [t0, end], from, rest_to_rest, best);
            // Last the corners of turning acceleration (design §15, step 6).
            Ok(self.turning(plan, win, [t0, from[0], from[1]], rest_to_rest, best))
        })
    }

    /// Design §14's corners of turning acceleration at `q` (step 8,
    /// constant-jerk only: braking into the corner at `α`, turning with the
    /// jerk at its limit, speeding up out of it at `α`), on their own
    /// (design §15, step 6): each of [`jerk_grid`]'s, its duration `2τ`
    /// known before anything is planned, then the line on to rest at `w`,
    /// then, if the double integrator's time over the line into it
    /// ([`min_time`], from the window's start `(s, v)`: acceleration
    /// bounded, jerk not, so a lower bound whatever the accelerations at
    /// its ends) still leaves it a chance, that line (braking into it at
    /// `α`: at most [`JOIN_MOTIONS`] 1-D plans); one that reaches rest at
    /// `w` sooner than `best` is measured, and kept if inside the tube. At
    /// most [`TUBE_STREAM_TURNING`].
    // Out of line, so that callgrind reports its share (design §15).
    #[inline(never)]
    fn turning(
        &self,
        plan: &Planner<'_, '_>,
        win: Window<'_>,
        [t0, from_s, from_v]: [f64; 3],
        rest_to_rest: f64,
        mut best: Choice,
    ) -> Choice {
        let (u1, l1) = plan.segment(0);
        let Ok(in_lim) = plan.along(&u1) else {
            return best;
        };
        if self.shape != Shape::ConstantJerk {
            return best;
        }
        let keep = 1.0 - TUBE_STREAM_BOUND_RELATIVE;
        let mut end = t0 + best.line.map_or(0.0, |l| l.duration()) + best.corner.duration();
        end = match best.line {
            Some(_) => end + best.out.duration(),
            // Stopping at `q`: the line into it as planned, from its start.
            None => win.line.start + win.line.duration() + best.out.duration(),
        };
        // One corner tried against the best so far: its arrival at rest at
        // `w` and its three pieces if sooner and inside the tube.
        let attempt = |c: Corner, end: f64| -> Option<(f64, Choice)> {
            let mut corner = plan.corner(1, c).ok()?;
            if !(t0 + corner.duration() < end) {
                return None;
            }
            let mut out = plan.line(1, c, Corner::STOP).ok()?;
            let in_min = min_time(l1 - c.reach - from_s, from_v, c.s_in, &in_lim, false);
            if !(t0 + in_min * keep + corner.duration() + out.duration() < end) {
                return None;
            }
            let mut line = match win.from {
                Start::Planned => plan.line(0, win.at_p, c),
                Start::State { s, v, a, .. } => self.line_from(plan, [s, v, a], c),
            }
            .ok()?;
            let t = t0 + line.duration() + corner.duration() + out.duration();
            if !(t < end) {
                return None;
            }
            plan.measure(1, &mut corner);
            if !(corner.deviation_bound <= self.tolerance) {
                return None;
            }
            line.stop_duration = win.line.stop_duration;
            out.stop_duration = rest_to_rest;
            let line = Some(line);
            Some((t, Choice { line, corner, out }))
        };
        for c in jerk_grid(plan, 1).flatten() {
            if let Some(x) = attempt(c, end) {
                (end, best) = x;
            }
        }
        // The best one refined off the 21 (`α` and `μ` times `1 ± step`
        // for the first steps of the local search), as step 5 refines the
        // grid's: at most [`TUBE_STREAM_TURNING_MOVES`].
        if best.corner.corner.is_jerk() {
            for step in TUBE_SEARCH_STEPS.iter().take(TURNING_STEPS) {
                for f in [1.0 + step, 1.0 - step] {
                    for m in 0..2 {
                        let c = best.corner.corner;
                        let (alpha, mu) = (c.accel_out, c.mu);
                        let (alpha, mu) = if m == 0 {
                            (alpha * f, mu)
                        } else {
                            (alpha, mu * f)
                        };
                        let Some(c) = plan.jerk_choice(1, alpha, mu) else {
                            continue;
                        };
                        if let Some(x) = attempt(c, end) {
                            (end, best) = x;
                        }
                    }
                }
            }
        }
        best
    }

    /// Design §14's local search on the corner `best` chose at `q` (none
    /// if it stops there), on its own (design §15): for every step of
    /// [`TUBE_SEARCH_STEPS`], its reach, entry speed, exit speed, both
    /// speeds, all three, and its box angle (norm limits) or handle (a
    /// curved corner), each times `1 + step` then `1 − step` (under its
    /// caps); a move kept when it reaches rest at `w` sooner than `end`
    /// (from `t0`) and stays in the tube. At most
    /// [`TUBE_STREAM_POLISH`] moves.
    // Out of line, so that callgrind reports its share (design §15).
    #[inline(never)]
    fn polish(
        &self,
        plan: &Planner<'_, '_>,
        win: Window<'_>,
        [t0, mut end]: [f64; 2],
        from: [f64; 3],
        rest_to_rest: f64,
        mut best: Choice,
    ) -> Choice {
        let mut cur = best.corner.corner;
        if cur.is_stop() || best.line.is_none() {
            return best;
        }
        let [from_s, from_v, from_a] = from;
        let (u1, l1) = plan.segment(0);
        let (u2, l2) = plan.segment(1);
        let (in_lim, out_lim) = (plan.along(&u1), plan.along(&u2));
        let e_max = l1.min(l2);
        let keep = 1.0 - TUBE_STREAM_BOUND_RELATIVE;
        let exact = Limits::positive(1.0, 1.0, 1.0)
            .is_ok_and(|l| self.shape.usable_max_velocity(&l) == l.max_velocity());
        for step in TUBE_SEARCH_STEPS {
            for f in [1.0 + step, 1.0 - step] {
                for m in 0..POLISH_MOVES {
                    let (cap_in, cap_out) = plan.caps(1, &cur);
                    let (reach, s_in, s_out) = (
                        (cur.reach * f).min(e_max),
                        (cur.s_in * f).min(cap_in),
                        (cur.s_out * f).min(cap_out),
                    );
                    let mut c = match m {
                        0 => Corner { reach, ..cur },
                        1 => Corner { s_in, ..cur },
                        2 => Corner { s_out, ..cur },
                        3 => Corner { s_in, s_out, ..cur },
                        4 => Corner {
                            reach,
                            s_in,
                            s_out,
                            ..cur
                        },
                        _ if cur.curve != 0.0 => Corner {
                            curve: (cur.curve * f).min(TUBE_BEND_MAX_HANDLE),
                            ..cur
                        },
                        _ => match plan.limits {
                            PathLimits::Norm(_) => Corner {
                                angle: (cur.angle * f)
                                    .clamp(TUBE_MIN_HALF_TURN, FRAC_PI_2 - TUBE_MIN_HALF_TURN),
                                ..cur
                            },
                            PathLimits::PerAxis(_) => continue,
                        },
                    };
                    if m == POLISH_MOVES - 1 {
                        // A new angle or handle may lower the caps: the
                        // speeds kept under them.
                        let (cap_in, cap_out) = plan.caps(1, &c);
                        c.s_in = c.s_in.min(cap_in);
                        c.s_out = c.s_out.min(cap_out);
                    }
                    if c == cur || !(c.s_in > 0.0 && c.s_out > 0.0) {
                        continue;
                    }
                    // The bounds of the start grid's search first.
                    let out_min = out_lim
                        .as_ref()
                        .map_or(0.0, |l| min_time(l2 - c.reach, c.s_out, 0.0, l, true));
                    let in_min = in_lim.as_ref().map_or(0.0, |l| {
                        min_time(l1 - c.reach - from_s, from_v, c.s_in, l, from_a == 0.0)
                    });
                    let corner_min = if c.curve == 0.0 {
                        corner_bound(plan, c)
                    } else {
                        plan.bend(1, &c).map_or(0.0, |(curve, b)| {
                            let need = c.s_in.max(c.s_out);
                            let fastest = Bend::top_speed(&b, plan.limits, plan.dim);
                            let u_max = if exact { need.min(fastest) } else { fastest };
                            let t = curve.len / u_max;
                            if t.is_finite() {
                                t
                            } else {
                                0.0
                            }
                        })
                    } * keep;
                    if !(t0 + (in_min + out_min) * keep + corner_min < end) {
                        continue;
                    }
                    let t_in = self.line_time(plan, 0, from, [l1 - c.reach, c.s_in]);
                    if !(t0 + t_in + out_min * keep + corner_min < end) {
                        continue;
                    }
                    let t_out = self.line_time(plan, 1, [c.reach, c.s_out, 0.0], [l2, 0.0]);
                    if !(t0 + t_in + t_out + corner_min < end) {
                        continue;
                    }
                    let Some((t, choice)) =
                        self.try_choice(plan, win, c, [t0, t_in, t_out, end], rest_to_rest)
                    else {
                        continue;
                    };
                    (end, cur, best) = (t, c, choice);
                }
            }
        }
        best
    }

    /// The curved corners of design §14's step 7 at `q` (design §15): on
    /// the polyline (no line moved sideways), every handle, reach and
    /// speed of the grid, the [`TUBE_STREAM_BENDS`] with the smallest lower
    /// bounds on the arrival at rest at `w` that can beat `end` (from `t0`,
    /// the line's start or the arm's next tick, at the 1-D state `from`)
    /// tried fewest-first; the fastest that stays in the tube, if any.
    // Out of line, so that callgrind reports its share (design §15).
    #[inline(never)]
    fn bends(
        &self,
        plan: &Planner<'_, '_>,
        win: Window<'_>,
        [t0, mut end]: [f64; 2],
        from: [f64; 3],
        rest_to_rest: f64,
    ) -> Option<Choice> {
        let [from_s, from_v, from_a] = from;
        let (u1, l1) = plan.segment(0);
        let (u2, l2) = plan.segment(1);
        let (in_lim, out_lim) = (plan.along(&u1), plan.along(&u2));
        let (cap_in, cap_out) = (plan.line_cap(0), plan.line_cap(1));
        let keep = 1.0 - TUBE_STREAM_BOUND_RELATIVE;
        // A shape whose usable speed is its limit plays a curved corner's
        // profile at most at the corner's own speed (`bend_corner` raises
        // the limit only for the others, up to the curve's top speed).
        let exact = Limits::positive(1.0, 1.0, 1.0)
            .is_ok_and(|l| self.shape.usable_max_velocity(&l) == l.max_velocity());
        // The smallest bounds, sorted: (bound, corner, line on, corner).
        let mut top = [(f64::INFINITY, Corner::STOP, 0.0, 0.0); TUBE_STREAM_BENDS];
        let mut n = 0;
        for &handle in &TUBE_BEND_HANDLES {
            let mut reach = l1.min(l2);
            for _ in 0..TUBE_START_REACHES {
                let base = Corner {
                    reach,
                    curve: handle,
                    ..Corner::STOP
                };
                reach *= TUBE_START_REACH_RATIO;
                let Some((curve, b)) = plan.bend(1, &base) else {
                    continue;
                };
                if !curve_inside(plan, &curve) {
                    continue;
                }
                // Its caps as `Planner::caps` gives them (no offsets).
                let cap = Bend::speed_cap(&b, plan.limits, plan.dim);
                let fastest = Bend::top_speed(&b, plan.limits, plan.dim);
                for f in TUBE_START_SPEEDS {
                    let speed = f * cap_in.min(cap_out).min(cap);
                    if !(speed > 0.0) {
                        continue;
                    }
                    let c = Corner {
                        s_in: speed,
                        s_out: speed,
                        ..base
                    };
                    let out_min = out_lim
                        .as_ref()
                        .map_or(0.0, |l| min_time(l2 - c.reach, speed, 0.0, l, true));
                    let lines = in_lim.as_ref().map_or(0.0, |l| {
                        min_time(l1 - c.reach - from_s, from_v, speed, l, from_a == 0.0)
                    }) + out_min;
                    // The profile moves `u` over `[0, L]` no faster than
                    // its speed limit.
                    let u_max = if exact { speed.min(fastest) } else { fastest };
                    let corner_min = curve.len / u_max;
                    let corner_min = if corner_min.is_finite() {
                        corner_min
                    } else {
                        0.0
                    };
                    let bound = lines + corner_min;
                    if !(t0 + bound * keep < end) {
                        continue;
                    }
                    // Insertion after the equal bounds (the same choice on
                    // every run); past the last kept, dropped.
                    let mut k = n.min(TUBE_STREAM_BENDS);
                    if k == TUBE_STREAM_BENDS && top.get(k - 1).is_some_and(|t| t.0 <= bound) {
                        continue;
                    }
                    while k > 0 && top.get(k - 1).is_some_and(|t| t.0 > bound) {
                        if let (Some(t), true) = (top.get(k - 1).copied(), k < TUBE_STREAM_BENDS) {
                            if let Some(slot) = top.get_mut(k) {
                                *slot = t;
                            }
                        }
                        k -= 1;
                    }
                    if let Some(slot) = top.get_mut(k) {
                        *slot = (bound, c, out_min, corner_min);
                        n = (n + 1).min(TUBE_STREAM_BENDS);
                    }
                }
            }
        }
        let mut best = None;
        for &(bound, c, out_min, corner_min) in top.iter().take(n) {
            if !(t0 + bound * keep < end) {
                // Sorted: none after it can win.
                break;
            }
            let t_in = self.line_time(plan, 0, from, [l1 - c.reach, c.s_in]);
            if !(t0 + t_in + (out_min + corner_min) * keep < end) {
                continue;
            }
            let t_out = self.line_time(plan, 1, [c.reach, c.s_out, 0.0], [l2, 0.0]);
            if !(t0 + t_in + t_out + corner_min * keep < end) {
                continue;
            }
            let Some((t, choice)) =
                self.try_choice(plan, win, c, [t0, t_in, t_out, end], rest_to_rest)
            else {
                continue;
            };
            (end, best) = (t, Some(choice));
        }
        best
    }

    /// Corner `c` at `q` between lines timed at `t_in` and `t_out`, from
    /// `t0`: planned, measured inside the tube and its two lines planned on
    /// their segments (the same motions as timed), with the time it reaches
    /// rest at `w`, if that is before `end`, the best so far. The one
    /// acceptance test of the start grid, the curved corners and the
    /// refinement (design §15).
    fn try_choice(
        &self,
        plan: &Planner<'_, '_>,
        win: Window<'_>,
        c: Corner,
        [t0, t_in, t_out, end]: [f64; 4],
        rest_to_rest: f64,
    ) -> Option<(f64, Choice)> {
        let mut corner = plan.corner(1, c).ok()?;
        let t = t0 + t_in + corner.duration() + t_out;
        if !(t < end) {
            return None;
        }
        plan.measure(1, &mut corner);
        if !(corner.deviation_bound <= self.tolerance) {
            return None;
        }
        let (mut line, mut out) = self.lines(plan, win, c).ok()?;
        line.stop_duration = win.line.stop_duration;
        out.stop_duration = rest_to_rest;
        let line = Some(line);
        Some((t, Choice { line, corner, out }))
    }

    /// The line into corner `c` at `q` (from the window's start) and the
    /// line from it to rest at `w`.
    fn lines(
        &self,
        plan: &Planner<'_, '_>,
        win: Window<'_>,
        c: Corner,
    ) -> Result<(TubePiece, TubePiece), Error> {
        let line = match win.from {
            Start::Planned => plan.line(0, win.at_p, c),
            Start::State { s, v, a, .. } => self.line_from(plan, [s, v, a], c),
        }?;
        Ok((line, plan.line(1, c, Corner::STOP)?))
    }

    /// The duration of line `i` of `plan` from the 1-D state `(s, v, a)`
    /// along it to position `s1` at speed `v1` and zero acceleration (the
    /// motion [`Planner::line`] and [`Rule::line_from`] plan, not checked
    /// against the segment's ends); infinite if there is none.
    fn line_time(
        &self,
        plan: &Planner<'_, '_>,
        i: usize,
        [s, v, a]: [f64; 3],
        [s1, v1]: [f64; 2],
    ) -> f64 {
        let (u, _) = plan.segment(i);
        let Ok(along) = plan.along(&u) else {
            return f64::INFINITY;
        };
        self.motion_along(&along, [s, v, a], [s1, v1])
            .map_or(f64::INFINITY, |m| m.duration())
    }

    /// The 1-D motion of design §4 under `along` from the state `(s, v, a)`
    /// to position `s1` at speed `v1` and zero acceleration: a line's
    /// motion from the arm's state.
    fn motion_along(
        &self,
        along: &Limits,
        [s, v, a]: [f64; 3],
        [s1, v1]: [f64; 2],
    ) -> Result<Motion, Error> {
        let target = Target::Position {
            p2: &[s1],
            v2: &[v1],
        };
        plan_motion(
            &[s],
            &[v],
            &[a],
            &target,
            &MotionLimits::Same(*along),
            options(self.shape),
        )
    }

    /// Line 0 of `plan` from the 1-D state `(s, v, a)` along it to the
    /// entry of corner `to`: at zero acceleration (every candidate of
    /// design §14's start grid) a motion of design §4 from any state; into
    /// a corner of turning acceleration, braking at `−to.accel` at its
    /// entry, design §14's joined line ([`Planner::joined_line`]: the
    /// quickest profile of §8 to a peak speed from each end). Checked to
    /// stay on the segment as [`Planner::line`] checks.
    fn line_from(
        &self,
        plan: &Planner<'_, '_>,
        [s, v, a]: [f64; 3],
        to: Corner,
    ) -> Result<TubePiece, Error> {
        let (u, len) = plan.segment(0);
        if to.accel != 0.0 && !to.is_jerk() {
            return Err(Error::OutOfRange);
        }
        let along = plan.along(&u)?;
        let m = if to.accel != 0.0 {
            plan.joined_line(s, len - to.reach, v, a, to.s_in, to.accel, &along)?
        } else {
            self.motion_along(&along, [s, v, a], [len - to.reach, to.s_in])?
        };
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
                        detour: None,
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

/// Design §14's start grid at corner 1 of `plan` (every speed, angle and
/// reach, as [`crate::tube`]'s candidates), each with a lower bound on the
/// time from the line's start (at `from_s`, speed `from_v`) to rest at the
/// path's end through it, into `grid`, sorted by that bound (design §15);
/// how many. Each entry: the bound, the corner, its speed-and-reach index,
/// the bound's part for the line on to rest, and whether its parabola
/// keeps within the tube ([`cut`]: the first pass).
fn start_grid(
    plan: &Planner<'_, '_>,
    [from_s, from_v, from_a]: [f64; 3],
    grid: &mut [(f64, Corner, usize, f64, bool); GRID],
) -> usize {
    let (u1, l1) = plan.segment(0);
    let (u2, l2) = plan.segment(1);
    let e_max = l1.min(l2);
    let (in_lim, out_lim) = (plan.along(&u1), plan.along(&u2));
    let angles: &[f64] = match plan.limits {
        PathLimits::Norm(_) => &TUBE_START_ANGLES,
        PathLimits::PerAxis(_) => TUBE_START_ANGLES.get(..1).unwrap_or(&[]),
    };
    let mut n = 0;
    for &angle in angles {
        let (cap_in, cap_out) = plan.corner_caps(1, angle);
        let side = across(plan, angle);
        for (q, f) in TUBE_START_SPEEDS.into_iter().enumerate() {
            let speed = f * cap_in.min(cap_out);
            if !(speed > 0.0) {
                continue;
            }
            let mut reach = e_max;
            for r in 0..TUBE_START_REACHES {
                let c = Corner {
                    reach,
                    s_in: speed,
                    s_out: speed,
                    angle,
                    mu: 0.0,
                    curve: 0.0,
                    off_in: 0.0,
                    off_out: 0.0,
                    accel: 0.0,
                    accel_out: 0.0,
                    skew: 0.0,
                };
                reach *= TUBE_START_REACH_RATIO;
                let out_min = out_lim
                    .as_ref()
                    .map_or(0.0, |l| min_time(l2 - c.reach, speed, 0.0, l, true));
                let lines = in_lim.as_ref().map_or(0.0, |l| {
                    min_time(l1 - c.reach - from_s, from_v, speed, l, from_a == 0.0)
                }) + out_min;
                if !(outward(side, c) <= plan.tolerance) {
                    continue;
                }
                let bound = lines + corner_bound(plan, c);
                // Insertion, after the equal bounds: ties keep the grid's
                // order, so the choice is the same on every run.
                let mut k = n;
                while k > 0 && grid.get(k - 1).is_some_and(|g| g.0 > bound) {
                    if let Some(g) = grid.get(k - 1).copied() {
                        if let Some(slot) = grid.get_mut(k) {
                            *slot = g;
                        }
                    }
                    k -= 1;
                }
                if let Some(slot) = grid.get_mut(k) {
                    let likely = cut(side, &c) <= plan.tolerance;
                    *slot = (bound, c, q * TUBE_START_REACHES + r, out_min, likely);
                    n += 1;
                }
            }
        }
    }
    n
}

/// Whether `TUBE_STREAM_BEND_POINTS + 1` points of `curve`, evenly spaced
/// in its parameter, lie inside the tube around the two segments of
/// corner 1 of `plan` (design §15: necessary for its corner).
fn curve_inside(plan: &Planner<'_, '_>, curve: &Bend) -> bool {
    for k in 0..=TUBE_STREAM_BEND_POINTS {
        let u = curve.len * k as f64 / TUBE_STREAM_BEND_POINTS as f64;
        let mut x = [0.0; MAX_AXES];
        for (axis, x) in x.iter_mut().enumerate().take(plan.dim) {
            *x = curve.derivatives(axis, u)[0];
        }
        let (d1, d2) = plan.distances(1, &x);
        if !(d1.min(d2) <= plan.tolerance) {
            return false;
        }
    }
    true
}

/// Corner 1 of `plan` across its turn (design §15): `cos ψ`, `sin ψ` of
/// half the turn, the unit `l = (u2 − u1)/|u2 − u1|`, and the acceleration
/// and jerk bounds of a corner at angle `angle` along it (norm: its box's
/// lateral axis; per axis: the axes' projected on `l`). `None` for a
/// straight corner.
fn across(plan: &Planner<'_, '_>, angle: f64) -> Option<(f64, f64, f64, f64)> {
    let (u1, _) = plan.segment(0);
    let (u2, _) = plan.segment(1);
    let (mut l, mut b2, mut n2) = ([0.0; MAX_AXES], 0.0, 0.0);
    for ((x, p), q) in l.iter_mut().zip(&u1).zip(&u2) {
        *x = q - p;
        n2 += *x * *x;
        b2 += (p + q) * (p + q);
    }
    let nl = libm::sqrt(n2);
    if !(nl > 0.0) {
        return None;
    }
    let (a, j) = match plan.limits {
        PathLimits::Norm(lim) => {
            let share = libm::sin(angle);
            (lim.max_acceleration() * share, lim.max_jerk() * share)
        }
        PathLimits::PerAxis(lim) => {
            let (mut a, mut j) = (0.0, 0.0);
            for ((x, am), jm) in l.iter().zip(lim.max_acceleration()).zip(lim.max_jerk()) {
                a += libm::fabs(x / nl) * am;
                j += libm::fabs(x / nl) * jm;
            }
            (a, j)
        }
    };
    Some((libm::sqrt(b2) / 2.0, nl / 2.0, a, j))
}

/// How far the parabola from corner `c`'s entry to its exit, tangent to
/// both segments (a constant acceleration across the turn), cuts inside
/// the way point of corner 1 of `plan`: its vertex lies a quarter of
/// `e·(u2 − u1)` from the way point, `e·sin ψ·cos ψ/2` from either
/// segment. Not a bound: the order in which the grid is tried.
fn cut(side: Option<(f64, f64, f64, f64)>, c: &Corner) -> f64 {
    side.map_or(0.0, |(ch, sh, _, _)| c.reach * sh * ch / 2.0)
}

/// A lower bound on how far corner `c` at corner 1 of `plan` passes
/// outside the way point (design §15): across the turn (along `l`) the
/// motion starts `e·sin ψ` from the way point at speed `w = s·sin ψ`
/// towards it, and no point of the polyline lies beyond it; braking `w`
/// from zero acceleration under the bounds of [`across`] takes at least
/// `w·T/2`, `T = w/a + a/j` (or `2·sqrt(w/j)`), so the motion passes at
/// least that minus `e·sin ψ` outside.
fn outward(side: Option<(f64, f64, f64, f64)>, c: Corner) -> f64 {
    let Some((_, sh, a, j)) = side else {
        return 0.0;
    };
    let w = c.s_in.min(c.s_out) * sh;
    let t = if w * j >= a * a {
        w / a + a / j
    } else {
        2.0 * libm::sqrt(w / j)
    };
    let out = w * t / 2.0 - c.reach * sh;
    if out.is_finite() {
        out
    } else {
        0.0
    }
}

/// A lower bound on the deviation of corner `c` at corner 1 of `plan` if
/// it lasts at most `t` (design §15): across the turn it starts and ends
/// `e·sin ψ` from the way point at speed `w = s·sin ψ`, so at every time it
/// is at least `e·sin ψ − w·t/2 − a·t²/8` across (from whichever end is
/// nearer, under the bound `a` of [`across`]); where it crosses the
/// bisector that is `cos ψ` times its distance to the polyline.
fn inward(plan: &Planner<'_, '_>, c: Corner, t: f64) -> f64 {
    let Some((ch, sh, a, _)) = across(plan, c.angle) else {
        return 0.0;
    };
    let w = c.s_in.max(c.s_out) * sh;
    let d = ch * (c.reach * sh - w * t / 2.0 - a * t * t / 8.0);
    if d.is_finite() {
        d
    } else {
        0.0
    }
}

/// A lower bound on corner `c`'s duration at corner 1 of `plan`: each axis
/// the corner is planned on (per axis: the path's; norm: the bisector and
/// lateral axes of its plane with the boxes of design §14 at its angle,
/// their velocity bound taken as `vmax`) moves from its entry state to its
/// exit state no faster than with jerk unbounded ([`min_time`]).
fn corner_bound(plan: &Planner<'_, '_>, c: Corner) -> f64 {
    let (u1, _) = plan.segment(0);
    let (u2, _) = plan.segment(1);
    let mut bound = 0.0f64;
    match plan.limits {
        PathLimits::PerAxis(a) => {
            for k in 0..plan.dim {
                let (x1, x2) = (
                    u1.get(k).copied().unwrap_or(0.0),
                    u2.get(k).copied().unwrap_or(0.0),
                );
                let get = |s: &[f64]| s.get(k).copied().unwrap_or(f64::NAN);
                let Ok(l) = Limits::positive(
                    get(a.max_velocity()),
                    get(a.max_acceleration()),
                    get(a.max_jerk()),
                ) else {
                    continue;
                };
                // The axis's displacement `e·(u1 + u2)`, read in the
                // direction it moves.
                let sign = if x1 + x2 < 0.0 { -1.0 } else { 1.0 };
                let t = min_time(
                    sign * c.reach * (x1 + x2),
                    sign * c.s_in * x1,
                    sign * c.s_out * x2,
                    &l,
                    true,
                );
                bound = bound.max(t);
            }
        }
        PathLimits::Norm(lim) => {
            let (mut b2, mut l2) = (0.0, 0.0);
            for (x1, x2) in u1.iter().zip(&u2) {
                b2 += (x1 + x2) * (x1 + x2);
                l2 += (x2 - x1) * (x2 - x1);
            }
            let (ch, sh) = (libm::sqrt(b2) / 2.0, libm::sqrt(l2) / 2.0);
            let (v, a, j) = (lim.max_velocity(), lim.max_acceleration(), lim.max_jerk());
            let along = |share: f64| Limits::positive(v, a * share, j * share);
            // Bisector: `2e·cos` at `s·cos` in and out; lateral: back to
            // where it was, from `−s·sin` to `s·sin`.
            if let Ok(l) = along(libm::cos(c.angle)) {
                bound = bound.max(min_time(
                    2.0 * c.reach * ch,
                    c.s_in * ch,
                    c.s_out * ch,
                    &l,
                    true,
                ));
            }
            if let Ok(l) = along(libm::sin(c.angle)) {
                bound = bound.max(min_time(0.0, -c.s_in * sh, c.s_out * sh, &l, true));
            }
        }
    }
    bound
}

/// A lower bound on the time a 1-D motion under `lim` takes over distance
/// `d` from speed `v0` to speed `v1`: with jerk unbounded, bang-bang
/// acceleration with a cruise at `vmax` when the distance allows it
/// (design §15); otherwise (a direction reversed, an overshoot needed) the
/// change of speed at `amax`. 0 when nothing is known (never too large).
fn min_time(d: f64, v0: f64, v1: f64, lim: &Limits, zero_accel: bool) -> f64 {
    let (vmax, amax) = (lim.max_velocity(), lim.max_acceleration());
    let change = libm::fabs(v1 - v0) / amax;
    let (lo, hi) = (v0.min(v1), v0.max(v1));
    let t = if !(d >= 0.0 && lo >= 0.0 && hi <= vmax && amax * d >= 0.5 * (hi * hi - lo * lo)) {
        change
    } else {
        let peak = libm::sqrt(amax * d + 0.5 * (v0 * v0 + v1 * v1));
        if peak <= vmax {
            (2.0 * peak - v0 - v1) / amax
        } else {
            (2.0 * vmax - v0 - v1) / amax
                + (d - (2.0 * vmax * vmax - v0 * v0 - v1 * v1) / (2.0 * amax)) / vmax
        }
    };
    // From zero acceleration to zero acceleration (every start-grid corner
    // and line end, design §14), a change of speed `Δv` takes at least
    // `Δv/amax + amax/jmax`, or `2·sqrt(Δv/jmax)` if it never reaches `amax`.
    let jmax = lim.max_jerk();
    let dv = libm::fabs(v1 - v0);
    let jerk = if dv * jmax >= amax * amax {
        dv / amax + amax / jmax
    } else {
        2.0 * libm::sqrt(dv / jmax)
    };
    let t = if zero_accel { t.max(jerk) } else { t };
    if t.is_finite() {
        t.max(0.0)
    } else {
        0.0
    }
}

/// How far a 1-D line motion moves past `[0, len]` (0 if it stays
/// inside), exact as design §14 checks its lines: each quintic piece's
/// extreme positions, at its ends and its velocity's roots
/// ([`line_range`]). Infinite where the motion has no profile or a NaN.
fn overshoot(m: &Motion, len: f64) -> f64 {
    let (lo, hi) = line_range(m);
    let out = (-lo).max(hi - len).max(0.0);
    if lo <= hi && !out.is_nan() {
        out
    } else {
        f64::INFINITY
    }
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
    /// The ring of pieces, in time order.
    ring: Ring,
    rule: Rule,
    period: f64,
    tick: u64,
    /// The way point before `last` (`None`: at rest, or stopped).
    prev: Option<[f64; MAX_AXES]>,
    /// The way point before `prev` (`None`: none since rest).
    before: Option<[f64; MAX_AXES]>,
    /// The dense run being extended (design §15), if any.
    dense: Option<dense::Run>,
    /// The longest dense segment ([`TUBE_STREAM_DENSE_CHORD`]).
    dense_chord: f64,
    /// The corner chosen at `prev` (stopped at the first way point).
    at_prev: Corner,
    /// Where the known motion ends at rest: the last way point received
    /// (or where a stop ends).
    last: [f64; MAX_AXES],
    stopping: bool,
    /// The largest `|coordinate|` per axis of the way points so far, the
    /// start included: the time-resolution rule's magnitudes (design §1).
    scale: [f64; MAX_AXES],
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
        let dense_chord = dense::dense_chord(limits, start.len());
        Ok(TubeStream {
            pieces,
            ring: Ring::default(),
            rule,
            period,
            tick: 0,
            prev: None,
            before: None,
            dense: None,
            dense_chord,
            at_prev: Corner::STOP,
            last,
            stopping: false,
            scale: last.map(libm::fabs),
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

    /// Way points ahead of the arm (each unfinished line, or span of a
    /// dense run, ends at or near one; none while stopping).
    pub fn queued(&self) -> usize {
        if self.stopping {
            return 0;
        }
        let now = self.time();
        (0..self.ring.len())
            .filter_map(|i| self.piece(i))
            .filter(|p| {
                matches!(p.kind, TubePieceKind::Line | TubePieceKind::Spline) && end(p) > now
            })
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
        (0..self.ring.len())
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
        self.ring.get(self.pieces.as_ref(), i)
    }

    fn piece_mut(&mut self, i: usize) -> Option<&mut TubePiece> {
        self.ring.get_mut(self.pieces.as_mut(), i)
    }

    fn last_piece(&self) -> Option<&TubePiece> {
        self.ring.last(self.pieces.as_ref())
    }

    /// Drops the pieces over by `t`, keeping the one that holds it: at a
    /// piece's end, the one that starts there (as [`Tube::at`] does).
    fn retire(&mut self, t: f64) {
        while self.piece(0).is_some_and(|p| end(p) <= t) {
            self.ring.pop_front(self.capacity());
        }
        if self.ring.len() == 0 {
            self.stopping = false;
        }
    }

    /// Appends a piece starting at `start` (the caller checked there is
    /// room).
    fn append(&mut self, mut piece: TubePiece, start: f64) {
        piece.start = start;
        self.ring.push(self.pieces.as_mut(), piece);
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
    /// the planner refuses (its error), or a push once the stream's clock
    /// has run past its horizon of 2^42 periods or more
    /// ([`Error::ClockHorizon`]), or a piece f64 cannot tell from its start
    /// time that loses more than the resolution of the coordinates
    /// ([`Error::OutOfRange`], design §1). On an error nothing changes.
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
        // The clock rule (design §1): what this push decides is played from
        // the next tick on, so only that tick must be inside the clock's
        // horizon; a far target is taken however far its motion ends.
        crate::resolution::check_clock(now, self.period)?;
        let room = self.capacity() - self.ring.len();
        let mut scale = self.scale;
        crate::resolution::grow_scale(&mut scale, point);
        let Some(line) = self.last_piece().copied() else {
            // At rest at `last`: one line from there, starting now.
            let mut buf = [0.0; 2 * MAX_AXES];
            fill(&mut buf, &[&self.last[d], point]);
            let piece = self.rule.rest_to_rest(buf.get(..2 * dim).unwrap_or(&[]))?;
            self.resolved(
                &scale,
                self.ring.len(),
                &[TubePiece {
                    start: now,
                    ..piece
                }],
            )?;
            self.scale = scale;
            self.append(piece, now);
            // From rest a dense segment starts a dense run at no cost: the
            // line is the run's first, along its segment.
            let mut w = [0.0; MAX_AXES];
            for (x, y) in w.iter_mut().zip(point) {
                *x = *y;
            }
            self.dense = (distance(&self.last, &w, dim) <= self.dense_chord)
                .then(|| dense::Run::new(&self.last, &w, dim));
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
        let mut w = [0.0; MAX_AXES];
        for (x, y) in w.iter_mut().zip(point) {
            *x = *y;
        }
        // A dense run (design §15) goes on where it can; where it cannot,
        // the plan stops at its last way point (its last line ends there
        // off the segment into it, which a corner could not take over).
        let mut ended = false;
        if let Some(run) = self.dense.take() {
            // An extension with a piece f64 cannot tell from its start time
            // is not taken (design §1): the push stops at the run's last
            // way point instead, and the rule decides that. Where it ends
            // is no concern of the clock's (checked at `now` above).
            let extension = self
                .extend_run(&run, &w, now)
                .filter(|(_, x)| !x.collapses());
            if let Some((next, x)) = extension {
                self.scale = scale;
                let outcome = self.apply(x);
                self.dense = Some(next);
                self.advance(point, Corner::STOP);
                return Ok(outcome);
            }
            // A run of one segment is still its line along it, which a
            // corner can take over.
            ended = !run.is_line();
        }
        let recent = self
            .before
            .map(|b| [b, prev, self.last, w])
            .filter(|pts| dense::is_dense(pts, self.dense_chord, dim));
        if ended || recent.is_some() {
            let mut buf = [0.0; 2 * MAX_AXES];
            fill(&mut buf, &[&self.last[d], point]);
            let piece = self.rule.rest_to_rest(buf.get(..2 * dim).unwrap_or(&[]))?;
            let t = self.last_piece().map_or(now, end);
            let corner = TubePiece {
                kind: TubePieceKind::Corner,
                origin: self.last,
                dim,
                corner: Corner::STOP,
                ..TubePiece::default()
            };
            let new = [
                TubePiece { start: t, ..corner },
                TubePiece { start: t, ..piece },
            ];
            self.resolved(&scale, self.ring.len(), &new)?;
            self.scale = scale;
            self.append(corner, t);
            self.append(piece, t);
            if recent.is_some() {
                self.dense = Some(dense::Run::new(&self.last, &w, dim));
            }
            self.advance(point, Corner::STOP);
            return Ok(PushOutcome::Stops);
        }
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
        let replaced = choice.line.map(|l| TubePiece {
            start: match from {
                Start::Planned => line.start,
                Start::State { t, .. } => t,
            },
            ..l
        });
        let t = replaced.as_ref().map_or(end(&line), end);
        let corner = TubePiece {
            start: t,
            ..choice.corner
        };
        let out = TubePiece {
            start: t + choice.corner.duration(),
            ..choice.out
        };
        // The time-resolution rule (design §1, §15) on the pieces this push
        // writes, before anything changes.
        let len = self.ring.len();
        match replaced {
            Some(l) => self.resolved(&scale, len - 1, &[l, corner, out])?,
            None => self.resolved(&scale, len, &[corner, out])?,
        }
        self.scale = scale;
        let outcome = match replaced {
            Some(l) => {
                if let Some(slot) = self.piece_mut(len - 1) {
                    *slot = l;
                }
                PushOutcome::Blended
            }
            None => PushOutcome::Stops,
        };
        self.append(corner, corner.start);
        self.append(out, out.start);
        self.advance(point, choice.corner.corner);
        Ok(outcome)
    }

    /// The time-resolution rule (design §1) on `new`, the pieces a push
    /// writes after the first `kept` pieces of the ring, under the
    /// magnitudes `scale`: `Err(OutOfRange)` where a piece f64 cannot tell
    /// from its start time loses more than the resolution. Where the motion
    /// ends is not the clock's concern (the push's clock rule is on its
    /// first tick: [`crate::resolution::check_clock`]).
    fn resolved(&self, scale: &[f64], kept: usize, new: &[TubePiece]) -> Result<(), Error> {
        let pieces = self.pieces.as_ref();
        let ring = &self.ring;
        crate::resolution::check_push(
            self.rule.dim,
            scale,
            |i| ring.get(pieces, i),
            kept,
            new,
            TubePiece::duration,
        )?;
        Ok(())
    }

    /// `point` is now the last way point, `corner` the one chosen at the
    /// way point before it.
    fn advance(&mut self, point: &[f64], corner: Corner) {
        self.before = self.prev;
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
        if self.ring.len() == 0 {
            return Ok(());
        }
        for i in 0..self.ring.len() {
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
            self.ring.truncate(i + 1);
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
        self.before = None;
        self.dense = None;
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
pub(super) fn distance(origin: &[f64; MAX_AXES], to: &[f64; MAX_AXES], dim: usize) -> f64 {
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
    let point = |i: usize| points.get(i * dim..(i + 1) * dim).unwrap_or(&[]);
    // The stream itself over the caller's storage, every way point pushed
    // before its first set-point: its ring starts at slot 0 and nothing
    // retires, so it holds line (or span), corner, line, … in the slots
    // of `plan_tube` (`2·n − 3`).
    let mut stream = TubeStream::new(&mut *storage, limits, 1.0, shape, tolerance, point(0))?;
    for i in 1..n {
        stream.push(point(i))?;
    }
    let storage: &'a [TubePiece] = storage;
    Tube::from_planned(points, dim, storage)
}
