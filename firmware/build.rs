//! Puts the selected board's memory layout where cortex-m-rt's link.x finds it (`memory.x`
//! in a link search directory). An invalid board selection is reported by the
//! `compile_error!`s in src/lib.rs; here it only means no layout is copied.
use std::{env, fs, path::PathBuf};

fn main() {
    let qemu = env::var_os("CARGO_FEATURE_QEMU").is_some();
    let stm32 = env::var_os("CARGO_FEATURE_STM32H743").is_some();
    let layout = match (qemu, stm32) {
        (true, false) => "memory/qemu-mps2-an500.x",
        (false, true) => "memory/stm32h743.x",
        _ => return,
    };
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    fs::copy(layout, out.join("memory.x")).expect("copy the board's memory layout");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed={layout}");
    println!("cargo:rerun-if-changed=build.rs");
}
