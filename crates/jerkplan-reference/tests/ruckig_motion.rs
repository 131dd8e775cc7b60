//! Many-axis motions (design §10) against Ruckig's n-DoF `calculate`
//! (crate `ruckig` 0.19, the time-optimal reference): random 1- to 7-axis
//! any-state requests, each axis drawn as `ruckig_anystate`'s (its own
//! limits, starts inside the limits as Ruckig's brake sees them, target
//! acceleration 0).
//!
//! - Position control, `ConstantJerk`, `Sync::Time` against Ruckig's
//!   `Synchronization::Time`: durations equal within 1e-9 relative.
//! - Velocity control (`Target::Velocity`, a stop when every target is 0)
//!   against Ruckig's velocity interface (`ControlInterface::Velocity`),
//!   `Sync::Time`: durations equal within 1e-9 relative.
//! - Every motion ends every axis at the same instant, at its target.
//!
//! A difference within Ruckig's own end precision (its `p_precision`, 1e-8
//! absolute, or an end state of Ruckig's off its target) is counted, not
//! failed; so is a valid motion faster than Ruckig's. A motion slower
//! than Ruckig's because an axis's timed plan fell back to a slower plan
//! (`Motion::duration_moved`, design §9), and a refusal of a request Ruckig
//! plans, are counted apart and printed, and fail too (none measured since
//! design §9's lower-acceleration search and the exact cruise speed).
//! Any other difference fails. Count and seed:
//! `JERKPLAN_RUCKIG_CASES` compared requests (default 20,000 per interface) and
//! `JERKPLAN_SEED`; figures print with `--nocapture`:
//!
//! ```text
//! cargo test --release -p jerkplan-reference --test ruckig_motion -- --nocapture
//! ```

use jerkplan::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target};
use jerkplan::path::AxisLimits;
use jerkplan::Shape;
use jerkplan_reference::requests::{cases, draw_inside, seed, Columns, Request, SplitMix};
use jerkplan_reference::ruckig::{Reference, P_PRECISION};

/// The issue's bound on the duration ratio.
const SAME_DURATION_RELATIVE: f64 = 1e-9;

/// `n` axes, each an in-limit any-state request.
fn draw(rng: &mut SplitMix, n: usize) -> Vec<Request> {
    (0..n).map(|_| draw_inside(rng, |_| true)).collect()
}

fn ours(c: &Columns, velocity: bool) -> Result<Motion, jerkplan::Error> {
    let limits = AxisLimits::new(&c.vmax, &c.amax, &c.jmax).unwrap();
    let target = if velocity {
        Target::Velocity { v2: &c.v2 }
    } else {
        Target::Position {
            p2: &c.p2,
            v2: &c.v2,
        }
    };
    let options = MotionOptions {
        shape: Shape::ConstantJerk,
        sync: Sync::Time,
        duration: None,
    };
    plan_motion(
        &c.p1,
        &c.v1,
        &c.a1,
        &target,
        &MotionLimits::PerAxis(limits),
        options,
    )
}

/// Ruckig's duration and its end state's largest miss of the target
/// (positions under position control, velocities under velocity control).
fn theirs(c: &Columns, velocity: bool) -> Option<(f64, f64)> {
    let n = c.axes();
    let mut reference = if velocity {
        Reference::velocity(n)
    } else {
        Reference::new(n)
    };
    reference.set_columns(c);
    let t = reference.calculate()?;
    let (p, v, _) = reference.trajectory().at_time(t);
    let (end, target) = if velocity { (v, &c.v2) } else { (p, &c.p2) };
    let miss = end
        .iter()
        .zip(target)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    Some((t, miss))
}

#[derive(Debug, Default)]
struct Tally {
    compared: u64,
    by_axes: [u64; 8],
    ruckig_errors: u64,
    within_precision: u64,
    ours_faster: u64,
    skipped_loops: u64,
    stops: u64,
    worst: f64,
    best: f64,
    worst_end_spread: f64,
    /// Slower than Ruckig beyond 1e-9 where an axis's timed plan could not
    /// reach the common duration (`Motion::duration_moved`, design §9's
    /// fallback): counted and printed; fails (none measured).
    moved_slower: u64,
    first_moved: Option<String>,
    /// Slower than Ruckig beyond 1e-9 otherwise (a failure): count, worst
    /// ratio, first.
    ours_slower: u64,
    worst_slower: f64,
    first_slower: Option<String>,
    /// Refused where Ruckig refuses too (not compared).
    refused_with_ruckig: u64,
    /// Refused an in-limit request Ruckig plans: count, first. Only an
    /// axis's timed plan refusing its duration as out of range (design §9)
    /// is counted apart (`refused_other` counts the rest); both fail (none
    /// measured).
    refused_other: u64,
    refused: u64,
    first_refused: Option<String>,
}

fn compare(velocity: bool, cases: u64, seed: u64) -> Tally {
    let mut rng = SplitMix(seed);
    let mut t = Tally {
        best: f64::INFINITY,
        ..Tally::default()
    };
    let mut k = 0u64;
    // Until `cases` are compared (Ruckig refuses many random requests: most
    // often a duration beyond its 7.6e3 s cap); ten times as many drawn at most.
    while t.compared < cases && k < 10 * cases {
        k += 1;
        let n = 1 + (k % 7) as usize;
        let mut axes = draw(&mut rng, n);
        // A stop: every target velocity 0 (one in eight).
        let stop = velocity && k % 8 == 0;
        if stop {
            axes.iter_mut().for_each(|r| r.v2 = 0.0);
            t.stops += 1;
        }
        // An axis already at its target with a speed (p1 = p2, v1 = v2 ≠ 0,
        // a1 = 0) is done at once alone, a loop for Ruckig: not comparable.
        let at_target = |r: &Request| r.p1 == r.p2 && r.v1 == r.v2 && r.v1 != 0.0 && r.a1 == 0.0;
        if !velocity && axes.iter().any(at_target) {
            t.skipped_loops += 1;
            continue;
        }
        let c = Columns::of(&axes);
        // Ruckig first: a request it refuses (most often a duration beyond
        // its 7.6e3 s cap, with jerk limits down to 1e-3) is not compared.
        let Some((reference, miss)) = theirs(&c, velocity) else {
            t.ruckig_errors += 1;
            t.refused_with_ruckig += u64::from(ours(&c, velocity).is_err());
            continue;
        };
        let m = match ours(&c, velocity) {
            Ok(m) => m,
            Err(e) => {
                t.refused += 1;
                t.refused_other += u64::from(e != jerkplan::Error::OutOfRange);
                t.first_refused
                    .get_or_insert_with(|| format!("{e}: {axes:?}"));
                continue;
            }
        };
        let total = m.duration();
        for a in 0..n {
            let end = m.axis_end(a).unwrap();
            let spread = (end - total).abs() / total.max(f64::MIN_POSITIVE);
            t.worst_end_spread = t.worst_end_spread.max(spread);
            assert!(
                spread <= 1e-12,
                "axis {a} ends at {end}, the motion at {total}"
            );
            let s = m.axis_at(a, end).unwrap();
            assert_eq!(s.v, c.v2[a]);
            if !velocity {
                assert_eq!(s.p, c.p2[a]);
            }
        }
        let ratio = if reference > 0.0 {
            total / reference
        } else if total == 0.0 {
            1.0
        } else {
            f64::INFINITY
        };
        if (ratio - 1.0).abs() > SAME_DURATION_RELATIVE {
            let v_scale = axes
                .iter()
                .map(|r| r.v1.abs().max(r.v2.abs()).max(r.limits.max_velocity()))
                .fold(0.0, f64::max);
            let scale = axes
                .iter()
                .map(|r| (r.p2 - r.p1).abs() + reference * (r.v1.abs() + r.v2.abs()))
                .fold(0.0, f64::max);
            if (total - reference).abs() * v_scale <= P_PRECISION
                || miss > SAME_DURATION_RELATIVE * scale.max(v_scale)
            {
                t.within_precision += 1;
                continue;
            }
            if ratio > 1.0 && m.duration_moved() {
                t.moved_slower += 1;
                t.first_moved.get_or_insert_with(|| {
                    format!("{n} axes: {total} vs Ruckig {reference} (ratio {ratio}) at {axes:?}")
                });
            } else if ratio > 1.0 {
                t.ours_slower += 1;
                t.worst_slower = t.worst_slower.max(ratio);
                t.first_slower.get_or_insert_with(|| {
                    format!("{n} axes: {total} vs Ruckig {reference} (ratio {ratio}) at {axes:?}")
                });
            } else {
                t.ours_faster += 1;
            }
            continue;
        }
        t.compared += 1;
        t.by_axes[n] += 1;
        t.worst = t.worst.max(ratio);
        t.best = t.best.min(ratio);
    }
    t
}

fn report(what: &str, t: &Tally) {
    println!(
        "{what}: {} compared (by axes 1..7: {:?}), T/T_ruckig in [{:.12}, {:.12}]; {} Ruckig \
         errors, {} within Ruckig's precision, {} valid motions faster than Ruckig, {} stops, {} \
         skipped (an axis already at a moving target); worst end spread {:e}; SLOWER than \
         Ruckig beyond 1e-9 where an axis's timed plan fell back (design §9): {}, first {:?}; \
         SLOWER otherwise: {} (worst ratio {:.6}), first {:?}; refused where Ruckig plans: {}, \
         first {:?}; refused where Ruckig refuses too: {}",
        t.compared,
        &t.by_axes[1..],
        t.best,
        t.worst,
        t.ruckig_errors,
        t.within_precision,
        t.ours_faster,
        t.stops,
        t.skipped_loops,
        t.worst_end_spread,
        t.moved_slower,
        t.first_moved,
        t.ours_slower,
        t.worst_slower,
        t.first_slower,
        t.refused,
        t.first_refused,
        t.refused_with_ruckig
    );
}

#[test]
fn time_synchronised_durations_equal_ruckigs() {
    let cases = cases(20_000);
    let t = compare(false, cases, seed(0x6d6f_7469_6f6e));
    report("position control, constant-jerk, sync time", &t);
    // No motion falls back to a slower plan or is refused where Ruckig
    // plans (design §9's slower ramps reach every duration here).
    assert_eq!((t.ours_slower, t.refused_other), (0, 0), "{t:?}");
    assert_eq!((t.moved_slower, t.refused), (0, 0), "{t:?}");
    assert_eq!(t.compared, cases, "{t:?}");
    assert!(t.worst - 1.0 <= SAME_DURATION_RELATIVE && 1.0 - t.best <= SAME_DURATION_RELATIVE);
}

#[test]
fn velocity_interface_durations_equal_ruckigs() {
    let cases = cases(20_000);
    let t = compare(true, cases, seed(0x7665_6c6f_6369_7479));
    report("velocity control, constant-jerk, sync time", &t);
    assert_eq!((t.ours_slower, t.refused_other), (0, 0), "{t:?}");
    assert_eq!((t.moved_slower, t.refused), (0, 0), "{t:?}");
    assert!(t.compared == cases && t.stops > 0, "{t:?}");
    assert!(t.worst - 1.0 <= SAME_DURATION_RELATIVE && 1.0 - t.best <= SAME_DURATION_RELATIVE);
}
