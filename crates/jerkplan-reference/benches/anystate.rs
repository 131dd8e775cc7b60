//! Any-state plans (design §8) against Ruckig's 1-DoF `calculate` from the
//! same start states `(p1, v1, a1)` to the same targets `(p2, v2, 0)`, in
//! one run:
//!
//! ```text
//! cargo bench -p jerkplan-reference --bench anystate
//! ```
//!
//! Inputs (`jerkplan_reference::requests::in_limit_requests`, seed 1): 256
//! random in-limit requests (reversals, overshoots, `a1 ≠ 0` included) and
//! the 16 of 20,000 needing the most root-finder iterations, per shape.
//! Criterion reports means; `worst-case` lines report the slowest input
//! (each planned `REPEAT` times in a row) for us and for Ruckig.

use criterion::{criterion_group, Criterion};
use jerkplan::{plan_segment, Shape};
use jerkplan_reference::requests::{in_limit_requests, Request};
use jerkplan_reference::ruckig::Reference;
use jerkplan_reference::timing::{bench_plan_sets, worst_case, PlanInputs};

const SEED: u64 = 1;
const REPEAT: u32 = 2_000;

fn iterations(shape: Shape, r: &Request) -> u32 {
    plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape)
        .map_or(0, |s| s.solver_iterations())
}

fn inputs() -> Vec<PlanInputs> {
    Shape::ALL
        .iter()
        .map(|&shape| {
            let mut pool: Vec<(u32, Request)> = in_limit_requests(20_000, SEED + 1)
                .into_iter()
                .map(|r| (iterations(shape, &r), r))
                .collect();
            pool.sort_by_key(|x| std::cmp::Reverse(x.0));
            PlanInputs {
                shape,
                random: in_limit_requests(256, SEED),
                hard: pool.into_iter().take(16).map(|(_, r)| r).collect(),
            }
        })
        .collect()
}

fn bench_plans(c: &mut Criterion) {
    bench_plan_sets(c, "anystate", &inputs());
}

fn worst_case_report() {
    let sets = inputs();
    println!("any-state worst-case over inputs ({REPEAT} repeats each, ns per call):");
    let mut rk = Reference::new(1);
    for set in &sets {
        let w = worst_case(set, REPEAT, &mut rk);
        let (mean, max) = w.ours;
        println!(
            "  {:>13}: mean {mean:7.1}  max {max:7.1}  ({} inputs, max root-finder iterations {})",
            set.shape.name(),
            w.inputs,
            w.iterations
        );
        if let Some((tmean, tmax)) = w.ruckig {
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
