//! Fixtures shared by the tests and the benchmarks, kept apart from the command line and
//! the plotting so that depending on them pulls in only the solver and the model:
//!
//! - [`qp_fixtures`]: seeded generators of quadratic programs whose character (feasible or
//!   not, degenerate, badly scaled, the AMBER2 CLF-CBF-QP's shape) is known by
//!   construction;
//! - [`tolerances`]: the one table of how closely qp-lite must agree with Clarabel;
//! - [`postures`]: standing postures of the biped;
//! - [`controllers`]: simple torque laws (joint PD, limp) that exercise the simulator
//!   without a walking controller;
//! - [`qp_check`]: qp-lite against Clarabel along a sequence of AMBER2-shaped problems (the
//!   `qp-check` tool).
//!
//! The Clarabel oracle itself is the crate `qp-oracle`: the walk's cross-check uses it too,
//! and a production crate never depends on these fixtures.

pub mod controllers;
pub mod postures;
pub mod qp_check;
pub mod qp_fixtures;
pub mod tolerances;
