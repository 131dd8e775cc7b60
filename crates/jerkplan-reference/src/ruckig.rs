//! The adaptor to Ruckig (crate `ruckig` 0.19): our requests written into
//! its input, its `calculate`, its duration and trajectory, and the
//! constants of its own that decide what a comparison may count as its
//! imprecision rather than ours.
//!
//! ```
//! use jerkplan_reference::requests::in_limit_requests;
//! use jerkplan_reference::ruckig::Reference;
//! let axes = in_limit_requests(3, 1);
//! let mut reference = Reference::new(axes.len());
//! let _t: Option<f64> = reference.duration(&axes);
//! ```

use crate::requests::{Columns, Request};
use ::ruckig::{ControlInterface, InputParameter, Ruckig, Trajectory};

/// Ruckig's `Profile::p_precision` (include/ruckig/profile.hpp): it accepts
/// a profile whose end position misses the target by up to this much
/// (absolute), so its duration may be off by this over the speed scale.
pub const P_PRECISION: f64 = 1e-8;

/// The longest trajectory Ruckig returns, in seconds
/// (`calculator_target.hpp`: `ErrorTrajectoryDuration` beyond it).
pub const MAX_DURATION: f64 = 7.6e3;

/// One Ruckig instance of a fixed number of axes with its input and output,
/// kept between calls: the input is written in place, target acceleration
/// zero (every comparison's target is `(p2, v2, 0)`).
///
/// ```
/// use jerkplan_reference::requests::{make_request, SplitMix};
/// use jerkplan_reference::ruckig::Reference;
/// let r = make_request(jerkplan::Shape::ConstantJerk, SplitMix(1).raw());
/// let t = Reference::new(1).duration(&[r]);
/// # let _ = t;
/// ```
pub struct Reference {
    ruckig: Ruckig,
    input: InputParameter,
    trajectory: Trajectory,
}

impl Reference {
    /// Position control of `dofs` axes, offline (`calculate` only).
    ///
    /// ```
    /// let reference = jerkplan_reference::ruckig::Reference::new(7);
    /// # let _ = reference;
    /// ```
    pub fn new(dofs: usize) -> Self {
        Reference {
            ruckig: Ruckig::new_direct_and_offline(dofs),
            input: InputParameter::new(dofs),
            trajectory: Trajectory::new_direct(dofs),
        }
    }

    /// Velocity control (`ControlInterface::Velocity`: the target is the
    /// velocity alone) of `dofs` axes.
    ///
    /// ```
    /// let reference = jerkplan_reference::ruckig::Reference::velocity(1);
    /// # let _ = reference;
    /// ```
    pub fn velocity(dofs: usize) -> Self {
        let mut r = Reference::new(dofs);
        r.input.control_interface = ControlInterface::Velocity;
        r
    }

    /// Writes `axes` (one request an axis, as many as the instance has)
    /// into the input.
    ///
    /// ```
    /// # use jerkplan_reference::requests::in_limit_requests;
    /// # use jerkplan_reference::ruckig::Reference;
    /// let mut reference = Reference::new(2);
    /// reference.set(&in_limit_requests(2, 1));
    /// let _t = reference.calculate();
    /// ```
    pub fn set(&mut self, axes: &[Request]) {
        let i = &mut self.input;
        for (k, r) in axes.iter().enumerate() {
            i.current_position[k] = r.p1;
            i.current_velocity[k] = r.v1;
            i.current_acceleration[k] = r.a1;
            i.target_position[k] = r.p2;
            i.target_velocity[k] = r.v2;
            i.target_acceleration[k] = 0.0;
            i.max_velocity[k] = r.limits.max_velocity();
            i.max_acceleration[k] = r.limits.max_acceleration();
            i.max_jerk[k] = r.limits.max_jerk();
        }
    }

    /// Writes many axes given as columns into the input.
    ///
    /// ```
    /// # use jerkplan_reference::requests::{in_limit_requests, Columns};
    /// # use jerkplan_reference::ruckig::Reference;
    /// let c = Columns::of(&in_limit_requests(7, 1));
    /// let mut reference = Reference::new(c.axes());
    /// reference.set_columns(&c);
    /// let _t = reference.calculate();
    /// ```
    pub fn set_columns(&mut self, c: &Columns) {
        let i = &mut self.input;
        i.current_position.copy_from_slice(&c.p1);
        i.current_velocity.copy_from_slice(&c.v1);
        i.current_acceleration.copy_from_slice(&c.a1);
        i.target_position.copy_from_slice(&c.p2);
        i.target_velocity.copy_from_slice(&c.v2);
        i.target_acceleration.iter_mut().for_each(|a| *a = 0.0);
        i.max_velocity.copy_from_slice(&c.vmax);
        i.max_acceleration.copy_from_slice(&c.amax);
        i.max_jerk.copy_from_slice(&c.jmax);
    }

    /// Ruckig's `calculate` on the input as set (the wrapper copies it into
    /// C++ on every call): the time-optimal duration, or `None` where
    /// Ruckig reports an error.
    ///
    /// ```
    /// # use jerkplan_reference::requests::in_limit_requests;
    /// # use jerkplan_reference::ruckig::Reference;
    /// let mut reference = Reference::new(1);
    /// reference.set(&in_limit_requests(1, 1));
    /// if let Some(t) = reference.calculate() {
    ///     assert!(t >= 0.0);
    /// }
    /// ```
    pub fn calculate(&mut self) -> Option<f64> {
        match self.ruckig.calculate(&mut self.input, &mut self.trajectory) {
            ::ruckig::Result::Working | ::ruckig::Result::Finished => {
                Some(self.trajectory.get_duration())
            }
            _ => None,
        }
    }

    /// [`set`](Self::set) and [`calculate`](Self::calculate).
    ///
    /// ```
    /// # use jerkplan_reference::requests::in_limit_requests;
    /// let t = jerkplan_reference::ruckig::Reference::new(1).duration(&in_limit_requests(1, 1));
    /// # let _ = t;
    /// ```
    pub fn duration(&mut self, axes: &[Request]) -> Option<f64> {
        self.set(axes);
        self.calculate()
    }

    /// The trajectory of the last successful [`calculate`](Self::calculate).
    ///
    /// ```
    /// # use jerkplan_reference::requests::in_limit_requests;
    /// # use jerkplan_reference::ruckig::Reference;
    /// let mut reference = Reference::new(1);
    /// if let Some(t) = reference.duration(&in_limit_requests(1, 1)) {
    ///     let (p_end, _v, _a) = reference.trajectory().at_time(t);
    ///     # let _ = p_end;
    /// }
    /// ```
    pub fn trajectory(&self) -> &Trajectory {
        &self.trajectory
    }
}
