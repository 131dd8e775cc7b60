//! Any-state segments (design §8) against Ruckig (crate `ruckig` 0.19, the
//! time-optimal reference) from the same start state `(p1, v1, a1)` to the
//! same target `(p2, v2, 0)`: reversals, overshoots, `a1 ≠ 0`, `p1 = p2`,
//! target velocities of either sign.
//!
//! - `ConstantJerk` durations equal Ruckig's within 1e-9 relative.
//! - `Sine` and `Smooth` are never faster than Ruckig; their worst ratio,
//!   the 12 worst requests and a histogram of the ratios are printed. No
//!   bound holds against Ruckig's duration from any state (design §8: a
//!   template's mean jerk is `jmax/c`, and where constant jerk's plan just
//!   fits the distance the slower templates must reverse), so the bound
//!   asserted is against Ruckig at `jmax/c`, the constant-jerk optimum at
//!   the template's mean jerk: [`SINE_SCALED_WORST`], [`SMOOTH_SCALED_WORST`].
//! - Every plan is checked as a trajectory (`common::check_any`: limits by
//!   analytic extrema and dense samples, continuity, exact end).
//!
//! Starts are inside the limits in the sense of Ruckig's brake (no brake
//! pre-trajectory for constant jerk: `|v1| ≤ vmax`, `|a1| ≤ amax` and
//! `|v1 + a1·|a1|/(2 jmax)| ≤ vmax`), so both plan the same problem; the
//! brake's own cases are in `brake_starts_*`. Ruckig is asked the request
//! moved to `p1 = 0` (the same problem; its end is then judged at the
//! motion's scale, not the positions'). A difference within Ruckig's own
//! end-position precision (`p_precision` = 1e-8 absolute, divided by the
//! speed scale) is counted, not failed; for constant jerk such a request
//! is compared again with Ruckig at the motion's own scale, where ours may
//! not be slower.
//!
//! Count and seed: `JERKPLAN_RUCKIG_CASES` (default 100,000 per shape) and
//! `JERKPLAN_SEED`. Figures print with `--nocapture`:
//!
//! ```text
//! cargo test --release -p jerkplan-reference --test ruckig_anystate -- --nocapture
//! ```

// The core crate's shared trajectory checks, included (not copied).
#[path = "../../jerkplan/tests/common/mod.rs"]
mod common;

use common::check_any;
use jerkplan::{Segment, Shape};
use jerkplan_reference::requests::{cases, inside, make_anystate_request, seed, Request, SplitMix};
use jerkplan_reference::ruckig::{Reference, P_PRECISION};

fn plan(shape: Shape, r: &Request) -> Segment {
    jerkplan::plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape)
        .unwrap_or_else(|e| panic!("{shape:?} refused an in-limit request {r:?}: {e:?}"))
}

#[derive(Debug, Default)]
struct Tally {
    compared: u64,
    ruckig_errors: u64,
    within_precision: u64,
    /// Constant jerk: of those within Ruckig's precision, how many were
    /// compared at the motion's own scale ([`at_motion_scale`]), the worst
    /// `T/T_ruckig − 1` there and where (asserted ≤ 1e-9), and how many of
    /// ours were quicker than Ruckig's plan there, by up to what and where.
    rescaled: u64,
    worst_rescaled: f64,
    worst_rescaled_at: Option<Request>,
    rescaled_quicker: u64,
    worst_rescaled_quicker: f64,
    rescaled_quicker_at: Option<Request>,
    worst: f64,
    best: f64,
    worst_at: Option<Request>,
    reverses: u64,
    empty: u64,
    ruckig_slower: u64,
    worst_ruckig_slower: f64,
    ruckig_slower_at: Option<Request>,
    /// Compared requests above the shape's family ratio (design §3:
    /// (π/2)^(1/3) for sine, 1.5^(1/3) for smooth), and the worst of them.
    above_family: u64,
    worst_list: Vec<(f64, Request, jerkplan::Case)>,
    /// Ratio histograms (bucket bounds [`BUCKETS`]): requests where ours
    /// reverses (or overshoots) and Ruckig's does not, and the others.
    forced: [u64; 6],
    free: [u64; 6],
    /// Worst ratio of the requests where ours reverses and Ruckig's does
    /// not, and of the others.
    worst_forced: f64,
    worst_free: f64,
    worst_free_at: Option<Request>,
    /// Our duration against Ruckig's at `jmax/c` (the constant-jerk optimum
    /// with the template's mean jerk), worst and where.
    worst_scaled: f64,
    worst_scaled_at: Option<Request>,
    scaled_compared: u64,
    /// Ruckig's plans at `jmax/c` that are quicker than its optimum at
    /// `jmax` or miss `p2`: not compared.
    scaled_skipped: u64,
}

/// The upper bounds of the ratio histogram's buckets (the last is open):
/// the family ratios, 1.5, 2, 10, 1e3.
const BUCKETS: [f64; 5] = [1.1447142437, 1.1624473527, 1.5, 2.0, 10.0];

/// The histogram bucket of `ratio` (with the family ratio's round-off margin).
fn bucket(ratio: f64) -> usize {
    BUCKETS
        .iter()
        .position(|&b| ratio <= b * (1.0 + 1e-9))
        .unwrap_or(BUCKETS.len())
}

/// Whether Ruckig's last trajectory (of duration `t`) turns: its velocity
/// takes both signs beyond `tol` (33 samples, so a turn shorter than
/// `t/32` can be missed: this only sorts the printed histogram).
fn ruckig_turns(reference: &Reference, t: f64, tol: f64) -> bool {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..=32 {
        let (_, v, _) = reference.trajectory().at_time(t * f64::from(k) / 32.0);
        lo = lo.min(v[0]);
        hi = hi.max(v[0]);
    }
    lo < -tol && hi > tol
}

/// The shape's factor `c` (design §3: a ramp of `Δa` lasts `c·|Δa|/jmax`).
fn factor(shape: Shape) -> f64 {
    match shape {
        Shape::Sine => std::f64::consts::FRAC_PI_2,
        Shape::Smooth => 1.5,
        _ => 1.0,
    }
}

/// The family ratio of design §3 (1 for constant jerk), with a margin for
/// the duration's round-off.
fn family_ratio(shape: Shape) -> f64 {
    let c: f64 = match shape {
        Shape::Sine => std::f64::consts::FRAC_PI_2,
        Shape::Smooth => 1.5,
        _ => 1.0,
    };
    c.cbrt() * (1.0 + 1e-9)
}

/// How many of the worst requests are printed.
const WORST_LISTED: usize = 12;

fn compare(shape: Shape, n: u64, seed: u64) -> Tally {
    let mut rng = SplitMix(seed);
    let mut reference = Reference::new(1);
    let mut t = Tally {
        best: f64::INFINITY,
        ..Tally::default()
    };
    let mut drawn = 0;
    while t.compared + t.ruckig_errors + t.within_precision + t.empty + t.ruckig_slower < n {
        drawn += 1;
        let r = make_anystate_request(rng.raw(), false);
        if !inside(&r) {
            continue;
        }
        let seg = plan(shape, &r);
        check_any(&seg, r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, 8);
        if seg.case() == jerkplan::Case::Reverses {
            t.reverses += 1;
        }
        if seg.case() == jerkplan::Case::Empty {
            // Already there at the target speed: nothing to do (Ruckig plans
            // a loop back to the same state).
            t.empty += 1;
            continue;
        }
        let ratio = match outcome(shape, &r, &seg, &mut reference) {
            Outcome::RuckigError => {
                t.ruckig_errors += 1;
                continue;
            }
            Outcome::WithinPrecision => {
                t.within_precision += 1;
                // Ruckig planned another problem at this scale: the
                // time-optimal duration is still Ruckig's at the motion's.
                if shape == Shape::ConstantJerk {
                    if let Some(ratio) = rescaled_ratio(&r, &seg, &mut reference) {
                        t.rescaled += 1;
                        if ratio - 1.0 > t.worst_rescaled {
                            t.worst_rescaled = ratio - 1.0;
                            t.worst_rescaled_at = Some(r);
                        }
                        // Quicker than the optimum of the exact target: a
                        // valid plan (checked above) whose end is `p2` to
                        // the round-off of the positions, where the motion
                        // is smaller than a few ulps of them (`p1 = p2`,
                        // `v = 0`, `a1 ≠ 0`: the two jerk phases that zero
                        // `a` and `v`, 0.55 of the returning plan).
                        if 1.0 - ratio > 1e-9 {
                            t.rescaled_quicker += 1;
                            if 1.0 - ratio > t.worst_rescaled_quicker {
                                t.worst_rescaled_quicker = 1.0 - ratio;
                                t.rescaled_quicker_at = Some(r);
                            }
                        }
                    }
                }
                continue;
            }
            Outcome::RuckigSlower(ratio) => {
                t.ruckig_slower += 1;
                if 1.0 - ratio > t.worst_ruckig_slower {
                    t.worst_ruckig_slower = 1.0 - ratio;
                    t.ruckig_slower_at = Some(r);
                }
                continue;
            }
            Outcome::Compared(ratio) => ratio,
        };
        t.compared += 1;
        if ratio > family_ratio(shape) {
            t.above_family += 1;
            t.worst_list.push((ratio, r, seg.case()));
            t.worst_list.sort_by(|a, b| b.0.total_cmp(&a.0));
            t.worst_list.truncate(WORST_LISTED);
        }
        if ratio > t.worst {
            t.worst = ratio;
            t.worst_at = Some(r);
        }
        t.best = t.best.min(ratio);
        if shape != Shape::ConstantJerk {
            let theirs = seg.duration() / ratio;
            let tol = 1e-9 * r.limits.max_velocity();
            let forced =
                seg.case() == jerkplan::Case::Reverses && !ruckig_turns(&reference, theirs, tol);
            if forced {
                t.forced[bucket(ratio)] += 1;
                t.worst_forced = t.worst_forced.max(ratio);
            } else {
                t.free[bucket(ratio)] += 1;
                if ratio > t.worst_free {
                    t.worst_free = ratio;
                    t.worst_free_at = Some(r);
                }
            }
            // The constant-jerk optimum at the template's mean jerk.
            let mut slow = at_origin(&r);
            slow.limits = jerkplan::Limits::new(
                r.limits.max_velocity(),
                r.limits.max_acceleration(),
                r.limits.max_jerk() / factor(shape),
            )
            .unwrap();
            if let Some(t_slow) = reference.duration(&[slow]) {
                // A plan at a lower jerk is never quicker than the optimum
                // at jmax, and it must end at (p2, v2) (as in `outcome`):
                // else Ruckig solved another problem, and it is not
                // compared.
                let (p_end, v_end, _) = reference.trajectory().at_time(t_slow);
                let motion =
                    slow.p2.abs() + t_slow * (r.v1.abs() + r.v2.abs() + r.a1.abs() * t_slow);
                let float = RUCKIG_END_ULPS * slow.p2.abs();
                let reaches =
                    (p_end[0] - slow.p2).abs() <= 1e-9 * motion + float && !misses_v2(v_end[0], &r);
                if t_slow < theirs * (1.0 - 1e-9) || !reaches {
                    t.scaled_skipped += 1;
                } else if t_slow > 0.0 {
                    t.scaled_compared += 1;
                    let q = seg.duration() / t_slow;
                    if q > t.worst_scaled {
                        t.worst_scaled = q;
                        t.worst_scaled_at = Some(r);
                    }
                }
            }
        }
    }
    println!(
        "{shape:?} any state: {} compared ({drawn} drawn, {} reverse or overshoot), worst \
         T/T_ruckig {:.12}, best {:.12}; {} Ruckig errors, {} within Ruckig's p_precision, {} \
         empty (already at the target state), {} valid plans faster than Ruckig (by up to \
         {:.3e}, at {:?}); worst at {:?}",
        t.compared,
        t.reverses,
        t.worst,
        t.best,
        t.ruckig_errors,
        t.within_precision,
        t.empty,
        t.ruckig_slower,
        t.worst_ruckig_slower,
        t.ruckig_slower_at,
        t.worst_at
    );
    if shape == Shape::ConstantJerk {
        println!(
            "{shape:?}: {} of the {} within Ruckig's precision compared at the motion's scale, \
             worst T/T_ruckig - 1 {:.3e} at {:?}; {} quicker than Ruckig there (by up to \
             {:.3e}, at {:?})",
            t.rescaled,
            t.within_precision,
            t.worst_rescaled,
            t.worst_rescaled_at,
            t.rescaled_quicker,
            t.worst_rescaled_quicker,
            t.rescaled_quicker_at
        );
    }
    if shape != Shape::ConstantJerk {
        println!(
            "{shape:?}: {} of {} compared above the family ratio {:.10}; the worst:",
            t.above_family,
            t.compared,
            family_ratio(shape)
        );
        for (ratio, r, case) in &t.worst_list {
            println!("  {ratio:.6e} {case:?} {r:?}");
        }
        println!(
            "{shape:?}: ratio histogram, buckets up to {BUCKETS:?} and above; ours reverses \
             where Ruckig does not: {:?} (worst {:.6e}); the others: {:?} (worst {:.6e} at {:?})",
            t.forced, t.worst_forced, t.free, t.worst_free, t.worst_free_at
        );
        // Shares above the family ratio (bucket 0 is smooth's, 1 sine's),
        // 1.5, 2 and 10.
        let above = |from: usize| -> u64 { (from..6).map(|k| t.forced[k] + t.free[k]).sum() };
        let family = if shape == Shape::Smooth { 1 } else { 2 };
        let share = |n: u64| 100.0 * n as f64 / t.compared as f64;
        println!(
            "{shape:?}: above the family ratio {} ({:.2} %), above 1.5 {} ({:.2} %), above 2 {} \
             ({:.2} %), above 10 {} ({:.3} %)",
            above(family),
            share(above(family)),
            above(3),
            share(above(3)),
            above(4),
            share(above(4)),
            above(5),
            share(above(5))
        );
        println!(
            "{shape:?}: against Ruckig at jmax/c ({} compared, {} of Ruckig's skipped): worst {:.9} \
             at {:?}",
            t.scaled_compared, t.scaled_skipped, t.worst_scaled, t.worst_scaled_at
        );
    }
    assert!(t.compared > n * 9 / 10, "{t:?}");
    t
}

/// What one comparison with Ruckig found (a request whose plan is not
/// empty).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Outcome {
    /// Ruckig found no trajectory.
    RuckigError,
    /// The durations differ, and Ruckig's end-position precision explains
    /// it: Ruckig planned another problem.
    WithinPrecision,
    /// Ours is faster than Ruckig (a valid plan; its ratio).
    RuckigSlower(f64),
    /// Compared: the ratio of our duration to Ruckig's.
    Compared(f64),
}

/// `r` moved to start at the origin (`p1 = 0`, target `p2 − p1`): the
/// same problem (the motion does not depend on where it starts), whose
/// positions round at the motion's own scale, not the positions'. Ruckig
/// is asked this one, so that an end that misses the target is seen as a
/// miss: at `p1 = p2 = −25.73` (`JERKPLAN_SEED=2`) Ruckig's miss of 0.69
/// `amax³/jmax²` is 19 ulps of the positions, inside [`RUCKIG_END_ULPS`]
/// of them
/// (`ruckig_missing_a_target_far_from_the_origin_is_not_compared`).
/// `p2 − p1` rounds by half an ulp of itself, far inside the 1e-9 of the
/// motion allowed.
fn at_origin(r: &Request) -> Request {
    Request {
        p1: 0.0,
        p2: r.p2 - r.p1,
        ..*r
    }
}

/// Ruckig's own round-off on its end state, in ulps: of the distance `p2 −
/// p1` for the end position (Ruckig plans [`at_origin`]), of the speeds
/// for the end velocity ([`misses_v2`]). Its end is the start plus up to
/// seven phases' increments, each rounding by an ulp or two. An end
/// farther from `p2` than this (and than 1e-9 of the motion) is a plan of
/// another target, accepted by Ruckig's absolute `p_precision` (1e-8):
/// with `p1 = p2`, `v = 0`, `a1 = amax` Ruckig plans the two jerk phases
/// that bring `a` and `v` to zero, `(1 + √2)·amax/jmax` long, whose
/// velocity keeps one sign, so it ends 0.69 `amax³/jmax²` beyond `p2`
/// (`ruckig_missing_a_tiny_target_is_not_compared`: 4.19e-6 s, 2.4e-15
/// beyond); our plan of the target itself (7.63e-6 s, 4.39 `amax/jmax`)
/// is the optimum Ruckig finds at the motion's own scale.
const RUCKIG_END_ULPS: f64 = 64.0 * f64::EPSILON;

/// Whether Ruckig's end velocity `v_end` misses `r.v2` by more than its
/// round-off ([`RUCKIG_END_ULPS`] of the speeds): Ruckig accepts an end
/// velocity within its `v_precision` (1e-8). With `v1 = v2 = vmax = 354`,
/// `a1 = −amax = −0.0016` (`JERKPLAN_SEED=1`, smooth) it planned only the
/// ramp `a1 → 0` and ended 1.6e-9 below `v2` in 4.6e-6 s, at `jmax` and at
/// `jmax/c` alike, where reaching `v2` itself takes a reversal (9.0e5 s,
/// constant jerk too).
fn misses_v2(v_end: f64, r: &Request) -> bool {
    let speeds = r.v1.abs().max(r.v2.abs()).max(r.limits.max_velocity());
    (v_end - r.v2).abs() > RUCKIG_END_ULPS * speeds
}

/// Compares our plan `seg` for `r` with Ruckig's; panics when ours is
/// slower (constant jerk: off by more than 1e-9) and Ruckig's precision
/// does not explain it.
fn outcome(shape: Shape, r: &Request, seg: &Segment, reference: &mut Reference) -> Outcome {
    let origin = at_origin(r);
    let Some(theirs) = reference.duration(&[origin]) else {
        return Outcome::RuckigError;
    };
    let ours = seg.duration();
    let ratio = if theirs > 0.0 { ours / theirs } else { 1.0 };
    let v_scale =
        r.v1.abs()
            .max(r.v2.abs())
            .max(r.limits.max_velocity())
            .max(r.a1.abs() * r.limits.max_acceleration() / r.limits.max_jerk());
    let off = if shape == Shape::ConstantJerk {
        (ratio - 1.0).abs() > 1e-9
    } else {
        ratio < 1.0 - 1e-9
    };
    // Ruckig accepts an end position off by up to p_precision (1e-8
    // absolute) and an end velocity off by up to v_precision: on motions
    // that small, or where that error explains the difference, it solved
    // another problem.
    let (p_end, v_end, _) = reference.trajectory().at_time(theirs);
    let miss = (p_end[0] - origin.p2).abs();
    // The motion's own distance scale (not the positions': a move of
    // 1e-12 at p = 0.1 is all round-off to Ruckig).
    let motion = origin.p2.abs() + theirs * (r.v1.abs() + r.v2.abs() + r.a1.abs() * theirs);
    let float = RUCKIG_END_ULPS * origin.p2.abs();
    let other_problem = miss > 1e-9 * motion + float || misses_v2(v_end[0], r);
    if off {
        if (ours - theirs).abs() * v_scale <= P_PRECISION || other_problem {
            return Outcome::WithinPrecision;
        }
        // Faster than Ruckig: a valid plan (checked above), Ruckig's
        // brake or solve missed the optimum.
        assert!(
            ratio < 1.0,
            "{shape:?}: {ours} vs Ruckig {theirs} (ratio {ratio}) at {r:?}: {seg:?}"
        );
        return Outcome::RuckigSlower(ratio);
    }
    // Sine and smooth are slower by design: a ratio against a plan of
    // another problem (Ruckig short of v2, our plan reversing to reach it)
    // is not compared either.
    if shape != Shape::ConstantJerk && other_problem {
        return Outcome::WithinPrecision;
    }
    Outcome::Compared(ratio)
}

/// `JERKPLAN_RUCKIG_CASES`, 100,000 per shape unless set.
const CASES: u64 = 100_000;

/// `JERKPLAN_SEED` unless set ("anystate").
const SEED: u64 = 0x616e_7973_7461_7465;

#[test]
fn constant_jerk_equals_ruckig_from_any_state() {
    let t = compare(Shape::ConstantJerk, cases(CASES), seed(SEED));
    assert!(t.worst - 1.0 <= 1e-9 && 1.0 - t.best <= 1e-9, "{t:?}");
    assert!(t.worst_rescaled <= 1e-9, "{t:?}");
}

/// The worst measured ratio of a sine plan's duration to Ruckig's at
/// `jmax/c` (the constant-jerk optimum at the template's mean jerk, design
/// §8) over the default 100,000 requests, rounded up: 3.16 (`v1 = −vmax`,
/// `a1 = 0.26 amax` towards `v2 = vmax`). Against Ruckig's own
/// (time-optimal) duration no bound exists (design §8); this one fails on
/// a planner that misses the plans its templates allow.
const SINE_SCALED_WORST: f64 = 3.7;

/// As [`SINE_SCALED_WORST`] for smooth: 2.37 (`v1 = −0.76 vmax`, `a1 =
/// 0.59 amax`, `v2 = 0.25 vmax`: a distance the slow-down to `v2` just
/// misses, so the plan reverses).
const SMOOTH_SCALED_WORST: f64 = 3.4;

#[test]
fn sine_from_any_state() {
    let t = compare(Shape::Sine, cases(CASES), seed(SEED) + 1);
    assert!(t.best >= 1.0 - 1e-9, "{t:?}");
    assert!(t.worst_scaled <= SINE_SCALED_WORST, "{t:?}");
}

#[test]
fn smooth_from_any_state() {
    let t = compare(Shape::Smooth, cases(CASES), seed(SEED) + 2);
    assert!(t.best >= 1.0 - 1e-9, "{t:?}");
    assert!(t.worst_scaled <= SMOOTH_SCALED_WORST, "{t:?}");
}

/// `r` at the motion's own scale, `p1` at the origin: the acceleration
/// unit `a_s` is the largest of `|a1|`, `√(jmax·|v|)` and `∛(jmax²·|p2 −
/// p1|)` (the accelerations the start, the speeds and the distance call
/// for; `amax` if all are zero), lengths are in `a_s³/jmax²`, times in
/// `a_s/jmax` (returned), speeds in `a_s²/jmax`. The same problem, scaled
/// so that Ruckig's absolute precisions (1e-8) are far below the motion's
/// size: its duration times the time unit is the optimum of `r` itself.
fn at_motion_scale(r: &Request) -> (Request, f64) {
    let (amax, j) = (r.limits.max_acceleration(), r.limits.max_jerk());
    let a =
        r.a1.abs()
            .max((j * r.v1.abs().max(r.v2.abs())).sqrt())
            .max((j * j * (r.p2 - r.p1).abs()).cbrt());
    let a = if a > 0.0 { a } else { amax };
    let (length, time) = (a * a * a / (j * j), a / j);
    let speed = length / time;
    let scaled = Request {
        p1: 0.0,
        p2: (r.p2 - r.p1) / length,
        v1: r.v1 / speed,
        v2: r.v2 / speed,
        a1: r.a1 / a,
        limits: jerkplan::Limits::new(r.limits.max_velocity() / speed, amax / a, 1.0).unwrap(),
    };
    (scaled, time)
}

/// Our duration over Ruckig's for `r` at the motion's own scale
/// ([`at_motion_scale`]), if Ruckig plans it and its plan ends at the
/// scaled target (within 1e-9 of the motion, as in [`outcome`]).
fn rescaled_ratio(r: &Request, seg: &Segment, reference: &mut Reference) -> Option<f64> {
    let (scaled, time) = at_motion_scale(r);
    let t = reference.duration(&[scaled])?;
    let (p_end, v_end, _) = reference.trajectory().at_time(t);
    let motion = scaled.p2.abs() + t * (scaled.v1.abs() + scaled.v2.abs() + scaled.a1.abs() * t);
    let reaches = (p_end[0] - scaled.p2).abs() <= 1e-9 * motion + RUCKIG_END_ULPS * scaled.p2.abs()
        && !misses_v2(v_end[0], &scaled);
    (reaches && t > 0.0).then(|| seg.duration() / (t * time))
}

/// A request whose motion is too small for Ruckig at its own scale: our
/// constant-jerk plan is valid and exact, equals (within 1e-9) Ruckig's
/// duration for the same request at the motion's scale
/// ([`at_motion_scale`], where Ruckig's plan reaches the target), and is
/// not compared with Ruckig's plan at the request's scale, which misses
/// the target.
fn assert_tiny_motion_is_optimal(r: &Request) {
    let seg = plan(Shape::ConstantJerk, r);
    check_any(&seg, r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, 8);
    let (scaled, time) = at_motion_scale(r);
    let mut reference = Reference::new(1);
    let t = reference
        .duration(&[scaled])
        .expect("Ruckig plans the request at the motion's scale");
    let (p_end, v_end, _) = reference.trajectory().at_time(t);
    // At this scale the motion is of order 1: Ruckig's end is its target.
    assert!(
        (p_end[0] - scaled.p2).abs() <= 1e-9 * (1.0 + scaled.p2.abs()),
        "Ruckig misses the scaled target: {p_end:?} at {scaled:?}"
    );
    assert!((v_end[0] - scaled.v2).abs() <= 1e-9 * (1.0 + scaled.v2.abs()));
    let ratio = seg.duration() / (t * time);
    assert!(
        (ratio - 1.0).abs() <= 1e-9,
        "ours {} against Ruckig at the motion's scale {} (ratio {ratio})",
        seg.duration(),
        t * time
    );
    assert_eq!(
        outcome(Shape::ConstantJerk, r, &seg, &mut reference),
        Outcome::WithinPrecision
    );
}

/// Regression (issue 8): `p1 = p2`, `v = 0`, `a1 = amax` with a motion of
/// 2e-15 at positions of 0.0177 (seed 12345, 4,000 cases): Ruckig's
/// trajectory (two jerk phases, `(1 + √2)·amax/jmax`) misses `p2` by 0.69
/// `amax³/jmax²`, so it is not a plan of the same target; ours (4.39
/// `amax/jmax`) is the optimum at the motion's scale.
#[test]
fn ruckig_missing_a_tiny_target_is_not_compared() {
    assert_tiny_motion_is_optimal(&Request {
        p1: -0.017673784547589007,
        p2: -0.017673784547589007,
        v1: 0.0,
        v2: 0.0,
        a1: 0.0011602081849405859,
        limits: jerkplan::Limits::new(0.4173733704820148, 0.0011602081849405859, 667.9497212659787)
            .unwrap(),
    });
}

/// Regression (issue 8, `JERKPLAN_SEED=2`): the class above at `p1 = p2 =
/// −25.73`, where Ruckig's miss (6.8e-14, 0.69 `amax³/jmax²`) is 19 ulps
/// of the positions, inside the round-off allowed for an end position
/// before Ruckig was asked the request [`at_origin`]: ours (3.04e-5 s)
/// failed as 1.82 times Ruckig's 1.67e-5 s.
#[test]
fn ruckig_missing_a_target_far_from_the_origin_is_not_compared() {
    assert_tiny_motion_is_optimal(&Request {
        p1: -25.734069223083747,
        p2: -25.734069223083747,
        v1: 0.0,
        v2: 0.0,
        a1: 0.0020692819177179043,
        limits: jerkplan::Limits::new(
            440.88587630278704,
            0.0020692819177179043,
            298.87963776450084,
        )
        .unwrap(),
    });
}
