#![doc = include_str!("../README.md")]
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
// The control path must not panic: no unwrap/expect/panic outside tests.
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod barrier;
pub mod biped;
pub mod care;
pub mod clf;
pub mod example;
mod jet;
pub mod protocol;
mod spectrum;

/// The linear-algebra crate the controller's matrix types come from, re-exported so
/// dependants use the same version.
pub use nalgebra;
/// The QP solver the controllers call, re-exported for the same reason.
pub use qp_lite;

use core::fmt;

/// A parameter outside the range the mathematics allows, found at construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterError {
    /// The parameter's name as it appears in the settings struct.
    pub name: &'static str,
    /// The offending value.
    pub value: f64,
    /// What it has to be.
    pub requirement: &'static str,
}

impl ParameterError {
    /// `Ok` if `value` is finite and strictly positive.
    pub fn require_positive(name: &'static str, value: f64) -> Result<(), Self> {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(Self {
                name,
                value,
                requirement: "finite and > 0",
            })
        }
    }

    /// `Ok` if `value` is finite.
    pub fn require_finite(name: &'static str, value: f64) -> Result<(), Self> {
        if value.is_finite() {
            Ok(())
        } else {
            Err(Self {
                name,
                value,
                requirement: "finite",
            })
        }
    }
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter `{}` = {} must be {}",
            self.name, self.value, self.requirement
        )
    }
}
