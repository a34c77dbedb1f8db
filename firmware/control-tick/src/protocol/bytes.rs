//! The field-level codec: [`Writer`] appends and [`Reader`] takes integers and `f64` bits in
//! little-endian order, neither of them able to panic.
//!
//! Owns: the byte order of every field and what happens at a buffer's end (a write dropped, a
//! read of zeros, each remembered). Does not own: which fields a payload has (`payload`) or
//! the frame around them (`frame`).

/// Appends fields to a byte buffer in wire order.
///
/// A write past the buffer's end is dropped and remembered, not a panic; [`encode`](super::encode) sizes its
/// buffer at compile time so that cannot happen for a payload that keeps its `LEN`.
pub struct Writer<'a> {
    buf: &'a mut [u8],
    len: usize,
    overflow: bool,
}

impl<'a> Writer<'a> {
    /// A writer at the start of `buf`.
    pub fn new(buf: &'a mut [u8]) -> Self {
        Self {
            buf,
            len: 0,
            overflow: false,
        }
    }

    /// Bytes written so far.
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// True if nothing has been written.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// True if a write did not fit.
    #[must_use]
    pub fn overflowed(&self) -> bool {
        self.overflow
    }

    /// Appends raw bytes.
    pub fn bytes(&mut self, bytes: &[u8]) {
        let end = self.len.saturating_add(bytes.len());
        match self.buf.get_mut(self.len..end) {
            Some(dst) => {
                for (d, s) in dst.iter_mut().zip(bytes) {
                    *d = *s;
                }
                self.len = end;
            }
            None => self.overflow = true,
        }
    }

    /// Appends a byte.
    pub fn u8(&mut self, v: u8) {
        self.bytes(&[v]);
    }

    /// Appends a `u16`, little-endian.
    pub fn u16(&mut self, v: u16) {
        self.bytes(&v.to_le_bytes());
    }

    /// Appends a `u32`, little-endian.
    pub fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }

    /// Appends an `i32`, two's complement, little-endian.
    pub fn i32(&mut self, v: i32) {
        self.bytes(&v.to_le_bytes());
    }

    /// Appends an `f64`'s bits, little-endian.
    pub fn f64(&mut self, v: f64) {
        self.bytes(&v.to_le_bytes());
    }

    /// Appends each `f64` in order.
    pub fn f64s(&mut self, values: &[f64]) {
        for v in values {
            self.f64(*v);
        }
    }
}

/// Reads fields from a byte buffer in wire order.
///
/// A read past the end yields zeros and is remembered; the [`Decoder`](super::Decoder) checks the length
/// before reading, so that cannot happen for a payload that keeps its `LEN`.
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
    overrun: bool,
}

impl<'a> Reader<'a> {
    /// A reader at the start of `buf`.
    #[must_use]
    pub fn new(buf: &'a [u8]) -> Self {
        Self {
            buf,
            pos: 0,
            overrun: false,
        }
    }

    /// Bytes consumed so far.
    #[must_use]
    pub fn position(&self) -> usize {
        self.pos
    }

    /// True if a read ran past the end.
    #[must_use]
    pub fn overran(&self) -> bool {
        self.overrun
    }

    /// The next `N` bytes.
    pub fn array<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        let end = self.pos.saturating_add(N);
        match self.buf.get(self.pos..end) {
            Some(src) => {
                for (d, s) in out.iter_mut().zip(src) {
                    *d = *s;
                }
                self.pos = end;
            }
            None => self.overrun = true,
        }
        out
    }

    /// The next byte.
    pub fn u8(&mut self) -> u8 {
        let [b] = self.array::<1>();
        b
    }

    /// The next `u16`, little-endian.
    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.array())
    }

    /// The next `u32`, little-endian.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.array())
    }

    /// The next `i32`, two's complement, little-endian.
    pub fn i32(&mut self) -> i32 {
        i32::from_le_bytes(self.array())
    }

    /// The next `f64`, from its little-endian bits.
    // Out of line: the sensor frame reads its numbers from several places.
    #[inline(never)]
    pub fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.array())
    }

    /// The next `N` `f64`s.
    pub fn f64s<const N: usize>(&mut self) -> [f64; N] {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.f64();
        }
        out
    }
}
