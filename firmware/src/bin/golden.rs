//! The golden run: the fixed test sequence (control_tick::sequence) through the same path the
//! plant's frames take — encoded, fed byte by byte to the server, its reply decoded — with one
//! line per tick (control_tick::text::golden_line) on the UART. `.ci/firmware` compares the
//! output byte for byte with firmware/golden/golden.txt.
#![no_std]
#![no_main]

use control_tick::protocol::{Decoder, Event, Reply, encode};
use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::{controller, place};

use control_tick::text::{Sink, golden_line};
use control_tick::{NoProbe, Server, TickOutput, sequence};

/// Ticks in the golden run.
const TICKS: u32 = 200;

#[entry]
fn main() -> ! {
    let (Some(mut uart), Some(controller)) = (Uart::take(), controller()) else {
        board::exit(false)
    };
    let Some(server) = place!(Server = Server::new()) else {
        board::exit(false)
    };
    uart.put_str("amber2 firmware golden run: k status qp_status qp_iterations u[6] delta[3]\n");
    let mut replies = Decoder::<Reply>::new();
    let mut ok = true;
    for k in 0..TICKS {
        let frame = encode(k + 1, &sequence::state(k));
        for &byte in frame.iter() {
            let Some(reply) = server.on_byte(byte, controller, &mut NoProbe) else {
                continue;
            };
            for &r in reply.iter() {
                match replies.push(r) {
                    Some(Event::Accepted { payload, .. }) if payload.echo == k + 1 => {
                        let out = TickOutput {
                            torques: payload.torques,
                            status: payload.status,
                            diagnostics: payload.diagnostics,
                        };
                        golden_line(&mut uart, k, &out);
                    }
                    Some(_) => ok = false,
                    None => {}
                }
            }
        }
    }
    uart.put_str(if ok && server.rejected() == 0 {
        "end: every frame accepted\n"
    } else {
        "end: a frame was rejected or a reply did not echo its state\n"
    });
    board::exit(ok)
}
