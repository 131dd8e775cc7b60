//! A corner tolerance (design §14): a path that never leaves the tube of
//! radius `tolerance` around the polyline, at rest at its first and last way
//! point, as fast as the search below finds. It is a chain of motions of
//! design §10 ([`crate::chain`]): a straight **line** on every segment and a
//! **corner** at every interior way point `p_i`, from an entry point
//! `A_i = p_i − e_i·u_1` on the incoming line to an exit point
//! `B_i = p_i + e_i·u_2` on the outgoing line (`e_i` the corner's reach;
//! the last stage of the search may skew it, `e_i·(1 + k_i)` after the way
//! point),
//! entered at speed `s_in·u_1` (and acceleration `α·u_1`, braking carried
//! in from the line, `α ≤ 0`) and left at `s_out·u_2` (at zero
//! acceleration, or at `α_out·u_2`, speeding up carried out to the line,
//! `α_out ≥ 0`: one or the other).
//!
//! - A line is one 1-D profile along the segment (design §5, eq. 14: every
//!   axis in proportion, exactly on the polyline) under the limits along
//!   it: the norm limits themselves, or `min_k vmax_k/|u_k|` per axis. One
//!   that ends braking is planned backwards in time from its end state.
//! - A corner is a motion of §10 under `Sync::Time`: per axis under
//!   per-axis limits; under norm limits in the corner's own plane, on the
//!   axes of the bisector `u_1 + u_2` and the lateral `u_2 − u_1`, each
//!   under a share of the norm limit (`vmax·cos ψ`, `vmax·sin ψ` with `ψ`
//!   half the turn, so `s_in`, `s_out` may reach `vmax`; `amax`, `jmax` at a
//!   searched angle `φ`): the norm of `v`, `a`, `j` is then at most the
//!   limit, whatever the dimension.
//! - The corner's deviation (distance to its two segments) is bounded at
//!   `m + 1` samples `h` apart: along each chord between samples the
//!   distance to either segment is convex, so at most the interpolation of
//!   its two ends; the smaller of two linear functions peaks where they
//!   cross; and the motion leaves its chord by at most `A·h²/8` (`A` the
//!   acceleration bound). That bound must not exceed the tolerance.
//!
//! - A line may also be moved sideways inside the tube, the corners at its
//!   ends with it (the first and last lines are then chords from the end
//!   way point), and a corner may be a curved corner (`bend.rs`): a
//!   quintic played by one 1-D profile, its limits by the chain rule.
//!
//! Choosing the corners: every corner stopped first (the baseline, the
//! stop-at-every-way-point plan); a dynamic programme over per-corner
//! candidates (a grid of speeds, reaches and, under norm limits, angles)
//! picks them jointly; a bounded local search on each corner (reach,
//! speeds, angle, the braking it carries in); polishing rounds of the
//! programme over each corner's neighbourhood; a last search that also
//! carries acceleration out of the corners; last, the programme and the
//! search again with curved corners and lines moved sideways; last, the
//! programme and the search with corners of turning acceleration
//! (constant-jerk: braking in, the acceleration turned by two legs of
//! constant jerk, speeding up out; the lines beside them carry
//! acceleration at both ends) and acceleration carried in or out of
//! either sign; last, the search again with each corner's exit reach
//! moved apart from its entry reach (design §14, step 9). Every change is
//! kept only when it shortens the path, so the result is never slower
//! than stopping.
//! All of it runs at each tolerance of [`TUBE_LADDER`] (`δ/2`, `3δ/4`, `δ`)
//! and the fastest path is kept: never longer than the search's at those.
//! No allocation: the caller's storage holds the `2·n − 3` pieces.

use crate::bend::{self, Bend};
use crate::chain::{self, Link};
use crate::chain::{ChainPath, ChainSample, ChainSamples};
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::motion::{
    plan_motion, plan_motion_if, Motion, MotionLimits, MotionOptions, Sync, Target, MAX_AXES,
};
use crate::path::{AxisLimits, PathLimits};
use crate::sampling::sample_count;
use crate::shape::Shape;
use crate::spline::{self, Span};
use crate::tolerance::{
    COLLINEAR_TOLERANCE, POSITION_GRID_SLACK, TUBE_COLLAPSE_SHARE, TUBE_COLLAPSE_STRAIGHT,
    TUBE_INTERPOLATION_RELATIVE, TUBE_MIN_HALF_TURN, TUBE_SHORTCUT_DISTANCE_RELATIVE,
};
use core::f64::consts::FRAC_PI_2;
use libm::{atan2, ceil, cos, fabs, sin, sqrt};

mod memo;
use memo::Memo;
mod curve;
pub use curve::{
    TUBE_CURVE_CORNERS, TUBE_CURVE_PASSES, TUBE_CURVE_SEEN, TUBE_CURVE_SHARES, TUBE_CURVE_SLIDE,
    TUBE_CURVE_STEPS,
};

/// The corner speeds of the start grid, as fractions of the largest speed
/// the corner may enter and leave at (design §14).
pub const TUBE_START_SPEEDS: [f64; 12] = [
    1.0, 0.85, 0.7, 0.6, 0.5, 0.4, 0.3, 0.22, 0.15, 0.1, 0.06, 0.03,
];

/// How many candidates each corner offers the chain's dynamic programme
/// (design §14): stopping, and per speed of [`TUBE_START_SPEEDS`] two
/// reaches (the best corner against covering its reach at that speed, and
/// against covering it at the line's top speed).
pub const TUBE_CANDIDATES: usize = 1 + 2 * TUBE_START_SPEEDS.len();

/// The corner reaches of the start grid: `e_max·r^k` for `k` below
/// [`TUBE_START_REACHES`], `r` this ratio (design §14).
pub const TUBE_START_REACH_RATIO: f64 = 0.6;

/// How many reaches the start grid tries per speed (down to `0.7^19`, about
/// 1/900, of the largest reach).
pub const TUBE_START_REACHES: usize = 12;

/// Under norm limits, the angles `φ` of the corner's acceleration and jerk
/// boxes the start grid tries: the bisector axis gets `cos φ` of `amax` and
/// `jmax`, the lateral axis `sin φ` (design §14).
pub const TUBE_START_ANGLES: [f64; 3] = [
    core::f64::consts::FRAC_PI_4,
    core::f64::consts::FRAC_PI_3,
    5.0 * core::f64::consts::PI / 12.0,
];

/// The handles `r` of the curved corners the start grid tries (design §14,
/// curved corners): the quintic's inner control points lie `r·e` and
/// `2r·e` from its ends along the segments (`e` the reach), at most `1/2`.
pub const TUBE_BEND_HANDLES: [f64; 3] = [0.25, 0.35, 0.45];

/// The shares of the acceleration the chain rule leaves a curved corner's
/// profile that are tried (design §14, curved corners); the jerk gets what
/// is left at that acceleration. A corner entered and left at the same
/// speed cruises and tries only the first.
pub const TUBE_BEND_SHARES: [f64; 3] = [0.5, 0.25, 0.75];

/// The shares of the tolerance by which the curved corners' stage moves
/// every movable line sideways before its programme (design §14, curved
/// corners); the local search then moves each line on its own.
pub const TUBE_BEND_OFFSETS: [f64; 3] = [0.0, 0.5, 0.9];

/// Step 7 of the search (curved corners, lines moved sideways, design §14)
/// runs only on paths with at most this many interior way points: it
/// triples the search's time, and a longer path (the 33-point circle of
/// `tests/tube.rs`: 13.64 s against 16.52 s, but 228 s to plan against
/// 26 s, on a loaded machine) is a dense polyline, the spline's case.
pub const TUBE_BEND_CORNERS: usize = 8;

/// The largest handle of a curved corner (design §14, curved corners): its
/// two inner control points meet at the way point.
pub const TUBE_BEND_MAX_HANDLE: f64 = 0.5;

/// Samples of a curved corner's derivatives that tighten their bounds
/// (design §14, curved corners): between samples each is bounded through
/// the next derivative's bound.
pub const TUBE_BEND_BOUND_SAMPLES: usize = 64;

/// Samples of a curved corner's profile that prove it moves forwards only
/// (design §14, curved corners).
pub const TUBE_BEND_SAMPLES: usize = 128;

/// The corners of turning acceleration offered per way point (design §14, step 8):
/// these shares of the largest `α` ([`Planner::jerk_max`]); the local
/// search then moves `α` by the steps of [`TUBE_SEARCH_STEPS`].
pub const TUBE_JERK_SHARES: [f64; 7] = [1.0, 0.85, 0.7, 0.55, 0.4, 0.25, 0.1];

/// With each of [`TUBE_JERK_SHARES`], the lateral acceleration `μ` of a
/// corner of turning acceleration: these shares of the way from the
/// chord's `α·D/2` to the largest ([`Planner::mu_max`]).
pub const TUBE_JERK_LATERAL: [f64; 3] = [0.0, 0.5, 1.0];

/// Bisection steps for the peak speed of a line with an acceleration at
/// both ends (design §14, step 8, [`Planner::joined_line`]).
pub const TUBE_JOIN_BISECTIONS: usize = 16;

/// The local search's relative steps, one round each (design §14): each
/// corner tries its reach, its entry speed, its exit speed, both speeds and
/// (norm) its angle times `1 ± step`.
pub const TUBE_SEARCH_STEPS: [f64; 6] = [0.25, 0.125, 0.0625, 0.031_25, 0.015_625, 0.007_812_5];

/// The relative steps of the programme's polishing rounds (design §14):
/// each corner offers itself, stopping, and its reach and two speeds each
/// times `1 − step`, 1 or `1 + step` (27 combinations).
pub const TUBE_POLISH_STEPS: [f64; 2] = [0.15, 0.05];

/// How many times the local search runs; a cycle that does not shorten the
/// path ends it (design §14).
pub const TUBE_CYCLES: usize = 6;

/// Beside a spline plan that stays in the tube (design §14, dense
/// polylines), the corner search runs only when the path has at most this
/// many interior way points (it costs a fraction of a second per corner),
/// and the faster of the two plans is kept.
pub const TUBE_SPLINE_SEARCH_CORNERS: usize = 8;

/// The tolerance ladder (design §14): the search runs at `δ·r` for each
/// `r`, smallest first, and the fastest path is kept, so the path at `δ`
/// is never longer than the search's at `δ/2` or `3δ/4` (a path inside a
/// smaller tube is inside this one). The last rung is `δ` itself.
pub const TUBE_LADDER: [f64; 3] = [0.5, 0.75, 1.0];

/// Fewest samples of a corner's deviation bound.
pub const TUBE_MIN_SAMPLES: usize = 64;

/// Most samples of a corner's deviation bound (the bound's `A·h²/8` term
/// grows past its budget only for corners longer than a few hundred
/// `sqrt(tolerance/amax)`).
pub const TUBE_MAX_SAMPLES: usize = 4096;

/// Golden-section steps refining a corner's reported deviation.
pub const TUBE_GOLDEN_STEPS: usize = 40;

/// Golden-section steps refining each corner's reported deviation in the
/// final plan ([`Planner::refine_deviation`]): `0.618^80 ≈ 2e-17` of a
/// chord, below one ulp of its time.
pub const TUBE_FINAL_GOLDEN_STEPS: usize = 80;

/// The golden section's inner ratio, `(√5 − 1)/2`.
const GOLDEN: f64 = 0.618_033_988_749_894_8;

/// What a piece of a tube path is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum TubePieceKind {
    /// Along a segment, exactly on the polyline.
    #[default]
    Line,
    /// Around an interior way point, inside the tube (of zero duration
    /// where the path passes through the way point on a spline).
    Corner,
    /// One cubic span of a spline through the way points of a run, played
    /// by one 1-D profile of the run (design §14, dense polylines).
    Spline,
}

/// A corner's choice: reach `e`, entry and exit speeds, box angle `φ`, or
/// the handle of a curved corner, or a corner of turning acceleration's
/// `α` and `μ`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Corner {
    pub(crate) reach: f64,
    pub(crate) s_in: f64,
    pub(crate) s_out: f64,
    /// The box angle `φ` of a motion of design §10 (unused by a curved
    /// corner and by one of turning acceleration).
    pub(crate) angle: f64,
    /// A corner of turning acceleration's lateral acceleration `μ` at its
    /// middle, along `l = (u_2 − u_1)/|u_2 − u_1|` ([`Planner::jerk_choice`],
    /// design §14); 0 for every other corner.
    pub(crate) mu: f64,
    /// 0: a motion of design §10; else a curved corner (design §14,
    /// `bend.rs`) whose quintic has this handle `r` (`angle` unused).
    pub(crate) curve: f64,
    /// How far the incoming and outgoing segments' lines are moved sideways,
    /// along [`Planner::outward`] (design §14, curved corners): the
    /// corner's entry and exit points with them. 0 for a motion of §10; a
    /// line needs the same offset from the corners at both its ends.
    pub(crate) off_in: f64,
    pub(crate) off_out: f64,
    /// The acceleration along the incoming line at the entry point (the
    /// corner carries the line's braking in; 0: the line ends at `a = 0`).
    pub(crate) accel: f64,
    /// The acceleration along the outgoing line at the exit point (the
    /// corner hands the line its speeding up, design §14; 0: the line
    /// starts at `a = 0`). At most one of `accel`, `accel_out` is nonzero
    /// for a motion of §10 (it ends at zero acceleration, so one that
    /// carries acceleration out is planned backwards in time from its
    /// exit); both, `accel = −accel_out < 0`, is a corner of turning acceleration
    /// ([`Corner::is_jerk`]).
    pub(crate) accel_out: f64,
    /// The exit reach over the entry reach, less 1 (design §14, step 9: a
    /// corner of §10 may leave its way point farther along the outgoing
    /// segment than it joins it on the incoming one, where a short segment
    /// shared with the corner before caps its entry); 0 for every other
    /// choice, and for every corner of steps 1–8.
    pub(crate) skew: f64,
}

impl Corner {
    pub(crate) const STOP: Corner = Corner {
        reach: 0.0,
        s_in: 0.0,
        s_out: 0.0,
        angle: core::f64::consts::FRAC_PI_4,
        mu: 0.0,
        curve: 0.0,
        off_in: 0.0,
        off_out: 0.0,
        accel: 0.0,
        accel_out: 0.0,
        skew: 0.0,
    };

    pub(crate) fn is_stop(&self) -> bool {
        self.reach == 0.0
    }

    /// How far after its way point the corner rejoins its outgoing line
    /// (`reach` before it, along the incoming one): `reach·(1 + skew)`.
    pub(crate) fn exit_reach(&self) -> f64 {
        self.reach * (1.0 + self.skew)
    }

    /// A corner of turning acceleration (design §14, [`Planner::jerk_choice`]): the
    /// only choice that both carries braking in and hands speeding up out.
    pub(crate) fn is_jerk(&self) -> bool {
        self.accel < 0.0 && self.accel_out > 0.0
    }
}

/// Storage for one piece of a tube path: its motion (in its own frame), when
/// it starts and, for a corner, its deviation.
///
/// ```
/// use jerkplan::path::PathLimits;
/// use jerkplan::tube::{plan_tube, TubePiece, TubePieceKind};
/// use jerkplan::{Limits, Shape};
/// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
/// let mut storage = [TubePiece::default(); 3];
/// let path = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, 0.05, &mut storage).unwrap();
/// let [line, corner, _] = path.pieces() else { unreachable!() };
/// assert_eq!(corner.kind(), TubePieceKind::Corner);
/// assert_eq!(corner.start(), line.duration());
/// assert!(corner.deviation() <= 0.05);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TubePiece {
    pub(crate) kind: TubePieceKind,
    pub(crate) motion: Option<Motion>,
    pub(crate) start: f64,
    /// Where the motion's local coordinates start from.
    pub(crate) origin: [f64; MAX_AXES],
    /// The local axes (`local` of them) in path coordinates.
    pub(crate) frame: [[f64; MAX_AXES]; 2],
    /// 0: the motion's axes are the path's; 1 or 2: along `frame`.
    pub(crate) local: usize,
    /// The motion runs backwards in time (a line planned from its end, so
    /// that it may end with an acceleration: design §14).
    pub(crate) reversed: bool,
    pub(crate) dim: usize,
    pub(crate) corner: Corner,
    pub(crate) deviation: f64,
    pub(crate) deviation_bound: f64,
    /// A line's segment taken rest to rest (the stop-at-every-way-point
    /// baseline, design §14), so that a view of the storage knows it too;
    /// 0 for a corner.
    pub(crate) stop_duration: f64,
    /// A corner's candidates for the dynamic programme (`None`: not
    /// feasible) and, per candidate, the best candidate of the corner
    /// before it.
    pub(crate) candidates: [Option<Corner>; TUBE_CANDIDATES],
    pub(crate) back: [u8; TUBE_CANDIDATES],
    /// A spline span's cubic, where it starts in the spline parameter and
    /// how long it takes (design §14, dense polylines); the spline's solve
    /// also keeps its sweep in the way point slots.
    pub(crate) spline: Span,
    /// A curved corner's quintic (design §14, curved corners; `len` 0 for
    /// every other piece), played by `motion` in its parameter.
    pub(crate) bend: Bend,
    /// The corner of the fastest path of the tolerance ladder so far
    /// ([`TUBE_LADDER`]).
    pub(crate) kept: Corner,
}

impl TubePiece {
    /// A line or a corner.
    pub fn kind(&self) -> TubePieceKind {
        self.kind
    }

    /// The motion, in the piece's own coordinates (one axis along a line; a
    /// corner's plane under norm limits; the path's axes under per-axis
    /// limits and for a corner of turning acceleration, [`TubePiece::turning`];
    /// a curved corner's, like a spline span's, is the 1-D profile
    /// in its curve's parameter); `None` for a corner that stops at its way
    /// point. A line
    /// that ends braking and a corner that carries acceleration out are
    /// planned backwards in time (design §14): the piece at `t` is this
    /// motion at `T − t`, velocity and jerk negated ([`TubePiece::reversed`]).
    pub fn motion(&self) -> Option<&Motion> {
        self.motion.as_ref()
    }

    /// Whether [`TubePiece::motion`] runs backwards in time.
    ///
    /// ```
    /// use jerkplan::path::PathLimits;
    /// use jerkplan::tube::{plan_tube, TubePiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    /// let mut storage = [TubePiece::default(); 3];
    /// let path = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, 0.05, &mut storage).unwrap();
    /// // The first line starts at its way point, local position 0: at its
    /// // motion's start, or at its end if the motion runs backwards.
    /// let line = &path.pieces()[0];
    /// let m = line.motion().unwrap();
    /// let t0 = if line.reversed() { m.duration() } else { 0.0 };
    /// assert!(m.axis_at(0, t0).map_or(f64::NAN, |s| s.p).abs() < 1e-12);
    /// ```
    pub fn reversed(&self) -> bool {
        self.reversed
    }

    /// When the piece starts, from the path's start.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// How long the piece takes (0 for a stopped corner, and for a way
    /// point a spline passes through).
    pub fn duration(&self) -> f64 {
        if self.kind == TubePieceKind::Spline {
            return self.spline.duration;
        }
        self.motion.as_ref().map_or(0.0, Motion::duration)
    }

    /// A corner's largest distance from its two segments (design §14: in
    /// a planned path, to round-off, `Planner::refine_deviation`); for a
    /// line, how far it moves past its segment's ends (0 but for overshoots
    /// and `sine`'s retrograde start), exact, plus how far it is moved
    /// sideways.
    pub fn deviation(&self) -> f64 {
        self.deviation
    }

    /// A corner's proven bound on that distance between samples (at most
    /// the tolerance); for a line the same figure as
    /// [`TubePiece::deviation`] (exact, not sampled).
    pub fn deviation_bound(&self) -> f64 {
        self.deviation_bound
    }

    /// A corner's reach: how far before its way point, along its incoming
    /// segment, it leaves its line, and (but at a corner with skewed
    /// reaches, [`TubePiece::exit_reach`]) how far after it, along its
    /// outgoing one, it rejoins the next (0 when it stops there; on the
    /// polyline unless its lines are moved sideways,
    /// [`TubePiece::offsets`]); 0 for a line.
    pub fn reach(&self) -> f64 {
        self.corner.reach
    }

    /// How far after its way point, along its outgoing segment, a corner
    /// rejoins its line: [`TubePiece::reach`] but where the search skewed
    /// the two (design §14, step 9); 0 for a line and a stop.
    ///
    /// ```
    /// use jerkplan::path::PathLimits;
    /// use jerkplan::tube::{plan_tube, TubePiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    /// let mut storage = [TubePiece::default(); 3];
    /// let path = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, 0.05, &mut storage).unwrap();
    /// let corner = path.corners().next().unwrap();
    /// // Both within the segments (each of length 1).
    /// assert!(corner.reach() > 0.0 && corner.reach() <= 1.0);
    /// assert!(corner.exit_reach() > 0.0 && corner.exit_reach() <= 1.0);
    /// ```
    pub fn exit_reach(&self) -> f64 {
        self.corner.exit_reach()
    }

    /// A corner's entry and exit speeds along its two segments.
    pub fn speeds(&self) -> (f64, f64) {
        (self.corner.s_in, self.corner.s_out)
    }

    /// Whether a corner is a curved corner (design §14: a quintic played
    /// by a 1-D profile in its parameter, [`TubePiece::motion`]) rather
    /// than a motion of §10.
    ///
    /// ```
    /// use jerkplan::path::PathLimits;
    /// use jerkplan::tube::{plan_tube, TubePiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    /// let mut storage = [TubePiece::default(); 3];
    /// let path = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, 0.05, &mut storage).unwrap();
    /// assert!(!path.pieces()[0].curved()); // a line
    /// ```
    pub fn curved(&self) -> bool {
        self.bend.len > 0.0
    }

    /// Whether this is a corner of turning acceleration (design §14,
    /// acceleration carried through): entered braking, its acceleration
    /// turned by two legs of constant jerk, left speeding up (its lines
    /// carry the acceleration; constant-jerk only).
    ///
    /// ```
    /// use jerkplan::path::PathLimits;
    /// use jerkplan::tube::{plan_tube, TubePiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    /// let mut storage = [TubePiece::default(); 3];
    /// let path = plan_tube(&pts, 2, &lim, Shape::Sine, 0.05, &mut storage).unwrap();
    /// assert!(!path.pieces()[1].turning()); // constant-jerk only
    /// ```
    pub fn turning(&self) -> bool {
        self.kind == TubePieceKind::Corner && self.corner.is_jerk()
    }

    /// A corner of turning acceleration's acceleration at its middle
    /// instant, `μ`, across the turn (along `(u_2 − u_1)/|u_2 − u_1|`, the
    /// unit segment directions in and out; design §14, acceleration carried
    /// through); 0 for every other piece ([`TubePiece::turning`]).
    ///
    /// ```
    /// use jerkplan::path::PathLimits;
    /// use jerkplan::tube::{plan_tube, TubePiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// // A reversal: constant-jerk turns its acceleration there.
    /// let pts = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    /// let mut storage = [TubePiece::default(); 3];
    /// let path = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, 0.1, &mut storage).unwrap();
    /// let corner = &path.pieces()[1];
    /// assert!(corner.turning());
    /// assert!(corner.turn_acceleration() > 0.0 && corner.turn_acceleration() <= 2.0);
    /// assert_eq!(path.pieces()[0].turn_acceleration(), 0.0); // a line
    /// ```
    pub fn turn_acceleration(&self) -> f64 {
        if self.turning() {
            self.corner.mu
        } else {
            0.0
        }
    }

    /// How far a corner's incoming and outgoing lines are moved sideways
    /// off their segments (design §14; 0 on the polyline); 0 for a line,
    /// whose own offset is part of its [`TubePiece::deviation`].
    ///
    /// ```
    /// use jerkplan::path::PathLimits;
    /// use jerkplan::tube::{plan_tube, TubePiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    /// let mut storage = [TubePiece::default(); 3];
    /// let path = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, 0.05, &mut storage).unwrap();
    /// let (a, b) = path.pieces()[1].offsets();
    /// assert!(a.abs() < 0.05 && b.abs() < 0.05);
    /// ```
    pub fn offsets(&self) -> (f64, f64) {
        (self.corner.off_in, self.corner.off_out)
    }

    /// A line's (or a spline span's) segment taken from rest to rest
    /// (their sum is [`Tube::stop_duration`]); 0 for a corner.
    pub fn stop_duration(&self) -> f64 {
        self.stop_duration
    }

    /// Span of a spline run (design §14, dense polylines): the run's
    /// profile `m` in the spline parameter, the span's cubic, when it
    /// starts, its sampled and proven distance to the polyline.
    pub(crate) fn spline_span(
        m: Motion,
        span: Span,
        dim: usize,
        start: f64,
        deviation: f64,
        deviation_bound: f64,
    ) -> TubePiece {
        TubePiece {
            kind: TubePieceKind::Spline,
            motion: Some(m),
            start,
            dim,
            deviation,
            deviation_bound,
            spline: span,
            ..TubePiece::default()
        }
    }

    /// A way point a spline path passes through at `speed`, at `start`:
    /// a corner of zero duration and reach that reports the spline's
    /// distance to the polyline near it (sampled, and its spans' bound).
    pub(crate) fn spline_waypoint(
        point: [f64; MAX_AXES],
        dim: usize,
        start: f64,
        speed: f64,
        deviation: f64,
        deviation_bound: f64,
    ) -> TubePiece {
        TubePiece {
            kind: TubePieceKind::Corner,
            origin: point,
            start,
            dim,
            corner: Corner {
                s_in: speed,
                s_out: speed,
                ..Corner::STOP
            },
            deviation,
            deviation_bound,
            ..TubePiece::default()
        }
    }
}

impl Link for TubePiece {
    fn start(&self) -> f64 {
        self.start
    }

    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        let Some(m) = self.motion.as_ref() else {
            return;
        };
        if self.kind == TubePieceKind::Spline {
            // Its run's profile, read from the span's start in it.
            spline::eval(m, &self.spline, self.dim, t, p, v, a, j);
            return;
        }
        if self.bend.len > 0.0 {
            // A curved corner: its quintic at the profile's parameter.
            bend::eval(m, &self.bend, self.dim, t, p, v, a, j);
            return;
        }
        if self.local == 0 {
            if !self.reversed {
                m.at(t, p, v, a, j);
                return;
            }
            // A corner planned from its exit (design §14): x(T − t), so
            // velocity and jerk change sign.
            m.at(m.duration() - t, p, v, a, j);
            let d = self.dim;
            for x in v.iter_mut().take(d).chain(j.iter_mut().take(d)) {
                *x = -*x;
            }
            return;
        }
        let (mut q, mut qv, mut qa, mut qj) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let l = self.local.min(2);
        let t = if self.reversed { m.duration() - t } else { t };
        m.at(
            t,
            q.get_mut(..l).unwrap_or(&mut []),
            qv.get_mut(..l).unwrap_or(&mut []),
            qa.get_mut(..l).unwrap_or(&mut []),
            qj.get_mut(..l).unwrap_or(&mut []),
        );
        if self.reversed {
            // x(T − t): velocity and jerk change sign.
            for x in qv.iter_mut().chain(qj.iter_mut()) {
                *x = -*x;
            }
        }
        // Each output is written as far as it is long (up to the axis
        // count), on its own: a caller may pass an empty slice for a
        // quantity it does not want, as `Motion::at` allows.
        for k in 0..self.dim.min(MAX_AXES) {
            let (mut x, mut xv, mut xa, mut xj) = (self.origin[k], 0.0, 0.0, 0.0);
            for (m, f) in self.frame.iter().enumerate().take(l) {
                let fk = f.get(k).copied().unwrap_or(0.0);
                x += q[m] * fk;
                xv += qv[m] * fk;
                xa += qa[m] * fk;
                xj += qj[m] * fk;
            }
            for (out, y) in [&mut *p, &mut *v, &mut *a, &mut *j]
                .into_iter()
                .zip([x, xv, xa, xj])
            {
                if let Some(o) = out.get_mut(k) {
                    *o = y;
                }
            }
        }
    }
}

/// A planned tube path: a view of the caller's storage.
///
/// ```
/// use jerkplan::path::PathLimits;
/// use jerkplan::tube::{plan_tube, TubePiece};
/// use jerkplan::{Limits, Shape};
/// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
/// let mut storage = [TubePiece::default(); 3];
/// let path = plan_tube(&pts, 2, &lim, Shape::ConstantJerk, 0.05, &mut storage).unwrap();
/// assert!(path.duration() < path.stop_duration());
/// let mut p = [0.0; 2];
/// path.at(path.duration(), &mut p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
/// assert_eq!(p, [1.0, 1.0]);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Tube<'a> {
    points: &'a [f64],
    dim: usize,
    pieces: &'a [TubePiece],
    duration: f64,
    stop_duration: f64,
}

/// Plans a path of `dim` axes (1 to [`MAX_AXES`]) along the polyline
/// `points` (flat, `dim` numbers per way point, at least two) that never
/// leaves the tube of radius `tolerance` around it, at rest at the first
/// and last way point, under `limits` (norm or per axis), as fast as the
/// search of design §14 finds. `storage` needs `2·n − 3` pieces for `n` way
/// points (a line per segment, a corner per interior way point).
///
/// Never slower than stopping at every way point: that plan is the
/// baseline and every later change is kept only if it shortens the path.
/// Never longer than the search's path at `tolerance/2` or
/// `3·tolerance/4` ([`TUBE_LADDER`]: the search runs at each, the fastest
/// is kept); a larger tolerance in general is not guaranteed to be faster.
/// Bounded work, three times (once per rung), per corner: at most `12·3·12` candidate corners
/// ([`TUBE_START_SPEEDS`], [`TUBE_START_ANGLES`], [`TUBE_START_REACHES`])
/// and `TUBE_CANDIDATES²` lines for the programme; the same grid again,
/// three motions a try, if it left the corner stopped; `6·6·14` search
/// tries ([`TUBE_CYCLES`], [`TUBE_SEARCH_STEPS`]); and per polishing round
/// ([`TUBE_POLISH_STEPS`]) 27 corners, `TUBE_CANDIDATES²` lines and the
/// search's rounds once more; then up to `6·6·16` tries carrying
/// acceleration out. These bound the tries; most tries cost less than a
/// plan (design §14, planning time: a memo of the corners and lines
/// already timed, a lower bound on a corner's duration before its plan).
///
/// Dense polylines (design §14): first, splines through runs of way points
/// ([`crate::spline`]), each played by one 1-D profile or by stretches
/// with their own bounds joined at speed (at most
/// [`crate::spline::SPLINE_STRETCHES`]), split at sharp corners (at most
/// `n − 2` splits) and, where that is faster, where one span caps a run's
/// speed (at most [`crate::spline::SPLINE_TIME_SPLITS`]), each split one
/// `O(n)` solve; where runs meet at a sharp corner between straight
/// chains, the corner of the search above at speed where faster (a
/// programme over those corners, at most `TUBE_CANDIDATES²` run plans per
/// run); kept where some run is a spline and the whole is faster than
/// stopping. Where the chords lie on a few straight lines (at most
/// [`TUBE_SPLINE_SEARCH_CORNERS`] interior way points left when each
/// straight chain is merged into one segment, `O(n)`), the corner search
/// above also runs on that collapsed polyline, inside the tube shrunk by
/// how far the way points lie off it, and on that polyline's inset
/// polyline (its way points moved inside their corners) in the same
/// shrunk tube. Beside them the corner search above
/// runs on every way point only up to [`TUBE_SPLINE_SEARCH_CORNERS`]
/// interior way points, and the fastest plan is kept.
///
/// Errors: the way point checks of [`crate::path::plan_path`], a span
/// whose length overflows `f64` ([`Error::OutOfDomainAt`] naming `points`
/// and the span's second way point), a repeated
/// way point ([`Error::RepeatedWaypoint`]), a `tolerance` not finite or not
/// positive (naming `tolerance`), storage too short, per-axis limits of the
/// wrong length, or a stop-at-every-way-point line the planner refuses.
///
/// ```
/// use jerkplan::path::{AxisLimits, PathLimits};
/// use jerkplan::tube::{plan_tube, TubePiece};
/// use jerkplan::Shape;
/// let (v, a, j) = ([1.0, 2.0], [2.0, 4.0], [10.0, 10.0]);
/// let lim = PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
/// let pts = [0.0, 0.0, 1.0, 1.0, 2.0, 0.5, 3.0, 0.0];
/// let mut storage = [TubePiece::default(); 5];
/// let path = plan_tube(&pts, 2, &lim, Shape::Sine, 0.02, &mut storage).unwrap();
/// assert!(path.corners().all(|c| c.deviation_bound() <= 0.02));
/// ```
pub fn plan_tube<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &PathLimits<'_>,
    shape: Shape,
    tolerance: f64,
    storage: &'a mut [TubePiece],
) -> Result<Tube<'a>, Error> {
    let n = check(points, dim, limits, tolerance, storage.len())?;
    let plan = Planner {
        points,
        dim,
        limits,
        shape,
        tolerance,
        detour: None,
        n,
    };
    let count = 2 * n - 3;
    let pieces = storage.get_mut(..count).unwrap_or(&mut []);
    // A spline through every way point, played by one profile (design §14,
    // dense polylines), where it stays inside the tube and beats stopping.
    // The corner search below costs a fraction of a second per corner:
    // beside a spline it runs only on short paths, and the faster is kept.
    let dense = spline::Request {
        points,
        dim,
        limits,
        shape,
        tolerance,
        n,
    };
    let mut stop = 0.0;
    for i in 0..n - 1 {
        stop += plan.line(i, Corner::STOP, Corner::STOP)?.duration();
    }
    let stop_line = |i| plan.line(i, Corner::STOP, Corner::STOP).ok();
    // One curve inside the tube through the way points moved inside their
    // corners (design §14), for two turns or more (one is the corner
    // search's own case), searched first with the storage as scratch
    // (every plan below writes its own pieces afresh); kept only where it
    // is strictly faster than every other plan.
    let curve = if (2..=TUBE_CURVE_CORNERS).contains(&(n - 2)) {
        curve::search(&plan, pieces, stop)
    } else {
        None
    };
    // Shortcuts across the tube (design §14): where two segments that are
    // not neighbours pass within `2δ` of each other, the search on the
    // polyline that jumps from one to the other (skipping the way points
    // between) inside its own smaller tube, with the storage as scratch;
    // kept only where it is strictly faster than every other plan.
    let mut short: Option<(Collapsed, f64)> = None;
    if n - 2 <= TUBE_SPLINE_SEARCH_CORNERS {
        for c in shortcuts(&plan).into_iter().flatten() {
            if let Some(d) = plan_collapsed(&plan, &c, None, pieces, &TUBE_LADDER) {
                if d < stop && short.as_ref().is_none_or(|(_, b)| d < *b) {
                    short = Some((c, d));
                }
            }
        }
    }
    // The corner search on the inset polyline (design §14): its way points
    // moved inside their corners, in the tube that leaves; the fastest of
    // its shares, kept only where strictly faster than every other plan.
    // (`false`: the inset of the path's own polyline; `true`: of its
    // collapsed polyline, below.)
    let mut inner: Option<(Collapsed, f64, bool)> = None;
    if n > 2 && n - 2 <= TUBE_SPLINE_SEARCH_CORNERS {
        for share in TUBE_INSET_SHARES {
            let Some(c) = inset(&plan, share) else {
                continue;
            };
            if let Some(d) = plan_collapsed(&plan, &c, None, pieces, &TUBE_LADDER) {
                if d < stop && inner.as_ref().is_none_or(|(_, b, _)| d < *b) {
                    inner = Some((c, d, false));
                }
            }
        }
    }
    for p in pieces.iter_mut() {
        *p = TubePiece::default();
    }
    // Where runs meet at a sharp corner, this planner's corners (design
    // §14, runs joined at a sharp corner), on the three-point polyline of
    // way points `from`, `i`, `to` (the straight chains beside `i`, merged).
    let local = |i: usize, (from, to): (usize, usize)| {
        let mut pts = [0.0; 3 * MAX_AXES];
        for (slot, w) in [from, i, to].into_iter().enumerate() {
            for k in 0..dim.min(MAX_AXES) {
                pts[slot * dim + k] = points.get(w * dim + k).copied().unwrap_or(0.0);
            }
        }
        pts
    };
    let join_candidates = |i, ends| {
        let pts = local(i, ends);
        let at = Planner {
            points: pts.get(..3 * dim).unwrap_or(&[]),
            n: 3,
            ..plan
        };
        candidates(&at, 1, false, 0.0)
    };
    let join_corner = |i, ends, c| {
        let pts = local(i, ends);
        let at = Planner {
            points: pts.get(..3 * dim).unwrap_or(&[]),
            n: 3,
            ..plan
        };
        let mut piece = at.corner(1, c).ok()?;
        at.measure(1, &mut piece);
        if !(piece.deviation_bound <= tolerance) {
            return None;
        }
        // Its reported deviation to round-off, against the same straight
        // chains it was measured against (design §14; `finish` cannot,
        // knowing only the way point's own two chords).
        at.refine_deviation(1, &mut piece);
        Some(piece)
    };
    let joins = spline::Joins {
        candidates: &join_candidates,
        corner: &join_corner,
    };
    let spline = spline::plan(&dense, pieces, &stop_line, &joins).filter(|d| *d < stop);
    // A dense path of a few straight chains (design §14, sharp corners as
    // sparse corners): the search on its collapsed polyline, where its
    // corners may cut across many chords and its lines move sideways,
    // which a run on the polyline cannot.
    let few = collapse(&plan, TUBE_COLLAPSE_STRAIGHT, 0)
        .or_else(|| collapse(&plan, TUBE_COLLAPSE_SHARE, TUBE_COLLAPSE_BACKOFF));
    // The corner search on the inset of the collapsed polyline (design
    // §14, the corners on the inset polyline, of a collapsed polyline):
    // the collapsed polyline is the base path, inside the tube shrunk by
    // its `ε_c`; kept as the path's own inset plan is, only where
    // strictly faster than every other plan. Searched before the
    // collapsed plan, which is then left in the storage (the choice below
    // plans it again only where the search on every way point used it).
    if let Some(b) = few.as_ref() {
        for share in TUBE_INSET_SHARES {
            let Some(c) = inset_collapsed(&plan, b, share) else {
                continue;
            };
            if let Some(d) = plan_collapsed(&plan, &c, Some(b), pieces, &TUBE_LADDER) {
                if d < stop && inner.as_ref().is_none_or(|(_, o, _)| d < *o) {
                    inner = Some((c, d, true));
                }
            }
        }
    }
    let collapsed = few
        .as_ref()
        .and_then(|c| plan_collapsed(&plan, c, None, pieces, &TUBE_COLLAPSED_LADDER));
    // The corner search on every way point costs a fraction of a second
    // per corner: beside a spline or a collapsed plan it runs only on
    // short paths, and the fastest is kept.
    let searched =
        if (spline.is_none() && collapsed.is_none()) || n - 2 <= TUBE_SPLINE_SEARCH_CORNERS {
            ladder(&plan, pieces, &TUBE_LADDER)?;
            Some(pieces.iter().map(TubePiece::duration).sum::<f64>())
        } else {
            None
        };
    let other = searched.unwrap_or(f64::INFINITY);
    let splined = spline.is_some_and(|d| d < other);
    let best = if splined { spline } else { searched };
    let faster = |d: f64| curve.as_ref().filter(|c| c.duration < d);
    if let Some((c, d, on_few)) = inner.as_ref() {
        let others = [
            best,
            collapsed,
            curve.as_ref().map(|c| c.duration),
            short.as_ref().map(|s| s.1),
        ];
        if others.into_iter().flatten().all(|o| *d < o) {
            // The same plan again (the others used the storage).
            let base = few.as_ref().filter(|_| *on_few);
            plan_collapsed(&plan, c, base, pieces, &TUBE_LADDER).ok_or(Error::OutOfRange)?;
            return finish(&plan, points, storage, count, false);
        }
    }
    if let Some((c, d)) = short.as_ref() {
        let others = [
            best,
            collapsed,
            curve.as_ref().map(|c| c.duration),
            inner.as_ref().map(|s| s.1),
        ];
        if others.into_iter().flatten().all(|o| *d < o) {
            // The same plan again (the others used the storage).
            plan_collapsed(&plan, c, None, pieces, &TUBE_LADDER).ok_or(Error::OutOfRange)?;
            return finish(&plan, points, storage, count, false);
        }
    }
    if let (Some(c), Some(d)) = (few.as_ref(), collapsed) {
        if best.is_none_or(|b| d < b) {
            if let Some(k) = faster(d) {
                curve::write(&plan, k, pieces).ok_or(Error::OutOfRange)?;
                return finish(&plan, points, storage, count, false);
            }
            if searched.is_some() {
                // The same plan again (the search used the storage).
                plan_collapsed(&plan, c, None, pieces, &TUBE_COLLAPSED_LADDER)
                    .ok_or(Error::OutOfRange)?;
            }
            return finish(&plan, points, storage, count, false);
        }
    }
    if let Some(k) = faster(best.unwrap_or(f64::INFINITY)) {
        curve::write(&plan, k, pieces).ok_or(Error::OutOfRange)?;
        return finish(&plan, points, storage, count, false);
    }
    if splined && (searched.is_some() || few.is_some()) {
        // The same spline again (the others used the storage).
        spline::plan(&dense, pieces, &stop_line, &joins).ok_or(Error::OutOfRange)?;
    }
    finish(&plan, points, storage, count, !splined)
}

/// The search at `plan`'s tolerance times each of `rungs` (the last 1:
/// [`TUBE_LADDER`], or [`TUBE_COLLAPSED_LADDER`]), the fastest left in
/// `pieces` (design §14).
fn ladder(plan: &Planner<'_, '_>, pieces: &mut [TubePiece], rungs: &[f64]) -> Result<(), Error> {
    // The search at `δ` and at the smaller tolerances of the ladder, the
    // fastest kept (design §14): a plan inside a smaller tube is inside
    // this one, so the path at `δ` is never longer than the search's at
    // any `δ·r` of the ladder.
    let (mut best, mut best_rung) = (f64::INFINITY, 0usize);
    // The tries' memo (design §14, planning time), shared by the rungs: a
    // corner's duration does not depend on the tolerance (its verdict and
    // a line's do, and are kept per tolerance).
    let memo = Memo::new();
    for (rung, &r) in rungs.iter().enumerate() {
        let at = Planner {
            tolerance: plan.tolerance * r,
            ..*plan
        };
        // A rung whose tolerance underflows to 0 (a tolerance of a few
        // subnormals, 5e-324 each: a tube line of 6e-323 at a tenth of its
        // length) has no tube to plan in; the last rung (`r = 1`) is the
        // tolerance itself, positive (`check`).
        if !(at.tolerance > 0.0) && rung + 1 != rungs.len() {
            continue;
        }
        let d = search_all(&at, &memo, pieces)?;
        if d < best {
            (best, best_rung) = (d, rung);
            for p in pieces.iter_mut() {
                p.kept = p.corner;
            }
        }
    }
    if best_rung + 1 != rungs.len() {
        // Planned again from the kept corners with the rung's planner: the
        // same inputs, so the same pieces (deterministic).
        let r = rungs.get(best_rung).copied().unwrap_or(1.0);
        let at = Planner {
            tolerance: plan.tolerance * r,
            ..*plan
        };
        for p in pieces.iter_mut() {
            p.corner = p.kept;
        }
        replan(&at, pieces);
    }
    Ok(())
}

/// Way points of a collapsed polyline at most (design §14, sharp corners
/// as sparse corners): the corner search's limit beside a spline
/// ([`TUBE_SPLINE_SEARCH_CORNERS`] interior ones) and the two ends.
const COLLAPSED_POINTS: usize = TUBE_SPLINE_SEARCH_CORNERS + 2;

/// The tolerance ladder of the search on a collapsed polyline (design
/// §14): finer than [`TUBE_LADDER`], since the search is uneven in the
/// tolerance (the closed square's five corners: 5.6267 s at 0.0485,
/// 4.9997 s at 0.0475, 5.0451 s at 0.05) and a collapsed polyline has few
/// corners.
pub const TUBE_COLLAPSED_LADDER: [f64; 8] = [0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1.0];

/// Way points before a loose chain's end that [`collapse`] also tries as
/// its end (design §14).
pub const TUBE_COLLAPSE_BACKOFF: usize = 16;

/// A path's polyline with its straight chains merged into one segment
/// each (design §14, sharp corners as sparse corners): its way points, which
/// of the path's way points they are, and how far the path's way points
/// lie from the merged segments (the real polyline is within that of them).
#[derive(Clone, Copy)]
struct Collapsed {
    points: [f64; COLLAPSED_POINTS * MAX_AXES],
    index: [usize; COLLAPSED_POINTS],
    m: usize,
    eps: f64,
    /// A shortcut across the tube ([`shortcut`]) from segment `s` to
    /// segment `e` (`Some((s, e))`): its pieces are measured against the
    /// path's own segments in order ([`Detour`]), its two new segments
    /// within `eps` of segments `s` and `e`; `None` for merged straight
    /// chains (every piece inside the tube shrunk by `eps`).
    shortcut: Option<(usize, usize)>,
    /// The inset polyline ([`inset`]): its way points moved inside their
    /// corners, each of its segments within `eps` of the path's segment of
    /// the same index; its corners are measured against the path's own
    /// segments ([`Detour::every`]).
    inset: bool,
}

/// The distance from `x` to the segment from `a` to `b` (every axis: the
/// coordinates past the path's dimension are 0).
pub(crate) fn segment_distance(
    a: &[f64; MAX_AXES],
    b: &[f64; MAX_AXES],
    x: &[f64; MAX_AXES],
) -> f64 {
    let (mut ab, mut ax) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
    for k in 0..MAX_AXES {
        ab[k] = b[k] - a[k];
        ax[k] = x[k] - a[k];
    }
    let den = dot(&ab, &ab);
    let t = if den > 0.0 {
        (dot(&ax, &ab) / den).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut r = 0.0;
    for k in 0..MAX_AXES {
        let e = ax[k] - t * ab[k];
        r += e * e;
    }
    sqrt(r)
}

/// The parameter in `[0, 1]` of the point of the segment from `a` to `b`
/// nearest `x`, over the first `d` axes (the others zero in all three
/// points), with the segment's and `x`'s offsets from `a` on those axes.
fn segment_foot_in(
    a: &[f64; MAX_AXES],
    b: &[f64; MAX_AXES],
    x: &[f64; MAX_AXES],
    d: usize,
) -> (f64, [f64; MAX_AXES], [f64; MAX_AXES]) {
    let (mut ab, mut ax) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
    let (mut den, mut along) = (0.0, 0.0);
    for k in 0..d.min(MAX_AXES) {
        ab[k] = b[k] - a[k];
        ax[k] = x[k] - a[k];
        den += ab[k] * ab[k];
        along += ax[k] * ab[k];
    }
    let t = if den > 0.0 {
        (along / den).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (t, ab, ax)
}

/// [`segment_distance`] summed over the first `d` axes only (the others
/// zero in all three points: the same to the bit).
fn segment_distance_in(
    a: &[f64; MAX_AXES],
    b: &[f64; MAX_AXES],
    x: &[f64; MAX_AXES],
    d: usize,
) -> f64 {
    let (t, ab, ax) = segment_foot_in(a, b, x, d);
    let mut r = 0.0;
    for k in 0..d.min(MAX_AXES) {
        let e = ax[k] - t * ab[k];
        r += e * e;
    }
    sqrt(r)
}

/// Whether way points `a` to `e` of `plan` make one straight chain: every
/// way point between within `limit` of the segment from `a` to `e`, each
/// farther along it than the last (so a reversal is not one); the largest
/// such distance.
fn chain_off(plan: &Planner<'_, '_>, a: usize, e: usize, limit: f64) -> Option<f64> {
    let (p, q) = (plan.point(a), plan.point(e));
    let mut u = [0.0; MAX_AXES];
    for k in 0..MAX_AXES {
        u[k] = q[k] - p[k];
    }
    let len2 = dot(&u, &u);
    let (mut last, mut eps) = (0.0, 0.0f64);
    for w in a + 1..e {
        let x = plan.point(w);
        let mut d = [0.0; MAX_AXES];
        for k in 0..MAX_AXES {
            d[k] = x[k] - p[k];
        }
        let along = dot(&d, &u);
        let off = segment_distance(&p, &q, &x);
        if !(along > last && along < len2 && off <= limit) {
            return None;
        }
        (last, eps) = (along, eps.max(off));
    }
    Some(eps)
}

/// `plan`'s polyline collapsed (design §14, sharp corners as sparse
/// corners): from each kept way point `a`, the chain's end is the next
/// kept way point, found by doubling the chain while [`chain_off`] holds
/// within `share` of the tolerance, then bisecting between the last that
/// held and the first that did not; then, of that end and the `backoff`
/// way points before it, the one whose chain lies closest to its segment
/// (a loose `share` lets a chain run on a little past a sharp corner,
/// cutting it; an exact one needs none). `None` unless it merges
/// something and keeps an interior way point (a straight path is its one
/// segment already, the spline's), or past [`COLLAPSED_POINTS`]. Bounded
/// work: at most `COLLAPSED_POINTS` chains, each `O(log n)` checks of
/// `O(n)`, and the backoff's.
fn collapse(plan: &Planner<'_, '_>, share: f64, backoff: usize) -> Option<Collapsed> {
    let (n, dim) = (plan.n, plan.dim.min(MAX_AXES));
    let limit = share * plan.tolerance;
    let mut c = Collapsed {
        points: [0.0; COLLAPSED_POINTS * MAX_AXES],
        index: [0; COLLAPSED_POINTS],
        m: 1,
        eps: 0.0,
        shortcut: None,
        inset: false,
    };
    let p0 = plan.point(0);
    for (slot, x) in c.points.iter_mut().zip(p0.iter().take(dim)) {
        *slot = *x;
    }
    let mut a = 0;
    while a + 1 < n {
        // One chord is a chain; double while the chain holds.
        let (mut good, mut eps, mut bad, mut step) = (a + 1, 0.0f64, n, 1);
        while good + 1 < n {
            let e = (good + step).min(n - 1);
            match chain_off(plan, a, e, limit) {
                Some(off) => (good, eps, step) = (e, off, 2 * step),
                None => {
                    bad = e;
                    break;
                }
            }
        }
        while bad - good > 1 {
            let mid = good + (bad - good) / 2;
            match chain_off(plan, a, mid, limit) {
                Some(off) => (good, eps) = (mid, off),
                None => bad = mid,
            }
        }
        for e in (a + 1..good).rev().take(backoff) {
            if let Some(off) = chain_off(plan, a, e, limit).filter(|off| *off < eps) {
                (good, eps) = (e, off);
            }
        }
        c.eps = c.eps.max(eps);
        let slot = c.index.get_mut(c.m)?;
        *slot = good;
        let b = plan.point(good);
        for (out, x) in c.points.iter_mut().skip(c.m * dim).zip(b.iter().take(dim)) {
            *out = *x;
        }
        c.m += 1;
        a = good;
    }
    (c.m >= 3 && c.m < n).then_some(c)
}

/// The least share of the tolerance a shortcut leaves its lines (design
/// §14, shortcuts across the tube, in order): a shortcut whose jump point
/// is `m` from the segments it joins and skips is tried only where
/// `δ − m` is at least this share of `δ`.
pub const TUBE_SHORTCUT_MIN_SHARE: f64 = 0.25;

/// Shortcuts tried at most per path, the smallest `m` first (design §14,
/// shortcuts across the tube): each is one search with its ladder.
pub const TUBE_SHORTCUTS: usize = 2;

/// Golden-section steps to the closest pass of two segments (design §14,
/// shortcuts across the tube): `0.618^100 ≈ 1e-21` of the segment.
const TUBE_SHORTCUT_STEPS: usize = 100;

/// Steps of the search for a shortcut's jump point (design §14, shortcuts
/// across the tube, in order): the point nearest to the farthest of the
/// segments it joins and skips, by a subgradient method.
pub const TUBE_SHORTCUT_CENTRE_STEPS: usize = 4000;

/// The point within the least largest distance `m` of segments `s ..= e`
/// of `plan`'s polyline, from `x` on (design §14, shortcuts across the
/// tube, in order): `f(y) = max_j dist(y, segment j)` is convex (each
/// distance to a convex set is), and its subgradient at `y` is the unit
/// vector from the farthest segment's nearest point `q` to `y`; the
/// steps `y ← y + (q − y)/(t + 2)` are subgradient steps of length
/// `f(y)/(t + 2)` (square-summable, not summable: they converge), the
/// Bădoiu–Clarkson iteration for the centre of a set of convex sets.
/// Bounded ([`TUBE_SHORTCUT_CENTRE_STEPS`]), the best point seen kept
/// (a subgradient method is not monotone); what it returns is checked
/// where it is used (its `m` measured there), so its accuracy only
/// decides how much of the tube the shortcut leaves its lines.
fn shortcut_centre(
    plan: &Planner<'_, '_>,
    s: usize,
    e: usize,
    mut x: [f64; MAX_AXES],
) -> ([f64; MAX_AXES], f64) {
    let dim = plan.dim.min(MAX_AXES);
    let farthest = |y: &[f64; MAX_AXES]| {
        let mut far = (0.0f64, s);
        for j in s..=e {
            let d = segment_distance_in(&plan.point(j), &plan.point(j + 1), y, dim);
            if !(d <= far.0) {
                far = (d, j);
            }
        }
        far
    };
    let mut best = (x, farthest(&x).0);
    for t in 0..TUBE_SHORTCUT_CENTRE_STEPS {
        let (d, j) = farthest(&x);
        if d < best.1 {
            best = (x, d);
        }
        if !(d > 0.0) {
            break;
        }
        // The farthest segment's nearest point to `x`.
        let (a, b) = (plan.point(j), plan.point(j + 1));
        let (u, ab, _) = segment_foot_in(&a, &b, &x, dim);
        let step = 1.0 / (t as f64 + 2.0);
        for k in 0..dim {
            let q = a[k] + u * ab[k];
            x[k] += (q - x[k]) * step;
        }
    }
    best
}

/// The shortcut across the tube from segment `s` to segment `e ≥ s + 2`
/// of `plan`'s polyline, in order (design §14, shortcuts across the
/// tube): where the two segments pass closer than `2δ`, the jump point
/// `X` within the least largest distance `m` of every segment `s ..= e`
/// ([`shortcut_centre`], from the midpoint of the two segments' closest
/// pass), and the polyline `p_0 … p_s, X, p_{e+1} … p_{n−1}`. `[p_s, X]`
/// has both ends within `m` of segment `s` (`p_s` on it) and
/// `[X, p_{e+1}]` both within `m` of segment `e`, and a capsule is
/// convex: so every point within `δ − m` of `[p_s, X]` is within `δ` of
/// segment `s`, and likewise for `[X, p_{e+1}]` and segment `e`. `X`
/// takes way point `s + 1`'s slot; way points `s + 2 … e` are passed on
/// the way. `None` where `δ − m` is less than
/// [`TUBE_SHORTCUT_MIN_SHARE`] of `δ` (so no point is within `δ` of every
/// segment skipped: a loop is not cut), or a new segment is shorter than
/// `δ` (a corner needs room).
fn shortcut(plan: &Planner<'_, '_>, s: usize, e: usize) -> Option<Collapsed> {
    let (n, dim) = (plan.n, plan.dim.min(MAX_AXES));
    if !(e >= s + 2 && e + 1 < n && n - (e - s) <= COLLAPSED_POINTS) {
        return None;
    }
    let (a, b) = (plan.point(s), plan.point(s + 1));
    let (c, d) = (plan.point(e), plan.point(e + 1));
    let at = |t: f64| {
        let mut x = [0.0; MAX_AXES];
        for k in 0..dim {
            x[k] = a[k] + t * (b[k] - a[k]);
        }
        x
    };
    // The distance from a point moving along segment `s` to segment `e`
    // (a convex set) is convex in its parameter: a golden-section search
    // finds its least.
    let gap = |t: f64| segment_distance_in(&c, &d, &at(t), dim);
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..TUBE_SHORTCUT_STEPS {
        let (m1, m2) = (hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo));
        if gap(m1) < gap(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    let x = at(0.5 * (lo + hi));
    // Half the gap bounds `m` from below: a pair too far apart is left
    // before the centre's search.
    if !(plan.tolerance - 0.5 * gap(0.5 * (lo + hi)) >= TUBE_SHORTCUT_MIN_SHARE * plan.tolerance) {
        return None;
    }
    // Its foot on segment `e`, then the midpoint.
    let (t, cd, _) = segment_foot_in(&c, &d, &x, dim);
    let mut mid = [0.0; MAX_AXES];
    for k in 0..dim {
        mid[k] = 0.5 * (x[k] + c[k] + t * cd[k]);
    }
    let (m, _) = shortcut_centre(plan, s, e, mid);
    // `m` measured at `X` itself (whatever the search's round-off), and
    // raised by a relative 1e-12 for the round-off of the distances.
    let eps = (s..=e).fold(0.0f64, |f, j| {
        f.max(segment_distance_in(
            &plan.point(j),
            &plan.point(j + 1),
            &m,
            dim,
        ))
    });
    let eps = eps * (1.0 + TUBE_SHORTCUT_DISTANCE_RELATIVE) + f64::MIN_POSITIVE;
    if !(plan.tolerance - eps >= TUBE_SHORTCUT_MIN_SHARE * plan.tolerance) {
        return None;
    }
    let room = |p: &[f64; MAX_AXES]| {
        let mut r = 0.0;
        for k in 0..dim {
            r += (p[k] - m[k]) * (p[k] - m[k]);
        }
        sqrt(r) >= plan.tolerance
    };
    if !(room(&plan.point(s)) && room(&d)) {
        return None;
    }
    let mut out = Collapsed {
        points: [0.0; COLLAPSED_POINTS * MAX_AXES],
        index: [0; COLLAPSED_POINTS],
        m: 0,
        eps,
        shortcut: Some((s, e)),
        inset: false,
    };
    let ways = (0..=s).chain(core::iter::once(usize::MAX)).chain(e + 1..n);
    for w in ways {
        let (p, index) = if w == usize::MAX {
            (m, s + 1)
        } else {
            (plan.point(w), w)
        };
        *out.index.get_mut(out.m)? = index;
        for (slot, x) in out
            .points
            .iter_mut()
            .skip(out.m * dim)
            .zip(p.iter().take(dim))
        {
            *slot = *x;
        }
        out.m += 1;
    }
    Some(out)
}

/// The shares of each turn's largest cut by which [`inset`] moves the way
/// points inside their corners (design §14, the corners on the inset
/// polyline; measured on the random 4-D and 5-D paths at δ = 0.2: 0.75
/// and 0.8 best, 0.5 and 0.95 worse on all four).
pub const TUBE_INSET_SHARES: [f64; 1] = [0.8];

/// The polyline of `plan`'s way points moved inside their corners (design
/// §14, the corners on the inset polyline): interior way point `p_i`,
/// turning between the unit directions `u_{i−1}` and `u_i`, moves to
/// `q_i = p_i + share·c_i·l_i`, `l_i` the turn's inner lateral
/// `(u_i − u_{i−1})/|u_i − u_{i−1}|` and `c_i = δ/cos(θ_i/2)` (at most the
/// shorter of its segments) the depth at which `q_i` is `δ` from both
/// segments' lines; the ends stay. Its segment `i`, `[q_i, q_{i+1}]`, has
/// both ends within `ε` of the path's segment `i` (`ε` measured, the
/// largest of those distances), and a capsule is convex, so a line within
/// `δ − ε` of it is within `δ` of segment `i` (the triangle inequality);
/// its corners are measured against the path's own two segments at `δ`
/// ([`Detour::every`]). `None` where no way point moves, a moved segment
/// has no length, or no tube is left for the lines.
fn inset(plan: &Planner<'_, '_>, share: f64) -> Option<Collapsed> {
    let (n, dim) = (plan.n, plan.dim.min(MAX_AXES));
    if !(3..=COLLAPSED_POINTS).contains(&n) {
        return None;
    }
    let mut out = Collapsed {
        points: [0.0; COLLAPSED_POINTS * MAX_AXES],
        index: [0; COLLAPSED_POINTS],
        m: n,
        eps: 0.0,
        shortcut: None,
        inset: true,
    };
    let mut moved = false;
    for i in 0..n {
        *out.index.get_mut(i)? = i;
        let p = plan.point(i);
        let mut q = p;
        if i > 0 && i + 1 < n {
            let (a, b) = (plan.point(i - 1), plan.point(i + 1));
            let (mut u1, mut u2) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
            for k in 0..dim {
                u1[k] = p[k] - a[k];
                u2[k] = b[k] - p[k];
            }
            let (l1, l2) = (sqrt(dot(&u1, &u1)), sqrt(dot(&u2, &u2)));
            if !(l1 > 0.0 && l2 > 0.0) {
                return None;
            }
            let (mut l, mut sum) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
            for k in 0..dim {
                l[k] = u2[k] / l2 - u1[k] / l1;
                sum[k] = u2[k] / l2 + u1[k] / l1;
            }
            let d = sqrt(dot(&l, &l));
            // `|u_1 + u_2|/2 = cos(θ/2)`; a collinear way point (or a
            // reversal, which has no inside) stays.
            let half = 0.5 * sqrt(dot(&sum, &sum));
            if d > COLLINEAR_TOLERANCE && half > COLLINEAR_TOLERANCE {
                let c = (plan.tolerance / half).min(l1).min(l2);
                for k in 0..dim {
                    q[k] = p[k] + share * c * l[k] / d;
                }
                moved = true;
            }
        }
        for (slot, x) in out.points.iter_mut().skip(i * dim).zip(q.iter().take(dim)) {
            *slot = *x;
        }
    }
    if !moved {
        return None;
    }
    let q = |i: usize| {
        let mut x = [0.0; MAX_AXES];
        for (k, v) in x.iter_mut().enumerate().take(dim) {
            *v = out.points.get(i * dim + k).copied().unwrap_or(0.0);
        }
        x
    };
    // `ε` measured at the moved points themselves, raised by a relative
    // 1e-12 for the round-off of the distances (as a shortcut's `m`).
    let mut eps = 0.0f64;
    for i in 0..n - 1 {
        let (a, b) = (plan.point(i), plan.point(i + 1));
        eps = eps
            .max(segment_distance_in(&a, &b, &q(i), dim))
            .max(segment_distance_in(&a, &b, &q(i + 1), dim));
        // A moved segment too short for a corner at each end is left.
        let (x, y) = (q(i), q(i + 1));
        let mut len = 0.0;
        for k in 0..dim {
            len += (y[k] - x[k]) * (y[k] - x[k]);
        }
        if !(sqrt(len) > 0.0) {
            return None;
        }
    }
    out.eps = eps * (1.0 + TUBE_SHORTCUT_DISTANCE_RELATIVE) + f64::MIN_POSITIVE;
    (plan.tolerance - out.eps > 0.0).then_some(out)
}

/// The inset polyline ([`inset`]) of the collapsed polyline `b` of
/// `plan`'s path (design §14, the corners on the inset polyline, of a
/// collapsed polyline): `b`'s way points are the base path, its tube the
/// path's shrunk by `b.eps` (`ε_c`: every point of a merged chain is
/// within it of the chain's collapsed segment, and every point of that
/// segment within it of the chain, so a motion within `δ − ε_c` of `b`'s
/// polyline is within `δ` of the path's); its way points stand for the
/// path's way points `b.index`. Planned by [`plan_collapsed`] with `b` as
/// its base. `None` for a shortcut's or an inset polyline as `b`, where
/// `ε_c` leaves no tube, or where [`inset`] moves nothing.
fn inset_collapsed(plan: &Planner<'_, '_>, b: &Collapsed, share: f64) -> Option<Collapsed> {
    if b.shortcut.is_some() || b.inset {
        return None;
    }
    let base = Planner {
        points: b.points.get(..b.m * plan.dim)?,
        n: b.m,
        tolerance: plan.tolerance - b.eps,
        detour: None,
        ..*plan
    };
    if !(base.tolerance > 0.0) {
        return None;
    }
    let mut c = inset(&base, share)?;
    c.index = b.index;
    Some(c)
}

/// Up to [`TUBE_SHORTCUTS`] shortcuts of `plan`'s polyline ([`shortcut`]),
/// the smallest `m` first: bounded work, `O(n²)` pairs of segments, each
/// one golden-section search, and the centre's search where their gap
/// allows.
fn shortcuts(plan: &Planner<'_, '_>) -> [Option<Collapsed>; TUBE_SHORTCUTS] {
    let mut out: [Option<Collapsed>; TUBE_SHORTCUTS] = [None; TUBE_SHORTCUTS];
    if plan.n > COLLAPSED_POINTS + 1 {
        return out;
    }
    for s in 0..plan.n.saturating_sub(1) {
        for e in s + 2..plan.n.saturating_sub(1) {
            let Some(c) = shortcut(plan, s, e) else {
                continue;
            };
            // Insert by `m`, the smallest first.
            let mut item = Some(c);
            for slot in out.iter_mut() {
                let better = match (&item, &*slot) {
                    (Some(a), Some(b)) => a.eps < b.eps,
                    (Some(_), None) => true,
                    _ => false,
                };
                if better {
                    core::mem::swap(slot, &mut item);
                }
            }
        }
    }
    out
}

/// The closest pass of `piece` (a line or a corner, in its own time) to
/// `x`: the distance, the speed and the position there, from
/// [`TUBE_MIN_SAMPLES`] samples refined by a golden section search around
/// the closest; `None` for a piece of zero duration.
fn nearest_pass(piece: &TubePiece, x: &[f64; MAX_AXES]) -> Option<(f64, f64, [f64; MAX_AXES])> {
    let t_end = piece.duration();
    if piece.motion.is_none() || !(t_end > 0.0) {
        return None;
    }
    let (mut p, mut v, mut scratch) = ([0.0; MAX_AXES], [0.0; MAX_AXES], [[0.0; MAX_AXES]; 2]);
    let mut dist = |t: f64| {
        let [a, j] = &mut scratch;
        piece.eval(t, &mut p, &mut v, a, j);
        let mut r = 0.0;
        for k in 0..piece.dim.min(MAX_AXES) {
            r += (p[k] - x[k]) * (p[k] - x[k]);
        }
        (sqrt(r), sqrt(dot(&v, &v)), p)
    };
    let h = t_end / TUBE_MIN_SAMPLES as f64;
    let (mut best, mut best_t) = (dist(0.0), 0.0);
    for k in 1..=TUBE_MIN_SAMPLES {
        let t = (h * k as f64).min(t_end);
        let here = dist(t);
        if here.0 < best.0 {
            (best, best_t) = (here, t);
        }
    }
    let (mut lo, mut hi) = ((best_t - h).max(0.0), (best_t + h).min(t_end));
    for _ in 0..TUBE_GOLDEN_STEPS {
        let (m1, m2) = (hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo));
        let (f1, f2) = (dist(m1), dist(m2));
        for f in [f1, f2] {
            if f.0 < best.0 {
                best = f;
            }
        }
        if f1.0 < f2.0 {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    Some(best)
}

/// The search with its ladder ([`ladder`]) on the collapsed polyline `c`
/// of `plan`'s path, inside the tube shrunk by `c.eps` (so inside the real
/// one), written into the path's slots (design §14, sharp corners as
/// sparse corners): each merged segment's line in the slot of its first
/// segment, each corner in its way point's, every other slot of zero
/// duration: a line with no motion, or a way point passed on the way
/// (reporting the speed of the closest pass to it, [`nearest_pass`], the
/// distance there to the merged segments of the piece that makes it, and
/// that piece's bound). The path's duration; `None`
/// where the search fails. `base`: where `c` is the inset of a collapsed
/// polyline ([`inset_collapsed`]), that collapsed polyline, against whose
/// segments `c`'s pieces are measured at `δ − ε_c` and whose `ε_c` then
/// raises their figures (design §14, the corners on the inset polyline,
/// of a collapsed polyline); `None` otherwise.
fn plan_collapsed(
    plan: &Planner<'_, '_>,
    c: &Collapsed,
    base: Option<&Collapsed>,
    pieces: &mut [TubePiece],
    rungs: &[f64],
) -> Option<f64> {
    let (m, n, dim) = (c.m, plan.n, plan.dim);
    // Merged chains: every piece inside the tube shrunk by `ε`, its figures
    // raised by `ε` after. A shortcut: every piece measured against the
    // path's own segments at `δ`, in order, the lines on its two new
    // segments within `δ − m` of them (design §14, shortcuts across the
    // tube, in order).
    let (tolerance, detour, raise) = match c.shortcut {
        // The inset polyline: every corner measured against the path's own
        // segments at `δ`, every line within `ε` of its segment besides
        // (design §14, the corners on the inset polyline). The inset of a
        // collapsed polyline `b` ([`inset_collapsed`]): the same against
        // `b`'s segments at `δ − ε_c`, its figures raised by `ε_c` after
        // (design §14, the corners on the inset polyline, of a collapsed
        // polyline).
        _ if c.inset => {
            let (path, over) = match base {
                Some(b) => (b.points.get(..b.m * dim)?, b.eps),
                None => (plan.points, 0.0),
            };
            let delta = plan.tolerance - over;
            (
                delta,
                Some(Detour {
                    path,
                    s: 0,
                    e: 0,
                    inset: c.eps,
                    delta,
                    every: true,
                }),
                over,
            )
        }
        Some((s, e)) => (
            plan.tolerance,
            Some(Detour {
                path: plan.points,
                s,
                e,
                inset: c.eps,
                delta: plan.tolerance,
                every: false,
            }),
            0.0,
        ),
        None => (plan.tolerance - c.eps, None, c.eps),
    };
    if !(tolerance > 0.0) {
        return None;
    }
    let at = Planner {
        points: c.points.get(..m * dim)?,
        n: m,
        tolerance,
        detour,
        ..*plan
    };
    let count = 2 * m - 3;
    // A shortcut's lines need more than `m` of the tolerance: its rungs
    // are those of `rungs` over what is left, `m + r·(δ − m)`.
    let mut own = [1.0; TUBE_COLLAPSED_LADDER.len()];
    let rungs = if c.shortcut.is_some() || c.inset {
        let share = c.eps / tolerance;
        for (slot, r) in own.iter_mut().zip(rungs) {
            *slot = share + r * (1.0 - share);
        }
        own.get(..rungs.len().min(own.len()))?
    } else {
        rungs
    };
    ladder(&at, pieces.get_mut(..count)?, rungs).ok()?;
    // Each corner's reported deviation to round-off against its merged
    // segments (`finish` knows only the path's short chords), then raised,
    // with every bound, by how far the path's way points are from them.
    for (k, piece) in pieces.iter_mut().take(count).enumerate() {
        if k % 2 == 1 {
            at.refine_deviation(k.div_ceil(2), piece);
        }
        piece.deviation += raise;
        piece.deviation_bound += raise;
    }
    let index = c.index.get(..m)?;
    let slot = |k: usize| {
        let w = index.get(k.div_ceil(2)).copied().unwrap_or(0);
        if k % 2 == 0 {
            2 * w
        } else {
            2 * w - 1
        }
    };
    // From the last piece on: each one's slot is at or after its own.
    for k in (0..count).rev() {
        let piece = *pieces.get(k)?;
        *pieces.get_mut(slot(k))? = piece;
    }
    let mut j = 0;
    for w in 0..n - 1 {
        if index.get(j + 1) == Some(&w) {
            j += 1;
        }
        let (first, next) = (*index.get(j)?, *index.get(j + 1)?);
        if w == first {
            continue;
        }
        *pieces.get_mut(2 * w)? = TubePiece {
            kind: TubePieceKind::Line,
            origin: plan.point(w),
            dim,
            ..TubePiece::default()
        };
        // Way point `w` is passed by line `j`, or by a corner at either
        // end of it (collapsed way points `j`, `j + 1`) whose reach covers
        // `w`; its deviation there is the distance to that piece's merged
        // segments (raised by `ε`), within the piece's bound (on the inset
        // of a collapsed polyline, to the collapsed segments it is measured
        // against, raised by `ε_c`).
        let x = plan.point(w);
        let mut pass: Option<(f64, f64, f64, f64)> = None;
        let line = (2 * first, (j + 1, true));
        let before = (first > 0).then(|| (2 * first - 1, (j, false)));
        let after = (next < n - 1).then(|| (2 * next - 1, (j + 1, false)));
        for (s, (at_point, is_line)) in [Some(line), before, after].into_iter().flatten() {
            let Some(piece) = pieces.get(s) else {
                continue;
            };
            if let Some((d, speed, y)) = nearest_pass(piece, &x) {
                if pass.is_none_or(|p| d < p.0) {
                    let (d1, d2) = at.distances(at_point, &y);
                    let off = if c.shortcut.is_some() {
                        // The distance to the path's own polyline.
                        (0..n - 1).fold(f64::INFINITY, |o, w| {
                            o.min(segment_distance(&plan.point(w), &plan.point(w + 1), &y))
                        })
                    } else if is_line {
                        d1
                    } else {
                        d1.min(d2)
                    };
                    // Capped at the proven bound: they differ by round-off
                    // where the pass is at the piece's farthest.
                    let bound = piece.deviation_bound;
                    pass = Some((d, speed, (off + raise).min(bound), bound));
                }
            }
        }
        let (_, speed, dev, bound) = pass.unwrap_or((0.0, 0.0, 0.0, 0.0));
        *pieces.get_mut(2 * w - 1)? = TubePiece::spline_waypoint(x, dim, 0.0, speed, dev, bound);
    }
    Some(pieces.iter().take(2 * n - 3).map(TubePiece::duration).sum())
}

/// Every piece's start time and every line's rest-to-rest baseline, then
/// the view of the planned `count` pieces. `refine`: the pieces are the
/// search's, a corner at every way point, so each corner's reported
/// deviation is refined against its way point's two segments; a spline
/// plan's corners (where runs meet at speed) were measured, and refined,
/// against the straight chains beside them, which those two short chords
/// are not.
fn finish<'a>(
    plan: &Planner<'_, '_>,
    points: &'a [f64],
    storage: &'a mut [TubePiece],
    count: usize,
    refine: bool,
) -> Result<Tube<'a>, Error> {
    let pieces = storage.get_mut(..count).unwrap_or(&mut []);
    let mut t = 0.0;
    for (k, piece) in pieces.iter_mut().enumerate() {
        piece.start = t;
        t += piece.duration();
        // The search rebuilt the lines; each keeps its baseline (one 1-D
        // plan per segment, planned above already, so it cannot fail now).
        // The reported deviation of each corner to round-off (design §14).
        if refine && k % 2 == 1 {
            plan.refine_deviation(k.div_ceil(2), piece);
        }
        piece.stop_duration = if k % 2 == 0 {
            plan.line(k / 2, Corner::STOP, Corner::STOP)?.duration()
        } else {
            0.0
        };
    }
    Tube::from_planned(points, plan.dim, storage.get(..count).unwrap_or(&[]))
}

/// One search of design §14 at `plan`'s tolerance into `pieces`, from the
/// baseline (rest at every way point) on; the path's duration.
fn search_all(plan: &Planner<'_, '_>, memo: &Memo, pieces: &mut [TubePiece]) -> Result<f64, Error> {
    let n = plan.n;
    // The baseline: rest at every way point (each rung starts afresh: one
    // seeded with the smaller rung's path stays in that path's valley,
    // measured longer on the thesis path).
    for (k, piece) in pieces.iter_mut().enumerate() {
        let new = if k % 2 == 0 {
            plan.line(k / 2, Corner::STOP, Corner::STOP)?
        } else {
            plan.stop_corner(k.div_ceil(2))
        };
        put(piece, new);
    }
    if n > 2 {
        chain_programme(plan, memo, pieces, |_, i| {
            candidates_in(plan, memo, i, false, 0.0)
        });
    }
    for i in 1..n - 1 {
        if pieces.get(2 * i - 1).is_some_and(|p| p.corner.is_stop()) {
            start_grid(plan, memo, pieces, i);
        }
    }
    for _ in 0..TUBE_CYCLES {
        let before: f64 = pieces.iter().map(TubePiece::duration).sum();
        for step in TUBE_SEARCH_STEPS {
            for i in 1..n - 1 {
                search(plan, memo, pieces, i, step, false, false, false, false);
            }
        }
        let after: f64 = pieces.iter().map(TubePiece::duration).sum();
        if !(after < before) {
            break;
        }
    }
    // Joint moves the one-corner search cannot make: the programme again,
    // over every corner's neighbourhood, then the search again.
    if n > 2 {
        for step in TUBE_POLISH_STEPS {
            chain_programme(plan, memo, pieces, |p, i| {
                neighbourhood(plan, memo, p, i, step)
            });
            for step in TUBE_SEARCH_STEPS {
                for i in 1..n - 1 {
                    search(plan, memo, pieces, i, step, false, false, false, false);
                }
            }
        }
    }
    // Acceleration carried out of the corners (design §14), last: the
    // searches above are the path without it, so this stage can only
    // shorten their path.
    cycles(plan, memo, pieces, true, false, false, false);
    // Curved corners, their lines moved sideways (design §14), after all
    // of that, so that they too can only shorten its path: for each share
    // of the tolerance the lines are moved by, the programme over the
    // curved corners' start grid and each corner as it is now (the
    // grid's last slot), then the local search, which also moves each
    // line between two curved corners on its own.
    if n > 2 && n - 2 <= TUBE_BEND_CORNERS {
        for share in TUBE_BEND_OFFSETS {
            chain_programme(plan, memo, pieces, |p, i| {
                let mut c = candidates_in(plan, memo, i, true, share);
                if let (Some(slot), Some(now)) = (c.last_mut(), p.get(2 * i - 1)) {
                    *slot = Some(now.corner);
                }
                c
            });
            cycles(plan, memo, pieces, true, true, false, false);
        }
    }
    // Acceleration carried through (design §14, step 8), after all of
    // that, so that it too can only shorten the path: the programme over
    // each corner as it is now, stopped, without the acceleration it
    // carries, and the corners of turning acceleration at the shares of
    // `α` and `μ`; then the search of step 7, which also moves their `α`
    // and `μ` and tries the acceleration carried in or out of either sign
    // (entered still speeding up, left braking).
    // Up to `TUBE_BEND_CORNERS` interior way points, as step 7 (on the
    // 33-point circle of `tests/tube.rs` it gained nothing).
    if plan.shape == Shape::ConstantJerk && n > 2 && n - 2 <= TUBE_BEND_CORNERS {
        chain_programme(plan, memo, pieces, |p, i| jerk_candidates(plan, memo, p, i));
        cycles(plan, memo, pieces, true, true, true, false);
    }
    // Skewed reaches (design §14, step 9), last, for the same reason: the
    // search of step 8 (of step 7 for `sine` and `smooth`), each motion of
    // §10 now also moving its entry and exit reaches apart. Only this
    // stage makes a skewed corner, so steps 1–8 are unchanged, and it
    // keeps a change only when it shortens the path.
    if n > 2 && n - 2 <= TUBE_BEND_CORNERS {
        let jerk = plan.shape == Shape::ConstantJerk;
        cycles(plan, memo, pieces, true, true, jerk, true);
    }
    Ok(pieces.iter().map(TubePiece::duration).sum())
}

/// The local search over every corner, up to [`TUBE_CYCLES`] cycles while
/// they shorten the path (design §14); `out`, `sideways`, `both` and
/// `skew` as in [`search`].
fn cycles(
    plan: &Planner<'_, '_>,
    memo: &Memo,
    pieces: &mut [TubePiece],
    out: bool,
    sideways: bool,
    both: bool,
    skew: bool,
) {
    for _ in 0..TUBE_CYCLES {
        let before: f64 = pieces.iter().map(TubePiece::duration).sum();
        for step in TUBE_SEARCH_STEPS {
            for i in 1..plan.n - 1 {
                search(plan, memo, pieces, i, step, out, sideways, both, skew);
            }
        }
        let after: f64 = pieces.iter().map(TubePiece::duration).sum();
        if !(after < before) {
            break;
        }
    }
}

/// The checks of [`plan_tube`] but the repeats and the storage: the axis
/// count, the way points (at least two, finite), the `tolerance` (finite,
/// positive) and per-axis limits of `dim` axes; the way point count. A
/// binding that merges consecutive repeats before planning checks the
/// caller's request with it when every way point is the same (the path is
/// then at rest, and [`plan_tube`] is not called).
///
/// ```
/// use jerkplan::path::PathLimits;
/// use jerkplan::tube::{plan_tube, validate, TubePiece};
/// use jerkplan::{Error, Limits, Shape};
/// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let same = [1.0, 1.0, 1.0, 1.0];
/// assert_eq!(validate(&same, 2, &lim, 0.1), Ok(2));
/// assert!(matches!(validate(&same, 2, &lim, 0.0), Err(Error::NotPositive { .. })));
/// // The planner itself refuses the repeat.
/// let mut storage = [TubePiece::default(); 1];
/// let e = plan_tube(&same, 2, &lim, Shape::Sine, 0.1, &mut storage).unwrap_err();
/// assert_eq!(e, Error::RepeatedWaypoint { index: 1 });
/// ```
pub fn validate(
    points: &[f64],
    dim: usize,
    limits: &PathLimits<'_>,
    tolerance: f64,
) -> Result<usize, Error> {
    let n = crate::path::check_free_points(points, dim)?;
    if !tolerance.is_finite() {
        return Err(Error::NotFinite {
            field: Field::Tolerance,
            value: tolerance,
        });
    }
    if !(tolerance > 0.0) {
        return Err(Error::NotPositive {
            field: Field::Tolerance,
            value: tolerance,
        });
    }
    if let PathLimits::PerAxis(a) = limits {
        if a.len() != dim {
            return Err(Error::WrongLength {
                field: Field::Limits,
                expected: dim,
                actual: a.len(),
            });
        }
    }
    Ok(n)
}

/// The way point count, after the checks of [`plan_tube`].
pub(crate) fn check(
    points: &[f64],
    dim: usize,
    limits: &PathLimits<'_>,
    tolerance: f64,
    capacity: usize,
) -> Result<usize, Error> {
    let n = validate(points, dim, limits, tolerance)?;
    for i in 1..n {
        let (p, q) = (
            points.get((i - 1) * dim..i * dim).unwrap_or(&[]),
            points.get(i * dim..(i + 1) * dim).unwrap_or(&[]),
        );
        if p == q {
            return Err(Error::RepeatedWaypoint { index: i });
        }
    }
    if capacity < 2 * n - 3 {
        return Err(Error::WrongLength {
            field: Field::Storage,
            expected: 2 * n - 3,
            actual: capacity,
        });
    }
    Ok(n)
}

/// What every piece is planned from.
pub(crate) struct Planner<'p, 'l> {
    pub(crate) points: &'p [f64],
    pub(crate) dim: usize,
    pub(crate) limits: &'p PathLimits<'l>,
    pub(crate) shape: Shape,
    pub(crate) tolerance: f64,
    pub(crate) n: usize,
    /// Under a shortcut across the tube (design §14, shortcuts across the
    /// tube, in order; `points` is then the shortcut's polyline): what its
    /// pieces are measured against. `None` otherwise.
    pub(crate) detour: Option<Detour<'p>>,
}

/// A shortcut across the tube, in order (design §14): the polyline
/// `p_0 … p_s, X, p_{e+1} … p_{n−1}` planned in place of the path's
/// `p_0 … p_{n−1}`. Its segment `j` stands for the path's segment
/// [`Detour::segment`]`(j)`: its new segments `s` (`[p_s, X]`) and
/// `s + 1` (`[X, p_{e+1}]`) for the path's `s` and `e`, within `inset`
/// (`m`) of them; the corner at `X` must pass through the overlap of
/// the capsules of segments `s ..= e` ([`Planner::measure_visit`]).
#[derive(Clone, Copy)]
pub(crate) struct Detour<'p> {
    /// The path's own way points.
    pub(crate) path: &'p [f64],
    /// The segment the shortcut leaves.
    pub(crate) s: usize,
    /// The segment it joins.
    pub(crate) e: usize,
    /// `m`: how far `X` is from each of segments `s ..= e`, at most.
    pub(crate) inset: f64,
    /// The path's tolerance `δ` (not a rung's): the corner at `X` is
    /// sampled for it, so the search and the final plan measure it alike.
    pub(crate) delta: f64,
    /// The inset polyline (design §14, the corners on the inset polyline)
    /// rather than a shortcut: its segment `j` stands for the path's
    /// segment `j`, every one within `inset` of it, and every corner is
    /// measured against the path's own two segments beside it (`s`, `e`
    /// unused, no jump point).
    pub(crate) every: bool,
}

impl Detour<'_> {
    /// The path's segment that the shortcut's segment `j` stands for.
    fn segment(&self, j: usize) -> usize {
        if self.every || j <= self.s {
            j
        } else {
            j + self.e.saturating_sub(self.s + 1)
        }
    }

    /// The path's way point `w` (its `dim` axes, zeros beyond).
    fn point(&self, w: usize, dim: usize) -> [f64; MAX_AXES] {
        let mut p = [0.0; MAX_AXES];
        let d = dim.min(MAX_AXES);
        for (x, y) in p
            .iter_mut()
            .zip(self.path.get(w * d..(w + 1) * d).unwrap_or(&[]))
        {
            *x = *y;
        }
        p
    }
}

/// Every piece's options: the shape, time-synchronised, no duration.
pub(crate) fn options(shape: Shape) -> MotionOptions {
    MotionOptions {
        shape,
        sync: Sync::Time,
        duration: None,
    }
}

fn dot(a: &[f64; MAX_AXES], b: &[f64; MAX_AXES]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Whether a corner's start on one axis keeps that axis's speed limit
/// (design §14, acceleration carried through): where the acceleration
/// pushes the speed up (a corner entered still speeding up, or one planned
/// backwards from an exit that brakes), the speed grows by at most
/// `2·a²/jmax` while the acceleration is released, the bound of the lines;
/// a start that brakes (the only kind before) always keeps it.
fn keeps_speed(shape: Shape, v: f64, a: f64, (vmax, amax, jmax): (f64, f64, f64)) -> bool {
    if !(v * a > 0.0) {
        return true;
    }
    Limits::new(vmax, amax, jmax)
        .is_ok_and(|l| fabs(v) + 2.0 * a * a / jmax <= shape.usable_max_velocity(&l))
}

impl Planner<'_, '_> {
    pub(crate) fn point(&self, i: usize) -> [f64; MAX_AXES] {
        let mut p = [0.0; MAX_AXES];
        for (x, y) in p.iter_mut().zip(
            self.points
                .get(i * self.dim..(i + 1) * self.dim)
                .unwrap_or(&[]),
        ) {
            *x = *y;
        }
        p
    }

    /// Segment `i`'s unit direction and length.
    pub(crate) fn segment(&self, i: usize) -> ([f64; MAX_AXES], f64) {
        let (p, q) = (self.point(i), self.point(i + 1));
        let mut u = [0.0; MAX_AXES];
        for ((x, a), b) in u.iter_mut().zip(&p).zip(&q) {
            *x = b - a;
        }
        let squared = dot(&u, &u);
        if squared >= f64::MIN_POSITIVE {
            let len = sqrt(squared);
            for x in &mut u {
                *x /= len;
            }
            return (u, len);
        }
        // A span below ~1.5e-154 (every coordinate difference): its
        // squares' sum underflows, and `u / sqrt(Σ u²)` would be `±∞` or
        // NaN. Scaled by its largest difference first it is exact again
        // (`check` refuses equal way points, so that difference is not 0;
        // `path::check_spans` refuses the sums that overflow).
        let m = u.iter().fold(0.0, |m: f64, x| m.max(fabs(*x)));
        if !(m > 0.0) {
            return (u, 0.0);
        }
        for x in &mut u {
            *x /= m;
        }
        let r = sqrt(dot(&u, &u));
        for x in &mut u {
            *x /= r;
        }
        (u, m * r)
    }

    /// The limits along unit direction `u` (design §5).
    pub(crate) fn along(&self, u: &[f64; MAX_AXES]) -> Result<Limits, Error> {
        match self.limits {
            PathLimits::Norm(l) => Ok(*l),
            PathLimits::PerAxis(a) => {
                let mut m = [f64::INFINITY; 3];
                for (k, &uk) in u.iter().enumerate().take(self.dim) {
                    if uk == 0.0 {
                        continue;
                    }
                    let get = |s: &[f64]| s.get(k).copied().unwrap_or(f64::NAN);
                    for (mi, x) in m.iter_mut().zip([
                        get(a.max_velocity()),
                        get(a.max_acceleration()),
                        get(a.max_jerk()),
                    ]) {
                        *mi = mi.min(x / fabs(uk));
                    }
                }
                Limits::positive(m[0], m[1], m[2])
            }
        }
    }

    /// The largest speed along segment `i` (the shape's usable velocity of
    /// its limits; per axis also each axis's own).
    pub(crate) fn line_cap(&self, i: usize) -> f64 {
        self.line_cap_along(&self.segment(i).0)
    }

    /// The largest speed along unit direction `u` ([`Planner::line_cap`]).
    fn line_cap_along(&self, u: &[f64; MAX_AXES]) -> f64 {
        let mut cap = self
            .along(u)
            .map_or(0.0, |l| self.shape.usable_max_velocity(&l));
        if let PathLimits::PerAxis(a) = self.limits {
            for (k, &uk) in u.iter().enumerate().take(self.dim) {
                let get = |s: &[f64]| s.get(k).copied().unwrap_or(f64::NAN);
                if let (true, Ok(l)) = (
                    uk != 0.0,
                    Limits::positive(
                        get(a.max_velocity()),
                        get(a.max_acceleration()),
                        get(a.max_jerk()),
                    ),
                ) {
                    cap = cap.min(self.shape.usable_max_velocity(&l) / fabs(uk));
                }
            }
        }
        cap
    }

    /// A bound on the norm of the acceleration anywhere on the path.
    pub(crate) fn acceleration_bound(&self) -> f64 {
        match self.limits {
            PathLimits::Norm(l) => l.max_acceleration(),
            PathLimits::PerAxis(a) => sqrt(a.max_acceleration().iter().map(|x| x * x).sum()),
        }
    }

    /// Line `i` (segment `i`) from corner `i`'s exit to corner `i + 1`'s
    /// entry (the path's ends are stopped corners): a 1-D profile along the
    /// segment that stays on it (its overshoot past the segment's ends
    /// exact, [`line_range`]).
    pub(crate) fn line(&self, i: usize, from: Corner, to: Corner) -> Result<TubePiece, Error> {
        let (mut u, mut len) = self.segment(i);
        let (mut s0, mut s1) = (from.exit_reach(), len - to.reach);
        // Moved sideways (design §14): both corners must agree; the line is
        // then `|off|` from its segment, plus what its profile overshoots
        // past the segment's ends. On the first (last) segment it is the
        // chord from (to) the end way point to (from) its corner's entry
        // (exit) point `|off|` off the segment: the segment's capsule is
        // convex, so the chord stays within `|off|` of it.
        let first = i == 0 && to.off_in != 0.0;
        let last = i + 2 == self.n && from.off_out != 0.0;
        let off = if first { to.off_in } else { from.off_out };
        // Under a shortcut (design §14, in order) a line on one of its new
        // segments is within `m` of the path's segment it stands for
        // besides (the triangle inequality).
        let inset = match self.detour {
            Some(d) if d.every || i == d.s || i == d.s + 1 => d.inset,
            _ => 0.0,
        };
        if !(first || last || to.off_in == off) || !(fabs(off) + inset < self.tolerance) {
            return Err(Error::OutOfRange);
        }
        let w = self.offset(i, off).ok_or(Error::OutOfRange)?;
        let mut origin = self.point(i);
        if first || last {
            let (corner, end) = if first {
                (self.point(1), self.point(0))
            } else {
                (self.point(i), self.point(i + 1))
            };
            let mut q = corner;
            for k in 0..MAX_AXES {
                q[k] += w[k] + if first { -to.reach } else { from.exit_reach() } * u[k];
            }
            let (a, b) = if first { (end, q) } else { (q, end) };
            for k in 0..MAX_AXES {
                u[k] = b[k] - a[k];
            }
            len = sqrt(dot(&u, &u));
            if !(len > 0.0) {
                return Err(Error::OutOfRange);
            }
            for x in &mut u {
                *x /= len;
            }
            origin = a;
            (s0, s1) = (0.0, len);
        } else {
            for (o, x) in origin.iter_mut().zip(w) {
                *o += x;
            }
        }
        let mut piece = TubePiece {
            kind: TubePieceKind::Line,
            origin,
            local: 1,
            dim: self.dim,
            ..TubePiece::default()
        };
        piece.frame[0] = u;
        if !(s1 >= s0) {
            return Err(Error::OutOfRange);
        }
        if s1 == s0 && from.s_out == to.s_in && to.accel == 0.0 && from.accel_out == 0.0 {
            // Nothing to do: the corners meet at the same speed.
            return Ok(piece);
        }
        let along = self.along(&u)?;
        let limits = MotionLimits::Same(along);
        // From a state that can keep its speed limit: the speed still grows
        // by at most `a²/(2·jmax)` (constant jerk; `sine` and `smooth`
        // ramps less than twice that) while the braking builds up, read
        // backwards. Braking into the corner, or (design §14, acceleration
        // carried through) still speeding up into it, within the usable
        // acceleration; for that one the bound is only conservative.
        let usable_a = self.shape.usable_max_acceleration(along.max_acceleration());
        if !((to.accel <= 0.0 || to.accel <= usable_a)
            && to.s_in + 2.0 * to.accel * to.accel / along.max_jerk()
                <= self.shape.usable_max_velocity(&along))
        {
            return Err(Error::OutOfRange);
        }
        // Speeding up (or, design §14, braking) handed over by the corner
        // before: the same bound forwards (the speed grows by at most
        // `2·a²/jmax` while the acceleration is released). A 1-D profile
        // of §8 starts at any acceleration but ends at zero, so a line
        // cannot also end at an acceleration.
        if !(from.s_out + 2.0 * from.accel_out * from.accel_out / along.max_jerk()
            <= self.shape.usable_max_velocity(&along)
            && fabs(from.accel_out) <= usable_a
            && (from.accel_out == 0.0 || to.accel == 0.0 || from.is_jerk() || to.is_jerk()))
        {
            return Err(Error::OutOfRange);
        }
        // (Planned in the piece: a motion is large.)
        if from.accel_out != 0.0 && to.accel != 0.0 {
            // Acceleration at both ends, next to a corner of turning
            // acceleration (step 8 only, so steps 1–7 are unchanged): two
            // profiles joined.
            piece.motion = Some(self.joined_line(
                s0,
                s1,
                from.s_out,
                from.accel_out,
                to.s_in,
                to.accel,
                &along,
            )?);
        } else if to.accel == 0.0 {
            let target = Target::Position {
                p2: &[s1],
                v2: &[to.s_in],
            };
            plan_motion_if(
                &[s0],
                &[from.s_out],
                &[from.accel_out],
                &target,
                &limits,
                options(self.shape),
                |_| true,
                &mut piece.motion,
            )?;
        } else {
            // Ending at an acceleration: the same line backwards in time,
            // from the end state (velocity negated) to the start at rest
            // acceleration, then read from its end.
            let target = Target::Position {
                p2: &[s0],
                v2: &[-from.s_out],
            };
            piece.reversed = true;
            plan_motion_if(
                &[s1],
                &[-to.s_in],
                &[to.accel],
                &target,
                &limits,
                options(self.shape),
                |_| true,
                &mut piece.motion,
            )?;
        }
        let Some(m) = piece.motion.as_ref() else {
            return Err(Error::OutOfRange);
        };
        // The profile may overshoot and come back (and `sine` moves back a
        // little as it leaves rest, design §3); past the segment's ends it
        // leaves the polyline by as much, which must stay within the tube.
        // Its extreme positions are exact (design §14): per quintic piece,
        // at the piece's ends and the roots of its velocity.
        // Subnormal positions are known to the grid only
        // (`POSITION_GRID_SLACK`).
        let (lo, hi) = line_range(m);
        let out = (-lo).max(hi - len).max(0.0);
        if !(lo <= hi && out + fabs(off) + inset <= self.tolerance + POSITION_GRID_SLACK) {
            return Err(Error::OutOfRange);
        }
        piece.deviation = out + fabs(off) + inset;
        piece.deviation_bound = out + fabs(off) + inset;
        Ok(piece)
    }

    /// A line from `(s0, v0, a0)` to `(s1, v1, a1)`, an acceleration at
    /// both ends (design §14, step 8): the 1-D optimum's form, speeding up
    /// to a peak speed `v_m` at zero acceleration, cruising there if there
    /// is room, and braking into the end. The profile of §8 to the speed
    /// `v_m` from the start, and the same from the end backwards in time
    /// (its positions measured back from `s1`, its acceleration negated),
    /// each the quickest, cover `D_f(v_m) + D_b(v_m)`, increasing in `v_m`;
    /// `v_m` is the largest, up to the usable speed, with
    /// `D_f + D_b ≤ s1 − s0`, by bisection ([`TUBE_JOIN_BISECTIONS`]), the
    /// rest a cruise. Each part keeps the limits (hard, §7), so the joined
    /// profile does.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn joined_line(
        &self,
        s0: f64,
        s1: f64,
        v0: f64,
        a0: f64,
        v1: f64,
        a1: f64,
        along: &Limits,
    ) -> Result<Motion, Error> {
        let limits = MotionLimits::Same(*along);
        let to_speed = |v: f64, a: f64, vm: f64| -> Option<crate::segment::Segment> {
            // (Planned in place: a motion is large, its one profile not.)
            let mut m = None;
            plan_motion_if(
                &[0.0],
                &[v],
                &[a],
                &Target::Velocity { v2: &[vm] },
                &limits,
                options(self.shape),
                |_| true,
                &mut m,
            )
            .ok()?;
            let seg = m.as_ref()?.profiles().next().copied();
            seg
        };
        let reach =
            |seg: &crate::segment::Segment| seg.control_points().last().map_or(f64::NAN, |c| c.p);
        let len = s1 - s0;
        let fits = |vm: f64| -> Option<(crate::segment::Segment, crate::segment::Segment)> {
            let (f, b) = (to_speed(v0, a0, vm)?, to_speed(v1, -a1, vm)?);
            (reach(&f) + reach(&b) <= len).then_some((f, b))
        };
        // The lowest peak: each end's acceleration released at once.
        let jm = along.max_jerk();
        let lo_speed = (v0 + a0 * fabs(a0) / (2.0 * jm)).max(v1 - a1 * fabs(a1) / (2.0 * jm));
        let cap = self.shape.usable_max_velocity(along);
        let (mut lo, mut hi) = (lo_speed.max(0.0), cap);
        let mut best = fits(hi).map(|x| (hi, x));
        if best.is_none() {
            best = fits(lo).map(|x| (lo, x));
            if best.is_some() {
                for _ in 0..TUBE_JOIN_BISECTIONS {
                    let mid = 0.5 * (lo + hi);
                    match fits(mid) {
                        Some(x) => {
                            best = Some((mid, x));
                            lo = mid;
                        }
                        None => hi = mid,
                    }
                }
            }
        }
        let (vm, (mut f, b)) = best.ok_or(Error::OutOfRange)?;
        if !(vm > 0.0) {
            return Err(Error::OutOfRange);
        }
        let cruise = (len - reach(&f) - reach(&b)) / vm;
        // The forward part from `s0`.
        let shifted = plan_motion(
            &[s0],
            &[v0],
            &[a0],
            &Target::Velocity { v2: &[vm] },
            &limits,
            options(self.shape),
        )?;
        f = shifted
            .profiles()
            .next()
            .copied()
            .ok_or(Error::OutOfRange)?;
        let seg = crate::segment::Segment::joined(&f, cruise.max(0.0), &b, s1)
            .ok_or(Error::OutOfRange)?;
        let t = seg.duration();
        Ok(Motion::from_segments(&[seg], t))
    }

    pub(crate) fn stop_corner(&self, i: usize) -> TubePiece {
        let mut piece = TubePiece {
            kind: TubePieceKind::Corner,
            origin: self.point(i),
            dim: self.dim,
            corner: Corner::STOP,
            ..TubePiece::default()
        };
        if let Some(d) = self.visit(i) {
            // Stopped at a shortcut's jump point (design §14): `m` from
            // the segments it joins.
            self.measure_visit(d, &mut piece, 0);
        } else if self.detour.is_some_and(|d| d.every) {
            // Stopped at a moved point of the inset polyline (design §14).
            self.measure(i, &mut piece);
        }
        piece
    }

    /// The frame under norm limits of a corner entered along `u1` and left
    /// along `u2`: the bisector and lateral unit vectors, `cos` and `sin`
    /// of half the turn; `None` for a reversal.
    fn frame_of(
        u1: &[f64; MAX_AXES],
        u2: &[f64; MAX_AXES],
    ) -> Option<([f64; MAX_AXES], [f64; MAX_AXES], f64, f64)> {
        let (mut b, mut l) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
        for k in 0..MAX_AXES {
            b[k] = u1[k] + u2[k];
            l[k] = u2[k] - u1[k];
        }
        let (nb, nl) = (sqrt(dot(&b, &b)), sqrt(dot(&l, &l)));
        if !(nb / 2.0 > COLLINEAR_TOLERANCE) {
            return None;
        }
        for k in 0..MAX_AXES {
            b[k] /= nb;
            l[k] = if nl > 0.0 { l[k] / nl } else { 0.0 };
        }
        Some((b, l, nb / 2.0, nl / 2.0))
    }

    /// The per-axis limits of corner `i`'s plane under norm limits `lim` at
    /// box angle `angle`.
    fn corner_boxes(lim: &Limits, psi: f64, angle: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
        let (cv, sv) = (cos(psi), sin(psi));
        let (ca, sa) = (cos(angle), sin(angle));
        (
            [lim.max_velocity() * cv, lim.max_velocity() * sv],
            [lim.max_acceleration() * ca, lim.max_acceleration() * sa],
            [lim.max_jerk() * ca, lim.max_jerk() * sa],
        )
    }

    /// The half-turn angle `ψ` of the velocity box, kept off 0 and `π/2`.
    fn half_turn(cos_half: f64, sin_half: f64) -> f64 {
        // Constant bounds in order: `clamp` cannot panic.
        atan2(sin_half, cos_half).clamp(TUBE_MIN_HALF_TURN, FRAC_PI_2 - TUBE_MIN_HALF_TURN)
    }

    /// The largest entry and exit speeds of corner `i` at box angle `angle`.
    pub(crate) fn corner_caps(&self, i: usize, angle: f64) -> (f64, f64) {
        self.caps_along(&self.segment(i - 1).0, &self.segment(i).0, angle)
    }

    /// [`Planner::corner_caps`] of a corner entered along `u1` and left
    /// along `u2`.
    fn caps_along(&self, u1: &[f64; MAX_AXES], u2: &[f64; MAX_AXES], angle: f64) -> (f64, f64) {
        let (cap_in, cap_out) = (self.line_cap_along(u1), self.line_cap_along(u2));
        let PathLimits::Norm(lim) = self.limits else {
            return (cap_in, cap_out);
        };
        let Some((_, _, ch, sh)) = Self::frame_of(u1, u2) else {
            return (0.0, 0.0);
        };
        let (v, a, j) = Self::corner_boxes(lim, Self::half_turn(ch, sh), angle);
        let mut box_cap = f64::INFINITY;
        for (k, share) in [ch, sh].into_iter().enumerate() {
            if let (true, Ok(l)) = (share > 0.0, Limits::positive(v[k], a[k], j[k])) {
                box_cap = box_cap.min(self.shape.usable_max_velocity(&l) / share);
            }
        }
        (cap_in.min(box_cap), cap_out.min(box_cap))
    }

    /// The largest entry and exit speeds of corner `i` for choice `c`: of
    /// its box angle for a motion of §10 ([`Planner::corner_caps`]); for a
    /// curved corner the lines' and what its curve's bounds allow at all
    /// (its reach and handle).
    pub(crate) fn caps(&self, i: usize, c: &Corner) -> (f64, f64) {
        let Some((u1, u2)) = self.dirs(i, c) else {
            return (0.0, 0.0);
        };
        if c.curve == 0.0 {
            return self.caps_along(&u1, &u2, c.angle);
        }
        let cap = self
            .bend(i, c)
            .map_or(0.0, |(_, b)| Bend::speed_cap(&b, self.limits, self.dim));
        (
            self.line_cap_along(&u1).min(cap),
            self.line_cap_along(&u2).min(cap),
        )
    }

    /// The directions corner `i` is entered and left along at choice `c`:
    /// its segments', but for a line on the first or last segment moved
    /// sideways at the corner (design §14): a chord from the path's end
    /// way point, along which the corner is entered (or left).
    pub(crate) fn dirs(&self, i: usize, c: &Corner) -> Option<([f64; MAX_AXES], [f64; MAX_AXES])> {
        let (mut u1, _) = self.segment(i - 1);
        let (mut u2, _) = self.segment(i);
        let chord = |from: [f64; MAX_AXES], to: [f64; MAX_AXES]| {
            let mut d = [0.0; MAX_AXES];
            for k in 0..MAX_AXES {
                d[k] = to[k] - from[k];
            }
            let nd = sqrt(dot(&d, &d));
            if !(nd > 0.0) {
                return None;
            }
            Some(d.map(|x| x / nd))
        };
        let p = self.point(i);
        if i == 1 && c.off_in != 0.0 {
            let w = self.offset(0, c.off_in)?;
            let mut a = p;
            for k in 0..MAX_AXES {
                a[k] += w[k] - c.reach * u1[k];
            }
            u1 = chord(self.point(0), a)?;
        }
        if i + 2 == self.n && c.off_out != 0.0 {
            let w = self.offset(i, c.off_out)?;
            let mut b = p;
            for k in 0..MAX_AXES {
                b[k] += w[k] + c.exit_reach() * u2[k];
            }
            u2 = chord(b, self.point(i + 1))?;
        }
        Some((u1, u2))
    }

    /// Segment `s`'s sideways unit direction for its lines' offsets (design
    /// §14): away from the turns of both its corners, where those agree
    /// (`u_{s−1}` resolved across `u_s`, and `−u_{s+1}` alike, at an acute
    /// angle: the sum, normalised); on the first and last segments, away
    /// from their one corner's turn (their lines are chords from the end
    /// way point, [`Planner::dirs`]); `None` where the turns disagree or a
    /// neighbour is collinear.
    pub(crate) fn outward(&self, s: usize) -> Option<[f64; MAX_AXES]> {
        if self.n < 3 || s + 2 > self.n {
            return None;
        }
        let (u, _) = self.segment(s);
        let across = |x: &[f64; MAX_AXES], sign: f64| {
            let d = dot(x, &u);
            let mut w = [0.0; MAX_AXES];
            for k in 0..MAX_AXES {
                w[k] = sign * (x[k] - d * u[k]);
            }
            let nw = sqrt(dot(&w, &w));
            if !(nw > COLLINEAR_TOLERANCE) {
                return None;
            }
            for x in &mut w {
                *x /= nw;
            }
            Some(w)
        };
        // The first and last segments have one corner: its side.
        let before = (s > 0).then(|| self.segment(s - 1).0);
        let after = (s + 2 < self.n).then(|| self.segment(s + 1).0);
        let (a, b) = match (before, after) {
            (Some(u0), Some(u2)) => (across(&u0, 1.0)?, across(&u2, -1.0)?),
            (Some(u0), None) => return across(&u0, 1.0),
            (None, Some(u2)) => return across(&u2, -1.0),
            (None, None) => return None,
        };
        if !(dot(&a, &b) > 0.0) {
            return None;
        }
        let mut w = [0.0; MAX_AXES];
        for k in 0..MAX_AXES {
            w[k] = a[k] + b[k];
        }
        let nw = sqrt(dot(&w, &w));
        for x in &mut w {
            *x /= nw;
        }
        Some(w)
    }

    /// Segment `s`'s line moved sideways by `off` ([`Planner::outward`]);
    /// `None` where it cannot be moved (0 always can).
    fn offset(&self, s: usize, off: f64) -> Option<[f64; MAX_AXES]> {
        if off == 0.0 {
            return Some([0.0; MAX_AXES]);
        }
        let w = self.outward(s)?;
        Some(w.map(|x| x * off))
    }

    /// Curved corner `i`'s quintic for choice `c` and its bounds: from
    /// `A + off_in·w_{i−1}` to `B + off_out·w_i` (design §14).
    pub(crate) fn bend(&self, i: usize, c: &Corner) -> Option<(Bend, bend::BendBounds)> {
        if !(c.curve > 0.0 && c.curve <= TUBE_BEND_MAX_HANDLE && c.reach > 0.0 && c.skew == 0.0) {
            return None;
        }
        let (s1, _) = self.segment(i - 1);
        let (s2, _) = self.segment(i);
        let (u1, u2) = self.dirs(i, c)?;
        let (w1, w2) = (self.offset(i - 1, c.off_in)?, self.offset(i, c.off_out)?);
        let p = self.point(i);
        let (mut a, mut b) = (p, p);
        for k in 0..MAX_AXES {
            a[k] += w1[k] - c.reach * s1[k];
            b[k] += w2[k] + c.reach * s2[k];
        }
        Bend::new([&a, &b], &u1, &u2, c.curve * c.reach, self.limits, self.dim)
    }

    /// Curved corner `i` with choice `c` (design §14, curved corners;
    /// `bend.rs`): entered and left at zero acceleration, at speeds
    /// above 0, its profile the fastest of the shares
    /// [`TUBE_BEND_SHARES`] at the top speed `max(s_in, s_out)` (its
    /// deviation not yet measured).
    fn bend_corner(&self, i: usize, c: Corner) -> Result<TubePiece, Error> {
        let (_, l1) = self.segment(i - 1);
        let (_, l2) = self.segment(i);
        if !(c.reach > 0.0 && c.reach <= l1 && c.reach <= l2)
            || c.accel != 0.0
            || c.accel_out != 0.0
        {
            return Err(Error::OutOfRange);
        }
        let (u1, u2) = self.dirs(i, &c).ok_or(Error::OutOfRange)?;
        if Self::frame_of(&u1, &u2).is_none() {
            return Err(Error::OutOfRange);
        }
        let (cap_in, cap_out) = (self.line_cap_along(&u1), self.line_cap_along(&u2));
        if !(c.s_in > 0.0 && c.s_in <= cap_in && c.s_out > 0.0 && c.s_out <= cap_out) {
            return Err(Error::OutOfRange);
        }
        let p = self.point(i);
        let (curve, b) = self.bend(i, &c).ok_or(Error::OutOfRange)?;
        let need = c.s_in.max(c.s_out);
        let shares = if c.s_in == c.s_out {
            TUBE_BEND_SHARES.get(..1).unwrap_or(&[])
        } else {
            &TUBE_BEND_SHARES
        };
        let mut best: Option<Motion> = None;
        for &share in shares {
            let Some(mut lim) = Bend::profile_limits(&b, self.limits, self.dim, need, share) else {
                continue;
            };
            // `sine`'s usable speed is below its limit (design §3): raise
            // the limit once by the difference.
            let usable = self.shape.usable_max_velocity(&lim);
            if usable < need {
                let Some(l) =
                    Bend::profile_limits(&b, self.limits, self.dim, 2.0 * need - usable, share)
                else {
                    continue;
                };
                lim = l;
            }
            if let Some(m) = curve.profile(&lim, self.shape, c.s_in, c.s_out, TUBE_BEND_SAMPLES) {
                if best.as_ref().is_none_or(|x| m.duration() < x.duration()) {
                    best = Some(m);
                }
            }
        }
        let m = best.ok_or(Error::OutOfRange)?;
        Ok(TubePiece {
            kind: TubePieceKind::Corner,
            origin: p,
            dim: self.dim,
            corner: c,
            bend: curve,
            motion: Some(m),
            ..TubePiece::default()
        })
    }

    /// The corner of turning acceleration at way point `i` (design §14,
    /// acceleration carried through): its acceleration runs from braking at
    /// `α` along `u_1` to `μ·l` (the lateral `l = (u_2 − u_1)/D`,
    /// `D = |u_2 − u_1|`) and on to speeding up at `α` along `u_2`, each
    /// leg one constant jerk for `τ`; `α` in `(0, α_max]`
    /// ([`Planner::jerk_max`]), `μ` in `(0, μ_max]` ([`Planner::mu_max`]);
    /// `None` where it does not fit (its reach past a segment, a speed past
    /// a limit, not `ConstantJerk`, no turn).
    ///
    /// From `(A, s·u_1, −α·u_1)` the velocity gains
    /// `(τ/2)·(α·(u_2 − u_1) + 2μ·l)`, along `l`, so it ends at `s·u_2`
    /// when `s = τ·(α/2 + μ/D)`; the displacement is then
    /// `e·(u_1 + u_2)` with `e = τ²·(α/6 + μ/D)`: `A = p − e·u_1`,
    /// `B = p + e·u_2`. `τ` is the least the jerk allows on both legs:
    /// `|μ·l + α·u_1|/jmax` under norm limits (the second leg's is the
    /// same), `max_k` of each leg's `|Δa_k|/jmax_k` per axis. `μ = α·D/2`
    /// is one jerk from `−α·u_1` to `α·u_2` (the chord).
    pub(crate) fn jerk_choice(&self, i: usize, alpha: f64, mu: f64) -> Option<Corner> {
        if self.shape != Shape::ConstantJerk
            || !(alpha > 0.0 && alpha <= self.jerk_max(i) && mu > 0.0 && mu <= self.mu_max(i))
        {
            return None;
        }
        let (u1, l1) = self.segment(i - 1);
        let (u2, l2) = self.segment(i);
        let (lat, d) = Self::lateral(&u1, &u2)?;
        let tau = self.jerk_time(&u1, &u2, &lat, alpha, mu);
        let speed = tau * (0.5 * alpha + mu / d);
        let reach = tau * tau * (alpha / 6.0 + mu / d);
        let fits = tau > 0.0
            && reach > 0.0
            && reach <= l1
            && reach <= l2
            && speed <= self.line_cap_along(&u1)
            && speed <= self.line_cap_along(&u2);
        let c = Corner {
            reach,
            s_in: speed,
            s_out: speed,
            mu,
            accel: -alpha,
            accel_out: alpha,
            ..Corner::STOP
        };
        (fits && self.jerk_legs(i, &c).is_some()).then_some(c)
    }

    /// `l = (u_2 − u_1)/D` and `D = |u_2 − u_1|` (`None` without a turn).
    fn lateral(u1: &[f64; MAX_AXES], u2: &[f64; MAX_AXES]) -> Option<([f64; MAX_AXES], f64)> {
        let mut l = [0.0; MAX_AXES];
        for k in 0..MAX_AXES {
            l[k] = u2[k] - u1[k];
        }
        let d = sqrt(dot(&l, &l));
        if !(d > COLLINEAR_TOLERANCE) {
            return None;
        }
        for x in &mut l {
            *x /= d;
        }
        Some((l, d))
    }

    /// Each leg's duration `τ` of a corner of turning acceleration
    /// ([`Planner::jerk_choice`]): the least that keeps the jerk limit on
    /// both.
    fn jerk_time(
        &self,
        u1: &[f64; MAX_AXES],
        u2: &[f64; MAX_AXES],
        lat: &[f64; MAX_AXES],
        alpha: f64,
        mu: f64,
    ) -> f64 {
        let (mut d1, mut d2) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
        for k in 0..MAX_AXES {
            d1[k] = mu * lat[k] + alpha * u1[k];
            d2[k] = alpha * u2[k] - mu * lat[k];
        }
        match self.limits {
            PathLimits::Norm(lim) => sqrt(dot(&d1, &d1)).max(sqrt(dot(&d2, &d2))) / lim.max_jerk(),
            PathLimits::PerAxis(a) => {
                let mut t = 0.0f64;
                for k in 0..self.dim.min(MAX_AXES) {
                    let jk = a.max_jerk().get(k).copied().unwrap_or(f64::NAN);
                    t = t.max(fabs(d1[k]) / jk).max(fabs(d2[k]) / jk);
                }
                t
            }
        }
    }

    /// The largest `α` of a corner of turning acceleration at way point `i`
    /// ([`Planner::jerk_choice`]): its acceleration runs along the chords
    /// from `−α·u_1` to `μ·l` to `α·u_2`, so within `amax` (a norm or each
    /// axis's bound is convex) when the three are: the lines' accelerations
    /// for `α`, [`Planner::mu_max`] for `μ`.
    pub(crate) fn jerk_max(&self, i: usize) -> f64 {
        let acc = |s: usize| {
            self.along(&self.segment(s).0).map_or(0.0, |l| {
                self.shape.usable_max_acceleration(l.max_acceleration())
            })
        };
        acc(i - 1).min(acc(i))
    }

    /// The largest `μ` at way point `i` ([`Planner::jerk_max`]): the usable
    /// acceleration along `l`.
    pub(crate) fn mu_max(&self, i: usize) -> f64 {
        let (u1, _) = self.segment(i - 1);
        let (u2, _) = self.segment(i);
        Self::lateral(&u1, &u2).map_or(0.0, |(l, _)| {
            self.along(&l).map_or(0.0, |lim| {
                self.shape.usable_max_acceleration(lim.max_acceleration())
            })
        })
    }

    /// The two legs of a corner of turning acceleration `c`, per path axis
    /// `(p, v, a)` at its start and each leg's jerk, and `τ`, if its
    /// velocity keeps the limits: each leg's velocity is a quadratic whose
    /// three Bernstein points (`v`, `v + a·τ/2`, `v(τ)`) bound it (a norm or
    /// an absolute value is convex), so those five points within the
    /// usable velocity (per norm or per axis) keep it.
    #[allow(clippy::type_complexity)]
    fn jerk_legs(
        &self,
        i: usize,
        c: &Corner,
    ) -> Option<([[f64; MAX_AXES]; 3], [[f64; MAX_AXES]; 2], f64)> {
        let (u1, _) = self.segment(i - 1);
        let (u2, _) = self.segment(i);
        let (lat, _) = Self::lateral(&u1, &u2)?;
        let (alpha, mu, s, e) = (c.accel_out, c.mu, c.s_in, c.reach);
        let tau = self.jerk_time(&u1, &u2, &lat, alpha, mu);
        if !(tau > 0.0) {
            return None;
        }
        let p = self.point(i);
        let (mut start, mut jerk) = ([[0.0; MAX_AXES]; 3], [[0.0; MAX_AXES]; 2]);
        let (mut mid, mut v1, mut end) = ([0.0; MAX_AXES], [0.0; MAX_AXES], [0.0; MAX_AXES]);
        let mut v0 = [0.0; MAX_AXES];
        for k in 0..MAX_AXES {
            start[0][k] = p[k] - e * u1[k];
            start[1][k] = s * u1[k];
            start[2][k] = -alpha * u1[k];
            jerk[0][k] = (mu * lat[k] + alpha * u1[k]) / tau;
            jerk[1][k] = (alpha * u2[k] - mu * lat[k]) / tau;
            v0[k] = s * u1[k];
            mid[k] = (s - 0.5 * alpha * tau) * u1[k];
            v1[k] = s * u1[k] + 0.5 * tau * (mu * lat[k] - alpha * u1[k]);
            end[k] = v1[k] + 0.5 * tau * mu * lat[k];
        }
        let mut out = [0.0; MAX_AXES];
        for k in 0..MAX_AXES {
            out[k] = s * u2[k];
        }
        let points = [v0, mid, v1, end, out];
        let keeps = match self.limits {
            PathLimits::Norm(lim) => {
                let cap = self.shape.usable_max_velocity(lim);
                points.iter().all(|q| sqrt(dot(q, q)) <= cap)
            }
            PathLimits::PerAxis(a) => points.iter().all(|q| {
                q.iter()
                    .zip(a.max_velocity())
                    .take(self.dim)
                    .all(|(x, vm)| fabs(*x) <= *vm)
            }),
        };
        keeps.then_some((start, jerk, tau))
    }

    /// Corner `i` of turning acceleration with choice `c`, exactly
    /// [`Planner::jerk_choice`]'s for its `α` and `μ` (its deviation not
    /// yet measured), played on the path's axes.
    fn jerk_corner(&self, i: usize, c: Corner) -> Result<TubePiece, Error> {
        if self.jerk_choice(i, c.accel_out, c.mu) != Some(c) {
            return Err(Error::OutOfRange);
        }
        let (start, jerk, tau) = self.jerk_legs(i, &c).ok_or(Error::OutOfRange)?;
        let mut axes = [crate::segment::Segment::cubics(0.0, 0.0, 0.0, &[], self.shape); MAX_AXES];
        for (k, axis) in axes.iter_mut().enumerate().take(self.dim) {
            *axis = crate::segment::Segment::cubics(
                start[0][k],
                start[1][k],
                start[2][k],
                &[(jerk[0][k], tau), (jerk[1][k], tau)],
                self.shape,
            );
        }
        let m = Motion::from_segments(axes.get(..self.dim).unwrap_or(&[]), 2.0 * tau);
        Ok(TubePiece {
            kind: TubePieceKind::Corner,
            origin: self.point(i),
            dim: self.dim,
            corner: c,
            motion: Some(m),
            ..TubePiece::default()
        })
    }

    /// Corner `i` with choice `c` (its deviation not yet measured).
    pub(crate) fn corner(&self, i: usize, c: Corner) -> Result<TubePiece, Error> {
        self.corner_if(i, c, |_| true)?.ok_or(Error::OutOfRange)
    }

    /// [`Planner::corner`], but a motion of §10 first bounds its duration
    /// from below (`plan_motion_if`, design §14, planning time):
    /// `keep(bound)` false, `Ok(None)` and no plan. Every other corner is
    /// planned (its bound is not cheaper than it).
    pub(crate) fn corner_if(
        &self,
        i: usize,
        c: Corner,
        keep: impl FnOnce(f64) -> bool,
    ) -> Result<Option<TubePiece>, Error> {
        if c.is_stop() {
            return Ok(Some(self.stop_corner(i)));
        }
        if c.curve != 0.0 {
            return self.bend_corner(i, c).map(Some);
        }
        if c.is_jerk() {
            return self.jerk_corner(i, c).map(Some);
        }
        // Its lines moved sideways (design §14): it starts and ends with them.
        let w1 = self.offset(i - 1, c.off_in).ok_or(Error::OutOfRange)?;
        let w2 = self.offset(i, c.off_out).ok_or(Error::OutOfRange)?;
        let (s1, l1) = self.segment(i - 1);
        let (s2, l2) = self.segment(i);
        // Its entry `reach` before the way point, its exit `exit_reach`
        // after it (the same but at a skewed corner, step 9).
        let e_out = c.exit_reach();
        if !(c.reach > 0.0 && c.reach <= l1 && e_out > 0.0 && e_out <= l2) {
            return Err(Error::OutOfRange);
        }
        // Entered and left along its lines (a chord on a moved first or
        // last line); its entry and exit points lie `e` along its segments.
        let (u1, u2) = self.dirs(i, &c).ok_or(Error::OutOfRange)?;
        let (cap_in, cap_out) = self.caps_along(&u1, &u2, c.angle);
        if !(c.s_in >= 0.0 && c.s_in <= cap_in && c.s_out >= 0.0 && c.s_out <= cap_out) {
            return Err(Error::OutOfRange);
        }
        // Acceleration carried in or out (either sign), not both: a motion
        // of §10 ends at zero acceleration, so one that hands acceleration
        // on is planned backwards from its exit.
        if !(c.accel.is_finite()
            && c.accel_out.is_finite()
            && (c.accel == 0.0 || c.accel_out == 0.0))
        {
            return Err(Error::OutOfRange);
        }
        let out = c.accel_out != 0.0;
        let p = self.point(i);
        let mut piece = TubePiece {
            kind: TubePieceKind::Corner,
            origin: p,
            dim: self.dim,
            corner: c,
            ..TubePiece::default()
        };
        let opts = options(self.shape);
        let kept = match self.limits {
            PathLimits::PerAxis(a) => {
                let d = self.dim;
                let (mut p1, mut v1, mut p2, mut v2) = (p, [0.0; MAX_AXES], p, [0.0; MAX_AXES]);
                let mut a1 = [0.0; MAX_AXES];
                for k in 0..d {
                    p1[k] += w1[k] - c.reach * s1[k];
                    p2[k] += w2[k] + e_out * s2[k];
                    v1[k] = c.s_in * u1[k];
                    v2[k] = c.s_out * u2[k];
                    a1[k] = c.accel * u1[k];
                }
                if out {
                    // Backwards from the exit: `(B, −s_out·u_2, a_out·u_2)`
                    // to `(A, −s_in·u_1)`, each axis's start inside its
                    // acceleration limit (outside it, §10 would first brake
                    // it back, past the limit).
                    for k in 0..d {
                        let amax = a.max_acceleration().get(k).copied().unwrap_or(0.0);
                        let ak = c.accel_out * u2[k];
                        if fabs(ak) > self.shape.usable_max_acceleration(amax) {
                            return Err(Error::OutOfRange);
                        }
                        a1[k] = ak;
                        v1[k] = -c.s_out * u2[k];
                        v2[k] = -c.s_in * u1[k];
                    }
                    core::mem::swap(&mut p1, &mut p2);
                    piece.reversed = true;
                }
                for k in 0..d {
                    let get = |x: &[f64]| x.get(k).copied().unwrap_or(0.0);
                    let axis = (
                        get(a.max_velocity()),
                        get(a.max_acceleration()),
                        get(a.max_jerk()),
                    );
                    if !keeps_speed(self.shape, v1[k], a1[k], axis) {
                        return Err(Error::OutOfRange);
                    }
                }
                let target = Target::Position {
                    p2: p2.get(..d).unwrap_or(&[]),
                    v2: v2.get(..d).unwrap_or(&[]),
                };
                plan_motion_if(
                    p1.get(..d).unwrap_or(&[]),
                    v1.get(..d).unwrap_or(&[]),
                    a1.get(..d).unwrap_or(&[]),
                    &target,
                    &MotionLimits::PerAxis(*a),
                    opts,
                    keep,
                    &mut piece.motion,
                )?
            }
            PathLimits::Norm(lim) => {
                let (b, l, ch, sh) = Self::frame_of(&u1, &u2).ok_or(Error::OutOfRange)?;
                let (vb, ab, jb) = Self::corner_boxes(lim, Self::half_turn(ch, sh), c.angle);
                let boxes = AxisLimits::new(&vb, &ab, &jb)?;
                let (ub1, ul1, ub2, ul2) = (dot(&u1, &b), dot(&u1, &l), dot(&u2, &b), dot(&u2, &l));
                // The braking carried in must lie inside the corner's
                // acceleration box on both of its axes: a start outside a
                // box is first braked back into it by the motion of §10,
                // and on the way its acceleration, and so the norm, would
                // exceed the limit (seen: |a| = 1.00019·amax). Such a
                // candidate is not a corner of this box angle.
                // The same for the acceleration carried out.
                for (share, limit) in [(ub1, ab[0]), (ul1, ab[1])] {
                    if fabs(c.accel * share) > self.shape.usable_max_acceleration(limit) {
                        return Err(Error::OutOfRange);
                    }
                }
                for (share, limit) in [(ub2, ab[0]), (ul2, ab[1])] {
                    if fabs(c.accel_out * share) > self.shape.usable_max_acceleration(limit) {
                        return Err(Error::OutOfRange);
                    }
                }
                piece.frame = [b, l];
                piece.local = 2;
                // Its entry and exit points from the way point (moved
                // sideways with their lines) must lie in the corner's
                // plane (in 2-D they do; else this corner cannot start and
                // end on its lines).
                let (mut ends, mut inplane) = ([[0.0; MAX_AXES]; 2], [[0.0; 2]; 2]);
                for k in 0..MAX_AXES {
                    ends[0][k] = w1[k] - c.reach * s1[k];
                    ends[1][k] = w2[k] + e_out * s2[k];
                }
                for (w, q) in ends.iter().zip(inplane.iter_mut()) {
                    *q = [dot(w, &b), dot(w, &l)];
                    let mut r = 0.0;
                    for k in 0..MAX_AXES {
                        let e = w[k] - q[0] * b[k] - q[1] * l[k];
                        r += e * e;
                    }
                    if !(sqrt(r) <= COLLINEAR_TOLERANCE * sqrt(dot(w, w))) {
                        return Err(Error::OutOfRange);
                    }
                }
                let [pa, pb] = inplane;
                let (va, vb) = ([c.s_in * ub1, c.s_in * ul1], [c.s_out * ub2, c.s_out * ul2]);
                // The start (the exit's, read backwards, where it hands
                // acceleration out) keeps each box's speed limit.
                let (v0, a0) = if out {
                    ([-vb[0], -vb[1]], [c.accel_out * ub2, c.accel_out * ul2])
                } else {
                    (va, [c.accel * ub1, c.accel * ul1])
                };
                for k in 0..2 {
                    let get = |x: &[f64]| x.get(k).copied().unwrap_or(0.0);
                    let axis = (
                        get(boxes.max_velocity()),
                        get(boxes.max_acceleration()),
                        get(boxes.max_jerk()),
                    );
                    let (v, a) = (v0.get(k).copied(), a0.get(k).copied());
                    if !keeps_speed(self.shape, v.unwrap_or(0.0), a.unwrap_or(0.0), axis) {
                        return Err(Error::OutOfRange);
                    }
                }
                if out {
                    // Backwards from the exit (read at `T − t`).
                    piece.reversed = true;
                    let target = Target::Position {
                        p2: &pa,
                        v2: &[-va[0], -va[1]],
                    };
                    plan_motion_if(
                        &pb,
                        &[-vb[0], -vb[1]],
                        &[c.accel_out * ub2, c.accel_out * ul2],
                        &target,
                        &MotionLimits::PerAxis(boxes),
                        opts,
                        keep,
                        &mut piece.motion,
                    )?
                } else {
                    let target = Target::Position { p2: &pb, v2: &vb };
                    plan_motion_if(
                        &pa,
                        &va,
                        &[c.accel * ub1, c.accel * ul1],
                        &target,
                        &MotionLimits::PerAxis(boxes),
                        opts,
                        keep,
                        &mut piece.motion,
                    )?
                }
            }
        };
        // (Planned in the piece: a motion is large.)
        Ok(kept.then_some(piece))
    }

    /// Distances from `x` to segments `i − 1` and `i`.
    /// [`Planner::distances`] for many points (design §14, planning time):
    /// the three way points read once, and only the path's `dim` axes
    /// summed. Every other axis is zero in the way points and in a piece's
    /// positions, so its terms are zeros and the sums are the same to the
    /// bit.
    /// Under a shortcut (design §14, shortcuts across the tube, in
    /// order), the distances are to the path's segments that the
    /// shortcut's segments `i − 1` and `i` stand for ([`Detour::segment`]).
    fn distances_in(&self, i: usize) -> impl Fn(&[f64; MAX_AXES]) -> (f64, f64) {
        let [p0, p1, q0, q1] = self.measured_segments(i);
        let d = self.dim.min(MAX_AXES);
        move |x| {
            (
                segment_distance_in(&p0, &p1, x, d),
                segment_distance_in(&q0, &q1, x, d),
            )
        }
    }

    /// The ends of the two segments corner `i` is measured against (design
    /// §14): its own, `i − 1` and `i`; under a shortcut, for the corners
    /// beside its new segments, the path's segments they stand for (every
    /// other segment of the shortcut is the path's own, the same bits).
    fn measured_segments(&self, i: usize) -> [[f64; MAX_AXES]; 4] {
        match self.detour {
            Some(d) if (d.every || (i >= d.s && i <= d.s + 2)) && i > 0 => {
                let (a, b) = (d.segment(i - 1), d.segment(i));
                [
                    d.point(a, self.dim),
                    d.point(a + 1, self.dim),
                    d.point(b, self.dim),
                    d.point(b + 1, self.dim),
                ]
            }
            _ => {
                let (p0, p1, p2) = (
                    self.point(i.saturating_sub(1)),
                    self.point(i),
                    self.point(i + 1),
                );
                [p0, p1, p1, p2]
            }
        }
    }

    pub(crate) fn distances(&self, i: usize, x: &[f64; MAX_AXES]) -> (f64, f64) {
        let [p0, p1, q0, q1] = self.measured_segments(i);
        (segment_distance(&p0, &p1, x), segment_distance(&q0, &q1, x))
    }

    /// Whether corner `i` is a shortcut's corner at its jump point `X`
    /// (design §14, shortcuts across the tube, in order).
    fn visit(&self, i: usize) -> Option<Detour<'_>> {
        self.detour.filter(|d| !d.every && i == d.s + 1)
    }

    /// Measures the corner at a shortcut's jump point `X`, from segment `s`
    /// to segment `e` of the path (design §14, shortcuts across the tube,
    /// in order), so that it passes through the capsules of the segments
    /// it skips in turn: an instant `t*` where the position is within the
    /// tolerance of every segment `s ..= e` (the least over the dense
    /// samples of the farthest of those distances, refined by
    /// [`TUBE_GOLDEN_STEPS`] of a golden section between its neighbours;
    /// the samples those of the path's `δ`, so that the final plan's
    /// measure finds the same `t*` and bound; the figure checked is the
    /// distance at `t*` itself, not a sample's), and the corner within the
    /// tolerance of segment `s` before `t*` and of segment `e` after. That
    /// bound is proven as for any corner (design §14, the deviation
    /// bounded) with one distance on each side: `t*` is one more sample,
    /// its value the farthest distance there (at least both), and along a
    /// chord one distance to a segment is convex, so at most the larger of
    /// its ends; plus `A·h²/8` (a chord split at `t*` is shorter than `h`).
    /// So the motion is in capsule `s` until `t*`, in every capsule
    /// `s ..= e` at `t*` (each skipped one entered there, in order), and
    /// in capsule `e` after. Where no such instant is found, or a side
    /// leaves its capsule, the bound is that distance, above the
    /// tolerance, and the corner is not used. The reported deviation is
    /// the largest distance to the side's segment (at least the distance
    /// to the polyline), its largest sample refined by `steps`.
    fn measure_visit(&self, d: Detour<'_>, piece: &mut TubePiece, steps: usize) {
        let dim = self.dim.min(MAX_AXES);
        let mut ends = [[0.0; MAX_AXES]; COLLAPSED_POINTS + 1];
        for (w, slot) in ends.iter_mut().enumerate().take(d.e + 2 - d.s) {
            *slot = d.point(d.s + w, self.dim);
        }
        let to = |j: usize, x: &[f64; MAX_AXES]| match (ends.get(j), ends.get(j + 1)) {
            (Some(a), Some(b)) => segment_distance_in(a, b, x, dim),
            _ => f64::INFINITY,
        };
        let last = d.e - d.s;
        let farthest = |x: &[f64; MAX_AXES]| (0..=last).fold(0.0f64, |f, j| f.max(to(j, x)));
        let tolerance = self.tolerance;
        let Some(_) = piece.motion.as_ref() else {
            // Stopped at `X`: within `m` of every segment `s ..= e`.
            let x = piece.origin;
            let dev = to(0, &x).max(to(last, &x));
            piece.deviation = dev;
            piece.deviation_bound = dev.max(farthest(&x));
            return;
        };
        let t_end = piece.duration();
        let (mut x, mut scratch) = ([0.0; MAX_AXES], [[0.0; MAX_AXES]; 3]);
        let mut at = |t: f64| {
            let [v, a, j] = &mut scratch;
            piece.eval(t, &mut x, v, a, j);
            x
        };
        let refuse = |piece: &mut TubePiece, d: f64| {
            piece.deviation = d;
            piece.deviation_bound = d;
        };
        // The cheap refusals first, as for any corner: the nearer of the
        // two segments it joins.
        for k in 0..=TUBE_MIN_SAMPLES {
            let y = at(t_end * k as f64 / TUBE_MIN_SAMPLES as f64);
            let near = to(0, &y).min(to(last, &y));
            if !(near <= tolerance) {
                refuse(piece, near);
                return;
            }
        }
        // Sampled for the path's `δ`, not the rung's, and `t*` found by
        // the same steps always: the search and the final plan's refined
        // report (`steps`) get the same `t*` and the same bound.
        let (m, h) = Self {
            tolerance: d.delta,
            ..*self
        }
        .dense_step(t_end);
        let big_a = self.acceleration_bound();
        let time = |k: usize| (h * k as f64).min(t_end);
        // The instant in every capsule `s ..= e`.
        let (mut best, mut best_t) = (f64::INFINITY, 0.0);
        for k in 0..=m {
            let g = farthest(&at(time(k)));
            if g < best {
                (best, best_t) = (g, time(k));
            }
        }
        let (mut lo, mut hi) = ((best_t - h).max(0.0), (best_t + h).min(t_end));
        for _ in 0..TUBE_GOLDEN_STEPS {
            let (m1, m2) = (hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo));
            let (f1, f2) = (farthest(&at(m1)), farthest(&at(m2)));
            for (f, t) in [(f1, m1), (f2, m2)] {
                if f < best {
                    (best, best_t) = (f, t);
                }
            }
            if f1 < f2 {
                hi = m2;
            } else {
                lo = m1;
            }
        }
        // The figure at `t*` itself.
        let star = at(best_t);
        let g_star = farthest(&star);
        if !(g_star <= tolerance) {
            refuse(piece, g_star);
            return;
        }
        // Segment `s` before `t*`, segment `e` after.
        let side = |t: f64, y: &[f64; MAX_AXES]| {
            if t < best_t {
                to(0, y)
            } else if t > best_t {
                to(last, y)
            } else {
                to(0, y).max(to(last, y))
            }
        };
        let mut worst = to(0, &star).max(to(last, &star));
        let (mut bound, mut worst_t) = (g_star, best_t);
        for k in 0..=m {
            let t = time(k);
            let v = side(t, &at(t));
            if v > worst {
                (worst, worst_t) = (v, t);
            }
            if !(worst <= tolerance) {
                refuse(piece, worst);
                return;
            }
            bound = bound.max(v);
        }
        // The reported figure: the largest sample refined between its
        // neighbours (the bound above does not depend on it).
        let (mut lo, mut hi) = ((worst_t - h).max(0.0), (worst_t + h).min(t_end));
        for _ in 0..steps {
            let (m1, m2) = (hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo));
            let (f1, f2) = (side(m1, &at(m1)), side(m2, &at(m2)));
            worst = worst.max(f1).max(f2);
            if f1 < f2 {
                lo = m1;
            } else {
                hi = m2;
            }
        }
        piece.deviation = worst;
        piece.deviation_bound = (bound + big_a * h * h / 8.0).max(worst);
    }

    /// Measures corner `piece`'s deviation (design §14): the largest
    /// distance at its samples and the bound between them. A sample
    /// outside the tube ends the measure (the bound is then that sample's
    /// distance, above the tolerance); a coarse pass of
    /// [`TUBE_MIN_SAMPLES`] first finds most of those cheaply.
    pub(crate) fn measure(&self, i: usize, piece: &mut TubePiece) {
        if let Some(d) = self.visit(i) {
            self.measure_visit(d, piece, TUBE_GOLDEN_STEPS);
            return;
        }
        if piece.motion.is_none() {
            // A stopped corner: it stays at its way point, on the polyline;
            // on the inset polyline (design §14) at the moved point, as far
            // from the path's segments as measured there.
            let d = match self.detour {
                Some(d) if d.every => {
                    let (d1, d2) = self.distances(i, &self.point(i));
                    d1.min(d2)
                }
                _ => 0.0,
            };
            piece.deviation = d;
            piece.deviation_bound = d;
            return;
        }
        let t_end = piece.duration();
        let distances = self.distances_in(i);
        let (mut x, mut scratch) = ([0.0; MAX_AXES], [[0.0; MAX_AXES]; 3]);
        for k in 0..=TUBE_MIN_SAMPLES {
            let [v, a, j] = &mut scratch;
            piece.eval(t_end * k as f64 / TUBE_MIN_SAMPLES as f64, &mut x, v, a, j);
            let (d1, d2) = distances(&x);
            if !(d1.min(d2) <= self.tolerance) {
                piece.deviation = d1.min(d2);
                piece.deviation_bound = d1.min(d2);
                return;
            }
        }
        self.measure_dense(i, piece);
    }

    /// The samples of a corner's dense measure: their count `m` and step
    /// `h` over `t_end`, `A·h²/8` within [`TUBE_INTERPOLATION_RELATIVE`]
    /// of the tolerance where [`TUBE_MAX_SAMPLES`] allows.
    fn dense_step(&self, t_end: f64) -> (usize, f64) {
        let big_a = self.acceleration_bound();
        let h_target = sqrt(8.0 * TUBE_INTERPOLATION_RELATIVE * self.tolerance / big_a);
        let m = if t_end > 0.0 && h_target > 0.0 {
            let want = ceil(t_end / h_target);
            if want > TUBE_MAX_SAMPLES as f64 {
                TUBE_MAX_SAMPLES
            } else if want < TUBE_MIN_SAMPLES as f64 {
                TUBE_MIN_SAMPLES
            } else {
                want as usize
            }
        } else {
            1
        };
        (m, t_end / m as f64)
    }

    /// The largest of the smaller of the two interpolations of the
    /// distances `(e1, e2)` and `(d1, d2)` at a chord's ends (design §14):
    /// at the ends, or where the two cross.
    fn chord_top((e1, e2): (f64, f64), (d1, d2): (f64, f64)) -> f64 {
        let (g0, g1) = (e1 - e2, d1 - d2);
        let mut top = e1.min(e2).max(d1.min(d2));
        if g0 * g1 < 0.0 {
            let lam = g0 / (g0 - g1);
            top = top.max(e1 + lam * (d1 - e1));
        }
        top
    }

    /// A planned corner's reported deviation made its largest distance to
    /// its two segments (design §14), not only near its largest sample:
    /// every chord of the dense measure whose proven bound (the
    /// interpolation's top plus `A·h²/8`) exceeds the figure so far is
    /// searched by a golden section of [`TUBE_FINAL_GOLDEN_STEPS`] (the
    /// bracket shrinks below one ulp of the time), so a second bump or the
    /// kink where the nearer segment changes is found to round-off. Once
    /// per corner of the final plan: the search itself uses
    /// [`Planner::measure`]. The bound is unchanged (it is not below the
    /// figure: both are of the same distance).
    pub(crate) fn refine_deviation(&self, i: usize, piece: &mut TubePiece) {
        if piece.kind != TubePieceKind::Corner {
            return;
        }
        if let Some(d) = self.visit(i) {
            // The same measure, its reported figure refined further.
            self.measure_visit(d, piece, TUBE_FINAL_GOLDEN_STEPS);
            return;
        }
        if piece.motion.is_none() {
            return;
        }
        let t_end = piece.duration();
        let (m, h) = self.dense_step(t_end);
        let slack = self.acceleration_bound() * h * h / 8.0;
        let (mut x, mut scratch) = ([0.0; MAX_AXES], [[0.0; MAX_AXES]; 3]);
        let distances = self.distances_in(i);
        let mut dist = |t: f64| {
            let [v, a, j] = &mut scratch;
            piece.eval(t, &mut x, v, a, j);
            distances(&x)
        };
        let mut worst = piece.deviation;
        let mut prev = dist(0.0);
        worst = worst.max(prev.0.min(prev.1));
        for k in 1..=m {
            let t = (h * k as f64).min(t_end);
            let here = dist(t);
            worst = worst.max(here.0.min(here.1));
            if Self::chord_top(prev, here) + slack > worst {
                let (mut lo, mut hi) = (h * (k - 1) as f64, t);
                for _ in 0..TUBE_FINAL_GOLDEN_STEPS {
                    let (m1, m2) = (hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo));
                    let (f1, f2) = (dist(m1), dist(m2));
                    let (f1, f2) = (f1.0.min(f1.1), f2.0.min(f2.1));
                    worst = worst.max(f1).max(f2);
                    if f1 < f2 {
                        lo = m1;
                    } else {
                        hi = m2;
                    }
                }
            }
            prev = here;
        }
        piece.deviation = worst;
        piece.deviation_bound = piece.deviation_bound.max(worst);
    }

    /// The dense measure of [`Planner::measure`].
    fn measure_dense(&self, i: usize, piece: &mut TubePiece) {
        let t_end = piece.duration();
        let distances = self.distances_in(i);
        let big_a = self.acceleration_bound();
        let (m, h) = self.dense_step(t_end);
        let (mut x, mut scratch) = ([0.0; MAX_AXES], [[0.0; MAX_AXES]; 3]);
        let mut prev: Option<(f64, f64)> = None;
        let (mut worst, mut bound, mut at) = (0.0f64, 0.0f64, 0usize);
        for k in 0..=m {
            let [v, a, j] = &mut scratch;
            piece.eval(h * k as f64, &mut x, v, a, j);
            let (d1, d2) = distances(&x);
            if d1.min(d2) > worst {
                (worst, at) = (d1.min(d2), k);
            }
            if !(worst <= self.tolerance) {
                break;
            }
            if let Some(e) = prev {
                // The smaller of the two interpolations: it peaks at the
                // ends or where they cross.
                bound = bound.max(Self::chord_top(e, (d1, d2)));
            } else {
                bound = d1.min(d2);
            }
            prev = Some((d1, d2));
        }
        // The reported deviation: the largest sample refined by a golden
        // section search between its neighbours (the peak of a smooth
        // bump; the bound above does not depend on it).
        let (mut lo, mut hi) = (
            h * at.saturating_sub(1) as f64,
            (h * (at + 1) as f64).min(t_end),
        );
        let mut dist = |t: f64| {
            let [v, a, j] = &mut scratch;
            piece.eval(t, &mut x, v, a, j);
            let (d1, d2) = distances(&x);
            d1.min(d2)
        };
        for _ in 0..TUBE_GOLDEN_STEPS {
            let (m1, m2) = (hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo));
            let (f1, f2) = (dist(m1), dist(m2));
            worst = worst.max(f1).max(f2);
            if f1 < f2 {
                lo = m1;
            } else {
                hi = m2;
            }
        }
        piece.deviation = worst;
        piece.deviation_bound = (bound + big_a * h * h / 8.0).max(worst);
    }
}

/// The smallest and largest position of a line's 1-D profile (design
/// §14), exact: each quintic piece's own ([`crate::Quintic::position_range`]).
/// NaN where the motion has no profile, so that no check passes it.
pub(crate) fn line_range(m: &Motion) -> (f64, f64) {
    let mut range = (f64::NAN, f64::NAN);
    for q in m.profiles().flat_map(|s| s.pieces()) {
        let (lo, hi) = q.position_range();
        range = if range.0.is_nan() {
            (lo, hi)
        } else {
            (range.0.min(lo), range.1.max(hi))
        };
    }
    range
}

/// Corner `i` at choice `c` with its two lines, if that shortens the path
/// and stays in the tube; whether it was kept. Timed and judged through
/// `memo` (design §14, planning time): the pieces are planned only when
/// kept.
fn try_corner(
    plan: &Planner<'_, '_>,
    memo: &Memo,
    pieces: &mut [TubePiece],
    i: usize,
    c: Corner,
) -> bool {
    let corner_at = |pieces: &[TubePiece], j: usize| {
        if j == 0 || j + 1 >= plan.n {
            Corner::STOP
        } else {
            pieces.get(2 * j - 1).map_or(Corner::STOP, |p| p.corner)
        }
    };
    let (prev, next) = (corner_at(pieces, i - 1), corner_at(pieces, i + 1));
    let now: f64 = pieces
        .get(2 * i - 2..=2 * i)
        .map_or(0.0, |s| s.iter().map(TubePiece::duration).sum());
    // The cheap rejections first (design §14, planning time): the lines,
    // then the corner's lower bound, then its duration, against the path's
    // now; then the corner's deviation.
    let (Some(before), Some(after)) = (
        memo.line(plan, i - 1, &prev, &c),
        memo.line(plan, i, &c, &next),
    ) else {
        return false;
    };
    if memo
        .judge(plan, i, &c, |t| before + t + after < now)
        .is_none()
    {
        return false;
    }
    // Kept: the pieces the memo timed, planned (deterministic: the same).
    let (Ok(mut corner), Ok(before), Ok(after)) = (
        plan.corner(i, c),
        plan.line(i - 1, prev, c),
        plan.line(i, c, next),
    ) else {
        return false;
    };
    plan.measure(i, &mut corner);
    for (k, p) in [(2 * i - 2, before), (2 * i - 1, corner), (2 * i, after)] {
        if let Some(slot) = pieces.get_mut(k) {
            put(slot, p);
        }
    }
    true
}

/// Corners `i` and `i + 1` at choices `ci`, `cj` with their three lines, if
/// that shortens the path and stays in the tube (the move of a line
/// between two curved corners sideways, design §14); whether it was kept.
/// Timed and judged through `memo`, as [`try_corner`].
fn try_pair(
    plan: &Planner<'_, '_>,
    memo: &Memo,
    pieces: &mut [TubePiece],
    i: usize,
    ci: Corner,
    cj: Corner,
) -> bool {
    if i + 2 >= plan.n {
        return false;
    }
    let corner_at = |pieces: &[TubePiece], j: usize| {
        if j == 0 || j + 1 >= plan.n {
            Corner::STOP
        } else {
            pieces.get(2 * j - 1).map_or(Corner::STOP, |p| p.corner)
        }
    };
    let (prev, next) = (corner_at(pieces, i - 1), corner_at(pieces, i + 2));
    let now: f64 = pieces
        .get(2 * i - 2..=2 * i + 2)
        .map_or(0.0, |s| s.iter().map(TubePiece::duration).sum());
    let (Some(t1), Some(t2)) = (memo.duration(plan, i, &ci), memo.duration(plan, i + 1, &cj))
    else {
        return false;
    };
    let (Some(l0), Some(l1), Some(l2)) = (
        memo.line(plan, i - 1, &prev, &ci),
        memo.line(plan, i, &ci, &cj),
        memo.line(plan, i + 1, &cj, &next),
    ) else {
        return false;
    };
    let total = l0 + t1 + l1 + t2 + l2;
    if !(total < now) {
        return false;
    }
    let within = |k: usize, c: &Corner| memo.judge(plan, k, c, |_| true).is_some();
    if !(within(i, &ci) && within(i + 1, &cj)) {
        return false;
    }
    // Kept: the pieces the memo timed, planned (deterministic: the same).
    let (Ok(mut first), Ok(mut second)) = (plan.corner(i, ci), plan.corner(i + 1, cj)) else {
        return false;
    };
    let (Ok(l0), Ok(l1), Ok(l2)) = (
        plan.line(i - 1, prev, ci),
        plan.line(i, ci, cj),
        plan.line(i + 1, cj, next),
    ) else {
        return false;
    };
    plan.measure(i, &mut first);
    plan.measure(i + 1, &mut second);
    for (k, p) in [
        (2 * i - 2, l0),
        (2 * i - 1, first),
        (2 * i, l1),
        (2 * i + 1, second),
        (2 * i + 2, l2),
    ] {
        if let Some(slot) = pieces.get_mut(k) {
            put(slot, p);
        }
    }
    true
}

/// The corner families of a start grid (design §14), as `(angle, curve)`:
/// the motions of §10 at every box angle of [`TUBE_START_ANGLES`] (norm
/// limits; the first only per axis, where it is unused) and, with
/// `curves`, the curved corners at every handle of [`TUBE_BEND_HANDLES`].
fn families(plan: &Planner<'_, '_>, curves: bool) -> impl Iterator<Item = (f64, f64)> {
    let angles: &[f64] = match plan.limits {
        PathLimits::Norm(_) => &TUBE_START_ANGLES,
        PathLimits::PerAxis(_) => TUBE_START_ANGLES.get(..1).unwrap_or(&[]),
    };
    let handles: &[f64] = if curves { &TUBE_BEND_HANDLES } else { &[] };
    angles
        .iter()
        .map(|&a| (a, 0.0))
        .chain(handles.iter().map(|&h| (Corner::STOP.angle, h)))
}

/// Families of [`families`] at most.
const FAMILIES: usize = TUBE_START_ANGLES.len() + TUBE_BEND_HANDLES.len();

/// The offsets of corner `i`'s two lines when every movable line is moved
/// by `share` of the tolerance (design §14, curved corners).
fn offsets(plan: &Planner<'_, '_>, i: usize, share: f64) -> (f64, f64) {
    let at = |s: usize| {
        if share != 0.0 && plan.outward(s).is_some() {
            share * plan.tolerance
        } else {
            0.0
        }
    };
    (at(i - 1), at(i))
}

/// Corner `i`'s candidates (design §14): stopping first; then for every
/// speed of [`TUBE_START_SPEEDS`] (in and out alike), every reach of the
/// geometric grid ([`TUBE_START_REACH_RATIO`], [`TUBE_START_REACHES`])
/// and every family of [`families`] (box angles; or, with `curves`, curved
/// corners' handles, their lines moved by `share` of the tolerance), the
/// corner inside the
/// tube that is best against covering its two reaches at that speed, and
/// the one best against covering them at the line's top speed.
pub(crate) fn candidates(
    plan: &Planner<'_, '_>,
    i: usize,
    curves: bool,
    share: f64,
) -> [Option<Corner>; TUBE_CANDIDATES] {
    candidates_in(plan, &Memo::new(), i, curves, share)
}

/// [`candidates`], timed and judged through the search's `memo`.
fn candidates_in(
    plan: &Planner<'_, '_>,
    memo: &Memo,
    i: usize,
    curves: bool,
    share: f64,
) -> [Option<Corner>; TUBE_CANDIDATES] {
    let mut out = [None; TUBE_CANDIDATES];
    if let Some(first) = out.first_mut() {
        *first = Some(Corner::STOP);
    }
    let (_, l1) = plan.segment(i - 1);
    let (_, l2) = plan.segment(i);
    let e_max = l1.min(l2);
    let top = plan.line_cap(i - 1).max(plan.line_cap(i));
    let (off_in, off_out) = offsets(plan, i, share);
    // Each family's caps at each reach, once for every speed (design §14,
    // planning time: a curved corner's caps bound its quintic).
    let mut caps = [[(0.0, 0.0); TUBE_START_REACHES]; FAMILIES];
    for ((angle, curve), row) in families(plan, curves).zip(caps.iter_mut()) {
        let mut reach = e_max;
        for slot in row.iter_mut() {
            let base = Corner {
                reach,
                angle,
                curve,
                off_in,
                off_out,
                ..Corner::STOP
            };
            *slot = plan.caps(i, &base);
            reach *= TUBE_START_REACH_RATIO;
        }
    }
    for (q, f) in TUBE_START_SPEEDS.into_iter().enumerate() {
        // (score, corner) against the speed itself and the top speed.
        let mut best = [(f64::INFINITY, None::<Corner>); 2];
        for ((angle, curve), row) in families(plan, curves).zip(&caps) {
            let mut reach = e_max;
            for &(cap_in, cap_out) in row {
                let base = Corner {
                    reach,
                    angle,
                    curve,
                    off_in,
                    off_out,
                    ..Corner::STOP
                };
                reach *= TUBE_START_REACH_RATIO;
                // (A curved corner's caps depend on its reach.)
                let speed = f * cap_in.min(cap_out);
                if !(speed > 0.0) {
                    continue;
                }
                let c = Corner {
                    s_in: speed,
                    s_out: speed,
                    ..base
                };
                let scores = |t: f64| [t - 2.0 * c.reach / speed, t - 2.0 * c.reach / top];
                // Measured only where it would beat a best so far.
                let better = |t: f64| scores(t).iter().zip(&best).any(|(x, b)| *x < b.0);
                let Some(t) = memo.judge(plan, i, &c, better) else {
                    continue;
                };
                let scores = scores(t);
                for (x, b) in scores.iter().zip(best.iter_mut()) {
                    if *x < b.0 {
                        *b = (*x, Some(c));
                    }
                }
            }
        }
        for (r, b) in best.iter().enumerate() {
            if let Some(slot) = out.get_mut(1 + 2 * q + r) {
                *slot = b.1;
            }
        }
    }
    out
}

/// Corner `i`'s candidates for step 8 (design §14): as it is now,
/// stopped, as it is without the acceleration it carries, and the corners
/// of turning acceleration at [`TUBE_JERK_SHARES`] that stay inside the tube.
fn jerk_candidates(
    plan: &Planner<'_, '_>,
    memo: &Memo,
    pieces: &[TubePiece],
    i: usize,
) -> [Option<Corner>; TUBE_CANDIDATES] {
    let mut out = [None; TUBE_CANDIDATES];
    let now = pieces.get(2 * i - 1).map_or(Corner::STOP, |p| p.corner);
    let plain = Corner {
        accel: 0.0,
        accel_out: 0.0,
        ..now
    };
    let fixed = [
        Some(now),
        Some(Corner::STOP),
        (!now.is_jerk()).then_some(plain),
    ];
    let jerks = jerk_grid(plan, i).map(|c| {
        let c = c?;
        memo.judge(plan, i, &c, |_| true).map(|_| c)
    });
    for (slot, c) in out.iter_mut().zip(fixed.into_iter().chain(jerks)) {
        *slot = c;
    }
    out
}

/// The corners of turning acceleration offered at way point `i` (design
/// §14, step 8), in the order of [`TUBE_JERK_SHARES`] × [`TUBE_JERK_LATERAL`]
/// ([`Planner::jerk_choice`]; `None` where one does not fit): `α` the share
/// of [`Planner::jerk_max`], `μ` from the chord's `α·D/2` (lateral share 0)
/// to [`Planner::mu_max`] (1). Not yet planned nor measured. Also the
/// tolerance stream's (design §15, step 6).
pub(crate) fn jerk_grid<'a>(
    plan: &'a Planner<'_, '_>,
    i: usize,
) -> impl Iterator<Item = Option<Corner>> + 'a {
    let (top, mu_top) = (plan.jerk_max(i), plan.mu_max(i));
    let (u1, u2) = (plan.segment(i - 1).0, plan.segment(i).0);
    let d = Planner::lateral(&u1, &u2).map_or(0.0, |(_, d)| d);
    TUBE_JERK_SHARES
        .iter()
        .flat_map(|f| TUBE_JERK_LATERAL.iter().map(move |g| (*f, *g)))
        .map(move |(f, g)| {
            let alpha = f * top;
            let chord = (0.5 * alpha * d).min(mu_top);
            plan.jerk_choice(i, alpha, chord + g * (mu_top - chord))
        })
}

/// Corner `i`'s neighbourhood for a polishing round: stopping, and every
/// combination of its reach and speeds times `1 − step`, 1, `1 + step`
/// (clamped to their ranges; a stopped corner offers only stopping).
fn neighbourhood(
    plan: &Planner<'_, '_>,
    memo: &Memo,
    pieces: &[TubePiece],
    i: usize,
    step: f64,
) -> [Option<Corner>; TUBE_CANDIDATES] {
    let mut out = [None; TUBE_CANDIDATES];
    if let Some(first) = out.first_mut() {
        *first = Some(Corner::STOP);
    }
    let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
        return out;
    };
    if cur.is_stop() {
        return out;
    }
    let (_, l1) = plan.segment(i - 1);
    let (_, l2) = plan.segment(i);
    let e_max = l1.min(l2);
    let factors = [1.0, 1.0 - step, 1.0 + step];
    let mut k = 1;
    for fe in factors {
        let reach = (cur.reach * fe).min(e_max);
        let (cap_in, cap_out) = plan.caps(i, &Corner { reach, ..cur });
        for fi in factors {
            for fo in factors {
                let c = Corner {
                    reach,
                    s_in: (cur.s_in * fi).min(cap_in),
                    s_out: (cur.s_out * fo).min(cap_out),
                    ..cur
                };
                if memo.judge(plan, i, &c, |_| true).is_some() {
                    if let Some(slot) = out.get_mut(k) {
                        *slot = Some(c);
                        k += 1;
                    }
                }
            }
        }
    }
    out
}

/// The chain's dynamic programme (design §14): a corner's candidate
/// changes only the corner and its two lines, so the fastest combination
/// of candidates along the chain is found exactly by one forward pass
/// (each corner's best predecessor per candidate, `TUBE_CANDIDATES²` lines
/// per segment) and one backward pass; the pieces are then planned with
/// the chosen corners. Stopping everywhere is one combination, so the
/// result is never slower than it.
fn chain_programme(
    plan: &Planner<'_, '_>,
    memo: &Memo,
    pieces: &mut [TubePiece],
    candidates: impl Fn(&[TubePiece], usize) -> [Option<Corner>; TUBE_CANDIDATES],
) {
    let n = plan.n;
    let mut prev_cost = [f64::INFINITY; TUBE_CANDIDATES];
    let mut prev = [None; TUBE_CANDIDATES];
    if let (Some(c), Some(p)) = (prev_cost.first_mut(), prev.first_mut()) {
        *c = 0.0;
        *p = Some(Corner::STOP);
    }
    for i in 1..n - 1 {
        let cands = candidates(pieces, i);
        let mut cost = [f64::INFINITY; TUBE_CANDIDATES];
        let mut back = [0u8; TUBE_CANDIDATES];
        for (k, ck) in cands.iter().enumerate() {
            let Some(ck) = ck else { continue };
            let Some(corner) = memo.duration(plan, i, ck) else {
                continue;
            };
            for (j, cj) in prev.iter().enumerate() {
                let (Some(cj), Some(&pc)) = (cj, prev_cost.get(j)) else {
                    continue;
                };
                if !pc.is_finite() {
                    continue;
                }
                let Some(line) = memo.line(plan, i - 1, cj, ck) else {
                    continue;
                };
                let total = pc + line + corner;
                if let (Some(c), Some(b)) = (cost.get_mut(k), back.get_mut(k)) {
                    if total < *c {
                        *c = total;
                        *b = j as u8;
                    }
                }
            }
        }
        if let Some(p) = pieces.get_mut(2 * i - 1) {
            p.candidates = cands;
            p.back = back;
        }
        prev_cost = cost;
        prev = cands;
    }
    // The last line, to rest at the last way point.
    let mut best = (f64::INFINITY, 0usize);
    for (j, cj) in prev.iter().enumerate() {
        let (Some(cj), Some(&pc)) = (cj, prev_cost.get(j)) else {
            continue;
        };
        if let (true, Some(line)) = (pc.is_finite(), memo.line(plan, n - 2, cj, &Corner::STOP)) {
            if pc + line < best.0 {
                best = (pc + line, j);
            }
        }
    }
    let now: f64 = pieces.iter().map(TubePiece::duration).sum();
    if !(best.0 < now) {
        return;
    }
    // Backward: the chosen corner of every way point.
    let mut k = best.1;
    for i in (1..n - 1).rev() {
        let Some(p) = pieces.get_mut(2 * i - 1) else {
            return;
        };
        p.corner = p
            .candidates
            .get(k)
            .copied()
            .flatten()
            .unwrap_or(Corner::STOP);
        k = p.back.get(k).copied().unwrap_or(0) as usize;
    }
    replan(plan, pieces);
}

/// Writes `piece` into `slot`, keeping the slot's corner of the ladder's
/// fastest path so far (the search rewrites the pieces; that corner must
/// outlive it).
fn put(slot: &mut TubePiece, piece: TubePiece) {
    let kept = slot.kept;
    *slot = piece;
    slot.kept = kept;
}

/// Plans every piece with the corners `pieces` hold (the same inputs as
/// when they were chosen, so the same pieces: deterministic); should any
/// fail or leave the tube, back to stopping at every way point.
fn replan(plan: &Planner<'_, '_>, pieces: &mut [TubePiece]) {
    let n = plan.n;
    let corner_at = |pieces: &[TubePiece], j: usize| {
        if j == 0 || j + 1 >= n {
            Corner::STOP
        } else {
            pieces.get(2 * j - 1).map_or(Corner::STOP, |p| p.corner)
        }
    };
    let mut ok = true;
    for i in 1..n - 1 {
        let c = corner_at(pieces, i);
        match plan.corner(i, c) {
            Ok(mut piece) => {
                plan.measure(i, &mut piece);
                ok &= piece.deviation_bound <= plan.tolerance;
                if let Some(slot) = pieces.get_mut(2 * i - 1) {
                    put(slot, piece);
                }
            }
            Err(_) => ok = false,
        }
    }
    for i in 0..n - 1 {
        match plan.line(i, corner_at(pieces, i), corner_at(pieces, i + 1)) {
            Ok(line) => {
                if let Some(slot) = pieces.get_mut(2 * i) {
                    put(slot, line);
                }
            }
            Err(_) => ok = false,
        }
    }
    if !ok {
        for (k, piece) in pieces.iter_mut().enumerate() {
            let new = if k % 2 == 0 {
                plan.line(k / 2, Corner::STOP, Corner::STOP)
                    .unwrap_or_default()
            } else {
                plan.stop_corner(k.div_ceil(2))
            };
            put(piece, new);
        }
    }
}

/// The start grid of a corner the programme left stopped (design §14):
/// every speed of [`TUBE_START_SPEEDS`] in and out, every reach, every
/// angle, each tried with its two lines as they are now.
fn start_grid(plan: &Planner<'_, '_>, memo: &Memo, pieces: &mut [TubePiece], i: usize) {
    let (_, l1) = plan.segment(i - 1);
    let (_, l2) = plan.segment(i);
    let e_max = l1.min(l2);
    for (angle, curve) in families(plan, false) {
        for f in TUBE_START_SPEEDS {
            let mut reach = e_max;
            for _ in 0..TUBE_START_REACHES {
                let base = Corner {
                    reach,
                    angle,
                    curve,
                    ..Corner::STOP
                };
                let (cap_in, cap_out) = plan.caps(i, &base);
                let cap = cap_in.min(cap_out);
                let c = Corner {
                    s_in: f * cap,
                    s_out: f * cap,
                    ..base
                };
                try_corner(plan, memo, pieces, i, c);
                reach *= TUBE_START_REACH_RATIO;
            }
        }
    }
}

/// One round of the local search on corner `i` (design §14); with `out`,
/// it also tries the corner carrying acceleration out; with `sideways`,
/// the line to the next corner moved sideways; with `both` (and `out`),
/// the acceleration carried in or out of either sign (step 8).
#[allow(clippy::too_many_arguments)]
fn search(
    plan: &Planner<'_, '_>,
    memo: &Memo,
    pieces: &mut [TubePiece],
    i: usize,
    step: f64,
    out: bool,
    sideways: bool,
    both: bool,
    skew: bool,
) {
    let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
        return;
    };
    if cur.is_stop() {
        return;
    }
    if cur.is_jerk() {
        // A corner of turning acceleration has two freedoms, `α` and `μ`
        // (design §14).
        for f in [1.0 + step, 1.0 - step] {
            for which in 0..3 {
                let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
                    return;
                };
                let (fa, fm) = [(f, 1.0), (1.0, f), (f, f)]
                    .get(which)
                    .copied()
                    .unwrap_or((1.0, 1.0));
                let alpha = (cur.accel_out * fa).min(plan.jerk_max(i));
                let mu = (cur.mu * fm).min(plan.mu_max(i));
                if let Some(c) = plan.jerk_choice(i, alpha, mu).filter(|c| *c != cur) {
                    try_corner(plan, memo, pieces, i, c);
                }
            }
        }
        return;
    }
    let (_, l1) = plan.segment(i - 1);
    let (_, l2) = plan.segment(i);
    let e_max = l1.min(l2);
    for f in [1.0 + step, 1.0 - step] {
        let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
            return;
        };
        let (cap_in, cap_out) = plan.caps(i, &cur);
        let tries = [
            Corner {
                reach: (cur.reach * f).min(e_max),
                ..cur
            },
            Corner {
                s_in: (cur.s_in * f).min(cap_in),
                ..cur
            },
            Corner {
                s_out: (cur.s_out * f).min(cap_out),
                ..cur
            },
            Corner {
                s_in: (cur.s_in * f).min(cap_in),
                s_out: (cur.s_out * f).min(cap_out),
                ..cur
            },
            Corner {
                reach: (cur.reach * f).min(e_max),
                s_in: (cur.s_in * f).min(cap_in),
                s_out: (cur.s_out * f).min(cap_out),
                ..cur
            },
        ];
        // The acceleration carried in: from none, braking at `step` of the
        // line's limit; else the current times `1 ± step`.
        let brake = plan
            .along(&plan.segment(i - 1).0)
            .map_or(0.0, |l| l.max_acceleration());
        let accel = if cur.accel == 0.0 {
            -step * brake
        } else {
            (cur.accel * f).max(-brake).min(brake)
        };
        // Either sign (design §14, acceleration carried through): from
        // none, also still speeding up into the corner, and braking out.
        // The acceleration carried out, alike (a corner carries one or the
        // other: trying one drops the other).
        let speed_up = plan
            .along(&plan.segment(i).0)
            .map_or(0.0, |l| l.max_acceleration());
        let accel_out = if cur.accel_out == 0.0 {
            step * speed_up
        } else {
            (cur.accel_out * f).max(-speed_up).min(speed_up)
        };
        let carried = [
            Corner {
                accel,
                accel_out: 0.0,
                ..cur
            },
            Corner {
                accel: 0.0,
                accel_out,
                ..cur
            },
            Corner {
                accel: if cur.accel == 0.0 { -accel } else { accel },
                accel_out: 0.0,
                ..cur
            },
            Corner {
                accel: 0.0,
                accel_out: if cur.accel_out == 0.0 {
                    -accel_out
                } else {
                    accel_out
                },
                ..cur
            },
        ];
        let carried = carried
            .get(
                ..match (out, both) {
                    (false, _) => 1,
                    (true, false) => 2,
                    (true, true) => 4,
                },
            )
            .unwrap_or(&[]);
        for c in tries.into_iter().chain(carried.iter().copied()) {
            if c != cur {
                try_corner(plan, memo, pieces, i, c);
            }
        }
        let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
            return;
        };
        if cur.curve != 0.0 {
            // A curved corner's handle, within `(0, 1/2]`; a new handle may
            // lower the caps: keep the speeds under them.
            let trial = Corner {
                curve: (cur.curve * f).min(TUBE_BEND_MAX_HANDLE),
                ..cur
            };
            let (cap_in, cap_out) = plan.caps(i, &trial);
            let c = Corner {
                s_in: cur.s_in.min(cap_in),
                s_out: cur.s_out.min(cap_out),
                ..trial
            };
            if c != cur {
                try_corner(plan, memo, pieces, i, c);
            }
        } else if let PathLimits::Norm(_) = plan.limits {
            let angle = (cur.angle * f).clamp(TUBE_MIN_HALF_TURN, FRAC_PI_2 - TUBE_MIN_HALF_TURN);
            // A new angle may lower the caps: keep the speeds under them.
            let (cap_in, cap_out) = plan.caps(i, &Corner { angle, ..cur });
            let c = Corner {
                angle,
                s_in: cur.s_in.min(cap_in),
                s_out: cur.s_out.min(cap_out),
                ..cur
            };
            if c != cur {
                try_corner(plan, memo, pieces, i, c);
            }
        }
        // Skewed reaches (design §14, step 9): a motion of §10 that
        // rejoins its outgoing line farther (or nearer) than it left the
        // incoming one: its exit reach alone times `1 ± step`, and its
        // entry reach alone with the exit kept.
        let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
            return;
        };
        if skew && cur.curve == 0.0 {
            let e_out = cur.exit_reach();
            let reach = (cur.reach * f).min(l1);
            let tries = [
                Corner {
                    skew: (e_out * f).min(l2) / cur.reach - 1.0,
                    ..cur
                },
                Corner {
                    reach,
                    skew: e_out / reach - 1.0,
                    ..cur
                },
            ];
            for c in tries {
                if c != cur && c.skew.is_finite() {
                    try_corner(plan, memo, pieces, i, c);
                }
            }
        }
        // The line to the next corner moved sideways, both corners with it
        // (design §14): from none to `step` of the tolerance, else times
        // `1 ± step` (below the tolerance).
        let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
            return;
        };
        let moved = |off: f64| {
            if off == 0.0 {
                step * plan.tolerance
            } else {
                off * f
            }
        };
        // The first and last lines, chords, move with their one corner.
        if sideways && i == 1 && plan.outward(0).is_some() {
            let off = moved(cur.off_in);
            if off < plan.tolerance {
                try_corner(plan, memo, pieces, i, Corner { off_in: off, ..cur });
            }
        }
        let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
            return;
        };
        if sideways && i + 2 == plan.n && plan.outward(i).is_some() {
            let off = moved(cur.off_out);
            if off < plan.tolerance {
                try_corner(
                    plan,
                    memo,
                    pieces,
                    i,
                    Corner {
                        off_out: off,
                        ..cur
                    },
                );
            }
        }
        let Some(cur) = pieces.get(2 * i - 1).map(|p| p.corner) else {
            return;
        };
        let next = pieces.get(2 * i + 1).map(|p| p.corner);
        if let (Some(next), true) = (
            next,
            sideways && i + 2 < plan.n && plan.outward(i).is_some(),
        ) {
            let off = moved(cur.off_out);
            if !next.is_stop() && off < plan.tolerance && off != cur.off_out {
                try_pair(
                    plan,
                    memo,
                    pieces,
                    i,
                    Corner {
                        off_out: off,
                        ..cur
                    },
                    Corner {
                        off_in: off,
                        ..next
                    },
                );
            }
        }
    }
}

impl<'a> Tube<'a> {
    /// The view of a path [`plan_tube`] planned into `pieces` from `points`
    /// and `dim` (a binding that owns the storage keeps those and looks at
    /// them again). Checks the lengths and the time-resolution rule
    /// (design §1; `OutOfRange`) only.
    ///
    /// ```
    /// use jerkplan::path::PathLimits;
    /// use jerkplan::tube::{plan_tube, Tube, TubePiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    /// let mut storage = [TubePiece::default(); 3];
    /// let t = plan_tube(&pts, 2, &lim, Shape::Sine, 0.1, &mut storage).unwrap().duration();
    /// let view = Tube::from_planned(&pts, 2, &storage).unwrap();
    /// assert_eq!(view.duration(), t);
    /// assert!(view.stop_duration() > t);
    /// ```
    pub fn from_planned(
        points: &'a [f64],
        dim: usize,
        pieces: &'a [TubePiece],
    ) -> Result<Tube<'a>, Error> {
        let n = crate::path::check_points(points, dim)?;
        let count = 2 * n - 3;
        let Some(pieces) = pieces.get(..count) else {
            return Err(Error::WrongLength {
                field: Field::Storage,
                expected: count,
                actual: pieces.len(),
            });
        };
        // The time-resolution rule (design §1, §14): a line or corner f64
        // cannot tell from its start time (131 s at 1.8e25 s) is never
        // evaluated; allowed while the positions lost there are within the
        // resolution of the path's coordinates, else `OutOfRange`.
        crate::resolution::check_links(points, dim, pieces.iter(), TubePiece::duration)?;
        let duration = pieces.last().map_or(0.0, |p| p.start + p.duration());
        Ok(Tube {
            points,
            dim,
            pieces,
            duration,
            stop_duration: pieces.iter().map(TubePiece::stop_duration).sum(),
        })
    }
}

impl Tube<'_> {
    /// Total duration in seconds.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The duration stopping at every way point takes (never exceeded; 0 on
    /// a view made by [`Tube::from_planned`], which does not re-plan it).
    pub fn stop_duration(&self) -> f64 {
        self.stop_duration
    }

    /// Number of axes.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Number of way points.
    pub fn len(&self) -> usize {
        self.pieces.len().div_ceil(2) + 1
    }

    /// Always false: a tube path has at least two way points.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The pieces in order: line, corner, line, …, line.
    pub fn pieces(&self) -> &[TubePiece] {
        self.pieces
    }

    /// The corners in order, one per interior way point.
    pub fn corners(&self) -> impl Iterator<Item = &TubePiece> + '_ {
        self.pieces.iter().skip(1).step_by(2)
    }

    /// Every axis's state at `t` into the caller's arrays (each as long as
    /// it is, up to the axis count); outside `[0, duration]` the time is
    /// clamped; at the end exactly the last way point, at rest.
    pub fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        let last = self.points.len() / self.dim.max(1) - 1;
        let end = self
            .points
            .get(last * self.dim..(last + 1) * self.dim)
            .unwrap_or(&[]);
        chain::at(self.pieces, self.duration, end, self.dim, t, p, v, a, j);
    }

    /// Samples every `period` (finite, > 0): `t = k·period` below
    /// `T − ε·period`, then `T` (the rule of [`crate::sampling`]).
    ///
    /// ```
    /// use jerkplan::path::PathLimits;
    /// use jerkplan::tube::{plan_tube, TubePiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    /// let mut storage = [TubePiece::default(); 3];
    /// let path = plan_tube(&pts, 2, &lim, Shape::Smooth, 0.1, &mut storage).unwrap();
    /// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
    /// let mut count = 0;
    /// for s in path.samples(0.01).unwrap() {
    ///     s.state(&mut p, &mut v, &mut a, &mut j);
    ///     count += 1;
    /// }
    /// assert_eq!(count, path.sample_count(0.01).unwrap());
    /// assert_eq!((p, v), ([1.0, 1.0], [0.0, 0.0]));
    /// ```
    pub fn samples(&self, period: f64) -> Result<TubeSamples<'_>, Error> {
        ChainSamples::new(*self, period)
    }

    /// How many samples [`Tube::samples`] yields for `period`.
    pub fn sample_count(&self, period: f64) -> Result<u64, Error> {
        sample_count(self.duration, period)
    }
}

/// One sample of a tube path: its time, to evaluate into the caller's
/// arrays ([`ChainSample::state`]).
pub type TubeSample<'a> = ChainSample<Tube<'a>>;

/// Iterator over a tube path's samples at a fixed period.
pub type TubeSamples<'a> = ChainSamples<Tube<'a>>;

impl ChainPath for Tube<'_> {
    fn duration(&self) -> f64 {
        self.duration
    }

    fn state_at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        self.at(t, p, v, a, j);
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod shortcut_tests {
    use super::*;

    /// The random 3-D path of `tests/tube.rs`.
    const RANDOM_3D: [f64; 15] = [
        0.933924, 0.8397, 0.271742, 0.505464, 0.030307, 0.651791, -0.103239, -0.322375, -0.444202,
        -0.547334, 0.051634, -0.138176, 0.326361, -0.974319, -0.104596,
    ];

    /// A loop where the path crosses itself: segments 0 and 3 cross at
    /// (1.5, 0), the loop's segments 1 and 2 are 1.5 away.
    const LOOP: [f64; 10] = [0.0, 0.0, 3.0, 0.0, 3.0, 1.5, 1.5, 1.5, 1.5, -1.5];

    fn planner<'a>(points: &'a [f64], dim: usize, limits: &'a PathLimits<'a>) -> Planner<'a, 'a> {
        Planner {
            points,
            dim,
            limits,
            shape: Shape::ConstantJerk,
            tolerance: 0.2,
            n: points.len() / dim,
            detour: None,
        }
    }

    /// Design §14, shortcuts across the tube, in order: on the random 3-D
    /// path the jump point from segment 1 to segment 3 is within `m` =
    /// 0.1437 of segments 1, 2 and 3 (the midpoint of the closest pass of
    /// 1 and 3, the shortcut that was not kept, is 0.234 from segment 2,
    /// outside δ = 0.2), and it takes way point 2's slot; no other pair
    /// has a point within `δ − TUBE_SHORTCUT_MIN_SHARE·δ` of all its
    /// segments. On a crossing loop no shortcut is offered.
    #[test]
    fn the_jump_point_is_inside_every_capsule_it_skips() {
        let limits = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
        let plan = planner(&RANDOM_3D, 3, &limits);
        let c = shortcut(&plan, 1, 3).unwrap();
        assert_eq!(c.shortcut, Some((1, 3)));
        assert!(c.eps > 0.1437 && c.eps < 0.1440, "m = {}", c.eps);
        assert_eq!((c.m, &c.index[..4]), (4, &[0, 1, 2, 4][..]));
        let x: [f64; MAX_AXES] =
            core::array::from_fn(|k| if k < 3 { c.points[6 + k] } else { 0.0 });
        for j in 1..=3 {
            let d = segment_distance(&plan.point(j), &plan.point(j + 1), &x);
            assert!(d <= c.eps, "segment {j}: {d}");
        }
        for (s, e) in [(0, 2), (0, 3)] {
            assert!(shortcut(&plan, s, e).is_none());
        }
        let found = shortcuts(&plan);
        assert!(found[0].is_some_and(|c| c.shortcut == Some((1, 3))) && found[1].is_none());
        let limits = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
        let plan = planner(&LOOP, 2, &limits);
        assert!(shortcuts(&plan).iter().all(Option::is_none));
        // The centre of segments 0 ..= 3 there is far from them all.
        let (_, m) = shortcut_centre(&plan, 0, 3, [1.5; MAX_AXES]);
        assert!(m > 0.5, "m = {m}");
    }

    /// Design §14, the corners on the inset polyline: every interior way
    /// point of the random 3-D path is moved inside its corner (to `0.8·δ`
    /// from both of its segments' lines where its depth is not capped by a
    /// segment's length), the inset segments' ends are within `ε < δ` of
    /// the path's segments, and a stop at a moved point reports its
    /// distance to the path's segments, not 0.
    #[test]
    fn the_inset_polyline_is_within_its_slack_and_a_stop_there_is_measured() {
        let limits = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
        let plan = planner(&RANDOM_3D, 3, &limits);
        let c = inset(&plan, 0.8).unwrap();
        assert_eq!(c.m, 5);
        assert!(c.eps > 0.1 && c.eps < 0.2, "{}", c.eps);
        let at = Planner {
            points: &c.points[..c.m * 3],
            n: c.m,
            detour: Some(Detour {
                path: &RANDOM_3D,
                s: 0,
                e: 0,
                inset: c.eps,
                delta: 0.2,
                every: true,
            }),
            ..plan
        };
        for i in 1..4 {
            let stop = at.stop_corner(i);
            assert!(
                stop.deviation > 0.1 && stop.deviation <= c.eps,
                "{}",
                stop.deviation
            );
            assert_eq!(stop.deviation_bound, stop.deviation);
        }
        // No slack is left for the lines at the whole depth.
        assert!(inset(&plan, 1.0).is_none());
    }

    /// Design §14, the corners on the inset polyline, of a collapsed
    /// polyline: an L of 5 chords whose first chain is off its merged
    /// segment by 1e-11 (`ε_c`) collapses to 4 way points; their inset
    /// polyline keeps the collapsed polyline's way point numbers, its
    /// moved points within `ε < δ − ε_c` of the collapsed segments; its
    /// plan is inside the tube (every bound at most `δ`, at least `ε_c`,
    /// which raises it) and passes the merged way points; an `ε_c` of the
    /// whole tolerance leaves no inset polyline.
    #[test]
    fn the_inset_of_a_collapsed_polyline_is_inside_the_tube_shrunk_by_its_eps() {
        let limits = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
        let pts = [
            0.0, 0.0, 0.5, 1e-11, 1.0, 0.0, 1.0, 0.25, 1.0, 0.5, 1.0, 0.2,
        ];
        let plan = planner(&pts, 2, &limits);
        let b = collapse(&plan, TUBE_COLLAPSE_STRAIGHT, 0).unwrap();
        assert_eq!((b.m, &b.index[..4]), (4, &[0, 2, 4, 5][..]));
        assert!(b.eps > 0.0 && b.eps < 2e-11, "{}", b.eps);
        let c = inset_collapsed(&plan, &b, 0.8).unwrap();
        assert!(c.inset && c.m == 4 && c.index == b.index);
        assert!(c.eps > 0.1 && c.eps < 0.2 - b.eps, "{}", c.eps);
        let q = |v: &[f64], i: usize| -> [f64; MAX_AXES] {
            core::array::from_fn(|k| if k < 2 { v[2 * i + k] } else { 0.0 })
        };
        for i in 0..3 {
            for j in [i, i + 1] {
                let d = segment_distance(&q(&b.points, i), &q(&b.points, i + 1), &q(&c.points, j));
                assert!(d <= c.eps, "segment {i}, point {j}: {d}");
            }
        }
        let mut pieces = [TubePiece::default(); 9];
        let d = plan_collapsed(&plan, &c, Some(&b), &mut pieces, &TUBE_LADDER).unwrap();
        assert!(d > 0.0 && d.is_finite());
        for (k, p) in pieces.iter().enumerate() {
            if k % 2 == 1 {
                assert!(p.deviation_bound <= 0.2, "piece {k}: {}", p.deviation_bound);
                assert!(
                    p.deviation_bound >= b.eps,
                    "piece {k}: {}",
                    p.deviation_bound
                );
            }
        }
        // Way points 1 and 3 are merged: passes of zero duration.
        assert!(pieces[1].duration() == 0.0 && pieces[5].duration() == 0.0);
        let whole = Collapsed { eps: 0.2, ..b };
        assert!(inset_collapsed(&plan, &whole, 0.8).is_none());
    }

    /// A stop at the jump point reports its distance to the two segments
    /// it joins, within `m` (design §14).
    #[test]
    fn a_stop_at_the_jump_point_is_measured() {
        let limits = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
        let plan = planner(&RANDOM_3D, 3, &limits);
        let c = shortcut(&plan, 1, 3).unwrap();
        let at = Planner {
            points: &c.points[..c.m * 3],
            n: c.m,
            detour: Some(Detour {
                path: &RANDOM_3D,
                s: 1,
                e: 3,
                inset: c.eps,
                delta: 0.2,
                every: false,
            }),
            ..plan
        };
        let stop = at.stop_corner(2);
        assert!(stop.deviation > 0.14 && stop.deviation <= c.eps);
        assert!(stop.deviation_bound <= c.eps);
    }
}
