//! 7-axis motions (design §10) against Ruckig's 7-DoF `calculate` on the
//! same requests, in one run:
//!
//! ```text
//! cargo bench -p jerkplan-reference --bench motion
//! ```
//!
//! Inputs: 256 random 7-axis any-state requests (each axis as
//! `ruckig_anystate`'s: `make_anystate_request`, in-limit starts, its own
//! limits; seed 1) that both planners plan, position control, `Sync::Time`. Criterion reports
//! means; the `per-input` lines give, over the inputs (each planned
//! `REPEAT` times in a row), the median and the worst ns per plan for us
//! (every shape) and for Ruckig (constant jerk), and the most solver
//! iterations any axis's profile took.

#[path = "../../jerkplan/tests/common/requests.rs"]
mod requests;

use criterion::{criterion_group, Criterion};
use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Sync, Target};
use jerkplan::path::AxisLimits;
use jerkplan::Shape;
use requests::{make_anystate_request, Request, SplitMix};
use ruckig::{InputParameter, Ruckig, Trajectory};
use std::hint::black_box;
use std::time::Instant;

const AXES: usize = 7;
const SEED: u64 = 1;
const INPUTS: usize = 256;
const REPEAT: u32 = 200;

/// Inside the limits as Ruckig's brake sees them.
fn inside(r: &Request) -> bool {
    let (vm, am, jm) = (
        r.limits.max_velocity(),
        r.limits.max_acceleration(),
        r.limits.max_jerk(),
    );
    r.v1.abs() <= vm && r.a1.abs() <= am && (r.v1 + r.a1 * r.a1.abs() / (2.0 * jm)).abs() <= vm
}

/// One 7-axis request as columns: p1, v1, a1, p2, v2, vmax, amax, jmax.
type Motion7 = [[f64; AXES]; 8];

fn inputs() -> Vec<Motion7> {
    let mut rng = SplitMix(SEED);
    let mut out = Vec::with_capacity(INPUTS);
    let mut rk = RuckigRef::new();
    while out.len() < INPUTS {
        let mut m = [[0.0; AXES]; 8];
        let mut k = 0;
        while k < AXES {
            let r = make_anystate_request(rng.raw(), false);
            // An axis already at a moving target is a loop for Ruckig.
            if !inside(&r) || (r.p1 == r.p2 && r.v1 == r.v2) {
                continue;
            }
            let l = r.limits;
            let col = [
                r.p1,
                r.v1,
                r.a1,
                r.p2,
                r.v2,
                l.max_velocity(),
                l.max_acceleration(),
                l.max_jerk(),
            ];
            for (c, x) in m.iter_mut().zip(col) {
                c[k] = x;
            }
            k += 1;
        }
        // Only requests both plan (Ruckig refuses durations beyond 7.6e3 s,
        // which jerk limits down to 1e-3 give).
        if rk.calculate(&m).is_some() && ours(Shape::ConstantJerk, &m).0 > 0.0 {
            out.push(m);
        }
    }
    out
}

/// Our plan: duration and the most solver iterations of any axis.
fn ours(shape: Shape, m: &Motion7) -> (f64, u32) {
    let [p1, v1, a1, p2, v2, vm, am, jm] = m;
    let Ok(limits) = AxisLimits::new(vm, am, jm) else {
        return (0.0, 0);
    };
    let options = MotionOptions {
        shape,
        sync: Sync::Time,
        duration: None,
    };
    let target = Target::Position { p2, v2 };
    plan_motion(
        black_box(p1),
        black_box(v1),
        black_box(a1),
        &target,
        &MotionLimits::PerAxis(limits),
        options,
    )
    .map_or((0.0, 0), |m| (m.duration(), m.solver_iterations()))
}

struct RuckigRef {
    ruckig: Ruckig,
    input: InputParameter,
    trajectory: Trajectory,
}

impl RuckigRef {
    fn new() -> Self {
        RuckigRef {
            ruckig: Ruckig::new_direct_and_offline(AXES),
            input: InputParameter::new(AXES),
            trajectory: Trajectory::new_direct(AXES),
        }
    }

    /// Sets up the input (the wrapper copies it into C++ on every call)
    /// and calculates: what one Ruckig plan costs through the crate.
    fn calculate(&mut self, m: &Motion7) -> Option<f64> {
        let i = &mut self.input;
        i.current_position.copy_from_slice(&m[0]);
        i.current_velocity.copy_from_slice(&m[1]);
        i.current_acceleration.copy_from_slice(&m[2]);
        i.target_position.copy_from_slice(&m[3]);
        i.target_velocity.copy_from_slice(&m[4]);
        i.target_acceleration.iter_mut().for_each(|a| *a = 0.0);
        i.max_velocity.copy_from_slice(&m[5]);
        i.max_acceleration.copy_from_slice(&m[6]);
        i.max_jerk.copy_from_slice(&m[7]);
        match self.ruckig.calculate(&mut self.input, &mut self.trajectory) {
            ruckig::Result::Working | ruckig::Result::Finished => {
                Some(self.trajectory.get_duration())
            }
            _ => None,
        }
    }
}

fn bench_plans(c: &mut Criterion) {
    let reqs = inputs();
    let mut g = c.benchmark_group("motion-7-axes");
    for shape in Shape::ALL {
        let mut i = 0;
        g.bench_function(shape.name(), |b| {
            b.iter(|| {
                i = (i + 1) % reqs.len();
                ours(shape, &reqs[i]).0
            })
        });
    }
    let mut rk = RuckigRef::new();
    let mut i = 0;
    g.bench_function("ruckig", |b| {
        b.iter(|| {
            i = (i + 1) % reqs.len();
            rk.calculate(black_box(&reqs[i])).unwrap_or(0.0)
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

/// Median and maximum.
fn median_max(mut x: Vec<f64>) -> (f64, f64) {
    x.sort_by(f64::total_cmp);
    (x[x.len() / 2], x[x.len() - 1])
}

fn per_input_report() {
    let reqs = inputs();
    println!("7-axis motions, per input ({INPUTS} inputs, {REPEAT} repeats each, ns per plan):");
    let mut rk = RuckigRef::new();
    let (t_med, t_max) = median_max(
        reqs.iter()
            .map(|m| ns_per_call(|| rk.calculate(m).unwrap_or(0.0)))
            .collect(),
    );
    for shape in Shape::ALL {
        let (med, max) = median_max(
            reqs.iter()
                .map(|m| ns_per_call(|| ours(shape, m).0))
                .collect(),
        );
        let iters = reqs.iter().map(|m| ours(shape, m).1).max().unwrap_or(0);
        println!(
            "  {:>13}: median {med:9.1}  worst {max:9.1}  (max solver iterations of an axis \
             {iters}); / ruckig: median {:.2}, worst {:.2}",
            shape.name(),
            med / t_med,
            max / t_max
        );
    }
    println!("  {:>13}: median {t_med:9.1}  worst {t_max:9.1}", "ruckig");
    // The durations, side by side (constant jerk equals Ruckig's).
    let ratios: Vec<f64> = reqs
        .iter()
        .map(|m| ours(Shape::ConstantJerk, m).0 / rk.calculate(m).unwrap_or(f64::NAN))
        .collect();
    let (lo, hi) = ratios.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &r| {
        (lo.min(r), hi.max(r))
    });
    println!("  constant-jerk T/T_ruckig over the inputs: [{lo:.12}, {hi:.12}]");
}

criterion_group!(benches, bench_plans);

fn main() {
    benches();
    per_input_report();
    Criterion::default().configure_from_args().final_summary();
}
