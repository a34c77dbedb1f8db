//! Instruction counts on the emulated Cortex-M7 (run it under `-icount shift=0`; see the
//! README): every event of the test sequence through the server as the firmware handles it,
//! split into the robot loop's parts and the frame codec around them (`frame_total` is the
//! work at a frame's delimiter, or at a deadline without one: decode, tick, encode; the bytes
//! before it are reported apart; `touchdown_tick` the ticks that detected a touchdown); one
//! libm `sqrt` against one VSQRT.F64; and the deepest stack reached. Prints `key value`
//! lines, counts in instructions (SysTick counts × 40).
#![no_std]
#![no_main]

use core::hint::black_box;

use control_tick::protocol::{Decoder, Event, Reply};
use control_tick::sequence::Sequence;
use cortex_m_rt::entry;
use firmware::board::{self, Uart};
use firmware::timing::{self, FRAMING, INSTRUCTIONS_PER_COUNT, SLOTS, StackUse, TickProbe, Timer};
use firmware::{Controller, controller, place};

use control_tick::text::{Sink, decimal};
use control_tick::{ControlStatus, NoProbe, Part, Server};

const TICKS: usize = 400;
const SQRT_CALLS: u32 = 2000;

fn line(uart: &mut Uart, key: &str, value: u64) {
    uart.put_str(key);
    uart.put(b' ');
    decimal(uart, value);
    uart.put(b'\n');
}

/// Median and maximum of `counts` (sorted in place), in instructions.
fn report(uart: &mut Uart, key: &str, counts: &mut [u32]) {
    counts.sort_unstable();
    let median = counts.get(counts.len() / 2).copied().unwrap_or(0);
    let max = counts.last().copied().unwrap_or(0);
    uart.put_str(key);
    uart.put_str(" median ");
    decimal(uart, u64::from(median * INSTRUCTIONS_PER_COUNT));
    uart.put_str(" max ");
    decimal(uart, u64::from(max * INSTRUCTIONS_PER_COUNT));
    uart.put(b'\n');
}

/// [`report`] for one probe slot's counts, left out if all zero (a part a controller never
/// enters).
fn report_slot(uart: &mut Uart, key: &str, counts: Option<&mut [u32; TICKS]>) {
    if let Some(counts) = counts {
        if counts.iter().any(|&c| c != 0) {
            report(uart, key, counts);
        }
    }
}

/// SysTick counts of `SQRT_CALLS` calls of `f` on inputs spread over many binades.
fn time_sqrt(timer: &Timer, f: impl Fn(f64) -> f64) -> (u32, f64) {
    let mut sum = 0.0;
    let start = timer.now();
    for i in 0..SQRT_CALLS {
        let x = black_box(f64::from(i) * 0.731 + 1e-3);
        sum += black_box(f(x));
    }
    (Timer::counts(start, timer.now()), sum)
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
    // Every record in a static, so that the stack painted below holds only what the frames
    // themselves use (and this function's few scalars).
    let (Some(server), Some(slots), Some(records), Some(replies), Some(touchdowns)) = (
        place!(Server = Server::new()),
        place!([[u32; TICKS]; SLOTS] = [[0; TICKS]; SLOTS]),
        place!([[u32; TICKS]; 3] = [[0; TICKS]; 3]),
        place!(Decoder<Reply> = Decoder::new()),
        place!([u32; TICKS] = [0; TICKS]),
    ) else {
        board::exit(false)
    };
    let boot = timing::stack_use();
    timing::repaint_stack(256);
    let (solved, landed) = run_frames(
        &timer, &sequence, server, controller, slots, records, replies, touchdowns,
    );
    let ticking = timing::stack_use();
    let [totals, controller_only, receiving] = records;
    line(&mut uart, "ticks", TICKS as u64);
    line(&mut uart, "ticks_solved", solved);
    line(&mut uart, "touchdowns", landed as u64);
    report(&mut uart, "frame_total", totals);
    report(&mut uart, "loop_tick", controller_only);
    report(
        &mut uart,
        "touchdown_tick",
        touchdowns.get_mut(..landed).unwrap_or(&mut []),
    );
    report(&mut uart, "frame_bytes_before_delimiter", receiving);
    for part in Part::ALL {
        report_slot(&mut uart, part.name(), slots.get_mut(part as usize));
    }
    report_slot(&mut uart, "framing", slots.get_mut(FRAMING));
    finish(&mut uart, &timer, boot, ticking)
}

/// Every event of the test sequence through the server, counted per part; returns how many
/// ticks solved their QP and how many detected a touchdown (their totals, without the
/// framing, in `touchdowns`). Out of line, so that its frame is the only one the per-tick
/// stack figure adds to the server's own path.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn run_frames(
    timer: &Timer,
    sequence: &Sequence,
    server: &mut Server,
    controller: &mut Controller,
    slots: &mut [[u32; TICKS]; SLOTS],
    records: &mut [[u32; TICKS]; 3],
    replies: &mut Decoder<Reply>,
    touchdowns: &mut [u32; TICKS],
) -> (u64, usize) {
    let mut solved = 0;
    let mut landed = 0;
    let [totals, controller_only, receiving] = records;
    for k in 0..TICKS {
        let frame = sequence.event(k as u32).wire(k as u32 + 1);
        let mut probe = TickProbe::start(timer);
        let reply = match &frame {
            Some(frame) => {
                let Some((&delimiter, body)) = frame.split_last() else {
                    board::exit(false)
                };
                // Bytes before the delimiter only accumulate; timed as one interval.
                let start = timer.now();
                for &byte in body {
                    if server.on_byte(byte, controller, &mut NoProbe).is_some() {
                        board::exit(false);
                    }
                }
                if let Some(r) = receiving.get_mut(k) {
                    *r = Timer::counts(start, timer.now());
                }
                // The delimiter is where the work happens: decode, tick, encode the reply.
                probe = TickProbe::start(timer);
                server.on_byte(delimiter, controller, &mut probe)
            }
            None => Some(server.on_missing(controller, &mut probe)),
        };
        let counts = probe.finish();
        let Some(reply) = reply else {
            board::exit(false)
        };
        for (slot, &c) in slots.iter_mut().zip(&counts) {
            if let Some(s) = slot.get_mut(k) {
                *s = c;
            }
        }
        let total: u32 = counts.iter().sum();
        let framing = counts.get(FRAMING).copied().unwrap_or(0);
        if let (Some(t), Some(c)) = (totals.get_mut(k), controller_only.get_mut(k)) {
            *t = total;
            *c = total - framing;
        }
        for &byte in reply.iter() {
            if let Some(Event::Accepted { payload, .. }) = replies.push(byte) {
                if payload.output.walking.tick == ControlStatus::Solved {
                    solved += 1;
                }
                if payload.output.robot.touchdown.is_some() {
                    if let Some(t) = touchdowns.get_mut(landed) {
                        *t = total - framing;
                    }
                    landed += 1;
                }
            }
        }
    }
    (solved, landed)
}

/// The square-root figures, the stack figures and the sizes; ends the run.
fn finish(uart: &mut Uart, timer: &Timer, boot: StackUse, ticking: StackUse) -> ! {
    let (baseline, b) = time_sqrt(timer, |x| x);
    let (soft, s) = time_sqrt(timer, libm::sqrt);
    let (hard, h) = time_sqrt(timer, fpu_sqrt::sqrt);
    black_box((b, s, h));
    let per_call = |c: u32| u64::from(c.saturating_sub(baseline) * INSTRUCTIONS_PER_COUNT);
    line(uart, "sqrt_calls", u64::from(SQRT_CALLS));
    line(
        uart,
        "libm_sqrt_instructions_x1000_per_call",
        per_call(soft) * 1000 / u64::from(SQRT_CALLS),
    );
    line(
        uart,
        "vsqrt_instructions_x1000_per_call",
        per_call(hard) * 1000 / u64::from(SQRT_CALLS),
    );
    // The two must agree bit for bit, or routing sqrt to the FPU would change the answers.
    let mut mismatches = 0;
    let specials = [
        0.0,
        -0.0,
        1.0,
        2.0,
        f64::MIN_POSITIVE,
        5e-324,
        1e300,
        f64::MAX,
        f64::INFINITY,
    ];
    // Positive finite doubles from every binade, subnormals included (a 64-bit LCG's bits
    // with the sign cleared and the exponent kept below all-ones).
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    for _ in 0..20_000 {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        let x = f64::from_bits((seed >> 1) % 0x7FF0_0000_0000_0000);
        if libm::sqrt(x).to_bits() != fpu_sqrt::sqrt(x).to_bits() {
            mismatches += 1;
        }
    }
    for x in specials {
        if libm::sqrt(x).to_bits() != fpu_sqrt::sqrt(x).to_bits() {
            mismatches += 1;
        }
    }
    line(uart, "sqrt_bit_mismatches", mismatches);
    line(uart, "stack_used_bytes_boot", u64::from(boot.used));
    line(uart, "stack_used_bytes_frames", u64::from(ticking.used));
    line(uart, "stack_available_bytes", u64::from(ticking.size));
    line(
        uart,
        "loop_bytes",
        core::mem::size_of::<Controller>() as u64,
    );
    line(uart, "server_bytes", core::mem::size_of::<Server>() as u64);
    board::exit(true)
}
