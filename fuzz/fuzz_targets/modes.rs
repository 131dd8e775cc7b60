//! Through mode and tube mode (design §12–§14) on small inputs, in 1 to 3
//! axes: 0 to 3 way points (one corner) in `plan_through` and `plan_tube`,
//! 0 to 4 in `plan_through_bounded`, whose bounded search is cheap, and in
//! `plan_through_norm` 0 to 3 in one or two axes but 0 to 2 in three
//! ([`most_points`]), limits in norm or per axis, any shape. The planners'
//! searches grow with the way points: each corner is work, and a run costs
//! what its mode's corners cost (natively, sine, random limits, 20 runs
//! each on the loaded machine: `plan_through` 3-D 88 ms mean with 3 points,
//! 270 ms with 4; `plan_through_norm` 1-D 14 ms, 2-D 297 ms, 3-D 186 ms
//! with 3, 551–675 ms with 4, 0.01 ms with 2; `plan_tube` 3-D 556 ms with
//! 3, 1,560 ms with 4; `plan_through_bounded` 2 ms with 4). Every mode
//! still meets a corner: `plan_through_norm`'s search at a way point in
//! one axis (the generic starts) and in two (its frames, design §12), its
//! per-axis shares of the norms in three. `through::plan_through` (per
//! axis, or the same limits for every axis), `through::plan_through_norm`,
//! `stream::through::plan_through_bounded` and `tube::plan_tube` (with a
//! tolerance). No panic, finite refusals, and on every plan that succeeds:
//! finite, within the limits (per axis or in norm) at fixed-period samples,
//! never slower than stopping at every way point, exactly on the first way
//! point at 0 and on the last at rest at `T`; a through path exactly on
//! every way point at its time; a tube path within its tolerance of the
//! polyline at every sample.
#![no_main]

use arbitrary::Arbitrary;
use jerkplan::motion::MotionLimits;
use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::stream::through::plan_through_bounded;
use jerkplan::through::{plan_through, plan_through_norm, Through, ThroughPiece};
use jerkplan::tolerance::{DISTANCE_RELATIVE, TIME_RESOLUTION_ULPS};
use jerkplan::tube::{plan_tube, Tube, TubePiece};
use jerkplan::Limits;
use jerkplan_fuzz::{check_error, shape, Bounds, Num, LIMIT_FACTOR};
use libfuzzer_sys::fuzz_target;

const MAX_POINTS: usize = 4;
/// Way points mode `mode` (`Input::mode`) gets at most in `dim` axes: one
/// corner in `plan_through`, `plan_tube` (its corner search, design §14,
/// is the largest per corner) and `plan_through_norm` in one or two axes
/// (design §12 bounds its search at `2·s + S·(5·s + …)` motions, `S` = 6
/// starts in 2-D), none in three (there its search is the one of one axis,
/// `S` = 2 starts, over three axes' shares, and a 3-D corner cost 1.5–2.3
/// s a run under the fuzzer: `fuzz/regressions/modes` holds two), two
/// corners in `plan_through_bounded`.
fn most_points(mode: u8, dim: usize) -> usize {
    match (mode, dim) {
        (2, _) => MAX_POINTS,
        (1, 3) => 2,
        _ => 3,
    }
}
const MAX_DIM: usize = 3;

#[derive(Arbitrary, Debug)]
struct Input {
    dim: u8,
    /// Up to `MAX_POINTS` way points; the first `dim` coordinates of each.
    points: Vec<[Num; MAX_DIM]>,
    /// Norm limits (or the same limits for every axis), or (with
    /// `per_axis`) one set per axis.
    limits: [Num; 3],
    per_axis: Option<[[Num; 3]; MAX_DIM]>,
    /// 0: `plan_through`, 1: `plan_through_norm`, 2: `plan_through_bounded`,
    /// 3: `plan_tube`.
    mode: u8,
    tolerance: Num,
    shape: u8,
    /// Samples for the checks: 2 to 257.
    samples: u8,
}

/// A plan as the checks see it.
trait Planned {
    fn duration(&self) -> f64;
    fn stop_duration(&self) -> f64;
    fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]);
}

impl Planned for Through<'_> {
    fn duration(&self) -> f64 {
        Through::duration(self)
    }
    fn stop_duration(&self) -> f64 {
        Through::stop_duration(self)
    }
    fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        Through::at(self, t, p, v, a, j);
    }
}

impl Planned for Tube<'_> {
    fn duration(&self) -> f64 {
        Tube::duration(self)
    }
    fn stop_duration(&self) -> f64 {
        Tube::stop_duration(self)
    }
    fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        Tube::at(self, t, p, v, a, j);
    }
}

/// Euclidean norm of a difference.
fn dist(x: &[f64], y: &[f64]) -> f64 {
    x.iter()
        .zip(y)
        .map(|(a, b)| (a - b) * (a - b))
        .sum::<f64>()
        .sqrt()
}

/// The distance from `x` to the polyline through `pts`.
fn to_polyline(x: &[f64], pts: &[f64], dim: usize) -> f64 {
    let n = pts.len() / dim;
    let mut best = f64::INFINITY;
    for i in 0..n.saturating_sub(1) {
        let (a, b) = (
            &pts[i * dim..(i + 1) * dim],
            &pts[(i + 1) * dim..(i + 2) * dim],
        );
        let ab: Vec<f64> = a.iter().zip(b).map(|(a, b)| b - a).collect();
        let ax: Vec<f64> = a.iter().zip(x).map(|(a, x)| x - a).collect();
        let len2: f64 = ab.iter().map(|c| c * c).sum();
        let s = if len2 > 0.0 {
            (ab.iter().zip(&ax).map(|(u, w)| u * w).sum::<f64>() / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q: Vec<f64> = a.iter().zip(&ab).map(|(a, u)| a + s * u).collect();
        best = best.min(dist(x, &q));
    }
    best
}

/// The promises every successful plan keeps; `tube` is the tolerance of a
/// tube path.
fn check(
    plan: &dyn Planned,
    pts: &[f64],
    dim: usize,
    bounds: &Bounds,
    tube: Option<f64>,
    samples: usize,
) {
    let n = pts.len() / dim;
    let what = || format!("points {pts:?} dim {dim} bounds {bounds:?} tube {tube:?}");
    let t_end = plan.duration();
    assert!(
        t_end.is_finite() && t_end >= 0.0,
        "duration {t_end}: {}",
        what()
    );
    assert!(
        t_end <= plan.stop_duration(),
        "slower than stopping: {t_end} > {}: {}",
        plan.stop_duration(),
        what()
    );
    // Round-off of a distance at the scale of the coordinates.
    let scale = pts.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (mut p, mut v, mut a, mut j) = (
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
    );
    for k in 0..=samples {
        let t = t_end * k as f64 / samples as f64;
        plan.at(t, &mut p, &mut v, &mut a, &mut j);
        let finite = p
            .iter()
            .chain(&v)
            .chain(&a)
            .chain(&j)
            .all(|x| x.is_finite());
        assert!(
            finite,
            "non-finite at t = {t}: {p:?} {v:?} {a:?} {j:?}: {}",
            what()
        );
        assert!(
            bounds.holds(&v, &a, &j),
            "beyond the limits at t = {t}: v {v:?} a {a:?} j {j:?}: {}",
            what()
        );
        if let Some(tol) = tube {
            let d = to_polyline(&p, pts, dim);
            assert!(
                d <= tol * LIMIT_FACTOR + DISTANCE_RELATIVE * scale,
                "left the tube at t = {t}: {d} > {tol}: {}",
                what()
            );
        }
    }
    plan.at(0.0, &mut p, &mut v, &mut a, &mut j);
    assert!(p[..] == pts[..dim], "starts at {p:?}: {}", what());
    plan.at(t_end, &mut p, &mut v, &mut a, &mut j);
    assert!(
        p[..] == pts[(n - 1) * dim..] && v.iter().chain(&a).all(|x| *x == 0.0),
        "at T: p {p:?} v {v:?} a {a:?}: {}",
        what()
    );
}

/// A through path hits every way point exactly at its time (design §12),
/// but where f64 cannot tell that time from a neighbour's (design §1,
/// "Time resolution"): there `at` gives the later piece, and the way point
/// is within `TIME_RESOLUTION_ULPS` of the path's largest coordinate
/// magnitude on every axis.
fn check_waypoints(path: &Through<'_>, pts: &[f64], dim: usize) {
    let mut p = vec![0.0; dim];
    let (mut v, mut a, mut j) = (vec![0.0; dim], vec![0.0; dim], vec![0.0; dim]);
    let n = pts.len() / dim;
    let scale = pts.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let time = |i: usize| path.waypoint_time(i).expect("a time per way point");
    for i in 0..n {
        let t = time(i);
        path.at(t, &mut p, &mut v, &mut a, &mut j);
        let shared = (i > 0 && time(i - 1) == t) || (i + 1 < n && time(i + 1) == t);
        let want = &pts[i * dim..(i + 1) * dim];
        let hit = if shared {
            p.iter()
                .zip(want)
                .all(|(x, y)| (x - y).abs() <= TIME_RESOLUTION_ULPS * scale)
        } else {
            p[..] == want[..]
        };
        assert!(
            hit,
            "way point {i} at t = {t} (shared with a neighbour: {shared}): {p:?}, points {pts:?}"
        );
    }
}

fuzz_target!(|input: Input| {
    let dim = 1 + usize::from(input.dim) % MAX_DIM;
    let mode = input.mode % 4;
    let n = input.points.len().min(most_points(mode, dim));
    let pts: Vec<f64> = input.points[..n]
        .iter()
        .flat_map(|p| p[..dim].iter().map(|x| x.get()))
        .collect();
    let axes: Option<[Vec<f64>; 3]> = input.per_axis.map(|ax| {
        let col = |k: usize| ax[..dim].iter().map(|l| l[k].get()).collect();
        [col(0), col(1), col(2)]
    });
    let [vm, am, jm] = input.limits.map(Num::get);
    let shape = shape(input.shape);
    let samples = 2 + usize::from(input.samples);
    let per_axis = match &axes {
        Some([v, a, j]) => match AxisLimits::new(v, a, j) {
            Ok(l) => Some(l),
            Err(e) => return check_error(&e),
        },
        None => None,
    };
    // The norm limits (or the same for every axis): needed by
    // `plan_through_norm`, and by the others without per-axis limits.
    let same = match Limits::new(vm, am, jm) {
        Ok(l) => l,
        Err(e) if mode == 1 || per_axis.is_none() => return check_error(&e),
        Err(_) => Limits::new(1.0, 1.0, 1.0).expect("valid limits"),
    };
    let (motion, bounds) = match per_axis {
        Some(l) => (
            MotionLimits::PerAxis(l),
            Bounds::per_axis(l.max_velocity(), l.max_acceleration(), l.max_jerk()),
        ),
        None => {
            let (v, a, j) = (
                vec![same.max_velocity(); dim],
                vec![same.max_acceleration(); dim],
                vec![same.max_jerk(); dim],
            );
            (MotionLimits::Same(same), Bounds::per_axis(&v, &a, &j))
        }
    };
    let mut through = [ThroughPiece::default(); MAX_POINTS];
    let segments = n.saturating_sub(1);
    match mode {
        0 => match plan_through(&pts, dim, &motion, shape, &mut through[..segments]) {
            Ok(path) => {
                check(&path, &pts, dim, &bounds, None, samples);
                check_waypoints(&path, &pts, dim);
            }
            Err(e) => check_error(&e),
        },
        1 => match plan_through_norm(&pts, dim, &same, shape, &mut through[..segments]) {
            Ok(path) => {
                check(&path, &pts, dim, &Bounds::norm(&same), None, samples);
                check_waypoints(&path, &pts, dim);
            }
            Err(e) => check_error(&e),
        },
        2 => match plan_through_bounded(&pts, dim, &motion, shape, &mut through[..segments]) {
            Ok(path) => {
                check(&path, &pts, dim, &bounds, None, samples);
                check_waypoints(&path, &pts, dim);
            }
            Err(e) => check_error(&e),
        },
        _ => {
            let limits = match per_axis {
                Some(l) => PathLimits::PerAxis(l),
                None => PathLimits::Norm(same),
            };
            let b = Bounds::of(&limits, dim);
            let tol = input.tolerance.get();
            let mut pieces = [TubePiece::default(); 2 * MAX_POINTS];
            let k = (2 * n).saturating_sub(3);
            match plan_tube(&pts, dim, &limits, shape, tol, &mut pieces[..k]) {
                Ok(path) => check(&path, &pts, dim, &b, Some(tol), samples),
                Err(e) => check_error(&e),
            }
        }
    }
});
