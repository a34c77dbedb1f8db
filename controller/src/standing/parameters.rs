//! Everything the standing controller is tuned by, as plain structs with public fields, a
//! constructor that chooses them from the model ([`StandingParameters::for_model`]) and
//! `validate()`.

use qp_lite::Settings;

use super::posture::{Posture, PostureError, balanced_posture};
use crate::ParameterError;
use crate::biped::BipedModel;
use crate::clf::ResClfSettings;
use crate::walking::{ContactParameters, Gait, WalkingParameters};

/// Every parameter of the standing controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StandingParameters {
    /// The posture to hold.
    pub posture: Posture,
    /// ε, c₃ and the CARE settings of the posture's RES-CLF (one CLF on the three outputs'
    /// errors and rates).
    pub res_clf: ResClfSettings,
    /// Q = q · I of its CARE.
    pub state_weight: f64,
    /// p of p δ² in the cost.
    pub relaxation_weight: f64,
    /// w of w |u|² in the cost. The output accelerations see only three combinations of the
    /// twelve inputs; the equalities fix the wrenches from the torques, which leaves three
    /// torque combinations (the internal forces between the feet) free. This weight chooses
    /// them, the least torque, and makes the QP strictly convex; small, so that what it
    /// trades against the outputs' accelerations leaves the posture the CLF holds within a
    /// tenth of a millimetre of its set-point (`tests/tests/standing.rs` measures it).
    pub torque_weight: f64,
    /// μ_k, the centre of pressure's margin inside each sole and the least normal force on
    /// each foot.
    pub contact: ContactParameters,
    /// |u_j| ≤ u_max in the QP, if set.
    pub torque_limit: Option<f64>,
    /// qp-lite's settings.
    pub qp: Settings,
}

/// Why the standing parameters could not be chosen from the model.
pub type ForModelError = PostureError;

impl StandingParameters {
    /// Every number zero (not valid): the storage of a standing controller not yet set up.
    #[cfg(feature = "standing")]
    pub(crate) const UNSET: Self = Self {
        posture: Posture::ZERO,
        res_clf: crate::walking::UNSET_PARAMETERS.clf.res_clf,
        state_weight: 0.0,
        relaxation_weight: 0.0,
        torque_weight: 0.0,
        contact: crate::walking::UNSET_PARAMETERS.contact,
        torque_limit: None,
        qp: crate::walking::UNSET_PARAMETERS.qp,
    };

    /// The parameters for `model`: the posture of [`balanced_posture`] from the walking
    /// controller's gait ([`WalkingParameters::refit`]), and
    ///
    /// - ε = 0.1, Q = I: V must decay at c₃/ε = 3.66 1/s (the CARE's c₃ = λ_min(Q)/λ_max(P)
    ///   = 1/(1 + √3) for a double integrator), the errors at half that: standing needs no
    ///   faster, and a slower CLF asks less of the feet when a push comes;
    /// - p = 10⁶, the walking controller's weight on its joints' relaxation;
    /// - w = 10⁻⁴ (N·m)⁻² against the outputs' accelerations in (m/s²)²: at the 10 N·m or
    ///   so that standing takes, 10⁻² of the cost's units, the price of 0.1 m/s² of output
    ///   acceleration;
    /// - the walking controller's ground (μ_k = 0.8, at least 1 N on each foot) with the
    ///   centre of pressure 1 cm inside each sole rather than 1 mm: a standing robot has
    ///   the time to keep clear of its edges;
    /// - no torque bound, qp-lite's default settings.
    pub fn for_model(model: &BipedModel) -> Result<Self, ForModelError> {
        Self::for_gait(model, &WalkingParameters::refit().gait)
    }

    /// [`Self::for_model`] with the posture taken from `gait`.
    pub fn for_gait(model: &BipedModel, gait: &Gait) -> Result<Self, ForModelError> {
        let balanced = balanced_posture(model, gait)?;
        let walking = WalkingParameters::refit();
        Ok(Self {
            posture: balanced.posture,
            res_clf: ResClfSettings {
                epsilon: 0.1,
                ..ResClfSettings::DEFAULT
            },
            state_weight: 1.0,
            relaxation_weight: 1e6,
            torque_weight: 1e-4,
            contact: ContactParameters {
                cop_margin: 0.01,
                ..walking.contact
            },
            torque_limit: None,
            qp: Settings::DEFAULT,
        })
    }

    /// Checks every value against its range for `model`; the error names the field.
    pub fn validate(&self, model: &BipedModel) -> Result<(), ParameterError> {
        self.posture.validate()?;
        self.res_clf.validate()?;
        ParameterError::require_positive("state_weight", self.state_weight)?;
        ParameterError::require_positive("relaxation_weight", self.relaxation_weight)?;
        ParameterError::require_positive("torque_weight", self.torque_weight)?;
        let c = &self.contact;
        ParameterError::require_positive("contact.friction", c.friction)?;
        let foot = model.parameters().foot;
        ParameterError::require(
            "contact.cop_margin",
            c.cop_margin,
            c.cop_margin.is_finite()
                && c.cop_margin >= 0.0
                && 2.0 * c.cop_margin < foot.heel + foot.toe,
            "finite, >= 0 and below half the sole's length",
        )?;
        ParameterError::require_positive("contact.min_normal_force", c.min_normal_force)?;
        if let Some(limit) = self.torque_limit {
            ParameterError::require_positive("torque_limit", limit)?;
        }
        Ok(())
    }
}
