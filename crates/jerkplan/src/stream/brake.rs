//! A stop that starts inside a blend (issue 8; design §5, "Stopping inside
//! a blend"): the blend's curve is kept and only the timing along it
//! changes. The blend's parameter runs as `σ(t) = σ0 + q(t)/(2ε)`, with
//! `q` a 1-D stop of the stream's shape from the blend's speed `s` to rest
//! (`w = q̇` from `s` down to 0), under reduced limits `a_w`, `j_w` for
//! which the chain-rule acceleration and jerk of `x(σ(t))` are checked to
//! stay within the path's ([`Room::holds`]), or a staged one ([`staged`]:
//! pieces of constant `ẅ` for `sine` and `constant-jerk`, of constant snap
//! for `smooth`, whose jerk stays continuous). Where the stop runs past the
//! blend's end (`σ = 1`, zero acceleration on the curve) it goes on along
//! the outgoing line with the same 1-D profile.

use super::config::StreamLimits;
use super::MAX_STREAM_AXES;
use crate::anystate::start_snap;
use crate::blend::BlendShape;
use crate::limits::Limits;
use crate::path::Path;
use crate::quintic::{Quintic, State};
use crate::segment::{plan_segment_from, stop_distance_from, Case, Segment};
use crate::shape::Shape;
use crate::tolerance::{BRAKE_PEAK_ROUND, STOP_POINT_ULPS};
use core::cell::Cell;
use libm::{fabs, sqrt};

/// Sub-intervals of the stop on which the re-timed curve's acceleration
/// and jerk are bounded (design §5, "Stopping inside a blend"): on each,
/// from the profile's values at its ends and its own peaks, bounds that
/// hold for every instant inside (not samples).
const CHECKS: usize = 32;

/// Shares of the outgoing line's acceleration limit tried as the profile's
/// `a_w` (a higher one leaves less jerk for the coupling term
/// `3·w·ẇ/(2ε)`); for each, the largest share of its jerk limit that
/// passes the check is found by [`JERK_HALVINGS`] halvings, and the
/// quickest stop of all is kept.
const SHARES: [f64; 2] = [1.0, 0.5];

/// Halvings of the bisection on the jerk share of each [`SHARES`] entry.
const JERK_HALVINGS: u32 = 5;

/// Cruises at the blend's speed before braking tried, in parts of the
/// blend left: `k/CRUISES`, `k = 0..CRUISES`. Where the curve's own jerk
/// is near the limit just ahead (a blend at its jerk cap), braking later,
/// where the curve straightens (`f'', f''' → 0` at the blend's end for
/// `k = 5`), can come to rest sooner.
const CRUISES: usize = 4;

/// The most stages of a staged stop (design §5, "The staged stop"): on
/// each the parameter's jerk `ẅ` is constant.
const STAGES: usize = 16;

/// Pieces of a staged stop: its stages, then its finish (a hold or fade
/// on the blend and the three ramps of the line's stop, [`finish`]).
const PIECES: usize = 2 * STAGES + 4;

/// Halvings of the bisection on a stage's end deceleration: the most
/// braking that the certificate passes, to `2⁻⁸` of a stage's jerk room.
const STAGE_HALVINGS: u32 = 8;

/// One greedy run of the staged stop ([`staged`]): the stage's length, in
/// parts of the quickest 1-D stop from the blend's speed along the
/// outgoing line (a lower bound of any stop along the path); the finish a
/// stage must leave possible ([`finish`]: `false`, only holding the
/// deceleration to the blend's end, and a stage may only brake harder or
/// hold; `true`, also fading it to zero at the blend's end, and a stage
/// may brake less than the one before, `ẅ > 0`: after the blend's middle
/// the parameter's jerk then cancels part of the curve's, design §5); and
/// how far a stage may move the deceleration, in units of the line's
/// `jmax` times the stage's length (inside a blend `|g| < 1` and the
/// curve's jerk can cancel part of `ẅ·g`, so the optimum's `|ẅ|` passes
/// `jmax` there; the certificate decides).
#[derive(Clone, Copy)]
struct Run {
    parts: f64,
    fade: bool,
    reach: f64,
}

/// The greedy runs made; the quickest stop is kept. Greedy runs are not
/// monotone in their numbers (an early choice decides the room left
/// later, and runs 1 ms apart at one point are 20 ms apart at another):
/// the 14 runs of 7 lengths from 1/6 to 1/24 with either finish, and 7 of
/// the greedy cover, over the thesis §5.2 path's 30 stops, of 60 runs (15
/// lengths from 1/6 to 1/32, both finishes, both reaches; design §5).
const RUNS: [Run; 21] = [
    Run {
        parts: 6.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 6.0,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 8.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 8.0,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 10.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 10.0,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 13.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 13.0,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 16.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 16.0,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 20.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 20.0,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 24.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 24.0,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 14.5,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 18.0,
        fade: true,
        reach: 1.0,
    },
    Run {
        parts: 14.5,
        fade: true,
        reach: 1.5,
    },
    Run {
        parts: 16.0,
        fade: true,
        reach: 1.5,
    },
    Run {
        parts: 18.0,
        fade: true,
        reach: 1.5,
    },
    Run {
        parts: 22.0,
        fade: true,
        reach: 1.5,
    },
    Run {
        parts: 32.0,
        fade: true,
        reach: 1.5,
    },
];

/// `smooth`'s greedy runs (design §5, "The staged stop", `smooth`): the
/// 11 stage lengths of [`RUNS`]. Its finish is one ([`finish_smooth`]):
/// `fade` and `reach` are not used (the snap bound is the shape's).
const SMOOTH_RUNS: [Run; 11] = [
    Run {
        parts: 6.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 8.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 10.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 13.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 14.5,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 16.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 18.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 20.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 22.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 24.0,
        fade: false,
        reach: 1.0,
    },
    Run {
        parts: 32.0,
        fade: false,
        reach: 1.0,
    },
];

/// The stretches a piece of a staged stop is cut into on the blend, per
/// unit of `σ`: each advances `σ` by at most `1/CUTS_PER_BLEND`.
const CUTS_PER_BLEND: f64 = 16.0;

/// The most stretches of one piece; the rest of a piece after them is
/// bounded as one stretch (coarser, still a bound).
const CUTS_MAX: usize = 64;

/// Halvings of a stretch whose bound fails before the piece is refused
/// ([`Room::split_holds`]): down to `σ` steps of `1/(CUTS_PER_BLEND·2^SPLITS)`
/// near an active limit.
const SPLITS: u32 = 3;

/// Stretch bounds ([`Room::split_holds`]) a `stop()` in a blend may spend
/// on the greedy runs of the staged stop ([`RUNS`] from the blend's speed):
/// a hard cap, counted. A bound refused for want of work refuses its piece
/// (safe: only the stop's quality depends on it). The most measured on the
/// thesis §5.2 path's and the 7-joint arm's 40 stops is 29,263 (design §5).
const FIRST_WORK: u32 = 32_000;

/// Stretch bounds the signed check of the shaped re-timings
/// ([`Room::signed_holds`]) may spend, all 48 together: a hard cap,
/// counted, as [`FIRST_WORK`].
const SHAPED_WORK: u32 = 4_000;

/// Where the re-search starts ([`Brake::plan`], design §5, "The staged
/// stop"): in parts of the quickest 1-D stop from the blend's speed.
const RESEARCH_AT: f64 = 1.0 / 3.0;

/// Stretch bounds the re-search may spend (a hard cap, as [`FIRST_WORK`]);
/// the two together cap the staged stop's work at 48,000 bounds.
const RESEARCH_WORK: u32 = 16_000;

/// A stop along a blend's curve: its geometry, where on it the stop
/// starts, and the 1-D profile `q(t)` of the re-timing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Brake {
    dim: usize,
    /// The corner's way point `p1`.
    corner: [f64; MAX_STREAM_AXES],
    /// Incoming and outgoing unit directions.
    u1: [f64; MAX_STREAM_AXES],
    u2: [f64; MAX_STREAM_AXES],
    eps: f64,
    blend: BlendShape,
    sigma0: f64,
    /// `q`: from `(0, s, 0)` to rest; on the blend while `q ≤ 2ε(1 − σ0)`.
    profile: Timing,
}

/// The state `t` after `x`, with `x.j` (`ẅ`) constant: `q`, `w`, `ẇ` are
/// exact cubic, quadratic and linear functions of time.
fn cubic(x: &State, t: f64) -> State {
    State {
        p: x.p + t * (x.v + t * (0.5 * x.a + t * x.j / 6.0)),
        v: x.v + t * (x.a + 0.5 * t * x.j),
        a: x.a + t * x.j,
        j: x.j,
    }
}

/// The state `t` after `x` with the constant snap `s` (`ẅ` linear from
/// `x.j`: `q`, `w`, `ẇ` exact quartic, cubic and quadratic functions of
/// time; design §5, "The staged stop", `smooth`'s pieces). With `s = 0`
/// exactly [`cubic`], bit for bit.
fn quartic(x: &State, s: f64, t: f64) -> State {
    if s == 0.0 {
        return cubic(x, t);
    }
    State {
        p: x.p + t * (x.v + t * (0.5 * x.a + t * (x.j / 6.0 + t * s / 24.0))),
        v: x.v + t * (x.a + t * (0.5 * x.j + t * s / 6.0)),
        a: x.a + t * (x.j + 0.5 * t * s),
        j: x.j + t * s,
    }
}

/// Pieces of constant `ẅ` or constant snap: piece `i` runs for `dt[i]`
/// from `x[i]` (`x[i].j` its `ẅ` at its start) with the snap `s[i]` (0 for
/// the `sine` and `constant-jerk` stops'), for `i < n` (the entries past
/// `n` are scratch, never read).
#[derive(Clone, Copy, Debug)]
struct Pieces {
    n: usize,
    x: [State; PIECES],
    s: [f64; PIECES],
    dt: [f64; PIECES],
}

impl PartialEq for Pieces {
    fn eq(&self, other: &Pieces) -> bool {
        self.used() == other.used()
            && self.s.get(..self.n.min(PIECES)) == other.s.get(..other.n.min(PIECES))
    }
}

impl Pieces {
    const EMPTY: Pieces = Pieces {
        n: 0,
        x: [State {
            p: 0.0,
            v: 0.0,
            a: 0.0,
            j: 0.0,
        }; PIECES],
        s: [0.0; PIECES],
        dt: [0.0; PIECES],
    };

    /// Appends a piece from `x` (its `ẅ` in `x.j`) lasting `dt`; its end
    /// state. `None` when full.
    fn push(&mut self, x: State, dt: f64) -> Option<State> {
        self.push_snap(x, 0.0, dt)
    }

    /// Appends a piece from `x` with the constant snap `s` lasting `dt`;
    /// its end state. `None` when full.
    fn push_snap(&mut self, x: State, s: f64, dt: f64) -> Option<State> {
        *self.x.get_mut(self.n)? = x;
        *self.s.get_mut(self.n)? = s;
        *self.dt.get_mut(self.n)? = dt;
        self.n += 1;
        Some(quartic(&x, s, dt))
    }

    /// The end state of the last piece (`None` when empty).
    fn end(&self) -> Option<State> {
        let i = self.n.checked_sub(1)?;
        Some(quartic(self.x.get(i)?, *self.s.get(i)?, *self.dt.get(i)?))
    }

    fn duration(&self) -> f64 {
        self.dt.iter().take(self.n).sum()
    }

    /// `n` and the entries before it.
    fn used(&self) -> (usize, &[State], &[f64]) {
        let n = self.n.min(PIECES);
        (
            n,
            self.x.get(..n).unwrap_or(&[]),
            self.dt.get(..n).unwrap_or(&[]),
        )
    }

    fn iter(&self) -> impl Iterator<Item = (&State, &f64)> {
        self.x.iter().zip(&self.dt).take(self.n)
    }

    /// As [`Pieces::iter`], with each piece's snap.
    fn iter_snap(&self) -> impl Iterator<Item = ((&State, &f64), &f64)> {
        self.x.iter().zip(&self.dt).zip(&self.s).take(self.n)
    }
}

/// A staged re-timing `q(t)` (design §5, "The staged stop"): pieces of
/// constant `ẅ` whose last ends with `w = ẇ = 0` together; for `smooth`
/// pieces of constant snap, then (`tail`) the `smooth` 1-D stop that ends
/// with `w = ẇ = ẅ = 0` together.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Staged {
    pieces: Pieces,
    /// `smooth`'s ramp out to rest after the pieces (its time from their
    /// end, its `p` the stop's `q`; [`finish_smooth`]).
    tail: Option<Tail>,
    /// The pieces' and the tail's durations: the instant of rest.
    total: f64,
    /// `q` at rest.
    rest: f64,
}

impl Staged {
    /// The pieces before `t` (the one running at `t` cut there) and the
    /// state at `t`; `None` at or past rest.
    fn cut(&self, t: f64) -> Option<(Pieces, State)> {
        if !(t < self.total) {
            return None;
        }
        let mut out = Pieces::EMPTY;
        let mut t0 = 0.0;
        for ((x, dt), s) in self.pieces.iter_snap() {
            if t < t0 + dt {
                let e = out.push_snap(*x, *s, (t - t0).max(0.0))?;
                return Some((out, e));
            }
            out.push_snap(*x, *s, *dt)?;
            t0 += dt;
        }
        // In `smooth`'s tail: not cut (no re-search from there).
        None
    }

    /// The state `t` after the start; at rest from the last piece's end.
    fn at(&self, t: f64) -> State {
        if !(t < self.total) {
            return State {
                p: self.rest,
                ..State::default()
            };
        }
        let mut t0 = 0.0;
        let mut last = State::default();
        for ((x, dt), s) in self.pieces.iter_snap() {
            if t < t0 + dt {
                return quartic(x, *s, (t - t0).max(0.0));
            }
            t0 += dt;
            last = quartic(x, *s, *dt);
        }
        match &self.tail {
            Some(q) => q.at((t - t0).clamp(0.0, q.duration())),
            None => last,
        }
    }
}

/// The re-timing of a [`Brake`]: a 1-D stop of the stream's shape, or a
/// staged one.
// Both variants are kept inline: the core does not allocate, and the
// stream holds one `Brake` (the size of the larger, a segment).
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq)]
enum Timing {
    Shaped(Segment),
    Staged(Staged),
}

impl Timing {
    fn duration(&self) -> f64 {
        match self {
            Timing::Shaped(q) => q.duration(),
            Timing::Staged(q) => q.total,
        }
    }

    fn at(&self, t: f64) -> State {
        match self {
            Timing::Shaped(q) => q.at(t.min(q.duration())),
            Timing::Staged(q) => q.at(t),
        }
    }
}

/// The quickest 1-D stop from `x` (`w > 0`, `ẇ = −D ≤ 0`) at jerk `jm` and
/// deceleration `am`: a ramp to `−P` at `−jm`, a hold at `−P` where `P`
/// reaches `am`, a ramp out at `+jm` (`P² = (2·jm·w + D²)/2`, or `P = am`
/// and the hold takes the speed left). `None` when `w < D²/(2·jm)`: no
/// ramp out ends at rest without turning back.
fn line_stop(x: &State, jm: f64, am: f64, out: &mut Pieces) -> Option<State> {
    let d = -x.a;
    if !(d >= 0.0) || x.v < d * d / (2.0 * jm) {
        return None;
    }
    let mut p = sqrt(0.5 * (2.0 * jm * x.v + d * d)).max(d);
    let mut hold = 0.0;
    if p > am {
        p = am.max(d);
        hold = ((x.v - (2.0 * p * p - d * d) / (2.0 * jm)) / p).max(0.0);
    }
    let y = out.push(State { j: -jm, ..*x }, ((p - d) / jm).max(0.0))?;
    let y = out.push(State { j: 0.0, ..y }, hold)?;
    out.push(State { j: jm, ..y }, p / jm)
}

/// A finish from `x`, a stage's end (design §5, "The staged stop"): hold
/// `ẇ` on the rest of the blend (a cruise where `ẇ = 0`; cut short where
/// `w` reaches `ẇ²/(2·jmax)`, the least speed a ramp out at `jmax` ends at
/// rest from), then the quickest 1-D stop ([`line_stop`]); with `fade`,
/// where the hold does not pass, `ẇ` faded linearly to 0 over the hold's
/// time instead. Appended to `out` and checked ([`Room::piece_holds`]); the
/// rest within `room_len`. `None` if neither passes.
fn finish(
    room: &Room<'_>,
    x: &State,
    along: &Limits,
    room_len: f64,
    fade: bool,
    out: &mut Pieces,
) -> Option<()> {
    let (am, jm) = (along.max_acceleration(), along.max_jerk());
    let (w, d) = (x.v, -x.a);
    if !(w > 0.0 && d >= 0.0) {
        return None;
    }
    let on_blend = 2.0 * room.eps * (1.0 - room.sigma0);
    let base_n = out.n;
    let checked = |out: &Pieces| {
        let rest = out.iter().last().map_or(x.p, |(y, dt)| cubic(y, *dt).p);
        (rest <= room_len
            && out
                .iter()
                .skip(base_n)
                .all(|(y, dt)| room.piece_holds(y, 0.0, *dt)))
        .then_some(())
    };
    let left = on_blend - x.p;
    if !(left > 0.0) {
        line_stop(x, jm, am, out)?;
        return checked(out);
    }
    // The hold's time to the blend's end (q̇ = w − D·t), and to the
    // least speed of a ramp out.
    let t_end = if d > 0.0 {
        let disc = w * w - 2.0 * d * left;
        if disc >= 0.0 {
            (w - sqrt(disc)) / d
        } else {
            f64::INFINITY
        }
    } else {
        left / w
    };
    let t_low = if d > 0.0 {
        (w - d * d / (2.0 * jm)) / d
    } else {
        f64::INFINITY
    };
    let hold = t_end.min(t_low).max(0.0);
    if hold.is_finite() {
        if let Some(y) = out.push(State { j: 0.0, ..*x }, hold) {
            if line_stop(&y, jm, am, out).is_some() && checked(out).is_some() {
                return Some(());
            }
        }
    }
    out.n = base_n;
    if fade && d > 0.0 && t_end.is_finite() && t_end > 0.0 {
        let y = out.push(State { j: d / t_end, ..*x }, t_end)?;
        line_stop(&State { j: 0.0, ..y }, jm, am, out)?;
        return checked(out);
    }
    None
}

/// How the stages of a staged stop move the parameter's jerk `ẅ` (design
/// §5, "The staged stop"): one algorithm, two piece kinds.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Order {
    /// `ẅ` constant on a stage and stepping between stages (within ±jmax
    /// by the certificate): `sine` and `constant-jerk`. A stage's choice is
    /// its end deceleration `ẇ`; the finish is [`finish`].
    Jerk,
    /// `ẅ` linear on a stage, continuous between stages, its slope (the
    /// snap) within the bound held here: `smooth`, whose promise is a
    /// continuous jerk. A stage's choice is its end `ẅ`; the finish is
    /// [`finish_smooth`].
    Snap(f64),
}

/// The `smooth` template's ramp of the parameter's deceleration from `a0`
/// to `a1` over `t` from `(q0, w0)`: `ẇ = a0 + (a1 − a0)·(3u² − 2u³)`, `u =
/// τ/t` (design §3), a quintic in `q` starting and ending with `ẅ = 0`.
fn template_ramp(q0: f64, w0: f64, a0: f64, a1: f64, t: f64) -> Quintic {
    let h = a1 - a0;
    Quintic::new(
        0.0,
        t,
        [
            q0,
            w0,
            0.5 * a0,
            0.0,
            h / (4.0 * t * t),
            -h / (10.0 * t * t * t),
        ],
    )
}

/// The most pieces of `smooth`'s ramp out ([`finish_smooth`]): a fade, a
/// ramp to the deepest deceleration, a hold there, a ramp to zero.
const TAIL: usize = 4;

/// `smooth`'s ramp out to rest ([`finish_smooth`]): template ramps
/// ([`template_ramp`]) and a hold, in local time from the stage's pieces'
/// end (`t0` of each the time from the first's start).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Tail {
    n: usize,
    q: [Quintic; TAIL],
}

impl Tail {
    fn duration(&self) -> f64 {
        self.q.iter().take(self.n).map(|q| q.duration).sum()
    }

    fn pieces(&self) -> &[Quintic] {
        self.q.get(..self.n.min(TAIL)).unwrap_or(&[])
    }

    /// Appends `piece`, starting where the tail ends; its end state.
    /// `None` when full.
    fn add(&mut self, piece: Quintic) -> Option<State> {
        let t0 = self.duration();
        let slot = self.q.get_mut(self.n)?;
        *slot = Quintic { t0, ..piece };
        self.n += 1;
        Some(piece.at_local(piece.duration))
    }

    /// The state `t` into the tail (clamped to it).
    fn at(&self, t: f64) -> State {
        let mut last = State::default();
        for q in self.pieces() {
            if t < q.t0 + q.duration {
                return q.at_local((t - q.t0).max(0.0));
            }
            last = q.at_local(q.duration);
        }
        last
    }
}

/// Halvings of the bisection on the deepest deceleration of `smooth`'s
/// ramp out ([`finish_smooth`]): to `2⁻⁴⁰` of `amax`, a bounded count.
const TAIL_HALVINGS: u32 = 40;

/// `smooth`'s finish from `x`, a stage's end with the parameter jerk `x.j`
/// (design §5, "The staged stop", `smooth`): `ẅ` released to 0 at the
/// snap bound `snap` (a piece of constant snap), then a ramp out of
/// `smooth` template ramps ([`template_ramp`]) from `ẇ = −D` to `−P`, a
/// hold at `−P` where `P` reaches `amax`, and a ramp from `−P` to 0, which
/// ends with `w = ẇ = ẅ = 0` together. A template ramp of height `h` over
/// `T` has its jerk peak `1.5·h/T` and its snap peak `6·h/T²`: each ramp's
/// `T = 1.5·√(h·amax)/jmax` makes that snap `snap` exactly (the shape's
/// own full ramp's, `6·jmax²/(c²·amax)`) and its jerk `jmax·√(h/amax) ≤
/// jmax`, so the stop's jerk changes no faster than in the shape's full
/// ramp (a ramp of a small `h` at `jmax` would change it within a few
/// ms). `P` is found by [`TAIL_HALVINGS`] halvings (the speed the ramps
/// take grows with `P`). Where that does not pass, `ẇ = −D` is held (on
/// the blend and past its end) until a ramp from `−D` to 0 alone ends at
/// rest (`P = D`), as [`finish`]'s hold. The pieces are appended to `out`,
/// the ramps into `tail`, each checked ([`Room::piece_holds`],
/// [`Room::signed_holds`]); the rest within `room_len`. `None` if neither
/// passes (`out` then as it was).
#[allow(clippy::too_many_arguments)]
fn finish_smooth(
    room: &Room<'_>,
    x: &State,
    along: &Limits,
    room_len: f64,
    snap: f64,
    out: &mut Pieces,
    tail: &mut Option<Tail>,
) -> Option<()> {
    let (am, jm) = (along.max_acceleration(), along.max_jerk());
    let base_n = out.n;
    // The ramp time of a template ramp of height h at the snap bound.
    let ramp_t = |h: f64| 1.5 * sqrt(h * am) / jm;
    // The speed the ramps from −d through −p to 0 take.
    let dw = |d: f64, p: f64| 0.5 * (d + p) * ramp_t(p - d) + 0.5 * p * ramp_t(p);
    // The release of ẅ to 0, checked: its end state (ẅ exactly 0).
    let mut y = State { j: 0.0, ..*x };
    if x.j != 0.0 {
        let tau = fabs(x.j) / snap;
        let s = if x.j > 0.0 { -snap } else { snap };
        let e = out.push_snap(*x, s, tau)?;
        if !(e.v > 0.0 && fabs(e.a) <= am && room.piece_holds(x, s, tau)) {
            out.n = base_n;
            return None;
        }
        y = State { j: 0.0, ..e };
    }
    let d = -y.a;
    if !(d >= 0.0 && d <= am && y.v > 0.0) {
        out.n = base_n;
        return None;
    }
    let empty = Tail {
        n: 0,
        q: [Quintic::default(); TAIL],
    };
    // After the tail's first pieces `t`, from (q0, w, −d): a ramp to −p,
    // p the one whose ramps take the speed w (`TAIL_HALVINGS` halvings;
    // the speed left, a short hold at −p), or amax and a hold; a ramp to 0.
    let at_once = |mut t: Tail, q0: f64, w: f64, d: f64| -> Option<Tail> {
        if !(dw(d, d) <= w) {
            return None;
        }
        let p = if dw(d, am) <= w {
            am
        } else {
            let (mut lo, mut hi) = (d, am);
            for _ in 0..TAIL_HALVINGS {
                let mid = 0.5 * (lo + hi);
                if dw(d, mid) <= w {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo
        };
        // A ramp to rest needs p > 0 (a ramp of height 0 has no time).
        if !(p > 0.0 && ramp_t(p) > 0.0) {
            return None;
        }
        let hold = ((w - dw(d, p)) / p).max(0.0);
        let mut e = State {
            p: q0,
            v: w,
            ..State::default()
        };
        if p > d {
            e = t.add(template_ramp(e.p, e.v, -d, -p, ramp_t(p - d)))?;
        }
        if hold > 0.0 {
            e = t.add(Quintic::new(0.0, hold, [e.p, e.v, -0.5 * p, 0.0, 0.0, 0.0]))?;
        }
        t.add(template_ramp(e.p, e.v, -p, 0.0, ramp_t(p)))?;
        let rest = t.at(t.duration()).p;
        (rest <= room_len && room.signed_holds(t.pieces(), true)).then_some(t)
    };
    let w = y.v;
    if let Some(t) = at_once(empty, y.p, w, d) {
        *tail = Some(t);
        return Some(());
    }
    // Fading, as [`finish`]'s: `ẇ` from −d to 0 by one template ramp that
    // ends at the blend's end (`q(T) = w·T − 0.35·d·T²`), if its snap
    // `6·d/T²` is within the bound; then at once on the line.
    let left = 2.0 * room.eps * (1.0 - room.sigma0) - y.p;
    let disc = w * w - 1.4 * d * left;
    if left > 0.0 && d > 0.0 && disc >= 0.0 {
        let t_f = (w - sqrt(disc)) / (0.7 * d);
        if t_f > 0.0 && 6.0 * d <= snap * t_f * t_f {
            let mut t = empty;
            if let Some(e) = t.add(template_ramp(y.p, w, -d, 0.0, t_f)) {
                if e.v > 0.0 {
                    if let Some(t) = at_once(t, e.p, e.v, 0.0) {
                        *tail = Some(t);
                        return Some(());
                    }
                }
            }
        }
    }
    // Hold −d until w = dw(d, d), then the ramp from −d to 0.
    if d > 0.0 {
        let hold = (w - dw(d, d)) / d;
        if hold >= 0.0 {
            if let Some(z) = out.push(y, hold) {
                if room.piece_holds(&y, 0.0, hold) {
                    if let Some(t) = at_once(empty, z.p, dw(d, d), d) {
                        *tail = Some(t);
                        return Some(());
                    }
                }
            }
        }
    }
    out.n = base_n;
    None
}

/// The staged stop after the pieces `from`, `x` the state at their end
/// (none and the blend's `(0, s, 0)`; or a staged stop's first pieces, for
/// the re-search), design §5, "The staged stop": one greedy run. Each stage
/// of length `dt` ends at the most braking `ẇ`
/// (within the line's `amax`, changed at most at the line's `jmax`) for
/// which the stage passes [`Room::piece_holds`] and a [`finish`] from its
/// end passes too (so a later stage can always at least follow that
/// finish, up to the certificate's cuts), found by [`STAGE_HALVINGS`]
/// halvings between it and holding `ẇ` (with `fade`, where holding fails,
/// between holding and braking less); the quickest of these stops (the
/// stages so far and the finish) is kept. Bounded work: [`STAGES`] stages,
/// each at most `3 + STAGE_HALVINGS` tries of a stage and a finish (at
/// most 9 pieces: the stage, a hold or fade and three ramps, twice), each
/// piece at most [`CUTS_MAX`] stretches, each at most `2^(SPLITS + 1) − 1`
/// bounds ([`Room::split_holds`]).
#[allow(clippy::too_many_arguments)]
fn staged(
    room: &Room<'_>,
    order: Order,
    from: &Pieces,
    x: State,
    along: &Limits,
    room_len: f64,
    dt: f64,
    fade: bool,
    reach: f64,
) -> Option<Staged> {
    if !(dt > 0.0) {
        return None;
    }
    let (am, jm) = (along.max_acceleration(), along.max_jerk());
    let on_blend = 2.0 * room.eps * (1.0 - room.sigma0);
    let mut run = *from;
    // `sine` and `constant-jerk` start a stage from any `ẅ` (a step);
    // `smooth` from the one it has (continuous).
    let mut x = match order {
        Order::Jerk => State { j: 0.0, ..x },
        Order::Snap(_) => x,
    };
    let keep = |best: &mut Option<Staged>, done: &Pieces, tail: &Option<Tail>| {
        let total = done.duration() + tail.as_ref().map_or(0.0, Tail::duration);
        if best.is_none_or(|b| total < b.total) {
            let rest = match tail {
                Some(q) => q.at(q.duration()).p,
                None => done.end().map_or(0.0, |e| e.p),
            };
            *best = Some(Staged {
                pieces: *done,
                tail: *tail,
                total,
                rest,
            });
        }
    };
    // The finish of the order from `x` after the pieces of `out`.
    let finish_of = |x: &State, out: &mut Pieces, tail: &mut Option<Tail>| -> Option<()> {
        match order {
            Order::Jerk => finish(room, x, along, room_len, fade, out),
            Order::Snap(snap) => finish_smooth(room, x, along, room_len, snap, out, tail),
        }
    };
    let mut best: Option<Staged> = None;
    // Two buffers whose first pieces are always `run`'s: a try is built
    // after them in `bufs[free]`, and the last that passed is the other
    // (no copy of the pieces per try; a piece past `n` is never read).
    // `smooth`'s tails likewise (`sine`'s and `constant-jerk`'s none).
    let mut bufs = [run; 2];
    let mut tails: [Option<Tail>; 2] = [None, None];
    let mut free = 0;
    let ([b0, _], [t0, _]) = (&mut bufs, &mut tails);
    if finish_of(&x, b0, t0).is_some() {
        keep(&mut best, b0, t0);
    }
    for _ in 0..STAGES {
        // The stage from x for the choice c: its start (`ẅ` in `.j`) and
        // snap. `Jerk`: c is the end deceleration, `ẅ` constant. `Snap`:
        // c is the end `ẅ`, reached linearly.
        let stage = |c: f64| -> (State, f64) {
            match order {
                Order::Jerk => (
                    State {
                        j: (c - x.a) / dt,
                        ..x
                    },
                    0.0,
                ),
                Order::Snap(_) => (x, (c - x.j) / dt),
            }
        };
        // A stage from x for the choice c, and a finish after it, into
        // `done` (after `run`'s pieces).
        let tried = |c: f64, done: &mut Pieces, tail: &mut Option<Tail>| -> Option<()> {
            let (y, s) = stage(c);
            let e = quartic(&y, s, dt);
            let ok = match order {
                Order::Jerk => e.v >= 0.0 && 2.0 * jm * e.v >= e.a * e.a,
                Order::Snap(_) => e.v >= 0.0 && fabs(e.a) <= am,
            };
            if !(ok && room.piece_holds(&y, s, dt)) {
                return None;
            }
            done.n = run.n;
            done.push_snap(y, s, dt)?;
            let e = match order {
                Order::Jerk => State { j: 0.0, ..e },
                Order::Snap(_) => e,
            };
            finish_of(&e, done, tail)
        };
        // A try into the free buffer; where it passes, that buffer holds
        // the stop found and the other is free.
        let try_into = |c: f64,
                        bufs: &mut [Pieces; 2],
                        tails: &mut [Option<Tail>; 2],
                        free: &mut usize|
         -> bool {
            let passed = match (bufs.get_mut(*free), tails.get_mut(*free)) {
                (Some(d), Some(t)) => tried(c, d, t).is_some(),
                _ => false,
            };
            if passed {
                *free = 1 - *free;
            }
            passed
        };
        // The choices: the most braking, holding, and braking less.
        // `Snap`: `ẅ` moved at most the snap bound times the stage (no
        // `reach`: the bound is the shape's), the most braking no further
        // than an end deceleration of `amax`.
        let (most, hold, least) = match order {
            Order::Jerk => {
                let reach = reach * jm * dt;
                ((x.a - reach).max(-am).min(x.a), x.a, (x.a + reach).min(0.0))
            }
            Order::Snap(snap) => {
                let r = snap * dt;
                let floor = 2.0 * (-am - x.a) / dt - x.j;
                ((x.j - r).max(floor).min(x.j), x.j, x.j + r)
            }
        };
        let (mut good, mut bad) = (hold, most);
        let mut found = try_into(most, &mut bufs, &mut tails, &mut free);
        if found {
            good = most;
        } else {
            found = try_into(hold, &mut bufs, &mut tails, &mut free);
            if !found && (fade || matches!(order, Order::Snap(_))) {
                // Holding fails: brake less (ẅ > 0, cancelling part of the
                // curve's jerk), the least change that passes. (`smooth`
                // always: holding its `ẅ` keeps braking harder.)
                found = try_into(least, &mut bufs, &mut tails, &mut free);
                if found {
                    (good, bad) = (least, hold);
                }
            }
            for _ in 0..STAGE_HALVINGS {
                let mid = 0.5 * (good + bad);
                if try_into(mid, &mut bufs, &mut tails, &mut free) {
                    good = mid;
                    found = true;
                } else {
                    bad = mid;
                }
            }
        }
        let done = bufs.get(1 - free).zip(tails.get(1 - free));
        let Some((done, tail)) = done.filter(|_| found) else {
            break;
        };
        keep(&mut best, done, tail);
        let (y, s) = stage(good);
        let Some(e) = run.push_snap(y, s, dt) else {
            break;
        };
        // The buffers' first pieces follow `run`'s.
        for b in bufs.iter_mut() {
            b.n = run.n - 1;
            b.push_snap(y, s, dt);
        }
        x = match order {
            Order::Jerk => State { j: 0.0, ..e },
            Order::Snap(_) => e,
        };
        if x.p >= on_blend {
            // On the line: the finish is the quickest 1-D stop from here.
            break;
        }
    }
    best
}

/// The corner's geometry and the path's limits, to check a re-timing.
struct Room<'a> {
    limits: &'a StreamLimits,
    dim: usize,
    du: [f64; MAX_STREAM_AXES],
    /// `max(|u1_k|, |u2_k|)`: bounds `|g_k|`, `g = u1 + Δu·f'`.
    g: [f64; MAX_STREAM_AXES],
    /// `|Δu|`.
    d: f64,
    /// `u1` and `Δu = u2 − u1`, signed (for the staged stop's bounds).
    u1: [f64; MAX_STREAM_AXES],
    du_signed: [f64; MAX_STREAM_AXES],
    eps: f64,
    blend: BlendShape,
    sigma0: f64,
    /// Stretch bounds left to this plan ([`Room::split_holds`]).
    work: Cell<u32>,
}

impl Room<'_> {
    /// The blend's parameter where the stop has gone `x` along it, within
    /// `[0, 1]` (1 past the blend's end, on the outgoing line).
    fn sigma_at(&self, x: f64) -> f64 {
        (self.sigma0 + x / (2.0 * self.eps)).clamp(0.0, 1.0)
    }

    /// Whether, on a stretch of the stop where `w ≤ w_top`, `|ẇ| ≤ wd_top`,
    /// `|ẅ| ≤ j_top` and `σ` stays in `[lo, hi]`, the chain-rule
    /// acceleration `ẇ·g + (w²/2ε)·Δu·f''` and jerk
    /// `ẅ·g + (3wẇ/2ε)·Δu·f'' + (w³/4ε²)·Δu·f'''` are within the limits at every instant (design
    /// §5, "Stopping inside a blend"), bounded with the largest `|f''|`,
    /// `|f'''|` over the range. A range past the blend's end (`lo = 1`) is
    /// on the outgoing line, where the curve's terms vanish.
    fn stretch(&self, w_top: f64, wd_top: f64, j_top: f64, lo: f64, hi: f64) -> bool {
        let eps = self.eps;
        let on_line = lo >= 1.0;
        let f3 = if on_line {
            0.0
        } else {
            self.blend.max_f3_on(lo, hi)
        };
        // |f''| over the range: at its ends, plus f''' times half its
        // width (f'' is max|f'''|-Lipschitz there), within max|f''|.
        let f2_end = |x: f64| fabs(self.blend.eval(x)[2]);
        let f2 = if on_line {
            0.0
        } else {
            (f2_end(lo).max(f2_end(hi)) + 0.5 * f3 * (hi - lo)).min(self.blend.max_f2)
        };
        let r = w_top / eps;
        // Per unit of |Δu| (per axis: of du_k): the curve's acceleration,
        // and the coupling plus the curve's jerk.
        let ca = 0.5 * w_top * r * f2;
        let cj = 1.5 * wd_top * r * f2 + 0.25 * w_top * r * r * f3;
        match self.limits {
            StreamLimits::Norm(l) => {
                // |a|² ≤ Ẇ²·G² + 2·Ẇ·A·(D·C) + A² (|g| ≤ G, g·Δu = D²(f' − 1/2),
                // f' monotone: C at an end of the range), and so for j.
                let f1 = |x: f64| fabs(self.blend.eval(x)[1] - 0.5);
                let dc = self.d * f1(lo).max(f1(hi));
                // |g|² = 1 − |Δu|²·f'(1 − f') (u1·Δu = −|Δu|²/2): below 1
                // inside the blend; f'(1 − f') is concave in f' and f'
                // monotone, so its least value on the range, and the
                // largest |g|, is at an end (design §5).
                let g2 = |x: f64| {
                    let f = self.blend.eval(x)[1];
                    1.0 - self.d * self.d * f * (1.0 - f)
                };
                let g2 = g2(lo).max(g2(hi)).clamp(0.0, 1.0);
                let sq = |x: f64, y: f64| x * x * g2 + 2.0 * x * y * dc + y * y;
                let (ma, mj) = (l.max_acceleration(), l.max_jerk());
                sq(wd_top, ca * self.d) <= ma * ma && sq(j_top, cj * self.d) <= mj * mj
            }
            StreamLimits::PerAxis { a, j, .. } => self
                .g
                .iter()
                .zip(&self.du)
                .zip(a.iter().zip(j))
                .take(self.dim)
                .all(|((g, du), (am, jm))| {
                    wd_top * g + ca * du <= *am && j_top * g + cj * du <= *jm
                }),
        }
    }

    /// Whether the re-timing's speed `w ≤ w_top` keeps the curve's velocity
    /// `w·g` within the limits: `|g| ≤ 1` in norm, `|g_k| ≤ G_k` per axis.
    fn speed_holds(&self, w_top: f64) -> bool {
        match self.limits {
            StreamLimits::Norm(l) => w_top <= l.max_velocity(),
            StreamLimits::PerAxis { v, .. } => self
                .g
                .iter()
                .zip(v)
                .take(self.dim)
                .all(|(g, vm)| w_top * g <= *vm),
        }
    }

    /// Whether, on a stretch of a staged stop where `w`, `ẇ`, `ẅ` lie in
    /// the intervals `w`, `wd`, `jj` and `σ` in `[lo, hi]`, the chain-rule
    /// acceleration `ẇ·g + A·Δu` and jerk `ẅ·g + B·Δu` (`A = (w²/2ε)·f''`,
    /// `B = (3wẇ/2ε)·f'' + (w³/4ε²)·f'''`, `g = u1 + Δu·f'`) are within the
    /// limits at every instant, with their signs (design §5, "The staged
    /// stop"): `A` and `B` are bounded by interval products from signed
    /// ranges of `f''`, `f'''`. Per axis, `ẅ·(u1_k + Δu_k·f') + Δu_k·B` is
    /// multilinear in `(ẅ, f', B)`: its extremes over the box are at its
    /// corners. In norm, `|j|² = ẅ²|g|² + 2ẅB·|Δu|²(f' − 1/2) + B²|Δu|²`
    /// is linear in `f'` for fixed `(ẅ, B)` and, for fixed `f'`, a convex
    /// quadratic form in `(ẅ, B)` (`|g|² − |Δu|²(f' − 1/2)² = 1 − |Δu|²/4 ≥
    /// 0`, with `|g|²` raised to its largest value on the range): its
    /// largest value over the box is at a corner too. Past the blend's end
    /// (`lo = 1`) `g = u2` and the curve's terms vanish.
    // Two copies, one per caller: `COPY` is `smooth`'s
    // (`Room::quintic_holds`), which takes `w`'s range with its sign; the
    // staged stop's, the hot path, clips it at 0 and is compiled as when
    // it was the only caller (measured: one shared copy cost its stops 4 %
    // more instructions).
    fn signed_stretch<const COPY: bool>(
        &self,
        w: (f64, f64),
        wd: (f64, f64),
        jj: (f64, f64),
        lo: f64,
        hi: f64,
    ) -> bool {
        let eps = self.eps;
        if !COPY && lo >= 1.0 {
            if let Some(holds) = self.line_stretch(w, wd, jj.0) {
                return holds;
            }
        }
        let (f1, f2, f3) = if lo >= 1.0 {
            ((1.0, 1.0), (0.0, 0.0), (0.0, 0.0))
        } else {
            let (e_lo, e_hi) = (self.blend.eval(lo), self.blend.eval(hi));
            let f3 = self.blend.f3_range_from(lo, hi, e_lo[3], e_hi[3]);
            // f'' within f'''-Lipschitz reach of its ends.
            let reach = 0.5 * fabs(f3.0).max(fabs(f3.1)) * (hi - lo);
            let f2 = (e_lo[2].min(e_hi[2]) - reach, e_lo[2].max(e_hi[2]) + reach);
            ((e_lo[1], e_hi[1]), f2, f3)
        };
        let mul = |a: (f64, f64), b: (f64, f64)| {
            let c = [a.0 * b.0, a.0 * b.1, a.1 * b.0, a.1 * b.1];
            (
                c.iter().copied().fold(f64::INFINITY, f64::min),
                c.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        // The staged stop's pieces never turn back (`w ≥ 0` up to rounding
        // at rest): its range is clipped there. `smooth`'s (`COPY`) is
        // taken with its sign: `w²` then from 0 where the range holds it.
        let w = if COPY {
            w
        } else {
            (w.0.max(0.0), w.1.max(0.0))
        };
        let r = (w.0 / eps, w.1 / eps);
        // A = (w²/2ε)·f'' and B = (3wẇ/2ε)·f'' + (w³/4ε²)·f''' through r = w/ε
        // (no w² that could overflow; w³/4ε² is monotone in w).
        let w2 = if COPY && !(w.0 >= 0.0) {
            let (x, y) = (0.5 * w.0 * r.0, 0.5 * w.1 * r.1);
            if w.1 >= 0.0 {
                (0.0, x.max(y))
            } else {
                (y, x)
            }
        } else {
            (0.5 * w.0 * r.0, 0.5 * w.1 * r.1)
        };
        let ca = mul(w2, f2);
        // B only where the acceleration holds (the jerk's bound is not
        // needed where it does not).
        let cb = || {
            let cb1 = mul(mul((1.5 * r.0, 1.5 * r.1), wd), f2);
            let cb2 = mul((0.25 * w.0 * r.0 * r.0, 0.25 * w.1 * r.1 * r.1), f3);
            (cb1.0 + cb2.0, cb1.1 + cb2.1)
        };
        // The staged stop's `ẅ` is one value on a stretch (`jj.0 = jj.1`):
        // its corners once.
        let xs = if COPY { 2 } else { 1 };
        match self.limits {
            StreamLimits::Norm(l) => {
                let d2 = self.d * self.d;
                let g2 = |f: f64| 1.0 - d2 * f * (1.0 - f);
                let g2 = g2(f1.0).max(g2(f1.1)).clamp(0.0, 1.0);
                let top = |x: (f64, f64), y: (f64, f64), xs: usize| {
                    let mut m = 0.0f64;
                    for xx in [x.0, x.1].into_iter().take(xs) {
                        for yy in [y.0, y.1] {
                            for f in [f1.0, f1.1] {
                                let c = f - 0.5;
                                m = m.max(xx * xx * g2 + 2.0 * d2 * xx * yy * c + d2 * yy * yy);
                            }
                        }
                    }
                    m
                };
                let (ma, mj) = (l.max_acceleration(), l.max_jerk());
                // A cheap bound of `top` first: the same three terms from
                // the corners' largest magnitudes, by the same operations.
                // Rounding is monotone, so each computed term of a corner is
                // at most its counterpart here and every corner's computed
                // value at most this one: where it holds, so does `top`
                // (the same outcome); else `top` decides. NaN never holds.
                let c_top = fabs(f1.0 - 0.5).max(fabs(f1.1 - 0.5));
                let quick = |x: (f64, f64), y: (f64, f64), lim: f64| {
                    let (xm, ym) = (fabs(x.0).max(fabs(x.1)), fabs(y.0).max(fabs(y.1)));
                    xm * xm * g2 + 2.0 * d2 * xm * ym * c_top + d2 * ym * ym <= lim
                };
                let holds = |x: (f64, f64), y: (f64, f64), xs: usize, lim: f64| {
                    quick(x, y, lim) || top(x, y, xs) <= lim
                };
                holds(wd, ca, 2, ma * ma) && holds(jj, cb(), xs, mj * mj)
            }
            StreamLimits::PerAxis { a, j, .. } => {
                // Every axis's acceleration, then (B computed once) every
                // axis's jerk: the same outcome as axis by axis.
                let axis = |k: usize, x: (f64, f64), y: (f64, f64), xs: usize, lim: &[f64]| {
                    let (Some(u1), Some(du), Some(m_lim)) =
                        (self.u1.get(k), self.du_signed.get(k), lim.get(k))
                    else {
                        return false;
                    };
                    if !COPY {
                        // A cheap bound first, as the norm's: every
                        // corner's computed |x·g + Δu·y| is at most this
                        // (rounding is monotone), the same outcome.
                        let g = fabs(u1 + du * f1.0).max(fabs(u1 + du * f1.1));
                        let (xm, ym) = (fabs(x.0).max(fabs(x.1)), fabs(y.0).max(fabs(y.1)));
                        if xm * g + fabs(*du) * ym <= *m_lim {
                            return true;
                        }
                    }
                    let mut m = 0.0f64;
                    for xx in [x.0, x.1].into_iter().take(xs) {
                        for yy in [y.0, y.1] {
                            for f in [f1.0, f1.1] {
                                m = m.max(fabs(xx * (u1 + du * f) + du * yy));
                            }
                        }
                    }
                    m <= *m_lim
                };
                if COPY {
                    // `smooth`'s: axis by axis (measured quicker there).
                    let cb = cb();
                    return (0..self.dim).all(|k| axis(k, wd, ca, 2, a) && axis(k, jj, cb, 2, j));
                }
                if !(0..self.dim).all(|k| axis(k, wd, ca, 2, a)) {
                    return false;
                }
                let cb = cb();
                (0..self.dim).all(|k| axis(k, jj, cb, xs, j))
            }
        }
    }

    /// [`Room::signed_stretch`] of the staged stop on the outgoing line
    /// (`σ = 1`: `f' = 1`, `f'' = f''' = 0`), in closed form: the curve's
    /// terms vanish and the bound is `|ẇ·g|` and `|ẅ·g|` with `g = u2`,
    /// the same outcome bit for bit (its `A`, `B` are zeros, `|g|² = 1` in
    /// norm). `None` where a number is too large for that argument (an
    /// overflow), left to the general bound.
    fn line_stretch(&self, w: (f64, f64), wd: (f64, f64), j: f64) -> Option<bool> {
        let small = |x: f64| fabs(x) < 1e100;
        let (r0, r1) = (w.0 / self.eps, w.1 / self.eps);
        if !(small(w.0) && small(w.1) && small(r0) && small(r1)) {
            return None;
        }
        if !(small(wd.0) && small(wd.1) && small(j) && self.d <= 2.5) {
            return None;
        }
        match self.limits {
            StreamLimits::Norm(l) => {
                let (ma, mj) = (l.max_acceleration(), l.max_jerk());
                let ta = 0.0f64.max(wd.0 * wd.0).max(wd.1 * wd.1);
                let tj = 0.0f64.max(j * j);
                Some(ta <= ma * ma && tj <= mj * mj)
            }
            StreamLimits::PerAxis { a, j: jl, .. } => Some((0..self.dim).all(|k| {
                let (Some(u1), Some(du), Some(am), Some(jm)) =
                    (self.u1.get(k), self.du_signed.get(k), a.get(k), jl.get(k))
                else {
                    return false;
                };
                let g = u1 + du * 1.0;
                let ta = 0.0f64.max(fabs(wd.0 * g)).max(fabs(wd.1 * g));
                ta <= *am && 0.0f64.max(fabs(j * g)) <= *jm
            })),
        }
    }

    /// Whether one piece of a staged stop — from `x` (`q`, `w = q̇`, `ẇ`,
    /// and its constant `ẅ` in `x.j`) for `dt` — keeps the limits
    /// ([`Room::signed_stretch`]). On the blend it is cut so that each
    /// stretch advances `σ` by about `1/CUTS_PER_BLEND` (its length from the
    /// speed at its start; only the bounds' sharpness depends on it), at
    /// most [`CUTS_MAX`] stretches;
    /// on each, `ẇ` (linear) lies between its ends' values, `w` between its
    /// ends' values and its value where `ẇ` vanishes inside, and `σ`
    /// between its ends' values (`q` is monotone where `w ≥ 0`: the pieces
    /// brake to rest and never turn back, up to rounding at rest).
    ///
    /// A piece of constant snap `s ≠ 0` (`smooth`'s, design §5) is bounded
    /// likewise ([`Room::snap_holds`]).
    fn piece_holds(&self, x: &State, s: f64, dt: f64) -> bool {
        if !(dt > 0.0) {
            return dt == 0.0;
        }
        let dq = 2.0 * self.eps / CUTS_PER_BLEND;
        let (mut t, mut a_end) = (0.0, *x);
        for cut in 1..=CUTS_MAX {
            let h = if cut == CUTS_MAX || self.sigma_at(a_end.p) >= 1.0 || !(a_end.v > 0.0) {
                dt - t
            } else {
                (dq / a_end.v).min(dt - t)
            };
            let t_b = if h >= dt - t { dt } else { t + h };
            let b_end = quartic(x, s, t_b);
            let holds = if s == 0.0 {
                self.split_holds(x, (t, &a_end), (t_b, &b_end), SPLITS)
            } else {
                self.snap_holds(x, s, (t, &a_end), (t_b, &b_end), SPLITS)
            };
            if !holds {
                return false;
            }
            if t_b >= dt {
                return true;
            }
            (t, a_end) = (t_b, b_end);
        }
        true
    }

    /// Whether the stretch of the piece from `x` between `a` and `b` (times
    /// from the piece's start and the states there) keeps the limits
    /// ([`Room::signed_stretch`]): `ẇ` (linear) between its ends' values, `w`
    /// between its ends' values and its value where `ẇ` vanishes inside, `σ`
    /// between its ends'. Where the bound fails, the stretch is halved and
    /// each half bounded, `depth` times at most: a bound over a shorter
    /// stretch is sharper (the curve's `f''`, `f'''` and the profile move
    /// less), and only the stretches near an active limit are refined.
    fn split_holds(&self, x: &State, a: (f64, &State), b: (f64, &State), depth: u32) -> bool {
        let ((ta, a_end), (tb, b_end)) = (a, b);
        let (mut w_lo, mut w_hi) = (a_end.v.min(b_end.v), a_end.v.max(b_end.v));
        if a_end.a * b_end.a < 0.0 && x.j != 0.0 {
            let turn = cubic(x, -x.a / x.j).v;
            (w_lo, w_hi) = (w_lo.min(turn), w_hi.max(turn));
        }
        let (lo, hi) = (self.sigma_at(a_end.p), self.sigma_at(b_end.p));
        let wd = (a_end.a.min(b_end.a), a_end.a.max(b_end.a));
        let left = self.work.get();
        if left == 0 {
            return false;
        }
        self.work.set(left - 1);
        if self.signed_stretch::<false>((w_lo, w_hi), wd, (x.j, x.j), lo.min(hi), lo.max(hi)) {
            return true;
        }
        if depth == 0 || lo >= 1.0 {
            return false;
        }
        let tm = 0.5 * (ta + tb);
        let m_end = cubic(x, tm);
        self.split_holds(x, (ta, a_end), (tm, &m_end), depth - 1)
            && self.split_holds(x, (tm, &m_end), (tb, b_end), depth - 1)
    }

    /// [`Room::split_holds`] for a piece of constant snap `s ≠ 0` from `x`
    /// (`smooth`'s staged stop, design §5): on the stretch `ẅ` (linear)
    /// lies between its ends' values, `ẇ` (quadratic) between its ends'
    /// and its vertex's (where `ẅ = 0`) inside, `w` (cubic) between its
    /// ends' and its values at the roots of `ẇ` (a quadratic) inside, and
    /// `σ` between its ends' (`q` monotone: a stretch where `w` could be
    /// negative is refused, which is safe). The bound is the signed one
    /// with ranges ([`Room::signed_stretch`], `smooth`'s copy); a failing
    /// stretch halved `depth` times at most, each bound one unit of work.
    fn snap_holds(
        &self,
        x: &State,
        s: f64,
        a: (f64, &State),
        b: (f64, &State),
        depth: u32,
    ) -> bool {
        let ((ta, a_end), (tb, b_end)) = (a, b);
        let inside = |t: f64| t > ta && t < tb;
        let (mut wd_lo, mut wd_hi) = (a_end.a.min(b_end.a), a_end.a.max(b_end.a));
        // ẅ(t) = x.j + s·t: ẇ's vertex.
        let tv = -x.j / s;
        if inside(tv) {
            let e = quartic(x, s, tv).a;
            (wd_lo, wd_hi) = (wd_lo.min(e), wd_hi.max(e));
        }
        // ẇ(t) = x.a + x.j·t + s·t²/2 = 0: w's turning points.
        let (mut w_lo, mut w_hi) = (a_end.v.min(b_end.v), a_end.v.max(b_end.v));
        let disc = x.j * x.j - 2.0 * s * x.a;
        if disc >= 0.0 {
            let r = sqrt(disc);
            for t in [(-x.j - r) / s, (-x.j + r) / s] {
                if inside(t) {
                    let e = quartic(x, s, t).v;
                    (w_lo, w_hi) = (w_lo.min(e), w_hi.max(e));
                }
            }
        }
        if !(w_lo >= 0.0) {
            return false;
        }
        let (lo, hi) = (self.sigma_at(a_end.p), self.sigma_at(b_end.p));
        let jj = (a_end.j.min(b_end.j), a_end.j.max(b_end.j));
        let left = self.work.get();
        if left == 0 {
            return false;
        }
        self.work.set(left - 1);
        if self.signed_stretch::<true>((w_lo, w_hi), (wd_lo, wd_hi), jj, lo.min(hi), lo.max(hi)) {
            return true;
        }
        if depth == 0 || lo >= 1.0 {
            return false;
        }
        let tm = 0.5 * (ta + tb);
        let m_end = quartic(x, s, tm);
        self.snap_holds(x, s, (ta, a_end), (tm, &m_end), depth - 1)
            && self.snap_holds(x, s, (tm, &m_end), (tb, b_end), depth - 1)
    }

    /// Whether the curve re-timed by `q` (from `σ0`; past `σ = 1` on the
    /// outgoing line) keeps every acceleration and jerk within the limits
    /// (design §5, "Stopping inside a blend"). On each of [`CHECKS`]
    /// sub-intervals of length `h`: `w ≤ W`, `|ẇ| ≤ Ẇ`, `|ẅ| ≤ J̈` (from the
    /// ends' values and the profile's peaks: a derivative moves at most at
    /// the next one's peak rate) and `σ` within the range `q` can reach;
    /// then `a = ẇ·g + (w²/2ε)·Δu·f''` and `j = ẅ·g + (3wẇ/2ε)·Δu·f'' +
    /// (w³/4ε²)·Δu·f'''` are bounded with the largest `|f''|`, `|f'''|` over
    /// that range. The line's own `a = ẇ·u2`, `j = ẅ·u2` are within these.
    fn holds(&self, q: &Segment) -> bool {
        let peak = |f: fn(&Quintic) -> f64| q.pieces().iter().map(f).fold(0.0f64, f64::max);
        let (v_top, a_top, j_top) = (
            peak(Quintic::max_abs_velocity),
            peak(Quintic::max_abs_acceleration),
            peak(Quintic::max_abs_jerk),
        );
        // The velocity w·g: |g| ≤ 1 in norm, |g_k| ≤ G_k per axis.
        if !self.speed_holds(v_top) {
            return false;
        }
        let total = q.duration();
        let h = total / CHECKS as f64;
        let mut a_end = q.at(0.0);
        for m in 1..=CHECKS {
            let b_end = q.at(if m == CHECKS { total } else { h * m as f64 });
            let w_top = (a_end.v.max(b_end.v) + 0.5 * a_top * h).min(v_top);
            let wd_top = (fabs(a_end.a).max(fabs(b_end.a)) + 0.5 * j_top * h).min(a_top);
            // q is v_top-Lipschitz: within v_top·h/2 of its ends' middle.
            let q_mid = 0.5 * (a_end.p + b_end.p);
            let lo = self.sigma_at(q_mid - 0.5 * v_top * h);
            let hi = self.sigma_at(q_mid + 0.5 * v_top * h);
            if !self.stretch(w_top, wd_top, j_top, lo, hi) {
                return false;
            }
            a_end = b_end;
        }
        true
    }
}

impl Room<'_> {
    /// Whether the curve re-timed by the 1-D stop `q` keeps the limits,
    /// bounded with signs ([`Room::signed_stretch`], design §5, "Stopping
    /// inside a blend": the signed check of the shaped re-timing): each of
    /// `q`'s pieces is cut so that a stretch advances `σ` by about
    /// `1/CUTS_PER_BLEND` ([`CUTS_MAX`] at most), and on each `ẅ` lies in
    /// its exact range (a quadratic: its ends and its vertex), `ẇ` within
    /// its ends' values widened by half the stretch times the largest
    /// `|ẅ|`, `w` likewise with the largest `|ẇ|`, and `σ` between its
    /// ends' (`q` monotone where `w ≥ 0`; else widened by half the stretch
    /// times the largest `|w|`, and the bound then takes `w`'s range with
    /// its sign). A stretch whose bound fails is halved up
    /// to [`SPLITS`] times, as the staged stop's ([`Room::split_holds`]),
    /// each bound spending one unit of work. Where it passes, the
    /// parameter's braking is credited for cancelling the curve's jerk
    /// before the blend's middle, which the unsigned check
    /// ([`Room::holds`]) is not.
    fn signed_holds(&self, pieces: &[Quintic], tail: bool) -> bool {
        let v_top = pieces
            .iter()
            .map(Quintic::max_abs_velocity)
            .fold(0.0f64, f64::max);
        if !self.speed_holds(v_top) {
            return false;
        }
        let dq = 2.0 * self.eps / CUTS_PER_BLEND;
        for piece in pieces {
            let dt = piece.duration;
            if !(dt >= 0.0) {
                return false;
            }
            if tail && self.sigma_at(piece.at_local(0.0).p) >= 1.0 {
                // `smooth`'s ramp out on the outgoing line (its `q` does not
                // turn back, so it stays there): the curve's terms vanish
                // and the bound is `|ẇ·g|`, `|ẅ·g|`, taken at the piece's
                // exact peaks (one bound, one unit of work), which a
                // stretch's widened ends may fail. The peaks are within
                // `BRAKE_PEAK_ROUND` of their values by their rounding.
                let left = self.work.get();
                if left == 0 {
                    return false;
                }
                self.work.set(left - 1);
                let at = piece.max_abs_acceleration() / (1.0 + BRAKE_PEAK_ROUND);
                let jt = piece.max_abs_jerk() / (1.0 + BRAKE_PEAK_ROUND);
                let vt = piece.max_abs_velocity();
                if !self.signed_stretch::<true>((0.0, vt), (-at, at), (-jt, jt), 1.0, 1.0) {
                    return false;
                }
                continue;
            }
            let mut t = 0.0;
            for cut in 1..=CUTS_MAX {
                let a_end = piece.at_local(t);
                let h = if cut == CUTS_MAX || self.sigma_at(a_end.p) >= 1.0 || !(a_end.v > 0.0) {
                    dt - t
                } else {
                    (dq / a_end.v).min(dt - t)
                };
                let t_b = if h >= dt - t { dt } else { t + h };
                if t_b > t && !self.quintic_holds(piece, t, t_b, SPLITS) {
                    return false;
                }
                if t_b >= dt {
                    break;
                }
                t = t_b;
            }
        }
        true
    }

    /// Whether the stretch `[ta, tb]` (local times) of `piece` keeps the
    /// limits ([`Room::signed_holds`]), halved `depth` times at most.
    fn quintic_holds(&self, piece: &Quintic, ta: f64, tb: f64, depth: u32) -> bool {
        let left = self.work.get();
        if left == 0 {
            return false;
        }
        self.work.set(left - 1);
        let [_, _, _, b3, b4, b5] = piece.coefficients;
        let jerk = |t: f64| 6.0 * b3 + t * (24.0 * b4 + t * (60.0 * b5));
        let (a, b) = (piece.at_local(ta), piece.at_local(tb));
        let (mut j_lo, mut j_hi) = (a.j.min(b.j), a.j.max(b.j));
        if b5 != 0.0 {
            // The vertex of the quadratic jerk: j' = 24·b4 + 120·b5·τ = 0.
            let t = -b4 / (5.0 * b5);
            if t > ta && t < tb {
                (j_lo, j_hi) = (j_lo.min(jerk(t)), j_hi.max(jerk(t)));
            }
        }
        let half = 0.5 * (tb - ta);
        let jt = fabs(j_lo).max(fabs(j_hi));
        let wd = (a.a.min(b.a) - half * jt, a.a.max(b.a) + half * jt);
        let at = fabs(wd.0).max(fabs(wd.1));
        let w = (a.v.min(b.v) - half * at, a.v.max(b.v) + half * at);
        let (mut q_lo, mut q_hi) = (a.p.min(b.p), a.p.max(b.p));
        if w.0 < 0.0 {
            let vt = fabs(w.0).max(fabs(w.1));
            (q_lo, q_hi) = (q_lo - half * vt, q_hi + half * vt);
        }
        let (lo, hi) = (self.sigma_at(q_lo), self.sigma_at(q_hi));
        if self.signed_stretch::<true>(w, wd, (j_lo, j_hi), lo, hi) {
            return true;
        }
        if depth == 0 || lo >= 1.0 {
            return false;
        }
        let tm = 0.5 * (ta + tb);
        self.quintic_holds(piece, ta, tm, depth - 1) && self.quintic_holds(piece, tm, tb, depth - 1)
    }
}

impl Brake {
    /// The quickest stop along the blend that holds path-local time `tau`
    /// (`None` outside blends, and where no re-timing passes the check,
    /// fits before the end of the outgoing line and beats finishing the
    /// blend: its rest plus the quickest stop from `s`). Bounded work:
    /// [`CRUISES`] × [`SHARES`] × (1 + [`JERK_HALVINGS`]) = 48 segment plans,
    /// each checked on [`CHECKS`] stretches (`Smooth`'s also with signs, at
    /// most [`SHAPED_WORK`] bounds); then the staged stop's [`RUNS`] (for
    /// `Smooth` [`SMOOTH_RUNS`], of constant-snap pieces, [`Order::Snap`])
    /// and their re-search, at most [`FIRST_WORK`] + [`RESEARCH_WORK`]
    /// stretch bounds, counted (each of `Smooth`'s finishes also at most
    /// 3 × [`TAIL_HALVINGS`] evaluations of its ramps' speed, one
    /// bisection for each of its three forms).
    pub(super) fn plan(
        path: &Path<'_>,
        tau: f64,
        limits: &StreamLimits,
        shape: Shape,
    ) -> Option<Brake> {
        let dim = path.dim();
        let n = path.len();
        let i = (1..n.saturating_sub(1)).find(|&i| {
            path.waypoint(i)
                .is_some_and(|w| w.blend_duration > 0.0 && tau >= w.t0 && tau < w.line_t0)
        })?;
        let w = path.waypoint(i)?;
        let prev = path.waypoint(i - 1)?;
        let blend = w.blend?;
        let (s, eps) = (w.speed, w.eps);
        if !(s > 0.0 && eps > 0.0) {
            return None;
        }
        let sigma0 = ((tau - w.t0) / w.blend_duration).clamp(0.0, 1.0);
        let (a, c, b) = (path.point(i - 1)?, path.point(i)?, path.point(i + 1)?);
        let mut corner = [0.0; MAX_STREAM_AXES];
        let (mut u1, mut u2) = ([0.0; MAX_STREAM_AXES], [0.0; MAX_STREAM_AXES]);
        let mut room = Room {
            limits,
            dim,
            du: [0.0; MAX_STREAM_AXES],
            g: [0.0; MAX_STREAM_AXES],
            d: 0.0,
            u1: [0.0; MAX_STREAM_AXES],
            du_signed: [0.0; MAX_STREAM_AXES],
            eps,
            blend,
            sigma0,
            work: Cell::new(SHAPED_WORK),
        };
        for k in 0..dim {
            let (pa, pc, pb) = (*a.get(k)?, *c.get(k)?, *b.get(k)?);
            let (x1, x2) = ((pc - pa) / prev.length, (pb - pc) / w.length);
            *corner.get_mut(k)? = pc;
            *u1.get_mut(k)? = x1;
            *u2.get_mut(k)? = x2;
            *room.du.get_mut(k)? = fabs(x2 - x1);
            *room.g.get_mut(k)? = fabs(x1).max(fabs(x2));
            *room.u1.get_mut(k)? = x1;
            *room.du_signed.get_mut(k)? = x2 - x1;
        }
        room.d = sqrt(room.du.iter().map(|x| x * x).sum::<f64>());
        // The curve left, in units of q, and the outgoing line's straight
        // part after it (to the next blend, or to the next way point).
        let on_blend = 2.0 * eps * (1.0 - sigma0);
        let line = w.line?;
        let straight = line.control_points().last().map_or(0.0, |c| c.p);
        let along = w.limits?;
        let start = State {
            p: 0.0,
            v: s,
            a: 0.0,
            j: 0.0,
        };
        // The profile under (a_w, j_w) after a cruise of `cruise` at s, if
        // it fits before the line's end (the segment from zero acceleration
        // plans a length beyond the stop as a cruise first, design §4).
        let profile = |cruise: f64, a_w: f64, j_w: f64| -> Option<Segment> {
            // The line's vmax, not s: `Sine` then starts within its usable
            // speed (design §3) and plans in closed form; the velocity of
            // the curve is checked with the profile's peak speed.
            let lim = Limits::new(along.max_velocity().max(s), a_w, j_w).ok()?;
            let (need, _) = stop_distance_from(&lim, shape, s, 0.0);
            let length = (cruise + need) * (1.0 + STOP_POINT_ULPS);
            if !(length <= on_blend + straight) {
                return None;
            }
            let q = plan_segment_from(&start, length, 0.0, &lim, shape).ok()?;
            (q.case() != Case::Reverses).then_some(q)
        };
        let mut best: Option<Segment> = None;
        for k in 0..CRUISES {
            let cruise = on_blend * k as f64 / CRUISES as f64;
            for share in SHARES {
                let a_w = share * along.max_acceleration();
                // Bisection on the jerk share: the largest that holds.
                let (mut lo, mut hi) = (0.0, 1.0);
                let mut found: Option<Segment> = None;
                for step in 0..=JERK_HALVINGS {
                    let x = if step == 0 { hi } else { 0.5 * (lo + hi) };
                    // The signed check only for `Smooth`: `sine` and
                    // `constant-jerk` take the staged stop below, quicker at
                    // every point measured (design §5).
                    let passes = |q: &Segment| {
                        room.holds(q)
                            || shape == Shape::Smooth && room.signed_holds(q.pieces(), false)
                    };
                    match profile(cruise, a_w, x * along.max_jerk()).filter(passes) {
                        Some(q) => {
                            found = Some(q);
                            lo = x;
                            if step == 0 {
                                break;
                            }
                        }
                        None => hi = x,
                    }
                }
                if let Some(q) = found {
                    if best.is_none_or(|b| q.duration() < b.duration()) {
                        best = Some(q);
                    }
                }
            }
        }
        let mut best = best.map(Timing::Shaped);
        // The staged stop (design §5): `sine` and `constant-jerk` with a
        // jerk that steps at every stage; `smooth`, whose promise is a
        // continuous jerk, with pieces of constant snap within its own
        // 1-D ramp's peak snap (`anystate::start_snap`, the snap its
        // start jerk is released with).
        let order = if shape == Shape::Smooth {
            Order::Snap(start_snap(along.max_acceleration(), along.max_jerk()))
        } else {
            Order::Jerk
        };
        {
            let t_ref = stop_distance_from(&along, Shape::ConstantJerk, s, 0.0).1;
            let room_len = on_blend + straight;
            if room.speed_holds(s) {
                room.work.set(FIRST_WORK);
                let list: &[Run] = match order {
                    Order::Jerk => &RUNS,
                    Order::Snap(_) => &SMOOTH_RUNS,
                };
                let runs = |best: &mut Option<Timing>, from: &Pieces, x: State| {
                    for run in list {
                        let dt = t_ref / run.parts;
                        let q = staged(
                            &room, order, from, x, &along, room_len, dt, run.fade, run.reach,
                        );
                        if let Some(q) = q {
                            if best.is_none_or(|b| q.total < b.duration()) {
                                *best = Some(Timing::Staged(q));
                            }
                        }
                    }
                };
                runs(&mut best, &Pieces::EMPTY, start);
                // The re-search (design §5, "The staged stop"): every run
                // again from the quickest staged stop's state part of the
                // way in, its pieces up to there kept. The greedy's first
                // choices stand; the later ones are made again from where
                // the arm will be, with the other runs' stage lengths.
                if let Some(Timing::Staged(first)) = best {
                    if let Some((prefix, x)) = first.cut(RESEARCH_AT * t_ref) {
                        room.work.set(RESEARCH_WORK);
                        runs(&mut best, &prefix, x);
                    }
                }
            }
        }
        let profile = best?;
        // The stop after the blend's end takes at least the blend's rest
        // and the quickest stop from s on the outgoing line.
        let later = (w.line_t0 - tau) + stop_distance_from(&along, shape, s, 0.0).1;
        if !(profile.duration() < later) {
            return None;
        }
        Some(Brake {
            dim,
            corner,
            u1,
            u2,
            eps,
            blend,
            sigma0,
            profile,
        })
    }

    /// Duration from the stop's start to rest.
    pub(super) fn duration(&self) -> f64 {
        self.profile.duration()
    }

    /// The state `t` after the stop's start, in the stream's `dim` axes: on
    /// the blend `x(σ)` with `σ = σ0 + q/(2ε)` and the chain rule
    /// (`w = q̇`), on the outgoing line `p1 + u2·(ε + q − 2ε(1 − σ0))`.
    pub(super) fn at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        let q = self.profile.at(t);
        let eps = self.eps;
        let on_blend = 2.0 * eps * (1.0 - self.sigma0);
        let outs = p
            .iter_mut()
            .zip(v.iter_mut())
            .zip(a.iter_mut())
            .zip(j.iter_mut())
            .take(self.dim);
        let dirs = self.corner.iter().zip(&self.u1).zip(&self.u2);
        if q.p < on_blend {
            let sigma = (self.sigma0 + q.p / (2.0 * eps)).clamp(0.0, 1.0);
            let [f0, f1, f2, f3] = self.blend.eval(sigma);
            // w²/(2ε), 3·w·ẇ/(2ε) and w³/(4ε²) through r = w/ε (no w² that
            // could overflow, as `Path::at`'s blend).
            let r = q.v / eps;
            let (ca, cc, cj) = (0.5 * q.v * r, 1.5 * q.a * r, 0.25 * q.v * r * r);
            for ((((op, ov), oa), oj), ((c, u1), u2)) in outs.zip(dirs) {
                let du = u2 - u1;
                let g = u1 + du * f1;
                *op = c + eps * u1 * (2.0 * sigma - 1.0) + 2.0 * eps * du * f0;
                *ov = q.v * g;
                *oa = q.a * g + ca * du * f2;
                *oj = q.j * g + cc * du * f2 + cj * du * f3;
            }
        } else {
            let along = eps + (q.p - on_blend);
            for ((((op, ov), oa), oj), ((c, _), u2)) in outs.zip(dirs) {
                *op = c + u2 * along;
                *ov = u2 * q.v;
                *oa = u2 * q.a;
                *oj = u2 * q.j;
            }
        }
    }

    /// Where the stop comes to rest, into `out` (`dim` numbers): its state
    /// at its end, exactly as [`Brake::at`] gives it.
    pub(super) fn rest_point(&self, out: &mut [f64]) {
        let mut scratch = [[0.0; MAX_STREAM_AXES]; 3];
        let [v, a, j] = &mut scratch;
        self.at(self.duration(), out, v, a, j);
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod cut_tests {
    use super::*;

    /// A staged stop of three pieces from `(0, 50, 0)`: braking at jerk
    /// −1000 for 0.1 s, holding, then at +1000 to rest.
    fn three_pieces() -> Staged {
        let mut pieces = Pieces::EMPTY;
        let x = State {
            p: 0.0,
            v: 50.0,
            a: 0.0,
            j: -1000.0,
        };
        let y = pieces.push(x, 0.1).unwrap();
        let y = pieces.push(State { j: 0.0, ..y }, 0.2).unwrap();
        let end = pieces.push(State { j: 1000.0, ..y }, 0.1).unwrap();
        Staged {
            pieces,
            tail: None,
            total: pieces.duration(),
            rest: end.p,
        }
    }

    /// The re-search's start (design §5, "The staged stop"): the pieces
    /// before `t`, the one running at `t` cut there, end where the stop is
    /// at `t`, in exactly `t`; past rest there is nothing to cut.
    #[test]
    fn a_cut_ends_where_the_stop_is_at_that_instant() {
        let q = three_pieces();
        for t in [0.0, 0.05, 0.1, 0.17, 0.31, 0.399] {
            let (prefix, x) = q.cut(t).unwrap();
            let at = q.at(t);
            for (u, v) in [(x.p, at.p), (x.v, at.v), (x.a, at.a)] {
                assert!(
                    (u - v).abs() <= 1e-12 * (1.0 + v.abs()),
                    "t {t}: {u} vs {v}"
                );
            }
            assert!((prefix.duration() - t).abs() <= 1e-15, "t {t}");
            // The piece running at `t` is the last of the prefix.
            let last = prefix.iter().last().map(|(y, _)| y.j);
            let running = if t < 0.1 {
                -1000.0
            } else if t < 0.3 {
                0.0
            } else {
                1000.0
            };
            assert_eq!(last, Some(running), "t {t}");
        }
        assert!(q.cut(q.total).is_none());
        assert!(q.cut(1.0).is_none());
    }

    /// `smooth`'s pieces (design §5, "The staged stop", `smooth`): a piece
    /// of constant snap is the exact integral of its `ẅ` (its state at `t`
    /// matches a fine numerical integration), one of snap 0 is the cubic
    /// bit for bit, and the template ramp from `−D` to 0 over `T` from `w =
    /// D·T/2` ends at rest with zero jerk, its snap peak `6·D/T²`.
    #[test]
    fn snap_pieces_and_the_ramp_out_are_exact() {
        let x = State {
            p: 1.0,
            v: 50.0,
            a: -200.0,
            j: -3000.0,
        };
        for t in [0.0, 0.013, 0.05] {
            assert_eq!(quartic(&x, 0.0, t), cubic(&x, t));
        }
        let (s, t) = (40_000.0, 0.05);
        let n = 200_000;
        let h = t / n as f64;
        let mut z = x;
        for i in 0..n {
            // Midpoint in ẅ: exact for the linear jerk; the rest by sums.
            let jm = x.j + s * (i as f64 + 0.5) * h;
            let a0 = z.a;
            z.a += jm * h;
            let v0 = z.v;
            z.v += 0.5 * (a0 + z.a) * h;
            z.p += 0.5 * (v0 + z.v) * h;
        }
        let e = quartic(&x, s, t);
        assert!((e.j - (x.j + s * t)).abs() < 1e-9);
        assert!((e.a - z.a).abs() < 1e-6, "{} {}", e.a, z.a);
        assert!((e.v - z.v).abs() < 1e-6, "{} {}", e.v, z.v);
        assert!((e.p - z.p).abs() < 1e-6, "{} {}", e.p, z.p);
        let (d, tr) = (300.0, 0.04);
        let ramp = template_ramp(2.0, 0.5 * d * tr, -d, 0.0, tr);
        let end = ramp.at_local(tr);
        assert!(
            end.v.abs() < 1e-12 && end.a.abs() < 1e-9 && end.j.abs() < 1e-6,
            "{end:?}"
        );
        assert_eq!(ramp.at_local(0.0).j, 0.0);
        let snap0 = 24.0 * ramp.coefficients[4];
        assert!((snap0 - 6.0 * d / (tr * tr)).abs() < 1e-6 * snap0);
    }
}
