#![doc = include_str!("../README.md")]
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
// The solve path must not panic: no unwrap/expect/panic outside tests.
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod active_set;
mod kernels;
pub mod kkt;
pub mod problem;
pub mod settings;
pub mod solver;
pub mod status;

pub use active_set::ActiveSet;
pub use kkt::KktResiduals;
pub use problem::Problem;
pub use settings::Settings;
pub use solver::{Solution, Solver};
pub use status::{Field, Infeasibility, InvalidInput, NumericalFault, SettingsError, Status};
