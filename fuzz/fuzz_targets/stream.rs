//! The streaming planner: arbitrary sequences of new / push / next / stop,
//! with or without orientations, limits in norm or per axis, 1 to 3 axes.
//! No panic, finite refusals and set-points, and at every set-point the
//! design §7 promises: within the limits, p, v, a continuous from one
//! set-point to the next, and at rest exactly on the last way point pushed
//! when the stream is done (anywhere on the path after a stop).
#![no_main]

use arbitrary::Arbitrary;
use jerkplan::stream::{OrientedArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::Limits;
use jerkplan_fuzz::{check_angular, check_error, shape, Bounds, Num};
use libfuzzer_sys::fuzz_target;

/// Way points per window.
const WINDOW: usize = 6;
/// Set-points per input at most, drain included: keeps one input fast.
const MAX_TICKS: usize = 20_000;

#[derive(Arbitrary, Debug)]
enum Op {
    Push {
        point: [Num; 3],
        q: [Num; 4],
        speed: Option<Num>,
        tightness: Option<Num>,
    },
    /// `1 + n` set-points.
    Next(u8),
    Stop,
}

#[derive(Arbitrary, Debug)]
struct Input {
    dim: u8,
    limits: [Num; 3],
    per_axis: Option<[[Num; 3]; 3]>,
    /// The period, as a power of two between 2⁻¹⁶ and 2⁰ s (mostly), or any
    /// number (to test its refusal).
    period: Result<u8, Num>,
    shape: u8,
    tightness: Num,
    start: [Num; 3],
    orientation: Option<([Num; 4], [Num; 3])>,
    ops: Vec<Op>,
    /// After the operations, run to the end (when it is near).
    drain: bool,
}

fuzz_target!(|input: Input| match 1 + input.dim % 3 {
    1 => run::<1>(&input),
    2 => run::<2>(&input),
    _ => run::<3>(&input),
});

fn run<const D: usize>(input: &Input) {
    let [vm, am, jm] = input.limits.map(Num::get);
    let (limits, bounds) = match input.per_axis {
        Some(ax) => {
            let col = |k: usize| -> [f64; D] { core::array::from_fn(|i| ax[i][k].get()) };
            let (v, a, j) = (col(0), col(1), col(2));
            match StreamLimits::per_axis(&v, &a, &j) {
                Ok(l) => (l, Bounds::per_axis(&v, &a, &j)),
                Err(e) => return check_error(&e),
            }
        }
        None => match Limits::new(vm, am, jm) {
            Ok(l) => (StreamLimits::Norm(l), Bounds::norm(&l)),
            Err(e) => return check_error(&e),
        },
    };
    let period = match input.period {
        Ok(e) => 0.5f64.powi(i32::from(e % 17)),
        Err(x) => x.get(),
    };
    let start: [f64; D] = core::array::from_fn(|i| input.start[i].get());
    let shape = shape(input.shape);
    let buffers = OrientedArrayBuffers::<D, WINDOW>::new();
    let mut angular = None;
    let made = match input.orientation {
        None => Stream::new(
            buffers,
            limits,
            period,
            shape,
            input.tightness.get(),
            &start,
        ),
        Some((q, ang)) => {
            let [av, aa, aj] = ang.map(Num::get);
            let Ok(ang) = Limits::new(av, aa, aj) else {
                return;
            };
            angular = Some(Bounds::norm(&ang));
            Stream::new_oriented(
                buffers,
                limits,
                ang,
                period,
                shape,
                input.tightness.get(),
                &start,
                &q.map(Num::get),
            )
        }
    };
    let mut s = match made {
        Ok(s) => s,
        Err(e) => return check_error(&e),
    };
    let mut c = Checker {
        bounds,
        angular,
        period,
        // Where the stream must come to rest: the last way point accepted,
        // unless a stop has moved the end.
        end: Some(start),
        scale: start.iter().fold(1.0f64, |m, x| m.max(x.abs())),
        prev: None,
        ticks: 0,
    };
    for op in &input.ops {
        match op {
            Op::Push {
                point,
                q,
                speed,
                tightness,
            } => {
                let w: [f64; D] = core::array::from_fn(|i| point[i].get());
                let (speed, tightness) = (speed.map(Num::get), tightness.map(Num::get));
                let r = if c.angular.is_some() {
                    s.push_oriented(&w, &q.map(Num::get), speed, tightness)
                } else {
                    s.push(&w, speed, tightness)
                };
                match r {
                    Ok(_) => {
                        c.end = Some(w);
                        c.scale = w.iter().fold(c.scale, |m, x| m.max(x.abs()));
                    }
                    Err(e) => check_error(&e),
                }
            }
            Op::Next(k) => {
                for _ in 0..=*k {
                    if !c.next(&mut s) {
                        return;
                    }
                }
            }
            Op::Stop => {
                let moving = s.status() != Status::Done;
                match s.stop() {
                    Ok(_) if moving => c.end = None,
                    Ok(_) => {}
                    Err(e) => check_error(&e),
                }
            }
        }
    }
    // Run to the end when it is within the budget.
    let left = s.time_to_end() / period;
    if input.drain && left.is_finite() && left < (MAX_TICKS - c.ticks) as f64 {
        while s.status() != Status::Done && c.next(&mut s) {}
        assert!(s.status() == Status::Done, "not done after time_to_end");
    }
}

struct Checker<const D: usize> {
    bounds: Bounds,
    angular: Option<Bounds>,
    period: f64,
    end: Option<[f64; D]>,
    scale: f64,
    prev: Option<[[f64; 3]; D]>,
    ticks: usize,
}

impl<const D: usize> Checker<D> {
    /// One set-point, checked; false when the tick budget is spent.
    fn next<B: jerkplan::stream::StreamBuffers>(&mut self, s: &mut Stream<B>) -> bool {
        if self.ticks >= MAX_TICKS {
            return false;
        }
        self.ticks += 1;
        let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        let at = || format!("t = {}: p {p:?} v {v:?} a {a:?} j {j:?}", sp.t);
        assert!(
            sp.t.is_finite()
                && p.iter()
                    .chain(&v)
                    .chain(&a)
                    .chain(&j)
                    .all(|x| x.is_finite()),
            "non-finite set-point at {}",
            at()
        );
        assert!(s.time_to_end().is_finite(), "time_to_end at {}", at());
        assert!(
            self.bounds.holds(&v, &a, &j),
            "beyond the limits at {} ({:?})",
            at(),
            self.bounds
        );
        let cur: [[f64; 3]; D] = core::array::from_fn(|i| [p[i], v[i], a[i]]);
        if let Some(prev) = &self.prev {
            assert!(
                self.bounds.continuous(prev, &cur, self.period, self.scale),
                "jump from {prev:?} at {}",
                at()
            );
        }
        self.prev = Some(cur);
        if let (Some(ang), Some(o)) = (&self.angular, s.orientation()) {
            check_angular(&o, ang, sp.t);
        }
        if sp.status == Status::Done {
            assert!(
                v.iter().chain(&a).chain(&j).all(|x| *x == 0.0),
                "done but moving at {}",
                at()
            );
            if let Some(end) = self.end {
                assert!(p == end, "done at {p:?}, not at {end:?}");
            }
        }
        true
    }
}
