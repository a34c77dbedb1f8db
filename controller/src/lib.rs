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
mod dense;
mod error;
pub mod example;
pub mod integrate;
mod jet;
pub mod robot;
mod spectrum;
#[cfg(any(test, feature = "standing"))]
pub mod standing;
pub mod walking;

pub use error::{ParameterError, SetupError};

/// The linear-algebra crate the controller's matrix types come from, re-exported so
/// dependants use the same version.
pub use nalgebra;
/// The QP solver the controllers call, re-exported for the same reason.
pub use qp_lite;
