//! Hardware-in-the-loop: the release firmware in QEMU (mps2-an500, Cortex-M7) against the
//! same controller run on the host. Every reply's torques and diagnostics must equal the
//! host's bit for bit; corrupted, short, oversized, mis-typed and out-of-order frames must be
//! rejected, counted and not acted on; the firmware's stack must stay inside its region; and
//! no QEMU process may outlive the test.
//!
//! `#[ignore]`d because it needs `qemu-system-arm`, `nm` and the firmware ELF, which
//! `cargo test --workspace` does not build. `.ci/firmware` builds the ELF and runs it with
//! `--ignored`; there, a missing tool or ELF fails the test (it panics with the reason)
//! instead of skipping it. `AMBER2_FIRMWARE_ELF` overrides the ELF's path.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

use control_tick::protocol::{
    ControlStatus, HEADER_LEN, MAX_RAW, Rejection, Reply, State, WireFrame, cobs_decode,
    cobs_encode, encode,
};
use control_tick::{NoProbe, TickController, TickOutput, Walking, sequence};
use experiments::runs::hil::link::{self as hil, HilConfig, HilError, HilLink};

const TICKS: u32 = 300;

fn elf() -> PathBuf {
    std::env::var_os("AMBER2_FIRMWARE_ELF").map_or_else(
        || {
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../firmware/target/thumbv7em-none-eabihf/release/firmware")
        },
        PathBuf::from,
    )
}

fn start() -> HilLink {
    HilLink::start(&HilConfig::new(elf())).unwrap_or_else(|e| panic!("HIL start: {e}"))
}

fn host_controller() -> Walking {
    Walking::firmware().unwrap()
}

/// The test sequence with one non-finite state in it, so the safe-value path is compared too.
fn state(k: u32) -> State {
    let mut s = sequence::state(k);
    if k == 150 {
        s.qd[5] = f64::NAN;
    }
    s
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Everything a reply carries from the controller, as bits.
fn controller_bits(
    torques: &[f64; 6],
    status: ControlStatus,
    d: &control_tick::Diagnostics,
) -> Vec<u64> {
    let mut v = bits(torques);
    v.extend(bits(&d.wrench));
    v.extend(bits(&d.barriers));
    v.extend(bits(&d.clf_relaxations));
    v.extend([
        u64::from(d.qp_iterations),
        d.qp_status as u64,
        status as u64,
    ]);
    v
}

fn same(reply: &Reply, host: &TickOutput) -> bool {
    controller_bits(&reply.torques, reply.status, &reply.diagnostics)
        == controller_bits(&host.torques, host.status, &host.diagnostics)
}

fn symbol(elf: &Path, name: &str) -> u32 {
    let out = Command::new("nm")
        .arg(elf)
        .output()
        .unwrap_or_else(|e| panic!("nm: {e}"));
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .find_map(|l| {
            let mut f = l.split_whitespace();
            let (addr, _, sym) = (f.next()?, f.next()?, f.next()?);
            (sym == name).then(|| u32::from_str_radix(addr, 16).ok())?
        })
        .unwrap_or_else(|| panic!("{name} not in {}", elf.display()))
}

/// Asserts a rejected frame's reply: status, count, reason, and the command still in force.
fn assert_rejected(reply: &Reply, held: &Reply, count: u32, why: Rejection) {
    assert_eq!(reply.status, ControlStatus::Rejected, "{why:?}: {reply:?}");
    assert_eq!((reply.rejected, reply.last_rejection), (count, Some(why)));
    assert_eq!(reply.echo, held.echo, "echoes the last accepted frame");
    assert_eq!(
        bits(&reply.torques),
        bits(&held.torques),
        "holds its torques"
    );
}

/// A frame with one payload bit flipped after its CRC was computed, COBS-encoded properly,
/// so that only the CRC can tell.
fn corrupted(sequence: u32, state: &State) -> Vec<u8> {
    let frame = encode(sequence, state);
    let mut raw = [0u8; MAX_RAW];
    let n = cobs_decode(&frame[..frame.len() - 1], &mut raw).unwrap();
    raw[HEADER_LEN + 20] ^= 0x08;
    let mut out = WireFrame::new();
    assert!(cobs_encode(&raw[..n], &mut out));
    let mut bytes = out.to_vec();
    bytes.push(0);
    bytes
}

/// The two tests share the process-wide Ctrl-C flag, so they take turns.
static SERIAL: Mutex<()> = Mutex::new(());

fn pid_gone(pid: u32) -> bool {
    !Path::new(&format!("/proc/{pid}")).exists()
}

/// Text written by `control_tick::text` on the host.
struct Text(Vec<u8>);

impl control_tick::text::Sink for Text {
    fn put(&mut self, byte: u8) {
        self.0.push(byte);
    }
}

/// The committed golden file (what the firmware printed in QEMU, compared byte for byte by
/// `.ci/firmware`) is also exactly what the host computes: one more bit-for-bit check of
/// target against host, and it needs no QEMU, so it runs with every `cargo test`.
#[test]
fn the_golden_file_is_what_the_host_computes() {
    let golden = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../firmware/golden/golden.txt"),
    )
    .unwrap();
    let lines: Vec<&str> = golden.lines().collect();
    let ticks = &lines[1..lines.len() - 1];
    assert_eq!(ticks.len(), 200);
    let mut host = host_controller();
    for (k, line) in ticks.iter().enumerate() {
        let out = host.tick(&sequence::state(k as u32), &mut NoProbe);
        let mut text = Text(Vec::new());
        control_tick::text::golden_line(&mut text, k as u32, &out);
        assert_eq!(
            String::from_utf8(text.0).unwrap().trim_end(),
            *line,
            "tick {k}"
        );
    }
}

#[test]
#[ignore = "needs qemu-system-arm and the firmware ELF: run by .ci/firmware"]
fn firmware_in_qemu_matches_the_host_bit_for_bit_and_rejects_bad_frames() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut link = start();
    let pid = link.pid();
    let mut host = host_controller();
    let mut compared = 0;
    let mut last_good: Option<Reply> = None;
    let mut rejected = 0;
    let mut statuses = [0u32; 7];

    for k in 0..TICKS {
        let s = state(k);
        let (sequence, reply) = link
            .exchange(&s)
            .unwrap_or_else(|e| panic!("tick {k}: {e}"));
        let expect = host.tick(&s, &mut NoProbe);
        assert_eq!(reply.echo, sequence);
        assert!(
            same(&reply, &expect),
            "tick {k}: firmware {reply:?}\nhost {expect:?}"
        );
        assert_eq!(reply.rejected, rejected);
        compared += 1;
        statuses[reply.status as usize] += 1;
        last_good = Some(reply);

        // Every 50 ticks, one kind of bad frame; none may change what the next good
        // frame computes (the host controller does not see them either).
        let Some(held) = last_good else { continue };
        let next = link.next_sequence();
        let bad: Option<(Vec<u8>, Rejection)> = match k % 50 {
            10 => Some((corrupted(next, &state(k + 1)), Rejection::Crc)),
            20 => Some((vec![0x03, 0x53, 0x01, 0x00], Rejection::Short)),
            30 => {
                let mut f = vec![0x42u8; 600];
                f.push(0);
                Some((f, Rejection::Oversized))
            }
            40 => Some((encode(sequence, &state(k)).to_vec(), Rejection::OutOfOrder)),
            45 => Some((encode(next, &held).to_vec(), Rejection::Kind)),
            _ => None,
        };
        if let Some((bytes, why)) = bad {
            link.send_raw(&bytes).unwrap();
            rejected += 1;
            let reply = link
                .receive()
                .unwrap_or_else(|e| panic!("after {why:?}: {e}"));
            assert_rejected(&reply, &held, rejected, why);
        }
    }

    // Garbage with no delimiter glues onto the next frame, which is lost with it (one
    // rejection); the frame after that is back in step.
    let held = last_good.unwrap();
    link.send_raw(&[0x17, 0x99, 0x42, 0xFE]).unwrap();
    let lost = encode(link.next_sequence(), &state(TICKS));
    link.send_raw(&lost).unwrap();
    rejected += 1;
    let reply = link.receive().unwrap();
    assert_eq!(reply.status, ControlStatus::Rejected);
    assert_eq!(reply.rejected, rejected);
    assert_eq!(bits(&reply.torques), bits(&held.torques));
    let s = state(TICKS + 1);
    let (sequence, reply) = link.exchange(&s).unwrap();
    let expect = host.tick(&s, &mut NoProbe);
    assert_eq!(reply.echo, sequence);
    assert!(
        same(&reply, &expect),
        "after resync: {reply:?} vs {expect:?}"
    );
    compared += 1;
    assert_eq!(
        link.replies_rejected(),
        0,
        "every reply frame passed the host's checks"
    );

    // The stack: cortex-m-rt painted _stack_end.._stack_start at reset; the lowest word no
    // longer painted is the deepest the firmware went in all of the above.
    let (bottom, top) = (symbol(&elf(), "_stack_end"), symbol(&elf(), "_stack_start"));
    let ram = link.read_memory(bottom, top - bottom).unwrap();
    let deepest = ram
        .chunks_exact(4)
        .position(|w| w != [0xCC; 4])
        .expect("the stack was used");
    let used = (top - bottom) as usize - 4 * deepest;
    assert!(deepest > 0, "the stack reached the end of .bss: overflow");
    println!(
        "hil: {compared} ticks bit-identical to the host ({} solved, {} fallback, {} invalid \
         state), {rejected} bad frames rejected and counted, firmware stack {used} of {} bytes",
        statuses[0],
        statuses[1],
        statuses[2],
        top - bottom
    );
    assert!(statuses[0] > 250, "most ticks solve their QP: {statuses:?}");
    assert_eq!(statuses[2], 1, "the one non-finite state");

    drop(link);
    assert!(pid_gone(pid), "QEMU (pid {pid}) outlived its link");
}

#[test]
#[ignore = "needs qemu-system-arm and the firmware ELF: run by .ci/firmware"]
fn qemu_is_cleaned_up_after_a_timeout_an_error_and_ctrl_c() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    // A timeout: nothing was sent, so no reply comes.
    let mut config = HilConfig::new(elf());
    config.reply_timeout = std::time::Duration::from_millis(300);
    let mut link = HilLink::start(&config).unwrap();
    let pid = link.pid();
    assert!(matches!(link.receive(), Err(HilError::Timeout(_))));
    drop(link);
    assert!(pid_gone(pid), "after a timeout");

    // A failure part-way: the caller bails out with `?` and the link is dropped.
    fn fails_midway(pid: &mut u32) -> Result<(), HilError> {
        let mut link = start();
        *pid = link.pid();
        link.exchange(&state(0))?;
        Err(HilError::Timeout(std::time::Duration::ZERO))
    }
    let mut pid = 0;
    assert!(fails_midway(&mut pid).is_err());
    assert!(pid != 0 && pid_gone(pid), "after an error");

    // Ctrl-C: SIGINT to this process (not to QEMU) sets the flag; the wait returns
    // Interrupted and dropping the link kills QEMU.
    hil::install_interrupt_handler().unwrap();
    let mut link = start();
    let pid = link.pid();
    let status = Command::new("kill")
        .args(["-INT", &std::process::id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(5);
    while !hil::interrupted() && std::time::Instant::now() < deadline {
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    assert!(matches!(link.receive(), Err(HilError::Interrupted)));
    drop(link);
    hil::clear_interrupt();
    assert!(pid_gone(pid), "after Ctrl-C");
}

/// The HIL walk (`host-sim hil`) closes the loop through the firmware: every tick the host's
/// plant applies the firmware's torques, which equal the host controller's bit for bit, and
/// every reply carries what each part of its tick cost on the target.
#[test]
#[ignore = "needs qemu-system-arm and the firmware ELF: run by .ci/firmware"]
fn the_hil_walk_applies_the_firmwares_torques_bit_identical_to_the_hosts() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut walk = experiments::runs::walk::WalkSettings::main_job();
    walk.steps = 1;
    walk.cross_check = false;
    let settings = experiments::runs::hil::HilSettings {
        walk,
        link: HilConfig::new(elf()),
    };
    let run = experiments::runs::hil::run(&settings).unwrap_or_else(|e| panic!("{e}"));
    let c = &run.comparison;
    assert_eq!(c.ticks, run.walk.ticks.len(), "one exchange per tick");
    assert!(c.ticks > 100, "{} ticks", c.ticks);
    assert_eq!(c.bit_identical_ticks, c.ticks);
    assert_eq!(c.max_torque_deviation, 0.0);
    assert_eq!((c.frames_rejected, c.replies_rejected), (0, 0));
    assert_eq!(c.costs.len(), c.ticks);
    // Every tick starts with the model; a tick that held would skip the later parts, so
    // those are asked of the typical (median) tick.
    assert!(c.costs.iter().all(|cost| cost.counts[0] > 0));
    let spreads = c.instructions().unwrap();
    assert!(spreads.iter().all(|s| s.median > 0), "{spreads:?}");
    let summary = serde_json::to_value(&run.walk.summary).unwrap();
    let hil = &summary["hil"];
    assert_eq!(hil["max_torque_deviation_vs_host_nm"], 0.0);
    assert_eq!(hil["frames_rejected_by_firmware"], 0);
    assert_eq!(hil["replies_rejected_by_host"], 0);
    assert!(hil["instructions"]["tick"]["max"].as_u64().unwrap() > 0);
    println!("{}", experiments::runs::hil::cost_table(c));
}
