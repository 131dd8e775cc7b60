//! What the benches time and how they summarise it: the mean time of one
//! call repeated in a row, the median, mean and worst over inputs, and the
//! criterion group that times every shape's plans beside Ruckig's.
//!
//! ```
//! use jerkplan_reference::timing::{mean_ns, median_max};
//! let per_input: Vec<f64> = (0..4).map(|k| mean_ns(100, 10, || f64::from(k))).collect();
//! let (_median, _worst) = median_max(per_input);
//! ```

use crate::requests::Request;
use crate::ruckig::Reference;
use criterion::Criterion;
use jerkplan::{plan_segment, Shape};
use std::hint::black_box;
use std::time::Instant;

/// Mean nanoseconds per call of `f` over `repeat` calls in a row, after
/// `warm_up` untimed calls (caches and branch predictors as in a control
/// loop that plans the same kind of request again and again).
///
/// ```
/// let ns = jerkplan_reference::timing::mean_ns(2_000, 200, || 1.0);
/// assert!(ns >= 0.0);
/// ```
pub fn mean_ns(repeat: u32, warm_up: u32, mut f: impl FnMut() -> f64) -> f64 {
    let mut sink = 0.0;
    for _ in 0..warm_up {
        sink += f();
    }
    let t0 = Instant::now();
    for _ in 0..repeat {
        sink += f();
    }
    let ns = t0.elapsed().as_nanos() as f64 / f64::from(repeat);
    black_box(sink);
    ns
}

/// The median and the largest of `x` (not empty).
///
/// ```
/// assert_eq!(jerkplan_reference::timing::median_max(vec![3.0, 1.0, 2.0]), (2.0, 3.0));
/// ```
pub fn median_max(mut x: Vec<f64>) -> (f64, f64) {
    x.sort_by(f64::total_cmp);
    (x[x.len() / 2], x[x.len() - 1])
}

/// The mean and the largest of `x` (not empty).
///
/// ```
/// assert_eq!(jerkplan_reference::timing::mean_max(&[1.0, 3.0]), (2.0, 3.0));
/// ```
pub fn mean_max(x: &[f64]) -> (f64, f64) {
    let max = x.iter().cloned().fold(0.0, f64::max);
    (x.iter().sum::<f64>() / x.len() as f64, max)
}

/// One `plan_segment` of the request, its inputs hidden from the optimiser:
/// the duration, or 0 where it is refused.
///
/// ```
/// use jerkplan_reference::requests::in_limit_requests;
/// let r = in_limit_requests(1, 1)[0];
/// let _t = jerkplan_reference::timing::plan_one(jerkplan::Shape::Sine, &r);
/// ```
pub fn plan_one(shape: Shape, r: &Request) -> f64 {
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

/// One shape's bench inputs: random requests and the hardest ones (those
/// needing the most solver iterations).
///
/// ```
/// use jerkplan_reference::requests::in_limit_requests;
/// use jerkplan_reference::timing::PlanInputs;
/// let set = PlanInputs {
///     shape: jerkplan::Shape::ConstantJerk,
///     random: in_limit_requests(256, 1),
///     hard: in_limit_requests(16, 2),
/// };
/// # let _ = set;
/// ```
pub struct PlanInputs {
    pub shape: Shape,
    pub random: Vec<Request>,
    pub hard: Vec<Request>,
}

/// The criterion group `group`: every set's random and hardest plans
/// (`<shape>/random`, `<shape>/hardest`), then Ruckig's 1-DoF `calculate`
/// on the `ConstantJerk` set's (`ruckig/random`, `ruckig/hardest`; the
/// same problem, time-optimal).
///
/// ```no_run
/// # use jerkplan_reference::timing::{bench_plan_sets, PlanInputs};
/// # let sets: Vec<PlanInputs> = Vec::new();
/// let mut c = criterion::Criterion::default();
/// bench_plan_sets(&mut c, "plan", &sets);
/// ```
pub fn bench_plan_sets(c: &mut Criterion, group: &str, sets: &[PlanInputs]) {
    let mut g = c.benchmark_group(group);
    for set in sets {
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
    let Some(cj) = sets.iter().find(|s| s.shape == Shape::ConstantJerk) else {
        g.finish();
        return;
    };
    let mut rk = Reference::new(1);
    for (name, reqs) in [("random", &cj.random), ("hardest", &cj.hard)] {
        let mut i = 0;
        g.bench_function(format!("ruckig/{name}"), |b| {
            b.iter(|| {
                i = (i + 1) % reqs.len();
                rk.duration(core::slice::from_ref(black_box(&reqs[i])))
                    .unwrap_or(0.0)
            })
        });
    }
    g.finish();
}

/// [`worst_case`]'s figures for one shape's inputs, in ns per call.
///
/// ```
/// # use jerkplan_reference::timing::WorstCase;
/// # fn show(w: &WorstCase) {
/// let (mean, max) = w.ours;
/// println!("mean {mean:.1}  max {max:.1}  ({} inputs)", w.inputs);
/// # }
/// ```
pub struct WorstCase {
    /// How many inputs (random and hardest).
    pub inputs: usize,
    /// Our plans: the mean over inputs and the slowest input.
    pub ours: (f64, f64),
    /// The most solver iterations of any input's plan (0 if none plans).
    pub iterations: u32,
    /// Ruckig's 1-DoF `calculate` on the same inputs (`ConstantJerk` sets
    /// only: the same problem).
    pub ruckig: Option<(f64, f64)>,
}

/// Every input of `set` (random, then hardest) timed on its own, `repeat`
/// calls in a row after `repeat / 10` untimed: the mean over inputs and the
/// slowest input, ours and (for `ConstantJerk`) Ruckig's through `rk`.
///
/// ```
/// use jerkplan_reference::requests::in_limit_requests;
/// use jerkplan_reference::ruckig::Reference;
/// use jerkplan_reference::timing::{worst_case, PlanInputs};
/// let set = PlanInputs {
///     shape: jerkplan::Shape::ConstantJerk,
///     random: in_limit_requests(4, 1),
///     hard: in_limit_requests(2, 2),
/// };
/// let w = worst_case(&set, 10, &mut Reference::new(1));
/// assert_eq!(w.inputs, 6);
/// assert!(w.ruckig.is_some());
/// ```
pub fn worst_case(set: &PlanInputs, repeat: u32, rk: &mut Reference) -> WorstCase {
    let all: Vec<&Request> = set.random.iter().chain(&set.hard).collect();
    let time = |f: &mut dyn FnMut() -> f64| mean_ns(repeat, repeat / 10, f);
    let ours: Vec<f64> = all
        .iter()
        .map(|r| time(&mut || plan_one(set.shape, r)))
        .collect();
    let iterations = all
        .iter()
        .filter_map(|r| plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, set.shape).ok())
        .map(|s| s.solver_iterations())
        .max()
        .unwrap_or(0);
    let ruckig = (set.shape == Shape::ConstantJerk).then(|| {
        let theirs: Vec<f64> = all
            .iter()
            .map(|r| time(&mut || rk.duration(core::slice::from_ref(r)).unwrap_or(0.0)))
            .collect();
        mean_max(&theirs)
    });
    WorstCase {
        inputs: all.len(),
        ours: mean_max(&ours),
        iterations,
        ruckig,
    }
}
