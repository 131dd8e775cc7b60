//! Seeded random invariants of many-axis motions (design §10, §7): hard
//! limits per axis by dense sampling, exact end states, every axis ending
//! at the same instant (to 1e-12 relative) under `Time` and `Phase`, over
//! every shape, sync, position and velocity control, 1 to 16 axes.
//!
//! Count and seed from the environment: `JERKPLAN_CASES` (default 4,000 in
//! a release build, 400 in a debug build) and `JERKPLAN_SEED`:
//!
//! ```text
//! cargo test --release -p jerkplan --test motion -- --nocapture
//! ```

use jerkplan::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target, MAX_AXES};
use jerkplan::path::AxisLimits;
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::cell::RefCell;

/// Dense samples over the motion, on top of every profile piece's analytic
/// extrema.
const DENSE: usize = 1024;

/// Every axis ends at the same instant to this (the issue's 1e-12).
const SAME_END_RELATIVE: f64 = 1e-12;

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name)
        .ok()
        .and_then(|s| s.trim().replace('_', "").parse().ok())
}

fn case_count() -> u32 {
    let default = if cfg!(debug_assertions) { 400 } else { 4_000 };
    env_u64("JERKPLAN_CASES").map_or(default, |n| n as u32)
}

/// One random request, owned.
#[derive(Clone, Debug)]
struct Request {
    p1: Vec<f64>,
    v1: Vec<f64>,
    a1: Vec<f64>,
    /// `None`: velocity control.
    p2: Option<Vec<f64>>,
    v2: Vec<f64>,
    vmax: Vec<f64>,
    amax: Vec<f64>,
    jmax: Vec<f64>,
    same_limits: bool,
    shape: Shape,
    sync: Sync,
    duration: Option<f64>,
}

/// `10^(lo + (hi − lo)·u)`.
fn log_uniform(u: f64, lo: f64, hi: f64) -> f64 {
    10f64.powf(lo + (hi - lo) * u)
}

/// A request from raw draws `u` (in `[0, 1)`) and selectors `s`: limits
/// per axis (or the same), starts inside the limits that need no brake
/// (`|v1| + a1²/(2 jmax)` below the shape's usable speed), exact zeros on
/// purpose; under `Phase`, a collinear request most of the time.
fn make(u: &[f64], s: &[u8]) -> Request {
    let mut next = {
        let mut i = 0;
        move || {
            i += 1;
            u[i % u.len()]
        }
    };
    let n = if s[0] % 8 == 0 {
        1 + (s[1] as usize) % MAX_AXES
    } else {
        1 + (s[1] as usize) % 7
    };
    let shape = Shape::ALL[s[2] as usize % 3];
    let sync = Sync::ALL[s[3] as usize % 3];
    let same_limits = s[4] % 3 == 0;
    let velocity = s[5] % 4 == 0;
    let mut r = Request {
        p1: vec![],
        v1: vec![],
        a1: vec![],
        p2: (!velocity).then(Vec::new),
        v2: vec![],
        vmax: vec![],
        amax: vec![],
        jmax: vec![],
        same_limits,
        shape,
        sync,
        duration: (s[6] % 4 == 0).then(|| 3.0 * next()),
    };
    let first = (
        log_uniform(next(), -1.0, 1.0),
        log_uniform(next(), -1.0, 1.0),
        log_uniform(next(), 0.0, 2.0),
    );
    for _ in 0..n {
        let (v, a, j) = if same_limits {
            first
        } else {
            (
                log_uniform(next(), -1.0, 1.0),
                log_uniform(next(), -1.0, 1.0),
                log_uniform(next(), 0.0, 2.0),
            )
        };
        r.vmax.push(v);
        r.amax.push(a);
        r.jmax.push(j);
    }
    let collinear = sync == Sync::Phase && s[7] % 4 != 0;
    let usable = |k: usize| {
        let l = Limits::new(r.vmax[k], r.amax[k], r.jmax[k]).unwrap();
        shape.usable_max_velocity(&l)
    };
    let pick = |x: f64, sel: u8, limit: f64| match sel % 5 {
        0 => 0.0,
        _ => limit * (2.0 * x - 1.0),
    };
    if collinear {
        // A direction, and scalar start and target states along it within
        // the limits projected on it.
        let mut dir: Vec<f64> = (0..n).map(|_| 2.0 * next() - 1.0).collect();
        if s[8] % 4 == 0 && n > 1 {
            dir[0] = 0.0;
        }
        let norm = dir.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
        dir.iter_mut().for_each(|x| *x /= norm);
        let along = |lim: &[f64]| {
            dir.iter()
                .zip(lim)
                .filter(|(d, _)| **d != 0.0)
                .map(|(d, l)| l / d.abs())
                .fold(f64::INFINITY, f64::min)
        };
        let (vl, al, jl) = (along(&r.vmax), along(&r.amax), along(&r.jmax));
        let vl = vl * shape.usable_max_velocity(&Limits::new(1.0, al / vl, jl / vl).unwrap());
        let ds = if s[9] % 5 == 0 {
            0.0
        } else {
            4.0 * next() - 2.0
        };
        let (w1, b1) = start_within(pick(next(), s[10], vl), pick(next(), s[11], al), vl, jl);
        let w2 = pick(next(), s[12], vl);
        let p0: Vec<f64> = (0..n).map(|_| 2.0 * next() - 1.0).collect();
        for k in 0..n {
            r.p1.push(p0[k]);
            r.v1.push(w1 * dir[k]);
            r.a1.push(b1 * dir[k]);
            r.v2.push(w2 * dir[k]);
            if let Some(p2) = r.p2.as_mut() {
                p2.push(p0[k] + ds * dir[k]);
            }
        }
    } else {
        for k in 0..n {
            let vu = usable(k);
            let (v1, a1) = start_within(
                pick(next(), s[10].wrapping_add(k as u8), vu),
                pick(next(), s[11].wrapping_add(k as u8), r.amax[k]),
                vu,
                r.jmax[k],
            );
            let p1 = 2.0 * next() - 1.0;
            r.p1.push(p1);
            r.v1.push(v1);
            r.a1.push(a1);
            r.v2.push(pick(next(), s[12].wrapping_add(k as u8), vu));
            let d = if s[9].wrapping_add(k as u8) % 5 == 0 {
                0.0
            } else {
                4.0 * next() - 2.0
            };
            if let Some(p2) = r.p2.as_mut() {
                p2.push(p1 + d);
            }
        }
    }
    r
}

/// `(v1, a1)` shrunk so that taking `a1` to zero at `jmax` stays within
/// `vmax`: no brake is needed, so the limits are hard from the start.
fn start_within(v1: f64, a1: f64, vmax: f64, jmax: f64) -> (f64, f64) {
    let overshoot = |v: f64, a: f64| (v + a * a.abs() / (2.0 * jmax)).abs();
    let (mut v, mut a) = (v1, a1);
    while overshoot(v, a) > vmax {
        v *= 0.5;
        a *= 0.5;
    }
    (v, a)
}

fn plan(r: &Request) -> Result<Motion, jerkplan::Error> {
    let target = match &r.p2 {
        Some(p2) => Target::Position { p2, v2: &r.v2 },
        None => Target::Velocity { v2: &r.v2 },
    };
    let options = MotionOptions {
        shape: r.shape,
        sync: r.sync,
        duration: r.duration,
    };
    if r.same_limits {
        let l = Limits::new(r.vmax[0], r.amax[0], r.jmax[0])?;
        plan_motion(
            &r.p1,
            &r.v1,
            &r.a1,
            &target,
            &MotionLimits::Same(l),
            options,
        )
    } else {
        let l = AxisLimits::new(&r.vmax, &r.amax, &r.jmax)?;
        plan_motion(
            &r.p1,
            &r.v1,
            &r.a1,
            &target,
            &MotionLimits::PerAxis(l),
            options,
        )
    }
}

#[derive(Default, Debug)]
struct Tally {
    cases: u64,
    by_sync: [u64; 3],
    phase_fell_back: u64,
    velocity: u64,
    axes_max: usize,
    worst_v: f64,
    worst_a: f64,
    worst_j: f64,
    worst_end_spread: f64,
}

fn check(r: &Request, tally: &mut Tally) {
    let m = plan(r).unwrap_or_else(|e| panic!("{e}: {r:?}"));
    let n = r.p1.len();
    assert_eq!(m.axes(), n);
    let t_end = m.duration();
    assert!(t_end.is_finite() && t_end >= 0.0, "{r:?}");
    tally.cases += 1;
    tally.by_sync[m.sync() as usize] += 1;
    tally.phase_fell_back += u64::from(r.sync == Sync::Phase && m.sync() != Sync::Phase);
    tally.velocity += u64::from(r.p2.is_none());
    tally.axes_max = tally.axes_max.max(n);
    if r.sync != Sync::Phase {
        assert_eq!(m.sync(), r.sync);
    }
    // The duration: at least every axis's minimum (Time) and the prescribed one.
    let slowest = m.axis_durations().iter().copied().fold(0.0, f64::max);
    if m.sync() == Sync::Time {
        assert!(t_end >= slowest, "{t_end} < {slowest}: {r:?}");
    }
    if let Some(d) = r.duration {
        assert!(t_end >= d, "{t_end} < prescribed {d}: {r:?}");
    }
    for k in 0..n {
        let end_k = m.axis_end(k).unwrap();
        if m.sync() != Sync::None {
            let spread = (end_k - t_end).abs() / t_end.max(f64::MIN_POSITIVE);
            tally.worst_end_spread = tally.worst_end_spread.max(spread);
            assert!(
                spread <= SAME_END_RELATIVE,
                "axis {k} ends at {end_k}, the motion at {t_end}: {r:?}"
            );
        } else {
            // Alone: its own minimum, or the next reachable at or above
            // the prescribed duration.
            let own = m.axis_durations()[k];
            assert!(end_k >= own * (1.0 - SAME_END_RELATIVE), "{r:?}");
        }
        // Exact ends: at the axis's own end, its target.
        let e = m.axis_at(k, end_k).unwrap();
        assert_eq!(e.v, r.v2[k], "axis {k} end velocity: {r:?}");
        assert_eq!(e.a, 0.0, "axis {k} end acceleration: {r:?}");
        if let Some(p2) = &r.p2 {
            assert_eq!(e.p, p2[k], "axis {k} end position: {r:?}");
        }
        // The start, exactly in position; the rest to round-off of the
        // line's projection.
        let s = m.axis_at(k, 0.0).unwrap();
        assert_eq!(s.p, r.p1[k], "axis {k} start: {r:?}");
        assert!((s.v - r.v1[k]).abs() <= 1e-12 * r.vmax[k], "{s:?} {r:?}");
        assert!((s.a - r.a1[k]).abs() <= 1e-12 * r.amax[k], "{s:?} {r:?}");
    }
    // Hard limits per axis by dense sampling.
    let (mut p, mut v, mut a, mut j) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let tol = 1.0 + LIMIT_RELATIVE;
    for i in 0..=DENSE {
        let t = t_end * i as f64 / DENSE as f64;
        m.at(t, &mut p, &mut v, &mut a, &mut j);
        for k in 0..n {
            let (rv, ra, rj) = (
                v[k].abs() / r.vmax[k],
                a[k].abs() / r.amax[k],
                j[k].abs() / r.jmax[k],
            );
            tally.worst_v = tally.worst_v.max(rv);
            tally.worst_a = tally.worst_a.max(ra);
            tally.worst_j = tally.worst_j.max(rj);
            assert!(
                rv <= tol && ra <= tol && rj <= tol,
                "axis {k} at t = {t}: v {rv}, a {ra}, j {rj} x limit: {r:?}"
            );
            assert!(p[k].is_finite());
        }
    }
    // And by the analytic extrema of every per-axis profile's pieces.
    if m.profiles().count() == n && m.sync() != Sync::Phase {
        for (k, seg) in m.profiles().enumerate() {
            for q in seg.pieces() {
                assert!(q.max_abs_velocity() <= r.vmax[k] * tol, "axis {k}: {r:?}");
                assert!(
                    q.max_abs_acceleration() <= r.amax[k] * tol,
                    "axis {k}: {r:?}"
                );
                assert!(q.max_abs_jerk() <= r.jmax[k] * tol, "axis {k}: {r:?}");
            }
        }
    }
}

#[test]
fn random_motions_keep_every_promise() {
    let seed = env_u64("JERKPLAN_SEED").unwrap_or(0x6d6f_7469_6f6e);
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    let config = Config {
        cases: case_count(),
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner =
        TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &bytes));
    let tally = RefCell::new(Tally::default());
    let strategy = (
        prop::collection::vec(0.0..1.0f64, 64),
        prop::collection::vec(any::<u8>(), 13),
    );
    runner
        .run(&strategy, |(u, s)| {
            check(&make(&u, &s), &mut tally.borrow_mut());
            Ok(())
        })
        .unwrap();
    let t = tally.into_inner();
    println!(
        "{} motions (time {}, phase {}, none {}; phase fell back to time {}; velocity control {}; \
         up to {} axes): worst v {:.12}, a {:.12}, j {:.12} x limit; worst end spread {:e}",
        t.cases,
        t.by_sync[0],
        t.by_sync[1],
        t.by_sync[2],
        t.phase_fell_back,
        t.velocity,
        t.axes_max,
        t.worst_v,
        t.worst_a,
        t.worst_j,
        t.worst_end_spread
    );
    assert!(t.by_sync.iter().all(|&c| c > 0) && t.velocity > 0 && t.phase_fell_back > 0);
}

/// Hand-computed: two constant-jerk axes from rest under the same limits
/// `vmax = 1, amax = 2, jmax = 10`. Axis 0 travels 3 and reaches both
/// limits: `T = D/vmax + vmax/amax + amax/jmax = 3 + 0.5 + 0.2 = 3.7`;
/// axis 1 travels 0.5, faster alone. `Time`: both end at 3.7. `None`:
/// axis 1 at its own minimum. `Phase`: the line along `(3, 0.5)/L`, `L =
/// |(3, 0.5)|`, has the limits of axis 0 divided by `u_0 = 3/L` (axis 0
/// binds every limit), so its profile is axis 0's scaled by `L/3` in
/// space: 3.7 again, with axis 1 a sixth of axis 0 all along.
#[test]
fn two_axes_by_hand() {
    let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    let target = Target::Position {
        p2: &[3.0, 0.5],
        v2: &[],
    };
    let at = |sync| {
        let options = MotionOptions {
            shape: Shape::ConstantJerk,
            sync,
            duration: None,
        };
        plan_motion(&[0.0, 0.0], &[], &[], &target, &lim, options).unwrap()
    };
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y;
    let time = at(Sync::Time);
    assert!(close(time.duration(), 3.7), "{}", time.duration());
    assert!(close(time.axis_end(1).unwrap(), 3.7));
    assert!(time.axis_durations()[1] < 3.7);
    let none = at(Sync::None);
    assert!(close(none.duration(), 3.7));
    assert_eq!(none.axis_end(1), Some(none.axis_durations()[1]));
    let phase = at(Sync::Phase);
    assert_eq!(phase.sync(), Sync::Phase);
    assert!(close(phase.duration(), 3.7), "{}", phase.duration());
    // On the line: axis 1 is a sixth of axis 0 all along.
    let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    phase.at(1.3, &mut p, &mut v, &mut a, &mut j);
    assert!((p[1] - p[0] / 6.0).abs() <= 1e-15);
    // A moving start off the line: phase falls back to time.
    let off = plan_motion(
        &[0.0, 0.0],
        &[0.0, 0.3],
        &[],
        &target,
        &lim,
        MotionOptions {
            shape: Shape::ConstantJerk,
            sync: Sync::Phase,
            duration: None,
        },
    )
    .unwrap();
    assert_eq!(off.sync(), Sync::Time);
}

#[test]
fn errors_name_the_argument_and_the_axis() {
    let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    let o = MotionOptions::default();
    let pos = |p2: &'static [f64]| Target::Position { p2, v2: &[] };
    let e = plan_motion(
        &[0.0, 0.0],
        &[0.0, f64::NAN],
        &[],
        &pos(&[1.0, 1.0]),
        &lim,
        o,
    );
    assert_eq!(e.unwrap_err().to_string(), "v1[1] must be finite, got nan");
    let e = plan_motion(&[0.0, 0.0], &[], &[], &pos(&[1.0]), &lim, o);
    assert_eq!(e.unwrap_err().to_string(), "p2 has length 1, expected 2");
    let e = plan_motion(&[], &[], &[], &pos(&[]), &lim, o);
    assert!(matches!(e, Err(jerkplan::Error::WrongLength { .. })));
    let v = [1.0; 3];
    let axis = MotionLimits::PerAxis(AxisLimits::new(&v, &v, &v).unwrap());
    let e = plan_motion(&[0.0, 0.0], &[], &[], &pos(&[1.0, 1.0]), &axis, o);
    assert_eq!(
        e.unwrap_err().to_string(),
        "limits has 3 axes, but the way points have 2 coordinates"
    );
    let timed = MotionOptions {
        duration: Some(f64::INFINITY),
        ..o
    };
    let e = plan_motion(&[0.0], &[], &[], &pos(&[1.0]), &lim, timed);
    assert_eq!(
        e.unwrap_err().to_string(),
        "duration must be finite, got inf"
    );
}
