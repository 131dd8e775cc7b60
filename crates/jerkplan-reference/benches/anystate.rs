//! Any-state plans (design §8) against Ruckig's 1-DoF `calculate` from the
//! same start states `(p1, v1, a1)` to the same targets `(p2, v2, 0)`, in
//! one run:
//!
//! ```text
//! cargo bench -p jerkplan-reference --bench anystate
//! ```
//!
//! Inputs (tests/common/requests.rs `make_anystate_request`, seed 1): 256
//! random in-limit requests (reversals, overshoots, `a1 ≠ 0` included) and
//! the 16 of 20,000 needing the most root-finder iterations, per shape.
//! Criterion reports means; `worst-case` lines report the slowest input
//! (each planned `REPEAT` times in a row) for us and for Ruckig.

#[path = "../../jerkplan/tests/common/requests.rs"]
mod requests;

use criterion::{criterion_group, Criterion};
use jerkplan::{plan_segment, Shape};
use requests::{make_anystate_request, Request, SplitMix};
use ruckig::{InputParameter, Ruckig, Trajectory};
use std::hint::black_box;
use std::time::Instant;

const SEED: u64 = 1;
const REPEAT: u32 = 2_000;

/// Inside the limits as Ruckig's brake sees them (no brake pre-trajectory),
/// so both plan the same problem.
fn inside(r: &Request) -> bool {
    let (vm, am, jm) = (
        r.limits.max_velocity(),
        r.limits.max_acceleration(),
        r.limits.max_jerk(),
    );
    r.v1.abs() <= vm && r.a1.abs() <= am && (r.v1 + r.a1 * r.a1.abs() / (2.0 * jm)).abs() <= vm
}

fn random(n: usize, seed: u64) -> Vec<Request> {
    let mut rng = SplitMix(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let r = make_anystate_request(rng.raw(), false);
        if inside(&r) && r.p1 != r.p2 {
            out.push(r);
        }
    }
    out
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

fn iterations(shape: Shape, r: &Request) -> u32 {
    plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape)
        .map_or(0, |s| s.solver_iterations())
}

struct Inputs {
    shape: Shape,
    random: Vec<Request>,
    hard: Vec<Request>,
}

fn inputs() -> Vec<Inputs> {
    Shape::ALL
        .iter()
        .map(|&shape| {
            let mut pool: Vec<(u32, Request)> = random(20_000, SEED + 1)
                .into_iter()
                .map(|r| (iterations(shape, &r), r))
                .collect();
            pool.sort_by_key(|x| std::cmp::Reverse(x.0));
            Inputs {
                shape,
                random: random(256, SEED),
                hard: pool.into_iter().take(16).map(|(_, r)| r).collect(),
            }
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
    /// calculates: what one Ruckig plan costs through the crate.
    fn calculate(&mut self, r: &Request) -> f64 {
        let i = &mut self.input;
        i.current_position[0] = r.p1;
        i.current_velocity[0] = r.v1;
        i.current_acceleration[0] = r.a1;
        i.target_position[0] = r.p2;
        i.target_velocity[0] = r.v2;
        i.target_acceleration[0] = 0.0;
        i.max_velocity[0] = r.limits.max_velocity();
        i.max_acceleration[0] = r.limits.max_acceleration();
        i.max_jerk[0] = r.limits.max_jerk();
        let _ = self.ruckig.calculate(&mut self.input, &mut self.trajectory);
        self.trajectory.get_duration()
    }
}

fn bench_plans(c: &mut Criterion) {
    let sets = inputs();
    let mut g = c.benchmark_group("anystate");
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

fn worst_case_report() {
    let sets = inputs();
    println!("any-state worst-case over inputs ({REPEAT} repeats each, ns per call):");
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
            .map(|r| iterations(set.shape, r))
            .max()
            .unwrap_or(0);
        println!(
            "  {:>13}: mean {mean:7.1}  max {max:7.1}  ({} inputs, max root-finder iterations {iters})",
            set.shape.name(),
            all.len()
        );
        if set.shape == Shape::ConstantJerk {
            let theirs: Vec<f64> = all
                .iter()
                .map(|r| ns_per_call(|| rk.calculate(r)))
                .collect();
            let tmax = theirs.iter().cloned().fold(0.0, f64::max);
            let tmean = theirs.iter().sum::<f64>() / theirs.len() as f64;
            println!(
                "  {:>13}: mean {tmean:7.1}  max {tmax:7.1}  (same inputs); ratio of means {:.2}, of maxima {:.2}",
                "ruckig",
                tmean / mean,
                tmax / max
            );
        }
    }
}

criterion_group!(benches, bench_plans);

fn main() {
    benches();
    worst_case_report();
    Criterion::default().configure_from_args().final_summary();
}
