//! Path planning time per way point for 10, 1,000 and 100,000 way points
//! (linear growth expected: bounded work per way point), and sampling time
//! per set-point (by `at` in a loop, and by the core's `Path::samples`), on
//! random 3-D paths (norm limits, sine, tightness 0.05):
//!
//! ```text
//! cargo bench -p jerkplan --bench path
//! ```

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use jerkplan::path::{plan_path, PathLimits, PathOptions, WaypointPlan};
use jerkplan::Limits;
use std::hint::black_box;

/// Deterministic random way points in the unit cube.
fn points(n: usize) -> Vec<f64> {
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    (0..3 * n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    let opts = PathOptions {
        tightness: 0.05,
        ..Default::default()
    };
    let mut g = c.benchmark_group("plan_path");
    for n in [10usize, 1_000, 100_000] {
        let pts = points(n);
        let mut slots = vec![WaypointPlan::default(); n];
        g.throughput(Throughput::Elements(n as u64));
        if n == 100_000 {
            g.sample_size(10);
        }
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                let path = plan_path(black_box(&pts), 3, &lim, &opts, &mut slots).unwrap();
                black_box(path.duration())
            })
        });
    }
    g.finish();

    let n = 1_000;
    let pts = points(n);
    let mut slots = vec![WaypointPlan::default(); n];
    let path = plan_path(&pts, 3, &lim, &opts, &mut slots).unwrap();
    let dt = 0.001;
    let count = (path.duration() / dt) as u64;
    let mut g = c.benchmark_group("path_sample");
    g.throughput(Throughput::Elements(count));
    g.bench_function("at, every 1 ms over a 1,000-way-point path", |b| {
        let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        b.iter(|| {
            for k in 0..count {
                path.at(k as f64 * dt, &mut p, &mut v, &mut a, &mut j);
            }
            black_box(p)
        })
    });
    // The core's sampler (the one sampling rule, what the bindings use).
    g.bench_function("samples(), every 1 ms over a 1,000-way-point path", |b| {
        let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        b.iter(|| {
            for s in path.samples(black_box(dt)).into_iter().flatten() {
                s.state(&mut p, &mut v, &mut a, &mut j);
            }
            black_box(p)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
