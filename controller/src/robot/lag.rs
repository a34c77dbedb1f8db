//! Motors told to the loop as first-order lags (host feature `motor-lag`,
//! [`RobotLoop::set_motor_time_constant`](super::RobotLoop::set_motor_time_constant)).
//!
//! Owns the loop's estimate of the torques the six motors have, in their fixed labelling,
//! and the arithmetic between a command and what it delivers. Each motor follows its
//! command c as u̇ = (c − u)/τ, and what a control period of length h delivers is the lag's
//! mean over it from the torque u it starts at:
//!
//! ū = m u + (1 − m) c,  m = τ/h · (1 − e^(−h/τ)),
//!
//! the model `plant::MotorLag` simulates. So from u and a command bound c ∈ [c_lo, c_hi]
//! the torque a period can deliver is the interval [m u + (1 − m) c_lo, m u + (1 − m)
//! c_hi] (the walking QP's torque bounds, in which its torque variable is the delivered
//! mean), and the command that delivers ū is the lag's inverse, c = (ū − m u)/(1 − m). The
//! estimate u advances by the time that passed since the last command under that command,
//! u ← c + (u − c) e^(−Δt/τ), so across an impact each motor keeps its torque, whichever
//! role its leg takes.
//!
//! Does not own the command's limits (the loop's [`TorqueLimits`](super::TorqueLimits), whose
//! output is what the estimate follows) or the QP (the walking controller's, which takes
//! the interval through `WalkingController::set_torque_interval`).

use super::motors::{MOTORS, MotorTorques};
use crate::error::ParameterError;

/// The loop's model and estimate of its motors' first-order lag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorLagModel {
    time_constant: f64,
    /// m = τ/h·(1 − e^(−h/τ)): the share of its starting torque a period's mean keeps.
    period_mean: f64,
    /// The estimated torques at `at`, and the command they follow since.
    torque: MotorTorques,
    command: MotorTorques,
    at: f64,
    started: bool,
}

impl MotorLagModel {
    /// Motors at rest lagging with `time_constant` (s, finite and > 0) at the control
    /// `period` (s, finite and > 0).
    pub fn new(time_constant: f64, period: f64) -> Result<Self, ParameterError> {
        ParameterError::require_positive("controller.motor_time_constant", time_constant)?;
        ParameterError::require_positive("clock period", period)?;
        let period_mean = time_constant / period * (1.0 - libm::exp(-period / time_constant));
        Ok(Self {
            time_constant,
            period_mean,
            torque: [0.0; MOTORS],
            command: [0.0; MOTORS],
            at: 0.0,
            started: false,
        })
    }

    /// τ, s.
    #[must_use]
    pub fn time_constant(&self) -> f64 {
        self.time_constant
    }

    /// m: the share of the starting torque a whole period's mean keeps.
    #[must_use]
    pub fn period_mean(&self) -> f64 {
        self.period_mean
    }

    /// The estimated torques on the motors at the last [`Self::advance`].
    #[must_use]
    pub fn torques(&self) -> &MotorTorques {
        &self.torque
    }

    /// Moves the estimate to time `t` under the last command (a time before the last one
    /// moves it nowhere).
    pub fn advance(&mut self, t: f64) {
        let elapsed = if self.started {
            (t - self.at).max(0.0)
        } else {
            0.0
        };
        let decay = libm::exp(-elapsed / self.time_constant);
        for (u, c) in self.torque.iter_mut().zip(&self.command) {
            *u = c + (*u - c) * decay;
        }
        self.at = t;
        self.started = true;
    }

    /// Moves the estimate `period` on from the last time (a tick without a frame).
    pub fn advance_by(&mut self, period: f64) {
        self.advance(self.at + period);
    }

    /// What the coming period delivers under `command`, from the estimate now.
    #[must_use]
    pub fn delivered(&self, command: &MotorTorques) -> MotorTorques {
        let m = self.period_mean;
        let mut out = [0.0; MOTORS];
        for ((o, u), c) in out.iter_mut().zip(&self.torque).zip(command) {
            *o = m * u + (1.0 - m) * c;
        }
        out
    }

    /// The command that delivers `wanted` over the coming period (the lag's inverse).
    #[must_use]
    pub fn command_for(&self, wanted: &MotorTorques) -> MotorTorques {
        let m = self.period_mean;
        let mut out = [0.0; MOTORS];
        for ((o, u), w) in out.iter_mut().zip(&self.torque).zip(wanted) {
            *o = (w - m * u) / (1.0 - m);
        }
        out
    }

    /// Per motor, the delivered torques the commands in `[lower, upper]` reach over the
    /// coming period.
    #[must_use]
    pub fn reachable(&self, lower: &MotorTorques, upper: &MotorTorques) -> [MotorTorques; 2] {
        [self.delivered(lower), self.delivered(upper)]
    }

    /// The motors got `command` at the last [`Self::advance`]'s time.
    pub fn commanded(&mut self, command: &MotorTorques) {
        if command.iter().all(|c| c.is_finite()) {
            self.command = *command;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn impossible_time_constants_are_refused() {
        for tau in [0.0, -0.005, f64::NAN, f64::INFINITY] {
            let e = MotorLagModel::new(tau, 0.001);
            assert!(e.is_err(), "{tau}");
        }
        assert!(MotorLagModel::new(0.005, 0.001).is_ok());
    }

    #[test]
    fn the_inverse_delivers_what_was_asked() {
        let mut lag = MotorLagModel::new(0.005, 0.001).unwrap();
        lag.advance(0.0);
        lag.commanded(&[10.0; MOTORS]);
        lag.advance(0.003);
        let wanted = [1.0, -2.0, 3.0, -4.0, 5.0, -6.0];
        let command = lag.command_for(&wanted);
        for (d, w) in lag.delivered(&command).iter().zip(&wanted) {
            assert!((d - w).abs() < 1e-12, "{d} vs {w}");
        }
    }
}
