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

#[path = "../../jerkplan/tests/common/requests.rs"]
mod requests;

use criterion::{criterion_group, Criterion, Throughput};
use jerkplan::{plan_segment, Shape};
use requests::{hardest, plan, random_feasible, Request, SplitMix};
use ruckig::{InputParameter, Ruckig, Trajectory};
use std::hint::black_box;
use std::time::Instant;

const SEED: u64 = 1;
const REPEAT: u32 = 2_000;

struct Inputs {
    shape: Shape,
    random: Vec<Request>,
    hard: Vec<Request>,
}

fn inputs() -> Vec<Inputs> {
    Shape::ALL
        .iter()
        .map(|&shape| Inputs {
            shape,
            random: random_feasible(shape, 256, SEED),
            hard: hardest(shape, 16, 20_000, SEED),
        })
        .collect()
}

struct RuckigRef {
    ruckig: Ruckig,
    input: InputParameter,
    trajectory: Trajectory,
}

impl RuckigRef {
    fn new() -> Self {
        RuckigRef {
            ruckig: Ruckig::new_direct_and_offline(1),
            input: InputParameter::new(1),
            trajectory: Trajectory::new_direct(1),
        }
    }

    /// Sets up the input (the wrapper copies it into C++ on every call) and
    /// calculates: this is what one Ruckig plan costs through the crate.
    fn calculate(&mut self, r: &Request) -> f64 {
        let i = &mut self.input;
        i.current_position[0] = r.p1;
        i.current_velocity[0] = r.v1;
        i.target_position[0] = r.p2;
        i.target_velocity[0] = r.v2;
        i.max_velocity[0] = r.limits.max_velocity();
        i.max_acceleration[0] = r.limits.max_acceleration();
        i.max_jerk[0] = r.limits.max_jerk();
        let _ = self.ruckig.calculate(&mut self.input, &mut self.trajectory);
        self.trajectory.get_duration()
    }
}

fn plan_one(shape: Shape, r: &Request) -> f64 {
    plan_segment(
        black_box(r.p1),
        black_box(r.p2),
        black_box(r.v1),
        black_box(r.v2),
        black_box(r.a1),
        black_box(&r.limits),
        shape,
    )
    .map_or(0.0, |s| s.duration())
}

fn bench_plans(c: &mut Criterion) {
    let sets = inputs();
    let mut g = c.benchmark_group("plan");
    for set in &sets {
        for (name, reqs) in [("random", &set.random), ("hardest", &set.hard)] {
            let mut i = 0;
            g.bench_function(format!("{}/{name}", set.shape.name()), |b| {
                b.iter(|| {
                    i = (i + 1) % reqs.len();
                    plan_one(set.shape, &reqs[i])
                })
            });
        }
    }
    // Ruckig on the ConstantJerk inputs (the same problem, time-optimal).
    let cj = &sets[2];
    let mut rk = RuckigRef::new();
    for (name, reqs) in [("random", &cj.random), ("hardest", &cj.hard)] {
        let mut i = 0;
        g.bench_function(format!("ruckig/{name}"), |b| {
            b.iter(|| {
                i = (i + 1) % reqs.len();
                rk.calculate(black_box(&reqs[i]))
            })
        });
    }
    g.finish();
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

/// Mean ns per call of `f` on one input, `REPEAT` calls in a row.
fn ns_per_call(mut f: impl FnMut() -> f64) -> f64 {
    let mut sink = 0.0;
    for _ in 0..REPEAT / 10 {
        sink += f();
    }
    let t0 = Instant::now();
    for _ in 0..REPEAT {
        sink += f();
    }
    let ns = t0.elapsed().as_nanos() as f64 / REPEAT as f64;
    black_box(sink);
    ns
}

/// The slowest input (mean of its repeated plans) and the mean over inputs.
fn worst_case_report() {
    let sets = inputs();
    println!("worst-case over inputs ({REPEAT} repeats each, ns per call):");
    let mut rk = RuckigRef::new();
    for set in &sets {
        let all: Vec<&Request> = set.random.iter().chain(&set.hard).collect();
        let ours: Vec<f64> = all
            .iter()
            .map(|r| ns_per_call(|| plan_one(set.shape, r)))
            .collect();
        let max = ours.iter().cloned().fold(0.0, f64::max);
        let mean = ours.iter().sum::<f64>() / ours.len() as f64;
        let iters = all
            .iter()
            .filter_map(|r| plan(set.shape, r).ok())
            .map(|s| s.solver_iterations())
            .max()
            .unwrap_or(0);
        println!(
            "  {:>13}: mean {mean:7.1}  max {max:7.1}  ({} inputs, max solver iterations {iters})",
            set.shape.name(),
            all.len()
        );
        if set.shape == Shape::ConstantJerk {
            let theirs: Vec<f64> = all
                .iter()
                .map(|r| ns_per_call(|| rk.calculate(r)))
                .collect();
            let max = theirs.iter().cloned().fold(0.0, f64::max);
            let mean = theirs.iter().sum::<f64>() / theirs.len() as f64;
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
