//! The streaming planner against the design §7 promises and the offline path.

mod common;
use common::{norm, Rng};
use jerkplan::path::{plan_path, PathLimits, PathOptions, PieceKind, WaypointPlan};
use jerkplan::stream::{ArrayBuffers, PushOutcome, Status, Stream, StreamLimits};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Error, Limits, Shape};
use proptest::prelude::*;

const DT: f64 = 0.001;

/// Checks one set-point against the limits and the previous one
/// (continuity of p, v, a: their change over a tick is bounded by the next
/// derivative's limit).
struct Checker {
    lim: Limits,
    prev: Option<[Vec<f64>; 3]>,
    worst: [f64; 3],
    /// Whether |v| is checked (a take-over's brake back inside, design
    /// §11, keeps it only from its `t_in` on).
    velocity: bool,
}

impl Checker {
    fn new(lim: Limits) -> Self {
        Checker {
            lim,
            prev: None,
            worst: [0.0; 3],
            velocity: true,
        }
    }

    fn check(&mut self, p: &[f64], v: &[f64], a: &[f64], j: &[f64], t: f64) {
        let tol = 1.0 + LIMIT_RELATIVE;
        let (vm, am, jm) = (
            self.lim.max_velocity(),
            self.lim.max_acceleration(),
            self.lim.max_jerk(),
        );
        self.worst[0] = self.worst[0].max(norm(v) / vm);
        self.worst[1] = self.worst[1].max(norm(a) / am);
        self.worst[2] = self.worst[2].max(norm(j) / jm);
        assert!(
            !self.velocity || norm(v) <= vm * tol,
            "|v| = {} at t = {t}",
            norm(v)
        );
        assert!(norm(a) <= am * tol, "|a| = {} at t = {t}", norm(a));
        assert!(norm(j) <= jm * tol, "|j| = {} at t = {t}", norm(j));
        if let Some([pp, pv, pa]) = &self.prev {
            // Trapezoid consistency over one tick: with |j| ≤ jmax, a is
            // jmax-Lipschitz, so |Δv − dt·(a + a')/2| ≤ jmax·dt²/4 and
            // |Δp − dt·(v + v')/2| ≤ jmax·dt³/12. A jump in p or v at a
            // re-plan, however small against vmax·dt, breaks these.
            let res = |x: &[f64], xp: &[f64], d: &[f64], dp: &[f64]| {
                norm(
                    &x.iter()
                        .zip(xp)
                        .zip(d.iter().zip(dp))
                        .map(|((x, xp), (d, dp))| x - xp - 0.5 * DT * (d + dp))
                        .collect::<Vec<_>>(),
                )
            };
            let scale = p.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            let rp = res(p, pp, v, pv);
            let rv = res(v, pv, a, pa);
            assert!(
                rp <= jm * DT * DT * DT / 12.0 * tol + 1e-13 * scale + 1e-12 * vm * DT,
                "p jumps ({rp}) at t = {t}"
            );
            assert!(
                rv <= jm * DT * DT / 4.0 * tol + 1e-12 * vm,
                "v jumps ({rv}) at t = {t}"
            );
            let da = norm(&a.iter().zip(pa).map(|(x, y)| x - y).collect::<Vec<_>>());
            assert!(
                da <= jm * DT * tol + 1e-9 * am,
                "a jumps by {da} at t = {t}"
            );
        }
        self.prev = Some([p.to_vec(), v.to_vec(), a.to_vec()]);
    }
}

#[test]
fn all_pushed_first_equals_the_offline_path() {
    let pts = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    for shape in Shape::ALL {
        let mut s = Stream::new(
            ArrayBuffers::<2, 8>::new(),
            StreamLimits::Norm(lim),
            DT,
            shape,
            10.0,
            &pts[..2],
        )
        .unwrap();
        for w in pts[2..].chunks(2) {
            s.push(w, None, None).unwrap();
        }
        let mut slots = [WaypointPlan::default(); 5];
        let opts = PathOptions {
            tightness: 10.0,
            shape,
            ..Default::default()
        };
        let path = plan_path(&pts, 2, &PathLimits::Norm(lim), &opts, &mut slots).unwrap();
        assert_eq!(s.time_to_end(), path.duration());
        let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let (mut q, mut qv, mut qa, mut qj) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let mut k = 0u64;
        loop {
            let sp = s.next(&mut p, &mut v, &mut a, &mut j);
            assert_eq!(sp.t, k as f64 * DT);
            path.at(sp.t, &mut q, &mut qv, &mut qa, &mut qj);
            assert_eq!((p, v, a, j), (q, qv, qa, qj), "{shape:?} t = {}", sp.t);
            k += 1;
            if sp.status == Status::Done {
                break;
            }
        }
        assert_eq!(p, [100.0, 10.0]);
    }
}

/// Runs a stream to rest, pushing `pts` one by one whenever at most `ahead`
/// way points are queued; returns the outcomes.
fn just_in_time<const D: usize>(
    pts: &[f64],
    lim: Limits,
    shape: Shape,
    tight: f64,
    ahead: usize,
) -> Vec<PushOutcome> {
    let dim = D;
    let mut s = Stream::new(
        ArrayBuffers::<D, 8>::new(),
        StreamLimits::Norm(lim),
        DT,
        shape,
        tight,
        &pts[..dim],
    )
    .unwrap();
    let mut next = 1;
    let n = pts.len() / dim;
    let mut c = Checker::new(lim);
    let mut outcomes = vec![];
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    for _ in 0..10_000_000 {
        while next < n && s.queued() <= ahead {
            outcomes.push(
                s.push(&pts[next * dim..(next + 1) * dim], None, None)
                    .unwrap(),
            );
            next += 1;
        }
        let sp = s.next(&mut p[..dim], &mut v[..dim], &mut a[..dim], &mut j[..dim]);
        c.check(&p[..dim], &v[..dim], &a[..dim], &j[..dim], sp.t);
        if sp.status == Status::Done && next == n {
            break;
        }
    }
    assert_eq!(
        &p[..dim],
        &pts[(n - 1) * dim..],
        "does not end at the last way point"
    );
    assert!(v.iter().chain(&a).all(|x| *x == 0.0));
    outcomes
}

#[test]
fn pushed_just_in_time_keeps_every_promise() {
    let pts = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    for shape in Shape::ALL {
        // One way point ahead: every push re-plans a moving arm.
        let o = just_in_time::<2>(&pts, lim, shape, 10.0, 1);
        assert_eq!(o[0], PushOutcome::FromRest);
        // Only the very last push may find the arm at rest.
        let o = just_in_time::<2>(&pts, lim, shape, 10.0, 0);
        assert!(o.len() == 4);
    }
}

#[test]
fn late_way_point_stops_then_goes_on() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let mut s = Stream::new(
        ArrayBuffers::<2, 8>::new(),
        StreamLimits::Norm(lim),
        DT,
        Shape::Sine,
        0.2,
        &[0.0, 0.0],
    )
    .unwrap();
    s.push(&[1.0, 0.0], None, None).unwrap();
    let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    let mut c = Checker::new(lim);
    // Run until the arm is in its final deceleration (speed falling, 0.05 s left).
    while s.time_to_end() > 0.05 {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        c.check(&p, &v, &a, &j, sp.t);
    }
    let o = s.push(&[1.0, 1.0], None, None).unwrap();
    assert!(matches!(o, PushOutcome::StopsAtPrevious(_)), "{o:?}");
    let mut min_dist_to_corner = f64::INFINITY;
    loop {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        c.check(&p, &v, &a, &j, sp.t);
        min_dist_to_corner = min_dist_to_corner.min(norm(&[p[0] - 1.0, p[1]]));
        if sp.status == Status::Done {
            break;
        }
    }
    // It stops there (set-points are 1 ms apart, so within a hair of it).
    assert!(
        min_dist_to_corner < 1e-9,
        "the arm must reach the corner it was stopping at: {min_dist_to_corner}"
    );
    assert_eq!(p, [1.0, 1.0]);
}

#[test]
fn full_window_refuses_and_drops_nothing() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let mut s = Stream::new(
        ArrayBuffers::<1, 4>::new(),
        StreamLimits::Norm(lim),
        DT,
        Shape::Smooth,
        0.1,
        &[0.0],
    )
    .unwrap();
    for x in [1.0, 2.0, 3.0] {
        s.push(&[x], None, None).unwrap();
    }
    assert_eq!(
        s.push(&[4.0], None, None),
        Err(Error::WindowFull { capacity: 4 })
    );
    let (mut p, mut v, mut a, mut j) = ([0.0], [0.0], [0.0], [0.0]);
    let mut pushed = false;
    loop {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        if !pushed && s.push(&[4.0], None, None).is_ok() {
            pushed = true;
        }
        if sp.status == Status::Done && pushed {
            break;
        }
    }
    assert_eq!(p, [4.0]);
}

#[test]
fn stop_comes_to_rest_on_the_path_and_can_go_on() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    for shape in Shape::ALL {
        for stop_at in [5u64, 100, 700, 1300, 2100] {
            let mut s = Stream::new(
                ArrayBuffers::<2, 8>::new(),
                StreamLimits::Norm(lim),
                DT,
                shape,
                0.2,
                &[0.0, 0.0],
            )
            .unwrap();
            for w in [[1.0, 0.0], [1.0, 1.0], [2.0, 1.0]] {
                s.push(&w, None, None).unwrap();
            }
            let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
            let mut c = Checker::new(lim);
            for _ in 0..stop_at {
                let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                c.check(&p, &v, &a, &j, sp.t);
            }
            let planned_end = s.time() + s.time_to_end();
            s.stop().unwrap();
            assert!(s.time() + s.time_to_end() <= planned_end + 1e-12);
            assert_eq!(
                s.push(&[0.0, 5.0], None, None)
                    .err()
                    .filter(|_| s.status() != Status::Done),
                Some(Error::Stopping).filter(|_| s.status() != Status::Done)
            );
            loop {
                let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                c.check(&p, &v, &a, &j, sp.t);
                // On the polyline (0,0)-(1,0)-(1,1)-(2,1) within the tightness.
                let on = p[1].abs() <= 0.2 + 1e-6
                    || (p[0] - 1.0).abs() <= 0.2 + 1e-6
                    || (p[1] - 1.0).abs() <= 0.2 + 1e-6;
                assert!(on, "left the path at {p:?}");
                if sp.status == Status::Done {
                    break;
                }
            }
            assert_eq!(norm(&v), 0.0);
            // And it goes on from where it stopped.
            let here = p;
            assert_eq!(
                s.push(&[here[0], here[1] + 0.5], None, None),
                Ok(PushOutcome::FromRest)
            );
            loop {
                let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                c.check(&p, &v, &a, &j, sp.t);
                if sp.status == Status::Done {
                    break;
                }
            }
            assert_eq!(p, [here[0], here[1] + 0.5]);
        }
    }
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

/// The seed of this file's proptests: `JERKPLAN_SEED` (a `u64`), or a
/// fixed default, so that every run (CI's too) meets the same cases; a long
/// local run sets `JERKPLAN_STREAM_CASES` for more of them and `JERKPLAN_SEED` for others.
fn seed() -> u64 {
    std::env::var("JERKPLAN_SEED")
        .ok()
        .and_then(|s| s.trim().replace('_', "").parse().ok())
        .unwrap_or(0x7374_7265_616d)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("JERKPLAN_STREAM_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(300),
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed()),
        ..ProptestConfig::default()
    })]

    /// Random 3-D way points pushed at random moments (0 to 2 ahead), every
    /// shape: limits, continuity, exact end at rest.
    #[test]
    fn random_streams_keep_every_promise(
        pts in prop::collection::vec(-1.0f64..1.0, 6..24),
        tight in prop_oneof![Just(0.0), 0.0f64..0.3],
        ahead in 0usize..3,
        shape in 0usize..3,
        scale in log_uniform(0.1, 10.0),
    ) {
        let n = pts.len() / 3;
        let pts: Vec<f64> = pts[..3 * n].iter().map(|x| x * scale).collect();
        // Repeated consecutive points are refused by the path planner.
        prop_assume!((1..n).all(|i| pts[3 * i..3 * i + 3] != pts[3 * i - 3..3 * i]));
        let lim = Limits::new(scale, 5.0 * scale, 50.0 * scale).unwrap();
        just_in_time::<3>(&pts, lim, Shape::ALL[shape], tight * scale, ahead);
    }
}

#[test]
fn regressions_found_through_the_python_binding() {
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    // A re-plan after a collinear pass-through: the line reaches the
    // pass-through speed just in time, so its last-but-one control point
    // sat a round-off cruise before the way point (RepeatedWaypoint).
    let lim = StreamLimits::per_axis(&[2.0], &[2.0], &[20.0]).unwrap();
    for dt in [0.001, 0.01] {
        let mut s = Stream::new(
            ArrayBuffers::<1, 8>::new(),
            lim,
            dt,
            Shape::Smooth,
            0.0,
            &[-1.0],
        )
        .unwrap();
        s.push(&[0.0], None, None).unwrap();
        s.push(&[1.0], None, None).unwrap();
        s.next(&mut p[..1], &mut v[..1], &mut a[..1], &mut j[..1]);
        assert!(s.push(&[0.0], None, None).is_ok(), "dt = {dt}");
    }
    // Per-axis limits: the continued first line's direction repeats the old
    // one only to round-off, so the arm's speed came out an ulp above its
    // usable limit (SpeedAboveLimit).
    let lim =
        StreamLimits::per_axis(&[1.0, 1.0, 1.0], &[2.0, 2.0, 1.0], &[20.0, 20.0, 10.0]).unwrap();
    let mut s = Stream::new(
        ArrayBuffers::<3, 8>::new(),
        lim,
        0.01,
        Shape::Smooth,
        0.0,
        &[0.0, 1.0, 0.0],
    )
    .unwrap();
    s.push(&[0.0, -1.0, 2.0], None, None).unwrap();
    s.next(&mut p, &mut v, &mut a, &mut j);
    assert!(s.push(&[0.0, 0.0, 0.0], None, None).is_ok());
}

// The loop below draws from `common::Rng` (xorshift64*), not proptest:
// the cases are many and their count of "on a line" stops is asserted,
// which proptest's shrinking would not help with.

/// One random `D`-dimensional stream (all way points pushed first, so the
/// stream is the offline path) stopped at a random tick. Returns whether
/// the next tick was on a line with room for any stop (then braking from
/// that tick was asserted).
fn stop_on_a_line_case<const D: usize>(rng: &mut Rng, shape: Shape) -> bool {
    let scale = 0.1 * 100f64.powf(rng.uniform());
    let lim = Limits::new(scale, 5.0 * scale, 50.0 * scale).unwrap();
    let n = 2 + (rng.uniform() * 5.0) as usize;
    let pts: Vec<f64> = (0..n * D)
        .map(|_| (6.0 * rng.uniform() - 3.0) * scale)
        .collect();
    let tight = if rng.uniform() < 0.3 {
        0.0
    } else {
        0.3 * scale * rng.uniform()
    };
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
    let mut slots = vec![WaypointPlan::default(); n];
    let opts = PathOptions {
        tightness: tight,
        shape,
        ..Default::default()
    };
    let path = plan_path(&pts, D, &PathLimits::Norm(lim), &opts, &mut slots).unwrap();
    let stop_tick = (rng.uniform() * path.duration() / DT) as u64;
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    let mut c = Checker::new(lim);
    for _ in 0..=stop_tick {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        c.check(&p, &v, &a, &j, sp.t);
    }
    if s.status() == Status::Done {
        return false;
    }
    // The arm's state at the stop() call, and where the next tick is.
    let (v_stop, t_stop) = (norm(&v), s.time() - DT);
    let a_along = v.iter().zip(&a).map(|(v, a)| v * a).sum::<f64>() / v_stop.max(f64::MIN_POSITIVE);
    let t_next = s.time();
    let (mut q, mut qv, mut qa, mut qj) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    let piece = path.at(t_next, &mut q, &mut qv, &mut qa, &mut qj);
    let mut e = [0.0; D];
    let room = piece.filter(|x| x.kind == PieceKind::Line).map(|x| {
        path.at(x.end, &mut e, &mut qv, &mut qa, &mut qj);
        norm(&q.iter().zip(&e).map(|(x, y)| x - y).collect::<Vec<_>>())
    });
    // A generous bound on any shape's quickest stop from the state at the
    // next tick (c ≤ π/2: take |a| to zero, a full pulse to −amax and back,
    // the speed at amax) and the distance it may cover at vmax.
    let (am, jm) = (lim.max_acceleration(), lim.max_jerk());
    let t_bound = core::f64::consts::FRAC_PI_2 * (am + 2.0 * am) / jm + v_stop / am + 2.0 * DT;
    let on_line = room.is_some_and(|r| r >= lim.max_velocity() * t_bound) && v_stop > 0.05 * scale;
    s.stop().unwrap();
    let mut speeds = vec![];
    loop {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        c.check(&p, &v, &a, &j, sp.t);
        speeds.push(norm(&v));
        if sp.status == Status::Done {
            break;
        }
    }
    assert!(v.iter().chain(&a).all(|x| *x == 0.0), "not at rest");
    if on_line {
        let t_rest = s.time() - DT - t_stop;
        assert!(
            t_rest <= t_bound,
            "{shape:?} {D}-D: rest {t_rest} s after stop() at {t_stop} s (bound {t_bound})"
        );
        if a_along <= 0.0 {
            // Braking begins on the next tick: from there the speed never
            // rises, and within 12 ticks it has fallen by more than that
            // rise tolerance. The tolerance is round-off but for `sine`, whose
            // ramp quintic starts with a velocity overshoot of 8.1e-6·A·T
            // (design §3; A ≤ amax, T = π/2·A/jmax): bounded here by 1e-5.
            // Plus the round-off of the new line's direction (1e-12·v).
            let rise = 1e-12 * v_stop
                + if shape == Shape::Sine {
                    1e-5 * am * core::f64::consts::FRAC_PI_2 * am / jm
                } else {
                    0.0
                };
            let first = &speeds[..12.min(speeds.len())];
            let falls = first.windows(2).all(|w| w[1] <= w[0] + rise) && first[0] <= v_stop + rise;
            assert!(
                falls && first.last().is_some_and(|x| *x < v_stop - rise),
                "{shape:?} {D}-D: speed {v_stop} (a {a_along}) then {first:?} after stop() at {t_stop} s"
            );
        }
    }
    on_line
}

#[test]
fn stop_on_a_line_brakes_from_the_next_tick() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut on_line = 0;
    let cases = 700;
    for i in 0..cases {
        let shape = Shape::ALL[i % 3];
        on_line += usize::from(match i / 3 % 7 {
            0 => stop_on_a_line_case::<1>(&mut rng, shape),
            1 => stop_on_a_line_case::<2>(&mut rng, shape),
            2 => stop_on_a_line_case::<3>(&mut rng, shape),
            3 => stop_on_a_line_case::<4>(&mut rng, shape),
            4 => stop_on_a_line_case::<5>(&mut rng, shape),
            5 => stop_on_a_line_case::<6>(&mut rng, shape),
            _ => stop_on_a_line_case::<7>(&mut rng, shape),
        });
    }
    // The bound must have been exercised, not skipped.
    assert!(on_line >= cases / 10, "only {on_line} stops on a line");
    eprintln!("on a line: {on_line} of {cases}");
}

/// Issue 8: the thesis §5.2 path (thesis limits, tightness 10) pushed one
/// way point per 1 ms tick, as a controller forwarding them as they arrive
/// does, ends within 1 % of the duration of the same path pushed all at
/// once, blending every corner, and keeps every limit and continuity on the
/// way.
#[test]
fn pushed_one_tick_apart_blends_every_corner() {
    let pts = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    for shape in Shape::ALL {
        let opts = PathOptions {
            tightness: 10.0,
            shape,
            ..Default::default()
        };
        let mut slots = [WaypointPlan::default(); 5];
        let offline = plan_path(&pts, 2, &PathLimits::Norm(lim), &opts, &mut slots)
            .unwrap()
            .duration();
        let mut s = Stream::new(
            ArrayBuffers::<2, 8>::new(),
            StreamLimits::Norm(lim),
            DT,
            shape,
            10.0,
            &pts[..2],
        )
        .unwrap();
        let mut outcomes = Vec::new();
        let mut check = Checker::new(lim);
        let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let mut next = pts[2..].chunks(2);
        let end = loop {
            if let Some(w) = next.next() {
                outcomes.push(
                    s.push(w, None, None)
                        .unwrap_or_else(|e| panic!("{w:?} at {}: {e:?}", s.time())),
                );
            }
            let sp = s.next(&mut p, &mut v, &mut a, &mut j);
            check.check(&p, &v, &a, &j, sp.t);
            if sp.status == Status::Done {
                break sp.t;
            }
            assert!(sp.t < 10.0 * offline, "{shape:?}: never ends");
        };
        assert_eq!(p, [100.0, 10.0]);
        let late = outcomes[1..].iter().filter(|o| **o != PushOutcome::Blended);
        assert_eq!(late.count(), 0, "{shape:?}: {outcomes:?}");
        let ratio = end / offline;
        println!(
            "{shape:?}: one tick apart {end:.4} s, all at once {offline:.4} s, ratio {ratio:.5}"
        );
        assert!(ratio <= 1.01, "{shape:?}: {end} s against {offline} s");
    }
}

/// Runs `s` to rest; returns the smallest speed while the arm is within
/// `r` of `corner` (infinite if it never comes that close).
fn slowest_near(s: &mut Stream<ArrayBuffers<2, 8>>, corner: [f64; 2], r: f64) -> f64 {
    let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    let mut slowest = f64::INFINITY;
    while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {
        if norm(&[p[0] - corner[0], p[1] - corner[1]]) <= r {
            slowest = slowest.min(norm(&v));
        }
    }
    slowest
}

/// Issue 8: a push says `blended` only when the arm will not stop at the
/// previous way point. A 180° reversal and a corner of tightness 0 stop
/// there (`stops-at-previous`), and the arm does come to rest at it; a 90°
/// corner pushed at once and one pushed while the arm cruises are blended,
/// and the arm keeps moving through it.
#[test]
fn push_outcomes_say_whether_the_arm_stops() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    for shape in Shape::ALL {
        let new = || {
            Stream::new(
                ArrayBuffers::<2, 8>::new(),
                StreamLimits::Norm(lim),
                DT,
                shape,
                0.1,
                &[0.0, 0.0],
            )
            .unwrap()
        };
        // (pushed second, its tightness, pushed after ticks, stops at (1, 0))
        let cases = [
            ([0.2, 0.0], None, 0, true),
            ([0.2, 0.0], None, 500, true),
            ([1.0, 1.0], Some(0.0), 0, true),
            ([1.0, 1.0], Some(0.0), 500, true),
            ([1.0, 1.0], None, 0, false),
            ([1.0, 1.0], None, 500, false),
        ];
        for (second, tightness, after, stops) in cases {
            let mut s = new();
            assert_eq!(
                s.push(&[1.0, 0.0], None, tightness),
                Ok(PushOutcome::FromRest)
            );
            let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
            for _ in 0..after {
                s.next(&mut p, &mut v, &mut a, &mut j);
            }
            let outcome = s.push(&second, None, None).unwrap();
            let want = if stops {
                PushOutcome::Stops
            } else {
                PushOutcome::Blended
            };
            let case = format!("{shape:?} {second:?} tightness {tightness:?} after {after}");
            assert_eq!(outcome, want, "{case}");
            let slowest = slowest_near(&mut s, [1.0, 0.0], 0.05);
            if stops {
                assert!(slowest <= lim.max_jerk() * DT * DT, "{case}: {slowest}");
            } else {
                assert!(slowest >= 0.1 * lim.max_velocity(), "{case}: {slowest}");
            }
        }
    }
}

/// One random take-over (issue 8) in `D` dimensions: an arm at `p` moving
/// with (v, a) along a random direction, inside the limits and able to stay
/// inside them (|v| + a²/jmax ≤ vmax when speeding up), taken over by
/// `Stream::new_moving`; a way point is pushed at a random tick (or none).
/// The first set-point is the arm's state; every set-point keeps the limits
/// and continuity (from the arm's state on); the arm ends at rest at the
/// pushed point, or, without a push, at the end of the stop.
fn take_over_case<const D: usize>(rng: &mut Rng, shape: Shape) -> [usize; 3] {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let mut u = [0.0; D];
    u.iter_mut().for_each(|x| *x = 2.0 * rng.uniform() - 1.0);
    let m = norm(&u);
    u.iter_mut().for_each(|x| *x /= m);
    // Speeds and accelerations with exact zeros and signs of both kinds.
    let pick = |rng: &mut Rng, max: f64| match (rng.uniform() * 4.0) as u32 {
        0 => 0.0,
        1 => max * (2.0 * rng.uniform() - 1.0),
        _ => max * rng.uniform(),
    };
    let speed = pick(rng, 0.95);
    let mut accel = pick(rng, 4.5);
    if speed == 0.0 {
        accel = accel.abs();
    }
    // The sine and smooth ramps of a to 0 take twice constant-jerk's
    // a/jmax at most, so v grows by up to a²/jmax on the way.
    let speeding_up = accel * speed.signum() > 0.0;
    if speeding_up && speed.abs() + accel * accel / lim.max_jerk() > lim.max_velocity() {
        accel = -accel;
    }
    let p0: Vec<f64> = (0..D).map(|_| 2.0 * rng.uniform() - 1.0).collect();
    let v0: Vec<f64> = u.iter().map(|x| speed * x).collect();
    let mut a0: Vec<f64> = u.iter().map(|x| accel * x).collect();
    // Half of the multi-axis cases add an acceleration across the line
    // (the stop-first rule, design §11), |a| kept within 4.5.
    let across = D > 1 && rng.uniform() < 0.5;
    if across {
        let mut w: Vec<f64> = (0..D).map(|_| 2.0 * rng.uniform() - 1.0).collect();
        let along = w.iter().zip(&u).map(|(a, b)| a * b).sum::<f64>();
        w.iter_mut().zip(&u).for_each(|(x, uk)| *x -= along * uk);
        let m = norm(&w);
        let room = (4.5f64 * 4.5 - accel * accel).max(0.0).sqrt();
        let size = room * rng.uniform();
        a0.iter_mut()
            .zip(&w)
            .for_each(|(x, wk)| *x += size * wk / m);
    }
    let push_at = (rng.uniform() < 0.8).then(|| (rng.uniform() * 400.0) as u64);
    let target: Vec<f64> = (0..D).map(|_| 2.0 * rng.uniform() - 1.0).collect();
    run_take_over::<D>(shape, &p0, &v0, &a0, push_at, &target, across)
}

/// Cases a 4,000-per-shape run of `a_stream_takes_over_a_moving_arm`
/// found, each run directly: a `Sine` take-over's stop from any state
/// passes its stop point by ~1e-8 and comes back; a push in those ticks
/// re-planned from the arm past the line's end, whose first line then
/// pointed backwards (v jumped 1.5e-5, p 2.0e-8). Two `ConstantJerk`
/// stops whose line was 1e-9 longer than the stop ended it 2e-12 short of
/// the way point (a jump when the push's motion starts there at full
/// jerk). Two pushes refused as `Infeasible`: the re-plan's line from a
/// rounded restart point came out shorter than the motion left on it.
#[test]
fn take_over_then_push_regressions() {
    run_take_over::<1>(
        Shape::Sine,
        &[-0.7265314870242152],
        &[-0.18097169200711657],
        &[-4.415151383609814],
        Some(381),
        &[-0.07521199652978128],
        false,
    );
    run_take_over::<1>(
        Shape::Sine,
        &[-0.8741007631479789],
        &[-0.8821557768014121],
        &[-0.6868775439169416],
        Some(349),
        &[-0.25779292938656484],
        false,
    );
    run_take_over::<2>(
        Shape::ConstantJerk,
        &[0.7555050180432386, -0.7391419566954349],
        &[0.0, 0.0],
        &[1.889081137913107, 1.5507249881041327],
        Some(102),
        &[-0.9542768763913256, -0.10880125855552114],
        false,
    );
    run_take_over::<1>(
        Shape::ConstantJerk,
        &[-0.05815912383918276],
        &[0.0],
        &[1.9261403268937478],
        Some(66),
        &[-0.13470070888634345],
        false,
    );
    run_take_over::<2>(
        Shape::Smooth,
        &[-0.6617404646189229, -0.7583434513333334],
        &[0.0, -0.0],
        &[0.09977884206243248, -0.06986424035995503],
        Some(0),
        &[-0.41642365790527247, -0.15394459204895083],
        false,
    );
    run_take_over::<3>(
        Shape::ConstantJerk,
        &[
            -0.4173718380825948,
            0.49771506251627073,
            -0.15795542753221792,
        ],
        &[0.0, 0.0, 0.0],
        &[
            0.30827330071060594,
            0.08579132347520503,
            0.10199412155963443,
        ],
        Some(5),
        &[
            -0.46608080293226695,
            0.25675181826115745,
            0.9088224538430982,
        ],
        false,
    );
    // Found at 20,000 per shape: take-overs refused as out of range (the
    // line rule's any-state segment finds no plan; the stop first does).
    run_take_over::<3>(
        Shape::ConstantJerk,
        &[-0.7774116525669321, 0.5159691184347559, -0.2920256299134443],
        &[
            0.0003705728874070359,
            0.0004606815225439021,
            -1.0270591709338214e-5,
        ],
        &[
            -0.17332243761942898,
            -0.21546758321214146,
            0.004803708126928119,
        ],
        Some(255),
        &[-0.39860312753358906, 0.6137667819420509, 0.8160082353748745],
        false,
    );
    run_take_over::<1>(
        Shape::ConstantJerk,
        &[0.6778775212191124],
        &[0.0009163428310109967],
        &[-0.3437996460681173],
        None,
        &[0.6508778636335648],
        false,
    );
}

/// Issue 8, found at 60,000 per shape (540,000 take-overs) of
/// `a_stream_takes_over_a_moving_arm`: two `Sine` 3-D starts near vmax
/// (|v| ≈ 0.95, speeding up at ≈ 1.6 along, ≈ 3.8 across) whose stop first
/// with the equal jerk split exceeded vmax from t = 0.059 s (by 2.6e-5 and
/// 5.6e-5 relative there; at most 8.8e-5 and 1.2e-4, at t = 0.061 s): the
/// along axis's peak does not fit its share of jmax/√2.
/// Now its velocity norm is proven before it is used (design §11): these
/// stops keep every set-point's |v| within vmax.
#[test]
fn take_over_across_keeps_the_velocity_norm_regressions() {
    run_take_over::<3>(
        Shape::Sine,
        &[
            -0.16232153618442036,
            -0.9763224150272896,
            -0.6960737888701463,
        ],
        &[
            -0.16882525782319618,
            0.6061369502782382,
            -0.7088870451164291,
        ],
        &[
            -3.0319667746430583,
            -1.3253415518204157,
            -2.5093589458632186,
        ],
        Some(399),
        &[
            -0.8815681650915501,
            -0.9669338468392628,
            -0.8443072017034732,
        ],
        true,
    );
    run_take_over::<3>(
        Shape::Sine,
        &[-0.4869361419414373, 0.8171337903892848, 0.19311322946466736],
        &[
            0.04472409537775425,
            -0.7347092628759775,
            -0.5943916375627709,
        ],
        &[2.677936577880713, 0.4770892061102625, -2.986655815812182],
        Some(154),
        &[
            0.25902775297783465,
            -0.16677493649475972,
            -0.2179587452571714,
        ],
        true,
    );
}

/// Design §11, the brake back inside: at |v| = vmax = 0.1 with 4 across
/// the velocity, |v| grows at once: the jerk against v that would hold it
/// (|a|²/|v| = 160) is beyond jmax, and the across axis alone gains more
/// than vmax before its acceleration is gone, so no stop is proven within
/// vmax throughout (this start was refused, `OutOfDomainAt`). It is now
/// taken over by the quickest brake back inside: every tick keeps |a| ≤
/// amax, |j| ≤ jmax and continuity; |v| exceeds vmax only until it first
/// comes back within it (t_in) and never after; a way point pushed during
/// the brake is reached at exact rest. With room (vmax 1, |v| = 0.9, 2
/// across) the stop is proven and keeps every limit at every tick.
#[test]
fn take_over_brakes_back_inside_where_no_stop_is_proven() {
    let lim = Limits::new(0.1, 5.0, 50.0).unwrap();
    let tol = 1.0 + LIMIT_RELATIVE;
    for shape in Shape::ALL {
        let mut s = Stream::new_moving(
            ArrayBuffers::<2, 8>::new(),
            StreamLimits::Norm(lim),
            DT,
            shape,
            0.05,
            &[0.0, 0.0],
            &[0.1, 0.0],
            &[0.0, 4.0],
        )
        .unwrap_or_else(|e| panic!("{shape:?}: {e:?}"));
        // What the stream proves of the brake (design §11): |v| back
        // within vmax from `t_in` on, at most `peak` before.
        let proof = s
            .take_over_proof()
            .unwrap_or_else(|| panic!("{shape:?}: no proof"));
        let mut check = Checker::new(lim);
        check.prev = Some([vec![0.0, 0.0], vec![0.1, 0.0], vec![0.0, 4.0]]);
        check.velocity = false;
        let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let target = [0.3, -0.2];
        let (mut over, mut t_in, mut peak) = (false, None, 0.0f64);
        let mut rest = None;
        for k in 0..100_000u64 {
            if k == 50 {
                assert_eq!(
                    s.push(&target, None, None),
                    Ok(PushOutcome::FromRest),
                    "{shape:?}"
                );
            }
            let sp = s.next(&mut p, &mut v, &mut a, &mut j);
            let speed = norm(&v);
            peak = peak.max(speed);
            assert!(
                speed <= proof.peak * tol,
                "{shape:?} t {}: {speed} {proof:?}",
                sp.t
            );
            if sp.t >= proof.t_in {
                assert!(
                    speed <= lim.max_velocity() * tol,
                    "{shape:?} t {}: {speed} after {proof:?}",
                    sp.t
                );
            }
            over |= speed > lim.max_velocity() * tol;
            if over && t_in.is_none() && speed <= lim.max_velocity() * tol {
                t_in = Some(sp.t);
                check.velocity = true;
            }
            if sp.piece.is_some() && rest.is_none() {
                rest = Some(sp.t);
            }
            if k > 0 {
                check.check(&p, &v, &a, &j, sp.t);
            }
            if sp.status == Status::Done {
                break;
            }
        }
        assert_eq!(s.status(), Status::Done, "{shape:?}");
        assert_eq!((p, v, a), (target, [0.0; 2], [0.0; 2]), "{shape:?}");
        // A brake: over the limit first, inside from t_in on, before the
        // path starts at rest.
        let t_in = t_in.unwrap_or_else(|| panic!("{shape:?}: never over vmax"));
        let rest = rest.unwrap_or_else(|| panic!("{shape:?}: the path never starts"));
        assert!(over && t_in < rest, "{shape:?}: t_in {t_in}, rest {rest}");
        // The proof is the stream's: the first tick back inside is at most
        // one period before its `t_in` (the brake's |v| may dip inside
        // between sampled ticks of it), and it is over the limit before.
        assert!(
            proof.t_in > 0.0 && proof.t_in <= rest && t_in <= proof.t_in + DT,
            "{shape:?}: ticks back inside at {t_in}, {proof:?}, rest {rest}"
        );
        assert!(
            proof.peak > 1.5 * lim.max_velocity() && peak <= proof.peak,
            "{shape:?}: peak {peak}, {proof:?}"
        );
        println!(
            "{shape:?}: |v| back within vmax at t_in = {t_in:.3} s (peak {peak:.4} = {:.2} vmax), \
             at rest at {rest:.3} s; proven: within vmax from {:.4} s, |v| <= {:.4}",
            peak / lim.max_velocity(),
            proof.t_in,
            proof.peak
        );
        run_take_over::<2>(
            shape,
            &[0.0, 0.0],
            &[0.9, 0.0],
            &[0.0, 2.0],
            None,
            &[0.0, 0.0],
            true,
        );
    }
}

/// A take-over beyond vmax along its own line (|v| = 1.2 under vmax 1, in
/// a 2-D and a 1-D stream): stopped first in a one-axis frame, braked
/// inside by the segment planner (design §8, §11). Its proof is not the
/// in-limit promise (`t_in = 0`): |v| is over vmax at the start, so
/// `t_in > 0` and `peak` at least 1.2; every tick keeps |v| within `peak`,
/// and within vmax from `t_in` on, and the arm comes to rest.
#[test]
fn take_over_proof_beyond_vmax_on_the_line() {
    for shape in Shape::ALL {
        beyond_vmax_on_the_line(shape, [1.2, 0.0]);
        beyond_vmax_on_the_line(shape, [-1.2]);
    }
}

fn beyond_vmax_on_the_line<const D: usize>(shape: Shape, v0: [f64; D]) {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let tol = 1.0 + LIMIT_RELATIVE;
    let case = format!("{shape:?} {D}-D v {v0:?}");
    let mut s = Stream::new_moving(
        ArrayBuffers::<D, 8>::new(),
        StreamLimits::Norm(lim),
        DT,
        shape,
        0.05,
        &[0.0; D],
        &v0,
        &[0.0; D],
    )
    .unwrap_or_else(|e| panic!("{case}: {e:?}"));
    let proof = s
        .take_over_proof()
        .unwrap_or_else(|| panic!("{case}: no proof"));
    assert!(proof.t_in > 0.0 && proof.peak >= 1.2, "{case}: {proof:?}");
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    for _ in 0..100_000 {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        let speed = norm(&v);
        assert!(speed <= proof.peak * tol, "{case}: t {} |v| {speed}", sp.t);
        if sp.t >= proof.t_in {
            assert!(speed <= tol, "{case}: t {} |v| {speed} {proof:?}", sp.t);
        }
        if sp.status == Status::Done {
            break;
        }
    }
    assert_eq!((v, a), ([0.0; D], [0.0; D]), "{case}");
    println!(
        "{case}: back within vmax from {:.4} s, |v| <= {:.4}",
        proof.t_in, proof.peak
    );
}

/// Runs one take-over (see `take_over_case`): the arm at (`p0`, `v0`, `a0`)
/// taken over by `Stream::new_moving`, `target` pushed before tick `push_at`
/// (or never); checks every set-point and the rest at the end. Returns the
/// case's class: [on the line, stopped first across, stopped first on the line].
fn run_take_over<const D: usize>(
    shape: Shape,
    p0: &[f64],
    v0: &[f64],
    a0: &[f64],
    push_at: Option<u64>,
    target: &[f64],
    across: bool,
) -> [usize; 3] {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let case =
        format!("{shape:?} {D}-D p {p0:?} v {v0:?} a {a0:?} push at {push_at:?} target {target:?}");
    let taken = Stream::new_moving(
        ArrayBuffers::<D, 8>::new(),
        StreamLimits::Norm(lim),
        DT,
        shape,
        0.05,
        p0,
        v0,
        a0,
    );
    let mut s = match taken {
        Ok(s) => s,
        Err(e) => panic!("{case}: {e:?}"),
    };
    let mut check = Checker::new(lim);
    check.prev = Some([p0.to_vec(), v0.to_vec(), a0.to_vec()]);
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    let mut pushed = false;
    // [on the line, stopped first across, stopped first on the line]
    let mut kind = [0; 3];
    // A stop first carries its certificate (design §11); these starts are
    // inside the velocity limit's reach, so it is proven throughout.
    let proof = s.take_over_proof();
    if let Some(proof) = proof {
        assert!(
            proof.t_in == 0.0 && proof.peak <= lim.max_velocity() * (1.0 + LIMIT_RELATIVE),
            "{case}: {proof:?}"
        );
    }
    let mut in_stop = proof.is_some();
    for k in 0..100_000u64 {
        if push_at == Some(k) {
            let outcome = s.push(target, None, None);
            assert!(outcome.is_ok(), "{case}: {outcome:?}");
            pushed = true;
        }
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        in_stop &= sp.piece.is_none() && sp.status != Status::Done;
        if let (true, Some(proof)) = (in_stop, proof) {
            assert!(
                norm(&v) <= proof.peak * (1.0 + LIMIT_RELATIVE),
                "{case}: t {}: |v| {} over the proven peak {proof:?}",
                sp.t,
                norm(&v)
            );
        }
        if k == 0 {
            // The stop first is no piece of the path (design §11), and
            // only it has a certificate.
            let first = sp.piece.is_none() && sp.status != Status::Done;
            assert_eq!(first, proof.is_some(), "{case}: {proof:?}");
            kind[usize::from(first) * (1 + usize::from(!across))] = 1;
            let gap = |x: &[f64], y: &[f64]| {
                norm(&x.iter().zip(y).map(|(a, b)| a - b).collect::<Vec<_>>())
            };
            assert!(
                gap(&p, p0) <= 1e-12 && gap(&v, v0) <= 1e-9 && gap(&a, a0) <= 1e-6,
                "{case}: first set-point {p:?} {v:?} {a:?}"
            );
        } else {
            check.check(&p, &v, &a, &j, sp.t);
        }
        if sp.status == Status::Done {
            break;
        }
    }
    assert_eq!(s.status(), Status::Done, "{case}");
    assert_eq!((v, a), ([0.0; D], [0.0; D]), "{case}");
    if pushed {
        assert_eq!(p.to_vec(), target, "{case}");
    }
    kind
}

#[test]
fn a_stream_takes_over_a_moving_arm() {
    let mut rng = Rng(0x7A4E_0F3D_91C2_5B68);
    // JERKPLAN_TAKE_OVER_CASES scales the run for a long local check
    // (cases per shape and dimension).
    let cases: usize = std::env::var("JERKPLAN_TAKE_OVER_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300);
    for shape in Shape::ALL {
        let mut kinds = [0; 3];
        for _ in 0..cases {
            for k in [
                take_over_case::<1>(&mut rng, shape),
                take_over_case::<2>(&mut rng, shape),
                take_over_case::<3>(&mut rng, shape),
            ] {
                kinds.iter_mut().zip(k).for_each(|(s, x)| *s += x);
            }
        }
        let [line, across, back] = kinds;
        println!(
            "{shape:?}: {} take-overs planned, none refused: {line} on the line (or at rest), \
             {across} stopped first (acceleration across), {back} stopped first (turning back)",
            3 * cases
        );
        // Both classes the line rule refused before are exercised.
        assert!(across > 0 && back > 0, "{shape:?}: {kinds:?}");
    }
}

/// The take-over's rule at its edges: an acceleration across the velocity
/// is planned (stopping first); at rest it is
/// `Stream::new`; a way point straight ahead beyond the stop is reached
/// without stopping (the stop's end is passed, `blended`).
#[test]
fn take_over_rule() {
    let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    let moving = |v: [f64; 2], a: [f64; 2]| {
        Stream::new_moving(
            ArrayBuffers::<2, 8>::new(),
            lim,
            DT,
            Shape::Sine,
            0.05,
            &[0.0, 0.0],
            &v,
            &a,
        )
    };
    // Across the velocity: planned, by stopping first (design §11).
    let across = moving([0.5, 0.0], [0.0, 1.0]);
    assert!(across.is_ok(), "{across:?}");
    let mut rest = moving([0.0; 2], [0.0; 2]).unwrap();
    assert_eq!((rest.status(), rest.queued()), (Status::Done, 0));
    assert_eq!(
        rest.push(&[1.0, 0.0], None, None),
        Ok(PushOutcome::FromRest)
    );
    for shape in Shape::ALL {
        let mut s = Stream::new_moving(
            ArrayBuffers::<2, 8>::new(),
            lim,
            DT,
            shape,
            0.05,
            &[0.0, 0.0],
            &[0.6, 0.0],
            &[2.0, 0.0],
        )
        .unwrap();
        assert_eq!((s.status(), s.queued()), (Status::Moving, 1));
        let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        s.next(&mut p, &mut v, &mut a, &mut j);
        assert_eq!(s.push(&[2.0, 0.0], None, None), Ok(PushOutcome::Blended));
        let mut slowest = f64::INFINITY;
        while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {
            if p[0] < 1.5 {
                slowest = slowest.min(norm(&v));
            }
        }
        assert!(slowest >= 0.5, "{shape:?}: {slowest}");
        assert_eq!(p, [2.0, 0.0]);
    }
}

/// Issue 8, `smooth`'s promise across re-plans from a tick: the jerk stays
/// continuous. The thesis §5.2 path with each way point pushed at a random
/// tick of the motion before it (mid-ramp, mid-cruise), at thesis limits:
/// the set-point of the tick a push re-plans from equals, in p, v, a and j,
/// the one the stream would have given without that push (a re-plan from a
/// zero start jerk would step by up to 0.9·jmax there).
#[test]
fn smooth_stays_jerk_continuous_across_pushes_from_a_tick() {
    let pts = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    let mut rng = Rng(0x51D3_88A0_C6E2_4F17);
    let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    let (mut q, mut qv, mut qa, mut qj) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    let (mut checked, mut worst) = (0, 0.0f64);
    for _ in 0..50 {
        let mut s = Stream::new(
            ArrayBuffers::<2, 8>::new(),
            StreamLimits::Norm(lim),
            DT,
            Shape::Smooth,
            10.0,
            &pts[..2],
        )
        .unwrap();
        let mut next = pts[2..].chunks(2);
        s.push(next.next().unwrap(), None, None).unwrap();
        let mut wait = 1 + (rng.uniform() * 400.0) as u64;
        loop {
            wait -= 1;
            let mut shadow = None;
            if wait == 0 {
                if let Some(w) = next.next() {
                    shadow = Some(s.clone());
                    s.push(w, None, None).unwrap();
                }
                wait = 1 + (rng.uniform() * 400.0) as u64;
            }
            let sp = s.next(&mut p, &mut v, &mut a, &mut j);
            if let Some(mut old) = shadow {
                old.next(&mut q, &mut qv, &mut qa, &mut qj);
                let gap = |x: &[f64; 2], y: &[f64; 2]| norm(&[x[0] - y[0], x[1] - y[1]]);
                assert!(gap(&p, &q) <= 1e-9 && gap(&v, &qv) <= 1e-9, "t = {}", sp.t);
                assert!(gap(&a, &qa) <= 1e-6, "t = {}: a {a:?} against {qa:?}", sp.t);
                let dj = gap(&j, &qj);
                worst = worst.max(dj);
                assert!(
                    dj <= 1e-4 * lim.max_jerk(),
                    "t = {}: j {j:?} against {qj:?}",
                    sp.t
                );
                checked += 1;
            }
            if sp.status == Status::Done {
                break;
            }
        }
        assert_eq!(p, [100.0, 10.0]);
    }
    println!("smooth: {checked} pushes while moving, largest jerk step {worst:e}");
    assert!(checked >= 100, "{checked}");
}

/// Issue 8, the take-over's stop first (design §11), for the two starts the
/// line rule cannot take (an acceleration across the velocity; a braking
/// start whose stop along the line turns back), every shape: the first
/// set-point is the arm's state; during the stop `status` is moving,
/// `current_piece` is none and `time_to_end` counts down to its end; a
/// push meanwhile is planned from its rest point (`from-rest`, reached
/// exactly); `stop()` during it returns the way points it drops, the
/// status is stopping, pushes are refused, and the arm rests exactly where
/// the un-pushed stream does.
#[test]
fn take_over_stops_first_where_the_line_rule_cannot_apply() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let starts = [
        ([0.5, 0.0], [0.0, 3.0]),
        ([0.6, 0.3], [2.0, -3.0]),
        ([0.05, 0.0], [-4.5, 0.0]),
        ([0.0, -0.02], [0.0, 4.0]),
    ];
    for shape in Shape::ALL {
        for (v0, a0) in starts {
            let case = format!("{shape:?} v {v0:?} a {a0:?}");
            let new = || {
                Stream::new_moving(
                    ArrayBuffers::<2, 8>::new(),
                    StreamLimits::Norm(lim),
                    DT,
                    shape,
                    0.05,
                    &[0.1, 0.2],
                    &v0,
                    &a0,
                )
                .unwrap()
            };
            let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
            // Alone: to rest at the stop's end.
            let mut alone = new();
            let total = alone.time_to_end();
            assert!(total > 0.0 && alone.status() == Status::Moving, "{case}");
            let mut check = Checker::new(lim);
            check.prev = Some([vec![0.1, 0.2], v0.to_vec(), a0.to_vec()]);
            let mut k = 0u64;
            loop {
                let left = alone.time_to_end();
                assert!(
                    (left - (total - k as f64 * DT).max(0.0)).abs() <= 1e-9,
                    "{case}: time_to_end {left} at tick {k}"
                );
                let sp = alone.next(&mut p, &mut v, &mut a, &mut j);
                if k == 0 {
                    assert_eq!(p, [0.1, 0.2], "{case}");
                    assert!(
                        norm(&[v[0] - v0[0], v[1] - v0[1]]) <= 1e-12,
                        "{case}: {v:?}"
                    );
                    assert!(norm(&[a[0] - a0[0], a[1] - a0[1]]) <= 1e-9, "{case}: {a:?}");
                } else {
                    check.check(&p, &v, &a, &j, sp.t);
                }
                if sp.status == Status::Done {
                    break;
                }
                assert_eq!((sp.status, sp.piece), (Status::Moving, None), "{case}");
                k += 1;
            }
            assert_eq!((v, a), ([0.0; 2], [0.0; 2]), "{case}");
            let rest = p;
            // A push during the stop: from its rest point, to the pushed one.
            let mut pushed = new();
            pushed.next(&mut p, &mut v, &mut a, &mut j);
            assert_eq!(
                pushed.push(&[1.0, 1.0], None, None),
                Ok(PushOutcome::FromRest),
                "{case}"
            );
            assert_eq!(pushed.queued(), 1, "{case}");
            assert!(pushed.time_to_end() > total, "{case}");
            let mut check = Checker::new(lim);
            let mut slowest_at_rest = f64::INFINITY;
            while pushed.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {
                check.check(&p, &v, &a, &j, pushed.time());
                if norm(&[p[0] - rest[0], p[1] - rest[1]]) <= 1e-6 {
                    slowest_at_rest = slowest_at_rest.min(norm(&v));
                }
            }
            assert_eq!(p, [1.0, 1.0], "{case}");
            // Through the rest point at rest (within one tick from rest).
            let at_rest = lim.max_jerk() * DT * DT;
            assert!(slowest_at_rest <= at_rest, "{case}: {slowest_at_rest}");
            // stop() during the stop: already stopping; the push is dropped.
            let mut stopped = new();
            stopped.next(&mut p, &mut v, &mut a, &mut j);
            stopped.push(&[1.0, 1.0], None, None).unwrap();
            assert_eq!(stopped.stop(), Ok(1), "{case}");
            assert_eq!(stopped.status(), Status::Stopping, "{case}");
            assert_eq!(stopped.stop(), Ok(0), "{case}");
            assert_eq!(stopped.push(&[1.0, 1.0], None, None), Err(Error::Stopping));
            while stopped.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {}
            assert_eq!((p, v, a), (rest, [0.0; 2], [0.0; 2]), "{case}");
            assert_eq!(
                stopped.push(&[1.0, 1.0], None, None),
                Ok(PushOutcome::FromRest)
            );
        }
    }
}

/// The take-over's stop first under per-axis limits (design §11: the
/// stream's own limits, per axis): every set-point keeps each axis within
/// its limits, the first is the arm's state and the arm ends at rest.
#[test]
fn take_over_stops_first_under_per_axis_limits() {
    let (vl, al, jl) = ([1.0, 0.8, 0.6], [5.0, 4.0, 3.0], [50.0, 40.0, 30.0]);
    let lim = StreamLimits::per_axis(&vl, &al, &jl).unwrap();
    let mut rng = Rng(0x0DDB_A11C_E5E1_F00D);
    for shape in Shape::ALL {
        for _ in 0..100 {
            let v0: [f64; 3] = core::array::from_fn(|k| vl[k] * (1.8 * rng.uniform() - 0.9));
            let a0: [f64; 3] = core::array::from_fn(|k| {
                // Braking, or speeding up with room to stay inside.
                let room = ((vl[k] - v0[k].abs()) * jl[k]).sqrt().min(0.9 * al[k]);
                let x = room * rng.uniform();
                if rng.uniform() < 0.5 {
                    -x * v0[k].signum()
                } else {
                    x * v0[k].signum()
                }
            });
            let case = format!("{shape:?} v {v0:?} a {a0:?}");
            let mut s = Stream::new_moving(
                ArrayBuffers::<3, 8>::new(),
                lim,
                DT,
                shape,
                0.05,
                &[0.0; 3],
                &v0,
                &a0,
            )
            .unwrap();
            // Per axis, `plan_motion` keeps each axis itself: no norm to
            // certify (design §11).
            assert_eq!(s.take_over_proof(), None, "{case}");
            let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
            let tol = 1.0 + LIMIT_RELATIVE;
            let mut k = 0;
            loop {
                let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                if k == 0 {
                    // Across (almost surely, at random): stopped first.
                    assert_eq!(sp.piece, None, "{case}");
                    assert_eq!(p, [0.0; 3], "{case}");
                    for d in 0..3 {
                        assert!((v[d] - v0[d]).abs() <= 1e-12, "{case}: {v:?}");
                        assert!((a[d] - a0[d]).abs() <= 1e-9, "{case}: {a:?}");
                    }
                }
                for d in 0..3 {
                    assert!(v[d].abs() <= vl[d] * tol, "{case}: v {v:?} at {}", sp.t);
                    assert!(a[d].abs() <= al[d] * tol, "{case}: a {a:?} at {}", sp.t);
                    assert!(j[d].abs() <= jl[d] * tol, "{case}: j {j:?} at {}", sp.t);
                }
                if sp.status == Status::Done {
                    break;
                }
                k += 1;
            }
            assert_eq!((v, a), ([0.0; 3], [0.0; 3]), "{case}");
        }
    }
}
