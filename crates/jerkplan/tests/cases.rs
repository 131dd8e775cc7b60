//! Hand-computed cases with the thesis §5.1 limits (mm, s).

mod common;

use common::{check_any, check_segment};
use core::f64::consts::PI;
use jerkplan::{plan_segment, Case, Error, Field, Limits, Shape};

fn thesis() -> Limits {
    Limits::new(444.5, 2540.0, 79760.0).unwrap()
}

#[test]
fn thesis_figure_cases_every_shape() {
    let lim = thesis();
    // Rest to rest. With constant jerk: T_max = 2540/79760 = 31.8 ms, a full
    // acceleration pulse gains 2540·0.0318 = 80.9 mm/s, so reaching 444.5
    // takes 0.175 + 0.0318 s and 38.9 mm each way: 300 mm reaches both
    // limits, 50 mm only amax, 5 mm neither (a pulse to amax and back
    // from rest needs 2·amax·T_max² = 5.1 mm per direction).
    for shape in Shape::ALL {
        for (d, case) in [
            (300.0, Case::ReachesAmaxAndVmax),
            (50.0, Case::ReachesAmax),
            (5.0, Case::ReachesNeither),
        ] {
            let seg = plan_segment(0.0, d, 0.0, 0.0, 0.0, &lim, shape).unwrap();
            assert_eq!(seg.case(), case, "{shape:?} {d}");
            check_segment(&seg, 0.0, d, 0.0, 0.0, &lim, 200);
        }
    }
}

#[test]
fn constant_jerk_rest_to_rest_closed_form() {
    // Classic S-curve with vmax reached: T = D/v + v/a + a/j.
    let lim = thesis();
    let seg = plan_segment(0.0, 300.0, 0.0, 0.0, 0.0, &lim, Shape::ConstantJerk).unwrap();
    let t = 300.0 / 444.5 + 444.5 / 2540.0 + 2540.0 / 79760.0;
    assert!(
        (seg.duration() - t).abs() < 1e-12 * t,
        "{} vs {t}",
        seg.duration()
    );
    assert_eq!(seg.control_points().len(), 8);
    // Neither limit reached, rest to rest: four jerk phases of T each with
    // D = 2·j·T³ → T = (D/(2j))^(1/3), total 4T.
    let seg = plan_segment(0.0, 5.0, 0.0, 0.0, 0.0, &lim, Shape::ConstantJerk).unwrap();
    let tj = (5.0_f64 / (2.0 * 79760.0)).cbrt();
    assert!((seg.duration() - 4.0 * tj).abs() < 1e-12);
    assert_eq!(seg.control_points().len(), 5);
}

#[test]
fn sine_ramp_time_is_eq_2() {
    // The sine shape plans with amax/(1 + 4.8923e-4): dt_max = π·a/(2j).
    let lim = thesis();
    let seg = plan_segment(0.0, 300.0, 0.0, 0.0, 0.0, &lim, Shape::Sine).unwrap();
    let a = Shape::Sine.usable_max_acceleration(2540.0);
    let dt_max = PI * a / (2.0 * 79760.0);
    let first = seg.pieces()[0];
    assert!((first.duration - dt_max).abs() < 1e-15);
    // Its end speed is va = a·dt_max/2 (eq. 3).
    let cp = seg.control_points()[1];
    assert!((cp.v - a * dt_max / 2.0).abs() < 1e-12);
    assert!((cp.a - a).abs() < 1e-12);
}

#[test]
fn linear_when_both_speeds_are_the_cruise() {
    let lim = thesis();
    let v = Shape::Smooth.usable_max_velocity(&lim);
    let seg = plan_segment(1.0, 101.0, v, v, 0.0, &lim, Shape::Smooth).unwrap();
    assert_eq!(seg.case(), Case::Linear);
    assert_eq!(seg.pieces().len(), 1);
    assert!((seg.duration() - 100.0 / v).abs() < 1e-12);
    let c = seg.pieces()[0].coefficients;
    assert_eq!(&c[2..], &[0.0; 4]);
}

#[test]
fn empty_segment() {
    let lim = thesis();
    for v in [0.0, 10.0] {
        let seg = plan_segment(3.0, 3.0, v, v, 0.0, &lim, Shape::Sine).unwrap();
        assert_eq!(seg.case(), Case::Empty);
        assert_eq!(seg.duration(), 0.0);
        assert_eq!(seg.control_points().len(), 2);
        let s: Vec<_> = seg.samples(0.001).unwrap().collect();
        assert_eq!(s.len(), 1);
        assert_eq!(s[0].state.p, 3.0);
    }
}

#[test]
fn mirror_and_time_reversal() {
    let lim = thesis();
    for shape in Shape::ALL {
        let fwd = plan_segment(0.0, 40.0, 100.0, 20.0, 0.0, &lim, shape).unwrap();
        let mir = plan_segment(0.0, -40.0, -100.0, -20.0, 0.0, &lim, shape).unwrap();
        let rev = plan_segment(0.0, 40.0, 20.0, 100.0, 0.0, &lim, shape).unwrap();
        assert_eq!(fwd.duration(), mir.duration());
        assert!((fwd.duration() - rev.duration()).abs() < 1e-13);
        check_segment(&fwd, 0.0, 40.0, 100.0, 20.0, &lim, 100);
        check_segment(&mir, 0.0, -40.0, -100.0, -20.0, &lim, 100);
        let t_end = fwd.duration();
        for k in 0..=50 {
            let t = t_end * k as f64 / 50.0;
            let (f, m, r) = (fwd.at(t), mir.at(t), rev.at(t_end - t));
            assert!((f.p + m.p).abs() < 1e-12 && (f.v + m.v).abs() < 1e-12);
            // Time reversal: p_rev(T − t) = D − p(t), same speed.
            assert!((r.p - (40.0 - f.p)).abs() < 1e-9, "{shape:?} t={t}");
            assert!((r.v - f.v).abs() < 1e-8);
        }
    }
}

/// Requests the thesis's monotone segment refused (design §4) now plan from
/// any state (design §8), every shape, and keep the design §7 promises.
#[test]
fn formerly_refused_requests_plan() {
    let lim = thesis();
    let cases = [
        // From rest, 1 mm cannot reach 400 mm/s: pass the target, come back.
        (0.0, 1.0, 0.0, 400.0, 0.0),
        // Cannot stop from 400 mm/s in 1 mm (mirrored): overshoot, return.
        (0.0, -1.0, -400.0, 0.0, 0.0),
        // Moving away from the target: reverse.
        (0.0, 1.0, -5.0, 0.0, 0.0),
        // A target velocity of the other sign.
        (0.0, 1.0, 0.0, -5.0, 0.0),
        // D = 0 with a speed change, and D = 0 while moving.
        (2.0, 2.0, 0.0, 10.0, 0.0),
        (2.0, 2.0, 100.0, 0.0, 0.0),
        // A start above vmax: braked into the limit first.
        (0.0, 1.0, 500.0, 0.0, 0.0),
        // vmax itself (sine: above its usable speed).
        (0.0, 100.0, 444.5, 0.0, 0.0),
        (0.0, 100.0, 0.0, 444.5, 0.0),
        // A start acceleration, at and beyond amax.
        (0.0, 100.0, 200.0, -444.5, 2540.0),
        (0.0, 10.0, 100.0, 0.0, -3000.0),
    ];
    for shape in Shape::ALL {
        for (p1, p2, v1, v2, a1) in cases {
            let seg = plan_segment(p1, p2, v1, v2, a1, &lim, shape)
                .unwrap_or_else(|e| panic!("{shape:?} {p1} {p2} {v1} {v2} {a1}: {e:?}"));
            check_any(&seg, p1, p2, v1, v2, a1, &lim, 400);
        }
    }
}

/// What is still refused: a target speed beyond vmax (no plan can end
/// there inside the limits), non-finite input, bad limits.
#[test]
fn remaining_refusals() {
    let lim = thesis();
    assert!(matches!(
        plan_segment(0.0, 1.0, 0.0, 500.0, 0.0, &lim, Shape::Sine),
        Err(Error::SpeedAboveLimit {
            field: Field::EndVelocity,
            ..
        })
    ));
    assert!(matches!(
        plan_segment(f64::NAN, 1.0, 0.0, 0.0, 0.0, &lim, Shape::Sine),
        Err(Error::NotFinite {
            field: Field::StartPosition,
            value,
        }) if value.is_nan()
    ));
    assert_eq!(
        plan_segment(0.0, 1.0, 0.0, 0.0, f64::INFINITY, &lim, Shape::Sine),
        Err(Error::NotFinite {
            field: Field::StartAcceleration,
            value: f64::INFINITY,
        })
    );
    assert!(matches!(
        Limits::new(1.0, 0.0, 1.0),
        Err(Error::NotPositive {
            field: Field::MaxAcceleration,
            ..
        })
    ));
    assert!(matches!(
        Limits::new(f64::INFINITY, 1.0, 1.0),
        Err(Error::NotFinite {
            field: Field::MaxVelocity,
            value: f64::INFINITY,
        })
    ));
}

#[test]
fn sine_boundary_speed_headroom() {
    // The usable limit (vmax less the quintic's 8.1e-6·A·T overshoot) is
    // planned by the thesis's segment and never exceeded; vmax itself is
    // planned from any state, its ramps near vmax by the zero-end-jerk
    // variant quintic (module `anystate`), and never exceeded either.
    let lim = thesis();
    let v = Shape::Sine.usable_max_velocity(&lim);
    let seg = plan_segment(0.0, 100.0, v, 0.0, 0.0, &lim, Shape::Sine).unwrap();
    check_segment(&seg, 0.0, 100.0, v, 0.0, &lim, 400);
    let seg = plan_segment(0.0, 100.0, 444.5, 0.0, 0.0, &lim, Shape::Sine).unwrap();
    check_any(&seg, 0.0, 100.0, 444.5, 0.0, 0.0, &lim, 400);
    assert!(plan_segment(0.0, 100.0, 444.5, 0.0, 0.0, &lim, Shape::Smooth).is_ok());
}

/// A smooth start with jerk: the profile starts from the full state and is
/// jerk-continuous (the start jerk released at the stated snap).
#[test]
fn smooth_starts_from_a_jerk() {
    let lim = thesis();
    let start = jerkplan::State {
        p: 0.0,
        v: 100.0,
        a: 1000.0,
        j: 50_000.0,
    };
    let seg = jerkplan::plan_segment_from(&start, 50.0, 0.0, &lim, Shape::Smooth).unwrap();
    assert_eq!(seg.phases()[0], jerkplan::Phase::StartJerkRelease);
    let s0 = seg.at(0.0);
    assert_eq!((s0.p, s0.v, s0.a, s0.j), (0.0, 100.0, 1000.0, 50_000.0));
    check_any(&seg, 0.0, 50.0, 100.0, 0.0, 1000.0, &lim, 400);
    // Jerk-continuous: at every control point both sides agree.
    let pieces = seg.pieces();
    for w in pieces.windows(2) {
        let end = w[0].at_local(w[0].duration).j;
        let next = w[1].at_local(0.0).j;
        assert!(
            (end - next).abs() <= 1e-6 * lim.max_jerk(),
            "{end} vs {next}"
        );
    }
}

#[test]
fn sampler_ticks_and_final_instant() {
    let lim = thesis();
    let seg = plan_segment(0.0, 50.0, 0.0, 0.0, 0.0, &lim, Shape::Sine).unwrap();
    let dt = 0.001;
    let s: Vec<_> = seg.samples(dt).unwrap().collect();
    assert_eq!(s.len() as u64, seg.sample_count(dt).unwrap());
    for (k, x) in s[..s.len() - 1].iter().enumerate() {
        assert_eq!(x.t, k as f64 * dt);
        assert!(x.t < seg.duration());
        assert_eq!(x.state, seg.at(x.t));
    }
    assert_eq!(s.last().unwrap().t, seg.duration());
    assert!(matches!(
        seg.samples(0.0),
        Err(Error::NotPositive {
            field: Field::Period,
            ..
        })
    ));
    assert!(matches!(
        seg.samples(f64::NAN),
        Err(Error::NotFinite {
            field: Field::Period,
            ..
        })
    ));
}

#[test]
fn tiny_distances_keep_full_precision() {
    // Rest to rest, neither limit reached: T = 4·(D/(2j))^(1/3) with
    // constant jerk. The peak solve works on ln(sqrt(v_peak)), so a root of
    // 1e-150 converges as fast as one of 1.
    let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
    for d in [1e-300, 1e-100, 1e-20, 1e-6] {
        let seg = plan_segment(0.0, d, 0.0, 0.0, 0.0, &lim, Shape::ConstantJerk).unwrap();
        let t = 4.0 * (d / 2.0_f64).cbrt();
        assert!(
            (seg.duration() - t).abs() <= 1e-12 * t,
            "D = {d}: {} vs {t}",
            seg.duration()
        );
        assert_eq!(seg.control_points().len(), 5, "D = {d}");
        assert_eq!(seg.control_points()[0].p, 0.0);
        assert!(seg.solver_iterations() <= 8);
        check_segment(&seg, 0.0, d, 0.0, 0.0, &lim, 50);
    }
}

#[test]
fn phases_name_each_quintic() {
    use jerkplan::Phase::*;
    let lim = thesis();
    // Both limits reached: ramp up, hold amax, ramp down, cruise, and back.
    let seg = plan_segment(0.0, 300.0, 0.0, 0.0, 0.0, &lim, Shape::Sine).unwrap();
    assert_eq!(
        seg.phases(),
        &[
            AccelerationRampUp,
            AccelerationCruise,
            AccelerationRampDown,
            VelocityCruise,
            AccelerationRampUp,
            AccelerationCruise,
            AccelerationRampDown
        ]
    );
    assert_eq!(seg.case().name(), "reaches-amax-and-vmax");
    let seg = plan_segment(0.0, 5.0, 0.0, 0.0, 0.0, &lim, Shape::Sine).unwrap();
    assert_eq!(
        seg.phases(),
        &[
            AccelerationRampUp,
            AccelerationRampDown,
            AccelerationRampUp,
            AccelerationRampDown
        ]
    );
}
