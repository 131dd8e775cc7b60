//! One curve inside the tube (design §14, "One curve inside the tube"): a
//! candidate for the whole path beside the corner search, a C2 cubic
//! spline through the way points moved inside their corners, timed as one
//! parameter profile by the dense spline's machinery (`spline.rs`: chain
//! rule bounds `D1`, `D2`, `D3` per stretch, stretches meeting at speed).
//!
//! Where the optimum cuts a sharp turn across the overlap of the two
//! segments' capsules, at speed, and runs several close turns as one
//! motion, the corner chain needs its own stretch of both segments per
//! corner and stops where a short segment is shared. The curve need not
//! pass through the way points: interior way point `p_i` is moved along
//! its turn's inner lateral `l_i = (u_i − u_{i−1})/|u_i − u_{i−1}|` by a
//! cut `c_i = f_i·c_max,i`, `c_max,i = δ/cos(θ_i/2)` (`θ_i` the turn: the
//! depth at which the moved point is `δ` from both segments' lines, where
//! the two capsules' overlap ends), at most the shorter of its segments,
//! and slid along its bisector `b_i` by `g_i·c_max,i` (where along the
//! turn the curve turns hardest). The spline through the moved knots
//! (chord-length parameter, parabolic ends, at rest exactly at the path's
//! first and last way point) is proven inside the tube span by span: each
//! of [`crate::spline::SPLINE_CURVE_PIECES`] equal parts of a span has its
//! four Bézier control points all in one segment's `δ`-capsule (a convex
//! set, so the part's hull is in it), of the span's own segment and the
//! two beside it (`spline::span_bounds`).
//!
//! The cuts are searched in bounded work: every cut at each share of
//! [`TUBE_CURVE_SHARES`] (dropped if the best is not faster than stopping),
//! then coordinate passes moving one cut or slide by each of
//! [`TUBE_CURVE_STEPS`] either way, kept where the path is faster. No
//! allocation: the knots live in a fixed array of [`TUBE_CURVE_CORNERS`]
//! interior way points at most.

use super::Planner;
use crate::motion::MAX_AXES;
use crate::spline;
use crate::tube::{TubePiece, TUBE_SPLINE_SEARCH_CORNERS};
use libm::sqrt;

/// Interior way points at most for the curve candidate (design §14, one
/// curve inside the tube): the corner search's own limit beside a spline,
/// since the curve is searched per corner too. At least two: a single
/// turn is the corner search's own case.
pub const TUBE_CURVE_CORNERS: usize = TUBE_SPLINE_SEARCH_CORNERS;

/// The shares `f` of each corner's largest cut `c_max` tried for every
/// corner at once before the coordinate passes (design §14).
pub const TUBE_CURVE_SHARES: [f64; 8] = [0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 0.97];

/// The steps (shares of `c_max`) by which the coordinate passes move one
/// corner's cut or slide either way (design §14).
pub const TUBE_CURVE_STEPS: [f64; 5] = [0.16, 0.08, 0.04, 0.02, 0.01];

/// The largest slide of a moved way point along its bisector, either way,
/// as a share of its largest cut (design §14).
pub const TUBE_CURVE_SLIDE: f64 = 0.5;

/// Coordinate passes per step of [`TUBE_CURVE_STEPS`] at most; a pass that
/// shortens nothing ends the step.
pub const TUBE_CURVE_PASSES: usize = 2;

const POINTS: usize = TUBE_CURVE_CORNERS + 2;

/// Curves the search remembers (their cuts, slides and durations), the
/// latest kept where more are timed (design §14, planning time).
pub const TUBE_CURVE_SEEN: usize = 64;

/// The curves timed so far: cuts, slides and duration (`None`: outside
/// the tube or no profile), in a ring of [`TUBE_CURVE_SEEN`].
struct Seen {
    cuts: [([f64; POINTS], [f64; POINTS], Option<f64>); TUBE_CURVE_SEEN],
    count: usize,
}

/// The way points moved inside their corners, then the way points
/// themselves (the `spline::Request` of a curve inside the corners).
struct Knots {
    pts: [f64; 2 * POINTS * MAX_AXES],
    /// Each interior way point's inner lateral and its bisector (units)
    /// and its largest cut.
    lateral: [[f64; MAX_AXES]; POINTS],
    along: [[f64; MAX_AXES]; POINTS],
    cmax: [f64; POINTS],
}

/// The fastest curve the search finds: its duration and each interior way
/// point's share of its largest cut.
#[derive(Clone, Copy)]
pub(crate) struct Curve {
    pub(crate) duration: f64,
    shares: [f64; POINTS],
    /// Each interior way point's slide along its bisector `u_{i−1} + u_i`
    /// (a share of its largest cut, at most [`TUBE_CURVE_SLIDE`] either
    /// way): where along the turn the curve turns hardest.
    slides: [f64; POINTS],
}

fn knots(plan: &Planner<'_, '_>) -> Option<Knots> {
    let (n, dim) = (plan.n, plan.dim);
    if !(3..=POINTS).contains(&n) || dim > MAX_AXES {
        return None;
    }
    let mut k = Knots {
        pts: [0.0; 2 * POINTS * MAX_AXES],
        lateral: [[0.0; MAX_AXES]; POINTS],
        along: [[0.0; MAX_AXES]; POINTS],
        cmax: [0.0; POINTS],
    };
    let p = |i: usize, x: usize| plan.points.get(i * dim + x).copied().unwrap_or(0.0);
    for i in 0..n {
        for x in 0..dim {
            *k.pts.get_mut(i * dim + x)? = p(i, x);
            *k.pts.get_mut((n + i) * dim + x)? = p(i, x);
        }
    }
    for i in 1..n - 1 {
        let (mut u1, mut u2) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
        for x in 0..dim {
            u1[x] = p(i, x) - p(i - 1, x);
            u2[x] = p(i + 1, x) - p(i, x);
        }
        let (l1, l2) = (norm(&u1), norm(&u2));
        let (mut l, mut sum) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
        for x in 0..dim {
            l[x] = u2[x] / l2 - u1[x] / l1;
            sum[x] = u2[x] / l2 + u1[x] / l1;
        }
        let d = norm(&l);
        if !(d > 0.0) {
            // Collinear: nothing to cut.
            continue;
        }
        for v in &mut l {
            *v /= d;
        }
        // `|u_1 + u_2|/2 = cos(θ/2)`: the moved point is `c·cos(θ/2)` from
        // each segment's line.
        let half = norm(&sum) / 2.0;
        let deep = if half > 0.0 {
            plan.tolerance / half
        } else {
            f64::INFINITY
        };
        *k.lateral.get_mut(i)? = l;
        if half > 0.0 {
            for v in &mut sum {
                *v /= 2.0 * half;
            }
            *k.along.get_mut(i)? = sum;
        }
        *k.cmax.get_mut(i)? = deep.min(l1).min(l2);
    }
    Some(k)
}

fn norm(x: &[f64; MAX_AXES]) -> f64 {
    sqrt(x.iter().map(|v| v * v).sum())
}

impl Knots {
    /// The knots for the cuts `shares` (of each corner's largest).
    fn cut(&mut self, plan: &Planner<'_, '_>, shares: &[f64; POINTS], slides: &[f64; POINTS]) {
        let (n, dim) = (plan.n, plan.dim.min(MAX_AXES));
        for i in 1..n.min(POINTS).saturating_sub(1) {
            let (c, g) = (self.cmax[i] * shares[i], self.cmax[i] * slides[i]);
            for x in 0..dim {
                let p = self.pts.get((n + i) * dim + x).copied().unwrap_or(0.0);
                let q = p + c * self.lateral[i][x] + g * self.along[i][x];
                if let Some(slot) = self.pts.get_mut(i * dim + x) {
                    *slot = q;
                }
            }
        }
    }
}

/// The spline request of the cut knots.
fn request<'p, 'l>(plan: &'p Planner<'p, 'l>, k: &'p Knots) -> spline::Request<'p, 'l> {
    spline::Request {
        points: k.pts.get(..2 * plan.n * plan.dim).unwrap_or(&[]),
        dim: plan.dim,
        limits: plan.limits,
        shape: plan.shape,
        tolerance: plan.tolerance,
        n: plan.n,
    }
}

/// The search of the cuts (design §14, one curve inside the tube), using
/// `pieces` as scratch; `None` where no cut keeps the curve in the tube,
/// or where the best of the shares tried for every corner at once is not
/// faster than `stop` (stopping at every way point: the coordinate passes,
/// most of the work, are then not run).
pub(crate) fn search(plan: &Planner<'_, '_>, pieces: &mut [TubePiece], stop: f64) -> Option<Curve> {
    let mut k = knots(plan)?;
    let n = plan.n;
    // The curves already timed (design §14, planning time): a pass that
    // keeps a move tries the opposite move next, often the curve it just
    // left, bit for bit; planning is deterministic, so its duration is the
    // one found then, and it is not planned again.
    let mut seen = Seen {
        cuts: [([0.0; POINTS], [0.0; POINTS], None); TUBE_CURVE_SEEN],
        count: 0,
    };
    let mut time = |k: &mut Knots, c: &Curve, pieces: &mut [TubePiece]| {
        let same = |x: &[f64; POINTS], y: &[f64; POINTS]| {
            x.iter().zip(y).all(|(a, b)| a.to_bits() == b.to_bits())
        };
        let known = seen.cuts.iter().take(seen.count.min(TUBE_CURVE_SEEN));
        if let Some((.., d)) = known
            .into_iter()
            .find(|(f, g, _)| same(f, &c.shares) && same(g, &c.slides))
        {
            return *d;
        }
        k.cut(plan, &c.shares, &c.slides);
        let d = spline::plan_curve(&request(plan, k), pieces, false);
        if let Some(slot) = seen.cuts.get_mut(seen.count % TUBE_CURVE_SEEN) {
            *slot = (c.shares, c.slides, d);
        }
        seen.count += 1;
        d
    };
    let mut best: Option<Curve> = None;
    for s in TUBE_CURVE_SHARES {
        let mut c = Curve {
            duration: f64::INFINITY,
            shares: [0.0; POINTS],
            slides: [0.0; POINTS],
        };
        for v in c.shares.iter_mut().take(n - 1).skip(1) {
            *v = s;
        }
        if let Some(d) = time(&mut k, &c, pieces) {
            if best.as_ref().is_none_or(|b| d < b.duration) {
                best = Some(Curve { duration: d, ..c });
            }
        }
    }
    let mut best = best.filter(|b| b.duration < stop)?;
    // Coordinate passes: each corner's cut, then its slide along the
    // bisector, by each step either way, kept where faster.
    for step in TUBE_CURVE_STEPS {
        for _ in 0..TUBE_CURVE_PASSES {
            let before = best.duration;
            for i in 1..n - 1 {
                for (slide, dir) in [(false, 1.0), (false, -1.0), (true, 1.0), (true, -1.0)] {
                    let mut c = Curve { ..best };
                    let v = if slide {
                        &mut c.slides[i]
                    } else {
                        &mut c.shares[i]
                    };
                    let (lo, hi) = if slide {
                        (-TUBE_CURVE_SLIDE, TUBE_CURVE_SLIDE)
                    } else {
                        (0.0, 1.0)
                    };
                    let moved = (*v + dir * step).clamp(lo, hi);
                    if moved == *v {
                        continue;
                    }
                    *v = moved;
                    if let Some(d) = time(&mut k, &c, pieces) {
                        if d < best.duration {
                            best = Curve { duration: d, ..c };
                        }
                    }
                }
            }
            if !(best.duration < before) {
                break;
            }
        }
    }
    Some(best)
}

/// Writes the curve `c` into `pieces` (a spline path's layout: span `i`
/// in slot `2i`, way point `i` in slot `2i − 1`, reporting the curve's
/// distance to the polyline near it); its duration.
pub(crate) fn write(plan: &Planner<'_, '_>, c: &Curve, pieces: &mut [TubePiece]) -> Option<f64> {
    let mut k = knots(plan)?;
    k.cut(plan, &c.shares, &c.slides);
    spline::plan_curve(&request(plan, &k), pieces, true)
}
