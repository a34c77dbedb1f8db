//! Test material shared by the protocol's unit tests: sample payloads and raw frames.

use heapless::Vec;

use super::*;

pub(super) fn state(k: u32) -> State {
    let f = f64::from(k);
    State {
        time: 1e-3 * f,
        q: core::array::from_fn(|i| 0.1 * i as f64 - 0.01 * f),
        qd: core::array::from_fn(|i| -0.2 * i as f64 + f),
        step: k / 7,
        q_plus: core::array::from_fn(|i| 0.05 * i as f64),
    }
}

pub(super) fn reply() -> Reply {
    Reply {
        echo: 41,
        torques: [1.5, -2.25, 3.0, f64::MIN_POSITIVE, -0.0, 1e300],
        status: ControlStatus::Fallback,
        diagnostics: Diagnostics {
            wrench: [3.0, 280.0, -1.0],
            barriers: [0.1, 0.2, 0.3, 0.4, 0.5],
            clf_relaxations: [1e-9, 0.0, -1e-12],
            qp_iterations: 7,
            qp_status: QpStatus::MaxIterations,
        },
        rejected: 3,
        last_rejection: Some(Rejection::OutOfOrder),
        cost: TickCost {
            counts: [610, 110, 41, 91, 121, 940, 9],
        },
    }
}

pub(super) fn feed<P: Payload>(d: &mut Decoder<P>, bytes: &[u8]) -> std::vec::Vec<Event<P>> {
    bytes.iter().filter_map(|&b| d.push(b)).collect()
}

/// A raw frame with an arbitrary header and payload bytes, CRC made right, then encoded.
pub(super) fn wire(kind: u8, length: u16, sequence: u32, payload: &[u8]) -> std::vec::Vec<u8> {
    let mut raw = std::vec![kind];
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

pub(super) fn payload_bytes<P: Payload>(p: &P) -> std::vec::Vec<u8> {
    let mut buf = [0u8; 512];
    let mut w = Writer::new(&mut buf);
    p.write(&mut w);
    let n = w.len();
    buf[..n].to_vec()
}
