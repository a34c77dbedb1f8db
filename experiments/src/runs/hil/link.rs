//! Hardware-in-the-loop link to the firmware running in QEMU: starts
//! `qemu-system-arm -machine mps2-an500 -cpu cortex-m7` on the firmware ELF as a child
//! process, talks to the firmware's UART with `control_tick::protocol` frames, and makes sure
//! the child is gone on every way out.
//!
//! Owns the QEMU process, its UART and monitor connections and the host's end of the frame
//! exchange. Does not own the frame format (`control_tick::protocol`) or what the firmware
//! computes.
//!
//! # Why a Unix socket for the UART
//!
//! QEMU's UART is a chardev `socket,path=…,server=on,wait=on` that this side connects to:
//! - it is binary-clean: with `-nographic` alone the UART shares stdio with QEMU's monitor
//!   multiplexer, which reads 0x01 (Ctrl-A) as an escape, and COBS frames contain 0x01;
//!   a pty would need raw-mode termios set up on top;
//! - the standard library's `UnixStream` has read timeouts, which is what a reply deadline
//!   is made of (stdio pipes would need a reader thread);
//! - `wait=on` holds the guest until the host has connected, so no byte is lost at boot;
//! - a socket file in a private temporary directory cannot collide with anyone else's run,
//!   as a TCP port could.
//!
//! QEMU's stdout is discarded and its stderr kept for the error if it dies. A second socket
//! carries QEMU's human monitor, used to read the target's RAM (stack depth).
//!
//! # Cleanup
//!
//! [`HilLink`]'s `Drop` kills the child by its handle and waits for it, so a failure, a
//! timeout or a panic unwinding through the caller all end QEMU. Ctrl-C: after
//! [`install_interrupt_handler`], SIGINT sets a flag that every wait checks, so the caller
//! gets [`HilError::Interrupted`] and the link is dropped on the way out.

use std::io::{self, Read, Write};
use std::os::unix::net::UnixStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::time::{Duration, Instant};

use control_tick::SensorFrame;
use control_tick::protocol::{self, Answer, Decoder, Event, Rejection, Reply, encode};

/// Instructions per SysTick count under `-icount shift=0` on mps2-an500: each instruction
/// takes 1 ns of virtual time and SysTick counts at 25 MHz, so a count is 40 instructions
/// (the firmware's `timing::INSTRUCTIONS_PER_COUNT`, the same fact on the target's side).
pub const QEMU_INSTRUCTIONS_PER_COUNT: u32 = 40;

/// The command that builds the ELF a link expects, from the repository root.
pub const BUILD_COMMAND: &str = "(cd firmware && scripts/cargo build --release)";

/// How a [`HilLink`] starts QEMU and how long it waits.
#[derive(Clone, Debug)]
pub struct HilConfig {
    /// The QEMU binary (looked up on `PATH` if it has no directory part).
    pub qemu: PathBuf,
    /// The firmware ELF.
    pub elf: PathBuf,
    /// Run QEMU with `-icount shift=0`: one instruction per nanosecond of virtual time, so
    /// the SysTick counts in each reply's cost are instruction counts (×
    /// [`QEMU_INSTRUCTIONS_PER_COUNT`]), deterministic.
    pub icount: bool,
    /// How long QEMU may take to open its UART socket.
    pub start_timeout: Duration,
    /// How long a reply may take.
    pub reply_timeout: Duration,
}

impl HilConfig {
    /// `qemu-system-arm` from `PATH`, the given ELF, `-icount shift=0`, 10 s to start and
    /// 10 s per reply (generous: a tick is well under a millisecond of emulated time, but the
    /// machine is shared and these are deadlines against a hang, not measurements).
    #[must_use]
    pub fn new(elf: impl Into<PathBuf>) -> Self {
        Self {
            qemu: PathBuf::from("qemu-system-arm"),
            elf: elf.into(),
            icount: true,
            start_timeout: Duration::from_secs(10),
            reply_timeout: Duration::from_secs(10),
        }
    }
}

/// What can go wrong on the link.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum HilError {
    /// The firmware ELF does not exist.
    #[error(
        "firmware ELF {0} not found: build it first, from the repository root: {BUILD_COMMAND}"
    )]
    MissingElf(PathBuf),
    /// QEMU could not be started.
    #[error("cannot start {program}: {source}")]
    Spawn {
        /// The program that was run.
        program: PathBuf,
        /// Why it could not be.
        source: io::Error,
    },
    /// QEMU exited by itself.
    #[error("QEMU exited ({status}): {stderr}")]
    QemuExited {
        /// Its exit status.
        status: ExitStatus,
        /// What it wrote to stderr.
        stderr: String,
    },
    /// QEMU did not open a socket in time.
    #[error("QEMU did not open {socket} within {timeout:?}")]
    StartTimeout {
        /// The socket it should have opened.
        socket: PathBuf,
        /// How long we waited.
        timeout: Duration,
    },
    /// No reply frame arrived in time.
    #[error("no reply from the firmware within {0:?}")]
    Timeout(Duration),
    /// A reply frame failed the host's checks.
    #[error("reply frame rejected by the host: {0}")]
    BadReply(Rejection),
    /// The firmware's frame deadline passed before the host's frame arrived: its loop ticked
    /// without a frame (the watchdog's tick), which the host's loop did not, so the two are
    /// no longer in lockstep.
    #[error(
        "the firmware's frame deadline passed before the host's frame (the host paused longer \
         than the deadline, in the emulated core's time): its loop ticked without a frame, \
         after frame {echo}"
    )]
    MissedDeadline {
        /// The last frame the firmware had accepted.
        echo: u32,
    },
    /// The firmware did not carry out a command (to stand, an image without the standing
    /// controller: build it with the feature `standing`).
    #[error(
        "the firmware answered a command with {answer:?}: an image without the standing \
         controller refuses to stand (build it with --features standing)"
    )]
    CommandRefused {
        /// Its answer.
        answer: Answer,
    },
    /// The QEMU monitor did not answer as expected.
    #[error("QEMU monitor: {0}")]
    Monitor(String),
    /// Ctrl-C was pressed.
    #[error("interrupted (Ctrl-C)")]
    Interrupted,
    /// Socket or file i/o failed.
    #[error("i/o: {0}")]
    Io(#[from] io::Error),
}

static INTERRUPTED: AtomicBool = AtomicBool::new(false);
static HANDLER: OnceLock<Result<(), String>> = OnceLock::new();

/// Makes Ctrl-C (SIGINT) set a flag that every wait on the link checks, so a run in progress
/// returns [`HilError::Interrupted`] and its QEMU is killed when the link is dropped.
/// Idempotent; fails if another SIGINT handler was installed through `ctrlc` first.
pub fn install_interrupt_handler() -> Result<(), HilError> {
    HANDLER
        .get_or_init(|| {
            ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst))
                .map_err(|e| e.to_string())
        })
        .clone()
        .map_err(|e| HilError::Io(io::Error::other(e)))
}

/// Whether Ctrl-C has been pressed since the start or the last [`clear_interrupt`].
#[must_use]
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}

/// Forgets an earlier Ctrl-C (for a caller that handled it and goes on).
pub fn clear_interrupt() {
    INTERRUPTED.store(false, Ordering::SeqCst);
}

/// A private directory for the sockets, removed when dropped.
#[derive(Debug)]
struct ScratchDir(PathBuf);

impl ScratchDir {
    fn new() -> io::Result<Self> {
        static COUNTER: AtomicU32 = AtomicU32::new(0);
        let n = COUNTER.fetch_add(1, Ordering::SeqCst);
        let path = std::env::temp_dir().join(format!("amber2-hil-{}-{n}", std::process::id()));
        std::fs::create_dir(&path)?;
        Ok(Self(path))
    }
}

impl Drop for ScratchDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A running firmware in QEMU and the host's end of its UART.
pub struct HilLink {
    child: Child,
    uart: UnixStream,
    monitor: UnixStream,
    decoder: Decoder<Reply>,
    pending: Vec<u8>,
    next_sequence: u32,
    reply_timeout: Duration,
    scratch: ScratchDir,
}

impl std::fmt::Debug for HilLink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HilLink")
            .field("pid", &self.child.id())
            .field("next_sequence", &self.next_sequence)
            .finish_non_exhaustive()
    }
}

/// How much of the firmware's RAM a run used: the static (`.data` and `.bss`, from RAM's
/// start to cortex-m-rt's `_stack_end`) and the deepest the stack went (cortex-m-rt paints
/// `_stack_end.._stack_start` at reset; the lowest word no longer painted is the deepest the
/// run reached, interrupts included).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct RamUse {
    /// `.data` and `.bss`, bytes.
    pub static_bytes: u32,
    /// The deepest the stack went, bytes.
    pub stack_bytes: u32,
    /// The stack's region, bytes (what the static leaves of RAM).
    pub stack_region_bytes: u32,
}

impl RamUse {
    /// Static and stack, bytes.
    #[must_use]
    pub fn total(&self) -> u32 {
        self.static_bytes + self.stack_bytes
    }
}

/// The ELF's RAM bounds: RAM's start (`__sdata`), the static's end (`_stack_end`) and the
/// stack's top (`_stack_start`), cortex-m-rt's symbols.
fn ram_symbols(elf: &Path) -> Result<[u32; 3], HilError> {
    use object::{Object, ObjectSymbol};
    let bad = |why: String| HilError::Io(io::Error::other(format!("{}: {why}", elf.display())));
    let data = std::fs::read(elf)?;
    let file = object::File::parse(&*data).map_err(|e| bad(e.to_string()))?;
    let find = |name: &str| {
        file.symbols()
            .find(|s| s.name() == Ok(name))
            .and_then(|s| u32::try_from(s.address()).ok())
            .ok_or_else(|| bad(format!("no symbol {name}")))
    };
    Ok([find("__sdata")?, find("_stack_end")?, find("_stack_start")?])
}

impl HilLink {
    /// Starts QEMU on the ELF and connects to its UART and monitor.
    pub fn start(config: &HilConfig) -> Result<Self, HilError> {
        if !config.elf.is_file() {
            return Err(HilError::MissingElf(config.elf.clone()));
        }
        let scratch = ScratchDir::new()?;
        let uart_path = scratch.0.join("uart.sock");
        let monitor_path = scratch.0.join("monitor.sock");
        let child = Command::new(&config.qemu)
            .args(["-machine", "mps2-an500", "-cpu", "cortex-m7", "-nographic"])
            .arg("-chardev")
            .arg(format!(
                "socket,id=uart0,path={},server=on,wait=on",
                uart_path.display()
            ))
            .args(["-serial", "chardev:uart0"])
            .arg("-monitor")
            .arg(format!(
                "unix:{},server=on,wait=off",
                monitor_path.display()
            ))
            .args(["-semihosting-config", "enable=on,target=native"])
            .args(if config.icount {
                &["-icount", "shift=0"][..]
            } else {
                &[]
            })
            .arg("-kernel")
            .arg(&config.elf)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|source| HilError::Spawn {
                program: config.qemu.clone(),
                source,
            })?;
        // From here on a failure must not leak the child: hold it in a guard until the link
        // owns it.
        let mut guard = ChildGuard(Some(child));
        let deadline = Instant::now() + config.start_timeout;
        let uart = connect(&mut guard, &uart_path, deadline, config.start_timeout)?;
        let monitor = connect(&mut guard, &monitor_path, deadline, config.start_timeout)?;
        uart.set_read_timeout(Some(Duration::from_millis(50)))?;
        monitor.set_read_timeout(Some(Duration::from_millis(50)))?;
        let Some(child) = guard.0.take() else {
            return Err(HilError::Io(io::Error::other("child handle lost")));
        };
        let mut link = Self {
            child,
            uart,
            monitor,
            decoder: Decoder::new(),
            pending: Vec::new(),
            next_sequence: 1,
            reply_timeout: config.reply_timeout,
            scratch,
        };
        link.monitor_command(None)?;
        Ok(link)
    }

    /// QEMU's process id.
    #[must_use]
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// The sequence number the next [`HilLink::exchange`] will use.
    #[must_use]
    pub fn next_sequence(&self) -> u32 {
        self.next_sequence
    }

    /// Takes the next sequence number for a frame the caller encodes and sends itself
    /// ([`HilLink::send_raw`]), so that the link's own frames stay in order after it.
    pub fn take_sequence(&mut self) -> u32 {
        let sequence = self.next_sequence;
        self.next_sequence = sequence.wrapping_add(1);
        sequence
    }

    /// How long [`HilLink::receive`] waits from now on.
    pub fn set_reply_timeout(&mut self, timeout: Duration) {
        self.reply_timeout = timeout;
    }

    /// Reply frames this side rejected so far.
    #[must_use]
    pub fn replies_rejected(&self) -> u32 {
        self.decoder.rejected()
    }

    /// Sends the sensor frame `frame` with the next sequence number and waits for the reply
    /// to it. Returns the sequence number used and the reply (check what it answers: the
    /// firmware may have rejected the frame). A reply to a missed deadline before it is an
    /// error ([`HilError::MissedDeadline`]).
    pub fn exchange(&mut self, frame: &SensorFrame) -> Result<(u32, Reply), HilError> {
        let sequence = self.take_sequence();
        self.send_raw(&encode(sequence, frame))?;
        let reply = self.receive()?;
        if reply.answers == Answer::Missing {
            return Err(HilError::MissedDeadline { echo: reply.echo });
        }
        Ok((sequence, reply))
    }

    /// Sends `command` with the next sequence number and waits for the reply.
    pub fn command(&mut self, command: protocol::Command) -> Result<(u32, Reply), HilError> {
        let sequence = self.take_sequence();
        self.send_raw(&encode(sequence, &command))?;
        Ok((sequence, self.receive()?))
    }

    /// Sends bytes as they are (for injecting bad frames); read the replies with
    /// [`HilLink::receive`], one per frame the bytes end.
    pub fn send_raw(&mut self, bytes: &[u8]) -> Result<(), HilError> {
        self.uart.write_all(bytes)?;
        self.uart.flush()?;
        Ok(())
    }

    /// Waits for the next reply frame, whatever it answers.
    pub fn receive(&mut self) -> Result<Reply, HilError> {
        let deadline = Instant::now() + self.reply_timeout;
        loop {
            while !self.pending.is_empty() {
                let byte = self.pending.remove(0);
                match self.decoder.push(byte) {
                    Some(Event::Accepted { payload, .. }) => return Ok(payload),
                    Some(Event::Rejected(why)) => return Err(HilError::BadReply(why)),
                    None => {}
                }
            }
            self.check_alive()?;
            if interrupted() {
                return Err(HilError::Interrupted);
            }
            if Instant::now() >= deadline {
                return Err(HilError::Timeout(self.reply_timeout));
            }
            let mut buf = [0u8; 512];
            match self.uart.read(&mut buf) {
                Ok(0) => self.check_alive()?,
                Ok(n) => self.pending.extend_from_slice(&buf[..n]),
                Err(e) if would_block(&e) => {}
                Err(e) => return Err(e.into()),
            }
        }
    }

    /// `len` bytes of the target's memory from physical address `address`, through QEMU's
    /// monitor (`pmemsave`), with the guest paused meanwhile.
    pub fn read_memory(&mut self, address: u32, len: u32) -> Result<Vec<u8>, HilError> {
        let file = self.scratch.0.join("memory.bin");
        self.monitor_command(Some("stop"))?;
        self.monitor_command(Some(&format!(
            "pmemsave {address:#x} {len} \"{}\"",
            file.display()
        )))?;
        self.monitor_command(Some("cont"))?;
        let bytes = std::fs::read(&file)?;
        if bytes.len() != len as usize {
            return Err(HilError::Monitor(format!(
                "pmemsave wrote {} bytes, not {len}",
                bytes.len()
            )));
        }
        Ok(bytes)
    }

    /// The RAM the run has used so far ([`RamUse`]), read from the target's memory; `elf`
    /// is the image QEMU runs.
    pub fn ram_use(&mut self, elf: &Path) -> Result<RamUse, HilError> {
        let [ram, bottom, top] = ram_symbols(elf)?;
        let region = top.saturating_sub(bottom);
        let painted = self.read_memory(bottom, region)?;
        let untouched = painted
            .chunks_exact(4)
            .take_while(|w| *w == [0xCC; 4])
            .count();
        let untouched = u32::try_from(untouched * 4).unwrap_or(u32::MAX);
        Ok(RamUse {
            static_bytes: bottom.saturating_sub(ram),
            stack_bytes: region.saturating_sub(untouched),
            stack_region_bytes: region,
        })
    }

    /// Kills QEMU and waits for it; returns how it ended. (Dropping the link does the same.)
    pub fn shutdown(mut self) -> Result<ExitStatus, HilError> {
        self.child.kill()?;
        Ok(self.child.wait()?)
    }

    /// Sends a monitor command (or none, to read the greeting) and waits for the next prompt.
    fn monitor_command(&mut self, command: Option<&str>) -> Result<String, HilError> {
        let deadline = Instant::now() + self.reply_timeout;
        let monitor = &mut self.monitor;
        if let Some(command) = command {
            monitor.write_all(command.as_bytes())?;
            monitor.write_all(b"\n")?;
        }
        let mut answer = Vec::new();
        let mut buf = [0u8; 256];
        while !answer.ends_with(b"(qemu) ") {
            if Instant::now() >= deadline {
                return Err(HilError::Monitor(format!(
                    "no prompt after {command:?} within {:?}",
                    self.reply_timeout
                )));
            }
            match monitor.read(&mut buf) {
                Ok(0) => return Err(HilError::Monitor("monitor closed".into())),
                Ok(n) => answer.extend_from_slice(&buf[..n]),
                Err(e) if would_block(&e) => {}
                Err(e) => return Err(e.into()),
            }
        }
        Ok(String::from_utf8_lossy(&answer).into_owned())
    }

    fn check_alive(&mut self) -> Result<(), HilError> {
        if let Some(status) = self.child.try_wait()? {
            return Err(HilError::QemuExited {
                status,
                stderr: read_stderr(&mut self.child),
            });
        }
        Ok(())
    }
}

impl Drop for HilLink {
    fn drop(&mut self) {
        // Killing an exited child fails harmlessly; waiting reaps it either way.
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Owns the child until [`HilLink`] does, killing it if start-up fails.
struct ChildGuard(Option<Child>);

impl Drop for ChildGuard {
    fn drop(&mut self) {
        if let Some(child) = self.0.as_mut() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

fn connect(
    guard: &mut ChildGuard,
    socket: &Path,
    deadline: Instant,
    timeout: Duration,
) -> Result<UnixStream, HilError> {
    loop {
        if let Some(child) = guard.0.as_mut()
            && let Some(status) = child.try_wait()?
        {
            return Err(HilError::QemuExited {
                status,
                stderr: read_stderr(child),
            });
        }
        if interrupted() {
            return Err(HilError::Interrupted);
        }
        if let Ok(stream) = UnixStream::connect(socket) {
            return Ok(stream);
        }
        if Instant::now() >= deadline {
            return Err(HilError::StartTimeout {
                socket: socket.to_path_buf(),
                timeout,
            });
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

fn read_stderr(child: &mut Child) -> String {
    let mut text = String::new();
    if let Some(stderr) = child.stderr.as_mut() {
        let _ = stderr.read_to_string(&mut text);
    }
    text.trim().to_owned()
}

fn would_block(e: &io::Error) -> bool {
    matches!(
        e.kind(),
        io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut | io::ErrorKind::Interrupted
    )
}

#[cfg(test)]
mod tests {
    //! The host side of the codec: CRC-32 against the `crc` crate, and round trips and
    //! corruption of arbitrary sensor frames, commands and replies (proptest).
    use super::*;
    use control_tick::protocol::{
        ControlStatus, Diagnostics, FootState, FrameCheck, LoopDiagnostics, LoopStatus, MAX_WIRE,
        Message, QpStatus, TickCost, TickOutput, Uplink, WireFrame, cobs_decode, cobs_encode,
        crc32,
    };
    use controller::robot::{
        FootContact, Imu, Leg, LimitActivity, SafetyCause, SensorHealth, SupervisorState,
        TouchdownSource,
    };
    use proptest::prelude::*;

    fn any_f64() -> impl Strategy<Value = f64> {
        // Every bit pattern, NaNs with payloads included: the wire must carry them all.
        any::<u64>().prop_map(f64::from_bits)
    }

    fn any_frame() -> impl Strategy<Value = SensorFrame> {
        (
            any::<u32>(),
            any_f64(),
            prop::array::uniform6(any::<i32>()),
            prop::option::of(prop::array::uniform6(any_f64())),
            prop::array::uniform4(any_f64()),
            prop::option::of((any_f64(), any_f64())),
        )
            .prop_map(
                |(sequence, time, encoder_counts, joint_rates, loads, imu)| SensorFrame {
                    sequence,
                    time,
                    encoder_counts,
                    joint_rates,
                    contact: [
                        FootContact {
                            heel: loads[0],
                            toe: loads[1],
                        },
                        FootContact {
                            heel: loads[2],
                            toe: loads[3],
                        },
                    ],
                    imu: imu.map(|(pitch, pitch_rate)| Imu { pitch, pitch_rate }),
                },
            )
    }

    fn any_supervisor() -> impl Strategy<Value = SupervisorState> {
        let cause = prop_oneof![
            any_f64().prop_map(|pitch| SafetyCause::TorsoPitch { pitch }),
            any_f64().prop_map(|height| SafetyCause::HipHeight { height }),
            any_f64().prop_map(|roll| SafetyCause::FootRoll { roll }),
            any::<u32>().prop_map(|ticks| SafetyCause::SustainedHold { ticks }),
            any::<u32>().prop_map(|ticks| SafetyCause::Watchdog { ticks }),
        ];
        prop_oneof![
            Just(SupervisorState::Starting),
            Just(SupervisorState::Walking),
            cause
                .clone()
                .prop_map(|cause| SupervisorState::SafeDamping { cause }),
            cause.prop_map(|cause| SupervisorState::MotorsOff { cause }),
        ]
    }

    fn any_robot() -> impl Strategy<Value = LoopDiagnostics> {
        (
            (any::<bool>(), any::<u32>(), any_f64(), any_supervisor()),
            (
                0u8..=6,
                0usize..4,
                prop::array::uniform2((any::<bool>(), 0usize..3)),
            ),
            (0u8..64, 0u8..64, prop::array::uniform6(any_f64())),
        )
            .prop_map(
                |((right, step, tau, supervisor), (frame, touchdown, feet), (sat, rate, rates))| {
                    let healths = [
                        SensorHealth::Healthy,
                        SensorHealth::Stuck,
                        SensorHealth::Dead,
                    ];
                    LoopDiagnostics {
                        stance: if right { Leg::Right } else { Leg::Left },
                        step,
                        tau,
                        supervisor,
                        frame: FrameCheck::from_code(frame).unwrap(),
                        touchdown: [
                            None,
                            Some(TouchdownSource::Contact),
                            Some(TouchdownSource::Kinematic),
                            Some(TouchdownSource::WeightTransfer),
                        ][touchdown],
                        feet: feet.map(|(loaded, h)| FootState {
                            loaded,
                            health: healths[h],
                        }),
                        limits: LimitActivity {
                            saturated: sat,
                            rate_limited: rate,
                        },
                        rates,
                    }
                },
            )
    }

    fn any_reply() -> impl Strategy<Value = Reply> {
        (
            (
                any::<u32>(),
                0u8..=3,
                prop::array::uniform6(any_f64()),
                0u8..=5,
            ),
            (prop::array::uniform11(any_f64()), any::<u32>(), 0u8..=6),
            any_robot(),
            (any::<u32>(), 0u8..=9, prop::array::uniform8(any::<u32>())),
        )
            .prop_map(
                |(
                    (echo, answers, torques, status),
                    (d, iterations, tick),
                    robot,
                    (rejected, why, counts),
                )| Reply {
                    echo,
                    answers: Answer::from_code(answers).unwrap(),
                    output: TickOutput {
                        torques,
                        status: LoopStatus::from_code(status).unwrap(),
                        walking: Diagnostics {
                            tick: ControlStatus::from_code(tick).unwrap_or(ControlStatus::NotRun),
                            wrench: [d[0], d[1], d[2]],
                            barriers: [d[3], d[4], d[5], d[6], d[7]],
                            clf_relaxations: [d[8], d[9], d[10]],
                            qp_iterations: iterations,
                            qp_status: QpStatus::Infeasible,
                        },
                        robot,
                    },
                    rejected,
                    last_rejection: Rejection::from_code(why),
                    cost: TickCost { counts },
                },
            )
    }

    fn decode_all<P: Message>(bytes: &[u8]) -> (Vec<Event<P>>, Decoder<P>) {
        let mut d = Decoder::<P>::new();
        let events = bytes.iter().filter_map(|&b| d.push(b)).collect();
        (events, d)
    }

    fn bits<const N: usize>(v: &[f64; N]) -> [u64; N] {
        v.map(f64::to_bits)
    }

    #[test]
    fn crc32_matches_the_crc_crate() {
        let oracle = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);
        let mut data = Vec::new();
        for n in 0..600u32 {
            data.push((n.wrapping_mul(2_654_435_761) >> 13) as u8);
            assert_eq!(
                crc32(&data),
                oracle.checksum(&data),
                "length {}",
                data.len()
            );
        }
    }

    proptest! {
        #[test]
        fn sensor_frames_round_trip_bit_for_bit(seq in any::<u32>(), f in any_frame()) {
            let frame = encode(seq, &f);
            prop_assert!(frame.len() <= MAX_WIRE);
            let (events, d) = decode_all::<Uplink>(&frame);
            prop_assert_eq!(events.len(), 1);
            let Event::Accepted { sequence, payload: Uplink::Sensor(payload) } = events[0] else {
                return Err(TestCaseError::fail(format!("{events:?}")));
            };
            prop_assert_eq!(sequence, seq);
            prop_assert_eq!(payload.sequence, f.sequence);
            prop_assert_eq!(payload.time.to_bits(), f.time.to_bits());
            prop_assert_eq!(payload.encoder_counts, f.encoder_counts);
            prop_assert_eq!(payload.joint_rates.map(|r| bits(&r)), f.joint_rates.map(|r| bits(&r)));
            let loads = |c: &[FootContact; 2]| [c[0].heel, c[0].toe, c[1].heel, c[1].toe];
            prop_assert_eq!(bits(&loads(&payload.contact)), bits(&loads(&f.contact)));
            let imu = |i: Option<Imu>| i.map(|i| bits(&[i.pitch, i.pitch_rate]));
            prop_assert_eq!(imu(payload.imu), imu(f.imu));
            prop_assert_eq!(d.rejected(), 0);
        }

        #[test]
        fn replies_round_trip_bit_for_bit(seq in any::<u32>(), r in any_reply()) {
            let (events, _) = decode_all::<Reply>(&encode(seq, &r));
            let [Event::Accepted { payload, .. }] = events[..] else {
                return Err(TestCaseError::fail(format!("{events:?}")));
            };
            prop_assert!(payload.output.bits_eq(&r.output));
            prop_assert_eq!(payload.echo, r.echo);
            prop_assert_eq!(payload.answers, r.answers);
            prop_assert_eq!(payload.cost, r.cost);
            prop_assert_eq!(payload.rejected, r.rejected);
            prop_assert_eq!(payload.last_rejection, r.last_rejection);
            prop_assert_eq!(payload.output.robot.supervisor.name(), r.output.robot.supervisor.name());
        }

        #[test]
        fn a_corrupted_frame_is_never_accepted(
            f in any_frame(),
            at in any::<prop::sample::Index>(),
            mask in 1u8..=255,
        ) {
            let mut frame = encode(5, &f).to_vec();
            let i = at.index(frame.len());
            frame[i] ^= mask;
            let (events, d) = decode_all::<Uplink>(&frame);
            prop_assert!(events.iter().all(|e| matches!(e, Event::Rejected(_))), "{:?}", events);
            prop_assert_eq!(d.last_sequence(), None);
        }

        #[test]
        fn a_frame_of_another_version_is_refused_as_such(
            f in any_frame(),
            version in any::<u8>().prop_filter("another version", |&v| v != control_tick::protocol::VERSION),
        ) {
            let frame = encode(5, &f);
            let mut raw = [0u8; 512];
            let n = cobs_decode(&frame[..frame.len() - 1], &mut raw).unwrap();
            raw[1] = version;
            let crc = crc32(&raw[..n - 4]);
            raw[n - 4..n].copy_from_slice(&crc.to_le_bytes());
            let mut out = WireFrame::new();
            prop_assert!(cobs_encode(&raw[..n], &mut out));
            let mut bytes = out.to_vec();
            bytes.push(0);
            let (events, d) = decode_all::<Uplink>(&bytes);
            prop_assert_eq!(events, vec![Event::Rejected(Rejection::Version)]);
            prop_assert_eq!(d.rejected(), 1);
        }

        #[test]
        fn cobs_round_trips_any_bytes(raw in prop::collection::vec(any::<u8>(), 0..=256)) {
            let mut out = WireFrame::new();
            prop_assert!(cobs_encode(&raw, &mut out));
            prop_assert!(out.iter().all(|&b| b != 0));
            let mut back = [0u8; 1024];
            let n = cobs_decode(&out, &mut back).unwrap();
            prop_assert_eq!(&back[..n], &raw[..]);
        }
    }

    #[test]
    fn a_command_round_trips() {
        let reset = protocol::Command::Reset;
        let (events, _) = decode_all::<Uplink>(&encode(3, &reset));
        assert_eq!(
            events,
            [Event::Accepted {
                sequence: 3,
                payload: Uplink::Command(reset)
            }]
        );
    }

    #[test]
    fn a_missing_elf_is_an_error_not_a_skip() {
        let err = HilLink::start(&HilConfig::new("/nonexistent/firmware.elf")).unwrap_err();
        assert!(matches!(err, HilError::MissingElf(_)), "{err}");
    }

    #[test]
    fn a_missing_qemu_is_an_error() {
        // Any existing file stands in for the ELF; the program is what is missing.
        let mut config = HilConfig::new(env!("CARGO_MANIFEST_DIR").to_owned() + "/Cargo.toml");
        config.qemu = PathBuf::from("/nonexistent/qemu-system-arm");
        let err = HilLink::start(&config).unwrap_err();
        assert!(matches!(err, HilError::Spawn { .. }), "{err}");
    }
}
