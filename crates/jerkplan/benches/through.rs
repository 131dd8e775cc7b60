//! Planning a through path (design §12): the thesis §5.2 path (2-D, 5 way
//! points) under per-axis limits and under norm limits (`plan_through_norm`),
//! and a seeded random 7-D path of 5 way points (vmax 1, amax 2, jmax 10 per
//! axis), every shape:
//!
//! ```text
//! cargo bench -p jerkplan --bench through
//! ```

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use jerkplan::motion::MotionLimits;
use jerkplan::path::AxisLimits;
use jerkplan::through::{plan_through, plan_through_norm, ThroughPiece};
use jerkplan::{Limits, Shape};
use std::hint::black_box;

/// Deterministic random way points in [-1, 1]^7.
fn points(n: usize) -> Vec<f64> {
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    (0..7 * n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let thesis = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let (v2, a2, j2) = ([259.0; 2], [890.0; 2], [8900.0; 2]);
    let (v7, a7, j7) = ([1.0; 7], [2.0; 7], [10.0; 7]);
    let random = points(5);
    let cases: [(&str, &[f64], usize, MotionLimits<'_>); 2] = [
        (
            "thesis-5.2",
            &thesis,
            2,
            MotionLimits::PerAxis(AxisLimits::new(&v2, &a2, &j2).unwrap()),
        ),
        (
            "random-7d",
            &random,
            7,
            MotionLimits::PerAxis(AxisLimits::new(&v7, &a7, &j7).unwrap()),
        ),
    ];
    let mut g = c.benchmark_group("plan_through");
    g.sample_size(10);
    for (name, pts, d, lim) in &cases {
        for shape in Shape::ALL {
            let mut storage = vec![ThroughPiece::default(); pts.len() / d - 1];
            g.bench_function(BenchmarkId::new(*name, shape.name()), |b| {
                b.iter(|| {
                    let p = plan_through(black_box(pts), *d, lim, shape, &mut storage).unwrap();
                    black_box(p.duration())
                })
            });
        }
    }
    let norm = Limits::new(259.0, 890.0, 8900.0).unwrap();
    for shape in Shape::ALL {
        let mut storage = [ThroughPiece::default(); 4];
        g.bench_function(BenchmarkId::new("thesis-5.2-norm", shape.name()), |b| {
            b.iter(|| {
                let p =
                    plan_through_norm(black_box(&thesis), 2, &norm, shape, &mut storage).unwrap();
                black_box(p.duration())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
