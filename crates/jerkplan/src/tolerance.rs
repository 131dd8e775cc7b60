//! Named tolerances: every comparison with a slack in the crate uses one of
//! these, and the README quotes the same numbers. Each says why its value.
//! The test `tests/tolerances_named.rs` fails if code elsewhere writes a
//! small literal (`1e-12`) or `f64::EPSILON` instead.
//!
//! ```
//! use jerkplan::tolerance::{LIMIT_RELATIVE, ROOT_RELATIVE};
//! // A sample may exceed a limit by at most a relative 1e-9 (design §7).
//! assert_eq!(LIMIT_RELATIVE, 1e-9);
//! assert_eq!(ROOT_RELATIVE, 4.0 * f64::EPSILON);
//! ```

// ---- Segments (design §4) ---------------------------------------------------

/// Relative slack by which a sample may exceed a limit (design §7: "relative
/// 1e-9"). The planner itself aims at zero excess; this is what tests allow
/// for floating-point evaluation of the polynomials.
pub const LIMIT_RELATIVE: f64 = 1e-9;

/// Relative slack on the distance feasibility test (design §4): a request whose
/// direct ramp needs at most `|D|·(1 + DISTANCE_RELATIVE)` is accepted, and the
/// excess (pure round-off) is absorbed by the last piece.
pub const DISTANCE_RELATIVE: f64 = 1e-12;

/// A velocity cruise shorter than this fraction of the ramps' duration is
/// dropped: it only occurs as the round-off remainder of the peak-velocity
/// solve (design §4).
pub const PIECE_DURATION_RELATIVE: f64 = 1e-13;

/// Convergence of the peak-velocity iteration, relative to the bracket.
pub const ROOT_RELATIVE: f64 = 4.0 * f64::EPSILON;

/// Convergence of the peak-velocity iteration on its residual
/// `g = ln E − ln(d − direct)`: `E` is a sum of a few rounded terms, each
/// good to [`ROOT_RELATIVE`], so `|g|` cannot resolve much below four of
/// them; iterating further would chase round-off.
pub const ROOT_RESIDUAL: f64 = 4.0 * ROOT_RELATIVE;

/// Hard cap on iterations of the peak-velocity solve (safeguarded Newton,
/// every failed Newton step is a bisection, so 64 halvings of the bracket
/// exhaust a double's mantissa). The measured worst case is 8 (see the
/// peak module's docs).
pub const ROOT_MAX_ITERATIONS: u32 = 64;

/// A peak velocity that rises above the higher end speed `v_lo` by at most
/// this fraction of it is a cruise at `v_lo`: one ulp (`f64::EPSILON`) is
/// the finest rise a double can represent at `v_lo`, and a ramp for less
/// would need quintic coefficients that overflow (found by a 1e-151 line
/// between collinear way points).
pub const PEAK_RISE_RELATIVE: f64 = f64::EPSILON;

// ---- Paths (design §5) -------------------------------------------------------

/// `|u1 + u2|` below this (relative to 2) counts as an exact 180° reversal:
/// the path must stop there (design §5). Unit vectors are normalised to a few
/// ulps; 1e-12 is far above that and far below any reversal a user means
/// as a turn (a direction change within 1e-12 rad of 180°).
pub const REVERSAL_TOLERANCE: f64 = 1e-12;

/// `|u2 − u1|` at or below this counts as collinear: the path passes the
/// way point without a blend and without stopping (the direction changes
/// by at most this, relative: round-off). Same reasoning and value as
/// [`REVERSAL_TOLERANCE`], at the other end of the angle range.
pub const COLLINEAR_TOLERANCE: f64 = 1e-12;

/// A way-point speed below this fraction of `vmax` is a stop (see
/// `PathOptions::speeds`): a ramp to such a speed is shorter than the
/// round-off of the lines' lengths, so it would be a stop anyway.
pub const SPEED_FLOOR_RELATIVE: f64 = 1e-12;

/// A continued path's start speed above its first line's usable `vmax` by
/// at most this fraction is that limit: the line repeats the previous path's
/// direction (and so its per-axis limit) only to round-off of the restart
/// point's coordinates, a few ulps; 1e-12 covers that with room and is far
/// below any speed a caller asks for.
pub const CONTINUED_SPEED_RELATIVE: f64 = 1e-12;

/// A last rotation ending at most this fraction of the path's duration after
/// it ends with it: the rotation was stretched to the translation's end, and
/// the two times agree only to the round-off of summing the sections'
/// durations (a few ulps per section), far below 1e-12 for any realistic
/// count of way points.
pub const ROTATION_END_RELATIVE: f64 = 1e-12;

// ---- Streams (design §7) -----------------------------------------------------

/// A control point closer to its line's end than this fraction of the
/// line's length is the line's end (a re-plan does not start there): the
/// line reaches its end speed just in time, and the cruise left between is
/// the round-off of the segment's positions, [`DISTANCE_RELATIVE`] at most,
/// so the same 1e-12.
pub const LINE_END_RELATIVE: f64 = 1e-12;

/// The relative rounding allowed at the exact peaks of a 1-D `smooth`
/// plan on the outgoing line when a `smooth` staged stop in a blend is
/// certified (design §5, the staged stop for `smooth`): the planner keeps
/// its line's limits up to its rounding, far below the streams' hard-limit
/// slack ([`LIMIT_RELATIVE`], 1e-9).
pub const BRAKE_PEAK_ROUND: f64 = 1e-12;

/// A stop's planned length is lengthened by this fraction so that the new
/// line, whose end point is computed from it, is never shorter than the stop
/// needs: the stop distance and the line length are computed along different
/// routes and agree to round-off; 1e-9 ([`LIMIT_RELATIVE`]) is far above it
/// and far below a visible change of the stop point.
pub const STOP_LENGTH_RELATIVE: f64 = 1e-9;

/// And by this many ulps of the coordinates' magnitude: the stop point's
/// coordinates round by an ulp of their magnitude each, and the length of a
/// line of up to [`crate::stream::MAX_STREAM_AXES`] (16) axes sums them: 64
/// ulps covers 16 axes with a factor 4 to spare.
pub const STOP_POINT_ULPS: f64 = 64.0 * f64::EPSILON;

/// A stream's stop from a tick carries the arm's acceleration over to the
/// stop line's direction, computed from two rounded points: it is taken
/// only where that turn changes the acceleration by at most this fraction
/// of the limit (and no axis's share exceeds its limit by more), far below
/// the 1e-9 ([`LIMIT_RELATIVE`]) of every limit check; round-off on a line
/// of ordinary length is far smaller (about 3e-13 for a 0.25 stop at
/// coordinates of 300). Where the line is too short for
/// that (a stop of 7e-12 at coordinates of 3, fuzzed), the stop from the
/// next zero-acceleration instant is taken instead.
pub const STOP_DIRECTION_RELATIVE: f64 = 1e-10;

/// A stream's re-plan from a zero-acceleration instant on a line starts
/// this many ulps of the coordinates' magnitude back along the line: the
/// restart point's coordinates round by an ulp each, so the line from it
/// to the next way point can come out shorter than the motion left on it
/// (2.6e-17 on a 5.8e-7 line at coordinates of 0.76: the stop there was
/// refused as `Infeasible`, issue 8). Summed as [`STOP_POINT_ULPS`]; the
/// step back (1.4e-14 of the coordinates) is far below a visible jump.
pub const RESTART_POINT_ULPS: f64 = 64.0 * f64::EPSILON;

/// Where f64 cannot tell two way points' times apart (a piece of positive
/// duration that does not advance its start time: design §1, "Time
/// resolution"), the positions lost there may reach this many ulps of the
/// path's largest coordinate magnitude (over every axis) on each axis
/// before the plan is refused `OutOfRange`. A position on the path is computed
/// as a way point plus a displacement (`c + u·(ε + q.p)`), rounding by up
/// to an ulp of that magnitude at each of its two operations, and its
/// coordinates are only held to half an ulp of it: 4 leaves room for both
/// roundings and the way points' own, and is 16× below the restart step a
/// stream already takes ([`RESTART_POINT_ULPS`]). One magnitude for the
/// path: a last piece moving x by 1e-300 where x's coordinates are 0 and
/// 1e-300 (and y's 1) is as far below the path's resolution as a last
/// blend moving y by 7.5e-134 (both planned), and the fuzz case's 3.8 on x
/// in a path reaching 3.7e25 is below it too (planned, way point 1 within
/// 3.8 of itself at its time).
pub const TIME_RESOLUTION_ULPS: f64 = 4.0 * f64::EPSILON;

/// A stream's clock is a tick count times the period (design §1, "The
/// streams' clock"): while `ulp(t)` is at most this fraction of the period
/// every tick's time is within 1/2048 of a period of `k·period` and
/// consecutive ticks are distinct, so a piece f64 cannot tell from its
/// start time (shorter than half an ulp) lasts under 1/2048 of a period:
/// skipping it is what sampling does to any piece shorter than a tick. That
/// holds below the clock's horizon, 2^42 to 2^43 periods (2^33 s, 272 years,
/// at 1 ms); a push whose next tick is past it is refused
/// [`crate::Error::ClockHorizon`] (nothing changes), however far a push's
/// motion ends.
pub const STREAM_CLOCK_RESOLUTION: f64 = 1.0 / 1024.0;

/// The sampling rule's `ε` ([`crate::sampling`]): a tick `k·period` closer
/// than `ε·period` to the end `T` is not sampled — `T` itself is, and the
/// last interval is then at least `(1 − ε)·period`. Without it,
/// `T/10` as the period can give ten ticks and `T` 2.2e-16 s apart (the
/// tenth tick rounds just below `T`), which breaks finite differences.
pub const SAMPLE_END_RELATIVE: f64 = 1e-9;

// ---- Segments from any state (design §8, `anystate`) ----------------------

/// Round-off of a segment's distance `p2 − p1`, in ulps of the larger
/// position: the subtraction and the scaling to unit limits each round by
/// an ulp; 4 leaves room for both and for the start state's own rounding.
pub const ANYSTATE_DISTANCE_ULPS: f64 = 4.0 * f64::EPSILON;

/// A candidate plan is accepted when its distance matches `D` to this
/// fraction of the motion's distance scale (D plus every speed times the
/// duration): the regime's polynomial root is exact to a few ulps, but the
/// plan's distance is summed over up to 13 pieces whose terms cancel
/// (overshoot and return), which costs up to ~1e-13 of the scale; 1e-10
/// leaves room for that, and the last control point is then set exactly.
pub const ANYSTATE_ACCEPT_RELATIVE: f64 = 1e-10;

/// An any-state plan's accumulated end may differ from the exact `(p2, v2)`
/// by this fraction of the motion's largest position (speed) before the
/// exact values replace it: the accumulation over up to 13 pieces rounds by
/// a few ulps of the scale each, far below 1e-9 ([`LIMIT_RELATIVE`]); more
/// means f64 cannot represent the plan (refused as out of range).
pub const ANYSTATE_END_RELATIVE: f64 = 1e-9;

/// The spacing of the subnormals, `2^-1074` (5e-324): the absolute
/// round-off of a position below `f64::MIN_POSITIVE`, where the relative
/// tolerances above fall below one step. An any-state plan's accumulated
/// end may miss `p2` by up to 4 of them per piece (each piece's end
/// position rounds to that grid, 1/2 step, and its terms each round too),
/// and a distance `p2 − p1` of such positions carries 4 ([`ANYSTATE_DISTANCE_ULPS`]
/// of `MIN_POSITIVE`).
pub const SUBNORMAL_STEP: f64 = f64::MIN_POSITIVE * f64::EPSILON;

/// A quintic's position below `f64::MIN_POSITIVE`, evaluated (Horner's
/// five products and sums each rounded to the grid of [`SUBNORMAL_STEP`],
/// half a step each, at a root of its velocity that is itself rounded), is
/// known to this absolute bound: a tube line's extreme positions past its
/// ends are measured against its tolerance plus this (design §14; a line
/// of 3e-323 with a tolerance of one step, 5e-324, reached 2 steps past its
/// end in constant jerk, which does not overshoot). Below any tolerance of
/// normal size it changes nothing (`δ + 4e-323 = δ` for `δ` above 1e-307).
pub const POSITION_GRID_SLACK: f64 = 8.0 * SUBNORMAL_STEP;

/// A request whose normalised scale `σ` (the largest of `|D|^(1/3)`,
/// `|v|^(1/2)`, `|a1|`, in units of the acceleration limit) is below
/// `2^TINY_SCALE_EXPONENT` is solved rescaled (design §8, "Tiny requests"):
/// the solver's polynomials reach degree 6 in these numbers, and twice
/// that in their products (discriminants), so `σ^12` stays above 1e-231 at
/// `2^-64` (5e-20); it underflowed from `σ` ≈ 1e-54 (a move of 1e-162 from
/// a speed of its own scale). Every request above it is solved as before.
pub const TINY_SCALE_EXPONENT: i32 = -64;

/// A tiny request is scaled to `σ ≈ 2^-TINY_HEADROOM_EXPONENT` of its
/// (tightened) limits: 8 binary orders below them, so neither the scaled
/// acceleration limit nor the speed limit is approached (a plan of scale
/// `σ` reaches accelerations of a few `σ` and speeds of a few `σ²`).
pub const TINY_HEADROOM_EXPONENT: i32 = 8;

/// A regime (or the dip family) whose distance, enclosed in interval
/// arithmetic over its parameter interval, misses `D` by more than this
/// fraction of the motion's scale (`|D|`, the parts' distances, their
/// durations times the speeds) has no plan and is skipped (`anystate`,
/// design §8): ten times [`ANYSTATE_ACCEPT_RELATIVE`], so no plan the
/// polynomial's roots would give is lost, and far above the enclosure's own
/// round-off (tens of operations, rounded to nearest).
pub const ANYSTATE_EXCLUDE_RELATIVE: f64 = 1e-9;

/// The interval enclosures of `anystate` (design §8) are used only when the
/// normalised speeds and `|D|` sum to at most this: their products have at
/// most four speed-like factors (a hold lasts about a speed change), so
/// nothing reaches f64's range, no infinity and no NaN arises, and their
/// `min`/`max` need not handle NaN. Beyond it (limits far apart in scale)
/// every regime goes to its polynomial.
pub const ANYSTATE_INTERVAL_MAX: f64 = 1e60;

/// A regime whose duration lower bound is within this fraction above the
/// best plan found cannot beat it (the bounds are computed as the plans are,
/// so they agree to round-off; far below any duration tolerance).
pub const ANYSTATE_BOUND_RELATIVE: f64 = 1e-12;

/// A regime's root whose unpolished plan is slower than the best plan
/// found by more than this fraction is not polished (`anystate`, design
/// §8): the secant polish moves a root by the difference between the
/// regime polynomial's round-off and the plan formulas' (a few ulps of the
/// parameter where the root is simple, ~1e-8 relative at a nearly double
/// one), so the duration moves by far less than 1e-6 of itself and such a
/// plan cannot become the best.
pub const ANYSTATE_POLISH_SKIP_RELATIVE: f64 = 1e-6;

/// The secant polish of a regime's root starts from `τ` and `τ·(1 + this)`:
/// a step far above the root's round-off (so the secant slope is not noise)
/// and far below the root's distance to the regime's ends.
pub const ANYSTATE_SECANT_STEP: f64 = 1e-7;

/// The secant polish's step where [`ANYSTATE_SECANT_STEP`] either way
/// leaves the root's regime (a root within ~1e-8 of where its plan stops
/// existing): still far above the root's round-off (the distance's terms
/// are accurate to ~1e-16 of the motion's scale), so the slope is not
/// noise.
pub const ANYSTATE_SECANT_STEP_SMALL: f64 = 1e-10;

/// And from `τ = 0` a step of this (any positive number far below every
/// root's scale, yet a normal double).
pub const ANYSTATE_SECANT_FLOOR: f64 = 1e-300;

/// The secant polish stops when two iterates are within this many ulps of
/// each other: the root is then as exact as a double holds it.
pub const ANYSTATE_SECANT_ULPS: f64 = 4.0 * f64::EPSILON;

/// A junction speed may exceed `vmax`, and a regime's saturation fraction
/// its bound of one, by this fraction: the speeds are computed from the root
/// and agree with their bounds to a few ulps; the final plan is then checked
/// against the limits exactly.
pub const ANYSTATE_BOUND_SLACK: f64 = 1e-12;

/// Hard cap on the solver iterations of one any-state plan (`anystate`,
/// design §8), which `Segment::solver_iterations` reports. The isolation
/// of a polynomial of degree `n` searches each of its derivatives of degree
/// `d ≥ 3` in at most `d` monotone pieces, of at most
/// [`ROOT_MAX_ITERATIONS`] steps each, and takes the roots of the degree-2
/// and degree-1 ones in closed form (one Newton step per root, ≤ 3): a
/// sextic 3 + 4 + 5 + 6 = 18 searches, a quintic 12, a quartic 7. The
/// polynomials: 4 pulse–pulse regimes (sextic at worst: the squared
/// equation where the reversal quartic does not apply), 4 pulse–sustained
/// and 4 sustained–pulse quartics, the dip family's pulse quintic and its
/// sustained quartic: 147 searches (9,408) and 42 closed-form steps; the 4
/// sustained–sustained quadratics, one Newton step per root (8). A quartic
/// first tries its closed-form roots (at most [`QUARTIC_POLISH_STEPS`]
/// Newton steps on the resolvent cubic and on each of 4 roots: 10) and is
/// isolated only where they are not trusted: +10 for each of the 9
/// quartics counted as quartics (90; a reversal's or the constant-jerk
/// dip's quartic fits in the sextic's or quintic's allowance with room to
/// spare: a reversal's twice, 14 searches and 20 closed-form steps, when
/// the roots of a motion tiny against the limits are isolated again in
/// their own units, [`ANYSTATE_TINY_ROOTS_RELATIVE`]). At most 8 secant steps per polished root, ≤ 6 roots for a
/// pulse–pulse regime, ≤ 4 for the 8 quartic regimes and ≤ 2 per quadratic
/// (512; 640 before this count was by degree). Before the closed-form
/// quartics it was 10,098; before the closed-form low derivatives, the
/// reversal quartic and the dip's quintic 19,464 (21 searches for every
/// polynomial, sextics all), before the closed-form quadratic regime
/// 24,960.
pub const ANYSTATE_MAX_ITERATIONS: u32 = 10_060;

/// A quartic's closed-form roots (`anystate`, design §8) are not trusted,
/// and the polynomial is isolated instead, where a factor of Ferrari's
/// split is this close to degenerate, relative to its scale: a factor's
/// discriminant below it of `b² + 4|c|` (the biquadratic's `z` below it
/// of `|P| + sqrt(|R|)`), or two roots closer than it. There the roots
/// are nearly double: a discriminant of relative size `δ` moves them by
/// `sqrt(δ)` (1e-4 here), Newton on the quartic converges slowly or to the
/// neighbour, and the isolation's double-root test is the one to decide.
/// A smaller resolvent root needs no such test: it is polished on the
/// cubic to round-off, and a split it gets wrong shows in the polished
/// roots' values, which are checked.
pub const ANYSTATE_QUARTIC_SPLIT_RELATIVE: f64 = 1e-8;

/// Relative widening of Fujiwara's bound on a quartic's root magnitudes
/// (`anystate::reversal_roots`, design §8) for the round-off of its square
/// and cube roots (a few ulps): the re-isolation of a tiny motion's roots
/// below it must not cut off a root lying on the bound.
pub const ANYSTATE_ROOT_BOUND_SLACK: f64 = 1.0 + 16.0 * f64::EPSILON;

/// A reversal quartic whose roots are all below this fraction of its
/// interval's top lies beyond what the isolation's capped Newton steps
/// reach from the top (each shrinks a root of `u⁴` or `u³` by only 3/4 or
/// 2/3: 64 of them reach 1e-8 and 5e-12), so where it returned no
/// positive root the roots are isolated again under their bound
/// (`anystate::reversal_roots`, design §8: motions tiny against the
/// limits). 1e-6 is above both reaches with room.
pub const ANYSTATE_TINY_ROOTS_RELATIVE: f64 = 1e-6;

/// Newton steps that polish each closed-form root of a quartic on the
/// quartic itself, and the resolvent cubic's root on the cubic
/// (`anystate`): the closed form's error is the round-off of the depression
/// and of the cubic's formula, far below the simple root's distance to
/// the next, so quadratic convergence reaches round-off in one or two (the
/// unit test's 20,000 random quartics are trusted as often with two steps
/// as with three: 19,995); a root whose value is still not round-off after
/// them goes to the isolation.
pub const QUARTIC_POLISH_STEPS: u32 = 2;

/// A polynomial's value below this many ulps of the size of its terms is
/// zero (root isolation in `anystate`): the evaluation's round-off, Horner
/// over degree ≤ 6 with coefficients of mixed signs, stays within it.
pub const POLYNOMIAL_ZERO_ULPS: f64 = 64.0 * f64::EPSILON;

/// Newton/bisection on an isolated root stops when the step, or the
/// bracket, is within this many ulps of the root.
pub const ROOT_STEP_ULPS: f64 = 2.0 * f64::EPSILON;

/// Newton on an isolated root also stops when the polynomial's value is
/// within this many ulps of `Σ|c_i|·|x|^i`: Horner's error bound for degree
/// `n` is `2n` ulps of that sum (12 for the sextic), so the value is
/// round-off and no step can make it more of a root. Without it an
/// ill-conditioned root (terms cancelling) had Newton wander inside its
/// bracket on round-off, ~55 steps to the bracket's 2 ulps (design §8).
pub const ROOT_RESIDUAL_ULPS: f64 = 16.0 * f64::EPSILON;

/// The same stop for a root of the regime polynomial itself (not a
/// derivative's): 2 ulps of `Σ|c_i|·|x|^i`, below the typical Horner
/// round-off, so such a root keeps the precision the plan's duration needs
/// (equal to Ruckig's to 1e-12 on 100,000 requests) while the wandering on
/// round-off still ends in a few steps.
pub const ROOT_RESIDUAL_ULPS_FINAL: f64 = 2.0 * f64::EPSILON;

// ---- Limits (design §7) -----------------------------------------------------

/// Smallest magnitude [`crate::Limits::new`] accepts for the limits and for the
/// quantities derived from them alone. 1e-100 leaves 200 decades below it
/// before a double's smallest normal number (2.2e-308): room for a
/// request's own distances and speeds, and for the products of the planner
/// (the quintic's coefficients reach `jmax³/amax²` times such factors).
pub const DERIVED_MIN: f64 = 1e-100;

/// Largest magnitude [`crate::Limits::new`] accepts for the limits and the
/// quantities derived from them (200 decades below `f64::MAX`, 1.8e308).
pub const DERIVED_MAX: f64 = 1e100;

/// A usable limit below this is refused: a subnormal limit has too few
/// significant bits for the relative [`LIMIT_RELATIVE`] of design §7 (found by
/// `fuzz/`), so a full mantissa of headroom above the subnormals,
/// `MIN_POSITIVE / EPSILON` (about 1e-292).
pub const LIMIT_NORMAL_MIN: f64 = f64::MIN_POSITIVE / f64::EPSILON;

// ---- Prescribed durations (design §9, `timed`) ------------------------------

/// Two plans of the family whose durations and junction speeds agree to
/// this fraction are one plan (found twice: at a breakpoint and as a root,
/// or in two adjacent regimes). Their values come from the same formulas
/// at roots exact to a few ulps, so 1e-9 is far above their round-off; a
/// blocked interval narrower than it changes a synchronised duration by
/// less than the 1e-9 to which it is compared with Ruckig.
pub const CANDIDATE_SAME_RELATIVE: f64 = 1e-9;

/// A timed plan's duration is accepted when within this fraction of the
/// prescribed one, and then made exact (the last piece absorbs the
/// difference): the bisection on the cruise speed ends at a few ulps of the
/// speed, which moves the duration by a few ulps of it, far below 1e-12.
pub const TIMED_DURATION_RELATIVE: f64 = 1e-12;

/// Hard cap on the bisection halvings of a timed plan's cruise speed: a
/// bracket of speeds `[0, vmax]` halved 128 times reaches a relative 1e-12
/// at a cruise speed 1e-26·vmax (a duration 1e26 times the minimum).
pub const TIMED_MAX_ITERATIONS: u32 = 128;

/// Sub-intervals of a cruise-speed interval searched for a sign change of
/// the duration's residual before the bisection (the duration need not be
/// monotone in the cruise speed).
pub const TIMED_SUBDIVISIONS: usize = 8;

// ---- Motions of many axes (design §10, `motion`) ---------------------------

/// `sync = Phase` moves along one straight line in joint space only when
/// the start velocity, start acceleration and target velocity lie on the
/// line of the displacement: each vector's component off the line may be
/// this fraction of its length. The unit direction is normalised to a few
/// ulps, so its own round-off is far below; 1e-12 is the path's
/// [`COLLINEAR_TOLERANCE`], for the same reason.
pub const PHASE_COLLINEAR_RELATIVE: f64 = 1e-12;

// ---- Corners (issue 10: the per-corner choice of design §5) ----------------

/// The smallest relative shortening of a blend's tightness that the fit to
/// its planned speed applies: a tightness shortened by a hair leaves its
/// lines a hair of extra room, which they spend on a pulse of a few ulps of
/// speed just before the blend; a stream re-planning from that pulse's
/// start would have to reproduce it from a position known only to
/// round-off. 1e-3 of a blend's length is far above round-off and costs at
/// most that fraction of the blend's time.
pub const FIT_MIN_SHRINK: f64 = 1e-3;

/// A fitted tightness is rounded up by this many ulps, so that the speed
/// cap at it (a square or cube root of it) is never an ulp below the
/// planned speed (a stream re-plans from the arm's state with that cap as
/// its target).
pub const FIT_ROUND_UP: f64 = 4.0 * f64::EPSILON;

/// Halvings of the bisection for a corner's best speed (the path module's
/// best tightness): the speed found is within `2^-12 ≈ 2.4e-4` of the
/// corner's speed cap below the exact one, so its blend is at most that
/// fraction slower than the fastest between stops; more halvings cost more
/// than they save.
pub const BEST_SPEED_STEPS: u32 = 12;

// ---- Tube mode (design §14) ---------------------------------------------------

/// The budget of a corner's deviation bound for the motion between its
/// samples, relative to the tolerance (design §14): the samples are spaced
/// so that `A·h²/8` is at most this fraction of it, so the bound exceeds the
/// true deviation by about 1e-4 of the tolerance (the price is time of that
/// order, none of the guarantee; a finer budget multiplies the samples).
pub const TUBE_INTERPOLATION_RELATIVE: f64 = 1e-4;

/// The smallest angle (radians) a corner's velocity box keeps off its
/// axes under norm limits (design §14): a nearly straight corner's lateral
/// axis keeps `vmax·sin(1e-3)` rather than nothing, at a cost of
/// `1 − cos(1e-3)` = 5e-7 of its entry speed.
pub const TUBE_MIN_HALF_TURN: f64 = 1e-3;

/// How far past the path's ends the first and last spans of a spline path
/// are bounded, as a multiple of the `sine` profile's retrograde dip at
/// rest (design §3) planned without that margin (design §14, dense
/// polylines); the profile planned with the wider bounds must dip no
/// farther, or the spline is not used. 0 for `smooth` and `constant-jerk`,
/// which do not dip.
pub const SPLINE_DIP_MARGIN: f64 = 2.0;

/// A spline path's limits are shrunk by this, relative, before its
/// profile's limits are chosen from them (design §14, dense polylines): the
/// chain rule's products round off by a few ulps beside the proven bounds.
pub const SPLINE_LIMIT_MARGIN: f64 = 1e-12;

/// A spline run whose curvature terms `D2·V²` and `D3·V³` (design §14,
/// dense polylines) stay below this share of `amax` and `jmax` is
/// straight for the choice of its profile's stretches: the stretches near
/// its ends are not tried (they gain only where the curvature term is
/// spent). It changes which plans are tried, never what is proven; a
/// straight chain of uneven chords has `D3` of order 1e-10.
pub const SPLINE_STRAIGHT: f64 = 1e-6;

/// Two spline runs meet at speed through a corner of design §10 at a sharp
/// way point (design §14, runs joined at a sharp corner) only where the
/// spans beside it are straight: `|x' − u|` at most this, and `|x''|·vmax²`
/// at most this share of `amax`, so that the spline's state where it hands
/// over (`c·x'`, `α·x' + c²·x''`) is the corner's (`c·u`, `α·u`) to within
/// this share of the limits (0 on axis-aligned chains; round-off of
/// order 1e-13 on a diagonal one).
pub const SPLINE_JOIN_STRAIGHT: f64 = 1e-9;

/// The tube stream's lower bounds on a candidate's time (design §15, jerk
/// ignored) are shrunk by this, relative, before a candidate is skipped
/// for them: they are exact in real arithmetic and round off by a few ulps.
pub const TUBE_STREAM_BOUND_RELATIVE: f64 = 1e-9;

/// How far (as a share of the tolerance) a way point may lie off the
/// segment of its straight chain for tube mode to merge the chain first
/// (design §14, a dense path's sharp corners as sparse corners): exact
/// chains, to round-off (0 on axis-aligned ones).
pub const TUBE_COLLAPSE_STRAIGHT: f64 = 1e-9;

/// Where that leaves too many corners, how far (as a share of the
/// tolerance) a way point may lie off the segment of its straight chain for tube mode to merge the chain into one
/// segment of the collapsed polyline (design §14, a dense path's sharp
/// corners as sparse corners): noisy CAM or IK output merges too. The
/// search then plans inside the tube shrunk by the largest such distance
/// measured (0 on axis-aligned chains, round-off on a diagonal one), so
/// the path stays inside the real one, in a tube of at least 3/4 of its
/// radius.
pub const TUBE_COLLAPSE_SHARE: f64 = 0.25;

/// How far below a corner's duration its lower bound may lie by round-off
/// (relative; design §14, planning time): the search skips planning a
/// corner of §10 only where even its bound lowered by this share could not
/// beat the best so far. The bound is the first common duration of its
/// axes (design §9), from which the plan's only grows; the plan's duration
/// is at most a few ulps below it (measured: never below it on the thesis
/// and random paths of `examples/tube_hash.rs`).
pub const TUBE_FLOOR_RELATIVE: f64 = 1e-9;

/// The absolute part of a stretch's double-integrator floor's lowering
/// (design §14, planning time), in units of `v/a`, the time scale of the
/// floor's cancellations (`2·sqrt(peak²) − c0 − c1` over `a`): with
/// [`TUBE_FLOOR_RELATIVE`] it keeps `spline::glide_floor` below every
/// profile's duration, so a skipped profile could not have won.
pub const TUBE_FLOOR_ABSOLUTE: f64 = 1e-12;

/// A tube shortcut's jump point is offered with its largest distance `m`
/// to the segments it joins and skips raised by this fraction (design §14,
/// shortcuts across the tube, in order): the distances round by a few ulps,
/// and the lines' room `δ − m` must not be overstated by that.
pub const TUBE_SHORTCUT_DISTANCE_RELATIVE: f64 = 1e-12;
