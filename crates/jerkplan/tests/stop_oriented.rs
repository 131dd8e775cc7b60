//! Issue 8, item 2, with orientations: `stop()` acts on the next tick also
//! inside a blend and on a line stretched in time for a rotation (design
//! §5, "Stopping with orientations"). The translation is re-timed along
//! the planned path exactly as without orientations (the same brake, the
//! same line stop: its set-points are compared bit for bit with an
//! unoriented stream's), the rotation in progress finishes to the next way
//! point's orientation (the section it is on heads for), and every
//! set-point keeps the angular limits, unit quaternions and q, ω
//! continuous.
//!
//! The figures of README "Measured" and design §5 come from
//! `cargo test --release -p jerkplan --test stop_oriented -- --nocapture
//! --ignored stop_oriented_table`.

use jerkplan::orientation::{AngularState, Orientations, RotationPlan};
use jerkplan::path::{plan_path_oriented, PathLimits, PathOptions, PieceKind, WaypointPlan};
use jerkplan::stream::{ArrayBuffers, OrientedArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};

mod common;
use common::Rng;

const DT: f64 = 1e-3;

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|a| a * a).sum::<f64>().sqrt()
}

/// A quarter-angle rotation about z by `theta` (radians) as a quaternion.
fn about_z(theta: f64) -> [f64; 4] {
    [(0.5 * theta).cos(), 0.0, 0.0, (0.5 * theta).sin()]
}

/// The thesis §5.2 path (thesis limits, tightness 10 mm) with an
/// orientation at each way point: turns about z of 0.3, −0.2, 0.4, 0.25
/// rad, then a tilt about x (the last section's axis is not z).
fn section_5_2() -> (Vec<f64>, Vec<[f64; 4]>) {
    let pts = vec![
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let h = 0.5f64 * 0.35;
    let qs = vec![
        about_z(0.0),
        about_z(0.3),
        about_z(0.1),
        about_z(0.5),
        [
            h.cos() * about_z(0.75)[0],
            h.sin(),
            0.0,
            h.cos() * about_z(0.75)[3],
        ],
    ];
    (pts, qs)
}

/// What one stop did: time from the stop's tick to the translation's rest
/// (the last set-point with v ≠ 0 or a ≠ 0, plus one period), to the
/// rotation's (ω or dω ≠ 0), and to status `done`.
#[derive(Clone, Copy, Debug, Default)]
struct Stopped {
    translation: f64,
    rotation: f64,
    done: f64,
    /// The orientation at rest.
    q: [f64; 4],
}

/// The set-points of a stream run until `done` (at most `limit` ticks),
/// checked: the translation and angular limits, unit quaternions, q and ω
/// continuous (as `tests/stream_orientation.rs`), the final orientation
/// one of the way points'. Returns the stop's figures from tick `k0`.
fn run_to_rest<B: jerkplan::stream::StreamBuffers>(
    s: &mut Stream<B>,
    lim: &Limits,
    alim: &Limits,
    qs: &[[f64; 4]],
    k0: u64,
    trace: Option<&mut Vec<[f64; 8]>>,
) -> Stopped {
    let tol = 1.0 + LIMIT_RELATIVE;
    let (wm, am, jm) = (
        alim.max_velocity(),
        alim.max_acceleration(),
        alim.max_jerk(),
    );
    let d = s.dim();
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let mut prev: Option<AngularState> = s.orientation();
    let mut out = Stopped::default();
    let mut rec = trace;
    for _ in 0..10_000_000u64 {
        let sp = s.next(&mut p[..d], &mut v[..d], &mut a[..d], &mut j[..d]);
        let after = sp.t - k0 as f64 * DT + DT;
        assert!(norm(&v) <= lim.max_velocity() * tol, "v at {}", sp.t);
        assert!(norm(&a) <= lim.max_acceleration() * tol, "a at {}", sp.t);
        assert!(norm(&j) <= lim.max_jerk() * tol, "j at {}", sp.t);
        if v.iter().chain(&a).any(|x| *x != 0.0) {
            out.translation = after;
        }
        let o = s.orientation().unwrap();
        assert!((norm(&o.q) - 1.0).abs() < 1e-12, "|q| at {}", sp.t);
        assert!(norm(&o.w) <= wm * tol, "|w| {} at {}", norm(&o.w), sp.t);
        assert!(norm(&o.dw) <= am * tol, "|dw| at {}", sp.t);
        assert!(norm(&o.ddw) <= jm * tol, "|ddw| at {}", sp.t);
        if let Some(q) = prev {
            let dq = norm(&[0, 1, 2, 3].map(|k| o.q[k] - q.q[k]));
            assert!(
                dq <= 0.5 * wm * DT * tol + 1e-12,
                "q jumps by {dq} at {}",
                sp.t
            );
            let rw = norm(&[0, 1, 2].map(|k| o.w[k] - q.w[k] - 0.5 * DT * (o.dw[k] + q.dw[k])));
            assert!(
                rw <= jm * DT * DT / 4.0 * tol + 1e-12 * wm,
                "w jumps ({rw}) at {}",
                sp.t
            );
        }
        if o.w.iter().chain(&o.dw).any(|x| *x != 0.0) {
            out.rotation = after;
        }
        prev = Some(o);
        if let Some(r) = rec.as_deref_mut() {
            r.push([p[0], p[1], p[2], v[0], v[1], v[2], a[0], a[1]]);
        }
        if sp.status == Status::Done {
            out.done = after;
            break;
        }
    }
    let end = s.orientation().unwrap();
    assert!(
        qs.iter().any(|q| {
            let n = norm(q);
            let dot: f64 = q.iter().zip(&end.q).map(|(x, y)| x * y / n).sum();
            (dot.abs() - 1.0).abs() < 1e-9
        }),
        "a stop ends in a way point's orientation: {:?}",
        end.q
    );
    assert_eq!(norm(&end.w), 0.0, "rotation at rest");
    out.q = end.q;
    out
}

/// The oriented stream of `pts` (`D` axes), every way point pushed first.
fn oriented<const D: usize>(
    pts: &[f64],
    qs: &[[f64; 4]],
    lim: Limits,
    alim: Limits,
    shape: Shape,
    tight: f64,
) -> Stream<OrientedArrayBuffers<D, 8>> {
    let mut s = Stream::new_oriented(
        OrientedArrayBuffers::<D, 8>::new(),
        StreamLimits::Norm(lim),
        alim,
        DT,
        shape,
        tight,
        &pts[..D],
        &qs[0],
    )
    .unwrap();
    for (w, q) in pts[D..].chunks(D).zip(&qs[1..]) {
        s.push_oriented(w, q, None, None).unwrap();
    }
    s
}

/// The offline oriented path of the same way points (for its pieces).
#[allow(clippy::too_many_arguments)]
fn offline(
    pts: &[f64],
    d: usize,
    qs: &[[f64; 4]],
    lim: Limits,
    alim: Limits,
    shape: Shape,
    tight: f64,
    out: &mut dyn FnMut(&jerkplan::path::Path<'_>),
) {
    let n = pts.len() / d;
    let flat: Vec<f64> = qs.iter().flatten().copied().collect();
    let (mut slots, mut rots) = (
        vec![WaypointPlan::default(); n],
        vec![RotationPlan::default(); n],
    );
    let o = Orientations {
        quaternions: &flat,
        limits: alim,
    };
    let opts = PathOptions {
        tightness: tight,
        shape,
        ..Default::default()
    };
    if let Ok(path) = plan_path_oriented(
        pts,
        d,
        &PathLimits::Norm(lim),
        &opts,
        &o,
        &mut slots,
        &mut rots,
    ) {
        out(&path);
    }
}

/// `stretched` for line `i` of `path` (a line piece of `duration`) when it
/// is stretched in time for its section's rotation (the translation stops
/// at both ends and the rotation takes the line's time), else `line`.
fn kind_of_line(path: &jerkplan::path::Path<'_>, i: usize, duration: f64) -> &'static str {
    let stops = |k: usize| path.waypoint(k).is_some_and(|w| w.speed() <= 0.0);
    let need = path.rotation(i).map_or(0.0, |r| r.min_duration());
    if stops(i) && stops(i + 1) && need > 0.0 && need >= duration * (1.0 - 1e-9) {
        "stretched"
    } else {
        "line"
    }
}

/// Stop ticks: σ = 0.1, 0.3, 0.5, 0.7, 0.9 of each piece of `path`; per
/// tick the piece's kind (`blend`, `line`, or `stretched`: a line stretched
/// in time for its section's rotation) and σ.
fn stop_ticks(path: &jerkplan::path::Path<'_>) -> Vec<(u64, &'static str, f64)> {
    let mut ticks = vec![];
    for p in path.pieces() {
        if p.end <= p.start {
            continue;
        }
        let kind = match p.kind {
            PieceKind::Blend => "blend",
            _ => kind_of_line(path, p.waypoint, p.end - p.start),
        };
        for x in [0.1, 0.3, 0.5, 0.7, 0.9] {
            let k = ((p.start + x * (p.end - p.start)) / DT).round() as u64;
            ticks.push((k, kind, x));
        }
    }
    ticks
}

/// One stop at tick `k` of the oriented stream, and the same stop of the
/// unoriented stream of the same way points.
fn stop_at<const D: usize>(
    pts: &[f64],
    qs: &[[f64; 4]],
    lim: Limits,
    alim: Limits,
    shape: Shape,
    tight: f64,
    k: u64,
) -> Option<(Stopped, Vec<[f64; 8]>)> {
    let mut s = oriented::<D>(pts, qs, lim, alim, shape, tight);
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    for _ in 0..k {
        s.next(&mut p, &mut v, &mut a, &mut j);
    }
    if s.status() != Status::Moving {
        return None;
    }
    s.stop().unwrap();
    let mut trace = vec![];
    let st = run_to_rest(&mut s, &lim, &alim, qs, k, Some(&mut trace));
    Some((st, trace))
}

/// The unoriented stream's stop at tick `k`: its translation set-points.
fn plain_stop_at<const D: usize>(
    pts: &[f64],
    lim: Limits,
    shape: Shape,
    tight: f64,
    k: u64,
) -> Vec<[f64; 8]> {
    let mut s = Stream::new(
        ArrayBuffers::<D, 8>::new(),
        StreamLimits::Norm(lim),
        DT,
        shape,
        tight,
        &pts[..D],
    )
    .unwrap();
    for w in pts[D..].chunks(D) {
        s.push(w, None, None).unwrap();
    }
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    for _ in 0..k {
        s.next(&mut p, &mut v, &mut a, &mut j);
    }
    s.stop().unwrap();
    let mut out = vec![];
    let mut x = [0.0; 3];
    let (mut xv, mut xa) = ([0.0; 3], [0.0; 3]);
    loop {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        x[..D].copy_from_slice(&p);
        xv[..D].copy_from_slice(&v);
        xa[..D].copy_from_slice(&a);
        out.push([x[0], x[1], x[2], xv[0], xv[1], xv[2], xa[0], xa[1]]);
        if sp.status == Status::Done {
            break;
        }
    }
    out
}

/// The §5.2 figures: per shape, per stop (piece kind, σ): the stop's
/// figures. Angular limits `alim`.
fn section_5_2_stops(shape: Shape, alim: Limits) -> Vec<(&'static str, f64, Stopped)> {
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    let (pts, qs) = section_5_2();
    let mut ticks = vec![];
    offline(&pts, 2, &qs, lim, alim, shape, 10.0, &mut |p| {
        ticks = stop_ticks(p)
    });
    ticks
        .into_iter()
        .filter_map(|(k, kind, x)| {
            stop_at::<2>(&pts, &qs, lim, alim, shape, 10.0, k).map(|(s, _)| (kind, x, s))
        })
        .collect()
}

/// Angular limits loose enough that no section's rotation outlasts its
/// translation (the translation is planned as without orientations).
fn loose() -> Limits {
    Limits::new(2.0, 10.0, 100.0).unwrap()
}

/// Angular limits under which the rotations outlast the translation: the
/// translation stops at the way points and its lines are stretched in time.
fn tight() -> Limits {
    Limits::new(0.5, 2.0, 20.0).unwrap()
}

#[test]
#[ignore]
fn stop_oriented_table() {
    for (name, alim) in [("loose", loose()), ("tight", tight())] {
        for shape in Shape::ALL {
            let stops = section_5_2_stops(shape, alim);
            let mut sums =
                std::collections::BTreeMap::<&str, (usize, f64, f64, f64, f64, f64, f64)>::new();
            for (kind, x, s) in &stops {
                eprintln!(
                    "{name} {shape:?} {kind} σ {x:.1}: translation {:.3} s, rotation {:.3} s, done {:.3} s",
                    s.translation, s.rotation, s.done
                );
                eprintln!(
                    "CEIL {name} {shape:?} {kind} {} {}",
                    (s.translation * 1e3 - 1e-6).ceil(),
                    (s.done * 1e3 - 1e-6).ceil()
                );
                let e = sums.entry(kind).or_default();
                e.0 += 1;
                e.1 += s.translation;
                e.2 += s.rotation;
                e.3 += s.done;
                e.4 = e.4.max(s.translation);
                e.5 = e.5.max(s.rotation);
                e.6 = e.6.max(s.done);
            }
            for (kind, (n, t, r, d, mt, mr, md)) in sums {
                let n = n as f64;
                eprintln!(
                    "SUMMARY {name} {shape:?} {kind}: {} stops, mean (worst) translation {:.3} ({:.3}) s, rotation {:.3} ({:.3}) s, done {:.3} ({:.3}) s",
                    n, t / n, mt, r / n, mr, d / n, md
                );
            }
        }
    }
}

/// Random oriented 3-D paths (3 to 7 way points in a cube of 1, random
/// orientations, the translation limits of `tests/stream_orientation.rs`, angular limits 4 rad/s, 20 rad/s², 200 rad/s³, tightness 0.1), every shape,
/// stopped at a random tick: per stop the kind of piece the stop's tick is
/// in and the stop's figures.
fn random_stops(cases: usize) -> Vec<(Shape, &'static str, Stopped)> {
    let mut rng = Rng(0x6f72_6965_6e74_5354);
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let alim = Limits::new(4.0, 20.0, 200.0).unwrap();
    let mut out = vec![];
    for c in 0..cases {
        let shape = Shape::ALL[c % 3];
        let n = 3 + (rng.uniform() * 5.0) as usize;
        let pts: Vec<f64> = (0..3 * n).map(|_| rng.uniform() - 0.5).collect();
        let qs: Vec<[f64; 4]> = (0..n)
            .map(|_| {
                let q = [0, 1, 2, 3].map(|_| 2.0 * rng.uniform() - 1.0);
                let m = norm(&q).max(0.1);
                q.map(|x| x / m)
            })
            .collect();
        let u = rng.uniform();
        let mut pick = None;
        offline(&pts, 3, &qs, lim, alim, shape, 0.1, &mut |path| {
            let k = (u * path.duration() / DT) as u64;
            let t = k as f64 * DT;
            let kind = path
                .pieces()
                .find(|p| p.start <= t && t < p.end)
                .map(|p| match p.kind {
                    PieceKind::Blend => "blend",
                    _ => kind_of_line(path, p.waypoint, p.end - p.start),
                });
            pick = kind.map(|kind| (k, kind));
        });
        let Some((k, kind)) = pick else { continue };
        if let Some((st, _)) = stop_at::<3>(&pts, &qs, lim, alim, shape, 0.1, k) {
            out.push((shape, kind, st));
        }
    }
    out
}

#[test]
#[ignore]
fn stop_oriented_random_table() {
    let stops = random_stops(1500);
    for shape in Shape::ALL {
        for kind in ["blend", "line", "stretched"] {
            let xs: Vec<Stopped> = stops
                .iter()
                .filter(|(s, k, _)| *s == shape && *k == kind)
                .map(|x| x.2)
                .collect();
            let n = xs.len() as f64;
            let mean = |f: fn(&Stopped) -> f64| xs.iter().map(f).sum::<f64>() / n;
            let worst = |f: fn(&Stopped) -> f64| xs.iter().map(f).fold(0.0, f64::max);
            eprintln!(
                "RANDOM {shape:?} {kind}: {n} stops, mean (worst) translation {:.3} ({:.3}) s, rotation {:.3} ({:.3}) s, done {:.3} ({:.3}) s",
                mean(|s| s.translation), worst(|s| s.translation),
                mean(|s| s.rotation), worst(|s| s.rotation),
                mean(|s| s.done), worst(|s| s.done),
            );
        }
    }
}

/// The translation of an oriented stop is the unoriented stop's, set-point
/// for set-point: on the thesis §5.2 path with angular limits under which
/// no rotation outlasts its translation (so the path's translation is
/// planned as without orientations), `stop()` at σ = 0.1…0.9 of every
/// blend and line, every shape. Before (issue 8, item 2) a stop inside a
/// blend finished the blend with orientations.
#[test]
fn oriented_stops_brake_as_unoriented_ones() {
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    let (pts, qs) = section_5_2();
    for shape in Shape::ALL {
        let mut ticks = vec![];
        offline(&pts, 2, &qs, lim, loose(), shape, 10.0, &mut |p| {
            ticks = stop_ticks(p)
        });
        assert!(ticks.iter().any(|t| t.1 == "blend") && !ticks.iter().any(|t| t.1 == "stretched"));
        for (k, kind, x) in ticks {
            let Some((_, turned)) = stop_at::<2>(&pts, &qs, lim, loose(), shape, 10.0, k) else {
                continue;
            };
            let plain = plain_stop_at::<2>(&pts, lim, shape, 10.0, k);
            assert!(turned.len() >= plain.len(), "{shape:?} {kind} σ {x}");
            let first = turned.iter().zip(&plain).position(|(a, b)| a != b);
            assert_eq!(
                first, None,
                "{shape:?} {kind} σ {x}: first set-point that differs"
            );
            // Then at rest where the translation stopped, while the
            // rotation finishes.
            let rest = plain[plain.len() - 1];
            assert!(
                turned[plain.len()..].iter().all(|s| *s == rest),
                "{shape:?} {kind} σ {x}"
            );
        }
    }
}

/// Issue 8, item 2 (design §5, "Stopping with orientations"): on the
/// oriented thesis §5.2 path (angular limits [`loose`]) the stops at σ =
/// 0.1…0.9 of every line and blend, lines and blends in the path's order,
/// are over (translation and rotation at rest, status `done`) no later
/// than measured (ms, rounded up). Before, the rotation in progress kept
/// its planned timing to the next way point the arm was to pass, and a
/// stop in a blend finished the blend: these stops took up to 0.65 s
/// longer (README "Measured", "Stop", with orientations).
#[test]
fn oriented_stops_are_over_no_later_than_measured() {
    for (shape, ceilings) in [
        (Shape::Sine, &LOOSE_DONE_SINE),
        (Shape::Smooth, &LOOSE_DONE_SMOOTH),
        (Shape::ConstantJerk, &LOOSE_DONE_CONSTANT_JERK),
    ] {
        let stops = section_5_2_stops(shape, loose());
        assert_eq!(stops.len(), ceilings.len(), "{shape:?}");
        for ((kind, x, s), ceil) in stops.iter().zip(ceilings) {
            assert!(
                s.done <= ceil * 1e-3 + 1e-9,
                "{shape:?} {kind} σ {x}: over after {} s, measured {ceil} ms",
                s.done
            );
        }
    }
}

/// Issue 8, item 2: on a line stretched in time for a rotation (the §5.2
/// path under the angular limits [`tight`], where every section's rotation
/// outlasts its translation) `stop()` brakes the translation from the next
/// tick: at σ = 0.1…0.9 of each stretched line it is at rest no later than
/// measured (ms, rounded up). Before, it went on to the line's end way
/// point (up to 1.14 s).
#[test]
fn stops_on_stretched_lines_brake_from_the_next_tick() {
    for (shape, ceilings) in [
        (Shape::Sine, &TIGHT_TRANSLATION_SINE),
        (Shape::Smooth, &TIGHT_TRANSLATION_SMOOTH),
        (Shape::ConstantJerk, &TIGHT_TRANSLATION_CONSTANT_JERK),
    ] {
        let stops: Vec<_> = section_5_2_stops(shape, tight())
            .into_iter()
            .filter(|s| s.0 == "stretched")
            .collect();
        assert_eq!(stops.len(), ceilings.len(), "{shape:?}");
        for ((_, x, s), ceil) in stops.iter().zip(ceilings) {
            assert!(
                s.translation <= ceil * 1e-3 + 1e-9,
                "{shape:?} σ {x}: translation at rest after {} s, measured {ceil} ms",
                s.translation
            );
        }
    }
}

// Measured by `stop_oriented_table` (its CEIL lines).
const LOOSE_DONE_SINE: [f64; 35] = [
    514.0, 496.0, 380.0, 274.0, 747.0, 269.0, 247.0, 466.0, 459.0, 440.0, 397.0, 502.0, 381.0,
    271.0, 791.0, 282.0, 252.0, 257.0, 568.0, 525.0, 463.0, 405.0, 325.0, 234.0, 813.0, 278.0,
    253.0, 257.0, 576.0, 526.0, 450.0, 403.0, 289.0, 174.0, 59.0,
];
const LOOSE_DONE_SMOOTH: [f64; 35] = [
    513.0, 480.0, 389.0, 273.0, 744.0, 658.0, 606.0, 554.0, 502.0, 437.0, 392.0, 496.0, 383.0,
    270.0, 787.0, 707.0, 661.0, 615.0, 569.0, 522.0, 458.0, 400.0, 982.0, 233.0, 807.0, 736.0,
    683.0, 629.0, 575.0, 521.0, 444.0, 398.0, 285.0, 171.0, 58.0,
];
const LOOSE_DONE_CONSTANT_JERK: [f64; 35] = [
    441.0, 374.0, 359.0, 251.0, 681.0, 276.0, 251.0, 401.0, 392.0, 377.0, 343.0, 444.0, 359.0,
    255.0, 721.0, 285.0, 252.0, 514.0, 488.0, 456.0, 407.0, 368.0, 287.0, 213.0, 741.0, 274.0,
    249.0, 528.0, 495.0, 454.0, 392.0, 363.0, 260.0, 157.0, 53.0,
];
const TIGHT_TRANSLATION_SINE: [f64; 15] = [
    133.0, 369.0, 315.0, 200.0, 55.0, 107.0, 310.0, 288.0, 192.0, 52.0, 93.0, 281.0, 268.0, 182.0,
    49.0,
];
const TIGHT_TRANSLATION_SMOOTH: [f64; 15] = [
    168.0, 359.0, 309.0, 197.0, 59.0, 124.0, 301.0, 282.0, 361.0, 56.0, 105.0, 274.0, 262.0, 179.0,
    52.0,
];
const TIGHT_TRANSLATION_CONSTANT_JERK: [f64; 15] = [
    127.0, 270.0, 267.0, 170.0, 60.0, 103.0, 229.0, 239.0, 161.0, 57.0, 91.0, 209.0, 220.0, 152.0,
    54.0,
];

/// The rule for the rotation at a stop in a blend (design §5, "Stopping
/// with orientations"): before the blend's middle the rotation in progress
/// is the section into the corner, which finishes at the corner's
/// orientation; after it the next section has begun, and it finishes at
/// the next way point's. The §5.2 path with orientations, every shape, σ =
/// 0.1, 0.3, 0.7, 0.9 of each blend.
#[test]
fn a_stop_in_a_blend_rests_in_the_section_end_orientation() {
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    let (pts, qs) = section_5_2();
    let same = |a: &[f64; 4], b: &[f64; 4]| {
        let n = norm(b);
        let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y / n).sum();
        (dot.abs() - 1.0).abs() < 1e-9
    };
    for shape in Shape::ALL {
        let mut blends = vec![];
        offline(&pts, 2, &qs, lim, loose(), shape, 10.0, &mut |path| {
            for p in path.pieces().filter(|p| p.kind == PieceKind::Blend) {
                for x in [0.1, 0.3, 0.7, 0.9] {
                    let k = ((p.start + x * (p.end - p.start)) / DT).round() as u64;
                    blends.push((k, p.waypoint, x));
                }
            }
        });
        assert_eq!(blends.len(), 12, "{shape:?}");
        let mut braked = 0;
        for (k, corner, x) in blends {
            let (s, _) = stop_at::<2>(&pts, &qs, lim, loose(), shape, 10.0, k).unwrap();
            // Whether the stop re-timed the blend (no piece of the path
            // during it); where it finishes the blend instead (quicker,
            // or `smooth`), the rule applies at the blend's end.
            let mut probe = oriented::<2>(&pts, &qs, lim, loose(), shape, 10.0);
            let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
            for _ in 0..k {
                probe.next(&mut p, &mut v, &mut a, &mut j);
            }
            probe.stop().unwrap();
            let in_brake = probe.next(&mut p, &mut v, &mut a, &mut j).piece.is_none();
            braked += usize::from(in_brake);
            let want = if in_brake && x < 0.5 {
                corner
            } else {
                corner + 1
            };
            assert!(
                same(&s.q, &qs[want]),
                "{shape:?} corner {corner} σ {x}: {:?}",
                s.q
            );
        }
        // The brake was exercised before the middle and after it.
        if shape != Shape::Smooth {
            assert!(braked >= 10, "{shape:?}: {braked} of 12 re-timed the blend");
        }
    }
}
