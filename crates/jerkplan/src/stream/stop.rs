//! The stop along the path (issue 8): from the next tick where the arm is on
//! a line, else from the next zero-acceleration instant.

use super::brake::Brake;
use super::config::{pair, put, quaternion_at, write_quaternion, Pair};
use super::restart::{carried_rotation, planned_quaternion, query, rotation_at, Plan};
use super::window::{plan_window, Orient};
use super::{
    Braking, OrientationWindow, Status, Stream, StreamBuffers, StreamLimits, Window,
    MAX_STREAM_AXES,
};
use crate::error::Error;
use crate::path::{stop_distance_with_jerk, Path, Restart, StopAlong};
use crate::segment::stop_distance_from;
use crate::shape::Shape;
use crate::tolerance::{
    COLLINEAR_TOLERANCE, LIMIT_RELATIVE, STOP_DIRECTION_RELATIVE, STOP_POINT_ULPS,
};

/// Whether, for a tick restart `r` on line `r.next − 1`, the stop from that
/// line's next zero-acceleration restart ([`Path::stop_restart_after`]) reaches rest
/// sooner than the quickest stop from `r` itself: the restart lies on the
/// same line and its stop fits there, or the line already comes to rest at
/// its end way point. Durations from `r.tau`.
pub(super) fn later_stop_is_quicker(path: &Path<'_>, shape: Shape, r: &Restart) -> bool {
    let i = r.next - 1;
    let Some(w) = path.waypoint(i) else {
        return false;
    };
    let (Some(line), Some(lim)) = (w.line, w.limits) else {
        return false;
    };
    let (_, t_now) = stop_distance_with_jerk(&lim, shape, r.speed, r.accel, r.jerk);
    let Some(later) = path.stop_restart_after(r.tau) else {
        return false;
    };
    let length = line.control_points().last().map_or(0.0, |c| c.p);
    let t_later = if later.next == r.next && !later.on_point {
        let (need, t) = stop_distance_from(&lim, shape, later.speed, 0.0);
        let rem = length - line.at(later.tau - w.line_t0).p;
        if need > rem {
            return false;
        }
        later.tau - r.tau + t
    } else if later.next == r.next + 1 && later.on_point && later.speed == 0.0 {
        // The line stops at its end way point anyway.
        later.tau - r.tau
    } else {
        return false;
    };
    t_later < t_now
}

impl<B: StreamBuffers> Stream<B> {
    /// The quickest jerk-bounded stop along the current path. When the next
    /// tick is on a line piece (not a blend; a line stretched in time for a
    /// rotation too) and the quickest stop from the arm's speed and
    /// acceleration there fits before the line's blend or end way point,
    /// the arm brakes from that tick (p, v, a continuous; `Smooth` from the
    /// arm's jerk too; issue 8), unless the stop below reaches rest sooner.
    /// When the next tick is inside a blend, the blend's curve is re-timed
    /// to rest (design §5, "Stopping inside a blend") where that is
    /// quicker than finishing it. Otherwise, from the next
    /// zero-acceleration instant (at most one ramp or blend away), the arm
    /// decelerates on the line it is on, or — if the line is too short — on
    /// the first later line long enough, following the path's blends until
    /// then. Way points beyond the stop are discarded (also those of a
    /// re-plan not yet started); returns how many. With orientations the
    /// translation stops the same way, and the rotation in progress at the
    /// next tick finishes to its section's end orientation (the next way
    /// point's: before a blend's middle the corner's, after it the one
    /// after), as quickly as the angular limits allow from its state there
    /// where the stop comes to rest on the first line or in a blend
    /// (design §5, "Stopping with orientations"), with the arm at rest if
    /// the translation stops first; the arm rests in that orientation.
    pub fn stop(&mut self) -> Result<usize, Error> {
        if self.status() == Status::Done || self.stopping || self.braking(self.tick).is_some() {
            return Ok(0);
        }
        if self.in_lead(self.tick) {
            // A take-over's stop first is already the quickest stop
            // (design §11): the way points pushed meanwhile are dropped.
            let discarded = self.pending.map_or(0, |_| self.queued());
            self.pending = None;
            self.stopping = true;
            return Ok(discarded);
        }
        let queued = self.queued();
        // The stop is planned on the active path: a pending path (not yet
        // started) is dropped, and its window takes the stop. The active
        // path's next restart instant comes no later than the pending
        // path's start, which was one of them.
        self.pending = None;
        let base = self.active;
        let tau_next = base.local(self.tick, self.period);
        // Issue 8: on a line at the next tick, brake from there, from the
        // arm's full state (speed and acceleration along the line). If the
        // quickest stop does not fit on the line (before its blend, or its
        // end way point), or its plan fails, today's stop follows.
        // Where the stop from the next zero-acceleration point (today's)
        // is the quicker one — the sine and smooth stops from a non-zero
        // acceleration keep whole templates (module `anystate`), so late in
        // a ramp finishing it can win — that one is kept.
        let shape = self.shape;
        let tick = query(&mut self.buf, &base, |path| {
            path.stop_restart_at(tau_next)
                .filter(|r| !later_stop_is_quicker(path, shape, r))
        });
        if let Some(r) = tick {
            if let Ok(kept) = self.stop_from(base, r, true, queued) {
                return Ok(kept);
            }
        }
        // In a blend at the next tick: its curve re-timed to rest (design
        // §5, "Stopping inside a blend"), when that fits before the
        // outgoing line's end and is quicker than finishing the blend.
        // With orientations the translation's brake is the same; the
        // rotation in progress finishes on its own (design §5, "Stopping
        // with orientations").
        let limits = self.limits;
        let brake = query(&mut self.buf, &base, |path| {
            Brake::plan(path, tau_next, &limits, shape)
        });
        if let Some(brake) = brake {
            return self.start_brake(brake, base, tau_next, queued);
        }
        let later = query(&mut self.buf, &base, |path| {
            path.stop_restart_after(tau_next)
        });
        let Some(r) = later.filter(|r| r.next < base.n) else {
            // Already in the final deceleration: that is the stop.
            self.stopping = true;
            return Ok(queued.saturating_sub(1));
        };
        self.stop_from(base, r, false, queued)
    }

    /// Starts `brake` at the next tick (path-local time `tau` of `base`):
    /// the active path becomes the rest point (one way point, in the other
    /// window), played after the brake's end ([`Stream::next`]). With
    /// orientations the rotation in progress at `tau` finishes to its
    /// section's end orientation, the rest point's ([`rotation_at`]).
    /// Every queued way point is discarded; returns how many.
    fn start_brake(
        &mut self,
        brake: Brake,
        base: Plan,
        tau: f64,
        queued: usize,
    ) -> Result<usize, Error> {
        let dim = self.buf.dim();
        let dst_i = 1 - self.active.window;
        let mut x = [0.0; MAX_STREAM_AXES];
        let x = x.get_mut(..dim).ok_or(Error::OutOfRange)?;
        brake.rest_point(x);
        let shape = self.shape;
        let Pair {
            mut dst,
            osrc,
            mut odst,
            ..
        } = pair(&mut self.buf, base.window);
        let (rotation, q_end) = match (osrc.as_ref(), self.angular) {
            (Some(o), Some(alim)) => {
                rotation_at(o, base.n, tau, &alim, shape).ok_or(Error::OutOfRange)?
            }
            _ => (None, [1.0, 0.0, 0.0, 0.0]),
        };
        if let Some(od) = &mut odst {
            write_quaternion(od.quaternions, 0, &q_end);
        }
        let mut n = 0;
        put(&mut dst, dim, &mut n, x, 0.0, f64::INFINITY);
        self.pending = Some(Plan {
            window: dst_i,
            n,
            k0: self.tick,
            offset: 0.0,
            duration: 0.0,
            start_speed: 0.0,
            start_accel: 0.0,
            start_jerk: 0.0,
            carried: false,
        });
        self.brake = Some(Braking {
            k0: self.tick,
            brake,
            rotation,
            q_end,
        });
        self.stopping = true;
        Ok(queued)
    }

    /// The stop from restart `r` of the active path `base`: on the line
    /// `r` is on if the quickest stop fits there, else on the first later
    /// line long enough (following the path's blends). `at_tick`: `r` is
    /// the next tick itself ([`Path::restart_at`]); then only its line is tried
    /// (an `Err` and nothing changed otherwise), and the new path starts at
    /// that tick exactly.
    fn stop_from(
        &mut self,
        base: Plan,
        r: Restart,
        at_tick: bool,
        queued: usize,
    ) -> Result<usize, Error> {
        let dim = self.buf.dim();
        let (limits, shape, angular) = (self.limits, self.shape, self.angular);
        let src_i = base.window;
        let dst_i = 1 - src_i;
        let Pair {
            src,
            mut dst,
            osrc,
            mut odst,
        } = pair(&mut self.buf, src_i);
        let plans = src.plans.get(..base.n).unwrap_or(&[]);
        let pts = src.points.get(..base.n * dim).unwrap_or(&[]);
        let path = Path::from_parts(pts, dim, plans, None)?;
        let mut x0 = [0.0; MAX_STREAM_AXES];
        let mut scratch = [[0.0; MAX_STREAM_AXES]; 3];
        let [sv, sa, sj] = &mut scratch;
        path.at(
            r.tau,
            x0.get_mut(..dim).ok_or(Error::OutOfRange)?,
            sv,
            sa,
            sj,
        );

        // Where the stop comes to rest: on the first line from the restart
        // point, on later ones from the end of their corner's blend.
        let first = r.next - 1;
        let Some(StopAlong {
            line,
            speed: v,
            length: stop_len,
        }) = path.stop_along(&r, shape, at_tick)?
        else {
            // The active path already stops at its last way point.
            self.stopping = true;
            return Ok(queued.saturating_sub(1));
        };
        // The new path: the restart point, the corners passed (their planned
        // blends and speeds as requests, so the motion up to the stop is the
        // one already planned), and the stop point.
        // With orientations, the rotation in progress on the first line
        // (section `first`) is carried: where the stop comes to rest on that
        // line, it is finished as quickly as the angular limits allow
        // (design §5, "Stopping with orientations"), no longer timed by the
        // way point the arm was to pass; past a corner it keeps its planned
        // timing, which the corner's pin needs.
        let carried = osrc.as_ref().and_then(|o| carried_rotation(o, &r));
        let carried = match (carried, angular) {
            (Some(c), Some(alim)) if line == first => c.finish_from(-c.t0, &alim, shape),
            (c, _) => c,
        };
        let aligned = |k: usize| {
            osrc.as_ref()
                .map_or([1.0, 0.0, 0.0, 0.0], |o| planned_quaternion(o, k))
        };
        let x0 = x0.get(..dim).unwrap_or(&[]);
        let mut n = 0;
        put(&mut dst, dim, &mut n, x0, 0.0, f64::INFINITY);
        if let Some(od) = &mut odst {
            let q0 = carried.map_or_else(|| aligned(first), |c| c.start());
            write_quaternion(od.quaternions, 0, &q0);
        }
        let stop = StopAlong {
            line,
            speed: v,
            length: stop_len,
        };
        write_corners_passed(
            &mut dst,
            odst.as_mut(),
            &path,
            first,
            &stop,
            &aligned,
            &mut n,
        )?;
        if v > 0.0 {
            let mut xs = [0.0; MAX_STREAM_AXES];
            path.stop_point(&stop, first, x0, xs.get_mut(..dim).unwrap_or(&mut []))?;
            // The arm keeps its speed and acceleration, now along the stop
            // line's direction, which comes from two rounded points: where
            // that line is short against its coordinates' ulps, the turn
            // breaks continuity or an axis limit (fuzzed: a 7e-12 stop at
            // coordinates of 3, a_x 1.0000132·amax_x; a 0.02 stop at 1e12;
            // a stop of ~1e-20 at coordinates of 16 cruising at an axis
            // limit of 2.2e-16, v_z 1.0002·vmax_z). From a tick the stop
            // from the next zero-acceleration instant is then taken, where
            // no acceleration turns; a stop whose speed itself would pass
            // an axis limit is refused as out of range (docs/fuzzing.md).
            let (Some(pa), Some(pb)) = (path.point(first), path.point(first + 1)) else {
                return Err(Error::OutOfRange);
            };
            if !turn_keeps_limits(
                &limits,
                pa,
                pb,
                x0,
                xs.get(..dim).unwrap_or(&[]),
                r.speed,
                r.accel,
            ) {
                return Err(Error::OutOfRange);
            }
            if let Some(od) = &mut odst {
                // On the first line the rotation in progress goes on to the
                // next way point's orientation; past a corner, none starts.
                let qs = if line == first && carried.is_some() {
                    aligned(first + 1)
                } else {
                    aligned(line)
                };
                write_quaternion(od.quaternions, n, &qs);
            }
            put(
                &mut dst,
                dim,
                &mut n,
                xs.get(..dim).unwrap_or(&[]),
                0.0,
                f64::INFINITY,
            );
        }
        let orient = match (odst.as_mut(), angular) {
            (Some(window), Some(limits)) => Some(Orient {
                window,
                limits,
                carried,
            }),
            _ => None,
        };
        // Smooth starts from the arm's jerk (jerk-continuous, issue 8); the
        // other shapes step within ±jmax.
        let j1 = if shape == Shape::Smooth { r.jerk } else { 0.0 };
        let duration = plan_stop_window(
            &limits,
            shape,
            dim,
            &mut dst,
            orient,
            n,
            (r.speed, r.accel, j1),
        )?;
        // `Smooth`'s promise is a continuous jerk, and the stop from the
        // tick keeps it only if its line's profile does: the any-state
        // segment can step in jerk after the start jerk's release, where it
        // enters a partial template mid-pulse or brakes an arm near vmax
        // into the limits (design §8). Then the stop from the next
        // zero-acceleration instant (jerk-continuous) is taken instead.
        if shape == Shape::Smooth && at_tick && !first_line_jerk_continuous(&dst) {
            return Err(Error::OutOfRange);
        }
        // A tick restart starts at that tick exactly (its local time is
        // `tau_next`; recomputing it from `r.tau` could round to the tick
        // before, and the old path would run one tick too long).
        let (k0, offset) = if at_tick {
            (self.tick, 0.0)
        } else {
            base.later(r.tau, self.period)
        };
        self.pending = Some(Plan {
            window: dst_i,
            n,
            k0,
            offset,
            duration,
            start_speed: r.speed,
            start_accel: r.accel,
            start_jerk: j1,
            carried: carried.is_some(),
        });
        self.stopping = true;
        // Kept: the corners passed on the way to the stop.
        Ok(queued.saturating_sub(line - first))
    }

    /// The take-over's first motion ([`Stream::new_moving`]): the quickest
    /// stop along the line of `v` (of `a` if `v` is zero) from the arm's
    /// speed and acceleration along it, planned as a path of two way
    /// points from `start` (window 0) to the stop's end; where that line
    /// rule cannot apply (an acceleration across the line, a stop that
    /// turns back on it), the stop first ([`Stream::take_over_by_stopping`],
    /// design §11).
    pub(super) fn take_over(&mut self, v: &[f64], a: &[f64]) -> Result<(), Error> {
        let dim = self.buf.dim();
        let shape = self.shape;
        let lead = if v.iter().any(|x| *x != 0.0) { v } else { a };
        let Some(u) = unit(lead) else {
            // Neither moving nor accelerating: at rest, as `Stream::new`.
            return Ok(());
        };
        let u = u.get(..dim).unwrap_or(&[]);
        let dot = |x: &[f64]| x.iter().zip(u).map(|(x, u)| x * u).sum::<f64>();
        let (speed, accel) = (dot(v), dot(a));
        // Across the line: what is left of `a` off `u`, per axis, against
        // the size of `a` (the collinear test of a corner, design §5).
        let a_size = a.iter().fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
        let across = a
            .iter()
            .zip(u)
            .any(|(x, uk)| libm::fabs(x - accel * uk) > COLLINEAR_TOLERANCE * a_size);
        if across {
            // A curve no line or blend can start with: stop first
            // (design §11).
            return self.take_over_by_stopping(v, a);
        }
        let lim = self.limits.path_limits()?.along(u)?;
        let (distance, _) = stop_distance_from(&lim, shape, speed, accel);
        let p0: [f64; MAX_STREAM_AXES] = {
            let [w0, _] = self.buf.windows();
            let mut x = [0.0; MAX_STREAM_AXES];
            for (o, p) in x.iter_mut().zip(w0.points.iter()).take(dim) {
                *o = *p;
            }
            x
        };
        // A braking start whose speed runs out before its acceleration
        // does turns back on the line, which a line cannot
        // (`Error::Infeasible`, its reach beyond the stop point): stop
        // first (design §11). So too where the any-state segment finds no
        // plan (`Error::OutOfRange`): a turning-back start whose line is a
        // few ulps longer than the stop (2.7e-7 + 1e-14, `ConstantJerk`
        // from v = 9.2e-4, a = −0.34) lies between the regimes it solves,
        // while the stop first plans it.
        let planned = match self.plan_take_over(&p0, u, distance, (speed, accel, 0.0)) {
            Err(Error::Infeasible { .. } | Error::OutOfRange) => {
                return self.take_over_by_stopping(v, a)
            }
            other => other?,
        };
        let Some((n, duration)) = planned else {
            // A stop too short to move any coordinate (a subnormal state):
            // the arm is at rest where it is.
            return Ok(());
        };
        self.active = Plan {
            n,
            duration,
            start_speed: speed,
            start_accel: accel,
            start_jerk: 0.0,
            ..self.active
        };
        Ok(())
    }

    /// Window 0 as `[p0, p0 + length·u]` (lengthened by [`STOP_POINT_ULPS`]
    /// of the coordinates: the stop point rounds by an ulp of them) and its plan from
    /// `start`; `None` when the stop point rounds to `p0`.
    fn plan_take_over(
        &mut self,
        p0: &[f64; MAX_STREAM_AXES],
        u: &[f64],
        distance: f64,
        start: (f64, f64, f64),
    ) -> Result<Option<(usize, f64)>, Error> {
        let dim = self.buf.dim();
        let scale = p0.iter().fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
        // Not lengthened by STOP_LENGTH_RELATIVE as `stop_from`'s stop is:
        // the line is planned from the arm's (v, a) with the any-state
        // segment, which takes the quickest stop for any length within its
        // acceptance (design §8) and ends it at the way point exactly, so a
        // line 1e-9 longer than the stop made p jump by 1e-9 of the stop's
        // length at its end (2e-12: seen when a push's motion starts there
        // at full jerk, issue 8). A line an ulp short of the stop is within
        // that acceptance too; from a = 0 the monotone segment plans the
        // ulps beyond the stop as a cruise.
        let length = distance + STOP_POINT_ULPS * scale;
        let mut end = [0.0; MAX_STREAM_AXES];
        for ((o, p), uk) in end.iter_mut().zip(p0).zip(u) {
            *o = p + length * uk;
        }
        let end = end.get(..dim).unwrap_or(&[]);
        if end == p0.get(..dim).unwrap_or(&[]) {
            return Ok(None);
        }
        let (limits, shape, angular) = (self.limits, self.shape, self.angular);
        let ([mut w, _], o) = self.buf.windows_oriented();
        let mut n = 1;
        put(&mut w, dim, &mut n, end, 0.0, f64::INFINITY);
        // With orientations (`Stream::new_moving_oriented`) the orientation
        // is at rest: the stop's end keeps the start's, a section of no
        // rotation.
        let mut o0 = o.map(|[o0, _]| o0);
        let mut orient = match (o0.as_mut(), angular) {
            (Some(window), Some(limits)) => {
                let q0 = quaternion_at(window.quaternions, 0);
                write_quaternion(window.quaternions, 1, &q0);
                Some(Orient {
                    window,
                    limits,
                    carried: None,
                })
            }
            _ => None,
        };
        let duration = plan_window(&limits, shape, dim, &mut w, orient.as_mut(), n, start)?;
        Ok(Some((n, duration)))
    }
}

/// Whether the profile of `w`'s first line keeps its jerk across its
/// pieces (to [`LIMIT_RELATIVE`] of the line's jerk limit).
fn first_line_jerk_continuous(w: &Window<'_>) -> bool {
    let Some((line, lim)) = w.plans.first().and_then(|x| x.line.zip(x.limits)) else {
        return true;
    };
    let tol = LIMIT_RELATIVE * lim.max_jerk();
    line.pieces().windows(2).all(|q| match q {
        [x, y] => libm::fabs(x.at_local(x.duration).j - y.at_local(0.0).j) <= tol,
        _ => true,
    })
}

/// Plans a stop's window `dst[..n]` from `start`, the restart's speed and
/// acceleration and the start jerk `j1`; its duration (0 for a window of one way point: already at
/// rest there).
fn plan_stop_window(
    limits: &StreamLimits,
    shape: Shape,
    dim: usize,
    dst: &mut Window<'_>,
    mut orient: Option<Orient<'_, '_>>,
    n: usize,
    start: (f64, f64, f64),
) -> Result<f64, Error> {
    if n < 2 {
        return Ok(0.0);
    }
    plan_window(
        limits,
        shape,
        dim,
        dst,
        orient.as_mut(),
        n,
        // The stop's length is `stop_distance_with_jerk`'s from (v, a, j1)
        // (j1 = 0 but for `Smooth` from a tick): its line is planned from
        // that state too.
        start,
    )
}

/// Way points `first + 1..=stop.line` of `path` (the corners a stop passes
/// on its way) appended to `dst` from index `*n`, with their planned blends
/// and speeds as requests, so the motion up to the stop is the one already
/// planned; a corner the stop ends at exactly (`stop.speed == 0`) is the
/// last way point, at rest. Orientations (`aligned(k)`: way point `k`'s, as
/// planned) go to `odst` when the stream has them.
fn write_corners_passed(
    dst: &mut Window<'_>,
    mut odst: Option<&mut OrientationWindow<'_>>,
    path: &Path<'_>,
    first: usize,
    stop: &StopAlong,
    aligned: &dyn Fn(usize) -> [f64; 4],
    n: &mut usize,
) -> Result<(), Error> {
    let dim = path.dim();
    for k in first + 1..=stop.line {
        let w = path.waypoint(k).ok_or(Error::OutOfRange)?;
        let pk = path.point(k).ok_or(Error::OutOfRange)?;
        if let Some(od) = odst.as_deref_mut() {
            write_quaternion(od.quaternions, *n, &aligned(k));
        }
        if stop.speed == 0.0 && k == stop.line {
            // Stops exactly at this corner: it is the last way point.
            put(dst, dim, n, pk, 0.0, f64::INFINITY);
        } else {
            put(dst, dim, n, pk, w.eps, w.speed);
        }
    }
    Ok(())
}

/// Whether the arm's speed `speed` and acceleration `accel` along the line
/// `pa → pb` stay within every axis limit, and the acceleration continuous
/// (to [`STOP_DIRECTION_RELATIVE`] of the limit), when they are carried
/// over to the direction of `x0 → xs`, a line whose direction is only as
/// good as its points' round-off over its length.
fn turn_keeps_limits(
    limits: &StreamLimits,
    pa: &[f64],
    pb: &[f64],
    x0: &[f64],
    xs: &[f64],
    speed: f64,
    accel: f64,
) -> bool {
    let (v, a) = (libm::fabs(speed), libm::fabs(accel));
    if v == 0.0 && a == 0.0 {
        return true;
    }
    let (Some(u_old), Some(u_new)) = (unit_between(pa, pb), unit_between(x0, xs)) else {
        return false;
    };
    let n = x0.len();
    let du = libm::sqrt(
        u_old
            .iter()
            .zip(&u_new)
            .take(n)
            .map(|(p, q)| (p - q) * (p - q))
            .sum::<f64>(),
    );
    let within = 1.0 + STOP_DIRECTION_RELATIVE;
    match limits {
        StreamLimits::Norm(l) => a * du <= STOP_DIRECTION_RELATIVE * l.max_acceleration(),
        StreamLimits::PerAxis { v: vm, a: am, .. } => {
            let top = am.iter().take(n).fold(0.0f64, |m, x| m.max(*x));
            a * du <= STOP_DIRECTION_RELATIVE * top
                && u_new.iter().zip(am).zip(vm).take(n).all(|((u, am), vm)| {
                    a * libm::fabs(*u) <= am * within && v * libm::fabs(*u) <= vm * within
                })
        }
    }
}

/// The unit vector from `p` to `q` (scaled by the largest difference
/// first: no overflow), or `None` where they coincide or it is not finite.
fn unit_between(p: &[f64], q: &[f64]) -> Option<[f64; MAX_STREAM_AXES]> {
    let mut d = [0.0; MAX_STREAM_AXES];
    for ((o, x), y) in d.iter_mut().zip(q).zip(p) {
        *o = x - y;
    }
    unit(d.get(..p.len())?)
}

/// `x / |x|` (scaled first, as the path planner does), `dim` numbers;
/// `None` for a zero vector.
fn unit(x: &[f64]) -> Option<[f64; MAX_STREAM_AXES]> {
    let m = x.iter().fold(0.0f64, |m, y| m.max(libm::fabs(*y)));
    if !(m > 0.0) {
        return None;
    }
    let root = libm::sqrt(x.iter().map(|y| (y / m) * (y / m)).sum::<f64>());
    let mut u = [0.0; MAX_STREAM_AXES];
    for (o, y) in u.iter_mut().zip(x) {
        *o = (y / m) / root;
    }
    Some(u)
}
