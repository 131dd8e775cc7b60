//! A corner tolerance (design §14): the motion never leaves the tube of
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
use jerkplan::tolerance::LIMIT_RELATIVE;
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
/// Regression bounds on the §5.2 ratios (measured: see design §14).
const THESIS_RATIO_BOUND_NORM: f64 = 1.13;
const THESIS_RATIO_BOUND_AXIS: f64 = 1.10;

#[path = "common/tube.rs"]
mod tube_checks;
use tube_checks::{norm, refined_deviation, reported_deviation};

/// Every dense check of one plan (`tube_checks::check`); the largest
/// deviation seen, at most 1e-12 above the largest reported.
fn check(path: &Tube<'_>, pts: &[f64], dim: usize, limits: &PathLimits<'_>, tol: f64) -> f64 {
    tube_checks::check(path, pts, dim, limits, tol, 1e-12)
}

/// Each corner's kind and its lines' offsets (design §14): `box` (a motion
/// of §10), `curve`, `turn` (turning acceleration) or `stop`, then its
/// two reaches where they differ (step 9) and `(in, out)` where a line is
/// moved.
fn corner_kinds(path: &Tube<'_>) -> String {
    path.corners()
        .map(|c| {
            let kind = if c.reach() == 0.0 && c.speeds().0 > 0.0 {
                // A way point of a spline path, passed at speed (design
                // §14: on these 5-point paths the curve inside the tube).
                "pass"
            } else if c.reach() == 0.0 {
                "stop"
            } else if c.curved() {
                "curve"
            } else if c.turning() {
                "turn"
            } else {
                "box"
            };
            // Skewed reaches (design §14, step 9): `e_in/e_out`.
            let kind = if c.exit_reach() == c.reach() {
                kind.to_string()
            } else {
                format!("{kind} e {:.3}/{:.3}", c.reach(), c.exit_reach())
            };
            let (a, b) = c.offsets();
            if a == 0.0 && b == 0.0 {
                kind
            } else {
                format!("{kind} ({a:.3}, {b:.3})")
            }
        })
        .collect::<Vec<_>>()
        .join(" / ")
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
                 (stopping {:.4} s; corner deviations {}; largest sampled {worst:.4}; planned in {ms:.0} ms; \
                 corners {})",
                path.duration(),
                path.stop_duration(),
                devs.join(" / "),
                corner_kinds(&path)
            );
            assert!(ratio <= bound, "ratio {ratio} above {bound}");
            if tol == 1.0 {
                // Corners of turning acceleration, their lines carrying the
                // acceleration through (design §14, step 8), are what the
                // plan uses here; the dense checks above hold with them.
                assert!(path.corners().any(|c| c.turning()));
            }
            if kind == "norm" && tol == 10.0 {
                // Skewed reaches (design §14, step 9) are what the plan
                // uses here; the dense checks above hold with them.
                assert!(path.corners().any(|c| c.exit_reach() != c.reach()));
            }
            if kind == "norm" && tol == 5.0 {
                // The lines moved sideways are what the plan uses here
                // (design §14); the dense checks above hold with them.
                assert!(path.corners().any(|c| c.offsets() != (0.0, 0.0)));
            }
        }
    }
}

/// Seeded random paths of 5 way points in [-1, 1]^d (those of
/// `scripts/through_optimum.py`, d = 2 to 7), limits vmax 1, amax 2,
/// jmax 10 (per axis, or on the norms).
struct Random {
    pts: &'static [f64],
    dim: usize,
    tol: f64,
    /// The optimum (per axis, norm) whose every section ends within the
    /// tolerance of its way point (`--pass point`); NaN: not computed.
    point: (f64, f64),
    /// The optimum (per axis, norm) in the tube itself (`--pass tube`: a
    /// section ends anywhere in both its capsules, which at a sharp turn
    /// reach far past the tolerance from the way point, as jerkplan's
    /// corners may); NaN: not computed.
    tube: (f64, f64),
    /// Regression bounds (per axis, norm) on the ratio to `tube`
    /// (measured: see design §14).
    bound: (f64, f64),
}

/// `point`: N = 80 (2-D per axis N = 40); `tube`
/// (`python scripts/tube_optimum.py --case random --dims D --delta 0.2
/// --pass tube --N ...`): the last of the N ladders of design §14.
const RANDOM: [Random; 8] = [
    Random {
        pts: RANDOM_2D,
        dim: 2,
        tol: 0.2,
        point: (4.1128, 4.7964),
        tube: (1.6954, 1.8862),
        bound: (1.28, 1.34),
    },
    Random {
        pts: RANDOM_3D,
        dim: 3,
        tol: 0.05,
        point: (4.7966, 5.6516),
        tube: (f64::NAN, f64::NAN),
        bound: (f64::NAN, f64::NAN),
    },
    Random {
        pts: RANDOM_3D,
        dim: 3,
        tol: 0.2,
        point: (3.8939, 4.6967),
        tube: (2.8222, 3.4102),
        // The corners alone: 1.572, 1.528; with the shortcut across the
        // tube from segment 1 to segment 3, in order (design §14): 1.132,
        // 1.137.
        bound: (1.14, 1.14),
    },
    Random {
        pts: RANDOM_4D,
        dim: 4,
        tol: 0.2,
        point: (f64::NAN, f64::NAN),
        tube: (3.4382, 4.2621),
        // On the corners of the inset polyline (design §14): 1.197, 1.158;
        // the corners on the polyline alone 1.292, 1.264.
        bound: (1.21, 1.17),
    },
    Random {
        pts: RANDOM_5D,
        dim: 5,
        tol: 0.2,
        point: (f64::NAN, f64::NAN),
        tube: (3.6170, 4.7321),
        // On the corners of the inset polyline (design §14): 1.149, 1.140;
        // the corners on the polyline alone 1.215, 1.240.
        bound: (1.16, 1.15),
    },
    Random {
        pts: RANDOM_6D,
        dim: 6,
        tol: 0.05,
        point: (7.9275, f64::NAN),
        tube: (f64::NAN, f64::NAN),
        bound: (f64::NAN, f64::NAN),
    },
    Random {
        pts: RANDOM_6D,
        dim: 6,
        tol: 0.2,
        point: (6.8221, f64::NAN),
        tube: (5.8158, f64::NAN),
        bound: (1.14, f64::NAN),
    },
    Random {
        pts: RANDOM_7D,
        dim: 7,
        tol: 0.2,
        point: (f64::NAN, f64::NAN),
        tube: (f64::NAN, f64::NAN),
        bound: (f64::NAN, f64::NAN),
    },
];
const RANDOM_2D: &[f64] = &[
    -0.64213, 0.279826, -0.065463, -0.258999, -0.290165, 0.581036, 0.810288, -0.645294, 0.30557,
    -0.403394,
];
const RANDOM_3D: &[f64] = &[
    0.933924, 0.8397, 0.271742, 0.505464, 0.030307, 0.651791, -0.103239, -0.322375, -0.444202,
    -0.547334, 0.051634, -0.138176, 0.326361, -0.974319, -0.104596,
];
const RANDOM_4D: &[f64] = &[
    -0.269638, -0.609205, 0.189732, -0.129374, -0.400017, -0.581168, 0.749248, 0.594925, 0.213419,
    -0.309799, 0.89364, 0.126755, -0.134475, 0.800899, -0.361316, 0.39199, -0.372359, -0.476894,
    0.401682, -0.544216,
];
const RANDOM_5D: &[f64] = &[
    -0.013779, 0.160057, -0.622187, 0.462481, 0.096966, 0.243007, -0.255711, -0.159613, -0.010341,
    -0.060058, 0.351278, 0.154355, -0.167459, -0.996395, 0.588062, 0.038768, -0.346911, -0.00009,
    -0.813108, 0.809408, 0.979472, -0.88253, -0.283538, 0.460129, -0.371524,
];
const RANDOM_6D: &[f64] = &[
    0.1341, -0.166858, 0.548424, 0.916929, 0.776791, 0.241871, -0.679451, 0.894124, -0.952735,
    -0.404581, -0.436773, 0.343652, -0.025274, -0.814223, -0.974284, 0.208631, -0.017033, 0.202764,
    0.128048, 0.780918, 0.836794, -0.623486, 0.884242, 0.575453, 0.278053, 0.319215, 0.09212,
    0.834527, -0.533474, 0.198632,
];
const RANDOM_7D: &[f64] = &[
    0.628486, -0.730477, 0.231017, -0.194333, 0.532073, -0.864571, 0.213629, 0.714157, 0.256696,
    -0.357325, 0.311592, -0.323694, 0.337186, -0.743311, -0.440017, -0.934563, -0.832181, 0.109539,
    -0.536604, 0.032165, 0.319139, 0.762372, -0.289878, -0.362642, -0.372667, -0.764301, 0.326367,
    0.639309, -0.05399, 0.116595, 0.91696, 0.39783, 0.49007, 0.778997, -0.568419,
];
/// Regression bound on the random paths' ratios to the `point` optimum
/// (measured: see design §14).
const RANDOM_RATIO_BOUND: f64 = 1.15;

#[test]
fn random_paths_within_the_tube_and_near_the_optimum() {
    let (v, a, j) = ([1.0; 7], [2.0; 7], [10.0; 7]);
    for row in RANDOM {
        let Random { pts, dim, tol, .. } = row;
        let kinds = [
            ("per-axis", row.point.0, row.tube.0, row.bound.0),
            ("norm", row.point.1, row.tube.1, row.bound.1),
        ];
        for (kind, point, tube, bound) in kinds {
            let lim = if kind == "norm" {
                PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap())
            } else {
                PathLimits::PerAxis(AxisLimits::new(&v[..dim], &a[..dim], &j[..dim]).unwrap())
            };
            let mut storage = [TubePiece::default(); 7];
            let started = std::time::Instant::now();
            let path = plan_tube(pts, dim, &lim, Shape::ConstantJerk, tol, &mut storage).unwrap();
            let ms = started.elapsed().as_secs_f64() * 1e3;
            check(&path, pts, dim, &lim, tol);
            let devs: Vec<String> = path
                .corners()
                .map(|c| format!("{:.4}", c.deviation()))
                .collect();
            let (ratio, tube_ratio) = (path.duration() / point, path.duration() / tube);
            println!(
                "random {dim}-D {kind:8} tolerance {tol}: {:.4} s, optimum {point:.4} s (ratio \
                 {ratio:.3}), in the tube {tube:.4} s (ratio {tube_ratio:.3}) (stopping {:.4} s; \
                 corner deviations {}; planned in {ms:.0} ms; corners {})",
                path.duration(),
                path.stop_duration(),
                devs.join(" / "),
                corner_kinds(&path)
            );
            if dim == 2 {
                // The near-reversals of the 2-D path are cut by one curve
                // inside the tube (design §14), never stopping; with the
                // corners alone it stopped at the first way point (per
                // axis 3.1517 s, norm 4.5585 s).
                assert!(path
                    .pieces()
                    .iter()
                    .any(|p| p.kind() == TubePieceKind::Spline));
                assert!(path.corners().all(|c| c.speeds().0 > 0.0));
            }
            // Every plan passes through the segments' capsules in the
            // polyline's order (design §14), the shortcut's too.
            in_order(&path, pts, dim, tol);
            if dim == 3 && tol == 0.2 {
                // Segments 1 and 3 pass 0.252 apart, within 2δ, and a point
                // is within 0.144 of segments 1, 2 and 3: the plan takes
                // the shortcut across the tube between them through it
                // (design §14), passing way point 3 (the excursion to it)
                // on the way, at speed, with no corner there.
                let third = path.corners().nth(2).unwrap();
                assert!(third.reach() == 0.0 && third.speeds().0 > 0.0);
                assert_eq!(third.duration(), 0.0);
            }
            if dim == 3 && kind == "norm" && tol == 0.2 {
                // A curved corner is what the plan uses here, at way point
                // 1 of the shortcut's polyline (design §14); the dense
                // checks above hold with it. (The 6-D norm path at 0.2,
                // which kept one before, is now faster with the box
                // corners of the inset polyline.)
                assert!(path.corners().any(|c| c.curved()));
            }
            if point.is_finite() && dim != 2 {
                // (In 2-D all three turns are near reversals, and jerkplan's
                // corners pass far from the way points, inside the tube:
                // below the `point` optimum, which says nothing there.)
                assert!(ratio <= RANDOM_RATIO_BOUND, "ratio {ratio}");
            }
            if tube.is_finite() {
                assert!(
                    tube_ratio <= bound,
                    "ratio {tube_ratio} to the tube's optimum"
                );
            }
        }
    }
}

/// That the motion passes through the capsules of the segments (the
/// points within `tol` of each) in the polyline's order (design §14), at
/// [`tube_checks::SAMPLES`] samples: the segments it may be "on" after
/// each sample, from segment 0 on. At a sample it stays on its segment if
/// it is in that capsule, and moves on to each next one whose capsule it is
/// in (several at once where they overlap); a sample outside its segment's
/// capsule but inside the next one's moves on (it crossed between
/// samples); it must end on the last. A motion that jumps from one segment
/// to a later one without entering the capsules between fails.
fn in_order(path: &Tube<'_>, pts: &[f64], dim: usize, tol: f64) {
    let segments = pts.len() / dim - 1;
    let inside = |x: &[f64], s: usize| {
        let seg = &pts[s * dim..(s + 2) * dim];
        tube_checks::distance_to_polyline(x, seg, dim) <= tol * (1.0 + tube_checks::SLACK)
    };
    let (mut p, mut v, mut a, mut j) = (
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
    );
    let mut on = vec![false; segments];
    on[0] = true;
    for k in 0..=tube_checks::SAMPLES {
        let t = path.duration() * k as f64 / tube_checks::SAMPLES as f64;
        path.at(t, &mut p, &mut v, &mut a, &mut j);
        let mut next = vec![false; segments];
        for s in (0..segments).filter(|&s| on[s]) {
            // Stays, or crossed into the next capsule between samples.
            let from = if inside(&p, s) {
                s
            } else if s + 1 < segments && inside(&p, s + 1) {
                s + 1
            } else {
                continue;
            };
            let mut c = from;
            while c < segments && inside(&p, c) {
                next[c] = true;
                c += 1;
            }
        }
        assert!(next.iter().any(|&b| b), "out of order at t = {t}");
        on = next;
    }
    assert!(on[segments - 1], "did not end on the last segment");
}

/// The shortcut across the tube (design §14) in another shape: on the
/// random 3-D path at δ = 0.2, `sine` under norm limits jumps from segment
/// 1 to segment 3 through the overlap of capsules 1, 2 and 3, passing way
/// point 3 at speed with no corner there, in order, inside the tube,
/// within its limits, with exact ends, and faster than the corner search
/// on the polyline alone (constant-jerk 5.2108 s; `sine` is slower than
/// constant-jerk).
#[test]
fn a_shortcut_across_the_tube_holds_in_another_shape() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut storage = [TubePiece::default(); 7];
    let path = plan_tube(RANDOM_3D, 3, &lim, Shape::Sine, 0.2, &mut storage).unwrap();
    check(&path, RANDOM_3D, 3, &lim, 0.2);
    in_order(&path, RANDOM_3D, 3, 0.2);
    println!(
        "random 3-D norm sine: {:.4} s, corners {}",
        path.duration(),
        corner_kinds(&path)
    );
    let third = path.corners().nth(2).unwrap();
    assert!(third.reach() == 0.0 && third.speeds().0 > 0.0);
    assert!(path.duration() < 5.2108);
}

/// A loop where the path crosses itself (design §14): segments 0 and 3
/// cross at (1.5, 0), but no point is within δ = 0.2 of segments 0 to 3
/// (the loop's segments 1 and 2 are 1.5 away), so the loop is not cut:
/// the motion passes through every capsule in order (a shortcut through
/// the crossing, which the tube alone allows, would jump from capsule 0
/// to capsule 3 and fail `in_order`).
#[test]
fn a_crossing_loop_is_not_cut() {
    const LOOP: [f64; 10] = [0.0, 0.0, 3.0, 0.0, 3.0, 1.5, 1.5, 1.5, 1.5, -1.5];
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut storage = [TubePiece::default(); 7];
    let path = plan_tube(&LOOP, 2, &lim, Shape::ConstantJerk, 0.2, &mut storage).unwrap();
    check(&path, &LOOP, 2, &lim, 0.2);
    in_order(&path, &LOOP, 2, 0.2);
    println!(
        "crossing loop: {:.4} s (stopping {:.4} s), corners {}",
        path.duration(),
        path.stop_duration(),
        corner_kinds(&path)
    );
}

#[test]
fn every_shape_stays_in_the_tube_within_its_limits() {
    let (vm, am, jm) = THESIS_LIMITS;
    let (v, a, j) = ([vm; 2], [am; 2], [jm; 2]);
    for kind in ["norm", "per-axis"] {
        let lim = thesis_limits(kind, &v, &a, &j);
        for shape in [Shape::Sine, Shape::Smooth, Shape::ConstantJerk] {
            let mut storage = [TubePiece::default(); 7];
            let path = plan_tube(&THESIS, 2, &lim, shape, 5.0, &mut storage).unwrap();
            check(&path, &THESIS, 2, &lim, 5.0);
            println!(
                "thesis {kind:8} tolerance 5 {:13}: {:.4} s",
                shape.name(),
                path.duration()
            );
        }
    }
}

/// The sweep of `docs/corners.md`: the tolerances a user steps through.
const SWEEP: [f64; 7] = [0.5, 1.0, 2.0, 3.3, 5.0, 7.5, 10.0];

#[test]
fn a_larger_tolerance_never_gives_a_longer_path_on_the_sweep() {
    // Design §14: the path at δ is never longer than the search's at δ/2,
    // 3δ/4 and δ (the tolerance ladder). That is not monotone between any
    // two tolerances (the search is local), so this is a measurement on
    // the sweep: every shape's duration is non-increasing in δ there, but
    // for norm `sine` from 7.5 to 10 (2.1339 → 2.1694 s, the search at 10,
    // 7.5 and 5 all land above the one at 5.625 that 7.5 keeps), held to
    // within 2 % of the shortest at a smaller δ.
    let (vm, am, jm) = THESIS_LIMITS;
    let (v, a, j) = ([vm; 2], [am; 2], [jm; 2]);
    for kind in ["norm", "per-axis"] {
        let lim = thesis_limits(kind, &v, &a, &j);
        for shape in [Shape::Sine, Shape::Smooth, Shape::ConstantJerk] {
            let known = kind == "norm" && shape == Shape::Sine;
            let mut shortest = f64::INFINITY;
            for tol in SWEEP {
                let mut storage = [TubePiece::default(); 7];
                let path = plan_tube(&THESIS, 2, &lim, shape, tol, &mut storage).unwrap();
                let t = path.duration();
                println!(
                    "sweep {kind:8} {:13} tolerance {tol:4}: {t:.4} s",
                    shape.name()
                );
                let bound = if known { 1.02 * shortest } else { shortest };
                assert!(
                    t <= bound,
                    "{kind} {} at {tol}: {t} > {shortest}",
                    shape.name()
                );
                shortest = shortest.min(t);
            }
        }
    }
}

#[test]
fn a_dense_circle_stays_in_the_tube() {
    // 33 points on a circle of radius 1 (the 513-point circle is
    // `the_513_point_circle_is_near_its_optimum_in_every_shape` in
    // `crates/jerkplan/tests/dense.rs`, in every shape: minutes of planning).
    let n = 33;
    let pts: Vec<f64> = (0..n)
        .flat_map(|k| {
            let t = 2.0 * std::f64::consts::PI * k as f64 / (n - 1) as f64;
            [t.cos(), t.sin()]
        })
        .collect();
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut storage = vec![TubePiece::default(); 2 * n - 3];
    let tol = 1e-3;
    let started = std::time::Instant::now();
    let path = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, tol, &mut storage).unwrap();
    let ms = started.elapsed().as_secs_f64() * 1e3;
    check(&path, &pts, 2, &lim, tol);
    println!(
        "circle of {n} points, tolerance {tol}: {:.4} s (stopping {:.4} s; planned in {ms:.0} ms)",
        path.duration(),
        path.stop_duration()
    );
    assert!(path.duration() < path.stop_duration());
}

#[test]
fn two_way_points_are_one_line_and_bad_input_names_its_argument() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut storage = [TubePiece::default(); 3];
    let path = plan_tube(
        &[0.0, 0.0, 1.0, 0.0],
        2,
        &lim,
        Shape::Sine,
        0.1,
        &mut storage,
    )
    .unwrap();
    assert_eq!(path.pieces().len(), 1);
    assert_eq!(path.duration(), path.stop_duration());
    let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    for (tol, is_finite) in [
        (0.0, true),
        (-1.0, true),
        (f64::NAN, false),
        (f64::INFINITY, false),
    ] {
        let e = plan_tube(&pts, 2, &lim, Shape::Sine, tol, &mut storage).unwrap_err();
        assert_eq!(e.field(), Some(Field::Tolerance), "{e:?}");
        assert_eq!(matches!(e, Error::NotPositive { .. }), is_finite, "{e:?}");
    }
    assert!(Field::Tolerance.name() == "tolerance");
    let e = plan_tube(&pts, 2, &lim, Shape::Sine, 0.1, &mut storage[..2]).unwrap_err();
    assert_eq!(e.field(), Some(Field::Storage));
    let e = plan_tube(
        &[0.0, 0.0, 1.0, 0.0, 1.0, 0.0],
        2,
        &lim,
        Shape::Sine,
        0.1,
        &mut storage,
    )
    .unwrap_err();
    assert!(matches!(e, Error::RepeatedWaypoint { index: 2 }), "{e:?}");
    // A reversal (a corner of 180°): a motion of §10 can only stop there
    // (`smooth`); a corner of turning acceleration (constant-jerk, design
    // §14) brakes through zero speed short of the way point and comes
    // back along the segment, faster.
    let mut storage = [TubePiece::default(); 3];
    let back = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    for shape in [Shape::Sine, Shape::Smooth] {
        let path = plan_tube(&back, 2, &lim, shape, 0.1, &mut storage).unwrap();
        assert_eq!(path.duration(), path.stop_duration());
        check(&path, &back, 2, &lim, 0.1);
    }
    let path = plan_tube(&back, 2, &lim, Shape::ConstantJerk, 0.1, &mut storage).unwrap();
    assert!(path.duration() < path.stop_duration());
    assert!(path.corners().all(|c| c.turning()));
    assert!(check(&path, &back, 2, &lim, 0.1) <= 1e-9);
}

#[test]
fn a_span_whose_length_overflows_names_the_way_point() {
    // Finite coordinates within the headroom of 2, but Σ Δ_k² overflows
    // (spans above ~1.3e154): the lines would get an infinite length.
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let pts = [0.0, 0.0, 1.0, 0.0, 1e300, 1e300, 0.0, 1.0];
    let mut storage = [TubePiece::default(); 5];
    let e = plan_tube(&pts, 2, &lim, Shape::Sine, 0.1, &mut storage).unwrap_err();
    assert_eq!(
        e,
        Error::OutOfDomainAt {
            field: Field::Waypoint,
            index: 2,
            value: 1e300,
        }
    );
    assert_eq!(
        e.to_string(),
        "points[2] is too far from points[1]: a coordinate differs by 1e300, and the \
         span's length overflows f64"
    );
    assert_eq!(jerkplan::tube::validate(&pts, 2, &lim, 0.1), Err(e));
    // The through planners refuse it the same way.
    let l = Limits::new(1.0, 2.0, 10.0).unwrap();
    let mut through = [jerkplan::through::ThroughPiece::default(); 3];
    let e2 =
        jerkplan::through::plan_through_norm(&pts, 2, &l, Shape::Sine, &mut through).unwrap_err();
    assert_eq!(e2, e);
    // A span just inside the bound is not refused by the check (the plan may
    // still overflow later: `OutOfRange`, with no internal name).
    let near = [0.0, 0.0, 1e150, 0.0];
    let r = plan_tube(&near, 2, &lim, Shape::Sine, 0.1, &mut storage);
    assert!(!matches!(r, Err(Error::OutOfDomainAt { .. })), "{r:?}");
    // `plan_path` computes lengths scaled and plans the same points.
    let mut plans = [jerkplan::path::WaypointPlan::default(); 4];
    let opts = jerkplan::path::PathOptions::default();
    let path = jerkplan::path::plan_path(&pts, 2, &lim, &opts, &mut plans).unwrap();
    assert!(path.duration().is_finite() && path.duration() > 1e300);
}

#[test]
fn a_larger_tolerance_is_faster_than_stopping_and_the_view_replays_the_plan() {
    let lim = PathLimits::Norm(Limits::new(259.0, 890.0, 8900.0).unwrap());
    let mut storage = [TubePiece::default(); 7];
    let t = plan_tube(&THESIS, 2, &lim, Shape::Sine, 3.3, &mut storage)
        .unwrap()
        .duration();
    let view = Tube::from_planned(&THESIS, 2, &storage).unwrap();
    assert_eq!(view.duration(), t);
    let (mut p, mut q) = ([0.0; 2], [0.0; 2]);
    let mut storage2 = [TubePiece::default(); 7];
    let again = plan_tube(&THESIS, 2, &lim, Shape::Sine, 3.3, &mut storage2).unwrap();
    // The view knows the baseline too (the C and Python handles read it
    // from there): the same sum of the lines' rest-to-rest durations.
    assert_eq!(view.stop_duration(), again.stop_duration());
    assert!(view.stop_duration() > view.duration());
    for k in 0..100 {
        let t = again.duration() * k as f64 / 99.0;
        view.at(t, &mut p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
        again.at(t, &mut q, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
        assert_eq!(p, q);
    }
    assert_eq!(
        view.sample_count(0.001).unwrap(),
        again.sample_count(0.001).unwrap()
    );
}

#[test]
fn at_writes_each_wanted_quantity_alone() {
    // A caller may pass an empty slice for a quantity it does not want
    // (the C ABI's NULL): positions must still be written. The corner
    // pieces once wrote the four arrays in one pass that stopped at the
    // shortest, so `p` stayed unwritten when `j` was empty.
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    let mut storage = [TubePiece::default(); 3];
    let path = plan_tube(&pts, 2, &lim, Shape::Smooth, 0.1, &mut storage).unwrap();
    let corner = path.corners().next().unwrap();
    let t = corner.start() + 0.5 * corner.duration();
    let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    path.at(t, &mut p, &mut v, &mut a, &mut j);
    assert!(p.iter().any(|x| *x != 0.0));
    let mut p_only = [0.0; 2];
    path.at(t, &mut p_only, &mut [], &mut [], &mut []);
    assert_eq!(p_only, p);
    let mut j_only = [0.0; 2];
    path.at(t, &mut [], &mut [], &mut [], &mut j_only);
    assert_eq!(j_only, j);
}

#[test]
fn a_corner_never_starts_outside_its_acceleration_box() {
    // The braking a line carries into a corner must fit the corner's box
    // (design §14): here it did not, the motion of §10 first braked it back
    // into the box, and |a| reached 1.00019·amax (constant-jerk, norm
    // limits, the corner after a collinear way point).
    let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
    let limits = PathLimits::Norm(lim);
    let pts = [0.0, 0.0, 0.0, -0.5, 0.0, -1.0, 1.0, 0.5];
    let mut storage = [TubePiece::default(); 5];
    let path = plan_tube(&pts, 2, &limits, Shape::ConstantJerk, 0.05, &mut storage).unwrap();
    let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    let n = 200_000;
    for k in 0..=n {
        path.at(
            path.duration() * k as f64 / n as f64,
            &mut p,
            &mut v,
            &mut a,
            &mut j,
        );
        assert!(
            norm(&a) <= 2.0 * (1.0 + LIMIT_RELATIVE),
            "|a| = {}",
            norm(&a)
        );
        assert!(
            norm(&v) <= 1.0 * (1.0 + LIMIT_RELATIVE),
            "|v| = {}",
            norm(&v)
        );
        assert!(
            norm(&j) <= 10.0 * (1.0 + LIMIT_RELATIVE),
            "|j| = {}",
            norm(&j)
        );
    }
}

/// The deviation a plan reports is the real one (design §14), not a
/// sampled figure: on the reversal of the test above, `sine` stops at the
/// way point and its lines leave rest moving back a little (design §3),
/// past the way point and off the polyline; the line's overshoot is exact
/// (its extreme positions at the roots of its velocity), so the reported
/// figure matches 200,000 samples refined around each bump to 1e-12
/// relative. (With 128 samples per line it reported 2.27e-8 against the
/// real 3.37e-8.) The corner of turning acceleration of constant-jerk is
/// held to the same.
#[test]
fn the_reported_deviation_is_the_real_one_at_a_reversal() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let back = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    for shape in Shape::ALL {
        let mut storage = [TubePiece::default(); 3];
        let path = plan_tube(&back, 2, &lim, shape, 0.1, &mut storage).unwrap();
        let reported = reported_deviation(&path);
        let dense = refined_deviation(&path, &back, 2, 200_000);
        println!(
            "reversal {:13}: reported {reported:e}, dense {dense:e}",
            shape.name()
        );
        if shape == Shape::Sine {
            assert!(dense > 0.0, "sine's dip past the way point");
        }
        assert!(
            (reported - dense).abs() <= 1e-12 * dense.max(f64::MIN_POSITIVE),
            "{}: reported {reported:e}, dense {dense:e}",
            shape.name()
        );
        for p in path.pieces() {
            assert!(p.deviation() <= p.deviation_bound() && p.deviation_bound() <= 0.1);
        }
    }
}

/// The case the proptest below found on the merged tree: three way points
/// planned as splines joined at speed through a corner at the middle one
/// (design §14, runs meeting at a sharp corner). That corner's reported
/// deviation was the search's measure, 2.3e-12 relative below the truth,
/// until it was refined against the straight chains it was measured on.
#[test]
fn a_corner_where_splines_meet_reports_its_real_deviation() {
    let pts = [
        0.0,
        -1.9864115947352627,
        0.0,
        -0.7502547452563837,
        -0.32018865840041894,
        0.0,
        -0.7437289086244597,
        -1.0590346642351482,
        0.6264580057586367,
    ];
    let lim = PathLimits::PerAxis(AxisLimits::new(&[1.0; 3], &[2.0; 3], &[10.0; 3]).unwrap());
    let tol = 0.17980523663864273;
    let mut storage = [TubePiece::default(); 5];
    let path = plan_tube(&pts, 3, &lim, Shape::Smooth, tol, &mut storage).unwrap();
    let reported = reported_deviation(&path);
    let dense = refined_deviation(&path, &pts, 3, 100_000);
    assert!(
        reported >= dense - 1e-12 * tol,
        "reported {reported:e} < dense {dense:e}"
    );
    for p in path.pieces() {
        assert!(p.deviation() <= p.deviation_bound() && p.deviation_bound() <= tol);
    }
}

/// The seed of this file's proptests: `JERKPLAN_SEED` (a `u64`), or a
/// fixed default, so that every run (CI's too) meets the same cases; a long
/// local run sets `JERKPLAN_TUBE_CASES` (default 6) for more of them and `JERKPLAN_SEED` for others.
fn seed() -> u64 {
    std::env::var("JERKPLAN_SEED")
        .ok()
        .and_then(|s| s.trim().replace('_', "").parse().ok())
        .unwrap_or(0x7475_6265_7321)
}

proptest::proptest! {
    #![proptest_config(proptest::test_runner::Config {
        cases: std::env::var("JERKPLAN_TUBE_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(6),
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed()),
        failure_persistence: None,
        ..proptest::test_runner::Config::default()
    })]
    /// Random tube paths (2-D and 3-D, three or four way points, norm or
    /// per-axis limits) of each shape: every piece's reported deviation is
    /// at most its proven bound, the bound at most δ·(1 + 1e-9), and the
    /// largest reported is at least what dense sampling finds (100,000
    /// samples refined around each bump), less 1e-12·δ (design §14).
    #[test]
    fn random_tube_paths_report_at_least_the_sampled_deviation(
        dim in 2usize..=3,
        n in 3usize..=4,
        coords in proptest::collection::vec(-2.0f64..2.0, 12),
        tol in 0.01f64..0.3,
        norm_limits in proptest::bool::ANY,
    ) {
        let pts: Vec<f64> = coords[..n * dim].to_vec();
        // Way points apart and corners that turn: what `plan_tube` accepts.
        let apart = (0..n - 1).all(|i| {
            let d: f64 = (0..dim)
                .map(|k| (pts[(i + 1) * dim + k] - pts[i * dim + k]).powi(2))
                .sum::<f64>()
                .sqrt();
            d > 0.2
        });
        proptest::prop_assume!(apart);
        let (v, a, j) = ([1.0; 3], [2.0; 3], [10.0; 3]);
        let lim = if norm_limits {
            PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap())
        } else {
            PathLimits::PerAxis(AxisLimits::new(&v[..dim], &a[..dim], &j[..dim]).unwrap())
        };
        for shape in Shape::ALL {
            let mut storage = [TubePiece::default(); 5];
            let path = plan_tube(&pts, dim, &lim, shape, tol, &mut storage).unwrap();
            for p in path.pieces() {
                proptest::prop_assert!(p.deviation() <= p.deviation_bound());
                proptest::prop_assert!(p.deviation_bound() <= tol * (1.0 + 1e-9));
            }
            let reported = reported_deviation(&path);
            let dense = refined_deviation(&path, &pts, dim, 100_000);
            proptest::prop_assert!(
                reported >= dense - 1e-12 * tol,
                "{}: reported {:e} < dense {:e}",
                shape.name(),
                reported,
                dense
            );
        }
    }
}

/// A corner of turning acceleration reports its own `μ` (design §14): the
/// acceleration at its middle instant is `μ·l`, `l` the unit vector of
/// `u_2 − u_1` (the segments' directions in and out), on the thesis §5.2
/// path at δ = 1 and on a reversal; every other piece reports 0. (The box
/// angle field held `μ` for these corners before it had its own.)
#[test]
fn a_corner_of_turning_acceleration_reports_its_lateral_acceleration() {
    let (v, a, j) = ([259.0; 2], [890.0; 2], [8900.0; 2]);
    let cases: [(&[f64], f64, PathLimits<'_>); 3] = [
        (&THESIS, 1.0, thesis_limits("norm", &v, &a, &j)),
        (&THESIS, 1.0, thesis_limits("per-axis", &v, &a, &j)),
        (
            &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            0.1,
            PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap()),
        ),
    ];
    let mut turning = 0;
    for (pts, tol, lim) in &cases {
        let mut storage = [TubePiece::default(); 9];
        let path = plan_tube(pts, 2, lim, Shape::ConstantJerk, *tol, &mut storage).unwrap();
        for (k, piece) in path.pieces().iter().enumerate() {
            if !piece.turning() {
                assert_eq!(piece.turn_acceleration(), 0.0, "piece {k}");
                continue;
            }
            turning += 1;
            let i = k.div_ceil(2);
            let dir = |s: usize| {
                let d = [pts[2 * s + 2] - pts[2 * s], pts[2 * s + 3] - pts[2 * s + 1]];
                let n = norm(&d);
                [d[0] / n, d[1] / n]
            };
            let (u1, u2) = (dir(i - 1), dir(i));
            let l = [u2[0] - u1[0], u2[1] - u1[1]];
            let nl = norm(&l);
            let (mut p, mut vv, mut aa, mut jj) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
            path.at(
                piece.start() + 0.5 * piece.duration(),
                &mut p,
                &mut vv,
                &mut aa,
                &mut jj,
            );
            let across = (aa[0] * l[0] + aa[1] * l[1]) / nl;
            let mu = piece.turn_acceleration();
            assert!(mu > 0.0, "piece {k}");
            assert!(
                (across - mu).abs() <= 1e-9 * mu,
                "piece {k}: acceleration across the turn {across}, reported {mu}"
            );
        }
    }
    assert!(turning >= 2, "{turning} corners of turning acceleration");
}
