//! The take-over's stop first (design §11): where the line rule of
//! [`Stream::new_moving`] cannot apply — an acceleration across the
//! velocity, or a braking start whose quickest stop along the line turns
//! back — the stream first brings the arm to rest with the core's
//! synchronised quickest stop from (v, a) (`plan_motion`, velocity control
//! with a zero target, `Sync::Time`; design §10), and the path starts at
//! rest where that stop ends.

use super::config::StreamLimits;
use super::{Stream, StreamBuffers, MAX_STREAM_AXES};
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target};
use crate::path::AxisLimits;
use crate::tolerance::COLLINEAR_TOLERANCE;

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
/// from `(v, a)` (design §11), into `out = [v, a, j]`:
/// - jerk: `jmax/√n` per axis (the stop starts from zero jerk);
/// - acceleration: [`share`] of `amax` around `|a_k|`, so the start is
///   inside and an axis's stop (which never needs more than its start
///   acceleration or its limit) keeps `|a| ≤ amax`;
/// - velocity: [`share`] of `vmax` around each axis's peak: `|v_k|` plus
///   `a_k²/jmax_k` where `a_k` speeds the axis up (bringing `a_k` to zero
///   adds at most that: `a²/2j` with constant jerk, up to `a²/j` with the
///   slower sine and smooth ramps), and the overshoot `a_k²/jmax_k` where
///   it brakes (the axis may turn back by up to that). The norm is then
///   hard (each axis within its own) wherever these peaks fit in `vmax`
///   together; beyond (a fast start with a strong acceleration across),
///   the shares are scaled down and the peaks, which the axes do not
///   reach at the same instant, are checked by the tests, not proven.
///
/// Errors: a moving axis left with no room (`|a| = amax` exactly with an
/// axis at zero acceleration): the axis is named
/// ([`Error::OutOfDomainAt`]).
fn norm_split(
    lim: &Limits,
    v: &[f64],
    a: &[f64],
    out: &mut [[f64; MAX_STREAM_AXES]; 3],
) -> Result<(), Error> {
    let n = v.len();
    let root = libm::sqrt(n as f64);
    let jk = lim.max_jerk() / root;
    let mut still = [false; MAX_STREAM_AXES];
    let mut peak = [0.0; MAX_STREAM_AXES];
    for (k, (vk, ak)) in v.iter().zip(a).enumerate() {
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
    oj.iter_mut().take(n).for_each(|x| *x = jk);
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
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Lead {
    motion: Motion,
    frame: Option<Frame>,
    p0: [f64; MAX_STREAM_AXES],
}

impl Lead {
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

/// The synchronised quickest stop of `dim = p0.len()` axes from
/// `(p0, v, a)` under the stream's limits: per axis as they are; norm
/// limits (which no rotation changes) in the start's [`Frame`], at most
/// two axes, split by [`norm_split`]. `None` at rest.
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
    let (motion, frame) = match limits {
        StreamLimits::Norm(l) => {
            let Some(f) = Frame::of(v, a) else {
                return Ok(None);
            };
            let m = f.m;
            let (fv, fa) = (f.coordinates(v), f.coordinates(a));
            let (fv, fa) = (fv.get(..m).unwrap_or(&[]), fa.get(..m).unwrap_or(&[]));
            let mut split = [[0.0; MAX_STREAM_AXES]; 3];
            norm_split(l, fv, fa, &mut split).map_err(|_| {
                // The peaks leave no room: name the start's first moving axis.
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
            })?;
            let [sv, sa, sj] = &split;
            let axis = AxisLimits::new(
                sv.get(..m).unwrap_or(&[]),
                sa.get(..m).unwrap_or(&[]),
                sj.get(..m).unwrap_or(&[]),
            )?;
            let target = Target::Velocity {
                v2: zero.get(..m).unwrap_or(&[]),
            };
            let origin = zero.get(..m).unwrap_or(&[]);
            let lim = MotionLimits::PerAxis(axis);
            (
                plan_motion(origin, fv, fa, &target, &lim, options)?,
                Some(f),
            )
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
            (plan_motion(p0, v, a, &target, &lim, options)?, None)
        }
    };
    Ok(Some(Lead {
        motion,
        frame,
        p0: start,
    }))
}

impl<B: StreamBuffers> Stream<B> {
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

    /// Whether tick `k` is in the take-over's stop (before its end, by the
    /// sampling rule of [`crate::sampling::is_end`]).
    pub(super) fn in_lead(&self, k: u64) -> bool {
        self.lead.as_ref().is_some_and(|m| {
            !crate::sampling::is_end(k as f64 * self.period, m.duration(), self.period)
        })
    }
}
