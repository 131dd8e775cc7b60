//! The one-dimensional segment between two way points (thesis §3.3–3.5,
//! design §4): velocity ramp `v1 → v_peak`, cruise at `v_peak`, velocity ramp
//! `v_peak → v2`; each ramp is 0 to 3 quintics, the cruise one, so at most 7
//! quintics joined at 8 control points, with `a = 0` at both way points.
//!
//! `D < 0` is planned as the mirror image of `|D|` (every coefficient times
//! `σ = −1`). `v2 < v1` needs no special treatment: every shape's velocity
//! ramp is symmetric in time, so building the ramp `v_peak → v2` directly
//! gives the time-reverse of the thesis's swapped `v2 → v1` plan.

use crate::anystate;
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::peak;
use crate::quintic::{Quintic, State};
use crate::ramp::RampKinematics;
use crate::shape::{Shape, ShapeData};
use crate::tolerance::{
    ANYSTATE_DISTANCE_ULPS, ANYSTATE_END_RELATIVE, DISTANCE_RELATIVE, LIMIT_NORMAL_MIN,
    PEAK_RISE_RELATIVE, PIECE_DURATION_RELATIVE, SUBNORMAL_STEP, TINY_HEADROOM_EXPONENT,
    TINY_SCALE_EXPONENT,
};
use libm::{fabs, ilogb, scalbn, sqrt};

/// Most quintics in a segment: the thesis's 3 per velocity ramp and one
/// cruise (7), plus, from any state, a start-jerk release, a brake (ramp and
/// hold, twice for a start beyond both sides of a limit) and the ramp
/// `a1 → 0` before the first velocity ramp (13).
pub const MAX_PIECES: usize = 13;

/// A quintic control point (thesis §2.1): the end conditions shared by two
/// adjacent quintics.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ControlPoint {
    /// Time from the segment's start.
    pub t: f64,
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
}

/// Which limits a segment reaches (the thesis §5.1 cases), named after what
/// they reach.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Case {
    /// `p1 = p2`, `v1 = v2`: nothing to do, a zero-length trajectory.
    Empty,
    /// `v1 = v2 = v_peak`: one linear piece (thesis case 3).
    Linear,
    /// A ramp reaches `amax` and the cruise is at `vmax`.
    ReachesAmaxAndVmax,
    /// Cruises at `vmax`, no ramp reaches `amax`.
    ReachesVmax,
    /// A ramp reaches `amax`, the peak velocity is below `vmax`.
    ReachesAmax,
    /// Neither limit is reached: short, jerk-limited moves.
    ReachesNeither,
    /// The velocity changes sign (beyond the thesis, design §8): a reversal,
    /// or an overshoot of the target and a return to it.
    Reverses,
}

impl Case {
    /// Every case.
    pub const ALL: [Case; 7] = [
        Case::Empty,
        Case::Linear,
        Case::ReachesAmaxAndVmax,
        Case::ReachesVmax,
        Case::ReachesAmax,
        Case::ReachesNeither,
        Case::Reverses,
    ];

    /// A stable name for bindings and files: `empty`, `linear`,
    /// `reaches-amax-and-vmax`, `reaches-vmax`, `reaches-amax`,
    /// `reaches-neither`, `reverses`.
    pub const fn name(self) -> &'static str {
        match self {
            Case::Empty => "empty",
            Case::Linear => "linear",
            Case::ReachesAmaxAndVmax => "reaches-amax-and-vmax",
            Case::ReachesVmax => "reaches-vmax",
            Case::ReachesAmax => "reaches-amax",
            Case::ReachesNeither => "reaches-neither",
            Case::Reverses => "reverses",
        }
    }
}

/// What one quintic of a segment does (thesis §3.1 terms).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Phase {
    /// |a| rises from 0 to the ramp's peak.
    AccelerationRampUp,
    /// Constant acceleration at `amax` (a sustained pulse's cruise).
    AccelerationCruise,
    /// |a| falls from the peak to 0.
    AccelerationRampDown,
    /// Constant velocity.
    #[default]
    VelocityCruise,
    /// Constant jerk `∓jmax` (then a hold at `∓amax`) bringing a start
    /// outside the limits inside them (design §8).
    Brake,
    /// `Smooth` from a start with jerk: the jerk ramps linearly to zero.
    StartJerkRelease,
}

impl Phase {
    /// Every phase.
    pub const ALL: [Phase; 6] = [
        Phase::AccelerationRampUp,
        Phase::AccelerationCruise,
        Phase::AccelerationRampDown,
        Phase::VelocityCruise,
        Phase::Brake,
        Phase::StartJerkRelease,
    ];

    /// `acceleration-ramp-up`, `acceleration-cruise`,
    /// `acceleration-ramp-down`, `velocity-cruise`, `brake`,
    /// `start-jerk-release`.
    pub const fn name(self) -> &'static str {
        match self {
            Phase::Brake => "brake",
            Phase::StartJerkRelease => "start-jerk-release",
            Phase::AccelerationRampUp => "acceleration-ramp-up",
            Phase::AccelerationCruise => "acceleration-cruise",
            Phase::AccelerationRampDown => "acceleration-ramp-down",
            Phase::VelocityCruise => "velocity-cruise",
        }
    }
}

/// A planned segment: up to 7 quintics, evaluated at any time.
///
/// ```
/// use jerkplan::{plan_segment, Limits, Shape};
/// let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
/// let seg = plan_segment(0.0, 3.0, 0.0, 0.0, 0.0, &lim, Shape::ConstantJerk).unwrap();
/// let end = seg.at(seg.duration());
/// assert!((end.p - 3.0).abs() < 1e-12 && end.v.abs() < 1e-12);
/// assert!(seg.control_points().len() <= 8);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pieces: [Quintic; MAX_PIECES],
    kinds: [Phase; MAX_PIECES],
    n_pieces: usize,
    points: [ControlPoint; MAX_PIECES + 1],
    duration: f64,
    v_peak: f64,
    case: Case,
    shape: Shape,
    iterations: u32,
    /// The prescribed duration of a timed plan (design §9), if one.
    requested: Option<f64>,
}

/// Plans the fastest trajectory of `shape`'s family from `(p1, v1, a1)` to
/// `(p2, v2)` at zero end acceleration, under `limits`: the `j1 = 0` case of
/// [`plan_segment_from`].
///
/// Velocities and the acceleration are signed along the axis. Any start is
/// planned: moves that must reverse or overshoot and come back, a target
/// velocity of the other sign, `p1 = p2` with `v1 ≠ 0`. A start outside the
/// limits (`|v1| > vmax`, `|a1| > amax`, or a velocity that will pass
/// `vmax` however fast the acceleration is taken to zero) is first braked
/// into them with constant jerk (the quickest jerk-bounded brake); from then
/// on the limits hold. Requests the thesis's monotone segment plans (`a1 =
/// 0`, no reversal, design §4) are planned exactly as it does.
///
/// ```
/// use jerkplan::{plan_segment, Case, Limits, Shape};
/// // Thesis §5.1 limits (mm, s); 300 mm from rest to rest reaches both limits.
/// let lim = Limits::new(444.5, 2540.0, 79760.0).unwrap();
/// let seg = plan_segment(0.0, 300.0, 0.0, 0.0, 0.0, &lim, Shape::Sine).unwrap();
/// assert_eq!(seg.case(), Case::ReachesAmaxAndVmax);
/// assert!(seg.duration() > 300.0 / 444.5);
/// // Moving away from the target at full speed and accelerating: it
/// // brakes, comes back, and ends exactly at rest on the target.
/// let back = plan_segment(0.0, 10.0, -444.5, 0.0, -1000.0, &lim, Shape::Sine).unwrap();
/// assert_eq!(back.case(), Case::Reverses);
/// assert_eq!(back.at(back.duration()).p, 10.0);
/// ```
pub fn plan_segment(
    p1: f64,
    p2: f64,
    v1: f64,
    v2: f64,
    a1: f64,
    limits: &Limits,
    shape: Shape,
) -> Result<Segment, Error> {
    let start = State {
        p: p1,
        v: v1,
        a: a1,
        j: 0.0,
    };
    plan_segment_from(&start, p2, v2, limits, shape)
}

/// Plans from a full start state `(p, v, a, j)` to `(p2, v2)` at zero end
/// acceleration (design §8). The start jerk matters only to `Smooth`, which
/// stays jerk-continuous: it first releases `j` to zero with a linear jerk
/// ramp at the snap `6·jmax²/(c²·amax)` (`c` = 1.5; the snap of its own
/// full ramp to `amax`). `Sine` and `ConstantJerk` start their first ramp
/// at once (a jerk step within `±jmax`). The design (regimes, roots, the
/// brake) is in the `anystate` module's docs.
///
/// ```
/// use jerkplan::{plan_segment_from, Limits, Shape, State};
/// let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
/// let start = State { p: 0.0, v: 0.5, a: 1.0, j: 4.0 };
/// let seg = plan_segment_from(&start, 0.0, 0.0, &lim, Shape::Smooth).unwrap();
/// let s = seg.at(0.0);
/// assert_eq!((s.p, s.v, s.a, s.j), (0.0, 0.5, 1.0, 4.0));
/// assert_eq!(seg.at(seg.duration()).p, 0.0);
/// ```
pub fn plan_segment_from(
    start: &State,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
) -> Result<Segment, Error> {
    for (value, field) in [
        (start.p, Field::StartPosition),
        (p2, Field::EndPosition),
        (start.v, Field::StartVelocity),
        (v2, Field::EndVelocity),
        (start.a, Field::StartAcceleration),
        (start.j, Field::StartJerk),
    ] {
        if !value.is_finite() {
            return Err(Error::NotFinite { field, value });
        }
    }
    let j1 = if shape == Shape::Smooth { start.j } else { 0.0 };
    if start.a == 0.0 && j1 == 0.0 {
        match monotone(start.p, p2, start.v, v2, limits, shape, false) {
            // What the monotone segment refuses, the any-state planner
            // plans (OutOfRange too: the monotone one gives up on some
            // round-off-level ramps the other does not need); so its
            // `Infeasible` needs no reachable speed.
            Err(
                Error::SpeedAboveLimit { .. }
                | Error::VelocityAwayFromTarget { .. }
                | Error::Infeasible { .. }
                | Error::OutOfRange,
            ) => {}
            other => return other,
        }
    }
    plan_any(start, j1, p2, v2, limits, shape)
}

/// The thesis's monotone segment (design §4): `(p1, v1)` to `(p2, v2)` at zero
/// acceleration at both ends, never reversing; refuses (`Infeasible`,
/// `VelocityAwayFromTarget`, `SpeedAboveLimit` beyond the usable speed) what
/// it cannot do. The path planner's lines use it directly.
pub(crate) fn plan_monotone(
    p1: f64,
    p2: f64,
    v1: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
) -> Result<Segment, Error> {
    monotone(p1, p2, v1, v2, limits, shape, true)
}

/// [`plan_monotone`]; without `reach` an `Infeasible` refusal carries NaN
/// for its `reachable_end_speed` instead of the 64-step bisection that
/// finds it: [`plan_segment_from`] drops that refusal for the any-state
/// plan (~45 instructions a plan, `docs/anystate.md` eighth round).
fn monotone(
    p1: f64,
    p2: f64,
    v1: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    reach: bool,
) -> Result<Segment, Error> {
    let v_usable = shape.usable_max_velocity(limits);
    for (value, field) in [(v1, Field::StartVelocity), (v2, Field::EndVelocity)] {
        if fabs(value) > v_usable {
            return Err(Error::SpeedAboveLimit {
                field,
                value,
                limit: v_usable,
            });
        }
    }
    let d = p2 - p1;
    // Headroom of 2 on the positions: a quintic evaluated within a few ulps
    // of f64::MAX rounds to ±inf (found by `tests/no_panic.rs`: p2 = f64::MIN
    // gave p = -inf just before the end).
    if !d.is_finite() || !(2.0 * fabs(p1).max(fabs(p2))).is_finite() {
        return Err(Error::OutOfRange);
    }
    if d == 0.0 && v1 == v2 {
        return Ok(Segment::empty(p1, v1, shape));
    }
    // Direction of travel σ; with D = 0 the velocities give it (and the
    // request is then infeasible below).
    let sigma = if d > 0.0 || (d == 0.0 && (v1 > 0.0 || v2 > 0.0)) {
        1.0
    } else {
        -1.0
    };
    let (u1, u2) = (sigma * v1, sigma * v2);
    if u1 < 0.0 {
        return Err(Error::VelocityAwayFromTarget {
            field: Field::StartVelocity,
            value: v1,
        });
    }
    if u2 < 0.0 {
        return Err(Error::VelocityAwayFromTarget {
            field: Field::EndVelocity,
            value: v2,
        });
    }
    let data = shape.data();
    let k = kinematics(limits, shape);
    let dist = fabs(d);

    // design §4 feasibility: the direct ramp u1 → u2 must fit in |D|.
    let direct = k.distance(u1, u2);
    // dV_min = amax·T_max (eq. 7) underflowing to 0 (amax and jmax near
    // the subnormals) makes a zero velocity change a full pulse of T_max:
    // every cruise then lost 2·v·T_max and missed p2 (found by `fuzz/`:
    // amax = 5e-324 put the last quintic 7e-5 short of p2).
    // A subnormal usable vmax, amax or jmax has too few significant bits
    // for the relative 1e-9 of design §7 (found by `fuzz/`: amax = 2.7e-317
    // was exceeded by 1.5e-6, vmax = 5.4e-323 by one subnormal step).
    // Headroom of a full mantissa above the subnormals: a limit at
    // MIN_POSITIVE itself was exceeded by 3.6e-8 (its evaluation is
    // subnormal arithmetic).
    let subnormal = |x: f64| !(x >= LIMIT_NORMAL_MIN);
    if !direct.is_finite()
        || !k.t_max.is_finite()
        || !(k.dv_min > 0.0)
        || subnormal(v_usable)
        || subnormal(k.a_max)
        || subnormal(limits.max_jerk())
    {
        return Err(Error::OutOfRange);
    }
    if direct > dist * (1.0 + DISTANCE_RELATIVE) {
        return Err(Error::Infeasible {
            needed_distance: direct,
            distance: dist,
            reachable_end_speed: if reach {
                sigma * reachable_end_speed(&k, u1, u2, dist)
            } else {
                f64::NAN
            },
        });
    }

    // Peak velocity: vmax if both ramps fit, else the exact root of S = D.
    // The two ramps' velocity changes are kept as computed (not as
    // differences of a rounded v_peak: S is steep near v_lo, and a one-ulp
    // error in v_peak could move the end point by far more than round-off).
    let v_lo = u1.max(u2);
    let at_vmax = k.distance(u1, v_usable) + k.distance(v_usable, u2);
    let (v_peak, dv1, dv2, s_peak, iterations) = if at_vmax <= dist {
        (v_usable, v_usable - u1, u2 - v_usable, at_vmax, 0)
    } else if direct >= dist {
        (v_lo, v_lo - u1, u2 - v_lo, direct, 0)
    } else {
        let pk = peak::solve(&k, u1, u2, v_usable, dist, direct);
        let (w_hi, w_lo) = (pk.x * pk.x, pk.x * pk.x + (v_lo - u1.min(u2)));
        if w_hi <= PEAK_RISE_RELATIVE * v_lo {
            // The peak rises above v_lo by less than an ulp of it: no ramp
            // a double can represent (its quintic's coefficients would
            // overflow); cruising at v_lo covers the distance to round-off
            // (found by a 1e-151 line between collinear way points).
            (v_lo, v_lo - u1, u2 - v_lo, direct, pk.iterations)
        } else {
            let (dv1, dv2) = if u1 >= u2 {
                (w_hi, -w_lo)
            } else {
                (w_lo, -w_hi)
            };
            (v_lo + w_hi, dv1, dv2, pk.distance, pk.iterations)
        }
    };
    let mut t_cruise = if v_peak > 0.0 {
        (dist - s_peak).max(0.0) / v_peak
    } else {
        0.0
    };
    // A cruise this short is the root's round-off, not a phase of the
    // motion: dropping it moves the end by that round-off only, which the
    // exact last control point absorbs.
    let t_ramps = k.duration(fabs(dv1)) + k.duration(fabs(dv2));
    if t_cruise <= PIECE_DURATION_RELATIVE * t_ramps {
        t_cruise = 0.0;
    }

    let mut b = Builder {
        seg: Segment::empty(p1, v1, shape),
        data,
        p1,
        sigma,
        t: 0.0,
        x: 0.0,
        u: u1,
        a: 0.0,
        out_of_range: false,
    };
    b.seg.n_pieces = 0;
    let reached_amax_1 = b.velocity_ramp(&k, dv1);
    // The ramp's pieces sum to v_peak up to round-off; the cruise (and the
    // control point before it) run at v_peak exactly, never an ulp above
    // the usable limit.
    b.settle_speed(v_peak);
    b.cruise(t_cruise);
    let reached_amax_2 = b.velocity_ramp(&k, dv2);
    // p1 ≠ p2 (or v1 ≠ v2) with no piece left: every phase's duration
    // underflowed (1e-300 at 1.8e156 per second takes 6e-457 s). Writing
    // the exact end below would then move the start itself (found by
    // `fuzz/`: the first control point became p2).
    //
    // A subnormal piece duration has a few significant bits only: p moves
    // by v·(its round-off), far beyond the end's relative precision (found
    // by `fuzz/`: a cruise of 3.0e-318 s at 1.2e6 per second ended
    // 1.2e-318 from p2, 3e-7 of the distance).
    let subnormal = |q: &Quintic| q.duration > 0.0 && q.duration < f64::MIN_POSITIVE;
    if b.out_of_range || b.seg.n_pieces == 0 || b.seg.pieces().iter().any(subnormal) {
        return Err(Error::OutOfRange);
    }
    let mut seg = b.seg;
    seg.duration = b.t;
    seg.v_peak = sigma * v_peak;
    seg.iterations = iterations;
    // Exact end conditions (design §7): the accumulated template values differ
    // from (p2, v2) by round-off only.
    if let Some(last) = seg.points.get_mut(seg.n_pieces) {
        *last = ControlPoint {
            t: b.t,
            p: p2,
            v: v2,
            a: 0.0,
        };
    }
    let reached_amax = reached_amax_1 || reached_amax_2;
    let reached_vmax = v_peak >= v_usable;
    seg.case = if seg.n_pieces == 1 && u1 == v_peak && u2 == v_peak {
        Case::Linear
    } else {
        match (reached_amax, reached_vmax) {
            (true, true) => Case::ReachesAmaxAndVmax,
            (false, true) => Case::ReachesVmax,
            (true, false) => Case::ReachesAmax,
            (false, false) => Case::ReachesNeither,
        }
    };
    if !seg.is_finite() {
        return Err(Error::OutOfRange);
    }
    Ok(seg)
}

/// The any-state plan (module `anystate`): jerk release (`Smooth`), brake,
/// then the fastest candidate of the regime enumeration, built in the
/// user's units.
fn plan_any(
    start: &State,
    j1: f64,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
) -> Result<Segment, Error> {
    plan_any_inner(
        start,
        j1,
        p2,
        v2,
        limits,
        shape,
        &mut |pr| {
            anystate::solve(pr.data, &pr.request)
                .map(|s| (s, p2))
                .ok_or(Error::OutOfRange)
        },
        true,
    )
}

/// What an any-state solver is given once the start is inside the limits
/// (after the jerk release and the brake of [`plan_any_with`]).
pub(crate) struct Prepared<'a> {
    /// The shape's constants.
    pub data: &'a ShapeData,
    /// The normalised request (module `anystate`).
    pub request: anystate::Request,
    /// Duration of the jerk release and brake before the solver's plan.
    pub t_prefix: f64,
    /// Position where the solver's plan starts.
    pub p_start: f64,
    /// The normalised units: time `a/j` (scaled by `2^scale`, below).
    pub t_u: f64,
    /// The distance unit `a³/j²` before the scale (see [`Prepared::distance`]).
    pub x_u: f64,
    /// The tiny request's scale exponent `k` ([`tiny_scale`], design §8):
    /// the plan is solved in units of time `2^k·a/j`, speed `2^2k·a²/j`
    /// and distance `2^3k·a³/j²`; 0 for every request of order one.
    pub scale: i32,
}

impl Prepared<'_> {
    /// A normalised distance `x` in the user's units: `x·2^3k·a³/j²`, the
    /// scale applied last, so that a distance unit below the subnormals
    /// (`2^3k·a³/j²` rounds to few bits or to 0 for the smallest moves)
    /// never enters the product.
    pub fn distance(&self, x: f64) -> f64 {
        scaled(x * self.x_u, 3 * self.scale)
    }
}

/// `scalbn(x, k)`, without the call for `k = 0` (every request but a tiny
/// one, design §8): `scalbn(x, 0)` is `x` exactly, and the libm call cost
/// ~75 instructions a plan over its six uses (callgrind, `docs/anystate.md`
/// eighth round).
#[inline]
fn scaled(x: f64, k: i32) -> f64 {
    if k == 0 {
        x
    } else {
        scalbn(x, k)
    }
}

/// The exponent `k ≤ 0` that brings a tiny request to order `2^-8` of its
/// limits (design §8, "Tiny requests"), or 0.
///
/// The solver works in units of the acceleration limit (`a/j`, `a²/j`,
/// `a³/j²`), where its polynomials in the request's numbers reach degree
/// six: a request whose scale `σ = max(|d|^(1/3), |v1|^(1/2), |v2|^(1/2),
/// |a1|)` (normalised) is below ~1e-54 underflows there (a move of
/// 1e-315 at limits of 2, or one of 1e-162 from a speed of its own scale,
/// `(D²·jmax)^(1/3)`, was refused `OutOfRange`). Far below every limit only
/// the jerk limit acts, and that problem is invariant under
/// `t → λt, v → λ²v, a → λa, x → λ³x`: so such a request is solved under
/// the tighter limits `λ·amax` and (normalised) `vmax = 1`, with `λ = 2^k`
/// putting `σ/λ` in `[2^-8, 2^-7)` — the limits stay more than 2^7 times
/// beyond anything the plan reaches, so they are not active and the plan
/// is the same one (the time-optimal one for constant jerk), and it keeps
/// the true limits. Powers of two scale every input exactly. A request with
/// `σ ≥ 2^-64`, or one whose normalised speed limit is below `2^18·σ²`
/// (the velocity limit may be active), keeps `k = 0`: every plan of order one is
/// unchanged. Exponents by `ilogb` (to ±1), never by a quotient that could
/// itself underflow (`5e-324/2` rounds to 0). `units` are the (usable)
/// acceleration limit and the speed and distance units `a²/j`, `a³/j²`.
fn tiny_scale(st: &State, p2: f64, v2: f64, v_max: f64, units: [f64; 3]) -> i32 {
    let (d, v1, a1) = (p2 - st.p, st.v, st.a);
    let [a_max, v_u, x_u] = units;
    // Every request of order one leaves here, without the eight `ilogb`s
    // below (~140 instructions a plan, `docs/anystate.md` eighth round),
    // with the same answer: a part `|x| ≥ unit·2^(n·T)` (`T` =
    // `TINY_SCALE_EXPONENT`, `n` its root) has `ilogb(x) − ilogb(unit) ≥
    // n·T`, so its exponent below is at least `T` and so is `σ`'s: `k = 0`.
    // The threshold is a power-of-two multiple of the unit, exact while it
    // is normal (checked; a subnormal or NaN threshold takes the long way).
    let order_one = |x: f64, unit: f64, n: i32| {
        let threshold = unit * pow2(n * TINY_SCALE_EXPONENT);
        threshold >= f64::MIN_POSITIVE && x.is_finite() && fabs(x) >= threshold
    };
    if order_one(d, x_u, 3)
        || order_one(v1, v_u, 2)
        || order_one(v2, v_u, 2)
        || order_one(a1, a_max, 1)
    {
        return 0;
    }
    let log2 = |x: f64| {
        if x != 0.0 && x.is_finite() {
            Some(ilogb(fabs(x)))
        } else {
            None
        }
    };
    let (Some(ev), Some(ea), Some(ex)) = (log2(v_u), log2(a_max), log2(x_u)) else {
        return 0;
    };
    // floor(e / n), rounded up by one: σ's exponent from above.
    let root = |e: i32, n: i32| e.div_euclid(n) + 1;
    let parts = [
        log2(d).map(|e| root(e - ex, 3)),
        log2(v1).map(|e| root(e - ev, 2)),
        log2(v2).map(|e| root(e - ev, 2)),
        log2(a1).map(|e| e - ea + 1),
    ];
    let Some(sigma) = parts.iter().flatten().copied().max() else {
        return 0;
    };
    let Some(vm) = log2(v_max).map(|e| (e - ev).div_euclid(2)) else {
        return 0;
    };
    if sigma >= TINY_SCALE_EXPONENT || vm < sigma + TINY_HEADROOM_EXPONENT + 1 {
        return 0;
    }
    sigma + TINY_HEADROOM_EXPONENT
}

/// `2^e` for a normal exponent (`−1022 ≤ e ≤ 1023`, the only ones
/// [`tiny_scale`] forms), built from its bits; NaN otherwise, which fails
/// every comparison that uses it.
#[inline]
fn pow2(e: i32) -> f64 {
    if !(-1022..=1023).contains(&e) {
        f64::NAN
    } else {
        f64::from_bits(((e + 1023) as u64) << 52)
    }
}

/// A solver for [`plan_any_with`]: the normalised plan to build, and the
/// end position it reaches (the request's `p2`, or, with the position free,
/// where the plan ends).
pub(crate) type Solver<'s> =
    &'s mut dyn FnMut(&Prepared) -> Result<(anystate::Solution, f64), Error>;

/// [`plan_any`] with the normalised plan chosen by `solve` (the timed and
/// velocity planners, design §9): the same validation, release, brake,
/// build and end checks. With the position free, `p2` is the start
/// position (only checked for range) and `solve` says where the plan ends.
pub(crate) fn plan_any_with(
    start: &State,
    j1: f64,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    solve: Solver,
) -> Result<Segment, Error> {
    plan_any_inner(start, j1, p2, v2, limits, shape, solve, false)
}

/// [`plan_any_with`], and with `sine_cruise` the `Sine` start above its
/// usable speed may also keep its speed (the cruise plan of
/// `anystate::top_cruise`, design §8) when that is faster. Only the
/// minimum-time plan takes it: the timed and velocity solvers plan from the
/// braked start (`timed` accounts for the cruise plan's duration itself).
#[allow(clippy::too_many_arguments)]
fn plan_any_inner(
    start: &State,
    j1: f64,
    p2: f64,
    v2: f64,
    limits: &Limits,
    shape: Shape,
    solve: Solver,
    sine_cruise: bool,
) -> Result<Segment, Error> {
    let data = shape.data();
    let c = data.c;
    let j_max = limits.max_jerk();
    let a_max = shape.usable_max_acceleration(limits.max_acceleration());
    // The usable velocity of design §3's compensation covers the sine
    // quintic's overshoot for ramps changing the speed by up to vmax; from
    // any state a pulse may change it by up to 2·vmax (a reversal).
    let v_max = limits.max_velocity()
        - data.overshoot_v * (c * a_max * (a_max / j_max)).min(2.0 * limits.max_velocity());
    if fabs(v2) > limits.max_velocity() {
        return Err(Error::SpeedAboveLimit {
            field: Field::EndVelocity,
            value: v2,
            limit: limits.max_velocity(),
        });
    }
    if !(2.0 * fabs(start.p).max(fabs(p2))).is_finite() || !(p2 - start.p).is_finite() {
        return Err(Error::OutOfRange);
    }
    let mut b = AnyBuilder::new(start, shape);
    // Smooth: release the start jerk at the stated snap (jerk-continuous).
    if j1 != 0.0 {
        let tau = fabs(j1) / anystate::start_snap(limits.max_acceleration(), j_max);
        let st = b.state;
        b.push(
            Phase::StartJerkRelease,
            Quintic::new(
                b.t,
                tau,
                [st.p, st.v, 0.5 * st.a, j1 / 6.0, -j1 / (24.0 * tau), 0.0],
            ),
        );
    }
    // Brake into the limits (design §8), with constant jerk (the quickest):
    // first an acceleration beyond ±amax back to it, then, if the speed the
    // shape's ramp to zero acceleration would end at is beyond ±vmax, the
    // constant-jerk velocity ramp to (±vmax, 0) (Ruckig's velocity brake,
    // `brake.cpp`), or only the ramp to zero acceleration when constant
    // jerk keeps that speed inside.
    // Normalised units (module `anystate`): time a/j, speed a²/j, distance a³/j².
    let t_u = a_max / j_max;
    let v_u = a_max * t_u;
    let x_u = v_u * t_u;
    // The request in units `2^k` times those (`k` of `tiny_scale`, 0 but
    // for tiny requests): each input scaled by its power of two first,
    // exactly, then divided by the unit (the distance's round-off in ulps
    // of the positions; a difference of subnormals is exact). A scaled
    // request's speed limit is 1: tighter than the true one (`tiny_scale`
    // checks), and never reached.
    let request = |st: &State, variant_first: bool, variant_last: bool, k: i32| {
        let pos = fabs(p2).max(fabs(st.p));
        anystate::Request {
            v1: scaled(st.v, -2 * k) / v_u,
            a1: (scaled(st.a, -k) / a_max).clamp(-1.0, 1.0),
            v2: scaled(v2, -2 * k) / v_u,
            d: scaled(p2 - st.p, -3 * k) / x_u,
            d_round: ANYSTATE_DISTANCE_ULPS * scaled(pos, -3 * k) / x_u,
            v_max: if k == 0 { v_max / v_u } else { 1.0 },
            variant_first,
            variant_last,
        }
    };
    let finite = |r: &anystate::Request| {
        [r.v1, r.v2, r.d, r.v_max, t_u, x_u]
            .iter()
            .all(|x| x.is_finite())
    };
    let reach = |s: &State, c: f64| s.v + c * s.a * fabs(s.a) / (2.0 * j_max);
    // Sine above its usable speed but inside the limit (design §8): braking
    // down to the usable speed first can force a reversal that a cruise at
    // the start's speed avoids (a start at vmax with a distance just a
    // cruise long was 2.3e10 times Ruckig's duration). The cruise plan is
    // tried first, every ramp of it the monotone variant quintic, so the
    // speed stays within the start's and the end's.
    let st = b.state;
    let v_lim = limits.max_velocity();
    let r_shape = reach(&st, c);
    let top = if sine_cruise
        && shape == Shape::Sine
        && fabs(st.a) <= a_max
        && (fabs(st.v) > v_max || fabs(r_shape) > v_max)
        && fabs(st.v) <= v_lim
        && fabs(r_shape) <= v_lim
    {
        let req = request(&st, true, true, 0);
        if finite(&req) {
            anystate::top_cruise(&data, &req)
        } else {
            None
        }
    } else {
        None
    };
    // The cruise plan keeps the unbraked start (a copy, made only then).
    let unbraked = top.map(|t| (b, t));
    let st = b.state;
    if fabs(st.a) > a_max {
        let target = if st.a > 0.0 { a_max } else { -a_max };
        b.brake_ramp(target, j_max);
    }
    let st = b.state;
    let r_shape = reach(&st, c);
    // Sine above its usable speed (inside vmax): the solver's plan from the
    // unbraked start with every ramp the zero-end-jerk variant competes with
    // the braked plan (the faster is kept). The variant's acceleration and
    // speed are monotone, so that plan needs no overshoot margin: its speed
    // limit is vmax itself, and it is the shape's algorithm on the variant's
    // data (`m_b` = 0.15). The brake's velocity ramp goes to the usable
    // speed first, and a distance that the direct way to `v2` just fits
    // then took a reversal (v1 = −vmax, a1 = 0.34 amax: 9.1 times Ruckig's
    // duration at jmax/c; v1 = vmax, a1 = −1.9e-6 amax: 10.7 times,
    // `ruckig_anystate`); the brake is constant jerk, quicker than the
    // variant, and where the distance is the brake's own plus a short
    // cruise it is the faster. Only the minimum-time plan, as the cruise
    // plan above: the timed and velocity solvers plan from the braked start
    // (their reachable durations are the braked family's, design §9).
    let needs_brake = fabs(st.v) > v_max || fabs(r_shape) > v_max;
    // Copied only when taken: the builder holds the 1.4 kB `Segment`, and
    // an eager `then_some(b)` copied it on every plan.
    let unbraked_variant = if sine_cruise
        && shape == Shape::Sine
        && needs_brake
        && fabs(st.a) <= a_max
        && fabs(st.v) <= v_lim
        && fabs(r_shape) <= v_lim
    {
        Some(b)
    } else {
        None
    };
    if needs_brake {
        let r_cj = reach(&st, 1.0);
        if fabs(r_cj) <= v_max && fabs(st.v) <= v_max {
            b.brake_ramp(0.0, j_max);
        } else {
            let target = if st.v + r_cj > 0.0 { v_max } else { -v_max };
            b.brake_to_speed(target, a_max, j_max);
        }
    }
    let st = b.state;
    let mut variant_first = shape == Shape::Sine && st.a != 0.0;
    let mut variant_mid = false;
    let mut variant_last = shape == Shape::Sine && fabs(v2) > v_max;
    // A tiny request (design §8, "Tiny requests") is solved in units `2^k`
    // times the limits' (under the tighter limits `2^k·amax` and that speed
    // limit): nothing above braked it, and no Sine cruise plan applies
    // (both need a speed at the limit). The units below are the scaled
    // ones: the pieces are built from them, in the user's units.
    let k = if unbraked.is_none() && unbraked_variant.is_none() {
        tiny_scale(&st, p2, v2, v_max, [a_max, v_u, x_u])
    } else {
        0
    };
    let (a_max, t_u_scaled, v_u) = (scaled(a_max, k), scaled(t_u, k), scaled(v_u, 2 * k));
    // The solver's plan for `req` from the (braked) start `b`, with the
    // shape's constants `data`.
    let mut solve_from = |b: &AnyBuilder, data: &ShapeData, req: anystate::Request| {
        if finite(&req) {
            solve(&Prepared {
                data,
                request: req,
                t_prefix: b.t,
                p_start: b.state.p,
                t_u: t_u_scaled,
                x_u,
                scale: k,
            })
        } else {
            Err(Error::OutOfRange)
        }
    };
    let t_u = t_u_scaled;
    let mut regular = solve_from(&b, &data, request(&st, variant_first, variant_last, k));
    if let Some(free) = unbraked_variant {
        let variant = ShapeData {
            k_up: anystate::VARIANT_K,
            quintic: anystate::VARIANT_QUINTIC,
            overshoot_a: 0.0,
            overshoot_v: 0.0,
            ..data
        };
        let req = anystate::Request {
            v_max: v_lim / v_u,
            ..request(&free.state, true, true, 0)
        };
        let plan = solve_from(&free, &variant, req);
        let faster = match (&plan, &regular) {
            (Ok((f, _)), Ok((r, _))) => {
                free.t + f.plan.duration * t_u < b.t + r.plan.duration * t_u
            }
            (Ok(_), Err(_)) => true,
            _ => false,
        };
        if faster {
            b = free;
            regular = plan;
            (variant_first, variant_mid, variant_last) = (true, true, true);
        }
    }
    // Then the faster of the solver's plan and the cruise plan (the cruise
    // is not always faster: a long part 2 from above the usable speed can
    // lose to braking first).
    let duration = |b: &AnyBuilder, s: &anystate::Solution| b.t + s.plan.duration * t_u;
    let (sol, p2, variant_first, variant_mid, variant_last) = match (unbraked, regular) {
        (Some((ub, t)), Ok((r, _))) if duration(&ub, &t) <= duration(&b, &r) => {
            b = ub;
            (t, p2, true, true, true)
        }
        (Some((ub, t)), Err(_)) => {
            b = ub;
            (t, p2, true, true, true)
        }
        (_, Ok((r, end))) => (r, end, variant_first, variant_mid, variant_last),
        (None, Err(e)) => return Err(e),
    };
    if !p2.is_finite() {
        return Err(Error::OutOfRange);
    }
    let st = b.state;
    let pl = sol.plan;
    let (q_first, _) = anystate::template(shape, variant_first);
    let (q_mid, _) = anystate::template(shape, variant_mid);
    let (q_last, _) = anystate::template(shape, variant_last);
    let a1 = st.a;
    let cont = pl.s1 * a1 > 0.0;
    if pl.dip {
        // The dip family: a1 → a3 → A1 (hold) → 0 at v2 (module `anystate`).
        let a3 = pl.s1 * pl.a3 * a_max;
        let peak = pl.s1 * pl.alpha1 * a_max;
        b.ramp(a1, a3, c, j_max, q_first);
        b.ramp(a3, peak, c, j_max, q_first);
        b.hold(pl.h1 * t_u);
        b.ramp(peak, 0.0, c, j_max, q_first);
    } else if !cont && a1 != 0.0 {
        b.ramp(a1, 0.0, c, j_max, q_first);
    }
    if !pl.dip {
        let peak1 = pl.s1 * pl.alpha1 * a_max;
        b.ramp(
            b.state.a,
            peak1,
            c,
            j_max,
            if cont { q_first } else { q_mid },
        );
        b.hold(pl.h1 * t_u);
        b.ramp(peak1, 0.0, c, j_max, if cont { q_first } else { q_mid });
        b.cruise(pl.t_cruise * t_u, pl.v_p * v_u);
        let peak2 = pl.s2 * pl.alpha2 * a_max;
        b.ramp(0.0, peak2, c, j_max, q_mid);
        b.hold(pl.h2 * t_u);
        b.ramp(peak2, 0.0, c, j_max, q_last);
    }
    if b.out_of_range {
        return Err(Error::OutOfRange);
    }
    // Filled in place: a move out of the builder copied the 1.4 kB segment.
    let seg = &mut b.seg;
    if seg.n_pieces == 0 {
        // No piece: the start is the end, or every piece's duration
        // underflowed and the start cannot move to the end (found by
        // `fuzz/`: p1 = 3.3e-316, p2 = 0 jumped): out of range, not a jump.
        return if start.p == p2 && start.v == v2 && start.a == 0.0 {
            Ok(Segment::empty(p2, v2, shape))
        } else {
            Err(Error::OutOfRange)
        };
    }
    seg.duration = b.t;
    seg.v_peak = pl.v_p * v_u;
    seg.iterations = sol.iterations;
    // The accumulated end must be (p2, v2) to round-off of the motion's
    // scale before the exact values replace it: a plan whose excursion is so
    // large that f64 cannot bring it back to p2 (found by `fuzz/`: a start
    // acceleration 1.6e10 × amax braked over 1.6e10 s travelled 6e37 and
    // missed p2 = −1.3e-13 by as much) is out of range, not a jump.
    // One pass over the pieces and their end points (the folds it replaces
    // cost ~500 instructions a plan): the round-off scales of the end check
    // below, whether the speed changes sign (the last point's speed is `v2`
    // once it is set exactly), and whether a piece's duration is subnormal.
    // The speed scale, the positions before the end and the travel (each
    // piece's larger end speed times its duration) are summed in the order
    // the folds summed them.
    // A subnormal piece duration has too few significant bits for its
    // quintic (its coefficients divide by it) and for the limits (design
    // §7.1), as in the monotone segment: a start acceleration of 4e-310
    // under jmax = 1.3e6 is released in 3e-316 s, and its jerk exceeded
    // jmax by 4.4e-9 (fuzz/regressions/segment/crash-521aa938…). Out of
    // range (`push` keeps no piece of duration ≤ 0).
    let mut v_scale = fabs(v2);
    let mut p_scale = fabs(p2);
    let mut travel = 0.0;
    let (mut forward, mut backward) = (v2 > 0.0, v2 < 0.0);
    let mut subnormal = false;
    for (q, pair) in seg.pieces().iter().zip(seg.points.windows(2)) {
        let [a, e] = pair else { break };
        v_scale = v_scale.max(fabs(a.v));
        p_scale = p_scale.max(fabs(a.p));
        travel += fabs(a.v).max(fabs(e.v)) * q.duration;
        forward |= a.v > 0.0;
        backward |= a.v < 0.0;
        subnormal |= q.duration < f64::MIN_POSITIVE;
    }
    if subnormal {
        return Err(Error::OutOfRange);
    }
    if let Some(e) = seg.points.get(seg.n_pieces) {
        v_scale = v_scale.max(fabs(e.v));
    }
    // Positions below `MIN_POSITIVE` round to an absolute grid
    // (`SUBNORMAL_STEP`, 4 a piece), where the relative bound is below one
    // step (a tiny request's, design §8).
    let scale = p_scale + travel;
    let grid = 4.0 * SUBNORMAL_STEP * seg.n_pieces as f64;
    let joins = fabs(b.state.p - p2) <= ANYSTATE_END_RELATIVE * scale + grid
        && fabs(b.state.v - v2) <= ANYSTATE_END_RELATIVE * v_scale
        && b.v_set <= ANYSTATE_END_RELATIVE * v_scale;
    if !joins {
        return Err(Error::OutOfRange);
    }
    if let Some(last) = seg.points.get_mut(seg.n_pieces) {
        *last = ControlPoint {
            t: b.t,
            p: p2,
            v: v2,
            a: 0.0,
        };
    }
    let reverses = forward && backward;
    let reached_amax = pl.h1 > 0.0 || pl.h2 > 0.0;
    // A timed plan (design §9) may cruise below vmax.
    let reached_vmax = pl.t_cruise > 0.0 && fabs(pl.v_p) >= v_max / v_u;
    seg.case = if reverses {
        Case::Reverses
    } else {
        match (reached_amax, reached_vmax) {
            (true, true) => Case::ReachesAmaxAndVmax,
            (false, true) => Case::ReachesVmax,
            (true, false) => Case::ReachesAmax,
            (false, false) => Case::ReachesNeither,
        }
    };
    // The pieces are finite by `AnyBuilder::push`'s overflow bound (below),
    // which only the control points set afterwards can escape.
    if !seg.points_finite() {
        return Err(Error::OutOfRange);
    }
    Ok(b.seg)
}

/// Accumulates absolute pieces of an any-state plan; each piece's end state
/// is its own quintic evaluated at its end, so p, v, a are continuous by
/// construction.
#[derive(Clone, Copy)]
struct AnyBuilder {
    seg: Segment,
    t: f64,
    state: State,
    out_of_range: bool,
    /// The largest change a cruise made to the speed its previous piece
    /// ended at (NaN once any was NaN).
    v_set: f64,
}

impl AnyBuilder {
    fn new(start: &State, shape: Shape) -> AnyBuilder {
        let mut seg = Segment::empty(start.p, start.v, shape);
        seg.n_pieces = 0;
        if let Some(cp) = seg.points.get_mut(0) {
            cp.a = start.a;
        }
        AnyBuilder {
            seg,
            t: 0.0,
            state: State {
                p: start.p,
                v: start.v,
                a: start.a,
                j: 0.0,
            },
            out_of_range: false,
            v_set: 0.0,
        }
    }

    fn push(&mut self, phase: Phase, q: Quintic) {
        if !(q.duration > 0.0) {
            return;
        }
        // Every evaluation of the piece (Horner's partial sums of p, v, a,
        // j) is bounded by these sums: far below f64::MAX they cannot
        // overflow (an overshoot from 1e156 mm/s travels beyond f64's
        // range, found by `tests/no_panic.rs`). They also prove the piece
        // finite, which the plan's last check relies on
        // (`Segment::points_finite`).
        let h = q.duration;
        // `s_d = Σ_{k ≥ d} 60·|b_k|·h^(k−d)` (k!/(k−d)! ≤ 60 for every
        // derivative d ≤ 3 of a quintic), by Horner from the top: `s_d =
        // 60·|b_d| + h·s_(d+1)`. An infinite 60·|b_k| or duration makes
        // every sum below it infinite or NaN (a zero coefficient times an
        // infinite duration), so the test also proves them finite.
        let [b0, b1, b2, b3, b4, b5] = q.coefficients;
        let s4 = 60.0 * fabs(b4) + h * (60.0 * fabs(b5));
        let s3 = 60.0 * fabs(b3) + h * s4;
        let s2 = 60.0 * fabs(b2) + h * s3;
        let s1 = 60.0 * fabs(b1) + h * s2;
        let s0 = 60.0 * fabs(b0) + h * s1;
        if !([s0, s1, s2, s3].iter().all(|s| *s <= f64::MAX / 8.0)) {
            self.out_of_range = true;
            return;
        }
        let i = self.seg.n_pieces;
        let (Some(piece), Some(kind)) = (self.seg.pieces.get_mut(i), self.seg.kinds.get_mut(i))
        else {
            // Unreachable by construction (MAX_PIECES counts them); refuse
            // rather than panic.
            self.out_of_range = true;
            return;
        };
        *piece = q;
        *kind = phase;
        // The builder never reads the jerk: left out, its Horner sum is
        // not formed (p, v, a are `at_local`'s, bit for bit).
        let State { p, v, a, .. } = q.at_local(q.duration);
        self.t += q.duration;
        self.state = State { p, v, a, j: 0.0 };
        self.seg.n_pieces = i + 1;
        if let Some(pt) = self.seg.points.get_mut(i + 1) {
            *pt = ControlPoint { t: self.t, p, v, a };
        }
    }

    /// The shape's ramp `a → b` (duration `c·|b − a|/jmax`, design §3).
    fn ramp(&mut self, a: f64, b: f64, c: f64, j_max: f64, quintic: [f64; 3]) {
        // Divided first: c·|b − a| of a subnormal start acceleration is a
        // subnormal product (a dozen bits), and the jerk |b − a|/h then
        // missed jmax/c by 2e-4 (fuzz/regressions/segment/crash-004f276e…).
        let h = c * (fabs(b - a) / j_max);
        if !(h > 0.0) {
            return;
        }
        if !h.is_finite() {
            self.out_of_range = true;
            return;
        }
        let st = self.state;
        let phase = if fabs(b) > fabs(a) {
            Phase::AccelerationRampUp
        } else {
            Phase::AccelerationRampDown
        };
        self.push(
            phase,
            anystate::ramp_quintic(self.t, h, st.p, st.v, a, b, quintic),
        );
        // The template ends at b exactly; the quintic's evaluation rounds.
        if self.seg.n_pieces > 0 {
            self.state.a = b;
            if let Some(pt) = self.seg.points.get_mut(self.seg.n_pieces) {
                pt.a = b;
            }
        }
    }

    /// A hold at the current acceleration (`amax` reached).
    fn hold(&mut self, h: f64) {
        let st = self.state;
        self.push(
            Phase::AccelerationCruise,
            Quintic::new(self.t, h, [st.p, st.v, 0.5 * st.a, 0.0, 0.0, 0.0]),
        );
    }

    /// The velocity cruise.
    /// A cruise of `h` at the junction speed `v` (design §9's timed
    /// cruise, velocity control's cruise at `v2`). The ramp before ends at
    /// `v` only to round-off of the speeds it changed by, and over a long
    /// cruise that residue would travel beyond the plan's own round-off (a
    /// stop from `a1 = −7.7e-9` ended at `v = −4.8e-35` and drifted
    /// `8e-34` in 17 s against positions of `4e-29`): the speed is set to
    /// `v` at the junction, as `brake_ramp` sets its acceleration.
    fn cruise(&mut self, h: f64, v: f64) {
        if !(h > 0.0) {
            return;
        }
        // Not at the start itself, which is kept exactly.
        if self.seg.n_pieces > 0 {
            let dv = fabs(self.state.v - v);
            if dv > self.v_set || dv.is_nan() {
                self.v_set = dv;
            }
            self.state.v = v;
            if let Some(pt) = self.seg.points.get_mut(self.seg.n_pieces) {
                pt.v = v;
            }
        }
        let st = self.state;
        self.push(
            Phase::VelocityCruise,
            Quintic::new(self.t, h, [st.p, st.v, 0.0, 0.0, 0.0, 0.0]),
        );
    }

    /// A constant-jerk brake piece taking the acceleration to `target`.
    fn brake_ramp(&mut self, target: f64, j_max: f64) {
        let st = self.state;
        let h = fabs(target - st.a) / j_max;
        let jerk = if target > st.a { j_max } else { -j_max };
        self.push(
            Phase::Brake,
            Quintic::new(self.t, h, [st.p, st.v, 0.5 * st.a, jerk / 6.0, 0.0, 0.0]),
        );
        if self.seg.n_pieces > 0 {
            self.state.a = target;
            if let Some(pt) = self.seg.points.get_mut(self.seg.n_pieces) {
                pt.a = target;
            }
        }
    }

    /// The constant-jerk velocity ramp from the current state to
    /// `(v_target, 0)`: the acceleration goes to the peak `A` (the speed
    /// change fixes it, design §3 with `c = 1` from a moving start: `v_target −
    /// v = (A² − a²/2)/jmax` continuing, `A²/jmax` after `a → 0`), holds at
    /// `amax` if that is reached, and returns to zero.
    fn brake_to_speed(&mut self, v_target: f64, a_max: f64, j_max: f64) {
        let st = self.state;
        let r_cj = st.v + st.a * fabs(st.a) / (2.0 * j_max);
        let sg = if v_target >= r_cj { 1.0 } else { -1.0 };
        let dv = sg * (v_target - r_cj);
        // Continuing (a of the sign sg) or after a → 0.
        let a0 = if sg * st.a > 0.0 { fabs(st.a) } else { 0.0 };
        if a0 == 0.0 && st.a != 0.0 {
            self.brake_ramp(0.0, j_max);
        }
        // dv = (A² − a0²)/jmax (from r_cj, the reach of a0 counted in it).
        let peak = sqrt(dv * j_max + a0 * a0).min(a_max);
        let hold = (dv - (peak * peak - a0 * a0) / j_max).max(0.0) / peak.max(f64::MIN_POSITIVE);
        self.brake_ramp(sg * peak, j_max);
        let st = self.state;
        self.push(
            Phase::Brake,
            Quintic::new(self.t, hold, [st.p, st.v, 0.5 * st.a, 0.0, 0.0, 0.0]),
        );
        self.brake_ramp(0.0, j_max);
    }
}

/// For an infeasible request: the largest end speed reachable when speeding
/// up, or the lowest reached by slowing continuously when slowing down
/// (the ramp distance is not monotone in the end speed there), by bisection
/// on `dist(u1 → v) ≤ dist` (64 halvings).
fn reachable_end_speed(k: &RampKinematics, u1: f64, u2: f64, dist: f64) -> f64 {
    // ok = u1 always fits (zero distance).
    bisect_end_speed(k, u1, u1, u2, dist)
}

/// The end speed between `ok` and `bad` where the direct ramp from `v0`
/// stops fitting in `length`, by bisection (at most 64 halvings, bounded
/// work). Invariant: `dist(v0 → ok) ≤ length < dist(v0 → bad)`; returns
/// the fitting side.
fn bisect_end_speed(k: &RampKinematics, v0: f64, mut ok: f64, mut bad: f64, length: f64) -> f64 {
    for _ in 0..64 {
        let mid = 0.5 * (ok + bad);
        if mid == ok || mid == bad {
            break;
        }
        if k.distance(v0, mid) <= length {
            ok = mid;
        } else {
            bad = mid;
        }
    }
    ok
}

/// The ramp kinematics `shape` plans with under `limits` (its usable
/// acceleration, design §3 compensation).
fn kinematics(limits: &Limits, shape: Shape) -> RampKinematics {
    RampKinematics::new(
        shape.data().c,
        shape.usable_max_acceleration(limits.max_acceleration()),
        limits.max_jerk(),
    )
}

/// The ramp kinematics `shape` plans with under `limits`, for the path
/// planner's tests of the direct ramp between two speeds (design §3:
/// distance `(va + vb)/2 · duration`): what a corner's line must have room
/// for to reach a blend's speed.
pub(crate) fn ramp_kinematics(limits: &Limits, shape: Shape) -> RampKinematics {
    kinematics(limits, shape)
}

/// The duration [`plan_monotone`] gives a line of `length ≥ 0` from speed
/// `u1 ≥ 0` to `u2 ≥ 0`, without building its profile (the same peak
/// velocity, design §4: `vmax` if both ramps fit, else the root of `S = D`
/// by [`peak::solve`]; a cruise at the peak for the rest): the path
/// planner's per-corner costing (issue 10) needs only durations, and the
/// pieces are most of a plan's cost. `f64::INFINITY` where
/// [`plan_monotone`] would refuse (a speed above the usable limit, a ramp
/// that does not fit). Agrees with the planned segment's duration to
/// round-off (the segment sums its pieces).
pub(crate) fn monotone_duration(
    length: f64,
    u1: f64,
    u2: f64,
    limits: &Limits,
    shape: Shape,
) -> f64 {
    let v_usable = shape.usable_max_velocity(limits);
    if !(length >= 0.0 && length.is_finite() && u1 >= 0.0 && u2 >= 0.0)
        || u1 > v_usable
        || u2 > v_usable
    {
        return f64::INFINITY;
    }
    let k = kinematics(limits, shape);
    let direct = k.distance(u1, u2);
    if !(direct <= length * (1.0 + DISTANCE_RELATIVE)) || !(k.dv_min > 0.0) {
        return f64::INFINITY;
    }
    let v_lo = u1.max(u2);
    let at_vmax = k.distance(u1, v_usable) + k.distance(v_usable, u2);
    let (v_peak, w1, w2, s_peak) = if at_vmax <= length {
        (v_usable, v_usable - u1, v_usable - u2, at_vmax)
    } else if direct >= length {
        (v_lo, v_lo - u1, v_lo - u2, direct)
    } else {
        let pk = peak::solve(&k, u1, u2, v_usable, length, direct);
        let (w_hi, w_lo) = (pk.x * pk.x, pk.x * pk.x + (v_lo - u1.min(u2)));
        let (w1, w2) = if u1 >= u2 { (w_hi, w_lo) } else { (w_lo, w_hi) };
        (v_lo + w_hi, w1, w2, pk.distance)
    };
    let t_cruise = if v_peak > 0.0 {
        (length - s_peak).max(0.0) / v_peak
    } else {
        0.0
    };
    k.duration(w1) + k.duration(w2) + t_cruise
}

/// The highest speed `v ∈ [w, cap]` whose direct ramp to (or from) `w`
/// fits in `length` under `limits` and `shape`: the feasibility test the
/// path planner's look-ahead passes use (design §5). The ramp distance is
/// symmetric in its two speeds, so one function serves both passes.
pub(crate) fn max_speed_within(
    limits: &Limits,
    shape: Shape,
    w: f64,
    cap: f64,
    length: f64,
) -> f64 {
    let k = kinematics(limits, shape);
    // The segment planner accepts a direct ramp within DISTANCE_RELATIVE of
    // the length (round-off of the geometry): so does this test.
    if cap <= w || k.distance(w, cap) <= length * (1.0 + DISTANCE_RELATIVE) {
        cap.max(w)
    } else {
        reachable_end_speed(&k, w, cap, length)
    }
}

/// For a path that starts moving at `v0` (the stream's re-plan): the
/// highest end speed `≤ target` reachable by a direct ramp within `length`.
/// Speeding up: the usual bound. Slowing down: the ramp distance is not
/// monotone in the end speed (a pulse's duration grows like the square root
/// of the change, design §4), so slowing to `target` may not fit although
/// stopping does; then the feasible end speeds next to rest form an
/// interval `[0, s*]`, and `s*` is found by bisection (64 halvings). If not
/// even stopping fits, `target` is returned (the segment planner then
/// reports the request as infeasible).
pub(crate) fn reachable_speed_towards(
    limits: &Limits,
    shape: Shape,
    v0: f64,
    target: f64,
    length: f64,
) -> f64 {
    if target >= v0 {
        return max_speed_within(limits, shape, v0, target, length);
    }
    let k = kinematics(limits, shape);
    let length_ok = length * (1.0 + DISTANCE_RELATIVE);
    if k.distance(v0, target) <= length_ok || k.distance(v0, 0.0) > length_ok {
        return target;
    }
    // Stopping fits, `target` does not: the boundary of [0, s*].
    bisect_end_speed(&k, v0, 0.0, target, length_ok)
}

/// The quickest stop of `shape` from speed `v ≥ 0` and acceleration `a`
/// (both along the motion, inside the limits): `(distance, duration)`.
///
/// At `a = 0` it is the thesis's velocity ramp `v → 0` (design §2–§3, the
/// monotone segment's own kinematics, so a stop planned there fits
/// exactly). Otherwise it is the any-state planner's part 1 to rest
/// (module `anystate`: the ramp `a → A → 0`, held at `amax` when it
/// saturates; a ramp `a → b` lasts `c·|b − a|/jmax` and changes the speed
/// by `(a + b)/2·T`), built with the same usable acceleration and sine
/// variant as [`plan_segment`], which therefore plans this very profile
/// for the target `(p + distance, 0)`. For `constant-jerk` it is the
/// time-optimal stop (Ruckig's velocity interface to `(0, 0)`).
pub(crate) fn stop_distance_from(limits: &Limits, shape: Shape, v: f64, a: f64) -> (f64, f64) {
    if a == 0.0 {
        let k = kinematics(limits, shape);
        return (k.distance(v, 0.0), k.duration(fabs(v)));
    }
    let data = shape.data();
    let j_max = limits.max_jerk();
    let a_max = shape.usable_max_acceleration(limits.max_acceleration());
    // The normalised units of `plan_any`: time a/j, speed a²/j, distance a³/j².
    let t_u = a_max / j_max;
    let v_u = a_max * t_u;
    let x_u = v_u * t_u;
    let variant_first = shape == Shape::Sine;
    let (x, t) =
        anystate::quickest_stop(&data, v / v_u, (a / a_max).clamp(-1.0, 1.0), variant_first);
    (x * x_u, t * t_u)
}

/// Accumulates pieces in distance coordinates `x` along the direction `σ`.
struct Builder {
    seg: Segment,
    data: ShapeData,
    p1: f64,
    sigma: f64,
    /// Time, distance, speed and acceleration along σ at the current end.
    t: f64,
    x: f64,
    u: f64,
    a: f64,
    out_of_range: bool,
}

impl Builder {
    /// Appends a piece whose local coefficients along σ are `c` (b1 = u and
    /// b0 from `x` are added here), and advances the template state.
    fn push(&mut self, phase: Phase, h: f64, c: [f64; 4], dx: f64, du: f64, a_end: f64) {
        let s = self.sigma;
        let i = self.seg.n_pieces;
        let Some(piece) = self.seg.pieces.get_mut(i) else {
            // Unreachable by construction (≤ 3 + 1 + 3 pieces); refuse
            // rather than panic.
            self.out_of_range = true;
            return;
        };
        *piece = Quintic::new(
            self.t,
            h,
            [
                self.p1 + s * self.x,
                s * self.u,
                s * c[0],
                s * c[1],
                s * c[2],
                s * c[3],
            ],
        );
        self.t += h;
        self.x += dx;
        self.u += du;
        self.a = a_end;
        if let Some(k) = self.seg.kinds.get_mut(i) {
            *k = phase;
        }
        self.seg.n_pieces = i + 1;
        if let Some(pt) = self.seg.points.get_mut(i + 1) {
            *pt = ControlPoint {
                t: self.t,
                p: self.p1 + s * self.x,
                v: s * self.u,
                a: s * self.a,
            };
        }
    }

    /// The velocity ramp by `dv` from the current speed (≤ 3 quintics);
    /// returns whether it
    /// reaches the acceleration limit.
    fn velocity_ramp(&mut self, k: &RampKinematics, dv: f64) -> bool {
        if dv == 0.0 {
            return false;
        }
        let pulse = k.pulse(fabs(dv));
        let h = pulse.t_ramp;
        if !(h > 0.0) || !h.is_finite() {
            // The velocity changes but the ramp time underflows: the
            // numbers are out of f64's range for this request.
            self.out_of_range = true;
            return false;
        }
        let acc = if dv > 0.0 {
            pulse.a_peak
        } else {
            -pulse.a_peak
        };
        let [c3, c4, c5] = self.data.quintic;
        // Divided by h one at a time: h³ is subnormal (a dozen significant
        // bits) for h below 2.8e-103 although every b is a normal number
        // (found by `fuzz/`: a 2.2e-308 move under jmax = 1e12 broke the
        // jerk limit by 8.9e-5). No intermediate is smaller than acc·c or
        // the result, so this never loses more than the old h·h·h.
        let b = [acc * c3 / h, acc * c4 / h / h, acc * c5 / h / h / h];
        // A coefficient the shape needs (c ≠ 0) must be a normal f64: with
        // h³ overflowing, or acc/h³ underflowing, b4 and b5 became 0 and the
        // quintic no longer joined its control points (found by
        // `tests/no_panic.rs`: jmax = 1.2e-190, D = 1.8e308 gave v < 0).
        let lost = |b: f64, c: f64| c != 0.0 && !(fabs(b) >= f64::MIN_POSITIVE);
        if lost(b[0], c3) || lost(b[1], c4) || lost(b[2], c5) {
            self.out_of_range = true;
            return false;
        }
        let k_up = self.data.k_up;
        let u = self.u;
        // Ramp up 0 → acc (module docs of `shape`).
        self.push(
            Phase::AccelerationRampUp,
            h,
            [0.0, b[0], b[1], b[2]],
            u * h + k_up * acc * h * h,
            0.5 * acc * h,
            acc,
        );
        if pulse.t_cruise > 0.0 {
            let tc = pulse.t_cruise;
            let u = self.u;
            self.push(
                Phase::AccelerationCruise,
                tc,
                [0.5 * acc, 0.0, 0.0, 0.0],
                u * tc + 0.5 * acc * tc * tc,
                acc * tc,
                acc,
            );
        }
        // Ramp down acc → 0: the time-mirror of the ramp up (design §3).
        let u = self.u;
        self.push(
            Phase::AccelerationRampDown,
            h,
            [0.5 * acc, -b[0], -b[1], -b[2]],
            u * h + (0.5 - k_up) * acc * h * h,
            0.5 * acc * h,
            0.0,
        );
        pulse.t_cruise > 0.0 || pulse.a_peak >= k.a_max
    }

    /// Replaces the accumulated speed by its exact value `u` (along σ) at
    /// the current end, where the acceleration is zero.
    fn settle_speed(&mut self, u: f64) {
        self.u = u;
        if let Some(cp) = self.seg.points.get_mut(self.seg.n_pieces) {
            cp.v = self.sigma * u;
        }
    }

    /// The velocity cruise (one linear piece), if it has a length.
    fn cruise(&mut self, tc: f64) {
        if tc > 0.0 {
            let u = self.u;
            self.push(Phase::VelocityCruise, tc, [0.0; 4], u * tc, 0.0, 0.0);
        }
    }
}

impl Segment {
    /// Pieces of constant jerk from `(p, v, a)`, `(jerk, duration)` each
    /// (at most [`MAX_PIECES`]; none: at rest at `p`): the axis of a tube
    /// corner of turning acceleration (design §14), built by its planner,
    /// which keeps its limits. Its control points hold the accelerations
    /// (the end one not zero).
    pub(crate) fn cubics(p: f64, v: f64, a: f64, legs: &[(f64, f64)], shape: Shape) -> Segment {
        let mut seg = Segment::empty(p, v, shape);
        if let Some(first) = seg.points.first_mut() {
            first.a = a;
        }
        let (mut t, mut state) = (0.0, State { p, v, a, j: 0.0 });
        let mut k = 0;
        for &(j, d) in legs.iter().take(MAX_PIECES) {
            let q = Quintic::new(t, d, [state.p, state.v, 0.5 * state.a, j / 6.0, 0.0, 0.0]);
            state = q.at_local(d);
            t += d;
            if let (Some(slot), Some(kind), Some(cp)) = (
                seg.pieces.get_mut(k),
                seg.kinds.get_mut(k),
                seg.points.get_mut(k + 1),
            ) {
                *slot = q;
                *kind = if q.coefficients[2] * j < 0.0 {
                    Phase::AccelerationRampDown
                } else {
                    Phase::AccelerationRampUp
                };
                *cp = ControlPoint {
                    t,
                    p: state.p,
                    v: state.v,
                    a: state.a,
                };
            }
            seg.v_peak = seg.v_peak.max(fabs(state.v));
            k += 1;
        }
        if k > 0 {
            seg.n_pieces = k;
            seg.duration = t;
            seg.case = Case::ReachesNeither;
        }
        seg
    }

    /// A profile with an acceleration at both ends (design §14, a tube
    /// line between two corners that hand acceleration on): `forward`
    /// (from the start to a speed at zero acceleration), then a cruise of
    /// `cruise` seconds at its end speed, then `back` read backwards and
    /// mirrored to end at `end`: `back` is planned from the end state with
    /// positions measured back from `end` (`y = end − x`, its velocity the
    /// same, its acceleration negated), so at `t` past the cruise the
    /// profile is `end − y(T_b − t)`. `None` if the pieces do not fit.
    pub(crate) fn joined(
        forward: &Segment,
        cruise: f64,
        back: &Segment,
        end: f64,
    ) -> Option<Segment> {
        let count = forward.n_pieces + usize::from(cruise > 0.0) + back.n_pieces;
        if count > MAX_PIECES || forward.n_pieces == 0 || back.n_pieces == 0 {
            return None;
        }
        let mut seg = *forward;
        let mut t = forward.duration;
        let at_end = forward.control_points().last().copied()?;
        let mut k = forward.n_pieces;
        let push = |seg: &mut Segment, q: Quintic, kind: Phase, k: &mut usize| {
            let e = q.at_local(q.duration);
            if let (Some(p), Some(slot), Some(cp)) = (
                seg.pieces.get_mut(*k),
                seg.kinds.get_mut(*k),
                seg.points.get_mut(*k + 1),
            ) {
                *p = q;
                *slot = kind;
                *cp = ControlPoint {
                    t: q.t0 + q.duration,
                    p: e.p,
                    v: e.v,
                    a: e.a,
                };
            }
            *k += 1;
        };
        if cruise > 0.0 {
            let q = Quintic::new(t, cruise, [at_end.p, at_end.v, 0.0, 0.0, 0.0, 0.0]);
            push(&mut seg, q, Phase::VelocityCruise, &mut k);
            t += cruise;
        }
        // `back`'s pieces in reverse order, each `end − q(d − ρ)`: the
        // coefficients of `q(d − ρ)` are `(−1)^n` times those of `q(d + ρ)`
        // (`taylor_shift`).
        for (q, kind) in back.pieces().iter().rev().zip(back.phases().iter().rev()) {
            let d = q.duration;
            let mut c = taylor_shift(&q.coefficients, d);
            for (n, cn) in c.iter_mut().enumerate() {
                if n % 2 == 0 {
                    *cn = -*cn;
                }
            }
            if let Some(c0) = c.first_mut() {
                *c0 += end;
            }
            push(&mut seg, Quintic::new(t, d, c), *kind, &mut k);
            t += d;
        }
        // The end exactly: at `end`, `back`'s start speed, its
        // acceleration negated.
        let b0 = back.control_points().first().copied()?;
        if let Some(cp) = seg.points.get_mut(k) {
            *cp = ControlPoint {
                t,
                p: end,
                v: b0.v,
                a: -b0.a,
            };
        }
        seg.n_pieces = k;
        seg.duration = t;
        seg.v_peak = at_end.v;
        seg.case = Case::ReachesNeither;
        seg.requested = None;
        Some(seg)
    }

    /// The zero-length trajectory at `p` with velocity `v`: one piece of
    /// zero duration, two equal control points.
    fn empty(p: f64, v: f64, shape: Shape) -> Segment {
        let cp = ControlPoint {
            t: 0.0,
            p,
            v,
            a: 0.0,
        };
        let mut points = [cp; MAX_PIECES + 1];
        points[1] = cp;
        Segment {
            pieces: [Quintic::new(0.0, 0.0, [p, v, 0.0, 0.0, 0.0, 0.0]); MAX_PIECES],
            kinds: [Phase::VelocityCruise; MAX_PIECES],
            n_pieces: 1,
            points,
            duration: 0.0,
            v_peak: v,
            case: Case::Empty,
            shape,
            iterations: 0,
            requested: None,
        }
    }

    /// Marks a timed plan (design §9): the duration it was asked for, and
    /// the one it ends at (reached to round-off by the planner, then made
    /// exact). The difference goes to the velocity cruise (if it is less
    /// than half of it), and the later pieces start that much later: at the
    /// cruise speed it covers no more than the plan's distance round-off
    /// (see the `timed` module). Otherwise the plan is one of the family
    /// whose duration is within
    /// `TIMED_DURATION_RELATIVE` of the duration: only the end time moves
    /// (the last piece, evaluated up to that much past its end, stays
    /// within round-off of the end state, which is exact from then on).
    pub(crate) fn set_timed(&mut self, requested: f64, duration: f64) {
        self.requested = Some(requested);
        let delta = duration - self.duration;
        if self.n_pieces == 0 || !(duration > 0.0) || delta == 0.0 {
            return;
        }
        let n = self.n_pieces;
        let cruise = self
            .pieces()
            .iter()
            .zip(self.phases())
            .enumerate()
            .filter(|(_, (_, k))| **k == Phase::VelocityCruise)
            .max_by(|a, b| a.1 .0.duration.total_cmp(&b.1 .0.duration))
            .filter(|(_, (q, _))| q.duration + delta > 0.5 * q.duration)
            .map(|(i, _)| i);
        if let Some(c) = cruise {
            for (i, q) in self.pieces.iter_mut().enumerate().take(n) {
                if i == c {
                    q.duration += delta;
                } else if i > c {
                    q.t0 += delta;
                }
            }
            for cp in self.points.iter_mut().take(n + 1).skip(c + 1) {
                cp.t += delta;
            }
        }
        if let Some(cp) = self.points.get_mut(n) {
            cp.t = duration;
        }
        self.duration = duration;
    }

    /// The prescribed duration this plan was asked for
    /// ([`crate::plan_segment_timed`], [`crate::plan_velocity_timed`]), or
    /// `None` for a time-optimal plan. The plan's [`Segment::duration`] is
    /// that value exactly, or, where the shape cannot end then (a blocked
    /// interval, design §9), the next duration it can end at
    /// ([`crate::timed::Reachable::next_reachable`]).
    ///
    /// ```
    /// use jerkplan::{plan_segment_timed, Limits, Shape, State};
    /// let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
    /// let start = State::default();
    /// let seg = plan_segment_timed(&start, 1.0, 0.0, &lim, Shape::ConstantJerk, 5.0).unwrap();
    /// assert_eq!(seg.requested_duration(), Some(5.0));
    /// assert_eq!(seg.duration(), 5.0);
    /// assert!(!seg.duration_moved());
    /// ```
    pub fn requested_duration(&self) -> Option<f64> {
        self.requested
    }

    /// Whether a timed plan ends later than it was asked to (its prescribed
    /// duration is blocked, design §9); `false` for a time-optimal plan.
    pub fn duration_moved(&self) -> bool {
        self.requested.is_some_and(|t| self.duration != t)
    }

    /// [`Segment::is_finite`] of the duration and the control points only:
    /// for pieces that passed `AnyBuilder::push`'s overflow bound, whose
    /// sums of `60·|b_k|·h^(k−d)` (the largest multiple `Quintic::at_local`
    /// forms, times a power of the duration) are finite only if every
    /// `b_k`, every `60·b_k` and the duration are (a zero coefficient times
    /// an infinite duration is NaN).
    fn points_finite(&self) -> bool {
        let mut zero = self.duration * 0.0;
        for c in self.control_points() {
            zero += c.t * 0.0 + c.p * 0.0 + c.v * 0.0 + c.a * 0.0;
        }
        zero == 0.0
    }

    fn is_finite(&self) -> bool {
        // The derivative coefficients too, not only b0..b5: a jerk limit near
        // f64::MAX gives a finite b3 whose jerk 6·b3 overflows to ±inf
        // (found by `tests/no_panic.rs`). 2·b2, 6·b3, 24·b4, 60·b5 are the
        // largest multiples `Quintic::at_local` forms.
        // Branch-free: x·0 is 0 for a finite x and NaN for ±inf or NaN, so
        // the sum of them all is 0 exactly when every one is finite (a
        // finite multiple implies a finite coefficient).
        let mut zero = self.duration * 0.0;
        for q in self.pieces() {
            let [b0, b1, b2, b3, b4, b5] = q.coefficients;
            zero += q.duration * 0.0
                + b0 * 0.0
                + b1 * 0.0
                + (2.0 * b2) * 0.0
                + (6.0 * b3) * 0.0
                + (24.0 * b4) * 0.0
                + (60.0 * b5) * 0.0;
        }
        for c in self.control_points() {
            zero += c.t * 0.0 + c.p * 0.0 + c.v * 0.0 + c.a * 0.0;
        }
        zero == 0.0
    }

    /// Total duration `T`.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The quintics, in time order (1 to 7).
    pub fn pieces(&self) -> &[Quintic] {
        self.pieces.get(..self.n_pieces).unwrap_or(&[])
    }

    /// What each quintic does (thesis §3.1 terms), in the order of
    /// [`Segment::pieces`].
    pub fn phases(&self) -> &[Phase] {
        self.kinds.get(..self.n_pieces).unwrap_or(&[])
    }

    /// The control points `(t, p, v, a)`, 2 to 8 of them; the first and the
    /// last are the way points exactly.
    pub fn control_points(&self) -> &[ControlPoint] {
        self.points.get(..=self.n_pieces).unwrap_or(&[])
    }

    /// The peak velocity (signed), exact root of `S(v) = D` (design §4).
    pub fn peak_velocity(&self) -> f64 {
        self.v_peak
    }

    /// The same motion run `lambda` (≥ 1, finite) times slower: every
    /// velocity divides by λ, acceleration by λ², jerk by λ³, so the limits
    /// still hold. `None` for λ < 1 or non-finite λ.
    ///
    /// ```
    /// use jerkplan::{plan_segment, Limits, Shape};
    /// let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
    /// let seg = plan_segment(0.0, 1.0, 0.0, 0.0, 0.0, &lim, Shape::Smooth).unwrap();
    /// let slow = seg.time_scaled(2.0).unwrap();
    /// assert_eq!(slow.duration(), 2.0 * seg.duration());
    /// assert_eq!(slow.at(slow.duration() / 2.0).p, seg.at(seg.duration() / 2.0).p);
    /// ```
    pub fn time_scaled(&self, lambda: f64) -> Option<Segment> {
        if !(lambda >= 1.0) || !lambda.is_finite() {
            return None;
        }
        let mut s = *self;
        for q in s.pieces.iter_mut() {
            q.t0 *= lambda;
            q.duration *= lambda;
            let mut f = 1.0;
            for c in q.coefficients.iter_mut() {
                *c /= f;
                f *= lambda;
            }
        }
        for c in s.points.iter_mut() {
            c.t *= lambda;
            c.v /= lambda;
            c.a /= lambda * lambda;
        }
        s.duration *= lambda;
        s.v_peak /= lambda;
        s.requested = s.requested.map(|t| t * lambda);
        Some(s)
    }

    /// Which limits the segment reaches.
    pub fn case(&self) -> Case {
        self.case
    }

    /// The shape it was planned with.
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// Iterations the peak-velocity solve took (0 when not needed).
    pub fn solver_iterations(&self) -> u32 {
        self.iterations
    }

    /// Index of the piece that holds time `t ∈ [0, T]` (the later one at a
    /// control point).
    pub(crate) fn piece_index(&self, t: f64) -> usize {
        let pieces = self.pieces();
        let mut i = pieces.len().saturating_sub(1);
        while i > 0 && pieces.get(i).is_some_and(|q| t < q.t0) {
            i -= 1;
        }
        i
    }

    /// The state at time `t` from the segment's start. Outside `[0, T]` the
    /// time is clamped: the start state (its acceleration included) or the
    /// end way point (zero acceleration), with zero jerk. A NaN time is taken as 0.
    ///
    /// ```
    /// use jerkplan::{plan_segment, Limits, Shape};
    /// let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
    /// let seg = plan_segment(0.0, 1.0, 0.0, 0.0, 0.0, &lim, Shape::Smooth).unwrap();
    /// assert_eq!(seg.at(-5.0).p, 0.0);
    /// assert_eq!(seg.at(1e9).p, 1.0);
    /// ```
    pub fn at(&self, t: f64) -> State {
        self.at_piece(t, self.piece_index(t))
    }

    /// `at` with a known piece index (the sampler's hint).
    pub(crate) fn at_piece(&self, t: f64, i: usize) -> State {
        let pts = self.control_points();
        if !(t > 0.0) || t >= self.duration {
            let end = if t >= self.duration && t > 0.0 {
                pts.last()
            } else {
                pts.first()
            };
            let Some(cp) = end.copied() else {
                return State::default();
            };
            // Exactly at 0 or T: the one-sided jerk of the piece.
            let j = if t == 0.0 || t == self.duration {
                let q = if t == 0.0 {
                    self.pieces().first()
                } else {
                    self.pieces().last()
                };
                q.map_or(0.0, |q| {
                    q.at_local(if t == 0.0 { 0.0 } else { q.duration }).j
                })
            } else {
                0.0
            };
            return State {
                p: cp.p,
                v: cp.v,
                a: cp.a,
                j,
            };
        }
        match self.pieces().get(i) {
            Some(q) => q.at_local(t - q.t0),
            None => State::default(),
        }
    }
}

/// Windows of a segment: a collinear chain of way points is one segment
/// over the chain's length (design §5, "collinear points need no blend and no
/// stop"), cut at the instants it passes each intermediate way point.
impl Segment {
    /// The time in `[0, T]` at which the profile first reaches position `x`
    /// (`p(t) = x`, positions from the start). Positions are non-decreasing
    /// along the direction of travel up to sine's documented retrograde dip
    /// ([`Shape::retrograde_dip`]), so the control point bracketing `x` is
    /// found by a scan (≤ 8) and the quintic's root by bisection of the
    /// time's bit pattern in at most
    /// [`crate::tolerance::ROOT_MAX_ITERATIONS`] halvings (adjacent doubles
    /// whatever the piece's duration): bounded work.
    pub(crate) fn time_at_position(&self, x: f64) -> f64 {
        let pts = self.control_points();
        let (Some(first), Some(last)) = (pts.first(), pts.last()) else {
            return 0.0;
        };
        // Along the direction of travel σ (a segment never reverses).
        let sigma = if last.p >= first.p { 1.0 } else { -1.0 };
        let target = sigma * (x - first.p);
        if !(target > 0.0) {
            return 0.0;
        }
        if target >= sigma * (last.p - first.p) {
            return self.duration;
        }
        let pieces = self.pieces();
        let mut i = 0;
        while i + 1 < pieces.len()
            && pts
                .get(i + 1)
                .is_some_and(|c| sigma * (c.p - first.p) < target)
        {
            i += 1;
        }
        let Some(q) = pieces.get(i) else {
            return 0.0;
        };
        let f = |tau: f64| sigma * (q.at_local(tau).p - first.p) - target;
        let (mut lo, mut hi) = (0.0f64, q.duration);
        for _ in 0..crate::tolerance::ROOT_MAX_ITERATIONS {
            // The midpoint of the bit patterns, not of the values: for
            // non-negative doubles the order of the patterns is the order
            // of the values, and halving the patterns' distance ends in
            // adjacent doubles within 64 steps whatever the bracket's
            // span. Halving the values needs ~log2(T/ulp) steps, and a
            // cruise of 1e299 s (fuzzed: a way point at 1e300) left a
            // bracket of 5e279 s after 64 of them, which put an
            // intermediate way point's pass time on the wrong side of the
            // arm and a stop ran back to it.
            let mid = f64::from_bits(
                lo.to_bits() / 2 + hi.to_bits() / 2 + (lo.to_bits() & hi.to_bits() & 1),
            );
            if mid <= lo || mid >= hi {
                break;
            }
            if f(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        (q.t0 + hi).clamp(0.0, self.duration)
    }

    /// The part of the profile between times `t_from ≤ t_to` (clamped to
    /// `[0, T]`) as a segment of its own: time from `t_from`, positions from
    /// `p_from`. Each quintic cut at `t_from` is re-expanded about its new
    /// origin (a Taylor shift of eq. 1's coefficients: exact up to
    /// round-off), so `window(t0, t1, p0).at(t − t0).p = at(t).p − p0`.
    /// A cut's end control points carry the acceleration there (not zero).
    pub(crate) fn window(&self, t_from: f64, t_to: f64, p_from: f64) -> Segment {
        let t_from = t_from.clamp(0.0, self.duration);
        let t_to = t_to.clamp(t_from, self.duration);
        let state_at = |t: f64| {
            // Exact control points where the cut meets one.
            let exact = self.control_points().iter().find(|c| c.t == t).copied();
            exact.unwrap_or_else(|| {
                let s = self.at(t);
                ControlPoint {
                    t,
                    p: s.p,
                    v: s.v,
                    a: s.a,
                }
            })
        };
        if t_to <= t_from {
            let c = state_at(t_from);
            let mut s = Segment::empty(c.p - p_from, c.v, self.shape);
            s.case = self.case;
            return s;
        }
        let mut out = *self;
        out.n_pieces = 0;
        out.duration = t_to - t_from;
        for (q, kind) in self.pieces().iter().zip(self.phases()) {
            let (lo, hi) = (q.t0.max(t_from), (q.t0 + q.duration).min(t_to));
            if !(hi > lo) {
                continue;
            }
            let d = lo - q.t0;
            let mut c = taylor_shift(&q.coefficients, d);
            c[0] -= p_from;
            let k = out.n_pieces;
            let (Some(slot), Some(phase)) = (out.pieces.get_mut(k), out.kinds.get_mut(k)) else {
                break;
            };
            *slot = Quintic::new(lo - t_from, hi - lo, c);
            *phase = *kind;
            if let Some(cp) = out.points.get_mut(k) {
                let s = state_at(lo);
                *cp = ControlPoint {
                    t: lo - t_from,
                    p: s.p - p_from,
                    v: s.v,
                    a: s.a,
                };
            }
            out.n_pieces += 1;
        }
        if let Some(cp) = out.points.get_mut(out.n_pieces) {
            let s = state_at(t_to);
            *cp = ControlPoint {
                t: t_to - t_from,
                p: s.p - p_from,
                v: s.v,
                a: s.a,
            };
        }
        out
    }
}

/// The coefficients of `q(d + ρ)` in `ρ` from those `b` of `q(τ)`:
/// `b'_m = Σ_{r ≥ m} C(r, m)·b_r·d^(r−m)`, Horner per coefficient.
fn taylor_shift(b: &[f64; 6], d: f64) -> [f64; 6] {
    let mut c = [0.0; 6];
    for (m, cm) in c.iter_mut().enumerate() {
        let mut acc = 0.0;
        for r in (m..6).rev() {
            acc = acc * d + binomial(r, m) * b.get(r).copied().unwrap_or(0.0);
        }
        *cm = acc;
    }
    c
}

/// `C(r, m)` for `r ≤ 5` (the quintic's Taylor shift).
fn binomial(r: usize, m: usize) -> f64 {
    const ROWS: [[f64; 6]; 6] = [
        [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        [1.0, 2.0, 1.0, 0.0, 0.0, 0.0],
        [1.0, 3.0, 3.0, 1.0, 0.0, 0.0],
        [1.0, 4.0, 6.0, 4.0, 1.0, 0.0],
        [1.0, 5.0, 10.0, 10.0, 5.0, 1.0],
    ];
    ROWS.get(r)
        .and_then(|row| row.get(m))
        .copied()
        .unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression (found by `tests/no_panic.rs`): ramps 1e166 long made
    /// `h³` overflow, so b4 = b5 = 0 and the sine quintic no longer joined
    /// its control points (negative velocity on a forward move). Now refused.
    #[test]
    fn lost_ramp_coefficients_are_out_of_range() {
        let lim = Limits::positive(9.40131898213205e171, 1.0, 1.2327091206286318e-190)
            .unwrap_or_else(|_| unreachable!());
        let r = plan_segment(
            -1.7976931348623157e308,
            -7.3e-4,
            11.18,
            1.0,
            0.0,
            &lim,
            Shape::Sine,
        );
        assert_eq!(r, Err(Error::OutOfRange));
    }

    /// Regression (found by `tests/properties.rs`): v1 ≈ v2 at speed with the
    /// direct ramp needing almost all of D put v_peak one ulp above v2, whose
    /// 1-ulp ramp alone covered 1.5 % of D: the last control point jumped.
    #[test]
    fn peak_velocity_one_ulp_above_does_not_overshoot() {
        // The shrunk proptest case: the reachable end speed of an infeasible
        // request, planned again.
        let vmax = libm::pow(10.0, -3.0 + 6.0 * 0.8396092370544641);
        let amax = libm::pow(10.0, -3.0 + 6.0 * 0.4995928750547139);
        let lim = Limits::new(vmax, amax, 1e-3).unwrap_or_else(|_| unreachable!());
        let (p1, p2, v1) = (0.0, 1e-3, vmax * 0.07042258740200692);
        let Err(Error::Infeasible {
            reachable_end_speed: v2,
            ..
        }) = plan_monotone(p1, p2, v1, 0.7 * vmax, &lim, Shape::ConstantJerk)
        else {
            unreachable!()
        };
        let seg = plan_segment(p1, p2, v1, v2, 0.0, &lim, Shape::ConstantJerk)
            .unwrap_or_else(|_| unreachable!());
        let q = seg.pieces()[seg.pieces().len() - 1];
        let end = q.at_local(q.duration);
        assert!((end.p - p2).abs() <= 1e-15, "{} vs {p2}", end.p);
        assert!((end.v - v2).abs() <= 1e-12, "{} vs {v2}", end.v);
    }

    /// Regression (found by `tests/no_panic.rs`): positions at f64::MIN
    /// evaluated to -inf just before the end. Now refused.
    #[test]
    fn positions_without_headroom_are_out_of_range() {
        let lim = Limits::positive(1e300, 3.6e291, 3.2e197).unwrap_or_else(|_| unreachable!());
        let r = plan_segment(
            -3.5e-187,
            f64::MIN,
            -7.9e23,
            -5e-324,
            0.0,
            &lim,
            Shape::Smooth,
        );
        assert_eq!(r, Err(Error::OutOfRange));
        let lim = Limits::new(1.0, 1.0, 1.0).unwrap_or_else(|_| unreachable!());
        assert!(plan_segment(-1e308, 5e307, 0.0, 0.0, 0.0, &lim, Shape::Smooth).is_err());
        assert!(plan_segment(-1e307, 1e307, 0.0, 0.0, 0.0, &lim, Shape::Smooth).is_ok());
    }

    /// Regression (found by `tests/no_panic.rs`): a jerk limit of f64::MAX
    /// left b3 finite but made the jerk 6·b3 overflow to -inf. Now refused.
    #[test]
    fn jerk_overflow_is_out_of_range() {
        let lim = Limits::positive(1.2166375691282221e304, 4.830536919709834e304, f64::MAX)
            .unwrap_or_else(|_| unreachable!());
        let r = plan_segment(
            2.2250738585072014e-308,
            -3.445849689638504e-57,
            -1.0,
            -3.165158354274348e-72,
            0.0,
            &lim,
            Shape::ConstantJerk,
        );
        assert_eq!(r, Err(Error::OutOfRange));
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod reachable_tests {
    use super::*;

    /// Slowing from v0 = 1 by w takes (2 − w)·sqrt(c·w/j) (pulses), which
    /// peaks at w = 2/3. With room for 97 % of the peak, slowing to 1/3 does
    /// not fit but stopping does, and so do speeds just above rest.
    #[test]
    fn reachable_speed_towards_finds_the_lower_interval() {
        let lim = Limits::new(10.0, 1e6, 1.0).unwrap();
        let shape = Shape::ConstantJerk;
        let f = |w: f64| (2.0 - w) * (w / 1.0_f64).sqrt();
        let length = 0.97 * f(2.0 / 3.0);
        assert!(f(1.0) <= length);
        let s = reachable_speed_towards(&lim, shape, 1.0, 1.0 / 3.0, length);
        assert!(s > 0.0 && s < 1.0 / 3.0, "{s}");
        let d = stop_distance_from(&lim, shape, 1.0, 0.0).0; // sanity: same kinematics
        assert!((d - f(1.0)).abs() < 1e-12);
        let k = RampKinematics::new(1.0, 1e6, 1.0);
        assert!(k.distance(1.0, s) <= length * (1.0 + DISTANCE_RELATIVE));
        assert!(k.distance(1.0, s * 1.001) > length);
        // Speeding up is the usual bound; a feasible target is kept.
        assert_eq!(reachable_speed_towards(&lim, shape, 1.0, 1.0, length), 1.0);
    }

    /// The quickest stop's closed form (`stop_distance_from`, part 1 of the
    /// any-state profile to rest) is the plan the any-state planner makes
    /// for its end point: same duration, no reversal, rest exactly there.
    /// Starts over a grid of speeds and accelerations of both signs.
    #[test]
    fn quickest_stop_is_what_the_planner_plans() {
        let lim = Limits::new(259.0, 890.0, 8900.0).unwrap();
        let mut checked = 0;
        for shape in Shape::ALL {
            let a_max = shape.usable_max_acceleration(lim.max_acceleration());
            for iv in 1..=8 {
                for ia in -8..=8 {
                    let v = 0.9 * lim.max_velocity() * f64::from(iv) / 8.0;
                    let a = 0.99 * a_max * f64::from(ia) / 8.0;
                    let (d, t) = stop_distance_from(&lim, shape, v, a);
                    // Inside the limits as a planned line's state is: the
                    // shape's ramp of `a` to zero ends below vmax (else the
                    // planner brakes first, which the closed form leaves out).
                    let reach = v + shape.data().c * a * fabs(a) / (2.0 * lim.max_jerk());
                    if !(d > 0.0) || reach > 0.95 * lim.max_velocity() {
                        continue;
                    }
                    let Ok(seg) = plan_segment(0.0, d, v, 0.0, a, &lim, shape) else {
                        // A stop that ends below rest (a strong deceleration
                        // at a low speed) comes back: the planner's case.
                        continue;
                    };
                    if seg.case() == Case::Reverses {
                        continue;
                    }
                    let end = seg.at(seg.duration());
                    assert_eq!((end.p, end.v, end.a), (d, 0.0, 0.0));
                    assert!(
                        fabs(seg.duration() - t) <= 1e-9 * t,
                        "{shape:?} v {v} a {a}: planned {} closed form {t}",
                        seg.duration()
                    );
                    checked += 1;
                }
            }
        }
        // Most of the 408 starts are checked, not skipped.
        assert!(checked >= 300, "{checked}");
    }

    /// Regression (`ruckig_timed.rs` at 100,000 cases): from `v1 = -vmax`
    /// with a small acceleration inward back to `-vmax` a short way ahead,
    /// the plan is a reversal whose junction speed is 1e-9 below vmax; the
    /// secant polish's first step left the regime, so the root was not
    /// polished and the request (inside the limits) was refused as out of
    /// range. Now the time-optimal plan, Ruckig 0.19's 219.80377713882945 s
    /// for this request, within the limits when sampled.
    #[test]
    fn reversal_with_junction_just_below_vmax_is_planned() {
        let lim =
            Limits::new(4.097214268747478, 0.40905763867046213, 0.002713691293409215).unwrap();
        let (p1, p2, v) = (
            -0.17803729861205417,
            -0.16990117814174413,
            -4.097214268747478,
        );
        let start = State {
            p: p1,
            v,
            a: 5.418313896898399e-6,
            j: 0.0,
        };
        let seg = plan_segment_from(&start, p2, v, &lim, Shape::ConstantJerk).unwrap();
        let ruckig = 219.80377713882945;
        assert!(
            fabs(seg.duration() - ruckig) <= 1e-9 * ruckig,
            "{}",
            seg.duration()
        );
        let end = seg.at(seg.duration());
        assert_eq!((end.p, end.v, end.a), (p2, v, 0.0));
        assert_eq!(seg.case(), Case::Reverses);
        for k in 0..=10_000 {
            let s = seg.at(seg.duration() * f64::from(k) / 10_000.0);
            assert!(fabs(s.v) <= lim.max_velocity(), "{k}: {s:?}");
            assert!(fabs(s.a) <= lim.max_acceleration(), "{k}: {s:?}");
            assert!(fabs(s.j) <= lim.max_jerk(), "{k}: {s:?}");
        }
        let reach =
            crate::timed::reachable_durations(&start, p2, v, &lim, Shape::ConstantJerk).unwrap();
        // The reachable minimum is `t_prefix + duration·t_u` of the
        // normalised plan, the segment's duration the sum of its built
        // pieces: equal to round-off (a timed plan accepts durations within
        // TIMED_DURATION_RELATIVE), not bit for bit.
        assert!(
            fabs(reach.minimum - seg.duration())
                <= crate::tolerance::TIMED_DURATION_RELATIVE * seg.duration(),
            "{} {}",
            reach.minimum,
            seg.duration()
        );
    }

    /// Regressions (`ruckig_anystate`, 100,000 cases): sine starts at
    /// vmax (above the usable speed) whose acceleration already slows them,
    /// to a `v2` of the same sign a distance ahead that the direct
    /// slow-down just fits. (1) `v1 = −vmax`, `a1 = 0.34 amax`, `v2 = −0.84
    /// vmax`: the brake went back out to `(−usable, 0)` first and the plan
    /// reversed (0.853 s, 9.1 times the constant-jerk optimum at `jmax/c`,
    /// 0.0934 s). (2) `v1 = vmax`, `a1 = −1.9e-6 amax`, `v2 = 0.94 vmax`
    /// (`JERKPLAN_SEED=3`): the ramp `a1 → 0` ends above the usable speed,
    /// so the brake's velocity ramp ran first (10.7 times). Planned with
    /// every ramp the monotone variant and no brake (design §8) neither
    /// reverses, and both are within 0.2 % of that optimum.
    #[test]
    fn sine_slowing_from_vmax_is_not_braked_back_out() {
        let requests = [
            (
                [4.6081387364511235, 21.6948406949493, 655.1660235886084],
                [-655.9077627672417, -656.3053404556877],
                [-4.6081387364511235, -3.8614238249167685, 7.459304547571116],
            ),
            (
                [0.012148010233632794, 65.79198834856425, 0.11718705709046355],
                [0.0, 0.002361544984509847],
                [
                    0.012148010233632794,
                    0.01139985735897703,
                    -0.00012483412135171082,
                ],
            ),
        ];
        for ([v_max, a_max, j_max], [p1, p2], [v1, v2, a1]) in requests {
            let lim = Limits::new(v_max, a_max, j_max).unwrap();
            let seg = plan_segment(p1, p2, v1, v2, a1, &lim, Shape::Sine).unwrap();
            let slow = Limits::new(v_max, a_max, j_max / core::f64::consts::FRAC_PI_2).unwrap();
            let optimum = plan_segment(p1, p2, v1, v2, a1, &slow, Shape::ConstantJerk).unwrap();
            assert_ne!(seg.case(), Case::Reverses);
            assert!(
                seg.duration() <= 1.002 * optimum.duration(),
                "{} against {}",
                seg.duration(),
                optimum.duration()
            );
            let end = seg.at(seg.duration());
            assert_eq!((end.p, end.v, end.a), (p2, v2, 0.0));
            for k in 0..=10_000 {
                let s = seg.at(seg.duration() * f64::from(k) / 10_000.0);
                assert!(fabs(s.v) <= v_max, "{k}: {s:?}");
                assert!(fabs(s.a) <= a_max, "{k}: {s:?}");
                assert!(fabs(s.j) <= j_max, "{k}: {s:?}");
            }
        }
    }
}
