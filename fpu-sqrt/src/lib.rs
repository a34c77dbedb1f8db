//! The square root of an `f64`, correctly rounded, for the `no_std` crates (qp-lite and the
//! controller), where `f64::sqrt` does not exist on stable Rust.
//!
//! libm 0.2 has architecture-specific square roots for x86 SSE2, AArch64 and wasm32 only:
//! on a Cortex-M7 its `sqrt` is a software routine, 87 instructions a call against 1 for the
//! FPU's VSQRT.F64, and a control tick takes about fifty. With the feature `vsqrt` (the
//! firmware's) this is that instruction; without it, libm's `sqrt`. Both are correctly
//! rounded (IEEE 754 requires it of the instruction, libm's is exact-rounded), so every
//! result has the same bits on every target: the host's replay of the firmware's ticks stays
//! bit for bit (the firmware's `measure` compares the two on 20,011 inputs).
#![no_std]
#![deny(missing_docs)]

/// √x, correctly rounded; NaN for x < 0 or NaN, as IEEE 754 has it.
#[cfg(all(target_arch = "arm", feature = "vsqrt"))]
#[inline(always)]
#[must_use]
pub fn sqrt(x: f64) -> f64 {
    let root: f64;
    // SAFETY: VSQRT.F64 reads one D register and writes one; it touches no memory, no stack
    // and no flags but the FPSCR's cumulative exception bits, and every input has a defined
    // result. The feature `vsqrt` says the FPU has double precision (the firmware is built
    // for cortex-m7; .ci/firmware's soft-float check confirms it); without it this does not
    // assemble. d0–d15 only: the M7's FPU has sixteen D registers.
    #[allow(unsafe_code)]
    unsafe {
        core::arch::asm!(
            "vsqrt.f64 {root}, {x}",
            root = lateout(dreg_low16) root,
            x = in(dreg_low16) x,
            options(pure, nomem, nostack, preserves_flags),
        );
    }
    root
}

/// √x, correctly rounded; NaN for x < 0 or NaN, as IEEE 754 has it.
#[cfg(not(all(target_arch = "arm", feature = "vsqrt")))]
#[inline(always)]
#[must_use]
pub fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

#[cfg(test)]
mod tests {
    use super::sqrt;

    #[test]
    fn roots_are_libms_and_special_values_follow_ieee() {
        assert_eq!(sqrt(4.0), 2.0);
        assert_eq!(sqrt(0.25), 0.5);
        assert_eq!(sqrt(1e300 * 1e-100), 1e100);
        assert_eq!(sqrt(-0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(sqrt(f64::INFINITY), f64::INFINITY);
        assert!(sqrt(-1.0).is_nan() && sqrt(f64::NAN).is_nan());
        for x in [2.0, 3.0, 1e-310, f64::MIN_POSITIVE, f64::MAX] {
            assert_eq!(sqrt(x).to_bits(), libm::sqrt(x).to_bits());
        }
    }
}
