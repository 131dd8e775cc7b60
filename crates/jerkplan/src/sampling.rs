//! Fixed-period sampling (design §1, set-point generator), one rule for
//! segments, paths and streams:
//!
//! - `t = k·period` as a tick count times the period — never a running
//!   sum, so nothing drifts — for every `k ≥ 1` with
//!   `k·period < T − ε·period` (`ε` =
//!   [`SAMPLE_END_RELATIVE`](crate::tolerance::SAMPLE_END_RELATIVE)), and
//!   `t = 0` first whenever `T > 0`;
//! - then `T` exactly, last.
//!
//! So `period = T/10` gives 11 samples, and no two samples are closer than
//! `(1 − ε)·period` (except `0` and `T` when `T < period`). A stream's
//! ticks follow the same rule: a tick within `ε·period` of a motion's end
//! is that end (at rest, status `done`).
//!
//! [`sample_count`] is the one function that counts them; bindings that cap
//! the count per call refuse with [`Error::TooManySamples`] through
//! [`checked_sample_count`].

use crate::error::{Error, Field};
use crate::limits::check_positive;
use crate::orientation::AngularState;
use crate::path::{Path, PathPiece};
use crate::quintic::State;
use crate::segment::Segment;
use crate::tolerance::SAMPLE_END_RELATIVE;

/// One set-point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time from the start.
    pub t: f64,
    /// The state at `t`.
    pub state: State,
}

/// Whether path-local time `tau` counts as the end `duration` of a motion
/// sampled every `period` (the rule above: within `ε·period` before it, or
/// after it).
pub fn is_end(tau: f64, duration: f64, period: f64) -> bool {
    tau >= duration - SAMPLE_END_RELATIVE * period
}

/// Number of ticks `k ≥ 0` the sampler takes before the final instant:
/// `k = 0` when `duration > 0`, and every `k ≥ 1` with
/// `k·period < duration − ε·period`; saturating at `u64::MAX`. `period`
/// is taken as checked (finite, > 0).
fn tick_count(duration: f64, period: f64) -> u64 {
    if !(duration > 0.0) {
        return 0;
    }
    let end = duration - SAMPLE_END_RELATIVE * period;
    let estimate = end / period;
    if !(estimate < 1.8e19) {
        return u64::MAX;
    }
    // `as` saturates; the estimate can be off by one ulp-induced tick either
    // way, which the two corrections settle (bounded work).
    let mut m = libm::ceil(estimate.max(0.0)) as u64;
    while m > 1 && (m - 1) as f64 * period >= end {
        m -= 1;
    }
    while (m as f64) * period < end {
        m += 1;
    }
    m.max(1)
}

/// How many samples the rule gives over `duration` at `period` (finite,
/// > 0): the ticks and the final instant; saturating.
///
/// ```
/// use jerkplan::sampling::sample_count;
/// let t_end = 0.9;
/// // T/10 gives 11 samples, not 12: the tenth tick is T (to round-off).
/// assert_eq!(sample_count(t_end, t_end / 10.0).unwrap(), 11);
/// assert_eq!(sample_count(0.0, 0.001).unwrap(), 1);
/// assert!(sample_count(1.0, 0.0).is_err());
/// ```
pub fn sample_count(duration: f64, period: f64) -> Result<u64, Error> {
    check_positive(period, Field::Period)?;
    Ok(tick_count(duration, period).saturating_add(1))
}

/// [`sample_count`], refused with [`Error::TooManySamples`] (which says the
/// count and `cap`) beyond `cap`: for bindings that bound the memory one
/// call may take.
///
/// ```
/// use jerkplan::sampling::checked_sample_count;
/// use jerkplan::Error;
/// assert_eq!(checked_sample_count(1.0, 0.1, 11), Ok(11));
/// assert!(matches!(
///     checked_sample_count(1.0, 0.1, 10),
///     Err(Error::TooManySamples { count: 11, cap: 10, .. })
/// ));
/// ```
pub fn checked_sample_count(duration: f64, period: f64, cap: u64) -> Result<u64, Error> {
    let count = sample_count(duration, period)?;
    if count > cap {
        return Err(Error::TooManySamples { period, count, cap });
    }
    Ok(count)
}

/// The sample times of the rule, in order: `0, period, 2·period, …, T`.
///
/// ```
/// use jerkplan::sampling::SampleTimes;
/// let t: Vec<f64> = SampleTimes::new(0.25, 0.1).unwrap().collect();
/// assert_eq!(t, [0.0, 0.1, 0.2, 0.25]);
/// ```
#[derive(Clone, Debug)]
pub struct SampleTimes {
    duration: f64,
    period: f64,
    k: u64,
    ticks: u64,
    done: bool,
}

impl SampleTimes {
    /// The times over `[0, duration]` at `period` (finite, > 0).
    pub fn new(duration: f64, period: f64) -> Result<Self, Error> {
        check_positive(period, Field::Period)?;
        Ok(SampleTimes {
            duration: duration.max(0.0),
            period,
            k: 0,
            ticks: tick_count(duration, period),
            done: false,
        })
    }

    /// The period.
    pub fn period(&self) -> f64 {
        self.period
    }
}

impl Iterator for SampleTimes {
    type Item = f64;

    fn next(&mut self) -> Option<f64> {
        if self.done {
            return None;
        }
        let t = if self.k < self.ticks {
            self.k as f64 * self.period
        } else {
            self.done = true;
            self.duration
        };
        self.k += 1;
        Some(t)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        if self.done {
            return (0, Some(0));
        }
        let left = self.ticks.saturating_sub(self.k).saturating_add(1);
        let n = usize::try_from(left).unwrap_or(usize::MAX);
        (n, usize::try_from(left).ok())
    }
}

/// Iterator over a segment's set-points at a fixed period.
///
/// ```
/// use jerkplan::{plan_segment, Limits, Shape};
/// let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
/// let seg = plan_segment(0.0, 1.0, 0.0, 0.0, 0.0, &lim, Shape::Sine).unwrap();
/// let samples: Vec<_> = seg.samples(0.01).unwrap().collect();
/// assert_eq!(samples[1].t, 0.01);
/// assert_eq!(samples.last().unwrap().t, seg.duration());
/// ```
#[derive(Clone, Debug)]
pub struct Samples<'a> {
    segment: &'a Segment,
    times: SampleTimes,
    piece: usize,
}

impl Segment {
    /// Set-points every `period` (finite, > 0), by the rule of
    /// [`crate::sampling`]: `t = k·period` below `T − ε·period`, then `T`.
    pub fn samples(&self, period: f64) -> Result<Samples<'_>, Error> {
        Ok(Samples {
            segment: self,
            times: SampleTimes::new(self.duration(), period)?,
            piece: 0,
        })
    }

    /// How many set-points [`Segment::samples`] yields for `period`
    /// ([`sample_count`] of the duration).
    pub fn sample_count(&self, period: f64) -> Result<u64, Error> {
        sample_count(self.duration(), period)
    }
}

impl Iterator for Samples<'_> {
    type Item = Sample;

    fn next(&mut self) -> Option<Sample> {
        let t = self.times.next()?;
        // Pieces only move forward in time: advance the hint, O(1) amortised.
        let pieces = self.segment.pieces();
        while pieces.get(self.piece + 1).is_some_and(|q| t >= q.t0) {
            self.piece += 1;
        }
        Some(Sample {
            t,
            state: self.segment.at_piece(t, self.piece),
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.times.size_hint()
    }
}

/// One sample of a path: its time `t` and the path, to evaluate there into
/// the caller's arrays (the core allocates nothing, so the item carries no
/// arrays of its own).
#[derive(Clone, Copy, Debug)]
pub struct PathSample<'a> {
    /// Time from the path's start.
    pub t: f64,
    path: Path<'a>,
}

impl PathSample<'_> {
    /// Position, velocity, acceleration and jerk at `t` ([`Path::at`]).
    pub fn state(
        &self,
        p: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        j: &mut [f64],
    ) -> Option<PathPiece> {
        self.path.at(self.t, p, v, a, j)
    }

    /// Orientation and its derivatives at `t` ([`Path::orientation_at`]).
    pub fn orientation(&self) -> Option<AngularState> {
        self.path.orientation_at(self.t)
    }
}

/// Iterator over a path's samples at a fixed period (the rule of
/// [`crate::sampling`]).
///
/// ```
/// use jerkplan::path::{plan_path, PathLimits, PathOptions, WaypointPlan};
/// use jerkplan::Limits;
/// let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
/// let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
/// let opts = PathOptions { tightness: 0.1, ..Default::default() };
/// let mut slots = [WaypointPlan::default(); 3];
/// let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
/// let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
/// let mut n = 0;
/// for s in path.samples(0.01).unwrap() {
///     s.state(&mut p, &mut v, &mut a, &mut j);
///     n += 1;
/// }
/// assert_eq!(n, path.sample_count(0.01).unwrap());
/// assert_eq!(p, [1.0, 1.0]);
/// ```
#[derive(Clone, Debug)]
pub struct PathSamples<'a> {
    path: Path<'a>,
    times: SampleTimes,
}

impl<'a> Path<'a> {
    /// Samples every `period` (finite, > 0): `t = k·period` below
    /// `T − ε·period`, then `T` (the rule of [`crate::sampling`]).
    pub fn samples(&self, period: f64) -> Result<PathSamples<'a>, Error> {
        Ok(PathSamples {
            path: *self,
            times: SampleTimes::new(self.duration(), period)?,
        })
    }

    /// How many samples [`Path::samples`] yields for `period`.
    pub fn sample_count(&self, period: f64) -> Result<u64, Error> {
        sample_count(self.duration(), period)
    }
}

impl<'a> Iterator for PathSamples<'a> {
    type Item = PathSample<'a>;

    fn next(&mut self) -> Option<PathSample<'a>> {
        Some(PathSample {
            t: self.times.next()?,
            path: self.path,
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.times.size_hint()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    extern crate std;
    use super::*;
    use crate::{plan_segment, Limits, Shape};
    use std::vec::Vec;

    /// The issue's case: `duration / 10` used to give 12 samples, the last
    /// two 2.2e-16 s apart.
    #[test]
    fn a_tenth_of_the_duration_gives_eleven_samples() {
        let lim = Limits::new(444.5, 2540.0, 79760.0).unwrap();
        for shape in Shape::ALL {
            for d in [1.0, 3.0, 300.0, 0.123] {
                let seg = plan_segment(0.0, d, 0.0, 0.0, 0.0, &lim, shape).unwrap();
                let dt = seg.duration() / 10.0;
                let mut n = 0u64;
                let mut last = -1.0;
                for s in seg.samples(dt).unwrap() {
                    if n > 0 {
                        // No interval shorter than (1 − ε)·dt.
                        assert!(
                            s.t - last >= (1.0 - SAMPLE_END_RELATIVE) * dt,
                            "{d} {shape:?}"
                        );
                    }
                    last = s.t;
                    n += 1;
                }
                assert_eq!(n, 11, "{d} {shape:?}");
                assert_eq!(seg.sample_count(dt).unwrap(), 11);
                assert_eq!(last, seg.duration());
            }
        }
    }

    #[test]
    fn every_tick_below_the_end_is_kept() {
        // T = 0.25 at 0.1: 0, 0.1, 0.2 and T; T = 0.2 + 2ε·period keeps 0.2.
        let t: Vec<f64> = SampleTimes::new(0.25, 0.1).unwrap().collect();
        assert_eq!(t, [0.0, 0.1, 0.2, 0.25]);
        let end = 0.2 + 2.0 * SAMPLE_END_RELATIVE * 0.1;
        assert_eq!(SampleTimes::new(end, 0.1).unwrap().count(), 4);
        // A tick just within ε·period of the end is dropped.
        let end = 0.2 + 0.5 * SAMPLE_END_RELATIVE * 0.1;
        let t: Vec<f64> = SampleTimes::new(end, 0.1).unwrap().collect();
        assert_eq!(t, [0.0, 0.1, end]);
        // A motion shorter than ε·period still starts at 0.
        let t: Vec<f64> = SampleTimes::new(1e-20, 0.1).unwrap().collect();
        assert_eq!(t, [0.0, 1e-20]);
        assert_eq!(
            SampleTimes::new(0.0, 0.1).unwrap().collect::<Vec<_>>(),
            [0.0]
        );
    }

    #[test]
    fn counts_agree_with_the_iterator_and_the_cap() {
        for (d, p) in [
            (1.0, 0.001),
            (0.9, 0.09),
            (2.5, 0.5),
            (1e-3, 1.0),
            (7.0, 1e-3),
        ] {
            let n = SampleTimes::new(d, p).unwrap().count() as u64;
            assert_eq!(sample_count(d, p).unwrap(), n, "{d} {p}");
            assert_eq!(checked_sample_count(d, p, n), Ok(n));
            assert_eq!(
                checked_sample_count(d, p, n - 1),
                Err(Error::TooManySamples {
                    period: p,
                    count: n,
                    cap: n - 1
                })
            );
        }
        assert_eq!(sample_count(1e300, 1e-300).unwrap(), u64::MAX);
    }

    #[test]
    fn a_path_samples_by_the_same_rule() {
        use crate::path::{plan_path, PathLimits, PathOptions, WaypointPlan};
        let pts = [
            10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
        ];
        let lim = PathLimits::Norm(Limits::new(259.0, 890.0, 8900.0).unwrap());
        let opts = PathOptions {
            tightness: 10.0,
            ..Default::default()
        };
        let mut slots = [WaypointPlan::default(); 5];
        let path = plan_path(&pts, 2, &lim, &opts, &mut slots).unwrap();
        let dt = path.duration() / 10.0;
        let times: Vec<f64> = path.samples(dt).unwrap().map(|s| s.t).collect();
        let expected: Vec<f64> = SampleTimes::new(path.duration(), dt).unwrap().collect();
        assert_eq!(times, expected);
        assert_eq!(times.len(), 11);
        assert_eq!(path.sample_count(dt).unwrap(), 11);
        let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let (mut q, mut w, mut b, mut k) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        for s in path.samples(dt).unwrap() {
            let piece = s.state(&mut p, &mut v, &mut a, &mut j);
            assert_eq!(piece, path.at(s.t, &mut q, &mut w, &mut b, &mut k));
            assert_eq!((p, v, a, j), (q, w, b, k));
            assert!(s.orientation().is_none());
        }
        assert_eq!(p, [100.0, 10.0]);
    }
}
