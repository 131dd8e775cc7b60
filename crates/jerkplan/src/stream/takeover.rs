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

/// Per-axis limits `X_k` whose squares sum to `X²` (so every axis within
/// its own keeps the norm within `X`), each at least `|x_k|`, the axis's
/// own need from the start: `X_k² = x_k² + (X² − |x|²)/n`, the spare of the
/// norm shared equally. An axis that does not need any (`x_k = 0` and
/// `still`: it never moves) takes `X` (it adds nothing to the norm). `None`
/// where a moving axis is left with no room (`|x| = X` exactly with that
/// axis's `x_k = 0`), or `|x| > X`.
fn share(x: &[f64], total: f64, still: &[bool], out: &mut [f64]) -> Option<()> {
    let n = x.len() as f64;
    let used = x.iter().map(|y| (y / total) * (y / total)).sum::<f64>();
    if used > 1.0 {
        return None;
    }
    let spare = (1.0 - used) / n;
    for ((o, y), s) in out.iter_mut().zip(x).zip(still) {
        let w = libm::sqrt((y / total) * (y / total) + spare);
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
///   it brakes (the axis may turn back by up to that).
///
/// Errors: the start's peaks leave no room for some moving axis (the arm
/// cannot be stopped with per-axis limits that keep the norm): the
/// acceleration's or velocity's axis is named ([`Error::OutOfDomainAt`]).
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

/// The synchronised quickest stop of `dim = p0.len()` axes from
/// `(p0, v, a)` under the stream's limits (per axis as they are; norms
/// split by [`norm_split`]).
pub(super) fn plan_stop_first(
    limits: &StreamLimits,
    shape: crate::shape::Shape,
    p0: &[f64],
    v: &[f64],
    a: &[f64],
) -> Result<Motion, Error> {
    let n = p0.len();
    let mut split = [[0.0; MAX_STREAM_AXES]; 3];
    let axis = match limits {
        StreamLimits::Norm(l) => {
            norm_split(l, v, a, &mut split)?;
            let [sv, sa, sj] = &split;
            AxisLimits::new(
                sv.get(..n).unwrap_or(&[]),
                sa.get(..n).unwrap_or(&[]),
                sj.get(..n).unwrap_or(&[]),
            )?
        }
        StreamLimits::PerAxis { v, a, j, n: m } => {
            let m = (*m).min(MAX_STREAM_AXES);
            AxisLimits::new(
                v.get(..m).unwrap_or(&[]),
                a.get(..m).unwrap_or(&[]),
                j.get(..m).unwrap_or(&[]),
            )?
        }
    };
    let zero = [0.0; MAX_STREAM_AXES];
    let target = Target::Velocity {
        v2: zero.get(..n).unwrap_or(&[]),
    };
    let options = MotionOptions {
        shape,
        sync: Sync::Time,
        duration: None,
    };
    plan_motion(p0, v, a, &target, &MotionLimits::PerAxis(axis), options)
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
        let m = plan_stop_first(&self.limits, self.shape, p0, v, a)?;
        let t_end = m.duration();
        let [w0, _] = self.buf.windows();
        for (k, o) in w0.points.iter_mut().take(dim).enumerate() {
            *o = m.axis_at(k, t_end).ok_or(Error::OutOfRange)?.p;
        }
        // The path's local time 0 is the stop's end: `k0·dt + offset = T`.
        let whole = libm::floor(t_end / self.period);
        let offset = (t_end - whole * self.period).clamp(0.0, self.period);
        self.active.n = 1;
        self.active.k0 = whole as u64;
        self.active.offset = offset;
        self.active.duration = 0.0;
        self.lead = Some(m);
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
