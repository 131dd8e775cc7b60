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

/// A re-plan that carries a rotation in progress must pass the first corner
/// when that rotation ends; the two times may differ by this fraction of the
/// path's duration. They come from the same speeds re-planned from a new
/// start, so they agree to round-off amplified by the peak solve's
/// sensitivity; 1e-9 is the hard-limit slack ([`LIMIT_RELATIVE`]): a timing
/// error below it cannot show in any limit check.
pub const PIN_RELATIVE: f64 = 1e-9;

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

/// The sampling rule's `ε` ([`crate::sampling`]): a tick `k·period` closer
/// than `ε·period` to the end `T` is not sampled — `T` itself is, and the
/// last interval is then at least `(1 − ε)·period`. Without it,
/// `T/10` as the period can give ten ticks and `T` 2.2e-16 s apart (the
/// tenth tick rounds just below `T`), which breaks finite differences.
pub const SAMPLE_END_RELATIVE: f64 = 1e-9;
