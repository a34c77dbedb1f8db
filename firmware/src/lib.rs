//! The AMBER2 controller's Cortex-M7 image: board support for the QEMU mps2-an500 and the
//! STM32H743 memory layouts (serial port, instruction timer, run exit), the one place that
//! chooses the per-tick controller, and the measurement helpers (tick probe, stack paint,
//! square roots). The binaries are thin entry points on it: `firmware` (src/main.rs) serves
//! the plant over the UART, `golden` prints the fixed test sequence, `measure` and
//! `tick_once` count instructions.
//!
//! No heap and no allocator: every buffer is a fixed-size array or a `heapless` vector, and
//! the controller and link state live in statics.
#![no_std]
#![deny(missing_docs)]
// Raw register and linker-symbol access is confined to `board` and `timing`, each of which
// allows it locally and says why each access is sound.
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

use control_tick::Walking;

/// The per-tick controller this image runs: the walking controller with the project's
/// default configuration ([`Walking::firmware`]), the one the host's main job walks.
pub type Controller = Walking;

/// Builds the controller (validating its parameters, solving its CAREs) in its static,
/// once, at boot; `None` if a parameter is invalid or this was already called.
pub fn controller() -> Option<&'static mut Controller> {
    let slot = place!(Option<Controller> = None)?;
    Some(slot.insert(Walking::firmware().ok()?))
}

/// Puts `value` in a static and hands out the only reference to it; `None` if this call site
/// already ran. Keeps the controller and the link state (tens of KiB) out of the stack, where
/// they would count towards every stack frame's depth, and in `.bss`, where `size` shows them.
#[macro_export]
macro_rules! place {
    ($ty:ty = $value:expr) => {
        cortex_m::singleton!(: $ty = $value)
    };
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // Unreachable in a release image that passes .ci/firmware's panic check (it fails if
    // this handler survives linking); in any other build, stop and report failure.
    board::exit(false)
}
