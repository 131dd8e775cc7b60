//! The streams' clock rule (design §1, "The streams' clock"): a far target
//! is taken by every stream and played exactly while the clock is inside
//! its horizon, `stop()` from far along reaches rest, and only a push once
//! the clock is past the horizon is refused ([`Error::ClockHorizon`]).
//! Before this rule `ThroughStream` and `TubeStream` refused a push to
//! 1e10 at vmax 1 and 1 ms (its motion ends at 1e10 s, past the horizon
//! 2^33 s) with `OutOfRange`, while `Stream` took it.

#![cfg(test)]
#![allow(clippy::unwrap_used, clippy::panic)]

extern crate std;
use std::boxed::Box;
use std::format;
use std::string::{String, ToString};

use super::through::{ThroughLeg, ThroughStream};
use super::tube::TubeStream;
use super::{ArrayBuffers, Status, Stream, StreamLimits};
use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::motion::MotionLimits;
use crate::path::PathLimits;
use crate::resolution::clock_horizon;
use crate::shape::Shape;
use crate::tube::TubePiece;

const PERIOD: f64 = 1e-3;

/// The brief's limits: vmax 1, amax 2, jmax 10.
fn limits() -> Limits {
    Limits::new(1.0, 2.0, 10.0).unwrap()
}

/// A set-point: time, status, p, v, a.
type Tick = (f64, Status, f64, f64, f64);

/// A stream's `next` (p, v, a, j written; time and status returned).
type Next<'a> =
    dyn FnMut(&mut [f64; 1], &mut [f64; 1], &mut [f64; 1], &mut [f64; 1]) -> (f64, Status) + 'a;

/// Plays `n` ticks (or until at rest when `to_rest`), checking each
/// set-point against the limits and its predecessor `prev`: the time a
/// period on (to 1/1024 of it, the clock's promise inside the horizon),
/// |v|, |a|, |j| within the limits, and position, velocity and acceleration
/// moving by no more than the limit above them allows over a period and
/// that 1/1024 (and the positions' own rounding). Returns the ticks
/// played (the last set-point is `prev`).
fn play(
    next: &mut Next<'_>,
    prev: &mut Option<Tick>,
    n: usize,
    to_rest: bool,
    what: &str,
) -> usize {
    let (vmax, amax, jmax) = (1.0, 2.0, 10.0);
    let slack = 1.0 + 1e-9;
    for i in 0..n {
        let (mut p, mut v, mut a, mut j) = ([0.0], [0.0], [0.0], [0.0]);
        let (t, status) = next(&mut p, &mut v, &mut a, &mut j);
        assert!(v[0].abs() <= vmax * slack, "{what} tick {i}: v {v:?}");
        assert!(a[0].abs() <= amax * slack, "{what} tick {i}: a {a:?}");
        assert!(j[0].abs() <= jmax * slack, "{what} tick {i}: j {j:?}");
        if let Some((t0, _, p0, v0, a0)) = *prev {
            let dt = t - t0;
            assert!(
                (dt - PERIOD).abs() <= PERIOD / 1024.0,
                "{what} tick {i}: dt {dt}"
            );
            // The motion is evaluated a period on to the clock's resolution
            // (a stream's window keeps its own local time, so `t` may round
            // the other way): bound the changes over the longest such step.
            let dt = PERIOD * (1.0 + 1.0 / 1024.0);
            let ulp = 4.0 * f64::EPSILON * p[0].abs().max(p0.abs());
            assert!(
                (p[0] - p0).abs() <= vmax * dt * slack + ulp,
                "{what} tick {i}: dp {}",
                p[0] - p0
            );
            assert!(
                (v[0] - v0).abs() <= amax * dt * slack + 1e-12,
                "{what} tick {i}: dv {}",
                v[0] - v0
            );
            assert!(
                (a[0] - a0).abs() <= jmax * dt * slack + 1e-12,
                "{what} tick {i}: da {}",
                a[0] - a0
            );
        }
        *prev = Some((t, status, p[0], v[0], a[0]));
        if to_rest && status == Status::Done {
            assert_eq!((v[0], a[0], j[0]), (0.0, 0.0, 0.0), "{what}: at rest");
            return i + 1;
        }
    }
    assert!(!to_rest, "{what}: not at rest after {n} ticks");
    n
}

/// The three streams, each as its `push`, `stop`, `next`, `time_to_end`
/// and a way to move its clock (as a stream that has run that long).
trait Clocked {
    fn push(&mut self, x: f64) -> Result<(), Error>;
    fn stop(&mut self) -> Result<(), Error>;
    fn next(
        &mut self,
        p: &mut [f64; 1],
        v: &mut [f64; 1],
        a: &mut [f64; 1],
        j: &mut [f64; 1],
    ) -> (f64, Status);
    fn time_to_end(&self) -> f64;
    fn set_tick(&mut self, tick: u64);
}

impl Clocked for Stream<ArrayBuffers<1, 8>> {
    fn push(&mut self, x: f64) -> Result<(), Error> {
        Stream::push(self, &[x], None, None).map(|_| ())
    }
    fn stop(&mut self) -> Result<(), Error> {
        Stream::stop(self).map(|_| ())
    }
    fn next(
        &mut self,
        p: &mut [f64; 1],
        v: &mut [f64; 1],
        a: &mut [f64; 1],
        j: &mut [f64; 1],
    ) -> (f64, Status) {
        let s = Stream::next(self, p, v, a, j);
        (s.t, s.status)
    }
    fn time_to_end(&self) -> f64 {
        Stream::time_to_end(self)
    }
    fn set_tick(&mut self, tick: u64) {
        self.tick = tick;
    }
}

impl Clocked for ThroughStream<[ThroughLeg; 8]> {
    fn push(&mut self, x: f64) -> Result<(), Error> {
        ThroughStream::push(self, &[x]).map(|_| ())
    }
    fn stop(&mut self) -> Result<(), Error> {
        ThroughStream::stop(self)
    }
    fn next(
        &mut self,
        p: &mut [f64; 1],
        v: &mut [f64; 1],
        a: &mut [f64; 1],
        j: &mut [f64; 1],
    ) -> (f64, Status) {
        let s = ThroughStream::next(self, p, v, a, j);
        (s.t, s.status)
    }
    fn time_to_end(&self) -> f64 {
        ThroughStream::time_to_end(self)
    }
    fn set_tick(&mut self, tick: u64) {
        self.set_tick_for_tests(tick);
    }
}

impl Clocked for TubeStream<[TubePiece; 8]> {
    fn push(&mut self, x: f64) -> Result<(), Error> {
        TubeStream::push(self, &[x]).map(|_| ())
    }
    fn stop(&mut self) -> Result<(), Error> {
        TubeStream::stop(self).map(|_| ())
    }
    fn next(
        &mut self,
        p: &mut [f64; 1],
        v: &mut [f64; 1],
        a: &mut [f64; 1],
        j: &mut [f64; 1],
    ) -> (f64, Status) {
        let s = TubeStream::next(self, p, v, a, j);
        (s.t, s.status)
    }
    fn time_to_end(&self) -> f64 {
        TubeStream::time_to_end(self)
    }
    fn set_tick(&mut self, tick: u64) {
        self.set_tick_for_tests(tick);
    }
}

/// Every stream kind at 1 ms from 0, for `shape`.
fn streams(shape: Shape) -> [(&'static str, Box<dyn Clocked>); 3] {
    let l = limits();
    [
        (
            "Stream",
            Box::new(
                Stream::new(
                    ArrayBuffers::<1, 8>::new(),
                    StreamLimits::Norm(l),
                    PERIOD,
                    shape,
                    1.0,
                    &[0.0],
                )
                .unwrap(),
            ),
        ),
        (
            "ThroughStream",
            Box::new(
                ThroughStream::new(
                    [ThroughLeg::default(); 8],
                    &MotionLimits::Same(l),
                    PERIOD,
                    shape,
                    &[0.0],
                )
                .unwrap(),
            ),
        ),
        (
            "TubeStream",
            Box::new(
                TubeStream::new(
                    [TubePiece::default(); 8],
                    &PathLimits::Norm(l),
                    PERIOD,
                    shape,
                    0.01,
                    &[0.0],
                )
                .unwrap(),
            ),
        ),
    ]
}

/// The push to 1e10 (its motion ends near 1e10 s, past the clock's
/// horizon of 2^33 s at 1 ms): taken by all three streams, 3 s of
/// set-points within the limits and continuous, then `stop()` reaches rest
/// within 2 s, short of the target. On main `ThroughStream` and
/// `TubeStream` refused the push `OutOfRange`.
fn far_push_from_rest(shape: Shape) {
    for (what, mut s) in streams(shape) {
        let what = &format!("{what} {shape:?}");
        s.push(1e10).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert!(s.time_to_end() > 9.9e9, "{what}: {}", s.time_to_end());
        let mut prev = None;
        let mut next = |p: &mut [f64; 1], v: &mut [f64; 1], a: &mut [f64; 1], j: &mut [f64; 1]| {
            s.next(p, v, a, j)
        };
        play(&mut next, &mut prev, 3000, false, what);
        let (_, _, p, v, _) = prev.unwrap();
        assert!(p > 1.0 && v > 0.99, "{what}: cruising at vmax, {p} {v}");
        s.stop().unwrap_or_else(|e| panic!("{what}: stop: {e}"));
        let mut next = |p: &mut [f64; 1], v: &mut [f64; 1], a: &mut [f64; 1], j: &mut [f64; 1]| {
            s.next(p, v, a, j)
        };
        let ticks = play(&mut next, &mut prev, 2000, true, what);
        let (_, _, p, _, _) = prev.unwrap();
        assert!(p < 5.0, "{what}: stopped at {p}");
        assert!(ticks < 2000, "{what}: {ticks}");
    }
}

/// Far along the same motion, 5 s before the clock's horizon (the clock
/// moved there: a stream that has cruised 272 years): set-points still
/// within the limits and continuous, a tick a period on to 1/1024 of it;
/// `stop()` reaches rest there. Then, at the horizon, a push is refused
/// [`Error::ClockHorizon`] naming `point` and the horizon, nothing
/// changes, and `stop()` is still taken.
fn far_along_and_the_horizon(shape: Shape) {
    let h = clock_horizon(PERIOD);
    assert_eq!(h, 8_589_934_592.0);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let horizon_tick = (h / PERIOD) as u64;
    for (what, mut s) in streams(shape) {
        let what = &format!("{what} {shape:?}");
        s.push(1e10).unwrap_or_else(|e| panic!("{what}: {e}"));
        s.set_tick(horizon_tick - 5000);
        let mut prev = None;
        let mut next = |p: &mut [f64; 1], v: &mut [f64; 1], a: &mut [f64; 1], j: &mut [f64; 1]| {
            s.next(p, v, a, j)
        };
        play(&mut next, &mut prev, 100, false, what);
        let (t, _, p, v, _) = prev.unwrap();
        assert!(t > 8.5e9 && p > 8.5e9 && v > 0.99, "{what}: {t} {p} {v}");
        s.stop().unwrap_or_else(|e| panic!("{what}: stop: {e}"));
        let mut next = |p: &mut [f64; 1], v: &mut [f64; 1], a: &mut [f64; 1], j: &mut [f64; 1]| {
            s.next(p, v, a, j)
        };
        let ticks = play(&mut next, &mut prev, 2000, true, what);
        assert!(ticks < 2000, "{what}: {ticks}");
        // At the horizon: refused, nothing changed, the stop still taken.
        s.set_tick(horizon_tick);
        let e = s.push(0.0).unwrap_err();
        assert_eq!(e, Error::ClockHorizon { horizon: h }, "{what}");
        assert_eq!(e.field(), Some(Field::Point), "{what}");
        let message = alloc_message(&e);
        assert!(
            message.starts_with("point cannot be pushed")
                && message.contains("2^42 periods")
                && message.contains("8589934592.0 s"),
            "{what}: {message}"
        );
        assert_eq!(s.time_to_end(), 0.0, "{what}: unchanged");
        assert_eq!(s.stop(), Ok(()), "{what}");
        // One tick before it, the push is taken.
        s.set_tick(horizon_tick - 1);
        s.push(p - 1.0)
            .unwrap_or_else(|e| panic!("{what}: before the horizon: {e}"));
    }
}

/// The error's message (the crate is `no_std`; tests have `std`).
fn alloc_message(e: &Error) -> String {
    e.to_string()
}

#[test]
fn every_stream_takes_a_far_target_and_stops_short_of_it() {
    // The streams' storage (legs and pieces of 16 axes) on a thread with
    // room for it.
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| Shape::ALL.into_iter().for_each(far_push_from_rest))
        .unwrap()
        .join()
        .unwrap();
}

#[test]
fn only_a_push_past_the_clock_horizon_is_refused() {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(|| Shape::ALL.into_iter().for_each(far_along_and_the_horizon))
        .unwrap()
        .join()
        .unwrap();
}
