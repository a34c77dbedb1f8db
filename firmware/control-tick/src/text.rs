//! Text output for the golden run and the measurement report, without `core::fmt`: its
//! formatting machinery brings panicking paths into the image, which the firmware's link-time
//! panic check would then find.
//!
//! Owns the golden line format ([`golden_line`]); the golden file is [`GOLDEN_HEADER`], a
//! list of these, and a last line that says whether every reply came.

use crate::protocol::{Reply, crc32};

/// Where text goes: a UART, or a `Vec` on the host.
pub trait Sink {
    /// Writes one byte.
    fn put(&mut self, byte: u8);

    /// Writes a string's bytes.
    fn put_str(&mut self, s: &str) {
        for b in s.bytes() {
            self.put(b);
        }
    }
}

#[cfg(test)]
impl Sink for std::vec::Vec<u8> {
    fn put(&mut self, byte: u8) {
        self.push(byte);
    }
}

const HEX: &[u8; 16] = b"0123456789abcdef";

/// `v` as `digits` lower-case hexadecimal digits, most significant first.
pub fn hex<S: Sink>(sink: &mut S, v: u64, digits: u32) {
    for d in (0..digits.min(16)).rev() {
        // A nibble (0..=15) indexes the 16-entry table: no bounds check.
        sink.put(HEX[((v >> (4 * d)) & 0xF) as usize]);
    }
}

/// `v` in decimal.
pub fn decimal<S: Sink>(sink: &mut S, v: u64) {
    let mut digits = [0u8; 20];
    let mut n = 0;
    let mut rest = v;
    for slot in digits.iter_mut() {
        *slot = b'0' + (rest % 10) as u8;
        n += 1;
        rest /= 10;
        if rest == 0 {
            break;
        }
    }
    for &d in digits.iter().take(n).rev() {
        sink.put(d);
    }
}

/// The golden file's header line: what each column of [`golden_line`] is.
pub const GOLDEN_HEADER: &str = "amber2 firmware golden run: k answers status tick qp_status \
qp_iterations stance step supervisor frame touchdown u[6] crc32(output)\n";

/// One line of the golden run, for the reply to event `k`: `k`, then in decimal the codes of
/// what the reply answers, the loop's status, the walking tick's status, the QP's status, its
/// iterations, the stance leg, the step, the supervisor's state, the frame check and the
/// touchdown; then the bits of the six motor torques in hexadecimal, then the CRC-32 of the
/// whole output's wire bytes (every torque and diagnostic, bit for bit), then a newline. Bits,
/// not rounded decimals, so that a one-ulp change shows.
pub fn golden_line<S: Sink>(sink: &mut S, k: u32, reply: &Reply) {
    let out = &reply.output;
    let fields = [
        u64::from(k),
        reply.answers as u64,
        out.status as u64,
        out.walking.tick as u64,
        out.walking.qp_status as u64,
        u64::from(out.walking.qp_iterations),
        out.robot.stance as u64,
        u64::from(out.robot.step),
        u64::from(out.robot.supervisor_code()),
        out.robot.frame as u64,
        u64::from(out.robot.touchdown_code()),
    ];
    for (i, v) in fields.into_iter().enumerate() {
        if i > 0 {
            sink.put(b' ');
        }
        decimal(sink, v);
    }
    for v in &out.torques {
        sink.put(b' ');
        hex(sink, v.to_bits(), 16);
    }
    sink.put(b' ');
    hex(sink, u64::from(crc32(&out.to_bytes())), 8);
    sink.put(b'\n');
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        let mut s = std::vec::Vec::new();
        decimal(&mut s, 0);
        s.put(b' ');
        decimal(&mut s, 1_234_567_890_123);
        s.put(b' ');
        decimal(&mut s, u64::MAX);
        s.put(b' ');
        hex(&mut s, 0x3FF0_0000_0000_0000, 16);
        s.put(b' ');
        hex(&mut s, 0xABC, 4);
        assert_eq!(
            std::str::from_utf8(&s).unwrap(),
            "0 1234567890123 18446744073709551615 3ff0000000000000 0abc"
        );
    }
}
