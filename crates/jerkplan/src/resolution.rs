//! Way-point times f64 cannot tell apart (design §1, "Time resolution"):
//! the one rule every planner applies to its chain of pieces, and the
//! streams' clock rule.
//!
//! A piece of positive duration `d` starting at `s` with `s + d == s` in
//! f64 (a 3.6 s segment at 1.8e25 s, whose ulp is 4e9 s; a blend of
//! 1e-45 s at 1.2 s) starts and ends at one instant: `at` never evaluates
//! it, and the way points at its two ends share a time. What is lost there
//! is the pieces' motion: at the instant the set-points go from the first
//! such piece's start to the last one's end at once. The rule: a run of
//! such pieces at one instant is allowed while, on every axis `k`, the sum
//! of its pieces' displacements `|p_k(d) − p_k(0)|` stays within
//! [`TIME_RESOLUTION_ULPS`] of `M`, the largest `|coordinate|` over every
//! axis of the plan's way points; else the plan (or a stream's push) is
//! refused [`Error::OutOfRange`]. Every way point is then at its time to
//! within that resolution, and the set-points jump by no more than it.
//! A skipped excursion inside such a piece (it leaves its chord and comes
//! back) is not counted: the motion between way points is the planner's,
//! not the caller's, and skipping it loses no way point and makes no jump.
//!
//! One magnitude for the whole path, not one per axis: per axis, a last
//! move of 1e-300 on an axis whose coordinates are 0 and 1e-300 loses all
//! of its axis's magnitude, as the fuzz case's 3.8 on an axis of magnitude
//! 4 does, and only one of them may be refused; against the path's
//! magnitude both are far below the resolution (design §1). A stream adds
//! the clock rule ([`clock_resolves`]). No allocation: one block of up to
//! [`MAX_AXES`] axes at a time (a path of more axes checks its axes block
//! by block).

use crate::error::Error;
use crate::motion::MAX_AXES;
use crate::tolerance::TIME_RESOLUTION_ULPS;
use libm::fabs;

/// Whether a piece of positive `duration` starting at `start` does not
/// advance its start time in f64 (design §1): it is never evaluated, its
/// two ends share an instant. A NaN counts as not advancing (its positions
/// decide); a piece of no duration (a stop corner) does not move.
pub(crate) fn collapses(start: f64, duration: f64) -> bool {
    !(duration <= 0.0 || start + duration > start)
}

/// The check of one chain of pieces, fed in time order, for the axes
/// `first..first + len` (at most [`MAX_AXES`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct TimeResolution {
    first: usize,
    len: usize,
    /// `TIME_RESOLUTION_ULPS · M`, `M` the largest `|coordinate|` over
    /// every axis of the way points included.
    tolerance: f64,
    /// The instant of the run of collapsed pieces being summed (NaN: none).
    instant: f64,
    /// Per axis, the displacements of that run so far.
    lost: [f64; MAX_AXES],
}

impl TimeResolution {
    /// The check for axes `first..first + len` (`len` is cut to
    /// [`MAX_AXES`]), before any way point is included.
    pub(crate) fn new(first: usize, len: usize) -> TimeResolution {
        TimeResolution {
            first,
            len: len.min(MAX_AXES),
            tolerance: 0.0,
            instant: f64::NAN,
            lost: [0.0; MAX_AXES],
        }
    }

    /// The check of a whole plan's way points (`dim` coordinates each) for
    /// axes `first..first + len`.
    pub(crate) fn of_points(points: &[f64], dim: usize, first: usize, len: usize) -> Self {
        let mut r = TimeResolution::new(first, len);
        for p in points.chunks_exact(dim.max(1)) {
            r.include(p);
        }
        r
    }

    /// Includes a way point (all its coordinates, every axis) in the
    /// path's magnitude `M`.
    pub(crate) fn include(&mut self, point: &[f64]) {
        for x in point {
            // `max` ignores NaN; a non-finite way point is refused earlier.
            self.tolerance = self.tolerance.max(TIME_RESOLUTION_ULPS * fabs(*x));
        }
    }

    /// The next piece in time order: it starts at `start`, lasts
    /// `duration`, and `delta(k)` is its displacement on axis `k` (the
    /// plan's axis index; only the block's are asked, and only when the
    /// piece does not advance time). `Err(OutOfRange)` where its run's
    /// positions lost exceed the resolution on some axis.
    pub(crate) fn piece(
        &mut self,
        start: f64,
        duration: f64,
        delta: impl Fn(usize) -> f64,
    ) -> Result<(), Error> {
        if duration <= 0.0 {
            // No time and no motion (a stop corner): neither ends a run nor
            // adds to it.
            return Ok(());
        }
        if !collapses(start, duration) {
            // It is evaluated: a later run starts afresh.
            self.instant = f64::NAN;
            return Ok(());
        }
        if start != self.instant {
            self.instant = start;
            self.lost = [0.0; MAX_AXES];
        }
        let tol = self.tolerance;
        for (k, lost) in self.lost.iter_mut().take(self.len).enumerate() {
            *lost += fabs(delta(self.first + k));
            if !(*lost <= tol) {
                return Err(Error::OutOfRange);
            }
        }
        Ok(())
    }

    /// A piece given by its ends (`dim` coordinates each; the block's are
    /// read), as [`TimeResolution::piece`].
    pub(crate) fn piece_between(
        &mut self,
        start: f64,
        duration: f64,
        from: &[f64],
        to: &[f64],
    ) -> Result<(), Error> {
        self.piece(start, duration, |k| match (from.get(k), to.get(k)) {
            (Some(a), Some(b)) => b - a,
            _ => 0.0,
        })
    }

    /// A link of a chain ([`crate::chain`]), its ends evaluated.
    pub(crate) fn link<L: crate::chain::Link>(
        &mut self,
        link: &L,
        duration: f64,
    ) -> Result<(), Error> {
        if !collapses(link.start(), duration) {
            // Nothing lost: no evaluation.
            return self.piece(link.start(), duration, |_| 0.0);
        }
        let (from, to) = link_ends(link, duration);
        self.piece_between(link.start(), duration, &from, &to)
    }
}

/// A link's positions at its start and its end (up to [`MAX_AXES`] axes).
pub(crate) fn link_ends<L: crate::chain::Link>(
    link: &L,
    duration: f64,
) -> ([f64; MAX_AXES], [f64; MAX_AXES]) {
    let mut ends = [[0.0; MAX_AXES]; 2];
    let mut scratch = [[0.0; MAX_AXES]; 3];
    for (p, t) in ends.iter_mut().zip([0.0, duration]) {
        let [v, a, j] = &mut scratch;
        link.eval(t, p, v, a, j);
    }
    let [from, to] = ends;
    (from, to)
}

/// Checks a chain of links (through mode's segments, tube mode's lines and
/// corners, a stream's ring) from way points `points` (`dim ≤ MAX_AXES`
/// coordinates each) in time order, `duration` giving each link's. Cheap
/// when no link collapses (one comparison each: nothing is evaluated).
pub(crate) fn check_links<'l, L: crate::chain::Link + 'l>(
    points: &[f64],
    dim: usize,
    links: impl Iterator<Item = &'l L> + Clone,
    duration: impl Fn(&L) -> f64,
) -> Result<(), Error> {
    if !links.clone().any(|l| collapses(l.start(), duration(l))) {
        return Ok(());
    }
    let mut r = TimeResolution::of_points(points, dim, 0, dim);
    for l in links {
        r.link(l, duration(l))?;
    }
    Ok(())
}

/// The largest `|coordinate|` per axis of a stream's way points so far
/// (its start included): their largest is the `M` of a stream's pushes
/// (design §1), which the offline plan of the same way points reaches at
/// its last one.
pub(crate) fn grow_scale(scale: &mut [f64; MAX_AXES], point: &[f64]) {
    for (m, x) in scale.iter_mut().zip(point) {
        // `max` ignores NaN; a non-finite point is refused earlier.
        *m = m.max(fabs(*x));
    }
}

/// Checks a stream's push before anything changes (design §1): the links
/// it writes (`new`, in time order, the first starting where the kept
/// ones end), after the run of kept links (`kept(i)`, `i < kept_len`, in
/// time order) that share the first new one's instant, under the
/// magnitudes `scale` of the way points so far and the new one. Cheap
/// when no new link collapses (one comparison each).
pub(crate) fn check_push<'l, L: crate::chain::Link + 'l>(
    dim: usize,
    scale: &[f64],
    kept: impl Fn(usize) -> Option<&'l L>,
    kept_len: usize,
    new: &[L],
    duration: impl Fn(&L) -> f64,
) -> Result<(), Error> {
    if !new.iter().any(|l| collapses(l.start(), duration(l))) {
        return Ok(());
    }
    let mut r = TimeResolution::new(0, dim);
    r.include(scale);
    let s0 = new.first().map_or(f64::NAN, crate::chain::Link::start);
    let mut i0 = kept_len;
    while let Some(l) = i0.checked_sub(1).and_then(&kept) {
        if !(l.start() == s0 && collapses(l.start(), duration(l))) {
            break;
        }
        i0 -= 1;
    }
    for l in (i0..kept_len).filter_map(&kept) {
        r.link(l, duration(l))?;
    }
    for l in new {
        r.link(l, duration(l))?;
    }
    Ok(())
}

/// The streams' clock rule (design §1, "The streams' clock"): a stream's
/// clock is a tick count times `period`, so a time `t` is a tick's to
/// within 1/2048 of a period, and consecutive ticks are distinct, where
/// `ulp(t) ≤ period ·` [`STREAM_CLOCK_RESOLUTION`]: before
/// [`clock_horizon`]`(period)` (at least 2^42 periods). A piece that does
/// not advance its start time is then shorter than a tick.
///
/// [`STREAM_CLOCK_RESOLUTION`]: crate::tolerance::STREAM_CLOCK_RESOLUTION
pub(crate) fn clock_resolves(t: f64, period: f64) -> bool {
    let t = fabs(t);
    if !t.is_finite() {
        return false;
    }
    // The next f64 above `t` (finite and non-negative: its bits + 1).
    let ulp = f64::from_bits(t.to_bits() + 1) - t;
    ulp <= period * crate::tolerance::STREAM_CLOCK_RESOLUTION
}

/// The first time at which the clock no longer resolves `period`
/// ([`clock_resolves`] holds exactly below it): `2^(f + 53)`, `2^f` the
/// largest power of two at most `period ·` [`STREAM_CLOCK_RESOLUTION`]
/// (times in `[2^e, 2^(e+1))` have ulp `2^(e − 52)`). Between 2^42 and
/// 2^43 periods: 2^33 s (272 years) at 1 ms. Infinite where no finite time
/// reaches it.
///
/// [`STREAM_CLOCK_RESOLUTION`]: crate::tolerance::STREAM_CLOCK_RESOLUTION
pub(crate) fn clock_horizon(period: f64) -> f64 {
    let q = period * crate::tolerance::STREAM_CLOCK_RESOLUTION;
    if !(q > 0.0) || !q.is_finite() {
        return if q > 0.0 { f64::INFINITY } else { 0.0 };
    }
    // q = m·2^x with m in [0.5, 1): the largest 2^f ≤ q is 2^(x − 1).
    let (_, x) = libm::frexp(q);
    libm::ldexp(1.0, x.saturating_add(52))
}

/// The streams' push rule (design §1, "The streams' clock"): a push's
/// set-points start at the next tick, `now`; every decision after it (a
/// push, a stop) starts from a later tick, so what the push alone decides
/// is played from `now` on, and the clock resolves it wherever it is played
/// before [`clock_horizon`]. A push is therefore refused only where `now`
/// is at or past the horizon ([`Error::ClockHorizon`]), not where its
/// motion would end: a far target is taken and played exactly for as long
/// as the stream runs inside the horizon.
pub(crate) fn check_clock(now: f64, period: f64) -> Result<(), Error> {
    if clock_resolves(now, period) {
        Ok(())
    } else {
        Err(Error::ClockHorizon {
            horizon: clock_horizon(period),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_is_summed_per_axis_and_reset_by_a_piece_that_advances() {
        // The path's magnitude 1 (over every axis): a tolerance of 4 ulps
        // of 1 on each axis.
        let mut r = TimeResolution::of_points(&[0.0, -1.0, 0.0, 0.0], 2, 0, 2);
        let tol = TIME_RESOLUTION_ULPS;
        // Advancing pieces are never checked, whatever they move.
        assert!(r.piece(0.0, 1.0, |_| 1e300).is_ok());
        // Collapsed at 1e20: 0.6 of the tolerance twice is refused, the
        // second time only.
        assert!(r.piece(1e20, 1.0, |k| [0.0, 0.6 * tol][k]).is_ok());
        assert_eq!(
            r.piece(1e20, 1.0, |k| [0.0, 0.6 * tol][k]),
            Err(Error::OutOfRange)
        );
        // A new instant starts afresh; so does one after an advancing piece.
        assert!(r.piece(2e20, 1.0, |k| [0.0, 0.6 * tol][k]).is_ok());
        assert!(r.piece(2e20, 1e10, |_| 1.0).is_ok());
        assert!(r.piece(2e20, 1.0, |k| [0.0, 0.6 * tol][k]).is_ok());
        // On x, whose coordinates are all 0, the path's resolution holds.
        assert!(r.piece(3e20, 1.0, |k| [0.9 * tol, 0.0][k]).is_ok());
        assert_eq!(
            r.piece(4e20, 1.0, |k| [1.1 * tol, 0.0][k]),
            Err(Error::OutOfRange)
        );
        // A NaN displacement is refused.
        assert_eq!(r.piece(5e20, 1.0, |_| f64::NAN), Err(Error::OutOfRange));
        // A block reads its own axes' losses, every axis's magnitude.
        let mut b = TimeResolution::of_points(&[5.0, 0.0, 0.0, 1.0], 2, 1, 1);
        assert!(b.piece(1e20, 1.0, |k| [1.0, 4.0 * tol][k]).is_ok());
        assert_eq!(
            b.piece(2e20, 1.0, |k| [0.0, 21.0 * tol][k]),
            Err(Error::OutOfRange)
        );
    }

    #[test]
    fn the_clock_resolves_the_period_up_to_2_to_the_42_periods() {
        // The horizon is where `clock_resolves` turns false, and between
        // 2^42 and 2^43 periods, for periods of every binade.
        for period in [1e-3, 1.0 / 1024.0, 4e-3, 0.7, 1.0, 3.0, 1e22, 5e-300] {
            let h = clock_horizon(period);
            let below = f64::from_bits(h.to_bits() - 1);
            assert!(clock_resolves(below, period), "{period}");
            assert!(!clock_resolves(h, period), "{period}");
            let periods = h / period;
            assert!(periods > 4_398_046_511_104.0, "{period}: {periods}");
            assert!(periods <= 8_796_093_022_208.0, "{period}: {periods}");
            assert_eq!(check_clock(below, period), Ok(()));
            assert_eq!(
                check_clock(h, period),
                Err(Error::ClockHorizon { horizon: h })
            );
        }
        assert_eq!(clock_horizon(1e-3), 8_589_934_592.0);
        assert!(clock_resolves(1.0, 1e-3));
        assert!(clock_resolves(4.0e9, 1e-3));
        assert!(!clock_resolves(1.8e25, 1e-3));
        assert!(clock_resolves(1.8e25, 1e22));
        assert!(!clock_resolves(f64::INFINITY, 1.0));
        assert!(!clock_resolves(f64::NAN, 1.0));
    }

    #[test]
    fn collapses_at_the_resolution_of_the_start() {
        assert!(collapses(1.8e25, 3.6));
        assert!(!collapses(1.8e25, 4.3e9));
        assert!(collapses(1.0, 1e-45));
        assert!(!collapses(0.0, 1e-45));
        assert!(!collapses(1.0, 0.0));
        assert!(collapses(1.0, f64::NAN));
    }
}
