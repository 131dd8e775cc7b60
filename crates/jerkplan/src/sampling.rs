//! Fixed-period sampling (design §1, set-point generator): `t = k·dt` as a tick
//! count times the period — never a running sum, so nothing drifts — and
//! always the final instant `T` last.

use crate::error::{Error, Field};
use crate::limits::check_positive;
use crate::quintic::State;
use crate::segment::Segment;

/// One set-point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time from the start.
    pub t: f64,
    /// The state at `t`.
    pub state: State,
}

/// Number of ticks `k ≥ 0` with `k·dt < duration` (as the sampler computes
/// them), saturating at `u64::MAX`.
pub fn tick_count(duration: f64, dt: f64) -> u64 {
    if !(duration > 0.0) {
        return 0;
    }
    let estimate = duration / dt;
    if !(estimate < 1.8e19) {
        return u64::MAX;
    }
    // `as` saturates; the estimate can be off by one ulp-induced tick either
    // way, which the two corrections settle (bounded work).
    let mut m = libm::ceil(estimate) as u64;
    while m > 0 && (m - 1) as f64 * dt >= duration {
        m -= 1;
    }
    while (m as f64) * dt < duration {
        m += 1;
    }
    m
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
    dt: f64,
    k: u64,
    ticks: u64,
    piece: usize,
    done: bool,
}

impl Segment {
    /// Set-points every `dt` (finite, > 0): `t = k·dt` for every `k·dt < T`,
    /// then `t = T`.
    pub fn samples(&self, dt: f64) -> Result<Samples<'_>, Error> {
        check_positive(dt, Field::Period)?;
        Ok(Samples {
            segment: self,
            dt,
            k: 0,
            ticks: tick_count(self.duration(), dt),
            piece: 0,
            done: false,
        })
    }

    /// How many set-points [`Segment::samples`] yields for `dt`
    /// (saturating).
    pub fn sample_count(&self, dt: f64) -> Result<u64, Error> {
        check_positive(dt, Field::Period)?;
        Ok(tick_count(self.duration(), dt).saturating_add(1))
    }
}

impl Iterator for Samples<'_> {
    type Item = Sample;

    fn next(&mut self) -> Option<Sample> {
        if self.done {
            return None;
        }
        let t = if self.k < self.ticks {
            self.k as f64 * self.dt
        } else {
            self.done = true;
            self.segment.duration()
        };
        self.k += 1;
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
        if self.done {
            return (0, Some(0));
        }
        let left = self.ticks.saturating_sub(self.k).saturating_add(1);
        let n = usize::try_from(left).unwrap_or(usize::MAX);
        (n, usize::try_from(left).ok())
    }
}
