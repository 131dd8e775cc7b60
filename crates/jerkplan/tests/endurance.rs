//! Endurance: a simulated day at 1 kHz (86.4 million set-points) with way
//! points pushed at random moments and random stops. Every set-point is
//! checked against the limits and for continuity (trapezoid consistency of
//! p, v, a over each tick); whenever the arm comes to rest it is exactly at
//! the last way point pushed (or where a stop put it); and the loop
//! allocates nothing (a counting global allocator).
//!
//! Hours from `JERKPLAN_ENDURANCE_HOURS` (default 24; run in release:
//! `cargo test --release --test endurance -- --nocapture`).

use jerkplan::stream::{OrientedArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::{ALLOCATIONS, COUNTED};
use std::sync::atomic::Ordering;

/// xorshift64*: deterministic, allocation-free.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn norm3(x: &[f64; 3]) -> f64 {
    (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
}

#[test]
fn a_day_at_one_kilohertz() {
    let hours: f64 = std::env::var("JERKPLAN_ENDURANCE_HOURS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(24.0);
    // The day is shared by the three shapes, a third each; half of each
    // third streams orientations too.
    for (i, shape) in Shape::ALL.into_iter().enumerate() {
        for oriented in [false, true] {
            let seed = 0x9E37_79B9_7F4A_7C15 ^ (2 * i + usize::from(oriented)) as u64;
            run(hours / 6.0, shape, oriented, seed);
        }
    }
}

fn run(hours: f64, shape: Shape, oriented: bool, seed: u64) {
    let dt = 0.001;
    let ticks = (hours * 3600.0 / dt) as u64;
    let lim = Limits::new(0.5, 2.0, 20.0).unwrap();
    let alim = Limits::new(1.0, 4.0, 40.0).unwrap();
    let buffers = OrientedArrayBuffers::<3, 16>::new();
    let limits = StreamLimits::Norm(lim);
    let mut s = if oriented {
        Stream::new_oriented(
            buffers,
            limits,
            alim,
            dt,
            shape,
            0.02,
            &[0.0; 3],
            &[1.0, 0.0, 0.0, 0.0],
        )
    } else {
        Stream::new(buffers, limits, dt, shape, 0.02, &[0.0; 3])
    }
    .unwrap();
    let mut rng = Rng(seed);
    let mut target_q = [1.0, 0.0, 0.0, 0.0];
    let mut prev_q: Option<[f64; 4]> = None;
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let (mut pp, mut pv, mut pa) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let tol = 1.0 + LIMIT_RELATIVE;
    let (vm, am, jm) = (lim.max_velocity(), lim.max_acceleration(), lim.max_jerk());
    let mut target = [0.0; 3];
    let mut stopped_somewhere = false;
    let (mut pushes, mut refused, mut stops, mut rests, mut late) = (0u64, 0u64, 0u64, 0u64, 0u64);
    let (mut blended, mut planned_stops) = (0u64, 0u64);
    let mut worst = [0.0f64; 3];
    COUNTED.with(|c| c.set(true));
    let allocations_before = ALLOCATIONS.load(Ordering::Relaxed);
    let mut was_done = true;
    for k in 0..ticks {
        // Random ticks (issue 8: push and stop act from the next tick, not
        // at the next control point): on average a push attempt every
        // 0.4 s, a stop every minute.
        if rng.next() < dt / 0.4 && s.queued() < 1 + (rng.next() * 3.0) as usize {
            let w = [
                rng.next() * 2.0 - 1.0,
                rng.next() * 2.0 - 1.0,
                rng.next() * 0.5,
            ];
            let q = [
                rng.next() - 0.5,
                rng.next() - 0.5,
                rng.next() - 0.5,
                rng.next() - 0.5,
            ];
            let tight = Some(rng.next() * 0.05);
            let pushed = if oriented {
                s.push_oriented(&w, &q, None, tight)
            } else {
                s.push(&w, None, tight)
            };
            match pushed {
                Ok(o) => {
                    pushes += 1;
                    late += u64::from(matches!(
                        o,
                        jerkplan::stream::PushOutcome::StopsAtPrevious(_)
                    ));
                    blended += u64::from(o == jerkplan::stream::PushOutcome::Blended);
                    planned_stops += u64::from(o == jerkplan::stream::PushOutcome::Stops);
                    target = w;
                    let n = (q.iter().map(|x| x * x).sum::<f64>()).sqrt();
                    target_q = q.map(|x| x / n);
                    stopped_somewhere = false;
                }
                Err(_) => refused += 1,
            }
        }
        if rng.next() < dt / 60.0 && s.status() == Status::Moving {
            s.stop().unwrap();
            stops += 1;
            stopped_somewhere = true;
        }
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        assert_eq!(sp.t, k as f64 * dt);
        let (nv, na, nj) = (norm3(&v), norm3(&a), norm3(&j));
        worst = [
            worst[0].max(nv / vm),
            worst[1].max(na / am),
            worst[2].max(nj / jm),
        ];
        assert!(
            nv <= vm * tol && na <= am * tol && nj <= jm * tol,
            "limits at t = {}: {nv} {na} {nj}",
            sp.t
        );
        if k > 0 {
            for d in 0..3 {
                let rp = p[d] - pp[d] - 0.5 * dt * (v[d] + pv[d]);
                let rv = v[d] - pv[d] - 0.5 * dt * (a[d] + pa[d]);
                assert!(
                    rp.abs() <= jm * dt * dt * dt / 12.0 * tol + 1e-13,
                    "p jumps by {rp} at t = {}",
                    sp.t
                );
                assert!(
                    rv.abs() <= jm * dt * dt / 4.0 * tol + 1e-12,
                    "v jumps by {rv} at t = {}",
                    sp.t
                );
                assert!(
                    (a[d] - pa[d]).abs() <= jm * dt * tol + 1e-12,
                    "a jumps at t = {}",
                    sp.t
                );
            }
        }
        if let Some(o) = s.orientation() {
            let tol = 1.0 + LIMIT_RELATIVE;
            let (w, dw, ddw) = (norm3(&o.w), norm3(&o.dw), norm3(&o.ddw));
            assert!(
                w <= alim.max_velocity() * tol
                    && dw <= alim.max_acceleration() * tol
                    && ddw <= alim.max_jerk() * tol,
                "angular limits at t = {}",
                sp.t
            );
            let nq = (o.q.iter().map(|x| x * x).sum::<f64>()).sqrt();
            assert!((nq - 1.0).abs() < 1e-12, "|q| at t = {}", sp.t);
            if let Some(pq) = prev_q {
                let dq = (0..4).map(|d| (o.q[d] - pq[d]).powi(2)).sum::<f64>().sqrt();
                assert!(
                    dq <= 0.5 * alim.max_velocity() * dt * tol + 1e-12,
                    "q jumps by {dq} at t = {}",
                    sp.t
                );
            }
            prev_q = Some(o.q);
        }
        let done = sp.status == Status::Done;
        if done && !was_done {
            rests += 1;
            assert_eq!((v, a), ([0.0; 3], [0.0; 3]));
            if !stopped_somewhere {
                // No drift: exactly the last way point pushed.
                assert_eq!(p, target, "at rest at t = {}", sp.t);
                if let Some(o) = s.orientation() {
                    let d: f64 = o.q.iter().zip(&target_q).map(|(a, b)| a * b).sum();
                    assert!(
                        (d.abs() - 1.0).abs() < 1e-9 && norm3(&o.w) == 0.0,
                        "orientation at rest at t = {}",
                        sp.t
                    );
                }
            }
        }
        was_done = done;
        (pp, pv, pa) = (p, v, a);
    }
    let allocations = ALLOCATIONS.load(Ordering::Relaxed) - allocations_before;
    COUNTED.with(|c| c.set(false));
    println!(
        "{shape:?}{}, {hours} h at 1 kHz: {ticks} set-points, {pushes} pushes ({refused} refused: window full or stopping, {blended} blended, {late} too late to blend, {planned_stops} stops as planned), \
         {stops} stops, {rests} rests; worst |v|/vmax {:.12}, |a|/amax {:.12}, |j|/jmax {:.12}; {allocations} allocations",
        if oriented { " with orientations" } else { "" },
        worst[0], worst[1], worst[2]
    );
    assert_eq!(allocations, 0, "the streaming loop must not allocate");
    assert!(
        pushes > 1000 && stops > 0 && rests > 10 && late > 0,
        "the run must exercise every case"
    );
}
