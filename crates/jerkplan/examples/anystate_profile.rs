//! Plans random in-limit any-state requests (design §8) for profiling
//! under callgrind or perf: `JERKPLAN_PROFILE_SHAPE` (0 sine, 1 smooth,
//! 2 constant-jerk, default 2), `JERKPLAN_PROFILE_N` requests (default
//! 2,000), seed 1 as in the `anystate` bench. With
//! `JERKPLAN_PROFILE_HARDEST=<i>` it instead plans only the `i`-th (0..15)
//! of the 16 requests needing the most solver iterations among 20,000
//! (seed 2, as the bench's "hardest"; ranked outside `plan_once`), so
//! callgrind's `I refs` is that one plan's instruction count:
//!
//! ```text
//! for i in $(seq 0 15); do JERKPLAN_PROFILE_SHAPE=2 JERKPLAN_PROFILE_HARDEST=$i \
//!   valgrind --tool=callgrind --toggle-collect='anystate_profile::plan_once*' \
//!   --callgrind-out-file=/dev/null target/release/examples/anystate_profile 2>&1 | grep 'I   refs'
//! done
//! ```
//!
//! ```text
//! cargo build --release -p jerkplan --example anystate_profile
//! valgrind --tool=callgrind --toggle-collect='anystate_profile::plan_once*' \
//!     --callgrind-out-file=/tmp/any.out target/release/examples/anystate_profile
//! callgrind_annotate --inclusive=yes /tmp/any.out | head -40
//! ```
//!
//! With `JERKPLAN_PROFILE_REQUEST="p1 p2 v1 v2 a1 vmax amax jmax"` it plans
//! only that request: the columns of `examples/anystate_hardest.txt` (the
//! 16 hardest per shape of an earlier build, so that builds are compared
//! on the same requests):
//!
//! ```text
//! grep '^constant-jerk' crates/jerkplan/examples/anystate_hardest.txt | cut -d' ' -f2- |
//! while read -r req; do JERKPLAN_PROFILE_SHAPE=2 JERKPLAN_PROFILE_REQUEST="$req" \
//!   valgrind --tool=callgrind --toggle-collect='anystate_profile::plan_once*' \
//!   --callgrind-out-file=/dev/null target/release/examples/anystate_profile 2>&1 | grep 'I   refs'
//! done
//! ```
//!
//! It prints the number of plans and the total solver iterations. With
//! `JERKPLAN_PROFILE_CLASSES=1` it prints instead how the random requests'
//! plans end (their `Case`, whether they brake first, cruise, hold an
//! acceleration limit), the shares a closed-form fast path per class would
//! have to cover (`docs/anystate.md`, eighth round).

#[path = "../tests/common/requests.rs"]
mod requests;

use jerkplan::{plan_segment, Limits, Segment, Shape};
use requests::{make_anystate_request, Request, SplitMix};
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
fn plan_once(r: &Request, shape: Shape) -> Option<Segment> {
    plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape).ok()
}

/// Inside the limits as Ruckig's brake sees them (the bench's inputs).
fn inside(r: &Request) -> bool {
    let (vm, am, jm) = (
        r.limits.max_velocity(),
        r.limits.max_acceleration(),
        r.limits.max_jerk(),
    );
    r.v1.abs() <= vm && r.a1.abs() <= am && (r.v1 + r.a1 * r.a1.abs() / (2.0 * jm)).abs() <= vm
}

fn main() {
    let var = |name: &str, default: usize| {
        std::env::var(name)
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let shape = Shape::ALL[var("JERKPLAN_PROFILE_SHAPE", 2).min(2)];
    let n = var("JERKPLAN_PROFILE_N", 2_000);
    if let Some(r) = request_from_env() {
        let seg = black_box(plan_once(black_box(&r), shape));
        println!(
            "{}: {:?}, {:?} solver iterations ({r:?})",
            shape.name(),
            seg.map(|s| s.case()),
            seg.map(|s| s.solver_iterations())
        );
        return;
    }
    if let Some(i) = std::env::var("JERKPLAN_PROFILE_HARDEST")
        .ok()
        .and_then(|s| s.parse::<usize>().ok())
    {
        let mut rng = SplitMix(2);
        let mut pool = Vec::new();
        while pool.len() < 20_000 {
            let r = make_anystate_request(rng.raw(), false);
            if inside(&r) && r.p1 != r.p2 {
                let it = plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape)
                    .map_or(0, |s| s.solver_iterations());
                pool.push((it, r));
            }
        }
        pool.sort_by_key(|x| std::cmp::Reverse(x.0));
        if let Some((it, r)) = pool.get(i.min(15)) {
            let seg = black_box(plan_once(black_box(r), shape));
            println!(
                "{} hardest {i}: {it} solver iterations, {:?} ({r:?})",
                shape.name(),
                seg.map(|s| s.case())
            );
        }
        return;
    }
    if std::env::var("JERKPLAN_PROFILE_CLASSES").is_ok() {
        classes(shape, n);
        return;
    }
    let mut rng = SplitMix(1);
    let (mut planned, mut iterations, mut worst) = (0, 0u64, 0u32);
    while planned < n {
        let r = make_anystate_request(rng.raw(), false);
        if !inside(&r) || r.p1 == r.p2 {
            continue;
        }
        planned += 1;
        if let Some(s) = black_box(plan_once(black_box(&r), shape)) {
            iterations += u64::from(s.solver_iterations());
            worst = worst.max(s.solver_iterations());
        }
    }
    println!(
        "{}: {planned} plans, {iterations} solver iterations (worst {worst})",
        shape.name()
    );
}

/// The shares of the `n` random requests' plans by class (see the module
/// docs): not timed.
fn classes(shape: Shape, n: usize) {
    use jerkplan::Phase;
    use std::collections::BTreeMap;
    let mut rng = SplitMix(1);
    let mut count: BTreeMap<String, (usize, u64)> = BTreeMap::new();
    let mut planned = 0;
    while planned < n {
        let r = make_anystate_request(rng.raw(), false);
        if !inside(&r) || r.p1 == r.p2 {
            continue;
        }
        planned += 1;
        let key = match plan_once(&r, shape) {
            None => "refused".to_string(),
            Some(s) => {
                let has = |p: Phase| s.phases().contains(&p);
                format!(
                    "{:?}{}{}{}{}",
                    s.case(),
                    if r.a1 == 0.0 { ", a1 = 0" } else { "" },
                    if has(Phase::Brake) { ", brakes" } else { "" },
                    if has(Phase::VelocityCruise) {
                        ", cruise"
                    } else {
                        ""
                    },
                    if has(Phase::AccelerationCruise) {
                        ", holds amax"
                    } else {
                        ""
                    },
                )
            }
        };
        let e = count.entry(key).or_insert((0, 0));
        e.0 += 1;
        e.1 += plan_once(&r, shape).map_or(0, |s| u64::from(s.solver_iterations()));
    }
    let mut rows: Vec<_> = count.into_iter().collect();
    rows.sort_by_key(|(_, (c, _))| std::cmp::Reverse(*c));
    println!(
        "{}: {planned} plans by class (share, mean solver iterations)",
        shape.name()
    );
    for (k, (c, it)) in rows {
        println!(
            "  {:5.1} %  {:5.2}  {k}",
            100.0 * c as f64 / planned as f64,
            it as f64 / c as f64
        );
    }
}
