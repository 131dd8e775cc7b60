//! A prescribed duration for one axis (design §9): the any-state segment of
//! design §8 stretched to end exactly at a given time `T`, by the shape's
//! own means — a lower cruise speed between the two velocity ramps — never
//! by scaling time (which would change the start state).
//!
//! Note for callers building on this module (the n-axis call): the names
//! are those of the issue's sketch — [`Reachable`] (`minimum`, `blocked`),
//! [`reachable_durations`], [`plan_segment_timed`]; a duration below the
//! minimum is [`Error::DurationBelowMinimum`] (code 19, field
//! [`crate::Field::Duration`]); a timed segment tells whether it was moved
//! to the next reachable duration by [`Segment::duration_moved`] (and
//! [`Segment::requested_duration`]).
//!
//! # Which durations a request can end at
//!
//! The family's plans with no cruise below `vmax` (the roots of design §8's
//! regime enumeration, the cruises at `±vmax`, the dip family) are, for
//! constant-jerk, Ruckig's step-1 profiles (`src/ruckig/position_third_step1.cpp`).
//! Ruckig counts those of its UDDU control signs only (at most three runs
//! of one jerk sign), and only the fastest for a zero target velocity
//! ("There is no blocked interval when vf==0 && af==0"); from their
//! durations, sorted and with duplicates merged, its rule
//! (`include/ruckig/block.hpp`, `Block::calculate_block`) gives the
//! reachable set `[t0, ∞)` minus:
//! - one plan: nothing;
//! - two: `(t0, t1)` (only `t0` itself and `[t1, ∞)` can be reached);
//! - three or more: `(t1, t2)` (the two slower plans bound the gap between
//!   the fast family and the slow one).
//!
//! A brake or a `smooth` jerk release before the plan (design §8) shifts
//! every duration by its own.
//!
//! # Reaching a duration
//!
//! [`plan_segment_timed`] takes `T' = next_reachable(T)`. If a plan of the
//! family already lasts `T'` it is used; if the plan at rest at its
//! junction has done the whole distance, it waits there. Otherwise the plan
//! cruises at a junction speed `v_p` below `vmax`: part 1 to `v_p`, a
//! cruise of `(D − S(v_p))/v_p`, part 2 (design §8's parts); its duration
//! `T(v_p)` is continuous on every interval between the family's junction
//! speeds, `0` and `±vmax` where the cruise is not negative, and grows
//! without bound towards `v_p = 0`. Each such interval is cut into
//! [`TIMED_SUBDIVISIONS`] pieces; where `T(v_p) − T'` (+∞ where the cruise
//! would be negative) changes sign it is bisected, at most
//! [`TIMED_MAX_ITERATIONS`] halvings, until the duration is within
//! [`TIMED_DURATION_RELATIVE`] of `T'` (or its error is round-off of the
//! plan's distance, see [`bisect`]); then the duration is made exactly
//! `T'`. Should no interval reach `T'` (Ruckig's step 2 also lowers the
//! jerk and acceleration plateaus: its `jMax`-reduced and
//! `time_acc0`/`time_acc1` profiles), a slower ramp is sought: the
//! time-optimal plan under a lower jerk limit `λ·jmax`, then under a lower
//! acceleration limit `μ·amax` (jerk kept), whose duration is `T'`; it
//! grows as the factor falls, so the factor is bracketed by halvings down
//! to the lowest that still holds the start and bisected (at most
//! [`TIMED_MAX_ITERATIONS`] each). The jerk only for starts that need no
//! brake under the lower jerk (a brake at a lower jerk would swing further
//! beyond the limits) and no `smooth` start jerk; the acceleration for
//! starts inside the true limits without a start jerk, or wherever the
//! brake and jerk release before the plan are those of the true limits.
//! Its plans keep the true limits and the start state. Bounded work: at
//! most `(MAX_CANDIDATES + 2)·TIMED_SUBDIVISIONS` bisections of at most 128
//! halvings, each one plan evaluation, then per slower ramp at most 256
//! steps (128 to bracket, 128 to bisect), each one any-state solve, and
//! one timed attempt (design §9). Should none reach `T'` (measured at
//! 1, 3 and 1 in 43,000 prescribed durations for constant-jerk, sine
//! and smooth, design §9), the next slower plan of the family is taken and
//! the segment says it moved; with none slower, the request is out of
//! range.

use crate::anystate::{self, Plan, Request, Solution, MAX_CANDIDATES};
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::quintic::State;
use crate::segment::{plan_any_with, Prepared, Segment};
use crate::shape::{Shape, ShapeData};
use crate::tolerance::{
    ANYSTATE_ACCEPT_RELATIVE, CANDIDATE_SAME_RELATIVE, TIMED_DURATION_RELATIVE,
    TIMED_MAX_ITERATIONS, TIMED_SUBDIVISIONS,
};
use libm::fabs;

/// The durations a 1-D any-state request can end at: `[minimum, ∞)` minus
/// at most one open interval `(lo, hi)` (Ruckig's "blocked intervals",
/// design §9). Both ends of the blocked interval are reachable.
///
/// ```
/// use jerkplan::{reachable_durations, Limits, Shape, State};
/// let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
/// // Rest to rest: every duration from the minimum on.
/// let r = reachable_durations(&State::default(), 1.0, 0.0, &lim, Shape::ConstantJerk).unwrap();
/// assert!(r.blocked.is_none());
/// assert_eq!(r.next_reachable(10.0), 10.0);
/// assert_eq!(r.next_reachable(0.0), r.minimum);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reachable {
    /// The shortest duration (the time-optimal plan's, design §8).
    pub minimum: f64,
    /// Durations strictly between these two cannot be reached.
    pub blocked: Option<(f64, f64)>,
}

impl Reachable {
    /// The smallest reachable duration at or above `t`: `t` itself if it is
    /// reachable, the minimum below it (or for a NaN `t`), the blocked
    /// interval's upper end inside it.
    ///
    /// ```
    /// use jerkplan::timed::Reachable;
    /// let r = Reachable { minimum: 1.0, blocked: Some((2.0, 3.0)) };
    /// assert_eq!(r.next_reachable(0.5), 1.0);
    /// assert_eq!(r.next_reachable(1.5), 1.5);
    /// assert_eq!(r.next_reachable(2.5), 3.0);
    /// assert_eq!(r.next_reachable(2.0), 2.0);
    /// ```
    pub fn next_reachable(&self, t: f64) -> f64 {
        if !(t > self.minimum) {
            return self.minimum;
        }
        match self.blocked {
            Some((lo, hi)) if t > lo && t < hi => hi,
            _ => t,
        }
    }

    /// Whether a plan can end at exactly `t`.
    ///
    /// ```
    /// use jerkplan::timed::Reachable;
    /// let r = Reachable { minimum: 1.0, blocked: Some((2.0, 3.0)) };
    /// assert!(r.contains(1.0) && r.contains(3.0) && !r.contains(2.5) && !r.contains(0.5));
    /// ```
    pub fn contains(&self, t: f64) -> bool {
        t >= self.minimum && self.next_reachable(t) == t
    }

    /// The reachable set of a list of the family's plan durations, sorted
    /// ascending and distinct (module docs, Ruckig's `calculate_block`).
    fn of_durations(durations: &[f64]) -> Option<Reachable> {
        let (&t0, rest) = durations.split_first()?;
        let blocked = match rest {
            [] => None,
            [t1] => Some((t0, *t1)),
            [t1, t2, ..] => Some((*t1, *t2)),
        };
        Some(Reachable {
            minimum: t0,
            blocked,
        })
    }
}

/// Rejects non-finite inputs as `plan_segment_from` does, and returns the
/// start jerk the shape keeps (only `Smooth` starts from it).
fn checked(start: &State, p2: f64, v2: f64, shape: Shape) -> Result<f64, Error> {
    for (value, field) in [
        (start.p, Field::StartPosition),
        (p2, Field::EndPosition),
        (start.v, Field::StartVelocity),
        (v2, Field::EndVelocity),
        (start.a, Field::StartAcceleration),
        (start.j, Field::StartJerk),
    ] {
        if !value.is_finite() {
            return Err(Error::NotFinite { field, value });
        }
    }
    Ok(if shape == Shape::Smooth { start.j } else { 0.0 })
}

/// The family's plans (normalised) and the reachable set in the user's
/// units.
fn family(pr: &Prepared) -> Result<([Plan; MAX_CANDIDATES], usize, u32, Reachable), Error> {
    let mut plans = [Plan::default(); MAX_CANDIDATES];
    let (n, iterations) =
        anystate::candidates(pr.data, &pr.request, CANDIDATE_SAME_RELATIVE, &mut plans);
    // Ruckig's step 1 counts the profiles of its UDDU control signs only
    // (`position_third_step1.cpp`: every `check<ControlSigns::UDDU, ...>`),
    // so the blocked interval is taken over those; with a target velocity
    // of zero it returns after the first profile: "There is no blocked
    // interval when vf==0 && af==0".
    let mut durations = [0.0; MAX_CANDIDATES];
    let mut m = 0;
    for p in plans.iter().take(n) {
        if pr.request.v2 == 0.0 && m == 1 {
            break;
        }
        // The fastest is Ruckig's minimum whatever its signs (a phase of
        // round-off length may add a run).
        if m == 0 || jerk_runs(&pr.request, p) <= 3 {
            if let Some(d) = durations.get_mut(m) {
                *d = pr.t_prefix + p.duration * pr.t_u;
                m += 1;
            }
        }
    }
    let reachable =
        Reachable::of_durations(durations.get(..m).unwrap_or(&[])).ok_or(Error::OutOfRange)?;
    Ok((plans, n, iterations, reachable))
}

/// How many runs of one jerk sign a plan of the family has (ramps up and
/// down of design §8's parts; a ramp `a → b` has the sign of `b − a`):
/// Ruckig's UDDU profiles (jerk `+, −, −, +` or its mirror) have at most
/// three, the UDUD ones (`+, −, +, −`) four.
fn jerk_runs(r: &Request, p: &Plan) -> usize {
    let mut signs = [0.0f64; 6];
    let mut k = 0;
    let mut push = |from: f64, to: f64| {
        if to != from {
            if let Some(s) = signs.get_mut(k) {
                *s = if to > from { 1.0 } else { -1.0 };
                k += 1;
            }
        }
    };
    if p.dip {
        let sg = if r.a1 > 0.0 { 1.0 } else { -1.0 };
        push(r.a1, sg * p.a3);
        push(sg * p.a3, sg * p.alpha1);
        push(sg * p.alpha1, 0.0);
    } else {
        let peak1 = p.s1 * p.alpha1;
        if p.s1 * r.a1 <= 0.0 {
            push(r.a1, 0.0);
            push(0.0, peak1);
        } else if r.a1 == peak1 && fabs(peak1) == 1.0 {
            // A start exactly on the plateau (`|a1| = amax`, normalised
            // 1): the ramp `a1 → peak` has no length, but it is the limit
            // of the ramp away from zero that every start just inside it
            // has, and so its run (Ruckig counts it: no blocked interval
            // there, as for `|a1| = amax·(1 − 1e-12)`; design §9).
            push(0.0, peak1);
        } else {
            push(r.a1, peak1);
        }
        push(peak1, 0.0);
        let peak2 = p.s2 * p.alpha2;
        push(0.0, peak2);
        push(peak2, 0.0);
    }
    let signs = signs.get(..k).unwrap_or(&[]);
    1 + signs.windows(2).filter(|w| w.first() != w.get(1)).count()
}

/// The durations `plan_segment_timed` can end at for this request: the
/// minimum (the time-optimal plan of design §8's any-state family) and the
/// blocked interval, if one (design §9). For `ConstantJerk` both equal
/// Ruckig's (same start state, target acceleration 0).
///
/// ```
/// use jerkplan::{reachable_durations, Limits, Shape, State};
/// let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
/// // Fast towards a target just ahead: stop past it and come back, or ...
/// let start = State { p: 0.0, v: 1.0, a: 0.0, j: 0.0 };
/// let r = reachable_durations(&start, 0.9, 0.0, &lim, Shape::ConstantJerk).unwrap();
/// assert!(r.minimum > 0.0 && r.contains(r.minimum));
/// ```
pub fn reachable_durations(
    start: &State,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
) -> Result<Reachable, Error> {
    let family = family_reachable(start, p2, v2, limits, shape)?;
    Ok(match sine_cruise(start, p2, v2, limits, shape, &family) {
        Some(top) => with_cruise(top.duration(), &family),
        None => family,
    })
}

/// The `Sine` start above its usable speed that the time-optimal plan lets
/// keep its speed (`plan_segment_from`, design §8): that plan, when it is
/// faster than the family's (braked) minimum. Only that one duration is
/// added: a longer plan from such a start brakes as the family does.
fn sine_cruise(
    start: &State,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    family: &Reachable,
) -> Option<Segment> {
    if shape != Shape::Sine {
        return None;
    }
    let seg = crate::segment::plan_segment_from(start, p2, v2, limits, shape).ok()?;
    (seg.duration() < family.minimum * (1.0 - TIMED_DURATION_RELATIVE)).then_some(seg)
}

/// The reachable set with the cruise plan's duration `d` below the family's
/// minimum: `d`, then the family's durations, so `(d, minimum)` is blocked.
/// A family that has a blocked interval of its own keeps it (one interval
/// only, `Reachable`); `d` is then still planned when asked for exactly.
fn with_cruise(d: f64, family: &Reachable) -> Reachable {
    match family.blocked {
        None => Reachable {
            minimum: d,
            blocked: Some((d, family.minimum)),
        },
        Some(_) => *family,
    }
}

/// [`reachable_durations`] of the family alone (no cruise plan).
fn family_reachable(
    start: &State,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
) -> Result<Reachable, Error> {
    let j1 = checked(start, p2, v2, shape)?;
    let mut found = None;
    plan_any_with(start, j1, p2, v2, limits, shape, &mut |pr| {
        let (plans, n, iterations, reachable) = family(pr)?;
        found = Some(reachable);
        let plan = *plans
            .get(..n)
            .and_then(|p| p.first())
            .ok_or(Error::OutOfRange)?;
        Ok((Solution { plan, iterations }, p2))
    })?;
    found.ok_or(Error::OutOfRange)
}

/// Plans from `start` to `(p2, v2)` at zero end acceleration, ending exactly
/// at `next_reachable(duration)` of [`reachable_durations`] (design §9):
/// `duration` itself unless it falls in the blocked interval, then that
/// interval's end (the segment says so: [`Segment::duration_moved`]). A
/// duration below the minimum is [`Error::DurationBelowMinimum`] (one below
/// it by at most a relative `TIMED_DURATION_RELATIVE` is the minimum:
/// round-off of a caller's own arithmetic). The start state is kept exactly,
/// the end state is exact and the limits hold: the duration is reached by a
/// lower cruise speed between the ramps, never by scaling time.
///
/// ```
/// use jerkplan::{plan_segment_timed, Limits, Shape, State};
/// let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
/// let start = State { p: 0.0, v: 0.5, a: 1.0, j: 0.0 };
/// let seg = plan_segment_timed(&start, 2.0, 0.0, &lim, Shape::Sine, 8.0).unwrap();
/// assert_eq!(seg.duration(), 8.0);
/// let end = seg.at(8.0);
/// assert_eq!((end.p, end.v, end.a), (2.0, 0.0, 0.0));
/// assert_eq!(seg.at(0.0).a, 1.0);
/// ```
pub fn plan_segment_timed(
    start: &State,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    duration: f64,
) -> Result<Segment, Error> {
    checked(start, p2, v2, shape)?;
    if !duration.is_finite() {
        return Err(Error::NotFinite {
            field: Field::Duration,
            value: duration,
        });
    }
    if shape == Shape::Sine {
        // The cruise plan of a Sine start above its usable speed
        // (`sine_cruise`): its own duration, or the family's minimum for a
        // duration between the two.
        let family = family_reachable(start, p2, v2, limits, shape)?;
        if let Some(mut top) = sine_cruise(start, p2, v2, limits, shape, &family) {
            let d = top.duration();
            if duration < d * (1.0 - TIMED_DURATION_RELATIVE) {
                return Err(Error::DurationBelowMinimum {
                    value: duration,
                    minimum: d,
                });
            }
            // Above `d` is the blocked interval (`with_cruise`), so only up
            // to `d` itself (below it by round-off: the minimum, moved).
            if duration <= d {
                top.set_timed(duration, d);
                return Ok(top);
            }
            if family.blocked.is_none() && duration < family.minimum {
                let mut seg = family_timed(start, p2, v2, limits, shape, family.minimum)?;
                let end = seg.duration();
                seg.set_timed(duration, end);
                return Ok(seg);
            }
        }
    }
    family_timed(start, p2, v2, limits, shape, duration)
}

/// [`plan_segment_timed`] over the family's plans (no cruise plan).
fn family_timed(
    start: &State,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    duration: f64,
) -> Result<Segment, Error> {
    let j1 = checked(start, p2, v2, shape)?;
    let first = match attempt(start, j1, p2, v2, limits, shape, duration, None) {
        Ok((mut seg, target, true)) => {
            seg.set_timed(duration, target);
            return Ok(seg);
        }
        Ok(found) => Some(found),
        // No plan at all of the family (module docs): tried below too.
        Err(Error::OutOfRange) => None,
        Err(e) => return Err(e),
    };
    // Slower ramps (what Ruckig's step 2 lowers, its `jMax`-reduced and
    // `time_acc0`/`time_acc1` profiles): the time-optimal duration grows
    // as a limit falls, so a bisection on its factor finds the limit whose
    // fastest plan lasts `T'`; that plan keeps the true limits (design §9).
    // First the jerk `λ·jmax`, then the acceleration `μ·amax` (jerk kept:
    // a plateau below amax at full jerk, Ruckig's `time_acc0`).
    let wanted = family_reachable(start, p2, v2, limits, shape)?.next_reachable(duration);
    let lower_jerk = |lambda: f64| {
        Limits::new(
            limits.max_velocity(),
            limits.max_acceleration(),
            lambda * limits.max_jerk(),
        )
        .ok()
    };
    let lower_acceleration = |mu: f64| {
        Limits::new(
            limits.max_velocity(),
            mu * limits.max_acceleration(),
            limits.max_jerk(),
        )
        .ok()
    };
    // The lowest acceleration factor whose usable acceleration still holds
    // the start's (a few ulps up from the quotient: its round-off).
    let mut mu_floor = fabs(start.a) * (1.0 + shape.data().overshoot_a) / limits.max_acceleration();
    for _ in 0..4 {
        if shape.usable_max_acceleration(mu_floor * limits.max_acceleration()) >= fabs(start.a) {
            break;
        }
        mu_floor = next_up(mu_floor);
    }
    // The lowest jerk factor that needs no brake (design §8's test
    // `|v + c·a·|a|/(2·λ·jmax)| ≤ v_usable`, solved for `λ`).
    let v_usable = shape.usable_max_velocity(limits);
    let toward = if start.a < 0.0 { -start.v } else { start.v };
    let room = v_usable - toward;
    let mut lambda_floor = if start.a == 0.0 {
        0.0
    } else if room > 0.0 {
        shape.data().c * start.a * start.a / (2.0 * limits.max_jerk() * room)
    } else {
        1.0
    };
    for _ in 0..4 {
        let j = lambda_floor * limits.max_jerk();
        if start.a == 0.0
            || fabs(start.v + shape.data().c * start.a * fabs(start.a) / (2.0 * j)) <= v_usable
        {
            break;
        }
        lambda_floor = next_up(lambda_floor);
    }
    // A lower jerk only for starts that need no brake under it (a brake
    // at a lower jerk would swing further beyond the limits than the
    // quickest one, design §8) and no `smooth` start jerk.
    let c = shape.data().c;
    let no_brake = |low: &Limits| {
        let j = low.max_jerk();
        fabs(start.a) <= shape.usable_max_acceleration(low.max_acceleration())
            && fabs(start.v) <= v_usable
            && fabs(start.v + c * start.a * fabs(start.a) / (2.0 * j)) <= v_usable
            && start.j == 0.0
    };
    // A lower acceleration (jerk kept) wherever the start's brake and jerk
    // release (design §8) are the very ones of the true limits (none, or a
    // brake that never reaches `μ·amax`): the plan then starts as the
    // quickest does and keeps the lower limit after.
    // Or for a start inside the true limits as the constant-jerk brake
    // sees them, without a start jerk: any brake under the lower
    // acceleration (at full jerk) then first lowers `|a|`, so the speed
    // rises by at most `a1²/(2·jmax)` as in the quickest brake, and stays
    // within `vmax` (a `sine` start at `vmax`, above its usable speed).
    let inside_true = start.j == 0.0
        && fabs(start.v) <= limits.max_velocity()
        && fabs(start.a) <= limits.max_acceleration()
        && fabs(start.v + start.a * fabs(start.a) / (2.0 * limits.max_jerk()))
            <= limits.max_velocity();
    let true_prefix = prefix(start, j1, p2, v2, limits, shape);
    let same_brake = |low: &Limits| {
        inside_true
            || (true_prefix.is_some() && prefix(start, j1, p2, v2, low, shape) == true_prefix)
    };
    for (lower, admissible, floor) in [
        (
            &lower_jerk as &dyn Fn(f64) -> Option<Limits>,
            &no_brake as &dyn Fn(&Limits) -> bool,
            lambda_floor,
        ),
        (&lower_acceleration, &same_brake, mu_floor),
    ] {
        if let Some((mut seg, target)) = slower_ramp(
            start, j1, p2, v2, shape, duration, wanted, lower, admissible, floor,
        ) {
            seg.set_timed(duration, target);
            return Ok(seg);
        }
    }
    let (mut seg, target, _) = first.ok_or(Error::OutOfRange)?;
    seg.set_timed(duration, target);
    Ok(seg)
}

/// The next double above a non-negative finite `x` (`f64::next_up` is newer
/// than the crate's MSRV); any other `x` is returned as it is.
fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        // Either zero (−0.0's bits would step below it).
        f64::from_bits(1)
    } else if (0.0..f64::INFINITY).contains(&x) {
        f64::from_bits(x.to_bits() + 1)
    } else {
        x
    }
}

/// The brake and jerk release design §8 puts before the plan under
/// `limits`: their duration and the position they end at (`None` when
/// nothing is planned).
fn prefix(
    start: &State,
    j1: f64,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
) -> Option<(f64, f64)> {
    let mut found = None;
    let _ = plan_any_with(start, j1, p2, v2, limits, shape, &mut |pr| {
        found = Some((pr.t_prefix, pr.p_start));
        // Only the prefix is wanted: stop before the plan is built.
        Err(Error::OutOfRange)
    });
    found
}

/// The time-optimal plan under the lowered limits `lower(f)` (a factor
/// `f` in `(0, 1]` of one limit) that lasts `wanted`, and the duration it
/// ends at: `f` is bracketed by halvings from 1 down to `floor` and
/// bisected, at most [`TIMED_MAX_ITERATIONS`] steps each, one any-state
/// solve per step, then one timed attempt. Only limits the caller finds
/// `admissible` for this start (design §9: no brake that would leave the
/// true limits) are planned with; `None` when no factor reaches `wanted`.
#[allow(clippy::too_many_arguments)]
fn slower_ramp(
    start: &State,
    j1: f64,
    p2: f64,
    v2: f64,
    shape: Shape,
    duration: f64,
    wanted: f64,
    lower: &dyn Fn(f64) -> Option<Limits>,
    admissible: &dyn Fn(&Limits) -> bool,
    floor: f64,
) -> Option<(Segment, f64)> {
    let minimum_at = |f: f64| -> Option<(f64, Limits)> {
        let low = lower(f)?;
        if !admissible(&low) {
            return None;
        }
        let r = family_reachable(start, p2, v2, &low, shape).ok()?;
        Some((r.minimum, low))
    };
    // Halvings down to `floor` (the factor that still holds the start),
    // which is tried last.
    let (mut fast, mut slow) = (1.0f64, 0.5f64.max(floor));
    let mut bracketed = false;
    for _ in 0..TIMED_MAX_ITERATIONS {
        if !(slow < fast) {
            break;
        }
        match minimum_at(slow) {
            Some((t, _)) if t >= wanted => {
                bracketed = true;
                break;
            }
            Some(_) if slow > floor => {
                fast = slow;
                slow = (0.5 * slow).max(floor);
            }
            _ => break,
        }
    }
    if !bracketed {
        return None;
    }
    for _ in 0..TIMED_MAX_ITERATIONS {
        let mid = 0.5 * (fast + slow);
        let (t, low) = minimum_at(mid)?;
        if fabs(t - wanted) <= TIMED_DURATION_RELATIVE * wanted {
            return match attempt(start, j1, p2, v2, &low, shape, duration, Some(wanted)) {
                Ok((seg, target, true)) => Some((seg, target)),
                _ => None,
            };
        }
        if !(mid < fast && mid > slow) {
            return None;
        }
        if t < wanted {
            fast = mid;
        } else {
            slow = mid;
        }
    }
    None
}

/// One search of [`plan_segment_timed`] under `limits`: the plan, the
/// duration it ends at, and whether that is the one asked for (`wanted`,
/// or `next_reachable(duration)` of this family when `None`).
#[allow(clippy::too_many_arguments)]
fn attempt(
    start: &State,
    j1: f64,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    duration: f64,
    wanted: Option<f64>,
) -> Result<(Segment, f64, bool), Error> {
    let mut target = duration;
    let mut exact = false;
    let seg = plan_any_with(start, j1, p2, v2, limits, shape, &mut |pr| {
        let (plans, n, iterations, reachable) = family(pr)?;
        if wanted.is_none() && duration < reachable.minimum * (1.0 - TIMED_DURATION_RELATIVE) {
            return Err(Error::DurationBelowMinimum {
                value: duration,
                minimum: reachable.minimum,
            });
        }
        target = wanted.unwrap_or_else(|| reachable.next_reachable(duration));
        let plans = plans.get(..n).unwrap_or(&[]);
        let tau = (target - pr.t_prefix) / pr.t_u;
        if !tau.is_finite() || !(tau >= 0.0) {
            return Err(Error::OutOfRange);
        }
        let (plan, it, found) =
            timed_plan(pr.data, &pr.request, plans, tau).ok_or(Error::OutOfRange)?;
        exact = found;
        if !found {
            // Fallback of the module docs: the plan's own duration.
            target = pr.t_prefix + plan.duration * pr.t_u;
        }
        Ok((
            Solution {
                plan,
                iterations: iterations + it,
            },
            p2,
        ))
    })?;
    Ok((seg, target, exact))
}

/// The normalised plan lasting `tau` (module docs), the iterations, and
/// `true`; or the fastest plan of `plans` slower than `tau` and `false`
/// when no cruise reaches it.
fn timed_plan(
    data: &ShapeData,
    r: &Request,
    plans: &[Plan],
    tau: f64,
) -> Option<(Plan, u32, bool)> {
    let close = |d: f64| fabs(d - tau) <= TIMED_DURATION_RELATIVE * tau;
    if let Some(p) = plans.iter().find(|p| close(p.duration)) {
        return Some((*p, 0, true));
    }
    // The distance round-off a plan is accepted with (design §8), for a
    // distance error `x`.
    let within = |x: f64, p: &Plan| {
        let scale = fabs(r.d)
            + p.duration * (fabs(r.v1) + fabs(r.v2) + fabs(p.v_p) + fabs(r.a1) * p.duration);
        fabs(x) <= ANYSTATE_ACCEPT_RELATIVE * scale + r.d_round
    };
    // The plan that comes to rest at its junction having done the whole
    // distance (S(0) = D) may wait there as long as it likes.
    let (rest, x_rest) = anystate::plan_at_speed(data, r, 0.0);
    if rest.duration < tau && within(x_rest - r.d, &rest) {
        let mut q = rest;
        q.t_cruise = tau - rest.duration;
        q.duration = tau;
        return Some((q, 0, true));
    }
    // The junction speeds bounding the intervals of the cruise family.
    let vm = r.v_max;
    let mut knots = [0.0; MAX_CANDIDATES + 3];
    let mut k = 0;
    for v in [-vm, 0.0, vm]
        .into_iter()
        .chain(plans.iter().filter(|p| !p.dip).map(|p| p.v_p))
    {
        if let Some(s) = knots.get_mut(k) {
            *s = v.clamp(-vm, vm);
            k += 1;
        }
    }
    let knots = knots.get_mut(..k).unwrap_or(&mut []);
    knots.sort_unstable_by(f64::total_cmp);
    // Residual T(v_p) − tau of the cruise family, +inf where the cruise
    // would be negative (not a plan) or at v_p = 0 (an infinite cruise).
    let residual = |v: f64| -> (f64, Plan) {
        let p = anystate::cruise_plan(data, r, v);
        if v == 0.0 || !(p.t_cruise >= 0.0) || !p.duration.is_finite() {
            (f64::INFINITY, p)
        } else {
            (p.duration - tau, p)
        }
    };
    // A duration error `f` whose cruise covers `|f·v_p|` within the
    // distance round-off is no error: the distance itself is not known
    // better (a reversal whose ramps travel 1e19 times the distance). The
    // duration is then made exact in the cruise.
    let accepted = |f: f64, p: &Plan| within(f * p.v_p, p);
    let mut iterations = 0u32;
    for w in knots.windows(2) {
        let &[lo, hi] = w else {
            continue;
        };
        if !(hi > lo) {
            continue;
        }
        // Not only where the cruise is positive at the interval's middle:
        // a root of `S(v_p) = D` the enumeration missed (a plan slower than
        // the minimum, at round-off of a much larger scale) bounds a valid
        // part inside the interval; the invalid part's +inf residual keeps
        // the bisection on the valid side of a sign change.
        // Scan the interval for a sign change of the residual (ends
        // included: a root's residual is its duration's, a cruise's free
        // end at 0 is +inf).
        let at = |i: usize| lo + (hi - lo) * (i as f64) / (TIMED_SUBDIVISIONS as f64);
        let end_value = |v: f64| {
            if v == 0.0 {
                f64::INFINITY
            } else {
                let p = anystate::cruise_plan(data, r, v);
                p.duration.max(p.duration - p.t_cruise) - tau
            }
        };
        let mut a = lo;
        let mut fa = end_value(lo);
        for i in 1..=TIMED_SUBDIVISIONS {
            let b = if i == TIMED_SUBDIVISIONS { hi } else { at(i) };
            let fb = if i == TIMED_SUBDIVISIONS {
                end_value(hi)
            } else {
                residual(b).0
            };
            if (fa < 0.0) != (fb < 0.0) {
                let (p, it) = bisect(&residual, &accepted, a, b, fa < 0.0, tau);
                iterations += it;
                if let Some(p) = p {
                    return Some((p, iterations, true));
                }
            }
            a = b;
            fa = fb;
        }
    }
    plans
        .iter()
        .filter(|p| p.duration > tau)
        .min_by(|a, b| a.duration.total_cmp(&b.duration))
        .map(|p| (*p, iterations, false))
}

/// Bisection of `residual` on `[a, b]` where it is negative at `a` exactly
/// when `neg_at_a` (and not at `b`), at most [`TIMED_MAX_ITERATIONS`]
/// halvings; the plan once its duration is within
/// [`TIMED_DURATION_RELATIVE`] of `tau`, or, when the bracket collapses
/// first, the best plan if the rest of its duration error is round-off of
/// its distance (`accepted`).
fn bisect(
    residual: &dyn Fn(f64) -> (f64, Plan),
    accepted: &dyn Fn(f64, &Plan) -> bool,
    mut a: f64,
    mut b: f64,
    neg_at_a: bool,
    tau: f64,
) -> (Option<Plan>, u32) {
    let mut it = 0;
    let mut best: Option<(f64, Plan)> = None;
    while it < TIMED_MAX_ITERATIONS {
        it += 1;
        let m = 0.5 * (a + b);
        let (f, p) = residual(m);
        if fabs(f) <= TIMED_DURATION_RELATIVE * tau {
            return (Some(p), it);
        }
        if f.is_finite() && best.is_none_or(|(g, _)| fabs(f) < fabs(g)) {
            best = Some((f, p));
        }
        if !(m > a.min(b) && m < a.max(b)) {
            break;
        }
        if (f < 0.0) == neg_at_a {
            a = m;
        } else {
            b = m;
        }
    }
    (best.filter(|(f, p)| accepted(*f, p)).map(|(_, p)| p), it)
}
