//! A stop that starts inside a blend (issue 8; design §5, "Stopping inside
//! a blend"): the blend's curve is kept and only the timing along it
//! changes. The blend's parameter runs as `σ(t) = σ0 + q(t)/(2ε)`, with
//! `q` a 1-D stop of the stream's shape from the blend's speed `s` to rest
//! (`w = q̇` from `s` down to 0), under reduced limits `a_w`, `j_w` for
//! which the chain-rule acceleration and jerk of `x(σ(t))` are checked to
//! stay within the path's ([`Room::holds`]). Where the stop runs past the
//! blend's end (`σ = 1`, zero acceleration on the curve) it goes on along
//! the outgoing line with the same 1-D profile.

use super::config::StreamLimits;
use super::MAX_STREAM_AXES;
use crate::blend::BlendShape;
use crate::limits::Limits;
use crate::path::Path;
use crate::quintic::{Quintic, State};
use crate::segment::{plan_segment_from, stop_distance_from, Case, Segment};
use crate::shape::Shape;
use crate::tolerance::STOP_POINT_ULPS;
use libm::{fabs, sqrt};

/// Sub-intervals of the stop on which the re-timed curve's acceleration
/// and jerk are bounded (design §5, "Stopping inside a blend"): on each,
/// from the profile's values at its ends and its own peaks, bounds that
/// hold for every instant inside (not samples).
const CHECKS: usize = 32;

/// Shares of the outgoing line's acceleration limit tried as the profile's
/// `a_w` (a higher one leaves less jerk for the coupling term
/// `3·w·ẇ/(2ε)`); for each, the largest share of its jerk limit that
/// passes the check is found by [`JERK_HALVINGS`] halvings, and the
/// quickest stop of all is kept.
const SHARES: [f64; 2] = [1.0, 0.5];

/// Halvings of the bisection on the jerk share of each [`SHARES`] entry.
const JERK_HALVINGS: u32 = 5;

/// Cruises at the blend's speed before braking tried, in parts of the
/// blend left: `k/CRUISES`, `k = 0..CRUISES`. Where the curve's own jerk
/// is near the limit just ahead (a blend at its jerk cap), braking later,
/// where the curve straightens (`f'', f''' → 0` at the blend's end for
/// `k = 5`), can come to rest sooner.
const CRUISES: usize = 4;

/// A stop along a blend's curve: its geometry, where on it the stop
/// starts, and the 1-D profile `q(t)` of the re-timing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Brake {
    dim: usize,
    /// The corner's way point `p1`.
    corner: [f64; MAX_STREAM_AXES],
    /// Incoming and outgoing unit directions.
    u1: [f64; MAX_STREAM_AXES],
    u2: [f64; MAX_STREAM_AXES],
    eps: f64,
    blend: BlendShape,
    sigma0: f64,
    /// `q`: from `(0, s, 0)` to rest; on the blend while `q ≤ 2ε(1 − σ0)`.
    profile: Segment,
}

/// The corner's geometry and the path's limits, to check a re-timing.
struct Room<'a> {
    limits: &'a StreamLimits,
    dim: usize,
    du: [f64; MAX_STREAM_AXES],
    /// `max(|u1_k|, |u2_k|)`: bounds `|g_k|`, `g = u1 + Δu·f'`.
    g: [f64; MAX_STREAM_AXES],
    /// `|Δu|`.
    d: f64,
    eps: f64,
    blend: BlendShape,
    sigma0: f64,
}

impl Room<'_> {
    /// Whether the curve re-timed by `q` (from `σ0`; past `σ = 1` on the
    /// outgoing line) keeps every acceleration and jerk within the limits
    /// (design §5, "Stopping inside a blend"). On each of [`CHECKS`]
    /// sub-intervals of length `h`: `w ≤ W`, `|ẇ| ≤ Ẇ`, `|ẅ| ≤ J̈` (from the
    /// ends' values and the profile's peaks: a derivative moves at most at
    /// the next one's peak rate) and `σ` within the range `q` can reach;
    /// then `a = ẇ·g + (w²/2ε)·Δu·f''` and `j = ẅ·g + (3wẇ/2ε)·Δu·f'' +
    /// (w³/4ε²)·Δu·f'''` are bounded with the largest `|f''|`, `|f'''|` over
    /// that range. The line's own `a = ẇ·u2`, `j = ẅ·u2` are within these.
    fn holds(&self, q: &Segment) -> bool {
        let peak = |f: fn(&Quintic) -> f64| q.pieces().iter().map(f).fold(0.0f64, f64::max);
        let (v_top, a_top, j_top) = (
            peak(Quintic::max_abs_velocity),
            peak(Quintic::max_abs_acceleration),
            peak(Quintic::max_abs_jerk),
        );
        // The velocity w·g: |g| ≤ 1 in norm, |g_k| ≤ G_k per axis.
        let v_ok = match self.limits {
            StreamLimits::Norm(l) => v_top <= l.max_velocity(),
            StreamLimits::PerAxis { v, .. } => self
                .g
                .iter()
                .zip(v)
                .take(self.dim)
                .all(|(g, vm)| v_top * g <= *vm),
        };
        if !v_ok {
            return false;
        }
        let total = q.duration();
        let h = total / CHECKS as f64;
        let eps = self.eps;
        let mut a_end = q.at(0.0);
        for m in 1..=CHECKS {
            let b_end = q.at(if m == CHECKS { total } else { h * m as f64 });
            let w_top = (a_end.v.max(b_end.v) + 0.5 * a_top * h).min(v_top);
            let wd_top = (fabs(a_end.a).max(fabs(b_end.a)) + 0.5 * j_top * h).min(a_top);
            // q is v_top-Lipschitz: within v_top·h/2 of its ends' middle.
            let q_mid = 0.5 * (a_end.p + b_end.p);
            let to_sigma = |x: f64| (self.sigma0 + x / (2.0 * eps)).clamp(0.0, 1.0);
            let lo = to_sigma(q_mid - 0.5 * v_top * h);
            let hi = to_sigma(q_mid + 0.5 * v_top * h);
            let f3 = self.blend.max_f3_on(lo, hi);
            // |f''| over the range: at its ends, plus f''' times half its
            // width (f'' is max|f'''|-Lipschitz there), within max|f''|.
            let f2_end = |x: f64| fabs(self.blend.eval(x)[2]);
            let f2 = (f2_end(lo).max(f2_end(hi)) + 0.5 * f3 * (hi - lo)).min(self.blend.max_f2);
            let r = w_top / eps;
            // Per unit of |Δu| (per axis: of du_k): the curve's acceleration,
            // and the coupling plus the curve's jerk.
            let ca = 0.5 * w_top * r * f2;
            let cj = 1.5 * wd_top * r * f2 + 0.25 * w_top * r * r * f3;
            let ok = match self.limits {
                StreamLimits::Norm(l) => {
                    // |a|² ≤ Ẇ²·G² + 2·Ẇ·A·(D·C) + A² (|g| ≤ G, g·Δu = D²(f' − 1/2),
                    // f' monotone: C at an end of the range), and so for j.
                    let f1 = |x: f64| fabs(self.blend.eval(x)[1] - 0.5);
                    let dc = self.d * f1(lo).max(f1(hi));
                    // |g|² = 1 − |Δu|²·f'(1 − f') (u1·Δu = −|Δu|²/2): below 1
                    // inside the blend; f'(1 − f') is concave in f' and f'
                    // monotone, so its least value on the range, and the
                    // largest |g|, is at an end (design §5).
                    let g2 = |x: f64| {
                        let f = self.blend.eval(x)[1];
                        1.0 - self.d * self.d * f * (1.0 - f)
                    };
                    let g2 = g2(lo).max(g2(hi)).clamp(0.0, 1.0);
                    let sq = |x: f64, y: f64| x * x * g2 + 2.0 * x * y * dc + y * y;
                    let (ma, mj) = (l.max_acceleration(), l.max_jerk());
                    sq(wd_top, ca * self.d) <= ma * ma && sq(j_top, cj * self.d) <= mj * mj
                }
                StreamLimits::PerAxis { a, j, .. } => self
                    .g
                    .iter()
                    .zip(&self.du)
                    .zip(a.iter().zip(j))
                    .take(self.dim)
                    .all(|((g, du), (am, jm))| {
                        wd_top * g + ca * du <= *am && j_top * g + cj * du <= *jm
                    }),
            };
            if !ok {
                return false;
            }
            a_end = b_end;
        }
        true
    }
}

impl Brake {
    /// The quickest stop along the blend that holds path-local time `tau`
    /// (`None` outside blends, and where no re-timing passes the check,
    /// fits before the end of the outgoing line and beats finishing the
    /// blend: its rest plus the quickest stop from `s`). Bounded work:
    /// [`CRUISES`] × [`SHARES`] × (1 + [`JERK_HALVINGS`]) = 48 segment plans,
    /// each checked on [`CHECKS`] stretches.
    pub(super) fn plan(
        path: &Path<'_>,
        tau: f64,
        limits: &StreamLimits,
        shape: Shape,
    ) -> Option<Brake> {
        let dim = path.dim();
        let n = path.len();
        let i = (1..n.saturating_sub(1)).find(|&i| {
            path.waypoint(i)
                .is_some_and(|w| w.blend_duration > 0.0 && tau >= w.t0 && tau < w.line_t0)
        })?;
        let w = path.waypoint(i)?;
        let prev = path.waypoint(i - 1)?;
        let blend = w.blend?;
        let (s, eps) = (w.speed, w.eps);
        if !(s > 0.0 && eps > 0.0) {
            return None;
        }
        let sigma0 = ((tau - w.t0) / w.blend_duration).clamp(0.0, 1.0);
        let (a, c, b) = (path.point(i - 1)?, path.point(i)?, path.point(i + 1)?);
        let mut corner = [0.0; MAX_STREAM_AXES];
        let (mut u1, mut u2) = ([0.0; MAX_STREAM_AXES], [0.0; MAX_STREAM_AXES]);
        let mut room = Room {
            limits,
            dim,
            du: [0.0; MAX_STREAM_AXES],
            g: [0.0; MAX_STREAM_AXES],
            d: 0.0,
            eps,
            blend,
            sigma0,
        };
        for k in 0..dim {
            let (pa, pc, pb) = (*a.get(k)?, *c.get(k)?, *b.get(k)?);
            let (x1, x2) = ((pc - pa) / prev.length, (pb - pc) / w.length);
            *corner.get_mut(k)? = pc;
            *u1.get_mut(k)? = x1;
            *u2.get_mut(k)? = x2;
            *room.du.get_mut(k)? = fabs(x2 - x1);
            *room.g.get_mut(k)? = fabs(x1).max(fabs(x2));
        }
        room.d = sqrt(room.du.iter().map(|x| x * x).sum::<f64>());
        // The curve left, in units of q, and the outgoing line's straight
        // part after it (to the next blend, or to the next way point).
        let on_blend = 2.0 * eps * (1.0 - sigma0);
        let line = w.line?;
        let straight = line.control_points().last().map_or(0.0, |c| c.p);
        let along = w.limits?;
        let start = State {
            p: 0.0,
            v: s,
            a: 0.0,
            j: 0.0,
        };
        // The profile under (a_w, j_w) after a cruise of `cruise` at s, if
        // it fits before the line's end (the segment from zero acceleration
        // plans a length beyond the stop as a cruise first, design §4).
        let profile = |cruise: f64, a_w: f64, j_w: f64| -> Option<Segment> {
            // The line's vmax, not s: `Sine` then starts within its usable
            // speed (design §3) and plans in closed form; the velocity of
            // the curve is checked with the profile's peak speed.
            let lim = Limits::new(along.max_velocity().max(s), a_w, j_w).ok()?;
            let (need, _) = stop_distance_from(&lim, shape, s, 0.0);
            let length = (cruise + need) * (1.0 + STOP_POINT_ULPS);
            if !(length <= on_blend + straight) {
                return None;
            }
            let q = plan_segment_from(&start, length, 0.0, &lim, shape).ok()?;
            (q.case() != Case::Reverses).then_some(q)
        };
        let mut best: Option<Segment> = None;
        for k in 0..CRUISES {
            let cruise = on_blend * k as f64 / CRUISES as f64;
            for share in SHARES {
                let a_w = share * along.max_acceleration();
                // Bisection on the jerk share: the largest that holds.
                let (mut lo, mut hi) = (0.0, 1.0);
                let mut found: Option<Segment> = None;
                for step in 0..=JERK_HALVINGS {
                    let x = if step == 0 { hi } else { 0.5 * (lo + hi) };
                    match profile(cruise, a_w, x * along.max_jerk()).filter(|q| room.holds(q)) {
                        Some(q) => {
                            found = Some(q);
                            lo = x;
                            if step == 0 {
                                break;
                            }
                        }
                        None => hi = x,
                    }
                }
                if let Some(q) = found {
                    if best.is_none_or(|b| q.duration() < b.duration()) {
                        best = Some(q);
                    }
                }
            }
        }
        let profile = best?;
        // The stop after the blend's end takes at least the blend's rest
        // and the quickest stop from s on the outgoing line.
        let later = (w.line_t0 - tau) + stop_distance_from(&along, shape, s, 0.0).1;
        if !(profile.duration() < later) {
            return None;
        }
        Some(Brake {
            dim,
            corner,
            u1,
            u2,
            eps,
            blend,
            sigma0,
            profile,
        })
    }

    /// Duration from the stop's start to rest.
    pub(super) fn duration(&self) -> f64 {
        self.profile.duration()
    }

    /// The state `t` after the stop's start, in the stream's `dim` axes: on
    /// the blend `x(σ)` with `σ = σ0 + q/(2ε)` and the chain rule
    /// (`w = q̇`), on the outgoing line `p1 + u2·(ε + q − 2ε(1 − σ0))`.
    pub(super) fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        let q = self.profile.at(t.min(self.duration()));
        let eps = self.eps;
        let on_blend = 2.0 * eps * (1.0 - self.sigma0);
        let outs = p
            .iter_mut()
            .zip(v.iter_mut())
            .zip(a.iter_mut())
            .zip(j.iter_mut())
            .take(self.dim);
        let dirs = self.corner.iter().zip(&self.u1).zip(&self.u2);
        if q.p < on_blend {
            let sigma = (self.sigma0 + q.p / (2.0 * eps)).clamp(0.0, 1.0);
            let [f0, f1, f2, f3] = self.blend.eval(sigma);
            // w²/(2ε), 3·w·ẇ/(2ε) and w³/(4ε²) through r = w/ε (no w² that
            // could overflow, as `Path::at`'s blend).
            let r = q.v / eps;
            let (ca, cc, cj) = (0.5 * q.v * r, 1.5 * q.a * r, 0.25 * q.v * r * r);
            for ((((op, ov), oa), oj), ((c, u1), u2)) in outs.zip(dirs) {
                let du = u2 - u1;
                let g = u1 + du * f1;
                *op = c + eps * u1 * (2.0 * sigma - 1.0) + 2.0 * eps * du * f0;
                *ov = q.v * g;
                *oa = q.a * g + ca * du * f2;
                *oj = q.j * g + cc * du * f2 + cj * du * f3;
            }
        } else {
            let along = eps + (q.p - on_blend);
            for ((((op, ov), oa), oj), ((c, _), u2)) in outs.zip(dirs) {
                *op = c + u2 * along;
                *ov = u2 * q.v;
                *oa = u2 * q.a;
                *oj = u2 * q.j;
            }
        }
    }

    /// Where the stop comes to rest, into `out` (`dim` numbers): its state
    /// at its end, exactly as [`Brake::at`] gives it.
    pub(super) fn rest_point(&self, out: &mut [f64]) {
        let mut scratch = [[0.0; MAX_STREAM_AXES]; 3];
        let [v, a, j] = &mut scratch;
        self.at(self.duration(), out, v, a, j);
    }
}
