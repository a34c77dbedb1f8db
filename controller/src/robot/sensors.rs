//! What the hardware gives each tick, in the motors' fixed labelling, and how it is read:
//! encoder counts to joint angles, the frame's checks, and the sensors' configuration.
//!
//! Owns [`SensorFrame`] (one tick's raw readings), [`SensorConfig`] (counts per revolution,
//! zero offsets and directions of the encoders, the kind of contact sensing, where the
//! rates come from) and the rules by which a frame is rejected ([`FrameError`]). Does not own
//! what a contact reading means for the gait ([`super::contact`]) nor the rate estimate
//! ([`super::estimator`]).
//!
//! # Angles from counts
//!
//! Each encoder is absolute over the joint's range (or homed to a known offset at start):
//! θ = d · 2π (c − c₀) / N, with c the counts, c₀ the counts at θ = 0, N the counts per
//! revolution and d = ±1 the direction. A joint never turns more than half a revolution from
//! zero, so |c − c₀| > N/2 is a bad reading (a glitch, a lost index), not an angle: the
//! frame is rejected.

use core::f64::consts::TAU;
use core::fmt;

use super::motors::{Leg, MOTORS, Motor, MotorTorques};
use crate::ParameterError;

/// One foot's contact sensing: the normal load under the heel and under the toe, N (load
/// cells or force-sensitive resistors), or 0/1 (open/closed) for switches.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootContact {
    /// Under the heel.
    pub heel: f64,
    /// Under the toe.
    pub toe: f64,
}

/// The torso's attitude, from an IMU or a boom encoder.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Imu {
    /// φ_tor, the torso's absolute angle, rad, counter-clockwise from the upward vertical
    /// (`docs/conventions.md`).
    pub pitch: f64,
    /// φ̇_tor, rad/s.
    pub pitch_rate: f64,
}

/// One tick's readings, as the hardware gives them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensorFrame {
    /// The frame's number: each frame's is newer than the last (serial-number order, so
    /// the counter may wrap).
    pub sequence: u32,
    /// When the sensors were sampled, s, on the sensor board's clock: each frame's is later
    /// than the last. Frames come at the control rate, and also at a contact edge (an
    /// interrupt), so the estimator needs the time between them.
    pub time: f64,
    /// Encoder counts per motor, in [`Motor::ALL`]'s order.
    pub encoder_counts: [i32; MOTORS],
    /// Joint rates, rad/s, per motor, where the hardware measures them.
    pub joint_rates: Option<MotorTorques>,
    /// Per foot, in [`Leg::ALL`]'s order (left, right).
    pub contact: [FootContact; 2],
    /// The torso's pitch, if measured.
    pub imu: Option<Imu>,
}

/// The sense in which an encoder counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Direction {
    /// Counts grow with the joint's angle.
    #[default]
    Positive,
    /// Counts fall as the joint's angle grows.
    Negative,
}

impl Direction {
    /// +1 or −1.
    #[must_use]
    pub const fn sign(self) -> f64 {
        match self {
            Self::Positive => 1.0,
            Self::Negative => -1.0,
        }
    }
}

/// How a foot's contact is sensed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactSensing {
    /// Normal-load sensors under heel and toe: the foot is loaded once heel + toe reaches
    /// `threshold` and unloaded once it falls below `threshold − hysteresis`.
    LoadCells {
        /// N.
        threshold: f64,
        /// N, in [0, threshold).
        hysteresis: f64,
    },
    /// Switches under heel and toe reading 0 (open) or 1 (closed): the foot is loaded while
    /// either reads above one half.
    Switches,
}

impl ContactSensing {
    /// Load cells with a zero threshold (not valid): the first variant with zero fields, so
    /// that it is all-zero bytes (`Switches`' discriminant is not), for storage not yet set
    /// up.
    pub(crate) const ZERO: Self = Self::LoadCells {
        threshold: 0.0,
        hysteresis: 0.0,
    };

    /// Whether a foot reading `contact` is loaded, given whether it was at the last reading
    /// (the hysteresis).
    #[must_use]
    pub fn loaded(&self, contact: &FootContact, was_loaded: bool) -> bool {
        match *self {
            Self::LoadCells {
                threshold,
                hysteresis,
            } => {
                let load = contact.heel + contact.toe;
                if was_loaded {
                    load >= threshold - hysteresis
                } else {
                    load >= threshold
                }
            }
            Self::Switches => contact.heel > 0.5 || contact.toe > 0.5,
        }
    }
}

/// Where the joint rates come from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RateSource {
    /// Estimated from the counts by the loop's estimator ([`super::estimator`]).
    #[default]
    Estimated,
    /// Measured by the hardware ([`SensorFrame::joint_rates`], then required).
    Measured,
}

/// The sensors as they are wired.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorConfig {
    /// N, counts per joint revolution (after gearing), per motor.
    pub counts_per_revolution: [u32; MOTORS],
    /// c₀, the counts at angle 0, per motor.
    pub zero_offset: [i32; MOTORS],
    /// Per motor.
    pub direction: [Direction; MOTORS],
    /// How both feet's contact is sensed.
    pub contact: ContactSensing,
    /// Where the joint rates come from.
    pub rates: RateSource,
}

impl SensorConfig {
    /// The largest counts per revolution allowed: 2³⁰ keeps every count difference exact in
    /// an `i64` and every angle exact to a count in an `f64`.
    pub const MAX_COUNTS_PER_REVOLUTION: u32 = 1 << 30;

    /// All zero (not valid): the storage of a loop not yet set up.
    pub(crate) const UNSET: Self = Self {
        counts_per_revolution: [0; MOTORS],
        zero_offset: [0; MOTORS],
        direction: [Direction::Positive; MOTORS],
        contact: ContactSensing::ZERO,
        rates: RateSource::Estimated,
    };

    /// Checks every value: counts per revolution in [2, 2³⁰], the contact threshold
    /// positive and the hysteresis in [0, threshold).
    pub fn validate(&self) -> Result<(), ParameterError> {
        for n in self.counts_per_revolution {
            ParameterError::require(
                "sensors.counts_per_revolution",
                f64::from(n),
                (2..=Self::MAX_COUNTS_PER_REVOLUTION).contains(&n),
                "in [2, 2^30]",
            )?;
        }
        if let ContactSensing::LoadCells {
            threshold,
            hysteresis,
        } = self.contact
        {
            ParameterError::require_positive("sensors.contact.threshold", threshold)?;
            ParameterError::require(
                "sensors.contact.hysteresis",
                hysteresis,
                hysteresis >= 0.0 && hysteresis < threshold,
                "in [0, threshold)",
            )?;
        }
        Ok(())
    }

    /// One encoder quantum of `motor`, 2π/N, rad.
    #[must_use]
    pub fn quantum(&self, motor: Motor) -> f64 {
        let n = self.counts_per_revolution[motor.index()];
        TAU / f64::from(n.max(1))
    }

    /// The angle, rad, of `motor` reading `counts`; `None` more than half a revolution from
    /// zero.
    #[must_use]
    pub fn angle(&self, motor: Motor, counts: i32) -> Option<f64> {
        let i = motor.index();
        let n = i64::from(self.counts_per_revolution[i].max(1));
        let from_zero = i64::from(counts) - i64::from(self.zero_offset[i]);
        if 2 * from_zero.abs() > n {
            return None;
        }
        Some(self.direction[i].sign() * TAU * i64_to_f64(from_zero) / i64_to_f64(n))
    }

    /// The counts `motor` reads at `angle`, rad, rounded to the nearest count (saturating
    /// at the `i32` range): what a simulated encoder gives, the inverse of
    /// [`SensorConfig::angle`] to half a quantum.
    #[must_use]
    pub fn counts(&self, motor: Motor, angle: f64) -> i32 {
        let i = motor.index();
        let n = f64::from(self.counts_per_revolution[i].max(1));
        let from_zero = libm::round(self.direction[i].sign() * angle * n / TAU);
        let counts = f64::from(self.zero_offset[i]) + from_zero;
        // `as` saturates (and maps NaN to 0), so no count is ever out of the type.
        counts as i32
    }

    /// The frame's readings checked and converted (`last_sequence`: the last accepted
    /// frame's number, if any).
    pub fn read(
        &self,
        frame: &SensorFrame,
        last_sequence: Option<u32>,
        last_time: Option<f64>,
    ) -> Result<Reading, FrameError> {
        if !frame.time.is_finite() {
            return Err(FrameError::NonFinite {
                field: FrameField::Time,
            });
        }
        if let Some(last) = last_time
            && frame.time <= last
        {
            return Err(FrameError::TimeNotLater {
                time: frame.time,
                last,
            });
        }
        if let Some(last) = last_sequence {
            // Serial-number order: newer by less than half the counter's range.
            let ahead = frame.sequence.wrapping_sub(last);
            if ahead == 0 || ahead > u32::MAX / 2 {
                return Err(FrameError::NotNewer {
                    sequence: frame.sequence,
                    last,
                });
            }
        }
        let mut angles = [0.0; MOTORS];
        for ((angle, motor), counts) in angles.iter_mut().zip(Motor::ALL).zip(frame.encoder_counts)
        {
            *angle = self
                .angle(motor, counts)
                .ok_or(FrameError::CountOutOfRange { motor, counts })?;
        }
        if let Some(rates) = &frame.joint_rates {
            for (rate, motor) in rates.iter().zip(Motor::ALL) {
                if !rate.is_finite() {
                    return Err(FrameError::NonFinite {
                        field: FrameField::JointRate(motor),
                    });
                }
            }
        }
        for (foot, leg) in frame.contact.iter().zip(Leg::ALL) {
            if !foot.heel.is_finite() {
                return Err(FrameError::NonFinite {
                    field: FrameField::HeelLoad(leg),
                });
            }
            if !foot.toe.is_finite() {
                return Err(FrameError::NonFinite {
                    field: FrameField::ToeLoad(leg),
                });
            }
        }
        if let Some(imu) = &frame.imu {
            if !imu.pitch.is_finite() {
                return Err(FrameError::NonFinite {
                    field: FrameField::ImuPitch,
                });
            }
            if !imu.pitch_rate.is_finite() {
                return Err(FrameError::NonFinite {
                    field: FrameField::ImuPitchRate,
                });
            }
        }
        let rates = match (self.rates, frame.joint_rates) {
            (RateSource::Measured, None) => return Err(FrameError::MissingRates),
            (RateSource::Measured, rates) => rates,
            (RateSource::Estimated, _) => None,
        };
        Ok(Reading {
            sequence: frame.sequence,
            time: frame.time,
            angles,
            measured_rates: rates,
            contact: frame.contact,
            imu: frame.imu,
        })
    }
}

/// `v as f64` (to nearest, ties to even) through 32-bit conversions: the Cortex-M7's FPU
/// converts 32-bit integers only, and `as f64` on an `i64` would call a software routine
/// there (`__aeabi_l2d`). v = high·2³² + low with both halves converted exactly, and their
/// sum rounded once: the same bits as `v as f64`, for every `i64`.
pub(crate) fn i64_to_f64(v: i64) -> f64 {
    let high = (v >> 32) as i32;
    let low = v as u32;
    f64::from(high) * 4_294_967_296.0 + f64::from(low)
}

/// [`i64_to_f64`] for a `u64` (`__aeabi_ul2d`).
pub(crate) fn u64_to_f64(v: u64) -> f64 {
    let high = (v >> 32) as u32;
    let low = v as u32;
    f64::from(high) * 4_294_967_296.0 + f64::from(low)
}

/// The defaults SPEC section 8 calls typical of robots of this class: 4096 counts per
/// revolution after gearing, zero offsets, counting with the joint; load cells with a 20 N
/// threshold (7 % of the default robot's 276 N weight, well above a load cell's noise and a
/// swing foot brushing the floor, well below the stance foot's share in double support) and
/// 10 N of hysteresis; rates estimated from the counts.
impl Default for SensorConfig {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl SensorConfig {
    /// [`Default::default`] as a constant, for a `static` (the firmware's configuration
    /// lies in flash, not on the stack at boot).
    pub const DEFAULT: Self = Self {
        counts_per_revolution: [4096; MOTORS],
        zero_offset: [0; MOTORS],
        direction: [Direction::Positive; MOTORS],
        contact: ContactSensing::LoadCells {
            threshold: 20.0,
            hysteresis: 10.0,
        },
        rates: RateSource::Estimated,
    };
}

/// A frame's readings once checked: angles in radians, per motor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// The frame's number.
    pub sequence: u32,
    /// When it was sampled, s.
    pub time: f64,
    /// Joint angles, rad, per motor.
    pub angles: MotorTorques,
    /// Measured joint rates, rad/s, per motor, when [`RateSource::Measured`].
    pub measured_rates: Option<MotorTorques>,
    /// The feet's contact readings (left, right).
    pub contact: [FootContact; 2],
    /// The torso's pitch, if measured.
    pub imu: Option<Imu>,
}

/// The reading of a frame that is not finite.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameField {
    /// The sample's time.
    Time,
    /// A measured joint rate.
    JointRate(Motor),
    /// A heel's load or switch.
    HeelLoad(Leg),
    /// A toe's load or switch.
    ToeLoad(Leg),
    /// The IMU's pitch.
    ImuPitch,
    /// The IMU's pitch rate.
    ImuPitchRate,
}

impl fmt::Display for FrameField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Time => f.write_str("time"),
            Self::JointRate(motor) => write!(f, "{motor} rate"),
            Self::HeelLoad(leg) => write!(f, "{leg} heel load"),
            Self::ToeLoad(leg) => write!(f, "{leg} toe load"),
            Self::ImuPitch => f.write_str("IMU pitch"),
            Self::ImuPitchRate => f.write_str("IMU pitch rate"),
        }
    }
}

/// Why a frame was rejected: the tick holds the last torques and the next valid frame
/// recovers.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum FrameError {
    /// A reading is NaN or infinite.
    NonFinite {
        /// Which.
        field: FrameField,
    },
    /// An encoder reads more than half a revolution from its zero.
    CountOutOfRange {
        /// Which.
        motor: Motor,
        /// What it read.
        counts: i32,
    },
    /// [`RateSource::Measured`] and the frame carries no rates.
    MissingRates,
    /// The frame's number is not newer than the last accepted one (a repeat or a frame
    /// out of order).
    NotNewer {
        /// The frame's.
        sequence: u32,
        /// The last accepted.
        last: u32,
    },
    /// The frame's time is not later than the last accepted one's.
    TimeNotLater {
        /// The frame's, s.
        time: f64,
        /// The last accepted frame's, s.
        last: f64,
    },
}

impl FrameError {
    /// A stable name, for logs and tables.
    #[must_use]
    pub const fn name(&self) -> &'static str {
        match self {
            Self::NonFinite { .. } => "non_finite",
            Self::CountOutOfRange { .. } => "count_out_of_range",
            Self::MissingRates => "missing_rates",
            Self::NotNewer { .. } => "not_newer",
            Self::TimeNotLater { .. } => "time_not_later",
        }
    }
}

impl fmt::Display for FrameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { field } => write!(f, "{field} is not finite"),
            Self::CountOutOfRange { motor, counts } => write!(
                f,
                "{motor} encoder reads {counts}, more than half a revolution from its zero"
            ),
            Self::MissingRates => f.write_str("measured joint rates expected, none in the frame"),
            Self::TimeNotLater { time, last } => {
                write!(
                    f,
                    "frame time {time} s is not later than the last frame's {last} s"
                )
            }
            Self::NotNewer { sequence, last } => {
                write!(f, "frame {sequence} is not newer than frame {last}")
            }
        }
    }
}

impl core::error::Error for FrameError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_32_bit_conversions_give_the_bits_of_as_f64() {
        let mut signed = std::vec![
            0,
            1,
            -1,
            i64::MIN,
            i64::MAX,
            1 << 53,
            (1 << 53) + 1,
            -(1 << 53) - 3
        ];
        let mut unsigned = std::vec![0, 1, u64::MAX, 1 << 53, (1 << 53) + 1, (1 << 63) + 1025];
        // Every binade, odd low bits included (ties and roundings beyond 2⁵³).
        let mut seed = 0x2545_F491_4F6C_DD1Du64;
        for _ in 0..20_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let shift = seed % 64;
            unsigned.push(seed >> shift);
            signed.push((seed as i64) >> shift);
        }
        for v in signed {
            assert_eq!(i64_to_f64(v).to_bits(), (v as f64).to_bits(), "{v}");
        }
        for v in unsigned {
            assert_eq!(u64_to_f64(v).to_bits(), (v as f64).to_bits(), "{v}");
        }
    }

    fn config() -> SensorConfig {
        SensorConfig {
            zero_offset: [100, -2000, 0, 7, 1 << 20, -5],
            direction: [
                Direction::Positive,
                Direction::Negative,
                Direction::Positive,
                Direction::Negative,
                Direction::Positive,
                Direction::Negative,
            ],
            counts_per_revolution: [4096, 4096, 8192, 1 << 14, 4096, 1000],
            ..SensorConfig::default()
        }
    }

    #[test]
    fn angles_from_counts_round_trip_to_half_a_quantum() {
        let c = config();
        for motor in Motor::ALL {
            let quantum = c.quantum(motor);
            for k in -300..=300 {
                let angle = f64::from(k) * 0.0104 + 0.001;
                let counts = c.counts(motor, angle);
                let back = c.angle(motor, counts).unwrap();
                assert!(
                    (back - angle).abs() <= 0.5 * quantum + 1e-12,
                    "{motor} {angle}"
                );
                // And counts → angle → counts is exact.
                assert_eq!(c.counts(motor, back), counts);
            }
        }
    }

    #[test]
    fn a_count_more_than_half_a_revolution_from_zero_is_not_an_angle() {
        let c = config();
        let n = 4096;
        assert!(
            (c.angle(Motor::LeftHip, 100 + n / 2).unwrap() - core::f64::consts::PI).abs() < 1e-12
        );
        assert_eq!(c.angle(Motor::LeftHip, 100 + n / 2 + 1), None);
        assert_eq!(c.angle(Motor::LeftHip, 100 - n / 2 - 1), None);
        // No overflow at the ends of the type.
        assert_eq!(c.angle(Motor::RightKnee, i32::MIN), None);
        assert_eq!(c.angle(Motor::RightKnee, i32::MAX), None);
    }

    #[test]
    fn a_frame_is_read_or_rejected_with_the_reason() {
        let c = SensorConfig::default();
        let mut frame = SensorFrame {
            sequence: 5,
            ..SensorFrame::default()
        };
        assert!(c.read(&frame, Some(4), None).is_ok());
        assert_eq!(
            c.read(&frame, Some(5), None),
            Err(FrameError::NotNewer {
                sequence: 5,
                last: 5
            })
        );
        assert!(
            c.read(&frame, Some(u32::MAX), None).is_ok(),
            "the counter wraps"
        );
        frame.time = 1.0;
        assert!(c.read(&frame, Some(4), Some(0.999)).is_ok());
        assert_eq!(
            c.read(&frame, Some(4), Some(1.0)),
            Err(FrameError::TimeNotLater {
                time: 1.0,
                last: 1.0
            })
        );
        frame.time = f64::NAN;
        assert_eq!(
            c.read(&frame, None, None),
            Err(FrameError::NonFinite {
                field: FrameField::Time
            })
        );
        frame.time = 1.0;
        frame.encoder_counts[Motor::RightKnee.index()] = 2049;
        assert_eq!(
            c.read(&frame, None, None),
            Err(FrameError::CountOutOfRange {
                motor: Motor::RightKnee,
                counts: 2049
            })
        );
        frame.encoder_counts = [0; MOTORS];
        frame.contact[Leg::Right.index()].toe = f64::NAN;
        assert_eq!(
            c.read(&frame, None, None),
            Err(FrameError::NonFinite {
                field: FrameField::ToeLoad(Leg::Right)
            })
        );
        frame.contact = [FootContact::default(); 2];
        frame.imu = Some(Imu {
            pitch: 0.0,
            pitch_rate: f64::INFINITY,
        });
        assert_eq!(
            c.read(&frame, None, None),
            Err(FrameError::NonFinite {
                field: FrameField::ImuPitchRate
            })
        );
        frame.imu = None;
        let measured = SensorConfig {
            rates: RateSource::Measured,
            ..c
        };
        assert_eq!(
            measured.read(&frame, None, None),
            Err(FrameError::MissingRates)
        );
        frame.joint_rates = Some([0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0]);
        assert_eq!(
            measured.read(&frame, None, None),
            Err(FrameError::NonFinite {
                field: FrameField::JointRate(Motor::LeftAnkle)
            })
        );
    }

    #[test]
    fn load_cells_switch_with_hysteresis_and_switches_on_either() {
        let cells = ContactSensing::LoadCells {
            threshold: 20.0,
            hysteresis: 10.0,
        };
        let at = |heel, toe| FootContact { heel, toe };
        assert!(!cells.loaded(&at(9.0, 10.0), false));
        assert!(cells.loaded(&at(10.0, 10.0), false));
        assert!(cells.loaded(&at(5.0, 5.5), true));
        assert!(!cells.loaded(&at(4.0, 5.5), true));
        let switches = ContactSensing::Switches;
        assert!(switches.loaded(&at(0.0, 1.0), false));
        assert!(switches.loaded(&at(1.0, 0.0), true));
        assert!(!switches.loaded(&at(0.0, 0.0), true));
    }

    #[test]
    fn impossible_settings_are_rejected_by_name() {
        let rejected = |change: fn(&mut SensorConfig)| {
            let mut c = SensorConfig::default();
            change(&mut c);
            c.validate().unwrap_err().name
        };
        assert_eq!(
            rejected(|c| c.counts_per_revolution[3] = 1),
            "sensors.counts_per_revolution"
        );
        assert_eq!(
            rejected(|c| {
                c.contact = ContactSensing::LoadCells {
                    threshold: 20.0,
                    hysteresis: 20.0,
                }
            }),
            "sensors.contact.hysteresis"
        );
        assert_eq!(
            rejected(|c| {
                c.contact = ContactSensing::LoadCells {
                    threshold: f64::NAN,
                    hysteresis: 0.0,
                }
            }),
            "sensors.contact.threshold"
        );
        assert!(SensorConfig::default().validate().is_ok());
    }
}
