//! Dense polylines, streamed (design §15, "Dense runs"): where the recent
//! way points are close together and turn little, a push does not choose a
//! corner at the previous last way point but extends a C2 cubic B-spline
//! over the way points of the run and re-plans, over a bounded window of
//! its spans, one 1-D profile along the spline's parameter that ends at
//! rest, as design §14's dense polylines do offline (`spline.rs`: the span
//! bounds, the chain rule's limits, the profile and its timing are its
//! own, called here).
//!
//! Why a B-spline and not §14's interpolating spline: a push must not move
//! the path the arm may already be on. An interpolating spline is global
//! (every way point moves every span a little), the uniform cubic B-spline
//! with the way points as control points is local: span `k` (from `B_k`
//! to `B_{k+1}`, `B_k = (c_{k−1} + 4·c_k + c_{k+1})/6`) depends on the
//! four way points `c_{k−1}` to `c_{k+2}` only, so a push adds one span
//! and changes none. Its Bernstein control points are `B_k`, two points on
//! the segment `c_k c_{k+1}` and `B_{k+1}`: it stays within
//! `max |c_{k−1} − 2·c_k + c_{k+1}|/6` of the polyline (proven per span by
//! the hull, `spline::span_bounds`). It passes near the way points, not
//! through them, so a run starts with a line from rest at its first way
//! point to `B` of its second, and the plan ends, after the last span at
//! rest, with a line from `B_{N−1}` to the last way point `c_N`: the arm
//! can always stop at the last way point received.

use super::{distance, end, overshoot, TubeStream};
use crate::limits::Limits;
use crate::motion::{Motion, MAX_AXES};
use crate::path::PathLimits;
use crate::spline::{self, Bounds, Request, Span, Stretch};
use crate::stream::PushOutcome;
use crate::tolerance::SPLINE_DIP_MARGIN;
use crate::tube::{TubePiece, TubePieceKind};

/// A segment is *dense* (design §15) when it is no longer than this times
/// `vmax²/amax` (the smallest over the norm or the axes): about the
/// distance the path needs to reach its top speed and stop again, so that
/// a corner per push, able to stop within the next segment, cannot get up
/// to speed.
pub const TUBE_STREAM_DENSE_CHORD: f64 = 1.0;

/// The dense segments in a row, each turning by at most
/// [`crate::spline::SPLINE_SHARP_TURN`] from the one before, after which a
/// push starts a dense run at the previous last way point (design §15):
/// the arm stops there once, and the run's spline starts.
pub const TUBE_STREAM_DENSE_RUN: usize = 3;

/// The most spans of a dense run one push re-plans (design §15): the
/// profile is planned again from the state where the earliest of them
/// starts (the arm's span, or the one after it, is kept), to rest at the
/// new end. More than the spans of a braking distance on the paths
/// measured, so that the window starts where the earlier plan still
/// cruised.
pub const TUBE_STREAM_DENSE_WINDOW: usize = 128;

/// The share of the speed cap of a dense run's window (design §15) its
/// profile leaves unused where it can: the next push re-plans from a state
/// on this profile under bounds over a window one span on, which may
/// allow a little less, and a profile of §8 cannot start above its own
/// speed limit.
pub const TUBE_STREAM_DENSE_HEADROOM: f64 = 0.01;

/// A dense run being streamed: its first three way points (for the checks
/// of its first span's start), its last four, how many it has, and the
/// spline's parameter step per span.
#[derive(Clone, Copy, Debug)]
pub(super) struct Run {
    head: [[f64; MAX_AXES]; 3],
    /// `c_{N−3}`, `c_{N−2}`, `c_{N−1}`, `c_N` (the last ones valid).
    tail: [[f64; MAX_AXES]; 4],
    count: usize,
    /// The parameter length of every span: the run's first chord, so that
    /// `|x'| ≈ 1` on evenly spaced way points.
    step: f64,
}

impl Run {
    /// A run of the two way points `a` and `b` (the plan stops at `a` and
    /// runs the line from there to rest at `b`).
    pub(super) fn new(a: &[f64; MAX_AXES], b: &[f64; MAX_AXES], dim: usize) -> Run {
        let mut tail = [[0.0; MAX_AXES]; 4];
        tail[2] = *a;
        tail[3] = *b;
        Run {
            head: [*a, *b, [0.0; MAX_AXES]],
            tail,
            count: 2,
            step: distance(a, b, dim),
        }
    }

    /// Only its first segment so far: the plan is the line along it.
    pub(super) fn is_line(&self) -> bool {
        self.count == 2
    }

    fn push(&mut self, w: &[f64; MAX_AXES]) {
        self.tail = [self.tail[1], self.tail[2], self.tail[3], *w];
        if self.count == 2 {
            self.head[2] = *w;
        }
        self.count += 1;
    }
}

/// The point `(a + 4·b + c)/6`: where the B-spline passes `b`.
fn knot(a: &[f64; MAX_AXES], b: &[f64; MAX_AXES], c: &[f64; MAX_AXES]) -> [f64; MAX_AXES] {
    let mut x = [0.0; MAX_AXES];
    for k in 0..MAX_AXES {
        x[k] = (a[k] + 4.0 * b[k] + c[k]) / 6.0;
    }
    x
}

/// The uniform cubic B-spline's span of control points `p` in the power
/// basis of `w = h·τ`, `τ ∈ [0, 1]`:
/// `(P0 + 4P1 + P2)/6 + (P2 − P0)/2·τ + (P0 − 2P1 + P2)/2·τ² + (3P1 − 3P2 + P3 − P0)/6·τ³`.
fn cubic(p: &[[f64; MAX_AXES]; 4], h: f64, dim: usize) -> Span {
    let mut c = [[0.0; MAX_AXES]; 4];
    for k in 0..dim.min(MAX_AXES) {
        let [p0, p1, p2, p3] = [p[0][k], p[1][k], p[2][k], p[3][k]];
        c[0][k] = (p0 + 4.0 * p1 + p2) / 6.0;
        c[1][k] = (p2 - p0) / 2.0 / h;
        c[2][k] = (p0 - 2.0 * p1 + p2) / 2.0 / (h * h);
        c[3][k] = (3.0 * p1 - 3.0 * p2 + p3 - p0) / 6.0 / (h * h * h);
    }
    Span {
        c,
        ..Span::default()
    }
}

/// The distance from `x` to the segment `a b`.
fn to_segment(x: &[f64; MAX_AXES], a: &[f64; MAX_AXES], b: &[f64; MAX_AXES], dim: usize) -> f64 {
    let (mut ab, mut ax) = (0.0, 0.0);
    for k in 0..dim.min(MAX_AXES) {
        ab += (b[k] - a[k]) * (b[k] - a[k]);
        ax += (x[k] - a[k]) * (b[k] - a[k]);
    }
    let s = if ab > 0.0 {
        (ax / ab).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut y = [0.0; MAX_AXES];
    for k in 0..MAX_AXES {
        y[k] = a[k] + s * (b[k] - a[k]);
    }
    distance(x, &y, dim)
}

/// Whether `b → c` turns by at most [`crate::spline::SPLINE_SHARP_TURN`]
/// from `a → b`.
fn gentle(a: &[f64; MAX_AXES], b: &[f64; MAX_AXES], c: &[f64; MAX_AXES], dim: usize) -> bool {
    let (mut dot, mut n1, mut n2) = (0.0, 0.0, 0.0);
    for k in 0..dim.min(MAX_AXES) {
        let (u, v) = (b[k] - a[k], c[k] - b[k]);
        dot += u * v;
        n1 += u * u;
        n2 += v * v;
    }
    dot >= libm::cos(spline::SPLINE_SHARP_TURN) * libm::sqrt(n1 * n2)
}

/// The longest dense segment under `limits` ([`TUBE_STREAM_DENSE_CHORD`]).
pub(super) fn dense_chord(limits: &PathLimits<'_>, dim: usize) -> f64 {
    let mut c = f64::INFINITY;
    let q = match limits {
        PathLimits::Norm(_) => 1,
        PathLimits::PerAxis(_) => dim,
    };
    for i in 0..q {
        let [v, a, _] = spline::shrunk_limits(limits, i);
        c = c.min(v * v / a);
    }
    TUBE_STREAM_DENSE_CHORD * c
}

/// Whether the way points `pts` (oldest first) are a dense run: every
/// segment dense, every turn gentle.
pub(super) fn is_dense(pts: &[[f64; MAX_AXES]], chord: f64, dim: usize) -> bool {
    let segs = pts.windows(2).all(|w| {
        w.first()
            .zip(w.get(1))
            .is_some_and(|(a, b)| distance(a, b, dim) <= chord)
    });
    let turns = pts.windows(3).all(|w| match w {
        [a, b, c] => gentle(a, b, c, dim),
        _ => true,
    });
    segs && turns
}

/// The way points `pts`, `dim` numbers each, one after the other.
fn flat<const N: usize>(pts: &[[f64; MAX_AXES]; N], dim: usize) -> [f64; 4 * MAX_AXES] {
    let mut out = [0.0; 4 * MAX_AXES];
    for (i, c) in pts.iter().enumerate().take(4) {
        for (k, x) in c.iter().enumerate().take(dim) {
            if let Some(o) = out.get_mut(i * dim + k) {
                *o = *x;
            }
        }
    }
    out
}

/// The state `(u̇, ü)` along its spline at time `t` into a span's piece.
fn speed_at(piece: &TubePiece, t: f64) -> Option<(f64, f64)> {
    let m = piece.motion.as_ref()?;
    let s = spline::along(m, &piece.spline, piece.spline.t0 + t)?;
    Some((s.v, s.a))
}

/// What a push re-plans over: the spans' cubics (oldest first) in the
/// ring positions, and the state where the first starts.
#[derive(Clone, Copy)]
struct Replan {
    /// Ring position of the earliest span re-planned (`None`: only the new
    /// one).
    first: Option<usize>,
    spans: usize,
    from: (f64, f64),
    start: f64,
    /// The earliest span is the run's first, from rest (its start checked
    /// over the `sine` dip against the run's first segments).
    run_start: bool,
}

impl<B: AsRef<[TubePiece]> + AsMut<[TubePiece]>> TubeStream<B> {
    /// Extends the dense run by `w` (design §15), or `None` (nothing
    /// changed) where it cannot: the new segment not dense or turning
    /// sharply, the pieces to change begun, a span or line outside the
    /// tube, no profile, or not sooner than stopping at the run's last way
    /// point.
    pub(super) fn extend_run(
        &self,
        run: &Run,
        w: &[f64; MAX_AXES],
        now: f64,
    ) -> Option<(Run, Extension)> {
        let dim = self.rule.dim;
        let c_n = run.tail[3];
        if !is_dense(&[run.tail[2], c_n, *w], self.dense_chord, dim) {
            return None;
        }
        let len = self.ring.len();
        let last = *self.piece(len.checked_sub(1)?)?;
        if last.start < now || last.kind != TubePieceKind::Line {
            return None;
        }
        let tol = self.rule.tolerance;
        // The baseline: stop at `c_N`, then the line on to rest at `w`.
        let on = self.rule.rest_to_rest_between(&c_n, w)?;
        let baseline = end(&last) + on.duration();
        let mut next = *run;
        next.push(w);
        if run.count == 2 {
            // The run's first line now ends at `B_1`, and the line from
            // there runs to rest at `w` (no span yet: it needs `c_3`).
            let (ca, c1) = (run.tail[2], c_n);
            let b = knot(&ca, &c1, w);
            let first = self.off_line(&ca, &b, &b, (&ca, &c1), last.stop_duration)?;
            let tail = self.off_line(&b, w, &b, (&c1, w), on.duration())?;
            // Not held against the baseline: it is the run's set-up (a
            // stop near `c_1` instead of at it, about as long), which the
            // spans of the next pushes then beat.
            let t = last.start + first.duration();
            let near = to_segment(&b, &ca, &c1, dim).min(to_segment(&b, &c1, w, dim));
            let corner = TubePiece::spline_waypoint(c1, dim, t, 0.0, near, near);
            return Some((
                next,
                Extension {
                    replan: None,
                    first: Some(TubePiece {
                        start: last.start,
                        ..first
                    }),
                    motion: None,
                    step: run.step,
                    span: Span::default(),
                    span_deviation: (0.0, 0.0),
                    span_stop: 0.0,
                    corner,
                    tail,
                    spans_before: 0,
                    start: t,
                },
            ));
        }
        // The new span, `c_{N−2}` to `w` as control points, from `B_{N−1}`
        // to `B_N`.
        let ctrl = [run.tail[1], run.tail[2], c_n, *w];
        let h = run.step;
        let new = cubic(&ctrl, h, dim);
        if self.piece(len.checked_sub(2)?)?.kind != TubePieceKind::Corner {
            return None;
        }
        // The window: the spans not begun, back to the arm's (kept) or at
        // most [`TUBE_STREAM_DENSE_WINDOW`] − 1 of them.
        let old = run.count - 3;
        let mut re = Replan {
            first: None,
            spans: 0,
            from: (0.0, 0.0),
            start: last.start,
            run_start: false,
        };
        // The window starts at the span whose start has the least
        // acceleration, the earliest of those (the run's start, or where
        // the plan cruises, at zero; else near the top of its speed): a
        // profile of §8 from a state of high acceleration may not be
        // allowed (its speed, the acceleration released, would pass the
        // profile's limit by the bound of `spline`'s stretches).
        let mut calm: Option<Replan> = None;
        for k in 0..old.min(TUBE_STREAM_DENSE_WINDOW - 1) {
            let Some(pos) = len.checked_sub(3 + 2 * k) else {
                break;
            };
            let Some(p) = self.piece(pos) else { break };
            if p.kind != TubePieceKind::Spline || p.start < now {
                break;
            }
            re.first = Some(pos);
            re.spans = k + 1;
            re.start = p.start;
            re.run_start = k + 1 == old;
            // Exactly at rest at the run's start.
            re.from = if re.run_start {
                (0.0, 0.0)
            } else {
                speed_at(p, 0.0)?
            };
            if calm.is_none_or(|c| libm::fabs(re.from.1) <= libm::fabs(c.from.1)) {
                calm = Some(re);
            }
        }
        // The latest span not begun, too: the state where the last profile
        // left the new one the fewest spans.
        let mut latest = re;
        if let Some(pos) = len.checked_sub(3) {
            if let Some(p) = self
                .piece(pos)
                .filter(|p| p.kind == TubePieceKind::Spline && p.start >= now && re.spans > 0)
            {
                latest = Replan {
                    first: Some(pos),
                    spans: 1,
                    start: p.start,
                    run_start: old == 1,
                    from: if old == 1 {
                        (0.0, 0.0)
                    } else {
                        speed_at(p, 0.0)?
                    },
                };
            }
        }
        let ctrl_pts = flat(&ctrl, dim);
        let head_pts = flat(&run.head, dim);
        let profile = |re: &Replan| -> Option<(Motion, f64)> {
            let total = (re.spans + 1) as f64 * h;
            let from_rest = re.from == (0.0, 0.0);
            let planned = self.rule.limits.with(dim, |limits| {
                let req = Request {
                    points: ctrl_pts.get(..4 * dim).unwrap_or(&[]),
                    dim,
                    limits,
                    shape: self.rule.shape,
                    tolerance: tol,
                    n: 4,
                };
                let head_req = Request {
                    points: head_pts.get(..3 * dim).unwrap_or(&[]),
                    n: 3,
                    ..req
                };
                let plan = |margin: f64| -> Option<(Motion, Limits)> {
                    let mut bounds = Bounds::default();
                    for k in 0..re.spans {
                        let pos = re.first? + 2 * k;
                        let span = self.piece(pos)?.spline;
                        let lo = if k == 0 && from_rest { -margin } else { 0.0 };
                        let d = spline::span_bounds(&head_req, &span, 1, lo, h, &mut bounds);
                        // The run's first span from rest: its start over the
                        // dip, against the run's first segments.
                        if k == 0 && re.run_start && !(d <= tol) {
                            return None;
                        }
                    }
                    let lo = if re.spans == 0 { -margin } else { 0.0 };
                    let d = spline::span_bounds(&req, &new, 1, lo, h + margin, &mut bounds);
                    if !(d <= tol) {
                        return None;
                    }
                    // Headroom below the cap, so that the next push, whose
                    // window's bounds may be a little tighter, can still start
                    // from the speed this profile cruises at; a state above
                    // the headroom keeps its speed as the profile's limit.
                    let cap = spline::speed_cap(&req, &bounds);
                    let top = cap * (1.0 - TUBE_STREAM_DENSE_HEADROOM);
                    let st = Stretch {
                        bounds,
                        length: total,
                        top: top.max(re.from.0).min(cap),
                        accel: 0.0,
                    };
                    let (_, lim) = spline::stretch_profile(&req, &st, re.from, (0.0, 0.0))?;
                    let (m, _) = spline::stretch_motion(&req, total, re.from, (0.0, 0.0), &lim)?;
                    Some((m, lim))
                };
                // The `sine` profile dips past its rest ends (design §3): the
                // end spans are bounded over twice the dip of the profile
                // planned without that margin, and the profile planned with
                // the wider bounds must dip no farther (as offline).
                let Some((m, lim)) = plan(0.0) else {
                    return Ok(None);
                };
                let dip = self.rule.shape.retrograde_dip(&lim);
                if !(dip > 0.0) {
                    return Ok(Some((m, 0.0)));
                }
                let margin = SPLINE_DIP_MARGIN * dip;
                Ok(plan(margin)
                    .filter(|(_, l)| self.rule.shape.retrograde_dip(l) <= margin)
                    .map(|(m, _)| (m, margin)))
            });
            planned.ok().flatten()
        };
        // Where the window's start allows no profile (the speed there,
        // its acceleration released, above the limit the window allows),
        // the earliest span not begun, then the latest; last, from rest at
        // `B_{N−1}`, where the plan stops now (the run goes on from there:
        // a tighter place ahead than the speed reached).
        let rest = Replan {
            first: None,
            spans: 0,
            from: (0.0, 0.0),
            start: last.start,
            run_start: false,
        };
        let mut found = None;
        for c in [calm.unwrap_or(re), re, latest, rest] {
            if let Some(x) = profile(&c) {
                found = Some((c, x));
                break;
            }
        }
        let (re, (motion, margin)) = found?;
        let duration = motion.duration();
        let b_n = knot(&run.tail[2], &c_n, w);
        let tail = self.off_line(&b_n, w, &b_n, (&c_n, w), on.duration())?;
        let end_at = re.start + duration;
        // The run's first span is set-up too (one span rest to rest, about
        // the line it replaces); from the second on, a push must reach `w`
        // sooner than stopping at `c_N` would.
        if run.count > 3 && !(end_at + tail.duration() < baseline) {
            return None;
        }
        // The new span's deviation, sampled and proven.
        let (measured, bound) = self
            .rule
            .limits
            .with(dim, |limits| {
                let req = Request {
                    points: ctrl_pts.get(..4 * dim).unwrap_or(&[]),
                    dim,
                    limits,
                    shape: self.rule.shape,
                    tolerance: tol,
                    n: 4,
                };
                let lo = if re.spans == 0 { -margin } else { 0.0 };
                let measured = spline::measure(&req, &new, 1, lo, h + margin);
                let bound =
                    spline::span_bounds(&req, &new, 1, lo, h + margin, &mut Bounds::default());
                Ok((measured, bound.max(measured)))
            })
            .ok()?;
        let near = to_segment(&b_n, &c_n, w, dim).min(to_segment(&b_n, &run.tail[2], &c_n, dim));
        let corner = TubePiece::spline_waypoint(c_n, dim, end_at, 0.0, near, near);
        Some((
            next,
            Extension {
                replan: re.first,
                first: None,
                motion: Some(motion),
                step: h,
                span: new,
                span_deviation: (measured, bound),
                span_stop: last.stop_duration,
                corner,
                tail,
                spans_before: re.spans,
                start: re.start,
            },
        ))
    }

    /// Writes an extension into the ring (room for two more pieces
    /// checked by the caller).
    pub(super) fn apply(&mut self, x: Extension) -> PushOutcome {
        self.write(x).unwrap_or(PushOutcome::Blended)
    }

    fn write(&mut self, x: Extension) -> Option<PushOutcome> {
        let dim = self.rule.dim;
        let len = self.ring.len();
        if let Some(first) = x.first {
            // The run's second way point: its first line ends at `B_1`.
            *self.piece_mut(len - 1)? = first;
            self.append(x.corner, x.corner.start);
            self.append(x.tail, x.corner.start);
            return Some(PushOutcome::Stops);
        }
        let m = x.motion?;
        let total = m.duration();
        let count = x.spans_before + 1;
        // Ring positions of the spans re-planned: from `replan` every
        // other one, then the old last line's slot for the new span.
        let pos_of = |k: usize| -> usize {
            match x.replan {
                Some(p) if k < x.spans_before => p + 2 * k,
                _ => len - 1,
            }
        };
        let mut t0 = 0.0;
        for k in 0..count {
            let pos = pos_of(k);
            let mut span = if k < x.spans_before {
                self.piece(pos)?.spline
            } else {
                x.span
            };
            span.u0 = k as f64 * x.step;
            span.reversed = false;
            span.length = count as f64 * x.step;
            span.t0 = t0;
            let t1 = if k + 1 == count {
                total
            } else {
                spline::reach_time(&m, &span, (k + 1) as f64 * x.step, t0, total)
            };
            span.duration = t1 - t0;
            let start = x.start + t0;
            if k > 0 {
                // The way point before this span: passed at speed.
                let speed =
                    spline::along(&m, &span, t0).map_or(0.0, |s| s.v) * derivative_norm(&span, dim);
                let wp = self.piece_mut(pos - 1)?;
                wp.start = start;
                wp.corner.s_in = speed;
                wp.corner.s_out = speed;
            }
            if k < x.spans_before {
                let p = self.piece_mut(pos)?;
                p.motion = Some(m);
                p.spline = span;
                p.start = start;
            } else {
                let (dev, bound) = x.span_deviation;
                let mut piece = TubePiece::spline_span(m, span, dim, start, dev, bound);
                piece.stop_duration = x.span_stop;
                *self.piece_mut(pos)? = piece;
            }
            t0 = t1;
        }
        let t = x.start + total;
        self.append(
            TubePiece {
                start: t,
                ..x.corner
            },
            t,
        );
        self.append(x.tail, t);
        Some(PushOutcome::Blended)
    }

    /// The line from rest at `a` to rest at `b` off the polyline by at
    /// most `off`'s distance to `seg` (a run's first line and its last):
    /// the distance to `seg` is convex along the chord and 0 at its other
    /// end (a way point), so the chord stays within that of it, plus what
    /// the profile overshoots past the chord's ends. `None` outside the
    /// tube. `stop` is the segment's rest-to-rest time (the baseline's).
    fn off_line(
        &self,
        a: &[f64; MAX_AXES],
        b: &[f64; MAX_AXES],
        off: &[f64; MAX_AXES],
        seg: (&[f64; MAX_AXES], &[f64; MAX_AXES]),
        stop: f64,
    ) -> Option<TubePiece> {
        let dim = self.rule.dim;
        let mut line = self.rule.rest_to_rest_between(a, b)?;
        let m = line.motion.as_ref()?;
        let bound = to_segment(off, seg.0, seg.1, dim) + overshoot(m, distance(a, b, dim));
        if !(bound <= self.rule.tolerance) {
            return None;
        }
        line.deviation = bound;
        line.deviation_bound = bound;
        line.stop_duration = stop;
        Some(line)
    }
}

/// `|x'(0)|` of a span under the norm (the speed along the path per unit
/// of parameter speed where it starts).
fn derivative_norm(span: &Span, dim: usize) -> f64 {
    let mut r = 0.0;
    for k in 0..dim.min(MAX_AXES) {
        r += span.c[1][k] * span.c[1][k];
    }
    libm::sqrt(r)
}

/// A push's extension of a dense run (what [`TubeStream::apply`] writes).
pub(super) struct Extension {
    replan: Option<usize>,
    /// The run's second way point: its first line, re-planned to `B_1`.
    first: Option<TubePiece>,
    motion: Option<Motion>,
    step: f64,
    span: Span,
    span_deviation: (f64, f64),
    span_stop: f64,
    corner: TubePiece,
    tail: TubePiece,
    spans_before: usize,
    start: f64,
}

impl Extension {
    /// Whether a piece it writes has a positive duration that does not
    /// advance its start time (design §1): the run as one (its spans are
    /// windows of one motion), its second way point's line, the corner and
    /// the line after it.
    pub(super) fn collapses(&self) -> bool {
        use crate::resolution::collapses;
        let (t, run) = match (&self.first, &self.motion) {
            (Some(first), _) => (self.corner.start, collapses(first.start, first.duration())),
            (None, Some(m)) => {
                let t = self.start + m.duration();
                (t, collapses(self.start, m.duration()))
            }
            (None, None) => (self.start, false),
        };
        run || collapses(t, self.corner.duration())
            || collapses(t + self.corner.duration(), self.tail.duration())
    }
}
