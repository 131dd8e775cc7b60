//! Through mode allocates nothing (design §12, §13): a counting global
//! allocator around a through stream in arrays (pushes at random moments,
//! way points ahead up to its capacity, stops, every shape, per-axis and
//! norm limits, 1-D to 7-D), and around `plan_through`, `plan_through_norm`
//! and `plan_through_bounded` into array storage. Only the allocations of
//! the thread that runs the loop count (the test harness's own threads
//! allocate now and then, as `endurance.rs` found).

use jerkplan::motion::MotionLimits;
use jerkplan::path::AxisLimits;
use jerkplan::stream::through::{
    inscribed_limits, plan_through_bounded, ThroughLeg, ThroughStream,
};
use jerkplan::stream::Status;
use jerkplan::through::{plan_through, plan_through_norm, ThroughPiece};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations_of;

/// xorshift64*: deterministic, allocation-free, in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

const DIMS: [usize; 3] = [1, 3, 7];
const PERIOD: f64 = 0.001;

/// Simulated seconds per stream.
const SECONDS: f64 = 60.0;

/// The stream's loop at 1 kHz for `SECONDS`: a way point pushed whenever
/// under a second of motion is left (random in [-1, 1]^dim), now and then
/// a stop; the limits held at every set-point (per axis `bound`, and with
/// `norms` also `|v| ≤ norms`). Returns the way points pushed.
fn run<const N: usize>(
    s: &mut ThroughStream<[ThroughLeg; N]>,
    rng: &mut Rng,
    vmax: f64,
    norms: Option<f64>,
) -> usize {
    let dim = s.dim();
    let ticks = (SECONDS / PERIOD) as u64;
    let (mut p, mut v, mut a, mut j) = ([0.0; 7], [0.0; 7], [0.0; 7], [0.0; 7]);
    let mut w = [0.0; 7];
    let mut pushed = 0;
    for _ in 0..ticks {
        if s.status() != Status::Stopping && s.time_to_end() < 1.0 && s.queued() < N {
            for x in w.iter_mut().take(dim) {
                *x = 2.0 * rng.next() - 1.0;
            }
            if s.push(&w[..dim]).is_ok() {
                pushed += 1;
            }
        }
        if rng.next() < 1e-4 {
            s.stop().unwrap();
        }
        let d = ..dim;
        s.next(&mut p[d], &mut v[d], &mut a[d], &mut j[d]);
        let tol = 1.0 + LIMIT_RELATIVE;
        assert!(v[d].iter().all(|x| x.abs() <= vmax * tol));
        if let Some(n) = norms {
            assert!(v[d].iter().map(|x| x * x).sum::<f64>().sqrt() <= n * tol);
        }
    }
    pushed
}

#[test]
fn the_through_stream_allocates_nothing() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut pushed = 0;
    for dim in DIMS {
        for (i, shape) in Shape::ALL.into_iter().enumerate() {
            let start = [0.0; 7];
            let (v, a, j) = ([1.0; 7], [2.0; 7], [10.0; 7]);
            let per_axis =
                MotionLimits::PerAxis(AxisLimits::new(&v[..dim], &a[..dim], &j[..dim]).unwrap());
            let norm = Limits::new(1.0, 2.0, 10.0).unwrap();
            let boxed = MotionLimits::Same(inscribed_limits(&norm, dim).unwrap());
            // Made outside the count; everything after it is counted.
            let legs = [ThroughLeg::default(); 4];
            let mut a = ThroughStream::new(legs, &per_axis, PERIOD, shape, &start[..dim]).unwrap();
            let mut b = ThroughStream::new(legs, &boxed, PERIOD, shape, &start[..dim]).unwrap();
            let count = allocations_of(|| {
                pushed += run(&mut a, &mut rng, 1.0, None);
                pushed += run(&mut b, &mut rng, 1.0, Some(1.0));
            });
            assert_eq!(count, 0, "{dim}-D {} (case {i})", shape.name());
        }
    }
    // Pushes happened: the loop is not vacuous.
    assert!(pushed > 100, "{pushed}");
}

#[test]
fn the_through_planners_allocate_nothing() {
    let pts = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    let norm = Limits::new(259.0, 890.0, 8900.0).unwrap();
    let (v, a, j) = ([259.0; 2], [890.0; 2], [8900.0; 2]);
    let per_axis = MotionLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
    let mut durations = [0.0; 3];
    let count = allocations_of(|| {
        let mut storage = [ThroughPiece::default(); 4];
        durations[0] = plan_through(&pts, 2, &per_axis, Shape::ConstantJerk, &mut storage)
            .unwrap()
            .duration();
        durations[1] = plan_through_norm(&pts, 2, &norm, Shape::ConstantJerk, &mut storage)
            .unwrap()
            .duration();
        durations[2] = plan_through_bounded(&pts, 2, &per_axis, Shape::Sine, &mut storage)
            .unwrap()
            .duration();
    });
    assert_eq!(count, 0);
    assert!(durations.iter().all(|d| *d > 1.0 && d.is_finite()));
    // The counter counts: one allocation is seen.
    assert_eq!(
        allocations_of(|| drop(std::hint::black_box(vec![0u8; 8]))),
        1
    );
}
