//! Prescribed durations (design §9) timed in one run: per random in-limit
//! any-state request (constant-jerk, seed 1), the time of
//! `plan_segment` (time-optimal), `reachable_durations` and
//! `plan_segment_timed` at 1.5 × the minimum, each the mean of `REPEAT`
//! calls in a row; the median and the worst over the requests are printed,
//! beside Ruckig's 1-DoF `calculate` of the same request (time-optimal).
//!
//! ```text
//! cargo bench -p jerkplan-reference --bench timed
//! ```

use jerkplan::{plan_segment, plan_segment_timed, reachable_durations, Shape, State};
use jerkplan_reference::requests::in_limit_requests;
use jerkplan_reference::ruckig::Reference;
use jerkplan_reference::timing::{mean_ns, median_max};
use std::hint::black_box;

const SEED: u64 = 1;
const REQUESTS: usize = 256;
const REPEAT: u32 = 200;

/// Mean seconds per call of `f` over `REPEAT` calls (no warm-up).
fn time(f: impl FnMut() -> f64) -> f64 {
    mean_ns(REPEAT, 0, f) * 1e-9
}

fn summary(name: &str, xs: Vec<f64>) {
    let (median, worst) = median_max(xs);
    println!(
        "{name:<28} median {:>8.3} µs  worst {:>8.3} µs",
        median * 1e6,
        worst * 1e6
    );
}

fn main() {
    let rs = in_limit_requests(REQUESTS, SEED);
    let shape = Shape::ConstantJerk;
    let mut ruckig = Reference::new(1);
    let (mut optimal, mut reach, mut timed, mut theirs) = (vec![], vec![], vec![], vec![]);
    for r in &rs {
        let start = State {
            p: r.p1,
            v: r.v1,
            a: r.a1,
            j: 0.0,
        };
        let Ok(min) = reachable_durations(&start, r.p2, r.v2, &r.limits, shape) else {
            continue;
        };
        let t = 1.5 * min.minimum;
        optimal.push(time(|| {
            plan_segment(black_box(r.p1), r.p2, r.v1, r.v2, r.a1, &r.limits, shape)
                .map_or(0.0, |s| s.duration())
        }));
        reach.push(time(|| {
            reachable_durations(black_box(&start), r.p2, r.v2, &r.limits, shape)
                .map_or(0.0, |x| x.minimum)
        }));
        timed.push(time(|| {
            plan_segment_timed(black_box(&start), r.p2, r.v2, &r.limits, shape, t)
                .map_or(0.0, |s| s.duration())
        }));
        // The input is set once, outside the timed calls (as before).
        ruckig.set(core::slice::from_ref(r));
        theirs.push(time(|| ruckig.calculate().unwrap_or(0.0)));
    }
    println!(
        "{} requests (constant-jerk), {REPEAT} calls each:",
        optimal.len()
    );
    summary("plan_segment", optimal);
    summary("reachable_durations", reach);
    summary("plan_segment_timed (1.5x)", timed);
    summary("ruckig calculate (1-DoF)", theirs);
}
