//! Time per plan (each shape, random and hardest inputs), per evaluated
//! sample (`Segment::at` and the fixed-period sampler), and Ruckig's 1-DoF
//! `calculate` on the same inputs, in one run:
//!
//! ```text
//! cargo bench -p jerkplan-reference --bench segment
//! ```
//!
//! Criterion reports the mean over its samples; the worst case over the
//! inputs is measured separately below (each input planned `REPEAT` times in
//! a row, the slowest input's mean reported) and printed as `worst-case`.
//! Inputs: 256 random feasible requests per shape
//! (crates/jerkplan/tests/common/requests.rs, seed 1) and the 16 of 20,000
//! needing the most peak-solver iterations.

use criterion::{criterion_group, Criterion, Throughput};
use jerkplan::Shape;
use jerkplan_reference::requests::{hardest, plan, random_feasible, SplitMix};
use jerkplan_reference::ruckig::Reference;
use jerkplan_reference::timing::{bench_plan_sets, worst_case, PlanInputs};
use std::hint::black_box;

const SEED: u64 = 1;
const REPEAT: u32 = 2_000;

fn inputs() -> Vec<PlanInputs> {
    Shape::ALL
        .iter()
        .map(|&shape| PlanInputs {
            shape,
            random: random_feasible(shape, 256, SEED),
            hard: hardest(shape, 16, 20_000, SEED),
        })
        .collect()
}

fn bench_plans(c: &mut Criterion) {
    bench_plan_sets(c, "plan", &inputs());
}

fn bench_samples(c: &mut Criterion) {
    let mut g = c.benchmark_group("sample");
    let shape = Shape::Sine;
    let segs: Vec<_> = random_feasible(shape, 64, SEED)
        .iter()
        .filter_map(|r| plan(shape, r).ok())
        .filter(|s| s.duration() > 0.0)
        .collect();
    let mut rng = SplitMix(7);
    let times: Vec<(usize, f64)> = (0..4096)
        .map(|_| {
            let k = (rng.next_u64() % segs.len() as u64) as usize;
            (k, rng.unit() * segs[k].duration())
        })
        .collect();
    let mut i = 0;
    g.bench_function("at", |b| {
        b.iter(|| {
            i = (i + 1) % times.len();
            let (k, t) = times[i];
            segs[k].at(black_box(t))
        })
    });
    // The sampler: 1,000 set-points per segment, time per set-point.
    const N: u64 = 1_000;
    g.throughput(Throughput::Elements(N));
    let mut k = 0;
    g.bench_function("sampler_1000", |b| {
        b.iter(|| {
            k = (k + 1) % segs.len();
            let seg = &segs[k];
            let dt = seg.duration() / (N - 1) as f64;
            let mut acc = 0.0;
            for s in seg.samples(black_box(dt)).into_iter().flatten() {
                acc += s.state.p;
            }
            acc
        })
    });
    g.finish();
}

/// The slowest input (mean of its repeated plans) and the mean over inputs.
fn worst_case_report() {
    let sets = inputs();
    println!("worst-case over inputs ({REPEAT} repeats each, ns per call):");
    let mut rk = Reference::new(1);
    for set in &sets {
        let w = worst_case(set, REPEAT, &mut rk);
        let (mean, max) = w.ours;
        println!(
            "  {:>13}: mean {mean:7.1}  max {max:7.1}  ({} inputs, max solver iterations {})",
            set.shape.name(),
            w.inputs,
            w.iterations
        );
        if let Some((mean, max)) = w.ruckig {
            println!(
                "  {:>13}: mean {mean:7.1}  max {max:7.1}  (same inputs as constant-jerk)",
                "ruckig"
            );
        }
    }
}

criterion_group!(benches, bench_plans, bench_samples);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    worst_case_report();
}
