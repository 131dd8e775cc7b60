//! The re-planned window of a push: the way points from the restart point
//! on, the new one at the end, planned as one path continuing the arm's
//! motion (design §1).

use super::config::{
    check_point, check_quaternion, pair, quaternion_at, write_meta, write_quaternion,
    write_waypoint, Pair,
};
use super::restart::{carried_rotation, planned_quaternion, query, Plan};
use super::{
    LateReason, OrientationWindow, PushOutcome, Status, Stream, StreamBuffers, StreamLimits,
    Window, MAX_STREAM_AXES,
};
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::orientation::{Orientations, RotationPlan};
use crate::path::{
    plan_path, plan_path_continuing, plan_path_oriented, plan_path_oriented_continuing, Path,
    PathOptions, Restart,
};
use crate::sampling::is_end;
use crate::shape::Shape;
use crate::tolerance::RESTART_POINT_ULPS;

/// Orientation context of a re-plan: the window's orientation storage,
/// the angular limits and the rotation carried into section 0.
pub(super) struct Orient<'w, 'a> {
    pub(super) window: &'w mut OrientationWindow<'a>,
    pub(super) limits: Limits,
    pub(super) carried: Option<RotationPlan>,
}

/// Plans `window[..n]` (requests in its tightness and speeds), starting at
/// `start = (speed, acceleration, jerk)` along the first line; returns
/// when the motion ends (translation, or a rotation outlasting it). With
/// or without orientations the first line is the same jerk-aware re-plan
/// (design §1: `Smooth` starts from the arm's jerk too); with them the
/// rotations are timed after it, the carried one kept as it runs (design
/// §5, "Pushing with orientations").
pub(super) fn plan_window(
    limits: &StreamLimits,
    shape: Shape,
    dim: usize,
    w: &mut Window<'_>,
    orient: Option<&mut Orient<'_, '_>>,
    n: usize,
    start: (f64, f64, f64),
) -> Result<f64, Error> {
    let (start_speed, start_accel, _) = start;
    let lim = limits.path_limits()?;
    let pts = w.points.get(..n * dim).ok_or(Error::OutOfRange)?;
    let opts = PathOptions {
        tightness: 0.0,
        tightness_per_waypoint: Some(w.tightness.get(..n).ok_or(Error::OutOfRange)?),
        speeds: Some(w.speeds.get(..n).ok_or(Error::OutOfRange)?),
        shape,
    };
    let plans = w.plans.get_mut(..n).ok_or(Error::OutOfRange)?;
    // A start at rest but accelerating (a take-over) continues too.
    let moving = start_speed > 0.0 || start_accel != 0.0;
    let Some(o) = orient else {
        let path = if moving {
            plan_path_continuing(pts, dim, &lim, &opts, start, plans)?
        } else {
            plan_path(pts, dim, &lim, &opts, plans)?
        };
        return Ok(path.duration());
    };
    let q = o.window.quaternions.get(..4 * n).ok_or(Error::OutOfRange)?;
    let rots = o.window.rotations.get_mut(..n).ok_or(Error::OutOfRange)?;
    let orientations = Orientations {
        quaternions: q,
        limits: o.limits,
    };
    let path = if moving || o.carried.is_some() {
        plan_path_oriented_continuing(
            pts,
            dim,
            &lim,
            &opts,
            &orientations,
            start,
            o.carried,
            plans,
            rots,
        )?
    } else {
        plan_path_oriented(pts, dim, &lim, &opts, &orientations, plans, rots)?
    };
    Ok(path.motion_end())
}

/// A push's way point, orientation, requested speed (absolute,
/// `INFINITY`: none) and tightness, checked.
#[derive(Clone, Copy)]
pub(super) struct Request<'p> {
    point: &'p [f64],
    q: Option<&'p [f64; 4]>,
    speed: f64,
    tightness: f64,
}

impl<B: StreamBuffers> Stream<B> {
    /// Adds a way point at the end of the motion (`speed`: requested speed
    /// through it, absolute; `tightness`: its blend distance, default the
    /// stream's). Refused when the window is full ([`Error::WindowFull`]),
    /// while stopping ([`Error::Stopping`]) or once the stream's clock has
    /// run past its horizon of 2^42 periods or more ([`Error::ClockHorizon`],
    /// design §1; how far the motion ends is never refused by the clock);
    /// nothing is ever dropped or reordered. A stream with orientations takes [`Stream::push_oriented`].
    pub fn push(
        &mut self,
        point: &[f64],
        speed: Option<f64>,
        tightness: Option<f64>,
    ) -> Result<PushOutcome, Error> {
        if self.angular.is_some() {
            return Err(Error::WrongLength {
                field: Field::PointOrientation,
                expected: 4,
                actual: 0,
            });
        }
        self.push_inner(point, None, speed, tightness)
            .map_err(repeats_previous)
    }

    /// [`Stream::push`] with the orientation `q` (a quaternion `(w, x, y,
    /// z)`) to reach at the way point. The rotation toward it starts when
    /// the arm passes the previous way point and ends when it passes this
    /// one; a rotation in progress is never changed by a re-plan, so the
    /// first corner after the re-plan point keeps its planned timing (if
    /// that corner is the previous last way point, the arm stops there:
    /// [`LateReason::CannotReachBlend`]).
    pub fn push_oriented(
        &mut self,
        point: &[f64],
        q: &[f64; 4],
        speed: Option<f64>,
        tightness: Option<f64>,
    ) -> Result<PushOutcome, Error> {
        if self.angular.is_none() {
            return Err(Error::WrongLength {
                field: Field::PointOrientation,
                expected: 0,
                actual: 4,
            });
        }
        check_quaternion(q, Field::PointOrientation)?;
        self.push_inner(point, Some(q), speed, tightness)
            .map_err(repeats_previous)
    }

    fn push_inner(
        &mut self,
        point: &[f64],
        q: Option<&[f64; 4]>,
        speed: Option<f64>,
        tightness: Option<f64>,
    ) -> Result<PushOutcome, Error> {
        let req = self.request(point, q, speed, tightness)?;
        if self.stopping && self.status() != Status::Done {
            return Err(Error::Stopping);
        }
        // The clock rule (design §1), as the other streams': what this push
        // decides is played from the next tick on, so only that tick must
        // be inside the clock's horizon.
        crate::resolution::check_clock(self.time(), self.period)?;
        self.stopping = false;
        match self.pending {
            Some(pending) => self.extend_pending(pending, &req),
            None => self.replan_active(&req),
        }
    }

    /// The push's arguments checked, with the stream's defaults filled in.
    fn request<'p>(
        &self,
        point: &'p [f64],
        q: Option<&'p [f64; 4]>,
        speed: Option<f64>,
        tightness: Option<f64>,
    ) -> Result<Request<'p>, Error> {
        check_point(point, self.buf.dim(), Field::Point, Field::Point)?;
        let speed = speed.unwrap_or(f64::INFINITY);
        if speed.is_nan() || speed < 0.0 {
            return Err(Error::NotPositive {
                field: Field::PointSpeed,
                value: speed,
            });
        }
        let tightness = tightness.unwrap_or(self.tightness);
        if !tightness.is_finite() {
            return Err(Error::NotFinite {
                field: Field::Tightness,
                value: tightness,
            });
        }
        if tightness < 0.0 {
            return Err(Error::NotPositive {
                field: Field::Tightness,
                value: tightness,
            });
        }
        Ok(Request {
            point,
            q,
            speed,
            tightness,
        })
    }

    /// A push while a re-plan has not started yet: that pending path is
    /// extended in place, from its own start.
    fn extend_pending(&mut self, pending: Plan, req: &Request<'_>) -> Result<PushOutcome, Error> {
        let dim = self.buf.dim();
        let capacity = self.buf.capacity();
        let (limits, shape, angular) = (self.limits, self.shape, self.angular);
        let n = pending.n + 1;
        if n > capacity {
            return Err(Error::WindowFull { capacity });
        }
        // Same window on both sides: `dst` is the pending one.
        let Pair {
            src: _,
            dst: mut w,
            osrc: _,
            odst: mut ow,
        } = pair(&mut self.buf, 1 - pending.window);
        write_waypoint(&mut w, dim, pending.n, req.point, req.tightness, req.speed);
        let carried = match (&mut ow, req.q) {
            (Some(o), Some(q)) => {
                write_quaternion(o.quaternions, pending.n, q);
                pending
                    .carried
                    .then(|| o.rotations.first().copied())
                    .flatten()
            }
            _ => None,
        };
        let mut orient = match (ow.as_mut(), angular) {
            (Some(window), Some(limits)) => Some(Orient {
                window,
                limits,
                carried,
            }),
            _ => None,
        };
        let start = (pending.start_speed, pending.start_accel, pending.start_jerk);
        let planned = plan_with_fallback(&limits, shape, dim, &mut w, orient.as_mut(), n, start);
        let (duration, outcome) = match planned {
            Ok(x) => x,
            Err(e) => {
                // Re-plan the previous list (it was feasible) so the
                // slots match `pending` again, and refuse the point.
                plan_window(
                    &limits,
                    shape,
                    dim,
                    &mut w,
                    orient.as_mut(),
                    pending.n,
                    start,
                )
                .map_err(|_| e)?;
                return Err(e);
            }
        };
        self.pending = Some(Plan {
            n,
            duration,
            ..pending
        });
        Ok(if pending.n == 1 {
            PushOutcome::FromRest
        } else {
            outcome
        })
    }

    /// A push onto the path being executed (issue 8). When the arm is on a
    /// line at the next tick, the re-plan starts there, from the arm's
    /// speed and acceleration along the line, and is kept if it blends the
    /// previous last way point. Otherwise (the next tick is in a blend, on
    /// a line stretched for a rotation, or the blend cannot be reached from
    /// the tick's state) it starts at the next zero-acceleration instant:
    /// in a blend that is the blend's end, so a blend's curve is never
    /// changed once the arm is on it; if none is left, at the final rest.
    fn replan_active(&mut self, req: &Request<'_>) -> Result<PushOutcome, Error> {
        let active = self.active;
        let tau_now = active.local(self.tick, self.period);
        // No path, or its end is the next tick: a new motion from rest.
        let rest = Restart {
            tau: active.duration.max(tau_now),
            next: active.n,
            on_point: true,
            speed: 0.0,
            accel: 0.0,
            jerk: 0.0,
        };
        if active.n < 2 || is_end(tau_now, active.duration, self.period) {
            let (plan, _) = self.replan_from(active, rest, None, req)?;
            self.pending = Some(plan);
            return Ok(PushOutcome::FromRest);
        }
        if let Some((k, r)) = self.tick_restart(active) {
            // A failed or non-blending plan from the tick changed only the
            // spare window; the plan below overwrites it.
            if let Ok((plan, PushOutcome::Blended)) = self.replan_from(active, r, Some(k), req) {
                self.pending = Some(plan);
                return Ok(PushOutcome::Blended);
            }
        }
        let r = query(&mut self.buf, &active, |p| p.restart_after(tau_now)).unwrap_or(rest);
        let (plan, outcome) = self.replan_from(active, r, None, req)?;
        self.pending = Some(plan);
        // The restart is the final rest at the previous last way point: the
        // arm is already decelerating into it.
        Ok(if r.next >= active.n {
            PushOutcome::StopsAtPrevious(LateReason::Decelerating)
        } else {
            outcome
        })
    }

    /// The window re-planned from restart `r` of the active path: the
    /// restart point, the way points after it, and the pushed one; returns
    /// the new path (to become pending) and what happens at the previous
    /// last way point. `at_tick`: `r` is tick `k` itself
    /// ([`Stream::tick_restart`]), where the new path then starts exactly.
    fn replan_from(
        &mut self,
        active: Plan,
        r: Restart,
        at_tick: Option<u64>,
        req: &Request<'_>,
    ) -> Result<(Plan, PushOutcome), Error> {
        let dim = self.buf.dim();
        let capacity = self.buf.capacity();
        let (limits, shape, angular) = (self.limits, self.shape, self.angular);
        let (point, q, speed, tight) = (req.point, req.q, req.speed, req.tightness);
        let src_i = active.window;
        let dst_i = 1 - src_i;
        let Pair {
            src,
            mut dst,
            osrc,
            mut odst,
        } = pair(&mut self.buf, src_i);
        let n = 1 + active.n.saturating_sub(r.next) + 1;
        if n > capacity {
            return Err(Error::WindowFull { capacity });
        }
        // Way point 0 of the new path: the restart point.
        if r.on_point {
            let k = r.next.saturating_sub(1);
            for d in 0..dim {
                let x = src.points.get(k * dim + d).copied().unwrap_or(0.0);
                if let Some(o) = dst.points.get_mut(d) {
                    *o = x;
                }
            }
        } else {
            let pts = src.points.get(..active.n * dim).unwrap_or(&[]);
            let plans = src.plans.get(..active.n).unwrap_or(&[]);
            let path = Path::from_parts(pts, dim, plans, None)?;
            let mut scratch = [[0.0; MAX_STREAM_AXES]; 3];
            let [v, a, j] = &mut scratch;
            let x = dst.points.get_mut(..dim).ok_or(Error::OutOfRange)?;
            path.at(r.tau, x, v, a, j);
            if at_tick.is_none() {
                step_back(x, path.point(r.next.saturating_sub(1)), path.point(r.next));
            }
        }
        write_meta(&mut dst, 0, 0.0, f64::INFINITY);
        // With orientations, a restart on a line carries the rotation in
        // progress on it (section r.next − 1), re-timed to the new start.
        // (A section without rotation needs no carrying: it is at rest.)
        let carried = osrc.as_ref().and_then(|o| carried_rotation(o, &r));
        if let (Some(os), Some(od)) = (&osrc, &mut odst) {
            // Way point 0's orientation: the carried section's start, or
            // the way point the arm rests at.
            // Aligned as the running plan has it, so q does not flip sign.
            let k = r.next.saturating_sub(1);
            let q0 = match (carried, active.n >= 2) {
                (Some(c), _) => c.start(),
                (None, true) => planned_quaternion(os, k),
                (None, false) => quaternion_at(os.quaternions, k),
            };
            write_quaternion(od.quaternions, 0, &q0);
        }
        for (m, k) in (r.next..active.n).enumerate() {
            let i = m + 1;
            for d in 0..dim {
                let x = src.points.get(k * dim + d).copied().unwrap_or(0.0);
                if let Some(o) = dst.points.get_mut(i * dim + d) {
                    *o = x;
                }
            }
            let mut t = src.tightness.get(k).copied().unwrap_or(0.0);
            let mut sp = src.speeds.get(k).copied().unwrap_or(f64::INFINITY);
            if i == 1 && r.speed > 0.0 {
                let planned = src.plans.get(k);
                if k + 1 < active.n {
                    // The next corner keeps the blend it was planned with,
                    // so the arm's speed can still reach it.
                    t = planned.map_or(t, |w| w.eps);
                }
                if carried.is_some() {
                    // And its speed: the carried rotation ends when the arm
                    // was to pass it (at the previous last way point: a stop).
                    sp = planned.map_or(sp, |w| w.speed);
                    if k + 1 == active.n {
                        t = 0.0;
                    }
                }
            }
            write_meta(&mut dst, i, t, sp);
            if let (Some(os), Some(od)) = (&osrc, &mut odst) {
                write_quaternion(od.quaternions, i, &quaternion_at(os.quaternions, k));
            }
        }
        write_waypoint(&mut dst, dim, n - 1, point, tight, speed);
        if let (Some(od), Some(q)) = (&mut odst, q) {
            write_quaternion(od.quaternions, n - 1, q);
        }
        let mut orient = match (odst.as_mut(), angular) {
            (Some(window), Some(limits)) => Some(Orient {
                window,
                limits,
                carried,
            }),
            _ => None,
        };
        let (duration, mut outcome) = plan_with_fallback(
            &limits,
            shape,
            dim,
            &mut dst,
            orient.as_mut(),
            n,
            (r.speed, r.accel, r.jerk),
        )?;
        let pinned_stop = carried.is_some() && r.next + 1 == active.n && n >= 3;
        if pinned_stop {
            outcome = PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend);
        }
        // A tick restart starts at that tick exactly (see `stop_from`).
        let (k0, offset) = match at_tick {
            Some(k) => (k, 0.0),
            None => active.later(r.tau, self.period),
        };
        let plan = Plan {
            window: dst_i,
            n,
            k0,
            offset,
            duration,
            start_speed: r.speed,
            start_accel: r.accel,
            start_jerk: r.jerk,
            carried: carried.is_some(),
        };
        Ok((plan, outcome))
    }
}

/// Moves restart point `x`, on the line from way point `a` to `b`, back
/// towards `a` by [`RESTART_POINT_ULPS`] of the coordinates: `x` rounds by
/// an ulp of them, and the line from it to `b` must not come out shorter
/// than the motion the running plan has left on it (the monotone segment's
/// feasibility is relative to that line's length, design §4).
fn step_back(x: &mut [f64], a: Option<&[f64]>, b: Option<&[f64]>) {
    let (Some(a), Some(b)) = (a, b) else { return };
    let scale = a.iter().chain(b).fold(0.0f64, |m, y| m.max(libm::fabs(*y)));
    let length = libm::sqrt(a.iter().zip(b).map(|(p, q)| (q - p) * (q - p)).sum::<f64>());
    if !(length > 0.0) {
        return;
    }
    let back = RESTART_POINT_ULPS * scale / length;
    for ((o, p), q) in x.iter_mut().zip(a).zip(b) {
        *o -= back * (q - p);
    }
}

/// Plans the window; if that fails, stops at the previous last way point
/// (index `n − 2`) and plans again — the motion already planned, so
/// feasible.
pub(super) fn plan_with_fallback(
    limits: &StreamLimits,
    shape: Shape,
    dim: usize,
    w: &mut Window<'_>,
    mut orient: Option<&mut Orient<'_, '_>>,
    n: usize,
    start: (f64, f64, f64),
) -> Result<(f64, PushOutcome), Error> {
    let first = match plan_window(limits, shape, dim, w, orient.as_deref_mut(), n, start) {
        Ok(d) => return Ok((d, previous_outcome(w, n))),
        Err(e) => e,
    };
    if n < 3 {
        return Err(first);
    }
    let k = n - 2;
    let old = w.tightness.get(k).copied().unwrap_or(0.0);
    if let Some(t) = w.tightness.get_mut(k) {
        *t = 0.0;
    }
    match plan_window(limits, shape, dim, w, orient, n, start) {
        Ok(d) => Ok((
            d,
            PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend),
        )),
        Err(_) => {
            if let Some(t) = w.tightness.get_mut(k) {
                *t = old;
            }
            Err(first)
        }
    }
}

/// A re-plan's repeated way point is the pushed point repeating the one
/// before it (the queued ones were checked when they were pushed): say so
/// in the caller's words, not by an index into the internal window.
pub(super) fn repeats_previous(e: Error) -> Error {
    match e {
        Error::RepeatedWaypoint { .. } => Error::RepeatsPrevious,
        other => other,
    }
}

/// What a successful plan of `w[..n]` does at its previous last way point
/// (index `n − 2`): blends or passes it, or stops there (a planned speed of
/// 0: the look-ahead's stop at a reversal, a tightness or speed of 0, a
/// rotation's synchronisation).
pub(super) fn previous_outcome(w: &Window<'_>, n: usize) -> PushOutcome {
    let stops = n >= 3 && w.plans.get(n - 2).is_some_and(|p| !(p.speed() > 0.0));
    if stops {
        PushOutcome::Stops
    } else {
        PushOutcome::Blended
    }
}
