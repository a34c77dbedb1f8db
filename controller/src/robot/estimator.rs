//! Joint rates from encoder angles: three estimators, one chosen by a parameter so that the
//! integrator can measure them side by side.
//!
//! Owns each joint's estimate (angle and rate, per motor: the motors' labelling never
//! changes, so an impact needs no relabelling here, only the rate jump the loop maps in with
//! [`RateEstimator::set_rates`]) and the gains, computed once at set-up. Does not own the
//! angles (the loop's [`super::sensors`] read them) nor the accelerations the model-based
//! filter is told (the walking controller's [`TickReport::predicted_accelerations`]).
//!
//! # The estimators
//!
//! Every joint is a double integrator sampled every T: x = (θ, θ̇), θ measured with noise of
//! variance σ_m² = Δ²/12 + σ_θ² (the encoder's quantum Δ = 2π/N, uniform rounding, plus any
//! other angle noise σ_θ).
//!
//! - [`EstimatorKind::FiniteDifference`]: θ̇ = (θ_k − θ_{k−1})/T. No lag beyond T/2, no
//!   tuning; its noise is √2 σ_m/T (0.63 rad/s at 4096 counts and 1 kHz).
//! - [`EstimatorKind::AlphaBeta`]: the steady-state Kalman filter of the constant-velocity
//!   model with white acceleration noise of σ_a per sample (the discrete white-noise
//!   acceleration model, Q = GGᵀσ_a² with G = (T²/2, T)): predict θ⁻ = θ̂ + Tθ̇̂, θ̇⁻ = θ̇̂;
//!   correct with r = θ_k − θ⁻: θ̂ = θ⁻ + αr, θ̇̂ = θ̇⁻ + (β/T)r. Its steady-state gains have
//!   a closed form in the tracking index λ = σ_a T²/σ_m (Kalata 1984; Bar-Shalom, Li and
//!   Kirubarajan, *Estimation with Applications to Tracking and Navigation*, 6.5):
//!   α = −(λ² + 8λ − (λ + 4)√(λ² + 8λ))/8, β = (λ² + 4λ − λ√(λ² + 8λ))/4. The unit tests
//!   check them against the Riccati recursion iterated to convergence.
//! - [`EstimatorKind::ModelBased`]: the same filter whose prediction adds the acceleration
//!   a the walking controller's model predicts for the torques it returned last tick, and
//!   a third state, the model's acceleration error d (a random walk of σ_j per √s):
//!   θ⁻ = θ̂ + Tθ̇̂ + ½T²(a + d̂), θ̇⁻ = θ̇̂ + T(a + d̂), d⁻ = d̂, corrected by the residual
//!   with the steady-state Kalman gains (α, β/T, γ/T²) of that three-state model (the
//!   Riccati recursion iterated at set-up). σ_a is then the model's fast error, not the
//!   motion's acceleration, so it is much smaller and so is the noise; d̂ takes up what a
//!   model with the wrong masses gets wrong for a whole step (with d fixed at zero, σ_j = 0,
//!   a 10 % mass error biased the swing knee's rate by 0.07 rad/s, and the swing foot landed
//!   heel first). The default leaves d out (σ_j = 0, the closed-form gains): the measured
//!   trade is in the default's own documentation. A tick with no prediction (held torques, limits that changed the torques,
//!   the supervisor's damping, a missed frame) predicts with a = 0 and corrects with the
//!   α–β gains, d̂ kept.
//!
//! At a touchdown the loop replaces the rates with the impact map's
//! ([`RateEstimator::set_rates`]). The map cannot know when within the last period the
//! impact came nor what the torques held since then did, so the model-based filter starts
//! the step with an error of a few tenths of a rad/s on the new swing leg, which its small
//! gains take some fifty periods to remove. Correcting with the α–β gains for the first
//! milliseconds after the map lowers that error but, on the closed-loop walk of
//! `controller/tests/robot_loop.rs`, makes the torques noisier, and from 5 ms on brings
//! back the CLF-CBF-QP's torque spikes at touchdown: the loop does not do it.
//!
//! A track starts from its first angle with zero rate and takes the finite difference of
//! its first two angles as its rate (the classical two-point start), then filters. Each
//! update is a few multiplications per joint: a few hundred floating-point operations a
//! tick for the six.
//!
//! [`TickReport::predicted_accelerations`]: crate::walking::TickReport::predicted_accelerations

use super::motors::{MOTORS, Motor, MotorTorques};
use super::sensors::SensorConfig;
use crate::ParameterError;

/// Which estimator turns angles into rates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum EstimatorKind {
    /// (θ_k − θ_{k−1})/T.
    FiniteDifference,
    /// The steady-state constant-velocity Kalman (α–β) filter.
    AlphaBeta,
    /// The same filter predicting with the walking controller's model accelerations.
    #[default]
    ModelBased,
}

impl EstimatorKind {
    /// All three.
    pub const ALL: [Self; 3] = [Self::FiniteDifference, Self::AlphaBeta, Self::ModelBased];

    /// A stable name: `finite_difference`, `alpha_beta`, `model_based`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::FiniteDifference => "finite_difference",
            Self::AlphaBeta => "alpha_beta",
            Self::ModelBased => "model_based",
        }
    }
}

/// The estimators' noise parameters, from which their gains are computed at set-up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EstimatorParameters {
    /// Which estimator.
    pub kind: EstimatorKind,
    /// σ_θ, angle noise beyond the encoder's quantisation, rad (the quantisation's Δ/√12 is
    /// added from each encoder's counts per revolution).
    pub angle_noise: f64,
    /// σ_a of the α–β filter, rad/s²: the size of the joints' accelerations it does not
    /// know.
    pub acceleration_noise: f64,
    /// σ_a of the model-based filter, rad/s²: the white part of the error of the model's
    /// predicted accelerations.
    pub model_acceleration_noise: f64,
    /// σ_j of the model-based filter, rad/s³ (per √s): how fast the model's acceleration
    /// error drifts; 0 leaves it out (a two-state filter).
    pub model_error_drift: f64,
    /// With the walking controller told an actuation delay of d frames (feature
    /// `told-delay`; d ≤ [`MAX_DELAYED_PREDICTIONS`](super::MAX_DELAYED_PREDICTIONS)), the
    /// model-based filter predicts each period with the accelerations of the torques in
    /// force over it, the ones computed d frames before, not this frame's (which reach the
    /// motors d frames later). False: this frame's, as without a delay.
    #[cfg(feature = "told-delay")]
    pub delayed_prediction: bool,
}

impl EstimatorParameters {
    /// All zero (not valid).
    pub(crate) const UNSET: Self = Self {
        kind: EstimatorKind::FiniteDifference,
        angle_noise: 0.0,
        acceleration_noise: 0.0,
        model_acceleration_noise: 0.0,
        model_error_drift: 0.0,
        #[cfg(feature = "told-delay")]
        delayed_prediction: false,
    };

    /// σ_θ and σ_j finite and not negative, both σ_a finite and positive.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require_non_negative("estimator.angle_noise", self.angle_noise)?;
        ParameterError::require_positive("estimator.acceleration_noise", self.acceleration_noise)?;
        ParameterError::require_positive(
            "estimator.model_acceleration_noise",
            self.model_acceleration_noise,
        )?;
        ParameterError::require_non_negative("estimator.model_error_drift", self.model_error_drift)
    }
}

/// The model-based filter; no angle noise beyond the encoders'; σ_a = 10 rad/s² for the
/// α–β filter and 2 rad/s² for the model's error. Both were chosen on the closed-loop walk
/// (`controller/tests/robot_loop.rs`, which measures all three): the CLF-CBF-QP turns rate
/// noise into torque noise, and at touchdown into spikes of 10³ N·m, so the smoother
/// estimate walks better even where its RMS error is larger. The α–β filter at 10 rad/s²
/// lags a fast joint (0.17 rad/s RMS on the sinusoid of the unit test, against 0.09 rad/s
/// at 50 rad/s²), but at 50 rad/s² its noise makes the walk's torques saturate after
/// touchdowns, and at 100 rad/s² the walk falls. The model-based filter at 2 rad/s² gives
/// the smoothest torques (at 10 rad/s² its RMS error is lower and the torques' change from
/// tick to tick twice as large).
impl Default for EstimatorParameters {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl EstimatorParameters {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        kind: EstimatorKind::ModelBased,
        angle_noise: 0.0,
        acceleration_noise: 10.0,
        model_acceleration_noise: 2.0,
        model_error_drift: MODEL_ERROR_DRIFT,
        #[cfg(feature = "told-delay")]
        delayed_prediction: false,
    };
}

/// σ_j of the default model-based filter, rad/s³.
///
/// Zero: the two-state filter. Measured on the main job's walk (4096 counts): σ_j = 10 took
/// the swing knee's rate bias under a 10 % mass error from 0.065 to about 0.01 rad/s but the
/// walk still fell at its first step, and σ_j = 50 let the rate noise through (the nominal
/// walk with no torque bound fell in its fifth step). The option stays for models known to
/// be wrong by a slowly varying acceleration.
const MODEL_ERROR_DRIFT: f64 = 0.0;

/// How many σ of the angle measurement the filtered angle may stray from the counts before
/// the track is taken back to them: 50σ is 14 quanta of a noiseless encoder (21 mrad at 4096
/// counts). Within it the track follows the prediction's errors back as the filter does
/// (after an impact inside a period the track strays several quanta for a few ticks);
/// beyond it the prediction has no bearing on the joint (a model far off, a joint moved by
/// hand or a scripted jump), and a track that far off would plan with a posture the robot
/// is not in.
const TRACK_GATE: f64 = 50.0;

/// The steady-state gains of one joint's filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilterGains {
    /// α, the angle's gain.
    pub alpha: f64,
    /// β, the rate's gain times T (the rate moves by β/T per radian of residual).
    pub beta: f64,
}

impl FilterGains {
    /// All zero.
    const ZERO: Self = Self {
        alpha: 0.0,
        beta: 0.0,
    };

    /// The steady-state Kalman gains of the constant-velocity model with white acceleration
    /// noise `sigma_a` per sample of length `period`, angle noise `sigma_m` (closed form).
    #[must_use]
    pub fn steady_state(sigma_a: f64, sigma_m: f64, period: f64) -> Self {
        let lambda = sigma_a * period * period / sigma_m;
        let root = fpu_sqrt::sqrt(lambda * lambda + 8.0 * lambda);
        Self {
            alpha: -(lambda * lambda + 8.0 * lambda - (lambda + 4.0) * root) / 8.0,
            beta: (lambda * lambda + 4.0 * lambda - lambda * root) / 4.0,
        }
    }
}

/// The steady-state gains of one joint's model-based filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelGains {
    /// α, the angle's gain.
    pub alpha: f64,
    /// β, the rate's gain times T.
    pub beta: f64,
    /// γ, the acceleration error's gain times T² (0 without drift).
    pub gamma: f64,
}

impl ModelGains {
    /// All zero.
    const ZERO: Self = Self {
        alpha: 0.0,
        beta: 0.0,
        gamma: 0.0,
    };

    /// The most Riccati steps [`Self::steady_state`] takes: the gains converge in a few
    /// thousand at the defaults (2,000 at σ_j = 10 rad/s³, 600 at 50); a cap keeps set-up
    /// bounded whatever the parameters, and the recursion's gains are stabilising from its
    /// first steps on.
    const MAX_RICCATI_STEPS: u32 = 100_000;

    /// The steady-state Kalman gains of (θ, θ̇, d) with white acceleration noise `sigma_a`
    /// per sample, d a random walk of `sigma_j` per √s, angle noise `sigma_m`, sampled every
    /// `period`. Without drift the two-state closed form ([`FilterGains::steady_state`]);
    /// with it the Riccati recursion, iterated until the gains stop changing.
    #[must_use]
    pub fn steady_state(sigma_a: f64, sigma_j: f64, sigma_m: f64, period: f64) -> Self {
        if sigma_j <= 0.0 {
            let FilterGains { alpha, beta } = FilterGains::steady_state(sigma_a, sigma_m, period);
            return Self {
                alpha,
                beta,
                gamma: 0.0,
            };
        }
        let t = period;
        let f = [[1.0, t, 0.5 * t * t], [0.0, 1.0, t], [0.0, 0.0, 1.0]];
        let g = [0.5 * t * t, t, 0.0];
        let r = sigma_m * sigma_m;
        let mut q = [[0.0; 3]; 3];
        for (i, row) in q.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = g[i] * g[j] * sigma_a * sigma_a;
            }
        }
        q[2][2] += sigma_j * sigma_j * t;
        let mut p = [[0.0; 3]; 3];
        p[0][0] = r;
        let mut k = [0.0; 3];
        for _ in 0..Self::MAX_RICCATI_STEPS {
            // P⁻ = F P Fᵀ + Q.
            let mut fp = [[0.0; 3]; 3];
            for (i, row) in fp.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = (0..3).map(|m| f[i][m] * p[m][j]).sum();
                }
            }
            let mut predicted = q;
            for (i, row) in predicted.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v += (0..3).map(|m| fp[i][m] * f[j][m]).sum::<f64>();
                }
            }
            // K = P⁻Hᵀ/(HP⁻Hᵀ + R), H = (1, 0, 0); P = (I − KH)P⁻.
            let s = predicted[0][0] + r;
            let next = [
                predicted[0][0] / s,
                predicted[1][0] / s,
                predicted[2][0] / s,
            ];
            for (i, row) in p.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = predicted[i][j] - next[i] * predicted[0][j];
                }
            }
            let settled = next
                .iter()
                .zip(k)
                .all(|(now, before)| (now - before).abs() <= 1e-13 * now.abs());
            k = next;
            if settled {
                break;
            }
        }
        Self {
            alpha: k[0],
            beta: k[1] * t,
            gamma: k[2] * t * t,
        }
    }
}

/// σ_m of `motor`'s angle: its quantisation Δ/√12 and `angle_noise` together.
#[must_use]
pub fn angle_sigma(sensors: &SensorConfig, motor: Motor, angle_noise: f64) -> f64 {
    let quantum = sensors.quantum(motor);
    fpu_sqrt::sqrt(quantum * quantum / 12.0 + angle_noise * angle_noise)
}

/// The joints' rate estimator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateEstimator {
    kind: EstimatorKind,
    period: f64,
    /// The α–β gains, per motor (its counts per revolution set σ_m).
    gains: [FilterGains; MOTORS],
    /// The model-based filter's gains, per motor.
    model_gains: [ModelGains; MOTORS],
    angle: MotorTorques,
    rate: MotorTorques,
    /// The model-based filter's estimate of the model's acceleration error, rad/s².
    model_error: MotorTorques,
    /// Per motor, how far the track may stray from the counts before it is taken back to
    /// them, rad.
    gate: MotorTorques,
    /// Updates taken since the last reset: 0 (no track), 1 (an angle), 2 or more.
    updates: u32,
}

impl RateEstimator {
    /// All zero: the storage of a loop not yet set up.
    pub(crate) const UNSET: Self = Self {
        kind: EstimatorKind::FiniteDifference,
        period: 0.0,
        gains: [FilterGains::ZERO; MOTORS],
        model_gains: [ModelGains::ZERO; MOTORS],
        angle: [0.0; MOTORS],
        rate: [0.0; MOTORS],
        model_error: [0.0; MOTORS],
        gate: [0.0; MOTORS],
        updates: 0,
    };

    /// The estimator for `parameters` on `sensors` sampled every `period` seconds, with no
    /// track yet. The parameters are validated.
    pub fn new(
        parameters: &EstimatorParameters,
        sensors: &SensorConfig,
        period: f64,
    ) -> Result<Self, ParameterError> {
        parameters.validate()?;
        sensors.validate()?;
        ParameterError::require_positive("period", period)?;
        let sigma = |motor| angle_sigma(sensors, motor, parameters.angle_noise);
        Ok(Self {
            kind: parameters.kind,
            period,
            gains: Motor::ALL.map(|m| {
                FilterGains::steady_state(parameters.acceleration_noise, sigma(m), period)
            }),
            model_gains: Motor::ALL.map(|m| {
                ModelGains::steady_state(
                    parameters.model_acceleration_noise,
                    parameters.model_error_drift,
                    sigma(m),
                    period,
                )
            }),
            gate: Motor::ALL.map(|m| TRACK_GATE * sigma(m)),
            ..Self::UNSET
        })
    }

    /// Which estimator this is.
    #[must_use]
    pub fn kind(&self) -> EstimatorKind {
        self.kind
    }

    /// The α–β gains of each motor.
    #[must_use]
    pub fn gains(&self) -> &[FilterGains; MOTORS] {
        &self.gains
    }

    /// The model-based filter's gains of each motor.
    #[must_use]
    pub fn model_gains(&self) -> &[ModelGains; MOTORS] {
        &self.model_gains
    }

    /// Forgets the track: the next update starts a new one.
    pub fn reset(&mut self) {
        self.updates = 0;
        self.rate = [0.0; MOTORS];
        self.model_error = [0.0; MOTORS];
    }

    /// Takes the angles measured `elapsed` s after the last update (a period on every tick,
    /// less at a contact interrupt, more after a missed frame; anything not positive and
    /// finite counts as one period) and, for the model-based filter, the accelerations
    /// predicted since it (the torques held over that time); returns the rates.
    pub fn update(
        &mut self,
        angles: &MotorTorques,
        elapsed: f64,
        acceleration: Option<&MotorTorques>,
    ) -> MotorTorques {
        let t = if elapsed.is_finite() && elapsed > 0.0 {
            elapsed
        } else {
            self.period
        };
        match self.updates {
            0 => {
                self.angle = *angles;
                self.rate = [0.0; MOTORS];
            }
            1 => {
                for ((rate, angle), measured) in
                    self.rate.iter_mut().zip(self.angle.iter_mut()).zip(angles)
                {
                    *rate = (measured - *angle) / t;
                    *angle = *measured;
                }
            }
            _ => match self.kind {
                EstimatorKind::FiniteDifference => {
                    for ((rate, angle), measured) in
                        self.rate.iter_mut().zip(self.angle.iter_mut()).zip(angles)
                    {
                        *rate = (measured - *angle) / t;
                        *angle = *measured;
                    }
                }
                EstimatorKind::AlphaBeta => self.filter(angles, t, None),
                EstimatorKind::ModelBased => self.filter(angles, t, acceleration),
            },
        }
        self.updates = self.updates.saturating_add(1).min(2);
        self.rate
    }

    /// One predict–correct step of every joint's filter.
    fn filter(&mut self, angles: &MotorTorques, t: f64, acceleration: Option<&MotorTorques>) {
        // β/t: after a missed frame the residual is spread over the longer time. Never over
        // less than a period: a frame a few microseconds after the last (a contact interrupt
        // just before a tick) tells the rate nothing its quantum does not, and the
        // steady-state gain is the Kalman gain of an interval of at least a period.
        let spread = t.max(self.period);
        for motor in 0..MOTORS {
            let (gains, a) = match acceleration {
                Some(a) => (self.model_gains[motor], a[motor] + self.model_error[motor]),
                None => {
                    let FilterGains { alpha, beta } = self.gains[motor];
                    let gains = ModelGains {
                        alpha,
                        beta,
                        gamma: 0.0,
                    };
                    (gains, 0.0)
                }
            };
            let (angle, rate) = (self.angle[motor], self.rate[motor]);
            let measured = angles[motor];
            let predicted_angle = angle + t * rate + 0.5 * t * t * a;
            let residual = measured - predicted_angle;
            let mut filtered = predicted_angle + gains.alpha * residual;
            let mut model_error =
                self.model_error[motor] + gains.gamma / (spread * spread) * residual;
            // A NaN track is taken back too, and its error estimate with it.
            let within = (filtered - measured).abs() <= self.gate[motor];
            if !within {
                filtered = measured;
                model_error = 0.0;
            }
            self.angle[motor] = filtered;
            self.rate[motor] = rate + t * a + gains.beta / spread * residual;
            self.model_error[motor] = model_error;
        }
    }

    /// Starts a track at `angles` with `rates` already known (a loop that starts on its
    /// gait): the next update filters from here, as after any other update.
    pub fn start(&mut self, angles: &MotorTorques, rates: &MotorTorques) {
        self.angle = *angles;
        self.rate = *rates;
        self.model_error = [0.0; MOTORS];
        self.updates = 2;
    }

    /// Replaces the rates (the impact map at a touchdown; the angles do not jump) and
    /// forgets the model's error: the legs have swapped roles, and a joint's error in one
    /// step says little about the next.
    pub fn set_rates(&mut self, rates: &MotorTorques) {
        self.rate = *rates;
        self.model_error = [0.0; MOTORS];
    }

    /// The current rates, rad/s, per motor.
    #[must_use]
    pub fn rates(&self) -> &MotorTorques {
        &self.rate
    }

    /// The current filtered angles, rad, per motor.
    #[must_use]
    pub fn angles(&self) -> &MotorTorques {
        &self.angle
    }

    /// The model-based filter's estimate of the model's acceleration error, rad/s², per
    /// motor (zero for the other estimators).
    #[must_use]
    pub fn model_error(&self) -> &MotorTorques {
        &self.model_error
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: f64 = 1e-3;

    /// The steady state of the Riccati recursion P⁻ = FPFᵀ + Q, K = P⁻Hᵀ/(HP⁻Hᵀ + R),
    /// P = (I − KH)P⁻, iterated to convergence: (α, β) = (K₀, K₁T), and P.
    fn riccati(sigma_a: f64, sigma_m: f64) -> (FilterGains, [[f64; 2]; 2]) {
        let q = sigma_a * sigma_a;
        let r = sigma_m * sigma_m;
        let mut p = [[r, 0.0], [0.0, 1.0]];
        let mut k = [0.0, 0.0];
        for _ in 0..200_000 {
            let p00 = p[0][0] + 2.0 * T * p[0][1] + T * T * p[1][1] + q * T.powi(4) / 4.0;
            let p01 = p[0][1] + T * p[1][1] + q * T.powi(3) / 2.0;
            let p11 = p[1][1] + q * T * T;
            let s = p00 + r;
            k = [p00 / s, p01 / s];
            p = [
                [(1.0 - k[0]) * p00, (1.0 - k[0]) * p01],
                [(1.0 - k[0]) * p01, p11 - k[1] * p01],
            ];
        }
        (
            FilterGains {
                alpha: k[0],
                beta: k[1] * T,
            },
            p,
        )
    }

    #[test]
    fn the_closed_form_gains_are_the_riccati_recursions_steady_state() {
        let sigma_m = (TAU_4096 / 12f64.sqrt()).max(1e-9);
        for sigma_a in [0.5, 2.0, 10.0, 50.0, 300.0, 1e4] {
            let closed = FilterGains::steady_state(sigma_a, sigma_m, T);
            let (iterated, _) = riccati(sigma_a, sigma_m);
            assert!(
                (closed.alpha - iterated.alpha).abs() < 1e-9 * iterated.alpha
                    && (closed.beta - iterated.beta).abs() < 1e-9 * iterated.beta,
                "σ_a {sigma_a}: {closed:?} vs {iterated:?}"
            );
        }
    }

    const TAU_4096: f64 = core::f64::consts::TAU / 4096.0;

    /// The predict–correct error of a filter with gains `g` and a known input: e_{k+1} =
    /// A e_k − (I − KH) w_k + K v_{k+1}, A = (I − KH)F, w_k the part of the true motion the
    /// prediction misses, v the angle noise. Returns the theory's RMS rate error for white
    /// noise of σ_m (the discrete Lyapunov equation Σ = AΣAᵀ + σ_m²KKᵀ) and a sinusoid
    /// A₀ sin Ωt whose `missed` complex amplitude per sample is given (its steady-state
    /// response through (zI − A)⁻¹ at z = e^{jΩT}).
    fn theory(g: FilterGains, sigma_m: f64, missed: [(f64, f64); 2], omega: f64) -> f64 {
        let k = [g.alpha, g.beta / T];
        let ikh = [[1.0 - k[0], 0.0], [-k[1], 1.0]];
        let a = [
            [ikh[0][0], ikh[0][0] * T + ikh[0][1]],
            [ikh[1][0], ikh[1][0] * T + ikh[1][1]],
        ];
        let mut s = [[0.0; 2]; 2];
        for _ in 0..200_000 {
            let mut next = [[0.0; 2]; 2];
            for i in 0..2 {
                for j in 0..2 {
                    let mut v = sigma_m * sigma_m * k[i] * k[j];
                    for p in 0..2 {
                        for q in 0..2 {
                            v += a[i][p] * s[p][q] * a[j][q];
                        }
                    }
                    next[i][j] = v;
                }
            }
            s = next;
        }
        // Complex arithmetic on (re, im) pairs.
        let mul = |x: (f64, f64), y: (f64, f64)| (x.0 * y.0 - x.1 * y.1, x.0 * y.1 + x.1 * y.0);
        let sub = |x: (f64, f64), y: (f64, f64)| (x.0 - y.0, x.1 - y.1);
        let real = |v: f64| (v, 0.0);
        let rhs = [
            (
                -(ikh[0][0] * missed[0].0 + ikh[0][1] * missed[1].0),
                -(ikh[0][0] * missed[0].1 + ikh[0][1] * missed[1].1),
            ),
            (
                -(ikh[1][0] * missed[0].0 + ikh[1][1] * missed[1].0),
                -(ikh[1][0] * missed[0].1 + ikh[1][1] * missed[1].1),
            ),
        ];
        let z = ((omega * T).cos(), (omega * T).sin());
        let m = [
            [sub(z, real(a[0][0])), real(-a[0][1])],
            [real(-a[1][0]), sub(z, real(a[1][1]))],
        ];
        let det = sub(mul(m[0][0], m[1][1]), mul(m[0][1], m[1][0]));
        let num = sub(mul(m[0][0], rhs[1]), mul(m[1][0], rhs[0]));
        let d2 = det.0 * det.0 + det.1 * det.1;
        let e1 = (
            (num.0 * det.0 + num.1 * det.1) / d2,
            (num.1 * det.0 - num.0 * det.1) / d2,
        );
        let deterministic = (e1.0 * e1.0 + e1.1 * e1.1) / 2.0;
        (s[1][1] + deterministic).sqrt()
    }

    /// A₀ sin Ωt sampled at 1 kHz for 20 s and quantised at 4096 counts per revolution, an
    /// amplitude and period like a walking joint's (0.5 rad, 0.85 s: rates to 3.7 rad/s,
    /// accelerations to 27 rad/s²). The RMS rate error of each estimator over the last
    /// 19 s against the theory for white quantisation noise of Δ/√12 plus the filter's
    /// steady-state response to the sinusoid (`theory`):
    ///
    /// | estimator | theory, rad/s | measured, rad/s | tolerance |
    /// |---|---|---|---|
    /// | finite difference | 0.626 | 0.641 | ±10 % |
    /// | α–β, σ_a = 10 rad/s² | 0.1732 | 0.1732 | ±10 % |
    /// | model-based, σ_a = 2 rad/s², exact accelerations | 0.0048 | 0.0041 | ±25 % |
    ///
    /// Rounding a smooth signal is white noise of Δ²/12 only to a first approximation: at
    /// these rates the signal moves about a count per sample, and successive rounding errors
    /// are slightly correlated, which the finite difference (two samples) sees a little and
    /// the model-based filter (which averages over some twenty) sees most. Its figure is
    /// that noise alone: with exact accelerations the prediction misses only the third-order
    /// rest. The α–β filter's is almost all lag (its noise alone is 0.015 rad/s): the
    /// model-based filter beats it fortyfold.
    #[test]
    fn rate_errors_on_a_quantised_sinusoid_are_the_theorys() {
        let sensors = SensorConfig::default();
        let sigma_m = angle_sigma(&sensors, Motor::LeftHip, 0.0);
        let (amplitude, omega) = (0.5, core::f64::consts::TAU / 0.85);
        let truth = |t: f64| {
            (
                amplitude * (omega * t).sin() + 0.1,
                amplitude * omega * (omega * t).cos(),
                -amplitude * omega * omega * (omega * t).sin(),
            )
        };
        let mut rms = [0.0; 3];
        let parameters = EstimatorParameters::default();
        for (kind, rms) in EstimatorKind::ALL.into_iter().zip(rms.iter_mut()) {
            let mut estimator =
                RateEstimator::new(&EstimatorParameters { kind, ..parameters }, &sensors, T)
                    .unwrap();
            let (mut sum, mut n) = (0.0, 0);
            let mut acceleration = [0.0; MOTORS];
            for k in 0..20_000 {
                let t = k as f64 * T;
                let (angle, rate, _) = truth(t);
                let counts = sensors.counts(Motor::LeftHip, angle);
                let measured = [sensors.angle(Motor::LeftHip, counts).unwrap(); MOTORS];
                let estimate = estimator.update(&measured, T, Some(&acceleration));
                // The acceleration over the next period, as the controller would predict it
                // (exact here, at the period's start).
                acceleration = [truth(t).2; MOTORS];
                if t >= 1.0 {
                    sum += (estimate[0] - rate).powi(2);
                    n += 1;
                }
            }
            *rms = (sum / f64::from(n)).sqrt();
        }
        // What each prediction misses per sample, as complex amplitudes of A₀e^{jΩt}: the
        // constant-velocity prediction misses (θ(t+T) − θ(t) − Tθ̇(t), θ̇(t+T) − θ̇(t)); with
        // the acceleration at t it misses the rest, third order in T.
        let z = ((omega * T).cos(), (omega * T).sin());
        let wt = omega * T;
        let constant_velocity = [
            (amplitude * (z.0 - 1.0), amplitude * (z.1 - wt)),
            (-amplitude * omega * z.1, amplitude * omega * (z.0 - 1.0)),
        ];
        let with_acceleration = [
            (
                constant_velocity[0].0 + amplitude * wt * wt / 2.0,
                constant_velocity[0].1,
            ),
            (
                constant_velocity[1].0 + amplitude * omega * wt,
                constant_velocity[1].1,
            ),
        ];
        let finite_difference = {
            // (θ_k − θ_{k−1})/T − θ̇_k for the sinusoid, and 2σ_m²/T² of noise.
            let d = ((1.0 - z.0) / T, z.1 / T - omega);
            let deterministic = amplitude * amplitude * (d.0 * d.0 + d.1 * d.1) / 2.0;
            (2.0 * sigma_m * sigma_m / (T * T) + deterministic).sqrt()
        };
        let alpha_beta = theory(
            FilterGains::steady_state(parameters.acceleration_noise, sigma_m, T),
            sigma_m,
            constant_velocity,
            omega,
        );
        let model_based = theory(
            FilterGains::steady_state(parameters.model_acceleration_noise, sigma_m, T),
            sigma_m,
            with_acceleration,
            omega,
        );
        let expected = [finite_difference, alpha_beta, model_based];
        println!("RMS rate error, measured {rms:.4?} rad/s, theory {expected:.4?} rad/s");
        for ((kind, measured), (theory, tolerance)) in EstimatorKind::ALL
            .iter()
            .zip(rms)
            .zip(expected.into_iter().zip([0.10, 0.10, 0.25]))
        {
            assert!(
                (measured - theory).abs() <= tolerance * theory,
                "{}: {measured} rad/s against the theory's {theory}",
                kind.name()
            );
        }
        // The table's figures: the theory itself, so the table cannot go stale.
        assert!(
            (finite_difference - 0.626).abs() < 0.001,
            "{finite_difference}"
        );
        assert!((alpha_beta - 0.1732).abs() < 0.0005, "{alpha_beta}");
        assert!((model_based - 0.0048).abs() < 0.0001, "{model_based}");
        assert!(
            rms[2] < 0.2 * rms[1],
            "model-based {} vs α–β {}",
            rms[2],
            rms[1]
        );
    }

    #[test]
    fn a_track_starts_from_two_angles_and_a_missed_frame_keeps_the_rate() {
        let sensors = SensorConfig::default();
        let parameters = EstimatorParameters {
            kind: EstimatorKind::AlphaBeta,
            ..EstimatorParameters::default()
        };
        let mut e = RateEstimator::new(&parameters, &sensors, T).unwrap();
        assert_eq!(e.update(&[0.1; MOTORS], T, None), [0.0; MOTORS]);
        let rate = e.update(&[0.102; MOTORS], T, None);
        assert!((rate[3] - 2.0).abs() < 1e-9, "{rate:?}");
        // A constant rate is tracked exactly, also across a gap of three periods.
        let mut angle = 0.102;
        for elapsed in [1, 1, 3, 1, 1] {
            angle += 2.0 * T * f64::from(elapsed);
            let rate = e.update(&[angle; MOTORS], T * f64::from(elapsed), None);
            assert!((rate[0] - 2.0).abs() < 1e-9, "{rate:?}");
        }
        e.reset();
        assert_eq!(e.update(&[0.3; MOTORS], T, None), [0.0; MOTORS]);
    }

    /// A joint whose true acceleration is the model's plus a constant error `d`, sampled
    /// without noise: returns the final rate error and the filter's estimate of `d`.
    fn track_a_constant_model_error(drift: f64, d: f64) -> (f64, f64) {
        let parameters = EstimatorParameters {
            kind: EstimatorKind::ModelBased,
            model_error_drift: drift,
            ..EstimatorParameters::default()
        };
        let mut e = RateEstimator::new(&parameters, &SensorConfig::default(), T).unwrap();
        let model = [1.5; MOTORS];
        let (mut angle, mut rate) = (0.2, 0.5);
        e.start(&[angle; MOTORS], &[rate; MOTORS]);
        for _ in 0..20_000 {
            let a = model[0] + d;
            angle += T * rate + 0.5 * T * T * a;
            rate += T * a;
            e.update(&[angle; MOTORS], T, Some(&model));
        }
        (e.rates()[0] - rate, e.model_error()[0])
    }

    #[test]
    fn the_model_error_state_takes_up_a_constant_acceleration_error_the_two_state_filter_cannot() {
        let d = 3.0;
        let (two_state, none) = track_a_constant_model_error(0.0, d);
        assert_eq!(none, 0.0);
        assert!(two_state.abs() > 1e-3, "{two_state}");
        let (three_state, estimated) = track_a_constant_model_error(10.0, d);
        assert!(three_state.abs() < 1e-9, "{three_state}");
        assert!((estimated - d).abs() < 1e-6, "{estimated}");
    }

    #[test]
    fn the_three_state_gains_tend_to_the_two_state_closed_form_as_the_drift_vanishes() {
        let sigma_m = TAU_4096 / 12f64.sqrt();
        for sigma_a in [0.5, 2.0, 10.0] {
            let closed = FilterGains::steady_state(sigma_a, sigma_m, T);
            let exact = ModelGains::steady_state(sigma_a, 0.0, sigma_m, T);
            assert_eq!(
                (exact.alpha, exact.beta, exact.gamma),
                (closed.alpha, closed.beta, 0.0)
            );
            let iterated = ModelGains::steady_state(sigma_a, 1e-6, sigma_m, T);
            assert!(
                (iterated.alpha - closed.alpha).abs() < 1e-3 * closed.alpha
                    && (iterated.beta - closed.beta).abs() < 1e-3 * closed.beta
                    && iterated.gamma > 0.0,
                "σ_a {sigma_a}: {iterated:?} vs {closed:?}"
            );
        }
    }

    #[test]
    fn impossible_noise_parameters_are_rejected_by_name() {
        let sensors = SensorConfig::default();
        let rejected = |change: fn(&mut EstimatorParameters)| {
            let mut p = EstimatorParameters::default();
            change(&mut p);
            RateEstimator::new(&p, &sensors, T).unwrap_err().name
        };
        assert_eq!(
            rejected(|p| p.acceleration_noise = 0.0),
            "estimator.acceleration_noise"
        );
        assert_eq!(rejected(|p| p.angle_noise = -1.0), "estimator.angle_noise");
        assert_eq!(
            rejected(|p| p.model_acceleration_noise = f64::NAN),
            "estimator.model_acceleration_noise"
        );
        assert_eq!(
            rejected(|p| p.model_error_drift = -1.0),
            "estimator.model_error_drift"
        );
    }
}
