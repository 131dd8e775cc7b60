//! Plans the hardest inputs (most peak-solver iterations among 20,000 random
//! feasible requests per shape, tests/common/requests.rs, seed 1) for
//! instruction counting under callgrind:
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
use requests::{hardest, Request};
use std::hint::black_box;

#[inline(never)]
fn plan_once(r: &Request, shape: Shape) -> Option<Segment> {
    plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape).ok()
}

fn main() {
    let one: Option<(usize, usize)> = std::env::var("JERKPLAN_ICOUNT_ONE").ok().and_then(|s| {
        let (a, b) = s.split_once(',')?;
        Some((a.parse().ok()?, b.parse().ok()?))
    });
    for (si, shape) in Shape::ALL.into_iter().enumerate() {
        let hard = hardest(shape, 8, 20_000, 1);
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
