//! The corner search's memo (design §14, planning time): within one
//! search (the rungs of its tolerance ladder, each a [`Planner`] at its own
//! tolerance) the same corner, and the same line between the same corner
//! ends, are tried again and again (each cycle of the local search repeats
//! the tries of the one before where nothing near a corner moved; a try
//! that moves one speed leaves the line on the other side as it was; the
//! programme's start grid is the same at every rung). Planning is
//! deterministic, so a planned duration (and a corner's verdict against the
//! tube) is a function of its inputs: the memo keeps them in fixed storage,
//! keyed by the exact bits of those inputs, and a try that finds them skips
//! planning. A corner's duration does not depend on the tolerance; its
//! verdict and a line's duration (a line past the tube is refused) are
//! kept with the tolerance's bits. A hit is bit for bit what planning again
//! would give; a slot taken by another key is overwritten (direct mapped),
//! so the memo bounds nothing and changes no result. Its storage: about
//! 60 kB on the stack of [`super::plan_tube`] (no allocation).

use super::{Corner, Planner, TubePiece};
use crate::tolerance::TUBE_FLOOR_RELATIVE;
use core::cell::Cell;

/// Corner slots of the memo (a power of two): 120 bytes each.
pub const TUBE_MEMO_CORNERS: usize = 256;
/// Line slots of the memo (a power of two): 112 bytes each.
pub const TUBE_MEMO_LINES: usize = 256;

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
    /// The tolerance's bits: a line is refused where it leaves the tube.
    tol: u64,
    from: [u64; 5],
    to: [u64; 5],
    /// The line's duration; `None`: the planner refuses it.
    duration: Option<f64>,
}

/// What the memo knows of a corner's duration.
#[derive(Clone, Copy)]
enum Timed {
    /// Not planned (an empty slot).
    Unknown,
    /// The planner refuses it.
    Refused,
    /// Only a lower bound ([`Planner::corner_if`]): it could not beat what
    /// was asked of it.
    Floor(f64),
    /// Planned: its duration.
    Exact(f64),
}

#[derive(Clone, Copy)]
struct CornerSlot {
    /// `usize::MAX`: empty.
    i: usize,
    c: [u64; 10],
    timed: Timed,
    /// Whether its measured deviation bound is within the tolerance of
    /// bits `tol`; `None`: not measured yet at that tolerance.
    within: Option<bool>,
    tol: u64,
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
            tol: 0,
            from: [0; 5],
            to: [0; 5],
            duration: None,
        };
        let corner = CornerSlot {
            i: usize::MAX,
            c: [0; 10],
            timed: Timed::Unknown,
            within: None,
            tol: 0,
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
        let (f, t, tol) = (exit_key(from), entry_key(to), plan.tolerance.to_bits());
        let k = slot(i, f.into_iter().chain(t).chain([tol]), TUBE_MEMO_LINES);
        let cell = self.lines.get(k)?;
        let s = cell.get();
        if s.i == i && s.tol == tol && s.from == f && s.to == t {
            return s.duration;
        }
        // (Read in place: a piece is large.)
        let duration = plan
            .line(i, *from, *to)
            .as_ref()
            .map(TubePiece::duration)
            .ok();
        cell.set(LineSlot {
            i,
            tol,
            from: f,
            to: t,
            duration,
        });
        duration
    }

    /// Corner `i`'s slot for `c`: the cell and what it holds for `c`
    /// (empty where it holds another corner).
    fn corner_slot(&self, i: usize, key: &[u64; 10]) -> Option<(&Cell<CornerSlot>, CornerSlot)> {
        let cell = self
            .corners
            .get(slot(i, key.iter().copied(), TUBE_MEMO_CORNERS))?;
        let s = cell.get();
        let s = if s.i == i && s.c == *key {
            s
        } else {
            CornerSlot {
                i,
                c: *key,
                timed: Timed::Unknown,
                within: None,
                tol: 0,
            }
        };
        Some((cell, s))
    }

    /// The duration of `plan.corner(i, c)`; `None` where it is refused.
    pub(crate) fn duration(&self, plan: &Planner<'_, '_>, i: usize, c: &Corner) -> Option<f64> {
        let key = corner_key(c);
        let Some((cell, s)) = self.corner_slot(i, &key) else {
            return plan.corner(i, *c).as_ref().map(TubePiece::duration).ok();
        };
        match s.timed {
            Timed::Exact(t) => Some(t),
            Timed::Refused => None,
            Timed::Unknown | Timed::Floor(_) => {
                let t = plan.corner(i, *c).as_ref().map(TubePiece::duration).ok();
                let timed = t.map_or(Timed::Refused, Timed::Exact);
                cell.set(CornerSlot { timed, ..s });
                t
            }
        }
    }

    /// Corner `i` at `c`, judged: its duration where the planner takes it,
    /// `better(duration)` holds and it stays inside the tube
    /// (`plan.measure`, its deviation bound within the tolerance); else
    /// `None`. `better` must be monotone (true at a duration, true at every
    /// shorter one): the cheap rejections go first, a lower bound on a
    /// corner of §10 before its plan (lowered by [`TUBE_FLOOR_RELATIVE`]),
    /// the duration before the measure.
    pub(crate) fn judge(
        &self,
        plan: &Planner<'_, '_>,
        i: usize,
        c: &Corner,
        better: impl Fn(f64) -> bool,
    ) -> Option<f64> {
        let key = corner_key(c);
        let could = |bound: f64| better(bound * (1.0 - TUBE_FLOOR_RELATIVE));
        let Some((cell, mut s)) = self.corner_slot(i, &key) else {
            let mut planned = plan.corner(i, *c);
            let p = planned.as_mut().ok()?;
            let t = p.duration();
            if !better(t) {
                return None;
            }
            plan.measure(i, p);
            return (p.deviation_bound <= plan.tolerance).then_some(t);
        };
        // The piece planned here, measured in place (a piece is large).
        let mut planned = Ok(None);
        let t = match s.timed {
            Timed::Refused => return None,
            Timed::Floor(bound) if !could(bound) => return None,
            Timed::Exact(t) => t,
            Timed::Unknown | Timed::Floor(_) => {
                let floor = Cell::new(None);
                planned = plan.corner_if(i, *c, |bound| {
                    floor.set(Some(bound));
                    could(bound)
                });
                s.timed = match (&planned, floor.get()) {
                    (Ok(Some(p)), _) => Timed::Exact(p.duration()),
                    (Ok(None), Some(bound)) => Timed::Floor(bound),
                    _ => Timed::Refused,
                };
                cell.set(s);
                let Timed::Exact(t) = s.timed else {
                    return None;
                };
                t
            }
        };
        if !better(t) {
            return None;
        }
        let tol = plan.tolerance.to_bits();
        let within = match s.within {
            Some(w) if s.tol == tol => w,
            _ => {
                if !matches!(planned, Ok(Some(_))) {
                    planned = plan.corner(i, *c).map(Some);
                }
                let Ok(Some(p)) = planned.as_mut() else {
                    return None;
                };
                plan.measure(i, p);
                let w = p.deviation_bound <= plan.tolerance;
                cell.set(CornerSlot {
                    within: Some(w),
                    tol,
                    ..s
                });
                w
            }
        };
        within.then_some(t)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::path::{AxisLimits, PathLimits};
    use crate::tube::{families, TUBE_START_REACHES, TUBE_START_REACH_RATIO, TUBE_START_SPEEDS};
    use crate::{Limits, Shape};

    /// The thesis §5.2 path (mm).
    const THESIS: [f64; 10] = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];

    /// Every start-grid corner of the thesis path's first corner, with and
    /// without curves, under both kinds of limits: the memo's answers are
    /// the planner's to the bit (a second memo, and a memo asked twice,
    /// alike), and a corner of §10 is never shorter than its lower bound
    /// (what the search may skip on).
    #[test]
    fn the_memo_answers_what_planning_answers_and_the_bound_is_below() {
        let (v, a, j) = ([259.0; 2], [890.0; 2], [8900.0; 2]);
        let norm = PathLimits::Norm(Limits::new(259.0, 890.0, 8900.0).unwrap());
        let axes = PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap());
        let (mut planned, mut bounded) = (0, 0);
        for limits in [&norm, &axes] {
            let plan = Planner {
                points: &THESIS,
                dim: 2,
                limits,
                shape: Shape::ConstantJerk,
                tolerance: 3.3,
                n: 5,
                detour: None,
            };
            let memo = Memo::new();
            let i = 1;
            let e_max = plan.segment(0).1.min(plan.segment(1).1);
            for (angle, curve) in families(&plan, true) {
                for f in TUBE_START_SPEEDS {
                    let mut reach = e_max;
                    for _ in 0..TUBE_START_REACHES {
                        let base = Corner {
                            reach,
                            angle,
                            curve,
                            ..Corner::STOP
                        };
                        reach *= TUBE_START_REACH_RATIO;
                        let (cap_in, cap_out) = plan.caps(i, &base);
                        let s = f * cap_in.min(cap_out);
                        let c = Corner {
                            s_in: s,
                            s_out: 0.9 * s,
                            ..base
                        };
                        let direct = plan.corner(i, c).ok().map(|mut p| {
                            let t = p.duration();
                            plan.measure(i, &mut p);
                            (t, p.deviation_bound <= plan.tolerance)
                        });
                        let t = direct.map(|(t, _)| t.to_bits());
                        let kept = direct.and_then(|(t, w)| w.then_some(t.to_bits()));
                        // Judged first (the bound may skip it), then timed.
                        let judged = memo.judge(&plan, i, &c, |_| true).map(f64::to_bits);
                        assert_eq!(judged, kept);
                        assert_eq!(memo.duration(&plan, i, &c).map(f64::to_bits), t);
                        assert_eq!(memo.judge(&plan, i, &c, |_| true).map(f64::to_bits), kept);
                        let fresh = Memo::new();
                        assert_eq!(fresh.duration(&plan, i, &c).map(f64::to_bits), t);
                        // The bound the search may skip on is below the plan.
                        if let Some(t) = direct.map(|(t, _)| t) {
                            planned += 1;
                            let bound = core::cell::Cell::new(None);
                            let again = plan.corner_if(i, c, |b| {
                                bound.set(Some(b));
                                true
                            });
                            assert_eq!(
                                again.unwrap().map(|p| p.duration().to_bits()),
                                Some(t.to_bits())
                            );
                            if let Some(b) = bound.get() {
                                bounded += 1;
                                assert!(b * (1.0 - TUBE_FLOOR_RELATIVE) <= t, "{b} > {t}");
                            }
                        }
                        // A line between two of them, timed by the memo and planned.
                        let line = plan
                            .line(0, Corner::STOP, c)
                            .ok()
                            .map(|p| p.duration().to_bits());
                        assert_eq!(
                            memo.line(&plan, 0, &Corner::STOP, &c).map(f64::to_bits),
                            line
                        );
                        assert_eq!(
                            memo.line(&plan, 0, &Corner::STOP, &c).map(f64::to_bits),
                            line
                        );
                    }
                }
            }
        }
        assert!(planned > 100 && bounded > 100, "{planned} {bounded}");
    }
}
