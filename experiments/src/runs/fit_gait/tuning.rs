//! The controller's parameters that go with a fitted gait, each by a stated rule: the CBF
//! gains γ from the nominal orbit, V_max from v_hip, and the RES-CLFs' ε and p.
//!
//! Owns those rules. The barrier signals are the controller's own
//! ([`WalkingBarriers::signals`] on [`OutputErrors`]), evaluated along the perfect-tracking
//! step, and the barriers are the controller's [`BacksteppingCbf`]s; nothing here
//! re-derives them.
//!
//! - CBF i's condition is Ḃᵢ ≤ γᵢ/Bᵢ, so along the nominal step it is slack wherever
//!   γᵢ > Bᵢ Ḃᵢ. The rule: γᵢ = max(`gamma_factor` · max_t Bᵢ Ḃᵢ, `gamma_floor`), with
//!   Ḃᵢ from the step's own q̈ (the CBF's highest derivative of its signal is affine in q̈).
//! - V_max = `v_max_factor` · v_hip.
//! - ε = 1/ω, with ω the output-tracking bandwidth the investigation validated in closed
//!   loop with this gait's kind (ω = 30 rad/s walked 20 steps and converged; 5 to 100 all
//!   walked); p₁ = p₂ large so the relaxations stay small, p₃ = 1e10 as the thesis.
//! - The fit's hip-velocity transient ([`super::constraints::Limits::k_hip`]) is the one
//!   this CLF1 imposes ([`hip_rate`]): V₁ ∝ y₁² with V̇₁ ≤ −(c₃/ε)V₁, so y₁ = δṗ_hip − v_hip
//!   decays at c₃/(2ε), 15 1/s for ε = 1/30 and Q = 1 (the walk measures 15 1/s after each
//!   impact). The investigation's own tracking controller had 10 1/s.

use controller::ParameterError;
use controller::barrier::{BacksteppingCbf, BarrierError};
use controller::biped::{Kinematics, WalkingOutputs};
use controller::clf::{ClfError, ResClf, ResClfSettings, output_dynamics};
use controller::nalgebra::SMatrix;
use controller::walking::barriers::WalkingBarriers;
use controller::walking::tracking::OutputErrors;
use controller::walking::{BarrierParameters, BoundaryFunctions, ClfParameters, Gait};

use super::motion::{Motion, StepAnalysis};

/// The rules' inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TuningRule {
    /// γᵢ = factor · max Bᵢ Ḃᵢ …
    pub gamma_factor: f64,
    /// … but at least this.
    pub gamma_floor: f64,
    /// V_max = factor · v_hip.
    pub v_max_factor: f64,
    /// ω of ε = 1/ω, rad/s.
    pub omega: f64,
    /// p = (p₁, p₂, p₃).
    pub relaxation_weight: [f64; 3],
}

impl Default for TuningRule {
    fn default() -> Self {
        Self {
            gamma_factor: 2.0,
            gamma_floor: 1.0,
            v_max_factor: 1.5,
            omega: 30.0,
            relaxation_weight: [1e6, 1e6, 1e10],
        }
    }
}

impl TuningRule {
    /// Checks every value; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require_positive("gamma_factor", self.gamma_factor)?;
        ParameterError::require_positive("gamma_floor", self.gamma_floor)?;
        ParameterError::require(
            "v_max_factor",
            self.v_max_factor,
            self.v_max_factor.is_finite() && self.v_max_factor > 1.0,
            "finite and > 1",
        )?;
        ParameterError::require(
            "omega",
            self.omega,
            self.omega.is_finite() && self.omega > 1.0,
            "finite and > 1 (ε = 1/ω must be in (0, 1))",
        )?;
        for p in self.relaxation_weight {
            ParameterError::require_positive("relaxation_weight", p)?;
        }
        Ok(())
    }
}

/// The rate at which CLF1 returns the hip velocity to v_hip, 1/s: half the decay rate
/// c₃/ε its RES-CLF demands of V₁ ∝ y₁², with the rule's ε and `base`'s Q and c₃ setting.
pub fn hip_rate(rule: &TuningRule, base: &ClfParameters) -> Result<f64, ClfError> {
    let (f, g, positions) = output_dynamics::<1, 1>();
    let settings = ResClfSettings {
        epsilon: 1.0 / rule.omega,
        ..base.res_clf
    };
    let clf = ResClf::new(
        f,
        g,
        SMatrix::identity() * base.state_weight[0],
        positions,
        &settings,
    )?;
    Ok(clf.decay_rate() / 2.0)
}

/// The five barriers along the nominal step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarrierLoad {
    /// max_t Bᵢ Ḃᵢ, CBF1 … CBF5.
    pub max_b_rate: [f64; 5],
    /// τ at which it is reached, s.
    pub at_tau: [f64; 5],
    /// min_t (h − k)ᵢ, the smallest distance to each safe set's boundary.
    pub min_margin: [f64; 5],
}

/// The chosen parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tuned {
    /// V_max, γ, and the base's c_nsl, k_nsl.
    pub barriers: BarrierParameters,
    /// ε, Q (the base's), p.
    pub clf: ClfParameters,
    /// What the γ were chosen from.
    pub load: BarrierLoad,
}

/// Bᵢ Ḃᵢ of the five barriers along `step` (the perfect-tracking step of `gait`, which
/// starts at its first sample), with `barriers`' V_max, c_nsl and k_nsl and `boundaries`.
pub fn barrier_load(
    motion: &Motion,
    gait: &Gait,
    boundaries: &BoundaryFunctions,
    barriers: &BarrierParameters,
    step: &StepAnalysis,
) -> Result<BarrierLoad, BarrierError> {
    let outputs = WalkingOutputs::new(&motion.model);
    let walking = WalkingBarriers::new(barriers, boundaries)
        .map_err(|_| BarrierError::NonFinite { order: 0 })?;
    let one = BacksteppingCbf::<1>::new(1.0).map_err(|_| BarrierError::NonFinite { order: 0 })?;
    let two = BacksteppingCbf::<2>::new(1.0).map_err(|_| BarrierError::NonFinite { order: 0 })?;
    let start = step
        .samples
        .first()
        .map(|s| s.q)
        .ok_or(BarrierError::NonFinite { order: 0 })?;
    let mut load = BarrierLoad {
        max_b_rate: [f64::NEG_INFINITY; 5],
        at_tau: [f64::NAN; 5],
        min_margin: [f64::INFINITY; 5],
    };
    for s in &step.samples {
        let k = Kinematics::new(&s.q, &s.qd);
        let errors = OutputErrors::new(&outputs, gait, &s.q, &s.qd, &start);
        let signals = walking.signals(&motion.model, &outputs, gait, &k, &errors);
        for (i, signal) in signals.iter().enumerate() {
            let highest = signal.acceleration_gain.dot(&s.qdd) + signal.acceleration_bias;
            let (value, rate) = if i == 0 {
                let c = one.condition(&[signal.margin])?;
                (c.value, c.rate(highest))
            } else {
                let c = two.condition(&[signal.margin, signal.rate])?;
                (c.value, c.rate(highest))
            };
            let product = value * rate;
            if product > load.max_b_rate[i] {
                load.max_b_rate[i] = product;
                load.at_tau[i] = s.tau;
            }
            load.min_margin[i] = load.min_margin[i].min(signal.margin);
        }
    }
    Ok(load)
}

/// V_max, γ, ε and p for `gait` by `rule`, keeping `base`'s c_nsl, k_nsl and Q.
pub fn choose(
    motion: &Motion,
    gait: &Gait,
    boundaries: &BoundaryFunctions,
    step: &StepAnalysis,
    base_barriers: &BarrierParameters,
    base_clf: &ClfParameters,
    rule: &TuningRule,
) -> Result<Tuned, BarrierError> {
    let mut barriers = BarrierParameters {
        v_max: rule.v_max_factor * gait.v_hip,
        ..*base_barriers
    };
    let load = barrier_load(motion, gait, boundaries, &barriers, step)?;
    barriers.gamma = load
        .max_b_rate
        .map(|m| (rule.gamma_factor * m).max(rule.gamma_floor));
    let clf = ClfParameters {
        res_clf: ResClfSettings {
            epsilon: 1.0 / rule.omega,
            ..base_clf.res_clf
        },
        relaxation_weight: rule.relaxation_weight,
        ..*base_clf
    };
    Ok(Tuned {
        barriers,
        clf,
        load,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::walking::WalkingParameters;

    /// With ε = 1/30 and Q = 1, CLF1 returns the hip velocity at 1/(2ε) = 15 1/s (c₃ = 1:
    /// the one-dimensional CARE with Q = 1 has P = 1).
    #[test]
    fn the_hip_returns_at_half_the_clf_decay_rate() {
        let rate = hip_rate(&TuningRule::default(), &WalkingParameters::thesis().clf).unwrap();
        assert!((rate - 15.0).abs() < 1e-9, "{rate}");
    }
}
