//! Dense polylines in tube mode (design §14, "Dense polylines: one
//! spline"): a C2 cubic spline `x(u)` through every way point of a run,
//! parameterised by cumulative chord length `u`, played as `x(u(t))` with
//! `u(t)` ONE 1-D rest-to-rest profile of design §8 over the run's whole
//! length. So the path keeps its speed and its normal acceleration `v²κ`
//! through the way points, where tube mode's lines and corners meet at zero
//! acceleration. Runs meet at rest at the sharp corners where one spline
//! would leave the tube (the splits of `plan`).
//!
//! By the chain rule (`'` is `d/du`, dots `d/dt`)
//!
//! ```text
//! v = x'·u̇,  a = x'·ü + x''·u̇²,  j = x'·u⃛ + 3·x''·u̇·ü + x'''·u̇³,
//! ```
//!
//! so with `D1 ≥ |x'|`, `D2 ≥ |x''|`, `D3 ≥ |x'''|` over the whole spline
//! (norms under norm limits, per axis under per-axis limits) and the 1-D
//! profile's limits `V`, `A`, `J` (hard, design §7) every limit holds when
//!
//! ```text
//! D1·V ≤ vmax,  D1·A + D2·V² ≤ amax,  D1·J + 3·D2·V·A + D3·V³ ≤ jmax.
//! ```
//!
//! The bounds are proven per cubic: `x'` is a quadratic, bounded by its
//! three Bernstein coefficients (the curve lies in their convex hull, and a
//! norm or an absolute value is convex); `x''` is linear, largest at an end;
//! `x'''` is constant. The spline's distance to the polyline is bounded the
//! same way: a cubic lies in the convex hull of its four Bernstein control
//! points, and the distance to its chord is convex, so at most the control
//! points' largest. The first and last cubics are bounded over an interval
//! longer by [`SPLINE_DIP_MARGIN`] times the `sine` profile's retrograde
//! dip at rest (design §3), which the chosen profile must not pass.
//!
//! No allocation: the tridiagonal system of the spline's second
//! derivatives is solved in the tube's own storage, the way point slots
//! holding its sweep, and every span's cubic then lives in its segment's
//! slot.

use crate::limits::Limits;
use crate::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target, MAX_AXES};
use crate::path::PathLimits;
use crate::shape::Shape;
use crate::tolerance::{SPLINE_DIP_MARGIN, SPLINE_LIMIT_MARGIN};
use crate::tube::TubePiece;
use libm::sqrt;

/// The profile speeds the spline's limit search starts from, as
/// `1 − k/SPLINE_SPEEDS` of the largest the bounds allow (design §14).
pub const SPLINE_SPEEDS: usize = 16;

/// The shares of the acceleration budget left at a speed that the search
/// tries, `k/SPLINE_SHARES` for `k` from 1 to it (the rest goes to the
/// jerk term's `3·D2·V·A`).
pub const SPLINE_SHARES: usize = 16;

/// The relative steps of the local search that refines the best grid
/// point's speed and share (each tried `±`, one round each).
pub const SPLINE_SEARCH_STEPS: [f64; 6] = [0.03, 0.015, 0.007_5, 0.003_75, 0.001_875, 0.000_937_5];

/// How many times a run may be split where one span's derivative bounds
/// cap its speed (design §14, dense polylines); each split is tried at both
/// ends of that span and kept only if the two runs are faster.
pub const SPLINE_TIME_SPLITS: usize = 16;

/// Bisection steps finding when the profile reaches a way point.
pub const SPLINE_BISECTION_STEPS: usize = 64;

/// Samples per half span of a way point's reported deviation (then refined
/// by a golden section search).
pub const SPLINE_DEVIATION_SAMPLES: usize = 16;

/// Golden-section steps refining a reported deviation.
const SPLINE_GOLDEN_STEPS: usize = 40;

/// The golden section's inner ratio, `(√5 − 1)/2`.
const GOLDEN: f64 = 0.618_033_988_749_894_8;

/// One cubic span of the spline, kept in its segment's slot of the tube's
/// storage: `x(w) = c[0] + c[1]·w + c[2]·w² + c[3]·w³` for `w = u − u0`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Span {
    pub(crate) c: [[f64; MAX_AXES]; 4],
    /// The spline parameter at the span's start (its way point's
    /// cumulative chord length).
    pub(crate) u0: f64,
    /// When the span starts in its run's profile (the profile's time).
    pub(crate) t0: f64,
    /// How long the profile takes over the span.
    pub(crate) duration: f64,
    /// In a way point's slot while the spline is solved: the path stops
    /// there (the runs' split).
    pub(crate) stop: bool,
}

impl Span {
    /// `x`, `x'`, `x''`, `x'''` of axis `k` at `w`.
    fn derivatives(&self, k: usize, w: f64) -> [f64; 4] {
        let [c0, c1, c2, c3] = [0, 1, 2, 3].map(|i| self.c[i][k]);
        [
            c0 + w * (c1 + w * (c2 + w * c3)),
            c1 + w * (2.0 * c2 + 3.0 * w * c3),
            2.0 * c2 + 6.0 * w * c3,
            6.0 * c3,
        ]
    }

    /// The point at `w` into `x`.
    fn point(&self, dim: usize, w: f64) -> [f64; MAX_AXES] {
        let mut x = [0.0; MAX_AXES];
        for (k, xk) in x.iter_mut().enumerate().take(dim) {
            *xk = self.derivatives(k, w)[0];
        }
        x
    }
}

/// The state at `t` from the span's start of the span played by its run's
/// profile `m` (the chain rule of the module's docs), into the caller's
/// arrays, each as far as it is long.
#[allow(clippy::too_many_arguments)]
pub(crate) fn eval(
    m: &Motion,
    span: &Span,
    dim: usize,
    t: f64,
    p: &mut [f64],
    v: &mut [f64],
    a: &mut [f64],
    j: &mut [f64],
) {
    let Some(s) = m.axis_at(0, span.t0 + t) else {
        return;
    };
    let w = s.p - span.u0;
    for k in 0..dim.min(MAX_AXES) {
        let [x, x1, x2, x3] = span.derivatives(k, w);
        let out = [
            x,
            x1 * s.v,
            x1 * s.a + x2 * s.v * s.v,
            x1 * s.j + 3.0 * x2 * s.v * s.a + x3 * s.v * s.v * s.v,
        ];
        for (o, y) in [&mut *p, &mut *v, &mut *a, &mut *j].into_iter().zip(out) {
            if let Some(o) = o.get_mut(k) {
                *o = y;
            }
        }
    }
}

/// What the spline is planned from.
pub(crate) struct Request<'p, 'l> {
    pub(crate) points: &'p [f64],
    pub(crate) dim: usize,
    pub(crate) limits: &'p PathLimits<'l>,
    pub(crate) shape: Shape,
    pub(crate) tolerance: f64,
    pub(crate) n: usize,
}

/// Bounds on `|x'|`, `|x''|`, `|x'''|`: one entry under norm limits, one
/// per axis under per-axis limits.
#[derive(Clone, Copy, Default)]
struct Bounds {
    d: [[f64; MAX_AXES]; 3],
}

impl Request<'_, '_> {
    fn point(&self, i: usize) -> [f64; MAX_AXES] {
        let mut p = [0.0; MAX_AXES];
        for (x, y) in p.iter_mut().zip(
            self.points
                .get(i * self.dim..(i + 1) * self.dim)
                .unwrap_or(&[]),
        ) {
            *x = *y;
        }
        p
    }

    /// Segment `i`'s unit direction and length.
    fn segment(&self, i: usize) -> ([f64; MAX_AXES], f64) {
        let (p, q) = (self.point(i), self.point(i + 1));
        let mut u = [0.0; MAX_AXES];
        for ((x, a), b) in u.iter_mut().zip(&p).zip(&q) {
            *x = b - a;
        }
        let len = norm(&u, self.dim);
        for x in &mut u {
            *x /= len;
        }
        (u, len)
    }

    /// How many bound entries: 1 (the norms) or one per axis.
    fn entries(&self) -> usize {
        match self.limits {
            PathLimits::Norm(_) => 1,
            PathLimits::PerAxis(_) => self.dim,
        }
    }

    /// Entry `i`'s limits `(vmax, amax, jmax)`, shrunk by
    /// [`SPLINE_LIMIT_MARGIN`] for the round-off of the chain rule.
    fn limit(&self, i: usize) -> [f64; 3] {
        let l = match self.limits {
            PathLimits::Norm(l) => [l.max_velocity(), l.max_acceleration(), l.max_jerk()],
            PathLimits::PerAxis(a) => {
                let get = |s: &[f64]| s.get(i).copied().unwrap_or(f64::NAN);
                [
                    get(a.max_velocity()),
                    get(a.max_acceleration()),
                    get(a.max_jerk()),
                ]
            }
        };
        l.map(|x| x * (1.0 - SPLINE_LIMIT_MARGIN))
    }

    /// Raises `b` to cover a vector (the norm, or each axis's magnitude).
    fn cover(&self, b: &mut [f64; MAX_AXES], x: &[f64; MAX_AXES]) {
        match self.limits {
            PathLimits::Norm(_) => b[0] = b[0].max(norm(x, self.dim)),
            PathLimits::PerAxis(_) => {
                for (bk, xk) in b.iter_mut().zip(x).take(self.dim) {
                    *bk = bk.max(libm::fabs(*xk));
                }
            }
        }
    }

    /// The distance from `x` to segment `i`.
    fn distance(&self, i: usize, x: &[f64; MAX_AXES]) -> f64 {
        let (a, b) = (self.point(i), self.point(i + 1));
        let (mut ab, mut ax) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
        for k in 0..self.dim.min(MAX_AXES) {
            ab[k] = b[k] - a[k];
            ax[k] = x[k] - a[k];
        }
        let den: f64 = ab.iter().map(|v| v * v).sum();
        let s = ab.iter().zip(&ax).map(|(p, q)| p * q).sum::<f64>() / den;
        let s = if s > 1.0 {
            1.0
        } else if s > 0.0 {
            s
        } else {
            0.0
        };
        let mut d = [0.0; MAX_AXES];
        for k in 0..MAX_AXES {
            d[k] = ax[k] - s * ab[k];
        }
        norm(&d, self.dim)
    }

    /// The distance from `x` to the polyline near segment `i` (the nearest
    /// of segments `i − 1` to `i + 1`, at least the true distance).
    fn near_distance(&self, i: usize, x: &[f64; MAX_AXES]) -> f64 {
        let mut d = self.distance(i, x);
        if i > 0 {
            d = d.min(self.distance(i - 1, x));
        }
        if i + 2 < self.n {
            d = d.min(self.distance(i + 1, x));
        }
        d
    }
}

fn norm(x: &[f64; MAX_AXES], dim: usize) -> f64 {
    sqrt(x.iter().take(dim).map(|v| v * v).sum())
}

/// Plans the spline path of `req` into `pieces` (the tube's `2·n − 3`
/// slots: span `i` in slot `2i`, way point `i` in slot `2i − 1` as a
/// corner of zero duration that reports the spline's distance to the
/// polyline near it) and returns its duration; `None` where no run of way
/// points gets a spline, or there is no interior way point.
///
/// Runs: the spline is split at way points (the path stops there, at
/// rest) until every span's proven distance to the polyline is within the
/// tolerance: the worst span's end way point with the larger turn becomes
/// a stop, the splines are solved again (at most `n − 2` times). Each run
/// is then one spline played by one rest-to-rest profile, or, where that is
/// not faster, `stop_line`'s rest-to-rest lines (the tube's baseline).
pub(crate) fn plan(
    req: &Request<'_, '_>,
    pieces: &mut [TubePiece],
    stop_line: &dyn Fn(usize) -> Option<TubePiece>,
) -> Option<f64> {
    let n = req.n;
    if n < 3 || pieces.len() < 2 * n - 3 {
        return None;
    }
    let dim = req.dim.min(MAX_AXES);
    for k in 1..n - 1 {
        pieces.get_mut(2 * k - 1)?.spline.stop = false;
    }
    for _ in 0..n - 1 {
        solve(req, pieces)?;
        // The worst span outside the tube (a bound that is not a number
        // counts as the worst).
        let mut worst: Option<(f64, usize)> = None;
        for i in 0..n - 1 {
            let (_, h) = req.segment(i);
            let b = span_bounds(req, &span(pieces, i), i, 0.0, h, &mut Bounds::default());
            let b = if b.is_nan() { f64::INFINITY } else { b };
            if b > req.tolerance && worst.is_none_or(|(w, _)| b > w) {
                worst = Some((b, i));
            }
        }
        let Some((_, i)) = worst else { break };
        let turn = |k: usize| {
            let (u, _) = req.segment(k - 1);
            let (w, _) = req.segment(k);
            1.0 - u.iter().zip(&w).map(|(x, y)| x * y).sum::<f64>()
        };
        let split = [i, i + 1]
            .into_iter()
            .filter(|&k| !is_stop(pieces, n, k))
            .fold(None, |best: Option<usize>, k| match best {
                Some(b) if turn(b) >= turn(k) => Some(b),
                _ => Some(k),
            })?;
        pieces.get_mut(2 * split - 1)?.spline.stop = true;
    }
    // Where one place slows a whole run (its spans' derivative bounds cap
    // the run's speed): stop at an end of the span with the lowest cap, if
    // the two runs that makes are faster than the one, at most
    // [`SPLINE_TIME_SPLITS`] times; the first split that does not help
    // ends it.
    for _ in 0..SPLINE_TIME_SPLITS {
        let Some(i) = tightest_span(req, pieces) else {
            break;
        };
        let (a, b) = run_of(pieces, n, i);
        let before = run_time(req, pieces, a, b, stop_line)?;
        let mut best: Option<(f64, usize)> = None;
        for k in [i, i + 1] {
            if is_stop(pieces, n, k) {
                continue;
            }
            pieces.get_mut(2 * k - 1)?.spline.stop = true;
            solve(req, pieces)?;
            let t =
                run_time(req, pieces, a, k, stop_line)? + run_time(req, pieces, k, b, stop_line)?;
            if t < before && best.is_none_or(|(bt, _)| t < bt) {
                best = Some((t, k));
            }
            pieces.get_mut(2 * k - 1)?.spline.stop = false;
        }
        let Some((_, k)) = best else {
            solve(req, pieces)?;
            break;
        };
        pieces.get_mut(2 * k - 1)?.spline.stop = true;
        solve(req, pieces)?;
    }
    // Run by run: a spline where it is faster than stopping.
    let mut total = 0.0;
    let mut any = false;
    let mut a = 0;
    while a < n - 1 {
        let b = (a + 1..n).find(|&k| is_stop(pieces, n, k)).unwrap_or(n - 1);
        let mut stop = 0.0;
        for i in a..b {
            stop += stop_line(i)?.duration();
        }
        let spline = run(req, pieces, a, b).filter(|(m, ..)| m.duration() < stop);
        if let Some((profile, margin, dip)) = spline {
            write_run(req, pieces, a, b, &profile, margin, dip, total);
            total += profile.duration();
            any = true;
        } else {
            for i in a..b {
                *pieces.get_mut(2 * i)? = stop_line(i)?;
                if i > a {
                    *pieces.get_mut(2 * i - 1)? =
                        TubePiece::spline_waypoint(req.point(i), dim, 0.0, 0.0, 0.0, 0.0);
                }
            }
            total += stop;
        }
        if b < n - 1 {
            *pieces.get_mut(2 * b - 1)? =
                TubePiece::spline_waypoint(req.point(b), dim, 0.0, 0.0, 0.0, 0.0);
        }
        a = b;
    }
    any.then_some(total)
}

/// The run holding span `i`: its first and last way points.
fn run_of(pieces: &[TubePiece], n: usize, i: usize) -> (usize, usize) {
    let a = (0..=i).rev().find(|&k| is_stop(pieces, n, k)).unwrap_or(0);
    let b = (i + 1..n).find(|&k| is_stop(pieces, n, k)).unwrap_or(n - 1);
    (a, b)
}

/// How long run `a` to `b` takes: its spline, or stopping at every way
/// point where that is faster (or the spline leaves the tube).
fn run_time(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    a: usize,
    b: usize,
    stop_line: &dyn Fn(usize) -> Option<TubePiece>,
) -> Option<f64> {
    let mut stop = 0.0;
    for i in a..b {
        stop += stop_line(i)?.duration();
    }
    Some(run(req, pieces, a, b).map_or(stop, |(m, ..)| m.duration().min(stop)))
}

/// The span, in a run of more than one, whose own derivative bounds allow
/// the lowest speed, `min(vmax/D1, √(amax/D2), ∛(jmax/D3))` over its norms
/// or axes; `None` if every run is one segment.
fn tightest_span(req: &Request<'_, '_>, pieces: &[TubePiece]) -> Option<usize> {
    let n = req.n;
    let mut best: Option<(f64, usize)> = None;
    for i in 0..n - 1 {
        if is_stop(pieces, n, i) && is_stop(pieces, n, i + 1) {
            continue;
        }
        let (_, h) = req.segment(i);
        let mut b = Bounds::default();
        span_bounds(req, &span(pieces, i), i, 0.0, h, &mut b);
        let cap = speed_cap(req, &b);
        if best.is_none_or(|(c, _)| cap < c) {
            best = Some((cap, i));
        }
    }
    best.map(|(_, i)| i)
}

/// The largest speed the bounds `b` allow: `min(vmax/D1, √(amax/D2),
/// ∛(jmax/D3))` over the norms or axes.
fn speed_cap(req: &Request<'_, '_>, b: &Bounds) -> f64 {
    let mut top = f64::INFINITY;
    for i in 0..req.entries() {
        let [vmax, amax, jmax] = req.limit(i);
        let (d1, d2, d3) = (b.d[0][i], b.d[1][i], b.d[2][i]);
        top = top.min(vmax / d1);
        if d2 > 0.0 {
            top = top.min(sqrt(amax / d2));
        }
        if d3 > 0.0 {
            top = top.min(libm::cbrt(jmax / d3));
        }
    }
    top
}

/// Whether the path stops at way point `k` (its ends, and the splits).
fn is_stop(pieces: &[TubePiece], n: usize, k: usize) -> bool {
    k == 0 || k >= n - 1 || pieces.get(2 * k - 1).is_none_or(|s| s.spline.stop)
}

/// The run from way point `a` to `b` (at rest at both) as one spline: its
/// profile, the margin its bounds cover past its ends and its dip; `None`
/// where it leaves the tube or no profile keeps the limits.
fn run(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    a: usize,
    b: usize,
) -> Option<(Motion, f64, f64)> {
    // The proven bounds, span by span, the first and last over `margin`
    // past the run's ends; `None` where a span leaves the tube.
    let bounds_over = |margin: f64| -> Option<(Bounds, f64)> {
        let mut bounds = Bounds::default();
        let mut total = 0.0;
        for i in a..b {
            let (_, h) = req.segment(i);
            let lo = if i == a { -margin } else { 0.0 };
            let hi = if i + 1 == b { h + margin } else { h };
            let bound = span_bounds(req, &span(pieces, i), i, lo, hi, &mut bounds);
            if !(bound <= req.tolerance) {
                return None;
            }
            total += h;
        }
        Some((bounds, total))
    };
    // The `sine` profile's retrograde dip at rest (design §3) takes the
    // spline parameter past the run's ends: the bounds cover
    // [`SPLINE_DIP_MARGIN`] times the dip of the profile planned without
    // it, and the profile planned with them must dip no farther.
    let (bounds, total) = bounds_over(0.0)?;
    let (mut profile, mut lim) = best_profile(req, &bounds, total)?;
    let margin = SPLINE_DIP_MARGIN * req.shape.retrograde_dip(&lim);
    if margin > 0.0 {
        let (bounds, total) = bounds_over(margin)?;
        (profile, lim) = best_profile(req, &bounds, total)?;
    }
    let dip = req.shape.retrograde_dip(&lim);
    if !(dip <= margin) {
        return None;
    }
    Some((profile, margin, dip))
}

/// Writes run `a` to `b`'s spans and its interior way points, the run
/// starting at `start` on the path.
#[allow(clippy::too_many_arguments)]
fn write_run(
    req: &Request<'_, '_>,
    pieces: &mut [TubePiece],
    a: usize,
    b: usize,
    profile: &Motion,
    margin: f64,
    dip: f64,
    start: f64,
) {
    let dim = req.dim.min(MAX_AXES);
    // Each span's time: when the profile first reaches its way point (the
    // profile is monotone between its ends; design §3).
    let duration = profile.duration();
    let mut u0 = 0.0;
    let mut t0 = 0.0;
    for i in a..b {
        let (_, h) = req.segment(i);
        let u1 = u0 + h;
        let t1 = if i + 1 == b {
            duration
        } else {
            reach_time(profile, u1, t0, duration)
        };
        let mut this = span(pieces, i);
        this.u0 = u0;
        this.t0 = t0;
        this.duration = t1 - t0;
        let (lo, hi) = (
            if i == a { -margin } else { 0.0 },
            if i + 1 == b { h + margin } else { h },
        );
        // The `sine` profile's dip takes the first and last spans past the
        // run's ends (design §3): measured too, as tube mode's lines are.
        let measured = measure(
            req,
            &this,
            i,
            if i == a { -dip } else { 0.0 },
            if i + 1 == b { h + dip } else { h },
        );
        // The hull's bound, or a sample of the curve beyond it by round-off
        // (distances of order 1e-16 on a straight chain).
        let bound = span_bounds(req, &this, i, lo, hi, &mut Bounds::default()).max(measured);
        // Way point `i` (slot `2i − 1`) before this span: its speed and the
        // spline's distance near it (the second half of the span before,
        // the first half of this one).
        if i > a {
            let before = span(pieces, i - 1);
            let (_, hb) = req.segment(i - 1);
            let near = measure(req, &before, i - 1, hb / 2.0, hb).max(measure(
                req,
                &this,
                i,
                0.0,
                h / 2.0,
            ));
            let bound_near = pieces
                .get(2 * i - 2)
                .map_or(0.0, TubePiece::deviation_bound)
                .max(near);
            let speed =
                profile.axis_at(0, t0).map_or(0.0, |s| s.v) * derivative_norm(&this, dim, 0.0);
            if let Some(slot) = pieces.get_mut(2 * i - 1) {
                *slot = TubePiece::spline_waypoint(
                    req.point(i),
                    dim,
                    start + t0,
                    speed,
                    near,
                    bound_near.max(bound),
                );
            }
        }
        if let Some(slot) = pieces.get_mut(2 * i) {
            *slot = TubePiece::spline_span(*profile, this, dim, start + t0, measured, bound);
        }
        u0 = u1;
        t0 = t1;
    }
}

/// `|x'(w)|` of a span.
fn derivative_norm(span: &Span, dim: usize, w: f64) -> f64 {
    let mut d = [0.0; MAX_AXES];
    for (k, dk) in d.iter_mut().enumerate().take(dim) {
        *dk = span.derivatives(k, w)[1];
    }
    norm(&d, dim)
}

/// The spline's second derivatives `M_k` at the way points, by the
/// tridiagonal system of a C2 cubic spline with chord lengths `h_k` as
/// parameter steps (the first derivative's jumps, `6·(u_k − u_{k−1})` with
/// `u_k` segment `k`'s unit direction):
/// `h_{k−1}·M_{k−1} + 2·(h_{k−1} + h_k)·M_k + h_k·M_{k+1} = 6·(u_k − u_{k−1})`,
/// and parabolic ends `M_0 = M_1`, `M_{n−1} = M_{n−2}` (so a curve of
/// steady curvature, a circle, keeps it up to its ends, where natural ends
/// `M = 0` would make `x'''` jump by `κ/h`). Solved by the Thomas algorithm
/// (diagonally dominant), its forward sweep kept in way point `k`'s slot.
/// Each span's cubic is then written into its segment's slot ([`span`]).
fn solve(req: &Request<'_, '_>, pieces: &mut [TubePiece]) -> Option<()> {
    let n = req.n;
    let dim = req.dim.min(MAX_AXES);
    // Forward sweep over the way points inside a run: c'_k in slot 2k−1's
    // c[1][0], d'_k in its c[0]. A run's first and last rows take its
    // parabolic ends.
    let (mut cp_prev, mut dp_prev) = (0.0, [0.0; MAX_AXES]);
    for k in 1..n - 1 {
        if is_stop(pieces, n, k) {
            continue;
        }
        let (u_a, h_a) = req.segment(k - 1);
        let (u_b, h_b) = req.segment(k);
        let mut lower = h_a;
        let mut diag = 2.0 * (h_a + h_b);
        let mut upper = h_b;
        if is_stop(pieces, n, k - 1) {
            diag += h_a;
            lower = 0.0;
        }
        if is_stop(pieces, n, k + 1) {
            diag += h_b;
            upper = 0.0;
        }
        let den = diag - lower * cp_prev;
        if !(den > 0.0) {
            return None;
        }
        let cp = upper / den;
        let mut dp = [0.0; MAX_AXES];
        for x in 0..dim {
            dp[x] = (6.0 * (u_b[x] - u_a[x]) - lower * dp_prev[x]) / den;
        }
        let slot = pieces.get_mut(2 * k - 1)?;
        slot.spline.c[0] = dp;
        slot.spline.c[1][0] = cp;
        (cp_prev, dp_prev) = (cp, dp);
    }
    // Back substitution: M_k into slot 2k−1's c[2] (a run's last row has
    // c' = 0, so what follows it does not matter).
    let mut next = [0.0; MAX_AXES];
    for k in (1..n - 1).rev() {
        if is_stop(pieces, n, k) {
            continue;
        }
        let slot = pieces.get_mut(2 * k - 1)?;
        let cp = slot.spline.c[1][0];
        let mut m = [0.0; MAX_AXES];
        for x in 0..dim {
            m[x] = slot.spline.c[0][x] - cp * next[x];
        }
        slot.spline.c[2] = m;
        next = m;
    }
    // Each span's cubic from its two way points' M into its own slot's c
    // (the way point slots keep M in c[2] until they are written): at a
    // run's ends the M of the way point inside (the parabolic ends), and
    // none on a run of one segment, its chord.
    let (mut a, mut b) = (0, 0);
    for i in 0..n - 1 {
        if i >= b {
            // A run starts at stop `i`; it ends at the next stop.
            a = i;
            b = (i + 1..n).find(|&k| is_stop(pieces, n, k)).unwrap_or(n - 1);
        }
        let m_at = |k: usize| -> [f64; MAX_AXES] {
            if b - a < 2 {
                return [0.0; MAX_AXES];
            }
            let k = k.clamp(a + 1, b - 1);
            pieces
                .get(2 * k - 1)
                .map_or([0.0; MAX_AXES], |s| s.spline.c[2])
        };
        let (m0, m1) = (m_at(i), m_at(i + 1));
        let (p, (u, h)) = (req.point(i), req.segment(i));
        let mut c = [[0.0; MAX_AXES]; 4];
        for x in 0..dim {
            // x(w) = p + (Δp/h − h·(2·M0 + M1)/6)·w + M0/2·w² + (M1 − M0)/(6h)·w³.
            c[0][x] = p[x];
            c[1][x] = u[x] - h * (2.0 * m0[x] + m1[x]) / 6.0;
            c[2][x] = m0[x] / 2.0;
            c[3][x] = (m1[x] - m0[x]) / (6.0 * h);
        }
        pieces.get_mut(2 * i)?.spline = Span {
            c,
            ..Span::default()
        };
    }
    Some(())
}

/// Span `i`'s cubic, from its segment's slot.
fn span(pieces: &[TubePiece], i: usize) -> Span {
    pieces.get(2 * i).map_or(Span::default(), |s| s.spline)
}

/// Raises `bounds` by the span's proven `|x'|`, `|x''|`, `|x'''|` over
/// `[lo, hi]` and returns its proven distance to its chord there (the
/// Bernstein control points of design §14's dense section).
fn span_bounds(
    req: &Request<'_, '_>,
    span: &Span,
    i: usize,
    lo: f64,
    hi: f64,
    bounds: &mut Bounds,
) -> f64 {
    let dim = req.dim.min(MAX_AXES);
    let len = hi - lo;
    let (mut g0, mut g1, mut g2) = ([0.0; MAX_AXES], [0.0; MAX_AXES], [0.0; MAX_AXES]);
    let (mut s0, mut s1, mut s3) = ([0.0; MAX_AXES], [0.0; MAX_AXES], [0.0; MAX_AXES]);
    let (mut p0, mut p1, mut p2, mut p3) = (
        [0.0; MAX_AXES],
        [0.0; MAX_AXES],
        [0.0; MAX_AXES],
        [0.0; MAX_AXES],
    );
    for k in 0..dim {
        let a = span.derivatives(k, lo);
        let b = span.derivatives(k, hi);
        // x' on [lo, hi] in Bernstein form: x'(lo), x'(lo) + len/2·x''(lo), x'(hi).
        g0[k] = a[1];
        g1[k] = a[1] + len / 2.0 * a[2];
        g2[k] = b[1];
        s0[k] = a[2];
        s1[k] = b[2];
        s3[k] = a[3];
        // x on [lo, hi]: x(lo), x(lo) + len/3·x'(lo), x(hi) − len/3·x'(hi), x(hi).
        p0[k] = a[0];
        p1[k] = a[0] + len / 3.0 * a[1];
        p2[k] = b[0] - len / 3.0 * b[1];
        p3[k] = b[0];
    }
    for g in [&g0, &g1, &g2] {
        req.cover(&mut bounds.d[0], g);
    }
    req.cover(&mut bounds.d[1], &s0);
    req.cover(&mut bounds.d[1], &s1);
    req.cover(&mut bounds.d[2], &s3);
    [&p0, &p1, &p2, &p3]
        .into_iter()
        .map(|p| req.distance(i, p))
        .fold(0.0, f64::max)
}

/// The span's largest distance to the polyline near segment `i` over
/// `w ∈ [lo, hi]`: [`SPLINE_DEVIATION_SAMPLES`] samples, the largest
/// refined by a golden section search between its neighbours.
fn measure(req: &Request<'_, '_>, span: &Span, i: usize, lo: f64, hi: f64) -> f64 {
    let dim = req.dim.min(MAX_AXES);
    let f = |w: f64| req.near_distance(i, &span.point(dim, w));
    let m = SPLINE_DEVIATION_SAMPLES;
    let step = (hi - lo) / m as f64;
    let (mut best, mut at) = (0.0, 0);
    for k in 0..=m {
        let d = f(lo + step * k as f64);
        if d > best {
            (best, at) = (d, k);
        }
    }
    let (mut a, mut b) = (
        lo + step * at.saturating_sub(1) as f64,
        lo + step * (at + 1).min(m) as f64,
    );
    for _ in 0..SPLINE_GOLDEN_STEPS {
        let (x1, x2) = (b - GOLDEN * (b - a), a + GOLDEN * (b - a));
        let (f1, f2) = (f(x1), f(x2));
        best = best.max(f1).max(f2);
        if f1 > f2 {
            b = x2;
        } else {
            a = x1;
        }
    }
    best
}

/// The first time in `[lo, hi]` at which the profile reaches `u`, by
/// bisection.
fn reach_time(m: &Motion, u: f64, lo: f64, hi: f64) -> f64 {
    let (mut a, mut b) = (lo, hi);
    for _ in 0..SPLINE_BISECTION_STEPS {
        let mid = 0.5 * (a + b);
        if m.axis_at(0, mid).is_none_or(|s| s.p >= u) {
            b = mid;
        } else {
            a = mid;
        }
    }
    b
}

/// The profile's limits at speed fraction `f` and acceleration share
/// `lambda` of the bounds' budget: `V = f·V_top`,
/// `A = λ·min_i (amax_i − D2_i·V²)/D1_i`,
/// `J = min_i (jmax_i − 3·D2_i·V·A − D3_i·V³)/D1_i`.
fn limits_at(req: &Request<'_, '_>, b: &Bounds, top: f64, f: f64, lambda: f64) -> Option<Limits> {
    let v = top * f;
    let q = req.entries();
    let mut a = f64::INFINITY;
    for i in 0..q {
        let [_, amax, _] = req.limit(i);
        a = a.min((amax - b.d[1][i] * v * v) / b.d[0][i]);
    }
    let a = a * lambda;
    let mut j = f64::INFINITY;
    for i in 0..q {
        let [_, _, jmax] = req.limit(i);
        j = j.min((jmax - 3.0 * b.d[1][i] * v * a - b.d[2][i] * v * v * v) / b.d[0][i]);
    }
    Limits::positive(v, a, j).ok()
}

/// The fastest rest-to-rest profile over `total` the bounds allow (a grid
/// of speeds and shares, then a local search), with its limits.
fn best_profile(req: &Request<'_, '_>, b: &Bounds, total: f64) -> Option<(Motion, Limits)> {
    let top = speed_cap(req, b);
    if !(top > 0.0 && top.is_finite()) {
        return None;
    }
    let duration = |f: f64, lambda: f64| -> Option<(Motion, Limits)> {
        if !(f > 0.0 && f <= 1.0 && lambda > 0.0 && lambda <= 1.0) {
            return None;
        }
        let lim = limits_at(req, b, top, f, lambda)?;
        let m = plan_motion(
            &[0.0],
            &[0.0],
            &[],
            &Target::Position {
                p2: &[total],
                v2: &[0.0],
            },
            &MotionLimits::Same(lim),
            MotionOptions {
                shape: req.shape,
                sync: Sync::Time,
                duration: None,
            },
        )
        .ok()?;
        Some((m, lim))
    };
    let mut best: Option<(Motion, Limits, f64, f64)> = None;
    let better = |best: &Option<(Motion, Limits, f64, f64)>, m: &Motion| {
        best.as_ref()
            .is_none_or(|(b, ..)| m.duration() < b.duration())
    };
    for k in 0..SPLINE_SPEEDS {
        let f = 1.0 - k as f64 / SPLINE_SPEEDS as f64;
        for s in 1..=SPLINE_SHARES {
            let lambda = s as f64 / SPLINE_SHARES as f64;
            if let Some((m, lim)) = duration(f, lambda) {
                if better(&best, &m) {
                    best = Some((m, lim, f, lambda));
                }
            }
        }
    }
    for step in SPLINE_SEARCH_STEPS {
        let Some((_, _, f, lambda)) = best else { break };
        for (df, dl) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
            if let Some((m, lim)) = duration(f + df, lambda + dl) {
                if better(&best, &m) {
                    best = Some((m, lim, f + df, lambda + dl));
                }
            }
        }
    }
    best.map(|(m, lim, ..)| (m, lim))
}
