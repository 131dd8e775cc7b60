//! Seeded random requests of every magnitude against their limits (design
//! §7, §10, §14): moves from 5e-324 (the smallest subnormal) to 1e300 per
//! axis, at rest or with start and end speeds of the move's own scale,
//! under limits of order one.
//! Each is planned by `plan_motion` (every sync, the same or per-axis
//! limits), `plan_segment_from` (per axis) and as a tube path's line
//! (`plan_tube` over two way points): exact ends, limits hard (every
//! piece's analytic extrema), never refused. A move of 1e-30 at limits of
//! 2 was refused by `plan_motion` (`OutOfRange`) before the reversal
//! quartic's roots far below its interval were isolated in their own units
//! (design §8). Moves of 1e-315 and below (at rest), and of 1e-162 and
//! below from speeds of their own scale, were refused by `plan_motion`,
//! and the latter by `plan_segment_from` too, before tiny requests were
//! solved rescaled (design §8, "Tiny requests"); the speeds were drawn as
//! `(D²·jmax)^(1/3)`, whose `D²` underflowed below 1e-154, so no moving
//! request below that was drawn.
//!
//! Count and seed from the environment: `JERKPLAN_CASES` (default 2,000
//! in a release build, 200 in a debug build) and `JERKPLAN_SEED` (default
//! fixed, so every run meets the same requests):
//!
//! ```text
//! cargo test --release -p jerkplan --test magnitudes -- --nocapture
//! JERKPLAN_CASES=100000 JERKPLAN_SEED=7 cargo test --release -p jerkplan --test magnitudes
//! ```

use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Sync, Target};
use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::tolerance::{LIMIT_RELATIVE, POSITION_GRID_SLACK};
use jerkplan::tube::{plan_tube, TubePiece};
use jerkplan::{plan_segment_from, Limits, Segment, Shape, State};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::cell::Cell;

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name)
        .ok()
        .and_then(|s| s.trim().replace('_', "").parse().ok())
}

fn runner(salt: u8) -> TestRunner {
    let default = if cfg!(debug_assertions) { 200 } else { 2_000 };
    let seed = env_u64("JERKPLAN_SEED").unwrap_or(0x6d61_676e_6974_7564);
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    bytes[8] = salt;
    let config = Config {
        cases: env_u64("JERKPLAN_CASES").map_or(default, |n| n as u32),
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &bytes))
}

/// One axis: its limits, start, target, and end speeds.
#[derive(Clone, Debug)]
struct Axis {
    lim: Limits,
    p1: f64,
    p2: f64,
    v1: f64,
    v2: f64,
}

/// An axis from draws in `[0, 1)`: limits log-uniform over a decade each
/// way (jerk over two), a displacement `±10^e`, `e` uniform in
/// `[exponent − 3, exponent]` (the axes of one request within three
/// decades of each other: a move of 1e-300 stretched to the duration of
/// one of 1e300 is a speed f64 does not hold), from a start of the same
/// magnitude; at rest or with speeds of the move's own scale,
/// `(D²·jmax)^(1/3)` (the peak speed a jerk-limited move of `D` reaches),
/// capped at the usable speed.
fn axis(u: &[f64; 8], exponent: f64, shape: Shape, moving: bool) -> Axis {
    let lim = Limits::new(
        10f64.powf(2.0 * u[0] - 1.0),
        10f64.powf(2.0 * u[1] - 1.0),
        10f64.powf(2.0 * u[2]),
    )
    .unwrap();
    // At least the smallest subnormal (5e-324): the lowest exponents draw it.
    let scale = 10f64.powf(exponent - 3.0 * u[3]).max(f64::from_bits(1));
    let d = if u[4] < 0.5 { -scale } else { scale };
    let p1 = scale * (2.0 * u[5] - 1.0);
    let speed = if moving {
        // |D|^(2/3)·jmax^(1/3): `D²` underflows below 1e-154.
        (d.abs().cbrt().powi(2) * lim.max_jerk().cbrt()).min(shape.usable_max_velocity(&lim))
    } else {
        0.0
    };
    Axis {
        lim,
        p1,
        p2: p1 + d,
        v1: speed * (2.0 * u[6] - 1.0),
        v2: speed * (2.0 * u[7] - 1.0),
    }
}

/// Every piece within its limits (analytic extrema) and the end exact.
fn check_segment(s: &Segment, lim: &Limits, p2: f64, v2: f64, what: &str) {
    let tol = 1.0 + LIMIT_RELATIVE;
    assert!(s.duration().is_finite(), "{what}");
    for q in s.pieces() {
        assert!(
            q.max_abs_velocity() <= lim.max_velocity() * tol,
            "{what}: v"
        );
        assert!(
            q.max_abs_acceleration() <= lim.max_acceleration() * tol,
            "{what}: a"
        );
        assert!(q.max_abs_jerk() <= lim.max_jerk() * tol, "{what}: j");
    }
    let end = s.at(s.duration());
    assert_eq!((end.p, end.v, end.a), (p2, v2, 0.0), "{what}: end");
}

fn draws(n: usize) -> impl Strategy<Value = Vec<[f64; 8]>> {
    prop::collection::vec(prop::array::uniform8(0.0..1.0f64), n)
}

#[test]
fn moves_of_every_magnitude_are_planned_per_axis_and_in_many_axes() {
    let (smallest, largest) = requests_are_planned(0, -297.0..300.0);
    assert!(smallest < 1e-250 && largest > 1e250);
}

/// Moves from 5e-324 to 1e-302 (the bottom of f64: subnormal moves, and
/// speeds of their scale, ~1e-216 to 1e-201); about one draw in six is the
/// smallest subnormal itself.
#[test]
fn subnormal_moves_are_planned_per_axis_and_in_many_axes() {
    let (smallest, _) = requests_are_planned(2, -326.0..-302.0);
    assert_eq!(smallest, f64::from_bits(1));
}

/// Random requests of exponent `exponents` (module docs) planned and
/// checked; the smallest and largest move drawn.
fn requests_are_planned(salt: u8, exponents: std::ops::Range<f64>) -> (f64, f64) {
    let planned = Cell::new(0u64);
    let (smallest, largest) = (Cell::new(f64::INFINITY), Cell::new(0.0f64));
    runner(salt)
        .run(
            &(
                draws(3),
                exponents,
                0usize..3,
                0usize..3,
                1usize..=3,
                any::<[bool; 2]>(),
            ),
            |(u, exponent, si, yi, n, [moving, same])| {
                let shape = Shape::ALL[si];
                let sync = Sync::ALL[yi];
                let axes: Vec<Axis> = u
                    .iter()
                    .take(n)
                    .map(|u| axis(u, exponent, shape, moving))
                    .collect();
                for (k, a) in axes.iter().enumerate() {
                    let start = State {
                        p: a.p1,
                        v: a.v1,
                        a: 0.0,
                        j: 0.0,
                    };
                    let what = format!("plan_segment_from, axis {k} of {axes:?}, {shape:?}");
                    let s = plan_segment_from(&start, a.p2, a.v2, &a.lim, shape)
                        .unwrap_or_else(|e| panic!("{e}: {what}"));
                    check_segment(&s, &a.lim, a.p2, a.v2, &what);
                    let d = (a.p2 - a.p1).abs();
                    smallest.set(smallest.get().min(d));
                    largest.set(largest.get().max(d));
                }
                // Many axes: per-axis limits, or every axis under axis 0's.
                let col = |f: fn(&Axis) -> f64| axes.iter().map(f).collect::<Vec<f64>>();
                let (p1, p2, v1, v2) = (col(|a| a.p1), col(|a| a.p2), col(|a| a.v1), col(|a| a.v2));
                let (vm, am, jm) = (
                    col(|a| a.lim.max_velocity()),
                    col(|a| a.lim.max_acceleration()),
                    col(|a| a.lim.max_jerk()),
                );
                let same = same
                    && axes.iter().all(|a| {
                        a.v1.abs() <= shape.usable_max_velocity(&axes[0].lim)
                            && a.v2.abs() <= axes[0].lim.max_velocity()
                    });
                // Under the same limits every axis is checked against axis 0's.
                let (vm, am, jm) = if same {
                    (vec![vm[0]; n], vec![am[0]; n], vec![jm[0]; n])
                } else {
                    (vm, am, jm)
                };
                let per_axis = AxisLimits::new(&vm, &am, &jm).unwrap();
                let limits = if same {
                    MotionLimits::Same(axes[0].lim)
                } else {
                    MotionLimits::PerAxis(per_axis)
                };
                let options = MotionOptions {
                    shape,
                    sync,
                    duration: None,
                };
                let target = Target::Position { p2: &p2, v2: &v2 };
                let what = format!("plan_motion {sync:?} {shape:?} {limits:?}: {axes:?}");
                let m = plan_motion(&p1, &v1, &[], &target, &limits, options)
                    .unwrap_or_else(|e| panic!("{e}: {what}"));
                assert!(m.duration().is_finite(), "{what}");
                for k in 0..n {
                    let t = m.axis_end(k).unwrap();
                    let e = m.axis_at(k, t).unwrap();
                    assert_eq!((e.p, e.v, e.a), (p2[k], v2[k], 0.0), "axis {k}: {what}");
                    assert_eq!(m.axis_at(k, 0.0).unwrap().p, p1[k], "axis {k}: {what}");
                }
                let tol = 1.0 + LIMIT_RELATIVE;
                if m.sync() != Sync::Phase {
                    for (k, seg) in m.profiles().enumerate() {
                        for q in seg.pieces() {
                            assert!(q.max_abs_velocity() <= vm[k] * tol, "axis {k} v: {what}");
                            assert!(
                                q.max_abs_acceleration() <= am[k] * tol,
                                "axis {k} a: {what}"
                            );
                            assert!(q.max_abs_jerk() <= jm[k] * tol, "axis {k} j: {what}");
                        }
                    }
                } else {
                    // One profile along the line: each axis is `u_k` of it.
                    let (mut p, mut v, mut a, mut j) =
                        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                    for i in 0..=256 {
                        m.at(
                            m.duration() * f64::from(i) / 256.0,
                            &mut p,
                            &mut v,
                            &mut a,
                            &mut j,
                        );
                        for k in 0..n {
                            assert!(
                                v[k].abs() <= vm[k] * tol
                                    && a[k].abs() <= am[k] * tol
                                    && j[k].abs() <= jm[k] * tol,
                                "axis {k}: {what}"
                            );
                        }
                    }
                }
                planned.set(planned.get() + 1);
                Ok(())
            },
        )
        .unwrap();
    let (smallest, largest) = (smallest.get(), largest.get());
    println!(
        "{} requests planned, moves from {smallest:e} to {largest:e}",
        planned.get()
    );
    (smallest, largest)
}

/// The longest tube lines drawn, 1e153: a tube path refuses a span whose
/// squared length overflows (above ~1.3e154, the README's refusals).
const TUBE_LONGEST_EXPONENT: f64 = 153.0;

/// A tube path's line (two way points, design §14: planned by
/// `plan_motion` along it), 1-D to 3-D, of every length from 5e-324 to
/// 1e153, norm or per-axis limits, tolerance a tenth of the length: the
/// dense checks of `tests/tube.rs` (exact ends at rest, limits, the tube).
#[test]
fn a_tube_line_of_every_length_is_planned() {
    let planned = Cell::new(0u64);
    let subnormal = Cell::new(0u64);
    runner(1)
        .run(
            &(
                draws(1),
                -326.0..TUBE_LONGEST_EXPONENT,
                prop::array::uniform3(-1.0..1.0f64),
                0usize..3,
                1usize..=3,
                any::<bool>(),
            ),
            |(u, exponent, dir, si, dim, norm)| {
                let shape = Shape::ALL[si];
                let a = axis(&u[0], exponent, shape, false);
                let len = (a.p2 - a.p1).abs();
                let mut w: Vec<f64> = dir[..dim].to_vec();
                let n = w.iter().map(|x| x * x).sum::<f64>().sqrt();
                prop_assume!(n > 1e-3);
                w.iter_mut().for_each(|x| *x /= n);
                let mut pts: Vec<f64> = w.iter().map(|x| a.p1 * x).collect();
                pts.extend(w.iter().map(|x| a.p1 * x + len * x));
                prop_assume!((0..dim).any(|k| pts[dim + k] != pts[k]));
                // The line as f64 holds it: its direction and length from the
                // points themselves (a subnormal `len·w` rounds each
                // coordinate to the grid of 5e-324), scaled by a power of two
                // so that squaring them does not underflow.
                let diff: Vec<f64> = (0..dim).map(|k| pts[dim + k] - pts[k]).collect();
                let e = diff
                    .iter()
                    .fold(0.0f64, |m, x| m.max(x.abs()))
                    .log2()
                    .floor() as i32;
                let up = |x: f64| x * 2f64.powi(-e / 2) * 2f64.powi(-e + e / 2);
                let n = diff.iter().map(|x| up(*x).powi(2)).sum::<f64>().sqrt();
                let w: Vec<f64> = diff.iter().map(|x| up(*x) / n).collect();
                // Below the normal range a position is on a grid of 5e-324:
                // the profile's extremes are known to `POSITION_GRID_SLACK`
                // (the planner's own bound, design §14), and a sample of
                // the line is off it by up to half a step per axis more.
                // Distances below in the scaled units of `up`.
                let grid = up(POSITION_GRID_SLACK + dim as f64 * f64::from_bits(1));
                let (vm, am, jm) = (
                    vec![a.lim.max_velocity(); dim],
                    vec![a.lim.max_acceleration(); dim],
                    vec![a.lim.max_jerk(); dim],
                );
                let lim = if norm {
                    PathLimits::Norm(a.lim)
                } else {
                    PathLimits::PerAxis(AxisLimits::new(&vm, &am, &jm).unwrap())
                };
                // At least one subnormal step (0.1 × 5e-324 rounds to 0).
                let tol = (0.1 * len).max(f64::from_bits(1));
                let mut storage = [TubePiece::default(); 3];
                let path = plan_tube(&pts, dim, &lim, shape, tol, &mut storage)
                    .unwrap_or_else(|e| panic!("{e}: {pts:?} {lim:?} {shape:?}"));
                assert_eq!(path.pieces().len(), 1);
                if len < f64::MIN_POSITIVE {
                    subnormal.set(subnormal.get() + 1);
                }
                // Exact ends at rest, limits by dense sampling, and the distance
                // to the line in units of its length (the shared checks square
                // coordinates, which underflow on a line of 1e-300).
                let t_end = path.duration();
                assert!(t_end.is_finite() && t_end > 0.0);
                let (mut p, mut v, mut a3, mut j) = (
                    vec![0.0; dim],
                    vec![0.0; dim],
                    vec![0.0; dim],
                    vec![0.0; dim],
                );
                for (t, end) in [(0.0, &pts[..dim]), (t_end, &pts[dim..])] {
                    path.at(t, &mut p, &mut v, &mut a3, &mut j);
                    assert_eq!(&p[..], end, "end at {t}: {pts:?}");
                    assert!(v.iter().chain(&a3).all(|x| *x == 0.0), "at rest at {t}");
                }
                let slack = 1.0 + LIMIT_RELATIVE;
                for i in 0..=1024 {
                    let t = t_end * f64::from(i) / 1024.0;
                    path.at(t, &mut p, &mut v, &mut a3, &mut j);
                    let off: Vec<f64> = (0..dim).map(|k| up(p[k] - pts[k])).collect();
                    let along: f64 = off.iter().zip(&w).map(|(x, y)| x * y).sum();
                    let across = off
                        .iter()
                        .zip(&w)
                        .map(|(x, y)| (x - along * y).powi(2))
                        .sum::<f64>()
                        .sqrt();
                    assert!(
                        across <= up(tol) * slack + grid
                            && (-up(tol) - grid..=n + up(tol) + grid).contains(&along),
                        "off the line at {t}: {across} across, {along} along: {pts:?}"
                    );
                    // Each component over the limit first: a speed of 1e-216
                    // squared underflows.
                    let rel =
                        |x: &[f64], l: f64| x.iter().map(|y| (y / l).powi(2)).sum::<f64>().sqrt();
                    match &lim {
                        PathLimits::Norm(l) => {
                            assert!(rel(&v, l.max_velocity()) <= slack, "v at {t}");
                            assert!(rel(&a3, l.max_acceleration()) <= slack, "a at {t}");
                            assert!(rel(&j, l.max_jerk()) <= slack, "j at {t}");
                        }
                        PathLimits::PerAxis(_) => {
                            for k in 0..dim {
                                assert!(v[k].abs() <= vm[k] * slack, "v{k} at {t}");
                                assert!(a3[k].abs() <= am[k] * slack, "a{k} at {t}");
                                assert!(j[k].abs() <= jm[k] * slack, "j{k} at {t}");
                            }
                        }
                    }
                }
                planned.set(planned.get() + 1);
                Ok(())
            },
        )
        .unwrap();
    println!(
        "{} tube lines planned, {} of them subnormal",
        planned.get(),
        subnormal.get()
    );
    assert!(subnormal.get() > 0);
}
