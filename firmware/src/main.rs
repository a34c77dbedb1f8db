//! The firmware proper: serves the plant over the UART. Every frame that arrives gets one
//! reply frame (control_tick::Server): torques for an accepted state, a rejection notice for
//! anything else. Runs until reset; QEMU is stopped by the host.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::{controller, place};

use control_tick::{NoProbe, Server};

#[entry]
fn main() -> ! {
    let (Some(mut uart), Some(controller)) = (Uart::take(), controller()) else {
        board::exit(false)
    };
    let Some(server) = place!(Server = Server::new()) else {
        board::exit(false)
    };
    loop {
        let byte = uart.read();
        if let Some(reply) = server.on_byte(byte, controller, &mut NoProbe) {
            uart.write_all(&reply);
        }
    }
}
