//! One storage adaptor over every owner of memory: a stream over fixed
//! arrays, over the caller's slices and over the heap gives the same
//! set-points bit for bit; sizes are checked once, with typed errors; a
//! path that owns its storage is the path planned into the caller's slots.

use jerkplan::orientation::{Orientations, RotationPlan};
use jerkplan::path::{plan_path, PathLimits, PathOptions, WaypointPlan};
use jerkplan::storage::{
    ArrayBuffers, HeapBuffers, OrientedArrayBuffers, PlannedPath, Slices, StreamSizes,
    StreamStorage,
};
use jerkplan::stream::{Status, Stream, StreamBuffers, StreamLimits, MAX_STREAM_AXES};
use jerkplan::{Error, Field, Limits, Shape};

const DT: f64 = 0.001;
const H: f64 = std::f64::consts::FRAC_1_SQRT_2;
/// A 3-D zig-zag, pushed while the arm moves.
const POINTS: [[f64; 3]; 6] = [
    [0.0, 0.0, 0.0],
    [0.3, 0.0, 0.0],
    [0.3, 0.3, 0.0],
    [0.0, 0.3, 0.1],
    [0.0, 0.0, 0.1],
    [0.2, 0.1, 0.0],
];
const TURNS: [[f64; 4]; 6] = [
    [1.0, 0.0, 0.0, 0.0],
    [H, 0.0, 0.0, H],
    [0.0, 0.0, 0.0, 1.0],
    [0.0, H, 0.0, H],
    [-H, -H, 0.0, 0.0],
    [1.0, 0.0, 0.0, 0.0],
];

/// Every set-point (time, p, v, a, j, status, and the orientation's q and
/// |ω|² when there is one, and the way points queued) of a stream fed the zig-zag: one way point pushed
/// every 150 ticks, a stop after the fourth, the rest pushed once at rest.
fn run<B: StreamBuffers>(buffers: B, oriented: bool) -> Vec<[f64; 20]> {
    let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    let alim = Limits::new(2.0, 10.0, 100.0).unwrap();
    let mut s = if oriented {
        Stream::new_oriented(
            buffers,
            lim,
            alim,
            DT,
            Shape::Sine,
            0.05,
            &POINTS[0],
            &TURNS[0],
        )
    } else {
        Stream::new(buffers, lim, DT, Shape::Sine, 0.05, &POINTS[0])
    }
    .unwrap();
    let push = |s: &mut Stream<B>, i: usize| {
        if oriented {
            s.push_oriented(&POINTS[i], &TURNS[i], None, None).unwrap();
        } else {
            s.push(&POINTS[i], None, None).unwrap();
        }
    };
    let (mut out, mut next, mut stopped) = (Vec::new(), 1, false);
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    for tick in 0..20_000 {
        if next < POINTS.len() && tick % 150 == 0 && (!stopped || s.status() == Status::Done) {
            push(&mut s, next);
            next += 1;
            if next == 5 && !stopped {
                s.stop().unwrap();
                stopped = true;
            }
        }
        let sp = s.next(&mut p, &mut v, &mut a, &mut j);
        let o = s.orientation().unwrap_or_default();
        let mut row = [0.0; 20];
        row[0] = sp.t;
        row[1..4].copy_from_slice(&p);
        row[4..7].copy_from_slice(&v);
        row[7..10].copy_from_slice(&a);
        row[10..13].copy_from_slice(&j);
        row[13] = sp.status as u8 as f64;
        row[14..18].copy_from_slice(&o.q);
        row[18] = o.w.iter().map(|x| x * x).sum::<f64>();
        // `queued` reads through a shared reference.
        let shared: &Stream<B> = &s;
        row[19] = shared.queued() as f64;
        out.push(row);
        if next == POINTS.len() && sp.status == Status::Done {
            break;
        }
    }
    assert_eq!(s.status(), Status::Done, "the stream did not finish");
    assert_eq!(p, POINTS[5]);
    out
}

/// Bit-for-bit equality of two runs (f64 `==`, NaN never occurs).
fn assert_same(what: &str, a: &[[f64; 20]], b: &[[f64; 20]]) {
    assert_eq!(a.len(), b.len(), "{what}: set-point counts");
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(x == y, "{what}: set-point {k} differs: {x:?} vs {y:?}");
    }
}

#[test]
fn every_owner_of_memory_gives_the_same_set_points() {
    let fixed = run(ArrayBuffers::<3, 8>::new(), false);
    assert!(fixed.len() > 1000);
    assert_same(
        "heap",
        &fixed,
        &run(HeapBuffers::new(3, 8, false).unwrap(), false),
    );
    let (mut p, mut t, mut s) = (vec![0.0; 48], vec![0.0; 16], vec![f64::INFINITY; 16]);
    let mut w = vec![WaypointPlan::default(); 16];
    let slices =
        StreamStorage::<Slices>::from_parts(3, 8, &mut p, &mut t, &mut s, &mut w, &mut [], &mut [])
            .unwrap();
    assert!(!slices.oriented());
    assert_same("slices", &fixed, &run(slices, false));
    // Owned vectors are memory too.
    let vecs = StreamStorage::<VecMemory>::from_parts(
        3,
        8,
        vec![0.0; 48],
        vec![0.0; 16],
        vec![f64::INFINITY; 16],
        vec![WaypointPlan::default(); 16],
        Vec::new(),
        Vec::new(),
    )
    .unwrap();
    assert_same("vecs", &fixed, &run(vecs, false));
}

#[test]
fn every_owner_of_memory_gives_the_same_oriented_set_points() {
    let fixed = run(OrientedArrayBuffers::<3, 8>::new(), true);
    // The orientation moved: the runs compare rotations, not rest.
    assert!(fixed.iter().any(|r| r[18] != 0.0));
    assert_same(
        "heap",
        &fixed,
        &run(HeapBuffers::new(3, 8, true).unwrap(), true),
    );
    let (mut p, mut t, mut s) = ([0.0; 48], [0.0; 16], [f64::INFINITY; 16]);
    let mut w = [WaypointPlan::default(); 16];
    let (mut q, mut r) = ([0.0; 64], [RotationPlan::default(); 16]);
    let slices =
        StreamStorage::<Slices>::from_parts(3, 8, &mut p, &mut t, &mut s, &mut w, &mut q, &mut r)
            .unwrap();
    assert!(slices.oriented());
    assert_same("slices", &fixed, &run(slices, true));
}

/// A memory of `Vec`s, defined outside the crate: `Memory` is open.
enum VecMemory {}
impl jerkplan::storage::Memory for VecMemory {
    type Points = Vec<f64>;
    type PerWaypoint = Vec<f64>;
    type Plans = Vec<WaypointPlan>;
    type Quaternions = Vec<f64>;
    type Rotations = Vec<RotationPlan>;
}

#[test]
fn sizes_are_checked_once_with_typed_errors() {
    // The dimension is the start point's coordinate count, and the error
    // names the argument the Python stream takes (`start`, as corewords'
    // stream does); the window's size is `capacity`.
    let dim_error = |dim| Error::WrongLength {
        field: Field::Start,
        expected: MAX_STREAM_AXES,
        actual: dim,
    };
    assert_eq!(StreamSizes::new(0, 8, false), Err(dim_error(0)));
    assert_eq!(StreamSizes::new(17, 8, false), Err(dim_error(17)));
    assert_eq!(
        StreamSizes::new(3, 1, false),
        Err(Error::WrongLength {
            field: Field::Capacity,
            expected: 2,
            actual: 1
        })
    );
    // 2·capacity overflows; 2·capacity·dim overflows; 2·4·capacity
    // overflows only with orientations; the plan slots' bytes overflow.
    for (dim, capacity, oriented) in [
        (1, usize::MAX, false),
        (16, usize::MAX / 16, false),
        (1, usize::MAX / 4, true),
        (1, usize::MAX / 64, false),
    ] {
        assert_eq!(
            StreamSizes::new(dim, capacity, oriented),
            Err(Error::StorageTooLarge { capacity, dim }),
            "{dim} × {capacity}, oriented {oriented}"
        );
        assert_eq!(
            HeapBuffers::new(dim, capacity, oriented).unwrap_err(),
            Error::StorageTooLarge { capacity, dim }
        );
    }
    let s = StreamSizes::new(16, 5, true).unwrap();
    assert_eq!(
        (s.coordinates, s.slots, s.quaternions, s.oriented()),
        (160, 10, 40, true)
    );
    // The stream applies the same check to fixed arrays.
    let lim = StreamLimits::Norm(Limits::new(1.0, 1.0, 1.0).unwrap());
    let made = Stream::new(
        ArrayBuffers::<3, 1>::new(),
        lim,
        DT,
        Shape::Sine,
        0.0,
        &[0.0; 3],
    );
    assert_eq!(
        made.unwrap_err(),
        StreamSizes::new(3, 1, false).unwrap_err()
    );
    let made = Stream::new(
        ArrayBuffers::<17, 4>::new(),
        lim,
        DT,
        Shape::Sine,
        0.0,
        &[0.0; 17],
    );
    assert_eq!(made.unwrap_err(), dim_error(17));
}

#[test]
fn caller_slices_of_the_wrong_length_are_refused() {
    let (n, c) = (2, 3); // 2-D, 3 way points per window
    let storage = |lens: [usize; 6]| {
        let mut p = vec![0.0; lens[0]];
        let mut t = vec![0.0; lens[1]];
        let mut s = vec![0.0; lens[2]];
        let mut w = vec![WaypointPlan::default(); lens[3]];
        let mut q = vec![0.0; lens[4]];
        let mut r = vec![RotationPlan::default(); lens[5]];
        StreamStorage::<Slices>::from_parts(n, c, &mut p, &mut t, &mut s, &mut w, &mut q, &mut r)
            .map(|b| b.sizes())
    };
    let good = [12, 6, 6, 6, 24, 6];
    assert!(storage(good).is_ok());
    assert!(storage([12, 6, 6, 6, 0, 0]).is_ok_and(|s| !s.oriented()));
    for i in 0..6 {
        let mut lens = good;
        lens[i] += 1;
        assert_eq!(
            storage(lens),
            Err(Error::WrongLength {
                field: Field::Storage,
                expected: good[i],
                actual: good[i] + 1
            }),
            "buffer {i}"
        );
    }
    // Quaternions without rotation slots (or the reverse) is half an
    // orientation storage.
    assert!(storage([12, 6, 6, 6, 24, 0]).is_err());
    assert!(storage([12, 6, 6, 6, 0, 6]).is_err());
}

#[test]
fn a_planned_path_owning_its_storage_is_the_path_planned_into_slots() {
    let pts: Vec<f64> = POINTS.iter().flatten().copied().collect();
    let lim = PathLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
    let opts = PathOptions {
        tightness: 0.05,
        ..PathOptions::default()
    };
    let mut slots = [WaypointPlan::default(); 6];
    let reference = plan_path(&pts, 3, &lim, &opts, &mut slots).unwrap();
    let planned = PlannedPath::plan(&pts, 3, &lim, &opts, None).unwrap();
    let path = planned.path();
    assert_eq!((planned.dim(), planned.points()), (3, &pts[..]));
    assert!(planned.rotations().is_none());
    assert_eq!(path.duration(), reference.duration());
    let slots_planned: Vec<WaypointPlan> = (0..6)
        .filter_map(|i| reference.waypoint(i).copied())
        .collect();
    assert_eq!(planned.plans(), &slots_planned[..]);
    let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let (mut q, mut w, mut b, mut k) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    for i in 0..=1000 {
        let t = reference.duration() * f64::from(i) / 1000.0;
        let piece = path.at(t, &mut p, &mut v, &mut a, &mut j);
        assert_eq!(piece, reference.at(t, &mut q, &mut w, &mut b, &mut k));
        assert_eq!((p, v, a, j), (q, w, b, k), "t = {t}");
    }
    // With orientations: rotation slots too; errors are the planner's.
    let qs: Vec<f64> = TURNS.iter().flatten().copied().collect();
    let o = Orientations {
        quaternions: &qs,
        limits: Limits::new(2.0, 10.0, 100.0).unwrap(),
    };
    let oriented = PlannedPath::plan(&pts, 3, &lim, &opts, Some(&o)).unwrap();
    assert_eq!(oriented.rotations().map(<[_]>::len), Some(6));
    assert!(oriented.path().orientation_at(0.5).is_some());
    assert_eq!(
        PlannedPath::plan(&pts[..3], 3, &lim, &opts, None).unwrap_err(),
        Error::TooFewWaypoints { count: 1 }
    );
    assert!(PlannedPath::plan(&pts, 0, &lim, &opts, None).is_err());
}
