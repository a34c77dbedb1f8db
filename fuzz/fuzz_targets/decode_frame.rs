//! Fuzz target for the serial protocol's receiving end (`control_tick::protocol::Decoder`),
//! the code the firmware runs on every byte the plant sends and the host on every reply.
//!
//! The input is a stream of pieces: valid sensor, command or reply frames (every field drawn,
//! NaN and infinities included, every code of every enumerated field, sequence numbers in or
//! out of order), those frames with a bit flipped, cut short, doubled or run together without
//! a delimiter, and raw bytes. It is fed to the MCU's decoder (`Uplink`: sensor frames and
//! commands) and to the host's (`Reply`) byte by byte.
//!
//! Checked on every input: no panic; every accepted frame is exactly a valid frame: encoding
//! its payload again with its sequence number gives back, byte for byte, what was received
//! up to its delimiter (so nothing corrupt is ever acted on, and each accepted payload has
//! one encoding); accepted sequence numbers rise in serial-number order; `rejected()` counts
//! every rejection reported; memory stays one frame (the decoder holds no more than
//! `MAX_ENCODED` bytes, by its type).
#![no_main]

use control_tick::protocol::{
    Answer, Command, ControlStatus, DELIMITER, Decoder, Diagnostics, Event, FootState, FrameCheck,
    LoopDiagnostics, LoopStatus, Message, QpStatus, Rejection, Reply, TickCost, TickOutput, encode,
};
use control_tick::{SensorFrame, SupervisorState};
use controller::robot::{
    FootContact, Imu, Leg, LimitActivity, SafetyCause, SensorHealth, TouchdownSource,
};
use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;

fn value(u: &mut Unstructured<'_>) -> Result<f64> {
    Ok(match u.int_in_range(0..=7u8)? {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => f64::from_bits(u.arbitrary()?),
        _ => f64::from(u.arbitrary::<i16>()?) / 100.0,
    })
}

fn values<const N: usize>(u: &mut Unstructured<'_>) -> Result<[f64; N]> {
    let mut out = [0.0; N];
    for v in &mut out {
        *v = value(u)?;
    }
    Ok(out)
}

fn foot(u: &mut Unstructured<'_>) -> Result<FootContact> {
    Ok(FootContact {
        heel: value(u)?,
        toe: value(u)?,
    })
}

fn sensor_frame(u: &mut Unstructured<'_>) -> Result<SensorFrame> {
    Ok(SensorFrame {
        sequence: u.arbitrary()?,
        time: value(u)?,
        encoder_counts: u.arbitrary()?,
        joint_rates: if u.arbitrary()? {
            Some(values(u)?)
        } else {
            None
        },
        contact: [foot(u)?, foot(u)?],
        imu: if u.arbitrary()? {
            Some(Imu {
                pitch: value(u)?,
                pitch_rate: value(u)?,
            })
        } else {
            None
        },
    })
}

fn supervisor(u: &mut Unstructured<'_>) -> Result<SupervisorState> {
    let cause = match u.int_in_range(0..=4u8)? {
        0 => SafetyCause::TorsoPitch { pitch: value(u)? },
        1 => SafetyCause::HipHeight { height: value(u)? },
        2 => SafetyCause::FootRoll { roll: value(u)? },
        3 => SafetyCause::SustainedHold {
            ticks: u.arbitrary()?,
        },
        _ => SafetyCause::Watchdog {
            ticks: u.arbitrary()?,
        },
    };
    Ok(match u.int_in_range(0..=3u8)? {
        0 => SupervisorState::Starting,
        1 => SupervisorState::Walking,
        2 => SupervisorState::SafeDamping { cause },
        _ => SupervisorState::MotorsOff { cause },
    })
}

fn loop_diagnostics(u: &mut Unstructured<'_>) -> Result<LoopDiagnostics> {
    let touchdowns = [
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
    let mut feet = [FootState::default(); 2];
    for f in &mut feet {
        *f = FootState {
            loaded: u.arbitrary()?,
            health: *u.choose(&healths)?,
        };
    }
    Ok(LoopDiagnostics {
        stance: *u.choose(&Leg::ALL)?,
        step: u.arbitrary()?,
        tau: value(u)?,
        supervisor: supervisor(u)?,
        frame: FrameCheck::from_code(u.int_in_range(0..=6)?).unwrap_or(FrameCheck::Accepted),
        touchdown: *u.choose(&touchdowns)?,
        feet,
        limits: LimitActivity {
            saturated: u.int_in_range(0..=63)?,
            rate_limited: u.int_in_range(0..=63)?,
        },
        rates: values(u)?,
    })
}

fn reply(u: &mut Unstructured<'_>) -> Result<Reply> {
    let rejections = [
        None,
        Some(Rejection::Short),
        Some(Rejection::Crc),
        Some(Rejection::Kind),
        Some(Rejection::Length),
        Some(Rejection::Field),
        Some(Rejection::Encoding),
        Some(Rejection::Oversized),
        Some(Rejection::OutOfOrder),
        Some(Rejection::Version),
    ];
    let code = |u: &mut Unstructured<'_>, top: u8| u.int_in_range(0..=top);
    Ok(Reply {
        echo: u.arbitrary()?,
        answers: Answer::from_code(code(u, 3)?).unwrap_or(Answer::Frame),
        output: TickOutput {
            torques: values(u)?,
            status: LoopStatus::from_code(code(u, 5)?).unwrap_or(LoopStatus::Walking),
            walking: Diagnostics {
                tick: ControlStatus::from_code(code(u, 5)?).unwrap_or(ControlStatus::NotRun),
                wrench: values(u)?,
                barriers: values(u)?,
                clf_relaxations: values(u)?,
                qp_iterations: u.arbitrary()?,
                qp_status: QpStatus::from_code(code(u, 5)?).unwrap_or(QpStatus::NotRun),
            },
            robot: loop_diagnostics(u)?,
        },
        rejected: u.arbitrary()?,
        last_rejection: *u.choose(&rejections)?,
        cost: TickCost {
            counts: u.arbitrary()?,
        },
    })
}

/// Appends one piece of the stream.
fn piece(u: &mut Unstructured<'_>, stream: &mut Vec<u8>, sequence: &mut u32) -> Result<()> {
    *sequence = match u.int_in_range(0..=3u8)? {
        0 => sequence.wrapping_sub(u.int_in_range(0..=2)?),
        1 => u.arbitrary()?,
        _ => sequence.wrapping_add(1),
    };
    let mut frame: Vec<u8> = match u.int_in_range(0..=4u8)? {
        0 | 1 => encode(*sequence, &sensor_frame(u)?).to_vec(),
        2 => encode(*sequence, &Command::Reset).to_vec(),
        _ => encode(*sequence, &reply(u)?).to_vec(),
    };
    match u.int_in_range(0..=9u8)? {
        // Valid.
        0..=4 => {}
        // One bit flipped.
        5 => {
            let i = u.choose_index(frame.len())?;
            frame[i] ^= 1 << u.int_in_range(0..=7u8)?;
        }
        // Cut short (the delimiter kept, so the decoder sees a short frame).
        6 => {
            let keep = u.choose_index(frame.len())?;
            frame.truncate(keep);
            frame.push(DELIMITER);
        }
        // Delimiter lost: runs into the next piece.
        7 => {
            frame.pop();
        }
        // Doubled (the second copy is a repeat: out of order).
        8 => {
            let copy = frame.clone();
            frame.extend(copy);
        }
        // Raw bytes instead.
        _ => {
            let n = u.int_in_range(0..=600usize)?;
            frame = u.bytes(n.min(u.len()))?.to_vec();
        }
    }
    stream.extend(frame);
    Ok(())
}

/// Feeds `stream` to a decoder of `P` and checks its events.
fn check<P: Message + Copy>(stream: &[u8]) {
    let mut decoder = Decoder::<P>::new();
    let mut start = 0;
    let mut rejected = 0u32;
    let mut last: Option<u32> = None;
    for (i, &byte) in stream.iter().enumerate() {
        let event = decoder.push(byte);
        if byte != DELIMITER {
            assert!(event.is_none(), "an event before a delimiter");
            continue;
        }
        match event {
            Some(Event::Accepted { sequence, payload }) => {
                let received = &stream[start..=i];
                let again = encode(sequence, &payload);
                assert_eq!(
                    received,
                    &again[..],
                    "an accepted frame is not a valid frame"
                );
                if let Some(last) = last {
                    assert!(
                        (sequence.wrapping_sub(last) as i32) > 0,
                        "out of order accepted"
                    );
                }
                last = Some(sequence);
                assert_eq!(decoder.last_sequence(), Some(sequence));
            }
            Some(Event::Rejected(why)) => {
                rejected = rejected.saturating_add(1);
                assert_eq!(decoder.last_rejection(), Some(why));
            }
            None => {}
        }
        assert_eq!(decoder.rejected(), rejected, "rejections not counted");
        start = i + 1;
    }
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let mut stream = Vec::new();
    let mut sequence = 0u32;
    while !u.is_empty() && stream.len() < 8192 {
        if piece(&mut u, &mut stream, &mut sequence).is_err() {
            break;
        }
    }
    check::<control_tick::protocol::Uplink>(&stream);
    check::<Reply>(&stream);
});
