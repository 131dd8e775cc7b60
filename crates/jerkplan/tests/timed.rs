//! Prescribed durations and velocity control (design §9): hand-computed
//! cases, then random any-state requests (every shape, starts inside and
//! outside the limits) planned at random durations at and above the
//! minimum, inside and at the ends of the blocked interval, each checked
//! as a trajectory (`common::check_any`: limits, continuity, exact start
//! and end) and for ending at exactly `next_reachable(T)`; then wild
//! inputs, which must never panic.
//!
//! Count and seed: `JERKPLAN_TIMED_CASES` (default 20,000 requests per
//! shape) and `JERKPLAN_SEED`. Figures print with `--nocapture`:
//!
//! ```text
//! cargo test --release -p jerkplan --test timed -- --nocapture
//! ```

mod common;
#[path = "common/requests.rs"]
mod requests;

use common::check_any;
use jerkplan::{
    plan_segment_from, plan_segment_timed, plan_velocity, plan_velocity_timed, reachable_durations,
    reachable_velocity_durations, Error, Field, Limits, Shape, State,
};
use requests::{make_anystate_request, SplitMix};

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name)
        .ok()
        .and_then(|s| s.replace('_', "").parse().ok())
}

const SHAPES: [Shape; 3] = [Shape::ConstantJerk, Shape::Sine, Shape::Smooth];

/// Rest to rest over D = 2 with vmax = amax = jmax = 1 (constant jerk):
/// the ramp 0 → 1 lasts 2 s (0 → amax → 0 in 1 s each) and covers 1, so
/// the minimum is 4 s with no cruise. At T = 6 the two ramps are pulses of
/// peak α to v_p = α² (each 2α s, covering v_p·α = α³) with a cruise of
/// (2 − 2α³)/α²: T = 4α + (2 − 2α³)/α² = 2α + 2/α², so α³ − 3α² + 1 = 0,
/// α = 0.652703644666139 (the root in (0, 1)).
#[test]
fn rest_to_rest_lower_cruise() {
    let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
    let start = State::default();
    let r = reachable_durations(&start, 2.0, 0.0, &lim, Shape::ConstantJerk).unwrap();
    assert!((r.minimum - 4.0).abs() < 1e-12, "{r:?}");
    assert_eq!(r.blocked, None);
    let seg = plan_segment_timed(&start, 2.0, 0.0, &lim, Shape::ConstantJerk, 6.0).unwrap();
    assert_eq!(seg.duration(), 6.0);
    assert!(!seg.duration_moved());
    let alpha: f64 = 0.652_703_644_666_139;
    assert!((alpha.powi(3) - 3.0 * alpha * alpha + 1.0).abs() < 1e-14);
    assert!(
        (seg.peak_velocity() - alpha * alpha).abs() < 1e-9,
        "{}",
        seg.peak_velocity()
    );
    check_any(&seg, 0.0, 2.0, 0.0, 0.0, 0.0, &lim, 16);
    // Below the minimum: an error naming `duration`.
    let e = plan_segment_timed(&start, 2.0, 0.0, &lim, Shape::ConstantJerk, 3.0).unwrap_err();
    assert_eq!(
        e,
        Error::DurationBelowMinimum {
            value: 3.0,
            minimum: r.minimum
        }
    );
    assert_eq!(e.field(), Some(Field::Duration));
    assert!(e.to_string().starts_with("duration = 3.0 is below"), "{e}");
    // At the minimum: the time-optimal plan itself.
    let opt = plan_segment_timed(&start, 2.0, 0.0, &lim, Shape::ConstantJerk, r.minimum).unwrap();
    assert_eq!(opt.duration(), r.minimum);
}

/// Velocity control 0 → 1 with amax = jmax = 1: ramp 0 → 1 → 0 in 2 s
/// (no hold). The stop from (v, a) = (1, 1): a → 0 takes 1 s and adds 0.5
/// (v = 1.5); a pulse 0 → −A → 0 without hold removes A² (c = 1), and
/// 1.5 > amax² = 1, so A = amax: the ramps remove 0.5 each (1 s each) and
/// the hold at −1 the remaining 0.5 (0.5 s): 1 + 1 + 0.5 + 1 = 3.5 s.
#[test]
fn velocity_hand_cases() {
    let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
    let up = plan_velocity(&State::default(), 1.0, &lim, Shape::ConstantJerk).unwrap();
    assert!((up.duration() - 2.0).abs() < 1e-12);
    // Distance: average speed 0.5 over 2 s.
    assert!((up.at(up.duration()).p - 1.0).abs() < 1e-12);
    let start = State {
        p: 0.0,
        v: 0.5,
        a: 1.0,
        j: 0.0,
    };
    let stop = plan_velocity(&start, 0.0, &lim, Shape::ConstantJerk).unwrap();
    assert!((stop.duration() - 3.0).abs() < 1e-12, "{}", stop.duration());
    let end = stop.at(stop.duration());
    assert_eq!((end.v, end.a), (0.0, 0.0));
    let r = reachable_velocity_durations(&start, 0.0, &lim, Shape::ConstantJerk).unwrap();
    assert_eq!(r.minimum, stop.duration());
    let slow = plan_velocity_timed(&start, 0.0, &lim, Shape::ConstantJerk, 5.0).unwrap();
    assert_eq!(slow.duration(), 5.0);
    assert_eq!(slow.at(5.0).p, end.p);
    assert!(matches!(
        plan_velocity_timed(&start, 0.0, &lim, Shape::ConstantJerk, 2.0),
        Err(Error::DurationBelowMinimum { .. })
    ));
}

/// Design §9's fallbacks (a slower plan than `next_reachable(T)`) measured
/// with the default seed and count, per shape of `SHAPES` (of 43,064,
/// 48,736 and 43,032 prescribed durations). Sine was 3 of 44,336 until its
/// minimum-time plan also tried every ramp the variant from a start above
/// the usable speed (design §8): more of its starts got a blocked interval
/// (1,559 of the 20,000), each adding durations and a random draw,
/// so the requests after the first differ; all 7 fallbacks are of
/// requests without a blocked interval, whose timed plans that change
/// does not touch.
const FALLBACKS_MEASURED: [u64; 3] = [1, 7, 1];

#[derive(Default, Debug)]
struct Counts {
    requests: u64,
    refused: u64,
    timed: u64,
    blocked: u64,
    moved: u64,
    /// Not at next_reachable(T): a slower plan, or not planned.
    fallback: u64,
    max_iterations: u32,
    worst_minimum_vs_segment: f64,
}

/// Random any-state requests at random prescribed durations.
#[test]
fn random_timed_requests_end_exactly() {
    let n = env_u64("JERKPLAN_TIMED_CASES").unwrap_or(20_000);
    let seed = env_u64("JERKPLAN_SEED").unwrap_or(9);
    for shape in SHAPES {
        let mut rng = SplitMix(seed);
        let mut c = Counts::default();
        for i in 0..n {
            let r = make_anystate_request(rng.raw(), i % 4 == 0);
            c.requests += 1;
            let start = State {
                p: r.p1,
                v: r.v1,
                a: r.a1,
                j: 0.0,
            };
            let Ok(reach) = reachable_durations(&start, r.p2, r.v2, &r.limits, shape) else {
                // Refused only where the untimed planner refuses too.
                assert!(
                    plan_segment_from(&start, r.p2, r.v2, &r.limits, shape).is_err(),
                    "{r:?}"
                );
                c.refused += 1;
                continue;
            };
            // The minimum is the any-state family's (design §9): for
            // constant-jerk the time-optimal duration `plan_segment` gives
            // too; for sine and smooth, where `plan_segment` plans the
            // thesis's monotone segment, their difference is printed.
            if let Ok(seg) = plan_segment_from(&start, r.p2, r.v2, &r.limits, shape) {
                let rel = (reach.minimum - seg.duration()).abs() / seg.duration().max(1e-300);
                c.worst_minimum_vs_segment = c.worst_minimum_vs_segment.max(rel);
            }
            let mut durations = vec![reach.minimum, reach.minimum * (1.0 + 3.0 * rng.unit())];
            if i % 8 == 0 {
                durations.push(reach.minimum * 1e3);
            }
            if let Some((lo, hi)) = reach.blocked {
                c.blocked += 1;
                durations.extend([lo, hi, lo + (hi - lo) * rng.unit(), hi * 1.01]);
            }
            for t in durations {
                let want = reach.next_reachable(t);
                let seg = match plan_segment_timed(&start, r.p2, r.v2, &r.limits, shape, t) {
                    Ok(seg) => seg,
                    // Known limit (design §9): no plan of the cruise family
                    // and none slower; counted with the fallbacks.
                    Err(Error::OutOfRange) => {
                        c.fallback += 1;
                        c.timed += 1;
                        if std::env::var_os("JERKPLAN_TIMED_VERBOSE").is_some() {
                            println!("  not planned: T = {t}, {reach:?}, {r:?}");
                        }
                        continue;
                    }
                    Err(e) => panic!("{e}: T = {t}, {reach:?}, {r:?}"),
                };
                c.timed += 1;
                c.max_iterations = c.max_iterations.max(seg.solver_iterations());
                if seg.duration() != want {
                    // The documented fallback (design §9): a slower plan of
                    // the family, and the segment says it moved.
                    assert!(seg.duration() > want && seg.duration_moved(), "{r:?}");
                    c.fallback += 1;
                    if std::env::var_os("JERKPLAN_TIMED_VERBOSE").is_some() {
                        println!(
                            "  not reached: T = {t}, got {}, {reach:?}, {r:?}",
                            seg.duration()
                        );
                    }
                }
                if seg.duration_moved() {
                    c.moved += 1;
                }
                assert_eq!(seg.requested_duration(), Some(t));
                assert_eq!(seg.duration_moved(), seg.duration() != t);
                check_any(&seg, r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, 4);
            }
        }
        println!("{shape:?}: {c:?}");
        // Prescribed durations end at exactly next_reachable(T) but for
        // the fallback of design §9, measured at FALLBACKS_MEASURED of
        // about 43,000 (default seed and count): fail above that rate
        // (rounded up), so a regression of one plan shows.
        let k = SHAPES.iter().position(|s| *s == shape).unwrap_or(0);
        let allowed = (FALLBACKS_MEASURED[k] as f64 * c.timed as f64 / 43_000.0).ceil() as u64;
        assert!(c.fallback <= allowed, "{shape:?}: {c:?}, at most {allowed}");
        if shape == Shape::ConstantJerk {
            assert!(c.worst_minimum_vs_segment <= 1e-9, "{c:?}");
        }
    }
}

/// Velocity control from random states (inside and outside the limits),
/// untimed and timed: exact end velocity and zero acceleration, limits,
/// and for the stop the end at rest.
#[test]
fn random_velocity_requests() {
    let n = env_u64("JERKPLAN_TIMED_CASES").unwrap_or(20_000);
    let seed = env_u64("JERKPLAN_SEED").unwrap_or(9);
    for shape in SHAPES {
        let mut rng = SplitMix(seed ^ 0x5eed);
        let (mut planned, mut refused) = (0u64, 0u64);
        for i in 0..n {
            let r = make_anystate_request(rng.raw(), i % 4 == 0);
            let v2 = if i % 3 == 0 { 0.0 } else { r.v2 };
            let start = State {
                p: r.p1,
                v: r.v1,
                a: r.a1,
                j: 0.0,
            };
            let seg = match plan_velocity(&start, v2, &r.limits, shape) {
                Ok(seg) => seg,
                // Sine holds its target speed below vmax by its quintic's
                // overshoot (design §9).
                Err(Error::SpeedAboveLimit { limit, .. })
                    if shape == Shape::Sine && v2.abs() > limit =>
                {
                    refused += 1;
                    continue;
                }
                Err(e) => panic!("{e}: {r:?}"),
            };
            let p_end = seg.at(seg.duration()).p;
            check_any(&seg, r.p1, p_end, r.v1, v2, r.a1, &r.limits, 4);
            let t = seg.duration() * (1.0 + 2.0 * rng.unit());
            let timed = plan_velocity_timed(&start, v2, &r.limits, shape, t)
                .unwrap_or_else(|e| panic!("{e}: T = {t}, {r:?}"));
            assert_eq!(timed.duration(), t);
            let p_end = timed.at(t).p;
            check_any(&timed, r.p1, p_end, r.v1, v2, r.a1, &r.limits, 4);
            planned += 2;
        }
        println!("{shape:?}: {planned} velocity plans, {refused} refused (sine, v2 above its usable speed)");
    }
}

/// Wild inputs (non-finite, huge, subnormal) through every function of
/// design §9: an error or a finite plan, never a panic.
#[test]
fn wild_inputs_never_panic() {
    let n = env_u64("JERKPLAN_TIMED_CASES").unwrap_or(20_000);
    let mut rng = SplitMix(env_u64("JERKPLAN_SEED").unwrap_or(9) ^ 0xbad);
    let special = [
        f64::NAN,
        f64::INFINITY,
        -0.0,
        5e-324,
        1e-300,
        1e300,
        f64::MAX,
        -1.0,
        1.0,
    ];
    let wild = |rng: &mut SplitMix| -> f64 {
        let pick = rng.next_u64();
        match pick % 3 {
            0 => f64::from_bits(rng.next_u64()),
            1 => special[(pick >> 8) as usize % special.len()],
            _ => 10f64.powf(-6.0 + 12.0 * rng.unit()) * if pick & 256 == 0 { 1.0 } else { -1.0 },
        }
    };
    let lims = [
        Limits::new(1.0, 1.0, 1.0).unwrap(),
        Limits::new(1e-3, 1e3, 1e-3).unwrap(),
        Limits::new(1e3, 1e-3, 1e3).unwrap(),
    ];
    let mut ok = 0u64;
    for i in 0..n {
        let shape = SHAPES[i as usize % 3];
        let lim = &lims[(i / 3) as usize % 3];
        let start = State {
            p: wild(&mut rng),
            v: wild(&mut rng),
            a: wild(&mut rng),
            j: wild(&mut rng),
        };
        let (p2, v2, t) = (wild(&mut rng), wild(&mut rng), wild(&mut rng));
        let results = [
            plan_segment_timed(&start, p2, v2, lim, shape, t),
            plan_velocity(&start, v2, lim, shape),
            plan_velocity_timed(&start, v2, lim, shape, t),
        ];
        let _ = reachable_durations(&start, p2, v2, lim, shape);
        let _ = reachable_velocity_durations(&start, v2, lim, shape);
        for (which, seg) in results.into_iter().enumerate() {
            let Ok(seg) = seg else { continue };
            ok += 1;
            assert!(seg.duration().is_finite());
            for k in 0..=8 {
                let s = seg.at(seg.duration() * k as f64 / 8.0);
                assert!(
                    s.p.is_finite() && s.v.is_finite() && s.a.is_finite(),
                    "{which}: {start:?} p2 {p2} v2 {v2} T {t} {lim:?} {shape:?}: {s:?} at {k}/8"
                );
            }
        }
    }
    println!("wild inputs: {n} requests, {ok} plans");
}

/// The same through proptest's `f64` strategy (every class of double:
/// normal, subnormal, zero, infinite, NaN, both signs) for every argument,
/// limits included: an error or a finite plan, never a panic.
#[test]
fn proptest_wild_inputs_never_panic() {
    use proptest::num::f64::ANY;
    use proptest::prelude::*;
    use proptest::test_runner::{Config, TestRunner};
    let cases = env_u64("JERKPLAN_TIMED_CASES").unwrap_or(20_000) as u32;
    // A fixed seed (`JERKPLAN_SEED` for another), so every run meets the
    // same inputs; `JERKPLAN_TIMED_CASES` for more of them.
    let seed = env_u64("JERKPLAN_SEED").unwrap_or(0x7469_6d65_6421);
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed),
        ..Config::default()
    });
    let inputs = (
        prop::array::uniform4(ANY),
        prop::array::uniform3(ANY),
        prop::array::uniform3(ANY),
        0usize..3,
    );
    runner
        .run(&inputs, |([p, v, a, j], [p2, v2, t], [vm, am, jm], k)| {
            // Limits out of their range are refused by `Limits::new`; the
            // request is then tried under unit limits.
            let lim = Limits::new(vm.abs(), am.abs(), jm.abs())
                .or_else(|_| Limits::new(1.0, 1.0, 1.0))
                .map_err(|e| TestCaseError::fail(e.to_string()))?;
            let shape = SHAPES[k];
            let start = State { p, v, a, j };
            for seg in [
                plan_segment_timed(&start, p2, v2, &lim, shape, t),
                plan_velocity_timed(&start, v2, &lim, shape, t),
            ]
            .into_iter()
            .flatten()
            {
                prop_assert!(seg.duration().is_finite());
                let end = seg.at(seg.duration());
                prop_assert!(end.p.is_finite() && end.v.is_finite());
            }
            let _ = reachable_durations(&start, p2, v2, &lim, shape);
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
}
