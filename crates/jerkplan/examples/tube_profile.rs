//! Prints one tube plan's pieces and its profile (design §14), to set
//! against `scripts/tube_optimum.py --dump`'s:
//!
//! ```text
//! cargo run --release -p jerkplan --example tube_profile -- DIM axis|norm DELTA [STEP]
//! ```
//!
//! `DIM` picks the random path of `tests/tube.rs` (2 to 7). Also prints
//! the stream's plan pushed first (`plan_tube_bounded`).

use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::stream::tube::plan_tube_bounded;
use jerkplan::tube::{plan_tube, TubePiece};
use jerkplan::{Limits, Shape};

/// The random paths of `tests/tube.rs`, 2-D to 7-D (5 way points each).
const RANDOM: [&[f64]; 6] = [
    &[
        -0.64213, 0.279826, -0.065463, -0.258999, -0.290165, 0.581036, 0.810288, -0.645294,
        0.30557, -0.403394,
    ],
    &[
        0.933924, 0.8397, 0.271742, 0.505464, 0.030307, 0.651791, -0.103239, -0.322375, -0.444202,
        -0.547334, 0.051634, -0.138176, 0.326361, -0.974319, -0.104596,
    ],
    &[
        -0.269638, -0.609205, 0.189732, -0.129374, -0.400017, -0.581168, 0.749248, 0.594925,
        0.213419, -0.309799, 0.89364, 0.126755, -0.134475, 0.800899, -0.361316, 0.39199, -0.372359,
        -0.476894, 0.401682, -0.544216,
    ],
    &[
        -0.013779, 0.160057, -0.622187, 0.462481, 0.096966, 0.243007, -0.255711, -0.159613,
        -0.010341, -0.060058, 0.351278, 0.154355, -0.167459, -0.996395, 0.588062, 0.038768,
        -0.346911, -0.00009, -0.813108, 0.809408, 0.979472, -0.88253, -0.283538, 0.460129,
        -0.371524,
    ],
    &[
        0.1341, -0.166858, 0.548424, 0.916929, 0.776791, 0.241871, -0.679451, 0.894124, -0.952735,
        -0.404581, -0.436773, 0.343652, -0.025274, -0.814223, -0.974284, 0.208631, -0.017033,
        0.202764, 0.128048, 0.780918, 0.836794, -0.623486, 0.884242, 0.575453, 0.278053, 0.319215,
        0.09212, 0.834527, -0.533474, 0.198632,
    ],
    &[
        0.628486, -0.730477, 0.231017, -0.194333, 0.532073, -0.864571, 0.213629, 0.714157,
        0.256696, -0.357325, 0.311592, -0.323694, 0.337186, -0.743311, -0.440017, -0.934563,
        -0.832181, 0.109539, -0.536604, 0.032165, 0.319139, 0.762372, -0.289878, -0.362642,
        -0.372667, -0.764301, 0.326367, 0.639309, -0.05399, 0.116595, 0.91696, 0.39783, 0.49007,
        0.778997, -0.568419,
    ],
];

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dim: usize = args
        .get(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(3usize)
        .clamp(2, 7);
    let norm = args.get(2).is_some_and(|s| s == "norm");
    let tol: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(0.2);
    let step: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.05);
    let pts = RANDOM[dim - 2];
    let (v, a, j) = ([1.0; 7], [2.0; 7], [10.0; 7]);
    let lim = if norm {
        PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap())
    } else {
        PathLimits::PerAxis(AxisLimits::new(&v[..dim], &a[..dim], &j[..dim]).unwrap())
    };
    let mut storage = [TubePiece::default(); 7];
    let t0 = std::time::Instant::now();
    let path = plan_tube(pts, dim, &lim, Shape::ConstantJerk, tol, &mut storage).unwrap();
    println!(
        "duration {:.4} s (stopping {:.4} s), planned in {:.2} s",
        path.duration(),
        path.stop_duration(),
        t0.elapsed().as_secs_f64()
    );
    // The stream's plan, every way point pushed first (design §15: it
    // takes no shortcut across the tube).
    let mut bounded = [TubePiece::default(); 7];
    if let Ok(b) = plan_tube_bounded(pts, dim, &lim, Shape::ConstantJerk, tol, &mut bounded) {
        println!(
            "pushed first (plan_tube_bounded): {:.4} s, {:.3}x plan_tube",
            b.duration(),
            b.duration() / path.duration()
        );
    }
    for (i, p) in path.pieces().iter().enumerate() {
        println!(
            "{i} {:?} start {:.4} dur {:.4} reach {:.3}/{:.3} speeds {:.3}/{:.3} dev {:.3} \
             curved {} turning {} offsets {:?}",
            p.kind(),
            p.start(),
            p.duration(),
            p.reach(),
            p.exit_reach(),
            p.speeds().0,
            p.speeds().1,
            p.deviation(),
            p.curved(),
            p.turning(),
            p.offsets()
        );
    }
    let (mut x, mut vv, mut aa, mut jj) = ([0.0; 7], [0.0; 7], [0.0; 7], [0.0; 7]);
    let mut t = 0.0;
    while t <= path.duration() + 1e-12 {
        path.at(
            t,
            &mut x[..dim],
            &mut vv[..dim],
            &mut aa[..dim],
            &mut jj[..dim],
        );
        let sp = vv[..dim].iter().map(|q| q * q).sum::<f64>().sqrt();
        let an = aa[..dim].iter().map(|q| q * q).sum::<f64>().sqrt();
        let tan = if sp > 0.0 {
            vv[..dim]
                .iter()
                .zip(&aa[..dim])
                .map(|(p, q)| p * q)
                .sum::<f64>()
                / sp
        } else {
            0.0
        };
        let f = |s: &[f64]| {
            s.iter()
                .map(|q| format!("{q:+.2}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        println!(
            "{t:.3} sp {sp:.3} |a| {an:.2} tan {tan:+.2} p={} v={} a={}",
            f(&x[..dim]),
            f(&vv[..dim]),
            f(&aa[..dim])
        );
        t += step;
    }
}
