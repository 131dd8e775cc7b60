//! A chain of motions laid end to end in time (design §12, §14): through
//! mode's segments and tube mode's lines and corners are both one. A link
//! knows when it starts and evaluates itself at a time from its own start;
//! [`at`] picks the link that holds `t` and ends the chain exactly at its
//! last way point, at rest. No allocation: the links live in the caller's
//! storage.

use crate::error::Error;
use crate::sampling::SampleTimes;

/// One motion of a chain: its start (from the chain's start) and its state
/// at a time from that start.
pub(crate) trait Link {
    /// When the link starts, from the chain's start.
    fn start(&self) -> f64;
    /// Every axis's state at `t` from the link's start into the caller's
    /// arrays (each as long as it is, up to the axis count).
    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]);
}

/// The chain's state at `t` into the caller's arrays: `t` clamped to
/// `[0, duration]`; at a link's start, the link that starts there (so a
/// zero-length link is skipped); at `duration` exactly `end` (the last way
/// point) at rest, since the per-axis profiles end at `v = 0` only to
/// round-off.
#[allow(clippy::too_many_arguments)]
pub(crate) fn at<L: Link>(
    links: &[L],
    duration: f64,
    end: &[f64],
    dim: usize,
    t: f64,
    p: &mut [f64],
    v: &mut [f64],
    a: &mut [f64],
    j: &mut [f64],
) {
    let t = if t > duration {
        duration
    } else if t > 0.0 {
        t
    } else {
        0.0
    };
    let i = links
        .partition_point(|link| link.start() <= t)
        .saturating_sub(1);
    if let Some(link) = links.get(i) {
        link.eval(t - link.start(), p, v, a, j);
    }
    if t >= duration {
        for (x, e) in p.iter_mut().zip(end) {
            *x = *e;
        }
        for x in [v, a, j].into_iter().flat_map(|s| s.iter_mut().take(dim)) {
            *x = 0.0;
        }
    }
}

/// A planned chain of motions that can be evaluated at any time: through
/// mode's [`crate::through::Through`] and tube mode's [`crate::tube::Tube`].
///
/// ```
/// use jerkplan::chain::ChainPath;
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::through::{plan_through, ThroughPiece};
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let mut storage = [ThroughPiece::default(); 2];
/// let path = plan_through(&[0.0, 1.0, 3.0], 1, &lim, Shape::Sine, &mut storage).unwrap();
/// let mut p = [0.0];
/// path.state_at(ChainPath::duration(&path), &mut p, &mut [0.0], &mut [0.0], &mut [0.0]);
/// assert_eq!(p, [3.0]);
/// ```
pub trait ChainPath: Copy {
    /// Total duration in seconds.
    fn duration(&self) -> f64;
    /// Every axis's state at `t` into the caller's arrays.
    fn state_at(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]);
}

/// One sample of a chain: its time, to evaluate into the caller's arrays.
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::through::{plan_through, ThroughPiece};
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let mut storage = [ThroughPiece::default(); 1];
/// let path = plan_through(&[0.0, 1.0], 1, &lim, Shape::Sine, &mut storage).unwrap();
/// let last = path.samples(0.01).unwrap().last().unwrap();
/// let mut p = [0.0];
/// last.state(&mut p, &mut [0.0], &mut [0.0], &mut [0.0]);
/// assert_eq!((last.t, p), (path.duration(), [1.0]));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct ChainSample<P> {
    /// Time from the chain's start.
    pub t: f64,
    path: P,
}

impl<P: ChainPath> ChainSample<P> {
    /// Every axis's state at `t` ([`ChainPath::state_at`]).
    pub fn state(&self, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        self.path.state_at(self.t, p, v, a, j);
    }
}

/// Iterator over a chain's samples at a fixed period (the rule of
/// [`crate::sampling`]).
///
/// ```
/// use jerkplan::motion::MotionLimits;
/// use jerkplan::through::{plan_through, ThroughPiece};
/// use jerkplan::{Limits, Shape};
/// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
/// let mut storage = [ThroughPiece::default(); 1];
/// let path = plan_through(&[0.0, 1.0], 1, &lim, Shape::Sine, &mut storage).unwrap();
/// assert_eq!(path.samples(0.01).unwrap().count() as u64, path.sample_count(0.01).unwrap());
/// ```
#[derive(Clone, Debug)]
pub struct ChainSamples<P> {
    path: P,
    times: SampleTimes,
}

impl<P: ChainPath> ChainSamples<P> {
    /// The samples of `path` every `period` (finite, > 0; else the error
    /// of [`SampleTimes::new`]).
    ///
    /// ```
    /// use jerkplan::chain::ChainSamples;
    /// use jerkplan::motion::MotionLimits;
    /// use jerkplan::through::{plan_through, ThroughPiece};
    /// use jerkplan::{Limits, Shape};
    /// let lim = MotionLimits::Same(Limits::new(1.0, 2.0, 10.0).unwrap());
    /// let mut storage = [ThroughPiece::default(); 1];
    /// let path = plan_through(&[0.0, 1.0], 1, &lim, Shape::Sine, &mut storage).unwrap();
    /// assert!(ChainSamples::new(path, 0.0).is_err());
    /// assert!(ChainSamples::new(path, 0.01).unwrap().count() > 1);
    /// ```
    pub fn new(path: P, period: f64) -> Result<Self, Error> {
        Ok(ChainSamples {
            times: SampleTimes::new(path.duration(), period)?,
            path,
        })
    }
}

impl<P: ChainPath> Iterator for ChainSamples<P> {
    type Item = ChainSample<P>;

    fn next(&mut self) -> Option<ChainSample<P>> {
        Some(ChainSample {
            t: self.times.next()?,
            path: self.path,
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.times.size_hint()
    }
}
