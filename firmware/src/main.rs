//! The firmware proper: serves the plant over the UART. Every frame that arrives gets one
//! reply frame (control_tick::Server): torques for an accepted state, a rejection notice for
//! anything else. Runs until reset; QEMU is stopped by the host.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::{Controller, controller, place};

use control_tick::{NoProbe, Server};

#[entry]
fn main() -> ! {
    let (Some(uart), Some(controller)) = (Uart::take(), controller()) else {
        board::exit(false)
    };
    let Some(server) = place!(Server = Server::new()) else {
        board::exit(false)
    };
    serve(uart, server, controller)
}

/// The frame loop. Out of line, so that its stack frame (a reply frame, a tick report)
/// exists only after the controller is set up and never on top of the set-up's.
#[inline(never)]
fn serve(mut uart: Uart, server: &mut Server, controller: &mut Controller) -> ! {
    loop {
        let byte = uart.read();
        if let Some(reply) = server.on_byte(byte, controller, &mut NoProbe) {
            uart.write_all(&reply);
        }
    }
}
