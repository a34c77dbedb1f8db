//! What a control tick consumes: the measured state of the biped, what is known about the
//! current step (the configuration latched at its start), and the interface every torque
//! law implements, on the host and on the microcontroller alike.

use super::model::{Coordinates, DOF, Torques};
use crate::integrate::OdeState;

/// Position and velocity of the biped in extended coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BipedState {
    /// Extended configuration q.
    pub q: Coordinates,
    /// q̇.
    pub qd: Coordinates,
}

impl BipedState {
    /// Every coordinate and rate zero (a placeholder for storage not yet set up).
    pub const ZERO: Self = {
        let zero = Coordinates::from_array_storage(nalgebra::ArrayStorage([[0.0; DOF]; 1]));
        Self { q: zero, qd: zero }
    };

    /// Whether every entry of q and q̇ is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.q.iter().chain(self.qd.iter()).all(|v| v.is_finite())
    }
}

/// The state is its own rate type: (q, q̇) advances along (q̇, q̈).
impl OdeState for BipedState {
    fn advanced(&self, rate: &Self, h: f64) -> Self {
        Self {
            q: self.q + rate.q * h,
            qd: self.qd + rate.qd * h,
        }
    }
}

/// What the controller knows about the current step, reported by the plant (a contact
/// switch on the robot, the impact handler in simulation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepContext {
    /// Steps completed so far (0 during the first).
    pub step: u32,
    /// Time the current step began, s.
    pub started_at: f64,
    /// q⁺, the configuration latched at the start of the step (after relabelling): the
    /// state-based time τ(q) of thesis (4.8) is measured from its hip position.
    pub start_configuration: Coordinates,
}

impl StepContext {
    /// The first step, begun at t = 0 in configuration `q`.
    #[must_use]
    pub fn first(q: &Coordinates) -> Self {
        Self {
            step: 0,
            started_at: 0.0,
            start_configuration: *q,
        }
    }
}

/// A torque law sampled once per control tick and held until the next.
pub trait TorqueController {
    /// Joint torques (θ_sa … θ_nsa order) for the measured `state` at time `t`.
    fn torques(&mut self, t: f64, state: &BipedState, step: &StepContext) -> Torques;
}
