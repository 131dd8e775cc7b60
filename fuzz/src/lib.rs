//! What the fuzz targets share: how they draw numbers, and the design §7
//! checks they make on every plan that succeeds.
//!
//! Every check panics with the failing numbers, which libFuzzer reports as
//! a crash with the input that caused it (docs/fuzzing.md). A planner
//! error is never a failure in itself — refusing is allowed — but its
//! numbers must be finite (design §7: "never a NaN in the output").

use arbitrary::{Arbitrary, Result, Unstructured};
use jerkplan::orientation::AngularState;
use jerkplan::path::{Path, PathLimits};
use jerkplan::tolerance::{ANYSTATE_END_RELATIVE, LIMIT_RELATIVE};
use jerkplan::{Error, Limits, Segment, Shape, State};

/// The design §7 slack on every limit: a sample may exceed it by this factor.
pub const LIMIT_FACTOR: f64 = 1.0 + LIMIT_RELATIVE;

/// An absolute floor under the relative continuity slacks: four of the
/// smallest subnormals. Limits such as vmax = 5e-324 are valid, and at the
/// bottom of f64 a relative slack rounds to 0 while values still differ by
/// one subnormal step (found by the segment target: v = 5e-324 against a
/// control point's 0 under vmax = 5e-324).
const SUBNORMAL_FLOOR: f64 = 4.0 * 5e-324;

/// Values a planner must survive, drawn exactly (random bits almost never
/// hit them): NaN, infinities, signed zeros, subnormals, the extremes of
/// f64, and the round numbers plans are made of.
const SPECIAL: [f64; 24] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    5e-324,
    -5e-324,
    f64::MIN_POSITIVE,
    1e-300,
    -1e-300,
    1e-12,
    f64::EPSILON,
    1e-3,
    1.0,
    -1.0,
    2.0,
    10.0,
    1e3,
    1e12,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    0.1,
];

/// A number as a fuzz target draws it. One tag byte picks how: raw bits
/// (1 in 8), a special value (3 in 16), a small integer in −8..=8 (exact
/// repeats and collinear points, 3 in 16), or a plausible magnitude
/// `±(1 + m/2¹⁶)·10^e`, e in −6..=6 (the rest, so that plans succeed and
/// their promises are checked, not only their refusals).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl<'a> Arbitrary<'a> for Num {
    fn arbitrary(u: &mut Unstructured<'a>) -> Result<Self> {
        let tag: u8 = u.arbitrary()?;
        let x = match tag {
            0..=31 => f64::from_bits(u.arbitrary()?),
            32..=79 => SPECIAL[usize::from(tag - 32) % SPECIAL.len()],
            80..=127 => f64::from(tag % 17) - 8.0,
            _ => {
                let m: u16 = u.arbitrary()?;
                let e = i32::from(tag % 13) - 6;
                let x = (1.0 + f64::from(m) / 65536.0) * 10f64.powi(e);
                if tag & 0x40 == 0 {
                    x
                } else {
                    -x
                }
            }
        };
        Ok(Num(x))
    }

    fn size_hint(_depth: usize) -> (usize, Option<usize>) {
        (1, Some(9))
    }
}

impl Num {
    /// The number.
    pub fn get(self) -> f64 {
        self.0
    }
}

/// One of the three shapes, from any byte.
pub fn shape(b: u8) -> Shape {
    Shape::ALL[usize::from(b) % Shape::ALL.len()]
}

/// A refusal carries finite numbers only (design §7).
pub fn check_error(e: &Error) {
    let text = format!("{e}");
    assert!(!text.is_empty());
    if let Error::Infeasible {
        needed_distance,
        distance,
        reachable_end_speed,
    } = *e
    {
        assert!(
            needed_distance.is_finite() && distance.is_finite() && reachable_end_speed.is_finite(),
            "non-finite numbers in {e:?}"
        );
    }
}

fn finite(s: &State) -> bool {
    s.p.is_finite() && s.v.is_finite() && s.a.is_finite() && s.j.is_finite()
}

/// Euclidean norm, scaled by the largest component so that it neither
/// overflows nor underflows where the planner's own norms do not.
fn norm(x: &[f64]) -> f64 {
    let m = x.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * x.iter().map(|c| (c / m) * (c / m)).sum::<f64>().sqrt()
}

/// The bounds on |v|, |a|, |j| that a segment from `start` = (p, v, a) to
/// the end speed `end_v` keeps (before the [`LIMIT_FACTOR`] slack). The
/// limits, except where the start itself lies beyond them: the any-state
/// planner (design §8, docs/anystate.md) first brakes such a start back
/// inside, so |a| is bounded by the start's |a1| and |v| by the start's
/// |v1| or, when its acceleration carries it further whatever the jerk
/// does, by |v1 + a1·|a1|/(2 jmax)| (the constant-jerk brake's unavoidable
/// peak).
pub fn segment_bounds(lim: &Limits, start: [f64; 3], end_v: f64) -> [f64; 3] {
    let carried = start[1] + start[2] * start[2].abs() / (2.0 * lim.max_jerk());
    let vb = lim
        .max_velocity()
        .max(start[1].abs())
        .max(carried.abs())
        .max(end_v.abs());
    let ab = lim.max_acceleration().max(start[2].abs());
    [vb, ab, lim.max_jerk()]
}

/// The design §7 promises on a planned segment that starts at `start` =
/// (p, v, a) and was asked to end at `end` = (p, v), at rest acceleration:
/// finite everywhere; at most `MAX_PIECES` quintics (7 from the thesis's
/// states, up to 13 with a brake and a start-jerk release) joined at control points where
/// p, v, a are continuous; |v|, |a|, |j| within the limits (relative
/// [`LIMIT_RELATIVE`]) at every sample and at the analytic extrema of every
/// quintic; the end state exact at `T` and at the last sample.
///
/// A start beyond a limit (a planner that brakes into it first, design §8)
/// raises that bound to the start's own magnitude; a start whose speed and
/// acceleration carry it beyond vmax whatever the jerk does (|v1 + a1·|a1|/(2 jmax)|,
/// the constant-jerk brake's unavoidable peak) raises the velocity bound to that.
pub fn check_segment(seg: &Segment, lim: &Limits, start: [f64; 3], end: [f64; 2], samples: u16) {
    let what = || format!("start {start:?} end {end:?} {lim:?} {seg:?}");
    let t_end = seg.duration();
    assert!(t_end.is_finite() && t_end >= 0.0, "duration: {}", what());
    assert!(seg.peak_velocity().is_finite(), "peak: {}", what());
    let [vb, ab, jb] = segment_bounds(lim, start, end[1]).map(|b| b * LIMIT_FACTOR);
    let pieces = seg.pieces();
    let cps = seg.control_points();
    assert!(
        !pieces.is_empty()
            && pieces.len() <= jerkplan::segment::MAX_PIECES
            && cps.len() == pieces.len() + 1,
        "{} pieces, {} control points: {}",
        pieces.len(),
        cps.len(),
        what()
    );
    let scale_p = start[0]
        .abs()
        .max(end[0].abs())
        .max((end[0] - start[0]).abs());
    // The continuity slack: from finite numbers only (vb is infinite for
    // vmax = f64::MAX, and ∞·0 would be NaN for an empty segment).
    let vs = lim.max_velocity().max(start[1].abs()).max(end[1].abs());
    // A start braked from beyond the limits (design §8) travels further
    // than vmax·T: its brake reaches |v1 + a1·|a1|/(2 jmax)|, which may be
    // 1e23 for a1 = 1e12 under jmax = 3 (fuzz/regressions/segment/
    // crash-254b332f…: a 3.8e34 s plan travelling 1e35). The any-state
    // planner keeps its pieces joined to ANYSTATE_END_RELATIVE (1e-9) of
    // the motion's scale, the largest position it reaches plus its travel
    // (each piece's larger end speed times its duration), and refuses
    // what f64 cannot join so (design §7.2): the same scale here, from the
    // control points (finite, checked below).
    let excursion = cps.iter().fold(0.0f64, |m, c| m.max(c.p.abs()));
    let travel: f64 = pieces
        .iter()
        .zip(cps.iter().zip(cps.iter().skip(1)))
        .map(|(q, (a, b))| a.v.abs().max(b.v.abs()) * q.duration)
        .sum();
    let motion = (vs * t_end).max(excursion + travel);
    // And the speeds to ANYSTATE_END_RELATIVE of the largest speed the
    // plan reaches (the brake's, crash-a78ec346…: 2.6e29 for a1 = −100
    // under jmax = 1.9e-26).
    let v_scale = cps.iter().fold(vs, |m, c| m.max(c.v.abs()));
    let slack_p = 1e-12 * scale_p + ANYSTATE_END_RELATIVE * motion + SUBNORMAL_FLOOR;
    for (i, q) in pieces.iter().enumerate() {
        assert!(
            q.t0.is_finite()
                && q.duration.is_finite()
                && q.duration >= 0.0
                && q.coefficients.iter().all(|c| c.is_finite()),
            "piece {i}: {}",
            what()
        );
        let (v, a, j) = (
            q.max_abs_velocity(),
            q.max_abs_acceleration(),
            q.max_abs_jerk(),
        );
        assert!(
            v <= vb && a <= ab && j <= jb,
            "piece {i} extrema |v| {v}, |a| {a}, |j| {j}: {}",
            what()
        );
        // Continuity: piece i ends at control point i + 1 (design §7), to
        // the round-off of evaluating a quintic over its duration.
        let e = q.at_local(q.duration);
        let cp = cps[i + 1];
        assert!(
            (e.p - cp.p).abs() <= slack_p
                && (e.v - cp.v).abs() <= ANYSTATE_END_RELATIVE * v_scale + SUBNORMAL_FLOOR
                && (e.a - cp.a).abs()
                    <= 1e-9 * lim.max_acceleration().max(start[2].abs()) + SUBNORMAL_FLOOR,
            "piece {i} ends at {e:?}, control point {cp:?}: {}",
            what()
        );
    }
    for c in cps {
        assert!(
            c.t.is_finite() && c.p.is_finite() && c.v.is_finite() && c.a.is_finite(),
            "control point {c:?}: {}",
            what()
        );
    }
    // The end conditions exactly (design §7), and the start as given.
    let (first, last) = (cps[0], cps[cps.len() - 1]);
    assert!(
        (first.t, first.p, first.v, first.a) == (0.0, start[0], start[1], start[2]),
        "first control point {first:?}: {}",
        what()
    );
    assert!(
        (last.t, last.p, last.v, last.a) == (t_end, end[0], end[1], 0.0),
        "last control point {last:?}: {}",
        what()
    );
    let at_end = seg.at(t_end);
    assert!(
        (at_end.p, at_end.v, at_end.a) == (end[0], end[1], 0.0),
        "at(T) = {at_end:?}: {}",
        what()
    );
    // Fixed-period samples: every one within the limits, the last at T on
    // the end state.
    let n = f64::from(samples.max(1));
    let Ok(it) = seg.samples(t_end / n) else {
        // Only a zero or subnormal-underflowing period may be refused.
        assert!(t_end / n <= 0.0 || !(t_end / n).is_normal(), "{}", what());
        return;
    };
    let mut last = None;
    for s in it.take(usize::from(samples) + 2) {
        assert!(
            s.t.is_finite() && finite(&s.state),
            "sample {s:?}: {}",
            what()
        );
        let st = s.state;
        assert!(
            st.v.abs() <= vb && st.a.abs() <= ab && st.j.abs() <= jb,
            "sample {s:?} beyond the limits: {}",
            what()
        );
        last = Some(s);
    }
    if let Some(s) = last {
        if s.t == t_end {
            assert!(
                (s.state.p, s.state.v, s.state.a) == (end[0], end[1], 0.0),
                "last sample {s:?}: {}",
                what()
            );
        }
    }
}

/// Limits as a check sees them: on norms (one bound each) or per axis.
#[derive(Clone, Debug)]
pub struct Bounds {
    per_axis: bool,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
}

impl Bounds {
    /// The bounds of a path's limits over `dim` axes.
    pub fn of(limits: &PathLimits, dim: usize) -> Bounds {
        match limits {
            PathLimits::Norm(l) => Bounds::norm(l),
            PathLimits::PerAxis(ax) => Bounds {
                per_axis: true,
                v: ax.max_velocity()[..dim].to_vec(),
                a: ax.max_acceleration()[..dim].to_vec(),
                j: ax.max_jerk()[..dim].to_vec(),
            },
        }
    }

    /// Bounds on the Euclidean norms.
    pub fn norm(l: &Limits) -> Bounds {
        Bounds {
            per_axis: false,
            v: vec![l.max_velocity()],
            a: vec![l.max_acceleration()],
            j: vec![l.max_jerk()],
        }
    }

    /// Per-axis bounds from slices.
    pub fn per_axis(v: &[f64], a: &[f64], j: &[f64]) -> Bounds {
        Bounds {
            per_axis: true,
            v: v.to_vec(),
            a: a.to_vec(),
            j: j.to_vec(),
        }
    }

    fn within(&self, x: &[f64], b: &[f64]) -> bool {
        if self.per_axis {
            x.iter().zip(b).all(|(x, b)| x.abs() <= b * LIMIT_FACTOR)
        } else {
            norm(x) <= b[0] * LIMIT_FACTOR
        }
    }

    /// Whether v, a, j are within the limits (design §7, relative
    /// [`LIMIT_RELATIVE`]).
    pub fn holds(&self, v: &[f64], a: &[f64], j: &[f64]) -> bool {
        self.within(v, &self.v) && self.within(a, &self.a) && self.within(j, &self.j)
    }

    /// The largest change of x over `dt` whose derivative is bounded by
    /// `b` (the norm of the per-axis bounds, or the norm bound): for the
    /// continuity checks of a stream (design §7: p, v, a continuous).
    fn step(b: &[f64], dt: f64) -> f64 {
        norm(b) * dt * LIMIT_FACTOR
    }

    /// Continuity of p, v, a over one period `dt` between two set-points:
    /// each changes by at most its derivative's bound times `dt`, plus
    /// round-off of the evaluation at the scale of the positions.
    pub fn continuous(&self, prev: &[[f64; 3]], cur: &[[f64; 3]], dt: f64, scale: f64) -> bool {
        let d = |k: usize| {
            norm(
                &prev
                    .iter()
                    .zip(cur)
                    .map(|(x, y)| y[k] - x[k])
                    .collect::<Vec<_>>(),
            )
        };
        d(0) <= Self::step(&self.v, dt) + 1e-12 * scale + SUBNORMAL_FLOOR
            && d(1) <= Self::step(&self.a, dt) + 1e-9 * norm(&self.v) + SUBNORMAL_FLOOR
            && d(2) <= Self::step(&self.j, dt) + 1e-9 * norm(&self.a) + SUBNORMAL_FLOOR
    }
}

/// The design §7 promises on a planned path through `pts` (`dim` per way
/// point): finite everywhere; within the limits at `per_piece + 1` samples
/// of every piece (and the angular limits on its orientation, when
/// `angular` is given); starting at the first way point; at `T` exactly on
/// the last, at rest.
pub fn check_path(
    path: &Path,
    pts: &[f64],
    dim: usize,
    limits: &PathLimits,
    angular: Option<&Limits>,
    per_piece: usize,
) {
    let n = pts.len() / dim;
    let what = || format!("points {pts:?} dim {dim} limits {limits:?}");
    let t_end = path.duration();
    assert!(
        t_end.is_finite() && t_end >= 0.0 && path.motion_end().is_finite(),
        "duration {t_end}, motion end {}: {}",
        path.motion_end(),
        what()
    );
    assert!(
        path.motion_end() >= t_end,
        "motion end before T: {}",
        what()
    );
    let b = Bounds::of(limits, dim);
    let ang = angular.map(Bounds::norm);
    let (mut p, mut v, mut a, mut j) = (
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
    );
    let mut check_at = |t: f64| {
        path.at(t, &mut p, &mut v, &mut a, &mut j);
        assert!(
            p.iter()
                .chain(&v)
                .chain(&a)
                .chain(&j)
                .all(|x| x.is_finite()),
            "non-finite at t = {t}: p {p:?} v {v:?} a {a:?} j {j:?}: {}",
            what()
        );
        assert!(
            b.holds(&v, &a, &j),
            "beyond the limits at t = {t}: v {v:?} a {a:?} j {j:?}: {}",
            what()
        );
        if let (Some(ang), Some(s)) = (&ang, path.orientation_at(t)) {
            check_angular(&s, ang, t);
        }
    };
    let mut pieces = 0usize;
    for pc in path.pieces() {
        pieces += 1;
        assert!(
            pc.start.is_finite() && pc.end.is_finite() && pc.end >= pc.start && pc.waypoint < n,
            "piece {pc:?}: {}",
            what()
        );
        for s in 0..=per_piece {
            check_at(pc.start + (pc.end - pc.start) * s as f64 / per_piece.max(1) as f64);
        }
    }
    assert!(pieces >= 1, "no pieces: {}", what());
    if path.motion_end() > t_end {
        check_at(0.5 * (t_end + path.motion_end()));
    }
    // Exact ends (design §7).
    path.at(0.0, &mut p, &mut v, &mut a, &mut j);
    assert!(p[..] == pts[..dim], "starts at {p:?}: {}", what());
    path.at(t_end, &mut p, &mut v, &mut a, &mut j);
    assert!(
        p[..] == pts[(n - 1) * dim..] && v.iter().chain(&a).all(|x| *x == 0.0),
        "at T: p {p:?} v {v:?} a {a:?}: {}",
        what()
    );
    if let Some(s) = path.orientation_at(path.motion_end()) {
        assert!(
            norm(&s.w) == 0.0 || norm(&s.w) <= 1e-9 * ang.as_ref().map_or(1.0, |b| b.v[0]),
            "still rotating at the motion end: {s:?}: {}",
            what()
        );
    }
}

/// An orientation sample: a unit quaternion, angular velocity,
/// acceleration and jerk finite and within the angular limits (norms).
pub fn check_angular(s: &AngularState, ang: &Bounds, t: f64) {
    let finite =
        s.q.iter()
            .chain(&s.w)
            .chain(&s.dw)
            .chain(&s.ddw)
            .all(|x| x.is_finite());
    assert!(finite, "non-finite orientation at t = {t}: {s:?}");
    assert!(
        (norm(&s.q) - 1.0).abs() <= 1e-12,
        "orientation not unit at t = {t}: {s:?}"
    );
    assert!(
        ang.holds(&s.w, &s.dw, &s.ddw),
        "beyond the angular limits at t = {t}: {s:?} ({ang:?})"
    );
}
