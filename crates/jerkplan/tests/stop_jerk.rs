//! Issue 8: `smooth` stays jerk-continuous when `stop()` brakes from the
//! next tick on a line: the stop's line starts from the arm's jerk there
//! (released at the snap of the shape's own full ramp, design §8), as a
//! push's re-plan does. Random 1/2/3/6-D paths, all way points pushed first,
//! stopped at random ticks on lines (not in blends) while the jerk is at least a fifth of
//! its limit: the first set-point after `stop()` is the one the path
//! without the stop gives at that tick (p, v, a and j), every later one
//! within the limits, and the jerk is released at the stated snap.

mod common;
use common::{norm, Rng};
use jerkplan::path::PieceKind;
use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};

const DT: f64 = 0.001;

/// One case; `Some(true)` when the stop re-planned from the tick (its
/// second set-point is not the path's), `None` when no tick with a large
/// jerk was found.
fn case<const D: usize>(rng: &mut Rng) -> Option<bool> {
    let scale = 0.1 * 100f64.powf(rng.uniform());
    let lim = Limits::new(scale, 5.0 * scale, 50.0 * scale).unwrap();
    let n = 2 + (rng.uniform() * 4.0) as usize;
    let pts: Vec<f64> = (0..n * D)
        .map(|_| (6.0 * rng.uniform() - 3.0) * scale)
        .collect();
    let mut s = Stream::new(
        ArrayBuffers::<D, 8>::new(),
        StreamLimits::Norm(lim),
        DT,
        Shape::Smooth,
        0.2 * scale,
        &pts[..D],
    )
    .unwrap();
    for w in pts[D..].chunks(D) {
        s.push(w, None, None).unwrap();
    }
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    // Run to a random tick, then on to one whose next set-point has a large
    // jerk (a clone looks one tick ahead).
    let skip = (rng.uniform() * s.time_to_end() / DT) as u64;
    for _ in 0..skip {
        s.next(&mut p, &mut v, &mut a, &mut j);
    }
    let (mut q, mut qv, mut qa, mut qj) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    loop {
        if s.status() == Status::Done {
            return None;
        }
        let mut ahead = s.clone();
        let sp = ahead.next(&mut q, &mut qv, &mut qa, &mut qj);
        let on_line = sp.piece.is_some_and(|x| x.kind == PieceKind::Line);
        if on_line && norm(&qj) >= 0.2 * lim.max_jerk() && norm(&qv) > 0.0 {
            break;
        }
        s.next(&mut p, &mut v, &mut a, &mut j);
    }
    let mut path = s.clone();
    s.stop().unwrap();
    let tol = 1.0 + LIMIT_RELATIVE;
    let mut first = true;
    // The jerk from the last set-point before `stop()` on.
    let mut jerks = vec![j];
    let mut ticks = 0;
    let mut from_tick = false;
    loop {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        path.next(&mut q, &mut qv, &mut qa, &mut qj);
        let t = sp.t;
        assert!(norm(&v) <= lim.max_velocity() * tol, "|v| at {t}");
        assert!(norm(&a) <= lim.max_acceleration() * tol, "|a| at {t}");
        assert!(norm(&j) <= lim.max_jerk() * tol, "|j| at {t}");
        if first {
            // The re-plan starts in the arm's state at that tick, jerk too.
            let close = |x: &[f64; D], y: &[f64; D], m: f64| {
                norm(&(0..D).map(|k| x[k] - y[k]).collect::<Vec<_>>()) <= 1e-9 * m
            };
            assert!(
                close(&p, &q, scale * 10.0),
                "{D}-D: p {p:?} against {q:?} at {t}"
            );
            assert!(
                close(&v, &qv, lim.max_velocity()),
                "{D}-D: v {v:?} against {qv:?}"
            );
            assert!(
                close(&a, &qa, lim.max_acceleration()),
                "{D}-D: a {a:?} against {qa:?}"
            );
            assert!(
                close(&j, &qj, lim.max_jerk()),
                "{D}-D: j {j:?} against the arm's {qj:?} at {t}"
            );
            first = false;
        }
        jerks.push(j);
        if ticks == 1 {
            // The second set-point: the path's own unless the stop re-planned
            // from the tick.
            from_tick = j != qj;
        }
        ticks += 1;
        if sp.status == Status::Done {
            break;
        }
    }
    assert!(v.iter().chain(&a).all(|x| *x == 0.0), "not at rest");
    // From the tick, the start jerk is released at the stated snap
    // S = 6·jmax²/(c²·amax) (c = 1.5 for `smooth`), linearly: while the
    // release lasts (|j|/S), the jerk changes by S·dt per tick, no more.
    let snap = 6.0 * lim.max_jerk() * lim.max_jerk() / (1.5 * 1.5 * lim.max_acceleration());
    let j_arm = norm(&jerks[1]);
    if from_tick && j_arm / snap > 2.0 * DT {
        let dj = norm(
            &(0..D)
                .map(|k| jerks[2][k] - jerks[1][k])
                .collect::<Vec<_>>(),
        );
        assert!(
            (dj - snap * DT).abs() <= 1e-6 * snap * DT,
            "{D}-D: the jerk changes by {dj} in the release's first tick (S·dt = {})",
            snap * DT
        );
    }
    Some(from_tick)
}

#[test]
fn smooth_stop_from_a_tick_starts_from_the_arms_jerk() {
    let mut rng = Rng(0x0BAD_5EED_1234_5678);
    let (mut cases, mut braked) = (0, 0);
    for i in 0..800 {
        let r = match i % 4 {
            0 => case::<1>(&mut rng),
            1 => case::<2>(&mut rng),
            2 => case::<3>(&mut rng),
            _ => case::<6>(&mut rng),
        };
        if let Some(b) = r {
            cases += 1;
            braked += usize::from(b);
        }
    }
    eprintln!("{braked} of {cases} smooth stops braked from the tick");
    // The tick's stop must have been exercised, not skipped (most ticks
    // with a large jerk are in ramps, where the stop from the ramp's end
    // is the quicker one or the stop does not fit on the line).
    assert!(cases >= 400 && braked >= 10, "{braked} of {cases}");
}
