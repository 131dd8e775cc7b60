//! Where a re-plan starts: the stream's paths in absolute time ([`Plan`]),
//! and what a re-plan carries over from the path being executed (the
//! rotation in progress, the planned orientations). The restart points
//! themselves are queries on the planned path
//! ([`crate::path::Restart`]).

use super::config::quaternion_at;
use super::{OrientationWindow, Stream, StreamBuffers};
use crate::limits::Limits;
use crate::orientation::RotationPlan;
use crate::path::{Path, Restart, WaypointPlan};
use crate::sampling::is_end;
use crate::shape::Shape;

/// One path of the stream: which window, how many way points, when it
/// starts (absolute time) and its speed there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Plan {
    pub(super) window: usize,
    pub(super) n: usize,
    /// Start time as `k0·period + offset`, `0 ≤ offset < period`: path-local
    /// times are then small differences, exact to their own ulps however
    /// long the stream has run (an absolute f64 time would carry errors of
    /// 1e-12 s after a few hours).
    pub(super) k0: u64,
    pub(super) offset: f64,
    /// Motion end (translation, or a rotation outlasting it).
    pub(super) duration: f64,
    pub(super) start_speed: f64,
    /// Acceleration along the first line at the start: zero but for a stop
    /// planned from the next tick on a line (issue 8).
    pub(super) start_accel: f64,
    /// Jerk along the first line at the start (a push's re-plan from a
    /// tick: the arm's).
    pub(super) start_jerk: f64,
    /// Section 0's rotation was carried over from the previous path.
    pub(super) carried: bool,
}

impl Plan {
    /// Path-local time of tick `k`.
    pub(super) fn local(&self, k: u64, dt: f64) -> f64 {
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
    pub(super) fn over(&self, k: u64, dt: f64) -> bool {
        is_end(self.local(k, dt), self.duration, dt)
    }

    /// `(k0, offset)` of the instant `tau` after this path's start.
    pub(super) fn later(&self, tau: f64, dt: f64) -> (u64, f64) {
        let total = self.offset + tau.max(0.0);
        let whole = libm::floor(total / dt);
        let offset = (total - whole * dt).clamp(0.0, dt);
        (self.k0.saturating_add(whole as u64), offset)
    }
}

/// The rotation in progress at a restart on a line (section `r.next − 1`),
/// re-timed to start relative to the new path; `None` at a way point (the
/// rotation is at rest there) and for a section without rotation (nothing
/// to carry, and no pin needed).
pub(super) fn carried_rotation(o: &OrientationWindow<'_>, r: &Restart) -> Option<RotationPlan> {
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

/// The rotation in progress at path-local time `tau` of a path with the
/// orientation storage `o` (`n` way points), as a stop finishes it (design
/// §5, "Stopping with orientations"): the section holding `tau` (the last
/// one started at or before it: before a blend's middle the section into
/// the corner, after it the next one, already begun) completed to its end
/// orientation ([`RotationPlan::finish_from`], starting at `tau`), and that
/// end orientation, where the arm then rests (the next way point's of the
/// section; also when nothing rotates at `tau`, as
/// [`Path::orientation_at`] has it).
pub(super) fn rotation_at(
    o: &OrientationWindow<'_>,
    n: usize,
    tau: f64,
    limits: &Limits,
    shape: Shape,
) -> Option<(Option<RotationPlan>, [f64; 4])> {
    let rots = o.rotations.get(..n)?;
    // Linear in the window: bounded by its capacity.
    let i = (0..n.saturating_sub(1))
        .rev()
        .find(|&i| rots.get(i).is_some_and(|r| r.t0 <= tau))
        .unwrap_or(0);
    let r = rots.get(i)?;
    let finish = r.finish_from(tau - r.t0, limits, shape);
    Some((finish, planned_quaternion(o, i + 1)))
}

/// Way point `k`'s orientation as the planned path has it (normalised and
/// sign-aligned with its predecessors, so q never flips sign across a
/// re-plan); the pushed quaternion if the slot was never planned.
pub(super) fn planned_quaternion(o: &OrientationWindow<'_>, k: usize) -> [f64; 4] {
    o.rotations
        .get(k)
        .map_or(quaternion_at(o.quaternions, k), |x| x.start())
}

/// `f` of the planned path `plan` of the stream's storage (`None` for a
/// path of one way point, at rest: it has no restart).
pub(super) fn query<B: StreamBuffers, T>(
    buf: &mut B,
    plan: &Plan,
    f: impl FnOnce(&Path<'_>) -> Option<T>,
) -> Option<T> {
    let dim = buf.dim();
    let [w0, w1] = buf.windows();
    let w = if plan.window == 0 { w0 } else { w1 };
    let points = w.points.get(..plan.n * dim)?;
    let path = Path::from_parts(points, dim, w.plans.get(..plan.n)?, None).ok()?;
    f(&path)
}

/// Most ticks a push looks ahead for a tick it can re-plan from
/// ([`Stream::tick_restart`]). The sine shape's quintic starts a ramp from
/// rest with a short backward lobe (v < 0 for its first 2.5 % or so: 5 ms
/// of a 0.2 s ramp at the thesis limits, where v stays above −1.2e-3
/// mm/s), and a re-plan needs a forward speed; 16 ticks cover that lobe at
/// 1 kHz for ramps up to 0.6 s and keep the search's work fixed. Past them
/// the push re-plans from the next zero-acceleration instant.
pub(super) const TICK_RESTART_STEPS: u64 = 16;

impl<B: StreamBuffers> Stream<B> {
    /// The first of the next [`TICK_RESTART_STEPS`] ticks at which the arm
    /// is on a line of the active path `plan`, moving forward along it
    /// ([`Path::restart_at`]): the tick and the restart there. The path's
    /// view is built once for all of them, and a tick that no line holds
    /// (in a blend, or after the path's end) is passed over without the
    /// query: `restart_at` finds a restart only inside a line, by this same
    /// test, so the result is the query's for every tick.
    pub(super) fn tick_restart(&mut self, plan: Plan) -> Option<(u64, Restart)> {
        let (tick, period) = (self.tick, self.period);
        let dim = self.buf.dim();
        let [w0, w1] = self.buf.windows();
        let w = if plan.window == 0 { w0 } else { w1 };
        let points = w.points.get(..plan.n * dim)?;
        let plans = w.plans.get(..plan.n)?;
        let path = Path::from_parts(points, dim, plans, None).ok()?;
        (0..TICK_RESTART_STEPS).find_map(|m| {
            let k = tick.checked_add(m)?;
            let tau = plan.local(k, period);
            if plan.over(k, period) || !on_a_line(plans, tau) {
                return None;
            }
            path.restart_at(tau).map(|r| (k, r))
        })
    }
}

/// Whether path-local time `tau` is inside one of the lines of `plans`
/// (the test [`Path::restart_at`] makes first, by reference: no line is
/// copied).
fn on_a_line(plans: &[WaypointPlan], tau: f64) -> bool {
    plans.iter().take(plans.len().saturating_sub(1)).any(|w| {
        w.line.as_ref().is_some_and(|line| {
            let local = tau - w.line_t0;
            local >= 0.0 && local < line.duration()
        })
    })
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
            start_jerk: 0.0,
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
