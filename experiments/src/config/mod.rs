//! Configuration files: a gait, the controller's parameters, the model and the simulation
//! as one TOML document whose fields are named as the thesis names them (v_hip, α_sk as
//! `alpha_sk`, a_l … c_u, γ_vmax as `gamma_vmax`, p₁ as `p1`, μ_k as `mu_k`, …).
//!
//! Owns the sections and their defaults, the checks and the errors; reading and writing the
//! file is `file.rs`'s, where a configuration came from `provenance.rs`'s, the robot's
//! sections `robot.rs`'s. Every section and every field is
//! optional: what a file leaves out keeps the compiled-in default, so a file may change one
//! value. An unknown key, a wrong type or a value out of range is an error that names the
//! field and the line.

use std::path::PathBuf;

use controller::biped::{BipedParameters, Foot, LegLink, Torso};
use controller::clf::ResClfSettings;
use controller::walking::{
    BarrierParameters, BoundaryFunctions, CanonicalWalkingFunction, ClfParameters,
    ContactParameters, ControlMode, Gait, LandingApproach, StaleRows, WalkingParameters,
};
use controller::{ParameterError, SetupError};
use serde::{Deserialize, Serialize};

use plant::ControlClock;

use crate::runs::walk::Interface;

mod file;
mod provenance;
pub mod robot;

use file::{file_name, model_name, robot_name};
pub use provenance::Provenance;
pub use robot::{RobotSection, SensorsSection};

/// The plant's ground: rubber sole on a hard floor.
pub const GROUND_FRICTION: f64 = 0.8;

/// The desired outputs (thesis (4.1)–(4.10)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaitSection {
    /// Desired hip speed, m/s.
    pub v_hip: f64,
    /// Nominal step duration, s.
    pub step_time: f64,
    /// α of θ_sk.
    pub alpha_sk: [f64; 5],
    /// α of θ_nsk.
    pub alpha_nsk: [f64; 5],
    /// α of δm_nsl.
    pub alpha_nsl: [f64; 5],
    /// α of θ_tor.
    pub alpha_tor: [f64; 5],
    /// α of θ_nsf.
    pub alpha_nsf: [f64; 5],
}

/// f_l and f_u (section 4.2.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoundarySection {
    /// f_l = a_l x³ + b_l x² + c_l x + d_l.
    pub a_l: f64,
    /// See `a_l`.
    pub b_l: f64,
    /// See `a_l`.
    pub c_l: f64,
    /// See `a_l`.
    pub d_l: f64,
    /// f_u = a_u x² + b_u x + c_u.
    pub a_u: f64,
    /// See `a_u`.
    pub b_u: f64,
    /// See `a_u`.
    pub c_u: f64,
}

/// CBF1–CBF5 (section 4.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BarrierSection {
    /// V_max, m/s.
    pub v_max: f64,
    /// γ of CBF1.
    pub gamma_vmax: f64,
    /// γ of CBF2.
    pub gamma_fl: f64,
    /// γ of CBF3.
    pub gamma_fu: f64,
    /// γ of CBF4.
    pub gamma_sk: f64,
    /// γ of CBF5.
    pub gamma_nsl: f64,
    /// c_nsl of CBF5, 1/s.
    pub c_nsl: f64,
    /// k_nsl of CBF5.
    pub k_nsl: f64,
}

/// The three RES-CLFs (section 4.1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClfSection {
    /// ε of the RES-CLFs.
    pub epsilon: f64,
    /// Q = q_i I of each CLF's CARE.
    pub q: [f64; 3],
    /// p₁ (hip velocity).
    pub p1: f64,
    /// p₂ (the four joint outputs).
    pub p2: f64,
    /// p₃ (the swing foot's angle).
    pub p3: f64,
}

/// The contact constraints and the QP's mode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerSection {
    /// μ_k of the friction rows.
    pub mu_k: f64,
    /// Centre of pressure kept this far inside the sole, m.
    pub cop_margin: f64,
    /// The smallest normal force a solved QP may ask of the ground, N (below it the tick
    /// holds its torques).
    pub min_normal_force: f64,
    /// |u_j| ≤ torque_limit in the QP; 0 means none (the thesis's choice).
    pub torque_limit: f64,
    /// The time from a state's measurement to its torques reaching the motors, s, as the
    /// controller is told it (0: none). Across an impact the controller plans for the state
    /// after it (`WalkingParameters::actuation_delay`).
    pub actuation_delay: f64,
    /// `clf-cbf-qp` (4.37) or `clf-qp` (4.33).
    pub mode: ModeName,
    /// The stale-torque rows' horizon, s (0: off, the default, and then not written):
    /// from a tick whose swing sole is predicted on the ground within it, the QP keeps the
    /// new stance foot's contact physical under the tick's torques just after the impact
    /// (`WalkingController::set_stale_rows`, host only).
    #[serde(skip_serializing_if = "is_zero")]
    pub stale_horizon: f64,
    /// The least normal force those rows leave the new stance foot, N (default 1; written
    /// only when not).
    #[serde(skip_serializing_if = "is_default_stale_force")]
    pub stale_min_normal_force: f64,
    /// μ of those rows' friction cone (default 0.8, μ_k's; written only when not).
    #[serde(skip_serializing_if = "is_default_stale_friction")]
    pub stale_friction: f64,
    /// μ_i of the rows that keep the landing's impulse, were the tick's accelerations to
    /// hold until it, inside |Λx| ≤ μ_i Λz (0: none, the default; written only when not).
    #[serde(skip_serializing_if = "is_zero")]
    pub stale_impact_friction: f64,
    /// The fraction k in [0, 1] of the robot loop's measured model error d̂ (its estimator's
    /// third state: `[robot] model_error_drift` > 0) fed forward into the QP's swing-leg joint
    /// accelerations (`WalkingController::set_model_error_feedforward`, host only; 0: off,
    /// the default, and then not written).
    #[serde(skip_serializing_if = "is_zero")]
    pub model_error_feedforward: f64,
    /// The same on the stance leg's joints (0: off, the default, and then not written).
    #[serde(skip_serializing_if = "is_zero")]
    pub model_error_feedforward_stance: f64,
    /// β in (0, 1] of the fed-forward error's filter: each tick it moves this fraction of
    /// the way to the estimator's d̂ (1, the default: unfiltered, and then not written).
    #[serde(skip_serializing_if = "is_one")]
    pub model_error_smoothing: f64,
    /// The landing approach's start τ_a over the gait's nominal step, in [0, 3)
    /// (`WalkingController::set_landing_approach`, host only; 0: off, the default, and then
    /// not written): from there the swing foot stops moving forward and comes straight down
    /// until a touchdown.
    #[serde(skip_serializing_if = "is_zero")]
    pub approach_start: f64,
    /// The blend from the gait into the approach, s of τ (default 0.05; written only when
    /// the approach is on).
    #[serde(skip_serializing_if = "is_default_approach_blend")]
    pub approach_blend: f64,
    /// The swing knee's extension rate in the approach, rad/s (default 0; written only when
    /// not).
    #[serde(skip_serializing_if = "is_zero")]
    pub approach_knee_rate: f64,
    /// The fraction of the hip's advance the swing slope takes back in the approach, in
    /// [0, 2] (1, the default: the swing ankle held in place; written only when not).
    #[serde(skip_serializing_if = "is_one")]
    pub approach_stop: f64,
    /// The step after a landing made in the approach begins on the outputs the impact left,
    /// blending into the gait's over this fraction of its step time (0: none, the default,
    /// and then not written).
    #[serde(skip_serializing_if = "is_zero")]
    pub approach_transition: f64,
    /// The step after a landing made in the approach takes its phase from the hip's place at
    /// the start of the last ordinary step, not from its own q⁺ (false, the default, and
    /// then not written).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub approach_anchor: bool,
    /// CBF2 and CBF3 measure the swing sole from the stance sole's level, not from z = 0
    /// (`LandingApproach::sole_level`; false, the default, and then not written).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub barriers_from_stance_sole: bool,
    /// With that, CBF2 measures from the higher of the stance sole and the last step's sole
    /// (`LandingApproach::ledge`; false, the default, and then not written).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub lower_barrier_over_last_sole: bool,
    /// The motors' time constant as the robot loop is told it, s (0: none, the default, and
    /// then not written): the loop estimates the motors' torques as first-order lags, the
    /// QP's torques are what the coming period delivers (bounded by the lag's reachable
    /// interval) and the command is the lag's inverse (`RobotLoop::set_motor_time_constant`,
    /// host only; the robot interface only).
    #[serde(skip_serializing_if = "is_zero")]
    pub motor_time_constant: f64,
    /// With the lag told: a tick whose touchdown is predicted within this horizon plans for
    /// the state after it, s (`WalkingController::set_lag_horizon`, host only; 0: none, the
    /// default, and then not written).
    #[serde(skip_serializing_if = "is_zero")]
    pub motor_lag_horizon: f64,
    /// With the lag told: the weight w of the QP's cost term w|u − u₀|² on the change from
    /// the motors' present torques, (rad/s²)²/(N·m)² (`WalkingController::set_lag_change_weight`,
    /// host only; 0: none, the default, and then not written).
    #[serde(skip_serializing_if = "is_zero")]
    pub motor_lag_change_weight: f64,
}

fn is_default_approach_blend(value: &f64) -> bool {
    *value == controller::walking::LandingApproach::OFF.blend
}

fn is_one(value: &f64) -> bool {
    *value == 1.0
}

fn is_zero(value: &f64) -> bool {
    *value == 0.0
}

fn is_default_stale_force(value: &f64) -> bool {
    *value == StaleRows::OFF.min_normal_force
}

fn is_default_stale_friction(value: &f64) -> bool {
    *value == StaleRows::OFF.friction
}

/// The QP a configuration file names, as it spells it (serde refuses any other spelling,
/// naming the line and the two accepted).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModeName {
    /// The CLF-CBF-QP (4.37).
    ClfCbfQp,
    /// The CLF-QP (4.33).
    ClfQp,
}

impl From<ModeName> for ControlMode {
    fn from(mode: ModeName) -> Self {
        match mode {
            ModeName::ClfCbfQp => Self::ClfCbfQp,
            ModeName::ClfQp => Self::ClfQp,
        }
    }
}

impl From<ControlMode> for ModeName {
    fn from(mode: ControlMode) -> Self {
        match mode {
            ControlMode::ClfQp => Self::ClfQp,
            ControlMode::ClfCbfQp => Self::ClfCbfQp,
        }
    }
}

/// The biped's parameters (`docs/conventions.md`, Default parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelSection {
    /// Foot mass, kg.
    pub foot_mass: f64,
    /// Toe ahead of the ankle (l_t), m.
    pub foot_toe: f64,
    /// Heel behind the ankle (l_h), m.
    pub foot_heel: f64,
    /// Ankle above the sole, m.
    pub foot_ankle_height: f64,
    /// Foot centre of mass ahead of the ankle, m.
    pub foot_com_forward: f64,
    /// Foot centre of mass below the ankle, m.
    pub foot_com_below_ankle: f64,
    /// Foot inertia, kg·m².
    pub foot_inertia: f64,
    /// Calf mass, kg.
    pub calf_mass: f64,
    /// Calf length L_c, m.
    pub calf_length: f64,
    /// Calf centre of mass above the ankle, m.
    pub calf_com: f64,
    /// Calf inertia, kg·m².
    pub calf_inertia: f64,
    /// Thigh mass, kg.
    pub thigh_mass: f64,
    /// Thigh length L_t, m.
    pub thigh_length: f64,
    /// Thigh centre of mass above the knee, m.
    pub thigh_com: f64,
    /// Thigh inertia, kg·m².
    pub thigh_inertia: f64,
    /// Torso mass, kg.
    pub torso_mass: f64,
    /// Torso centre of mass above the hip, m.
    pub torso_com: f64,
    /// Torso inertia, kg·m².
    pub torso_inertia: f64,
    /// Gravity, m/s².
    pub gravity: f64,
}

impl From<&BipedParameters> for ModelSection {
    fn from(m: &BipedParameters) -> Self {
        Self {
            foot_mass: m.foot.mass,
            foot_toe: m.foot.toe,
            foot_heel: m.foot.heel,
            foot_ankle_height: m.foot.ankle_height,
            foot_com_forward: m.foot.com_forward,
            foot_com_below_ankle: m.foot.com_below_ankle,
            foot_inertia: m.foot.inertia,
            calf_mass: m.calf.mass,
            calf_length: m.calf.length,
            calf_com: m.calf.com_from_lower_joint,
            calf_inertia: m.calf.inertia,
            thigh_mass: m.thigh.mass,
            thigh_length: m.thigh.length,
            thigh_com: m.thigh.com_from_lower_joint,
            thigh_inertia: m.thigh.inertia,
            torso_mass: m.torso.mass,
            torso_com: m.torso.com_above_hip,
            torso_inertia: m.torso.inertia,
            gravity: m.gravity,
        }
    }
}

/// How the walk is simulated.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationSection {
    /// Steps to walk.
    pub steps: usize,
    /// Control rate, Hz.
    pub control_rate: f64,
    /// RK4 sub-steps per tick.
    pub substeps: usize,
    /// Sample the controller again at each touchdown (a contact switch) rather than hold
    /// the other stance's torques until the next tick.
    pub resample_at_impact: bool,
    /// The friction coefficient of the plant's ground (the QP's own is
    /// `controller.mu_k`).
    pub ground_friction: f64,
}

/// A whole configuration file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// A name for the configuration, recorded in every output.
    pub name: String,
    /// The gait.
    pub gait: GaitSection,
    /// f_l and f_u.
    pub boundaries: BoundarySection,
    /// CBF1–CBF5.
    pub barriers: BarrierSection,
    /// The RES-CLFs.
    pub clf: ClfSection,
    /// Contact constraints, torque bound, mode.
    pub controller: ControllerSection,
    /// The biped.
    pub model: ModelSection,
    /// The simulation.
    pub simulation: SimulationSection,
    /// How the controller meets the robot.
    pub robot: RobotSection,
    /// The robot's sensors.
    pub sensors: SensorsSection,
}

/// Why a configuration file could not be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// Not TOML of this format: an unknown key, a wrong type (toml names the line).
    #[error("{path}: {message}")]
    Syntax {
        /// The file.
        path: PathBuf,
        /// toml's message, with the line and the key.
        message: String,
    },
    /// A value the file sets breaks a bound that another value (one it leaves out) sets.
    #[error(
        "{path}{line}: `{field}` = {value:e} is not below `{other}` = {other_value}, which the file leaves at its default; set both"
    )]
    Conflict {
        /// The file.
        path: PathBuf,
        /// ", line N" where the field is set.
        line: String,
        /// The field the file sets.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The field that bounds it.
        other: &'static str,
        /// That field's value.
        other_value: f64,
    },
    /// A value out of range.
    #[error("{path}{line}: {source}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// ", line N" where the field is set in the file, if it is.
        line: String,
        /// The field and its range.
        source: ParameterError,
    },
}

impl Config {
    /// The thesis's controller on the default model (the walk's rung 1).
    #[must_use]
    pub fn thesis() -> Self {
        Self::from_parts(
            "thesis",
            &WalkingParameters::thesis(),
            &BipedParameters::amber3_flat_foot(),
            20,
            &ControlClock::DEFAULT,
        )
    }

    /// The configuration the project walks, compiled in: the refit gait and the parameters
    /// chosen for it ([`WalkingParameters::refit`]) on the default model. `gaits/refit.toml`
    /// is this, as `host-sim fit-gait` wrote it (a test keeps the two equal).
    #[must_use]
    pub fn refit() -> Self {
        Self::from_parts(
            "refit",
            &WalkingParameters::refit(),
            &BipedParameters::amber3_flat_foot(),
            20,
            &ControlClock::DEFAULT,
        )
    }

    /// The file form of a controller, a model and a simulation.
    #[must_use]
    pub fn from_parts(
        name: &str,
        p: &WalkingParameters,
        m: &BipedParameters,
        steps: usize,
        clock: &ControlClock,
    ) -> Self {
        let g = &p.gait;
        let [a_l, b_l, c_l, d_l] = p.boundaries.lower;
        let [a_u, b_u, c_u] = p.boundaries.upper;
        let [gamma_vmax, gamma_fl, gamma_fu, gamma_sk, gamma_nsl] = p.barriers.gamma;
        let [p1, p2, p3] = p.clf.relaxation_weight;
        Self {
            name: name.into(),
            gait: GaitSection {
                v_hip: g.v_hip,
                step_time: g.step_time,
                alpha_sk: g.outputs[0].alpha,
                alpha_nsk: g.outputs[1].alpha,
                alpha_nsl: g.outputs[2].alpha,
                alpha_tor: g.outputs[3].alpha,
                alpha_nsf: g.outputs[4].alpha,
            },
            boundaries: BoundarySection {
                a_l,
                b_l,
                c_l,
                d_l,
                a_u,
                b_u,
                c_u,
            },
            barriers: BarrierSection {
                v_max: p.barriers.v_max,
                gamma_vmax,
                gamma_fl,
                gamma_fu,
                gamma_sk,
                gamma_nsl,
                c_nsl: p.barriers.c_nsl,
                k_nsl: p.barriers.k_nsl,
            },
            clf: ClfSection {
                epsilon: p.clf.res_clf.epsilon,
                q: p.clf.state_weight,
                p1,
                p2,
                p3,
            },
            controller: ControllerSection {
                mu_k: p.contact.friction,
                cop_margin: p.contact.cop_margin,
                min_normal_force: p.contact.min_normal_force,
                torque_limit: p.torque_limit.unwrap_or(0.0),
                actuation_delay: p.actuation_delay,
                mode: p.mode.into(),
                stale_horizon: StaleRows::OFF.horizon,
                stale_min_normal_force: StaleRows::OFF.min_normal_force,
                stale_friction: StaleRows::OFF.friction,
                stale_impact_friction: StaleRows::OFF.impact_friction,
                model_error_feedforward: 0.0,
                model_error_feedforward_stance: 0.0,
                model_error_smoothing: 1.0,
                approach_start: LandingApproach::OFF.start,
                approach_blend: LandingApproach::OFF.blend,
                approach_knee_rate: LandingApproach::OFF.knee_rate,
                approach_stop: LandingApproach::OFF.stop,
                approach_transition: LandingApproach::OFF.transition,
                approach_anchor: LandingApproach::OFF.anchor,
                barriers_from_stance_sole: LandingApproach::OFF.sole_level,
                lower_barrier_over_last_sole: LandingApproach::OFF.ledge,
                motor_time_constant: 0.0,
                motor_lag_horizon: 0.0,
                motor_lag_change_weight: 0.0,
            },
            model: ModelSection::from(m),
            simulation: SimulationSection {
                steps,
                control_rate: clock.rate,
                substeps: clock.substeps,
                resample_at_impact: true,
                ground_friction: GROUND_FRICTION,
            },
            robot: RobotSection::default(),
            sensors: SensorsSection::default(),
        }
    }

    /// The controller's parameters (not yet validated).
    pub fn walking_parameters(&self) -> Result<WalkingParameters, ParameterError> {
        let g = &self.gait;
        let b = &self.boundaries;
        let c = &self.controller;
        let mode = ControlMode::from(c.mode);
        let function = |alpha: [f64; 5]| CanonicalWalkingFunction { alpha };
        Ok(WalkingParameters {
            gait: Gait {
                v_hip: g.v_hip,
                step_time: g.step_time,
                outputs: [
                    function(g.alpha_sk),
                    function(g.alpha_nsk),
                    function(g.alpha_nsl),
                    function(g.alpha_tor),
                    function(g.alpha_nsf),
                ],
            },
            boundaries: BoundaryFunctions {
                lower: [b.a_l, b.b_l, b.c_l, b.d_l],
                upper: [b.a_u, b.b_u, b.c_u],
            },
            barriers: BarrierParameters {
                v_max: self.barriers.v_max,
                gamma: [
                    self.barriers.gamma_vmax,
                    self.barriers.gamma_fl,
                    self.barriers.gamma_fu,
                    self.barriers.gamma_sk,
                    self.barriers.gamma_nsl,
                ],
                c_nsl: self.barriers.c_nsl,
                k_nsl: self.barriers.k_nsl,
            },
            clf: ClfParameters {
                res_clf: ResClfSettings {
                    epsilon: self.clf.epsilon,
                    ..ResClfSettings::default()
                },
                state_weight: self.clf.q,
                relaxation_weight: [self.clf.p1, self.clf.p2, self.clf.p3],
            },
            contact: ContactParameters {
                friction: c.mu_k,
                cop_margin: c.cop_margin,
                min_normal_force: c.min_normal_force,
            },
            domain: controller::biped::Domain::CONTROLLER,
            torque_limit: (c.torque_limit != 0.0).then_some(c.torque_limit),
            actuation_delay: c.actuation_delay,
            mode,
            qp: qp_lite::Settings::default(),
        })
    }

    /// The stale-torque rows' setting (not yet validated).
    #[must_use]
    pub fn stale_rows(&self) -> StaleRows {
        StaleRows {
            horizon: self.controller.stale_horizon,
            min_normal_force: self.controller.stale_min_normal_force,
            friction: self.controller.stale_friction,
            impact_friction: self.controller.stale_impact_friction,
        }
    }

    /// The model error's feedforward gains, (stance leg, swing leg) (not yet validated).
    #[must_use]
    pub fn model_error_feedforward(&self) -> [f64; 2] {
        [
            self.controller.model_error_feedforward_stance,
            self.controller.model_error_feedforward,
        ]
    }

    /// The landing approach (not yet validated; its leg length is the controller's model's,
    /// set by `WalkingController::set_landing_approach`).
    #[must_use]
    pub fn landing_approach(&self) -> LandingApproach {
        LandingApproach {
            start: self.controller.approach_start,
            blend: self.controller.approach_blend,
            knee_rate: self.controller.approach_knee_rate,
            stop: self.controller.approach_stop,
            transition: self.controller.approach_transition,
            anchor: self.controller.approach_anchor,
            sole_level: self.controller.barriers_from_stance_sole,
            ledge: self.controller.lower_barrier_over_last_sole,
            ..LandingApproach::OFF
        }
    }

    /// Writes `approach` into the controller's section.
    pub fn set_landing_approach(&mut self, approach: &LandingApproach) {
        self.controller.approach_start = approach.start;
        self.controller.approach_blend = approach.blend;
        self.controller.approach_knee_rate = approach.knee_rate;
        self.controller.approach_stop = approach.stop;
        self.controller.approach_transition = approach.transition;
        self.controller.approach_anchor = approach.anchor;
        self.controller.barriers_from_stance_sole = approach.sole_level;
        self.controller.lower_barrier_over_last_sole = approach.ledge;
    }

    /// Writes `rows` into the controller's section.
    pub fn set_stale_rows(&mut self, rows: &StaleRows) {
        self.controller.stale_horizon = rows.horizon;
        self.controller.stale_min_normal_force = rows.min_normal_force;
        self.controller.stale_friction = rows.friction;
        self.controller.stale_impact_friction = rows.impact_friction;
    }

    /// The model's parameters (not yet validated).
    #[must_use]
    pub fn biped_parameters(&self) -> BipedParameters {
        let m = &self.model;
        BipedParameters {
            foot: Foot {
                mass: m.foot_mass,
                toe: m.foot_toe,
                heel: m.foot_heel,
                ankle_height: m.foot_ankle_height,
                com_forward: m.foot_com_forward,
                com_below_ankle: m.foot_com_below_ankle,
                inertia: m.foot_inertia,
            },
            calf: LegLink {
                mass: m.calf_mass,
                length: m.calf_length,
                com_from_lower_joint: m.calf_com,
                inertia: m.calf_inertia,
            },
            thigh: LegLink {
                mass: m.thigh_mass,
                length: m.thigh_length,
                com_from_lower_joint: m.thigh_com,
                inertia: m.thigh_inertia,
            },
            torso: Torso {
                mass: m.torso_mass,
                com_above_hip: m.torso_com,
                inertia: m.torso_inertia,
            },
            gravity: m.gravity,
        }
    }

    /// How the controller meets the robot, at the simulation's control rate.
    #[must_use]
    pub fn interface(&self) -> Interface {
        robot::interface(&self.robot, &self.sensors, self.simulation.control_rate)
    }

    /// The control clock.
    #[must_use]
    pub fn clock(&self) -> ControlClock {
        ControlClock {
            rate: self.simulation.control_rate,
            substeps: self.simulation.substeps,
        }
    }

    /// Every range check of the controller, the model and the clock, with the field's name
    /// as the file writes it.
    pub fn validate(&self) -> Result<(), ParameterError> {
        // The name goes into CSV headers, SVG captions and file headers: one printable line.
        ParameterError::require(
            "name",
            self.name.chars().count() as f64,
            !self.name.chars().any(char::is_control) && self.name.chars().count() <= 200,
            "one line of at most 200 printable characters (no control characters)",
        )?;
        let rename = |e: ParameterError, name: &'static str| ParameterError { name, ..e };
        let walking = self.walking_parameters()?;
        walking
            .validate()
            .map_err(|e| rename(e, file_name(e.name)))?;
        self.stale_rows()
            .validate()
            .map_err(|e| rename(e, file_name(e.name)))?;
        controller::walking::ModelErrorFeedforward::validate_gain(self.model_error_feedforward())
            .map_err(|e| {
            let name = if e.name == "model_error_feedforward" {
                "controller.model_error_feedforward"
            } else {
                "controller.model_error_feedforward_stance"
            };
            rename(e, name)
        })?;
        controller::walking::ModelErrorFeedforward::validate_smoothing(
            self.controller.model_error_smoothing,
        )
        .map_err(|e| rename(e, "controller.model_error_smoothing"))?;
        ParameterError::require_non_negative(
            "controller.motor_time_constant",
            self.controller.motor_time_constant,
        )?;
        ParameterError::require(
            "controller.motor_lag_horizon",
            self.controller.motor_lag_horizon,
            (0.0..=0.1).contains(&self.controller.motor_lag_horizon),
            "in [0, 0.1] s",
        )?;
        ParameterError::require_non_negative(
            "controller.motor_lag_change_weight",
            self.controller.motor_lag_change_weight,
        )?;
        self.landing_approach().validate().map_err(|e| {
            let name = match e.name {
                "approach_start" => "controller.approach_start",
                "approach_blend" => "controller.approach_blend",
                "approach_knee_rate" => "controller.approach_knee_rate",
                "approach_transition" => "controller.approach_transition",
                _ => "controller.approach_stop",
            };
            rename(e, name)
        })?;
        self.biped_parameters()
            .validate()
            .map_err(|e| rename(e, model_name(e.name)))?;
        self.clock().validate().map_err(|e| {
            let name = if e.name == "substeps" {
                "simulation.substeps"
            } else {
                "simulation.control_rate"
            };
            rename(e, name)
        })?;
        ParameterError::require(
            "simulation.steps",
            self.simulation.steps as f64,
            (1..=1000).contains(&self.simulation.steps),
            "in 1..=1000",
        )?;
        ParameterError::require_positive(
            "simulation.ground_friction",
            self.simulation.ground_friction,
        )?;
        if let Interface::Robot(robot) = self.interface() {
            robot
                .parameters
                .validate()
                .map_err(|e| rename(e, robot_name(e.name)))?;
            for (name, sigma) in [
                ("sensors.rate_noise", self.sensors.rate_noise),
                ("sensors.load_noise", self.sensors.load_noise),
                ("sensors.imu_pitch_noise", self.sensors.imu_pitch_noise),
                ("sensors.imu_rate_noise", self.sensors.imu_rate_noise),
            ] {
                ParameterError::require_non_negative(name, sigma)?;
            }
            ParameterError::require(
                "sensors.delay_ticks",
                self.sensors.delay_ticks as f64,
                self.sensors.delay_ticks <= 100,
                "at most 100",
            )?;
        }
        // A walk runs three nominal steps per step asked for, and a second: that many ticks
        // must be a run the host can hold.
        let duration = self.simulation.steps as f64 * 3.0 * self.gait.step_time + 1.0;
        let ticks = (duration * self.simulation.control_rate).round();
        ParameterError::require(
            "simulation.control_rate",
            self.simulation.control_rate,
            (1.0..=plant::control_loop::MAX_TICKS).contains(&ticks),
            "such that the walk (3 nominal steps per step asked for, and a second) is at least one and at most 2e7 ticks",
        )
    }

    /// Every field as `(section.key, value)`, in the file's order (`name` as `name`).
    #[must_use]
    pub fn field_values(&self) -> Vec<(String, toml::Value)> {
        let Ok(toml::Value::Table(table)) = toml::Value::try_from(self) else {
            return Vec::new();
        };
        let mut fields = Vec::new();
        for (section, values) in table {
            match values {
                toml::Value::Table(values) => {
                    for (key, value) in values {
                        fields.push((format!("{section}.{key}"), value));
                    }
                }
                value => fields.push((section, value)),
            }
        }
        fields
    }

    /// Every field whose value differs between `self` and `other`: its key, this value and
    /// the other's.
    #[must_use]
    pub fn field_differences(&self, other: &Self) -> Vec<(String, toml::Value, toml::Value)> {
        let theirs: std::collections::BTreeMap<String, toml::Value> =
            other.field_values().into_iter().collect();
        self.field_values()
            .into_iter()
            .filter_map(|(key, ours)| {
                let other = theirs.get(&key)?;
                (other != &ours).then(|| (key, ours, other.clone()))
            })
            .collect()
    }

    /// The same as `section.key (a against b)` lines, for messages.
    #[must_use]
    pub fn differences(&self, other: &Self) -> Vec<String> {
        self.field_differences(other)
            .into_iter()
            .map(|(key, ours, theirs)| format!("{key} ({ours} against {theirs})"))
            .collect()
    }

    /// The controller, the model and the clock, validated.
    pub fn build(&self) -> Result<(WalkingParameters, BipedParameters, ControlClock), SetupError> {
        self.validate()?;
        Ok((
            self.walking_parameters()?,
            self.biped_parameters(),
            self.clock(),
        ))
    }
}

impl Default for Config {
    fn default() -> Self {
        Self::refit()
    }
}

macro_rules! section_defaults {
    ($($section:ident => $field:ident),*) => {
        $(impl Default for $section {
            fn default() -> Self {
                Config::default().$field
            }
        })*
    };
}

section_defaults!(
    GaitSection => gait,
    BoundarySection => boundaries,
    BarrierSection => barriers,
    ClfSection => clf,
    ControllerSection => controller,
    ModelSection => model,
    SimulationSection => simulation
);

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    #[test]
    fn the_defaults_round_trip_through_their_commented_file() {
        let config = Config::thesis();
        let text = config.to_commented_toml("test");
        let parsed = Config::parse(&text, Path::new("defaults.toml"), &Config::thesis()).unwrap();
        assert_eq!(parsed, config);
    }

    #[test]
    fn the_committed_gait_files_are_the_compiled_configurations() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        for (file, compiled) in [
            ("gaits/refit.toml", Config::refit()),
            ("gaits/thesis.toml", Config::thesis()),
        ] {
            let loaded = Config::load(&root.join(file), &Config::default()).unwrap();
            assert_eq!(loaded, compiled, "{file}");
        }
        assert_eq!(Config::default(), Config::refit());
    }

    #[test]
    fn a_file_may_change_one_value() {
        let text = "[controller]\nmu_k = 0.6\n";
        let parsed = Config::parse(text, Path::new("one.toml"), &Config::thesis()).unwrap();
        assert_eq!(parsed.controller.mu_k, 0.6);
        assert_eq!(parsed.gait, Config::thesis().gait);
    }

    #[test]
    fn errors_name_the_field_and_the_line() {
        let base = Config::thesis();
        let path = Path::new("bad.toml");
        let unknown = Config::parse("[gait]\nv_hip = 0.5\nspeed = 1\n", path, &base).unwrap_err();
        assert!(unknown.to_string().contains("speed"), "{unknown}");
        assert!(unknown.to_string().contains("line 3"), "{unknown}");
        let wrong_type = Config::parse("[gait]\nv_hip = \"fast\"\n", path, &base).unwrap_err();
        assert!(wrong_type.to_string().contains("line 2"), "{wrong_type}");
        let negative = Config::parse("[model]\n\nthigh_mass = -1\n", path, &base).unwrap_err();
        let message = negative.to_string();
        assert!(
            message.contains("model.thigh_mass") && message.contains("line 3"),
            "{message}"
        );
        let floating = Config::parse("[boundaries]\na_u = 0.5\n", path, &base).unwrap_err();
        assert!(
            floating.to_string().contains("boundaries.a_u"),
            "{floating}"
        );
    }
}
