//! Issue 8: a `stop()` whose next tick is inside a blend keeps the blend's
//! curve and re-times it (design §5, "Stopping inside a blend"). Random
//! paths (2, 3, 6, 7-D), every shape, norm and per-axis limits, all way
//! points pushed first, stopped at a random tick inside a random blend,
//! sampled densely (a period of 1e-4 of the motion's time scale): every
//! set-point within the limits, p, v, a continuous (trapezoid bounds over a
//! tick), every braking set-point on the planned path's trace, rest
//! reached exactly.

mod common;
use common::{norm, Rng};
use jerkplan::path::{plan_path, AxisLimits, PathLimits, PathOptions, PieceKind, WaypointPlan};
use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};

/// The limits of a case: norms, or per axis (then `Some` of the three
/// per-axis arrays).
struct Lims {
    norm: Limits,
    axes: Option<[Vec<f64>; 3]>,
}

impl Lims {
    /// Whether `x` (v, a or j: `which` 0, 1, 2) is within its limit.
    fn within(&self, x: &[f64], which: usize) -> bool {
        let tol = 1.0 + LIMIT_RELATIVE;
        match &self.axes {
            None => {
                let m = [
                    self.norm.max_velocity(),
                    self.norm.max_acceleration(),
                    self.norm.max_jerk(),
                ][which];
                norm(x) <= m * tol
            }
            Some(ax) => x.iter().zip(&ax[which]).all(|(x, m)| x.abs() <= m * tol),
        }
    }

    /// The largest jerk of any axis (for the continuity bounds).
    fn jerk_bound(&self) -> f64 {
        match &self.axes {
            None => self.norm.max_jerk(),
            Some(ax) => norm(&ax[2]),
        }
    }
}

/// Distance from `x` to the polyline `trace` (points of `d` numbers),
/// searched forward from `*from` (the braking arm moves forward along the
/// path, so its nearest segment never goes back).
fn distance_to_trace(x: &[f64], trace: &[f64], d: usize, from: &mut usize) -> f64 {
    let n = trace.len() / d;
    let seg = |i: usize| {
        let (a, b) = (&trace[i * d..(i + 1) * d], &trace[(i + 1) * d..(i + 2) * d]);
        let ab: Vec<f64> = a.iter().zip(b).map(|(a, b)| b - a).collect();
        let ax: Vec<f64> = a.iter().zip(x).map(|(a, x)| x - a).collect();
        let l2 = ab.iter().map(|y| y * y).sum::<f64>();
        let t = if l2 > 0.0 {
            (ax.iter().zip(&ab).map(|(p, q)| p * q).sum::<f64>() / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        norm(
            &ax.iter()
                .zip(&ab)
                .map(|(p, q)| p - t * q)
                .collect::<Vec<_>>(),
        )
    };
    let mut best = f64::INFINITY;
    let mut at = *from;
    for i in *from..n.saturating_sub(1) {
        let e = seg(i);
        if e < best {
            best = e;
            at = i;
        }
        // Far past the best match: the trace has moved on.
        if i > at + 64 {
            break;
        }
    }
    *from = at;
    best
}

/// One case; returns whether the arm came to rest sooner than by finishing
/// the blend and stopping after it (the curve was re-timed).
fn case<const D: usize>(rng: &mut Rng, shape: Shape, per_axis: bool) -> Option<bool> {
    let scale = 0.1 * 100f64.powf(rng.uniform());
    let lim = Limits::new(scale, 5.0 * scale, 50.0 * scale).unwrap();
    let n = 3 + (rng.uniform() * 4.0) as usize;
    let pts: Vec<f64> = (0..n * D)
        .map(|_| (6.0 * rng.uniform() - 3.0) * scale)
        .collect();
    let tight = (0.2 + 0.8 * rng.uniform()) * scale;
    let mut axes = [[0.0; D]; 3];
    for (k, row) in axes.iter_mut().enumerate() {
        for x in row.iter_mut() {
            *x = [lim.max_velocity(), lim.max_acceleration(), lim.max_jerk()][k]
                * (0.3 + 0.7 * rng.uniform());
        }
    }
    let (stream_lim, lims) = if per_axis {
        let mut v = [0.0; 16];
        let mut a = [0.0; 16];
        let mut j = [0.0; 16];
        v[..D].copy_from_slice(&axes[0]);
        a[..D].copy_from_slice(&axes[1]);
        j[..D].copy_from_slice(&axes[2]);
        (
            StreamLimits::PerAxis { v, a, j, n: D },
            Lims {
                norm: lim,
                axes: Some([axes[0].to_vec(), axes[1].to_vec(), axes[2].to_vec()]),
            },
        )
    } else {
        (
            StreamLimits::Norm(lim),
            Lims {
                norm: lim,
                axes: None,
            },
        )
    };
    let path_lim = match &lims.axes {
        None => PathLimits::Norm(lim),
        Some([v, a, j]) => PathLimits::PerAxis(AxisLimits::new(v, a, j).unwrap()),
    };
    let opts = PathOptions {
        tightness: tight,
        shape,
        ..Default::default()
    };
    let mut slots = vec![WaypointPlan::default(); n];
    let path = plan_path(&pts, D, &path_lim, &opts, &mut slots).ok()?;
    let blends: Vec<_> = path
        .pieces()
        .filter(|p| p.kind == PieceKind::Blend && p.end > p.start)
        .collect();
    if blends.is_empty() {
        return None;
    }
    let b = blends[(rng.uniform() * blends.len() as f64) as usize % blends.len()];
    // Dense: 1e-4 of the time scale amax/jmax.
    let dt = 1e-4 * lim.max_acceleration() / lim.max_jerk() * 10.0;
    let t_stop = b.start + rng.uniform() * (b.end - b.start);
    let k_stop = (t_stop / dt) as u64;
    let mut s = Stream::new(
        ArrayBuffers::<D, 8>::new(),
        stream_lim,
        dt,
        shape,
        tight,
        &pts[..D],
    )
    .unwrap();
    for w in pts[D..].chunks(D) {
        s.push(w, None, None).unwrap();
    }
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    for _ in 0..k_stop {
        s.next(&mut p, &mut v, &mut a, &mut j);
    }
    // The trace of the planned path from here: a copy run without the stop.
    let mut copy = s.clone();
    let mut trace = p.to_vec();
    let (mut q, mut qv, mut qa, mut qj) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    while copy.next(&mut q, &mut qv, &mut qa, &mut qj).status != Status::Done {
        trace.extend_from_slice(&q);
    }
    trace.extend_from_slice(&q);
    let t0 = s.time();
    if s.status() == Status::Done {
        return None;
    }
    // The stop as it was before the re-timing: the blend finished, then
    // the stop from the first tick after it (a copy stopped there).
    let mut late = s.clone();
    while late.time() < b.end {
        late.next(&mut q, &mut qv, &mut qa, &mut qj);
    }
    late.stop().unwrap();
    while late.next(&mut q, &mut qv, &mut qa, &mut qj).status != Status::Done {}
    let late_rest = late.time() - dt;
    s.stop().unwrap();
    let (vj, vj_dt) = (lims.jerk_bound(), dt);
    let mut prev = (p, v, a);
    let mut from = 0;
    let scale_p = pts.iter().fold(scale, |m, x| m.max(x.abs()));
    loop {
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        let t = sp.t;
        assert!(lims.within(&v, 0), "{shape:?} {D}-D: v {v:?} at {t}");
        assert!(lims.within(&a, 1), "{shape:?} {D}-D: a {a:?} at {t}");
        assert!(lims.within(&j, 2), "{shape:?} {D}-D: j {j:?} at {t}");
        // Trapezoid bounds over one tick (a is |j|-Lipschitz).
        let (pp, pv, pa) = prev;
        let res = |x: &[f64; D], xp: &[f64; D], d: &[f64; D], dp: &[f64; D]| {
            norm(
                &(0..D)
                    .map(|k| x[k] - xp[k] - 0.5 * dt * (d[k] + dp[k]))
                    .collect::<Vec<_>>(),
            )
        };
        let round = 1e-12 * scale_p;
        assert!(
            res(&v, &pv, &a, &pa) <= vj * vj_dt * vj_dt / 4.0 * (1.0 + 1e-6) + round,
            "{shape:?} {D}-D: v jumps at {t}"
        );
        assert!(
            res(&p, &pp, &v, &pv) <= vj * dt * dt * dt / 12.0 * (1.0 + 1e-6) + round,
            "{shape:?} {D}-D: p jumps at {t}"
        );
        let na: f64 = (0..D).map(|k| (a[k] - pa[k]).powi(2)).sum::<f64>().sqrt();
        assert!(
            na <= vj * dt * (1.0 + 1e-6) + round,
            "{shape:?} {D}-D: a jumps at {t}"
        );
        // On the planned path's trace (its chords are within
        // dt²·amax/8 of the curve).
        let e = distance_to_trace(&p, &trace, D, &mut from);
        assert!(
            e <= 1e-7 * scale_p,
            "{shape:?} {D}-D: {e} off the path at {t} (stop at {t0})"
        );
        prev = (p, v, a);
        if sp.status == Status::Done {
            break;
        }
        assert!(t < t0 + 100.0 * path.duration(), "never ends");
    }
    assert!(v.iter().chain(&a).all(|x| *x == 0.0), "not at rest");
    let rest = s.time() - dt;
    Some(rest < late_rest - dt)
}

#[test]
fn stop_in_a_blend_keeps_the_curve_and_the_limits() {
    let mut rng = Rng(0x5DEE_CE66_D1CE_4E5B);
    let (mut cases, mut inside) = (0, 0);
    for i in 0..240 {
        let shape = Shape::ALL[i % 3];
        let per_axis = i / 3 % 2 == 1;
        let r = match i / 6 % 4 {
            0 => case::<2>(&mut rng, shape, per_axis),
            1 => case::<3>(&mut rng, shape, per_axis),
            2 => case::<6>(&mut rng, shape, per_axis),
            _ => case::<7>(&mut rng, shape, per_axis),
        };
        if let Some(x) = r {
            cases += 1;
            inside += usize::from(x);
        }
    }
    eprintln!("{inside} of {cases} stops in a blend re-timed it (sooner than finishing it)");
    // The re-timing must have been exercised, not skipped.
    assert!(cases >= 100 && inside >= cases / 10, "{inside} of {cases}");
}

/// The thesis §5.2 path (thesis limits, tightness 10 mm, 1 kHz), every way
/// point pushed first: `stop()` at the ticks nearest σ = 0.1, 0.3, 0.5,
/// 0.7, 0.9 of each blend (as `scripts/stop_in_blend.py --optimum`); the
/// time from the stop's tick to rest. `None` where the stream finished
/// before.
fn section_5_2_stops(shape: Shape) -> Vec<(usize, f64, f64, f64)> {
    let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
    let pts = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    blend_stops::<2>(
        &pts,
        &PathLimits::Norm(lim),
        StreamLimits::Norm(lim),
        10.0,
        shape,
    )
}

/// `stop()` at the ticks nearest σ = 0.1, 0.3, 0.5, 0.7, 0.9 of each blend
/// of the path through `pts` (`D` axes, 1 kHz, every way point pushed
/// first); per stop its corner, σ, the time from the stop's tick to rest,
/// and the largest step of the jerk (norm) between ticks from the stop's
/// tick on.
fn blend_stops<const D: usize>(
    pts: &[f64],
    path_lim: &PathLimits,
    stream_lim: StreamLimits,
    tightness: f64,
    shape: Shape,
) -> Vec<(usize, f64, f64, f64)> {
    let dt = 1e-3;
    let opts = PathOptions {
        tightness,
        shape,
        ..Default::default()
    };
    let mut slots = vec![WaypointPlan::default(); pts.len() / D];
    let path = plan_path(pts, D, path_lim, &opts, &mut slots).unwrap();
    let mut out = Vec::new();
    for (corner, b) in path
        .pieces()
        .filter(|p| p.kind == PieceKind::Blend)
        .enumerate()
    {
        for x in [0.1, 0.3, 0.5, 0.7, 0.9] {
            let k = ((b.start + x * (b.end - b.start)) / dt).round() as u64;
            let mut s = Stream::new(
                ArrayBuffers::<D, 8>::new(),
                stream_lim,
                dt,
                shape,
                tightness,
                &pts[..D],
            )
            .unwrap();
            for w in pts[D..].chunks(D) {
                s.push(w, None, None).unwrap();
            }
            let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
            let mut t_stop = 0.0;
            for _ in 0..=k {
                t_stop = s.next(&mut p, &mut v, &mut a, &mut j).t;
            }
            s.stop().unwrap();
            let mut step = 0.0f64;
            let last = loop {
                let before = j;
                let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                let d: f64 = before.iter().zip(&j).map(|(x, y)| (x - y) * (x - y)).sum();
                step = step.max(d.sqrt());
                if sp.status == Status::Done {
                    break sp.t;
                }
            };
            out.push((
                corner + 1,
                (t_stop - b.start) / (b.end - b.start),
                last - t_stop,
                step,
            ));
        }
    }
    out
}

/// The 7-joint arm of `scripts/stop_table.py` (per-axis limits) from rest
/// through a via point to its goal, tightness 0.3 rad, as
/// `scripts/stop_in_blend.py --optimum`'s second table.
// 3.14 rad/s is the arm's joint speed limit (scripts/stop_table.py), not π.
#[allow(clippy::approx_constant)]
fn seven_joint_stops(shape: Shape) -> Vec<(usize, f64, f64, f64)> {
    let (v, a, j) = (
        [1.71, 1.71, 1.75, 2.27, 2.44, 3.14, 3.14],
        [8.0, 8.0, 8.0, 8.0, 10.0, 10.0, 10.0],
        [40.0, 40.0, 40.0, 40.0, 50.0, 50.0, 50.0],
    );
    let mut pts = vec![0.0; 7];
    pts.extend([1.5, -0.3, 0.4, -1.2, 0.6, 1.4, -0.5]);
    pts.extend([2.5, -1.5, 2.0, -1.8, 2.2, 1.9, -2.6]);
    blend_stops::<7>(
        &pts,
        &PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap()),
        StreamLimits::per_axis(&v, &a, &j).unwrap(),
        0.3,
        shape,
    )
}

/// Issue 8, design §5 "The staged stop": on the thesis §5.2 path the stops
/// inside its blends (at their jerk caps) come to rest no later than the
/// staged stop measured, per point (in ms, rounded up; the blend finished
/// first, as before the staged stop, takes 0.31–0.47 s at these points).
/// `Smooth` keeps the re-timing of its own shape (jerk-continuous): its
/// stops are those of finishing the blend, and are not checked here.
#[test]
fn section_5_2_stops_in_blends_keep_the_staged_gain() {
    for (shape, ceilings) in [
        (Shape::Sine, CEIL_SINE),
        (Shape::ConstantJerk, CEIL_CONSTANT_JERK),
    ] {
        let stops = section_5_2_stops(shape);
        for ((corner, sigma, t, _), ceil) in stops.iter().zip(ceilings) {
            eprintln!("{shape:?} corner {corner} σ {sigma:.3}: {t:.3} s");
            assert!(
                *t <= ceil * 1e-3 + 1e-9,
                "{shape:?} corner {corner} σ {sigma:.3}: {t} s to rest, ceiling {ceil} ms"
            );
        }
        assert_eq!(stops.len(), ceilings.len());
    }
}

/// Time to rest (ms) of the staged stops on the §5.2 path, as measured
/// (corners 1–3, σ ≈ 0.1, 0.3, 0.5, 0.7, 0.9 each), with the re-search
/// from a third of the way in (design §5; before it, up to 14 ms longer).
const CEIL_SINE: [f64; 15] = [
    274.0, 248.0, 255.0, 245.0, 198.0, 292.0, 251.0, 259.0, 250.0, 207.0, 272.0, 248.0, 257.0,
    245.0, 196.0,
];
const CEIL_CONSTANT_JERK: [f64; 15] = [
    276.0, 247.0, 256.0, 247.0, 198.0, 286.0, 255.0, 258.0, 250.0, 207.0, 279.0, 248.0, 257.0,
    245.0, 196.0,
];

/// Issue 8, design §5 "The staged stop", per-axis limits: on the 7-joint
/// arm's blend the stops come to rest no later than measured, per point
/// (in ms, rounded up). `Smooth` is not checked, as on the §5.2 path.
#[test]
fn seven_joint_stops_in_a_blend_keep_the_staged_gain() {
    for (shape, ceilings) in [
        (Shape::Sine, CEIL_ARM_SINE),
        (Shape::ConstantJerk, CEIL_ARM_CONSTANT_JERK),
    ] {
        let stops = seven_joint_stops(shape);
        for ((corner, sigma, t, _), ceil) in stops.iter().zip(ceilings) {
            eprintln!("{shape:?} arm corner {corner} σ {sigma:.3}: {t:.3} s");
            assert!(
                *t <= ceil * 1e-3 + 1e-9,
                "{shape:?} arm σ {sigma:.3}: {t} s to rest, ceiling {ceil} ms"
            );
        }
        assert_eq!(stops.len(), ceilings.len());
    }
}

/// Time to rest (ms) of the 7-joint arm's staged stops, as measured (σ ≈
/// 0.1, 0.3, 0.5, 0.7, 0.9 of its one blend).
const CEIL_ARM_SINE: [f64; 5] = [469.0, 408.0, 400.0, 387.0, 323.0];
const CEIL_ARM_CONSTANT_JERK: [f64; 5] = [513.0, 414.0, 399.0, 387.0, 324.0];

/// Design §5, "Stopping inside a blend", `smooth`: its re-timing is the
/// 1-D stop of its own shape checked with signs, or the staged stop of
/// constant-snap pieces ("The staged stop", `smooth`), whichever is
/// quicker. On the §5.2 path and the 7-joint blend its stops come to rest
/// no later than measured (ms, rounded up; the staged stop takes 4–123 ms
/// off 9 of the 20, at σ ≈ 0.3 and 0.5 and at σ ≈ 0.9 of corner 2, which
/// finished the blend or re-timed it on main: those ceilings fail there),
/// and the jerk stays continuous: from the stop's tick on, its step
/// between 1 ms ticks stays below a tenth of jmax (measured: 3.0–5.9 % on
/// the §5.2 path, the staged stops' 3.8–5.9 %; 6.0–8.5 % of the arm's
/// smallest joint jmax), where a step of the jerk would be of the order
/// of jmax.
#[test]
fn smooth_stops_in_blends_are_jerk_continuous_and_keep_their_gain() {
    for (stops, ceilings, lim) in [
        (section_5_2_stops(Shape::Smooth), &CEIL_SMOOTH[..], 8900.0),
        (seven_joint_stops(Shape::Smooth), &CEIL_ARM_SMOOTH[..], 40.0),
    ] {
        assert_eq!(stops.len(), ceilings.len());
        for ((corner, sigma, t, step), ceil) in stops.iter().zip(ceilings) {
            eprintln!("Smooth corner {corner} σ {sigma:.3}: {t:.3} s, jerk step {step:.1}");
            assert!(
                *t <= ceil * 1e-3 + 1e-9,
                "Smooth corner {corner} σ {sigma:.3}: {t} s to rest, ceiling {ceil} ms"
            );
            assert!(
                *step <= 0.1 * lim,
                "corner {corner} σ {sigma:.3}: jerk step {step}"
            );
        }
    }
}

/// Time to rest (ms) of the `smooth` stops on the §5.2 path (corners 1–3,
/// σ ≈ 0.1, 0.3, 0.5, 0.7, 0.9 each) and on the 7-joint blend.
const CEIL_SMOOTH: [f64; 15] = [
    462.0, 290.0, 306.0, 306.0, 241.0, 450.0, 290.0, 310.0, 312.0, 261.0, 466.0, 290.0, 307.0,
    305.0, 233.0,
];
const CEIL_ARM_SMOOTH: [f64; 5] = [649.0, 488.0, 505.0, 466.0, 385.0];
