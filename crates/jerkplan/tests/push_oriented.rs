//! Issue 8, oriented pushes from a tick (design §5, "Pushing with
//! orientations"): a push on an oriented stream re-plans from the arm's
//! state at the next tick as without orientations, and `smooth` keeps its
//! jerk continuity there. Way points (the thesis §5.2 path, random 3-D
//! paths) are pushed at random ticks of the motion before them, every
//! shape; beside each stream runs a clone that did not get the push. The
//! first set-point where the two differ is where the re-plan took over:
//! there the pushed stream's p, v, a (and for `smooth` j) equal the
//! clone's to the bounds `tests/stream.rs`
//! (`smooth_stays_jerk_continuous_across_pushes_from_a_tick`) uses
//! without orientations, and its orientation, ω, dω (and for `smooth` the
//! angular jerk) likewise. Every set-point keeps the translation and
//! angular limits (jerk within ±jmax for every shape), unit quaternions,
//! p, v, a, q, ω continuous, and the run ends at rest at the last way
//! point in its orientation.

mod common;
use common::{norm, Rng};
use jerkplan::orientation::AngularState;
use jerkplan::stream::{OrientedArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};

const DT: f64 = 1e-3;

/// A rotation about z by `theta` (radians) as a quaternion.
fn about_z(theta: f64) -> [f64; 4] {
    [(0.5 * theta).cos(), 0.0, 0.0, (0.5 * theta).sin()]
}

/// The thesis §5.2 path (thesis limits) with the orientations of
/// `tests/stop_oriented.rs`: turns about z, then a tilt about x.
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

fn unit(q: [f64; 4]) -> [f64; 4] {
    let n = norm(&q);
    q.map(|x| x / n)
}

fn same_orientation(a: &[f64; 4], b: &[f64; 4]) -> bool {
    let d: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    (d.abs() - 1.0).abs() < 1e-9
}

fn gap(x: &[f64], y: &[f64]) -> f64 {
    norm(&x.iter().zip(y).map(|(a, b)| a - b).collect::<Vec<_>>())
}

/// What the pushes of one run did.
#[derive(Default, Debug, Clone, Copy)]
struct Pushes {
    /// Pushes while moving.
    moving: usize,
    /// Of those, re-planned from the next tick (the first set-point after
    /// the push already differs from the clone's).
    next_tick: usize,
    /// The largest jerk step at a re-plan's first set-point, against the
    /// clone's (translation, angular), relative to the limits.
    worst_j: f64,
    worst_ddw: f64,
}

/// One run: `pts` (`D` axes) with orientations `qs`, the first `ahead` way
/// points pushed first and each later one at a random tick (`1..=spread` ticks) after
/// the one before.
#[allow(clippy::too_many_arguments)]
fn run<const D: usize>(
    pts: &[f64],
    qs: &[[f64; 4]],
    lim: Limits,
    alim: Limits,
    shape: Shape,
    tight: f64,
    spread: f64,
    ahead: usize,
    rng: &mut Rng,
) -> Pushes {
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
    let n = pts.len() / D;
    // One or two way points ahead: a rotation in progress keeps its timing
    // and the previous last way point ends it at rest, so with two ahead a
    // push re-plans from a tick where the corner after the arm is not the
    // previous last way point (design §5, "Pushing with orientations").
    for i in 1..=ahead {
        s.push_oriented(&pts[D * i..D * i + D], &qs[i], None, None)
            .unwrap();
    }
    let mut next = ahead + 1;
    let tol = 1.0 + LIMIT_RELATIVE;
    let (vm, am, jm) = (lim.max_velocity(), lim.max_acceleration(), lim.max_jerk());
    let (wm, dwm, ddwm) = (
        alim.max_velocity(),
        alim.max_acceleration(),
        alim.max_jerk(),
    );
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    let (mut q, mut qv, mut qa, mut qj) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    let (mut pp, mut pv, mut pa) = ([0.0; D], [0.0; D], [0.0; D]);
    let mut prev: Option<AngularState> = None;
    let mut out = Pushes::default();
    let mut wait = 1 + (rng.uniform() * spread) as u64;
    // The clone without the last push, until the two streams differ.
    let mut shadow: Option<(Stream<OrientedArrayBuffers<D, 8>>, bool)> = None;
    for k in 0..10_000_000u64 {
        wait = wait.saturating_sub(1);
        if wait == 0 && next < n {
            if shadow.is_none() && s.status() == Status::Moving {
                shadow = Some((s.clone(), true));
                out.moving += 1;
            }
            s.push_oriented(&pts[D * next..D * next + D], &qs[next], None, None)
                .unwrap();
            next += 1;
            wait = 1 + (rng.uniform() * spread) as u64;
        }
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        let t = sp.t;
        let o = s.orientation().unwrap();
        if let Some((old, first)) = &mut shadow {
            old.next(&mut q, &mut qv, &mut qa, &mut qj);
            let oo = old.orientation().unwrap();
            let same = (p, v, a, j) == (q, qv, qa, qj) && o == oo;
            if !same {
                // The re-plan's first set-point. A re-plan from a tick
                // starts in the arm's state there: p, v, a (and q, ω, dω,
                // the rotation in progress kept) to round-off. One from a
                // zero-acceleration instant between two ticks is a part of
                // a tick into its motion: its first set-point differs from
                // the clone's by what a tick of jerk within ±jmax allows.
                // (A clone at rest, or a rotation starting between the
                // ticks, can match the first of those to round-off too:
                // from rest a tick's motion is tiny.)
                let at_tick = norm(&qv) > 0.0
                    && gap(&p, &q) <= 1e-9
                    && gap(&v, &qv) <= 1e-12 * vm
                    && gap(&a, &qa) <= 1e-9 * am
                    && gap(&o.q, &oo.q) <= 1e-12
                    && gap(&o.w, &oo.w) <= 1e-12 * wm
                    && gap(&o.dw, &oo.dw) <= 1e-9 * dwm;
                let (jt, ddwt) = (jm * DT, ddwm * DT);
                let (bp, bv, ba, bq, bw, bdw) = if at_tick {
                    (1e-9, 1e-9, 1e-6, 1e-9, 1e-9, 1e-6)
                } else {
                    let (pd, vd, ad) = (jt * DT * DT / 3.0, jt * DT, 2.0 * jt);
                    let (qd, wd, dwd) = (ddwt * DT * DT / 3.0, ddwt * DT, 2.0 * ddwt);
                    (1e-9 + pd, vd, ad, 1e-9 + qd, wd, dwd)
                };
                out.next_tick += usize::from(*first && at_tick);
                let case = format!("{shape:?} t = {t} (from a tick: {at_tick})");
                assert!(gap(&p, &q) <= bp, "{case}: p {p:?} against {q:?}");
                assert!(gap(&v, &qv) <= bv, "{case}: v {v:?} against {qv:?}");
                assert!(gap(&a, &qa) <= ba, "{case}: a {a:?} against {qa:?}");
                assert!(gap(&o.q, &oo.q) <= bq, "{case}: q {o:?} against {oo:?}");
                assert!(gap(&o.w, &oo.w) <= bw, "{case}: ω {o:?} against {oo:?}");
                assert!(gap(&o.dw, &oo.dw) <= bdw, "{case}: dω {o:?} against {oo:?}");
                let (dj, dddw) = (gap(&j, &qj) / jm, gap(&o.ddw, &oo.ddw) / ddwm);
                if shape == Shape::Smooth && at_tick {
                    // `smooth`'s promise: no jerk step (design §7).
                    out.worst_j = out.worst_j.max(dj);
                    out.worst_ddw = out.worst_ddw.max(dddw);
                    assert!(
                        dj <= 1e-4,
                        "{case}: j {j:?} against the arm's {qj:?} ({dj} jmax)"
                    );
                    assert!(
                        dddw <= 1e-4,
                        "{case}: angular jerk {:?} against {:?}",
                        o.ddw,
                        oo.ddw
                    );
                }
                shadow = None;
            } else {
                *first = false;
            }
        }
        assert!(norm(&v) <= vm * tol, "{shape:?} |v| at {t}");
        assert!(norm(&a) <= am * tol, "{shape:?} |a| at {t}");
        assert!(norm(&j) <= jm * tol, "{shape:?} |j| at {t}");
        assert!((norm(&o.q) - 1.0).abs() < 1e-12, "|q| at {t}");
        assert!(norm(&o.w) <= wm * tol, "{shape:?} |ω| at {t}");
        assert!(norm(&o.dw) <= dwm * tol, "{shape:?} |dω| at {t}");
        assert!(norm(&o.ddw) <= ddwm * tol, "{shape:?} |ddω| at {t}");
        if k > 0 {
            let rp = gap(
                &(0..D).map(|d| p[d] - pp[d]).collect::<Vec<_>>(),
                &(0..D)
                    .map(|d| 0.5 * DT * (v[d] + pv[d]))
                    .collect::<Vec<_>>(),
            );
            let rv = gap(
                &(0..D).map(|d| v[d] - pv[d]).collect::<Vec<_>>(),
                &(0..D)
                    .map(|d| 0.5 * DT * (a[d] + pa[d]))
                    .collect::<Vec<_>>(),
            );
            assert!(
                rp <= jm * DT * DT * DT / 12.0 * tol + 1e-13 * vm,
                "p jumps at {t}"
            );
            assert!(
                rv <= jm * DT * DT / 4.0 * tol + 1e-12 * vm,
                "v jumps at {t}"
            );
        }
        if let Some(w) = prev {
            let dq = gap(&o.q, &w.q);
            assert!(dq <= 0.5 * wm * DT * tol + 1e-12, "q jumps by {dq} at {t}");
            let rw = norm(&[0, 1, 2].map(|d| o.w[d] - w.w[d] - 0.5 * DT * (o.dw[d] + w.dw[d])));
            assert!(
                rw <= ddwm * DT * DT / 4.0 * tol + 1e-12 * wm,
                "ω jumps at {t}"
            );
        }
        (pp, pv, pa) = (p, v, a);
        prev = Some(o);
        if sp.status == Status::Done && next == n && shadow.is_none() {
            break;
        }
    }
    assert_eq!(
        &p[..],
        &pts[D * (n - 1)..],
        "{shape:?}: ends at the last way point"
    );
    let end = s.orientation().unwrap();
    assert!(
        same_orientation(&end.q, &unit(qs[n - 1])),
        "{shape:?}: end orientation"
    );
    assert_eq!((norm(&end.w), norm(&v)), (0.0, 0.0), "ends at rest");
    out
}

/// The §5.2 path, every shape, two angular limits (loose: rotations fit
/// their sections; tight: some stop the translation), one or two way
/// points pushed ahead, 20 runs each. With loose limits and two ahead, at
/// least a fifth of the pushes while moving re-plan from the next tick
/// for every shape (before, `sine` none of 58 and `smooth` 2 of 63: the
/// line from a mid-ramp state did not pass way point 1 when the carried
/// rotation ended, and the tick was given up).
#[test]
fn oriented_pushes_from_a_tick_keep_each_shapes_promise_on_the_5_2_path() {
    let (pts, qs) = section_5_2();
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    let mut rng = Rng(0x0F1E_2D3C_4B5A_6978);
    for alim in [
        Limits::new(2.0, 10.0, 100.0).unwrap(),
        Limits::new(0.5, 2.0, 20.0).unwrap(),
    ] {
        for ahead in [1, 2] {
            for shape in Shape::ALL {
                let mut all = Pushes::default();
                for _ in 0..20 {
                    let r = run::<2>(&pts, &qs, lim, alim, shape, 10.0, 400.0, ahead, &mut rng);
                    all.moving += r.moving;
                    all.next_tick += r.next_tick;
                    all.worst_j = all.worst_j.max(r.worst_j);
                    all.worst_ddw = all.worst_ddw.max(r.worst_ddw);
                }
                println!(
                    "5.2 {shape:?} ω_max {} ahead {ahead}: {} pushes while moving, {} from the next tick, jerk step {:.3e} jmax, angular {:.3e}",
                    alim.max_velocity(),
                    all.moving,
                    all.next_tick,
                    all.worst_j,
                    all.worst_ddw
                );
                if alim.max_velocity() == 2.0 && ahead == 2 {
                    assert!(5 * all.next_tick >= all.moving, "{shape:?}: {all:?}");
                }
            }
        }
    }
}

/// Random 3-D oriented paths (4 to 7 way points, random orientations),
/// every shape, 100 runs each.
#[test]
fn oriented_pushes_from_a_tick_keep_each_shapes_promise_on_random_paths() {
    let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
    let alim = Limits::new(1.5, 6.0, 60.0).unwrap();
    let mut rng = Rng(0x0005_EED0_F012_1E47);
    for shape in Shape::ALL {
        let mut all = Pushes::default();
        for _ in 0..100 {
            let n = 4 + (rng.uniform() * 4.0) as usize;
            let pts: Vec<f64> = (0..3 * n).map(|_| rng.uniform() - 0.5).collect();
            // Turns of up to 0.6 rad between way points, about random
            // axes: most fit their sections, some stop the translation.
            let mut qs = vec![unit([0; 4].map(|_: i32| rng.uniform() - 0.5))];
            for _ in 1..n {
                let axis = unit([
                    0.0,
                    rng.uniform() - 0.5,
                    rng.uniform() - 0.5,
                    rng.uniform() - 0.5,
                ]);
                let h = 0.3 * rng.uniform();
                let r = [
                    h.cos(),
                    axis[1] * h.sin(),
                    axis[2] * h.sin(),
                    axis[3] * h.sin(),
                ];
                let p = *qs.last().unwrap();
                qs.push([
                    p[0] * r[0] - p[1] * r[1] - p[2] * r[2] - p[3] * r[3],
                    p[0] * r[1] + p[1] * r[0] + p[2] * r[3] - p[3] * r[2],
                    p[0] * r[2] - p[1] * r[3] + p[2] * r[0] + p[3] * r[1],
                    p[0] * r[3] + p[1] * r[2] - p[2] * r[1] + p[3] * r[0],
                ]);
            }
            let tight = 0.1 * rng.uniform();
            let r = run::<3>(&pts, &qs, lim, alim, shape, tight, 800.0, 2, &mut rng);
            all.moving += r.moving;
            all.next_tick += r.next_tick;
            all.worst_j = all.worst_j.max(r.worst_j);
            all.worst_ddw = all.worst_ddw.max(r.worst_ddw);
        }
        println!(
            "random {shape:?}: {} pushes while moving, {} from the next tick, jerk step {:.3e} jmax, angular {:.3e}",
            all.moving, all.next_tick, all.worst_j, all.worst_ddw
        );
        // Before, `sine` 16 of 190 and `smooth` 30 of 208.
        assert!(5 * all.next_tick >= all.moving, "{shape:?}: {all:?}");
    }
}
