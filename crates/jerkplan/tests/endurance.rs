//! Endurance: a simulated day at 1 kHz (86.4 million set-points) with way
//! points pushed at random moments and random stops. Every set-point is
//! checked against the limits and for continuity (trapezoid consistency of
//! p, v, a over each tick); whenever the arm comes to rest it is exactly at
//! the last way point pushed (or where a stop put it); and the loop
//! allocates nothing (a counting global allocator).
//!
//! Hours from `JERKPLAN_ENDURANCE_HOURS` (default 24; run in release:
//! `cargo test --release --test endurance -- --nocapture`).

use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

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
    // The day is shared by the three shapes, a third each.
    for (i, shape) in Shape::ALL.into_iter().enumerate() {
        run(hours / 3.0, shape, 0x9E37_79B9_7F4A_7C15 ^ i as u64);
    }
}

fn run(hours: f64, shape: Shape, seed: u64) {
    let dt = 0.001;
    let ticks = (hours * 3600.0 / dt) as u64;
    let lim = Limits::new(0.5, 2.0, 20.0).unwrap();
    let mut s = Stream::new(
        ArrayBuffers::<3, 16>::new(),
        StreamLimits::Norm(lim),
        dt,
        shape,
        0.02,
        &[0.0; 3],
    )
    .unwrap();
    let mut rng = Rng(seed);
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let (mut pp, mut pv, mut pa) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let tol = 1.0 + LIMIT_RELATIVE;
    let (vm, am, jm) = (lim.max_velocity(), lim.max_acceleration(), lim.max_jerk());
    let mut target = [0.0; 3];
    let mut stopped_somewhere = false;
    let (mut pushes, mut refused, mut stops, mut rests, mut late) = (0u64, 0u64, 0u64, 0u64, 0u64);
    let mut worst = [0.0f64; 3];
    let allocations_before = ALLOCATIONS.load(Ordering::Relaxed);
    let mut was_done = true;
    for k in 0..ticks {
        // Random moments: on average a push attempt every 0.4 s, a stop
        // every 15 minutes.
        if rng.next() < dt / 0.4 && s.queued() < 1 + (rng.next() * 3.0) as usize {
            let w = [
                rng.next() * 2.0 - 1.0,
                rng.next() * 2.0 - 1.0,
                rng.next() * 0.5,
            ];
            match s.push(&w, None, Some(rng.next() * 0.05)) {
                Ok(o) => {
                    pushes += 1;
                    late += u64::from(matches!(
                        o,
                        jerkplan::stream::PushOutcome::StopsAtPrevious(_)
                    ));
                    target = w;
                    stopped_somewhere = false;
                }
                Err(_) => refused += 1,
            }
        }
        if rng.next() < dt / 900.0 && s.status() == Status::Moving {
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
        let done = sp.status == Status::Done;
        if done && !was_done {
            rests += 1;
            assert_eq!((v, a), ([0.0; 3], [0.0; 3]));
            if !stopped_somewhere {
                // No drift: exactly the last way point pushed.
                assert_eq!(p, target, "at rest at t = {}", sp.t);
            }
        }
        was_done = done;
        (pp, pv, pa) = (p, v, a);
    }
    let allocations = ALLOCATIONS.load(Ordering::Relaxed) - allocations_before;
    println!(
        "{shape:?}, {hours} h at 1 kHz: {ticks} set-points, {pushes} pushes ({refused} refused: window full or stopping, {late} too late to blend), \
         {stops} stops, {rests} rests; worst |v|/vmax {:.12}, |a|/amax {:.12}, |j|/jmax {:.12}; {allocations} allocations",
        worst[0], worst[1], worst[2]
    );
    assert_eq!(allocations, 0, "the streaming loop must not allocate");
    assert!(
        pushes > 1000 && stops > 0 && rests > 10 && late > 0,
        "the run must exercise every case"
    );
}
