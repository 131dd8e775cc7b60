//! Dense polylines in tube mode (design §14, "Dense polylines: one
//! spline"): a C2 cubic spline `x(u)` through every way point of a run,
//! parameterised by cumulative chord length `u`, played as `x(u(t))` with
//! `u(t)` one 1-D rest-to-rest profile of design §8 over the run's whole
//! length, or a chain of 1-D profiles over stretches of the run, each under
//! its own derivative bounds, meeting at a speed and an acceleration along
//! the path ("bounds per stretch, joined at speed" in design §14). So the
//! path keeps its speed and its normal acceleration `v²κ` through the way
//! points, where tube mode's lines and corners meet at zero acceleration.
//! Runs meet at the sharp corners where one spline would leave the tube or
//! turn at a crawl, and at a tight place where stopping is faster (the
//! splits of `plan`): at rest, or, between straight chains, through tube
//! mode's corner of design §10 at speed, entered from one run's spline and
//! left into the next ("runs joined at a sharp corner" in design §14).
//!
//! By the chain rule (`'` is `d/du`, dots `d/dt`)
//!
//! ```text
//! v = x'·u̇,  a = x'·ü + x''·u̇²,  j = x'·u⃛ + 3·x''·u̇·ü + x'''·u̇³,
//! ```
//!
//! so with `D1 ≥ |x'|`, `D2 ≥ |x''|`, `D3 ≥ |x'''|` over a stretch
//! (norms under norm limits, per axis under per-axis limits) and the 1-D
//! profile's limits `V`, `A`, `J` there (hard, design §7) every limit holds
//! on the stretch when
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
use crate::motion::{
    plan_motion, plan_one_axis, Motion, MotionLimits, MotionOptions, Sync, Target, MAX_AXES,
};
use crate::path::PathLimits;
use crate::quintic::State;
use crate::segment::Segment;
use crate::shape::Shape;
use crate::tolerance::{
    SPLINE_DIP_MARGIN, SPLINE_JOIN_STRAIGHT, SPLINE_LIMIT_MARGIN, SPLINE_STRAIGHT,
    TUBE_FLOOR_ABSOLUTE, TUBE_FLOOR_RELATIVE,
};
use crate::tube::{Corner, TubePiece, TUBE_CANDIDATES};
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

/// The most stretches a run's profile is split into (design §14, bounds
/// per stretch), each with its own derivative bounds, joined at speed.
pub const SPLINE_STRETCHES: usize = 16;

/// A stretch ends where the next span's own speed cap would make the
/// highest of its spans' caps more than this times the lowest.
pub const SPLINE_STRETCH_RATIO: f64 = 2.0;

/// The speeds tried where two stretches meet, `k/(SPLINE_JOIN_SPEEDS + 1)`
/// of the lower of their caps for `k` from 1 to it.
pub const SPLINE_JOIN_SPEEDS: usize = 6;

/// The steps of the local search of each speed where stretches meet
/// (relative) and of its acceleration (shares of the lower of the two
/// stretches' accelerations at rest), each tried `±`, one round each.
pub const SPLINE_JOIN_STEPS: [f64; 4] = [0.08, 0.04, 0.02, 0.01];

/// A stretch's profile grid: `1 − k/SPLINE_STRETCH_GRID` of the speeds
/// between its higher end speed and its cap, by `k/SPLINE_STRETCH_GRID` of
/// the acceleration budget.
pub const SPLINE_STRETCH_GRID: usize = 6;

/// The acceleration tried where two stretches meet, besides zero: this
/// share, either sign, of the lower of their accelerations at rest
/// (`min_i amax_i/D1_i`).
pub const SPLINE_JOIN_ACCEL: f64 = 0.35;

/// How many lengths of a run's end stretches are tried (design §14, joined
/// at acceleration): the one profile's `V²/A` times `2^{−k}`, `k` below
/// this.
pub const SPLINE_RAMP_STRETCHES: u32 = 3;

/// The relative steps of the local search that refines a stretch's grid
/// point.
pub const SPLINE_STRETCH_STEPS: [f64; 4] = [0.08, 0.04, 0.02, 0.01];

/// How many rounds the choice of the corners where runs meet at speed
/// (design §14, runs joined at a sharp corner) sweeps over them; a round
/// that changes none ends it.
pub const SPLINE_CORNER_SWEEPS: usize = 2;

/// The relative steps of the local search that refines a joined corner's
/// reach, speeds and accelerations after its candidates (each tried `±`,
/// one round each).
pub const SPLINE_CORNER_STEPS: [f64; 4] = [0.25, 0.125, 0.062_5, 0.031_25];

/// A way point that turns by more than this angle (radians) is a sharp
/// corner for the third plan of [`plan`]: stop there first, then split at
/// the tight places (design §14, runs). Only offered: the fastest of the
/// three plans is kept.
pub const SPLINE_SHARP_TURN: f64 = core::f64::consts::FRAC_PI_6;

/// The equal parts of a span of a curve inside the corners (design §14,
/// one curve inside the tube) whose control points are each proven inside
/// one segment's capsule (a finer hull than the span's own).
pub const SPLINE_CURVE_PIECES: usize = 8;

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
    /// The stretch's profile is planned backwards in time (it ends at a
    /// nonzero acceleration; [`along`]).
    pub(crate) reversed: bool,
    /// The length of the span's stretch (where a backwards profile starts).
    pub(crate) length: f64,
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
    let Some(s) = along(m, span, span.t0 + t) else {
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

/// The state along the spline parameter of the span's stretch at time `t`
/// of its profile `m`: `m` itself, or for a stretch planned backwards
/// (design §14, joined at acceleration) `u(t) = L − q(T − t)`, so
/// `u̇ = q̇`, `ü = −q̈`, `u⃛ = q⃛` at `T − t`.
pub(crate) fn along(m: &Motion, span: &Span, t: f64) -> Option<State> {
    if !span.reversed {
        return m.axis_at(0, t);
    }
    let q = m.axis_at(0, m.duration() - t)?;
    Some(State {
        p: span.length - q.p,
        v: q.v,
        a: -q.a,
        j: q.j,
    })
}

/// What the spline is planned from: its knots `points` (`n` of them, `dim`
/// coordinates each), which for a spline through the way points are the
/// polyline of the tube too. A curve inside the corners (design §14, one
/// curve inside the tube; `tube::curve`) has knots moved off the way
/// points: its `points` then hold, past the `n` knots, the `n` way points
/// of the polyline the tube is around ([`Request::tube_point`]).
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
pub(crate) struct Bounds {
    pub(crate) d: [[f64; MAX_AXES]; 3],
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

    /// Whether the knots are moved off the way points (a curve inside the
    /// corners: `points` holds the tube's polyline after the knots).
    fn cut(&self) -> bool {
        self.points.len() >= 2 * self.n * self.dim
    }

    /// Way point `i` of the polyline the tube is around: the knot itself,
    /// or for a curve inside the corners the way point after the knots.
    fn tube_point(&self, i: usize) -> [f64; MAX_AXES] {
        if self.cut() {
            self.point(self.n + i)
        } else {
            self.point(i)
        }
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
        shrunk_limits(self.limits, i)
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

    /// The distance from `x` to segment `i` of the tube's polyline.
    fn distance(&self, i: usize, x: &[f64; MAX_AXES]) -> f64 {
        let (a, b) = (self.tube_point(i), self.tube_point(i + 1));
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
/// a stop, the splines are solved again (at most `n − 2` times); then at
/// tight places, or at every sharp turn and then at tight places, where
/// faster. Each run is then one spline played by one profile or by
/// stretches, or, where that is not faster, `stop_line`'s rest-to-rest
/// lines (the tube's baseline); where runs meet between straight chains,
/// `joins`' corner at speed where that is faster ([`join_runs`]).
pub(crate) fn plan(
    req: &Request<'_, '_>,
    pieces: &mut [TubePiece],
    stop_line: &dyn Fn(usize) -> Option<TubePiece>,
    joins: &Joins<'_>,
) -> Option<f64> {
    let n = req.n;
    if n < 3 || pieces.len() < 2 * n - 3 {
        return None;
    }
    let dim = req.dim.min(MAX_AXES);
    tube_splits(req, pieces)?;
    // Two ways to treat a tight place (design §14, dense polylines): keep
    // one spline and give the place a stretch of its own (bounds per
    // stretch, joined at speed), or stop there and solve the splines again
    // (the stop's parabolic ends also lower `x'''` beside it). The faster
    // whole is kept.
    let joined = runs_time(req, pieces, stop_line)?;
    time_splits(req, pieces, stop_line)?;
    let stopped = runs_time(req, pieces, stop_line)?;
    // And a third: stop at every sharp turn first ([`sharp_splits`]), then
    // the splits of a tight place. Where a spline would pass many sharp
    // corners inside the tube at a crawl, the splits of a tight place stop
    // at one only (the next tight place caps the one profile as before).
    sharp_splits(req, pieces)?;
    time_splits(req, pieces, stop_line)?;
    let sharp = runs_time(req, pieces, stop_line)?;
    if joined < stopped.min(sharp) {
        tube_splits(req, pieces)?;
    } else if stopped <= sharp {
        tube_splits(req, pieces)?;
        time_splits(req, pieces, stop_line)?;
    }
    // Where runs meet at a sharp corner, a corner of design §10 at speed
    // instead of the stop, where that is faster.
    join_runs(req, pieces, stop_line, joins)?;
    // Run by run: a spline where it is faster than stopping (a run that
    // meets a corner at speed is a spline: the choice above timed it so).
    let mut total = 0.0;
    let mut any = false;
    let mut a = 0;
    while a < n - 1 {
        let b = (a + 1..n).find(|&k| is_stop(pieces, n, k)).unwrap_or(n - 1);
        let (start, end) = run_ends(pieces, n, a, b);
        let joined = start.reach > 0.0 || end.reach > 0.0;
        let mut stop = 0.0;
        for i in a..b {
            stop += stop_line(i)?.duration();
        }
        let spline = plan_run(req, pieces, a, b).filter(|r| joined || r.duration < stop);
        if joined && spline.is_none() {
            return None;
        }
        if let Some(r) = spline {
            write_run(req, pieces, a, b, &r, total)?;
            total += r.duration;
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
            let slot = pieces.get_mut(2 * b - 1)?;
            if slot.corner.is_stop() {
                *slot = TubePiece::spline_waypoint(req.point(b), dim, 0.0, 0.0, 0.0, 0.0);
            } else {
                // The corner where this run meets the next at speed.
                slot.start = total;
                total += slot.duration();
            }
        }
        a = b;
    }
    any.then_some(total)
}

/// The whole path of `req` as one spline through its knots, at rest only
/// at its ends (design §14, one curve inside the tube): the spline solved
/// into `pieces` with no stop, and its one run planned (one profile, or
/// stretches joined at speed, [`plan_run`]); written into `pieces`' slots
/// as a spline path's (span `i` in slot `2i`, way point `i` in slot
/// `2i − 1`) where `write`; its duration. `None` where a span's proven
/// bound leaves the tube or no profile keeps the limits.
pub(crate) fn plan_curve(
    req: &Request<'_, '_>,
    pieces: &mut [TubePiece],
    write: bool,
) -> Option<f64> {
    let n = req.n;
    if n < 3 || pieces.len() < 2 * n - 3 {
        return None;
    }
    // The way point slots afresh: no stop, no corner where runs meet.
    for k in 1..n - 1 {
        *pieces.get_mut(2 * k - 1)? = TubePiece::default();
    }
    solve(req, pieces)?;
    let r = plan_run(req, pieces, 0, n - 1)?;
    if write {
        write_run(req, pieces, 0, n - 1, &r, 0.0)?;
    }
    Some(r.duration)
}

/// Tube mode's corners of design §10 for the way points where two runs
/// meet (design §14, runs joined at a sharp corner): a corner's
/// candidates ([`crate::tube`]'s programme's, stopping first), and the
/// corner of a choice planned and measured, `None` where it fails or
/// leaves the tube.
///
/// Both plan corner `k` on the polyline of three way points `from`, `k`,
/// `to` (the straight chains beside `k` merged into one segment each), so
/// that its reach may span many chords.
pub(crate) struct Joins<'a> {
    pub(crate) candidates: &'a dyn Fn(usize, (usize, usize)) -> [Option<Corner>; TUBE_CANDIDATES],
    pub(crate) corner: &'a dyn Fn(usize, (usize, usize), Corner) -> Option<TubePiece>,
}

/// Where a run meets a corner at speed: how far short of its end way
/// point along the spline it hands over (the corner's reach), and the
/// speed and acceleration along the path there; all 0 at rest.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct End {
    reach: f64,
    speed: f64,
    accel: f64,
}

/// Run `a` to `b`'s ends: from the corners held in the way point slots of
/// its end way points (a corner that stops, or the path's end, is rest).
fn run_ends(pieces: &[TubePiece], n: usize, a: usize, b: usize) -> (End, End) {
    let at = |k: usize| {
        if k == 0 || k + 1 >= n {
            return None;
        }
        pieces
            .get(2 * k - 1)
            .map(|s| s.corner)
            .filter(|c| !c.is_stop())
    };
    let start = at(a).map_or(End::default(), |c| End {
        reach: c.reach,
        speed: c.s_out,
        accel: c.accel_out,
    });
    let end = at(b).map_or(End::default(), |c| End {
        reach: c.reach,
        speed: c.s_in,
        accel: c.accel,
    });
    (start, end)
}

/// How long run `a` to `b` takes: a run that meets a corner at speed its
/// spline (`None` where it has none), else its spline or stopping at every
/// way point, the faster.
fn run_total(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    a: usize,
    b: usize,
    stop_line: &dyn Fn(usize) -> Option<TubePiece>,
) -> Option<f64> {
    let (start, end) = run_ends(pieces, req.n, a, b);
    if start.reach > 0.0 || end.reach > 0.0 {
        return plan_run(req, pieces, a, b).map(|r| r.duration);
    }
    let mut stop = 0.0;
    for i in a..b {
        stop += stop_line(i)?.duration();
    }
    Some(plan_run(req, pieces, a, b).map_or(stop, |r| r.duration.min(stop)))
}

/// Whether span `i` is straight enough to hand over to a corner of
/// design §10 anywhere along it ([`SPLINE_JOIN_STRAIGHT`]): `|x' − u|`
/// and `|x''|·vmax²/amax` at most that over the span (bounded from its
/// coefficients), `u` its chord's direction.
fn straight(req: &Request<'_, '_>, pieces: &[TubePiece], i: usize) -> bool {
    let dim = req.dim.min(MAX_AXES);
    let s = span(pieces, i);
    let (u, h) = req.segment(i);
    let (mut d1, mut d2) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
    for k in 0..dim {
        let [_, c1, c2, c3] = [0, 1, 2, 3].map(|m| s.c[m][k]);
        d1[k] = libm::fabs(c1 - u[k]) + libm::fabs(2.0 * c2 * h) + libm::fabs(3.0 * c3 * h * h);
        d2[k] = libm::fabs(2.0 * c2) + libm::fabs(6.0 * c3 * h);
    }
    let (n1, n2) = (norm(&d1, dim), norm(&d2, dim));
    (0..req.entries()).all(|e| {
        let [vmax, amax, _] = req.limit(e);
        n1 <= SPLINE_JOIN_STRAIGHT && n2 * vmax * vmax <= SPLINE_JOIN_STRAIGHT * amax
    })
}

/// The straight chain beside way point `k` towards way point `stop` (a
/// run's end, `stop ≠ k`): the farthest way point `m` such that every span
/// between `m` and `k` is [`straight`] and every way point between lies
/// within [`SPLINE_JOIN_STRAIGHT`] of the tolerance from the line through
/// `k` along the span beside it, in order along it; with the largest such
/// distance. `None` where the span beside `k` is not straight.
fn chain(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    k: usize,
    stop: usize,
) -> Option<(usize, f64)> {
    let dim = req.dim.min(MAX_AXES);
    let back = stop < k;
    let first = if back { k - 1 } else { k };
    if !straight(req, pieces, first) {
        return None;
    }
    let (u, _) = req.segment(first);
    let p = req.point(k);
    let (mut m, mut eps, mut last) = (if back { k - 1 } else { k + 1 }, 0.0f64, 0.0);
    loop {
        // Way point `m` is on the chain; try to extend past it.
        let next = if back { m.checked_sub(1) } else { Some(m + 1) };
        let Some(next) = next else { break };
        let span_at = if back { next } else { m };
        if (back && next < stop) || (!back && next > stop) || !straight(req, pieces, span_at) {
            break;
        }
        let q = req.point(next);
        let mut d = [0.0; MAX_AXES];
        for x in 0..dim {
            d[x] = q[x] - p[x];
        }
        let along: f64 = (0..dim).map(|x| d[x] * u[x]).sum::<f64>();
        let along = if back { -along } else { along };
        for x in 0..dim {
            d[x] -= (if back { -along } else { along }) * u[x];
        }
        let off = norm(&d, dim);
        let reach: f64 = {
            let mut r = [0.0; MAX_AXES];
            for x in 0..dim {
                r[x] = req.point(m)[x] - p[x];
            }
            norm(&r, dim)
        };
        if !(off <= SPLINE_JOIN_STRAIGHT * req.tolerance && along > reach.max(last)) {
            break;
        }
        (m, eps, last) = (next, eps.max(off), along);
    }
    Some((m, eps))
}

/// The corner where runs meet at way point `k` (a stop), if it can be
/// one: the ends of the straight chains beside it and how far the
/// polyline is from them ([`chain`]).
fn joinable(req: &Request<'_, '_>, pieces: &[TubePiece], k: usize) -> Option<(usize, usize, f64)> {
    let n = req.n;
    let a = (0..k).rev().find(|&m| is_stop(pieces, n, m)).unwrap_or(0);
    let b = (k + 1..n).find(|&m| is_stop(pieces, n, m)).unwrap_or(n - 1);
    let (from, e1) = chain(req, pieces, k, a)?;
    let (to, e2) = chain(req, pieces, k, b)?;
    Some((from, to, e1.max(e2)))
}

/// Corner `k`'s choice `c` planned where runs meet: stopping, or the
/// corner of design §10 on the merged chains, its bound raised by how far
/// the polyline is from them; `None` where it fails or leaves the tube.
fn joined_piece(
    req: &Request<'_, '_>,
    joins: &Joins<'_>,
    k: usize,
    (from, to, eps): (usize, usize, f64),
    c: Corner,
) -> Option<TubePiece> {
    let mut piece = if c.is_stop() {
        TubePiece::default()
    } else {
        (joins.corner)(k, (from, to), c)?
    };
    piece.deviation_bound += eps;
    if !(piece.deviation_bound <= req.tolerance) {
        return None;
    }
    piece.spline.stop = true;
    Some(piece)
}

/// The dynamic programme of the corners where runs meet (design §14,
/// runs joined at a sharp corner): along the stops, each joinable one
/// offering tube mode's candidates (stopping first; the others stopping
/// only), each run timed between every pair of its two ends' candidates
/// ([`run_total`]), the fastest combination kept, exactly over those
/// candidates. Each stop's slot holds its candidates and best predecessors
/// while it runs (no allocation); at most `TUBE_CANDIDATES²` run plans
/// per run.
fn join_programme(
    req: &Request<'_, '_>,
    pieces: &mut [TubePiece],
    stop_line: &dyn Fn(usize) -> Option<TubePiece>,
    joins: &Joins<'_>,
) -> Option<()> {
    const C: usize = TUBE_CANDIDATES;
    let n = req.n;
    // Nothing to choose where no stop can be a corner (the runs would only
    // be timed once more).
    if !(1..n - 1).any(|k| is_stop(pieces, n, k) && joinable(req, pieces, k).is_some()) {
        return Some(());
    }
    let (mut prev, mut prev_cost) = (0usize, [f64::INFINITY; C]);
    prev_cost[0] = 0.0;
    let mut prev_cands = [None; C];
    prev_cands[0] = Some(Corner::STOP);
    let mut last_back = [0u8; C];
    let mut k = 0;
    while k < n - 1 {
        k = (k + 1..n).find(|&m| is_stop(pieces, n, m)).unwrap_or(n - 1);
        // This stop's candidates (distinct, feasible) and their durations.
        let mut cands = [None; C];
        let mut dur = [0.0; C];
        cands[0] = Some(Corner::STOP);
        if k < n - 1 {
            if let Some(j) = joinable(req, pieces, k) {
                let offered = (joins.candidates)(k, (j.0, j.1));
                let mut count = 1;
                for c in offered.into_iter().flatten() {
                    if c.is_stop() || cands[..count].contains(&Some(c)) {
                        continue;
                    }
                    let Some(piece) = joined_piece(req, joins, k, j, c) else {
                        continue;
                    };
                    if let (Some(slot), Some(d)) = (cands.get_mut(count), dur.get_mut(count)) {
                        (*slot, *d) = (Some(c), piece.duration());
                        count += 1;
                    }
                }
            }
        }
        let mut cost = [f64::INFINITY; C];
        let mut back = [0u8; C];
        for g in 0..C {
            let Some(c) = cands[g] else { continue };
            if k < n - 1 {
                pieces.get_mut(2 * k - 1)?.corner = c;
            }
            for h in 0..C {
                let Some(d) = prev_cands[h] else { continue };
                if !prev_cost[h].is_finite() {
                    continue;
                }
                if prev > 0 {
                    pieces.get_mut(2 * prev - 1)?.corner = d;
                }
                let Some(t) = run_total(req, pieces, prev, k, stop_line) else {
                    continue;
                };
                let total = prev_cost[h] + t + dur[g];
                if total < cost[g] {
                    cost[g] = total;
                    back[g] = h as u8;
                }
            }
        }
        if k < n - 1 {
            let slot = pieces.get_mut(2 * k - 1)?;
            slot.candidates = cands;
            slot.back = back;
            slot.corner = Corner::STOP;
        }
        if prev > 0 {
            pieces.get_mut(2 * prev - 1)?.corner = Corner::STOP;
        }
        (prev, prev_cost, prev_cands) = (k, cost, cands);
        last_back = back;
    }
    if !prev_cost[0].is_finite() {
        // Not even stopping everywhere (a run the spline and the lines
        // both refuse): every stop stays one.
        return Some(());
    }
    // Back along the stops from the path's end (its one node, at rest).
    let mut g = usize::from(last_back[0]);
    let mut at = n - 1;
    while let Some(k) = (1..at).rev().find(|&m| is_stop(pieces, n, m)) {
        let slot = *pieces.get(2 * k - 1)?;
        let c = slot.candidates.get(g).copied().flatten()?;
        let j = if c.is_stop() {
            (k, k, 0.0)
        } else {
            joinable(req, pieces, k)?
        };
        *pieces.get_mut(2 * k - 1)? = joined_piece(req, joins, k, j, c)?;
        g = usize::from(slot.back.get(g).copied()?);
        at = k;
    }
    Some(())
}

/// Runs joined at speed (design §14, runs joined at a sharp corner): at
/// each way point where two runs meet and the spans beside it are
/// straight ([`straight`]), the corner of design §10 entered from the end
/// of one run's spline and left into the next, chosen for the time of the
/// corner and its two runs (each run's profile planned to or from the
/// corner's state, the any-state segment of design §8): tube mode's
/// candidates for the corner, then a local search of its reach, speeds and
/// accelerations by [`SPLINE_CORNER_STEPS`]; stopping is a candidate and
/// a change is kept only when it is faster, so never slower than the stop.
/// [`SPLINE_CORNER_SWEEPS`] rounds over the corners: bounded work per
/// corner, linear in their number.
fn join_runs(
    req: &Request<'_, '_>,
    pieces: &mut [TubePiece],
    stop_line: &dyn Fn(usize) -> Option<TubePiece>,
    joins: &Joins<'_>,
) -> Option<()> {
    let n = req.n;
    // The braking carried in and the speeding up carried out are tried as
    // shares of the smallest acceleration limit.
    let a_ref = (0..req.entries())
        .map(|e| req.limit(e)[1])
        .fold(f64::INFINITY, f64::min);
    let stopped = TubePiece {
        spline: Span {
            stop: true,
            ..Span::default()
        },
        ..TubePiece::default()
    };
    for k in 1..n - 1 {
        if is_stop(pieces, n, k) {
            *pieces.get_mut(2 * k - 1)? = stopped;
        }
    }
    join_programme(req, pieces, stop_line, joins)?;
    for _ in 0..SPLINE_CORNER_SWEEPS {
        let mut changed = false;
        for k in 1..n - 1 {
            if !is_stop(pieces, n, k) {
                continue;
            }
            let a = (0..k).rev().find(|&m| is_stop(pieces, n, m)).unwrap_or(0);
            let b = (k + 1..n).find(|&m| is_stop(pieces, n, m)).unwrap_or(n - 1);
            let (Some((from, e1)), Some((to, e2))) =
                (chain(req, pieces, k, a), chain(req, pieces, k, b))
            else {
                continue;
            };
            // The real polyline is within `eps` of the merged chains.
            let eps = e1.max(e2);
            let time = |pieces: &[TubePiece]| -> Option<f64> {
                Some(
                    run_total(req, pieces, a, k, stop_line)?
                        + pieces.get(2 * k - 1)?.duration()
                        + run_total(req, pieces, k, b, stop_line)?,
                )
            };
            let kept = *pieces.get(2 * k - 1)?;
            let mut best = (time(pieces).unwrap_or(f64::INFINITY), kept);
            let try_choice =
                |pieces: &mut [TubePiece], best: &mut (f64, TubePiece), c: Corner| -> Option<()> {
                    let mut piece = if c.is_stop() {
                        stopped
                    } else {
                        (joins.corner)(k, (from, to), c)?
                    };
                    piece.deviation_bound += eps;
                    if !(piece.deviation_bound <= req.tolerance) {
                        return None;
                    }
                    piece.spline.stop = true;
                    *pieces.get_mut(2 * k - 1)? = piece;
                    if let Some(t) = time(pieces) {
                        if t < best.0 {
                            *best = (t, piece);
                        }
                    }
                    Some(())
                };
            // Stopping, against the programme's choice.
            try_choice(pieces, &mut best, Corner::STOP);
            for step in SPLINE_CORNER_STEPS {
                let c = best.1.corner;
                if c.is_stop() {
                    break;
                }
                let (up, down) = (1.0 + step, 1.0 - step);
                let accel_in = if c.accel == 0.0 {
                    -step * a_ref
                } else {
                    c.accel
                };
                let accel_out = if c.accel_out == 0.0 {
                    step * a_ref
                } else {
                    c.accel_out
                };
                for moved in [
                    Corner {
                        reach: c.reach * up,
                        ..c
                    },
                    Corner {
                        reach: c.reach * down,
                        ..c
                    },
                    Corner {
                        s_in: c.s_in * up,
                        ..c
                    },
                    Corner {
                        s_in: c.s_in * down,
                        ..c
                    },
                    Corner {
                        s_out: c.s_out * up,
                        ..c
                    },
                    Corner {
                        s_out: c.s_out * down,
                        ..c
                    },
                    Corner {
                        s_in: c.s_in * up,
                        s_out: c.s_out * up,
                        ..c
                    },
                    Corner {
                        s_in: c.s_in * down,
                        s_out: c.s_out * down,
                        ..c
                    },
                    Corner {
                        accel: accel_in * up,
                        accel_out: 0.0,
                        ..c
                    },
                    Corner {
                        accel: accel_in * down,
                        accel_out: 0.0,
                        ..c
                    },
                    Corner {
                        accel_out: accel_out * up,
                        accel: 0.0,
                        ..c
                    },
                    Corner {
                        accel_out: accel_out * down,
                        accel: 0.0,
                        ..c
                    },
                ] {
                    try_choice(pieces, &mut best, moved);
                }
            }
            *pieces.get_mut(2 * k - 1)? = best.1;
            if best.1.corner != kept.corner {
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    Some(())
}

/// Splits the spline at way points (the path stops there, at rest) until
/// every span's proven distance to the polyline is within the tolerance:
/// the worst span's end way point with the larger turn becomes a stop, the
/// splines are solved again (at most `n − 2` times). It starts from no
/// split, so it gives the same stops every time it runs.
fn tube_splits(req: &Request<'_, '_>, pieces: &mut [TubePiece]) -> Option<()> {
    let n = req.n;
    // The way point slots afresh: no corner where runs meet (the search of
    // tube mode may have used the storage).
    for k in 1..n - 1 {
        *pieces.get_mut(2 * k - 1)? = TubePiece::default();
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
    Some(())
}

/// Stops at every way point that turns by more than [`SPLINE_SHARP_TURN`]
/// (on top of [`tube_splits`]'s, which it runs first), and solves the
/// splines again.
fn sharp_splits(req: &Request<'_, '_>, pieces: &mut [TubePiece]) -> Option<()> {
    tube_splits(req, pieces)?;
    let n = req.n;
    let cos_sharp = libm::cos(SPLINE_SHARP_TURN);
    for k in 1..n - 1 {
        let (u, _) = req.segment(k - 1);
        let (w, _) = req.segment(k);
        let cos_turn: f64 = u.iter().zip(&w).map(|(x, y)| x * y).sum();
        if cos_turn < cos_sharp {
            pieces.get_mut(2 * k - 1)?.spline.stop = true;
        }
    }
    solve(req, pieces)
}

/// Where one place slows a whole run (its spans' derivative bounds cap the
/// run's speed): stop at an end of the span with the lowest cap, if the two
/// runs that makes are faster than the one (each played by one profile),
/// at most [`SPLINE_TIME_SPLITS`] times; the first split that does not
/// help ends it.
fn time_splits(
    req: &Request<'_, '_>,
    pieces: &mut [TubePiece],
    stop_line: &dyn Fn(usize) -> Option<TubePiece>,
) -> Option<()> {
    let n = req.n;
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
    Some(())
}

/// The whole path's duration with the present stops: each run its spline
/// (its stretches joined at speed), or stopping at every way point where
/// that is faster.
fn runs_time(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    stop_line: &dyn Fn(usize) -> Option<TubePiece>,
) -> Option<f64> {
    let n = req.n;
    let mut total = 0.0;
    let mut a = 0;
    while a < n - 1 {
        let b = (a + 1..n).find(|&k| is_stop(pieces, n, k)).unwrap_or(n - 1);
        total += run_total(req, pieces, a, b, stop_line)?;
        if b < n - 1 {
            total += pieces.get(2 * b - 1).map_or(0.0, TubePiece::duration);
        }
        a = b;
    }
    Some(total)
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
    Some(run(req, pieces, a, b).map_or(stop, |(t, ..)| t.min(stop)))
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
pub(crate) fn speed_cap(req: &Request<'_, '_>, b: &Bounds) -> f64 {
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

/// The run from way point `a` to `b` (at rest at both) as one spline
/// played by one profile: that profile's duration, its limits, the margin
/// its bounds cover past its ends and its dip; `None` where it leaves the
/// tube or no profile keeps the limits.
fn run(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    a: usize,
    b: usize,
) -> Option<(f64, Limits, f64, f64)> {
    // The `sine` profile's retrograde dip at rest (design §3) takes the
    // spline parameter past the run's ends: the bounds cover
    // [`SPLINE_DIP_MARGIN`] times the dip of the profile planned without
    // it, and the profile planned with them must dip no farther.
    let whole = stretch(req, pieces, a, b, (a, b), 0.0)?;
    let (mut profile, mut lim) = best_profile(req, &whole.bounds, whole.length)?;
    let margin = SPLINE_DIP_MARGIN * req.shape.retrograde_dip(&lim);
    if margin > 0.0 {
        let whole = stretch(req, pieces, a, b, (a, b), margin)?;
        (profile, lim) = best_profile(req, &whole.bounds, whole.length)?;
    }
    let dip = req.shape.retrograde_dip(&lim);
    if !(dip <= margin) {
        return None;
    }
    Some((profile, lim, margin, dip))
}

/// A stretch of a run's profile (design §14, bounds per stretch): the
/// spans from way point `a` to `b`, their proven derivative bounds, their
/// length, the speed those bounds allow and the acceleration they allow at
/// rest (`min_i amax_i/D1_i`).
#[derive(Clone, Copy, Default)]
pub(crate) struct Stretch {
    pub(crate) bounds: Bounds,
    pub(crate) length: f64,
    pub(crate) top: f64,
    pub(crate) accel: f64,
}

/// Stretch `a` to `b` of the run `run` (its first and last way points):
/// the spans' bounds, the run's first and last over `margin` past its
/// ends; `None` where a span leaves the tube.
fn stretch(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    a: usize,
    b: usize,
    run: (usize, usize),
    margin: f64,
) -> Option<Stretch> {
    let mut bounds = Bounds::default();
    let mut length = 0.0;
    for i in a..b {
        let (_, h) = req.segment(i);
        let lo = if i == run.0 { -margin } else { 0.0 };
        let hi = if i + 1 == run.1 { h + margin } else { h };
        let bound = span_bounds(req, &span(pieces, i), i, lo, hi, &mut bounds);
        if !(bound <= req.tolerance) {
            return None;
        }
        length += h;
    }
    let top = speed_cap(req, &bounds);
    let mut accel = f64::INFINITY;
    for i in 0..req.entries() {
        accel = accel.min(req.limit(i)[1] / bounds.d[0][i]);
    }
    Some(Stretch {
        bounds,
        length,
        top,
        accel,
    })
}

/// A run's plan: its profile's stretches (way points `ends[0..=count]`),
/// the speeds and accelerations along the path where they meet (0 at the
/// run's ends), each stretch's limits, the run's duration, and the margin
/// its end spans' bounds cover and the dip of its end stretches (design
/// §3).
#[derive(Clone, Copy)]
struct RunPlan {
    count: usize,
    ends: [usize; SPLINE_STRETCHES + 1],
    speeds: [f64; SPLINE_STRETCHES + 1],
    accels: [f64; SPLINE_STRETCHES + 1],
    limits: [Option<Limits>; SPLINE_STRETCHES],
    duration: f64,
    margin: f64,
    dip: f64,
    /// How far short of its first and last way points the run starts and
    /// ends along the spline (the reaches of the corners it meets at
    /// speed; 0 at rest).
    reaches: (f64, f64),
}

/// Run `a` to `b` as one spline: one profile ([`run`]), or stretches with
/// their own bounds joined at speed ([`stretched`]) where that is faster.
fn plan_run(req: &Request<'_, '_>, pieces: &[TubePiece], a: usize, b: usize) -> Option<RunPlan> {
    let (start, end) = run_ends(pieces, req.n, a, b);
    let mut best = None;
    let (v, ramp, margin) = if start.reach > 0.0 || end.reach > 0.0 {
        // A run that meets a corner at speed (design §14, runs joined at
        // a sharp corner) is stretches only, its ends at the corners'
        // states; the whole run's cap and acceleration at rest size its
        // end stretches (the one profile, rest to rest, is not planned:
        // the programme of the corners times each run many times).
        let w = stretch(req, pieces, a, b, (a, b), 0.0)?;
        (w.top, w.top * w.top / w.accel, 0.0)
    } else {
        let (profile, lim, margin, dip) = run(req, pieces, a, b)?;
        let mut ends = [b; SPLINE_STRETCHES + 1];
        ends[0] = a;
        let mut limits = [None; SPLINE_STRETCHES];
        limits[0] = Some(lim);
        best = Some(RunPlan {
            count: 1,
            ends,
            speeds: [0.0; SPLINE_STRETCHES + 1],
            accels: [0.0; SPLINE_STRETCHES + 1],
            limits,
            duration: profile,
            margin,
            dip,
            reaches: (0.0, 0.0),
        });
        let v = lim.max_velocity();
        (v, v * v / lim.max_acceleration(), margin)
    };
    // Stretches where the speed caps change; and, where the spline curves
    // (a stretch's `V` matters only through `D2` and `D3`), the same with
    // a stretch at each end of the run and a split in its middle (design
    // §14, joined at acceleration): leaving and reaching rest at low speed
    // a stretch's `V` is low, so its `A` and `J` high (the curvature term
    // `D2·V²` is not spent there), and it can hand its acceleration to
    // the next. The one profile's `V²/A` times `2^{−k}`, `k` below
    // [`SPLINE_RAMP_STRETCHES`], is the end stretches' length.
    // Curvature terms below [`SPLINE_STRAIGHT`] of the limits are
    // round-off (a straight chain's `M` are of order 1e-16 over its chords).
    let curved = stretch(req, pieces, a, b, (a, b), margin).is_some_and(|w| {
        (0..req.entries()).any(|i| {
            let [_, amax, jmax] = req.limit(i);
            w.bounds.d[1][i] * v * v > SPLINE_STRAIGHT * amax
                || w.bounds.d[2][i] * v * v * v > SPLINE_STRAIGHT * jmax
        })
    });
    // The kinds already timed: one whose stretches are those of a kind
    // before (on a few way points the ramps' nearest way points often
    // coincide) is the same plan, so it is not timed again (design §14,
    // planning time).
    let mut tried = [([b; SPLINE_STRETCHES + 1], 0usize); SPLINE_RAMP_STRETCHES as usize + 1];
    for k in 0..=SPLINE_RAMP_STRETCHES {
        let r = if k == 0 {
            0.0
        } else if curved {
            ramp / (1u32 << (k - 1)) as f64
        } else {
            break;
        };
        let mut ends = [b; SPLINE_STRETCHES + 1];
        let count = stretch_ends(req, pieces, a, b, &mut ends);
        let count = ramp_ends(req, a, b, r, &mut ends, count);
        let seen = tried.get(..k as usize).unwrap_or(&[]);
        if seen.contains(&(ends, count)) {
            continue;
        }
        if let Some(slot) = tried.get_mut(k as usize) {
            *slot = (ends, count);
        }
        if let Some(p) = stretched(req, pieces, (a, b), &ends, count, margin, (start, end)) {
            if best.is_none_or(|q: RunPlan| p.duration < q.duration) {
                best = Some(p);
            }
        }
    }
    best
}

/// Adds to the `count` stretches of run `a` to `b` in `ends` boundaries at
/// the way points nearest `r` from each end of the run and nearest its
/// middle, where `3·r` is shorter than the run, as far as
/// [`SPLINE_STRETCHES`] allows; the new count.
fn ramp_ends(
    req: &Request<'_, '_>,
    a: usize,
    b: usize,
    r: f64,
    ends: &mut [usize; SPLINE_STRETCHES + 1],
    mut count: usize,
) -> usize {
    let total: f64 = (a..b).map(|i| req.segment(i).1).sum();
    if !(r > 0.0 && 3.0 * r < total) {
        return count;
    }
    for target in [r, total / 2.0, total - r] {
        // The way point nearest `target` along the run.
        let (mut u, mut best) = (0.0, (f64::INFINITY, a));
        for i in a..=b {
            if libm::fabs(u - target) < best.0 {
                best = (libm::fabs(u - target), i);
            }
            if i < b {
                u += req.segment(i).1;
            }
        }
        let w = best.1;
        if count == SPLINE_STRETCHES || ends[..=count].contains(&w) {
            continue;
        }
        let at = ends[..=count].iter().position(|&e| e > w).unwrap_or(count);
        for m in (at..=count).rev() {
            ends[m + 1] = ends[m];
        }
        ends[at] = w;
        count += 1;
    }
    count
}

/// Way points splitting run `a` to `b` into stretches (design §14, bounds
/// per stretch) into `ends`; how many stretches. A stretch ends where the
/// next span's own speed cap ([`speed_cap`]) would widen the range of its
/// spans' caps past [`SPLINE_STRETCH_RATIO`]; past [`SPLINE_STRETCHES`]
/// the two neighbours whose caps are closest merge.
fn stretch_ends(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    a: usize,
    b: usize,
    ends: &mut [usize; SPLINE_STRETCHES + 1],
) -> usize {
    let cap = |i: usize| {
        let (_, h) = req.segment(i);
        let mut bounds = Bounds::default();
        span_bounds(req, &span(pieces, i), i, 0.0, h, &mut bounds);
        speed_cap(req, &bounds)
    };
    // Each stretch's range of caps, lowest and highest.
    let mut range = [(0.0, 0.0); SPLINE_STRETCHES];
    let c = cap(a);
    range[0] = (c, c);
    ends[0] = a;
    let mut count = 1;
    for i in a + 1..b {
        let c = cap(i);
        let (lo, hi) = range[count - 1];
        let (lo2, hi2) = (lo.min(c), hi.max(c));
        if hi2 <= SPLINE_STRETCH_RATIO * lo2 {
            range[count - 1] = (lo2, hi2);
            continue;
        }
        if count == SPLINE_STRETCHES {
            // Merge the neighbours whose joined range is narrowest.
            let mut best = (f64::INFINITY, 0);
            for k in 0..count - 1 {
                let w = range[k].1.max(range[k + 1].1) / range[k].0.min(range[k + 1].0);
                if w < best.0 {
                    best = (w, k);
                }
            }
            let k = best.1;
            range[k] = (
                range[k].0.min(range[k + 1].0),
                range[k].1.max(range[k + 1].1),
            );
            for m in k + 1..count - 1 {
                range[m] = range[m + 1];
                ends[m] = ends[m + 1];
            }
            count -= 1;
        }
        ends[count] = i;
        range[count] = (c, c);
        count += 1;
    }
    ends[count] = b;
    count
}

/// Run `a` to `b` as the `count` stretches of `ends` joined at speed
/// (design §14, bounds per stretch); `None` where that is one stretch or
/// no joined plan keeps the limits. The end stretches' bounds cover
/// `margin` past the run's ends, widened once to [`SPLINE_DIP_MARGIN`]
/// times their own dip if they dip farther.
fn stretched(
    req: &Request<'_, '_>,
    pieces: &[TubePiece],
    (a, b): (usize, usize),
    ends: &[usize; SPLINE_STRETCHES + 1],
    count: usize,
    margin: f64,
    (start, end): (End, End),
) -> Option<RunPlan> {
    let joined = start.reach > 0.0 || end.reach > 0.0;
    if count < 2 && !joined || count == 0 {
        return None;
    }
    let mut margin = margin;
    for _ in 0..2 {
        let mut st = [Stretch::default(); SPLINE_STRETCHES];
        for (s, slot) in st.iter_mut().enumerate().take(count) {
            *slot = stretch(req, pieces, ends[s], ends[s + 1], (a, b), margin)?;
        }
        // A run that meets a corner at speed starts (ends) that corner's
        // reach into its first (short of its last) span: the corner's
        // entry and exit points lie on the straight spans beside it.
        st.get_mut(0)?.length -= start.reach;
        st.get_mut(count - 1)?.length -= end.reach;
        if !(st[0].length > 0.0 && st[count - 1].length > 0.0) {
            return None;
        }
        let j = join(req, st.get(..count)?, (start, end))?;
        let dip = [j.limits[0], j.limits[count - 1]]
            .into_iter()
            .flatten()
            .map(|l| req.shape.retrograde_dip(&l))
            .fold(0.0, f64::max);
        if dip <= margin {
            return Some(RunPlan {
                count,
                ends: *ends,
                margin,
                dip,
                reaches: (start.reach, end.reach),
                ..j
            });
        }
        margin = SPLINE_DIP_MARGIN * dip;
    }
    None
}

/// The speeds and accelerations where stretches `st` meet and each
/// stretch's limits, for the shortest sum of their profiles (in a
/// [`RunPlan`] whose ends and margins the caller fills): a dynamic
/// programme over [`SPLINE_JOIN_SPEEDS`] speeds per meeting point
/// (fractions of the lower of its two stretches' caps; never 0, which the
/// stops of [`time_splits`] cover), each at zero acceleration or at
/// `±`[`SPLINE_JOIN_ACCEL`] of the lower of their accelerations at rest (a
/// stretch's profile can start or end at a nonzero acceleration, not both:
/// [`stretch_motion`]), then a local search of each speed and acceleration
/// by [`SPLINE_JOIN_STEPS`].
fn join(req: &Request<'_, '_>, st: &[Stretch], (start, end): (End, End)) -> Option<RunPlan> {
    const G: usize = SPLINE_JOIN_SPEEDS * 3;
    let k = st.len();
    let pair = |j: usize| match (j.checked_sub(1).and_then(|i| st.get(i)), st.get(j)) {
        (Some(x), Some(y)) if j < k => (x.top.min(y.top), x.accel.min(y.accel)),
        _ => (0.0, 0.0),
    };
    // Node `g` of meeting point `j`: speed `g/3`, acceleration `g % 3`.
    let node = |j: usize, g: usize| -> (f64, f64) {
        let (cap, acc) = pair(j);
        let c = cap * (g / 3 + 1) as f64 / (SPLINE_JOIN_SPEEDS + 1) as f64;
        let alpha = match g % 3 {
            0 => 0.0,
            1 => SPLINE_JOIN_ACCEL * acc,
            _ => -SPLINE_JOIN_ACCEL * acc,
        };
        (c, alpha)
    };
    let nodes = |j: usize| if j == 0 || j == k { 1 } else { G };
    // The run's ends: at rest, or the states of the corners it meets at
    // speed.
    let end = |j: usize, g: usize| {
        if j == 0 {
            (start.speed, start.accel)
        } else if j == k {
            (end.speed, end.accel)
        } else {
            node(j, g)
        }
    };
    let time = |s: usize, x: (f64, f64), y: (f64, f64)| -> Option<(f64, Limits)> {
        if x.1 != 0.0 && y.1 != 0.0 {
            return None;
        }
        stretch_profile(req, st.get(s)?, x, y)
    };
    // A lower bound on stretch `s`'s time between two states, whatever its
    // limits ([`glide_floor`] at the stretch's cap and acceleration at
    // rest, above every candidate's `V` and `A`): a pair that could not
    // improve on the best so far even at its bound is not timed (design
    // §14, planning time). Sums of floats are monotone in each term, so a
    // skipped pair could not have been kept: the plan is as before.
    let floor = |s: usize, x: (f64, f64), y: (f64, f64)| {
        st.get(s)
            .map_or(0.0, |t| glide_floor(t.length, x.0, y.0, t.top, t.accel))
    };
    let mut cost = [[f64::INFINITY; G]; SPLINE_STRETCHES + 1];
    let mut from = [[0usize; G]; SPLINE_STRETCHES + 1];
    cost[0][0] = 0.0;
    for j in 1..=k {
        for g in 0..nodes(j) {
            for h in 0..nodes(j - 1) {
                let before = cost[j - 1][h];
                if !before.is_finite() {
                    continue;
                }
                let (x, y) = (end(j - 1, h), end(j, g));
                if !(before + floor(j - 1, x, y) < cost[j][g]) {
                    continue;
                }
                if let Some((t, _)) = time(j - 1, x, y) {
                    if before + t < cost[j][g] {
                        cost[j][g] = before + t;
                        from[j][g] = h;
                    }
                }
            }
        }
    }
    if !cost[k][0].is_finite() {
        return None;
    }
    let mut at = [(0.0, 0.0); SPLINE_STRETCHES + 1];
    let mut g = 0;
    for j in (0..=k).rev() {
        at[j] = end(j, g);
        g = from[j][g];
    }
    let mut times = [(0.0, None); SPLINE_STRETCHES];
    for s in 0..k {
        let (t, l) = time(s, at[s], at[s + 1])?;
        times[s] = (t, Some(l));
    }
    for step in SPLINE_JOIN_STEPS {
        for j in 1..k {
            let (cap, acc) = pair(j);
            let (c, alpha) = at[j];
            for moved in [
                (c * (1.0 + step), alpha),
                (c * (1.0 - step), alpha),
                (c, alpha + step * acc),
                (c, alpha - step * acc),
            ] {
                if !(moved.0 > 0.0 && moved.0 < cap) {
                    continue;
                }
                // Timed only where the floors could beat the two stretches'
                // times (as in the programme above).
                let now = times[j - 1].0 + times[j].0;
                let fy = floor(j, moved, at[j + 1]);
                if !(floor(j - 1, at[j - 1], moved) + fy < now) {
                    continue;
                }
                let Some(x) = time(j - 1, at[j - 1], moved) else {
                    continue;
                };
                if !(x.0 + fy < now) {
                    continue;
                }
                let Some(y) = time(j, moved, at[j + 1]) else {
                    continue;
                };
                if x.0 + y.0 < now {
                    at[j] = moved;
                    times[j - 1] = (x.0, Some(x.1));
                    times[j] = (y.0, Some(y.1));
                }
            }
        }
    }
    let mut plan = RunPlan {
        count: k,
        ends: [0; SPLINE_STRETCHES + 1],
        speeds: [0.0; SPLINE_STRETCHES + 1],
        accels: [0.0; SPLINE_STRETCHES + 1],
        limits: [None; SPLINE_STRETCHES],
        duration: 0.0,
        margin: 0.0,
        dip: 0.0,
        reaches: (0.0, 0.0),
    };
    for (j, &(c, alpha)) in at.iter().enumerate().take(k + 1) {
        (plan.speeds[j], plan.accels[j]) = (c, alpha);
    }
    for (s, &(t, lim)) in times.iter().enumerate().take(k) {
        plan.limits[s] = lim;
        plan.duration += t;
    }
    Some(plan)
}

/// A lower bound on the duration of any motion along a stretch of
/// `length` from speed `c0` to `c1` whose speed stays within `v` and
/// acceleration within `a` (design §14, planning time): the double
/// integrator's shortest time (a jerk limit, the acceleration at the ends
/// and the shape only lengthen it), at least `length/v`; lowered for its
/// round-off (an absolute [`TUBE_FLOOR_ABSOLUTE`]`·v/a`, the scale of its cancellations, and
/// a relative [`TUBE_FLOOR_RELATIVE`]). 0 where an input is out of its
/// domain. A profile of design §8 under limits `V ≤ v`, `A ≤ a` keeps them
/// (hard limits, design §7), so its duration is at least this.
pub(crate) fn glide_floor(length: f64, c0: f64, c1: f64, v: f64, a: f64) -> f64 {
    let ok = |x: f64| x.is_finite() && x >= 0.0;
    if !(ok(length) && ok(c0) && ok(c1) && v.is_finite() && a.is_finite())
        || !(v > 0.0 && a > 0.0 && c0 <= v && c1 <= v)
    {
        return 0.0;
    }
    let cruise = length / v;
    let (q0, q1) = (c0 * c0, c1 * c1);
    // Speeding up to a peak then braking at `a` reaches `(length, c1)`
    // without passing it when the length allows the change of speed;
    // otherwise the cruise bound alone.
    let t = if 2.0 * a * length >= libm::fabs(q0 - q1) {
        let peak2 = a * length + 0.5 * (q0 + q1);
        if peak2 <= v * v {
            (2.0 * sqrt(peak2) - c0 - c1) / a
        } else {
            (2.0 * v - c0 - c1) / a + (length - (2.0 * v * v - q0 - q1) / (2.0 * a)) / v
        }
    } else {
        cruise
    };
    (t.max(cruise) - TUBE_FLOOR_ABSOLUTE * v / a).max(0.0) * (1.0 - TUBE_FLOOR_RELATIVE)
}

/// The fastest profile over stretch `st` from `(speed, acceleration)`
/// `x` to `y` along the path that its bounds allow, and its limits: `V`
/// from the higher end speed up to the stretch's cap, a grid of
/// [`SPLINE_STRETCH_GRID`] speeds by as many acceleration shares, then a
/// local search by [`SPLINE_STRETCH_STEPS`].
pub(crate) fn stretch_profile(
    req: &Request<'_, '_>,
    st: &Stretch,
    x: (f64, f64),
    y: (f64, f64),
) -> Option<(f64, Limits)> {
    let low = x.0.max(y.0);
    let room = st.top - low;
    if !(room >= 0.0 && st.top.is_finite()) {
        return None;
    }
    // A candidate is timed only where its first reachable duration, lowered
    // by `TUBE_FLOOR_RELATIVE`, could beat the best so far (design §14,
    // planning time): one that cannot win is not planned, so the best and
    // the search's path are as before.
    let duration = |f: f64, lambda: f64, best: Option<f64>| -> Option<(f64, Limits)> {
        if !(f > 0.0 && f <= 1.0 && lambda > 0.0 && lambda <= 1.0) {
            return None;
        }
        let lim = limits_with(req, &st.bounds, low + f * room, lambda)?;
        // Nor where its limits' floor (speed and acceleration alone) could
        // not beat it.
        let floor = glide_floor(
            st.length,
            x.0,
            y.0,
            lim.max_velocity(),
            lim.max_acceleration(),
        );
        if best.is_some_and(|b| !(floor < b)) {
            return None;
        }
        // An end speed above the shape's usable speed, or an end state
        // whose acceleration, taken to zero, would pass it (the speed grows
        // by at most `2·a²/jmax` while it is released, as for tube mode's
        // lines), or an acceleration past the usable one, would be braked
        // into the limits first (design §8), outside the proven bounds.
        let usable_v = req.shape.usable_max_velocity(&lim);
        let usable_a = req.shape.usable_max_acceleration(lim.max_acceleration());
        for (c, alpha) in [x, y] {
            if !(c + 2.0 * alpha * alpha / lim.max_jerk() <= usable_v
                && libm::fabs(alpha) <= usable_a)
            {
                return None;
            }
        }
        let could = |bound: f64| best.is_none_or(|b| bound * (1.0 - TUBE_FLOOR_RELATIVE) < b);
        let t = stretch_duration(req, st.length, x, y, &lim, could)?;
        Some((t, lim))
    };
    const G: usize = SPLINE_STRETCH_GRID;
    let mut best: Option<(f64, Limits, f64, f64)> = None;
    for k in 0..G {
        let f = 1.0 - k as f64 / G as f64;
        for s in 1..=G {
            let lambda = s as f64 / G as f64;
            if let Some((t, lim)) = duration(f, lambda, best.map(|b| b.0)) {
                if best.is_none_or(|(b, ..)| t < b) {
                    best = Some((t, lim, f, lambda));
                }
            }
        }
    }
    for step in SPLINE_STRETCH_STEPS {
        let Some((_, _, f, lambda)) = best else { break };
        for (df, dl) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
            if let Some((t, lim)) = duration(f + df, lambda + dl, best.map(|b| b.0)) {
                if best.is_none_or(|(b, ..)| t < b) {
                    best = Some((t, lim, f + df, lambda + dl));
                }
            }
        }
    }
    best.map(|(t, lim, ..)| (t, lim))
}

/// The 1-D profile of design §8 over `length` from `(speed,
/// acceleration)` `x` to `y` under `lim`, in the path's shape, and whether
/// it is planned backwards: a profile of §8 ends at zero acceleration, so
/// one that must end at `y.1 ≠ 0` is planned from `(0, y.0, −y.1)` to
/// `(length, x.0)` and read at `T − t` ([`along`]); `x.1` and `y.1` are
/// not both nonzero. `None` where it fails or, leaving or reaching a
/// speed, would move backwards (checked exactly on each of its pieces: the
/// spline's bounds hold only over the stretch, and its spans are timed by
/// when the profile first reaches them). From and to rest the `sine`
/// profile's dip (design §3) is the run's margin, as for one profile.
pub(crate) fn stretch_motion(
    req: &Request<'_, '_>,
    length: f64,
    x: (f64, f64),
    y: (f64, f64),
    lim: &Limits,
) -> Option<(Motion, bool)> {
    let reversed = y.1 != 0.0;
    let (s0, a0, s1) = if reversed {
        (y.0, -y.1, x.0)
    } else {
        (x.0, x.1, y.0)
    };
    let acc = [a0];
    let m = plan_motion(
        &[0.0],
        &[s0],
        if a0 == 0.0 { &[] } else { &acc },
        &Target::Position {
            p2: &[length],
            v2: &[s1],
        },
        &MotionLimits::Same(*lim),
        MotionOptions {
            shape: req.shape,
            sync: Sync::Time,
            duration: None,
        },
    )
    .ok()?;
    if !m.profiles().all(|seg| forwards(seg, s0, s1, lim)) {
        return None;
    }
    Some((m, reversed))
}

/// [`stretch_motion`]'s duration alone, the same profile to the bit
/// ([`plan_one_axis`]: no [`Motion`] made; design §14, planning time),
/// `None` where [`stretch_motion`] is `None` and where not `keep(bound)`
/// (the profile's first reachable duration, design §9, from which its
/// duration only grows: a profile that cannot win is not timed).
fn stretch_duration(
    req: &Request<'_, '_>,
    length: f64,
    x: (f64, f64),
    y: (f64, f64),
    lim: &Limits,
    keep: impl FnOnce(f64) -> bool,
) -> Option<f64> {
    let (s0, a0, s1) = if y.1 != 0.0 {
        (y.0, -y.1, x.0)
    } else {
        (x.0, x.1, y.0)
    };
    let (seg, duration) = plan_one_axis(s0, a0, length, s1, lim, req.shape, keep).ok()??;
    forwards(&seg, s0, s1, lim).then_some(duration)
}

/// Whether a stretch's profile `seg` from speed `s0` to `s1` never moves
/// backwards, checked exactly on each of its pieces but those at a rest end
/// (design §14, bounds per stretch; the dip at rest is the run's margin).
fn forwards(seg: &Segment, s0: f64, s1: f64, lim: &Limits) -> bool {
    if !(s0 > 0.0 || s1 > 0.0) {
        return true;
    }
    // 0 ≤ v ≤ 2V on a piece exactly when |v − V| ≤ V there.
    let v = lim.max_velocity();
    let count = seg.pieces().len();
    for (k, q) in seg.pieces().iter().enumerate() {
        if (k == 0 && s0 == 0.0) || (k + 1 == count && s1 == 0.0) {
            continue;
        }
        let mut shifted = *q;
        shifted.coefficients[1] -= v;
        if !(shifted.max_abs_velocity() <= v) {
            return false;
        }
    }
    true
}

/// Writes run `a` to `b`'s spans and its interior way points, stretch by
/// stretch, the run starting at `start` on the path.
fn write_run(
    req: &Request<'_, '_>,
    pieces: &mut [TubePiece],
    a: usize,
    b: usize,
    plan: &RunPlan,
    start: f64,
) -> Option<()> {
    let dim = req.dim.min(MAX_AXES);
    let (margin, dip) = (plan.margin, plan.dip);
    let mut at = start;
    for s in 0..plan.count {
        let (sa, sb) = (*plan.ends.get(s)?, *plan.ends.get(s + 1)?);
        // A run that meets a corner at speed starts its reach into its
        // first span and ends its reach short of its last.
        let skip = if s == 0 { plan.reaches.0 } else { 0.0 };
        let short = if s + 1 == plan.count {
            plan.reaches.1
        } else {
            0.0
        };
        let length: f64 = (sa..sb).map(|i| req.segment(i).1).sum::<f64>() - skip - short;
        let x = (*plan.speeds.get(s)?, *plan.accels.get(s)?);
        let y = (*plan.speeds.get(s + 1)?, *plan.accels.get(s + 1)?);
        let (profile, reversed) = stretch_motion(req, length, x, y, &(*plan.limits.get(s)?)?)?;
        // Each span's time: when the profile first reaches its way point
        // (the profile is monotone between its ends; design §3).
        let duration = profile.duration();
        let mut u0 = -skip;
        let mut t0 = 0.0;
        for i in sa..sb {
            let (_, h) = req.segment(i);
            let u1 = u0 + h;
            let mut this = span(pieces, i);
            this.reversed = reversed;
            this.length = length;
            let t1 = if i + 1 == sb {
                duration
            } else {
                reach_time(&profile, &this, u1, t0, duration)
            };
            this.u0 = u0;
            this.t0 = t0;
            this.duration = t1 - t0;
            let (lo, hi) = (
                if i == a { -margin } else { 0.0 },
                if i + 1 == b { h + margin } else { h },
            );
            // The `sine` profile's dip takes the first and last spans past
            // the run's ends (design §3): measured too, as tube mode's
            // lines are.
            let measured = measure(
                req,
                &this,
                i,
                if i == a { -dip } else { 0.0 },
                if i + 1 == b { h + dip } else { h },
            );
            // The hull's bound, or a sample of the curve beyond it by
            // round-off (distances of order 1e-16 on a straight chain).
            let bound = span_bounds(req, &this, i, lo, hi, &mut Bounds::default()).max(measured);
            // Way point `i` (slot `2i − 1`) before this span: its speed
            // and the spline's distance near it (the second half of the
            // span before, the first half of this one).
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
                let speed = along(&profile, &this, t0).map_or(0.0, |s| s.v)
                    * derivative_norm(&this, dim, 0.0);
                *pieces.get_mut(2 * i - 1)? = TubePiece::spline_waypoint(
                    req.tube_point(i),
                    dim,
                    at + t0,
                    speed,
                    near,
                    bound_near.max(bound),
                );
            }
            *pieces.get_mut(2 * i)? =
                TubePiece::spline_span(profile, this, dim, at + t0, measured, bound);
            u0 = u1;
            t0 = t1;
        }
        at += duration;
    }
    Some(())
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
pub(crate) fn span_bounds(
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
    if !req.cut() {
        return [&p0, &p1, &p2, &p3]
            .into_iter()
            .map(|p| req.distance(i, p))
            .fold(0.0, f64::max);
    }
    // A curve inside the corners (design §14, one curve inside the tube):
    // its span runs from inside one corner to inside the next, so it is
    // proven piece by piece ([`SPLINE_CURVE_PIECES`] equal parts of
    // `[lo, hi]`, each a cubic with its own four control points), each
    // against the segment whose capsule (the points within `δ` of it, a
    // convex set) holds its control points best, of the span's own and the
    // two beside it: each part's hull, and so the span, lies in a capsule,
    // inside the tube.
    let mut worst: f64 = 0.0;
    for part in 0..SPLINE_CURVE_PIECES {
        let w0 = lo + len * part as f64 / SPLINE_CURVE_PIECES as f64;
        let w1 = lo + len * (part + 1) as f64 / SPLINE_CURVE_PIECES as f64;
        let third = (w1 - w0) / 3.0;
        let (mut q0, mut q1, mut q2, mut q3) = (
            [0.0; MAX_AXES],
            [0.0; MAX_AXES],
            [0.0; MAX_AXES],
            [0.0; MAX_AXES],
        );
        for k in 0..dim {
            let a = span.derivatives(k, w0);
            let b = span.derivatives(k, w1);
            q0[k] = a[0];
            q1[k] = a[0] + third * a[1];
            q2[k] = b[0] - third * b[1];
            q3[k] = b[0];
        }
        let hull = |s: usize| {
            [&q0, &q1, &q2, &q3]
                .into_iter()
                .map(|p| req.distance(s, p))
                .fold(0.0, f64::max)
        };
        let mut best = hull(i);
        if i > 0 {
            best = best.min(hull(i - 1));
        }
        if i + 2 < req.n {
            best = best.min(hull(i + 1));
        }
        worst = worst.max(best);
    }
    worst
}

/// The span's largest distance to the polyline near segment `i` over
/// `w ∈ [lo, hi]`: [`SPLINE_DEVIATION_SAMPLES`] samples, the largest
/// refined by a golden section search between its neighbours.
pub(crate) fn measure(req: &Request<'_, '_>, span: &Span, i: usize, lo: f64, hi: f64) -> f64 {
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
pub(crate) fn reach_time(m: &Motion, span: &Span, u: f64, lo: f64, hi: f64) -> f64 {
    let (mut a, mut b) = (lo, hi);
    for _ in 0..SPLINE_BISECTION_STEPS {
        let mid = 0.5 * (a + b);
        if along(m, span, mid).is_none_or(|s| s.p >= u) {
            b = mid;
        } else {
            a = mid;
        }
    }
    b
}

/// The profile's limits at speed fraction `f` and acceleration share
/// `lambda` of the bounds' budget, `V = f·V_top` ([`limits_with`]).
fn limits_at(req: &Request<'_, '_>, b: &Bounds, top: f64, f: f64, lambda: f64) -> Option<Limits> {
    limits_with(req, b, top * f, lambda)
}

/// The profile's limits at speed `v` and acceleration share `lambda` of
/// the bounds' budget: `A = λ·min_i (amax_i − D2_i·V²)/D1_i`,
/// `J = min_i (jmax_i − 3·D2_i·V·A − D3_i·V³)/D1_i` (the chain rule of the
/// module's docs).
fn limits_with(req: &Request<'_, '_>, b: &Bounds, v: f64, lambda: f64) -> Option<Limits> {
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
fn best_profile(req: &Request<'_, '_>, b: &Bounds, total: f64) -> Option<(f64, Limits)> {
    let top = speed_cap(req, b);
    if !(top > 0.0 && top.is_finite()) {
        return None;
    }
    // Timed only where the first reachable duration could beat the best so
    // far (design §14, planning time; as [`stretch_profile`]).
    let duration = |f: f64, lambda: f64, best: Option<f64>| -> Option<(f64, Limits)> {
        if !(f > 0.0 && f <= 1.0 && lambda > 0.0 && lambda <= 1.0) {
            return None;
        }
        let lim = limits_at(req, b, top, f, lambda)?;
        let floor = glide_floor(total, 0.0, 0.0, lim.max_velocity(), lim.max_acceleration());
        if best.is_some_and(|b| !(floor < b)) {
            return None;
        }
        let could = |bound: f64| best.is_none_or(|b| bound * (1.0 - TUBE_FLOOR_RELATIVE) < b);
        let (_, t) = plan_one_axis(0.0, 0.0, total, 0.0, &lim, req.shape, could).ok()??;
        Some((t, lim))
    };
    let mut best: Option<(f64, Limits, f64, f64)> = None;
    for k in 0..SPLINE_SPEEDS {
        let f = 1.0 - k as f64 / SPLINE_SPEEDS as f64;
        for s in 1..=SPLINE_SHARES {
            let lambda = s as f64 / SPLINE_SHARES as f64;
            if let Some((t, lim)) = duration(f, lambda, best.map(|b| b.0)) {
                if best.is_none_or(|(b, ..)| t < b) {
                    best = Some((t, lim, f, lambda));
                }
            }
        }
    }
    for step in SPLINE_SEARCH_STEPS {
        let Some((_, _, f, lambda)) = best else { break };
        for (df, dl) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
            if let Some((t, lim)) = duration(f + df, lambda + dl, best.map(|b| b.0)) {
                if best.is_none_or(|(b, ..)| t < b) {
                    best = Some((t, lim, f + df, lambda + dl));
                }
            }
        }
    }
    best.map(|(t, lim, ..)| (t, lim))
}

/// The entries of `limits` (one for norm limits, one per axis) `k`:
/// `vmax`, `amax`, `jmax`, shrunk by [`SPLINE_LIMIT_MARGIN`] for the
/// round-off of the chain rule's products (the spline's and the curved
/// corners' bounds, `bend`).
pub(crate) fn shrunk_limits(limits: &PathLimits<'_>, k: usize) -> [f64; 3] {
    let raw = match limits {
        PathLimits::Norm(l) => [l.max_velocity(), l.max_acceleration(), l.max_jerk()],
        PathLimits::PerAxis(a) => {
            let get = |s: &[f64]| s.get(k).copied().unwrap_or(f64::NAN);
            [
                get(a.max_velocity()),
                get(a.max_acceleration()),
                get(a.max_jerk()),
            ]
        }
    };
    raw.map(|x| x * (1.0 - SPLINE_LIMIT_MARGIN))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// A seeded sequence in `[0, 1)` (a 64-bit LCG's top bits).
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// The searches' 1-D profiles (design §14, planning time): without a
    /// `Motion`, `plan_one_axis` gives `plan_motion`'s one axis to the bit
    /// (its segment and duration), every shape, from rest and moving, with
    /// an acceleration at the start; its bound is never above the duration
    /// (less `TUBE_FLOOR_RELATIVE`), and neither is `glide_floor` at the
    /// profile's own speed and acceleration.
    #[test]
    fn one_axis_profiles_are_plan_motions_and_their_floors_hold() {
        let mut r = Lcg(0x5eed_0014);
        let (mut planned, mut bounded) = (0, 0);
        for k in 0..3000 {
            let shape = [Shape::ConstantJerk, Shape::Sine, Shape::Smooth][k % 3];
            let v = 0.2 + 2.0 * r.next();
            let lim = Limits::new(v, 0.5 + 4.0 * r.next(), 2.0 + 40.0 * r.next()).unwrap();
            let usable = shape.usable_max_velocity(&lim);
            let (s0, s1) = if k % 4 == 0 {
                (0.0, 0.0)
            } else {
                (usable * r.next() * 0.7, usable * r.next() * 0.7)
            };
            let a0 = if k % 5 < 2 {
                0.0
            } else {
                (r.next() - 0.5) * 0.6 * shape.usable_max_acceleration(lim.max_acceleration())
            };
            let length = 0.01 + 3.0 * r.next();
            let acc = [a0];
            let m = plan_motion(
                &[0.0],
                &[s0],
                if a0 == 0.0 { &[] } else { &acc },
                &Target::Position {
                    p2: &[length],
                    v2: &[s1],
                },
                &MotionLimits::Same(lim),
                MotionOptions {
                    shape,
                    sync: Sync::Time,
                    duration: None,
                },
            );
            let mut bound = f64::NAN;
            let one = plan_one_axis(s0, a0, length, s1, &lim, shape, |b| {
                bound = b;
                true
            });
            match (m, one) {
                (Ok(m), Ok(Some((seg, d)))) => {
                    planned += 1;
                    assert_eq!(m.duration().to_bits(), d.to_bits(), "case {k}");
                    assert_eq!(m.profiles().next(), Some(&seg), "case {k}");
                    assert!(
                        bound * (1.0 - TUBE_FLOOR_RELATIVE) <= d,
                        "case {k}: {bound} > {d}"
                    );
                    if a0 == 0.0 && s0 <= v && s1 <= v {
                        let f = glide_floor(length, s0, s1, v, lim.max_acceleration());
                        assert!(f <= d, "case {k}: floor {f} > {d}");
                        bounded += 1;
                    }
                }
                (m, one) => assert!(
                    m.is_err() && one.is_err(),
                    "case {k}: {:?} against {:?}",
                    m.is_ok(),
                    one.is_ok()
                ),
            }
        }
        assert!(planned > 2500 && bounded > 1000, "{planned} {bounded}");
    }
}
