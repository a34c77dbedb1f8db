//! Consistent-overhead byte stuffing (Cheshire and Baker): a frame's bytes without a single
//! 0x00, so that 0x00 can end every frame on the wire.
//!
//! Owns: [`cobs_encode`] and [`cobs_decode`] and their validity rules. Does not own: the
//! delimiter and the frame sizes (`protocol`'s constants) or what is encoded (`frame`).

use heapless::Vec;

/// COBS-encodes `raw` into `out` (no delimiter). False if `out` is too small.
pub fn cobs_encode<const CAP: usize>(raw: &[u8], out: &mut Vec<u8, CAP>) -> bool {
    out.clear();
    let mut code_at = 0;
    let mut code: u8 = 1;
    let mut ok = out.push(0).is_ok();
    for &b in raw {
        if b != 0 {
            ok &= out.push(b).is_ok();
            code += 1;
        }
        if b == 0 || code == 0xFF {
            if let Some(slot) = out.get_mut(code_at) {
                *slot = code;
            }
            code_at = out.len();
            ok &= out.push(0).is_ok();
            code = 1;
        }
    }
    if let Some(slot) = out.get_mut(code_at) {
        *slot = code;
    }
    ok
}

/// Decodes COBS `encoded` (no delimiter) into `out`; `None` if it is not valid COBS or does
/// not fit. Returns the decoded length.
pub fn cobs_decode(encoded: &[u8], out: &mut [u8]) -> Option<usize> {
    let mut len = 0;
    let mut rest = encoded;
    while let Some((&code, tail)) = rest.split_first() {
        if code == 0 {
            return None;
        }
        let run = usize::from(code - 1);
        let block = tail.get(..run)?;
        rest = tail.get(run..)?;
        let dst = out.get_mut(len..len + run)?;
        for (d, &s) in dst.iter_mut().zip(block) {
            if s == 0 {
                return None;
            }
            *d = s;
        }
        len += run;
        // A block shorter than 254 stands for its bytes and then a zero, except at the end.
        if code != 0xFF && !rest.is_empty() {
            *out.get_mut(len)? = 0;
            len += 1;
        }
    }
    Some(len)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cobs_known_vectors() {
        // The examples of Cheshire and Baker's COBS paper and its usual test table.
        let cases: [(&[u8], &[u8]); 5] = [
            (&[0x00], &[0x01, 0x01]),
            (&[0x00, 0x00], &[0x01, 0x01, 0x01]),
            (&[0x11, 0x22, 0x00, 0x33], &[0x03, 0x11, 0x22, 0x02, 0x33]),
            (&[0x11, 0x22, 0x33, 0x44], &[0x05, 0x11, 0x22, 0x33, 0x44]),
            (&[0x11, 0x00, 0x00, 0x00], &[0x02, 0x11, 0x01, 0x01, 0x01]),
        ];
        for (raw, encoded) in cases {
            let mut out = Vec::<u8, 64>::new();
            assert!(cobs_encode(raw, &mut out));
            assert_eq!(&out[..], encoded, "{raw:?}");
            let mut back = [0u8; 64];
            let n = cobs_decode(encoded, &mut back).unwrap();
            assert_eq!(&back[..n], raw);
        }
        // 254 non-zero bytes fill one 0xFF block exactly; 255 need a second block.
        for len in [253usize, 254, 255, 256, 508, 509] {
            let raw: std::vec::Vec<u8> = (0..len).map(|i| (i % 255 + 1) as u8).collect();
            let mut out = Vec::<u8, 1024>::new();
            assert!(cobs_encode(&raw, &mut out));
            assert!(out.iter().all(|&b| b != 0));
            assert!(out.len() <= len + len / 254 + 2);
            let mut back = [0u8; 1024];
            let n = cobs_decode(&out, &mut back).unwrap();
            assert_eq!(&back[..n], &raw[..], "{len}");
        }
    }

    #[test]
    fn cobs_encode_reports_a_small_buffer() {
        let mut out = Vec::<u8, 4>::new();
        assert!(!cobs_encode(&[1, 2, 3, 4, 5], &mut out));
    }
}
