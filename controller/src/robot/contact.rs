//! Touchdown detection and the contact sensors' health.
//!
//! Owns each foot's loaded/unloaded state (the hysteresis of [`ContactSensing`]), each
//! sensor's [`SensorHealth`], and the decision, once per tick, whether the swing foot has
//! landed and how that was seen ([`TouchdownSource`]). Does not own what a touchdown does
//! (the relabelling, q⁺, the odometry and the impact map are the loop's, in
//! [`super::RobotLoop`]), nor the kinematics it is told (the swing sole's height and rate
//! and the phase come from the loop's state estimate).
//!
//! # Rules
//!
//! | rule | what it rejects |
//! |---|---|
//! | a touchdown is a rising edge of the swing foot's "loaded" | a foot that stays loaded counts once |
//! | only past the phase gate: τ ≥ `phase_gate` × the nominal step time | the old stance foot's chatter as it unloads, a bounce of the landing foot, a spike mid-swing |
//! | only with the swing sole within ±`landing_tolerance` of the stance sole | a spike while the foot is in the air |
//! | **stuck**: loaded while the swing sole is above `stuck_clearance` for `stuck_time` | a sensor that reads loaded in the air; it is healthy again once it reads unloaded |
//! | **resting**: past the gate, the swing sole no more than `level_tolerance` above the stance sole's level and still (within `rest_band` for `rest_time`) | — |
//! | a resting foot has landed: if it reads loaded, its edge came before the gate (a touchdown, late); if not, its sensor is **dead** | a landing the gate hid |
//! | **dead** also: unloaded through its whole last stance | a sensor that never reads a load; it is healthy again once it reads one |
//! | **weight transfer**: past the gate, the stance foot's sensor (healthy, and loaded earlier in the stance) reads unloaded for two ticks with the swing sole between −`landing_tolerance` and `level_tolerance` of the stance level: a touchdown, whatever the swing foot's sensor says | a swing sensor that misses the landing (dead from power-on) |
//! | an unhealthy sensor's touchdown is kinematic: past the gate, the swing sole crossing the stance sole's level within the coming period (height + rate × period ≤ 0, not rising), or resting | — |
//!
//! After a touchdown the landing foot is the stance foot and its contact edges no longer
//! count; the new swing foot's (the old stance foot, unloading) do not until the gate. So a
//! contact that chatters at landing counts one step and a spike mid-swing counts none.
//!
//! # Limitations
//!
//! - The kinematic fallback sees only the stance sole's level: on a step down it declares
//!   the touchdown as the swing sole passes that level, early by the time the foot takes
//!   to descend the step (about 100 ms per cm at the nominal landing speed, 0.1 m/s); on a
//!   step up the foot stops above that level, and the fallback fires only once it rests
//!   (within `level_tolerance` of the level, `rest_time` late) or the stance foot unloads:
//!   on a step higher than `level_tolerance` only the weight transfer can find it, and
//!   without it the phase runs out of the controller's range, the controller holds and the
//!   supervisor stops the walk.
//! - A landing before the gate (a very short step) is counted once the foot rests past
//!   the gate (`rest_time` late) if it stands within `level_tolerance` of the level; on a
//!   higher step it is not, and its sensor, reading loaded there, looks stuck once the sole
//!   is above `stuck_clearance`.
//! - A sensor dead from power-on on the first swing foot misses that foot's first landing:
//!   the touchdown comes from the weight transfer, two ticks after the stance foot's
//!   sensor unloads (or, with a stance foot that stays loaded, from the rest, `rest_time`
//!   late); the sensor is found dead at the end of the stance that follows.
//! - The kinematics carry the encoders' quantisation (a count of each joint moves the
//!   swing sole by up to about a millimetre): a kinematic touchdown at the crossing is
//!   early or late by that error over the landing speed, about 10 ms per millimetre. It is
//!   declared on the tick whose period the crossing falls in, so up to a period before the
//!   impact, where a contact sees it up to a period after.

use super::motors::Leg;
use super::sensors::{ContactSensing, FootContact};
use crate::ParameterError;

/// A contact sensor's health, as the loop judges it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SensorHealth {
    /// Believed: its rising edges are touchdowns.
    #[default]
    Healthy,
    /// Read loaded while its foot was clearly in the air.
    Stuck,
    /// Read no load through a whole stance, or while its foot rested on the ground.
    Dead,
}

impl SensorHealth {
    /// A stable name: `healthy`, `stuck`, `dead`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Healthy => "healthy",
            Self::Stuck => "stuck",
            Self::Dead => "dead",
        }
    }
}

/// How a touchdown was seen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TouchdownSource {
    /// The swing foot's contact sensing: a rising edge of "loaded".
    Contact,
    /// The kinematics: an unhealthy sensor's fallback, or a resting foot whose sensor
    /// read nothing (found dead).
    Kinematic,
    /// The stance foot's sensor unloaded for two ticks with the swing sole at the stance
    /// level: the weight went to the swing foot, whatever its own sensor says.
    WeightTransfer,
}

/// A touchdown, as detected on one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Touchdown {
    /// The landing leg (the new stance leg).
    pub leg: Leg,
    /// How it was seen.
    pub source: TouchdownSource,
    /// The swing sole's height above the stance sole at detection, m: the landing's
    /// measured ground height relative to the previous stance.
    pub height: f64,
}

/// The step logic's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TouchdownParameters {
    /// The phase gate: touchdowns count only once τ reaches this fraction of the gait's
    /// nominal step time. In (0, 3) (3: the controller's phase range).
    pub phase_gate: f64,
    /// The ground's unknown steps: a contact edge counts only with the swing sole within
    /// this of the stance sole's level, m.
    pub landing_tolerance: f64,
    /// A foot reading loaded with its sole this far above the stance sole is in the air,
    /// m.
    pub stuck_clearance: f64,
    /// For this long, s, before its sensor counts as stuck.
    pub stuck_time: f64,
    /// A swing sole still at most this far above the stance sole's level is resting on
    /// it, m (the kinematics' error there: a few encoder counts).
    pub level_tolerance: f64,
    /// Still: within this band, m, …
    pub rest_band: f64,
    /// … for this long, s.
    pub rest_time: f64,
    /// The stance leg at the first frame when not exactly one foot reads loaded.
    pub initial_stance: Leg,
    /// At a touchdown the new stance foot's pitch θ_sf is the landing foot's, as the
    /// kinematics measure it (the model's impact map leaves the foot at the pitch it
    /// landed with, and the odometry carries it as it carries the landing ankle's height);
    /// false: the stance foot is taken flat. The swing sole's height over the ground, and
    /// so a told actuation delay's touchdown prediction, is off by about the pitch times
    /// the step's length when the pitch is not carried (0.9 mrad after nine steps of the
    /// told one-tick delay's walk: 0.1 mm, a period of descent).
    #[cfg(feature = "told-delay")]
    pub carry_pitch: bool,
}

impl TouchdownParameters {
    /// All zero (not valid).
    pub(crate) const UNSET: Self = Self {
        phase_gate: 0.0,
        landing_tolerance: 0.0,
        stuck_clearance: 0.0,
        stuck_time: 0.0,
        level_tolerance: 0.0,
        rest_band: 0.0,
        rest_time: 0.0,
        initial_stance: Leg::Left,
        #[cfg(feature = "told-delay")]
        carry_pitch: false,
    };

    /// Checks every value's range; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require(
            "touchdown.phase_gate",
            self.phase_gate,
            self.phase_gate > 0.0 && self.phase_gate < crate::walking::PHASE_RANGE[1],
            "in (0, 3) nominal steps",
        )?;
        ParameterError::require_positive("touchdown.landing_tolerance", self.landing_tolerance)?;
        ParameterError::require_positive("touchdown.stuck_clearance", self.stuck_clearance)?;
        ParameterError::require_non_negative("touchdown.stuck_time", self.stuck_time)?;
        ParameterError::require_non_negative("touchdown.level_tolerance", self.level_tolerance)?;
        ParameterError::require_positive("touchdown.rest_band", self.rest_band)?;
        ParameterError::require_positive("touchdown.rest_time", self.rest_time)
    }
}

/// Half the nominal step; 4 cm of unseen ground either way (twice the controller's domain's
/// 2 cm of swing sole below the stance sole, so every landing the controller can walk onto
/// is seen); a foot 1 cm up is in the air (the nominal swing clears 9 cm), and 10 ms of load
/// there is a stuck sensor, not a brush; resting within 5 mm of the level (a few counts of
/// each encoder) and within 1 mm for 30 ms (under 0.033 m/s, a third of the nominal
/// landing speed of 0.1 m/s, so a foot still descending a step down is not resting); the
/// left leg first.
impl Default for TouchdownParameters {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl TouchdownParameters {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        phase_gate: 0.5,
        landing_tolerance: 0.04,
        stuck_clearance: 0.01,
        stuck_time: 0.01,
        level_tolerance: 5e-3,
        rest_band: 1e-3,
        rest_time: 0.03,
        initial_stance: Leg::Left,
        #[cfg(feature = "told-delay")]
        carry_pitch: false,
    };
}

/// What the step logic knows of the swing foot on this tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingFoot {
    /// τ over the nominal step time.
    pub phase: f64,
    /// The swing sole's height above the stance sole, m.
    pub height: f64,
    /// Its rate, m/s.
    pub rate: f64,
}

/// One foot's contact on one tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootReading {
    /// Whether it reads loaded (after the hysteresis).
    pub loaded: bool,
    /// Heel plus toe: N for load cells, closed switches for switches.
    pub load: f64,
    /// Its sensor's health.
    pub health: SensorHealth,
}

/// Both feet's contact state and the touchdown decision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactMonitor {
    parameters: TouchdownParameters,
    sensing: ContactSensing,
    stuck_ticks: u32,
    rest_ticks: u32,
    /// s.
    period: f64,
    loaded: [bool; 2],
    load: [f64; 2],
    health: [SensorHealth; 2],
    /// Whether the stance foot has read loaded in its present stance.
    loaded_in_stance: [bool; 2],
    stuck_run: [u32; 2],
    rest_run: u32,
    rest_anchor: f64,
    /// Consecutive ticks the stance foot has read unloaded.
    unloaded_run: u32,
}

/// Ticks of an unloaded stance foot that make a weight transfer: two, so that one sample
/// of a load cell's glitch (or of a contact chattering at landing) is not one.
const UNLOADED_TICKS: u32 = 2;

impl ContactMonitor {
    /// All zero: the storage of a loop not yet set up.
    pub(crate) const UNSET: Self = Self {
        parameters: TouchdownParameters::UNSET,
        sensing: ContactSensing::ZERO,
        stuck_ticks: 0,
        rest_ticks: 0,
        period: 0.0,
        loaded: [false; 2],
        load: [0.0; 2],
        health: [SensorHealth::Healthy; 2],
        loaded_in_stance: [false; 2],
        stuck_run: [0; 2],
        rest_run: 0,
        rest_anchor: 0.0,
        unloaded_run: 0,
    };

    /// The monitor for `parameters` and `sensing` at `rate` ticks per second (times become
    /// whole ticks, at least one), validated.
    pub fn new(
        parameters: &TouchdownParameters,
        sensing: ContactSensing,
        rate: f64,
    ) -> Result<Self, ParameterError> {
        parameters.validate()?;
        Ok(Self {
            parameters: *parameters,
            sensing,
            stuck_ticks: ticks(parameters.stuck_time, rate),
            rest_ticks: ticks(parameters.rest_time, rate),
            period: 1.0 / rate,
            ..Self::UNSET
        })
    }

    /// The first frame of a walk: both sensors healthy, the stance leg the one foot that
    /// reads loaded if exactly one does, else `initial_stance`.
    pub fn start(&mut self, contact: &[FootContact; 2]) -> Leg {
        self.restart(contact);
        match self.loaded {
            [true, false] => Leg::Left,
            [false, true] => Leg::Right,
            _ => self.parameters.initial_stance,
        }
    }

    /// Both feet's readings taken afresh, both sensors healthy, every count cleared: a
    /// walk's first frame, and each tick with both feet down (standing, where no touchdown
    /// is looked for; the walk that follows starts from the last).
    pub fn restart(&mut self, contact: &[FootContact; 2]) {
        for leg in Leg::ALL {
            let i = leg.index();
            self.loaded[i] = self.sensing.loaded(&contact[i], false);
            self.load[i] = contact[i].heel + contact[i].toe;
        }
        self.health = [SensorHealth::Healthy; 2];
        self.stuck_run = [0; 2];
        self.rest_run = 0;
        self.unloaded_run = 0;
        self.loaded_in_stance = self.loaded;
    }

    /// One tick's contact readings with `stance` the stance leg and `swing` what the
    /// kinematics say of the other foot: the touchdown, if the swing foot has landed. The
    /// caller then applies it and calls [`ContactMonitor::landed`].
    pub fn update(
        &mut self,
        contact: &[FootContact; 2],
        stance: Leg,
        swing: &SwingFoot,
    ) -> Option<Touchdown> {
        let was = self.loaded;
        for leg in Leg::ALL {
            let i = leg.index();
            let loaded = self.sensing.loaded(&contact[i], was[i]);
            self.loaded[i] = loaded;
            self.load[i] = contact[i].heel + contact[i].toe;
            self.health[i] = match (self.health[i], loaded) {
                (SensorHealth::Dead, true) | (SensorHealth::Stuck, false) => SensorHealth::Healthy,
                (health, _) => health,
            };
        }
        let (s, w) = (stance.index(), stance.other().index());
        if self.loaded[s] {
            self.loaded_in_stance[s] = true;
        }
        let p = &self.parameters;
        if self.loaded[w] && swing.height > p.stuck_clearance {
            self.stuck_run[w] = self.stuck_run[w].saturating_add(1);
            if self.stuck_run[w] >= self.stuck_ticks {
                self.health[w] = SensorHealth::Stuck;
            }
        } else {
            self.stuck_run[w] = 0;
        }
        // Written so that a NaN phase or height never passes a test.
        let gated = swing.phase >= p.phase_gate;
        let near_level = gated && swing.height <= p.level_tolerance;
        let below_tolerance = swing.height >= -p.landing_tolerance;
        let resting = self.rest(near_level, swing.height);
        // The weight has gone to the swing foot: the stance foot's sensor, healthy and
        // loaded earlier in this stance, reads unloaded, with the swing sole at the level.
        let unloading =
            self.health[s] == SensorHealth::Healthy && self.loaded_in_stance[s] && !self.loaded[s];
        self.unloaded_run = if unloading {
            self.unloaded_run.saturating_add(1)
        } else {
            0
        };
        let transferred = near_level && below_tolerance && self.unloaded_run >= UNLOADED_TICKS;
        let touchdown = |source| Touchdown {
            leg: stance.other(),
            source,
            height: swing.height,
        };
        match self.health[w] {
            SensorHealth::Healthy => {
                let edge = self.loaded[w] && !was[w];
                if gated && edge && swing.height.abs() <= self.parameters.landing_tolerance {
                    Some(touchdown(TouchdownSource::Contact))
                } else if transferred {
                    Some(touchdown(TouchdownSource::WeightTransfer))
                } else if resting && self.loaded[w] {
                    // Loaded since before the gate: it landed early.
                    Some(touchdown(TouchdownSource::Contact))
                } else if resting {
                    self.health[w] = SensorHealth::Dead;
                    Some(touchdown(TouchdownSource::Kinematic))
                } else {
                    None
                }
            }
            SensorHealth::Stuck | SensorHealth::Dead => {
                // The tick whose period the crossing falls in, by the sole's height and
                // rate now: a sole resting a hair above the level (the encoders' rounding)
                // would never reach it.
                let crossing = swing.height + swing.rate * self.period <= 0.0;
                let crossed = gated && swing.rate <= 0.0 && crossing;
                if transferred {
                    Some(touchdown(TouchdownSource::WeightTransfer))
                } else {
                    (crossed || resting).then(|| touchdown(TouchdownSource::Kinematic))
                }
            }
        }
    }

    /// Whether the swing sole has rested `near` the stance level for `rest_time`, counting
    /// this tick at `height`.
    fn rest(&mut self, near: bool, height: f64) -> bool {
        if !near {
            self.rest_run = 0;
            return false;
        }
        let still = (height - self.rest_anchor).abs() <= self.parameters.rest_band;
        if self.rest_run == 0 || !still {
            self.rest_anchor = height;
            self.rest_run = 1;
        } else {
            self.rest_run = self.rest_run.saturating_add(1);
        }
        self.rest_run >= self.rest_ticks
    }

    /// After a touchdown of `leg`: the old stance foot's sensor is dead if it read no load
    /// through the stance that has just ended; the new stance begins.
    pub fn landed(&mut self, leg: Leg) {
        let (new, old) = (leg.index(), leg.other().index());
        if !self.loaded_in_stance[old] && self.health[old] == SensorHealth::Healthy {
            self.health[old] = SensorHealth::Dead;
        }
        self.loaded_in_stance[new] = self.loaded[new];
        self.stuck_run = [0; 2];
        self.rest_run = 0;
        self.unloaded_run = 0;
    }

    /// Each foot's reading (left, right).
    #[must_use]
    pub fn readings(&self) -> [FootReading; 2] {
        Leg::ALL.map(|leg| {
            let i = leg.index();
            FootReading {
                loaded: self.loaded[i],
                load: self.load[i],
                health: self.health[i],
            }
        })
    }
}

/// `time` seconds at `rate` ticks per second, rounded, at least one tick.
pub(crate) fn ticks(time: f64, rate: f64) -> u32 {
    let n = libm::round(time * rate);
    // `as` saturates; NaN (not possible after validation) becomes 0 and then 1.
    (n as u32).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SENSING: ContactSensing = ContactSensing::LoadCells {
        threshold: 20.0,
        hysteresis: 10.0,
    };

    fn monitor() -> ContactMonitor {
        ContactMonitor::new(&TouchdownParameters::default(), SENSING, 1000.0).unwrap()
    }

    fn load(left: f64, right: f64) -> [FootContact; 2] {
        [
            FootContact {
                heel: left / 2.0,
                toe: left / 2.0,
            },
            FootContact {
                heel: right / 2.0,
                toe: right / 2.0,
            },
        ]
    }

    fn swing(phase: f64, height: f64, rate: f64) -> SwingFoot {
        SwingFoot {
            phase,
            height,
            rate,
        }
    }

    #[test]
    fn the_stance_leg_at_start_is_the_one_loaded_foot() {
        let mut m = monitor();
        assert_eq!(m.start(&load(0.0, 250.0)), Leg::Right);
        assert_eq!(m.start(&load(250.0, 0.0)), Leg::Left);
        assert_eq!(m.start(&load(130.0, 140.0)), Leg::Left, "initial_stance");
        assert_eq!(m.start(&load(0.0, 0.0)), Leg::Left, "initial_stance");
    }

    #[test]
    fn a_rising_edge_past_the_gate_near_the_ground_is_a_touchdown() {
        let mut m = monitor();
        m.start(&load(270.0, 0.0));
        // Before the gate: nothing, even on the ground.
        assert_eq!(
            m.update(&load(270.0, 30.0), Leg::Left, &swing(0.3, 0.0, 0.0)),
            None
        );
        assert_eq!(
            m.update(&load(270.0, 0.0), Leg::Left, &swing(0.3, 0.0, 0.0)),
            None
        );
        // Past it, but 5 cm up: a spike, not a landing.
        assert_eq!(
            m.update(&load(270.0, 30.0), Leg::Left, &swing(0.6, 0.05, -0.1)),
            None
        );
        assert_eq!(
            m.update(&load(270.0, 0.0), Leg::Left, &swing(0.6, 0.05, -0.1)),
            None
        );
        // A landing 2 cm below the stance sole (a step down).
        let t = m.update(&load(200.0, 70.0), Leg::Left, &swing(0.9, -0.02, -0.1));
        assert_eq!(
            t,
            Some(Touchdown {
                leg: Leg::Right,
                source: TouchdownSource::Contact,
                height: -0.02
            })
        );
        m.landed(Leg::Right);
        // The old stance foot unloading and chattering right after: before the new gate.
        for k in 0..6 {
            let left = if k % 2 == 0 { 5.0 } else { 40.0 };
            assert_eq!(
                m.update(&load(left, 250.0), Leg::Right, &swing(0.01, 0.0, 0.0)),
                None
            );
        }
        assert!(
            m.readings()
                .iter()
                .all(|r| r.health == SensorHealth::Healthy)
        );
    }

    #[test]
    fn a_sensor_loaded_in_the_air_is_stuck_and_its_touchdown_kinematic() {
        let mut m = monitor();
        m.start(&load(270.0, 0.0));
        for _ in 0..9 {
            m.update(&load(270.0, 25.0), Leg::Left, &swing(0.3, 0.05, 0.1));
        }
        assert_eq!(
            m.readings()[1].health,
            SensorHealth::Healthy,
            "9 ms: not yet"
        );
        m.update(&load(270.0, 25.0), Leg::Left, &swing(0.3, 0.05, 0.1));
        assert_eq!(m.readings()[1].health, SensorHealth::Stuck);
        // Past the gate, coming down: not until the sole reaches the stance level.
        assert_eq!(
            m.update(&load(270.0, 25.0), Leg::Left, &swing(0.9, 0.01, -0.1)),
            None
        );
        assert_eq!(
            m.update(&load(270.0, 25.0), Leg::Left, &swing(0.9, 0.0005, -0.1)),
            None
        );
        // 0.2 mm up but rising: not yet.
        assert_eq!(
            m.update(&load(270.0, 25.0), Leg::Left, &swing(0.9, 0.0002, 0.05)),
            None
        );
        // 0.05 mm up, falling at 0.1 m/s: it crosses within this period.
        let t = m.update(&load(270.0, 25.0), Leg::Left, &swing(0.9, 0.00005, -0.1));
        assert_eq!(t.map(|t| t.source), Some(TouchdownSource::Kinematic));
        m.landed(Leg::Right);
        // Reading unloaded again makes it healthy.
        m.update(&load(270.0, 0.0), Leg::Right, &swing(0.1, 0.0, 0.0));
        assert_eq!(m.readings()[1].health, SensorHealth::Healthy);
    }

    #[test]
    fn a_sensor_silent_through_a_stance_is_dead_and_its_touchdown_kinematic() {
        let mut m = monitor();
        // The right foot stands but its sensor reads nothing: with no foot loaded the
        // stance is `initial_stance`, here the right.
        m.parameters.initial_stance = Leg::Right;
        assert_eq!(m.start(&load(0.0, 0.0)), Leg::Right);
        for _ in 0..100 {
            m.update(&load(0.0, 0.0), Leg::Right, &swing(0.3, 0.05, 0.0));
        }
        let t = m.update(&load(60.0, 0.0), Leg::Right, &swing(0.9, 0.0, -0.1));
        assert_eq!(t.map(|t| t.source), Some(TouchdownSource::Contact));
        m.landed(Leg::Left);
        assert_eq!(m.readings()[1].health, SensorHealth::Dead);
        // Its own landing then comes from the kinematics, once the sole is at the level.
        assert_eq!(
            m.update(&load(270.0, 0.0), Leg::Left, &swing(0.9, 0.004, -0.1)),
            None
        );
        let t = m.update(&load(270.0, 0.0), Leg::Left, &swing(0.9, -0.0001, -0.1));
        assert_eq!(
            t.map(|t| (t.leg, t.source)),
            Some((Leg::Right, TouchdownSource::Kinematic))
        );
    }

    #[test]
    fn a_swing_foot_resting_without_load_has_a_dead_sensor() {
        let mut m = monitor();
        m.start(&load(270.0, 0.0));
        // Descending past the level: not resting.
        for k in 0..30 {
            let h = -0.0005 * f64::from(k);
            assert_eq!(
                m.update(&load(270.0, 0.0), Leg::Left, &swing(0.8, h, -0.5)),
                None
            );
        }
        // Resting at −2 cm: 30 ticks.
        for _ in 0..29 {
            assert_eq!(
                m.update(&load(270.0, 0.0), Leg::Left, &swing(0.8, -0.02, 0.0)),
                None
            );
        }
        let t = m.update(&load(270.0, 0.0), Leg::Left, &swing(0.8, -0.0205, 0.0));
        assert_eq!(t.map(|t| t.source), Some(TouchdownSource::Kinematic));
        assert_eq!(m.readings()[1].health, SensorHealth::Dead);
    }

    /// The stance foot's sensor unloading for two ticks with the swing sole at the level is
    /// a touchdown whatever the swing foot's sensor reads; one tick of it (a glitch) is not,
    /// nor two with the swing sole still 1 cm up.
    #[test]
    fn the_weight_leaving_the_stance_foot_is_a_touchdown() {
        let mut m = monitor();
        m.start(&load(270.0, 0.0));
        assert_eq!(
            m.update(&load(0.0, 0.0), Leg::Left, &swing(0.9, 0.001, -0.1)),
            None
        );
        assert_eq!(
            m.update(&load(270.0, 0.0), Leg::Left, &swing(0.9, 0.001, -0.1)),
            None
        );
        assert_eq!(
            m.update(&load(0.0, 0.0), Leg::Left, &swing(0.9, 0.01, -0.1)),
            None
        );
        assert_eq!(
            m.update(&load(0.0, 0.0), Leg::Left, &swing(0.9, 0.01, -0.1)),
            None
        );
        let t = m.update(&load(0.0, 0.0), Leg::Left, &swing(0.9, 0.002, -0.1));
        assert_eq!(
            t.map(|t| (t.leg, t.source)),
            Some((Leg::Right, TouchdownSource::WeightTransfer))
        );
        // Before the gate it is not.
        let mut m = monitor();
        m.start(&load(270.0, 0.0));
        for _ in 0..5 {
            assert_eq!(
                m.update(&load(0.0, 0.0), Leg::Left, &swing(0.3, 0.0, 0.0)),
                None
            );
        }
    }

    /// A healthy foot that landed before the gate (its edge hidden) is counted once it
    /// rests at the level past the gate.
    #[test]
    fn a_landing_before_the_gate_counts_once_the_foot_rests_past_it() {
        let mut m = monitor();
        m.start(&load(270.0, 0.0));
        assert_eq!(
            m.update(&load(150.0, 120.0), Leg::Left, &swing(0.45, 0.002, -0.1)),
            None
        );
        for _ in 0..29 {
            assert_eq!(
                m.update(&load(150.0, 120.0), Leg::Left, &swing(0.55, 0.002, 0.0)),
                None
            );
        }
        let t = m.update(&load(150.0, 120.0), Leg::Left, &swing(0.55, 0.002, 0.0));
        assert_eq!(t.map(|t| t.source), Some(TouchdownSource::Contact));
        assert_eq!(m.readings()[1].health, SensorHealth::Healthy);
    }

    #[test]
    fn impossible_parameters_are_rejected_by_name() {
        let rejected = |change: fn(&mut TouchdownParameters)| {
            let mut p = TouchdownParameters::default();
            change(&mut p);
            p.validate().unwrap_err().name
        };
        assert_eq!(rejected(|p| p.phase_gate = 0.0), "touchdown.phase_gate");
        assert_eq!(rejected(|p| p.phase_gate = 3.0), "touchdown.phase_gate");
        assert_eq!(
            rejected(|p| p.landing_tolerance = f64::NAN),
            "touchdown.landing_tolerance"
        );
        assert_eq!(rejected(|p| p.rest_time = 0.0), "touchdown.rest_time");
        assert!(TouchdownParameters::default().validate().is_ok());
    }

    #[test]
    fn times_become_whole_ticks() {
        assert_eq!(ticks(0.05, 1000.0), 50);
        assert_eq!(ticks(0.0, 1000.0), 1);
        assert_eq!(ticks(0.0104, 1000.0), 10);
    }
}
