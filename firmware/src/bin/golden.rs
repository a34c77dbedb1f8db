//! The golden run: the fixed test sequence (control_tick::sequence: a walk with a touchdown, a
//! rejected count, a corrupted frame, a fall, a silent link, the reset command) through the
//! same path the plant's frames take — encoded, fed byte by byte to the server (a deadline
//! without a frame: `Server::on_missing`), its reply decoded — with one line per event
//! (control_tick::text::golden_line) on the UART. `.ci/firmware` compares the output byte for
//! byte with firmware/golden/golden.txt.
#![no_std]
#![no_main]

use control_tick::protocol::{Decoder, Event, Reply};
use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::{controller, place};

use control_tick::sequence::{GOLDEN_EVENTS, Sequence};
use control_tick::text::{GOLDEN_HEADER, Sink, golden_line};
use control_tick::{NoProbe, Server};

#[entry]
fn main() -> ! {
    let (Some(mut uart), Some(controller), Some(sequence)) =
        (Uart::take(), controller(), Sequence::new())
    else {
        board::exit(false)
    };
    let (Some(server), Some(replies)) = (
        place!(Server = Server::new()),
        place!(Decoder<Reply> = Decoder::new()),
    ) else {
        board::exit(false)
    };
    uart.put_str(GOLDEN_HEADER);
    let mut answered = 0;
    for k in 0..GOLDEN_EVENTS {
        let reply = match sequence.event(k).wire(k + 1) {
            Some(frame) => frame
                .iter()
                .find_map(|&byte| server.on_byte(byte, controller, &mut NoProbe)),
            None => Some(server.on_missing(controller, &mut NoProbe)),
        };
        for &r in reply.iter().flat_map(|frame| frame.iter()) {
            if let Some(Event::Accepted { payload, .. }) = replies.push(r) {
                golden_line(&mut uart, k, &payload);
                answered += 1;
            }
        }
    }
    let ok = answered == GOLDEN_EVENTS && replies.rejected() == 0;
    uart.put_str(if ok {
        "end: every event answered by one reply\n"
    } else {
        "end: an event was not answered, or a reply was rejected\n"
    });
    board::exit(ok)
}
