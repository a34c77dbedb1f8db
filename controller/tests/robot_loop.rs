//! The robot loop against a plant it cannot see into. The plant is the model itself in
//! single support (RK4 on the stance-held dynamics, the swing-foot guard located by
//! bisection, the plastic impact), driven by the loop's motor torques through the motors ↔
//! coordinates map, and it gives the loop only what hardware would: encoder counts at
//! 4096 per revolution, heel and toe loads from its contact wrench, optionally the torso's
//! pitch. Everything the loop derives (stance leg, step count, q⁺, odometry, rates) is
//! compared with the plant's own.

use controller::biped::{BipedModel, BipedState, DynamicsError, Joint, Kinematics, index};
use controller::integrate::rk4_step;
use controller::robot::{
    EstimatorKind, FootContact, FrameError, FrameField, FrameProblem, Imu, Leg, Motor,
    MotorTorques, RateSource, RobotLoop, RobotOutput, RobotParameters, RobotStatus, SensorFrame,
    SensorHealth, TouchdownSource, to_joints, to_motors,
};
use controller::walking::initial::initial_condition;
use controller::walking::{Gait, TickStatus};

mod common;

use common::{model, walking};

const DT: f64 = 1e-3;
const SUBSTEPS: usize = 10;

/// The biped as hardware sees it.
struct Plant {
    model: BipedModel,
    /// In the plant's own stance/swing labelling, the stance ankle at its world position.
    state: BipedState,
    stance: Leg,
    armed: bool,
    /// The motor torques applied since the last tick.
    torques: MotorTorques,
    /// The first tick that can see each impact (the tick after the one it happened in).
    impacts: Vec<usize>,
    /// The last impact's vertical impulse and its moment about the ankle (N·s, N·m·s),
    /// until the next frame reads it.
    impulse: Option<(f64, f64)>,
    ticks: usize,
}

impl Plant {
    /// At the refit gait's initial condition, left foot standing.
    fn new() -> Self {
        let model = model();
        let ic = initial_condition(&model, &Gait::REFIT).unwrap();
        Self {
            model,
            state: BipedState { q: ic.q, qd: ic.qd },
            stance: Leg::Left,
            armed: false,
            torques: [0.0; 6],
            impacts: Vec::new(),
            impulse: None,
            ticks: 0,
        }
    }

    fn joint_torques(&self, torques: &MotorTorques) -> controller::biped::Torques {
        to_joints(torques, self.stance).into()
    }

    fn rk4(
        &self,
        x: &BipedState,
        torques: &MotorTorques,
        h: f64,
    ) -> Result<BipedState, DynamicsError> {
        let u = self.joint_torques(torques);
        let mut next = rk4_step(x, h, |s: &BipedState| {
            let d = self
                .model
                .constrained_dynamics(&Kinematics::new(&s.q, &s.qd), &u)?;
            Ok(BipedState {
                q: s.qd,
                qd: d.acceleration,
            })
        })?;
        for i in [index::PX, index::PZ, index::SF] {
            next.q[i] = x.q[i];
            next.qd[i] = 0.0;
        }
        Ok(next)
    }

    /// The swing sole's height above the (flat) ground.
    fn guard(&self, x: &BipedState) -> f64 {
        self.model.swing_height(&Kinematics::at_rest(&x.q)).value
    }

    /// One control period with `torques` held; impacts located and applied.
    fn advance(&mut self, torques: &MotorTorques) -> Result<(), String> {
        assert!(torques.iter().all(|u| u.is_finite()), "{torques:?}");
        self.torques = *torques;
        let h = DT / SUBSTEPS as f64;
        for _ in 0..SUBSTEPS {
            let mut remaining = h;
            while remaining > 0.0 {
                let next = self
                    .rk4(&self.state, torques, remaining)
                    .map_err(|e| e.to_string())?;
                let (g0, g1) = (self.guard(&self.state), self.guard(&next));
                if g1 >= 1e-3 {
                    self.armed = true;
                }
                if !(self.armed && g0 >= 0.0 && g1 < 0.0) {
                    self.state = next;
                    break;
                }
                let (mut a, mut b) = (0.0, remaining);
                while b - a > 1e-12 {
                    let s = 0.5 * (a + b);
                    let trial = self
                        .rk4(&self.state, torques, s)
                        .map_err(|e| e.to_string())?;
                    if self.guard(&trial) >= 0.0 {
                        a = s;
                    } else {
                        b = s;
                    }
                }
                let at = self
                    .rk4(&self.state, torques, b)
                    .map_err(|e| e.to_string())?;
                let impact = self
                    .model
                    .impact(&Kinematics::new(&at.q, &at.qd))
                    .map_err(|e| e.to_string())?;
                let mut after = BipedState {
                    q: impact.q,
                    qd: impact.qd,
                };
                for i in [index::PX, index::PZ, index::SF] {
                    after.qd[i] = 0.0;
                }
                self.state = after;
                self.stance = self.stance.other();
                self.armed = false;
                self.impacts.push(self.ticks + 1);
                self.impulse = Some((impact.impulse.y, impact.impulse.z));
                if std::env::var("PLANT_DEBUG").is_ok() {
                    println!(
                        "impact at tick {}: foot angle {:.4}",
                        self.ticks,
                        after.q[index::SF]
                    );
                }
                remaining -= b;
            }
        }
        self.ticks += 1;
        let k = Kinematics::at_rest(&self.state.q);
        let hip = self.model.hip_motion(&k).position.y;
        if hip < 0.5 {
            return Err(format!("fell: hip at {hip} m"));
        }
        Ok(())
    }

    fn joints(&self, v: &controller::biped::Coordinates) -> [f64; 6] {
        core::array::from_fn(|j| v[index::JOINT_START + j])
    }

    fn motor_angles(&self) -> MotorTorques {
        to_motors(&self.joints(&self.state.q), self.stance)
    }

    fn motor_rates(&self) -> MotorTorques {
        to_motors(&self.joints(&self.state.qd), self.stance)
    }

    /// The swing sole's height above the ground.
    fn swing_height(&self) -> f64 {
        self.guard(&self.state)
    }

    /// The stance ankle's world position.
    fn ankle(&self) -> [f64; 2] {
        [self.state.q[index::PX], self.state.q[index::PZ]]
    }

    /// What the hardware reads now: counts, loads (the stance foot's contact wrench under
    /// the torques being applied, split between heel and toe by its centre of pressure,
    /// and in the first frame after an impact its impulse spread over the tick, as a load
    /// cell's bandwidth spreads the impact's force), measured rates, and the torso's pitch
    /// when `imu`.
    fn frame(&mut self, sequence: u32, robot: &RobotParameters, imu: bool) -> SensorFrame {
        let angles = self.motor_angles();
        let sensors = &robot.sensors;
        let encoder_counts = core::array::from_fn(|i| sensors.counts(Motor::ALL[i], angles[i]));
        let k = Kinematics::new(&self.state.q, &self.state.qd);
        let foot = self.model.parameters().foot;
        let wrench = self
            .model
            .constrained_dynamics(&k, &self.joint_torques(&self.torques))
            .map(|d| d.wrench)
            .ok();
        let mut contact = [FootContact::default(); 2];
        if let Some(w) = wrench {
            let (mut normal, mut moment) =
                (w.vertical, w.moment - foot.ankle_height * w.horizontal);
            if let Some((impulse, impulse_moment)) = self.impulse.take() {
                normal += impulse / DT;
                moment += impulse_moment / DT;
            }
            let cop = if normal > 0.0 { moment / normal } else { 0.0 };
            let normal = normal.max(0.0);
            let cop = cop.clamp(-foot.heel, foot.toe);
            let heel = normal * (foot.toe - cop) / (foot.toe + foot.heel);
            contact[self.stance.index()] = FootContact {
                heel,
                toe: normal - heel,
            };
        }
        let q = &self.state.q;
        let qd = &self.state.qd;
        SensorFrame {
            sequence,
            time: f64::from(sequence) * DT,
            encoder_counts,
            joint_rates: Some(self.motor_rates()),
            contact,
            imu: imu.then(|| Imu {
                pitch: q[index::SF] + q[index::SA] + q[index::SK] + q[index::SH],
                pitch_rate: qd[index::SF] + qd[index::SA] + qd[index::SK] + qd[index::SH],
            }),
        }
    }
}

/// One tick of a closed-loop run, with the plant's truth beside the loop's output.
struct Tick {
    output: RobotOutput,
    /// The plant's stance leg when the frame was taken.
    stance: Leg,
    angles: MotorTorques,
    rates: MotorTorques,
    ankle: [f64; 2],
}

struct Run {
    ticks: Vec<Tick>,
    impacts: Vec<usize>,
    fell: Option<String>,
}

impl Run {
    /// The ticks on which the loop detected a touchdown.
    fn touchdowns(&self) -> Vec<usize> {
        self.ticks
            .iter()
            .enumerate()
            .filter(|(_, t)| t.output.diagnostics.touchdown.is_some())
            .map(|(k, _)| k)
            .collect()
    }

    fn steps(&self) -> u32 {
        self.ticks.last().map_or(0, |t| t.output.diagnostics.step)
    }

    /// RMS of the rate error, rad/s, over every joint and every tick from `from`.
    fn rate_rms(&self, from: usize) -> f64 {
        let (mut sum, mut n) = (0.0, 0);
        for t in self.ticks.iter().skip(from) {
            for (estimate, truth) in t.output.diagnostics.rates.iter().zip(t.rates) {
                sum += (estimate - truth).powi(2);
                n += 1;
            }
        }
        (sum / f64::from(n)).sqrt()
    }

    /// Every tick's status was walking, and solved or solved without barriers.
    fn statuses(&self) -> [usize; 3] {
        let mut counts = [0; 3];
        for t in &self.ticks {
            match t.output.status {
                RobotStatus::Walking(TickStatus::Solved) => counts[0] += 1,
                RobotStatus::Walking(TickStatus::SolvedWithoutBarriers(_)) => counts[1] += 1,
                _ => counts[2] += 1,
            }
        }
        counts
    }
}

/// Runs the loop on the plant for `ticks` ticks; `edit` may change each frame before the
/// loop sees it (a sensor fault), and drop it by returning `false`.
fn run(
    robot: &RobotParameters,
    ticks: usize,
    imu: bool,
    mut edit: impl FnMut(usize, &Plant, &mut SensorFrame) -> bool,
) -> Run {
    let mut plant = Plant::new();
    let mut robot_loop = RobotLoop::new(plant.model.parameters(), &walking(), robot).unwrap();
    let mut record = Vec::with_capacity(ticks);
    let mut fell = None;
    for k in 0..ticks {
        let mut frame = plant.frame(k as u32 + 1, robot, imu);
        let deliver = edit(k, &plant, &mut frame);
        let output = robot_loop.tick(deliver.then_some(&frame));
        record.push(Tick {
            output,
            stance: plant.stance,
            angles: plant.motor_angles(),
            rates: plant.motor_rates(),
            ankle: plant.ankle(),
        });
        if let Err(e) = plant.advance(&output.torques) {
            fell = Some(format!("tick {k}: {e}"));
            break;
        }
    }
    Run {
        ticks: record,
        impacts: plant.impacts,
        fell,
    }
}

/// Ten steps of the refit gait: 8.6 s.
const TEN_STEPS: usize = 9200;

/// Each impact's detection: the first tick at or after it with a touchdown, and how late.
fn detection_delays(run: &Run) -> Vec<usize> {
    let touchdowns = run.touchdowns();
    run.impacts
        .iter()
        .filter(|&&impact| impact < run.ticks.len())
        .map(|&impact| {
            let seen = touchdowns.iter().find(|&&t| t >= impact).copied();
            seen.map_or(usize::MAX, |t| t - impact)
        })
        .collect()
}

#[test]
fn the_loop_walks_ten_steps_on_its_own_sensors() {
    let robot = RobotParameters::default();
    let run = run(&robot, TEN_STEPS, false, |_, _, _| true);
    assert_eq!(run.fell, None);
    assert_eq!(run.impacts.len(), 10, "{:?}", run.impacts);
    // Angles from counts: within half an encoder quantum of the plant's.
    let half_quantum = 0.5 * robot.sensors.quantum(Motor::LeftHip) + 1e-12;
    for t in &run.ticks {
        for (measured, truth) in t.output.diagnostics.angles.iter().zip(t.angles) {
            assert!(
                (measured - truth).abs() <= half_quantum,
                "{measured} vs {truth}"
            );
        }
    }
    // The limits act only in the first ticks, while the rate estimate starts from nothing
    // on a robot that starts moving (the QP then asks for 10³ N·m).
    let limited: Vec<usize> = (0..run.ticks.len())
        .filter(|&k| run.ticks[k].output.diagnostics.limits.any())
        .collect();
    assert!(
        limited.iter().all(|&k| k < 10),
        "limits acted at {limited:?}"
    );
    let delays = detection_delays(&run);
    println!("impacts at {:?}, seen {delays:?} ticks later", run.impacts);
    // The new stance foot's load is in the first frame after the impact.
    assert!(delays.iter().all(|&d| d == 0), "{delays:?}");
    assert_eq!(run.touchdowns().len(), 10);
    assert_eq!(run.steps(), 10);
    let mut worst_ankle: f64 = 0.0;
    for t in &run.ticks {
        let d = &t.output.diagnostics;
        assert_eq!(d.stance, t.stance);
        worst_ankle = worst_ankle
            .max((d.stance_ankle[0] - t.ankle[0]).abs())
            .max((d.stance_ankle[1] - t.ankle[1]).abs());
        if let Some(h) = d.last_landing_height {
            assert!(h.abs() < 2e-3, "landing height {h}");
        }
        assert!(d.contact.iter().all(|c| c.health == SensorHealth::Healthy));
    }
    let statuses = run.statuses();
    println!(
        "odometry within {worst_ankle:.2e} m after 10 steps; rates RMS {:.4} rad/s; statuses \
         solved/without barriers/other {statuses:?}",
        run.rate_rms(100)
    );
    assert!(worst_ankle < 5e-3, "{worst_ankle}");
    assert_eq!(statuses[2], 0);
}

/// For each impact, the offset of the nearest touchdown the loop detected (negative:
/// before the plant's impact), and whether the loop counted exactly one per impact.
fn touchdown_offsets(run: &Run) -> Vec<i64> {
    let touchdowns = run.touchdowns();
    assert_eq!(
        touchdowns.len(),
        run.impacts
            .iter()
            .filter(|&&i| i <= run.ticks.len())
            .count(),
        "touchdowns {touchdowns:?} for impacts {:?}",
        run.impacts
    );
    run.impacts
        .iter()
        .zip(&touchdowns)
        .map(|(&i, &t)| t as i64 - i as i64)
        .collect()
}

/// The largest change of any motor's torque from one tick to the next, away from touchdowns
/// and at them, after the start.
fn torque_steps(run: &Run) -> (f64, f64) {
    let (mut between, mut at): (f64, f64) = (0.0, 0.0);
    for w in run.ticks.windows(2).skip(10) {
        let step = w[0]
            .output
            .torques
            .iter()
            .zip(w[1].output.torques)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        if w[1].output.diagnostics.touchdown.is_some() {
            at = at.max(step);
        } else {
            between = between.max(step);
        }
    }
    (between, at)
}

/// The three estimators on the same closed-loop walk: rate error against the plant's
/// truth, and what it does to the torques. Measured figures (4096 counts, 1 kHz, default
/// noise parameters), as this test prints them:
///
/// | estimator | steps | RMS rate error, rad/s | largest torque step between / at touchdowns, N·m | ticks limited after the start |
/// |---|---|---|---|---|
/// | finite difference | falls at 0.35 s | 0.65 | (saturated) | 24 of 348 |
/// | α–β, σ_a = 10 rad/s² | 10 | 0.060 | 15.5 / 38.4 | 0 |
/// | model-based, σ_a = 2 rad/s² | 10 | 0.042 | 6.3 / 35.0 | 0 |
///
/// (With the plant's true rates the torque steps are 6.0 / 35.4 N·m: the jump at a
/// touchdown is the gait's own, the new stance's torques.)
#[test]
fn the_estimators_compared_on_the_closed_loop_walk() {
    let mut rms = Vec::new();
    for kind in EstimatorKind::ALL {
        let mut robot = RobotParameters::default();
        robot.estimator.kind = kind;
        let run = run(&robot, TEN_STEPS, false, |_, _, _| true);
        let limited = run
            .ticks
            .iter()
            .skip(10)
            .filter(|t| t.output.diagnostics.limits.any())
            .count();
        let (between, at) = torque_steps(&run);
        println!(
            "{}: fell {:?}, {} steps, RMS rate error {:.4} rad/s, torque steps {between:.2} / \
             {at:.2} N·m, {limited} ticks limited",
            kind.name(),
            run.fell,
            run.steps(),
            run.rate_rms(100)
        );
        match kind {
            EstimatorKind::FiniteDifference => assert!(run.fell.is_some()),
            _ => {
                assert_eq!(run.fell, None);
                assert_eq!(run.steps(), 10);
                assert_eq!(limited, 0);
            }
        }
        rms.push(run.rate_rms(100));
    }
    assert!(rms[2] < rms[1] && rms[1] < rms[0], "{rms:?}");
    assert!(rms[0] > 0.5 && rms[1] < 0.1 && rms[2] < 0.06, "{rms:?}");
}

/// The landing foot and the foot about to leave read loaded and unloaded on alternate
/// ticks for about 5 ms around each landing: one step each.
#[test]
fn a_contact_chattering_at_landing_counts_one_step() {
    let robot = RobotParameters::default();
    let mut chattered = 0;
    let run = run(&robot, TEN_STEPS, false, |k, plant, frame| {
        let landing = plant.armed && plant.swing_height() < 3e-4;
        let landed = plant.impacts.last().is_some_and(|&i| k >= i && k < i + 3);
        if landing || landed {
            chattered += 1;
            let on = k % 2 == 0;
            for contact in &mut frame.contact {
                *contact = if on {
                    FootContact {
                        heel: 40.0,
                        toe: 40.0,
                    }
                } else {
                    FootContact::default()
                };
            }
        }
        true
    });
    assert_eq!(run.fell, None);
    // The early touchdowns slow the walk a little: nine steps in the time of ten.
    assert!(run.impacts.len() >= 9, "{:?}", run.impacts);
    let offsets = touchdown_offsets(&run);
    println!("{chattered} ticks chattered; touchdowns at {offsets:?} ticks from the impacts");
    assert!(chattered >= 45, "{chattered}");
    assert!(offsets.iter().all(|o| (-3..=2).contains(o)), "{offsets:?}");
    assert_eq!(run.steps() as usize, run.impacts.len());
}

/// Three ticks of 150 N on the swing foot twice a step, once before the phase gate and once
/// past it with the foot high: no step.
#[test]
fn a_spike_mid_swing_counts_none() {
    let robot = RobotParameters::default();
    let mut spikes = Vec::new();
    let run = run(&robot, TEN_STEPS, false, |k, plant, frame| {
        let since = k - plant.impacts.last().copied().unwrap_or(0);
        if (150..153).contains(&since) || (480..483).contains(&since) {
            frame.contact[plant.stance.other().index()] = FootContact {
                heel: 75.0,
                toe: 75.0,
            };
            spikes.push((k, plant.swing_height()));
        }
        true
    });
    assert_eq!(run.fell, None);
    assert_eq!(run.impacts.len(), 10);
    let offsets = touchdown_offsets(&run);
    assert!(offsets.iter().all(|&o| o == 0), "{offsets:?}");
    let step_time = walking().gait.step_time;
    let past_gate: Vec<(f64, f64)> = spikes
        .iter()
        .map(|&(k, height)| (run.ticks[k].output.diagnostics.tau / step_time, height))
        .filter(|&(phase, _)| phase >= 0.5)
        .collect();
    println!("spikes past the gate at (phase, swing height) {past_gate:.3?}");
    assert!(past_gate.len() >= 10 && past_gate.iter().all(|&(_, h)| h > 0.04));
    for t in &run.ticks {
        assert!(
            t.output
                .diagnostics
                .contact
                .iter()
                .all(|c| c.health == SensorHealth::Healthy)
        );
    }
}

/// Which sensor fault a walk is run with.
fn faulty_walk(leg: Leg, reading: FootContact) -> Run {
    let robot = RobotParameters::default();
    run(&robot, TEN_STEPS, false, |_, _, frame| {
        frame.contact[leg.index()] = reading;
        true
    })
}

/// The sources of the touchdowns: `leg`'s from the kinematics (the first `transfers` of them
/// from the weight transfer), every other one from the contacts.
fn sources(run: &Run, leg: Leg, transfers: usize) {
    let mut seen = 0;
    for k in run.touchdowns() {
        let t = run.ticks[k].output.diagnostics.touchdown.unwrap();
        let expected = if t.leg != leg {
            TouchdownSource::Contact
        } else if seen < transfers {
            seen += 1;
            TouchdownSource::WeightTransfer
        } else {
            TouchdownSource::Kinematic
        };
        assert_eq!(t.source, expected, "tick {k}: {t:?}");
    }
}

/// The left foot's sensor reads nothing. The walk starts on it (with no foot loaded, on
/// `initial_stance`); at the right foot's first landing it has read nothing through a whole
/// stance and is dead; its own landings then come from the kinematics.
#[test]
fn a_dead_sensor_falls_back_to_kinematics() {
    let run = faulty_walk(Leg::Left, FootContact::default());
    assert_eq!(run.fell, None);
    assert_eq!(run.impacts.len(), 10);
    let offsets = touchdown_offsets(&run);
    println!("dead left sensor: touchdowns at {offsets:?} ticks from the impacts");
    assert!(offsets.iter().all(|o| (-2..=2).contains(o)), "{offsets:?}");
    sources(&run, Leg::Left, 0);
    let first = run.touchdowns()[0];
    for (k, t) in run.ticks.iter().enumerate() {
        let health = t.output.diagnostics.contact[Leg::Left.index()].health;
        let expected = if k < first {
            SensorHealth::Healthy
        } else {
            SensorHealth::Dead
        };
        assert_eq!(health, expected, "tick {k}");
    }
}

/// The right foot's sensor is dead from power-on, and the right foot swings first: its
/// first landing is missed by its own sensor and found by the weight transfer (the left
/// foot's sensor unloaded for two ticks), one tick late; at the end of the stance that
/// follows the sensor is found dead, and its landings come from the kinematics.
#[test]
fn a_sensor_dead_from_power_on_misses_one_landing_and_the_weight_transfer_finds_it() {
    let run = faulty_walk(Leg::Right, FootContact::default());
    let offsets = touchdown_offsets(&run);
    println!("dead right sensor: touchdowns at {offsets:?} ticks from the impacts");
    assert_eq!(run.fell, None);
    assert_eq!(run.impacts.len(), 10);
    assert_eq!(offsets[0], 1, "{offsets:?}");
    assert!(offsets.iter().all(|o| (-2..=2).contains(o)), "{offsets:?}");
    sources(&run, Leg::Right, 1);
    let second = run.touchdowns()[1];
    let health = |k: usize| run.ticks[k].output.diagnostics.contact[Leg::Right.index()].health;
    assert_eq!(health(second - 1), SensorHealth::Healthy);
    assert!((second..run.ticks.len()).all(|k| health(k) == SensorHealth::Dead));
}

/// The right foot's sensor reads 100 N whatever happens: loaded in the air, it is stuck
/// once the foot has been above 1 cm for 10 ms, and its landings come from the kinematics.
#[test]
fn a_stuck_sensor_falls_back_to_kinematics() {
    let stuck = FootContact {
        heel: 50.0,
        toe: 50.0,
    };
    let run = faulty_walk(Leg::Right, stuck);
    assert_eq!(run.fell, None);
    assert_eq!(run.impacts.len(), 10);
    let offsets = touchdown_offsets(&run);
    println!("stuck right sensor: touchdowns at {offsets:?} ticks from the impacts");
    assert!(offsets.iter().all(|o| (-2..=2).contains(o)), "{offsets:?}");
    sources(&run, Leg::Right, 0);
    let health: Vec<SensorHealth> = run
        .ticks
        .iter()
        .map(|t| t.output.diagnostics.contact[Leg::Right.index()].health)
        .collect();
    let first_stuck = health
        .iter()
        .position(|h| *h == SensorHealth::Stuck)
        .unwrap();
    assert!(first_stuck < run.impacts[0], "{first_stuck}");
    assert!(
        health[first_stuck..]
            .iter()
            .all(|h| *h == SensorHealth::Stuck)
    );
}

/// A frame with a NaN, one with a count out of range, a repeated one and a missing one are
/// held in turn, each with its reason; the next valid frame recovers and the walk goes on.
#[test]
fn bad_frames_are_held_with_their_reason_and_the_next_valid_frame_recovers() {
    let robot = RobotParameters::default();
    let knee = Motor::RightKnee.index();
    let mut bad_counts = 0;
    let run = run(&robot, 3000, false, |k, _, frame| {
        match k {
            400 => frame.contact[Leg::Left.index()].heel = f64::NAN,
            401 => {
                frame.encoder_counts[knee] += 3000;
                bad_counts = frame.encoder_counts[knee];
            }
            // The frame of tick 399 again.
            402 => frame.sequence = 400,
            403 => return false,
            _ => {}
        }
        true
    });
    assert_eq!(run.fell, None);
    let status = |k: usize| run.ticks[k].output.status;
    let held = run.ticks[399].output.torques;
    assert_eq!(
        status(401).to_string(),
        format!(
            "walking, torques held: frame rejected: right_knee encoder reads {bad_counts}, more \
             than half a revolution from its zero"
        )
    );
    assert_eq!(
        status(400),
        RobotStatus::Held(FrameProblem::Rejected(FrameError::NonFinite {
            field: FrameField::HeelLoad(Leg::Left)
        }))
    );
    assert_eq!(
        status(401),
        RobotStatus::Held(FrameProblem::Rejected(FrameError::CountOutOfRange {
            motor: Motor::RightKnee,
            counts: bad_counts
        }))
    );
    assert_eq!(
        status(402),
        RobotStatus::Held(FrameProblem::Rejected(FrameError::NotNewer {
            sequence: 400,
            last: 400
        }))
    );
    assert_eq!(status(403), RobotStatus::Held(FrameProblem::Missing));
    for k in 400..404 {
        assert_eq!(run.ticks[k].output.torques, held, "tick {k}");
        assert_eq!(run.ticks[k].output.diagnostics.walking(), None);
    }
    assert_eq!(status(404), RobotStatus::Walking(TickStatus::Solved));
    assert_eq!(run.ticks[404].output.diagnostics.ticks_without_frame, 0);
    assert_eq!(run.steps(), 3);
}

/// At a touchdown each motor keeps its torque's meaning: the motor that was the swing hip
/// is the stance hip, and the torque the controller gives the stance hip is that motor's.
#[test]
fn relabelling_at_touchdown_keeps_each_torque_on_its_motor() {
    let robot = RobotParameters::default();
    let run = run(&robot, 2600, false, |_, _, _| true);
    let touchdowns = run.touchdowns();
    assert_eq!(touchdowns.len(), 3);
    for k in touchdowns {
        let (before, after) = (&run.ticks[k - 1].output, &run.ticks[k].output);
        let (old, new) = (before.diagnostics.stance, after.diagnostics.stance);
        assert_eq!(new, old.other());
        for joint in Joint::ALL {
            // The motor of each coordinate before and after.
            let was = Motor::for_coordinate(joint, old);
            let (r0, r1) = (
                before.diagnostics.walking().copied().unwrap(),
                after.diagnostics.walking().copied().unwrap(),
            );
            assert_eq!(before.torques[was.index()], r0.torques[joint as usize]);
            let is = Motor::for_coordinate(joint, new);
            assert_eq!(after.torques[is.index()], r1.torques[joint as usize]);
        }
        let swing_hip = Motor::for_coordinate(Joint::SwingHip, old);
        assert_eq!(swing_hip, Motor::for_coordinate(Joint::StanceHip, new));
        assert_eq!(
            after.torques[swing_hip.index()],
            after.diagnostics.walking().copied().unwrap().torques[Joint::StanceHip as usize]
        );
        // The new stance's torques start at the sample that detects it: τ of the new step.
        assert!(after.diagnostics.walking().copied().unwrap().tau.abs() < 0.01);
        assert!(!after.diagnostics.limits.any());
    }
}

/// A touchdown that is not instantaneous (compliant ground): the landing foot's first
/// sample reads 8 N, under the threshold, the next two 150 N and 250 N; it then bounces,
/// unloading for two ticks and loading again; the foot leaving reads loaded for four ticks. One step each, from the
/// first sample at the threshold, whose torques are the new stance's.
#[test]
fn a_slow_touchdown_with_a_bounce_counts_once_from_its_first_loaded_sample() {
    let robot = RobotParameters::default();
    let run = run(&robot, TEN_STEPS, false, |k, plant, frame| {
        if let Some(&i) = plant.impacts.last() {
            let landing = plant.stance.index();
            let leaving = plant.stance.other().index();
            let half = |load: f64| FootContact {
                heel: load / 2.0,
                toe: load / 2.0,
            };
            match k.checked_sub(i) {
                Some(0) => frame.contact[landing] = half(8.0),
                Some(1) => frame.contact[landing] = half(150.0),
                Some(2) => frame.contact[landing] = half(250.0),
                Some(3 | 4) => frame.contact[landing] = FootContact::default(),
                _ => {}
            }
            if let Some(d) = k.checked_sub(i).filter(|d| *d < 4) {
                frame.contact[leaving] = half([120.0, 80.0, 40.0, 25.0][d]);
            }
        }
        true
    });
    assert_eq!(run.fell, None);
    assert_eq!(run.impacts.len(), 10);
    let offsets = touchdown_offsets(&run);
    assert!(offsets.iter().all(|&o| o == 1), "{offsets:?}");
    for k in run.touchdowns() {
        let out = &run.ticks[k].output;
        let report = out.diagnostics.walking().copied().unwrap();
        assert_eq!(out.status, RobotStatus::Walking(TickStatus::Solved));
        assert_eq!(out.diagnostics.stance, run.ticks[k].stance);
        assert!(report.tau.abs() < 0.01, "{}", report.tau);
        assert_eq!(
            out.torques,
            to_motors(&report.torques.into(), out.diagnostics.stance)
        );
    }
}

/// With the hardware's rates and an IMU: the rates are the plant's, the stance foot's roll
/// stays near zero, and the walk is the same.
#[test]
fn the_loop_walks_on_measured_rates_with_an_imu() {
    let mut robot = RobotParameters::default();
    robot.sensors.rates = RateSource::Measured;
    let run = run(&robot, 4400, true, |_, _, _| true);
    assert_eq!(run.fell, None);
    assert_eq!(run.steps(), 5);
    for t in &run.ticks {
        assert_eq!(t.output.diagnostics.rates, t.rates);
        let roll = t.output.diagnostics.stance_foot_roll.unwrap();
        // The plant's landing foot is flat to 2e-4 rad; the rest is quantisation.
        assert!(roll.abs() < 5e-3, "{roll}");
    }
    assert!(run.ticks.iter().all(|t| !t.output.diagnostics.limits.any()));
}
