//! Per-joint bounds on the QP's torques for one tick (host feature `motor-lag`,
//! [`WalkingController::set_torque_interval`](super::WalkingController::set_torque_interval)).
//!
//! Owns the rows: with an interval told, the QP's torque bounds are u_j ∈ [lower_j, upper_j]
//! (the torque rows of the layout, `torque_bound_rows`), in place of ±`torque_limit`. The
//! robot loop tells the lag's reachable interval, so that the QP's torque variable is what
//! the motors deliver over the coming period. Does not own where the interval comes from
//! (`robot::lag`).

use super::layout::{self, WalkingQp};
use crate::biped::{JOINTS, Torques, relabel_torques};

/// Lower and upper bounds of each joint's torque, N·m, in the labelling of the state the
/// tick is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorqueInterval {
    /// Each joint's least torque.
    pub lower: [f64; JOINTS],
    /// Each joint's greatest torque.
    pub upper: [f64; JOINTS],
    /// Each joint's torque on its motor now (the lag's estimate): the cost's
    /// w|u − present|² measures a tick's change from it.
    pub present: [f64; JOINTS],
}

impl TorqueInterval {
    /// The same bounds in the other labelling (a tick that plans for the state after a
    /// predicted impact).
    #[must_use]
    pub fn relabelled(&self) -> Self {
        let swap = |v: &[f64; JOINTS]| -> [f64; JOINTS] {
            let r = relabel_torques(&Torques::from(*v));
            core::array::from_fn(|i| r.get(i).copied().unwrap_or(0.0))
        };
        Self {
            lower: swap(&self.lower),
            upper: swap(&self.upper),
            present: swap(&self.present),
        }
    }

    /// Whether every bound is finite and each lower one at most its upper one.
    #[must_use]
    pub fn is_valid(&self) -> bool {
        self.present.iter().all(|p| p.is_finite())
            && self
                .lower
                .iter()
                .zip(&self.upper)
                .all(|(l, u)| l.is_finite() && u.is_finite() && l <= u)
    }
}

/// Adds w|u − present|² to the cost (½xᵀHx + fᵀx: 2w on H's torque diagonal, −2w·present
/// to f's torque entries); nothing for w = 0.
pub(super) fn change_cost(problem: &mut WalkingQp, interval: &TorqueInterval, weight: f64) {
    if weight <= 0.0 {
        return;
    }
    for (joint, present) in layout::variable::TORQUES.zip(&interval.present) {
        if let Some(h) = problem
            .hessian
            .get_mut(joint)
            .and_then(|r| r.get_mut(joint))
        {
            *h += 2.0 * weight;
        }
        if let Some(f) = problem.linear.get_mut(joint) {
            *f -= 2.0 * weight * present;
        }
    }
}

/// Writes `interval` into the QP's torque rows (`sign·u_j ≤ b`).
pub(super) fn rows(problem: &mut WalkingQp, interval: &TorqueInterval) {
    for (r, joint, sign) in layout::torque_bound_rows() {
        let Some(bound) = (if sign > 0.0 {
            interval.upper.get(joint).copied()
        } else {
            interval.lower.get(joint).map(|l| -l)
        }) else {
            continue;
        };
        if let (Some(a), Some(b)) = (problem.ineq_matrix.get_mut(r), problem.ineq_rhs.get_mut(r)) {
            a.fill(0.0);
            if let Some(entry) = a.get_mut(joint) {
                *entry = sign;
            }
            *b = bound;
        }
    }
}
