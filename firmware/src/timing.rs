//! On-target measurement: instruction counts from SysTick, a [`Probe`] that splits a frame's
//! work into the tick's [`Part`]s and the frame codec's, the stack depth reached (cortex-m-rt paints the stack at reset), and the two
//! square roots compared (libm's software routine and the FPU's VSQRT.F64).
//!
//! Counts are SysTick counts of the processor clock. Under QEMU's `-icount shift=0` one
//! instruction takes 1 ns of virtual time and the mps2's SysTick runs at 25 MHz, so a count is
//! [`INSTRUCTIONS_PER_COUNT`] instructions: deterministic, with that resolution. On real
//! silicon the same counts are cycles (at 480 MHz on the STM32H743).
#![allow(unsafe_code)]

use control_tick::{Part, Probe, TickCost, TickObserver};
use cortex_m::peripheral::SYST;
use cortex_m::peripheral::syst::SystClkSource;

/// Instructions per SysTick count under `-icount shift=0` on mps2-an500 (40 ns at 25 MHz).
pub const INSTRUCTIONS_PER_COUNT: u32 = 40;
const MASK: u32 = 0x00FF_FFFF;

/// SysTick, free-running over its whole 24-bit range from the processor clock.
pub struct Timer(());

impl Timer {
    /// Starts SysTick counting down from 2²⁴ − 1 and wrapping.
    pub fn start(mut syst: SYST) -> Self {
        syst.set_clock_source(SystClkSource::Core);
        syst.set_reload(MASK);
        syst.clear_current();
        syst.enable_counter();
        Self(())
    }

    /// The counter now (it counts down).
    #[must_use]
    #[inline(always)]
    pub fn now(&self) -> u32 {
        SYST::get_current()
    }

    /// Counts from `earlier` to `later`, for intervals shorter than 2²⁴ counts.
    #[must_use]
    #[inline(always)]
    pub fn counts(earlier: u32, later: u32) -> u32 {
        earlier.wrapping_sub(later) & MASK
    }
}

/// Time since a start, in SysTick counts, across the 24-bit counter's wraps: correct as long
/// as it is polled ([`Stopwatch::elapsed`]) at least once per wrap (2²⁴ counts: 0.67 s at
/// QEMU's 25 MHz, 35 ms at 480 MHz), which the frame loop does every few instructions.
pub struct Stopwatch<'t> {
    timer: &'t Timer,
    last: u32,
    elapsed: u32,
}

impl<'t> Stopwatch<'t> {
    /// A stopwatch started now.
    #[must_use]
    pub fn start(timer: &'t Timer) -> Self {
        Self {
            timer,
            last: timer.now(),
            elapsed: 0,
        }
    }

    /// From zero again, now.
    pub fn restart(&mut self) {
        self.last = self.timer.now();
        self.elapsed = 0;
    }

    /// Counts since the start (saturating).
    pub fn elapsed(&mut self) -> u32 {
        let now = self.timer.now();
        self.elapsed = self.elapsed.saturating_add(Timer::counts(self.last, now));
        self.last = now;
        self.elapsed
    }
}

/// Slots a [`TickProbe`] counts in: one per [`Part`] (at `part as usize`, the robot loop's own
/// work in [`Part::Robot`]), then [`FRAMING`].
pub const SLOTS: usize = Part::COUNT + 1;
/// The slot of the frame codec's work, outside the loop: decoding the frame and encoding the
/// reply.
pub const FRAMING: usize = Part::COUNT;

/// Accumulates SysTick counts per [`Part`], and the frame codec's, over one frame.
pub struct TickProbe<'t> {
    timer: &'t Timer,
    last: u32,
    slot: usize,
    counts: [u32; SLOTS],
}

impl<'t> TickProbe<'t> {
    /// A probe that starts counting now, in [`FRAMING`] (the frame's decoding).
    #[must_use]
    pub fn start(timer: &'t Timer) -> Self {
        Self {
            timer,
            last: timer.now(),
            slot: FRAMING,
            counts: [0; SLOTS],
        }
    }

    fn charge(&mut self, next: usize) {
        let now = self.timer.now();
        if let Some(c) = self.counts.get_mut(self.slot) {
            *c = c.wrapping_add(Timer::counts(self.last, now));
        }
        self.last = now;
        self.slot = next;
    }

    /// Stops counting; returns the counts per slot (`part as usize`, then [`FRAMING`]).
    pub fn finish(mut self) -> [u32; SLOTS] {
        self.charge(FRAMING);
        self.counts
    }
}

impl TickObserver for TickProbe<'_> {
    #[inline(always)]
    fn enter(&mut self, part: Part) {
        self.charge(part as usize);
    }
}

impl Probe for TickProbe<'_> {
    #[inline(always)]
    fn enter_framing(&mut self) {
        self.charge(FRAMING);
    }

    /// The controller's parts as charged so far (the server asks once the tick has ended,
    /// after [`Probe::enter_framing`], which charges the last of them).
    fn cost(&self) -> TickCost {
        let mut cost = TickCost::NONE;
        for (c, &n) in cost.counts.iter_mut().zip(&self.counts) {
            *c = n;
        }
        cost
    }
}

/// What the stack paint says.
#[derive(Clone, Copy, Debug)]
pub struct StackUse {
    /// Bytes between the top of the stack and the deepest word written.
    pub used: u32,
    /// Bytes the stack may grow into (from the top of RAM down to the end of `.bss`).
    pub size: u32,
}

/// Paints the stack again from its bottom up to `margin` bytes below the current stack
/// pointer, so that the next [`stack_use`] reports the deepest point reached after this call
/// (everything above the stack pointer now counts as used, as it is).
pub fn repaint_stack(margin: usize) {
    unsafe extern "C" {
        static _stack_end: u32;
    }
    let bottom = (&raw const _stack_end) as usize;
    let limit = (cortex_m::register::msp::read() as usize).saturating_sub(margin) & !3;
    let mut addr = bottom;
    while addr < limit {
        // SAFETY: `addr` is word-aligned, at least `margin` bytes below the stack pointer and
        // above the end of `.bss`: free stack that no live object occupies, and the margin
        // covers this function's own frame (it has no locals in memory).
        unsafe { core::ptr::write_volatile(addr as *mut u32, cortex_m_rt::STACK_PAINT_VALUE) };
        addr += 4;
    }
}

/// The deepest the stack has reached since reset: cortex-m-rt's `paint-stack` filled
/// `_stack_end .. _stack_start` with [`cortex_m_rt::STACK_PAINT_VALUE`] before `main`, and
/// the first word from the bottom that no longer holds it marks the deepest write.
#[must_use]
pub fn stack_use() -> StackUse {
    unsafe extern "C" {
        static _stack_end: u32;
        static _stack_start: u32;
    }
    let bottom = (&raw const _stack_end) as usize;
    let top = (&raw const _stack_start) as usize;
    let mut deepest = top;
    let mut addr = bottom;
    while addr < top {
        // SAFETY: `addr` is word-aligned (the linker script aligns `_stack_end` to 4) and
        // inside RAM between the end of `.bss` and the top of the stack, which belongs to no
        // Rust object below the current stack pointer; reading it is a plain RAM load.
        let word = unsafe { core::ptr::read_volatile(addr as *const u32) };
        if word != cortex_m_rt::STACK_PAINT_VALUE {
            deepest = addr;
            break;
        }
        addr += 4;
    }
    StackUse {
        used: (top - deepest) as u32,
        size: (top - bottom) as u32,
    }
}
