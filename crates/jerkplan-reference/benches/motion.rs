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

use criterion::{criterion_group, Criterion};
use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Sync, Target};
use jerkplan::path::AxisLimits;
use jerkplan::Shape;
use jerkplan_reference::requests::{draw_inside, Columns, SplitMix};
use jerkplan_reference::ruckig::Reference;
use jerkplan_reference::timing::{mean_ns, median_max};
use std::hint::black_box;

const AXES: usize = 7;
const SEED: u64 = 1;
const INPUTS: usize = 256;
const REPEAT: u32 = 200;

fn inputs() -> Vec<Columns> {
    let mut rng = SplitMix(SEED);
    let mut out = Vec::with_capacity(INPUTS);
    let mut rk = RuckigRef::new();
    while out.len() < INPUTS {
        // An axis already at a moving target is a loop for Ruckig.
        let axes: Vec<_> = (0..AXES)
            .map(|_| draw_inside(&mut rng, |r| !(r.p1 == r.p2 && r.v1 == r.v2)))
            .collect();
        let m = Columns::of(&axes);
        // Only requests both plan (Ruckig refuses durations beyond 7.6e3 s,
        // which jerk limits down to 1e-3 give).
        if rk.calculate(&m).is_some() && ours(Shape::ConstantJerk, &m).0 > 0.0 {
            out.push(m);
        }
    }
    out
}

/// Our plan: duration and the most solver iterations of any axis.
fn ours(shape: Shape, m: &Columns) -> (f64, u32) {
    let Ok(limits) = AxisLimits::new(&m.vmax, &m.amax, &m.jmax) else {
        return (0.0, 0);
    };
    let options = MotionOptions {
        shape,
        sync: Sync::Time,
        duration: None,
    };
    let target = Target::Position {
        p2: &m.p2,
        v2: &m.v2,
    };
    plan_motion(
        black_box(&m.p1),
        black_box(&m.v1),
        black_box(&m.a1),
        &target,
        &MotionLimits::PerAxis(limits),
        options,
    )
    .map_or((0.0, 0), |m| (m.duration(), m.solver_iterations()))
}

/// Ruckig's 7-DoF instance: the input set from the columns (the wrapper
/// copies it into C++ on every call) and calculated, what one Ruckig plan
/// costs through the crate.
struct RuckigRef(Reference);

impl RuckigRef {
    fn new() -> Self {
        RuckigRef(Reference::new(AXES))
    }

    fn calculate(&mut self, m: &Columns) -> Option<f64> {
        self.0.set_columns(m);
        self.0.calculate()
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
fn ns_per_call(f: impl FnMut() -> f64) -> f64 {
    mean_ns(REPEAT, REPEAT / 10, f)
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
