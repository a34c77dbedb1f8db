//! What the outputs should be: the canonical walking function y_H(t, α) of thesis (4.1), the
//! gait (v_hip and one α per relative-degree-two output), and the state-based time τ(q) of
//! (4.8) that replaces t, measured from the hip position latched at the step's start.
//!
//! Owns the desired outputs and their first two derivatives in τ. How τ itself moves (τ̇,
//! and τ̈ as an affine function of q̈) is written out where the outputs' accelerations are
//! assembled, so that the q̈-dependent part stays in the QP's constraint rows
//! (`docs/conventions.md`, reading 9).

use crate::ParameterError;
use crate::biped::OUTPUTS;

/// Number of relative-degree-two outputs (θ_sk, θ_nsk, δm_nsl, θ_tor, θ_nsf).
pub const RELATIVE_DEGREE_TWO: usize = OUTPUTS - 1;

/// y_H(t, α) = e^{−α₄t}(α₁ cos α₂t + α₃ sin α₂t) + α₅, thesis (4.1): the response of a
/// mass-spring-damper, which fits human joint trajectories.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanonicalWalkingFunction {
    /// (α₁, α₂, α₃, α₄, α₅).
    pub alpha: [f64; 5],
}

impl CanonicalWalkingFunction {
    /// The constant-zero function (α = 0), the thesis's choice for θ_nsf.
    pub const ZERO: Self = Self { alpha: [0.0; 5] };

    /// y_H, dy_H/dt and d²y_H/dt² at t.
    #[must_use]
    pub fn evaluate(&self, t: f64) -> [f64; 3] {
        let [a1, a2, a3, a4, a5] = self.alpha;
        let decay = libm::exp(-a4 * t);
        let (s, c) = (libm::sin(a2 * t), libm::cos(a2 * t));
        // g = a1 cos + a3 sin, and its derivatives; y = e^{-a4 t} g + a5.
        let g = a1 * c + a3 * s;
        let g1 = a2 * (a3 * c - a1 * s);
        let g2 = -a2 * a2 * g;
        [
            decay * g + a5,
            decay * (g1 - a4 * g),
            decay * (g2 - 2.0 * a4 * g1 + a4 * a4 * g),
        ]
    }

    fn validate(&self, name: &'static str) -> Result<(), ParameterError> {
        for a in self.alpha {
            ParameterError::require_finite(name, a)?;
        }
        Ok(())
    }
}

/// The human-inspired gait: the hip's forward speed and the desired relative-degree-two
/// outputs as canonical walking functions of the state-based time τ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gait {
    /// v_hip, the desired forward speed of the linearised hip position, m/s.
    pub v_hip: f64,
    /// The nominal step duration the α were fitted over, s (used to scale the CBF5 time
    /// and the boundary functions, and reported).
    pub step_time: f64,
    /// α of θ_sk, θ_nsk, δm_nsl, θ_tor and θ_nsf, in the order of
    /// [`crate::biped::output`] (stance knee first).
    pub outputs: [CanonicalWalkingFunction; RELATIVE_DEGREE_TWO],
}

impl Gait {
    /// The human-fit gait the thesis starts from (`docs/conventions.md`, Default
    /// parameters): v_hip = 0.9337 m/s, nominal step 0.57 s, α_nsf = 0.
    pub const HUMAN: Self = Self {
        v_hip: 0.9337,
        step_time: 0.57,
        outputs: [
            CanonicalWalkingFunction {
                alpha: [-0.1739, 13.6644, 0.0397, 3.3222, 0.3332],
            },
            CanonicalWalkingFunction {
                alpha: [-0.3439, 10.5728, 0.0464, -0.8606, 0.6812],
            },
            CanonicalWalkingFunction {
                alpha: [0.0117, 8.6591, 0.1153, -2.1554, 0.2419],
            },
            CanonicalWalkingFunction {
                alpha: [-0.0166, 10.4416, -0.0033, 3.2976, 0.0729],
            },
            CanonicalWalkingFunction::ZERO,
        ],
    };

    /// The gait refit to this robot (`gaits/refit.toml`, written by `host-sim fit-gait`
    /// with seed 7): the outputs nearest the human curves in least squares whose
    /// perfect-tracking step is periodic through the impact on this model, with the centre of
    /// pressure 2 cm inside the heel, friction within 0.6 in stance and 0.55 at the impact,
    /// the swing sole 2 cm clear mid-step, a definite touchdown (ḣ_R ≤ −0.1 m/s), the knees
    /// in range and every torque within 30 N·m (docs/robust_refit.md). The project walks it.
    pub const REFIT: Self = Self {
        v_hip: 0.14338642488956055,
        step_time: 0.8499257175552775,
        outputs: [
            CanonicalWalkingFunction {
                alpha: [
                    0.06386584963583056,
                    0.5234300489512272,
                    1.0847708973463703,
                    5.617674004446954,
                    0.46342601627049745,
                ],
            },
            CanonicalWalkingFunction {
                alpha: [
                    -0.29880251677413017,
                    6.819943349761803,
                    0.0038180292098532417,
                    0.12444006953757417,
                    0.7666912021138601,
                ],
            },
            CanonicalWalkingFunction {
                alpha: [
                    0.015859007699066507,
                    5.25794774578527,
                    0.0295548795228698,
                    -1.6632583001573957,
                    0.1092713752426482,
                ],
            },
            CanonicalWalkingFunction {
                alpha: [
                    0.003132786621710242,
                    7.342941153530262,
                    0.016392219641662084,
                    -0.36754343361584907,
                    0.11299620789093669,
                ],
            },
            CanonicalWalkingFunction::ZERO,
        ],
    };

    /// Checks v_hip and the step time (finite, positive) and every α (finite).
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require_positive("gait.v_hip", self.v_hip)?;
        ParameterError::require_positive("gait.step_time", self.step_time)?;
        let names = [
            "gait.stance_knee",
            "gait.swing_knee",
            "gait.swing_slope",
            "gait.torso",
            "gait.swing_foot",
        ];
        for (function, name) in self.outputs.iter().zip(names) {
            function.validate(name)?;
        }
        Ok(())
    }

    /// The desired relative-degree-two outputs and their first two τ-derivatives at τ.
    #[must_use]
    pub fn desired(&self, tau: f64) -> DesiredOutputs {
        let mut desired = DesiredOutputs {
            value: [0.0; RELATIVE_DEGREE_TWO],
            rate: [0.0; RELATIVE_DEGREE_TWO],
            acceleration: [0.0; RELATIVE_DEGREE_TWO],
        };
        for (i, function) in self.outputs.iter().enumerate() {
            let [y, dy, ddy] = function.evaluate(tau);
            desired.value[i] = y;
            desired.rate[i] = dy;
            desired.acceleration[i] = ddy;
        }
        desired
    }
}

/// y_{d,2}(τ) with dy/dτ and d²y/dτ², one entry per relative-degree-two output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesiredOutputs {
    /// y_{d,2}(τ).
    pub value: [f64; RELATIVE_DEGREE_TWO],
    /// dy_{d,2}/dτ.
    pub rate: [f64; RELATIVE_DEGREE_TWO],
    /// d²y_{d,2}/dτ².
    pub acceleration: [f64; RELATIVE_DEGREE_TWO],
}

/// A correction added to the desired outputs at the start of a step that begins off the gait
/// (a gait switch, whose new gait's outputs at τ = 0 are not the old gait's at its impact):
/// at the step's first tick it makes y_d and dy_d/dτ those the outputs have, and the hip's
/// desired speed the speed it has, and it decays to zero, with its first two
/// τ-derivatives, over `duration` of τ. The CLFs then see no error at the switch and a
/// smooth desired motion into the new gait, instead of the jump in y_d that would ask the
/// stance foot for more than its sole can give.
///
/// The decay is the quintic Hermite basis on s = (τ − τ₀)/duration, s ∈ [0, 1]:
/// p(s) = 1 − 10s³ + 15s⁴ − 6s⁵ carries the value, h(s) = s − 6s³ + 8s⁴ − 3s⁵ the rate
/// (p(0) = 1, h′(0) = 1; every other value and first two derivatives zero at both ends).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputTransition {
    /// τ₀, the state-based time of the tick the correction matches, s.
    start: f64,
    /// The correction lasts until τ₀ + duration, s.
    duration: f64,
    /// y_{a,2} − y_{d,2} at τ₀.
    value: [f64; RELATIVE_DEGREE_TWO],
    /// d(y_{a,2} − y_{d,2})/dτ at τ₀.
    rate: [f64; RELATIVE_DEGREE_TWO],
    /// y₁ = δṗ_hip − v_hip at τ₀, m/s.
    hip_speed: f64,
}

impl OutputTransition {
    /// The correction matching, at state-based time `start` with rate `tau_rate` = τ̇, the
    /// output errors `error` and their time-derivatives `error_rate` (rad, rad/s) and the
    /// hip's speed error `hip_speed` (y₁, m/s), decaying over `duration` of τ. With τ̇ not
    /// positive (the hip not moving forward, where dy/dτ has no meaning) the rates are not
    /// matched; a duration that is not positive and finite gives no correction.
    #[must_use]
    pub fn matching(
        start: f64,
        duration: f64,
        tau_rate: f64,
        error: &[f64; RELATIVE_DEGREE_TWO],
        error_rate: &[f64; RELATIVE_DEGREE_TWO],
        hip_speed: f64,
    ) -> Self {
        let usable = duration > 0.0 && duration.is_finite() && start.is_finite();
        let rate = if tau_rate > 0.0 && tau_rate.is_finite() {
            error_rate.map(|r| r / tau_rate)
        } else {
            [0.0; RELATIVE_DEGREE_TWO]
        };
        let finite = |v: &[f64; RELATIVE_DEGREE_TWO]| v.iter().all(|x| x.is_finite());
        if !(usable && finite(error) && finite(&rate) && hip_speed.is_finite()) {
            return Self::NONE;
        }
        Self {
            start,
            duration,
            value: *error,
            rate,
            hip_speed,
        }
    }

    /// No correction.
    pub const NONE: Self = Self {
        start: 0.0,
        duration: 0.0,
        value: [0.0; RELATIVE_DEGREE_TWO],
        rate: [0.0; RELATIVE_DEGREE_TWO],
        hip_speed: 0.0,
    };

    /// s = (τ − τ₀)/duration where the correction acts: in [0, 1) (0 before τ₀, the hip
    /// having moved back), `None` outside it.
    fn progress(&self, tau: f64) -> Option<f64> {
        // `matching` leaves the duration positive and finite, or zero for no correction.
        if self.duration <= 0.0 {
            return None;
        }
        let s = ((tau - self.start) / self.duration).max(0.0);
        (s < 1.0).then_some(s)
    }

    /// The correction of the hip's desired speed at τ, m/s, and its τ-derivative, where the
    /// correction acts.
    #[must_use]
    pub fn hip_speed(&self, tau: f64) -> Option<(f64, f64)> {
        let s = self.progress(tau)?;
        let s2 = s * s;
        let p = 1.0 - 10.0 * s2 * s + 15.0 * s2 * s2 - 6.0 * s2 * s2 * s;
        let p1 = (-30.0 * s2 + 60.0 * s2 * s - 30.0 * s2 * s2) / self.duration;
        Some((self.hip_speed * p, self.hip_speed * p1))
    }

    /// Adds the correction at τ to `desired` (nothing outside [τ₀, τ₀ + duration); before
    /// τ₀, the correction at τ₀).
    pub fn apply(&self, tau: f64, desired: &mut DesiredOutputs) {
        let Some(s) = self.progress(tau) else {
            return;
        };
        let (s2, s3) = (s * s, s * s * s);
        let d = self.duration;
        // p and h with their derivatives in τ (d/dτ = (1/d) d/ds).
        let p = 1.0 - 10.0 * s3 + 15.0 * s3 * s - 6.0 * s3 * s2;
        let p1 = (-30.0 * s2 + 60.0 * s3 - 30.0 * s3 * s) / d;
        let p2 = (-60.0 * s + 180.0 * s2 - 120.0 * s3) / (d * d);
        let h = d * (s - 6.0 * s3 + 8.0 * s3 * s - 3.0 * s3 * s2);
        let h1 = 1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s3 * s;
        let h2 = (-36.0 * s + 96.0 * s2 - 60.0 * s3) / d;
        for i in 0..RELATIVE_DEGREE_TWO {
            let (e, e1) = (self.value[i], self.rate[i]);
            desired.value[i] += e * p + e1 * h;
            desired.rate[i] += e * p1 + e1 * h1;
            desired.acceleration[i] += e * p2 + e1 * h2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_walking_function_derivatives_match_central_differences() {
        for function in Gait::HUMAN.outputs {
            for t in [0.0, 0.13, 0.4, 0.57] {
                let h = 1e-5;
                let [_, dy, ddy] = function.evaluate(t);
                let [yp, dyp, _] = function.evaluate(t + h);
                let [ym, dym, _] = function.evaluate(t - h);
                assert!((dy - (yp - ym) / (2.0 * h)).abs() < 1e-7 * (1.0 + dy.abs()));
                assert!((ddy - (dyp - dym) / (2.0 * h)).abs() < 1e-6 * (1.0 + ddy.abs()));
            }
        }
    }

    /// The corrected outputs match the errors at τ₀, equal the gait's from τ₀ + duration
    /// on, and their τ-derivatives are the central differences of their values.
    #[test]
    fn transition_matches_the_start_and_decays_smoothly() {
        let gait = Gait::REFIT;
        let error = [0.05, -0.02, 0.01, 0.03, -0.04];
        let error_rate = [0.3, -0.1, 0.2, 0.0, 0.5];
        let (start, duration, tau_rate) = (0.004, 0.3, 0.9);
        let transition =
            OutputTransition::matching(start, duration, tau_rate, &error, &error_rate, 0.02);
        let corrected = |tau: f64| {
            let mut d = gait.desired(tau);
            transition.apply(tau, &mut d);
            d
        };
        let (at_start, plain) = (corrected(start), gait.desired(start));
        for i in 0..RELATIVE_DEGREE_TWO {
            assert!((at_start.value[i] - plain.value[i] - error[i]).abs() < 1e-15);
            let rate = error_rate[i] / tau_rate;
            assert!((at_start.rate[i] - plain.rate[i] - rate).abs() < 1e-12);
            assert!((at_start.acceleration[i] - plain.acceleration[i]).abs() < 1e-12);
        }
        for tau in [start + duration, start + duration + 0.1] {
            assert_eq!(corrected(tau), gait.desired(tau));
            assert_eq!(transition.hip_speed(tau), None);
        }
        assert_eq!(transition.hip_speed(start), Some((0.02, 0.0)));
        let h = 1e-6;
        for tau in [0.05, 0.15, 0.25, 0.3] {
            let (d, up, down) = (corrected(tau), corrected(tau + h), corrected(tau - h));
            let hip = |tau: f64| transition.hip_speed(tau).unwrap();
            let hip_rate = (hip(tau + h).0 - hip(tau - h).0) / (2.0 * h);
            assert!((hip(tau).1 - hip_rate).abs() < 1e-8);
            for i in 0..RELATIVE_DEGREE_TWO {
                let rate = (up.value[i] - down.value[i]) / (2.0 * h);
                let acceleration = (up.rate[i] - down.rate[i]) / (2.0 * h);
                assert!((d.rate[i] - rate).abs() < 1e-6 * (1.0 + rate.abs()));
                assert!(
                    (d.acceleration[i] - acceleration).abs() < 1e-5 * (1.0 + acceleration.abs())
                );
            }
        }
        // Near the end the correction and its derivatives vanish continuously.
        let near_end = corrected(start + duration - 1e-4);
        let plain_end = gait.desired(start + duration - 1e-4);
        for i in 0..RELATIVE_DEGREE_TWO {
            assert!((near_end.value[i] - plain_end.value[i]).abs() < 1e-9);
            assert!((near_end.rate[i] - plain_end.rate[i]).abs() < 1e-5);
        }
    }

    #[test]
    fn transition_without_a_usable_duration_or_finite_errors_does_nothing() {
        let e = [0.1; RELATIVE_DEGREE_TWO];
        for duration in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(
                OutputTransition::matching(0.0, duration, 1.0, &e, &e, 0.0),
                OutputTransition::NONE
            );
        }
        let mut bad = e;
        bad[2] = f64::NAN;
        assert_eq!(
            OutputTransition::matching(0.0, 0.3, 1.0, &bad, &e, 0.0),
            OutputTransition::NONE
        );
        // τ̇ not positive: the values are matched, not the rates.
        let t = OutputTransition::matching(0.0, 0.3, 0.0, &e, &e, 0.0);
        let mut d = Gait::REFIT.desired(0.0);
        let plain = d;
        t.apply(0.0, &mut d);
        assert!((d.value[0] - plain.value[0] - 0.1).abs() < 1e-15);
        assert_eq!(d.rate, plain.rate);
    }

    /// At t = 0 the human knee values are α₁ + α₅: 0.1593 and 0.3373 (the thesis's q0 has
    /// 0.1569 and 0.3370).
    #[test]
    fn human_knees_start_near_the_thesis_initial_condition() {
        let desired = Gait::HUMAN.desired(0.0);
        assert!((desired.value[0] - 0.1593).abs() < 1e-12);
        assert!((desired.value[1] - 0.3373).abs() < 1e-12);
        assert_eq!(desired.value[4], 0.0);
    }
}
