//! Tube mode (design §14) on bad and odd input never panics and never
//! yields a non-finite number (design §7): special values (NaN, ±inf, ±0,
//! subnormals, 1e±300, f64::MAX) in the way points, the limits and the
//! tolerance, beside ordinary paths with tiny and huge tolerances, collinear
//! and reversing corners. A plan either comes back within its tube's bound
//! and no slower than stopping, or is refused with an error.

use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::tube::{plan_tube, TubePiece};
use jerkplan::{Limits, Shape};

const VALUES: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    0.0,
    -0.0,
    5e-324,
    1e-300,
    1e300,
    -1e300,
    f64::MAX,
    1.0,
    -1.0,
    1e-3,
    1e3,
    0.5,
];

#[test]
fn garbage_never_panics_nor_yields_non_finite() {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let (mut planned, mut refused) = (0, 0);
    for case in 0..160 {
        let d = 1 + (next() % 3) as usize;
        let n = 2 + (next() % 3) as usize;
        let mut pick = |ordinary: bool| {
            let r = next();
            if ordinary || r % 4 != 0 {
                // Coordinates on a coarse grid, so that repeats, collinear
                // corners and reversals come up.
                ((r >> 11) % 9) as f64 / 2.0 - 2.0
            } else {
                VALUES[(r >> 3) as usize % VALUES.len()]
            }
        };
        let clean = case % 2 == 0;
        let points: Vec<f64> = (0..n * d).map(|_| pick(clean)).collect();
        let lim: Vec<f64> = (0..3 * d).map(|_| pick(clean).abs() + 0.1).collect();
        let tolerance = match next() % 5 {
            0 => VALUES[(next() >> 3) as usize % VALUES.len()],
            1 => 1e-9,
            2 => 1e6,
            _ => 0.01 + (next() % 100) as f64 / 200.0,
        };
        let shape = Shape::ALL[case % 3];
        let mut storage = vec![TubePiece::default(); 2 * n - 3];
        let axes = AxisLimits::new(&lim[..d], &lim[d..2 * d], &lim[2 * d..]);
        let norm = Limits::new(lim[0], lim[d], lim[2 * d]);
        let limits = match (case % 4 == 1, axes, norm) {
            (true, _, Ok(l)) => PathLimits::Norm(l),
            (false, Ok(a), _) => PathLimits::PerAxis(a),
            _ => {
                refused += 1;
                continue;
            }
        };
        match plan_tube(&points, d, &limits, shape, tolerance, &mut storage) {
            Ok(path) => {
                planned += 1;
                let t = path.duration();
                assert!(
                    t.is_finite() && t <= path.stop_duration(),
                    "case {case}: {t}"
                );
                for c in path.corners() {
                    assert!(c.deviation().is_finite() && c.deviation_bound() <= tolerance);
                }
                let (mut p, mut v, mut a, mut j) =
                    (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
                for k in 0..=16 {
                    path.at(t * k as f64 / 16.0, &mut p, &mut v, &mut a, &mut j);
                    let all = p.iter().chain(&v).chain(&a).chain(&j);
                    assert!(all.clone().all(|x| x.is_finite()), "case {case}");
                }
            }
            Err(_) => refused += 1,
        }
    }
    println!("tube garbage: {planned} planned, {refused} refused");
    assert!(planned > 40, "{planned} planned");
}
