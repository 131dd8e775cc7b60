//! Dense polylines in tube mode (design §14, dense polylines): the spline
//! through every way point played by one profile, or by stretches with
//! their own bounds joined at speed. The 513-point
//! circle against its time-optimal along the arc, the 1,001-point line
//! against its one segment, a 200-point spiral and a random smooth curve
//! under both limit kinds, a spiral with a tight start, a closed square
//! and a raster of straight chains (planned as their collapsed
//! polylines) against their time-optimal in the tube, every shape:
//! inside the tube, limits at 20,000 samples (norms or per axis), exact
//! ends at rest, never slower than stopping.
//! `cargo test --release -p jerkplan --test dense -- --nocapture` prints
//! every figure.

use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::tube::{plan_tube, Tube, TubePiece, TubePieceKind};
use jerkplan::{plan_segment, Limits, Shape};
use std::time::Instant;

#[path = "common/tube.rs"]
mod tube_checks;
use tube_checks::{circle, norm, square};

/// The circle's time-optimal along the arc under the norm limits
/// (`python scripts/circle_optimum.py`: 6.98934, 6.98834, 6.98796 s at
/// N = 200, 400, 800; design §14).
const CIRCLE_OPTIMUM: f64 = 6.9880;
/// Regression bounds on the circle's ratio to it (measured 1.0461,
/// 1.0667, 1.0643: design §14; one profile gave 1.0672, 1.0815, 1.0797).
const CIRCLE_RATIO_BOUND: [(Shape, f64); 3] = [
    (Shape::ConstantJerk, 1.05),
    (Shape::Sine, 1.07),
    (Shape::Smooth, 1.07),
];

const SHAPES: [Shape; 3] = [Shape::ConstantJerk, Shape::Sine, Shape::Smooth];

/// Every dense check of one plan (`tube_checks::check`); the largest
/// deviation seen, at most 1e-15 above the largest reported.
fn check(path: &Tube<'_>, pts: &[f64], dim: usize, limits: &PathLimits<'_>, tol: f64) -> f64 {
    tube_checks::check(path, pts, dim, limits, tol, 1e-15)
}

/// Plans, checks and prints one case; its duration, stopping duration and
/// whether it is a spline.
fn run(
    name: &str,
    pts: &[f64],
    dim: usize,
    limits: &PathLimits<'_>,
    shape: Shape,
    tol: f64,
) -> (f64, f64, bool) {
    let n = pts.len() / dim;
    let mut storage = vec![TubePiece::default(); 2 * n - 3];
    let clock = Instant::now();
    let path = plan_tube(pts, dim, limits, shape, tol, &mut storage).unwrap();
    let ms = clock.elapsed().as_secs_f64() * 1e3;
    let spline = path.pieces()[0].kind() == TubePieceKind::Spline;
    let worst = check(&path, pts, dim, limits, tol);
    println!(
        "{name}, {}: {:.4} s (stopping {:.4} s; {}; largest deviation {worst:.3e}; planned in {ms:.0} ms)",
        shape.name(),
        path.duration(),
        path.stop_duration(),
        if spline { "spline" } else { "corners" },
    );
    (path.duration(), path.stop_duration(), spline)
}

#[test]
fn the_513_point_circle_is_near_its_optimum_in_every_shape() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let pts = circle(513);
    for shape in SHAPES {
        let (t, _, spline) = run("circle of 513 points", &pts, 2, &lim, shape, 1e-3);
        assert!(spline);
        let ratio = t / CIRCLE_OPTIMUM;
        println!("  ratio to the optimum along the arc ({CIRCLE_OPTIMUM} s): {ratio:.4}");
        let bound = CIRCLE_RATIO_BOUND
            .iter()
            .find(|(s, _)| *s == shape)
            .unwrap()
            .1;
        assert!(ratio <= bound, "{ratio} > {bound}");
    }
}

#[test]
fn the_1001_point_line_is_one_segment() {
    // 1,001 collinear points along a diagonal, unevenly spaced.
    let dim = 3;
    let dir = [1.0, 2.0, -0.5];
    let len = norm(&dir);
    let pts: Vec<f64> = (0..1001)
        .flat_map(|k| {
            let s = k as f64 / 1000.0;
            let s = s + 0.3 * s * (1.0 - s) * (7.0 * s).sin();
            dir.map(|d| d * s)
        })
        .collect();
    let norm_lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let (v, a, j) = ([1.0; 3], [2.0; 3], [10.0; 3]);
    let axes = PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
    // Per axis the line's limits are the tightest axis's over its share of
    // the direction (design §5): here the y axis's, 2/len of the line.
    let share = len / 2.0;
    for shape in SHAPES {
        for (name, lim, along) in [
            ("norm", &norm_lim, Limits::new(1.0, 2.0, 10.0).unwrap()),
            (
                "per axis",
                &axes,
                Limits::new(share, 2.0 * share, 10.0 * share).unwrap(),
            ),
        ] {
            let label = format!("line of 1,001 points, {name}");
            let (t, _, spline) = run(&label, &pts, dim, lim, shape, 1e-3);
            assert!(spline);
            let one = plan_segment(0.0, len, 0.0, 0.0, 0.0, &along, shape)
                .unwrap()
                .duration();
            let ratio = t / one;
            println!("  one segment {one:.6} s: ratio {ratio:.9}");
            assert!(ratio <= 1.001, "{ratio}");
        }
    }
}

/// A planar spiral of 200 points at uneven spacing (closer at its start),
/// radius 0.5 to 1, a turn and a half.
fn spiral() -> Vec<f64> {
    (0..200)
        .flat_map(|k| {
            let s = (k as f64 / 199.0).powf(1.3);
            let th = 3.0 * std::f64::consts::PI * s;
            let r = 0.5 + 0.5 * s;
            [r * th.cos(), r * th.sin()]
        })
        .collect()
}

/// An IK-like smooth random curve in 6-D, 200 points: a sum of a few
/// sines of random phase per axis (a fixed seed).
fn smooth_curve() -> Vec<f64> {
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let coef: Vec<[f64; 3]> = (0..18).map(|_| [next(), next(), next()]).collect();
    (0..200)
        .flat_map(|k| {
            let s = k as f64 / 199.0;
            (0..6)
                .map(|ax| {
                    (0..3)
                        .map(|m| {
                            let [amp, ph, _] = coef[ax * 3 + m];
                            amp / (m + 1) as f64 * ((m + 1) as f64 * 2.0 * s + 6.0 * ph).sin()
                        })
                        .sum::<f64>()
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn a_spiral_and_a_smooth_random_curve_under_both_limit_kinds() {
    let norm_lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let (v2, a2, j2) = ([1.0, 0.7], [2.0, 1.5], [10.0, 8.0]);
    let axis2 = PathLimits::PerAxis(AxisLimits::new(&v2, &a2, &j2).unwrap());
    let (v6, a6, j6) = ([1.0; 6], [2.0; 6], [10.0; 6]);
    let axis6 = PathLimits::PerAxis(AxisLimits::new(&v6, &a6, &j6).unwrap());
    let sp = spiral();
    let cu = smooth_curve();
    for shape in SHAPES {
        for (name, pts, dim, lim) in [
            ("spiral, norm", &sp, 2, &norm_lim),
            ("spiral, per axis", &sp, 2, &axis2),
            ("6-D curve, norm", &cu, 6, &norm_lim),
            ("6-D curve, per axis", &cu, 6, &axis6),
        ] {
            let (t, stop, spline) = run(name, pts, dim, lim, shape, 1e-3);
            assert!(spline, "{name}");
            println!("  {:.3} of stopping", t / stop);
        }
    }
}

/// Three sides of a unit square, 60 points each, with sharp 90° corners at
/// way points 60 and 120, then from way point 180 a dense half circle,
/// tangent to the last side, back to the start.
fn square_then_arc() -> Vec<f64> {
    let mut pts = Vec::new();
    let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    for side in 0..3 {
        let (a, b) = (corners[side], corners[side + 1]);
        for k in 0..60 {
            let s = k as f64 / 60.0;
            pts.extend([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
        }
    }
    // From (0, 1) an arc of radius 0.5 about (0, 0.5) round to (0, 0).
    for k in 0..=100 {
        let th = std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / 100.0;
        pts.extend([0.5 * th.cos(), 0.5 + 0.5 * th.sin()]);
    }
    pts
}

#[test]
fn sharp_corners_split_the_spline_into_runs() {
    // The two sharp corners leave the tube with one spline: the path stops
    // there, and each run between them is its own spline.
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let (v, a, j) = ([1.0, 0.7], [2.0, 1.5], [10.0, 8.0]);
    let axes = PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
    let pts = square_then_arc();
    let n = pts.len() / 2;
    for shape in SHAPES {
        for (name, limits) in [("norm", &lim), ("per axis", &axes)] {
            let label = format!("square and arc of {n} points, {name}");
            let (t, stop, spline) = run(&label, &pts, 2, limits, shape, 1e-3);
            assert!(spline);
            println!("  {:.3} of stopping", t / stop);
            let mut storage = vec![TubePiece::default(); 2 * n - 3];
            let path = plan_tube(&pts, 2, limits, shape, 1e-3, &mut storage).unwrap();
            // Stopped at the two sharp corners, and where a split is faster
            // (the side's join to the arc, where the curvature jumps from 0
            // to 2), passed at speed everywhere else.
            let stopped: Vec<usize> = path
                .corners()
                .enumerate()
                .filter(|(_, c)| c.speeds() == (0.0, 0.0))
                .map(|(k, _)| k + 1)
                .collect();
            println!("  stopped at way points {stopped:?}");
            assert!(
                stopped.starts_with(&[60, 120]) && stopped.len() <= 4,
                "{stopped:?}"
            );
        }
    }
}

/// The tight spiral's plan with tube corners alone (constant-jerk, the
/// corner search planned in 75 s; design §14).
const TIGHT_SPIRAL_CORNERS: f64 = 36.81;

/// Regression bound on the tight spiral's duration (measured 10.1707,
/// 10.3752, 10.3541 s: constant-jerk, sine, smooth; design §14), well
/// below [`TIGHT_SPIRAL_CORNERS`].
const TIGHT_SPIRAL_BOUND: f64 = 10.5;

#[test]
fn a_tight_place_gets_a_stretch_of_its_own() {
    // A spiral whose first chords turn from radial to tangential (curvature
    // about 300 there): one spline played by one profile is capped by that
    // start (107 s, slower than stopping); stopping where it ends took
    // 44.53 s; the profile in stretches with their own bounds, joined at
    // speed, is faster than the corner search.
    let pts: Vec<f64> = (0..200)
        .flat_map(|k| {
            let s = k as f64 / 199.0;
            let th = 3.0 * std::f64::consts::PI * s * s.sqrt();
            let r = 0.5 + 0.5 * s;
            [r * th.cos(), r * th.sin()]
        })
        .collect();
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    for shape in SHAPES {
        let (t, stop, spline) = run("spiral with a tight start", &pts, 2, &lim, shape, 1e-3);
        assert!(spline);
        println!(
            "  {:.3} of stopping, {:.3} of the corner search's {TIGHT_SPIRAL_CORNERS} s",
            t / stop,
            t / TIGHT_SPIRAL_CORNERS
        );
        assert!(t <= TIGHT_SPIRAL_BOUND, "{t}");
        let mut storage = vec![TubePiece::default(); 2 * 200 - 3];
        let path = plan_tube(&pts, 2, &lim, shape, 1e-3, &mut storage).unwrap();
        let stopped: Vec<usize> = path
            .corners()
            .enumerate()
            .filter(|(_, c)| c.speeds() == (0.0, 0.0))
            .map(|(k, _)| k + 1)
            .collect();
        println!("  stopped at way points {stopped:?}");
    }
}

/// The closed square's time-optimal inside the tube of 0.05 under the
/// norm limits (`python scripts/tube_optimum.py --case square --kind norm
/// --delta 0.05`: 5.05839, 5.05650 s at N = 40, 80; design §14).
const SQUARE_OPTIMUM: f64 = 5.0565;

/// Regression bound on the square's ratio to it, constant-jerk (measured
/// 0.9888 as its collapsed polyline of five way points, design §14;
/// 1.1393 with the runs' splines meeting at speed at the corners, 1.3448
/// meeting at rest).
const SQUARE_RATIO_BOUND: f64 = 1.0;

#[test]
fn runs_meet_at_speed_at_the_sharp_corners_of_a_dense_square() {
    // Four straight runs of 200 chords meeting at three sharp corners: each
    // corner is passed at speed by a corner of design §10, faster than
    // meeting at rest; the search on the collapsed polyline (design §14,
    // sharp corners as sparse corners) beats the runs' splines meeting at
    // speed in every shape under both limit kinds.
    let tol = 0.05;
    let norm_lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let (v, a, j) = ([1.0, 0.7], [2.0, 1.5], [10.0, 8.0]);
    let axes = PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
    let pts = square(200);
    let n = pts.len() / 2;
    for shape in SHAPES {
        for (name, lim, along) in [
            ("norm", &norm_lim, [Limits::new(1.0, 2.0, 10.0).unwrap(); 2]),
            (
                "per axis",
                &axes,
                [
                    Limits::new(1.0, 2.0, 10.0).unwrap(),
                    Limits::new(0.7, 1.5, 8.0).unwrap(),
                ],
            ),
        ] {
            let label = format!("square of {n} points, {name}");
            let (t, stop, spline) = run(&label, &pts, 2, lim, shape, tol);
            assert!(!spline);
            // Meeting at rest at the corners: each side one rest-to-rest
            // segment (straight runs are their one segment, design §14).
            let rest: f64 = (0..4)
                .map(|side| {
                    plan_segment(0.0, 1.0, 0.0, 0.0, 0.0, &along[side % 2], shape)
                        .unwrap()
                        .duration()
                })
                .sum();
            println!(
                "  {:.4} of meeting at rest at the corners ({rest:.4} s), {:.4} of stopping",
                t / rest,
                t / stop
            );
            assert!(t < 0.9 * rest, "{t} against {rest}");
            let mut storage = vec![TubePiece::default(); 2 * n - 3];
            let path = plan_tube(&pts, 2, lim, shape, tol, &mut storage).unwrap();
            let passed: Vec<(usize, f64, (f64, f64), f64)> = path
                .corners()
                .enumerate()
                .filter(|(_, c)| c.reach() > 0.0)
                .map(|(k, c)| (k + 1, c.reach(), c.speeds(), c.deviation()))
                .collect();
            println!("  corners at speed (way point, reach, speeds, deviation): {passed:?}");
            // A way point merged into a side reports the speed of the pass
            // nearest to it: the middle of a side is passed near full speed.
            let middle = path.corners().nth(99).unwrap();
            println!("  way point 100 passed at {:?}", middle.speeds());
            assert!(middle.speeds().0 > 0.6 && middle.speeds().0 <= 1.0 + 1e-9);
            // One corner at speed at each sharp corner (per axis the stop of
            // the splits, which a corner replaces, may be its neighbour).
            assert_eq!(passed.len(), 3, "{passed:?}");
            for (c, k) in passed.iter().zip([200, 400, 600]) {
                assert!(c.0.abs_diff(k) <= 1, "{passed:?}");
            }
            if shape == Shape::ConstantJerk && name == "norm" {
                let ratio = t / SQUARE_OPTIMUM;
                println!("  ratio to the optimum ({SQUARE_OPTIMUM} s): {ratio:.4}");
                assert!(ratio <= SQUARE_RATIO_BOUND, "{ratio}");
            }
        }
    }
}

/// A CAM-like raster: five passes of length 1 along x, 200 chords each,
/// 0.1 apart, joined by step-overs of 20 chords: eight sharp 90° corners.
fn zigzag() -> Vec<f64> {
    let mut corners = Vec::new();
    for k in 0..5 {
        let y = 0.1 * k as f64;
        if k % 2 == 0 {
            corners.extend([[0.0, y], [1.0, y]]);
        } else {
            corners.extend([[1.0, y], [0.0, y]]);
        }
    }
    let mut pts = Vec::new();
    for (side, pair) in corners.windows(2).enumerate() {
        let chords = if side % 2 == 0 { 200 } else { 20 };
        let (a, b) = (pair[0], pair[1]);
        for k in 0..chords {
            let s = k as f64 / chords as f64;
            pts.extend([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]);
        }
    }
    pts.extend(corners[corners.len() - 1]);
    pts
}

/// The raster's time-optimal inside the tube of 0.01 under the norm
/// limits (`python scripts/tube_optimum.py --case zigzag --kind norm
/// --delta 0.01`: 8.25946, 8.25469 s at N = 40, 80; design §14).
const RASTER_OPTIMUM: f64 = 8.2547;

/// Regression bound on the raster's ratio to it, constant-jerk (measured
/// 1.1700 as its collapsed polyline of ten way points, design §14; 1.2157
/// with the runs' splines meeting at speed at the corners, 3.6155 before
/// the stops at sharp turns and the corners at speed, 1.3612 meeting at
/// rest at the corners).
const RASTER_RATIO_BOUND: f64 = 1.18;

#[test]
fn a_dense_raster_passes_its_step_overs_at_speed() {
    let tol = 0.01;
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let along = Limits::new(1.0, 2.0, 10.0).unwrap();
    let pts = zigzag();
    let n = pts.len() / 2;
    for shape in SHAPES {
        let (t, stop, spline) = run(&format!("raster of {n} points"), &pts, 2, &lim, shape, tol);
        // Its collapsed polyline's corners beat the runs' splines.
        assert!(!spline);
        // Meeting at rest at the corners: each pass and step-over one
        // rest-to-rest segment.
        let rest: f64 = (0..9)
            .map(|side| {
                let len = if side % 2 == 0 { 1.0 } else { 0.1 };
                plan_segment(0.0, len, 0.0, 0.0, 0.0, &along, shape)
                    .unwrap()
                    .duration()
            })
            .sum();
        println!(
            "  {:.4} of meeting at rest at the corners ({rest:.4} s), {:.4} of stopping",
            t / rest,
            t / stop
        );
        let mut storage = vec![TubePiece::default(); 2 * n - 3];
        let path = plan_tube(&pts, 2, &lim, shape, tol, &mut storage).unwrap();
        let stopped: Vec<usize> = path
            .corners()
            .enumerate()
            .filter(|(_, c)| c.speeds() == (0.0, 0.0) || c.reach() > 0.0)
            .map(|(k, _)| k + 1)
            .collect();
        println!("  stopped or corners at {stopped:?}");
        let passed = path.corners().filter(|c| c.reach() > 0.0).count();
        println!("  {passed} corners at speed");
        assert_eq!(passed, 8);
        assert!(t < 0.95 * rest, "{t} against {rest}");
        if shape == Shape::ConstantJerk {
            let ratio = t / RASTER_OPTIMUM;
            println!("  ratio to the optimum ({RASTER_OPTIMUM} s): {ratio:.4}");
            assert!(ratio <= RASTER_RATIO_BOUND, "{ratio}");
        }
    }
}

#[test]
fn straight_chains_take_the_time_of_their_merged_segments() {
    // An L of sides 1 and 0.5 in 10 and 5 chords, then back down its last
    // side by 0.3 (a reversal, which is a corner, not merged): planned as
    // the 4-point polyline it collapses to (design §14, sharp corners as
    // sparse corners), so never slower than that polyline's own plan.
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut dense = Vec::new();
    for k in 0..10 {
        dense.extend([k as f64 / 10.0, 0.0]);
    }
    for k in 0..5 {
        dense.extend([1.0, k as f64 / 10.0]);
    }
    dense.extend([1.0, 0.5, 1.0, 0.2]);
    let sparse = [0.0, 0.0, 1.0, 0.0, 1.0, 0.5, 1.0, 0.2];
    for shape in SHAPES {
        let (t, stop, _) = run("L of 17 points", &dense, 2, &lim, shape, 0.05);
        let (corners, _, _) = run("  its 4 way points", &sparse, 2, &lim, shape, 0.05);
        assert!(t <= corners, "{t} against {corners}");
        assert!(t < 0.5 * stop, "{t} against {stop}");
    }
}

#[test]
fn a_noisy_l_takes_the_inset_of_its_collapsed_polyline() {
    // The L above in 200 and 100 chords, its chain points moved across
    // their side by up to 2e-3 (ε_c of its collapsed polyline, the
    // 4-point polyline; sides as long as the noisy square's, so that the
    // loose collapse keeps them whole):
    // the corner search on the inset of the collapsed polyline (design
    // §14, the corners on the inset polyline, of a collapsed polyline)
    // plans inside the tube shrunk by ε_c, inside the real one (`run`'s
    // checks at 20,000 samples), near the exact polyline's time: measured
    // 1.0098 / 1.0299 / 1.0602 of it (constant-jerk / sine / smooth),
    // within `NOISY_L_BOUND`, which the collapsed polyline's own plan
    // alone exceeds in every shape (1.2034 / 1.1993 / 1.2400 before).
    const NOISY_L_BOUND: f64 = 1.08;
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut dense = Vec::new();
    for k in 0..200 {
        let noise = if k > 0 {
            2e-3 * (1.7 * k as f64).sin()
        } else {
            0.0
        };
        dense.extend([k as f64 / 200.0, noise]);
    }
    for k in 0..100 {
        let noise = if k > 0 {
            2e-3 * (1.7 * (k + 200) as f64).sin()
        } else {
            0.0
        };
        dense.extend([1.0 + noise, k as f64 / 200.0]);
    }
    dense.extend([1.0, 0.5, 1.0, 0.2]);
    let sparse = [0.0, 0.0, 1.0, 0.0, 1.0, 0.5, 1.0, 0.2];
    for shape in SHAPES {
        let (t, _, spline) = run("noisy L of 302 points", &dense, 2, &lim, shape, 0.05);
        assert!(!spline);
        let (corners, _, _) = run("  the exact 4 way points", &sparse, 2, &lim, shape, 0.05);
        let ratio = t / corners;
        println!("  ratio to the exact polyline's plan: {ratio:.4}");
        assert!(ratio <= NOISY_L_BOUND, "{ratio}");
    }
}

#[test]
fn a_noisy_dense_square_is_its_collapsed_polyline() {
    // The square of 4 × 200 chords, every way point but the corners moved
    // across its side by up to 2e-3 (CAM or IK output is not exact): its
    // sides still merge (design §14, within `TUBE_COLLAPSE_SHARE` of the
    // tolerance), and the search plans inside the tube shrunk by the
    // noise, inside the real one, on the finer ladder of a collapsed
    // polyline: 0.9928 of the exact square's optimum (its spline through
    // the noise crawls: 94.61 s; 1.1305 on the sparse ladder, the search
    // being uneven in the tolerance, design §14).
    let tol = 0.05;
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut pts = square(200);
    for (k, p) in pts.chunks_exact_mut(2).enumerate() {
        if k % 200 != 0 {
            let side = k / 200;
            let noise = 2e-3 * (1.7 * k as f64).sin();
            p[1 - side % 2] += noise;
        }
    }
    let (t, _, spline) = run(
        "noisy square of 801 points",
        &pts,
        2,
        &lim,
        Shape::ConstantJerk,
        tol,
    );
    assert!(!spline);
    let ratio = t / SQUARE_OPTIMUM;
    println!("  ratio to the exact square's optimum ({SQUARE_OPTIMUM} s): {ratio:.4}");
    assert!(ratio <= 1.02, "{ratio}");
}
