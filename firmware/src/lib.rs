//! The AMBER2 controller's Cortex-M7 image: board support for the QEMU mps2-an500 and the
//! STM32H743 memory layouts (serial port, instruction timer, run exit), the one place that
//! chooses the per-tick controller (the robot loop) and the frame deadline, and the
//! measurement helpers (tick probe, stopwatch, stack paint, square roots). The binaries are
//! thin entry points on it: `firmware` (src/main.rs) serves the plant over the UART, `golden`
//! prints the fixed test sequence, `measure` and `tick_once` count instructions.
//!
//! No heap and no allocator: every buffer is a fixed-size array or a `heapless` vector, and
//! the controller and link state live in statics.
#![no_std]
#![deny(missing_docs)]
// Raw register and linker-symbol access is confined to `board` and `timing`, and the one
// static handed out by reference to `place!`; each allows `unsafe` locally and says why each
// access is sound.
#![deny(unsafe_code)]
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[cfg(all(feature = "qemu", feature = "stm32h743"))]
compile_error!(
    "features `qemu` and `stm32h743` select different boards: enable exactly one \
     (`--no-default-features --features stm32h743` for the real part)"
);
#[cfg(not(any(feature = "qemu", feature = "stm32h743")))]
compile_error!("enable one board feature: `qemu` (the default) or `stm32h743`");
#[cfg(not(all(target_arch = "arm", target_os = "none")))]
compile_error!(
    "the firmware builds for thumbv7em-none-eabihf only: run cargo from firmware/, whose \
     .cargo/config.toml sets the target and -C target-cpu=cortex-m7"
);

pub mod board;
pub mod timing;

use control_tick::{Configuration, RobotLoop, SolvedClfs};

/// The per-tick controller this image runs: the robot loop, with the walking controller
/// inside, on the project's default configuration ([`Configuration::firmware`]), the one the
/// host's main job walks.
pub type Controller = RobotLoop;

/// Builds the loop (validating its parameters, solving its CAREs) in its static, once, at
/// boot; `None` if a parameter is invalid or this was already called.
///
/// The static starts as [`RobotLoop::UNSET`] (all zero, in `.bss`) and is set up where it
/// lies: the loop is never on the stack, only one of its fields at a time.
#[inline(never)]
pub fn controller() -> Option<&'static mut Controller> {
    let slot = place!(Controller = RobotLoop::UNSET)?;
    CONFIGURATION.set_up_solved(slot, &SOLVED_CLFS).ok()?;
    #[cfg(feature = "standing")]
    set_up_modes(slot)?;
    Some(slot)
}

/// With the feature `standing` (not shipped: the image is over the flash budget): the loop's
/// double-support modes, the standing controller set up from the CLF build.rs solved, so that
/// the stand and walk commands are carried out (`host-sim hil --day`). The modes' parameters
/// are the host's (`ModeParameters::for_gait` on the compiled-in gait). The walk without a
/// command is the shipped image's, tick for tick.
#[cfg(feature = "standing")]
#[inline(never)]
fn set_up_modes(slot: &mut Controller) -> Option<()> {
    use control_tick::ModeParameters;
    // The loop's own model (the walking controller's, set up from the same configuration):
    // a second one would be 2.9 KB more on the boot's stack.
    let model = slot.controller().model();
    let modes = ModeParameters::for_gait(model, &CONFIGURATION.walking.gait).ok()?;
    slot.set_up_modes_solved(&modes, &SOLVED_STANDING_CLF).ok()
}

/// The configuration compiled in, in flash: built at compile time, so neither the code that
/// would build it nor its 1.7 KiB are on the boot's stack.
static CONFIGURATION: Configuration = Configuration::firmware();

/// [`CONFIGURATION`]'s three CARE solutions, solved on the host when the image was built
/// (build.rs, with the same code as the host's loop): the boot installs them instead of
/// solving, and refuses them (`controller()` is `None`) if they were solved for other
/// settings.
static SOLVED_CLFS: SolvedClfs =
    SolvedClfs::from_words(include!(concat!(env!("OUT_DIR"), "/solved_clfs.rs")));

/// With the feature `standing`: the standing controller's CLF, solved on the host when the
/// image was built (build.rs), for its parameters on the firmware's model.
#[cfg(feature = "standing")]
static SOLVED_STANDING_CLF: control_tick::standing::SolvedStandingClf =
    control_tick::standing::SolvedStandingClf::from_words(include!(concat!(
        env!("OUT_DIR"),
        "/solved_standing_clf.rs"
    )));

/// How long the frame loop waits for the next frame, once the loop has one to walk on, before
/// it ticks the loop without one ([`control_tick::Server::on_missing`], which the loop's
/// watchdog counts): SysTick counts of the core clock.
///
/// `qemu`: 20 ms of QEMU's virtual time (25 MHz). The HIL host is the plant, integrated far
/// slower than real time, and the emulated core runs its polling loop at whatever speed the
/// host gives it; virtual time passes only as the core executes, so a period-long deadline
/// would fire between the host's frames. 20 ms is the loop's own `watchdog_time`: a host that
/// stops sending is caught (the loop holds, then turns the motors off 20 deadlines later),
/// and a host that is merely slow is not, for any pause shorter than the polling loop's
/// 20 ms of virtual time (measured: README, *Protocol and HIL*).
#[cfg(feature = "qemu")]
pub const FRAME_DEADLINE: u32 = 500_000;
/// `stm32h743`: one and a half control periods (1.5 ms at 480 MHz): a frame is due every
/// period, and the half tolerates its jitter. (The part's clock tree is not set up yet, see
/// the README; at its 64 MHz reset clock this is 11 ms.)
#[cfg(not(feature = "qemu"))]
pub const FRAME_DEADLINE: u32 = 720_000;

/// Puts `value` in a static and hands out the only reference to it; `None` if this call site
/// already ran. Keeps the controller and the link state (tens of KiB) out of the stack, where
/// they would count towards every stack frame's depth, and in `.bss`, where `size` shows them.
///
/// Like `cortex_m::singleton!`, except that `value` must be a constant and is the static's
/// initialiser: singleton! evaluates its value at run time on the stack and copies it in,
/// which for the robot loop would be a 20 KiB stack temporary. A constant whose bytes are
/// all zero puts the static in `.bss`, costing no flash (`firmware.size` shows `.data`).
#[macro_export]
macro_rules! place {
    ($ty:ty = $value:expr) => {{
        static mut SLOT: ($ty, bool) = ($value, false);
        cortex_m::interrupt::free(|_| {
            // SAFETY: SLOT is only reached through this block, with interrupts off, and the
            // flag hands out its `&'static mut` at most once, so no two references to it
            // ever coexist (cortex_m::singleton!'s argument). `&raw mut` takes no reference.
            #[allow(unsafe_code)]
            let slot = unsafe { &mut *(&raw mut SLOT) };
            if slot.1 {
                None
            } else {
                slot.1 = true;
                Some(&mut slot.0)
            }
        })
    }};
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // Unreachable in a release image that passes .ci/firmware's panic check (it fails if
    // this handler survives linking); in any other build, stop and report failure.
    board::exit(false)
}
