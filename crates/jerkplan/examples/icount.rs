//! Plans the hardest inputs (most solver iterations among 20,000 random
//! feasible requests per shape, tests/common/requests.rs, seed 1), then the
//! hardest any-state requests (design §8: `make_anystate_request`, in-limit
//! starts, most root-finder iterations among 20,000, seed 2; shape indices
//! 3, 4, 5), for instruction counting under callgrind:
//!
//! ```text
//! cargo build --release -p jerkplan --example icount
//! valgrind --tool=callgrind --callgrind-out-file=/tmp/icount.out \
//!     target/release/examples/icount
//! callgrind_annotate --inclusive=yes /tmp/icount.out | grep plan_segment
//! ```
//!
//! Each plan goes through the non-inlined `plan_once`, so callgrind's
//! inclusive count for it divided by its call count is the mean instructions
//! per plan; with `JERKPLAN_ICOUNT_ONE=<shape index>,<input index>` only one
//! input is planned (the worst case is then read directly). The program
//! prints the inputs and their solver iterations.

#[path = "../tests/common/requests.rs"]
mod requests;

use jerkplan::{plan_segment, Segment, Shape};
use requests::{hardest, make_anystate_request, Request, SplitMix};
use std::hint::black_box;

#[inline(never)]
fn plan_once(r: &Request, shape: Shape) -> Option<Segment> {
    plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape).ok()
}

/// The `n` any-state requests needing the most root-finder iterations among
/// `pool` random in-limit ones.
fn hardest_anystate(shape: Shape, n: usize, pool: usize, seed: u64) -> Vec<Request> {
    let mut rng = SplitMix(seed);
    let mut all = Vec::with_capacity(pool);
    while all.len() < pool {
        let r = make_anystate_request(rng.raw(), false);
        if let Some(seg) = plan_once(&r, shape) {
            all.push((seg.solver_iterations(), r));
        }
    }
    all.sort_by_key(|x| std::cmp::Reverse(x.0));
    all.into_iter().take(n).map(|(_, r)| r).collect()
}

fn main() {
    let one: Option<(usize, usize)> = std::env::var("JERKPLAN_ICOUNT_ONE").ok().and_then(|s| {
        let (a, b) = s.split_once(',')?;
        Some((a.parse().ok()?, b.parse().ok()?))
    });
    let sets = Shape::ALL
        .into_iter()
        .map(|shape| (shape, false))
        .chain(Shape::ALL.into_iter().map(|shape| (shape, true)));
    for (si, (shape, anystate)) in sets.enumerate() {
        let hard = if anystate {
            hardest_anystate(shape, 8, 20_000, 2)
        } else {
            hardest(shape, 8, 20_000, 1)
        };
        for (i, r) in hard.iter().enumerate() {
            if one.is_some_and(|o| o != (si, i)) {
                continue;
            }
            let seg = black_box(plan_once(black_box(r), shape));
            println!(
                "{si},{i} {}: {} solver iterations, {:?} ({r:?})",
                shape.name(),
                seg.map_or(0, |s| s.solver_iterations()),
                seg.map(|s| s.case())
            );
        }
    }
}
