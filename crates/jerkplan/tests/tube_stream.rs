//! The tube stream (design §15): pushed everything first it plays
//! `plan_tube_bounded` exactly, set-point by set-point; pushed while moving
//! it keeps the limits, stays inside the tube around the way points
//! received (at every set-point, and between them by each corner's proven
//! bound) and ends exactly at the last way point at rest; `stop()` stops
//! along the path inside the tube; the errors; nothing allocates.
//!
//! `cargo test --release -p jerkplan --test tube_stream -- --nocapture`
//! prints the bounded rule's durations against `plan_tube`'s.

use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::stream::tube::{plan_tube_bounded, TubeStream};
use jerkplan::stream::{PushOutcome, Status};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::tube::{plan_tube, TubePiece, TubePieceKind};
use jerkplan::{Error, Field, Limits, Shape};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

#[path = "common/tube.rs"]
mod tube_checks;
use tube_checks::circle;

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Set on the thread whose allocations count (the harness's own
    /// threads allocate now and then). `const`, no destructor: reading it
    /// never allocates.
    static COUNTED: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTED.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

const PERIOD: f64 = 0.001;
const SLACK: f64 = 1.0 + LIMIT_RELATIVE;

/// The thesis §5.2 path (mm) and its limits (mm/s, mm/s², mm/s³).
const THESIS: [f64; 10] = [
    10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
];
const THESIS_LIMITS: [f64; 3] = [259.0, 890.0, 8900.0];

/// Deterministic random numbers in [-1, 1] (xorshift64).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// Per-axis limits of `dim` axes, different per axis.
fn axis_limits(dim: usize) -> [Vec<f64>; 3] {
    let v = (0..dim).map(|k| 1.0 + 0.25 * k as f64).collect();
    let a = (0..dim).map(|k| 2.0 + 0.5 * (k % 3) as f64).collect();
    let j = (0..dim).map(|k| 10.0 + 5.0 * (k % 2) as f64).collect();
    [v, a, j]
}

fn distance_to_polyline(x: &[f64], pts: &[f64], dim: usize) -> f64 {
    let n = pts.len() / dim;
    if n == 1 {
        return norm(&(0..dim).map(|k| x[k] - pts[k]).collect::<Vec<_>>());
    }
    let mut best = f64::INFINITY;
    for i in 0..n - 1 {
        let a = &pts[i * dim..(i + 1) * dim];
        let b = &pts[(i + 1) * dim..(i + 2) * dim];
        let ab: Vec<f64> = (0..dim).map(|k| b[k] - a[k]).collect();
        let ax: Vec<f64> = (0..dim).map(|k| x[k] - a[k]).collect();
        let den: f64 = ab.iter().map(|v| v * v).sum();
        let t = (ax.iter().zip(&ab).map(|(p, q)| p * q).sum::<f64>() / den).clamp(0.0, 1.0);
        let d: f64 = (0..dim)
            .map(|k| (ax[k] - t * ab[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        best = best.min(d);
    }
    best
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The limits a set-point must keep: the norm's three, or per axis.
#[derive(Clone)]
enum Bounds {
    Norm([f64; 3]),
    Axis([Vec<f64>; 3]),
}

impl Bounds {
    fn path(&self) -> PathLimits<'_> {
        match self {
            Bounds::Norm([v, a, j]) => PathLimits::Norm(Limits::new(*v, *a, *j).unwrap()),
            Bounds::Axis([v, a, j]) => PathLimits::PerAxis(AxisLimits::new(v, a, j).unwrap()),
        }
    }

    fn check(&self, s: &Set) {
        match self {
            Bounds::Norm([v, a, j]) => {
                assert!(norm(&s.v) <= v * SLACK, "|v| at {}", s.t);
                assert!(norm(&s.a) <= a * SLACK, "|a| at {}", s.t);
                assert!(norm(&s.j) <= j * SLACK, "|j| at {}", s.t);
            }
            Bounds::Axis([v, a, j]) => {
                for k in 0..s.p.len() {
                    assert!(s.v[k].abs() <= v[k] * SLACK, "v{k} at {}", s.t);
                    assert!(s.a[k].abs() <= a[k] * SLACK, "a{k} at {}", s.t);
                    assert!(s.j[k].abs() <= j[k] * SLACK, "j{k} at {}", s.t);
                }
            }
        }
    }

    /// The largest step of p, v, a between two set-points the limits allow.
    fn steps(&self) -> [f64; 3] {
        match self {
            Bounds::Norm([v, a, j]) => [*v, *a, *j].map(|x| x * PERIOD * SLACK),
            Bounds::Axis([v, a, j]) => [norm(v), norm(a), norm(j)].map(|x| x * PERIOD * SLACK),
        }
    }
}

#[derive(Clone, Debug)]
struct Set {
    t: f64,
    status: Status,
    p: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
}

type Stream = TubeStream<Vec<TubePiece>>;

fn next(s: &mut Stream) -> Set {
    let d = s.dim();
    let (mut p, mut v, mut a, mut j) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
    let sp = s.next(&mut p, &mut v, &mut a, &mut j);
    Set {
        t: sp.t,
        status: sp.status,
        p,
        v,
        a,
        j,
    }
}

fn stream(b: &Bounds, shape: Shape, tol: f64, start: &[f64], capacity: usize) -> Stream {
    TubeStream::new(
        vec![TubePiece::default(); capacity],
        &b.path(),
        PERIOD,
        shape,
        tol,
        start,
    )
    .unwrap()
}

/// Pushes everything, then plays the stream against `plan_tube_bounded`
/// bit for bit, checking the tube and the limits at every set-point;
/// returns (bounded, plan_tube, stopping) durations and the bounded
/// plan's curved corners.
fn pushed_first(pts: &[f64], dim: usize, b: &Bounds, shape: Shape, tol: f64) -> ([f64; 3], usize) {
    let n = pts.len() / dim;
    let lim = b.path();
    let mut storage = vec![TubePiece::default(); 2 * n - 3];
    let offline = plan_tube_bounded(pts, dim, &lim, shape, tol, &mut storage).unwrap();
    let mut full = vec![TubePiece::default(); 2 * n - 3];
    let full = plan_tube(pts, dim, &lim, shape, tol, &mut full).unwrap();
    assert!(offline.duration() <= offline.stop_duration());
    for c in offline.corners() {
        assert!(c.deviation() <= c.deviation_bound() && c.deviation_bound() <= tol);
    }
    let mut s = stream(b, shape, tol, &pts[..dim], 2 * (n - 1));
    for i in 1..n {
        let o = s.push(&pts[i * dim..(i + 1) * dim]).unwrap();
        assert!((i == 1) == (o == PushOutcome::FromRest), "push {i}: {o:?}");
    }
    assert_eq!(s.queued(), n - 1);
    assert_eq!(s.time_to_end(), offline.duration());
    let (mut p, mut v, mut a, mut j) = (
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
    );
    let mut count = 0u64;
    loop {
        let sp = next(&mut s);
        assert_eq!(sp.t, count as f64 * PERIOD);
        count += 1;
        if sp.t >= offline.duration() {
            assert_eq!(sp.status, Status::Done);
            assert_eq!(sp.p, &pts[(n - 1) * dim..]);
            assert!(sp.v.iter().chain(&sp.a).chain(&sp.j).all(|x| *x == 0.0));
            break;
        }
        assert_eq!(sp.status, Status::Moving);
        offline.at(sp.t, &mut p, &mut v, &mut a, &mut j);
        // Bit for bit: the same pieces, started at the same times.
        assert_eq!(
            (&sp.p, &sp.v, &sp.a, &sp.j),
            (&p, &v, &a, &j),
            "t = {}",
            sp.t
        );
        let d = distance_to_polyline(&sp.p, pts, dim);
        assert!(d <= tol * SLACK, "left the tube at {}: {d}", sp.t);
        b.check(&sp);
    }
    let curved = offline.corners().filter(|c| c.curved()).count();
    (
        [offline.duration(), full.duration(), offline.stop_duration()],
        curved,
    )
}

#[test]
fn pushed_first_is_the_bounded_plan_exactly() {
    let mut rng = Rng(0x2545_F491_4F6C_DD1D);
    let mut ratios = Vec::new();
    let mut curved = 0;
    for dim in 2..=7 {
        for case in 0..2 {
            let n = 6;
            let pts: Vec<f64> = (0..n * dim).map(|_| 5.0 * rng.next()).collect();
            let b = if case == 0 {
                Bounds::Axis(axis_limits(dim))
            } else {
                Bounds::Norm([1.0, 2.0, 10.0])
            };
            let shape = Shape::ALL[(dim + case) % 3];
            for tol in [0.05, 0.5] {
                let ([bounded, full, stop], c) = pushed_first(&pts, dim, &b, shape, tol);
                assert!(bounded < stop, "no corner passed moving");
                curved += c;
                ratios.push((dim, case, shape, tol, bounded / full, bounded / stop));
            }
        }
    }
    for r in &ratios {
        println!(
            "{}-D {} {:?} δ = {}: bounded/plan_tube {:.4}, bounded/stopping {:.4}",
            r.0,
            ["per axis", "norm"][r.1],
            r.2,
            r.3,
            r.4,
            r.5
        );
    }
    let q: Vec<f64> = ratios.iter().map(|r| r.4).collect();
    println!(
        "random paths, bounded/plan_tube: mean {:.4}, best {:.4}, worst {:.4}",
        q.iter().sum::<f64>() / q.len() as f64,
        q.iter().cloned().fold(f64::INFINITY, f64::min),
        q.iter().cloned().fold(0.0, f64::max)
    );
    // The curved corners of design §14's step 7 are chosen, and played
    // (checked above like every corner).
    println!("curved corners chosen: {curved}");
    assert!(curved > 0);
}

#[test]
fn thesis_path_bounded_against_plan_tube() {
    let [vm, am, jm] = THESIS_LIMITS;
    let axis = [vec![vm; 2], vec![am; 2], vec![jm; 2]];
    let mut ratios = Vec::new();
    for (name, b) in [
        ("norm", Bounds::Norm(THESIS_LIMITS)),
        ("per axis", Bounds::Axis(axis)),
    ] {
        for tol in [1.0, 3.3, 5.0, 10.0] {
            for shape in Shape::ALL {
                let ([bounded, full, stop], _) = pushed_first(&THESIS, 2, &b, shape, tol);
                println!(
                    "§5.2 {name} δ = {tol} {shape:?}: bounded {bounded:.4} s, plan_tube \
                     {full:.4} s ({:.4}×), stopping {stop:.4} s",
                    bounded / full
                );
                ratios.push(bounded / full);
                // Constant jerk passes every corner moving; `sine` at
                // δ = 1 under the norm limits stops at all three, as
                // plan_tube does.
                assert!(bounded <= stop);
                if shape == Shape::ConstantJerk {
                    assert!(bounded < stop);
                }
            }
        }
    }
    println!(
        "§5.2, bounded/plan_tube: mean {:.4}, worst {:.4}",
        ratios.iter().sum::<f64>() / ratios.len() as f64,
        ratios.iter().cloned().fold(0.0, f64::max)
    );
}

/// Design §15, step 6: on the thesis path at δ = 1 (constant-jerk) a push
/// chooses corners of turning acceleration, pushed first (the bounded plan,
/// checked bit for bit by `pushed_first`) and while moving, where the line
/// into one is re-planned from the arm's state; the tube, the limits and
/// p, v, a continuity hold at every set-point, and a stop in such a corner
/// finishes it and stops on the line after it.
#[test]
fn corners_of_turning_acceleration_streamed() {
    let [vm, am, jm] = THESIS_LIMITS;
    let axis = [vec![vm; 2], vec![am; 2], vec![jm; 2]];
    for b in [Bounds::Norm(THESIS_LIMITS), Bounds::Axis(axis)] {
        let tol = 1.0;
        let lim = b.path();
        let mut storage = vec![TubePiece::default(); 7];
        let offline =
            plan_tube_bounded(&THESIS, 2, &lim, Shape::ConstantJerk, tol, &mut storage).unwrap();
        let turning = offline.corners().filter(|c| c.turning()).count();
        println!("§5.2 δ = 1 pushed first: {turning} corners of turning acceleration");
        assert!(turning > 0);
        let ([bounded, _, stop], _) = pushed_first(&THESIS, 2, &b, Shape::ConstantJerk, tol);
        assert!(bounded < stop);
        let mut ends = Vec::new();
        for lead in [0.0, 0.2, 0.4, 0.8, 1.5, 10.0] {
            // Counts the corners of turning acceleration planned after each
            // push, and which ones followed a re-plan from the arm's state.
            let mut s = stream(&b, Shape::ConstantJerk, tol, &THESIS[..2], 8);
            let (mut pushed, mut seen, mut prev) = (1, 0, None::<Set>);
            let steps = b.steps();
            loop {
                while pushed < 5 && s.time_to_end() <= lead {
                    s.push(&THESIS[2 * pushed..2 * pushed + 2]).unwrap();
                    pushed += 1;
                    seen += s.pieces().filter(|p| p.turning()).count();
                    for p in s.pieces() {
                        assert!(p.deviation_bound() <= tol);
                    }
                }
                let sp = next(&mut s);
                let d = distance_to_polyline(&sp.p, &THESIS[..2 * pushed], 2);
                assert!(d <= tol * SLACK, "left the tube at {}: {d}", sp.t);
                b.check(&sp);
                if let Some(q) = &prev {
                    for (k, step) in steps.iter().enumerate() {
                        let (x, y) = [(&sp.p, &q.p), (&sp.v, &q.v), (&sp.a, &q.a)][k];
                        let dx: Vec<f64> = x.iter().zip(y).map(|(a, b)| a - b).collect();
                        assert!(norm(&dx) <= *step, "step {k} at {}", sp.t);
                    }
                }
                if sp.status == Status::Done && pushed == 5 {
                    assert_eq!(sp.p, &THESIS[8..]);
                    break;
                }
                prev = Some(sp);
            }
            println!(
                "§5.2 δ = 1 lead {lead} s: ends at {:.4} s (pushed first {bounded:.4} s), \
                 {seen} corners of turning acceleration held (summed over the pushes)",
                s.time()
            );
            ends.push(s.time());
        }
        // Never slower than pushing at rest only.
        assert!(ends.iter().all(|e| *e <= ends[0]), "{ends:?}");
        // A stop inside the first corner of turning acceleration finishes it
        // and stops on the line after it, inside the tube.
        let mut s = stream(&b, Shape::ConstantJerk, tol, &THESIS[..2], 8);
        for i in 1..5 {
            s.push(&THESIS[2 * i..2 * i + 2]).unwrap();
        }
        let c = *s.pieces().find(|p| p.turning()).unwrap();
        while s.time() < c.start() + 0.5 * c.duration() {
            next(&mut s);
        }
        assert!(s.pieces().next().unwrap().turning());
        s.stop().unwrap();
        let end = play_stop(&mut s, &b, &THESIS, 2, tol);
        assert!(end.t >= c.start() + c.duration());
    }
}

/// Pushes each way point once fewer than `lead` seconds of motion are
/// left (or at rest), checks every set-point; returns (pushes that passed
/// the previous way point moving, end time).
fn run_while_moving(
    pts: &[f64],
    dim: usize,
    b: &Bounds,
    shape: Shape,
    tol: f64,
    lead: f64,
) -> (usize, f64) {
    run_while_moving_in(pts, dim, b, shape, tol, lead, 6)
}

/// [`run_while_moving`] with storage for `capacity` pieces.
fn run_while_moving_in(
    pts: &[f64],
    dim: usize,
    b: &Bounds,
    shape: Shape,
    tol: f64,
    lead: f64,
    capacity: usize,
) -> (usize, f64) {
    let n = pts.len() / dim;
    let mut s = stream(b, shape, tol, &pts[..dim], capacity);
    let mut pushed = 1;
    let mut passing = 0;
    let mut prev: Option<Set> = None;
    let steps = b.steps();
    loop {
        while pushed < n && (s.time_to_end() <= lead || s.status() == Status::Done) {
            match s.push(&pts[pushed * dim..(pushed + 1) * dim]) {
                Ok(PushOutcome::Blended) => passing += 1,
                Ok(_) => {}
                Err(Error::WindowFull { capacity: c }) if c == capacity => break,
                Err(e) => panic!("{e:?}"),
            }
            pushed += 1;
            // Between set-points: every corner planned so far within its
            // proven bound, every line on its segment within the tube.
            for p in s.pieces() {
                assert!(p.deviation_bound() <= tol, "{:?}", p.kind());
            }
        }
        let sp = next(&mut s);
        let received = &pts[..pushed * dim];
        let d = distance_to_polyline(&sp.p, received, dim);
        assert!(d <= tol * SLACK, "left the tube at {}: {d}", sp.t);
        b.check(&sp);
        if let Some(q) = &prev {
            // Continuity across every re-plan.
            let dp: Vec<f64> = (0..dim).map(|k| sp.p[k] - q.p[k]).collect();
            let dv: Vec<f64> = (0..dim).map(|k| sp.v[k] - q.v[k]).collect();
            let da: Vec<f64> = (0..dim).map(|k| sp.a[k] - q.a[k]).collect();
            assert!(norm(&dp) <= steps[0], "p step at {}", sp.t);
            assert!(norm(&dv) <= steps[1], "v step at {}", sp.t);
            assert!(norm(&da) <= steps[2], "a step at {}", sp.t);
        }
        if sp.status == Status::Done && pushed == n {
            assert_eq!(sp.p, &pts[(n - 1) * dim..]);
            assert!(sp.v.iter().chain(&sp.a).all(|x| *x == 0.0));
            break;
        }
        prev = Some(sp);
    }
    (passing, s.time())
}

#[test]
fn pushes_while_moving_keep_the_limits_and_the_tube() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    // Pushes that passed the previous way point, [lead 1.5 s (re-planned
    // from the arm's state on the line), lead 10 s]. At 0.3 s the arm is
    // mostly in its last deceleration into the way point.
    let mut passing_by_lead = [0, 0];
    for dim in [2, 3, 7] {
        let pts: Vec<f64> = (0..7 * dim).map(|_| 2.0 * rng.next()).collect();
        for (k, b) in [
            Bounds::Axis(axis_limits(dim)),
            Bounds::Norm([1.0, 2.0, 10.0]),
        ]
        .iter()
        .enumerate()
        {
            let shape = Shape::ALL[(dim + k) % 3];
            let mut ends = Vec::new();
            let mut storage = vec![TubePiece::default(); 2 * 7 - 3];
            let first = plan_tube_bounded(&pts, dim, &b.path(), shape, 0.1, &mut storage)
                .unwrap()
                .duration();
            println!("{dim}-D {shape:?} pushed first: ends at {first:.3} s");
            for lead in [0.0, 0.3, 1.5, 10.0] {
                let (passing, end) = run_while_moving(&pts, dim, b, shape, 0.1, lead);
                if lead == 0.0 {
                    assert_eq!(passing, 0, "pushed at rest only: stops everywhere");
                }
                println!("{dim}-D {shape:?} lead {lead}: {passing} passing, ends at {end:.3} s");
                if lead == 1.5 {
                    passing_by_lead[0] += passing;
                } else if lead == 10.0 {
                    passing_by_lead[1] += passing;
                }
                ends.push(end);
            }
            assert!(ends.iter().skip(1).all(|e| *e <= ends[0]), "{ends:?}");
        }
    }
    println!("passing pushes: {passing_by_lead:?} (lead 1.5 s, 10 s)");
    assert!(passing_by_lead.iter().all(|n| *n > 0));
}

/// Plays `s` to rest after a stop, checking the limits, the tube around
/// `pts` and that the motion only stops; returns the set-point at rest.
fn play_stop(s: &mut Stream, b: &Bounds, pts: &[f64], dim: usize, tol: f64) -> Set {
    assert_eq!(s.status(), Status::Stopping);
    assert_eq!(s.queued(), 0);
    assert_eq!(s.push(&[9.0; 2][..dim]), Err(Error::Stopping));
    loop {
        let sp = next(s);
        b.check(&sp);
        assert!(distance_to_polyline(&sp.p, pts, dim) <= tol * SLACK);
        if sp.status == Status::Done {
            assert!(sp.v.iter().chain(&sp.a).chain(&sp.j).all(|x| *x == 0.0));
            return sp;
        }
        assert_eq!(sp.status, Status::Stopping);
    }
}

#[test]
fn stop_stays_on_the_path_and_in_the_tube() {
    let b = Bounds::Norm([1.0, 2.0, 10.0]);
    let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 2.0, 1.0];
    let tol = 0.1;
    let start = |ticks: usize| {
        let mut s = stream(&b, Shape::ConstantJerk, tol, &pts[..2], 8);
        for i in 1..4 {
            s.push(&pts[2 * i..2 * i + 2]).unwrap();
        }
        for _ in 0..ticks {
            next(&mut s);
        }
        s
    };
    let corner_start = start(0).pieces().nth(1).unwrap().start();
    assert!(corner_start > 0.5);
    // On the first line, moving: the 1-D quickest stop along it, on the
    // segment (y = 0) and before the corner.
    let mut s = start(500);
    s.stop().unwrap();
    let end = play_stop(&mut s, &b, &pts, 2, tol);
    assert_eq!(end.p[1], 0.0);
    assert!(end.p[0] > 0.0 && end.p[0] < 1.0 + tol);
    // From rest where it stopped, on to a new way point.
    assert_eq!(s.push(&[0.0, 0.0]), Ok(PushOutcome::FromRest));
    while next(&mut s).status != Status::Done {}
    assert_eq!(next(&mut s).p, [0.0, 0.0]);
    // In the corner: it is finished, the arm stops on the next line (x = 1).
    let ticks = (corner_start / PERIOD) as usize + 5;
    let mut s = start(ticks);
    assert_eq!(s.pieces().next().unwrap().kind(), TubePieceKind::Corner);
    s.stop().unwrap();
    let end = play_stop(&mut s, &b, &pts, 2, tol);
    assert!((end.p[0] - 1.0).abs() < 1e-12 && end.p[1] > 0.0 && end.p[1] < 1.0);
    // At rest it does nothing.
    let mut s = stream(&b, Shape::Sine, tol, &[0.0, 0.0], 2);
    s.stop().unwrap();
    assert_eq!(s.status(), Status::Done);
}

#[test]
fn errors() {
    let b = Bounds::Norm([1.0, 2.0, 10.0]);
    let lim = b.path();
    let new = |tol: f64, cap: usize, start: &[f64]| {
        TubeStream::new(
            vec![TubePiece::default(); cap],
            &lim,
            PERIOD,
            Shape::Sine,
            tol,
            start,
        )
        .map(|_| ())
    };
    assert!(matches!(
        new(f64::NAN, 4, &[0.0]),
        Err(Error::NotFinite {
            field: Field::Tolerance,
            ..
        })
    ));
    assert!(matches!(
        new(0.0, 4, &[0.0]),
        Err(Error::NotPositive {
            field: Field::Tolerance,
            ..
        })
    ));
    assert!(matches!(
        new(0.1, 1, &[0.0]),
        Err(Error::WrongLength {
            field: Field::Capacity,
            ..
        })
    ));
    assert!(matches!(
        new(0.1, 4, &[]),
        Err(Error::WrongLength {
            field: Field::Dimension,
            ..
        })
    ));
    assert!(matches!(
        new(0.1, 4, &[f64::INFINITY]),
        Err(Error::NotFiniteAt {
            field: Field::Start,
            ..
        })
    ));
    let axis = [vec![1.0; 3], vec![2.0; 3], vec![10.0; 3]];
    let per_axis = PathLimits::PerAxis(AxisLimits::new(&axis[0], &axis[1], &axis[2]).unwrap());
    assert!(matches!(
        TubeStream::new(
            vec![TubePiece::default(); 4],
            &per_axis,
            PERIOD,
            Shape::Sine,
            0.1,
            &[0.0, 0.0]
        ),
        Err(Error::WrongLength {
            field: Field::Limits,
            expected: 2,
            actual: 3
        })
    ));
    let mut s = stream(&b, Shape::Sine, 0.1, &[0.0, 0.0], 4);
    assert!(matches!(
        s.push(&[1.0]),
        Err(Error::WrongLength {
            field: Field::Point,
            ..
        })
    ));
    assert!(matches!(
        s.push(&[1.0, f64::NAN]),
        Err(Error::NotFiniteAt {
            field: Field::Point,
            index: 1,
            ..
        })
    ));
    assert_eq!(s.push(&[0.0, 0.0]), Err(Error::RepeatsPrevious));
    assert_eq!(s.push(&[1.0, 0.0]), Ok(PushOutcome::FromRest));
    assert_eq!(s.push(&[1.0, 0.0]), Err(Error::RepeatsPrevious));
    s.push(&[1.0, 1.0]).unwrap();
    // Four pieces: two way points ahead; the third is refused, nothing
    // changed.
    let before = s.time_to_end();
    assert_eq!(s.push(&[2.0, 1.0]), Err(Error::WindowFull { capacity: 4 }));
    assert_eq!(s.time_to_end(), before);
    // The offline rule's own checks are plan_tube's.
    let mut storage = [TubePiece::default(); 1];
    assert!(matches!(
        plan_tube_bounded(
            &[0.0, 0.0, 1.0, 0.0],
            2,
            &lim,
            Shape::Sine,
            -1.0,
            &mut storage
        ),
        Err(Error::NotPositive {
            field: Field::Tolerance,
            ..
        })
    ));
    assert!(matches!(
        plan_tube_bounded(&[0.0, 1.0, 2.0], 1, &lim, Shape::Sine, 0.1, &mut storage),
        Err(Error::WrongLength {
            field: Field::Storage,
            expected: 3,
            actual: 1
        })
    ));
}

#[test]
fn streaming_allocates_nothing() {
    let b = Bounds::Norm([1.0, 2.0, 10.0]);
    let lim = b.path();
    let mut rng = Rng(0x1234_5678_9ABC_DEF1);
    let pts: Vec<f64> = (0..40 * 3).map(|_| rng.next()).collect();
    // Storage on the stack: an array.
    let mut s = TubeStream::new(
        [TubePiece::default(); 6],
        &lim,
        PERIOD,
        Shape::Smooth,
        0.05,
        &pts[..3],
    )
    .unwrap();
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let mut pushed = 1;
    let mut ticks = 0u64;
    COUNTED.with(|c| c.set(true));
    while pushed < 40 || s.status() != Status::Done {
        if pushed < 40 && s.queued() < 2 && s.push(&pts[pushed * 3..pushed * 3 + 3]).is_ok() {
            pushed += 1;
        }
        s.next(&mut p, &mut v, &mut a, &mut j);
        ticks += 1;
        if ticks == 3000 {
            s.stop().unwrap();
        }
    }
    COUNTED.with(|c| c.set(false));
    assert_eq!(ALLOCATIONS.load(Ordering::Relaxed), 0);
    assert!(ticks > 3000);
}

#[test]
fn garbage_never_panics() {
    const VALUES: [f64; 10] = [
        f64::NAN,
        f64::INFINITY,
        0.0,
        -0.0,
        5e-324,
        1e-300,
        1e300,
        f64::MAX,
        1.0,
        -1.0,
    ];
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut bits = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    for case in 0..120 {
        let dim = 1 + (bits() % 3) as usize;
        let mut pick = |ordinary: bool| {
            let r = bits();
            if ordinary || r % 4 != 0 {
                ((r >> 11) % 9) as f64 / 2.0 - 2.0
            } else {
                VALUES[(r >> 3) as usize % VALUES.len()]
            }
        };
        let clean = case % 2 == 0;
        let lim: Vec<f64> = (0..3).map(|_| pick(clean).abs() + 0.1).collect();
        let tol = if clean { 0.05 } else { pick(false) };
        let start: Vec<f64> = (0..dim).map(|_| pick(true)).collect();
        let Ok(l) = Limits::new(lim[0], lim[1], lim[2]) else {
            continue;
        };
        let Ok(mut s) = TubeStream::new(
            vec![TubePiece::default(); 4],
            &PathLimits::Norm(l),
            0.01,
            Shape::ALL[case % 3],
            tol,
            &start,
        ) else {
            continue;
        };
        let (mut p, mut v, mut a, mut j) = (
            vec![0.0; dim],
            vec![0.0; dim],
            vec![0.0; dim],
            vec![0.0; dim],
        );
        for step in 0..400 {
            if step % 37 == 0 {
                let w: Vec<f64> = (0..dim).map(|_| pick(clean)).collect();
                let _ = s.push(&w);
            }
            if step == 300 {
                let _ = s.stop();
            }
            s.next(&mut p, &mut v, &mut a, &mut j);
            assert!(p
                .iter()
                .chain(&v)
                .chain(&a)
                .chain(&j)
                .all(|x| x.is_finite()));
        }
    }
}

#[test]
fn dense_circle_streamed_as_a_spline() {
    // Design §15, dense runs: pushed first, the stream plays
    // `plan_tube_bounded` bit for bit, inside the tube and the limits at
    // every set-point, and passes the way points at speed, within 1.2× of
    // `plan_tube`'s spline (regression bound; measured 1.109× constant-jerk).
    let pts = circle(513);
    let b = Bounds::Norm([1.0, 2.0, 10.0]);
    let tol = 1e-3;
    let mut ratios = Vec::new();
    for shape in Shape::ALL {
        let ([bounded, full, stop], _) = pushed_first(&pts, 2, &b, shape, tol);
        println!(
            "circle, 513 points, {shape:?}: bounded {bounded:.4} s, plan_tube {full:.4} s \
             ({:.4}×), stopping {stop:.4} s",
            bounded / full
        );
        assert!(bounded < 0.06 * stop);
        ratios.push(bounded / full);
        // Pushed while moving, storage for 200 way points ahead, each way
        // point pushed once fewer than `lead` seconds of motion are left:
        // the checks of `run_while_moving` at every set-point, and the
        // speed kept once the lead covers a braking (about 1.2 s here;
        // regression bounds, measured at 1.5 s 4.7–9.4 % later than pushed
        // first, at 3 s on its tick).
        for (lead, slower) in [(1.5, 1.12), (3.0, 1.001)] {
            let (passing, end) = run_while_moving_in(&pts, 2, &b, shape, tol, lead, 400);
            println!("circle {shape:?} lead {lead} s: {passing} passing, ends at {end:.3} s");
            assert!(
                passing >= 509 && end <= slower * bounded + PERIOD,
                "{passing} {end}"
            );
        }
    }
    assert!(ratios.iter().all(|r| *r <= 1.2), "{ratios:?}");
    // Per axis (1 / 2 / 10 on each): the same checks, pushed first.
    let axis = Bounds::Axis([vec![1.0; 2], vec![2.0; 2], vec![10.0; 2]]);
    let ([bounded, full, stop], _) = pushed_first(&pts, 2, &axis, Shape::ConstantJerk, tol);
    println!(
        "circle per axis ConstantJerk: bounded {bounded:.4} s, plan_tube {full:.4} s ({:.4}×), \
         stopping {stop:.4} s",
        bounded / full
    );
    assert!(bounded < 0.06 * stop);
}

#[test]
fn dense_random_walks_stay_in_the_tube_and_the_limits() {
    // Seeded random walks of 80 way points, steps 0.01–0.03 turning by at
    // most 20° (dense under vmax 1, amax 2; design §15, dense runs), 2-D
    // and 3-D, both kinds of limits, every shape: pushed first (bit for
    // bit against `plan_tube_bounded`, the tube and the limits at every
    // set-point) and while moving with 2 s of motion left (the tube of the
    // way points received, the limits and p, v, a continuity at every
    // set-point, the exact end at rest).
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let tol = 2e-3;
    for dim in [2, 3] {
        for case in 0..2 {
            let b = if case == 0 {
                Bounds::Axis(axis_limits(dim))
            } else {
                Bounds::Norm([1.0, 2.0, 10.0])
            };
            let shape = Shape::ALL[(dim + case) % 3];
            let mut dir: Vec<f64> = (0..dim).map(|_| rng.next()).collect();
            let mut pts = vec![0.0; dim];
            for _ in 1..80 {
                // Turn by at most 20°: a random perpendicular nudge.
                let n = norm(&dir);
                dir.iter_mut().for_each(|x| *x /= n);
                let mut perp: Vec<f64> = (0..dim).map(|_| rng.next()).collect();
                let along: f64 = perp.iter().zip(&dir).map(|(p, d)| p * d).sum();
                perp.iter_mut().zip(&dir).for_each(|(p, d)| *p -= along * d);
                let np = norm(&perp).max(1e-9);
                let turn = 0.35 * rng.next().abs();
                for (d, p) in dir.iter_mut().zip(&perp) {
                    *d += turn.tan() * p / np;
                }
                let n = norm(&dir);
                let step = 0.02 + 0.01 * rng.next();
                let last: Vec<f64> = pts[pts.len() - dim..].to_vec();
                pts.extend(last.iter().zip(&dir).map(|(x, d)| x + step * d / n));
            }
            let ([bounded, full, stop], _) = pushed_first(&pts, dim, &b, shape, tol);
            let (passing, end) = run_while_moving_in(&pts, dim, &b, shape, tol, 2.0, 200);
            println!(
                "{dim}-D {} {shape:?}: bounded {bounded:.4} s, plan_tube {full:.4} s, \
                 stopping {stop:.4} s; moving: {passing} passing, ends at {end:.3} s",
                ["per axis", "norm"][case]
            );
            // Never slower than stopping; not a speed target: the window's
            // one profile is capped by its tightest span, and a tighter
            // place ahead than the speed reached ends the run (design §15).
            assert!(bounded < stop && passing > 0);
        }
    }
}
