//! Bad input never panics and never yields a non-finite number (design §7),
//! for paths and streams: garbage way points, tightness, speeds, limits,
//! orientations and pushes, then every output checked finite. Count from
//! `JERKPLAN_CASES` (default 200,000 paths and 20,000 streams).

#[path = "common/requests.rs"]
mod requests;

use jerkplan::orientation::{Orientations, RotationPlan};
use jerkplan::path::{
    plan_path, plan_path_oriented, AxisLimits, PathLimits, PathOptions, WaypointPlan,
};
use jerkplan::stream::{OrientedArrayBuffers, Stream, StreamLimits};
use jerkplan::{Limits, Shape};
use requests::SplitMix;

const SPECIAL: [f64; 12] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    5e-324,
    1e-300,
    1e300,
    f64::MAX,
    f64::MIN,
    1.0,
    -1.0,
];

/// Mostly plausible, sometimes garbage: paths need mostly valid input to
/// get past validation and into the planner.
fn value(rng: &mut SplitMix, garbage: f64) -> f64 {
    let pick = rng.next_u64();
    if rng.unit() < garbage {
        match pick % 3 {
            0 => f64::from_bits(rng.next_u64()),
            1 => SPECIAL[(pick >> 8) as usize % SPECIAL.len()],
            _ => 10f64.powf(-320.0 + 628.0 * rng.unit()),
        }
    } else {
        10f64.powf(-3.0 + 6.0 * rng.unit()) * if pick & 1 == 0 { 1.0 } else { -1.0 }
    }
}

fn cases(default: u64) -> u64 {
    std::env::var("JERKPLAN_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .map_or(default, |n: u64| n / 10)
}

fn all_finite(x: &[f64]) -> bool {
    x.iter().all(|v| v.is_finite())
}

#[test]
fn garbage_paths_never_panic_nor_yield_non_finite() {
    let mut rng = SplitMix(0x5EED_0001);
    let (mut planned, mut refused) = (0u64, 0u64);
    for case in 0..cases(200_000) {
        let dim = 1 + (rng.next_u64() % 4) as usize;
        let n = 2 + (rng.next_u64() % 5) as usize;
        let g = if case % 2 == 0 { 0.02 } else { 0.3 };
        let pts: Vec<f64> = (0..n * dim).map(|_| value(&mut rng, g)).collect();
        let tight: Vec<f64> = (0..n).map(|_| value(&mut rng, g).abs()).collect();
        let speeds: Vec<f64> = (0..n).map(|_| value(&mut rng, g).abs()).collect();
        let quats: Vec<f64> = (0..4 * n).map(|_| value(&mut rng, g)).collect();
        let lim3 = [
            value(&mut rng, g).abs(),
            value(&mut rng, g).abs(),
            value(&mut rng, g).abs(),
        ];
        let axes: Vec<Vec<f64>> = (0..3)
            .map(|_| (0..dim).map(|_| value(&mut rng, g).abs()).collect())
            .collect();
        let shape = Shape::ALL[(rng.next_u64() % 3) as usize];
        let norm = Limits::new(lim3[0], lim3[1], lim3[2]);
        let axis = AxisLimits::new(&axes[0], &axes[1], &axes[2]);
        let limits = match (rng.next_u64() % 2, norm, axis) {
            (0, Ok(l), _) => PathLimits::Norm(l),
            (_, _, Ok(a)) => PathLimits::PerAxis(a),
            (_, Ok(l), _) => PathLimits::Norm(l),
            _ => {
                refused += 1;
                continue;
            }
        };
        let opts = PathOptions {
            tightness: value(&mut rng, g).abs(),
            tightness_per_waypoint: (rng.next_u64() % 2 == 0).then_some(&tight[..]),
            speeds: (rng.next_u64() % 2 == 0).then_some(&speeds[..]),
            shape,
        };
        let mut slots = vec![WaypointPlan::default(); n];
        let mut rots = vec![RotationPlan::default(); n];
        let oriented = rng.next_u64() % 3 == 0;
        let ang =
            Limits::new(lim3[2], lim3[1], lim3[0]).unwrap_or(Limits::new(1.0, 1.0, 1.0).unwrap());
        let o = Orientations {
            quaternions: &quats,
            limits: ang,
        };
        let result = if oriented {
            plan_path_oriented(&pts, dim, &limits, &opts, &o, &mut slots, &mut rots)
        } else {
            plan_path(&pts, dim, &limits, &opts, &mut slots)
        };
        let Ok(path) = result else {
            refused += 1;
            continue;
        };
        planned += 1;
        assert!(path.duration().is_finite() && path.duration() >= 0.0);
        assert!(path.motion_end().is_finite() && path.motion_end() >= path.duration());
        let (mut p, mut v, mut a, mut j) = (
            vec![0.0; dim],
            vec![0.0; dim],
            vec![0.0; dim],
            vec![0.0; dim],
        );
        for k in 0..=20 {
            let t = match k {
                20 => f64::NAN,
                19 => -1.0,
                _ => path.duration() * k as f64 / 18.0,
            };
            path.at(t, &mut p, &mut v, &mut a, &mut j);
            assert!(
                all_finite(&p) && all_finite(&v) && all_finite(&a) && all_finite(&j),
                "non-finite at t = {t}: {pts:?}"
            );
            if let Some(s) = path.orientation_at(t) {
                assert!(
                    all_finite(&s.q) && all_finite(&s.w) && all_finite(&s.dw) && all_finite(&s.ddw)
                );
            }
        }
    }
    println!("paths: {planned} planned, {refused} refused");
    assert!(planned > 100 && refused > 100, "both branches exercised");
}

#[test]
fn garbage_streams_never_panic_nor_yield_non_finite() {
    let mut rng = SplitMix(0x5EED_0002);
    let mut made = 0u64;
    for _ in 0..cases(20_000) {
        let g = 0.1;
        let lim = match Limits::new(
            value(&mut rng, g).abs(),
            value(&mut rng, g).abs(),
            value(&mut rng, g).abs(),
        ) {
            Ok(l) => StreamLimits::Norm(l),
            Err(_) => continue,
        };
        let start = [value(&mut rng, g), value(&mut rng, g)];
        let period = value(&mut rng, g).abs();
        let shape = Shape::ALL[(rng.next_u64() % 3) as usize];
        let oriented = rng.next_u64() % 2 == 0;
        let q0 = [
            value(&mut rng, g),
            value(&mut rng, g),
            value(&mut rng, g),
            value(&mut rng, g),
        ];
        let b = OrientedArrayBuffers::<2, 6>::new();
        let s = if oriented {
            Stream::new_oriented(
                b,
                lim,
                Limits::new(1.0, 1.0, 1.0).unwrap(),
                period,
                shape,
                value(&mut rng, g).abs(),
                &start,
                &q0,
            )
        } else {
            Stream::new(b, lim, period, shape, value(&mut rng, g).abs(), &start)
        };
        let Ok(mut s) = s else { continue };
        made += 1;
        let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        for k in 0..300 {
            if k % 37 == 0 {
                let w = [value(&mut rng, g), value(&mut rng, g)];
                let q = [
                    value(&mut rng, g),
                    value(&mut rng, g),
                    value(&mut rng, g),
                    value(&mut rng, g),
                ];
                let speed = (rng.next_u64() % 2 == 0).then(|| value(&mut rng, g));
                let tight = (rng.next_u64() % 2 == 0).then(|| value(&mut rng, g));
                let _ = if oriented {
                    s.push_oriented(&w, &q, speed, tight)
                } else {
                    s.push(&w, speed, tight)
                };
            }
            if k == 150 {
                let _ = s.stop();
            }
            let sp = s.next(&mut p, &mut v, &mut a, &mut j);
            assert!(sp.t.is_finite());
            assert!(
                all_finite(&p) && all_finite(&v) && all_finite(&a) && all_finite(&j),
                "non-finite set-point"
            );
            if let Some(o) = s.orientation() {
                assert!(
                    all_finite(&o.q) && all_finite(&o.w) && all_finite(&o.dw) && all_finite(&o.ddw)
                );
            }
            assert!(s.time_to_end().is_finite());
        }
    }
    println!("streams: {made} made");
    assert!(made > 100);
}
