//! Fixtures shared by the tests and the benchmarks, kept apart from the command line and
//! the plotting so that depending on them pulls in only the solver and the model:
//!
//! - [`qp_fixtures`]: seeded generators of quadratic programs whose character (feasible or
//!   not, degenerate, badly scaled, the AMBER2 CLF-CBF-QP's shape) is known by
//!   construction;
//! - [`tolerances`]: the one table of how closely qp-lite must agree with Clarabel;
//! - [`postures`]: standing postures of the biped;
//! - [`controllers`]: simple torque laws (joint PD, limp) that exercise the simulator
//!   without a walking controller.

pub mod controllers;
pub mod postures;
pub mod qp_fixtures;
pub mod tolerances;
