//! Instructions per `TubeStream::push` on a dense run under callgrind
//! (design §15, dense runs): the 513-point circle of radius 1 of
//! `tests/dense.rs` (δ = 1e-3, vmax 1, amax 2, jmax 10 on the norm,
//! constant-jerk), every way point pushed before the first set-point into
//! storage for all of them, so that each push re-plans the full window of
//! `TUBE_STREAM_DENSE_WINDOW` spans once the run is that long. Only the
//! pushes `JERKPLAN_ICOUNT_FROM` (default 200) to `JERKPLAN_ICOUNT_TO`
//! (default 400, excluded) are collected; the others run uncollected.
//!
//! ```text
//! cargo build --release -p jerkplan --example tube_stream_dense_icount
//! valgrind --tool=callgrind --toggle-collect='tube_stream_dense_icount::measured*' \
//!   --callgrind-out-file=/dev/null \
//!   target/release/examples/tube_stream_dense_icount 2>&1 | grep 'I   refs'
//! ```
//! (divide by the pushes collected, `TO − FROM`).

use jerkplan::path::PathLimits;
use jerkplan::stream::tube::TubeStream;
use jerkplan::tube::TubePiece;
use jerkplan::{Limits, Shape};
use std::hint::black_box;

type S = TubeStream<Vec<TubePiece>>;

#[inline(never)]
fn measured_push(s: &mut S, w: &[f64]) -> bool {
    black_box(s.push(black_box(w))).is_ok()
}

/// The same push, not collected; it differs from `measured_push` so that
/// the two are not merged into one function.
#[inline(never)]
fn unmeasured_push(s: &mut S, w: &[f64]) -> bool {
    black_box(s.push(black_box(w))).is_ok() && black_box(true)
}

fn main() {
    let env = |k: &str, d: usize| {
        std::env::var(k)
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(d)
    };
    let (from, to) = (
        env("JERKPLAN_ICOUNT_FROM", 200),
        env("JERKPLAN_ICOUNT_TO", 400),
    );
    let n = 513;
    let m = (n - 1) as f64;
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let th = 2.0 * std::f64::consts::PI * k as f64 / m;
            if k == n - 1 {
                [1.0, 0.0]
            } else {
                [th.cos(), th.sin()]
            }
        })
        .collect();
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let storage = vec![TubePiece::default(); 2 * n];
    let mut s = S::new(storage, &lim, 0.001, Shape::ConstantJerk, 1e-3, &pts[0]).unwrap();
    let mut ok = 0;
    for (i, w) in pts.iter().enumerate().skip(1) {
        let pushed = if (from..to).contains(&i) {
            measured_push(&mut s, w)
        } else {
            unmeasured_push(&mut s, w)
        };
        ok += usize::from(pushed);
    }
    println!(
        "{ok} pushes, pushes {from}..{to} collected; plan ends at {:.4} s",
        s.time_to_end()
    );
}
