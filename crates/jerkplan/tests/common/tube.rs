//! The dense checks of a tube plan (design §14), shared by `tests/tube.rs`,
//! `tests/dense.rs` and `tests/tube_stream.rs` (each includes this file with `#[path]`): the tube,
//! the limits (norms or per axis), exact ends at rest, the corners' bounds
//! and the reported deviations against the sampled ones.
#![allow(dead_code)]

use jerkplan::path::PathLimits;
use jerkplan::tube::{Tube, TubePieceKind};

/// `n` points on the circle of radius 1, the last the first again.
pub fn circle(n: usize) -> Vec<f64> {
    let m = (n - 1) as f64;
    (0..n)
        .flat_map(|k| {
            let th = 2.0 * std::f64::consts::PI * k as f64 / m;
            if k == n - 1 {
                [1.0, 0.0]
            } else {
                [th.cos(), th.sin()]
            }
        })
        .collect()
}

/// A closed unit square, `per` points a side (the last the first again):
/// three sharp 90° corners inside, at way points `per`, `2·per`, `3·per`.
pub fn square(per: usize) -> Vec<f64> {
    let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
    let mut pts = Vec::new();
    for side in 0..4 {
        let (a, b) = (corners[side], corners[side + 1]);
        for k in 0..per {
            let s = k as f64 / per as f64;
            pts.extend([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
        }
    }
    pts.extend([0.0, 0.0]);
    pts
}

/// Samples per path for the dense checks.
pub const SAMPLES: usize = 20_000;
/// Slack of the dense checks, relative (the house rule of design §7).
pub const SLACK: f64 = 1e-9;

/// Distance from `x` to the polyline through `pts` (`dim` per point).
pub fn distance_to_polyline(x: &[f64], pts: &[f64], dim: usize) -> f64 {
    let n = pts.len() / dim;
    let mut best = f64::INFINITY;
    for i in 0..n - 1 {
        let a = &pts[i * dim..(i + 1) * dim];
        let b = &pts[(i + 1) * dim..(i + 2) * dim];
        let ab: Vec<f64> = (0..dim).map(|k| b[k] - a[k]).collect();
        let ax: Vec<f64> = (0..dim).map(|k| x[k] - a[k]).collect();
        let den: f64 = ab.iter().map(|v| v * v).sum();
        let t = (ax.iter().zip(&ab).map(|(p, q)| p * q).sum::<f64>() / den).clamp(0.0, 1.0);
        let d: f64 = (0..dim)
            .map(|k| (ax[k] - t * ab[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        best = best.min(d);
    }
    best
}

/// Euclidean norm.
pub fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// Every dense check of one plan at [`SAMPLES`] samples: the tube, the
/// limits, the ends, the corners' bounds, and the reported deviations are
/// the real ones (the samples find nothing farther, up to `reported_absolute`
/// on top of the relative 1e-9: the corners' own samples are finer still).
/// Returns the largest sampled deviation. `DENSE_DEBUG=1` prints every
/// sample off the polyline.
pub fn check(
    path: &Tube<'_>,
    pts: &[f64],
    dim: usize,
    limits: &PathLimits<'_>,
    tol: f64,
    reported_absolute: f64,
) -> f64 {
    let t_end = path.duration();
    assert!(
        path.duration() <= path.stop_duration(),
        "slower than stopping"
    );
    let (mut p, mut v, mut a, mut j) = (
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
    );
    let mut worst = 0.0f64;
    for k in 0..=SAMPLES {
        let t = t_end * k as f64 / SAMPLES as f64;
        path.at(t, &mut p, &mut v, &mut a, &mut j);
        let d = distance_to_polyline(&p, pts, dim);
        worst = worst.max(d);
        if d > 1e-12 && std::env::var("DENSE_DEBUG").is_ok() {
            let i = path
                .pieces()
                .partition_point(|x| x.start() <= t)
                .saturating_sub(1);
            eprintln!(
                "t {t} d {d} piece {i} start {} dur {} T {}",
                path.pieces()[i].start(),
                path.pieces()[i].duration(),
                t_end
            );
        }
        assert!(
            d <= tol * (1.0 + SLACK),
            "left the tube at t = {t}: {d} > {tol}"
        );
        match limits {
            PathLimits::Norm(l) => {
                assert!(norm(&v) <= l.max_velocity() * (1.0 + SLACK), "v at {t}");
                assert!(norm(&a) <= l.max_acceleration() * (1.0 + SLACK), "a at {t}");
                assert!(norm(&j) <= l.max_jerk() * (1.0 + SLACK), "j at {t}");
            }
            PathLimits::PerAxis(l) => {
                for k in 0..dim {
                    assert!(
                        v[k].abs() <= l.max_velocity()[k] * (1.0 + SLACK),
                        "v{k} at {t}"
                    );
                    assert!(
                        a[k].abs() <= l.max_acceleration()[k] * (1.0 + SLACK),
                        "a{k} at {t}"
                    );
                    assert!(j[k].abs() <= l.max_jerk()[k] * (1.0 + SLACK), "j{k} at {t}");
                }
            }
        }
    }
    path.at(0.0, &mut p, &mut v, &mut a, &mut j);
    assert_eq!(p, pts[..dim]);
    assert!(v.iter().all(|x| *x == 0.0));
    path.at(t_end, &mut p, &mut v, &mut a, &mut j);
    assert_eq!(p, pts[pts.len() - dim..]);
    assert!(v.iter().chain(&a).all(|x| *x == 0.0));
    for c in path.corners() {
        assert_eq!(c.kind(), TubePieceKind::Corner);
        assert!(c.deviation() <= c.deviation_bound() && c.deviation_bound() <= tol);
    }
    let reported = path
        .pieces()
        .iter()
        .map(|p| p.deviation())
        .fold(0.0, f64::max);
    assert!(
        worst <= reported * (1.0 + 1e-9) + reported_absolute,
        "sampled {worst} > reported {reported}"
    );
    worst
}

/// The largest distance of `path` to the polyline, found by `samples + 1`
/// samples and a golden-section search of width two samples around every
/// local maximum of them within 1/2 of the largest (each bump's peak to
/// round-off, not only at the samples' resolution): a figure independent
/// of the planner's own measure, to hold its reported deviations against.
pub fn refined_deviation(path: &Tube<'_>, pts: &[f64], dim: usize, samples: usize) -> f64 {
    let t_end = path.duration();
    let (mut p, mut v, mut a, mut j) = (
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
    );
    let mut dist = |t: f64| {
        path.at(t, &mut p, &mut v, &mut a, &mut j);
        distance_to_polyline(&p, pts, dim)
    };
    let h = t_end / samples as f64;
    let d: Vec<f64> = (0..=samples).map(|k| dist(h * k as f64)).collect();
    let top = d.iter().copied().fold(0.0, f64::max);
    let mut best = top;
    let golden = (5f64.sqrt() - 1.0) / 2.0;
    for k in 0..=samples {
        let left = if k > 0 { d[k - 1] } else { f64::NEG_INFINITY };
        let right = if k < samples {
            d[k + 1]
        } else {
            f64::NEG_INFINITY
        };
        if !(d[k] > 0.0 && d[k] >= 0.5 * top && d[k] >= left && d[k] >= right) {
            continue;
        }
        let (mut lo, mut hi) = (
            h * k.saturating_sub(1) as f64,
            (h * (k + 1) as f64).min(t_end),
        );
        for _ in 0..80 {
            let (m1, m2) = (hi - golden * (hi - lo), lo + golden * (hi - lo));
            let (f1, f2) = (dist(m1), dist(m2));
            best = best.max(f1).max(f2);
            if f1 < f2 {
                lo = m1;
            } else {
                hi = m2;
            }
        }
    }
    best
}

/// The largest deviation the plan reports, over all its pieces (the lines'
/// overshoot past their segments' ends, the corners').
pub fn reported_deviation(path: &Tube<'_>) -> f64 {
    path.pieces()
        .iter()
        .map(|p| p.deviation())
        .fold(0.0, f64::max)
}
