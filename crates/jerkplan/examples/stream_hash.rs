//! A hash of every set-point (p, v, a, j and t, bit for bit) of 12 random
//! streams (each shape, 4 seeds, 150,000 ticks at 1 kHz, 3-D, window 16,
//! norm limits 1 / 5 / 50), with a push whenever fewer than two way points
//! are queued and at random moments besides (some refused: the window is
//! full), and the count of each push outcome. Two builds that plan the same
//! print the same line; a change meant to leave the plans alone (a speed
//! change) is checked by running this before and after it.
//!
//! ```text
//! cargo run --release -p jerkplan --example stream_hash
//! ```

use jerkplan::stream::{ArrayBuffers, Stream, StreamLimits};
use jerkplan::{Limits, Shape};
use std::collections::BTreeMap;

/// xorshift, as the stream bench's.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn main() {
    // FNV-1a over the bits of every number.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut mix = |x: f64| {
        h ^= x.to_bits();
        h = h.wrapping_mul(0x0100_0000_01b3);
    };
    let mut outcomes = BTreeMap::new();
    for (si, shape) in Shape::ALL.into_iter().enumerate() {
        for seed in 0..4u64 {
            let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
            let mut s: Stream<ArrayBuffers<3, 16>> =
                Stream::new(ArrayBuffers::new(), lim, 0.001, shape, 0.05, &[0.0; 3]).unwrap();
            let mut rng = Rng(7 + seed * 31 + si as u64 * 1000);
            let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
            for _ in 0..150_000 {
                if s.queued() < 2 || rng.next() < 0.002 {
                    let w = [rng.next(), rng.next(), rng.next()];
                    let r = s.push(&w, None, None);
                    *outcomes.entry(format!("{r:?}")).or_insert(0usize) += 1;
                }
                let sp = s.next(&mut p, &mut v, &mut a, &mut j);
                for x in p.iter().chain(&v).chain(&a).chain(&j) {
                    mix(*x);
                }
                mix(sp.t);
            }
        }
    }
    println!("hash {h:016x}");
    println!("{outcomes:?}");
}
