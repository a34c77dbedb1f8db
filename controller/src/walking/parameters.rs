//! Everything the walking controller is tuned by, as plain structs with public fields,
//! `Default` (the thesis's values where it gives them, documented choices where it does
//! not) and `validate()`.

use qp_lite::Settings;

use super::boundary::BoundaryFunctions;
use super::desired::Gait;
use crate::ParameterError;
use crate::SetupError;
use crate::biped::{BipedModel, Domain, Kinematics, index};
use crate::clf::ResClfSettings;

/// Which QP the controller solves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlMode {
    /// The CLF-CBF-QP (4.37): CLFs, contact constraints and CBF1–CBF5.
    ClfCbfQp,
    /// The CLF-QP (4.33): the same without the barriers (their rows inert).
    ClfQp,
}

impl ControlMode {
    /// Both modes, the thesis's controller first.
    pub const ALL: [Self; 2] = [Self::ClfCbfQp, Self::ClfQp];

    /// The stable name of files, keys and options: `clf-cbf-qp` or `clf-qp`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::ClfCbfQp => "clf-cbf-qp",
            Self::ClfQp => "clf-qp",
        }
    }

    /// The name in prose and figure titles: `CLF-CBF-QP` or `CLF-QP`.
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::ClfCbfQp => "CLF-CBF-QP",
            Self::ClfQp => "CLF-QP",
        }
    }

    /// The mode whose [`ControlMode::name`] is `name`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|mode| mode.name() == name)
    }
}

impl core::fmt::Display for ControlMode {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// The barriers' parameters (thesis section 4.2, Table 5.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarrierParameters {
    /// V_max of CBF1, the largest hip velocity allowed, m/s.
    pub v_max: f64,
    /// γ of CBF1 … CBF5 in Ḃ ≤ γ/B: (γ_vmax, γ_fl, γ_fu, γ_sk, γ_nsl).
    pub gamma: [f64; 5],
    /// c_nsl of CBF5's bound 1/(1 + c_nsl τ), 1/s.
    pub c_nsl: f64,
    /// k_nsl, CBF5's offset above the desired slope.
    pub k_nsl: f64,
}

/// The CLFs' parameters (thesis section 4.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClfParameters {
    /// ε, c₃ and the CARE settings shared by the three RES-CLFs.
    pub res_clf: ResClfSettings,
    /// Q = q · I of the CARE (4.15) for each CLF.
    pub state_weight: [f64; 3],
    /// p = diag(p₁, p₂, p₃) weighting the relaxations δ₁ (hip velocity), δ₂ (the four
    /// joint outputs) and δ₃ (the swing foot's angle) in the cost.
    pub relaxation_weight: [f64; 3],
}

/// The stance foot's contact constraints in the QP.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactParameters {
    /// μ_k of |F^fx| ≤ μ_k F^fz.
    pub friction: f64,
    /// How far inside the sole (from heel and toe) the centre of pressure must stay, m.
    pub cop_margin: f64,
    /// The smallest F^fz a solved QP may ask of the ground, N. The friction rows allow
    /// F^fz = 0, which is the stance foot lifting off: below this the tick is held.
    pub min_normal_force: f64,
}

/// The longest actuation delay the impact prediction is meant for, s: a tenth of a second is
/// a good fraction of a step, past which predicting the touchdown from the swing foot's
/// height and rate alone is no longer a prediction.
pub const MAX_ACTUATION_DELAY: f64 = 0.1;

/// Every parameter of the walking controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalkingParameters {
    /// The desired outputs.
    pub gait: Gait,
    /// f_l and f_u of CBF2 and CBF3.
    pub boundaries: BoundaryFunctions,
    /// CBF1–CBF5.
    pub barriers: BarrierParameters,
    /// The three RES-CLFs.
    pub clf: ClfParameters,
    /// ZMP and friction.
    pub contact: ContactParameters,
    /// The states the controller acts on; outside them it holds its torques.
    pub domain: Domain,
    /// |u_j| ≤ u_max in the QP, if set (the thesis leaves torque bounds out).
    pub torque_limit: Option<f64>,
    /// Time from a tick's state to its torques reaching the motors, s (0: none). With a
    /// delay, a tick whose swing foot touches down within it computes for the state just
    /// after that impact (the impact map applied now), so the torques the motors receive
    /// after the impact are the new step's.
    pub actuation_delay: f64,
    /// CLF-CBF-QP or CLF-QP.
    pub mode: ControlMode,
    /// qp-lite's settings.
    pub qp: Settings,
}

impl WalkingParameters {
    /// The thesis's controller with its own values: the human gait, Table 5.1 (boundary
    /// functions, γ, c_nsl, k_nsl, p), and for what it leaves out: V_max = 1.5 v_hip,
    /// ε = 0.1 with Q = I, μ_k = 0.8 (the plant's ground; Table 5.1's 1000 switches
    /// friction off), the centre of pressure 1 mm inside the sole, at least 1 N on the
    /// ground (0.3 % of the default robot's weight), the controller's domain, no torque bound.
    #[must_use]
    pub const fn thesis() -> Self {
        let gait = Gait::HUMAN;
        Self {
            gait,
            boundaries: BoundaryFunctions::THESIS,
            barriers: BarrierParameters {
                v_max: 1.5 * gait.v_hip,
                gamma: [8.0, 30.0, 20.0, 1.0, 10.0],
                c_nsl: 50.0,
                k_nsl: 0.1,
            },
            clf: ClfParameters {
                res_clf: ResClfSettings {
                    epsilon: 0.1,
                    ..ResClfSettings::DEFAULT
                },
                state_weight: [1.0; 3],
                relaxation_weight: [1.0, 1e-5, 1e10],
            },
            contact: ContactParameters {
                friction: 0.8,
                cop_margin: 1e-3,
                min_normal_force: 1.0,
            },
            domain: Domain::CONTROLLER,
            torque_limit: None,
            actuation_delay: 0.0,
            mode: ControlMode::ClfCbfQp,
            qp: Settings::DEFAULT,
        }
    }

    /// The controller the project walks: the refit gait (`gaits/refit.toml`, from
    /// `host-sim fit-gait`) with the parameters chosen for it by that command's rules:
    /// f_l and f_u 5 mm from the nominal swing-foot path, each γ twice the largest B·Ḃ along
    /// the nominal step (at least 1), V_max = 1.5 v_hip, ε = 1/30 (the hip speed's CLF then
    /// returns at c₃/(2ε) = 15 1/s, the rate the fit assumed), p = (10⁶, 10⁶, 10¹⁰); contact,
    /// domain and solver as [`Self::thesis`]; no torque bound in the QP (the gait's own
    /// torques stay within 30 N·m).
    #[must_use]
    pub const fn refit() -> Self {
        Self {
            gait: Gait::REFIT,
            boundaries: BoundaryFunctions::REFIT,
            barriers: BarrierParameters {
                v_max: 0.21507963733434082,
                gamma: [
                    15.588655590389031,
                    244.08380181193323,
                    49.2536142333867,
                    1.0,
                    3.2113845794057054,
                ],
                c_nsl: 50.0,
                k_nsl: 0.1,
            },
            clf: ClfParameters {
                res_clf: ResClfSettings {
                    epsilon: 0.03333333333333333,
                    ..ResClfSettings::DEFAULT
                },
                state_weight: [1.0, 1.0, 1.0],
                relaxation_weight: [1000000.0, 1000000.0, 10000000000.0],
            },
            ..Self::thesis()
        }
    }

    /// Checks every value against its range; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.gait.validate()?;
        self.boundaries.validate()?;
        let b = &self.barriers;
        ParameterError::require_positive("barriers.v_max", b.v_max)?;
        ParameterError::require(
            "barriers.v_max",
            b.v_max,
            b.v_max > self.gait.v_hip,
            "above gait.v_hip (CBF1 would forbid the desired speed)",
        )?;
        for gamma in b.gamma {
            ParameterError::require_positive("barriers.gamma", gamma)?;
        }
        ParameterError::require_non_negative("barriers.c_nsl", b.c_nsl)?;
        ParameterError::require_finite("barriers.k_nsl", b.k_nsl)?;
        self.clf.res_clf.validate()?;
        for q in self.clf.state_weight {
            ParameterError::require_positive("clf.state_weight", q)?;
        }
        for p in self.clf.relaxation_weight {
            ParameterError::require_positive("clf.relaxation_weight", p)?;
        }
        ParameterError::require_positive("contact.friction", self.contact.friction)?;
        ParameterError::require_non_negative("contact.cop_margin", self.contact.cop_margin)?;
        ParameterError::require_positive(
            "contact.min_normal_force",
            self.contact.min_normal_force,
        )?;
        self.domain.validate()?;
        if let Some(limit) = self.torque_limit {
            ParameterError::require_positive("torque_limit", limit)?;
        }
        ParameterError::require(
            "actuation_delay",
            self.actuation_delay,
            self.actuation_delay >= 0.0 && self.actuation_delay <= MAX_ACTUATION_DELAY,
            "in [0, 0.1] s",
        )?;
        Ok(())
    }
}

/// The default is the configuration the project walks, [`WalkingParameters::refit`]: the
/// host's main job and the firmware both start from it, so the two run the same controller.
impl Default for WalkingParameters {
    fn default() -> Self {
        Self::refit()
    }
}

/// A torque bound must at least hold the gait's first posture q₀ still: with q̇ = 0 and
/// the stance foot held (B = [0; I], J_h = [I 0]), the joint rows of D q̈ + H = B u + J_hᵀF
/// at q̈ = 0 give u = G_joints(q₀).
pub(crate) fn check_torque_limit(
    model: &BipedModel,
    gait: &Gait,
    limit: f64,
) -> Result<(), SetupError> {
    let start =
        super::initial::initial_condition(model, gait).map_err(SetupError::InitialCondition)?;
    let gravity = model.bias_forces(&Kinematics::at_rest(&start.q));
    let (joint, needed) = (0..crate::biped::JOINTS)
        .map(|j| (j, gravity[index::JOINT_START + j].abs()))
        .fold(
            (0, 0.0),
            |best, next| if next.1 > best.1 { next } else { best },
        );
    if needed > limit {
        return Err(SetupError::TorqueLimitBelowGravity {
            limit,
            needed,
            joint,
        });
    }
    Ok(())
}
