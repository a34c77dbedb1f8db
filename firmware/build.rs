//! Two things the image needs from the host, before it is compiled:
//!
//! - the selected board's memory layout where cortex-m-rt's link.x finds it (`memory.x` in a
//!   link search directory). An invalid board selection is reported by the `compile_error!`s
//!   in src/lib.rs; here it only means no layout is copied;
//! - the walking controller's three CARE solutions for the configuration the image compiles
//!   in (`control_tick::Configuration::firmware`), solved here by the same code the host
//!   runs and written as their bit patterns to `solved_clfs.rs` (src/lib.rs includes it), so
//!   that the image sets its CLFs up without a CARE solver (12 KiB of code that would run
//!   once, at boot). A configuration whose CAREs have no solution fails the build.
use std::fmt::Write as _;
use std::{env, fs, path::PathBuf};

use control_tick::Configuration;

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    copy_memory_layout(&out);
    write_solved_clfs(&out);
    #[cfg(feature = "standing")]
    write_solved_standing_clf(&out);
    println!("cargo:rerun-if-changed=build.rs");
}

fn copy_memory_layout(out: &std::path::Path) {
    let qemu = env::var_os("CARGO_FEATURE_QEMU").is_some();
    let stm32 = env::var_os("CARGO_FEATURE_STM32H743").is_some();
    let layout = match (qemu, stm32) {
        (true, false) => "memory/qemu-mps2-an500.x",
        (false, true) => "memory/stm32h743.x",
        _ => return,
    };
    fs::copy(layout, out.join("memory.x")).expect("copy the board's memory layout");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed={layout}");
}

/// `solved_clfs.rs`: one array expression of `f64::from_bits` words, the exact bits
/// (`SolvedClfs::from_words` of it is the solution the host computes).
fn write_solved_clfs(out: &std::path::Path) {
    let solved = match Configuration::firmware().solve_clfs() {
        Ok(solved) => solved,
        Err(e) => panic!("the firmware's configuration has no CLFs: {e}"),
    };
    write_words(
        &out.join("solved_clfs.rs"),
        "SolvedClfs::words of the firmware's configuration",
        solved.words(),
    );
}

/// With the feature `standing`: `solved_standing_clf.rs`, the standing controller's CLF
/// solved for its parameters on the firmware's model (`StandingParameters::for_model`), as
/// `SolvedStandingClf::words`.
#[cfg(feature = "standing")]
fn write_solved_standing_clf(out: &std::path::Path) {
    use control_tick::BipedModel;
    use control_tick::standing::{SolvedStandingClf, StandingParameters};
    let model = BipedModel::new(Configuration::firmware().model)
        .unwrap_or_else(|e| panic!("the firmware's model: {e}"));
    let parameters = StandingParameters::for_model(&model)
        .unwrap_or_else(|e| panic!("the standing parameters for the firmware's model: {e}"));
    let solved = SolvedStandingClf::solve(&parameters)
        .unwrap_or_else(|e| panic!("the standing controller's CLF: {e}"));
    write_words(
        &out.join("solved_standing_clf.rs"),
        "SolvedStandingClf::words for the firmware's model",
        solved.words(),
    );
}

/// One array expression of `f64::from_bits` words, the exact bits.
fn write_words(path: &std::path::Path, what: &str, words: &[f64]) {
    let mut text = format!("// Written by build.rs: {what}.\n[\n");
    for word in words {
        writeln!(
            text,
            "    f64::from_bits({:#018x}), // {word:e}",
            word.to_bits()
        )
        .expect("write to a String");
    }
    text.push_str("]\n");
    fs::write(path, text).expect("write the solved words");
}
