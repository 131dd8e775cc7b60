//! Velocity control (design §9): from a start state `(p, v, a, j)` to a
//! velocity `v2` at zero acceleration, position free, as fast as the
//! limits allow. With `v2 = 0` it is the emergency stop.
//!
//! The plan is design §8's part 1 alone (the ramp `a1 → A → 0`, held at
//! `amax` when `A` saturates, or the ramp `a1 → 0` then the pulse
//! `0 → A → 0` when `a1` overshoots `v2`), after the same brake and
//! `smooth` jerk release; `A` is closed-form. For constant-jerk it is the
//! time-optimal velocity change, one jerk switch at most (Ruckig's
//! `src/ruckig/velocity_third_step1.cpp` with target acceleration 0). Its
//! durations are `[minimum, ∞)`: a longer prescribed duration is reached by
//! a cruise at `v2` after the change (the position is free, so nothing is
//! blocked).

use crate::anystate::{self, Solution};
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::quintic::State;
use crate::segment::{plan_any_with, Segment};
use crate::shape::Shape;
use crate::timed::Reachable;
use crate::tolerance::TIMED_DURATION_RELATIVE;
use libm::fabs;

/// Rejects non-finite inputs; the start jerk the shape keeps.
fn checked(start: &State, v2: f64, shape: Shape) -> Result<f64, Error> {
    for (value, field) in [
        (start.p, Field::StartPosition),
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

/// The velocity plan, with a cruise at `v2` making it last `duration` when
/// that is longer than the minimum (`None`: as fast as the limits allow).
fn plan(
    start: &State,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    duration: Option<f64>,
) -> Result<Segment, Error> {
    let j1 = checked(start, v2, shape)?;
    // The sine quintic's velocity overshoot (design §3): the any-state
    // planner keeps it inside vmax by using at most this speed, or the
    // zero-end-jerk variant for the last ramp of part 2, which velocity
    // control does not have; so its target speed is held to it.
    let data = shape.data();
    let a_max = shape.usable_max_acceleration(limits.max_acceleration());
    let v_usable = limits.max_velocity()
        - data.overshoot_v
            * (data.c * a_max * (a_max / limits.max_jerk())).min(2.0 * limits.max_velocity());
    if fabs(v2) > v_usable {
        return Err(Error::SpeedAboveLimit {
            field: Field::EndVelocity,
            value: v2,
            limit: v_usable,
        });
    }
    plan_any_with(start, j1, start.p, v2, limits, shape, &mut |pr| {
        let (mut plan, x) = anystate::velocity_plan(pr.data, &pr.request);
        let minimum = pr.t_prefix + plan.duration * pr.t_u;
        if let Some(t) = duration {
            if t < minimum * (1.0 - TIMED_DURATION_RELATIVE) {
                return Err(Error::DurationBelowMinimum { value: t, minimum });
            }
            let extra = (t - minimum) / pr.t_u;
            if extra > 0.0 {
                plan.t_cruise = extra;
                plan.duration += extra;
            }
        }
        let x = x + pr.request.v2 * plan.t_cruise;
        Ok((
            Solution {
                plan,
                iterations: 0,
            },
            pr.p_start + pr.distance(x),
        ))
    })
}

/// Velocity control: from `start` to velocity `v2` at zero acceleration,
/// as fast as the limits allow, the position free (design §9). `v2 = 0` is
/// the emergency stop. A start outside the limits is first braked into
/// them (design §8); `Smooth` releases a start jerk first.
///
/// ```
/// use jerkplan::{plan_velocity, Limits, Shape, State};
/// let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
/// // Stop from full speed while still accelerating.
/// let start = State { p: 0.0, v: 1.0, a: 1.0, j: 0.0 };
/// let stop = plan_velocity(&start, 0.0, &lim, Shape::ConstantJerk).unwrap();
/// let end = stop.at(stop.duration());
/// assert_eq!((end.v, end.a), (0.0, 0.0));
/// assert!(end.p > 0.0);
/// ```
pub fn plan_velocity(
    start: &State,
    v2: f64,
    limits: &Limits,
    shape: Shape,
) -> Result<Segment, Error> {
    plan(start, v2, limits, shape, None)
}

/// The durations a velocity-control plan can end at: `[minimum, ∞)`, never
/// blocked (the position is free).
///
/// ```
/// use jerkplan::{reachable_velocity_durations, Limits, Shape, State};
/// let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
/// let r = reachable_velocity_durations(&State::default(), 1.0, &lim, Shape::ConstantJerk).unwrap();
/// // 0 → 1 with amax = jmax = 1: ramp to amax (1 s), no hold, ramp down (1 s).
/// assert!((r.minimum - 2.0).abs() < 1e-12 && r.blocked.is_none());
/// ```
pub fn reachable_velocity_durations(
    start: &State,
    v2: f64,
    limits: &Limits,
    shape: Shape,
) -> Result<Reachable, Error> {
    let seg = plan(start, v2, limits, shape, None)?;
    Ok(Reachable {
        minimum: seg.duration(),
        blocked: None,
    })
}

/// Velocity control ending exactly at `duration` (design §9): the quickest
/// change to `v2`, then a cruise at `v2`. Below the minimum (by more than a
/// relative `TIMED_DURATION_RELATIVE`): [`Error::DurationBelowMinimum`].
///
/// ```
/// use jerkplan::{plan_velocity_timed, Limits, Shape, State};
/// let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
/// let seg = plan_velocity_timed(&State::default(), 0.5, &lim, Shape::Smooth, 4.0).unwrap();
/// assert_eq!(seg.duration(), 4.0);
/// assert_eq!(seg.at(4.0).v, 0.5);
/// ```
pub fn plan_velocity_timed(
    start: &State,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    duration: f64,
) -> Result<Segment, Error> {
    if !duration.is_finite() {
        return Err(Error::NotFinite {
            field: Field::Duration,
            value: duration,
        });
    }
    let mut seg = plan(start, v2, limits, shape, Some(duration))?;
    // Reached (to round-off: made exact), or the minimum for a duration
    // below it by round-off.
    let target = if fabs(seg.duration() - duration) <= TIMED_DURATION_RELATIVE * duration {
        duration
    } else {
        seg.duration()
    };
    seg.set_timed(duration, target);
    Ok(seg)
}
