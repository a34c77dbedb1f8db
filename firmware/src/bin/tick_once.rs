//! One control tick between two marker functions, for the exact instruction count: run under
//! `-singlestep -d exec,nochain`, QEMU logs one line per instruction executed, and the lines
//! between the markers' first executions are the tick. Run under `-icount shift=0`, it prints
//! SysTick's count of the same tick, so the two methods can be compared (README).
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::controller;
use firmware::timing::{INSTRUCTIONS_PER_COUNT, Timer};

use control_tick::text::{Sink, decimal};
use control_tick::{NoProbe, TickController, sequence};

/// The tick measured: the second of the sequence, warm-started from the first.
const MEASURED: u32 = 1;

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
    let (Some(mut uart), Some(peripherals), Some(controller)) =
        (Uart::take(), cortex_m::Peripherals::take(), controller())
    else {
        board::exit(false)
    };
    let timer = Timer::start(peripherals.SYST);
    for k in 0..MEASURED {
        black_box(controller.tick(&sequence::state(k), &mut NoProbe));
    }
    let state = sequence::state(MEASURED);
    marker_begin();
    let start = timer.now();
    let out = controller.tick(black_box(&state), &mut NoProbe);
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
