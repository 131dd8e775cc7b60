//! The path planner (design §5): `plan_path` and `plan_path_oriented` on
//! arbitrary way points (1 to 4 axes, 0 to 8 points), limits in norm or per
//! axis, tightness (one or per way point), speeds, shapes and quaternions.
//! No panic, finite refusals, and on every path that succeeds the design §7
//! promises (`jerkplan_fuzz::check_path`).
#![no_main]

use arbitrary::Arbitrary;
use jerkplan::orientation::{Orientations, RotationPlan};
use jerkplan::path::{
    plan_path, plan_path_oriented, AxisLimits, PathLimits, PathOptions, WaypointPlan,
};
use jerkplan::Limits;
use jerkplan_fuzz::{check_error, check_path, shape, Num};
use libfuzzer_sys::fuzz_target;

const MAX_POINTS: usize = 8;
const MAX_DIM: usize = 4;

#[derive(Arbitrary, Debug)]
struct Input {
    dim: u8,
    /// Up to `MAX_POINTS` way points; only the first `dim` coordinates of
    /// each are used.
    points: Vec<[Num; MAX_DIM]>,
    /// Norm limits, or (when `per_axis`) the first axis's.
    limits: [Num; 3],
    per_axis: Option<[[Num; 3]; MAX_DIM]>,
    tightness: Num,
    tightness_per_waypoint: Option<[Num; MAX_POINTS]>,
    speeds: Option<[Num; MAX_POINTS]>,
    shape: u8,
    /// Quaternions (one per way point) and angular limits.
    orientations: Option<([[Num; 4]; MAX_POINTS], [Num; 3])>,
    /// Samples per piece for the limit checks.
    per_piece: u8,
}

fuzz_target!(|input: Input| {
    let dim = 1 + usize::from(input.dim) % MAX_DIM;
    let n = input.points.len().min(MAX_POINTS);
    let pts: Vec<f64> = input.points[..n]
        .iter()
        .flat_map(|p| p[..dim].iter().map(|x| x.get()))
        .collect();
    let axes: Option<[Vec<f64>; 3]> = input.per_axis.map(|ax| {
        let col = |k: usize| ax[..dim].iter().map(|l| l[k].get()).collect();
        [col(0), col(1), col(2)]
    });
    let [vm, am, jm] = input.limits.map(Num::get);
    let limits = match &axes {
        Some([v, a, j]) => match AxisLimits::new(v, a, j) {
            Ok(l) => PathLimits::PerAxis(l),
            Err(e) => return check_error(&e),
        },
        None => match Limits::new(vm, am, jm) {
            Ok(l) => PathLimits::Norm(l),
            Err(e) => return check_error(&e),
        },
    };
    let tight = input.tightness_per_waypoint.map(|t| t.map(Num::get));
    let speeds = input.speeds.map(|s| s.map(Num::get));
    let opts = PathOptions {
        tightness: input.tightness.get(),
        tightness_per_waypoint: tight.as_ref().map(|t| &t[..n]),
        speeds: speeds.as_ref().map(|s| &s[..n]),
        shape: shape(input.shape),
    };
    let mut slots = [WaypointPlan::default(); MAX_POINTS];
    let mut rotations = [RotationPlan::default(); MAX_POINTS];
    let per_piece = 1 + usize::from(input.per_piece % 16);
    match input.orientations {
        None => match plan_path(&pts, dim, &limits, &opts, &mut slots[..n]) {
            Ok(path) => check_path(&path, &pts, dim, &limits, None, per_piece),
            Err(e) => check_error(&e),
        },
        Some((q, ang)) => {
            let [av, aa, aj] = ang.map(Num::get);
            let Ok(ang) = Limits::new(av, aa, aj) else {
                return;
            };
            let quaternions: Vec<f64> = q[..n].iter().flat_map(|q| q.map(Num::get)).collect();
            let o = Orientations {
                quaternions: &quaternions,
                limits: ang,
            };
            match plan_path_oriented(
                &pts,
                dim,
                &limits,
                &opts,
                &o,
                &mut slots[..n],
                &mut rotations[..n],
            ) {
                Ok(path) => check_path(&path, &pts, dim, &limits, Some(&ang), per_piece),
                Err(e) => check_error(&e),
            }
        }
    }
});
