//! Instructions per `Stream::push` under callgrind in the case of the
//! stream bench's `push (re-plan of a moving arm, window of 3)`: a stream
//! from rest given one random way point, 50 ticks on, then a second one
//! pushed (the re-plan from the arm's tick state: restart point, the
//! previous way point, the new one). `JERKPLAN_ICOUNT_PUSHES` (default 500)
//! such pushes, each on a fresh stream; only the pushes are collected.
//! With `JERKPLAN_ICOUNT_RUN=distribution`, instead the stream bench's long
//! run: 600,000 ticks of one stream (window 16), a random way point pushed
//! whenever fewer than two are queued (its generator and seed), so the
//! count is the mean over that run's pushes (printed).
//!
//! ```text
//! cargo build --release -p jerkplan --example push_icount
//! valgrind --tool=callgrind --toggle-collect='push_icount::measured*' \
//!   --callgrind-out-file=/dev/null target/release/examples/push_icount 2>&1 | grep 'I   refs'
//! ```
//! (divide by the pushes; `--profile bench` and `callgrind_annotate` for
//! the profile by function).

use jerkplan::stream::{ArrayBuffers, Stream, StreamLimits};
use jerkplan::{Limits, Shape};
use std::hint::black_box;

type S = Stream<ArrayBuffers<3, 16>>;

/// The stream bench's generator (xorshift), so the pushes are its.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn point(&mut self) -> [f64; 3] {
        [self.next(), self.next(), self.next()]
    }
}

#[inline(never)]
fn measured_push(s: &mut S, w: &[f64; 3]) -> bool {
    black_box(s.push(black_box(w), None, None)).is_ok()
}

/// The stream bench's `distribution` run, pushes collected.
fn distribution() {
    let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    let mut s: S = Stream::new(
        ArrayBuffers::new(),
        lim,
        0.001,
        Shape::Sine,
        0.05,
        &[0.0; 3],
    )
    .unwrap();
    let mut rng = Rng(7);
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let (mut pushes, mut ok) = (0, 0);
    for _ in 0..600_000 {
        if s.queued() < 2 {
            let w = rng.point();
            pushes += 1;
            ok += usize::from(measured_push(&mut s, &w));
        }
        black_box(s.next(&mut p, &mut v, &mut a, &mut j));
    }
    eprintln!("measured {pushes} pushes ({ok} planned)");
}

fn main() {
    if std::env::var("JERKPLAN_ICOUNT_RUN").is_ok_and(|r| r == "distribution") {
        distribution();
        return;
    }
    let n: usize = std::env::var("JERKPLAN_ICOUNT_PUSHES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(500);
    let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    let mut rng = Rng(5);
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let mut ok = 0;
    for _ in 0..n {
        let mut s: S = Stream::new(
            ArrayBuffers::new(),
            lim,
            0.001,
            Shape::Sine,
            0.05,
            &[0.0; 3],
        )
        .unwrap();
        s.push(&rng.point(), None, None).ok();
        for _ in 0..50 {
            s.next(&mut p, &mut v, &mut a, &mut j);
        }
        let w = rng.point();
        ok += usize::from(measured_push(&mut s, &w));
    }
    eprintln!("measured {n} pushes ({ok} planned)");
}
