//! Instruction count of single stream calls under callgrind: the worst-case
//! designs of each call, measured one call at a time.
//!
//! - `push`: a moving arm with a full window (15 way points queued in a
//!   window of 16): the push re-plans all of them.
//! - `next`: one set-point, inside a blend (the costlier evaluation) and on
//!   a line, of the same stream.
//!
//! ```text
//! cargo build --release -p jerkplan --example stream_icount
//! for c in push next-line next-blend; do
//!   JERKPLAN_ICOUNT_CALL=$c valgrind --tool=callgrind --toggle-collect='stream_icount::measured*' \
//!     --callgrind-out-file=/dev/null target/release/examples/stream_icount 2>&1 | grep 'I   refs'
//! done
//! ```

use jerkplan::path::PieceKind;
use jerkplan::stream::{ArrayBuffers, Stream, StreamLimits};
use jerkplan::{Limits, Shape};
use std::hint::black_box;

type S = Stream<ArrayBuffers<3, 16>>;

#[inline(never)]
fn measured_push(s: &mut S, w: &[f64; 3]) {
    black_box(s.push(black_box(w), None, None)).ok();
}

#[inline(never)]
fn measured_next(s: &mut S, out: &mut [[f64; 3]; 4]) {
    let [p, v, a, j] = out;
    black_box(s.next(p, v, a, j));
}

fn main() {
    let call = std::env::var("JERKPLAN_ICOUNT_CALL").unwrap_or_else(|_| "push".into());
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
    let mut out = [[0.0; 3]; 4];
    // A zig-zag, so every corner blends.
    let w = |i: usize| [0.3 * i as f64, if i % 2 == 0 { 0.0 } else { 0.3 }, 0.0];
    s.push(&w(1), None, None).unwrap();
    for _ in 0..20 {
        let [p, v, a, j] = &mut out;
        s.next(p, v, a, j);
    }
    for i in 2..=14 {
        s.push(&w(i), None, None).unwrap();
    }
    match call.as_str() {
        "push" => {
            // Moving, 14 queued: this push re-plans 15 way points plus the
            // restart point, the window's capacity.
            assert_eq!(s.queued(), 14);
            measured_push(&mut s, &w(15));
            assert_eq!(s.queued(), 15);
        }
        kind => {
            let want = if kind == "next-blend" {
                PieceKind::Blend
            } else {
                PieceKind::Line
            };
            // Advance to the requested piece kind, then measure one call.
            for _ in 0..100_000 {
                let [p, v, a, j] = &mut out;
                if s.next(p, v, a, j).piece.is_some_and(|x| x.kind == want) {
                    break;
                }
            }
            measured_next(&mut s, &mut out);
        }
    }
    eprintln!("measured one {call}");
}
