//! The firmware proper: serves the plant over the UART. Every frame that arrives gets one
//! reply frame (control_tick::Server): a sensor frame ticks the robot loop and is answered
//! with its motor torques, status, diagnostics and the tick's cost per part; a frame the wire
//! rejects ticks the loop without a frame and says why; the reset command resets the loop.
//! Once the loop has a frame to walk on, a deadline ([`firmware::FRAME_DEADLINE`]) that
//! passes without the next one ticks the loop without a frame too (its watchdog) and sends
//! that tick's reply. Runs until reset; QEMU is stopped by the host.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::timing::{Stopwatch, TickProbe, Timer};
use firmware::{Controller, FRAME_DEADLINE, controller, place};

use control_tick::{Server, SupervisorState};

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

/// The frame loop. Out of line, so that its stack frame (a reply frame, a tick's output)
/// exists only after the loop is set up and never on top of the set-up's.
///
/// Every byte gets a fresh SysTick probe: the byte that ends a frame runs the tick, and the
/// reply carries what each part of it cost (`control_tick::protocol::TickCost`), so the plant
/// sees the MCU's per-tick cost without a second channel; for the other bytes the probe's
/// two timer reads are all it costs. The deadline runs while the loop walks, damps or is off,
/// not while it starts (after boot or a reset: there is nothing to hold yet, and it may wait
/// for its first frame as long as it takes, as the loop's own watchdog does); it restarts at
/// every reply.
#[inline(never)]
fn serve(mut uart: Uart, timer: &Timer, server: &mut Server, controller: &mut Controller) -> ! {
    let mut since_reply = Stopwatch::start(timer);
    loop {
        let armed = controller.supervisor_state() != SupervisorState::Starting;
        let reply = match uart.try_read() {
            Some(byte) => {
                let mut probe = TickProbe::start(timer);
                server.on_byte(byte, controller, &mut probe)
            }
            None if armed && since_reply.elapsed() >= FRAME_DEADLINE => {
                let mut probe = TickProbe::start(timer);
                Some(server.on_missing(controller, &mut probe))
            }
            None => None,
        };
        if let Some(reply) = reply {
            uart.write_all(&reply);
            since_reply.restart();
        }
    }
}
