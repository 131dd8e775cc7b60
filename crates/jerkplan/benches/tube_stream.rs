//! Time per `TubeStream::push` and `TubeStream::next` (design §15):
//! criterion's mean for a push re-planning a moving arm, and the mean,
//! median, 99.9 % and worst single call over long runs, against 1 kHz
//! (1 ms) and 8 kHz (125 µs) budgets:
//!
//! ```text
//! cargo bench -p jerkplan --bench tube_stream
//! ```
//!
//! Each run streams seeded random way points in [-1, 1]^d (d = 2, 3, 7;
//! norm limits vmax 1, amax 2, jmax 10, or the same per axis;
//! constant-jerk; tolerance 0.05), pushing whenever fewer than two way
//! points are ahead (so most pushes re-plan the line the arm is on, from
//! the next tick's state), for 300 simulated seconds at 1 kHz; every call
//! is timed with `Instant`.

use criterion::{criterion_group, Criterion};
use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::stream::tube::TubeStream;
use jerkplan::stream::{PushOutcome, Status};
use jerkplan::tube::TubePiece;
use jerkplan::{Limits, Shape};
use std::hint::black_box;
use std::time::{Duration, Instant};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn point<const D: usize>(&mut self) -> [f64; D] {
        core::array::from_fn(|_| self.next())
    }
}

const V: [f64; 7] = [1.0; 7];
const A: [f64; 7] = [2.0; 7];
const J: [f64; 7] = [10.0; 7];
const TOLERANCE: f64 = 0.05;

fn stream<const D: usize>(norm: bool) -> TubeStream<[TubePiece; 6]> {
    let lim = if norm {
        PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap())
    } else {
        PathLimits::PerAxis(AxisLimits::new(&V[..D], &A[..D], &J[..D]).unwrap())
    };
    let pieces = [TubePiece::default(); 6];
    TubeStream::new(
        pieces,
        &lim,
        0.001,
        Shape::ConstantJerk,
        TOLERANCE,
        &[0.0; D],
    )
    .unwrap()
}

fn percentile(v: &mut [Duration], q: f64) -> Duration {
    v.sort_unstable();
    v[((v.len() - 1) as f64 * q) as usize]
}

/// Times every call of a long run; prints mean, median, 99.9 % and worst.
fn distribution<const D: usize>(norm: bool) {
    let mut s = stream::<D>(norm);
    let mut rng = Rng(7);
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    let (mut pushes, mut nexts) = (Vec::new(), Vec::with_capacity(300_000));
    let mut passing = 0;
    for _ in 0..300_000 {
        if s.queued() < 2 {
            let w = rng.point::<D>();
            let t = Instant::now();
            let r = s.push(black_box(&w));
            pushes.push(t.elapsed());
            passing += usize::from(r == Ok(PushOutcome::Blended));
        }
        let t = Instant::now();
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        nexts.push(t.elapsed());
        black_box(sp.status == Status::Done);
    }
    println!(
        "tube stream {D}-D {} limits: {passing} of {} pushes pass the previous way point moving",
        if norm { "norm" } else { "per-axis" },
        pushes.len()
    );
    for (name, v) in [("push", &mut pushes), ("next", &mut nexts)] {
        let n = v.len();
        let mean = v.iter().sum::<Duration>() / n as u32;
        let (med, p999, worst) = (percentile(v, 0.5), percentile(v, 0.999), percentile(v, 1.0));
        println!(
            "  {name}: {n} calls, mean {mean:?}, median {med:?}, 99.9 % {p999:?}, worst {worst:?} \
             (1 kHz budget 1 ms: {:.1} %, 8 kHz budget 125 µs: {:.1} %)",
            100.0 * worst.as_secs_f64() / 1e-3,
            100.0 * worst.as_secs_f64() / 125e-6
        );
    }
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("tube_stream");
    g.sample_size(20);
    for norm in [true, false] {
        let name = if norm { "norm" } else { "per-axis" };
        g.bench_function(
            format!("push (re-plan of a moving arm, 7-D, {name})"),
            |b| {
                let (mut p, mut v, mut a, mut j) = ([0.0; 7], [0.0; 7], [0.0; 7], [0.0; 7]);
                let mut rng = Rng(5);
                b.iter_batched(
                    || {
                        let mut s = stream::<7>(norm);
                        s.push(&rng.point::<7>()).ok();
                        for _ in 0..500 {
                            s.next(&mut p, &mut v, &mut a, &mut j);
                        }
                        (s, rng.point::<7>())
                    },
                    |(mut s, w)| black_box(s.push(&w)),
                    criterion::BatchSize::SmallInput,
                )
            },
        );
    }
    g.finish();
    for norm in [true, false] {
        distribution::<2>(norm);
        distribution::<3>(norm);
        distribution::<7>(norm);
    }
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
}
