//! Paths (design §5) against the design §7 promises: limits by dense sampling
//! (and the lines' analytic extrema), continuity across every piece
//! boundary, exact ends at rest, corner-cutting within the tightness.

use jerkplan::path::{
    plan_path, AxisLimits, CornerChoice, Path, PathLimits, PathOptions, PieceKind, WaypointPlan,
};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Error, Field, Limits, Shape};
use proptest::prelude::*;

struct Eval {
    p: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
}

fn eval(path: &Path, t: f64) -> Eval {
    let d = path.dim();
    let mut e = Eval {
        p: vec![0.0; d],
        v: vec![0.0; d],
        a: vec![0.0; d],
        j: vec![0.0; d],
    };
    path.at(t, &mut e.p, &mut e.v, &mut e.a, &mut e.j);
    e
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// Distance from `x` to the polyline segment a→b.
fn dist_to_segment(x: &[f64], a: &[f64], b: &[f64]) -> f64 {
    let ab: Vec<f64> = a.iter().zip(b).map(|(p, q)| q - p).collect();
    let ax: Vec<f64> = a.iter().zip(x).map(|(p, q)| q - p).collect();
    let l2: f64 = ab.iter().map(|c| c * c).sum();
    let s = (ab.iter().zip(&ax).map(|(u, w)| u * w).sum::<f64>() / l2).clamp(0.0, 1.0);
    norm(
        &ab.iter()
            .zip(&ax)
            .map(|(u, w)| w - s * u)
            .collect::<Vec<_>>(),
    )
}

/// Limits as the checks see them: norms (one entry) or per axis.
struct Bounds {
    per_axis: bool,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
}

impl Bounds {
    fn of(limits: &PathLimits, dim: usize) -> Bounds {
        match limits {
            PathLimits::Norm(l) => Bounds {
                per_axis: false,
                v: vec![l.max_velocity()],
                a: vec![l.max_acceleration()],
                j: vec![l.max_jerk()],
            },
            PathLimits::PerAxis(ax) => Bounds {
                per_axis: true,
                v: (0..dim).map(|k| ax.max_velocity()[k]).collect(),
                a: (0..dim).map(|k| ax.max_acceleration()[k]).collect(),
                j: (0..dim).map(|k| ax.max_jerk()[k]).collect(),
            },
        }
    }

    /// Worst ratio of `x` to the bound `b`.
    fn ratio(&self, x: &[f64], b: &[f64]) -> f64 {
        if self.per_axis {
            x.iter()
                .zip(b)
                .map(|(x, b)| x.abs() / b)
                .fold(0.0, f64::max)
        } else {
            norm(x) / b[0]
        }
    }

    /// A bound on the norm, for continuity slack.
    fn scale(b: &[f64]) -> f64 {
        b.iter().map(|x| x * x).sum::<f64>().sqrt()
    }
}

/// The design §7 checks on a planned path; returns the worst limit ratios.
fn check_path(
    path: &Path,
    pts: &[f64],
    limits: &PathLimits,
    shape: Shape,
    per_piece: usize,
) -> [f64; 3] {
    let d = path.dim();
    let n = pts.len() / d;
    let b = Bounds::of(limits, d);
    let (vm, am, jm) = (
        [Bounds::scale(&b.v)],
        [Bounds::scale(&b.a)],
        [Bounds::scale(&b.j)],
    );
    // Sine's retrograde dip, for the largest limits any line can get.
    let dip = shape.retrograde_dip(&Limits::new(vm[0], am[0], jm[0]).unwrap());
    let mut worst = [0.0f64; 3];
    let pieces: Vec<_> = path.pieces().collect();
    let t_end = path.duration();
    assert!((pieces.last().unwrap().end - t_end).abs() <= 1e-9 * t_end);
    let scale = pts.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, pc) in pieces.iter().enumerate() {
        if k > 0 {
            assert!(
                (pc.start - pieces[k - 1].end).abs() <= 1e-12 * t_end,
                "gap between pieces"
            );
        }
        for s in 0..=per_piece {
            let t = pc.start + (pc.end - pc.start) * s as f64 / per_piece as f64;
            let e = eval(path, t);
            worst[0] = worst[0].max(b.ratio(&e.v, &b.v));
            worst[1] = worst[1].max(b.ratio(&e.a, &b.a));
            worst[2] = worst[2].max(b.ratio(&e.j, &b.j));
            // Within the effective tightness of the polyline.
            let eps_max = (0..n)
                .map(|i| path.waypoint(i).unwrap().effective_tightness())
                .fold(0.0, f64::max);
            let dmin = (0..n - 1)
                .map(|i| {
                    dist_to_segment(
                        &e.p,
                        &pts[i * d..(i + 1) * d],
                        &pts[(i + 1) * d..(i + 2) * d],
                    )
                })
                .fold(f64::INFINITY, f64::min);
            // Sine's documented retrograde dip at stops is the only excess.
            assert!(
                dmin <= eps_max + dip + 1e-12 * scale,
                "strays {dmin} > {eps_max} at t={t}"
            );
        }
        // Continuity across the boundary at pc.start.
        if k > 0 {
            let h = 1e-7
                * (pc.end - pc.start)
                    .min(pieces[k - 1].end - pieces[k - 1].start)
                    .max(1e-300);
            let (l, r) = (eval(path, pc.start - h), eval(path, pc.start + h));
            let dp = norm(&l.p.iter().zip(&r.p).map(|(x, y)| x - y).collect::<Vec<_>>());
            let dv = norm(&l.v.iter().zip(&r.v).map(|(x, y)| x - y).collect::<Vec<_>>());
            let da = norm(&l.a.iter().zip(&r.a).map(|(x, y)| x - y).collect::<Vec<_>>());
            assert!(
                dp <= 2.0 * h * vm[0] * 1.01 + 1e-12 * scale,
                "p jump {dp} at piece {k}"
            );
            assert!(
                dv <= 2.0 * h * am[0] * 1.01 + 1e-9 * vm[0],
                "v jump {dv} at piece {k}"
            );
            assert!(
                da <= 2.0 * h * jm[0] * 1.01 + 1e-9 * am[0],
                "a jump {da} at piece {k} ({:?})",
                pc.kind
            );
        }
    }
    // Exact ends, at rest.
    let e0 = eval(path, 0.0);
    let e1 = eval(path, t_end);
    assert_eq!(&e0.p[..], &pts[..d]);
    assert_eq!(&e1.p[..], &pts[(n - 1) * d..]);
    assert!(e1.v.iter().chain(&e1.a).all(|x| *x == 0.0));
    // Passes within ε of every interior way point.
    for i in 1..n - 1 {
        let w = path.waypoint(i).unwrap();
        let c = &pts[i * d..(i + 1) * d];
        let closest = pieces
            .iter()
            .filter(|p| p.waypoint == i || p.waypoint + 1 == i)
            .flat_map(|p| (0..=200).map(move |s| p.start + (p.end - p.start) * s as f64 / 200.0))
            .map(|t| {
                norm(
                    &eval(path, t)
                        .p
                        .iter()
                        .zip(c)
                        .map(|(x, y)| x - y)
                        .collect::<Vec<_>>(),
                )
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            closest <= w.effective_tightness() + 1e-9 * scale,
            "misses way point {i}: {closest}"
        );
    }
    let tol = 1.0 + LIMIT_RELATIVE;
    assert!(worst.iter().all(|r| *r <= tol), "limit ratios {worst:?}");
    worst
}

fn thesis_52() -> (Vec<f64>, PathLimits<'static>) {
    let pts = vec![
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    (
        pts,
        PathLimits::Norm(Limits::new(259.0, 890.0, 8900.0).unwrap()),
    )
}

#[test]
fn thesis_5_2_path_is_faster_blended() {
    let (pts, lim) = thesis_52();
    let mut blended_slots = [WaypointPlan::default(); 5];
    let mut stop_slots = [WaypointPlan::default(); 5];
    for shape in Shape::ALL {
        let opts = PathOptions {
            tightness: 10.0,
            shape,
            ..Default::default()
        };
        let blended = plan_path(&pts, 2, &lim, &opts, &mut blended_slots).unwrap();
        check_path(&blended, &pts, &lim, shape, 400);
        let stop = plan_path(
            &pts,
            2,
            &lim,
            &PathOptions {
                tightness: 0.0,
                ..opts
            },
            &mut stop_slots,
        )
        .unwrap();
        check_path(&stop, &pts, &lim, shape, 400);
        assert!(blended.duration() < stop.duration(), "{shape:?}");
        let blends = |p: &Path| p.pieces().filter(|x| x.kind == PieceKind::Blend).count();
        // Every shape keeps the thesis's three blends at ε = 10 (each
        // corner, taken alone at its best tightness, blends faster than it
        // stops).
        assert_eq!((blends(&blended), blends(&stop)), (3, 0));
        for i in 1..4 {
            let w = blended.waypoint(i).unwrap();
            assert_eq!(w.effective_tightness(), 10.0);
            assert!(w.speed() > 0.0);
            assert_eq!(w.corner(), CornerChoice::Blend);
            assert_eq!(stop.waypoint(i).unwrap().speed(), 0.0);
            assert_eq!(stop.waypoint(i).unwrap().corner(), CornerChoice::Stop);
        }
        println!(
            "thesis 5.2 {:>13}: tightness 10 {:.6} s, tightness 0 {:.6} s ({:.1} % faster)",
            shape.name(),
            blended.duration(),
            stop.duration(),
            100.0 * (1.0 - blended.duration() / stop.duration())
        );
    }
}

#[test]
fn collinear_does_not_stop_and_reversal_does() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut slots = [WaypointPlan::default(); 3];
    let opts = PathOptions {
        tightness: 0.2,
        ..Default::default()
    };
    let pts = [0.0, 0.0, 1.0, 0.0, 3.0, 0.0];
    let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
    assert_eq!(
        path.waypoint(1).unwrap().speed(),
        Shape::Sine.usable_max_velocity(&Limits::new(1.0, 2.0, 10.0).unwrap())
    );
    check_path(&path, &pts, &lim, Shape::Sine, 300);
    let pts = [0.0, 0.0, 1.0, 0.0, 0.5, 0.0];
    let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
    assert_eq!(path.waypoint(1).unwrap().speed(), 0.0);
    assert_eq!(path.waypoint(1).unwrap().effective_tightness(), 0.0);
    check_path(&path, &pts, &lim, Shape::Sine, 300);
    // Nearly reversed (1e-9 rad off) still blends, within its tightness.
    let pts = [0.0, 0.0, 1.0, 0.0, 0.0, 1e-9];
    let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
    assert!(path.waypoint(1).unwrap().effective_tightness() > 0.0);
    check_path(&path, &pts, &lim, Shape::Sine, 300);
}

#[test]
fn tightness_is_clamped_to_half_the_shorter_line() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut slots = [WaypointPlan::default(); 4];
    let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 0.1, 2.0, 0.1];
    let path = plan_path(
        &pts,
        2,
        &lim,
        &PathOptions {
            tightness: 1.0,
            ..Default::default()
        },
        &mut slots,
    )
    .unwrap();
    assert_eq!(path.waypoint(1).unwrap().effective_tightness(), 0.05);
    assert_eq!(path.waypoint(2).unwrap().effective_tightness(), 0.05);
    check_path(&path, &pts, &lim, Shape::Sine, 300);
}

#[test]
fn bad_inputs_name_the_index() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut slots = [WaypointPlan::default(); 4];
    let o = PathOptions::default();
    let e = |pts: &[f64], d, o: &PathOptions, slots: &mut [WaypointPlan]| {
        plan_path(pts, d, &lim, o, slots).err()
    };
    assert_eq!(
        e(&[0.0, 0.0, 1.0, 1.0, 1.0, 1.0], 2, &o, &mut slots),
        Some(Error::RepeatedWaypoint { index: 2 })
    );
    assert_eq!(
        e(&[0.0, 0.0], 2, &o, &mut slots),
        Some(Error::TooFewWaypoints { count: 1 })
    );
    assert!(matches!(
        e(&[0.0, 0.0, f64::NAN, 1.0], 2, &o, &mut slots),
        Some(Error::NotFiniteAt {
            field: Field::Waypoint,
            index: 1,
            value,
        }) if value.is_nan()
    ));
    let t = [0.0, -1.0, 0.0];
    let o2 = PathOptions {
        tightness_per_waypoint: Some(&t),
        ..o
    };
    assert_eq!(
        e(&[0.0, 1.0, 2.0], 1, &o2, &mut slots),
        Some(Error::OutOfDomainAt {
            field: Field::Tightness,
            index: 1,
            value: -1.0
        })
    );
    assert_eq!(
        e(&[0.0, 1.0, 2.0, 3.0, 4.0], 1, &o, &mut slots),
        Some(Error::WrongLength {
            field: Field::Storage,
            expected: 5,
            actual: 4
        })
    );
    let (v, a, j) = ([1.0, 1.0], [1.0, 1.0], [1.0]);
    assert!(matches!(
        AxisLimits::new(&v, &a, &j),
        Err(Error::WrongLength {
            field: Field::AxisMaxJerk,
            ..
        })
    ));
    let (v, a, j) = ([1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]);
    let ax = PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
    assert!(matches!(
        plan_path(&[0.0, 0.0, 1.0, 1.0], 2, &ax, &o, &mut slots),
        Err(Error::WrongLength { .. })
    ));
}

/// Log-uniform in [lo, hi].
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

#[derive(Debug, Clone)]
struct RandomPath {
    dim: usize,
    pts: Vec<f64>,
    tight: Vec<f64>,
    speeds: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
    per_axis: bool,
    shape: Shape,
}

fn random_path() -> impl Strategy<Value = RandomPath> {
    (
        prop::sample::select(vec![2usize, 3, 6, 7]),
        2usize..9,
        log_uniform(1e-2, 1e2),
        any::<bool>(),
        0usize..3,
    )
        .prop_flat_map(|(dim, n, scale, per_axis, shape)| {
            let shape = Shape::ALL[shape];
            (
                prop::collection::vec(-1.0f64..1.0, n * dim),
                // Tightness: exact 0 on purpose, otherwise up to the scale.
                prop::collection::vec(prop_oneof![Just(0.0), 0.0..scale], n),
                prop::collection::vec(prop_oneof![Just(f64::INFINITY), 0.0..2.0 * scale], n),
                prop::collection::vec(log_uniform(0.1, 10.0), dim),
                prop::collection::vec(log_uniform(0.1, 10.0), dim),
                prop::collection::vec(log_uniform(0.1, 10.0), dim),
            )
                .prop_map(move |(pts, tight, speeds, v, a, j)| RandomPath {
                    dim,
                    pts: pts.iter().map(|x| x * scale).collect(),
                    tight,
                    speeds,
                    v: v.iter().map(|x| x * scale).collect(),
                    a: a.iter().map(|x| x * scale * 5.0).collect(),
                    j: j.iter().map(|x| x * scale * 50.0).collect(),
                    per_axis,
                    shape,
                })
        })
}

/// The seed of this file's proptests: `JERKPLAN_SEED` (a `u64`), or a
/// fixed default, so that every run (CI's too) meets the same cases; a long
/// local run sets `JERKPLAN_PATH_CASES` for more of them and `JERKPLAN_SEED` for others.
fn seed() -> u64 {
    std::env::var("JERKPLAN_SEED")
        .ok()
        .and_then(|s| s.trim().replace('_', "").parse().ok())
        .unwrap_or(0x7061_7468_7321)
}

fn cases(default: u32) -> u32 {
    std::env::var("JERKPLAN_PATH_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(3000), rng_seed: proptest::test_runner::RngSeed::Fixed(seed()), ..ProptestConfig::default() })]

    /// Random 2-, 3-, 6- and 7-D paths, both limit kinds, all shapes, random
    /// tightness including 0 and random speed requests.
    #[test]
    fn random_paths_keep_every_promise(r in random_path()) {
        let axes = AxisLimits::new(&r.v, &r.a, &r.j).unwrap();
        let lim = if r.per_axis {
            PathLimits::PerAxis(axes)
        } else {
            PathLimits::Norm(Limits::new(r.v[0], r.a[0], r.j[0]).unwrap())
        };
        let n = r.pts.len() / r.dim;
        let opts = PathOptions {
            tightness: 0.0,
            tightness_per_waypoint: Some(&r.tight),
            speeds: Some(&r.speeds),
            shape: r.shape,
        };
        let mut slots = vec![WaypointPlan::default(); n];
        let path = match plan_path(&r.pts, r.dim, &lim, &opts, &mut slots) {
            Ok(p) => p,
            // Shrinking can make neighbours equal: that must be the error.
            Err(Error::RepeatedWaypoint { index }) => {
                prop_assert_eq!(&r.pts[(index - 1) * r.dim..index * r.dim], &r.pts[index * r.dim..(index + 1) * r.dim]);
                return Ok(());
            }
            Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
        };
        check_path(&path, &r.pts, &lim, r.shape, 64);
        for i in 1..n - 1 {
            let w = path.waypoint(i).unwrap();
            prop_assert!(w.effective_tightness() <= r.tight[i]);
            prop_assert!(w.speed() <= r.speeds[i]);
        }
    }
}

mod orientation {
    use super::*;
    use jerkplan::orientation::{multiply, Orientations, RotationPlan};
    use jerkplan::path::plan_path_oriented;

    fn random_unit(seed: &[f64]) -> [f64; 4] {
        let n = seed.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-12);
        [seed[0] / n, seed[1] / n, seed[2] / n, seed[3] / n]
    }

    fn dot(a: &[f64; 4], b: &[f64]) -> f64 {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: cases(500), rng_seed: proptest::test_runner::RngSeed::Fixed(seed()), ..ProptestConfig::default() })]

        /// Angular limits, unit norm, continuity, the way-point orientations
        /// reached when the translation passes them, and dq/dt = ½ ω ⊗ q.
        #[test]
        fn rotations_keep_limits_and_arrive_with_the_translation(
            n in 2usize..7,
            pts in prop::collection::vec(-1.0f64..1.0, 21),
            quats in prop::collection::vec(-1.0f64..1.0, 28),
            ang in (log_uniform(0.1, 10.0), log_uniform(0.1, 10.0), log_uniform(0.1, 100.0)),
            tight in 0.0f64..0.3,
            shape in 0usize..3,
        ) {
            let shape = Shape::ALL[shape];
            let pts = &pts[..3 * n];
            let q: Vec<f64> = quats.chunks(4).take(n).flat_map(random_unit).collect();
            let alim = Limits::new(ang.0, ang.1, ang.2).unwrap();
            let o = Orientations { quaternions: &q, limits: alim };
            let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
            let opts = PathOptions { tightness: tight, shape, ..Default::default() };
            let mut slots = vec![WaypointPlan::default(); n];
            let mut rots = vec![RotationPlan::default(); n];
            let path = match plan_path_oriented(pts, 3, &lim, &opts, &o, &mut slots, &mut rots) {
                Ok(p) => p,
                Err(Error::RepeatedWaypoint { index }) => {
                    prop_assert_eq!(&pts[(index - 1) * 3..index * 3], &pts[index * 3..(index + 1) * 3]);
                    return Ok(());
                }
                Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
            };
            check_path(&path, pts, &lim, shape, 32);
            let t_end = path.duration();
            let m = 2000;
            let mut prev = path.orientation_at(0.0).unwrap();
            prop_assert!((dot(&prev.q, &q[..4]).abs() - 1.0).abs() < 1e-12);
            let tol = 1.0 + LIMIT_RELATIVE;
            for k in 1..=m {
                let t = t_end * k as f64 / m as f64;
                let s = path.orientation_at(t).unwrap();
                let nq = s.q.iter().map(|x| x * x).sum::<f64>().sqrt();
                prop_assert!((nq - 1.0).abs() < 1e-12);
                prop_assert!(norm(&s.w) <= alim.max_velocity() * tol, "omega {}", norm(&s.w));
                prop_assert!(norm(&s.dw) <= alim.max_acceleration() * tol);
                prop_assert!(norm(&s.ddw) <= alim.max_jerk() * tol);
                // Continuity of q between samples: |Δq| ≤ |ω|max·dt/2 (+ slack).
                let dq: f64 = s.q.iter().zip(&prev.q).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt();
                prop_assert!(dq <= 0.5 * alim.max_velocity() * t_end / m as f64 * 1.01 + 1e-12, "q jumps by {dq}");
                prev = s;
            }
            // Each way point's orientation is reached when the translation
            // passes it (mid-blend or stop), at rest.
            for i in 1..n {
                let w = path.waypoint(i).unwrap();
                let pass = path.pieces().find(|p| p.waypoint == i).map(|p| {
                    if p.kind == PieceKind::Blend { 0.5 * (p.start + p.end) } else { p.start }
                }).unwrap_or(t_end);
                let s = path.orientation_at(pass).unwrap();
                prop_assert!((dot(&s.q, &q[4 * i..4 * i + 4]).abs() - 1.0).abs() < 1e-9,
                    "way point {i} not reached at {pass} (eps {})", w.effective_tightness());
                prop_assert!(norm(&s.w) < 1e-6 * alim.max_velocity());
            }
            // dq/dt = ½ ω ⊗ q (world-frame ω), by central differences.
            for k in 1..50 {
                let t = t_end * k as f64 / 50.0;
                let h = 1e-6 * t_end;
                let (a, b, c) = (path.orientation_at(t - h).unwrap(), path.orientation_at(t + h).unwrap(), path.orientation_at(t).unwrap());
                let expect = multiply(&[0.0, 0.5 * c.w[0], 0.5 * c.w[1], 0.5 * c.w[2]], &c.q);
                for ((qb, qa), e) in b.q.iter().zip(&a.q).zip(&expect) {
                    let fd = (qb - qa) / (2.0 * h);
                    prop_assert!((fd - e).abs() <= 1e-4 * alim.max_velocity() + 1e-3 * alim.max_acceleration() * h,
                        "dq/dt {fd} vs {e}");
                }
            }
        }
    }

    #[test]
    fn slow_rotation_slows_the_translation() {
        // Half a turn about z over 0.1 m with slow angular limits: the
        // translation must wait for the rotation.
        let pts = [0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.1, 0.1, 0.0];
        let q = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let alim = Limits::new(0.5, 1.0, 5.0).unwrap();
        let o = Orientations {
            quaternions: &q,
            limits: alim,
        };
        let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
        let opts = PathOptions {
            tightness: 0.02,
            ..Default::default()
        };
        let (mut s1, mut r1) = (
            vec![WaypointPlan::default(); 3],
            vec![RotationPlan::default(); 3],
        );
        let mut s2 = vec![WaypointPlan::default(); 3];
        let with = plan_path_oriented(&pts, 3, &lim, &opts, &o, &mut s1, &mut r1).unwrap();
        let without = plan_path(&pts, 3, &lim, &opts, &mut s2).unwrap();
        let rot = with.rotation(0).unwrap().min_duration();
        assert!(rot > without.duration());
        // Section 0 now stops at way point 1 and takes exactly the rotation's time.
        assert_eq!(with.waypoint(1).unwrap().speed(), 0.0);
        let line0 = with.pieces().next().unwrap();
        assert!((line0.end - line0.start - rot).abs() < 1e-12 * rot);
        check_path(&with, &pts, &lim, Shape::Sine, 200);
    }
}

#[test]
fn from_parts_rebuilds_the_same_path() {
    let (pts, lim) = thesis_52();
    let mut slots = vec![WaypointPlan::default(); 5];
    let opts = PathOptions {
        tightness: 10.0,
        ..Default::default()
    };
    let (t_end, mid) = {
        let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
        (path.duration(), eval(&path, 1.3).p)
    };
    let again = Path::from_parts(&pts, 2, &slots, None).unwrap();
    assert_eq!(again.duration(), t_end);
    assert_eq!(eval(&again, 1.3).p, mid);
    assert!(Path::from_parts(&pts[..8], 2, &slots, None).is_err());
}

#[test]
fn collinear_passes_through_even_at_tightness_zero_and_tiny_speeds_stop() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut slots = [WaypointPlan::default(); 3];
    let pts = [0.0, 1.0, 3.0];
    let path = plan_path(
        &pts,
        1,
        &lim,
        &PathOptions {
            shape: Shape::Smooth,
            ..Default::default()
        },
        &mut slots,
    )
    .unwrap();
    assert_eq!(path.waypoint(1).unwrap().speed(), 1.0);
    assert_eq!(
        path.pieces().filter(|p| p.kind == PieceKind::Blend).count(),
        0
    );
    check_path(&path, &pts, &lim, Shape::Smooth, 200);
    // A subnormal speed request is a stop, not an overflow.
    let speeds = [f64::INFINITY, 5e-324, f64::INFINITY];
    let pts2 = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    let mut slots = [WaypointPlan::default(); 3];
    let opts = PathOptions {
        tightness: 0.1,
        speeds: Some(&speeds),
        ..Default::default()
    };
    let path = plan_path(&pts2, 2, &lim, &opts, &mut slots).unwrap();
    assert_eq!(path.waypoint(1).unwrap().speed(), 0.0);
    check_path(&path, &pts2, &lim, Shape::Sine, 200);
}

#[test]
fn collinear_pass_through_a_tiny_line() {
    // Found by the Python binding's random paths: a 1e-151 line between
    // collinear way points, passed at speed, asked for a speed bump below
    // an ulp of that speed (its quintic overflowed: OutOfRange).
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let pts = [1.0, 1e-151, 0.0, -1.0];
    for shape in Shape::ALL {
        let mut slots = [WaypointPlan::default(); 4];
        let opts = PathOptions {
            shape,
            ..Default::default()
        };
        let path = plan_path(&pts, 1, &lim, &opts, &mut slots).unwrap();
        assert!(path.waypoint(1).unwrap().speed() > 0.0);
        check_path(&path, &pts, &lim, shape, 100);
    }
}

// ---- Issue 10, item 1: never slower than stopping, and monotone ----------

/// Round-off allowed on "not longer" comparisons of two path durations:
/// the two plans differ in how their lines are cut, so their sums of piece
/// durations agree to a few ulps of the total at best.
const DURATION_ROUND_OFF: f64 = 1e-12;

fn duration_of(pts: &[f64], dim: usize, lim: &PathLimits, shape: Shape, tightness: f64) -> f64 {
    let mut slots = vec![WaypointPlan::default(); pts.len() / dim];
    let opts = PathOptions {
        tightness,
        shape,
        ..Default::default()
    };
    plan_path(pts, dim, lim, &opts, &mut slots)
        .unwrap()
        .duration()
}

/// The thesis §5.2 path at tightness 0..30 in steps of 0.5, every shape:
/// never slower than stopping at every way point and not longer for a
/// larger tightness. Prints the sweep (`--nocapture`).
#[test]
fn thesis_5_2_sweep_is_monotone_and_never_slower_than_stopping() {
    let (pts, lim) = thesis_52();
    let sweep: Vec<f64> = (0..=60).map(|k| 0.5 * k as f64).collect();
    let mut failures = Vec::new();
    for shape in Shape::ALL {
        let stop = duration_of(&pts, 2, &lim, shape, 0.0);
        let mut prev = f64::INFINITY;
        let mut line = String::new();
        for &t in &sweep {
            let mut slots = [WaypointPlan::default(); 5];
            let opts = PathOptions {
                tightness: t,
                shape,
                ..Default::default()
            };
            let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
            check_path(&path, &pts, &lim, shape, 100);
            let d = path.duration();
            if d > stop * (1.0 + DURATION_ROUND_OFF) {
                failures.push(format!("{shape:?} t={t}: {d} > stop {stop}"));
            }
            if d > prev * (1.0 + DURATION_ROUND_OFF) {
                failures.push(format!("{shape:?} t={t}: {d} > {prev}"));
            }
            prev = d;
            let c: String = (1..4)
                .map(|i| {
                    let w = path.waypoint(i).unwrap();
                    format!("{}{:.3}", &w.corner().name()[..1], w.effective_tightness())
                })
                .collect::<Vec<_>>()
                .join(",");
            if t == t.floor() && (t as u32) % 2 == 0 {
                line += &format!("\n  t={t:>4}: {d:.4} s [{c}]");
            }
        }
        println!("thesis 5.2 {} (stop {stop:.4} s):{line}", shape.name());
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(1000), rng_seed: proptest::test_runner::RngSeed::Fixed(seed()), ..ProptestConfig::default() })]

    /// Random 2-D..7-D paths (norm and per-axis limits), for every shape,
    /// at two tightnesses `t1 < t2`: neither is slower than stopping at
    /// every way point (guaranteed by construction, to
    /// [`DURATION_ROUND_OFF`]), the larger is not longer than the smaller
    /// by more than [`MONOTONE_BOUND`] (measured: see
    /// `larger_tightness_is_never_longer_measured`), every way point's
    /// choice is reported as what it is, and every plan keeps every
    /// design §7 promise.
    #[test]
    fn tightness_is_never_slower_than_stopping(
        r in random_path(),
        dim in 2usize..8,
        t in (0.0f64..1.0, 0.0f64..1.0),
    ) {
        // Re-cut the random coordinates to any dimension 2..7.
        let n = r.pts.len() / dim;
        prop_assume!(n >= 2);
        let pts = &r.pts[..n * dim];
        let extent = pts.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let (t1, t2) = (t.0.min(t.1) * extent, t.0.max(t.1) * extent);
        let v: Vec<f64> = (0..dim).map(|k| r.v[k % r.v.len()]).collect();
        let a: Vec<f64> = (0..dim).map(|k| r.a[k % r.a.len()]).collect();
        let j: Vec<f64> = (0..dim).map(|k| r.j[k % r.j.len()]).collect();
        let axes = AxisLimits::new(&v, &a, &j).unwrap();
        let lim = if r.per_axis {
            PathLimits::PerAxis(axes)
        } else {
            PathLimits::Norm(Limits::new(v[0], a[0], j[0]).unwrap())
        };
        for shape in Shape::ALL {
            let mut durations = [0.0; 3];
            for (d, tight) in durations.iter_mut().zip([0.0, t1, t2]) {
                let mut slots = vec![WaypointPlan::default(); n];
                let opts = PathOptions { tightness: tight, shape, ..Default::default() };
                let path = match plan_path(pts, dim, &lim, &opts, &mut slots) {
                    Ok(p) => p,
                    Err(Error::RepeatedWaypoint { .. }) => return Ok(()),
                    Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
                };
                check_path(&path, pts, &lim, shape, 16);
                for i in 0..n {
                    let w = path.waypoint(i).unwrap();
                    let expect = if w.effective_tightness() > 0.0 {
                        CornerChoice::Blend
                    } else if w.speed() > 0.0 {
                        CornerChoice::Pass
                    } else {
                        CornerChoice::Stop
                    };
                    prop_assert_eq!(w.corner(), expect);
                }
                *d = path.duration();
            }
            let [stop, d1, d2] = durations;
            let slack = 1.0 + DURATION_ROUND_OFF;
            prop_assert!(d1 <= stop * slack, "{shape:?} t1 = {t1}: {d1} > stop {stop}");
            prop_assert!(d2 <= stop * slack, "{shape:?} t2 = {t2}: {d2} > stop {stop}");
            prop_assert!(d2 <= d1 * MONOTONE_BOUND, "{shape:?} {t1} < {t2}: {d1} < {d2}");
        }
    }
}

/// The most a larger tightness has been measured to lengthen a path:
/// `larger_tightness_is_never_longer_measured` found 1.0012 at worst over
/// 100,000 seeded pairs (3 of them longer at all).
const MONOTONE_BOUND: f64 = 1.002;

/// Monotonicity in the tightness, measured over seeded random 2-D..7-D
/// paths (3..8 way points, both limit kinds, all shapes, tightness pairs
/// `t1 < t2` up to the extent). Each corner's choice (blend or stop) does
/// not depend on the request and a blend's largest tightness grows with
/// it, so the speeds the look-ahead may choose only grow; but corners
/// share lines and a higher speed is not always a shorter time, so the
/// path's duration is monotone by measurement, not by construction.
/// Asserts the measured bounds (at most one pair in 10,000 longer at `t2`,
/// by at most [`MONOTONE_BOUND`]) and prints them. `JERKPLAN_PATH_CASES`
/// sets the number of pairs (default 20,000).
#[test]
fn larger_tightness_is_never_longer_measured() {
    struct Rng(u64);
    impl Rng {
        fn unit(&mut self) -> f64 {
            // xorshift64: reproducible without a dependency.
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    let (mut longer, mut worst, mut total) = (0usize, 1.0f64, 0usize);
    for _ in 0..cases(20_000) {
        let dim = 2 + (r.unit() * 6.0) as usize;
        let n = 3 + (r.unit() * 6.0) as usize;
        let pts: Vec<f64> = (0..n * dim).map(|_| 2.0 * r.unit() - 1.0).collect();
        let per_axis = r.unit() < 0.5;
        let shape = Shape::ALL[(r.unit() * 3.0) as usize];
        let log = |r: &mut Rng| 10f64.powf(2.0 * r.unit() - 1.0);
        let v: Vec<f64> = (0..dim).map(|_| log(&mut r)).collect();
        let a: Vec<f64> = (0..dim).map(|_| 5.0 * log(&mut r)).collect();
        let j: Vec<f64> = (0..dim).map(|_| 50.0 * log(&mut r)).collect();
        let axes = AxisLimits::new(&v, &a, &j).unwrap();
        let lim = if per_axis {
            PathLimits::PerAxis(axes)
        } else {
            PathLimits::Norm(Limits::new(v[0], a[0], j[0]).unwrap())
        };
        let (x, y) = (r.unit(), r.unit());
        let d1 = duration_of(&pts, dim, &lim, shape, x.min(y));
        let d2 = duration_of(&pts, dim, &lim, shape, x.max(y));
        let stop = duration_of(&pts, dim, &lim, shape, 0.0);
        assert!(d1.max(d2) <= stop * (1.0 + DURATION_ROUND_OFF));
        total += 1;
        if d2 > d1 * (1.0 + DURATION_ROUND_OFF) {
            longer += 1;
            worst = worst.max(d2 / d1);
        }
    }
    println!(
        "tightness pairs {total}: {longer} longer at the larger tightness, worst ratio {worst:.6}"
    );
    assert!(longer as f64 <= 1e-4 * total as f64, "{longer} of {total}");
    assert!(worst <= MONOTONE_BOUND, "worst ratio {worst}");
}

// ---- Issue 10, item 3 (part): collinear chains as one segment ------------

/// `m + 1` points evenly along the line from `a` to `b`.
fn line_points(a: &[f64], b: &[f64], m: usize) -> Vec<f64> {
    (0..=m)
        .flat_map(|k| {
            let s = k as f64 / m as f64;
            a.iter().zip(b).map(move |(x, y)| x + s * (y - x))
        })
        .collect()
}

/// A straight line given as 1,001 collinear points runs within 1.001× of
/// the same line as one segment (it was 5× slower when each of its 1,000
/// lines started and ended at zero acceleration), ends exactly, keeps the
/// limits (norm and per axis), and passes every way point on time: the
/// pieces meet at the way points.
#[test]
fn a_line_of_1001_collinear_points_runs_as_one_segment() {
    let (a, b) = ([0.25, -1.0, 0.5], [1.25, 1.0, 2.5]);
    let pts = line_points(&a, &b, 1000);
    let (v, acc, j) = ([1.0, 0.7, 2.0], [2.0, 1.5, 4.0], [10.0, 8.0, 30.0]);
    let in_norm = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let per_axis = PathLimits::PerAxis(AxisLimits::new(&v, &acc, &j).unwrap());
    for lim in [in_norm, per_axis] {
        for shape in Shape::ALL {
            let one = duration_of(&line_points(&a, &b, 1), 3, &lim, shape, 0.0);
            let mut slots = vec![WaypointPlan::default(); 1001];
            let opts = PathOptions {
                tightness: 0.1,
                shape,
                ..Default::default()
            };
            let path = plan_path(&pts, 3, &lim, &opts, &mut slots).unwrap();
            let ratio = path.duration() / one;
            println!(
                "1,001-point line {:>13} {}: {:.6} s against {:.6} s as one segment ({ratio:.8})",
                shape.name(),
                if matches!(lim, PathLimits::Norm(_)) {
                    "norm"
                } else {
                    "per-axis"
                },
                path.duration(),
                one
            );
            assert!(ratio <= 1.001, "{shape:?}: {ratio}");
            assert!(
                ratio >= 1.0 - 1e-9,
                "{shape:?}: faster than one segment? {ratio}"
            );
            for i in 1..1000 {
                let w = path.waypoint(i).unwrap();
                assert_eq!(w.corner(), CornerChoice::Pass);
                assert!(w.speed() > 0.0);
            }
            check_path(&path, &pts, &lim, shape, 4);
            // Each interior way point is where the path is when its piece
            // starts (its pass time).
            let pieces: Vec<_> = path.pieces().collect();
            assert_eq!(pieces.len(), 1000);
            for pc in &pieces[1..] {
                let e = eval(&path, pc.start);
                let q = &pts[pc.waypoint * 3..pc.waypoint * 3 + 3];
                let miss = norm(&e.p.iter().zip(q).map(|(x, y)| x - y).collect::<Vec<_>>());
                assert!(
                    miss <= 1e-12 * 3.0,
                    "way point {} missed by {miss}",
                    pc.waypoint
                );
            }
        }
    }
}

/// Requested speeds inside a collinear chain: a request below the line's
/// limit splits the chain there (the two parts meet at that speed and zero
/// acceleration, as before); without one, the chain is one segment. The
/// speed passing each way point never exceeds its request.
#[test]
fn requested_speeds_inside_a_collinear_chain_are_honoured() {
    let (a, b) = ([0.0, 0.0], [4.0, 3.0]);
    let pts = line_points(&a, &b, 10);
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut speeds = vec![f64::INFINITY; 11];
    speeds[4] = 0.3;
    speeds[7] = 5.0; // above vmax: no request, the chain goes on
    for shape in Shape::ALL {
        let mut slots = vec![WaypointPlan::default(); 11];
        let opts = PathOptions {
            speeds: Some(&speeds),
            shape,
            ..Default::default()
        };
        let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
        check_path(&path, &pts, &lim, shape, 16);
        for (i, request) in speeds.iter().enumerate().take(10).skip(1) {
            let w = path.waypoint(i).unwrap();
            assert!(w.speed() <= request * (1.0 + 1e-12), "{i}: {}", w.speed());
            assert_eq!(w.corner(), CornerChoice::Pass);
        }
        assert!((path.waypoint(4).unwrap().speed() - 0.3).abs() <= 1e-12);
        let free = duration_of(&pts, 2, &lim, shape, 0.0);
        assert!(path.duration() > free);
    }
}
