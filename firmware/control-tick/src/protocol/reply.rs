//! What the MCU's frames carry: the [`Reply`] to every frame, and its parts: the tick's
//! [`TickOutput`] (motor torques, [`LoopStatus`], the walking controller's [`Diagnostics`],
//! the robot loop's [`LoopDiagnostics`]), what the reply [`Answer`]s, and the tick's
//! [`TickCost`]; each with its wire codes and its field order.
//!
//! Owns: every field of the reply, its order on the wire, its length and the codes of its
//! enumerated fields. Does not own: how a robot loop's output becomes these fields (the
//! crate's `robot` module), the bytes' encoding (`bytes`) or the frame around them
//! (`frame`).

use controller::robot::Leg;
use controller::robot::{
    LimitActivity, MOTORS, SafetyCause, SensorHealth, SupervisorState, TouchdownSource,
};
use controller::walking::Part;

use super::bytes::{Reader, Writer};
use super::frame::Rejection;
use super::payload::Payload;

/// The robot loop's status for the tick (the variant of `controller::robot::RobotStatus`;
/// what it carries is in the diagnostics: the controller's tick status in
/// [`Diagnostics::tick`], the frame's problem in [`LoopDiagnostics::frame`], the safety cause
/// in [`LoopDiagnostics::supervisor`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum LoopStatus {
    /// The loop is not set up: zero torque.
    NotSetUp = 0,
    /// No valid frame since set-up or reset: zero torque.
    Waiting = 1,
    /// The walking controller ran ([`Diagnostics::tick`] says how).
    Walking = 2,
    /// Walking, without a frame to act on ([`LoopDiagnostics::frame`] says why): the last
    /// torques held.
    Held = 3,
    /// Safe damping ([`LoopDiagnostics::supervisor`] says why).
    SafeDamping = 4,
    /// Motors off until a reset ([`LoopDiagnostics::supervisor`] says why).
    MotorsOff = 5,
    /// Both feet down, the standing controller ran ([`LoopDiagnostics::supervisor`] says
    /// in which mode; a loop built with the feature `standing`).
    Standing = 6,
}

impl LoopStatus {
    /// The status for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::NotSetUp),
            1 => Some(Self::Waiting),
            2 => Some(Self::Walking),
            3 => Some(Self::Held),
            4 => Some(Self::SafeDamping),
            5 => Some(Self::MotorsOff),
            6 => Some(Self::Standing),
            _ => None,
        }
    }
}

/// What the walking controller made of the tick (`controller::walking::TickStatus`, by
/// kind), as the reply reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum ControlStatus {
    /// Torques from a solved QP.
    Solved = 0,
    /// The QP did not solve; the torques are the QP's without the barriers.
    Fallback = 1,
    /// The state was not finite; the last torques, held.
    InvalidState = 2,
    /// The controller could compute no torques (neither its QP nor its fallback solved, or
    /// it was not set up); the last ones, held.
    Held = 3,
    /// The state was outside the model's domain (swing sole in the ground, a knee past its
    /// range) or its step latch was not this step's; the last torques, held.
    OutsideDomain = 4,
    /// The QP asked the ground for a wrench it cannot give (too little normal force, past
    /// the friction cone, the centre of pressure off the sole); the last torques, held.
    UngroundedWrench = 5,
    /// The walking controller did not run this tick (the loop held, damped, waited or was
    /// off).
    NotRun = 255,
}

impl ControlStatus {
    /// The status for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Solved),
            1 => Some(Self::Fallback),
            2 => Some(Self::InvalidState),
            3 => Some(Self::Held),
            4 => Some(Self::OutsideDomain),
            5 => Some(Self::UngroundedWrench),
            255 => Some(Self::NotRun),
            _ => None,
        }
    }
}

/// The QP's outcome as a wire code: qp-lite's [`Status`](qp_lite::Status) without its facts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum QpStatus {
    /// Solved.
    Solved = 0,
    /// Infeasible.
    Infeasible = 1,
    /// The iteration cap was reached.
    MaxIterations = 2,
    /// Not strictly convex on the equalities' null space.
    NotStrictlyConvex = 3,
    /// Round-off broke an invariant.
    NumericalError = 4,
    /// NaN/Inf or asymmetric data.
    InvalidInput = 5,
    /// No QP was solved this tick.
    NotRun = 255,
}

impl QpStatus {
    /// The status for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Solved),
            1 => Some(Self::Infeasible),
            2 => Some(Self::MaxIterations),
            3 => Some(Self::NotStrictlyConvex),
            4 => Some(Self::NumericalError),
            5 => Some(Self::InvalidInput),
            255 => Some(Self::NotRun),
            _ => None,
        }
    }
}

impl From<qp_lite::Status> for QpStatus {
    fn from(status: qp_lite::Status) -> Self {
        match status {
            qp_lite::Status::Solved => Self::Solved,
            qp_lite::Status::Infeasible(_) => Self::Infeasible,
            qp_lite::Status::MaxIterations => Self::MaxIterations,
            qp_lite::Status::NotStrictlyConvex { .. } => Self::NotStrictlyConvex,
            qp_lite::Status::NumericalError(_) => Self::NumericalError,
            // InvalidInput and any status qp-lite adds later.
            _ => Self::InvalidInput,
        }
    }
}

/// The walking controller's part of the tick's diagnostics. This struct, its `write` and its
/// `read` are the one place its fields are defined: add a field in all three and
/// [`Diagnostics::LEN`].
///
/// `tick` u8, `wrench` 3 × f64, `barriers` 5 × f64, `clf_relaxations` 3 × f64,
/// `qp_iterations` u32, `qp_status` u8: 94 bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diagnostics {
    /// What the controller made of the tick ([`ControlStatus::NotRun`] if it did not run).
    pub tick: ControlStatus,
    /// Contact wrench on the stance foot (F^fx, F^fz, F^my), N and N·m (NaN when no QP was
    /// solved).
    pub wrench: [f64; 3],
    /// The five barriers' margins h − k (CBF1 … CBF5; negative: outside the safe set).
    pub barriers: [f64; 5],
    /// The three CLF relaxations δ (NaN when no QP was solved).
    pub clf_relaxations: [f64; 3],
    /// Active-set changes of the QP solves.
    pub qp_iterations: u32,
    /// The QP's outcome.
    pub qp_status: QpStatus,
}

impl Diagnostics {
    /// Length of the diagnostics on the wire.
    pub const LEN: usize = 1 + 8 * (3 + 5 + 3) + 4 + 1;

    /// The controller did not run: NaN values, QP not run.
    #[must_use]
    pub const fn not_run() -> Self {
        Self {
            tick: ControlStatus::NotRun,
            wrench: [f64::NAN; 3],
            barriers: [f64::NAN; 5],
            clf_relaxations: [f64::NAN; 3],
            qp_iterations: 0,
            qp_status: QpStatus::NotRun,
        }
    }

    fn write(&self, w: &mut Writer<'_>) {
        w.u8(self.tick as u8);
        w.f64s(&self.wrench);
        w.f64s(&self.barriers);
        w.f64s(&self.clf_relaxations);
        w.u32(self.qp_iterations);
        w.u8(self.qp_status as u8);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        let tick = ControlStatus::from_code(r.u8());
        let wrench = r.f64s();
        let barriers = r.f64s();
        let clf_relaxations = r.f64s();
        let qp_iterations = r.u32();
        let qp_status = QpStatus::from_code(r.u8());
        Some(Self {
            tick: tick?,
            wrench,
            barriers,
            clf_relaxations,
            qp_iterations,
            qp_status: qp_status?,
        })
    }
}

/// Why the tick had no frame to act on (`controller::robot::FrameProblem`, by kind).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum FrameCheck {
    /// The tick had a valid frame.
    Accepted = 0,
    /// None arrived (or the one that did was rejected by the wire).
    Missing = 1,
    /// A reading was NaN or infinite.
    NonFinite = 2,
    /// An encoder read more than half a revolution from its zero.
    CountOutOfRange = 3,
    /// Measured rates were expected and the frame had none.
    MissingRates = 4,
    /// The frame's sequence number was not newer than the last accepted one's.
    NotNewer = 5,
    /// The frame's time was not later than the last accepted one's.
    TimeNotLater = 6,
}

impl FrameCheck {
    /// The check for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Accepted),
            1 => Some(Self::Missing),
            2 => Some(Self::NonFinite),
            3 => Some(Self::CountOutOfRange),
            4 => Some(Self::MissingRates),
            5 => Some(Self::NotNewer),
            6 => Some(Self::TimeNotLater),
            _ => None,
        }
    }
}

/// One foot's contact as the loop judged it this tick.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FootState {
    /// Whether it read loaded (after the hysteresis).
    pub loaded: bool,
    /// Its sensor's health.
    pub health: SensorHealth,
}

impl FootState {
    /// Bit 0 loaded, bits 1–2 the health (0 healthy, 1 stuck, 2 dead), bit 3 zero.
    const fn nibble(self) -> u8 {
        let health = match self.health {
            SensorHealth::Healthy => 0,
            SensorHealth::Stuck => 1,
            SensorHealth::Dead => 2,
        };
        (self.loaded as u8) | (health << 1)
    }

    const fn from_nibble(bits: u8) -> Option<Self> {
        let health = match (bits >> 1) & 0b111 {
            0 => SensorHealth::Healthy,
            1 => SensorHealth::Stuck,
            2 => SensorHealth::Dead,
            _ => return None,
        };
        Some(Self {
            loaded: bits & 1 != 0,
            health,
        })
    }
}

/// The robot loop's part of the tick's diagnostics. This struct, its `write` and its `read`
/// are the one place its fields are defined.
///
/// | bytes | field |
/// |---|---|
/// | 1 | `stance`: 0 left, 1 right |
/// | 4 | `step`, u32 |
/// | 8 | `tau`, s |
/// | 1 + 1 + 8 | `supervisor`: state (0 starting, 1 walking, 2 safe damping, 3 motors off, 4 settling, 5 standing, 6 initiating: the last three only a loop with the feature `standing` reaches), cause (0 none, 1 torso pitch, 2 hip height, 3 foot roll, 4 sustained hold, 5 watchdog), the cause's value (rad, m, rad, ticks, ticks; +0.0 with no cause) |
/// | 1 | `frame`: [`FrameCheck`] |
/// | 1 | `touchdown`: 0 none, 1 contact, 2 kinematic, 3 weight transfer |
/// | 1 | `feet`: left in bits 0–3, right in bits 4–7 ([`FootState`]: bit 0 loaded, bits 1–2 health) |
/// | 2 | `limits`: saturated motors, rate-limited motors (bit i for motor i, bits 6–7 zero) |
/// | 48 | `rates`, 6 × f64, rad/s, per motor: estimated (or measured) |
///
/// 76 bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopDiagnostics {
    /// The stance leg after the tick.
    pub stance: Leg,
    /// Steps completed since the walk started.
    pub step: u32,
    /// τ of the step, s (NaN when the controller did not run).
    pub tau: f64,
    /// The supervisor's state after the tick, with its cause's facts.
    pub supervisor: SupervisorState,
    /// Why the tick had no frame to act on, if it had none.
    pub frame: FrameCheck,
    /// The touchdown detected on this tick, and how (the landing leg is the new `stance`).
    pub touchdown: Option<TouchdownSource>,
    /// Each foot's contact (left, right).
    pub feet: [FootState; 2],
    /// Which limits acted on which motors.
    pub limits: LimitActivity,
    /// The joint rates, rad/s, per motor.
    pub rates: [f64; MOTORS],
}

const MOTOR_BITS: u8 = (1 << MOTORS) - 1;

impl LoopDiagnostics {
    /// Length on the wire.
    pub const LEN: usize = 1 + 4 + 8 + (1 + 1 + 8) + 1 + 1 + 1 + 2 + 8 * MOTORS;

    /// A loop that has not run: the left leg, step 0, starting, no frame.
    #[must_use]
    pub const fn not_run() -> Self {
        Self {
            stance: Leg::Left,
            step: 0,
            tau: f64::NAN,
            supervisor: SupervisorState::Starting,
            frame: FrameCheck::Missing,
            touchdown: None,
            feet: [FootState {
                loaded: false,
                health: SensorHealth::Healthy,
            }; 2],
            limits: LimitActivity::NONE,
            rates: [0.0; MOTORS],
        }
    }

    /// The supervisor's state as its wire code: 0 starting, 1 walking, 2 safe damping, 3
    /// motors off, 4 settling, 5 standing, 6 initiating.
    #[must_use]
    pub const fn supervisor_code(&self) -> u8 {
        match self.supervisor {
            SupervisorState::Starting => 0,
            SupervisorState::Walking => 1,
            SupervisorState::SafeDamping { .. } => 2,
            SupervisorState::MotorsOff { .. } => 3,
            SupervisorState::Settling => 4,
            SupervisorState::Standing => 5,
            SupervisorState::Initiating => 6,
        }
    }

    /// The touchdown as its wire code: 0 none, 1 contact, 2 kinematic, 3 weight transfer.
    #[must_use]
    pub const fn touchdown_code(&self) -> u8 {
        match self.touchdown {
            None => 0,
            Some(TouchdownSource::Contact) => 1,
            Some(TouchdownSource::Kinematic) => 2,
            Some(TouchdownSource::WeightTransfer) => 3,
        }
    }

    fn write(&self, w: &mut Writer<'_>) {
        w.u8(self.stance as u8);
        w.u32(self.step);
        w.f64(self.tau);
        let cause = match self.supervisor {
            SupervisorState::SafeDamping { cause } | SupervisorState::MotorsOff { cause } => {
                Some(cause)
            }
            _ => None,
        };
        let (code, value) = match cause {
            None => (0, 0.0),
            Some(SafetyCause::TorsoPitch { pitch }) => (1, pitch),
            Some(SafetyCause::HipHeight { height }) => (2, height),
            Some(SafetyCause::FootRoll { roll }) => (3, roll),
            Some(SafetyCause::SustainedHold { ticks }) => (4, f64::from(ticks)),
            Some(SafetyCause::Watchdog { ticks }) => (5, f64::from(ticks)),
            // A cause the supervisor adds later, before it has a code here: a reply no
            // receiver accepts (both ends compile this file, so the code comes with it).
            Some(_) => (0xFF, f64::NAN),
        };
        w.u8(self.supervisor_code());
        w.u8(code);
        w.f64(value);
        w.u8(self.frame as u8);
        w.u8(self.touchdown_code());
        let [left, right] = self.feet;
        w.u8(left.nibble() | (right.nibble() << 4));
        w.u8(self.limits.saturated);
        w.u8(self.limits.rate_limited);
        w.f64s(&self.rates);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        let stance = r.u8();
        let step = r.u32();
        let tau = r.f64();
        let (state, code, value) = (r.u8(), r.u8(), r.f64());
        let frame = r.u8();
        let touchdown = r.u8();
        let feet = r.u8();
        let (saturated, rate_limited) = (r.u8(), r.u8());
        let rates = r.f64s();
        let stance = match stance {
            0 => Leg::Left,
            1 => Leg::Right,
            _ => return None,
        };
        // A count of ticks is an exact u32 (f64::from(u32) is exact and never −0.0).
        let ticks = || {
            let t = value as u32;
            (f64::from(t).to_bits() == value.to_bits()).then_some(t)
        };
        let cause = match code {
            0 if value.to_bits() == 0 => None,
            1 => Some(SafetyCause::TorsoPitch { pitch: value }),
            2 => Some(SafetyCause::HipHeight { height: value }),
            3 => Some(SafetyCause::FootRoll { roll: value }),
            4 => Some(SafetyCause::SustainedHold { ticks: ticks()? }),
            5 => Some(SafetyCause::Watchdog { ticks: ticks()? }),
            _ => return None,
        };
        let supervisor = match (state, cause) {
            (0, None) => SupervisorState::Starting,
            (1, None) => SupervisorState::Walking,
            (2, Some(cause)) => SupervisorState::SafeDamping { cause },
            (3, Some(cause)) => SupervisorState::MotorsOff { cause },
            (4, None) => SupervisorState::Settling,
            (5, None) => SupervisorState::Standing,
            (6, None) => SupervisorState::Initiating,
            _ => return None,
        };
        let touchdown = match touchdown {
            0 => None,
            1 => Some(TouchdownSource::Contact),
            2 => Some(TouchdownSource::Kinematic),
            3 => Some(TouchdownSource::WeightTransfer),
            _ => return None,
        };
        if saturated & !MOTOR_BITS != 0 || rate_limited & !MOTOR_BITS != 0 {
            return None;
        }
        Some(Self {
            stance,
            step,
            tau,
            supervisor,
            frame: FrameCheck::from_code(frame)?,
            touchdown,
            feet: [
                FootState::from_nibble(feet & 0x0F)?,
                FootState::from_nibble(feet >> 4)?,
            ],
            limits: LimitActivity {
                saturated,
                rate_limited,
            },
            rates,
        })
    }
}

/// One tick of the robot loop, as the reply carries it: what the motors get, the loop's
/// status and both diagnostics. The part of a reply that the host compares with its own loop
/// bit for bit ([`TickOutput::bits_eq`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TickOutput {
    /// The motor torques, N·m, in the motors' order (`controller::robot::Motor::ALL`).
    pub torques: [f64; MOTORS],
    /// The loop's status.
    pub status: LoopStatus,
    /// The walking controller's diagnostics.
    pub walking: Diagnostics,
    /// The robot loop's.
    pub robot: LoopDiagnostics,
}

impl TickOutput {
    /// Length on the wire: torques, status, the two diagnostics.
    pub const LEN: usize = 8 * MOTORS + 1 + Diagnostics::LEN + LoopDiagnostics::LEN;

    /// Nothing computed yet: zero torque, the loop not set up.
    #[must_use]
    pub const fn not_run() -> Self {
        Self {
            torques: [0.0; MOTORS],
            status: LoopStatus::NotSetUp,
            walking: Diagnostics::not_run(),
            robot: LoopDiagnostics::not_run(),
        }
    }

    fn write(&self, w: &mut Writer<'_>) {
        w.f64s(&self.torques);
        w.u8(self.status as u8);
        self.walking.write(w);
        self.robot.write(w);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        let torques = r.f64s();
        let status = LoopStatus::from_code(r.u8());
        let walking = Diagnostics::read(r);
        let robot = LoopDiagnostics::read(r);
        Some(Self {
            torques,
            status: status?,
            walking: walking?,
            robot: robot?,
        })
    }

    /// The wire bytes of this output.
    #[must_use]
    pub fn to_bytes(&self) -> [u8; Self::LEN] {
        let mut bytes = [0u8; Self::LEN];
        self.write(&mut Writer::new(&mut bytes));
        bytes
    }

    /// Whether `self` and `other` are the same on the wire: every torque and diagnostic bit
    /// for bit (NaNs with their payloads, −0.0 apart from +0.0), every code the same.
    #[must_use]
    pub fn bits_eq(&self, other: &Self) -> bool {
        self.to_bytes() == other.to_bytes()
    }
}

/// What a reply answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum Answer {
    /// An accepted sensor frame: the output is the tick on it.
    Frame = 0,
    /// A frame the wire rejected ([`Reply::last_rejection`] says why): nothing in it was
    /// acted on, and the output is the loop's tick without a frame (the watchdog counts it).
    Rejected = 1,
    /// An accepted command: it was carried out; the output is the last tick's, unchanged (the
    /// command in force until the next tick).
    Command = 2,
    /// No frame before the deadline: the output is the loop's tick without a frame.
    Missing = 3,
    /// An accepted command the loop cannot carry out (to stand, without the standing
    /// controller): nothing changed; the output is the last tick's.
    Refused = 4,
}

impl Answer {
    /// The answer for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Frame),
            1 => Some(Self::Rejected),
            2 => Some(Self::Command),
            3 => Some(Self::Missing),
            4 => Some(Self::Refused),
            _ => None,
        }
    }
}

/// What the tick a reply answers cost on the MCU, part by part, as the firmware's SysTick
/// probe counted it. This struct, its `write` and its `read` are the one place its layout is
/// defined.
///
/// Counts are SysTick counts of the core clock: cycles on silicon; under QEMU's
/// `-icount shift=0` on mps2-an500, where SysTick counts at 25 MHz of virtual time and each
/// instruction takes 1 ns, one count is 40 instructions. All zero when the image does not
/// measure, and in the reply to a command (no tick ran).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TickCost {
    /// Counts per [`Part`], indexed by `part as usize` (the order of [`Part::ALL`]).
    pub counts: [u32; Part::COUNT],
}

impl TickCost {
    /// Number of parts: [`Part::COUNT`].
    pub const PART_COUNT: usize = Part::COUNT;
    /// The parts' names in wire order, [`Part::name`] of each of [`Part::ALL`] (for reports
    /// that index by position).
    pub const PARTS: [&'static str; Part::COUNT] = {
        let mut names = [""; Part::COUNT];
        let mut i = 0;
        while i < Part::COUNT {
            names[i] = Part::ALL[i].name();
            i += 1;
        }
        names
    };
    /// Length on the wire.
    pub const LEN: usize = 4 * Part::COUNT;
    /// Nothing measured.
    pub const NONE: Self = Self {
        counts: [0; Part::COUNT],
    };

    /// The whole tick: every part's counts, summed.
    #[must_use]
    pub fn total(&self) -> u64 {
        self.counts.iter().map(|&c| u64::from(c)).sum()
    }

    fn write(&self, w: &mut Writer<'_>) {
        for &c in &self.counts {
            w.u32(c);
        }
    }

    fn read(r: &mut Reader<'_>) -> Self {
        Self {
            counts: core::array::from_fn(|_| r.u32()),
        }
    }
}

/// MCU → host: the answer to one received frame, or to a deadline without one.
///
/// | bytes | field |
/// |---|---|
/// | 4 | `echo`, u32 |
/// | 1 | `answers`: [`Answer`] |
/// | 219 | `output`: torques 6 × f64, [`LoopStatus`] u8, [`Diagnostics`] 94, [`LoopDiagnostics`] 76 |
/// | 4 | `rejected`, u32 |
/// | 1 | `last_rejection`: 0 none, else [`Rejection`]'s code |
/// | 32 | `cost`: [`TickCost`], 8 × u32 |
///
/// 261 bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reply {
    /// Sequence number of the last frame the MCU accepted (the one this reply answers, for
    /// [`Answer::Frame`] and [`Answer::Command`]); 0 before any.
    pub echo: u32,
    /// What this reply answers.
    pub answers: Answer,
    /// The tick's output (for [`Answer::Command`], the last tick's).
    pub output: TickOutput,
    /// Frames the MCU has rejected since it started.
    pub rejected: u32,
    /// Why the most recent rejected frame was rejected (`None` if none was).
    pub last_rejection: Option<Rejection>,
    /// What the tick cost on the MCU ([`TickCost::NONE`] for a command, or an image that
    /// does not measure).
    pub cost: TickCost,
}

impl Payload for Reply {
    const KIND: u8 = 0x52;
    const LEN: usize = 4 + 1 + TickOutput::LEN + 4 + 1 + TickCost::LEN;

    fn write(&self, w: &mut Writer<'_>) {
        w.u32(self.echo);
        w.u8(self.answers as u8);
        self.output.write(w);
        w.u32(self.rejected);
        w.u8(self.last_rejection.map_or(0, |r| r as u8));
        self.cost.write(w);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        let echo = r.u32();
        let answers = Answer::from_code(r.u8());
        let output = TickOutput::read(r);
        let rejected = r.u32();
        let last_rejection = match r.u8() {
            0 => None,
            code => Some(Rejection::from_code(code)?),
        };
        let cost = TickCost::read(r);
        Some(Self {
            echo,
            answers: answers?,
            output: output?,
            rejected,
            last_rejection,
            cost,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::samples::{payload_bytes, reply};
    use super::*;

    #[test]
    fn payloads_write_and_read_exactly_their_length() {
        assert_eq!(Diagnostics::LEN, 94);
        assert_eq!(LoopDiagnostics::LEN, 76);
        assert_eq!(TickOutput::LEN, 219);
        assert_eq!(Reply::LEN, 261);
        assert_eq!(payload_bytes(&reply()).len(), Reply::LEN);
        let mut buf = [0u8; 256];
        let mut w = Writer::new(&mut buf);
        Diagnostics::not_run().write(&mut w);
        assert_eq!(w.len(), Diagnostics::LEN);
        let mut w = Writer::new(&mut buf);
        LoopDiagnostics::not_run().write(&mut w);
        assert_eq!(w.len(), LoopDiagnostics::LEN);
        let bytes = payload_bytes(&reply());
        let mut r = Reader::new(&bytes);
        assert_eq!(Reply::read(&mut r), Some(reply()));
        assert_eq!(r.position(), Reply::LEN);
    }

    #[test]
    fn the_reply_is_in_the_documented_order() {
        let reply = reply();
        let b = payload_bytes(&reply);
        assert_eq!(&b[0..4], &reply.echo.to_le_bytes());
        assert_eq!(b[4], reply.answers as u8);
        assert_eq!(&b[5..13], &reply.output.torques[0].to_le_bytes());
        assert_eq!(b[53], reply.output.status as u8);
        assert_eq!(b[54], reply.output.walking.tick as u8);
        let loop_at = 54 + Diagnostics::LEN;
        assert_eq!(b[loop_at], reply.output.robot.stance as u8);
        assert_eq!(
            &b[loop_at + 1..loop_at + 5],
            &reply.output.robot.step.to_le_bytes()
        );
        let rates_at = loop_at + LoopDiagnostics::LEN - 48;
        assert_eq!(
            &b[rates_at..rates_at + 8],
            &reply.output.robot.rates[0].to_le_bytes()
        );
        let after = 5 + TickOutput::LEN;
        assert_eq!(&b[after..after + 4], &reply.rejected.to_le_bytes());
        assert_eq!(b[after + 4], Rejection::OutOfOrder as u8);
        assert_eq!(
            &b[after + 5..after + 9],
            &reply.cost.counts[0].to_le_bytes()
        );
    }

    /// The reply's output with `robot` as its loop diagnostics, written and read back.
    fn round_trip(robot: LoopDiagnostics) -> Option<LoopDiagnostics> {
        let mut buf = [0u8; LoopDiagnostics::LEN];
        robot.write(&mut Writer::new(&mut buf));
        LoopDiagnostics::read(&mut Reader::new(&buf))
    }

    #[test]
    fn every_supervisor_state_and_cause_round_trips_with_its_facts() {
        let causes = [
            SafetyCause::TorsoPitch { pitch: -0.61 },
            SafetyCause::HipHeight { height: 0.5 },
            SafetyCause::FootRoll { roll: 0.3 },
            SafetyCause::SustainedHold { ticks: 50 },
            SafetyCause::Watchdog { ticks: u32::MAX },
        ];
        let mut states = std::vec![
            SupervisorState::Starting,
            SupervisorState::Walking,
            SupervisorState::Settling,
            SupervisorState::Standing,
            SupervisorState::Initiating,
        ];
        for cause in causes {
            states.push(SupervisorState::SafeDamping { cause });
            states.push(SupervisorState::MotorsOff { cause });
        }
        for supervisor in states {
            let d = LoopDiagnostics {
                supervisor,
                ..reply().output.robot
            };
            assert_eq!(round_trip(d), Some(d), "{supervisor:?}");
        }
    }

    #[test]
    fn every_touchdown_foot_and_frame_code_round_trips() {
        let sources = [
            None,
            Some(TouchdownSource::Contact),
            Some(TouchdownSource::Kinematic),
            Some(TouchdownSource::WeightTransfer),
        ];
        let healths = [
            SensorHealth::Healthy,
            SensorHealth::Stuck,
            SensorHealth::Dead,
        ];
        for (i, touchdown) in sources.into_iter().enumerate() {
            for (j, health) in healths.into_iter().enumerate() {
                for code in 0..=6 {
                    let d = LoopDiagnostics {
                        touchdown,
                        stance: Leg::ALL[(i + j) % 2],
                        feet: [
                            FootState {
                                loaded: code % 2 == 0,
                                health,
                            },
                            FootState {
                                loaded: code % 3 == 0,
                                health: healths[(j + 1) % 3],
                            },
                        ],
                        frame: FrameCheck::from_code(code).unwrap(),
                        ..reply().output.robot
                    };
                    assert_eq!(round_trip(d), Some(d));
                }
            }
        }
        assert_eq!(FrameCheck::from_code(7), None);
    }

    #[test]
    fn unknown_codes_and_inconsistent_supervisor_bytes_are_refused() {
        let good = reply().output.robot;
        let mut buf = [0u8; LoopDiagnostics::LEN];
        good.write(&mut Writer::new(&mut buf));
        let refused = |at: usize, byte: u8| {
            let mut bad = buf;
            bad[at] = byte;
            LoopDiagnostics::read(&mut Reader::new(&bad)).is_none()
        };
        assert!(refused(0, 2), "a third leg");
        // Supervisor bytes start at 13: state, cause, value.
        assert!(refused(13, 4), "an unknown state");
        assert!(refused(14, 6), "an unknown cause");
        assert!(refused(14, 0), "safe damping without a cause");
        assert!(refused(23, 7), "an unknown frame check");
        assert!(refused(24, 4), "an unknown touchdown source");
        assert!(refused(25, 0b0110), "a fourth health");
        assert!(refused(25, 0b1000), "a reserved foot bit");
        assert!(refused(26, 0x40), "a seventh motor saturated");
        assert!(refused(27, 0x80), "an eighth motor rate-limited");
        // Walking with a cause, or a tick count that is not a whole number.
        let walking = LoopDiagnostics {
            supervisor: SupervisorState::Walking,
            ..good
        };
        let mut w = [0u8; LoopDiagnostics::LEN];
        walking.write(&mut Writer::new(&mut w));
        let mut bad = w;
        bad[14] = 1;
        assert_eq!(LoopDiagnostics::read(&mut Reader::new(&bad)), None);
        let mut bad = w;
        bad[15..23].copy_from_slice(&1.0f64.to_le_bytes());
        assert_eq!(LoopDiagnostics::read(&mut Reader::new(&bad)), None);
        let hold = LoopDiagnostics {
            supervisor: SupervisorState::MotorsOff {
                cause: SafetyCause::SustainedHold { ticks: 3 },
            },
            ..good
        };
        hold.write(&mut Writer::new(&mut w));
        let mut bad = w;
        bad[15..23].copy_from_slice(&3.5f64.to_le_bytes());
        assert_eq!(LoopDiagnostics::read(&mut Reader::new(&bad)), None);
        bad[15..23].copy_from_slice(&(-0.0f64).to_le_bytes());
        assert_eq!(LoopDiagnostics::read(&mut Reader::new(&bad)), None);
    }

    #[test]
    fn every_status_answer_and_control_code_has_its_own_code() {
        let statuses = [
            LoopStatus::NotSetUp,
            LoopStatus::Waiting,
            LoopStatus::Walking,
            LoopStatus::Held,
            LoopStatus::SafeDamping,
            LoopStatus::MotorsOff,
            LoopStatus::Standing,
        ];
        for (code, status) in statuses.into_iter().enumerate() {
            assert_eq!(LoopStatus::from_code(code as u8), Some(status));
            assert_eq!(status as usize, code);
        }
        assert_eq!(LoopStatus::from_code(7), None);
        let answers = [
            Answer::Frame,
            Answer::Rejected,
            Answer::Command,
            Answer::Missing,
            Answer::Refused,
        ];
        for (code, answer) in answers.into_iter().enumerate() {
            assert_eq!(Answer::from_code(code as u8), Some(answer));
        }
        assert_eq!(Answer::from_code(5), None);
        let controls = [
            ControlStatus::Solved,
            ControlStatus::Fallback,
            ControlStatus::InvalidState,
            ControlStatus::Held,
            ControlStatus::OutsideDomain,
            ControlStatus::UngroundedWrench,
        ];
        for (code, status) in controls.into_iter().enumerate() {
            assert_eq!(status as usize, code);
            assert_eq!(ControlStatus::from_code(code as u8), Some(status));
        }
        assert_eq!(ControlStatus::from_code(6), None);
        assert_eq!(ControlStatus::from_code(255), Some(ControlStatus::NotRun));
    }

    #[test]
    fn bits_eq_tells_apart_what_equality_cannot() {
        let a = reply().output;
        assert!(a.bits_eq(&a));
        let mut b = a;
        b.walking.wrench[0] = -0.0;
        let mut c = a;
        c.walking.wrench[0] = 0.0;
        assert_eq!(b, c, "PartialEq says −0.0 = +0.0");
        assert!(!b.bits_eq(&c));
        let mut nan = a;
        nan.robot.tau = f64::NAN;
        assert_ne!(nan, nan, "PartialEq says NaN ≠ NaN");
        assert!(nan.bits_eq(&nan));
        let mut other_nan = nan;
        other_nan.robot.tau = f64::from_bits(f64::NAN.to_bits() | 1);
        assert!(!nan.bits_eq(&other_nan));
    }
}
