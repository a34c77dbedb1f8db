//! The plant as a robot's motor controller meets it: each tick the hardware's readings (the
//! encoders' counts from the joint angles, the load under each heel and toe from the
//! ground's wrench, optionally measured rates and the torso's pitch), in the motors' fixed
//! labelling; back, six motor torques, applied to the motors (after a delay, if the model has
//! one) whatever the legs' stance/swing labelling does at an impact.
//!
//! Owns the sensor model (quantisation, noise, faults, delay) and the wiring between a
//! [`MotorController`] and the hybrid simulator, which stays the one plant:
//! [`Wired::run`] runs the simulator with the controller sampled at every tick and, as a
//! robot's contact sensing interrupts its firmware, at every touchdown.
//!
//! A load cell reads the force averaged over its sample period: at a sample whose period
//! held an impact, the landing foot's reading carries the impulse divided by the period
//! (the rigid plant's impact is instantaneous; a real landing's spike lasts milliseconds). The motors ↔ coordinates map is the controller's
//! ([`controller::robot::to_joints`], [`controller::robot::to_motors`]): one copy, so the
//! plant and the loop cannot disagree about which motor is which joint.
//!
//! The plant tells the controller nothing else: not the stance leg, the step, q⁺ or the
//! stance foot's position. It knows which physical leg stands: the walk starts on
//! `initial_stance`, and each impact swaps them.

use std::collections::VecDeque;

use controller::biped::{BipedState, ContactWrench, JOINTS, Joint, StepContext, Torques, index};
use controller::robot::{
    FootContact, Imu, Leg, MOTORS, Motor, MotorTorques, RateSource, SensorConfig, SensorFrame,
    to_joints, to_motors,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use crate::hybrid::{HybridSimulator, ImpactEvent, Support, Trajectory};

/// A motor controller: one sensor frame in, six motor torques out, once per tick. What a
/// robot's firmware is to its hardware.
pub trait MotorController {
    /// The torques, N·m in [`Motor::ALL`]'s order, for the frame read at `t`.
    fn motor_torques(&mut self, t: f64, frame: &SensorFrame) -> MotorTorques;
}

/// A fault of a foot's contact sensing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FootFault {
    /// Both sensors read what they bear.
    #[default]
    None,
    /// The heel's sensor reads 0 whatever it bears.
    DeadHeel,
    /// The toe's sensor reads 0 whatever it bears.
    DeadToe,
    /// Both read 0.
    Dead,
    /// Both read loaded (a switch stuck closed, a load cell stuck at its full scale).
    Stuck,
}

/// The IMU's noise, when the robot has one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImuModel {
    /// Standard deviation of the pitch, rad.
    pub pitch_noise: f64,
    /// Standard deviation of the pitch rate, rad/s.
    pub rate_noise: f64,
}

/// The robot's sensors and the delay to its motors, as the plant simulates them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorModel {
    /// The encoders, the contact sensing and where the rates come from: the hardware the
    /// controller's own [`SensorConfig`] describes.
    pub config: SensorConfig,
    /// Standard deviation of each joint angle before it is counted, rad.
    pub angle_noise: f64,
    /// Standard deviation of each measured joint rate, rad/s (with measured rates).
    pub rate_noise: f64,
    /// Standard deviation of each heel and toe load, N (load cells; a reading is never
    /// negative).
    pub load_noise: f64,
    /// The torso's pitch, if the robot measures it.
    pub imu: Option<ImuModel>,
    /// Each foot's contact fault (left, right).
    pub faults: [FootFault; 2],
    /// Ticks between a frame and the application of its torques (0: the same tick).
    pub delay_ticks: usize,
    /// Time constant of the motors' torque, s: each follows its command as a first-order
    /// lag (a current loop's or a drive's bandwidth; 0: at once).
    pub motor_time_constant: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl SensorModel {
    /// The sensors exactly as `config` describes them: no noise, no fault, no IMU, no delay.
    #[must_use]
    pub fn exact(config: SensorConfig) -> Self {
        Self {
            config,
            angle_noise: 0.0,
            rate_noise: 0.0,
            load_noise: 0.0,
            imu: None,
            faults: [FootFault::None; 2],
            delay_ticks: 0,
            motor_time_constant: 0.0,
            seed: 0,
        }
    }
}

/// A switch under a heel or toe closes at this load, N.
const SWITCH_LOAD: f64 = 5.0;

/// The loads under the stance foot's heel and toe carrying `wrench` (F^fz split so that
/// their centre of pressure is the wrench's), N; zero without contact force.
#[must_use]
pub fn heel_toe_loads(wrench: &ContactWrench, heel: f64, toe: f64, ankle_height: f64) -> [f64; 2] {
    let Some(cop) = wrench.center_of_pressure(ankle_height) else {
        return [0.0; 2];
    };
    let toe_share = ((cop + heel) / (heel + toe)).clamp(0.0, 1.0);
    let vertical = wrench.vertical.max(0.0);
    [vertical * (1.0 - toe_share), vertical * toe_share]
}

/// A [`MotorController`] wired to the hybrid simulator through `sensors`.
pub struct Wired<'s, C> {
    simulator: &'s HybridSimulator,
    controller: C,
    sensors: SensorModel,
    initial_stance: Leg,
    rng: ChaCha8Rng,
    sequence: u32,
    /// The torques on the motors now.
    applied: MotorTorques,
    /// The command the motors follow now (the delay's output).
    delivered: MotorTorques,
    /// The motors' lag, if they have one.
    lag: Option<MotorLag>,
    /// Torques computed and not yet applied, oldest first.
    pending: VecDeque<MotorTorques>,
    /// The last frame, for the record.
    last_frame: Option<SensorFrame>,
}

impl<'s, C: MotorController> Wired<'s, C> {
    /// `controller` reading `sensors` on `simulator`'s robot, which stands on
    /// `initial_stance` at the start.
    pub fn new(
        simulator: &'s HybridSimulator,
        controller: C,
        sensors: SensorModel,
        initial_stance: Leg,
    ) -> Self {
        Self {
            simulator,
            rng: ChaCha8Rng::seed_from_u64(sensors.seed),
            controller,
            sensors,
            initial_stance,
            sequence: 0,
            applied: [0.0; MOTORS],
            delivered: [0.0; MOTORS],
            lag: (sensors.motor_time_constant > 0.0).then(|| {
                MotorLag::new(
                    sensors.motor_time_constant,
                    simulator.settings().clock.period(),
                )
            }),
            pending: VecDeque::new(),
            last_frame: None,
        }
    }

    /// The wrapped controller.
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// The wrapped controller, to take its records.
    pub fn into_controller(self) -> C {
        self.controller
    }

    /// The frame of the last tick.
    #[must_use]
    pub fn last_frame(&self) -> Option<&SensorFrame> {
        self.last_frame.as_ref()
    }

    /// The leg that stands during step `step`.
    #[must_use]
    pub fn stance(&self, step: u32) -> Leg {
        if step.is_multiple_of(2) {
            self.initial_stance
        } else {
            self.initial_stance.other()
        }
    }

    fn gaussian(&mut self, sigma: f64) -> f64 {
        if sigma.is_finite() && sigma > 0.0 {
            Normal::new(0.0, sigma).map_or(0.0, |n| n.sample(&mut self.rng))
        } else {
            0.0
        }
    }

    /// Runs the simulator from `initial` with the controller on the sensors; returns the
    /// plant's record and the wiring (with the controller's records).
    pub fn run(mut self, initial: BipedState) -> (Trajectory, Self) {
        let simulator = self.simulator;
        let trajectory = simulator.run_controlled(initial, |t, x, step, support, impacts| {
            self.sample(t, x, step, support, impacts)
        });
        (trajectory, self)
    }

    /// [`Wired::run`] from `initial` with both feet flat on the ground and at rest, the
    /// coordinates' stance foot (`initial_stance`) the front one: the plant's gait
    /// initiation ([`HybridSimulator::run_from_double_support_controlled`]: the rear foot
    /// checked as a trailing foot's and free to lift off once unloaded), for a loop that
    /// stands, starts and walks.
    pub fn run_from_double_support(mut self, initial: BipedState) -> (Trajectory, Self) {
        let simulator = self.simulator;
        let trajectory = simulator
            .run_from_double_support_controlled(initial, |t, x, step, support, impacts| {
                self.sample(t, x, step, support, impacts)
            });
        (trajectory, self)
    }

    /// One sample: the frame at `t`, the controller's torques, the delay.
    fn sample(
        &mut self,
        t: f64,
        state: &BipedState,
        step: &StepContext,
        support: Support,
        impacts: &[ImpactEvent],
    ) -> Torques {
        let frame = self.read(t, state, step.step, support, impacts);
        let commanded = self.controller.motor_torques(t, &frame);
        self.last_frame = Some(frame);
        self.delivered = if self.sensors.delay_ticks == 0 {
            commanded
        } else {
            self.pending.push_back(commanded);
            if self.pending.len() > self.sensors.delay_ticks {
                self.pending.pop_front().unwrap_or(commanded)
            } else {
                // Nothing has arrived yet: the motors hold what they had.
                self.delivered
            }
        };
        self.applied = match &mut self.lag {
            Some(lag) => lag.follow(t, &self.delivered),
            None => self.delivered,
        };
        Torques::from(to_joints(&self.applied, self.stance(step.step)))
    }

    /// What the hardware reads at `t` in state `x` during step `step` in `support`, with the
    /// motors applying what they apply now and `impacts` inside the sample period.
    fn read(
        &mut self,
        t: f64,
        x: &BipedState,
        step: u32,
        support: Support,
        impacts: &[ImpactEvent],
    ) -> SensorFrame {
        let stance = self.stance(step);
        let joints = |v: &controller::biped::Coordinates| -> [f64; JOINTS] {
            Joint::ALL.map(|j| v[j.coordinate()])
        };
        let angles = to_motors(&joints(&x.q), stance);
        let rates = to_motors(&joints(&x.qd), stance);
        let config = self.sensors.config;
        let mut encoder_counts = [0i32; MOTORS];
        for (i, motor) in Motor::ALL.into_iter().enumerate() {
            let noisy = angles[i] + self.gaussian(self.sensors.angle_noise);
            encoder_counts[i] = config.counts(motor, noisy);
        }
        let joint_rates = (config.rates == RateSource::Measured).then(|| {
            let sigma = self.sensors.rate_noise;
            rates.map(|r| r + self.gaussian(sigma))
        });
        // The ground bears the stance foot, and a swing foot it holds too (a trailing foot still
        // down, a landing foot on the corner it struck), under the torques the motors apply
        // now; a swing foot in the air bears nothing.
        let foot = self.simulator.model().parameters().foot;
        let loads = |w: &ContactWrench| heel_toe_loads(w, foot.heel, foot.toe, foot.ankle_height);
        let torques = Torques::from(to_joints(&self.applied, stance));
        let (mut stance_loads, mut swing_loads) = self
            .simulator
            .wrenches(x, &torques, t, support)
            .map_or(([0.0; 2], [0.0; 2]), |(on_stance, on_held)| {
                (loads(&on_stance), on_held.as_ref().map_or([0.0; 2], loads))
            });
        // An impact in this sample's period: the landing foot, the stance foot now, bore its
        // impulse too, averaged over the period, and so did a trailing foot the impact held.
        let period = self.simulator.settings().clock.period();
        let averaged = |[x_impulse, z_impulse, moment]: [f64; 3]| ContactWrench {
            horizontal: x_impulse / period,
            vertical: z_impulse / period,
            moment: moment / period,
        };
        for impact in impacts {
            let [heel, toe] = loads(&averaged(impact.impulse));
            stance_loads[0] += heel;
            stance_loads[1] += toe;
            if let Some(trailing) = impact.trailing_impulse {
                let [heel, toe] = loads(&averaged(trailing));
                swing_loads[0] += heel;
                swing_loads[1] += toe;
            }
        }
        let mut contact = [FootContact::default(); 2];
        for (leg, reading) in Leg::ALL.into_iter().zip(contact.iter_mut()) {
            let [heel, toe] = if leg == stance {
                stance_loads
            } else {
                swing_loads
            };
            *reading = self.sensed_contact(leg, heel, toe);
        }
        let imu = self.sensors.imu.map(|m| {
            // φ_tor = θ_sf + θ_sa + θ_sk + θ_sh, the stance chain's angles summed.
            let chain = [index::SF, index::SA, index::SK, index::SH];
            let pitch: f64 = chain.iter().map(|&i| x.q[i]).sum();
            let pitch_rate: f64 = chain.iter().map(|&i| x.qd[i]).sum();
            Imu {
                pitch: pitch + self.gaussian(m.pitch_noise),
                pitch_rate: pitch_rate + self.gaussian(m.rate_noise),
            }
        });
        self.sequence = self.sequence.wrapping_add(1);
        SensorFrame {
            sequence: self.sequence,
            time: t,
            encoder_counts,
            joint_rates,
            contact,
            imu,
        }
    }

    /// One foot's reading of heel and toe bearing `heel` and `toe` newtons.
    fn sensed_contact(&mut self, leg: Leg, heel: f64, toe: f64) -> FootContact {
        let fault = self.sensors.faults[leg as usize];
        let switches = matches!(
            self.sensors.config.contact,
            controller::robot::ContactSensing::Switches
        );
        let full = if switches { 1.0 } else { 2000.0 };
        let mut read = |load: f64, dead: bool| {
            if fault == FootFault::Stuck {
                full
            } else if dead {
                0.0
            } else if switches {
                if load > SWITCH_LOAD { 1.0 } else { 0.0 }
            } else {
                (load + self.gaussian(self.sensors.load_noise)).max(0.0)
            }
        };
        let heel_dead = matches!(fault, FootFault::DeadHeel | FootFault::Dead);
        let toe_dead = matches!(fault, FootFault::DeadToe | FootFault::Dead);
        FootContact {
            heel: read(heel, heel_dead),
            toe: read(toe, toe_dead),
        }
    }
}

/// Six motors whose torques follow their commands as first-order lags with one time
/// constant τ: u̇ = (c − u)/τ. The plant holds one torque over each sample's interval, so a
/// sample gets the lag's mean over the coming control period, (c − u)·τ/h·(1 − e^(−h/τ))
/// from the command (exact for a whole period; an interval cut short by an impact's
/// resample gets the same mean), and the lag's state advances by the time that actually
/// passed since the last sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorLag {
    time_constant: f64,
    /// τ/h·(1 − e^(−h/τ)): the share of the lag's distance to its command that a whole
    /// period's mean still has.
    period_mean: f64,
    /// The torques at `at`, and the command they were following since.
    torque: MotorTorques,
    command: MotorTorques,
    at: Option<f64>,
}

impl MotorLag {
    /// Motors at rest, lagging with `time_constant` (s, > 0) at the control `period` (s).
    #[must_use]
    pub fn new(time_constant: f64, period: f64) -> Self {
        Self {
            time_constant,
            period_mean: time_constant / period * (1.0 - (-period / time_constant).exp()),
            torque: [0.0; MOTORS],
            command: [0.0; MOTORS],
            at: None,
        }
    }

    /// The torques to hold from `t`, with `command` the motors' new command.
    pub fn follow(&mut self, t: f64, command: &MotorTorques) -> MotorTorques {
        let elapsed = self.at.map_or(0.0, |at| (t - at).max(0.0));
        let decay = (-elapsed / self.time_constant).exp();
        for (u, c) in self.torque.iter_mut().zip(&self.command) {
            *u = c + (*u - c) * decay;
        }
        self.command = *command;
        self.at = Some(t);
        let mut held = [0.0; MOTORS];
        for ((h, u), c) in held.iter_mut().zip(&self.torque).zip(command) {
            *h = c + (u - c) * self.period_mean;
        }
        held
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lagged_motor_delivers_the_first_order_responses_impulse() {
        // From rest under a constant command c, ∫₀ᵗ u = c (t − τ (1 − e^(−t/τ))).
        let (tau, h, c) = (0.005, 0.001, 10.0);
        let mut lag = MotorLag::new(tau, h);
        let mut impulse = 0.0;
        for k in 0..40 {
            let held = lag.follow(f64::from(k) * h, &[c; MOTORS]);
            impulse += held[0] * h;
            let t = f64::from(k + 1) * h;
            let exact = c * (t - tau * (1.0 - (-t / tau).exp()));
            assert!(
                (impulse - exact).abs() < 1e-12 * c,
                "{k}: {impulse} vs {exact}"
            );
        }
        assert!((lag.follow(40.0 * h, &[c; MOTORS])[0] - c).abs() < 0.01 * c);
    }

    #[test]
    fn a_fast_motor_follows_its_command() {
        let mut lag = MotorLag::new(1e-9, 0.001);
        let command = [1.0, -2.0, 3.0, -4.0, 5.0, -6.0];
        lag.follow(0.0, &[0.0; MOTORS]);
        let held = lag.follow(0.001, &command);
        for (h, c) in held.iter().zip(&command) {
            assert!((h - c).abs() < 1e-5, "{h} vs {c}");
        }
    }
}
