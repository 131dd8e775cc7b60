//! The corner search's memo (design §14, planning time): within one run of
//! the search (one [`Planner`], so one tolerance) the same corner, and the
//! same line between the same corner ends, are tried again and again (each
//! cycle of the local search repeats the tries of the one before where
//! nothing near a corner moved; a try that moves one speed leaves the line
//! on the other side as it was; the programme's candidates repeat across
//! its rounds). Planning is deterministic, so a planned duration (and a
//! corner's verdict against the tube) is a function of its inputs: the memo
//! keeps them in fixed storage, keyed by the exact bits of those inputs,
//! and a try that finds them skips planning. A hit is bit for bit what
//! planning again would give; a slot taken by another key is overwritten
//! (direct mapped), so the memo bounds nothing and changes no result.

use super::{Corner, Planner};
use core::cell::Cell;

/// Corner slots of the memo (a power of two): about 100 bytes each.
pub const TUBE_MEMO_CORNERS: usize = 1024;
/// Line slots of the memo (a power of two): about 90 bytes each.
pub const TUBE_MEMO_LINES: usize = 1024;

/// What a line reads of the corner it leaves: where it starts, at what
/// speed and acceleration, how far moved sideways, and whether that corner
/// turns its acceleration ([`Planner::line`]).
fn exit_key(c: &Corner) -> [u64; 5] {
    [
        c.exit_reach().to_bits(),
        c.s_out.to_bits(),
        c.accel_out.to_bits(),
        c.off_out.to_bits(),
        u64::from(c.is_jerk()),
    ]
}

/// What a line reads of the corner it enters ([`Planner::line`]).
fn entry_key(c: &Corner) -> [u64; 5] {
    [
        c.reach.to_bits(),
        c.s_in.to_bits(),
        c.accel.to_bits(),
        c.off_in.to_bits(),
        u64::from(c.is_jerk()),
    ]
}

/// Every field of a corner choice.
fn corner_key(c: &Corner) -> [u64; 10] {
    [
        c.reach,
        c.s_in,
        c.s_out,
        c.angle,
        c.curve,
        c.off_in,
        c.off_out,
        c.accel,
        c.accel_out,
        c.skew,
    ]
    .map(f64::to_bits)
}

/// A slot index for `words` among `slots` (a power of two): a
/// multiplicative hash of every word.
fn slot(i: usize, words: impl Iterator<Item = u64>, slots: usize) -> usize {
    let mut h = (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    for w in words {
        h = (h ^ w).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        h ^= h >> 29;
    }
    (h as usize) & (slots - 1)
}

#[derive(Clone, Copy)]
struct LineSlot {
    /// `usize::MAX`: empty.
    i: usize,
    from: [u64; 5],
    to: [u64; 5],
    /// The line's duration; `None`: the planner refuses it.
    duration: Option<f64>,
}

#[derive(Clone, Copy)]
struct CornerSlot {
    /// `usize::MAX`: empty.
    i: usize,
    c: [u64; 10],
    /// The corner's duration; `None`: the planner refuses it.
    duration: Option<f64>,
    /// Whether its measured deviation bound is within the tolerance; `None`:
    /// not measured yet.
    within: Option<bool>,
}

/// The memo of one run of the search (module docs). Shared by reference
/// (cells: the search's closures read it too).
pub(crate) struct Memo {
    lines: [Cell<LineSlot>; TUBE_MEMO_LINES],
    corners: [Cell<CornerSlot>; TUBE_MEMO_CORNERS],
}

impl Memo {
    pub(crate) fn new() -> Self {
        let line = LineSlot {
            i: usize::MAX,
            from: [0; 5],
            to: [0; 5],
            duration: None,
        };
        let corner = CornerSlot {
            i: usize::MAX,
            c: [0; 10],
            duration: None,
            within: None,
        };
        Memo {
            lines: core::array::from_fn(|_| Cell::new(line)),
            corners: core::array::from_fn(|_| Cell::new(corner)),
        }
    }

    /// The duration of `plan.line(i, from, to)`; `None` where it is refused.
    pub(crate) fn line(
        &self,
        plan: &Planner<'_, '_>,
        i: usize,
        from: &Corner,
        to: &Corner,
    ) -> Option<f64> {
        let (f, t) = (exit_key(from), entry_key(to));
        let k = slot(i, f.into_iter().chain(t), TUBE_MEMO_LINES);
        let cell = self.lines.get(k)?;
        let s = cell.get();
        if s.i == i && s.from == f && s.to == t {
            return s.duration;
        }
        let duration = plan.line(i, *from, *to).ok().map(|p| p.duration());
        cell.set(LineSlot {
            i,
            from: f,
            to: t,
            duration,
        });
        duration
    }

    /// Corner `i` at `c` (`plan.corner`): its duration, `None` where it is
    /// refused; and, where `wanted(duration)`, whether it stays inside the
    /// tube (`plan.measure`, its deviation bound within the tolerance);
    /// `false` where not wanted. Measured only when wanted, as the search
    /// does without the memo (the cheap rejection first).
    pub(crate) fn corner(
        &self,
        plan: &Planner<'_, '_>,
        i: usize,
        c: &Corner,
        wanted: impl FnOnce(f64) -> bool,
    ) -> Option<(f64, bool)> {
        let key = corner_key(c);
        let k = slot(i, key.into_iter(), TUBE_MEMO_CORNERS);
        let cell = self.corners.get(k)?;
        let mut s = cell.get();
        let mut piece = None;
        if !(s.i == i && s.c == key) {
            let planned = plan.corner(i, *c).ok();
            s = CornerSlot {
                i,
                c: key,
                duration: planned.as_ref().map(|p| p.duration()),
                within: None,
            };
            piece = planned;
            cell.set(s);
        }
        let t = s.duration?;
        if !wanted(t) {
            return Some((t, false));
        }
        let within = match s.within {
            Some(w) => w,
            None => {
                let Some(mut p) = piece.or_else(|| plan.corner(i, *c).ok()) else {
                    return None;
                };
                plan.measure(i, &mut p);
                let w = p.deviation_bound <= plan.tolerance;
                cell.set(CornerSlot {
                    within: Some(w),
                    ..s
                });
                w
            }
        };
        Some((t, within))
    }
}
