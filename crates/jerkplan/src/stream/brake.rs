//! A stop that starts inside a blend (issue 8; design §5, "Stopping inside
//! a blend"): the blend's curve is kept and only the timing along it
//! changes. The blend's parameter runs as `σ(t) = σ0 + q(t)/(2ε)`, with
//! `q` a 1-D stop of the stream's shape from the blend's speed `s` to rest
//! (`w = q̇` from `s` down to 0), under reduced limits `a_w`, `j_w` chosen
//! so that the chain-rule acceleration and jerk of `x(σ(t))` stay within
//! the path's. Where the stop runs past the blend's end (`σ = 1`, zero
//! acceleration on the curve) it goes on along the outgoing line with the
//! same 1-D profile.

use super::config::StreamLimits;
use super::MAX_STREAM_AXES;
use crate::blend::BlendShape;
use crate::limits::Limits;
use crate::path::Path;
use crate::quintic::State;
use crate::segment::{plan_segment_from, stop_distance_from, Case, Segment};
use crate::shape::Shape;
use crate::tolerance::{LIMIT_RELATIVE, STOP_POINT_ULPS};
use libm::{fabs, sqrt};

/// How many parts of the blend's rest `[σ0, 1]` the stop may be planned to
/// run through: `[σ0, σ0 + (1 − σ0)·k/N]`, `k = 1..N`. A shorter part has a
/// smaller curve jerk to share (`max |f'''|` over it), so a quicker stop,
/// if the stop ends inside it; each candidate is checked, not assumed.
const PARTS: usize = 8;

/// Shares of the acceleration left beside the curve's own (`a_w` of its
/// largest) tried for the stop: a higher `a_w` leaves less jerk (the
/// coupling term `3·w·ẇ/(2ε)`), and the quickest of them is kept.
const SHARES: [f64; 6] = [1.0, 0.8, 0.6, 0.45, 0.3, 0.2];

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

/// The limits `(a_w, j_w)` of `q` that keep the re-timed curve within
/// `limits` while the stop runs through `[σ0, σ_h]` of the blend at speeds
/// `w ≤ s` (design §5, "Stopping inside a blend"), for each share of
/// [`SHARES`]; `None` where the curve leaves no room.
struct Room<'a> {
    limits: &'a StreamLimits,
    dim: usize,
    du: [f64; MAX_STREAM_AXES],
    /// `max(|u1_k|, |u2_k|)`: bounds `|g_k|`, `g = u1 + Δu·f'`.
    g: [f64; MAX_STREAM_AXES],
    /// `|Δu|`.
    d: f64,
    s: f64,
    eps: f64,
    blend: BlendShape,
}

impl Room<'_> {
    /// `(a_w, j_w)` over `[σ0, σ_h]` with `a_w = share·(its largest)`.
    fn at(&self, sigma0: f64, sigma_h: f64, share: f64) -> Option<(f64, f64)> {
        let (s, r) = (self.s, self.s / self.eps);
        let f2 = self.blend.max_f2;
        let f3 = self.blend.max_f3_on(sigma0, sigma_h);
        // Coefficients of the bounds: curve acceleration (s²/2ε)·|Δu|·f2,
        // the coupling 3·w·ẇ/(2ε)·|Δu|·f2 ≤ k·a_w, curve jerk
        // (s³/4ε²)·|Δu|·f3 (per unit of |Δu|).
        let (ca, ck, cj) = (0.5 * s * r * f2, 1.5 * r * f2, 0.25 * s * r * r * f3);
        match self.limits {
            StreamLimits::Norm(l) => {
                // |a|² ≤ a_w² + 2·a_w·A·(D·C) + A², |j|² ≤ j_w² + 2·j_w·B·(D·C)
                // + B², with C = max|f' − 1/2| (f' is monotone: at an end).
                let f1 = |x: f64| fabs(self.blend.eval(x)[1] - 0.5);
                let dc = self.d * f1(sigma0).max(f1(sigma_h));
                let room = |total: f64, used: f64| {
                    if !(used < total) {
                        return 0.0;
                    }
                    sqrt(total * total - used * used * (1.0 - dc * dc)) - used * dc
                };
                let a_w = share * room(l.max_acceleration(), ca * self.d);
                let j_w = room(l.max_jerk(), (ck * a_w + cj) * self.d);
                (a_w > 0.0 && j_w > 0.0).then_some((a_w, j_w))
            }
            StreamLimits::PerAxis { a, j, .. } => {
                // |a_k| ≤ a_w·g_k + A·du_k, |j_k| ≤ j_w·g_k + (k·a_w + J)·du_k.
                let axes = || {
                    self.g
                        .iter()
                        .zip(&self.du)
                        .zip(a.iter().zip(j))
                        .take(self.dim)
                        .filter(|((g, _), _)| **g > 0.0)
                };
                let a_top = axes().fold(f64::INFINITY, |m, ((g, du), (am, _))| {
                    m.min((am - ca * du) / g)
                });
                let a_w = share * a_top;
                let j_w = axes().fold(f64::INFINITY, |m, ((g, du), (_, jm))| {
                    m.min((jm - (ck * a_w + cj) * du) / g)
                });
                (a_w > 0.0 && a_w.is_finite() && j_w > 0.0 && j_w.is_finite()).then_some((a_w, j_w))
            }
        }
    }
}

impl Brake {
    /// The quickest stop along the blend that holds path-local time `tau`
    /// (`None` outside blends, and where no re-timing fits before the end
    /// of the outgoing line or beats `later`, the time to rest of the stop
    /// after the blend's end, from `tau`). Bounded work: [`PARTS`] ×
    /// [`SHARES`] closed-form stop distances and one segment plan.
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
            s,
            eps,
            blend,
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
        let mut best: Option<(f64, f64, Limits)> = None;
        for part in 1..=PARTS {
            let sigma_h = if part == PARTS {
                1.0
            } else {
                sigma0 + (1.0 - sigma0) * part as f64 / PARTS as f64
            };
            for share in SHARES {
                let Some((a_w, j_w)) = room.at(sigma0, sigma_h, share) else {
                    continue;
                };
                let Ok(lim) = Limits::new(s, a_w, j_w) else {
                    continue;
                };
                let (need, t) = stop_distance_from(&lim, shape, s, 0.0);
                let length = need * (1.0 + STOP_POINT_ULPS);
                // Inside the part its limits were derived for; the last part
                // may go on along the outgoing line.
                let fits = if part == PARTS {
                    length <= on_blend + straight
                } else {
                    length <= 2.0 * eps * (sigma_h - sigma0)
                };
                if fits && best.is_none_or(|(_, bt, _)| t < bt) {
                    best = Some((length, t, lim));
                }
            }
        }
        let (length, t, lim) = best?;
        // The stop after the blend's end takes at least the blend's rest
        // and the quickest stop from s on the outgoing line.
        let later = (w.line_t0 - tau)
            + w.limits
                .map_or(0.0, |l| stop_distance_from(&l, shape, s, 0.0).1);
        if !(t < later) {
            return None;
        }
        let start = State {
            p: 0.0,
            v: s,
            a: 0.0,
            j: 0.0,
        };
        let profile = plan_segment_from(&start, length, 0.0, &lim, shape).ok()?;
        // The bounds assume 0 ≤ w ≤ s and |ẇ| ≤ a_w, |ẅ| ≤ j_w: the segment
        // planner's promise (design §7), checked on its pieces.
        let over = |x: f64, m: f64| x > m * (1.0 + LIMIT_RELATIVE);
        let broken = profile.case() == Case::Reverses
            || profile.pieces().iter().any(|q| {
                over(q.max_abs_velocity(), s)
                    || over(q.max_abs_acceleration(), lim.max_acceleration())
                    || over(q.max_abs_jerk(), lim.max_jerk())
            });
        if broken {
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
