//! Whether any panic is reachable from qp-lite's public entry points, decided by the linker's
//! view rather than by reading: this crate exports a solve of the AMBER2-sized problem and a
//! solver construction, and after fat LTO the archive holds only what those reach. `.ci/run`
//! fails if the panic handler (`rust_begin_unwind`) or any `core::panicking` function is
//! among it.
#![no_std]
// `no_mangle` is an unsafe attribute; it is what makes the two functions roots.
#![allow(unsafe_code)]

use core::panic::PanicInfo;

use qp_lite::{ActiveSet, Problem, Settings, SettingsError, Solution, Solver};

/// The AMBER2 CLF-CBF-QP sizes (thesis (4.37)).
pub type Amber2Solver = Solver<12, 3, 24>;

/// One warm-started solve, as the control loop makes it.
#[unsafe(no_mangle)]
pub fn qp_lite_solve_amber2(
    solver: &mut Amber2Solver,
    problem: &Problem<12, 3, 24>,
    warm_start: &ActiveSet<24>,
) -> Solution<12, 3, 24> {
    solver.solve(problem, Some(warm_start))
}

/// Solver construction, which validates the settings.
#[unsafe(no_mangle)]
pub fn qp_lite_new_amber2(settings: Settings) -> Result<Amber2Solver, SettingsError> {
    Amber2Solver::new(settings)
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}
