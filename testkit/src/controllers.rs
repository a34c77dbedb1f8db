//! Torque laws that exercise the simulator without a walking controller.

use controller::biped::{
    BipedModel, BipedState, Coordinates, JOINTS, Kinematics, StepContext, TorqueController,
    Torques, index,
};

/// Joint PD with gravity compensation about a fixed posture: u = G₂(q) + K_p(θ* − θ) −
/// K_d θ̇. A test and benchmark controller, not a walking controller.
pub struct JointPd {
    model: BipedModel,
    /// Target joint angles (θ_sa … θ_nsa).
    pub target: [f64; JOINTS],
    /// Proportional gain, N·m/rad.
    pub kp: f64,
    /// Derivative gain, N·m·s/rad.
    pub kd: f64,
}

impl JointPd {
    /// A PD law holding `target`.
    #[must_use]
    pub fn new(model: BipedModel, target: [f64; JOINTS], kp: f64, kd: f64) -> Self {
        Self {
            model,
            target,
            kp,
            kd,
        }
    }
}

impl TorqueController for JointPd {
    fn torques(&mut self, _t: f64, state: &BipedState, _step: &StepContext) -> Torques {
        let gravity = self
            .model
            .bias_forces(&Kinematics::new(&state.q, &Coordinates::zeros()));
        Torques::from_fn(|i, _| {
            let j = index::JOINT_START + i;
            gravity[j] + self.kp * (self.target[i] - state.q[j]) - self.kd * state.qd[j]
        })
    }
}

/// Zero torque on every joint.
pub struct Limp;

impl TorqueController for Limp {
    fn torques(&mut self, _t: f64, _state: &BipedState, _step: &StepContext) -> Torques {
        Torques::zeros()
    }
}
