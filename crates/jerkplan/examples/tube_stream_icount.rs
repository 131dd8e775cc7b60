//! Instructions per `TubeStream::push` under callgrind (design §15), in
//! the case of the tube stream bench's criterion pushes: a stream from rest
//! given one random way point in [-1, 1]^d, 500 ticks on (the arm on that
//! line), then a second one pushed (the re-plan from the arm's tick state:
//! the corner at the first way point chosen among design §14's start-grid
//! candidates). `JERKPLAN_ICOUNT_PUSHES` (default 10) such pushes, each on a
//! fresh stream; only the pushes are collected. `JERKPLAN_ICOUNT_DIM` (2, 3
//! or 7; default 7) and `JERKPLAN_ICOUNT_LIMITS` (`norm`, default, or
//! `axis`) choose the case: δ = 0.05, constant-jerk, vmax 1, amax 2, jmax 10
//! on the norms or on every axis. `JERKPLAN_ICOUNT_ONLY=k` collects push
//! `k` (from 0) alone, the others run uncollected: one push's count, for
//! the worst of them.
//!
//! ```text
//! cargo build --release -p jerkplan --example tube_stream_icount
//! JERKPLAN_ICOUNT_DIM=7 JERKPLAN_ICOUNT_LIMITS=norm valgrind --tool=callgrind \
//!   --toggle-collect='tube_stream_icount::measured*' --callgrind-out-file=/dev/null \
//!   target/release/examples/tube_stream_icount 2>&1 | grep 'I   refs'
//! ```
//! (divide by the pushes).

use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::stream::tube::TubeStream;
use jerkplan::tube::TubePiece;
use jerkplan::{Limits, Shape};
use std::hint::black_box;

type S = TubeStream<[TubePiece; 6]>;

/// The bench's generator (xorshift) and seed, so the pushes are its.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

#[inline(never)]
fn measured_push(s: &mut S, w: &[f64]) -> bool {
    black_box(s.push(black_box(w))).is_ok()
}

/// The same push, not collected (`JERKPLAN_ICOUNT_ONLY`); it differs from
/// `measured_push` so that the two are not merged into one function.
#[inline(never)]
fn unmeasured_push(s: &mut S, w: &[f64]) -> bool {
    black_box(s.push(black_box(w))).is_ok() && black_box(true)
}

fn main() {
    let env = |k: &str| std::env::var(k).ok();
    let n: usize = env("JERKPLAN_ICOUNT_PUSHES")
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    let dim: usize = env("JERKPLAN_ICOUNT_DIM")
        .and_then(|s| s.parse().ok())
        .filter(|d| [2, 3, 7].contains(d))
        .unwrap_or(7);
    let norm = env("JERKPLAN_ICOUNT_LIMITS").is_none_or(|l| l != "axis");
    let only: Option<usize> = env("JERKPLAN_ICOUNT_ONLY").and_then(|s| s.parse().ok());
    let (v, a, j) = ([1.0; 7], [2.0; 7], [10.0; 7]);
    let lim = if norm {
        PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap())
    } else {
        PathLimits::PerAxis(AxisLimits::new(&v[..dim], &a[..dim], &j[..dim]).unwrap())
    };
    let mut rng = Rng(5);
    let (mut p, mut vv, mut aa, mut jj) = ([0.0; 7], [0.0; 7], [0.0; 7], [0.0; 7]);
    let (mut ok, mut blended) = (0, 0);
    for i in 0..n {
        let mut s: S = TubeStream::new(
            [TubePiece::default(); 6],
            &lim,
            0.001,
            Shape::ConstantJerk,
            0.05,
            &[0.0; 7][..dim],
        )
        .unwrap();
        let w: Vec<f64> = (0..dim).map(|_| rng.next()).collect();
        s.push(&w).ok();
        for _ in 0..500 {
            s.next(
                &mut p[..dim],
                &mut vv[..dim],
                &mut aa[..dim],
                &mut jj[..dim],
            );
        }
        let w: Vec<f64> = (0..dim).map(|_| rng.next()).collect();
        let push = if only.is_none_or(|k| k == i) {
            measured_push
        } else {
            unmeasured_push
        };
        ok += usize::from(push(&mut s, &w));
        blended += usize::from(s.pieces().nth(1).is_some_and(|c| c.reach() > 0.0));
    }
    eprintln!(
        "measured {n} pushes, {dim}-D, {} limits ({ok} planned, {blended} passing moving)",
        if norm { "norm" } else { "per-axis" }
    );
}
