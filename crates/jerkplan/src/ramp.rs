//! One velocity ramp `va → vb` (design §2–§3, thesis §3.3–3.4): an acceleration
//! pulse (peak below `amax`) or a sustained pulse (cruise at `amax`).
//!
//! For a velocity change `w = |vb − va|` and the shape's ramp factor `c`:
//! a full ramp to `amax` takes `T_max = c·amax/jmax` (eq. 2) and changes the
//! velocity by `amax·T_max/2`, so a pulse of peak `amax` changes it by
//! `dV_min = amax·T_max` (eq. 7). Below that, the pulse peaks at
//! `A_p = sqrt(w·jmax/c)` with `T = c·A_p/jmax` (eqs. 8–11 for sine); above
//! it, an acceleration cruise of `(w − dV_min)/amax` is inserted. Every
//! shape's ramp is symmetric about the line from its start to its end, so its
//! distance is `(va + vb)/2 · duration` (design §3).

use libm::sqrt;

/// The limits as one velocity ramp sees them, derived once per plan.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RampKinematics {
    /// Usable acceleration limit (after the shape's overshoot compensation).
    pub a_max: f64,
    /// `T_max = c·a_max/j_max`, eq. 2.
    pub t_max: f64,
    /// `dV_min = a_max·T_max`, eq. 7: the velocity change of a full pulse.
    pub dv_min: f64,
    /// `sqrt(c/j_max)`: `T = sqrt(c·w/j_max)` for a pulse of change `w`.
    pub sqrt_c_over_j: f64,
}

impl RampKinematics {
    pub fn new(c: f64, a_max: f64, j_max: f64) -> Self {
        let t_max = c * a_max / j_max;
        RampKinematics {
            a_max,
            t_max,
            dv_min: a_max * t_max,
            sqrt_c_over_j: sqrt(c / j_max),
        }
    }

    /// Peak acceleration magnitude, ramp time and acceleration-cruise time
    /// for a velocity change of magnitude `w ≥ 0`.
    pub fn pulse(&self, w: f64) -> Pulse {
        if w >= self.dv_min {
            Pulse {
                a_peak: self.a_max,
                t_ramp: self.t_max,
                t_cruise: (w - self.dv_min) / self.a_max,
            }
        } else {
            // w = A_p·T with T = c·A_p/j: T = sqrt(c·w/j), A_p = w/T.
            let t_ramp = self.sqrt_c_over_j * sqrt(w);
            let a_peak = if t_ramp > 0.0 { w / t_ramp } else { 0.0 };
            Pulse {
                a_peak,
                t_ramp,
                t_cruise: 0.0,
            }
        }
    }

    /// Duration of a ramp of velocity change `w ≥ 0`.
    pub fn duration(&self, w: f64) -> f64 {
        if w >= self.dv_min {
            w / self.a_max + self.t_max
        } else {
            2.0 * self.sqrt_c_over_j * sqrt(w)
        }
    }

    /// Distance of the ramp `va → vb` (both ≥ 0): `(va + vb)/2 · duration`.
    pub fn distance(&self, va: f64, vb: f64) -> f64 {
        0.5 * (va + vb) * self.duration(libm::fabs(vb - va))
    }

    /// `duration(w + dw) − duration(w)` for `w, dw ≥ 0`, without the
    /// cancellation of the plain difference (the peak solve needs the excess
    /// distance of a tiny extra velocity change accurately).
    pub fn duration_increase(&self, w: f64, dw: f64) -> f64 {
        let w2 = w + dw;
        let pulse = |a: f64, b: f64| {
            // 2·sqrt(c/j)·(sqrt(b) − sqrt(a)) = 2·sqrt(c/j)·(b − a)/(sqrt(b) + sqrt(a)).
            let den = sqrt(b) + sqrt(a);
            if den > 0.0 {
                2.0 * self.sqrt_c_over_j * (b - a) / den
            } else {
                0.0
            }
        };
        if w >= self.dv_min {
            dw / self.a_max
        } else if w2 <= self.dv_min {
            pulse(w, w2)
        } else {
            pulse(w, self.dv_min) + (w2 - self.dv_min) / self.a_max
        }
    }

    /// `d(duration)/dw · x` for `w ≥ x² ≥ 0`, finite at `w = 0` (the peak
    /// solve's change of variable `v = v_lo + x²` needs exactly this).
    pub fn duration_slope_times(&self, w: f64, x: f64) -> f64 {
        if w >= self.dv_min {
            x / self.a_max
        } else if w > 0.0 {
            self.sqrt_c_over_j * x / sqrt(w)
        } else {
            self.sqrt_c_over_j
        }
    }
}

/// The timing of one velocity ramp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Pulse {
    /// Peak acceleration magnitude `A_p ≤ a_max`.
    pub a_peak: f64,
    /// Time of the acceleration ramp up (and of the ramp down).
    pub t_ramp: f64,
    /// Time at `A_p` between them (0 unless `A_p = a_max`).
    pub t_cruise: f64,
}
