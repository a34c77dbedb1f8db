//! Fuzz target for the serial protocol's receiving end (`control_tick::protocol::Decoder`),
//! the code the firmware runs on every byte the plant sends and the host on every reply.
//!
//! The input is a stream of pieces: valid state or reply frames (every field drawn, NaN and
//! infinities included, sequence numbers in or out of order), those frames with a bit
//! flipped, cut short, doubled or run together without a delimiter, and raw bytes. It is fed
//! to a state decoder and a reply decoder byte by byte.
//!
//! Checked on every input: no panic; every accepted frame is exactly a valid frame: encoding
//! its payload again with its sequence number gives back, byte for byte, what was received
//! up to its delimiter (so nothing corrupt is ever acted on); accepted sequence numbers rise
//! in serial-number order; `rejected()` counts every rejection reported; memory stays one
//! frame (the decoder holds no more than `MAX_ENCODED` bytes, by its type).
#![no_main]

use control_tick::protocol::{
    ControlStatus, DELIMITER, Decoder, Diagnostics, Event, Payload, QpStatus, Rejection, Reply,
    State, TickCost, encode,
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

fn state(u: &mut Unstructured<'_>) -> Result<State> {
    Ok(State {
        time: value(u)?,
        q: values(u)?,
        qd: values(u)?,
        step: u.arbitrary()?,
        q_plus: values(u)?,
    })
}

fn reply(u: &mut Unstructured<'_>) -> Result<Reply> {
    let statuses = [
        ControlStatus::Solved,
        ControlStatus::Fallback,
        ControlStatus::InvalidState,
        ControlStatus::Rejected,
        ControlStatus::Held,
        ControlStatus::OutsideDomain,
        ControlStatus::UngroundedWrench,
    ];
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
    ];
    let qp = [
        QpStatus::Solved,
        QpStatus::Infeasible,
        QpStatus::MaxIterations,
        QpStatus::NotStrictlyConvex,
        QpStatus::NumericalError,
        QpStatus::InvalidInput,
        QpStatus::NotRun,
    ];
    Ok(Reply {
        echo: u.arbitrary()?,
        torques: values(u)?,
        status: *u.choose(&statuses)?,
        diagnostics: Diagnostics {
            wrench: values(u)?,
            barriers: values(u)?,
            clf_relaxations: values(u)?,
            qp_iterations: u.arbitrary()?,
            qp_status: *u.choose(&qp)?,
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
    let mut frame: Vec<u8> = if u.arbitrary()? {
        encode(*sequence, &state(u)?).to_vec()
    } else {
        encode(*sequence, &reply(u)?).to_vec()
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
fn check<P: Payload + Copy>(stream: &[u8]) {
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
    check::<State>(&stream);
    check::<Reply>(&stream);
});
