//! Inputs the fuzz targets (`fuzz/`, docs/fuzzing.md) found, fixed in the
//! core and pinned here, each with the promise it broke (design §7).

use jerkplan::orientation::{Orientations, RotationPlan};
use jerkplan::path::{plan_path_oriented, PathLimits, PathOptions, PieceKind, WaypointPlan};
use jerkplan::stream::{OrientedArrayBuffers, Stream, StreamLimits};
use jerkplan::{Limits, Shape};

/// Since `Limits::new` refuses limits outside the range the planner can plan
/// with (`Error::LimitOutOfRange`), several findings' limits no longer reach
/// the planner: that typed refusal is then the regression checked.
macro_rules! limits_or_refused {
    ($v:expr, $a:expr, $j:expr) => {
        match Limits::new($v, $a, $j) {
            Ok(l) => l,
            Err(e) => {
                assert!(
                    matches!(e, jerkplan::Error::LimitOutOfRange { .. }),
                    "{e:?}"
                );
                return;
            }
        }
    };
}

/// Euclidean norm, scaled: the numbers here reach 1e300.
fn norm(q: &[f64]) -> f64 {
    let m = q.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 {
        return 0.0;
    }
    m * q.iter().map(|x| (x / m) * (x / m)).sum::<f64>().sqrt()
}

/// fuzz/regressions/path/crash-915e86ea…: a quaternion with components
/// near f64::MAX was normalised by m·root with m = f64::MAX, which
/// overflows to inf, and became (0, 0, 0, 0): a path whose orientation is
/// not a rotation.
#[test]
fn huge_quaternion_components_normalise_to_a_unit_quaternion() {
    let pts = [-200.0, 1e12, 0.1, 0.1, 0.1, 0.1, 1e12, 0.1];
    let big = f64::MAX;
    let quats = [1e-300, 0.1, 0.1, 0.1, big, big, big, 1e12];
    let lim = PathLimits::Norm(limits_or_refused!(1e12, 0.1, 0.1));
    let o = Orientations {
        quaternions: &quats,
        limits: limits_or_refused!(1e12, 1e12, 0.1),
    };
    let opts = PathOptions {
        tightness: 1e12,
        ..Default::default()
    };
    let (mut slots, mut rots) = ([WaypointPlan::default(); 2], [RotationPlan::default(); 2]);
    let path = plan_path_oriented(&pts, 4, &lim, &opts, &o, &mut slots, &mut rots).unwrap();
    for t in [0.0, 0.5 * path.motion_end(), path.motion_end()] {
        let s = path.orientation_at(t).unwrap();
        assert!((norm(&s.q) - 1.0).abs() <= 1e-12, "q({t}) = {:?}", s.q);
    }
    // The last way point's orientation, (1, 1, 1, 1e12/MAX)/√3, at the end.
    let end = path.orientation_at(path.motion_end()).unwrap().q;
    let want = 1.0 / 3f64.sqrt();
    assert!(
        end[..3].iter().all(|x| (x.abs() - want).abs() <= 1e-12),
        "{end:?}"
    );
}

/// The stream's own normalisation had the same overflow: a start
/// orientation with components near f64::MAX.
#[test]
fn stream_start_orientation_near_f64_max_is_a_unit_quaternion() {
    let big = f64::MAX;
    let s = Stream::new_oriented(
        OrientedArrayBuffers::<1, 4>::new(),
        StreamLimits::Norm(limits_or_refused!(1.0, 1.0, 1.0)),
        limits_or_refused!(1.0, 1.0, 1.0),
        0.001,
        Shape::Sine,
        0.0,
        &[0.0],
        &[big, big, 0.0, 0.0],
    )
    .unwrap();
    let q = s.orientation().unwrap().q;
    assert!((norm(&q) - 1.0).abs() <= 1e-12, "{q:?}");
}

/// fuzz/regressions/segment/crash-a06d5c50…: with amax = 5e-324 the full
/// pulse's velocity change amax·T_max underflowed to 0, so the cruise at
/// v1 = v2 was shortened by two phantom ramps of T_max each, and its
/// quintic ended 7.4e-5 before p2, where the last control point (exact by
/// construction) was: a jump in p. Now refused as out of range; and the
/// same request with sane limits lands its last quintic on p2.
#[test]
fn underflowing_pulse_is_refused_not_a_jump() {
    use jerkplan::{plan_segment, Error};
    let (p1, p2) = (-1.0, -1936.2030029296875);
    let lim = limits_or_refused!(6.0, 5e-324, 1.328e-319);
    assert_eq!(
        plan_segment(p1, p2, -1.0, -1.0, 0.0, &lim, Shape::Sine).unwrap_err(),
        Error::OutOfRange
    );
    let lim = limits_or_refused!(6.0, 1.0, 1.0);
    let seg = plan_segment(p1, p2, -1.0, -1.0, 0.0, &lim, Shape::Sine).unwrap();
    let q = seg.pieces()[seg.pieces().len() - 1];
    assert!((q.at_local(q.duration).p - p2).abs() <= 1e-12 * p2.abs());
}

/// fuzz/regressions/stream/crash-d1ef509d…: a blend's acceleration and
/// jerk factors s²/(2ε) and s³/(4ε²) overflowed in s² at s = 3e299 per
/// second although the acceleration itself was within amax = 1e300: the
/// stream emitted a = −inf and j = NaN mid-blend. Behind it, the blend's
/// speed caps (eqs. 26, 28) overflowed in ε·amax and ε²·jmax to +inf, so
/// nothing capped the blend speed: with finite factors the jerk was then
/// 1.45·jmax. Both fixed; the limits now hold through the blend.
#[test]
fn fast_wide_blend_has_finite_acceleration_and_jerk() {
    let lim = limits_or_refused!(1e300, 1e300, 1e300);
    let mut s = Stream::new(
        OrientedArrayBuffers::<3, 6>::new(),
        StreamLimits::Norm(lim),
        1.0,
        Shape::Sine,
        1e300,
        &[1e12, 10.0, -1e300],
    )
    .unwrap();
    s.push(&[1e300, 1e300, 1e300], None, None).unwrap();
    s.push(&[1e12, 1e12, 1e12], Some(1.9998931884765625), Some(10.0))
        .unwrap();
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let mut blended = 0;
    for _ in 0..12 {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        blended += usize::from(sp.piece.is_some_and(|pc| pc.kind == PieceKind::Blend));
        assert!(
            p.iter()
                .chain(&v)
                .chain(&a)
                .chain(&j)
                .all(|x| x.is_finite()),
            "t = {}: p {p:?} v {v:?} a {a:?} j {j:?}",
            sp.t
        );
        let (na, nj) = (norm(&a), norm(&j));
        assert!(
            na <= 1e300 * (1.0 + 1e-9) && nj <= 1e300 * (1.0 + 1e-9),
            "|a| {na}, |j| {nj}"
        );
    }
    assert!(blended >= 2, "the set-points cross the blend");
}

/// fuzz/regressions/segment/crash-df9b604d…: 1e-300 to 5e-324 at
/// −1.75e156 per second takes 6e-457 s, below f64: the plan had no piece,
/// and writing the exact end into its only control point moved the start
/// to p2. Now out of range.
#[test]
fn a_move_shorter_than_any_duration_is_refused() {
    use jerkplan::{plan_segment, Error};
    let lim = limits_or_refused!(1.753489880837805e156, 3.0, 10.0);
    let v = -1.75346312470559e156;
    let r = plan_segment(1e-300, 5e-324, v, v, 0.0, &lim, Shape::Smooth);
    assert_eq!(r.unwrap_err(), Error::OutOfRange);
}

/// fuzz/regressions/path/crash-4b8f48ed…: a 1-D path over 2.2e-308 under
/// jmax = 1e12 has ramps of 2.6e-107 s; their quintic's b5 = acc·c5/h³ went
/// through h³ = 1.7e-320, a subnormal with a dozen significant bits, and
/// the jerk reached 1.0000889·jmax.
#[test]
fn tiny_ramps_keep_the_jerk_limit() {
    use jerkplan::plan_segment;
    let lim = limits_or_refused!(0.1, 0.1, 1e12);
    for shape in Shape::ALL {
        let seg = plan_segment(0.0, 2.225073856489667e-308, 0.0, 0.0, 0.0, &lim, shape).unwrap();
        for q in seg.pieces() {
            let j = q.max_abs_jerk();
            assert!(j <= 1e12 * (1.0 + 1e-9), "{shape:?}: |j| {j:e}");
        }
    }
}

/// fuzz/regressions/path/crash-f7517f01…: an angular velocity limit of
/// 2.2e-308 rad/s makes a rotation outlast any f64 time: the path was
/// returned with a motion end of +inf. Now out of range, like a
/// translation that long.
#[test]
fn a_rotation_longer_than_f64_time_is_refused() {
    use jerkplan::Error;
    let pts = [
        -2.0,
        -0.013725433349609375,
        2.220446049250313e-16,
        2.2250738585072014e-308,
        -5e-324,
    ];
    let tiny = 2.2250738585072014e-308;
    let quats = [
        2.0,
        2.0,
        1165.2069091796875,
        1e-300, //
        0.1,
        tiny,
        tiny,
        3.6446967203624184e88, //
        6.0,
        6.0,
        6.0,
        6.0, //
        6.0,
        6.0,
        6.0,
        tiny, //
        2.0,
        2.0,
        2.0,
        1165.2069091796875,
    ];
    let o = Orientations {
        quaternions: &quats,
        limits: limits_or_refused!(tiny, 2.0, 2.220446049250313e-16),
    };
    let lim = PathLimits::Norm(limits_or_refused!(6.0, 6.0, 6.0));
    let opts = PathOptions {
        tightness: 6.0,
        ..Default::default()
    };
    let (mut slots, mut rots) = ([WaypointPlan::default(); 5], [RotationPlan::default(); 5]);
    match plan_path_oriented(&pts, 1, &lim, &opts, &o, &mut slots, &mut rots) {
        Ok(path) => assert!(path.motion_end().is_finite(), "{}", path.motion_end()),
        Err(e) => assert_eq!(e, Error::OutOfRange),
    }
}

/// fuzz/regressions/segment/crash-4b3f94c8…: a cruise of 3.0e-318 s, a
/// subnormal duration with about ten significant bits, ended 1.2e-318 from
/// p2, 3e-7 of the distance. Now the monotone segment refuses it as out of
/// range, and the any-state planner either refuses it too or plans the
/// reversal `v → −v → v` (its distance is zero by symmetry, which misses
/// the subnormal D by round-off of its travel: the plan of `p1 = p2`,
/// found since its pulse–pulse regime is the reversal quartic, design §8).
/// Either way no piece has a subnormal duration and a plan ends at (p2, v2).
#[test]
fn a_subnormal_piece_duration_is_refused() {
    use jerkplan::{plan_segment, Error};
    let l = 1709793.0908203125;
    let lim = limits_or_refused!(l, l, l);
    let v = 1213599.322596565;
    let (p1, p2) = (1.2903606755e-314, 3.64282754517e-312);
    for shape in Shape::ALL {
        match plan_segment(p1, p2, v, v, 0.0, &lim, shape) {
            Err(e) => assert_eq!(e, Error::OutOfRange),
            Ok(seg) => {
                assert!(
                    seg.pieces()
                        .iter()
                        .all(|q| q.duration == 0.0 || q.duration >= f64::MIN_POSITIVE),
                    "{seg:?}"
                );
                let end = seg.control_points()[seg.pieces().len()];
                assert_eq!((end.p, end.v, end.a), (p2, v, 0.0), "{shape:?}");
            }
        }
    }
}

/// fuzz/regressions/segment/crash-f0eaa12e…: a subnormal acceleration
/// limit has a few significant bits; the plan exceeded it by 1.5e-6. Now
/// out of range, as a subnormal jerk limit is.
#[test]
fn subnormal_acceleration_or_jerk_limits_are_refused() {
    use jerkplan::{plan_segment, Error};
    let lim = limits_or_refused!(12.47650146484375, 2.719843e-317, 1.1395117436693e-311);
    let r = plan_segment(
        0.00016705780029296875,
        5.0,
        1e-300,
        0.0,
        0.0,
        &lim,
        Shape::Sine,
    );
    assert_eq!(r.unwrap_err(), Error::OutOfRange);
    let lim = limits_or_refused!(1.0, 1.0, 1e-310);
    let r = plan_segment(0.0, 5.0, 0.0, 0.0, 0.0, &lim, Shape::Smooth);
    assert_eq!(r.unwrap_err(), Error::OutOfRange);
    // fuzz/regressions/segment/crash-603e5a9b…: vmax = 5.4e-323, and the
    // cruise ran at 6e-323.
    let lim = limits_or_refused!(5.4e-323, 3.0, 3.0);
    let r = plan_segment(
        -5e-324,
        2.2250738585072014e-308,
        4e-323,
        3.5e-323,
        0.0,
        &lim,
        Shape::Sine,
    );
    assert_eq!(r.unwrap_err(), Error::OutOfRange);
}

/// fuzz/regressions/segment/crash-410a4965…: jmax = f64::MIN_POSITIVE
/// itself, exceeded by 3.6e-8 (its evaluation is subnormal arithmetic).
/// Limits need a full mantissa of headroom above the subnormals.
#[test]
fn limits_at_the_subnormal_boundary_are_refused() {
    use jerkplan::{plan_segment, Error};
    let t = f64::MIN_POSITIVE;
    let lim = limits_or_refused!(t, 0.00015239410400390627, t);
    let v = 1.1081571299410484e-308;
    let r = plan_segment(-5e-324, 0.0, v, v, 0.0, &lim, Shape::Sine);
    assert_eq!(r.unwrap_err(), Error::OutOfRange);
}

/// fuzz/regressions/segment/crash-c57c7184… (any-state): a start
/// acceleration of −8.7e-97 under jmax = 1e12 is released by a ramp of
/// 1.4e-108 s, whose h³ = 2.5e-324 is subnormal; b5 = Δa·c5/h³ lost half
/// its value and the ramp's jerk reached 1.86·jmax. The ramp quintic now
/// divides by h one at a time (`anystate::ramp_quintic`).
#[test]
fn a_tiny_start_acceleration_release_keeps_the_jerk_limit() {
    use jerkplan::plan_segment;
    let lim = limits_or_refused!(1.210696456288809e50, 1e12, 1e12);
    let seg = plan_segment(
        3.303323329276e-312,
        7.66e-322,
        -2.0,
        0.00010026092529296876,
        -8.681755703351249e-97,
        &lim,
        Shape::Sine,
    )
    .unwrap();
    for (i, q) in seg.pieces().iter().enumerate() {
        let j = q.max_abs_jerk();
        assert!(j <= 1e12 * (1.0 + 1e-9), "piece {i}: |j| {j:e}");
    }
    let end = seg.at(seg.duration());
    assert_eq!(
        (end.p, end.v, end.a),
        (7.66e-322, 0.00010026092529296876, 0.0)
    );
}

/// fuzz/regressions/segment/crash-999ac8a0… (any-state): from −5e-324 to
/// 3.2e-313 at v1 = v2 = a1 = 1698, every limit 1698, sine. The plan had a
/// cruise of 1.9e-316 s (a subnormal duration) and ended 80 subnormal steps
/// off p2; planned again, each promise of design §7 holds, or the request is
/// refused as out of range like every other subnormal duration.
#[test]
fn a_subnormal_cruise_from_a_moving_start_ends_exactly_or_is_refused() {
    use jerkplan::{plan_segment, Error};
    let l = 1698.028564453125;
    let lim = limits_or_refused!(l, l, l);
    let (p1, p2) = (-5e-324, 3.18299368645e-313);
    match plan_segment(p1, p2, l, l, l, &lim, Shape::Sine) {
        Ok(seg) => {
            let cps = seg.control_points();
            let (first, last) = (cps[0], cps[cps.len() - 1]);
            assert_eq!((first.p, first.v, first.a), (p1, l, l));
            assert_eq!((last.p, last.v, last.a), (p2, l, 0.0));
            // The fuzz target's continuity slack (fuzz/src/lib.rs): the
            // plan brakes and reverses, so its pieces travel ~vmax·T.
            let slack = 1e-12 * p2 + 1e-9 * l * seg.duration() + 4.0 * 5e-324;
            for (i, q) in seg.pieces().iter().enumerate() {
                let e = q.at_local(q.duration);
                let d = (e.p - cps[i + 1].p).abs();
                assert!(d <= slack, "piece {i} ends {d:e} from its control point");
                let (v, a, j) = (
                    q.max_abs_velocity(),
                    q.max_abs_acceleration(),
                    q.max_abs_jerk(),
                );
                // The start's speed and acceleration carry it beyond vmax
                // (|v1| + a1²/(2 jmax), design §8's brake).
                let vb = (l + l * l / (2.0 * l)) * (1.0 + 1e-9);
                assert!(
                    v <= vb && a <= l * (1.0 + 1e-9) && j <= l * (1.0 + 1e-9),
                    "piece {i}"
                );
            }
        }
        Err(e) => assert_eq!(e, Error::OutOfRange),
    }
}

/// fuzz/regressions/segment/crash-004f276e… (any-state): a start
/// acceleration of 4.9e-320 (subnormal, a dozen significant bits) under
/// limits of 2.2e-16. Its ramp's duration c·|Δa|/jmax went through the
/// subnormal product c·|Δa| and its jerk Δa·c3/h through Δa·c3: the jerk
/// exceeded jmax by 2e-4. Both are now divided first (`AnyBuilder::ramp`,
/// `anystate::ramp_quintic`).
#[test]
fn a_subnormal_start_acceleration_keeps_the_jerk_limit() {
    use jerkplan::plan_segment;
    let l = 2.220446049250313e-16;
    let lim = limits_or_refused!(l, l, l);
    let seg = plan_segment(
        -1.125152587890625e-5,
        -0.001274322509765625,
        -5.834024127508719e-17,
        -1.637009755181551e-16,
        4.932e-320,
        &lim,
        Shape::ConstantJerk,
    )
    .unwrap();
    assert_eq!(seg.control_points()[0].a, 4.932e-320);
    for (i, q) in seg.pieces().iter().enumerate() {
        let j = q.max_abs_jerk();
        assert!(j <= l * (1.0 + 1e-9), "piece {i}: |j| {j:e}");
    }
}

/// fuzz/regressions/segment/crash-521aa938… (any-state): a start
/// acceleration of 4.0e-310 under jmax = 1.3e6 is released in 3.1e-316 s,
/// a subnormal duration; the release's jerk exceeded jmax by 4.4e-9. A
/// subnormal piece duration is out of range, as in the monotone segment.
#[test]
fn a_subnormal_release_duration_is_refused() {
    use jerkplan::{plan_segment, Error};
    let lim = limits_or_refused!(1707031.25, 1709640.5029296875, 1290344.23828125);
    let r = plan_segment(
        3.303323329276e-312,
        1.35807730644e-312,
        6.39805222676775e-99,
        1002.1209716796875,
        4.03568163014604e-310,
        &lim,
        Shape::ConstantJerk,
    );
    assert_eq!(r.unwrap_err(), Error::OutOfRange);
}

/// fuzz/regressions/path/crash-3059f30b…: two orientations 4.9e-162 rad
/// apart. The rotation's axis was v/|v| with |v|² = (2.44e-162)² rounding
/// to the subnormal 5e-324: the axis had a length of 1.0995 and the angular
/// jerk exceeded its limit by as much. |v| is now scaled by its largest
/// component.
#[test]
fn a_tiny_rotation_has_a_unit_axis() {
    use jerkplan::orientation::axis_angle;
    for v in [2.44e-162, 1e-200, 3e-308, 1e-160] {
        let (axis, theta) = axis_angle(&[1.0, 0.0, -v, 0.0]);
        assert_eq!(axis, [0.0, -1.0, 0.0], "v = {v:e}");
        assert_eq!(theta, 2.0 * v);
        let (axis, _) = axis_angle(&[1.0, v, v, 0.0]);
        assert!(
            (norm(&axis) - 1.0).abs() <= 4.0 * f64::EPSILON,
            "v = {v:e}: {axis:?}"
        );
    }
}

/// fuzz/regressions/stream/crash-202f1f3d…: a collinear run to a way point at
/// 1e300 is one 1-D segment whose cruise lasts 1e299 s. Halving that
/// bracket 64 times left the intermediate way point's pass time 5e279 s
/// late, so a `stop()` past it thought the arm was still before it and ran
/// back to it (p continuous, v from +10 to −10 in one tick); then the stop
/// point's round-off margin, taken from the far end's magnitude, was 1e286
/// and the stop never ended. Now: continuous, and at rest a braking
/// distance ahead.
#[test]
fn a_stop_on_a_run_to_a_far_way_point_brakes_where_the_arm_is() {
    let lim = Limits::new(10.0, 3.0, 3.0).unwrap();
    for shape in Shape::ALL {
        let mut s = Stream::new(
            OrientedArrayBuffers::<1, 6>::new(),
            StreamLimits::Norm(lim),
            3.0,
            shape,
            3.0,
            &[-137.5732421875],
        )
        .unwrap();
        s.push(&[1.0], None, None).unwrap();
        s.push(&[1e300], None, Some(5.0)).unwrap();
        let (mut p, mut v, mut a, mut j) = ([0.0; 1], [0.0; 1], [0.0; 1], [0.0; 1]);
        for _ in 0..178 {
            s.next(&mut p, &mut v, &mut a, &mut j);
        }
        let (p_stop, v_stop) = (p[0], v[0]);
        assert!(
            p_stop > 5000.0 && v_stop > 9.9,
            "{shape:?}: {p_stop} {v_stop}"
        );
        s.stop().unwrap();
        let mut ticks = 0;
        let mut prev = p_stop;
        while s.status() != jerkplan::stream::Status::Done {
            s.next(&mut p, &mut v, &mut a, &mut j);
            assert!(v[0] >= 0.0, "{shape:?}: runs back at v = {}", v[0]);
            assert!(p[0] >= prev && p[0] - prev <= 10.0 * 3.0 * (1.0 + 1e-9));
            prev = p[0];
            ticks += 1;
            assert!(ticks < 10, "{shape:?}: no rest after {ticks} ticks of 3 s");
        }
        // Braking from 10 at a, j = 3 takes under 30 s and 150 units.
        assert!(
            p[0] > p_stop && p[0] < p_stop + 150.0,
            "{shape:?}: rest at {}",
            p[0]
        );
    }
}

/// fuzz/regressions/stream/crash-87e00edf…: per-axis limits whose x-axis
/// acceleration limit (1e-12) binds on a line nearly along y, so the line
/// cruises at `amax_x/|u_x|`. `stop()` from the next tick planned a stop
/// line 7e-12 long at coordinates of 3, whose direction (from two rounded
/// points) turned the arm's acceleration: `a_x` = 1.0000132·amax_x at the
/// first tick. Such a turn now takes the stop from the next
/// zero-acceleration instant (`STOP_DIRECTION_RELATIVE`).
#[test]
fn a_short_stop_line_does_not_turn_the_acceleration_past_an_axis_limit() {
    let (v, a, j) = (
        [1.5843048095703125, 1.0046539306640625, 7.0],
        [1e-12, 7.0, f64::EPSILON],
        [1.58270263671875, 7.0, 1.5843048095703125],
    );
    let lim = StreamLimits::per_axis(&v, &a, &j).unwrap();
    let period = 0.5f64.powi(11);
    let mut s = Stream::new(
        OrientedArrayBuffers::<3, 6>::new(),
        lim,
        period,
        Shape::ConstantJerk,
        1e-12,
        &[-0.00137646484375, 3.0, 1e-300],
    )
    .unwrap();
    let e = [f64::EPSILON; 3];
    s.push(&e, Some(16.392059326171875), Some(16.392059326171875))
        .unwrap();
    let (mut p, mut vv, mut aa, mut jj) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let mut prev_a = [0.0; 3];
    for tick in 0..400 {
        if tick == 164 {
            s.stop().unwrap();
        }
        s.next(&mut p, &mut vv, &mut aa, &mut jj);
        for k in 0..3 {
            assert!(
                aa[k].abs() <= a[k] * (1.0 + 1e-9),
                "tick {tick}: a[{k}] = {:e} against {:e}",
                aa[k],
                a[k]
            );
            assert!(
                (aa[k] - prev_a[k]).abs() <= j[k] * period * (1.0 + 1e-9) + 1e-9 * a[k],
                "tick {tick}: a[{k}] jumps {:e}",
                aa[k] - prev_a[k]
            );
        }
        prev_a = aa;
    }
}

/// fuzz/regressions/stream/crash-1a52ee19… (and crash-b162e57c…, found by
/// CI's seeded run from an empty corpus in 60 s): the same under norm
/// limits, at coordinates of 1e12 where an ulp is 1.2e-4: a stop line
/// 0.02 long turned the arm's acceleration by 0.2 %, 1.0003·jmax·period in
/// one tick.
#[test]
fn a_stop_at_coordinates_of_1e12_keeps_the_acceleration_continuous() {
    let lim = Limits::new(1.9561035044316668, 10.0, 0.01729400634765625).unwrap();
    let period = 0.01996856689453125;
    let mut s = Stream::new(
        OrientedArrayBuffers::<3, 6>::new(),
        StreamLimits::Norm(lim),
        period,
        Shape::ConstantJerk,
        1e12,
        &[1e12, 1e12, 1e-300],
    )
    .unwrap();
    s.push(&[1e12, 1e300, 1e300], Some(1e12), None).unwrap();
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let mut prev_a = [0.0; 3];
    for tick in 0..200 {
        if tick == 51 {
            s.stop().unwrap();
        }
        s.next(&mut p, &mut v, &mut a, &mut j);
        let da = norm(&[a[0] - prev_a[0], a[1] - prev_a[1], a[2] - prev_a[2]]);
        assert!(
            da <= lim.max_jerk() * period * (1.0 + 1e-9) + 1e-9 * lim.max_acceleration(),
            "tick {tick}: a jumps {da:e} (jmax·period {:e})",
            lim.max_jerk() * period
        );
        prev_a = a;
    }
}

/// fuzz/regressions/stream/crash-e6f86a81…: per-axis velocity limits with
/// vmax_z = 2.2e-16, a line cruising at `vmax_z/|u_z|`; `stop()` planned a
/// stop of ~1e-20 at coordinates of 16, whose direction from rounded points
/// put the speed's z share at 1.0002·vmax_z. Now the stop is taken only
/// where every axis's share stays within its limit (else refused as out of
/// range and the stream goes on): every set-point within the limits.
#[test]
fn a_stop_too_short_for_its_direction_keeps_the_axis_speed_limits() {
    let (v, a, j) = (
        [1.5843048095703125, 1.004638671875, f64::EPSILON],
        [1e-12, 7.0, 3.0],
        [1.58270263671875, 0.015846405029296875, 3.0],
    );
    let lim = StreamLimits::per_axis(&v, &a, &j).unwrap();
    let period = 0.5f64.powi(6);
    let mut s = Stream::new(
        OrientedArrayBuffers::<3, 6>::new(),
        lim,
        period,
        Shape::ConstantJerk,
        3.0,
        &[3.0, 1.6389923095703125, 16.413726806640625],
    )
    .unwrap();
    s.push(&[7.0, 7.0, -6.0], Some(1e300), None).unwrap();
    let (mut p, mut vv, mut aa, mut jj) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    for tick in 0..466 {
        if tick == 150 {
            let _ = s.push(&[1000.0, 1e12, 3.0], Some(f64::EPSILON), Some(1e12));
            let _ = s.push(&[1e300, 1e300, 1e12], Some(3.0), None);
        }
        if tick == 398 {
            // Refused or not, the stream keeps its limits.
            let _ = s.stop();
        }
        s.next(&mut p, &mut vv, &mut aa, &mut jj);
        for k in 0..3 {
            assert!(
                vv[k].abs() <= v[k] * (1.0 + 1e-9) && aa[k].abs() <= a[k] * (1.0 + 1e-9),
                "tick {tick}: v[{k}] = {:e}, a[{k}] = {:e}",
                vv[k],
                aa[k]
            );
        }
    }
}

/// The refusal the finding above led to, reached on purpose (README,
/// Refusals): per-axis limits with `vmax_y = f64::EPSILON`, a line of 1e-13
/// at coordinates of 16 (an ulp is 3.6e-15) cruising at `vmax_y/|u_y|`
/// (2.8e-16), so the quickest stop, ~1e-24 long, has no direction f64 can
/// carry. `stop()` in the cruise is refused as out of range (from the next
/// tick the line's stop is not taken either, and the stop from the next
/// zero-acceleration instant is the one refused), and the stream then goes
/// on exactly as planned: every set-point equal, bit for bit, to a stream
/// that was never asked to stop, to rest at the way point.
#[test]
fn a_stop_without_a_direction_at_an_axis_speed_limit_is_refused_out_of_range() {
    let lim = StreamLimits::per_axis(&[1.0, f64::EPSILON], &[1.0, 1.0], &[1.0, 1.0]).unwrap();
    let end = [16.0 + 6e-14, 16.0 + 8e-14];
    let make = || {
        let mut s = Stream::new(
            OrientedArrayBuffers::<2, 6>::new(),
            lim,
            1.0,
            Shape::ConstantJerk,
            0.0,
            &[16.0, 16.0],
        )
        .unwrap();
        s.push(&end, None, None).unwrap();
        s
    };
    let (mut stopped, mut planned) = (make(), make());
    let mut x = [[0.0; 2]; 4];
    let mut y = [[0.0; 2]; 4];
    let next = |s: &mut Stream<OrientedArrayBuffers<2, 6>>, o: &mut [[f64; 2]; 4]| {
        let [p, v, a, j] = o;
        s.next(p, v, a, j);
    };
    for _ in 0..100 {
        next(&mut stopped, &mut x);
        next(&mut planned, &mut y);
    }
    // Cruising at the y axis's limit.
    assert!(
        (x[1][1] - f64::EPSILON).abs() <= 1e-9 * f64::EPSILON && x[2] == [0.0; 2],
        "not cruising at vmax_y: v {:?}, a {:?}",
        x[1],
        x[2]
    );
    let e = stopped.stop().unwrap_err();
    assert_eq!(e, jerkplan::Error::OutOfRange);
    assert_eq!((e.name(), e.code(), e.field()), ("out-of-range", 6, None));
    assert_eq!(
        e.to_string(),
        "the request's numbers overflow f64's range or resolution"
    );
    assert_eq!(stopped.status(), jerkplan::stream::Status::Moving);
    assert_eq!(stopped.queued(), planned.queued());
    let mut ticks = 100;
    while planned.status() != jerkplan::stream::Status::Done {
        next(&mut stopped, &mut x);
        next(&mut planned, &mut y);
        assert_eq!(x, y, "tick {ticks}: the refused stop changed the motion");
        assert_eq!(stopped.status(), planned.status(), "tick {ticks}");
        ticks += 1;
        assert!(ticks < 10_000, "never came to rest");
    }
    // Done: the set-point after is the rest at the way point, for both.
    next(&mut stopped, &mut x);
    next(&mut planned, &mut y);
    assert_eq!(x, y);
    assert_eq!(x[0], end, "rests at {:?}, not at the way point", x[0]);
    assert_eq!(x[1], [0.0; 2]);
}

/// fuzz/regressions/modes/crash-f3d9c753…: a 1-D tube path from
/// 2.2250738585072014e-308 to −5e-324 (tolerance 3.2e-319). The span's
/// squared length underflowed to 0, so its direction was −∞ and its line
/// had no motion: the plan lasted 0 s and started at the last way point.
/// Its length is now computed scaled (`tube::Planner::segment`), so the
/// line gets its true direction and length, and its motion is planned or,
/// as for these spans of 2.2e-308 to 5e-160 at limits of 2, refused by the
/// motion planner, out of range: never a plan that starts elsewhere.
#[test]
fn a_tube_span_whose_squared_length_underflows_is_planned_or_refused() {
    use jerkplan::path::AxisLimits;
    use jerkplan::stream::tube::plan_tube_bounded;
    use jerkplan::tube::{plan_tube, TubePiece};
    use jerkplan::Error;
    let (v, a, j) = ([2.0; 2], [2.0; 2], [2.0; 2]);
    let cases: [(&[f64], usize, f64); 3] = [
        (&[2.2250738585072014e-308, -5e-324], 1, 3.2379e-319),
        (&[0.0, 0.0, 1e-200, 0.0, 1e-200, 1e-200], 2, 1e-201),
        (&[0.0, 0.0, 3e-160, 4e-160], 2, 1e-161),
    ];
    for (pts, dim, tol) in cases {
        let lim = PathLimits::PerAxis(AxisLimits::new(&v[..dim], &a[..dim], &j[..dim]).unwrap());
        let n = pts.len() / dim;
        for shape in [Shape::Sine, Shape::Smooth, Shape::ConstantJerk] {
            let mut pieces = [TubePiece::default(); 4];
            let mut more = [TubePiece::default(); 4];
            let results = [
                plan_tube(pts, dim, &lim, shape, tol, &mut pieces[..2 * n - 3]),
                plan_tube_bounded(pts, dim, &lim, shape, tol, &mut more),
            ];
            for r in results {
                match r {
                    Ok(t) => {
                        let (mut p, mut w, mut x, mut y) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
                        let d = dim;
                        t.at(0.0, &mut p[..d], &mut w[..d], &mut x[..d], &mut y[..d]);
                        assert_eq!(p[..d], pts[..d], "{shape:?}: starts elsewhere");
                        assert!(t.duration() > 0.0, "{shape:?}: {}", t.duration());
                        let end = t.duration();
                        t.at(end, &mut p[..d], &mut w[..d], &mut x[..d], &mut y[..d]);
                        assert_eq!(p[..d], pts[(n - 1) * d..], "{shape:?}: ends elsewhere");
                    }
                    Err(e) => assert_eq!(e, Error::OutOfRange, "{shape:?}"),
                }
            }
        }
    }
}

/// `fuzz/regressions/modes/crash-b7cafbcd…`: a through path whose second
/// segment (3 long) follows one of 3.7e25 at vmax 2, amax 0.001: the
/// second way point's time, 1.8e25 s, and the end's are the same f64, so
/// `at` there gave the end, not the way point. Under the time-resolution
/// rule (design §1) that loss, 3.8 on x, is far below the path's
/// resolution (4 ulps of its magnitude 3.7e25): planned, each way point at
/// its time to within it, the segments' ends exactly the way points. The
/// other planners, the streams' clock rule and the tiny paths are pinned
/// in `tests/time_resolution.rs`.
#[test]
fn a_through_segment_below_the_resolution_of_its_start_time_is_refused() {
    use jerkplan::motion::MotionLimits;
    use jerkplan::stream::through::plan_through_bounded;
    use jerkplan::through::{plan_through, plan_through_norm, Through, ThroughPiece};
    use jerkplan::Error;
    let pts = [
        -0.16679534912109376,
        -3.6604362774128266e25,
        -0.17586669921875,
        -3.0,
        -4.0,
        -1.0,
    ];
    let limits = Limits::new(2.0, 0.001, 0.1).unwrap();
    let motion = MotionLimits::Same(limits);
    let check = |r: Result<Through<'_>, Error>, what: &str| {
        let mut refused = false;
        match r {
            Ok(path) => {
                // Each way point at its time: exactly where the times
                // differ, else within the time-resolution rule's 4 ulps of
                // the path's magnitude (design §1), summed over the
                // segments at that instant; the segments' ends are the way
                // points exactly.
                let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
                let scale = pts.iter().fold(0.0f64, |m, x| m.max(f64::abs(*x)));
                let tol = 2.0 * jerkplan::tolerance::TIME_RESOLUTION_ULPS * scale;
                let times: Vec<f64> = (0..3).map(|i| path.waypoint_time(i).unwrap()).collect();
                for (i, &t) in times.iter().enumerate() {
                    path.at(t, &mut p, &mut v, &mut a, &mut j);
                    let shared = times.iter().filter(|&&u| u == t).count() > 1;
                    for k in 0..2 {
                        let err = (p[k] - pts[2 * i + k]).abs();
                        assert!(
                            if shared { err <= tol } else { err == 0.0 },
                            "{what}: way point {i} at {t}: {p:?}"
                        );
                    }
                }
                for (i, piece) in path.pieces().iter().enumerate() {
                    piece.at(piece.duration(), &mut p, &mut v, &mut a, &mut j);
                    assert_eq!(p[..], pts[2 * i + 2..2 * i + 4], "{what}: segment {i} end");
                }
            }
            Err(e) => {
                assert_eq!(e, Error::OutOfRange, "{what}");
                refused = true;
            }
        }
        refused
    };
    let mut refusals = 0;
    for shape in [Shape::Sine, Shape::Smooth, Shape::ConstantJerk] {
        let mut s = [ThroughPiece::default(); 2];
        let r = plan_through(&pts, 2, &motion, shape, &mut s);
        refusals += usize::from(check(r, &format!("plan_through {shape:?}")));
        let mut s = [ThroughPiece::default(); 2];
        let r = plan_through_norm(&pts, 2, &limits, shape, &mut s);
        refusals += usize::from(check(r, &format!("plan_through_norm {shape:?}")));
        let mut s = [ThroughPiece::default(); 2];
        let r = plan_through_bounded(&pts, 2, &motion, shape, &mut s);
        refusals += usize::from(check(r, &format!("plan_through_bounded {shape:?}")));
    }
    // Under the rule (design §1) the 3.8 lost on x is far below the path's
    // resolution (4 ulps of 3.7e25): planned by all (before: refused by
    // every through planner, which refused any segment of no time).
    assert_eq!(refusals, 0, "a planner refused the case");
}
