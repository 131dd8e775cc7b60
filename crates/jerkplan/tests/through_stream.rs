//! The through stream (design §13): pushed everything first it executes
//! `plan_through_bounded` exactly, set-point by set-point; pushed while
//! moving it holds the per-axis limits and p, v, a continuity at every
//! set-point, passes every way point and ends exactly at the last at rest;
//! `stop()` is the synchronised quickest stop; the errors. Under norm
//! limits (each axis under them over √d, `inscribed_limits`) the same, with
//! `|v|`, `|a|`, `|j|` within them at every set-point.
//!
//! `cargo test --release -p jerkplan --test through_stream -- --nocapture`
//! prints the bounded rule's durations against `plan_through`'s.

use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Sync, Target};
use jerkplan::path::AxisLimits;
use jerkplan::stream::through::{
    inscribed_limits, plan_through_bounded, ThroughLeg, ThroughStream,
};
use jerkplan::stream::{PushOutcome, Status};
use jerkplan::through::{plan_through, plan_through_norm, ThroughPiece};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Error, Field, Limits, Shape};

const PERIOD: f64 = 0.001;

/// Deterministic random numbers in [-1, 1] (xorshift64).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// Per-axis limits of `dim` axes, different per axis.
fn axis_limits(dim: usize) -> [Vec<f64>; 3] {
    let v = (0..dim).map(|k| 1.0 + 0.25 * k as f64).collect();
    let a = (0..dim).map(|k| 2.0 + 0.5 * (k % 3) as f64).collect();
    let j = (0..dim).map(|k| 10.0 + 5.0 * (k % 2) as f64).collect();
    [v, a, j]
}

fn stream(
    lim: &MotionLimits<'_>,
    shape: Shape,
    start: &[f64],
    capacity: usize,
) -> ThroughStream<Vec<ThroughLeg>> {
    ThroughStream::new(
        vec![ThroughLeg::default(); capacity],
        lim,
        PERIOD,
        shape,
        start,
    )
    .unwrap()
}

/// A set-point.
#[derive(Clone)]
struct Set {
    t: f64,
    status: Status,
    p: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
}

fn next(s: &mut ThroughStream<Vec<ThroughLeg>>) -> Set {
    let d = s.dim();
    let (mut p, mut v, mut a, mut j) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
    let sp = s.next(&mut p, &mut v, &mut a, &mut j);
    Set {
        t: sp.t,
        status: sp.status,
        p,
        v,
        a,
        j,
    }
}

#[test]
fn pushed_first_is_the_bounded_plan_exactly() {
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    let mut ratios = Vec::new();
    let mut outcomes = [0usize; 3];
    for dim in 1..=7 {
        for case in 0..4 {
            let n = 6;
            let pts: Vec<f64> = (0..n * dim).map(|_| rng.next()).collect();
            let [v, a, j] = axis_limits(dim);
            let per_axis = MotionLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
            let same = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
            let (lim, bounds) = if case % 2 == 0 {
                (per_axis, [v.clone(), a.clone(), j.clone()])
            } else {
                (same, [vec![1.0; dim], vec![2.0; dim], vec![10.0; dim]])
            };
            let shape = Shape::ALL[(dim + case) % 3];
            let mut storage = vec![ThroughPiece::default(); n - 1];
            let offline = plan_through_bounded(&pts, dim, &lim, shape, &mut storage).unwrap();
            let mut full = vec![ThroughPiece::default(); n - 1];
            let full = plan_through(&pts, dim, &lim, shape, &mut full).unwrap();
            assert!(offline.duration() <= offline.stop_duration());
            ratios.push((dim, shape, offline.duration() / full.duration()));

            let mut s = stream(&lim, shape, &pts[..dim], n - 1);
            for i in 1..n {
                let o = s.push(&pts[i * dim..(i + 1) * dim]).unwrap();
                match (i, o) {
                    (1, PushOutcome::FromRest) => outcomes[0] += 1,
                    (_, PushOutcome::Blended) => outcomes[1] += 1,
                    (_, PushOutcome::Stops) => outcomes[2] += 1,
                    other => panic!("{other:?}"),
                }
            }
            assert_eq!(s.queued(), n - 1);
            assert_eq!(s.time_to_end(), offline.duration());
            let (mut p, mut vv, mut aa, mut jj) = (
                vec![0.0; dim],
                vec![0.0; dim],
                vec![0.0; dim],
                vec![0.0; dim],
            );
            let last = &pts[(n - 1) * dim..];
            let mut count = 0u64;
            loop {
                let sp = next(&mut s);
                assert_eq!(sp.t, count as f64 * PERIOD);
                count += 1;
                if sp.t >= offline.duration() {
                    assert_eq!(sp.status, Status::Done);
                    assert_eq!(sp.p, last);
                    assert!(sp.v.iter().chain(&sp.a).chain(&sp.j).all(|x| *x == 0.0));
                    break;
                }
                assert_eq!(sp.status, Status::Moving);
                offline.at(sp.t, &mut p, &mut vv, &mut aa, &mut jj);
                // Bit for bit: the same motions, started at the same times.
                assert_eq!(
                    (&sp.p, &sp.v, &sp.a, &sp.j),
                    (&p, &vv, &aa, &jj),
                    "t = {}",
                    sp.t
                );
                let tol = 1.0 + LIMIT_RELATIVE;
                for (x, bound) in [&sp.v, &sp.a, &sp.j].into_iter().zip(&bounds) {
                    assert!(x.iter().zip(bound).all(|(x, b)| x.abs() <= b * tol));
                }
            }
            assert_eq!(s.status(), Status::Done);
            assert_eq!(s.queued(), 0);
        }
    }
    // The bounded rule against plan_through's full search (design §13).
    let r: Vec<f64> = ratios.iter().map(|x| x.2).collect();
    let mean = r.iter().sum::<f64>() / r.len() as f64;
    let (lo, hi) = r
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(l, h), x| (l.min(*x), h.max(*x)));
    println!(
        "bounded / plan_through over {} paths (6 way points, 1-D to 7-D): mean {mean:.4}, \
         best {lo:.4}, worst {hi:.4}; pushes: {} from rest, {} passing, {} stopping",
        r.len(),
        outcomes[0],
        outcomes[1],
        outcomes[2],
    );
    for (dim, shape, x) in &ratios {
        println!("  {dim}-D {:13} {x:.4}", shape.name());
    }
    assert!(outcomes[1] > 0);
}

/// The Euclidean norm.
fn norm(x: &[f64]) -> f64 {
    x.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Under norm limits, the stream's rule is design §13's bounded one under
/// the box inside the norm ball (`inscribed_limits`): pushed everything
/// first it plays `plan_through_bounded` under those limits bit for bit,
/// and `|v|`, `|a|`, `|j|` stay within the norm limits at every set-point;
/// on the thesis §5.2 path it is printed against `plan_through_norm` (design
/// §13 quotes it).
#[test]
fn norm_limits_are_the_inscribed_box() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let thesis = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let mut cases: Vec<(usize, Vec<f64>, Limits)> = vec![(
        2,
        thesis.to_vec(),
        Limits::new(259.0, 890.0, 8900.0).unwrap(),
    )];
    for dim in 1..=7 {
        let pts = (0..5 * dim).map(|_| rng.next()).collect();
        cases.push((dim, pts, Limits::new(1.0, 2.0, 10.0).unwrap()));
    }
    for (case, (dim, pts, lim)) in cases.iter().enumerate() {
        let (dim, n) = (*dim, pts.len() / dim);
        let boxed = MotionLimits::Same(inscribed_limits(lim, dim).unwrap());
        for shape in Shape::ALL {
            let mut storage = vec![ThroughPiece::default(); n - 1];
            let offline = plan_through_bounded(pts, dim, &boxed, shape, &mut storage).unwrap();
            let mut s = stream(&boxed, shape, &pts[..dim], n - 1);
            for i in 1..n {
                s.push(&pts[i * dim..(i + 1) * dim]).unwrap();
            }
            assert_eq!(s.time_to_end(), offline.duration());
            let (mut p, mut v, mut a, mut j) = (
                vec![0.0; dim],
                vec![0.0; dim],
                vec![0.0; dim],
                vec![0.0; dim],
            );
            let tol = 1.0 + LIMIT_RELATIVE;
            let bounds = [lim.max_velocity(), lim.max_acceleration(), lim.max_jerk()];
            loop {
                let sp = next(&mut s);
                if sp.status == Status::Done {
                    assert_eq!(sp.p, &pts[(n - 1) * dim..]);
                    break;
                }
                offline.at(sp.t, &mut p, &mut v, &mut a, &mut j);
                assert_eq!((&sp.p, &sp.v, &sp.a, &sp.j), (&p, &v, &a, &j));
                for (x, b) in [&sp.v, &sp.a, &sp.j].into_iter().zip(bounds) {
                    assert!(norm(x) <= b * tol, "t = {}: {} > {b}", sp.t, norm(x));
                }
            }
            if case == 0 {
                let mut full = vec![ThroughPiece::default(); n - 1];
                let full = plan_through_norm(pts, dim, lim, shape, &mut full).unwrap();
                println!(
                    "thesis 5.2 norm limits {:13} stream (box 1/sqrt 2) {:.4} s, \
                     plan_through_norm {:.4} s: stream / offline {:.4}",
                    shape.name(),
                    offline.duration(),
                    full.duration(),
                    offline.duration() / full.duration()
                );
                assert!(full.duration() <= offline.duration());
            }
        }
    }
    assert!(inscribed_limits(&Limits::new(1.0, 2.0, 10.0).unwrap(), 0).is_err());
    assert!(inscribed_limits(&Limits::new(1.0, 2.0, 10.0).unwrap(), 17).is_err());
}

/// Pushes each next way point when the motion left is shorter than `lead`
/// (0: only once at rest), and checks every set-point.
fn run_while_moving(pts: &[f64], dim: usize, lead: f64, shape: Shape) -> (usize, f64) {
    let [v, a, j] = axis_limits(dim);
    let lim = MotionLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
    let n = pts.len() / dim;
    let mut s = stream(&lim, shape, &pts[..dim], 3);
    let mut pushed = 1;
    let mut passing = 0;
    let mut prev: Option<Set> = None;
    let mut closest = vec![f64::INFINITY; n];
    let tol = 1.0 + LIMIT_RELATIVE;
    loop {
        while pushed < n && (s.time_to_end() <= lead || s.status() == Status::Done) {
            match s.push(&pts[pushed * dim..(pushed + 1) * dim]) {
                Ok(PushOutcome::Blended) => passing += 1,
                Ok(_) => {}
                Err(Error::WindowFull { capacity: 3 }) => break,
                Err(e) => panic!("{e:?}"),
            }
            pushed += 1;
        }
        let sp = next(&mut s);
        for (i, c) in closest.iter_mut().enumerate() {
            let d: f64 = (0..dim)
                .map(|k| (sp.p[k] - pts[i * dim + k]).powi(2))
                .sum::<f64>()
                .sqrt();
            *c = c.min(d);
        }
        for k in 0..dim {
            assert!(sp.v[k].abs() <= v[k] * tol, "v at {}", sp.t);
            assert!(sp.a[k].abs() <= a[k] * tol, "a at {}", sp.t);
            assert!(sp.j[k].abs() <= j[k] * tol, "j at {}", sp.t);
            if let Some(q) = &prev {
                // Continuity across every re-plan: no step in p, v or a
                // larger than the limit on its derivative allows.
                assert!(
                    (sp.p[k] - q.p[k]).abs() <= v[k] * PERIOD * tol,
                    "p at {}",
                    sp.t
                );
                assert!(
                    (sp.v[k] - q.v[k]).abs() <= a[k] * PERIOD * tol,
                    "v at {}",
                    sp.t
                );
                assert!(
                    (sp.a[k] - q.a[k]).abs() <= j[k] * PERIOD * tol,
                    "a at {}",
                    sp.t
                );
            }
        }
        if sp.status == Status::Done && pushed == n {
            assert_eq!(sp.p, &pts[(n - 1) * dim..]);
            assert!(sp.v.iter().chain(&sp.a).all(|x| *x == 0.0));
            break;
        }
        prev = Some(sp);
    }
    // Every way point passed: within one period's travel at the fastest axis.
    let reach = v.iter().map(|x| x * x).sum::<f64>().sqrt() * PERIOD;
    for (i, c) in closest.iter().enumerate() {
        assert!(*c <= reach * tol, "way point {i} missed by {c}");
    }
    (passing, s.time())
}

#[test]
fn pushes_while_moving_hold_the_limits_and_pass_every_way_point() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    // Pushes that passed the previous way point: [lead 1 s (re-planned from
    // the arm's state mid-leg), lead 10 s (mostly before a leg starts)].
    // At 0.05 s and 0.3 s the arm is in its last deceleration: passing the
    // way point at any of the scales would take longer than stopping.
    let mut passing_by_lead = [0, 0];
    for dim in [1, 2, 3, 6] {
        let pts: Vec<f64> = (0..8 * dim).map(|_| rng.next()).collect();
        for shape in Shape::ALL {
            let mut ends = Vec::new();
            for lead in [0.0, 0.05, 0.3, 1.0, 10.0] {
                let (passing, end) = run_while_moving(&pts, dim, lead, shape);
                if lead == 0.0 {
                    // Pushed only at rest: it stops at every way point.
                    assert_eq!(passing, 0);
                }
                if lead == 1.0 {
                    passing_by_lead[0] += passing;
                } else if lead == 10.0 {
                    passing_by_lead[1] += passing;
                }
                ends.push(end);
            }
            // Knowing the next way point earlier is never slower than
            // stopping at every one.
            assert!(ends.iter().skip(1).all(|e| *e <= ends[0]), "{ends:?}");
        }
    }
    println!("passing pushes: {passing_by_lead:?} (lead 1 s, 10 s)");
    assert!(passing_by_lead.iter().all(|n| *n > 0));
}

#[test]
fn stop_is_the_synchronised_quickest_stop() {
    let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    let mut s = stream(&lim, Shape::ConstantJerk, &[0.0, 0.0, 0.0], 4);
    s.push(&[1.0, 0.5, -0.5]).unwrap();
    s.push(&[2.0, 0.0, 0.5]).unwrap();
    for _ in 0..700 {
        next(&mut s);
    }
    // The state at the next tick, as the stream will give it.
    let mut probe = s.clone();
    let here = next(&mut probe);
    s.stop().unwrap();
    assert_eq!((s.status(), s.queued()), (Status::Stopping, 0));
    assert_eq!(s.push(&[0.0, 0.0, 0.0]), Err(Error::Stopping));
    let expected = plan_motion(
        &here.p,
        &here.v,
        &here.a,
        &Target::Velocity { v2: &[0.0; 3] },
        &lim,
        MotionOptions {
            shape: Shape::ConstantJerk,
            sync: Sync::Time,
            duration: None,
        },
    )
    .unwrap();
    // As the stream computes it: from the stop's start, `now`.
    assert_eq!(s.time_to_end(), (here.t + expected.duration()) - here.t);
    let first = next(&mut s);
    assert_eq!((first.p, first.v, first.a), (here.p, here.v, here.a));
    let mut last = first.t;
    let mut end = next(&mut s);
    while end.status != Status::Done {
        assert_eq!(end.status, Status::Stopping);
        for k in 0..3 {
            assert!(end.a[k].abs() <= 2.0 * (1.0 + LIMIT_RELATIVE));
        }
        last = end.t;
        end = next(&mut s);
    }
    assert!(last < here.t + expected.duration() && end.t >= here.t + expected.duration());
    assert!(end.v.iter().all(|x| *x == 0.0));
    // A stop that ends between two set-points: at the next tick the stream
    // is at rest, and a push is taken (not refused as stopping).
    let mut early = probe.clone();
    early.stop().unwrap();
    while early.time_to_end() > 0.0 {
        next(&mut early);
    }
    assert_eq!(early.status(), Status::Done);
    assert_eq!(early.push(&[0.0, 0.0, 0.0]), Ok(PushOutcome::FromRest));
    // From rest where it stopped, on to a new way point.
    assert_eq!(s.push(&[0.0, 0.0, 0.0]), Ok(PushOutcome::FromRest));
    while next(&mut s).status != Status::Done {}
    assert_eq!(next(&mut s).p, [0.0, 0.0, 0.0]);
}

#[test]
fn errors() {
    let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    let legs = vec![ThroughLeg::default(); 2];
    let new = |legs: Vec<ThroughLeg>, start: &[f64], period| {
        ThroughStream::new(legs, &lim, period, Shape::Sine, start).map(|_| ())
    };
    assert!(matches!(
        new(vec![], &[0.0], PERIOD),
        Err(Error::WrongLength {
            field: Field::Capacity,
            ..
        })
    ));
    assert!(matches!(
        new(legs.clone(), &[], PERIOD),
        Err(Error::WrongLength {
            field: Field::Dimension,
            ..
        })
    ));
    assert!(matches!(
        new(legs.clone(), &[0.0, f64::NAN], PERIOD),
        Err(Error::NotFiniteAt {
            field: Field::Start,
            index: 1,
            ..
        })
    ));
    assert!(new(legs.clone(), &[0.0], 0.0).is_err());
    let (v, a, j) = ([1.0; 2], [1.0; 2], [1.0; 2]);
    let two = MotionLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
    assert!(matches!(
        ThroughStream::new(legs.clone(), &two, PERIOD, Shape::Sine, &[0.0; 3]),
        Err(Error::WrongLength {
            field: Field::Limits,
            ..
        })
    ));
    let mut s = stream(&lim, Shape::Sine, &[0.0, 0.0], 2);
    assert!(matches!(
        s.push(&[1.0]),
        Err(Error::WrongLength {
            field: Field::Point,
            ..
        })
    ));
    assert!(matches!(
        s.push(&[1.0, f64::INFINITY]),
        Err(Error::NotFiniteAt {
            field: Field::Point,
            index: 1,
            ..
        })
    ));
    assert_eq!(s.push(&[1.0, 0.5]), Ok(PushOutcome::FromRest));
    assert_eq!(s.push(&[2.0, 1.0]), Ok(PushOutcome::Blended));
    let before = s.time_to_end();
    assert_eq!(s.push(&[0.0, 1.0]), Err(Error::WindowFull { capacity: 2 }));
    // Refused: nothing changed.
    assert_eq!((s.time_to_end(), s.queued()), (before, 2));
    // Once the arm has passed a way point there is room again.
    while s.queued() == 2 {
        next(&mut s);
    }
    assert!(s.push(&[0.0, 1.0]).is_ok());
    while next(&mut s).status != Status::Done {}
    assert_eq!(next(&mut s).p, [0.0, 1.0]);
}

/// The thesis §5.2 way points (mm), per-axis limits at the thesis's
/// (259 mm/s, 890 mm/s², 8900 mm/s³) and at those over √2 (the norms then
/// within the thesis's): the bounded rule against `plan_through`, printed
/// (design §13 quotes them); every shape faster than stopping.
#[test]
fn thesis_path_bounded_against_full_search() {
    let pts = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let r = std::f64::consts::FRAC_1_SQRT_2;
    for (name, f) in [("per axis", 1.0), ("norm / sqrt 2", r)] {
        let (v, a, j) = ([259.0 * f; 2], [890.0 * f; 2], [8900.0 * f; 2]);
        let lim = MotionLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
        for shape in Shape::ALL {
            let (mut s1, mut s2) = ([ThroughPiece::default(); 4], [ThroughPiece::default(); 4]);
            let b = plan_through_bounded(&pts, 2, &lim, shape, &mut s1).unwrap();
            let full = plan_through(&pts, 2, &lim, shape, &mut s2).unwrap();
            println!(
                "thesis 5.2 {name:13} {:13} bounded {:.4} s, plan_through {:.4} s, stopping {:.4} s: \
                 bounded / full {:.4}",
                shape.name(),
                b.duration(),
                full.duration(),
                b.stop_duration(),
                b.duration() / full.duration()
            );
            assert!(b.duration() < b.stop_duration());
        }
    }
}

/// Extreme and random inputs (bit patterns, huge and tiny coordinates,
/// every call in any order): the stream never panics (a panic fails the
/// test; debug builds also trap integer overflow).
#[test]
fn garbage_never_panics() {
    let mut rng = Rng(0xD1B5_4A32_D192_ED03);
    let specials = [
        0.0,
        -0.0,
        1e300,
        -1e300,
        1e-300,
        f64::MAX,
        f64::MIN_POSITIVE,
        1.0,
    ];
    let mut x = || -> f64 {
        let r = rng.next();
        if r > 0.5 {
            f64::from_bits(rng.0)
        } else if r > 0.0 {
            specials[(rng.0 % specials.len() as u64) as usize]
        } else {
            r * 10.0
        }
    };
    let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    for round in 0..300 {
        let dim = 1 + round % 4;
        let start: Vec<f64> = (0..dim).map(|_| x()).collect();
        let Ok(mut s) = ThroughStream::new(
            vec![ThroughLeg::default(); 1 + round % 3],
            &lim,
            PERIOD,
            Shape::ALL[round % 3],
            &start,
        ) else {
            continue;
        };
        let mut out = vec![0.0; dim];
        for step in 0..40 {
            let w: Vec<f64> = (0..dim).map(|_| x()).collect();
            let _ = s.push(&w);
            if step % 13 == 5 {
                let _ = s.stop();
            }
            for _ in 0..(step % 7) * 50 {
                let (mut v, mut a, mut j) = (out.clone(), out.clone(), out.clone());
                s.next(&mut out, &mut v, &mut a, &mut j);
            }
        }
        let _ = s.stop();
        let (mut v, mut a, mut j) = (out.clone(), out.clone(), out.clone());
        for _ in 0..2_000_000 {
            if s.next(&mut out, &mut v, &mut a, &mut j).status == Status::Done {
                break;
            }
        }
    }
}
