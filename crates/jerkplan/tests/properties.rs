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

use common::{check_any, Report};
use jerkplan::tolerance::ANYSTATE_MAX_ITERATIONS;
use jerkplan::{Case, Shape};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use requests::{make_anystate_request, make_request, plan, Raw, Request};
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
    /// Plans of the thesis's monotone segment.
    feasible: u64,
    /// Plans from any state: a1 ≠ 0, reversals, overshoots, brakes.
    anystate: u64,
    worst: Report,
    iterations: u32,
    /// Plans whose peak solve needed more than 16 iterations.
    over_16_iterations: u64,
    hardest: Option<Request>,
    worst_v: Option<Request>,
}

/// Plans one request and checks it (limits by analytic extrema and dense
/// samples, continuity, exact end): every request with in-limit speeds plans
/// (design §8), the ones the thesis's monotone segment cannot do by the
/// any-state planner (reversals, overshoot and return).
fn check_request(shape: Shape, r: &Request, stats: &mut Stats) -> Result<(), TestCaseError> {
    match plan(shape, r) {
        Ok(seg) => {
            let rep = check_any(&seg, r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, DENSE);
            if seg.phases().len() > 7 || seg.case() == Case::Reverses || r.a1 != 0.0 {
                stats.anystate += 1;
            } else {
                stats.feasible += 1;
            }
            if rep.v_ratio > stats.worst.v_ratio {
                stats.worst_v = Some(*r);
            }
            stats.worst.merge(rep);
            // The stated hard cap (design §8) holds.
            prop_assert!(
                seg.solver_iterations() <= ANYSTATE_MAX_ITERATIONS,
                "{shape:?} {r:?}: {} solver iterations",
                seg.solver_iterations()
            );
            if seg.solver_iterations() > 16 {
                stats.over_16_iterations += 1;
            }
            if seg.solver_iterations() > stats.iterations || stats.hardest.is_none() {
                stats.iterations = stats.iterations.max(seg.solver_iterations());
                stats.hardest = Some(*r);
            }
        }
        Err(e) => prop_assert!(false, "{shape:?} {r:?}: refused: {e:?}"),
    }
    Ok(())
}

fn run_shape(shape: Shape) {
    run_kind(shape, None);
}

/// `kind`: `None` for the thesis's requests (monotone ones and the
/// overshoots among them), `Some(outside)` for any-state requests (starts
/// beyond the limits too with `outside`).
fn run_kind(shape: Shape, kind: Option<bool>) {
    let stats = RefCell::new(Stats::default());
    let mut runner = runner(shape);
    let result = runner.run(&raw(), |raw| {
        let r = match kind {
            None => make_request(shape, raw),
            Some(outside) => make_anystate_request(raw, outside),
        };
        // check_segment panics with its numbers; proptest reports the input.
        check_request(shape, &r, &mut stats.borrow_mut())
    });
    let s = stats.into_inner();
    println!(
        "{shape:?} ({kind:?}): {} monotone + {} any-state plans of {} cases, none refused; worst \
         v/vmax {:.17}, a/amax {:.17}, j/jmax {:.17}; worst solver iterations {} ({} plans > 16) \
         at {:?}; worst v at {:?}",
        s.feasible,
        s.anystate,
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
    assert!(s.feasible + s.anystate == u64::from(case_count()), "{s:?}");
    assert!(s.anystate > 0, "{s:?}");
}

#[test]
fn anystate_requests_sine() {
    run_kind(Shape::Sine, Some(false));
}

#[test]
fn anystate_requests_smooth() {
    run_kind(Shape::Smooth, Some(false));
}

#[test]
fn anystate_requests_constant_jerk() {
    run_kind(Shape::ConstantJerk, Some(false));
}

/// Starts beyond the limits (up to twice vmax and amax): braked with
/// constant jerk, then the limits hold (`check_any` exempts the brake).
#[test]
fn anystate_starts_outside_the_limits() {
    for shape in Shape::ALL {
        run_kind(shape, Some(true));
    }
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
                                        a1: 0.0,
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
            "{shape:?} grid: {} monotone + {} any-state plans; worst v {:.17} a {:.17} j {:.17}; iterations {}",
            stats.feasible,
            stats.anystate,
            stats.worst.v_ratio,
            stats.worst.a_ratio,
            stats.worst.j_ratio,
            stats.iterations
        );
    }
}
