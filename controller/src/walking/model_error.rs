//! The model's acceleration error fed forward (the host's feature `model-error`): the QP's
//! joint accelerations q̈ = D⁻¹(B̄ū − H) of the nominal model, plus k·d̂, the error d of that
//! model's prediction as the robot loop's model-based rate estimator measures it (its third
//! state, `EstimatorParameters::model_error_drift` > 0; `docs/robustness.md`, "Model error
//! and the 1 cm steps: what the landings say").
//!
//! Owns the setting (the gains k on the stance and the swing leg, 0 and 0: off; the filter's
//! β), d̂ filtered (each tick moves it β of the way to the estimator's; each step starts it
//! from zero) and what the tick added. Does not own d̂'s estimate (the estimator's) nor the
//! dynamics it offsets ([`InputDynamics`]).
//!
//! Why: the CLFs are a model-based feedback linearisation with no integral action, so a
//! model whose masses are wrong leaves each output a steady error where the model's
//! acceleration error balances the CLF's stiffness. On the swing foot (1.15 kg, held
//! against gravity by about 1.3 N·m at the ankle) a 10 % error leaves it pitched 20 to
//! 50 mrad at the landing, which then begins on one corner and slides. With d̂ in the
//! dynamics the QP cancels what the estimator has seen of the error. The accelerations the
//! controller reports ([`super::TickReport::predicted_accelerations`], the estimator's
//! prediction) stay the nominal model's, so d̂ keeps measuring the model, not itself.

use super::WalkingController;
use super::dynamics::InputDynamics;
use crate::ParameterError;
use crate::biped::{Coordinates, JOINTS, Torques, index};

/// The feedforward's setting and the tick's measured error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelErrorFeedforward {
    /// k: the fraction of d̂ fed forward on the stance leg's joints (sa, sk, sh) and on the
    /// swing leg's (nsh, nsk, nsa); 0 and 0: off (the default).
    pub gain: [f64; 2],
    /// β in (0, 1]: each tick the filtered error moves this fraction of the way to the
    /// measured one (1: unfiltered; about T/β is its time constant at the control period T).
    pub smoothing: f64,
    /// d̂ filtered, rad/s², in the labelling of the state the next tick is given.
    acceleration: Torques,
    /// k·d̂ as the last tick added it to the joint rows of the drift (zero if it did not).
    applied: Torques,
}

impl ModelErrorFeedforward {
    /// Off.
    pub const OFF: Self = Self {
        gain: [0.0; 2],
        smoothing: 1.0,
        acceleration: Torques::from_array_storage(nalgebra::ArrayStorage([[0.0; JOINTS]; 1])),
        applied: Torques::from_array_storage(nalgebra::ArrayStorage([[0.0; JOINTS]; 1])),
    };

    /// Each k in [0, 1].
    pub fn validate_gain(gain: [f64; 2]) -> Result<(), ParameterError> {
        let [stance, swing] = gain;
        ParameterError::require(
            "model_error_feedforward_stance",
            stance,
            (0.0..=1.0).contains(&stance),
            "in [0, 1]",
        )?;
        ParameterError::require(
            "model_error_feedforward",
            swing,
            (0.0..=1.0).contains(&swing),
            "in [0, 1]",
        )
    }

    /// β in (0, 1].
    pub fn validate_smoothing(smoothing: f64) -> Result<(), ParameterError> {
        ParameterError::require(
            "model_error_smoothing",
            smoothing,
            smoothing > 0.0 && smoothing <= 1.0,
            "in (0, 1]",
        )
    }

    /// Whether either gain is on.
    #[must_use]
    pub fn is_on(&self) -> bool {
        self.gain.iter().any(|k| *k > 0.0)
    }

    /// The error measured for the coming tick, if any (non-finite values are taken as
    /// zero), into the filter; `restart` (a new step: the legs have swapped roles) first
    /// sets the filter to zero.
    pub fn set(&mut self, measured: Option<&Torques>, restart: bool) {
        if restart {
            self.acceleration = Torques::zeros();
        }
        if let Some(measured) = measured {
            let measured = measured.map(|a| if a.is_finite() { a } else { 0.0 });
            self.acceleration += (measured - self.acceleration) * self.smoothing;
        }
    }

    /// The filtered error, as last set.
    #[must_use]
    pub fn acceleration(&self) -> &Torques {
        &self.acceleration
    }

    /// Adds k·d̂ to the joint rows of `dynamics`' drift when on and `use_it` (a tick that
    /// models its own state, not a predicted impact's); records what it added.
    pub fn apply(&mut self, dynamics: &mut InputDynamics, use_it: bool) {
        let on = self.is_on() && use_it;
        self.applied = if on {
            let [stance, swing] = self.gain;
            Torques::from_fn(|j, _| self.acceleration[j] * if j < 3 { stance } else { swing })
        } else {
            Torques::zeros()
        };
        if on {
            let mut rows = dynamics.drift.fixed_rows_mut::<JOINTS>(index::JOINT_START);
            rows += self.applied;
        }
    }

    /// Joint accelerations `qdd` of the offset dynamics back to the nominal model's.
    #[must_use]
    pub fn nominal(&self, qdd: &Torques) -> Torques {
        if self.is_on() {
            qdd - self.applied
        } else {
            *qdd
        }
    }

    /// What the last tick added to the drift's joint rows.
    #[must_use]
    pub fn applied(&self) -> &Torques {
        &self.applied
    }
}

impl Default for ModelErrorFeedforward {
    fn default() -> Self {
        Self::OFF
    }
}

/// The drift's joint rows (for tests): q̈ at ū = 0.
#[must_use]
pub fn joint_drift(dynamics: &InputDynamics) -> Torques {
    let drift: &Coordinates = &dynamics.drift;
    drift.fixed_rows::<JOINTS>(index::JOINT_START).into_owned()
}

/// The feedforward's setting, its tick input and its record, on the walking controller.
impl WalkingController {
    /// Feeds `gain` (each in [0, 1]: the stance leg's joints, the swing leg's; 0 and 0, the
    /// default: off) of the model's acceleration error d̂
    /// ([`WalkingController::set_model_error`], each tick) forward into the QP's joint
    /// accelerations ([`super::model_error`]). Host only (feature `model-error`): a robustness
    /// experiment, not the firmware's. On an invalid gain nothing changes.
    pub fn set_model_error_feedforward(
        &mut self,
        gain: [f64; 2],
        smoothing: f64,
    ) -> Result<(), crate::SetupError> {
        ModelErrorFeedforward::validate_gain(gain)?;
        ModelErrorFeedforward::validate_smoothing(smoothing)?;
        self.model_error.gain = gain;
        self.model_error.smoothing = smoothing;
        Ok(())
    }

    /// The model's acceleration error measured for the coming tick of step `step`, rad/s²,
    /// in the labelling of the state that tick is given (the robot loop's, each tick: its
    /// rate estimator's d̂, `EstimatorParameters::model_error_drift` > 0), into the
    /// setting's filter; `None`: nothing measured, the filter kept. A new step starts
    /// the filter from zero (the legs have swapped roles).
    pub fn set_model_error(&mut self, measured: Option<&Torques>, step: u32) {
        self.model_error.set(measured, step != self.last_step);
    }

    /// The feedforward's setting and what the last tick added to the joint accelerations.
    #[must_use]
    pub fn model_error(&self) -> &ModelErrorFeedforward {
        &self.model_error
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::biped::{BipedModel, BipedParameters, Kinematics};
    use crate::walking::WalkingParameters;
    use crate::walking::initial::initial_condition;

    fn dynamics() -> InputDynamics {
        let model = BipedModel::new(BipedParameters::default()).unwrap();
        let x = initial_condition(&model, &WalkingParameters::refit().gait).unwrap();
        InputDynamics::new(&model, &Kinematics::new(&x.q, &x.qd)).unwrap()
    }

    const D: [f64; JOINTS] = [0.5, -1.0, 2.0, -3.0, 4.0, -5.0];

    #[test]
    fn off_the_dynamics_are_the_models_bit_for_bit() {
        let nominal = dynamics();
        let mut offset = nominal;
        let mut feedforward = ModelErrorFeedforward::OFF;
        feedforward.set(Some(&Torques::from(D)), true);
        feedforward.apply(&mut offset, true);
        assert_eq!(offset, nominal);
        assert_eq!(feedforward.applied(), &Torques::zeros());
        let qdd = joint_drift(&offset);
        assert_eq!(feedforward.nominal(&qdd), qdd);
    }

    #[test]
    fn on_the_joint_rows_carry_k_d_and_the_report_takes_it_back_off() {
        let nominal = dynamics();
        let mut feedforward = ModelErrorFeedforward {
            gain: [0.5, 1.0],
            ..ModelErrorFeedforward::OFF
        };
        feedforward.set(Some(&Torques::from(D)), true);
        let mut offset = nominal;
        feedforward.apply(&mut offset, true);
        // The gain (D⁻¹B̄) and the stance foot's rows (the contact equalities) untouched.
        assert_eq!(offset.gain, nominal.gain);
        assert_eq!(
            offset.drift.fixed_rows::<3>(0),
            nominal.drift.fixed_rows::<3>(0)
        );
        let added = joint_drift(&offset) - joint_drift(&nominal);
        let expected = [0.25, -0.5, 1.0, -3.0, 4.0, -5.0];
        for (a, e) in added.iter().zip(expected) {
            assert!((a - e).abs() < 1e-12, "{added} against {expected:?}");
        }
        let back = feedforward.nominal(&joint_drift(&offset));
        assert!((back - joint_drift(&nominal)).abs().max() < 1e-12);
        // A tick that plans for a predicted impact's state is the model's own.
        let mut predicted = nominal;
        feedforward.apply(&mut predicted, false);
        assert_eq!(predicted, nominal);
        assert_eq!(feedforward.applied(), &Torques::zeros());
    }

    #[test]
    fn the_filter_follows_the_measurement_at_its_rate_and_restarts_on_a_new_step() {
        let mut feedforward = ModelErrorFeedforward {
            gain: [0.0, 1.0],
            smoothing: 0.1,
            ..ModelErrorFeedforward::OFF
        };
        let d = Torques::from(D);
        feedforward.set(None, true);
        assert_eq!(feedforward.acceleration(), &Torques::zeros());
        for _ in 0..10 {
            feedforward.set(Some(&d), false);
        }
        // 1 − 0.9¹⁰ of the way; a tick with nothing measured keeps it.
        let fraction = 1.0 - 0.9f64.powi(10);
        assert!((feedforward.acceleration() - d * fraction).abs().max() < 1e-12);
        feedforward.set(None, false);
        assert!((feedforward.acceleration() - d * fraction).abs().max() < 1e-12);
        // A new step starts from zero.
        feedforward.set(Some(&(d * 2.0)), true);
        assert!((feedforward.acceleration() - d * 0.2).abs().max() < 1e-12);
        let mut nan = d;
        nan[2] = f64::NAN;
        feedforward.set(Some(&nan), true);
        assert_eq!(feedforward.acceleration()[2], 0.0);
    }

    #[test]
    fn gains_and_smoothing_outside_their_ranges_are_refused() {
        assert!(ModelErrorFeedforward::validate_gain([0.0, 1.0]).is_ok());
        assert_eq!(
            ModelErrorFeedforward::validate_gain([0.0, 1.5])
                .unwrap_err()
                .name,
            "model_error_feedforward"
        );
        assert_eq!(
            ModelErrorFeedforward::validate_gain([-0.1, 0.5])
                .unwrap_err()
                .name,
            "model_error_feedforward_stance"
        );
        assert!(ModelErrorFeedforward::validate_smoothing(0.0).is_err());
        assert!(ModelErrorFeedforward::validate_smoothing(f64::NAN).is_err());
        assert!(ModelErrorFeedforward::validate_smoothing(1.0).is_ok());
    }
}
