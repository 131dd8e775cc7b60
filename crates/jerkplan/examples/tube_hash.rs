//! Plans the tube-mode cases of `tests/tube.rs` and `tests/dense.rs`
//! (design §14) and prints, per plan, a hash of every piece (its `Debug`
//! text: every `f64` in full) with the duration and the planning time;
//! then one hash of them all. A change meant to make the search faster and
//! not change its results must leave every hash as it was:
//!
//! ```text
//! cargo run --release -p jerkplan --example tube_hash            # every case
//! cargo run --release -p jerkplan --example tube_hash -- quick   # four plans
//! ```
//!
//! `one`: the thesis path under norm limits at δ = 3.3 alone (for
//! callgrind). `quick`: the thesis §5.2 path under norm limits at δ = 1, 3.3, 10 and
//! the random 3-D path at δ = 0.2 (per axis), the profiling set.
//! `JERKPLAN_TUBE_ONLY=TEXT` plans only the cases whose printed name and
//! tolerance (`random 2-D per-axis δ 0.2`) contain `TEXT` (for `perf` and
//! callgrind on one case; the last line's hash is then of those alone).

use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::tube::{plan_tube, TubePiece};
use jerkplan::{Limits, Shape};
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::time::Instant;

// The circle and the square of the tests, not copies of them.
#[path = "../tests/common/tube.rs"]
mod tube_checks;
use tube_checks::{circle, square};

const THESIS: [f64; 10] = [
    10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
];
const RANDOM: [(&[f64], usize); 6] = [
    (
        &[
            -0.64213, 0.279826, -0.065463, -0.258999, -0.290165, 0.581036, 0.810288, -0.645294,
            0.30557, -0.403394,
        ],
        2,
    ),
    (
        &[
            0.933924, 0.8397, 0.271742, 0.505464, 0.030307, 0.651791, -0.103239, -0.322375,
            -0.444202, -0.547334, 0.051634, -0.138176, 0.326361, -0.974319, -0.104596,
        ],
        3,
    ),
    (
        &[
            -0.269638, -0.609205, 0.189732, -0.129374, -0.400017, -0.581168, 0.749248, 0.594925,
            0.213419, -0.309799, 0.89364, 0.126755, -0.134475, 0.800899, -0.361316, 0.39199,
            -0.372359, -0.476894, 0.401682, -0.544216,
        ],
        4,
    ),
    (
        &[
            -0.013779, 0.160057, -0.622187, 0.462481, 0.096966, 0.243007, -0.255711, -0.159613,
            -0.010341, -0.060058, 0.351278, 0.154355, -0.167459, -0.996395, 0.588062, 0.038768,
            -0.346911, -0.00009, -0.813108, 0.809408, 0.979472, -0.88253, -0.283538, 0.460129,
            -0.371524,
        ],
        5,
    ),
    (
        &[
            0.1341, -0.166858, 0.548424, 0.916929, 0.776791, 0.241871, -0.679451, 0.894124,
            -0.952735, -0.404581, -0.436773, 0.343652, -0.025274, -0.814223, -0.974284, 0.208631,
            -0.017033, 0.202764, 0.128048, 0.780918, 0.836794, -0.623486, 0.884242, 0.575453,
            0.278053, 0.319215, 0.09212, 0.834527, -0.533474, 0.198632,
        ],
        6,
    ),
    (
        &[
            0.628486, -0.730477, 0.231017, -0.194333, 0.532073, -0.864571, 0.213629, 0.714157,
            0.256696, -0.357325, 0.311592, -0.323694, 0.337186, -0.743311, -0.440017, -0.934563,
            -0.832181, 0.109539, -0.536604, 0.032165, 0.319139, 0.762372, -0.289878, -0.362642,
            -0.372667, -0.764301, 0.326367, 0.639309, -0.05399, 0.116595, 0.91696, 0.39783,
            0.49007, 0.778997, -0.568419,
        ],
        7,
    ),
];

struct Run {
    all: DefaultHasher,
    seconds: f64,
    only: Option<String>,
}

impl Run {
    fn plan(&mut self, name: &str, pts: &[f64], dim: usize, lim: &PathLimits<'_>, tol: f64) {
        if let Some(only) = &self.only {
            if !format!("{name} δ {tol}").contains(only.as_str()) {
                return;
            }
        }
        let n = pts.len() / dim;
        let mut storage = vec![TubePiece::default(); 2 * n - 3];
        let clock = Instant::now();
        let path = plan_tube(pts, dim, lim, Shape::ConstantJerk, tol, &mut storage).unwrap();
        let s = clock.elapsed().as_secs_f64();
        self.seconds += s;
        let mut h = DefaultHasher::new();
        format!("{:?}", path.duration()).hash(&mut h);
        for p in path.pieces() {
            format!("{p:?}").hash(&mut h);
        }
        let h = h.finish();
        h.hash(&mut self.all);
        println!(
            "{name:32} δ {tol:5}: {:.6} s  hash {h:016x}  planned in {s:.3} s",
            path.duration()
        );
    }
}

fn main() {
    let arg = std::env::args().nth(1);
    if arg.as_deref() == Some("one") {
        // One plan, for callgrind: the thesis path, norm limits, δ = 3.3.
        let norm = PathLimits::Norm(Limits::new(259.0, 890.0, 8900.0).unwrap());
        let mut run = Run {
            all: DefaultHasher::new(),
            seconds: 0.0,
            only: None,
        };
        run.plan("thesis norm", &THESIS, 2, &norm, 3.3);
        return;
    }
    let quick = arg.as_deref() == Some("quick");
    let mut run = Run {
        all: DefaultHasher::new(),
        seconds: 0.0,
        only: std::env::var("JERKPLAN_TUBE_ONLY").ok(),
    };
    let (v, a, j) = ([259.0; 2], [890.0; 2], [8900.0; 2]);
    let norm = PathLimits::Norm(Limits::new(259.0, 890.0, 8900.0).unwrap());
    let axes = PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
    let sweep: &[f64] = if quick {
        &[1.0, 3.3, 10.0]
    } else {
        &[1.0, 3.3, 5.0, 10.0]
    };
    for (kind, lim) in [("norm", &norm), ("per-axis", &axes)] {
        if quick && kind != "norm" {
            continue;
        }
        for &tol in sweep {
            run.plan(&format!("thesis {kind}"), &THESIS, 2, lim, tol);
        }
    }
    let (v, a, j) = ([1.0; 7], [2.0; 7], [10.0; 7]);
    let unit = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    for (pts, dim) in RANDOM {
        let axes = PathLimits::PerAxis(AxisLimits::new(&v[..dim], &a[..dim], &j[..dim]).unwrap());
        for (kind, lim) in [("per-axis", &axes), ("norm", &unit)] {
            if quick && (dim != 3 || kind != "per-axis") {
                continue;
            }
            let tols: &[f64] = if dim == 3 || dim == 6 {
                &[0.05, 0.2]
            } else {
                &[0.2]
            };
            for &tol in tols {
                if quick && tol != 0.2 {
                    continue;
                }
                run.plan(&format!("random {dim}-D {kind}"), pts, dim, lim, tol);
            }
        }
    }
    if !quick {
        run.plan("circle of 513 points", &circle(513), 2, &unit, 1e-3);
        run.plan("square of 801 points", &square(200), 2, &unit, 0.05);
    }
    println!(
        "all: hash {:016x}, planned in {:.3} s",
        run.all.finish(),
        run.seconds
    );
}
