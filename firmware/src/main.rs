//! The firmware proper: serves the plant over the UART. Every frame that arrives gets one
//! reply frame (control_tick::Server): torques and the tick's cost per part for an accepted
//! state, a rejection notice for anything else. Runs until reset; QEMU is stopped by the host.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::timing::{TickProbe, Timer};
use firmware::{Controller, controller, place};

use control_tick::Server;

#[entry]
fn main() -> ! {
    let (Some(uart), Some(peripherals), Some(controller)) =
        (Uart::take(), cortex_m::Peripherals::take(), controller())
    else {
        board::exit(false)
    };
    let Some(server) = place!(Server = Server::new()) else {
        board::exit(false)
    };
    serve(uart, &Timer::start(peripherals.SYST), server, controller)
}

/// The frame loop. Out of line, so that its stack frame (a reply frame, a tick report)
/// exists only after the controller is set up and never on top of the set-up's.
///
/// Every byte gets a fresh SysTick probe: the byte that ends a frame runs the tick, and the
/// reply carries what each part of it cost (`control_tick::protocol::TickCost`), so the plant
/// sees the MCU's per-tick cost without a second channel; for the other bytes the probe's
/// two timer reads are all it costs.
#[inline(never)]
fn serve(mut uart: Uart, timer: &Timer, server: &mut Server, controller: &mut Controller) -> ! {
    loop {
        let byte = uart.read();
        let mut probe = TickProbe::start(timer);
        if let Some(reply) = server.on_byte(byte, controller, &mut probe) {
            uart.write_all(&reply);
        }
    }
}
