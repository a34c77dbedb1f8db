//! Hardware-in-the-loop: the release firmware in QEMU (mps2-an500, Cortex-M7) against the
//! same frame server and robot loop run on the host, fed the same bytes. Every reply's
//! motor torques, status and diagnostics must equal the host's bit for bit; corrupted,
//! short, oversized, mis-typed, out-of-order and other-version frames must be rejected,
//! counted and not acted on; the firmware's deadline must tick its loop without a frame
//! when none comes; the firmware's stack must stay inside its region; and no QEMU process
//! may outlive the test.
//!
//! `#[ignore]`d because it needs `qemu-system-arm`, `nm` and the firmware ELF, which
//! `cargo test --workspace` does not build. `.ci/firmware` builds the ELF and runs it with
//! `--ignored`; there, a missing tool or ELF fails the test (it panics with the reason)
//! instead of skipping it. `AMBER2_FIRMWARE_ELF` overrides the ELF's path.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::time::Duration;

use control_tick::protocol::{
    Answer, Decoder, Event, FrameCheck, LoopStatus, MAX_RAW, Rejection, Reply, WireFrame,
    cobs_decode, cobs_encode, crc32, encode,
};
use control_tick::sequence::{self, GOLDEN_EVENTS, Sequence};
use control_tick::{Configuration, NoProbe, RobotLoop, Server};
use experiments::runs::hil::link::{self as hil, HilConfig, HilError, HilLink};

/// Events of the test sequence sent to the firmware.
const EVENTS: u32 = 300;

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

/// The firmware's server and loop, on the host: fed the bytes the firmware is fed, it must
/// reply what the firmware replies.
struct Host {
    server: Server,
    robot: Box<RobotLoop>,
    replies: Decoder<Reply>,
}

impl Host {
    fn new() -> Self {
        let mut robot = Box::new(RobotLoop::UNSET);
        Configuration::firmware().set_up(&mut robot).unwrap();
        Self {
            server: Server::new(),
            robot,
            replies: Decoder::new(),
        }
    }

    fn decode(&mut self, frame: &WireFrame) -> Reply {
        let reply = frame.iter().find_map(|&b| match self.replies.push(b) {
            Some(Event::Accepted { payload, .. }) => Some(payload),
            _ => None,
        });
        reply.expect("the host's own reply decodes")
    }

    /// The replies to `bytes`, one per frame they end.
    fn send(&mut self, bytes: &[u8]) -> Vec<Reply> {
        let mut frames = Vec::new();
        for &b in bytes {
            if let Some(frame) = self.server.on_byte(b, &mut *self.robot, &mut NoProbe) {
                frames.push(frame);
            }
        }
        frames.iter().map(|f| self.decode(f)).collect()
    }

    /// The reply to a deadline without a frame.
    fn missing(&mut self) -> Reply {
        let frame = self.server.on_missing(&mut *self.robot, &mut NoProbe);
        self.decode(&frame)
    }
}

/// Everything but the cost (which only the firmware measures) is the host's, bit for bit.
fn assert_same(firmware: &Reply, host: &Reply, what: &str) {
    assert!(
        firmware.output.bits_eq(&host.output),
        "{what}: firmware {firmware:?}\nhost {host:?}"
    );
    assert_eq!(
        (
            firmware.echo,
            firmware.answers,
            firmware.rejected,
            firmware.last_rejection
        ),
        (host.echo, host.answers, host.rejected, host.last_rejection),
        "{what}"
    );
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

/// `frame` with byte `at` of its raw form set to `value`, the CRC made right again.
fn patched(frame: &WireFrame, at: usize, value: u8) -> Vec<u8> {
    let mut raw = [0u8; MAX_RAW];
    let n = cobs_decode(&frame[..frame.len() - 1], &mut raw).unwrap();
    raw[at] = value;
    let crc = crc32(&raw[..n - 4]);
    raw[n - 4..n].copy_from_slice(&crc.to_le_bytes());
    let mut out = WireFrame::new();
    assert!(cobs_encode(&raw[..n], &mut out));
    let mut bytes = out.to_vec();
    bytes.push(0);
    bytes
}

/// The tests share the process-wide Ctrl-C flag, so they take turns.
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
/// `.ci/firmware`) is also exactly what the host computes through the same server: one more
/// bit-for-bit check of target against host, and it needs no QEMU, so it runs with every
/// `cargo test`.
#[test]
fn the_golden_file_is_what_the_host_computes() {
    let golden = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../firmware/golden/golden.txt"),
    )
    .unwrap();
    let lines: Vec<&str> = golden.lines().collect();
    assert_eq!(lines[0], control_tick::text::GOLDEN_HEADER.trim_end());
    assert_eq!(
        lines.last(),
        Some(&"end: every event answered by one reply")
    );
    let events = &lines[1..lines.len() - 1];
    assert_eq!(events.len(), GOLDEN_EVENTS as usize);
    let sequence = Sequence::new().unwrap();
    let mut host = Host::new();
    for (k, line) in (0..).zip(events) {
        let reply = match sequence.event(k).wire(k + 1) {
            Some(bytes) => host.send(&bytes).pop().unwrap(),
            None => host.missing(),
        };
        let mut text = Text(Vec::new());
        control_tick::text::golden_line(&mut text, k, &reply);
        assert_eq!(
            String::from_utf8(text.0).unwrap().trim_end(),
            *line,
            "event {k}"
        );
    }
}

/// The firmware's next reply to anything but a deadline; each deadline's reply before it
/// (the firmware's deadline passing while the host was busy) is mirrored on the host and
/// compared, in the order the firmware sent them.
fn receive(link: &mut HilLink, host: &mut Host, missing: &mut u32, what: &str) -> Reply {
    loop {
        let reply = link.receive().unwrap_or_else(|e| panic!("{what}: {e}"));
        if reply.answers != Answer::Missing {
            return reply;
        }
        assert_same(&reply, &host.missing(), &format!("{what}: a deadline"));
        *missing += 1;
    }
}

#[test]
#[ignore = "needs qemu-system-arm and the firmware ELF: run by .ci/firmware"]
fn firmware_in_qemu_matches_the_host_bit_for_bit_and_rejects_bad_frames() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut link = start();
    let pid = link.pid();
    let sequence = Sequence::new().unwrap();
    let mut host = Host::new();
    let (mut compared, mut missing, mut bad) = (0, 0, 0);
    let mut statuses = std::collections::BTreeMap::<&str, u32>::new();
    // The reply to each event of the sequence (not to the bad frames between them).
    let mut replies = Vec::new();
    let mut count = |reply: &Reply| {
        let name = match reply.output.status {
            LoopStatus::Walking => "walking",
            LoopStatus::Held => "held",
            LoopStatus::SafeDamping => "safe damping",
            LoopStatus::MotorsOff => "motors off",
            _ => "other",
        };
        *statuses.entry(name).or_default() += 1;
    };

    for k in 0..EVENTS {
        let what = format!("event {k}");
        let Some(bytes) = sequence.event(k).wire(link.take_sequence()) else {
            // No frame: the firmware's deadline passes and it ticks without one.
            let reply = link
                .receive()
                .unwrap_or_else(|e| panic!("{what}, waiting for the deadline: {e}"));
            assert_eq!(reply.answers, Answer::Missing, "{what}");
            assert_same(&reply, &host.missing(), &what);
            count(&reply);
            replies.push(reply);
            missing += 1;
            continue;
        };
        link.send_raw(&bytes).unwrap();
        let reply = receive(&mut link, &mut host, &mut missing, &what);
        let expect = host.send(&bytes);
        assert_eq!(expect.len(), 1, "{what}");
        assert_same(&reply, &expect[0], &what);
        count(&reply);
        replies.push(reply);
        compared += 1;

        // Every 50 events, bad frames of each kind; each is answered by a tick without a
        // frame, on both sides.
        let bad_frame: Option<(Vec<u8>, Rejection)> = match k % 50 {
            10 => Some((
                sequence::corrupted(&encode(link.take_sequence(), &sequence.frame(k + 1))).to_vec(),
                Rejection::Crc,
            )),
            20 => Some((vec![0x03, 0x53, 0x02, 0x00], Rejection::Short)),
            25 => {
                let mut f = vec![0x42u8; 600];
                f.push(0);
                Some((f, Rejection::Oversized))
            }
            30 => Some((
                encode(reply.echo, &sequence.frame(k)).to_vec(),
                Rejection::OutOfOrder,
            )),
            35 => Some((
                encode(link.take_sequence(), &reply).to_vec(),
                Rejection::Kind,
            )),
            45 => Some((
                patched(&encode(link.take_sequence(), &sequence.frame(k + 1)), 1, 1),
                Rejection::Version,
            )),
            _ => None,
        };
        if let Some((bytes, why)) = bad_frame {
            let what = format!("{why:?} after event {k}");
            link.send_raw(&bytes).unwrap();
            let reply = receive(&mut link, &mut host, &mut missing, &what);
            let expect = host.send(&bytes);
            assert_eq!(reply.answers, Answer::Rejected, "{what}");
            assert_eq!(reply.last_rejection, Some(why), "{what}");
            assert_same(&reply, &expect[0], &what);
            bad += 1;
        }
    }

    // Garbage with no delimiter glues onto the next frame, which is lost with it (one
    // rejection); the frame after that is back in step.
    let mut bytes = vec![0x17, 0x99, 0x42, 0xFE];
    bytes.extend_from_slice(&encode(link.take_sequence(), &sequence.frame(EVENTS)));
    link.send_raw(&bytes).unwrap();
    let reply = receive(&mut link, &mut host, &mut missing, "the lost frame");
    assert_eq!(reply.answers, Answer::Rejected);
    assert_same(&reply, &host.send(&bytes)[0], "the lost frame");
    bad += 1;
    let bytes = encode(link.take_sequence(), &sequence.frame(EVENTS + 1));
    link.send_raw(&bytes).unwrap();
    let reply = receive(&mut link, &mut host, &mut missing, "after resync");
    assert_eq!(reply.answers, Answer::Frame);
    assert_same(&reply, &host.send(&bytes)[0], "after resync");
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
        "hil: {compared} frames and {missing} deadlines bit-identical to the host \
         ({statuses:?}), {bad} bad frames rejected and counted, firmware stack {used} of {} \
         bytes",
        top - bottom
    );
    // A count out of range and a NaN load: held by the loop (the last torques), and the
    // next frame walks on.
    for (k, check) in [
        (sequence::COUNT_GLITCH, FrameCheck::CountOutOfRange),
        (sequence::NON_FINITE, FrameCheck::NonFinite),
    ] {
        let (before, held, after) = (
            &replies[k as usize - 1],
            &replies[k as usize],
            &replies[k as usize + 1],
        );
        assert_eq!(
            (held.answers, held.output.status),
            (Answer::Frame, LoopStatus::Held),
            "event {k}"
        );
        assert_eq!(held.output.robot.frame, check, "event {k}");
        assert_eq!(
            held.output.torques, before.output.torques,
            "event {k}: the last torques"
        );
        assert_eq!(after.output.status, LoopStatus::Walking, "event {}", k + 1);
        assert_eq!(
            after.output.robot.frame,
            FrameCheck::Accepted,
            "event {}",
            k + 1
        );
    }
    assert!(statuses["walking"] > 200, "most ticks walk: {statuses:?}");
    assert!(
        statuses["motors off"] > 0,
        "the watchdog turned the motors off"
    );
    assert!(missing >= 21, "the silence's deadlines");

    drop(link);
    assert!(pid_gone(pid), "QEMU (pid {pid}) outlived its link");
}

#[test]
#[ignore = "needs qemu-system-arm and the firmware ELF: run by .ci/firmware"]
fn qemu_is_cleaned_up_after_a_timeout_an_error_and_ctrl_c() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    // A timeout: nothing was sent, so no reply comes (the loop waits for its first frame
    // without a deadline).
    let mut config = HilConfig::new(elf());
    config.reply_timeout = Duration::from_millis(300);
    let mut link = HilLink::start(&config).unwrap();
    let pid = link.pid();
    assert!(matches!(link.receive(), Err(HilError::Timeout(_))));
    drop(link);
    assert!(pid_gone(pid), "after a timeout");

    // A failure part-way: the caller bails out with `?` and the link is dropped.
    fn fails_midway(pid: &mut u32) -> Result<(), HilError> {
        let mut link = start();
        *pid = link.pid();
        let sequence = Sequence::new().unwrap();
        link.exchange(&sequence.frame(0))?;
        Err(HilError::Timeout(Duration::ZERO))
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
    let deadline = std::time::Instant::now() + Duration::from_secs(5);
    while !hil::interrupted() && std::time::Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(10));
    }
    assert!(matches!(link.receive(), Err(HilError::Interrupted)));
    drop(link);
    hil::clear_interrupt();
    assert!(pid_gone(pid), "after Ctrl-C");
}

/// The reset command: carried out and answered with the command in force; the firmware's
/// loop is then starting again (no deadline runs, so nothing comes unasked), and the next
/// frame starts a new walk.
#[test]
#[ignore = "needs qemu-system-arm and the firmware ELF: run by .ci/firmware"]
fn the_reset_command_restarts_the_firmwares_loop() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut link = start();
    let sequence = Sequence::new().unwrap();
    let (_, first) = link.exchange(&sequence.frame(0)).unwrap();
    assert_eq!(first.output.status, LoopStatus::Walking);
    let (echo, reply) = link.command(control_tick::Command::Reset).unwrap();
    assert_eq!((reply.answers, reply.echo), (Answer::Command, echo));
    assert!(reply.output.bits_eq(&first.output), "the command in force");
    link.set_reply_timeout(Duration::from_millis(500));
    assert!(matches!(link.receive(), Err(HilError::Timeout(_))));
    link.set_reply_timeout(Duration::from_secs(10));
    let (_, again) = link.exchange(&sequence.frame(1)).unwrap();
    assert_eq!(again.output.status, LoopStatus::Walking);
    assert_eq!(again.output.robot.step, 0);
    assert_eq!(again.answers, Answer::Frame);
}

/// The HIL walk (`host-sim hil`) closes the loop through the firmware: every sample the
/// host's plant applies the firmware's motor torques, computed from the plant's sensor
/// frames (the touchdown interrupts' included), which equal the host loop's bit for bit,
/// and every reply carries what each part of its tick cost on the target.
#[test]
#[ignore = "needs qemu-system-arm and the firmware ELF: run by .ci/firmware"]
fn the_hil_walk_applies_the_firmwares_torques_bit_identical_to_the_hosts() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut walk = experiments::runs::walk::WalkSettings::main_job();
    walk.steps = 2;
    walk.cross_check = false;
    let settings = experiments::runs::hil::HilSettings {
        walk,
        link: HilConfig::new(elf()),
    };
    let run = experiments::runs::hil::run(&settings).unwrap_or_else(|e| panic!("{e}"));
    let c = &run.comparison;
    assert_eq!(c.ticks, run.walk.ticks.len(), "one exchange per sample");
    assert!(c.ticks > 100, "{} ticks", c.ticks);
    assert_eq!(c.bit_identical_ticks, c.ticks);
    assert_eq!(c.max_torque_deviation, 0.0);
    assert_eq!((c.frames_rejected, c.replies_rejected), (0, 0));
    assert_eq!(c.costs.len(), c.ticks);
    // The walk stops at its second impact, before a sample reads it: one touchdown.
    assert_eq!(c.touchdown_costs.len(), 1, "the first step's touchdown");
    // Every tick starts in the loop's part; a tick that held would skip the walking
    // controller's later parts, so those are asked of the typical (median) tick.
    assert!(c.costs.iter().all(|cost| cost.counts[7] > 0));
    let spreads = c.instructions().unwrap();
    assert!(spreads.iter().all(|s| s.median > 0), "{spreads:?}");
    let summary = serde_json::to_value(&run.walk.summary).unwrap();
    let hil = &summary["hil"];
    assert_eq!(hil["max_torque_deviation_vs_host_nm"], 0.0);
    assert_eq!(hil["frames_rejected_by_firmware"], 0);
    assert_eq!(hil["replies_rejected_by_host"], 0);
    assert_eq!(hil["touchdown_ticks"], 1);
    assert!(hil["instructions"]["tick"]["max"].as_u64().unwrap() > 0);
    assert!(
        hil["touchdown_instructions"]["robot"]["max"]
            .as_u64()
            .unwrap()
            > 0
    );
    println!("{}", experiments::runs::hil::cost_table(c));
}
