//! The segment planner (design §4) on arbitrary f64 inputs and shapes: no
//! panic, finite refusals, and on every plan that succeeds the design §7
//! promises (`jerkplan_fuzz::check_segment`).
#![no_main]

use arbitrary::Arbitrary;
use jerkplan::{plan_segment, Limits};
use jerkplan_fuzz::{check_error, check_segment, shape, Num};
use libfuzzer_sys::fuzz_target;

/// Indices of the planner's scalar arguments in `Input::scalars`.
const P1: usize = 0;
const P2: usize = 1;
const V1: usize = 2;
const V2: usize = 3;
/// The start acceleration, passed to the planner (the any-state planner of
/// design §8, docs/anystate.md); with `JERKPLAN_FUZZ_THESIS=1` it is 0, the
/// thesis's states only (docs/fuzzing.md).
const A1: usize = 4;

#[derive(Arbitrary, Debug)]
struct Input {
    scalars: [Num; 5],
    limits: [Num; 3],
    shape: u8,
    /// When set, the speeds become `fraction/2¹⁶` of the usable maximum
    /// towards the target: most raw draws are refused as above the limit,
    /// and this keeps feasible speeds in the mix.
    feasible_speeds: Option<[u16; 2]>,
    /// Samples over the duration for the limit checks.
    samples: u16,
}

fuzz_target!(|input: Input| {
    let [vm, am, jm] = input.limits.map(Num::get);
    let Ok(lim) = Limits::new(vm, am, jm) else {
        return;
    };
    let shape = shape(input.shape);
    let mut s = input.scalars.map(Num::get);
    if std::env::var_os("JERKPLAN_FUZZ_THESIS").is_some() {
        s[A1] = 0.0;
    }
    if let Some(f) = input.feasible_speeds {
        let vu = shape.usable_max_velocity(&lim);
        let sign = if s[P2] >= s[P1] { 1.0 } else { -1.0 };
        s[V1] = sign * vu * f64::from(f[0]) / 65536.0;
        s[V2] = sign * vu * f64::from(f[1]) / 65536.0;
    }
    match plan_segment(s[P1], s[P2], s[V1], s[V2], s[A1], &lim, shape) {
        Ok(seg) => check_segment(
            &seg,
            &lim,
            [s[P1], s[V1], s[A1]],
            [s[P2], s[V2]],
            input.samples % 256,
        ),
        Err(e) => check_error(&e),
    }
});
