//! The fixed test sequence of link events that the golden run, the on-target measurements and
//! the HIL test all use, computed the same way on the MCU and the host.
//!
//! Owns the sequence's definition only. Its frames are a robot walking the firmware's gait
//! exactly: at phase τ the joints are those whose outputs are on the gait
//! (y = C q = [δp_hip(q₀) + v_hip τ; y_d(τ)], solved for the six joints with the stance foot
//! flat at the origin; at τ = 0 that is the gait's initial condition q₀), read through the
//! firmware's encoders (4096 counts per revolution), the stance foot loaded with 138 N under
//! heel and toe, the swing foot unloaded. A step lasts [`FRAMES_PER_STEP`] frames, sampled
//! at the step time over that (8.5 ms of sensor time apart), so a short sequence walks whole
//! steps; rates are left to the loop's estimator. At the first frame of each new step the
//! robot stands on both feet, its configuration in the old stance's labelling the gait's
//! pre-impact one (the swing sole flat on the ground): the landing foot's rising load is the
//! touchdown.
//!
//! On top of that walk, one of each of the link's and the loop's exceptional events, in the
//! first [`GOLDEN_EVENTS`]:
//!
//! | event | what | the loop |
//! |---|---|---|
//! | 0 | the first frame | starts the walk: stance left, q⁺, rates on the gait |
//! | [`COUNT_GLITCH`] | the left knee's encoder a revolution off | rejects the frame, holds; the next frame walks on |
//! | [`NON_FINITE`] | the swing foot's toe load NaN | rejects the frame, holds; the next frame walks on |
//! | [`CORRUPTED`] | a frame with one bit flipped after its CRC | the wire rejects it; the loop ticks without a frame |
//! | 100 | both feet loaded | a touchdown (contact): the impact map, step 1 on the right leg |
//! | [`FALL`] | an IMU reading with the torso pitched 0.6 rad | safe damping (torso pitch) |
//! | [`SILENCE`] | 21 deadlines without a frame | damping goes on, then motors off (watchdog) at the 20th, still off at the 21st |
//! | [`RESET`] | the reset command | back to starting |
//! | [`RESTART`] on | the walk again from its first frame | starts again; a touchdown every [`FRAMES_PER_STEP`] |

use controller::biped::{BipedModel, JOINTS, WalkingOutputs, index, output};
use controller::nalgebra::{SMatrix, SVector};
use controller::robot::{
    FootContact, Imu, Leg, MOTORS, Motor, SensorConfig, SensorFrame, to_motors,
};
use controller::walking::Gait;
use controller::walking::initial::initial_condition;

use crate::Configuration;
use crate::protocol::{Command, HEADER_LEN, MAX_RAW, WireFrame, cobs_decode, cobs_encode, encode};

/// Frames per step of the walk.
pub const FRAMES_PER_STEP: u32 = 100;
/// Events of the golden run (the measurement runs on past them, walking).
pub const GOLDEN_EVENTS: u32 = 200;
/// The event whose left-knee count is a revolution off.
pub const COUNT_GLITCH: u32 = 40;
/// The event whose right toe load (the swing foot's, on the first step) is NaN.
pub const NON_FINITE: u32 = 55;
/// The event sent corrupted.
pub const CORRUPTED: u32 = 70;
/// The event with the IMU reading of a falling torso.
pub const FALL: u32 = 130;
/// The events at which no frame comes.
pub const SILENCE: core::ops::RangeInclusive<u32> = 140..=160;
/// The event that is the reset command.
pub const RESET: u32 = 161;
/// The event from which the walk starts again.
pub const RESTART: u32 = 162;
/// Load under a loaded foot's heel and under its toe, N: half each of the default robot's
/// weight, about 276 N.
const LOAD: f64 = 138.0;
/// The falling torso's pitch, rad (the supervisor's limit is 0.5).
const FALL_PITCH: f64 = 0.6;

/// What happens on the link at one event of the sequence.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
    /// This frame is sent.
    Frame(SensorFrame),
    /// This frame is sent with one payload bit flipped after its CRC was computed.
    Corrupted(SensorFrame),
    /// Nothing arrives before the deadline.
    Missing,
    /// The reset command is sent.
    Reset,
}

impl Event {
    /// The bytes the plant sends for this event with header sequence `sequence` (none for
    /// [`Event::Missing`]).
    #[must_use]
    pub fn wire(&self, sequence: u32) -> Option<WireFrame> {
        match self {
            Self::Frame(frame) => Some(encode(sequence, frame)),
            Self::Corrupted(frame) => Some(corrupted(&encode(sequence, frame))),
            Self::Missing => None,
            Self::Reset => Some(encode(sequence, &Command::Reset)),
        }
    }
}

/// `frame` with one bit of its payload flipped and COBS-encoded again, so that only the
/// CRC can tell (empty, the idle line, if `frame` is not a frame).
#[must_use]
pub fn corrupted(frame: &WireFrame) -> WireFrame {
    let mut raw = [0u8; MAX_RAW];
    let body = frame.split_last().map_or(&[][..], |(_, body)| body);
    let mut out = WireFrame::new();
    let Some(n) = cobs_decode(body, &mut raw) else {
        return out;
    };
    if let Some(byte) = raw.get_mut(HEADER_LEN + 12) {
        *byte ^= 0x08;
    }
    if !cobs_encode(raw.get(..n).unwrap_or(&[]), &mut out) || out.push(0).is_err() {
        out.clear();
    }
    out
}

/// The sequence for the firmware's configuration ([`Configuration::firmware`]).
#[derive(Clone, Debug)]
pub struct Sequence {
    /// The joints for outputs y: (C on the joints)⁻¹.
    joints_of_outputs: SMatrix<f64, JOINTS, JOINTS>,
    /// δp_hip(q₀).
    start_hip: f64,
    gait: Gait,
    sensors: SensorConfig,
    /// Sensor time between frames, s.
    frame_time: f64,
    first_stance: Leg,
}

impl Sequence {
    /// Builds it (solving the gait's initial condition); `None` if the configuration has no
    /// initial condition or its outputs cannot be inverted. Out of line, so that the solve's
    /// temporaries are on the stack only while it runs, not under the caller's frame for
    /// the rest of the run (the measurement binary's stack figures).
    #[must_use]
    #[inline(never)]
    pub fn new() -> Option<Self> {
        let config = Configuration::firmware();
        let model = BipedModel::new(config.model).ok()?;
        let gait = config.walking.gait;
        let outputs = WalkingOutputs::new(&model);
        let start = initial_condition(&model, &gait).ok()?;
        let joints_of_outputs = outputs
            .matrix()
            .fixed_view::<JOINTS, JOINTS>(0, index::JOINT_START)
            .into_owned()
            .try_inverse()?;
        Some(Self {
            joints_of_outputs,
            start_hip: outputs.values(&start.q)[output::HIP_POSITION],
            gait,
            sensors: config.robot.sensors,
            frame_time: gait.step_time / f64::from(FRAMES_PER_STEP),
            first_stance: config.robot.touchdown.initial_stance,
        })
    }

    /// Event `k`.
    #[must_use]
    pub fn event(&self, k: u32) -> Event {
        if SILENCE.contains(&k) {
            return Event::Missing;
        }
        if k == RESET {
            return Event::Reset;
        }
        let mut frame = self.frame(k);
        match k {
            COUNT_GLITCH => {
                let knee = Motor::LeftKnee.index();
                if let (Some(c), Some(n)) = (
                    frame.encoder_counts.get_mut(knee),
                    self.sensors.counts_per_revolution.get(knee),
                ) {
                    *c = c.saturating_add_unsigned(*n);
                }
                Event::Frame(frame)
            }
            NON_FINITE => {
                if let Some(foot) = frame.contact.get_mut(Leg::Right.index()) {
                    foot.toe = f64::NAN;
                }
                Event::Frame(frame)
            }
            CORRUPTED => Event::Corrupted(frame),
            FALL => {
                frame.imu = Some(Imu {
                    pitch: FALL_PITCH,
                    pitch_rate: 0.0,
                });
                Event::Frame(frame)
            }
            _ => Event::Frame(frame),
        }
    }

    /// The walk's frame at event `k`, whatever the event is (the walk starts again at
    /// [`RESTART`]).
    #[must_use]
    pub fn frame(&self, k: u32) -> SensorFrame {
        let walked = if k >= RESTART { k - RESTART } else { k };
        self.walk(walked, k)
    }

    /// Frame `j` of the walk, sent as event `k` (its sequence number k + 1, its time
    /// k × the frame time).
    fn walk(&self, j: u32, k: u32) -> SensorFrame {
        let step = j / FRAMES_PER_STEP;
        let phase = j % FRAMES_PER_STEP;
        let stance = if step.is_multiple_of(2) {
            self.first_stance
        } else {
            self.first_stance.other()
        };
        let tau = f64::from(phase) * self.frame_time;
        let desired = self.gait.desired(tau);
        let mut y = SVector::<f64, JOINTS>::zeros();
        y[output::HIP_POSITION] = self.start_hip + self.gait.v_hip * tau;
        for (row, value) in output::RELATIVE_DEGREE_TWO.zip(desired.value) {
            y[row] = value;
        }
        let joints: [f64; JOINTS] = (self.joints_of_outputs * y).into();
        let angles = to_motors(&joints, stance);
        let mut encoder_counts = [0; MOTORS];
        for ((c, motor), angle) in encoder_counts.iter_mut().zip(Motor::ALL).zip(angles) {
            *c = self.sensors.counts(motor, angle);
        }
        let loaded = FootContact {
            heel: LOAD,
            toe: LOAD,
        };
        let landing = phase == 0 && step > 0;
        let contact = Leg::ALL.map(|leg| {
            if leg == stance || landing {
                loaded
            } else {
                FootContact::default()
            }
        });
        SensorFrame {
            sequence: k.wrapping_add(1),
            time: f64::from(k) * self.frame_time,
            encoder_counts,
            joint_rates: None,
            contact,
            imu: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::{
        Answer, ControlStatus, Decoder, Event as Wire, FrameCheck, LoopStatus, Rejection, Reply,
    };
    use crate::{NoProbe, RobotLoop, Server};
    use controller::robot::{SafetyCause, SupervisorState, TouchdownSource};

    /// The replies to the first `n` events, through the server as the firmware runs it.
    fn replies(n: u32) -> std::vec::Vec<Reply> {
        let sequence = Sequence::new().unwrap();
        let mut robot = std::boxed::Box::new(RobotLoop::UNSET);
        Configuration::firmware().set_up(&mut robot).unwrap();
        let mut server = Server::new();
        let mut decoder = Decoder::<Reply>::new();
        let mut out = std::vec::Vec::new();
        for k in 0..n {
            let frame = match sequence.event(k).wire(k + 1) {
                Some(bytes) => bytes
                    .iter()
                    .find_map(|&b| server.on_byte(b, &mut *robot, &mut NoProbe))
                    .unwrap(),
                None => server.on_missing(&mut *robot, &mut NoProbe),
            };
            let reply = frame.iter().find_map(|&b| match decoder.push(b) {
                Some(Wire::Accepted { payload, .. }) => Some(payload),
                _ => None,
            });
            out.push(reply.unwrap());
        }
        out
    }

    #[test]
    fn the_sequence_walks_and_meets_each_exceptional_event_once() {
        let r = replies(400);
        let at = |k: u32| &r[k as usize];
        let walking_solved = |k: u32| {
            at(k).output.status == LoopStatus::Walking
                && at(k).output.walking.tick == ControlStatus::Solved
        };
        // The walk itself: every tick solves its QP.
        for k in (0..COUNT_GLITCH)
            .chain(COUNT_GLITCH + 1..NON_FINITE)
            .chain(NON_FINITE + 1..CORRUPTED)
            .chain(CORRUPTED + 1..FALL)
        {
            assert!(walking_solved(k), "event {k}: {:?}", at(k).output);
        }
        for k in RESTART..400 {
            assert!(walking_solved(k), "event {k}: {:?}", at(k).output);
        }
        // The glitch and the NaN load: rejected by the loop, the last torques held; the next
        // frame walks on (the loop above).
        for (k, check) in [
            (COUNT_GLITCH, FrameCheck::CountOutOfRange),
            (NON_FINITE, FrameCheck::NonFinite),
        ] {
            let held = at(k);
            assert_eq!(held.answers, Answer::Frame, "event {k}");
            assert_eq!(held.output.status, LoopStatus::Held, "event {k}");
            assert_eq!(held.output.robot.frame, check, "event {k}");
            assert_eq!(held.output.torques, at(k - 1).output.torques, "event {k}");
        }
        // The corrupted frame: rejected by the wire, the loop ticked without it.
        let lost = at(CORRUPTED);
        assert_eq!(
            (lost.answers, lost.last_rejection, lost.rejected),
            (Answer::Rejected, Some(Rejection::Crc), 1)
        );
        assert_eq!(lost.output.robot.frame, FrameCheck::Missing);
        assert_eq!(
            lost.echo, CORRUPTED,
            "the last accepted frame's sequence number"
        );
        // Touchdowns: at 100 (contact), and every step of the walk after the restart.
        let touchdowns: std::vec::Vec<u32> = (0..400)
            .filter(|&k| at(k).output.robot.touchdown.is_some())
            .collect();
        assert_eq!(touchdowns, [100, RESTART + 100, RESTART + 200]);
        assert_eq!(
            at(100).output.robot.touchdown,
            Some(TouchdownSource::Contact)
        );
        assert_eq!(
            (at(99).output.robot.step, at(100).output.robot.step),
            (0, 1)
        );
        assert_eq!(at(100).output.robot.stance, Leg::Right);
        // The fall: safe damping, then the watchdog's motors off at the 20th silent deadline.
        let pitch = SupervisorState::SafeDamping {
            cause: SafetyCause::TorsoPitch { pitch: FALL_PITCH },
        };
        assert_eq!(at(FALL).output.status, LoopStatus::SafeDamping);
        assert_eq!(at(FALL).output.robot.supervisor, pitch);
        for k in SILENCE {
            assert_eq!(at(k).answers, Answer::Missing);
        }
        // The 20th deadline (watchdog_time 20 ms at 1 kHz) turns the motors off; the 21st
        // finds them off.
        let twentieth = SILENCE.start() + 19;
        assert_eq!(at(twentieth - 1).output.robot.supervisor, pitch);
        let off = at(twentieth);
        assert_eq!(off.output.status, LoopStatus::MotorsOff);
        assert_eq!(
            off.output.robot.supervisor,
            SupervisorState::MotorsOff {
                cause: SafetyCause::Watchdog { ticks: 20 }
            }
        );
        assert_eq!(off.output.torques, [0.0; MOTORS]);
        assert!(at(*SILENCE.end()).output.bits_eq(&off.output));
        // The reset, and the walk again.
        assert_eq!(at(RESET).answers, Answer::Command);
        assert!(
            at(RESET).output.bits_eq(&off.output),
            "the command in force"
        );
        assert_eq!(
            at(RESTART).output.robot.supervisor,
            SupervisorState::Walking
        );
        assert_eq!(at(RESTART).output.robot.step, 0);
        assert_eq!(r.last().unwrap().rejected, 1);
    }
}
