//! Time per `Stream::push` and per `Stream::next` (criterion mean), and the
//! worst and median single call over a long run, against 1 kHz (1 ms) and
//! 8 kHz (125 µs) budgets:
//!
//! ```text
//! cargo bench -p jerkplan --bench stream
//! ```
//!
//! The run streams random 3-D way points (window 16, sine, norm limits),
//! pushing whenever fewer than two are queued, for 600 simulated seconds at
//! 1 kHz; every call is timed with `Instant` and the distribution printed.
//! It also prints the sizes docs/benchmarks.md quotes (`stream sizes:`):
//! the stream on the caller's stack, a path's per-way-point slot, and a
//! many-axis `Motion` (held by value).

use criterion::{criterion_group, Criterion};
use jerkplan::motion::Motion;
use jerkplan::path::WaypointPlan;
use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::{Limits, Shape};
use std::hint::black_box;
use std::time::{Duration, Instant};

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

fn stream() -> Stream<ArrayBuffers<3, 16>> {
    let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    Stream::new(
        ArrayBuffers::new(),
        lim,
        0.001,
        Shape::Sine,
        0.05,
        &[0.0; 3],
    )
    .unwrap()
}

fn percentile(v: &mut [Duration], q: f64) -> Duration {
    v.sort_unstable();
    v[((v.len() - 1) as f64 * q) as usize]
}

/// Times every call of a long run; prints median, 99.9 % and worst.
fn distribution() {
    println!(
        "stream sizes: Stream<ArrayBuffers<3, 16>> {} bytes (no heap), WaypointPlan {} bytes, \
         Motion {} bytes",
        std::mem::size_of::<Stream<ArrayBuffers<3, 16>>>(),
        std::mem::size_of::<WaypointPlan>(),
        std::mem::size_of::<Motion>()
    );
    let mut s = stream();
    let mut rng = Rng(7);
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let (mut pushes, mut nexts) = (Vec::new(), Vec::with_capacity(600_000));
    for _ in 0..600_000 {
        if s.queued() < 2 {
            let w = rng.point();
            let t = Instant::now();
            let r = s.push(black_box(&w), None, None);
            pushes.push(t.elapsed());
            black_box(r).ok();
        }
        let t = Instant::now();
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        nexts.push(t.elapsed());
        black_box(sp.status == Status::Done);
    }
    for (name, v) in [("push", &mut pushes), ("next", &mut nexts)] {
        let n = v.len();
        let (med, p999, worst) = (percentile(v, 0.5), percentile(v, 0.999), percentile(v, 1.0));
        println!(
            "stream {name}: {n} calls, median {:?}, 99.9 % {:?}, worst {:?} (1 kHz budget 1 ms: {:.3} %, 8 kHz budget 125 µs: {:.3} %)",
            med,
            p999,
            worst,
            100.0 * worst.as_secs_f64() / 1e-3,
            100.0 * worst.as_secs_f64() / 125e-6
        );
    }
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("stream");
    g.bench_function("next (moving)", |b| {
        let mut s = stream();
        let mut rng = Rng(3);
        let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        b.iter(|| {
            if s.queued() < 2 {
                s.push(&rng.point(), None, None).ok();
            }
            black_box(s.next(&mut p, &mut v, &mut a, &mut j))
        })
    });
    g.bench_function("push (re-plan of a moving arm, window of 3)", |b| {
        let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        let mut rng = Rng(5);
        b.iter_batched(
            || {
                let mut s = stream();
                s.push(&rng.point(), None, None).ok();
                for _ in 0..50 {
                    s.next(&mut p, &mut v, &mut a, &mut j);
                }
                (s, rng.point())
            },
            |(mut s, w)| black_box(s.push(&w, None, None)),
            criterion::BatchSize::SmallInput,
        )
    });
    g.finish();
    distribution();
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
}
