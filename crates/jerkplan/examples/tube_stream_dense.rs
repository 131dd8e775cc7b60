//! The tube stream on dense polylines (design §15, "Dense polylines"):
//! what a stream pushed every way point first plays (`plan_tube_bounded`)
//! on the 513-point circle of radius 1 and on 1,001 collinear points
//! (those of `tests/dense.rs`), δ = 1e-3, vmax 1, amax 2, jmax 10 on the
//! norm, every shape; beside it the duration stopping at every way point
//! and the corners stopped or curved. `plan_tube`'s figures for the same
//! inputs: `cargo test --release -p jerkplan --test dense -- --nocapture`.
//!
//! ```text
//! cargo run --release -p jerkplan --example tube_stream_dense
//! ```

use jerkplan::path::PathLimits;
use jerkplan::stream::tube::plan_tube_bounded;
use jerkplan::tube::TubePiece;
use jerkplan::{Limits, Shape};

fn report(name: &str, pts: &[f64], dim: usize, lim: &PathLimits<'_>) {
    let n = pts.len() / dim;
    for shape in Shape::ALL {
        let mut storage = vec![TubePiece::default(); 2 * n - 3];
        let path = plan_tube_bounded(pts, dim, lim, shape, 1e-3, &mut storage).unwrap();
        let curved = path.corners().filter(|c| c.curved()).count();
        let stopped = path.corners().filter(|c| c.speeds().0 == 0.0).count();
        println!(
            "{name} {shape:?}: {:.4} s (stopping at every way point {:.4} s), \
             {stopped} of {} corners stopped, {curved} curved",
            path.duration(),
            path.stop_duration(),
            n - 2
        );
    }
}

fn main() {
    let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    let n = 513;
    let m = (n - 1) as f64;
    let circle: Vec<f64> = (0..n)
        .flat_map(|k| {
            let th = 2.0 * std::f64::consts::PI * k as f64 / m;
            if k == n - 1 {
                [1.0, 0.0]
            } else {
                [th.cos(), th.sin()]
            }
        })
        .collect();
    report("circle of 513 points", &circle, 2, &lim);
    let dir = [1.0, 2.0, -0.5];
    let line: Vec<f64> = (0..1001)
        .flat_map(|k| {
            let s = k as f64 / 1000.0;
            let s = s + 0.3 * s * (1.0 - s) * (7.0 * s).sin();
            dir.map(|d| d * s)
        })
        .collect();
    report("line of 1,001 points", &line, 3, &lim);
}
