//! Test material shared by the protocol's unit tests: sample payloads and raw frames.

use controller::robot::{
    FootContact, Imu, Leg, LimitActivity, SafetyCause, SensorFrame, SensorHealth, SupervisorState,
    TouchdownSource,
};
use heapless::Vec;

use super::*;

pub(super) fn sensor_frame(k: u32) -> SensorFrame {
    let f = f64::from(k);
    SensorFrame {
        sequence: k,
        time: 1e-3 * f,
        encoder_counts: core::array::from_fn(|i| 100 * i as i32 - 7 * k as i32),
        joint_rates: Some(core::array::from_fn(|i| -0.2 * i as f64 + f)),
        contact: [
            FootContact {
                heel: 120.5,
                toe: 3.0 + f,
            },
            FootContact {
                heel: 0.0,
                toe: -0.0,
            },
        ],
        imu: Some(Imu {
            pitch: 0.05 * f,
            pitch_rate: -1.25,
        }),
    }
}

pub(super) fn reply() -> Reply {
    Reply {
        echo: 41,
        answers: Answer::Frame,
        output: TickOutput {
            torques: [1.5, -2.25, 3.0, f64::MIN_POSITIVE, -0.0, 1e300],
            status: LoopStatus::SafeDamping,
            walking: Diagnostics {
                tick: ControlStatus::Fallback,
                wrench: [3.0, 280.0, -1.0],
                barriers: [0.1, 0.2, 0.3, 0.4, 0.5],
                clf_relaxations: [1e-9, 0.0, -1e-12],
                qp_iterations: 7,
                qp_status: QpStatus::MaxIterations,
            },
            robot: LoopDiagnostics {
                stance: Leg::Right,
                step: 12,
                tau: 0.125,
                supervisor: SupervisorState::SafeDamping {
                    cause: SafetyCause::TorsoPitch { pitch: 0.55 },
                },
                frame: FrameCheck::Accepted,
                touchdown: Some(TouchdownSource::WeightTransfer),
                feet: [
                    FootState {
                        loaded: true,
                        health: SensorHealth::Healthy,
                    },
                    FootState {
                        loaded: false,
                        health: SensorHealth::Dead,
                    },
                ],
                limits: LimitActivity {
                    saturated: 0b10_0001,
                    rate_limited: 0b00_0100,
                },
                rates: [0.5, -1.5, 2.0, 0.0, -0.0, 3.25],
            },
        },
        rejected: 3,
        last_rejection: Some(Rejection::OutOfOrder),
        cost: TickCost {
            counts: [610, 110, 41, 91, 121, 940, 9, 80],
        },
    }
}

pub(super) fn feed<M: Message>(d: &mut Decoder<M>, bytes: &[u8]) -> std::vec::Vec<Event<M>> {
    bytes.iter().filter_map(|&b| d.push(b)).collect()
}

/// A raw frame with an arbitrary header and payload bytes, CRC made right, then encoded.
pub(super) fn wire(kind: u8, length: u16, sequence: u32, payload: &[u8]) -> std::vec::Vec<u8> {
    let mut raw = std::vec![kind, VERSION];
    raw.extend_from_slice(&length.to_le_bytes());
    raw.extend_from_slice(&sequence.to_le_bytes());
    raw.extend_from_slice(payload);
    let crc = crc32(&raw);
    raw.extend_from_slice(&crc.to_le_bytes());
    let mut out = Vec::<u8, 1024>::new();
    assert!(cobs_encode(&raw, &mut out));
    let mut v = out.to_vec();
    v.push(0);
    v
}

pub(super) fn payload_bytes<M: Message>(p: &M) -> std::vec::Vec<u8> {
    let mut buf = [0u8; 512];
    let mut w = Writer::new(&mut buf);
    p.write_payload(&mut w);
    let n = w.len();
    buf[..n].to_vec()
}
