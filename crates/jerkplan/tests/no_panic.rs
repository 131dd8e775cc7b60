//! Bad input never panics and never yields a non-finite number (design §7):
//! random f64 bit patterns, weighted towards the special values (NaN, ±inf,
//! ±0, subnormals, 1e±300, the extremes of f64), through every public entry
//! point. Count and seed as in `properties.rs` (`JERKPLAN_CASES`,
//! `JERKPLAN_SEED`); default 200,000 requests in a release build.

#[path = "common/requests.rs"]
mod requests;

use jerkplan::{plan_segment, Limits, Segment, Shape, State};
use requests::SplitMix;

const SPECIAL: [f64; 20] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-300,
    -1e-300,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    f64::EPSILON,
    1.0,
    -1.0,
    1e-3,
    1e3,
];

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name)
        .ok()
        .and_then(|s| s.replace('_', "").parse().ok())
}

/// A garbage-or-plausible f64: raw bits, a special value, or a random
/// magnitude over the whole exponent range, any sign.
fn garbage(rng: &mut SplitMix) -> f64 {
    let pick = rng.next_u64();
    match pick % 4 {
        0 => f64::from_bits(rng.next_u64()),
        1 => SPECIAL[(pick >> 8) as usize % SPECIAL.len()],
        2 => {
            let x = 10f64.powf(-320.0 + 628.0 * rng.unit());
            if pick & 0x100 == 0 {
                x
            } else {
                -x
            }
        }
        _ => 10f64.powf(-4.0 + 8.0 * rng.unit()) * if pick & 0x100 == 0 { 1.0 } else { -1.0 },
    }
}

fn finite_state(s: &State) -> bool {
    s.p.is_finite() && s.v.is_finite() && s.a.is_finite() && s.j.is_finite()
}

fn check_ok_segment(seg: &Segment, rng: &mut SplitMix, what: &str) {
    assert!(
        seg.duration().is_finite() && seg.duration() >= 0.0,
        "{what}"
    );
    assert!(seg.peak_velocity().is_finite(), "{what}");
    for q in seg.pieces() {
        assert!(q.t0.is_finite() && q.duration.is_finite(), "{what}");
        assert!(q.coefficients.iter().all(|c| c.is_finite()), "{what}");
    }
    for c in seg.control_points() {
        assert!(
            c.t.is_finite() && c.p.is_finite() && c.v.is_finite() && c.a.is_finite(),
            "{what}"
        );
    }
    let t_end = seg.duration();
    for t in [
        garbage(rng),
        0.0,
        -0.0,
        t_end,
        0.5 * t_end,
        t_end * rng.unit(),
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        let s = seg.at(t);
        assert!(finite_state(&s), "{what} at({t}) = {s:?}");
    }
    for dt in [garbage(rng), t_end / 7.0, t_end, 1e-300, 5e-324] {
        match seg.sample_count(dt) {
            Ok(n) => assert!(n >= 1, "{what} dt={dt}"),
            Err(_) => assert!(
                dt.is_nan() || dt <= 0.0 || dt.is_infinite(),
                "{what} dt={dt}"
            ),
        }
        if let Ok(samples) = seg.samples(dt) {
            let _ = samples.size_hint();
            for s in samples.take(4) {
                assert!(
                    s.t.is_finite() && finite_state(&s.state),
                    "{what} dt={dt} {s:?}"
                );
            }
        }
    }
    // The last sample is the final instant.
    if let Ok(samples) = seg.samples(t_end.max(1e-300)) {
        if let Some(last) = samples.take(3).last() {
            assert!(finite_state(&last.state), "{what}");
        }
    }
}

#[test]
fn garbage_never_panics_nor_yields_nan() {
    let n = env_u64("JERKPLAN_CASES").unwrap_or(if cfg!(debug_assertions) {
        20_000
    } else {
        200_000
    });
    let mut rng = SplitMix(env_u64("JERKPLAN_SEED").unwrap_or(0x6761_7262_6167_6521));
    let (mut ok_limits, mut ok_plans) = (0u64, 0u64);
    for _ in 0..n {
        let (vm, am, jm) = (garbage(&mut rng), garbage(&mut rng), garbage(&mut rng));
        let lim = match Limits::new(vm, am, jm) {
            Ok(l) => {
                assert!(vm > 0.0 && am > 0.0 && jm > 0.0 && vm.is_finite());
                ok_limits += 1;
                l
            }
            Err(_) => {
                // Keep the planner busy: fall back to a sane limit set.
                match Limits::new(vm.abs(), am.abs(), jm.abs()) {
                    Ok(l) => l,
                    Err(_) => continue,
                }
            }
        };
        let (p1, p2) = (garbage(&mut rng), garbage(&mut rng));
        let vu = Shape::Sine.usable_max_velocity(&lim);
        assert!(vu.is_finite() && vu > 0.0, "{lim:?}");
        // Half the time, speeds that could be accepted.
        let mut v = [garbage(&mut rng), garbage(&mut rng)];
        if rng.next_u64() % 2 == 0 {
            let sign = if p2 >= p1 { 1.0 } else { -1.0 };
            v = [sign * vu * rng.unit(), sign * vu * rng.unit()];
        }
        // A start acceleration: garbage, zero, or within the limit.
        let a1 = match rng.next_u64() % 3 {
            0 => garbage(&mut rng),
            1 => 0.0,
            _ => lim.max_acceleration() * (2.0 * rng.unit() - 1.0),
        };
        for shape in Shape::ALL {
            let what = format!(
                "{shape:?} p1={p1:e} p2={p2:e} v1={:e} v2={:e} a1={a1:e} {lim:?}",
                v[0], v[1]
            );
            match plan_segment(p1, p2, v[0], v[1], a1, &lim, shape) {
                Ok(seg) => {
                    ok_plans += 1;
                    check_ok_segment(&seg, &mut rng, &what);
                }
                Err(jerkplan::Error::Infeasible {
                    needed_distance,
                    distance,
                    reachable_end_speed,
                }) => {
                    assert!(
                        needed_distance.is_finite()
                            && distance.is_finite()
                            && reachable_end_speed.is_finite(),
                        "{what}"
                    );
                }
                Err(e) => {
                    let _ = e.code();
                }
            }
        }
    }
    println!("{n} garbage requests: {ok_limits} valid limit sets, {ok_plans} plans Ok");
    assert!(ok_plans > 0);
}
