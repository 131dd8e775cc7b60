//! Online planning (thesis ch. 2, Fig. 1; design §1): way points arrive while
//! the arm moves, set-points leave at a fixed period, and the planned motion
//! always ends at rest at the last way point received.
//!
//! The stream keeps the *active* path (being executed) and at most one
//! *pending* path that takes over at a re-plan instant. A push re-plans the
//! part not yet executed from the arm's state at the next tick when the arm
//! is then on a straight piece (issue 8): its speed and acceleration along
//! the line start the new path (the first line is planned from any state,
//! design §4), and that plan is kept if it blends the previous last way
//! point. Otherwise — the next tick is in a blend (whose curve is never
//! changed once the arm is on it), on a line stretched for a rotation, or
//! the blend cannot be reached from the tick's state — it re-plans from
//! the next instant where the acceleration is zero: a control point of a
//! straight piece's profile (the start of a ramp, of a cruise, of a
//! deceleration) or the end of a blend. Either way p, v, a stay continuous
//! and the limits hold across re-plans. If the previous last way point can
//! no longer be blended, the new path stops there and goes on (the
//! thesis's "too late": see [`PushOutcome::StopsAtPrevious`]); that is
//! always feasible, because it is the motion already planned.
//!
//! Time is a tick count times the period (`t = k·dt`, `k: u64`): nothing
//! drifts however long it runs. Storage is the caller's (a
//! [`StreamBuffers`], in practice a [`crate::storage::StreamStorage`]:
//! [`ArrayBuffers`] is a fixed capacity chosen at compile time), so the
//! stream allocates nothing; every call does bounded work (a re-plan is one
//! path plan over at most the window's capacity).
//!
//! The files are the steps of a re-plan: `config` (limits, buffers, the
//! stream's construction), `restart` (where a re-plan starts, on the path
//! being executed), `window` (the re-planned window of way points, for a
//! push), `stop` (the stop along the path) and `takeover` (a take-over's
//! stop first, design §11). `through` is a sibling stream, exactly through
//! every way point (design §13); `tube` another, inside a tolerance tube
//! around the way points (design §15).

mod brake;
#[cfg(test)]
mod clock_tests;
mod config;
mod restart;
mod ring;
mod stop;
mod takeover;
pub mod through;
pub mod tube;
mod window;

use crate::limits::Limits;
use crate::orientation::{AngularState, RotationPlan};
use crate::path::{Path, PathPiece};
use crate::sampling::is_end;
use crate::shape::Shape;
pub use crate::storage::{ArrayBuffers, OrientedArrayBuffers};
use config::{normalised, quaternion_at};
pub use config::{OrientationWindow, StreamBuffers, StreamLimits, Window, MAX_STREAM_AXES};
use restart::Plan;
pub use takeover::TakeOverProof;

/// What a push did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PushOutcome {
    /// The previous last way point is now blended (or passed) on the way to
    /// the new one.
    Blended,
    /// The arm was at rest: a new motion starts from where it is.
    FromRest,
    /// Too late to blend: the arm stops at the previous last way point,
    /// then goes on to the new one.
    StopsAtPrevious(LateReason),
    /// Not late, but the arm stops at the previous last way point all the
    /// same, as the path is planned: the corner is a reversal (design §5:
    /// no blend), its tightness or requested speed is 0, or a rotation
    /// needs the translation to stop there (design §5 synchronisation).
    Stops,
}

/// Why a way point came too late to be blended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LateReason {
    /// The arm is already in its last deceleration into the previous way
    /// point: no zero-acceleration instant is left to re-plan from.
    Decelerating,
    /// From the arm's speed at the re-plan instant, the blend the new way
    /// point asks for cannot be reached within the remaining distance.
    CannotReachBlend,
}

impl LateReason {
    /// The stable name: `decelerating`, `cannot-reach-blend`.
    pub const fn name(self) -> &'static str {
        match self {
            LateReason::Decelerating => "decelerating",
            LateReason::CannotReachBlend => "cannot-reach-blend",
        }
    }
}

impl PushOutcome {
    /// Every outcome, in the order of their C numbers.
    pub const ALL: [PushOutcome; 5] = [
        PushOutcome::Blended,
        PushOutcome::FromRest,
        PushOutcome::StopsAtPrevious(LateReason::Decelerating),
        PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend),
        PushOutcome::Stops,
    ];

    /// The stable name every binding uses: `blended`, `from-rest`,
    /// `stops-at-previous-decelerating`,
    /// `stops-at-previous-cannot-reach-blend` (`stops-at-previous-` and the
    /// [`LateReason::name`]), `stops-at-previous` ([`PushOutcome::Stops`]).
    ///
    /// ```
    /// use jerkplan::stream::{LateReason, PushOutcome};
    /// let late = PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend);
    /// assert_eq!(late.name(), "stops-at-previous-cannot-reach-blend");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            PushOutcome::Blended => "blended",
            PushOutcome::FromRest => "from-rest",
            PushOutcome::StopsAtPrevious(LateReason::Decelerating) => {
                "stops-at-previous-decelerating"
            }
            PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend) => {
                "stops-at-previous-cannot-reach-blend"
            }
            PushOutcome::Stops => "stops-at-previous",
        }
    }
}

/// What the stream is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// At rest at the last way point; nothing left to do.
    Done,
    /// Following the path.
    Moving,
    /// Following a [`Stream::stop`] to rest.
    Stopping,
}

impl Status {
    /// Every status, in the order of their C numbers.
    pub const ALL: [Status; 3] = [Status::Done, Status::Moving, Status::Stopping];

    /// The stable name every binding uses: `done`, `moving`, `stopping`.
    ///
    /// ```
    /// use jerkplan::stream::Status;
    /// assert_eq!(Status::Stopping.name(), "stopping");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            Status::Done => "done",
            Status::Moving => "moving",
            Status::Stopping => "stopping",
        }
    }
}

/// What [`Stream::next`] returns besides the state it writes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetPoint {
    /// Time of this set-point, `k·period`.
    pub t: f64,
    /// The stream's status at `t`.
    pub status: Status,
    /// The piece of the active path that holds `t` (`None` at rest, and
    /// while a take-over's stop first or a stop inside a blend runs).
    pub piece: Option<PathPiece>,
}

/// A streaming planner over caller-provided storage.
///
/// ```
/// use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
/// use jerkplan::{Limits, Shape};
/// let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
/// let mut s = Stream::new(ArrayBuffers::<2, 8>::new(), lim, 0.001, Shape::Sine, 0.05, &[0.0, 0.0]).unwrap();
/// s.push(&[1.0, 0.0], None, None).unwrap();
/// s.push(&[1.0, 1.0], None, None).unwrap();
/// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
/// while s.next(&mut p, &mut v, &mut a, &mut j).status != Status::Done {}
/// assert_eq!(p, [1.0, 1.0]);
/// ```
// Clone (with clonable buffers): a copy resumes exactly where the original
// is, giving bit-identical set-points (the Python binding's `copy.copy`).
#[derive(Clone, Debug)]
pub struct Stream<B: StreamBuffers> {
    buf: B,
    limits: StreamLimits,
    /// Angular limits: the stream carries orientations.
    angular: Option<Limits>,
    shape: Shape,
    tightness: f64,
    period: f64,
    tick: u64,
    active: Plan,
    pending: Option<Plan>,
    stopping: bool,
    piece: Option<PathPiece>,
    orientation: Option<AngularState>,
    /// A take-over's stop first (design §11), played from tick 0 until its
    /// end, where the active path (at rest) starts.
    lead: Option<takeover::Lead>,
    /// A rotating arm's brake (design §11), played with the stop first.
    spin: Option<takeover::Spin>,
    /// A stop inside a blend (design §5, "Stopping inside a blend"), played
    /// from its start tick until its end, where the active path (at rest
    /// at its end) takes over.
    brake: Option<Braking>,
}

/// A [`brake::Brake`] and the tick it starts at; with orientations, the
/// rotation in progress there, finished to `q_end` (design §5, "Stopping
/// with orientations"; its `t0` from the brake's start).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Braking {
    k0: u64,
    brake: brake::Brake,
    rotation: Option<RotationPlan>,
    q_end: [f64; 4],
}

impl Braking {
    /// From the brake's start until both the translation and the
    /// rotation are at rest.
    fn duration(&self) -> f64 {
        let turn = self
            .rotation
            .map_or(0.0, |r| r.t0 + r.stretch * r.min_duration());
        self.brake.duration().max(turn)
    }

    /// The orientation `t` after the brake's start: the rotation finishing,
    /// then at rest in `q_end`.
    fn orientation(&self, t: f64) -> AngularState {
        match self.rotation {
            Some(r) if t - r.t0 < r.stretch * r.min_duration() => r.at(t - r.t0),
            _ => AngularState {
                q: self.q_end,
                ..AngularState::default()
            },
        }
    }
}

impl<B: StreamBuffers> Stream<B> {
    /// Time of the next set-point, `k·period`.
    pub fn time(&self) -> f64 {
        self.tick as f64 * self.period
    }

    /// The sampling period.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Dimension of the way points.
    pub fn dim(&self) -> usize {
        self.buf.dim()
    }

    /// Way points per window (the re-plan start point included).
    pub fn capacity(&self) -> usize {
        self.buf.capacity()
    }

    /// The path that will be executed last (pending, else active).
    fn last_plan(&self) -> Plan {
        self.pending.unwrap_or(self.active)
    }

    /// Time left until the end of the known motion (0 at rest).
    pub fn time_to_end(&self) -> f64 {
        if let Some(b) = self.braking(self.tick) {
            return (b.duration() - (self.tick - b.k0) as f64 * self.period).max(0.0);
        }
        let p = self.last_plan();
        if p.over(self.tick, self.period) {
            return 0.0;
        }
        (p.duration - p.local(self.tick, self.period)).max(0.0)
    }

    /// Way points of the known motion not yet passed (a blended way point
    /// counts as passed at the middle of its blend).
    pub fn queued(&self) -> usize {
        let p = self.last_plan();
        let tau = p.local(self.tick, self.period);
        let [w0, w1] = self.buf.plans();
        let plans = if p.window == 0 { w0 } else { w1 };
        plans
            .get(1..p.n)
            .unwrap_or(&[])
            .iter()
            .filter(|x| x.t0 + 0.5 * x.blend_duration > tau)
            .count()
    }

    /// What the stream is doing at [`Stream::time`].
    pub fn status(&self) -> Status {
        self.status_at(self.tick)
    }

    /// The piece the last set-point came from (`None` at rest, during a
    /// take-over's stop first, which is not a piece of the path: design
    /// §11, and during a stop inside a blend, which re-times it: design §5).
    pub fn current_piece(&self) -> Option<PathPiece> {
        self.piece
    }

    /// Orientation, angular velocity, acceleration and jerk of the last
    /// set-point (`None` for a stream without orientations).
    pub fn orientation(&self) -> Option<AngularState> {
        self.orientation
    }

    /// The set-point for the next tick, written into the first `dim`
    /// elements of each slice; returns its time, status and piece. With
    /// orientations, [`Stream::orientation`] then holds its orientation.
    pub fn next(&mut self, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) -> SetPoint {
        let t = self.time();
        let k = self.tick;
        self.tick = self.tick.saturating_add(1);
        if let Some(pend) = self.pending {
            if pend.local(k, self.period) >= 0.0 {
                self.active = pend;
                self.pending = None;
            }
        }
        let dim = self.buf.dim();
        if self.in_lead(k) {
            // The take-over's stop (design §11): not a piece of the path.
            match &self.lead {
                Some(m) => m.at(t, dim, p, v, a, j),
                None => {
                    // Only the rotation brakes: the arm stays where it is.
                    let [w0, _] = self.buf.windows();
                    for (o, x) in p.iter_mut().zip(w0.points.iter()).take(dim) {
                        *o = *x;
                    }
                    for s in [v, a, j] {
                        s.iter_mut().take(dim).for_each(|x| *x = 0.0);
                    }
                }
            }
            if let Some(s) = &self.spin {
                self.orientation = Some(s.at(t));
            }
            self.piece = None;
            return SetPoint {
                t,
                status: self.status_at(k),
                piece: None,
            };
        }
        if let Some(b) = self.braking(k) {
            // A stop inside a blend: on the blend's curve (or the line
            // after it), not a piece of the path being executed.
            let tb = (k - b.k0) as f64 * self.period;
            b.brake.at(tb, p, v, a, j);
            if self.angular.is_some() {
                self.orientation = Some(b.orientation(tb));
            }
            self.piece = None;
            return SetPoint {
                t,
                status: Status::Stopping,
                piece: None,
            };
        }
        let active = self.active;
        let ([w0, w1], o) = self.buf.windows_oriented();
        let w = if active.window == 0 { w0 } else { w1 };
        let ow = o.map(|[o0, o1]| if active.window == 0 { o0 } else { o1 });
        let tau = active.local(k, self.period);
        let pts = w.points.get(..active.n * dim).unwrap_or(&[]);
        let plans = w.plans.get(..active.n).unwrap_or(&[]);
        let rots = match (&ow, self.angular) {
            (Some(o), Some(_)) => o.rotations.get(..active.n),
            _ => None,
        };
        self.piece = None;
        match Path::from_parts(pts, dim, plans, rots) {
            Ok(path) => {
                if !is_end(tau, path.duration(), self.period) {
                    self.piece = path.at(tau, p, v, a, j);
                } else {
                    path.at(path.duration(), p, v, a, j);
                }
                if rots.is_some() {
                    self.orientation = path.orientation_at(tau);
                }
            }
            Err(_) => {
                // One way point: at rest there, in its orientation.
                for (o, x) in p.iter_mut().zip(pts) {
                    *o = *x;
                }
                for s in [v, a, j] {
                    s.iter_mut().take(dim).for_each(|x| *x = 0.0);
                }
                if let (Some(o), Some(_)) = (&ow, self.angular) {
                    self.orientation = Some(AngularState {
                        q: normalised(&quaternion_at(o.quaternions, 0)),
                        ..AngularState::default()
                    });
                }
            }
        }
        if self.stopping && self.pending.is_none() && is_end(tau, active.duration, self.period) {
            self.stopping = false;
        }
        SetPoint {
            t,
            status: self.status_at(k),
            piece: self.piece,
        }
    }

    /// The stop inside a blend in progress at tick `k`, if any.
    fn braking(&self, k: u64) -> Option<Braking> {
        self.brake.filter(|b| {
            k >= b.k0 && !is_end((k - b.k0) as f64 * self.period, b.duration(), self.period)
        })
    }

    fn status_at(&self, k: u64) -> Status {
        if self.braking(k).is_some() {
            Status::Stopping
        } else if self.last_plan().over(k, self.period) {
            Status::Done
        } else if self.stopping {
            Status::Stopping
        } else {
            Status::Moving
        }
    }
}
