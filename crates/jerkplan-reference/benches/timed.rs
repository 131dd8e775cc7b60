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

#[path = "../../jerkplan/tests/common/requests.rs"]
mod requests;

use jerkplan::{plan_segment, plan_segment_timed, reachable_durations, Shape, State};
use requests::{make_anystate_request, Request, SplitMix};
use ruckig::{InputParameter, Ruckig, Trajectory};
use std::hint::black_box;
use std::time::Instant;

const SEED: u64 = 1;
const REQUESTS: usize = 256;
const REPEAT: u32 = 200;

fn inside(r: &Request) -> bool {
    let (vm, am, jm) = (
        r.limits.max_velocity(),
        r.limits.max_acceleration(),
        r.limits.max_jerk(),
    );
    r.v1.abs() <= vm && r.a1.abs() <= am && (r.v1 + r.a1 * r.a1.abs() / (2.0 * jm)).abs() <= vm
}

/// Mean seconds per call of `f` over `REPEAT` calls.
fn time(mut f: impl FnMut() -> f64) -> f64 {
    let t0 = Instant::now();
    let mut sink = 0.0;
    for _ in 0..REPEAT {
        sink += f();
    }
    black_box(sink);
    t0.elapsed().as_secs_f64() / f64::from(REPEAT)
}

fn summary(name: &str, mut xs: Vec<f64>) {
    xs.sort_by(f64::total_cmp);
    let median = xs[xs.len() / 2];
    let worst = xs[xs.len() - 1];
    println!(
        "{name:<28} median {:>8.3} µs  worst {:>8.3} µs",
        median * 1e6,
        worst * 1e6
    );
}

fn main() {
    let mut rng = SplitMix(SEED);
    let mut rs = Vec::new();
    while rs.len() < REQUESTS {
        let r = make_anystate_request(rng.raw(), false);
        if inside(&r) && r.p1 != r.p2 {
            rs.push(r);
        }
    }
    let shape = Shape::ConstantJerk;
    let mut ruckig = Ruckig::new_direct_and_offline(1);
    let mut input = InputParameter::new(1);
    let mut traj = Trajectory::new_direct(1);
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
        input.current_position = vec![r.p1];
        input.current_velocity = vec![r.v1];
        input.current_acceleration = vec![r.a1];
        input.target_position = vec![r.p2];
        input.target_velocity = vec![r.v2];
        input.target_acceleration = vec![0.0];
        input.max_velocity = vec![r.limits.max_velocity()];
        input.max_acceleration = vec![r.limits.max_acceleration()];
        input.max_jerk = vec![r.limits.max_jerk()];
        theirs.push(time(|| {
            ruckig.calculate(&mut input, &mut traj);
            traj.get_duration()
        }));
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
