//! The take-over's stop first (design §11): where the line rule of
//! [`Stream::new_moving`] cannot apply — an acceleration across the
//! velocity, or a braking start whose quickest stop along the line turns
//! back — the stream first brings the arm to rest with the core's
//! synchronised quickest stop from (v, a) (`plan_motion`, velocity control
//! with a zero target, `Sync::Time`; design §10), and the path starts at
//! rest where that stop ends. Under norm limits the stop is planned in the
//! start's frame with per-axis shares of the norms, and its velocity norm
//! is proven within `vmax` by [`certify`] before it is used; where the
//! synchronised stop is not proven, [`plan_in_frame`] tries other jerk
//! splits and `Sync::None`, and where none is proven throughout (a start
//! outside the velocity limit's reach) it plays the brake proven back
//! inside soonest (design §11).

use super::config::{normalised, write_quaternion, StreamLimits};
use super::{Stream, StreamBuffers, MAX_STREAM_AXES};
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target};
use crate::orientation::AngularState;
use crate::path::AxisLimits;
use crate::tolerance::{COLLINEAR_TOLERANCE, LIMIT_RELATIVE};

/// Per-axis limits `X_k` whose squares sum to `X²` (so every axis within
/// its own keeps the norm within `X`), each at least `|x_k|`, the axis's
/// own need from the start: `X_k² = x_k² + (X² − |x|²)/n`, the spare of the
/// norm shared equally. Where the needs exceed the norm (`|x| > X`: only
/// the velocity's peak bounds, which are conservative, can) they are
/// scaled down to `X·|x_k|/|x|`. An axis that does not need any
/// (`x_k = 0` and `still`: it never moves) takes `X` (it adds nothing to
/// the norm). `None` where a moving axis is left with no room (`|x| = X`
/// exactly with that axis's `x_k = 0`).
fn share(x: &[f64], total: f64, still: &[bool], out: &mut [f64]) -> Option<()> {
    let n = x.len() as f64;
    let used = x.iter().map(|y| (y / total) * (y / total)).sum::<f64>();
    let spare = (1.0 - used).max(0.0) / n;
    let shrink = libm::sqrt(used.max(1.0));
    for ((o, y), s) in out.iter_mut().zip(x).zip(still) {
        let w = libm::sqrt((y / total) * (y / total) + spare) / shrink;
        *o = if *s { total } else { total * w };
        if !(*o > 0.0) {
            return None;
        }
    }
    Some(())
}

/// The per-axis limits of the take-over's stop under norm limits `lim`
/// from `(v, a)` (design §11), with axis `k`'s jerk `jk[k]` (the squares of
/// `jk` sum to `jmax²`), into `out = [v, a, j]`:
/// - jerk: `jk` (the stop starts from zero jerk);
/// - acceleration: [`share`] of `amax` around `|a_k|`, so the start is
///   inside and an axis's stop (which never needs more than its start
///   acceleration or its limit) keeps `|a| ≤ amax`;
/// - velocity: [`share`] of `vmax` around each axis's peak: `|v_k|` plus
///   `a_k²/jk` where `a_k` speeds the axis up (bringing `a_k` to zero
///   adds at most that: `a²/2j` with constant jerk, up to `a²/j` with the
///   slower sine and smooth ramps), and the overshoot `a_k²/jk` where
///   it brakes (the axis may turn back by up to that). Where these peaks
///   do not fit in `vmax` together the shares are scaled down; the
///   velocity norm is then proven by [`certify`], not by the shares.
///
/// Errors: a moving axis left with no room (`|a| = amax` exactly with an
/// axis at zero acceleration): the axis is named
/// ([`Error::OutOfDomainAt`]).
fn norm_split(
    lim: &Limits,
    v: &[f64],
    a: &[f64],
    jk: &[f64],
    out: &mut [[f64; MAX_STREAM_AXES]; 3],
) -> Result<(), Error> {
    let n = v.len();
    let mut still = [false; MAX_STREAM_AXES];
    let mut peak = [0.0; MAX_STREAM_AXES];
    for (k, ((vk, ak), jk)) in v.iter().zip(a).zip(jk).enumerate() {
        let over = ak * ak / jk;
        let p = if vk * ak >= 0.0 {
            libm::fabs(*vk) + over
        } else {
            libm::fabs(*vk).max(over)
        };
        if let (Some(s), Some(o)) = (still.get_mut(k), peak.get_mut(k)) {
            *s = *vk == 0.0 && *ak == 0.0;
            *o = p;
        }
    }
    let still = still.get(..n).unwrap_or(&[]);
    let [ov, oa, oj] = out;
    ov.iter_mut().take(n).for_each(|x| *x = 0.0);
    oj.iter_mut().zip(jk).for_each(|(o, x)| *o = *x);
    let first_moving = |x: &[f64]| {
        x.iter()
            .zip(still)
            .enumerate()
            .find(|(_, (_, s))| !**s)
            .map_or((0, 0.0), |(i, (x, _))| (i, *x))
    };
    share(
        a,
        lim.max_acceleration(),
        still,
        oa.get_mut(..n).unwrap_or(&mut []),
    )
    .ok_or_else(|| {
        let (index, value) = first_moving(a);
        Error::OutOfDomainAt {
            field: Field::StartAcceleration,
            index,
            value,
        }
    })?;
    share(
        peak.get(..n).unwrap_or(&[]),
        lim.max_velocity(),
        still,
        ov.get_mut(..n).unwrap_or(&mut []),
    )
    .ok_or_else(|| {
        let (index, value) = first_moving(v);
        Error::OutOfDomainAt {
            field: Field::StartVelocity,
            index,
            value,
        }
    })?;
    Ok(())
}

/// An orthonormal frame of at most two unit vectors (`dim` numbers each)
/// spanning the start velocity and acceleration: `e[0]` along `v` (along
/// `a` if `v` is zero), `e[1]` along what is left of `a` across it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Frame {
    e: [[f64; MAX_STREAM_AXES]; 2],
    /// How many of `e` span the start (1 or 2).
    m: usize,
}

impl Frame {
    /// The frame of `(v, a)`; `None` when both are zero.
    fn of(v: &[f64], a: &[f64]) -> Option<Frame> {
        let mut e = [[0.0; MAX_STREAM_AXES]; 2];
        let lead = if v.iter().any(|x| *x != 0.0) { v } else { a };
        let e0 = unit(lead)?;
        let along = dot(a, &e0);
        let mut rest = [0.0; MAX_STREAM_AXES];
        for ((o, x), u) in rest.iter_mut().zip(a).zip(&e0) {
            *o = x - along * u;
        }
        // What is left across is round-off of `a` when `a` lies along
        // `e[0]` (the collinear test of a corner, design §5).
        let size = a.iter().fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
        let across = rest
            .iter()
            .any(|x| libm::fabs(*x) > COLLINEAR_TOLERANCE * size);
        e[0] = e0;
        let m = match unit(rest.get(..a.len()).unwrap_or(&[])).filter(|_| across) {
            Some(e1) => {
                e[1] = e1;
                2
            }
            None => 1,
        };
        Some(Frame { e, m })
    }

    /// Coordinates of `x` in the frame (`m` numbers).
    fn coordinates(&self, x: &[f64]) -> [f64; 2] {
        [dot(x, &self.e[0]), dot(x, &self.e[1])]
    }
}

fn dot(x: &[f64], u: &[f64]) -> f64 {
    x.iter().zip(u).map(|(x, u)| x * u).sum::<f64>()
}

/// `x / |x|` (scaled first); `None` for a zero vector.
fn unit(x: &[f64]) -> Option<[f64; MAX_STREAM_AXES]> {
    let m = x.iter().fold(0.0f64, |m, y| m.max(libm::fabs(*y)));
    if !(m > 0.0) {
        return None;
    }
    let root = libm::sqrt(x.iter().map(|y| (y / m) * (y / m)).sum::<f64>());
    let mut u = [0.0; MAX_STREAM_AXES];
    for (o, y) in u.iter_mut().zip(x) {
        *o = (y / m) / root;
    }
    Some(u)
}

/// A take-over's stop first: the motion, in the stream's axes or (norm
/// limits) in the start's [`Frame`] from `p0`.
///
/// `N` is its motion's storage in axes: a rotating take-over's angular
/// brake ([`Spin`]) holds its frame's two axes only (`Lead<2>`, design
/// §11), the stream's translation the stream's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Lead<const N: usize = MAX_STREAM_AXES> {
    motion: Motion<N>,
    frame: Option<Frame>,
    p0: [f64; MAX_STREAM_AXES],
    /// What is proven of its velocity norm (norm limits only: per-axis
    /// limits are kept by `plan_motion` itself, axis by axis).
    proof: Option<TakeOverProof>,
}

impl<const N: usize> Lead<N> {
    /// Duration of the stop.
    pub(super) fn duration(&self) -> f64 {
        self.motion.duration()
    }

    /// The state at `t` in the stream's `dim` axes.
    pub(super) fn at(
        &self,
        t: f64,
        dim: usize,
        p: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        j: &mut [f64],
    ) {
        let Some(f) = &self.frame else {
            self.motion.at(t, p, v, a, j);
            return;
        };
        let q = [self.motion.axis_at(0, t), self.motion.axis_at(1, t)];
        for k in 0..dim {
            let mut x = [self.p0.get(k).copied().unwrap_or(0.0), 0.0, 0.0, 0.0];
            for (e, s) in f.e.iter().zip(q).take(f.m) {
                let ek = e.get(k).copied().unwrap_or(0.0);
                if let Some(s) = s {
                    for (o, y) in x.iter_mut().zip([s.p, s.v, s.a, s.j]) {
                        *o += ek * y;
                    }
                }
            }
            for (out, y) in [&mut *p, &mut *v, &mut *a, &mut *j].into_iter().zip(x) {
                if let Some(o) = out.get_mut(k) {
                    *o = y;
                }
            }
        }
    }
}

/// Axis 0's share of `jmax²` in the start's frame (axis 1 takes the rest),
/// in the order [`plan_in_frame`] tries them: the equal split first (the
/// stop planned before the certificate, kept wherever it is proven), then
/// more jerk along the velocity (to end a speeding-up sooner), then more
/// across it (to end the acceleration across sooner).
const JERK_SHARES: [f64; 5] = [0.5, 0.75, 0.9, 0.25, 0.1];

/// The synchronisations [`plan_in_frame`] tries for each jerk share:
/// `Time` (every axis at rest at once, design §10), then `None` (each axis
/// its own quickest stop: the along axis is not stretched to the across
/// one's duration, so it brakes sooner).
const SYNCS: [Sync; 2] = [Sync::Time, Sync::None];

/// The uniform intervals [`certify`] starts from.
const CERTIFY_START: usize = 64;

/// The most intervals [`certify`] examines for one stop (bounded work).
const CERTIFY_BUDGET: usize = 8192;

/// The most halvings of one of [`certify`]'s start intervals: `T/64/2²⁴`
/// is far below any tick.
const CERTIFY_DEPTH: usize = 24;

/// The most halvings of an interval both of whose sampled ends exceed
/// `vmax` (a brake's overshoot, design §11): at `h = T/64/2⁴` the reported
/// peak is within `|a|·h + jmax·h²/2` of the true one, and a stop over the
/// limit throughout would take `64·(2⁵ − 1)` intervals, a quarter of
/// [`CERTIFY_BUDGET`].
const CERTIFY_PEAK_DEPTH: usize = 4;

/// The velocity and acceleration of the frame's `m ≤ 2` axes at `t`.
fn frame_state(motion: &Motion, m: usize, t: f64) -> ([f64; 2], [f64; 2]) {
    let (mut v, mut a) = ([0.0; 2], [0.0; 2]);
    for (k, (vk, ak)) in v.iter_mut().zip(a.iter_mut()).enumerate().take(m) {
        if let Some(s) = motion.axis_at(k, t) {
            *vk = s.v;
            *ak = s.a;
        }
    }
    (v, a)
}

fn norm2(x: [f64; 2]) -> f64 {
    libm::hypot(x[0], x[1])
}

/// What is proven of the velocity norm of a take-over's stop first under
/// norm limits (design §11; [`Stream::take_over_proof`]): within `vmax`
/// (to [`LIMIT_RELATIVE`]) from `t_in` on (to the stop's end, and on the
/// path after it), and at most `peak` over the whole stop. `t_in = 0` and
/// `peak ≤ vmax·(1 + LIMIT_RELATIVE)`: proven throughout; `t_in > 0`: a
/// start outside the velocity limit's reach, braked back inside (the
/// stop's `|a|` and `|j|` keep their limits throughout either way). Times
/// are the stream's, from its first set-point (tick 0).
///
/// ```
/// use jerkplan::stream::{ArrayBuffers, Stream, StreamLimits};
/// use jerkplan::{Limits, Shape};
/// // At |v| = vmax = 0.1 with 4 across it: |v| grows at once.
/// let lim = StreamLimits::Norm(Limits::new(0.1, 5.0, 50.0).unwrap());
/// let s = Stream::new_moving(
///     ArrayBuffers::<2, 8>::new(), lim, 0.001, Shape::ConstantJerk, 0.05,
///     &[0.0, 0.0], &[0.1, 0.0], &[0.0, 4.0],
/// ).unwrap();
/// let proof = s.take_over_proof().unwrap();
/// assert!(proof.t_in > 0.15 && proof.t_in < 0.16); // back within vmax
/// assert!(proof.peak > 0.17 && proof.peak < 0.18); // |v| at most this before
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TakeOverProof {
    /// Time (s, from the stream's tick 0) from which the velocity norm is
    /// proven within `vmax`; 0 where it is proven throughout.
    pub t_in: f64,
    /// A proven bound on the velocity norm over the whole stop (the peak
    /// `|v|` before `t_in`).
    pub peak: f64,
}

impl TakeOverProof {
    /// Whether the velocity norm is proven within `vmax` throughout.
    fn throughout(&self) -> bool {
        self.t_in == 0.0
    }
}

/// What [`certify`] proves of the velocity norm of a stop in the frame
/// (`m` axes, jerk norm within `jmax`: each axis within its share), for
/// all `t` in `[0, T]`, not only at samples (design §11). On
/// `[t₀, t₀ + h]`, `v(t₀ + s) = v(t₀) + a(t₀)·s + ∫₀ˢ (s − u)·j(t₀ + u) du`,
/// so `|v(t₀ + s)| ≤ max(|v(t₀)|, |v(t₀) + a(t₀)·h|) + jmax·h²/2` (the
/// norm of an affine function is convex: its largest value on the interval
/// is at an end), and the same backwards from `t₀ + h`; the smaller bound
/// holds. An interval whose bound exceeds `vmax` is halved, up to
/// [`CERTIFY_DEPTH`] times; one whose sampled ends both exceed `vmax` only
/// down to [`CERTIFY_PEAK_DEPTH`] (it is over the limit; the halving only
/// tightens `peak`). The intervals left unproven give `t_in` (the end of the
/// last) and `peak` (their largest bound). `None` where the budget of
/// [`CERTIFY_BUDGET`] intervals runs out (nothing is proven).
fn certify(motion: &Motion, m: usize, vmax: f64, jmax: f64) -> Option<TakeOverProof> {
    let t_end = motion.duration();
    let bound = vmax * (1.0 + LIMIT_RELATIVE);
    let jerk = jmax * (1.0 + LIMIT_RELATIVE);
    let mut budget = CERTIFY_BUDGET;
    let mut proof = TakeOverProof {
        t_in: 0.0,
        peak: 0.0,
    };
    // Depth-first halving: each level leaves at most one sibling waiting.
    let mut stack = [(0.0f64, 0.0f64, 0usize); CERTIFY_DEPTH + 2];
    for i in 0..CERTIFY_START {
        let t0 = t_end * (i as f64 / CERTIFY_START as f64);
        let t1 = if i + 1 == CERTIFY_START {
            t_end
        } else {
            t_end * ((i + 1) as f64 / CERTIFY_START as f64)
        };
        let mut top = 1;
        if let Some(s) = stack.first_mut() {
            *s = (t0, t1, 0);
        }
        while top > 0 {
            top -= 1;
            let &(t0, t1, depth) = stack.get(top)?;
            budget = budget.checked_sub(1)?;
            let ((v0, a0), (v1, a1)) = (frame_state(motion, m, t0), frame_state(motion, m, t1));
            let h = t1 - t0;
            let ahead = norm2(v0).max(norm2([v0[0] + a0[0] * h, v0[1] + a0[1] * h]));
            let back = norm2(v1).max(norm2([v1[0] - a1[0] * h, v1[1] - a1[1] * h]));
            let here = ahead.min(back) + 0.5 * jerk * h * h;
            proof.peak = proof.peak.max(here.min(bound));
            if here <= bound {
                continue;
            }
            let over = norm2(v0) > bound && norm2(v1) > bound;
            if depth >= CERTIFY_DEPTH || (over && depth >= CERTIFY_PEAK_DEPTH) {
                proof.t_in = proof.t_in.max(t1);
                proof.peak = proof.peak.max(here);
                continue;
            }
            let mid = 0.5 * (t0 + t1);
            match stack.get_mut(top..top + 2) {
                Some([right, left]) => {
                    *right = (mid, t1, depth + 1);
                    *left = (t0, mid, depth + 1);
                }
                _ => return None,
            }
            top += 2;
        }
    }
    Some(proof)
}

/// The stop from `(v, a)` under norm limits `l`, planned in the start's
/// frame `f` (design §11): for each jerk split of [`JERK_SHARES`] and each
/// of [`SYNCS`], `plan_motion` under the per-axis limits of
/// [`norm_split`]; the first whose velocity norm [`certify`] proves within
/// `vmax` throughout is the stop (the jerk and acceleration norms hold by
/// the split itself). A one-axis frame takes the limits whole: the 1-D
/// quickest stop, within them by the core's own promise.
///
/// Where none is proven throughout (a start at or near `vmax` with so
/// strong an acceleration across it that `|v|` grows at once whatever the
/// jerk does: outside the velocity limit's reach), the stop is the brake
/// back inside: of the candidates [`certify`] bounds, the one proven
/// within `vmax` from the earliest `t_in` (the quickest back inside; the
/// lower `peak` on a tie). Its [`TakeOverProof`] says what is promised: `|a|` and
/// `|j|` within their limits throughout, `|v| ≤ vmax` from `t_in` on,
/// `|v| ≤ peak` before.
///
/// Errors: no candidate is planned and bounded (the split's own error,
/// or every certificate's budget spent): the first error, or
/// [`Error::OutOfDomainAt`] naming the start's first moving axis, field
/// `StartVelocity`.
fn plan_in_frame(
    l: &Limits,
    shape: crate::shape::Shape,
    f: &Frame,
    v: &[f64],
    a: &[f64],
) -> Result<(Motion, TakeOverProof), Error> {
    let m = f.m;
    let (fv, fa) = (f.coordinates(v), f.coordinates(a));
    let (fv, fa) = (fv.get(..m).unwrap_or(&[]), fa.get(..m).unwrap_or(&[]));
    let zero = [0.0; MAX_STREAM_AXES];
    let target = Target::Velocity {
        v2: zero.get(..m).unwrap_or(&[]),
    };
    let origin = zero.get(..m).unwrap_or(&[]);
    // The start's first moving axis, named when no stop is proven.
    let refused = || {
        let (index, value) = v
            .iter()
            .enumerate()
            .find(|(_, x)| **x != 0.0)
            .map_or((0, 0.0), |(i, x)| (i, *x));
        Error::OutOfDomainAt {
            field: Field::StartVelocity,
            index,
            value,
        }
    };
    let shares: &[f64] = if m == 1 { &[1.0] } else { &JERK_SHARES };
    // A candidate's own error is kept (the first one) and the next tried;
    // once one is planned, no bound at all is the refusal.
    let mut first: Option<Error> = None;
    let mut planned_one = false;
    // The quickest brake back inside so far, where none is proven
    // throughout.
    let mut brake: Option<(Motion, TakeOverProof)> = None;
    for share0 in shares {
        let jk = [
            l.max_jerk() * libm::sqrt(*share0),
            l.max_jerk() * libm::sqrt(1.0 - share0),
        ];
        let mut split = [[0.0; MAX_STREAM_AXES]; 3];
        let planned = norm_split(l, fv, fa, jk.get(..m).unwrap_or(&[]), &mut split)
            // The peaks leave no room.
            .map_err(|_| refused())
            .and_then(|()| {
                let [sv, sa, sj] = &split;
                AxisLimits::new(
                    sv.get(..m).unwrap_or(&[]),
                    sa.get(..m).unwrap_or(&[]),
                    sj.get(..m).unwrap_or(&[]),
                )
            });
        let axis = match planned {
            Ok(axis) => axis,
            Err(e) => {
                first.get_or_insert(e);
                continue;
            }
        };
        let lim = MotionLimits::PerAxis(axis);
        for sync in SYNCS {
            let options = MotionOptions {
                shape,
                sync,
                duration: None,
            };
            let motion = match plan_motion(origin, fv, fa, &target, &lim, options) {
                Ok(motion) => motion,
                Err(e) => {
                    first.get_or_insert(e);
                    continue;
                }
            };
            if m == 1 {
                return Ok((motion, line_proof(&motion, l, fv, fa)));
            }
            planned_one = true;
            let Some(proof) = certify(&motion, m, l.max_velocity(), l.max_jerk()) else {
                continue;
            };
            if proof.throughout() {
                return Ok((motion, proof));
            }
            let quicker = brake
                .as_ref()
                .is_none_or(|(_, b)| (proof.t_in, proof.peak) < (b.t_in, b.peak));
            if quicker {
                brake = Some((motion, proof));
            }
        }
    }
    brake.ok_or(match first {
        Some(e) if !planned_one => e,
        _ => refused(),
    })
}

/// What is proven of a one-axis frame's stop (the 1-D quickest stop from
/// `(v, a)`, `v` and `a` one number each): from a start within the limits
/// the core's own promise, `|v| ≤ vmax` throughout (`peak` = vmax, a
/// bound); from a start outside them (braked inside first by the segment
/// planner, design §8) what [`certify`] proves, or, where its budget runs
/// out, nothing before the stop's end at rest (`t_in` = its duration,
/// `peak` infinite).
fn line_proof(motion: &Motion, l: &Limits, v: &[f64], a: &[f64]) -> TakeOverProof {
    let inside = v.iter().all(|x| libm::fabs(*x) <= l.max_velocity())
        && a.iter().all(|x| libm::fabs(*x) <= l.max_acceleration());
    if inside {
        return TakeOverProof {
            t_in: 0.0,
            peak: l.max_velocity(),
        };
    }
    certify(motion, 1, l.max_velocity(), l.max_jerk()).unwrap_or(TakeOverProof {
        t_in: motion.duration(),
        peak: f64::INFINITY,
    })
}

/// The synchronised quickest stop of `dim = p0.len()` axes from
/// `(p0, v, a)` under the stream's limits: per axis as they are; norm
/// limits (which no rotation changes) in the start's [`Frame`], at most
/// two axes, by [`plan_in_frame`] (the first stop whose velocity norm is
/// proven: not always the synchronised one). `None` at rest.
pub(super) fn plan_stop_first(
    limits: &StreamLimits,
    shape: crate::shape::Shape,
    p0: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<Option<Lead>, Error> {
    let n = p0.len();
    let mut start = [0.0; MAX_STREAM_AXES];
    for (o, x) in start.iter_mut().zip(p0) {
        *o = *x;
    }
    let zero = [0.0; MAX_STREAM_AXES];
    let options = MotionOptions {
        shape,
        sync: Sync::Time,
        duration: None,
    };
    let (motion, frame, proof) = match limits {
        StreamLimits::Norm(l) => {
            let Some(f) = Frame::of(v, a) else {
                return Ok(None);
            };
            let (motion, proof) = plan_in_frame(l, shape, &f, v, a)?;
            (motion, Some(f), Some(proof))
        }
        StreamLimits::PerAxis {
            v: lv,
            a: la,
            j: lj,
            n: m,
        } => {
            let m = (*m).min(MAX_STREAM_AXES);
            let axis = AxisLimits::new(
                lv.get(..m).unwrap_or(&[]),
                la.get(..m).unwrap_or(&[]),
                lj.get(..m).unwrap_or(&[]),
            )?;
            let target = Target::Velocity {
                v2: zero.get(..n).unwrap_or(&[]),
            };
            let lim = MotionLimits::PerAxis(axis);
            (plan_motion(p0, v, a, &target, &lim, options)?, None, None)
        }
    };
    Ok(Some(Lead {
        motion,
        frame,
        p0: start,
        proof,
    }))
}

/// Knots of a [`Spin`]'s orientation, evenly spaced over its brake.
const SPIN_KNOTS: usize = 32;

/// Magnus steps between two of a [`Spin`]'s knots (and at most from a knot
/// to any instant before the next).
const SPIN_STEPS: usize = 8;

/// A take-over's brake of a rotating arm (design §11, "A rotating arm"):
/// the angular velocity `ω(t)` (world frame) brought to rest from
/// `(ω₀, α₀)` by the stop first of a translation ([`plan_stop_first`]
/// under the angular limits as norm limits, `ω` in the place of `v`:
/// `|ω|` proven within its limit by the same certificate, `|dω|`, `|ddω|`
/// by the same split), and the orientation it turns through, `q̇ = ½·ω ⊗ q`
/// from `q₀`, by fourth-order Magnus steps: [`SPIN_KNOTS`] knots stored
/// (the last is the rest orientation), any instant integrated from the
/// knot before it in at most [`SPIN_STEPS`] steps (bounded work).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Spin {
    /// Under norm limits (the angular limits) the brake is planned in its
    /// start's frame of at most two axes ([`plan_in_frame`]): held in two
    /// axes of storage, not the stream's sixteen (23.7 kB less by
    /// `size_of`), evaluated bit for bit as planned ([`Motion::narrowed`]).
    omega: Lead<2>,
    knots: [[f64; 4]; SPIN_KNOTS + 1],
}

impl Spin {
    /// The brake from orientation `q0` (normalised) with angular velocity
    /// `w` and acceleration `dw`; `None` when both are zero.
    pub(super) fn plan(
        q0: &[f64; 4],
        w: &[f64; 3],
        dw: &[f64; 3],
        limits: &Limits,
        shape: crate::shape::Shape,
    ) -> Result<Option<Spin>, Error> {
        for (x, field) in [
            (w, Field::StartAngularVelocity),
            (dw, Field::StartAngularAcceleration),
        ] {
            if let Some(&value) = x.iter().find(|y| !y.is_finite()) {
                return Err(Error::NotFinite { field, value });
            }
        }
        let lim = StreamLimits::Norm(*limits);
        let Some(omega) = plan_stop_first(&lim, shape, &[0.0; 3], w, dw).map_err(|e| match e {
            // Named as the angular start, not the translation's.
            Error::OutOfDomainAt {
                field: Field::StartVelocity,
                index,
                value,
            } => Error::OutOfDomainAt {
                field: Field::StartAngularVelocity,
                index,
                value,
            },
            Error::OutOfDomainAt {
                field: Field::StartAcceleration,
                index,
                value,
            } => Error::OutOfDomainAt {
                field: Field::StartAngularAcceleration,
                index,
                value,
            },
            other => other,
        })?
        else {
            return Ok(None);
        };
        // Norm limits: a frame of at most two axes, so the narrowing always
        // holds; a motion it could not hold would be refused, not cut.
        let omega = Lead {
            motion: omega.motion.narrowed::<2>().ok_or(Error::OutOfRange)?,
            frame: omega.frame,
            p0: omega.p0,
            proof: omega.proof,
        };
        let mut spin = Spin {
            omega,
            knots: [*q0; SPIN_KNOTS + 1],
        };
        let h = spin.duration() / SPIN_KNOTS as f64;
        for k in 0..SPIN_KNOTS {
            let q = spin.knots.get(k).copied().unwrap_or(*q0);
            let next = spin.integrate(q, k as f64 * h, h);
            if let Some(slot) = spin.knots.get_mut(k + 1) {
                *slot = next;
            }
        }
        Ok(Some(spin))
    }

    /// Duration of the brake.
    pub(super) fn duration(&self) -> f64 {
        self.omega.duration()
    }

    /// Angular velocity, acceleration and jerk at `t` (clamped to the
    /// brake: at rest after it).
    fn omega_at(&self, t: f64) -> [[f64; 3]; 3] {
        let mut x = [[0.0; MAX_STREAM_AXES]; 4];
        let [p, v, a, j] = &mut x;
        self.omega.at(t, 3, p, v, a, j);
        let three = |y: &[f64; MAX_STREAM_AXES]| [y[0], y[1], y[2]];
        [three(v), three(a), three(j)]
    }

    /// `q` at `t0` carried to `t0 + span` by [`SPIN_STEPS`] Magnus steps
    /// of the fourth order (two Gauss points, one commutator:
    /// `Ω = h/2·(ω₁ + ω₂) − √3/12·h²·(ω₁ × ω₂)`, `q ← exp(Ω/2) ⊗ q`,
    /// renormalised): the quaternion stays unit, and about a fixed axis
    /// (`ω₁ × ω₂ = 0`) each step is the rotation by the Gauss quadrature of
    /// the angle.
    fn integrate(&self, mut q: [f64; 4], t0: f64, span: f64) -> [f64; 4] {
        let h = span / SPIN_STEPS as f64;
        let c = libm::sqrt(3.0) / 6.0;
        for i in 0..SPIN_STEPS {
            let t = t0 + i as f64 * h;
            let [w1, _, _] = self.omega_at(t + (0.5 - c) * h);
            let [w2, _, _] = self.omega_at(t + (0.5 + c) * h);
            let cross = [
                w1[1] * w2[2] - w1[2] * w2[1],
                w1[2] * w2[0] - w1[0] * w2[2],
                w1[0] * w2[1] - w1[1] * w2[0],
            ];
            let k = 0.5 * c * h * h;
            let om: [f64; 3] = core::array::from_fn(|d| 0.5 * h * (w1[d] + w2[d]) - k * cross[d]);
            let angle = libm::sqrt(om[0] * om[0] + om[1] * om[1] + om[2] * om[2]);
            if !(angle > 0.0) {
                continue;
            }
            let s = libm::sin(0.5 * angle) / angle;
            let r = [libm::cos(0.5 * angle), s * om[0], s * om[1], s * om[2]];
            q = normalised(&crate::orientation::multiply(&r, &q));
        }
        q
    }

    /// The orientation, angular velocity, acceleration and jerk `t` after
    /// the take-over's tick 0 (at rest in [`Spin::end`] from the brake's
    /// end on).
    pub(super) fn at(&self, t: f64) -> AngularState {
        let duration = self.duration();
        if !(t < duration) {
            return AngularState {
                q: self.end(),
                ..AngularState::default()
            };
        }
        let t = t.max(0.0);
        let h = duration / SPIN_KNOTS as f64;
        let k = (libm::floor(t / h) as usize).min(SPIN_KNOTS - 1);
        let tk = k as f64 * h;
        let q = self.knots.get(k).copied().unwrap_or_default();
        let [w, dw, ddw] = self.omega_at(t);
        AngularState {
            q: self.integrate(q, tk, t - tk),
            w,
            dw,
            ddw,
        }
    }

    /// The orientation at rest after the brake.
    pub(super) fn end(&self) -> [f64; 4] {
        self.knots.last().copied().unwrap_or_default()
    }

    /// What is proven of `|ω|` over the brake: the certificate of the
    /// translation's stop first ([`certify`], or [`line_proof`] where `ω₀`
    /// and `α₀` are parallel) under the angular limits (design §11, "A
    /// rotating arm"); `|dω|` and `|ddω|` hold by the same split. Always
    /// `Some` for a planned brake (norm limits always carry one).
    fn proof(&self) -> Option<TakeOverProof> {
        self.omega.proof
    }
}

impl<B: StreamBuffers> Stream<B> {
    /// A take-over of a rotating arm (design §11, "A rotating arm"): the
    /// translation's stop first from `(v, a)` (none where both are zero)
    /// and the rotation's brake `spin`, played together from tick 0; the
    /// path starts at rest where both have ended, at the translation's
    /// rest point in the spin's end orientation, so pushes meanwhile are
    /// planned from there (`from-rest`), as during any stop first.
    pub(super) fn take_over_rotating(
        &mut self,
        v: &[f64],
        a: &[f64],
        spin: Spin,
    ) -> Result<(), Error> {
        let dim = self.buf.dim();
        let mut p0 = [0.0; MAX_STREAM_AXES];
        {
            let [w0, _] = self.buf.windows();
            for (o, p) in p0.iter_mut().zip(w0.points.iter()).take(dim) {
                *o = *p;
            }
        }
        let lead = plan_stop_first(&self.limits, self.shape, p0.get(..dim).unwrap_or(&[]), v, a)?;
        let t_end = lead
            .as_ref()
            .map_or(0.0, Lead::duration)
            .max(spin.duration());
        if let Some(lead) = &lead {
            let mut rest = [[0.0; MAX_STREAM_AXES]; 4];
            let [rp, rv, ra, rj] = &mut rest;
            lead.at(t_end, dim, rp, rv, ra, rj);
            let [w0, _] = self.buf.windows();
            for (o, x) in w0.points.iter_mut().zip(rp.iter()).take(dim) {
                *o = *x;
            }
        }
        let (_, o) = self.buf.windows_oriented();
        if let Some([o0, _]) = o {
            write_quaternion(o0.quaternions, 0, &spin.end());
        }
        let whole = libm::floor(t_end / self.period);
        let offset = (t_end - whole * self.period).clamp(0.0, self.period);
        self.active.n = 1;
        self.active.k0 = whole as u64;
        self.active.offset = offset;
        self.active.duration = 0.0;
        self.lead = lead;
        self.spin = Some(spin);
        Ok(())
    }

    /// The take-over's stop first (design §11): plans it from `(v, a)` at
    /// window 0's start point, makes its end (at rest) window 0's only way
    /// point, and starts the path there, at the stop's end `T`: pushes
    /// until then are planned from that rest point, and [`Stream::next`]
    /// plays the stop for every tick before `T`.
    pub(super) fn take_over_by_stopping(&mut self, v: &[f64], a: &[f64]) -> Result<(), Error> {
        let dim = self.buf.dim();
        let mut p0 = [0.0; MAX_STREAM_AXES];
        {
            let [w0, _] = self.buf.windows();
            for (o, p) in p0.iter_mut().zip(w0.points.iter()).take(dim) {
                *o = *p;
            }
        }
        let p0 = p0.get(..dim).unwrap_or(&[]);
        let Some(lead) = plan_stop_first(&self.limits, self.shape, p0, v, a)? else {
            return Ok(());
        };
        let t_end = lead.duration();
        let mut rest = [[0.0; MAX_STREAM_AXES]; 4];
        let [rp, rv, ra, rj] = &mut rest;
        lead.at(t_end, dim, rp, rv, ra, rj);
        let [w0, _] = self.buf.windows();
        for (o, x) in w0.points.iter_mut().zip(rp.iter()).take(dim) {
            *o = *x;
        }
        // The path's local time 0 is the stop's end: `k0·dt + offset = T`.
        let whole = libm::floor(t_end / self.period);
        let offset = (t_end - whole * self.period).clamp(0.0, self.period);
        self.active.n = 1;
        self.active.k0 = whole as u64;
        self.active.offset = offset;
        self.active.duration = 0.0;
        self.lead = Some(lead);
        Ok(())
    }

    /// What is proven of the velocity norm of the take-over's stop first
    /// (design §11): `Some` where [`Stream::new_moving`] under norm limits
    /// first stops the arm (an acceleration across the velocity, or a
    /// braking start whose stop would turn back on the line), with the
    /// time `t_in` from which `|v| ≤ vmax` and the bound `peak` on `|v|`
    /// over the stop ([`TakeOverProof`]; `t_in > 0` only for a start
    /// braked back inside). `None` for every other stream: at rest, a
    /// take-over on the line of its velocity (planned by the any-state
    /// segment, design §4), per-axis limits (each axis kept by
    /// [`crate::motion::plan_motion`] itself), or no take-over.
    ///
    /// ```
    /// use jerkplan::stream::{ArrayBuffers, Stream, StreamLimits};
    /// use jerkplan::tolerance::LIMIT_RELATIVE;
    /// use jerkplan::{Limits, Shape};
    /// let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    /// let make = |v: &[f64], a: &[f64]| Stream::new_moving(
    ///     ArrayBuffers::<2, 8>::new(), lim, 0.001, Shape::Sine, 0.05, &[0.0, 0.0], v, a,
    /// ).unwrap();
    /// // Accelerating across the velocity: stops first, proven throughout.
    /// let proof = make(&[0.5, 0.0], &[0.0, 1.0]).take_over_proof().unwrap();
    /// assert!(proof.t_in == 0.0 && proof.peak <= 1.0 + LIMIT_RELATIVE);
    /// // On the line: no stop first.
    /// assert_eq!(make(&[0.5, 0.0], &[1.0, 0.0]).take_over_proof(), None);
    /// ```
    pub fn take_over_proof(&self) -> Option<TakeOverProof> {
        self.lead.as_ref().and_then(|l| l.proof)
    }

    /// What is proven of a rotating take-over's angular brake (design §11,
    /// "A rotating arm"; [`Stream::new_moving_oriented`] with a start
    /// angular velocity or acceleration): the brake is the translation's
    /// stop first under the angular limits, `ω` in the place of `v`, and
    /// is certified the same way ([`TakeOverProof`]): `|ω| ≤ vmax` of the
    /// angular limits from `t_in` on (0: throughout), `|ω| ≤ peak` over
    /// the whole brake, and `|dω|`, `|ddω|` within `amax`, `jmax` of the
    /// angular limits throughout (the jerk split keeps both norms; for a
    /// start outside the angular limits, inside them from the quickest
    /// brake on). `None` for every stream without a rotating take-over.
    /// [`Stream::take_over_proof`] is the translation's.
    ///
    /// ```
    /// use jerkplan::stream::{OrientedArrayBuffers, Stream, StreamLimits};
    /// use jerkplan::tolerance::LIMIT_RELATIVE;
    /// use jerkplan::{Limits, Shape};
    /// let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    /// let alim = Limits::new(2.0, 10.0, 100.0).unwrap();
    /// let make = |w: &[f64; 3], dw: &[f64; 3]| Stream::new_moving_oriented(
    ///     OrientedArrayBuffers::<2, 8>::new(), lim, alim, 0.001, Shape::Sine, 0.05,
    ///     &[0.0, 0.0], &[1.0, 0.0, 0.0, 0.0], &[0.0, 0.0], &[0.0, 0.0], w, dw,
    /// ).unwrap();
    /// // Spinning about z and speeding up about x: proven throughout.
    /// let proof = make(&[0.0, 0.0, 1.0], &[4.0, 0.0, 0.0]).take_over_angular_proof().unwrap();
    /// assert!(proof.t_in == 0.0 && proof.peak <= 2.0 * (1.0 + LIMIT_RELATIVE));
    /// // No rotation: no angular brake.
    /// assert_eq!(make(&[0.0; 3], &[0.0; 3]).take_over_angular_proof(), None);
    /// ```
    pub fn take_over_angular_proof(&self) -> Option<TakeOverProof> {
        self.spin.as_ref().and_then(Spin::proof)
    }

    /// Whether tick `k` is in the take-over's stop (before its end, by the
    /// sampling rule of [`crate::sampling::is_end`]).
    pub(super) fn in_lead(&self, k: u64) -> bool {
        self.lead_duration()
            .is_some_and(|d| !crate::sampling::is_end(k as f64 * self.period, d, self.period))
    }

    /// How long the take-over's stop first lasts: the translation's stop
    /// and a rotating arm's brake ([`Spin`]), the later of the two.
    pub(super) fn lead_duration(&self) -> Option<f64> {
        match (&self.lead, &self.spin) {
            (None, None) => None,
            (l, s) => Some(
                l.as_ref()
                    .map_or(0.0, Lead::duration)
                    .max(s.as_ref().map_or(0.0, Spin::duration)),
            ),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod certificate_tests {
    use super::*;
    use crate::shape::Shape;

    /// The first start `take_over_across_keeps_the_velocity_norm_regressions`
    /// holds (design §11): the equal split's stop exceeds vmax, and the
    /// certificate says so; the stop planned instead is proven, and dense
    /// sampling agrees.
    #[test]
    fn the_certificate_refuses_the_stop_that_exceeds_vmax() {
        let lim = Limits::new(1.0, 5.0, 50.0).unwrap();
        let v = [
            -0.16882525782319618,
            0.6061369502782382,
            -0.7088870451164291,
        ];
        let a = [
            -3.0319667746430583,
            -1.3253415518204157,
            -2.5093589458632186,
        ];
        let f = Frame::of(&v, &a).unwrap();
        assert_eq!(f.m, 2);
        let (fv, fa) = (f.coordinates(&v), f.coordinates(&a));
        let root = libm::sqrt(0.5) * lim.max_jerk();
        let mut split = [[0.0; MAX_STREAM_AXES]; 3];
        norm_split(&lim, &fv, &fa, &[root, root], &mut split).unwrap();
        let axis = AxisLimits::new(&split[0][..2], &split[1][..2], &split[2][..2]).unwrap();
        let options = MotionOptions {
            shape: Shape::Sine,
            sync: Sync::Time,
            duration: None,
        };
        let target = Target::Velocity { v2: &[0.0; 2] };
        let lim2 = MotionLimits::PerAxis(axis);
        let equal = plan_motion(&[0.0; 2], &fv, &fa, &target, &lim2, options).unwrap();
        let peak = |m: &Motion| {
            (0..=100_000)
                .map(|i| norm2(frame_state(m, 2, m.duration() * i as f64 / 1e5).0))
                .fold(0.0f64, f64::max)
        };
        assert!(peak(&equal) > 1.0 + 1e-5, "{}", peak(&equal));
        let unproven = certify(&equal, 2, 1.0, 50.0).unwrap();
        assert!(unproven.t_in > 0.0 && unproven.peak >= peak(&equal));
        let (stop, proof) = plan_in_frame(&lim, Shape::Sine, &f, &v, &a).unwrap();
        assert!(proof.throughout() && certify(&stop, 2, 1.0, 50.0) == Some(proof));
        assert!(peak(&stop) <= 1.0, "{}", peak(&stop));
    }

    /// Design §11, the brake back inside: at `|v| = vmax = 0.1` with 4
    /// across it, `|v|` grows at once whatever the jerk does, so no stop
    /// is proven throughout (the take-over was refused before). The brake
    /// planned instead keeps `|a| ≤ amax` and `|j| ≤ jmax` at every dense
    /// sample, `|v| ≤ vmax` from its `t_in` on, `|v| ≤ peak` before, and
    /// ends at rest; its `t_in` is the earliest of the candidates bounded.
    #[test]
    fn the_brake_is_inside_from_t_in_on() {
        let lim = Limits::new(0.1, 5.0, 50.0).unwrap();
        let (v, a) = ([0.1, 0.0], [0.0, 4.0]);
        let f = Frame::of(&v, &a).unwrap();
        assert_eq!(f.m, 2);
        let norm = |x: [f64; 2]| libm::hypot(x[0], x[1]);
        for shape in Shape::ALL {
            let (stop, proof) = plan_in_frame(&lim, shape, &f, &v, &a).unwrap();
            assert!(
                proof.t_in > 0.0 && proof.t_in < stop.duration(),
                "{shape:?} {proof:?}"
            );
            let n = 200_000;
            let (mut worst_before, mut worst_after) = (0.0f64, 0.0f64);
            for i in 0..=n {
                let t = stop.duration() * i as f64 / n as f64;
                let (vt, at) = frame_state(&stop, 2, t);
                let jt = [0, 1].map(|k| stop.axis_at(k, t).map_or(0.0, |s| s.j));
                assert!(
                    norm(at) <= 5.0 * (1.0 + LIMIT_RELATIVE),
                    "{shape:?} t {t}: a {at:?}"
                );
                assert!(
                    norm(jt) <= 50.0 * (1.0 + LIMIT_RELATIVE),
                    "{shape:?} t {t}: j {jt:?}"
                );
                if t >= proof.t_in {
                    worst_after = worst_after.max(norm(vt));
                } else {
                    worst_before = worst_before.max(norm(vt));
                }
            }
            assert!(
                worst_after <= 0.1 * (1.0 + LIMIT_RELATIVE),
                "{shape:?}: {worst_after}"
            );
            // Over the limit before `t_in`: a brake, not a stop within vmax.
            assert!(worst_before > 0.1 * 1.5, "{shape:?}: {worst_before}");
            assert!(
                worst_before <= proof.peak,
                "{shape:?}: {worst_before} {proof:?}"
            );
            let (ve, ae) = frame_state(&stop, 2, stop.duration());
            assert_eq!((ve, ae), ([0.0; 2], [0.0; 2]), "{shape:?}");
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod spin_tests {
    extern crate std;
    use super::*;

    /// The angular brake holds its frame's two axes (design §11): the
    /// spin is under four segments' size and the stream 83,624 bytes
    /// (103,000 when the brake held a sixteen-axis motion by value; pinned
    /// below 90,000).
    #[test]
    fn the_spin_holds_a_two_axis_brake() {
        use crate::stream::{ArrayBuffers, Stream};
        let stream = core::mem::size_of::<Stream<ArrayBuffers<3, 16>>>();
        let spin = core::mem::size_of::<Spin>();
        std::println!("Stream<ArrayBuffers<3, 16>> {stream} bytes, Spin {spin} bytes");
        assert!(
            spin < 4 * core::mem::size_of::<crate::segment::Segment>(),
            "{spin}"
        );
        assert!(stream < 90_000, "{stream}");
    }
    use crate::orientation::multiply;
    use crate::shape::Shape;

    /// `q̇ = ½·ω ⊗ q` by classical Runge–Kutta in `steps` steps (an
    /// independent reference for the spin's Magnus steps).
    fn reference(spin: &Spin, q0: [f64; 4], t: f64, steps: usize) -> [f64; 4] {
        let h = t / steps as f64;
        let f = |s: f64, q: [f64; 4]| {
            let [w, _, _] = spin.omega_at(s);
            multiply(&[0.0, 0.5 * w[0], 0.5 * w[1], 0.5 * w[2]], &q)
        };
        let add = |q: [f64; 4], k: [f64; 4], c: f64| core::array::from_fn(|d| q[d] + c * k[d]);
        let mut q = q0;
        for i in 0..steps {
            let s = i as f64 * h;
            let k1 = f(s, q);
            let k2 = f(s + 0.5 * h, add(q, k1, 0.5 * h));
            let k3 = f(s + 0.5 * h, add(q, k2, 0.5 * h));
            let k4 = f(s + h, add(q, k3, h));
            q = core::array::from_fn(|d| {
                q[d] + h / 6.0 * (k1[d] + 2.0 * k2[d] + 2.0 * k3[d] + k4[d])
            });
        }
        normalised(&q)
    }

    /// A rotating arm's brake (design §11, "A rotating arm"), ω across dω,
    /// every shape: the orientation it gives at 8 instants and at rest is
    /// the integral of its ω (against 20,000 Runge–Kutta steps, to 1e-10),
    /// it starts at `(q₀, ω₀, dω₀)` and ends at rest, and |ω|, |dω|, |ddω|
    /// keep the angular limits on 2,001 samples.
    #[test]
    fn the_spin_turns_through_the_integral_of_its_angular_velocity() {
        let lim = Limits::new(1.5, 6.0, 60.0).unwrap();
        let q0 = normalised(&[0.9, 0.1, -0.3, 0.2]);
        let (w, dw) = ([0.8, -0.6, 0.3], [-2.0, 3.5, 1.0]);
        for shape in Shape::ALL {
            let spin = Spin::plan(&q0, &w, &dw, &lim, shape).unwrap().unwrap();
            let d = spin.duration();
            let s0 = spin.at(0.0);
            assert_eq!(s0.q, q0, "{shape:?}");
            for k in 0..3 {
                assert!((s0.w[k] - w[k]).abs() <= 1e-12, "{shape:?}: {s0:?}");
                assert!((s0.dw[k] - dw[k]).abs() <= 1e-9, "{shape:?}: {s0:?}");
            }
            let mut worst = 0.0f64;
            for i in 1..=8 {
                let t = d * i as f64 / 8.0;
                let (q, r) = (spin.at(t).q, reference(&spin, q0, t, 20_000));
                let gap = (0..4).map(|k| (q[k] - r[k]).abs()).fold(0.0, f64::max);
                worst = worst.max(gap);
                assert!(gap <= 1e-10, "{shape:?} t = {t}: {gap:e}");
            }
            std::println!("{shape:?}: brake {d:.4} s, |q − reference| ≤ {worst:.1e}");
            let end = spin.at(d);
            assert_eq!((end.q, end.w, end.dw), (spin.end(), [0.0; 3], [0.0; 3]));
            let n = |x: [f64; 3]| libm::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
            let tol = 1.0 + LIMIT_RELATIVE;
            for i in 0..=2000 {
                let s = spin.at(d * i as f64 / 2000.0);
                assert!(n(s.w) <= lim.max_velocity() * tol, "{shape:?}: ω {s:?}");
                assert!(
                    n(s.dw) <= lim.max_acceleration() * tol,
                    "{shape:?}: dω {s:?}"
                );
                assert!(n(s.ddw) <= lim.max_jerk() * tol, "{shape:?}: ddω {s:?}");
            }
        }
    }
}
