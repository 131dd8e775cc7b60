//! Seeded random invariants (design §7) over every shape.
//!
//! Count and seed from the environment: `JERKPLAN_CASES` (or proptest's own
//! `PROPTEST_CASES`) random requests per shape, default 100,000 in a release
//! build (10,000 in a debug build), and `JERKPLAN_SEED` (a `u64`, default
//! fixed so runs are reproducible). Each shape's test prints its worst limit
//! ratios and peak-solver iterations (visible with `--nocapture`):
//!
//! ```text
//! cargo test --release -p jerkplan --test properties -- --nocapture
//! JERKPLAN_CASES=1000000 JERKPLAN_SEED=7 cargo test --release -p jerkplan --test properties -- --nocapture
//! ```

mod common;
#[path = "common/requests.rs"]
mod requests;

use common::{check_segment, Report};
use jerkplan::{Error, Shape};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use requests::{make_request, plan, Raw, Request};
use std::cell::RefCell;

/// Dense samples per piece in the big run, on top of the analytic extrema
/// that `check_segment` always evaluates.
const DENSE: usize = 16;

fn env_u64(names: &[&str]) -> Option<u64> {
    names
        .iter()
        .find_map(|n| std::env::var(n).ok())
        .and_then(|s| s.trim().replace('_', "").parse().ok())
}

fn case_count() -> u32 {
    let default = if cfg!(debug_assertions) {
        10_000
    } else {
        100_000
    };
    env_u64(&["JERKPLAN_CASES", "PROPTEST_CASES"]).map_or(default, |n| n as u32)
}

fn runner(shape: Shape) -> TestRunner {
    let seed = env_u64(&["JERKPLAN_SEED"]).unwrap_or(0x6a65_726b_706c_616e);
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    bytes[8] = shape as u8;
    let config = Config {
        cases: case_count(),
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &bytes))
}

fn raw() -> impl Strategy<Value = Raw> {
    (prop::array::uniform8(0.0..=1.0f64), any::<[u8; 4]>())
}

#[derive(Default, Debug)]
struct Stats {
    feasible: u64,
    infeasible: u64,
    worst: Report,
    iterations: u32,
    /// Plans whose peak solve needed more than 16 iterations.
    over_16_iterations: u64,
    hardest: Option<Request>,
    worst_v: Option<Request>,
}

/// Plans one request and checks it; infeasible requests must name a
/// reachable end speed that itself plans and checks.
fn check_request(shape: Shape, r: &Request, stats: &mut Stats) -> Result<(), TestCaseError> {
    match plan(shape, r) {
        Ok(seg) => {
            let rep = check_segment(&seg, r.p1, r.p2, r.v1, r.v2, &r.limits, DENSE);
            stats.feasible += 1;
            if rep.v_ratio > stats.worst.v_ratio {
                stats.worst_v = Some(*r);
            }
            stats.worst.merge(rep);
            if seg.solver_iterations() > 16 {
                stats.over_16_iterations += 1;
            }
            if seg.solver_iterations() > stats.iterations || stats.hardest.is_none() {
                stats.iterations = stats.iterations.max(seg.solver_iterations());
                stats.hardest = Some(*r);
            }
        }
        Err(Error::Infeasible {
            needed_distance,
            distance,
            reachable_end_speed,
        }) => {
            stats.infeasible += 1;
            prop_assert!(needed_distance > distance, "{r:?}");
            prop_assert!(
                reachable_end_speed.is_finite() && reachable_end_speed * r.v1 >= 0.0,
                "{r:?} → {reachable_end_speed}"
            );
            let seg = plan(
                shape,
                &Request {
                    v2: reachable_end_speed,
                    ..*r
                },
            );
            let seg = seg.map_err(|e| {
                TestCaseError::fail(format!(
                    "{r:?}: reachable end speed {reachable_end_speed} refused: {e:?}"
                ))
            })?;
            let rep = check_segment(
                &seg,
                r.p1,
                r.p2,
                r.v1,
                reachable_end_speed,
                &r.limits,
                DENSE,
            );
            stats.worst.merge(rep);
        }
        Err(e) => prop_assert!(false, "{shape:?} {r:?}: unexpected {e:?}"),
    }
    Ok(())
}

fn run_shape(shape: Shape) {
    let stats = RefCell::new(Stats::default());
    let mut runner = runner(shape);
    let result = runner.run(&raw(), |raw| {
        let r = make_request(shape, raw);
        // check_segment panics with its numbers; proptest reports the input.
        check_request(shape, &r, &mut stats.borrow_mut())
    });
    let s = stats.into_inner();
    println!(
        "{shape:?}: {} feasible + {} infeasible of {} cases; worst v/vmax {:.17}, a/amax {:.17}, \
         j/jmax {:.17}; worst solver iterations {} ({} plans > 16) at {:?}; worst v at {:?}",
        s.feasible,
        s.infeasible,
        case_count(),
        s.worst.v_ratio,
        s.worst.a_ratio,
        s.worst.j_ratio,
        s.iterations,
        s.over_16_iterations,
        s.hardest,
        s.worst_v,
    );
    if let Err(e) = result {
        panic!("{shape:?}: {e}");
    }
    assert!(s.feasible > 0 && s.infeasible > 0, "{s:?}");
}

#[test]
fn random_requests_sine() {
    run_shape(Shape::Sine);
}

#[test]
fn random_requests_smooth() {
    run_shape(Shape::Smooth);
}

#[test]
fn random_requests_constant_jerk() {
    run_shape(Shape::ConstantJerk);
}

/// The boundary values, exhaustively combined over a grid of scales: every
/// pair of {0, usable vmax, vmax/2, 1e-9·vmax} speeds, `D` in {0, ±1e-3, ±1,
/// ±1e3} and limits at the ends of the range.
#[test]
fn boundary_grid() {
    let scales = [1e-3, 1.0, 1e3];
    for shape in Shape::ALL {
        let mut stats = Stats::default();
        for &vmax in &scales {
            for &amax in &scales {
                for &jmax in &scales {
                    let limits = jerkplan::Limits::new(vmax, amax, jmax).unwrap();
                    let vu = shape.usable_max_velocity(&limits);
                    let speeds = [0.0, vu, 0.5 * vu, 1e-9 * vu];
                    for &d in &[0.0, 1e-3, 1.0, 1e3] {
                        for sign in [1.0, -1.0] {
                            for &v1 in &speeds {
                                for &v2 in &speeds {
                                    let r = Request {
                                        p1: 1.0,
                                        p2: 1.0 + sign * d,
                                        v1: sign * v1,
                                        v2: sign * v2,
                                        limits,
                                    };
                                    if let Err(e) = check_request(shape, &r, &mut stats) {
                                        panic!("{e}");
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        println!(
            "{shape:?} grid: {} feasible + {} infeasible; worst v {:.17} a {:.17} j {:.17}; iterations {}",
            stats.feasible,
            stats.infeasible,
            stats.worst.v_ratio,
            stats.worst.a_ratio,
            stats.worst.j_ratio,
            stats.iterations
        );
    }
}
