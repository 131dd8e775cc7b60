//! The C ABI (crates/jerkplan-c), called as C calls it: arbitrary sequences
//! of plan / query / push / next / stop / free on segment, path and stream
//! handles, with NULL where the ABI accepts it (outputs not wanted, `msg`,
//! count queries, NULL handles) and where it must refuse it (inputs, `out`),
//! handles of the wrong kind, wrong dimensions, too-small and too-large
//! buffers and lengths whose byte size overflows. Every buffer is as large
//! as the call says (that is C's side of the contract); everything the ABI
//! promises back is checked:
//!
//! - statuses are known codes; `*out` is a handle exactly on `JP_OK`;
//! - `msg` is NUL-terminated within `msg_len`, untouched past it, and
//!   empty on success;
//! - a planned segment is the core's, control point for control point, and
//!   a refusal has the core's code (the binding only translates);
//! - set-points and samples are finite and within the limits; a path ends
//!   exactly on its last way point; count queries agree with the fills;
//! - every handle is freed (LeakSanitizer reports what is not).
#![no_main]

use core::ffi::CStr;
use core::ptr::{null, null_mut};

use arbitrary::Arbitrary;
use jerkplan::{plan_segment, Limits};
use jerkplan_c::error::jp_error_name;
use jerkplan_c::path::{jp_path_plan, *};
use jerkplan_c::segment::*;
use jerkplan_c::stream::*;
use jerkplan_c::{
    jp_angular_state, jp_control_point, jp_error, jp_limits, jp_path, jp_path_limits,
    jp_path_piece, jp_sample, jp_segment, jp_setpoint, jp_state, jp_stream, jp_version,
    jp_waypoint_info,
};
use jerkplan_fuzz::{segment_bounds, Bounds, Num};
use libfuzzer_sys::fuzz_target;

const MAX_POINTS: usize = 6;
const MAX_DIM: usize = 3;
const MSG: usize = 64;
/// Canary bytes past `msg_len`.
const CANARY: u8 = 0xA5;

/// A length as C might pass it: mostly right, sometimes off by one, zero,
/// or so large that its byte size overflows (the ABI must refuse those
/// before touching memory).
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Len {
    Right,
    Zero,
    OneLess,
    OneMore,
    Huge,
}

impl Len {
    /// The length to pass for a buffer that really holds `right` elements,
    /// and whether the buffer must then be allocated larger (`OneMore`).
    fn of(self, right: usize) -> usize {
        match self {
            Len::Right => right,
            Len::Zero => 0,
            Len::OneLess => right.saturating_sub(1),
            Len::OneMore => right + 1,
            Len::Huge => usize::MAX / 2,
        }
    }
}

#[derive(Arbitrary, Debug)]
struct Msg {
    null: bool,
    len: u8,
}

// One operation per input byte run: a boxed variant would only add an
// allocation per operation.
#[allow(clippy::large_enum_variant)]
#[derive(Arbitrary, Debug)]
enum Op {
    SegmentPlan {
        p1: Num,
        p2: Num,
        v1: Num,
        v2: Num,
        a1: Num,
        limits: [Num; 3],
        shape: i8,
        out_null: bool,
        msg: Msg,
    },
    SegmentQuery {
        which: u8,
        t: Num,
        dt: Num,
        cap: Len,
        buf_null: bool,
    },
    PathPlan {
        n: u8,
        dim: u8,
        /// `n·dim` (or `Len`-perturbed) coordinates.
        points: [Num; MAX_POINTS * MAX_DIM],
        points_len: Len,
        kind: i8,
        limits: [Num; 3],
        axes: [[Num; 3]; MAX_DIM],
        axes_null: [bool; 3],
        tightness: Num,
        per_waypoint: Option<[Num; MAX_POINTS]>,
        speeds: Option<[Num; MAX_POINTS]>,
        shape: i8,
        orientations: Option<[[Num; 4]; MAX_POINTS]>,
        angular: Option<[Num; 3]>,
        out_null: bool,
        msg: Msg,
    },
    PathQuery {
        which: u8,
        t: Num,
        dim: Len,
        null_outputs: [bool; 4],
        cap: Len,
        index: u8,
    },
    StreamNew {
        dim: u8,
        capacity: u8,
        kind: i8,
        limits: [Num; 3],
        axes: [[Num; 3]; MAX_DIM],
        period_exp: u8,
        shape: i8,
        tightness: Num,
        start: [Num; MAX_DIM],
        oriented: Option<([Num; 4], [Num; 3])>,
        msg: Msg,
    },
    StreamPush {
        which: u8,
        point: [Num; MAX_DIM],
        dim: Len,
        q: Option<[Num; 4]>,
        speed: Num,
        tightness: Num,
        outcome_null: bool,
        msg: Msg,
    },
    StreamNext {
        which: u8,
        ticks: u8,
        dim: Len,
        null_outputs: [bool; 5],
    },
    StreamStop {
        which: u8,
        discarded_null: bool,
    },
    StreamQuery {
        which: u8,
    },
    /// A handle of one kind passed where another is expected.
    WrongKind {
        which: u8,
    },
    Free {
        kind: u8,
        which: u8,
    },
    StatusName(i32),
}

#[derive(Arbitrary, Debug)]
struct Input {
    ops: Vec<Op>,
}

/// A live stream and what checking its set-points needs.
struct LiveStream {
    h: *mut jp_stream,
    dim: usize,
    bounds: Bounds,
    oriented: bool,
}

#[derive(Default)]
struct World {
    /// Live segments and the bounds their states keep
    /// (`jerkplan_fuzz::segment_bounds`: the limits, raised to a start
    /// beyond them).
    segments: Vec<(*mut jp_segment, Bounds)>,
    paths: Vec<(*mut jp_path, Vec<f64>, usize)>,
    streams: Vec<LiveStream>,
}

fn pick<T>(v: &[T], which: u8) -> Option<&T> {
    (!v.is_empty()).then(|| &v[usize::from(which) % v.len()])
}

/// No export may end in its panic boundary (the core never panics; under
/// libFuzzer a panic aborts before the boundary catches it anyway, so this
/// also guards a build where it would be caught).
fn known(s: jp_error) -> jp_error {
    assert!(s != jp_error::JP_PANIC, "a panic reached the C boundary");
    s
}

/// A message buffer as C would pass it, checked after the call.
struct MsgBuf {
    buf: [u8; MSG + 8],
    len: usize,
    null: bool,
}

impl MsgBuf {
    fn new(m: &Msg) -> Self {
        MsgBuf {
            buf: [CANARY; MSG + 8],
            len: usize::from(m.len) % (MSG + 1),
            null: m.null,
        }
    }

    fn ptr(&mut self) -> *mut core::ffi::c_char {
        if self.null {
            null_mut()
        } else {
            self.buf.as_mut_ptr().cast()
        }
    }

    fn len(&self) -> usize {
        self.len
    }

    /// NUL-terminated within `len`, nothing written past it, empty on
    /// success.
    fn check(&self, s: jp_error) {
        if self.null || self.len == 0 {
            assert!(self.buf.iter().all(|b| *b == CANARY), "msg written");
            return;
        }
        let text = &self.buf[..self.len];
        let nul = text.iter().position(|b| *b == 0);
        assert!(nul.is_some(), "msg not NUL-terminated within {}", self.len);
        assert!(
            self.buf[self.len..].iter().all(|b| *b == CANARY),
            "msg written past msg_len"
        );
        if s == jp_error::JP_OK {
            assert_eq!(nul, Some(0), "msg not empty on success");
        } else {
            let nul = nul.unwrap_or(0);
            assert!(core::str::from_utf8(&text[..nul]).is_ok(), "msg not UTF-8");
        }
    }
}

fn c_limits(l: &[Num; 3]) -> jp_limits {
    jp_limits {
        max_velocity: l[0].get(),
        max_acceleration: l[1].get(),
        max_jerk: l[2].get(),
    }
}

fuzz_target!(|input: Input| {
    // SAFETY: a static NUL-terminated string.
    assert!(!unsafe { CStr::from_ptr(jp_version()) }
        .to_bytes()
        .is_empty());
    let mut w = World::default();
    for op in &input.ops {
        // SAFETY: every pointer passed below is NULL or valid for the
        // length passed with it; handles are live (freed ones are removed
        // from the world at once).
        unsafe { step(&mut w, op) };
    }
    // Free everything: LeakSanitizer then reports any allocation the ABI
    // kept.
    // SAFETY: live handles, each freed once.
    unsafe {
        for (h, _) in w.segments {
            jp_segment_free(h);
        }
        for (h, _, _) in w.paths {
            jp_path_free(h);
        }
        for s in w.streams {
            jp_stream_free(s.h);
        }
    }
});

/// # Safety
/// `w` holds live handles only.
unsafe fn step(w: &mut World, op: &Op) {
    match op {
        Op::SegmentPlan {
            p1,
            p2,
            v1,
            v2,
            a1,
            limits,
            shape: sh,
            out_null,
            msg,
        } => {
            let lim = c_limits(limits);
            // Not NULL, so that the ABI clearing it on failure is seen.
            let mut out: *mut jp_segment = core::ptr::dangling_mut();
            let mut m = MsgBuf::new(msg);
            let outp = if *out_null {
                null_mut()
            } else {
                &mut out as *mut _
            };
            let s = known(jp_segment_plan(
                p1.get(),
                p2.get(),
                v1.get(),
                v2.get(),
                a1.get(),
                lim,
                i32::from(*sh % 4),
                outp,
                m.ptr(),
                m.len(),
            ));
            m.check(s);
            if *out_null {
                assert_eq!(s, jp_error::JP_NULL_POINTER);
                return;
            }
            // The binding only translates: the core decides the same, with
            // the same code (limits first, then the shape, then the plan).
            let code = i32::from(*sh % 4);
            let core = Limits::new(lim.max_velocity, lim.max_acceleration, lim.max_jerk).map(|l| {
                (0..3).contains(&code).then(|| {
                    let shape = jerkplan::Shape::ALL[code as usize];
                    (
                        l,
                        plan_segment(p1.get(), p2.get(), v1.get(), v2.get(), a1.get(), &l, shape),
                    )
                })
            });
            match (s, core) {
                (jp_error::JP_OK, Ok(Some((l, Ok(seg))))) => {
                    assert!(!out.is_null());
                    let mut cps = [jp_control_point {
                        t: 0.0,
                        p: 0.0,
                        v: 0.0,
                        a: 0.0,
                    }; jerkplan::segment::MAX_PIECES + 1];
                    let mut n = 0usize;
                    let st = jp_segment_control_points(out, cps.as_mut_ptr(), cps.len(), &mut n);
                    assert_eq!(st, jp_error::JP_OK);
                    let want = seg.control_points();
                    assert_eq!(n, want.len());
                    for (c, k) in cps[..n].iter().zip(want) {
                        assert!(
                            (c.t, c.p, c.v, c.a) == (k.t, k.p, k.v, k.a),
                            "C control point {c:?} vs core {k:?}"
                        );
                    }
                    // A start beyond the limits (design §8: the any-state
                    // planner brakes it back inside) is a state the
                    // segment holds at t <= 0 (`jp_segment_at` clamps t to
                    // [0, T], as the core's `Segment::at` does) and passes
                    // through while braking: the bounds are raised to it,
                    // as for the core's segments (fuzz/regressions/c_abi/
                    // crash-8045aeff…: v1 = −14.6 under vmax = 7).
                    let [vb, ab, jb] = segment_bounds(&l, [p1.get(), v1.get(), a1.get()], v2.get());
                    w.segments
                        .push((out, Bounds::per_axis(&[vb], &[ab], &[jb])));
                }
                (s, Err(e) | Ok(Some((_, Err(e))))) if s != jp_error::JP_OK => {
                    assert!(out.is_null(), "*out not NULL on failure");
                    assert_eq!(s, jp_error::from_core(&e), "{e:?}");
                }
                (jp_error::JP_INVALID_ARGUMENT, Ok(None)) => {
                    assert!(out.is_null(), "*out not NULL on failure");
                }
                (s, core) => panic!("C says {s:?}, the core says {core:?}"),
            }
        }
        Op::SegmentQuery {
            which,
            t,
            dt,
            cap,
            buf_null,
        } => {
            let Some((h, b)) = pick(&w.segments, *which).map(|(h, b)| (*h, b.clone())) else {
                // NULL handle: refused.
                let mut d = 0.0;
                assert_eq!(
                    jp_segment_duration(null(), &mut d),
                    jp_error::JP_NULL_POINTER
                );
                return;
            };
            let mut d = f64::NAN;
            assert_eq!(jp_segment_duration(h, &mut d), jp_error::JP_OK);
            assert!(d.is_finite() && d >= 0.0);
            assert_eq!(
                jp_segment_duration(h, null_mut()),
                jp_error::JP_NULL_POINTER
            );
            let mut st = jp_state {
                p: 0.0,
                v: 0.0,
                a: 0.0,
                j: 0.0,
            };
            assert_eq!(jp_segment_at(h, t.get(), &mut st), jp_error::JP_OK);
            assert!(
                [st.p, st.v, st.a, st.j].iter().all(|x| x.is_finite())
                    && b.holds(&[st.v], &[st.a], &[st.j]),
                "jp_segment_at({}) = {st:?}",
                t.get()
            );
            // Samples at a period of duration/k (k from dt) or dt itself.
            let dt = if dt.get().is_finite() && dt.get() > 0.0 && dt.get() < 1.0 {
                d * dt.get() + f64::MIN_POSITIVE
            } else {
                dt.get()
            };
            let mut count = 0usize;
            let s = known(jp_segment_sample(h, dt, null_mut(), 0, &mut count));
            if s != jp_error::JP_OK || count > 4096 {
                return;
            }
            let right = count;
            let cap = cap.of(right).min(4097);
            let mut buf = vec![
                jp_sample {
                    t: 0.0,
                    p: 0.0,
                    v: 0.0,
                    a: 0.0,
                    j: 0.0
                };
                cap
            ];
            let ptr = if *buf_null {
                null_mut()
            } else {
                buf.as_mut_ptr()
            };
            let mut n = 0usize;
            let s = known(jp_segment_sample(h, dt, ptr, cap, &mut n));
            assert_eq!(n, right, "count query and fill disagree");
            match (buf_null, cap >= right) {
                (true, _) if cap == 0 => assert_eq!(s, jp_error::JP_OK),
                (true, _) => assert_eq!(s, jp_error::JP_NULL_POINTER),
                (false, false) => assert_eq!(s, jp_error::JP_BUFFER_TOO_SMALL),
                (false, true) => {
                    assert_eq!(s, jp_error::JP_OK);
                    for x in &buf[..n] {
                        assert!(
                            [x.t, x.p, x.v, x.a, x.j].iter().all(|x| x.is_finite())
                                && b.holds(&[x.v], &[x.a], &[x.j]),
                            "sample {x:?}"
                        );
                    }
                    assert_eq!(buf[n - 1].t, d, "last sample not at the duration");
                }
            }
        }
        Op::PathPlan {
            n,
            dim,
            points,
            points_len,
            kind,
            limits,
            axes,
            axes_null,
            tightness,
            per_waypoint,
            speeds,
            shape: sh,
            orientations,
            angular,
            out_null,
            msg,
        } => {
            let n = usize::from(*n) % (MAX_POINTS + 1);
            let dim = usize::from(*dim) % (MAX_DIM + 1);
            // `points` holds n·dim numbers; a perturbed n (Huge) makes n·dim
            // overflow or exceed isize::MAX bytes, which must be refused
            // before the array is read.
            let pts: Vec<f64> = points[..n * dim].iter().map(|x| x.get()).collect();
            let n_passed = match points_len {
                Len::Huge if dim >= 2 => usize::MAX / 2 + 1,
                _ => n,
            };
            let col = |k: usize| -> Vec<f64> { axes[..dim].iter().map(|l| l[k].get()).collect() };
            let (av, aa, aj) = (col(0), col(1), col(2));
            let arr = |v: &Vec<f64>, null_it: bool| if null_it { null() } else { v.as_ptr() };
            let lim = jp_path_limits {
                kind: i32::from(*kind % 3),
                norm: c_limits(limits),
                axis_max_velocity: arr(&av, axes_null[0]),
                axis_max_acceleration: arr(&aa, axes_null[1]),
                axis_max_jerk: arr(&aj, axes_null[2]),
            };
            let tw = per_waypoint.map(|t| t.map(Num::get));
            let sp = speeds.map(|s| s.map(Num::get));
            let qs: Option<Vec<f64>> =
                orientations.map(|q| q[..n].iter().flat_map(|q| q.map(Num::get)).collect());
            let ang = angular.as_ref().map(c_limits);
            let mut out: *mut jp_path = core::ptr::dangling_mut();
            let mut m = MsgBuf::new(msg);
            let outp = if *out_null {
                null_mut()
            } else {
                &mut out as *mut _
            };
            let s = known(jp_path_plan(
                if pts.is_empty() { null() } else { pts.as_ptr() },
                n_passed,
                dim,
                &lim,
                tightness.get(),
                tw.as_ref().map_or(null(), |t| t.as_ptr()),
                sp.as_ref().map_or(null(), |s| s.as_ptr()),
                i32::from(*sh % 4),
                qs.as_ref().map_or(null(), |q| q.as_ptr()),
                ang.as_ref().map_or(null(), |a| a as *const _),
                outp,
                m.ptr(),
                m.len(),
            ));
            m.check(s);
            if *out_null {
                assert_eq!(s, jp_error::JP_NULL_POINTER);
                return;
            }
            if n_passed != n {
                assert_eq!(s, jp_error::JP_INVALID_ARGUMENT, "huge n accepted");
            }
            if s == jp_error::JP_OK {
                assert!(!out.is_null());
                w.paths.push((out, pts, dim));
            } else {
                assert!(out.is_null(), "*out not NULL on failure");
            }
        }
        Op::PathQuery {
            which,
            t,
            dim: dl,
            null_outputs,
            cap,
            index,
        } => {
            let Some((h, pts, dim)) = pick(&w.paths, *which) else {
                let mut d = 0.0;
                assert_eq!(jp_path_duration(null(), &mut d), jp_error::JP_NULL_POINTER);
                return;
            };
            let (h, dim) = (*h, *dim);
            let (mut d, mut dd, mut nw) = (f64::NAN, 0usize, 0usize);
            assert_eq!(jp_path_duration(h, &mut d), jp_error::JP_OK);
            assert_eq!(jp_path_dimension(h, &mut dd), jp_error::JP_OK);
            assert_eq!(jp_path_waypoint_count(h, &mut nw), jp_error::JP_OK);
            assert!(d.is_finite() && d >= 0.0 && dd == dim && nw * dim == pts.len());
            let k = if matches!(dl, Len::Huge) {
                dim
            } else {
                dl.of(dim)
            };
            let mut bufs = [vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k]];
            let ptrs: Vec<*mut f64> = bufs
                .iter_mut()
                .zip(null_outputs)
                .map(|(b, z)| if *z { null_mut() } else { b.as_mut_ptr() })
                .collect();
            let s = known(jp_path_at(
                h,
                t.get(),
                ptrs[0],
                ptrs[1],
                ptrs[2],
                ptrs[3],
                k,
            ));
            if k != dim {
                assert_eq!(s, jp_error::JP_WRONG_LENGTH);
            } else {
                assert_eq!(s, jp_error::JP_OK);
                assert!(bufs.iter().flatten().all(|x| x.is_finite()), "{bufs:?}");
                // Exactly on the last way point from the duration on.
                let s = jp_path_at(
                    h,
                    d.max(t.get()),
                    bufs[0].as_mut_ptr(),
                    bufs[1].as_mut_ptr(),
                    null_mut(),
                    null_mut(),
                    dim,
                );
                assert_eq!(s, jp_error::JP_OK);
                assert!(
                    bufs[0][..] == pts[pts.len() - dim..] && bufs[1].iter().all(|v| *v == 0.0),
                    "at the end: {:?} vs {:?}",
                    bufs[0],
                    &pts[pts.len() - dim..]
                );
            }
            let mut o = jp_angular_state {
                q: [0.0; 4],
                angular_velocity: [0.0; 3],
                angular_acceleration: [0.0; 3],
                angular_jerk: [0.0; 3],
            };
            let s = known(jp_path_orientation_at(h, t.get(), &mut o));
            if s == jp_error::JP_OK {
                assert!(o.q.iter().all(|x| x.is_finite()), "{o:?}");
            }
            let mut count = 0usize;
            assert_eq!(
                jp_path_pieces(h, null_mut(), 0, &mut count),
                jp_error::JP_OK
            );
            let c = cap.of(count).min(2 * MAX_POINTS + 1);
            let mut pieces = vec![
                jp_path_piece {
                    kind: jp_piece_kind::JP_PIECE_LINE,
                    waypoint: 0,
                    start: 0.0,
                    end: 0.0
                };
                c
            ];
            let mut got = 0usize;
            let s = known(jp_path_pieces(h, pieces.as_mut_ptr(), c, &mut got));
            assert_eq!(got, count);
            if c >= count {
                assert_eq!(s, jp_error::JP_OK);
                for p in &pieces[..count] {
                    assert!(p.start.is_finite() && p.end >= p.start && p.waypoint < nw);
                }
            } else {
                assert_eq!(s, jp_error::JP_BUFFER_TOO_SMALL);
            }
            let mut info = jp_waypoint_info {
                effective_tightness: 0.0,
                speed: 0.0,
            };
            let i = usize::from(*index) % (nw + 2);
            let s = known(jp_path_waypoint_info(h, i, &mut info));
            assert_eq!(
                s == jp_error::JP_OK,
                i < nw,
                "waypoint_info({i}) of {nw}: {s:?}"
            );
        }
        Op::StreamNew {
            dim,
            capacity,
            kind,
            limits,
            axes,
            period_exp,
            shape: sh,
            tightness,
            start,
            oriented,
            msg,
        } => {
            // Dimension 0 is refused; the capacity may be 0 or 1 (refused)
            // or so large that its byte size overflows (a refusal, never an
            // allocation attempt).
            let dim = usize::from(*dim) % (MAX_DIM + 1);
            let capacity = match capacity {
                255 => usize::MAX,
                254 => usize::MAX / 16,
                c => usize::from(*c % 10),
            };
            let col = |k: usize| -> Vec<f64> { axes[..dim].iter().map(|l| l[k].get()).collect() };
            let (av, aa, aj) = (col(0), col(1), col(2));
            let lim = jp_path_limits {
                kind: i32::from(*kind % 3),
                norm: c_limits(limits),
                axis_max_velocity: av.as_ptr(),
                axis_max_acceleration: aa.as_ptr(),
                axis_max_jerk: aj.as_ptr(),
            };
            let start: Vec<f64> = start[..dim].iter().map(|x| x.get()).collect();
            let period = 0.5f64.powi(i32::from(*period_exp % 17));
            let mut out: *mut jp_stream = null_mut();
            let mut m = MsgBuf::new(msg);
            let s = known(match oriented {
                None => jp_stream_new(
                    dim,
                    capacity,
                    &lim,
                    period,
                    i32::from(*sh % 4),
                    tightness.get(),
                    start.as_ptr(),
                    &mut out,
                    m.ptr(),
                    m.len(),
                ),
                Some((q, ang)) => jp_stream_new_oriented(
                    dim,
                    capacity,
                    &lim,
                    &c_limits(ang),
                    period,
                    i32::from(*sh % 4),
                    tightness.get(),
                    start.as_ptr(),
                    q.map(Num::get).as_ptr(),
                    &mut out,
                    m.ptr(),
                    m.len(),
                ),
            });
            m.check(s);
            if s != jp_error::JP_OK {
                assert!(out.is_null(), "*out not NULL on failure");
                return;
            }
            assert!(!out.is_null() && (1..=16).contains(&dim) && capacity >= 2);
            let bounds = if lim.kind == 0 {
                let l = lim.norm;
                match Limits::new(l.max_velocity, l.max_acceleration, l.max_jerk) {
                    Ok(l) => Bounds::norm(&l),
                    Err(e) => panic!("stream made with refused limits: {e}"),
                }
            } else {
                Bounds::per_axis(&av, &aa, &aj)
            };
            w.streams.push(LiveStream {
                h: out,
                dim,
                bounds,
                oriented: oriented.is_some(),
            });
        }
        Op::StreamPush {
            which,
            point,
            dim: dl,
            q,
            speed,
            tightness,
            outcome_null,
            msg,
        } => {
            let Some(st) = pick(&w.streams, *which) else {
                let mut m = MsgBuf::new(msg);
                let s = jp_stream_push(
                    null_mut(),
                    null(),
                    0,
                    0.0,
                    0.0,
                    null_mut(),
                    m.ptr(),
                    m.len(),
                );
                assert_eq!(s, jp_error::JP_NULL_POINTER);
                m.check(s);
                return;
            };
            let k = if matches!(dl, Len::Huge) {
                st.dim
            } else {
                dl.of(st.dim)
            };
            let mut p: Vec<f64> = point.iter().map(|x| x.get()).collect();
            p.resize(k.max(MAX_DIM), 0.0);
            let mut outcome = -1i32;
            let oc = if *outcome_null {
                null_mut()
            } else {
                &mut outcome as *mut i32
            };
            let mut m = MsgBuf::new(msg);
            let s = known(match q {
                None => jp_stream_push(
                    st.h,
                    p.as_ptr(),
                    k,
                    speed.get(),
                    tightness.get(),
                    oc,
                    m.ptr(),
                    m.len(),
                ),
                Some(q) => jp_stream_push_oriented(
                    st.h,
                    p.as_ptr(),
                    k,
                    q.map(Num::get).as_ptr(),
                    speed.get(),
                    tightness.get(),
                    oc,
                    m.ptr(),
                    m.len(),
                ),
            });
            m.check(s);
            if k != st.dim || st.oriented != q.is_some() {
                assert_ne!(s, jp_error::JP_OK, "wrong dimension or kind accepted");
            }
            if s == jp_error::JP_OK && !*outcome_null {
                // The `jp_push_outcome` values: JP_PUSH_BLENDED .. JP_PUSH_STOPS_AT_PREVIOUS.
                assert!((0..=4).contains(&outcome), "outcome {outcome}");
            }
        }
        Op::StreamNext {
            which,
            ticks,
            dim: dl,
            null_outputs,
        } => {
            let Some(st) = pick(&w.streams, *which) else {
                return;
            };
            let k = if matches!(dl, Len::Huge) {
                st.dim
            } else {
                dl.of(st.dim)
            };
            for _ in 0..=*ticks {
                let mut bufs = [vec![0.0; k], vec![0.0; k], vec![0.0; k], vec![0.0; k]];
                let ptrs: Vec<*mut f64> = bufs
                    .iter_mut()
                    .zip(null_outputs)
                    .map(|(b, z)| if *z { null_mut() } else { b.as_mut_ptr() })
                    .collect();
                let mut sp = jp_setpoint {
                    t: f64::NAN,
                    status: -1,
                    piece_kind: -2,
                    piece_waypoint: 0,
                };
                let spp = if null_outputs[4] {
                    null_mut()
                } else {
                    &mut sp as *mut _
                };
                let s = known(jp_stream_next(
                    st.h, ptrs[0], ptrs[1], ptrs[2], ptrs[3], k, spp,
                ));
                if k != st.dim {
                    assert_eq!(s, jp_error::JP_WRONG_LENGTH);
                    return;
                }
                assert_eq!(s, jp_error::JP_OK);
                assert!(bufs.iter().flatten().all(|x| x.is_finite()), "{bufs:?}");
                // Outputs not wanted are zeros here: the bound holds for them.
                assert!(
                    st.bounds.holds(&bufs[1], &bufs[2], &bufs[3]),
                    "beyond the limits: {bufs:?} ({:?})",
                    st.bounds
                );
                if !null_outputs[4] {
                    assert!(sp.t.is_finite() && (0..=2).contains(&sp.status));
                    assert!((-1..=1).contains(&sp.piece_kind));
                }
            }
        }
        Op::StreamStop {
            which,
            discarded_null,
        } => {
            let Some(st) = pick(&w.streams, *which) else {
                assert_eq!(
                    jp_stream_stop(null_mut(), null_mut()),
                    jp_error::JP_NULL_POINTER
                );
                return;
            };
            let mut d = usize::MAX;
            let dp = if *discarded_null {
                null_mut()
            } else {
                &mut d as *mut usize
            };
            let s = known(jp_stream_stop(st.h, dp));
            if s == jp_error::JP_OK && !*discarded_null {
                assert!(d < usize::MAX);
            }
        }
        Op::StreamQuery { which } => {
            let Some(st) = pick(&w.streams, *which) else {
                return;
            };
            let (mut state, mut tte, mut q, mut t) = (-1i32, f64::NAN, usize::MAX, f64::NAN);
            assert_eq!(jp_stream_status(st.h, &mut state), jp_error::JP_OK);
            assert_eq!(jp_stream_time_to_end(st.h, &mut tte), jp_error::JP_OK);
            assert_eq!(jp_stream_queued(st.h, &mut q), jp_error::JP_OK);
            assert_eq!(jp_stream_time(st.h, &mut t), jp_error::JP_OK);
            assert!((0..=2).contains(&state) && tte.is_finite() && tte >= 0.0 && t.is_finite());
            let mut o = [[0.0; 4]; 4];
            let s = known(jp_stream_orientation(
                st.h,
                o[0].as_mut_ptr(),
                o[1].as_mut_ptr(),
                o[2].as_mut_ptr(),
                o[3].as_mut_ptr(),
            ));
            assert_eq!(s == jp_error::JP_OK, st.oriented, "{s:?}");
            assert!(o.iter().flatten().all(|x| x.is_finite()));
        }
        Op::WrongKind { which } => {
            let mut d = 0.0;
            let mut n = 0usize;
            if let Some((h, _)) = pick(&w.segments, *which) {
                let as_path = h.cast::<jp_path>();
                assert_eq!(jp_path_duration(as_path, &mut d), jp_error::JP_BAD_HANDLE);
                assert_eq!(jp_stream_queued(h.cast(), &mut n), jp_error::JP_BAD_HANDLE);
                // Freeing through the wrong kind is ignored.
                jp_path_free(as_path);
                jp_stream_free(h.cast());
            }
            if let Some((h, _, _)) = pick(&w.paths, *which) {
                assert_eq!(
                    jp_segment_duration(h.cast(), &mut d),
                    jp_error::JP_BAD_HANDLE
                );
                jp_segment_free(h.cast());
            }
            if let Some(st) = pick(&w.streams, *which) {
                assert_eq!(
                    jp_path_pieces(st.h.cast(), null_mut(), 0, &mut n),
                    jp_error::JP_BAD_HANDLE
                );
            }
        }
        Op::Free { kind, which } => match kind % 3 {
            0 if !w.segments.is_empty() => {
                let i = usize::from(*which) % w.segments.len();
                jp_segment_free(w.segments.swap_remove(i).0);
            }
            1 if !w.paths.is_empty() => {
                let i = usize::from(*which) % w.paths.len();
                jp_path_free(w.paths.swap_remove(i).0);
            }
            2 if !w.streams.is_empty() => {
                let i = usize::from(*which) % w.streams.len();
                jp_stream_free(w.streams.swap_remove(i).h);
            }
            _ => {
                // NULL is ignored by every free.
                jp_segment_free(null_mut());
                jp_path_free(null_mut());
                jp_stream_free(null_mut());
            }
        },
        Op::StatusName(code) => {
            // Any int: a static NUL-terminated name.
            let name = CStr::from_ptr(jp_error_name(*code));
            assert!(name.to_bytes().starts_with(b"JP_"));
        }
    }
}
