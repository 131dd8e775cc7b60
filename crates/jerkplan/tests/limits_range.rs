//! The range `Limits::new` accepts is the range the planner can plan with:
//! seeded random limits, log-uniform over 1e±300, either refused with
//! `LimitOutOfRange` naming a limit outside the range it reports, or every
//! rest-to-rest request over a distance within 1e±6 of `vmax²/amax` plans
//! in every shape, and within the limits (design §7).
//!
//! `JERKPLAN_LIMITS_CASES` sets the number of random limits (default 20,000).

mod common;

#[path = "common/requests.rs"]
mod requests;

use jerkplan::limits::{acceleration_range, jerk_range, DERIVED_MAX, DERIVED_MIN};
use jerkplan::{plan_segment, Error, Field, Limits, Shape};
use requests::SplitMix;

fn cases() -> usize {
    std::env::var("JERKPLAN_LIMITS_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000)
}

/// 10^x for x uniform in [-300, 300].
fn log_uniform(rng: &mut SplitMix) -> f64 {
    10f64.powf(-300.0 + 600.0 * rng.unit())
}

#[test]
fn accepted_limits_plan_and_refused_ones_name_the_limit() {
    let mut rng = SplitMix(0x11_0004);
    let (mut accepted, mut refused, mut plans) = (0usize, 0usize, 0usize);
    for _ in 0..cases() {
        // Near the accepted range half of the time, so both sides are seen.
        let (v, a, j) = if rng.unit() < 0.5 {
            (
                log_uniform(&mut rng),
                log_uniform(&mut rng),
                log_uniform(&mut rng),
            )
        } else {
            let v = 10f64.powf(-100.0 + 200.0 * rng.unit());
            let a = v * 10f64.powf(-60.0 + 120.0 * rng.unit());
            let j = a * 10f64.powf(-60.0 + 120.0 * rng.unit());
            (v, a, j)
        };
        match Limits::new(v, a, j) {
            Ok(lim) => {
                accepted += 1;
                let natural = v * v / a;
                for scale in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
                    for shape in Shape::ALL {
                        let d = natural * scale;
                        let seg = plan_segment(0.0, d, 0.0, 0.0, 0.0, &lim, shape);
                        let seg = seg.unwrap_or_else(|e| {
                            panic!("Limits({v:e}, {a:e}, {j:e}) accepted, D = {d:e} {shape:?}: {e}")
                        });
                        common::check_segment(&seg, 0.0, d, 0.0, 0.0, &lim, 4);
                        plans += 1;
                    }
                }
            }
            Err(Error::LimitOutOfRange {
                field,
                value,
                min,
                max,
            }) => {
                refused += 1;
                assert!(
                    !(min..=max).contains(&value),
                    "{field:?} {value:e} in [{min:e}, {max:e}]"
                );
                let (lo, hi) = match field {
                    Field::MaxVelocity => (DERIVED_MIN, DERIVED_MAX),
                    Field::MaxAcceleration => acceleration_range(v),
                    Field::MaxJerk => jerk_range(a),
                    other => panic!("unexpected field {other:?}"),
                };
                assert_eq!((min, max), (lo, hi));
                assert!(min <= max, "empty range for {field:?}");
            }
            Err(e) => panic!("Limits({v:e}, {a:e}, {j:e}): {e}"),
        }
    }
    println!("limits: {accepted} accepted ({plans} plans, all within limits), {refused} refused");
    assert!(accepted > 0 && refused > 0);
}

/// The example, and the thesis limits (design §5.1) well inside.
#[test]
fn jerk_of_1e150_is_refused_naming_jmax() {
    let r = Limits::new(1.0, 2.0, 1e150);
    let Err(Error::LimitOutOfRange {
        field: Field::MaxJerk,
        value,
        min,
        max,
    }) = r
    else {
        panic!("{r:?}")
    };
    assert_eq!(value, 1e150);
    // jmax³/amax² ≤ 1e100 with amax = 2: jmax ≤ cbrt(4e100) ≈ 1.587e33.
    assert!((max - 4e100f64.cbrt()).abs() <= 1e-12 * max, "{max:e}");
    assert!(min <= 1e-33);
    assert!(Limits::new(444.5, 2540.0, 79760.0).is_ok());
}

/// Per-axis limits follow the same rule, axis by axis: random axes, each
/// accepted or refused exactly as `Limits::new` treats that axis's three
/// limits, and a refusal names the first such axis, its limit and the
/// same range.
#[test]
fn axis_limits_follow_the_rule_of_limits_new_axis_by_axis() {
    use jerkplan::path::AxisLimits;
    let mut rng = SplitMix(0x11_0006);
    let (mut accepted, mut refused) = (0usize, 0usize);
    for _ in 0..cases() / 10 {
        let mut lims = [[0.0f64; 3]; 3];
        for axis in lims.iter_mut() {
            let v = 10f64.powf(-100.0 + 200.0 * rng.unit());
            let a = v * 10f64.powf(-60.0 + 120.0 * rng.unit());
            let j = a * 10f64.powf(-60.0 + 120.0 * rng.unit());
            *axis = [v, a, j];
        }
        let (v, a, j) = (lims.map(|l| l[0]), lims.map(|l| l[1]), lims.map(|l| l[2]));
        let first_bad = lims
            .iter()
            .position(|l| Limits::new(l[0], l[1], l[2]).is_err());
        match (AxisLimits::new(&v, &a, &j), first_bad) {
            (Ok(_), None) => accepted += 1,
            (
                Err(Error::LimitOutOfRangeAt {
                    field,
                    index,
                    value,
                    min,
                    max,
                }),
                Some(bad),
            ) => {
                refused += 1;
                assert_eq!(index, bad);
                let l = lims[bad];
                let Err(Error::LimitOutOfRange {
                    field: f1,
                    value: v1,
                    min: lo,
                    max: hi,
                }) = Limits::new(l[0], l[1], l[2])
                else {
                    panic!("axis {bad}: {l:?}")
                };
                let same = match field {
                    Field::AxisMaxVelocity => Field::MaxVelocity,
                    Field::AxisMaxAcceleration => Field::MaxAcceleration,
                    Field::AxisMaxJerk => Field::MaxJerk,
                    other => panic!("unexpected field {other:?}"),
                };
                assert_eq!((same, value, min, max), (f1, v1, lo, hi));
            }
            (r, bad) => panic!("{lims:?}: {r:?}, first axis Limits::new refuses: {bad:?}"),
        }
    }
    println!("axis limits: {accepted} accepted, {refused} refused");
    assert!(accepted > 0 && refused > 0);
}
