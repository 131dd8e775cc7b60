//! Named tolerances: every comparison with a slack in the crate uses one of
//! these, and the README quotes the same numbers.

/// Relative slack by which a sample may exceed a limit (SPEC §7: "relative
/// 1e-9"). The planner itself aims at zero excess; this is what tests allow
/// for floating-point evaluation of the polynomials.
pub const LIMIT_RELATIVE: f64 = 1e-9;

/// Relative slack on the distance feasibility test (SPEC §4): a request whose
/// direct ramp needs at most `|D|·(1 + DISTANCE_RELATIVE)` is accepted, and the
/// excess (pure round-off) is absorbed by the last piece.
pub const DISTANCE_RELATIVE: f64 = 1e-12;

/// A velocity cruise shorter than this fraction of the ramps' duration is
/// dropped: it only occurs as the round-off remainder of the peak-velocity
/// solve (SPEC §4).
pub const PIECE_DURATION_RELATIVE: f64 = 1e-13;

/// Convergence of the peak-velocity iteration, relative to the bracket.
pub const ROOT_RELATIVE: f64 = 4.0 * f64::EPSILON;

/// Hard cap on iterations of the peak-velocity solve (safeguarded Newton,
/// every failed Newton step is a bisection, so 64 halvings of the bracket
/// exhaust a double's mantissa). The measured worst case is 8 (see the
/// peak module's docs).
pub const ROOT_MAX_ITERATIONS: u32 = 64;

/// The sampling rule's `ε` ([`crate::sampling`]): a tick `k·period` closer
/// than `ε·period` to the end `T` is not sampled — `T` itself is, and the
/// last interval is then at least `(1 − ε)·period`. Without it,
/// `T/10` as the period can give ten ticks and `T` 2.2e-16 s apart (the
/// tenth tick rounds just below `T`), which breaks finite differences.
pub const SAMPLE_END_RELATIVE: f64 = 1e-9;
