//! What the host's frames carry: the [`Payload`] and [`Message`] traits, the sensor frame
//! (the robot loop's [`SensorFrame`], one tick's readings), the [`Command`] frame, and
//! [`Uplink`], the choice of the two that the MCU receives.
//!
//! Owns: the host's payloads' fields, their order on the wire, their lengths and codes, and
//! which bytes must be zero. Does not own: the bytes' encoding (`bytes`), the header, CRC and
//! COBS around a payload (`frame`), the reply (`reply`), or the reasons a frame is rejected
//! ([`Rejection`](super::Rejection), `frame`).

use controller::robot::{FootContact, Imu, MOTORS, SensorFrame};

use super::bytes::{Reader, Writer};

/// A frame's payload of one kind: its kind byte, its exact length, and how it is written and
/// read.
///
/// `write` must write exactly `LEN` bytes and `read` must consume exactly `LEN` (the codec's
/// tests check both for every payload). `read` returns `None` for bytes its layout does not
/// allow (an unknown code, a reserved bit set, an absent reading's bytes not zero), so that
/// every accepted payload has exactly one encoding.
pub trait Payload: Sized {
    /// The kind byte that opens a frame of this payload.
    const KIND: u8;
    /// The payload's exact length in bytes.
    const LEN: usize;
    /// Appends the payload's fields in wire order.
    fn write(&self, w: &mut Writer<'_>);
    /// Reads the payload's fields in wire order.
    fn read(r: &mut Reader<'_>) -> Option<Self>;
}

/// What a frame carries as a sender writes it and a receiver reads it: one [`Payload`] (each
/// is a message of its one kind) or a choice of payloads by kind ([`Uplink`]).
pub trait Message: Sized {
    /// The longest payload among the message's kinds.
    const MAX_LEN: usize;
    /// The kind of frame `self` goes in.
    fn frame_kind(&self) -> u8;
    /// The exact payload length of a frame of `kind`; `None` if the message has no such kind.
    fn payload_length(kind: u8) -> Option<usize>;
    /// Appends the payload in wire order.
    fn write_payload(&self, w: &mut Writer<'_>);
    /// Reads the payload of a frame of `kind` (whose length has been checked).
    fn read_payload(kind: u8, r: &mut Reader<'_>) -> Option<Self>;
}

impl<P: Payload> Message for P {
    const MAX_LEN: usize = P::LEN;

    fn frame_kind(&self) -> u8 {
        P::KIND
    }

    fn payload_length(kind: u8) -> Option<usize> {
        (kind == P::KIND).then_some(P::LEN)
    }

    fn write_payload(&self, w: &mut Writer<'_>) {
        self.write(w);
    }

    fn read_payload(kind: u8, r: &mut Reader<'_>) -> Option<Self> {
        if kind == P::KIND { P::read(r) } else { None }
    }
}

/// The sensor frame's flags byte: bit 0, joint rates present; bit 1, an IMU reading present;
/// the other bits are reserved (zero).
mod flags {
    pub const RATES: u8 = 1 << 0;
    pub const IMU: u8 = 1 << 1;
    pub const KNOWN: u8 = RATES | IMU;
}

/// Host → MCU: one tick's sensor readings, the robot loop's own [`SensorFrame`], in the
/// motors' fixed labelling (`controller::robot::Motor::ALL`'s order, feet left then right).
///
/// | offset | bytes | field |
/// |---|---|---|
/// | 0 | 4 | `sequence`, `u32` (the sensor board's frame number, which the loop checks) |
/// | 4 | 8 | `time`, s |
/// | 12 | 24 | `encoder_counts`, 6 × `i32` |
/// | 36 | 1 | flags: bit 0 `joint_rates` present, bit 1 `imu` present, bits 2–7 zero |
/// | 37 | 48 | `joint_rates`, 6 × `f64`, rad/s (all +0.0 when absent) |
/// | 85 | 32 | `contact`: left heel, left toe, right heel, right toe, N (or 0/1 switches) |
/// | 117 | 16 | `imu`: pitch, rad; pitch rate, rad/s (both +0.0 when absent) |
///
/// 133 bytes. An absent reading's bytes must be +0.0 and the reserved flag bits zero, or the
/// frame is rejected ([`Rejection::Field`](super::Rejection::Field)): each frame has one
/// encoding.
impl Payload for SensorFrame {
    const KIND: u8 = 0x53;
    const LEN: usize = 4 + 8 + 4 * MOTORS + 1 + 8 * MOTORS + 8 * 4 + 8 * 2;

    fn write(&self, w: &mut Writer<'_>) {
        w.u32(self.sequence);
        w.f64(self.time);
        for &c in &self.encoder_counts {
            w.i32(c);
        }
        let mut bits = 0;
        if self.joint_rates.is_some() {
            bits |= flags::RATES;
        }
        if self.imu.is_some() {
            bits |= flags::IMU;
        }
        w.u8(bits);
        w.f64s(&self.joint_rates.unwrap_or([0.0; MOTORS]));
        for foot in &self.contact {
            w.f64(foot.heel);
            w.f64(foot.toe);
        }
        let imu = self.imu.unwrap_or_default();
        w.f64(imu.pitch);
        w.f64(imu.pitch_rate);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        let sequence = r.u32();
        let time = r.f64();
        let encoder_counts = core::array::from_fn(|_| r.i32());
        let bits = r.u8();
        let rates: [f64; MOTORS] = r.f64s();
        let contact = core::array::from_fn(|_| FootContact {
            heel: r.f64(),
            toe: r.f64(),
        });
        let imu = Imu {
            pitch: r.f64(),
            pitch_rate: r.f64(),
        };
        if bits & !flags::KNOWN != 0 {
            return None;
        }
        let zero = |v: f64| v.to_bits() == 0;
        let joint_rates = if bits & flags::RATES != 0 {
            Some(rates)
        } else if rates.iter().all(|&v| zero(v)) {
            None
        } else {
            return None;
        };
        let imu = if bits & flags::IMU != 0 {
            Some(imu)
        } else if zero(imu.pitch) && zero(imu.pitch_rate) {
            None
        } else {
            return None;
        };
        Some(Self {
            sequence,
            time,
            encoder_counts,
            joint_rates,
            contact,
            imu,
        })
    }
}

/// Host → MCU: a command to the robot loop, outside the tick. Answered by one reply that
/// carries the last tick's output (the command in force) and [`Answer::Command`].
///
/// One byte, the command's code; any other code is rejected
/// ([`Rejection::Field`](super::Rejection::Field)).
///
/// [`Answer::Command`]: super::Answer::Command
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum Command {
    /// `RobotLoop::reset`: back to starting; the next valid sensor frame starts the walk
    /// (stance leg, q⁺, step 0, odometry at the origin), whatever its sequence number. The
    /// way out of safe damping and motors off.
    Reset = 1,
    /// `RobotLoop::command(Stand)`: stand (from the first frame, settle on the feet as they
    /// are; walking, stop at the next landing; starting, settle back). Refused
    /// ([`Answer::Refused`](super::Answer::Refused)) by a loop without the standing
    /// controller.
    Stand = 2,
    /// `RobotLoop::command(Walk)`: walk (from the first frame, on the gait; standing, by gait
    /// initiation).
    Walk = 3,
}

impl Command {
    /// The command for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            1 => Some(Self::Reset),
            2 => Some(Self::Stand),
            3 => Some(Self::Walk),
            _ => None,
        }
    }
}

impl Payload for Command {
    const KIND: u8 = 0x43;
    const LEN: usize = 1;

    fn write(&self, w: &mut Writer<'_>) {
        w.u8(*self as u8);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        Self::from_code(r.u8())
    }
}

/// What the host sends the MCU: a sensor frame or a command, told apart by the frame's kind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Uplink {
    /// One tick's readings.
    Sensor(SensorFrame),
    /// A command.
    Command(Command),
}

impl Message for Uplink {
    const MAX_LEN: usize = if SensorFrame::LEN > Command::LEN {
        SensorFrame::LEN
    } else {
        Command::LEN
    };

    fn frame_kind(&self) -> u8 {
        match self {
            Self::Sensor(_) => SensorFrame::KIND,
            Self::Command(_) => Command::KIND,
        }
    }

    fn payload_length(kind: u8) -> Option<usize> {
        match kind {
            SensorFrame::KIND => Some(SensorFrame::LEN),
            Command::KIND => Some(Command::LEN),
            _ => None,
        }
    }

    fn write_payload(&self, w: &mut Writer<'_>) {
        match self {
            Self::Sensor(frame) => frame.write(w),
            Self::Command(command) => command.write(w),
        }
    }

    fn read_payload(kind: u8, r: &mut Reader<'_>) -> Option<Self> {
        match kind {
            SensorFrame::KIND => SensorFrame::read(r).map(Self::Sensor),
            Command::KIND => Command::read(r).map(Self::Command),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::samples::{payload_bytes, sensor_frame};
    use super::*;

    #[test]
    fn the_sensor_frame_writes_and_reads_exactly_its_length_in_the_documented_order() {
        let frame = sensor_frame(3);
        let bytes = payload_bytes(&frame);
        assert_eq!(bytes.len(), SensorFrame::LEN);
        assert_eq!(SensorFrame::LEN, 133);
        assert_eq!(&bytes[0..4], &frame.sequence.to_le_bytes());
        assert_eq!(&bytes[4..12], &frame.time.to_le_bytes());
        assert_eq!(&bytes[12..16], &frame.encoder_counts[0].to_le_bytes());
        assert_eq!(&bytes[32..36], &frame.encoder_counts[5].to_le_bytes());
        assert_eq!(bytes[36], flags::RATES | flags::IMU);
        let rates = frame.joint_rates.unwrap();
        assert_eq!(&bytes[37..45], &rates[0].to_le_bytes());
        assert_eq!(&bytes[85..93], &frame.contact[0].heel.to_le_bytes());
        assert_eq!(&bytes[109..117], &frame.contact[1].toe.to_le_bytes());
        let imu = frame.imu.unwrap();
        assert_eq!(&bytes[117..125], &imu.pitch.to_le_bytes());
        assert_eq!(&bytes[125..133], &imu.pitch_rate.to_le_bytes());
        let mut r = Reader::new(&bytes);
        assert_eq!(SensorFrame::read(&mut r), Some(frame));
        assert_eq!(r.position(), SensorFrame::LEN);
    }

    #[test]
    fn absent_rates_and_imu_are_zero_bytes_and_read_back_absent() {
        let frame = SensorFrame {
            joint_rates: None,
            imu: None,
            ..sensor_frame(4)
        };
        let bytes = payload_bytes(&frame);
        assert_eq!(bytes[36], 0);
        assert!(bytes[37..85].iter().all(|&b| b == 0));
        assert!(bytes[117..133].iter().all(|&b| b == 0));
        assert_eq!(SensorFrame::read(&mut Reader::new(&bytes)), Some(frame));
        // Rates present but all zero is a different frame, and reads back as such.
        let zero_rates = SensorFrame {
            joint_rates: Some([0.0; MOTORS]),
            ..frame
        };
        let bytes = payload_bytes(&zero_rates);
        assert_eq!(bytes[36], flags::RATES);
        assert_eq!(
            SensorFrame::read(&mut Reader::new(&bytes)),
            Some(zero_rates)
        );
    }

    #[test]
    fn reserved_flags_and_bytes_of_absent_readings_are_refused() {
        let frame = SensorFrame {
            joint_rates: None,
            imu: None,
            ..sensor_frame(5)
        };
        let good = payload_bytes(&frame);
        for bit in 2..8 {
            let mut bad = good.clone();
            bad[36] |= 1 << bit;
            assert_eq!(SensorFrame::read(&mut Reader::new(&bad)), None, "bit {bit}");
        }
        // -0.0 is not +0.0: one encoding per frame.
        let mut bad = good.clone();
        bad[37 + 7] = 0x80;
        assert_eq!(SensorFrame::read(&mut Reader::new(&bad)), None);
        let mut bad = good.clone();
        bad[130] = 1;
        assert_eq!(SensorFrame::read(&mut Reader::new(&bad)), None);
    }

    #[test]
    fn a_command_is_its_code_and_unknown_codes_are_refused() {
        assert_eq!(payload_bytes(&Command::Reset), [1]);
        assert_eq!(payload_bytes(&Command::Stand), [2]);
        assert_eq!(payload_bytes(&Command::Walk), [3]);
        for command in [Command::Reset, Command::Stand, Command::Walk] {
            assert_eq!(Command::from_code(command as u8), Some(command));
        }
        for code in [0u8, 4, 0x53, 255] {
            assert_eq!(Command::read(&mut Reader::new(&[code])), None, "{code}");
        }
    }

    #[test]
    fn the_uplink_tells_its_payloads_apart_by_kind() {
        assert_eq!(Uplink::MAX_LEN, SensorFrame::LEN);
        assert_eq!(Uplink::payload_length(0x53), Some(SensorFrame::LEN));
        assert_eq!(Uplink::payload_length(0x43), Some(1));
        assert_eq!(Uplink::payload_length(0x52), None);
        let frame = sensor_frame(6);
        let bytes = payload_bytes(&frame);
        assert_eq!(
            Uplink::read_payload(0x53, &mut Reader::new(&bytes)),
            Some(Uplink::Sensor(frame))
        );
        assert_eq!(
            Uplink::read_payload(0x43, &mut Reader::new(&[1])),
            Some(Uplink::Command(Command::Reset))
        );
        assert_eq!(Uplink::read_payload(0x52, &mut Reader::new(&bytes)), None);
        assert_eq!(Uplink::Sensor(frame).frame_kind(), 0x53);
        assert_eq!(Uplink::Command(Command::Reset).frame_kind(), 0x43);
    }
}
