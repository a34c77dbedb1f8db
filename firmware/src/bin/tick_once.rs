//! One control tick between two marker functions, for the exact instruction count: run under
//! `-singlestep -d exec,nochain`, QEMU logs one line per instruction executed, and the lines
//! between the markers' first executions are the tick. Run under `-icount shift=0`, it prints
//! SysTick's count of the same tick, so the two methods can be compared (README).
//!
//! The tick is the robot loop's on a frame of the test sequence (`control_tick::sequence`),
//! after the sequence's frames before it: by default the second (an ordinary walking tick,
//! warm-started from the first); with the `touchdown` argument's build, the frame where the
//! first touchdown is detected (the impact map and the new stance's first tick).
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::controller;
use firmware::timing::{INSTRUCTIONS_PER_COUNT, Timer};

use control_tick::sequence::{Event, Sequence};
use control_tick::text::{Sink, decimal};
use control_tick::{NoProbe, TickController};

/// The event measured: `TICK_ONCE_EVENT` at build time (scripts/measure sets it), else 1.
const MEASURED: u32 = match option_env!("TICK_ONCE_EVENT") {
    Some(text) => parse(text.as_bytes()),
    None => 1,
};

const fn parse(digits: &[u8]) -> u32 {
    let mut value = 0u32;
    let mut i = 0;
    while i < digits.len() {
        value = value * 10 + (digits[i] - b'0') as u32;
        i += 1;
    }
    value
}

#[inline(never)]
fn marker_begin() {
    cortex_m::asm::nop();
}

#[inline(never)]
fn marker_end() {
    cortex_m::asm::nop();
    cortex_m::asm::nop();
}

#[entry]
fn main() -> ! {
    let (Some(mut uart), Some(peripherals), Some(controller), Some(sequence)) = (
        Uart::take(),
        cortex_m::Peripherals::take(),
        controller(),
        Sequence::new(),
    ) else {
        board::exit(false)
    };
    let timer = Timer::start(peripherals.SYST);
    let frame = |k| match sequence.event(k) {
        Event::Frame(frame) => Some(frame),
        _ => None,
    };
    for k in 0..MEASURED {
        black_box(TickController::tick(
            controller,
            frame(k).as_ref(),
            &mut NoProbe,
        ));
    }
    let Some(measured) = frame(MEASURED) else {
        board::exit(false)
    };
    marker_begin();
    let start = timer.now();
    let out = TickController::tick(controller, black_box(Some(&measured)), &mut NoProbe);
    let end = timer.now();
    marker_end();
    black_box(out);
    uart.put_str("tick_systick_instructions ");
    decimal(
        &mut uart,
        u64::from(Timer::counts(start, end) * INSTRUCTIONS_PER_COUNT),
    );
    uart.put(b'\n');
    board::exit(true)
}
