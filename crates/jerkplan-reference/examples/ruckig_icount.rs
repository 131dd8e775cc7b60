//! Ruckig's 1-DoF `calculate` on the requests `jerkplan`'s
//! `examples/anystate_profile` plans, for callgrind's instruction count
//! of the same work (design §8's speed comparison in instructions, which
//! the shared machine's load does not move): `JERKPLAN_PROFILE_N` random
//! in-limit requests (default 1,000, seed 1), or with
//! `JERKPLAN_PROFILE_HARDEST=<i>` only the `i`-th (0..15) of the 20,000
//! (seed 2) needing the most solver iterations of ours under
//! `JERKPLAN_PROFILE_SHAPE` (0 sine, 1 smooth, 2 constant-jerk, default
//! 2), ranked outside the counted function:
//!
//! ```text
//! cargo build --release -p jerkplan-reference --example ruckig_icount
//! JERKPLAN_PROFILE_N=1000 valgrind --tool=callgrind \
//!   --toggle-collect='ruckig_icount::calculate_once*' --callgrind-out-file=/dev/null \
//!   target/release/examples/ruckig_icount 2>&1 | grep 'I   refs'   # total / 1,000
//! for i in $(seq 0 15); do JERKPLAN_PROFILE_HARDEST=$i valgrind --tool=callgrind \
//!   --toggle-collect='ruckig_icount::calculate_once*' --callgrind-out-file=/dev/null \
//!   target/release/examples/ruckig_icount 2>&1 | grep 'I   refs'; done
//! ```
//!
//! With `JERKPLAN_PROFILE_REQUEST="p1 p2 v1 v2 a1 vmax amax jmax"` only
//! that request (the columns of `jerkplan`'s
//! `examples/anystate_hardest.txt`, as `anystate_profile` takes them).
//!
//! The count includes the `ruckig` crate's wrapper (the input copied into
//! C++ on every call), as the bench's timing does.

use jerkplan::{plan_segment, Limits, Shape};
use jerkplan_reference::requests::{draw_inside, in_limit_requests, Request, SplitMix};
use jerkplan_reference::ruckig::Reference;
use std::hint::black_box;

/// `JERKPLAN_PROFILE_REQUEST`'s "p1 p2 v1 v2 a1 vmax amax jmax", if set.
fn request_from_env() -> Option<Request> {
    let text = std::env::var("JERKPLAN_PROFILE_REQUEST").ok()?;
    let x: Vec<f64> = text
        .split_whitespace()
        .map(|w| w.parse().expect("a number"))
        .collect();
    let [p1, p2, v1, v2, a1, vmax, amax, jmax] = x[..] else {
        panic!("JERKPLAN_PROFILE_REQUEST takes 8 numbers, not {text:?}");
    };
    let limits = Limits::new(vmax, amax, jmax).expect("limits in range");
    Some(Request {
        p1,
        p2,
        v1,
        v2,
        a1,
        limits,
    })
}

#[inline(never)]
fn calculate_once(rk: &mut Reference, r: &Request) -> Option<f64> {
    rk.set(std::slice::from_ref(r));
    rk.calculate()
}

fn main() {
    let var = |name: &str, default: usize| {
        std::env::var(name)
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let shape = Shape::ALL[var("JERKPLAN_PROFILE_SHAPE", 2).min(2)];
    let mut rk = Reference::new(1);
    if let Some(r) = request_from_env() {
        let t = black_box(calculate_once(&mut rk, black_box(&r)));
        println!("ruckig: {t:?} ({r:?})");
        return;
    }
    if let Some(i) = std::env::var("JERKPLAN_PROFILE_HARDEST")
        .ok()
        .and_then(|s| s.parse::<usize>().ok())
    {
        // The same pool and ranking as `anystate_profile`'s.
        let mut rng = SplitMix(2);
        let mut pool: Vec<(u32, Request)> = (0..20_000)
            .map(|_| {
                let r = draw_inside(&mut rng, |r| r.p1 != r.p2);
                let it = plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape)
                    .map_or(0, |s| s.solver_iterations());
                (it, r)
            })
            .collect();
        pool.sort_by_key(|x| std::cmp::Reverse(x.0));
        if let Some((it, r)) = pool.get(i.min(15)) {
            let t = black_box(calculate_once(&mut rk, black_box(r)));
            println!(
                "ruckig on {} hardest {i} ({it} solver iterations of ours): {t:?}",
                shape.name()
            );
        }
        return;
    }
    let n = var("JERKPLAN_PROFILE_N", 1_000);
    let mut solved = 0;
    for r in in_limit_requests(n, 1) {
        if black_box(calculate_once(&mut rk, black_box(&r))).is_some() {
            solved += 1;
        }
    }
    println!("ruckig: {n} requests, {solved} solved");
}
