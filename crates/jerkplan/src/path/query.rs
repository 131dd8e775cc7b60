//! Queries on a planned path that the stream's re-plans ask (design §1):
//! where a re-plan can start ([`Path::restart_after`], [`Path::restart_at`])
//! and where a stop along the path comes to rest ([`Path::stop_along`]).

use super::{chain, layout, next_node, write_chain, Path, PathLimits, WaypointPlan};
use crate::anystate::start_snap;
use crate::error::Error;
use crate::limits::Limits;
use crate::quintic::State;
use crate::segment::stop_distance_from;
use crate::segment::{plan_segment_from, Case};
use crate::shape::Shape;
use crate::tolerance::{LIMIT_RELATIVE, LINE_END_RELATIVE, STOP_LENGTH_RELATIVE, STOP_POINT_ULPS};
use libm::{fabs, sqrt};

/// Where a re-plan starts on a planned path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Restart {
    /// Path-local time.
    pub(crate) tau: f64,
    /// Index of the first way point after the restart point.
    pub(crate) next: usize,
    /// The restart point is way point `next − 1` itself (at rest there).
    pub(crate) on_point: bool,
    /// Speed along the line there.
    pub(crate) speed: f64,
    /// Acceleration along the line there (zero at the control points
    /// [`Path::restart_after`] gives).
    pub(crate) accel: f64,
    /// Jerk along the line there (zero at those control points too).
    pub(crate) jerk: f64,
}

impl<'a> Path<'a> {
    /// The earliest zero-acceleration instant at or after `tau_now` from which
    /// the path can be continued: a control point with `a = 0` of a straight
    /// piece's profile, except a line's last one when a blend follows (the
    /// blend's geometry must stay as planned). `None`: only the final rest
    /// is left.
    pub(crate) fn restart_after(&self, tau_now: f64) -> Option<Restart> {
        self.restart_after_in(tau_now, false)
    }

    /// [`Path::restart_after`] for a stop: the control points inside a line
    /// stretched for a rotation count too (a stop comes to rest on the
    /// line, so nothing arrives early; see [`Path::stop_restart_at`]).
    pub(crate) fn stop_restart_after(&self, tau_now: f64) -> Option<Restart> {
        self.restart_after_in(tau_now, true)
    }

    /// The restart after `tau_now`; `stretched`: also inside a line
    /// stretched for a rotation.
    fn restart_after_in(&self, tau_now: f64, stretched: bool) -> Option<Restart> {
        let plans = self.plans;
        let n = plans.len();
        // First line that can hold tau_now: the last way point starting at or
        // before it (linear in the window: bounded by the capacity).
        let mut first = 0;
        for (i, w) in plans.iter().enumerate().take(n.saturating_sub(1)) {
            if w.t0 <= tau_now {
                first = i;
            }
        }
        for i in first..n.saturating_sub(1) {
            let w = plans.get(i)?;
            let Some(line) = w.line else { continue };
            let blend_follows = plans.get(i + 1).is_some_and(|x| x.blend_duration > 0.0);
            let cps = line.control_points();
            let length = cps.last().map_or(0.0, |c| c.p);
            for (k, cp) in cps.iter().enumerate() {
                let last = k + 1 == cps.len();
                // A line's end is a restart only where no blend follows (its
                // geometry must stay as planned): a stop, or a collinear
                // pass-through, where the arm is at way point i + 1 itself.
                if cp.a != 0.0 || (last && blend_follows) {
                    continue;
                }
                // A control point a round-off cruise away from the line's end
                // (the line reaches its end speed just in time) is the end.
                if !last && length - cp.p <= LINE_END_RELATIVE * length {
                    continue;
                }
                // A line stretched in time for a rotation is not re-planned
                // midway (a fresh plan from there would arrive early, and the
                // rotation in progress with it): only its final stop counts,
                // but for a stop.
                if w.stretched && !last && !stretched {
                    continue;
                }
                let tau = w.line_t0 + cp.t;
                if tau < tau_now {
                    continue;
                }
                return Some(if last {
                    // At way point i + 1: a stop, or passing through.
                    Restart {
                        tau,
                        next: i + 2,
                        on_point: true,
                        speed: cp.v.abs(),
                        accel: 0.0,
                        jerk: 0.0,
                    }
                } else if k == 0 && cp.v == 0.0 {
                    // At rest at way point i (a start or a stop).
                    Restart {
                        tau,
                        next: i + 1,
                        on_point: true,
                        speed: 0.0,
                        accel: 0.0,
                        jerk: 0.0,
                    }
                } else {
                    Restart {
                        tau,
                        next: i + 1,
                        on_point: false,
                        speed: cp.v,
                        accel: 0.0,
                        jerk: 0.0,
                    }
                });
            }
        }
        None
    }

    /// The restart at path-local time `tau` itself (the next tick) when the arm
    /// is then on a line piece, moving: not in a blend (its curve must stay as
    /// planned), not on a line stretched in time for a rotation (see
    /// [`Path::restart_after`]), and with a speed `> 0` along the line. Its speed and
    /// acceleration are the line's own profile at `tau` (`Path::at` there is
    /// this state times the line's direction).
    pub(crate) fn restart_at(&self, tau: f64) -> Option<Restart> {
        self.restart_in_line(tau, false)
    }

    /// [`Path::restart_at`] for a stop: a line stretched in time for a
    /// rotation holds one too. A stop does not arrive at the line's end (it
    /// comes to rest on the line), so nothing arrives early; the rotation
    /// in progress is carried and finished on its own (design §5,
    /// "Stopping with orientations").
    pub(crate) fn stop_restart_at(&self, tau: f64) -> Option<Restart> {
        self.restart_in_line(tau, true)
    }

    /// The restart at `tau` on a line; `stretched`: also on a line
    /// stretched for a rotation.
    fn restart_in_line(&self, tau: f64, stretched: bool) -> Option<Restart> {
        let plans = self.plans;
        let n = plans.len();
        for (i, w) in plans.iter().enumerate().take(n.saturating_sub(1)) {
            let Some(line) = w.line else { continue };
            let local = tau - w.line_t0;
            if !(local >= 0.0 && local < line.duration()) {
                continue;
            }
            if w.stretched && !stretched {
                return None;
            }
            let s = line.at(local);
            let finite = s.v.is_finite() && s.a.is_finite() && s.j.is_finite();
            // Past the line's end (a take-over's `Sine` stop from any state
            // can pass its stop point by ~1e-8 and come back, design §8, §11)
            // the re-plan's first line, from the arm to the end point, would
            // point backwards and flip the arm's velocity (issue 8: a 1.5e-5
            // jump in v): no restart there.
            let length = line.control_points().last().map_or(0.0, |c| c.p);
            let ahead = s.p < length;
            return (s.v > 0.0 && finite && ahead).then_some(Restart {
                tau,
                next: i + 1,
                on_point: false,
                speed: s.v,
                accel: s.a,
                jerk: s.j,
            });
        }
        None
    }

    /// Where the quickest stop from restart `r` comes to rest along the
    /// path: on `r`'s own line from its speed and acceleration there if the
    /// stop fits before that line's end (its blend, or its end way point),
    /// else on the first later line long enough, braking from the end of
    /// that line's corner blend at the speed planned there (zero
    /// acceleration; the blends on the way stay as planned). `only_first`:
    /// try `r`'s line only (a stop from the next tick), and fail with
    /// [`Error::OutOfRange`] if it does not fit there. `Ok(None)`: no line
    /// before the path's end is long enough, so the path's own final
    /// deceleration is the stop.
    pub(crate) fn stop_along(
        &self,
        r: &Restart,
        shape: Shape,
        only_first: bool,
    ) -> Result<Option<StopAlong>, Error> {
        let plans = self.plans;
        let first = r.next.checked_sub(1).ok_or(Error::OutOfRange)?;
        let (mut line, mut v) = (first, r.speed);
        let straight =
            |w: &WaypointPlan| w.line.and_then(|l| l.control_points().last().map(|c| c.p));
        let mut rem = plans.get(first).map_or(0.0, |w| {
            straight(w).unwrap_or(0.0) - w.line.map_or(0.0, |l| l.at(r.tau - w.line_t0).p)
        });
        while v > 0.0 {
            let w = plans.get(line).ok_or(Error::OutOfRange)?;
            // On the restart's own line from its acceleration and jerk
            // there (zero but at a tick restart), on later lines from a
            // corner's blend end (zero acceleration).
            let (a, j) = if line == first {
                (r.accel, r.jerk)
            } else {
                (0.0, 0.0)
            };
            let need = w.limits.map_or(f64::INFINITY, |l| {
                stop_distance_with_jerk(&l, shape, v, a, j).0
            });
            if need <= rem {
                return Ok(Some(StopAlong {
                    line,
                    speed: v,
                    length: need,
                }));
            }
            if only_first {
                return Err(Error::OutOfRange);
            }
            if line + 2 >= plans.len() {
                return Ok(None);
            }
            line += 1;
            let w = plans.get(line).ok_or(Error::OutOfRange)?;
            v = w.speed;
            rem = straight(w).unwrap_or(0.0);
        }
        // At rest already, or at a corner the path stops at.
        Ok(Some(StopAlong {
            line,
            speed: 0.0,
            length: 0.0,
        }))
    }

    /// Way point `i`'s coordinates.
    pub(crate) fn point(&self, i: usize) -> Option<&'a [f64]> {
        self.points.get(i * self.dim..(i + 1) * self.dim)
    }

    /// The point where `stop` ([`Path::stop_along`]) comes to rest, into
    /// `out` (`dim` numbers): on its line, `stop.length` past where the
    /// braking starts — `x0` (the restart point) on the restart's own line
    /// `first`, the end of the corner's blend on a later one. The stop
    /// point's coordinates round by an ulp of their magnitude, so the line
    /// to it may come out that much shorter than the stop: it is lengthened
    /// by a margin above that. Past a corner, the last line is at least
    /// the corner's blend distance long, so a re-plan keeps that blend (its
    /// clamp is half the line).
    pub(crate) fn stop_point(
        &self,
        stop: &StopAlong,
        first: usize,
        x0: &[f64],
        out: &mut [f64],
    ) -> Result<(), Error> {
        let w = self.plans.get(stop.line).ok_or(Error::OutOfRange)?;
        let a = self.point(stop.line).ok_or(Error::OutOfRange)?;
        let b = self.point(stop.line + 1).ok_or(Error::OutOfRange)?;
        // The stop point's coordinates round by an ulp of their magnitude:
        // at most the line's ends', and at most `a`'s plus the distance
        // from it. The second matters where the far end `b` is far beyond
        // the stop (a way point at 1e300 made the first 1e286 and the stop
        // never ended: fuzzed). The smaller is taken (the first alone
        // before; most stop points are unchanged).
        let start = if stop.line == first {
            sqrt(
                a.iter()
                    .zip(x0)
                    .map(|(p, x)| (x - p) * (x - p))
                    .sum::<f64>(),
            )
        } else {
            w.eps
        };
        let reach = start + stop.length.max(w.eps);
        let ends = a.iter().chain(b).fold(0.0f64, |m, x| m.max(fabs(*x)));
        let scale = ends.min(a.iter().fold(0.0f64, |m, x| m.max(fabs(*x))) + reach);
        let stop_len = stop.length * (1.0 + STOP_LENGTH_RELATIVE) + STOP_POINT_ULPS * scale;
        // Distance along the edge from way point `stop.line`.
        let along = if stop.line == first {
            start + stop_len
        } else {
            w.eps + stop_len.max(w.eps)
        };
        let frac = (along / w.length).min(1.0);
        for ((o, pa), pb) in out.iter_mut().zip(a).zip(b) {
            *o = pa + (pb - pa) * frac;
        }
        Ok(())
    }
}

/// Where a stop along a path comes to rest ([`Path::stop_along`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct StopAlong {
    /// The line (index of the way point it leaves) the arm stops on.
    pub(crate) line: usize,
    /// The speed the braking starts from on that line (0: the arm stops at
    /// way point `line` itself, a corner the path stops at).
    pub(crate) speed: f64,
    /// The braking distance from where the braking starts.
    pub(crate) length: f64,
}

impl PathLimits<'_> {
    /// The limits along unit direction `u` (`dim` numbers): the norms
    /// themselves, or the largest within every axis's (design §5), as a
    /// path's line in that direction has them.
    pub(crate) fn along(&self, u: &[f64]) -> Result<Limits, Error> {
        match self {
            PathLimits::Norm(l) => Ok(*l),
            PathLimits::PerAxis(axes) => axes.along(u.iter().copied()),
        }
    }
}

/// A continued path's first line planned again from the start jerk `j1`
/// too, and the path laid out again; returns its new duration. A stream's
/// re-plan from a tick starts in the arm's full state (design §1): with
/// `Smooth`, whose segment from any state releases a start jerk at a
/// bounded snap (design §8), the jerk then stays continuous across the
/// re-plan. Fails as the path's own first line does, with
/// [`Error::Infeasible`] where the plan would turn back on the line, and
/// with [`Error::OutOfRange`] where releasing the jerk would pass a limit.
pub(crate) fn continue_with_jerk(
    plans: &mut [WaypointPlan],
    shape: Shape,
    a1: f64,
    j1: f64,
) -> Result<f64, Error> {
    // The first straight motion: one line, or the collinear chain the
    // path planned as one segment (its lines are windows of it, design
    // §5): planned again as a whole, so the chain stays one motion.
    let b = next_node(plans, 0);
    let next_speed = plans.get(b).map_or(0.0, |p| p.speed);
    let (len, l) = chain(plans, 0, b);
    let first_speed = plans.first().map(|p| p.speed);
    if let (Some(speed), Some(l)) = (first_speed, l) {
        let start = State {
            p: 0.0,
            v: speed,
            a: a1,
            j: j1,
        };
        let seg = plan_segment_from(&start, len, next_speed, &l, shape)?;
        if seg.case() == Case::Reverses {
            let reach = seg
                .control_points()
                .iter()
                .fold(0.0f64, |m, c| m.max(fabs(c.p)));
            return Err(Error::Infeasible {
                needed_distance: reach,
                distance: len,
                reachable_end_speed: next_speed,
            });
        }
        // Released at a bounded snap, a start jerk carries the arm on
        // for a moment: near a limit (v close to vmax and still
        // speeding up) that can pass it, which the path's promise
        // (design §7) forbids. Then this plan is not taken (the caller
        // re-plans from a zero-acceleration instant instead).
        let over = |x: f64, m: f64| x > m * (1.0 + LIMIT_RELATIVE);
        if seg.pieces().iter().any(|q| {
            over(q.max_abs_velocity(), l.max_velocity())
                || over(q.max_abs_acceleration(), l.max_acceleration())
                || over(q.max_abs_jerk(), l.max_jerk())
        }) {
            return Err(Error::OutOfRange);
        }
        write_chain(plans, 0, b, &seg);
    }
    Ok(layout(plans))
}

/// The quickest stop's distance and duration from speed `v`, acceleration
/// `a` and jerk `j` along a line ([`stop_distance_from`] for `j = 0`, and
/// for every shape but `Smooth`, whose any-state segment alone starts from
/// the arm's jerk). `Smooth` releases `j` first at the snap
/// `S = 6·jmax²/(c²·amax)` of its own full ramp (design §8): in `τ = |j|/S`
/// the jerk falls linearly to zero, covering `v·τ + a·τ²/2 + j·τ³/8`, and
/// leaving `v + a·τ + j·τ²/3`, `a + j·τ/2`; the stop from there follows.
/// So a stream's stop from a tick stays jerk-continuous (issue 8).
pub(crate) fn stop_distance_with_jerk(
    limits: &Limits,
    shape: Shape,
    v: f64,
    a: f64,
    j: f64,
) -> (f64, f64) {
    if shape != Shape::Smooth || j == 0.0 {
        return stop_distance_from(limits, shape, v, a);
    }
    let tau = fabs(j) / start_snap(limits.max_acceleration(), limits.max_jerk());
    let (x, t) = stop_distance_from(
        limits,
        shape,
        v + a * tau + j * tau * tau / 3.0,
        a + 0.5 * j * tau,
    );
    (
        v * tau + 0.5 * a * tau * tau + j * tau * tau * tau / 8.0 + x,
        tau + t,
    )
}
