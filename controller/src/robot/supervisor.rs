//! The safety supervisor: the state machine that decides whether the walking controller's
//! torques reach the motors, and the torque limits applied to whatever leaves the loop.
//!
//! Owns [`SupervisorState`], the fall and hold checks ([`SafetyCause`]), the watchdog, the
//! damping ramp and [`TorqueLimits`]. Does not own the quantities it checks (the loop
//! computes the torso's pitch, the hip's height and the stance foot's roll from its state
//! estimate) nor the walking torques themselves. The state diagram is in the module
//! documentation of [`super`].

use core::fmt;

use super::contact::ticks;
use super::motors::{MOTORS, MotorTorques};
use crate::ParameterError;
use crate::walking::TickStatus;

/// Why the supervisor stopped the walk.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SafetyCause {
    /// The torso's pitch beyond `pitch_limit`.
    TorsoPitch {
        /// φ_tor, rad (the IMU's, or the joints' with the stance foot flat).
        pitch: f64,
    },
    /// The hip below `min_hip_height` above the stance sole.
    HipHeight {
        /// m.
        height: f64,
    },
    /// The stance foot's estimated roll beyond `roll_limit` (with an IMU only).
    FootRoll {
        /// θ_sf = φ_tor − (θ_sa + θ_sk + θ_sh), rad.
        roll: f64,
    },
    /// The walking controller held its torques or dropped its barriers on this many
    /// consecutive ticks.
    SustainedHold {
        /// Ticks.
        ticks: u32,
    },
    /// No valid sensor frame for this many ticks.
    Watchdog {
        /// Ticks.
        ticks: u32,
    },
}

impl SafetyCause {
    /// A stable name, for logs and tables.
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Self::TorsoPitch { .. } => "torso_pitch",
            Self::HipHeight { .. } => "hip_height",
            Self::FootRoll { .. } => "foot_roll",
            Self::SustainedHold { .. } => "sustained_hold",
            Self::Watchdog { .. } => "watchdog",
        }
    }
}

impl fmt::Display for SafetyCause {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TorsoPitch { pitch } => write!(f, "torso pitch {pitch:.4} rad beyond its limit"),
            Self::HipHeight { height } => write!(f, "hip {height:.4} m above the stance sole"),
            Self::FootRoll { roll } => write!(f, "stance foot rolled {roll:.4} rad"),
            Self::SustainedHold { ticks } => {
                write!(f, "no solved CLF-CBF-QP for {ticks} consecutive ticks")
            }
            Self::Watchdog { ticks } => write!(f, "no valid sensor frame for {ticks} ticks"),
        }
    }
}

/// Where the supervisor is.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum SupervisorState {
    /// No valid frame since set-up or [`super::RobotLoop::reset`]: zero torque.
    #[default]
    Starting,
    /// The walking controller's torques go to the motors.
    Walking,
    /// Both feet down, the standing controller settling into a balanced posture on them (a
    /// stop's landing, or the first frame of a loop commanded to stand). This and the next
    /// two are reached only in a loop built with the feature `standing`
    /// ([`super::modes`]).
    Settling,
    /// Both feet down, holding the balanced posture.
    Standing,
    /// Both feet down, gait initiation: the ready posture, then the trajectory to the
    /// gait's start with the rear foot unloading, then the walk.
    Initiating,
    /// Joint damping u = −K_d q̇, ramped to zero.
    SafeDamping {
        /// Why.
        cause: SafetyCause,
    },
    /// Zero torque until [`super::RobotLoop::reset`].
    MotorsOff {
        /// Why.
        cause: SafetyCause,
    },
}

impl SupervisorState {
    /// A stable name: `starting`, `walking`, `settling`, `standing`, `initiating`,
    /// `safe_damping`, `motors_off`.
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Self::Starting => "starting",
            Self::Walking => "walking",
            Self::Settling => "settling",
            Self::Standing => "standing",
            Self::Initiating => "initiating",
            Self::SafeDamping { .. } => "safe_damping",
            Self::MotorsOff { .. } => "motors_off",
        }
    }
}

/// The supervisor's limits and timings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SupervisorParameters {
    /// |φ_tor| beyond this is a fall, rad.
    pub pitch_limit: f64,
    /// The hip below this above the stance sole is a fall, m.
    pub min_hip_height: f64,
    /// |θ_sf| beyond this is a stance foot tipping over, rad (with an IMU).
    pub roll_limit: f64,
    /// This long, s, of consecutive ticks whose status is
    /// [`TickStatus::Held`] or [`TickStatus::SolvedWithoutBarriers`] stops the walk.
    pub hold_time: f64,
    /// This long, s, without a valid frame turns the motors off.
    pub watchdog_time: f64,
    /// K_d of the damping, per motor, N·m·s/rad.
    pub damping: [f64; MOTORS],
    /// The damping's ramp to zero, s; then the motors are off.
    pub ramp_time: f64,
}

impl SupervisorParameters {
    /// All zero (not valid).
    pub(crate) const UNSET: Self = Self {
        pitch_limit: 0.0,
        min_hip_height: 0.0,
        roll_limit: 0.0,
        hold_time: 0.0,
        watchdog_time: 0.0,
        damping: [0.0; MOTORS],
        ramp_time: 0.0,
    };

    /// Checks every value's range; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require(
            "supervisor.pitch_limit",
            self.pitch_limit,
            self.pitch_limit > 0.0 && self.pitch_limit < core::f64::consts::PI,
            "in (0, π) rad",
        )?;
        ParameterError::require_finite("supervisor.min_hip_height", self.min_hip_height)?;
        ParameterError::require(
            "supervisor.roll_limit",
            self.roll_limit,
            self.roll_limit > 0.0 && self.roll_limit < core::f64::consts::PI,
            "in (0, π) rad",
        )?;
        ParameterError::require_positive("supervisor.hold_time", self.hold_time)?;
        ParameterError::require_positive("supervisor.watchdog_time", self.watchdog_time)?;
        for k in self.damping {
            ParameterError::require_non_negative("supervisor.damping", k)?;
        }
        ParameterError::require_positive("supervisor.ramp_time", self.ramp_time)
    }
}

/// Limits far outside the nominal walk, so that they mark a fall, not a gait: the torso
/// beyond 0.5 rad (the walk's torso stays within 0.14 rad); the hip below 0.65 m above the
/// stance sole (75 % of the default model's 0.864 m leg; the walk's hip stays above
/// 0.83 m); the stance foot rolled 0.2 rad (the sole's edge lifted by 4 cm at the toe).
/// 50 ms of held or barrier-less ticks: the compliant-contact check of SPEC section 8 saw
/// holds of several ticks at each touchdown, and 50 ms of held torque moves the hip about
/// 7 mm at the walk's speed, which the CLFs recover, while a QP that has found no solution
/// for longer no longer describes the robot; 20 ms without a frame (twenty missed frames at
/// 1 kHz is a broken link, not a lost frame). Damping of 2 N·m·s/rad (6 N·m at a falling
/// joint's 3 rad/s), ramped to zero over 1 s.
impl Default for SupervisorParameters {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl SupervisorParameters {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        pitch_limit: 0.5,
        min_hip_height: 0.65,
        roll_limit: 0.2,
        hold_time: 0.05,
        watchdog_time: 0.02,
        damping: [2.0; MOTORS],
        ramp_time: 1.0,
    };
}

/// What the loop measured of the posture this tick, for the fall checks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Posture {
    /// φ_tor, rad.
    pub pitch: f64,
    /// The hip above the stance sole, m.
    pub hip_height: f64,
    /// θ_sf, rad, with an IMU.
    pub roll: Option<f64>,
}

/// The supervisor's state machine and counters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Supervisor {
    parameters: SupervisorParameters,
    hold_ticks: u32,
    watchdog_ticks: u32,
    ramp_ticks: u32,
    state: SupervisorState,
    hold_run: u32,
    without_frame: u32,
    ramp_tick: u32,
}

impl Supervisor {
    /// All zero: the storage of a loop not yet set up.
    pub(crate) const UNSET: Self = Self {
        parameters: SupervisorParameters::UNSET,
        hold_ticks: 0,
        watchdog_ticks: 0,
        ramp_ticks: 0,
        state: SupervisorState::Starting,
        hold_run: 0,
        without_frame: 0,
        ramp_tick: 0,
    };

    /// The supervisor for `parameters` at `rate` ticks per second, starting; validated.
    pub fn new(parameters: &SupervisorParameters, rate: f64) -> Result<Self, ParameterError> {
        parameters.validate()?;
        Ok(Self {
            parameters: *parameters,
            hold_ticks: ticks(parameters.hold_time, rate),
            watchdog_ticks: ticks(parameters.watchdog_time, rate),
            ramp_ticks: ticks(parameters.ramp_time, rate),
            ..Self::UNSET
        })
    }

    /// Where it is.
    #[must_use]
    pub fn state(&self) -> SupervisorState {
        self.state
    }

    /// Consecutive ticks held or without barriers.
    #[must_use]
    pub fn hold_run(&self) -> u32 {
        self.hold_run
    }

    /// Consecutive ticks without a valid frame.
    #[must_use]
    pub fn ticks_without_frame(&self) -> u32 {
        self.without_frame
    }

    /// The hold limit, the watchdog and the ramp, in ticks.
    #[must_use]
    pub fn limits_in_ticks(&self) -> [u32; 3] {
        [self.hold_ticks, self.watchdog_ticks, self.ramp_ticks]
    }

    /// Back to [`SupervisorState::Starting`], counters cleared.
    pub fn reset(&mut self) {
        self.state = SupervisorState::Starting;
        self.hold_run = 0;
        self.without_frame = 0;
        self.ramp_tick = 0;
    }

    /// The first valid frame: walking.
    pub fn start(&mut self) {
        if self.state == SupervisorState::Starting {
            self.state = SupervisorState::Walking;
            self.hold_run = 0;
        }
    }

    /// Whether the robot is under control: walking or in a double-support mode (the states
    /// whose ticks the fall and hold checks judge, and the watchdog guards).
    #[must_use]
    pub fn controlling(&self) -> bool {
        matches!(
            self.state,
            SupervisorState::Walking
                | SupervisorState::Settling
                | SupervisorState::Standing
                | SupervisorState::Initiating
        )
    }

    /// A mode change between the controlling states (a no-op from any other: a fall or the
    /// watchdog has the last word until a reset); a new mode's hold count starts at zero.
    #[cfg(feature = "standing")]
    pub(crate) fn enter(&mut self, state: SupervisorState) {
        if self.controlling() || self.state == SupervisorState::Starting {
            self.state = state;
            self.hold_run = 0;
        }
    }

    /// Counts a tick with (`true`) or without a valid frame; the watchdog turns the motors
    /// off from [`SupervisorState::Walking`] or [`SupervisorState::SafeDamping`] once there
    /// has been none for `watchdog_time`. (It does not run while starting, where the
    /// torques are zero anyway: a loop may wait for its first frame as long as it takes.)
    pub fn frame(&mut self, valid: bool) {
        self.without_frame = if valid {
            0
        } else {
            self.without_frame.saturating_add(1)
        };
        let running =
            self.controlling() || matches!(self.state, SupervisorState::SafeDamping { .. });
        if running && self.without_frame >= self.watchdog_ticks {
            self.state = SupervisorState::MotorsOff {
                cause: SafetyCause::Watchdog {
                    ticks: self.without_frame,
                },
            };
        }
    }

    /// The fall checks on `posture` and the hold count with this tick's controller
    /// `status`; trips to [`SupervisorState::SafeDamping`] (and says why) if one fails.
    /// NaN fails every check.
    pub fn check(&mut self, posture: &Posture, status: &TickStatus) -> Option<SafetyCause> {
        self.check_solved(posture, matches!(status, TickStatus::Solved))
    }

    /// [`Supervisor::check`] with whether this tick's controller `solved` its QP with every
    /// row (a standing tick without its torque bounds counts as solved: the loop's limits
    /// still bound what leaves it).
    pub fn check_solved(&mut self, posture: &Posture, solved: bool) -> Option<SafetyCause> {
        if !self.controlling() {
            return None;
        }
        self.hold_run = if solved {
            0
        } else {
            self.hold_run.saturating_add(1)
        };
        let p = &self.parameters;
        // Each written as the test that passes, so that NaN fails it.
        let upright = posture.pitch.abs() <= p.pitch_limit;
        let hip_up = posture.hip_height >= p.min_hip_height;
        let foot_flat = |roll: &f64| roll.abs() <= p.roll_limit;
        let cause = if !upright {
            Some(SafetyCause::TorsoPitch {
                pitch: posture.pitch,
            })
        } else if !hip_up {
            Some(SafetyCause::HipHeight {
                height: posture.hip_height,
            })
        } else if let Some(roll) = posture.roll.filter(|r| !foot_flat(r)) {
            Some(SafetyCause::FootRoll { roll })
        } else if self.hold_run >= self.hold_ticks {
            Some(SafetyCause::SustainedHold {
                ticks: self.hold_run,
            })
        } else {
            None
        };
        if let Some(cause) = cause {
            self.state = SupervisorState::SafeDamping { cause };
            self.ramp_tick = 0;
        }
        cause
    }

    /// In [`SupervisorState::SafeDamping`], this tick's damping torques −K_d q̇ scaled by
    /// the ramp (1 on its first tick, falling by 1/`ramp_ticks` a tick); at the ramp's end
    /// the motors are off and this is `None`, as in every other state.
    pub fn damping(&mut self, rates: &MotorTorques) -> Option<MotorTorques> {
        let SupervisorState::SafeDamping { cause } = self.state else {
            return None;
        };
        if self.ramp_tick >= self.ramp_ticks {
            self.state = SupervisorState::MotorsOff { cause };
            return None;
        }
        let scale = 1.0 - f64::from(self.ramp_tick) / f64::from(self.ramp_ticks);
        self.ramp_tick += 1;
        let mut u = [0.0; MOTORS];
        for ((u, k), rate) in u.iter_mut().zip(&self.parameters.damping).zip(rates) {
            *u = -k * rate * scale;
        }
        Some(u)
    }
}

/// Bounds on every torque that leaves the loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorqueLimits {
    /// |u| ≤ this, per motor, N·m.
    pub max_torque: [f64; MOTORS],
    /// |Δu| ≤ this × the tick's period, per motor, N·m/s.
    pub max_rate: [f64; MOTORS],
}

impl TorqueLimits {
    /// All zero (not valid).
    pub(crate) const UNSET: Self = Self {
        max_torque: [0.0; MOTORS],
        max_rate: [0.0; MOTORS],
    };

    /// Both positive (infinity allowed: no bound).
    pub fn validate(&self) -> Result<(), ParameterError> {
        for u in self.max_torque {
            ParameterError::require("limits.max_torque", u, u > 0.0, "> 0 (∞: none)")?;
        }
        for r in self.max_rate {
            ParameterError::require("limits.max_rate", r, r > 0.0, "> 0 (∞: none)")?;
        }
        Ok(())
    }

    /// `wanted` clamped to ±`max_torque`, then moved from `last` (the previous tick's output)
    /// by at most `max_rate` × `period`; a torque that is not finite is replaced by `last`.
    /// Since `last` is within the bound, so is the result.
    #[must_use]
    pub fn apply(
        &self,
        wanted: &MotorTorques,
        last: &MotorTorques,
        period: f64,
    ) -> (MotorTorques, LimitActivity) {
        let mut out = [0.0; MOTORS];
        let mut activity = LimitActivity::NONE;
        for (i, ((((out, wanted), last), max), rate)) in out
            .iter_mut()
            .zip(wanted)
            .zip(last)
            .zip(&self.max_torque)
            .zip(&self.max_rate)
            .enumerate()
        {
            let bit = 1u8 << i;
            let target = if wanted.is_finite() { *wanted } else { *last };
            // max/min, not `clamp`, which panics on an inverted or NaN range.
            let saturated = target.max(-max).min(*max);
            if saturated != target {
                activity.saturated |= bit;
            }
            let step = rate * period;
            let moved = saturated.max(last - step).min(last + step);
            if moved != saturated {
                activity.rate_limited |= bit;
            }
            // `last` may be a non-finite torque only if set so by hand; never pass it on.
            *out = if moved.is_finite() { moved } else { 0.0 };
        }
        (out, activity)
    }
}

/// 71.5 N·m, the stand-in's larger published bound (its controllers use 30 N·m, which the
/// nominal walk reaches: it peaks at about 31 N·m at an impact); 50 000 N·m/s, 50 N·m a tick
/// at 1 kHz (the nominal walk's torques move by under 0.1 N·m a tick between impacts and
/// jump by about 35 N·m at an impact, which the loop must pass in one tick).
impl Default for TorqueLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl TorqueLimits {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        max_torque: [71.5; MOTORS],
        max_rate: [50_000.0; MOTORS],
    };
}

/// Which motors a limit acted on this tick: bit i for [`super::motors::Motor::ALL`]`[i]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LimitActivity {
    /// Clamped to ±`max_torque`.
    pub saturated: u8,
    /// Slowed to `max_rate`.
    pub rate_limited: u8,
}

impl LimitActivity {
    /// No limit acted.
    pub const NONE: Self = Self {
        saturated: 0,
        rate_limited: 0,
    };

    /// Whether any limit acted.
    #[must_use]
    pub const fn any(&self) -> bool {
        self.saturated != 0 || self.rate_limited != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::walking::Fault;

    fn walking() -> Supervisor {
        let mut s = Supervisor::new(&SupervisorParameters::default(), 1000.0).unwrap();
        s.start();
        s
    }

    const UPRIGHT: Posture = Posture {
        pitch: 0.05,
        hip_height: 0.84,
        roll: Some(0.0),
    };

    #[test]
    fn each_fall_check_trips_to_damping_with_its_cause() {
        for (posture, name) in [
            (
                Posture {
                    pitch: -0.6,
                    ..UPRIGHT
                },
                "torso_pitch",
            ),
            (
                Posture {
                    pitch: f64::NAN,
                    ..UPRIGHT
                },
                "torso_pitch",
            ),
            (
                Posture {
                    hip_height: 0.6,
                    ..UPRIGHT
                },
                "hip_height",
            ),
            (
                Posture {
                    roll: Some(0.25),
                    ..UPRIGHT
                },
                "foot_roll",
            ),
        ] {
            let mut s = walking();
            let cause = s.check(&posture, &TickStatus::Solved).unwrap();
            assert_eq!(cause.name(), name);
            match s.state() {
                SupervisorState::SafeDamping { cause } => assert_eq!(cause.name(), name),
                other => panic!("{other:?}"),
            }
        }
        let mut s = walking();
        let no_imu = Posture {
            roll: None,
            ..UPRIGHT
        };
        assert_eq!(s.check(&no_imu, &TickStatus::Solved), None);
    }

    #[test]
    fn fifty_held_ticks_in_a_row_trip_and_a_solved_tick_resets_the_count() {
        let mut s = walking();
        let held = TickStatus::Held(Fault::NonFiniteState);
        for _ in 0..49 {
            assert_eq!(s.check(&UPRIGHT, &held), None);
        }
        assert_eq!(s.check(&UPRIGHT, &TickStatus::Solved), None);
        for _ in 0..49 {
            let fallback = TickStatus::SolvedWithoutBarriers(qp_lite::Status::MaxIterations);
            assert_eq!(s.check(&UPRIGHT, &fallback), None);
        }
        assert_eq!(
            s.check(&UPRIGHT, &held),
            Some(SafetyCause::SustainedHold { ticks: 50 })
        );
    }

    #[test]
    fn damping_ramps_linearly_to_zero_then_the_motors_are_off() {
        let mut s = walking();
        let cause = s
            .check(
                &Posture {
                    pitch: 1.0,
                    ..UPRIGHT
                },
                &TickStatus::Solved,
            )
            .unwrap();
        let rates = [1.0, -2.0, 0.5, 0.0, 3.0, -1.0];
        for k in 0..1000 {
            let u = s.damping(&rates).unwrap();
            let scale = 1.0 - f64::from(k) / 1000.0;
            assert!((u[1] - 4.0 * scale).abs() < 1e-12 && (u[4] + 6.0 * scale).abs() < 1e-12);
        }
        assert_eq!(s.damping(&rates), None);
        assert_eq!(s.state(), SupervisorState::MotorsOff { cause });
        // Off stays off: nothing trips or damps.
        assert_eq!(s.check(&UPRIGHT, &TickStatus::Solved), None);
        assert_eq!(s.damping(&rates), None);
        s.reset();
        assert_eq!(s.state(), SupervisorState::Starting);
    }

    #[test]
    fn the_watchdog_turns_the_motors_off_after_twenty_ticks_without_a_frame() {
        let mut s = Supervisor::new(&SupervisorParameters::default(), 1000.0).unwrap();
        for _ in 0..100 {
            s.frame(false);
        }
        assert_eq!(s.state(), SupervisorState::Starting, "not while starting");
        s.frame(true);
        s.start();
        for _ in 0..19 {
            s.frame(false);
        }
        s.frame(true);
        for _ in 0..19 {
            s.frame(false);
        }
        assert_eq!(s.state(), SupervisorState::Walking);
        s.frame(false);
        assert_eq!(
            s.state(),
            SupervisorState::MotorsOff {
                cause: SafetyCause::Watchdog { ticks: 20 }
            }
        );
    }

    #[test]
    fn limits_saturate_then_slow_and_report_which_motor() {
        let limits = TorqueLimits {
            max_torque: [10.0; MOTORS],
            max_rate: [1000.0; MOTORS],
        };
        let last = [0.0, 9.5, -3.0, 0.0, 0.0, 0.0];
        let wanted = [0.5, 40.0, -3.2, -0.99, f64::NAN, 0.0];
        let (out, activity) = limits.apply(&wanted, &last, 1e-3);
        assert_eq!(out, [0.5, 10.0, -3.2, -0.99, 0.0, 0.0]);
        assert_eq!(activity.saturated, 0b10);
        assert_eq!(activity.rate_limited, 0);
        let (out, activity) = limits.apply(&[5.0, -10.0, 0.0, 0.0, 0.0, 0.0], &out, 1e-3);
        assert_eq!(out, [1.5, 9.0, -2.2, 0.0, 0.0, 0.0]);
        assert_eq!(activity.rate_limited, 0b111);
        assert!(activity.any());
    }

    #[test]
    fn impossible_parameters_are_rejected_by_name() {
        let rejected = |change: fn(&mut SupervisorParameters)| {
            let mut p = SupervisorParameters::default();
            change(&mut p);
            p.validate().unwrap_err().name
        };
        assert_eq!(rejected(|p| p.pitch_limit = 4.0), "supervisor.pitch_limit");
        assert_eq!(rejected(|p| p.damping[3] = -1.0), "supervisor.damping");
        assert_eq!(
            rejected(|p| p.watchdog_time = 0.0),
            "supervisor.watchdog_time"
        );
        let limits = |rate: f64| TorqueLimits {
            max_rate: [rate; MOTORS],
            ..TorqueLimits::default()
        };
        assert_eq!(
            limits(f64::NAN).validate().unwrap_err().name,
            "limits.max_rate"
        );
        assert!(limits(f64::INFINITY).validate().is_ok());
    }
}
