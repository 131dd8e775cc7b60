//! Paths through many way points in `d` dimensions (thesis ch. 4, design §5):
//! straight lines (eq. 14, `p(t) = ps + u·q(t)` with `q` a 1-D
//! [`Segment`]) joined around each interior way point by a
//! [`crate::blend`] that starts `ε` before and ends `ε` after it.
//!
//! The planner does bounded work per way point and allocates nothing: the
//! caller provides one [`WaypointPlan`] slot per way point.
//!
//! Steps (each a function below): geometry and per-piece limits → effective
//! tightness (clamped so blends never overlap; 0 at a reversal) → way-point
//! speeds (request, `vmax`, blend caps of eqs. 26 and 28) → backward and
//! forward passes until every straight piece can change speed within its
//! length → 1-D segments and piece times.

use crate::blend::BlendShape;
use crate::error::{Error, Field};
use crate::limits::{acceleration_range, jerk_range, Limits, DERIVED_MAX, DERIVED_MIN};
use crate::orientation::{plan_rotations, AngularState, Orientations, RotationPlan};
use crate::segment::{
    max_speed_within, monotone_duration, plan_monotone, plan_segment, ramp_kinematics,
    reachable_speed_towards, Case, Segment,
};
use crate::shape::Shape;
use core::cell::RefCell;
use libm::{cbrt, fabs, sqrt};

// The path's tolerances, named (with why their values) in `tolerance` and
// re-exported here where paths have always offered them.
use crate::tolerance::{
    BEST_SPEED_STEPS, CONTINUED_SPEED_RELATIVE, FIT_MIN_SHRINK, FIT_ROUND_UP, ROTATION_END_RELATIVE,
};
pub use crate::tolerance::{COLLINEAR_TOLERANCE, REVERSAL_TOLERANCE, SPEED_FLOOR_RELATIVE};

// The queries a stream's re-plan asks of a planned path.
mod query;
pub(crate) use query::{continue_with_jerk, stop_distance_with_jerk, Restart, StopAlong};

/// Limits of a path: on the norms of v, a, j (Cartesian), or per axis (joint
/// space).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathLimits<'a> {
    /// `|v| ≤ vmax`, `|a| ≤ amax`, `|j| ≤ jmax` in the Euclidean norm.
    Norm(Limits),
    /// `|v_k| ≤ vmax[k]` etc. for every axis `k`.
    PerAxis(AxisLimits<'a>),
}

/// Per-axis limits, validated in their constructor.
///
/// ```
/// use jerkplan::path::AxisLimits;
/// let v = [1.0, 2.0];
/// let a = [10.0, 10.0];
/// let j = [100.0, 50.0];
/// assert!(AxisLimits::new(&v, &a, &j).is_ok());
/// assert!(AxisLimits::new(&v, &a, &[100.0]).is_err());
/// // Axis 1's jerk limit is beyond what its acceleration limit allows.
/// assert!(matches!(
///     AxisLimits::new(&v, &a, &[100.0, 1e150]),
///     Err(jerkplan::Error::LimitOutOfRangeAt { index: 1, .. })
/// ));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisLimits<'a> {
    v: &'a [f64],
    a: &'a [f64],
    j: &'a [f64],
}

impl<'a> AxisLimits<'a> {
    /// Three slices of one length, every value finite and positive, and
    /// each axis's limits within the range [`Limits::new`] accepts (the same
    /// rule, axis by axis: [`Error::LimitOutOfRangeAt`] names the limit, the
    /// axis and the range).
    pub fn new(
        max_velocity: &'a [f64],
        max_acceleration: &'a [f64],
        max_jerk: &'a [f64],
    ) -> Result<Self, Error> {
        let n = max_velocity.len();
        for (s, field) in [
            (max_velocity, Field::AxisMaxVelocity),
            (max_acceleration, Field::AxisMaxAcceleration),
            (max_jerk, Field::AxisMaxJerk),
        ] {
            if s.len() != n {
                return Err(Error::WrongLength {
                    field,
                    expected: n,
                    actual: s.len(),
                });
            }
            for (index, &value) in s.iter().enumerate() {
                if !value.is_finite() {
                    return Err(Error::NotFiniteAt {
                        field,
                        index,
                        value,
                    });
                }
                if value <= 0.0 {
                    return Err(Error::OutOfDomainAt {
                        field,
                        index,
                        value,
                    });
                }
            }
        }
        // Each axis under the rule of `Limits::new` (vmax, then amax given
        // it, then jmax given amax): the limits along any line are these
        // divided by direction cosines, and an axis's own ramp is planned
        // from its own limits when the path runs along it.
        let axes = max_velocity.iter().zip(max_acceleration).zip(max_jerk);
        for (index, ((&v, &a), &j)) in axes.enumerate() {
            for (field, value, (min, max)) in [
                (Field::AxisMaxVelocity, v, (DERIVED_MIN, DERIVED_MAX)),
                (Field::AxisMaxAcceleration, a, acceleration_range(v)),
                (Field::AxisMaxJerk, j, jerk_range(a)),
            ] {
                if !(min..=max).contains(&value) {
                    return Err(Error::LimitOutOfRangeAt {
                        field,
                        index,
                        value,
                        min,
                        max,
                    });
                }
            }
        }
        Ok(AxisLimits {
            v: max_velocity,
            a: max_acceleration,
            j: max_jerk,
        })
    }

    /// Number of axes.
    pub fn len(&self) -> usize {
        self.v.len()
    }

    /// Velocity limit per axis.
    pub fn max_velocity(&self) -> &'a [f64] {
        self.v
    }

    /// Acceleration limit per axis.
    pub fn max_acceleration(&self) -> &'a [f64] {
        self.a
    }

    /// Jerk limit per axis.
    pub fn max_jerk(&self) -> &'a [f64] {
        self.j
    }

    /// Whether there are no axes.
    pub fn is_empty(&self) -> bool {
        self.v.is_empty()
    }

    /// The largest path limits along unit direction `u` that keep every
    /// axis within its own: `min_k vmax_k/|u_k|` and so on (design §5).
    fn along(&self, u: impl Iterator<Item = f64> + Clone) -> Result<Limits, Error> {
        let min_ratio = |lim: &[f64]| {
            u.clone()
                .zip(lim.iter())
                .filter(|(uk, _)| *uk != 0.0)
                .map(|(uk, l)| l / fabs(uk))
                .fold(f64::INFINITY, f64::min)
        };
        let l = Limits::positive(min_ratio(self.v), min_ratio(self.a), min_ratio(self.j));
        l.map_err(|_| Error::OutOfRange)
    }
}

/// Options of a path: tightness, speeds, shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathOptions<'a> {
    /// Default tightness `ε` of every interior way point (distance units):
    /// the largest a blend there may take (design §5: clamped to half of
    /// each adjacent line, and shortened to what its planned speed needs).
    pub tightness: f64,
    /// Optional tightness per way point (length `n`; first and last unused).
    pub tightness_per_waypoint: Option<&'a [f64]>,
    /// Optional requested speed per way point, absolute (distance units per
    /// second, in the norm or along the path for per-axis limits);
    /// `f64::INFINITY` means "as fast as allowed"; below
    /// [`SPEED_FLOOR_RELATIVE`]·vmax, a stop. First and last unused: a path
    /// starts and ends at rest.
    pub speeds: Option<&'a [f64]>,
    /// Ramp shape of the straight pieces; `Smooth` also selects the
    /// jerk-continuous blend (`k = 5`), the others the thesis's (`k = 15/2`).
    pub shape: Shape,
}

impl Default for PathOptions<'_> {
    fn default() -> Self {
        PathOptions {
            tightness: 0.0,
            tightness_per_waypoint: None,
            speeds: None,
            shape: Shape::Sine,
        }
    }
}

/// What the path does at a way point: the faster of what it can do there
/// (issue 10, item 1). The ends of a path are always `Stop`.
///
/// ```
/// use jerkplan::path::{plan_path, CornerChoice, PathLimits, PathOptions, WaypointPlan};
/// use jerkplan::Limits;
/// // A straight line through a middle point, then a right-angle corner.
/// let pts = [0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 2.0, 1.0];
/// let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
/// let opts = PathOptions { tightness: 0.2, ..Default::default() };
/// let mut slots = [WaypointPlan::default(); 4];
/// let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
/// let c: Vec<_> = (0..4).map(|i| path.waypoint(i).unwrap().corner().name()).collect();
/// assert_eq!(c, ["stop", "pass", "blend", "stop"]);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CornerChoice {
    /// A blend around the way point (thesis eqs. 20–23).
    Blend,
    /// Straight through, without a blend and without stopping: collinear
    /// way points (design §5).
    Pass,
    /// The path stops exactly at the way point.
    #[default]
    Stop,
}

impl CornerChoice {
    /// A stable name for bindings and files: `blend`, `pass`, `stop`.
    pub const fn name(self) -> &'static str {
        match self {
            CornerChoice::Blend => "blend",
            CornerChoice::Pass => "pass",
            CornerChoice::Stop => "stop",
        }
    }
}

/// What the planner decided for one way point, and the straight piece that
/// leaves it. The caller provides one per way point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WaypointPlan {
    /// `|p_{i+1} − p_i|` (0 for the last way point).
    pub(crate) length: f64,
    /// Limits along the outgoing line.
    pub(crate) limits: Option<Limits>,
    /// Effective tightness.
    pub(crate) eps: f64,
    /// Planned speed at the way point.
    pub(crate) speed: f64,
    /// Start time of the blend (or of the line when there is no blend).
    pub(crate) t0: f64,
    /// Duration of the blend, `2ε/s` (0 without one).
    pub(crate) blend_duration: f64,
    /// The blend polynomial chosen for this corner.
    pub(crate) blend: Option<BlendShape>,
    /// Stop here so that a long rotation can be synchronised (design §5).
    pub(crate) force_stop: bool,
    /// The outgoing line is stretched in time for a rotation.
    pub(crate) stretched: bool,
    /// Start time of the outgoing straight piece.
    pub(crate) line_t0: f64,
    /// The outgoing straight piece's 1-D profile, from `p_i + ε_i·u_i`
    /// (inside a collinear chain: its window of the chain's one segment).
    pub(crate) line: Option<Segment>,
    /// Collinear, passed inside a chain planned as one segment: its speed
    /// is the chain's at the instant it passes (not a look-ahead node).
    pub(crate) chained: bool,
    /// What the path does here.
    pub(crate) corner: CornerChoice,
    /// A blend whose tightness follows its planned speed (issue 10): the
    /// look-ahead gives it the smallest tightness that speed needs,
    /// [`tightness_at`], up to `eps_max`.
    pub(crate) flexible: bool,
    /// The largest tightness of a flexible blend (its speed cap's).
    pub(crate) eps_max: f64,
    /// `need(v) = max(A·v², B·v^1.5)` of a flexible blend, `[A, B]` per
    /// blend polynomial of [`blend_choices`] (the inverse of eqs. 26 and
    /// 28, per axis the largest).
    pub(crate) need: [[f64; 2]; 2],
    /// The outgoing line's duration from rest to rest, once costed
    /// ([`rest_time`]).
    pub(crate) rest: Option<f64>,
    /// The corner's best tightness ([`best_tightness`]), once found.
    pub(crate) best: Option<f64>,
}

impl WaypointPlan {
    /// Effective tightness `ε` (0: the path stops exactly at the way point).
    pub fn effective_tightness(&self) -> f64 {
        self.eps
    }

    /// Planned speed through the way point (0 at both ends and at stops).
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Blend, pass or stop: what the path does at this way point.
    pub fn corner(&self) -> CornerChoice {
        self.corner
    }
}

/// What a piece of a path is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PieceKind {
    /// A straight line with a 1-D profile.
    Line,
    /// A blend around an interior way point.
    Blend,
}

impl PieceKind {
    /// Every kind, in the order of their C numbers.
    pub const ALL: [PieceKind; 2] = [PieceKind::Line, PieceKind::Blend];

    /// The stable name every binding uses: `line`, `blend`.
    ///
    /// ```
    /// use jerkplan::path::PieceKind;
    /// assert_eq!(PieceKind::Line.name(), "line");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            PieceKind::Line => "line",
            PieceKind::Blend => "blend",
        }
    }
}

/// One piece of a path in time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPiece {
    /// Line or blend.
    pub kind: PieceKind,
    /// The way point it belongs to (a blend's corner, a line's start).
    pub waypoint: usize,
    /// Start time.
    pub start: f64,
    /// End time.
    pub end: f64,
}

/// A planned path: a view of the way points and the caller's plan slots.
#[derive(Clone, Copy, Debug)]
pub struct Path<'a> {
    points: &'a [f64],
    dim: usize,
    plans: &'a [WaypointPlan],
    rotations: Option<&'a [RotationPlan]>,
    duration: f64,
}

/// Plans a path through `points` (flat, `n·dim` coordinates, way point
/// after way point), filling `storage[..n]`.
///
/// ```
/// use jerkplan::path::{plan_path, PathLimits, PathOptions, WaypointPlan};
/// use jerkplan::Limits;
/// // An L-shaped 2-D path with a blend of tightness 0.1 at the corner.
/// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
/// let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
/// let opts = PathOptions { tightness: 0.1, ..Default::default() };
/// let mut slots = [WaypointPlan::default(); 3];
/// let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
/// assert!(path.waypoint(1).unwrap().speed() > 0.0);
/// let mut p = [0.0; 2];
/// path.at(path.duration(), &mut p, &mut [0.0; 2], &mut [0.0; 2], &mut [0.0; 2]);
/// assert_eq!(p, [1.0, 1.0]);
/// ```
pub fn plan_path<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &PathLimits<'_>,
    options: &PathOptions<'_>,
    storage: &'a mut [WaypointPlan],
) -> Result<Path<'a>, Error> {
    plan(
        points,
        dim,
        limits,
        options,
        storage,
        None,
        (0.0, 0.0, 0.0),
        None,
    )
}

/// [`plan_path`] for a path that continues a motion (the stream's re-plan,
/// design §1): it starts at `points[0]` with speed `start_speed` along the
/// first line and acceleration `start_accel` along it, which the
/// look-ahead may not lower, and way point 1's tightness may use the whole
/// first line (the line is the rest of a previous one, whose earlier blend
/// is already behind). A non-zero `start_accel` (the stream's stop from the
/// next tick) plans the first line with the any-state segment
/// ([`crate::segment::plan_segment`]); it must not reverse. With
/// `Smooth`, a non-zero `start_jerk` (the arm's, at a stream's tick) plans
/// the first line again from it ([`continue_with_jerk`]). Fails with
/// `Error::Infeasible` when the first line cannot bring the start state to
/// the speed the rest of the path allows.
pub(crate) fn plan_path_continuing<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &PathLimits<'_>,
    options: &PathOptions<'_>,
    start: (f64, f64, f64),
    storage: &'a mut [WaypointPlan],
) -> Result<Path<'a>, Error> {
    plan(points, dim, limits, options, storage, None, start, None)
}

/// [`plan_path_continuing`] with orientations. `carried`, if given, is the
/// rotation already in progress on the first line (section 0), with its
/// start time and stretch relative to this path: it is kept as it is, and
/// the sections after it are planned and synchronised as in
/// [`plan_path_oriented`], but for section 1, which starts once the arm
/// has passed way point 1 *and* the carried rotation is over (design §5,
/// "Pushing with orientations": the first line re-planned from the arm's
/// state need not pass way point 1 exactly when the running plan did).
#[allow(clippy::too_many_arguments)]
pub(crate) fn plan_path_oriented_continuing<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &PathLimits<'_>,
    options: &PathOptions<'_>,
    orientations: &Orientations<'_>,
    start: (f64, f64, f64),
    carried: Option<RotationPlan>,
    storage: &'a mut [WaypointPlan],
    rotations: &'a mut [RotationPlan],
) -> Result<Path<'a>, Error> {
    plan(
        points,
        dim,
        limits,
        options,
        storage,
        Some((orientations, rotations)),
        start,
        carried,
    )
}

/// [`plan_path`] with an orientation per way point: fills `rotations[..n]`
/// too. A rotation that needs longer than its section of translation makes
/// the translation stop at the section's two way points (the thesis: "the
/// position motion should slow or stop at the way point") and, if still
/// needed, stretches that straight piece in time so both arrive together;
/// shorter rotations are stretched to the translation's time.
///
/// ```
/// use jerkplan::orientation::{Orientations, RotationPlan};
/// use jerkplan::path::{plan_path_oriented, PathLimits, PathOptions, WaypointPlan};
/// use jerkplan::Limits;
/// let pts = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
/// // A quarter turn about z on the way.
/// let h = core::f64::consts::FRAC_1_SQRT_2;
/// let q = [1.0, 0.0, 0.0, 0.0, h, 0.0, 0.0, h];
/// let o = Orientations { quaternions: &q, limits: Limits::new(1.0, 5.0, 50.0).unwrap() };
/// let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
/// let (mut slots, mut rots) = ([WaypointPlan::default(); 2], [RotationPlan::default(); 2]);
/// let path = plan_path_oriented(&pts, 3, &lim, &PathOptions::default(), &o, &mut slots, &mut rots).unwrap();
/// let end = path.orientation_at(path.duration()).unwrap();
/// assert!((end.q[0] - h).abs() < 1e-12 && (end.q[3] - h).abs() < 1e-12);
/// ```
pub fn plan_path_oriented<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &PathLimits<'_>,
    options: &PathOptions<'_>,
    orientations: &Orientations<'_>,
    storage: &'a mut [WaypointPlan],
    rotations: &'a mut [RotationPlan],
) -> Result<Path<'a>, Error> {
    plan(
        points,
        dim,
        limits,
        options,
        storage,
        Some((orientations, rotations)),
        (0.0, 0.0, 0.0),
        None,
    )
}

#[allow(clippy::too_many_arguments)]
fn plan<'a>(
    points: &'a [f64],
    dim: usize,
    limits: &PathLimits<'_>,
    options: &PathOptions<'_>,
    storage: &'a mut [WaypointPlan],
    orientation: Option<(&Orientations<'_>, &'a mut [RotationPlan])>,
    start: (f64, f64, f64),
    carried: Option<RotationPlan>,
) -> Result<Path<'a>, Error> {
    let (start_speed, start_accel, start_jerk) = start;
    let n = validate(points, dim, limits, options, storage.len())?;
    let plans = storage.get_mut(..n).ok_or(Error::WrongLength {
        field: Field::Storage,
        expected: n,
        actual: 0,
    })?;
    let shape = options.shape;
    geometry(points, dim, limits, plans)?;
    let rotations = match orientation {
        Some((o, r)) => {
            let capacity = r.len();
            let r = r.get_mut(..n).ok_or(Error::WrongLength {
                field: Field::Storage,
                expected: n,
                actual: capacity,
            })?;
            plan_rotations(o, shape, r)?;
            if let (Some(c), Some(first)) = (carried, r.first_mut()) {
                *first = c;
            }
            Some(r)
        }
        None => None,
    };
    if !(start_speed >= 0.0) || !start_speed.is_finite() {
        return Err(Error::NotFinite {
            field: Field::Speed,
            value: start_speed,
        });
    }
    if !start_accel.is_finite() {
        return Err(Error::NotFinite {
            field: Field::StartAcceleration,
            value: start_accel,
        });
    }
    if let Some(first) = plans.first_mut() {
        // A continued path's first line is the rest of a previous one, whose
        // direction (and so its per-axis limits) the new geometry repeats
        // only to round-off: a start speed an ulp or so above this line's
        // usable limit is that round-off, not a request.
        let usable = first
            .limits
            .map_or(f64::INFINITY, |l| shape.usable_max_velocity(&l));
        first.speed =
            if start_speed > usable && start_speed <= usable * (1.0 + CONTINUED_SPEED_RELATIVE) {
                usable
            } else {
                start_speed
            };
    }
    // Each round either finishes or forces at least one more stop, so at
    // most n rounds; in practice one or two (design §5 synchronisation).
    let mut duration = 0.0;
    let first = usize::from(carried.is_some());
    for _ in 0..=n {
        duration = plan_fastest(
            points,
            dim,
            limits,
            options,
            start_speed > 0.0,
            start_accel,
            plans,
        )?;
        // From a stream's tick, `Smooth` starts from the arm's jerk too
        // (its promise of jerk continuity, design §7); the other shapes
        // may step within ±jmax. Before the rotations are timed, so that
        // they follow the line as it will run (design §5, "Pushing with
        // orientations").
        if shape == Shape::Smooth && start_jerk != 0.0 {
            duration = continue_with_jerk(plans, shape, start_accel, start_jerk)?;
        }
        let Some(r) = rotations.as_deref() else { break };
        if !force_stops_for_rotations(plans, r, first) {
            stretch_lines_for_rotations(plans, r, first);
            duration = layout(plans);
            break;
        }
    }
    if !duration.is_finite() {
        return Err(Error::OutOfRange);
    }
    times_resolved(points, dim, plans)?;
    let rotations = rotations.map(|r| {
        // A carried section keeps its own timing.
        for i in first..n {
            let (t0, t1) = (section_start(plans, r, i, first), pass_time(plans, i + 1));
            if let Some(rot) = r.get_mut(i) {
                rot.t0 = t0;
                let need = rot.min_duration();
                // A rotation so small that stretching it overflows (a
                // subnormal duration) is left unstretched: it is over at once.
                let stretch = (t1 - t0) / need;
                rot.stretch = if need > 0.0 && i + 1 < n && stretch.is_finite() {
                    stretch.max(1.0)
                } else {
                    1.0
                };
            }
        }
        &*r
    });
    if let Some(r) = rotations {
        rotations_resolved(r)?;
    }
    let path = Path {
        points,
        dim,
        plans,
        rotations,
        duration,
    };
    // A rotation can outlast a finite translation beyond f64 (found by
    // `fuzz/`: an angular velocity limit of 2.2e-308 rad/s gave a motion
    // end of +inf): the same refusal as a translation that long.
    if !path.motion_end().is_finite() {
        return Err(Error::OutOfRange);
    }
    Ok(path)
}

/// One call of the first line's any-state segment (`plan_segment` from
/// `(0, v1, a1)` to `(len, v2)`): its arguments and result.
#[derive(Clone, Copy)]
struct FirstLine {
    args: [u64; 4],
    limits: Limits,
    shape: Shape,
    seg: Result<Segment, Error>,
}

/// The first line's any-state segments of one [`plan_fastest`] (the last
/// two calls), for the calls that repeat them: the stop plan's costing
/// ([`stop_duration`]) and its plan ([`plan_lines`]) plan the same line
/// from the same start, and so does the choice wherever its first corner
/// stops. `plan_segment` is a pure function of its arguments, compared
/// bit for bit here, so a repeat returns exactly what the call would: the
/// plans do not change, only the any-state solves (most of a continued
/// path's cost) are not repeated.
struct FirstLines(RefCell<([Option<FirstLine>; 2], usize)>);

impl FirstLines {
    fn new() -> Self {
        FirstLines(RefCell::new(([None; 2], 0)))
    }

    /// `plan_segment(0, len, v1, v2, a1, l, shape)`, once per arguments
    /// (the older of the two kept calls is replaced).
    fn plan(
        &self,
        len: f64,
        v1: f64,
        v2: f64,
        a1: f64,
        l: &Limits,
        shape: Shape,
    ) -> Result<Segment, Error> {
        // Never borrowed twice (no call here re-enters); were it, the
        // segment is planned without the memo.
        let Ok(mut memo) = self.0.try_borrow_mut() else {
            return plan_segment(0.0, len, v1, v2, a1, l, shape);
        };
        let (slots, older) = &mut *memo;
        let args = [len.to_bits(), v1.to_bits(), v2.to_bits(), a1.to_bits()];
        let same = |m: &&FirstLine| m.args == args && m.limits == *l && m.shape == shape;
        if let Some(m) = slots.iter().flatten().find(same) {
            return m.seg;
        }
        let seg = plan_segment(0.0, len, v1, v2, a1, l, shape);
        if let Some(slot) = slots.get_mut(*older) {
            *slot = Some(FirstLine {
                args,
                limits: *l,
                shape,
                seg,
            });
        }
        *older = 1 - *older;
        seg
    }
}

/// The per-corner choice step (issue 10, item 1): plans the translation
/// with each corner's own choice ([`CornerMode::Chosen`]: the faster of a
/// blend whose tightness follows its speed, up to the requested one, and a
/// stop, [`tightness_and_caps`]) and costs it against a stop at every
/// corner ([`stop_duration`]), and keeps the faster (ties: the choices).
/// Hence, by construction, never slower than stopping at every way point.
/// Bounded work, O(n): one look-ahead and one line plan for the choices;
/// per corner at most [`BEST_SPEED_STEPS`] + 1 tests of a speed
/// ([`best_tightness`]) and four line durations ([`corner_cost`], one of
/// them the rest-to-rest duration its neighbour shares, [`rest_time`]);
/// the stop plan's costing from those durations, or for continued paths
/// and collinear way points one more look-ahead and line costing (and for
/// the latter the choice planned again); the stop plan itself only where
/// it is the faster. Returns the duration.
fn plan_fastest(
    points: &[f64],
    dim: usize,
    limits: &PathLimits<'_>,
    options: &PathOptions<'_>,
    continuing: bool,
    start_accel: f64,
    plans: &mut [WaypointPlan],
) -> Result<f64, Error> {
    let shape = options.shape;
    let first = FirstLines::new();
    let prepare = |mode: CornerMode, plans: &mut [WaypointPlan]| {
        let collinear = tightness_and_caps(points, dim, limits, options, continuing, mode, plans);
        look_ahead(shape, continuing, plans);
        collinear
    };
    let run = |mode: CornerMode, plans: &mut [WaypointPlan]| {
        let collinear = prepare(mode, plans);
        plan_lines(shape, start_accel, &first, plans).map(|()| (layout(plans), collinear))
    };
    // A path from rest with no collinear way point stops at every interior
    // way point in the stop plan: its duration is the sum of the lines'
    // rest-to-rest durations, which the corners' choice costs anyway.
    // Otherwise (a continued path, which may not be able to stop where it
    // could blend: `None`; collinear passes; chains) the stop plan's own
    // speeds are costed, [`stop_duration`], before the choice is planned.
    let simple = !continuing && start_accel == 0.0;
    let early_stop = if simple {
        None
    } else {
        prepare(CornerMode::Stop, plans);
        Some(stop_duration(shape, start_accel, &first, plans))
    };
    let chosen = run(CornerMode::Chosen, plans);
    let stop = match (early_stop, &chosen) {
        (Some(s), _) => s,
        (None, Ok((_, false))) => {
            let mut t = 0.0;
            for i in 0..plans.len().saturating_sub(1) {
                t += rest_time(plans, i, shape);
            }
            t.is_finite().then_some(t)
        }
        // Collinear passes, or no plan to keep: the stop plan's own costing.
        (None, _) => {
            prepare(CornerMode::Stop, plans);
            let s = stop_duration(shape, start_accel, &first, plans);
            if chosen.is_ok() && s.is_some() {
                // Restores the choice's plan for the comparison below.
                return match run(CornerMode::Chosen, plans) {
                    Ok((c, _)) if s.is_some_and(|s| s < c) => keep_stop(c, &run, plans),
                    other => other.map(|(c, _)| c),
                };
            }
            s
        }
    };
    match (chosen.map(|(c, _)| c), stop) {
        (Ok(c), Some(s)) if s < c => keep_stop(c, &run, plans),
        (Ok(c), _) => Ok(c),
        (Err(e), Some(_)) => run(CornerMode::Stop, plans).map(|(s, _)| s).map_err(|_| e),
        // A continued path starts at the arm's speed on a line planned for
        // the running plan's corners; where a new choice downstream asks
        // for a speed the first line can no longer reach, the thesis's rule
        // (which the stream planned with before) is the last resort.
        (Err(e), None) if continuing => run(CornerMode::Requested, plans)
            .map(|(d, _)| d)
            .map_err(|_| e),
        (Err(e), None) => Err(e),
    }
}

/// Plans the stop at every corner where its costing beat the choice's
/// duration `chosen`; the costing and the plan sum the same durations in
/// another order, so at a near tie the plan decides (and the choice is
/// planned again).
fn keep_stop(
    chosen: f64,
    run: &impl Fn(CornerMode, &mut [WaypointPlan]) -> Result<(f64, bool), Error>,
    plans: &mut [WaypointPlan],
) -> Result<f64, Error> {
    match run(CornerMode::Stop, plans) {
        Ok((s, _)) if s < chosen => Ok(s),
        _ => run(CornerMode::Chosen, plans).map(|(c, _)| c),
    }
}

/// The duration [`plan_lines`] and [`layout`] would give the way points'
/// current speeds and tightnesses, from line durations alone
/// ([`monotone_duration`]; the first line from a moving start by its
/// any-state plan): `None` where a line cannot be planned. Visits the same
/// nodes and chains as [`plan_lines`].
fn stop_duration(
    shape: Shape,
    a1: f64,
    first: &FirstLines,
    plans: &mut [WaypointPlan],
) -> Option<f64> {
    let n = plans.len();
    let mut t = 0.0;
    let mut a = 0;
    while a + 1 < n {
        let b = next_node(plans, a);
        let (len, l) = chain(plans, a, b);
        let l = l?;
        let w = *plans.get(a)?;
        let next_speed = plans.get(b).map_or(0.0, |p| p.speed);
        let from_rest = b == a + 1 && w.speed == 0.0 && next_speed == 0.0 && w.eps == 0.0;
        if w.eps > 0.0 && w.speed > 0.0 {
            t += 2.0 * w.eps / w.speed;
        }
        t += if a == 0 && a1 != 0.0 {
            let seg = first.plan(len, w.speed, next_speed, a1, &l, shape).ok()?;
            if seg.case() == Case::Reverses {
                return None;
            }
            seg.duration()
        } else {
            // A whole line from rest to rest: the corners' costing shares it.
            let d = if from_rest && plans.get(b).is_some_and(|p| p.eps == 0.0) {
                rest_time(plans, a, shape)
            } else {
                monotone_duration(len, w.speed, next_speed, &l, shape)
            };
            if !d.is_finite() {
                return None;
            }
            d
        };
        a = b;
    }
    Some(t)
}

/// When the translation passes way point `i`: the middle of its blend, or
/// the instant it stops there.
fn pass_time(plans: &[WaypointPlan], i: usize) -> f64 {
    plans
        .get(i)
        .map_or(f64::INFINITY, |w| w.t0 + 0.5 * w.blend_duration)
}

/// When section `i`'s rotation starts: when the translation passes way
/// point `i`, and for the section after a carried rotation (`i == first
/// == 1`) not before that rotation is over (design §5, "Pushing with
/// orientations"). `r` holds the carried rotation's timing already.
fn section_start(plans: &[WaypointPlan], r: &[RotationPlan], i: usize, first: usize) -> f64 {
    let pass = pass_time(plans, i);
    match (i == first && first == 1, r.first()) {
        (true, Some(c)) => pass.max(c.t0 + c.stretch * c.min_duration()),
        _ => pass,
    }
}

/// Whether way point `i` is a stop (the ends always are).
fn stops_at(plans: &[WaypointPlan], i: usize) -> bool {
    i == 0 || i + 1 >= plans.len() || plans.get(i).is_some_and(|w| w.speed == 0.0)
}

/// Marks the ends of every section whose rotation is longer than its
/// translation as stops; returns whether it marked any new one.
fn force_stops_for_rotations(plans: &mut [WaypointPlan], r: &[RotationPlan], first: usize) -> bool {
    let mut changed = false;
    for i in first..plans.len().saturating_sub(1) {
        let need = r.get(i).map_or(0.0, |x| x.min_duration());
        if need <= pass_time(plans, i + 1) - section_start(plans, r, i, first) {
            continue;
        }
        for k in [i, i + 1] {
            if !stops_at(plans, k) {
                if let Some(w) = plans.get_mut(k) {
                    w.force_stop = true;
                    changed = true;
                }
            }
        }
    }
    changed
}

/// With both ends of a section at rest, its translation is one rest-to-rest
/// line: stretch it in time (limits only drop, by λ, λ², λ³) to the
/// rotation's duration.
fn stretch_lines_for_rotations(plans: &mut [WaypointPlan], r: &[RotationPlan], first: usize) {
    for i in first..plans.len().saturating_sub(1) {
        // The rotation's duration, and any wait for a carried rotation
        // still running when the arm stops at way point 1.
        let lag = section_start(plans, r, i, first) - pass_time(plans, i);
        let need = r.get(i).map_or(0.0, |x| x.min_duration()) + lag.max(0.0);
        // Only a section that stops at both ends is its line alone; the
        // others already take at least `need` (force_stops_for_rotations).
        if !(stops_at(plans, i) && stops_at(plans, i + 1)) {
            continue;
        }
        if let Some(w) = plans.get_mut(i) {
            if let Some(line) = w.line {
                if need > line.duration() {
                    // line.duration() > 0: both ends stop, so the line is
                    // the whole polyline edge (repeated points are refused).
                    w.line = Some(line.time_scaled(need / line.duration()).unwrap_or(line));
                    w.stretched = true;
                }
            }
        }
    }
}

/// The number of way points in `points` (`dim` coordinates each), after
/// the checks every planner of way points makes: a dimension of at least 1,
/// whole points, at least two, finite coordinates with a headroom of 2 (a
/// point on a line or blend near `f64::MAX` would round to ±inf, as for
/// segments).
pub(crate) fn check_points(points: &[f64], dim: usize) -> Result<usize, Error> {
    if dim == 0 {
        return Err(Error::OutOfDomainAt {
            field: Field::Dimension,
            index: 0,
            value: 0.0,
        });
    }
    if points.len() % dim != 0 {
        return Err(Error::WrongLength {
            field: Field::Waypoint,
            expected: (points.len() / dim + 1) * dim,
            actual: points.len(),
        });
    }
    let n = points.len() / dim;
    if n < 2 {
        return Err(Error::TooFewWaypoints { count: n });
    }
    if let Some((index, &value)) = points.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(Error::NotFiniteAt {
            field: Field::Waypoint,
            index: index / dim,
            value,
        });
    }
    // Headroom of 2 on the coordinates, as for segments: a point on a line
    // or blend near f64::MAX would round to ±inf.
    if points.iter().any(|x| !(2.0 * x).is_finite()) {
        return Err(Error::OutOfRange);
    }
    Ok(n)
}

/// The way point checks of the tube and through planners (design §14,
/// §12), whose way points are `dim ≤ MAX_AXES` coordinates on the stack:
/// the dimension, [`check_points`] and [`check_spans`]; the way point count.
pub(crate) fn check_free_points(points: &[f64], dim: usize) -> Result<usize, Error> {
    if dim > crate::motion::MAX_AXES {
        return Err(Error::WrongLength {
            field: Field::Dimension,
            expected: crate::motion::MAX_AXES,
            actual: dim,
        });
    }
    let n = check_points(points, dim)?;
    check_spans(points, dim)?;
    Ok(n)
}

/// Refuses a span whose length overflows `f64` computed as the tube and
/// through planners compute it, `sqrt(Σ Δ_k²)` (design §14, §12): with
/// coordinates within `f64::MAX / 2` every difference `Δ_k` is finite, but
/// the sum of squares overflows once a span exceeds about 1.3e154, and the
/// planners' lines would be handed an infinite length. Names the span's
/// second way point (as [`Error::RepeatedWaypoint`] does) and its largest
/// coordinate difference. [`plan_path`] computes lengths scaled and plans
/// such spans, so it does not call this.
pub(crate) fn check_spans(points: &[f64], dim: usize) -> Result<(), Error> {
    let n = points.len() / dim.max(1);
    for i in 1..n {
        let (a, b) = (point(points, dim, i - 1), point(points, dim, i));
        let squared: f64 = a.iter().zip(b).map(|(x, y)| (y - x) * (y - x)).sum();
        if !squared.is_finite() {
            let value = a
                .iter()
                .zip(b)
                .map(|(x, y)| fabs(y - x))
                .fold(0.0, f64::max);
            return Err(Error::OutOfDomainAt {
                field: Field::Waypoint,
                index: i,
                value,
            });
        }
    }
    Ok(())
}

/// Checks every input of [`plan_path`] but the repeats (and the
/// orientations), as it does, with `capacity` slots; returns the number of
/// way points. For bindings that merge repeated way points: the user's
/// request, checked before the merge, gets the errors (and indices) the
/// planner would give it.
///
/// ```
/// use jerkplan::path::{validate, PathLimits, PathOptions};
/// use jerkplan::{Error, Limits};
/// let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
/// let opts = PathOptions { tightness: -1.0, ..Default::default() };
/// assert_eq!(validate(&[0.0, 0.0], 1, &lim, &Default::default(), 2), Ok(2));
/// assert!(matches!(validate(&[0.0, 1.0], 1, &lim, &opts, 2), Err(Error::NotPositive { .. })));
/// ```
pub fn validate(
    points: &[f64],
    dim: usize,
    limits: &PathLimits<'_>,
    options: &PathOptions<'_>,
    capacity: usize,
) -> Result<usize, Error> {
    let n = check_points(points, dim)?;
    if capacity < n {
        return Err(Error::WrongLength {
            field: Field::Storage,
            expected: n,
            actual: capacity,
        });
    }
    if let PathLimits::PerAxis(axes) = limits {
        if axes.len() != dim {
            return Err(Error::WrongLength {
                field: Field::Limits,
                expected: dim,
                actual: axes.len(),
            });
        }
    }
    if !options.tightness.is_finite() {
        return Err(Error::NotFinite {
            field: Field::Tightness,
            value: options.tightness,
        });
    }
    if options.tightness < 0.0 {
        return Err(Error::NotPositive {
            field: Field::Tightness,
            value: options.tightness,
        });
    }
    for (slice, field) in [
        (options.tightness_per_waypoint, Field::Tightness),
        (options.speeds, Field::Speed),
    ] {
        let Some(s) = slice else { continue };
        if s.len() != n {
            return Err(Error::WrongLength {
                field,
                expected: n,
                actual: s.len(),
            });
        }
        for (index, &value) in s.iter().enumerate() {
            // A requested speed may be +inf ("no request"); nothing else.
            if value.is_nan() || (value.is_infinite() && field == Field::Tightness) {
                return Err(Error::NotFiniteAt {
                    field,
                    index,
                    value,
                });
            }
            if value < 0.0 {
                return Err(Error::OutOfDomainAt {
                    field,
                    index,
                    value,
                });
            }
        }
    }
    Ok(n)
}

/// Coordinates of way point `i` (empty when out of range: never panics).
fn point(points: &[f64], dim: usize, i: usize) -> &[f64] {
    points.get(i * dim..(i + 1) * dim).unwrap_or(&[])
}

/// `|p_{i+1} − p_i|`, scaled so that neither overflow nor underflow loses it.
fn distance(a: &[f64], b: &[f64]) -> f64 {
    let m = a
        .iter()
        .zip(b)
        .map(|(x, y)| fabs(y - x))
        .fold(0.0, f64::max);
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * sqrt(
        a.iter()
            .zip(b)
            .map(|(x, y)| ((y - x) / m) * ((y - x) / m))
            .sum::<f64>(),
    )
}

/// Unit direction from way point `i` to `i + 1`, component `k`.
fn direction<'p>(
    points: &'p [f64],
    dim: usize,
    plans: &[WaypointPlan],
    i: usize,
) -> impl Iterator<Item = f64> + Clone + 'p {
    let len = plans.get(i).map_or(1.0, |p| p.length);
    let (a, b) = (point(points, dim, i), point(points, dim, i + 1));
    a.iter().zip(b).map(move |(x, y)| (y - x) / len)
}

/// Lengths and the limits along each straight piece.
fn geometry(
    points: &[f64],
    dim: usize,
    limits: &PathLimits<'_>,
    plans: &mut [WaypointPlan],
) -> Result<(), Error> {
    let n = plans.len();
    for i in 0..n {
        let length = if i + 1 < n {
            distance(point(points, dim, i), point(points, dim, i + 1))
        } else {
            0.0
        };
        if i + 1 < n && length == 0.0 {
            return Err(Error::RepeatedWaypoint { index: i + 1 });
        }
        if !length.is_finite() {
            return Err(Error::OutOfRange);
        }
        let slot = plans.get_mut(i).ok_or(Error::OutOfRange)?;
        *slot = WaypointPlan {
            length,
            ..WaypointPlan::default()
        };
    }
    for i in 0..n.saturating_sub(1) {
        let lim = match limits {
            PathLimits::Norm(l) => *l,
            PathLimits::PerAxis(axes) => axes.along(direction(points, dim, plans, i))?,
        };
        if let Some(slot) = plans.get_mut(i) {
            slot.limits = Some(lim);
        }
    }
    Ok(())
}

/// The blend polynomials a shape may use. `Smooth` promises jerk
/// continuity, so only `k = 5`; the others take, per corner, whichever of
/// `k = 15/2` (lower acceleration) and `k = 5` (lower jerk) allows the
/// higher speed: both meet every limit exactly, and at small tightness the
/// thesis's blend is jerk-bound (its jerk is 15·s³/(4ε²)·|Δu| at its ends).
fn blend_choices(shape: Shape) -> &'static [BlendShape] {
    match shape {
        Shape::Smooth => &[BlendShape::SMOOTH],
        Shape::Sine | Shape::ConstantJerk => &[BlendShape::THESIS, BlendShape::SMOOTH],
    }
}

/// How [`tightness_and_caps`] picks each corner's effective tightness.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum CornerMode {
    /// The thesis's rule: every corner blends at the requested tightness
    /// (clamped so that blends never overlap). Only a fallback for a
    /// continued path that neither other mode can plan (see
    /// [`plan_fastest`]).
    Requested,
    /// Per corner, a blend where, taken alone ([`corner_cost`]) at its best
    /// tightness ([`best_tightness`]), it is faster than a stop, else a
    /// stop; a blend's tightness follows its planned speed up to the
    /// requested one ([`tightness_at`]).
    Chosen,
    /// Every corner that is not collinear stops (tightness 0).
    Stop,
}

/// The smallest tightness at which one of a corner's blends allows speed
/// `v` (`need = [[A, B]; 2]` per blend of [`blend_choices`],
/// [`BlendShape::need_coefficients`]), and which blend that is (ties: the
/// first, as the caps' choice).
fn need_of(need: &[[f64; 2]; 2], v: f64) -> (f64, usize) {
    let at = |[a, b]: [f64; 2]| (a * v * v).max(b * v * sqrt(v));
    let (e0, e1) = (at(need[0]), at(need[1]));
    if e1 < e0 {
        (e1, 1)
    } else {
        (e0, 0)
    }
}

/// The tightness way point `w` blends with at speed `v`: its own for a
/// fixed blend; for a flexible one (issue 10) the smallest its speed
/// needs, [`need_of`] rounded up by [`FIT_ROUND_UP`] (so that the cap at it
/// is never an ulp below `v`), or its largest when that is shorter by less
/// than [`FIT_MIN_SHRINK`]. Never decreasing in `v`.
fn tightness_at(w: &WaypointPlan, v: f64) -> f64 {
    if !w.flexible {
        return w.eps;
    }
    let need = need_of(&w.need, v).0 * (1.0 + FIT_ROUND_UP);
    if need >= (1.0 - FIT_MIN_SHRINK) * w.eps_max {
        w.eps_max
    } else {
        need
    }
}

/// The highest speed `v ≤ cap` (from `w ≥ 0` at the line's other end)
/// whose direct ramp fits in the line, `base − tightness_at(slot, v)` long
/// (`base`: the line without this way point's blend). A fixed blend's
/// tightness does not depend on `v`: the look-ahead's usual test
/// ([`max_speed_within`]). A flexible one's shortens as `v` falls, which
/// lengthens the line: the fitting speeds still form an interval (the ramp
/// grows and the line shrinks with `v`), whose top is found by bisection
/// from the speed that fits at the current tightness (at most 64 halvings,
/// bounded work, as [`max_speed_within`]'s own).
fn flexible_speed(
    l: &Limits,
    shape: Shape,
    w: f64,
    cap: f64,
    base: f64,
    slot: &WaypointPlan,
) -> f64 {
    let fixed = max_speed_within(l, shape, w, cap, (base - slot.eps).max(0.0)).min(cap);
    if !slot.flexible || fixed >= cap {
        return fixed;
    }
    // Without the segment planner's slack (DISTANCE_RELATIVE): the line's
    // length is summed again in another order when it is planned.
    let k = ramp_kinematics(l, shape);
    let fits = |v: f64| k.distance(w, v) <= base - tightness_at(slot, v);
    let (mut lo, mut hi) = (fixed, cap);
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if fits(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// A corner's best tightness (issue 10, item 1): the tightness of the
/// fastest blend the corner can reach taken alone, between stops at the
/// way points before and after it. That is the highest speed `v ≤ cap`
/// whose blend fits, `need(v) ≤ room`, and which the two lines can reach
/// from and down to rest beside it, `dist_in(v) ≤ len_in − need(v)` and
/// `dist_out(v) ≤ len_out − need(v)` (`need`: the smallest tightness that
/// allows `v`, the inverse of eqs. 26 and 28; `dist`: the ramp distance of
/// design §3); `need` of it. Each side of those tests grows with `v`, so
/// the speeds that pass form an interval `[0, v*]`: `cap` itself when it
/// passes (one test: the lines then cruise into the blend at the lines'
/// own speed, no pulse before it), else `v*` by bisection to
/// `2^-BEST_SPEED_STEPS` of `cap`, from below. It depends on the geometry,
/// the limits and the speed request only, not on the requested tightness:
/// the corner's choice of blend or stop, costed at it ([`corner_cost`]),
/// does not change with the request. Bounded work: at most
/// [`BEST_SPEED_STEPS`] + 1 tests, each a few square roots.
fn best_tightness(
    cap: f64,
    room: f64,
    need: impl Fn(f64) -> f64,
    fits: impl Fn(f64, f64) -> bool,
) -> f64 {
    let passes = |v: f64| {
        let e = need(v);
        e <= room && fits(v, e)
    };
    if !(cap > 0.0) {
        return 0.0;
    }
    if passes(cap) {
        return need(cap);
    }
    let (mut lo, mut hi) = (0.0, cap);
    for _ in 0..BEST_SPEED_STEPS {
        let mid = 0.5 * (lo + hi);
        if passes(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    if lo > 0.0 {
        need(lo)
    } else {
        0.0
    }
}

/// Line `i`'s duration from rest to rest over its whole length (a stop at
/// both of its way points, [`monotone_duration`]), costed once per plan:
/// both corners beside it and the stop plan's costing use it.
fn rest_time(plans: &mut [WaypointPlan], i: usize, shape: Shape) -> f64 {
    let Some(w) = plans.get_mut(i) else {
        return f64::INFINITY;
    };
    if let Some(t) = w.rest {
        return t;
    }
    let t = w.limits.map_or(f64::INFINITY, |l| {
        monotone_duration(w.length, 0.0, 0.0, &l, shape)
    });
    w.rest = Some(t);
    t
}

/// Time of one corner taken alone: from rest at the way point before, through
/// a blend of tightness `eps` at speed cap `s` (or a stop when `eps = 0`),
/// to rest at the way point after (the neighbours' own choices are not
/// known yet, so each corner is costed between stops). The speed is first
/// lowered to what the two lines can reach from and to rest (design §5
/// look-ahead). Line durations only ([`monotone_duration`]): no profile is
/// built.
#[allow(clippy::too_many_arguments)]
fn corner_cost(
    shape: Shape,
    lim_in: &Limits,
    lim_out: &Limits,
    len_in: f64,
    len_out: f64,
    eps: f64,
    s: f64,
) -> f64 {
    let (l1, l2) = ((len_in - eps).max(0.0), (len_out - eps).max(0.0));
    let s = if eps > 0.0 {
        max_speed_within(lim_in, shape, 0.0, s, l1)
            .min(max_speed_within(lim_out, shape, 0.0, s, l2))
            .min(s)
    } else {
        0.0
    };
    if eps > 0.0 && !(s > 0.0) {
        return f64::INFINITY;
    }
    let blend = if eps > 0.0 { 2.0 * eps / s } else { 0.0 };
    monotone_duration(l1, 0.0, s, lim_in, shape)
        + blend
        + monotone_duration(l2, s, 0.0, lim_out, shape)
}

/// Effective tightness, blend and speed cap of every interior way point,
/// and which collinear way points are chained. Returns whether any way
/// point is collinear (passed straight, in every mode).
fn tightness_and_caps(
    points: &[f64],
    dim: usize,
    limits: &PathLimits<'_>,
    options: &PathOptions<'_>,
    continuing: bool,
    mode: CornerMode,
    plans: &mut [WaypointPlan],
) -> bool {
    let n = plans.len();
    let mut collinear = false;
    for i in 1..n.saturating_sub(1) {
        let get =
            |s: Option<&[f64]>, default: f64| s.and_then(|s| s.get(i).copied()).unwrap_or(default);
        let requested_eps = get(options.tightness_per_waypoint, options.tightness);
        let requested_speed = get(options.speeds, f64::INFINITY);
        let (prev, this) = match (plans.get(i - 1), plans.get(i)) {
            (Some(a), Some(b)) => (*a, *b),
            _ => continue,
        };
        // A previous mode's decisions are not this one's.
        if let Some(slot) = plans.get_mut(i) {
            slot.blend = None;
            slot.chained = false;
            slot.flexible = false;
        }
        let u1 = direction(points, dim, plans, i - 1);
        let u2 = direction(points, dim, plans, i);
        // |u2 − u1| = 2 sin(φ/2) straight from the difference: accurate for
        // nearly collinear corners; |u1 + u2| likewise for reversals.
        let du: f64 = sqrt(
            u1.clone()
                .zip(u2.clone())
                .map(|(a, b)| (b - a) * (b - a))
                .sum::<f64>(),
        );
        let su: f64 = sqrt(
            u1.clone()
                .zip(u2.clone())
                .map(|(a, b)| (b + a) * (b + a))
                .sum::<f64>(),
        );
        // Half of each adjacent line, so blends never overlap; a continued
        // path's first line has no blend at its start.
        let before = if continuing && i == 1 {
            prev.length
        } else {
            0.5 * prev.length
        };
        let room = before.min(0.5 * this.length);
        let mut eps = requested_eps.min(room);
        if su <= 2.0 * REVERSAL_TOLERANCE || this.force_stop {
            eps = 0.0;
        }
        let (Some(lim_in), Some(lim_out)) = (prev.limits, this.limits) else {
            continue;
        };
        let usable = options
            .shape
            .usable_max_velocity(&lim_in)
            .min(options.shape.usable_max_velocity(&lim_out));
        let mut cap = requested_speed.min(usable);
        let floor = SPEED_FLOOR_RELATIVE * options.shape.usable_max_velocity(&lim_in);
        if du <= COLLINEAR_TOLERANCE && !this.force_stop {
            // Collinear (design §5): no blend and no stop. Without a request
            // below the line's limit the way point is inside a chain that is
            // planned as one segment (issue 10, item 3); with one, the two
            // lines meet there at the requested speed and zero acceleration.
            if let Some(slot) = plans.get_mut(i) {
                slot.eps = 0.0;
                slot.blend = None;
                slot.speed = if cap > floor { cap } else { 0.0 };
                slot.chained = requested_speed >= usable;
            }
            collinear = true;
            continue;
        }
        let blend_cap = |blend: &BlendShape, eps: f64| match limits {
            PathLimits::Norm(l) => blend.speed_cap(eps, du, l.max_acceleration(), l.max_jerk()),
            PathLimits::PerAxis(axes) => u1
                .clone()
                .zip(u2.clone())
                .enumerate()
                .map(|(k, (a, b))| {
                    let am = axes.a.get(k).copied().unwrap_or(f64::INFINITY);
                    let jm = axes.j.get(k).copied().unwrap_or(f64::INFINITY);
                    blend.speed_cap(eps, fabs(b - a), am, jm)
                })
                .fold(f64::INFINITY, f64::min),
        };
        // The blend polynomial and speed at tightness `e`, if it moves at all.
        let blend_at = |e: f64| {
            let mut best: Option<(BlendShape, f64)> = None;
            for b in blend_choices(options.shape) {
                let c = blend_cap(b, e);
                if best.is_none_or(|(_, bc)| c > bc) {
                    best = Some((*b, c));
                }
            }
            // A request below the floor is a stop (a blend would take
            // 2ε/s: practically forever, and past f64 for subnormal s).
            best.map(|(b, c)| (e, b, cap.min(c)))
                .filter(|(e, _, c)| *e > 0.0 && *c > floor)
        };
        // A continued path's first corner is the one the arm is already
        // heading into (the stream re-plans from a line whose speed was
        // planned for it, and may pin its pass time to a rotation): it
        // keeps the requested blend, as the thesis plans it.
        let pinned = continuing && i == 1;
        let choice = match mode {
            _ if pinned => blend_at(eps),
            CornerMode::Requested => blend_at(eps),
            CornerMode::Stop => None,
            CornerMode::Chosen if eps > 0.0 => {
                let (l_in, l_out) = (prev.length, this.length);
                let coefficients = |b: &BlendShape| match limits {
                    PathLimits::Norm(l) => {
                        b.need_coefficients(du, l.max_acceleration(), l.max_jerk())
                    }
                    PathLimits::PerAxis(axes) => u1.clone().zip(u2.clone()).enumerate().fold(
                        [0.0, 0.0],
                        |[p, q]: [f64; 2], (k, (x, y))| {
                            let am = axes.a.get(k).copied().unwrap_or(f64::INFINITY);
                            let jm = axes.j.get(k).copied().unwrap_or(f64::INFINITY);
                            let [pk, qk] = b.need_coefficients(fabs(y - x), am, jm);
                            [p.max(pk), q.max(qk)]
                        },
                    ),
                };
                let choices = blend_choices(options.shape);
                let need = [choices.first(), choices.last()]
                    .map(|b| b.map_or([f64::INFINITY; 2], coefficients));
                let (k_in, k_out) = (
                    ramp_kinematics(&lim_in, options.shape),
                    ramp_kinematics(&lim_out, options.shape),
                );
                let fits = |v: f64, e: f64| {
                    k_in.distance(0.0, v) <= l_in - e && k_out.distance(v, 0.0) <= l_out - e
                };
                // Found once per plan: it depends on neither the request nor
                // the rotation rounds.
                let best = this
                    .best
                    .unwrap_or_else(|| best_tightness(cap, room, |v| need_of(&need, v).0, fits));
                let stop =
                    rest_time(plans, i - 1, options.shape) + rest_time(plans, i, options.shape);
                // The caps of eqs. 26 and 28 from the same coefficients: one
                // root of each kind per blend polynomial instead of one per
                // axis (`ε/A` and `ε/B` overflow only for caps above any
                // usable speed, as `BlendShape::speed_cap` guards).
                let blend_at = |e: f64| {
                    let mut top: Option<(BlendShape, f64)> = None;
                    for (b, [pa, pb]) in choices.iter().zip(need) {
                        let r = cbrt(e / pb);
                        let c = sqrt(e / pa).min(r * r);
                        if top.is_none_or(|(_, tc)| c > tc) {
                            top = Some((*b, c));
                        }
                    }
                    top.map(|(b, c)| (e, b, cap.min(c)))
                        .filter(|(e, _, c)| *e > 0.0 && *c > floor)
                };
                // Blend where, taken alone at its best tightness, the corner
                // is faster blended than stopped (ties: blend, the thesis's
                // choice): a choice that does not depend on the request.
                // Then with the requested tightness as its largest, the
                // look-ahead shortening it to what its speed needs.
                let blend = blend_at(room.min(best)).is_some_and(|(e, _, s)| {
                    corner_cost(options.shape, &lim_in, &lim_out, l_in, l_out, e, s) <= stop
                });
                if let Some(slot) = plans.get_mut(i) {
                    slot.best = Some(best);
                    slot.flexible = blend;
                    slot.eps_max = eps;
                    slot.need = need;
                }
                if blend {
                    blend_at(eps)
                } else {
                    None
                }
            }
            CornerMode::Chosen => None,
        };
        match choice {
            Some((e, b, c)) => {
                eps = e;
                cap = c;
                if let Some(slot) = plans.get_mut(i) {
                    slot.blend = Some(b);
                }
            }
            None => {
                eps = 0.0;
                cap = 0.0;
            }
        }
        if let Some(slot) = plans.get_mut(i) {
            slot.eps = eps;
            slot.speed = cap.max(0.0);
        }
    }
    collinear
}

/// Length of straight piece `i` between the blends at its two ends.
fn line_length(plans: &[WaypointPlan], i: usize) -> f64 {
    match (plans.get(i), plans.get(i + 1)) {
        (Some(a), Some(b)) => (a.length - a.eps - b.eps).max(0.0),
        _ => 0.0,
    }
}

/// The look-ahead nodes after way point `a`: the next way point that is
/// not inside a collinear chain (the last way point never is).
fn next_node(plans: &[WaypointPlan], a: usize) -> usize {
    let mut b = a + 1;
    while b + 1 < plans.len() && plans.get(b).is_some_and(|w| w.chained) {
        b += 1;
    }
    b
}

/// Length and limits of the straight motion from node `a` to node `b`: one
/// line, or a collinear chain of lines planned as one segment. The chain's
/// lines share their direction to round-off (COLLINEAR_TOLERANCE), so
/// their per-axis limits agree to round-off too; the smallest of each
/// limit is used, so that every line's own holds.
fn chain(plans: &[WaypointPlan], a: usize, b: usize) -> (f64, Option<Limits>) {
    let mut length = 0.0;
    let mut lim: Option<Limits> = None;
    for k in a..b {
        length += line_length(plans, k);
        let l = plans.get(k).and_then(|w| w.limits);
        lim = match (lim, l) {
            (Some(x), Some(y)) => Limits::new(
                x.max_velocity().min(y.max_velocity()),
                x.max_acceleration().min(y.max_acceleration()),
                x.max_jerk().min(y.max_jerk()),
            )
            .ok(),
            (None, y) => y,
            (x, None) => x,
        };
    }
    (length, lim)
}

/// Backward then forward pass (design §5): lower way-point speeds until every
/// straight piece can change speed within its length. A collinear chain is
/// one straight piece from its first way point to its last (issue 10,
/// item 3): the way points inside it are not nodes of the passes.
fn look_ahead(shape: Shape, fixed_start: bool, plans: &mut [WaypointPlan]) {
    let n = plans.len();
    // A continued path's start speed is the arm's: never lowered (the first
    // line's plan reports it if the rest cannot be reached from it).
    let first = usize::from(fixed_start);
    let mut b = n.saturating_sub(1);
    for a in (first..n.saturating_sub(1)).rev() {
        if a > 0 && plans.get(a).is_some_and(|w| w.chained) {
            continue;
        }
        let (len, l) = chain(plans, a, b);
        let (Some(l), Some(next)) = (l, plans.get(b).map(|p| p.speed)) else {
            b = a;
            continue;
        };
        if let Some(slot) = plans.get_mut(a) {
            // A flexible blend's tightness follows the speed (issue 10):
            // the line without it is `len + ε`.
            slot.speed = flexible_speed(&l, shape, next, slot.speed, len + slot.eps, slot);
            slot.eps = tightness_at(slot, slot.speed);
        }
        b = a;
    }
    let mut a = 0;
    while a + 1 < n {
        let b = next_node(plans, a);
        let (len, l) = chain(plans, a, b);
        if let (Some(l), Some(here)) = (l, plans.get(a).map(|p| p.speed)) {
            if let Some(slot) = plans.get_mut(b) {
                slot.speed = if fixed_start && a == 0 {
                    // The backward pass could not lower the fixed start, so
                    // the first line may have to slow down more than it can:
                    // then blend at the highest lower speed it can reach.
                    reachable_speed_towards(&l, shape, here, slot.speed, len).min(slot.speed)
                } else {
                    flexible_speed(&l, shape, here, slot.speed, len + slot.eps, slot)
                };
                slot.eps = tightness_at(slot, slot.speed);
            }
        }
        a = b;
    }
    // A blend at zero speed would take forever: stop at the corner instead
    // (a larger straight piece only makes the speeds more feasible). A
    // flexible blend takes the polynomial that needs the least tightness
    // at its speed.
    for slot in plans.iter_mut() {
        if slot.speed <= 0.0 && !slot.chained {
            slot.speed = 0.0;
            slot.eps = 0.0;
            slot.blend = None;
            slot.flexible = false;
        } else if slot.flexible && slot.eps < slot.eps_max {
            let k = need_of(&slot.need, slot.speed).1;
            slot.blend = blend_choices(shape).get(k).or(slot.blend.as_ref()).copied();
        }
    }
}

/// Plans every straight piece's 1-D profile; the first starts at
/// acceleration `a1` (zero but for a stream's stop from the next tick). A
/// collinear chain from node `a` to node `b` is one segment over its total
/// length (issue 10, item 3: it runs at the speed the geometry allows, not
/// from zero acceleration at every way point); each line of the chain gets
/// the window of that segment between the instants it passes its two way
/// points (the 1-D position inverted, [`Segment::time_at_position`]:
/// bounded work per way point), and each way point inside the chain the
/// segment's speed there.
fn plan_lines(
    shape: Shape,
    a1: f64,
    first: &FirstLines,
    plans: &mut [WaypointPlan],
) -> Result<(), Error> {
    let n = plans.len();
    let mut a = 0;
    while a + 1 < n {
        let b = next_node(plans, a);
        let next_speed = plans.get(b).map_or(0.0, |p| p.speed);
        let (len, l) = chain(plans, a, b);
        let here = plans.get(a).map_or(0.0, |p| p.speed);
        let Some(l) = l else { break };
        // The monotone segment (design §4), not the any-state one: a line
        // that cannot make its speed change must be reported
        // (`Error::Infeasible`, the stream's re-plan relies on it), never
        // planned as an overshoot past its way point and back.
        // A start above the monotone segment's usable speed (inside vmax):
        // a re-plan from an arm that a `Sine` any-state line let cruise at
        // its own speed there (design §8) is any-state too.
        let above_usable = fabs(here) > shape.usable_max_velocity(&l);
        let seg = if a == 0 && (a1 != 0.0 || above_usable) {
            // From a moving start (the stream's stop, issue 8): the
            // any-state segment, which must not reverse either (the arm
            // would leave the line backwards or overshoot its end).
            let seg = first.plan(len, here, next_speed, a1, &l, shape)?;
            if seg.case() == Case::Reverses {
                // The distance the reversing plan's excursion covers.
                let reach = seg
                    .control_points()
                    .iter()
                    .fold(0.0f64, |m, c| m.max(fabs(c.p)));
                return Err(Error::Infeasible {
                    needed_distance: reach,
                    distance: len,
                    reachable_end_speed: next_speed,
                });
            }
            seg
        } else {
            plan_monotone(0.0, len, here, next_speed, &l, shape)?
        };
        write_chain(plans, a, b, &seg);
        a = b;
    }
    if let Some(last) = plans.last_mut() {
        last.line = None;
        last.stretched = false;
    }
    Ok(())
}

/// The lines of the collinear chain from node `a` to node `b` as windows
/// of its one segment `seg`, between the instants it passes their way
/// points ([`Segment::time_at_position`]); each way point inside the chain
/// gets the segment's speed there. A single line (`b == a + 1`) is `seg`.
pub(crate) fn write_chain(plans: &mut [WaypointPlan], a: usize, b: usize, seg: &Segment) {
    if b == a + 1 {
        if let Some(slot) = plans.get_mut(a) {
            slot.line = Some(*seg);
            slot.stretched = false;
        }
        return;
    }
    let (mut offset, mut t_from) = (0.0, 0.0);
    for k in a..b {
        let to = offset + line_length(plans, k);
        let t_to = if k + 1 == b {
            seg.duration()
        } else {
            seg.time_at_position(to).max(t_from)
        };
        let window = seg.window(t_from, t_to, offset);
        if let Some(slot) = plans.get_mut(k) {
            slot.line = Some(window);
            slot.stretched = false;
            if k > a {
                slot.speed = window.control_points().first().map_or(0.0, |c| c.v);
            }
        }
        (offset, t_from) = (to, t_to);
    }
}

/// The time-resolution rule (design §1, §5): a blend or line that f64
/// cannot tell from its start time (a line of 3.6 s after one of 1.8e25
/// s, whose ulp is 4e9 s; a last blend of 1e-45 s after 1.2 s) is never
/// evaluated, so its way points share one instant. Allowed while the
/// positions lost there are within the resolution of the path's
/// coordinates on every axis ([`crate::resolution`]), else `OutOfRange`.
/// Cheap when no piece collapses (one comparison per piece); a path of more than
/// `MAX_AXES` axes is checked a block of axes at a time.
fn times_resolved(points: &[f64], dim: usize, plans: &[WaypointPlan]) -> Result<(), Error> {
    use crate::resolution::{collapses, TimeResolution};
    let line = |w: &WaypointPlan| w.line.map_or(0.0, |l| l.duration());
    let blend = |i: usize, w: &WaypointPlan| i > 0 && w.blend.is_some();
    let lost = plans.iter().enumerate().any(|(i, w)| {
        (blend(i, w) && collapses(w.t0, w.blend_duration))
            || (w.line.is_some() && collapses(w.line_t0, line(w)))
    });
    if !lost {
        return Ok(());
    }
    let m = crate::motion::MAX_AXES;
    for first in (0..dim).step_by(m) {
        let mut r = TimeResolution::of_points(points, dim, first, m);
        for (i, w) in plans.iter().enumerate() {
            if let (true, Some(b)) = (blend(i, w), w.blend) {
                // x(1) − x(0) of the blend of `Path::at` (eqs. 20–23).
                let df = b.eval(1.0)[0] - b.eval(0.0)[0];
                let u1 = direction(points, dim, plans, i - 1);
                let u2 = direction(points, dim, plans, i);
                let (a1, b1) = (u1.skip(first), u2.skip(first));
                let mut d = [0.0; crate::motion::MAX_AXES];
                for ((x, a1), b1) in d.iter_mut().zip(a1).zip(b1) {
                    *x = 2.0 * w.eps * a1 + 2.0 * w.eps * (b1 - a1) * df;
                }
                r.piece(w.t0, w.blend_duration, |k| {
                    d.get(k.wrapping_sub(first)).copied().unwrap_or(0.0)
                })?;
            }
            if let Some(seg) = w.line {
                let dp = seg.at(seg.duration()).p - seg.at(0.0).p;
                let u = direction(points, dim, plans, i).skip(first);
                let mut d = [0.0; crate::motion::MAX_AXES];
                for (x, uk) in d.iter_mut().zip(u) {
                    *x = uk * dp;
                }
                r.piece(w.line_t0, seg.duration(), |k| {
                    d.get(k.wrapping_sub(first)).copied().unwrap_or(0.0)
                })?;
            }
        }
    }
    Ok(())
}

/// The time-resolution rule (design §1, §5) on the rotations: section
/// `i` plays from the instant the translation passes way point `i` until
/// it passes `i + 1`, so where f64 cannot tell those instants apart its
/// rotation is never evaluated. Allowed while the angles lost at one
/// instant sum to at most `TIME_RESOLUTION_ULPS` (of the unit quaternions'
/// magnitude 1), else `OutOfRange`.
fn rotations_resolved(r: &[RotationPlan]) -> Result<(), Error> {
    let (mut instant, mut lost) = (f64::NAN, 0.0);
    for w in r.windows(2) {
        let [a, b] = w else { continue };
        if b.t0 > a.t0 {
            instant = f64::NAN;
            continue;
        }
        if a.t0 != instant {
            (instant, lost) = (a.t0, 0.0);
        }
        lost += fabs(a.angle());
        if !(lost <= crate::tolerance::TIME_RESOLUTION_ULPS) {
            return Err(Error::OutOfRange);
        }
    }
    Ok(())
}

/// Lays the blends and lines out in time; returns the total duration.
fn layout(plans: &mut [WaypointPlan]) -> f64 {
    let mut t = 0.0;
    for slot in plans.iter_mut() {
        slot.t0 = t;
        slot.blend_duration = if slot.eps > 0.0 && slot.speed > 0.0 {
            2.0 * slot.eps / slot.speed
        } else {
            0.0
        };
        t += slot.blend_duration;
        slot.line_t0 = t;
        t += slot.line.map_or(0.0, |l| l.duration());
        slot.corner = if slot.blend_duration > 0.0 {
            CornerChoice::Blend
        } else if slot.speed > 0.0 {
            CornerChoice::Pass
        } else {
            CornerChoice::Stop
        };
    }
    // The ends: a path starts (a continued one: moving on) and ends at rest.
    if let Some(last) = plans.last_mut() {
        last.corner = CornerChoice::Stop;
    }
    t
}

impl<'a> Path<'a> {
    /// Rebuilds the view of a path planned earlier into `plans` (and
    /// `rotations`) from the same `points`: for owners of the storage, such
    /// as bindings, that keep the slots and need the path again without
    /// re-planning. Only the lengths are checked; slots that did not come
    /// from [`plan_path`] with these points give a meaningless (but finite
    /// and panic-free) path.
    pub fn from_parts(
        points: &'a [f64],
        dim: usize,
        plans: &'a [WaypointPlan],
        rotations: Option<&'a [RotationPlan]>,
    ) -> Result<Path<'a>, Error> {
        let n = plans.len();
        if n < 2 {
            return Err(Error::TooFewWaypoints { count: n });
        }
        if dim == 0 || points.len() != n * dim {
            return Err(Error::WrongLength {
                field: Field::Waypoint,
                expected: n * dim,
                actual: points.len(),
            });
        }
        if let Some(r) = rotations {
            if r.len() != n {
                return Err(Error::WrongLength {
                    field: Field::Orientation,
                    expected: n,
                    actual: r.len(),
                });
            }
        }
        Ok(Self::from_planned(points, dim, plans, rotations))
    }

    /// The view of storage a planner filled (its lengths are right by
    /// construction: [`crate::storage::PlannedPath`]).
    pub(crate) fn from_planned(
        points: &'a [f64],
        dim: usize,
        plans: &'a [WaypointPlan],
        rotations: Option<&'a [RotationPlan]>,
    ) -> Path<'a> {
        // The layout leaves the total duration as the last slot's start.
        let duration = plans.last().map_or(0.0, |w| w.t0);
        Path {
            points,
            dim,
            plans,
            rotations,
            duration,
        }
    }

    /// A path at rest at one point (`dim` coordinates) at every time, of
    /// duration 0 and no piece, with the orientation of `rotation` (from
    /// [`RotationPlan::at_rest`]) if given: what a binding that merges
    /// repeated way points plans for a request whose way points are all
    /// equal (the path counterpart of a segment from `p` to `p`;
    /// [`plan_path`] itself refuses repeats). `slot` is the one way point's
    /// plan, which this view borrows.
    ///
    /// ```
    /// use jerkplan::path::{Path, WaypointPlan};
    /// let slot = [WaypointPlan::default()];
    /// let path = Path::at_rest(&[1.0, 2.0], &slot, None).unwrap();
    /// let (mut p, mut v) = ([0.0; 2], [9.0; 2]);
    /// path.at(0.0, &mut p, &mut v, &mut [0.0; 2], &mut [0.0; 2]);
    /// assert_eq!((path.duration(), p, v), (0.0, [1.0, 2.0], [0.0, 0.0]));
    /// ```
    pub fn at_rest(
        point: &'a [f64],
        slot: &'a [WaypointPlan; 1],
        rotation: Option<&'a [RotationPlan; 1]>,
    ) -> Result<Path<'a>, Error> {
        if point.is_empty() {
            return Err(Error::OutOfDomainAt {
                field: Field::Dimension,
                index: 0,
                value: 0.0,
            });
        }
        Ok(Path {
            points: point,
            dim: point.len(),
            plans: slot,
            rotations: rotation.map(|r| r.as_slice()),
            duration: 0.0,
        })
    }

    /// Total duration.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Dimension of the way points.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Number of way points.
    pub fn len(&self) -> usize {
        self.plans.len()
    }

    /// Never true: a path has at least one way point (two unless made by
    /// [`Path::at_rest`]).
    pub fn is_empty(&self) -> bool {
        self.plans.is_empty()
    }

    /// What the planner decided for way point `i`.
    pub fn waypoint(&self, i: usize) -> Option<&WaypointPlan> {
        self.plans.get(i)
    }

    /// The pieces in time order.
    pub fn pieces(&self) -> impl Iterator<Item = PathPiece> + '_ {
        self.plans.iter().enumerate().flat_map(|(i, w)| {
            let blend = (w.blend_duration > 0.0).then_some(PathPiece {
                kind: PieceKind::Blend,
                waypoint: i,
                start: w.t0,
                end: w.line_t0,
            });
            let line = w.line.map(|s| PathPiece {
                kind: PieceKind::Line,
                waypoint: i,
                start: w.line_t0,
                end: w.line_t0 + s.duration(),
            });
            blend.into_iter().chain(line)
        })
    }

    /// Orientation, angular velocity, acceleration and jerk (world frame)
    /// at time `t`; `None` without orientations. At rest outside `[0, T]`.
    pub fn orientation_at(&self, t: f64) -> Option<AngularState> {
        let r = self.rotations?;
        let n = r.len();
        let t = if t.is_nan() { 0.0 } else { t };
        if t < 0.0 {
            return r.first().map(RotationPlan::rest);
        }
        if t >= self.motion_end() {
            return r.last().map(RotationPlan::rest);
        }
        // Last section that starts at or before t (binary search).
        let (mut lo, mut hi) = (0usize, n.saturating_sub(2));
        while lo < hi {
            let mid = (lo + hi).div_ceil(2);
            if r.get(mid).is_some_and(|x| x.t0 <= t) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        let rot = r.get(lo)?;
        let tau = t - rot.t0;
        if tau >= rot.stretch * rot.min_duration() {
            return r.get(lo + 1).map(RotationPlan::rest);
        }
        Some(rot.at(tau))
    }

    /// When translation and rotation are both over: the duration, or later
    /// when the last section's rotation outlasts it (a stream's stop lets a
    /// rotation in progress finish with the arm at rest).
    pub fn motion_end(&self) -> f64 {
        let rotation_end = self
            .rotations
            .and_then(|r| r.get(r.len().saturating_sub(2)))
            .map_or(self.duration, |x| x.t0 + x.stretch * x.min_duration());
        // A last section stretched to the translation's end matches it only
        // to round-off: that is the same instant, and the end is at rest.
        if rotation_end <= self.duration * (1.0 + ROTATION_END_RELATIVE) {
            self.duration
        } else {
            rotation_end
        }
    }

    /// The rotation plan of section `i` (way point `i` to `i + 1`).
    pub fn rotation(&self, i: usize) -> Option<&RotationPlan> {
        self.rotations.and_then(|r| r.get(i))
    }

    /// Index of the way point whose blend or outgoing line holds `t`.
    pub(crate) fn locate(&self, t: f64) -> usize {
        // Binary search over start times: O(log n), no allocation.
        let last = self.plans.len().saturating_sub(2);
        let (mut lo, mut hi) = (0usize, last);
        while lo < hi {
            let mid = (lo + hi).div_ceil(2);
            if self.plans.get(mid).is_some_and(|w| w.t0 <= t) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        lo
    }

    /// Position, velocity, acceleration and jerk at time `t`, written into
    /// the first `dim` elements of each slice (shorter slices get what
    /// fits). After `T` the path is at rest at its end; before 0 it holds
    /// its start state (position and velocity, zero acceleration and
    /// jerk); a NaN time is taken as 0. Returns the piece that holds `t`
    /// (`None` outside `[0, T)`).
    pub fn at(
        &self,
        t: f64,
        p: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        j: &mut [f64],
    ) -> Option<PathPiece> {
        let n = self.plans.len();
        let t = if t.is_nan() { 0.0 } else { t };
        // A one-way-point path (`Path::at_rest`) has no piece: at rest at
        // its point at every time, 0 included.
        if t >= self.duration && (t > 0.0 || n < 2) {
            let q = point(self.points, self.dim, n.saturating_sub(1));
            for (k, out) in p.iter_mut().take(self.dim).enumerate() {
                *out = q.get(k).copied().unwrap_or(0.0);
            }
            for s in [v, a, j] {
                s.iter_mut().take(self.dim).for_each(|x| *x = 0.0);
            }
            return None;
        }
        if t < 0.0 {
            // Before the start: the start state, held (a continued path
            // starts moving, so this is not "at rest" in general).
            let piece = self.at(0.0, p, v, a, j);
            for s in [a, j] {
                s.iter_mut().take(self.dim).for_each(|x| *x = 0.0);
            }
            return piece
                .map(|_| PathPiece {
                    kind: PieceKind::Line,
                    waypoint: 0,
                    start: 0.0,
                    end: 0.0,
                })
                .and(None);
        }
        let i = self.locate(t);
        let w = self.plans.get(i)?;
        let corner = point(self.points, self.dim, i);
        if let (true, Some(blend)) = (t < w.line_t0 && i > 0, w.blend) {
            // Blend around way point i (design §5, eqs. 20–23).
            let (eps, s) = (w.eps, w.speed);
            let sigma = ((t - w.t0) / w.blend_duration).clamp(0.0, 1.0);
            let [f0, f1, f2, f3] = blend.eval(sigma);
            let u1 = direction(self.points, self.dim, self.plans, i - 1);
            let u2 = direction(self.points, self.dim, self.plans, i);
            // s²/(2ε) and s³/(4ε²) (eqs. 24, 27) through the rate r = s/ε:
            // s² itself overflows for s above 1e154, although the
            // acceleration is within its limit (found by `fuzz/`: a stream
            // at 3e299 per second through a 4e299 blend gave a = −inf).
            let r = s / eps;
            let (ca, cj) = (0.5 * s * r, 0.25 * s * r * r);
            let outs = p
                .iter_mut()
                .zip(v.iter_mut())
                .zip(a.iter_mut())
                .zip(j.iter_mut());
            for ((((op, ov), oa), oj), ((c, a1), b1)) in outs.zip(corner.iter().zip(u1).zip(u2)) {
                let du = b1 - a1;
                // x1(σ) = p1a + 2ε·u1·σ with p1a = p1 − ε·u1.
                *op = c + eps * a1 * (2.0 * sigma - 1.0) + 2.0 * eps * du * f0;
                *ov = s * (a1 + du * f1);
                *oa = ca * du * f2;
                *oj = cj * du * f3;
            }
            return Some(PathPiece {
                kind: PieceKind::Blend,
                waypoint: i,
                start: w.t0,
                end: w.line_t0,
            });
        }
        let seg = w.line?;
        let q = seg.at(t - w.line_t0);
        let u = direction(self.points, self.dim, self.plans, i);
        let outs = p
            .iter_mut()
            .zip(v.iter_mut())
            .zip(a.iter_mut())
            .zip(j.iter_mut());
        for ((((op, ov), oa), oj), (c, uk)) in outs.zip(corner.iter().zip(u)) {
            *op = c + uk * (w.eps + q.p);
            *ov = uk * q.v;
            *oa = uk * q.a;
            *oj = uk * q.j;
        }
        Some(PathPiece {
            kind: PieceKind::Line,
            waypoint: i,
            start: w.line_t0,
            end: w.line_t0 + seg.duration(),
        })
    }
}
