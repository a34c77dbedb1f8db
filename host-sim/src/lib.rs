//! Host-side tools for the AMBER2 CLF-CBF-QP controller: the plant simulation, the runs the
//! command line starts, Clarabel as an independent oracle for every QP, and the figures.
//!
//! - [`sim`]: the fixed-rate control loop (zero-order hold), the hybrid walking simulator
//!   and its failure taxonomy;
//! - [`runs`]: the section 2.5 example (thesis Fig. 2.1);
//! - [`oracle`]: qp-lite's problems translated for Clarabel;
//! - [`qp_check`]: qp-lite against Clarabel along a sequence of AMBER2-shaped problems;
//! - [`plot`] and [`output`]: SVG figures, and files written atomically into an output
//!   directory;
//! - [`config`]: gaits, controller, model and simulation as TOML files;
//! - [`hil`]: the host side of the host-in-the-loop run (QEMU and the serial link);
//! - [`urdf`]: the model as URDF, written and read;
//! - [`error`]: what can go wrong, by name.
//!
//! The controller and the model it simulates are the `no_std` crate `controller`; the test
//! fixtures are `testkit`.

pub mod cli;
pub mod config;
pub mod error;
pub mod hil;
pub mod oracle;
pub mod output;
pub mod plot;
pub mod qp_check;
pub mod runs;
pub mod sim;
pub mod urdf;
