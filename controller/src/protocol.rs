//! The framed binary protocol between the plant (host) and the controller (MCU): the byte
//! layout of every frame, its CRC and its framing, in one place both sides compile.
//!
//! Owns: the wire format (header, payloads, CRC-32, COBS), the rules by which a receiver
//! rejects a frame (and the names of those reasons), and the reply's diagnostics payload.
//! Does not own: how bytes are moved (the firmware's UART driver, the host's QEMU link) or
//! what the controller computes from a state.
//!
//! # Frame layout
//!
//! A frame is `COBS(header ‖ payload ‖ crc) ‖ 0x00`. Before COBS encoding:
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 1 | kind: [`State::KIND`] (`0x53`, host → MCU) or [`Reply::KIND`] (`0x52`, MCU → host) |
//! | 1 | 2 | payload length, `u16` little-endian |
//! | 3 | 4 | sequence number, `u32` little-endian (each sender counts its own frames) |
//! | 7 | `length` | payload ([`State`] or [`Reply`]) |
//! | 7 + length | 4 | CRC-32 (ISO-HDLC: reflected 0x04C11DB7, init and xor-out `0xFFFF_FFFF`) of bytes `0 .. 7 + length`, little-endian |
//!
//! Every `f64` is its IEEE-754 bits in little-endian order, so both sides see bit-identical
//! values (NaN payloads included); every integer is little-endian.
//!
//! COBS removes every 0x00 from the frame, so a 0x00 on the wire always ends a frame: after
//! garbage, a lost byte or a restart the receiver is back in step at the next 0x00. Runs of
//! 0x00 (empty frames) are idle line and ignored.
//!
//! # Rejection
//!
//! A [`Decoder`] hands a frame's payload on only if it decodes, is long enough, has the right
//! CRC, kind and length, its enumerated fields hold known codes, and its sequence number is
//! newer than the last accepted one (serial-number order, so the counter may wrap). Anything
//! else is a [`Rejection`], counted, and its bytes are dropped: a rejected frame is never
//! acted on.

use core::fmt;
use core::marker::PhantomData;

use heapless::Vec;

/// Bytes before the payload: kind, length, sequence.
pub const HEADER_LEN: usize = 7;
/// Bytes of the CRC-32 after the payload.
pub const CRC_LEN: usize = 4;
/// The largest frame before COBS encoding (header, payload and CRC) any receiver accepts.
pub const MAX_RAW: usize = 256;
/// The largest COBS-encoded frame, without its delimiter: COBS adds one byte per 254 and
/// one more.
pub const MAX_ENCODED: usize = MAX_RAW + MAX_RAW / 254 + 2;
/// The largest frame on the wire, delimiter included.
pub const MAX_WIRE: usize = MAX_ENCODED + 1;
/// The byte that ends every frame.
pub const DELIMITER: u8 = 0x00;

/// Joint-space coordinates on the wire: (p_x, p_z, θ_sf, θ_sa, θ_sk, θ_sh, θ_nsh, θ_nsk, θ_nsa).
pub const COORDINATES: usize = 9;
/// Actuated joints: one torque each.
pub const JOINTS: usize = 6;

/// A frame's payload: its kind byte, its exact length, and how it is written and read.
///
/// `write` must write exactly `LEN` bytes and `read` must consume exactly `LEN` (the codec's
/// tests check both for every payload).
pub trait Payload: Sized {
    /// The kind byte that opens a frame of this payload.
    const KIND: u8;
    /// The payload's exact length in bytes.
    const LEN: usize;
    /// Appends the payload's fields in wire order.
    fn write(&self, w: &mut Writer<'_>);
    /// Reads the payload's fields in wire order; `None` if an enumerated field holds an
    /// unknown code.
    fn read(r: &mut Reader<'_>) -> Option<Self>;
}

/// Host → MCU: the measured state of one control tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Plant time, s.
    pub time: f64,
    /// q, in the coordinate order of [`COORDINATES`].
    pub q: [f64; COORDINATES],
    /// q̇, same order.
    pub qd: [f64; COORDINATES],
    /// Index of the current step (0 for the first).
    pub step: u32,
    /// q⁺: the configuration latched at the start of the current step.
    pub q_plus: [f64; COORDINATES],
}

impl State {
    /// A state with every field zero.
    #[must_use]
    pub const fn zeroed() -> Self {
        Self {
            time: 0.0,
            q: [0.0; COORDINATES],
            qd: [0.0; COORDINATES],
            step: 0,
            q_plus: [0.0; COORDINATES],
        }
    }
}

impl Payload for State {
    const KIND: u8 = 0x53;
    const LEN: usize = 8 + 3 * 8 * COORDINATES + 4;

    fn write(&self, w: &mut Writer<'_>) {
        w.f64(self.time);
        w.f64s(&self.q);
        w.f64s(&self.qd);
        w.u32(self.step);
        w.f64s(&self.q_plus);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        Some(Self {
            time: r.f64(),
            q: r.f64s(),
            qd: r.f64s(),
            step: r.u32(),
            q_plus: r.f64s(),
        })
    }
}

/// What the controller made of a tick, as the reply reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum ControlStatus {
    /// Torques from a solved QP.
    Solved = 0,
    /// The QP did not solve; the torques are the controller's documented fallback.
    Fallback = 1,
    /// The state was not finite; the torques are the controller's documented safe value.
    InvalidState = 2,
    /// This reply answers a rejected frame: nothing was computed, and the torques and
    /// diagnostics are those of the last accepted frame (the command still in force).
    Rejected = 3,
    /// The controller could compute no torques (neither its QP nor its fallback solved);
    /// the torques are its last ones, held.
    Held = 4,
    /// The state was outside the model's domain (swing sole in the ground, a knee past its
    /// range) or its step latch was not this step's; the torques are the last ones, held.
    OutsideDomain = 5,
    /// The QP asked the ground for a wrench it cannot give (too little normal force, past
    /// the friction cone, the centre of pressure off the sole); the last torques, held.
    UngroundedWrench = 6,
}

impl ControlStatus {
    /// The status for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Solved),
            1 => Some(Self::Fallback),
            2 => Some(Self::InvalidState),
            3 => Some(Self::Rejected),
            4 => Some(Self::Held),
            5 => Some(Self::OutsideDomain),
            6 => Some(Self::UngroundedWrench),
            _ => None,
        }
    }
}

/// The QP's outcome as a wire code: qp-lite's [`Status`](qp_lite::Status) without its facts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum QpStatus {
    /// Solved.
    Solved = 0,
    /// Infeasible.
    Infeasible = 1,
    /// The iteration cap was reached.
    MaxIterations = 2,
    /// Not strictly convex on the equalities' null space.
    NotStrictlyConvex = 3,
    /// Round-off broke an invariant.
    NumericalError = 4,
    /// NaN/Inf or asymmetric data.
    InvalidInput = 5,
    /// No QP was solved this tick.
    NotRun = 255,
}

impl QpStatus {
    /// The status for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            0 => Some(Self::Solved),
            1 => Some(Self::Infeasible),
            2 => Some(Self::MaxIterations),
            3 => Some(Self::NotStrictlyConvex),
            4 => Some(Self::NumericalError),
            5 => Some(Self::InvalidInput),
            255 => Some(Self::NotRun),
            _ => None,
        }
    }
}

impl From<qp_lite::Status> for QpStatus {
    fn from(status: qp_lite::Status) -> Self {
        match status {
            qp_lite::Status::Solved => Self::Solved,
            qp_lite::Status::Infeasible(_) => Self::Infeasible,
            qp_lite::Status::MaxIterations => Self::MaxIterations,
            qp_lite::Status::NotStrictlyConvex { .. } => Self::NotStrictlyConvex,
            qp_lite::Status::NumericalError(_) => Self::NumericalError,
            // InvalidInput and any status qp-lite adds later.
            _ => Self::InvalidInput,
        }
    }
}

/// The tick's diagnostics. This struct, its `write` and its `read` are the one place its
/// fields are defined: add a field in all three and [`Diagnostics::LEN`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diagnostics {
    /// Contact wrench on the stance foot (F^fx, F^fz, F^my), N and N·m.
    pub wrench: [f64; 3],
    /// The five barriers' margins h − k (CBF1 … CBF5; negative: outside the safe set).
    pub barriers: [f64; 5],
    /// The three CLF relaxations δ.
    pub clf_relaxations: [f64; 3],
    /// Active-set changes of the QP solve.
    pub qp_iterations: u32,
    /// The QP's outcome.
    pub qp_status: QpStatus,
}

impl Diagnostics {
    /// Length of the diagnostics on the wire.
    pub const LEN: usize = 8 * (3 + 5 + 3) + 4 + 1;

    /// Zero values, QP not run.
    #[must_use]
    pub const fn empty() -> Self {
        Self {
            wrench: [0.0; 3],
            barriers: [0.0; 5],
            clf_relaxations: [0.0; 3],
            qp_iterations: 0,
            qp_status: QpStatus::NotRun,
        }
    }

    fn write(&self, w: &mut Writer<'_>) {
        w.f64s(&self.wrench);
        w.f64s(&self.barriers);
        w.f64s(&self.clf_relaxations);
        w.u32(self.qp_iterations);
        w.u8(self.qp_status as u8);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        Some(Self {
            wrench: r.f64s(),
            barriers: r.f64s(),
            clf_relaxations: r.f64s(),
            qp_iterations: r.u32(),
            qp_status: QpStatus::from_code(r.u8())?,
        })
    }
}

/// What the tick a reply answers cost on the MCU, part by part, as the firmware's SysTick
/// probe counted it. This struct, its `write` and its `read` are the one place its layout is
/// defined.
///
/// Counts are SysTick counts of the core clock: cycles on silicon; under QEMU's
/// `-icount shift=0` on mps2-an500, where SysTick counts at 25 MHz of virtual time and each
/// instruction takes 1 ns, one count is 40 instructions. All zero when the image does not
/// measure, and in the reply to a rejected frame (no tick ran).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TickCost {
    /// Counts per part, in the order of [`TickCost::PARTS`].
    pub counts: [u32; TickCost::PART_COUNT],
}

impl TickCost {
    /// Number of parts.
    pub const PART_COUNT: usize = 7;
    /// The parts of a tick, in wire order: the model (D, H, q̈ in ū), the outputs and their
    /// accelerations, the CLF rows, the CBF rows, the rest of the QP's assembly, its solve,
    /// and what follows (fallback, report).
    pub const PARTS: [&'static str; TickCost::PART_COUNT] = [
        "model",
        "outputs",
        "clfs",
        "cbfs",
        "qp_assembly",
        "qp_solve",
        "finish",
    ];
    /// Length on the wire.
    pub const LEN: usize = 4 * Self::PART_COUNT;
    /// Nothing measured.
    pub const NONE: Self = Self {
        counts: [0; Self::PART_COUNT],
    };

    /// The whole tick: every part's counts, summed.
    #[must_use]
    pub fn total(&self) -> u64 {
        self.counts.iter().map(|&c| u64::from(c)).sum()
    }

    fn write(&self, w: &mut Writer<'_>) {
        for &c in &self.counts {
            w.u32(c);
        }
    }

    fn read(r: &mut Reader<'_>) -> Self {
        Self {
            counts: core::array::from_fn(|_| r.u32()),
        }
    }
}

/// MCU → host: the answer to one received frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reply {
    /// Sequence number of the state frame these torques answer (for a rejected frame: of
    /// the last accepted one; 0 before any).
    pub echo: u32,
    /// Joint torques (θ_sa … θ_nsa order), N·m.
    pub torques: [f64; JOINTS],
    /// What the controller made of the tick, or [`ControlStatus::Rejected`].
    pub status: ControlStatus,
    /// The tick's diagnostics.
    pub diagnostics: Diagnostics,
    /// Frames the MCU has rejected since it started.
    pub rejected: u32,
    /// Why the most recent rejected frame was rejected (`None` if none was).
    pub last_rejection: Option<Rejection>,
    /// What computing these torques cost on the MCU ([`TickCost::NONE`] for a rejected
    /// frame, or an image that does not measure).
    pub cost: TickCost,
}

impl Payload for Reply {
    const KIND: u8 = 0x52;
    const LEN: usize = 4 + 8 * JOINTS + 1 + Diagnostics::LEN + 4 + 1 + TickCost::LEN;

    fn write(&self, w: &mut Writer<'_>) {
        w.u32(self.echo);
        w.f64s(&self.torques);
        w.u8(self.status as u8);
        self.diagnostics.write(w);
        w.u32(self.rejected);
        w.u8(self.last_rejection.map_or(0, |r| r as u8));
        self.cost.write(w);
    }

    fn read(r: &mut Reader<'_>) -> Option<Self> {
        let echo = r.u32();
        let torques = r.f64s();
        let status = ControlStatus::from_code(r.u8())?;
        let diagnostics = Diagnostics::read(r)?;
        let rejected = r.u32();
        let last_rejection = match r.u8() {
            0 => None,
            code => Some(Rejection::from_code(code)?),
        };
        let cost = TickCost::read(r);
        Some(Self {
            echo,
            torques,
            status,
            diagnostics,
            rejected,
            last_rejection,
            cost,
        })
    }
}

/// Why a receiver dropped a frame. The discriminant is the wire code (0 means "none").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[non_exhaustive]
pub enum Rejection {
    /// The bytes between two delimiters are not valid COBS.
    Encoding = 1,
    /// Too few bytes for a header and a CRC.
    Short = 2,
    /// More bytes arrived before a delimiter than any frame can have.
    Oversized = 3,
    /// The CRC does not match: the frame was corrupted.
    Crc = 4,
    /// The kind byte is not the one this receiver expects.
    Kind = 5,
    /// The length field disagrees with the bytes received or with the kind's payload length.
    Length = 6,
    /// An enumerated field holds an unknown code.
    Field = 7,
    /// The sequence number is not newer than the last accepted frame's (a repeat or a
    /// frame that arrived late).
    OutOfOrder = 8,
}

impl Rejection {
    /// The rejection for a wire code, if it is one.
    #[must_use]
    pub const fn from_code(code: u8) -> Option<Self> {
        match code {
            1 => Some(Self::Encoding),
            2 => Some(Self::Short),
            3 => Some(Self::Oversized),
            4 => Some(Self::Crc),
            5 => Some(Self::Kind),
            6 => Some(Self::Length),
            7 => Some(Self::Field),
            8 => Some(Self::OutOfOrder),
            _ => None,
        }
    }
}

impl fmt::Display for Rejection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Encoding => "invalid COBS encoding",
            Self::Short => "frame shorter than header and CRC",
            Self::Oversized => "frame longer than the largest accepted",
            Self::Crc => "CRC mismatch",
            Self::Kind => "unexpected frame kind",
            Self::Length => "length field disagrees with the frame",
            Self::Field => "unknown code in an enumerated field",
            Self::OutOfOrder => "sequence number not newer than the last accepted",
        })
    }
}

/// Appends fields to a byte buffer in wire order.
///
/// A write past the buffer's end is dropped and remembered, not a panic; [`encode`] sizes its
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
/// A read past the end yields zeros and is remembered; the [`Decoder`] checks the length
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

    /// The next `f64`, from its little-endian bits.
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

const CRC_TABLE: [u32; 256] = crc_table();

const fn crc_table() -> [u32; 256] {
    let mut table = [0u32; 256];
    let mut i = 0;
    while i < 256 {
        let mut c = i as u32;
        let mut bit = 0;
        while bit < 8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
            bit += 1;
        }
        table[i] = c;
        i += 1;
    }
    table
}

/// CRC-32/ISO-HDLC (the zlib and Ethernet CRC) of `bytes`, by a 256-entry table: one
/// lookup per byte, because the bit-serial form costs about ten times as many instructions
/// per frame on the MCU.
#[must_use]
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFF_u32;
    for &b in bytes {
        // An index of type u8 into a 256-entry table: no bounds check is emitted.
        crc = CRC_TABLE[usize::from((crc as u8) ^ b)] ^ (crc >> 8);
    }
    !crc
}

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

/// One frame, ready to send: COBS-encoded, delimiter included.
pub type WireFrame = Vec<u8, MAX_WIRE>;

/// Encodes `payload` as a complete frame with `sequence`, delimiter included.
///
/// Cannot fail for a payload that writes its `LEN` bytes: the sizes are checked when this
/// function is compiled for `P`. (Were a payload to write more, the frame would come out
/// empty, which every receiver ignores as idle line.)
#[must_use]
pub fn encode<P: Payload>(sequence: u32, payload: &P) -> WireFrame {
    const {
        assert!(HEADER_LEN + P::LEN + CRC_LEN <= MAX_RAW);
        assert!(P::LEN <= u16::MAX as usize);
    }
    let mut raw = [0u8; MAX_RAW];
    let mut w = Writer::new(&mut raw);
    w.u8(P::KIND);
    w.u16(P::LEN as u16);
    w.u32(sequence);
    payload.write(&mut w);
    let body_len = w.len();
    let overflow = w.overflowed();
    let crc = crc32(raw.get(..body_len).unwrap_or(&[]));
    let mut w = Writer::new(raw.get_mut(body_len..).unwrap_or(&mut []));
    w.u32(crc);
    let crc_fits = !w.overflowed();
    let mut frame = WireFrame::new();
    let encoded = cobs_encode(raw.get(..body_len + CRC_LEN).unwrap_or(&[]), &mut frame);
    if overflow || !crc_fits || !encoded || frame.push(DELIMITER).is_err() {
        frame.clear();
    }
    frame
}

/// Checks one decoded frame (header ‖ payload ‖ CRC) and reads its payload; the sequence
/// order is the [`Decoder`]'s business.
pub fn parse<P: Payload>(raw: &[u8]) -> Result<(u32, P), Rejection> {
    if raw.len() < HEADER_LEN + CRC_LEN {
        return Err(Rejection::Short);
    }
    let (body, crc) = raw.split_at(raw.len() - CRC_LEN);
    if crc32(body) != Reader::new(crc).u32() {
        return Err(Rejection::Crc);
    }
    let mut r = Reader::new(body);
    if r.u8() != P::KIND {
        return Err(Rejection::Kind);
    }
    let length = usize::from(r.u16());
    let sequence = r.u32();
    if length != P::LEN || body.len() != HEADER_LEN + length {
        return Err(Rejection::Length);
    }
    let payload = P::read(&mut r).ok_or(Rejection::Field)?;
    if r.overran() || r.position() != body.len() {
        // Only a payload whose read disagrees with its LEN gets here.
        return Err(Rejection::Length);
    }
    Ok((sequence, payload))
}

/// What a [`Decoder`] made of a completed frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event<P> {
    /// A frame passed every check: act on it.
    Accepted {
        /// Its sequence number.
        sequence: u32,
        /// Its payload.
        payload: P,
    },
    /// A frame was dropped, for this reason; it has been counted.
    Rejected(Rejection),
}

/// The receiving end for frames of payload `P`: feed it bytes as they arrive, one at a time,
/// and it reports each frame when its delimiter arrives. Constant memory (one encoded frame),
/// no allocation, constant work per byte except at a delimiter.
pub struct Decoder<P> {
    buf: Vec<u8, MAX_ENCODED>,
    overflowed: bool,
    last_sequence: Option<u32>,
    rejected: u32,
    last_rejection: Option<Rejection>,
    payload: PhantomData<P>,
}

impl<P: Payload> Default for Decoder<P> {
    fn default() -> Self {
        Self::new()
    }
}

impl<P: Payload> Decoder<P> {
    /// A decoder that has seen nothing.
    #[must_use]
    pub const fn new() -> Self {
        Self {
            buf: Vec::new(),
            overflowed: false,
            last_sequence: None,
            rejected: 0,
            last_rejection: None,
            payload: PhantomData,
        }
    }

    /// Frames rejected so far (saturating).
    #[must_use]
    pub fn rejected(&self) -> u32 {
        self.rejected
    }

    /// Why the most recent rejected frame was rejected.
    #[must_use]
    pub fn last_rejection(&self) -> Option<Rejection> {
        self.last_rejection
    }

    /// The sequence number of the last accepted frame.
    #[must_use]
    pub fn last_sequence(&self) -> Option<u32> {
        self.last_sequence
    }

    /// Takes one received byte; at a delimiter that ends a non-empty frame, says what the
    /// frame was.
    pub fn push(&mut self, byte: u8) -> Option<Event<P>> {
        if byte != DELIMITER {
            if !self.overflowed && self.buf.push(byte).is_err() {
                // Drop everything up to the next delimiter, then report once.
                self.overflowed = true;
            }
            return None;
        }
        if self.buf.is_empty() && !self.overflowed {
            return None;
        }
        let event = match self.finish() {
            Ok((sequence, payload)) => Event::Accepted { sequence, payload },
            Err(why) => {
                self.rejected = self.rejected.saturating_add(1);
                self.last_rejection = Some(why);
                Event::Rejected(why)
            }
        };
        self.buf.clear();
        self.overflowed = false;
        Some(event)
    }

    fn finish(&mut self) -> Result<(u32, P), Rejection> {
        if self.overflowed {
            return Err(Rejection::Oversized);
        }
        let mut raw = [0u8; MAX_RAW];
        let len = cobs_decode(&self.buf, &mut raw).ok_or(Rejection::Encoding)?;
        let (sequence, payload) = parse::<P>(raw.get(..len).unwrap_or(&[]))?;
        if let Some(last) = self.last_sequence {
            // Serial-number order (RFC 1982): newer means ahead by less than half the range.
            if (sequence.wrapping_sub(last) as i32) <= 0 {
                return Err(Rejection::OutOfOrder);
            }
        }
        self.last_sequence = Some(sequence);
        Ok((sequence, payload))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(k: u32) -> State {
        let f = f64::from(k);
        State {
            time: 1e-3 * f,
            q: core::array::from_fn(|i| 0.1 * i as f64 - 0.01 * f),
            qd: core::array::from_fn(|i| -0.2 * i as f64 + f),
            step: k / 7,
            q_plus: core::array::from_fn(|i| 0.05 * i as f64),
        }
    }

    fn reply() -> Reply {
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

    fn feed<P: Payload>(d: &mut Decoder<P>, bytes: &[u8]) -> std::vec::Vec<Event<P>> {
        bytes.iter().filter_map(|&b| d.push(b)).collect()
    }

    /// A raw frame with an arbitrary header and payload bytes, CRC made right, then encoded.
    fn wire(kind: u8, length: u16, sequence: u32, payload: &[u8]) -> std::vec::Vec<u8> {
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

    fn payload_bytes<P: Payload>(p: &P) -> std::vec::Vec<u8> {
        let mut buf = [0u8; 512];
        let mut w = Writer::new(&mut buf);
        p.write(&mut w);
        let n = w.len();
        buf[..n].to_vec()
    }

    #[test]
    fn crc32_check_value() {
        // The catalogued check value of CRC-32/ISO-HDLC.
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
    }

    #[test]
    fn payloads_write_and_read_exactly_their_length() {
        assert_eq!(payload_bytes(&state(3)).len(), State::LEN);
        assert_eq!(payload_bytes(&reply()).len(), Reply::LEN);
        let mut buf = [0u8; 256];
        let mut w = Writer::new(&mut buf);
        Diagnostics::empty().write(&mut w);
        assert_eq!(w.len(), Diagnostics::LEN);
        let bytes = payload_bytes(&reply());
        let mut r = Reader::new(&bytes);
        assert_eq!(Reply::read(&mut r), Some(reply()));
        assert_eq!(r.position(), Reply::LEN);
    }

    #[test]
    fn f64_fields_are_little_endian_bits() {
        let mut s = State::zeroed();
        s.time = 1.0;
        s.q[0] = f64::from_bits(0x7FF8_0000_0000_1234);
        let bytes = payload_bytes(&s);
        assert_eq!(&bytes[..8], &1.0f64.to_bits().to_le_bytes());
        assert_eq!(&bytes[8..16], &[0x34, 0x12, 0, 0, 0, 0, 0xF8, 0x7F]);
        let mut d = Decoder::<State>::new();
        let events = feed(&mut d, &encode(1, &s));
        let Event::Accepted { payload, .. } = events[0] else {
            panic!("{events:?}")
        };
        assert_eq!(payload.q[0].to_bits(), 0x7FF8_0000_0000_1234);
    }

    #[test]
    fn frame_layout_is_as_documented() {
        let frame = encode(0x0102_0304, &state(5));
        assert_eq!(frame.last(), Some(&0));
        assert!(frame[..frame.len() - 1].iter().all(|&b| b != 0));
        let mut raw = [0u8; MAX_RAW];
        let n = cobs_decode(&frame[..frame.len() - 1], &mut raw).unwrap();
        assert_eq!(n, HEADER_LEN + State::LEN + CRC_LEN);
        assert_eq!(raw[0], 0x53);
        assert_eq!(u16::from_le_bytes([raw[1], raw[2]]) as usize, State::LEN);
        assert_eq!(&raw[3..7], &[4, 3, 2, 1]);
        assert_eq!(&raw[7..7 + State::LEN], &payload_bytes(&state(5))[..]);
        let crc = u32::from_le_bytes(raw[n - 4..n].try_into().unwrap());
        assert_eq!(crc, crc32(&raw[..n - 4]));
    }

    #[test]
    fn round_trip_both_directions() {
        let mut d = Decoder::<State>::new();
        for k in 1..50 {
            let events = feed(&mut d, &encode(k, &state(k)));
            assert_eq!(
                events,
                [Event::Accepted {
                    sequence: k,
                    payload: state(k)
                }]
            );
        }
        assert_eq!(d.rejected(), 0);
        let mut d = Decoder::<Reply>::new();
        assert_eq!(
            feed(&mut d, &encode(9, &reply())),
            [Event::Accepted {
                sequence: 9,
                payload: reply()
            }]
        );
    }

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

    #[test]
    fn every_rejection_is_counted_and_named() {
        let good = payload_bytes(&state(1));
        let n = State::LEN as u16;
        let mut d = Decoder::<State>::new();
        let expect = |d: &mut Decoder<State>, bytes: &[u8], why: Rejection, count: u32| {
            assert_eq!(feed(d, bytes), [Event::Rejected(why)], "{why:?}");
            assert_eq!(d.rejected(), count);
            assert_eq!(d.last_rejection(), Some(why));
        };
        // A zero code byte cannot appear inside COBS data; 0x05 promises four more bytes.
        expect(&mut d, &[0x05, 0x11, 0x00], Rejection::Encoding, 1);
        // Valid COBS, but only 3 bytes: no room for a header and a CRC.
        expect(&mut d, &[0x04, 0x53, 0x01, 0x02, 0x00], Rejection::Short, 2);
        // More than MAX_ENCODED non-zero bytes before the delimiter.
        let mut long = std::vec![0x07u8; MAX_ENCODED + 10];
        long.push(0);
        expect(&mut d, &long, Rejection::Oversized, 3);
        // One payload bit flipped after the CRC was computed.
        let mut corrupted = encode(2, &state(1)).to_vec();
        corrupted[20] ^= 0x04;
        expect(&mut d, &corrupted, Rejection::Crc, 4);
        // A reply sent where a state is expected.
        expect(&mut d, &encode(3, &reply()), Rejection::Kind, 5);
        // Length field one short of the payload actually sent; and payload truncated.
        expect(&mut d, &wire(0x53, n - 1, 4, &good), Rejection::Length, 6);
        expect(
            &mut d,
            &wire(0x53, n, 5, &good[..good.len() - 8]),
            Rejection::Length,
            7,
        );
        // An oversized payload that still fits the buffer.
        let mut padded = good.clone();
        padded.extend_from_slice(&[1; 8]);
        expect(&mut d, &wire(0x53, n + 8, 6, &padded), Rejection::Length, 8);
        assert_eq!(d.last_sequence(), None, "nothing was accepted yet");
        // Accept 10, then a repeat of 10 and a late 9 are out of order; 11 is fine.
        let ok = feed(&mut d, &encode(10, &state(10)));
        assert!(matches!(ok[..], [Event::Accepted { sequence: 10, .. }]));
        expect(&mut d, &encode(10, &state(10)), Rejection::OutOfOrder, 9);
        expect(&mut d, &encode(9, &state(9)), Rejection::OutOfOrder, 10);
        let ok = feed(&mut d, &encode(11, &state(11)));
        assert!(matches!(ok[..], [Event::Accepted { sequence: 11, .. }]));
        assert_eq!(d.rejected(), 10);
        // An unknown status code in a reply.
        let mut r = payload_bytes(&reply());
        r[4 + 48] = 200;
        let mut dr = Decoder::<Reply>::new();
        assert_eq!(
            feed(&mut dr, &wire(0x52, Reply::LEN as u16, 1, &r)),
            [Event::Rejected(Rejection::Field)]
        );
    }

    #[test]
    fn every_control_status_has_its_own_code() {
        let all = [
            ControlStatus::Solved,
            ControlStatus::Fallback,
            ControlStatus::InvalidState,
            ControlStatus::Rejected,
            ControlStatus::Held,
            ControlStatus::OutsideDomain,
            ControlStatus::UngroundedWrench,
        ];
        for (code, status) in all.into_iter().enumerate() {
            assert_eq!(status as usize, code);
            assert_eq!(ControlStatus::from_code(code as u8), Some(status));
        }
        assert_eq!(ControlStatus::from_code(all.len() as u8), None);
    }

    #[test]
    fn sequence_order_survives_wrap_around() {
        let mut d = Decoder::<State>::new();
        for seq in [u32::MAX - 1, u32::MAX, 0, 1] {
            let events = feed(&mut d, &encode(seq, &state(0)));
            assert!(matches!(events[..], [Event::Accepted { .. }]), "{seq}");
        }
        assert_eq!(
            feed(&mut d, &encode(u32::MAX, &state(0))),
            [Event::Rejected(Rejection::OutOfOrder)]
        );
    }

    #[test]
    fn resynchronises_after_garbage() {
        let mut d = Decoder::<State>::new();
        let mut bytes = std::vec![0x42u8, 0x17, 0xFF, 0x03];
        bytes.extend_from_slice(&encode(1, &state(1))); // glued to the garbage: lost
        bytes.extend_from_slice(&[0, 0, 0]); // idle line: ignored
        bytes.extend_from_slice(&encode(2, &state(2)));
        let events = feed(&mut d, &bytes);
        assert_eq!(events.len(), 2);
        assert!(matches!(events[0], Event::Rejected(_)));
        assert_eq!(
            events[1],
            Event::Accepted {
                sequence: 2,
                payload: state(2)
            }
        );
        assert_eq!(d.rejected(), 1);
    }

    #[test]
    fn every_single_bit_flip_is_rejected() {
        let frame = encode(7, &state(7));
        for byte in 0..frame.len() {
            for bit in 0..8 {
                let mut bad = frame.to_vec();
                bad[byte] ^= 1 << bit;
                let mut d = Decoder::<State>::new();
                let events = feed(&mut d, &bad);
                assert!(
                    events.iter().all(|e| matches!(e, Event::Rejected(_))),
                    "byte {byte} bit {bit}: {events:?}"
                );
                assert_eq!(d.last_sequence(), None);
            }
        }
    }
}
