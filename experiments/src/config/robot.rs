//! The configuration file's `[robot]` and `[sensors]` sections: how the controller meets the
//! robot (the robot loop and its parameters, or the plant's own state) and the hardware it
//! reads (encoders, contact sensing, rates, an IMU, faults, a delay to the motors).
//!
//! Owns the file form of [`Interface`]; the loop is `controller::robot`, the sensor model
//! `plant::robot`. The loop is configured for the hardware the `[sensors]` section
//! describes: its encoders, contact sensing, rate source and angle noise are the same values.

use controller::robot::{
    ContactSensing, EstimatorKind, Leg, MOTORS, RateSource, RobotParameters, StartRates,
};
use plant::{FootFault, ImuModel, SensorModel};
use serde::{Deserialize, Serialize};

use crate::runs::walk::{Interface, RobotInterface};

/// What the controller is given.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum InterfaceName {
    /// The robot loop on the sensors.
    RobotLoop,
    /// The plant's own state (the test oracle).
    Privileged,
}

/// The rate estimator's name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EstimatorName {
    /// (θ_k − θ_{k−1})/T.
    FiniteDifference,
    /// The constant-velocity Kalman (α–β) filter.
    AlphaBeta,
    /// The same predicting with the controller's model accelerations.
    ModelBased,
}

/// What the rate estimate starts from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StartName {
    /// At rest.
    AtRest,
    /// On the gait.
    OnGait,
}

/// The robot loop (`[robot]`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotSection {
    /// `robot-loop` (the loop on the sensors, what a robot runs) or `privileged` (the plant's
    /// own state to the walking controller: the oracle).
    pub interface: InterfaceName,
    /// `model-based`, `alpha-beta` or `finite-difference`.
    pub estimator: EstimatorName,
    /// σ_a of the α–β filter, rad/s².
    pub acceleration_noise: f64,
    /// σ_a of the model-based filter, rad/s².
    pub model_acceleration_noise: f64,
    /// σ_j of the model-based filter's model error, rad/s³ (0: no model error state).
    pub model_error_drift: f64,
    /// `on-gait` or `at-rest`.
    pub start_rates: StartName,
    /// Touchdowns count from this fraction of the nominal step time on.
    pub phase_gate: f64,
    /// A contact edge counts with the swing sole within this of the stance sole, m.
    pub landing_tolerance: f64,
    /// |torso pitch| beyond this is a fall, rad.
    pub pitch_limit: f64,
    /// The hip below this above the stance sole is a fall, m.
    pub min_hip_height: f64,
    /// This long held or without barriers stops the walk, s.
    pub hold_time: f64,
    /// This long without a valid frame turns the motors off, s.
    pub watchdog_time: f64,
    /// K_d of the safe mode's damping, N·m·s/rad.
    pub damping: f64,
    /// The damping's ramp to zero, s.
    pub ramp_time: f64,
    /// |u| ≤ this per motor, N·m.
    pub max_torque: f64,
    /// |du/dt| ≤ this per motor, N·m/s.
    pub max_torque_rate: f64,
    /// The leg the walk starts standing on, when the contacts do not say: `left` or `right`.
    pub initial_stance: LegName,
    /// The odometry carries the landing foot's pitch into the stance foot's θ_sf (false,
    /// the default: the stance foot flat; then not written).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub carry_pitch: bool,
    /// With a told actuation delay, the model-based estimator predicts with the torques in
    /// force, the ones computed the delay before (false, the default: this frame's; then
    /// not written).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub delayed_prediction: bool,
}

/// A leg by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LegName {
    /// Left.
    Left,
    /// Right.
    Right,
}

/// Where the joint rates come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RatesName {
    /// Estimated from the counts.
    Estimated,
    /// Measured by the hardware.
    Measured,
}

/// How contact is sensed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactName {
    /// Load cells under heel and toe.
    LoadCells,
    /// Switches under heel and toe.
    Switches,
}

/// A foot's sensing fault.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FaultName {
    /// None.
    None,
    /// The heel's sensor reads nothing.
    DeadHeel,
    /// The toe's sensor reads nothing.
    DeadToe,
    /// Both read nothing.
    Dead,
    /// Both read loaded.
    Stuck,
}

/// The robot's sensors (`[sensors]`): the hardware the plant simulates and the loop reads.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorsSection {
    /// Encoder counts per joint revolution.
    pub encoder_counts: u32,
    /// σ of each joint angle before it is counted, rad (the estimator is told it).
    pub angle_noise: f64,
    /// `estimated` (from the counts) or `measured`.
    pub rates: RatesName,
    /// σ of each measured rate, rad/s.
    pub rate_noise: f64,
    /// `load-cells` or `switches`.
    pub contact: ContactName,
    /// A foot is loaded once heel + toe reach this, N (load cells).
    pub contact_threshold: f64,
    /// … and unloaded below this less, N.
    pub contact_hysteresis: f64,
    /// σ of each load reading, N.
    pub load_noise: f64,
    /// The robot has an IMU on its torso.
    pub imu: bool,
    /// σ of the IMU's pitch, rad.
    pub imu_pitch_noise: f64,
    /// σ of its pitch rate, rad/s.
    pub imu_rate_noise: f64,
    /// The left foot's contact fault: `none`, `dead-heel`, `dead-toe`, `dead`, `stuck`.
    pub fault_left: FaultName,
    /// The right foot's.
    pub fault_right: FaultName,
    /// Ticks between a frame and its torques reaching the motors (the loop is not told).
    pub delay_ticks: usize,
    /// Seed of the sensors' noise.
    pub seed: u64,
}

impl Default for RobotSection {
    fn default() -> Self {
        Self::of(
            &RobotInterface::default_at(&plant::ControlClock::DEFAULT).parameters,
            true,
        )
    }
}

impl Default for SensorsSection {
    fn default() -> Self {
        Self::of(&RobotInterface::default_at(&plant::ControlClock::DEFAULT).sensors)
    }
}

impl RobotSection {
    /// The file form of `p` (its first motor's limits and damping: the file gives one value
    /// for all six).
    #[must_use]
    pub fn of(p: &RobotParameters, robot_loop: bool) -> Self {
        Self {
            interface: if robot_loop {
                InterfaceName::RobotLoop
            } else {
                InterfaceName::Privileged
            },
            estimator: match p.estimator.kind {
                EstimatorKind::FiniteDifference => EstimatorName::FiniteDifference,
                EstimatorKind::AlphaBeta => EstimatorName::AlphaBeta,
                EstimatorKind::ModelBased => EstimatorName::ModelBased,
            },
            acceleration_noise: p.estimator.acceleration_noise,
            model_acceleration_noise: p.estimator.model_acceleration_noise,
            model_error_drift: p.estimator.model_error_drift,
            start_rates: match p.start_rates {
                StartRates::AtRest => StartName::AtRest,
                StartRates::OnGait => StartName::OnGait,
            },
            phase_gate: p.touchdown.phase_gate,
            landing_tolerance: p.touchdown.landing_tolerance,
            pitch_limit: p.supervisor.pitch_limit,
            min_hip_height: p.supervisor.min_hip_height,
            hold_time: p.supervisor.hold_time,
            watchdog_time: p.supervisor.watchdog_time,
            damping: p.supervisor.damping[0],
            ramp_time: p.supervisor.ramp_time,
            max_torque: p.limits.max_torque[0],
            max_torque_rate: p.limits.max_rate[0],
            initial_stance: match p.touchdown.initial_stance {
                Leg::Left => LegName::Left,
                Leg::Right => LegName::Right,
            },
            carry_pitch: p.touchdown.carry_pitch,
            delayed_prediction: p.estimator.delayed_prediction,
        }
    }
}

impl SensorsSection {
    /// The file form of `s` (its first motor's encoder).
    #[must_use]
    pub fn of(s: &SensorModel) -> Self {
        let (contact, contact_threshold, contact_hysteresis) = match s.config.contact {
            ContactSensing::LoadCells {
                threshold,
                hysteresis,
            } => (ContactName::LoadCells, threshold, hysteresis),
            ContactSensing::Switches => (ContactName::Switches, 20.0, 10.0),
        };
        let fault = |f: FootFault| match f {
            FootFault::None => FaultName::None,
            FootFault::DeadHeel => FaultName::DeadHeel,
            FootFault::DeadToe => FaultName::DeadToe,
            FootFault::Dead => FaultName::Dead,
            FootFault::Stuck => FaultName::Stuck,
        };
        Self {
            encoder_counts: s.config.counts_per_revolution[0],
            angle_noise: s.angle_noise,
            rates: match s.config.rates {
                RateSource::Estimated => RatesName::Estimated,
                RateSource::Measured => RatesName::Measured,
            },
            rate_noise: s.rate_noise,
            contact,
            contact_threshold,
            contact_hysteresis,
            load_noise: s.load_noise,
            imu: s.imu.is_some(),
            imu_pitch_noise: s.imu.map_or(0.0, |m| m.pitch_noise),
            imu_rate_noise: s.imu.map_or(0.0, |m| m.rate_noise),
            fault_left: fault(s.faults[0]),
            fault_right: fault(s.faults[1]),
            delay_ticks: s.delay_ticks,
            seed: s.seed,
        }
    }
}

/// The interface `robot` and `sensors` describe, at `rate` Hz.
#[must_use]
pub fn interface(robot: &RobotSection, sensors: &SensorsSection, rate: f64) -> Interface {
    if robot.interface == InterfaceName::Privileged {
        return Interface::Privileged;
    }
    let mut p = RobotParameters {
        rate,
        ..RobotParameters::default()
    };
    p.estimator.kind = match robot.estimator {
        EstimatorName::FiniteDifference => EstimatorKind::FiniteDifference,
        EstimatorName::AlphaBeta => EstimatorKind::AlphaBeta,
        EstimatorName::ModelBased => EstimatorKind::ModelBased,
    };
    p.estimator.acceleration_noise = robot.acceleration_noise;
    p.estimator.model_acceleration_noise = robot.model_acceleration_noise;
    p.estimator.model_error_drift = robot.model_error_drift;
    p.estimator.angle_noise = sensors.angle_noise;
    p.start_rates = match robot.start_rates {
        StartName::AtRest => StartRates::AtRest,
        StartName::OnGait => StartRates::OnGait,
    };
    p.touchdown.phase_gate = robot.phase_gate;
    p.touchdown.landing_tolerance = robot.landing_tolerance;
    p.touchdown.initial_stance = match robot.initial_stance {
        LegName::Left => Leg::Left,
        LegName::Right => Leg::Right,
    };
    p.touchdown.carry_pitch = robot.carry_pitch;
    p.estimator.delayed_prediction = robot.delayed_prediction;
    p.supervisor.pitch_limit = robot.pitch_limit;
    p.supervisor.min_hip_height = robot.min_hip_height;
    p.supervisor.hold_time = robot.hold_time;
    p.supervisor.watchdog_time = robot.watchdog_time;
    p.supervisor.damping = [robot.damping; MOTORS];
    p.supervisor.ramp_time = robot.ramp_time;
    p.limits.max_torque = [robot.max_torque; MOTORS];
    p.limits.max_rate = [robot.max_torque_rate; MOTORS];
    p.sensors.counts_per_revolution = [sensors.encoder_counts; MOTORS];
    p.sensors.contact = match sensors.contact {
        ContactName::LoadCells => ContactSensing::LoadCells {
            threshold: sensors.contact_threshold,
            hysteresis: sensors.contact_hysteresis,
        },
        ContactName::Switches => ContactSensing::Switches,
    };
    p.sensors.rates = match sensors.rates {
        RatesName::Estimated => RateSource::Estimated,
        RatesName::Measured => RateSource::Measured,
    };
    let fault = |f: FaultName| match f {
        FaultName::None => FootFault::None,
        FaultName::DeadHeel => FootFault::DeadHeel,
        FaultName::DeadToe => FootFault::DeadToe,
        FaultName::Dead => FootFault::Dead,
        FaultName::Stuck => FootFault::Stuck,
    };
    let model = SensorModel {
        config: p.sensors,
        angle_noise: sensors.angle_noise,
        rate_noise: sensors.rate_noise,
        load_noise: sensors.load_noise,
        imu: sensors.imu.then_some(ImuModel {
            pitch_noise: sensors.imu_pitch_noise,
            rate_noise: sensors.imu_rate_noise,
        }),
        faults: [fault(sensors.fault_left), fault(sensors.fault_right)],
        delay_ticks: sensors.delay_ticks,
        // The motors follow their commands at once; the sweep's lag row sets its own.
        motor_time_constant: 0.0,
        seed: sensors.seed,
    };
    Interface::Robot(RobotInterface {
        parameters: p,
        sensors: model,
    })
}
