//! Plans the hardest 7-axis motions (design §10: `Sync::Time`, position
//! control, each axis an in-limit any-state request from
//! `tests/common/requests.rs` `make_anystate_request`, seed 3; the 8 with
//! the most solver iterations among 500, per shape) for instruction
//! counting under callgrind:
//!
//! ```text
//! cargo build --release -p jerkplan --example motion_icount
//! JERKPLAN_ICOUNT_ONE=2,0 valgrind --tool=callgrind \
//!     --callgrind-out-file=/tmp/motion.out target/release/examples/motion_icount
//! callgrind_annotate --inclusive=yes /tmp/motion.out | grep plan_once
//! ```
//!
//! Only the measured plans go through the non-inlined `plan_once` (the
//! selection calls `plan_motion` directly), so callgrind's inclusive count
//! for `plan_once` is that of the plans printed; `JERKPLAN_ICOUNT_ONE=<shape
//! index>,<input index>` plans just one (0 is the hardest of its shape).

#[path = "../tests/common/requests.rs"]
mod requests;

use jerkplan::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target};
use jerkplan::path::AxisLimits;
use jerkplan::Shape;
use requests::{make_anystate_request, SplitMix};
use std::hint::black_box;

const AXES: usize = 7;

/// p1, v1, a1, p2, v2, vmax, amax, jmax, one column per axis.
type Request7 = [[f64; AXES]; 8];

fn plan(shape: Shape, r: &Request7) -> Option<Motion> {
    let [p1, v1, a1, p2, v2, vm, am, jm] = r;
    let limits = AxisLimits::new(vm, am, jm).ok()?;
    let options = MotionOptions {
        shape,
        sync: Sync::Time,
        duration: None,
    };
    let target = Target::Position { p2, v2 };
    plan_motion(p1, v1, a1, &target, &MotionLimits::PerAxis(limits), options).ok()
}

#[inline(never)]
fn plan_once(shape: Shape, r: &Request7) -> Option<Motion> {
    plan(shape, r)
}

fn draw(rng: &mut SplitMix) -> Request7 {
    let mut m = [[0.0; AXES]; 8];
    let mut k = 0;
    while k < AXES {
        let r = make_anystate_request(rng.raw(), false);
        let l = r.limits;
        let (vm, am, jm) = (l.max_velocity(), l.max_acceleration(), l.max_jerk());
        let inside = r.v1.abs() <= vm
            && r.a1.abs() <= am
            && (r.v1 + r.a1 * r.a1.abs() / (2.0 * jm)).abs() <= vm;
        if !inside {
            continue;
        }
        let col = [r.p1, r.v1, r.a1, r.p2, r.v2, vm, am, jm];
        for (c, x) in m.iter_mut().zip(col) {
            c[k] = x;
        }
        k += 1;
    }
    m
}

fn main() {
    let one: Option<(usize, usize)> = std::env::var("JERKPLAN_ICOUNT_ONE").ok().and_then(|s| {
        let (a, b) = s.split_once(',')?;
        Some((a.parse().ok()?, b.parse().ok()?))
    });
    for (si, shape) in Shape::ALL.into_iter().enumerate() {
        if one.is_some_and(|o| o.0 != si) {
            continue;
        }
        let mut rng = SplitMix(3);
        let mut pool: Vec<(u32, Request7)> = (0..500)
            .map(|_| draw(&mut rng))
            .filter_map(|r| plan(shape, &r).map(|m| (m.solver_iterations(), r)))
            .collect();
        pool.sort_by_key(|x| std::cmp::Reverse(x.0));
        for (i, (_, r)) in pool.iter().take(8).enumerate() {
            if one.is_some_and(|o| o.1 != i) {
                continue;
            }
            let m = black_box(plan_once(shape, black_box(r)));
            println!(
                "{si},{i} {}: {} solver iterations (most of any axis), duration {:?}",
                shape.name(),
                m.map_or(0, |m| m.solver_iterations()),
                m.map(|m| m.duration())
            );
        }
    }
}
