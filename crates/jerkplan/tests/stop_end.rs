//! Issue 8: the end of a `stop()` has no jump in p, v or a. A stop's line
//! was lengthened by `STOP_LENGTH_RELATIVE` (1e-9) of the stop; where the
//! stop is planned from a non-zero acceleration the any-state segment takes
//! the quickest stop for any length within its acceptance and ends it at
//! the way point exactly, so the extra length would show as a jump at the
//! end (the take-over had one of 2e-12). Random 1/2/3-D paths, every shape,
//! all way points pushed first, stopped at random ticks, sampled at a fine
//! period (1e-4 of the ramp time amax/jmax): over every tick of the stop,
//! `Δp` and `Δv` against the corrected trapezoid rule (exact for cubics; a
//! jerk step or a quintic leaves `jmax·dt³`, `jmax·dt²` at most) and `Δa`
//! against `jmax·dt`.

mod common;
use common::{norm, Rng};
use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::{Limits, Shape};

/// The largest jump found at the end of one stop, relative to the
/// coordinates' scale (`None`: the stream was done before the stop).
fn case<const D: usize>(rng: &mut Rng, shape: Shape) -> Option<f64> {
    let scale = 0.1 * 100f64.powf(rng.uniform());
    let lim = Limits::new(scale, 5.0 * scale, 50.0 * scale).unwrap();
    let dt = 1e-4 * lim.max_acceleration() / lim.max_jerk();
    let n = 2 + (rng.uniform() * 3.0) as usize;
    let pts: Vec<f64> = (0..n * D)
        .map(|_| (6.0 * rng.uniform() - 3.0) * scale)
        .collect();
    let mut s = Stream::new(
        ArrayBuffers::<D, 8>::new(),
        StreamLimits::Norm(lim),
        dt,
        shape,
        0.2 * scale,
        &pts[..D],
    )
    .unwrap();
    for w in pts[D..].chunks(D) {
        s.push(w, None, None).unwrap();
    }
    let skip = 1 + (rng.uniform() * s.time_to_end() / dt) as u64;
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    for _ in 0..skip {
        s.next(&mut p, &mut v, &mut a, &mut j);
    }
    if s.status() == Status::Done {
        return None;
    }
    s.stop().unwrap();
    let scale_p = pts.iter().fold(scale, |m, x| m.max(x.abs()));
    let jm = lim.max_jerk();
    let mut worst = 0.0f64;
    loop {
        let (pp, pv, pa) = (p, v, a);
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        let dp: Vec<f64> = (0..D)
            .map(|k| p[k] - pp[k] - 0.5 * dt * (v[k] + pv[k]) + dt * dt / 12.0 * (a[k] - pa[k]))
            .collect();
        let dv: Vec<f64> = (0..D)
            .map(|k| v[k] - pv[k] - 0.5 * dt * (a[k] + pa[k]))
            .collect();
        let da: Vec<f64> = (0..D).map(|k| a[k] - pa[k]).collect();
        // Round-off of coordinates of size scale_p, and the rule's own error.
        let round = 64.0 * f64::EPSILON * scale_p;
        let excess = [
            (norm(&dp) - jm * dt * dt * dt - round) / scale_p,
            (norm(&dv) - jm * dt * dt - round) / scale_p,
            (norm(&da) - jm * dt * (1.0 + 1e-9) - round) / scale_p,
        ];
        worst = worst.max(excess.iter().fold(f64::MIN, |m, x| m.max(*x)));
        assert!(
            excess.iter().all(|x| *x <= 0.0),
            "{shape:?} {D}-D: jump at {} (p {:e}, v {:e}, a {:e}; bounds {:e}, {:e}, {:e})",
            sp.t,
            norm(&dp),
            norm(&dv),
            norm(&da),
            jm * dt * dt * dt,
            jm * dt * dt,
            jm * dt
        );
        if sp.status == Status::Done {
            break;
        }
    }
    Some(worst)
}

#[test]
fn stops_end_without_a_jump() {
    let mut rng = Rng(0x1234_5678_9ABC_DEF1);
    let mut cases = 0;
    for i in 0..240 {
        let shape = Shape::ALL[i % 3];
        let r = match i / 3 % 3 {
            0 => case::<1>(&mut rng, shape),
            1 => case::<2>(&mut rng, shape),
            _ => case::<3>(&mut rng, shape),
        };
        cases += usize::from(r.is_some());
    }
    assert!(cases >= 150, "only {cases} stops");
}
