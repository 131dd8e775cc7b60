//! Orientation along a path (thesis end of ch. 4, design §5): unit quaternions
//! `(w, x, y, z)` at way points; between two, the relative rotation's
//! axis-angle (shortest way) follows a rest-to-rest 1-D [`Segment`] under
//! angular limits. The rotation stops at each way point, when the
//! translation passes it (the middle of its blend).
//!
//! Why blending is not used for orientation (thesis): matching end
//! conditions through the non-linear rotation group is costly; a
//! rest-to-rest rotation about one fixed axis per section is exact and
//! cheap, and its angular velocity, acceleration and jerk are the axis
//! times the 1-D profile's derivatives.

use crate::error::{Error, Field};
use crate::limits::Limits;
use crate::quintic::State;
use crate::segment::{plan_segment, plan_segment_from, Segment};
use crate::shape::Shape;
use crate::tolerance::LIMIT_RELATIVE;
use libm::{atan2, cos, sin, sqrt};

/// A unit quaternion `[w, x, y, z]`.
pub type Quaternion = [f64; 4];

/// Hamilton product `a ⊗ b`.
pub fn multiply(a: &Quaternion, b: &Quaternion) -> Quaternion {
    let [aw, ax, ay, az] = *a;
    let [bw, bx, by, bz] = *b;
    [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]
}

/// The conjugate (the inverse of a unit quaternion).
pub fn conjugate(q: &Quaternion) -> Quaternion {
    [q[0], -q[1], -q[2], -q[3]]
}

/// Rotates vector `v` by unit quaternion `q`.
pub fn rotate(q: &Quaternion, v: [f64; 3]) -> [f64; 3] {
    let p = multiply(&multiply(q, &[0.0, v[0], v[1], v[2]]), &conjugate(q));
    [p[1], p[2], p[3]]
}

/// Axis and angle `θ ∈ [0, π]` of a unit quaternion with `w ≥ 0`:
/// `θ = 2·atan2(|v|, w)` is accurate for small and large angles alike
/// (unlike `2·acos(w)`). The axis is `x` for the identity.
///
/// ```
/// use jerkplan::orientation::axis_angle;
/// let (axis, theta) = axis_angle(&[1.0, 0.0, 2.44e-162, 0.0]);
/// assert_eq!(axis, [0.0, 1.0, 0.0]);
/// assert_eq!(theta, 4.88e-162);
/// ```
pub fn axis_angle(q: &Quaternion) -> ([f64; 3], f64) {
    // |v| scaled by its largest component: a component below 1.5e-154
    // squares to a subnormal (2.44e-162 to 5e-324, one significant bit),
    // and the axis then had a length of 1.1, which broke the angular jerk
    // limit by as much (found by `fuzz/`: path target, design §7.1).
    let m = libm::fabs(q[1]).max(libm::fabs(q[2])).max(libm::fabs(q[3]));
    if m == 0.0 {
        return ([1.0, 0.0, 0.0], 0.0);
    }
    let (x, y, z) = (q[1] / m, q[2] / m, q[3] / m);
    let root = sqrt(x * x + y * y + z * z);
    ([x / root, y / root, z / root], 2.0 * atan2(m * root, q[0]))
}

/// Orientations of a path's way points and the angular limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orientations<'a> {
    /// `n·4` numbers: one quaternion `(w, x, y, z)` per way point. Need not
    /// be normalised; must not be zero.
    pub quaternions: &'a [f64],
    /// Limits on the angular velocity, acceleration and jerk (radians).
    pub limits: Limits,
}

/// One section's rotation, from way point `i` to `i + 1`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RotationPlan {
    /// Orientation at way point `i`, normalised and sign-aligned with the
    /// previous one (so the relative rotation is the shortest way).
    q: Quaternion,
    /// Rotation axis in the world frame (`R(q_i)·n`).
    axis: [f64; 3],
    /// Rotation axis in the frame of `q_i`.
    axis_local: [f64; 3],
    /// The rest-to-rest angle profile `0 → θ`, its minimum-time plan.
    angle: Option<Segment>,
    /// Start time of the section (when the translation passes way point i).
    pub(crate) t0: f64,
    /// Time stretch: the profile runs over `λ·duration` so the rotation
    /// arrives together with the translation (`λ ≥ 1`).
    pub(crate) stretch: f64,
}

impl RotationPlan {
    /// The one rotation slot of a path at rest at a single way point with
    /// the orientation `o.quaternions` (one quaternion, normalised here; the
    /// limits are not used: nothing rotates). With one point and one
    /// `WaypointPlan::default()`, [`crate::path::Path::at_rest`] gives that
    /// path (a binding's merge of way points that are all equal).
    ///
    /// ```
    /// use jerkplan::orientation::{Orientations, RotationPlan};
    /// use jerkplan::Limits;
    /// let o = Orientations { quaternions: &[2.0, 0.0, 0.0, 0.0], limits: Limits::new(1.0, 1.0, 1.0).unwrap() };
    /// assert_eq!(RotationPlan::at_rest(&o).unwrap().start(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    pub fn at_rest(o: &Orientations<'_>) -> Result<RotationPlan, Error> {
        let mut slots = [RotationPlan::default()];
        plan_rotations(o, Shape::Sine, &mut slots)?;
        let [slot] = slots;
        Ok(slot)
    }

    /// Minimum duration of this section's rotation.
    pub fn min_duration(&self) -> f64 {
        self.angle.map_or(0.0, |s| s.duration())
    }

    /// The section's start orientation (normalised, sign-aligned).
    pub fn start(&self) -> Quaternion {
        self.q
    }

    /// The rotation angle of the section (radians).
    pub fn angle(&self) -> f64 {
        self.angle
            .map_or(0.0, |s| s.control_points().last().map_or(0.0, |c| c.p))
    }
}

/// Normalises and sign-aligns the quaternions and plans each section's
/// minimum-time rotation.
pub(crate) fn plan_rotations(
    o: &Orientations<'_>,
    shape: Shape,
    rotations: &mut [RotationPlan],
) -> Result<(), Error> {
    let n = rotations.len();
    if o.quaternions.len() != 4 * n {
        return Err(Error::WrongLength {
            field: Field::Orientation,
            expected: 4 * n,
            actual: o.quaternions.len(),
        });
    }
    let mut prev: Option<Quaternion> = None;
    for i in 0..n {
        let raw = o.quaternions.get(4 * i..4 * i + 4).unwrap_or(&[]);
        let mut q = [0.0; 4];
        for (d, s) in q.iter_mut().zip(raw) {
            if !s.is_finite() {
                return Err(Error::NotFiniteAt {
                    field: Field::Orientation,
                    index: i,
                    value: *s,
                });
            }
            *d = *s;
        }
        let m = q.iter().fold(0.0f64, |m, x| m.max(libm::fabs(*x)));
        if m == 0.0 {
            return Err(Error::OutOfDomainAt {
                field: Field::Orientation,
                index: i,
                value: 0.0,
            });
        }
        // Scale first: no overflow or underflow in the norm. Divide by m
        // and the root in [1, 2] separately: their product |q| overflows
        // for components near f64::MAX (found by `fuzz/`: path target,
        // q = (MAX, MAX, MAX, 1e12) became (0, 0, 0, 0)).
        let root = sqrt(q.iter().map(|x| (x / m) * (x / m)).sum::<f64>());
        q.iter_mut().for_each(|x| *x = (*x / m) / root);
        if let Some(p) = prev {
            // q and −q are one orientation: pick the one nearer the previous.
            if p.iter().zip(&q).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
                q.iter_mut().for_each(|x| *x = -*x);
            }
            if let Some(slot) = rotations.get_mut(i - 1) {
                let rel = multiply(&conjugate(&p), &q);
                let (axis_local, theta) = axis_angle(&rel);
                slot.axis_local = axis_local;
                slot.axis = rotate(&p, axis_local);
                slot.angle = Some(plan_segment(0.0, theta, 0.0, 0.0, 0.0, &o.limits, shape)?);
            }
        }
        if let Some(slot) = rotations.get_mut(i) {
            *slot = RotationPlan {
                q,
                ..RotationPlan::default()
            };
            slot.stretch = 1.0;
        }
        prev = Some(q);
    }
    Ok(())
}

/// Orientation, angular velocity, acceleration and jerk (world frame).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AngularState {
    /// Unit quaternion `(w, x, y, z)`.
    pub q: Quaternion,
    /// Angular velocity.
    pub w: [f64; 3],
    /// Angular acceleration.
    pub dw: [f64; 3],
    /// Angular jerk.
    pub ddw: [f64; 3],
}

impl RotationPlan {
    /// The state at time `tau ∈ [0, λ·duration]` after the section's start.
    pub(crate) fn at(&self, tau: f64) -> AngularState {
        let Some(seg) = self.angle else {
            return AngularState {
                q: self.q,
                ..AngularState::default()
            };
        };
        let l = self.stretch;
        let s = seg.at(tau / l);
        let (v, a, j) = (s.v / l, s.a / (l * l), s.j / (l * l * l));
        let h = 0.5 * s.p;
        let n = self.axis_local;
        let r = [cos(h), n[0] * sin(h), n[1] * sin(h), n[2] * sin(h)];
        let ax = self.axis;
        AngularState {
            q: multiply(&self.q, &r),
            w: [ax[0] * v, ax[1] * v, ax[2] * v],
            dw: [ax[0] * a, ax[1] * a, ax[2] * a],
            ddw: [ax[0] * j, ax[1] * j, ax[2] * j],
        }
    }

    /// The rest of this section's rotation from `tau` after its start
    /// (`tau` within its stretched duration), as a plan starting at 0: the
    /// quickest jerk-bounded completion under `limits` from the rotation's
    /// angle, angular speed, acceleration (and, for `Smooth`, jerk) there
    /// to the section's end orientation at rest ([`plan_segment_from`]
    /// along the section's fixed axis), where that ends sooner than the
    /// planned profile does; else the planned profile itself, re-timed
    /// (design §5, "Stopping with orientations"). q, ω, dω are continuous
    /// at `tau` (the same axis, the same angular state), and the angular
    /// limits hold: a completion that passes them by more than
    /// [`LIMIT_RELATIVE`] is not taken. One that turns back on the axis
    /// (from the backward lobe the sine shape's quintic starts a rotation
    /// with, or overshooting the end angle and coming back) is: about one
    /// fixed axis that is only the angle going back, within the limits.
    /// `None` where nothing is left to rotate.
    pub(crate) fn finish_from(&self, tau: f64, limits: &Limits, shape: Shape) -> Option<Self> {
        let seg = self.angle?;
        let l = self.stretch;
        let left = l * seg.duration() - tau;
        if !(left > 0.0) || !(tau >= 0.0) {
            return None;
        }
        let planned = RotationPlan { t0: -tau, ..*self };
        let s = seg.at(tau / l);
        let start = State {
            p: s.p,
            v: s.v / l,
            a: s.a / (l * l),
            j: if shape == Shape::Smooth {
                s.j / (l * l * l)
            } else {
                0.0
            },
        };
        let Ok(quick) = plan_segment_from(&start, self.angle(), 0.0, limits, shape) else {
            return Some(planned);
        };
        let over = |x: f64, m: f64| x > m * (1.0 + LIMIT_RELATIVE);
        let breaks = quick.pieces().iter().any(|q| {
            over(q.max_abs_velocity(), limits.max_velocity())
                || over(q.max_abs_acceleration(), limits.max_acceleration())
                || over(q.max_abs_jerk(), limits.max_jerk())
        });
        if breaks || !(quick.duration() < left) {
            return Some(planned);
        }
        Some(RotationPlan {
            angle: Some(quick),
            t0: 0.0,
            stretch: 1.0,
            ..*self
        })
    }

    /// The orientation at this section's start, at rest.
    pub(crate) fn rest(&self) -> AngularState {
        AngularState {
            q: self.q,
            ..AngularState::default()
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod finish_tests {
    use super::*;

    /// A stop's completion of a rotation in progress (design §5, "Stopping
    /// with orientations"): from a section stretched 3× to its
    /// translation, every shape, at 0.5 %…90 % of it, the completion starts
    /// in the planned angular state (q, ω, dω), ends at the section's end
    /// orientation at rest, keeps the angular limits, and is quicker than
    /// the planned rest (with a stretch of 3, much quicker).
    #[test]
    fn a_rotation_in_progress_finishes_quicker_from_its_state() {
        let lim = Limits::new(1.5, 6.0, 60.0).unwrap();
        let h = 0.5f64 * 1.2;
        let q = [
            1.0,
            0.0,
            0.0,
            0.0,
            h.cos(),
            0.0,
            h.sin() * 0.6,
            h.sin() * 0.8,
        ];
        let o = Orientations {
            quaternions: &q,
            limits: lim,
        };
        for shape in Shape::ALL {
            let mut slots = [RotationPlan::default(); 2];
            plan_rotations(&o, shape, &mut slots).unwrap();
            let mut r = slots[0];
            r.stretch = 3.0;
            let total = r.stretch * r.min_duration();
            for x in [0.005, 0.02, 0.1, 0.3, 0.5, 0.7, 0.9] {
                let tau = x * total;
                let f = r.finish_from(tau, &lim, shape).unwrap();
                assert_eq!(f.t0, 0.0, "{shape:?} {x}: re-timed");
                let (a, b) = (r.at(tau), f.at(0.0));
                for (u, v) in a.q.iter().zip(&b.q).chain(a.w.iter().zip(&b.w)) {
                    assert!((u - v).abs() <= 1e-12, "{shape:?} {x}: {a:?} vs {b:?}");
                }
                for (u, v) in a.dw.iter().zip(&b.dw) {
                    assert!((u - v).abs() <= 1e-9, "{shape:?} {x}: {a:?} vs {b:?}");
                }
                let d = f.min_duration();
                assert!(
                    d < 0.8 * (total - tau),
                    "{shape:?} {x}: {d} of {}",
                    total - tau
                );
                let end = f.at(d);
                let goal = slots[1].start();
                let dot: f64 = end.q.iter().zip(&goal).map(|(u, v)| u * v).sum();
                assert!((dot - 1.0).abs() <= 1e-12, "{shape:?} {x}: end {:?}", end.q);
                let tol = 1.0 + LIMIT_RELATIVE;
                let n = |v: [f64; 3]| sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                for k in 0..=1000 {
                    let s = f.at(d * k as f64 / 1000.0);
                    assert!(n(s.w) <= lim.max_velocity() * tol, "{shape:?} {x}: ω");
                    assert!(n(s.dw) <= lim.max_acceleration() * tol, "{shape:?} {x}: dω");
                    assert!(n(s.ddw) <= lim.max_jerk() * tol, "{shape:?} {x}: ddω");
                }
            }
            assert!(r.finish_from(total, &lim, shape).is_none());
        }
    }
}
