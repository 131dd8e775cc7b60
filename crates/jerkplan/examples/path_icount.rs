//! Plans the path bench's inputs (`benches/path.rs`: random 3-D way points
//! in the unit cube, norm limits 1 / 5 / 50, sine, tightness 0.05) once each
//! through the non-inlined `plan_once`, for instruction counting under
//! callgrind (stable where wall time on a shared machine is not):
//!
//! ```text
//! cargo build --release -p jerkplan --example path_icount
//! for n in 10 1000; do
//!   JERKPLAN_ICOUNT_WAYPOINTS=$n valgrind --tool=callgrind \
//!     --toggle-collect='path_icount::plan_once*' --callgrind-out-file=/dev/null \
//!     target/release/examples/path_icount 2>&1 | grep 'I   refs'
//! done
//! ```
//!
//! The count divided by the way points is the planning cost per way point;
//! `JERKPLAN_ICOUNT_TIGHTNESS` sets another tightness.
//! Prints the path's duration and its corner choices (counts of blends,
//! passes and stops).

use jerkplan::path::{plan_path, Path, PathLimits, PathOptions, WaypointPlan};
use jerkplan::Limits;
use std::hint::black_box;

/// The bench's deterministic random way points in the unit cube.
fn points(n: usize) -> Vec<f64> {
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    (0..3 * n)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

#[inline(never)]
fn plan_once<'a>(
    pts: &'a [f64],
    lim: &PathLimits<'_>,
    opts: &PathOptions<'_>,
    slots: &'a mut [WaypointPlan],
) -> Option<Path<'a>> {
    plan_path(black_box(pts), 3, lim, opts, slots).ok()
}

fn main() {
    let n = std::env::var("JERKPLAN_ICOUNT_WAYPOINTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000usize);
    let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    // The bench's tightness unless `JERKPLAN_ICOUNT_TIGHTNESS` says (1.0:
    // every blend as long as its lines allow, the look-ahead's hardest).
    let tightness = std::env::var("JERKPLAN_ICOUNT_TIGHTNESS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.05);
    let opts = PathOptions {
        tightness,
        ..Default::default()
    };
    let pts = points(n);
    let mut slots = vec![WaypointPlan::default(); n];
    match plan_once(&pts, &lim, &opts, &mut slots) {
        Some(path) => {
            let blends = (0..n)
                .filter(|&i| {
                    path.waypoint(i)
                        .is_some_and(|w| w.effective_tightness() > 0.0)
                })
                .count();
            println!("{n} way points: {:.6} s, {blends} blends", path.duration());
        }
        None => println!("{n} way points: not planned"),
    }
}
