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
