//! The time-resolution rule (design §1, "Time resolution"; issue 10): a
//! plan is refused `OutOfRange` only where f64 cannot tell two way points'
//! times apart AND the positions lost there exceed
//! `TIME_RESOLUTION_ULPS` of the path's largest coordinate magnitude on
//! some axis; every other plan is planned, each way point at its time to
//! within that resolution. The same rule in every planner and stream; a
//! stream's push is also refused once its clock is past its horizon (2^42
//! periods or more, `stream::clock_tests`), not where its motion ends.

use jerkplan::motion::MotionLimits;
use jerkplan::orientation::{Orientations, RotationPlan};
use jerkplan::path::{
    plan_path, plan_path_oriented, AxisLimits, PathLimits, PathOptions, WaypointPlan,
};
use jerkplan::stream::through::{plan_through_bounded, ThroughLeg, ThroughStream};
use jerkplan::stream::tube::TubeStream;
use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::through::{plan_through, plan_through_norm, Through, ThroughPiece};
use jerkplan::tolerance::TIME_RESOLUTION_ULPS;
use jerkplan::tube::{plan_tube, TubePiece};
use jerkplan::{Error, Limits, Shape};

/// The path hypothesis found refused (`tests/python/test_paths.py`): its
/// last span moves y by 7.5e-134 where y's coordinates are of magnitude
/// 1, its last piece lasts ~1e-45 s after ~1.2 s.
const TINY: [f64; 6] = [0.0, -1.0, 0.0, 0.0, 0.0, -7.48946662e-134];

/// The modes fuzzer's through case (seed 17): the second segment, 3.6 s
/// and 3.8 along x (x's coordinates of magnitude 4), starts at 1.8e25 s,
/// whose ulp is 4e9 s.
const HUGE: [f64; 6] = [
    -0.16679534912109376,
    -3.6604362774128266e25,
    -0.17586669921875,
    -3.0,
    -4.0,
    -1.0,
];

/// Each way point's position at its time is within the rule's resolution
/// of it (exactly it where the times differ from their neighbours').
fn waypoints_within_resolution(
    pts: &[f64],
    times: &[f64],
    mut at: impl FnMut(f64, &mut [f64]),
    what: &str,
) {
    let dim = pts.len() / times.len();
    let scale = vec![pts.iter().fold(0.0f64, |m, x| m.max(x.abs())); dim];
    let mut p = vec![0.0; dim];
    for (i, t) in times.iter().enumerate() {
        at(*t, &mut p);
        let shared = times.iter().enumerate().any(|(j, u)| j != i && u == t);
        for k in 0..dim {
            let want = pts[i * dim + k];
            if shared {
                // Two way points share one instant: within the resolution.
                let tol = TIME_RESOLUTION_ULPS * scale[k] * (times.len() as f64);
                assert!(
                    (p[k] - want).abs() <= tol,
                    "{what}: way point {i} axis {k}: {} against {want}",
                    p[k]
                );
            } else {
                assert_eq!(p[k], want, "{what}: way point {i} axis {k}");
            }
        }
    }
}

fn through_times(path: &Through<'_>) -> Vec<f64> {
    (0..path.len())
        .map(|i| path.waypoint_time(i).unwrap())
        .collect()
}

fn check_through(path: Through<'_>, pts: &[f64], dim: usize, what: &str) {
    let times = through_times(&path);
    let mut x = [[0.0; 3]; 3];
    waypoints_within_resolution(
        pts,
        &times,
        |t, p| {
            let [v, a, j] = &mut x;
            path.at(t, p, &mut v[..dim], &mut a[..dim], &mut j[..dim]);
        },
        what,
    );
}

/// The tiny path is planned in every mode and shape, per axis and in norm
/// (before the rule, through mode refused it `OutOfRange`), and its way
/// points are at their times to within the resolution.
#[test]
fn the_tiny_last_span_is_planned_by_every_planner() {
    // The hypothesis case, and the lead's: a tiny move on an axis whose
    // other coordinates are 0 (per axis it loses all of its axis's
    // magnitude), last, in 3-D, and first.
    let cases: [&[f64]; 4] = [
        &TINY,
        &[0.0, 0.0, 0.0, 1.0, 1e-300, 1.0],
        &[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1e-300, 1.0, 0.0],
        &[0.0, 0.0, 1e-300, 0.0, 1e-300, 1.0],
    ];
    for (c, pts) in cases.iter().enumerate() {
        let collapsed = tiny_planned(pts, pts.len() / 3);
        // The rule is met: the last two way points share a time (the
        // tiny move first starts at 0, where f64 resolves it).
        assert!(
            c == 3 || collapsed > 0,
            "case {c}: no shared way-point time"
        );
    }
}

fn tiny_planned(tiny: &[f64], dim: usize) -> usize {
    let (v, a, j) = (vec![1.0; dim], vec![10.0; dim], vec![200.0; dim]);
    let axes = AxisLimits::new(&v, &a, &j).unwrap();
    let motion = MotionLimits::PerAxis(axes);
    let norm = Limits::new(1.0, 10.0, 200.0).unwrap();
    let h = core::f64::consts::FRAC_1_SQRT_2;
    let q = [1.0, 0.0, 0.0, 0.0, h, 0.0, 0.0, h, 0.0, 1.0, 0.0, 0.0];
    let orientations = Orientations {
        quaternions: &q,
        limits: Limits::new(1.0, 5.0, 50.0).unwrap(),
    };
    let mut collapsed = 0;
    for shape in Shape::ALL {
        let what = format!("plan_through {shape:?}");
        let mut s = [ThroughPiece::default(); 2];
        let path = plan_through(tiny, dim, &motion, shape, &mut s).expect(&what);
        collapsed += usize::from(path.waypoint_time(1) == path.waypoint_time(2));
        check_through(path, tiny, dim, &what);
        let what = format!("plan_through_norm {shape:?}");
        let mut s = [ThroughPiece::default(); 2];
        let path = plan_through_norm(tiny, dim, &norm, shape, &mut s).expect(&what);
        check_through(path, tiny, dim, &what);
        let what = format!("plan_through_bounded {shape:?}");
        let mut s = [ThroughPiece::default(); 2];
        let path = plan_through_bounded(tiny, dim, &motion, shape, &mut s).expect(&what);
        check_through(path, tiny, dim, &what);
        let options = PathOptions {
            shape,
            tightness: 1.0,
            ..Default::default()
        };
        for limits in [PathLimits::PerAxis(axes), PathLimits::Norm(norm)] {
            let what = format!("plan_path {shape:?}");
            let mut slots = [WaypointPlan::default(); 3];
            let path = plan_path(tiny, dim, &limits, &options, &mut slots).expect(&what);
            let mut p = [0.0; 3];
            let mut x = [[0.0; 3]; 3];
            let [xv, xa, xj] = &mut x;
            path.at(path.duration(), &mut p[..dim], xv, xa, xj);
            assert_eq!(p[..dim], tiny[2 * dim..], "{what}");
            let what = format!("plan_path_oriented {shape:?}");
            let (mut slots, mut rots) =
                ([WaypointPlan::default(); 3], [RotationPlan::default(); 3]);
            plan_path_oriented(
                tiny,
                dim,
                &limits,
                &options,
                &orientations,
                &mut slots,
                &mut rots,
            )
            .expect(&what);
            {
                let tol = 0.01;
                let what = format!("plan_tube {shape:?} {tol}");
                let mut storage = [TubePiece::default(); 3];
                let tube = plan_tube(tiny, dim, &limits, shape, tol, &mut storage).expect(&what);
                let mut p = [0.0; 3];
                let mut x = [[0.0; 3]; 3];
                let [xv, xa, xj] = &mut x;
                tube.at(
                    tube.duration(),
                    &mut p[..dim],
                    &mut xv[..dim],
                    &mut xa[..dim],
                    &mut xj[..dim],
                );
                assert_eq!(p[..dim], tiny[2 * dim..], "{what}");
            }
        }
    }
    collapsed
}

/// The fuzz case, under the path's one magnitude (3.7e25: its
/// resolution 3.3e10), loses 3.8 on x at 1.8e25 s far below it: planned by
/// every planner, each way point at its time to within the resolution
/// (before this rule through mode refused it; the others planned it with
/// no promise). Its push into a stream at 1 ms is taken (the clock's rule
/// is on the push's first tick).
#[test]
fn the_huge_case_is_planned_within_the_resolution_by_every_planner() {
    let limits = Limits::new(2.0, 0.001, 0.1).unwrap();
    let motion = MotionLimits::Same(limits);
    let path_limits = PathLimits::Norm(limits);
    for shape in Shape::ALL {
        let mut s = [ThroughPiece::default(); 2];
        let path = plan_through(&HUGE, 2, &motion, shape, &mut s).unwrap();
        check_through(path, &HUGE, 2, "plan_through");
        let mut s = [ThroughPiece::default(); 2];
        let path = plan_through_norm(&HUGE, 2, &limits, shape, &mut s).unwrap();
        check_through(path, &HUGE, 2, "plan_through_norm");
        let mut s = [ThroughPiece::default(); 2];
        let path = plan_through_bounded(&HUGE, 2, &motion, shape, &mut s).unwrap();
        check_through(path, &HUGE, 2, "plan_through_bounded");
        let options = PathOptions {
            shape,
            ..Default::default()
        };
        let mut slots = [WaypointPlan::default(); 3];
        let path = plan_path(&HUGE, 2, &path_limits, &options, &mut slots).unwrap();
        let mut p = [0.0; 2];
        path.at(
            path.duration(),
            &mut p,
            &mut [0.0; 2],
            &mut [0.0; 2],
            &mut [0.0; 2],
        );
        assert_eq!(p[..], HUGE[4..], "plan_path {shape:?}");
        let mut storage = [TubePiece::default(); 3];
        let tube = plan_tube(&HUGE, 2, &path_limits, shape, 0.01, &mut storage).unwrap();
        tube.at(
            tube.duration(),
            &mut p,
            &mut [0.0; 2],
            &mut [0.0; 2],
            &mut [0.0; 2],
        );
        assert_eq!(p[..], HUGE[4..], "plan_tube {shape:?}");
    }
}

/// Runs a stream to its end; returns the set-point times and the end.
fn run_to_end(mut next: impl FnMut(&mut [f64; 2]) -> (f64, Status)) -> (Vec<f64>, [f64; 2]) {
    let mut p = [0.0; 2];
    let mut times = vec![];
    loop {
        let (t, status) = next(&mut p);
        times.push(t);
        if status == Status::Done {
            return (times, p);
        }
    }
}

/// The huge case pushed into a stream at 1 ms: taken (the clock rule is on
/// the push's first tick, not on its motion's end at 1.8e25 s), and a stop
/// reaches rest; at a period of 1e22 s taken, ending exactly at its end.
/// (A push past the clock's horizon is refused: `stream::clock_tests`.) The tiny path is
/// taken by every stream and ends exactly at its end.
#[test]
fn a_far_push_is_taken_by_every_stream_and_a_stop_reaches_rest() {
    // The streams' storage (eight legs and pieces of 16 axes each) lives
    // on the stack: a thread with room for it.
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(lost_push)
        .unwrap()
        .join()
        .unwrap();
}

fn lost_push() {
    let limits = Limits::new(2.0, 0.001, 0.1).unwrap();
    let motion = MotionLimits::Same(limits);
    let path_limits = PathLimits::Norm(limits);
    let tiny = Limits::new(1.0, 10.0, 200.0).unwrap();
    for shape in Shape::ALL {
        // At 1 ms the clock cannot resolve the period at 1.8e25 s, but the
        // pushes' set-points start at the next tick, inside the clock's
        // horizon (design §1, "The streams' clock"): both pushes taken
        // (before, the first was refused `OutOfRange`), and a stop after
        // a second of motion reaches rest within 5 s (amax 0.001, jmax 0.1).
        let mut s =
            ThroughStream::new([ThroughLeg::default(); 8], &motion, 1e-3, shape, &HUGE[..2])
                .unwrap();
        s.push(&HUGE[2..4]).unwrap();
        s.push(&HUGE[4..6]).unwrap();
        assert!(s.time_to_end() > 1e25, "ThroughStream {shape:?}");
        let mut p = [0.0; 2];
        for _ in 0..1000 {
            s.next(&mut p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
        }
        s.stop().unwrap();
        let (times, _) = run_to_end(|p| {
            let sp = s.next(p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
            (sp.t, sp.status)
        });
        assert!(
            times.len() < 5000,
            "ThroughStream {shape:?}: {}",
            times.len()
        );
        let mut s = TubeStream::new(
            [TubePiece::default(); 8],
            &path_limits,
            1e-3,
            shape,
            0.01,
            &HUGE[..2],
        )
        .unwrap();
        s.push(&HUGE[2..4]).unwrap();
        s.push(&HUGE[4..6]).unwrap();
        assert!(s.time_to_end() > 1e25, "TubeStream {shape:?}");
        for _ in 0..1000 {
            s.next(&mut p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
        }
        s.stop().unwrap();
        let (times, _) = run_to_end(|p| {
            let sp = s.next(p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
            (sp.t, sp.status)
        });
        assert!(times.len() < 5000, "TubeStream {shape:?}: {}", times.len());
        // At 1e22 s it can: both pushes taken, and the stream rests exactly
        // at the end.
        let mut s =
            ThroughStream::new([ThroughLeg::default(); 8], &motion, 1e22, shape, &HUGE[..2])
                .unwrap();
        s.push(&HUGE[2..4]).unwrap();
        s.push(&HUGE[4..6]).unwrap();
        let (_, end) = run_to_end(|p| {
            let sp = s.next(p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
            (sp.t, sp.status)
        });
        assert_eq!(end[..], HUGE[4..], "ThroughStream {shape:?}: the end");

        // The tiny path: taken, and exactly at its end at rest.
        let period = 1e-3;
        let mut s = Stream::new(
            ArrayBuffers::<2, 8>::new(),
            StreamLimits::Norm(tiny),
            period,
            shape,
            1.0,
            &TINY[..2],
        )
        .unwrap();
        s.push(&TINY[2..4], None, None).unwrap();
        s.push(&TINY[4..6], None, None).unwrap();
        let (_, end) = run_to_end(|p| {
            let sp = s.next(p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
            (sp.t, sp.status)
        });
        assert_eq!(end[..], TINY[4..], "Stream {shape:?}: tiny");
        let same = MotionLimits::Same(tiny);
        let mut s =
            ThroughStream::new([ThroughLeg::default(); 8], &same, period, shape, &TINY[..2])
                .unwrap();
        s.push(&TINY[2..4]).unwrap();
        s.push(&TINY[4..6]).unwrap();
        let (_, end) = run_to_end(|p| {
            let sp = s.next(p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
            (sp.t, sp.status)
        });
        assert_eq!(end[..], TINY[4..], "ThroughStream {shape:?}: tiny");
        let norm = PathLimits::Norm(tiny);
        let mut s = TubeStream::new(
            [TubePiece::default(); 8],
            &norm,
            period,
            shape,
            0.01,
            &TINY[..2],
        )
        .unwrap();
        s.push(&TINY[2..4]).unwrap();
        s.push(&TINY[4..6]).unwrap();
        let (_, end) = run_to_end(|p| {
            let sp = s.next(p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
            (sp.t, sp.status)
        });
        assert_eq!(end[..], TINY[4..], "TubeStream {shape:?}: tiny");
    }
}

fn seed() -> u64 {
    std::env::var("JERKPLAN_SEED")
        .ok()
        .and_then(|s| s.trim().replace('_', "").parse().ok())
        .unwrap_or(0x7469_6d65)
}

/// A random path of 3 to 5 way points in 1 to 3 axes whose spans mix
/// magnitudes from 1e-140 to 1e30 (so that some pieces start at times
/// whose ulp exceeds them), and limits of 1e-3 to 1e3.
fn mixed_path() -> impl Strategy<Value = (Vec<f64>, usize, [f64; 3])> {
    (1usize..=3, 3usize..=5).prop_flat_map(|(dim, n)| {
        let span = (
            prop::sample::select(vec![1e-140, 1e-20, 1e-3, 1.0, 30.0, 1e12, 1e30]),
            -1.0f64..1.0,
        )
            .prop_map(|(m, x)| m * x);
        let limit = prop::sample::select(vec![1e-3, 1.0, 1e3]);
        (
            prop::collection::vec(prop::collection::vec(span, dim), n - 1),
            prop::collection::vec(-2.0f64..2.0, dim),
            [limit.clone(), limit.clone(), limit],
        )
            .prop_map(move |(spans, start, lim)| {
                let mut pts = start.clone();
                let mut at = start;
                for s in spans {
                    for (x, d) in at.iter_mut().zip(&s) {
                        *x += d;
                    }
                    pts.extend_from_slice(&at);
                }
                (pts, dim, lim)
            })
    })
}

use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, rng_seed: proptest::test_runner::RngSeed::Fixed(seed()), ..ProptestConfig::default() })]

    /// Every plan of a mixed-magnitude path is refused `OutOfRange` (or
    /// for repeated way points) or hits each way point at its time to
    /// within the rule's resolution (`plan_through_bounded`, `plan_path`;
    /// the full through search is pinned above, it costs 0.1–0.5 s a plan).
    #[test]
    fn mixed_magnitudes_plan_within_the_resolution_or_are_refused((pts, dim, lim) in mixed_path()) {
        let limits = Limits::new(lim[0], lim[1], lim[2]).unwrap();
        let motion = MotionLimits::Same(limits);
        for shape in Shape::ALL {
            let mut s = vec![ThroughPiece::default(); pts.len() / dim - 1];
            match plan_through_bounded(&pts, dim, &motion, shape, &mut s) {
                Ok(path) => {
                    let times = through_times(&path);
                    let mut scratch = [[0.0; 3]; 3];
                    waypoints_within_resolution(&pts, &times, |t, p| {
                        let [v, a, j] = &mut scratch;
                        path.at(t, p, &mut v[..dim], &mut a[..dim], &mut j[..dim]);
                    }, "plan_through_bounded");
                }
                Err(e) => prop_assert!(
                    matches!(e, Error::OutOfRange | Error::RepeatedWaypoint { .. }
                        | Error::LimitOutOfRange { .. }),
                    "plan_through_bounded {:?}: {:?}", shape, e
                ),
            }
            let mut slots = vec![WaypointPlan::default(); pts.len() / dim];
            let options = PathOptions { shape, tightness: 1.0, ..Default::default() };
            match plan_path(&pts, dim, &PathLimits::Norm(limits), &options, &mut slots) {
                Ok(path) => {
                    let mut p = vec![0.0; dim];
                    let mut scratch = vec![0.0; dim];
                    path.at(path.duration(), &mut p, &mut scratch.clone(), &mut scratch.clone(), &mut scratch);
                    prop_assert_eq!(&p[..], &pts[pts.len() - dim..]);
                }
                Err(e) => prop_assert!(
                    matches!(e, Error::OutOfRange | Error::RepeatedWaypoint { .. }),
                    "plan_path {:?}: {:?}", shape, e
                ),
            }
        }
    }
}

/// The rotation's part of the rule (design §5): way point 2 is 2 ulps (5.6e-17) from
/// way point 1 along x (within x's resolution) but turned by 90°; at 1.8e25
/// s the section's rotation (about 2 s) cannot be told from its start, so
/// the turn would be lost: refused. Without the turn it is planned.
#[test]
fn a_rotation_lost_at_an_instant_is_refused() {
    let pts = [
        -0.16679534912109376,
        -3.6604362774128266e25,
        -0.16679534912109376,
        -3.0,
        -0.16679534912109376 + 5e-17,
        -3.0,
    ];
    let limits = PathLimits::Norm(Limits::new(2.0, 0.001, 0.1).unwrap());
    let h = core::f64::consts::FRAC_1_SQRT_2;
    let turned = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, h, 0.0, 0.0, h];
    let still = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    let angular = Limits::new(1.0, 5.0, 50.0).unwrap();
    for shape in Shape::ALL {
        let options = PathOptions {
            shape,
            ..Default::default()
        };
        let plan = |q: &[f64]| {
            let o = Orientations {
                quaternions: q,
                limits: angular,
            };
            let (mut slots, mut rots) =
                ([WaypointPlan::default(); 3], [RotationPlan::default(); 3]);
            plan_path_oriented(&pts, 2, &limits, &options, &o, &mut slots, &mut rots)
                .map(|p| p.duration())
        };
        assert_eq!(plan(&turned), Err(Error::OutOfRange), "{shape:?}: turned");
        assert!(plan(&still).is_ok(), "{shape:?}: still");
    }
}
