//! Streaming with orientations: equality with the offline oriented path,
//! and the design §7 promises on every set-point of random streams (angular
//! limits, unit quaternions, continuity of q and ω, exact final pose).

use jerkplan::orientation::{Orientations, RotationPlan};
use jerkplan::path::{plan_path_oriented, PathLimits, PathOptions, WaypointPlan};
use jerkplan::stream::{OrientedArrayBuffers, PushOutcome, Status, Stream, StreamLimits};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};
use proptest::prelude::*;

const DT: f64 = 0.001;

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|a| a * a).sum::<f64>().sqrt()
}

fn unit(q: [f64; 4]) -> [f64; 4] {
    let n = norm(&q);
    [q[0] / n, q[1] / n, q[2] / n, q[3] / n]
}

fn same_orientation(a: &[f64; 4], b: &[f64; 4]) -> bool {
    let d: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    (d.abs() - 1.0).abs() < 1e-9
}

#[test]
fn all_pushed_first_equals_the_offline_oriented_path() {
    let pts = [0.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.3, 0.3, 0.0, 0.0, 0.3, 0.1];
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let qs = [
        1.0, 0.0, 0.0, 0.0, h, 0.0, 0.0, h, 0.0, 0.0, 0.0, 1.0, h, h, 0.0, 0.0,
    ];
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let alim = Limits::new(2.0, 10.0, 100.0).unwrap();
    for shape in Shape::ALL {
        let mut s = Stream::new_oriented(
            OrientedArrayBuffers::<3, 8>::new(),
            StreamLimits::Norm(lim),
            alim,
            DT,
            shape,
            0.05,
            &pts[..3],
            &[1.0, 0.0, 0.0, 0.0],
        )
        .unwrap();
        for i in 1..4 {
            let q: [f64; 4] = qs[4 * i..4 * i + 4].try_into().unwrap();
            s.push_oriented(&pts[3 * i..3 * i + 3], &q, None, None)
                .unwrap();
        }
        let (mut slots, mut rots) = ([WaypointPlan::default(); 4], [RotationPlan::default(); 4]);
        let o = Orientations {
            quaternions: &qs,
            limits: alim,
        };
        let opts = PathOptions {
            tightness: 0.05,
            shape,
            ..Default::default()
        };
        let path = plan_path_oriented(
            &pts,
            3,
            &PathLimits::Norm(lim),
            &opts,
            &o,
            &mut slots,
            &mut rots,
        )
        .unwrap();
        let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        let (mut q, mut qv, mut qa, mut qj) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        loop {
            let sp = s.next(&mut p, &mut v, &mut a, &mut j);
            path.at(sp.t, &mut q, &mut qv, &mut qa, &mut qj);
            assert_eq!((p, v, a, j), (q, qv, qa, qj), "{shape:?} t = {}", sp.t);
            assert_eq!(
                s.orientation(),
                path.orientation_at(sp.t),
                "{shape:?} t = {}",
                sp.t
            );
            if sp.status == Status::Done {
                break;
            }
        }
        assert!(same_orientation(
            &s.orientation().unwrap().q,
            &[h, h, 0.0, 0.0]
        ));
    }
}

struct Angular {
    lim: Limits,
    prev: Option<([f64; 4], [f64; 3], [f64; 3])>,
}

impl Angular {
    fn check(&mut self, st: &jerkplan::orientation::AngularState, t: f64) {
        let tol = 1.0 + LIMIT_RELATIVE;
        let (wm, am, jm) = (
            self.lim.max_velocity(),
            self.lim.max_acceleration(),
            self.lim.max_jerk(),
        );
        assert!((norm(&st.q) - 1.0).abs() < 1e-12, "|q| at t = {t}");
        assert!(norm(&st.w) <= wm * tol, "|w| {} at t = {t}", norm(&st.w));
        assert!(norm(&st.dw) <= am * tol, "|dw| {} at t = {t}", norm(&st.dw));
        assert!(
            norm(&st.ddw) <= jm * tol,
            "|ddw| {} at t = {t}",
            norm(&st.ddw)
        );
        if let Some((q, w, dw)) = self.prev {
            // |Δq| ≤ |ω|max·dt/2; ω trapezoid-consistent with dω (|ddω| ≤ jm).
            let dq = norm(&[
                st.q[0] - q[0],
                st.q[1] - q[1],
                st.q[2] - q[2],
                st.q[3] - q[3],
            ]);
            assert!(
                dq <= 0.5 * wm * DT * tol + 1e-12,
                "q jumps by {dq} at t = {t}"
            );
            let rw = norm(&[0, 1, 2].map(|d| st.w[d] - w[d] - 0.5 * DT * (st.dw[d] + dw[d])));
            assert!(
                rw <= jm * DT * DT / 4.0 * tol + 1e-12 * wm,
                "w jumps ({rw}) at t = {t}"
            );
        }
        self.prev = Some((st.q, st.w, st.dw));
    }
}

fn run_stream(
    pts: &[f64],
    qs: &[[f64; 4]],
    shape: Shape,
    tight: f64,
    ahead: usize,
    stop_at: Option<u64>,
) -> Vec<PushOutcome> {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let alim = Limits::new(1.5, 6.0, 60.0).unwrap();
    let mut s = Stream::new_oriented(
        OrientedArrayBuffers::<3, 8>::new(),
        StreamLimits::Norm(lim),
        alim,
        DT,
        shape,
        tight,
        &pts[..3],
        &qs[0],
    )
    .unwrap();
    let n = pts.len() / 3;
    let mut next = 1;
    let mut ang = Angular {
        lim: alim,
        prev: None,
    };
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let (mut pp, mut pv, mut pa) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let tol = 1.0 + LIMIT_RELATIVE;
    let mut outcomes = vec![];
    let mut stopped = false;
    for k in 0..2_000_000u64 {
        while !stopped && next < n && s.queued() <= ahead {
            outcomes.push(
                s.push_oriented(&pts[3 * next..3 * next + 3], &qs[next], None, None)
                    .unwrap(),
            );
            next += 1;
        }
        if stop_at == Some(k) && s.status() == Status::Moving {
            s.stop().unwrap();
            stopped = true;
        }
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        assert!(
            norm(&v) <= tol && norm(&a) <= 5.0 * tol && norm(&j) <= 50.0 * tol,
            "limits at {}",
            sp.t
        );
        if k > 0 {
            let rp = norm(&[0, 1, 2].map(|d| p[d] - pp[d] - 0.5 * DT * (v[d] + pv[d])));
            let rv = norm(&[0, 1, 2].map(|d| v[d] - pv[d] - 0.5 * DT * (a[d] + pa[d])));
            assert!(
                rp <= 50.0 * DT * DT * DT / 12.0 * tol + 1e-13,
                "p jumps ({rp}) at {}",
                sp.t
            );
            assert!(
                rv <= 50.0 * DT * DT / 4.0 * tol + 1e-12,
                "v jumps ({rv}) at {}",
                sp.t
            );
        }
        (pp, pv, pa) = (p, v, a);
        ang.check(&s.orientation().unwrap(), sp.t);
        if sp.status == Status::Done && (next == n || stopped) {
            break;
        }
    }
    let end = s.orientation().unwrap();
    assert_eq!((norm(&end.w), norm(&v)), (0.0, 0.0), "ends at rest");
    if !stopped {
        assert_eq!(&p[..], &pts[3 * (n - 1)..]);
        assert!(
            same_orientation(&end.q, &unit(qs[n - 1])),
            "final orientation"
        );
    } else {
        // A stop ends in one of the way points' orientations.
        assert!(
            qs.iter().any(|q| same_orientation(&end.q, &unit(*q))),
            "stop orientation {:?}",
            end.q
        );
    }
    outcomes
}

/// The seed of this file's proptests: `JERKPLAN_SEED` (a `u64`), or a
/// fixed default, so that every run (CI's too) meets the same cases; a long
/// local run sets `JERKPLAN_STREAM_CASES` for more of them and `JERKPLAN_SEED` for others.
fn seed() -> u64 {
    std::env::var("JERKPLAN_SEED")
        .ok()
        .and_then(|s| s.trim().replace('_', "").parse().ok())
        .unwrap_or(0x6f72_6965_6e74)
}

fn cases(default: u32) -> u32 {
    std::env::var("JERKPLAN_STREAM_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn quat() -> impl Strategy<Value = [f64; 4]> {
    prop::array::uniform4(-1.0f64..1.0).prop_filter("non-zero", |q| norm(q) > 0.1)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(200), rng_seed: proptest::test_runner::RngSeed::Fixed(seed()), ..ProptestConfig::default() })]

    /// Random 3-D way points and orientations pushed at random moments,
    /// every shape, with and without a stop.
    #[test]
    fn random_oriented_streams_keep_every_promise(
        pts in prop::collection::vec(-0.5f64..0.5, 9..21),
        qs in prop::collection::vec(quat(), 7),
        tight in prop_oneof![Just(0.0), 0.0f64..0.1],
        ahead in 0usize..3,
        shape in 0usize..3,
        stop_at in prop_oneof![Just(None), (0u64..3000).prop_map(Some)],
        repeat in prop::collection::vec(any::<bool>(), 7),
    ) {
        let n = pts.len() / 3;
        let pts = &pts[..3 * n];
        // Consecutive equal orientations on purpose (zero-angle sections).
        let mut qs = qs;
        for i in 1..qs.len() {
            if repeat[i] {
                qs[i] = qs[i - 1];
            }
        }
        prop_assume!((1..n).all(|i| pts[3 * i..3 * i + 3] != pts[3 * i - 3..3 * i]));
        run_stream(pts, &qs[..n], Shape::ALL[shape], tight, ahead, stop_at);
    }
}

#[test]
fn equal_orientations_at_consecutive_way_points_still_blend() {
    // Found by the C binding's tests: a zero-angle section was "carried"
    // across a re-plan and its pin check failed (OutOfRange on every push).
    let id = [1.0, 0.0, 0.0, 0.0];
    let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    let alim = Limits::new(1.5, 6.0, 60.0).unwrap();
    let mut s = Stream::new_oriented(
        OrientedArrayBuffers::<3, 8>::new(),
        lim,
        alim,
        DT,
        Shape::Smooth,
        0.05,
        &[0.0; 3],
        &id,
    )
    .unwrap();
    s.push_oriented(&[1.0, 0.0, 0.0], &id, None, None).unwrap();
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    for _ in 0..300 {
        s.next(&mut p, &mut v, &mut a, &mut j);
    }
    assert_eq!(
        s.push_oriented(&[1.0, 1.0, 0.0], &id, None, None),
        Ok(PushOutcome::Blended)
    );
    // And through the whole run checker, pushing one ahead.
    let pts = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 2.0, 1.0, 0.0];
    let outcomes = run_stream(&pts, &[id; 4], Shape::Smooth, 0.05, 1, None);
    assert!(outcomes.contains(&PushOutcome::Blended), "{outcomes:?}");
}

/// Regression: the first line of a re-plan is the rest of the old one, so
/// its deceleration to the pinned corner speed fits only to round-off; the
/// look-ahead then took the lower reachable interval (a near-stop) and the
/// carried rotation's pin broke (OutOfRange).
#[test]
fn pinned_corner_reached_to_round_off() {
    let pts = [
        0.0,
        0.0,
        0.0,
        -0.08814527028318962,
        -0.3292278502179161,
        0.0,
        -0.21052238305391147,
        -0.32371191942882716,
        -0.22889250594511387,
        0.0476492931973003,
        0.0,
        -0.44413899175815275,
        0.0,
        0.0,
        0.0,
    ];
    let q1 = [
        -0.22469260773300143,
        0.7472073808987529,
        -0.8716046606124912,
        -0.9994079670509094,
    ];
    let qs = [
        [
            0.0,
            0.35161801422009803,
            0.49737804712867745,
            0.42078710994304597,
        ],
        q1,
        q1,
        q1,
        [0.0, 0.0, 0.0, -0.6156652785201029],
    ];
    run_stream(&pts, &qs, Shape::Smooth, 0.053815358150657626, 2, None);
}

/// Issue 8: an oriented push whose previous way point ends a rotation
/// longer than its translation stops there (design §5 synchronisation), so
/// the push says `stops-at-previous` (or, once the arm decelerates into it,
/// `stops-at-previous-decelerating`), not `blended`, and the arm does come
/// to rest at that way point; without the long rotation the same corner is
/// blended.
#[test]
fn oriented_push_that_stops_does_not_say_blended() {
    let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    let alim = Limits::new(1.5, 6.0, 60.0).unwrap();
    let id = [1.0, 0.0, 0.0, 0.0];
    // A half turn about z: about 2.5 s at these angular limits, against
    // about 0.7 s for the 0.3 m line.
    let half = [0.0, 0.0, 0.0, 1.0];
    for shape in Shape::ALL {
        // (its orientation, outcome, pushed after ticks): 0.3 s in, the arm
        // without the rotation is too fast for the corner's blend.
        let cases = [
            (half, PushOutcome::Stops, 0),
            (half, PushOutcome::Stops, 300),
            (id, PushOutcome::Blended, 0),
            (id, PushOutcome::Blended, 20),
        ];
        for (q1, want, after) in cases {
            let mut s = Stream::new_oriented(
                OrientedArrayBuffers::<3, 8>::new(),
                lim,
                alim,
                DT,
                shape,
                0.05,
                &[0.0; 3],
                &id,
            )
            .unwrap();
            let corner = [0.3, 0.0, 0.0];
            s.push_oriented(&corner, &q1, None, None).unwrap();
            let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
            for _ in 0..after {
                s.next(&mut p, &mut v, &mut a, &mut j);
            }
            // A 45° corner: blending it beats stopping for every shape (the
            // per-corner choice of design §5 stops at a right angle here
            // for constant-jerk, which is then what the push must say).
            let outcome = s.push_oriented(&[0.6, 0.3, 0.0], &q1, None, None);
            let case = format!("{shape:?} {q1:?} after {after}: {outcome:?}");
            // Once in the stop's last deceleration the push is also
            // late (`stops-at-previous-decelerating`): a stop either way.
            let stop_said = matches!(
                outcome,
                Ok(PushOutcome::Stops | PushOutcome::StopsAtPrevious(_))
            );
            if want == PushOutcome::Stops {
                assert!(stop_said, "{case}");
            } else {
                assert_eq!(outcome, Ok(want), "{case}");
            }
            let mut slowest = f64::INFINITY;
            while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {
                if norm(&[0, 1, 2].map(|d| p[d] - corner[d])) <= 0.02 {
                    slowest = slowest.min(norm(&v));
                }
            }
            if want == PushOutcome::Stops {
                assert!(slowest <= 50.0 * DT * DT, "{case}: {slowest}");
            } else {
                assert!(slowest >= 0.05, "{case}: {slowest}");
            }
        }
    }
}

/// Issue 8: a take-over with orientations (`Stream::new_moving_oriented`):
/// the translation moving (along its velocity, or with an acceleration
/// across it: the stop first, design §11), the orientation at rest. The
/// first set-point is the arm's state, then every set-point keeps the
/// translation and angular limits, p, v, a, q, ω continuous, and the
/// motion ends at rest exactly at the last way point in its orientation.
/// Before, the core had no oriented take-over (Python refused it).
#[test]
fn a_take_over_with_orientations_keeps_every_promise() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let alim = Limits::new(1.5, 6.0, 60.0).unwrap();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let starts: [([f64; 3], [f64; 3]); 5] = [
        ([0.6, 0.0, 0.0], [0.0; 3]),
        ([0.3, 0.4, 0.0], [1.5, 2.0, 0.0]),
        ([0.5, 0.0, 0.0], [-3.0, 0.0, 0.0]),
        ([0.4, 0.0, 0.0], [0.0, 2.0, 0.0]),
        ([0.0; 3], [0.0, 0.0, 2.5]),
    ];
    for shape in Shape::ALL {
        for (v0, a0) in starts {
            let q0 = [0.0, 1.0, 0.0, 0.0];
            let mut s = Stream::new_moving_oriented(
                OrientedArrayBuffers::<3, 8>::new(),
                StreamLimits::Norm(lim),
                alim,
                DT,
                shape,
                0.05,
                &[0.1, 0.2, 0.3],
                &q0,
                &v0,
                &a0,
                &[0.0; 3],
                &[0.0; 3],
            )
            .unwrap();
            let pts = [[0.6, 0.2, 0.3], [0.6, 0.6, 0.0], [0.0, 0.3, 0.1]];
            let qs = [[h, h, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.5, 0.5, 0.5, 0.5]];
            let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
            let (mut pp, mut pv, mut pa) = ([0.0; 3], [0.0; 3], [0.0; 3]);
            let mut ang = Angular {
                lim: alim,
                prev: None,
            };
            let tol = 1.0 + LIMIT_RELATIVE;
            let case = format!("{shape:?} v {v0:?} a {a0:?}");
            for k in 0..100_000u64 {
                if k == 20 {
                    for (x, q) in pts.iter().zip(&qs) {
                        s.push_oriented(x, q, None, None).unwrap();
                    }
                }
                let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                if k == 0 {
                    assert_eq!(p, [0.1, 0.2, 0.3], "{case}");
                    for d in 0..3 {
                        assert!((v[d] - v0[d]).abs() <= 1e-12, "{case}: v {v:?}");
                        assert!((a[d] - a0[d]).abs() <= 1e-9, "{case}: a {a:?}");
                    }
                    let o = s.orientation().unwrap();
                    assert_eq!((o.q, norm(&o.w)), (q0, 0.0), "{case}");
                }
                assert!(
                    norm(&v) <= tol && norm(&a) <= 5.0 * tol && norm(&j) <= 50.0 * tol,
                    "{case}: limits at {}",
                    sp.t
                );
                if k > 0 {
                    let rp = norm(&[0, 1, 2].map(|d| p[d] - pp[d] - 0.5 * DT * (v[d] + pv[d])));
                    let rv = norm(&[0, 1, 2].map(|d| v[d] - pv[d] - 0.5 * DT * (a[d] + pa[d])));
                    assert!(
                        rp <= 50.0 * DT * DT * DT / 12.0 * tol + 1e-13,
                        "{case}: p at {}",
                        sp.t
                    );
                    assert!(
                        rv <= 50.0 * DT * DT / 4.0 * tol + 1e-12,
                        "{case}: v at {}",
                        sp.t
                    );
                }
                (pp, pv, pa) = (p, v, a);
                ang.check(&s.orientation().unwrap(), sp.t);
                if sp.status == Status::Done && k > 20 {
                    break;
                }
            }
            assert_eq!(p, pts[2], "{case}");
            let end = s.orientation().unwrap();
            assert!(
                same_orientation(&end.q, &unit(qs[2])),
                "{case}: {:?}",
                end.q
            );
            assert_eq!(norm(&end.w), 0.0, "{case}");
        }
    }
}

/// Issue 8: a take-over of a rotating arm (design §11, "A rotating arm"):
/// angular velocity and acceleration along each other, across each other,
/// alone, with the translation at rest, moving on its line and
/// accelerating across it, every shape. The first set-point is the arm's
/// state (p, v, a, q, ω, dω); every set-point keeps the translation and
/// angular limits, p, v, a, q, ω continuous (the checker of
/// `run_stream`); the arm is at rest before it follows the pushed way
/// points, and ends at rest exactly at the last one in its orientation;
/// `stop()` right after the take-over rests where the brake ends. Before,
/// a rotating arm could not be taken over.
#[test]
fn a_rotating_arm_is_taken_over() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let alim = Limits::new(1.5, 6.0, 60.0).unwrap();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let translations: [([f64; 3], [f64; 3]); 3] = [
        ([0.0; 3], [0.0; 3]),
        ([0.5, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.3, 0.4, 0.0], [0.0, 0.0, 2.0]),
    ];
    let rotations: [([f64; 3], [f64; 3]); 5] = [
        ([0.0, 0.0, 1.2], [0.0, 0.0, 3.0]),
        ([0.8, -0.6, 0.3], [-2.0, 1.5, -0.75]),
        ([1.0, 0.0, 0.0], [0.0, 4.0, 1.0]),
        ([0.0; 3], [0.0, 5.0, 0.0]),
        ([1.4, 0.2, 0.0], [0.0; 3]),
    ];
    let q0 = unit([0.9, 0.1, -0.3, 0.2]);
    let tol = 1.0 + LIMIT_RELATIVE;
    for shape in Shape::ALL {
        for (v0, a0) in translations {
            for (w0, dw0) in rotations {
                for stop in [false, true] {
                    let case =
                        format!("{shape:?} v {v0:?} a {a0:?} ω {w0:?} dω {dw0:?} stop {stop}");
                    let mut s = Stream::new_moving_oriented(
                        OrientedArrayBuffers::<3, 8>::new(),
                        StreamLimits::Norm(lim),
                        alim,
                        DT,
                        shape,
                        0.05,
                        &[0.1, 0.2, 0.3],
                        &q0,
                        &v0,
                        &a0,
                        &w0,
                        &dw0,
                    )
                    .unwrap();
                    let pts = [[0.6, 0.2, 0.3], [0.6, 0.6, 0.0]];
                    let qs = [[h, h, 0.0, 0.0], [0.5, 0.5, 0.5, 0.5]];
                    if stop {
                        s.stop().unwrap();
                    } else {
                        // Planned from the brake's rest point.
                        let first = s.push_oriented(&pts[0], &qs[0], None, None);
                        assert_eq!(first, Ok(PushOutcome::FromRest), "{case}");
                        s.push_oriented(&pts[1], &qs[1], None, None).unwrap();
                    }
                    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
                    let (mut pp, mut pv, mut pa) = ([0.0; 3], [0.0; 3], [0.0; 3]);
                    let mut ang = Angular {
                        lim: alim,
                        prev: None,
                    };
                    let mut rested = false;
                    for k in 0..100_000u64 {
                        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                        let o = s.orientation().unwrap();
                        if k == 0 {
                            assert_eq!(p, [0.1, 0.2, 0.3], "{case}");
                            assert!(same_orientation(&o.q, &q0), "{case}: q {:?}", o.q);
                            for d in 0..3 {
                                assert!((v[d] - v0[d]).abs() <= 1e-12, "{case}: v {v:?}");
                                assert!((a[d] - a0[d]).abs() <= 1e-9, "{case}: a {a:?}");
                                assert!((o.w[d] - w0[d]).abs() <= 1e-12, "{case}: ω {:?}", o.w);
                                assert!((o.dw[d] - dw0[d]).abs() <= 1e-9, "{case}: dω {:?}", o.dw);
                            }
                        }
                        assert!(
                            norm(&v) <= tol && norm(&a) <= 5.0 * tol && norm(&j) <= 50.0 * tol,
                            "{case}: limits at {}",
                            sp.t
                        );
                        if k > 0 {
                            let rp =
                                norm(&[0, 1, 2].map(|d| p[d] - pp[d] - 0.5 * DT * (v[d] + pv[d])));
                            let rv =
                                norm(&[0, 1, 2].map(|d| v[d] - pv[d] - 0.5 * DT * (a[d] + pa[d])));
                            assert!(
                                rp <= 50.0 * DT * DT * DT / 12.0 * tol + 1e-13,
                                "{case}: p at {}",
                                sp.t
                            );
                            assert!(
                                rv <= 50.0 * DT * DT / 4.0 * tol + 1e-12,
                                "{case}: v at {}",
                                sp.t
                            );
                        }
                        (pp, pv, pa) = (p, v, a);
                        ang.check(&o, sp.t);
                        // Rest between the brake and the path: both at once.
                        let still = norm(&v) == 0.0 && norm(&a) == 0.0 && norm(&o.w) == 0.0;
                        rested |= still && k > 0;
                        if sp.status == Status::Done {
                            break;
                        }
                    }
                    assert!(rested, "{case}: never at rest");
                    let end = s.orientation().unwrap();
                    assert_eq!((norm(&end.w), norm(&v)), (0.0, 0.0), "{case}");
                    if !stop {
                        assert_eq!(p, pts[1], "{case}");
                        assert!(
                            same_orientation(&end.q, &unit(qs[1])),
                            "{case}: {:?}",
                            end.q
                        );
                    }
                }
            }
        }
    }
}

/// Design §11, "A rotating arm": the angular brake of a rotating take-over
/// is certified as the translation's stop first is
/// (`Stream::take_over_angular_proof`; before, `take_over_proof` reported
/// only the translation's, `None` here, and nothing reported the brake's).
/// Three starts under angular limits `wmax` / 5 / 50: spinning with a
/// speed-up across (wmax 1; the start whose equal jerk split exceeds
/// `|ω| = 1`: the certificate must pick another stop, proven throughout),
/// at the limit 0.1 with 4 across it (`|ω|` grows at once: a brake back
/// inside, `t_in > 0`), and slowing along its axis (wmax 1; a one-axis
/// frame). At every tick `|ω| ≤ wmax` from `t_in` on and `≤ peak` before,
/// `|dω| ≤ 5`, `|ddω| ≤ 50`; the brake ends at rest.
#[test]
fn the_angular_brake_is_certified_as_the_translation_is() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let starts: [([f64; 3], [f64; 3], f64); 3] = [
        (
            [
                -0.16882525782319618,
                0.6061369502782382,
                -0.7088870451164291,
            ],
            [
                -3.0319667746430583,
                -1.3253415518204157,
                -2.5093589458632186,
            ],
            1.0,
        ),
        ([0.0, 0.0, 0.1], [4.0, 0.0, 0.0], 0.1),
        ([0.0, 0.6, 0.0], [0.0, -2.0, 0.0], 1.0),
    ];
    let norm = |x: [f64; 3]| (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    let tol = 1.0 + LIMIT_RELATIVE;
    for shape in Shape::ALL {
        for (w0, dw0, wmax) in starts {
            let what = format!("{shape:?} {w0:?} {dw0:?}");
            let alim = Limits::new(wmax, 5.0, 50.0).unwrap();
            let throughout = wmax == 1.0;
            let mut s = Stream::new_moving_oriented(
                OrientedArrayBuffers::<2, 8>::new(),
                StreamLimits::Norm(lim),
                alim,
                DT,
                shape,
                0.05,
                &[0.0, 0.0],
                &[1.0, 0.0, 0.0, 0.0],
                &[0.0, 0.0],
                &[0.0, 0.0],
                &w0,
                &dw0,
            )
            .unwrap();
            assert_eq!(
                s.take_over_proof(),
                None,
                "{what}: the translation is at rest"
            );
            let proof = s.take_over_angular_proof().expect(&what);
            assert_eq!(proof.t_in == 0.0, throughout, "{what}: {proof:?}");
            if throughout {
                assert!(proof.peak <= wmax * tol, "{what}: {proof:?}");
            } else {
                assert!(
                    proof.peak > wmax && proof.peak < f64::INFINITY,
                    "{what}: {proof:?}"
                );
            }
            let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
            let mut before = 0.0f64;
            let mut rest = false;
            for _ in 0..20_000 {
                let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                let o = s.orientation().unwrap();
                let wn = norm(o.w);
                if sp.t >= proof.t_in {
                    assert!(wn <= wmax * tol, "{what} t {}: |w| {wn}", sp.t);
                } else {
                    before = before.max(wn);
                    assert!(wn <= proof.peak, "{what} t {}: |w| {wn}", sp.t);
                }
                assert!(norm(o.dw) <= 5.0 * tol, "{what} t {}: dw {:?}", sp.t, o.dw);
                assert!(
                    norm(o.ddw) <= 50.0 * tol,
                    "{what} t {}: ddw {:?}",
                    sp.t,
                    o.ddw
                );
                if sp.status == Status::Done {
                    assert_eq!((o.w, o.dw), ([0.0; 3], [0.0; 3]), "{what}: at rest");
                    rest = true;
                    break;
                }
            }
            assert!(rest, "{what}: not at rest");
            if !throughout {
                // Over the limit before `t_in`: a brake, not a stop within it.
                assert!(before > 1.5 * wmax, "{what}: {before}");
            }
        }
    }
}
