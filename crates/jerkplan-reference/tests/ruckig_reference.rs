//! Ruckig (the time-optimal reference, crate `ruckig` 0.19, C++ via cxx) on
//! the same 1-DoF requests, zero boundary accelerations.
//!
//! - `ConstantJerk` durations equal Ruckig's within 1e-9 relative (design §3).
//! - `Sine` and `Smooth` stay within their expected worst duration ratios:
//!   rest to rest (π/2)^(1/3) ≈ 1.162 and 1.5^(1/3) ≈ 1.145 (short
//!   jerk-limited moves, design §3); with moving endpoints a pure velocity
//!   change costs up to sqrt(c) (sqrt(π/2) ≈ 1.253, sqrt(1.5) ≈ 1.225): a
//!   shape of ramp factor c has the durations of constant jerk at jmax/c, and
//!   a jerk-limited velocity change takes a time ∝ jmax^(-1/2).
//!
//! Skipped, and counted: requests our shape refuses as infeasible (the
//! direct ramp v1 → v2 does not fit: Ruckig would overshoot and come back,
//! which a segment never does), and requests Ruckig reports an error for.
//! Where a ConstantJerk duration differs by more than 1e-9 (or any shape is
//! faster than Ruckig), the case is skipped only if the difference is within
//! Ruckig's own end-position precision (`p_precision` = 1e-8 absolute: it
//! accepts profiles that miss the target by that much, so its duration is
//! off by up to 1e-8/v), or if Ruckig's trajectory reverses or passes the
//! target (a different problem). A plan faster than Ruckig beyond that is
//! checked as a trajectory (limits, continuity, end conditions) and counted
//! as Ruckig missing the optimum (seen with extreme limit ratios, e.g.
//! amax/jmax ~ 3e-6 with v1 = v2); otherwise the test fails.
//!
//! Count and seed: `JERKPLAN_RUCKIG_CASES` (default 20,000 per kind, rest to
//! rest and moving) and `JERKPLAN_SEED`. Figures print with `--nocapture`:
//!
//! ```text
//! cargo test --release -p jerkplan-reference --test ruckig_reference -- --nocapture
//! ```

// The core crate's shared trajectory checks, included (not copied): the
// same `check_segment` as its property tests.
#[path = "../../jerkplan/tests/common/mod.rs"]
mod common;

use common::check_segment;
use core::f64::consts::PI;
use jerkplan::{Error, Shape};
use jerkplan_reference::requests::{cases, make_request, plan, seed, Request, SplitMix};
use jerkplan_reference::ruckig::{Reference, P_PRECISION};
use ruckig::Trajectory;

/// Whether Ruckig's trajectory `traj` for `r` reverses or passes the target.
fn reverses_or_overshoots(traj: &Trajectory, r: &Request) -> bool {
    let sign = if r.p2 >= r.p1 { 1.0 } else { -1.0 };
    let t_end = traj.get_duration();
    let vm = r.limits.max_velocity();
    let scale = r.p1.abs().max(r.p2.abs()).max((r.p2 - r.p1).abs());
    (0..=400).any(|k| {
        let (p, v, _) = traj.at_time(t_end * k as f64 / 400.0);
        sign * v[0] < -1e-9 * vm
            || sign * (p[0] - r.p2) > 1e-9 * scale
            || sign * (p[0] - r.p1) < -1e-9 * scale
    })
}

#[derive(Default, Debug)]
struct Tally {
    compared: u64,
    skipped_infeasible: u64,
    skipped_ruckig_error: u64,
    skipped_ruckig_reverses: u64,
    skipped_ruckig_precision: u64,
    ruckig_slower: u64,
    worst_ruckig_slower: f64,
    ruckig_slower_at: Option<Request>,
    worst_precision_skip: f64,
    worst_ratio: f64,
    best_ratio: f64,
    worst_at: Option<Request>,
}

impl Tally {
    fn add(&mut self, ratio: f64, r: &Request) {
        self.compared += 1;
        if ratio > self.worst_ratio {
            self.worst_ratio = ratio;
            self.worst_at = Some(*r);
        }
        if self.best_ratio == 0.0 || ratio < self.best_ratio {
            self.best_ratio = ratio;
        }
    }
}

/// Requests of one kind: rest to rest, or moving endpoints (random speeds
/// towards the target, within the usable vmax, zeros and vmax included).
fn requests(shape: Shape, rest_to_rest: bool, n: u64, seed: u64) -> Vec<Request> {
    let mut rng = SplitMix(seed);
    (0..n)
        .map(|_| {
            let mut r = make_request(shape, rng.raw());
            if rest_to_rest {
                r.v1 = 0.0;
                r.v2 = 0.0;
            }
            if r.p1 == r.p2 {
                // Ruckig's zero-length moves are trivially equal; keep D ≠ 0.
                r.p2 = r.p1 + if r.v1 < 0.0 || r.v2 < 0.0 { -1.0 } else { 1.0 };
            }
            r
        })
        .collect()
}

fn compare(shape: Shape, rest_to_rest: bool) -> Tally {
    let n = cases(20_000);
    let seed = seed(0x7275_636b_6967) + rest_to_rest as u64;
    let mut reference = Reference::new(1);
    let mut tally = Tally::default();
    // The same raw draws for every shape: the requests differ only where the
    // usable vmax does (Sine).
    for r in requests(shape, rest_to_rest, n, seed) {
        let (ours, v_scale) = match plan(shape, &r) {
            // What the monotone segment refused is now planned from any
            // state (overshoot and return, design §8): compared in
            // `tests/ruckig_anystate.rs`, counted as before here.
            // (The thesis's segment never reverses and peaks at or above
            // both boundary speeds.)
            Ok(seg)
                if seg.case() == jerkplan::Case::Reverses
                    || seg.pieces().len() > 7
                    || seg.peak_velocity().abs() < r.v1.abs().max(r.v2.abs()) =>
            {
                tally.skipped_infeasible += 1;
                continue;
            }
            Ok(seg) => (
                seg.duration(),
                r.v1.abs().max(r.v2.abs()).max(seg.peak_velocity().abs()),
            ),
            Err(Error::Infeasible { .. }) => {
                tally.skipped_infeasible += 1;
                continue;
            }
            Err(e) => panic!("{shape:?} {r:?}: {e:?}"),
        };
        let Some(theirs) = reference.duration(&[r]) else {
            tally.skipped_ruckig_error += 1;
            continue;
        };
        let ratio = ours / theirs;
        // Ruckig accepts a profile whose end position is off by < 1e-8
        // (`Profile::p_precision`, absolute): a duration difference that
        // small a position error explains at our speeds is Ruckig's.
        let within_ruckig_precision = (ours - theirs).abs() * v_scale <= P_PRECISION;
        let faster = ratio < 1.0 - 1e-9;
        if (shape == Shape::ConstantJerk && (ratio - 1.0).abs() > 1e-9) || faster {
            if within_ruckig_precision {
                tally.skipped_ruckig_precision += 1;
                tally.worst_precision_skip = tally.worst_precision_skip.max((ratio - 1.0).abs());
                continue;
            }
            if reverses_or_overshoots(reference.trajectory(), &r) {
                tally.skipped_ruckig_reverses += 1;
                continue;
            }
            if faster {
                // Faster than Ruckig by more than its precision: only
                // acceptable if ours is a valid trajectory (limits by
                // analytic extrema and 64 samples per piece, continuity,
                // exact end conditions); then Ruckig missed the optimum.
                if let Ok(seg) = plan(shape, &r) {
                    check_segment(&seg, r.p1, r.p2, r.v1, r.v2, &r.limits, 64);
                }
                tally.ruckig_slower += 1;
                tally.worst_ruckig_slower = tally.worst_ruckig_slower.max(1.0 - ratio);
                tally.ruckig_slower_at = Some(r);
                continue;
            }
            panic!("{shape:?} {ours} vs Ruckig {theirs} (ratio {ratio}) at {r:?}");
        }
        tally.add(ratio, &r);
    }
    let kind = if rest_to_rest {
        "rest-to-rest"
    } else {
        "moving"
    };
    println!(
        "{shape:?} {kind}: {} compared, worst T/T_ruckig {:.15}, best {:.15}; skipped {} \
         infeasible, {} Ruckig errors, {} Ruckig reverses, {} within Ruckig's p_precision \
         (largest |ratio - 1| {:.3e}); {} valid plans faster than Ruckig (by up to {:.3e}, \
         e.g. {:?}); worst at {:?}",
        tally.compared,
        tally.worst_ratio,
        tally.best_ratio,
        tally.skipped_infeasible,
        tally.skipped_ruckig_error,
        tally.skipped_ruckig_reverses,
        tally.skipped_ruckig_precision,
        tally.worst_precision_skip,
        tally.ruckig_slower,
        tally.worst_ruckig_slower,
        tally.ruckig_slower_at,
        tally.worst_at
    );
    assert!(tally.compared > n / 4, "{tally:?}");
    tally
}

#[test]
fn constant_jerk_equals_ruckig() {
    for rest in [true, false] {
        let t = compare(Shape::ConstantJerk, rest);
        assert!(
            t.worst_ratio - 1.0 <= 1e-9 && 1.0 - t.best_ratio <= 1e-9,
            "{t:?}"
        );
    }
}

/// Expected worst ratios plus a margin of 1e-3 (the sine shape plans with
/// amax/(1 + 4.9e-4) and a usable vmax slightly below vmax).
fn check_shape(shape: Shape) {
    let c = shape.ramp_time_factor();
    let rest = compare(shape, true);
    let moving = compare(shape, false);
    let bound_rest = c.cbrt() * (1.0 + 1e-3);
    let bound_moving = c.sqrt() * (1.0 + 1e-3);
    assert!(rest.worst_ratio <= bound_rest, "{shape:?} {rest:?}");
    assert!(moving.worst_ratio <= bound_moving, "{shape:?} {moving:?}");
    // Never faster than the time-optimal.
    assert!(rest.best_ratio >= 1.0 - 1e-9 && moving.best_ratio >= 1.0 - 1e-9);
}

#[test]
fn sine_within_its_ratio() {
    assert!((Shape::Sine.ramp_time_factor() - PI / 2.0).abs() < 1e-15);
    check_shape(Shape::Sine);
}

#[test]
fn smooth_within_its_ratio() {
    check_shape(Shape::Smooth);
}
