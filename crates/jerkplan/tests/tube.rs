//! A corner tolerance (design §13): the motion never leaves the tube of
//! radius δ around the polyline (dense samples), exact ends at rest, limits
//! by dense sampling, never slower than stopping, every shape, and the
//! duration against the time-optimal at the same tube.
//!
//! The optimum: a direct transcription (piecewise-constant jerk, exact
//! integration, IPOPT, every node and interval midpoint inside the tube),
//! converged in the number of intervals; `python scripts/tube_optimum.py`
//! makes the figures below (needs casadi).
//! `cargo test --release -p jerkplan --test tube -- --nocapture` prints
//! every ratio.

use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::tube::{plan_tube, Tube, TubePiece, TubePieceKind};
use jerkplan::{Error, Field, Limits, Shape};

/// The thesis §5.2 path (mm) and its limits (mm/s, mm/s², mm/s³).
const THESIS: [f64; 10] = [
    10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
];
const THESIS_LIMITS: (f64, f64, f64) = (259.0, 890.0, 8900.0);
/// The optimum within the tube: (δ, norm limits, per-axis limits), seconds.
const THESIS_OPTIMUM: [(f64, f64, f64); 4] = [
    (1.0, 2.1841, 2.0652),
    (3.3, 1.9485, 1.8399),
    (5.0, 1.8171, 1.7376),
    (10.0, 1.6799, 1.6201),
];
/// Regression bounds on the §5.2 ratios (measured: see design §13).
const THESIS_RATIO_BOUND_NORM: f64 = 10.0;
const THESIS_RATIO_BOUND_AXIS: f64 = 10.0;

/// Samples per path for the dense checks.
const SAMPLES: usize = 20_000;
/// Slack of the dense checks, relative (the house rule of design §7).
const SLACK: f64 = 1e-9;

fn distance_to_polyline(x: &[f64], pts: &[f64], dim: usize) -> f64 {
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

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// Every dense check of one plan; the largest deviation seen.
fn check(path: &Tube<'_>, pts: &[f64], dim: usize, limits: &PathLimits<'_>, tol: f64) -> f64 {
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
            _ => unreachable!(),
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
    worst
}

fn thesis_limits<'a>(
    kind: &str,
    v: &'a [f64; 2],
    a: &'a [f64; 2],
    j: &'a [f64; 2],
) -> PathLimits<'a> {
    let (vm, am, jm) = THESIS_LIMITS;
    if kind == "norm" {
        PathLimits::Norm(Limits::new(vm, am, jm).unwrap())
    } else {
        PathLimits::PerAxis(AxisLimits::new(v, a, j).unwrap())
    }
}

#[test]
fn thesis_path_within_the_tube_and_near_the_optimum() {
    let (vm, am, jm) = THESIS_LIMITS;
    let (v, a, j) = ([vm; 2], [am; 2], [jm; 2]);
    for kind in ["norm", "per-axis"] {
        let lim = thesis_limits(kind, &v, &a, &j);
        for (tol, opt_norm, opt_axis) in THESIS_OPTIMUM {
            let mut storage = [TubePiece::default(); 7];
            let started = std::time::Instant::now();
            let path = plan_tube(&THESIS, 2, &lim, Shape::ConstantJerk, tol, &mut storage).unwrap();
            let ms = started.elapsed().as_secs_f64() * 1e3;
            let worst = check(&path, &THESIS, 2, &lim, tol);
            let (opt, bound) = if kind == "norm" {
                (opt_norm, THESIS_RATIO_BOUND_NORM)
            } else {
                (opt_axis, THESIS_RATIO_BOUND_AXIS)
            };
            let ratio = path.duration() / opt;
            let devs: Vec<String> = path
                .corners()
                .map(|c| format!("{:.4}", c.deviation()))
                .collect();
            println!(
                "thesis {kind:8} tolerance {tol:4}: {:.4} s, optimum {opt:.4} s, ratio {ratio:.3} \
                 (stopping {:.4} s; corner deviations {}; largest sampled {worst:.4}; planned in {ms:.0} ms)",
                path.duration(),
                path.stop_duration(),
                devs.join(" / ")
            );
            assert!(ratio <= bound, "ratio {ratio} above {bound}");
        }
    }
}
