//! Prescribed durations and velocity control (design §9) against Ruckig
//! (crate `ruckig` 0.19), constant-jerk, starts inside the limits as
//! Ruckig's brake sees them:
//!
//! - **Synchronised durations**: 1 to 7 random any-state axes; the
//!   smallest `T ≥ max(minimum)` not blocked on any axis (from
//!   [`jerkplan::reachable_durations`]) against Ruckig's n-DoF duration
//!   (`Synchronization::Time`, target acceleration 0), within 1e-9
//!   relative.
//! - **1-D blocked intervals**: each random request with a blocked interval
//!   `(lo, hi)` is paired with a rest-to-rest axis whose minimum `t*` is
//!   drawn inside it (and one drawn in `(minimum, lo)`): Ruckig's 2-DoF
//!   duration must be `hi` (then `t*`).
//! - **Velocity control**: [`jerkplan::plan_velocity`] durations against
//!   Ruckig's velocity interface (`ControlInterface::Velocity`).
//!
//! As in `ruckig_anystate.rs`, a difference explained by Ruckig's own
//! end-position precision (`p_precision` = 1e-8) is counted, not failed;
//! Ruckig errors are counted (the synchronised test says how many are its
//! refusal of durations beyond 7.6e3 s, which log-uniform limits often need). Blocked intervals of
//! starts exactly at a limit (`|v1|` or `|v2| = vmax`, `|a1| = amax`) are
//! counted apart: there Ruckig's own tolerances decide whether a profile
//! touching the limit is valid. Two of Ruckig's own results are counted
//! apart and printed, each only where Ruckig is the slower and our plan
//! keeps the limits when sampled: from a start exactly at `±vmax` whose
//! acceleration points beyond it by less than f64 resolves, Ruckig misses
//! the cruise at `vmax` (synchronised and blocked-interval tests); in
//! velocity control, a pulse whose speed change is below f64's spacing at
//! that speed; in the synchronised test, a deciding axis whose whole motion
//! (ours and Ruckig's) stays within `p_precision` of its target. Count and seed: `JERKPLAN_RUCKIG_CASES`
//! (default 20,000 per test) and `JERKPLAN_SEED`:
//!
//! ```text
//! cargo test --release -p jerkplan-reference --test ruckig_timed -- --nocapture
//! ```

use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{
    plan_segment_timed, plan_velocity, reachable_durations, Limits, Reachable, Segment, Shape,
    State,
};
use jerkplan_reference::requests::{self, draw_inside, Request, SplitMix};
use jerkplan_reference::ruckig::{Reference, MAX_DURATION, P_PRECISION};
use ruckig::Trajectory;

/// Blocked-interval probes that differ at a start exactly on a limit, the
/// most measured in 100,000 cases (seeds 9, 1, 2: 4, 12, 11; the default
/// 20,000 of seed 9: 1), once a start at `±vmax` pushing beyond it is
/// counted apart (`at_vmax_pushing_out`; design §9).
const OFF_AT_LIMIT_MEASURED: usize = 12;

/// `JERKPLAN_RUCKIG_CASES`, 20,000 per test unless set.
fn cases() -> u64 {
    requests::cases(20_000)
}

/// `JERKPLAN_SEED`, 9 unless set.
fn seed() -> u64 {
    requests::seed(9)
}

/// A start exactly at a limit: where Ruckig's step 1 decides by its own
/// tolerances whether a profile touching the limit is valid (counted
/// apart in the comparisons of blocked intervals).
fn at_limit(r: &Request) -> bool {
    let (vm, am) = (r.limits.max_velocity(), r.limits.max_acceleration());
    r.v1.abs() == vm || r.v2.abs() == vm || r.a1.abs() == am
}

/// Half the spacing of f64 at `x`: a speed change smaller than this
/// leaves a speed of that magnitude as it is.
fn half_ulp(x: f64) -> f64 {
    let x = x.abs();
    (f64::from_bits(x.to_bits() + 1) - x) / 2.0
}

/// A start exactly at `±vmax` whose acceleration points beyond it, by an
/// overshoot `a1²/(2·jmax)` that f64 cannot represent at `vmax`: inside the
/// limits in f64 (and for Ruckig's brake, `brake.cpp`, which computes the
/// same `v_at_a_zero` and does not engage), but not in exact arithmetic.
/// Ruckig, exact there, finds no profile that cruises at `vmax` and returns
/// a slower one (measured: the start of our blocked interval, up to 7 %
/// above our minimum); we ramp `a1 → 0` and cruise at `vmax` in f64.
/// Counted apart when Ruckig is the slower, Ruckig with `a1 = 0` on those
/// axes agrees with us ([`ruckig_agrees_without_a1`]) and our plan keeps
/// the limits when sampled ([`keeps_limits`]).
fn at_vmax_pushing_out(r: &Request) -> bool {
    let vm = r.limits.max_velocity();
    r.v1.abs() == vm
        && r.a1 != 0.0
        && r.a1.signum() == r.v1.signum()
        && r.a1 * r.a1 / (2.0 * r.limits.max_jerk()) <= half_ulp(vm)
}

/// Ruckig's duration for `axes` with the start acceleration of every
/// [`at_vmax_pushing_out`] axis set to zero equals `want` within 1e-9: the
/// sub-ulp acceleration alone made Ruckig slower (measured: it then returns
/// our minimum, to 2e-16).
fn ruckig_agrees_without_a1(axes: &[Request], want: f64) -> bool {
    let zeroed: Vec<Request> = axes
        .iter()
        .map(|r| {
            let mut r = *r;
            if at_vmax_pushing_out(&r) {
                r.a1 = 0.0;
            }
            r
        })
        .collect();
    ruckig_duration(&zeroed, false).is_some_and(|(t, _)| (t - want).abs() <= 1e-9 * want)
}

/// Samples per plan in [`keeps_limits`].
const LIMIT_SAMPLES: u32 = 1_000;

/// Whether `seg` keeps the request's limits at every one of
/// [`LIMIT_SAMPLES`] + 1 evenly spaced instants, to `LIMIT_RELATIVE` (the
/// slack design §7 allows a sample for evaluating the polynomials: a
/// ramp's jerk evaluated from its quintic is 1 ulp above `jmax` where the
/// speed and acceleration hold exactly).
fn sampled_within(seg: &Segment, lim: &Limits) -> bool {
    let within = |x: f64, limit: f64| x.abs() <= limit * (1.0 + LIMIT_RELATIVE);
    (0..=LIMIT_SAMPLES).all(|k| {
        let s = seg.at(seg.duration() * f64::from(k) / f64::from(LIMIT_SAMPLES));
        within(s.v, lim.max_velocity())
            && within(s.a, lim.max_acceleration())
            && within(s.j, lim.max_jerk())
    })
}

/// Our constant-jerk plan of `r` ending at `t` exists and keeps its limits
/// when sampled.
fn keeps_limits(r: &Request, t: f64) -> bool {
    plan_segment_timed(&start(r), r.p2, r.v2, &r.limits, Shape::ConstantJerk, t)
        .is_ok_and(|seg| sampled_within(&seg, &r.limits))
}

/// Whether axis `i`'s whole motion, ours ending at `ours` and Ruckig's
/// `traj` ending at `theirs` (each sampled [`LIMIT_SAMPLES`] + 1 times),
/// stays within Ruckig's `p_precision` of the target: Ruckig accepts any
/// end within that, so the position target does not decide its solution
/// (measured: `p1 = p2`, `v1 = 0`, a start acceleration or end speed so
/// small that the whole motion stays within 1e-8 of `p2`; Ruckig up to 1.89 times our
/// duration; `ruckig_anystate.rs` counts the same requests as Ruckig
/// slower). Our plan must keep the limits ([`keeps_limits`]) as well.
fn motion_within_precision(
    r: &Request,
    i: usize,
    ours: f64,
    theirs: f64,
    traj: &Trajectory,
) -> bool {
    let Ok(seg) = plan_segment_timed(&start(r), r.p2, r.v2, &r.limits, Shape::ConstantJerk, ours)
    else {
        return false;
    };
    (0..=LIMIT_SAMPLES).all(|k| {
        let f = f64::from(k) / f64::from(LIMIT_SAMPLES);
        let (p, _, _) = traj.at_time(theirs * f);
        let theirs_p = p.get(i).copied().unwrap_or(f64::NAN);
        (seg.at(ours * f).p - r.p2).abs() <= P_PRECISION && (theirs_p - r.p2).abs() <= P_PRECISION
    })
}

fn start(r: &Request) -> State {
    State {
        p: r.p1,
        v: r.v1,
        a: r.a1,
        j: 0.0,
    }
}

/// Ruckig's duration for the axes `rs` (position or velocity interface),
/// and the instance that holds its trajectory.
fn ruckig_duration(rs: &[Request], velocity: bool) -> Option<(f64, Reference)> {
    let mut reference = if velocity {
        Reference::velocity(rs.len())
    } else {
        Reference::new(rs.len())
    };
    let t = reference.duration(rs)?;
    Some((t, reference))
}

/// The synchronised duration of design §9: the smallest `T` at or above
/// every axis's minimum that no axis blocks (each pass moves `T` to an
/// interval's end, so at most one pass per axis and one to confirm).
fn synchronised(reach: &[Reachable]) -> f64 {
    let mut t = reach.iter().map(|r| r.minimum).fold(0.0, f64::max);
    for _ in 0..=reach.len() {
        let next = reach.iter().map(|r| r.next_reachable(t)).fold(t, f64::max);
        if next == t {
            break;
        }
        t = next;
    }
    t
}

/// Whether a difference is Ruckig's end-position precision (as in
/// `ruckig_anystate.rs`): the time difference times the speed scale within
/// `p_precision`, or Ruckig's end missing a target beyond round-off.
fn within_precision(rs: &[Request], ours: f64, theirs: f64, traj: &Trajectory) -> bool {
    let (p_end, _, _) = traj.at_time(theirs);
    rs.iter().zip(&p_end).any(|(r, p)| {
        let v_scale =
            r.v1.abs()
                .max(r.v2.abs())
                .max(r.limits.max_velocity())
                .max(r.a1.abs() * r.limits.max_acceleration() / r.limits.max_jerk());
        let motion = (r.p2 - r.p1).abs() + theirs * (r.v1.abs() + r.v2.abs() + r.a1.abs() * theirs);
        let float = 1e-12 * r.p1.abs().max(r.p2.abs());
        (ours - theirs).abs() * v_scale <= P_PRECISION || (p - r.p2).abs() > 1e-9 * motion + float
    })
}

#[derive(Debug, Default)]
struct Tally {
    compared: u64,
    blocked_axes: u64,
    moved_by_block: u64,
    ruckig_errors: u64,
    ruckig_too_long: u64,
    within_precision: u64,
    worst: f64,
    worst_at: Option<Vec<Request>>,
}

/// An in-limit any-state request that is not already at its target.
fn draw(rng: &mut SplitMix) -> Request {
    draw_inside(rng, |r| !(r.p1 == r.p2 && r.v1 == r.v2 && r.a1 == 0.0))
}

#[test]
fn synchronised_durations_equal_ruckigs() {
    let mut rng = SplitMix(seed());
    let mut t = Tally::default();
    let mut off = Vec::new();
    let mut off_at_limit = Vec::new();
    let mut ruckig_at_vmax = Vec::new();
    let mut ruckig_tiny = Vec::new();
    for k in 0..cases() {
        let n = 1 + (k % 7) as usize;
        let rs: Vec<Request> = (0..n).map(|_| draw(&mut rng)).collect();
        let reach: Vec<Reachable> = rs
            .iter()
            .map(|r| {
                reachable_durations(&start(r), r.p2, r.v2, &r.limits, Shape::ConstantJerk)
                    .unwrap_or_else(|e| panic!("{e}: {r:?}"))
            })
            .collect();
        t.blocked_axes += reach.iter().filter(|r| r.blocked.is_some()).count() as u64;
        let ours = synchronised(&reach);
        if ours > reach.iter().map(|r| r.minimum).fold(0.0, f64::max) {
            t.moved_by_block += 1;
        }
        let Some((theirs, reference)) = ruckig_duration(&rs, false) else {
            t.ruckig_errors += 1;
            // Ruckig refuses durations beyond 7.6e3 s
            // (`calculator_target.hpp`: ErrorTrajectoryDuration).
            if ours > MAX_DURATION {
                t.ruckig_too_long += 1;
            }
            continue;
        };
        let rel = (ours - theirs).abs() / theirs.max(f64::MIN_POSITIVE);
        if rel > 1e-9 {
            if within_precision(&rs, ours, theirs, reference.trajectory()) {
                t.within_precision += 1;
                continue;
            }
            if theirs > ours
                && rs.iter().any(at_vmax_pushing_out)
                && ruckig_agrees_without_a1(&rs, ours)
                && rs.iter().all(|r| keeps_limits(r, ours))
            {
                ruckig_at_vmax.push((rel, ours, theirs, rs.clone(), reach.clone()));
                continue;
            }
            // The axes that set the synchronised duration (their minimum
            // is it) moving within Ruckig's p_precision.
            let tiny = rs.iter().zip(&reach).enumerate().any(|(i, (r, q))| {
                q.minimum == ours
                    && motion_within_precision(r, i, ours, theirs, reference.trajectory())
            });
            if theirs > ours && tiny && rs.iter().all(|r| keeps_limits(r, ours)) {
                ruckig_tiny.push((rel, ours, theirs, rs.clone(), reach.clone()));
                continue;
            }
            if rs.iter().any(at_limit) {
                off_at_limit.push((rel, ours, theirs, rs.clone(), reach.clone()));
            } else {
                off.push((rel, ours, theirs, rs.clone(), reach.clone()));
            }
            continue;
        }
        t.compared += 1;
        if rel > t.worst {
            t.worst = rel;
            t.worst_at = Some(rs);
        }
    }
    println!(
        "synchronised (1-7 axes, constant-jerk): {} compared within 1e-9, worst relative {:.3e}; \
         {} axes with a blocked interval, {} requests moved by one; {} Ruckig errors ({} of them \
         longer than Ruckig's 7.6e3 s), {} within \
         Ruckig's p_precision, {} slower in Ruckig from a start at vmax pushing beyond it by \
         less than f64 resolves (Ruckig agreeing with a1 = 0, ours sampled within the limits), \
         {} slower in Ruckig where the deciding axis moves within its p_precision (ours sampled \
         within the limits), {} off with an axis whose boundary speed or start acceleration is exactly at its limit, {} off",
        t.compared,
        t.worst,
        t.blocked_axes,
        t.moved_by_block,
        t.ruckig_errors,
        t.ruckig_too_long,
        t.within_precision,
        ruckig_at_vmax.len(),
        ruckig_tiny.len(),
        off_at_limit.len(),
        off.len()
    );
    for o in ruckig_at_vmax.iter().take(5) {
        println!("  Ruckig slower at vmax: {o:?}");
    }
    for o in ruckig_tiny.iter().take(5) {
        println!("  Ruckig slower within p_precision: {o:?}");
    }
    for o in off.iter().chain(&off_at_limit).take(5) {
        println!("  off: {o:?}");
    }
    assert!(
        off.is_empty(),
        "{} synchronised durations differ",
        off.len()
    );
    // None measured at a limit either since a start on the acceleration
    // plateau counts its (zero-length) ramp's run (design §9); was 1.
    assert!(
        off_at_limit.is_empty(),
        "{} synchronised durations differ at a limit",
        off_at_limit.len()
    );
}

/// A rest-to-rest axis whose constant-jerk minimum is `t`: with amax and
/// vmax out of reach the profile is jerk-limited only, four phases of
/// `t/4` at ±jmax: peak acceleration `jmax·t/4`, peak speed
/// `jmax·(t/4)²`, distance `2·jmax·(t/4)³`.
fn partner(t: f64) -> Request {
    let j = 1.0;
    let q = t / 4.0;
    Request {
        p1: 0.0,
        p2: 2.0 * j * q * q * q,
        v1: 0.0,
        v2: 0.0,
        a1: 0.0,
        limits: Limits::new(4.0 * j * q * q, 2.0 * j * q, j).unwrap(),
    }
}

#[test]
fn blocked_intervals_equal_ruckigs() {
    let mut rng = SplitMix(seed() ^ 0xb10c);
    let (mut with_block, mut inside_ok, mut below_ok, mut errors, mut precision) =
        (0u64, 0u64, 0u64, 0u64, 0u64);
    let mut worst: f64 = 0.0;
    let mut off = Vec::new();
    let mut off_at_limit = Vec::new();
    let mut ruckig_at_vmax = Vec::new();
    let mut drawn = 0u64;
    while with_block < cases() / 10 && drawn < 200 * cases() {
        drawn += 1;
        let r = draw(&mut rng);
        let reach = reachable_durations(&start(&r), r.p2, r.v2, &r.limits, Shape::ConstantJerk)
            .unwrap_or_else(|e| panic!("{e}: {r:?}"));
        let Some((lo, hi)) = reach.blocked else {
            continue;
        };
        // Intervals narrower than the comparison's 1e-9 cannot be seen.
        if hi - lo <= 1e-6 * hi {
            continue;
        }
        with_block += 1;
        for (t_star, want, below) in [
            (lo + (hi - lo) * (0.05 + 0.9 * rng.unit()), hi, false),
            (
                reach.minimum + (lo - reach.minimum) * rng.unit(),
                f64::NAN,
                true,
            ),
        ] {
            if below && lo <= reach.minimum * (1.0 + 1e-6) {
                continue;
            }
            let want = if below { t_star } else { want };
            let b = partner(t_star);
            let axes = [r, b];
            let Some((theirs, reference)) = ruckig_duration(&axes, false) else {
                errors += 1;
                continue;
            };
            let rel = (theirs - want).abs() / want;
            if rel > 1e-9 {
                if within_precision(&axes, want, theirs, reference.trajectory()) {
                    precision += 1;
                } else if theirs > want
                    && at_vmax_pushing_out(&r)
                    && ruckig_agrees_without_a1(&axes, want)
                    && keeps_limits(&r, want)
                {
                    ruckig_at_vmax.push((rel, want, theirs, t_star, reach, r));
                } else if at_limit(&r) {
                    off_at_limit.push((rel, want, theirs, t_star, reach, r));
                } else {
                    off.push((rel, want, theirs, t_star, reach, r));
                }
                continue;
            }
            worst = worst.max(rel);
            if below {
                below_ok += 1;
            } else {
                inside_ok += 1;
            }
        }
    }
    println!(
        "blocked intervals (constant-jerk, 1-D): {with_block} requests with an interval wider \
         than 1e-6 ({drawn} drawn); Ruckig's 2-DoF duration is the interval's end for {inside_ok} \
         partners inside it and the partner's own for {below_ok} below it, worst relative \
         {worst:.3e}; {errors} Ruckig errors, {precision} within Ruckig's p_precision, {} \
         slower in Ruckig from a start at vmax pushing beyond it by less than f64 resolves \
         (Ruckig agreeing with a1 = 0, ours sampled within the limits), {} off with a boundary speed or the start acceleration \
         exactly at its limit (|v1| or |v2| = vmax, |a1| = amax), {} off",
        ruckig_at_vmax.len(),
        off_at_limit.len(),
        off.len()
    );
    for o in ruckig_at_vmax.iter().take(5) {
        println!("  Ruckig slower at vmax: {o:?}");
    }
    for o in off.iter().chain(&off_at_limit).take(5) {
        println!("  off: {o:?}");
    }
    assert!(with_block > 0);
    assert!(off.is_empty(), "{} blocked intervals differ", off.len());
    // At a limit: at most OFF_AT_LIMIT_MEASURED per 100,000 cases, every
    // one printed with v1 = v2 = ±vmax (design §9); was 353 in 20,000
    // before a start on the acceleration plateau counted its ramp's run.
    // Fail above.
    assert!(
        off_at_limit.len() <= (OFF_AT_LIMIT_MEASURED * cases() as usize).div_ceil(100_000),
        "{} blocked intervals differ at a limit",
        off_at_limit.len()
    );
}

#[test]
fn velocity_control_durations_equal_ruckigs() {
    let mut rng = SplitMix(seed() ^ 0x7e1);
    let (mut compared, mut errors, mut precision) = (0u64, 0u64, 0u64);
    let mut worst: f64 = 0.0;
    let mut off = Vec::new();
    let mut below_spacing = Vec::new();
    for k in 0..cases() {
        let mut r = draw(&mut rng);
        if k % 3 == 0 {
            // The stop.
            r.v2 = 0.0;
        }
        let seg = plan_velocity(&start(&r), r.v2, &r.limits, Shape::ConstantJerk)
            .unwrap_or_else(|e| panic!("{e}: {r:?}"));
        if seg.duration() == 0.0 {
            continue;
        }
        let Some((theirs, _)) = ruckig_duration(&[r], true) else {
            errors += 1;
            continue;
        };
        let ours = seg.duration();
        let rel = (ours - theirs).abs() / theirs.max(f64::MIN_POSITIVE);
        if rel > 1e-9 {
            // Ruckig's velocity interface has no position precision; its
            // velocity precision (`v_precision` = 1e-8) times the time
            // scale is the analogue.
            let a_scale = r.limits.max_acceleration().max(r.a1.abs());
            // Ruckig's extra time as a jerk-limited pulse `0 → A → 0`
            // (`velocity_third_step1.cpp`) changes the speed by
            // `jmax·(Δ/2)²` at most: below half f64's spacing at the speeds,
            // it corrects a speed no f64 tells from ours (from v1 = v2 =
            // -vmax with a1 = -6.3e-7 the ramp a1 → 0 moves the speed by
            // a1²/(2·jmax) = 5.2e-15, an ulp of 508 being 1.1e-13: Ruckig
            // adds the pulse back, 2.4e-8 s, we end at v2 in f64).
            let extra = theirs - ours;
            let pulse = r.limits.max_jerk() * (extra / 2.0) * (extra / 2.0);
            if (ours - theirs).abs() * a_scale <= 1e-8 {
                precision += 1;
            } else if extra > 0.0
                && pulse <= half_ulp(r.v1.abs().max(r.v2.abs()))
                && sampled_within(&seg, &r.limits)
            {
                below_spacing.push((rel, ours, theirs, r));
            } else {
                off.push((rel, ours, theirs, r));
            }
            continue;
        }
        compared += 1;
        worst = worst.max(rel);
    }
    println!(
        "velocity control (constant-jerk, 1 of 3 a stop): {compared} compared within 1e-9, worst \
         relative {worst:.3e}; {errors} Ruckig errors, {precision} within Ruckig's v_precision, {} \
         longer in Ruckig by a pulse whose speed change f64 cannot represent at that speed (ours \
         sampled within the limits), {} off",
        below_spacing.len(),
        off.len()
    );
    for o in below_spacing.iter().take(5) {
        println!("  Ruckig's pulse below f64's spacing: {o:?}");
    }
    for o in off.iter().take(5) {
        println!("  off: {o:?}");
    }
    assert!(off.is_empty(), "{} velocity durations differ", off.len());
}
