//! Through the way points (design §12): exact way points, exact ends, rest
//! at both ends, limits by dense sampling, never slower than stopping, and
//! the duration against the time-optimal at exact pass-through.
//!
//! Norm limits go through `plan_through_norm` (each segment's per-axis
//! shares of them), their bounds checked at 20,000 samples.
//!
//! The optimum: a direct transcription (piecewise-constant jerk per axis,
//! exact integration, N intervals per section, IPOPT), converged in N; the
//! figures below are its N = 160 values (N = 80 differs by < 0.05 %), made
//! by `python scripts/through_optimum.py --case thesis --kind axis` (and
//! `--kind norm`, `--case random`; needs casadi).
//! `cargo test --release -p jerkplan --test through -- --nocapture` prints
//! every ratio.

use jerkplan::motion::MotionLimits;
use jerkplan::path::AxisLimits;
use jerkplan::through::{plan_through, plan_through_norm, Through, ThroughPiece};
use jerkplan::{Limits, Shape};

/// The thesis §5.2 path (mm) and its limits (mm/s, mm/s², mm/s³).
const THESIS: [f64; 10] = [
    10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
];
const THESIS_LIMITS: (f64, f64, f64) = (259.0, 890.0, 8900.0);
/// The optimum through p2..p4 exactly, free between them, per-axis limits.
const THESIS_OPTIMUM_AXIS: f64 = 1.7680;
/// The same under Euclidean-norm limits.
const THESIS_OPTIMUM_NORM: f64 = 1.8436;
/// The regression bounds on the §5.2 ratios (measured 1.0039 and 1.0891:
/// see the README).
const THESIS_RATIO_BOUND_AXIS: f64 = 1.005;
const THESIS_RATIO_BOUND_NORM: f64 = 1.09;

/// Seeded random paths of 5 way points in [-1, 1]^d, d = 2..7, per-axis
/// limits vmax 1, amax 2, jmax 10 on every axis, with the optimum through
/// them exactly (N = 160).
const RANDOM: [(&[f64], f64); 6] = [
    (
        &[
            -0.64213, 0.279826, -0.065463, -0.258999, -0.290165, 0.581036, 0.810288, -0.645294,
            0.30557, -0.403394,
        ],
        5.0928,
    ),
    (
        &[
            0.933924, 0.8397, 0.271742, 0.505464, 0.030307, 0.651791, -0.103239, -0.322375,
            -0.444202, -0.547334, 0.051634, -0.138176, 0.326361, -0.974319, -0.104596,
        ],
        4.7896,
    ),
    (
        &[
            -0.269638, -0.609205, 0.189732, -0.129374, -0.400017, -0.581168, 0.749248, 0.594925,
            0.213419, -0.309799, 0.89364, 0.126755, -0.134475, 0.800899, -0.361316, 0.39199,
            -0.372359, -0.476894, 0.401682, -0.544216,
        ],
        5.2956,
    ),
    (
        &[
            -0.013779, 0.160057, -0.622187, 0.462481, 0.096966, 0.243007, -0.255711, -0.159613,
            -0.010341, -0.060058, 0.351278, 0.154355, -0.167459, -0.996395, 0.588062, 0.038768,
            -0.346911, -9e-05, -0.813108, 0.809408, 0.979472, -0.88253, -0.283538, 0.460129,
            -0.371524,
        ],
        4.3688,
    ),
    (
        &[
            0.1341, -0.166858, 0.548424, 0.916929, 0.776791, 0.241871, -0.679451, 0.894124,
            -0.952735, -0.404581, -0.436773, 0.343652, -0.025274, -0.814223, -0.974284, 0.208631,
            -0.017033, 0.202764, 0.128048, 0.780918, 0.836794, -0.623486, 0.884242, 0.575453,
            0.278053, 0.319215, 0.09212, 0.834527, -0.533474, 0.198632,
        ],
        7.5909,
    ),
    (
        &[
            0.628486, -0.730477, 0.231017, -0.194333, 0.532073, -0.864571, 0.213629, 0.714157,
            0.256696, -0.357325, 0.311592, -0.323694, 0.337186, -0.743311, -0.440017, -0.934563,
            -0.832181, 0.109539, -0.536604, 0.032165, 0.319139, 0.762372, -0.289878, -0.362642,
            -0.372667, -0.764301, 0.326367, 0.639309, -0.05399, 0.116595, 0.91696, 0.39783,
            0.49007, 0.778997, -0.568419,
        ],
        6.1655,
    ),
];
const RANDOM_LIMITS: (f64, f64, f64) = (1.0, 2.0, 10.0);
/// The regression bound on the random paths' ratios (measured 1.021 to
/// 1.046: README).
const RANDOM_RATIO_BOUND: f64 = 1.05;

/// Relative slack on a limit in the sampled checks (the core's
/// `LIMIT_RELATIVE`).
const LIMIT: f64 = jerkplan::tolerance::LIMIT_RELATIVE;

/// Checks a through path: exact ends at rest, every way point exactly at
/// its time (and as the end of the segment into it, in the same velocity
/// and acceleration as the segment out of it starts), per-axis limits at
/// dense samples, not slower than stopping.
fn check(path: &Through<'_>, points: &[f64], vmax: &[f64], amax: &[f64], jmax: &[f64]) {
    let d = path.dim();
    let n = points.len() / d;
    let (mut p, mut v, mut a, mut j) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
    for i in 0..n {
        let t = path.waypoint_time(i).unwrap();
        path.at(t, &mut p, &mut v, &mut a, &mut j);
        assert_eq!(p, &points[i * d..(i + 1) * d], "way point {i} at t = {t}");
        let (v_out, a_out) = (v.clone(), a.clone());
        // The segment into way point i ends there exactly too, in the
        // same velocity and (to round-off) acceleration.
        if i > 0 {
            let piece = &path.pieces()[i - 1];
            piece.at(piece.duration(), &mut p, &mut v, &mut a, &mut j);
            assert_eq!(p, &points[i * d..(i + 1) * d], "end of segment {}", i - 1);
            let mut w = vec![0.0; d];
            path.waypoint_velocity(i, &mut w);
            assert_eq!(v, w);
            if i < n - 1 {
                for k in 0..d {
                    assert!((v[k] - v_out[k]).abs() <= 1e-9 * vmax[k], "v at {i}");
                    assert!((a[k] - a_out[k]).abs() <= 1e-9 * amax[k], "a at {i}");
                }
            }
        }
    }
    path.at(0.0, &mut p, &mut v, &mut a, &mut j);
    assert!(v.iter().chain(&a).all(|x| *x == 0.0), "start at rest");
    path.at(path.duration(), &mut p, &mut v, &mut a, &mut j);
    assert!(v.iter().all(|x| *x == 0.0), "end at rest: v = {v:?}");
    assert!(
        a.iter().all(|x| x.abs() <= 1e-9 * amax[0]),
        "end at rest: a = {a:?}"
    );
    assert_eq!(p, &points[(n - 1) * d..]);
    let mut count = 0;
    for s in path.samples(path.duration() / 20_000.0).unwrap() {
        s.state(&mut p, &mut v, &mut a, &mut j);
        for k in 0..d {
            assert!(
                v[k].abs() <= vmax[k] * (1.0 + LIMIT),
                "v[{k}] = {} at {}",
                v[k],
                s.t
            );
            assert!(
                a[k].abs() <= amax[k] * (1.0 + LIMIT),
                "a[{k}] = {} at {}",
                a[k],
                s.t
            );
            assert!(
                j[k].abs() <= jmax[k] * (1.0 + LIMIT),
                "j[{k}] = {} at {}",
                j[k],
                s.t
            );
        }
        count += 1;
    }
    assert_eq!(
        count as u64,
        path.sample_count(path.duration() / 20_000.0).unwrap()
    );
    assert!(path.duration() <= path.stop_duration());
    let pieces: f64 = path.pieces().iter().map(ThroughPiece::duration).sum();
    assert!((pieces - path.duration()).abs() <= 1e-12 * path.duration());
}

fn plan<'a>(
    points: &'a [f64],
    d: usize,
    lim: (f64, f64, f64),
    shape: Shape,
    storage: &'a mut [ThroughPiece],
) -> Through<'a> {
    let (v, a, j) = (vec![lim.0; d], vec![lim.1; d], vec![lim.2; d]);
    let axes = AxisLimits::new(&v, &a, &j).unwrap();
    let path = plan_through(points, d, &MotionLimits::PerAxis(axes), shape, storage).unwrap();
    check(&path, points, &v, &a, &j);
    path
}

#[test]
fn thesis_path_per_axis_limits_against_the_optimum() {
    for shape in Shape::ALL {
        let mut storage = [ThroughPiece::default(); 4];
        let path = plan(&THESIS, 2, THESIS_LIMITS, shape, &mut storage);
        let ratio = path.duration() / THESIS_OPTIMUM_AXIS;
        println!(
            "thesis 5.2 per-axis {:13}: {:.4} s (stop {:.4} s), optimum {THESIS_OPTIMUM_AXIS} s, ratio {ratio:.4}",
            shape.name(),
            path.duration(),
            path.stop_duration()
        );
        if shape == Shape::ConstantJerk {
            // Some way point carries an acceleration: a segment into it is
            // planned backwards (design §12).
            assert!(path.pieces().iter().any(ThroughPiece::is_reversed));
            assert!(ratio <= THESIS_RATIO_BOUND_AXIS, "ratio {ratio}");
            // Not below the optimum (it is a feasible plan of the same problem).
            assert!(ratio >= 1.0 - 1e-3, "ratio {ratio}");
        }
    }
}

#[test]
fn thesis_path_norm_limits_against_the_optimum() {
    // Each segment shares the norm limits out between the axes (design
    // §12): the norms are checked at 20,000 samples, every axis within the
    // whole limit by `check`.
    let (v, a, j) = THESIS_LIMITS;
    let lim = Limits::new(v, a, j).unwrap();
    for shape in Shape::ALL {
        let mut storage = [ThroughPiece::default(); 4];
        let path = plan_through_norm(&THESIS, 2, &lim, shape, &mut storage).unwrap();
        check(&path, &THESIS, &[v; 2], &[a; 2], &[j; 2]);
        let (mut p, mut vel, mut acc, mut jerk) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let norm = |x: &[f64; 2]| (x[0] * x[0] + x[1] * x[1]).sqrt();
        for smp in path.samples(path.duration() / 20_000.0).unwrap() {
            smp.state(&mut p, &mut vel, &mut acc, &mut jerk);
            assert!(norm(&vel) <= v * (1.0 + LIMIT), "|v| = {}", norm(&vel));
            assert!(norm(&acc) <= a * (1.0 + LIMIT), "|a| = {}", norm(&acc));
            assert!(norm(&jerk) <= j * (1.0 + LIMIT), "|j| = {}", norm(&jerk));
        }
        let ratio = path.duration() / THESIS_OPTIMUM_NORM;
        println!(
            "thesis 5.2 norm {:13}: {:.4} s (stop {:.4} s), optimum {THESIS_OPTIMUM_NORM} s, ratio {ratio:.4}",
            shape.name(),
            path.duration(),
            path.stop_duration()
        );
        if shape == Shape::ConstantJerk {
            assert!(ratio <= THESIS_RATIO_BOUND_NORM, "ratio {ratio}");
            assert!(ratio >= 1.0 - 1e-3, "ratio {ratio}");
        }
    }
}

#[test]
fn random_paths_against_the_optimum() {
    for (points, optimum) in RANDOM {
        let d = points.len() / 5;
        for shape in Shape::ALL {
            let mut storage = [ThroughPiece::default(); 4];
            let path = plan(points, d, RANDOM_LIMITS, shape, &mut storage);
            let ratio = path.duration() / optimum;
            println!(
                "random {d}-D {:13}: {:.4} s (stop {:.4} s), optimum {optimum:.4} s, ratio {ratio:.4}",
                shape.name(),
                path.duration(),
                path.stop_duration()
            );
            if shape == Shape::ConstantJerk && optimum.is_finite() {
                assert!(ratio <= RANDOM_RATIO_BOUND, "{d}-D ratio {ratio}");
                assert!(ratio >= 1.0 - 1e-3, "{d}-D ratio {ratio}");
            }
        }
    }
}

/// The norm bounds of `lim` on `path` at 20,000 samples.
fn check_norms(path: &Through<'_>, lim: (f64, f64, f64)) {
    let d = path.dim();
    let (mut p, mut v, mut a, mut j) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
    let norm = |x: &[f64]| x.iter().map(|y| y * y).sum::<f64>().sqrt();
    for smp in path.samples(path.duration() / 20_000.0).unwrap() {
        smp.state(&mut p, &mut v, &mut a, &mut j);
        assert!(
            norm(&v) <= lim.0 * (1.0 + LIMIT),
            "|v| = {} at {}",
            norm(&v),
            smp.t
        );
        assert!(
            norm(&a) <= lim.1 * (1.0 + LIMIT),
            "|a| = {} at {}",
            norm(&a),
            smp.t
        );
        assert!(
            norm(&j) <= lim.2 * (1.0 + LIMIT),
            "|j| = {} at {}",
            norm(&j),
            smp.t
        );
    }
}

#[test]
fn random_paths_under_norm_limits() {
    // No optimum here (the ratios are the per-axis ones above): exact way
    // points, the norms held, faster than stopping.
    let (v, a, j) = RANDOM_LIMITS;
    let lim = Limits::new(v, a, j).unwrap();
    for (points, _) in RANDOM {
        let d = points.len() / 5;
        let mut storage = [ThroughPiece::default(); 4];
        let path = plan_through_norm(points, d, &lim, Shape::ConstantJerk, &mut storage).unwrap();
        check(&path, points, &vec![v; d], &vec![a; d], &vec![j; d]);
        check_norms(&path, RANDOM_LIMITS);
        println!(
            "random {d}-D norm constant-jerk: {:.4} s (stop {:.4} s)",
            path.duration(),
            path.stop_duration()
        );
        assert!(path.duration() < path.stop_duration());
    }
}

#[test]
fn straight_and_degenerate_inputs() {
    let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    // Two way points: one rest-to-rest motion.
    let mut storage = [ThroughPiece::default(); 3];
    let path = plan_through(&[0.0, 1.0], 1, &lim, Shape::Sine, &mut storage).unwrap();
    assert_eq!(path.duration(), path.stop_duration());
    // Collinear points: passing is much faster than stopping.
    let pts = [0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0];
    let path = plan_through(&pts, 2, &lim, Shape::ConstantJerk, &mut storage).unwrap();
    assert!(path.duration() < 0.8 * path.stop_duration());
    check(&path, &pts, &[1.0; 2], &[2.0; 2], &[10.0; 2]);
    // A repeated way point is passed at rest.
    let pts = [0.0, 1.0, 1.0, 2.0];
    let path = plan_through(&pts, 1, &lim, Shape::ConstantJerk, &mut storage).unwrap();
    check(&path, &pts, &[1.0], &[2.0], &[10.0]);
    // Typed errors.
    assert!(plan_through(&[0.0], 1, &lim, Shape::Sine, &mut storage).is_err());
    assert!(plan_through(&[0.0, 1.0, 2.0], 2, &lim, Shape::Sine, &mut storage).is_err());
    assert!(plan_through(&[0.0, f64::NAN], 1, &lim, Shape::Sine, &mut storage).is_err());
    assert!(plan_through(&[0.0; 5], 1, &lim, Shape::Sine, &mut storage).is_err());
    assert!(plan_through(&[0.0; 4], 0, &lim, Shape::Sine, &mut storage).is_err());
}

#[test]
fn garbage_never_panics_nor_yields_non_finite() {
    // Special values and ordinary ones, in way points and limits.
    const VALUES: [f64; 14] = [
        f64::NAN,
        f64::INFINITY,
        0.0,
        -0.0,
        5e-324,
        1e-300,
        1e300,
        -1e300,
        f64::MAX,
        1.0,
        -1.0,
        1e-3,
        1e3,
        0.5,
    ];
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let (mut planned, mut refused) = (0, 0);
    for case in 0..600 {
        let d = 1 + (next() % 4) as usize;
        let n = 2 + (next() % 4) as usize;
        let mut pick = |ordinary: bool| {
            let r = next();
            if ordinary || r % 4 != 0 {
                (r >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
            } else {
                VALUES[(r >> 3) as usize % VALUES.len()]
            }
        };
        let clean = case % 2 == 0;
        let points: Vec<f64> = (0..n * d).map(|_| pick(clean)).collect();
        let lim: Vec<f64> = (0..3 * d).map(|_| pick(clean).abs() + 0.1).collect();
        let Ok(axes) = AxisLimits::new(&lim[..d], &lim[d..2 * d], &lim[2 * d..]) else {
            refused += 1;
            continue;
        };
        let mut storage = vec![ThroughPiece::default(); n - 1];
        let shape = Shape::ALL[case % 3];
        // Every fourth case under norm limits (the first axis's).
        let planned_path = if case % 4 == 1 {
            match Limits::new(lim[0], lim[d], lim[2 * d]) {
                Ok(l) => plan_through_norm(&points, d, &l, shape, &mut storage),
                Err(e) => Err(e),
            }
        } else {
            plan_through(
                &points,
                d,
                &MotionLimits::PerAxis(axes),
                shape,
                &mut storage,
            )
        };
        match planned_path {
            Ok(path) => {
                planned += 1;
                assert!(path.duration().is_finite() && path.duration() <= path.stop_duration());
                let (mut p, mut v, mut a, mut j) =
                    (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
                for k in 0..=16 {
                    path.at(
                        path.duration() * k as f64 / 16.0,
                        &mut p,
                        &mut v,
                        &mut a,
                        &mut j,
                    );
                    assert!(p
                        .iter()
                        .chain(&v)
                        .chain(&a)
                        .chain(&j)
                        .all(|x| x.is_finite()));
                }
            }
            Err(_) => refused += 1,
        }
    }
    println!("garbage: {planned} planned, {refused} refused");
    assert!(planned > 250, "{planned} planned");
}
